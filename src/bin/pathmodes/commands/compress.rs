//! `pathmodes compress INPUT --problem FILE [--json OUT] [--mcap OUT]`.

use super::report::print_mode_table;
use crate::cli::CompressArgs;
use anyhow::Context;
use pathmodes::io::mcap::write_mcap_profile;
use pathmodes::io::{load_problem, read_path_database, write_atomic};
use pathmodes::modes::CompressOptions;

/// `pathmodes compress`.
pub fn compress(args: CompressArgs) -> anyhow::Result<()> {
    let loaded = load_problem(&args.problem)?;
    let paths = read_path_database(&args.input)?;
    let options = CompressOptions::default();
    let result = loaded.problem.compress(&paths, &options);
    for bad in &result.invalid {
        eprintln!(
            "{}: {}: skipped: {}",
            args.input.display(),
            bad.source,
            bad.reason
        );
    }
    let mut set = result.to_mode_set();
    set.scene = Some(loaded.scene.clone());
    print_mode_table(&set);
    println!(
        "{} paths: {} valid, {} skipped; {} modes, compression ratio {:.1} ({} joined a converged mode early, {} optimized to convergence)",
        result.paths,
        result.valid,
        result.invalid_count,
        result.modes.len(),
        result.compression_ratio,
        result.joined_early,
        result.optimized
    );
    if let Some(out) = &args.json {
        let text = serde_json::to_string(&result).context("serializing the compression")?;
        write_atomic(out, text.as_bytes())?;
    }
    if let Some(out) = &args.mcap {
        write_mcap_profile(&set, out, args.mcap_profile)?;
    }
    Ok(())
}
