"""The built-in plant's equations in Python: the one model outside the FMU.

The C model (``plant/uav/model.c``) and this module hold the same equations
(``plant/uav/readme.md``, docs/method.md section 2), with the constants of
:mod:`plant.constants`; a test holds this module against the compiled FMU on random
command sequences (``tests/plant/test_python_model.py``). Everything in the project that
flies the plant's equations outside the FMU calls this module: the look-ahead's ``model``
engine, the Python test plant and the resolvability criterion.

Own UAV, state ``s = (x, y, z, psi, phi, theta)``::

    x' = V cos(theta) cos(psi)        phi'   = (sat(phi_com) - phi) / tau_phi
    y' = V cos(theta) sin(psi)        theta' = (theta_com - theta) / tau_theta
    z' = V sin(theta)                 psi'   = g tan(phi) / (V cos(theta))

``sat`` clamps the *command* to ``+-phi_clamp`` (docs/method.md, "The bank clamp"). A
communication step ``h`` is ``n = substeps(h, max_substep)`` equal classical RK4
sub-steps, the command held. The arithmetic is written in the C model's order, so with
the same libm both give the same bits.

Targets fly at constant velocity from their start position, ``p0 + v (t - t_start)``
from the time alone, or manoeuvre (:class:`TargetMotion`): from each manoeuvre's start
time on, a turn rate ``omega``, a vertical rate ``w`` and a horizontal acceleration ``a``
are held; state ``(x, y, z, chi, v_h)`` (course from +x counter-clockwise, horizontal
speed)::

    x' = v_h cos(chi)    y' = v_h sin(chi)    z' = w    chi' = omega    v_h' = a

Before the first manoeuvre ``omega = a = 0`` and ``w`` is the start velocity's. A
communication step is cut at the manoeuvre times inside it, and each piece takes
``substeps(piece, max_substep)`` RK4 sub-steps of the rates of its start (C:
``model_step_targets``).

A target can also follow a recorded track (:class:`TrackMotion`), interpolated from the
time alone.
"""

from __future__ import annotations

import bisect
import itertools
import math
from dataclasses import dataclass

import numpy as np

from plant.constants import DEFAULTS, PHI_CLAMP, TIME_SLACK, substeps

__all__ = [
    "Manoeuvre",
    "OwnParameters",
    "TargetMotion",
    "TrackMotion",
    "held_paths",
    "own_derivatives",
    "own_outputs",
    "own_step",
    "rk4",
    "sat_bank",
    "target_derivatives",
    "target_rk4",
    "target_state",
    "track_samples",
    "track_text",
    "wrap_pi",
]

_TAU = 2.0 * math.pi


@dataclass(frozen=True)
class OwnParameters:
    """The own UAV's parameters (SI), as the FMU's parameters of the same names."""

    V: float = DEFAULTS["V"]
    tau_phi: float = DEFAULTS["tau_phi"]
    tau_theta: float = DEFAULTS["tau_theta"]
    g: float = DEFAULTS["g"]
    max_substep: float = DEFAULTS["max_substep"]
    phi_clamp: float = PHI_CLAMP

    def substeps(self, h: float) -> int:
        """RK4 sub-steps of a communication step ``h``."""
        return substeps(h, self.max_substep)


def sat_bank(phi_com: float, p: OwnParameters) -> float:
    """The commanded bank clamped to ``+-phi_clamp`` (the command clamp)."""
    return max(-p.phi_clamp, min(p.phi_clamp, phi_com))


def own_derivatives(
    s: tuple[float, ...], phi_cmd: float, theta_com: float, p: OwnParameters
) -> tuple[float, ...]:
    """``s'`` for the state ``s`` under the clamped bank command ``phi_cmd`` (the
    position does not enter it)."""
    _, _, _, psi, phi, theta = s
    vh = p.V * math.cos(theta)  # > 0: |theta| < pi/2
    return (
        vh * math.cos(psi),
        vh * math.sin(psi),
        p.V * math.sin(theta),
        p.g * math.tan(phi) / vh,
        (phi_cmd - phi) / p.tau_phi,
        (theta_com - theta) / p.tau_theta,
    )


