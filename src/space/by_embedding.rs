//! [`ByEmbedding`]: a space whose paths are compared by where their states are in 3-D.

use super::{PlannerRng, StateSpace};
use crate::error::Result;

/// `S` with [`StateSpace::position`] = [`StateSpace::embed`]: modes are told apart (under
/// `mode_distance = "position"`, the default) and the optimizer's locality test measured
/// by the states' 3-D points instead of their coordinates. For an [`Arm`](super::Arm)
/// the point is the end effector, so two arm paths are one mode when their end
/// effectors go the same way — as rigid bodies are compared by their origins. Everything
/// else is `S`'s (it dereferences to `S`).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::{ByEmbedding, Plane};
/// let plane = ByEmbedding(Plane::new([[0.0, 1.0], [0.0, 1.0]]).unwrap());
/// assert_eq!(plane.position(&[0.5, 0.25]), Some([0.5, 0.25, 0.0]));
/// assert_eq!(plane.kind(), "plane");
/// ```
#[derive(Clone, Debug)]
pub struct ByEmbedding<S>(pub S);

impl<S> std::ops::Deref for ByEmbedding<S> {
    type Target = S;

    fn deref(&self) -> &S {
        &self.0
    }
}

impl<S: StateSpace> StateSpace for ByEmbedding<S> {
    type State = S::State;

    fn kind(&self) -> &'static str {
        self.0.kind()
    }

    fn dimension(&self) -> usize {
        self.0.dimension()
    }

    fn distance(&self, a: &Self::State, b: &Self::State) -> f64 {
        self.0.distance(a, b)
    }

    fn interpolate(&self, a: &Self::State, b: &Self::State, t: f64) -> Self::State {
        self.0.interpolate(a, b, t)
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Self::State {
        self.0.sample_uniform(rng)
    }

    fn sample_near(&self, near: &Self::State, distance: f64, rng: &mut PlannerRng) -> Self::State {
        self.0.sample_near(near, distance, rng)
    }

    fn maximum_extent(&self) -> f64 {
        self.0.maximum_extent()
    }

    fn measure(&self) -> f64 {
        self.0.measure()
    }

    fn enforce_bounds(&self, state: &mut Self::State) {
        self.0.enforce_bounds(state)
    }

    fn satisfies_bounds(&self, state: &Self::State) -> bool {
        self.0.satisfies_bounds(state)
    }

    fn embed(&self, state: &Self::State) -> [f64; 3] {
        self.0.embed(state)
    }

    fn position(&self, state: &Self::State) -> Option<[f64; 3]> {
        Some(self.0.embed(state))
    }

    fn coordinates(&self, state: &Self::State) -> Vec<f64> {
        self.0.coordinates(state)
    }

    fn state_from_coordinates(&self, coordinates: &[f64]) -> Result<Self::State> {
        self.0.state_from_coordinates(coordinates)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::Se2;

    #[test]
    fn positions_are_the_embedding_and_the_rest_is_the_inner_space() {
        let inner = Se2::new([[0.0, 4.0], [0.0, 4.0]], 0.5, 1.0).unwrap();
        let space = ByEmbedding(inner.clone());
        let a = [1.0, 1.0, 0.0];
        let b = [3.0, 2.0, 1.0];
        assert_eq!(space.position(&a), Some(inner.embed(&a)));
        assert_eq!(space.distance(&a, &b), inner.distance(&a, &b));
        assert_eq!(
            space.interpolate(&a, &b, 0.3),
            inner.interpolate(&a, &b, 0.3)
        );
        assert_eq!(space.maximum_extent(), inner.maximum_extent());
        // Orientation-only re-interpolation is a pose-space feature the wrapper drops.
        assert_eq!(space.with_rotation_of(&a, &b), None);
    }
}
