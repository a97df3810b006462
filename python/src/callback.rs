//! A Python callable as the state validity checker of a problem.

use pathmodes::prelude::*;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};

/// A Python function `is_valid(state: tuple[float, ...]) -> bool`, and the first
/// exception it raised.
///
/// Every call attaches to the interpreter (takes the GIL) for the call only, so the
/// planner runs detached between calls. After the function has raised, further calls
/// answer "not free" without calling it; the run that saw the exception stops and
/// re-raises it (see `run`).
pub(crate) struct Callback {
    function: Py<PyAny>,
    failed: AtomicBool,
    failure: Mutex<Option<PyErr>>,
}

impl Callback {
    pub(crate) fn new(function: Py<PyAny>) -> Self {
        Self {
            function,
            failed: AtomicBool::new(false),
            failure: Mutex::new(None),
        }
    }

    /// The function's answer for the state with these coordinates.
    fn call(&self, coordinates: Vec<f64>) -> bool {
        if self.failed() {
            return false;
        }
        Python::attach(|py| {
            let answer = PyTuple::new(py, coordinates)
                .and_then(|state| self.function.bind(py).call1((state,)))
                .and_then(|result| result.is_truthy());
            answer.unwrap_or_else(|error| {
                self.fail(error);
                false
            })
        })
    }

    fn fail(&self, error: PyErr) {
        let mut slot = self.failure.lock().unwrap_or_else(|e| e.into_inner());
        slot.get_or_insert(error);
        self.failed.store(true, Ordering::Relaxed);
    }

    /// Whether the function has raised since the last [`Callback::take_failure`].
    pub(crate) fn failed(&self) -> bool {
        self.failed.load(Ordering::Relaxed)
    }

    /// The first exception the function raised, if any; calls it again from now on.
    pub(crate) fn take_failure(&self) -> Option<PyErr> {
        let mut slot = self.failure.lock().unwrap_or_else(|e| e.into_inner());
        self.failed.store(false, Ordering::Relaxed);
        slot.take()
    }
}

/// [`StateValidity`] through a [`Callback`]: the state is passed as its coordinates in
/// the space (what problem files and results use).
pub(crate) struct PyValidity<S> {
    space: S,
    callback: Arc<Callback>,
}

impl<S> PyValidity<S> {
    pub(crate) fn new(space: S, callback: Arc<Callback>) -> Self {
        Self { space, callback }
    }
}

impl<S: StateSpace> StateValidity<S::State> for PyValidity<S> {
    fn is_valid(&self, state: &S::State) -> bool {
        self.callback.call(self.space.coordinates(state))
    }

    fn collision_report(&self, state: &S::State) -> Option<String> {
        (!self.is_valid(state)).then(|| "an obstacle (is_valid returned False)".to_string())
    }
}
