//! The ROS 2 message definitions of the `ros2` profile (`ros2msg` schemas).
//!
//! The definitions are ROS 2 **Humble**'s (common_interfaces 4.2, moveit_msgs 2.2),
//! field for field and in order, without their comments; a schema is the `.msg` text of
//! the type followed by every type it depends on, each as a block that starts with a line
//! of 80 `=` and `MSG: pkg/Name`, as `ros2 bag record` writes it (dependencies depth
//! first, each type's own in sorted order, each type once).

/// Every message type the profile uses or depends on: (`pkg/msg/Name`, `.msg` text).
const DEFINITIONS: &[(&str, &str)] = &[
    ("builtin_interfaces/msg/Time", "int32 sec\nuint32 nanosec\n"),
    (
        "builtin_interfaces/msg/Duration",
        "int32 sec\nuint32 nanosec\n",
    ),
    (
        "std_msgs/msg/Header",
        "builtin_interfaces/Time stamp\nstring frame_id\n",
    ),
    (
        "std_msgs/msg/ColorRGBA",
        "float32 r\nfloat32 g\nfloat32 b\nfloat32 a\n",
    ),
    (
        "geometry_msgs/msg/Point",
        "float64 x\nfloat64 y\nfloat64 z\n",
    ),
    (
        "geometry_msgs/msg/Point32",
        "float32 x\nfloat32 y\nfloat32 z\n",
    ),
    (
        "geometry_msgs/msg/Vector3",
        "float64 x\nfloat64 y\nfloat64 z\n",
    ),
    (
        "geometry_msgs/msg/Quaternion",
        "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
    ),
    (
        "geometry_msgs/msg/Pose",
        "Point position\nQuaternion orientation\n",
    ),
    (
        "geometry_msgs/msg/PoseStamped",
        "std_msgs/Header header\nPose pose\n",
    ),
    (
        "geometry_msgs/msg/Transform",
        "Vector3 translation\nQuaternion rotation\n",
    ),
    (
        "geometry_msgs/msg/Twist",
        "Vector3 linear\nVector3 angular\n",
    ),
    (
        "geometry_msgs/msg/Wrench",
        "Vector3 force\nVector3 torque\n",
    ),
    ("geometry_msgs/msg/Polygon", "Point32[] points\n"),
    (
        "nav_msgs/msg/Path",
        "std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n",
    ),
    (
        "trajectory_msgs/msg/JointTrajectory",
        "std_msgs/Header header\nstring[] joint_names\nJointTrajectoryPoint[] points\n",
    ),
    (
        "trajectory_msgs/msg/JointTrajectoryPoint",
        "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\n\
         builtin_interfaces/Duration time_from_start\n",
    ),
    (
        "trajectory_msgs/msg/MultiDOFJointTrajectory",
        "std_msgs/Header header\nstring[] joint_names\nMultiDOFJointTrajectoryPoint[] points\n",
    ),
    (
        "trajectory_msgs/msg/MultiDOFJointTrajectoryPoint",
        "geometry_msgs/Transform[] transforms\ngeometry_msgs/Twist[] velocities\n\
         geometry_msgs/Twist[] accelerations\nbuiltin_interfaces/Duration time_from_start\n",
    ),
    (
        "sensor_msgs/msg/JointState",
        "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\n\
         float64[] effort\n",
    ),
    (
        "sensor_msgs/msg/MultiDOFJointState",
        "std_msgs/Header header\nstring[] joint_names\ngeometry_msgs/Transform[] transforms\n\
         geometry_msgs/Twist[] twist\ngeometry_msgs/Wrench[] wrench\n",
    ),
    (
        "sensor_msgs/msg/CompressedImage",
        "std_msgs/Header header\nstring format\nuint8[] data\n",
    ),
    (
        "visualization_msgs/msg/Marker",
        "int32 ARROW=0\nint32 CUBE=1\nint32 SPHERE=2\nint32 CYLINDER=3\nint32 LINE_STRIP=4\n\
         int32 LINE_LIST=5\nint32 CUBE_LIST=6\nint32 SPHERE_LIST=7\nint32 POINTS=8\n\
         int32 TEXT_VIEW_FACING=9\nint32 MESH_RESOURCE=10\nint32 TRIANGLE_LIST=11\n\
         int32 ADD=0\nint32 MODIFY=0\nint32 DELETE=2\nint32 DELETEALL=3\n\
         std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\n\
         geometry_msgs/Pose pose\ngeometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\n\
         builtin_interfaces/Duration lifetime\nbool frame_locked\ngeometry_msgs/Point[] points\n\
         std_msgs/ColorRGBA[] colors\nstring texture_resource\n\
         sensor_msgs/CompressedImage texture\nUVCoordinate[] uv_coordinates\nstring text\n\
         string mesh_resource\nMeshFile mesh_file\nbool mesh_use_embedded_materials\n",
    ),
    ("visualization_msgs/msg/MarkerArray", "Marker[] markers\n"),
    (
        "visualization_msgs/msg/UVCoordinate",
        "float32 u\nfloat32 v\n",
    ),
    (
        "visualization_msgs/msg/MeshFile",
        "string filename\nuint8[] data\n",
    ),
    (
        "moveit_msgs/msg/DisplayTrajectory",
        "string model_id\nRobotTrajectory[] trajectory\nRobotState trajectory_start\n",
    ),
    (
        "moveit_msgs/msg/RobotTrajectory",
        "trajectory_msgs/JointTrajectory joint_trajectory\n\
         trajectory_msgs/MultiDOFJointTrajectory multi_dof_joint_trajectory\n",
    ),
    (
        "moveit_msgs/msg/RobotState",
        "sensor_msgs/JointState joint_state\nsensor_msgs/MultiDOFJointState multi_dof_joint_state\n\
         AttachedCollisionObject[] attached_collision_objects\nbool is_diff\n",
    ),
    (
        "moveit_msgs/msg/AttachedCollisionObject",
        "string link_name\nCollisionObject object\nstring[] touch_links\n\
         trajectory_msgs/JointTrajectory detach_posture\nfloat64 weight\n",
    ),
    (
        "moveit_msgs/msg/CollisionObject",
        "std_msgs/Header header\ngeometry_msgs/Pose pose\nstring id\n\
         object_recognition_msgs/ObjectType type\nshape_msgs/SolidPrimitive[] primitives\n\
         geometry_msgs/Pose[] primitive_poses\nshape_msgs/Mesh[] meshes\n\
         geometry_msgs/Pose[] mesh_poses\nshape_msgs/Plane[] planes\n\
         geometry_msgs/Pose[] plane_poses\nstring[] subframe_names\n\
         geometry_msgs/Pose[] subframe_poses\nbyte ADD=0\nbyte REMOVE=1\nbyte APPEND=2\n\
         byte MOVE=3\nbyte operation\n",
    ),
    (
        "object_recognition_msgs/msg/ObjectType",
        "string key\nstring db\n",
    ),
    (
        "shape_msgs/msg/SolidPrimitive",
        "uint8 BOX=1\nuint8 SPHERE=2\nuint8 CYLINDER=3\nuint8 CONE=4\nuint8 PRISM=5\n\
         uint8 type\nfloat64[<=3] dimensions\nuint8 BOX_X=0\nuint8 BOX_Y=1\nuint8 BOX_Z=2\n\
         uint8 SPHERE_RADIUS=0\nuint8 CYLINDER_HEIGHT=0\nuint8 CYLINDER_RADIUS=1\n\
         uint8 CONE_HEIGHT=0\nuint8 CONE_RADIUS=1\nuint8 PRISM_HEIGHT=0\n\
         geometry_msgs/Polygon polygon\n",
    ),
    (
        "shape_msgs/msg/Mesh",
        "MeshTriangle[] triangles\ngeometry_msgs/Point[] vertices\n",
    ),
    ("shape_msgs/msg/MeshTriangle", "uint32[3] vertex_indices\n"),
    ("shape_msgs/msg/Plane", "float64[4] coef\n"),
];

