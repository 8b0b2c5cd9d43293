"""Minimum avoidance (grazing) directions for one target (paper section 3.2, eq. 7-10).

Symbols (SI units; notation of docs/method.md and guidance.cones)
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
F(phi)   2 N' D - N D' = 2 D**1.5 f'  (degree 2, see below): its zeros are the stationary
         points
V        own speed, m/s; v_t target velocity, m/s (own-speed version)

The global solve
----------------
Eq. 7-8 ask for the u with B**2 - A*C = 0 (and |u| = 1) that maximises u . v. The grazing
directions of the forward nappe (B < 0, the target ahead) form a closed curve, given in
closed form by u(phi) = s*w(phi) / |s*w(phi)| (guidance.cones), so eq. 7-8 is the 1-D
problem max f(phi) over the circle. Its stationary points are the zeros of F. The terms
of degree 3 of 2 N' D and N D' cancel, so F is a trigonometric polynomial of degree 2 and,
with t = tan(psi / 2) around a well-chosen angle, (1 + t**2)**2 F is a real quartic: at
most four stationary points (geometrically: two conics meet in four points). Its roots
come from Ferrari's formulas, vectorised over targets, polished by Newton steps; they
are compared by value with a few fixed angles and the best two polished by Newton steps
on F. The best of them is the global maximum; no starting point, no local minimum or
saddle. When v conflicts (lies in the forward cone) this maximum over the forward nappe
is also the maximum over both nappes of B**2 - A*C = 0, which is the paper's problem as
printed.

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

from guidance._checks import (
    as_direction,
    as_positive_scalar,
    as_rows,
    as_semi_axes,
    as_vector,
    vecdot,
)
from guidance.cones import Cones, Curves, circle, cone_function, make_cones
from guidance.orientation import to_body, to_world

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
    """F and F' at angles phi (K, L); n (3, K), d (5, K)."""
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
    return F, dF


def _f_harmonics(n: np.ndarray, d: np.ndarray) -> np.ndarray:
    """F's complex harmonics F_m, m = -2..2 (K, 5): F(phi) = sum F_m exp(i m phi).

    F_m = sum over j + l = m of i (2 j - l) N_j D_l (j in -1..1, l in -2..2). The m = +-3
    terms cancel identically (2 j - l = 0 for j = 1, l = 2), so F has degree 2.
    """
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
    F = np.zeros((n.shape[1], 7), dtype=complex)
    ls = np.arange(-2, 3)
    for j in (-1, 0, 1):
        F[:, j + 1 : j + 6] += 1j * (2 * j - ls) * Nc[:, j + 1 : j + 2] * Dc
    return np.ascontiguousarray(F[:, 1:6])


_FIVE = 2.0 * np.pi * np.arange(5) / 5.0
_FIVE_C, _FIVE_S = np.cos(_FIVE), np.sin(_FIVE)
_FIVE_C2, _FIVE_S2 = np.cos(2.0 * _FIVE), np.sin(2.0 * _FIVE)
_OMEGA = np.exp(2j * np.pi * np.arange(3) / 3.0)
_FIVE_LIST = _FIVE.tolist()
_FIVE_CS = list(
    zip(_FIVE_C.tolist(), _FIVE_S.tolist(), _FIVE_C2.tolist(), _FIVE_S2.tolist(), strict=True)
)
_OMEGA_LIST = _OMEGA.tolist()


