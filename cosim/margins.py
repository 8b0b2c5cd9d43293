"""The lag-aware guidance margin: what ``guidance.margin: auto`` resolves to.

Guidance keeps the own UAV's *predicted straight path* clear of each target's ellipsoid
scaled by the margin. The real path lags behind the commanded one (first-order bank and
pitch lags ``tau``) and reacts late (commands held over the step, guidance updates,
data-link latency and sampling), so it cuts into the scaled region while it turns. The
margin must keep that cut outside the true region. Sweeps of Monte Carlo encounters
(docs/sweep.md: "The margin rule") show the cut depth scales with the own speed ``V``
and grows with the lag, while the communication step alone barely changes it. The rule
is the distance

    d = V * (C0 + C_TAU * tau + T_delay)            (m)

    tau      = max(tau_phi, tau_theta)              (s)
    T_delay  = step + 1 / guidance.rate_hz + datalink.latency_s
               + (1 / datalink.rate_hz, when the link is sampled slower than every step)

with ``C0 = 0.35 s`` and ``C_TAU = 0.3``: an upper envelope, with headroom, of the
deepest cut measured at margin 1.0 (``0.34 V`` at tau = 0.1 s to ``1.0 V`` at 3 s, the
same at steps 0.01 to 0.1 s; docs/sweep.md has the data). With it, no resolvable
encounter (cosim.lookahead.resolvability's criterion) intruded in the verification sweeps. And
the semi-axis factor that moves the scaled surface at least ``d`` away from the true one
everywhere (the gap between an ellipsoid and its scaled copy is smallest along its
shortest semi-axis, ``(margin - 1) * s_min``):

    margin = 1 + d / s_min,   s_min = the smallest semi-axis of any target,

clipped to [1, 10] (the range ``guidance.margin`` accepts). Without targets it is 1.
"""

from __future__ import annotations

import math

from cosim.scenario import Scenario

__all__ = [
    "C0_S",
    "C_TAU",
    "MAX_MARGIN",
    "auto_margin",
    "delay_s",
    "lag_clearance_m",
    "scenario_margin",
]

C0_S = 0.35  # s: cut depth / V with (almost) no lag
C_TAU = 0.3  # s per s of actuator lag
MAX_MARGIN = 10.0  # the largest factor guidance.margin accepts


def delay_s(scn: Scenario) -> float:
    """Pure delays between a change of geometry and a command: step, guidance period,
    data-link latency and (when sampled slower than every step) its period, s."""
    h = scn.step_s
    t = h + scn.guidance_every * h + scn.latency_steps * h
    if scn.datalink_every > 1:
        t += scn.datalink_every * h
    return t


def lag_clearance_m(scn: Scenario) -> float:
    """The distance ``d`` (m) the rule asks the scaled surface to keep from the true one."""
    tau = max(scn.tau_phi_s, scn.tau_theta_s)
    return scn.speed * (C0_S + C_TAU * tau + delay_s(scn))


def auto_margin(scn: Scenario) -> float:
    """Semi-axis scale factor for ``scn`` by the lag-aware rule (module notes)."""
    if not scn.targets:
        return 1.0
    s_min = min(float(min(t.semi_axes)) for t in scn.targets)
    margin = 1.0 + lag_clearance_m(scn) / s_min
    if not math.isfinite(margin):
        return MAX_MARGIN
    return min(MAX_MARGIN, max(1.0, margin))


def scenario_margin(scn: Scenario) -> float:
    """The semi-axis scale factor guidance uses (``margin: auto`` resolved)."""
    if scn.margin == "auto":
        return auto_margin(scn)
    return float(scn.margin)


def report_age_s(scn: Scenario) -> float:
    """The oldest a target report can be when guidance uses it: the data-link latency
    plus, when the link samples slower than every step, its period, s."""
    h = scn.step_s
    age = scn.latency_steps * h
    if scn.datalink_every > 1:
        age += scn.datalink_every * h
    return age


def scenario_warnings(scn: Scenario, margin: float) -> tuple[str, ...]:
    """Configurations that are knowingly unsafe, one sentence each (the run's warnings).

    Without dead-reckoning (``datalink.extrapolate: false``) guidance sees each target
    where it was when reported; a target that moves farther than the margin's gap
    ``(margin - 1) s_min`` during the report's age can be entered although guidance
    keeps its old position clear.
    """
    out = []
    age = report_age_s(scn)
    if not scn.datalink_extrapolate and age > 0:
        for tgt in scn.targets:
            moved = float(math.hypot(*tgt.velocity)) * age
            gap = (margin - 1.0) * float(min(tgt.semi_axes))
            if moved > gap:
                out.append(
                    f"target {tgt.name}: its reports are up to {age:g} s old and it moves "
                    f"{moved:.0f} m in that time, more than the margin's {gap:.0f} m, and "
                    "datalink.extrapolate is false: set it true (dead-reckoning) or raise "
                    "guidance.margin"
                )
    return tuple(out)
