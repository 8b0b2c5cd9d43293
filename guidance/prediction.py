"""Target prediction: what guidance knows of a target, and how it is carried forward.

This is the one seam through which guidance predicts a target. The data link's
dead-reckoning (``cosim.master.DataLink``), the state estimator's models
(``cosim.estimation``) and region inflation (:func:`inflated_semi_axes`) all go through
it, so a turning prediction (issue 25) replaces the model here once for all of them.

Symbols (SI units; ENU: x east, y north, z up)
-----------------------------------------------
p        target position, m, shape (3,) or (N, 3)
v        target velocity, m/s (its z component is the vertical rate)
w        turn rate, rad/s, counter-clockwise seen from above (positive: turning left);
         0 is straight flight
dt       prediction time, s (>= 0 in use; the formulas hold for any sign)
P        covariance of the state ``[p, v]``, 6x6, m^2, m^2/s, m^2/s^2
q_h, q_v white-noise acceleration intensities (horizontal, vertical), m^2/s^3
z        z-scores of the region inflation: ``h_pos``, ``h_vel``, ``v_pos``, ``v_vel``

Models
------
- ``"cv"`` constant velocity: ``p(dt) = p + v dt`` (today's dead-reckoning, bit for bit).
- ``"turn"`` coordinated turn at a constant turn rate ``w`` and a constant vertical
  rate: the horizontal velocity turns at ``w`` with its speed kept, the vertical rate
  is held. For ``|w dt| < 1e-9`` the constant-velocity formula is used (the turn's
  limit; the two differ by ``O(|v| w dt^2)``).

Both models are linear in the state for a fixed ``w``: :func:`transition` is their
6x6 matrix, which the estimator's Kalman filters propagate with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "ARC_SAMPLE_S",
    "MODELS",
    "PREDICTIONS",
    "Inflation",
    "TargetEstimate",
    "TargetPicture",
    "TurnRateEstimator",
    "inflated_semi_axes",
    "predict",
    "predict_arcs",
    "predict_states",
    "process_noise",
    "tangent_lines",
    "transition",
]

MODELS = ("cv", "turn")
#: how guidance predicts its targets (``guidance.prediction``): straight lines, or arcs at
#: each target's estimated turn rate (:func:`tangent_lines` for the conflict test)
PREDICTIONS = ("constant_velocity", "turning")
#: sampling interval of the arc in :func:`tangent_lines`, s
ARC_SAMPLE_S = 0.25
#: the longest arc :func:`tangent_lines` samples, s (a longer look-ahead is cut here)
MAX_ARC_S = 300.0
_STRAIGHT = 1e-9  # |w dt| below this is flown as a straight line


@dataclass(frozen=True)
class TargetEstimate:
    """What guidance knows of one target at time ``t``.

    ``covariance`` is the 6x6 covariance of ``[position, velocity]`` (None: unknown, e.g.
    a noise-free link with dead-reckoning); ``turn_rate`` the turn rate in rad/s (0:
    straight). The vertical rate is ``velocity[2]``.
    """

    t: float
    position: np.ndarray
    velocity: np.ndarray
    covariance: np.ndarray | None = None
    turn_rate: float = 0.0

    def at(self, t: float, model: str = "cv") -> TargetEstimate:
        """The estimate predicted to time ``t`` with ``model`` (the covariance without
        process noise: what the state's uncertainty alone becomes)."""
        dt = t - self.t
        w = self.turn_rate if model == "turn" else 0.0
        p, v = predict(self.position, self.velocity, dt, w)
        cov = None
        if self.covariance is not None:
            F = transition(dt, w)
            cov = F @ self.covariance @ F.T
        return TargetEstimate(t, p, v, cov, self.turn_rate)


@dataclass(frozen=True)
class TargetPicture:
    """What guidance knew of every target slot at one guidance step (the log's record).

    ``states`` (N, 6) position and velocity guidance used; ``covariances`` (N, 6, 6) or
    None; ``turn_rates`` (N,) rad/s; ``known`` (N,) bool; ``semi_axes`` (N, 3) the
    regions guidance avoided (inflated by the uncertainty, before the margin), m.
    """

    t: float
    states: np.ndarray
    covariances: np.ndarray | None
    turn_rates: np.ndarray
    known: np.ndarray
    semi_axes: np.ndarray


def predict(position, velocity, dt: float, turn_rate: float = 0.0):
    """``(p, v)`` after ``dt`` seconds: constant velocity for ``turn_rate == 0``, else a
    coordinated turn at ``turn_rate`` (rad/s) with the vertical rate held."""
    p = np.asarray(position, float)
    v = np.asarray(velocity, float)
    wt = turn_rate * dt
    if turn_rate == 0.0 or abs(wt) < _STRAIGHT:
        return p + v * dt, v.copy()
    s, c = math.sin(wt), math.cos(wt)
    vx, vy, vz = float(v[0]), float(v[1]), float(v[2])
    p_new = p + np.array(
        [
            (s * vx - (1.0 - c) * vy) / turn_rate,
            ((1.0 - c) * vx + s * vy) / turn_rate,
            vz * dt,
        ]
    )
    return p_new, np.array([c * vx - s * vy, s * vx + c * vy, vz])


def predict_states(states: np.ndarray, dt: np.ndarray, out: np.ndarray | None = None):
    """Constant-velocity prediction of many states (N, 6) by ``dt`` (N,) seconds each.

    Written into ``out`` (N, 6) when given (it may be ``states`` itself). The position
    is ``p + v * dt``: the data link's dead-reckoning, bit for bit.
    """
    if out is None:
        out = np.array(states, float)
    elif out is not states:
        out[:] = states
    out[:, :3] += states[:, 3:] * dt[:, None]
    return out


def transition(dt: float, turn_rate: float = 0.0) -> np.ndarray:
    """The 6x6 state transition of :func:`predict` for the state ``[p, v]``."""
    F = np.eye(6)
    wt = turn_rate * dt
    if turn_rate == 0.0 or abs(wt) < _STRAIGHT:
        F[0, 3] = F[1, 4] = F[2, 5] = dt
        return F
    w = turn_rate
    s, c = math.sin(wt), math.cos(wt)
    F[0, 3], F[0, 4] = s / w, -(1.0 - c) / w
    F[1, 3], F[1, 4] = (1.0 - c) / w, s / w
    F[2, 5] = dt
    F[3, 3], F[3, 4] = c, -s
    F[4, 3], F[4, 4] = s, c
    return F


def process_noise(dt: float, q_h: float, q_v: float) -> np.ndarray:
    """Process noise of a white-noise acceleration of intensities ``q_h`` (each horizontal
    axis) and ``q_v`` (vertical), m^2/s^3, over ``dt``: per axis
    ``q [[dt^3/3, dt^2/2], [dt^2/2, dt]]`` (the continuous model integrated exactly)."""
    Q = np.zeros((6, 6))
    for i, q in ((0, q_h), (1, q_h), (2, q_v)):
        Q[i, i] = q * dt**3 / 3.0
        Q[i, i + 3] = Q[i + 3, i] = q * dt**2 / 2.0
        Q[i + 3, i + 3] = q * dt
    return Q


@dataclass(frozen=True)
class Inflation:
    """Z-scores by which a region grows with its target's uncertainty.

    ``h_pos`` times the horizontal position sigma and ``v_pos`` times the vertical one
    are added to the horizontal and vertical semi-axes; ``h_vel`` and ``v_vel`` times the
    velocity sigmas, multiplied by the time to the closest approach (clipped to the
    look-ahead), likewise: the distance a velocity error of that size carries the target
    by then. Defaults: the sensor-uncertainty mitigation settings DAIDALUS documents
    (horizontal position 1.5, horizontal velocity 0.5 to 1.0: 0.75 here, vertical
    position 0.75, vertical velocity 1.5).
    """

    h_pos: float = 1.5
    h_vel: float = 0.75
    v_pos: float = 0.75
    v_vel: float = 1.5

    def __post_init__(self) -> None:
        for name in ("h_pos", "h_vel", "v_pos", "v_vel"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"Inflation.{name} must be a finite number >= 0, got {value!r}")


def _sigma_h(P2: np.ndarray) -> np.ndarray:
    """The largest standard deviation of (..., 2, 2) horizontal covariances: the major
    semi-axis of the 1-sigma error ellipse."""
    a, b, d = P2[..., 0, 0], P2[..., 0, 1], P2[..., 1, 1]
    half = 0.5 * (a + d)
    root = np.sqrt(np.maximum(0.25 * (a - d) ** 2 + b * b, 0.0))
    return np.sqrt(np.maximum(half + root, 0.0))


def inflated_semi_axes(
    semi_axes: np.ndarray,
    covariances: np.ndarray,
    z: Inflation,
    horizon_s: np.ndarray,
) -> np.ndarray:
    """Semi-axes (N, 3) grown by the uncertainty of each target's estimate.

    ``semi_axes`` (N, 3) the true regions' (a, b, c), m; ``covariances`` (N, 6, 6);
    ``horizon_s`` (N,) the time over which a velocity error counts, s (>= 0). Both
    horizontal semi-axes grow by ``h_pos sigma_hp + h_vel sigma_hv horizon`` (sigma_h the
    major semi-axis of the horizontal error ellipse), the vertical one by
    ``v_pos sigma_vp + v_vel sigma_vv horizon``. A zero covariance leaves them as they are.
    """
    axes = np.asarray(semi_axes, float)
    P = np.asarray(covariances, float)
    T = np.maximum(np.asarray(horizon_s, float), 0.0)
    grow_h = z.h_pos * _sigma_h(P[:, 0:2, 0:2]) + z.h_vel * _sigma_h(P[:, 3:5, 3:5]) * T
    grow_v = z.v_pos * np.sqrt(np.maximum(P[:, 2, 2], 0.0))
    grow_v = grow_v + z.v_vel * np.sqrt(np.maximum(P[:, 5, 5], 0.0)) * T
    out = axes.copy()
    out[:, 0] += grow_h
    out[:, 1] += grow_h
    out[:, 2] += grow_v
    return out


def predict_arcs(positions, velocities, turn_rates, dt) -> tuple[np.ndarray, np.ndarray]:
    """:func:`predict` of many targets at many times: ``positions``, ``velocities`` (n, 3),
    ``turn_rates`` (n,) rad/s, ``dt`` (K,) s; positions and velocities (K, n, 3).

    Rows whose ``|w dt|`` is below the straight-flight threshold get ``p + v dt`` (for a
    zero turn rate the constant-velocity prediction, bit for bit)."""
    P = np.asarray(positions, float).reshape(-1, 3)
    V = np.asarray(velocities, float).reshape(-1, 3)
    w = np.asarray(turn_rates, float).reshape(-1)[None, :]  # (1, n)
    t = np.asarray(dt, float).reshape(-1)[:, None]  # (K, 1)
    wt = w * t
    turning = np.abs(wt) >= _STRAIGHT
    safe_w = np.where(turning, w, 1.0)
    s, c = np.sin(wt), np.cos(wt)
    vx, vy = V[None, :, 0], V[None, :, 1]
    pos = P[None, :, :] + V[None, :, :] * t[:, :, None]
    vel = np.broadcast_to(V[None, :, :], pos.shape).copy()
    ax = (s * vx - (1.0 - c) * vy) / safe_w
    ay = ((1.0 - c) * vx + s * vy) / safe_w
    pos[..., 0] = np.where(turning, P[None, :, 0] + ax, pos[..., 0])
    pos[..., 1] = np.where(turning, P[None, :, 1] + ay, pos[..., 1])
    vel[..., 0] = np.where(turning, c * vx - s * vy, vel[..., 0])
    vel[..., 1] = np.where(turning, s * vx + c * vy, vel[..., 1])
    return pos, vel


def tangent_lines(
    p_own,
    v_own,
    positions,
    velocities,
    turn_rates,
    semi_axes,
    horizon_s: float,
    sample_s: float = ARC_SAMPLE_S,
) -> tuple[np.ndarray, np.ndarray]:
    """Straight lines that stand for turning targets in a straight-line conflict test.

    Each target ``i`` flies the arc of :func:`predict` at ``turn_rates[i]``; the own UAV
    flies on at ``v_own`` (3,) from ``p_own``. On samples ``sample_s`` apart over
    ``[0, horizon_s]`` (at most ``MAX_ARC_S``) the time ``t_i`` where the arc comes
    closest to the own UAV (in the metric scaled by ``semi_axes`` (n, 3)) is found, and
    the target is replaced by the
    line tangent to its arc there: position ``p_i(t_i) - v_i(t_i) t_i`` and velocity
    ``v_i(t_i)`` at time 0. The line is exact at ``t_i`` and off the arc by about
    ``|v_h| |w| (t - t_i)^2 / 2`` elsewhere (docs/method.md). Targets with a zero turn
    rate keep their position and velocity as given. Returns ``(positions, velocities)``
    (n, 3) each.
    """
    P = np.array(positions, float).reshape(-1, 3)
    V = np.array(velocities, float).reshape(-1, 3)
    w = np.asarray(turn_rates, float).reshape(-1)
    turning = np.flatnonzero(w != 0.0)
    if not len(turning):
        return P, V
    horizon = min(max(0.0, float(horizon_s)), MAX_ARC_S)
    k = max(1, math.ceil(horizon / sample_s - 1e-9))
    dt = np.arange(k + 1) * (horizon / k)
    Pt, Vt = P[turning], V[turning]
    pos, vel = predict_arcs(Pt, Vt, w[turning], dt)  # (K, m, 3)
    own = np.asarray(p_own, float)[None, :] + np.outer(dt, np.asarray(v_own, float))
    S = np.broadcast_to(np.asarray(semi_axes, float), P.shape)[turning]
    q = (own[:, None, :] - pos) / S[None, :, :]
    j = np.argmin(np.einsum("kmi,kmi->km", q, q), axis=0)  # (m,)
    cols = np.arange(len(turning))
    t_ref = dt[j][:, None]
    p_ref, v_ref = pos[j, cols], vel[j, cols]
    P[turning] = p_ref - v_ref * t_ref
    V[turning] = v_ref
    return P, V


class TurnRateEstimator:
    """Each target slot's turn rate from its reports: the slope of the reported heading.

    ``observe(i, t, velocity)`` takes slot ``i``'s report sampled at ``t`` (s; reports in
    sample order, a report not newer than the last is ignored). The heading
    ``atan2(vy, vx)`` is unwrapped along the reports; the turn rate (rad/s) is the
    least-squares slope of heading over time of the reports of the last ``window_s``
    seconds, at least the two latest (``window_s = 0``: the difference of the two latest
    reports, exact for noise-free reports of a constant turn; a longer window trades lag
    for noise). Below ``MIN_SPEED`` horizontal speed the heading is undefined and the
    history restarts. The vertical rate needs no estimate: it is the report's ``vz``.
    """

    MIN_SPEED = 1e-6  # m/s

    def __init__(self, n: int, window_s: float = 0.0) -> None:
        self.window = float(window_s)
        self.history: list[list[tuple[float, float]]] = [[] for _ in range(n)]
        self.rates = np.zeros(n)

    def observe(self, i: int, t: float, velocity) -> None:
        vx, vy = float(velocity[0]), float(velocity[1])
        hist = self.history[i]
        if hist and t <= hist[-1][0]:
            return
        if math.hypot(vx, vy) < self.MIN_SPEED:
            hist.clear()
            self.rates[i] = 0.0
            return
        psi = math.atan2(vy, vx)
        if hist:  # unwrap against the previous heading
            prev = hist[-1][1]
            psi = prev + math.remainder(psi - prev, 2.0 * math.pi)
        hist.append((float(t), psi))
        while len(hist) > 2 and hist[0][0] < t - self.window - 1e-9:
            hist.pop(0)
        if len(hist) < 2:
            self.rates[i] = 0.0
            return
        if len(hist) == 2:
            (t0, a0), (t1, a1) = hist
            self.rates[i] = (a1 - a0) / (t1 - t0)
            return
        ts = np.array([h[0] for h in hist])
        ps = np.array([h[1] for h in hist])
        tc = ts - ts.mean()
        self.rates[i] = float(np.dot(tc, ps - ps.mean()) / np.dot(tc, tc))