def own_step(
    s: tuple[float, ...], phi_com: float, theta_com: float, h: float, p: OwnParameters
) -> tuple[float, ...]:
    """The state after one communication step ``h``, the commands held (C: doStep and
    solver.c: ``n`` equal RK4 sub-steps). The stages are written out (the look-ahead's
    hot path); the right-hand side is :func:`own_derivatives`."""
    phi_cmd = sat_bank(phi_com, p)
    f = own_derivatives
    n = p.substeps(h)
    dt = h / n
    half = 0.5 * dt
    w = dt / 6.0
    x, y, z, psi, phi, th = s
    for _ in range(n):
        a = f(s, phi_cmd, theta_com, p)
        b = f(
            (0.0, 0.0, 0.0, psi + half * a[3], phi + half * a[4], th + half * a[5]),
            phi_cmd,
            theta_com,
            p,
        )
        c = f(
            (0.0, 0.0, 0.0, psi + half * b[3], phi + half * b[4], th + half * b[5]),
            phi_cmd,
            theta_com,
            p,
        )
        d = f(
            (0.0, 0.0, 0.0, psi + dt * c[3], phi + dt * c[4], th + dt * c[5]),
            phi_cmd,
            theta_com,
            p,
        )
        x += w * (a[0] + 2.0 * b[0] + 2.0 * c[0] + d[0])
        y += w * (a[1] + 2.0 * b[1] + 2.0 * c[1] + d[1])
        z += w * (a[2] + 2.0 * b[2] + 2.0 * c[2] + d[2])
        psi += w * (a[3] + 2.0 * b[3] + 2.0 * c[3] + d[3])
        phi += w * (a[4] + 2.0 * b[4] + 2.0 * c[4] + d[4])
        th += w * (a[5] + 2.0 * b[5] + 2.0 * c[5] + d[5])
        s = (x, y, z, psi, phi, th)
    return s


def rk4(f, s: tuple[float, ...], h: float, n: int) -> tuple[float, ...]:
    """``n`` equal classical RK4 sub-steps of ``s' = f(s)`` over ``h`` (C: solver.c)."""
    dt = h / n
    half = 0.5 * dt
    w = dt / 6.0
    for _ in range(n):
        k1 = f(s)
        k2 = f(tuple(a + half * b for a, b in zip(s, k1, strict=True)))
        k3 = f(tuple(a + half * b for a, b in zip(s, k2, strict=True)))
        k4 = f(tuple(a + dt * b for a, b in zip(s, k3, strict=True)))
        s = tuple(
            a + w * (b1 + 2.0 * b2 + 2.0 * b3 + b4)
            for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4, strict=True)
        )
    return s


def wrap_pi(angle: float) -> float:
    """An angle in (-pi, pi] (the FMU's reported heading)."""
    w = math.remainder(angle, _TAU)
    return w + _TAU if w <= -math.pi else w


def own_outputs(s: tuple[float, ...], V: float) -> list[float]:
    """The FMU's own outputs ``x, y, z, vx, vy, vz, psi, theta, phi, V_H`` of state ``s``."""
    x, y, z, psi, phi, theta = s
    vh = V * math.cos(theta)
    return [
        x,
        y,
        z,
        vh * math.cos(psi),
        vh * math.sin(psi),
        V * math.sin(theta),
        wrap_pi(psi),
        theta,
        phi,
        vh,
    ]


def target_state(p0: np.ndarray, v: np.ndarray, since: float) -> np.ndarray:
    """A target's outputs ``x, y, z, vx, vy, vz`` at ``since = t - t_start`` (FMU time
    minus the start time): ``p0 + v since``."""
    return np.concatenate([p0 + v * since, v])


