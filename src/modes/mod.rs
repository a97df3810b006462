//! The mode database, path equivalence, and the estimator loop.

mod database;
mod estimator;
mod hausdorff;
mod mode;
mod mode_set;
mod progress;
mod termination;

pub use database::ModeDatabase;
pub use estimator::Estimator;
pub use hausdorff::{Equivalence, densify, directed_hausdorff, frechet_upper_bound, hausdorff};
pub(crate) use hausdorff::{point_hausdorff, positions};
pub use mode::Mode;
pub use mode_set::{Estimate, ModeRecord, ModeSet};
pub use progress::Progress;
pub use termination::Termination;
