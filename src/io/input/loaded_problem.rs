//! [`LoadedProblem`]: a problem with what its file says about it.

use super::AnyProblem;
use crate::spec::{Expect, Scene};
use std::path::PathBuf;

/// A problem with what its file says it is known to contain.
pub struct LoadedProblem {
    /// The typed problem.
    pub problem: AnyProblem,
    /// The file's `[expect]` table.
    pub expect: Expect,
    /// The file it came from, if any.
    pub path: Option<PathBuf>,
    /// What the problem looks like, for pictures and viewers.
    pub scene: Scene,
    /// Things the reader fixed and the user should know about (e.g. a non-unit quaternion
    /// normalized); the command-line tool prints them on stderr.
    pub warnings: Vec<String>,
}
