//! `pathmodes bench mbm`: MotionBenchMaker problems (MoveIt scene + request YAML) for one
//! robot, a summary per scenario and overall.

use super::args::BenchMbmArgs;
use crate::commands::estimate;
use anyhow::Context;
use pathmodes::io::{ArmRobot, RobotFiles, write_atomic};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A first path found within this many seconds counts as solved (and never later than
/// the problem's time limit).
const SOLVED_WITHIN_S: f64 = 1.0;

/// One problem of a scenario: `sceneNNNN.yaml` and `requestNNNN.yaml`.
pub(super) struct ProblemFiles {
    pub(super) scenario: String,
    pub(super) index: u32,
    pub(super) scene: PathBuf,
    pub(super) request: PathBuf,
}

/// The outcome of one problem (the JSON `problems` entries).
#[derive(Serialize)]
struct ProblemResult {
    scenario: String,
    index: u32,
    /// Start and goal are within the joint limits and collision-free.
    valid: bool,
    /// A first path was found within 1 s (and the time limit).
    solved: bool,
    /// When the first path was found, seconds after the start of the run.
    first_path_s: Option<f64>,
    /// Modes at the end of the run.
    modes: usize,
    /// Time of the whole run: to convergence, or the time limit.
    time_s: f64,
    /// What stopped the run (`converged`, `time_limit`, ...); absent when not run.
    #[serde(skip_serializing_if = "Option::is_none")]
    termination: Option<String>,
    /// Why the problem was not run (start or goal invalid).
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
    /// Modes the certifying model found in collision and that were repaired on it.
    repaired: usize,
    /// Modes found in collision and dropped (not repaired, or repaired into a twin).
    dropped: usize,
}

/// A summary over some problems (the JSON `summary` and `scenarios` entries). Times and
/// modes are over the solved problems.
#[derive(Serialize)]
struct Summary {
    problems: usize,
    success_rate: f64,
    median_first_path_s: Option<f64>,
    p95_first_path_s: Option<f64>,
    mean_modes: Option<f64>,
    valid: usize,
    solved: usize,
    mean_time_s: f64,
    /// Modes repaired by certification, over all problems.
    repaired: usize,
    /// Modes dropped by certification (not repairable, or merged), over all problems.
    dropped: usize,
}

#[derive(Serialize)]
struct Report {
    robot: String,
    /// The model the search ran on.
    model: String,
    /// The model the returned modes were certified on, if any.
    certified: Option<String>,
    time_limit_s: f64,
    seed: u64,
    summary: Summary,
    scenarios: BTreeMap<String, Summary>,
    problems: Vec<ProblemResult>,
}

/// `pathmodes bench mbm`.
pub fn bench_mbm(args: BenchMbmArgs) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.time_limit.is_finite() && args.time_limit > 0.0,
        "--time-limit must be a positive number of seconds"
    );
    let files = RobotFiles::find_in(&args.robot)?;
    let robot = ArmRobot::load(&files, args.model.as_deref())?;
    let problems = find_problems(&args.problems, args.per_scenario)?;
    anyhow::ensure!(
        !problems.is_empty(),
        "{}: no <scenario>/sceneNNNN.yaml + requestNNNN.yaml problems found",
        args.problems.display()
    );
    eprintln!(
        "{} problems, robot {} (searched on {}, {}), {} s each",
        problems.len(),
        files.urdf.display(),
        robot.model_name(),
        robot.certified_by().map_or_else(
            || "not certified".to_string(),
            |m| format!("certified on {m}")
        ),
        args.time_limit
    );
    let mut results = Vec::with_capacity(problems.len());
    for files in &problems {
        let result = run_one(&robot, files, &args)?;
        eprintln!(
            "{:>28} {:04}: {}",
            result.scenario,
            result.index,
            match (&result.error, result.first_path_s) {
                (Some(e), _) => format!("invalid: {e}"),
                (None, Some(t)) => format!(
                    "first path {:.2} ms, {} modes, {:.2} s",
                    t * 1e3,
                    result.modes,
                    result.time_s
                ),
                (None, None) => format!("no path, {:.2} s", result.time_s),
            }
        );
        results.push(result);
    }
    let mut scenarios = BTreeMap::new();
    for name in results.iter().map(|r| r.scenario.clone()) {
        if let std::collections::btree_map::Entry::Vacant(slot) = scenarios.entry(name) {
            let mine: Vec<&ProblemResult> = results
                .iter()
                .filter(|r| &r.scenario == slot.key())
                .collect();
            slot.insert(summarize(&mine));
        }
    }
    let report = Report {
        robot: files.urdf.display().to_string(),
        model: robot.model_name().to_string(),
        certified: robot.certified_by().map(Into::into),
        time_limit_s: args.time_limit,
        seed: args.seed,
        summary: summarize(&results.iter().collect::<Vec<_>>()),
        scenarios,
        problems: results,
    };
    print_table(&report);
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the report")?;
        write_atomic(out, text.as_bytes())?;
    }
    Ok(())
}