/// `trajectory_msgs/msg/JointTrajectory`.
pub const JOINT_TRAJECTORY: &str = "trajectory_msgs/msg/JointTrajectory";
/// `nav_msgs/msg/Path`.
pub const PATH: &str = "nav_msgs/msg/Path";
/// `visualization_msgs/msg/MarkerArray`.
pub const MARKER_ARRAY: &str = "visualization_msgs/msg/MarkerArray";
/// `moveit_msgs/msg/DisplayTrajectory`.
pub const DISPLAY_TRAJECTORY: &str = "moveit_msgs/msg/DisplayTrajectory";

/// The ROS 2 primitive types (no definition of their own).
const PRIMITIVES: &[&str] = &[
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32",
    "uint32", "int64", "uint64", "string", "wstring",
];

/// The `.msg` text of `name` (`pkg/msg/Name`), if it is one of ours.
fn definition(name: &str) -> Option<&'static str> {
    DEFINITIONS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
}

/// The message types a definition's fields name (`pkg/msg/Name`), sorted, each once.
/// A type without a package is of `package`'s.
fn dependencies(text: &str, package: &str) -> Vec<String> {
    let mut out: Vec<String> = text
        .lines()
        .filter_map(|line| {
            let line = line.split('#').next().unwrap_or("").trim();
            let mut words = line.split_whitespace();
            let (ty, field) = (words.next()?, words.next()?);
            // `TYPE NAME=VALUE` is a constant (always of a primitive type).
            if field.contains('=') {
                return None;
            }
            let ty = ty.split('[').next().unwrap_or(ty);
            // Bounded strings (`string<=5`) are strings.
            let base = ty.split("<=").next().unwrap_or(ty);
            if PRIMITIVES.contains(&base) {
                return None;
            }
            Some(match ty.split_once('/') {
                Some((pkg, name)) => format!("{pkg}/msg/{name}"),
                None => format!("{package}/msg/{ty}"),
            })
        })
        .collect();
    out.sort();
    out.dedup();
    out
}

