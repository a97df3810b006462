//! The deadline of the optimizer work in flight: a time limit reached in the middle of a
//! round cuts the long taut checks short instead of waiting for them.
//!
//! The estimator runs a round's optimizer iterations on rayon's workers; each iteration
//! runs under [`with_deadline`], and the taut check asks [`past_deadline`] between its
//! rounds. Work cut off this way is discarded by the caller (the mode stays as it was),
//! so it only changes runs that stop at their time limit, whose result depends on the
//! clock anyway.

use std::cell::Cell;
use std::time::Instant;

thread_local! {
    static DEADLINE: Cell<Option<Instant>> = const { Cell::new(None) };
}

/// Run `f` with `deadline` as this thread's deadline (restored afterwards).
///
/// ```
/// use pathmodes::optimize::{past_deadline, with_deadline};
/// use std::time::{Duration, Instant};
/// assert!(!past_deadline());
/// assert!(with_deadline(Some(Instant::now()), past_deadline));
/// let later = Instant::now() + Duration::from_secs(60);
/// assert!(!with_deadline(Some(later), past_deadline));
/// assert!(!past_deadline());
/// ```
pub fn with_deadline<R>(deadline: Option<Instant>, f: impl FnOnce() -> R) -> R {
    let before = DEADLINE.with(|d| d.replace(deadline));
    let out = f();
    DEADLINE.with(|d| d.set(before));
    out
}

/// Whether this thread's deadline (see [`with_deadline`]) has passed; never without one.
pub fn past_deadline() -> bool {
    DEADLINE
        .with(|d| d.get())
        .is_some_and(|t| Instant::now() >= t)
}