def _stationary_angles(n: np.ndarray, d: np.ndarray) -> np.ndarray:
    """Angles at (or next to) every stationary point of f, shape (K, 4).

    F has degree 2 (`_f_harmonics`): F = a0 + a1 cos + b1 sin + a2 cos 2 + b2 sin 2. With
    psi = phi - phi0 and t = tan(psi / 2), (1 + t**2)**2 F is the real quartic
    c0 + c1 t + ... + c4 t**4 with c0 = a0 + a1 + a2, c1 = 2 b1 + 4 b2, c2 = 2 a0 - 6 a2,
    c3 = 2 b1 - 4 b2, c4 = a0 - a1 + a2 = F(phi0 + pi) (the harmonics turned by phi0).
    phi0 + pi is the one of five equally spaced angles where |F| is largest (a non-zero F
    of degree 2 has at most four zeros), which keeps the quartic well scaled. Its roots,
    by Ferrari's method on all targets at once and polished by Newton steps, give the
    stationary points as the real ones; a near-double real root may come out as a
    complex pair, so every root's real part is returned (the caller compares by value
    and polishes on F).
    """
    F = _f_harmonics(n, d)
    a0 = F[:, 2].real
    a1, b1 = 2.0 * F[:, 3].real, -2.0 * F[:, 3].imag
    a2, b2 = 2.0 * F[:, 4].real, -2.0 * F[:, 4].imag
    # scale by a power of 2 (exact) so that the largest harmonic is about 1: a subnormal F
    # would overflow 1 / lead below
    e = -np.frexp(np.max(np.abs(np.stack([a0, a1, b1, a2, b2])), axis=0))[1]
    a0, a1, b1, a2, b2 = (np.ldexp(x, e) for x in (a0, a1, b1, a2, b2))
    at_five = (
        a0[:, None]
        + a1[:, None] * _FIVE_C
        + b1[:, None] * _FIVE_S
        + a2[:, None] * _FIVE_C2
        + b2[:, None] * _FIVE_S2
    )
    top = np.argmax(np.abs(at_five), axis=1)
    phi0 = _FIVE[top] - np.pi
    c, s = np.cos(phi0), np.sin(phi0)
    c2, s2 = c * c - s * s, 2.0 * s * c
    a1, b1 = a1 * c + b1 * s, b1 * c - a1 * s
    a2, b2 = a2 * c2 + b2 * s2, b2 * c2 - a2 * s2
    lead = a0 - a1 + a2
    flat = lead == 0.0  # F == 0: f is constant along the curve, every angle is optimal
    inv = 1.0 / np.where(flat, 1.0, lead)  # the monic quartic t**4 + k3 t**3 + ... + k0
    k0, k1 = (a0 + a1 + a2) * inv, (2.0 * b1 + 4.0 * b2) * inv
    k2, k3 = (2.0 * a0 - 6.0 * a2) * inv, (2.0 * b1 - 4.0 * b2) * inv
    t = _quartic_roots(k0, k1, k2, k3)
    k0, k1, k2, k3 = k0[:, None], k1[:, None], k2[:, None], k3[:, None]
    for _ in range(2):  # Newton on the quartic: Ferrari's formulas lose some digits
        p = (((t + k3) * t + k2) * t + k1) * t + k0
        dp = ((4.0 * t + 3.0 * k3) * t + 2.0 * k2) * t + k1
        with np.errstate(all="ignore"):  # dp == 0 at a multiple root: no step
            step = p / dp
        t = np.where(np.isfinite(step), t - step, t)
    phi = phi0[:, None] + 2.0 * np.arctan(t.real)
    return np.where(flat[:, None] | ~np.isfinite(phi), 0.0, phi)


def _quartic_roots(b0, b1, b2, b3) -> np.ndarray:
    """Complex roots (K, 4) of t**4 + b3 t**3 + b2 t**2 + b1 t + b0 (Ferrari, vectorised)."""
    b33 = b3 * b3
    p = b2 - 0.375 * b33
    q = b1 - 0.5 * b2 * b3 + 0.125 * b33 * b3
    r = b0 - 0.25 * b1 * b3 + 0.0625 * b2 * b33 - 3.0 / 256.0 * b33 * b33
    # resolvent cubic m**3 + p m**2 + (p**2 / 4 - r) m - q**2 / 8 = 0: its largest root
    A, B, C = p, 0.25 * p * p - r, -0.125 * q * q
    P = B - A * A / 3.0
    Q = 2.0 * A * A * A / 27.0 - A * B / 3.0 + C
    sq = np.sqrt((0.25 * Q * Q + P * P * P / 27.0).astype(complex))
    u3 = np.where(-Q >= 0.0, -0.5 * Q + sq, -0.5 * Q - sq)  # no cancellation
    u = u3 ** (1.0 / 3.0)
    safe = np.where(u == 0.0, 1.0, u)
    z = u[:, None] * _OMEGA - np.where(u == 0.0, 0.0, P / (3.0 * safe))[:, None] / _OMEGA
    m = z - (A / 3.0)[:, None]
    m = m[np.arange(m.shape[0]), np.argmax(np.abs(m), axis=1)]
    sm = np.sqrt(2.0 * m)
    w = np.where(sm == 0.0, 0.0, 2.0 * q / np.where(sm == 0.0, 1.0, sm))
    e1 = np.sqrt(-(2.0 * p + 2.0 * m + w))
    e2 = np.sqrt(-(2.0 * p + 2.0 * m - w))
    y = np.stack([sm + e1, sm - e1, -sm + e2, -sm - e2], axis=1) * 0.5
    return y - 0.25 * b3[:, None]


