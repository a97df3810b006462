//! Hand-made colliding configurations of the repository's Panda and UR5 are reported colliding,
//! naming the links (self-collision) or the link and the obstacle (world), with every
//! collision model.

use crate::common;

use common::arm::{mbm_problems, scene_world, start_state, test_robot};
use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, World};
use pathmodes::prelude::*;
use pathmodes::robot::{CollisionModel, Contact, forward_kinematics};
use std::path::Path;
use std::sync::Arc;

const MODELS: [CollisionModel; 4] = [
    CollisionModel::Meshes { exact: false },
    CollisionModel::ConvexParts,
    CollisionModel::Meshes { exact: true },
    CollisionModel::Spheres,
];

/// The self-contact of `robot` at `q` with `model`, in words.
fn self_report(name: &str, model: CollisionModel, q: &[f64]) -> String {
    let robot = test_robot(name);
    let collider = robot.collider(model);
    let poses = forward_kinematics(&robot.robot, q);
    let contact = collider.self_contact(&poses, &mut Default::default());
    contact.map_or("free".into(), |c| collider.describe(c, &World::empty()))
}

#[test]
fn panda_folded_onto_itself_collides_naming_the_links() {
    for model in MODELS {
        // Elbow folded shut: the flange comes down onto the shoulder.
        let r = self_report("panda", model, &[0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0]);
        assert_eq!(
            r, "panda_link1 with panda_link7 (self-collision)",
            "{model:?}"
        );
        // Leaning forward and folded: the forearm lies on the base.
        let r = self_report("panda", model, &[0.0, 1.5, 0.0, -3.0, 0.0, 3.0, 0.0]);
        assert_eq!(
            r, "panda_link0 with panda_link5 (self-collision)",
            "{model:?}"
        );
        // Leaning back and folded: the hand reaches the shoulder.
        let r = self_report("panda", model, &[0.0, -1.8, 0.0, -3.0, 0.0, 0.5, 0.0]);
        assert_eq!(
            r, "panda_link1 with panda_hand (self-collision)",
            "{model:?}"
        );
        // The SRDF's "ready" pose is free.
        let r = self_report(
            "panda",
            model,
            &[0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785],
        );
        assert_eq!(r, "free", "{model:?}");
    }
}

#[test]
fn ur5_folded_onto_itself_collides_naming_the_links() {
    for model in MODELS {
        // Upper arm up, elbow folded shut: the forearm comes down onto the shoulder.
        let r = self_report("ur5", model, &[0.0, -1.57, 3.0, 0.0, 0.0, 0.0]);
        assert_eq!(
            r, "shoulder_link with forearm_link (self-collision)",
            "{model:?}"
        );
        let r = self_report("ur5", model, &[0.0, -1.57, 0.0, -1.57, 0.0, 0.0]);
        assert_eq!(r, "free", "{model:?}");
    }
}

fn plate(name: &str, z: f64) -> PlacedShape {
    PlacedShape::new(
        ShapeSpec::Box {
            half_extents: [1.0, 1.0, 0.005],
        },
        PoseSpec {
            xyz: [0.0, 0.0, z],
            ..Default::default()
        },
    )
    .named(name)
}

#[test]
fn panda_through_a_plate_collides_naming_link_and_box() {
    let robot = test_robot("panda");
    let upright = vec![0.0, 0.0, 0.0, -0.1, 0.0, 1.571, 0.0];
    for model in MODELS {
        let collider = Arc::new(robot.collider(model));
        let check = |plates: &[PlacedShape]| {
            let world = World::from_specs(plates, Path::new(".")).unwrap();
            robot
                .validity(collider.clone(), world, upright.clone())
                .collision_report(&upright.clone())
        };
        // Only the base reaches down to 5 cm.
        assert_eq!(
            check(&[plate("floor", 0.05)]).as_deref(),
            Some("panda_link0 with box \"floor\""),
            "{model:?}"
        );
        // The upright arm pierces a plate at 0.5 m; one at 2 m is out of reach.
        let r = check(&[plate("shelf_top", 2.0), plate("shelf_mid", 0.5)]).unwrap();
        assert!(
            r.starts_with("panda_link") && r.ends_with("with box \"shelf_mid\""),
            "{model:?}: {r}"
        );
        assert_eq!(check(&[plate("shelf_top", 2.0)]), None, "{model:?}");
    }
}

/// Reaching out at shelf height and turning the base all the way round sweeps the Panda's
/// arm through the bookshelf of a MotionBenchMaker scene: some turn is reported in
/// collision with one of the shelf's boxes, naming the link and the box.
#[test]
fn panda_reaching_round_hits_the_bookshelf_naming_the_shelf() {
    let robot = test_robot("panda");
    let problems = mbm_problems("panda");
    let collider = Arc::new(robot.collider(CollisionModel::default()));
    let mut checked = 0;
    for (_, scene, request) in problems
        .iter()
        .filter(|(s, ..)| s == "bookshelf_small_panda")
        .take(5)
    {
        let (names, positions) = start_state(request);
        let q = robot.configuration(&names, &positions);
        let world = scene_world(scene);
        let shelf: Vec<usize> = (0..world.len())
            .filter(|&i| world.obstacles()[i].name.starts_with("shelf"))
            .collect();
        let validity = robot.validity(collider.clone(), world, q.clone());
        let mut hit = None;
        let reaches = [[1.0, -0.6], [0.4, -0.3], [1.4, -0.3], [0.2, -1.5]];
        for k in 0..72 * reaches.len() {
            let [shoulder, elbow] = reaches[k / 72];
            let turn = -2.9 + 5.8 * (k % 72) as f64 / 71.0;
            let state = vec![turn, shoulder, 0.0, elbow, 0.0, 1.6, 0.0];
            if let Some(Contact::World { link, obstacle }) = validity.contact(&state)
                && shelf.contains(&obstacle)
            {
                hit = Some((link, obstacle, state));
                break;
            }
        }
        let (link, obstacle, state) =
            hit.unwrap_or_else(|| panic!("{}: never hits the shelf", scene.display()));
        let report = validity.collision_report(&state).unwrap();
        let o = &validity.world().obstacles()[obstacle];
        assert_eq!(
            report,
            format!(
                "{} with {} {:?}",
                robot.robot.links()[link].name,
                o.kind,
                o.name
            )
        );
        assert!(
            report.starts_with("panda_") && report.contains("\"shelf"),
            "{report}"
        );
        checked += 1;
    }
    assert_eq!(checked, 5);
}
