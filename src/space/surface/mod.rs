//! Two-dimensional demo surfaces: the plane and the paper's four punctured surfaces.

mod area;
mod klein;
mod mobius;
mod plane;
mod sphere;
mod torus;

pub use area::{AreaSampler, Parametrization};
pub use klein::Klein;
pub use mobius::Mobius;
pub use plane::Plane;
pub use sphere::{Sphere, SpherePoint};
pub use torus::Torus;

use crate::error::{Error, Result};

/// A state on a two-dimensional surface: its two coordinates.
pub type Point2 = [f64; 2];

/// Parse two finite coordinates into a [`Point2`].
pub(crate) fn point2_from(kind: &str, coordinates: &[f64]) -> Result<Point2> {
    if coordinates.len() != 2 {
        return Err(Error::Dimension {
            what: "state".into(),
            space: kind.into(),
            expected: 2,
            got: coordinates.len(),
        });
    }
    if coordinates.iter().any(|c| !c.is_finite()) {
        return Err(Error::InvalidProblem {
            message: format!("{kind} state {coordinates:?} has a non-finite coordinate"),
        });
    }
    Ok([coordinates[0], coordinates[1]])
}

/// Wrap an angle into `[0, 2π)`.
pub(crate) fn wrap_two_pi(a: f64) -> f64 {
    let w = a.rem_euclid(std::f64::consts::TAU);
    if w >= std::f64::consts::TAU { 0.0 } else { w }
}
