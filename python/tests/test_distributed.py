"""pathmodes.distributed on a local Dask cluster the tests start (2 worker processes,
1 thread each): the same results as the command line."""

import json
import subprocess
import sys

import numpy as np
import pytest

import pathmodes
from conftest import ROOT, WORLDS

try:
    import distributed
except ImportError:  # a test that cannot run fails, naming what is missing
    distributed = None

from pathmodes.distributed import (
    compress_distributed,
    find_mbm_problems,
    local_client,
    map_problems,
    shard_bounds,
    split_lines,
)

PAPER_SURFACES = ["sphere", "torus", "mobius", "klein"]
TIMES = {"time_s", "first_path_s"}


@pytest.fixture(scope="module")
def client():
    if distributed is None:
        pytest.fail("Dask's distributed is not installed: pip install 'pathmodes[distributed]'")
    with local_client(workers=2, threads_per_worker=1) as c:
        assert len(c.scheduler_info()["workers"]) == 2
        yield c


def without_times(result: dict) -> dict:
    return {k: v for k, v in result.items() if k not in TIMES}


def test_map_problems_gives_the_cli_modes_problem_major(client, cli_json):
    seeds = [1, 2]
    worlds = [WORLDS / f"{s}.toml" for s in PAPER_SURFACES]
    sets = map_problems(worlds, seeds, client=client)
    assert len(sets) == len(worlds) * len(seeds)
    for k, result in enumerate(sets):
        world, seed = worlds[k // len(seeds)], seeds[k % len(seeds)]
        assert (result.problem, result.seed) == (world.stem, seed)
        expected = cli_json(world, seed)
        assert expected["termination"] == "converged"
        # Everything but the wall-clock times, bit for bit (floats compared exactly).
        assert without_times(json.loads(result.to_json())) == without_times(expected)
        assert [m.cost for m in result.modes] == [m["cost"] for m in expected["modes"]]


def test_map_problems_takes_toml_text(client, cli_json):
    world = WORLDS / "torus.toml"
    [result] = map_problems([world.read_text()], [3], client=client)
    assert without_times(json.loads(result.to_json())) == without_times(cli_json(world, 3))


def test_a_failing_run_raises_its_error(client):
    with pytest.raises(ValueError, match="<text>"):
        map_problems(["name = 1\n"], [1], client=client)


def test_mode_set_json_reads_back_bit_for_bit():
    result = pathmodes.load_problem(WORLDS / "klein.toml").run(seed=4)
    text = result.to_json()
    again = pathmodes.ModeSet.from_json(text)
    assert again.to_json() == text
    assert [m.cost for m in again.modes] == [m.cost for m in result.modes]
    with pytest.raises(ValueError, match="not a pathmodes result"):
        pathmodes.ModeSet.from_json('{"modes": 3}')


def test_parse_problem_resolves_like_load_problem():
    world = WORLDS / "mobius.toml"
    parsed = pathmodes.parse_problem(world.read_text(), world)
    assert parsed.planner == pathmodes.load_problem(world).planner
    with pytest.raises(ValueError, match="^inline.toml:"):
        pathmodes.parse_problem("name = 1", "inline.toml")


def test_shards_are_contiguous_and_cover_the_input():
    assert shard_bounds(10, 4) == [(0, 3), (3, 6), (6, 8), (8, 10)]
    assert shard_bounds(3, 8) == [(0, 1), (1, 2), (2, 3)]
    assert shard_bounds(0, 8) == [(0, 0)]


def test_lines_are_cut_into_whole_numbered_chunks():
    data = b"aaaa\nbb\n\ncccccc\nd\n"
    chunks = split_lines(data, 3)
    assert b"".join(c for _, c in chunks) == data
    assert all(c.endswith(b"\n") for _, c in chunks)
    assert chunks == [(1, b"aaaa\nbb\n"), (3, b"\ncccccc\n"), (5, b"d\n")]
    assert split_lines(b"one line, no newline", 4) == [(1, b"one line, no newline")]
    assert split_lines(b"", 2) == []


def two_disc_database(count: int, seed: int):
    """Paths of plane-two-discs round its three modes (above both discs, through the
    gap, below both), 20 states each; the gap's paths only in the last tenth (so that
    only the last shard finds that mode), and every 97th path through a disc."""
    rng = np.random.default_rng(seed)
    start, goal = np.array([0.5, 5.0]), np.array([9.5, 5.0])
    paths = []
    for i in range(count):
        if i % 97 == 50:
            middle = np.array([5.0, 3.5])  # inside the lower disc
        elif i >= count * 9 // 10 and i % 3 == 0:
            middle = np.array([5.0 + rng.uniform(-0.3, 0.3), 5.0 + rng.uniform(-0.05, 0.05)])
        else:
            y = 9.0 if rng.random() < 0.5 else 1.0
            middle = np.array([5.0 + rng.uniform(-0.3, 0.3), y + rng.uniform(-0.3, 0.3)])
        t = np.linspace(0.0, 1.0, 10)[:, None]
        first = start + t * (middle - start)
        second = middle + t * (goal - middle)
        paths.append(np.vstack([first, second[1:], goal[None, :]]))
    return paths


def hausdorff(a: np.ndarray, b: np.ndarray) -> float:
    d = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    return max(d.min(axis=1).max(), d.min(axis=0).max())


def partition(membership):
    groups = {}
    for i, k in enumerate(membership):
        groups.setdefault(k, set()).add(i)
    return {frozenset(g) for g in groups.values()}


def test_sharded_compression_has_the_cli_partition_and_modes(client, cli, tmp_path):
    paths = two_disc_database(1200, seed=5)
    database = tmp_path / "paths.jsonl"
    database.write_text("".join(json.dumps({"states": p.tolist()}) + "\n" for p in paths)
                        + "not a path\n")
    world = WORLDS / "plane-two-discs.toml"
    out = tmp_path / "cli.json"
    done = cli("compress", database, "--problem", world, "--json", out)
    assert done.returncode == 0, done.stderr
    expected = json.loads(out.read_text())

    result = compress_distributed(database, world, shards=4, client=client)
    ours = json.loads(result.to_json())
    assert len(result) == len(expected["modes"]) == 3
    # Exactly equal: the input, the skipped paths (same lines, same reasons) and the
    # partition of the paths. (The mode indices may differ: the modes above and below
    # both discs are mirror images, of costs within ε_E, so their order may swap.)
    for key in ["problem", "space", "seed", "paths", "valid", "invalid_count", "invalid"]:
        assert ours[key] == expected[key], key
    assert partition(ours["membership"]) == partition(expected["membership"])
    assert ours["joined_early"] + ours["optimized"] == expected["valid"]
    # Within ε: the modes' paths (Hausdorff distance, the mode database's test), each
    # matched with the mode of the same members.
    same = dict(zip(ours["membership"], expected["membership"]))
    assert sorted(k for k in same if k is not None) == [0, 1, 2]
    epsilon = pathmodes.load_problem(world).planner["epsilon"]
    for k, mine in enumerate(ours["modes"]):
        theirs = expected["modes"][same[k]]
        assert ours["members"][k] == expected["members"][same[k]]
        assert hausdorff(np.array(mine["states"]), np.array(theirs["states"])) < epsilon
        assert abs(mine["cost"] - theirs["cost"]) < epsilon
    assert result.membership == ours["membership"]
    assert [m.cost for m in result.modes] == [m["cost"] for m in ours["modes"]]


def test_sharded_compression_of_arrays_names_them_by_index(client):
    paths = two_disc_database(300, seed=9)
    problem = pathmodes.load_problem(WORLDS / "plane-two-discs.toml")
    whole = pathmodes.compress(paths, problem)
    sharded = compress_distributed(paths, WORLDS / "plane-two-discs.toml", shards=3,
                                   client=client)
    assert partition(sharded.membership) == partition(whole.membership)
    assert sharded.invalid == whole.invalid
    assert [b["source"] for b in sharded.invalid] == ["paths[50]", "paths[147]", "paths[244]"]


def test_read_path_database_entries_compress_as_the_cli(cli, tmp_path):
    database = tmp_path / "paths.jsonl"
    good = [[0.5, 5.0], [5.0, 9.0], [9.5, 5.0]]
    database.write_text(json.dumps({"states": good}) + "\n\n{\"states\": [[1, 2], [3]]}\n"
                        "nonsense\n")
    entries = pathmodes.read_path_database(database)
    assert [(s, line) for s, line, _ in entries] == [("line 1", 1), ("line 3", 3),
                                                     ("line 4", 4)]
    assert entries[0][2].shape == (3, 2)
    assert entries[1][2] == [[1.0, 2.0], [3.0]]  # ragged rows stay lists
    assert entries[2][2].startswith("not a path record")
    world = WORLDS / "plane-two-discs.toml"
    out = tmp_path / "cli.json"
    done = cli("compress", database, "--problem", world, "--json", out)
    assert done.returncode == 0, done.stderr
    expected = json.loads(out.read_text())
    ours = json.loads(pathmodes.compress(entries, pathmodes.load_problem(world)).to_json())
    assert without_times(ours) == without_times(expected)
    again = pathmodes.Compression.from_json(json.dumps(ours))
    assert json.loads(again.to_json()) == ours


def repo_data(relative: str):
    path = ROOT / relative
    if not path.exists():
        pytest.fail(f"{path} is missing: the repository's robots and MotionBenchMaker problems")
    return path


def same_shape(a, b, where="report"):
    """The same keys in the same order at every level, and the same kinds of values."""
    if isinstance(b, dict):
        assert isinstance(a, dict) and list(a) == list(b), where
        for k in b:
            same_shape(a[k], b[k], f"{where}.{k}")
    elif isinstance(b, list):
        assert isinstance(a, list) and len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b)):
            same_shape(x, y, f"{where}[{k}]")
    elif b is not None and a is not None:
        assert type(a) is type(b) or {type(a), type(b)} <= {int, float}, where


