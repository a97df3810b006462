//! A mode reported as converged really is: 50 further optimizer iterations lower its cost
//! by less than 1%.

use crate::common;

use pathmodes::io::load_problem;
use pathmodes::pipeline::RunOptions;

#[test]
fn converged_modes_stay_put_under_50_more_iterations() {
    let mut checked = 0;
    for name in [
        "sphere",
        "torus",
        "mobius",
        "klein",
        "plane-maze",
        "plane-two-discs",
        "se2-three-windows",
        "se2-narrow-window",
        "se2-l-pillars",
        "se2-turn-slot",
        "se3-bug-trap",
    ] {
        let file = common::root().join(format!("worlds/{name}.toml"));
        let problem = load_problem(&file).unwrap().problem;
        let estimate = problem.run(&RunOptions::default()).unwrap();
        for (k, mode) in estimate.modes.iter().filter(|m| m.converged).enumerate() {
            let (_, after) = problem
                .iterate_optimizer(&mode.states, 50, 1_000_000)
                .unwrap();
            let drop = (mode.cost - after) / mode.cost;
            assert!(
                drop < 0.01,
                "{name} mode {k}: cost {} fell to {after} ({:.2}%) in 50 more iterations",
                mode.cost,
                drop * 100.0
            );
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} converged modes checked");
}
