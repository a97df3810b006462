//! `pathmodes.compress(paths, problem)`: a database of recorded paths compressed into its
//! modes, as `pathmodes compress` does it.

use crate::errors::{to_py_err, value_error};
use crate::mode_set::{Mode, ModeSet};
use crate::problem::Problem;
use numpy::ndarray::Array2;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLike2};
use pathmodes::io::RecordedPath;
use pathmodes::modes::{CompressOptions, compress as compress_paths};
use pathmodes::optimize::Simplifier;
use pathmodes::with_problem;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyTuple};
use std::path::PathBuf;

/// Compress recorded paths into the modes of `problem`.
///
/// `paths` is a sequence of arrays of shape (n, dimension of the space), states in the
/// space's coordinates (anything numpy.asarray turns into float64 works), or of the
/// entries `read_path_database` returns (which keep their sources and line numbers, and
/// the reason an entry is not a path record). Each path is checked against the problem,
/// optimized, and joined to the mode it converges to; paths that are invalid (in
/// collision, out of bounds, wrong width) are skipped and listed in `invalid`. The same
/// as `pathmodes compress` on a JSON-lines file of these paths. The GIL is released while
/// compressing.
#[pyfunction]
pub fn compress(
    py: Python<'_>,
    paths: Vec<Bound<'_, PyAny>>,
    problem: &Problem,
) -> PyResult<Compression> {
    let recorded: Vec<RecordedPath> = paths
        .iter()
        .enumerate()
        .map(|(i, item)| recorded_path(i, item))
        .collect::<PyResult<_>>()?;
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

/// One item of `compress`'s `paths`: an entry of `read_path_database` (a tuple `(source,
/// line, states or reason)`), or an array of states named `paths[i]`.
fn recorded_path(i: usize, item: &Bound<'_, PyAny>) -> PyResult<RecordedPath> {
    if let Ok(entry) = item.cast::<PyTuple>()
        && entry.len() == 3
        && entry.get_item(0)?.is_instance_of::<PyString>()
    {
        let body = entry.get_item(2)?;
        let states = match body.extract::<String>() {
            Ok(reason) => Err(reason),
            Err(_) => Ok(states_of(&body)?),
        };
        return Ok(RecordedPath {
            source: entry.get_item(0)?.extract()?,
            line: entry.get_item(1)?.extract()?,
            states,
        });
    }
    Ok(RecordedPath {
        source: format!("paths[{i}]"),
        line: None,
        states: Ok(states_of(item)?),
    })
}

/// The rows of a 2-D array-like; a ragged list of lists (which a database line can
/// hold, and the check then reports) as it is.
fn states_of(item: &Bound<'_, PyAny>) -> PyResult<Vec<Vec<f64>>> {
    match item.extract::<PyArrayLike2<'_, f64, AllowTypeChange>>() {
        Ok(array) => Ok(array
            .as_array()
            .rows()
            .into_iter()
            .map(|r| r.to_vec())
            .collect()),
        Err(error) => item.extract::<Vec<Vec<f64>>>().map_err(|_| error),
    }
}

/// Read a path database as `pathmodes compress` does: JSON lines (`{"states": [[...],
/// ...]}` per line, blank lines skipped) or an MCAP file written by pathmodes (its
/// modes). Returns its entries in input order, each a tuple `(source, line, states)`:
/// `source` is "line 12" (or "mode 3" of an MCAP file, whose `line` is None) and
/// `states` a float64 array of shape (n, width), or a list of lists when the rows are
/// ragged, or the reason (a str) the entry is not a path record. `compress` takes these
/// entries as they are, so that its result names lines as the command line's does.
#[pyfunction]
pub fn read_path_database<'py>(
    py: Python<'py>,
    path: PathBuf,
) -> PyResult<Vec<Bound<'py, PyTuple>>> {
    let entries = py
        .detach(|| pathmodes::io::read_path_database(&path))
        .map_err(to_py_err)?;
    entries
        .into_iter()
        .map(|entry| {
            let body: Bound<'py, PyAny> = match entry.states {
                Err(reason) => PyString::new(py, &reason).into_any(),
                Ok(states) => {
                    let width = states.first().map_or(0, Vec::len);
                    if states.iter().all(|s| s.len() == width) {
                        let rows = states.len();
                        let flat: Vec<f64> = states.into_iter().flatten().collect();
                        Array2::from_shape_vec((rows, width), flat)
                            .map_err(|e| value_error(format!("{}: {e}", entry.source)))?
                            .into_pyarray(py)
                            .into_any()
                    } else {
                        states.into_pyobject(py)?.into_any()
                    }
                }
            };
            (entry.source, entry.line, body).into_pyobject(py)
        })
        .collect()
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

    /// Write the compression as JSON (the format of `pathmodes compress --json`);
    /// without a path, return that text instead.
    #[pyo3(signature = (path = None))]
    fn to_json(&self, path: Option<PathBuf>) -> PyResult<Option<String>> {
        let text = serde_json::to_string(&self.inner)
            .map_err(|e| value_error(format!("cannot serialize the compression: {e}")))?;
        match path {
            Some(path) => pathmodes::io::write_atomic(&path, text.as_bytes())
                .map(|()| None)
                .map_err(to_py_err),
            None => Ok(Some(text)),
        }
    }

    /// A compression from the JSON of `pathmodes compress --json` (or `to_json()`), read
    /// back exactly; `problem`, when given, is drawn in its `to_mcap` export. Raises
    /// ValueError when the text is not such a compression.
    #[staticmethod]
    #[pyo3(signature = (text, problem = None))]
    fn from_json(text: &str, problem: Option<&Problem>) -> PyResult<Compression> {
        let inner: pathmodes::modes::Compression = serde_json::from_str(text)
            .map_err(|e| value_error(format!("not a pathmodes compression: {e}")))?;
        let mut set = inner.to_mode_set();
        set.scene = problem.and_then(|p| p.scene().cloned());
        Ok(Compression { inner, set })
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
