//! Problem files (TOML): the schema and its conversion into a typed [`Problem`].

use super::Scene;
use crate::collision::{Body, PlacedShape, World};
use crate::error::{Error, Result};
use crate::problem::MotionCheck;
use crate::problem::{PlannerParams, Problem};
use crate::space::{Arm, Klein, Mobius, Plane, Se2, Se3, Sphere, StateSpace, Torus};
use crate::validity::{
    Ball, Circle, ContinuousMotion, PlaneObstacles, Polygon, RigidValidity, SurfaceObstacles,
};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The space kinds a problem file can name.
pub const SPACE_KINDS: &str = "plane, sphere, torus, mobius, klein, se2, se3, arm";

/// A problem file as written (see `worlds/` for examples).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProblemFile {
    /// Name of the scenario.
    pub name: String,
    /// Optional free text.
    #[serde(default)]
    pub description: Option<String>,
    /// The space.
    pub space: SpaceSpec,
    /// The robot.
    #[serde(default)]
    pub robot: RobotSpec,
    /// Obstacles: [`ObstacleSpec`] tables on the plane and surfaces, [`PlacedShape`]
    /// tables (`type = "box"`, ...) for rigid bodies; read once the space kind is known.
    #[serde(default)]
    pub obstacles: Vec<toml::Table>,
    /// Obstacles from elsewhere (rigid bodies).
    #[serde(default)]
    pub world: WorldSpec,
    /// Start and goal.
    pub query: QuerySpec,
    /// Estimator parameters (all optional).
    #[serde(default)]
    pub planner: PlannerParams,
    /// What the scenario is known to contain.
    #[serde(default)]
    pub expect: Expect,
}

/// `[space]`: the kind and its shape parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpaceSpec {
    /// One of [`SPACE_KINDS`].
    pub kind: String,
    /// Plane and `se2`: `[[x_min, x_max], [y_min, y_max]]`; `se3`: also `[z_min, z_max]`.
    pub bounds: Option<Vec<[f64; 2]>>,
    /// `se2`: the height (z) of the plane the body moves in (default 0).
    pub height: Option<f64>,
    /// `se2`/`se3`: distance units per radian of rotation (default: the body's reach,
    /// the largest distance from its origin to a point of it).
    pub rotation_weight: Option<f64>,
    /// Sphere radius; Möbius strip centre-line radius.
    pub radius: Option<f64>,
    /// Torus: distance from the centre to the tube's centre line.
    pub major_radius: Option<f64>,
    /// Torus: tube radius.
    pub minor_radius: Option<f64>,
    /// Möbius strip: half its width (v ∈ [−w, w]).
    pub half_width: Option<f64>,
}

/// `[robot]`: a ball (disc) robot on the plane and surfaces, a rigid body of shapes in
/// `se2`/`se3`, a URDF arm in an `arm` space.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Radius of the ball robot (0 for a point); plane and surfaces.
    #[serde(default)]
    pub radius: f64,
    /// The rigid body's shapes in its own frame (`[[robot.shapes]]`); `se2`/`se3`.
    #[serde(default)]
    pub shapes: Vec<PlacedShape>,
    /// The arm's URDF, relative to the problem file; `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub urdf: Option<PathBuf>,
    /// The arm's SRDF (planning groups, allowed collisions), relative to the problem
    /// file; `arm`, optional.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub srdf: Option<PathBuf>,
    /// The planning group: an SRDF group name; `arm`. Without `group` and `joints`, every
    /// movable joint is planned for.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub group: Option<String>,
    /// The planning group as a list of joint names (instead of `group`); `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joints: Option<Vec<String>>,
    /// The link whose position stands for the arm: the `points` of results, and what
    /// modes are compared by (default: the group's tip — the SRDF chain's tip link, or the
    /// child link of the group's deepest joint); `arm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip: Option<String>,
    /// Collision model of the arm: `"convex-parts"` (default: boxes, cylinders and
    /// spheres as written, each mesh as its convex hull, the contacts of a concave mesh's
    /// hull confirmed on its convex parts), `"convex"` (hulls only; `"mesh"` is the
    /// same), `"exact"` (hulls confirmed on the triangle meshes), `"spheres"` (the
    /// spherized URDF's spheres).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// The spherized URDF for `model = "spheres"`, relative to the problem file (default:
    /// `<urdf name>_spherized.urdf` beside the URDF).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spherized: Option<PathBuf>,
    /// Positions of joints outside the planning group (default: 0, clamped into their
    /// limits), e.g. `hold = { panda_finger_joint1 = 0.035 }`; `arm`.
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub hold: std::collections::BTreeMap<String, f64>,
}

