"""The built-in controller: guidance and the tracker in Python, in the master's process.

A thin :class:`cosim.controller.base.Controller` over `guidance.flight.FlightComputer`
with the scenario's settings (mode, guidance rate, look-ahead, margin, limits, the
nominal direction or goal, the targets' semi-axes) and the tracker gains the run was
given. The exported controller FMU runs the same FlightComputer.
"""

from __future__ import annotations

import numpy as np

from cosim.controller.base import GuidanceUpdate
from cosim.scenario import Scenario
from guidance.flight import FlightComputer
from guidance.gains import TrackerGains

__all__ = ["PythonController", "flight_computer"]


def flight_computer(scn: Scenario, gains: TrackerGains, margin: float) -> FlightComputer:
    """The FlightComputer for a scenario, with these gains and this (resolved) margin."""
    return FlightComputer(
        gains,
        speed_mps=scn.speed,
        semi_axes=np.array([t.semi_axes for t in scn.targets]).reshape(-1, 3),
        margin=margin,
        mode=scn.guidance_mode,
        guidance_every=scn.guidance_every,
        look_ahead_s=scn.look_ahead_s,
        bank_limit_rad=scn.bank_limit_rad,
        pitch_limit_rad=scn.pitch_limit_rad,
        nominal_direction=scn.nominal_direction,
        start_velocity=scn.velocity,
        goal=scn.goal,
        goal_capture_m=scn.goal_capture_m,
        seed=scn.seed,
    )


class PythonController:
    """Guidance and tracker in Python: what ``cosim run`` flies without ``controller.fmu``."""

    name = "builtin"
    guidance_note = None

    def __init__(self, scn: Scenario, gains: TrackerGains, margin: float) -> None:
        self.scn = scn
        self.gains = gains
        self.margin = margin
        self.provenance: dict[str, str] = {}
        self.fc = flight_computer(scn, gains, margin)

    def setup(self, scenario: Scenario) -> None:
        """A fresh flight computer (integrators, reference model, goal state)."""
        self.fc = flight_computer(scenario, self.gains, self.margin)

    def guide(
        self, k: int, t: float, own: np.ndarray, reports: np.ndarray, known: np.ndarray
    ) -> GuidanceUpdate | None:
        fc = self.fc
        reached = fc.goal_reached_k
        if not fc.guide(k, own, reports, known):
            return None
        return GuidanceUpdate(fc.decision, fc.direction, reached != fc.goal_reached_k)

    def command(self, own: list[float]) -> tuple[float, float]:
        return self.fc.command(own[6], own[7], own[8], own[9])

    def terminate(self) -> None:
        pass