fn run_one(
    robot: &ArmRobot,
    files: &ProblemFiles,
    args: &BenchMbmArgs,
) -> anyhow::Result<ProblemResult> {
    let mut result = ProblemResult {
        scenario: files.scenario.clone(),
        index: files.index,
        valid: false,
        solved: false,
        first_path_s: None,
        modes: 0,
        time_s: 0.0,
        termination: None,
        error: None,
        repaired: 0,
        dropped: 0,
    };
    let mut loaded = match robot.moveit_problem(&files.scene, &files.request, None) {
        Ok(loaded) => loaded,
        // A start or goal in collision or out of bounds is a result; a file that cannot
        // be read or parsed stops the benchmark.
        Err(
            e @ (pathmodes::Error::InCollision { .. }
            | pathmodes::Error::OutOfBounds { .. }
            | pathmodes::Error::JointOutOfLimits { .. }),
        ) => {
            result.error = Some(e.to_string());
            return Ok(result);
        }
        Err(e) => return Err(e.into()),
    };
    result.valid = true;
    let params = loaded.problem.params_mut();
    params.seed = args.seed;
    params.time_limit = Some(args.time_limit);
    params.validate()?;
    // Ctrl-C stops the problem at hand (its result is recorded as interrupted).
    let stop = crate::interrupt::install();
    let set = estimate(
        &loaded.problem,
        None,
        &stop,
        &crate::progress::Bars::new(true),
    )?;
    result.first_path_s = set.first_path_s;
    result.solved = set
        .first_path_s
        .is_some_and(|t| t <= SOLVED_WITHIN_S.min(args.time_limit));
    result.modes = set.modes.len();
    result.time_s = set.time_s;
    result.termination = Some(set.termination.to_string());
    if let Some(c) = &set.collision {
        result.repaired = c.repaired;
        result.dropped = c.dropped + c.merged;
        for w in &c.warnings {
            eprintln!("warning: {} {:04}: {w}", result.scenario, result.index);
        }
    }
    Ok(result)
}

/// The scenarios under `dir` (its sub-folders, by name; or `dir` itself when it holds
/// scene files), each with its problems by number.
pub(super) fn find_problems(
    dir: &Path,
    per_scenario: Option<usize>,
) -> anyhow::Result<Vec<ProblemFiles>> {
    let read = |d: &Path| -> anyhow::Result<Vec<PathBuf>> {
        let mut entries = std::fs::read_dir(d)
            .map_err(|source| pathmodes::Error::Io {
                path: d.to_path_buf(),
                source,
            })?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<Vec<_>, _>>()
            .with_context(|| format!("listing {}", d.display()))?;
        entries.sort();
        Ok(entries)
    };
    let mut folders: Vec<PathBuf> = read(dir)?.into_iter().filter(|p| p.is_dir()).collect();
    if folders.is_empty() {
        folders.push(dir.to_path_buf());
    }
    let mut out = Vec::new();
    for folder in folders {
        let scenario = folder.file_name().map_or_else(
            || folder.display().to_string(),
            |n| n.to_string_lossy().into(),
        );
        let mut found = Vec::new();
        for path in read(&folder)? {
            let Some(index) = numbered(&path, "scene") else {
                continue;
            };
            let request = path.with_file_name(format!("request{index:04}.yaml"));
            anyhow::ensure!(
                request.is_file(),
                "{} has no matching {}",
                path.display(),
                request.display()
            );
            found.push(ProblemFiles {
                scenario: scenario.clone(),
                index,
                scene: path,
                request,
            });
        }
        found.sort_by_key(|p| p.index);
        found.truncate(per_scenario.unwrap_or(usize::MAX));
        out.extend(found);
    }
    Ok(out)
}

