//! Rigid-body collision checking: state validity, the thin wall that only the continuous
//! motion check sees, agreement of the continuous check with a dense discrete one, every
//! pair of shape kinds, and continuous checks plugged into a `Problem`.

use crate::common;

use common::{CUBE, CUBE_FACES, scratch};
use parry3d::query;
use pathmodes::collision::{Body, PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::problem::{PlannerParams, Problem};
use pathmodes::space::{PlannerRng, Se2, Se3, Se3State};
use pathmodes::validity::{ContinuousMotion, MotionValidator, MotionValidity, RigidValidity};
use rand::{RngExt, SeedableRng};
use std::path::Path;
use std::sync::Arc;

fn at(xyz: [f64; 3]) -> PoseSpec {
    PoseSpec {
        xyz,
        ..Default::default()
    }
}

fn cuboid(half_extents: [f64; 3], pose: PoseSpec) -> PlacedShape {
    PlacedShape::new(ShapeSpec::Box { half_extents }, pose)
}

/// A closed cube mesh of half size `h` as OBJ text.
fn cube_obj(h: f64) -> String {
    let mut s = String::new();
    for [x, y, z] in CUBE {
        s += &format!("v {} {} {}\n", h * x, h * y, h * z);
    }
    for f in CUBE_FACES {
        s += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    s
}

#[test]
fn thin_wall_is_missed_by_coarse_discrete_checks_and_caught_by_the_sweep() {
    let body = Arc::new(
        Body::from_specs(
            &[cuboid([0.2, 0.1, 0.1], PoseSpec::default())],
            Path::new("."),
        )
        .unwrap(),
    );
    // A 2 mm wall across x = 5.
    let wall = cuboid([0.001, 5.0, 2.0], at([5.0, 5.0, 0.0]));
    let world = Arc::new(World::from_specs(&[wall], Path::new(".")).unwrap());

    let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, body.reach()).unwrap();
    let v2 = RigidValidity::se2(&se2, body.clone(), world.clone());
    let (a, b) = ([1.0, 5.0, 0.0], [9.0, 5.0, 1.0]);
    let coarse = MotionValidator::new(1.0);
    assert!(
        coarse.check(&se2, &v2, &a, &b),
        "the coarse check should step over the wall"
    );
    let continuous = ContinuousMotion::new(v2.clone(), 1.0);
    assert!(!continuous.check(&se2, &v2, &a, &b));
    let hit = continuous.segment_hit_se2(&a, &b).unwrap();
    assert_eq!((hit.part, hit.obstacle), (0, 0));
    // Stopping short of the wall is fine, and so is going around it.
    assert!(continuous.check(&se2, &v2, &a, &[4.5, 5.0, 1.0]));
    let world2 = Arc::new(
        World::from_specs(
            &[cuboid([0.001, 2.0, 2.0], at([5.0, 5.0, 0.0]))],
            Path::new("."),
        )
        .unwrap(),
    );
    let v2b = RigidValidity::se2(&se2, body.clone(), world2);
    let around = ContinuousMotion::new(v2b.clone(), 1.0);
    assert!(around.check(&se2, &v2b, &[1.0, 8.0, 0.0], &[9.0, 8.0, 3.0]));

    // The same in SE(3), turning about a tilted axis on the way.
    let se3 = Se3::new([[0.0, 10.0], [0.0, 10.0], [-2.0, 2.0]], body.reach()).unwrap();
    let v3 = RigidValidity::se3(&se3, body.clone(), world);
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let (a, b) = (
        [1.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        [9.0, 5.5, 0.5, h, 0.0, 0.0, h],
    );
    assert!(MotionValidity::<Se3>::check(&coarse, &se3, &v3, &a, &b));
    assert!(!ContinuousMotion::new(v3.clone(), 1.0).check(&se3, &v3, &a, &b));
}

/// A cluttered world: boxes, balls, capsules and cylinders at random poses.
fn clutter(rng: &mut PlannerRng, n: usize) -> Vec<PlacedShape> {
    (0..n)
        .map(|k| {
            let size: f64 = rng.random_range(0.1..0.5);
            let shape = match k % 4 {
                0 => ShapeSpec::Box {
                    half_extents: [size, 0.5 * size, 1.5 * size],
                },
                1 => ShapeSpec::Sphere { radius: size },
                2 => ShapeSpec::Capsule {
                    radius: 0.5 * size,
                    half_height: size,
                },
                _ => ShapeSpec::Cylinder {
                    radius: size,
                    half_height: 0.5 * size,
                },
            };
            let pose = PoseSpec {
                xyz: [0, 1, 2].map(|_| rng.random_range(0.0..4.0)),
                rpy: Some([0, 1, 2].map(|_| rng.random_range(-3.0..3.0))),
                quat_xyzw: None,
            };
            PlacedShape::new(shape, pose)
        })
        .collect()
}

/// The smallest distance between the body at `s` and any obstacle.
fn clearance(body: &Body, world: &World, v: &RigidValidity, s: &Se3State) -> f32 {
    let pose = v.pose_se3(s).to_parry();
    let mut best = f32::INFINITY;
    for part in body.parts() {
        let p = pose * part.pose;
        for o in world.obstacles() {
            let d = query::distance(&p, &*part.shape, &o.pose, &*o.shape).unwrap();
            best = best.min(d.distance);
        }
    }
    best
}

#[test]
fn continuous_checks_agree_with_dense_discrete_checks() {
    let mut rng = PlannerRng::seed_from_u64(7);
    let body = Arc::new(
        Body::from_specs(
            &[
                cuboid([0.15, 0.05, 0.05], PoseSpec::default()),
                PlacedShape::new(
                    ShapeSpec::Capsule {
                        radius: 0.04,
                        half_height: 0.1,
                    },
                    at([0.15, 0.0, 0.0]),
                ),
            ],
            Path::new("."),
        )
        .unwrap(),
    );
    let world = Arc::new(World::from_specs(&clutter(&mut rng, 120), Path::new(".")).unwrap());
    let se3 = Se3::new([[0.0, 4.0]; 3], body.reach()).unwrap();
    let v = RigidValidity::se3(&se3, body.clone(), world.clone());
    let continuous = ContinuousMotion::new(v.clone(), 0.01);
    // The metric bounds how far any body point moves, so samples every `fine` leave
    // no point more than `fine / 2` from a sampled placement.
    let fine = 0.004;
    let dense = MotionValidator::new(fine);
    let coarse = MotionValidator::new(0.1);
    let (mut segments, mut blocked, mut only_continuous) = (0, 0, 0);
    while segments < 1000 {
        let a = se3.sample_uniform(&mut rng);
        if !v.is_valid(&a) {
            continue;
        }
        let b = se3.sample_near(&a, 0.6, &mut rng);
        segments += 1;
        let d = MotionValidity::<Se3>::check(&dense, &se3, &v, &a, &b);
        let c = continuous.check(&se3, &v, &a, &b);
        assert!(
            c <= d,
            "segment {a:?} -> {b:?}: the dense check finds a collision the sweep misses"
        );
        blocked += !c as usize;
        if MotionValidity::<Se3>::check(&coarse, &se3, &v, &a, &b) && !c {
            only_continuous += 1;
            // The coarse check missed it; the contact must be real all the same: some
            // finely sampled placement nearly touches.
            let n = (se3.distance(&a, &b) / fine).ceil() as usize;
            let gap = (0..=n)
                .map(|k| {
                    clearance(
                        &body,
                        &world,
                        &v,
                        &se3.interpolate(&a, &b, k as f64 / n as f64),
                    )
                })
                .fold(f32::INFINITY, f32::min);
            assert!(
                gap <= (fine / 2.0) as f32 + 1e-3,
                "segment {a:?} -> {b:?}: the sweep reports a contact, but the body stays {gap} away"
            );
        }
    }
    assert!(
        blocked > 100 && blocked < 900,
        "{blocked} of 1000 blocked: a poor test world"
    );
    assert!(
        only_continuous > 0,
        "no segment where the coarse check misses a contact"
    );
    eprintln!("{blocked} blocked segments, {only_continuous} of them missed by the coarse check");
}

/// Every shape kind as a body against every kind as an obstacle: overlapping at the same
/// place, free when apart, and swept through.
#[test]
fn every_pair_of_shape_kinds_is_checked() {
    let dir = scratch("kinds");
    std::fs::write(dir.join("cube.obj"), cube_obj(0.2)).unwrap();
    let kinds = [
        ShapeSpec::Box {
            half_extents: [0.2, 0.2, 0.2],
        },
        ShapeSpec::Sphere { radius: 0.2 },
        ShapeSpec::Capsule {
            radius: 0.1,
            half_height: 0.1,
        },
        ShapeSpec::Cylinder {
            radius: 0.2,
            half_height: 0.2,
        },
        ShapeSpec::ConvexMesh {
            file: "cube.obj".into(),
            scale: [1.0; 3],
        },
        ShapeSpec::Mesh {
            file: "cube.obj".into(),
            scale: [1.0; 3],
        },
    ];
    for body_kind in &kinds {
        let body = Arc::new(
            Body::from_specs(
                &[PlacedShape::new(body_kind.clone(), PoseSpec::default())],
                &dir,
            )
            .unwrap(),
        );
        for obstacle_kind in &kinds {
            let what = format!(
                "{} body, {} obstacle",
                body_kind.kind(),
                obstacle_kind.kind()
            );
            let obstacle = PlacedShape::new(obstacle_kind.clone(), at([2.0, 2.0, 0.0]));
            let world = Arc::new(World::from_specs(&[obstacle], &dir).unwrap());
            let se3 = Se3::new([[0.0, 4.0], [0.0, 4.0], [-1.0, 1.0]], body.reach()).unwrap();
            let v = RigidValidity::se3(&se3, body.clone(), world);
            // A small offset so that hollow meshes cross each other's triangles.
            assert!(
                !v.is_valid(&[2.05, 2.1, 0.1, 0.0, 0.0, 0.0, 1.0]),
                "{what}: overlap missed"
            );
            assert!(
                v.is_valid(&[1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0]),
                "{what}: false contact"
            );
            let c = ContinuousMotion::new(v.clone(), 0.1);
            let (a, b) = (
                [1.0, 2.05, 0.1, 0.0, 0.0, 0.0, 1.0],
                [
                    3.0,
                    2.1,
                    0.0,
                    0.0,
                    0.0,
                    0.38268343236508984,
                    0.9238795325112867,
                ],
            );
            assert!(!c.check(&se3, &v, &a, &b), "{what}: sweep through missed");
            let beside = [3.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            assert!(
                c.check(&se3, &v, &[1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0], &beside),
                "{what}: sweep beside reported a contact"
            );
        }
    }
}

#[test]
fn collision_reports_name_the_obstacle_and_the_part() {
    let body = Arc::new(
        Body::from_specs(
            &[cuboid([0.1, 0.1, 0.1], PoseSpec::default()).named("chassis")],
            Path::new("."),
        )
        .unwrap(),
    );
    let world = Arc::new(
        World::from_specs(
            &[
                cuboid([0.5, 0.5, 0.5], at([1.0, 1.0, 0.0])),
                cuboid([0.5, 0.5, 0.5], at([3.0, 3.0, 0.0])).named("crate"),
            ],
            Path::new("."),
        )
        .unwrap(),
    );
    let se2 = Se2::new([[0.0, 4.0], [0.0, 4.0]], 0.0, body.reach()).unwrap();
    let v = RigidValidity::se2(&se2, body, world);
    let r = v.collision_report(&[3.0, 3.2, 0.0]).unwrap();
    assert!(
        r.contains("obstacle 1 \"crate\" (box)") && r.contains("\"chassis\""),
        "{r}"
    );
    let r = v.collision_report(&[1.0, 1.2, 0.0]).unwrap();
    assert!(r.contains("obstacle 0 (box)"), "{r}");
    assert_eq!(v.collision_report(&[2.0, 0.2, 0.0]), None);
    assert!(
        v.collision_report(&[-1.0, 2.0, 0.0])
            .unwrap()
            .contains("bounds")
    );
}

#[test]
fn problems_take_a_continuous_motion_check() {
    let body = Arc::new(
        Body::from_specs(
            &[cuboid([0.2, 0.1, 0.1], PoseSpec::default())],
            Path::new("."),
        )
        .unwrap(),
    );
    let wall = cuboid([0.001, 3.0, 1.0], at([5.0, 5.0, 0.0]));
    let world = Arc::new(World::from_specs(&[wall], Path::new(".")).unwrap());
    let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, body.reach()).unwrap();
    let v = RigidValidity::se2(&se2, body, world);
    let params = PlannerParams {
        resolution: 0.1,
        ..Default::default()
    };
    // Check points every 8.5 / 6 from x = 1: none on the wall at x = 5.
    let (start, goal) = ([1.0, 5.0, 0.0], [9.5, 5.0, 0.0]);
    let discrete =
        Problem::new("wall", se2.clone(), v.clone(), start, goal, params.clone()).unwrap();
    assert_eq!(discrete.motion.name(), "discrete");
    assert!(
        discrete.check_motion(&start, &goal),
        "the coarse discrete check steps over"
    );
    let resolution = discrete.motion.resolution();
    let continuous = Problem::new("wall", se2, v.clone(), start, goal, params)
        .unwrap()
        .with_motion(ContinuousMotion::new(v, resolution));
    assert_eq!(continuous.motion.name(), "continuous");
    assert_eq!(continuous.motion.resolution(), resolution);
    assert!(!continuous.check_motion(&start, &goal));
    assert!(continuous.check_motion(&start, &[1.0, 9.0, 1.0]));
}
