//! The mode database, path equivalence, and the estimator loop with its stop conditions.

mod certify;
mod classes;
mod compress;
mod database;
mod deformation;
mod estimator;
mod mode;
mod mode_set;
mod path_check;
mod progress;
mod recorded_path;
mod stop;
mod synthetic;
mod termination;

pub use crate::distance::{
    Equivalence, densify, directed_hausdorff, frechet_upper_bound, hausdorff,
};
pub(crate) use crate::distance::{keypoint_tracks, tracks_hausdorff};
pub use certify::{CollisionCheck, certify_modes, first_collision, repair};
pub use classes::Classes;
pub use compress::{CompressOptions, Compression, InvalidPath, compress};
pub use database::{ModeDatabase, Optimized, same_mode};
pub use deformation::deforms_into;
pub use estimator::Estimator;
pub use mode::Mode;
pub use mode_set::{Estimate, ModeKeypoints, ModeRecord, ModeSet};
pub use path_check::check_recorded_path;
pub use progress::Progress;
pub use recorded_path::RecordedPath;
pub use stop::{
    And, Converged, Interrupt, IterationLimit, Or, RunStatus, StopCondition, StopFn, TimeLimit,
};
pub use synthetic::{PerturbOptions, perturbed_paths};
pub use termination::Termination;
