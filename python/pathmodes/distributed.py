"""pathmodes on a Dask cluster: batches of problems × seeds, and large path databases
compressed in shards.

    >>> from pathmodes.distributed import map_problems
    >>> sets = map_problems(["worlds/torus.toml", "worlds/sphere.toml"], seeds=range(1, 11))
    >>> len(sets)   # problem-major: torus seeds 1..10, then sphere seeds 1..10
    20

The engine is Dask's `distributed` (pip install "pathmodes[distributed]"): it is pure
Python, so a worker (and the scheduler, which unpickles the tasks) needs only
`pip install "pathmodes[distributed]"`: `dask scheduler`, `dask worker ADDRESS`. Nothing that crosses the network
is a Rust object: problems travel as the text of their TOML files, path databases as
chunks of their JSON lines (or numpy arrays), results as the JSON of `pathmodes run --json` and `pathmodes compress --json`, which
`ModeSet.from_json` and `Compression.from_json` read back bit for bit.

`client=None` starts a local cluster (one single-threaded worker process per core) for
the call and stops it afterwards; pass a `distributed.Client` to use a running cluster.

The command line (`python -m pathmodes.distributed --help`) runs `run` (problems × seeds,
one `pathmodes run --json` file each), `bench-mbm` (the problems of `pathmodes bench
mbm`, writing its JSON) and `compress` (writing the JSON of `pathmodes compress`) on a
cluster.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path
from typing import Any

import pathmodes

__all__ = [
    "compress_distributed",
    "local_client",
    "map_problems",
    "problem_source",
    "worker_peak_memory",
]

# Each task's planner threads (rayon) in a worker the local cluster starts: one per
# worker thread, so that workers × threads is the number of cores in use.
_THREADS_ENV = "RAYON_NUM_THREADS"


def _distributed():
    try:
        import distributed
    except ImportError as error:  # pragma: no cover - the message is the point
        raise ImportError(
            "pathmodes.distributed needs Dask's distributed: "
            'pip install "pathmodes[distributed]"'
        ) from error
    return distributed


@contextlib.contextmanager
def local_client(workers: int | None = None, threads_per_worker: int = 1) -> Iterator[Any]:
    """A Dask client of a local cluster that lives for the `with` block: `workers`
    worker processes (default: one per core) of `threads_per_worker` threads each, every
    task planning on that many threads."""
    distributed = _distributed()
    workers = workers or os.cpu_count() or 1
    cluster = distributed.LocalCluster(
        n_workers=workers,
        threads_per_worker=threads_per_worker,
        processes=True,
        dashboard_address=":0",  # any free port: never a clash with another cluster
        env={_THREADS_ENV: str(threads_per_worker)},
    )
    with cluster, distributed.Client(cluster) as client:
        yield client


@contextlib.contextmanager
def _client_or_local(client: Any | None) -> Iterator[Any]:
    if client is not None:
        yield client
    else:
        with local_client() as local:
            yield local


def problem_source(problem: str | os.PathLike[str]) -> tuple[str, str]:
    """What a problem travels as: `(text, origin)`, the TOML text and the path it is
    named by (whose folder holds the files it names, such as meshes).

    `problem` is a problem file (a path, or a str without a newline), read here, or the
    text of one (a str with a newline), whose origin is then "<text>"."""
    if isinstance(problem, str) and "\n" in problem:
        return problem, "<text>"
    path = Path(problem).absolute()
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise type(error)(error.errno, f"{path}: {error.strerror}") from None
    return text, str(path)


def _run_task(text: str, origin: str, seed: int) -> str:
    """On a worker: one run, as `pathmodes run ORIGIN --seed SEED --json` writes it."""
    return pathmodes.parse_problem(text, origin).run(seed=seed).to_json()


def map_problems(
    problems: Iterable[str | os.PathLike[str]],
    seeds: Iterable[int],
    client: Any | None = None,
) -> list[pathmodes.ModeSet]:
    """Run every problem with every seed on a Dask cluster; the ModeSets as one flat
    list, problem-major (the first problem's seeds in order, then the next problem's).

    Each run is one task and gives what `pathmodes run FILE --seed SEED` gives (the same
    modes, bit for bit; only the wall-clock times differ). `problems` are problem files or
    TOML texts (see `problem_source`); `client` is a `distributed.Client`, or None to
    start a local cluster for the call. A run that fails raises its error here."""
    sources = [problem_source(p) for p in problems]
    seeds = [int(s) for s in seeds]
    with _client_or_local(client) as c:
        futures = [
            c.submit(_run_task, text, origin, seed, pure=False)
            for text, origin in sources
            for seed in seeds
        ]
        texts = c.gather(futures)
    return [pathmodes.ModeSet.from_json(t) for t in texts]


def _entries(paths: Any) -> list[tuple[str, int | None, Any]]:
    """The database as `read_path_database` entries, numbered over the whole input."""
    if isinstance(paths, (str, os.PathLike)):
        return pathmodes.read_path_database(paths)
    out = []
    for i, item in enumerate(paths):
        if isinstance(item, tuple) and len(item) == 3 and isinstance(item[0], str):
            out.append(item)
        else:
            out.append((f"paths[{i}]", None, item))
    return out


def _pack(entries: Sequence[tuple[str, int | None, Any]]) -> tuple[list, list, Any]:
    """A shard as one float64 buffer: `(heads, shapes, flat)`, `heads` the entries with
    their 2-D arrays taken out (None in their place) and concatenated into `flat`.

    Thousands of small arrays cost a frame each to send; one buffer costs one."""
    import numpy as np

    heads, shapes, parts = [], [], []
    for source, line, body in entries:
        if isinstance(body, np.ndarray) and body.ndim == 2 and body.dtype == np.float64:
            heads.append((source, line, None))
            shapes.append(body.shape)
            parts.append(body.ravel())
        else:
            heads.append((source, line, body))
    flat = np.concatenate(parts) if parts else np.empty(0)
    return heads, shapes, flat


def _unpack(packed: tuple[list, list, Any]) -> list[tuple[str, int | None, Any]]:
    """The entries of `_pack`, their arrays views into the buffer."""
    heads, shapes, flat = packed
    entries, at, k = [], 0, 0
    for source, line, body in heads:
        if body is None:
            rows, width = shapes[k]
            body = flat[at : at + rows * width].reshape(rows, width)
            at += rows * width
            k += 1
        entries.append((source, line, body))
    return entries


def _compress_task(text: str, origin: str, packed: tuple[list, list, Any]) -> str:
    """On a worker: one shard (or the merge) compressed, as the JSON of `compress`."""
    problem = pathmodes.parse_problem(text, origin)
    return pathmodes.compress(_unpack(packed), problem).to_json()


# The first bytes of an MCAP file (which a path database may be instead of JSON lines).
_MCAP_MAGIC = b"\x89MCAP0\r\n"


def split_lines(data: bytes, shards: int) -> list[tuple[int, bytes]]:
    """JSON-lines bytes cut into at most `shards` contiguous chunks of whole lines, of
    about equal size: `(first line number, chunk)`, in input order, none empty."""
    chunks, begin, line = [], 0, 1
    for k in range(1, shards + 1):
        end = len(data) if k == shards else data.find(b"\n", len(data) * k // shards) + 1
        if end <= begin:  # no newline after the cut: the rest is one chunk
            end = len(data) if end == 0 else begin
        if end > begin:
            chunks.append((line, data[begin:end]))
            line += data.count(b"\n", begin, end)
            begin = end
    return chunks


def _compress_lines_task(text: str, origin: str, first_line: int, chunk: bytes) -> str:
    """On a worker: a chunk of a JSON-lines database, read by the library's own reader
    (so that it parses as `pathmodes compress` parses the file) with its lines numbered
    as in the whole file, compressed; the JSON of `compress`."""
    import tempfile

    with tempfile.TemporaryDirectory(prefix="pathmodes-shard-") as scratch:
        file = Path(scratch) / "shard.jsonl"
        file.write_bytes(chunk)
        entries = pathmodes.read_path_database(file)
    shift = first_line - 1
    entries = [(f"line {line + shift}", line + shift, body) for _, line, body in entries]
    return pathmodes.compress(entries, pathmodes.parse_problem(text, origin)).to_json()


def shard_bounds(count: int, shards: int) -> list[tuple[int, int]]:
    """`shards` contiguous ranges of `count` entries in input order, as equal as can be
    (the first ranges one longer); never an empty range unless `count` is 0."""
    shards = max(1, min(shards, count)) if count else 1
    size, extra = divmod(count, shards)
    bounds, begin = [], 0
    for k in range(shards):
        end = begin + size + (k < extra)
        bounds.append((begin, end))
        begin = end
    return bounds


def compress_distributed(
    paths: str | os.PathLike[str] | Sequence[Any],
    problem: str | os.PathLike[str],
    shards: int = 8,
    client: Any | None = None,
) -> pathmodes.Compression:
    """Compress a path database in `shards` contiguous shards in parallel, then merge
    the shards' modes: a Compression like `compress`'s of the whole database.

    `paths` is a database file (JSON lines, cut here into chunks of whole lines that the
    workers parse as `pathmodes compress` parses the file; or MCAP, read here) or a
    sequence of arrays or `read_path_database` entries; `problem` a problem file or TOML
    text. Each shard is compressed on a worker; the shards' modes
    are then compressed again (in shard order) into the final modes, and each path's
    membership is composed: path → its shard's mode → the final mode.

    What equals a single-machine `compress` (see docs/distributed.md): the
    partition of the paths and the skipped paths exactly, when the modes are farther
    apart than ε (each path within ε of one mode only); the modes within ε, and their
    costs within ε_E, since a mode is represented by the cheapest of the paths that were
    optimized, and which paths are optimized depends on what the shard had seen.
    `joined_early` and `optimized` are the shards' sums, `merges` the shards' plus the
    shard modes the merge joined; `time_s` is the wall-clock time of the whole call."""
    started = time.perf_counter()
    text, origin = problem_source(problem)
    data = None
    if isinstance(paths, (str, os.PathLike)):
        data = Path(paths).read_bytes()
        if data.startswith(_MCAP_MAGIC):
            data = None  # its modes are few: read here, sent as arrays
    with _client_or_local(client) as c:
        # Shards go straight to the workers, not through the task graph. A JSON-lines
        # file goes as its text, parsed on the workers in parallel; anything else as
        # arrays in one buffer per shard.
        if data is not None:
            chunks = split_lines(data, shards)
            del data
            scattered = c.scatter([chunk for _, chunk in chunks], hash=False)
            futures = [
                c.submit(_compress_lines_task, text, origin, line, shard, pure=False)
                for (line, _), shard in zip(chunks, scattered, strict=True)
            ]
        else:
            entries = _entries(paths)
            bounds = shard_bounds(len(entries), shards)
            scattered = c.scatter([_pack(entries[b:e]) for b, e in bounds], hash=False)
            del entries
            futures = [
                c.submit(_compress_task, text, origin, shard, pure=False)
                for shard in scattered
            ]
        parts = [json.loads(t) for t in c.gather(futures)]
        merge_entries = [
            (f"shard {s} mode {k}", None, mode["states"])
            for s, part in enumerate(parts)
            for k, mode in enumerate(part["modes"])
        ]
        merged = json.loads(
            c.submit(_compress_task, text, origin, _pack(merge_entries), pure=False).result()
        )
    membership: list[int | None] = []
    invalid = []
    offset = begin = 0
    for part in parts:
        for local in part["membership"]:
            if local is None:
                membership.append(None)
                continue
            final = merged["membership"][offset + local]
            if final is None:
                bad = merged["invalid"][0]
                raise RuntimeError(
                    f"the merge skipped a shard's mode ({bad['source']}): {bad['reason']}"
                )
            membership.append(final)
        for bad in part["invalid"]:
            invalid.append({**bad, "index": bad["index"] + begin})
        offset += len(part["modes"])
        begin += part["paths"]
    members = [0] * len(merged["modes"])
    for k in membership:
        if k is not None:
            members[k] += 1
    valid = begin - len(invalid)
    result = {
        "problem": merged["problem"],
        "space": merged["space"],
        "seed": merged["seed"],
        "paths": begin,
        "valid": valid,
        "invalid_count": len(invalid),
        "modes": merged["modes"],
        "membership": membership,
        "members": members,
        "compression_ratio": valid / len(merged["modes"]) if merged["modes"] else 0.0,
        "invalid": invalid,
        "joined_early": sum(p["joined_early"] for p in parts),
        "optimized": sum(p["optimized"] for p in parts),
        "merges": sum(p["merges"] for p in parts) + offset - len(merged["modes"]),
        "time_s": time.perf_counter() - started,
    }
    return pathmodes.Compression.from_json(json.dumps(result))


# ---------------------------------------------------------------------------------------
# bench-mbm: the problems of `pathmodes bench mbm`, one task each.

# A first path found within this many seconds counts as solved (and never later than
# the time limit), as in `pathmodes bench mbm`.
SOLVED_WITHIN_S = 1.0

# The robots a worker process has loaded, by (folder, model): loading one (meshes,
# convex parts) costs more than a short run, and every problem of a benchmark shares it.
_ROBOTS: dict[tuple[str, str | None], pathmodes.Robot] = {}


def _robot(folder: str, model: str | None) -> pathmodes.Robot:
    key = (folder, model)
    if key not in _ROBOTS:
        _ROBOTS[key] = pathmodes.Robot.find_in(folder, model)
    return _ROBOTS[key]


def _mbm_task(
    folder: str,
    model: str | None,
    scenario: str,
    index: int,
    scene: str,
    request: str,
    seed: int,
    time_limit: float,
) -> dict[str, Any]:
    """On a worker: one MotionBenchMaker problem, the `problems` entry of the JSON."""
    result: dict[str, Any] = {
        "scenario": scenario,
        "index": index,
        "valid": False,
        "solved": False,
        "first_path_s": None,
        "modes": 0,
        "time_s": 0.0,
    }
    try:
        problem = _robot(folder, model).moveit_problem(scene, request)
    except pathmodes.InvalidStateError as error:
        # A start or goal in collision or out of bounds is a result, as in the CLI.
        result["error"] = str(error)
        result.update(repaired=0, dropped=0)
        return result
    result["valid"] = True
    modes = problem.run(seed=seed, time_limit=time_limit)
    first = modes.first_path_s
    result["first_path_s"] = first
    result["solved"] = first is not None and first <= min(SOLVED_WITHIN_S, time_limit)
    result["modes"] = len(modes)
    result["time_s"] = modes.time_s
    result["termination"] = modes.termination
    # What certifying the modes on the meshes did (a default sphere search), as the CLI
    # counts it: merged modes count as dropped.
    collision = json.loads(modes.to_json()).get("collision") or {}
    result["repaired"] = collision.get("repaired", 0)
    result["dropped"] = collision.get("dropped", 0) + collision.get("merged", 0)
    return result


def find_mbm_problems(
    folder: Path, per_scenario: int | None
) -> list[tuple[str, int, Path, Path]]:
    """`(scenario, index, scene, request)` of every `<scenario>/sceneNNNN.yaml` with its
    `requestNNNN.yaml` under `folder` (or in it, when it has no sub-folders), scenarios by
    name and problems by number, at most `per_scenario` each: `pathmodes bench mbm`'s."""
    entries = sorted(folder.iterdir())
    folders = [p for p in entries if p.is_dir()] or [folder]
    out = []
    for sub in folders:
        found = []
        for path in sorted(sub.iterdir()):
            name = path.name
            if not (name.startswith("scene") and name.endswith(".yaml")):
                continue
            digits = name[len("scene") : -len(".yaml")]
            if not digits.isdigit():
                continue
            index = int(digits)
            request = path.with_name(f"request{index:04}.yaml")
            if not request.is_file():
                raise FileNotFoundError(f"{path} has no matching {request}")
            found.append((sub.name, index, path, request))
        found.sort(key=lambda p: p[1])
        out.extend(found[:per_scenario] if per_scenario is not None else found)
    return out


