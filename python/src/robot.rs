//! `Robot`: an arm loaded once (kinematics, SRDF, collision model) to make many problems
//! from MoveIt files, as `pathmodes bench mbm` does.

use crate::errors::to_py_err;
use crate::problem::{Problem, from_loaded};
use pathmodes::io::{ArmRobot, RobotFiles};
use pyo3::prelude::*;
use std::path::PathBuf;

/// A robot arm: its URDF, SRDF and collision model, loaded once.
///
/// `Robot.find_in(folder)` picks the folder's URDF (`*.urdf`, not `*_spherized.urdf`)
/// and SRDF (`*.srdf`) as `pathmodes bench mbm --robot folder` does; `moveit_problem`
/// then makes a problem of a planning scene and a motion-plan request without loading
/// the robot again (which `Problem.from_moveit` does on each call).
#[pyclass(frozen, module = "pathmodes")]
pub struct Robot {
    inner: ArmRobot,
    urdf: PathBuf,
}

#[pymethods]
impl Robot {
    /// The robot of a folder, with collision model `model` ("convex-parts", "convex",
    /// "exact" or "spheres": search and return on it alone). Default: the spheres, every
    /// returned mode certified on "convex-parts", when the folder has a spherized URDF;
    /// else "convex-parts".
    #[staticmethod]
    #[pyo3(signature = (folder, model = None))]
    fn find_in(folder: PathBuf, model: Option<String>) -> PyResult<Robot> {
        let files = RobotFiles::find_in(&folder).map_err(to_py_err)?;
        let urdf = files.urdf.clone();
        let inner = ArmRobot::load(&files, model.as_deref()).map_err(to_py_err)?;
        Ok(Robot { inner, urdf })
    }

    /// The problem of a MoveIt planning scene and motion-plan request, as
    /// `Problem.from_moveit` makes it. A start or goal out of bounds or in collision
    /// raises InvalidStateError (a ValueError).
    #[pyo3(signature = (scene, request, group = None))]
    fn moveit_problem(
        &self,
        py: Python<'_>,
        scene: PathBuf,
        request: PathBuf,
        group: Option<String>,
    ) -> PyResult<Problem> {
        let loaded = self
            .inner
            .moveit_problem(&scene, &request, group.as_deref())
            .map_err(to_py_err)?;
        from_loaded(py, loaded)
    }

    /// The URDF file, as found.
    #[getter]
    fn urdf(&self) -> PathBuf {
        self.urdf.clone()
    }

    /// The name of the collision model the search runs on ("convex-parts", "convex",
    /// "exact" or "spheres").
    #[getter]
    fn model(&self) -> &'static str {
        self.inner.model_name()
    }

    /// The model that certifies the returned modes ("convex-parts" after a default
    /// sphere search), or None.
    #[getter]
    fn certified(&self) -> Option<&'static str> {
        self.inner.certified_by()
    }

    fn __repr__(&self) -> String {
        format!(
            "Robot(urdf={:?}, model={:?})",
            self.urdf.display().to_string(),
            self.inner.model_name()
        )
    }
}
