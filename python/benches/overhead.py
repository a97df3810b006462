"""Overhead of the Python API over the command line on one problem.

    python python/benches/overhead.py [--runs 15] [--world worlds/torus.toml] [--seed 1]

Alternates one `pathmodes run WORLD --seed N` (wall-clock and CPU time of the whole
process, and the estimator's own time_s from its JSON) with one `problem.run(seed=N)` in
this process (wall-clock and CPU time of the call, and its time_s), and prints the
medians. CPU time is the fairer measure on a loaded machine. Run from
the repository root with the wheel installed; PATHMODES_CLI names the binary (default
target/release/pathmodes).
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import pathmodes


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--world", default="worlds/torus.toml")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    cli = os.environ.get("PATHMODES_CLI", "target/release/pathmodes")
    problem = pathmodes.load_problem(args.world)
    out = Path(tempfile.mkdtemp()) / "cli.json"
    cli_wall, cli_cpu, cli_est, py_wall, py_cpu, py_est = [], [], [], [], [], []

    def children_cpu():
        usage = resource.getrusage(resource.RUSAGE_CHILDREN)
        return usage.ru_utime + usage.ru_stime

    for _ in range(args.runs):
        started, cpu = time.perf_counter(), children_cpu()
        subprocess.run([cli, "run", args.world, "--seed", str(args.seed), "--json", str(out)],
                       check=True, capture_output=True)
        cli_wall.append(time.perf_counter() - started)
        cli_cpu.append(children_cpu() - cpu)
        cli_result = json.loads(out.read_text())
        cli_est.append(cli_result["time_s"])

        started, cpu = time.perf_counter(), time.process_time()
        result = problem.run(seed=args.seed)
        py_wall.append(time.perf_counter() - started)
        py_cpu.append(time.process_time() - cpu)
        py_est.append(result.time_s)
        assert [m.cost for m in result.modes] == [m["cost"] for m in cli_result["modes"]]

    def line(name, cli_times, py_times):
        c, p = statistics.median(cli_times), statistics.median(py_times)
        print(f"{name:38s} CLI {c:7.3f} s   Python {p:7.3f} s   Python/CLI {p / c:6.3f}")

    print(f"{args.world}, seed {args.seed}, {args.runs} alternating runs each, medians:")
    line("wall clock (CLI: whole process)", cli_wall, py_wall)
    line("CPU time (CLI: whole process)", cli_cpu, py_cpu)
    line("estimator time_s", cli_est, py_est)


if __name__ == "__main__":
    main()
