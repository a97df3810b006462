//! Every scenario in `worlds/` finds what its `[expect]` table says.

mod common;

use pathmodes::io::load_problem;
use pathmodes::{Estimator, Termination, with_problem};

#[test]
fn every_world_finds_its_expected_modes() {
    let files = common::world_files();
    assert!(
        files.len() >= 7,
        "expected the shipped scenarios, found {files:?}"
    );
    let mut failures = Vec::new();
    for file in &files {
        let loaded = load_problem(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let expect = loaded.expect.clone();
        assert!(
            expect.modes.is_some() || expect.modes_min.is_some(),
            "{} has no [expect] modes",
            file.display()
        );
        for seed in [1, 2] {
            let mut problem = load_problem(file).unwrap().problem;
            problem.params_mut().seed = seed;
            let (n, termination) = with_problem!(&problem, p => {
                let e = Estimator::new(p).run();
                (e.modes.len(), e.termination)
            });
            let ok = termination == Termination::Converged
                && expect.modes.is_none_or(|m| m == n)
                && expect.modes_min.is_none_or(|m| n >= m)
                && expect.modes_max.is_none_or(|m| n <= m);
            eprintln!("{} seed {seed}: {n} modes ({termination})", file.display());
            if !ok {
                failures.push(format!(
                    "{} seed {seed}: found {n} modes ({termination}), expected {:?}",
                    file.display(),
                    expect
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
