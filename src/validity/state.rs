//! The [`StateValidity`] trait.

/// Decides whether a single state is free of collision.
///
/// Any `Fn(&State) -> bool + Send + Sync` closure is a validity checker:
///
/// ```
/// use pathmodes::prelude::*;
/// let right_half = |s: &[f64; 2]| s[0] > 0.0;
/// assert!(right_half.is_valid(&[1.0, 0.0]));
/// assert!(!right_half.is_valid(&[-1.0, 0.0]));
/// ```
pub trait StateValidity<State>: Send + Sync {
    /// `true` when `state` is free.
    fn is_valid(&self, state: &State) -> bool;

    /// When `state` is not free, a description of what it hits (for error messages).
    fn collision_report(&self, state: &State) -> Option<String> {
        (!self.is_valid(state)).then(|| "an obstacle".to_string())
    }
}

impl<State, F> StateValidity<State> for F
where
    F: Fn(&State) -> bool + Send + Sync,
{
    fn is_valid(&self, state: &State) -> bool {
        self(state)
    }
}

/// A checker for which every state is free (an empty world).
#[derive(Clone, Copy, Debug, Default)]
pub struct AlwaysValid;

impl<State> StateValidity<State> for AlwaysValid {
    fn is_valid(&self, _: &State) -> bool {
        true
    }
}
