"""Gain and phase margins of a discrete loop transfer, from its frequency response.

`loop_margins` finds the crossings on a log-spaced grid up to the Nyquist frequency
``pi / h`` (included) and refines them; see `LoopMargins` for how this relates to
``control.stability_margins``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    import control

__all__ = ["LoopMargins", "is_nyquist", "loop_margins"]


@dataclass(frozen=True)
class LoopMargins:
    """Margins of a discrete loop transfer, as `loop_margins` finds them.

    Attributes
    ----------
    gain_margin, gain_margin_db : float
        Gain margin (factor, dB) closest to 0 dB, the Nyquist frequency included; inf
        if none. Below 1 (negative dB) it is a margin against a gain *decrease*.
    phase_margin_deg : float
        Phase margin closest to 0 deg, deg; inf if the loop gain never crosses 1.
    stability_margin : float
        Smallest distance of the Nyquist curve from -1.
    phase_crossover_rad_s, gain_crossover_rad_s : float
        Frequencies of the two margins, rad/s (nan if none).
    nyquist_rad_s : float
        ``pi / h``.
    """

    gain_margin: float
    gain_margin_db: float
    phase_margin_deg: float
    stability_margin: float
    phase_crossover_rad_s: float
    gain_crossover_rad_s: float
    nyquist_rad_s: float

    @property
    def gain_margin_at_nyquist(self) -> bool:
        """Whether the gain margin sits at ``pi / h``, which python-control leaves out."""
        return is_nyquist(self.phase_crossover_rad_s, math.pi / self.nyquist_rad_s)


def is_nyquist(omega_rad_s: float, step_s: float) -> bool:
    """Whether ``omega_rad_s`` is the Nyquist frequency ``pi / step_s`` (to 1e-9)."""
    nyquist = math.pi / step_s
    return bool(math.isfinite(omega_rad_s) and abs(omega_rad_s - nyquist) <= 1e-9 * nyquist)


_GRID_POINTS = 4000  # log-spaced frequencies from 1e-6 / h to pi / h (0.4 % apart)


def loop_margins(open_loop: control.LTI) -> LoopMargins:
    """Gain, phase and stability margins of a discrete SISO loop transfer.

    ``open_loop`` is the loop broken at one point, negative feedback assumed (the
    closed loop is ``1 / (1 + L)``): `LoopReport.loop`, or ``open_loop`` of a
    `guidance.tracker_loops.TrackerLoop`. These are the margins `analyze_gains` reports.

    Method: the frequency response ``L(exp(j w h))`` is evaluated from the state-space
    model on ``w`` log-spaced from ``1e-6 / h`` to the Nyquist frequency ``pi / h``;
    every sign change of ``|L| - 1`` (gain crossover) and of ``Im L`` with ``Re L < 0``
    (phase crossover) is refined by bracketing, the point ``z = -1`` is added, and the
    margins closest to 0 dB and 0 deg are returned. A phase crossing counts only if
    scaling the loop gain through it changes the closed-loop stability.

    How they relate to ``control.stability_margins(open_loop)`` (python-control 0.10):

    - ``method``: its default ``'best'`` falls back (with a ``UserWarning``) to
      interpolated frequency data whenever the numerator coefficients are much smaller
      than the denominator's -- which they are for any loop sampled fast compared with
      its crossover (``L ~ h``) -- on a grid that starts a decade below the slowest
      pole or zero other than ``z = 1`` and stops short of ``pi / h``. It then misses
      crossings: the heading loop for ``tau_phi = 0.2 s, h = 0.01 s`` gets an infinite
      phase margin for a real 89.6 deg. Pass ``method="poly"``.
    - ``epsw``: the type-1 heading loop has a pole at ``z = 1``; without a lower
      frequency bound the polynomial method returns a crossing at DC (a gain margin of
      about 0, and a divide-by-zero warning). Pass ``epsw=1e-6 / h``, the bound here.
    - the Nyquist frequency: python-control keeps real-axis crossings only for
      ``0 <= angle(z) < pi``, so ``z = -1`` (``omega = pi / h``) is never a phase
      crossover. ``L(-1)`` of a real-coefficient loop is real; if it is negative, the
      Nyquist curve crosses the negative real axis there, and a gain ``1 / |L(-1)|``
      puts a closed-loop pole at ``z = -1``. That crossing is counted here: it is the
      only one, and so the gain margin, of every undelayed tracker loop (about 50 to 66
      dB at ``h = 0.01 s``), where python-control reports inf. This is a difference
      of definition, not of accuracy.
    - accuracy: the polynomial method finds the crossings as roots of polynomials in
      ``z`` built from the transfer function's coefficients. With the pole at ``z = 1``,
      an integrator's, and the stored commands' poles at ``z = 0`` those roots cluster,
      and a gain crossover near ``z = 1`` can come out off the unit circle (dropped) or
      displaced: with delay steps and integral action it misreports the phase margin by
      up to about 20 deg, and finds phase crossings near DC that are not margins.

    So ``control.stability_margins(open_loop, method="poly", epsw=1e-6 / h)`` gives
    these phase and gain margins for the undelayed loops without integral action
    (to 1e-6), except that its gain margin is inf where
    `LoopMargins.gain_margin_at_nyquist`.

    Raises
    ------
    ValueError
        ``open_loop`` is not a discrete SISO system with a numeric step.
    """
    import control
    from scipy import optimize

    dt = open_loop.dt
    if isinstance(dt, bool) or not isinstance(dt, int | float) or not dt > 0:
        raise ValueError(f"open_loop must be discrete with a step dt > 0, got dt={dt!r}")
    if open_loop.ninputs != 1 or open_loop.noutputs != 1:
        raise ValueError("open_loop must have one input and one output")
    h = float(dt)
    ss = control.ss(open_loop)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (ss.A, ss.B, ss.C, ss.D))
    nyquist = math.pi / h
    w = np.geomspace(1e-6 / h, nyquist, _GRID_POINTS)[:-1]  # pi / h on its own below
    L = _siso_response(A, B, C, D, h, w)

    def at(x: float) -> complex:
        return complex(_siso_response(A, B, C, D, h, np.array([x]))[0])

    wgcs = _sign_changes(lambda x: abs(at(x)) - 1.0, w, np.abs(L) - 1.0)
    wpcs = _sign_changes(lambda x: at(x).imag, w, L.imag)
    cands = [(1.0 / abs(v.real), x) for x in wpcs if (v := at(x)).real < 0.0]
    at_nyquist = at(nyquist)
    if at_nyquist.real < 0.0:
        cands.append((1.0 / abs(at_nyquist.real), nyquist))

    def stable(c: float) -> bool:
        # u = -c y closes the loop: A - B c (1 + c D)^-1 C
        closed = A - (c / (1.0 + c * D[0, 0])) * (B @ C)
        return bool(np.max(np.abs(np.linalg.eigvals(closed))) < 1.0)

    genuine = [
        (g, x)
        for g, x in cands
        if math.isfinite(g) and g > 0.0 and stable(g * (1.0 - 1e-3)) != stable(g * (1.0 + 1e-3))
    ]
    if genuine:
        gm, wpc = min(genuine, key=lambda gw: abs(math.log(gw[0])))
    else:
        gm, wpc = math.inf, math.nan
    pms = [(float(np.remainder(math.degrees(np.angle(at(x))), 360.0) - 180.0), x) for x in wgcs]
    if pms:
        pm, wgc = min(pms, key=lambda pw: abs(pw[0]))
    else:
        pm, wgc = math.inf, math.nan
    dist = np.abs(1.0 + np.append(L, at_nyquist))
    k = int(np.argmin(dist))
    sm = float(dist[k])
    if 0 < k < w.size - 1:
        res = optimize.minimize_scalar(
            lambda x: abs(1.0 + at(x)), bounds=(w[k - 1], w[k + 1]), method="bounded"
        )
        sm = min(sm, float(res.fun))
    return LoopMargins(
        gain_margin=gm,
        gain_margin_db=20.0 * math.log10(gm) if gm > 0 else -math.inf,
        phase_margin_deg=pm,
        stability_margin=sm,
        phase_crossover_rad_s=wpc,
        gain_crossover_rad_s=wgc,
        nyquist_rad_s=nyquist,
    )


def _siso_response(
    A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, h: float, w: np.ndarray
) -> np.ndarray:
    """``C (zI - A)^-1 B + D`` at ``z = exp(j w h)`` for every ``w``."""
    z = np.exp(1j * w * h)
    if A.shape[0] == 0:
        return np.full(w.shape, complex(D[0, 0]))
    lhs = z[:, None, None] * np.eye(A.shape[0]) - A
    rhs = np.broadcast_to(B.astype(complex), (w.size, *B.shape))
    return (C @ np.linalg.solve(lhs, rhs))[:, 0, 0] + D[0, 0]


def _sign_changes(f, x: np.ndarray, values: np.ndarray) -> list[float]:
    """The roots of ``f`` between grid points where ``values`` changes sign, refined."""
    from scipy import optimize

    sign = np.sign(values)
    roots = [float(x[i]) for i in np.nonzero(sign == 0.0)[0]]
    for i in np.nonzero(sign[:-1] * sign[1:] < 0.0)[0]:
        roots.append(optimize.brentq(f, x[i], x[i + 1], xtol=1e-13 * x[i + 1], rtol=1e-15))
    return sorted(roots)
