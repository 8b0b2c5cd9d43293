"""Orientation of a protected region: the rotation from its own axes to ENU.

Symbols (SI units, ENU world axes x east, y north, z up)
--------------------------------------------------------
R        rotation matrix (3, 3) whose columns are the region's own axes (the directions
         of its semi-axes a, b, c) in world coordinates: x_world = R x_body
yaw      rotation about the world up axis, from east towards north, rad
pitch    elevation of the first axis above the horizontal (nose up positive), rad
roll     rotation about the first axis, positive lifting the second (left) axis, rad

``R = Rz(yaw) Ry(-pitch) Rx(roll)``: the first axis is
``(cos pitch cos yaw, cos pitch sin yaw, sin pitch)`` (the own UAV's direction
convention of guidance.envelope), the second is horizontal for roll 0 and points to the
left of the first, the third completes a right-handed frame (up for pitch and roll 0).
Identity is yaw = pitch = roll = 0: the semi-axes along east, north, up (a region
with no orientation).

`velocity_frame` is the frame of a velocity v: yaw = atan2(v_y, v_x), pitch =
atan2(v_z, |v_xy|), roll 0 (along track, across track to the left, up); v = 0 gives the
identity.

Every geometry routine that takes a rotation works in the region's own axes: relative
positions and velocities go in as ``R^T x``, the axis-aligned solve runs unchanged,
directions and points come back as ``R y``.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["rotation_matrix", "to_body", "to_world", "velocity_frame", "velocity_frames"]


def rotation_matrix(yaw: float, pitch: float, roll: float) -> np.ndarray:
    """``Rz(yaw) Ry(-pitch) Rx(roll)`` (module notes), angles in rad: (3, 3)."""
    cy, sy = math.cos(yaw), math.sin(yaw)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cr, sr = math.cos(roll), math.sin(roll)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, -sp], [0.0, 1.0, 0.0], [sp, 0.0, cp]])  # Ry(-pitch)
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    return rz @ ry @ rx


def velocity_frames(v) -> np.ndarray:
    """`velocity_frame` of each row of v (..., 3): (..., 3, 3)."""
    v = np.asarray(v, dtype=float)
    h = np.hypot(v[..., 0], v[..., 1])
    yaw = np.arctan2(v[..., 1], v[..., 0])
    pitch = np.arctan2(v[..., 2], h)
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    out = np.empty((*v.shape[:-1], 3, 3))
    out[..., 0, 0], out[..., 0, 1], out[..., 0, 2] = cy * cp, -sy, -cy * sp
    out[..., 1, 0], out[..., 1, 1], out[..., 1, 2] = sy * cp, cy, -sy * sp
    out[..., 2, 0], out[..., 2, 1], out[..., 2, 2] = sp, 0.0, cp
    return out


def velocity_frame(v) -> np.ndarray:
    """The frame (3, 3) of velocity v (3,): along track, across track (left), up."""
    return velocity_frames(np.asarray(v, dtype=float).reshape(3))


def to_body(rot: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``R^T x`` for rotations (..., 3, 3) and vectors (..., 3) that broadcast."""
    return np.einsum("...ji,...j->...i", rot, x)


def to_world(rot: np.ndarray, x: np.ndarray) -> np.ndarray:
    """``R x`` for rotations (..., 3, 3) and vectors (..., 3) that broadcast."""
    return np.einsum("...ij,...j->...i", rot, x)
