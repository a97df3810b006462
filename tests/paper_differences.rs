//! Where our reproduction differs from the paper, the evidence.

mod common;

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
