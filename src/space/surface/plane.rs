//! An axis-aligned rectangle of R^2 with the Euclidean metric.

use super::{Point2, point2_from};
use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace};
use rand::RngExt;

/// The rectangle `[x0, x1] × [y0, y1]` with the Euclidean metric.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// let p = Plane::new([[0.0, 4.0], [0.0, 3.0]]).unwrap();
/// assert_eq!(p.maximum_extent(), 5.0);
/// assert_eq!(p.measure(), 12.0);
/// assert!(Plane::new([[1.0, 1.0], [0.0, 1.0]]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Plane {
    bounds: [[f64; 2]; 2],
}

impl Plane {
    /// A plane over `bounds = [[x_min, x_max], [y_min, y_max]]`; fails on empty or
    /// non-finite bounds.
    pub fn new(bounds: [[f64; 2]; 2]) -> Result<Self> {
        for (axis, [lo, hi]) in bounds.iter().enumerate() {
            if !lo.is_finite() || !hi.is_finite() || lo >= hi {
                return Err(Error::InvalidProblem {
                    message: format!(
                        "plane bounds for axis {axis} are [{lo}, {hi}]; need finite numbers with min < max"
                    ),
                });
            }
        }
        Ok(Self { bounds })
    }

    /// The bounds `[[x_min, x_max], [y_min, y_max]]`.
    pub fn bounds(&self) -> [[f64; 2]; 2] {
        self.bounds
    }
}

impl StateSpace for Plane {
    type State = Point2;

    fn kind(&self) -> &'static str {
        "plane"
    }

    fn dimension(&self) -> usize {
        2
    }

    fn distance(&self, a: &Point2, b: &Point2) -> f64 {
        // Not `hypot`: libm's is exact but ~10× slower, and distances are the hot path.
        let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
        (dx * dx + dy * dy).sqrt()
    }

    fn interpolate(&self, a: &Point2, b: &Point2, t: f64) -> Point2 {
        [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Point2 {
        let [[x0, x1], [y0, y1]] = self.bounds;
        [rng.random_range(x0..x1), rng.random_range(y0..y1)]
    }

    fn sample_near(&self, near: &Point2, distance: f64, rng: &mut PlannerRng) -> Point2 {
        let angle = rng.random_range(0.0..std::f64::consts::TAU);
        let r = distance * rng.random::<f64>().sqrt();
        let mut s = [near[0] + r * angle.cos(), near[1] + r * angle.sin()];
        self.enforce_bounds(&mut s);
        s
    }

    fn maximum_extent(&self) -> f64 {
        let [[x0, x1], [y0, y1]] = self.bounds;
        (x1 - x0).hypot(y1 - y0)
    }

    fn enforce_bounds(&self, s: &mut Point2) {
        for (c, [lo, hi]) in s.iter_mut().zip(self.bounds) {
            *c = c.clamp(lo, hi);
        }
    }

    fn satisfies_bounds(&self, s: &Point2) -> bool {
        s.iter()
            .zip(self.bounds)
            .all(|(c, [lo, hi])| (lo..=hi).contains(c))
    }

    fn embed(&self, s: &Point2) -> [f64; 3] {
        [s[0], s[1], 0.0]
    }

    fn coordinates(&self, s: &Point2) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<Point2> {
        point2_from(self.kind(), c)
    }
}

impl Measure for Plane {
    fn measure(&self) -> f64 {
        let [[x0, x1], [y0, y1]] = self.bounds;
        (x1 - x0) * (y1 - y0)
    }
}
