//! [`StopCondition`]: when the estimator ends a run, as small conditions that combine, in
//! the manner of OMPL's `PlannerTerminationCondition` (time, iteration count, interrupt
//! flag, solution found; `or` / `and`).
//!
//! Unlike OMPL's (which answer yes or no), a condition answers with the
//! [`Termination`] it stands for, so that a run's record says which one fired.
//!
//! ```
//! use pathmodes::modes::{Converged, IterationLimit, RunStatus, StopCondition, TimeLimit};
//! use pathmodes::Termination;
//! let stop = Converged.or(IterationLimit(100)).or(TimeLimit(60.0));
//! let mut run = RunStatus::new(std::time::Instant::now());
//! assert_eq!(stop.check(&run), None);
//! run.iterations = 100;
//! assert_eq!(stop.check(&run), Some(Termination::Iterations));
//! // The left one's reason wins when both fire.
//! run.converged = true;
//! assert_eq!(stop.check(&run), Some(Termination::Converged));
//! ```

use super::Termination;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// What a [`StopCondition`] sees of a run when it is asked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunStatus {
    /// When the run started (time limits count from here).
    pub started: Instant,
    /// Iterations done so far.
    pub iterations: u64,
    /// Whether the run has converged: the roadmap failed M times in a row and every mode
    /// converged. The estimator knows it at one point of its loop (after the sweeps,
    /// before the next round) and says `false` everywhere else.
    pub converged: bool,
}

impl RunStatus {
    /// A run that started at `started`: no iterations yet, not converged.
    pub fn new(started: Instant) -> Self {
        Self {
            started,
            iterations: 0,
            converged: false,
        }
    }
}

/// A condition under which a run stops; the estimator asks it before every round, between
/// the batches of its sweeps and before every roadmap sample, and returns what it has
/// found when it fires (the estimator is anytime).
///
/// A closure is one through [`StopFn`], and `None` (of an `Option<C>`) is the condition
/// that never fires; [`or`](Self::or) and
/// [`and`](Self::and) combine them. (Call them on a condition, not on an `Option`, whose
/// own `or` / `and` would be taken: `Converged.or(maybe_limit)`.)
pub trait StopCondition: Send + Sync {
    /// Why the run should stop now, or `None` to go on.
    fn check(&self, run: &RunStatus) -> Option<Termination>;

    /// Stop when `self` or `other` says so; `self` is asked first, and its reason is the
    /// one given when both fire.
    fn or<C: StopCondition>(self, other: C) -> Or<Self, C>
    where
        Self: Sized,
    {
        Or(self, other)
    }

    /// Stop only when `self` and `other` both say so, for `self`'s reason.
    fn and<C: StopCondition>(self, other: C) -> And<Self, C>
    where
        Self: Sized,
    {
        And(self, other)
    }
}

/// Fires when the run has converged ([`RunStatus::converged`]): [`Termination::Converged`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Converged;

impl StopCondition for Converged {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        run.converged.then_some(Termination::Converged)
    }
}

/// Fires once the run has done this many iterations: [`Termination::Iterations`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IterationLimit(pub u64);

impl StopCondition for IterationLimit {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        (run.iterations >= self.0).then_some(Termination::Iterations)
    }
}

/// Fires once this many seconds of wall-clock time have passed since the run started:
/// [`Termination::TimeLimit`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeLimit(pub f64);

impl StopCondition for TimeLimit {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        // Reading the clock costs ~20 ns; asking every sample is fine.
        (run.started.elapsed().as_secs_f64() >= self.0).then_some(Termination::TimeLimit)
    }
}

/// Fires as soon as the flag is raised (e.g. by a Ctrl-C handler or another thread):
/// [`Termination::Interrupted`].
#[derive(Clone, Debug)]
pub struct Interrupt(pub Arc<AtomicBool>);

impl StopCondition for Interrupt {
    fn check(&self, _run: &RunStatus) -> Option<Termination> {
        self.0
            .load(Ordering::Relaxed)
            .then_some(Termination::Interrupted)
    }
}

/// Either of two conditions ([`StopCondition::or`]).
#[derive(Clone, Copy, Debug)]
pub struct Or<A, B>(pub A, pub B);

