#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

pub mod collision;
mod distance;
pub mod error;
pub mod homotopy;
pub mod io;
pub mod modes;
pub mod nearest;
pub mod optimize;
pub mod pipeline;
pub mod planners;
pub mod problem;
pub mod render;
pub mod roadmap;
pub mod robot;
pub mod space;
pub mod spec;
pub mod validity;

pub use error::{Error, Result};
pub use modes::{Estimator, ModeSet, Termination};
pub use pipeline::RunOptions;
pub use problem::{PlannerParams, Problem};

/// The traits a user needs in scope.
pub mod prelude {
    pub use crate::modes::StopCondition;
    pub use crate::optimize::PathOptimizer;
    pub use crate::space::{Measure, StateSpace};
    pub use crate::validity::StateValidity;
}
