//! `pathmodes bench roadmap FILE`: the parts of a run that other planners also do, timed
//! apart — the sparse roadmap alone until M consecutive failures, the time to a first
//! path (RRT-Connect, the estimator's seed planner) and that path's length once
//! simplified — and then a whole run of the estimator for the shortest mode, for
//! side-by-side comparisons (`benches/peers/`).

use super::args::BenchRoadmapArgs;
use anyhow::Context;
use pathmodes::io::{load_problem, write_atomic};
use pathmodes::optimize::Simplifier;
use pathmodes::planners::RrtConnect;
use pathmodes::prelude::*;
use pathmodes::roadmap::SparseRoadmap;
use pathmodes::space::PlannerRng;
use pathmodes::{Estimator, Problem, with_problem};
use rand::SeedableRng;
use serde::Serialize;
use std::time::Instant;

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
        params.max_failures = m;
    }
    if let Some(t) = args.time_limit {
        params.time_limit = Some(t);
    }
    params.validate()?;
    let report = with_problem!(&mut loaded.problem, p => measure(p, &args));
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

fn measure<S: StateSpace>(p: &mut Problem<S>, args: &BenchRoadmapArgs) -> Report {
    let runs: Vec<RunFigures> = (0..u64::from(args.runs))
        .map(|k| {
            let seed = args.seed + k;
            let figures = run_once(p, seed);
            eprintln!(
                "{} seed {seed}: roadmap {:.4} s ({} vertices{}), first path {:?} s, length {:?}; estimate {:.3} s, {} modes, shortest {:?}",
                p.name,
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
            figures
        })
        .collect();
    let pick = |f: fn(&RunFigures) -> Option<f64>| median(runs.iter().filter_map(f).collect());
    Report {
        problem: p.name.clone(),
        space: p.space.kind().into(),
        max_failures: p.params.max_failures,
        delta: p.delta(),
        resolution: p.params.resolution * p.space.maximum_extent(),
        median: Medians {
            roadmap_s: pick(|r| Some(r.roadmap_s)).unwrap_or(f64::NAN),
            vertices: pick(|r| Some(r.vertices as f64)).unwrap_or(f64::NAN),
            first_path_s: pick(|r| r.first_path_s),
            length: pick(|r| r.length),
            estimate_s: pick(|r| Some(r.estimate_s)).unwrap_or(f64::NAN),
            best_mode_length: pick(|r| r.best_mode_length),
        },
        runs,
    }
}

fn run_once<S: StateSpace>(p: &mut Problem<S>, seed: u64) -> RunFigures {
    let limit = p.params.time_limit.unwrap_or(f64::INFINITY);
    let started = Instant::now();
    let mut roadmap = SparseRoadmap::new(p);
    let mut rng = PlannerRng::seed_from_u64(seed);
    while !roadmap.converged() && started.elapsed().as_secs_f64() < limit {
        roadmap.step(p, &mut rng);
    }
    let roadmap_s = started.elapsed().as_secs_f64();
    let stats = roadmap.stats();

    let rrt = RrtConnect {
        time_limit: p.params.time_limit,
        ..RrtConnect::default()
    };
    let started = Instant::now();
    let path = rrt.plan(p, &mut PlannerRng::seed_from_u64(seed));
    let first_path_s = path.as_ref().map(|_| started.elapsed().as_secs_f64());
    p.params.seed = seed;
    let estimate = Estimator::new(p).run();
    RunFigures {
        estimate_s: estimate.time_s,
        modes: estimate.modes.len(),
        best_mode_length: estimate.modes.first().map(|m| m.cost),
        seed,
        roadmap_s,
        roadmap_converged: roadmap.converged(),
        vertices: stats.vertices,
        edges: stats.edges,
        first_path_s,
        length: path.map(|path| simplified_length(p, path, seed)),
    }
}

/// Iterate the optimizer until the cost has stayed within ε_E for N_E iterations (as a
/// mode converges in the database); the final length.
fn simplified_length<S: StateSpace>(p: &Problem<S>, mut path: Vec<S::State>, seed: u64) -> f64 {
    let simplifier = Simplifier::default();
    let mut anchor = p.path_cost(&path);
    let mut stable = 0;
    for i in 0..1000u64 {
        path = simplifier.iterate(p, &path, seed.wrapping_mul(1000).wrapping_add(i));
        let cost = p.path_cost(&path);
        if (anchor - cost).abs() <= p.params.epsilon_e {
            stable += 1;
            if stable >= p.params.n_e {
                break;
            }
        } else {
            stable = 0;
            anchor = cost;
        }
    }
    p.path_cost(&path)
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
