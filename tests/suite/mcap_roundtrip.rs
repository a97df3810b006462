//! Round trips through MCAP: what we write we read back; `export` writes what `run
//! --mcap` writes; compressing a run's MCAP gives back the run's modes.

use crate::common;

use pathmodes::ModeSet;
use pathmodes::io::mcap::{parse_mcap, read_mcap, to_mcap_bytes};
use std::path::Path;
use std::process::{Command, Output};

fn pathmodes(args: &[&str]) -> Output {
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(common::root())
        .args(args)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

fn path(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Largest distance from a point of `a` to the nearest point of `b`, both ways (3-D).
fn hausdorff(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    let directed = |a: &[[f64; 3]], b: &[[f64; 3]]| {
        a.iter()
            .map(|p| {
                b.iter()
                    .map(|q| (0..3).map(|k| (p[k] - q[k]).powi(2)).sum::<f64>().sqrt())
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    directed(a, b).max(directed(b, a))
}

#[test]
fn what_we_write_we_read_back_and_export_writes_what_run_writes() {
    let dir = common::scratch("mcap-roundtrip");
    for world in ["worlds/plane-two-discs.toml", "worlds/torus.toml"] {
        let (json, mcap, exported) = (dir.join("r.json"), dir.join("r.mcap"), dir.join("e.mcap"));
        pathmodes(&["run", world, "--json", path(&json), "--mcap", path(&mcap)]);
        pathmodes(&["export", path(&json), "--mcap", path(&exported)]);
        let set: ModeSet = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
        let from_run = read_mcap(&mcap).unwrap();
        let from_export = read_mcap(&exported).unwrap();
        assert_eq!(from_run.set, set, "{world}");
        assert_eq!(from_export, from_run, "{world}");
        // Floats survive the JSON file exactly, so the files are the same byte for byte.
        assert!(
            std::fs::read(&mcap).unwrap() == std::fs::read(&exported).unwrap(),
            "{world}: export and run --mcap wrote different files"
        );
        assert_eq!(from_run.metadata["seed"], set.seed.to_string());
        assert_eq!(from_run.message_counts["/pathmodes/modes"], set.modes.len());
        // And in memory, without the JSON file in between.
        let bytes = to_mcap_bytes(&set).unwrap();
        assert_eq!(parse_mcap(&bytes, "memory".as_ref()).unwrap().set, set);
    }
}

#[test]
fn compressing_a_runs_mcap_gives_back_its_modes() {
    let dir = common::scratch("mcap-compress");
    for world in ["worlds/plane-two-discs.toml", "worlds/torus.toml"] {
        let (mcap, out, out_mcap) = (dir.join("r.mcap"), dir.join("c.json"), dir.join("c.mcap"));
        pathmodes(&["run", world, "--mcap", path(&mcap)]);
        let run = read_mcap(&mcap).unwrap().set;
        pathmodes(&[
            "compress",
            path(&mcap),
            "--problem",
            world,
            "--json",
            path(&out),
            "--mcap",
            path(&out_mcap),
        ]);
        let c: pathmodes::modes::Compression =
            serde_json::from_str(&std::fs::read_to_string(&out).unwrap()).unwrap();
        assert_eq!(c.modes.len(), run.modes.len(), "{world}");
        assert_eq!(c.invalid_count, 0, "{world}: {:?}", c.invalid);
        // Each run mode went to its own compressed mode, the same path.
        let mut seen = vec![false; c.modes.len()];
        for (i, (mode, member)) in run.modes.iter().zip(&c.membership).enumerate() {
            let k = member.unwrap();
            assert!(!seen[k], "{world}: two modes went to mode {k}");
            seen[k] = true;
            let back = &c.modes[k];
            assert!(back.converged);
            assert!(
                (back.cost - mode.cost).abs() <= 1e-3 * mode.cost,
                "{world}: mode {i}: cost {} became {}",
                mode.cost,
                back.cost
            );
            // Converged is "cost stable", so re-optimizing may still slide a path a little
            // along its flat directions; the same mode stays well within ε (0.3).
            let h = hausdorff(&mode.points, &back.points);
            assert!(h < 0.15, "{world}: mode {i} moved by {h}");
        }
        // The compressed modes' MCAP reads back too.
        let compressed = read_mcap(&out_mcap).unwrap();
        assert_eq!(compressed.set.modes, c.modes);
        assert_eq!(compressed.set.scene, run.scene);
    }
}

#[test]
fn a_file_that_is_not_our_mcap_is_an_input_error() {
    let dir = common::scratch("mcap-bad");
    let json = dir.join("r.json");
    pathmodes(&["run", "worlds/plane-one-disc.toml", "--json", path(&json)]);
    let set: ModeSet = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let bytes = to_mcap_bytes(&set).unwrap();
    let truncated = dir.join("truncated.mcap");
    std::fs::write(&truncated, &bytes[..bytes.len() / 2]).unwrap();
    let text = dir.join("text.mcap");
    std::fs::write(&text, "hello").unwrap();
    for file in [&truncated, &text] {
        let err = read_mcap(file).unwrap_err();
        assert_eq!(err.exit_code(), 3, "{err}");
        assert!(err.to_string().contains("MCAP"), "{err}");
    }
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .current_dir(common::root())
        .args(["export", path(&dir.join("missing.json")), "--mcap"])
        .arg(dir.join("x.mcap"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(4));
    assert!(!dir.join("x.mcap").exists());
}
