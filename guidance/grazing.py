"""Minimum avoidance (grazing) directions for one target (paper section 3.2, eq. 7-10).

Symbols (SI units; notation of shared/paper/NOTES.md and guidance.cones)
------------------------------------------------------------------------
r        relative position own minus target, m
v        relative velocity (or any reference direction to stay close to), m/s
s        semi-axes of the target's ellipsoid, m
u        unit direction; u* the grazing direction returned
A, B, C  eq. 6 evaluated along u: B**2 - A*C = 0 is grazing (tangency)
Q        M r r^T M - C M with M = diag(1 / s**2): B**2 - A*C = u^T Q u
phi      angle around the collision cone's axis in scaled coordinates (guidance.cones)
N(phi)   v . (s * w(phi))            (a trigonometric polynomial of degree 1)
D(phi)   |s * w(phi)|**2             (degree 2)
f(phi)   u(phi) . v = N / sqrt(D)    the objective of eq. 7 along the grazing curve
F(phi)   2 N' D - N D' = 2 D**1.5 f'  (degree 3): its zeros are the stationary points
V        own speed, m/s; v_t target velocity, m/s (own-speed version)

The global solve
----------------
Eq. 7-8 ask for the u with B**2 - A*C = 0 (and |u| = 1) that maximises u . v. The grazing
directions of the forward nappe (B < 0, the target ahead) form a closed curve, given in
closed form by u(phi) = s*w(phi) / |s*w(phi)| (guidance.cones), so eq. 7-8 is the 1-D
problem max f(phi) over the circle. Its stationary points are the zeros of the degree-3
trigonometric polynomial F, i.e. the roots of a degree-6 polynomial in z = exp(i phi):
at most six, found together as the eigenvalues of its companion matrix, polished by
Newton steps on F and compared by value with a few fixed angles. The best of them is the
global maximum; no starting point, no local minimum or saddle. When v conflicts (lies in
the forward cone) this maximum over the forward nappe is also the maximum over both
nappes of B**2 - A*C = 0, which is the paper's problem as printed.

The Lagrange reference (method="lagrange")
------------------------------------------
Eq. 9-10 as in the paper: the 5 unknowns (u, lambda_1, lambda_2) from scipy.optimize.root
started at u = v/|v| with lengths scaled by the largest semi-axis. It fails when the
root finder does not converge, and it is wrong (silently) when it converges to another
stationary point of u . v on the grazing set: the minimum, a saddle, or a point of the
backward nappe (B > 0, behind the own UAV); without the scaling (lengths in metres) the
system is so badly conditioned that it hardly converges. See `lagrange_grazing`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import lapack

from guidance._checks import as_positive_scalar, as_rows, as_semi_axes, as_vector, vecdot
from guidance.cones import Cones, Curves, circle, cone_function, make_cones

__all__ = [
    "LagrangeConvergenceError",
    "LagrangeResult",
    "SpeedGrazing",
    "grazing_direction",
    "grazing_direction_at_speed",
    "grazing_directions",
    "lagrange_grazing",
]

_GRID = 8  # fixed angles compared with the polynomial's roots


class LagrangeConvergenceError(RuntimeError):
    """The paper's Lagrange system (eq. 9-10) did not converge."""


# ----------------------------------------------------------------------------- global solve


def _trig_coefficients(cones: Cones, v: np.ndarray):
    """Real coefficients of N(phi) (n0, n1, n2) and D(phi) (d0..d4), each (K,)."""
    g = cones.s * v
    c0 = -cones.cos_a[:, None] * cones.qh
    c1 = cones.sin_a[:, None] * cones.e1
    c2 = cones.sin_a[:, None] * cones.e2
    n = np.stack([(g * c).sum(1) for c in (c0, c1, c2)])
    P = cones.s * cones.s
    p00, p01, p02 = ((c0 * P * c).sum(1) for c in (c0, c1, c2))
    p11, p12, p22 = (c1 * P * c1).sum(1), (c1 * P * c2).sum(1), (c2 * P * c2).sum(1)
    d = np.stack([p00 + 0.5 * (p11 + p22), 2.0 * p01, 2.0 * p02, 0.5 * (p11 - p22), p12])
    return n, d


