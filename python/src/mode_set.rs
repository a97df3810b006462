//! `ModeSet` and `Mode`: the result of a run, with paths as numpy arrays.

use crate::errors::{to_py_err, value_error};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pathmodes::io::write_atomic;
use pathmodes::modes::ModeRecord;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The modes a run found, cheapest first, and how the run ended.
///
/// The same result `pathmodes run --json` writes; `to_json` writes it in that format.
#[pyclass(frozen, module = "pathmodes")]
pub struct ModeSet {
    pub(crate) inner: pathmodes::ModeSet,
}

#[pymethods]
impl ModeSet {
    /// The modes, cheapest first (a new list of `Mode` objects on each access).
    #[getter]
    fn modes(&self) -> Vec<Mode> {
        self.inner
            .modes
            .iter()
            .map(|record| Mode {
                record: record.clone(),
            })
            .collect()
    }

    /// What stopped the run: "converged", "time_limit", "iterations" or "interrupted".
    #[getter]
    fn termination(&self) -> &'static str {
        self.inner.termination.as_str()
    }

    /// Whether the roadmap and every mode converged.
    #[getter]
    fn converged(&self) -> bool {
        self.inner.converged
    }

    /// Number of vertices of the final sparse roadmap.
    #[getter]
    fn roadmap_vertices(&self) -> usize {
        self.inner.roadmap.vertices
    }

    /// Number of edges of the final sparse roadmap.
    #[getter]
    fn roadmap_edges(&self) -> usize {
        self.inner.roadmap.edges
    }

    /// Estimator iterations (roadmap samples plus mode-database steps).
    #[getter]
    fn iterations(&self) -> u64 {
        self.inner.iterations
    }

    /// Wall-clock time of the estimation in seconds.
    #[getter]
    fn time_s(&self) -> f64 {
        self.inner.time_s
    }

    /// Seconds from the start of the run to the first start→goal path, if one was found.
    #[getter]
    fn first_path_s(&self) -> Option<f64> {
        self.inner.first_path_s
    }

    /// The seed the run used.
    #[getter]
    fn seed(&self) -> u64 {
        self.inner.seed
    }

    /// The problem's name.
    #[getter]
    fn problem(&self) -> &str {
        &self.inner.problem
    }

    /// The space kind ("plane", "torus", "se3", ...).
    #[getter]
    fn space(&self) -> &str {
        &self.inner.space
    }

    /// For arms, the joint names a state's coordinates are positions of; otherwise None.
    #[getter]
    fn joint_names(&self) -> Option<Vec<String>> {
        self.inner.joint_names.clone()
    }

    /// Write the result as JSON (the format of `pathmodes run --json`), replacing the
    /// file atomically; without a path, return that text instead. Raises OSError when
    /// the file cannot be written.
    #[pyo3(signature = (path = None))]
    fn to_json(&self, path: Option<PathBuf>) -> PyResult<Option<String>> {
        let text = serde_json::to_string_pretty(&self.inner).map_err(|e| {
            to_py_err(pathmodes::Error::Serialize {
                what: "the result".into(),
                message: e.to_string(),
            })
        })?;
        match path {
            Some(path) => write_atomic(&path, text.as_bytes())
                .map(|()| None)
                .map_err(to_py_err),
            None => Ok(Some(text)),
        }
    }

    /// The result in the JSON of `pathmodes run --json` (a file's text, or what
    /// `to_json()` returns), read back exactly: floats are parsed to the same bits they
    /// were written from. Raises ValueError when the text is not such a result.
    #[staticmethod]
    fn from_json(text: &str) -> PyResult<ModeSet> {
        let inner = serde_json::from_str(text)
            .map_err(|e| value_error(format!("not a pathmodes result: {e}")))?;
        Ok(ModeSet { inner })
    }

    /// A summary of the modes' class labels, as in the JSON: {"distinct": number of
    /// distinct labels, "shared": pairs [i, j] of modes with the same label,
    /// "unlabelled": modes without one}; None when no mode could be labelled.
    #[getter]
    fn classes<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(classes) = &self.inner.classes else {
            return Ok(None);
        };
        let text = serde_json::to_string(classes)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        py.import("json")?.call_method1("loads", (text,)).map(Some)
    }

    /// Write the result as MCAP (what `pathmodes run --mcap` writes: the problem, one
    /// message per mode, a Foxglove scene, and joint trajectories for arms).
    fn to_mcap(&self, path: PathBuf) -> PyResult<()> {
        pathmodes::io::mcap::write_mcap(&self.inner, &path).map_err(to_py_err)
    }

    /// The number of modes.
    fn __len__(&self) -> usize {
        self.inner.modes.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "ModeSet(problem={:?}, modes={}, termination={:?}, roadmap_vertices={})",
            self.inner.problem,
            self.inner.modes.len(),
            self.inner.termination.as_str(),
            self.inner.roadmap.vertices
        )
    }
}

