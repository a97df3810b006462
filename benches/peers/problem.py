"""Write a worlds/*.toml problem in the flat form ompl_peers.cpp reads.

Only what both sides can check the same way is accepted: an se2/se3 space, a robot that
is one box centred on its origin, and obstacles that are upright cylinders (se2), balls
or axis-aligned boxes, placed without rotation. Anything else is an error.

usage: problem.py WORLD.toml MAX_FAILURES > problem.txt
"""

import math
import sys
import tomllib


def fail(message):
    sys.exit(f"Error: {message}")


def unrotated(pose, what):
    if "rpy" in pose or "quat" in pose or "rotation" in pose:
        fail(f"{what}: rotated placements are not supported by the OMPL harness")
    return pose.get("xyz", [0.0, 0.0, 0.0])


def main():
    if len(sys.argv) != 3:
        fail(__doc__.strip().splitlines()[-1])
    with open(sys.argv[1], "rb") as f:
        world = tomllib.load(f)
    space = world["space"]
    kind = space["kind"]
    if kind not in ("se2", "se3"):
        fail(f"space {kind}: only se2 and se3")
    shapes = world["robot"]["shapes"]
    if len(shapes) != 1 or shapes[0]["type"] != "box":
        fail("the robot must be one box")
    if any(c != 0.0 for c in unrotated(shapes[0].get("pose", {}), "robot")):
        fail("the robot's box must be centred on its origin")
    half = [s / 2 for s in shapes[0]["size"]]
    planner = world.get("planner", {})
    # The default rotation weight is the body's reach: the box's half diagonal.
    weight = space.get("rotation_weight", math.sqrt(sum(h * h for h in half)))
    out = [f"name {world['name']}", f"space {kind}"]
    out += [f"bound {lo} {hi}" for lo, hi in space["bounds"]]
    out.append(f"height {space.get('height', 0.0)}")
    out.append(f"rotation_weight {weight!r}")
    out.append(f"resolution {planner.get('resolution', 0.01)}")
    out.append(f"delta_fraction {planner.get('delta_fraction', 0.1)}")
    out.append(f"max_failures {int(sys.argv[2])}")
    out.append("robot_box " + " ".join(map(repr, half)))
    for o in world.get("obstacles", []):
        name = o.get("name", o["type"])
        x, y, z = unrotated(o.get("pose", {}), name)
        if o["type"] == "cylinder" and kind == "se2":
            hh = o["half_height"]
            out.append(f"disc {x} {y} {o['radius']} {z - hh} {z + hh}")
        elif o["type"] == "sphere":
            out.append(f"ball {x} {y} {z} {o['radius']}")
        elif o["type"] == "box":
            hx, hy, hz = (s / 2 for s in o["size"])
            out.append(f"box {x} {y} {z} {hx} {hy} {hz}")
        else:
            fail(f"obstacle {name}: {o['type']} is not supported by the OMPL harness")
    query = world["query"]
    out.append("start " + " ".join(map(repr, query["start"])))
    out.append("goal " + " ".join(map(repr, query["goal"])))
    print("\n".join(out))


main()
