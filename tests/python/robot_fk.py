"""Link poses of a URDF robot by yourdfpy, an independent forward kinematics.

Reads {"configurations": [{"<joint>": value, ...}, ...]} on stdin and prints
{"poses": [{"<link>": [16 numbers, the 4x4 pose row by row], ...}, ...]}, every link's
pose in the frame of the root link.
"""

import json
import sys

import yourdfpy


def main():
    robot = yourdfpy.URDF.load(
        sys.argv[1],
        build_scene_graph=True,
        load_meshes=False,
        load_collision_meshes=False,
    )
    request = json.load(sys.stdin)
    out = []
    for cfg in request["configurations"]:
        robot.update_cfg(cfg)
        poses = {}
        for link in robot.link_map:
            matrix = robot.get_transform(frame_to=link, frame_from=robot.base_link)
            poses[link] = [float(v) for v in matrix.reshape(-1)]
        out.append(poses)
    json.dump({"poses": out}, sys.stdout)


if __name__ == "__main__":
    main()
