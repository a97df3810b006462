//! Bad input gets a clear message and a documented exit code, never a panic (exit 101).
//!
//! One row per case: the files it writes, the command line, the exit code and the pieces
//! of the message (on stderr) that must be there. Every row also checks that the message
//! names each cause once (an operating-system error is not repeated).

use crate::common;

use std::process::Command;

/// A plane problem: a disc at (5, 5), start left of it, goal right of it.
const PLANE: &str = r#"name = "disc"
[space]
kind = "plane"
bounds = [[0.0, 10.0], [0.0, 10.0]]
[[obstacles]]
circle = { center = [5.0, 5.0], radius = 1.0 }
[query]
start = [1.0, 5.0]
goal = [9.0, 5.0]
[planner]
max_failures = 200
"#;

/// A rigid body in SE(3) beside a named wall, with `{start}`, `{pose}` and `{extra}` to fill.
const SE3: &str = r#"name = "flyer"
[space]
kind = "se3"
bounds = [[0.0, 4.0], [0.0, 4.0], [0.0, 4.0]]
[[robot.shapes]]
type = "box"
size = [0.2, 0.2, 0.2]
[[obstacles]]
type = "box"
name = "wall"
size = [0.2, 4.0, 1.0]
pose = {pose}
[query]
start = {start}
goal = [3.5, 2.0, 3.5, 0.0, 0.0, 0.0, 1.0]
[planner]
max_failures = 40
delta_fraction = 0.3
{extra}
"#;

/// A closed cube of side 1 around the origin, its triangles wound outward (OBJ).
const CUBE_OBJ: &str = "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv 0.5 0.5 -0.5\nv -0.5 0.5 -0.5
v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv 0.5 0.5 0.5\nv -0.5 0.5 0.5
f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 7 3\nf 4 8 7\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6
";

