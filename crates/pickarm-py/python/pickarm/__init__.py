"""pickarm: kinematic design of fruit- and vegetable-picking robot arms.

Python bindings of the Rust library ``pickarm-core``. Everything is SI (m, rad, s),
whatever units a model file is written in; arrays are numpy float64; every dictionary
is the ``--json`` output of the matching ``pickarm`` command.

>>> import pickarm
>>> m = pickarm.Model("eggplant")
>>> T = m.fk([0.0, 0.5, -0.8, 0.3])          # (4, 4) world_from_gripper
>>> sols = m.ik(T[:3, 3], approach=T[:3, 2])  # every closed-form solution
"""
from __future__ import annotations

from ._errors import ExprError, ModelError, PickarmError, Unreachable
from typing import Any, Optional

from ._pickarm import (
    BUILTIN_MODELS,
    BUILTIN_ZONES,
    DEFAULT_SEED,
    Model,
    PickTask,
    Search,
    Study,
    __version__,
    builtin_source,
    expr,
    pick,
    simulate,
    traj,
)
from ._pickarm import optimize as _optimize_here


def optimize(study: Any = None, client: Any = None) -> dict[str, Any]:
    """A study run, as ``pickarm optimize --json``: a zone study (link lengths against a
    required zone) or a scenario study (NSGA-II co-design on the picking task).

    ``client`` (a ``dask.distributed.Client``) scores each generation of a scenario
    study's search on the cluster; the result is the dict of the local run for the
    same seed. A zone study's search is not by generations: ``client`` with one is a
    ``ValueError``.
    """
    if client is None:
        return _optimize_here(study)
    if study is None:
        raise ValueError(
            "client= scores a scenario study's generations on a cluster; the default "
            "study is a zone study (run it without client=)"
        )
    from ._dask import optimize_on

    # Study() raises ValueError for a zone study, naming it.
    return optimize_on(study, client)

__all__ = [
    "BUILTIN_MODELS",
    "BUILTIN_ZONES",
    "DEFAULT_SEED",
    "ExprError",
    "Model",
    "ModelError",
    "PickTask",
    "Search",
    "Study",
    "PickarmError",
    "Unreachable",
    "__version__",
    "builtin_source",
    "expr",
    "optimize",
    "pick",
    "simulate",
    "traj",
]
