//! `Problem`: a planning problem from a file or from Python, and `load_problem`.

use crate::callback::Callback;
use crate::custom::{CustomSpec, custom_problem};
use crate::errors::{to_py_err, value_error};
use crate::mode_set::ModeSet;
use crate::run::run_detached;
use numpy::{IntoPyArray, PyArray1};
use pathmodes::io::{AnyProblem, Scene};
use pathmodes::problem::PlannerParams;
use pathmodes::space::StateSpace;
use pathmodes::with_problem;
use pyo3::exceptions::{PyTypeError, PyUserWarning};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;
use std::sync::Arc;

/// A planning problem: a space, a validity checker, start, goal and planner parameters.
///
/// Get one from a problem file with `load_problem(path)`, or build one around your own
/// collision checker with `Problem.custom(...)`; then `problem.run()`.
#[pyclass(frozen, module = "pathmodes")]
pub struct Problem {
    inner: AnyProblem,
    /// What the problem looks like (from its file), carried into results like the CLI's.
    scene: Option<Scene>,
    /// The Python validity checker of a custom problem.
    callback: Option<Arc<Callback>>,
}

/// Read and check a problem file (TOML, see `worlds/`).
///
/// Raises ValueError for a file that does not parse or a problem that makes no sense
/// (the message is the one `pathmodes run` prints), OSError when the file cannot be read.
/// What `pathmodes run` prints as `warning: ...` becomes a UserWarning.
#[pyfunction]
pub fn load_problem(py: Python<'_>, path: PathBuf) -> PyResult<Problem> {
    let loaded = pathmodes::io::load_problem(&path).map_err(to_py_err)?;
    from_loaded(py, loaded)
}

/// A problem from the text of a problem file (TOML), as `load_problem` reads a file:
/// what travels to a worker on another machine instead of a path it may not have.
///
/// `origin` names the text in error messages (`origin: ...`), and its folder is where
/// files the problem names (meshes, scenes) are looked for, as they would be beside a
/// problem file at `origin`.
#[pyfunction]
#[pyo3(signature = (text, origin = "<text>".into()))]
pub fn parse_problem(py: Python<'_>, text: &str, origin: PathBuf) -> PyResult<Problem> {
    let loaded = pathmodes::io::parse_problem(text, &origin).map_err(to_py_err)?;
    from_loaded(py, loaded)
}

/// The Python problem of a loaded problem file; its warnings become UserWarnings.
pub(crate) fn from_loaded(
    py: Python<'_>,
    loaded: pathmodes::io::LoadedProblem,
) -> PyResult<Problem> {
    for warning in &loaded.warnings {
        let message = std::ffi::CString::new(warning.replace('\0', " "))?;
        PyErr::warn(py, &py.get_type::<PyUserWarning>(), &message, 1)?;
    }
    Ok(Problem {
        inner: loaded.problem,
        scene: Some(loaded.scene),
        callback: None,
    })
}

impl Problem {
    /// The typed problem.
    pub(crate) fn any(&self) -> &AnyProblem {
        &self.inner
    }

    /// The Python validity checker of a custom problem.
    pub(crate) fn callback(&self) -> Option<&Callback> {
        self.callback.as_deref()
    }

    /// What the problem looks like, when it came from a file.
    pub(crate) fn scene(&self) -> Option<&Scene> {
        self.scene.as_ref()
    }
}

