//! Every stopping condition ends a run, says so, and returns what was found (anytime).

use crate::common;

use pathmodes::io::{AnyProblem, load_problem};
use pathmodes::roadmap::{Rule, SparseRoadmap};
use pathmodes::space::PlannerRng;
use pathmodes::{Estimator, Termination};
use rand::SeedableRng;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

fn torus() -> pathmodes::Problem<pathmodes::space::Torus> {
    let AnyProblem::Torus(p) = load_problem(&common::root().join("worlds/torus.toml"))
        .unwrap()
        .problem
    else {
        panic!("worlds/torus.toml is a torus problem")
    };
    p
}

#[test]
fn the_iteration_cap_stops_the_run_with_what_it_has() {
    let mut p = torus();
    p.params.max_iterations = Some(3000);
    let e = Estimator::new(&p).run();
    assert_eq!(e.termination, Termination::Iterations);
    assert_eq!(e.iterations, 3000);
    assert!(
        !e.modes.is_empty(),
        "3000 iterations find paths on the torus"
    );
}

#[test]
fn a_raised_interrupt_flag_stops_at_once() {
    let p = torus();
    let flag = Arc::new(AtomicBool::new(true));
    let e = Estimator::new(&p).with_interrupt(flag).run();
    assert_eq!(e.termination, Termination::Interrupted);
    assert_eq!(e.iterations, 0);
}

#[test]
fn an_interrupt_from_another_thread_ends_a_long_run() {
    let mut p = torus();
    p.params.max_failures = Some(10_000_000); // would run for a very long time
    p.params.time_limit = None;
    let flag = Arc::new(AtomicBool::new(false));
    let raiser = {
        let flag = flag.clone();
        std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_millis(300));
            flag.store(true, std::sync::atomic::Ordering::Relaxed);
        })
    };
    let started = std::time::Instant::now();
    let e = Estimator::new(&p).with_interrupt(flag).run();
    raiser.join().unwrap();
    assert_eq!(e.termination, Termination::Interrupted);
    assert!(started.elapsed().as_secs_f64() < 0.3 + 0.2);
    assert!(
        !e.modes.is_empty(),
        "modes found before the interrupt are returned"
    );
}

#[test]
fn the_quality_rule_adds_edges_when_stretch_is_on() {
    let mut without = torus();
    without.params.max_failures = Some(300);
    let mut with = torus();
    with.params.max_failures = Some(300);
    with.params.stretch = 1.5;
    let grow = |p: &pathmodes::Problem<pathmodes::space::Torus>| {
        let mut roadmap = SparseRoadmap::new(p);
        let mut rng = PlannerRng::seed_from_u64(5);
        let mut quality = 0;
        while !roadmap.converged() {
            if roadmap.step(p, &mut rng).rule == Rule::Quality {
                quality += 1;
            }
        }
        (roadmap.stats(), quality)
    };
    let (_, none) = grow(&without);
    let (stretched, some) = grow(&with);
    assert_eq!(none, 0, "stretch = 0 turns the quality rule off");
    assert!(some > 0, "the quality rule never fired");
    assert!(stretched.edges > stretched.vertices, "{stretched:?}");
}

#[test]
fn a_walled_off_goal_ends_after_m_failures_with_no_modes() {
    use pathmodes::space::Plane;
    use pathmodes::validity::{PlaneObstacles, Polygon};
    // Three walls and the right edge of the plane close the goal in.
    let wall = |x0: f64, y0: f64, x1: f64, y1: f64| {
        Polygon::new(vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]).unwrap()
    };
    let world = PlaneObstacles {
        polygons: vec![
            wall(7.0, 3.0, 10.0, 3.5),
            wall(7.0, 6.5, 10.0, 7.0),
            wall(7.0, 3.0, 7.5, 7.0),
        ],
        ..Default::default()
    };
    let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    let params = pathmodes::PlannerParams {
        max_failures: Some(300),
        time_limit: Some(30.0),
        ..Default::default()
    };
    let p =
        pathmodes::Problem::new("walled", plane, world, [1.0, 5.0], [9.0, 5.0], params).unwrap();
    let e = Estimator::new(&p).run();
    assert_eq!(e.termination, Termination::Converged, "not the time limit");
    assert!(e.modes.is_empty());
    assert!(e.time_s < 5.0, "{} s", e.time_s);
    assert!(e.roadmap.vertices > 2, "both sides were explored");
}
