//! Python bindings of `pathmodes`: the extension module `pathmodes._pathmodes`, which the
//! Python package `pathmodes` re-exports (`python/pathmodes/__init__.py`).
//!
//! Results are the library's own [`pathmodes::ModeSet`]; runs go through the same
//! estimator as `pathmodes run`, so a seed gives the same modes from Python as from the
//! command line.

mod callback;
mod compress;
mod custom;
mod errors;
mod mode_set;
mod problem;
mod robot;
mod run;

use pyo3::prelude::*;

/// Multi-mode estimation: all the locally optimal, topologically distinct paths (modes)
/// between a start and a goal.
#[pymodule]
mod _pathmodes {
    use pyo3::prelude::*;

    #[pymodule_export]
    use super::compress::{Compression, compress, read_path_database};
    #[pymodule_export]
    use super::mode_set::{Mode, ModeSet};
    #[pymodule_export]
    use super::problem::{Problem, load_problem, parse_problem};
    #[pymodule_export]
    use super::robot::Robot;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        m.add(
            "InvalidStateError",
            m.py().get_type::<super::errors::InvalidStateError>(),
        )?;
        m.add("__version__", env!("CARGO_PKG_VERSION"))
    }
}
