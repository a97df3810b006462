//! Every `worlds/*.toml` gives, for seeds 1 and 2, the very `modes` it gave when
//! `tests/data/mode_digests.toml` was recorded: a digest of the `modes` array of
//! `pathmodes run FILE --seed S --json OUT` per world and seed, so that a change meant to
//! keep behaviour (a refactoring) is checked bit for bit on every scenario.
//!
//! Regenerate with `PATHMODES_RECORD_DIGESTS=1 cargo test --release --test suite mode_digests::`
//! only when a change is *meant* to change modes (and say so in its commit).

use crate::common;

use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Mutex;

/// The environment variable that makes the test write the digests instead of checking.
const RECORD: &str = "PATHMODES_RECORD_DIGESTS";

/// The seeds every world runs with.
const SEEDS: [u64; 2] = [1, 2];

/// A time limit no world comes near: a run that ends by its time limit is not
/// reproducible (where it stops depends on the machine's load), so every run must
/// converge and the limit is only a guard against a hang.
const TIME_LIMIT_S: &str = "3600";

fn digests_file() -> PathBuf {
    common::root().join("tests/data/mode_digests.toml")
}

/// What one run gave: the digest of its `modes` and how many there were.
#[derive(Clone, Debug, PartialEq)]
struct Outcome {
    digest: String,
    modes: usize,
}

/// The key of a world and seed in the digests file, e.g. `"plane-cup seed 1"`.
fn key(world: &Path, seed: u64) -> String {
    let stem = world
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    format!("{stem} seed {seed}")
}

/// JSON text with object keys sorted at every level, so that the digest does not depend
/// on the order serde_json keeps keys in (its `preserve_order` feature).
fn canonical(v: &Value, out: &mut String) {
    match v {
        Value::Array(items) => {
            out.push('[');
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                canonical(item, out);
            }
            out.push(']');
        }
        Value::Object(map) => {
            let sorted: BTreeMap<&String, &Value> = map.iter().collect();
            out.push('{');
            for (i, (k, item)) in sorted.into_iter().enumerate() {
                if i > 0 {
                    out.push(',');
                }
                out.push_str(&Value::String(k.clone()).to_string());
                out.push(':');
                canonical(item, out);
            }
            out.push('}');
        }
        scalar => out.push_str(&scalar.to_string()),
    }
}

/// 64-bit FNV-1a: stable across platforms and Rust versions (unlike `DefaultHasher`).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Run `pathmodes run` on one world and seed; the outcome, or why it is not one.
fn run_one(world: &Path, seed: u64, scratch: &Path) -> Result<Outcome, String> {
    let name = key(world, seed);
    let out = scratch.join(format!("{}.json", name.replace(' ', "-")));
    let output = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .arg("run")
        .arg(world)
        .args(["--seed", &seed.to_string(), "--time-limit", TIME_LIMIT_S])
        .arg("--json")
        .arg(&out)
        // Runs go side by side, one thread each; results do not depend on the count
        // (tests/determinism.rs), one thread each just keeps the machine's cores apart.
        .env("RAYON_NUM_THREADS", "1")
        .current_dir(common::root())
        .output()
        .map_err(|e| format!("{name}: pathmodes did not start: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "{name}: pathmodes failed: {}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    let text =
        std::fs::read_to_string(&out).map_err(|e| format!("{name}: no JSON written: {e}"))?;
    let json: Value =
        serde_json::from_str(&text).map_err(|e| format!("{name}: JSON does not parse: {e}"))?;
    let termination = json["termination"].as_str().unwrap_or("?");
    if termination != "converged" {
        return Err(format!(
            "{name}: the run ended by {termination}, not by converging; its modes are not \
             reproducible (cap its iterations instead)"
        ));
    }
    let modes = &json["modes"];
    let mut text = String::new();
    canonical(modes, &mut text);
    Ok(Outcome {
        digest: format!("{:016x}", fnv1a(text.as_bytes())),
        modes: modes.as_array().map_or(0, Vec::len),
    })
}

/// Every world and seed, run side by side on as many workers as the machine has cores.
fn run_all(scratch: &Path) -> BTreeMap<String, Result<Outcome, String>> {
    let jobs: Vec<(PathBuf, u64)> = common::world_files()
        .into_iter()
        .flat_map(|w| SEEDS.map(|s| (w.clone(), s)))
        .collect();
    let queue = Mutex::new(jobs.into_iter());
    let results = Mutex::new(BTreeMap::new());
    let workers = std::thread::available_parallelism().map_or(2, |n| n.get());
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let next = queue.lock().expect("queue lock").next();
                    let Some((world, seed)) = next else { break };
                    let outcome = run_one(&world, seed, scratch);
                    results
                        .lock()
                        .expect("results lock")
                        .insert(key(&world, seed), outcome);
                }
            });
        }
    });
    results.into_inner().expect("results lock")
}

