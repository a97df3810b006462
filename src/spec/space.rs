//! [`SpaceSpec`]: which space a problem is in, with its shape parameters — the one place
//! a space is made from a description ([`SpaceSpec::from_table`] reads and checks one,
//! each kind's [`build`](super::SpaceKind::build) makes its problem). The enum and its
//! dispatch are generated from the registry of kinds (`spec/kinds`).

use super::kinds;
use super::{RobotRule, SpaceKind, SpaceTable};
use crate::error::{Error, Result, invalid};
use crate::space::surface::Parametrization;
use crate::space::{Klein, Mobius, Sphere, Torus};
use serde::{Deserialize, Serialize};

/// One space kind as the readers check a `[space]` table against it: a line of
/// [`SpaceSpec::KINDS`].
///
/// ```
/// use pathmodes::spec::{RobotRule, SpaceSpec};
/// let se2 = SpaceSpec::KINDS.iter().find(|k| k.name == "se2").unwrap();
/// assert_eq!(se2.keys, ["bounds", "height", "rotation_weight"]);
/// assert_eq!(se2.robot, RobotRule::Shapes);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KindInfo {
    /// The kind's name, as problem files write it.
    pub name: &'static str,
    /// The `[space]` keys it takes besides `kind`.
    pub keys: &'static [&'static str],
    /// The robot it takes.
    pub robot: RobotRule,
}

/// `"a, b, c"` of the names `"a"`, `"b"`, `"c"`.
macro_rules! join_names {
    ($first:literal $(, $rest:literal)*) => {
        concat!($first $(, ", ", $rest)*)
    };
}

/// [`SpaceSpec`], [`SPACE_KINDS`] and the dispatch to each kind's [`SpaceKind`]
/// implementation, from the registry's list of kinds.
macro_rules! space_spec {
    ([] $($variant:ident($module:ident::$space:ident) = $name:literal),* $(,)?) => {
        /// The space kinds a problem file can name.
        pub const SPACE_KINDS: &str = join_names!($($name),*);

        /// `[space]`, typed: one variant per kind, its parameters checked and defaults
        /// filled in. Problem and result files carry it as a [`SpaceTable`] (`kind = "…"`
        /// and the kind's keys), so the files keep their format.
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
            $(
                #[doc = concat!("`kind = \"", $name, "\"`.")]
                $variant(<kinds::$module::$space as SpaceKind>::Spec),
            )*
        }

        impl SpaceSpec {
            /// The kinds, in the order of [`SPACE_KINDS`]: each one's name, keys and robot.
            pub const KINDS: &'static [KindInfo] = &[$(KindInfo {
                name: $name,
                keys: <kinds::$module::$space as SpaceKind>::KEYS,
                robot: <kinds::$module::$space as SpaceKind>::ROBOT,
            }),*];

            /// The spec of a table naming `kind`, its keys checked.
            fn read(kind: &str, table: &SpaceTable) -> Result<Self> {
                match kind {
                    $($name => <kinds::$module::$space as SpaceKind>::read(table)
                        .map(SpaceSpec::$variant),)*
                    _ => Err(unknown_kind(kind)),
                }
            }

            /// The kind's name, as problem files write it (one of [`SPACE_KINDS`]).
            pub fn kind(&self) -> &'static str {
                match self {
                    $(SpaceSpec::$variant(_) => $name,)*
                }
            }

            /// The robot the kind takes.
            pub fn robot(&self) -> RobotRule {
                match self {
                    $(SpaceSpec::$variant(_) => <kinds::$module::$space as SpaceKind>::ROBOT,)*
                }
            }

            /// The table this spec is written as (every default spelt out).
            pub fn to_table(&self) -> SpaceTable {
                let keys = match self {
                    $(SpaceSpec::$variant(s) => <kinds::$module::$space as SpaceKind>::write(s),)*
                };
                SpaceTable {
                    kind: self.kind().to_string(),
                    ..keys
                }
            }

            /// The bounds of the kinds that have them (the plane and `se2`: two axes;
            /// `se3`: three).
            pub fn bounds(&self) -> Option<&[[f64; 2]]> {
                match self {
                    $(SpaceSpec::$variant(s) => <kinds::$module::$space as SpaceKind>::bounds(s),)*
                }
            }

            /// The height (z) of the plane an `se2` body moves in.
            pub fn height(&self) -> Option<f64> {
                match self {
                    $(SpaceSpec::$variant(s) => <kinds::$module::$space as SpaceKind>::height(s),)*
                }
            }

            /// The surface this spec describes; `None` for spaces that are not one of the
            /// four punctured surfaces.
            pub fn surface(&self) -> Result<Option<Surface>> {
                match self {
                    $(SpaceSpec::$variant(s) => <kinds::$module::$space as SpaceKind>::surface(s),)*
                }
            }
        }
    };
}

crate::for_each_space_kind!(space_spec!());

fn unknown_kind(kind: &str) -> Error {
    Error::UnknownSpace {
        kind: kind.into(),
        known: SPACE_KINDS.into(),
    }
}

impl SpaceSpec {
    /// The kind a `[space]` table names (one of [`SPACE_KINDS`]), its keys checked: a
    /// key of another kind is refused. The readers check this before the robot, whose
    /// keys depend on the kind, and [`from_table`](Self::from_table) the numbers after.
    pub fn kind_of(table: &SpaceTable) -> Result<&'static str> {
        Self::kind_info(table).map(|k| k.name)
    }

    /// [`kind_of`](Self::kind_of), with the kind's keys and robot.
    pub fn kind_info(table: &SpaceTable) -> Result<&'static KindInfo> {
        let kind = table.kind.as_str();
        let info = Self::KINDS
            .iter()
            .find(|k| k.name == kind)
            .ok_or_else(|| unknown_kind(kind))?;
        for (key, present) in table.given() {
            if present && !info.keys.contains(&key) {
                return Err(invalid(format!(
                    "space.{key} does not apply to a {kind} space (it takes: {})",
                    if info.keys.is_empty() {
                        "nothing".to_string()
                    } else {
                        info.keys.join(", ")
                    }
                )));
            }
        }
        Ok(info)
    }

    /// The spec of a `[space]` table: the kind known, only its keys given, the numbers
    /// sensible, the defaults filled in (sphere radius 1; torus 1 and 0.6; Möbius strip 1
    /// and 0.5; `se2` height 0).
    pub fn from_table(table: &SpaceTable) -> Result<Self> {
        let kind = Self::kind_of(table)?;
        Self::read(kind, table)
    }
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
