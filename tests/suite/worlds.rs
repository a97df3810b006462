//! Every scenario in `worlds/` finds what its `[expect]` table says.

use crate::common;

use pathmodes::Termination;
use pathmodes::io::{load_problem, parse_problem};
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
/// the second through one of its three, one mode per window pair, each within 2 % of the
/// pair's optimum.
#[test]
fn two_walls_modes_pass_through_windows() {
    // The box's smallest half-width, 0.1 m, in any orientation: the optimum of a point
    // with that clearance is a lower bound of the body's.
    one_taut_mode_per_opening_pair("worlds/se3-two-walls.toml", &walls(false), 0.1, &[1]);
}

/// `r3-two-walls` (the same walls, a ball in the translation-only space): one mode per
/// window pair, each within 2 % of the pair's optimum.
#[test]
fn r3_two_walls_modes_pass_through_windows() {
    // The ball's radius.
    one_taut_mode_per_opening_pair("worlds/r3-two-walls.toml", &walls(false), 0.15, &[1]);
}

/// `r3-walls-gaps` (the two walls 3.5 m high under a 4.5 m ceiling): every mode passes
/// each wall through one of its openings, the windows or the gap above the wall, one
/// mode per opening pair (3 × 4 = 12), each within 2 % of the pair's optimum.
#[test]
fn r3_walls_gaps_modes_pass_through_openings() {
    one_taut_mode_per_opening_pair("worlds/r3-walls-gaps.toml", &walls(true), 0.15, &[1, 2]);
}

/// `se3-walls-gaps` (the box among the walls with gaps): one mode per opening pair, each
/// within 2 % of the pair's optimum for a point with the box's smallest half-width.
/// Seed 1 only (a run takes several seconds; seed 2's count is checked by
/// `every_world_finds_its_expected_modes`).
#[test]
fn se3_walls_gaps_modes_pass_through_openings() {
    one_taut_mode_per_opening_pair("worlds/se3-walls-gaps.toml", &walls(true), 0.1, &[1]);
}

/// `r3-two-walls` scaled ×3 (a 30 × 18 × 9 m room, 3 m windows, a 0.45 m ball) without
/// its `epsilon`: ε and ε_E scale with the room by default, so the six window pairs are
/// still six modes, and the result records the ε they resolved to (2 % of the room's
/// diagonal). With the paper's absolute ε = 0.3 and ε_E = 0.01 this room is the one
/// where paths through one window stayed apart.
#[test]
fn r3_two_walls_three_times_larger_keeps_its_modes() {
    let text = std::fs::read_to_string(common::root().join("worlds/r3-two-walls.toml")).unwrap();
    let mut file: toml::Table = text.parse().unwrap();
    scale_lengths(&mut file, 3.0);
    let planner = file["planner"].as_table_mut().unwrap();
    assert!(
        planner.remove("epsilon").is_some(),
        "the world sets epsilon"
    );
    let expected = file["expect"]["modes"].as_integer().unwrap() as usize;
    let text = toml::to_string(&file).unwrap();
    let diagonal = 3.0 * (10f64.powi(2) + 6f64.powi(2) + 3f64.powi(2)).sqrt();
    for seed in [1, 2] {
        let mut loaded = parse_problem(&text, "r3-two-walls-x3.toml".as_ref()).unwrap();
        loaded.problem.params_mut().seed = seed;
        assert!((loaded.problem.epsilon() - 0.02 * diagonal).abs() < 1e-9);
        let options = RunOptions {
            scene: Some(loaded.scene.clone()),
            ..Default::default()
        };
        let set = loaded.problem.run(&options).unwrap();
        assert_eq!(set.termination, Termination::Converged, "seed {seed}");
        assert_eq!(set.modes.len(), expected, "seed {seed}");
        let recorded = set.scene.unwrap().params;
        assert_eq!(recorded.epsilon, Some(loaded.problem.epsilon()));
        assert_eq!(recorded.epsilon_e_fraction, Some(1e-3));
    }
}

/// Multiply every length of a problem file (bounds, sizes, positions, radii, start and
/// goal: the r3 world's states are positions) by `factor`.
fn scale_lengths(table: &mut toml::Table, factor: f64) {
    fn scale(value: &mut toml::Value, factor: f64) {
        match value {
            toml::Value::Float(x) => *x *= factor,
            toml::Value::Integer(i) => *value = toml::Value::Float(*i as f64 * factor),
            toml::Value::Array(items) => items.iter_mut().for_each(|v| scale(v, factor)),
            _ => {}
        }
    }
    for (key, value) in table.iter_mut() {
        match key.as_str() {
            "bounds" | "size" | "xyz" | "radius" | "start" | "goal" => scale(value, factor),
            _ => match value {
                toml::Value::Table(t) => scale_lengths(t, factor),
                toml::Value::Array(items) => items.iter_mut().for_each(|v| {
                    if let toml::Value::Table(t) = v {
                        scale_lengths(t, factor);
                    }
                }),
                _ => {}
            },
        }
    }
}

