//! RRT-Connect finds valid start→goal paths on plane and rigid-body worlds, the same
//! path for the same seed; the estimator reports when its first path arrived.

use crate::common;

use pathmodes::io::load_problem;
use pathmodes::pipeline::RunOptions;
use pathmodes::planners::{RrtConnect, SeedPlanner};
use pathmodes::prelude::*;
use pathmodes::space::PlannerRng;
use pathmodes::{Problem, with_problem};
use rand::SeedableRng;

/// Plan with `seed`, check the path, and return its coordinates.
fn plan<S: StateSpace>(p: &Problem<S>, seed: u64) -> Vec<Vec<f64>> {
    let path = RrtConnect::default()
        .plan(p, &mut PlannerRng::seed_from_u64(seed))
        .unwrap_or_else(|| panic!("{}: no path for seed {seed}", p.name));
    assert_eq!(
        path.first(),
        Some(&p.start),
        "{}: starts at the start",
        p.name
    );
    assert_eq!(path.last(), Some(&p.goal), "{}: ends at the goal", p.name);
    assert!(p.check_path(&path), "{}: the path is valid", p.name);
    path.iter().map(|s| p.space.coordinates(s)).collect()
}

#[test]
fn paths_are_valid_and_deterministic_on_plane_se2_and_se3_worlds() {
    for name in [
        "plane-maze.toml",
        "plane-cup.toml",
        "se2-three-windows.toml",
        "se2-narrow-window.toml",
        "se2-turn-slot.toml",
        "se3-bug-trap.toml",
    ] {
        let file = common::root().join("worlds").join(name);
        let loaded = load_problem(&file).unwrap();
        with_problem!(&loaded.problem, p => {
            let first = plan(p, 7);
            assert_eq!(first, plan(p, 7), "{name}: same seed, same path");
            let others: Vec<_> = (8..11).map(|seed| plan(p, seed)).collect();
            assert!(others.iter().any(|o| *o != first), "{name}: seeds change the path");
        });
    }
}

/// The portfolio's searches run in parallel, but its rounds are counted in samples: the
/// path is the same on one thread as on two (narrow passages, where several searches
/// run, and an arm).
#[test]
fn the_path_does_not_depend_on_the_thread_count() {
    for name in [
        "se2-narrow-window.toml",
        "se2-turn-slot.toml",
        "arm6-bar.toml",
    ] {
        let file = common::root().join("worlds").join(name);
        let loaded = load_problem(&file).unwrap();
        with_problem!(&loaded.problem, p => {
            let on = |threads: usize, seed: u64| {
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap()
                    .install(|| plan(p, seed))
            };
            for seed in 1..=4 {
                assert_eq!(on(1, seed), on(2, seed), "{name} seed {seed}");
            }
        });
    }
}

#[test]
fn a_blocked_query_gives_none_within_the_budget() {
    use pathmodes::space::Plane;
    use pathmodes::validity::{PlaneObstacles, Polygon};
    // A wall from bottom to top: no way across.
    let wall = Polygon::new(vec![[4.0, -1.0], [6.0, -1.0], [6.0, 11.0], [4.0, 11.0]]).unwrap();
    let world = PlaneObstacles {
        polygons: vec![wall],
        ..Default::default()
    };
    let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    let p = Problem::new(
        "wall",
        plane,
        world,
        [1.0, 5.0],
        [9.0, 5.0],
        Default::default(),
    )
    .unwrap();
    let rrt = RrtConnect {
        max_samples: 2000,
        ..Default::default()
    };
    assert!(rrt.plan(&p, &mut PlannerRng::seed_from_u64(1)).is_none());
}

#[test]
fn the_estimator_reports_its_first_path_with_and_without_a_seed_planner() {
    let file = common::root().join("worlds/se2-three-windows.toml");
    for seed_planner in [SeedPlanner::RrtConnect, SeedPlanner::None] {
        let mut problem = load_problem(&file).unwrap().problem;
        problem.params_mut().seed_planner = seed_planner;
        let e = problem.run(&RunOptions::default()).unwrap();
        let (first, total, modes) = (e.first_path_s, e.time_s, e.modes.len());
        let first = first.expect("a first path");
        assert!(
            first > 0.0 && first <= total,
            "{seed_planner:?}: {first} of {total} s"
        );
        assert_eq!(modes, 3, "{seed_planner:?}");
    }
}

#[test]
fn mode_set_json_has_first_path_s_as_number_or_null() {
    let file = common::root().join("worlds/plane-one-disc.toml");
    for (seed_planner, max_iterations) in [
        (SeedPlanner::RrtConnect, None),
        (SeedPlanner::None, Some(1)),
    ] {
        let mut problem = load_problem(&file).unwrap().problem;
        problem.params_mut().seed_planner = seed_planner;
        problem.params_mut().max_iterations = max_iterations;
        let json = serde_json::to_value(problem.run(&RunOptions::default()).unwrap()).unwrap();
        let first = &json["first_path_s"];
        match seed_planner {
            SeedPlanner::RrtConnect => assert!(first.as_f64().is_some_and(|t| t > 0.0), "{json}"),
            // One roadmap sample cannot connect start and goal around the disc.
            SeedPlanner::None => assert!(first.is_null(), "{first}"),
        }
    }
}
