//! Homotopy class labels where they can be computed exactly: the plane (H-signature),
//! the sphere (winding numbers round the holes), the torus, Möbius strip and Klein bottle
//! (reduced words of cut crossings); and a ground truth of taut paths on the plane to
//! check a run against.

mod classes;
mod cover;
mod h_signature;
mod holes;
mod label;
mod se2;
mod sphere;
mod surface_word;
mod taut;
mod verify;
mod word;

pub use classes::label_modes;
// The summary is a field of the result, defined beside it (below this module).
pub use crate::modes::Classes;
pub use cover::{Cover, Deck};
pub use h_signature::{h_signature, plane_word, polygon_interior_point};
pub use holes::{GRID, surface_holes};
pub use label::{Labeller, label, plane_class, plane_points};
pub use se2::se2_points;
pub use sphere::SphereCuts;
pub use surface_word::{CutSystem, deck_label};
pub use taut::{TautPath, taut_paths, taut_paths_near};
pub use verify::{LENGTH_TOLERANCE, ModeCheck, REQUIRED_RATIO, TruthPath, Verification, verify};
pub use word::Word;
