"""Exact-mode resolution inside the flight-path envelope |gamma| <= gamma_max.

Symbols (SI units; as in guidance.resolution)
---------------------------------------------
u            own unit direction, u = (cos g cos psi, cos g sin psi, sin g)
g, psi       flight-path angle and heading of u, rad
g_max        largest flight-path angle the own UAV can hold (its pitch limit), rad
n            nominal unit direction; f(u) = u . n is the objective
V            own speed, m/s; r = p_own - p_t, v_t the target velocities, s the semi-axes
             times the margin (N, 3)
band         the directions with |g| <= g_max; its edges are the circles g = +-g_max

Why
---
`guidance.resolve` in exact mode optimises over every direction of the sphere. A UAV
whose pitch command is limited to g_max cannot fly a direction steeper than that: the
tracker saturates, the UAV flies the edge of the band instead, and that edge direction
may still lead into a protected region. Measured on scenarios/two_targets.yaml with both
targets first reported at 40 s: the unconstrained optimum asked for g = -46.5 deg with a
45 deg pitch limit, the UAV held -45 deg and entered target 1's region by 124 m.

Rule
----
When the unconstrained answer lies inside the band it is the answer. Otherwise the best
direction inside the band that clears every considered target's whole velocity obstacle
lies on the boundary of the feasible part of the band: on an edge circle, on an obstacle
boundary curve Gamma_k (guidance.cones.Curves), or where two of these meet. Candidates:

- the nominal direction clipped to the band (the optimum of f on its edge circle);
- ``N_EDGE`` headings on each edge circle, and on each curve Gamma_k ``N_CURVE`` samples
  of its parameter phi, kept where they lie in the band and outside every other cone;
- wherever that test changes between neighbouring samples of a circle or a curve, the
  boundary point found by bisection (``_BISECT`` halvings, far below rounding): the
  exact meeting points of circles and curves and of two curves.

Every candidate is checked against every considered cone; the best wins (ties go to the
one closest to ``current``). The answer is exact at meeting points and within the
sampling of f's smooth maxima along a curve elsewhere (about 1e-5 in u . n at 1024
samples). If no band direction clears every whole cone, the look-ahead conflicts alone
are tested over the same candidates; if none clears those either, the status is
"infeasible" and the candidate whose first predicted entry is latest is returned.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np

from guidance.cones import Curves, circle, cone_function, make_cones
from guidance.resolution import (
    FEASIBILITY_TOL,
    INFLATE,
    Decision,
    angle_between,
    conflicts_many,
    first_entry,
    pick_closest,
)

__all__ = ["N_CURVE", "N_EDGE", "constrain_flight_path", "flight_path_angle"]

N_EDGE = 720  # headings sampled on each edge circle
N_CURVE = 1024  # samples of phi on each boundary curve
_BISECT = 32  # halvings of a sample interval: to about 2e-12 rad


def flight_path_angle(u) -> float:
    """Flight-path angle of a direction, rad."""
    x, y, z = u.tolist() if isinstance(u, np.ndarray) else (float(c) for c in u)
    return math.atan2(z, math.hypot(x, y))


def _edge(g: float, psi: np.ndarray) -> np.ndarray:
    c = math.cos(g)
    return np.stack([c * np.cos(psi), c * np.sin(psi), np.full_like(psi, math.sin(g))], axis=-1)


def _refine(lo: np.ndarray, hi: np.ndarray, good, point) -> np.ndarray:
    """Bisect parameter intervals [lo, hi] (good at lo, not at hi); points at the good end."""
    for _ in range(_BISECT):
        mid = 0.5 * (lo + hi)
        gm = good(mid)
        lo = np.where(gm, mid, lo)
        hi = np.where(gm, hi, mid)
    return point(lo)


def _flips(ok: np.ndarray, t: np.ndarray, step: float):
    """Cyclic neighbour pairs whose test differs: (good-end, bad-end) parameters, index."""
    nxt = np.roll(np.arange(t.size), -1)
    i = np.flatnonzero(ok != ok[nxt])
    a = t[i]
    good_first = ok[i]
    return np.where(good_first, a, a + step), np.where(good_first, a + step, a), i


def constrain_flight_path(
    decision: Decision,
    p_own,
    speed: float,
    nominal,
    p_targets,
    v_targets,
    semi_axes,
    *,
    max_flight_path_rad: float,
    look_ahead_s: float = math.inf,
    margin: float = 1.0,
    current=None,
    rotations=None,
) -> Decision:
    """Return ``decision`` if it is inside the band, else the best band direction.

    Arguments as for `guidance.resolve` (exact mode, ``rotations`` the regions'
    orientations) plus ``max_flight_path_rad`` (0 < g_max <= pi/2). Only the targets in
    ``decision.considered`` shape the answer, as in the exact mode. The band is the
    world's (flight-path angle about the ENU horizontal), whatever the regions' axes.
    """
    g_max = float(max_flight_path_rad)
    if not (0.0 < g_max <= 0.5 * math.pi):
        raise ValueError(f"max_flight_path_rad must be in (0, pi/2], got {max_flight_path_rad!r}")
    if decision.status == "clear" or decision.inside or g_max >= 0.5 * math.pi:
        return decision
    if abs(flight_path_angle(decision.direction)) <= g_max + 1e-12:
        return decision  # the usual case: the answer is inside the band

    n = np.asarray(nominal, float)
    n = n / math.sqrt(float(n @ n))
    cur = n if current is None else np.asarray(current, float) / np.linalg.norm(current)
    V = float(speed)
    idx = np.asarray(decision.considered, int)
    P = np.asarray(p_targets, float).reshape(-1, 3)
    S_all = np.broadcast_to(np.asarray(semi_axes, float) * margin, P.shape)
    r = np.asarray(p_own, float) - P[idx]
    VT = np.asarray(v_targets, float).reshape(-1, 3)[idx]
    S = S_all[idx] * (1.0 + INFLATE)
    K = idx.size
    rot = None
    if rotations is not None:
        rot = np.broadcast_to(np.asarray(rotations, float), (P.shape[0], 3, 3))[idx]
    cones = make_cones(r, S, VT, rot)
    zmax = math.sin(g_max)

    def clear_of(U: np.ndarray, skip: np.ndarray | None = None) -> np.ndarray:
        kap = cone_function(cones, V * U)  # (..., K)
        if skip is not None:  # a curve's own cone: on it by construction
            kap = np.where(np.arange(K) == skip[..., None], -np.inf, kap)
        return (kap <= FEASIBILITY_TOL).all(axis=-1)

    pool = [
        _edge(min(max(flight_path_angle(n), -g_max), g_max), np.array([math.atan2(n[1], n[0])]))
    ]
    # edge circles
    step = 2.0 * math.pi / N_EDGE
    psi = np.arange(N_EDGE) * step
    for g in (g_max, -g_max):
        E = _edge(g, psi)
        ok = clear_of(E)
        pool.append(E[ok])
        lo, hi, _ = _flips(ok, psi, step)
        if lo.size:
            pool.append(
                _refine(lo, hi, lambda t, g=g: clear_of(_edge(g, t)), lambda t, g=g: _edge(g, t))
            )
    # boundary curves, inside the band and outside the other cones
    if K:
        curves = Curves(cones, V)
        phi, _, _ = circle(N_CURVE)
        cstep = 2.0 * math.pi / N_CURVE
        u, valid = curves.sample(N_CURVE)  # (K, B, M, 3), (K, B, M)
        own = np.broadcast_to(np.arange(K)[:, None, None], valid.shape)
        ok = valid & (np.abs(u[..., 2]) <= zmax) & clear_of(u, own)  # (K, B, M)
        pool.append(u[ok])
        # all curves' flips refined together: one bisection over every (k, branch) pair
        nxt = np.roll(np.arange(N_CURVE), -1)
        kk, bb, ii = np.nonzero(ok != ok[:, :, nxt])
        if kk.size:
            first = ok[kk, bb, ii]
            a0 = phi[ii]
            lo = np.where(first, a0, a0 + cstep)
            hi = np.where(first, a0 + cstep, a0)

            def good(t):
                uu, vv = curves.at(kk, bb, t)
                return vv & (np.abs(uu[:, 2]) <= zmax) & clear_of(uu, kk)

            pool.append(_refine(lo, hi, good, lambda t: curves.at(kk, bb, t)[0]))
    U = np.concatenate(pool)
    U = U[np.abs(U[:, 2]) <= zmax + 1e-12]
    f = U @ n

    ok = clear_of(U)
    if ok.any():
        sel = np.flatnonzero(ok)
        i = sel[pick_closest(U[sel], n, cur)]
        return _decided(decision, U[i], n, g_max, True, "clears every considered cone")
    clear = ~conflicts_many(U, V, r, VT, 1.0 / (S * S), look_ahead_s, rot).any(axis=1)
    if clear.any():
        sel = np.flatnonzero(clear)
        i = sel[pick_closest(U[sel], n, cur)]
        return _decided(decision, U[i], n, g_max, True, "clears the look-ahead only")
    first = first_entry(U, V, r, VT, 1.0 / (S * S), rot)
    i = int(np.argmax(first + 1e-9 * f))
    return replace(
        _decided(decision, U[i], n, g_max, False, "no band direction clears the look-ahead"),
        status="infeasible",
    )


def _decided(dec: Decision, u: np.ndarray, n: np.ndarray, g_max: float, clears: bool, why: str):
    u = u / math.sqrt(float(u @ u))
    return replace(
        dec,
        direction=u,
        status="avoiding",
        clears=clears,
        active=(),
        turn_rad=angle_between(n, u),
        reason=f"flight-path limit {math.degrees(g_max):.1f} deg: {why}",
    )
