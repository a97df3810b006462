//! The single-mode optimizer: its passes and the `Simplifier` on plane worlds with circle
//! and polygon obstacles.

use pathmodes::optimize::passes::{
    collapse, cut_corners, perturb, reduce, shortcut, smooth, subdivide,
};
use pathmodes::optimize::{PathOptimizer, Simplifier};
use pathmodes::problem::{Path, PlannerParams, Problem};
use pathmodes::space::{Plane, PlannerRng, Sphere, SpherePoint, StateSpace, Torus};
use pathmodes::validity::{AlwaysValid, Ball, Circle, PlaneObstacles, Polygon, SurfaceObstacles};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use std::f64::consts::PI;

type P = [f64; 2];

fn plane() -> Plane {
    Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap()
}

/// A unit disc at (5, 5), point robot, from (1, 5) to (9, 5).
fn disc_world() -> Problem<Plane> {
    let world = PlaneObstacles {
        circles: vec![Circle {
            center: [5.0, 5.0],
            radius: 1.0,
        }],
        ..Default::default()
    };
    Problem::new(
        "disc",
        plane(),
        world,
        [1.0, 5.0],
        [9.0, 5.0],
        PlannerParams::default(),
    )
    .unwrap()
}

/// Two discs, a triangle and a rectangle, from (1, 1) to (9, 9), with a robot of radius
/// `robot_radius`.
fn mixed_world(robot_radius: f64) -> Problem<Plane> {
    let world = PlaneObstacles {
        circles: vec![
            Circle {
                center: [3.0, 5.0],
                radius: 0.8,
            },
            Circle {
                center: [6.5, 7.0],
                radius: 0.7,
            },
        ],
        polygons: vec![
            Polygon::new(vec![[4.0, 1.5], [6.0, 2.0], [5.0, 4.2]]).unwrap(),
            Polygon::new(vec![[7.0, 3.0], [8.5, 3.0], [8.5, 5.0], [7.0, 5.0]]).unwrap(),
        ],
        robot_radius,
    };
    Problem::new(
        "mixed",
        plane(),
        world,
        [1.0, 1.0],
        [9.0, 9.0],
        PlannerParams::default(),
    )
    .unwrap()
}

/// Out of a U-shaped polygon opening to the left, around its top arm, with a robot of
/// radius 0.1 (rounded corners that paths must hug).
fn u_world() -> Problem<Plane> {
    let u = Polygon::new(vec![
        [3.0, 2.0],
        [7.0, 2.0],
        [7.0, 8.0],
        [3.0, 8.0],
        [3.0, 7.0],
        [6.0, 7.0],
        [6.0, 3.0],
        [3.0, 3.0],
    ])
    .unwrap();
    let world = PlaneObstacles {
        polygons: vec![u],
        robot_radius: 0.1,
        ..Default::default()
    };
    Problem::new(
        "u",
        plane(),
        world,
        [4.5, 5.0],
        [9.0, 5.0],
        PlannerParams::default(),
    )
    .unwrap()
}

/// A jagged valid path along `waypoints`: `per_leg` noisy steps per leg, each point
/// within `noise` of the straight leg (redrawn until its segment is valid).
fn jagged(
    problem: &Problem<Plane>,
    waypoints: &[P],
    per_leg: usize,
    noise: f64,
    seed: u64,
) -> Path<Plane> {
    let mut rng = PlannerRng::seed_from_u64(seed);
    let mut path = vec![waypoints[0]];
    for leg in waypoints.windows(2) {
        for k in 1..=per_leg {
            let on_leg = problem
                .space
                .interpolate(&leg[0], &leg[1], k as f64 / per_leg as f64);
            let last = *path.last().unwrap();
            let mut next = on_leg;
            if k < per_leg || leg[1] != *waypoints.last().unwrap() {
                for _ in 0..100 {
                    let c = [
                        on_leg[0] + noise * rng.random_range(-1.0..1.0),
                        on_leg[1] + noise * rng.random_range(-1.0..1.0),
                    ];
                    if problem.check_motion(&last, &c) {
                        next = c;
                        break;
                    }
                }
            }
            path.push(next);
        }
    }
    assert!(problem.check_path(&path), "the test path itself is invalid");
    path
}

/// The disc world and a ~50-vertex random walk over the disc.
fn disc_case(seed: u64) -> (Problem<Plane>, Path<Plane>) {
    let p = disc_world();
    let waypoints = [[1.0, 5.0], [2.0, 7.5], [5.0, 8.0], [8.0, 7.5], [9.0, 5.0]];
    let path = jagged(&p, &waypoints, 12, 0.35, seed);
    (p, path)
}

