//! `pathmodes bench stability`: the same problems for seeds 1..K, the modes of different
//! seeds matched by the mode distance ([`same_mode`]), and how many seeds find each — a
//! mode that one seed reports and the others miss is noise or a missed class, and the
//! share of the cheap modes that (almost) every seed finds is the figure to watch.

use super::args::BenchStabilityArgs;
use super::mbm::find_problems;
use super::roadmap::median;
use anyhow::Context;
use pathmodes::io::{ArmRobot, LoadedProblem, RobotFiles, load_problem, write_atomic};
use pathmodes::modes::Termination;
use pathmodes::pipeline::RunOptions;
use serde::Serialize;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Modes costlier than this many times a problem's best are left out of the stable share
/// (long classes that only some seeds reach are expected).
const STABLE_COST_RATIO: f64 = 1.5;

/// One mode over all seeds (the JSON `problems[].modes` entries), cheapest first.
#[derive(Serialize)]
struct ModeEntry {
    /// The least cost any seed found it at.
    cost: f64,
    /// How many seeds found it.
    seeds_found: usize,
}

/// One run (the JSON `problems[].runs` entries).
#[derive(Serialize)]
struct RunEntry {
    seed: u64,
    modes: usize,
    termination: String,
    time_s: f64,
    /// Modes that certification repaired on the certifying model (arms).
    repaired: usize,
    /// Modes that certification dropped (not repairable, or merged into a twin).
    dropped: usize,
}

/// One problem over all seeds (the JSON `problems` entries).
#[derive(Serialize)]
struct ProblemEntry {
    name: String,
    modes: Vec<ModeEntry>,
    converged_runs: usize,
    /// Of the modes within 1.5 × the best cost, the share found by at least K − 1 seeds.
    stable_share: Option<f64>,
    runs: Vec<RunEntry>,
    /// Why the problem was not run (start or goal invalid).
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

/// The JSON `summary`.
#[derive(Serialize)]
struct Summary {
    problems: usize,
    seeds: u64,
    /// Distinct modes over all problems and seeds.
    modes: usize,
    /// Over all problems: of the modes within 1.5 × their problem's best cost, the share
    /// found by at least K − 1 seeds.
    stable_share: Option<f64>,
    /// Runs that ended `converged`, of `runs`.
    converged_runs: usize,
    runs: usize,
    median_time_s: Option<f64>,
    /// Modes repaired by certification over all runs.
    repaired: usize,
    /// Modes dropped by certification over all runs.
    dropped: usize,
}

#[derive(Serialize)]
struct Report {
    summary: Summary,
    problems: Vec<ProblemEntry>,
}

/// `pathmodes bench stability`.
pub fn bench_stability(args: BenchStabilityArgs) -> anyhow::Result<()> {
    anyhow::ensure!(args.seeds >= 1, "--seeds must be at least 1");
    anyhow::ensure!(
        args.time_limit.is_finite() && args.time_limit > 0.0,
        "--time-limit must be a positive number of seconds"
    );
    let problems = gather(&args)?;
    anyhow::ensure!(
        !problems.is_empty(),
        "no problems: give problem files, or --problems DIR with --robot DIR"
    );
    eprintln!(
        "{} problems × seeds 1..={}, {} s each",
        problems.len(),
        args.seeds,
        args.time_limit
    );
    let stop = crate::interrupt::install();
    let mut entries = Vec::with_capacity(problems.len());
    for (name, loaded) in problems {
        let entry = match loaded {
            Ok(loaded) => run_seeds(name, loaded, &args, &stop)?,
            Err(error) => ProblemEntry {
                name,
                modes: Vec::new(),
                converged_runs: 0,
                stable_share: None,
                runs: Vec::new(),
                error: Some(error),
            },
        };
        eprintln!(
            "{:>36}: {} modes, stable share {}, {} of {} runs converged",
            entry.name,
            entry.modes.len(),
            entry.stable_share.map_or("-".into(), |s| format!("{s:.2}")),
            entry.converged_runs,
            entry.runs.len()
        );
        entries.push(entry);
        if stop.load(Ordering::Relaxed) {
            anyhow::bail!(pathmodes::Error::Interrupted {
                what: "bench stability stopped; no report written".into()
            });
        }
    }
    let report = Report {
        summary: summarize(&entries, args.seeds),
        problems: entries,
    };
    print_summary(&report.summary);
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the report")?;
        write_atomic(out, text.as_bytes())?;
    }
    Ok(())
}

