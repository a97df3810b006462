"""MCAP export and path-database compression, compared with the command line."""

import json

import numpy as np
import pytest
from mcap.reader import make_reader

import pathmodes
from conftest import WORLDS


def mode_messages(path):
    with open(path, "rb") as f:
        reader = make_reader(f)
        return [json.loads(message.data) for _schema, channel, message
                in reader.iter_messages() if channel.topic == "/pathmodes/modes"]


def test_to_mcap_writes_the_modes_the_cli_writes(cli, tmp_path):
    world = WORLDS / "torus.toml"
    cli_out = tmp_path / "cli.mcap"
    done = cli("run", world, "--seed", 1, "--quiet", "--mcap", cli_out)
    assert done.returncode == 0, done.stderr
    result = pathmodes.load_problem(world).run(seed=1)
    py_out = tmp_path / "py.mcap"
    result.to_mcap(py_out)
    ours, theirs = mode_messages(py_out), mode_messages(cli_out)
    assert len(ours) == len(result) >= 4
    assert ours == theirs
    assert [m["cost"] for m in ours] == [m.cost for m in result.modes]


def test_to_mcap_of_an_unwritable_path_raises_os_error(tmp_path):
    result = pathmodes.load_problem(WORLDS / "mobius.toml").run(time_limit=0.05)
    with pytest.raises(OSError):
        result.to_mcap(tmp_path / "no-such-dir" / "out.mcap")


def recorded_paths():
    """Four paths round each of the three modes of plane-two-discs (above both discs,
    through the gap, below both), and one straight through the lower disc. Coordinates
    have three decimals, which read back exactly from the JSON-lines file the command
    line gets."""
    rng = np.random.default_rng(7)
    paths = []
    for _copy in range(4):
        for y, spread in [(9.0, 0.3), (5.0, 0.05), (1.0, 0.3)]:
            middle = [5.0 + rng.uniform(-0.3, 0.3), y + rng.uniform(-spread, spread)]
            paths.append(np.round(np.array([[0.5, 5.0], middle, [9.5, 5.0]]), 3))
    paths.append(np.array([[0.5, 5.0], [5.0, 3.5], [9.5, 5.0]]))
    return paths


def test_compress_gives_the_cli_compression(cli, tmp_path):
    paths = recorded_paths()
    database = tmp_path / "paths.jsonl"
    database.write_text("".join(json.dumps({"states": p.tolist()}) + "\n" for p in paths))
    out = tmp_path / "cli.json"
    world = WORLDS / "plane-two-discs.toml"
    done = cli("compress", database, "--problem", world, "--json", out)
    assert done.returncode == 0, done.stderr
    expected = json.loads(out.read_text())

    result = pathmodes.compress(paths, pathmodes.load_problem(world))
    py_out = tmp_path / "py.json"
    result.to_json(py_out)
    ours = json.loads(py_out.read_text())
    for key in expected:
        if key not in {"time_s", "invalid"}:
            assert ours[key] == expected[key], key
    # The same paths skipped for the same reasons; named by index instead of line.
    assert [(b["index"], b["reason"]) for b in ours["invalid"]] == \
        [(b["index"], b["reason"]) for b in expected["invalid"]]

    assert len(result) == 3
    assert result.paths == len(paths) and result.valid == len(paths) - 1
    assert result.membership[-1] is None
    assert result.invalid[0]["index"] == len(paths) - 1
    assert result.invalid[0]["source"] == f"paths[{len(paths) - 1}]"
    assert sorted(result.members) == [4, 4, 4]
    assert result.mode_set.modes[0].cost == result.modes[0].cost


def test_compress_takes_lists_and_reports_bad_widths():
    problem = pathmodes.load_problem(WORLDS / "plane-two-discs.toml")
    above = [[0.5, 5.0], [5.0, 9.0], [9.5, 5.0]]
    wide = [[0.5, 5.0, 0.0], [9.5, 5.0, 0.0]]
    result = pathmodes.compress([above, wide], problem)
    assert result.membership == [0, None]
    assert len(result) == 1
    assert "coordinates" in result.invalid[0]["reason"]
