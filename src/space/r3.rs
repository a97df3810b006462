//! R³: a body that translates only (a drone, a ball with clearance, a gantry tool) in a
//! box of space.

use super::se2::{check_bounds, check_coordinates, in_ball};
use crate::error::Result;
use crate::space::{Measure, PlannerRng, StateSpace};
use rand::RngExt;

/// An R³ state `[x, y, z]`: the position of the body's origin (its orientation is the
/// identity).
pub type R3State = [f64; 3];

/// Positions in a box of space, with the Euclidean metric: the space of a body that
/// moves without turning. Unlike [`Se3`](super::Se3) it carries no rotation coordinates,
/// so a sphere (a drone, a point with clearance) is planned for in three dimensions, not
/// six, and its paths are told apart by where they go alone.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::R3;
/// let r3 = R3::new([[0.0, 10.0], [0.0, 10.0], [0.0, 4.0]]).unwrap();
/// let (a, b) = ([1.0, 1.0, 1.0], [4.0, 5.0, 1.0]);
/// assert_eq!(r3.distance(&a, &b), 5.0);
/// assert_eq!(r3.interpolate(&a, &b, 0.5), [2.5, 3.0, 1.0]);
/// assert_eq!(r3.embed(&b), b);
/// assert!(r3.state_from_coordinates(&[1.0, 2.0]).is_err());
/// assert!(R3::new([[0.0, 1.0], [0.0, 1.0], [2.0, 2.0]]).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct R3 {
    bounds: [[f64; 2]; 3],
}

impl R3 {
    /// The space over `bounds = [[x_min, x_max], [y_min, y_max], [z_min, z_max]]`; fails
    /// on empty or non-finite ranges.
    pub fn new(bounds: [[f64; 2]; 3]) -> Result<Self> {
        check_bounds("r3", &bounds)?;
        Ok(Self { bounds })
    }

    /// The position bounds.
    pub fn bounds(&self) -> [[f64; 2]; 3] {
        self.bounds
    }
}

impl StateSpace for R3 {
    type State = R3State;

    fn kind(&self) -> &'static str {
        "r3"
    }

    fn dimension(&self) -> usize {
        3
    }

    fn distance(&self, a: &R3State, b: &R3State) -> f64 {
        let d2: f64 = a.iter().zip(b).map(|(x, y)| (y - x) * (y - x)).sum();
        d2.sqrt()
    }

    fn interpolate(&self, a: &R3State, b: &R3State, t: f64) -> R3State {
        std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> R3State {
        std::array::from_fn(|k| {
            let [lo, hi] = self.bounds[k];
            rng.random_range(lo..hi)
        })
    }

    fn sample_near(&self, near: &R3State, distance: f64, rng: &mut PlannerRng) -> R3State {
        let mut s = *near;
        in_ball(rng, near, distance, &mut s);
        self.enforce_bounds(&mut s);
        s
    }

    fn maximum_extent(&self) -> f64 {
        let d2: f64 = self.bounds.iter().map(|[lo, hi]| (hi - lo).powi(2)).sum();
        d2.sqrt()
    }

    fn enforce_bounds(&self, s: &mut R3State) {
        for (c, [lo, hi]) in s.iter_mut().zip(self.bounds) {
            *c = c.clamp(lo, hi);
        }
    }

    fn satisfies_bounds(&self, s: &R3State) -> bool {
        s.iter()
            .zip(self.bounds)
            .all(|(c, [lo, hi])| (lo..=hi).contains(c))
    }

    fn embed(&self, s: &R3State) -> [f64; 3] {
        *s
    }

    /// The body's position: the optimizer's locality test measures edits by it, as for
    /// the pose spaces.
    fn position(&self, s: &R3State) -> Option<[f64; 3]> {
        Some(*s)
    }

    /// The diagonal of the bounds (its positions are its states).
    fn keypoint_extent(&self) -> Option<f64> {
        Some(self.maximum_extent())
    }

    fn coordinates(&self, s: &R3State) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<R3State> {
        check_coordinates(self.kind(), c, 3)?;
        Ok([c[0], c[1], c[2]])
    }
}

impl Measure for R3 {
    /// The volume of the box.
    fn measure(&self) -> f64 {
        self.bounds.iter().map(|[lo, hi]| hi - lo).product()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::sanity::check_space;

    #[test]
    fn passes_the_space_sanity_checks() {
        let r3 = R3::new([[-1.0, 3.0], [0.0, 2.0], [0.5, 1.5]]).unwrap();
        check_space(&r3, 7, 200).unwrap();
    }
}
