"""Signed Euclidean distance from points to an ellipsoid surface (miss distance).

Symbols (SI units; notation of docs/method.md)
-----------------------------------------------------
p        point (own UAV position), m, shape (..., 3)
c        ellipsoid centre (target position), m
s        semi-axes (a, b, c) along x, y, z, m; sorted per point as e0 >= e1 >= e2
y        |p - c| with the axes so sorted (first octant by symmetry), m
z        y / e, the point in unit-sphere coordinates
rho      (e / e2)**2, >= 1
t        Lagrange multiplier of the closest-point problem, scaled: x = rho*y / (t + rho)
G(t)     sum((rho*z / (t + rho))**2) - 1, decreasing on t > -1; its root gives x
d        signed distance |x - y|, negative inside

Method
------
D. Eberly, "Distance from a Point to an Ellipse, an Ellipsoid, or a Hyperellipsoid"
(Geometric Tools, 2013-2020): reflect to the first octant, sort the axes, find the root
of G on (-1, inf) inside the bracket [max(rho*(z - 1)), |rho*z| - 1] (or [.., 0] inside),
and treat the case where no root exists there (a point inside, on the plane of the
smallest axis, the closest point off that plane) by t = -1. Eberly bisects; here a
Newton step on 1/sqrt(G + 1) - 1 (exact in one step when one term dominates) is
safeguarded by that bracket (bisected, geometrically when it is positive), which
converges in a handful of iterations, vectorised over points. The distance is formed as
|t| * |y / (t + rho)|, so it keeps its relative accuracy close to the surface, for nearly
spherical and very flat ellipsoids and for points on an axis.

Two refinements for points close to the plane of the smallest axis. When the root lies
in (-1, -1/2] (G(-1/2) <= 0, an inside point) the unknown is tau = t + 1 instead of t,
so that t + 1, the denominator of the smallest axis, keeps its relative precision however
close to -1 the root is (in t its spacing of 1e-16 would misplace the closest point). A
coordinate below 1e-150 semi-axes is set to zero: the answer is then Eberly's limit
case, off by a negligible amount, and G's squares do not underflow.
"""

from __future__ import annotations

import math

import numpy as np

from guidance._checks import as_points, vecdot
from guidance.orientation import to_body, to_world

__all__ = ["MISS_SLACK", "closest_point", "miss_distance", "miss_near_minimum"]

_MAX_ITER = 200
_TINY = 1e-150  # coordinates below this many semi-axes count as zero (module notes)


def _prepare(p, center, semi_axes):
    p = as_points(p, "p")
    c = as_points(center, "center")
    s = as_points(semi_axes, "semi_axes")
    if not (s > 0.0).all():
        raise ValueError(f"semi_axes must be strictly positive lengths in m, got {s!r}")
    try:
        shape = np.broadcast_shapes(p.shape, c.shape, s.shape)
    except ValueError as exc:
        raise ValueError(
            f"p {p.shape}, center {c.shape} and semi_axes {s.shape} must broadcast to (..., 3)"
        ) from exc
    return np.broadcast_to(p, shape), np.broadcast_to(c, shape), np.broadcast_to(s, shape)


def _solve(y: np.ndarray, e: np.ndarray):
    """Closest point on axis-sorted ellipsoids (e[:, 0] >= e[:, 1] >= e[:, 2]), y >= 0.

    Returns the closest point x (K, 3) and the unsigned distance (K,).
    """
    rho = (e / e[:, 2:3]) ** 2
    rho[:, 2] = 1.0
    z = y / e
    y = np.where(z < _TINY, 0.0, y)  # (module notes: negligible coordinates)
    z = np.where(z < _TINY, 0.0, z)
    n = rho * z
    g0 = vecdot(z, z) - 1.0

    # No root on (-1, inf) when every coordinate of a smallest axis is zero and
    # G(-1) <= 0 (inside only): the closest point is at t = -1, off that plane.
    flat = rho > 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        term = np.where(flat, (n / (rho - 1.0)) ** 2, np.where(z > 0.0, np.inf, 0.0))
    gm1 = term.sum(axis=1) - 1.0
    degenerate = gm1 <= 0.0
    on_surface = (g0 == 0.0) & ~degenerate
    done = degenerate | on_surface

    # the unknown tau = t + shift, shift = 1 when the root lies in (-1, -1/2] (G(-1/2) <= 0)
    wh = n / (rho - 0.5)
    near = vecdot(wh, wh) <= 1.0
    shift = np.where(near, 1.0, 0.0)
    rs = rho - shift[:, None]
    lo = np.maximum(np.where(near, 0.0, -0.5), np.max(n - rs, axis=1))
    hi = np.where(near, 0.5, np.where(g0 < 0.0, 0.0, np.sqrt(vecdot(n, n)) - 1.0))
    tau = np.where(done, 0.0, 0.5 * (lo + hi))
    with np.errstate(divide="ignore", invalid="ignore"):
        for _ in range(_MAX_ITER):
            if done.all():
                break
            den = tau[:, None] + rs
            w = n / den
            g1 = vecdot(w, w)  # G + 1
            dg = vecdot(w * w, 1.0 / den)  # -G'/2
            pos = g1 > 1.0
            lo = np.where(pos, tau, lo)
            hi = np.where(pos, hi, tau)
            # Newton on H = g1**-0.5 - 1 (increasing, root of G), H' = g1**-1.5 * dg
            step = (np.sqrt(g1) - 1.0) * g1 / dg
            conv = (np.abs(step) <= 4e-16 * np.abs(tau)) | (g1 == 1.0)
            tn = tau + step
            out = ~((tn > lo) & (tn < hi))  # also catches nan
            tn = np.where(out, np.where(lo > 0.0, np.sqrt(lo * hi), 0.5 * (lo + hi)), tn)
            conv |= out & ((tn <= lo) | (tn >= hi))  # bracket down to adjacent floats
            tau = np.where(done | conv, tau, tn)
            done = done | conv
        den = tau[:, None] + rs
        x = rho * y / den
        dist = np.abs(tau - shift) * np.sqrt(vecdot(y / den, y / den))
        if degenerate.any():
            xd = np.where(flat, rho * y / (rho - 1.0), 0.0)
            xd[:, 2] = e[:, 2] * np.sqrt(np.maximum(0.0, -gm1))
            x = np.where(degenerate[:, None], xd, x)
            dist = np.where(degenerate, np.sqrt(vecdot(xd - y, xd - y)), dist)
    x = np.where(on_surface[:, None], y, x)
    dist = np.where(on_surface, 0.0, dist)
    return x, dist


