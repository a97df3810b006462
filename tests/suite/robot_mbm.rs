//! The repository's Panda and UR5 among the MotionBenchMaker scenes: every start state is free,
//! and hand-made colliding configurations are caught, naming the links.

use crate::common;

use common::arm::{mbm_problems, scene_world, start_state, test_robot};
use pathmodes::io::{ArmRobot, RobotFiles};
use pathmodes::prelude::*;
use pathmodes::robot::CollisionModel;
use std::sync::Arc;

fn all_start_states_free(name: &str, model: CollisionModel) -> (usize, Vec<String>) {
    let robot = test_robot(name);
    let problems = mbm_problems(name);
    let collider = Arc::new(robot.collider(model));
    let mut bad = Vec::new();
    for (scenario, scene, request) in &problems {
        let (names, positions) = start_state(request);
        let q = robot.configuration(&names, &positions);
        let validity = robot.validity(collider.clone(), scene_world(scene), q.clone());
        let state = validity.arm().state_of(&q);
        if let Some(why) = validity.collision_report(&state) {
            bad.push(format!("{scenario} {}: {why}", request.display()));
        }
    }
    // 7 scenarios × 100 problems per robot.
    assert_eq!(problems.len(), 700, "{name}");
    (problems.len(), bad)
}

#[test]
fn every_panda_start_state_is_free_with_meshes() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::default());
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    eprintln!("panda: {n} start states free");
}

/// The UR5's forearm is concave: its convex hull reaches the wrist and, in the
/// `table_under_pick` start pose, the table top, so only exact meshes (hulls confirmed on
/// the triangles) see these start states as free.
#[test]
fn every_ur5_start_state_is_free_with_exact_meshes() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Meshes { exact: true });
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    eprintln!("ur5: {n} start states free");
}

/// The default model confirms the contacts of the concave forearm's hull on its convex
/// parts: every UR5 start state and every goal is free, as loaded for planning.
#[test]
fn every_ur5_start_and_goal_is_free_with_convex_parts() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::ConvexParts);
    assert!(bad.is_empty(), "{} of {n}:\n{}", bad.len(), bad.join("\n"));
    let dir = common::data("robots/ur5");
    let files = RobotFiles::find_in(&dir).unwrap();
    let robot = ArmRobot::load(&files, None).unwrap();
    let problems = mbm_problems("ur5");
    let bad: Vec<String> = problems
        .iter()
        .filter_map(|(scenario, scene, request)| {
            let loaded = robot.moveit_problem(scene, request, None);
            loaded
                .err()
                .map(|e| format!("{scenario} {}: {e}", request.display()))
        })
        .collect();
    assert!(
        bad.is_empty(),
        "{} of {}:\n{}",
        bad.len(),
        problems.len(),
        bad.join("\n")
    );
}

#[test]
fn every_panda_start_state_is_free_with_exact_meshes() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::Meshes { exact: true });
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// With plain convex hulls the UR5's folded `table_under_pick` start is (conservatively)
/// in collision: the hull of the forearm touches the wrist.
#[test]
fn ur5_hulls_are_conservative_in_table_under_pick() {
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Meshes { exact: false });
    assert!(
        !bad.is_empty() && bad.len() < n / 10,
        "{} of {n}",
        bad.len()
    );
    assert!(
        bad.iter()
            .all(|b| b.starts_with("table_under_pick_ur5") && b.contains("forearm_link")),
        "{bad:?}"
    );
}

