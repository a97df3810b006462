//! `pathmodes run FILE` (or `run --urdf U --scene S --request R`) and the default demo.

use super::report::print_mode_table;
use crate::cli::RunArgs;
use crate::interrupt;
use crate::progress::Bars;
use anyhow::Context;
use pathmodes::io::mcap::{McapProfile, write_mcap_profile};
use pathmodes::io::{AnyProblem, load_problem, parse_problem, write_atomic};
use pathmodes::io::{ArmRobot, LoadedProblem, RobotFiles};
use pathmodes::spec::Scene;
use pathmodes::{ModeSet, RunOptions, Termination};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// The default demo problem: the paper's punctured sphere.
const DEMO: &str = include_str!("../../../../worlds/sphere.toml");

/// `pathmodes run`.
pub fn run(args: RunArgs, quiet: bool) -> anyhow::Result<()> {
    let loaded = load(&args)?;
    let (set, max_failures) = run_loaded(loaded, &args, quiet)?;
    outcome(&set, max_failures, args.json.as_deref())
}

/// The pipeline of `run` on a loaded problem (the demo runs it too): overrides from the
/// command line, the estimator, class labels, the table, and the files asked for. Returns
/// the result and the problem's M for [`outcome`].
fn run_loaded(
    mut loaded: LoadedProblem,
    args: &RunArgs,
    quiet: bool,
) -> anyhow::Result<(ModeSet, u64)> {
    let interrupt = interrupt::install();
    for w in &loaded.warnings {
        eprintln!("warning: {w}");
    }
    let params = loaded.problem.params_mut();
    set_planner_keys(params, &args.planner)?;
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
    let bars = Bars::new(quiet);
    bars.start(loaded.problem.name());
    let set = estimate(
        &loaded.problem,
        Some(loaded.scene.clone()),
        &interrupt,
        &bars,
    )?;
    bars.finish();
    for w in set.collision.iter().flat_map(|c| &c.warnings) {
        eprintln!("warning: {w}");
    }
    print_mode_table(&set);
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&set).context("serializing the result")?;
        write_atomic(out, text.as_bytes())?;
    }
    super::render::write_pictures(&set, args.svg.as_deref(), args.png.as_deref())?;
    if let Some(out) = &args.mcap {
        write_mcap_profile(&set, out, args.mcap_profile)?;
    }
    Ok((set, loaded.problem.max_failures()))
}

/// Run any problem with its own parameters through the library's pipeline
/// ([`AnyProblem::run`]: scene, labels, joint names), stopping when `interrupt` is raised,
/// with progress on `bars`.
pub fn estimate(
    problem: &AnyProblem,
    scene: Option<Scene>,
    interrupt: &Arc<AtomicBool>,
    bars: &Bars,
) -> pathmodes::Result<ModeSet> {
    let progress = bars.estimator();
    problem.run(&RunOptions {
        params: None,
        scene,
        interrupt: Some(Arc::clone(interrupt)),
        progress: Some(&progress),
    })
}

/// The error a finished run ends with: none when it found modes or stopped at a limit,
/// [`pathmodes::Error::Interrupted`] after Ctrl-C, [`pathmodes::Error::NoPath`] when the
/// roadmap converged without connecting start and goal.
pub fn outcome(
    set: &ModeSet,
    max_failures: u64,
    written: Option<&std::path::Path>,
) -> anyhow::Result<()> {
    match set.termination {
        Termination::Interrupted => {
            let saved = match written {
                Some(path) => format!("; written to {}", path.display()),
                None => String::new(),
            };
            Err(pathmodes::Error::Interrupted {
                what: format!(
                    "stopped after {:.3} s with the {} modes found so far{saved}",
                    set.time_s,
                    set.modes.len()
                ),
            }
            .into())
        }
        Termination::Converged if set.modes.is_empty() => Err(pathmodes::Error::NoPath {
            problem: set.problem.clone(),
            failures: max_failures,
            vertices: set.roadmap.vertices,
        }
        .into()),
        _ => Ok(()),
    }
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

/// The picture the demo writes in the current folder.
pub const DEMO_PICTURE: &str = "pathmodes-demo.png";

/// `pathmodes` with no arguments: `run worlds/sphere.toml --png pathmodes-demo.png` on the
/// built-in copy of the punctured sphere (the same pipeline as `run`, class labels
/// included).
pub fn demo(quiet: bool) -> anyhow::Result<()> {
    println!("pathmodes demo: the punctured sphere of Orthey et al. (worlds/sphere.toml)");
    println!("run `pathmodes --help` for the commands\n");
    let loaded = parse_problem(DEMO, "worlds/sphere.toml".as_ref())?;
    let args = RunArgs {
        file: None,
        seed: None,
        time_limit: None,
        max_cost_ratio: None,
        planner: Vec::new(),
        json: None,
        mcap: None,
        mcap_profile: McapProfile::default(),
        svg: None,
        png: Some(DEMO_PICTURE.into()),
        threads: None,
        urdf: None,
        srdf: None,
        scene: None,
        request: None,
        group: None,
        model: None,
    };
    let (set, max_failures) = run_loaded(loaded, &args, quiet)?;
    // Also after an interrupted run: the picture holds the modes found so far.
    println!("\npicture of the modes written to {DEMO_PICTURE} (in the current folder)");
    outcome(&set, max_failures, None)
}

/// Apply `KEY=VALUE` settings (`--planner`) to `params`, each as the problem file's
/// `[planner]` table would give it: an unknown key or a wrong type is an error naming it.
pub(crate) fn set_planner_keys(
    params: &mut pathmodes::problem::PlannerParams,
    settings: &[String],
) -> anyhow::Result<()> {
    if settings.is_empty() {
        return Ok(());
    }
    let mut table = toml::Table::try_from(&*params).context("the planner parameters as TOML")?;
    for setting in settings {
        let Some((key, value)) = setting.split_once('=') else {
            return Err(pathmodes::Error::InvalidProblem {
                message: format!("--planner {setting:?}: expected KEY=VALUE"),
            }
            .into());
        };
        let parsed: toml::Table =
            toml::from_str(&format!("value = {}", value.trim())).map_err(|e| {
                pathmodes::Error::InvalidProblem {
                    message: format!("--planner {setting:?}: the value is not TOML: {e}"),
                }
            })?;
        if let Some(value) = parsed.get("value") {
            table.insert(key.trim().to_string(), value.clone());
        }
    }
    *params = table
        .try_into()
        .map_err(|e| pathmodes::Error::InvalidProblem {
            message: format!("--planner {}: {e}", settings.join(" ")),
        })?;
    Ok(())
}
