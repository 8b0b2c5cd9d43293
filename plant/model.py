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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plant.constants import DEFAULTS, PHI_CLAMP, TIME_SLACK, substeps

__all__ = [
    "Manoeuvre",
    "OwnParameters",
    "TargetMotion",
    "held_paths",
    "own_derivatives",
    "own_outputs",
    "own_step",
    "rk4",
    "sat_bank",
    "target_derivatives",
    "target_state",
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
        self.start_s = float(start_s)
        self.max_substep = float(max_substep)
        self.reset()

    def reset(self) -> None:
        """Back to the start state."""
        vx, vy = float(self.v[0]), float(self.v[1])
        self.s = (*(float(c) for c in self.p0), math.atan2(vy, vx), math.sqrt(vx * vx + vy * vy))

    def segment_at(self, t: float) -> int:
        """0 before the first manoeuvre, else the 1-based manoeuvre flown at ``t``."""
        slack = TIME_SLACK * max(1.0, abs(t))
        j = 0
        while j < len(self.manoeuvres) and self.manoeuvres[j].at_s <= t + slack:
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
        while start < t1:
            segment = self.segment_at(start)
            rates = self.rates(segment)
            end = t1
            if segment < len(self.manoeuvres) and self.manoeuvres[
                segment
            ].at_s < t1 - TIME_SLACK * max(1.0, abs(t1)):
                end = self.manoeuvres[segment].at_s
            n = substeps(end - start, self.max_substep)
            self.s = rk4(lambda y, r=rates: target_derivatives(y, r), self.s, end - start, n)
            start = end

    def outputs(self, t: float) -> np.ndarray:
        """``x, y, z, vx, vy, vz`` at FMU time ``t`` (the time :meth:`step` reached)."""
        if not self.manoeuvres:
            return target_state(self.p0, self.v, t - self.start_s)
        x, y, z, chi, vh = self.s
        w = self.rates(self.segment_at(t))[1]
        return np.array([x, y, z, vh * math.cos(chi), vh * math.sin(chi), w])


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
    phi_c = np.clip(commands[:, 0:1], -p.phi_clamp, p.phi_clamp)
    th_c = commands[:, 1:2]
    phi = phi_c + (phi0 - phi_c) * np.exp(-tau / p.tau_phi)
    theta = th_c + (theta0 - th_c) * np.exp(-tau / p.tau_theta)
    psi_dot = p.g * np.tan(phi) / (p.V * np.cos(theta))
    m = len(commands)
    psi = psi0 + np.concatenate(
        [np.zeros((m, 1)), np.cumsum(0.5 * (psi_dot[:, 1:] + psi_dot[:, :-1]) * dt, 1)], axis=1
    )
    vel = p.V * np.stack(
        [np.cos(theta) * np.cos(psi), np.cos(theta) * np.sin(psi), np.sin(theta)], axis=-1
    )
    steps = 0.5 * (vel[:, 1:] + vel[:, :-1]) * dt
    p0 = np.array([x0, y0, z0], float)
    return p0 + np.concatenate([np.zeros((m, 1, 3)), np.cumsum(steps, axis=1)], axis=1)