@dataclass(frozen=True)
class Manoeuvre:
    """Rates a target holds from ``at_s`` (FMU time, s) on: turn rate (rad/s,
    counter-clockwise seen from above), vertical rate (m/s, up), horizontal acceleration
    (m/s^2, along the course)."""

    at_s: float
    turn_rate: float = 0.0
    vertical_rate: float = 0.0
    accel: float = 0.0


def target_derivatives(s: tuple[float, ...], rates: tuple[float, float, float]):
    """``s'`` of a manoeuvring target's state ``(x, y, z, chi, v_h)`` under ``rates =
    (turn_rate, vertical_rate, accel)``."""
    omega, w, a = rates
    return (s[4] * math.cos(s[3]), s[4] * math.sin(s[3]), w, omega, a)


def target_rk4(s: tuple[float, ...], rates: tuple[float, float, float], h: float, n: int):
    """``rk4`` of :func:`target_derivatives` under ``rates``: the same operations in the
    same order, so the same bits, at a third of the cost. The rates do not depend on the
    state, so the course and speed of the second and third stages are the same and
    their derivative is computed once, and each sub-step adds the same increment of
    height, course and speed."""
    omega, w, a = rates
    dt = h / n
    half = 0.5 * dt
    w6 = dt / 6.0
    dz = w6 * (w + 2.0 * w + 2.0 * w + w)
    dchi = w6 * (omega + 2.0 * omega + 2.0 * omega + omega)
    dvh = w6 * (a + 2.0 * a + 2.0 * a + a)
    cos, sin = math.cos, math.sin
    x, y, z, chi, vh = s
    for _ in range(n):
        chi2, vh2 = chi + half * omega, vh + half * a  # the second and third stages'
        chi4, vh4 = chi + dt * omega, vh + dt * a
        x1, x2, x4 = vh * cos(chi), vh2 * cos(chi2), vh4 * cos(chi4)
        y1, y2, y4 = vh * sin(chi), vh2 * sin(chi2), vh4 * sin(chi4)
        x = x + w6 * (x1 + 2.0 * x2 + 2.0 * x2 + x4)
        y = y + w6 * (y1 + 2.0 * y2 + 2.0 * y2 + y4)
        z, chi, vh = z + dz, chi + dchi, vh + dvh
    return (x, y, z, chi, vh)


