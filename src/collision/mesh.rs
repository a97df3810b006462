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
/// # std::fs::remove_dir_all(&dir).unwrap();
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

/// Whether a triangle mesh bounds a solid: closed (every edge shared by exactly two
/// triangles, after merging vertices at the same position), consistently oriented, and
/// which way its triangles face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Closure {
    /// Closed and consistently oriented; `outward` when the triangles' normals point out
    /// (a positive signed volume).
    Closed {
        /// Whether the winding gives outward normals.
        outward: bool,
    },
    /// Not a closed surface: `boundary_edges` edges have one triangle (or more than
    /// two, or two facing the same way).
    Open {
        /// Number of edges that are not shared by exactly two oppositely wound triangles.
        boundary_edges: usize,
    },
}

impl MeshData {
    /// Whether the mesh bounds a solid ([`Closure`]).
    ///
    /// ```
    /// use pathmodes::collision::mesh::{Closure, MeshData};
    /// use parry3d::math::Vector;
    /// let v = |x: f32, y: f32, z: f32| Vector::new(x, y, z);
    /// let vertices = vec![v(0.0, 0.0, 0.0), v(1.0, 0.0, 0.0), v(0.0, 1.0, 0.0), v(0.0, 0.0, 1.0)];
    /// let tetra = MeshData {
    ///     vertices: vertices.clone(),
    ///     triangles: vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    /// };
    /// assert_eq!(tetra.closure(), Closure::Closed { outward: true });
    /// let open = MeshData { vertices, triangles: vec![[0, 2, 1], [0, 1, 3]] };
    /// assert_eq!(open.closure(), Closure::Open { boundary_edges: 4 });
    /// ```
    pub fn closure(&self) -> Closure {
        use std::collections::HashMap;
        // Vertices at the same position are one (STL files repeat them per triangle).
        let mut ids: HashMap<[u32; 3], u32> = HashMap::new();
        let canonical: Vec<u32> = self
            .vertices
            .iter()
            .map(|p| {
                let key = [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
                let next = ids.len() as u32;
                *ids.entry(key).or_insert(next)
            })
            .collect();
        // Directed edges: a closed, consistently wound surface has each exactly once, and
        // its reverse exactly once.
        let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
        for t in &self.triangles {
            let c = t.map(|i| canonical[i as usize]);
            for (a, b) in [(c[0], c[1]), (c[1], c[2]), (c[2], c[0])] {
                if a != b {
                    *directed.entry((a, b)).or_insert(0) += 1;
                }
            }
        }
        let boundary_edges = directed
            .iter()
            .filter(|&(&(a, b), &n)| n != 1 || directed.get(&(b, a)) != Some(&1))
            .count();
        if boundary_edges > 0 {
            return Closure::Open { boundary_edges };
        }
        let volume: f64 = self
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| {
                    let p = self.vertices[i as usize];
                    [f64::from(p.x), f64::from(p.y), f64::from(p.z)]
                });
                let cross = [
                    b[1] * c[2] - b[2] * c[1],
                    b[2] * c[0] - b[0] * c[2],
                    b[0] * c[1] - b[1] * c[0],
                ];
                a[0] * cross[0] + a[1] * cross[1] + a[2] * cross[2]
            })
            .sum();
        Closure::Closed {
            outward: volume > 0.0,
        }
    }
}
