"""Collision cones of ellipsoids and their boundary curves (shared by grazing and resolution).

Symbols (SI units; notation of shared/paper/NOTES.md)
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

__all__ = ["Cones", "circle", "cone_function", "make_cones"]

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

    def __len__(self) -> int:
        return int(self.s.shape[0])


def make_cones(r: np.ndarray, s: np.ndarray, v_t: np.ndarray | None = None) -> Cones:
    """Cones of K targets from relative positions r (K, 3) outside (or on) the ellipsoids."""
    q = r / s
    nq = np.sqrt(np.einsum("ij,ij->i", q, q))
    qh = q / nq[:, None]
    sin_a = 1.0 / nq
    cos_a = np.sqrt(np.maximum(0.0, (nq - 1.0) * (nq + 1.0))) / nq
    a = _EYE[np.argmin(np.abs(qh), axis=1)]
    e1 = a - np.einsum("ij,ij->i", a, qh)[:, None] * qh
    e1 /= np.sqrt(np.einsum("ij,ij->i", e1, e1))[:, None]
    e2 = np.cross(qh, e1)
    if v_t is None:
        v_t = np.zeros_like(r)
    return Cones(s, qh, cos_a, sin_a, e1, e2, v_t)


@lru_cache(maxsize=16)
def circle(m: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """phi, cos(phi), sin(phi) on a uniform grid of m angles in [0, 2 pi)."""
    phi = np.arange(m) * (2.0 * math.pi / m)
    c, s = np.cos(phi), np.sin(phi)
    for a in (phi, c, s):
        a.flags.writeable = False
    return phi, c, s


def grazing_rays(cones: Cones, cos_phi: np.ndarray, sin_phi: np.ndarray) -> np.ndarray:
    """Unscaled grazing directions s * w(phi) (not normalised), shape (K, M, 3).

    `cos_phi`, `sin_phi` are (M,) shared by all cones or (K, M) per cone.
    """
    c = cos_phi if cos_phi.ndim == 2 else cos_phi[None, :]
    s = sin_phi if sin_phi.ndim == 2 else sin_phi[None, :]
    sa = cones.sin_a[:, None, None]
    w = (
        (-cones.cos_a[:, None] * cones.qh)[:, None, :]
        + sa * c[:, :, None] * cones.e1[:, None, :]
        + sa * s[:, :, None] * cones.e2[:, None, :]
    )
    return w * cones.s[:, None, :]


def speed_roots(cones: Cones, d: np.ndarray, speed: float) -> tuple[np.ndarray, np.ndarray]:
    """Where the own velocity V u meets the rays v_t + rho d, rho > 0.

    Solves |v_t + rho d|^2 = V^2 for rho along each ray d (K, M, 3). Returns rho (K, 2, M)
    for the two roots (nan where a root is not a positive real number). For a target
    slower than the own UAV there is exactly one positive root (branch 0).
    """
    a = np.einsum("kmi,kmi->km", d, d)
    b = np.einsum("kmi,ki->km", d, cones.v_t)
    c = (speed * speed - np.einsum("ki,ki->k", cones.v_t, cones.v_t))[:, None]  # V^2 - |v_t|^2
    disc = b * b + a * c
    with np.errstate(invalid="ignore", divide="ignore"):
        sq = np.sqrt(disc)
        # rho = (-b +- sq) / a, written without cancellation
        big = np.where(b > 0.0, -(b + sq), sq - b)  # a * rho for the root of larger |.|
        r_big = big / a
        r_small = -c / big  # the product of the roots is -c / a
        hi = np.maximum(r_big, r_small)
        lo = np.minimum(r_big, r_small)
    hi = np.where(hi > 0.0, hi, np.nan)
    lo = np.where((lo > 0.0) & (c < 0.0), lo, np.nan)
    return np.stack([hi, lo], axis=1), disc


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
    rel = (x[..., None, :] - cones.v_t) / cones.s  # (..., K, 3)
    nr = np.sqrt(np.einsum("...i,...i->...", rel, rel))
    with np.errstate(invalid="ignore", divide="ignore"):
        cos_t = -np.einsum("...ki,ki->...k", rel, cones.qh) / nr
    cos_t = np.where(nr > 0.0, cos_t, -1.0)
    return (cos_t - cones.cos_a) / cones.sin_a


def curve_points(
    cones: Cones, speed: float, cos_phi: np.ndarray, sin_phi: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Own unit directions u whose velocity V u grazes each cone (shifted by v_t).

    Parameters
    ----------
    cones : Cones
        K cones (with target velocities).
    speed : float
        Own speed V, m/s.
    cos_phi, sin_phi : ndarray, shape (M,) or (K, M)
        Where to sample the cone boundaries.

    Returns
    -------
    u : ndarray, shape (K, 2, M, 3)
        Own directions on branch 0 (the larger root rho; the only one for a target slower
        than the own UAV) and branch 1 (the smaller root, faster targets only); nan where a
        branch does not exist at that phi.
    valid : ndarray of bool, shape (K, 2, M)
    """
    d = grazing_rays(cones, cos_phi, sin_phi)
    rho, _ = speed_roots(cones, d, speed)
    x = cones.v_t[:, None, None, :] + rho[..., None] * d[:, None, :, :]
    with np.errstate(invalid="ignore"):
        u = x / np.sqrt(np.einsum("kbmi,kbmi->kbm", x, x))[..., None]
    return u, ~np.isnan(rho)