/// The mixed world and a ~50-vertex random walk between its obstacles.
fn mixed_case(robot_radius: f64, seed: u64) -> (Problem<Plane>, Path<Plane>) {
    let p = mixed_world(robot_radius);
    let waypoints = [[1.0, 1.0], [3.0, 3.2], [5.0, 5.5], [8.0, 6.0], [9.0, 9.0]];
    let path = jagged(&p, &waypoints, 12, 0.25, seed);
    (p, path)
}

/// The U world and a ~50-vertex random walk out of the U and over its top arm.
fn u_case(seed: u64) -> (Problem<Plane>, Path<Plane>) {
    let p = u_world();
    let waypoints = [[4.5, 5.0], [2.0, 5.0], [2.0, 9.0], [8.0, 9.0], [9.0, 5.0]];
    let path = jagged(&p, &waypoints, 12, 0.3, seed);
    (p, path)
}

fn cases() -> Vec<(&'static str, Problem<Plane>, Path<Plane>)> {
    let mut v = Vec::new();
    for seed in 0..3 {
        let (p, path) = disc_case(seed);
        v.push(("disc", p, path));
        let (p, path) = mixed_case(0.0, seed);
        v.push(("mixed", p, path));
        let (p, path) = mixed_case(0.15, seed);
        v.push(("mixed, disc robot", p, path));
        let (p, path) = u_case(seed);
        v.push(("U, disc robot", p, path));
    }
    v
}

fn assert_step(problem: &Problem<Plane>, before: &[P], after: &[P], what: &str) {
    assert!(problem.check_path(after), "{what}: invalid path {after:?}");
    assert_eq!(before.first(), after.first(), "{what}: start moved");
    assert_eq!(before.last(), after.last(), "{what}: goal moved");
    let (c0, c1) = (problem.path_cost(before), problem.path_cost(after));
    assert!(
        c1 <= c0 * (1.0 + 1e-12),
        "{what}: cost went up {c0} -> {c1}"
    );
}

/// A seed per iteration, as the mode database derives one.
fn seed_of(run: u64, iteration: u64) -> u64 {
    run.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ iteration
}

#[test]
fn every_pass_keeps_the_path_valid_its_ends_and_never_costs_more() {
    for (name, p, start) in cases() {
        let extent = p.space.maximum_extent();
        let mut path = start.clone();
        for round in 0..30 {
            let mut step = |label: &str, f: &mut dyn FnMut(&mut Path<Plane>)| {
                let before = path.clone();
                f(&mut path);
                assert_step(
                    &p,
                    &before,
                    &path,
                    &format!("{name}, round {round}, {label}"),
                );
            };
            step("subdivide", &mut |q| {
                subdivide(&p, q, 0.05 * extent, 100);
            });
            step("cut_corners", &mut |q| {
                cut_corners(&p, q, 1e-5 * extent, 1e-4 * extent, 100, f64::INFINITY);
            });
            step("smooth", &mut |q| {
                smooth(&p, q, 2, 6, f64::INFINITY);
            });
            step("perturb", &mut |q| {
                perturb(
                    &p,
                    q,
                    &mut PlannerRng::seed_from_u64(round),
                    30,
                    0.3,
                    0.003,
                    f64::INFINITY,
                );
            });
            step("shortcut", &mut |q| {
                shortcut(
                    &p,
                    q,
                    &mut PlannerRng::seed_from_u64(!round),
                    10,
                    0.5,
                    0.005,
                    f64::INFINITY,
                );
            });
            step("collapse", &mut |q| {
                collapse(&p, q, 0.02 * extent, f64::INFINITY);
            });
            step("reduce", &mut |q| {
                reduce(&p, q, f64::INFINITY);
            });
            assert!(path.len() <= 100, "{name}: {} vertices", path.len());
        }
        assert!(p.path_cost(&path) < p.path_cost(&start));
    }
}

#[test]
fn every_iteration_keeps_the_path_valid_its_ends_and_never_costs_more() {
    let simplifier = Simplifier::default();
    for (name, p, start) in cases() {
        let mut path = start.clone();
        for it in 0..150 {
            let next = simplifier.iterate(&p, &path, seed_of(3, it));
            assert_step(&p, &path, &next, &format!("{name}, iteration {it}"));
            assert!(next.len() <= simplifier.max_vertices);
            path = next;
        }
        assert!(p.path_cost(&path) < 0.9 * p.path_cost(&start), "{name}");
    }
}