/// The problems by name: problem files as given, then the MotionBenchMaker problems of
/// `--problems` for `--robot`. A problem whose start or goal is invalid is an `Err` with
/// the reason (reported, not run); any other error stops the benchmark.
fn gather(
    args: &BenchStabilityArgs,
) -> anyhow::Result<Vec<(String, Result<LoadedProblem, String>)>> {
    let mut out = Vec::new();
    for file in &args.files {
        out.push((file.display().to_string(), Ok(load_problem(file)?)));
    }
    match (&args.problems, &args.robot) {
        (Some(dir), Some(robot_dir)) => {
            let files = RobotFiles::find_in(robot_dir)?;
            let robot = ArmRobot::load(&files, args.model.as_deref())?;
            for p in find_problems(dir, args.per_scenario)? {
                let name = format!("{}/{:04}", p.scenario, p.index);
                let loaded = match robot.moveit_problem(&p.scene, &p.request, None) {
                    Ok(loaded) => Ok(loaded),
                    Err(
                        e @ (pathmodes::Error::InCollision { .. }
                        | pathmodes::Error::OutOfBounds { .. }
                        | pathmodes::Error::JointOutOfLimits { .. }),
                    ) => Err(e.to_string()),
                    Err(e) => return Err(e.into()),
                };
                out.push((name, loaded));
            }
        }
        (None, None) => {}
        _ => anyhow::bail!("--problems and --robot go together"),
    }
    Ok(out)
}

/// Run one problem for seeds 1..=K and match its modes across the seeds.
fn run_seeds(
    name: String,
    mut loaded: LoadedProblem,
    args: &BenchStabilityArgs,
    stop: &Arc<AtomicBool>,
) -> anyhow::Result<ProblemEntry> {
    crate::commands::set_planner_keys(loaded.problem.params_mut(), &args.planner)?;
    loaded.problem.params_mut().time_limit = Some(args.time_limit);
    loaded.problem.params_mut().validate()?;
    let problem = &loaded.problem;
    let mut runs = Vec::new();
    // Each distinct mode: a representative path (the first seed's), its least cost and
    // the seeds that found it.
    let mut distinct: Vec<(Vec<Vec<f64>>, f64, Vec<u64>)> = Vec::new();
    for seed in 1..=args.seeds {
        let mut params = problem.params().clone();
        params.seed = seed;
        let set = problem.run(&RunOptions {
            params: Some(params),
            interrupt: Some(stop.clone()),
            ..Default::default()
        })?;
        runs.push(RunEntry {
            seed,
            modes: set.modes.len(),
            termination: set.termination.to_string(),
            time_s: set.time_s,
            repaired: set.collision.as_ref().map_or(0, |c| c.repaired),
            dropped: set.collision.as_ref().map_or(0, |c| c.dropped + c.merged),
        });
        for w in set.collision.iter().flat_map(|c| &c.warnings) {
            eprintln!("warning: {name} seed {seed}: {w}");
        }
        for mode in &set.modes {
            let mut found = None;
            for (k, d) in distinct.iter().enumerate() {
                if problem.same_mode(&d.0, &mode.states)? {
                    found = Some(k);
                    break;
                }
            }
            match found {
                Some(k) => {
                    let d = &mut distinct[k];
                    d.1 = d.1.min(mode.cost);
                    if !d.2.contains(&seed) {
                        d.2.push(seed);
                    }
                }
                None => distinct.push((mode.states.clone(), mode.cost, vec![seed])),
            }
        }
        if stop.load(Ordering::Relaxed) {
            break;
        }
    }
    let mut modes: Vec<ModeEntry> = distinct
        .into_iter()
        .map(|(_, cost, seeds)| ModeEntry {
            cost,
            seeds_found: seeds.len(),
        })
        .collect();
    modes.sort_by(|a, b| a.cost.total_cmp(&b.cost));
    let (stable, candidates) = stable_counts(&modes, args.seeds);
    Ok(ProblemEntry {
        name,
        converged_runs: runs
            .iter()
            .filter(|r| r.termination == Termination::Converged.to_string())
            .count(),
        stable_share: (candidates > 0).then(|| stable as f64 / candidates as f64),
        modes,
        runs,
        error: None,
    })
}

