"""Errors are Python exceptions with the command line's messages."""

import pytest

import pathmodes
from conftest import WORLDS, cli_error

PLANE = """name = "bad"
[space]
kind = "plane"
bounds = [[0.0, 1.0], [0.0, 1.0]]
[query]
start = [0.5, 0.5]
goal = [0.9, 0.5]
"""

BAD_FILES = {
    "goal out of bounds": PLANE.replace("[0.9, 0.5]", "[2.0, 0.5]"),
    "unknown key": PLANE.replace('name = "bad"', 'name = "bad"\ncolour = "red"'),
    "does not parse": PLANE.replace("kind = ", "kind "),
    "unknown space": PLANE.replace('"plane"', '"cylinder"'),
    "start equals goal": PLANE.replace("[0.9, 0.5]", "[0.5, 0.5]"),
    "bad planner value": PLANE + "[planner]\nepsilon = -1.0\n",
    "start in collision": PLANE + "[[obstacles]]\ncircle = { center = [0.5, 0.5], radius = 0.1 }\n",
}


@pytest.mark.parametrize("case", sorted(BAD_FILES))
def test_bad_problem_file_raises_value_error_with_the_cli_message(case, cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BAD_FILES[case])
    done = cli("run", path)
    assert done.returncode == 3
    with pytest.raises(ValueError) as raised:
        pathmodes.load_problem(path)
    assert str(raised.value) == cli_error(done)


def test_missing_file_raises_os_error_with_the_cli_message(cli, tmp_path):
    path = tmp_path / "missing.toml"
    done = cli("run", path)
    assert done.returncode == 4
    with pytest.raises(OSError) as raised:
        pathmodes.load_problem(path)
    assert isinstance(raised.value, FileNotFoundError)
    assert str(raised.value) == cli_error(done)
    # Each cause once: the OS message is not repeated after itself.
    assert str(raised.value).count("(os error 2)") == 1, str(raised.value)


def test_bad_run_arguments_raise_value_error_with_the_cli_message(cli):
    world = WORLDS / "mobius.toml"
    done = cli("run", world, "--time-limit=-1")
    assert done.returncode == 3
    with pytest.raises(ValueError) as raised:
        pathmodes.load_problem(world).run(time_limit=-1.0)
    assert str(raised.value) == cli_error(done)


def test_unwritable_result_raises_os_error(tmp_path):
    result = pathmodes.load_problem(WORLDS / "mobius.toml").run(time_limit=0.05)
    with pytest.raises(OSError, match="no-such-dir"):
        result.to_json(tmp_path / "no-such-dir" / "out.json")


def free(_state):
    return True


def custom(**overrides):
    args = dict(space="plane", bounds=[[0.0, 1.0], [0.0, 1.0]], is_valid=free,
                start=[0.1, 0.5], goal=[0.9, 0.5])
    args.update(overrides)
    return pathmodes.Problem.custom(**args)


@pytest.mark.parametrize(
    "overrides, message",
    [
        ({"goal": [2.0, 0.5]}, "goal [2.0, 0.5] is out of bounds of the plane space"),
        ({"goal": [0.1, 0.5]}, "invalid problem: start equals goal ([0.1, 0.5]"),
        ({"start": [0.1, 0.5, 0.0]},
         "start: expected 2 coordinates for a plane state, got 3"),
        ({"space": "cylinder"}, 'unknown space kind "cylinder"; known kinds: plane, se2, se3'),
        ({"bounds": [[0.0, 1.0]]}, "invalid problem: bounds of a plane space has 1 axes, need 2"),
        ({"planner": {"epsilon": -1.0}}, "invalid problem: planner.epsilon must be a positive"),
        ({"planner": {"colour": "red"}}, "planner: unknown field `colour`"),
        ({"is_valid": lambda s: s[0] > 0.5},
         "start [0.1, 0.5] is in collision with an obstacle (is_valid returned False)"),
    ],
)
def test_bad_custom_problem_raises_value_error(overrides, message):
    with pytest.raises(ValueError) as raised:
        custom(**overrides)
    assert str(raised.value).startswith(message)


def test_checker_must_be_callable():
    with pytest.raises(TypeError, match="is_valid must be callable"):
        custom(is_valid=3)


SE3_UNNORMALIZED = """name = "turned"
[space]
kind = "se3"
bounds = [[0.0, 4.0], [0.0, 4.0], [0.0, 4.0]]
[[robot.shapes]]
type = "box"
size = [0.2, 0.2, 0.2]
[query]
start = [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 2.0]
goal = [3.0, 3.0, 3.0, 0.0, 0.0, 0.0, 1.0]
[planner]
max_failures = 20
"""


def test_loader_warnings_are_user_warnings_with_the_cli_text(cli, tmp_path):
    path = tmp_path / "turned.toml"
    path.write_text(SE3_UNNORMALIZED)
    done = cli("run", path, "--quiet", "--time-limit=0.2")
    printed = [line.removeprefix("warning: ") for line in done.stderr.splitlines()
               if line.startswith("warning: ")]
    assert printed and "normalized" in printed[0]
    with pytest.warns(UserWarning) as caught:
        pathmodes.load_problem(path)
    assert [str(w.message) for w in caught] == printed