/// The recorded outcomes: `"world seed S" = { digest = "...", modes = N }` lines.
fn read_recorded() -> BTreeMap<String, Outcome> {
    let path = digests_file();
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (record it with {RECORD}=1)", path.display()));
    let table: toml::Table = text
        .parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let digests = table
        .get("digests")
        .and_then(toml::Value::as_table)
        .unwrap_or_else(|| panic!("{}: no [digests] table", path.display()));
    digests
        .iter()
        .map(|(k, v)| {
            let digest = v.get("digest").and_then(toml::Value::as_str);
            let modes = v.get("modes").and_then(toml::Value::as_integer);
            let (Some(digest), Some(modes)) = (digest, modes) else {
                panic!("{}: {k} needs digest and modes", path.display());
            };
            let modes = usize::try_from(modes).expect("a mode count ≥ 0");
            (
                k.clone(),
                Outcome {
                    digest: digest.to_string(),
                    modes,
                },
            )
        })
        .collect()
}

fn write_recorded(outcomes: &BTreeMap<String, Outcome>) {
    let commit = Command::new("git")
        .args(["rev-parse", "HEAD"])
        .current_dir(common::root())
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown".into());
    let mut text = String::from(
        "# Digests (64-bit FNV-1a of the canonical JSON text) of the `modes` array of\n\
         # `pathmodes run worlds/WORLD.toml --seed S --json OUT`, checked by\n\
         # tests/suite/mode_digests.rs. Regenerate them\n\
         # (`PATHMODES_RECORD_DIGESTS=1 cargo test --release --test suite mode_digests::`) ONLY when a\n\
         # change is meant to change modes; for any other change a mismatch is a bug.\n",
    );
    text.push_str(&format!("commit = \"{commit}\"\n\n[digests]\n"));
    for (k, o) in outcomes {
        text.push_str(&format!(
            "\"{k}\" = {{ digest = \"{}\", modes = {} }}\n",
            o.digest, o.modes
        ));
    }
    let path = digests_file();
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).expect("create tests/data");
    }
    std::fs::write(&path, text).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    eprintln!("recorded {} digests in {}", outcomes.len(), path.display());
}

#[test]
fn every_world_gives_its_recorded_modes() {
    let scratch = common::scratch("mode-digests");
    let started = std::time::Instant::now();
    let results = run_all(&scratch);
    eprintln!(
        "{} runs in {:.1} s",
        results.len(),
        started.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&scratch);
    let mut failures: Vec<String> = Vec::new();
    let mut outcomes = BTreeMap::new();
    for (k, r) in results {
        match r {
            Ok(o) => {
                outcomes.insert(k, o);
            }
            Err(e) => failures.push(e),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    if std::env::var_os(RECORD).is_some() {
        write_recorded(&outcomes);
        return;
    }
    let recorded = read_recorded();
    for (k, o) in &outcomes {
        match recorded.get(k) {
            None => failures.push(format!("{k}: no recorded digest (record with {RECORD}=1)")),
            Some(r) if r != o => failures.push(format!(
                "{k}: modes differ from the recorded ones: {} modes, digest {} (recorded: {} \
                 modes, digest {})",
                o.modes, o.digest, r.modes, r.digest
            )),
            Some(_) => {}
        }
    }
    for k in recorded.keys().filter(|k| !outcomes.contains_key(*k)) {
        failures.push(format!("{k}: recorded, but its world is gone"));
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
