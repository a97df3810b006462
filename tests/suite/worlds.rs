//! Every scenario in `worlds/` finds what its `[expect]` table says.

use crate::common;

use pathmodes::Termination;
use pathmodes::io::load_problem;
use pathmodes::pipeline::RunOptions;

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
            let e = problem.run(&RunOptions::default()).unwrap();
            let (n, termination) = (e.modes.len(), e.termination);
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

/// `se3-two-walls`: every mode passes the first wall through one of its two windows and
/// the second through one of its three, and the modes take at least five of the six
/// window pairs.
#[test]
fn two_walls_modes_pass_through_windows() {
    let (pairs, modes) = window_pairs("worlds/se3-two-walls.toml");
    assert!(pairs.len() >= 5, "window pairs {pairs:?} of {modes} modes");
}

/// `r3-two-walls` (the same walls, a ball in the translation-only space): every mode
/// passes both walls through windows, and the modes take at least four of the six pairs.
#[test]
fn r3_two_walls_modes_pass_through_windows() {
    let (pairs, modes) = window_pairs("worlds/r3-two-walls.toml");
    assert!(pairs.len() >= 4, "window pairs {pairs:?} of {modes} modes");
}

/// `arm-elbow-wall`: the two modes pass the wall with the elbow on opposite sides of the
/// line from the shoulder to the tool, each on one side all the way, while the tool goes
/// the same way (its two paths closer than ε).
#[test]
fn elbow_wall_modes_bend_the_elbow_opposite_ways() {
    let file = common::root().join("worlds/arm-elbow-wall.toml");
    let problem = load_problem(&file).unwrap().problem;
    let epsilon = problem.params().epsilon;
    let set = problem.run(&RunOptions::default()).unwrap();
    assert_eq!(set.modes.len(), 2);
    // The elbow's side: the sign of tool × elbow (the elbow at 0.5 m along joint 1).
    let side = |mode: &pathmodes::modes::ModeRecord| -> f64 {
        let crosses: Vec<f64> = mode
            .states
            .iter()
            .zip(&mode.points)
            .map(|(q, tool)| 0.5 * (tool[0] * q[0].sin() - tool[1] * q[0].cos()))
            .filter(|c| c.abs() > 1e-6)
            .collect();
        assert!(
            crosses.iter().all(|c| c.signum() == crosses[0].signum()),
            "the elbow changes sides"
        );
        crosses[0].signum()
    };
    assert_eq!(side(&set.modes[0]) * side(&set.modes[1]), -1.0);
    let directed = |a: &[[f64; 3]], b: &[[f64; 3]]| {
        a.iter()
            .map(|p| b.iter().map(|q| dist(p, q)).fold(f64::INFINITY, f64::min))
            .fold(0.0, f64::max)
    };
    let (a, b) = (&set.modes[0].points, &set.modes[1].points);
    let tool = directed(a, b).max(directed(b, a));
    assert!(tool < epsilon, "the tool paths are {tool} apart");
}

fn dist(p: &[f64; 3], q: &[f64; 3]) -> f64 {
    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
}

/// The (first wall, second wall) windows the modes of a two-walls world pass through
/// (panicking when a mode crosses a wall outside its windows), and the number of modes.
fn window_pairs(world: &str) -> (std::collections::BTreeSet<(usize, usize)>, usize) {
    let file = common::root().join(world);
    let problem = load_problem(&file).unwrap().problem;
    let set = problem.run(&RunOptions::default()).unwrap();
    // (y, z) centres of the 1 × 1 m windows of the walls at x = 3.5 and x = 6.5.
    let walls: [(f64, &[[f64; 2]]); 2] = [
        (3.5, &[[1.5, 1.0], [4.5, 2.0]]),
        (6.5, &[[1.0, 2.0], [3.0, 1.0], [5.0, 2.0]]),
    ];
    let mut pairs = std::collections::BTreeSet::new();
    for (k, mode) in set.modes.iter().enumerate() {
        let windows: Vec<usize> = walls
            .iter()
            .map(|(x, centres)| {
                let crossing = mode
                    .states
                    .windows(2)
                    .find_map(|w| {
                        let (a, b) = (&w[0], &w[1]);
                        ((a[0] - x) * (b[0] - x) <= 0.0 && a[0] != b[0]).then(|| {
                            let t = (x - a[0]) / (b[0] - a[0]);
                            [a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]
                        })
                    })
                    .unwrap_or_else(|| {
                        panic!("{world}: mode {k} does not cross the wall at x = {x}")
                    });
                centres
                    .iter()
                    .position(|c| {
                        (crossing[0] - c[0]).abs() <= 0.5 && (crossing[1] - c[1]).abs() <= 0.5
                    })
                    .unwrap_or_else(|| {
                        panic!("{world}: mode {k} crosses x = {x} at {crossing:?}, in no window")
                    })
            })
            .collect();
        pairs.insert((windows[0], windows[1]));
    }
    (pairs, set.modes.len())
}