/// The spherized models are conservative but close: every Panda start state is free with
/// them, and all but a few UR5 ones (the folded `table_under_pick` pose, whose upper-arm
/// spheres graze the table).
#[test]
fn start_states_are_free_with_spheres() {
    let (n, bad) = all_start_states_free("panda", CollisionModel::Spheres);
    assert!(
        bad.is_empty(),
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
    let (n, bad) = all_start_states_free("ur5", CollisionModel::Spheres);
    assert!(
        bad.len() * 100 <= n,
        "{} of {n} in collision:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

/// The SIMD sphere path answers what the scalar sphere collider answers, on random
/// configurations and segments of the Panda and UR5 in MotionBenchMaker scenes — up to
/// `f32` rounding at contact: every disagreement is settled by growing or shrinking the
/// robot's spheres by 0.1 mm.
#[test]
fn simd_spheres_agree_with_the_scalar_spheres() {
    use pathmodes::space::PlannerRng;
    use pathmodes::validity::{MotionValidator, RakeMotion, SimdArm};
    use rand::SeedableRng;
    const TOLERANCE: f32 = 1e-4;
    for name in ["panda", "ur5"] {
        let robot = test_robot(name);
        let problems = mbm_problems(name);
        let collider = Arc::new(robot.collider(CollisionModel::Spheres));
        let mut rng = PlannerRng::seed_from_u64(11);
        let (mut states, mut colliding, mut near, mut segments) = (0, 0, 0, 0);
        for (scenario, scene, request) in problems.iter().step_by(5) {
            let (names, positions) = start_state(request);
            let q = robot.configuration(&names, &positions);
            let validity = robot.validity(collider.clone(), scene_world(scene), q.clone());
            let simd = validity
                .simd()
                .unwrap_or_else(|| panic!("{scenario}: no SIMD path for a primitive scene"))
                .clone();
            assert_eq!(
                simd.uses_avx2(),
                cfg!(target_arch = "x86_64") && avx2_detected(),
                "{scenario}: batches run on AVX2 exactly where the processor has it"
            );
            let baseline = simd.without_avx2();
            assert!(!baseline.uses_avx2());
            let grown = SimdArm::inflated(&simd, TOLERANCE);
            let shrunk = SimdArm::inflated(&simd, -TOLERANCE);
            let arm = validity.arm().clone();
            let start = arm.state_of(&q);
            let mut batch = Vec::new();
            for k in 0..200 {
                // Half uniform, half near the (free) start state: many states near contact.
                let s = if k % 2 == 0 {
                    arm.sample_uniform(&mut rng)
                } else {
                    arm.sample_near(&start, 0.1 * arm.maximum_extent(), &mut rng)
                };
                let scalar = validity.contact(&s).is_none();
                let fast = simd.state_free(&s);
                // The single-state check rounds alike with and without AVX2.
                assert_eq!(
                    baseline.state_free(&s),
                    fast,
                    "{scenario}: {s:?} without AVX2"
                );
                if scalar != fast {
                    near += 1;
                    assert!(
                        if scalar {
                            shrunk.state_free(&s)
                        } else {
                            !grown.state_free(&s)
                        },
                        "{scenario}: {s:?} is {} on the scalar spheres and {} on SIMD beyond {TOLERANCE} m",
                        if scalar { "free" } else { "in collision" },
                        if fast { "free" } else { "in collision" },
                    );
                }
                states += 1;
                colliding += usize::from(!scalar);
                batch.push(s);
                if batch.len() == 8 {
                    // Eight lanes at once: in collision exactly when some lane is (the
                    // single-state check rounds its own way: up to the tolerance).
                    let refs: Vec<&[f64]> = batch.iter().map(|s| s.as_slice()).collect();
                    let each = batch.iter().all(|s| simd.state_free(s));
                    let together = simd.states_free(&refs);
                    if together != each {
                        near += 1;
                        assert!(
                            if each {
                                shrunk.states_free(&refs)
                            } else {
                                !grown.states_free(&refs)
                            },
                            "{scenario}: a batch of 8 disagrees with its states beyond {TOLERANCE} m"
                        );
                    }
                    // AVX2 and the SSE2 baseline round alike: the same answer.
                    assert_eq!(
                        baseline.states_free(&refs),
                        together,
                        "{scenario}: a batch of 8 without AVX2"
                    );
                    batch.clear();
                }
            }
            // Motions: the rake checks the states the one-by-one validator checks.
            let resolution = 0.01 * arm.maximum_extent();
            let one_by_one = MotionValidator::new(resolution);
            let scalar_valid = |s: &Vec<f64>| validity.contact(s).is_none();
            for _ in 0..40 {
                let a = arm.sample_near(&start, 0.05 * arm.maximum_extent(), &mut rng);
                let b = arm.sample_near(&a, 0.2 * arm.maximum_extent(), &mut rng);
                if !scalar_valid(&a) {
                    continue;
                }
                segments += 1;
                let want = one_by_one.check(&*arm, &scalar_valid, &a, &b);
                let rake = |simd: &SimdArm| {
                    let motion = RakeMotion::new(Arc::new(simd.clone()), resolution);
                    let valid = |s: &Vec<f64>| simd.state_free(s);
                    pathmodes::validity::MotionValidity::check(&motion, &*arm, &valid, &a, &b)
                };
                assert_eq!(
                    rake(&simd),
                    rake(&baseline),
                    "{scenario}: segment {a:?} → {b:?} with and without AVX2"
                );
                if rake(&simd) != want {
                    near += 1;
                    assert!(
                        if want { rake(&shrunk) } else { !rake(&grown) },
                        "{scenario}: segment {a:?} → {b:?} disagrees beyond {TOLERANCE} m"
                    );
                }
            }
        }
        assert!(
            colliding * 10 > states && colliding * 10 < states * 9,
            "{name}: {colliding} of {states} states collide: not a mixed sample"
        );
        eprintln!(
            "{name}: {states} states ({colliding} colliding), {segments} segments, {near} within {TOLERANCE} m of contact"
        );
    }
}

/// Whether this processor has what the sphere path's AVX2 batches need (x86-64-v3:
/// AVX2, FMA, BMI1/2, LZCNT, POPCNT, SSE4.2), asked independently of the library.
fn avx2_detected() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::is_x86_feature_detected as has;
        has!("avx2")
            && has!("fma")
            && has!("bmi1")
            && has!("bmi2")
            && has!("lzcnt")
            && has!("popcnt")
            && has!("sse4.2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// The problem of one Panda MotionBenchMaker file pair for `robot`.
fn panda_problem(robot: &ArmRobot, scenario: &str, index: u32) -> pathmodes::io::AnyProblem {
    let dir = common::data(&format!("mbm/panda/{scenario}"));
    let scene = dir.join(format!("scene{index:04}.yaml"));
    let request = dir.join(format!("request{index:04}.yaml"));
    robot
        .moveit_problem(&scene, &request, None)
        .unwrap()
        .problem
}

/// Search on spheres, certify on meshes: with no model named, the Panda (which has a
/// spherized URDF) searches on its spheres and every returned mode is free under
/// `convex-parts` — checked here state by state and segment by segment with a checker of
/// its own, built apart from the run's. In these bookshelf and table problems the sphere
/// search's modes do touch the meshes (one in each was repaired when this was written),
/// so the certification is what makes them pass.
#[test]
fn sphere_searched_panda_modes_are_free_on_the_meshes() {
    use pathmodes::io::AnyProblem;
    let files = RobotFiles::find_in(&common::data("robots/panda")).unwrap();
    let robot = ArmRobot::load(&files, None).unwrap();
    assert_eq!(robot.model_name(), "spheres");
    assert_eq!(robot.certified_by(), Some("convex-parts"));
    let meshes = ArmRobot::load(&files, Some("convex-parts")).unwrap();
    assert_eq!(meshes.certified_by(), None);
    let mut repaired = 0;
    for (scenario, index) in [("bookshelf_small_panda", 1), ("table_under_pick_panda", 2)] {
        let problem = panda_problem(&robot, scenario, index);
        let what = format!("{scenario} {index}");
        let set = common::arm::certified_run(&problem, &what);
        repaired += set.collision.as_ref().map_or(0, |c| c.repaired);
        let AnyProblem::Arm(check) = panda_problem(&meshes, scenario, index) else {
            panic!("not an arm problem");
        };
        common::arm::assert_modes_free(&check, &set, &what);
    }
    // The certification had something to do (else this test would show nothing).
    assert!(repaired > 0, "no mode was repaired");
}

/// A search whose every mode the meshes reject still returns a path: on
/// `cage_panda/0001` with seed 2 the sphere search converges on one mode through a gap
/// the Panda's fifth link does not fit on `convex-parts`, its repair fails, and a path is
/// planned on `convex-parts` itself instead of reporting the problem unsolved.
#[test]
fn a_search_whose_modes_all_collide_on_the_meshes_plans_on_them() {
    use pathmodes::io::AnyProblem;
    let files = RobotFiles::find_in(&common::data("robots/panda")).unwrap();
    let robot = ArmRobot::load(&files, None).unwrap();
    let meshes = ArmRobot::load(&files, Some("convex-parts")).unwrap();
    let problem = panda_problem(&robot, "cage_panda", 1);
    let set = common::arm::run_with(&problem, |p| {
        p.seed = 2;
        p.time_limit = Some(30.0);
    });
    let c = set
        .collision
        .as_ref()
        .expect("an arm result says its models");
    assert!(
        c.dropped >= 1 && c.replanned == 1,
        "the case this test is for did not arise (the search or its repair changed?): {c:?}"
    );
    assert_eq!(set.modes.len(), 1, "{c:?}");
    let AnyProblem::Arm(check) = panda_problem(&meshes, "cage_panda", 1) else {
        panic!("not an arm problem");
    };
    common::arm::assert_modes_free(&check, &set, "cage_panda 1, seed 2");
}

/// A named model keeps its meaning: the search and the returned modes are on it alone,
/// and the result says nothing certified them.
#[test]
fn a_named_model_searches_and_returns_uncertified() {
    let files = RobotFiles::find_in(&common::data("robots/panda")).unwrap();
    let robot = ArmRobot::load(&files, Some("spheres")).unwrap();
    assert_eq!(robot.certified_by(), None);
    let problem = panda_problem(&robot, "table_pick_panda", 1);
    let set = common::arm::run_with(&problem, |p| p.time_limit = Some(0.3));
    let collision = set.collision.unwrap();
    assert_eq!(
        (collision.searched.as_str(), collision.certified),
        ("spheres", None)
    );
    assert_eq!((collision.repaired, collision.dropped), (0, 0));
}

/// The spheres are not a bound either way: at this goal the UR5's forearm and wrist
/// spheres overlap where its meshes are apart. The default search then runs on the
/// meshes (as for a robot without spheres) with a warning, rather than rejecting a goal
/// that MoveIt and `convex-parts` accept.
#[test]
fn a_goal_only_the_spheres_call_in_collision_is_searched_on_the_meshes() {
    let files = RobotFiles::find_in(&common::data("robots/ur5")).unwrap();
    let dir = common::data("mbm/ur5/bookshelf_small_ur5");
    let (scene, request) = (dir.join("scene0009.yaml"), dir.join("request0009.yaml"));
    let spheres = ArmRobot::load(&files, Some("spheres")).unwrap();
    let err = spheres
        .moveit_problem(&scene, &request, None)
        .err()
        .unwrap();
    assert!(err.to_string().contains("forearm_link"), "{err}");
    let robot = ArmRobot::load(&files, None).unwrap();
    let loaded = robot.moveit_problem(&scene, &request, None).unwrap();
    assert!(
        loaded
            .warnings
            .iter()
            .any(|w| w.contains("searching on convex-parts, uncertified")),
        "{:?}",
        loaded.warnings
    );
    let pathmodes::io::AnyProblem::Arm(problem) = loaded.problem else {
        panic!("not an arm problem");
    };
    let models = problem.collision.as_ref().unwrap();
    assert_eq!(models.searched, "convex-parts");
    assert!(models.certifier.is_none());
}

/// Arms of many joints take their own roadmap defaults (interfaces between guards, Δ 0.3,
/// M 500, 20 samples per optimizer iteration), and with them a Panda run ends converged:
/// with the paper's roadmap no Panda run of 30 s did (the interface rule kept adding
/// vertices). The 2-joint arms keep the paper's.
#[test]
fn a_panda_run_converges_with_the_arm_roadmap_defaults() {
    use pathmodes::io::AnyProblem;
    use pathmodes::problem::InterfaceRule;
    let files = RobotFiles::find_in(&common::data("robots/panda")).unwrap();
    let robot = ArmRobot::load(&files, None).unwrap();
    let problem = panda_problem(&robot, "table_pick_panda", 1);
    let AnyProblem::Arm(arm) = &problem else {
        panic!("not an arm problem");
    };
    assert_eq!(
        (
            arm.delta_fraction(),
            arm.max_failures(),
            arm.interface(),
            arm.samples_per_iteration()
        ),
        (0.3, 500, InterfaceRule::Guards, 20)
    );
    let set = problem.run(&Default::default()).unwrap();
    assert_eq!(
        set.termination,
        pathmodes::modes::Termination::Converged,
        "after {:.1} s with {} modes",
        set.time_s,
        set.modes.len()
    );
    assert!(!set.modes.is_empty());
    assert!(set.modes.iter().all(|m| m.converged));
    let params = arm.resolved_params();
    assert_eq!(params.interface, Some(InterfaceRule::Guards));
    assert_eq!(params.max_failures, Some(500));

    let planar = crate::common::root().join("worlds/arm-elbow-wall.toml");
    let AnyProblem::Arm(planar) = pathmodes::io::load_problem(&planar).unwrap().problem else {
        panic!("not an arm problem");
    };
    assert_eq!(
        (planar.max_failures(), planar.interface()),
        (5000, InterfaceRule::Vertices)
    );
}
