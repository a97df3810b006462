//! Every mode an arm run returns on the default model (searched on the spheres, certified
//! on `convex-parts`) is free on the robot's meshes, checked here with a `convex-parts`
//! problem of its own: the first paths of all 700 Panda and all 700 UR5
//! MotionBenchMaker problems, certified as the estimator certifies its modes, and every
//! mode of 20 whole runs.

use crate::common;

use common::arm::{assert_modes_free, certified_run, mbm_problems};
use pathmodes::io::{AnyProblem, ArmRobot, RobotFiles};
use pathmodes::modes::{Mode, certify_modes, first_collision};
use pathmodes::optimize::Simplifier;
use pathmodes::planners::RrtConnect;
use pathmodes::problem::Problem;
use pathmodes::space::{Arm, PlannerRng, StateSpace};
use rand::SeedableRng;
use std::path::Path;

/// The robot of `robots/<name>` on its default model and on `convex-parts` alone.
fn robots(name: &str) -> (ArmRobot, ArmRobot) {
    let files = RobotFiles::find_in(&common::data(&format!("robots/{name}"))).unwrap();
    let searched = ArmRobot::load(&files, None).unwrap();
    assert_eq!(
        (searched.model_name(), searched.certified_by()),
        ("spheres", Some("convex-parts")),
        "{name}: the default model"
    );
    let meshes = ArmRobot::load(&files, Some("convex-parts")).unwrap();
    assert_eq!(meshes.certified_by(), None);
    (searched, meshes)
}

/// The arm problem of a scene and request on `robot`, or the reason it is not one (a
/// start or goal in collision or out of bounds).
fn arm_problem(robot: &ArmRobot, scene: &Path, request: &Path) -> Result<Problem<Arm>, String> {
    match robot.moveit_problem(scene, request, None) {
        Ok(loaded) => match loaded.problem {
            AnyProblem::Arm(p) => Ok(p),
            _ => panic!("{}: not an arm problem", request.display()),
        },
        Err(e) => Err(e.to_string()),
    }
}

/// `modes` (of a problem of `searched`) collide nowhere on `meshes`' problem of the same
/// files: every state and every segment, at the search's resolution.
fn assert_paths_free_on_meshes(meshes: &Problem<Arm>, modes: &[Mode<Arm>], what: &str) {
    for (k, mode) in modes.iter().enumerate() {
        assert!(
            meshes.check_path(&mode.path),
            "{what}: returned mode {k} collides with the meshes: {:?}",
            first_collision(meshes, &mode.path)
        );
    }
}

/// What happened to the first paths of one robot's problems.
#[derive(Debug, Default, PartialEq)]
struct FirstPaths {
    problems: usize,
    invalid: usize,
    unsolved: usize,
    passed: usize,
    repaired: usize,
    dropped: usize,
}

