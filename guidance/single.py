"""Exact-mode resolution for one target in plain floats: the pairwise hot path (issue 17).

`guidance.resolve` with one target is what every pairwise run calls ten times a second,
and with numpy on 3-vectors most of its time went to per-call overhead (argument
conversion, one-row arrays, the general resolver's bookkeeping), not to numerics. This
module is the same computation for that case with the overhead taken out:

1. `resolve_one`: the arguments as `resolve` gets them from `guidance.flight`
   (float64 ndarrays of the expected shapes, float scalars) are checked and turned into
   lists of floats in one pass; any other kind of argument, and any value the
   reference checks would reject, returns None and goes to the general code, which
   converts, checks and raises as documented. Then the conflict test of the nominal
   direction (`guidance.detection.conflict_fields`), the "clear" answer, and
2. `one_target`: the look-ahead's reach test and the single-cone optimum
   (`exact_one`: the best local maximum of u . n along the one grazing curve, from
   `guidance.cones.one_loop_maxima`).

Every step uses the floating-point operations of the reference numpy code in the same
order (products and sums written out where numpy would pick its own summation order),
so the answers are the reference's to the bit where the tests can check it, and to
rounding where a reduction inside numpy may differ; tests/guidance/test_fast_paths.py
holds them against `guidance.resolution` with ``FAST_PATHS = False``. Whenever the
simple case does not apply (the own UAV inside a margin, a target faster than the own
UAV, the target out of reach, no discrete maximum, a tie that rests on rounding), these
functions return None and the general code decides.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from guidance._checks import norm2
from guidance.compiled import exact_kernel
from guidance.cones import one_loop_maxima
from guidance.decision import INFLATE, TIE, Decision, angle_of_lists, avoiding_decision
from guidance.detection import conflict_fields

__all__ = [
    "boundary_reason",
    "clear_decision",
    "compiled_plain",
    "compiled_resolve",
    "exact_one",
    "one_target",
    "plain_arguments",
    "plain_one",
    "resolve_one",
    "resolved_decision",
    "samples_for_rows",
    "tie_rests_on_rounding",
]

_NDARRAY = np.ndarray
_FLOAT64 = np.dtype(float)
CLEAR_REASON = "nominal direction conflict-free"
#: `tie_rests_on_rounding`: u . n and u . cur this close count as equal under rounding,
#: and rows this far apart (any component) are different directions
ROUNDING = 1e-12
APART = 1e-9
#: samples per grazing curve (`samples_for_rows`): from SAMPLES_MIN, doubled up to
#: SAMPLES_MAX while fewer than SAMPLES_PER_RATIO times the largest axis ratio
SAMPLES_MIN = 128
SAMPLES_MAX = 1024
SAMPLES_PER_RATIO = 48.0


def _vector(x) -> list[float] | None:
    """x as 3 floats if it is a float64 ndarray of shape (3,), else None."""
    if type(x) is _NDARRAY and x.shape == (3,) and x.dtype == _FLOAT64:
        return x.tolist()
    return None


def _unit(x: list[float]) -> list[float] | None:
    """`guidance._checks.as_direction` of 3 checked floats (None if the squared length
    is out of the range that needs no rescaling: the general code rescales)."""
    n2 = norm2(x)
    if not 1e-280 < n2 < 1e280:
        return None
    d = math.sqrt(n2)
    return [x[0] / d, x[1] / d, x[2] / d]


def _rows(x, n: int | None) -> list[float] | None:
    """A float64 ndarray of shape (N, 3) (N = n if given) as 3 N floats, else None."""
    if type(x) is _NDARRAY and x.ndim == 2 and x.shape[1] == 3 and x.dtype == _FLOAT64:
        if n is None or x.shape[0] == n:
            return x.ravel().tolist()
    return None


def plain_arguments(
    p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current, n
):  # fmt: skip
    """`resolve`'s arguments as plain floats: (p, V, n, cur, P, VT, S, look, N), with
    n and cur unit, P, VT and S (the margined semi-axes) 3 N floats each; None unless
    they are float64 ndarrays of the shapes `resolve` expects (``n`` targets, or any
    number N >= 1 for None) and float scalars, all valid. Any other kind of argument,
    and any value the reference checks would reject, gives None: the general code
    converts, checks and raises as documented."""
    pl, nl, P = _vector(p_own), _vector(nominal), _rows(p_targets, n)
    if pl is None or nl is None or not P:
        return None
    N = len(P) // 3
    VT, S = _rows(v_targets, N), _vector(semi_axes)
    if S is None:
        S = _rows(semi_axes, N)
    elif N > 1:
        S = S * N
    cl = nl if current is None else _vector(current)
    if VT is None or S is None or cl is None:
        return None
    V, look, fm = speed, look_ahead_s, margin
    if not (type(V) is float and type(look) is float and type(fm) is float):
        return None
    if not (0.0 < V < math.inf and look > 0.0 and 1.0 <= fm < math.inf):
        return None
    # a finite sum means every term is finite (nan and inf propagate); else the checks
    # of the general code say which argument is wrong
    if not math.isfinite(sum(pl) + sum(nl) + sum(P) + sum(VT) + sum(cl) + sum(S)):
        return None
    if not min(S) > 0.0:  # every semi-axis finite (above): min is the smallest
        return None
    nu = _unit(nl)
    cur = nu if current is None else _unit(cl)
    if nu is None or cur is None:
        return None
    return pl, V, nu, cur, P, VT, [a * fm for a in S], look, N


def resolve_one(
    p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current
) -> Decision | None:
    """`guidance.resolve` in exact mode for one target, or None (module notes).

    Arguments as `resolve`'s; None unless they are `plain_arguments` for one target,
    the own UAV outside its margin and the answer one `one_target` can give.
    """
    args = plain_arguments(
        p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current, 1
    )  # fmt: skip
    return None if args is None else plain_one(args)


def plain_one(args) -> Decision | None:
    """`resolve_one` from its `plain_arguments` (one target)."""
    pl, V, n, cur, P, VT, s, look, _ = args
    if min(s) < 1e-100:  # 1 / s**2 would overflow a Python float
        return None
    # `resolve`'s conflict test of the nominal direction (`_few_exact`, one row)
    r = [pl[0] - P[0], pl[1] - P[1], pl[2] - P[2]]
    v = [V * n[0] - VT[0], V * n[1] - VT[1], V * n[2] - VT[2]]
    c = conflict_fields(r, v, [1.0 / (s[0] * s[0]), 1.0 / (s[1] * s[1]), 1.0 / (s[2] * s[2])], look)
    if c[5]:  # inside the margin: recovering, or the way out of a true region
        return None
    t_entry = np.array([c[7] if c[8] > 0.0 else math.nan])
    if not c[6]:
        return clear_decision(np.array(n), t_entry)
    return one_target(r, V, n, VT, s, look, cur, (0,), t_entry)


def clear_decision(direction: np.ndarray, t_entry: np.ndarray) -> Decision:
    """The "clear" answer of exact mode: ``direction`` (3,), the unit nominal, flown;
    ``t_entry`` (N,) each target's entry time of its line, nan where it enters no
    region."""
    return avoiding_decision(direction, (), t_entry, (), 0.0, CLEAR_REASON, status="clear")


@functools.lru_cache(maxsize=1024)  # a few target tuples recur all through a run
def boundary_reason(active) -> str:
    """The reason of an answer on the boundary of the feasible set: a vertex of the
    targets ``active`` (more than one) or the single-cone optimum of the one there."""
    kind = "vertex of targets" if len(active) > 1 else "single-cone optimum of target"
    return f"{kind} {', '.join(str(a) for a in active)}"


def compiled_resolve(
    kernel, p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current
) -> Decision | bool:
    """`guidance.resolve` in exact mode for aligned regions by the compiled ``kernel``
    (`guidance.compiled`): its Decision, False when the arguments are not
    `plain_arguments`, True when the kernel declined (either way the numpy code
    decides)."""
    args = plain_arguments(
        p_own, speed, nominal, p_targets, v_targets, semi_axes, look_ahead_s, margin, current,
        None,
    )  # fmt: skip
    return False if args is None else compiled_plain(kernel, args)


def compiled_plain(kernel, args) -> Decision | bool:
    """`compiled_resolve` from its `plain_arguments`: its Decision, or True when the
    kernel declined."""
    got = kernel.resolve(*args)
    return True if got is None else resolved_decision(args[2], got)


def resolved_decision(n: list[float], got: tuple) -> Decision:
    """The Decision of the compiled kernel's answer ``got`` (status, u, t_entry,
    conflicting, considered, active), ``n`` the unit nominal."""
    status, u, t_entry, conflicting, considered, active = got
    if status == "clear":
        return clear_decision(np.array(n), t_entry)
    return avoiding_decision(
        np.array(u),
        conflicting,
        t_entry,
        considered,
        angle_of_lists(n, u),
        boundary_reason(active),
        active=active,
    )


def one_target(r, V, n, vt, s, look, cur, conflicting, t_entry) -> Decision | None:
    """`_exact`'s look-ahead test and `exact_one` for one target (lists of 3 floats)."""
    vv = vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]
    if math.isfinite(look):
        gap = math.sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - max(s)
        reach = (V + math.sqrt(vv)) * look
        if not gap <= reach:  # out of reach: _exact considers no target
            return None
    if not V * V - vv > 0.0:
        return None  # a faster target: two branches
    return exact_one(r, V, n, vt, s, cur, (0,), conflicting, t_entry)


