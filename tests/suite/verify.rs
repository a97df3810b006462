//! `verify` against the taut-path ground truth: on every plane polygon scenario of
//! `worlds/` no false mode, and every required taut path found, in 10 seeds of 10; and
//! the command's exit codes.

use crate::common;

use pathmodes::ModeSet;
use pathmodes::homotopy::{label_modes, taut_paths, verify};
use pathmodes::io::load_problem;
use pathmodes::pipeline::RunOptions;
use std::process::Command;

/// The worlds the ground truth covers: plane, polygons only, point robot.
fn polygon_worlds() -> Vec<std::path::PathBuf> {
    common::world_files()
        .into_iter()
        .filter(|f| {
            let s = load_problem(f).expect("world loads").scene;
            s.space.as_ref().is_some_and(|sp| sp.kind() == "plane")
                && !s.polygons.is_empty()
                && s.circles.is_empty()
                && s.robot.radius == 0.0
        })
        .collect()
}

fn run(file: &std::path::Path, seed: u64) -> ModeSet {
    let mut loaded = load_problem(file).expect("world loads");
    loaded.problem.params_mut().seed = seed;
    let mut set = loaded.problem.run(&RunOptions::default()).unwrap();
    set.scene = Some(loaded.scene);
    label_modes(&mut set);
    set
}

#[test]
fn every_polygon_world_finds_every_required_taut_path_in_ten_seeds() {
    let worlds = polygon_worlds();
    assert!(
        worlds.len() >= 2,
        "plane-cup and plane-maze at least: {worlds:?}"
    );
    for file in &worlds {
        let loaded = load_problem(file).unwrap();
        let epsilon = loaded.problem.epsilon();
        let mut required = 0;
        for seed in 1..=10 {
            let set = run(file, seed);
            let report = verify(&set, &loaded.scene, epsilon).unwrap();
            assert!(
                report.false_modes().is_empty(),
                "{} seed {seed}: false modes {:?}",
                file.display(),
                report.modes
            );
            required = report.truth.iter().filter(|t| t.required).count();
            // A world whose [expect] is a measured range (`modes_min`) is known to miss
            // some required paths: it must still find at least that many, none false.
            let found = report
                .truth
                .iter()
                .filter(|t| t.required && t.found_by.is_some());
            if let Some(min) = loaded.expect.modes_min {
                assert!(
                    found.count() >= min.min(report.truth.iter().filter(|t| t.required).count()),
                    "{} seed {seed}: fewer than {min} required taut paths found",
                    file.display()
                );
                continue;
            }
            assert!(
                report.missed_required().is_empty(),
                "{} seed {seed}: missed {:?}",
                file.display(),
                report
                    .missed_required()
                    .iter()
                    .map(|&i| &report.truth[i])
                    .collect::<Vec<_>>()
            );
            required = report.truth.iter().filter(|t| t.required).count();
            assert!(required >= 1);
        }
        eprintln!(
            "{}: {required} required taut paths; all found in 10 of 10 seeds unless [expect] is a range",
            file.display()
        );
    }
}

#[test]
fn verify_reports_a_missing_mode_and_a_false_one() {
    let file = common::root().join("worlds/plane-cup.toml");
    let loaded = load_problem(&file).unwrap();
    let set = run(&file, 1);
    let eps = loaded.problem.epsilon();
    assert!(verify(&set, &loaded.scene, eps).unwrap().passed());
    // One mode fewer: a required taut path is missed.
    let mut fewer = set.clone();
    fewer.modes.pop();
    let r = verify(&fewer, &loaded.scene, eps).unwrap();
    assert_eq!((r.missed_required().len(), r.false_modes().len()), (1, 0));
    // A mode that detours far from its class's taut path is no taut path.
    let mut detour = set.clone();
    let mut extra = set.modes[0].clone();
    let mid = extra.states.len() / 2;
    extra.states.insert(mid, vec![0.5, 9.5]);
    extra.cost += 10.0;
    detour.modes.push(extra);
    let r = verify(&detour, &loaded.scene, eps).unwrap();
    assert_eq!(r.false_modes(), vec![2]);
}

#[test]
fn ground_truth_of_the_maze() {
    // Round the lower wall's right end, along the corridor above or below the pillar,
    // round the upper wall's left end: two classes of one length, then the ones winding
    // round the pillar (4 more up to 1.5 × the shortest).
    let loaded = load_problem(&common::root().join("worlds/plane-maze.toml")).unwrap();
    let paths = taut_paths(&loaded.scene, 1.5 * 18.93).unwrap();
    assert_eq!(paths.len(), 6);
    assert!((paths[0].length - paths[1].length).abs() < 1e-9);
    assert!(paths[2].length > paths[0].length + 3.9);
}