impl RobotSpec {
    /// The arm keys that are set (to refuse them in other spaces).
    fn arm_keys(&self) -> Vec<&'static str> {
        [
            ("urdf", self.urdf.is_some()),
            ("srdf", self.srdf.is_some()),
            ("group", self.group.is_some()),
            ("joints", self.joints.is_some()),
            ("tip", self.tip.is_some()),
            ("model", self.model.is_some()),
            ("spherized", self.spherized.is_some()),
            ("hold", !self.hold.is_empty()),
        ]
        .into_iter()
        .filter_map(|(k, set)| set.then_some(k))
        .collect()
    }
}

/// `[world]`: obstacles imported from other files (rigid bodies).
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorldSpec {
    /// A MoveIt planning-scene YAML (collision objects with primitives and poses),
    /// relative to the problem file.
    pub moveit_scene: Option<PathBuf>,
}

/// One `[[obstacles]]` entry: exactly one of the shapes.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// A disc on the plane.
    pub circle: Option<Circle>,
    /// A simple polygon on the plane.
    pub polygon: Option<Vec<[f64; 2]>>,
    /// A ball in 3-D (surfaces).
    pub ball: Option<Ball>,
}

/// `[query]`: start and goal in state coordinates.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuerySpec {
    /// Start state.
    pub start: Vec<f64>,
    /// Goal state.
    pub goal: Vec<f64>,
}

/// `[expect]`: facts about the scenario that tests hold it to.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Expect {
    /// The exact number of modes.
    pub modes: Option<usize>,
    /// At least this many modes (when the exact number is not known).
    pub modes_min: Option<usize>,
    /// At most this many modes (with `modes_min`, a range: e.g. when a local optimum
    /// beside the distinct classes is found from some seeds only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub modes_max: Option<usize>,
}

/// A typed problem for whichever space the file named.
pub enum AnyProblem {
    /// On the plane.
    Plane(Problem<Plane>),
    /// On the sphere.
    Sphere(Problem<Sphere>),
    /// On the torus.
    Torus(Problem<Torus>),
    /// On the Möbius strip.
    Mobius(Problem<Mobius>),
    /// On the Klein bottle.
    Klein(Problem<Klein>),
    /// A rigid body in the plane.
    Se2(Problem<Se2>),
    /// A rigid body in space.
    Se3(Problem<Se3>),
    /// A URDF arm (joint space of a planning group), its paths compared by where the end
    /// effector goes.
    Arm(Problem<Arm>),
}

impl AnyProblem {
    /// The problem's parameters.
    pub fn params(&self) -> &PlannerParams {
        crate::with_problem!(self, p => &p.params)
    }

    /// The problem's parameters, to change them before a run.
    pub fn params_mut(&mut self) -> &mut PlannerParams {
        crate::with_problem!(self, p => &mut p.params)
    }

    /// The problem's name.
    pub fn name(&self) -> &str {
        crate::with_problem!(self, p => &p.name)
    }

    /// The space kind.
    pub fn kind(&self) -> &'static str {
        crate::with_problem!(self, p => p.space.kind())
    }

    /// For arms, the names of the joints a state's coordinates are positions of.
    pub fn joint_names(&self) -> Option<Vec<String>> {
        match self {
            AnyProblem::Arm(p) => Some(super::arm_problem::joint_names(&p.space)),
            _ => None,
        }
    }
}

