//! `pathmodes bench paper`: the paper's four surfaces, N runs each, beside its table.

use super::args::BenchPaperArgs;
use crate::commands::estimate;
use crate::interrupt;
use crate::progress::Bars;
use anyhow::Context;
use pathmodes::Termination;
use pathmodes::io::{parse_problem, write_atomic};
use serde::Serialize;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// A surface scenario with the numbers the paper reports for it (10 runs, the authors'
/// machine, OMPL/C++).
struct PaperRow {
    surface: &'static str,
    file: &'static str,
    text: &'static str,
    t_mean: f64,
    t_std: f64,
    m: f64,
    n: f64,
}

const PAPER: [PaperRow; 4] = [
    PaperRow {
        surface: "sphere",
        file: "worlds/sphere.toml",
        text: include_str!("../../../../worlds/sphere.toml"),
        t_mean: 17.76,
        t_std: 4.32,
        m: 4.0,
        n: 42.1,
    },
    PaperRow {
        surface: "mobius",
        file: "worlds/mobius.toml",
        text: include_str!("../../../../worlds/mobius.toml"),
        t_mean: 8.75,
        t_std: 1.24,
        m: 3.0,
        n: 78.3,
    },
    PaperRow {
        surface: "torus",
        file: "worlds/torus.toml",
        text: include_str!("../../../../worlds/torus.toml"),
        t_mean: 16.39,
        t_std: 1.52,
        m: 5.0,
        n: 116.0,
    },
    PaperRow {
        surface: "klein",
        file: "worlds/klein.toml",
        text: include_str!("../../../../worlds/klein.toml"),
        t_mean: 62.41,
        t_std: 35.82,
        m: 3.5,
        n: 97.2,
    },
];

#[derive(Serialize)]
struct Spread {
    mean: f64,
    std: f64,
    median: f64,
}

#[derive(Serialize)]
struct Range {
    mean: f64,
    min: usize,
    max: usize,
}

#[derive(Serialize)]
struct Mean {
    mean: f64,
}

#[derive(Serialize)]
struct PaperFigures {
    time_s: f64,
    time_std: f64,
    modes: f64,
    vertices: f64,
}

#[derive(Serialize)]
struct Row {
    surface: String,
    runs: usize,
    time_s: Spread,
    modes: Range,
    vertices: Mean,
    converged_runs: usize,
    /// Runs in which two modes carried the same homotopy class label.
    shared_class_runs: usize,
    paper: PaperFigures,
}

#[derive(Serialize)]
struct Report {
    /// `"completed"`, or `"interrupted"` when Ctrl-C stopped the benchmark: the rows then
    /// hold the runs completed before it (the interrupted run is left out).
    termination: &'static str,
    rows: Vec<Row>,
}

