"""Checks of pathmodes.distributed against the command line, for the figures of
docs/distributed.md.

    python python/benches/distributed.py compare-compress cli.json sharded.json \\
        --problem worlds/plane-two-discs.toml
    python python/benches/distributed.py compare-runs OUT_DIR --cli target/release/pathmodes

`compare-compress`: the same paths, skipped paths and partition; the largest Hausdorff
distance between matched modes (against ε) and cost difference. `compare-runs`: every
`<problem>-seed<N>.json` that `python -m pathmodes.distributed run` wrote equals what
`pathmodes run worlds/<problem>.toml --seed N --json` writes, but for the times.
"""

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

import pathmodes

TIMES = {"time_s", "first_path_s"}


def partition(membership):
    groups = {}
    for i, k in enumerate(membership):
        groups.setdefault(k, []).append(i)
    return {tuple(g) for g in groups.values()}


def hausdorff(a, b):
    """Largest distance from a state of one path to the other's nearest (in chunks)."""
    a, b = np.asarray(a), np.asarray(b)

    def one_way(x, y):
        worst = 0.0
        for begin in range(0, len(x), 256):
            d = np.linalg.norm(x[begin : begin + 256, None, :] - y[None, :, :], axis=2)
            worst = max(worst, d.min(axis=1).max())
        return worst

    return max(one_way(a, b), one_way(b, a))


def compare_compress(args):
    cli, ours = json.loads(args.cli.read_text()), json.loads(args.ours.read_text())
    same = {k: cli[k] == ours[k] for k in ["paths", "valid", "invalid_count", "invalid"]}
    same["partition"] = partition(cli["membership"]) == partition(ours["membership"])
    same["membership"] = cli["membership"] == ours["membership"]
    epsilon = pathmodes.load_problem(args.problem).planner["epsilon"]
    pairs = dict(zip(ours["membership"], cli["membership"]))
    worst_h = worst_cost = 0.0
    for k, mode in enumerate(ours["modes"]):
        theirs = cli["modes"][pairs[k]]
        worst_h = max(worst_h, hausdorff(mode["states"], theirs["states"]))
        worst_cost = max(worst_cost, abs(mode["cost"] - theirs["cost"]))
    print(f"modes: {len(cli['modes'])} (cli) / {len(ours['modes'])} (sharded)")
    for k, v in same.items():
        print(f"{k:>14}: {'equal' if v else 'DIFFERENT'}")
    print(f"largest Hausdorff distance between matched modes {worst_h:.3g} (ε = {epsilon})")
    print(f"largest cost difference {worst_cost:.3g}")
    print(f"cli time {cli['time_s']:.2f} s, sharded {ours['time_s']:.2f} s")
    ok = all(same[k] for k in same if k != "membership") and worst_h < epsilon
    return 0 if ok and len(cli["modes"]) == len(ours["modes"]) else 1


def compare_runs(args):
    files = sorted(args.out.glob("*-seed*.json"))
    if not files:
        print(f"no <problem>-seed<N>.json in {args.out}", file=sys.stderr)
        return 1
    different = 0
    with tempfile.TemporaryDirectory() as scratch:
        for file in files:
            stem, _, seed = file.stem.rpartition("-seed")
            world = args.worlds / f"{stem}.toml"
            out = Path(scratch) / "cli.json"
            subprocess.run([str(args.cli), "--quiet", "run", str(world), "--seed", seed,
                            "--json", str(out)], check=True, capture_output=True)
            cli = {k: v for k, v in json.loads(out.read_text()).items() if k not in TIMES}
            ours = {k: v for k, v in json.loads(file.read_text()).items() if k not in TIMES}
            if cli != ours:
                different += 1
                print(f"{file.name}: DIFFERENT from pathmodes run {world} --seed {seed}")
    print(f"{len(files) - different} of {len(files)} runs equal to `pathmodes run`, bit for bit")
    return 1 if different else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    commands = parser.add_subparsers(dest="command", required=True)
    c = commands.add_parser("compare-compress")
    c.add_argument("cli", type=Path)
    c.add_argument("ours", type=Path)
    c.add_argument("--problem", type=Path, required=True)
    r = commands.add_parser("compare-runs")
    r.add_argument("out", type=Path)
    r.add_argument("--cli", type=Path, default=Path("target/release/pathmodes"))
    r.add_argument("--worlds", type=Path, default=Path("worlds"))
    args = parser.parse_args()
    return compare_compress(args) if args.command == "compare-compress" else compare_runs(args)


if __name__ == "__main__":
    sys.exit(main())
