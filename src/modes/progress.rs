//! [`Progress`]: what a running estimation has done so far, for progress displays.

/// A snapshot of a running estimation, handed to the observer set with
/// [`Estimator::with_progress`](super::Estimator::with_progress) once per round of iterations.
///
/// ```
/// use pathmodes::modes::{Estimator, Progress};
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// use std::sync::Mutex;
/// let plane = Plane::new([[0.0, 1.0], [0.0, 1.0]]).unwrap();
/// let params = PlannerParams { max_failures: Some(50), ..Default::default() };
/// let p = Problem::new("free", plane, AlwaysValid, [0.1, 0.1], [0.9, 0.9], params).unwrap();
/// let last = Mutex::new(None::<Progress>);
/// let e = Estimator::new(&p).with_progress(|s| *last.lock().unwrap() = Some(*s)).run();
/// let last = last.into_inner().unwrap().unwrap();
/// assert_eq!(last.iterations, e.iterations); // called after every round of iterations
/// assert!(last.failures <= last.max_failures);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// Estimator iterations done.
    pub iterations: u64,
    /// Seconds since the run started.
    pub elapsed_s: f64,
    /// Roadmap vertices.
    pub vertices: usize,
    /// Roadmap edges.
    pub edges: usize,
    /// Consecutive roadmap samples that added nothing.
    pub failures: u64,
    /// M: the roadmap has converged when `failures` reaches it.
    pub max_failures: u64,
    /// Modes in the database.
    pub modes: usize,
    /// Of those, how many have converged.
    pub converged_modes: usize,
}

impl Progress {
    /// Whether the roadmap has converged (M consecutive failures).
    pub fn roadmap_converged(&self) -> bool {
        self.failures >= self.max_failures
    }
}
