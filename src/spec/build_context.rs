//! [`BuildContext`]: what building a problem may need besides its problem file — the
//! folder its paths are relative to, a place for warnings, and the readers of the files
//! it names ([`FileReaders`]), which live above the specs (in `io`) and so are handed in.

use super::ProblemFile;
use crate::collision::PlacedShape;
use crate::error::{Result, invalid};
use crate::problem::Problem;
use crate::space::Arm;
use std::path::Path;

/// What a kind's [`build`](super::SpaceKind::build) gets besides the problem file.
///
/// ```
/// use pathmodes::space::Plane;
/// use pathmodes::spec::{BuildContext, NoFiles, ProblemFile, SpaceKind, SpaceTable};
/// let file: ProblemFile = toml::from_str(r#"
///     name = "empty"
///     space = { kind = "plane", bounds = [[0.0, 4.0], [0.0, 3.0]] }
///     query = { start = [0.5, 0.5], goal = [3.5, 2.5] }
/// "#).unwrap();
/// let spec = Plane::read(&file.space).unwrap();
/// let mut warnings = Vec::new();
/// let mut cx = BuildContext { base: ".".as_ref(), warnings: &mut warnings, files: &NoFiles };
/// let problem = Plane::build(&spec, file, &mut cx).unwrap();
/// assert_eq!((problem.start, problem.goal), ([0.5, 0.5], [3.5, 2.5]));
/// assert!(warnings.is_empty());
/// ```
pub struct BuildContext<'a> {
    /// The folder the problem file's paths (meshes, scenes, robots) are relative to.
    pub base: &'a Path,
    /// Things the reader fixed and the user should know about (e.g. a non-unit
    /// quaternion normalized).
    pub warnings: &'a mut Vec<String>,
    /// The readers of the other files a problem file may name.
    pub files: &'a dyn FileReaders,
}

/// The readers of the files a problem file names besides itself, for the kinds that use
/// them (`io` implements it; [`NoFiles`] reads none).
pub trait FileReaders {
    /// The obstacles of the MoveIt planning scene at `path`, and notes about what was
    /// left out or fixed.
    fn moveit_scene(&self, path: &Path) -> Result<(Vec<PlacedShape>, Vec<String>)>;

    /// The problem of an `arm` problem file (its robot files relative to `base`) among
    /// `obstacles`.
    fn arm_problem(
        &self,
        file: ProblemFile,
        base: &Path,
        obstacles: Vec<PlacedShape>,
        warnings: &mut Vec<String>,
    ) -> Result<Problem<Arm>>;
}

/// [`FileReaders`] that read no file: for problems described without any (every kind
/// but `arm`, without `world.moveit_scene`).
///
/// ```
/// use pathmodes::spec::{FileReaders, NoFiles};
/// let err = NoFiles.moveit_scene("scene.yaml".as_ref()).unwrap_err().to_string();
/// assert!(err.contains("scene.yaml"), "{err}");
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct NoFiles;

impl FileReaders for NoFiles {
    fn moveit_scene(&self, path: &Path) -> Result<(Vec<PlacedShape>, Vec<String>)> {
        Err(refused(path))
    }

    fn arm_problem(
        &self,
        file: ProblemFile,
        base: &Path,
        _: Vec<PlacedShape>,
        _: &mut Vec<String>,
    ) -> Result<Problem<Arm>> {
        let urdf = file.robot.urdf.unwrap_or_default();
        Err(refused(&base.join(urdf)))
    }
}

fn refused(path: &Path) -> crate::Error {
    invalid(format!(
        "{}: this problem is built without reading files",
        path.display()
    ))
}
