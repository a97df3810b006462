//! `--threads N`: the size of the worker pool the estimator runs on.

use anyhow::Context;

/// Use `threads` worker threads for the rest of the process (default: rayon's choice,
/// all cores or `RAYON_NUM_THREADS`).
pub fn use_threads(threads: Option<usize>) -> anyhow::Result<()> {
    let Some(n) = threads else {
        return Ok(());
    };
    anyhow::ensure!(n >= 1, "--threads must be at least 1");
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build_global()
        .context("setting up the worker threads")
}
