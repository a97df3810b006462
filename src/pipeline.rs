//! One run of a problem, from parameters to the result as written: [`AnyProblem::run`]
//! with its [`RunOptions`]. The command line's `run` (and its demo), the Python API and
//! the benchmark commands all run problems through it, so that every result carries its
//! scene, the parameters it ran with, class labels and (for arms) joint names.

use crate::error::Result;
use crate::io::AnyProblem;
use crate::modes::{Estimator, ModeSet, Progress};
use crate::problem::{PlannerParams, Problem};
use crate::space::StateSpace;
use crate::spec::Scene;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

mod stages;
pub use stages::RoadmapTrial;

/// How to run a problem.
///
/// ```
/// use pathmodes::io::parse_problem;
/// use pathmodes::pipeline::RunOptions;
/// let text = r#"
/// name = "one-disc"
/// [space]
/// kind = "plane"
/// bounds = [[0.0, 10.0], [0.0, 10.0]]
/// [[obstacles]]
/// circle = { center = [5.0, 5.0], radius = 1.0 }
/// [query]
/// start = [0.5, 5.0]
/// goal = [9.5, 5.0]
/// [planner]
/// max_failures = 200
/// "#;
/// let loaded = parse_problem(text, "one-disc.toml".as_ref()).unwrap();
/// let mut params = loaded.problem.params().clone();
/// params.seed = 7;
/// let options = RunOptions {
///     params: Some(params),
///     scene: Some(loaded.scene.clone()),
///     ..Default::default()
/// };
/// let set = loaded.problem.run(&options).unwrap();
/// assert_eq!(set.seed, 7);
/// // The result records the parameters it ran with, not the file's, with ε resolved
/// // (2 % of the plane's diagonal) and ε_E relative (0.1 % of a mode's cost).
/// let recorded = set.scene.unwrap().params;
/// assert_eq!(recorded.seed, 7);
/// assert!((recorded.epsilon.unwrap() - 0.02 * 200f64.sqrt()).abs() < 1e-12);
/// assert_eq!((recorded.epsilon_e, recorded.epsilon_e_fraction), (None, Some(1e-3)));
/// assert!(set.modes.iter().all(|m| m.class.is_some()));
/// ```
#[derive(Default)]
pub struct RunOptions<'a> {
    /// The parameters to run with (checked first); the problem's own when `None`.
    pub params: Option<PlannerParams>,
    /// What the problem looks like: the result carries it, with its `params` those of
    /// the run, and its modes are labelled from it.
    pub scene: Option<Scene>,
    /// Stop (and return what was found) when this becomes true.
    pub interrupt: Option<Arc<AtomicBool>>,
    /// Called once per round of the estimator (see [`Estimator::with_progress`]).
    pub progress: Option<&'a (dyn Fn(&Progress) + Send + Sync)>,
}

impl AnyProblem {
    /// Run the estimator as `options` say and return the result: the modes, the scene
    /// (with the parameters used), class labels and, for arms, joint names.
    pub fn run(&self, options: &RunOptions) -> Result<ModeSet> {
        let params = options.params.as_ref().unwrap_or(self.params());
        params.validate()?;
        // The result records ε and ε_E as resolved on this space (ε absolute).
        let (mut set, resolved) = crate::with_problem!(self, p => {
            if p.params == *params {
                (estimate(p, options), p.resolved_params())
            } else {
                let mut p = p.clone();
                p.params = params.clone();
                (estimate(&p, options), p.resolved_params())
            }
        });
        set.scene = options.scene.clone().map(|mut scene| {
            scene.params = resolved;
            scene
        });
        set.joint_names = self.joint_names();
        crate::homotopy::label_modes(&mut set);
        Ok(set)
    }
}

fn estimate<S: StateSpace>(problem: &Problem<S>, options: &RunOptions) -> ModeSet {
    let mut estimator = Estimator::new(problem);
    if let Some(flag) = &options.interrupt {
        estimator = estimator.with_interrupt(Arc::clone(flag));
    }
    if let Some(observe) = options.progress {
        estimator = estimator.with_progress(observe);
    }
    estimator.run().to_mode_set(problem)
}