/// The `ros2msg` schema of `name` (`pkg/msg/Name`): its text and every dependency's.
///
/// ```
/// let s = pathmodes::io::mcap::ros2_schema("nav_msgs/msg/Path").unwrap();
/// assert!(s.starts_with("std_msgs/Header header\ngeometry_msgs/PoseStamped[] poses\n"));
/// let sep = format!("\n{}\nMSG: ", "=".repeat(80));
/// for dep in ["std_msgs/Header", "builtin_interfaces/Time", "geometry_msgs/PoseStamped",
///             "geometry_msgs/Pose", "geometry_msgs/Point", "geometry_msgs/Quaternion"] {
///     assert_eq!(s.matches(&format!("{sep}{dep}\n")).count(), 1, "{dep}");
/// }
/// assert!(pathmodes::io::mcap::ros2_schema("nav_msgs/msg/Odometry").is_none());
/// ```
pub fn ros2_schema(name: &str) -> Option<String> {
    let mut out = definition(name)?.to_string();
    let mut seen = vec![name.to_string()];
    append_dependencies(name, &mut seen, &mut out)?;
    Some(out)
}

fn append_dependencies(name: &str, seen: &mut Vec<String>, out: &mut String) -> Option<()> {
    let package = name.split('/').next()?;
    for dep in dependencies(definition(name)?, package) {
        if seen.contains(&dep) {
            continue;
        }
        seen.push(dep.clone());
        let text = definition(&dep)?;
        out.push('\n');
        out.push_str(&"=".repeat(80));
        out.push_str("\nMSG: ");
        out.push_str(&dep.replacen("/msg/", "/", 1));
        out.push('\n');
        out.push_str(text);
        append_dependencies(&dep, seen, out)?;
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_dependency_of_every_definition_is_defined() {
        for (name, text) in DEFINITIONS {
            let package = name.split('/').next().unwrap();
            for dep in dependencies(text, package) {
                assert!(definition(&dep).is_some(), "{name} needs {dep}");
            }
            assert!(ros2_schema(name).is_some(), "{name}");
        }
    }

    #[test]
    fn display_trajectory_pulls_in_the_collision_object_tree() {
        let s = ros2_schema(DISPLAY_TRAJECTORY).unwrap();
        for dep in [
            "moveit_msgs/RobotState",
            "moveit_msgs/CollisionObject",
            "shape_msgs/SolidPrimitive",
            "shape_msgs/MeshTriangle",
            "geometry_msgs/Point32",
            "object_recognition_msgs/ObjectType",
            "sensor_msgs/MultiDOFJointState",
            "geometry_msgs/Wrench",
        ] {
            assert_eq!(s.matches(&format!("MSG: {dep}\n")).count(), 1, "{dep}");
        }
        // Constants are not dependencies.
        assert_eq!(
            dependencies("byte ADD=0\nbyte operation\nstring<=3 s\n", "x"),
            Vec::<String>::new()
        );
    }
}