/// `N` of a file named `<prefix>N.yaml`.
fn numbered(path: &Path, prefix: &str) -> Option<u32> {
    let name = path.file_name()?.to_str()?;
    name.strip_prefix(prefix)?
        .strip_suffix(".yaml")?
        .parse()
        .ok()
}

fn summarize(results: &[&ProblemResult]) -> Summary {
    let solved: Vec<&&ProblemResult> = results.iter().filter(|r| r.solved).collect();
    let mut times: Vec<f64> = solved.iter().filter_map(|r| r.first_path_s).collect();
    times.sort_by(f64::total_cmp);
    let n = results.len();
    Summary {
        problems: n,
        success_rate: if n == 0 {
            0.0
        } else {
            solved.len() as f64 / n as f64
        },
        median_first_path_s: quantile(&times, 0.5),
        p95_first_path_s: quantile(&times, 0.95),
        mean_modes: (!solved.is_empty())
            .then(|| solved.iter().map(|r| r.modes as f64).sum::<f64>() / solved.len() as f64),
        valid: results.iter().filter(|r| r.valid).count(),
        solved: solved.len(),
        mean_time_s: if n == 0 {
            0.0
        } else {
            results.iter().map(|r| r.time_s).sum::<f64>() / n as f64
        },
        repaired: results.iter().map(|r| r.repaired).sum(),
        dropped: results.iter().map(|r| r.dropped).sum(),
    }
}

/// The `q` quantile of sorted values (linear interpolation between order statistics).
fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let x = q * last as f64;
    let (lo, hi) = (x.floor() as usize, x.ceil() as usize);
    Some(sorted[lo] + (sorted[hi] - sorted[lo]) * (x - lo as f64))
}

fn print_table(report: &Report) {
    let ms = |t: Option<f64>| t.map_or_else(|| "-".to_string(), |t| format!("{:.3}", t * 1e3));
    println!(
        "{:<28} {:>8} {:>6} {:>8} {:>13} {:>13} {:>10} {:>10} {:>8} {:>7}",
        "scenario",
        "problems",
        "valid",
        "solved",
        "median ms",
        "p95 ms",
        "mean modes",
        "mean t (s)",
        "repaired",
        "dropped"
    );
    let rows = report
        .scenarios
        .iter()
        .map(|(k, v)| (k.as_str(), v))
        .chain([("all", &report.summary)]);
    for (name, s) in rows {
        println!(
            "{:<28} {:>8} {:>6} {:>7.1}% {:>13} {:>13} {:>10} {:>10.3} {:>8} {:>7}",
            name,
            s.problems,
            s.valid,
            100.0 * s.success_rate,
            ms(s.median_first_path_s),
            ms(s.p95_first_path_s),
            s.mean_modes
                .map_or_else(|| "-".to_string(), |m| format!("{m:.2}")),
            s.mean_time_s,
            s.repaired,
            s.dropped
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(quantile(&[2.0], 0.95), Some(2.0));
        assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0], 0.5), Some(2.5));
        let xs: Vec<f64> = (0..=100).map(f64::from).collect();
        assert_eq!(quantile(&xs, 0.95), Some(95.0));
    }

    #[test]
    fn problem_files_are_numbered() {
        assert_eq!(numbered(Path::new("a/scene0042.yaml"), "scene"), Some(42));
        assert_eq!(numbered(Path::new("a/request0042.yaml"), "scene"), None);
        assert_eq!(numbered(Path::new("a/scene.yaml"), "scene"), None);
    }
}
