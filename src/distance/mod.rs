//! Distances between paths: densifying a path, the Hausdorff distance and a Fréchet
//! bound, and the equivalence of two paths built on them. Below the estimator, the
//! optimizer and the homotopy checks, which all compare paths (`modes` re-exports it).

mod hausdorff;

pub use hausdorff::{Equivalence, densify, directed_hausdorff, frechet_upper_bound, hausdorff};
pub(crate) use hausdorff::{keypoint_tracks, point_hausdorff, positions, tracks_hausdorff};
