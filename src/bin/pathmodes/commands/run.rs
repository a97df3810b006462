//! `pathmodes run FILE` (or `run --urdf U --scene S --request R`) and the default demo.

use super::report::print_mode_table;
use crate::cli::RunArgs;
use anyhow::Context;
use pathmodes::io::{
    ArmRobot, LoadedProblem, RobotFiles, load_problem, parse_problem, write_atomic,
};
use pathmodes::{Estimator, ModeSet, with_problem};

/// The default demo problem: the paper's punctured sphere.
const DEMO: &str = include_str!("../../../../worlds/sphere.toml");

/// `pathmodes run`.
pub fn run(args: RunArgs) -> anyhow::Result<()> {
    let mut loaded = load(&args)?;
    let params = loaded.problem.params_mut();
    if let Some(seed) = args.seed {
        params.seed = seed;
    }
    if let Some(t) = args.time_limit {
        params.time_limit = Some(t);
    }
    if let Some(r) = args.max_cost_ratio {
        params.max_cost_ratio = Some(r);
    }
    params.validate()?;
    let mut set = estimate(&loaded.problem);
    set.scene = Some(loaded.scene.clone());
    print_mode_table(&set);
    if let Some(out) = args.json {
        let text = serde_json::to_string_pretty(&set).context("serializing the result")?;
        write_atomic(&out, text.as_bytes())?;
    }
    Ok(())
}

/// The problem of a problem file, or of `--urdf` with MoveIt's scene and request.
fn load(args: &RunArgs) -> anyhow::Result<LoadedProblem> {
    match (&args.file, &args.urdf, &args.scene, &args.request) {
        (Some(file), _, _, _) => Ok(load_problem(file)?),
        (None, Some(urdf), Some(scene), Some(request)) => {
            let files = RobotFiles::with_urdf(urdf.clone(), args.srdf.clone());
            let robot = ArmRobot::load(&files, args.model.as_deref())?;
            Ok(robot.moveit_problem(scene, request, args.group.as_deref())?)
        }
        // clap requires FILE or --urdf with --scene and --request.
        _ => anyhow::bail!("give a problem file, or --urdf with --scene and --request"),
    }
}

/// Run the estimator on any problem and summarize (with the joint names of an arm).
pub fn estimate(problem: &pathmodes::io::AnyProblem) -> ModeSet {
    let mut set = with_problem!(problem, p => Estimator::new(p).run().to_mode_set(p));
    set.joint_names = problem.joint_names();
    set
}

/// `pathmodes` with no arguments.
pub fn demo() -> anyhow::Result<()> {
    println!("pathmodes demo: the punctured sphere of Orthey et al. (worlds/sphere.toml)");
    println!("run `pathmodes --help` for the commands\n");
    let loaded = parse_problem(DEMO, "worlds/sphere.toml".as_ref())?;
    let set = estimate(&loaded.problem);
    print_mode_table(&set);
    Ok(())
}
