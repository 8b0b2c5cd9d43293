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
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cosim.inputs import short_repr
from guidance.prediction import Inflation

__all__ = [
    "PRESETS",
    "ErrorSource",
    "EstimatorSpec",
    "InflationSpec",
    "ReportErrors",
    "ReportErrorsSpec",
    "errors_over",
    "estimator_of",
    "estimator_value",
    "inflation_of",
    "inflation_value",
    "link_figures",
    "preset",
]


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


# -- the scenario's keys (cosim.scenario validates them with these models) ---------------

Sigma = Annotated[float, Field(ge=0, le=1e9, allow_inf_nan=False, strict=True)]
Probability = Annotated[float, Field(ge=0, le=1, allow_inf_nan=False, strict=True)]
Seconds = Annotated[float, Field(ge=0, le=1e9, allow_inf_nan=False, strict=True)]
ZScore = Annotated[float, Field(ge=0, le=100, allow_inf_nan=False, strict=True)]
Accel = Annotated[float, Field(gt=0, le=1e6, allow_inf_nan=False, strict=True)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ReportErrorsSpec(_Strict):
    """``datalink.errors`` and ``targets[i].report_errors``: a key left out keeps the
    link's value (for a target) or the preset's (for the link)."""

    sigma_h_m: Sigma | None = None
    sigma_v_m: Sigma | None = None
    sigma_vel_h_mps: Sigma | None = None
    sigma_vel_v_mps: Sigma | None = None
    correlation_s: Seconds | None = None
    p_miss: Probability | None = None


class InflationSpec(_Strict):
    """``guidance.inflation``: z-scores of the regions' growth (guidance.prediction.Inflation)."""

    h_pos_z: ZScore = 1.5
    h_vel_z: ZScore = 0.75
    v_pos_z: ZScore = 0.75
    v_vel_z: ZScore = 1.5


class EstimatorSpec(_Strict):
    """``datalink.estimator``: the state estimator (cosim.estimation), its process noise."""

    model: Literal["kalman", "imm"]
    accel_noise_h_m2ps3: Accel = 0.05
    accel_noise_v_m2ps3: Accel = 0.02


def inflation_value(value: Any) -> Any:
    """``guidance.inflation`` as its model takes it: off (None), on (the defaults) or a
    mapping; ValueError for anything else. YAML 1.1 reads bare on/off as booleans."""
    if value is False or value == "off" or value is None:
        return None
    if value is True or value == "on":
        return {}
    if not isinstance(value, dict):
        raise ValueError(
            f"give off, on (the default z-scores) or a mapping of h_pos_z, h_vel_z, "
            f"v_pos_z, v_vel_z (got {short_repr(value)})"
        )
    return value


def estimator_value(value: Any) -> Any:
    """``datalink.estimator`` as its model takes it: off (None), kalman, imm or a mapping."""
    if value is False or value == "off" or value is None:
        return None
    if value in ("kalman", "imm"):
        return {"model": value}
    if not isinstance(value, dict):
        raise ValueError(
            f"give off, kalman, imm or a mapping {{model: kalman | imm, "
            f"accel_noise_h_m2ps3, accel_noise_v_m2ps3}} (got {short_repr(value)})"
        )
    return value


def errors_over(base: ReportErrors, spec: ReportErrorsSpec | None) -> ReportErrors:
    """``base`` with the keys ``spec`` gives (validated by the spec already)."""
    if spec is None:
        return base
    given = {k: getattr(spec, k) for k in spec.model_fields_set if getattr(spec, k) is not None}
    return replace(base, **given)


def inflation_of(spec: InflationSpec | None) -> Inflation | None:
    """The guidance.prediction.Inflation of ``guidance.inflation`` (None: off)."""
    if spec is None:
        return None
    return Inflation(spec.h_pos_z, spec.h_vel_z, spec.v_pos_z, spec.v_vel_z)


def link_figures(spec) -> tuple[float | None, float, ReportErrors]:
    """``(rate_hz, latency_s, errors)`` of a ``datalink`` section (cosim.scenario's
    DataLinkSpec): the preset's figures where the section gives none, its ``errors``
    keys over them (``error_scale`` is applied per target, after a target's own keys)."""
    rate_hz, latency_s, errors = spec.rate_hz, spec.latency_s, ReportErrors()
    if spec.preset is not None:
        p_rate, p_latency, errors = PRESETS[spec.preset]
        if "rate_hz" not in spec.model_fields_set and p_rate is not None:
            rate_hz = p_rate
        if "latency_s" not in spec.model_fields_set and p_latency is not None:
            latency_s = p_latency
    return rate_hz, latency_s, errors_over(errors, spec.errors)


def estimator_of(spec: EstimatorSpec | None) -> tuple[str, tuple[float, float]]:
    """``(model, (q_h, q_v))`` of ``datalink.estimator`` ("off" when None)."""
    if spec is None:
        return "off", (0.05, 0.02)
    return spec.model, (spec.accel_noise_h_m2ps3, spec.accel_noise_v_m2ps3)


def scenario_fields(link_errors: ReportErrors, dl: Any, gd: Any, targets: Any) -> dict[str, Any]:
    """The Scenario's surveillance fields from the link's errors, the ``datalink`` and
    ``guidance`` sections and the targets' specs: one ReportErrors per target (the
    link's, the target's own keys over it, times ``datalink.error_scale``), the
    estimator and its noise, the inflation, the preset's name."""
    estimator, noise = estimator_of(dl.estimator)
    return {
        "report_errors": tuple(
            errors_over(link_errors, t.report_errors).scaled(dl.error_scale) for t in targets
        ),
        "estimator": estimator,
        "estimator_noise": noise,
        "inflation": inflation_of(gd.inflation),
        "datalink_preset": dl.preset,
    }
