"""The state estimator of each target: Kalman filters from filterpy on guidance's models.

What guidance knows of a target comes from its reports; with ``datalink.estimator`` on,
each target slot has a filter that takes the reports in sample order and gives guidance
the estimate predicted to the guidance step's time, with its covariance:

``kalman``  one linear Kalman filter, constant velocity (``filterpy.kalman.KalmanFilter``)
``imm``     an interacting multiple model (``filterpy.kalman.IMMEstimator``) of three such
            filters: constant velocity, and coordinated turns at +TURN_RATE and -TURN_RATE
            (3 deg/s, the standard-rate turn) with the vertical rate held

The state is ``[x, y, z, vx, vy, vz]`` (ENU, SI); a report measures all six
(``H = I``, ``R`` the link's error covariance of that target). The models' transition
matrices and process noise are guidance's own (:mod:`guidance.prediction`): what the
filter assumes a target does and what guidance predicts it to do are one definition.
Process noise: a white-noise acceleration of intensity ``q_h`` (each horizontal axis) and
``q_v`` (vertical) in each mode (defaults ``Q_H``, ``Q_V``; ``datalink.estimator`` may
give others).

Why filterpy: one small library (numpy and scipy) whose KalmanFilter and IMMEstimator are
the textbook algorithms (Labbe's "Kalman and Bayesian Filters in Python"), a few
microseconds of Python a call, with its 2.0 release maintained again; Stone Soup is a
whole tracking framework (data association, initiators, deleters, its own state types)
far larger than a per-slot filter with known association needs.

The filters are started from the first report (``x = z``, ``P = R``, a floor of
``R_FLOOR`` on each variance so a noise-free link still gives a proper covariance).
"""

from __future__ import annotations

import math

import numpy as np

from guidance.prediction import TargetEstimate, process_noise, transition

__all__ = [
    "ESTIMATORS",
    "Q_H",
    "Q_V",
    "R_FLOOR",
    "STAY",
    "TURN_RATE",
    "TargetFilter",
]

ESTIMATORS = ("off", "kalman", "imm")
#: turn rate of the IMM's turning modes, rad/s (3 deg/s: a standard-rate turn)
TURN_RATE = math.radians(3.0)
#: white-noise acceleration intensities of every mode, m^2/s^3
Q_H = 0.05
Q_V = 0.02
#: smallest variance a report is given, (m or m/s)^2
R_FLOOR = 1e-4
# IMM mode switching per report: stay with 0.95, go to each other mode with 0.025
STAY = 0.95


class TargetFilter:
    """The estimator of one target slot: ``kind`` "kalman" or "imm", ``R`` (6, 6) the
    report error covariance, ``q_h``, ``q_v`` the process noise intensities."""

    def __init__(self, kind: str, R: np.ndarray, q_h: float = Q_H, q_v: float = Q_V) -> None:
        if kind not in ESTIMATORS[1:]:
            raise ValueError(f"estimator must be one of {', '.join(ESTIMATORS[1:])}, got {kind!r}")
        # filterpy (and the scipy.stats it imports) only when a run has an estimator:
        # importing it costs about a second, which every other run would pay
        from filterpy.kalman import IMMEstimator

        self.kind = kind
        self.q_h, self.q_v = float(q_h), float(q_v)
        self.R = np.asarray(R, float) + R_FLOOR * np.eye(6)
        self.rates = (0.0,) if kind == "kalman" else (0.0, TURN_RATE, -TURN_RATE)
        self.filters = [self._kf() for _ in self.rates]
        self.imm = None
        if kind == "imm":
            m = len(self.rates)
            M = np.full((m, m), (1.0 - STAY) / (m - 1))
            np.fill_diagonal(M, STAY)
            mu = np.array([0.8, 0.1, 0.1])
            self.imm = IMMEstimator(self.filters, mu, M)
        self.t: float | None = None  # the time of the state (the latest report's sample)

    def _kf(self):
        from filterpy.kalman import KalmanFilter

        kf = KalmanFilter(dim_x=6, dim_z=6)
        kf.H = np.eye(6)
        kf.R = self.R.copy()
        return kf

    def update(self, t: float, z: np.ndarray) -> None:
        """Take the report ``z`` (6,) sampled at ``t`` (reports come in sample order)."""
        z = np.asarray(z, float)
        if self.t is None:  # the first report starts the filter
            for kf in self.filters:
                kf.x = z.reshape(6, 1).copy()
                kf.P = self.R.copy()
            if self.imm is not None:
                self.imm.x = self.filters[0].x.copy()
                self.imm.P = self.filters[0].P.copy()
            self.t = t
            return
        dt = t - self.t
        for kf, w in zip(self.filters, self.rates, strict=True):
            kf.F = transition(dt, w)
            kf.Q = process_noise(dt, self.q_h, self.q_v)
        if self.imm is None:
            kf = self.filters[0]
            kf.predict()
            kf.update(z)
        else:
            self.imm.predict()
            self.imm.update(z)
        self.t = t

    def estimate(self, t: float) -> TargetEstimate:
        """The estimate predicted to ``t`` (the filter itself is not changed)."""
        dt = t - self.t
        Q = process_noise(dt, self.q_h, self.q_v)
        if self.imm is None:
            kf = self.filters[0]
            F = transition(dt)
            x = F @ kf.x[:, 0]
            P = F @ kf.P @ F.T + Q
            return TargetEstimate(t, x[:3], x[3:], 0.5 * (P + P.T), 0.0)
        mu = self.imm.M.T @ self.imm.mu  # the modes' probabilities after the switch
        xs, Ps = [], []
        for kf, w in zip(self.filters, self.rates, strict=True):
            F = transition(dt, w)
            xs.append(F @ kf.x[:, 0])
            Ps.append(F @ kf.P @ F.T + Q)
        x = sum(m * xj for m, xj in zip(mu, xs, strict=True))
        P = sum(m * (Pj + np.outer(xj - x, xj - x)) for m, xj, Pj in zip(mu, xs, Ps, strict=True))
        w = float(sum(m * r for m, r in zip(mu, self.rates, strict=True)))
        return TargetEstimate(t, x[:3], x[3:], 0.5 * (P + P.T), w)
