//! SE(2): a rigid body moving in a horizontal plane at a fixed height.

use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace};
use rand::RngExt;
use std::f64::consts::{PI, TAU};

/// An SE(2) state `[x, y, θ]`, θ in radians in `[-π, π)`.
pub type Se2State = [f64; 3];

/// Poses `(x, y, θ)` of a body in the plane `z = height`, with `(x, y)` in a rectangle.
///
/// Distance: `‖(Δx, Δy)‖ + w · |Δθ|`, with Δθ the shorter way round and `w` the rotation
/// weight (a length: a good choice is the body's [`reach`](crate::collision::Body::reach),
/// so that the distance bounds how far any point of the body moves). Interpolation moves
/// the position on a straight line and turns the shorter way at a constant rate.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Se2;
/// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.5, 2.0).unwrap();
/// let a = [1.0, 1.0, 3.0];
/// let b = [4.0, 5.0, -3.0];
/// // Turning from 3 to -3 rad goes through ±π: 2π - 6 rad.
/// let d = 5.0 + 2.0 * (std::f64::consts::TAU - 6.0);
/// assert!((se2.distance(&a, &b) - d).abs() < 1e-12);
/// assert_eq!(se2.embed(&a), [1.0, 1.0, 0.5]);
/// assert_eq!(se2.kind(), "se2");
/// assert!(Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.0).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Se2 {
    bounds: [[f64; 2]; 2],
    height: f64,
    rotation_weight: f64,
}

impl Se2 {
    /// The space over `bounds = [[x_min, x_max], [y_min, y_max]]` at `height`, with
    /// rotation weight `rotation_weight > 0`; fails on empty or non-finite numbers.
    pub fn new(bounds: [[f64; 2]; 2], height: f64, rotation_weight: f64) -> Result<Self> {
        check_bounds("se2", &bounds)?;
        if !height.is_finite() {
            return Err(Error::InvalidProblem {
                message: format!("se2 height must be finite, got {height}"),
            });
        }
        check_weight("se2", rotation_weight)?;
        Ok(Self {
            bounds,
            height,
            rotation_weight,
        })
    }

    /// The position bounds `[[x_min, x_max], [y_min, y_max]]`.
    pub fn bounds(&self) -> [[f64; 2]; 2] {
        self.bounds
    }

    /// The fixed height of the plane of motion.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The rotation weight `w` of the metric.
    pub fn rotation_weight(&self) -> f64 {
        self.rotation_weight
    }
}

/// Check position bounds: finite, min < max on every axis.
pub(crate) fn check_bounds(kind: &str, bounds: &[[f64; 2]]) -> Result<()> {
    for (axis, [lo, hi]) in bounds.iter().enumerate() {
        if !lo.is_finite() || !hi.is_finite() || lo >= hi {
            return Err(Error::InvalidProblem {
                message: format!(
                    "{kind} bounds for axis {axis} are [{lo}, {hi}]; need finite numbers with min < max"
                ),
            });
        }
    }
    Ok(())
}

/// Check a rotation weight: finite and positive.
pub(crate) fn check_weight(kind: &str, w: f64) -> Result<()> {
    if w.is_finite() && w > 0.0 {
        Ok(())
    } else {
        Err(Error::InvalidProblem {
            message: format!("{kind} rotation weight must be a positive length, got {w}"),
        })
    }
}

/// Check a state's coordinates: the right count, all finite.
pub(crate) fn check_coordinates(kind: &str, c: &[f64], expected: usize) -> Result<()> {
    if c.len() != expected {
        return Err(Error::Dimension {
            what: "state".into(),
            space: kind.into(),
            expected,
            got: c.len(),
        });
    }
    if c.iter().any(|x| !x.is_finite()) {
        return Err(Error::InvalidProblem {
            message: format!("{kind} state {c:?} has a non-finite coordinate"),
        });
    }
    Ok(())
}

/// Wrap an angle into `[-π, π)`, leaving angles already there untouched.
pub(crate) fn wrap_pi(a: f64) -> f64 {
    if (-PI..PI).contains(&a) {
        return a;
    }
    // The difference of two wrapped angles is within one turn: no `fmod` needed.
    if (PI..3.0 * PI).contains(&a) {
        let w = a - TAU;
        if (-PI..PI).contains(&w) {
            return w;
        }
    } else if (-3.0 * PI..-PI).contains(&a) {
        let w = a + TAU;
        if (-PI..PI).contains(&w) {
            return w;
        }
    }
    let w = (a + PI).rem_euclid(TAU) - PI;
    if (-PI..PI).contains(&w) { w } else { -PI }
}

