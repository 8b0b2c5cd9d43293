"""The outcome of `guidance.resolve` and what its resolvers share.

`Decision` is what every resolver returns (`guidance.resolution` for any number of
targets, `guidance.single` for the one-target hot path, `guidance.envelope` for the
flight-path band); the tolerances here are the ones all of them apply. Kept apart from
`guidance.resolution` so that the one-target path can build a Decision without
importing the general resolver (which imports it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "FEASIBILITY_TOL",
    "INFLATE",
    "TIE",
    "Decision",
    "angle_between",
    "angle_of_lists",
    "avoiding_decision",
]

FEASIBILITY_TOL = 1e-9  # rad (scaled-space angle, kappa / sin(alpha)) counted as grazing
INFLATE = 1e-7  # resolution works on semi-axes this much larger (relative), so that a
# grazing answer is strictly outside the margin ellipsoid despite rounding
TIE = 1e-9  # candidates this close in u . n are ties, broken towards `current`


@dataclass(frozen=True)
class Decision:
    """Outcome of `resolve`.

    Attributes
    ----------
    direction : ndarray, shape (3,)
        Unit own-velocity direction to fly. Never nan.
    status : str
        "clear": the nominal direction has no conflict within the look-ahead and is
        returned. "recovering": the own UAV is inside a margin surface but outside the
        true region (module notes). "avoiding": a direction that clears the targets was
        found (exact mode) or the paper's iteration was applied (paper mode; see
        `clears`). "infeasible": exact mode found no direction at the own speed that
        clears all targets within the look-ahead (the direction is then the candidate
        whose first predicted entry is latest), or the own UAV is inside a true region
        (the direction is the shortest way out).
    mode : str
        "exact" or "paper".
    conflicting : tuple of int
        Targets in conflict along the nominal direction within the look-ahead, ordered by
        predicted entry time.
    t_entry_s : ndarray, shape (N,)
        Predicted entry time along the nominal direction, s (nan when its straight line
        does not cross that target's region in the future; reported even beyond the
        look-ahead).
    considered : tuple of int
        Targets whose regions shaped the decision (paper: the pair; exact: every target
        reachable within the look-ahead).
    active : tuple of int
        Targets whose region the chosen direction grazes (exact mode).
    clears : bool
        The chosen direction has no conflict within the look-ahead with any target.
    turn_rad : float
        Angle between the nominal and the chosen direction, rad.
    inside : tuple of int
        Targets whose region contains the own UAV now.
    perturbed : bool
        Paper mode applied its perturbation for parallel avoidance directions.
    reason : str
        One line saying how the direction was chosen.
    """

    direction: np.ndarray
    status: str
    mode: str
    conflicting: tuple[int, ...]
    t_entry_s: np.ndarray
    considered: tuple[int, ...] = ()
    active: tuple[int, ...] = ()
    clears: bool = True
    turn_rad: float = 0.0
    inside: tuple[int, ...] = ()
    perturbed: bool = False
    reason: str = ""


_new = object.__new__


def avoiding_decision(
    direction: np.ndarray,
    conflicting: tuple[int, ...],
    t_entry_s: np.ndarray,
    considered: tuple[int, ...],
    turn_rad: float,
    reason: str,
    status: str = "avoiding",
    active: tuple[int, ...] | None = None,
) -> Decision:
    """``Decision(direction, status, "exact", conflicting, t_entry_s, considered=...,
    active=considered, clears=True, turn_rad=..., reason=...)``, in a third of the time
    (``active``: the targets active at the answer, if not every considered one).

    The hot path of one target builds one Decision per call, and the frozen
    dataclass's ``__init__`` (one ``object.__setattr__`` per field) costs about 1.5 us,
    a tenth of that whole call.
    This fills the instance's ``__dict__`` directly: the same object, field for field
    (tests/guidance/test_fast_paths.py checks it against the constructor). "clear"
    decisions pass ``considered=()``: then nothing is active either.
    """
    d = _new(Decision)
    d.__dict__.update(
        direction=direction,
        status=status,
        mode="exact",
        conflicting=conflicting,
        t_entry_s=t_entry_s,
        considered=considered,
        active=considered if active is None else active,
        clears=True,
        turn_rad=turn_rad,
        inside=(),
        perturbed=False,
        reason=reason,
    )
    return d


def _cross(a, b) -> list[float]:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def angle_between(a: np.ndarray, b: np.ndarray) -> float:
    """Angle between two vectors, rad (accurate for small and large angles)."""
    return angle_of_lists(a.tolist(), b.tolist())


def angle_of_lists(al: list[float], bl: list[float]) -> float:
    """`angle_between` of two vectors given as lists of 3 floats."""
    return math.atan2(math.hypot(*_cross(al, bl)), al[0] * bl[0] + al[1] * bl[1] + al[2] * bl[2])
