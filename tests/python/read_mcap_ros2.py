"""Read a pathmodes `ros2`-profile MCAP file with two independent ROS 2 readers; print JSON.

Usage: python read_mcap_ros2.py FILE.mcap

1. `mcap` + `mcap-ros2-support`: decodes every message of every channel from the ros2msg
   schema embedded in the file alone (no ROS installation, no type store).
2. `rosbags`: opens the file as a rosbag2 storage file (`AnyReader`, types registered
   from the file's own definitions) and deserializes every message; the standard types
   are also deserialized with rosbags' own ROS 2 Humble type store, which checks that
   our layout is Humble's.

Prints the header's profile, per topic (schema name, schema and message encodings,
count), the decoded contents (path poses, joint trajectories, display trajectories,
markers), and what rosbags read (message counts per topic, path positions).
"""

import json
import sys
from pathlib import Path

from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

HUMBLE_TYPES = {
    "nav_msgs/msg/Path",
    "trajectory_msgs/msg/JointTrajectory",
    "visualization_msgs/msg/MarkerArray",
}


def seconds(d):
    return d.sec + d.nanosec * 1e-9


def pose(p):
    return [
        p.position.x,
        p.position.y,
        p.position.z,
        p.orientation.x,
        p.orientation.y,
        p.orientation.z,
        p.orientation.w,
    ]


def trajectory(t):
    return {
        "frame_id": t.header.frame_id,
        "joint_names": list(t.joint_names),
        "positions": [list(p.positions) for p in t.points],
        "times": [seconds(p.time_from_start) for p in t.points],
        "empty": all(
            len(p.velocities) == len(p.accelerations) == len(p.effort) == 0 for p in t.points
        ),
    }


def with_mcap(path):
    out = {"topics": {}, "paths": {}, "trajectories": {}, "displays": {}, "markers": []}
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        out["profile"] = reader.get_header().profile
        out["metadata"] = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            entry = out["topics"].setdefault(
                channel.topic,
                {
                    "count": 0,
                    "schema": schema.name,
                    "schema_encoding": schema.encoding,
                    "encoding": channel.message_encoding,
                },
            )
            entry["count"] += 1
            if schema.name == "nav_msgs/msg/Path":
                out["paths"][channel.topic] = {
                    "frame_id": decoded.header.frame_id,
                    "pose_frames": sorted({p.header.frame_id for p in decoded.poses}),
                    "poses": [pose(p.pose) for p in decoded.poses],
                }
            elif schema.name == "trajectory_msgs/msg/JointTrajectory":
                out["trajectories"][channel.topic] = trajectory(decoded)
            elif schema.name == "moveit_msgs/msg/DisplayTrajectory":
                start = decoded.trajectory_start
                out["displays"][channel.topic] = {
                    "model_id": decoded.model_id,
                    "trajectories": [trajectory(t.joint_trajectory) for t in decoded.trajectory],
                    "start_names": list(start.joint_state.name),
                    "start_positions": list(start.joint_state.position),
                    "is_diff": start.is_diff,
                }
            elif schema.name == "visualization_msgs/msg/MarkerArray":
                for m in decoded.markers:
                    out["markers"].append(
                        {
                            "ns": m.ns,
                            "id": m.id,
                            "type": m.type,
                            "frame_id": m.header.frame_id,
                            "points": len(m.points),
                            "text": m.text,
                            "alpha": m.color.a,
                        }
                    )
    return out


def with_rosbags(path):
    humble = get_typestore(Stores.ROS2_HUMBLE)
    counts = {}
    paths = {}
    with AnyReader([Path(path)]) as reader:
        for connection, _, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            counts[connection.topic] = counts.get(connection.topic, 0) + 1
            if connection.msgtype in HUMBLE_TYPES:
                # Raises if our bytes do not fit Humble's own definition of the type.
                theirs = humble.deserialize_cdr(raw, connection.msgtype)
                assert type(theirs).__name__ == type(msg).__name__
            if connection.msgtype == "nav_msgs/msg/Path":
                paths[connection.topic] = [pose(p.pose) for p in msg.poses]
            if connection.msgtype == "trajectory_msgs/msg/JointTrajectory":
                paths[connection.topic] = [list(p.positions) for p in msg.points]
    return {"counts": counts, "positions": paths}


if __name__ == "__main__":
    file = sys.argv[1]
    print(json.dumps({"mcap": with_mcap(file), "rosbags": with_rosbags(file)}))