def _quantile(values: list[float], q: float) -> float | None:
    """The `q` quantile of sorted values (linear interpolation), as the CLI's."""
    if not values:
        return None
    x = q * (len(values) - 1)
    lo, hi = int(x // 1), int(-(-x // 1))
    return values[lo] + (values[hi] - values[lo]) * (x - lo)


def mbm_summary(results: list[dict[str, Any]]) -> dict[str, Any]:
    """The `summary` (and `scenarios` entries) of `pathmodes bench mbm`'s JSON."""
    solved = [r for r in results if r["solved"]]
    times = sorted(r["first_path_s"] for r in solved if r["first_path_s"] is not None)
    n = len(results)
    return {
        "problems": n,
        "success_rate": len(solved) / n if n else 0.0,
        "median_first_path_s": _quantile(times, 0.5),
        "p95_first_path_s": _quantile(times, 0.95),
        "mean_modes": sum(r["modes"] for r in solved) / len(solved) if solved else None,
        "valid": sum(r["valid"] for r in results),
        "solved": len(solved),
        "mean_time_s": sum(r["time_s"] for r in results) / n if n else 0.0,
        "repaired": sum(r["repaired"] for r in results),
        "dropped": sum(r["dropped"] for r in results),
    }


def bench_mbm(
    robot: str | os.PathLike[str],
    problems: str | os.PathLike[str],
    *,
    per_scenario: int | None = None,
    time_limit: float = 1.0,
    model: str | None = None,
    seed: int = 1,
    client: Any | None = None,
) -> dict[str, Any]:
    """`pathmodes bench mbm` with one task per problem: the report its `--json` writes.

    The robot's and the problems' folders must be readable at the same paths on every
    worker (a shared file system, or copies)."""
    if not (time_limit > 0 and time_limit != float("inf")):
        raise ValueError("--time-limit must be a positive number of seconds")
    found = find_mbm_problems(Path(problems), per_scenario)
    if not found:
        raise ValueError(
            f"{problems}: no <scenario>/sceneNNNN.yaml + requestNNNN.yaml problems found"
        )
    folder = str(Path(robot).absolute())
    loaded = pathmodes.Robot.find_in(folder, model)  # fails here, not on every worker
    urdf = Path(robot) / Path(loaded.urdf).name
    print(
        f"{len(found)} problems, robot {urdf} ({loaded.model} model), {time_limit} s each",
        file=sys.stderr,
    )
    with _client_or_local(client) as c:
        futures = [
            c.submit(
                _mbm_task, folder, model, scenario, index,
                str(scene.absolute()), str(request.absolute()), seed, time_limit,
                pure=False,
            )
            for scenario, index, scene, request in found
        ]
        results = []
        for result in c.gather(futures):
            print(_mbm_line(result), file=sys.stderr)
            results.append(result)
    scenarios = {
        name: mbm_summary([r for r in results if r["scenario"] == name])
        for name in sorted({r["scenario"] for r in results})
    }
    return {
        "robot": str(urdf),
        "model": loaded.model,
        "certified": loaded.certified,
        "time_limit_s": float(time_limit),
        "seed": seed,
        "summary": mbm_summary(results),
        "scenarios": scenarios,
        "problems": results,
    }


def _mbm_line(r: dict[str, Any]) -> str:
    if "error" in r:
        what = f"invalid: {r['error']}"
    elif r["first_path_s"] is not None:
        what = (
            f"first path {r['first_path_s'] * 1e3:.2f} ms, {r['modes']} modes, "
            f"{r['time_s']:.2f} s"
        )
    else:
        what = f"no path, {r['time_s']:.2f} s"
    return f"{r['scenario']:>28} {r['index']:04}: {what}"


def print_mbm_table(report: dict[str, Any]) -> None:
    """The table `pathmodes bench mbm` prints."""

    def ms(t):
        return "-" if t is None else f"{t * 1e3:.3f}"

    print(
        f"{'scenario':<28} {'problems':>8} {'valid':>6} {'solved':>8} {'median ms':>13} "
        f"{'p95 ms':>13} {'mean modes':>10} {'mean t (s)':>10}"
    )
    rows = [*report["scenarios"].items(), ("all", report["summary"])]
    for name, s in rows:
        modes = "-" if s["mean_modes"] is None else f"{s['mean_modes']:.2f}"
        print(
            f"{name:<28} {s['problems']:>8} {s['valid']:>6} {100 * s['success_rate']:>7.1f}% "
            f"{ms(s['median_first_path_s']):>13} {ms(s['p95_first_path_s']):>13} "
            f"{modes:>10} {s['mean_time_s']:>10.3f}"
        )


def _peak_rss() -> int:
    """This process's peak resident set size in bytes (Linux and macOS)."""
    import resource

    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak if sys.platform == "darwin" else peak * 1024


def worker_peak_memory(client: Any) -> dict[str, int]:
    """Each worker process's peak resident memory so far, in bytes, by address."""
    return client.run(_peak_rss)


# ---------------------------------------------------------------------------------------
# The command line.


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="python -m pathmodes.distributed",
        description="pathmodes on a Dask cluster (default: a local one for the command)",
    )
    cluster = argparse.ArgumentParser(add_help=False)
    cluster.add_argument(
        "--scheduler", help="address of a running Dask scheduler (tcp://host:8786)"
    )
    cluster.add_argument(
        "--workers", type=int, help="without --scheduler: local workers (default: cores)"
    )
    cluster.add_argument(
        "--threads-per-worker", type=int, default=1,
        help="without --scheduler: threads of each local worker (default 1)",
    )
    commands = parser.add_subparsers(dest="command", required=True)

    mbm = commands.add_parser(
        "bench-mbm", parents=[cluster],
        help="`pathmodes bench mbm` on a cluster (writes the same JSON)",
    )
    mbm.add_argument("--robot", required=True, type=Path,
                     help="the robot's folder: its URDF and SRDF")
    mbm.add_argument("--problems", required=True, type=Path,
                     help="<scenario>/sceneNNNN.yaml + <scenario>/requestNNNN.yaml")
    mbm.add_argument("--per-scenario", type=int, help="problems per scenario (default all)")
    mbm.add_argument("--time-limit", type=float, default=1.0,
                     help="wall-clock limit per problem in seconds (default 1)")
    mbm.add_argument("--model", help="collision model: convex-parts, convex, exact, spheres")
    mbm.add_argument("--seed", type=int, default=1, help="seed of every run (default 1)")
    mbm.add_argument("--json", type=Path, help="write the report as JSON to this file")

    run = commands.add_parser(
        "run", parents=[cluster],
        help="problems × seeds, one task each (writes what `pathmodes run --json` writes)",
    )
    run.add_argument("problems", nargs="+", type=Path, help="problem files (TOML)")
    run.add_argument("--seeds", default="1", type=_seeds,
                     help="seeds: 1-10, or 1,2,5 (default 1)")
    run.add_argument("--out", required=True, type=Path,
                     help="folder for one <problem>-seed<N>.json per run")

    comp = commands.add_parser(
        "compress", parents=[cluster],
        help="`pathmodes compress` in shards on a cluster (writes the same JSON)",
    )
    comp.add_argument("paths", type=Path, help="path database: JSON lines or MCAP")
    comp.add_argument("--problem", required=True, type=Path, help="problem file (TOML)")
    comp.add_argument("--shards", type=int, default=8, help="contiguous shards (default 8)")
    comp.add_argument("--json", type=Path, help="write the compression as JSON")
    return parser


