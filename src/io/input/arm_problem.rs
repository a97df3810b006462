//! Arm problems: a URDF robot, a planning group, the joints held outside it, a world of
//! obstacles, and a start and goal over the group's joints — from a problem file
//! (`[space] kind = "arm"`) or from MoveIt files (a planning scene and a motion-plan
//! request).

use super::arm_model::ArmModel;
use super::arm_query::{ArmQuery, query_from_request};
use super::moveit_request::load_moveit_request;
use super::moveit_scene::load_moveit_scene;
use super::{AnyProblem, LoadedProblem, RobotFiles};
use crate::collision::{PlacedShape, World};
use crate::error::{Error, Result, invalid};
use crate::problem::{MotionCheck, PlannerParams, Problem};
use crate::robot::{ArmGroup, Robot, Srdf};
use crate::space::{Arm, StateSpace};
use crate::spec::{ArmSpec, ProblemFile, RobotSpec, Scene, SpaceSpec};
use crate::validity::{ArmValidity, RakeMotion};
use std::path::Path;
use std::sync::Arc;

/// A robot loaded once (kinematics, SRDF, collision model) to make many problems.
pub struct ArmRobot {
    files: RobotFiles,
    robot: Arc<Robot>,
    srdf: Option<Srdf>,
    model: ArmModel,
}

impl ArmRobot {
    /// Load the robot of `files` with collision model `model` (`"convex-parts"` when `None`;
    /// see [`RobotSpec::model`]).
    pub fn load(files: &RobotFiles, model: Option<&str>) -> Result<Self> {
        let robot = Arc::new(Robot::from_urdf_file(&files.urdf)?);
        let srdf = files.srdf.as_deref().map(Srdf::from_file).transpose()?;
        let model = ArmModel::load(&robot, srdf.as_ref(), files, model)?;
        Ok(Self {
            files: files.clone(),
            robot,
            srdf,
            model,
        })
    }