/// A problem with what its file says it is known to contain.
pub struct LoadedProblem {
    /// The typed problem.
    pub problem: AnyProblem,
    /// The file's `[expect]` table.
    pub expect: Expect,
    /// The file it came from, if any.
    pub path: Option<PathBuf>,
    /// What the problem looks like, for pictures and viewers.
    pub scene: Scene,
    /// Things the reader fixed and the user should know about (e.g. a non-unit quaternion
    /// normalized); the command-line tool prints them on stderr.
    pub warnings: Vec<String>,
}

/// Read and check a problem file.
pub fn load_problem(path: &Path) -> Result<LoadedProblem> {
    let text = super::read_text(path)?;
    let mut loaded = parse_problem(&text, path)?;
    loaded.path = Some(path.to_path_buf());
    Ok(loaded)
}

/// Parse problem-file text; `origin` names it in error messages.
///
/// ```
/// let text = r#"
/// name = "one-disc"
/// [space]
/// kind = "plane"
/// bounds = [[0.0, 10.0], [0.0, 10.0]]
/// [[obstacles]]
/// circle = { center = [5.0, 5.0], radius = 1.0 }
/// [query]
/// start = [0.5, 5.0]
/// goal = [9.5, 5.0]
/// "#;
/// let loaded = pathmodes::io::parse_problem(text, "inline".as_ref()).unwrap();
/// assert_eq!(loaded.problem.kind(), "plane");
/// let err = pathmodes::io::parse_problem("name = 1", "bad.toml".as_ref()).err().unwrap();
/// assert!(err.to_string().starts_with("bad.toml:"));
/// ```
pub fn parse_problem(text: &str, origin: &Path) -> Result<LoadedProblem> {
    let file: ProblemFile = toml::from_str(text).map_err(|e| Error::Parse {
        path: origin.to_path_buf(),
        message: e.to_string().trim_end().to_string(),
    })?;
    let expect = file.expect.clone();
    // Mesh files and scenes are named relative to the problem file.
    let base = origin
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let described = file.clone();
    let mut warnings = Vec::new();
    let problem = build(file, base, &mut warnings)?;
    let shapes = if matches!(
        problem,
        AnyProblem::Se2(_) | AnyProblem::Se3(_) | AnyProblem::Arm(_)
    ) {
        rigid_obstacles(&described, base, &mut Vec::new())?
    } else {
        Vec::new()
    };
    let mut scene = Scene::of_file(&described, shapes);
    crate::with_problem!(&problem, p => {
        scene.start_point = p.space.embed(&p.start);
        scene.goal_point = p.space.embed(&p.goal);
    });
    Ok(LoadedProblem {
        problem,
        expect,
        path: None,
        scene,
        warnings,
    })
}

pub(super) fn invalid(message: String) -> Error {
    Error::InvalidProblem { message }
}

