"""Multi-target conflict resolution at constant own speed (paper section 4, and exact).

Symbols (SI units; notation of docs/method.md and guidance.cones)
------------------------------------------------------------------------
p_own        own position, m, (3,)
V            own speed, m/s
n            nominal unit direction (where the own UAV wants to fly)
u            own unit direction; the own velocity is V u
p_t, v_t     target positions (m) and velocities (m/s), (N, 3)
s            semi-axes times the margin factor, m, (N, 3)
r            p_own - p_t, m
T            look-ahead horizon, s
VO_k         velocity obstacle of target k: v_t[k] + (forward collision cone of k)
kappa_k(u)   cone function of V u - v_t[k] (guidance.cones): > 0 conflict, 0 grazing
Gamma_k      the curve of own directions u with V u on the boundary of VO_k, sampled at
             phi (guidance.cones.curve_points); one closed loop for a target slower than
             the own UAV, up to two branches for a faster one
f(u)         u . n, the objective (closeness to the nominal direction)

Modes
-----
"exact": among all own directions at speed V, the one closest to n (largest u . n) whose
velocity lies outside every considered target's velocity obstacle. The feasible set is
the sphere minus the obstacles; when n is infeasible the optimum lies on its boundary,
either inside an arc of one curve Gamma_k (a local maximum of f along Gamma_k) or at a
vertex where two curves meet. Candidates of both kinds are found on every curve (f' and
kappa_j sampled along it, sign changes refined by Illinois steps), and every candidate is
verified against all considered targets; the best verified one wins (ties within 1e-9
go to the one closest to `current`). A target is considered when it could be reached
within the look-ahead in some direction (|r| - max(s) <= (V + |v_t|) T); for a
considered target its whole cone is avoided, so a direction does not clear a target
merely because the entry lies just beyond the horizon (it would come back as a conflict
a few steps later). If no direction clears all whole cones, candidates are checked
against the conflicts within the look-ahead only; if none clears those either, the
status is "infeasible" and the direction is the candidate whose first predicted entry is
latest.

"paper": section 4. Conflicts along the nominal direction are ordered by predicted entry
time and the first two are taken; from the current direction u, each one's own-speed
grazing direction closest to u is found (guidance.grazing) and u <- normalise(g1 + g2)
(one target: u <- g1). The paper iterates this "with very short time terms" while flying;
here one call does `iterations` steps from `current` (the caller feeds the returned
direction back). When the two deflections g_i - (g_i . u) u are antiparallel, so that
the sum stays on the line and u still conflicts with both, the direction is tilted out
of their plane by the larger deflection angle, to a side drawn from
numpy.random.default_rng(seed): deterministic for a given seed.

Inside a margin surface but outside the true region (0 < C_true, C < 0), in either mode:
the regions the own UAV is in are shrunk to pass just outside it, the decision is taken
against them, and its direction is blended towards the shortest way out with a weight
that grows from 0 on the margin surface to 1 on the true surface, status "recovering":
a millimetre inside the margin gives (almost) the grazing answer, not a full deflection.
Inside a true region: the direction is the shortest way out of the deepest margined
one (towards its nearest surface point), status "infeasible".
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from guidance._checks import (
    as_direction,
    as_positive_scalar,
    as_rows,
    as_semi_axes,
    as_vector,
    vecdot,
)
from guidance.compiled import exact_kernel
from guidance.cones import (
    Cones,
    Curves,
    circle,
    cone_function,
    cone_function_of,
    make_cones,
    neighbours,
)
from guidance.decision import (
    FEASIBILITY_TOL,
    INFLATE,
    TIE,
    Decision,
    angle_between,
)
from guidance.detection import conflict_fields, conflicts_arrays
from guidance.distance import closest_point
from guidance.grazing import global_grazing_one, speed_grazing_maxima
from guidance.orientation import to_body, to_world
from guidance.single import (
    CLEAR_REASON,
    ROUNDING,
    boundary_reason,
    compiled_plain,
    compiled_resolve,
    exact_one,
    one_target,
    plain_arguments,
    plain_one,
    samples_for_rows,
    tie_rests_on_rounding,
)

__all__ = [
    "FAST_PATHS",
    "FEASIBILITY_TOL",
    "INFLATE",
    "Decision",
    "angle_between",
    "clear_test",
    "resolve",
    "tie_rests_on_rounding",
]

_ILLINOIS_STEPS = 4
_ACTIVE = 1e-6  # a cone whose |kappa| is at most this at the answer is active there
_SLACK = 1e-12  # u . n this close to the best maximum of all curves counts as the best
_CURVATURE = 0.25  # a cell's u . n may exceed its ends by this times their 2nd difference
_ROUNDS = 1  # parabolic refinements of curve maxima (error in u . n about 1e-10)
#: Exact mode takes its cheaper paths (`guidance.single.resolve_one`: one target from
#: the arguments to the answer in plain floats; `_few_exact`: a few targets start in
#: plain floats; `guidance.single.exact_one`: one considered target, its curve's
#: maxima by `guidance.cones.one_loop_maxima`); False runs the reference numpy code
#: they are tested against (tests/guidance/test_fast_paths.py). Same answers to
#: rounding.
FAST_PATHS = True
_FEW_TARGETS = 8  # up to this many, exact mode starts in plain floats (`_few_exact`)


def _unit(x: np.ndarray) -> np.ndarray:
    return x / math.sqrt(float(x @ x))


def resolve(
    p_own,
    speed,
    nominal,
    p_targets,
    v_targets,
    semi_axes,
    *,
    mode: str = "exact",
    look_ahead_s: float = math.inf,
    margin: float = 1.0,
    current=None,
    seed: int = 0,
    iterations: int = 1,
    rotations=None,
) -> Decision:
    """Own velocity direction that avoids every target, closest to the nominal one.

    Parameters
    ----------
    p_own : array_like, shape (3,)
        Own position, m.
    speed : float
        Own speed V, m/s (> 0), held constant.
    nominal : array_like, shape (3,)
        Direction the own UAV wants to fly (towards its goal, or a fixed one); normalised
        here.
    p_targets, v_targets : array_like, shape (N, 3)
        Target positions (m) and velocities (m/s); N may be 0.
    semi_axes : array_like, shape (N, 3) or (3,)
        Semi-axes of each target's protected ellipsoid, m (> 0).
    mode : {"exact", "paper"}
        See the module notes.
    look_ahead_s : float
        Conflicts count only if they start within this horizon, s (> 0, default inf).
    margin : float
        Safety factor >= 1 applied to the semi-axes in every test here.
    current : array_like, shape (3,), optional
        Current own velocity direction: the start of the paper's iteration, and the
        tie-break of the exact mode. Default: the nominal direction.
    seed : int
        Seed of the paper mode's perturbation.
    iterations : int
        Paper mode: iterations of the vector-sum rule per call (default 1).
    rotations : array_like, shape (N, 3, 3) or (3, 3), optional
        Each region's orientation (guidance.orientation: columns its semi-axes'
        directions in world coordinates); every test of a target runs in its own axes.
        None (default): aligned with x, y, z, and the plain-float fast paths apply.

    Returns
    -------
    Decision
    """
    if mode not in ("exact", "paper"):
        raise ValueError(f"mode must be 'exact' or 'paper', got {mode!r}")
    kernel = None
    if rotations is not None:
        return _resolve_rotated(
            p_own, speed, nominal, p_targets, v_targets, semi_axes, mode, look_ahead_s,
            margin, current, seed, iterations, rotations,
        )  # fmt: skip
    if FAST_PATHS and mode == "exact" and type(iterations) is int and iterations >= 1:
        # arguments as guidance.flight passes them: no arrays on the way. One target in
        # plain floats (its curve search compiled when a kernel is installed: a clear
        # path costs less than a call into the kernel), more through the kernel
        plain = plain_arguments(
            p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin,
            current, None,
        )  # fmt: skip
        if plain is not None and plain[8] == 1:  # resolve_one
            dec = plain_one(plain)
            if dec is not None:
                return dec
        kernel = exact_kernel() if _ROUNDS == 1 else None
        if kernel is not None and plain is not None:  # compiled_resolve
            dec = compiled_plain(kernel, plain)
            if type(dec) is not bool:
                return dec
            kernel = None  # the kernel declined: the numpy code decides
    p, V, n, P, VT, S, look, fm, cur = _checked(
        p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin,
        current, iterations,
    )  # fmt: skip
    k_all = P.shape[0]
    S = S * fm
    if S.ndim == 1:
        S = np.repeat(S[None, :], k_all, axis=0)
    if kernel is not None and k_all:  # arguments of other types, checked: as lists
        # (S is margined already)
        dec = compiled_resolve(kernel, p, V, n, P, VT, S, look, 1.0, cur)
        if type(dec) is not bool:
            return dec
    if FAST_PATHS and mode == "exact" and 0 < k_all <= _FEW_TARGETS:
        dec = _few_exact(p, V, n, P, VT, S, look, cur)  # enters np.errstate where it needs
        if dec is not None:
            return dec
    # the helpers below mask the special values they create (0/0, inf - inf) themselves
    with np.errstate(all="ignore"):
        return _resolve(p, V, n, P, VT, S, mode, look, cur, seed, iterations, fm)


def clear_test(
    p_own, speed, nominal, p_targets, v_targets, semi_axes, *, look_ahead_s, margin, current
) -> tuple[list[float], float, float, list[float]] | None:
    """When `resolve` in exact mode, regions aligned, decides a "clear" answer for these
    arguments by the nominal direction's conflict test alone (`resolve_one` for one
    target, the compiled kernel for more), the test's inputs as plain floats: ``(n, V,
    look, s)``, ``n`` the unit nominal, ``s`` every target's margined semi-axes (3 N
    floats; the test takes 1 / s**2 of them); else None. The answer is then `clear_decision`
    whenever the own UAV's current direction is a unit vector `plain_arguments` accepts
    and the line meets no region within ``look`` and starts outside every one (the step
    kernel's guard, cosim.kernel.loop, tests that on the plant's outputs, and decides
    the avoiding steps of `resolve`'s fast paths from the same inputs)."""
    if not (FAST_PATHS and _ROUNDS == 1):
        return None
    args = plain_arguments(
        p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current,
        None,
    )  # fmt: skip
    if args is None:
        return None
    _, V, n, _, _, _, s, look, N = args
    if min(s) < 1e-100 or (N > 1 and exact_kernel() is None):
        return None
    return n, V, look, s


def _checked(
    p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current,
    iterations,
):  # fmt: skip
    """`resolve`'s arguments checked and as arrays: p, V, n, P, VT, S, look, margin, cur."""
    p = as_vector(p_own, "p_own")
    V = as_positive_scalar(speed, "speed")
    n = as_direction(nominal, "nominal")
    P = as_rows(p_targets, "p_targets")
    k_all = P.shape[0]
    VT = as_rows(v_targets, "v_targets", k_all)
    S = np.asarray(semi_axes, dtype=float)
    S = as_semi_axes(S, shape=(3,) if S.shape == (3,) else (k_all, 3))
    look = as_positive_scalar(look_ahead_s, "look_ahead_s", allow_inf=True)
    try:
        fm = float(margin)
    except (TypeError, ValueError):
        fm = math.nan
    if not (1.0 <= fm < math.inf):
        raise ValueError(f"margin must be a finite factor >= 1, got {margin!r}")
    cur = n if current is None else as_direction(current, "current")
    if isinstance(iterations, bool) or not isinstance(iterations, int) or iterations < 1:
        raise ValueError(f"iterations must be an integer >= 1, got {iterations!r}")
    return p, V, n, P, VT, S, look, fm, cur


def _resolve_rotated(
    p_own, speed, nominal, p_targets, v_targets, semi_axes, mode, look_ahead_s, margin,
    current, seed, iterations, rotations,
) -> Decision:  # fmt: skip
    """`resolve` with oriented regions: the same checks, then `_resolve` with ``rot``
    (the numpy paths, each target's tests in its own axes)."""
    p, V, n, P, VT, S, look, fm, cur = _checked(
        p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin,
        current, iterations,
    )  # fmt: skip
    k_all = P.shape[0]
    rot = np.asarray(rotations, dtype=float)
    if rot.shape == (3, 3):
        rot = np.broadcast_to(rot, (k_all, 3, 3))
    if rot.shape != (k_all, 3, 3) or not np.isfinite(rot).all():
        raise ValueError(f"rotations must be finite, of shape (N, 3, 3) or (3, 3), got {rot.shape}")
    if FAST_PATHS and k_all and (rot == rot[0]).all():
        # one orientation for every target (one target, usually): the whole problem in
        # the regions' axes, where the aligned code and its fast paths solve it exactly
        R = rot[0]
        dec = resolve(
            R.T @ p, V, R.T @ n, P @ R, VT @ R, S, mode=mode, look_ahead_s=look, margin=fm,
            current=R.T @ cur, seed=seed, iterations=iterations,
        )  # fmt: skip
        return dataclasses.replace(dec, direction=R @ dec.direction)
    S = np.broadcast_to(S * fm, (k_all, 3))
    with np.errstate(all="ignore"):
        return _resolve(p, V, n, P, VT, S, mode, look, cur, seed, iterations, fm, rot)


def _relative(r, v, rot):
    """r, v in each region's own axes (unchanged without orientations)."""
    return (r, v) if rot is None else (to_body(rot, r), to_body(rot, v))


def _normal(r, m, rot):
    """Outward normal direction (not normalised) of a region at relative position r."""
    return r * m if rot is None else to_world(rot, to_body(rot, r) * m)


def _resolve(p, V, n, P, VT, S, mode, look, cur, seed, iterations, margin, rot=None) -> Decision:
    r = p - P
    m = 1.0 / (S * S)
    cd = conflicts_arrays(*_relative(r, V * n - VT, rot), m, look)
    t_entry = np.where(cd.t_exit > 0.0, cd.t_entry, np.nan)
    hit = cd.conflict.nonzero()[0]
    if not hit.size:
        return Decision(n, "clear", mode, (), t_entry, reason=CLEAR_REASON)
    conflicting = tuple(hit[np.argsort(cd.t_entry[hit], kind="stable")].tolist())

    inside = (cd.C < 0.0).nonzero()[0]
    if inside.size:
        rho = np.sqrt(np.maximum(cd.C[inside] + 1.0, 0.0))  # 1 on the margin surface
        if margin <= 1.0 or float(rho.min()) * margin <= 1.0:  # inside a true region
            return _escape(p, n, P, S, inside, mode, conflicting, t_entry, r, V, VT, m, look, rot)
        return _recover(
            p, V, n, P, VT, S, mode, look, cur, seed, iterations, margin, inside, rho, rot
        )
    if mode == "paper":
        return _paper(r, V, n, VT, S, m, look, cur, seed, iterations, conflicting, t_entry, rot)
    return _exact(r, V, n, VT, S, m, look, cur, conflicting, t_entry, rot)


def _few_exact(p, V, n, P, VT, S, look, cur) -> Decision | None:
    """`_resolve` in exact mode for a few targets, all outside their margins: its steps
    up to `_exact` in plain floats (the same operations, elementwise, so the same bits:
    tests/guidance/test_fast_paths.py). None when the own UAV is inside a margin (the
    general code decides). Plain floats raise no numpy warnings: only the call of
    `_exact` needs `resolve`'s np.errstate."""
    pl, nl = p.tolist(), n.tolist()
    Pl, VTl, Sl = P.tolist(), VT.tolist(), S.tolist()
    if min(min(a) for a in Sl) < 1e-100:  # 1 / s**2 would overflow a Python float
        return None
    rl = [[pl[0] - q[0], pl[1] - q[1], pl[2] - q[2]] for q in Pl]
    vl = [[V * nl[0] - w[0], V * nl[1] - w[1], V * nl[2] - w[2]] for w in VTl]
    ml = [[1.0 / (a[0] * a[0]), 1.0 / (a[1] * a[1]), 1.0 / (a[2] * a[2])] for a in Sl]
    fields = [conflict_fields(*x, look) for x in zip(rl, vl, ml, strict=True)]
    if any(c[5] for c in fields):  # inside a margin: _recover or _escape
        return None
    # t_entry where the line leaves the region in the future, as in `_resolve`
    t_entry = np.array([c[7] if c[8] > 0.0 else math.nan for c in fields])
    hit = [i for i, c in enumerate(fields) if c[6]]
    if not hit:
        return Decision(n, "clear", "exact", (), t_entry, reason=CLEAR_REASON)
    conflicting = tuple(sorted(hit, key=lambda i: fields[i][7]))  # stable, as argsort's
    if len(Pl) == 1:  # the usual pairwise case: no arrays at all up to the answer
        dec = one_target(rl[0], V, nl, VTl[0], Sl[0], look, cur.tolist(), conflicting, t_entry)
        if dec is not None:
            return dec
    with np.errstate(all="ignore"):  # as in `resolve`
        return _exact(p - P, V, n, VT, S, 1.0 / (S * S), look, cur, conflicting, t_entry)


def _recover(p, V, n, P, VT, S, mode, look, cur, seed, iterations, margin, inside, rho, rot=None):
    """Inside a margin surface but outside the true region: degrade continuously.

    The margined regions the own UAV is in are shrunk to pass (just) outside it, the
    decision is taken against those, and its direction is blended towards the shortest
    way out of the deepest region with the weight ``depth`` = 0 on the margin surface
    (the grazing answer, as from outside) to 1 on the true surface (the way out, as
    from inside a true region).
    """
    S2 = S.copy()
    S2[inside] *= (rho * (1.0 - 1e-9))[:, None]
    kw = dict(look_ahead_s=look, margin=1.0, current=cur, seed=seed, iterations=iterations)
    inner = resolve(p, V, n, P, VT, S2, mode=mode, rotations=rot, **kw)  # its fast paths too
    j = int(np.argmin(rho))
    k = int(inside[j])
    depth = min(1.0, max(0.0, (1.0 - float(rho[j])) / (1.0 - 1.0 / margin)))
    x, _ = closest_point(p, P[k], S[k], None if rot is None else rot[k])  # one point
    out = x - p
    norm = float(np.linalg.norm(out))
    if norm > 0.0:
        u_out = out / norm
    elif rot is None:
        u_out = _unit((p - P[k]) / (S[k] * S[k]))
    else:
        u_out = _unit(_normal(p - P[k], 1.0 / (S[k] * S[k]), rot[k]))
    u = _unit((1.0 - depth) * inner.direction + depth * u_out)
    m = 1.0 / (S * S)
    r = p - P
    ok, cd = _clears(u, V, r, VT, m, look, rot)
    t_entry = np.where(cd.t_exit > 0.0, cd.t_entry, np.nan)
    return Decision(
        u,
        "recovering",
        mode,
        inner.conflicting,
        t_entry,
        considered=tuple(sorted(set(inner.considered) | {int(i) for i in inside})),
        active=inner.active,
        clears=ok,
        turn_rad=angle_between(n, u),
        inside=tuple(int(i) for i in inside),
        reason=(
            f"inside the margin of target {k} ({depth:.0%} of the way to its true surface): "
            f"{inner.reason}, blended towards the way out"
        ),
    )


def _clears(u, V, r, VT, m, look, rot=None) -> tuple[bool, np.ndarray]:
    cd = conflicts_arrays(*_relative(r, V * u - VT, rot), m, look)
    return not cd.conflict.any(), cd


def _escape(p, n, P, S, inside, mode, conflicting, t_entry, r, V, VT, m, look, rot=None):
    ri = None if rot is None else rot[inside]
    x, d = closest_point(np.broadcast_to(p, (inside.size, 3)), P[inside], S[inside], ri)
    j = int(np.argmin(d))
    out = x[j] - p
    norm = float(np.linalg.norm(out))
    if norm > 0.0:
        u = out / norm
    else:  # on the surface to rounding: the outward normal
        i = inside[j]
        u = _unit(_normal(r[i], m[i], None if rot is None else rot[i]))
    ok, _ = _clears(u, V, r, VT, m, look, rot)
    return Decision(
        u,
        "infeasible",
        mode,
        conflicting,
        t_entry,
        considered=tuple(int(i) for i in inside),
        clears=ok,
        turn_rad=angle_between(n, u),
        inside=tuple(int(i) for i in inside),
        reason=f"inside target {int(inside[j])}: shortest way out",
    )


# ------------------------------------------------------------------------------ paper


def _speed_grazing(r, vt, s, V, u, curves_one, rot=None):
    """Own-speed grazing direction of one target closest to u (guidance.grazing); ``rot``
    (3, 3) the region's orientation (None: aligned)."""
    if not vt.any():
        si = (s * (1.0 + INFLATE)).tolist()
        if rot is None:
            return np.array(global_grazing_one(r.tolist(), u.tolist(), si))
        g = global_grazing_one(to_body(rot, r).tolist(), to_body(rot, u).tolist(), si)
        return to_world(rot, np.array(g))
    f, ug = speed_grazing_maxima(curves_one, u, 128, 3)
    if f.size:
        return ug[int(np.argmax(f))]
    if cone_function(curves_one.cones, V * u)[0] > 0.0:
        return _unit(r)  # faster target, every direction conflicts: fly away
    return u  # faster target that no direction at this speed meets


def _paper(r, V, n, VT, S, m, look, cur, seed, iterations, conflicting, t_entry, rot=None):
    pair = conflicting[:2]
    idx = np.array(pair)
    cones = make_cones(r[idx], S[idx] * (1.0 + INFLATE), VT[idx], None if rot is None else rot[idx])
    ones = [Curves(_subset(cones, slice(k, k + 1)), V) for k in range(len(pair))]
    u = cur
    perturbed = False
    rng = np.random.default_rng(seed)
    side = 1.0 if rng.random() < 0.5 else -1.0
    for _ in range(iterations):
        g = [
            _speed_grazing(r[i], VT[i], S[i], V, u, ones[k], None if rot is None else rot[i])
            for k, i in enumerate(pair)
        ]
        if len(g) == 1:
            u = _unit(g[0])
            continue
        d1 = g[0] - (g[0] @ u) * u
        d2 = g[1] - (g[1] @ u) * u
        total = g[0] + g[1]
        n1, n2 = float(np.linalg.norm(d1)), float(np.linalg.norm(d2))
        cross = float(np.linalg.norm(np.cross(d1, d2)))
        antiparallel = n1 > 0.0 and n2 > 0.0 and d1 @ d2 < 0.0 and cross <= 1e-6 * n1 * n2
        tn = float(np.linalg.norm(total))
        stuck = tn <= 1e-12 or (antiparallel and np.linalg.norm(np.cross(total / tn, u)) < 1e-3)
        if stuck and (cone_function(cones, V * u[None, :])[0] > FEASIBILITY_TOL).all():
            axis = np.cross(u, d1 - d2)  # out of the plane of the deflections
            axis = _unit(axis) if np.linalg.norm(axis) > 0.0 else _any_perpendicular(u)
            beta = max(math.atan2(n1, float(g[0] @ u)), math.atan2(n2, float(g[1] @ u)))
            base = total / tn if tn > 1e-12 else u
            u = _unit(base + side * math.tan(min(beta, 1.0)) * axis)
            perturbed = True
        else:
            u = total / tn
    ok, _ = _clears(u, V, r, VT, m, look, rot)
    return Decision(
        u,
        "avoiding",
        "paper",
        conflicting,
        t_entry,
        considered=pair,
        clears=ok,
        turn_rad=angle_between(n, u),
        perturbed=perturbed,
        reason="vector sum of the first two grazing directions"
        if len(pair) == 2
        else "grazing direction of the only conflict",
    )


def _subset(cones: Cones, k) -> Cones:
    fields = (getattr(cones, name) for name in Cones.__dataclass_fields__)
    return Cones(*(None if x is None else x[k] for x in fields))


def _any_perpendicular(u: np.ndarray) -> np.ndarray:
    a = np.eye(3)[int(np.argmin(np.abs(u)))]
    return _unit(a - (a @ u) * u)


# ------------------------------------------------------------------------------ exact


def _samples_for(S: np.ndarray) -> int:
    """Samples per curve: more for elongated ellipsoids (the curve's speed varies more)."""
    return samples_for_rows(S.tolist())


def _exact(r, V, n, VT, S, m, look, cur, conflicting, t_entry, rot=None) -> Decision:
    """Exact mode (module notes); ``rot`` (N, 3, 3) the regions' orientations or None."""
    k_all = r.shape[0]
    rel = np.arange(k_all)
    rc, VTc, Sc, rotc = r, VT, S, rot  # the considered targets
    if math.isfinite(look):
        gap = np.sqrt(vecdot(r, r)) - S.max(axis=1)
        reach = (V + np.sqrt(vecdot(VT, VT))) * look
        near = gap <= reach
        if not near.all():
            rel = near.nonzero()[0]
            rc, VTc, Sc = r[rel], VT[rel], S[rel]
            rotc = None if rot is None else rot[rel]
    considered = tuple(rel.tolist())
    if (
        FAST_PATHS and len(considered) == 1 and rot is None
    ):  # else, or if it declines: the code below
        vt = VTc[0].tolist()
        if V * V - (vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]) > 0.0:  # a slower target
            r0, s0, nl, cl = rc[0].tolist(), Sc[0].tolist(), n.tolist(), cur.tolist()
            one = exact_one(r0, V, nl, vt, s0, cl, considered, conflicting, t_entry)
            if one is not None:
                return one
    cones = make_cones(rc, Sc * (1.0 + INFLATE), VTc, rotc)
    curves = Curves(cones, V)
    M = _samples_for(Sc)
    K = rel.size

    def verify(U, own):
        if K == 1:  # each candidate lies on its own curve by construction
            return np.ones(U.shape[0], dtype=bool), np.zeros((U.shape[0], 1))
        kap = cone_function(cones, V * U)  # (L, K)
        kap[np.arange(U.shape[0]), own] = 0.0  # on its own curve by construction
        return (kap <= FEASIBILITY_TOL).all(axis=1), kap

    def decide(U, kap, own, other):
        # verified against every considered cone (inflated), and the others cannot be
        # reached within the look-ahead: the direction clears every target
        i = pick_closest(U, n, cur)
        uu = U[i]
        act = {int(rel[own[i]])}
        act.update(int(rel[j]) for j, x in enumerate(kap[i].tolist()) if abs(x) <= _ACTIVE)
        if other[i] >= 0:
            act.add(int(rel[other[i]]))
        return _avoiding(uu, n, conflicting, t_entry, considered, act)

    # 1. local maxima of u . n along every curve; if the best feasible one is the best of
    #    all curves, nothing on the boundary of the feasible set can beat it.
    k, _, _, fmax, umax, (u, valid, f) = curves.maxima(n, M, _ROUNDS)
    ok, kap_max = verify(umax, k)
    best_f = float(fmax[ok].max()) if ok.any() else -math.inf
    if ok.any() and best_f >= float(fmax.max()) - _SLACK:
        if ok.all():
            return decide(umax, kap_max, k, np.full(ok.size, -1))
        sel = ok.nonzero()[0]
        return decide(umax[sel], kap_max[sel], k[sel], np.full(sel.size, -1))

    # 2. vertices: kappa_j changes sign between neighbouring samples of curve k. Each
    #    vertex lies on both curves; it is looked for on curve min(k, j) only, and only in
    #    cells where f could exceed the best feasible maximum (endpoints plus a curvature
    #    allowance from second differences) and come within the tie tolerance of the
    #    best feasible sample (a candidate below that can neither win nor tie).
    kap = cone_function(cones, V * u)  # (K, B, M, K)
    own = np.arange(K)
    kap[own, :, :, own] = 0.0
    bad = (kap > FEASIBILITY_TOL) & valid[..., None]
    # the best feasible sample of each curve: an exact curve point, a safe fallback
    fr = np.where(valid & ~bad.any(axis=-1), f, -np.inf).reshape(K, -1)
    top = np.argmax(fr, axis=1)
    has = np.isfinite(fr[own, top])
    floor = max(best_f, float(fr[own, top].max()) - TIE - 2.0 * ROUNDING)
    prv, nxt = neighbours(M)
    f_next = f[:, :, nxt]
    sd = np.abs(f[:, :, prv] - 2.0 * f + f_next)  # (resolve ignores -inf - -inf warnings)
    sd = np.where(np.isfinite(sd), sd, np.inf)
    bound = np.maximum(f, f_next) + _CURVATURE * np.maximum(sd, sd[:, :, nxt]) + _SLACK
    cell = valid & valid[:, :, nxt] & (bound > floor)
    pos = kap > 0.0
    km = (
        cell[..., None]
        & (pos != pos[:, :, nxt, :])
        & (own[:, None] < own[None, :])[:, None, None, :]
    )
    n_bad = bad.sum(axis=-1)
    km &= ((n_bad[..., None] - bad) == 0) | ((n_bad[:, :, nxt, None] - bad[:, :, nxt, :]) == 0)
    h = 2.0 * math.pi / M
    vk, vb, vi, vj = np.nonzero(km)
    cand_u, cand_k, cand_j = [umax[ok]], [k[ok]], [np.full(int(ok.sum()), -1)]
    if vk.size:
        ua, ub = _illinois(curves, vk, vb, vj, vi, nxt[vi], kap, u, h, V)
        cand_u += [ua, ub]
        cand_k += [vk, vk]
        cand_j += [vj, vj]
    cand_u.append(u.reshape(K, -1, 3)[own[has], top[has]])
    cand_k.append(own[has])
    cand_j.append(np.full(int(has.sum()), -1))
    U = np.concatenate(cand_u)
    CK = np.concatenate(cand_k)
    CJ = np.concatenate(cand_j)
    if U.shape[0]:
        okc, kapc = verify(U, CK)
        if okc.any():
            sel = np.flatnonzero(okc)
            return decide(U[sel], kapc[sel], CK[sel], CJ[sel])

    # 3. No direction clears every whole cone: test the conflicts within the look-ahead
    #    only, over the candidates, all curve samples and a fixed set of probe directions.
    pool = np.concatenate([U, u[valid], _fibonacci(256), n[None, :]])
    clear = ~conflicts_many(pool, V, r, VT, m, look, rot).any(axis=1)
    if clear.any():
        sel = np.flatnonzero(clear)
        i = sel[pick_closest(pool[sel], n, cur)]
        uu = _unit(pool[i])
        return Decision(
            uu,
            "avoiding",
            "exact",
            conflicting,
            t_entry,
            considered=considered,
            clears=True,
            turn_rad=angle_between(n, uu),
            reason="clears the look-ahead only: no direction clears every whole cone",
        )
    first = first_entry(pool, V, r, VT, m, rot)
    i = int(np.argmax(first + 1e-9 * (pool @ n)))
    uu = _unit(pool[i])
    return Decision(
        uu,
        "infeasible",
        "exact",
        conflicting,
        t_entry,
        considered=considered,
        clears=False,
        turn_rad=angle_between(n, uu),
        reason="no direction at own speed clears every target: latest first entry",
    )


