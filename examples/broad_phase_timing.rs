//! Time the broad phases against each other on worlds of 100, 1000 and 10 000 boxes:
//! best of 200 runs of 4096 SE(3) state checks per world, the phases interleaved
//! (A B A B ...) so that load from other processes hits both alike.
//!
//! `cargo run --release --features rapier --example broad_phase_timing`
//! (without the feature only parry's BVH is timed). Figures: docs/collision.md.

#[path = "../tests/suite/common/box_world.rs"]
mod box_world;

use box_world::{KINDS, box_body, boxes};
use pathmodes::collision::World;
use pathmodes::prelude::*;
use pathmodes::space::{PlannerRng, Se3};
use pathmodes::validity::RigidValidity;
use rand::SeedableRng;
use std::path::Path;
use std::sync::Arc;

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