fn build(file: ProblemFile, base: &Path, warnings: &mut Vec<String>) -> Result<AnyProblem> {
    let r = file.robot.radius;
    if !(r.is_finite() && r >= 0.0) {
        return Err(invalid(format!(
            "robot.radius must be a finite number ≥ 0, got {r}"
        )));
    }
    let kind = file.space.kind.as_str();
    let spec = &file.space;
    let allowed: &[&str] = match kind {
        "plane" => &["bounds"],
        "sphere" => &["radius"],
        "torus" => &["major_radius", "minor_radius"],
        "mobius" => &["radius", "half_width"],
        "klein" => &[],
        "se2" => &["bounds", "height", "rotation_weight"],
        "se3" => &["bounds", "rotation_weight"],
        "arm" => &[],
        _ => {
            return Err(Error::UnknownSpace {
                kind: kind.into(),
                known: SPACE_KINDS.into(),
            });
        }
    };
    let given = [
        ("bounds", spec.bounds.is_some()),
        ("radius", spec.radius.is_some()),
        ("major_radius", spec.major_radius.is_some()),
        ("minor_radius", spec.minor_radius.is_some()),
        ("half_width", spec.half_width.is_some()),
        ("height", spec.height.is_some()),
        ("rotation_weight", spec.rotation_weight.is_some()),
    ];
    for (key, present) in given {
        if present && !allowed.contains(&key) {
            return Err(invalid(format!(
                "space.{key} does not apply to a {kind} space (it takes: {})",
                if allowed.is_empty() {
                    "nothing".to_string()
                } else {
                    allowed.join(", ")
                }
            )));
        }
    }
    if kind == "arm" {
        if file.robot.radius != 0.0 || !file.robot.shapes.is_empty() {
            return Err(invalid(
                "robot.radius and robot.shapes are not for an arm; an arm is robot.urdf".into(),
            ));
        }
        let obstacles = rigid_obstacles(&file, base, warnings)?;
        return super::arm_problem::build_arm(file, base, obstacles, warnings).map(AnyProblem::Arm);
    }
    if let Some(key) = file.robot.arm_keys().first() {
        return Err(invalid(format!(
            "robot.{key} is for an arm (space.kind = \"arm\"), not a {kind} space"
        )));
    }
    let rigid = matches!(kind, "se2" | "se3");
    if rigid {
        if file.robot.radius != 0.0 {
            return Err(invalid(format!(
                "robot.radius is for the plane and surfaces; a {kind} robot is a list of [[robot.shapes]]"
            )));
        }
        return build_rigid(file, base, warnings);
    }
    if !file.robot.shapes.is_empty() {
        return Err(invalid(format!(
            "robot.shapes is for se2/se3; a {kind} robot is a ball: robot.radius"
        )));
    }
    if file.world.moveit_scene.is_some() {
        return Err(invalid(format!(
            "world.moveit_scene is for se2/se3, not a {kind} space"
        )));
    }
    if file.planner.motion == MotionCheck::Continuous {
        return Err(invalid(format!(
            "planner.motion = \"continuous\" is for se2/se3; a {kind} space checks motions discretely"
        )));
    }
    match kind {
        "plane" => {
            let bounds = bounds_of(kind, spec.bounds.as_deref(), 2)?;
            let space = Plane::new([bounds[0], bounds[1]])?;
            let world = plane_world(&file.obstacles, r)?;
            finish(file, space, world).map(AnyProblem::Plane)
        }
        "sphere" => {
            let space = Sphere::new(positive("space.radius", spec.radius.unwrap_or(1.0))?)?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Sphere)
        }
        "torus" => {
            let major = positive("space.major_radius", spec.major_radius.unwrap_or(1.0))?;
            let minor = positive("space.minor_radius", spec.minor_radius.unwrap_or(0.6))?;
            if minor >= major {
                return Err(invalid(format!(
                    "torus needs minor_radius < major_radius, got {minor} ≥ {major}"
                )));
            }
            let space = Torus::new(major, minor)?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Torus)
        }
        "mobius" => {
            let radius = positive("space.radius", spec.radius.unwrap_or(1.0))?;
            let w = positive("space.half_width", spec.half_width.unwrap_or(0.5))?;
            if w >= radius {
                return Err(invalid(format!(
                    "Möbius strip needs half_width < radius, got {w} ≥ {radius}"
                )));
            }
            let space = Mobius::new(radius, w)?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Mobius)
        }
        _ => {
            let space = Klein::new();
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Klein)
        }
    }
}

fn positive(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(format!(
            "{name} must be a positive finite number, got {v}"
        )))
    }
}

pub(super) fn finish<S, V>(file: ProblemFile, space: S, world: V) -> Result<Problem<S>>
where
    S: StateSpace,
    V: crate::validity::StateValidity<S::State> + 'static,
{
    let start = space
        .state_from_coordinates(&file.query.start)
        .map_err(|e| rename_state(e, "query.start"))?;
    let goal = space
        .state_from_coordinates(&file.query.goal)
        .map_err(|e| rename_state(e, "query.goal"))?;
    Problem::new(file.name, space, world, start, goal, file.planner)
}