def _avoiding(uu, n, conflicting, t_entry, considered, act) -> Decision:
    """Exact mode's answer on the boundary of the feasible set: a vertex of the targets
    in ``act`` (more than one) or the single-cone optimum of the one in it."""
    act = tuple(sorted(set(act)))
    return Decision(
        uu,
        "avoiding",
        "exact",
        conflicting,
        t_entry,
        considered=considered,
        active=act,
        clears=True,
        turn_rad=angle_between(n, uu),
        reason=boundary_reason(act),
    )


def _illinois(curves: Curves, k, b, j, ia, ib, kap, u, h, V):
    """Refine where kappa_j = 0 along curve (k, b) between samples ia and ib.

    Returns the two final bracket ends (L, 3): exact points of curve k, one of them on the
    feasible side of cone j.
    """
    phi0 = circle(kap.shape[2])[0]
    a = phi0[ia]
    bb = a + h
    ga = kap[k, b, ia, j]
    gb = kap[k, b, ib, j]
    ua = u[k, b, ia]
    ub = u[k, b, ib]
    at_phi = curves.along(k, b)
    kappa_j = cone_function_of(curves.cones, j)
    for _ in range(_ILLINOIS_STEPS):
        x = (a * gb - bb * ga) / (gb - ga)  # (resolve ignores 0/0 warnings: masked below)
        inside = (x > np.minimum(a, bb)) & (x < np.maximum(a, bb))
        x = np.where(inside, x, 0.5 * (a + bb))
        ux, vx = at_phi(x)
        gx = np.where(vx, kappa_j(V * ux), np.nan)
        ok = np.isfinite(gx)
        if ok.all():  # the usual case: every new point is on its curve
            flip = (gx > 0.0) != (gb > 0.0)
            a = np.where(flip, bb, a)
            ga = np.where(flip, gb, 0.5 * ga)
            ua = np.where(flip[:, None], ub, ua)
            bb, gb, ub = x, gx, ux
            continue
        flip = ok & ((gx > 0.0) != (gb > 0.0))
        a = np.where(flip, bb, a)
        ga = np.where(flip, gb, np.where(ok, 0.5 * ga, ga))
        ua = np.where(flip[:, None], ub, ua)
        bb = np.where(ok, x, bb)
        gb = np.where(ok, gx, gb)
        ub = np.where(ok[:, None], ux, ub)
    return ua, ub


