//! [`SpaceSpec`]: which space a problem is in, with its shape parameters — the one place
//! a space is made from a description ([`SpaceSpec::from_table`] reads and checks one,
//! each kind's `build` makes its space).

use super::SpaceTable;
use super::space_kinds::{
    MobiusSpec, PlaneSpec, Se2Spec, Se3Spec, SphereSpec, TorusSpec, bounds_of, positive,
};
use crate::error::{Error, Result, invalid};
use crate::space::surface::Parametrization;
use crate::space::{Klein, Mobius, Sphere, Torus};
use serde::{Deserialize, Serialize};

/// The space kinds a problem file can name.
pub const SPACE_KINDS: &str = "plane, sphere, torus, mobius, klein, se2, se3, arm";

/// `[space]`, typed: one variant per kind, its parameters checked and defaults filled
/// in. Problem and result files carry it as a [`SpaceTable`] (`kind = "…"` and the
/// kind's keys), so the files keep their format.
///
/// ```
/// use pathmodes::spec::{SpaceSpec, SpaceTable};
/// let table = SpaceTable { kind: "torus".into(), ..Default::default() };
/// let spec = SpaceSpec::from_table(&table).unwrap();
/// assert_eq!(spec.kind(), "torus");
/// let SpaceSpec::Torus(torus) = &spec else { panic!() };
/// assert_eq!((torus.major_radius, torus.minor_radius), (1.0, 0.6));
/// let bad = SpaceTable { kind: "plane".into(), radius: Some(2.0), ..Default::default() };
/// let err = SpaceSpec::from_table(&bad).unwrap_err().to_string();
/// assert!(err.contains("space.radius does not apply to a plane space"), "{err}");
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SpaceTable", into = "SpaceTable")]
pub enum SpaceSpec {
    /// `plane`: a rectangle.
    Plane(PlaneSpec),
    /// `sphere`.
    Sphere(SphereSpec),
    /// `torus`.
    Torus(TorusSpec),
    /// `mobius`: the Möbius strip.
    Mobius(MobiusSpec),
    /// `klein`: the Klein bottle (no parameters).
    Klein,
    /// `se2`: a rigid body in the plane.
    Se2(Se2Spec),
    /// `se3`: a rigid body in space.
    Se3(Se3Spec),
    /// `arm`: the joint space of a URDF arm's planning group (described by `[robot]`).
    Arm,
}

/// One of the four punctured surfaces, built from its [`SpaceSpec`].
pub enum Surface {
    /// The sphere.
    Sphere(Sphere),
    /// The torus.
    Torus(Torus),
    /// The Möbius strip.
    Mobius(Mobius),
    /// The Klein bottle.
    Klein(Klein),
}

impl Surface {
    /// The surface as a map from its parameter domain into 3-D.
    pub fn parametrization(&self) -> &dyn Parametrization {
        match self {
            Surface::Sphere(s) => s,
            Surface::Torus(s) => s,
            Surface::Mobius(s) => s,
            Surface::Klein(s) => s,
        }
    }
}