fn rename_state(e: Error, what: &str) -> Error {
    match e {
        Error::Dimension {
            space,
            expected,
            got,
            ..
        } => Error::Dimension {
            what: what.into(),
            space,
            expected,
            got,
        },
        Error::InvalidProblem { message } => invalid(format!("{what}: {message}")),
        other => other,
    }
}

fn bounds_of(kind: &str, bounds: Option<&[[f64; 2]]>, axes: usize) -> Result<Vec<[f64; 2]>> {
    let example = if axes == 2 {
        "[[x_min, x_max], [y_min, y_max]]"
    } else {
        "[[x_min, x_max], [y_min, y_max], [z_min, z_max]]"
    };
    match bounds {
        None => Err(invalid(format!(
            "a {kind} space needs space.bounds = {example}"
        ))),
        Some(b) if b.len() != axes => Err(invalid(format!(
            "space.bounds of a {kind} space has {} axes, need {axes}: {example}",
            b.len()
        ))),
        Some(b) => Ok(b.to_vec()),
    }
}

/// Read `[[obstacles]]` tables as `T` (the space kind decides which type).
fn obstacle_tables<T: serde::de::DeserializeOwned>(tables: &[toml::Table]) -> Result<Vec<T>> {
    tables
        .iter()
        .enumerate()
        .map(|(i, t)| {
            T::deserialize(toml::Value::Table(t.clone()))
                .map_err(|e| invalid(format!("obstacles[{i}]: {}", e.to_string().trim_end())))
        })
        .collect()
}

fn build_rigid(file: ProblemFile, base: &Path, warnings: &mut Vec<String>) -> Result<AnyProblem> {
    let kind = file.space.kind.as_str();
    if file.robot.shapes.is_empty() {
        return Err(invalid(format!(
            "a {kind} robot needs at least one [[robot.shapes]] (e.g. type = \"box\", size = [1, 0.5, 0.2])"
        )));
    }
    let body = Arc::new(Body::from_specs(&file.robot.shapes, base)?);
    let obstacles = rigid_obstacles(&file, base, warnings)?;
    let world = Arc::new(World::from_specs(&obstacles, base)?);
    warnings.extend(body.notes().iter().map(|n| format!("robot.shapes: {n}")));
    warnings.extend(world.notes().iter().cloned());
    if kind == "se3" {
        for (what, c) in [
            ("query.start", &file.query.start),
            ("query.goal", &file.query.goal),
        ] {
            warnings.extend(quaternion_note(what, c));
        }
    }
    let weight = file.space.rotation_weight.unwrap_or_else(|| body.reach());
    if kind == "se2" {
        let b = bounds_of(kind, file.space.bounds.as_deref(), 2)?;
        let space = Se2::new([b[0], b[1]], file.space.height.unwrap_or(0.0), weight)?;
        let validity = RigidValidity::se2(&space, body, world);
        rigid_problem(file, space, validity).map(AnyProblem::Se2)
    } else {
        let b = bounds_of(kind, file.space.bounds.as_deref(), 3)?;
        let space = Se3::new([b[0], b[1], b[2]], weight)?;
        let validity = RigidValidity::se3(&space, body, world);
        rigid_problem(file, space, validity).map(AnyProblem::Se3)
    }
}

/// A rigid problem's obstacles: its `[[obstacles]]` and those of its MoveIt scene.
pub(super) fn rigid_obstacles(
    file: &ProblemFile,
    base: &Path,
    warnings: &mut Vec<String>,
) -> Result<Vec<PlacedShape>> {
    let mut obstacles: Vec<PlacedShape> = obstacle_tables(&file.obstacles)?;
    if let Some(scene) = &file.world.moveit_scene {
        let path = base.join(scene);
        let scene = crate::io::load_moveit_scene(&path)?;
        warnings.extend(
            scene
                .notes
                .iter()
                .map(|n| format!("{}: {n}", path.display())),
        );
        obstacles.extend(scene.obstacles);
    }
    Ok(obstacles)
}