#[pymethods]
impl Problem {
    /// A problem whose validity checker is the Python callable `is_valid`.
    ///
    /// `is_valid(state)` gets a state as a tuple of floats in the space's coordinates
    /// (plane: (x, y); se2: (x, y, θ); se3: (x, y, z, qx, qy, qz, qw)) and returns whether
    /// it is free. Motions are checked by calling it at states every `resolution` along
    /// each segment. Each call takes the GIL for the call only and costs about 0.7 µs
    /// more than the function itself (measured: 1.8 µs per call for a two-disc check in
    /// plain Python, `python/benches/validity_cost.py`); an exception it raises stops the
    /// run and is raised by `run`.
    ///
    /// `space` is "plane", "se2" or "se3", `bounds` one [min, max] per position axis;
    /// `rotation_weight` (se2/se3, default 1.0) is the distance of one radian of turning;
    /// `planner` takes the keys of a problem file's [planner] table.
    #[staticmethod]
    #[pyo3(signature = (*, space = "plane", bounds, is_valid, start, goal, name = "custom",
                        planner = None, rotation_weight = None))]
    #[allow(clippy::too_many_arguments)] // Python keyword arguments
    fn custom(
        py: Python<'_>,
        space: &str,
        bounds: Vec<[f64; 2]>,
        is_valid: Bound<'_, PyAny>,
        start: Vec<f64>,
        goal: Vec<f64>,
        name: &str,
        planner: Option<Bound<'_, PyDict>>,
        rotation_weight: Option<f64>,
    ) -> PyResult<Problem> {
        if !is_valid.is_callable() {
            return Err(PyTypeError::new_err("is_valid must be callable"));
        }
        let params = planner_params(py, planner)?;
        let callback = Arc::new(Callback::new(is_valid.unbind()));
        let spec = CustomSpec {
            name: name.into(),
            space: space.into(),
            bounds,
            rotation_weight,
            start,
            goal,
            params,
        };
        let built = custom_problem(spec, &callback);
        if let Some(error) = callback.take_failure() {
            return Err(error);
        }
        Ok(Problem {
            inner: built.map_err(to_py_err)?,
            scene: None,
            callback: Some(callback),
        })
    }

    /// An arm problem from MoveIt files, as `pathmodes run --urdf U --srdf S --scene SCENE
    /// --request REQUEST [--group G] [--model M]`: the robot's URDF (and SRDF), a planning
    /// scene (obstacles) and a motion-plan request (start joint state, goal joint
    /// constraints). Joints outside the planning group are held at the request's values.
    /// `model` is the collision model: "convex-parts", "convex", "exact" or "spheres"
    /// (search and return on it alone); by default the spheres, certified on
    /// "convex-parts", when a spherized URDF is beside the URDF, else "convex-parts".
    #[staticmethod]
    #[pyo3(signature = (urdf, srdf, scene, request, group = None, model = None))]
    fn from_moveit(
        urdf: PathBuf,
        srdf: Option<PathBuf>,
        scene: PathBuf,
        request: PathBuf,
        group: Option<String>,
        model: Option<String>,
    ) -> PyResult<Problem> {
        let files = pathmodes::io::RobotFiles::with_urdf(urdf, srdf);
        let robot = pathmodes::io::ArmRobot::load(&files, model.as_deref()).map_err(to_py_err)?;
        let loaded = robot
            .moveit_problem(&scene, &request, group.as_deref())
            .map_err(to_py_err)?;
        Ok(Problem {
            inner: loaded.problem,
            scene: Some(loaded.scene),
            callback: None,
        })
    }

    /// Estimate the modes; returns a ModeSet.
    ///
    /// `seed` and `time_limit` (seconds) override the problem's [planner] values (seed 1
    /// and no limit unless the file says otherwise), like `pathmodes run --seed
    /// --time-limit`; so does `max_cost_ratio`. The GIL is released while planning.
    /// Ctrl-C (KeyboardInterrupt) stops the run, which then returns what it found with
    /// termination "interrupted".
    #[pyo3(signature = (seed = None, time_limit = None, max_cost_ratio = None))]
    fn run(
        &self,
        py: Python<'_>,
        seed: Option<u64>,
        time_limit: Option<f64>,
        max_cost_ratio: Option<f64>,
    ) -> PyResult<ModeSet> {
        let mut params = self.inner.params().clone();
        if let Some(seed) = seed {
            params.seed = seed;
        }
        if let Some(t) = time_limit {
            params.time_limit = Some(t);
        }
        if let Some(r) = max_cost_ratio {
            params.max_cost_ratio = Some(r);
        }
        params.validate().map_err(to_py_err)?;
        // As `pathmodes run` does: the scene with the parameters used, labels where the
        // scene allows exact ones, joint names.
        let set = run_detached(
            py,
            &self.inner,
            params,
            self.scene.clone(),
            self.callback.as_deref(),
        )?;
        Ok(ModeSet { inner: set })
    }

    /// Whether the state with these coordinates is free (by the problem's checker).
    fn is_valid(&self, state: Vec<f64>) -> PyResult<bool> {
        let free = with_problem!(&self.inner, p => {
            let s = p.space.state_from_coordinates(&state).map_err(to_py_err)?;
            p.is_valid(&s)
        });
        match self.callback.as_deref().and_then(Callback::take_failure) {
            Some(error) => Err(error),
            None => Ok(free),
        }
    }

    /// The problem's name.
    #[getter]
    fn name(&self) -> &str {
        self.inner.name()
    }

    /// The space kind ("plane", "sphere", "torus", "mobius", "klein", "se2", "se3").
    #[getter]
    fn space(&self) -> &'static str {
        self.inner.kind()
    }

    /// The start state's coordinates (float64 array).
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        with_problem!(&self.inner, p => p.space.coordinates(&p.start)).into_pyarray(py)
    }

    /// The goal state's coordinates (float64 array).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        with_problem!(&self.inner, p => p.space.coordinates(&p.goal)).into_pyarray(py)
    }

    /// The planner parameters (the [planner] table with its defaults filled in, ε and
    /// ε_E resolved on the problem's space as results record them).
    #[getter]
    fn planner<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let text = serde_json::to_string(&self.inner.resolved_params())
            .map_err(|e| value_error(format!("planner: {e}")))?;
        py.import("json")?.call_method1("loads", (text,))
    }

    fn __repr__(&self) -> String {
        format!(
            "Problem(name={:?}, space={:?})",
            self.inner.name(),
            self.inner.kind()
        )
    }
}

/// A [planner] table given as a Python dict, read as a problem file's would be.
fn planner_params(py: Python<'_>, planner: Option<Bound<'_, PyDict>>) -> PyResult<PlannerParams> {
    let Some(planner) = planner else {
        return Ok(PlannerParams::default());
    };
    let text: String = py
        .import("json")?
        .call_method1("dumps", (planner,))?
        .extract()?;
    serde_json::from_str(&text).map_err(|e| value_error(format!("planner: {e}")))
}
