//! `pathmodes verify RESULT.json --problem FILE`: a run against the taut-path ground truth.

use crate::cli::VerifyArgs;
use anyhow::Context;
use pathmodes::homotopy::{REQUIRED_RATIO, Verification, verify as compare};
use pathmodes::io::{load_problem, write_atomic};
use pathmodes::{Error, ModeSet};

/// `pathmodes verify`: prints the ground truth and the modes, checked; fails with
/// [`Error::Verification`] (exit code 6) when a required taut path is missed or a mode
/// is not taut.
pub fn verify(args: VerifyArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&args.result).map_err(|source| Error::Io {
        path: args.result.clone(),
        source,
    })?;
    let set: ModeSet = serde_json::from_str(&text).map_err(|e| Error::Parse {
        path: args.result.clone(),
        message: e.to_string(),
    })?;
    let loaded = load_problem(&args.problem)?;
    let epsilon = loaded.problem.epsilon();
    let report = compare(&set, &loaded.scene, epsilon)?;
    print_report(&report);
    if let Some(out) = args.json {
        let text = serde_json::to_string_pretty(&report).context("serializing the comparison")?;
        write_atomic(&out, text.as_bytes())?;
    }
    if !report.passed() {
        return Err(Error::Verification {
            missed: report.missed_required().len(),
            false_modes: report.false_modes().len(),
        }
        .into());
    }
    Ok(())
}

fn print_report(r: &Verification) {
    println!(
        "ground truth: {} taut paths up to length {:.4} (required: ≤ {REQUIRED_RATIO} × shortest, neighbours > ε = {})",
        r.truth.len(),
        r.bound,
        r.epsilon
    );
    println!(
        "{:>5}  {:>10}  {:>9}  {:>8}  {:>6}  class",
        "taut", "length", "nearest", "required", "mode"
    );
    for (i, t) in r.truth.iter().enumerate() {
        println!(
            "{:>5}  {:>10.4}  {:>9.4}  {:>8}  {:>6}  {}",
            i,
            t.length,
            t.nearest_other,
            if t.required { "yes" } else { "no" },
            t.found_by.map_or("-".to_string(), |m| m.to_string()),
            t.class.as_deref().unwrap_or("-")
        );
    }
    println!(
        "{:>5}  {:>10}  {:>9}  {:>6}  {:>5}  class",
        "mode", "cost", "distance", "taut", "truth"
    );
    for (i, m) in r.modes.iter().enumerate() {
        println!(
            "{:>5}  {:>10.4}  {:>9.4}  {:>6}  {:>5}  {}",
            i,
            m.cost,
            m.distance,
            if m.taut { "yes" } else { "NO" },
            m.truth.map_or("-".to_string(), |t| t.to_string()),
            m.class.as_deref().unwrap_or("-")
        );
    }
    let found = r.truth.iter().filter(|t| t.found_by.is_some()).count();
    let missed: Vec<String> = r
        .truth
        .iter()
        .filter(|t| t.found_by.is_none())
        .map(|t| {
            format!(
                "{:.4}{}",
                t.length,
                if t.required { " (required)" } else { "" }
            )
        })
        .collect();
    println!(
        "found {found} of {} taut paths; missed: {}; false modes: {}",
        r.truth.len(),
        if missed.is_empty() {
            "none".to_string()
        } else {
            missed.join(", ")
        },
        r.false_modes().len()
    );
}
