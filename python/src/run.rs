//! Running the estimator detached from the interpreter, with Ctrl-C as an interrupt.

use crate::callback::Callback;
use pathmodes::io::AnyProblem;
use pathmodes::problem::PlannerParams;
use pathmodes::spec::Scene;
use pathmodes::{ModeSet, RunOptions};
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

/// How often the calling thread looks at Python's signals during a run.
const SIGNAL_PERIOD: Duration = Duration::from_millis(50);

/// The planning thread's stack: that of a main thread, as in the command-line tool.
const STACK_BYTES: usize = 8 << 20;

/// Run `problem` with `params` through the library's pipeline ([`AnyProblem::run`]: the
/// result carries `scene` with the parameters used, class labels and joint names) and
/// return the result.
///
/// The estimator runs on a thread of its own while the calling thread, detached from the
/// interpreter, waits for it; every [`SIGNAL_PERIOD`] the calling thread attaches and
/// runs Python's signal handlers (which only the main thread can). `KeyboardInterrupt`
/// (Ctrl-C) raises the estimator's interrupt flag and the run returns what it has found
/// (termination `interrupted`); another exception from a signal handler, or one raised by
/// a Python validity checker, also stops the run and is raised once it has stopped.
pub(crate) fn run_detached(
    py: Python<'_>,
    problem: &AnyProblem,
    params: PlannerParams,
    scene: Option<Scene>,
    callback: Option<&Callback>,
) -> PyResult<ModeSet> {
    let interrupt = Arc::new(AtomicBool::new(false));
    let done = Done::default();
    let mut raised: Option<PyErr> = None;
    let outcome = std::thread::scope(|scope| {
        let worker = std::thread::Builder::new()
            .name("pathmodes-run".into())
            .stack_size(STACK_BYTES)
            .spawn_scoped(scope, || {
                let _finished = done.guard();
                let options = RunOptions {
                    params: Some(params),
                    scene,
                    interrupt: Some(Arc::clone(&interrupt)),
                    progress: None,
                };
                let run = || problem.run(&options);
                if callback.is_some() {
                    // Attached once for the whole run, the thread keeps its Python thread
                    // state, and each validity call only takes the GIL (~1 µs) instead of
                    // creating and destroying a thread state (~25 µs measured).
                    Python::attach(|py| py.detach(run))
                } else {
                    run()
                }
            })?;
        while !py.detach(|| done.wait(SIGNAL_PERIOD)) {
            if let Err(error) = py.check_signals() {
                if !error.is_instance_of::<PyKeyboardInterrupt>(py) {
                    raised.get_or_insert(error);
                }
                interrupt.store(true, Ordering::Relaxed);
            }
            if callback.is_some_and(Callback::failed) {
                interrupt.store(true, Ordering::Relaxed);
            }
        }
        Ok::<_, std::io::Error>(py.detach(|| worker.join()))
    });
    let failure = callback.and_then(Callback::take_failure);
    if let Some(error) = failure.or(raised) {
        return Err(error);
    }
    match outcome {
        Ok(Ok(Ok(set))) => Ok(set),
        Ok(Ok(Err(e))) => Err(crate::errors::to_py_err(e)),
        Ok(Err(_)) => Err(PyRuntimeError::new_err("the planning thread panicked")),
        Err(e) => Err(PyRuntimeError::new_err(format!(
            "cannot start the planning thread: {e}"
        ))),
    }
}

/// A flag the planning thread sets when it ends (also by panicking), and a wait for it.
#[derive(Default)]
struct Done {
    flag: Mutex<bool>,
    signal: Condvar,
}

impl Done {
    /// Sets the flag when dropped.
    fn guard(&self) -> DoneGuard<'_> {
        DoneGuard(self)
    }

    /// Whether the flag is set, waiting at most `timeout` for it.
    fn wait(&self, timeout: Duration) -> bool {
        let flag = self.flag.lock().unwrap_or_else(|e| e.into_inner());
        let (flag, _) = self
            .signal
            .wait_timeout_while(flag, timeout, |done| !*done)
            .unwrap_or_else(|e| e.into_inner());
        *flag
    }
}

struct DoneGuard<'a>(&'a Done);

impl Drop for DoneGuard<'_> {
    fn drop(&mut self) {
        *self.0.flag.lock().unwrap_or_else(|e| e.into_inner()) = true;
        self.0.signal.notify_all();
    }
}