#[test]
fn iterations_are_deterministic() {
    let simplifier = Simplifier::default();
    let (p, path) = mixed_case(0.0, 5);
    let a = simplifier.iterate(&p, &path, 42);
    let b = simplifier.iterate(&p, &path, 42);
    assert_eq!(a, b);
    // Whole runs too.
    let run = |seed: u64| {
        let mut q = path.clone();
        for it in 0..40 {
            q = simplifier.iterate(&p, &q, seed_of(seed, it));
        }
        q
    };
    assert_eq!(run(1), run(1));
    // Different seeds draw different random moves.
    let distinct = (0..5)
        .map(|s| simplifier.iterate(&p, &path, s))
        .filter(|q| *q != a)
        .count();
    assert!(distinct > 0, "no seed changed the result");
}

#[test]
fn returns_short_paths_unchanged() {
    let simplifier = Simplifier::default();
    let p = disc_world();
    let straight = vec![[1.0, 1.0], [9.0, 1.0]];
    assert_eq!(simplifier.iterate(&p, &straight, 0), straight);
    let single = vec![[1.0, 1.0]];
    assert_eq!(simplifier.iterate(&p, &single, 0), single);
}

#[test]
fn returns_its_input_when_the_input_is_invalid() {
    // The guard: the result would be checked against an invalid input; whatever the
    // passes do, an invalid result is never returned.
    let simplifier = Simplifier::default();
    let p = disc_world();
    let through = vec![[1.0, 5.0], [5.0, 5.2], [9.0, 5.0]];
    let out = simplifier.iterate(&p, &through, 0);
    assert!(out == through || p.check_path(&out));
}

/// Iterates until 10 consecutive cost changes of at most 1e-2, then 50 more; returns the
/// iterations to the stall, the cost at the stall and after the 50 more, and the path.
fn converge(p: &Problem<Plane>, start: &[P], run: u64) -> (u64, f64, f64, Path<Plane>) {
    let simplifier = Simplifier::default();
    let mut path = start.to_vec();
    let mut cost = p.path_cost(&path);
    let mut calm = 0;
    let mut it = 0;
    while calm < 10 {
        path = simplifier.iterate(p, &path, seed_of(run, it));
        let c = p.path_cost(&path);
        calm = if (cost - c).abs() <= 1e-2 {
            calm + 1
        } else {
            0
        };
        cost = c;
        it += 1;
        assert!(it < 1000, "no stall after 1000 iterations");
    }
    let stalled = cost;
    for k in 0..50 {
        path = simplifier.iterate(p, &path, seed_of(run, it + k));
    }
    (it, stalled, p.path_cost(&path), path)
}

#[test]
fn converges_to_a_locally_shortest_path() {
    for (name, p, start) in cases() {
        for run in 0..4 {
            let (it, stalled, after, _) = converge(&p, &start, run);
            println!(
                "{name}, run {run}: {:.4} -> stalled at {stalled:.4} after {it} iterations, {after:.4} 50 later",
                p.path_cost(&start)
            );
            assert!(
                stalled - after < 0.01 * stalled,
                "{name}, run {run}: cost fell from {stalled} to {after} after the stall"
            );
        }
    }
}

#[test]
fn around_a_disc_converges_to_the_tangent_arc_tangent_length() {
    // From (1, 5) to (9, 5) around the unit disc at (5, 5): each tangent from a point at
    // distance 4 has length sqrt(16 - 1), and touches the disc at angle acos(1/4) from
    // the axis; the arc between the two tangent points spans π - 2 acos(1/4).
    let shortest = 2.0 * 15f64.sqrt() + (PI - 2.0 * 0.25f64.acos());
    for seed in 0..4 {
        let (p, start) = disc_case(seed);
        let (it, stalled, after, path) = converge(&p, &start, seed);
        println!(
            "disc, seed {seed}: stalled after {it} iterations at {stalled:.5}, {after:.5} 50 later, \
             shortest {shortest:.5}, {} vertices",
            path.len()
        );
        // Not shorter than possible (no cutting through the disc beyond the motion
        // checker's resolution), and within 1% of it.
        assert!(stalled > 0.999 * shortest, "{stalled} vs {shortest}");
        assert!(
            (stalled - shortest).abs() < 0.01 * shortest,
            "{stalled} vs {shortest}"
        );
        assert!(
            (after - shortest).abs() < 0.01 * shortest,
            "{after} vs {shortest}"
        );
        // Still over the disc (no jump through it).
        assert!(path.iter().all(|s| s[1] >= 5.0 - 1e-9));
    }
}