/// A rigid body in SE(3) among the obstacles of a MoveIt scene (`scene.yaml`).
const WITH_SCENE: &str = r#"name = "scene"
[space]
kind = "se3"
bounds = [[-1.0, 1.0], [-1.0, 1.0], [-1.0, 1.0]]
[world]
moveit_scene = "scene.yaml"
[[robot.shapes]]
type = "sphere"
radius = 0.05
[query]
start = [-0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
goal = [0.8, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
[planner]
max_failures = 40
"#;

/// A MoveIt scene with one box `{dims}` at `{position}`.
const SCENE: &str = r#"name: test
world:
  collision_objects:
    - id: crate
      header: {frame_id: world}
      primitives:
        - type: {kind}
          dimensions: {dims}
      primitive_poses:
        - position: {position}
          orientation: [0, 0, 0, 1]
"#;

/// The plane problem with one line replaced (`old` must occur in it).
fn plane(old: &str, new: &str) -> String {
    assert!(PLANE.contains(old), "{old:?} is not in PLANE");
    PLANE.replacen(old, new, 1)
}

const IDENTITY: &str = "{ xyz = [2.0, 2.0, 0.5] }";
const FREE_START: &str = "[0.5, 2.0, 0.5, 0.0, 0.0, 0.0, 1.0]";

fn se3(start: &str, pose: &str, extra: &str) -> String {
    SE3.replace("{start}", start)
        .replace("{pose}", pose)
        .replace("{extra}", extra)
}

/// The problem `SE3` in the translation-only space `r3`, from `[0.5, 2.0, 0.5]` to `goal`.
fn r3(goal: &str, extra: &str) -> String {
    se3("[0.5, 2.0, 0.5]", "{ xyz = [2.0, 2.0, 0.5] }", extra)
        .replace("kind = \"se3\"", "kind = \"r3\"")
        .replace(
            "goal = [3.5, 2.0, 3.5, 0.0, 0.0, 0.0, 1.0]",
            &format!("goal = {goal}"),
        )
}

fn scene(kind: &str, dims: &str, position: &str) -> String {
    SCENE
        .replace("{kind}", kind)
        .replace("{dims}", dims)
        .replace("{position}", position)
}

/// A two-link arm whose joints' limits are written ±3.14159 (as some shipped URDFs do),
/// for the problem `ARM`.
const STICK_URDF: &str = r#"<robot name="stick">
  <link name="base"/>
  <link name="upper"><collision><origin xyz="0.25 0 0"/>
    <geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <link name="lower"><collision><origin xyz="0.2 0 0"/>
    <geometry><box size="0.4 0.05 0.05"/></geometry></collision></link>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
    <axis xyz="0 0 1"/><limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/></joint>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="lower"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"#;

/// An SRDF for `STICK_URDF` with `{link}` in a disabled pair.
const STICK_SRDF: &str = r#"<robot name="stick">
  <group name="arm"><chain base_link="base" tip_link="lower"/></group>
  <disable_collisions link1="upper" link2="{link}" reason="Adjacent"/>
</robot>"#;

/// The stick arm from shoulder at `{start}` to 0 in an empty world.
const ARM: &str = r#"name = "stick"
[space]
kind = "arm"
[robot]
urdf = "stick.urdf"
srdf = "stick.srdf"
group = "arm"
[query]
start = [{start}, 0.5]
goal = [0.0, -0.5]
[planner]
max_failures = 20
time_limit = 2.0
"#;

fn arm(start: &str, link: &str) -> Vec<(&'static str, Vec<u8>)> {
    vec![
        ("problem.toml", ARM.replace("{start}", start).into_bytes()),
        ("stick.urdf", STICK_URDF.as_bytes().to_vec()),
        (
            "stick.srdf",
            STICK_SRDF.replace("{link}", link).into_bytes(),
        ),
    ]
}

/// The files of `files` with `keypoints = {list}` in the problem's `[planner]`.
fn with_keypoints(
    mut files: Vec<(&'static str, Vec<u8>)>,
    list: &str,
) -> Vec<(&'static str, Vec<u8>)> {
    let text = String::from_utf8(files[0].1.clone()).expect("the problem is UTF-8");
    files[0].1 = text
        .replacen(
            "[planner]\n",
            &format!("[planner]\nkeypoints = {list}\n"),
            1,
        )
        .into_bytes();
    files
}

struct Case {
    name: &'static str,
    /// Files written to the case's folder: (name, contents).
    files: Vec<(&'static str, Vec<u8>)>,
    /// Arguments; `{dir}` stands for the case's folder.
    args: &'static [&'static str],
    code: i32,
    /// Pieces of stderr that must be there.
    says: &'static [&'static str],
}

const RUN: &[&str] = &["run", "{dir}/problem.toml"];

fn problem(text: String) -> Vec<(&'static str, Vec<u8>)> {
    vec![("problem.toml", text.into_bytes())]
}

fn with_scene(yaml: String) -> Vec<(&'static str, Vec<u8>)> {
    vec![
        ("problem.toml", WITH_SCENE.as_bytes().to_vec()),
        ("scene.yaml", yaml.into_bytes()),
    ]
}

fn case(
    name: &'static str,
    files: Vec<(&'static str, Vec<u8>)>,
    code: i32,
    says: &'static [&'static str],
) -> Case {
    Case {
        name,
        files,
        args: RUN,
        code,
        says,
    }
}

fn cases() -> Vec<Case> {
    vec![
        // Files that do not parse: the file and the line.
        case("unterminated string", problem("name = \"disc\n[space]\n".into()), 3,
             &["problem.toml", "line 1"]),
        case("missing equals sign", problem(plane("[query]\n", "[query]\nstart [1.0, 5.0]\n")), 3,
             &["problem.toml", "line 8"]),
        case("duplicate key", problem(plane("goal = [9.0, 5.0]\n", "goal = [9.0, 5.0]\ngoal = [8.0, 5.0]\n")), 3,
             &["problem.toml", "line 10", "duplicate key"]),
        case("wrong type", problem(plane("name = \"disc\"", "name = 1")), 3,
             &["problem.toml", "line 1", "invalid type"]),
        case("negative count", problem(plane("max_failures = 200", "max_failures = -1")), 3,
             &["problem.toml", "max_failures"]),
        case("empty file", problem(String::new()), 3, &["problem.toml", "missing field `name`"]),
        // Robot files as real robots ship them: ±π against limits of ±3.14159 is clamped
        // with a warning naming the joint, 1e-3 beyond a limit is an error naming the
        // joint, its value and its limits, an SRDF entry naming no link is a warning.
        case("a start 2.65e-6 beyond a joint limit is clamped", arm("3.141592653589793", "lower"), 0,
             &["warning:", "start joint \"shoulder\"", "clamped to 3.14159"]),
        case("a start 1e-3 beyond a joint limit", arm("3.14259", "lower"), 3,
             &["start joint \"shoulder\" at 3.14259", "[-3.14159, 3.14159]"]),
        case("an SRDF entry naming an unknown link", arm("1.0", "lowr"), 0,
             &["warning:", "disable_collisions", "\"lowr\""]),
        // planner.keypoints: links of the arm only, and for arms only.
        case("a keypoint naming no link of the arm", with_keypoints(arm("1.0", "lower"), r#"["lower", "hand"]"#), 3,
             &["planner.keypoints", "\"hand\""]),
        case("keypoints in a plane problem", problem(plane("max_failures = 200", "max_failures = 200\nkeypoints = [\"tool\"]")), 3,
             &["planner.keypoints is for an arm"]),
        case("missing query", problem(plane("[query]\nstart = [1.0, 5.0]\ngoal = [9.0, 5.0]\n", "")), 3,
             &["missing field `query`"]),
        case("not UTF-8", vec![("problem.toml", b"name = \"\xff\"".to_vec())], 3,
             &["problem.toml", "not UTF-8"]),
        // Unknown keys, with the allowed ones.
        case("unknown top-level key", problem(format!("colour = 1\n{PLANE}")), 3,
             &["problem.toml", "unknown field `colour`", "expected one of", "`query`"]),
        case("unknown space key", problem(plane("bounds =", "bound =")), 3,
             &["unknown field `bound`", "`bounds`"]),
        case("unknown query key", problem(plane("goal =", "target =")), 3,
             &["unknown field `target`", "`goal`"]),
        case("unknown planner key", problem(plane("max_failures =", "max_failure =")), 3,
             &["unknown field `max_failure`", "`max_failures`"]),
        case("unknown robot key", problem(format!("{PLANE}[robot]\nradiu = 0.1\n")), 3,
             &["unknown field `radiu`", "`radius`"]),
        case("unknown circle key", problem(plane("center =", "centre =")), 3,
             &["obstacles[0]", "unknown field `centre`", "`center`"]),
        case("unknown obstacle shape", problem(plane("circle = {", "disc = {")), 3,
             &["obstacles[0]", "unknown field `disc`", "`circle`"]),
        case("key of another shape", problem(se3(FREE_START, "{ xyz = [2.0, 2.0, 0.5] }\nradius = 1.0", "")), 3,
             &["radius"]),
        case("unknown pose key", problem(se3(FREE_START, "{ xyz = [2.0, 2.0, 0.5], rot = 1 }", "")), 3,
             &["unknown field `rot`", "`xyz`"]),
        case("space key of another kind", problem(plane("kind = \"plane\"", "kind = \"plane\"\nradius = 2.0")), 3,
             &["space.radius does not apply to a plane space", "bounds"]),
        // Unknown space kind.
        case("unknown space kind", problem(plane("kind = \"plane\"", "kind = \"cube\"")), 3,
             &["unknown space kind \"cube\"", "plane, sphere, torus"]),
        // NaN and infinite numbers.
        case("NaN start", problem(plane("start = [1.0, 5.0]", "start = [nan, 5.0]")), 3,
             &["query.start", "non-finite"]),
        case("infinite goal", problem(plane("goal = [9.0, 5.0]", "goal = [9.0, inf]")), 3,
             &["query.goal", "non-finite"]),
        case("NaN bound", problem(plane("[0.0, 10.0], [0.0, 10.0]", "[0.0, nan], [0.0, 10.0]")), 3,
             &["bounds", "finite"]),
        case("infinite bound", problem(plane("[0.0, 10.0], [0.0, 10.0]", "[-inf, 10.0], [0.0, 10.0]")), 3,
             &["bounds", "finite"]),
        case("NaN obstacle centre", problem(plane("center = [5.0, 5.0]", "center = [nan, 5.0]")), 3,
             &["obstacles[0]", "non-finite"]),
        case("infinite obstacle radius", problem(plane("radius = 1.0", "radius = inf")), 3,
             &["obstacles[0].circle.radius", "finite"]),
        case("NaN polygon vertex", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "polygon = [[4.0, 4.0], [6.0, nan], [6.0, 6.0]]")), 3, &["obstacles[0]", "non-finite"]),
        case("NaN robot radius", problem(format!("{PLANE}[robot]\nradius = nan\n")), 3,
             &["robot.radius", "finite"]),
        case("NaN planner number", problem(plane("max_failures = 200", "epsilon = nan")), 3,
             &["planner.epsilon", "finite"]),
        case("NaN pose", problem(se3(FREE_START, "{ xyz = [2.0, nan, 0.5] }", "")), 3,
             &["wall", "not finite"]),
        case("infinite shape size", problem(se3(FREE_START, IDENTITY, "").replace("size = [0.2, 0.2, 0.2]", "size = [0.2, inf, 0.2]")), 3,
             &["part 0", "positive"]),
        // Start and goal out of bounds or in collision, and with what.
        case("start out of bounds", problem(plane("start = [1.0, 5.0]", "start = [11.0, 5.0]")), 3,
             &["start [11.0, 5.0] is out of bounds of the plane space"]),
        case("goal out of bounds", problem(plane("goal = [9.0, 5.0]", "goal = [9.0, -0.5]")), 3,
             &["goal [9.0, -0.5] is out of bounds"]),
        case("start in collision", problem(plane("start = [1.0, 5.0]", "start = [5.0, 5.5]")), 3,
             &["start [5.0, 5.5] is in collision with obstacle 0 (circle"]),
        case("goal in a polygon", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "polygon = [[8.0, 4.0], [10.0, 4.0], [10.0, 6.0], [8.0, 6.0]]")), 3,
             &["goal [9.0, 5.0] is in collision with obstacle 0 (polygon"]),
        case("rigid start in a named obstacle", problem(se3("[2.0, 2.0, 0.5, 0.0, 0.0, 0.0, 1.0]", IDENTITY, "")), 3,
             &["start [2.0, 2.0, 0.5", "in collision with", "wall", "robot part"]),
        case("rigid goal out of bounds", problem(se3(FREE_START, IDENTITY, "").replace("goal = [3.5,", "goal = [4.5,")), 3,
             &["goal [4.5, 2.0, 3.5", "out of bounds"]),
        case("start equals goal", problem(plane("goal = [9.0, 5.0]", "goal = [1.0, 5.0]")), 3,
             &["start equals goal", "[1.0, 5.0]"]),
        case("wrong number of coordinates", problem(plane("start = [1.0, 5.0]", "start = [1.0]")), 3,
             &["query.start", "expected 2 coordinates", "got 1"]),
        // Quaternions: zero is refused, non-unit is normalized with a warning.
        case("zero quaternion in a state", problem(se3("[0.5, 2.0, 0.5, 0.0, 0.0, 0.0, 0.0]", IDENTITY, "")), 3,
             &["zero quaternion", "[0, 0, 0, 1]"]),
        case("zero quaternion in a pose", problem(se3(FREE_START, "{ xyz = [2.0, 2.0, 0.5], quat_xyzw = [0.0, 0.0, 0.0, 0.0] }", "")), 3,
             &["wall", "quat_xyzw", "zero"]),
        case("rpy and quaternion", problem(se3(FREE_START, "{ xyz = [2.0, 2.0, 0.5], rpy = [0.0, 0.0, 1.0], quat_xyzw = [0.0, 0.0, 0.0, 1.0] }", "")), 3,
             &["wall", "both rpy and quat_xyzw"]),
        case("non-unit quaternion in a pose is normalized", problem(se3(FREE_START, "{ xyz = [2.0, 2.0, 0.5], quat_xyzw = [0.0, 0.0, 0.0, 2.0] }", "")), 0,
             &["warning: ", "wall", "norm 2", "normalized"]),
        case("non-unit quaternion in a state is normalized", problem(se3("[0.5, 2.0, 0.5, 0.0, 0.0, 0.0, 3.0]", IDENTITY, "")), 0,
             &["warning: query.start", "norm 3", "normalized"]),
        // Empty or degenerate bounds.
        case("empty bounds", problem(plane("[[0.0, 10.0], [0.0, 10.0]]", "[]")), 3,
             &["space.bounds", "0 axes, need 2"]),
        case("degenerate bounds", problem(plane("[0.0, 10.0], [0.0, 10.0]", "[5.0, 5.0], [0.0, 10.0]")), 3,
             &["axis 0", "min < max"]),
        case("inverted bounds", problem(plane("[0.0, 10.0], [0.0, 10.0]", "[0.0, 10.0], [10.0, 0.0]")), 3,
             &["axis 1", "min < max"]),
        case("missing bounds", problem(plane("bounds = [[0.0, 10.0], [0.0, 10.0]]\n", "")), 3,
             &["needs space.bounds"]),
        case("se3 bounds with two axes", problem(se3(FREE_START, IDENTITY, "").replace("[[0.0, 4.0], [0.0, 4.0], [0.0, 4.0]]", "[[0.0, 4.0], [0.0, 4.0]]")), 3,
             &["2 axes, need 3"]),
        case("degenerate se3 bounds", problem(se3(FREE_START, IDENTITY, "").replace("[[0.0, 4.0], [0.0, 4.0], [0.0, 4.0]]", "[[0.0, 4.0], [0.0, 4.0], [1.0, 1.0]]")), 3,
             &["bounds"]),
        case("torus tube too thick", problem("name = \"t\"\n[space]\nkind = \"torus\"\nmajor_radius = 1.0\nminor_radius = 1.5\n[query]\nstart = [0.0, 0.0]\ngoal = [1.0, 1.0]\n".into()), 3,
             &["minor_radius < major_radius"]),
        case("Möbius strip too wide", problem("name = \"m\"\n[space]\nkind = \"mobius\"\nhalf_width = 2.0\n[query]\nstart = [0.0, 0.0]\ngoal = [1.0, 0.1]\n".into()), 3,
             &["half_width < radius"]),
        case("zero sphere radius", problem("name = \"s\"\n[space]\nkind = \"sphere\"\nradius = 0.0\n[query]\nstart = [0.0, 1.0]\ngoal = [1.0, 1.0]\n".into()), 3,
             &["space.radius", "positive"]),
        // Other nonsense.
        case("negative robot radius", problem(format!("{PLANE}[robot]\nradius = -0.1\n")), 3,
             &["robot.radius", "≥ 0"]),
        case("two shapes in one obstacle", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "circle = { center = [5.0, 5.0], radius = 1.0 }\npolygon = [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0]]")), 3,
             &["obstacles[0] must have exactly one of"]),
        case("polygon of two vertices", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "polygon = [[1.0, 1.0], [2.0, 1.0]]")), 3, &["obstacles[0]", "at least 3 vertices"]),
        case("self-crossing polygon", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "polygon = [[4.0, 4.0], [6.0, 6.0], [6.0, 4.0], [3.0, 7.0]]")), 3, &["invalid problem: obstacles[0]: polygon is not simple"]),
        case("resolution too fine", problem(plane("max_failures = 200", "resolution = 1e-12")), 3,
             &["planner.resolution must be at least"]),
        case("epsilon too small", problem(plane("max_failures = 200", "epsilon = 1e-12")), 3,
             &["planner.epsilon must be at least"]),
        case("epsilon and its fraction both given", problem(plane("max_failures = 200", "epsilon = 0.3\nepsilon_fraction = 0.02")), 3,
             &["planner.epsilon and planner.epsilon_fraction are both given"]),
        case("epsilon_e and its fraction both given", problem(plane("max_failures = 200", "epsilon_e = 0.01\nepsilon_e_fraction = 1e-3")), 3,
             &["planner.epsilon_e and planner.epsilon_e_fraction are both given"]),
        case("epsilon fraction too small", problem(plane("max_failures = 200", "epsilon_fraction = 1e-12")), 3,
             &["planner.epsilon must be at least"]),
        case("negative epsilon_e fraction", problem(plane("max_failures = 200", "epsilon_e_fraction = -0.1")), 3,
             &["planner.epsilon_e_fraction", "≥ 0"]),
        case("bounds too large", problem(plane("[0.0, 10.0], [0.0, 10.0]", "[-1e308, 1e308], [0.0, 10.0]")), 3,
             &["extent is inf", "bounds are too large"]),
        case("stretch below one", problem(plane("max_failures = 200", "stretch = 0.5")), 3,
             &["planner.stretch"]),
        case("continuous motion on the torus", problem("name = \"t\"\n[space]\nkind = \"torus\"\n[query]\nstart = [0.0, 0.0]\ngoal = [1.0, 1.0]\n[planner]\nmotion = \"continuous\"\n".into()), 3,
             &["continuous", "is for plane, se2 and se3", "a torus space checks motions discretely"]),
        // The translation-only space: three coordinates, discrete motion checks.
        case("an r3 goal with a quaternion", problem(r3("[3.5, 2.0, 3.5, 0.0, 0.0, 0.0, 1.0]", "")), 3,
             &["query.goal", "r3", "3"]),
        case("continuous motion in r3", problem(r3("[3.5, 2.0, 3.5]", "motion = \"continuous\"")), 3,
             &["continuous", "an r3 space checks motions discretely"]),
        case("missing mesh file", problem(se3(FREE_START, IDENTITY, "").replace("type = \"box\"\nsize = [0.2, 0.2, 0.2]", "type = \"convex_mesh\"\nfile = \"meshes/missing.stl\"")), 4,
             &["missing.stl"]),
        // A closed mesh is a solid: a start wholly inside it (touching no triangle) is in
        // collision with it.
        case("start inside a closed mesh", vec![
                ("problem.toml", se3("[2.0, 2.0, 0.5, 0.0, 0.0, 0.0, 1.0]", IDENTITY, "")
                    .replace("type = \"box\"\nname = \"wall\"\nsize = [0.2, 4.0, 1.0]",
                             "type = \"mesh\"\nname = \"crate\"\nfile = \"cube.obj\"")
                    .into_bytes()),
                ("cube.obj", CUBE_OBJ.as_bytes().to_vec()),
            ], 3,
             &["start [2.0, 2.0, 0.5", "in collision with", "\"crate\" (mesh)"]),
        // MoveIt scenes.
        case("scene file missing", problem(WITH_SCENE.replace("scene.yaml", "nowhere.yaml")), 4,
             &["nowhere.yaml", "No such file"]),
        case("scene YAML does not parse", with_scene("world:\n  collision_objects:\n    - id: [a\n".into()), 3,
             &["scene.yaml", "line"]),
        case("scene with an unknown primitive", with_scene(scene("cone", "[0.2, 0.1]", "[0.0, 0.5, 0.0]")), 3,
             &["scene.yaml", "crate", "cone primitives are not supported"]),
        case("scene with NaN dimensions", with_scene(scene("box", "[.nan, 0.2, 0.2]", "[0.0, 0.5, 0.0]")), 3,
             &["crate", "positive"]),
        case("scene with an infinite position", with_scene(scene("box", "[0.2, 0.2, 0.2]", "[0.0, .inf, 0.0]")), 3,
             &["crate", "not finite"]),
        case("scene with too few dimensions", with_scene(scene("box", "[0.2, 0.2]", "[0.0, 0.5, 0.0]")), 3,
             &["scene.yaml", "crate", "needs 3 dimensions"]),
        case("start in a scene obstacle", with_scene(scene("box", "[0.4, 0.4, 0.4]", "[-0.8, 0.0, 0.0]")), 3,
             &["start [-0.8, 0.0, 0.0", "in collision with", "crate"]),
        // The command line.
        Case { name: "negative time limit", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--time-limit=-1"], code: 3,
               says: &["planner.time_limit", "positive"] },
        Case { name: "NaN time limit", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--time-limit", "NaN"], code: 3,
               says: &["planner.time_limit"] },
        Case { name: "cost ratio below one", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--max-cost-ratio", "0.5"], code: 3,
               says: &["max_cost_ratio", "≥ 1"] },
        Case { name: "seed not a number", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--seed", "x"], code: 2,
               says: &["--seed"] },
        Case { name: "unknown flag", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--fast"], code: 2,
               says: &["--fast"] },
        Case { name: "zero benchmark runs", files: vec![], args: &["bench", "paper", "--runs", "0"], code: 1,
               says: &["--runs must be at least 1"] },
        Case { name: "problem file missing", files: vec![], args: &["run", "{dir}/nothing.toml"], code: 4,
               says: &["nothing.toml", "No such file"] },
        // Each cause once: the OS message is the error's source, not also in its text
        // (every row is checked for that below; this one names the whole message).
        Case { name: "problem file missing, its cause once", files: vec![], args: &["run", "{dir}/nothing.toml"], code: 4,
               says: &["nothing.toml: No such file or directory (os error 2)"] },
        Case { name: "problem file is a folder", files: vec![], args: &["run", "{dir}"], code: 4,
               says: &["Error: "] },
        Case { name: "output folder missing", files: problem(PLANE.into()), args: &["run", "{dir}/problem.toml", "--json", "{dir}/no/such/out.json"], code: 4,
               says: &["out.json", "No such file"] },
        // No path: a goal walled in ends after M failures.
        case("unreachable goal", problem(plane("circle = { center = [5.0, 5.0], radius = 1.0 }",
             "polygon = [[7.0, 3.0], [10.0, 3.0], [10.0, 3.5], [7.0, 3.5]]\n[[obstacles]]\n\
              polygon = [[7.0, 6.5], [10.0, 6.5], [10.0, 7.0], [7.0, 7.0]]\n[[obstacles]]\n\
              polygon = [[7.0, 3.0], [7.5, 3.0], [7.5, 7.0], [7.0, 7.0]]")), 5,
             &["no path from start to goal", "200 times in a row"]),
    ]
}

