//! The parameters of each kind of [`SpaceSpec`](super::SpaceSpec), checked and with
//! defaults filled in, and each kind's `build`: the space it describes.

use crate::error::{Result, invalid};
use crate::space::{Mobius, Plane, Se2, Se3, Sphere, Torus};
use serde::{Deserialize, Serialize};

/// `kind = "plane"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlaneSpec {
    /// `[[x_min, x_max], [y_min, y_max]]`.
    pub bounds: [[f64; 2]; 2],
}

impl PlaneSpec {
    /// The plane (its bounds checked: finite, min < max).
    pub fn build(&self) -> Result<Plane> {
        Plane::new(self.bounds)
    }
}

/// `kind = "sphere"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphereSpec {
    /// The radius (default 1).
    pub radius: f64,
}

impl SphereSpec {
    /// The sphere.
    pub fn build(&self) -> Result<Sphere> {
        Sphere::new(self.radius)
    }
}

/// `kind = "torus"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TorusSpec {
    /// Distance from the centre to the tube's centre line (default 1).
    pub major_radius: f64,
    /// The tube's radius (default 0.6).
    pub minor_radius: f64,
}

impl TorusSpec {
    /// The torus.
    pub fn build(&self) -> Result<Torus> {
        Torus::new(self.major_radius, self.minor_radius)
    }
}

/// `kind = "mobius"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MobiusSpec {
    /// The centre line's radius (default 1).
    pub radius: f64,
    /// Half the strip's width (default 0.5).
    pub half_width: f64,
}

impl MobiusSpec {
    /// The Möbius strip.
    pub fn build(&self) -> Result<Mobius> {
        Mobius::new(self.radius, self.half_width)
    }
}

/// `kind = "se2"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Se2Spec {
    /// `[[x_min, x_max], [y_min, y_max]]`.
    pub bounds: [[f64; 2]; 2],
    /// The height (z) of the plane the body moves in (default 0).
    pub height: f64,
    /// Distance units per radian (default: the body's reach).
    pub rotation_weight: Option<f64>,
}

impl Se2Spec {
    /// The space of a body whose reach (largest distance from its origin to a point of
    /// it) is `reach`: the rotation weight when the file gives none.
    pub fn build(&self, reach: f64) -> Result<Se2> {
        Se2::new(
            self.bounds,
            self.height,
            self.rotation_weight.unwrap_or(reach),
        )
    }
}

/// `kind = "se3"`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Se3Spec {
    /// `[[x_min, x_max], [y_min, y_max], [z_min, z_max]]`.
    pub bounds: [[f64; 2]; 3],
    /// Distance units per radian (default: the body's reach).
    pub rotation_weight: Option<f64>,
}

impl Se3Spec {
    /// The space of a body of reach `reach` (see [`Se2Spec::build`]).
    pub fn build(&self, reach: f64) -> Result<Se3> {
        Se3::new(self.bounds, self.rotation_weight.unwrap_or(reach))
    }
}

/// `v` if it is a positive finite number, else an error naming `name`.
pub(crate) fn positive(name: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(invalid(format!(
            "{name} must be a positive finite number, got {v}"
        )))
    }
}

/// The `space.bounds` of a `kind` space with `axes` axes.
pub(crate) fn bounds_of(
    kind: &str,
    bounds: Option<&[[f64; 2]]>,
    axes: usize,
) -> Result<Vec<[f64; 2]>> {
    let example = if axes == 2 {
        "[[x_min, x_max], [y_min, y_max]]"
    } else {
        "[[x_min, x_max], [y_min, y_max], [z_min, z_max]]"
    };
    match bounds {
        None => Err(invalid(format!(
            "a {kind} space needs space.bounds = {example}"
        ))),
        Some(b) if b.len() != axes => Err(invalid(format!(
            "space.bounds of a {kind} space has {} axes, need {axes}: {example}",
            b.len()
        ))),
        Some(b) => Ok(b.to_vec()),
    }
}
