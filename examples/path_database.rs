//! Writes a synthetic path database (JSON lines, `{"states": [[...], ...]}` per line) for
//! `pathmodes compress`: the modes of a problem, found by a seeded run, perturbed.
//!
//! ```sh
//! cargo run --release --example path_database -- worlds/plane-two-discs.toml paths.jsonl \
//!     --count 10000 --states 200
//! ```
//!
//! Also writes `OUT.sources.json`: the index of the mode each path was made from (modes
//! cheapest first, as `pathmodes run` reports them).

use clap::Parser;
use pathmodes::io::{load_problem, write_atomic};
use pathmodes::modes::PerturbOptions;
use pathmodes::pipeline::RunOptions;
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments.
#[derive(Parser)]
struct Args {
    /// Problem file.
    problem: PathBuf,
    /// Output file (JSON lines).
    out: PathBuf,
    /// Number of paths.
    #[arg(long, default_value_t = 10_000)]
    count: usize,
    /// States per path.
    #[arg(long, default_value_t = 200)]
    states: usize,
    /// Largest smooth displacement (coordinate units).
    #[arg(long, default_value_t = 0.25)]
    amplitude: f64,
    /// Largest per-state jitter (coordinate units).
    #[arg(long, default_value_t = 0.02)]
    jitter: f64,
    /// Seed of the run that finds the modes and of the perturbations.
    #[arg(long, default_value_t = 1)]
    seed: u64,
}

fn main() -> anyhow::Result<()> {
    let args = Args::parse();
    let mut loaded = load_problem(&args.problem)?;
    loaded.problem.params_mut().seed = args.seed;
    let options = PerturbOptions {
        count: args.count,
        states: args.states,
        amplitude: args.amplitude,
        jitter: args.jitter,
        seed: args.seed,
    };
    let set = loaded.problem.run(&RunOptions::default())?;
    let modes: Vec<Vec<Vec<f64>>> = set.modes.into_iter().map(|m| m.states).collect();
    let mode_count = modes.len();
    let paths = loaded.problem.perturbed_paths(&modes, &options)?;
    let mut text = String::new();
    for (_, states) in &paths {
        writeln!(text, "{}", serde_json::json!({ "states": states }))?;
    }
    write_atomic(&args.out, text.as_bytes())?;
    let sources: Vec<usize> = paths.iter().map(|(k, _)| *k).collect();
    let mut sources_file = args.out.clone().into_os_string();
    sources_file.push(".sources.json");
    write_atomic(
        &PathBuf::from(sources_file),
        serde_json::to_string(&sources)?.as_bytes(),
    )?;
    println!(
        "{} paths of {} states from {mode_count} modes written to {}",
        paths.len(),
        args.states,
        args.out.display()
    );
    Ok(())
}
