//! [`SpaceTable`]: the `[space]` table as written, every key optional; how problem files
//! and result files carry a [`SpaceSpec`].

use super::SpaceSpec;
use serde::{Deserialize, Serialize};

/// `[space]` as written: the kind and whichever shape parameters the file gives. A
/// [`SpaceSpec`] is read from it ([`SpaceSpec::from_table`]: which keys apply to the
/// kind, the defaults, the checks) and written back as one.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpaceTable {
    /// One of [`SPACE_KINDS`](super::SPACE_KINDS).
    pub kind: String,
    /// Plane and `se2`: `[[x_min, x_max], [y_min, y_max]]`; `se3`: also `[z_min, z_max]`.
    pub bounds: Option<Vec<[f64; 2]>>,
    /// `se2`: the height (z) of the plane the body moves in (default 0).
    pub height: Option<f64>,
    /// `se2`/`se3`: distance units per radian of rotation (default: the body's reach,
    /// the largest distance from its origin to a point of it).
    pub rotation_weight: Option<f64>,
    /// Sphere radius; Möbius strip centre-line radius.
    pub radius: Option<f64>,
    /// Torus: distance from the centre to the tube's centre line.
    pub major_radius: Option<f64>,
    /// Torus: tube radius.
    pub minor_radius: Option<f64>,
    /// Möbius strip: half its width (v ∈ [−w, w]).
    pub half_width: Option<f64>,
}

impl SpaceTable {
    /// The keys that are set, by name (to refuse those that do not apply to the kind).
    pub(crate) fn given(&self) -> [(&'static str, bool); 7] {
        [
            ("bounds", self.bounds.is_some()),
            ("radius", self.radius.is_some()),
            ("major_radius", self.major_radius.is_some()),
            ("minor_radius", self.minor_radius.is_some()),
            ("half_width", self.half_width.is_some()),
            ("height", self.height.is_some()),
            ("rotation_weight", self.rotation_weight.is_some()),
        ]
    }
}

impl TryFrom<SpaceTable> for SpaceSpec {
    type Error = crate::Error;

    fn try_from(table: SpaceTable) -> crate::Result<Self> {
        SpaceSpec::from_table(&table)
    }
}

impl From<SpaceSpec> for SpaceTable {
    fn from(spec: SpaceSpec) -> Self {
        spec.to_table()
    }
}
