//! The pieces every ROS 2 message of the `ros2` profile is made of: the frame, a
//! `builtin_interfaces/Time`, a `std_msgs/Header` and a `geometry_msgs/Pose` (shared by
//! the trajectories and the markers).

use super::cdr::CdrWriter;

/// The frame of every header.
pub const FRAME: &str = "world";

/// `builtin_interfaces/Time` or `Duration` of `nanos` nanoseconds.
pub(super) fn time(w: &mut CdrWriter, nanos: u64) {
    let sec = i32::try_from(nanos / 1_000_000_000).unwrap_or(i32::MAX);
    w.i32(sec);
    w.u32((nanos % 1_000_000_000) as u32);
}

/// `std_msgs/Header` at time 0 in [`FRAME`].
pub(super) fn header(w: &mut CdrWriter) {
    time(w, 0);
    w.string(FRAME);
}

/// `geometry_msgs/Pose`: a position and an (x, y, z, w) quaternion.
pub(super) fn pose(w: &mut CdrWriter, position: [f64; 3], orientation: [f64; 4]) {
    for v in position.into_iter().chain(orientation) {
        w.f64(v);
    }
}
