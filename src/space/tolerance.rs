//! [`Tolerances`]: the ε and ε_E a space gives a problem that sets neither.

/// The default ε as a fraction of the extent of what the mode distance measures (see
/// [`Problem::mode_extent`](crate::problem::Problem::mode_extent)): 2 %, 0.283 on the
/// repository's 10 × 10 m planes, where the paper's absolute 0.3 was used before.
pub const DEFAULT_EPSILON_FRACTION: f64 = 0.02;

/// The default ε of arms, as a fraction of the diameter of their keypoints' reach
/// (see [`Arm`](super::Arm)): 15 %, 0.3 m on the
/// repository's arms of 1 m reach (the absolute value they were tuned with). Arms need a
/// larger share than rigid bodies: the optimizer's edits may move the keypoints by ε/2
/// at most, and at 2 % (0.04 m) `arm-elbow-wall` took 8-12 s to converge instead of
/// 0.5 s, with the same modes.
pub const ARM_EPSILON_FRACTION: f64 = 0.15;

/// The default ε of arms under `mode_distance = "state"`, as a fraction of the joint
/// space's maximum extent: 4 %, 0.28-0.36 rad on the repository's arms (extents 6.9-8.9),
/// where the absolute 0.3 was used before. Measured, seeds 1-3: `arm-planar3-pole` 17 /
/// 18 / 17 modes (15 / 18 / 16 with 0.3; 22-30 at 2 %), `arm6-bar` 2 / 2 / 2 (as with 0.3;
/// 1 / 1 / 1 at 15 %, the fraction of the position distance, which merged its two
/// classes), `arm-elbow-wall` 2 / 2 / 2.
pub const ARM_STATE_EPSILON_FRACTION: f64 = 0.04;

/// The default ε_E as a fraction of a mode's cost: 0.1 %, 0.01 on a path 10 long (the
/// paper's absolute value on a path of that length).
pub const DEFAULT_EPSILON_E_FRACTION: f64 = 1e-3;

/// The paper's ε on its unit surfaces, absolute.
pub const PAPER_EPSILON: f64 = 0.3;

/// The paper's ε_E on its unit surfaces, absolute.
pub const PAPER_EPSILON_E: f64 = 0.01;

/// One tolerance (ε or ε_E) as a space's default or a problem's parameters give it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tolerance {
    /// A fraction: of the extent of what the mode distance measures (ε), or of the
    /// mode's cost (ε_E).
    Fraction(f64),
    /// An absolute value, in the units of the mode distance (ε) or of the cost (ε_E).
    Absolute(f64),
}

/// A space's default ε and ε_E (see
/// [`StateSpace::default_tolerances`](super::StateSpace::default_tolerances)).
///
/// ```
/// use pathmodes::space::{Tolerance, Tolerances};
/// let t = Tolerances::default();
/// assert_eq!(t.epsilon, Tolerance::Fraction(0.02));
/// assert_eq!(t.epsilon_e, Tolerance::Fraction(1e-3));
/// assert_eq!(Tolerances::PAPER.epsilon, Tolerance::Absolute(0.3));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// ε: paths closer than this are one mode.
    pub epsilon: Tolerance,
    /// ε_E: a cost change at most this large counts as "no change".
    pub epsilon_e: Tolerance,
}

impl Tolerances {
    /// The paper's absolute values, ε = 0.3 and ε_E = 0.01, for its unit surfaces.
    pub const PAPER: Tolerances = Tolerances {
        epsilon: Tolerance::Absolute(PAPER_EPSILON),
        epsilon_e: Tolerance::Absolute(PAPER_EPSILON_E),
    };
}

impl Default for Tolerances {
    /// Fractions of the world: [`DEFAULT_EPSILON_FRACTION`] of the mode extent and
    /// [`DEFAULT_EPSILON_E_FRACTION`] of the cost.
    fn default() -> Self {
        Tolerances {
            epsilon: Tolerance::Fraction(DEFAULT_EPSILON_FRACTION),
            epsilon_e: Tolerance::Fraction(DEFAULT_EPSILON_E_FRACTION),
        }
    }
}
