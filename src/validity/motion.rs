//! Motion validity by discrete checks along a segment, in bisection order.

use super::StateValidity;
use crate::space::StateSpace;
use std::collections::VecDeque;

/// Checks segments at a fixed resolution, visiting the check points in bisection
/// (breadth-first midpoint) order so that a collision in the middle of a segment is found
/// after few checks.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Plane;
/// use pathmodes::validity::MotionValidator;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let wall = |s: &[f64; 2]| (s[0] - 5.0).abs() > 0.1;
/// let mv = MotionValidator::new(0.05);
/// assert!(!mv.check(&plane, &wall, &[1.0, 1.0], &[9.0, 1.0]));
/// assert!(mv.check(&plane, &wall, &[1.0, 1.0], &[4.0, 1.0]));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionValidator {
    resolution: f64,
}

impl MotionValidator {
    /// A validator that checks a state at least every `resolution` (space distance units).
    pub fn new(resolution: f64) -> Self {
        Self { resolution }
    }

    /// The absolute resolution.
    pub fn resolution(&self) -> f64 {
        self.resolution
    }

    /// Whether the segment from `a` to `b` is free; `a` is assumed free, `b` is checked.
    pub fn check<S: StateSpace, V: StateValidity<S::State> + ?Sized>(
        &self,
        space: &S,
        validity: &V,
        a: &S::State,
        b: &S::State,
    ) -> bool {
        if !validity.is_valid(b) {
            return false;
        }
        let d = space.distance(a, b);
        let segments = (d / self.resolution).ceil() as usize;
        if segments <= 1 {
            return true;
        }
        // Intervals [lo, hi] of segment indices whose interior points are unchecked.
        let mut queue = VecDeque::with_capacity(32);
        queue.push_back((0usize, segments));
        while let Some((lo, hi)) = queue.pop_front() {
            if hi - lo < 2 {
                continue;
            }
            let mid = (lo + hi) / 2;
            let s = space.interpolate(a, b, mid as f64 / segments as f64);
            if !validity.is_valid(&s) {
                return false;
            }
            queue.push_back((lo, mid));
            queue.push_back((mid, hi));
        }
        true
    }
}
