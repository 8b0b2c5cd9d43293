"""Conflict detection against ellipsoidal protected regions (paper section 3.1, eq. 6).

Symbols (SI units; notation of docs/method.md)
-----------------------------------------------------
r        relative position, own minus target, m, shape (3,) or (N, 3)
v        relative velocity, own minus target, m/s
s        semi-axes (a, b, c) of the target's ellipsoid, aligned with x, y, z, m
M        diag(1 / s**2), 1/m**2
tau      time along the straight relative line r + v * tau, s
A        v^T M v                 1/s**2
B        v^T M r                 1/s
C        r^T M r - 1             dimensionless, < 0 inside, 0 on the surface
D        B**2 - A*C              discriminant of A tau^2 + 2 B tau + C = 0, 1/s**2
t_entry  smaller root of eq. 6: the line enters the ellipsoid, s
t_exit   larger root: the line leaves it, s

Conventions
-----------
- `upcoming` is the paper's B <= 0 (closing on the target in the scaled metric).
- A *conflict* is a crossing of the interior in the future: D > 0 and t_exit > 0, with
  t_entry <= look_ahead_s. Tangency (D == 0) touches the surface only and is not a conflict,
  which is what makes a grazing direction conflict-free. D is the difference of two
  nearly equal products near tangency, so |D| <= 8 eps (B**2 + |A C|) (eps the float64
  machine epsilon: rounding level) counts as D == 0. Already inside (C < 0) is a
  conflict with t_entry <= 0.
- t_entry/t_exit are nan when the line does not meet the ellipsoid (D < 0, or A == 0 while
  outside); both equal -B/A at tangency; zero relative velocity inside gives
  (-inf, +inf). Past crossings (t_exit <= 0) keep their times but are not conflicts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from guidance._checks import as_positive_scalar, as_rows, as_semi_axes, as_vector
from guidance.orientation import to_body

__all__ = ["ConflictArrays", "ConflictData", "conflict", "conflict_fields", "conflicts"]

DISCRIMINANT_ROUNDING = 8.0 * float(np.finfo(float).eps)
_FEW = 8  # up to this many targets, `conflicts_arrays` computes in plain floats


@dataclass(frozen=True)
class ConflictData:
    """Eq. 6 for one target: coefficients, classification and crossing times.

    Attributes
    ----------
    A, B, C : float
        Coefficients of A tau^2 + 2 B tau + C = 0 (units 1/s^2, 1/s, 1).
    discriminant : float
        B^2 - A C, 1/s^2; >= 0 when the straight line meets the ellipsoid.
    upcoming : bool
        B <= 0: closing on the target.
    inside : bool
        C < 0: the own UAV is inside the protected region now.
    conflict : bool
        The line crosses the interior at some tau in (0, inf) and enters no later than
        the look-ahead.
    t_entry, t_exit : float
        Roots of eq. 6 in s (nan when there is no crossing).
    t_closest : float
        -B/A, s: time of the closest approach in the scaled metric (nan when A == 0).
    """

    A: float
    B: float
    C: float
    discriminant: float
    upcoming: bool
    inside: bool
    conflict: bool
    t_entry: float
    t_exit: float
    t_closest: float


@dataclass(frozen=True)
class ConflictArrays:
    """`ConflictData` for N targets at once: every field is an (N,) array."""

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    discriminant: np.ndarray
    upcoming: np.ndarray
    inside: np.ndarray
    conflict: np.ndarray
    t_entry: np.ndarray
    t_exit: np.ndarray
    t_closest: np.ndarray

    def __len__(self) -> int:
        return int(self.A.shape[0])


def _roots_scalar(A: float, B: float, C: float, D: float) -> tuple[float, float]:
    if A == 0.0:
        return (-math.inf, math.inf) if C < 0.0 else (math.nan, math.nan)
    if D < 0.0:
        return math.nan, math.nan
    q = -(B + math.copysign(math.sqrt(D), B))
    if q == 0.0:  # B == 0 and D == 0, hence C == 0: touching at tau = 0
        return 0.0, 0.0
    t1, t2 = q / A, C / q
    return (t1, t2) if t1 <= t2 else (t2, t1)


def conflict(r, v, semi_axes, *, look_ahead_s: float = math.inf, rotation=None) -> ConflictData:
    """Conflict test of eq. 6 for one target.

    Parameters
    ----------
    r : array_like, shape (3,)
        Relative position own minus target, m.
    v : array_like, shape (3,)
        Relative velocity own minus target, m/s.
    semi_axes : array_like, shape (3,)
        Semi-axes of the target's ellipsoid along x, y, z, m (> 0).
    look_ahead_s : float, optional
        A conflict counts only when it starts no later than this, s (default: inf).
    rotation : array_like, shape (3, 3), optional
        The region's orientation (guidance.orientation): columns its own axes in world
        coordinates; the test runs on ``R^T r, R^T v``. None: aligned with x, y, z.

    Returns
    -------
    ConflictData
    """
    r = as_vector(r, "r")
    v = as_vector(v, "v")
    if rotation is not None:
        rot = np.asarray(rotation, dtype=float).reshape(3, 3)
        r, v = to_body(rot, r), to_body(rot, v)
    s = as_semi_axes(semi_axes)
    look = as_positive_scalar(look_ahead_s, "look_ahead_s", allow_inf=True)
    return ConflictData(*conflict_fields(r.tolist(), v.tolist(), (1.0 / (s * s)).tolist(), look))


def conflict_fields(r: list[float], v: list[float], m: list[float], look: float) -> tuple:
    """The fields of `ConflictData` for one target in plain floats; m is 1/s**2.

    The same operations as `conflicts_arrays`, so the same bits."""
    rx, ry, rz = r
    vx, vy, vz = v
    ia, ib, ic = m
    A = vx * vx * ia + vy * vy * ib + vz * vz * ic
    B = vx * rx * ia + vy * ry * ib + vz * rz * ic
    C = rx * rx * ia + ry * ry * ib + rz * rz * ic - 1.0
    D = B * B - A * C
    Dz = 0.0 if abs(D) <= DISCRIMINANT_ROUNDING * (B * B + abs(A * C)) else D
    t1, t2 = _roots_scalar(A, B, C, Dz)
    crossing = (A > 0.0 and Dz > 0.0) or (A == 0.0 and C < 0.0)
    hit = bool(crossing and t2 > 0.0 and t1 <= look)
    t_closest = -B / A if A > 0.0 else math.nan
    return A, B, C, D, B <= 0.0, C < 0.0, hit, t1, t2, t_closest


def conflicts(r, v, semi_axes, *, look_ahead_s: float = math.inf, rotations=None) -> ConflictArrays:
    """Vectorised `conflict` for N targets.

    Parameters
    ----------
    r, v : array_like, shape (N, 3)
        Relative positions (m) and velocities (m/s), own minus target; N may be 0.
    semi_axes : array_like, shape (N, 3) or (3,)
        Semi-axes per target, or one set shared by all, m (> 0).
    look_ahead_s : float, optional
        A conflict counts only when it starts no later than this, s.
    rotations : array_like, shape (N, 3, 3) or (3, 3), optional
        Each region's orientation (see `conflict`); None: aligned with x, y, z.

    Returns
    -------
    ConflictArrays
        Fields as in `ConflictData`, each an (N,) array.
    """
    r = as_rows(r, "r")
    v = as_rows(v, "v", r.shape[0])
    if rotations is not None:
        rot = np.asarray(rotations, dtype=float)
        if rot.shape not in ((3, 3), (r.shape[0], 3, 3)):
            raise ValueError(f"rotations must have shape (N, 3, 3) or (3, 3), got {rot.shape}")
        r, v = to_body(rot, r), to_body(rot, v)
    s = np.asarray(semi_axes, dtype=float)
    s = as_semi_axes(s, shape=(3,) if s.shape == (3,) else r.shape)
    look = as_positive_scalar(look_ahead_s, "look_ahead_s", allow_inf=True)
    with np.errstate(all="ignore"):  # A == 0 or tiny, D < 0: handled in conflicts_arrays
        return conflicts_arrays(r, v, 1.0 / (s * s), look)


def conflicts_arrays(r: np.ndarray, v: np.ndarray, m: np.ndarray, look: float) -> ConflictArrays:
    """`conflicts` on checked arrays; `m` is 1/s**2, (N, 3) or (3,).

    Every quantity is formed with the same floating-point operations, in the same order,
    as in `conflict` (products column by column, summed left to right, rather than with a
    dot product, whose summation order is the library's choice), so both give
    bit-identical results. The caller ignores floating-point warnings (np.errstate): the
    special values of A == 0 and D < 0 are replaced below.

    A few targets go through `conflict_fields` in plain floats (the same operations, a fraction of
    the numpy calls' overhead); many at once through numpy.
    """
    if 0 < r.shape[0] <= _FEW:
        ml = m.tolist()
        ms = [ml] * r.shape[0] if m.ndim == 1 else ml
        rows = zip(
            *map(conflict_fields, r.tolist(), v.tolist(), ms, [look] * r.shape[0]), strict=True
        )
        return ConflictArrays(*(np.array(col) for col in rows))
    vm = v * v * m  # (vx * vx) * ia, ... as in `conflict`
    rm = v * r * m
    cm = r * r * m
    A = vm[:, 0] + vm[:, 1] + vm[:, 2]
    B = rm[:, 0] + rm[:, 1] + rm[:, 2]
    C = cm[:, 0] + cm[:, 1] + cm[:, 2] - 1.0
    BB = B * B
    AC = A * C
    D = BB - AC
    Dz = np.where(np.abs(D) <= DISCRIMINANT_ROUNDING * (BB + np.abs(AC)), 0.0, D)
    q = -(B + np.copysign(np.sqrt(Dz), B))
    t1 = q / A
    t2 = C / q
    t_closest = -B / A
    # No real root (D < 0): the NaN of `_roots_scalar`; sqrt's NaN carries a sign bit,
    # which would make the bytes of "none" depend on which path computed it.
    lo = np.minimum(t1, t2)
    lo = np.where(np.isnan(lo), np.nan, lo)
    hi = np.maximum(t1, t2)
    hi = np.where(np.isnan(hi), np.nan, hi)
    moving = A > 0.0
    if moving.all() and q.all():  # the usual case: no special values
        hit = (Dz > 0.0) & (hi > 0.0) & (lo <= look)
        return ConflictArrays(A, B, C, D, B <= 0.0, C < 0.0, hit, lo, hi, t_closest)
    # the special cases of `_roots_scalar`: touching at tau = 0 (q == 0), and no relative
    # motion (A == 0): inside for ever, or never meeting the ellipsoid
    still_inside = ~moving & (C < 0.0)
    touch0 = moving & (q == 0.0)
    lo = np.where(touch0, 0.0, np.where(moving, lo, np.where(still_inside, -np.inf, np.nan)))
    hi = np.where(touch0, 0.0, np.where(moving, hi, np.where(still_inside, np.inf, np.nan)))
    t_closest = np.where(moving, t_closest, np.nan)
    crossing = (moving & (Dz > 0.0)) | still_inside
    hit = crossing & (hi > 0.0) & (lo <= look)
    return ConflictArrays(A, B, C, D, B <= 0.0, C < 0.0, hit, lo, hi, t_closest)
