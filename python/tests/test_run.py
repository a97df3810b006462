"""Running: limits, Ctrl-C, the GIL, results as numpy arrays and JSON."""

import json
import os
import signal
import threading
import time

import numpy as np

import pathmodes
from conftest import WORLDS

# Runs for a long time unless stopped: M = 10^9 consecutive failures.
ENDLESS = {"max_failures": 10**9}


def endless_plane(is_valid=None):
    def free(state):
        x, y = state
        return (x - 5.0) ** 2 + (y - 5.0) ** 2 > 1.0

    return pathmodes.Problem.custom(
        space="plane", bounds=[[0.0, 10.0], [0.0, 10.0]], is_valid=is_valid or free,
        start=[1.0, 5.0], goal=[9.0, 5.0], planner=ENDLESS,
    )


def test_time_limit_returns_the_anytime_result():
    problem = pathmodes.load_problem(WORLDS / "torus.toml")
    started = time.monotonic()
    result = problem.run(seed=1, time_limit=0.3)
    assert time.monotonic() - started < 5.0
    assert result.termination == "time_limit"
    assert not result.converged


def interrupt_after(seconds):
    # A process started in the background by a shell inherits SIGINT ignored, and Python
    # then installs no KeyboardInterrupt handler: install it, as an interactive run has it.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_interrupts_a_run_and_returns_what_it_found():
    problem = endless_plane()
    timer = interrupt_after(1.0)
    started = time.monotonic()
    result = problem.run(seed=1, time_limit=60.0)
    elapsed = time.monotonic() - started
    timer.join()
    assert result.termination == "interrupted"
    assert 0.9 < elapsed < 10.0
    assert len(result) >= 1  # around the disc, found in the first second


def test_ctrl_c_interrupts_a_built_in_problem():
    problem = pathmodes.load_problem(WORLDS / "torus.toml")
    timer = interrupt_after(0.3)
    result = problem.run(seed=1, time_limit=60.0)
    timer.join()
    assert result.termination == "interrupted"


def test_the_gil_is_released_while_planning():
    ticks = 0
    stop = threading.Event()

    def count():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    ticks_before = ticks
    pathmodes.load_problem(WORLDS / "torus.toml").run(seed=1, time_limit=1.0)
    ticks_during = ticks - ticks_before
    stop.set()
    counter.join()
    # Holding the GIL for the whole second would leave the counter at 0 or 1.
    assert ticks_during > 100


def test_results_are_numpy_arrays_and_json(tmp_path):
    problem = pathmodes.load_problem(WORLDS / "plane-two-discs.toml")
    np.testing.assert_array_equal(problem.start, [0.5, 5.0])
    np.testing.assert_array_equal(problem.goal, [9.5, 5.0])
    assert problem.space == "plane" and problem.name == "plane-two-discs"
    result = problem.run(seed=1)
    assert result.space == "plane" and result.problem == "plane-two-discs"
    assert result.roadmap_edges > result.roadmap_vertices > 2
    costs = [m.cost for m in result.modes]
    assert costs == sorted(costs) and len(costs) == 3
    for mode in result.modes:
        assert mode.converged and mode.iterations > 0
        np.testing.assert_allclose(mode.states[0], problem.start, atol=1e-12)
        np.testing.assert_allclose(mode.states[-1], problem.goal, atol=1e-12)
        np.testing.assert_array_equal(mode.points[:, :2], mode.states)
        assert (mode.points[:, 2] == 0.0).all()
        length = np.linalg.norm(np.diff(mode.states, axis=0), axis=1).sum()
        assert abs(length - mode.cost) < 1e-9
    out = tmp_path / "result.json"
    result.to_json(out)
    written = json.loads(out.read_text())
    assert [m["cost"] for m in written["modes"]] == costs
    assert written["scene"]["circles"][0]["radius"] == 1.2


def test_runs_in_threads_give_the_sequential_results():
    problems = [pathmodes.load_problem(WORLDS / f"{w}.toml") for w in ("mobius", "plane-two-discs")]
    sequential = [[m.cost for m in p.run(seed=3).modes] for p in problems]
    concurrent = [None, None]

    def run(i):
        concurrent[i] = [m.cost for m in problems[i].run(seed=3).modes]

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert concurrent == sequential


def test_the_result_records_the_parameters_it_ran_with(tmp_path):
    # scene.params is what ran (the overrides included), not the file's [planner] table,
    # so that a result can be reproduced from its own record.
    problem = pathmodes.load_problem(WORLDS / "plane-two-discs.toml")
    result = problem.run(seed=7, time_limit=20.0, max_cost_ratio=1.5)
    assert result.seed == 7
    out = tmp_path / "result.json"
    result.to_json(out)
    params = json.loads(out.read_text())["scene"]["params"]
    assert (params["seed"], params["time_limit"], params["max_cost_ratio"]) == (7, 20.0, 1.5)
    assert params["max_failures"] == 1000
    assert problem.planner["seed"] == 1
