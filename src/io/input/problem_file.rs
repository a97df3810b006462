//! Problem files (TOML): reading one and building its typed [`Problem`].

use super::{AnyProblem, LoadedProblem};
use crate::collision::{Body, PlacedShape, World};
use crate::error::{Error, Result, invalid};
use crate::problem::{MotionCheck, Problem};
use crate::space::{Klein, StateSpace};
use crate::spec::{ObstacleSpec, ProblemFile, Scene, SpaceSpec, positive};
use crate::validity::{ContinuousMotion, PlaneObstacles, Polygon, RigidValidity, SurfaceObstacles};
use std::path::Path;
use std::sync::Arc;

/// Read and check a problem file.
pub fn load_problem(path: &Path) -> Result<LoadedProblem> {
    let text = crate::io::read_text(path)?;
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
    let r = file.robot.radius;
    if !(r.is_finite() && r >= 0.0) {
        return Err(invalid(format!(
            "robot.radius must be a finite number ≥ 0, got {r}"
        )));
    }
    // The kind and its keys first, then what the robot may be in it, then the space's
    // numbers (the order in which a file's mistakes are reported).
    check_robot(&file, SpaceSpec::kind_of(&file.space)?)?;
    let space = SpaceSpec::from_table(&file.space)?;
    let described = file.clone();
    let mut warnings = Vec::new();
    let problem = build(file, &space, base, &mut warnings)?;
    let shapes = if matches!(
        problem,
        AnyProblem::Se2(_) | AnyProblem::Se3(_) | AnyProblem::Arm(_)
    ) {
        rigid_obstacles(&described, base, &mut Vec::new())?
    } else {
        Vec::new()
    };
    let mut scene = Scene::of_file(&described, space, shapes);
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

/// The problem of `file` in `space` (the file's `[space]`, read).
fn build(
    file: ProblemFile,
    space: &SpaceSpec,
    base: &Path,
    warnings: &mut Vec<String>,
) -> Result<AnyProblem> {
    let r = file.robot.radius;
    match space {
        SpaceSpec::Plane(spec) => {
            let space = spec.build()?;
            let world = plane_world(&file.obstacles, r)?;
            finish(file, space, world).map(AnyProblem::Plane)
        }
        SpaceSpec::Sphere(spec) => {
            let space = spec.build()?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Sphere)
        }
        SpaceSpec::Torus(spec) => {
            let space = spec.build()?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Torus)
        }
        SpaceSpec::Mobius(spec) => {
            let space = spec.build()?;
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Mobius)
        }
        SpaceSpec::Klein => {
            let space = Klein::new();
            let world = surface_world(&file.obstacles, r, space.clone())?;
            finish(file, space, world).map(AnyProblem::Klein)
        }
        SpaceSpec::Se2(spec) => {
            let (body, world) = rigid_parts(&file, space, base, warnings)?;
            let space = spec.build(body.reach())?;
            let validity = RigidValidity::se2(&space, body, world);
            rigid_problem(file, space, validity).map(AnyProblem::Se2)
        }
        SpaceSpec::Se3(spec) => {
            let (body, world) = rigid_parts(&file, space, base, warnings)?;
            let space = spec.build(body.reach())?;
            let validity = RigidValidity::se3(&space, body, world);
            rigid_problem(file, space, validity).map(AnyProblem::Se3)
        }
        SpaceSpec::Arm => {
            let obstacles = rigid_obstacles(&file, base, warnings)?;
            super::arm_problem::build_arm(file, base, obstacles, warnings).map(AnyProblem::Arm)
        }
    }
}

/// The `[robot]`, `[world]` and `planner.motion` keys that do not apply to a `kind`
/// space.
fn check_robot(file: &ProblemFile, kind: &str) -> Result<()> {
    if kind == "arm" {
        if file.robot.radius != 0.0 || !file.robot.shapes.is_empty() {
            return Err(invalid(
                "robot.radius and robot.shapes are not for an arm; an arm is robot.urdf".into(),
            ));
        }
        return Ok(());
    }
    if let Some(key) = file.robot.arm_keys().first() {
        return Err(invalid(format!(
            "robot.{key} is for an arm (space.kind = \"arm\"), not a {kind} space"
        )));
    }
    if matches!(kind, "se2" | "se3") {
        if file.robot.radius != 0.0 {
            return Err(invalid(format!(
                "robot.radius is for the plane and surfaces; a {kind} robot is a list of [[robot.shapes]]"
            )));
        }
        return Ok(());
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
    Ok(())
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

/// The body and the world of a rigid-body problem (`se2`/`se3`).
fn rigid_parts(
    file: &ProblemFile,
    space: &SpaceSpec,
    base: &Path,
    warnings: &mut Vec<String>,
) -> Result<(Arc<Body>, Arc<World>)> {
    let kind = space.kind();
    if file.robot.shapes.is_empty() {
        return Err(invalid(format!(
            "a {kind} robot needs at least one [[robot.shapes]] (e.g. type = \"box\", size = [1, 0.5, 0.2])"
        )));
    }
    let body = Arc::new(Body::from_specs(&file.robot.shapes, base)?);
    let obstacles = rigid_obstacles(file, base, warnings)?;
    let world = Arc::new(World::from_specs(&obstacles, base)?);
    warnings.extend(body.notes().iter().map(|n| format!("robot.shapes: {n}")));
    warnings.extend(world.notes().iter().cloned());
    if let SpaceSpec::Se3(_) = space {
        for (what, c) in [
            ("query.start", &file.query.start),
            ("query.goal", &file.query.goal),
        ] {
            warnings.extend(quaternion_note(what, c));
        }
    }
    Ok((body, world))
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
        let scene = super::moveit_scene::load_moveit_scene(&path)?;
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
