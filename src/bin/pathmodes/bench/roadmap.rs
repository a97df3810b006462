//! `pathmodes bench roadmap FILE`: the parts of a run that other planners also do, timed
//! apart — the sparse roadmap alone until M consecutive failures, the time to a first
//! path (RRT-Connect, the estimator's seed planner) and that path's length once
//! simplified — and then a whole run of the estimator for the shortest mode, for
//! side-by-side comparisons (`benches/peers/`).

use super::args::BenchRoadmapArgs;
use anyhow::Context;
use pathmodes::io::{AnyProblem, load_problem, write_atomic};
use pathmodes::pipeline::RunOptions;
use serde::Serialize;

/// One seed's figures.
#[derive(Clone, Serialize)]
struct RunFigures {
    seed: u64,
    /// Seconds until the roadmap had M consecutive failures (or the time limit).
    roadmap_s: f64,
    /// Whether it got there within the time limit.
    roadmap_converged: bool,
    vertices: usize,
    edges: usize,
    /// Seconds to RRT-Connect's first path; `null` when it found none.
    first_path_s: Option<f64>,
    /// Length of that path after simplification.
    length: Option<f64>,
    /// Seconds of a whole estimator run (same M).
    estimate_s: f64,
    /// Modes it found.
    modes: usize,
    /// Length of its shortest mode.
    best_mode_length: Option<f64>,
}

/// Medians over the runs.
#[derive(Serialize)]
struct Medians {
    roadmap_s: f64,
    vertices: f64,
    first_path_s: Option<f64>,
    length: Option<f64>,
    estimate_s: f64,
    best_mode_length: Option<f64>,
}

#[derive(Serialize)]
struct Report {
    problem: String,
    space: String,
    max_failures: u64,
    delta: f64,
    resolution: f64,
    runs: Vec<RunFigures>,
    median: Medians,
}

/// `pathmodes bench roadmap`.
pub fn bench_roadmap(args: BenchRoadmapArgs) -> anyhow::Result<()> {
    anyhow::ensure!(args.runs >= 1, "--runs must be at least 1");
    let mut loaded = load_problem(&args.file)?;
    let params = loaded.problem.params_mut();
    if let Some(m) = args.max_failures {
        params.max_failures = Some(m);
    }
    if let Some(t) = args.time_limit {
        params.time_limit = Some(t);
    }
    params.validate()?;
    let report = measure(&loaded.problem, &args)?;
    println!(
        "{}: M = {}, Δ = {:.4}; medians of {} runs: roadmap {:.4} s, {} vertices; first path {} s, length {}",
        report.problem,
        report.max_failures,
        report.delta,
        report.runs.len(),
        report.median.roadmap_s,
        report.median.vertices,
        report
            .median
            .first_path_s
            .map_or("-".into(), |t| format!("{t:.6}")),
        report
            .median
            .length
            .map_or("-".into(), |l| format!("{l:.4}")),
    );
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the figures")?;
        write_atomic(out, text.as_bytes())?;
    }
    Ok(())
}

fn measure(problem: &AnyProblem, args: &BenchRoadmapArgs) -> anyhow::Result<Report> {
    let params = problem.params();
    let name = problem.name();
    let runs = (0..u64::from(args.runs))
        .map(|k| {
            let seed = args.seed + k;
            let figures = run_once(problem, seed)?;
            eprintln!(
                "{name} seed {seed}: roadmap {:.4} s ({} vertices{}), first path {:?} s, length {:?}; estimate {:.3} s, {} modes, shortest {:?}",
                figures.roadmap_s,
                figures.vertices,
                if figures.roadmap_converged {
                    ""
                } else {
                    ", time limit"
                },
                figures.first_path_s,
                figures.length,
                figures.estimate_s,
                figures.modes,
                figures.best_mode_length
            );
            Ok(figures)
        })
        .collect::<anyhow::Result<Vec<RunFigures>>>()?;
    let pick = |f: fn(&RunFigures) -> Option<f64>| median(runs.iter().filter_map(f).collect());
    Ok(Report {
        problem: name.to_string(),
        space: problem.kind().into(),
        max_failures: problem.max_failures(),
        delta: problem.delta(),
        resolution: params.resolution * problem.maximum_extent(),
        median: Medians {
            roadmap_s: pick(|r| Some(r.roadmap_s)).unwrap_or(f64::NAN),
            vertices: pick(|r| Some(r.vertices as f64)).unwrap_or(f64::NAN),
            first_path_s: pick(|r| r.first_path_s),
            length: pick(|r| r.length),
            estimate_s: pick(|r| Some(r.estimate_s)).unwrap_or(f64::NAN),
            best_mode_length: pick(|r| r.best_mode_length),
        },
        runs,
    })
}

fn run_once(problem: &AnyProblem, seed: u64) -> anyhow::Result<RunFigures> {
    let trial = problem.roadmap_trial(seed);
    let mut params = problem.params().clone();
    params.seed = seed;
    let set = problem.run(&RunOptions {
        params: Some(params),
        ..Default::default()
    })?;
    Ok(RunFigures {
        estimate_s: set.time_s,
        modes: set.modes.len(),
        best_mode_length: set.modes.first().map(|m| m.cost),
        seed,
        roadmap_s: trial.roadmap_s,
        roadmap_converged: trial.roadmap_converged,
        vertices: trial.stats.vertices,
        edges: trial.stats.edges,
        first_path_s: trial.first_path_s,
        length: trial.first_path_length,
    })
}

/// The median (the mean of the middle two for an even count); `None` when empty.
pub(super) fn median(mut xs: Vec<f64>) -> Option<f64> {
    if xs.is_empty() {
        return None;
    }
    xs.sort_by(f64::total_cmp);
    let mid = xs.len() / 2;
    Some(if xs.len().is_multiple_of(2) {
        (xs[mid - 1] + xs[mid]) / 2.0
    } else {
        xs[mid]
    })
}
