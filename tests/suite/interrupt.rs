//! Anytime for real: Ctrl-C (SIGINT) and `--time-limit` stop a run or a benchmark within
//! 200 ms and still write complete results; SIGKILL never leaves a truncated output file.
#![cfg(unix)]

use crate::common;

use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// How long after the signal the process must have exited.
const LATENCY: Duration = Duration::from_millis(200);

/// A copy of `worlds/NAME.toml` that would run for a very long time (M = 10⁸, no useful
/// time limit), in `dir`.
fn slow_problem(name: &str, dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(common::root().join(format!("worlds/{name}.toml")))
        .expect("the world exists");
    let mut out = String::new();
    for line in text.lines() {
        if line.starts_with("max_failures") || line.starts_with("time_limit") {
            continue;
        }
        out.push_str(line);
        out.push('\n');
        if line == "[planner]" {
            out.push_str("max_failures = 100000000\ntime_limit = 1000.0\n");
        }
    }
    if !out.contains("max_failures = 100000000") {
        out.push_str("[planner]\nmax_failures = 100000000\ntime_limit = 1000.0\n");
    }
    let path = dir.join(format!("{name}-slow.toml"));
    std::fs::write(&path, out).unwrap();
    path
}

fn scratch(name: &str) -> PathBuf {
    let dir = common::scratch(&format!("interrupt-{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(args)
        .arg("--quiet")
        .current_dir(common::root())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("pathmodes starts")
}

fn signal(child: &Child, name: &str) {
    let ok = Command::new("kill")
        .args([&format!("-{name}"), &child.id().to_string()])
        .status()
        .expect("kill runs")
        .success();
    assert!(ok, "kill -{name} failed");
}

/// Wait for the child to exit, polling every millisecond; its status and the time it took.
fn wait_timed(child: &mut Child, limit: Duration) -> (ExitStatus, Duration) {
    let from = Instant::now();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            return (status, from.elapsed());
        }
        if from.elapsed() > limit {
            let _ = child.kill();
            panic!("still running {limit:?} after the signal");
        }
        std::thread::sleep(Duration::from_millis(1));
    }
}

fn stderr_of(child: &mut Child) -> String {
    use std::io::Read;
    let mut s = String::new();
    child.stderr.take().unwrap().read_to_string(&mut s).unwrap();
    s
}

