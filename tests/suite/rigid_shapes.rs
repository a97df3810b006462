//! Shape and pose specs as read from problem files, mesh files (OBJ, STL, DAE) as convex
//! hulls and triangle meshes, and the real robot meshes of robots/panda and robots/ur5.

use crate::common;

use common::{CUBE, CUBE_FACES, data, scratch};
use pathmodes::Error;
use pathmodes::collision::{Body, PlacedShape, PoseSpec, ShapeSpec, World};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

#[derive(Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct File {
    robot: Vec<PlacedShape>,
    obstacles: Vec<PlacedShape>,
}

#[test]
fn problem_file_shapes_parse_and_round_trip() {
    let text = r#"
        robot = [
            { type = "box", size = [0.6, 0.3, 0.2], name = "chassis" },
            { type = "capsule", radius = 0.05, half_height = 0.2, pose = { xyz = [0.3, 0, 0], rpy = [0, 1.5707963267948966, 0] } },
        ]

        [[obstacles]]
        type = "cylinder"
        radius = 0.5
        half_height = 1
        pose = { xyz = [5, 5, 1], quat_xyzw = [0, 0, 0.3826834323650898, 0.9238795325112867] }

        [[obstacles]]
        type = "sphere"
        radius = 0.25

        [[obstacles]]
        type = "mesh"
        file = "meshes/rock.stl"
        scale = 0.001
    "#;
    let file: File = toml::from_str(text).unwrap();
    assert_eq!(
        file.robot[0].shape,
        ShapeSpec::Box {
            half_extents: [0.3, 0.15, 0.1]
        }
    );
    assert_eq!(file.obstacles[1].pose, PoseSpec::default());
    assert_eq!(
        file.obstacles[2].shape,
        ShapeSpec::Mesh {
            file: "meshes/rock.stl".into(),
            scale: [0.001; 3]
        }
    );
    let again: File = toml::from_str(&toml::to_string(&file).unwrap()).unwrap();
    assert_eq!(again, file);
}

#[test]
fn bad_shape_specs_are_rejected_with_the_key_named() {
    let cases = [
        ("type = \"box\"\nradius = 1", "radius"),
        (
            "type = \"box\"\nsize = [1, 1, 1]\nhalf_extents = [1, 1, 1]",
            "exactly one",
        ),
        ("type = \"box\"", "exactly one"),
        ("type = \"cone\"\nradius = 1", "unknown shape type"),
        ("type = \"sphere\"", "radius"),
        ("type = \"sphere\"\nradius = 1\ncolour = \"red\"", "colour"),
        ("type = \"convex_mesh\"", "file"),
        (
            "type = \"sphere\"\nradius = 1\npose = { xyz = [0, 0, 0], yaw = 1 }",
            "yaw",
        ),
    ];
    for (text, expected) in cases {
        let err = toml::from_str::<PlacedShape>(text).unwrap_err().to_string();
        assert!(err.contains(expected), "{text:?}: {err}");
    }
    // Sizes are checked when the shapes are built.
    for bad in [
        ShapeSpec::Sphere { radius: 0.0 },
        ShapeSpec::Box {
            half_extents: [1.0, f64::NAN, 1.0],
        },
        ShapeSpec::Cylinder {
            radius: 1.0,
            half_height: -1.0,
        },
        ShapeSpec::Capsule {
            radius: 1.0,
            half_height: -0.5,
        },
    ] {
        let spec = PlacedShape::new(bad.clone(), PoseSpec::default()).named("thing");
        let err = World::from_specs(&[spec], Path::new(".")).unwrap_err();
        assert!(
            matches!(&err, Error::Shape { what, .. } if what == "thing"),
            "{bad:?}: {err}"
        );
    }
}

#[test]
fn quaternions_are_normalized_with_a_note_and_zero_is_refused() {
    let spec = |q: [f64; 4]| {
        PlacedShape::new(
            ShapeSpec::Sphere { radius: 1.0 },
            PoseSpec::from_quat([0.0; 3], q),
        )
    };
    let world = World::from_specs(
        &[spec([0.0, 0.0, 0.0, 1.0]), spec([0.0, 0.0, 1.0, 1.0])],
        Path::new("."),
    )
    .unwrap();
    assert_eq!(world.notes().len(), 1, "{:?}", world.notes());
    assert!(
        world.notes()[0].contains("obstacle 1"),
        "{:?}",
        world.notes()
    );
    let err = World::from_specs(&[spec([0.0; 4])], Path::new(".")).unwrap_err();
    assert!(err.to_string().contains("zero"), "{err}");
}

fn cube_stl() -> String {
    let mut s = String::from("solid cube\n");
    for f in CUBE_FACES {
        s += " facet normal 0 0 0\n  outer loop\n";
        for v in f {
            let [x, y, z] = CUBE[v];
            s += &format!("   vertex {x} {y} {z}\n");
        }
        s += "  endloop\n endfacet\n";
    }
    s + "endsolid cube\n"
}