class TargetMotion:
    """One target slot of the plant: constant velocity, or its manoeuvres (module notes).

    ``p0`` and ``v`` are the position and velocity at the start time ``start_s``; the
    FMU's parameters of the same slot (``target{k}_x0 ... target{k}_m{j}_accel``).
    """

    def __init__(
        self,
        p0,
        v,
        manoeuvres: tuple[Manoeuvre, ...] = (),
        *,
        start_s: float = 0.0,
        max_substep: float = DEFAULTS["max_substep"],
    ) -> None:
        self.p0 = np.array(p0, dtype=float)
        self.v = np.array(v, dtype=float)
        self.manoeuvres = tuple(manoeuvres)
        self._at = [m.at_s for m in self.manoeuvres]
        self._in_order = all(a <= b for a, b in itertools.pairwise(self._at))
        self.start_s = float(start_s)
        self.max_substep = float(max_substep)
        self._rates = [self.rates(j) for j in range(len(self.manoeuvres) + 1)]
        self.reset()

    def reset(self) -> None:
        """Back to the start state."""
        vx, vy = float(self.v[0]), float(self.v[1])
        self.s = (*(float(c) for c in self.p0), math.atan2(vy, vx), math.sqrt(vx * vx + vy * vy))

    def segment_at(self, t: float) -> int:
        """0 before the first manoeuvre, else the 1-based manoeuvre flown at ``t``."""
        slack = TIME_SLACK * max(1.0, abs(t))
        if self._in_order:  # the count of the leading times <= t + slack, as below
            return bisect.bisect_right(self._at, t + slack)
        j = 0
        while j < len(self._at) and self._at[j] <= t + slack:
            j += 1
        return j

    def rates(self, segment: int) -> tuple[float, float, float]:
        """``(turn_rate, vertical_rate, accel)`` of a segment."""
        if segment == 0:
            return (0.0, float(self.v[2]), 0.0)
        m = self.manoeuvres[segment - 1]
        return (m.turn_rate, m.vertical_rate, m.accel)

    def step(self, t0: float, h: float) -> None:
        """Advance over ``[t0, t0 + h]`` (FMU time)."""
        if not self.manoeuvres:
            return
        t1 = t0 + h
        start = t0
        at = self._at
        while start < t1:
            segment = self.segment_at(start)
            end = t1
            if segment < len(at) and at[segment] < t1 - TIME_SLACK * max(1.0, abs(t1)):
                end = at[segment]
            n = substeps(end - start, self.max_substep)
            self.s = target_rk4(self.s, self._rates[segment], end - start, n)
            start = end

    def outputs(self, t: float) -> np.ndarray:
        """``x, y, z, vx, vy, vz`` at FMU time ``t`` (the time :meth:`step` reached)."""
        if not self.manoeuvres:
            return target_state(self.p0, self.v, t - self.start_s)
        return np.array(self._row(t))

    def _row(self, t: float) -> tuple[float, ...]:
        x, y, z, chi, vh = self.s
        w = self._rates[self.segment_at(t)][1]
        return (x, y, z, vh * math.cos(chi), vh * math.sin(chi), w)

    def fly_grid(self, t: np.ndarray, h: float) -> np.ndarray:
        """From the state at ``t[0]``: the outputs (K, 6) at the times ``t`` (K,), a step
        of ``h`` from each of them to the next (``t[j + 1]`` is ``t[j] + h`` to
        rounding): :meth:`outputs` after each :meth:`step`, the same values."""
        times = np.asarray(t, float).tolist()
        if not self.manoeuvres:
            return np.array([self.outputs(tj) for tj in times]).reshape(len(times), 6)
        rows = [self._row(times[0])]
        for t0, t1 in itertools.pairwise(times):
            self.step(t0, h)
            rows.append(self._row(t1))
        return np.array(rows)


def track_text(samples) -> str:
    """The FMU's ``target{k}_track`` text of samples (n, 4) ``t, x, y, z`` or (n, 7) with
    ``vx, vy, vz``: rows ``;``-separated, values ``,``-separated, each float as ``repr``
    (it parses back to the same double)."""
    return ";".join(",".join(repr(float(v)) for v in row) for row in np.asarray(samples))


def track_samples(text: str) -> np.ndarray:
    """The samples of a ``target{k}_track`` text (the inverse of :func:`track_text`)."""
    return np.array([[float(v) for v in row.split(",")] for row in text.split(";")])


