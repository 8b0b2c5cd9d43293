"""Collision cones of ellipsoids and their boundary curves (shared by grazing and resolution).

Symbols (SI units; notation of docs/method.md)
-----------------------------------------------------
r        relative position own minus target, m, shape (K, 3)
s        semi-axes of the target's ellipsoid, m
q        r / s: the own position in coordinates where the ellipsoid is the unit sphere
qh       q / |q|
alpha    half-angle of the (circular) collision cone in those coordinates,
         sin(alpha) = 1 / |q|
e1, e2   orthonormal pair perpendicular to qh
phi      angle around the cone axis, rad
w(phi)   -cos(alpha) qh + sin(alpha) (cos(phi) e1 + sin(phi) e2): the grazing rays in
         scaled coordinates (unit vectors); s * w(phi) are the grazing directions
v_t      target velocity, m/s
V        own speed, m/s
rho      length along the grazing ray s*w(phi) where the own velocity V*u meets it:
         V u = v_t + rho s w(phi), |u| = 1
kappa    cone function of a relative velocity x: cos(angle(x / s, -qh)) - cos(alpha);
         > 0 strictly inside the forward collision cone (a conflict), 0 on its boundary
         (grazing), < 0 outside. Divided by sin(alpha) it is, to first order, the angle
         by which x / s lies inside the cone, rad.

In scaled coordinates (x -> x / s) the ellipsoid is the unit sphere and the forward
collision cone seen from q is circular, with axis -qh and half-angle alpha; its boundary
is w(phi). This gives an exact, closed parametrisation of the grazing directions (the
paper's B**2 - A*C = 0 with B < 0): every point of the curve grazes by construction.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from guidance._checks import vecdot
from guidance.orientation import to_body, to_world

__all__ = [
    "Cones",
    "Curves",
    "circle",
    "cone_function",
    "cone_function_of",
    "cone_function_pairs",
    "loop_maxima",
    "make_cones",
    "neighbours",
    "one_loop",
    "one_loop_maxima",
]

_EYE = np.eye(3)


@dataclass(frozen=True)
class Cones:
    """Precomputed collision cones of K targets (see the module symbols)."""

    s: np.ndarray  # (K, 3) semi-axes, m
    qh: np.ndarray  # (K, 3)
    cos_a: np.ndarray  # (K,)
    sin_a: np.ndarray  # (K,)
    e1: np.ndarray  # (K, 3)
    e2: np.ndarray  # (K, 3)
    v_t: np.ndarray  # (K, 3) target velocities, m/s
    #: (K, 3, 3) each region's orientation (guidance.orientation; columns its axes in
    #: world coordinates), or None: aligned with x, y, z. With it, qh, e1, e2 are in the
    #: region's scaled own axes (x -> R^T x / s) and the curves' rays come back as R (s w).
    rot: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.s.shape[0])


def make_cones(
    r: np.ndarray, s: np.ndarray, v_t: np.ndarray | None = None, rot: np.ndarray | None = None
) -> Cones:
    """Cones of K targets from relative positions r (K, 3) outside (or on) the ellipsoids;
    ``rot`` (K, 3, 3) the regions' orientations (None: aligned with x, y, z)."""
    q = (r if rot is None else to_body(rot, r)) / s
    nq = np.sqrt(vecdot(q, q))
    qh = q / nq[:, None]
    sin_a = 1.0 / nq
    cos_a = np.sqrt(np.maximum(0.0, (nq - 1.0) * (nq + 1.0))) / nq
    a = _EYE[np.argmin(np.abs(qh), axis=1)]
    e1 = a - vecdot(a, qh)[:, None] * qh
    e1 /= np.sqrt(vecdot(e1, e1))[:, None]
    e2 = np.empty_like(qh)  # qh x e1
    e2[:, 0] = qh[:, 1] * e1[:, 2] - qh[:, 2] * e1[:, 1]
    e2[:, 1] = qh[:, 2] * e1[:, 0] - qh[:, 0] * e1[:, 2]
    e2[:, 2] = qh[:, 0] * e1[:, 1] - qh[:, 1] * e1[:, 0]
    if v_t is None:
        v_t = np.zeros_like(r)
    return Cones(s, qh, cos_a, sin_a, e1, e2, v_t, rot)


