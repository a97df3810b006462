//! The [`StateSpace`] trait: what the roadmap, the optimizer and the mode database need
//! to know about a space.

use super::Tolerances;
use crate::error::Result;
use rand::rngs::ChaCha8Rng;

/// The random number generator used everywhere in the planner (seeded, reproducible).
pub type PlannerRng = ChaCha8Rng;

/// A space of states with a metric, a sampler and a 3-D picture of each state.
///
/// The methods without a default are the ones the planner calls; what only the
/// consistency checks need (the space's measure) is the separate [`Measure`](super::Measure)
/// trait, and the two pose-space hooks ([`position`](Self::position),
/// [`with_rotation_of`](Self::with_rotation_of)) default to "not a pose space".
///
/// Implementations must be *gluing-aware*: `distance` is the length of the shortest
/// segment between two states (across seams and identifications), and `interpolate`
/// walks along that same segment, so that
/// `distance(a, interpolate(a, b, t)) == t * distance(a, b)`.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 5.0]]).unwrap();
/// let a = [0.0, 0.0];
/// let b = [3.0, 4.0];
/// assert_eq!(plane.distance(&a, &b), 5.0);
/// assert_eq!(plane.interpolate(&a, &b, 0.5), [1.5, 2.0]);
/// ```
///
/// A space is `Clone` (every space is a few bounds or a shared robot), so that a problem
/// can be looked at under another checker (see `Problem::certifying`).
pub trait StateSpace: Clone + Send + Sync {
    /// One state of the space.
    type State: Clone + std::fmt::Debug + PartialEq + Send + Sync;

    /// The space's kind, as written in problem files (`"plane"`, `"torus"`, ...).
    fn kind(&self) -> &'static str;

    /// Number of coordinates of a state.
    fn dimension(&self) -> usize;

    /// Length of the shortest segment from `a` to `b`, seams included.
    fn distance(&self, a: &Self::State, b: &Self::State) -> f64;

    /// The state a fraction `t` in `[0, 1]` along the shortest segment from `a` to `b`.
    fn interpolate(&self, a: &Self::State, b: &Self::State, t: f64) -> Self::State;

    /// A state drawn uniformly with respect to the space's measure (area on surfaces).
    fn sample_uniform(&self, rng: &mut PlannerRng) -> Self::State;

    /// A state at distance at most `distance` from `near`, drawn at random.
    fn sample_near(&self, near: &Self::State, distance: f64, rng: &mut PlannerRng) -> Self::State;

    /// The largest distance between two states of the space (its diameter).
    fn maximum_extent(&self) -> f64;

    /// Bring a state into the space's canonical coordinate range (wrap angles, clamp).
    fn enforce_bounds(&self, state: &mut Self::State);

    /// Whether a state lies within the space's canonical coordinate range.
    fn satisfies_bounds(&self, state: &Self::State) -> bool;

    /// The state's point in 3-D, for display and for 3-D obstacles on surfaces.
    fn embed(&self, state: &Self::State) -> [f64; 3];

    /// Where a rigid body is (its origin), for spaces whose states are poses; `None` for
    /// the others. The optimizer's locality test measures how far an edit moves the path
    /// by this position when there is one: turning on the spot is never "jumping to
    /// another mode", while a shortcut past the far side of an obstacle is.
    fn position(&self, _state: &Self::State) -> Option<[f64; 3]> {
        None
    }

    /// The 3-D points of a state by which modes are told apart (under
    /// `mode_distance = "position"`), appended to `out`: always as many, in the order of
    /// [`keypoint_names`](Self::keypoint_names). The default is the one
    /// [`position`](Self::position), or none for spaces without positions; an
    /// [`Arm`](super::Arm) has several (its link origins and tips), so that two arm paths
    /// are one mode only when the whole arm goes the same way.
    ///
    /// ```
    /// use pathmodes::prelude::*;
    /// use pathmodes::space::{Plane, Se2};
    /// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.5).unwrap();
    /// let mut out = Vec::new();
    /// se2.keypoints(&[1.0, 2.0, 0.5], &mut out);
    /// assert_eq!(out, [se2.position(&[1.0, 2.0, 0.5]).unwrap()]);
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// out.clear();
    /// plane.keypoints(&[1.0, 2.0], &mut out);
    /// assert!(out.is_empty());
    /// ```
    fn keypoints(&self, state: &Self::State, out: &mut Vec<[f64; 3]>) {
        out.extend(self.position(state));
    }

    /// The diameter of the region the [`keypoints`](Self::keypoints) can be in, in the
    /// units of the position mode distance (metres): what ε is a fraction of under
    /// `mode_distance = "position"`. `None` (the default) for spaces without keypoints,
    /// whose modes are told apart by the state metric (and whose ε is a fraction of the
    /// [`maximum_extent`](Self::maximum_extent)). Rigid bodies give the diagonal of their
    /// position bounds, arms the diameter of their keypoints' reach
    /// (see [`Arm`](super::Arm)).
    ///
    /// ```
    /// use pathmodes::prelude::*;
    /// use pathmodes::space::{Plane, Se2};
    /// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.5).unwrap();
    /// assert_eq!(se2.keypoint_extent(), Some(200f64.sqrt()));
    /// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
    /// assert_eq!(plane.keypoint_extent(), None);
    /// ```
    fn keypoint_extent(&self) -> Option<f64> {
        None
    }

    /// The ε and ε_E of a problem that gives neither an absolute value nor a fraction,
    /// when modes are told apart by the keypoints (`by_keypoints`: the position distance
    /// on a space with keypoints) or by the state metric: by default fractions of the
    /// world ([`Tolerances::default`]); the paper's unit surfaces (sphere, torus, Möbius
    /// strip, Klein bottle) keep the paper's absolute values ([`Tolerances::PAPER`]),
    /// with which its table was measured; arms take their own fractions.
    fn default_tolerances(&self, _by_keypoints: bool) -> Tolerances {
        Tolerances::default()
    }

    /// The roadmap parameters (Δ, M, interface rule, samples per optimizer iteration) a
    /// problem in this space gets when it sets none of them: the paper's
    /// ([`RoadmapDefaults::PAPER`]) unless the space says otherwise (arms of many joints).
    ///
    /// [`RoadmapDefaults::PAPER`]: super::RoadmapDefaults::PAPER
    fn default_roadmap(&self) -> super::RoadmapDefaults {
        super::RoadmapDefaults::PAPER
    }

    /// The names of the [`keypoints`](Self::keypoints), in order, as results and MCAP
    /// files write them; empty (the default) when the keypoints are just the
    /// [`position`](Self::position) or none, which results do not repeat.
    fn keypoint_names(&self) -> Vec<String> {
        Vec::new()
    }

    /// The pose with the position of `position` and the orientation of `rotation`, for
    /// spaces whose states are poses (position × rotation); `None` (the default) for the
    /// others. The optimizer's [`untwist`](crate::optimize::passes::untwist) pass uses it
    /// to re-interpolate the orientation along a piece of path while keeping its
    /// positions.
    fn with_rotation_of(
        &self,
        _position: &Self::State,
        _rotation: &Self::State,
    ) -> Option<Self::State> {
        None
    }

    /// The state's coordinates, as written in problem and result files.
    fn coordinates(&self, state: &Self::State) -> Vec<f64>;

    /// A state from its coordinates; fails on a wrong count or non-finite numbers.
    fn state_from_coordinates(&self, coordinates: &[f64]) -> Result<Self::State>;
}
