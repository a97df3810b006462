"""Shared fixtures: the repository's worlds and the `pathmodes` command-line tool.

The tests compare the Python API with the command line on the same problem files, so
they need the release binary: PATHMODES_CLI, or target/release/pathmodes of the
repository (built by `cargo build --release`).
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
WORLDS = ROOT / "worlds"


def cli_path() -> Path:
    return Path(os.environ.get("PATHMODES_CLI", ROOT / "target" / "release" / "pathmodes"))


@pytest.fixture(scope="session")
def cli():
    """Run `pathmodes ARGS...`; returns the completed process (never raises on failure)."""
    binary = cli_path()
    if not binary.exists():
        pytest.fail(f"{binary} is missing: run `cargo build --release` first")

    def run(*args, cwd=ROOT):
        return subprocess.run(
            [str(binary), *map(str, args)], cwd=cwd, capture_output=True, text=True
        )

    return run


@pytest.fixture(scope="session")
def cli_json(cli, tmp_path_factory):
    """The JSON of `pathmodes run WORLD --seed SEED --json OUT`."""

    def run(world, seed):
        out = tmp_path_factory.mktemp("cli") / "out.json"
        done = cli("run", world, "--seed", seed, "--json", out)
        assert done.returncode == 0, done.stderr
        return json.loads(out.read_text())

    return run


def cli_error(done) -> str:
    """The message `pathmodes` printed after `Error: `."""
    assert done.returncode != 0
    text = done.stderr.rstrip("\n")
    assert text.startswith("Error: "), done.stderr
    return text.removeprefix("Error: ")
