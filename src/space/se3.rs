//! SE(3): a rigid body moving freely in a box of space.

use super::se2::{check_bounds, check_coordinates, check_weight, in_ball};
use crate::collision::rotation::{self, Quat};
use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace};
use rand::RngExt;
use std::f64::consts::{PI, TAU};

/// An SE(3) state `[x, y, z, qx, qy, qz, qw]`: position and unit quaternion.
pub type Se3State = [f64; 7];

/// Poses of a body in 3-D, with the position in a box.
///
/// Distance: `‖Δp‖ + w · angle(q_a, q_b)`, the angle of the rotation between the two
/// orientations (in `[0, π]`; `q` and `-q` are the same state) and `w` the rotation
/// weight (a length; the body's [`reach`](crate::collision::Body::reach) is a good
/// choice). Interpolation is linear in position and slerp in orientation; orientations
/// are sampled uniformly (Haar measure).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Se3;
/// let se3 = Se3::new([[0.0, 10.0], [0.0, 10.0], [0.0, 10.0]], 1.5).unwrap();
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let a = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 1.0];
/// let b = [4.0, 5.0, 1.0, 0.0, 0.0, h, h]; // a quarter turn about z
/// let d = 5.0 + 1.5 * std::f64::consts::FRAC_PI_2;
/// assert!((se3.distance(&a, &b) - d).abs() < 1e-12);
/// let m = se3.interpolate(&a, &b, 0.5);
/// assert!((se3.distance(&a, &m) - d / 2.0).abs() < 1e-12);
/// assert_eq!(se3.embed(&b), [4.0, 5.0, 1.0]);
/// // A zero quaternion is not a rotation.
/// assert!(se3.state_from_coordinates(&[1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Se3 {
    bounds: [[f64; 2]; 3],
    rotation_weight: f64,
}

impl Se3 {
    /// The space over `bounds = [[x_min, x_max], [y_min, y_max], [z_min, z_max]]` with
    /// rotation weight `rotation_weight > 0`; fails on empty or non-finite numbers.
    pub fn new(bounds: [[f64; 2]; 3], rotation_weight: f64) -> Result<Self> {
        check_bounds("se3", &bounds)?;
        check_weight("se3", rotation_weight)?;
        Ok(Self {
            bounds,
            rotation_weight,
        })
    }

    /// The position bounds.
    pub fn bounds(&self) -> [[f64; 2]; 3] {
        self.bounds
    }

    /// The rotation weight `w` of the metric.
    pub fn rotation_weight(&self) -> f64 {
        self.rotation_weight
    }
}

/// The orientation part of a state.
pub(crate) fn quat(s: &Se3State) -> Quat {
    [s[3], s[4], s[5], s[6]]
}

fn with_quat(p: [f64; 3], q: Quat) -> Se3State {
    [p[0], p[1], p[2], q[0], q[1], q[2], q[3]]
}

/// `q`, normalized unless it already is (to 1e-12), so that normalizing is idempotent.
fn unit(q: Quat) -> Option<Quat> {
    let n2 = rotation::dot(&q, &q);
    if (n2 - 1.0).abs() <= 1e-12 {
        Some(q)
    } else {
        rotation::normalized(&q)
    }
}

impl StateSpace for Se3 {
    type State = Se3State;