def _solve_one(y: list[float], e: list[float]) -> tuple[list[float], float]:
    """`_solve` for one point in plain floats (about 20x faster than numpy for one)."""
    e0, e1, e2 = e
    r0, r1 = (e0 / e2) ** 2, (e1 / e2) ** 2
    rho = (r0, r1, 1.0)
    z = [yi / ei for yi, ei in zip(y, e, strict=True)]
    y = [0.0 if zi < _TINY else yi for yi, zi in zip(y, z, strict=True)]
    z = [0.0 if zi < _TINY else zi for zi in z]
    n = (r0 * z[0], r1 * z[1], z[2])
    g0 = z[0] * z[0] + z[1] * z[1] + z[2] * z[2] - 1.0
    gm1 = -1.0
    for ni, ri, zi in zip(n, rho, z, strict=True):
        if ri > 1.0:
            gm1 += (ni / (ri - 1.0)) ** 2
        elif zi > 0.0:
            gm1 = math.inf
    if gm1 <= 0.0:
        x = [ri * yi / (ri - 1.0) if ri > 1.0 else 0.0 for yi, ri in zip(y, rho, strict=True)]
        x[2] = e2 * math.sqrt(max(0.0, -gm1))
        return x, math.dist(x, y)
    if g0 == 0.0:
        return list(y), 0.0
    near = sum((ni / (ri - 0.5)) ** 2 for ni, ri in zip(n, rho, strict=True)) <= 1.0
    shift = 1.0 if near else 0.0
    s0, s1, s2 = (ri - shift for ri in rho)
    lo = max(0.0 if near else -0.5, n[0] - s0, n[1] - s1, n[2] - s2)
    hi = 0.5 if near else (0.0 if g0 < 0.0 else math.sqrt(n[0] ** 2 + n[1] ** 2 + n[2] ** 2) - 1.0)
    tau = 0.5 * (lo + hi)
    for _ in range(_MAX_ITER):
        d0, d1, d2 = tau + s0, tau + s1, tau + s2
        w0, w1, w2 = n[0] / d0, n[1] / d1, n[2] / d2
        g1 = w0 * w0 + w1 * w1 + w2 * w2
        if g1 == 1.0:
            break
        dg = w0 * w0 / d0 + w1 * w1 / d1 + w2 * w2 / d2
        if g1 > 1.0:
            lo = tau
        else:
            hi = tau
        step = (math.sqrt(g1) - 1.0) * g1 / dg
        if abs(step) <= 4e-16 * abs(tau):
            break
        tn = tau + step
        if not lo < tn < hi:
            tn = math.sqrt(lo * hi) if lo > 0.0 else 0.5 * (lo + hi)
            if tn <= lo or tn >= hi:
                break
        tau = tn
    d = [yi / (tau + si) for yi, si in zip(y, (s0, s1, s2), strict=True)]
    x = [ri * di for ri, di in zip(rho, d, strict=True)]
    return x, abs(tau - shift) * math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])


def _closest_one(p: np.ndarray, c: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, float]:
    rel = (p - c).tolist()
    axes = s.tolist()
    order = sorted(range(3), key=lambda i: -axes[i])
    y = [abs(rel[i]) for i in order]
    x_sorted, dist = _solve_one(y, [axes[i] for i in order])
    x = [0.0, 0.0, 0.0]
    for k, i in enumerate(order):
        x[i] = math.copysign(x_sorted[k], rel[i]) if rel[i] != 0.0 else x_sorted[k]
    inside = sum((ri / si) ** 2 for ri, si in zip(rel, axes, strict=True)) < 1.0
    return np.array(x) + c, (-dist if inside else dist)