    /// The robot's kinematic tree.
    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// The name of the collision model the search runs on (`"convex-parts"`,
    /// `"convex"`, `"exact"`, `"spheres"`, `"spheres-scalar"`).
    pub fn model_name(&self) -> &'static str {
        self.model.name()
    }

    /// The model that certifies the returned modes: `Some("convex-parts")` when no model
    /// was named and the robot has a spherized URDF (the search runs on its spheres),
    /// else `None` (modes are returned as searched).
    pub fn certified_by(&self) -> Option<&'static str> {
        self.model.certified_by()
    }

    /// The planning group: the SRDF group `group`, or the list of joints `joints`, or
    /// (neither) the SRDF's only group or else every movable joint.
    pub fn group(&self, group: Option<&str>, joints: Option<&[String]>) -> Result<ArmGroup> {
        match (group, joints, &self.srdf) {
            (Some(_), Some(_), _) => Err(invalid(
                "give the planning group as robot.group or as robot.joints, not both".into(),
            )),
            (Some(name), None, Some(srdf)) => ArmGroup::from_srdf(&self.robot, srdf, name),
            (Some(name), None, None) => Err(invalid(format!(
                "planning group {name:?} needs the robot's SRDF (robot.srdf or --srdf)"
            ))),
            (None, Some(joints), _) => ArmGroup::from_joint_names(&self.robot, joints),
            (None, None, Some(srdf)) if srdf.groups.len() == 1 => {
                ArmGroup::from_srdf(&self.robot, srdf, &srdf.groups[0].name)
            }
            (None, None, _) => Ok(ArmGroup::all(&self.robot)),
        }
    }

    /// The problem of MoveIt files: obstacles from the planning scene, start from the
    /// request's start state, goal from its joint constraints, planning group `group` (or
    /// the request's `group_name`); movable joints outside the group are held at the
    /// request's start values (0 where it gives none).
    pub fn moveit_problem(
        &self,
        scene: &Path,
        request: &Path,
        group: Option<&str>,
    ) -> Result<LoadedProblem> {
        let world = load_moveit_scene(scene)?;
        let req = load_moveit_request(request)?;
        let name = group.or(req.group_name.as_deref());
        let group = self.group(name, None)?;
        let mut query = query_from_request(&self.robot, &group, &req).map_err(|e| match e {
            Error::InvalidProblem { message } => Error::Parse {
                path: request.to_path_buf(),
                message,
            },
            other => other,
        })?;
        let mut warnings = self.model.notes().to_vec();
        warnings.extend(query.fit_to_limits(&self.robot, &group)?);
        let problem_name = request
            .file_stem()
            .map_or_else(|| "moveit".to_string(), |s| s.to_string_lossy().into());
        let params = PlannerParams::default();
        let spec = RobotSpec {
            urdf: Some(self.files.urdf.clone()),
            srdf: self.files.srdf.clone(),
            group: Some(group.name.clone()),
            model: self.model.explicit_name().map(Into::into),
            hold: query.held(&self.robot, &group),
            ..Default::default()
        };
        let (problem, moved) = self.problem_with_warning(
            &problem_name,
            group,
            &query,
            world.obstacles.clone(),
            params.clone(),
        )?;
        warnings.extend(moved);
        let resolved = problem.resolved_params();
        let scene = arm_scene(&problem, spec, world.obstacles, &query, resolved);
        Ok(LoadedProblem {
            problem: AnyProblem::Arm(problem),
            expect: Default::default(),
            path: None,
            scene,
            warnings,
        })
    }

    /// The problem of moving `group` from `query.start` to `query.goal` among
    /// `obstacles`, the other joints held at `query.template`.
    pub fn problem(
        &self,
        name: &str,
        group: ArmGroup,
        query: &ArmQuery,
        obstacles: Vec<PlacedShape>,
        params: PlannerParams,
    ) -> Result<Problem<Arm>> {
        self.problem_with_warning(name, group, query, obstacles, params)
            .map(|(p, _)| p)
    }

    /// [`ArmRobot::problem`], with the warning of a search moved off the spheres (see
    /// `arm_problem`).
    fn problem_with_warning(
        &self,
        name: &str,
        group: ArmGroup,
        query: &ArmQuery,
        obstacles: Vec<PlacedShape>,
        params: PlannerParams,
    ) -> Result<(Problem<Arm>, Option<String>)> {
        let world = Arc::new(World::from_specs(&obstacles, Path::new("."))?);
        let space = self
            .model
            .space(&self.robot, group, query.template.clone())?;
        let start = space
            .state_from_coordinates(&query.start)
            .map_err(|e| e.of_state("start"))?;
        let goal = space
            .state_from_coordinates(&query.goal)
            .map_err(|e| e.of_state("goal"))?;
        arm_problem(name, &self.model, space, world, start, goal, params)
    }
}

/// The problem on `model` among `world`: its motions checked on the SIMD sphere path
/// when its states are ([`RakeMotion`]; the same states at the same resolution as the
/// default validator), and its collision models named, with the certifier of its modes
/// when the model has one (segments at the problem's resolution).
///
/// A default sphere search whose start or goal the spheres call in collision while the
/// certifying meshes call it free (the spheres are not a bound: a folded UR5's forearm
/// and wrist spheres overlap) searches on the meshes instead, uncertified, as a problem
/// without a spherized URDF would; the warning says so.
fn arm_problem(
    name: impl Into<String>,
    model: &ArmModel,
    space: Arm,
    world: Arc<World>,
    start: Vec<f64>,
    goal: Vec<f64>,
    params: PlannerParams,
) -> Result<(Problem<Arm>, Option<String>)> {
    let name = name.into();
    let validity: ArmValidity = model.validity(&space, world.clone())?;
    let simd = validity.simd().cloned();
    let problem = match Problem::new(
        name.clone(),
        space.clone(),
        validity,
        start.clone(),
        goal.clone(),
        params.clone(),
    ) {
        Ok(problem) => problem,
        Err(e) => {
            let hit = match &e {
                Error::InCollision { what, obstacle, .. } => Some((what.clone(), obstacle.clone())),
                _ => None,
            };
            let meshes = model.certifying_validity(&space, world);
            let (Some((what, obstacle)), Some(meshes), Some(searched)) =
                (hit, meshes, model.certified_by())
            else {
                return Err(e);
            };
            let problem = Problem::new(name, space, meshes, start, goal, params)?
                .with_collision_models(searched, None)?;
            let warning = format!(
                "the {what} is in collision on the {} model ({obstacle}) but free on {searched}: \
                 searching on {searched}, uncertified",
                model.name()
            );
            return Ok((problem, Some(warning)));
        }
    };
    let resolution = problem.motion.resolution();
    let problem = match simd {
        Some(simd) => problem.with_motion(RakeMotion::new(simd, resolution)),
        None => problem,
    };
    let certifier = model.certifier(&problem.space, world, resolution);
    Ok((
        problem.with_collision_models(model.name(), certifier)?,
        None,
    ))
}