fn spread(xs: &[f64]) -> Spread {
    let n = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / n;
    let var = if xs.len() > 1 {
        xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    let mut sorted = xs.to_vec();
    sorted.sort_by(f64::total_cmp);
    let mid = sorted.len() / 2;
    let median = if sorted.len().is_multiple_of(2) {
        (sorted[mid - 1] + sorted[mid]) / 2.0
    } else {
        sorted[mid]
    };
    Spread {
        mean,
        std: var.sqrt(),
        median,
    }
}

/// What one run of one surface gave.
struct RunFigures {
    time_s: f64,
    modes: usize,
    vertices: usize,
    converged: bool,
    shared_classes: bool,
}

/// `pathmodes bench paper`.
///
/// The runs are independent, so they run side by side: one worker per thread of the pool
/// (`--threads`), each estimating one run at a time on a single thread of its own. A run's
/// time is then its one-core time whatever the thread count (the paper's runs were
/// single-threaded too), and its modes are those of its seed (they never depend on the
/// thread count). Results are reported in surface and seed order.
pub fn bench_paper(args: BenchPaperArgs, quiet: bool) -> anyhow::Result<()> {
    anyhow::ensure!(args.runs >= 1, "--runs must be at least 1");
    let stop = interrupt::install();
    let bars = Bars::new(quiet);
    let jobs: Vec<(usize, u32)> = (0..PAPER.len())
        .flat_map(|i| (0..args.runs).map(move |run| (i, run)))
        .collect();
    let workers = rayon::current_num_threads().clamp(1, jobs.len().max(1));
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<RunFigures>>> =
        Mutex::new((0..jobs.len()).map(|_| None).collect());
    let first_error: Mutex<Option<anyhow::Error>> = Mutex::new(None);
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                let pool = match rayon::ThreadPoolBuilder::new().num_threads(1).build() {
                    Ok(pool) => pool,
                    Err(e) => {
                        lock(&first_error).get_or_insert(e.into());
                        return;
                    }
                };
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= jobs.len() || interrupt::raised(&stop) || lock(&first_error).is_some() {
                        return;
                    }
                    let (i, run) = jobs[k];
                    match pool.install(|| run_once(&PAPER[i], run, &args, &stop, &bars)) {
                        Ok(figures) => lock(&results)[k] = figures,
                        Err(e) => {
                            lock(&first_error).get_or_insert(e);
                            return;
                        }
                    }
                }
            });
        }
    });
    if let Some(e) = first_error.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e);
    }
    let results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    let mut rows = Vec::new();
    for (i, paper) in PAPER.iter().enumerate() {
        // The runs of this surface that completed (an interrupted run is left out).
        let done: Vec<&RunFigures> = jobs
            .iter()
            .zip(&results)
            .filter(|((j, _), _)| *j == i)
            .filter_map(|(_, r)| r.as_ref())
            .collect();
        if done.is_empty() {
            continue;
        }
        let times: Vec<f64> = done.iter().map(|r| r.time_s).collect();
        let modes: Vec<usize> = done.iter().map(|r| r.modes).collect();
        rows.push(Row {
            surface: paper.surface.into(),
            runs: done.len(),
            time_s: spread(&times),
            modes: Range {
                mean: modes.iter().sum::<usize>() as f64 / modes.len() as f64,
                min: modes.iter().copied().min().unwrap_or(0),
                max: modes.iter().copied().max().unwrap_or(0),
            },
            vertices: Mean {
                mean: done.iter().map(|r| r.vertices as f64).sum::<f64>() / done.len() as f64,
            },
            converged_runs: done.iter().filter(|r| r.converged).count(),
            shared_class_runs: done.iter().filter(|r| r.shared_classes).count(),
            paper: PaperFigures {
                time_s: paper.t_mean,
                time_std: paper.t_std,
                modes: paper.m,
                vertices: paper.n,
            },
        });
    }
    bars.finish();
    print_table(&rows);
    let interrupted = interrupt::raised(&stop);
    let report = Report {
        termination: if interrupted {
            "interrupted"
        } else {
            "completed"
        },
        rows,
    };
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the table")?;
        write_atomic(out, text.as_bytes())?;
    }
    if interrupted {
        let runs: usize = report.rows.iter().map(|r| r.runs).sum();
        return Err(pathmodes::Error::Interrupted {
            what: format!("the table holds the {runs} runs completed before Ctrl-C"),
        }
        .into());
    }
    Ok(())
}

/// Run `run` (seed `run + 1`) of `paper`'s surface; `None` when Ctrl-C stopped it.
fn run_once(
    paper: &PaperRow,
    run: u32,
    args: &BenchPaperArgs,
    stop: &Arc<AtomicBool>,
    bars: &Bars,
) -> anyhow::Result<Option<RunFigures>> {
    let mut loaded = parse_problem(paper.text, paper.file.as_ref())?;
    let params = loaded.problem.params_mut();
    params.seed = u64::from(run) + 1;
    params.max_cost_ratio = args.max_cost_ratio;
    if let Some(t) = args.time_limit {
        params.time_limit = Some(t);
    }
    params.validate()?;
    bars.start(format!("{} seed {}", paper.surface, run + 1));
    let set = estimate(&loaded.problem, Some(loaded.scene.clone()), stop, bars)?;
    if set.termination == Termination::Interrupted {
        return Ok(None);
    }
    let classes = set.classes.clone().unwrap_or_default();
    bars.println(format!(
        "{:>7} seed {:>3}: {} modes ({} classes), {:.3} s, {} vertices, {}",
        paper.surface,
        run + 1,
        set.modes.len(),
        classes.distinct,
        set.time_s,
        set.roadmap.vertices,
        set.termination
    ));
    Ok(Some(RunFigures {
        time_s: set.time_s,
        modes: set.modes.len(),
        vertices: set.roadmap.vertices,
        converged: set.converged,
        shared_classes: !classes.shared.is_empty(),
    }))
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

fn print_table(rows: &[Row]) {
    println!(
        "{:<8} | {:>15} {:>5} {:>6} | {:>22} {:>14} {:>7} {:>8}",
        "surface",
        "paper t (s)",
        "m",
        "n",
        "ours t (s) mean ± std",
        "m mean/min/max",
        "n",
        "speedup"
    );
    for r in rows {
        println!(
            "{:<8} | {:>8.2} ± {:>5.2} {:>5.1} {:>6.1} | {:>11.3} ± {:>8.3} {:>6.2}/{}/{} {:>9.1} {:>7.0}×",
            r.surface,
            r.paper.time_s,
            r.paper.time_std,
            r.paper.modes,
            r.paper.vertices,
            r.time_s.mean,
            r.time_s.std,
            r.modes.mean,
            r.modes.min,
            r.modes.max,
            r.vertices.mean,
            r.paper.time_s / r.time_s.mean
        );
    }
}
