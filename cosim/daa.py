"""The run's detect-and-avoid view: DO-365 well clear and alerting per target.

Computed from the trace in batches (vectorised over steps and targets, `guidance.daa`),
never inside the stepping loop: the log's ``/daa/<name>`` topics, the scene's well-clear
cylinders and the summary's DAA figures all come from here.

Per step and target (own minus target, the true states):

``well_clear_lost``   the DO-365 Phase I well clear is lost now
``nmac``              near mid-air collision (< 500 ft horizontally and < 100 ft vertically)
``alert_level``       0 none, 1 preventive, 2 corrective, 3 warning (DO-365B Phase I
                      levels, no hysteresis/persistence, 1 of 1; early alerting times on)
``time_to_loss_s``    time to loss of well clear on the straight line (0 when lost, nan
                      when not within the look-ahead)
``h_sep_m, v_sep_m``  horizontal and vertical separation now
``hmd_m, vmd_m``      projected horizontal and vertical miss distances within the look-ahead
``tcpa_s``            time of horizontal closest approach (0 when diverging)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from guidance import daa as wc

__all__ = ["DAA_LOOK_AHEAD_S", "DaaBatch", "daa_batch", "daa_outcome", "outcome_of_columns"]

#: The look-ahead of the DAA figures (DAIDALUS's DO-365B configuration uses 180 s).
DAA_LOOK_AHEAD_S = 180.0
_CORRECTIVE = 1  # index of the corrective level, whose volume is DO-365 Phase I's
assert wc.DO365B_PHASE1_ALERTS[_CORRECTIVE].volume == wc.DO365_PHASE1


@dataclass(frozen=True)
class DaaBatch:
    """The DAA columns of a batch of steps, each (m, N)."""

    well_clear_lost: np.ndarray
    nmac: np.ndarray
    alert_level: np.ndarray
    time_to_loss_s: np.ndarray
    h_sep_m: np.ndarray
    v_sep_m: np.ndarray
    hmd_m: np.ndarray
    vmd_m: np.ndarray
    tcpa_s: np.ndarray


def daa_batch(t, own, targets, previous=None) -> DaaBatch:
    """DAA columns of steps ``t`` (m,), own states (m, >= 6), target states (m, N, 6).

    ``previous`` (N,): the alert level at the step before the batch (None for none).
    """
    t = np.asarray(t, dtype=float)
    s = own[:, None, :3] - targets[:, :, :3]
    v = own[:, None, 3:6] - targets[:, :, 3:6]
    levels = wc.DO365B_PHASE1_ALERTS
    times = wc.level_times(s, v, levels, DAA_LOOK_AHEAD_S)
    alert = wc.alert_levels(
        t, s, v, levels, look_ahead_s=DAA_LOOK_AHEAD_S, previous=previous, times=times
    )
    return DaaBatch(
        well_clear_lost=wc.well_clear_lost(s, v),
        nmac=wc.nmac(s),
        alert_level=alert,
        time_to_loss_s=times[_CORRECTIVE],  # the corrective level's volume is the DWC
        h_sep_m=np.hypot(s[..., 0], s[..., 1]),
        v_sep_m=np.abs(s[..., 2]),
        hmd_m=wc.hmd(s, v, DAA_LOOK_AHEAD_S),
        vmd_m=wc.vmd(s, v, DAA_LOOK_AHEAD_S),
        tcpa_s=wc.tcpa(s, v),
    )


def daa_outcome(t, own, target_pos, target_vel) -> list[dict]:
    """Per-target DAA summary of a whole run from its states (see `outcome_of_columns`).

    ``t`` (K,), ``own`` (K, >= 6), ``target_pos`` and ``target_vel`` (K, N, 3).
    """
    t = np.asarray(t, dtype=float)
    if len(t) == 0:
        return [{} for _ in range(target_pos.shape[1])]
    b = daa_batch(t, own, np.concatenate([target_pos, target_vel], axis=-1))
    return outcome_of_columns(t, b.alert_level, b.well_clear_lost, b.nmac)


def outcome_of_columns(t, alert_level, well_clear_lost, nmac) -> list[dict]:
    """Per-target DAA summary from the per-step columns (K, N) of a run.

    For each target: first time at or above each alert level (None for never), time at
    each level (each sample standing for its spacing to the next), loss of well clear
    (yes/no and for how long), NMAC.
    """
    t = np.asarray(t, dtype=float)
    n = alert_level.shape[1]
    if len(t) == 0:
        return [{} for _ in range(n)]
    # the time a sample stands for: its spacing to the next (the last one: the previous)
    dt = np.diff(t, append=t[-1] + (t[-1] - t[-2] if len(t) > 1 else 0.0))
    out = []
    for i in range(n):
        lv = alert_level[:, i]
        row: dict = {}
        for k, name in enumerate(wc.LEVEL_NAMES[1:], start=1):
            hit = np.flatnonzero(lv >= k)
            row[f"first_{name}_s"] = float(t[hit[0]]) if hit.size else None
        for k, name in enumerate(wc.LEVEL_NAMES[1:], start=1):
            row[f"time_{name}_s"] = round(float(dt[lv == k].sum()), 9)
        lost = well_clear_lost[:, i]
        row["lowc"] = bool(lost.any())
        row["lowc_time_s"] = round(float(dt[lost].sum()), 9)
        row["nmac"] = bool(nmac[:, i].any())
        out.append(row)
    return out