def _stationary_one(n0, n1, n2, d0, d1, d2, d3, d4) -> list[float]:
    """`_stationary_angles` for one target in plain floats (same steps)."""
    Nm, N0, Np = 0.5 * complex(n1, n2), complex(n0), 0.5 * complex(n1, -n2)  # j = -1, 0, 1
    Dm, D0, Dp = 0.5 * complex(d1, d2), complex(d0), 0.5 * complex(d1, -d2)  # l = -1, 0, 1
    Dpp = 0.5 * complex(d3, -d4)  # l = 2
    F0 = 3j * (Np * Dm - Nm * Dp)  # F_m = sum over j + l = m of i (2 j - l) N_j D_l
    F1 = -4j * Nm * Dpp - 1j * N0 * Dp + 2j * Np * D0
    F2 = -2j * N0 * Dpp + 1j * Np * Dp
    a0, a1, b1, a2, b2 = F0.real, 2.0 * F1.real, -2.0 * F1.imag, 2.0 * F2.real, -2.0 * F2.imag
    e = -math.frexp(max(abs(a0), abs(a1), abs(b1), abs(a2), abs(b2)))[1]  # exact scaling
    a0, a1, b1, a2, b2 = (math.ldexp(x, e) for x in (a0, a1, b1, a2, b2))
    at_five = [a0 + a1 * c + b1 * s + a2 * c2 + b2 * s2 for c, s, c2, s2 in _FIVE_CS]
    top = max(range(5), key=lambda j: abs(at_five[j]))
    if at_five[top] == 0.0:
        return []  # F == 0: f is constant along the curve
    phi0 = _FIVE_LIST[top] - math.pi
    c, s = math.cos(phi0), math.sin(phi0)
    c2, s2 = c * c - s * s, 2.0 * s * c
    a1, b1 = a1 * c + b1 * s, b1 * c - a1 * s
    a2, b2 = a2 * c2 + b2 * s2, b2 * c2 - a2 * s2
    lead = a0 - a1 + a2
    if lead == 0.0:
        return []
    inv = 1.0 / lead
    k0, k1 = (a0 + a1 + a2) * inv, (2.0 * b1 + 4.0 * b2) * inv
    k2, k3 = (2.0 * a0 - 6.0 * a2) * inv, (2.0 * b1 - 4.0 * b2) * inv
    out = []
    for t in _quartic_roots_one(k0, k1, k2, k3):
        for _ in range(2):  # Newton on the quartic
            dp = ((4.0 * t + 3.0 * k3) * t + 2.0 * k2) * t + k1
            if dp == 0.0:
                break
            t -= ((((t + k3) * t + k2) * t + k1) * t + k0) / dp
        if math.isfinite(t.real) and math.isfinite(t.imag):
            out.append(phi0 + 2.0 * math.atan(t.real))
    return out


def _quartic_roots_one(b0, b1, b2, b3) -> list[complex]:
    """`_quartic_roots` for one quartic in plain floats (same steps)."""
    b33 = b3 * b3
    p = b2 - 0.375 * b33
    q = b1 - 0.5 * b2 * b3 + 0.125 * b33 * b3
    r = b0 - 0.25 * b1 * b3 + 0.0625 * b2 * b33 - 3.0 / 256.0 * b33 * b33
    A, B, C = p, 0.25 * p * p - r, -0.125 * q * q
    P = B - A * A / 3.0
    Q = 2.0 * A * A * A / 27.0 - A * B / 3.0 + C
    sq = _csqrt(0.25 * Q * Q + P * P * P / 27.0)
    u3 = -0.5 * Q + sq if -Q >= 0.0 else -0.5 * Q - sq
    u = u3 ** (1.0 / 3.0) if u3 != 0.0 else 0j
    zs = [u * w - (P / (3.0 * u * w) if u != 0.0 else 0.0) for w in _OMEGA_LIST]
    m = max((z - A / 3.0 for z in zs), key=abs)
    sm = _csqrt(2.0 * m)
    w = 2.0 * q / sm if sm != 0.0 else 0.0
    e1 = _csqrt(-(2.0 * p + 2.0 * m + w))
    e2 = _csqrt(-(2.0 * p + 2.0 * m - w))
    return [0.5 * y - 0.25 * b3 for y in (sm + e1, sm - e1, -sm + e2, -sm - e2)]


