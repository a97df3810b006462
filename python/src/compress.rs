//! `pathmodes.compress(paths, problem)`: a database of recorded paths compressed into its
//! modes, as `pathmodes compress` does it.

use crate::errors::{to_py_err, value_error};
use crate::mode_set::{Mode, ModeSet};
use crate::problem::Problem;
use numpy::{AllowTypeChange, PyArrayLike2};
use pathmodes::io::RecordedPath;
use pathmodes::modes::{CompressOptions, compress as compress_paths};
use pathmodes::optimize::Simplifier;
use pathmodes::with_problem;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// Compress recorded paths into the modes of `problem`.
///
/// `paths` is a sequence of arrays of shape (n, dimension of the space), states in the
/// space's coordinates (anything numpy.asarray turns into float64 works). Each path is
/// checked against the problem, optimized, and joined to the mode it converges to;
/// paths that are invalid (in collision, out of bounds, wrong width) are skipped and
/// listed in `invalid`. The same as `pathmodes compress` on a JSON-lines file of these
/// paths. The GIL is released while compressing.
#[pyfunction]
pub fn compress(
    py: Python<'_>,
    paths: Vec<PyArrayLike2<'_, f64, AllowTypeChange>>,
    problem: &Problem,
) -> PyResult<Compression> {
    let recorded: Vec<RecordedPath> = paths
        .iter()
        .enumerate()
        .map(|(i, array)| {
            let array = array.as_array();
            RecordedPath {
                source: format!("paths[{i}]"),
                line: None,
                states: Ok(array.rows().into_iter().map(|r| r.to_vec()).collect()),
            }
        })
        .collect();
    let options = CompressOptions::default();
    let any = problem.any();
    let result = py.detach(
        || with_problem!(any, p => compress_paths(p, &Simplifier::default(), &recorded, &options)),
    );
    if let Some(error) = problem.callback().and_then(|c| c.take_failure()) {
        return Err(error);
    }
    let mut set = result.to_mode_set();
    set.scene = problem.scene().cloned();
    Ok(Compression { inner: result, set })
}

/// The result of `compress`: the modes, which mode each input path went to, and the paths
/// that were skipped.
#[pyclass(frozen, module = "pathmodes")]
pub struct Compression {
    inner: pathmodes::modes::Compression,
    /// The modes as a result of a run (for `to_mcap` and `mode_set`).
    set: pathmodes::ModeSet,
}

#[pymethods]
impl Compression {
    /// The modes, cheapest first.
    #[getter]
    fn modes(&self) -> Vec<Mode> {
        self.inner.modes.iter().cloned().map(Mode::from).collect()
    }

    /// For each input path, the index in `modes` of the mode it went to; None when it was
    /// skipped.
    #[getter]
    fn membership(&self) -> Vec<Option<usize>> {
        self.inner.membership.clone()
    }

    /// The number of input paths in each mode.
    #[getter]
    fn members(&self) -> Vec<usize> {
        self.inner.members.clone()
    }

    /// Valid paths per mode.
    #[getter]
    fn compression_ratio(&self) -> f64 {
        self.inner.compression_ratio
    }

    /// The skipped paths: dicts with "index", "source" ("paths[i]") and "reason".
    #[getter]
    fn invalid<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.inner
            .invalid
            .iter()
            .map(|bad| {
                let entry = PyDict::new(py);
                entry.set_item("index", bad.index)?;
                entry.set_item("source", &bad.source)?;
                entry.set_item("reason", &bad.reason)?;
                Ok(entry)
            })
            .collect()
    }

    /// Number of input paths.
    #[getter]
    fn paths(&self) -> usize {
        self.inner.paths
    }

    /// Number of paths used.
    #[getter]
    fn valid(&self) -> usize {
        self.inner.valid
    }

    /// Wall-clock time of the compression in seconds.
    #[getter]
    fn time_s(&self) -> f64 {
        self.inner.time_s
    }

    /// The modes as a ModeSet (no roadmap), as `pathmodes compress --mcap` exports them.
    #[getter]
    fn mode_set(&self) -> ModeSet {
        ModeSet {
            inner: self.set.clone(),
        }
    }

    /// Write the compression as JSON (the format of `pathmodes compress --json`).
    fn to_json(&self, path: PathBuf) -> PyResult<()> {
        let text = serde_json::to_string(&self.inner)
            .map_err(|e| value_error(format!("cannot serialize the compression: {e}")))?;
        pathmodes::io::write_atomic(&path, text.as_bytes()).map_err(to_py_err)
    }

    /// Write the modes as MCAP (what `pathmodes compress --mcap` writes).
    fn to_mcap(&self, path: PathBuf) -> PyResult<()> {
        pathmodes::io::mcap::write_mcap(&self.set, &path).map_err(to_py_err)
    }

    fn __len__(&self) -> usize {
        self.inner.modes.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "Compression(paths={}, valid={}, modes={}, compression_ratio={:.1})",
            self.inner.paths,
            self.inner.valid,
            self.inner.modes.len(),
            self.inner.compression_ratio
        )
    }
}
