//! [`SpaceKind`]: what a kind of space a problem file can name must say about itself —
//! its `[space]` keys, its typed spec (read from and written as a [`SpaceTable`]), its
//! robot, and how a problem is built in it. One implementation per kind, each in its
//! own file beside the registry of kinds (`spec/kinds`).

use super::{BuildContext, ProblemFile, RobotRule, SpaceTable, Surface};
use crate::error::Result;
use crate::problem::Problem;
use crate::space::StateSpace;

/// A kind of space problem files can name (`[space] kind = "…"`), implemented by its
/// space type.
///
/// The registry of kinds (one line per kind) generates from these implementations the
/// [`SpaceSpec`](super::SpaceSpec) enum and its reading, writing and hooks,
/// [`SPACE_KINDS`](super::SPACE_KINDS), the kind/keys table
/// ([`SpaceSpec::KINDS`](super::SpaceSpec::KINDS)), [`AnyProblem`](crate::io::AnyProblem),
/// [`with_problem!`](crate::with_problem) and the building of a problem file's problem.
/// The hooks with a default ([`ROBOT`](Self::ROBOT), [`bounds`](Self::bounds),
/// [`height`](Self::height), [`surface`](Self::surface)) are for what only some kinds
/// have; a kind without them leaves them out.
///
/// ```
/// use pathmodes::space::Torus;
/// use pathmodes::spec::{RobotRule, SpaceKind, SpaceTable};
/// assert_eq!(Torus::KEYS, ["major_radius", "minor_radius"]);
/// assert_eq!(Torus::ROBOT, RobotRule::Ball);
/// let spec = Torus::read(&SpaceTable { kind: "torus".into(), ..Default::default() }).unwrap();
/// assert_eq!((spec.major_radius, spec.minor_radius), (1.0, 0.6));
/// assert_eq!(Torus::write(&spec).minor_radius, Some(0.6));
/// assert!(Torus::bounds(&spec).is_none());
/// ```
pub trait SpaceKind: StateSpace + Sized + 'static {
    /// The kind's parameters, checked and with its defaults filled in.
    type Spec: Clone + std::fmt::Debug + PartialEq;

    /// The `[space]` keys the kind takes besides `kind` (a key of another kind is
    /// refused, naming these).
    const KEYS: &'static [&'static str];

    /// Which `[robot]` the kind takes (default: a ball, `robot.radius`).
    const ROBOT: RobotRule = RobotRule::Ball;

    /// The spec of a `[space]` table that names this kind and only its [`KEYS`](Self::KEYS):
    /// the numbers checked, the defaults filled in.
    fn read(table: &SpaceTable) -> Result<Self::Spec>;

    /// The keys `spec` is written as, every default spelt out (`kind` is filled in by
    /// the caller; default: no keys).
    fn write(_spec: &Self::Spec) -> SpaceTable {
        SpaceTable::default()
    }

    /// The problem of `file`, whose `[space]` is `spec` and whose robot has passed the
    /// kind's [`ROBOT`](Self::ROBOT) rule.
    fn build(spec: &Self::Spec, file: ProblemFile, cx: &mut BuildContext) -> Result<Problem<Self>>;

    /// The space's bounds, one `[min, max]` per axis, for kinds that have them (the
    /// pictures and viewers draw them).
    fn bounds(_spec: &Self::Spec) -> Option<&[[f64; 2]]> {
        None
    }

    /// The height (z) of the plane the space's states move in, where it is not 0.
    fn height(_spec: &Self::Spec) -> Option<f64> {
        None
    }

    /// The punctured surface the spec describes, for the four surfaces (their pictures,
    /// viewers and labels use it).
    fn surface(_spec: &Self::Spec) -> Result<Option<Surface>> {
        Ok(None)
    }
}
