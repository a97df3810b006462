//! Random box worlds for comparing broad phases, shared by `tests/suite/rigid_broad_phase.rs`
//! and `examples/broad_phase_timing.rs`.
#![allow(dead_code)]

use pathmodes::collision::{Body, BroadPhaseKind, PlacedShape, PoseSpec, ShapeSpec};
use pathmodes::space::PlannerRng;
use rand::RngExt;
use std::path::Path;
use std::sync::Arc;

/// The broad phases to compare: rapier's only with `--features rapier`.
pub const KINDS: &[BroadPhaseKind] = &[
    BroadPhaseKind::Parry,
    #[cfg(feature = "rapier")]
    BroadPhaseKind::Rapier,
];

/// `n` random boxes in a cube sized for the density of 100 boxes in 10 m.
pub fn boxes(n: usize, rng: &mut PlannerRng) -> (Vec<PlacedShape>, f64) {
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

pub fn box_body() -> Arc<Body> {
    let spec = PlacedShape::new(
        ShapeSpec::Box {
            half_extents: [0.3, 0.15, 0.1],
        },
        PoseSpec::default(),
    );
    Arc::new(Body::from_specs(&[spec], Path::new(".")).unwrap())
}
