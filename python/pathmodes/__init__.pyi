"""Type stubs of the pathmodes Python API (the Rust extension pathmodes._pathmodes)."""

from collections.abc import Callable, Mapping, Sequence
from os import PathLike
from typing import Any, Literal, overload

import numpy as np
import numpy.typing as npt

__version__: str

Termination = Literal["converged", "time_limit", "iterations", "interrupted"]

def load_problem(path: str | PathLike[str]) -> Problem:
    """Read and check a problem file (TOML).

    Raises ValueError (with the message `pathmodes run` prints) for a file that does not
    parse or a problem that makes no sense, OSError (FileNotFoundError, PermissionError)
    when the file cannot be read. The loader's warnings (what `pathmodes run` prints as
    "warning: ...") are issued as UserWarning.
    """

def parse_problem(text: str, origin: str | PathLike[str] = "<text>") -> Problem:
    """A problem from the text of a problem file (TOML), as `load_problem` reads a file.

    `origin` names the text in error messages, and its folder is where the files the
    problem names (meshes, scenes) are looked for.
    """

class InvalidStateError(ValueError):
    """A start or goal state out of bounds or in collision."""

class Robot:
    """A robot arm (URDF, SRDF, collision model) loaded once to make many problems."""

    @staticmethod
    def find_in(
        folder: str | PathLike[str],
        model: Literal["convex-parts", "convex", "exact", "spheres"] | None = None,
    ) -> Robot:
        """The robot of a folder: its URDF (`*.urdf`, not `*_spherized.urdf`) and SRDF,
        as `pathmodes bench mbm --robot folder` finds them."""
    def moveit_problem(
        self,
        scene: str | PathLike[str],
        request: str | PathLike[str],
        group: str | None = None,
    ) -> Problem:
        """The problem of a MoveIt planning scene and motion-plan request; a start or
        goal out of bounds or in collision raises InvalidStateError."""
    @property
    def urdf(self) -> PathLike[str]: ...
    @property
    def model(self) -> str: ...

class Problem:
    """A planning problem: a space, a validity checker, start, goal and planner parameters."""

    @staticmethod
    def from_moveit(
        urdf: str | PathLike[str],
        srdf: str | PathLike[str] | None,
        scene: str | PathLike[str],
        request: str | PathLike[str],
        group: str | None = None,
        model: Literal["convex-parts", "convex", "exact", "spheres"] | None = None,
    ) -> Problem:
        """An arm problem from MoveIt files, as `pathmodes run --urdf --srdf --scene
        --request [--group] [--model]`: joints outside the planning group are held at the
        request's values; `model` is the robot's collision model (default "convex-parts")."""

    @staticmethod
    def custom(
        *,
        space: Literal["plane", "se2", "se3"] = "plane",
        bounds: Sequence[Sequence[float]],
        is_valid: Callable[[tuple[float, ...]], object],
        start: Sequence[float] | npt.ArrayLike,
        goal: Sequence[float] | npt.ArrayLike,
        name: str = "custom",
        planner: Mapping[str, Any] | None = None,
        rotation_weight: float | None = None,
    ) -> Problem:
        """A problem whose validity checker is the Python callable `is_valid`.

        `is_valid(state)` gets a state as a tuple of floats in the space's coordinates
        (plane: (x, y); se2: (x, y, theta); se3: (x, y, z, qx, qy, qz, qw)) and returns
        whether it is free (its truth value is used). Motions are checked by calling it
        at states every `resolution` along a segment. Each call takes the GIL for the
        call only and costs about 0.7 us more than the function itself (measured: 1.8 us
        per call for a two-disc check in plain Python); an exception it raises stops the
        run and is raised by `run`.

        `bounds` has one [min, max] per position axis (2 for plane and se2, 3 for se3);
        `rotation_weight` (se2/se3, default 1.0) is the distance of one radian of turning;
        `planner` takes the keys of a problem file's [planner] table.
        """

    def run(
        self,
        seed: int | None = None,
        time_limit: float | None = None,
        max_cost_ratio: float | None = None,
    ) -> ModeSet:
        """Estimate the modes.

        `seed`, `time_limit` (seconds) and `max_cost_ratio` override the problem's
        [planner] values (seed 1 and no limit unless the file says otherwise), like the
        CLI's flags. The GIL is released while planning; Ctrl-C stops the run, which
        returns what it found with termination "interrupted".
        """

    def is_valid(self, state: Sequence[float] | npt.ArrayLike) -> bool:
        """Whether the state with these coordinates is free (by the problem's checker)."""

    @property
    def name(self) -> str: ...
    @property
    def space(self) -> str:
        """The space kind: plane, sphere, torus, mobius, klein, se2 or se3."""
    @property
    def start(self) -> npt.NDArray[np.float64]: ...
    @property
    def goal(self) -> npt.NDArray[np.float64]: ...
    @property
    def planner(self) -> dict[str, Any]:
        """The planner parameters, defaults filled in."""

