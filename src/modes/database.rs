//! [`ModeDatabase`]: stores candidate paths, optimizes them one iteration at a time and
//! merges equivalent ones.

use super::{Mode, hausdorff};
use crate::optimize::PathOptimizer;
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::RngExt;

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

impl<S: StateSpace> ModeDatabase<S> {
    /// An empty database for `problem` (paths are densified at ε / 5 for comparisons).
    pub fn new(problem: &Problem<S>) -> Self {
        Self {
            modes: Vec::new(),
            next_id: 0,
            step: problem.params.epsilon / 5.0,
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
        let mode = &self.modes[i];
        let seed = iteration_seed(problem.params.seed, mode.id, mode.iterations);
        let next = optimizer.iterate(problem, &mode.path, seed);
        let (p, eps_e, n_e) = (problem, problem.params.epsilon_e, problem.params.n_e);
        self.modes[i].update(p, next, self.step, eps_e, n_e);
        if let Some(j) = self.equivalent_to(problem, &self.modes[i], Some(i)) {
            self.merges += 1;
            let drop = if self.modes[i].cost < self.modes[j].cost {
                j
            } else {
                i
            };
            self.modes.remove(drop);
        }
        true
    }

    /// Index of the first stored mode (other than `skip`) closer than ε to `mode`.
    fn equivalent_to(
        &self,
        problem: &Problem<S>,
        mode: &Mode<S>,
        skip: Option<usize>,
    ) -> Option<usize> {
        let eps = problem.params.epsilon;
        let kind = problem.params.equivalence;
        self.modes.iter().enumerate().position(|(j, other)| {
            Some(j) != skip && hausdorff(&problem.space, &mode.dense, &other.dense, kind, eps) < eps
        })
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
