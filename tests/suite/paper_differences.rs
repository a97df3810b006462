//! Where our reproduction differs from the paper, the evidence.

use crate::common;

use pathmodes::io::{AnyProblem, load_problem};
use pathmodes::optimize::Simplifier;
use pathmodes::prelude::*;

/// On the punctured sphere, a path that wraps the −x hole is not a local minimum of
/// length: optimized, it slides over the sphere onto the +x hole (one of the two modes we
/// report), its cost falling all the way.
#[test]
fn sphere_paths_around_the_minus_x_hole_slide_to_the_plus_x_hole() {
    let file = common::root().join("worlds/sphere.toml");
    let AnyProblem::Sphere(p) = load_problem(&file).unwrap().problem else {
        panic!("worlds/sphere.toml is a sphere problem")
    };
    let near = |q: [f64; 3], c: [f64; 3]| {
        ((q[0] - c[0]).powi(2) + (q[1] - c[1]).powi(2) + (q[2] - c[2]).powi(2)).sqrt()
    };
    let tau = std::f64::consts::TAU;
    // Start and goal sit at angles −0.62 and 2.68 around the x-axis; go either way.
    for end in [2.68, 2.68 - tau] {
        let mut path = vec![p.start];
        for k in 0..=20 {
            let psi = -0.62 + (end + 0.62) * k as f64 / 20.0;
            let a = 0.75f64; // angular distance from the −x pole, outside the hole
            path.push(
                p.space
                    .project([-a.cos(), a.sin() * psi.cos(), a.sin() * psi.sin()]),
            );
        }
        path.push(p.goal);
        assert!(p.check_path(&path));
        let wraps_minus_x = |path: &[_]| {
            path.iter()
                .any(|s| near(p.space.embed(s), [-1.0, 0.0, 0.0]) < 0.8)
        };
        assert!(wraps_minus_x(&path));
        let optimizer = Simplifier::default();
        let mut cost = p.path_cost(&path);
        for i in 0..300 {
            path = optimizer.iterate(&p, &path, i);
            let next = p.path_cost(&path);
            assert!(next <= cost + 1e-12);
            cost = next;
        }
        assert!(
            !wraps_minus_x(&path),
            "still wraps the −x hole at cost {cost}"
        );
        let touches_plus_x = path
            .iter()
            .any(|s| near(p.space.embed(s), [1.0, 0.0, 0.0]) < 0.57);
        assert!(touches_plus_x, "ended at cost {cost} away from the +x hole");
        assert!(cost < 2.8, "cost {cost}");
    }
}

/// The Klein bottle has ever longer classes of paths; with a bound on the length ratio the
/// reported set is the same in every run: four modes, each the straight line from the
/// start to an image of the goal in the universal cover (start (0.7625, 3.8258), goal
/// (2.7789, 0): images at u + kπ, with v ↦ π − v for odd k, v + 2πm).
#[test]
fn klein_modes_within_four_times_the_shortest_are_the_same_four_every_run() {
    let file = common::root().join("worlds/klein.toml");
    let mut costs = Vec::new();
    for seed in [1, 2, 3] {
        let AnyProblem::Klein(mut p) = load_problem(&file).unwrap().problem else {
            panic!("worlds/klein.toml is a Klein bottle problem")
        };
        p.params.seed = seed;
        p.params.max_cost_ratio = Some(4.0);
        let e = pathmodes::Estimator::new(&p).run();
        let c: Vec<f64> = e.modes.iter().map(|m| m.cost).collect();
        assert!(c.iter().all(|&x| x <= 4.0 * c[0]), "{c:?}");
        costs.push(c);
    }
    for c in &costs {
        assert_eq!(c.len(), 4, "{costs:?}");
        for (a, b) in c.iter().zip(&costs[0]) {
            assert!((a - b).abs() < 0.01, "{costs:?}");
        }
    }
    // Straight lines to the images at (Δu, Δv) = (2.0164 − π, π − 3.8258),
    // (2.0164, 2π − 3.8258), (2.0164, −3.8258), (2.0164 + π, π − 3.8258).
    for (found, expected) in costs[0].iter().zip([1.3169, 3.1788, 4.3247, 5.2032]) {
        assert!((found - expected).abs() < 0.005, "{found} vs {expected}");
    }
}
