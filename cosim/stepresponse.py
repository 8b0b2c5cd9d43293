"""The tracker's step response flown on the real plant FMU, beside its linear model.

`fmu_step_response` builds (or finds) the built-in plant FMU, starts it in straight and
level flight, and steps the heading and flight-path references by a small angle at
``t = 0``; the real `guidance.tracker.Tracker` (its reference path included) closes the
loop at the communication step of the gains, as the master does. `linear_step_response`
is the same step through `guidance.design.loops` (without the rate estimate, as the
tracker takes a step).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.scenario import parse_scenario
from cosim.slaves.factory import builtin_plant
from guidance.design import loops
from guidance.gains import TrackerGains
from guidance.tracker import Tracker

__all__ = ["StepResponse", "fmu_step_response", "linear_step_response"]


@dataclass(frozen=True)
class StepResponse:
    """Heading and flight-path angle after a reference step at ``t = 0``, rad."""

    t: np.ndarray  # (K,) s
    psi: np.ndarray  # (K,) heading change
    theta: np.ndarray  # (K,) flight-path angle


def fmu_step_response(
    gains: TrackerGains,
    *,
    step_rad: float = math.radians(2.0),
    duration_s: float = 20.0,
    fmi_version: int = 2,
    bank_limit_deg: float = 60.0,
    pitch_limit_deg: float = 45.0,
) -> StepResponse:
    """Fly a step of ``step_rad`` in heading and flight path on the built-in plant FMU."""
    V = float(gains.speed_mps)
    scn = parse_scenario(
        {
            "name": "step",
            "plant": {"fmi_version": fmi_version},
            "ownship": {
                "position_m": [0.0, 0.0, 1000.0],
                "velocity_mps": [V, 0.0, 0.0],
                "tau_phi_s": gains.tau_phi_s,
                "tau_theta_s": gains.tau_theta_s,
                "bank_limit_deg": bank_limit_deg,
                "pitch_limit_deg": pitch_limit_deg,
            },
            "guidance": {"mode": "off"},
            "simulation": {"step_s": gains.step_s, "duration_s": duration_s},
            "log": {"mcap": False},
        },
        origin="step response",
    )
    plant = builtin_plant(scn)
    tracker = Tracker(gains, scn.bank_limit_rad, scn.pitch_limit_rad)
    n = scn.n_steps
    t = scn.start_s + np.arange(n + 1) * scn.step_s
    psi = np.empty(n + 1)
    theta = np.empty(n + 1)
    plant.setup(scn)
    try:
        for k in range(n + 1):
            own, _ = plant.read()
            psi[k], theta[k] = float(own[6]), float(own[7])
            if k == n:
                break
            phi_com, theta_com = tracker.command_angles(
                step_rad, step_rad, psi[k], theta[k], float(own[8]), float(own[9])
            )
            plant.write(phi_com, theta_com)
            plant.do_step(float(t[k]), scn.step_s)
    finally:
        plant.terminate()
    return StepResponse(t, psi, theta)


def linear_step_response(
    gains: TrackerGains, *, step_rad: float = math.radians(2.0), duration_s: float = 20.0
) -> StepResponse:
    """The same step through the linear loops (``guidance.design.loops``)."""
    import control

    lp = loops(gains, rate_estimate=False)
    n = round(duration_s / gains.step_s)
    t = np.arange(n + 1) * gains.step_s
    psi = np.squeeze(control.step_response(lp.heading.closed_loop, t).outputs) * step_rad
    theta = np.squeeze(control.step_response(lp.flight_path.closed_loop, t).outputs) * step_rad
    return StepResponse(t, np.asarray(psi), np.asarray(theta))
