//! Loading the repository's Panda and UR5 and MotionBenchMaker start states for the arm tests.
#![allow(dead_code)]

use pathmodes::collision::World;
use pathmodes::io::load_moveit_scene;
use pathmodes::robot::{ArmGroup, CollisionModel, Robot, RobotCollider, Srdf};
use pathmodes::space::Arm;
use pathmodes::validity::ArmValidity;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A robot of `robots/`: its folder, URDF, SRDF and planning group.
pub struct TestRobot {
    pub dir: PathBuf,
    pub robot: Arc<Robot>,
    pub srdf: Srdf,
    pub group: ArmGroup,
}

/// `panda` (group `panda_arm`) or `ur5` (group `manipulator`) from `robots/`.
pub fn test_robot(name: &str) -> TestRobot {
    let dir = super::data(&format!("robots/{name}"));
    let robot = Arc::new(Robot::from_urdf_file(&dir.join(format!("{name}.urdf"))).unwrap());
    let srdf = Srdf::from_file(&dir.join(format!("{name}.srdf"))).unwrap();
    let group_name = if name == "panda" {
        "panda_arm"
    } else {
        "manipulator"
    };
    let group = ArmGroup::from_srdf(&robot, &srdf, group_name).unwrap();
    TestRobot {
        dir,
        robot,
        srdf,
        group,
    }
}

impl TestRobot {
    /// The collider of `model` (spheres from `<name>_spherized.urdf`).
    pub fn collider(&self, model: CollisionModel) -> RobotCollider {
        match model {
            CollisionModel::Spheres => {
                let name = self.dir.file_name().unwrap().to_string_lossy().to_string();
                let spheres =
                    Robot::from_urdf_file(&self.dir.join(format!("{name}_spherized.urdf")))
                        .unwrap();
                RobotCollider::with_geometry(&self.robot, &spheres, model, Some(&self.srdf))
                    .unwrap()
            }
            _ => RobotCollider::new(&self.robot, model, Some(&self.srdf)).unwrap(),
        }
    }

    /// The checker of the group among `world`, other joints held at `template`.
    pub fn validity(
        &self,
        collider: Arc<RobotCollider>,
        world: World,
        template: Vec<f64>,
    ) -> ArmValidity {
        let arm = Arm::new(self.robot.clone(), self.group.clone())
            .unwrap()
            .with_template(template)
            .unwrap();
        ArmValidity::new(Arc::new(arm), collider, Arc::new(world))
    }

    /// A full configuration from joint name/position pairs (fixed joints, such as the
    /// Panda's fingers, are skipped; missing ones are 0).
    pub fn configuration(&self, names: &[String], positions: &[f64]) -> Vec<f64> {
        let base = self.robot.neutral_configuration();
        self.robot
            .configuration_from_pairs(names, positions, &base)
            .unwrap()
    }
}

/// The start joint state of a MotionBenchMaker request (names, positions).
pub fn start_state(request: &Path) -> (Vec<String>, Vec<f64>) {
    #[derive(serde::Deserialize)]
    struct Request {
        start_state: Start,
    }
    #[derive(serde::Deserialize)]
    struct Start {
        joint_state: Joints,
    }
    #[derive(serde::Deserialize)]
    struct Joints {
        name: Vec<String>,
        position: Vec<f64>,
    }
    let text = std::fs::read_to_string(request).unwrap();
    let r: Request =
        serde_yaml_ng::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", request.display()));
    (
        r.start_state.joint_state.name,
        r.start_state.joint_state.position,
    )
}

/// The world of a MotionBenchMaker scene file.
pub fn scene_world(scene: &Path) -> World {
    let scene = load_moveit_scene(scene).unwrap();
    World::from_specs(&scene.obstacles, Path::new(".")).unwrap()
}

/// Every `(scene, request)` pair of the robot's MotionBenchMaker problems, sorted.
pub fn mbm_problems(robot: &str) -> Vec<(String, PathBuf, PathBuf)> {
    let root = super::data(&format!("mbm/{robot}"));
    let mut out = Vec::new();
    let mut scenarios: Vec<PathBuf> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    scenarios.sort();
    for dir in scenarios {
        let scenario = dir.file_name().unwrap().to_string_lossy().to_string();
        for i in 1..=100 {
            let scene = dir.join(format!("scene{i:04}.yaml"));
            let request = dir.join(format!("request{i:04}.yaml"));
            if scene.exists() && request.exists() {
                out.push((scenario.clone(), scene, request));
            }
        }
    }
    out
}

/// `problem` run with its own parameters as `edit` changes them.
pub fn run_with(
    problem: &pathmodes::io::AnyProblem,
    edit: impl FnOnce(&mut pathmodes::problem::PlannerParams),
) -> pathmodes::modes::ModeSet {
    let mut params = problem.params().clone();
    edit(&mut params);
    problem
        .run(&pathmodes::pipeline::RunOptions {
            params: Some(params),
            ..Default::default()
        })
        .unwrap()
}

/// `problem` run for 1 s on its default model; asserts that the result says it searched
/// on the spheres and certified on `convex-parts`, and found at least one mode.
pub fn certified_run(problem: &pathmodes::io::AnyProblem, what: &str) -> pathmodes::modes::ModeSet {
    let set = run_with(problem, |p| p.time_limit = Some(1.0));
    let collision = set
        .collision
        .as_ref()
        .expect("an arm result says its models");
    assert_eq!(collision.searched, "spheres", "{what}");
    assert_eq!(
        collision.certified.as_deref(),
        Some("convex-parts"),
        "{what}"
    );
    assert!(!set.modes.is_empty(), "{what}: no mode");
    set
}

/// Every mode of `set` is free on `meshes` (a problem of the same files on a mesh model),
/// state by state and segment by segment.
pub fn assert_modes_free(
    meshes: &pathmodes::problem::Problem<Arm>,
    set: &pathmodes::modes::ModeSet,
    what: &str,
) {
    use pathmodes::space::StateSpace;
    for (k, mode) in set.modes.iter().enumerate() {
        let states: Vec<_> = mode
            .states
            .iter()
            .map(|c| meshes.space.state_from_coordinates(c).unwrap())
            .collect();
        assert!(
            meshes.check_path(&states),
            "{what}: mode {k} collides with the meshes: {:?}",
            pathmodes::modes::first_collision(meshes, &states)
        );
    }
}
