//! `pathmodes bench recall`: mode recall and precision on seeded random plane worlds,
//! checked against the taut-path ground truth of `pathmodes verify`.

use super::args::BenchRecallArgs;
use super::recall_world::{EXTENT, RecallWorld};
use crate::commands::estimate;
use crate::interrupt;
use crate::progress::Bars;
use anyhow::Context;
use pathmodes::Termination;
use pathmodes::homotopy::verify;
use pathmodes::io::{parse_problem, write_atomic};
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// The widest gap a world may have that still counts as narrow: 1 % of the extent.
const NARROW: f64 = 0.01 * EXTENT;

#[derive(Serialize)]
struct Summary {
    worlds: usize,
    runs: usize,
    required: usize,
    found: usize,
    recall: f64,
    false_modes: usize,
    median_time_s: f64,
}

#[derive(Serialize, Clone)]
struct RunRecord {
    seed: u64,
    found: usize,
    missed: Vec<f64>,
    false_modes: usize,
    time_s: f64,
    /// Extension: how the run ended (`converged`, `time_limit`, ...).
    termination: String,
    /// Extension: the costs of the modes that are not taut paths.
    false_costs: Vec<f64>,
}

#[derive(Serialize)]
struct WorldRecord {
    name: String,
    required: usize,
    runs: Vec<RunRecord>,
    /// Extension: the required taut paths' lengths.
    required_lengths: Vec<f64>,
    /// Extension: the narrowest gap between obstacles that do not touch.
    narrowest_gap: f64,
}

#[derive(Serialize)]
struct Report {
    summary: Summary,
    worlds: Vec<WorldRecord>,
    /// Extension: worlds left out because their taut-path ground truth exceeded the
    /// enumerator's limits (dense worlds of many polygons).
    skipped: Vec<String>,
    /// Extension: the same measures on worlds whose gaps may be narrower than 1 % of the
    /// extent (`--narrow-worlds`), kept apart from the summary.
    #[serde(skip_serializing_if = "Option::is_none")]
    narrow: Option<Box<Report>>,
}

/// `pathmodes bench recall`.
///
/// Runs are independent and run side by side, one single-threaded estimator per worker
/// (as `bench paper`): a run's time is its one-core time, its modes those of its seed.
pub fn bench_recall(args: BenchRecallArgs, quiet: bool) -> anyhow::Result<()> {
    anyhow::ensure!(args.worlds >= 1, "--worlds must be at least 1");
    anyhow::ensure!(args.seeds >= 1, "--seeds must be at least 1");
    let worlds: Vec<RecallWorld> = (0..args.worlds)
        .map(|i| RecallWorld::generate(args.world_seed, i, NARROW))
        .collect();
    let mut report = measure(&worlds, &args, quiet)?;
    if args.narrow_worlds > 0 {
        // Gaps from 0.1 % of the extent up: what sampling finds there is luck.
        let narrow: Vec<RecallWorld> = (0..args.narrow_worlds)
            .map(|i| {
                let mut w =
                    RecallWorld::generate(args.world_seed ^ 0x6e61_7272_6f77, i, 0.1 * NARROW);
                w.name = format!("recall-narrow-{}-{i}", args.world_seed);
                w
            })
            .collect();
        report.narrow = Some(Box::new(measure(&narrow, &args, quiet)?));
    }
    print_summary("worlds", &report.summary);
    if !report.skipped.is_empty() {
        println!(
            "left out (no ground truth within the enumerator's limits): {}",
            report.skipped.join(", ")
        );
    }
    if let Some(n) = &report.narrow {
        print_summary("narrow worlds", &n.summary);
    }
    if let Some(out) = &args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the report")?;
        write_atomic(out, text.as_bytes())?;
    }
    Ok(())
}

fn print_summary(what: &str, s: &Summary) {
    println!(
        "{what}: {} worlds, {} runs: found {} of {} required taut paths (recall {:.2} %), {} false modes, median time {:.3} s",
        s.worlds,
        s.runs,
        s.found,
        s.required,
        100.0 * s.recall,
        s.false_modes,
        s.median_time_s
    );
}

