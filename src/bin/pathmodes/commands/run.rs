//! `pathmodes run FILE` and the default demo.

use super::report::print_mode_table;
use crate::cli::RunArgs;
use anyhow::Context;
use pathmodes::io::{load_problem, parse_problem, write_atomic};
use pathmodes::{Estimator, ModeSet, with_problem};

/// The default demo problem: the paper's punctured sphere.
const DEMO: &str = include_str!("../../../../worlds/sphere.toml");

/// `pathmodes run`.
pub fn run(args: RunArgs) -> anyhow::Result<()> {
    let mut loaded = load_problem(&args.file)?;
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
    super::render::write_pictures(&set, args.svg.as_deref(), args.png.as_deref())?;
    Ok(())
}

/// Run the estimator on any problem and summarize.
pub fn estimate(problem: &pathmodes::io::AnyProblem) -> ModeSet {
    with_problem!(problem, p => Estimator::new(p).run().to_mode_set(p))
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