/// RRT-Connect's first path of every MotionBenchMaker problem of `name` (seed 1, on the
/// spheres, within its default sample budget), certified by [`certify_modes`], then checked on the meshes.
fn first_paths_on_the_meshes(name: &str) -> FirstPaths {
    let (searched, meshes) = robots(name);
    let problems = mbm_problems(name);
    assert_eq!(problems.len(), 700, "{name}: 7 scenarios × 100 problems");
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let chunk = problems.len().div_ceil(threads);
    let tallies: Vec<FirstPaths> = std::thread::scope(|scope| {
        let workers: Vec<_> = problems
            .chunks(chunk)
            .map(|part| {
                let (searched, meshes) = (&searched, &meshes);
                scope.spawn(move || {
                    let mut t = FirstPaths::default();
                    for (scenario, scene, request) in part {
                        t.problems += 1;
                        let what = format!("{name} {scenario} {}", request.display());
                        let p = match arm_problem(searched, scene, request) {
                            Ok(p) => p,
                            Err(why) => {
                                // The meshes reject it too: the default accepts every
                                // problem that `convex-parts` accepts.
                                assert!(
                                    arm_problem(meshes, scene, request).is_err(),
                                    "{what}: rejected on the default model only: {why}"
                                );
                                t.invalid += 1;
                                continue;
                            }
                        };
                        // A sample budget, not a clock: the same paths on a loaded
                        // machine (a 1 s limit left 6 Panda problems unsolved under
                        // a concurrent build).
                        let rrt = RrtConnect::default();
                        let Some(path) = rrt.plan(&p, &mut PlannerRng::seed_from_u64(1)) else {
                            t.unsolved += 1;
                            continue;
                        };
                        let step = 0.01 * p.space.maximum_extent();
                        let mut modes = vec![Mode::new(&p, 0, path, step)];
                        let check = certify_modes(&p, &Simplifier::default(), &mut modes)
                            .expect("an arm problem says its models");
                        t.repaired += check.repaired;
                        t.dropped += check.dropped;
                        t.passed += usize::from(check.repaired == 0 && check.dropped == 0);
                        let on_meshes = arm_problem(meshes, scene, request)
                            .unwrap_or_else(|e| panic!("{what}: not a problem on the meshes: {e}"));
                        assert_paths_free_on_meshes(&on_meshes, &modes, &what);
                    }
                    t
                })
            })
            .collect();
        workers.into_iter().map(|w| w.join().unwrap()).collect()
    });
    let mut all = FirstPaths::default();
    for t in tallies {
        all.problems += t.problems;
        all.invalid += t.invalid;
        all.unsolved += t.unsolved;
        all.passed += t.passed;
        all.repaired += t.repaired;
        all.dropped += t.dropped;
    }
    eprintln!("{name}: {all:?}");
    all
}

#[test]
fn panda_first_paths_are_free_on_the_meshes_once_certified() {
    let t = first_paths_on_the_meshes("panda");
    // Every problem is valid; RRT-Connect solves nearly all within its 100 000 samples (the cages
    // are the slow ones; the bar is 99.5 %).
    assert_eq!(t.invalid, 0, "{t:?}");
    assert!(t.unsolved * 200 <= t.problems, "{t:?}");
    // The certification has work to do (sphere paths touch the meshes) and mends them.
    assert!(t.repaired > 0, "{t:?}");
    assert!(
        t.dropped * 100 <= t.problems,
        "more than 1 % dropped: {t:?}"
    );
}

#[test]
fn ur5_first_paths_are_free_on_the_meshes_once_certified() {
    let t = first_paths_on_the_meshes("ur5");
    // A few UR5 goals are in collision on the meshes (rejected on both models); of the
    // rest RRT-Connect solves at least 99 % within its 100 000 samples.
    assert!(t.invalid <= 7, "{t:?}");
    assert!(t.unsolved * 100 <= t.problems - t.invalid, "{t:?}");
    assert!(t.repaired > 0, "{t:?}");
    assert!(
        t.dropped * 100 <= t.problems,
        "more than 1 % dropped: {t:?}"
    );
}

/// Every mode of 20 whole runs on the default model (seed 1, 1 s each): problems 1 of
/// every Panda and UR5 scenario, and problems 2 of three scenarios of each.
#[test]
fn every_mode_of_20_runs_is_free_on_the_meshes() {
    let mut runs = 0;
    let mut modes = 0;
    let mut repaired = 0;
    for name in ["panda", "ur5"] {
        let (searched, meshes) = robots(name);
        let problems = mbm_problems(name);
        let picked = problems.iter().filter(|(scenario, _, request)| {
            let stem = request.file_stem().unwrap().to_string_lossy();
            stem == "request0001"
                || (stem == "request0002"
                    && ["bookshelf_small", "box", "table_under_pick"]
                        .iter()
                        .any(|s| scenario.starts_with(s)))
        });
        for (scenario, scene, request) in picked {
            let what = format!("{name} {scenario} {}", request.display());
            let loaded = searched.moveit_problem(scene, request, None).unwrap();
            let set = certified_run(&loaded.problem, &what);
            repaired += set.collision.as_ref().map_or(0, |c| c.repaired);
            assert_modes_free(&arm_problem(&meshes, scene, request).unwrap(), &set, &what);
            runs += 1;
            modes += set.modes.len();
        }
    }
    eprintln!("{runs} runs, {modes} modes, {repaired} repaired");
    assert_eq!(runs, 20);
    assert!(repaired > 0, "the certification had nothing to do");
}