fn cube_obj() -> String {
    let mut s = String::new();
    for [x, y, z] in CUBE {
        s += &format!("v {x} {y} {z}\n");
    }
    for f in CUBE_FACES {
        s += &format!("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    }
    s
}

fn cube_dae() -> String {
    let positions: Vec<String> = CUBE.iter().flatten().map(|c| c.to_string()).collect();
    let indices: Vec<String> = CUBE_FACES.iter().flatten().map(|i| i.to_string()).collect();
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="cube" name="cube">
      <mesh>
        <source id="cube-positions">
          <float_array id="cube-positions-array" count="24">{}</float_array>
          <technique_common>
            <accessor source="#cube-positions-array" count="8" stride="3">
              <param name="X" type="float"/>
              <param name="Y" type="float"/>
              <param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="cube-vertices">
          <input semantic="POSITION" source="#cube-positions"/>
        </vertices>
        <triangles count="12">
          <input semantic="VERTEX" source="#cube-vertices" offset="0"/>
          <p>{}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene">
      <node id="cube-node"><instance_geometry url="#cube"/></node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"##,
        positions.join(" "),
        indices.join(" ")
    )
}

#[test]
fn mesh_files_become_hulls_and_triangle_meshes() {
    let dir = scratch("meshes");
    std::fs::create_dir_all(dir.join("m")).unwrap();
    std::fs::write(dir.join("m/cube.stl"), cube_stl()).unwrap();
    std::fs::write(dir.join("m/cube.obj"), cube_obj()).unwrap();
    std::fs::write(dir.join("m/cube.dae"), cube_dae()).unwrap();
    for name in ["m/cube.stl", "m/cube.obj", "m/cube.dae"] {
        for convex in [true, false] {
            let (file, scale) = (PathBuf::from(name), [0.5, 0.5, 2.0]);
            let shape = if convex {
                ShapeSpec::ConvexMesh { file, scale }
            } else {
                ShapeSpec::Mesh { file, scale }
            };
            let what = format!("{name} as {}", shape.kind());
            let body = Body::from_specs(&[PlacedShape::new(shape, PoseSpec::default())], &dir)
                .unwrap_or_else(|e| panic!("{what}: {e}"));
            let aabb = body.parts()[0].shape.compute_local_aabb();
            assert!(
                (aabb.maxs.x - 0.5).abs() < 1e-6 && (aabb.maxs.z - 2.0).abs() < 1e-6,
                "{what}: {aabb:?}"
            );
            let expected = (0.25f64 + 0.25 + 4.0).sqrt();
            assert!(
                (body.reach() - expected).abs() < 1e-3,
                "{what}: reach {}",
                body.reach()
            );
        }
    }
    // A missing file names the path; a broken or flat one says what is wrong.
    let missing = PlacedShape::new(
        ShapeSpec::Mesh {
            file: "m/none.stl".into(),
            scale: [1.0; 3],
        },
        PoseSpec::default(),
    );
    let err = Body::from_specs(&[missing], &dir).unwrap_err();
    assert!(
        matches!(&err, Error::Io { path, .. } if path.ends_with("m/none.stl")),
        "{err}"
    );
    // A flat hull is a plate, and fine; points on a line have no hull.
    std::fs::write(
        dir.join("m/flat.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n",
    )
    .unwrap();
    let flat = PlacedShape::new(
        ShapeSpec::ConvexMesh {
            file: "m/flat.obj".into(),
            scale: [1.0; 3],
        },
        PoseSpec::default(),
    );
    Body::from_specs(&[flat], &dir).unwrap();
    std::fs::write(
        dir.join("m/line.obj"),
        "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
    )
    .unwrap();
    let line = PlacedShape::new(
        ShapeSpec::ConvexMesh {
            file: "m/line.obj".into(),
            scale: [1.0; 3],
        },
        PoseSpec::default(),
    );
    let err = Body::from_specs(&[line], &dir).unwrap_err();
    assert!(
        matches!(&err, Error::Mesh { .. }) && err.to_string().contains("hull"),
        "{err}"
    );
    std::fs::write(dir.join("m/empty.obj"), "# nothing\n").unwrap();
    let empty = PlacedShape::new(
        ShapeSpec::Mesh {
            file: "m/empty.obj".into(),
            scale: [1.0; 3],
        },
        PoseSpec::default(),
    );
    let err = Body::from_specs(&[empty], &dir).unwrap_err();
    assert!(matches!(&err, Error::Mesh { .. }), "{err}");
    let zero_scale = PlacedShape::new(
        ShapeSpec::Mesh {
            file: "m/cube.obj".into(),
            scale: [1.0, 0.0, 1.0],
        },
        PoseSpec::default(),
    );
    assert!(Body::from_specs(&[zero_scale], &dir).is_err());
}

#[test]
fn real_robot_meshes_load() {
    let robots = data("robots");
    for (file, convex) in [
        ("panda/meshes/collision/link0.obj", true),
        ("panda/meshes/collision/link6.obj", true),
        ("ur5/meshes/ur5/collision/forearm.stl", true),
        ("ur5/meshes/ur5/collision/base.stl", false),
    ] {
        let file = PathBuf::from(file);
        let shape = if convex {
            ShapeSpec::ConvexMesh {
                file: file.clone(),
                scale: [1.0; 3],
            }
        } else {
            ShapeSpec::Mesh {
                file: file.clone(),
                scale: [1.0; 3],
            }
        };
        let body = Body::from_specs(&[PlacedShape::new(shape, PoseSpec::default())], &robots)
            .unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        // Robot links are tens of centimetres across.
        assert!(
            body.reach() > 0.03 && body.reach() < 1.0,
            "{}: reach {}",
            file.display(),
            body.reach()
        );
    }
}
