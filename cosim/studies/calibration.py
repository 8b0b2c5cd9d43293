"""The margin calibration study behind ``margin: auto`` (cosim.margins; docs/sweep.md).

:func:`calibration_cases` builds the sweep cases that measure the clearance needed for
zero intrusion; run them with :func:`cosim.studies.runner.run_cases` and the encounter
hook (:class:`cosim.studies.encounters.AssessHook`), and read the answer with
:func:`needed_clearance`.
"""

from __future__ import annotations

import itertools

from cosim.margins import MAX_MARGIN
from cosim.studies.encounters import KINDS, EncounterConfig, generate_many
from cosim.studies.keys import Case

__all__ = ["calibration_cases", "needed_clearance"]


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
    ``cosim.studies.runner.run_cases(..., hook=AssessHook())`` and read the answer with
    :func:`needed_clearance`.
    """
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