def _seeds(text: str) -> list[int]:
    """`1-10` or `1,2,5` (or both: `1-3,7`)."""
    seeds = []
    for part in text.split(","):
        first, _, last = part.partition("-")
        seeds.extend(range(int(first), int(last or first) + 1))
    return seeds


@contextlib.contextmanager
def _cli_client(args: argparse.Namespace) -> Iterator[Any]:
    if args.scheduler:
        with _distributed().Client(args.scheduler) as client:
            yield client
    else:
        with local_client(args.workers, args.threads_per_worker) as client:
            yield client


def main(argv: Sequence[str] | None = None) -> int:
    """`python -m pathmodes.distributed ...`; returns the exit code."""
    args = _parser().parse_args(argv)
    try:
        with _cli_client(args) as client:
            if args.command == "bench-mbm":
                report = bench_mbm(
                    args.robot, args.problems, per_scenario=args.per_scenario,
                    time_limit=args.time_limit, model=args.model, seed=args.seed,
                    client=client,
                )
                print_mbm_table(report)
                if args.json:
                    args.json.write_text(json.dumps(report, indent=2))
            elif args.command == "run":
                sets = map_problems(args.problems, args.seeds, client=client)
                args.out.mkdir(parents=True, exist_ok=True)
                for k, result in enumerate(sets):
                    problem = args.problems[k // len(args.seeds)]
                    result.to_json(args.out / f"{problem.stem}-seed{result.seed}.json")
                print(f"{len(sets)} runs written to {args.out}")
            else:
                result = compress_distributed(
                    args.paths, args.problem, shards=args.shards, client=client
                )
                print(
                    f"{result.paths} paths, {result.valid} valid, {len(result)} modes, "
                    f"{result.time_s:.2f} s"
                )
                for address, peak in sorted(worker_peak_memory(client).items()):
                    print(f"worker {address}: peak memory {peak / 1e6:.0f} MB", file=sys.stderr)
                if args.json:
                    result.to_json(args.json)
    except (OSError, ValueError, RuntimeError) as error:
        print(f"Error: {error}", file=sys.stderr)
        return 3 if isinstance(error, ValueError) else 4 if isinstance(error, OSError) else 1
    return 0


if __name__ == "__main__":
    # Tasks must name functions of the importable module pathmodes.distributed, not of
    # __main__, for workers to find them.
    from pathmodes.distributed import main as _main

    sys.exit(_main())
