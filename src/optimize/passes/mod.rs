//! The [`Simplifier`](super::Simplifier)'s passes, one per file, in the spirit of OMPL's
//! `PathSimplifier`.
//!
//! Every pass edits a path in place and
//! - keeps its end points (the first and last state are never touched);
//! - motion-checks every segment it creates with [`Problem::check_motion`], in path order
//!   (as [`Problem::check_path`] does), so a valid path stays valid and no new segment
//!   crosses an obstacle (at the motion validator's resolution);
//! - never increases the path's cost: a move is kept only when it lowers the cost of the
//!   part of the path it changes by more than [`MIN_GAIN`] (relative), so that no work is
//!   spent on, and no churn caused by, moves that gain only rounding noise; the one
//!   cost-neutral edit, splitting a segment, is allowed a relative slack of [`ROUNDING`].
//!
//! Each pass is a function of the path and its numbers (for compositions of one's own and
//! tests) and a struct of its options implementing [`Pass`](super::Pass), which is how
//! the [`Simplifier`](super::Simplifier) runs it, in the order of [`Pipeline`].
//! Each pass returns how many edits it made. Passes that cut an existing segment
//! ([`subdivide`], [`shortcut`], [`cut_corners`]) cut it at one of the states the motion
//! validator checks on it, so that its pieces are checked where it was: a segment valid
//! at its check states may clip an obstacle between them, and re-checking its pieces at
//! shifted states would otherwise often fail and freeze it in place.
//!
//! Note that a valid straight shortcut may pass an obstacle on its other side: like
//! OMPL's, these passes keep the path collision-free but do not promise to keep its
//! homotopy class.
//!
//! | pass | options | what it does |
//! |---|---|---|
//! | [`untwist`] | [`Untwist`] | pose spaces: re-interpolates the orientation along pieces, positions kept |
//! | [`collapse`] | [`Collapse`] | cuts out loops between close vertices |
//! | [`reduce`] | [`Reduce`] | drops redundant vertices: bisection, then a greedy string-pulling sweep |
//! | [`subdivide`] | [`Subdivide`] | splits long segments (bounded vertex count) |
//! | [`shortcut`] | [`Shortcut`] | random shortcuts between points inside segments (OMPL's `shortcutPath`) |
//! | [`cut_corners`] | [`CutCorners`] | deterministic partial shortcuts around each bend |
//! | [`smooth`] | [`Smooth`] | moves vertices toward the midpoint of their neighbours |
//! | [`perturb`] | [`Perturb`] | random local moves of single vertices, shrinking radius |
//!
//! [`Problem::check_motion`]: crate::problem::Problem::check_motion
//! [`Problem::check_path`]: crate::problem::Problem::check_path

// The simplifier's passes in the order one iteration runs them (see `Simplifier`). A new
// pass is a file here with a `Pass` struct and one line in this list.
crate::optimize::pipeline::pipeline! {
    mod untwist: Untwist,
    mod collapse: Collapse,
    mod reduce: Reduce,
    mod subdivide: Subdivide,
    mod shortcut: Shortcut,
    mod cut: CutCorners,
    mod smooth: Smooth,
    mod perturb: Perturb,
    /// Run again last, to drop the vertices the passes before it made redundant.
    final_reduce: Reduce,
}

mod edit;
#[cfg(test)]
pub(crate) mod fixtures;

pub use edit::{MIN_GAIN, ROUNDING, within_deviation};
pub(crate) use edit::{Stuck, cumulative, improves, not_costlier, on_check_grid};