/// The scene of an arm problem (for results and viewers).
fn arm_scene(
    problem: &Problem<Arm>,
    robot: RobotSpec,
    shapes: Vec<PlacedShape>,
    query: &ArmQuery,
    params: PlannerParams,
) -> Scene {
    Scene {
        space: Some(SpaceSpec::Arm(ArmSpec)),
        robot,
        shapes,
        start: query.start.clone(),
        goal: query.goal.clone(),
        start_point: problem.space.embed(&problem.start),
        goal_point: problem.space.embed(&problem.goal),
        params,
        ..Default::default()
    }
}

/// The problem of an `arm` problem file (paths relative to `base`, the file's folder).
pub(super) fn build_arm(
    file: ProblemFile,
    base: &Path,
    obstacles: Vec<PlacedShape>,
    warnings: &mut Vec<String>,
) -> Result<Problem<Arm>> {
    if file.planner.motion == MotionCheck::Continuous {
        return Err(invalid(
            "planner.motion = \"continuous\" is for se2/se3; an arm checks motions discretely"
                .into(),
        ));
    }
    let spec = &file.robot;
    let urdf = spec
        .urdf
        .as_ref()
        .ok_or_else(|| invalid("an arm needs robot.urdf = \"path/to/robot.urdf\"".into()))?;
    let mut files =
        RobotFiles::with_urdf(base.join(urdf), spec.srdf.as_ref().map(|p| base.join(p)));
    if let Some(s) = &spec.spherized {
        files.spherized = Some(base.join(s));
    }
    let robot = ArmRobot::load(&files, spec.model.as_deref())?;
    let mut group = robot.group(spec.group.as_deref(), spec.joints.as_deref())?;
    if let Some(tip) = &spec.tip {
        group.tip = robot.robot.link_index(tip).ok_or_else(|| {
            invalid(format!(
                "robot.tip: robot {:?} has no link {tip:?}",
                robot.robot.name()
            ))
        })?;
    }
    let mut query = ArmQuery::from_file(
        &robot.robot,
        &group,
        &spec.hold,
        &file.query.start,
        &file.query.goal,
    )?;
    warnings.extend(robot.model.notes().iter().cloned());
    warnings.extend(query.fit_to_limits(&robot.robot, &group)?);
    // The world's mesh obstacles are relative to the problem file.
    let world_base = base.to_path_buf();
    let world = Arc::new(World::from_specs(&obstacles, &world_base)?);
    let mut space = robot
        .model
        .space(&robot.robot, group, query.template.clone())?;
    if let Some(links) = &file.planner.keypoints {
        space = space.with_keypoints(links)?;
    }
    let start = space
        .state_from_coordinates(&query.start)
        .map_err(|e| e.of_state("query.start"))?;
    let goal = space
        .state_from_coordinates(&query.goal)
        .map_err(|e| e.of_state("query.goal"))?;
    let (problem, moved) = arm_problem(
        file.name,
        &robot.model,
        space,
        world,
        start,
        goal,
        file.planner,
    )?;
    warnings.extend(moved);
    Ok(problem)
}