def _csqrt(z) -> complex:
    """Principal square root of a real or complex number (numpy's branch cut)."""
    z = complex(z)
    r = abs(z)
    re = math.sqrt(0.5 * (r + z.real))
    im = math.copysign(math.sqrt(0.5 * max(0.0, r - z.real)), z.imag)
    return complex(re, im)


def _global_phi(cones: Cones, v: np.ndarray) -> np.ndarray:
    """phi of the global maximum of f for each cone, shape (K,).

    The candidates are the quartic's roots (every stationary point) and a few fixed
    angles; they are compared by value, and the best two polished by Newton steps on F.
    f is evaluated from the direction itself (`_f_only`), which stays accurate where the
    trigonometric form of D cancels (near the tip of a needle-thin ellipsoid).
    """
    n, d = _trig_coefficients(cones, v)
    grid = circle(_GRID)[0]
    with np.errstate(all="ignore"):  # degenerate curves give nan/inf, masked below
        phi = np.concatenate(
            [_stationary_angles(n, d), np.broadcast_to(grid, (n.shape[1], _GRID))], axis=1
        )
        rows = np.arange(phi.shape[0])[:, None]
        phi = phi[rows, np.argsort(-_f_only(cones, v, phi), axis=1)[:, :2]]
        best_f, best_phi = _f_only(cones, v, phi), phi
        for _ in range(3):  # Newton on F, keeping every improvement
            F, dF = _evaluate(n, d, phi)
            step = F / dF
            phi = phi - np.where(np.isfinite(step), step, 0.0)
            f = _f_only(cones, v, phi)
            better = f > best_f
            best_f = np.where(better, f, best_f)
            best_phi = np.where(better, phi, best_phi)
    i = np.argmax(best_f, axis=1)
    return best_phi[rows[:, 0], i]


