//! [`RobotFiles`]: where a robot's URDF, SRDF and spherized URDF are.

use crate::error::{Error, Result, invalid};
use std::path::{Path, PathBuf};

/// The files of one robot: its URDF, and optionally its SRDF and spherized URDF.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RobotFiles {
    /// The URDF.
    pub urdf: PathBuf,
    /// The SRDF (planning groups, disabled collision pairs).
    pub srdf: Option<PathBuf>,
    /// A URDF whose collision elements are spheres (for `model = "spheres"`).
    pub spherized: Option<PathBuf>,
}

impl RobotFiles {
    /// A URDF with its spherized twin `<stem>_spherized.urdf` beside it, when that exists.
    pub fn with_urdf(urdf: PathBuf, srdf: Option<PathBuf>) -> Self {
        let spherized = urdf
            .file_stem()
            .map(|stem| urdf.with_file_name(format!("{}_spherized.urdf", stem.to_string_lossy())))
            .filter(|p| p.is_file() && *p != urdf);
        Self {
            urdf,
            srdf,
            spherized,
        }
    }

    /// The robot files in folder `dir`, found by name: the one `*.urdf` that does not end
    /// in `_spherized.urdf` is the URDF, `*_spherized.urdf` the spherized model, and the
    /// one `*.srdf` the SRDF (optional). Several candidates for one role are an error.
    ///
    /// ```no_run
    /// let files = pathmodes::io::RobotFiles::find_in("robots/arm6".as_ref()).unwrap();
    /// assert!(files.urdf.ends_with("arm6.urdf"));
    /// ```
    pub fn find_in(dir: &Path) -> Result<Self> {
        let entries = std::fs::read_dir(dir).map_err(|source| Error::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let mut names: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_file())
            .collect();
        names.sort();
        let ends = |p: &PathBuf, suffix: &str| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().to_ascii_lowercase().ends_with(suffix))
        };
        let pick = |role: &str, found: Vec<&PathBuf>| -> Result<Option<PathBuf>> {
            match found.as_slice() {
                [] => Ok(None),
                [one] => Ok(Some((*one).clone())),
                several => Err(invalid(format!(
                    "{}: several {role} files ({}); keep one",
                    dir.display(),
                    several
                        .iter()
                        .map(|p| p.display().to_string())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))),
            }
        };
        let spherized = pick(
            "spherized URDF",
            names
                .iter()
                .filter(|p| ends(p, "_spherized.urdf"))
                .collect(),
        )?;
        let urdf = pick(
            "URDF",
            names
                .iter()
                .filter(|p| ends(p, ".urdf") && !ends(p, "_spherized.urdf"))
                .collect(),
        )?
        .ok_or_else(|| invalid(format!("{}: no *.urdf robot description", dir.display())))?;
        let srdf = pick("SRDF", names.iter().filter(|p| ends(p, ".srdf")).collect())?;
        Ok(Self {
            urdf,
            srdf,
            spherized,
        })
    }
}
