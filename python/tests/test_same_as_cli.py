"""The Python API gives the command line's modes for the same problem file and seed."""

import json

import numpy as np
import pytest

import pathmodes
from conftest import WORLDS

PAPER_SURFACES = ["sphere", "torus", "mobius", "klein"]
SEED = 1


# Wall-clock times, which differ from run to run.
TIMES = {"time_s", "first_path_s"}


def assert_same_result(py_json, cli_json):
    """Everything but the wall-clock times is equal."""
    assert py_json["termination"] == "converged", "a run that hit a limit is not comparable"
    for key in cli_json:
        if key not in TIMES:
            assert py_json[key] == cli_json[key], key
    assert set(py_json) == set(cli_json)


@pytest.mark.parametrize("surface", PAPER_SURFACES)
def test_paper_surface_gives_the_cli_modes(surface, cli_json, tmp_path):
    world = WORLDS / f"{surface}.toml"
    expected = cli_json(world, SEED)
    result = pathmodes.load_problem(world).run(seed=SEED)
    out = tmp_path / "py.json"
    result.to_json(out)
    assert_same_result(json.loads(out.read_text()), expected)
    # The attributes are the JSON's numbers.
    assert len(result) == len(expected["modes"]) >= 2
    assert result.termination == expected["termination"]
    assert result.roadmap_vertices == expected["roadmap"]["vertices"]
    assert result.iterations == expected["iterations"]
    assert result.classes == expected["classes"]
    assert result.classes["distinct"] == len(result)  # every mode labelled, all different
    for mode, want in zip(result.modes, expected["modes"], strict=True):
        assert mode.cost == want["cost"]
        assert mode.converged == want["converged"]
        assert mode.label == want["class"]
        assert mode.states.dtype == np.float64 and mode.states.shape == (len(want["states"]), 2)
        assert mode.points.shape == (len(want["points"]), 3)
        np.testing.assert_array_equal(mode.states, np.array(want["states"]))
        np.testing.assert_array_equal(mode.points, np.array(want["points"]))


def test_seed_default_is_the_problem_files(cli_json):
    world = WORLDS / "mobius.toml"
    problem = pathmodes.load_problem(world)
    assert problem.planner["seed"] == 1
    default = problem.run()
    assert default.seed == 1
    costs = [m.cost for m in default.modes]
    assert costs == [m["cost"] for m in cli_json(world, 1)["modes"]]
    assert costs == [m.cost for m in problem.run(seed=1).modes]


def test_rigid_body_gives_the_cli_modes(cli_json, tmp_path):
    world = WORLDS / "se2-three-windows.toml"
    expected = cli_json(world, 2)
    result = pathmodes.load_problem(world).run(seed=2)
    out = tmp_path / "py.json"
    result.to_json(out)
    assert_same_result(json.loads(out.read_text()), expected)
    assert result.modes[0].states.shape[1] == 3  # x, y, theta
