//! The `ros2` MCAP profile: a result as ROS 2 messages (CDR with `ros2msg` schemas), for
//! `ros2 bag play`, RViz, MoveIt and Foxglove.
//!
//! Channels (every message logged at time 0, header stamps 0, frame `world`):
//! - `/pathmodes/mode_<k>/trajectory` (`trajectory_msgs/msg/JointTrajectory`, arms): the
//!   mode's states as positions, `time_from_start` the joint-space distance travelled from
//!   the start at [`JOINT_SPEED`];
//! - `/pathmodes/mode_<k>/display` (`moveit_msgs/msg/DisplayTrajectory`, arms): the same
//!   trajectory for RViz's trajectory display, starting from the mode's first state;
//! - `/pathmodes/mode_<k>/path` (`nav_msgs/msg/Path`, every other space): a pose per
//!   state, at the state's 3-D point (a surface's embedding, a body's origin), oriented
//!   as the body (SE(2): about z by θ; SE(3): the state's quaternion), else the identity;
//! - `/pathmodes/markers` (`visualization_msgs/msg/MarkerArray`): the scene drawn as the
//!   default profile's `foxglove.SceneUpdate` draws it (bounds, surface, obstacles,
//!   start, goal, and every mode as a line strip of its 3-D points).

use super::cdr::CdrWriter;
use super::ros2_header::{header, pose, time};
use super::ros2_markers::marker_array;
use super::ros2_schemas::{DISPLAY_TRAJECTORY, JOINT_TRAJECTORY, MARKER_ARRAY, PATH, ros2_schema};
use super::schemas::{VERSION, result_metadata};
use crate::modes::ModeSet;
use mcap::records::MessageHeader;
use mcap::{WriteOptions, Writer};
use std::collections::BTreeMap;
use std::io::Cursor;

/// Speed of the joint trajectories' timing: 1 rad (or m, for prismatic joints) of
/// Euclidean joint-space distance per second, as the default profile's joint states.
pub const JOINT_SPEED: f64 = 1.0;

pub use super::ros2_header::FRAME;

/// Topic of mode `k`'s joint trajectory.
pub fn trajectory_topic(k: usize) -> String {
    format!("/pathmodes/mode_{k}/trajectory")
}

/// Topic of mode `k`'s MoveIt display trajectory.
pub fn display_topic(k: usize) -> String {
    format!("/pathmodes/mode_{k}/display")
}

/// Topic of mode `k`'s path (bodies and surfaces).
pub fn path_topic(k: usize) -> String {
    format!("/pathmodes/mode_{k}/path")
}

/// Topic of the scene's markers.
pub const TOPIC_MARKERS: &str = "/pathmodes/markers";

/// The `ros2`-profile MCAP file of `set`, in memory.
pub(super) fn ros2_mcap_bytes(set: &ModeSet) -> Result<Vec<u8>, String> {
    let e = |err: mcap::McapError| err.to_string();
    let options = WriteOptions::new()
        .compression(Some(mcap::Compression::Zstd))
        .profile("ros2")
        .library(format!("pathmodes {VERSION}"));
    let mut w: Writer<Cursor<Vec<u8>>> = options.create(Cursor::new(Vec::new())).map_err(e)?;
    let no_meta = BTreeMap::new();
    let mut schemas: BTreeMap<&str, u16> = BTreeMap::new();
    let mut sequence = 0u32;
    let mut publish = |w: &mut Writer<Cursor<Vec<u8>>>,
                       topic: &str,
                       schema: &'static str,
                       data: &[u8]|
     -> Result<(), String> {
        let schema_id = match schemas.get(schema) {
            Some(&id) => id,
            None => {
                let text =
                    ros2_schema(schema).ok_or_else(|| format!("no definition of {schema}"))?;
                let id = w
                    .add_schema(schema, "ros2msg", text.as_bytes())
                    .map_err(e)?;
                schemas.insert(schema, id);
                id
            }
        };
        let channel_id = w
            .add_channel(schema_id, topic, "cdr", &no_meta)
            .map_err(e)?;
        sequence += 1;
        let header = MessageHeader {
            channel_id,
            sequence,
            log_time: 0,
            publish_time: 0,
        };
        w.write_to_known_channel(&header, data).map_err(e)
    };
    publish(&mut w, TOPIC_MARKERS, MARKER_ARRAY, &marker_array(set))?;
    for (k, mode) in set.modes.iter().enumerate() {
        match &set.joint_names {
            Some(names) => {
                if let Some((i, s)) = mode
                    .states
                    .iter()
                    .enumerate()
                    .find(|(_, s)| s.len() != names.len())
                {
                    return Err(format!(
                        "mode {k} state {i} has {} coordinates for {} joint names",
                        s.len(),
                        names.len()
                    ));
                }
                let mut t = CdrWriter::new();
                joint_trajectory(&mut t, names, &mode.states);
                publish(&mut w, &trajectory_topic(k), JOINT_TRAJECTORY, &t.finish())?;
                let mut d = CdrWriter::new();
                display_trajectory(&mut d, names, &mode.states);
                publish(&mut w, &display_topic(k), DISPLAY_TRAJECTORY, &d.finish())?;
            }
            None => {
                let mut p = CdrWriter::new();
                path(&mut p, &set.space, &mode.states, &mode.points)?;
                publish(&mut w, &path_topic(k), PATH, &p.finish())?;
            }
        }
    }
    let mut metadata = result_metadata(set);
    metadata
        .metadata
        .insert("ros_distro".to_string(), "humble".to_string());
    w.write_metadata(&metadata).map_err(e)?;
    w.finish().map_err(e)?;
    Ok(w.into_inner().into_inner())
}