fn measure(worlds: &[RecallWorld], args: &BenchRecallArgs, quiet: bool) -> anyhow::Result<Report> {
    if let Some(dir) = &args.save_worlds {
        std::fs::create_dir_all(dir).map_err(|source| pathmodes::Error::Io {
            path: dir.clone(),
            source,
        })?;
        for w in worlds {
            write_atomic(
                &dir.join(format!("{}.toml", w.name)),
                w.to_toml().as_bytes(),
            )?;
        }
    }
    let stop = interrupt::install();
    let bars = Bars::new(quiet);
    let jobs: Vec<(usize, u64)> = (0..worlds.len())
        .flat_map(|w| (1..=args.seeds).map(move |s| (w, s)))
        .collect();
    let workers = rayon::current_num_threads().clamp(1, jobs.len());
    let next = AtomicUsize::new(0);
    type Outcome = (RunRecord, Vec<f64>);
    let results: Mutex<Vec<Option<Outcome>>> = Mutex::new((0..jobs.len()).map(|_| None).collect());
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
                    let (w, seed) = jobs[k];
                    match pool.install(|| run_once(&worlds[w], seed, args, &stop, &bars)) {
                        Ok(r) => lock(&results)[k] = r,
                        Err(e) => {
                            lock(&first_error).get_or_insert(e);
                            return;
                        }
                    }
                }
            });
        }
    });
    bars.finish();
    if let Some(e) = first_error.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e);
    }
    if interrupt::raised(&stop) {
        return Err(pathmodes::Error::Interrupted {
            what: "bench recall stopped before its runs completed".into(),
        }
        .into());
    }
    let results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    let lengths: Vec<Option<Vec<f64>>> = results
        .iter()
        .map(|r| r.as_ref().map(|(_, l)| l.clone()))
        .collect();
    let mut records: Vec<WorldRecord> = worlds
        .iter()
        .map(|w| WorldRecord {
            name: w.name.clone(),
            required: 0,
            runs: Vec::new(),
            required_lengths: Vec::new(),
            narrowest_gap: w.narrowest_gap,
        })
        .collect();
    for ((w, _), r) in jobs.iter().zip(results) {
        if let Some((record, _)) = r {
            records[*w].runs.push(record);
        }
    }
    // The required set is the ground truth's: each run reports it, the same for every
    // run of a world (`verify` judges isolation within a bound of the scene's own).
    for (w, r) in jobs.iter().map(|(w, _)| *w).zip(&lengths) {
        if let Some(l) = r
            && l.len() >= records[w].required_lengths.len()
        {
            records[w].required = l.len();
            records[w].required_lengths = l.clone();
        }
    }
    // Worlds whose ground truth could not be enumerated have no runs: reported apart.
    let skipped: Vec<String> = records
        .iter()
        .filter(|w| w.runs.is_empty())
        .map(|w| w.name.clone())
        .collect();
    records.retain(|w| !w.runs.is_empty());
    let runs: Vec<&RunRecord> = records.iter().flat_map(|w| &w.runs).collect();
    let required: usize = runs.iter().map(|r| r.found + r.missed.len()).sum();
    let found: usize = runs.iter().map(|r| r.found).sum();
    let mut times: Vec<f64> = runs.iter().map(|r| r.time_s).collect();
    times.sort_by(f64::total_cmp);
    let median_time_s = times.get(times.len() / 2).copied().unwrap_or(0.0);
    Ok(Report {
        summary: Summary {
            worlds: records.len(),
            runs: runs.len(),
            required,
            found,
            recall: if required == 0 {
                1.0
            } else {
                found as f64 / required as f64
            },
            false_modes: runs.iter().map(|r| r.false_modes).sum(),
            median_time_s,
        },
        worlds: records,
        skipped,
        narrow: None,
    })
}

fn run_once(
    world: &RecallWorld,
    seed: u64,
    args: &BenchRecallArgs,
    stop: &Arc<std::sync::atomic::AtomicBool>,
    bars: &Bars,
) -> anyhow::Result<Option<(RunRecord, Vec<f64>)>> {
    let mut loaded = parse_problem(&world.to_toml(), format!("{}.toml", world.name).as_ref())?;
    let params = loaded.problem.params_mut();
    params.seed = seed;
    params.time_limit = Some(args.time_limit);
    params.validate()?;
    let epsilon = loaded.problem.epsilon();
    bars.start(format!("{} seed {seed}", world.name));
    let set = estimate(&loaded.problem, Some(loaded.scene.clone()), stop, bars)?;
    let report = match verify(&set, &loaded.scene, epsilon) {
        Ok(report) => report,
        Err(e) => {
            bars.println(format!("{} seed {seed}: no ground truth: {e}", world.name));
            return Ok(None);
        }
    };
    let missed: Vec<f64> = report
        .missed_required()
        .iter()
        .map(|&i| report.truth[i].length)
        .collect();
    let false_modes = report.false_modes();
    let found = report
        .truth
        .iter()
        .filter(|t| t.required && t.found_by.is_some())
        .count();
    if set.termination != Termination::Interrupted {
        bars.println(format!(
            "{} seed {seed}: {} modes, {found} of {} required found, {} false, {:.3} s, {}",
            world.name,
            set.modes.len(),
            found + missed.len(),
            false_modes.len(),
            set.time_s,
            set.termination
        ));
    }
    Ok(Some((
        RunRecord {
            seed,
            found,
            missed,
            false_modes: false_modes.len(),
            time_s: set.time_s,
            termination: set.termination.to_string(),
            false_costs: false_modes.iter().map(|&i| report.modes[i].cost).collect(),
        },
        report
            .truth
            .iter()
            .filter(|t| t.required)
            .map(|t| t.length)
            .collect(),
    )))
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}