class TrackMotion:
    """A target on a recorded track (C: ``track_output``): samples (n, 4) ``t, x, y, z``,
    linear between them, or (n, 7) with ``vx, vy, vz``, cubic Hermite; outside them,
    straight on at the end sample's velocity (given, or of the end segment)."""

    def __init__(self, samples) -> None:
        d = np.asarray(samples, dtype=float)
        if d.ndim != 2 or d.shape[1] not in (4, 7) or not len(d):
            raise ValueError("a track is (n, 4) or (n, 7) samples, n >= 1")
        self.rows = d.tolist()
        self.times = d[:, 0].tolist()
        self.width = d.shape[1]

    def outputs(self, t: float) -> np.ndarray:
        """``x, y, z, vx, vy, vz`` at ``t``."""
        return np.array([self._value(f, t) for f in range(6)])

    def _value(self, field: int, t: float) -> float:
        rows, times, w = self.rows, self.times, self.width
        c = 1 + field % 3
        velocity = field >= 3
        last = len(rows) - 1
        if t < times[0] or t >= times[last] or last == 0:
            e = 0 if t < times[0] else last
            if w == 7:
                v = rows[e][c + 3]
            elif last == 0:
                v = 0.0
            else:
                a = 0 if e == 0 else last - 1
                v = (rows[a + 1][c] - rows[a][c]) / (times[a + 1] - times[a])
            return v if velocity else rows[e][c] + v * (t - times[e])
        lo = bisect.bisect_right(times, t) - 1
        hi = lo + 1
        dt = times[hi] - times[lo]
        s = (t - times[lo]) / dt
        p0, p1 = rows[lo][c], rows[hi][c]
        if w == 4:
            return (p1 - p0) / dt if velocity else p0 + (p1 - p0) * s
        v0, v1 = rows[lo][c + 3], rows[hi][c + 3]
        s2 = s * s
        s3 = s2 * s
        if velocity:
            return (
                (6.0 * s2 - 6.0 * s) / dt * p0
                + (3.0 * s2 - 4.0 * s + 1.0) * v0
                + (6.0 * s - 6.0 * s2) / dt * p1
                + (3.0 * s2 - 2.0 * s) * v1
            )
        return (
            (2.0 * s3 - 3.0 * s2 + 1.0) * p0
            + (s3 - 2.0 * s2 + s) * dt * v0
            + (3.0 * s2 - 2.0 * s3) * p1
            + (s3 - s2) * dt * v1
        )


def _distinct(values: np.ndarray) -> tuple[np.ndarray, list[int]]:
    """The distinct values of a short array, as a column, and each entry's row in it."""
    first = dict.fromkeys(values.tolist())
    rows = {v: r for r, v in enumerate(first)}
    return np.array(list(first))[:, None], [rows[v] for v in values.tolist()]


def held_paths(
    p: OwnParameters,
    state: tuple[float, float, float, float, float, float],
    commands: np.ndarray,
    since: np.ndarray,
    dt: float,
) -> np.ndarray:
    """Own positions (M, K, 3) under M held command pairs, at K times ``since`` (s,
    ``since[0] = 0``, ``dt`` apart) after the state ``state`` (``x, y, z, psi, phi,
    theta``).

    The lags have their exact solution under a held command (the bank command clamped as
    in :func:`sat_bank`); the heading and the position are integrated from their rates
    (the equations above) by the trapezoidal rule on the grid ``since``: a fast,
    vectorised flight for the resolvability criterion, not the FMU's RK4.
    """
    x0, y0, z0, psi0, phi0, theta0 = state
    tau = since[None, :]
    # each lag depends on its own command only: solved once per distinct command, each
    # pair's rows gathered from those (the same doubles as one row per pair)
    bank, b_row = _distinct(np.clip(commands[:, 0], -p.phi_clamp, p.phi_clamp))
    pitch, p_row = _distinct(commands[:, 1])
    phi = bank + (phi0 - bank) * np.exp(-tau / p.tau_phi)
    theta = pitch + (theta0 - pitch) * np.exp(-tau / p.tau_theta)
    cos_theta, sin_theta = np.cos(theta)[p_row], np.sin(theta)[p_row]
    psi_dot = p.g * np.tan(phi)[b_row] / (p.V * cos_theta)
    m, k = psi_dot.shape
    psi = np.zeros((m, k))
    np.cumsum(0.5 * (psi_dot[:, 1:] + psi_dot[:, :-1]) * dt, 1, out=psi[:, 1:])
    psi += psi0
    out = np.empty((m, k, 3))
    for c, (start, rate) in enumerate(
        (
            (x0, p.V * (cos_theta * np.cos(psi))),
            (y0, p.V * (cos_theta * np.sin(psi))),
            (z0, p.V * sin_theta),
        )
    ):
        out[:, 0, c] = 0.0
        np.cumsum(0.5 * (rate[:, 1:] + rate[:, :-1]) * dt, 1, out=out[:, 1:, c])
        out[:, :, c] += start
    return out
