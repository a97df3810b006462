//! [`Estimator`]: the multi-mode estimation loop (roadmap ⇄ mode database ⇄ optimizer).

use super::{Estimate, ModeDatabase, Progress, Termination};
use crate::optimize::{PathOptimizer, Simplifier};
use crate::planners::{RrtConnect, SeedPlanner};
use crate::problem::Problem;
use crate::roadmap::SparseRoadmap;
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// What [`Estimator::with_progress`] calls once per iteration.
type ProgressObserver<'a> = Box<dyn Fn(&Progress) + 'a>;

/// Runs multi-mode estimation on a problem.
///
/// ```
/// use pathmodes::modes::{Estimator, Termination};
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.5 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let params = PlannerParams { max_failures: 500, ..Default::default() };
/// let problem = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], params).unwrap();
/// let estimate = Estimator::new(&problem).run();
/// assert_eq!(estimate.termination, Termination::Converged);
/// assert_eq!(estimate.modes.len(), 2); // above and below the disc
/// ```
pub struct Estimator<'a, S: StateSpace> {
    problem: &'a Problem<S>,
    optimizer: Box<dyn PathOptimizer<S> + 'a>,
    interrupt: Option<Arc<AtomicBool>>,
    progress: Option<ProgressObserver<'a>>,
}

impl<'a, S: StateSpace + 'a> Estimator<'a, S> {
    /// An estimator with the default optimizer ([`Simplifier`]).
    pub fn new(problem: &'a Problem<S>) -> Self {
        Self {
            problem,
            optimizer: Box::new(Simplifier::default()),
            interrupt: None,
            progress: None,
        }
    }

    /// Use another single-mode optimizer.
    pub fn with_optimizer(mut self, optimizer: impl PathOptimizer<S> + 'a) -> Self {
        self.optimizer = Box::new(optimizer);
        self
    }

    /// Stop (and return what was found) as soon as `flag` becomes true.
    pub fn with_interrupt(mut self, flag: Arc<AtomicBool>) -> Self {
        self.interrupt = Some(flag);
        self
    }

    /// Call `observer` once per iteration with a snapshot of the run (for progress bars;
    /// it should return quickly, e.g. by rate-limiting what it draws).
    pub fn with_progress(mut self, observer: impl Fn(&Progress) + 'a) -> Self {
        self.progress = Some(Box::new(observer));
        self
    }

    /// Run until converged, the time limit, the iteration cap or an interrupt.
    pub fn run(&self) -> Estimate<S> {
        let problem = self.problem;
        let params = &problem.params;
        let started = Instant::now();
        let mut roadmap = SparseRoadmap::new(problem);
        let mut database = ModeDatabase::new(problem);
        let mut sample_rng = PlannerRng::seed_from_u64(params.seed);
        let mut pick_rng = PlannerRng::seed_from_u64(params.seed ^ 0x005e_ed0f_da7a_ba5e);
        let mut iterations = 0u64;
        let mut swept = false;
        let mut first_path_s = None;
        if params.seed_planner == SeedPlanner::RrtConnect {
            // Its own random stream, so that the roadmap grows as without a seed.
            let mut rng = PlannerRng::seed_from_u64(params.seed ^ 0x0bad_5eed_c0ec_7eed);
            let rrt = RrtConnect {
                time_limit: params.time_limit,
                ..RrtConnect::default()
            };
            if let Some(path) = rrt.plan(problem, &mut rng) {
                first_path_s = Some(started.elapsed().as_secs_f64());
                database.propose(problem, &*self.optimizer, path);
            }
        }
        // Roadmap paths are valid by construction: the first one is a first path.
        let mut note_first_path = |proposals: &[Vec<S::State>]| {
            if first_path_s.is_none() && !proposals.is_empty() {
                first_path_s = Some(started.elapsed().as_secs_f64());
            }
        };
        let termination = loop {
            if let Some(t) = self.stop_condition(started, iterations) {
                break t;
            }
            let roadmap_done = roadmap.converged();
            if roadmap_done && !swept {
                swept = true;
                if params.final_sweep {
                    // Each vertex costs two A* searches and an optimizer iteration; on a
                    // big roadmap the whole sweep takes long, so the stop conditions are
                    // polled between vertices.
                    let stopped = (0..roadmap.stats().vertices).find_map(|v| {
                        let stop = self.stop_condition(started, iterations);
                        if stop.is_none()
                            && let Some(path) = roadmap.sweep_through(problem, v)
                        {
                            note_first_path(std::slice::from_ref(&path));
                            database.propose(problem, &*self.optimizer, path);
                        }
                        stop
                    });
                    if let Some(t) = stopped {
                        break t;
                    }
                }
            }
            if roadmap_done && database.all_converged() {
                break Termination::Converged;
            }
            if !roadmap_done {
                let outcome = roadmap.step(problem, &mut sample_rng);
                note_first_path(&outcome.proposals);
                for path in outcome.proposals {
                    database.propose(problem, &*self.optimizer, path);
                }
            }
            database.step(problem, &*self.optimizer, &mut pick_rng);
            iterations += 1;
            if let Some(observe) = &self.progress {
                observe(&snapshot(&roadmap, &database, iterations, started));
            }
        };
        let mut modes = database.into_modes();
        if let (Some(ratio), Some(best)) = (params.max_cost_ratio, modes.first()) {
            let bound = ratio * best.cost;
            modes.retain(|m| m.cost <= bound);
        }
        Estimate {
            modes,
            termination,
            time_s: started.elapsed().as_secs_f64(),
            roadmap: roadmap.stats(),
            iterations,
            first_path_s,
        }
    }

    fn stop_condition(&self, started: Instant, iterations: u64) -> Option<Termination> {
        let params = &self.problem.params;
        if self
            .interrupt
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
        {
            return Some(Termination::Interrupted);
        }
        if params.max_iterations.is_some_and(|cap| iterations >= cap) {
            return Some(Termination::Iterations);
        }
        // Reading the clock costs ~20 ns; checking it every iteration is fine.
        if params
            .time_limit
            .is_some_and(|limit| started.elapsed().as_secs_f64() >= limit)
        {
            return Some(Termination::TimeLimit);
        }
        None
    }
}

fn snapshot<S: StateSpace>(
    roadmap: &SparseRoadmap<S>,
    database: &ModeDatabase<S>,
    iterations: u64,
    started: Instant,
) -> Progress {
    let stats = roadmap.stats();
    Progress {
        iterations,
        elapsed_s: started.elapsed().as_secs_f64(),
        vertices: stats.vertices,
        edges: stats.edges,
        failures: roadmap.failures(),
        max_failures: roadmap.max_failures(),
        modes: database.modes().len(),
        converged_modes: database.modes().iter().filter(|m| m.converged).count(),
    }
}