#[test]
fn timing_per_iteration() {
    // Printed only (run with --release -- --nocapture); no assertion on time.
    use std::time::{Duration, Instant};
    let time = |simplifier: &Simplifier| {
        let (mut first, mut later) = (Duration::ZERO, Duration::ZERO);
        let (mut n_first, mut n_later, mut vertices, mut kept) = (0u32, 0u32, 0, 0);
        for (_, p, start) in cases() {
            vertices += start.len();
            for seed in 0..10 {
                let t = Instant::now();
                std::hint::black_box(simplifier.iterate(&p, &start, seed));
                first += t.elapsed();
                n_first += 1;
            }
            let mut path = start.clone();
            for it in 0..100 {
                let t = Instant::now();
                path = simplifier.iterate(&p, &path, it);
                later += t.elapsed();
                n_later += 1;
            }
            kept += path.len();
        }
        let n = cases().len();
        println!(
            "max_segment_fraction {}: first iteration on a {}-vertex jagged path {:?}; \
             next 100 iterations {:?} each, ending with {} vertices",
            simplifier.passes.subdivide.max_segment_fraction,
            vertices / n,
            first / n_first,
            later / n_later,
            kept / n
        );
    };
    time(&Simplifier::default());
    // Finer subdivision, so that converged paths keep about 50 vertices.
    let mut finer = Simplifier::default();
    finer.passes.subdivide.max_segment_fraction = 0.015;
    time(&finer);
}

/// On a curved surface with a ball obstacle away from the geodesic between start and
/// goal: a jagged path around the geodesic keeps every invariant and tightens to
/// (nearly) the geodesic's length.
fn surface_case<S: StateSpace + Clone + 'static>(
    space: S,
    start: S::State,
    goal: S::State,
    ball: S::State,
) {
    let center = space.embed(&ball);
    let world = SurfaceObstacles {
        space: space.clone(),
        balls: vec![Ball {
            center,
            radius: 0.3,
        }],
        robot_radius: 0.0,
    };
    let p = Problem::new(
        "surface",
        space,
        world,
        start.clone(),
        goal.clone(),
        PlannerParams::default(),
    )
    .unwrap();
    assert!(
        p.check_motion(&start, &goal),
        "the geodesic itself must be free"
    );
    let mut rng = PlannerRng::seed_from_u64(9);
    let mut path = vec![start.clone()];
    for k in 1..40 {
        let on = p.space.interpolate(&start, &goal, k as f64 / 40.0);
        let last = path.last().unwrap().clone();
        let noisy = (0..100)
            .map(|_| {
                p.space
                    .sample_near(&on, 0.1 * p.space.maximum_extent(), &mut rng)
            })
            .find(|s| p.check_motion(&last, s))
            .unwrap_or(on);
        path.push(noisy);
    }
    path.push(goal.clone());
    assert!(p.check_path(&path));
    let simplifier = Simplifier::default();
    for it in 0..60 {
        let next = simplifier.iterate(&p, &path, it);
        assert!(
            p.check_path(&next),
            "{}: iteration {it} invalid",
            p.space.kind()
        );
        assert_eq!(next.first(), path.first());
        assert_eq!(next.last(), path.last());
        assert!(p.path_cost(&next) <= p.path_cost(&path) * (1.0 + 1e-12));
        path = next;
    }
    let geodesic = p.space.distance(&start, &goal);
    let cost = p.path_cost(&path);
    assert!(
        cost < 1.01 * geodesic,
        "{}: {cost} vs geodesic {geodesic}",
        p.space.kind()
    );
}

#[test]
fn works_on_curved_surfaces() {
    surface_case(
        Sphere::paper(),
        SpherePoint::from_angles(0.5, 1.2),
        SpherePoint::from_angles(2.5, 1.9),
        SpherePoint::from_angles(4.5, 0.6),
    );
    surface_case(Torus::paper(), [0.5, 1.0], [5.5, 2.5], [3.0, 4.5]);
}

/// A valid polyline from arbitrary points: points whose segment from the last kept one
/// is invalid are skipped.
fn valid_polyline(p: &Problem<Plane>, points: &[(f64, f64)]) -> Path<Plane> {
    let mut path: Path<Plane> = Vec::new();
    for &(x, y) in points {
        let s = [x, y];
        let ok = match path.last() {
            None => p.is_valid(&s),
            Some(last) => p.check_motion(last, &s),
        };
        if ok {
            path.push(s);
        }
    }
    path
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn one_iteration_never_costs_more_and_stays_valid(
        points in prop::collection::vec((0.0..10.0f64, 0.0..10.0f64), 2..14),
        with_disc in any::<bool>(),
        seed in any::<u64>(),
    ) {
        let p = if with_disc {
            disc_world()
        } else {
            Problem::new("free", plane(), AlwaysValid, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
                .unwrap()
        };
        let path = valid_polyline(&p, &points);
        prop_assume!(path.len() >= 2);
        let out = Simplifier::default().iterate(&p, &path, seed);
        prop_assert!(p.check_path(&out));
        prop_assert_eq!(out.first(), path.first());
        prop_assert_eq!(out.last(), path.last());
        prop_assert!(p.path_cost(&out) <= p.path_cost(&path) * (1.0 + 1e-12));
    }
}