def closest_point(p, center, semi_axes, rotation=None) -> tuple[np.ndarray, np.ndarray]:
    """Nearest point of the ellipsoid surface and the signed distance to it.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Points, m.
    center : array_like, shape (..., 3)
        Ellipsoid centres, m (broadcast against `p`).
    semi_axes : array_like, shape (..., 3)
        Semi-axes along x, y, z, m (> 0, broadcast against `p`).
    rotation : array_like, shape (..., 3, 3), optional
        Each ellipsoid's orientation (guidance.orientation: its semi-axes lie along the
        columns), broadcast against `p`; solved in the ellipsoid's own axes. None: the
        semi-axes lie along x, y, z.

    Returns
    -------
    x : ndarray, shape (..., 3)
        The nearest surface points, m.
    d : ndarray or float, shape (...)
        Signed distance |p - x|, negative inside, m.
    """
    if rotation is not None:
        p, c, s = _prepare(p, center, semi_axes)
        rot = np.asarray(rotation, dtype=float)
        xb, d = closest_point(to_body(rot, p - c), np.zeros(3), s)
        return to_world(rot, xb) + c, d
    p, c, s = _prepare(p, center, semi_axes)
    shape = p.shape[:-1]
    if shape == ():
        return _closest_one(p, c, s)
    rel = (p - c).reshape(-1, 3)
    s = s.reshape(-1, 3)
    order = np.argsort(-s, axis=1, kind="stable")
    e = np.take_along_axis(s, order, axis=1)
    y = np.take_along_axis(np.abs(rel), order, axis=1)
    x_sorted, dist = _solve(y, e)
    x = np.empty_like(x_sorted)
    np.put_along_axis(x, order, x_sorted, axis=1)
    x = np.copysign(x, np.where(rel == 0.0, 1.0, rel))
    inside = vecdot(rel / s, rel / s) < 1.0
    d = np.where(inside, -dist, dist)
    x = (x + c.reshape(-1, 3)).reshape((*shape, 3))
    d = d.reshape(shape)
    return x, (float(d) if d.ndim == 0 else d)


def miss_distance(p, center, semi_axes, rotation=None):
    """Signed Euclidean distance from points to an ellipsoid surface, negative inside.

    Parameters
    ----------
    p : array_like, shape (..., 3)
        Points (own UAV positions), m.
    center : array_like, shape (..., 3)
        Ellipsoid centres (target positions), m, broadcast against `p`.
    semi_axes : array_like, shape (..., 3)
        Semi-axes along x, y, z, m (> 0), broadcast against `p`.
    rotation : array_like, shape (..., 3, 3), optional
        Each ellipsoid's orientation, as in `closest_point`.

    Returns
    -------
    float or ndarray, shape (...)
        The distance in m: a float for one point, an array otherwise. Accurate to about
        1e-12 relative (plus rounding of the inputs); see the module notes.
    """
    return closest_point(p, center, semi_axes, rotation)[1]


#: `miss_near_minimum`: a sample is solved unless its lower bound exceeds the smallest
#: distance found by this fraction of (1 m + that distance), far above the rounding of
#: either (about 1e-12 relative, `_solve`)
MISS_SLACK = 1e-6


def miss_near_minimum(own_pos, target_pos, semi_axes, rotations=None) -> np.ndarray:
    """``(K,)`` the signed miss distances to one target's region where they could be the
    smallest, +inf elsewhere: all that the minimum and its first sample need, for two
    calls of the solver instead of one per batch of samples.

    ``own_pos``, ``target_pos`` (K, 3), m; ``semi_axes`` (3,), m; ``rotations`` (K, 3, 3),
    one (3, 3) for every sample, or None (aligned). The distance to the region's centre
    less its largest semi-axis is a lower bound of the signed distance, inside the region
    and out. The sample with the smallest bound is solved first; every sample whose bound
    is not above that distance (plus `MISS_SLACK`) is then solved with `miss_distance`,
    which treats each point on its own, so those distances are the full series' to the
    bit.
    """
    own_pos = np.asarray(own_pos, float)
    target_pos = np.asarray(target_pos, float)
    out = np.full(len(own_pos), np.inf)
    if not len(out):
        return out
    shared = rotations is not None and np.ndim(rotations) == 2  # one for every sample
    lower = np.linalg.norm(own_pos - target_pos, axis=1) - float(np.max(semi_axes))
    j = int(np.argmin(lower))
    rot_j = None if rotations is None else rotations if shared else rotations[j]
    first = float(miss_distance(own_pos[j], target_pos[j], semi_axes, rot_j))
    keep = np.flatnonzero(lower <= first + MISS_SLACK * (1.0 + abs(first)))
    rot = None if rotations is None else rotations if shared else rotations[keep]
    d = miss_distance(own_pos[keep], target_pos[keep], semi_axes, rot)
    out[keep] = np.asarray(d, float).reshape(-1)
    return out