@lru_cache(maxsize=16)
def circle(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """phi, cos(phi), sin(phi) on a uniform grid of m angles in [0, 2 pi)."""
    phi = np.arange(m) * (2.0 * math.pi / m)
    c, s = np.cos(phi), np.sin(phi)
    for a in (phi, c, s):
        a.flags.writeable = False
    return phi, c, s


@lru_cache(maxsize=16)
def _trig_basis(m: int) -> np.ndarray:
    """(6, m): 1, cos, sin, cos**2, sin**2, cos*sin of the m angles of `circle`."""
    _, c, s = circle(m)
    basis = np.stack([np.ones(m), c, s, c * c, s * s, c * s])
    basis.flags.writeable = False
    return basis


def _dot(a, b) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


@lru_cache(maxsize=64)
def _cyclic_neighbours(k: int, m: int) -> tuple[np.ndarray, np.ndarray]:
    """`neighbours` of k curves of m samples each, laid end to end (flat indices)."""
    prv, nxt = neighbours(m)
    base = (np.arange(k) * m)[:, None]
    prv, nxt = (base + prv).ravel(), (base + nxt).ravel()
    prv.flags.writeable = False
    nxt.flags.writeable = False
    return prv, nxt


@lru_cache(maxsize=16)
def neighbours(m: int) -> tuple[np.ndarray, np.ndarray]:
    """Indices of the previous and the next of m cyclic samples."""
    i = np.arange(m)
    prv, nxt = np.roll(i, 1), np.roll(i, -1)
    prv.flags.writeable = False
    nxt.flags.writeable = False
    return prv, nxt


def cone_function(cones: Cones, x: np.ndarray) -> np.ndarray:
    """kappa of relative velocities x against every cone.

    Parameters
    ----------
    cones : Cones
        K cones.
    x : ndarray, shape (..., 3)
        Own velocities, m/s; the relative velocity to target k is x - v_t[k].

    Returns
    -------
    ndarray, shape (..., K)
        kappa / sin(alpha): > 0 inside the forward cone (conflict), about the angle by which
        (x - v_t)/s lies inside, rad. -(1 + cos(alpha))/sin(alpha) for zero relative velocity.
    """
    rel = x[..., None, :] - cones.v_t  # (..., K, 3)
    rel = (rel if cones.rot is None else to_body(cones.rot, rel)) / cones.s
    nr = np.sqrt(vecdot(rel, rel))
    cos_t = np.divide(-vecdot(rel, cones.qh), nr, out=np.full_like(nr, -1.0), where=nr > 0.0)
    return (cos_t - cones.cos_a) / cones.sin_a


def cone_function_pairs(cones: Cones, j: np.ndarray, x: np.ndarray) -> np.ndarray:
    """kappa / sin(alpha) of own velocities x (L, 3) against cones j (L,), one each."""
    return cone_function_of(cones, j)(x)


def cone_function_of(cones: Cones, j: np.ndarray):
    """`cone_function_pairs` for fixed cones j (L,): a function of x (L, 3), with the
    cones' data gathered once (for iterations against the same cones)."""
    vt, s, qh = cones.v_t[j], cones.s[j], cones.qh[j]
    cos_a, sin_a = cones.cos_a[j], cones.sin_a[j]
    rot = None if cones.rot is None else cones.rot[j]

    def kappa(x: np.ndarray) -> np.ndarray:
        rel = ((x - vt) if rot is None else to_body(rot, x - vt)) / s
        nr = np.sqrt(vecdot(rel, rel))
        cos_t = np.divide(-vecdot(rel, qh), nr, out=np.full_like(nr, -1.0), where=nr > 0.0)
        return (cos_t - cos_a) / sin_a

    return kappa


class Curves:
    """The own-speed grazing curves Gamma_k of K cones (see the module symbols).

    A point is (k, branch, phi): the own direction u with V u = v_t + rho s w(phi), rho > 0,
    |u| = 1. Branch 0 is the larger root rho (the only one for a target slower than the own
    UAV: then Gamma_k is one closed loop over phi); branch 1 the smaller root, which exists
    only for a faster target (then Gamma_k, if it exists, is made of both branches over the
    phi where |v_t + rho s w| = V has positive roots).
    """

    def __init__(self, cones: Cones, speed: float):
        self.cones = cones
        self.speed = speed
        s = cones.s
        self.c0s = -cones.cos_a[:, None] * cones.qh * s
        self.e1s = cones.sin_a[:, None] * cones.e1 * s
        self.e2s = cones.sin_a[:, None] * cones.e2 * s
        if cones.rot is not None:  # the rays in world coordinates
            self.c0s = to_world(cones.rot, self.c0s)
            self.e1s = to_world(cones.rot, self.e1s)
            self.e2s = to_world(cones.rot, self.e2s)
        self.cc = speed * speed - vecdot(cones.v_t, cones.v_t)  # V^2 - |v_t|^2
        self.branches = 1 if (self.cc > 0.0).all() else 2

    def __len__(self) -> int:
        return len(self.cones)

    def _points(self, d, vt, cc, lower):
        """u, valid for rays d (..., 3); `lower` selects branch 1 (bool or array)."""
        a = vecdot(d, d)
        b = vecdot(d, vt)
        if self.branches == 1:  # all targets slower: one positive root, no cancellation
            # (a > 0 and cc > 0, so b + sq > 0: nothing here can raise a warning)
            sq = np.sqrt(b * b + a * cc)
            rho = np.where(b <= 0.0, (sq - b) / a, cc / (b + sq))
            return (vt + rho[..., None] * d) * (1.0 / self.speed), np.isfinite(rho)
        with np.errstate(invalid="ignore", divide="ignore"):
            sq = np.sqrt(b * b + a * cc)
            sgn = np.where(lower, -1.0, 1.0)
            # rho = (-b + sgn sq) / a = cc / (b + sgn sq): the form without cancellation
            rho = np.where(sgn * b <= 0.0, (sgn * sq - b) / a, cc / (b + sgn * sq))
            valid = (rho > 0.0) & ~(lower & (cc >= 0.0))
            x = vt + rho[..., None] * d
            u = x * (1.0 / np.sqrt(vecdot(x, x)))[..., None]
        return u, valid

    def sample(self, m: int) -> tuple[np.ndarray, np.ndarray]:
        """Points at m uniform angles: u (K, B, m, 3) and valid (K, B, m), B branches."""
        _, c, s = circle(m)
        d = (
            self.c0s[:, None, :]
            + c[None, :, None] * self.e1s[:, None, :]
            + s[None, :, None] * self.e2s[:, None, :]
        )[:, None]  # (K, 1, m, 3)
        vt = self.cones.v_t[:, None, None, :]
        cc = self.cc[:, None, None]
        lower = None if self.branches == 1 else (np.arange(2) == 1)[None, :, None]
        return self._points(d, vt, cc, lower)

    def at(self, k: np.ndarray, branch: np.ndarray, phi: np.ndarray):
        """Points at arbitrary (k, branch, phi), arrays of shape (L,): u (L, 3), valid (L,)."""
        return self.along(k, branch)(phi)

    def along(self, k: np.ndarray, branch: np.ndarray):
        """`at` for fixed curves (k, branch) of shape (L,): a function of phi (L,), with the
        curves' data gathered once (for iterations along the same curves)."""
        if len(self) == 1:  # k is all 0: broadcast instead of gathering
            k = 0
        c0, e1, e2 = self.c0s[k], self.e1s[k], self.e2s[k]
        vt, cc = self.cones.v_t[k], self.cc[k]
        lower = None if self.branches == 1 else branch == 1

        def at_phi(phi: np.ndarray):
            c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
            return self._points(c0 + c * e1 + s * e2, vt, cc, lower)

        return at_phi

    def maxima(self, n: np.ndarray, m: int, rounds: int):
        """Local maxima of u . n along every curve.

        Samples each branch at m angles and takes every discrete local maximum of f = u . n.
        rounds == 1 refines it by one parabolic step through the samples (what `resolve`
        uses, with m chosen for the ellipsoid's elongation). rounds >= 2 runs `rounds`
        bracketed steps instead (`_refine`), which keep converging on sharp, asymmetric
        peaks where a parabola through coarse samples overshoots.

        Returns k, branch, phi, f, u for the L maxima found (arrays of length L), and the
        samples u (K, B, m, 3), valid (K, B, m), f (K, B, m) (-inf where not valid).
        """
        u, valid = self.sample(m)
        f = np.where(valid, u @ n, -np.inf)
        prv, nxt = neighbours(m)
        left, right = f[:, :, prv], f[:, :, nxt]
        k, b, i = np.nonzero(valid & (f >= left) & (f > right))
        h = 2.0 * math.pi / m
        fl, fc, fr = left[k, b, i], f[k, b, i], right[k, b, i]
        best_phi, best_f, best_u = circle(m)[0][i], fc, u[k, b, i]
        if rounds >= 2:
            best_phi, best_f, best_u = self._refine(
                k, b, n, best_phi, best_f, best_u, fl, fr, h, rounds
            )
            return k, b, best_phi, best_f, best_u, (u, valid, f)
        L = k.size
        for last in [False] * (rounds - 1) + [True]:
            with np.errstate(invalid="ignore", divide="ignore"):
                den = fl - 2.0 * fc + fr
                delta = 0.5 * (fl - fr) / den
            delta = np.where((den < 0.0) & (np.abs(delta) <= 0.5), delta, 0.0)
            x = best_phi + delta * h
            if last:
                uu, vv = self.at(k, b, x)
                ff = np.where(vv, uu @ n, -np.inf)
            else:
                h = h / 16.0
                kk, bb = np.concatenate([k, k, k]), np.concatenate([b, b, b])
                uu, vv = self.at(kk, bb, np.concatenate([x, x - h, x + h]))
                ff3 = np.where(vv, uu @ n, -np.inf)
                ff, uu = ff3[:L], uu[:L]
            better = ff > best_f
            best_phi = np.where(better, x, best_phi)
            best_f = np.where(better, ff, best_f)
            best_u = np.where(better[:, None], uu, best_u)
            if not last:
                ok = better & np.isfinite(ff3[L : 2 * L]) & np.isfinite(ff3[2 * L :])
                fl = np.where(ok, ff3[L : 2 * L], 0.0)
                fc = np.where(ok, ff, 0.0)
                fr = np.where(ok, ff3[2 * L :], 0.0)  # zero curvature: delta = 0
        return k, b, best_phi, best_f, best_u, (u, valid, f)

    def _refine(self, k, b, n, phi, fc, uc, fl, fr, h, rounds):
        """Bracketed refinement of maxima of u . n at phi (L,), neighbours at phi -+ h.

        Each round: the parabola through the centre and its neighbours (the centre is the
        best of the three, so its vertex lies within h/2) proposes a point, kept if better;
        then the spacing shrinks by 4 and the new neighbours are evaluated; if one of them
        beats the centre, the centre moves there (the peak lies that way) and its own
        neighbours are evaluated. The centre's value never decreases.
        """

        def f_at(x):
            uu, vv = self.at(k, b, x)
            return np.where(vv, uu @ n, -np.inf), uu

        def keep(better, x, fx, ux, phi, fc, uc):
            return (
                np.where(better, x, phi),
                np.where(better, fx, fc),
                np.where(better[:, None], ux, uc),
            )

        h = np.full(phi.shape, h)
        for _ in range(rounds):
            with np.errstate(invalid="ignore", divide="ignore"):
                den = fl - 2.0 * fc + fr
                delta = np.where(den < 0.0, 0.5 * (fl - fr) / den, 0.0)
            delta = np.clip(np.where(np.isfinite(delta), delta, 0.0), -0.5, 0.5)
            x = phi + delta * h
            fx, ux = f_at(x)
            phi, fc, uc = keep(fx > fc, x, fx, ux, phi, fc, uc)
            h = 0.25 * h
            for _ in range(2):  # at most one move of the centre per round
                fl, ul = f_at(phi - h)
                fr, ur = f_at(phi + h)
                left_better = (fl > fc) & (fl >= fr)
                right_better = (fr > fc) & ~left_better
                if not (left_better | right_better).any():
                    break
                phi, fc, uc = keep(left_better, phi - h, fl, ul, phi, fc, uc)
                phi, fc, uc = keep(right_better, phi + h, fr, ur, phi, fc, uc)
        return phi, fc, uc


def one_loop(r: list[float], s: list[float], v_t: list[float], speed: float) -> tuple:
    """The curve Gamma of one cone as plain floats: (c0, e1, e2, v_t, cc) of `Curves`.

    The same operations as `make_cones` and `Curves` for one target (r, s, v_t lists of
    3; s already inflated), an order of magnitude cheaper than those numpy calls for
    one row.
    """
    q = [r[0] / s[0], r[1] / s[1], r[2] / s[2]]
    nq = math.sqrt(_dot(q, q))
    qh = [q[0] / nq, q[1] / nq, q[2] / nq]
    sin_a = 1.0 / nq
    cos_a = math.sqrt(max(0.0, (nq - 1.0) * (nq + 1.0))) / nq
    mags = [abs(x) for x in qh]
    j = mags.index(min(mags))  # the first smallest, as numpy.argmin
    e1 = [-qh[j] * x for x in qh]  # a - (a . qh) qh with a the unit axis j
    e1[j] += 1.0
    ne = math.sqrt(_dot(e1, e1))
    e1 = [x / ne for x in e1]
    e2 = [
        qh[1] * e1[2] - qh[2] * e1[1],
        qh[2] * e1[0] - qh[0] * e1[2],
        qh[0] * e1[1] - qh[1] * e1[0],
    ]
    c0 = [-cos_a * qh[i] * s[i] for i in range(3)]
    e1s = [sin_a * e1[i] * s[i] for i in range(3)]
    e2s = [sin_a * e2[i] * s[i] for i in range(3)]
    return c0, e1s, e2s, list(v_t), speed * speed - _dot(v_t, v_t)


def loop_maxima(loops: list[tuple], speed: float, n: list[float], m: int):
    """Local maxima of u . n along closed curves (cc > 0), as `Curves.maxima(n, m, 1)`.

    `loops` holds (c0, e1, e2, v_t, cc) per curve (plain floats, `one_loop`). Along a
    curve, with the ray d(phi) = c0 + cos(phi) e1 + sin(phi) e2,

        |d|**2 = a0 + a1 c + a2 s + a3 c**2 + a4 s**2 + a5 c s,
        d . v_t = b0 + b1 c + b2 s,      d . n = n0 + n1 c + n2 s,

    and so is the discriminant (d . v_t)**2 + |d|**2 cc: rho and f = (v_t . n + rho d . n)
    / V at the m angles of `circle` come from four rows of scalars per curve (one
    product with `_trig_basis`) instead of (m, 3) points. Each discrete local maximum
    (f >= left neighbour, f > right) takes one parabolic step through its neighbours,
    kept if better, evaluated in plain floats.

    Returns lists k, phi, f and u (3 floats each) of the maxima found.
    """
    w = 1.0 / speed
    K = len(loops)
    rows = [[] for _ in range(4 * K)]  # per curve: |d|**2, d . v_t, d . n / V, disc
    for k, (c0, e1, e2, vt, cc) in enumerate(loops):
        a = [_dot(c0, c0), 2.0 * _dot(c0, e1), 2.0 * _dot(c0, e2)]
        a += [_dot(e1, e1), _dot(e2, e2), 2.0 * _dot(e1, e2)]
        b0, b1, b2 = _dot(c0, vt), _dot(e1, vt), _dot(e2, vt)
        rows[k] = a
        rows[K + k] = [b0, b1, b2, 0.0, 0.0, 0.0]
        rows[2 * K + k] = [w * _dot(c0, n), w * _dot(e1, n), w * _dot(e2, n), 0.0, 0.0, 0.0]
        # disc = (d . v_t)**2 + |d|**2 cc is in the same basis
        bb = [b0 * b0, 2.0 * b0 * b1, 2.0 * b0 * b2, b1 * b1, b2 * b2, 2.0 * b1 * b2]
        rows[3 * K + k] = [x + y * cc for x, y in zip(bb, a, strict=True)]
    q = np.array(rows) @ _trig_basis(m)  # (4K, m)
    a, b, dn, disc = q[:K], q[K : 2 * K], q[2 * K : 3 * K], q[3 * K :]
    if K == 1:  # plain floats broadcast for free
        cc, vn = loops[0][4], w * _dot(loops[0][3], n)
    else:
        cc = np.array([lp[4] for lp in loops])[:, None]
        vn = np.array([w * _dot(lp[3], n) for lp in loops])[:, None]
    sq = np.sqrt(disc)  # the roots of `Curves._points`, branch 0 (a, cc > 0)
    if all(lp[4] >= _dot(lp[3], lp[3]) for lp in loops):  # |v_t|**2 <= V**2 / 2
        # then a cc >= (d . v_t)**2, sq >= sqrt(2) |b|: b + sq cancels a factor 2.4 at
        # most, and one form serves every sample (a few ulps, as the two forms below)
        rho = cc / (b + sq)
    else:
        rho = np.where(b <= 0.0, (sq - b) / a, cc / (b + sq))
    f = (rho * dn + vn).ravel()  # curve k at [k m, (k + 1) m)
    prv, nxt = _cyclic_neighbours(K, m)
    gt = f > f[nxt]  # f[i] > f[i + 1]; and f[i] >= f[i - 1] is "not gt[i - 1]"
    found = (gt > gt[prv]).nonzero()[0].tolist()  # 1-D: flatnonzero without its wrapper
    h = 2.0 * math.pi / m
    ks, phis, fs, us = [], [], [], []
    for j in found:
        k, i = divmod(j, m)
        fl, fc, fr = f.item(prv.item(j)), f.item(j), f.item(nxt.item(j))
        c0, e1, e2, vt, ccf = loops[k]
        phi = i * h
        den = fl - 2.0 * fc + fr
        delta = 0.5 * (fl - fr) / den if den < 0.0 else 0.0
        x = phi + (delta if abs(delta) <= 0.5 else 0.0) * h
        u = _point(c0, e1, e2, vt, ccf, speed, x)
        fx = _dot(u, n)
        if fx > fc:
            phi, fc = x, fx
        else:  # the sample itself
            u = _point(c0, e1, e2, vt, ccf, speed, phi)
        ks.append(k)
        phis.append(phi)
        fs.append(fc)
        us.append(u)
    return ks, phis, fs, us


def _point(c0, e1, e2, vt, cc, V, phi) -> list[float]:
    """`Curves._points` of branch 0 for one ray at phi, in plain floats."""
    c, s = math.cos(phi), math.sin(phi)
    d = [c0[0] + c * e1[0] + s * e2[0], c0[1] + c * e1[1] + s * e2[1]]
    d.append(c0[2] + c * e1[2] + s * e2[2])
    a, b = _dot(d, d), _dot(d, vt)
    sq = math.sqrt(b * b + a * cc)
    rho = (sq - b) / a if b <= 0.0 else cc / (b + sq)
    w = 1.0 / V
    return [(vt[0] + rho * d[0]) * w, (vt[1] + rho * d[1]) * w, (vt[2] + rho * d[2]) * w]


def one_loop_maxima(r: list[float], s: list[float], v_t: list[float], speed: float, n, m: int):
    """``loop_maxima([one_loop(r, s, v_t, speed)], speed, n, m)``: one curve, fused.

    The same floating-point operations in the same order (so the same bits:
    tests/guidance/test_fast_paths.py), with the overhead of the general code taken
    out, as the one-target hot path of `guidance.resolve` needs (issue 17):

    - the curve's vectors and its trig-basis rows are formed in local floats, not in
      lists of lists;
    - the samples' neighbours are slices of the one curve (f[i] against f[i + 1]),
      with the two wrap-around samples 0 and m - 1 tested in plain floats, instead of
      gathers through `_cyclic_neighbours`;
    - the parabolic step evaluates the curve point inline (`_point`'s operations).

    Returns lists phi, f and u (3 floats each) of the maxima found (k is always 0).
    """
    # -- one_loop: the cone in coordinates where the ellipsoid is the unit sphere
    q0, q1, q2 = r[0] / s[0], r[1] / s[1], r[2] / s[2]
    nq = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2)
    h0, h1, h2 = q0 / nq, q1 / nq, q2 / nq  # qh
    sin_a = 1.0 / nq
    cos_a = math.sqrt(max(0.0, (nq - 1.0) * (nq + 1.0))) / nq
    m0, m1, m2 = abs(h0), abs(h1), abs(h2)
    j = 0 if m0 <= m1 and m0 <= m2 else (1 if m1 <= m2 else 2)  # numpy.argmin's first
    hj = -(h0, h1, h2)[j]
    e = [hj * h0, hj * h1, hj * h2]  # a - (a . qh) qh with a the unit axis j
    e[j] += 1.0
    ne = math.sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])
    f0, f1, f2 = e[0] / ne, e[1] / ne, e[2] / ne  # e1
    g0, g1, g2 = h1 * f2 - h2 * f1, h2 * f0 - h0 * f2, h0 * f1 - h1 * f0  # e2 = qh x e1
    # c0, e1, e2 of `one_loop` (the scaled ray d(phi) = c0 + cos e1 + sin e2), as
    # x, y, z floats: c0 = (cx, cy, cz), e1 = (ax, ay, az), e2 = (bx, by, bz)
    s0, s1, s2 = s
    cx, cy, cz = -cos_a * h0 * s0, -cos_a * h1 * s1, -cos_a * h2 * s2
    ax, ay, az = sin_a * f0 * s0, sin_a * f1 * s1, sin_a * f2 * s2
    bx, by, bz = sin_a * g0 * s0, sin_a * g1 * s1, sin_a * g2 * s2
    v0, v1, v2 = v_t
    n0, n1, n2 = n
    vv = v0 * v0 + v1 * v1 + v2 * v2
    cc = speed * speed - vv
    # -- loop_maxima's four rows: |d|**2, d . v_t, d . n / V, disc in the trig basis
    # (each _dot(x, y) written out: x0 * y0 + x1 * y1 + x2 * y2, summed left to right)
    w = 1.0 / speed
    a0 = cx * cx + cy * cy + cz * cz
    a1 = 2.0 * (cx * ax + cy * ay + cz * az)
    a2 = 2.0 * (cx * bx + cy * by + cz * bz)
    a3 = ax * ax + ay * ay + az * az
    a4 = bx * bx + by * by + bz * bz
    a5 = 2.0 * (ax * bx + ay * by + az * bz)
    b0 = cx * v0 + cy * v1 + cz * v2
    b1 = ax * v0 + ay * v1 + az * v2
    b2 = bx * v0 + by * v1 + bz * v2
    rows = [  # the 4 x 6 rows, flat (the cheaper array)
        *(a0, a1, a2, a3, a4, a5),
        *(b0, b1, b2, 0.0, 0.0, 0.0),
        w * (cx * n0 + cy * n1 + cz * n2),
        w * (ax * n0 + ay * n1 + az * n2),
        w * (bx * n0 + by * n1 + bz * n2),
        *(0.0, 0.0, 0.0),
        # disc = (d . v_t)**2 + |d|**2 cc in the same basis
        b0 * b0 + a0 * cc,
        2.0 * b0 * b1 + a1 * cc,
        2.0 * b0 * b2 + a2 * cc,
        b1 * b1 + a3 * cc,
        b2 * b2 + a4 * cc,
        2.0 * b1 * b2 + a5 * cc,
    ]
    # np.dot, not @: the same BLAS product (the same bits, tested), less call overhead
    q = np.dot(np.array(rows).reshape(4, 6), _trig_basis(m))  # (4, m): the rows sampled
    qb = q[1]
    sq = np.sqrt(q[3])
    if cc >= vv:  # |v_t|**2 <= V**2 / 2: one form of the root serves (`loop_maxima`)
        sq += qb  # qb + sq, in place (addition commutes, to the bit)
        rho = cc / sq
    else:
        rho = np.where(qb <= 0.0, (sq - qb) / q[0], cc / (qb + sq))
    f = rho  # f = rho * dn + v_t . n / V, in place: two arrays fewer to allocate
    f *= q[2]
    f += w * (v0 * n0 + v1 * n1 + v2 * n2)
    # -- discrete local maxima: f[i] >= f[i - 1] and f[i] > f[i + 1], cyclic, i.e.
    # gt[i] and not gt[i - 1] with gt[i] = f[i] > f[i + 1]. gt as bytes (0 or 1 each):
    # the maxima inside are where b"\x00\x01" occurs (bytes.find, at C speed: no
    # further array calls); samples 0 and m - 1, whose neighbours wrap, in floats.
    gt = (f[:-1] > f[1:]).tobytes()  # gt[i] for i < m - 1
    last = f.item(m - 1) > f.item(0)  # gt[m - 1] (its next is sample 0)
    found = [0] if gt[0] and not last else []
    i = gt.find(b"\x00\x01")
    while i >= 0:
        found.append(i + 1)
        i = gt.find(b"\x00\x01", i + 1)
    if last and not gt[m - 2]:
        found.append(m - 1)
    # -- one parabolic step per maximum, as in `loop_maxima`

    def point(t: float) -> list[float]:  # `_point`'s operations, on local floats
        c, sn = math.cos(t), math.sin(t)
        d0 = cx + c * ax + sn * bx
        d1 = cy + c * ay + sn * by
        d2 = cz + c * az + sn * bz
        da, db = d0 * d0 + d1 * d1 + d2 * d2, d0 * v0 + d1 * v1 + d2 * v2
        rt = math.sqrt(db * db + da * cc)
        rh = (rt - db) / da if db <= 0.0 else cc / (db + rt)
        return [(v0 + rh * d0) * w, (v1 + rh * d1) * w, (v2 + rh * d2) * w]

    h = 2.0 * math.pi / m
    phis, fs, us = [], [], []
    for i in found:
        fl, fc, fr = f.item(i - 1), f.item(i), f.item(i + 1 if i + 1 < m else 0)
        phi = i * h
        den = fl - 2.0 * fc + fr
        delta = 0.5 * (fl - fr) / den if den < 0.0 else 0.0
        x = phi + (delta if abs(delta) <= 0.5 else 0.0) * h
        u = point(x)
        fx = u[0] * n0 + u[1] * n1 + u[2] * n2
        if fx > fc:
            phi, fc = x, fx
        else:  # the sample itself
            u = point(phi)
        phis.append(phi)
        fs.append(fc)
        us.append(u)
    return phis, fs, us