/// Of the modes within [`STABLE_COST_RATIO`] × the best cost, how many at least K − 1
/// seeds found, and how many there are.
fn stable_counts(modes: &[ModeEntry], seeds: u64) -> (usize, usize) {
    let Some(best) = modes.iter().map(|m| m.cost).min_by(f64::total_cmp) else {
        return (0, 0);
    };
    let needed = (seeds.max(2) - 1) as usize;
    let cheap: Vec<&ModeEntry> = modes
        .iter()
        .filter(|m| m.cost <= STABLE_COST_RATIO * best)
        .collect();
    let stable = cheap.iter().filter(|m| m.seeds_found >= needed).count();
    (stable, cheap.len())
}

fn summarize(entries: &[ProblemEntry], seeds: u64) -> Summary {
    let (mut stable, mut candidates) = (0, 0);
    for e in entries {
        let (s, c) = stable_counts(&e.modes, seeds);
        stable += s;
        candidates += c;
    }
    let times: Vec<f64> = entries
        .iter()
        .flat_map(|e| e.runs.iter().map(|r| r.time_s))
        .collect();
    Summary {
        problems: entries.len(),
        seeds,
        modes: entries.iter().map(|e| e.modes.len()).sum(),
        stable_share: (candidates > 0).then(|| stable as f64 / candidates as f64),
        converged_runs: entries.iter().map(|e| e.converged_runs).sum(),
        runs: entries.iter().map(|e| e.runs.len()).sum(),
        median_time_s: median(times),
        repaired: entries
            .iter()
            .flat_map(|e| e.runs.iter().map(|r| r.repaired))
            .sum(),
        dropped: entries
            .iter()
            .flat_map(|e| e.runs.iter().map(|r| r.dropped))
            .sum(),
    }
}

fn print_summary(s: &Summary) {
    println!(
        "{} problems × {} seeds: {} distinct modes, stable share {}, {} of {} runs converged, median run {}; certification repaired {} and dropped {} modes",
        s.problems,
        s.seeds,
        s.modes,
        s.stable_share.map_or("-".into(), |v| format!("{v:.3}")),
        s.converged_runs,
        s.runs,
        s.median_time_s.map_or("-".into(), |t| format!("{t:.2} s")),
        s.repaired,
        s.dropped
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stable_share_counts_cheap_modes_most_seeds_found() {
        let mode = |cost, seeds_found| ModeEntry { cost, seeds_found };
        // Best 10: the 20 is too costly to count; of the other three, two were found by
        // at least 3 − 1 seeds.
        let modes = [mode(10.0, 3), mode(12.0, 1), mode(14.0, 2), mode(20.0, 1)];
        assert_eq!(stable_counts(&modes, 3), (2, 3));
        assert_eq!(stable_counts(&[], 3), (0, 0));
        // One seed: every mode it found is stable.
        assert_eq!(stable_counts(&[mode(1.0, 1)], 1), (1, 1));
        assert_eq!(median(vec![4.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![1.0, 2.0, 4.0, 5.0]), Some(3.0));
    }
}
