//! `compress`: a database of perturbed copies of known modes compresses back to those
//! modes, with every path assigned to the mode it came from; invalid paths are reported
//! and counted, never dropped silently; the result does not depend on the thread count.

use crate::common;

use pathmodes::io::{RecordedPath, load_problem};
use pathmodes::modes::{CompressOptions, Compression, PerturbOptions};
use pathmodes::pipeline::RunOptions;
use std::collections::BTreeMap;
use std::process::Command;

/// The modes of `world` (seeded run), 1,000 perturbed copies of them, and their
/// compression; returns (modes found by the run, source mode of each path, compression).
fn perturb_and_compress(world: &str, amplitude: f64) -> (usize, Vec<usize>, Compression) {
    let loaded = load_problem(&common::root().join(world)).unwrap();
    let problem = &loaded.problem;
    let set = problem.run(&RunOptions::default()).unwrap();
    let modes: Vec<Vec<Vec<f64>>> = set.modes.into_iter().map(|m| m.states).collect();
    let options = PerturbOptions {
        count: 1000,
        states: 120,
        amplitude,
        jitter: 0.02,
        seed: 7,
    };
    let paths = problem.perturbed_paths(&modes, &options).unwrap();
    let records: Vec<RecordedPath> = paths
        .iter()
        .map(|(_, states)| RecordedPath {
            source: String::new(),
            line: None,
            states: Ok(states.clone()),
        })
        .collect();
    let result = problem.compress(&records, &CompressOptions::default());
    (modes.len(), paths.iter().map(|(k, _)| *k).collect(), result)
}

/// Every path is in a mode, and the modes of the paths correspond one to one to the
/// modes they were made from.
fn assert_sources_recovered(found: usize, sources: &[usize], c: &Compression) {
    assert_eq!(c.paths, sources.len());
    assert_eq!(c.valid, sources.len(), "invalid: {:?}", c.invalid.first());
    assert_eq!(c.modes.len(), found, "members {:?}", c.members);
    let mut image: BTreeMap<usize, usize> = BTreeMap::new();
    for (i, (&source, member)) in sources.iter().zip(&c.membership).enumerate() {
        let member = member.unwrap_or_else(|| panic!("path {i} has no mode"));
        let previous = *image.entry(source).or_insert(member);
        assert_eq!(
            previous, member,
            "path {i} from mode {source} went elsewhere"
        );
    }
    let mut targets: Vec<usize> = image.values().copied().collect();
    targets.sort_unstable();
    targets.dedup();
    assert_eq!(
        targets.len(),
        found,
        "two source modes went to one mode: {image:?}"
    );
    assert_eq!(c.members.iter().sum::<usize>(), sources.len());
    assert!((c.compression_ratio - sources.len() as f64 / found as f64).abs() < 1e-12);
}

#[test]
fn a_thousand_perturbed_plane_paths_compress_to_their_three_modes() {
    let (found, sources, c) = perturb_and_compress("worlds/plane-two-discs.toml", 0.25);
    assert_eq!(found, 3);
    assert_sources_recovered(found, &sources, &c);
}

#[test]
fn a_thousand_perturbed_torus_paths_compress_to_their_modes() {
    let (found, sources, c) = perturb_and_compress("worlds/torus.toml", 0.1);
    assert!(found >= 4, "the run found {found} modes");
    assert_sources_recovered(found, &sources, &c);
}

