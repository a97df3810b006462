//! Reading mesh files (STL, OBJ, COLLADA/DAE) with `mesh-loader` into vertices and
//! triangles in parry's `f32` types.

use crate::error::{Error, Result};
use parry3d::math::Vector;
use std::path::Path;

/// The triangles of a mesh file: vertices (scaled) and vertex-index triples.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MeshData {
    /// Vertex positions, scaled.
    pub vertices: Vec<Vector>,
    /// Triangles as indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
}

/// Read every mesh of the file at `path` (all of them concatenated) and scale the
/// vertices by `scale` per axis.
///
/// Fails with [`Error::Io`] when the file cannot be read and [`Error::Mesh`] when it does
/// not parse, has no triangles, or has non-finite or out-of-range data.
///
/// ```
/// use pathmodes::collision::mesh::load_mesh;
/// let dir = std::env::temp_dir().join(format!("pathmodes-doc-mesh-{}", std::process::id()));
/// std::fs::create_dir_all(&dir).unwrap();
/// let file = dir.join("tri.obj");
/// std::fs::write(&file, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
/// let mesh = load_mesh(&file, [2.0, 2.0, 2.0]).unwrap();
/// assert_eq!(mesh.triangles.len(), 1);
/// assert_eq!(mesh.vertices[1].x, 2.0);
/// assert!(load_mesh(&dir.join("missing.obj"), [1.0; 3]).is_err());
/// ```
pub fn load_mesh(path: &Path, scale: [f64; 3]) -> Result<MeshData> {
    let bad = |message: String| Error::Mesh {
        path: path.to_path_buf(),
        message,
    };
    if scale.iter().any(|s| !s.is_finite() || *s == 0.0) {
        return Err(bad(format!(
            "scale {scale:?} must be finite and non-zero on every axis"
        )));
    }
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let scene = mesh_loader::Loader::default()
        .load_from_slice(&bytes, path)
        .map_err(|e| bad(format!("cannot read the mesh: {e}")))?;
    let mut data = MeshData::default();
    for mesh in &scene.meshes {
        let offset = u32::try_from(data.vertices.len())
            .map_err(|_| bad("more than 2^32 vertices".into()))?;
        let count = mesh.vertices.len();
        for face in &mesh.faces {
            if face.iter().any(|&i| i as usize >= count) {
                return Err(bad(format!(
                    "mesh {:?} has a face {face:?} with an index past its {count} vertices",
                    mesh.name
                )));
            }
            data.triangles.push(face.map(|i| i + offset));
        }
        for v in &mesh.vertices {
            if v.iter().any(|c| !c.is_finite()) {
                return Err(bad(format!("mesh {:?} has a non-finite vertex", mesh.name)));
            }
            data.vertices.push(Vector::new(
                (f64::from(v[0]) * scale[0]) as f32,
                (f64::from(v[1]) * scale[1]) as f32,
                (f64::from(v[2]) * scale[2]) as f32,
            ));
        }
    }
    if data.triangles.is_empty() {
        return Err(bad("the file has no triangles".into()));
    }
    Ok(data)
}
