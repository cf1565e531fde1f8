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
from ._pickarm import (
    BUILTIN_MODELS,
    BUILTIN_ZONES,
    DEFAULT_SEED,
    Model,
    __version__,
    builtin_source,
    expr,
    optimize,
    pick,
    simulate,
    traj,
)

__all__ = [
    "BUILTIN_MODELS",
    "BUILTIN_ZONES",
    "DEFAULT_SEED",
    "ExprError",
    "Model",
    "ModelError",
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
