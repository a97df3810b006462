//! [`Estimator`]: the multi-mode estimation loop (roadmap ⇄ mode database ⇄ optimizer).

use super::{
    Converged, Estimate, Interrupt, IterationLimit, ModeDatabase, Progress, RunStatus,
    StopCondition, TimeLimit,
};
use crate::optimize::{PathOptimizer, Simplifier};
use crate::planners::{RrtConnect, SeedPlanner};
use crate::problem::{Path, Problem};
use crate::roadmap::{PairLimits, SparseRoadmap};
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

/// Roadmaps larger than this get no pair sweep: its all-pairs distances take
/// `vertices²` memory (8 bytes each, plus 4 for the predecessors).
const MAX_PAIR_VERTICES: usize = 4000;

/// Roadmaps larger than this get no triple sweep: its candidates take `vertices³` time.
const MAX_TRIPLE_VERTICES: usize = 400;

/// The triple sweep's budgets (proposals and candidates examined) as a share of the
/// pair sweep's: on `plane-three-pillars` half finds the same classes as the whole
/// (seeds 1-10), a quarter misses the shortest slalom in one seed; on the paper's
/// surfaces, where the triples find no new class, the whole cost 1.14 × the time of
/// the build without triples, half 1.08 × (`docs/recall.md`).
const TRIPLE_BUDGET_SHARE: f64 = 0.5;

/// What [`Estimator::with_progress`] calls once per iteration.
type ProgressObserver<'a> = Box<dyn Fn(&Progress) + Send + Sync + 'a>;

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
/// let params = PlannerParams { max_failures: Some(500), ..Default::default() };
/// let problem = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], params).unwrap();
/// let estimate = Estimator::new(&problem).run();
/// assert_eq!(estimate.termination, Termination::Converged);
/// assert_eq!(estimate.modes.len(), 2); // above and below the disc
/// ```
pub struct Estimator<'a, S: StateSpace> {
    problem: &'a Problem<S>,
    optimizer: Box<dyn PathOptimizer<S> + 'a>,
    interrupt: Option<Interrupt>,
    stop: Option<Box<dyn StopCondition + 'a>>,
    progress: Option<ProgressObserver<'a>>,
}

