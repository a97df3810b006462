"""An arm problem from MoveIt files gives the modes of `pathmodes run --urdf ...`."""

import json

import pytest

import pathmodes
from conftest import ROOT
from test_same_as_cli import assert_same_result

PANDA = ROOT / "robots" / "panda"
PROBLEM = ROOT / "benches" / "mbm" / "panda" / "table_pick_panda"


def panda_files():
    if not PANDA.exists():
        pytest.fail(f"{PANDA} is missing: the repository's robots (NOTICE.md) must be there")
    urdf = next(p for p in PANDA.glob("*.urdf") if not p.name.endswith("_spherized.urdf"))
    srdf = next(PANDA.glob("*.srdf"))
    return urdf, srdf


def test_arm_world_gives_the_cli_modes(cli_json, tmp_path):
    world = ROOT / "worlds" / "arm-planar3-pole.toml"
    expected = cli_json(world, 2)
    result = pathmodes.load_problem(world).run(seed=2)
    out = tmp_path / "py.json"
    result.to_json(out)
    assert_same_result(json.loads(out.read_text()), expected)
    assert result.joint_names == expected["joint_names"]
    assert len(result.modes) == 2
    # Each mode's keypoint paths, by link name, as the JSON has them.
    for mode, record in zip(result.modes, expected["modes"]):
        keypoints = mode.keypoints
        assert list(keypoints) == record["keypoints"]["names"]
        assert all(track.shape == (len(record["states"]), 3) for track in keypoints.values())
        assert (keypoints["tool"] == mode.points).all()


def test_from_moveit_reads_what_the_cli_reads(cli, tmp_path):
    # A 7-joint MotionBenchMaker problem does not converge in a test's time, and a run cut
    # by a time limit is not comparable; so compare the problem and a short run's shape.
    urdf, srdf = panda_files()
    scene, request = PROBLEM / "scene0001.yaml", PROBLEM / "request0001.yaml"
    args = ["--urdf", urdf, "--srdf", srdf, "--scene", scene, "--request", request]
    out = tmp_path / "cli.json"
    done = cli("run", *args, "--seed", 3, "--time-limit", 1, "--json", out)
    assert done.returncode == 0, done.stderr
    expected = json.loads(out.read_text())

    problem = pathmodes.Problem.from_moveit(urdf, srdf, scene, request)
    assert problem.space == "arm"
    assert list(problem.start) == expected["scene"]["start"]
    assert list(problem.goal) == expected["scene"]["goal"]
    result = problem.run(seed=3, time_limit=1)
    assert result.joint_names == expected["joint_names"]
    assert len(result.modes) >= 1
    states = result.modes[0].states
    assert states.shape[1] == len(expected["joint_names"])
    assert list(states[0]) == expected["scene"]["start"]
    assert list(states[-1]) == expected["scene"]["goal"]


def test_from_moveit_bad_request_raises_value_error(tmp_path):
    urdf, srdf = panda_files()
    bad = tmp_path / "request.yaml"
    bad.write_text("start_state: [unclosed\n")
    with pytest.raises(ValueError, match="request.yaml"):
        pathmodes.Problem.from_moveit(urdf, srdf, PROBLEM / "scene0001.yaml", bad)
