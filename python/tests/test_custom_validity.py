"""A Python validity checker gives the modes of the built-in checker for the same world.

The checker below answers exactly as the built-in disc check (the same floating-point
operations: a state is in collision when dx² + dy² <= (r + robot radius)²), so the
estimator sees the same answers in the same order, draws the same random numbers and
must find the same modes, to the last bit.
"""

import pytest

import pathmodes
from conftest import WORLDS

# worlds/plane-two-discs.toml, written out
BOUNDS = [[0.0, 10.0], [0.0, 10.0]]
DISCS = [((5.0, 6.5), 1.2), ((5.0, 3.5), 1.2)]
ROBOT_RADIUS = 0.1
START, GOAL = [0.5, 5.0], [9.5, 5.0]
PLANNER = {"max_failures": 1000}


def discs_free(state):
    x, y = state
    for (cx, cy), r in DISCS:
        dx, dy = x - cx, y - cy
        reach = r + ROBOT_RADIUS
        if dx * dx + dy * dy <= reach * reach:
            return False
    return True


def custom(is_valid=discs_free, **overrides):
    args = dict(
        space="plane", bounds=BOUNDS, is_valid=is_valid, start=START, goal=GOAL,
        planner=PLANNER,
    )
    args.update(overrides)
    return pathmodes.Problem.custom(**args)


@pytest.mark.parametrize("seed", [1, 2])
def test_python_checker_gives_the_built_in_modes(seed, tmp_path):
    # A Python checker sees states only, so its segments are sampled; the built-in plane
    # checks segments exactly by default, so the comparison is with its sampled check.
    text = (WORLDS / "plane-two-discs.toml").read_text()
    world = tmp_path / "plane-two-discs.toml"
    # No time limit that a slow machine could reach: the Python checker is called about a
    # million times, and a run cut short by the clock is not comparable bit for bit. Fewer
    # failures (300, as planner below) keep the run short; the three modes are still found.
    planner = '[planner]\nmotion = "discrete"\ntime_limit = 600.0\n'
    text = text.replace("[planner]\n", planner, 1).replace("max_failures = 1000", "max_failures = 300")
    world.write_text(text)
    built_in = pathmodes.load_problem(world).run(seed=seed)
    calls = 0

    def counted(state):
        nonlocal calls
        calls += 1
        return discs_free(state)

    result = custom(counted, planner={"max_failures": 300, "time_limit": 600.0}).run(seed=seed)
    assert calls > 1000
    assert result.termination == built_in.termination == "converged"
    assert len(result) == len(built_in) == 3
    assert result.roadmap_vertices == built_in.roadmap_vertices
    assert result.iterations == built_in.iterations
    for mine, theirs in zip(result.modes, built_in.modes, strict=True):
        assert mine.cost == pytest.approx(theirs.cost, rel=1e-12, abs=0)
        assert (mine.states == theirs.states).all()


def test_checker_agrees_with_the_built_in_one_state_by_state():
    built_in = pathmodes.load_problem(WORLDS / "plane-two-discs.toml")
    problem = custom()
    for x in [0.5, 3.8, 3.9, 4.0, 5.0, 6.1, 6.2]:
        for y in [2.0, 2.2, 5.0, 5.2, 5.3, 7.9, 8.0]:
            assert problem.is_valid([x, y]) == built_in.is_valid([x, y]) == discs_free((x, y))


def test_checker_gets_a_tuple_of_floats():
    seen = []

    def record(state):
        seen.append(state)
        return True

    custom(record).run(seed=1, max_cost_ratio=None)
    assert seen and all(type(s) is tuple and len(s) == 2 for s in seen[:100])
    assert all(type(c) is float for c in seen[0])


def test_an_exception_in_the_checker_stops_the_run_and_is_raised():
    calls = 0

    def broken(state):
        nonlocal calls
        calls += 1
        if calls > 500:
            raise ZeroDivisionError("checker broke")
        return discs_free(state)

    problem = custom(broken)
    with pytest.raises(ZeroDivisionError, match="checker broke"):
        problem.run(seed=1)
    # Later calls after the first exception are not made: the run stopped.
    assert calls == 501


def test_an_exception_while_checking_start_and_goal_is_raised():
    def broken(state):
        raise RuntimeError("no world loaded")

    with pytest.raises(RuntimeError, match="no world loaded"):
        custom(broken)


def test_rigid_body_spaces_take_a_python_checker():
    # An SE(2) body that must stay out of a central square.
    def free(state):
        x, y, _theta = state
        return not (4.0 <= x <= 6.0 and 4.0 <= y <= 6.0)

    problem = pathmodes.Problem.custom(
        space="se2", bounds=BOUNDS, is_valid=free, start=[1.0, 5.0, 0.0],
        goal=[9.0, 5.0, 0.0],
        planner={"max_failures": 100, "delta_fraction": 0.25, "resolution": 0.05},
    )
    result = problem.run(seed=1)
    assert result.termination == "converged"
    assert result.space == "se2"
    assert len(result) == 2
    sides = set()
    for mode in result.modes:
        assert mode.states.shape[1] == 3
        middle = mode.states[abs(mode.states[:, 0] - 5.0).argmin()]
        sides.add("above" if middle[1] >= 6.0 else "below" if middle[1] <= 4.0 else "through")
    assert sides == {"above", "below"}