def test_bench_mbm_writes_the_cli_json(client, cli, tmp_path):
    robot, problems = repo_data("robots/ur5"), repo_data("benches/mbm/ur5")
    subset = tmp_path / "problems"
    subset.mkdir()
    for scenario in ["box_ur5", "table_pick_ur5"]:
        (subset / scenario).symlink_to(problems / scenario)
    assert [(s, i) for s, i, _, _ in find_mbm_problems(subset, 1)] == [
        ("box_ur5", 1), ("table_pick_ur5", 1)]
    args = ["--robot", robot, "--problems", subset, "--per-scenario", 1,
            "--time-limit", 0.5]
    cli_out, ours_out = tmp_path / "cli.json", tmp_path / "ours.json"
    done = cli("bench", "mbm", *args, "--json", cli_out)
    assert done.returncode == 0, done.stderr
    address = client.scheduler.address
    ran = subprocess.run(
        [sys.executable, "-m", "pathmodes.distributed", "bench-mbm", *map(str, args),
         "--json", str(ours_out), "--scheduler", address],
        cwd=ROOT, capture_output=True, text=True,
    )
    assert ran.returncode == 0, ran.stderr
    assert "box_ur5" in ran.stdout and "all" in ran.stdout
    expected, ours = json.loads(cli_out.read_text()), json.loads(ours_out.read_text())
    same_shape(ours, expected)
    for key in ["robot", "model", "time_limit_s", "seed"]:
        assert ours[key] == expected[key], key
    for mine, theirs in zip(ours["problems"], expected["problems"], strict=True):
        for key in ["scenario", "index", "valid"]:
            assert mine[key] == theirs[key], key
        assert mine["time_s"] <= 0.5 + 0.2
    assert ours["summary"]["problems"] == 2