def pick_closest(U: np.ndarray, n: np.ndarray, cur: np.ndarray) -> int:
    """Index of the best U . n; ties within TIE go to the direction closest to `cur`."""
    if U.shape[0] == 1:
        return 0
    f = U @ n
    idx = (f >= f.max() - TIE).nonzero()[0]
    return int(idx[np.argmax(U[idx] @ cur)]) if idx.size > 1 else int(idx[0])


def conflicts_many(U, V, r, VT, m, look, rot=None) -> np.ndarray:
    """(L, N) conflict flags of own directions U (L, 3) against all targets (``rot``
    (N, 3, 3) their regions' orientations, or None)."""
    L, N = U.shape[0], r.shape[0]
    vel = (V * U)[:, None, :] - VT[None, :, :]
    rr, vel = _relative(np.broadcast_to(r, (L, N, 3)), vel, rot)
    cd = conflicts_arrays(
        np.broadcast_to(rr, (L, N, 3)).reshape(-1, 3),
        vel.reshape(-1, 3),
        np.broadcast_to(m, (L, N, 3)).reshape(-1, 3),
        look,
    )
    return cd.conflict.reshape(L, N)


def first_entry(U, V, r, VT, m, rot=None) -> np.ndarray:
    """Earliest future entry time over all targets for each own direction, s (inf: none)."""
    L, N = U.shape[0], r.shape[0]
    vel = (V * U)[:, None, :] - VT[None, :, :]
    rr, vel = _relative(np.broadcast_to(r, (L, N, 3)), vel, rot)
    cd = conflicts_arrays(
        np.broadcast_to(rr, (L, N, 3)).reshape(-1, 3),
        vel.reshape(-1, 3),
        np.broadcast_to(m, (L, N, 3)).reshape(-1, 3),
        math.inf,
    )
    t = np.where(cd.conflict, np.maximum(cd.t_entry, 0.0), np.inf).reshape(L, N)
    return t.min(axis=1)


_FIB: dict[int, np.ndarray] = {}


def _fibonacci(k: int) -> np.ndarray:
    if k not in _FIB:
        i = np.arange(k) + 0.5
        z = 1.0 - 2.0 * i / k
        t = math.pi * (1.0 + 5.0**0.5) * i
        rr = np.sqrt(1.0 - z * z)
        pts = np.stack([rr * np.cos(t), rr * np.sin(t), z], axis=1)
        pts.flags.writeable = False
        _FIB[k] = pts
    return _FIB[k]