impl SpaceSpec {
    /// The kind a `[space]` table names (one of [`SPACE_KINDS`]), its keys checked: a
    /// key of another kind is refused. The readers check this before the robot, whose
    /// keys depend on the kind, and [`from_table`](Self::from_table) the numbers after.
    pub fn kind_of(table: &SpaceTable) -> Result<&'static str> {
        let kind = table.kind.as_str();
        let (name, allowed): (&'static str, &[&str]) = match kind {
            "plane" => ("plane", &["bounds"]),
            "sphere" => ("sphere", &["radius"]),
            "torus" => ("torus", &["major_radius", "minor_radius"]),
            "mobius" => ("mobius", &["radius", "half_width"]),
            "klein" => ("klein", &[]),
            "se2" => ("se2", &["bounds", "height", "rotation_weight"]),
            "se3" => ("se3", &["bounds", "rotation_weight"]),
            "arm" => ("arm", &[]),
            _ => {
                return Err(Error::UnknownSpace {
                    kind: kind.into(),
                    known: SPACE_KINDS.into(),
                });
            }
        };
        for (key, present) in table.given() {
            if present && !allowed.contains(&key) {
                return Err(invalid(format!(
                    "space.{key} does not apply to a {kind} space (it takes: {})",
                    if allowed.is_empty() {
                        "nothing".to_string()
                    } else {
                        allowed.join(", ")
                    }
                )));
            }
        }
        Ok(name)
    }

    /// The spec of a `[space]` table: the kind known, only its keys given, the numbers
    /// sensible, the defaults filled in (sphere radius 1; torus 1 and 0.6; Möbius strip 1
    /// and 0.5; `se2` height 0).
    pub fn from_table(table: &SpaceTable) -> Result<Self> {
        let kind = Self::kind_of(table)?;
        Ok(match kind {
            "plane" => {
                let b = bounds_of(kind, table.bounds.as_deref(), 2)?;
                SpaceSpec::Plane(PlaneSpec {
                    bounds: [b[0], b[1]],
                })
            }
            "sphere" => SpaceSpec::Sphere(SphereSpec {
                radius: positive("space.radius", table.radius.unwrap_or(1.0))?,
            }),
            "torus" => {
                let major = positive("space.major_radius", table.major_radius.unwrap_or(1.0))?;
                let minor = positive("space.minor_radius", table.minor_radius.unwrap_or(0.6))?;
                if minor >= major {
                    return Err(invalid(format!(
                        "torus needs minor_radius < major_radius, got {minor} ≥ {major}"
                    )));
                }
                SpaceSpec::Torus(TorusSpec {
                    major_radius: major,
                    minor_radius: minor,
                })
            }
            "mobius" => {
                let radius = positive("space.radius", table.radius.unwrap_or(1.0))?;
                let w = positive("space.half_width", table.half_width.unwrap_or(0.5))?;
                if w >= radius {
                    return Err(invalid(format!(
                        "Möbius strip needs half_width < radius, got {w} ≥ {radius}"
                    )));
                }
                SpaceSpec::Mobius(MobiusSpec {
                    radius,
                    half_width: w,
                })
            }
            "klein" => SpaceSpec::Klein,
            "se2" => {
                let b = bounds_of(kind, table.bounds.as_deref(), 2)?;
                SpaceSpec::Se2(Se2Spec {
                    bounds: [b[0], b[1]],
                    height: table.height.unwrap_or(0.0),
                    rotation_weight: table.rotation_weight,
                })
            }
            "se3" => {
                let b = bounds_of(kind, table.bounds.as_deref(), 3)?;
                SpaceSpec::Se3(Se3Spec {
                    bounds: [b[0], b[1], b[2]],
                    rotation_weight: table.rotation_weight,
                })
            }
            _ => SpaceSpec::Arm,
        })
    }

    /// The table this spec is written as (every default spelt out).
    pub fn to_table(&self) -> SpaceTable {
        let kind = self.kind().to_string();
        match self {
            SpaceSpec::Plane(p) => SpaceTable {
                kind,
                bounds: Some(p.bounds.to_vec()),
                ..Default::default()
            },
            SpaceSpec::Sphere(s) => SpaceTable {
                kind,
                radius: Some(s.radius),
                ..Default::default()
            },
            SpaceSpec::Torus(t) => SpaceTable {
                kind,
                major_radius: Some(t.major_radius),
                minor_radius: Some(t.minor_radius),
                ..Default::default()
            },
            SpaceSpec::Mobius(m) => SpaceTable {
                kind,
                radius: Some(m.radius),
                half_width: Some(m.half_width),
                ..Default::default()
            },
            SpaceSpec::Se2(s) => SpaceTable {
                kind,
                bounds: Some(s.bounds.to_vec()),
                height: Some(s.height),
                rotation_weight: s.rotation_weight,
                ..Default::default()
            },
            SpaceSpec::Se3(s) => SpaceTable {
                kind,
                bounds: Some(s.bounds.to_vec()),
                rotation_weight: s.rotation_weight,
                ..Default::default()
            },
            SpaceSpec::Klein | SpaceSpec::Arm => SpaceTable {
                kind,
                ..Default::default()
            },
        }
    }

    /// The kind's name, as problem files write it (one of [`SPACE_KINDS`]).
    pub fn kind(&self) -> &'static str {
        match self {
            SpaceSpec::Plane(_) => "plane",
            SpaceSpec::Sphere(_) => "sphere",
            SpaceSpec::Torus(_) => "torus",
            SpaceSpec::Mobius(_) => "mobius",
            SpaceSpec::Klein => "klein",
            SpaceSpec::Se2(_) => "se2",
            SpaceSpec::Se3(_) => "se3",
            SpaceSpec::Arm => "arm",
        }
    }

    /// The bounds of the plane, `se2` (two axes) and `se3` (three).
    pub fn bounds(&self) -> Option<&[[f64; 2]]> {
        match self {
            SpaceSpec::Plane(p) => Some(&p.bounds),
            SpaceSpec::Se2(s) => Some(&s.bounds),
            SpaceSpec::Se3(s) => Some(&s.bounds),
            _ => None,
        }
    }

    /// The height (z) of the plane an `se2` body moves in.
    pub fn height(&self) -> Option<f64> {
        match self {
            SpaceSpec::Se2(s) => Some(s.height),
            _ => None,
        }
    }

    /// The surface this spec describes; `None` for spaces that are not one of the four
    /// punctured surfaces.
    pub fn surface(&self) -> Result<Option<Surface>> {
        Ok(Some(match self {
            SpaceSpec::Sphere(s) => Surface::Sphere(s.build()?),
            SpaceSpec::Torus(t) => Surface::Torus(t.build()?),
            SpaceSpec::Mobius(m) => Surface::Mobius(m.build()?),
            SpaceSpec::Klein => Surface::Klein(Klein::new()),
            _ => return Ok(None),
        }))
    }
}
