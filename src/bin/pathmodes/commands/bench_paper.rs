//! `pathmodes bench paper`: the paper's four surfaces, N runs each, beside its table.

use super::run::estimate;
use crate::cli::BenchPaperArgs;
use crate::interrupt;
use crate::progress::Bars;
use anyhow::Context;
use pathmodes::Termination;
use pathmodes::io::{parse_problem, write_atomic};
use serde::Serialize;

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

/// `pathmodes bench paper`.
pub fn bench_paper(args: BenchPaperArgs, quiet: bool) -> anyhow::Result<()> {
    anyhow::ensure!(args.runs >= 1, "--runs must be at least 1");
    let stop = interrupt::install();
    let bars = Bars::new(quiet);
    let mut rows = Vec::new();
    for paper in &PAPER {
        if interrupt::raised(&stop) {
            break;
        }
        let mut times = Vec::new();
        let mut modes = Vec::new();
        let mut vertices = Vec::new();
        let mut converged = 0;
        let mut shared_class_runs = 0;
        for run in 0..args.runs {
            let mut loaded = parse_problem(paper.text, paper.file.as_ref())?;
            let params = loaded.problem.params_mut();
            params.seed = u64::from(run) + 1;
            params.max_cost_ratio = args.max_cost_ratio;
            if let Some(t) = args.time_limit {
                params.time_limit = Some(t);
            }
            params.validate()?;
            bars.start(format!("{} seed {}", paper.surface, run + 1));
            let mut set = estimate(&loaded.problem, &stop, &bars);
            if set.termination == Termination::Interrupted {
                break;
            }
            set.scene = Some(loaded.scene.clone());
            pathmodes::homotopy::label_modes(&mut set);
            let classes = set.classes.clone().unwrap_or_default();
            shared_class_runs += usize::from(!classes.shared.is_empty());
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
            times.push(set.time_s);
            modes.push(set.modes.len());
            vertices.push(set.roadmap.vertices as f64);
            converged += usize::from(set.converged);
        }
        if times.is_empty() {
            break;
        }
        rows.push(Row {
            surface: paper.surface.into(),
            runs: times.len(),
            time_s: spread(&times),
            modes: Range {
                mean: modes.iter().sum::<usize>() as f64 / modes.len() as f64,
                min: modes.iter().copied().min().unwrap_or(0),
                max: modes.iter().copied().max().unwrap_or(0),
            },
            vertices: Mean {
                mean: vertices.iter().sum::<f64>() / vertices.len() as f64,
            },
            converged_runs: converged,
            shared_class_runs,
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
