//! Problem files (TOML): the schema and its conversion into a typed [`Problem`].

use crate::error::{Error, Result};
use crate::problem::{PlannerParams, Problem};
use crate::space::{Klein, Mobius, Plane, Sphere, StateSpace, Torus};
use crate::validity::{Ball, Circle, PlaneObstacles, Polygon, SurfaceObstacles};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The space kinds a problem file can name.
pub const SPACE_KINDS: &str = "plane, sphere, torus, mobius, klein";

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
    /// Obstacles.
    #[serde(default)]
    pub obstacles: Vec<ObstacleSpec>,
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
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpaceSpec {
    /// One of [`SPACE_KINDS`].
    pub kind: String,
    /// Plane: `[[x_min, x_max], [y_min, y_max]]`.
    pub bounds: Option<[[f64; 2]; 2]>,
    /// Sphere radius; Möbius strip centre-line radius.
    pub radius: Option<f64>,
    /// Torus: distance from the centre to the tube's centre line.
    pub major_radius: Option<f64>,
    /// Torus: tube radius.
    pub minor_radius: Option<f64>,
    /// Möbius strip: half its width (v ∈ [−w, w]).
    pub half_width: Option<f64>,
}

/// `[robot]`: a ball (disc) robot.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Radius of the robot (0 for a point).
    #[serde(default)]
    pub radius: f64,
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
}

/// A problem with what its file says it is known to contain.
pub struct LoadedProblem {
    /// The typed problem.
    pub problem: AnyProblem,
    /// The file's `[expect]` table.
    pub expect: Expect,
    /// The file it came from, if any.
    pub path: Option<PathBuf>,
}

/// Read and check a problem file.
pub fn load_problem(path: &Path) -> Result<LoadedProblem> {
    let text = std::fs::read_to_string(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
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
    let problem = build(file)?;
    Ok(LoadedProblem {
        problem,
        expect,
        path: None,
    })
}

fn invalid(message: String) -> Error {
    Error::InvalidProblem { message }
}

fn build(file: ProblemFile) -> Result<AnyProblem> {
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
    match kind {
        "plane" => {
            let bounds = spec.bounds.ok_or_else(|| {
                invalid("a plane needs space.bounds = [[x_min, x_max], [y_min, y_max]]".into())
            })?;
            let space = Plane::new(bounds)?;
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

fn finish<S, V>(file: ProblemFile, space: S, world: V) -> Result<Problem<S>>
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

fn plane_world(obstacles: &[ObstacleSpec], robot_radius: f64) -> Result<PlaneObstacles> {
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
            polygons.push(
                Polygon::new(p.clone()).map_err(|e| invalid(format!("obstacles[{i}]: {e}")))?,
            );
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
    obstacles: &[ObstacleSpec],
    robot_radius: f64,
    space: S,
) -> Result<SurfaceObstacles<S>> {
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
