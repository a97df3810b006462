//! [`ModeDatabase`]: stores candidate paths, optimizes them one iteration at a time and
//! merges equivalent ones.

use super::{Mode, deforms_into, hausdorff, tracks_hausdorff};
use crate::optimize::PathOptimizer;
use crate::problem::{ModeDistance, Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::RngExt;
use rayon::prelude::*;

/// The next path of a mode after one optimizer iteration, computed apart from the
/// database (see [`ModeDatabase::optimize_open`]).
pub struct Optimized<S: StateSpace> {
    id: u64,
    path: Path<S>,
}

/// The multi-mode database of the paper.
pub struct ModeDatabase<S: StateSpace> {
    modes: Vec<Mode<S>>,
    next_id: u64,
    step: f64,
    merges: u64,
}

/// A seed for one optimizer iteration, from the run's seed, the mode and its iteration.
pub(crate) fn iteration_seed(seed: u64, id: u64, iteration: u64) -> u64 {
    let mut z = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(id.wrapping_mul(0xBF58_476D_1CE4_E5B9))
        .wrapping_add(iteration.wrapping_mul(0x94D0_49BB_1331_11EB));
    z ^= z >> 30;
    z = z.wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z ^= z >> 27;
    z = z.wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The path of `mode` after its next optimizer iteration. When that iteration would make
/// the mode converged (its cost stable for N_E iterations) and the problem asks for the
/// taut check, the optimizer's stronger local check ([`PathOptimizer::polish`]) runs too,
/// and a cheaper polished path replaces it. If it is cheaper by more than ε_E, the mode
/// stays open (its cost moved) and the iterations go on from there; so a mode converges
/// only where neither the iterations nor the polish improve it by more than ε_E.
fn next_path<S: StateSpace>(
    problem: &Problem<S>,
    optimizer: &dyn PathOptimizer<S>,
    mode: &Mode<S>,
) -> Path<S> {
    let seed = iteration_seed(problem.params.seed, mode.id, mode.iterations);
    let next = optimizer.iterate(problem, &mode.path, seed);
    let cost = problem.path_cost(&next);
    if problem.params.taut_check
        && mode.would_converge(problem, cost)
        && let Some(polished) = optimizer.polish(problem, &next)
        && problem.path_cost(&polished) < cost
    {
        return polished;
    }
    next
}

/// The spacing of the densified paths that equivalence tests compare: ε / 5.
pub(crate) fn comparison_step<S: StateSpace>(problem: &Problem<S>) -> f64 {
    problem.epsilon() / 5.0
}

/// Whether two modes are within `r` of each other (by the measure of [`equivalent`]).
fn within<S: StateSpace>(problem: &Problem<S>, a: &Mode<S>, b: &Mode<S>, r: f64) -> bool {
    let kind = problem.params.equivalence;
    let by_position = problem.params.mode_distance == ModeDistance::Position;
    // Every keypoint's two tracks within r (the body's position, an arm's links).
    match (&a.dense_keypoints, &b.dense_keypoints) {
        (Some(ka), Some(kb)) if by_position => tracks_hausdorff(ka, kb, kind, r) < r,
        _ => hausdorff(&problem.space, &a.dense, &b.dense, kind, r) < r,
    }
}

/// Whether two converged modes are one class though farther apart than ε: within Δ of
/// each other, and one deforms into the other without collision ([`deforms_into`]).
fn deformable<S: StateSpace>(problem: &Problem<S>, a: &Mode<S>, b: &Mode<S>) -> bool {
    let epsilon = problem.epsilon();
    within(problem, a, b, problem.delta().max(epsilon))
        && deforms_into(problem, &a.path, &b.path, 0.5 * epsilon)
}

/// Whether two modes are one: closer than ε (under [`ModeDistance::Position`] every
/// keypoint's two tracks: a rigid body's position, each keypoint link of an arm; the
/// states otherwise), by the problem's equivalence.
pub(crate) fn equivalent<S: StateSpace>(problem: &Problem<S>, a: &Mode<S>, b: &Mode<S>) -> bool {
    within(problem, a, b, problem.epsilon())
}

/// Whether two paths of `problem` are one mode by the database's own test: closer than
/// ε by the problem's mode distance (for rigid bodies the positions, for arms every
/// keypoint's track, unless
/// `mode_distance = "state"`) and equivalence. For matching the modes of different runs.
///
/// ```
/// use pathmodes::modes::same_mode;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.0 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
///     .unwrap();
/// let above = [[1.0, 5.0], [5.0, 6.5], [9.0, 5.0]];
/// let just_above = [[1.0, 5.0], [5.0, 6.6], [9.0, 5.0]];
/// let below = [[1.0, 5.0], [5.0, 3.5], [9.0, 5.0]];
/// assert!(same_mode(&p, &above, &just_above)); // 0.1 apart, ε = 0.3
/// assert!(!same_mode(&p, &above, &below));
/// ```
pub fn same_mode<S: StateSpace>(problem: &Problem<S>, a: &[S::State], b: &[S::State]) -> bool {
    let step = comparison_step(problem);
    let a = Mode::new(problem, 0, a.to_vec(), step);
    let b = Mode::new(problem, 1, b.to_vec(), step);
    equivalent(problem, &a, &b)
}

impl<S: StateSpace> ModeDatabase<S> {
    /// An empty database for `problem` (paths are densified at ε / 5 for comparisons).
    pub fn new(problem: &Problem<S>) -> Self {
        Self {
            modes: Vec::new(),
            next_id: 0,
            step: comparison_step(problem),
            merges: 0,
        }
    }

    /// The modes, in insertion order.
    pub fn modes(&self) -> &[Mode<S>] {
        &self.modes
    }

    /// Number of paths dropped or replaced because they were equivalent to another.
    pub fn merges(&self) -> u64 {
        self.merges
    }

    /// Whether every stored path has converged (true when empty).
    pub fn all_converged(&self) -> bool {
        self.modes.iter().all(|m| m.converged)
    }

    /// Take a proposed path: optimize it once, then either update an equivalent mode (if
    /// cheaper), drop it (if an equivalent mode is cheaper), or store it as a new mode.
    pub fn propose(
        &mut self,
        problem: &Problem<S>,
        optimizer: &dyn PathOptimizer<S>,
        path: Path<S>,
    ) {
        if !problem.check_path(&path) {
            return;
        }
        let id = self.next_id;
        self.next_id += 1;
        let seed = iteration_seed(problem.params.seed, id, 0);
        let optimized = optimizer.iterate(problem, &path, seed);
        let mut candidate = Mode::new(problem, id, optimized, self.step);
        candidate.iterations = 1;
        match self.equivalent_to(problem, &candidate, None) {
            Some(i) => {
                self.merges += 1;
                if candidate.cost < self.modes[i].cost {
                    self.modes[i] = candidate;
                }
            }
            None => self.modes.push(candidate),
        }
    }

    /// Optimize one randomly chosen unconverged mode for one iteration and merge it with
    /// any equivalent mode. Returns `false` when every mode has converged.
    pub fn step(
        &mut self,
        problem: &Problem<S>,
        optimizer: &dyn PathOptimizer<S>,
        rng: &mut PlannerRng,
    ) -> bool {
        let open: Vec<usize> = (0..self.modes.len())
            .filter(|&i| !self.modes[i].converged)
            .collect();
        if open.is_empty() {
            return false;
        }
        let i = open[rng.random_range(0..open.len())];
        let next = next_path(problem, optimizer, &self.modes[i]);
        let (id, was) = (self.modes[i].id, self.modes[i].converged);
        self.modes[i].update(problem, next, self.step);
        let converged_now = self.modes[i].converged && !was;
        if let Some(j) = self.equivalent_to(problem, &self.modes[i], Some(i)) {
            self.merge_pair(i, j);
        }
        if converged_now {
            self.merge_deformable(problem, &[id]);
        }
        true
    }

    /// Whether `path` (a proposal, not yet optimized) is the class of a stored mode: within
    /// 2Δ of it and deforming into it without collision. Proposals it holds would only
    /// be optimized into that mode and merged.
    pub fn has_class_of(&self, problem: &Problem<S>, path: &[S::State]) -> bool {
        let candidate = Mode::new(problem, u64::MAX, path.to_vec(), self.step);
        let epsilon = problem.epsilon();
        let reach = 2.0 * problem.delta().max(epsilon);
        self.modes.par_iter().any(|m| {
            within(problem, &candidate, m, reach)
                && deforms_into(problem, path, &m.path, 0.5 * epsilon)
        })
    }

    /// Number of modes that have not converged.
    pub fn open_count(&self) -> usize {
        self.modes.iter().filter(|m| !m.converged).count()
    }

    /// Take several proposed paths at once: the same as [`propose`](Self::propose) on
    /// each in order (same ids, same seeds, same result), with the validity checks and
    /// the first optimizer iterations run in parallel.
    pub fn propose_all(
        &mut self,
        problem: &Problem<S>,
        optimizer: &dyn PathOptimizer<S>,
        paths: Vec<Path<S>>,
    ) {
        let valid: Vec<bool> = paths.par_iter().map(|p| problem.check_path(p)).collect();
        let numbered: Vec<(u64, Path<S>)> = paths
            .into_iter()
            .zip(valid)
            .filter(|(_, ok)| *ok)
            .map(|(path, _)| {
                self.next_id += 1;
                (self.next_id - 1, path)
            })
            .collect();
        let step = self.step;
        let candidates: Vec<Mode<S>> = numbered
            .into_par_iter()
            .map(|(id, path)| {
                let seed = iteration_seed(problem.params.seed, id, 0);
                let optimized = optimizer.iterate(problem, &path, seed);
                let mut candidate = Mode::new(problem, id, optimized, step);
                candidate.iterations = 1;
                candidate
            })
            .collect();
        for candidate in candidates {
            match self.equivalent_to(problem, &candidate, None) {
                Some(i) => {
                    self.merges += 1;
                    if candidate.cost < self.modes[i].cost {
                        self.modes[i] = candidate;
                    }
                }
                None => self.modes.push(candidate),
            }
        }
    }

    /// The next iteration of the first `limit` unconverged modes (in database order),
    /// computed in parallel; the database itself is unchanged until
    /// [`apply_optimized`](Self::apply_optimized). Each iteration is seeded by its mode
    /// and iteration count, so the result does not depend on the number of threads.
    pub fn optimize_open(
        &self,
        problem: &Problem<S>,
        optimizer: &dyn PathOptimizer<S>,
        limit: usize,
    ) -> Vec<Optimized<S>> {
        self.optimize_open_until(problem, optimizer, limit, None)
    }

    /// [`optimize_open`](Self::optimize_open) that gives up at `deadline`: an iteration
    /// not started by then is not started, and one that was still running (its taut
    /// check cut short, see [`with_deadline`](crate::optimize::with_deadline)) is
    /// discarded, its mode left as it was. Without a deadline, the same as
    /// `optimize_open`.
    pub fn optimize_open_until(
        &self,
        problem: &Problem<S>,
        optimizer: &dyn PathOptimizer<S>,
        limit: usize,
        deadline: Option<std::time::Instant>,
    ) -> Vec<Optimized<S>> {
        let open: Vec<&Mode<S>> = self
            .modes
            .iter()
            .filter(|m| !m.converged)
            .take(limit)
            .collect();
        let late = || deadline.is_some_and(|t| std::time::Instant::now() >= t);
        open.into_par_iter()
            .filter_map(|mode| {
                if late() {
                    return None;
                }
                let path = crate::optimize::with_deadline(deadline, || {
                    next_path(problem, optimizer, mode)
                });
                (!late()).then_some(Optimized { id: mode.id, path })
            })
            .collect()
    }

    /// Store the paths of [`optimize_open`](Self::optimize_open), then merge each updated
    /// mode, in order, with an equivalent one if any (the cheaper stays).
    pub fn apply_optimized(&mut self, problem: &Problem<S>, optimized: Vec<Optimized<S>>) {
        let step = self.step;
        let mut ids = Vec::with_capacity(optimized.len());
        let mut newly_converged = Vec::new();
        for Optimized { id, path } in optimized {
            if let Some(mode) = self.modes.iter_mut().find(|m| m.id == id) {
                let was = mode.converged;
                mode.update(problem, path, step);
                ids.push(id);
                if mode.converged && !was {
                    newly_converged.push(id);
                }
            }
        }
        for id in ids {
            let Some(i) = self.modes.iter().position(|m| m.id == id) else {
                continue;
            };
            if let Some(j) = self.equivalent_to(problem, &self.modes[i], Some(i)) {
                self.merge_pair(i, j);
            }
        }
        self.merge_deformable(problem, &newly_converged);
    }

    /// Merge modes `i` and `j`, known to be one: the costlier is removed.
    fn merge_pair(&mut self, i: usize, j: usize) {
        self.merges += 1;
        let drop = if self.modes[i].cost < self.modes[j].cost {
            j
        } else {
            i
        };
        self.modes.remove(drop);
    }

    /// Merge each mode of `ids` that is still stored (in order) with the first other
    /// converged mode it deforms into ([`deformable`]); the cheaper stays.
    fn merge_deformable(&mut self, problem: &Problem<S>, ids: &[u64]) {
        for &id in ids {
            let Some(i) = self.modes.iter().position(|m| m.id == id) else {
                continue;
            };
            let mode = &self.modes[i];
            let other = self
                .modes
                .par_iter()
                .enumerate()
                .position_first(|(j, m)| j != i && m.converged && deformable(problem, mode, m));
            if let Some(j) = other {
                self.merge_pair(i, j);
            }
        }
    }

    /// One round: every unconverged mode gets one optimizer iteration (in parallel),
    /// then merges. Returns the number of iterations run (0 when all have converged).
    pub fn step_all(&mut self, problem: &Problem<S>, optimizer: &dyn PathOptimizer<S>) -> usize {
        let optimized = self.optimize_open(problem, optimizer, usize::MAX);
        let n = optimized.len();
        self.apply_optimized(problem, optimized);
        n
    }

    /// Index of the first stored mode (other than `skip`) closer than ε to `mode`
    /// (the keypoints' tracks, a rigid body's position or an arm's links, under
    /// [`ModeDistance::Position`], states otherwise).
    fn equivalent_to(
        &self,
        problem: &Problem<S>,
        mode: &Mode<S>,
        skip: Option<usize>,
    ) -> Option<usize> {
        // In parallel (ordered: the first equivalent mode, as a sequential search).
        self.modes
            .par_iter()
            .enumerate()
            .position_first(|(j, other)| Some(j) != skip && equivalent(problem, mode, other))
    }

    /// The stored paths, cheapest first.
    pub fn into_modes(mut self) -> Vec<Mode<S>> {
        self.modes
            .sort_by(|a, b| a.cost.total_cmp(&b.cost).then(a.id.cmp(&b.id)));
        self.modes
    }

    /// Replace a path directly (used to seed the database with known paths).
    pub fn insert(&mut self, problem: &Problem<S>, path: Path<S>) {
        let id = self.next_id;
        self.next_id += 1;
        self.modes.push(Mode::new(problem, id, path, self.step));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::Simplifier;
    use crate::problem::PlannerParams;
    use crate::space::Plane;
    use rand::SeedableRng;

    fn disc() -> Problem<Plane> {
        crate::problem::fixtures::disc(1.5, PlannerParams::default())
    }

    #[test]
    fn equivalent_proposals_merge_and_the_cheaper_stays() {
        let p = disc();
        let opt = Simplifier::default();
        let mut db = ModeDatabase::new(&p);
        db.propose(&p, &opt, vec![[1.0, 5.0], [5.0, 7.0], [9.0, 5.0]]);
        db.propose(&p, &opt, vec![[1.0, 5.0], [5.0, 7.1], [9.0, 5.0]]);
        assert_eq!(db.modes().len(), 1, "two paths above the disc are one mode");
        assert_eq!(db.merges(), 1);
        db.propose(&p, &opt, vec![[1.0, 5.0], [5.0, 3.0], [9.0, 5.0]]);
        assert_eq!(db.modes().len(), 2, "below the disc is another mode");
        // Invalid proposals are ignored.
        db.propose(&p, &opt, vec![[1.0, 5.0], [9.0, 5.0]]);
        assert_eq!(db.modes().len(), 2);
    }

    #[test]
    fn steps_converge_every_mode() {
        let p = disc();
        let opt = Simplifier::default();
        let mut db = ModeDatabase::new(&p);
        db.propose(
            &p,
            &opt,
            vec![[1.0, 5.0], [2.0, 9.0], [8.0, 9.0], [9.0, 5.0]],
        );
        db.propose(
            &p,
            &opt,
            vec![[1.0, 5.0], [2.0, 1.0], [8.0, 1.0], [9.0, 5.0]],
        );
        let mut rng = PlannerRng::seed_from_u64(3);
        let mut steps = 0;
        while db.step(&p, &opt, &mut rng) {
            steps += 1;
            assert!(steps < 1000, "no convergence");
        }
        assert!(db.all_converged());
        let shortest = 2.0 * (16.0f64 - 2.25).sqrt()
            + 1.5 * (std::f64::consts::PI - 2.0 * (1.5f64 / 4.0).acos());
        for m in db.modes() {
            assert!(m.cost < shortest * 1.01, "cost {} vs {shortest}", m.cost);
        }
    }

    #[test]
    fn rigid_bodies_are_compared_by_position_unless_asked_otherwise() {
        use crate::space::Se2;
        use crate::validity::AlwaysValid;
        /// Leaves paths as they are, so that only the equivalence test decides.
        struct Keep;
        impl PathOptimizer<Se2> for Keep {
            fn iterate(&self, _: &Problem<Se2>, path: &[[f64; 3]], _: u64) -> Path<Se2> {
                path.to_vec()
            }
        }
        let straight = vec![[1.0, 5.0, 0.0], [5.0, 5.0, 0.0], [9.0, 5.0, 0.0]];
        // The same positions, the body turned by 2 rad in the middle.
        let turned = vec![[1.0, 5.0, 0.0], [5.0, 5.0, 2.0], [9.0, 5.0, 0.0]];
        for (mode_distance, expected) in [(ModeDistance::Position, 1), (ModeDistance::State, 2)] {
            let params = PlannerParams {
                mode_distance,
                ..Default::default()
            };
            let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.5).unwrap();
            let p =
                Problem::new("free", se2, AlwaysValid, straight[0], straight[2], params).unwrap();
            let mut db = ModeDatabase::new(&p);
            db.propose(&p, &Keep, straight.clone());
            db.propose(&p, &Keep, turned.clone());
            assert_eq!(db.modes().len(), expected, "{mode_distance:?}");
            assert_eq!(db.modes()[0].path, straight, "the cheaper path stays");
        }
    }
}
