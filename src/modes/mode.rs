//! One mode of the database: a path under optimization and its convergence bookkeeping.

use super::{densify, keypoint_tracks};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// A path in the mode database.
#[derive(Clone, Debug)]
pub struct Mode<S: StateSpace> {
    /// Stable identifier (order of insertion); seeds this mode's optimizer iterations.
    pub id: u64,
    /// The current path.
    pub path: Path<S>,
    /// Its cost (length).
    pub cost: f64,
    /// Optimizer iterations applied so far.
    pub iterations: u64,
    /// Consecutive iterations whose cost change was at most ε_E (of the cost where the
    /// run began, when ε_E is relative).
    pub stable: u32,
    /// Whether `stable` has reached N_E.
    pub converged: bool,
    /// Cost when the current run of stable iterations began.
    pub(crate) anchor_cost: f64,
    /// The path densified for Hausdorff tests.
    pub(crate) dense: Vec<S::State>,
    /// The keypoints of `dense`, one track per keypoint (spaces with keypoints only: for a
    /// rigid body its one position, for an arm its links), for position equivalence.
    pub(crate) dense_keypoints: Option<Vec<Vec<[f64; 3]>>>,
}

impl<S: StateSpace> Mode<S> {
    /// A fresh, unconverged mode.
    pub fn new(problem: &Problem<S>, id: u64, path: Path<S>, step: f64) -> Self {
        let cost = problem.path_cost(&path);
        let dense = densify(&problem.space, &path, step);
        let dense_keypoints = keypoint_tracks(&problem.space, &dense);
        Self {
            id,
            path,
            cost,
            iterations: 0,
            stable: 0,
            converged: false,
            anchor_cost: cost,
            dense,
            dense_keypoints,
        }
    }

    /// Whether an iteration that leaves the path at `cost` makes this mode converged
    /// (what [`update`](Self::update) would decide).
    pub(crate) fn would_converge(&self, problem: &Problem<S>, cost: f64) -> bool {
        self.stays_stable(problem, cost) && self.stable + 1 >= problem.params.n_e
    }

    /// Whether an iteration that leaves the path at `cost` continues the run of stable
    /// iterations: the cost is still within ε_E of where the run began (an optimizer that
    /// creeps by slightly less than ε_E per iteration is still moving; see
    /// [`Problem::cost_unchanged`]).
    fn stays_stable(&self, problem: &Problem<S>, cost: f64) -> bool {
        problem.cost_unchanged(self.anchor_cost, cost)
    }

    /// Replace the path after one optimizer iteration and update convergence.
    pub(crate) fn update(&mut self, problem: &Problem<S>, path: Path<S>, step: f64) {
        let cost = problem.path_cost(&path);
        if self.stays_stable(problem, cost) {
            self.stable += 1;
        } else {
            self.stable = 0;
            self.anchor_cost = cost;
        }
        self.iterations += 1;
        self.converged = self.stable >= problem.params.n_e;
        if path != self.path {
            self.dense = densify(&problem.space, &path, step);
            self.dense_keypoints = keypoint_tracks(&problem.space, &self.dense);
            self.path = path;
        }
        self.cost = cost;
    }
}
