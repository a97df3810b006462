//! Collision-checking throughput of rigid bodies (see docs/collision.md for the numbers).
//!
//! - `state/box_body_100_boxes/{parry,rapier}`: SE(3) state checks of a box body among
//!   100 random boxes, with each broad phase (acceptance: ≥ 2 M checks/s).
//! - `state/convex_mesh_body_100_boxes`: the same with the convex hull of a real mesh
//!   (the Panda's link 3 from robots/panda)
//!   as the body (acceptance: ≥ 0.5 M checks/s).
//! - `motion/window_wall_{near,crossing}/{discrete,continuous}/{parry,rapier}`: segment
//!   checks of a box body near / across a wall with windows, at the default resolution
//!   (acceptance: the continuous check costs ≤ 3× the discrete one).
//!
//! Run with `cargo bench --bench collision` (add `--features rapier` for rapier's broad
//! phase next to parry's).

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use pathmodes::collision::{Body, BroadPhaseKind, PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::problem::PlannerParams;
use pathmodes::space::{PlannerRng, Se3, Se3State};
use pathmodes::validity::{ContinuousMotion, MotionValidator, MotionValidity, RigidValidity};
use rand::{RngExt, SeedableRng};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const STATES: usize = 4096;
const SEGMENTS: usize = 512;
/// The broad phases to compare: rapier's only with `--features rapier`.
const KINDS: &[(BroadPhaseKind, &str)] = &[
    (BroadPhaseKind::Parry, "parry"),
    #[cfg(feature = "rapier")]
    (BroadPhaseKind::Rapier, "rapier"),
];

fn box_spec(half_extents: [f64; 3], pose: PoseSpec) -> PlacedShape {
    PlacedShape::new(ShapeSpec::Box { half_extents }, pose)
}

/// 100 boxes of sizes 0.2–1.2 at random places and orientations in a 10 m cube.
fn hundred_boxes(rng: &mut PlannerRng) -> Vec<PlacedShape> {
    (0..100)
        .map(|_| {
            let h = [0, 1, 2].map(|_| rng.random_range(0.1..0.6));
            let xyz = [0, 1, 2].map(|_| rng.random_range(0.0..10.0));
            let rpy = [0, 1, 2].map(|_| rng.random_range(-3.0..3.0));
            box_spec(
                h,
                PoseSpec {
                    xyz,
                    rpy: Some(rpy),
                    quat_xyzw: None,
                },
            )
        })
        .collect()
}

/// The Panda's link 3 collision mesh (robots/panda), scaled 1.5×.
fn mesh_file() -> (PathBuf, [f64; 3]) {
    let real =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/panda/meshes/collision/link3.obj");
    assert!(real.exists(), "{} is missing", real.display());
    (real, [1.5; 3])
}

fn states(space: &Se3, seed: u64) -> Vec<Se3State> {
    let mut rng = PlannerRng::seed_from_u64(seed);
    (0..STATES)
        .map(|_| space.sample_uniform(&mut rng))
        .collect()
}

fn bench_states(c: &mut Criterion) {
    let mut rng = PlannerRng::seed_from_u64(1);
    let obstacles = hundred_boxes(&mut rng);
    let here = Path::new(".");
    let box_body = Body::from_specs(&[box_spec([0.3, 0.15, 0.1], PoseSpec::default())], here)
        .expect("box body");
    let (file, scale) = mesh_file();
    let hull = PlacedShape::new(ShapeSpec::ConvexMesh { file, scale }, PoseSpec::default());
    let hull_body = Body::from_specs(&[hull], here).expect("hull body");
    if let Some(h) = hull_body.parts()[0].shape.as_convex_polyhedron() {
        eprintln!("convex mesh body: a hull of {} vertices", h.points().len());
    }
    let mut group = c.benchmark_group("state");
    group.throughput(Throughput::Elements(STATES as u64));
    for (name, body) in [
        ("box_body_100_boxes", box_body),
        ("convex_mesh_body_100_boxes", hull_body),
    ] {
        let body = Arc::new(body);
        let space = Se3::new([[0.0, 10.0]; 3], body.reach()).expect("space");
        let samples = states(&space, 2);
        for &(kind, kind_name) in KINDS {
            let world = World::from_specs_with(&obstacles, here, kind).expect("world");
            let v = RigidValidity::se3(&space, body.clone(), Arc::new(world));
            let free = samples.iter().filter(|s| v.is_valid(*s)).count();
            eprintln!("{name}/{kind_name}: {free} of {STATES} states free");
            group.bench_function(BenchmarkId::new(name, kind_name), |b| {
                b.iter(|| samples.iter().filter(|s| v.is_valid(black_box(*s))).count())
            });
        }
    }
    group.finish();
}

/// A wall 0.1 thick across x = 5 in a 10 m cube, with a 3 × 3 grid of 1.2 m square
/// windows: 8 boxes (4 full-height bands and 4 full-width bands).
fn window_wall() -> Vec<PlacedShape> {
    let mut wall = Vec::new();
    let (t, size, window) = (0.05, 10.0, 1.2);
    let pitch = size / 3.0;
    // Vertical bands between windows (y), full height.
    for k in 0..4 {
        let y = (k as f64 * pitch).clamp(0.0, size);
        let half = (pitch - window) / 2.0;
        wall.push(box_spec(
            [t, half, size / 2.0],
            PoseSpec {
                xyz: [5.0, y, size / 2.0],
                ..Default::default()
            },
        ));
    }
    // Horizontal bands between windows (z), full width.
    for k in 0..4 {
        let z = (k as f64 * pitch).clamp(0.0, size);
        let half = (pitch - window) / 2.0;
        wall.push(box_spec(
            [t, size / 2.0, half],
            PoseSpec {
                xyz: [5.0, size / 2.0, z],
                ..Default::default()
            },
        ));
    }
    wall
}

fn bench_motion(c: &mut Criterion) {
    let here = Path::new(".");
    let body = Arc::new(
        Body::from_specs(&[box_spec([0.4, 0.2, 0.1], PoseSpec::default())], here).expect("body"),
    );
    let space = Se3::new([[0.0, 10.0]; 3], body.reach()).expect("space");
    let params = PlannerParams::default();
    let resolution = params.resolution * space.maximum_extent();
    let delta = space.default_roadmap().delta_fraction * space.maximum_extent();
    let wall = window_wall();
    // Segments of length up to Δ from free states: anywhere near the wall ("near"), or
    // crossing it (through a window or into the wall: "crossing"); and segments of up to
    // two resolutions near the wall, as the optimizer makes them ("short").
    let mut rng = PlannerRng::seed_from_u64(3);
    let probe = RigidValidity::se3(
        &space,
        body.clone(),
        Arc::new(World::from_specs(&wall, here).expect("wall")),
    );
    // "windows": crossing near a window centre, turned at most 0.5 rad from upright.
    let pitch = 10.0 / 3.0;
    let upright = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    let mut sets = [
        ("near", Vec::new()),
        ("crossing", Vec::new()),
        ("windows", Vec::new()),
        ("short", Vec::new()),
    ];
    for (set, segments) in sets.iter_mut() {
        while segments.len() < SEGMENTS {
            let mut a = space.sample_uniform(&mut rng);
            match *set {
                "near" => a[0] = rng.random_range(3.5..6.5),
                "short" => a[0] = rng.random_range(4.3..5.7),
                "crossing" => a[0] = rng.random_range(4.0..4.6),
                _ => {
                    let turned =
                        space.sample_near(&upright, 0.5 * space.rotation_weight(), &mut rng);
                    a[3..].copy_from_slice(&turned[3..]);
                    a[0] = rng.random_range(4.0..4.6);
                    a[1] =
                        pitch * (rng.random_range(0..3) as f64 + 0.5) + rng.random_range(-0.3..0.3);
                    a[2] =
                        pitch * (rng.random_range(0..3) as f64 + 0.5) + rng.random_range(-0.3..0.3);
                }
            }
            if !probe.is_valid(&a) {
                continue;
            }
            let reach = if *set == "short" {
                2.0 * resolution
            } else {
                delta
            };
            let b = space.sample_near(&a, reach, &mut rng);
            if (*set == "crossing" || *set == "windows") && b[0] < 5.4 {
                continue;
            }
            segments.push((a, b));
        }
    }
    let mut group = c.benchmark_group("motion");
    group.throughput(Throughput::Elements(SEGMENTS as u64));
    for &(kind, kind_name) in KINDS {
        let world = Arc::new(World::from_specs_with(&wall, here, kind).expect("wall"));
        let v = RigidValidity::se3(&space, body.clone(), world);
        let discrete = MotionValidator::new(resolution);
        let continuous = ContinuousMotion::new(v.clone(), resolution);
        for (set, segments) in &sets {
            let mut free = [0, 0];
            let mut missed = 0;
            for (a, b) in segments {
                let d = MotionValidity::<Se3>::check(&discrete, &space, &v, a, b);
                let c = continuous.check(&space, &v, a, b);
                free[0] += d as usize;
                free[1] += c as usize;
                missed += (d && !c) as usize;
            }
            eprintln!(
                "window_wall_{set}/{kind_name}: free segments discrete {} continuous {} (of {SEGMENTS}); \
                 {missed} collisions only the continuous check saw; resolution {resolution:.4}, Δ {delta:.3}",
                free[0], free[1]
            );
            let id =
                |check: &str| BenchmarkId::new(format!("window_wall_{set}/{check}"), kind_name);
            group.bench_function(id("discrete"), |bench| {
                bench.iter(|| {
                    segments
                        .iter()
                        .filter(|(a, b)| discrete.check(&space, &v, black_box(a), black_box(b)))
                        .count()
                })
            });
            group.bench_function(id("continuous"), |bench| {
                bench.iter(|| {
                    segments
                        .iter()
                        .filter(|(a, b)| continuous.check(&space, &v, black_box(a), black_box(b)))
                        .count()
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_states, bench_motion);
criterion_main!(benches);