def _f_only(cones: Cones, v: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """f = u . v at angles phi (K, L), from u = s * w(phi) (-inf where u vanishes)."""
    c, s = np.cos(phi), np.sin(phi)
    c0 = -cones.cos_a[:, None] * cones.qh * cones.s  # (K, 3): u = c0 + c c1 + s c2
    c1 = cones.sin_a[:, None] * cones.e1 * cones.s
    c2 = cones.sin_a[:, None] * cones.e2 * cones.s
    dot = 0.0
    nu2 = 0.0
    for i in range(3):
        ui = c0[:, i : i + 1] + c * c1[:, i : i + 1] + s * c2[:, i : i + 1]
        dot = dot + ui * v[:, i : i + 1]
        nu2 = nu2 + ui * ui
    f = dot / np.sqrt(nu2)
    return np.where(np.isfinite(f), f, -np.inf)


_GRID_ANGLES = (circle(_GRID)[0] + math.pi / _GRID).tolist()  # fixed angles, global_grazing_one


def global_grazing_one(r: list[float], v: list[float], s: list[float]) -> list[float]:
    """`grazing_direction` (global) for one target in plain floats: the fast path.

    Same mathematics as `_global_phi` (module notes): the quartic's roots
    (`_stationary_one`, the twin of `_stationary_angles`) and a few fixed angles compared
    by value, the best two polished by Newton steps on F.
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

    def evaluate(phi):  # F and F'
        c, sn = math.cos(phi), math.sin(phi)
        c2_, s2_ = c * c - sn * sn, 2.0 * sn * c
        N = n0 + n1 * c + n2 * sn
        N1 = n2 * c - n1 * sn
        N2 = -(n1 * c + n2 * sn)
        D = d0 + d1 * c + d2 * sn + d3 * c2_ + d4 * s2_
        D1 = d2 * c - d1 * sn + 2.0 * (d4 * c2_ - d3 * s2_)
        D2 = -(d1 * c + d2 * sn) - 4.0 * (d3 * c2_ + d4 * s2_)
        return 2.0 * N1 * D - N * D1, 2.0 * N2 * D + N1 * D1 - N * D2

    candidates = [
        math.atan2(n2, n1),
        *_GRID_ANGLES,
        *_stationary_one(n0, n1, n2, d0, d1, d2, d3, d4),
    ]

    def direction(phi):  # u = s * w(phi), not normalised
        c, sn = math.cos(phi), math.sin(phi)
        return [(c0[i] + c * c1[i] + sn * c2[i]) * s[i] for i in range(3)]

    def f_only(phi):  # from the direction: accurate where D's trigonometric form cancels
        if not math.isfinite(phi):
            return -math.inf
        u = direction(phi)
        nu = math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
        return (u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / nu if nu > 0.0 else -math.inf

    scored = sorted(((f_only(p), p) for p in candidates), reverse=True)
    best_f, best_phi = scored[0]
    for f0, phi in scored[:2]:
        if f0 < best_f - 1e-9:  # a clearly worse stationary point: no need to polish
            break
        for _ in range(3):  # Newton on F, keeping every improvement
            Fv, dF = evaluate(phi)
            if dF == 0.0 or abs(Fv) <= 1e-15 * abs(dF) or not math.isfinite(Fv / dF):
                break
            phi -= Fv / dF
            f = f_only(phi)
            if f > best_f:
                best_f, best_phi = f, phi
    u = direction(best_phi)
    nu = math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2])
    if not nu > 0.0:  # no usable candidate (a degenerate curve): the cone's axis
        u, nu = [-x * si for x, si in zip(qh, s, strict=True)], 1.0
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


def grazing_directions(r, v, semi_axes, rotations=None) -> np.ndarray:
    """Vectorised `grazing_direction` (global solve) for N targets.

    Parameters
    ----------
    r : array_like, shape (N, 3)
        Relative positions own minus target, m; outside or on each ellipsoid.
    v : array_like, shape (N, 3)
        Relative velocities (m/s) or any non-zero reference directions.
    semi_axes : array_like, shape (N, 3) or (3,)
        Semi-axes, m (> 0).
    rotations : array_like, shape (N, 3, 3) or (3, 3), optional
        Each region's orientation, as in `grazing_direction`.

    Returns
    -------
    ndarray, shape (N, 3)
        Unit grazing directions.
    """
    if rotations is not None:
        rot = np.asarray(rotations, dtype=float)
        r, v = as_rows(r, "r"), as_rows(v, "v")
        return to_world(rot, grazing_directions(to_body(rot, r), to_body(rot, v), semi_axes))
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


def grazing_direction(r, v, semi_axes, method: str = "global", rotation=None) -> np.ndarray:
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
    rotation : array_like, shape (3, 3), optional
        The region's orientation (guidance.orientation): solved on ``R^T r, R^T v`` in
        its own axes, the direction returned as ``R u``. None: aligned with x, y, z.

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
    if rotation is not None:
        rot = np.asarray(rotation, dtype=float).reshape(3, 3)
        return to_world(rot, grazing_direction(to_body(rot, r), to_body(rot, v), semi_axes, method))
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
    return np.array(global_grazing_one(rl, vl, sl))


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
    r, v_target, speed, semi_axes, nominal, *, samples: int = 256, rotation=None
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
    rotation : array_like, shape (3, 3), optional
        The region's orientation (guidance.orientation): solved on ``R^T r``,
        ``R^T v_target`` and ``R^T nominal`` in its own axes, the direction returned as
        ``R u``. None: aligned with x, y, z.

    Returns
    -------
    SpeedGrazing
    """
    r = as_vector(r, "r")
    vt = as_vector(v_target, "v_target")
    if rotation is not None:
        rot = np.asarray(rotation, dtype=float).reshape(3, 3)
        body = (to_body(rot, r), to_body(rot, vt), speed, semi_axes)
        res = grazing_direction_at_speed(
            *body, to_body(rot, as_vector(nominal, "nominal")), samples=samples
        )
        return SpeedGrazing(to_world(rot, res.direction), res.exists, res.reason)
    V = as_positive_scalar(speed, "speed")
    s = as_semi_axes(semi_axes)
    n = as_vector(nominal, "nominal")
    _check_nonzero(n[None, :], "nominal")
    n = as_direction(n, "nominal")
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
