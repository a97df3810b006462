//! Time the broad phases against each other on worlds of 100, 1000 and 10 000 boxes:
//! best of 200 runs of 4096 SE(3) state checks per world, the phases interleaved
//! (A B A B ...) so that load from other processes hits both alike.
//!
//! `cargo run --release --features rapier --example broad_phase_timing`
//! (without the feature only parry's BVH is timed). Figures: docs/collision.md.

use pathmodes::collision::{Body, BroadPhaseKind, PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::space::{PlannerRng, Se3};
use pathmodes::validity::RigidValidity;
use rand::{RngExt, SeedableRng};
use std::path::Path;
use std::sync::Arc;

const KINDS: &[BroadPhaseKind] = &[
    BroadPhaseKind::Parry,
    #[cfg(feature = "rapier")]
    BroadPhaseKind::Rapier,
];

/// `n` random boxes in a cube sized for the density of 100 boxes in 10 m.
fn boxes(n: usize, rng: &mut PlannerRng) -> (Vec<PlacedShape>, f64) {
    let side = 10.0 * (n as f64 / 100.0).cbrt();
    let specs = (0..n)
        .map(|_| {
            let half_extents = [0, 1, 2].map(|_| rng.random_range(0.1..0.6));
            let pose = PoseSpec {
                xyz: [0, 1, 2].map(|_| rng.random_range(0.0..side)),
                rpy: Some([0, 1, 2].map(|_| rng.random_range(-3.0..3.0))),
                quat_xyzw: None,
            };
            PlacedShape::new(ShapeSpec::Box { half_extents }, pose)
        })
        .collect();
    (specs, side)
}

fn box_body() -> Arc<Body> {
    let spec = PlacedShape::new(
        ShapeSpec::Box {
            half_extents: [0.3, 0.15, 0.1],
        },
        PoseSpec::default(),
    );
    Arc::new(Body::from_specs(&[spec], Path::new(".")).unwrap())
}

/// Best-of-200 time per state check with the broad phases interleaved (A B A B ...), so
/// that load from other processes hits both alike.
fn main() {
    for n in [100, 1000, 10_000] {
        let mut rng = PlannerRng::seed_from_u64(1);
        let (specs, side) = boxes(n, &mut rng);
        let body = box_body();
        let space = Se3::new([[0.0, side]; 3], body.reach()).unwrap();
        let states: Vec<_> = (0..4096).map(|_| space.sample_uniform(&mut rng)).collect();
        let checkers: Vec<_> = KINDS
            .iter()
            .map(|&kind| {
                let t = std::time::Instant::now();
                let world = World::from_specs_with(&specs, Path::new("."), kind).unwrap();
                let build = t.elapsed();
                (
                    kind,
                    build,
                    RigidValidity::se3(&space, body.clone(), Arc::new(world)),
                )
            })
            .collect();
        let mut best = vec![f64::INFINITY; checkers.len()];
        for _ in 0..200 {
            for (k, (_, _, v)) in checkers.iter().enumerate() {
                let t = std::time::Instant::now();
                std::hint::black_box(states.iter().filter(|s| v.is_valid(*s)).count());
                best[k] = best[k].min(t.elapsed().as_secs_f64() / states.len() as f64 * 1e9);
            }
        }
        for ((kind, build, _), ns) in checkers.iter().zip(best) {
            println!("{n} boxes, {kind:?}: {ns:.1} ns per state check (built in {build:?})");
        }
    }
}