def samples_for_rows(rows: list[list[float]]) -> int:
    """Samples per curve: more for elongated ellipsoids (the curve's speed varies more)."""
    ratio = max(max(row) / min(row) for row in rows)
    m = SAMPLES_MIN
    while m < SAMPLES_MAX and m < SAMPLES_PER_RATIO * ratio:
        m *= 2
    return m


def exact_one(r, V, nl, vt, s, cl, considered, conflicting, t_entry) -> Decision | None:
    """`_exact` for one considered target slower than the own UAV, in plain floats.

    r, vt, s (the margined semi-axes), nl (nominal) and cl (current) are lists of 3
    floats. The curve Gamma is one closed loop and each of its points grazes the only
    cone, so step 1 of `_exact` always decides: the best local maximum of u . n along
    Gamma (`one_loop_maxima`: the samples and parabolic step of `Curves.maxima`), ties
    within TIE going to the one closest to `current`. The same answer as `_exact` to
    rounding (tests/guidance/test_fast_paths.py); None when no discrete maximum exists
    (f constant along Gamma) or when the tie-break between its maxima rests on rounding
    (`tie_rests_on_rounding`), left to the reference code.
    """
    si = [s[0] * (1.0 + INFLATE), s[1] * (1.0 + INFLATE), s[2] * (1.0 + INFLATE)]
    m = SAMPLES_MIN  # samples_for_rows([s]), for one row
    ratio = max(s) / min(s)
    while m < SAMPLES_MAX and m < SAMPLES_PER_RATIO * ratio:
        m *= 2
    kernel = exact_kernel()
    if kernel is not None:  # the compiled curve search (guidance.compiled)
        got = kernel.curves([r], [vt], [s], V, nl, cl, m)
        if got is None:
            return None
        return avoiding_decision(
            np.array(got[0]),
            conflicting,
            t_entry,
            considered,
            angle_of_lists(nl, got[0]),
            boundary_reason(considered),
        )
    _, fs, us = one_loop_maxima(r, si, vt, V, nl, m)
    if not us:
        return None
    if len(us) > 1:  # maxima that cannot tie with the best (fs is u . n to rounding)
        low = max(fs) - TIE - 1e-9
        us = [u for u, fi in zip(us, fs, strict=True) if fi >= low]
    if len(us) == 1:
        best = us[0]
    else:
        if tie_rests_on_rounding(us, nl, cl):
            return None
        f = [u[0] * nl[0] + u[1] * nl[1] + u[2] * nl[2] for u in us]
        top = max(f) - TIE
        tied = [i for i, fi in enumerate(f) if fi >= top]  # pick_closest, in plain floats
        close = [us[i][0] * cl[0] + us[i][1] * cl[1] + us[i][2] * cl[2] for i in tied]
        best = us[tied[close.index(max(close))]]
    return avoiding_decision(
        np.array(best),
        conflicting,
        t_entry,
        considered,
        angle_of_lists(nl, best),
        boundary_reason(considered),
    )


def tie_rests_on_rounding(U: list[list[float]], n: list[float], cur: list[float]) -> bool:
    """Whether `pick_closest` over the rows U could pick a different direction under
    rounding of U (a symmetric encounter: up or down, left or right, decided by the last
    bits).

    A row could win if its u . n is within 1e-12 of the tie threshold (best - TIE) or
    above, and its u . cur within 1e-12 of the best u . cur among the rows surely tied;
    True when such rows are more than 1e-9 apart. The cheaper paths hand such calls to
    the reference code, whose choice they would otherwise not reproduce.
    """
    eps = ROUNDING
    f = [u[0] * n[0] + u[1] * n[1] + u[2] * n[2] for u in U]
    c = [u[0] * cur[0] + u[1] * cur[1] + u[2] * cur[2] for u in U]
    top = max(f) - TIE
    best = max(ci for fi, ci in zip(f, c, strict=True) if fi >= top + eps)
    can = [U[i] for i in range(len(U)) if f[i] >= top - eps and c[i] >= best - eps]
    return any(max(abs(a - b) for a, b in zip(u, can[0], strict=True)) > APART for u in can)
