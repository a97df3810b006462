//! Problem files (TOML): reading one and building its typed [`Problem`](crate::problem::Problem)
//! (each kind's [`build`](crate::spec::SpaceKind::build), with this module's readers of
//! the other files a problem file names).

use super::{AnyProblem, LoadedProblem};
use crate::collision::PlacedShape;
use crate::error::{Error, Result, invalid};
use crate::problem::Problem;
use crate::space::{Arm, StateSpace};
use crate::spec::{
    BuildContext, FileReaders, ProblemFile, RobotRule, Scene, SpaceSpec, rigid_obstacles,
};
use std::path::Path;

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
    let kind = SpaceSpec::kind_info(&file.space)?;
    kind.robot.check(&file, kind.name)?;
    let space = SpaceSpec::from_table(&file.space)?;
    let described = file.clone();
    let mut warnings = Vec::new();
    let mut cx = BuildContext {
        base,
        warnings: &mut warnings,
        files: &Readers,
    };
    let problem = AnyProblem::build(&space, file, &mut cx)?;
    let shapes = if kind.robot == RobotRule::Ball {
        Vec::new()
    } else {
        let mut notes = Vec::new();
        let mut cx = BuildContext {
            base,
            warnings: &mut notes,
            files: &Readers,
        };
        rigid_obstacles(&described, &mut cx)?
    };
    let mut scene = Scene::of_file(&described, space, shapes);
    crate::with_problem!(&problem, p => {
        scene.start_point = p.space.embed(&p.start);
        scene.goal_point = p.space.embed(&p.goal);
    });
    // Results that take the scene as it is (compress) record ε and ε_E resolved, as runs do.
    scene.params = problem.resolved_params();
    Ok(LoadedProblem {
        problem,
        expect,
        path: None,
        scene,
        warnings,
    })
}

/// The readers of the files a problem file names: MoveIt scenes and arm robots.
struct Readers;

impl FileReaders for Readers {
    fn moveit_scene(&self, path: &Path) -> Result<(Vec<PlacedShape>, Vec<String>)> {
        let scene = super::moveit_scene::load_moveit_scene(path)?;
        Ok((scene.obstacles, scene.notes))
    }

    fn arm_problem(
        &self,
        file: ProblemFile,
        base: &Path,
        obstacles: Vec<PlacedShape>,
        warnings: &mut Vec<String>,
    ) -> Result<Problem<Arm>> {
        super::arm_problem::build_arm(file, base, obstacles, warnings)
    }
}
