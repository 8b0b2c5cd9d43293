"""The built-in controller: guidance and the tracker in Python, in the master's process.

A thin :class:`cosim.controller.base.Controller` over `guidance.flight.FlightComputer`
with the scenario's settings (mode, guidance rate, look-ahead, margin, limits, the
nominal direction or goal, the targets' semi-axes) and the tracker gains the run was
given. The exported controller FMU runs the same FlightComputer.

With ``guidance.verify: plant | model`` and the run's plant and data link given, each
guidance decision goes through the plant-verified look-ahead (:mod:`cosim.lookahead.verify`)
before it is flown: the verifier may replace it (another margin, the tracker without
its rate estimate, an escape manoeuvre whose held commands then come from its
:class:`cosim.lookahead.verify.Pilot`). The FlightComputer stays pure (no plant, no fmpy): the
verifier sits here, between it and the master.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

import guidance
from cosim import regions
from cosim.controller.base import GuidanceUpdate
from cosim.lookahead.verify import Verifier, make_verifier
from cosim.scenario import Scenario
from guidance.flight import FlightComputer
from guidance.gains import TrackerGains
from guidance.prediction import TargetPicture
from guidance.resolution import clear_test

__all__ = ["GuardPlan", "PythonController", "flight_computer"]


class GuardPlan(NamedTuple):
    """The step kernel guard's inputs (`PythonController.guard_plan`), plain floats."""

    n: list[float]  # the unit nominal direction
    V: float  # own speed, m/s
    look: float  # the look-ahead, s
    every: int  # the guidance period, steps
    s: list[float]  # each known target's margined semi-axes (3 each), m
    g_max: float  # the flight-path envelope (the pitch limit), rad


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
        inflation=scn.inflation,
        orientations=regions.controller_orientations(scn.targets),
    )


class PythonController:
    """Guidance and tracker in Python: what ``cosim run`` flies without ``controller.fmu``.

    ``plant`` and ``link`` (the master's plant and `cosim.master.DataLink`) let it fly
    ``guidance.verify``'s look-ahead; without them, or with ``verify: off``, it flies
    guidance's decisions as they are.
    """

    name = "builtin"
    guidance_note = None

    def __init__(
        self,
        scn: Scenario,
        gains: TrackerGains,
        margin: float,
        *,
        plant: object | None = None,
        link: object | None = None,
    ) -> None:
        self.scn = scn
        self.gains = gains
        self.margin = margin
        self.plant = plant
        self.link = link
        self.provenance: dict[str, str] = {}
        self._build(scn)

    def _build(self, scn: Scenario) -> None:
        self.fc = flight_computer(scn, self.gains, self.margin)
        self.verifier: Verifier | None = None
        if self.plant is not None and self.link is not None:
            self.verifier = make_verifier(scn, self.plant, self.fc, self.margin)
        v = self.verifier
        self.verify = "off" if v is None else v.mode  # the look-ahead flown
        # while no target is known, guide answers the fixed nominal with no decision
        # until the data link's next update changes that (`next_guidance`); a goal, a
        # look-ahead or an uncertain link's picture make every guidance step count
        self._idle = (
            v is None
            and self.fc.goal is None
            and self.link is not None
            and getattr(self.link, "cov", None) is None
        )
        self.notes: tuple[str, ...] = () if v is None else v.notes

    def setup(self, scenario: Scenario) -> None:
        """A fresh flight computer (integrators, reference history, goal state) and
        verifier."""
        self._build(scenario)

    def guide(
        self, k: int, t: float, own: np.ndarray, reports: np.ndarray, known: np.ndarray
    ) -> GuidanceUpdate | None:
        fc, v = self.fc, self.verifier
        reached = fc.goal_reached_k
        if v is not None:  # the margin the last verification chose
            fc.margin = v.margin
        cov = None if self.link is None else getattr(self.link, "cov", None)
        turns = None if self.link is None else getattr(self.link, "turn_estimates", None)
        if not fc.guide(k, own, reports, known, cov, turns):
            return None
        report = None
        if v is not None and fc.decision is not None:  # fly the plan ahead first
            args, common = fc.plan_inputs
            dec, report = v.check(
                k, t, own.tolist(), fc.decision, args, common, self.link, fc.held_nominal
            )
            if dec is not fc.decision:
                fc.replace_decision(dec)
        picture = None
        if cov is not None:  # what guidance knew of each target (the log's /estimates)
            picture = TargetPicture(
                t, reports.copy(), cov.copy(), self.link.turn_rates.copy(), known.copy(),
                np.array(fc.axes_used, float),
            )  # fmt: skip
        return GuidanceUpdate(
            fc.decision, fc.direction, reached != fc.goal_reached_k, report, picture
        )

    def guard_plan(self) -> GuardPlan | None:
        """What the step kernel's guard needs to fly through the guidance steps after
        the latest one itself (cosim.kernel.loop), or None: exact mode, a fixed nominal,
        the regions aligned, no look-ahead to fly; its targets are those guidance knew
        at the latest step (their number is that of ``s`` over 3). The guard then
        decides every later guidance step that `guidance.resolution.clear_test`'s
        inputs decide: "clear" while the nominal direction's line stays clear of every
        region, and with exact mode's search compiled the avoiding answers of its fast
        paths (`guidance.single.one_target` for one target, the compiled resolution for
        more) that lie inside the flight-path envelope."""
        fc = self.fc
        dec = fc.decision
        if self.verifier is not None or fc.mode != "exact" or fc.goal is not None:
            return None
        if fc.rotations is not None or dec is None or fc.plan_inputs is None:
            return None
        args, common = fc.plan_inputs
        if set(common) != {"look_ahead_s", "margin", "current"}:
            return None  # a turning prediction or oriented regions
        got = clear_test(*args, **common)  # on the targets known
        if got is None:
            return None
        n, V, look, s = got
        return GuardPlan(n, V, look, fc.every, s, fc.pitch_limit)

    def adopt(self, dec: guidance.Decision) -> None:
        """Fly ``dec``, a decision the step kernel's guard took at a guidance step
        (what `guide` would have decided there)."""
        self.fc.replace_decision(dec)

    def next_guidance(self, k: int) -> int | None:
        """The first step after ``k`` on which `guide` may return a decision, or None: not
        before the data link's next update (guidance is off, or no target is known yet
        and the nominal is fixed: every guidance step up to then would answer the
        nominal with no decision, which the log does not record); between the two the
        master holds the direction."""
        fc = self.fc
        if fc.mode == "off" or (self._idle and not self.link.known.any()):
            return None
        return (k // fc.every + 1) * fc.every

    def command(self, own: list[float]) -> tuple[float, float]:
        if self.verifier is not None:  # the tracker, or an escape's held commands
            return self.verifier.pilot.command(
                self.fc.held_direction, own[6], own[7], own[8], own[9]
            )
        return self.fc.command(own[6], own[7], own[8], own[9])

    def terminate(self) -> None:
        pass