def _evaluate(n: np.ndarray, d: np.ndarray, phi: np.ndarray):
    """f, F and F' at angles phi (K, L); n (3, K), d (5, K)."""
    c, s = np.cos(phi), np.sin(phi)
    c2, s2 = c * c - s * s, 2.0 * s * c
    n0, n1, n2 = (x[:, None] for x in n)
    d0, d1, d2, d3, d4 = (x[:, None] for x in d)
    N = n0 + n1 * c + n2 * s
    N1 = n2 * c - n1 * s
    N2 = -(n1 * c + n2 * s)
    D = d0 + d1 * c + d2 * s + d3 * c2 + d4 * s2
    D1 = d2 * c - d1 * s + 2.0 * (d4 * c2 - d3 * s2)
    D2 = -(d1 * c + d2 * s) - 4.0 * (d3 * c2 + d4 * s2)
    F = 2.0 * N1 * D - N * D1
    dF = 2.0 * N2 * D + N1 * D1 - N * D2
    return N / np.sqrt(D), F, dF


def _stationary_angles(n: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Angles of the roots of F (K, 6), from the companion matrix in z = exp(i phi)."""
    k = n.shape[1]
    Nc = np.stack([0.5 * (n[1] + 1j * n[2]), n[0] + 0j, 0.5 * (n[1] - 1j * n[2])], axis=1)
    Dc = np.stack(
        [
            0.5 * (d[3] + 1j * d[4]),
            0.5 * (d[1] + 1j * d[2]),
            d[0] + 0j,
            0.5 * (d[1] - 1j * d[2]),
            0.5 * (d[3] - 1j * d[4]),
        ],
        axis=1,
    )
    # F_m = sum over j + l = m of i (2 j - l) N_j D_l, j in -1..1, l in -2..2
    F = np.zeros((k, 7), dtype=complex)
    ls = np.arange(-2, 3)
    for j in (-1, 0, 1):
        F[:, j + 1 : j + 6] += 1j * (2 * j - ls) * Nc[:, j + 1 : j + 2] * Dc
    scale = np.abs(F).max(axis=1)
    flat = scale == 0.0  # f constant on the curve: every angle is optimal
    F = F / np.where(flat, 1.0, scale)[:, None]  # largest |F_m| is 1: no overflow below
    lead = F[:, 6]
    small = np.abs(lead) < 1e-13  # degree drops: keep a tiny leading coefficient
    lead = np.where(small, 1e-13, lead)
    comp = np.zeros((k, 6, 6), dtype=complex)
    comp[:, 0, :] = -F[:, 5::-1] / lead[:, None]
    comp[:, np.arange(1, 6), np.arange(5)] = 1.0
    comp[flat] = 0.0
    roots = np.linalg.eigvals(comp)
    return np.angle(roots)


def _global_phi(cones: Cones, v: np.ndarray) -> np.ndarray:
    """phi of the global maximum of f for each cone, shape (K,)."""
    n, d = _trig_coefficients(cones, v)
    grid = circle(_GRID)[0]
    phi = np.concatenate(
        [_stationary_angles(n, d), np.broadcast_to(grid, (n.shape[1], _GRID))], axis=1
    )
    f, F, dF = _evaluate(n, d, phi)
    best_f, best_phi = f, phi
    for _ in range(3):  # Newton on F, keeping every improvement
        with np.errstate(all="ignore"):
            step = F / dF
        phi = phi - np.where(np.isfinite(step), step, 0.0)
        f, F, dF = _evaluate(n, d, phi)
        better = f > best_f
        best_f = np.where(better, f, best_f)
        best_phi = np.where(better, phi, best_phi)
    i = np.argmax(best_f, axis=1)
    return best_phi[np.arange(best_phi.shape[0]), i]


def _tan_half_basis() -> np.ndarray:
    """Row m+3: ascending coefficients in t of (1 + i t)**(3 + m) * (1 - i t)**(3 - m).

    With t = tan(phi / 2), exp(i m phi) * (1 + t**2)**3 equals that polynomial, so
    (1 + t**2)**3 * F(phi) = sum_m F_m * row_m, a real polynomial of degree 6 in t.
    """
    P = np.polynomial.polynomial
    rows = [P.polymul(P.polypow([1, 1j], 3 + m), P.polypow([1, -1j], 3 - m)) for m in range(-3, 4)]
    return np.array(rows)


_T_BASIS = _tan_half_basis()
_GRID_ANGLES = (circle(_GRID)[0] + math.pi / _GRID).tolist()  # off the candidates above


def _global_one(r: list[float], v: list[float], s: list[float]) -> list[float]:
    """`grazing_direction` (global) for one target in plain floats: the fast path.

    Same mathematics as `_global_phi` (module notes), with the stationarity polynomial
    written in t = tan(phi / 2) so that its roots are the real eigenvalues of a real
    companion matrix (LAPACK dgeev). When the polynomial's degree drops (a symmetric
    problem: F odd in phi), the leading coefficients vanish and the roots at t = inf are
    phi = pi; keeping a tiny leading coefficient instead would make the companion matrix
    so badly scaled that the finite roots come out wrong.
    """
    q = [ri / si for ri, si in zip(r, s, strict=True)]
    nq = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2])
    qh = [qi / nq for qi in q]
    sa = 1.0 / nq
    ca = math.sqrt(max(0.0, (nq - 1.0) * (nq + 1.0))) / nq
    k = min(range(3), key=lambda i: abs(qh[i]))
    e1 = [-qh[k] * qh[i] for i in range(3)]
    e1[k] += 1.0
    ne = math.sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2])
    e1 = [x / ne for x in e1]
    e2 = [
        qh[1] * e1[2] - qh[2] * e1[1],
        qh[2] * e1[0] - qh[0] * e1[2],
        qh[0] * e1[1] - qh[1] * e1[0],
    ]
    c0 = [-ca * x for x in qh]
    c1 = [sa * x for x in e1]
    c2 = [sa * x for x in e2]
    g = [vi * si for vi, si in zip(v, s, strict=True)]
    P = [si * si for si in s]

    def dot(a, b, w=(1.0, 1.0, 1.0)):
        return a[0] * b[0] * w[0] + a[1] * b[1] * w[1] + a[2] * b[2] * w[2]

    n0, n1, n2 = dot(g, c0), dot(g, c1), dot(g, c2)
    p00, p01, p02 = dot(c0, c0, P), dot(c0, c1, P), dot(c0, c2, P)
    p11, p12, p22 = dot(c1, c1, P), dot(c1, c2, P), dot(c2, c2, P)
    d0, d1, d2 = p00 + 0.5 * (p11 + p22), 2.0 * p01, 2.0 * p02
    d3, d4 = 0.5 * (p11 - p22), p12

    def evaluate(phi):
        c, sn = math.cos(phi), math.sin(phi)
        c2_, s2_ = c * c - sn * sn, 2.0 * sn * c
        N = n0 + n1 * c + n2 * sn
        N1 = n2 * c - n1 * sn
        N2 = -(n1 * c + n2 * sn)
        D = d0 + d1 * c + d2 * sn + d3 * c2_ + d4 * s2_
        D1 = d2 * c - d1 * sn + 2.0 * (d4 * c2_ - d3 * s2_)
        D2 = -(d1 * c + d2 * sn) - 4.0 * (d3 * c2_ + d4 * s2_)
        return N / math.sqrt(D), 2.0 * N1 * D - N * D1, 2.0 * N2 * D + N1 * D1 - N * D2

    Nc = (0.5 * complex(n1, n2), complex(n0), 0.5 * complex(n1, -n2))
    Dc = (
        0.5 * complex(d3, d4),
        0.5 * complex(d1, d2),
        complex(d0),
        0.5 * complex(d1, -d2),
        0.5 * complex(d3, -d4),
    )
    F = [0j] * 7
    for j in range(3):
        for i in range(5):
            F[j + i] += 1j * (2 * j - i) * Nc[j] * Dc[i]
    coef = (np.array(F) @ _T_BASIS).real.tolist()  # ascending powers of t
    scale = max(abs(x) for x in coef)
    # t = inf (phi = pi) is a root when the degree drops; the grid guards the rest
    candidates = [math.atan2(n2, n1), math.pi, *_GRID_ANGLES]
    deg = 6
    while deg > 0 and abs(coef[deg]) <= 1e-9 * scale:
        deg -= 1  # a tiny leading coefficient is a root near t = inf: dropped, phi = pi
    if deg > 0:
        comp = np.zeros((deg, deg), order="F")
        comp[np.arange(1, deg), np.arange(deg - 1)] = 1.0
        comp[0, :] = [-x / coef[deg] for x in coef[deg - 1 :: -1]]
        wr = lapack.dgeev(comp, compute_vl=0, compute_vr=0, overwrite_a=1)[0]
        candidates += [2.0 * math.atan(t) for t in wr.tolist()]

    def f_only(phi):
        c, sn = math.cos(phi), math.sin(phi)
        D = d0 + d1 * c + d2 * sn + d3 * (c * c - sn * sn) + 2.0 * d4 * sn * c
        return (n0 + n1 * c + n2 * sn) / math.sqrt(D)

    scored = sorted(((f_only(p), p) for p in candidates), reverse=True)
    best_f, best_phi = scored[0]
    for f0, phi in scored[:2]:
        if f0 < best_f - 1e-9:  # a clearly worse stationary point: no need to polish
            break
        for _ in range(3):  # Newton on F, keeping every improvement
            f, Fv, dF = evaluate(phi)
            if f > best_f:
                best_f, best_phi = f, phi
            if dF == 0.0 or abs(Fv) <= 1e-15 * abs(dF):
                break
            phi -= Fv / dF
        else:
            f = f_only(phi)
            if f > best_f:
                best_f, best_phi = f, phi
    c, sn = math.cos(best_phi), math.sin(best_phi)
    u = [(c0[i] + c * c1[i] + sn * c2[i]) * s[i] for i in range(3)]
    nu = math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
    return [x / nu for x in u]


def _directions(cones: Cones, phi: np.ndarray) -> np.ndarray:
    c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
    w = -cones.cos_a[:, None] * cones.qh + cones.sin_a[:, None] * (c * cones.e1 + s * cones.e2)
    u = w * cones.s
    return u / np.sqrt(vecdot(u, u))[:, None]


def _check_outside(r: np.ndarray, s: np.ndarray, name: str = "r") -> None:
    C = vecdot(r / s, r / s) - 1.0
    if (C < 0.0).any():
        k = int(np.flatnonzero(C < 0.0)[0])
        raise ValueError(
            f"{name} must lie outside the ellipsoid (C = r^T M r - 1 >= 0); row {k} has "
            f"C = {C[k]:.6g}: from inside every direction crosses the surface and none grazes"
        )


def _check_nonzero(v: np.ndarray, name: str) -> None:
    norms = np.sqrt(vecdot(v, v))
    if not (norms > 0.0).all():
        raise ValueError(f"{name} must be a non-zero vector (a direction to stay close to)")


def grazing_directions(r, v, semi_axes) -> np.ndarray:
    """Vectorised `grazing_direction` (global solve) for N targets.

    Parameters
    ----------
    r : array_like, shape (N, 3)
        Relative positions own minus target, m; outside or on each ellipsoid.
    v : array_like, shape (N, 3)
        Relative velocities (m/s) or any non-zero reference directions.
    semi_axes : array_like, shape (N, 3) or (3,)
        Semi-axes, m (> 0).

    Returns
    -------
    ndarray, shape (N, 3)
        Unit grazing directions.
    """
    r = as_rows(r, "r")
    v = as_rows(v, "v", r.shape[0])
    s = np.asarray(semi_axes, dtype=float)
    s = as_semi_axes(s, shape=(3,) if s.shape == (3,) else r.shape)
    s = np.broadcast_to(s, r.shape)
    _check_outside(r, s)
    _check_nonzero(v, "v")
    if r.shape[0] == 0:
        return np.zeros((0, 3))
    cones = make_cones(r, s)
    return _directions(cones, _global_phi(cones, v))


def grazing_direction(r, v, semi_axes, method: str = "global") -> np.ndarray:
    """The grazing direction closest to v: the paper's eq. 7-8 solved globally.

    Among the unit vectors u whose line from r grazes the ellipsoid (B^2 - A C = 0 with
    the target ahead, B < 0), return the one with the largest u . v. When v conflicts this
    is the smallest turn that avoids the target.

    Parameters
    ----------
    r : array_like, shape (3,)
        Relative position own minus target, m; outside or on the ellipsoid.
    v : array_like, shape (3,)
        Relative velocity own minus target, m/s (any non-zero vector: only its direction
        matters).
    semi_axes : array_like, shape (3,)
        Semi-axes along x, y, z, m (> 0).
    method : {"global", "lagrange"}
        "global": the closed-form curve and the degree-6 stationarity polynomial (exact,
        see the module notes). "lagrange": the paper's eq. 9-10 with scipy's root finder, a
        reference that can converge to the wrong point or not at all (`lagrange_grazing`).

    Returns
    -------
    ndarray, shape (3,)
        Unit grazing direction.

    Raises
    ------
    ValueError
        Bad inputs, r inside the ellipsoid, v zero, unknown method.
    LagrangeConvergenceError
        method="lagrange" and the root finder did not converge.
    """
    if method not in ("global", "lagrange"):
        raise ValueError(f"method must be 'global' or 'lagrange', got {method!r}")
    r = as_vector(r, "r")
    v = as_vector(v, "v")
    s = as_semi_axes(semi_axes)
    if method == "lagrange":
        res = lagrange_grazing(r, v, s)
        if not res.converged:
            raise LagrangeConvergenceError(f"Lagrange system (eq. 9-10) failed: {res.message}")
        return res.direction
    rl, vl, sl = r.tolist(), v.tolist(), s.tolist()
    if sum((ri / si) ** 2 for ri, si in zip(rl, sl, strict=True)) < 1.0:
        _check_outside(r[None, :], s[None, :])
    if not any(vl):
        _check_nonzero(v[None, :], "v")
    return np.array(_global_one(rl, vl, sl))


# ---------------------------------------------------------------------- Lagrange reference


@dataclass(frozen=True)
class LagrangeResult:
    """Outcome of the paper's Lagrange system (eq. 9-10) solved with scipy.optimize.root.

    Attributes
    ----------
    direction : ndarray, shape (3,)
        Final u, normalised (meaningful only when `converged`).
    converged : bool
        scipy reported success.
    forward : bool
        B < 0 at u: the grazing point lies ahead (False: the backward nappe).
    tangency : float
        |B^2 - A C| at u after scaling lengths by the largest semi-axis (0 when grazing).
    lambdas : tuple of float
        (lambda_1, lambda_2).
    nfev : int
        Function evaluations.
    message : str
        scipy's message.
    """

    direction: np.ndarray
    converged: bool
    forward: bool
    tangency: float
    lambdas: tuple[float, float]
    nfev: int
    message: str


def lagrange_grazing(
    r, v, semi_axes, *, u0=None, root_method: str = "hybr", scale: bool = True
) -> LagrangeResult:
    """The paper's eq. 9-10 solved with scipy.optimize.root (reference method).

    Unknowns (u, lambda_1, lambda_2); equations v + lambda_1 grad(C1) + lambda_2 grad(C2) = 0,
    C1 = u^T Q u = 0 (grazing), C2 = |u|^2 - 1 = 0. Started at u0 (default v/|v|, the
    current direction), lambda_1 = 0, lambda_2 = -1/2.

    Parameters
    ----------
    r, v, semi_axes : array_like, shape (3,)
        As in `grazing_direction`.
    u0 : array_like, shape (3,), optional
        Starting direction (default v/|v|).
    root_method : str
        Method of scipy.optimize.root ("hybr", "lm", ...).
    scale : bool
        Scale lengths by the largest semi-axis first (default True). Unscaled, Q has entries
        of order 1/m^2 and the solver rarely converges.

    Returns
    -------
    LagrangeResult
    """
    r = as_vector(r, "r")
    v = as_vector(v, "v")
    s = as_semi_axes(semi_axes)
    _check_nonzero(v[None, :], "v")
    L = float(s.max()) if scale else 1.0
    rs, ss = r / L, s / L
    m = 1.0 / (ss * ss)
    C = float(np.sum(rs * rs * m)) - 1.0
    mr = m * rs
    Q = np.outer(mr, mr) - C * np.diag(m)
    vh = v / np.linalg.norm(v)
    start = vh if u0 is None else as_vector(u0, "u0") / np.linalg.norm(u0)

    def equations(x):
        u, l1, l2 = x[:3], x[3], x[4]
        Qu = Q @ u
        return np.concatenate([vh + 2.0 * l1 * Qu + 2.0 * l2 * u, [u @ Qu, u @ u - 1.0]])

    import scipy.optimize  # here: the reference method only; keeps `import guidance` light

    sol = scipy.optimize.root(equations, np.concatenate([start, [0.0, -0.5]]), method=root_method)
    u = sol.x[:3]
    norm = float(np.linalg.norm(u))
    u = u / norm if norm > 0.0 else u
    return LagrangeResult(
        direction=u,
        converged=bool(sol.success),
        forward=bool(u @ mr < 0.0),
        tangency=float(abs(u @ Q @ u)),
        lambdas=(float(sol.x[3]), float(sol.x[4])),
        nfev=int(getattr(sol, "nfev", 0)),
        message=str(sol.message),
    )


# -------------------------------------------------------------- own speed, moving target


@dataclass(frozen=True)
class SpeedGrazing:
    """Own-speed grazing direction for a moving target.

    Attributes
    ----------
    direction : ndarray, shape (3,)
        Unit own direction u: V u - v_t grazes the ellipsoid, closest to the nominal
        direction. When `exists` is False it is a fallback: the nominal direction if no
        direction at this speed conflicts, else the direction that flies straight away from
        the target (r/|r|), which delays the inevitable entry the most to first order.
    exists : bool
        A grazing own direction exists at this speed.
    reason : str
        "grazing" (exists), "never_conflicts" (the target is faster and no own direction at
        this speed meets its cone: nothing to avoid) or "always_conflicts" (the target is
        faster and every own direction at this speed is in its cone).
    """

    direction: np.ndarray
    exists: bool
    reason: str


def grazing_direction_at_speed(
    r, v_target, speed, semi_axes, nominal, *, samples: int = 256
) -> SpeedGrazing:
    """Own direction u at constant own speed whose relative velocity V u - v_t grazes.

    Among the unit u with V u - v_target on the boundary of the forward collision cone,
    return the one closest to `nominal` (largest u . nominal). For a stationary target this
    is `grazing_direction(r, nominal, semi_axes)` (solved exactly); for a moving one the
    curve of such u is sampled at `samples` angles and its local maxima are refined. For a
    target slower than the own UAV the curve is one closed loop and always exists; for a
    faster target it may not exist at all (see `SpeedGrazing.reason`).

    Parameters
    ----------
    r : array_like, shape (3,)
        Relative position own minus target, m (outside the ellipsoid).
    v_target : array_like, shape (3,)
        Target velocity, m/s.
    speed : float
        Own speed V, m/s (> 0).
    semi_axes : array_like, shape (3,)
        Semi-axes, m (> 0).
    nominal : array_like, shape (3,)
        Direction to stay close to (non-zero; normalised here).
    samples : int
        Samples per branch of the curve (default 256).

    Returns
    -------
    SpeedGrazing
    """
    r = as_vector(r, "r")
    vt = as_vector(v_target, "v_target")
    V = as_positive_scalar(speed, "speed")
    s = as_semi_axes(semi_axes)
    n = as_vector(nominal, "nominal")
    _check_nonzero(n[None, :], "nominal")
    n = n / np.linalg.norm(n)
    _check_outside(r[None, :], s[None, :])
    if not (vt == 0.0).all():
        cones = make_cones(r[None, :], s[None, :], vt[None, :])
        f, u = speed_grazing_maxima(Curves(cones, V), n, int(samples), 4)
        if f.size:
            return SpeedGrazing(u[int(np.argmax(f))], True, "grazing")
        if cone_function(cones, V * n)[0] > 0.0:
            return SpeedGrazing(r / np.linalg.norm(r), False, "always_conflicts")
        return SpeedGrazing(n, False, "never_conflicts")
    cones = make_cones(r[None, :], s[None, :])
    return SpeedGrazing(_directions(cones, _global_phi(cones, n[None, :]))[0], True, "grazing")


def speed_grazing_maxima(curves: Curves, n: np.ndarray, m: int, rounds: int):
    """Local maxima (f, u) of u . n along one own-speed grazing curve (empty if none).

    When u . n is constant along the curve (n along its axis of symmetry) there is no
    strict local maximum and every point is optimal: the best sample is returned.
    """
    _, _, _, f, u, (us, valid, fs) = curves.maxima(n, m, rounds)
    if f.size == 0 and valid.any():
        i = np.unravel_index(np.argmax(fs), fs.shape)
        return fs[i][None], us[i][None, :]
    return f, u
