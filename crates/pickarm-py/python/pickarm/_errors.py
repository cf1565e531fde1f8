"""The exceptions pickarm raises. Messages are the CLI's (``pickarm ...`` prints them
after ``error:``)."""
from __future__ import annotations

from typing import Any, Optional

__all__ = ["PickarmError", "ModelError", "Unreachable", "ExprError"]


class PickarmError(Exception):
    """Base class of pickarm's errors; raised itself when a run fails (a simulation
    that does not converge, trajectory planning, an internal error)."""

    __module__ = "pickarm"


class ModelError(PickarmError, ValueError):
    """A model, zone, study or scenario file (or name) that cannot be loaded. The
    message names the file, and for a bad value the line and column:
    ``my_arm.toml:12:5: unknown key `lenght` ...``."""

    __module__ = "pickarm"


class Unreachable(PickarmError):
    """Inverse kinematics found no solution: the target is out of reach (proved by the
    closed form), the numeric solver did not converge, or (with ``all=False``) no
    solution is within the joint limits. ``report`` is the ``pickarm ik --json``
    dictionary of the request (``"status"``, ``"reachable"``, ``"error"``, ...)."""

    __module__ = "pickarm"

    def __init__(self, message: str, report: Optional[dict[str, Any]] = None) -> None:
        super().__init__(message)
        self.report = report


class ExprError(PickarmError, ValueError):
    """An ADAMS function expression that does not parse or cannot be evaluated at a
    requested time; the message has a caret under the expression."""

    __module__ = "pickarm"
