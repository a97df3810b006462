//! The [`PathOptimizer`] trait.

use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// A single-mode path optimizer, applied one iteration at a time by the mode database.
///
/// Contract (the paper's assumptions, which the mode database relies on):
/// - deterministic: the same `path` and `seed` give the same result;
/// - never increases the path's cost;
/// - never returns an invalid path (it returns its input when it finds nothing better);
/// - keeps the end points.
pub trait PathOptimizer<S: StateSpace>: Send + Sync {
    /// One iteration on `path`; `seed` drives any randomness (the database derives it
    /// from the mode's id and iteration count).
    fn iterate(&self, problem: &Problem<S>, path: &[S::State], seed: u64) -> Path<S>;

    /// The stronger local check the database runs when `path`'s mode is about to count
    /// as converged: a cheaper valid path near it, if the optimizer can find one, else
    /// `None` (the default: iterations alone decide). The same contract as `iterate`;
    /// the database keeps the mode open when the gain is more than ε_E.
    fn polish(&self, problem: &Problem<S>, path: &[S::State]) -> Option<Path<S>> {
        let _ = (problem, path);
        None
    }
}