/// A wall of the walls worlds (x = 3.5 and 6.5, 0.3 m thick, across the room's width
/// of 6 m): its x and its openings, each a rectangle `[y_min, y_max, z_min, z_max]` of
/// the wall's plane that a path may cross.
struct Wall {
    x: f64,
    openings: Vec<[f64; 4]>,
}

const WALL_THICKNESS: f64 = 0.3;

/// The two walls of the walls worlds: their 1 × 1 m windows (centred at (y, z) =
/// (1.5, 1.0) and (4.5, 2.0) in the first, (1.0, 2.0), (3.0, 1.0) and (5.0, 2.0) in the
/// second) and, with `gaps` (the walls-gaps worlds: walls 3.5 m high under a 4.5 m
/// ceiling), the gap above each wall, the whole width of the room, as its last opening.
fn walls(gaps: bool) -> [Wall; 2] {
    let window = |[y, z]: [f64; 2]| [y - 0.5, y + 0.5, z - 0.5, z + 0.5];
    let wall = |x: f64, centres: &[[f64; 2]]| {
        let mut openings: Vec<[f64; 4]> = centres.iter().map(|&c| window(c)).collect();
        if gaps {
            openings.push([0.0, 6.0, 3.5, 4.5]);
        }
        Wall { x, openings }
    };
    [
        wall(3.5, &[[1.5, 1.0], [4.5, 2.0]]),
        wall(6.5, &[[1.0, 2.0], [3.0, 1.0], [5.0, 2.0]]),
    ]
}

/// Checks, for each of `seeds`, that every pair of openings (one in each wall) is taken
/// by one mode, at most 2 % above the pair's optimum for a point `clearance` away from
/// the walls ([`opening_pair_optimum`]).
fn one_taut_mode_per_opening_pair(world: &str, walls: &[Wall; 2], clearance: f64, seeds: &[u64]) {
    let pairs = walls[0].openings.len() * walls[1].openings.len();
    for &seed in seeds {
        let modes = opening_pairs(world, walls, seed);
        let taken: std::collections::BTreeSet<(usize, usize)> = modes.iter().map(|m| m.0).collect();
        assert_eq!(
            taken.len(),
            pairs,
            "{world} seed {seed}: opening pairs {modes:?}"
        );
        assert_eq!(
            modes.len(),
            pairs,
            "{world} seed {seed}: one mode per pair: {modes:?}"
        );
        for ((first, second), cost) in &modes {
            let best = opening_pair_optimum(walls, *first, *second, clearance);
            assert!(
                *cost <= 1.02 * best,
                "{world} seed {seed}: openings ({first}, {second}) cost {cost}, optimum {best}"
            );
        }
    }
}

