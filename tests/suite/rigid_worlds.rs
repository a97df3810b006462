//! The rigid-body scenarios in `worlds/` find the right modes, checked by their geometry:
//! where each mode's body origin (`points`) crosses the wall or row of pillars, and how
//! the body is turned there.

use crate::common;

use pathmodes::Termination;
use pathmodes::io::load_problem;
use pathmodes::modes::ModeSet;
use pathmodes::pipeline::RunOptions;

/// The modes of `worlds/<name>.toml` for `seed`, which must have converged.
fn modes(name: &str, seed: u64) -> ModeSet {
    let file = common::root().join("worlds").join(format!("{name}.toml"));
    let mut problem = load_problem(&file)
        .unwrap_or_else(|e| panic!("{}: {e}", file.display()))
        .problem;
    problem.params_mut().seed = seed;
    let set = problem.run(&RunOptions::default()).unwrap();
    assert_eq!(
        set.termination,
        Termination::Converged,
        "{name} seed {seed}"
    );
    set
}

/// Where the origin crosses the plane `x = x0` (y, and the index of the state after the
/// crossing), for each time it does.
fn crossings(points: &[[f64; 3]], x0: f64) -> Vec<(f64, usize)> {
    points
        .windows(2)
        .enumerate()
        .filter(|(_, w)| (w[0][0] - x0) * (w[1][0] - x0) <= 0.0 && w[0][0] != w[1][0])
        .map(|(k, w)| {
            let t = (x0 - w[0][0]) / (w[1][0] - w[0][0]);
            (w[0][1] + t * (w[1][1] - w[0][1]), k + 1)
        })
        .collect()
}

/// For each mode, the index of the opening (a `[y_min, y_max]` interval of `openings`)
/// where it crosses `x = x0`; every mode must cross exactly once, inside an opening.
fn openings_used(set: &ModeSet, x0: f64, openings: &[[f64; 2]]) -> Vec<usize> {
    let mut used: Vec<usize> = set
        .modes
        .iter()
        .map(|m| {
            let c = crossings(&m.points, x0);
            assert_eq!(c.len(), 1, "{}: crosses x = {x0} at {c:?}", set.problem);
            let y = c[0].0;
            openings
                .iter()
                .position(|[lo, hi]| (*lo..=*hi).contains(&y))
                .unwrap_or_else(|| panic!("{}: crosses at y = {y}, in no opening", set.problem))
        })
        .collect();
    used.sort();
    used
}

#[test]
fn three_windows_one_mode_through_each_window() {
    // The windows are 1 m wide at y = 2, 5 and 8 in the wall at x = 5.
    let windows = [[1.5, 2.5], [4.5, 5.5], [7.5, 8.5]];
    for seed in [3, 4] {
        let set = modes("se2-three-windows", seed);
        assert_eq!(
            openings_used(&set, 5.0, &windows),
            vec![0, 1, 2],
            "seed {seed}"
        );
        // The shortest is straight through the middle window, heading kept at 0.
        let best = &set.modes[0];
        assert!((best.cost - 8.0).abs() < 0.02, "cost {}", best.cost);
        assert!(best.states.iter().all(|s| s[2].abs() < 0.05));
    }
}

#[test]
fn narrow_window_is_not_used() {
    // The upper window (0.25 m) is narrower than the body in any heading.
    let windows = [[1.5, 2.5], [4.5, 5.5], [7.875, 8.125]];
    let set = modes("se2-narrow-window", 3);
    assert_eq!(openings_used(&set, 5.0, &windows), vec![0, 1]);
}

#[test]
fn l_body_passes_each_gap_between_pillars_once() {
    // Pillars of radius 0.9 at y = 1, 3.5, 6.5 and 9 (x = 5): gaps 1.9–2.6, 4.4–5.6,
    // 7.4–8.1, with the body's origin (a corner of the L) up to its size off the gap.
    let gaps = [[1.0, 3.5], [3.5, 6.5], [6.5, 9.0]];
    let set = modes("se2-l-pillars", 3);
    assert_eq!(openings_used(&set, 5.0, &gaps), vec![0, 1, 2]);
}

#[test]
fn slot_is_passed_after_turning() {
    let set = modes("se2-turn-slot", 3);
    assert_eq!(set.modes.len(), 1);
    let mode = &set.modes[0];
    let c = crossings(&mode.points, 5.0);
    assert_eq!(c.len(), 1, "{c:?}");
    let (y, k) = c[0];
    assert!((4.75..=5.25).contains(&y), "crosses the wall at y = {y}");
    // Crosswise (θ = π/2, as it starts and ends) the 1 m long body does not fit the
    // 0.5 m slot; it crosses the 0.2 m wall turned well toward x (within 60° of it;
    // about 0.5 rad is the largest angle at which it fits).
    for s in &mode.states[k - 1..=k] {
        assert!(s[2].cos().abs() > 0.5, "heading {} in the slot", s[2]);
    }
    let first = &mode.states[0];
    assert!((first[2] - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
}

#[test]
fn bug_trap_is_left_through_its_hole() {
    // The hole: y 4.5–5.5, z 1.5–2.5 in the cage's front wall at x = 3.9 (0.2 m thick).
    let set = modes("se3-bug-trap", 3);
    assert_eq!(set.modes.len(), 1);
    let points = &set.modes[0].points;
    for x0 in [3.8, 3.9, 4.0] {
        let through: Vec<[f64; 3]> = points
            .windows(2)
            .filter(|w| (w[0][0] - x0) * (w[1][0] - x0) <= 0.0 && w[0][0] != w[1][0])
            .map(|w| {
                let t = (x0 - w[0][0]) / (w[1][0] - w[0][0]);
                [
                    x0,
                    w[0][1] + t * (w[1][1] - w[0][1]),
                    w[0][2] + t * (w[1][2] - w[0][2]),
                ]
            })
            .collect();
        assert_eq!(through.len(), 1, "crosses x = {x0} at {through:?}");
        let [_, y, z] = through[0];
        assert!(
            (4.5..=5.5).contains(&y) && (1.5..=2.5).contains(&z),
            "at {y}, {z}"
        );
    }
    // Nothing to gain by leaving at an angle: the path is nearly the straight line.
    assert!(set.modes[0].cost < 4.8 * 1.02, "cost {}", set.modes[0].cost);
}
