//! Where a URDF mesh file name points on disk, without ROS.

use std::path::{Path, PathBuf};

/// The file a URDF `<mesh filename>` stands for, with `base_dir` the robot's folder
/// (the folder of the URDF file).
///
/// - `package://<pkg>/<rest>`: there is no ROS package index here, so the robot's folder
///   stands in for the package. The first of these that exists is taken:
///   `base_dir/<pkg>/<rest>` (the package is a subfolder, as in
///   `package://meshes/collision/link0.obj`), `base_dir/<rest>` (the robot folder *is*
///   the package), and `<ancestor>/<rest>` for the nearest ancestor of `base_dir`
///   named `<pkg>`. When none exists, `base_dir/<pkg>/<rest>` is returned, so that
///   the error of reading it names a plausible file.
/// - `file://<path>`: the path itself.
/// - anything else: relative to `base_dir` (absolute paths stay as they are).
///
/// ```
/// use pathmodes::robot::resolve_mesh_path;
/// use std::path::Path;
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-pkg-{}", std::process::id()));
/// std::fs::create_dir_all(dir.join("meshes")).unwrap();
/// std::fs::write(dir.join("meshes/a.stl"), "").unwrap();
/// assert_eq!(resolve_mesh_path("package://meshes/a.stl", &dir), dir.join("meshes/a.stl"));
/// assert_eq!(resolve_mesh_path("package://my_robot/meshes/a.stl", &dir), dir.join("meshes/a.stl"));
/// assert_eq!(resolve_mesh_path("meshes/a.stl", &dir), dir.join("meshes/a.stl"));
/// assert_eq!(resolve_mesh_path("file:///x/a.stl", &dir), Path::new("/x/a.stl"));
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
pub fn resolve_mesh_path(filename: &str, base_dir: &Path) -> PathBuf {
    if let Some(rest) = filename.strip_prefix("package://") {
        let (package, inside) = rest.split_once('/').unwrap_or((rest, ""));
        let mut candidates = vec![base_dir.join(rest), base_dir.join(inside)];
        candidates.extend(
            base_dir
                .ancestors()
                .filter(|a| a.file_name().is_some_and(|n| n == package))
                .map(|a| a.join(inside)),
        );
        return candidates
            .iter()
            .find(|c| !inside.is_empty() && c.is_file())
            .cloned()
            .unwrap_or_else(|| base_dir.join(rest));
    }
    if let Some(path) = filename.strip_prefix("file://") {
        return PathBuf::from(path);
    }
    base_dir.join(filename)
}
