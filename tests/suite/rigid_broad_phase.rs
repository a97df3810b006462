//! The broad phases never drop a contact (against brute force over every obstacle), and
//! agree with each other. Their speed is compared by `examples/broad_phase_timing.rs`
//! (docs/collision.md).

use crate::common::box_world;

use parry3d::query;
use pathmodes::collision::{Body, World};
use pathmodes::prelude::*;
use pathmodes::space::{PlannerRng, Se3, Se3State};
use pathmodes::validity::RigidValidity;
use rand::SeedableRng;
use std::path::Path;
use std::sync::Arc;

use box_world::{KINDS, box_body, boxes};

fn brute_force(body: &Body, world: &World, v: &RigidValidity, s: &Se3State) -> bool {
    let pose = v.pose_se3(s).to_parry();
    body.parts().iter().all(|p| {
        let at = pose * p.pose;
        world.obstacles().iter().all(|o| {
            !query::intersection_test(&at, &*p.shape, &o.pose, &*o.shape)
                .unwrap()
                .intersecting
        })
    })
}

#[test]
fn broad_phases_agree_with_brute_force() {
    let mut rng = PlannerRng::seed_from_u64(9);
    let (specs, side) = boxes(300, &mut rng);
    let body = box_body();
    let space = Se3::new([[0.0, side]; 3], body.reach()).unwrap();
    for &kind in KINDS {
        let world = Arc::new(World::from_specs_with(&specs, Path::new("."), kind).unwrap());
        let v = RigidValidity::se3(&space, body.clone(), world.clone());
        let mut rng = PlannerRng::seed_from_u64(10);
        let mut blocked = 0;
        for _ in 0..3000 {
            let s = space.sample_uniform(&mut rng);
            let expected = brute_force(&body, &world, &v, &s);
            assert_eq!(v.is_valid(&s), expected, "{kind:?} at {s:?}");
            blocked += !expected as usize;
        }
        assert!(blocked > 100, "{blocked} blocked: a poor test world");
    }
}
