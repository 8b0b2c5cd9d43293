"""Surveillance report errors: what a data link adds to the true target state, seeded.

A link (``datalink:`` in a scenario) samples every target at its rate and delivers each
report after its latency (:class:`cosim.master.DataLink`). :class:`ReportErrors` says
what it gets wrong: per axis a position error (``sigma_h_m`` east and north each,
``sigma_v_m`` up) and a velocity error (``sigma_vel_h_mps``, ``sigma_vel_v_mps``), each
zero-mean Gaussian and, with ``correlation_s`` > 0, a first-order Gauss-Markov process
of that time constant (stationary at the sigma given; 0: white, independent from report
to report); a report is missed with probability ``p_miss``. A target may have its own
figures (``targets[i].report_errors``).

:class:`ErrorSource` draws them from one numpy ``Generator`` seeded by the scenario's
seed, one draw per sample of every target slot whether it is visible or not, so the
same scenario and seed give the same reports (and the same bytes in the log).

Presets (``datalink.preset``), with where their figures come from (docs/surveillance.md):

``noise_free``  no errors, no misses; the rate and latency as given (the default link)
``adsb``        an ADS-B-like link: 1 Hz, 0.5 s latency, position sigma 37.5 m east and
                north each and 30.48 m (100 ft) up, velocity sigma 1.25 m/s east and north
                each: the ownship figures of NASA DAIDALUS's sensor-uncertainty example
                scenario ``H1_SUM.daa``; vertical velocity sigma 1.0 m/s (that file's
                intruder rows give 0.86 to 1.46 m/s); white errors, no misses
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

__all__ = ["PRESETS", "ErrorSource", "ReportErrors", "preset"]


@dataclass(frozen=True)
class ReportErrors:
    """The errors of one target's reports (SI: m, m/s, s; ``p_miss`` a probability)."""

    sigma_h_m: float = 0.0
    sigma_v_m: float = 0.0
    sigma_vel_h_mps: float = 0.0
    sigma_vel_v_mps: float = 0.0
    correlation_s: float = 0.0
    p_miss: float = 0.0

    def __post_init__(self) -> None:
        for name in ("sigma_h_m", "sigma_v_m", "sigma_vel_h_mps", "sigma_vel_v_mps"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value!r}")
        if not (math.isfinite(self.correlation_s) and self.correlation_s >= 0):
            raise ValueError(f"correlation_s must be >= 0, got {self.correlation_s!r}")
        if not 0.0 <= self.p_miss <= 1.0:
            raise ValueError(f"p_miss must lie in [0, 1], got {self.p_miss!r}")

    @property
    def sigmas(self) -> np.ndarray:
        """Per-axis standard deviations of ``[x, y, z, vx, vy, vz]`` (6,)."""
        h, v = self.sigma_h_m, self.sigma_v_m
        vh, vv = self.sigma_vel_h_mps, self.sigma_vel_v_mps
        return np.array([h, h, v, vh, vh, vv])

    @property
    def noisy(self) -> bool:
        """True when the reports differ from the true states or may be missed."""
        return bool(np.any(self.sigmas > 0)) or self.p_miss > 0

    def scaled(self, factor: float) -> ReportErrors:
        """The same errors with every sigma times ``factor`` (the study's error level)."""
        return replace(
            self,
            sigma_h_m=self.sigma_h_m * factor,
            sigma_v_m=self.sigma_v_m * factor,
            sigma_vel_h_mps=self.sigma_vel_h_mps * factor,
            sigma_vel_v_mps=self.sigma_vel_v_mps * factor,
        )

    @property
    def covariance(self) -> np.ndarray:
        """The 6x6 covariance of one report's error (diagonal)."""
        return np.diag(self.sigmas**2)


#: name -> (rate_hz or None, latency_s or None, errors); None keeps the scenario's value
PRESETS: dict[str, tuple[float | None, float | None, ReportErrors]] = {
    "noise_free": (None, None, ReportErrors()),
    "adsb": (
        1.0,
        0.5,
        ReportErrors(
            sigma_h_m=37.5,
            sigma_v_m=30.48,
            sigma_vel_h_mps=1.25,
            sigma_vel_v_mps=1.0,
        ),
    ),
}


def preset(name: str) -> tuple[float | None, float | None, ReportErrors]:
    """The preset called ``name`` (KeyError naming the presets there are)."""
    try:
        return PRESETS[name]
    except KeyError:
        raise KeyError(
            f"unknown preset {name!r} (accepted: {', '.join(sorted(PRESETS))})"
        ) from None


class ErrorSource:
    """Seeded report errors for N target slots sampled every ``period_s`` seconds.

    ``errors`` one :class:`ReportErrors` per slot; ``seed`` the scenario's seed. Call
    :meth:`draw` once per sample, in sample order.
    """

    def __init__(self, errors: tuple[ReportErrors, ...], period_s: float, seed: int) -> None:
        self.errors = tuple(errors)
        n = len(self.errors)
        # a stream of its own (the paper mode's perturbation uses the seed too)
        self.rng = np.random.default_rng(np.random.SeedSequence([int(seed), 26]))
        self.sigma = np.array([e.sigmas for e in self.errors]).reshape(n, 6)
        self.p_miss = np.array([e.p_miss for e in self.errors], float)
        tau = np.array([e.correlation_s for e in self.errors], float)
        # Gauss-Markov: e_k = a e_{k-1} + sqrt(1 - a^2) sigma w_k, stationary at sigma
        self.a = np.where(tau > 0, np.exp(-period_s / np.where(tau > 0, tau, 1.0)), 0.0)
        self.b = np.sqrt(1.0 - self.a**2)
        self.state: np.ndarray | None = None  # the previous error (N, 6)

    def draw(self) -> tuple[np.ndarray, np.ndarray]:
        """``(error (N, 6), missed (N,) bool)`` of the next sample."""
        n = len(self.errors)
        w = self.rng.standard_normal((n, 6)) * self.sigma
        u = self.rng.random(n)
        if self.state is None:
            err = w  # the first sample: drawn from the stationary distribution
        else:
            err = self.a[:, None] * self.state + self.b[:, None] * w
        self.state = err
        return err, u < self.p_miss
