"""Cost per call of a Python validity checker (Problem.custom).

    python python/benches/validity_cost.py [--runs 5]

Runs worlds/plane-two-discs.toml with the built-in disc check and the same problem with
the same check written in Python (identical answers, so identical runs), counts the
Python calls, and times the Python function alone over as many calls. Prints medians:
the whole cost per call (run time difference / calls) and the part of it that is the
crossing between Rust and Python (minus the function's own time).
"""

import argparse
import statistics
import time

import pathmodes

DISCS = [((5.0, 6.5), 1.2), ((5.0, 3.5), 1.2)]
ROBOT_RADIUS = 0.1


def discs_free(state):
    x, y = state
    for (cx, cy), r in DISCS:
        dx, dy = x - cx, y - cy
        reach = r + ROBOT_RADIUS
        if dx * dx + dy * dy <= reach * reach:
            return False
    return True


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    built_in = pathmodes.load_problem("worlds/plane-two-discs.toml")
    seen = []

    def recorded(state):
        seen.append(state)
        return discs_free(state)

    custom = pathmodes.Problem.custom(
        space="plane", bounds=[[0.0, 10.0], [0.0, 10.0]], is_valid=discs_free,
        start=[0.5, 5.0], goal=[9.5, 5.0], planner={"max_failures": 1000},
    )
    recording = pathmodes.Problem.custom(
        space="plane", bounds=[[0.0, 10.0], [0.0, 10.0]], is_valid=recorded,
        start=[0.5, 5.0], goal=[9.5, 5.0], planner={"max_failures": 1000},
    )
    recording.run(seed=1)
    states = seen[:]
    calls = len(states)
    per_call, crossing = [], []
    for _ in range(args.runs):
        started = time.perf_counter()
        built_in.run(seed=1)
        t_built_in = time.perf_counter() - started
        started = time.perf_counter()
        custom.run(seed=1)
        t_python = time.perf_counter() - started
        started = time.perf_counter()
        for s in states:
            discs_free(s)
        t_function = time.perf_counter() - started
        per_call.append((t_python - t_built_in) / calls)
        crossing.append((t_python - t_built_in - t_function) / calls)
    print(f"plane-two-discs, seed 1: {calls} Python validity calls per run, {args.runs} runs")
    print(f"cost per call (run time difference / calls): {statistics.median(per_call) * 1e6:.2f} µs")
    print(f"of which the crossing (minus the function's own time): "
          f"{statistics.median(crossing) * 1e6:.2f} µs")


if __name__ == "__main__":
    main()