impl<A: StopCondition, B: StopCondition> StopCondition for Or<A, B> {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        self.0.check(run).or_else(|| self.1.check(run))
    }
}

/// Both of two conditions ([`StopCondition::and`]).
#[derive(Clone, Copy, Debug)]
pub struct And<A, B>(pub A, pub B);

impl<A: StopCondition, B: StopCondition> StopCondition for And<A, B> {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        let reason = self.0.check(run)?;
        self.1.check(run).map(|_| reason)
    }
}

impl<C: StopCondition> StopCondition for Option<C> {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        self.as_ref().and_then(|c| c.check(run))
    }
}

impl<C: StopCondition + ?Sized> StopCondition for Box<C> {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        (**self).check(run)
    }
}

impl<C: StopCondition + ?Sized> StopCondition for &C {
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        (**self).check(run)
    }
}

/// A closure as a condition (OMPL's `PlannerTerminationCondition` of a function).
///
/// ```
/// use pathmodes::modes::{RunStatus, StopCondition, StopFn};
/// use pathmodes::Termination;
/// let ten = StopFn(|run: &RunStatus| (run.iterations >= 10).then_some(Termination::Iterations));
/// let mut run = RunStatus::new(std::time::Instant::now());
/// run.iterations = 12;
/// assert_eq!(ten.check(&run), Some(Termination::Iterations));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct StopFn<F>(pub F);

impl<F> StopCondition for StopFn<F>
where
    F: Fn(&RunStatus) -> Option<Termination> + Send + Sync,
{
    fn check(&self, run: &RunStatus) -> Option<Termination> {
        (self.0)(run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status(iterations: u64, converged: bool) -> RunStatus {
        RunStatus {
            iterations,
            converged,
            ..RunStatus::new(Instant::now())
        }
    }

    #[test]
    fn each_condition_fires_for_its_own_reason() {
        assert_eq!(Converged.check(&status(0, false)), None);
        assert_eq!(
            Converged.check(&status(0, true)),
            Some(Termination::Converged)
        );
        assert_eq!(IterationLimit(5).check(&status(4, false)), None);
        assert_eq!(
            IterationLimit(5).check(&status(5, false)),
            Some(Termination::Iterations)
        );
        assert_eq!(TimeLimit(3600.0).check(&status(0, false)), None);
        assert_eq!(
            TimeLimit(0.0).check(&status(0, false)),
            Some(Termination::TimeLimit)
        );
        let flag = Arc::new(AtomicBool::new(false));
        let interrupt = Interrupt(flag.clone());
        assert_eq!(interrupt.check(&status(0, false)), None);
        flag.store(true, Ordering::Relaxed);
        assert_eq!(
            interrupt.check(&status(0, false)),
            Some(Termination::Interrupted)
        );
    }

    #[test]
    fn or_asks_the_left_first_and_and_needs_both() {
        let either = IterationLimit(1).or(Converged);
        assert_eq!(either.check(&status(0, false)), None);
        assert_eq!(either.check(&status(0, true)), Some(Termination::Converged));
        assert_eq!(
            either.check(&status(1, true)),
            Some(Termination::Iterations)
        );
        let both = Converged.and(IterationLimit(10));
        assert_eq!(both.check(&status(3, true)), None);
        assert_eq!(both.check(&status(10, false)), None);
        assert_eq!(both.check(&status(10, true)), Some(Termination::Converged));
    }

    #[test]
    fn none_never_fires_and_closures_are_conditions() {
        let never: Option<IterationLimit> = None;
        assert_eq!(never.check(&status(u64::MAX, true)), None);
        let odd =
            StopFn(|run: &RunStatus| (run.iterations % 2 == 1).then_some(Termination::Iterations));
        let stop = Converged.or(never).or(odd);
        assert_eq!(stop.check(&status(2, false)), None);
        assert_eq!(stop.check(&status(3, false)), Some(Termination::Iterations));
        let boxed: Box<dyn StopCondition> = Box::new(stop);
        assert_eq!(boxed.check(&status(0, true)), Some(Termination::Converged));
    }
}
