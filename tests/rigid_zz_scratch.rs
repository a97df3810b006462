use pathmodes::collision::{Body, BroadPhaseKind, PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::space::{PlannerRng, Se3};
use pathmodes::validity::RigidValidity;
use rand::{RngExt, SeedableRng};
use std::{path::Path, sync::Arc, time::Instant};

#[test]
#[ignore]
fn abab() {
    for n in [100usize, 1000, 10000] {
        let mut rng = PlannerRng::seed_from_u64(1);
        let side = 10.0 * (n as f64 / 100.0).cbrt();
        let obstacles: Vec<_> = (0..n).map(|_| {
            let h = [0, 1, 2].map(|_| rng.random_range(0.1..0.6));
            let xyz = [0, 1, 2].map(|_| rng.random_range(0.0..side));
            let rpy = [0, 1, 2].map(|_| rng.random_range(-3.0..3.0));
            PlacedShape::new(ShapeSpec::Box { half_extents: h }, PoseSpec { xyz, rpy: Some(rpy), quat_xyzw: None })
        }).collect();
        let body = Arc::new(Body::from_specs(&[PlacedShape::new(ShapeSpec::Box { half_extents: [0.3, 0.15, 0.1] }, PoseSpec::default())], Path::new(".")).unwrap());
        let space = Se3::new([[0.0, side]; 3], body.reach()).unwrap();
        let states: Vec<_> = (0..4096).map(|_| space.sample_uniform(&mut rng)).collect();
        let vs: Vec<_> = [BroadPhaseKind::Parry, BroadPhaseKind::Rapier].iter().map(|k| {
            let t = Instant::now();
            let w = World::from_specs_with(&obstacles, Path::new("."), *k).unwrap();
            let build = t.elapsed();
            (RigidValidity::se3(&space, body.clone(), Arc::new(w)), build)
        }).collect();
        let mut best = [f64::INFINITY; 2];
        for _ in 0..200 {
            for (k, (v, _)) in vs.iter().enumerate() {
                let t = Instant::now();
                let c = states.iter().filter(|s| v.is_valid(*s)).count();
                std::hint::black_box(c);
                best[k] = best[k].min(t.elapsed().as_secs_f64() / 4096.0 * 1e9);
            }
        }
        println!("n={n}: parry {:.1} ns (build {:?}), rapier {:.1} ns (build {:?})", best[0], vs[0].1, best[1], vs[1].1);
    }
}