/// One mode: a locally optimal path of its own homotopy class (as far as the estimator
/// can tell), densely interpolated.
#[pyclass(frozen, module = "pathmodes")]
pub struct Mode {
    record: ModeRecord,
}

#[pymethods]
impl Mode {
    /// Path length in the space's metric.
    #[getter]
    fn cost(&self) -> f64 {
        self.record.cost
    }

    /// Whether the optimizer had converged on this path.
    #[getter]
    fn converged(&self) -> bool {
        self.record.converged
    }

    /// Optimizer iterations applied to the path.
    #[getter]
    fn iterations(&self) -> u64 {
        self.record.iterations
    }

    /// The states along the path: a float64 array of shape (n, dimension of the space),
    /// in the space's coordinates (consecutive states at most 1% of the space's extent
    /// apart). A new array on each access.
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let width = self.record.states.first().map_or(0, Vec::len);
        rows(py, self.record.states.iter().map(|s| s.as_slice()), width)
    }

    /// The 3-D points of the states (z = 0 on the plane; a rigid body's origin): a float64
    /// array of shape (n, 3). A new array on each access.
    #[getter]
    fn points<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        rows(py, self.record.points.iter().map(|p| p.as_slice()), 3)
    }

    /// For arms, the paths of the keypoints that tell its modes apart (the group's tips
    /// and link origins): a dict from link name to a float64 array of shape (n, 3), one
    /// point per state; None for other spaces. New arrays on each access.
    #[getter]
    fn keypoints<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(keypoints) = &self.record.keypoints else {
            return Ok(None);
        };
        let dict = PyDict::new(py);
        for (name, track) in keypoints.names.iter().zip(&keypoints.points) {
            dict.set_item(name, rows(py, track.iter().map(|p| p.as_slice()), 3)?)?;
        }
        Ok(Some(dict))
    }

    /// The mode's homotopy class label where it can be computed exactly, else None.
    #[getter]
    fn label(&self) -> Option<&str> {
        self.record.class.as_deref()
    }

    fn __repr__(&self) -> String {
        let converged = if self.record.converged {
            "True"
        } else {
            "False"
        };
        format!(
            "Mode(cost={}, converged={converged}, states={}, label={:?})",
            self.record.cost,
            self.record.states.len(),
            self.record.class
        )
    }
}

impl From<ModeRecord> for Mode {
    fn from(record: ModeRecord) -> Self {
        Self { record }
    }
}

/// Rows of equal width as a 2-D numpy array.
fn rows<'py, 'a>(
    py: Python<'py>,
    rows: impl ExactSizeIterator<Item = &'a [f64]>,
    width: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let n = rows.len();
    let mut flat = Vec::with_capacity(n * width);
    for row in rows {
        flat.extend_from_slice(row);
    }
    let array = Array2::from_shape_vec((n, width), flat).map_err(|e| {
        pyo3::exceptions::PyRuntimeError::new_err(format!("ragged path states: {e}"))
    })?;
    Ok(array.into_pyarray(py))
}