fn json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).expect("the output exists");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn ctrl_c_stops_a_run_within_200_ms_and_writes_the_modes_found_so_far() {
    let dir = scratch("run");
    let mut latencies = Vec::new();
    for (name, repeat) in [("se2-three-windows", 2), ("torus", 2)] {
        let problem = slow_problem(name, &dir);
        for k in 0..repeat {
            let out = dir.join(format!("{name}-{k}.json"));
            let mut child = spawn(&[
                "run",
                problem.to_str().unwrap(),
                "--json",
                out.to_str().unwrap(),
            ]);
            std::thread::sleep(Duration::from_millis(1000));
            assert!(
                child.try_wait().unwrap().is_none(),
                "{name} ended by itself"
            );
            signal(&child, "INT");
            let (status, took) = wait_timed(&mut child, Duration::from_secs(10));
            let stderr = stderr_of(&mut child);
            latencies.push(took.as_secs_f64() * 1e3);
            assert_eq!(status.code(), Some(130), "{name}: {stderr}");
            assert!(took < LATENCY, "{name}: exited {took:?} after SIGINT");
            assert!(stderr.contains("Error: interrupted"), "{stderr}");
            let v = json(&out);
            assert_eq!(v["termination"], "interrupted");
            assert_eq!(v["converged"], false);
            assert!(v["time_s"].as_f64().unwrap() >= 0.9, "{v}");
            let modes = v["modes"].as_array().unwrap();
            assert!(!modes.is_empty(), "{name}: a second finds modes");
            for m in modes {
                assert!(m["cost"].as_f64().unwrap() > 0.0);
                assert!(!m["states"].as_array().unwrap().is_empty());
            }
            assert!(v["scene"].is_object(), "the whole result is written");
        }
    }
    eprintln!("SIGINT → exit latencies (ms): {latencies:.1?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ctrl_c_stops_a_benchmark_and_writes_the_runs_completed() {
    let dir = scratch("bench");
    let out = dir.join("paper.json");
    let mut child = spawn(&[
        "bench",
        "paper",
        "--runs",
        "50",
        "--json",
        out.to_str().unwrap(),
    ]);
    std::thread::sleep(Duration::from_millis(1500));
    signal(&child, "INT");
    let (status, took) = wait_timed(&mut child, Duration::from_secs(10));
    let stderr = stderr_of(&mut child);
    eprintln!("bench: SIGINT → exit {:.1} ms", took.as_secs_f64() * 1e3);
    assert_eq!(status.code(), Some(130), "{stderr}");
    assert!(took < LATENCY, "exited {took:?} after SIGINT");
    let v = json(&out);
    assert_eq!(v["termination"], "interrupted");
    let rows = v["rows"].as_array().unwrap();
    assert!(
        rows.len() <= 1,
        "the first surface of four was not done: {v}"
    );
    for r in rows {
        assert!(r["runs"].as_u64().unwrap() >= 1);
        assert!(r["runs"].as_u64().unwrap() < 50);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_time_limit_stops_a_slow_run_on_time() {
    let dir = scratch("limit");
    let problem = slow_problem("se2-three-windows", &dir);
    let out = dir.join("limit.json");
    let started = Instant::now();
    let mut child = spawn(&[
        "run",
        problem.to_str().unwrap(),
        "--time-limit",
        "0.5",
        "--json",
        out.to_str().unwrap(),
    ]);
    let (status, _) = wait_timed(&mut child, Duration::from_secs(10));
    let took = started.elapsed();
    assert!(status.success(), "{}", stderr_of(&mut child));
    assert!(took < Duration::from_millis(500) + LATENCY, "took {took:?}");
    let v = json(&out);
    assert_eq!(v["termination"], "time_limit");
    assert!(!v["modes"].as_array().unwrap().is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_time_limit_bounds_every_benchmark_run() {
    let dir = scratch("bench-limit");
    let out = dir.join("paper.json");
    let mut child = spawn(&[
        "bench",
        "paper",
        "--runs",
        "1",
        "--time-limit",
        "0.05",
        "--json",
        out.to_str().unwrap(),
    ]);
    let (status, _) = wait_timed(&mut child, Duration::from_secs(20));
    assert!(status.success(), "{}", stderr_of(&mut child));
    let v = json(&out);
    assert_eq!(v["termination"], "completed");
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for r in rows {
        assert_eq!(
            r["converged_runs"], 0,
            "50 ms is too short to converge: {r}"
        );
        assert!(r["time_s"]["mean"].as_f64().unwrap() < 0.05 + 0.2, "{r}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Whether `name` is the temporary file of an atomic write of `output`:
/// `.NAME.PID.XXXXXX.tmp` (a random suffix per write), or `.NAME.PID.tmp` as earlier
/// versions wrote it.
fn is_temporary_of(name: &str, output: &str) -> bool {
    let Some(middle) = name
        .strip_prefix(&format!(".{output}."))
        .and_then(|rest| rest.strip_suffix(".tmp"))
    else {
        return false;
    };
    let (pid, random) = middle.split_once('.').unwrap_or((middle, "x"));
    !pid.is_empty()
        && pid.bytes().all(|b| b.is_ascii_digit())
        && !random.is_empty()
        && random.bytes().all(|b| b.is_ascii_alphanumeric())
}

#[test]
fn sigkill_at_any_moment_leaves_no_truncated_output() {
    let dir = scratch("kill");
    let problem = slow_problem("se2-three-windows", &dir);
    // The run writes its result after 0.4 s; the kills fall around that moment (the time to
    // start the process and load the problem varies), and some before and after it.
    let trials = 30;
    let (mut absent, mut complete, mut temporaries) = (0, 0, 0);
    for k in 0..trials {
        let case = dir.join(format!("{k:02}"));
        std::fs::create_dir_all(&case).unwrap();
        let out = case.join("out.json");
        let mut child = spawn(&[
            "run",
            problem.to_str().unwrap(),
            "--time-limit",
            "0.4",
            "--json",
            out.to_str().unwrap(),
        ]);
        let at = 380 + (k * 97) % 60; // ms after the start, spread over 380..440
        std::thread::sleep(Duration::from_millis(at as u64));
        signal(&child, "KILL");
        let _ = wait_timed(&mut child, Duration::from_secs(10));
        for entry in std::fs::read_dir(&case).unwrap() {
            let name = entry.unwrap().file_name().to_string_lossy().into_owned();
            if name == "out.json" {
                let v = json(&out);
                assert_eq!(v["termination"], "time_limit", "trial {k}");
                assert!(v["scene"].is_object(), "trial {k}: the file is complete");
                complete += 1;
            } else {
                assert!(
                    is_temporary_of(&name, "out.json"),
                    "trial {k}: stray file {name:?}"
                );
                temporaries += 1;
            }
        }
        if !out.exists() {
            absent += 1;
        }
    }
    eprintln!(
        "SIGKILL trials: {trials}; output absent {absent}, complete {complete}; \
         temporary files left by kills during the write: {temporaries}"
    );
    assert_eq!(absent + complete, trials);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn temporary_names_are_recognized() {
    assert!(is_temporary_of(".out.json.1234.tmp", "out.json"));
    assert!(!is_temporary_of(".out.json.tmp", "out.json"));
    assert!(!is_temporary_of("out.json.1234.tmp", "out.json"));
    assert!(!is_temporary_of(".out.json.12a.tmp", "out.json"));
    assert!(is_temporary_of(".out.json.1234.aB3xY9.tmp", "out.json"));
    assert!(!is_temporary_of(".out.json.1234..tmp", "out.json"));
    assert!(!is_temporary_of(".out.json.12a.aB3xY9.tmp", "out.json"));
}