/// The times (ns) at which the states are reached: joint-space distance at
/// [`JOINT_SPEED`].
fn times(states: &[Vec<f64>]) -> Vec<u64> {
    let mut travelled = 0.0;
    states
        .iter()
        .enumerate()
        .map(|(i, s)| {
            if i > 0 {
                travelled += states[i - 1]
                    .iter()
                    .zip(s)
                    .map(|(a, b)| (a - b).powi(2))
                    .sum::<f64>()
                    .sqrt();
            }
            (travelled / JOINT_SPEED * 1e9).round() as u64
        })
        .collect()
}

/// `trajectory_msgs/JointTrajectory`: positions only, timed by [`times`].
fn joint_trajectory(w: &mut CdrWriter, names: &[String], states: &[Vec<f64>]) {
    header(w);
    w.string_seq(names);
    w.seq_len(states.len());
    for (state, t) in states.iter().zip(times(states)) {
        w.f64_seq(state);
        w.seq_len(0); // velocities
        w.seq_len(0); // accelerations
        w.seq_len(0); // effort
        time(w, t);
    }
}

/// `moveit_msgs/DisplayTrajectory`: one `RobotTrajectory` (the joint trajectory, no
/// multi-DOF joints) and the start state. `model_id` is empty: RViz then takes the
/// trajectory for whatever robot it shows.
fn display_trajectory(w: &mut CdrWriter, names: &[String], states: &[Vec<f64>]) {
    w.string("");
    w.seq_len(1);
    joint_trajectory(w, names, states);
    // multi_dof_joint_trajectory: header, joint_names, points
    header(w);
    w.seq_len(0);
    w.seq_len(0);
    // trajectory_start: RobotState
    header(w); // joint_state
    w.string_seq(names);
    w.f64_seq(states.first().map_or(&[][..], |s| s.as_slice()));
    w.seq_len(0); // velocity
    w.seq_len(0); // effort
    header(w); // multi_dof_joint_state
    for _ in 0..4 {
        w.seq_len(0); // joint_names, transforms, twist, wrench
    }
    w.seq_len(0); // attached_collision_objects
    w.bool(false); // is_diff
}

/// `nav_msgs/Path` of a body or surface mode.
fn path(
    w: &mut CdrWriter,
    space: &str,
    states: &[Vec<f64>],
    points: &[[f64; 3]],
) -> Result<(), String> {
    if states.len() != points.len() {
        return Err(format!(
            "{} states but {} points",
            states.len(),
            points.len()
        ));
    }
    header(w);
    w.seq_len(points.len());
    for (state, &point) in states.iter().zip(points) {
        header(w);
        pose(w, point, orientation(space, state));
    }
    Ok(())
}

/// The body's orientation in a state as an (x, y, z, w) quaternion: θ about z on SE(2),
/// the state's own quaternion on SE(3), the identity elsewhere.
fn orientation(space: &str, state: &[f64]) -> [f64; 4] {
    match (space, state) {
        ("se2", [_, _, theta]) => [0.0, 0.0, (0.5 * theta).sin(), (0.5 * theta).cos()],
        ("se3", [_, _, _, x, y, z, w]) => [*x, *y, *z, *w],
        _ => [0.0, 0.0, 0.0, 1.0],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trajectory_times_are_the_joint_space_distance() {
        let t = times(&[vec![0.0, 0.0], vec![3.0, 4.0], vec![3.0, 5.0]]);
        assert_eq!(t, vec![0, 5_000_000_000, 6_000_000_000]);
    }

    #[test]
    fn a_path_pose_is_sixty_bytes_after_its_header() {
        // Header (time 8 bytes, "world" 4 + 6 bytes) then, 8-aligned, 7 float64.
        let mut w = CdrWriter::new();
        path(&mut w, "plane", &[vec![1.0, 2.0]], &[[1.0, 2.0, 0.0]]).unwrap();
        let b = w.finish();
        // Path header 18 → count at 20..24; pose header 24..42; pose 48..104.
        assert_eq!(b.len(), 4 + 104);
        assert_eq!(&b[4 + 48..4 + 56], &1.0f64.to_le_bytes());
        assert_eq!(&b[4 + 96..4 + 104], &1.0f64.to_le_bytes()); // w
        assert!(orientation("se2", &[0.0, 0.0, std::f64::consts::PI])[3].abs() < 1e-15);
    }
}
