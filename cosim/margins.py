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
encounter (cosim.encounters' criterion) intruded in the verification sweeps. And
the semi-axis factor that moves the scaled surface at least ``d`` away from the true one
everywhere (the gap between an ellipsoid and its scaled copy is smallest along its
shortest semi-axis, ``(margin - 1) * s_min``):

    margin = 1 + d / s_min,   s_min = the smallest semi-axis of any target,

clipped to [1, 10] (the range ``guidance.margin`` accepts). Without targets it is 1.
"""

from __future__ import annotations

import math

C0_S = 0.35  # s: cut depth / V with (almost) no lag
C_TAU = 0.3  # s per s of actuator lag
MAX_MARGIN = 10.0  # the largest factor guidance.margin accepts


def delay_s(scn) -> float:
    """Pure delays between a change of geometry and a command: step, guidance period,
    data-link latency and (when sampled slower than every step) its period, s."""
    h = scn.step_s
    t = h + scn.guidance_every * h + scn.latency_steps * h
    if scn.datalink_every > 1:
        t += scn.datalink_every * h
    return t


def lag_clearance_m(scn) -> float:
    """The distance ``d`` (m) the rule asks the scaled surface to keep from the true one."""
    tau = max(scn.tau_phi_s, scn.tau_theta_s)
    return scn.speed * (C0_S + C_TAU * tau + delay_s(scn))


def auto_margin(scn) -> float:
    """Semi-axis scale factor for ``scn`` by the lag-aware rule (module notes)."""
    if not scn.targets:
        return 1.0
    s_min = min(float(min(t.semi_axes)) for t in scn.targets)
    margin = 1.0 + lag_clearance_m(scn) / s_min
    if not math.isfinite(margin):
        return MAX_MARGIN
    return min(MAX_MARGIN, max(1.0, margin))


# --------------------------------------------------------------------------- calibration


def calibration_cases(
    n: int = 80,
    seed: int = 101,
    taus=(0.1, 0.5, 1.0, 2.0),
    steps=(0.02, 0.1),
    clearances_s=(0.15, 0.3, 0.5, 0.7, 1.0),
    *,
    duration_s: float = 40.0,
    lead_s=(0.5, 15.0),
):
    """Sweep cases that measure the margin needed for zero intrusion (docs/sweep.md).

    ``n`` mixed encounters (detection leads drawn from ``lead_s``, CPAs at 55..75 % of
    the run), each flown at every tau (both lags), step and clearance ``c`` (s), with
    the fixed margin ``1 + V c / s_min`` of that encounter: the rule's form with ``c``
    in place of ``C0 + C_TAU tau + T_delay``. Run them with
    ``cosim.sweep.run_cases(..., assess=True)`` and read the answer with
    :func:`needed_clearance`.
    """
    import itertools

    from cosim.encounters import KINDS, EncounterConfig, generate_many
    from cosim.sweep import Case

    cfg = EncounterConfig(duration_s=duration_s, lead_s=tuple(lead_s), cpa_fraction=(0.55, 0.75))
    cases = []
    for enc in generate_many(KINDS, n, seed, cfg):
        V, s_min = enc.labels["own_speed_mps"], enc.labels["min_semi_axis_m"]
        for tau, h, c in itertools.product(taus, steps, clearances_s):
            margin = round(min(MAX_MARGIN, 1.0 + V * c / s_min), 6)
            over = {
                "ownship.tau_phi_s": tau,
                "ownship.tau_theta_s": tau,
                "simulation.step_s": h,
                "guidance.margin": margin,
            }
            labels = dict(enc.labels, tau=tau, step=h, c=c)
            cases.append(Case(len(cases), labels, enc.scenario, over))
    return cases


def needed_clearance(rows) -> dict[tuple[float, float], dict]:
    """Per (tau, step): the smallest tested ``c`` from which on no resolvable encounter
    intruded (``None`` if even the largest did), with the counts behind it."""
    table: dict[tuple[float, float], dict[float, tuple[int, int]]] = {}
    for r in rows:
        if r.get("status") != "ok":
            continue
        cell = table.setdefault((r["tau"], r["step"]), {})
        res, bad = cell.get(r["c"], (0, 0))
        if r.get("resolvable") is True:
            res += 1
            bad += 1 if r.get("intruded") is True else 0
        cell[r["c"]] = (res, bad)
    out = {}
    for key, cell in sorted(table.items()):
        cs = sorted(cell)
        need = None
        for i, c in enumerate(cs):
            if all(cell[x][1] == 0 for x in cs[i:]):
                need = c
                break
        out[key] = {"needed_c_s": need, "by_c": {c: cell[c] for c in cs}}
    return out


__all__ = [
    "C0_S",
    "C_TAU",
    "auto_margin",
    "calibration_cases",
    "delay_s",
    "lag_clearance_m",
    "needed_clearance",
]