impl<'a, S: StateSpace + 'a> Estimator<'a, S> {
    /// An estimator with the default optimizer ([`Simplifier`]).
    pub fn new(problem: &'a Problem<S>) -> Self {
        Self {
            problem,
            optimizer: Box::new(Simplifier::default()),
            interrupt: None,
            stop: None,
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
        self.interrupt = Some(Interrupt(flag));
        self
    }

    /// Also stop (and return what was found) when `condition` fires; it is asked after
    /// the estimator's own conditions (see [`Estimator::stop_condition`]), so its reason
    /// is reported when no other condition fires at the same time. Conditions are asked
    /// before each round and each roadmap sample, so a round of parallel optimizer steps
    /// that has begun ends first (only [`PlannerParams::max_iterations`] also sizes the
    /// rounds so as to stop on the exact count).
    ///
    /// [`PlannerParams::max_iterations`]: crate::problem::PlannerParams::max_iterations
    ///
    /// ```
    /// use pathmodes::modes::{Estimator, IterationLimit, Termination};
    /// use pathmodes::problem::{PlannerParams, Problem};
    /// use pathmodes::space::Plane;
    /// use pathmodes::validity::PlaneObstacles;
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// let p = Problem::new("open", plane, PlaneObstacles::default(), [1.0, 5.0], [9.0, 5.0],
    ///     PlannerParams::default()).unwrap();
    /// let estimate = Estimator::new(&p).with_stop(IterationLimit(50)).run();
    /// assert_eq!(estimate.termination, Termination::Iterations);
    /// assert!(estimate.iterations >= 50);
    /// ```
    pub fn with_stop(mut self, condition: impl StopCondition + 'a) -> Self {
        self.stop = Some(Box::new(condition));
        self
    }

    /// When a run stops: [`Converged`], else the interrupt flag, the problem's iteration
    /// cap ([`PlannerParams::max_iterations`]), its time limit
    /// ([`PlannerParams::time_limit`]) and the condition of [`Estimator::with_stop`], asked
    /// in this order (the first that fires gives the run's [`Termination`](super::Termination)).
    ///
    /// [`PlannerParams::max_iterations`]: crate::problem::PlannerParams::max_iterations
    /// [`PlannerParams::time_limit`]: crate::problem::PlannerParams::time_limit
    pub fn stop_condition(&self) -> impl StopCondition + '_ {
        let params = &self.problem.params;
        Converged
            .or(self.interrupt.as_ref())
            .or(params.max_iterations.map(IterationLimit))
            .or(params.time_limit.map(TimeLimit))
            .or(self.stop.as_deref())
    }

    /// Call `observer` once per iteration with a snapshot of the run (for progress bars;
    /// it should return quickly, e.g. by rate-limiting what it draws).
    pub fn with_progress(mut self, observer: impl Fn(&Progress) + Send + Sync + 'a) -> Self {
        self.progress = Some(Box::new(observer));
        self
    }

    /// Run until converged, the time limit, the iteration cap or an interrupt (or the
    /// condition of [`Estimator::with_stop`]): until [`Estimator::stop_condition`] fires.
    /// When the problem has a certifier ([`Problem::with_collision_models`]), the modes
    /// are then certified on it ([`certify_modes`](super::certify_modes)): repaired or
    /// dropped where they collide there, the run's
    /// [`collision`](super::Estimate::collision) saying what was done.
    pub fn run(&self) -> Estimate<S> {
        let problem = self.problem;
        let params = &problem.params;
        let started = Instant::now();
        let stop = self.stop_condition();
        // Convergence is known only where the loop works it out; everywhere else the
        // condition is asked about the budget (time, iterations, interrupt).
        let stop_now = |iterations: u64| {
            stop.check(&RunStatus {
                started,
                iterations,
                converged: false,
            })
        };
        // The time limit as an instant, for the optimizer work of a round: a round cut
        // off there is discarded (see `ModeDatabase::optimize_open_until`).
        let deadline = params
            .time_limit
            .and_then(|t| std::time::Duration::try_from_secs_f64(t).ok())
            .and_then(|t| started.checked_add(t));
        let mut roadmap = SparseRoadmap::new(problem);
        let per_iteration = usize::try_from(problem.samples_per_iteration()).unwrap_or(usize::MAX);
        let mut database = ModeDatabase::new(problem);
        let mut sample_rng = PlannerRng::seed_from_u64(params.seed);
        let mut iterations = 0u64;
        let mut swept = false;
        let mut tripled = false;
        let triples_due = params.final_sweep && params.pair_sweep && params.triple_sweep;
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
        // The limits of a sweep through pairs or triples of via vertices.
        let via_limits = |roadmap: &SparseRoadmap<S>, max_vertices: usize| {
            let vertices = roadmap.stats().vertices as f64;
            let per_vertex = |share: f64| (share * vertices).round() as usize;
            PairLimits {
                cost_ratio: params
                    .pair_cost_ratio
                    .max(1.25 * params.max_cost_ratio.unwrap_or(1.0)),
                // The guards' spacing (see `roadmap::via_pairs`).
                separation: problem.delta().max(problem.epsilon()),
                max_proposals: per_vertex(params.pair_proposals),
                max_examined: per_vertex(params.pair_candidates),
                max_vertices,
            }
        };
        // A sweep's proposals in batches, the stop conditions polled between them.
        let optimizer = &*self.optimizer;
        let propose_in_batches =
            |database: &mut ModeDatabase<S>, paths: Vec<Path<S>>, iterations: u64| {
                const BATCH: usize = 16;
                let mut paths = paths.into_iter().peekable();
                while paths.peek().is_some() {
                    let stopped = stop_now(iterations);
                    if stopped.is_some() {
                        return stopped;
                    }
                    let batch: Vec<_> = paths.by_ref().take(BATCH).collect();
                    database.propose_all(problem, optimizer, batch);
                }
                None
            };
        let termination = loop {
            if let Some(t) = stop_now(iterations) {
                break t;
            }
            let roadmap_done = roadmap.converged();
            if roadmap_done && !swept {
                swept = true;
                if params.final_sweep {
                    // Each vertex costs two A* searches and an optimizer iteration; on a
                    // big roadmap the whole sweep takes long, so the stop conditions are
                    // polled between batches of vertices (proposed in parallel).
                    const BATCH: usize = 16;
                    let vertices = roadmap.stats().vertices;
                    let stopped = (0..vertices).step_by(BATCH).find_map(|first| {
                        let reason = stop_now(iterations);
                        if reason.is_none() {
                            let proposals: Vec<_> = (first..(first + BATCH).min(vertices))
                                .filter_map(|v| roadmap.sweep_through(problem, v))
                                .collect();
                            note_first_path(&proposals);
                            database.propose_all(problem, &*self.optimizer, proposals);
                        }
                        reason
                    });
                    if let Some(t) = stopped {
                        break t;
                    }
                    if params.pair_sweep {
                        let limits = via_limits(&roadmap, MAX_PAIR_VERTICES);
                        let db = &database;
                        let pairs = roadmap
                            .sweep_pairs(problem, limits, |path| !db.has_class_of(problem, path));
                        if let Some(t) = propose_in_batches(&mut database, pairs, iterations) {
                            break t;
                        }
                    }
                }
            }
            // Triples once the pairs' modes have converged (or merged): a triple in a
            // class the database has is then refused before it costs an optimization.
            if roadmap_done && swept && triples_due && !tripled && database.all_converged() {
                tripled = true;
                let pairs = via_limits(&roadmap, MAX_TRIPLE_VERTICES);
                let share = |budget: usize| (budget as f64 * TRIPLE_BUDGET_SHARE).round() as usize;
                let limits = PairLimits {
                    max_proposals: share(pairs.max_proposals),
                    max_examined: share(pairs.max_examined),
                    ..pairs
                };
                let db = &database;
                let triples =
                    roadmap.sweep_triples(problem, limits, |path| !db.has_class_of(problem, path));
                if let Some(t) = propose_in_batches(&mut database, triples, iterations) {
                    break t;
                }
            }
            let converged = roadmap_done && database.all_converged() && (tripled || !triples_due);
            if let Some(t) = stop.check(&RunStatus {
                started,
                iterations,
                converged,
            }) {
                break t;
            }
            // One round: every open mode gets an optimizer iteration (in parallel) while
            // the roadmap draws `samples_per_iteration` times as many samples (at least
            // that many while it grows; one each in the paper's loop), so that
            // the roadmap and the database advance together as in the paper's loop. A
            // round's size depends on counts only, never on timing: the result is the
            // same at any number of threads.
            let budget = params
                .max_iterations
                .map_or(usize::MAX, |cap| (cap - iterations) as usize);
            let steps = database.open_count().min(budget);
            let samples = if roadmap_done {
                0
            } else {
                (steps.max(1) * per_iteration).min(budget)
            };
            let optimizer = &*self.optimizer;
            let grow = |roadmap: &mut SparseRoadmap<S>, rng: &mut PlannerRng| {
                let mut proposals = Vec::new();
                let mut drawn = 0;
                // Stop conditions are polled per sample: a round on a slow roadmap must not
                // delay an interrupt.
                while drawn < samples && !roadmap.converged() && stop_now(iterations).is_none() {
                    proposals.extend(roadmap.step(problem, rng).proposals);
                    drawn += 1;
                }
                (proposals, drawn)
            };
            let ((proposals, drawn), optimized) = if steps == 0 {
                (grow(&mut roadmap, &mut sample_rng), Vec::new())
            } else {
                let db = &database;
                rayon::join(
                    || grow(&mut roadmap, &mut sample_rng),
                    || db.optimize_open_until(problem, optimizer, steps, deadline),
                )
            };
            note_first_path(&proposals);
            database.apply_optimized(problem, optimized);
            database.propose_all(problem, optimizer, proposals);
            iterations += drawn.max(steps) as u64;
            if let Some(observe) = &self.progress {
                observe(&snapshot(&roadmap, &database, iterations, started));
            }
        };
        let mut modes = database.into_modes();
        // The run's time is the estimator's (what its time limit bounds); certification
        // reports its own.
        let time_s = started.elapsed().as_secs_f64();
        // Search on one model, return only what the certifying model passes (repaired
        // where it must be); before the cost ratio, which is of certified costs.
        let collision = super::certify_modes(problem, &*self.optimizer, &mut modes);
        if let (Some(ratio), Some(best)) = (params.max_cost_ratio, modes.first()) {
            let bound = ratio * best.cost;
            modes.retain(|m| m.cost <= bound);
        }
        Estimate {
            modes,
            termination,
            time_s,
            roadmap: roadmap.stats(),
            iterations,
            first_path_s,
            collision,
        }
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