#[test]
fn every_bad_input_gets_its_message_and_exit_code() {
    let root = common::scratch("bad-input");
    let cases = cases();
    let mut failures = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        let dir = root.join(format!("{i:02}"));
        std::fs::create_dir_all(&dir).unwrap();
        for (name, text) in &c.files {
            std::fs::write(dir.join(name), text).unwrap();
        }
        let dir_str = dir.to_str().unwrap();
        let args: Vec<String> = c.args.iter().map(|a| a.replace("{dir}", dir_str)).collect();
        let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
            .args(&args)
            .arg("--quiet")
            .current_dir(common::root())
            .output()
            .expect("pathmodes runs");
        let stderr = String::from_utf8_lossy(&o.stderr);
        let missing: Vec<&&str> = c.says.iter().filter(|s| !stderr.contains(**s)).collect();
        if o.status.code() != Some(c.code) || !missing.is_empty() || stderr.contains("panicked") {
            failures.push(format!(
                "{} (row {i}): exit {:?}, expected {}; missing {missing:?} in:\n{stderr}",
                c.name,
                o.status.code(),
                c.code
            ));
        }
        if stderr.matches("(os error ").count() > 1 {
            failures.push(format!(
                "{} (row {i}): the operating-system error is printed more than once: {stderr}",
                c.name
            ));
        }
        if (c.code == 3 || c.code == 4) && !stderr.starts_with("Error: ") {
            failures.push(format!(
                "{}: errors are printed as `Error: ...`: {stderr}",
                c.name
            ));
        }
    }
    let _ = std::fs::remove_dir_all(&root);
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n\n")
    );
    eprintln!("{} bad-input cases", cases.len());
}