class ModeSet:
    """The modes a run found, cheapest first, and how the run ended."""

    @property
    def modes(self) -> list[Mode]: ...
    @property
    def termination(self) -> Termination: ...
    @property
    def converged(self) -> bool: ...
    @property
    def roadmap_vertices(self) -> int: ...
    @property
    def roadmap_edges(self) -> int: ...
    @property
    def iterations(self) -> int: ...
    @property
    def time_s(self) -> float: ...
    @property
    def first_path_s(self) -> float | None:
        """Seconds from the start of the run to the first start-to-goal path."""
    @property
    def seed(self) -> int: ...
    @property
    def problem(self) -> str: ...
    @property
    def space(self) -> str: ...
    @property
    def joint_names(self) -> list[str] | None: ...
    @property
    def classes(self) -> dict[str, Any] | None:
        """Summary of the labels: {"distinct", "shared", "unlabelled"}, or None."""
    @overload
    def to_json(self, path: str | PathLike[str]) -> None: ...
    @overload
    def to_json(self, path: None = None) -> str: ...
    def to_json(self, path: str | PathLike[str] | None = None) -> str | None:
        """Write the result in the format of `pathmodes run --json` (atomically); without
        a path, return that text."""
    @staticmethod
    def from_json(text: str) -> ModeSet:
        """A result from the JSON of `pathmodes run --json` (or `to_json()`), read back
        bit for bit. Raises ValueError for other text."""
    def to_mcap(self, path: str | PathLike[str]) -> None:
        """Write the result as MCAP, as `pathmodes run --mcap` does (the problem, one
        message per mode, a Foxglove scene, joint trajectories for arms)."""
    def __len__(self) -> int: ...

PathEntry = tuple[str, int | None, npt.NDArray[np.float64] | list[list[float]] | str]

def read_path_database(path: str | PathLike[str]) -> list[PathEntry]:
    """The entries of a path database (JSON lines or MCAP), as `pathmodes compress`
    reads it: `(source, line, states)`, states an array of shape (n, width), a list of
    lists when ragged, or the reason (str) the entry is not a path record."""

def compress(
    paths: Sequence[npt.ArrayLike | PathEntry], problem: Problem
) -> Compression:
    """Compress recorded paths (arrays of shape (n, dimension), states in the space's
    coordinates, or entries of `read_path_database`) into the modes of `problem`, as
    `pathmodes compress` does. Invalid paths are skipped and listed in
    `Compression.invalid`. The GIL is released."""

class Compression:
    """The result of `compress`."""

    @property
    def modes(self) -> list[Mode]: ...
    @property
    def membership(self) -> list[int | None]:
        """For each input path, the index of its mode; None when it was skipped."""
    @property
    def members(self) -> list[int]:
        """The number of input paths in each mode."""
    @property
    def compression_ratio(self) -> float: ...
    @property
    def invalid(self) -> list[dict[str, Any]]:
        """The skipped paths: {"index", "source", "reason"}."""
    @property
    def paths(self) -> int: ...
    @property
    def valid(self) -> int: ...
    @property
    def time_s(self) -> float: ...
    @property
    def mode_set(self) -> ModeSet:
        """The modes as a ModeSet (no roadmap)."""
    @overload
    def to_json(self, path: str | PathLike[str]) -> None: ...
    @overload
    def to_json(self, path: None = None) -> str: ...
    def to_json(self, path: str | PathLike[str] | None = None) -> str | None:
        """Write the format of `pathmodes compress --json`; without a path, return it."""
    @staticmethod
    def from_json(text: str, problem: Problem | None = None) -> Compression:
        """A compression from the JSON of `pathmodes compress --json`, read back bit for
        bit (`problem`, if given, is drawn by `to_mcap`)."""
    def to_mcap(self, path: str | PathLike[str]) -> None:
        """Write what `pathmodes compress --mcap` writes."""
    def __len__(self) -> int: ...

class Mode:
    """One mode: a locally optimal path, densely interpolated."""

    @property
    def cost(self) -> float: ...
    @property
    def converged(self) -> bool: ...
    @property
    def iterations(self) -> int: ...
    @property
    def states(self) -> npt.NDArray[np.float64]:
        """Shape (n, dimension): the states in the space's coordinates."""
    @property
    def points(self) -> npt.NDArray[np.float64]:
        """Shape (n, 3): the states' 3-D points (z = 0 on the plane)."""
    @property
    def keypoints(self) -> dict[str, npt.NDArray[np.float64]] | None:
        """Arms: each keypoint's path (the group's tips and link origins that tell its
        modes apart), link name to shape (n, 3); None for other spaces."""
    @property
    def label(self) -> str | None:
        """The mode's homotopy class label where it can be computed exactly (the "class"
        of the JSON), else None."""