#[test]
fn the_result_does_not_depend_on_the_number_of_threads() {
    let loaded = load_problem(&common::root().join("worlds/plane-two-discs.toml")).unwrap();
    let p = &loaded.problem;
    assert_eq!(p.kind(), "plane");
    let modes: Vec<Vec<Vec<f64>>> = p
        .run(&RunOptions::default())
        .unwrap()
        .modes
        .into_iter()
        .map(|m| m.states)
        .collect();
    let options = PerturbOptions {
        count: 300,
        states: 80,
        // Far enough from the modes that many paths are optimized fully and merged.
        amplitude: 1.5,
        jitter: 0.1,
        seed: 11,
    };
    let records: Vec<RecordedPath> = p
        .perturbed_paths(&modes, &options)
        .unwrap()
        .into_iter()
        .map(|(_, states)| RecordedPath {
            source: String::new(),
            line: None,
            states: Ok(states),
        })
        .collect();
    // Small batches, so that several batches run and merge.
    let compress_options = CompressOptions {
        first_batch: 4,
        max_batch: 32,
        ..Default::default()
    };
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let mut c = pool.install(|| p.compress(&records, &compress_options));
        c.time_s = 0.0;
        c
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(3));
    assert!(
        one.optimized > 8 && one.merges > 4 && one.joined_early > 0,
        "optimized {}, merges {}, joined {}",
        one.optimized,
        one.merges,
        one.joined_early
    );
}

#[test]
fn invalid_paths_are_reported_with_their_lines_and_counted() {
    let dir = common::scratch("compress-invalid");
    let input = dir.join("paths.jsonl");
    let lines = [
        r#"{"states": [[0.5, 5.0], [2.0, 8.5], [8.0, 8.5], [9.5, 5.0]]}"#, // above: valid
        r#"{"states": [[0.5, 5.0], [9.5, 5.0], [9.5, 5.0]]"#,              // not JSON
        r#"{"states": [[0.5, 5.0], [5.0, 6.5], [9.5, 5.0]]}"#,             // through a disc
        r#"{"states": [[1.5, 5.0], [2.0, 8.5], [8.0, 8.5], [9.5, 5.0]]}"#, // wrong start
        r#"{"states": [[0.5, 5.0, 1.0], [9.5, 5.0, 1.0]]}"#,               // 3 coordinates
        "",
        r#"{"states": [[0.5, 5.0], [2.0, 1.5], [8.0, 1.5], [9.5, 5.0]]}"#, // below: valid
        r#"{"states": [[0.5, 5.0], [2.0, 8.0], [8.0, 8.0], [9.5, 5.0]]}"#, // above: valid
    ];
    std::fs::write(&input, lines.join("\n")).unwrap();
    let out = dir.join("compressed.json");
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(["compress", input.to_str().unwrap(), "--problem"])
        .arg(common::root().join("worlds/plane-two-discs.toml"))
        .args(["--json", out.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    for line in [2, 3, 4, 5] {
        assert!(
            stderr.contains(&format!("line {line}: skipped")),
            "line {line}: {stderr}"
        );
    }
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
    assert_eq!(v["paths"], 7, "the blank line is not a path");
    assert_eq!(v["valid"], 3);
    assert_eq!(v["invalid_count"], 4);
    let membership = v["membership"].as_array().unwrap();
    assert_eq!(membership.len(), 7);
    for (k, m) in membership.iter().enumerate().take(5).skip(1) {
        assert!(m.is_null(), "path {k}: {m}");
    }
    assert_eq!(membership[0], membership[6], "both above the discs");
    assert_ne!(membership[0], membership[5], "above and below");
    assert_eq!(v["modes"].as_array().unwrap().len(), 2);
    assert_eq!(v["compression_ratio"], 1.5);
    let invalid = v["invalid"].as_array().unwrap();
    let lines_reported: Vec<u64> = invalid
        .iter()
        .map(|i| i["line"].as_u64().unwrap())
        .collect();
    assert_eq!(lines_reported, [2, 3, 4, 5]);
    let reasons: Vec<&str> = invalid
        .iter()
        .map(|i| i["reason"].as_str().unwrap())
        .collect();
    assert!(reasons[0].contains("not a path record"), "{}", reasons[0]);
    assert!(
        reasons[1].contains("collides") || reasons[1].contains("collision"),
        "{}",
        reasons[1]
    );
    assert!(reasons[2].contains("start"), "{}", reasons[2]);
    assert!(reasons[3].contains("coordinates"), "{}", reasons[3]);
}
