"""Orientation of the targets' protected regions: the scenario keys and their rotations.

A target's region is an ellipsoid with semi-axes ``semi_axes_m`` (a, b, c). Its axes are
(docs/scenario-traffic.md, "Protected region"):

- ``orientation: axes`` (the default): along east, north, up;
- ``orientation: velocity``: along track, across track (to the left) and up of the
  target's velocity at each instant (`guidance.orientation.velocity_frame`): the region
  turns as the target manoeuvres;
- ``orientation_deg: [yaw, pitch, roll]``: a fixed rotation ``Rz(yaw) Ry(-pitch)
  Rx(roll)`` of the ENU axes (`guidance.orientation.rotation_matrix`; yaw from east
  towards north, pitch nose up, roll lifting the left axis), degrees.

`Target.orientation` holds None (aligned), "velocity" or the fixed (3, 3) rotation.
`rotations` turns a list of targets and their velocities into the rotations (..., N, 3,
3) every geometry routine takes, or None when every region is aligned: then callers pass
nothing and run the aligned code.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from guidance.orientation import rotation_matrix, velocity_frames

__all__ = [
    "any_oriented",
    "check_angles",
    "controller_orientations",
    "orientation_of",
    "rotations",
]


def check_angles(value: Sequence[float]) -> None:
    """``orientation_deg``: three finite angles in degrees, the pitch within [-90, 90]."""
    if not all(isinstance(x, int | float) and math.isfinite(x) for x in value):
        raise ValueError(
            "orientation_deg must be three finite angles [yaw, pitch, roll] in degrees, "
            f"got {value!r}"
        )
    if not -90.0 <= float(value[1]) <= 90.0:
        raise ValueError(
            "orientation_deg: the pitch (second angle) must lie in [-90, 90] degrees, "
            f"got {value[1]!r}"
        )


def orientation_of(orientation: str, orientation_deg: Sequence[float] | None):
    """`Target.orientation` from the validated keys: None, "velocity" or (3, 3)."""
    if orientation == "velocity":
        return "velocity"
    if orientation_deg is None or not any(orientation_deg):
        return None
    yaw, pitch, roll = (math.radians(float(x)) for x in orientation_deg)
    rot = rotation_matrix(yaw, pitch, roll)
    rot.flags.writeable = False
    return rot


def rotations(targets: Sequence, velocities) -> np.ndarray | None:
    """The regions' rotations (..., N, 3, 3) for target velocities (..., N, 3) (m/s, the
    frame of a "velocity" region), or None when every region is aligned with ENU."""
    kinds = [t.orientation for t in targets]
    if all(k is None for k in kinds):
        return None
    v = np.asarray(velocities, dtype=float)
    out = np.broadcast_to(np.eye(3), (*v.shape[:-1], 3, 3)).copy()
    for i, kind in enumerate(kinds):
        if isinstance(kind, str):
            out[..., i, :, :] = velocity_frames(v[..., i, :])
        elif kind is not None:
            out[..., i, :, :] = kind
    return out


def controller_orientations(targets: Sequence) -> list | None:
    """The ``orientations`` argument of `guidance.flight.FlightComputer` (None: all
    aligned)."""
    kinds = [t.orientation for t in targets]
    return None if all(k is None for k in kinds) else kinds


def any_oriented(targets: Sequence) -> bool:
    """True when some target's region is not aligned with ENU."""
    return any(t.orientation is not None for t in targets)