#[test]
fn verify_command_exit_codes() {
    let dir = common::scratch("verify");
    let good = dir.join("cup.json");
    let pathmodes = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_pathmodes"))
            .args(args)
            .current_dir(common::root())
            .output()
            .expect("pathmodes runs")
    };
    let o = pathmodes(&[
        "run",
        "worlds/plane-cup.toml",
        "--json",
        good.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let o = pathmodes(&[
        "verify",
        good.to_str().unwrap(),
        "--problem",
        "worlds/plane-cup.toml",
    ]);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{stdout}");
    assert!(stdout.contains("found 2 of 2 taut paths"), "{stdout}");
    // Drop a mode: exit code 6, and the miss is named with its length.
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&good).unwrap()).unwrap();
    // The run's JSON carries a class per mode and the summary.
    assert_eq!(v["classes"]["distinct"], 2, "{v}");
    assert_eq!(v["classes"]["shared"], serde_json::json!([]));
    assert!(
        v["modes"]
            .as_array()
            .unwrap()
            .iter()
            .all(|m| m["class"].is_string())
    );
    v["modes"].as_array_mut().unwrap().pop();
    let bad = dir.join("cup-missing.json");
    std::fs::write(&bad, v.to_string()).unwrap();
    let o = pathmodes(&[
        "verify",
        bad.to_str().unwrap(),
        "--problem",
        "worlds/plane-cup.toml",
    ]);
    assert_eq!(o.status.code(), Some(6));
    assert!(String::from_utf8_lossy(&o.stdout).contains("11.4340 (required)"));
    assert!(String::from_utf8_lossy(&o.stderr).starts_with("Error: verification failed"));
    // Discs are outside the ground truth: bad input, exit code 3.
    let discs = dir.join("discs.json");
    let o = pathmodes(&[
        "run",
        "worlds/plane-one-disc.toml",
        "--json",
        discs.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let o = pathmodes(&[
        "verify",
        discs.to_str().unwrap(),
        "--problem",
        "worlds/plane-one-disc.toml",
    ]);
    assert_eq!(o.status.code(), Some(3));
}

/// Which taut paths are required is the scene's, not the run's: a path that winds once
/// round a polygon has a sibling winding twice (within ε of it: the same points), longer
/// than every mode of a short run, and is not required whatever the run reports. (A
/// random world of `bench recall`, `recall-1-44`, where the required set used to depend
/// on the run's longest mode.)
#[test]
fn isolation_does_not_depend_on_the_run() {
    let text = r#"
        name = "loop-round-a-polygon"
        [space]
        kind = "plane"
        bounds = [[0.0, 10.0], [0.0, 10.0]]
        [[obstacles]]
        polygon = [[3.0214, 0.4386], [3.3775, 1.5458], [3.2145, 1.9946], [2.1273, 2.3323], [1.9689, 1.7281], [2.3251, 0.7259]]
        [[obstacles]]
        polygon = [[7.2624, 7.8262], [5.9527, 8.8463], [5.524, 8.7209], [5.326, 7.214], [6.0256, 6.7605]]
        [[obstacles]]
        polygon = [[8.3373, 6.4094], [8.4365, 8.1479], [6.7089, 8.6407], [5.9184, 6.6192]]
        [query]
        start = [0.7251272677402368, 1.845740350445303]
        goal = [9.24107720513183, 7.854166391920676]
    "#;
    let loaded = pathmodes::io::parse_problem(text, "loop.toml".as_ref()).unwrap();
    let epsilon = loaded.problem.epsilon();
    let mut set = loaded.problem.run(&RunOptions::default()).unwrap();
    set.scene = Some(loaded.scene.clone());
    let required = |set: &ModeSet| -> Vec<(f64, bool)> {
        let report = verify(set, &loaded.scene, epsilon).unwrap();
        let shortest = report.truth[0].length;
        report
            .truth
            .iter()
            .filter(|t| t.length <= 1.5 * shortest)
            .map(|t| (t.length, t.required))
            .collect()
    };
    // No mode at all (the enumeration reaches 1.5 × the shortest only), and a mode three
    // times as long as the shortest (it reaches far beyond): the same verdicts.
    let mut none = set.clone();
    none.modes.clear();
    let mut long = set.clone();
    let mut far = set.modes[0].clone();
    far.cost *= 3.0;
    long.modes.push(far);
    let (a, b) = (required(&none), required(&long));
    assert_eq!(a, b);
    // The loop (15.84) is among them and not required; the four direct classes are.
    assert_eq!(a.len(), 5, "{a:?}");
    assert_eq!(a.iter().filter(|(_, r)| *r).count(), 4, "{a:?}");
    assert!(
        a.iter().any(|&(l, r)| (l - 15.838).abs() < 1e-3 && !r),
        "{a:?}"
    );
}
