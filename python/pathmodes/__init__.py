"""Multi-mode estimation: all the locally optimal, topologically distinct paths (modes)
between a start and a goal.

    >>> import pathmodes
    >>> problem = pathmodes.load_problem("worlds/torus.toml")
    >>> result = problem.run(seed=1)
    >>> [round(m.cost, 3) for m in result.modes]   # doctest: +SKIP

The planner is the Rust library `pathmodes`; a seed gives the same modes as
`pathmodes run FILE --seed N`. `pathmodes.distributed` runs batches of problems and
large path databases on a Dask cluster.
"""

from ._pathmodes import (
    Compression,
    InvalidStateError,
    Mode,
    ModeSet,
    Problem,
    Robot,
    __version__,
    compress,
    load_problem,
    parse_problem,
    read_path_database,
)

__all__ = [
    "Compression",
    "InvalidStateError",
    "Mode",
    "ModeSet",
    "Problem",
    "Robot",
    "__version__",
    "compress",
    "load_problem",
    "parse_problem",
    "read_path_database",
]
