//! The command-line contract: commands, flags, JSON keys and exit codes.

use crate::common;

use std::process::{Command, Output};

fn pathmodes(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(args)
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs")
}

fn temp(name: &str) -> std::path::PathBuf {
    common::scratch("cli").join(name)
}

#[test]
fn run_prints_a_table_and_writes_the_json_contract() {
    let out = temp("run.json");
    let o = pathmodes(&[
        "run",
        "worlds/plane-two-discs.toml",
        "--seed",
        "4",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("converged"), "{stdout}");
    assert!(stdout.contains("3 modes"), "{stdout}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["problem"], "plane-two-discs");
    assert_eq!(v["space"], "plane");
    assert_eq!(v["seed"], 4);
    assert_eq!(v["termination"], "converged");
    assert_eq!(v["converged"], true);
    assert!(v["time_s"].as_f64().unwrap() > 0.0);
    assert!(v["roadmap"]["vertices"].as_u64().unwrap() > 2);
    assert!(v["roadmap"]["edges"].as_u64().unwrap() > 1);
    let modes = v["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3);
    for m in modes {
        assert!(m["cost"].as_f64().unwrap() >= 9.0 - 1e-9);
        assert!(m["converged"].as_bool().unwrap());
        let states = m["states"].as_array().unwrap();
        let points = m["points"].as_array().unwrap();
        assert_eq!(states.len(), points.len());
        assert_eq!(states[0].as_array().unwrap().len(), 2);
        assert_eq!(points[0].as_array().unwrap().len(), 3);
        assert_eq!(points[0][2], 0.0);
        assert_eq!(states[0][0], 0.5);
        assert!(m["class"].is_null() || m["class"].is_string());
    }
    // The scene, for pictures and viewers: the two discs, start and goal.
    let scene = &v["scene"];
    assert_eq!(scene["space"]["kind"], "plane");
    assert_eq!(scene["circles"].as_array().unwrap().len(), 2);
    assert_eq!(scene["start"][0], 0.5);
    assert_eq!(scene["start_point"][2], 0.0);
    assert!(scene["params"]["epsilon"].as_f64().unwrap() > 0.0);
}

#[test]
fn time_limit_stops_a_run_and_says_so() {
    let out = temp("limit.json");
    let o = pathmodes(&[
        "run",
        "worlds/torus.toml",
        "--time-limit",
        "0.05",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["termination"], "time_limit");
    assert_eq!(v["converged"], false);
    assert!(v["time_s"].as_f64().unwrap() < 0.5);
}

#[test]
fn planner_keys_set_from_the_command_line() {
    let out = temp("planner.json");
    let o = pathmodes(&[
        "run",
        "worlds/plane-two-discs.toml",
        "--planner",
        "max_failures=50",
        "--planner",
        "delta_fraction = 0.2",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["scene"]["params"]["max_failures"], 50);
    assert_eq!(v["scene"]["params"]["delta_fraction"], 0.2);
    // An unknown key, a value of the wrong type, no `=`: exit code 3, naming the setting.
    for bad in ["max_failure=50", "max_failures=\"many\"", "max_failures"] {
        let o = pathmodes(&["run", "worlds/plane-two-discs.toml", "--planner", bad]);
        assert_eq!(o.status.code(), Some(3), "{bad}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("--planner"), "{bad}: {err}");
    }
}

#[test]
fn bad_input_gets_a_message_and_exit_code_3() {
    let file = temp("bad.toml");
    std::fs::write(
        &file,
        "name = \"x\"\n[space]\nkind = \"cube\"\n[query]\nstart = [0.0]\ngoal = [1.0]\n",
    )
    .unwrap();
    let o = pathmodes(&["run", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(3));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.starts_with("Error: unknown space kind \"cube\""),
        "{err}"
    );

    std::fs::write(&file, "name = \"x\"\ncolour = 1\n").unwrap();
    let o = pathmodes(&["run", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(3));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown field `colour`"), "{err}");
    assert!(err.contains("bad.toml"), "{err}");
}

#[test]
fn start_in_collision_names_the_obstacle() {
    let file = temp("collide.toml");
    std::fs::write(
        &file,
        "name = \"x\"\n[space]\nkind = \"plane\"\nbounds = [[0.0, 10.0], [0.0, 10.0]]\n\
         [[obstacles]]\ncircle = { center = [5.0, 5.0], radius = 1.0 }\n\
         [query]\nstart = [5.0, 5.5]\ngoal = [9.0, 9.0]\n",
    )
    .unwrap();
    let o = pathmodes(&["run", file.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(3));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("start [5.0, 5.5] is in collision with obstacle 0 (circle"),
        "{err}"
    );
}

#[test]
fn a_missing_file_is_exit_code_4() {
    let o = pathmodes(&["run", "worlds/does-not-exist.toml"]);
    assert_eq!(o.status.code(), Some(4));
    assert!(String::from_utf8_lossy(&o.stderr).contains("does-not-exist.toml"));
}

#[test]
fn a_bad_flag_is_exit_code_2() {
    let o = pathmodes(&["run", "worlds/torus.toml", "--fast"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn bench_paper_writes_its_json_contract() {
    let out = temp("paper.json");
    let o = pathmodes(&[
        "bench",
        "paper",
        "--runs",
        "1",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let rows = v["rows"].as_array().unwrap();
    let surfaces: Vec<&str> = rows
        .iter()
        .map(|r| r["surface"].as_str().unwrap())
        .collect();
    assert_eq!(surfaces, ["sphere", "mobius", "torus", "klein"]);
    for r in rows {
        assert_eq!(r["runs"], 1);
        for k in ["mean", "std", "median"] {
            assert!(r["time_s"][k].as_f64().is_some(), "{r}");
        }
        for k in ["mean", "min", "max"] {
            assert!(r["modes"][k].as_f64().is_some(), "{r}");
        }
        assert!(r["vertices"]["mean"].as_f64().unwrap() > 2.0);
    }
}

/// The mode rows of a printed table: (cost, class) per mode.
fn table_rows(stdout: &str) -> Vec<(String, String)> {
    stdout
        .lines()
        .skip_while(|l| !l.trim_start().starts_with("mode"))
        .skip(1)
        .take_while(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()))
        .map(|l| {
            let words: Vec<&str> = l.split_whitespace().collect();
            (words[1].to_string(), words[4..].join(" "))
        })
        .collect()
}

#[test]
fn the_demo_runs_the_run_pipeline_and_writes_its_picture_here() {
    let dir = temp("demo");
    std::fs::create_dir_all(&dir).unwrap();
    let picture = dir.join("pathmodes-demo.png");
    let _ = std::fs::remove_file(&picture);
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(&dir)
        .output()
        .expect("pathmodes runs");
    let demo = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(demo.contains("pathmodes-demo.png"), "it says where: {demo}");
    let bytes = std::fs::read(&picture).expect("the demo writes pathmodes-demo.png");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // The same table as `run worlds/sphere.toml`, class labels included.
    let o = pathmodes(&["run", "worlds/sphere.toml"]);
    assert!(o.status.success());
    let run = String::from_utf8_lossy(&o.stdout).into_owned();
    let (demo_rows, run_rows) = (table_rows(&demo), table_rows(&run));
    assert!(!demo_rows.is_empty(), "{demo}");
    assert_eq!(demo_rows, run_rows, "demo:\n{demo}\nrun:\n{run}");
    assert!(demo_rows.iter().all(|(_, class)| class != "-"), "{demo}");
}

/// `bench recall` writes its JSON contract, and its worlds as problem files that load.
#[test]
fn bench_stability_writes_its_json_contract() {
    let out = temp("stability.json");
    let o = pathmodes(&[
        "--quiet",
        "bench",
        "stability",
        "worlds/plane-two-discs.toml",
        "--seeds",
        "3",
        "--time-limit",
        "20",
        "--json",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let summary = &v["summary"];
    for key in [
        "problems",
        "seeds",
        "modes",
        "stable_share",
        "converged_runs",
        "median_time_s",
    ] {
        assert!(!summary[key].is_null(), "summary.{key} missing: {summary}");
    }
    assert_eq!(summary["problems"], 1);
    assert_eq!(summary["seeds"], 3);
    let problem = &v["problems"][0];
    assert_eq!(problem["name"], "worlds/plane-two-discs.toml");
    assert!(problem["converged_runs"].is_u64());
    // Two discs: the straight path between them and the two round them, each found by
    // every seed (the world converges in well under a second).
    let modes = problem["modes"].as_array().unwrap();
    assert_eq!(modes.len(), 3, "{modes:?}");
    for m in modes {
        assert!(m["cost"].is_f64());
        assert_eq!(m["seeds_found"], 3, "{m}");
    }
    assert_eq!(summary["stable_share"], 1.0);
    assert_eq!(summary["modes"], 3);
}

#[test]
fn bench_recall_writes_its_json_contract() {
    let out = temp("recall.json");
    let dir = temp("recall-worlds");
    let o = pathmodes(&[
        "--quiet",
        "bench",
        "recall",
        // World 0 of world seed 1: its ground truth takes milliseconds (world 1 is a
        // dense one whose enumeration runs into the step limit).
        "--worlds",
        "1",
        "--seeds",
        "1",
        "--json",
        out.to_str().unwrap(),
        "--save-worlds",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let summary = &v["summary"];
    for key in [
        "worlds",
        "runs",
        "required",
        "found",
        "recall",
        "false_modes",
        "median_time_s",
    ] {
        assert!(!summary[key].is_null(), "summary.{key} missing: {summary}");
    }
    let worlds = v["worlds"].as_array().unwrap();
    assert_eq!(worlds.len() + v["skipped"].as_array().unwrap().len(), 1);
    let mut found = 0;
    for w in worlds {
        assert!(w["name"].is_string() && w["required"].is_u64());
        for r in w["runs"].as_array().unwrap() {
            assert_eq!(r["seed"], 1);
            found += r["found"].as_u64().unwrap();
            for key in ["missed", "false_modes", "time_s"] {
                assert!(!r[key].is_null(), "run.{key} missing: {r}");
            }
        }
    }
    assert_eq!(summary["found"].as_u64().unwrap(), found);
    let saved = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(saved, 1);
    for entry in std::fs::read_dir(&dir).unwrap() {
        pathmodes::io::load_problem(&entry.unwrap().path()).unwrap();
    }
}