/// The problem of a rigid body, with a continuous motion check (at the problem's own
/// resolution) when the file asks for one.
fn rigid_problem<S>(file: ProblemFile, space: S, validity: RigidValidity) -> Result<Problem<S>>
where
    S: StateSpace,
    RigidValidity: crate::validity::StateValidity<S::State>,
    ContinuousMotion: crate::validity::MotionValidity<S>,
{
    let continuous = file.planner.motion == MotionCheck::Continuous;
    let problem = finish(file, space, validity.clone())?;
    Ok(if continuous {
        let resolution = problem.motion.resolution();
        problem.with_motion(ContinuousMotion::new(validity, resolution))
    } else {
        problem
    })
}

/// A warning when the quaternion of an se3 state `[x, y, z, qx, qy, qz, qw]` is not of
/// unit length (the space normalizes it; a zero one is an error there).
fn quaternion_note(what: &str, c: &[f64]) -> Option<String> {
    let q = c.get(3..7)?;
    let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
    (n.is_finite() && n > 0.0 && (n - 1.0).abs() > 1e-6).then(|| {
        let unit: Vec<f64> = q.iter().map(|x| x / n).collect();
        format!("{what}: quaternion {q:?} has norm {n}; normalized to {unit:?}")
    })
}

fn one_shape(i: usize, o: &ObstacleSpec) -> Result<()> {
    let n = [o.circle.is_some(), o.polygon.is_some(), o.ball.is_some()]
        .iter()
        .filter(|&&b| b)
        .count();
    if n != 1 {
        return Err(invalid(format!(
            "obstacles[{i}] must have exactly one of: circle, polygon, ball (has {n})"
        )));
    }
    Ok(())
}

fn plane_world(tables: &[toml::Table], robot_radius: f64) -> Result<PlaneObstacles> {
    let obstacles: Vec<ObstacleSpec> = obstacle_tables(tables)?;
    let mut world = PlaneObstacles {
        robot_radius,
        ..Default::default()
    };
    let mut polygons = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        one_shape(i, o)?;
        if let Some(c) = o.circle {
            check_finite(i, &c.center)?;
            positive(&format!("obstacles[{i}].circle.radius"), c.radius)?;
            world.circles.push(c);
        } else if let Some(p) = &o.polygon {
            polygons.push(Polygon::new(p.clone()).map_err(|e| match e {
                Error::InvalidProblem { message } => invalid(format!("obstacles[{i}]: {message}")),
                other => other,
            })?);
        } else {
            return Err(invalid(format!(
                "obstacles[{i}]: a ball is a surface obstacle; the plane takes circle or polygon"
            )));
        }
    }
    world.polygons = polygons;
    Ok(world)
}

fn surface_world<S: StateSpace>(
    tables: &[toml::Table],
    robot_radius: f64,
    space: S,
) -> Result<SurfaceObstacles<S>> {
    let obstacles: Vec<ObstacleSpec> = obstacle_tables(tables)?;
    let mut balls = Vec::new();
    for (i, o) in obstacles.iter().enumerate() {
        one_shape(i, o)?;
        let Some(b) = o.ball else {
            return Err(invalid(format!(
                "obstacles[{i}]: a {} takes ball obstacles only",
                space.kind()
            )));
        };
        check_finite(i, &b.center)?;
        positive(&format!("obstacles[{i}].ball.radius"), b.radius)?;
        balls.push(b);
    }
    Ok(SurfaceObstacles {
        space,
        balls,
        robot_radius,
    })
}

fn check_finite(i: usize, c: &[f64]) -> Result<()> {
    if c.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(invalid(format!(
            "obstacles[{i}] has a non-finite centre {c:?}"
        )))
    }
}