/// A point in a ball of `radius` around `center` in `n ≤ 3` dimensions, at random.
pub(crate) fn in_ball(rng: &mut PlannerRng, center: &[f64], radius: f64, out: &mut [f64]) {
    let n = center.len().min(3);
    loop {
        let mut v = [0.0f64; 3];
        for x in v.iter_mut().take(n) {
            *x = rng.random_range(-1.0..1.0);
        }
        let r2: f64 = v.iter().map(|x| x * x).sum();
        if r2 <= 1.0 {
            for k in 0..n {
                out[k] = center[k] + radius * v[k];
            }
            return;
        }
    }
}

impl StateSpace for Se2 {
    type State = Se2State;

    fn kind(&self) -> &'static str {
        "se2"
    }

    fn dimension(&self) -> usize {
        3
    }

    fn distance(&self, a: &Se2State, b: &Se2State) -> f64 {
        let turn = wrap_pi(b[2] - a[2]).abs();
        // Not `hypot`: libm's is exact but ~10× slower, and distances are the hot path
        // (the roadmap's nearest-guard scan).
        let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
        (dx * dx + dy * dy).sqrt() + self.rotation_weight * turn
    }

    fn interpolate(&self, a: &Se2State, b: &Se2State, t: f64) -> Se2State {
        let turn = wrap_pi(b[2] - a[2]);
        [
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            wrap_pi(a[2] + t * turn),
        ]
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Se2State {
        let [[x0, x1], [y0, y1]] = self.bounds;
        [
            rng.random_range(x0..x1),
            rng.random_range(y0..y1),
            rng.random_range(-PI..PI),
        ]
    }

    fn sample_near(&self, near: &Se2State, distance: f64, rng: &mut PlannerRng) -> Se2State {
        // Split the budget between moving and turning.
        let share: f64 = rng.random();
        let mut s = *near;
        in_ball(rng, &near[..2], share * distance, &mut s[..2]);
        let turn = ((1.0 - share) * distance / self.rotation_weight).min(PI);
        s[2] = wrap_pi(near[2] + rng.random_range(-1.0..=1.0) * turn);
        self.enforce_bounds(&mut s);
        s
    }

    fn maximum_extent(&self) -> f64 {
        let [[x0, x1], [y0, y1]] = self.bounds;
        (x1 - x0).hypot(y1 - y0) + self.rotation_weight * PI
    }

    fn enforce_bounds(&self, s: &mut Se2State) {
        for (c, [lo, hi]) in s.iter_mut().zip(self.bounds) {
            *c = c.clamp(lo, hi);
        }
        s[2] = wrap_pi(s[2]);
    }

    fn satisfies_bounds(&self, s: &Se2State) -> bool {
        s.iter()
            .zip(self.bounds)
            .all(|(c, [lo, hi])| (lo..=hi).contains(c))
            && (-PI..PI).contains(&s[2])
    }

    fn embed(&self, s: &Se2State) -> [f64; 3] {
        [s[0], s[1], self.height]
    }

    fn position(&self, s: &Se2State) -> Option<[f64; 3]> {
        Some(self.embed(s))
    }

    /// The diagonal of the position bounds (modes are told apart by positions).
    fn keypoint_extent(&self) -> Option<f64> {
        let [[x0, x1], [y0, y1]] = self.bounds;
        Some((x1 - x0).hypot(y1 - y0))
    }

    fn with_rotation_of(&self, position: &Se2State, rotation: &Se2State) -> Option<Se2State> {
        Some([position[0], position[1], rotation[2]])
    }

    fn coordinates(&self, s: &Se2State) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<Se2State> {
        check_coordinates(self.kind(), c, 3)?;
        Ok([c[0], c[1], c[2]])
    }
}

impl Measure for Se2 {
    fn measure(&self) -> f64 {
        let [[x0, x1], [y0, y1]] = self.bounds;
        (x1 - x0) * (y1 - y0) * TAU * self.rotation_weight
    }
}