    fn kind(&self) -> &'static str {
        "se3"
    }

    fn dimension(&self) -> usize {
        7
    }

    fn distance(&self, a: &Se3State, b: &Se3State) -> f64 {
        let dp = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
        dp + self.rotation_weight * rotation::angle_between(&quat(a), &quat(b))
    }

    fn interpolate(&self, a: &Se3State, b: &Se3State, t: f64) -> Se3State {
        let p = [0, 1, 2].map(|k| a[k] + t * (b[k] - a[k]));
        with_quat(p, rotation::slerp(&quat(a), &quat(b), t))
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Se3State {
        let p = self.bounds.map(|[lo, hi]| rng.random_range(lo..hi));
        // Shoemake's uniform quaternion.
        let (u1, u2, u3): (f64, f64, f64) = (rng.random(), rng.random(), rng.random());
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        let q = [
            a * (TAU * u2).sin(),
            a * (TAU * u2).cos(),
            b * (TAU * u3).sin(),
            b * (TAU * u3).cos(),
        ];
        with_quat(p, unit(q).unwrap_or(rotation::IDENTITY))
    }

    fn sample_near(&self, near: &Se3State, distance: f64, rng: &mut PlannerRng) -> Se3State {
        // Split the budget between moving and turning.
        let share: f64 = rng.random();
        let mut p = [0.0; 3];
        in_ball(rng, &near[..3], share * distance, &mut p);
        let mut axis = [0.0; 3];
        while rotation::norm(&[axis[0], axis[1], axis[2], 0.0]) < 1e-6 {
            in_ball(rng, &[0.0; 3], 1.0, &mut axis);
        }
        let max_turn = ((1.0 - share) * distance / self.rotation_weight).min(PI);
        let turn = rotation::from_axis_angle(axis, rng.random_range(0.0..=max_turn));
        let q = rotation::mul(&turn, &quat(near));
        let mut s = with_quat(p, unit(q).unwrap_or(quat(near)));
        self.enforce_bounds(&mut s);
        s
    }

    fn maximum_extent(&self) -> f64 {
        let d2: f64 = self.bounds.iter().map(|[lo, hi]| (hi - lo).powi(2)).sum();
        d2.sqrt() + self.rotation_weight * PI
    }

    fn enforce_bounds(&self, s: &mut Se3State) {
        for (c, [lo, hi]) in s.iter_mut().zip(self.bounds) {
            *c = c.clamp(lo, hi);
        }
        let q = unit(quat(s)).unwrap_or(rotation::IDENTITY);
        s[3..].copy_from_slice(&q);
    }

    fn satisfies_bounds(&self, s: &Se3State) -> bool {
        s.iter()
            .zip(self.bounds)
            .all(|(c, [lo, hi])| (lo..=hi).contains(c))
            && (rotation::norm(&quat(s)) - 1.0).abs() <= 1e-9
    }

    fn embed(&self, s: &Se3State) -> [f64; 3] {
        [s[0], s[1], s[2]]
    }

    fn position(&self, s: &Se3State) -> Option<[f64; 3]> {
        Some(self.embed(s))
    }

    /// The diagonal of the position bounds (modes are told apart by positions).
    fn keypoint_extent(&self) -> Option<f64> {
        let d2: f64 = self.bounds.iter().map(|[lo, hi]| (hi - lo).powi(2)).sum();
        Some(d2.sqrt())
    }

    fn with_rotation_of(&self, position: &Se3State, rotation: &Se3State) -> Option<Se3State> {
        Some(with_quat(self.embed(position), quat(rotation)))
    }

    fn coordinates(&self, s: &Se3State) -> Vec<f64> {
        s.to_vec()
    }

    /// Seven finite numbers; the quaternion must be non-zero and is normalized when it
    /// is not a unit quaternion already.
    fn state_from_coordinates(&self, c: &[f64]) -> Result<Se3State> {
        check_coordinates(self.kind(), c, 7)?;
        let q = unit([c[3], c[4], c[5], c[6]]).ok_or_else(|| Error::InvalidProblem {
            message: format!("se3 state {c:?} has a zero quaternion; the identity is [0, 0, 0, 1]"),
        })?;
        Ok(with_quat([c[0], c[1], c[2]], q))
    }
}

impl Measure for Se3 {
    /// Volume of the box times the volume of SO(3) in the weighted angle metric,
    /// `8π² w³`.
    fn measure(&self) -> f64 {
        let volume: f64 = self.bounds.iter().map(|[lo, hi]| hi - lo).product();
        volume * 8.0 * PI * PI * self.rotation_weight.powi(3)
    }
}