/// The shortest path for a point from start (1, 3, 1.5) to goal (9, 3, 1.5) through the
/// given openings of the two walls, each opening shrunk by `clearance` on every side and
/// crossed as a straight tunnel through its wall: a convex problem (the sum of the
/// segment lengths between points on the tunnels' four end rectangles), solved by
/// coordinate descent with golden-section searches, independently of the planner. The
/// tunnel ignores the rounding of a body's clearance at the opening's edges, so this is
/// an upper bound of the true optimum, within about a millimetre of it here (a gap's
/// shrunk sides and top are far from its optimum, which runs over the wall).
fn opening_pair_optimum(walls: &[Wall; 2], first: usize, second: usize, clearance: f64) -> f64 {
    let (start, goal) = ([1.0, 3.0, 1.5], [9.0, 3.0, 1.5]);
    let openings = [walls[0].openings[first], walls[1].openings[second]];
    let half = 0.5 * WALL_THICKNESS;
    let xs = [
        walls[0].x - half,
        walls[0].x + half,
        walls[1].x - half,
        walls[1].x + half,
    ];
    let boxes: Vec<[f64; 4]> = (0..4)
        .map(|i| {
            let [y0, y1, z0, z1] = openings[i / 2];
            [
                y0 + clearance,
                y1 - clearance,
                z0 + clearance,
                z1 - clearance,
            ]
        })
        .collect();
    let mut yz: Vec<[f64; 2]> = boxes
        .iter()
        .map(|b| [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])])
        .collect();
    let length = |yz: &[[f64; 2]]| -> f64 {
        let mut points = vec![start];
        points.extend((0..4).map(|i| [xs[i], yz[i][0], yz[i][1]]));
        points.push(goal);
        points
            .windows(2)
            .map(|w| {
                (0..3)
                    .map(|k| (w[0][k] - w[1][k]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .sum()
    };
    for _ in 0..200 {
        for i in 0..4 {
            for k in 0..2 {
                let (mut lo, mut hi) = (boxes[i][2 * k], boxes[i][2 * k + 1]);
                for _ in 0..60 {
                    let (m1, m2) = (lo + 0.382 * (hi - lo), lo + 0.618 * (hi - lo));
                    yz[i][k] = m1;
                    let f1 = length(&yz);
                    yz[i][k] = m2;
                    if f1 < length(&yz) {
                        hi = m2;
                    } else {
                        lo = m1;
                    }
                }
                yz[i][k] = 0.5 * (lo + hi);
            }
        }
    }
    length(&yz)
}

/// The optimum of [`opening_pair_optimum`] is that of a known path: with windows only and
/// no clearance, the cheapest pair of `r3-two-walls`; with a gap, a detour over the
/// walls whose tunnels end at (3.35 and 3.65, 3, 3.5) and (6.35 and 6.65, 3, 3.5), the
/// straight line in y being the shortest.
#[test]
fn opening_pair_optimum_matches_a_hand_computed_path() {
    let walls = walls(true);
    let over = |x0: f64, z0: f64, x1: f64, z1: f64| ((x1 - x0).powi(2) + (z1 - z0).powi(2)).sqrt();
    let gaps = 2.0 * over(1.0, 1.5, 3.35, 3.5) + 0.3 + 2.7 + 0.3;
    let computed = opening_pair_optimum(&walls, 2, 3, 0.0);
    assert!((computed - gaps).abs() < 1e-6, "{computed} against {gaps}");
    // A window pair is dearer than the straight line and cheaper than the detour over
    // both walls here.
    let window = opening_pair_optimum(&walls, 1, 1, 0.0);
    assert!(window > 8.0 && window < gaps, "{window}");
}

/// `arm-elbow-wall`: the two modes pass the wall with the elbow on opposite sides of the
/// line from the shoulder to the tool, each on one side all the way, while the tool goes
/// the same way (its two paths closer than ε).
#[test]
fn elbow_wall_modes_bend_the_elbow_opposite_ways() {
    let file = common::root().join("worlds/arm-elbow-wall.toml");
    let problem = load_problem(&file).unwrap().problem;
    let epsilon = problem.epsilon();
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

/// The (first wall, second wall) openings each mode of a walls world passes through
/// (panicking when a mode crosses a wall outside its openings, or more than once) with
/// the mode's cost in metres of its positions, for `seed`.
fn opening_pairs(world: &str, walls: &[Wall; 2], seed: u64) -> Vec<((usize, usize), f64)> {
    let file = common::root().join(world);
    let mut problem = load_problem(&file).unwrap().problem;
    problem.params_mut().seed = seed;
    let set = problem.run(&RunOptions::default()).unwrap();
    let mut modes = Vec::new();
    for (k, mode) in set.modes.iter().enumerate() {
        let openings: Vec<usize> = walls
            .iter()
            .map(|wall| {
                let x = wall.x;
                let crossings: Vec<[f64; 2]> = mode
                    .states
                    .windows(2)
                    .filter_map(|w| {
                        let (a, b) = (&w[0], &w[1]);
                        ((a[0] - x) * (b[0] - x) <= 0.0 && a[0] != b[0]).then(|| {
                            let t = (x - a[0]) / (b[0] - a[0]);
                            [a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])]
                        })
                    })
                    .collect();
                let [crossing] = crossings[..] else {
                    panic!("{world}: mode {k} crosses the wall at x = {x} at {crossings:?}")
                };
                wall.openings
                    .iter()
                    .position(|&[y0, y1, z0, z1]| {
                        (y0..=y1).contains(&crossing[0]) && (z0..=z1).contains(&crossing[1])
                    })
                    .unwrap_or_else(|| {
                        panic!("{world}: mode {k} crosses x = {x} at {crossing:?}, in no opening")
                    })
            })
            .collect();
        let length: f64 = mode
            .states
            .windows(2)
            .map(|w| {
                (0..3)
                    .map(|i| (w[0][i] - w[1][i]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .sum();
        modes.push(((openings[0], openings[1]), length));
    }
    modes
}
