"""The run's detect-and-avoid view: DO-365 well clear and alerting per target.

Never inside the stepping loop: the observers keep the samples and evaluate them once, at
the end of the run, vectorised over samples and targets (`guidance.daa`). Alerting runs at
:data:`DAA_RATE_HZ` (the steps at whole seconds from the start, and the last step), the
rate DO-365 alerting and DAIDALUS work at; the loss of well clear and NMAC are judged at
every step. The log's ``/daa/<name>`` topics and the summary's DAA figures come from here.

Per sample and target (own minus target, the true states):

``well_clear_lost``   the DO-365 Phase I well clear is lost now
``nmac``              near mid-air collision (< 500 ft horizontally and < 100 ft vertically)
``alert_level``       0 none, 1 preventive, 2 corrective, 3 warning (DO-365B Phase I
                      levels, no hysteresis/persistence, 1 of 1; early alerting times on)
``time_to_loss_s``    time to loss of well clear on the straight line (0 when lost, nan
                      when not within the look-ahead)
``h_sep_m, v_sep_m``  horizontal and vertical separation now
``hmd_m, vmd_m``      projected horizontal and vertical miss distances within the look-ahead
``tcpa_s``            time of horizontal closest approach (0 when diverging)

The bands (`bands_message`, the log's ``/bands``): at the alerting samples at which some
known target is at alert level 1 (preventive) or above, the horizontal-direction bands
(1 deg steps, 180 deg each way, the own turn rate at its bank limit at its horizontal
speed then) and the vertical-speed bands (100 fpm steps between minus and plus the own
speed times the sine of its pitch limit, changed at :data:`BANDS_VERTICAL_ACCEL_MPS2`),
against every target guidance knows, with recovery candidates when every candidate is
in conflict (`guidance.daa_bands.direction_bands`, `guidance.daa_bands.vertical_speed_bands`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from guidance import bands as gb
from guidance import daa as wc
from guidance import daa_bands as db

__all__ = [
    "BANDS_VERTICAL_ACCEL_MPS2",
    "BAND_REGIONS",
    "DAA_LOOK_AHEAD_S",
    "DAA_RATE_HZ",
    "DaaBatch",
    "bands_message",
    "bands_messages",
    "daa_batch",
    "daa_outcome",
    "outcome_of_columns",
    "sample_rows",
]

#: The look-ahead of the DAA figures (DAIDALUS's DO-365B configuration uses 180 s).
DAA_LOOK_AHEAD_S = 180.0
#: The alerting rate, Hz.
DAA_RATE_HZ = 1.0
#: The vertical acceleration of the vertical-speed bands' manoeuvre: a quarter g, as
#: DAIDALUS's DO-365B configurations assume, m/s^2.
BANDS_VERTICAL_ACCEL_MPS2 = gb.BANDS_VERTICAL_ACCEL_MPS2
#: A band's value (0, 2, 3, or guidance.daa_bands.RECOVERY) -> its region name in /bands.
BAND_REGIONS = {0: "none", 2: "corrective", 3: "warning", db.RECOVERY: "recovery"}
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


def sample_rows(t, t0: float, final: bool = False) -> np.ndarray:
    """Indices of the rows of ``t`` at whole periods of DAA_RATE_HZ after ``t0`` (and the
    last row when ``final``): the alerting samples."""
    t = np.asarray(t, dtype=float)
    x = (t - t0) * DAA_RATE_HZ
    rows = np.flatnonzero(np.abs(x - np.rint(x)) < 1e-6)
    if final and len(t) and (not rows.size or rows[-1] != len(t) - 1):
        rows = np.append(rows, len(t) - 1)
    return rows


def daa_outcome(t, own, target_pos, target_vel) -> list[dict]:
    """Per-target DAA summary of a whole run from its states (see `outcome_of_columns`).

    ``t`` (K,), ``own`` (K, >= 6), ``target_pos`` and ``target_vel`` (K, N, 3). The alert
    levels at the alerting samples (`sample_rows`), the well clear and NMAC every step.
    """
    t = np.asarray(t, dtype=float)
    if len(t) == 0:
        return [{} for _ in range(target_pos.shape[1])]
    s = own[:, None, :3] - target_pos
    v = own[:, None, 3:6] - target_vel
    rows = sample_rows(t, float(t[0]), final=True)
    tg = np.concatenate([target_pos[rows], target_vel[rows]], axis=-1)
    b = daa_batch(t[rows], own[rows], tg)
    return outcome_of_columns(t, wc.well_clear_lost(s, v), wc.nmac(s), t[rows], b.alert_level)


def outcome_of_columns(t, well_clear_lost, nmac, t_alert, alert_level) -> list[dict]:
    """Per-target DAA summary from the columns of a run.

    ``t`` (K,) with ``well_clear_lost`` and ``nmac`` (K, N) every step; ``t_alert`` (M,)
    with ``alert_level`` (M, N) at the alerting samples. For each target: the first time
    at or above each alert level (None for never), the time at each level (each sample
    standing for its spacing to the next), loss of well clear (yes/no and for how long,
    each step standing for its spacing to the next), NMAC.
    """
    n = well_clear_lost.shape[1]
    if len(t) == 0:
        return [{} for _ in range(n)]
    dt = _spans(np.asarray(t, dtype=float))
    da = _spans(np.asarray(t_alert, dtype=float))
    out = []
    for i in range(n):
        lv = alert_level[:, i]
        row: dict = {}
        for k, name in enumerate(wc.LEVEL_NAMES[1:], start=1):
            hit = np.flatnonzero(lv >= k)
            row[f"first_{name}_s"] = float(t_alert[hit[0]]) if hit.size else None
        for k, name in enumerate(wc.LEVEL_NAMES[1:], start=1):
            row[f"time_{name}_s"] = round(float(da[lv == k].sum()), 9)
        lost = well_clear_lost[:, i]
        row["lowc"] = bool(lost.any())
        row["lowc_time_s"] = round(float(dt[lost].sum()), 9)
        row["nmac"] = bool(nmac[:, i].any())
        out.append(row)
    return out


def _spans(t: np.ndarray) -> np.ndarray:
    """The time each sample stands for: its spacing to the next (the last: 0)."""
    return np.diff(t, append=t[-1]) if len(t) else t


def bands_message(own, targets, alert, bank_limit_rad: float, pitch_limit_rad: float) -> dict:
    """The ``/bands`` message of one sample (a JSON-ready dict, one type a field).

    ``own`` (>= 6,) the own state, ``targets`` (N, 6) the targets guidance knows, ``alert``
    (N,) their alert levels at the sample (the early alerting times of those levels
    apply). Directions are compass tracks (clockwise from north), degrees; the offsets
    of the nearest conflict-free track to the left and right (degrees, >= 0) and the
    nearest conflict-free vertical speeds above and below are left out where there is
    none. `bands_messages` makes those of many samples at once.
    """
    (msg,) = bands_messages(
        np.asarray(own, dtype=float)[None],
        np.asarray(targets, dtype=float)[None],
        np.asarray(alert)[None],
        bank_limit_rad,
        pitch_limit_rad,
    )
    return msg


def bands_messages(own, targets, alert, bank_limit_rad: float, pitch_limit_rad: float) -> list:
    """The ``/bands`` messages of S samples against the same N targets, each the same as
    `bands_message` of that sample: ``own`` (S, >= 6), ``targets`` (S, N, 6), ``alert``
    (S, N). The bands of all the samples are computed at once, at each sample's limits
    (`guidance.bands.limit_rates`, `guidance.bands.limit_bands_many`), as the bands mode
    computes its own.
    """
    own = np.asarray(own, dtype=float)
    targets = np.asarray(targets, dtype=float)
    so, vo = own[:, :3], own[:, 3:6]
    limits = [gb.limit_rates(o, bank_limit_rad, pitch_limit_rad) for o in vo]
    turns = [turn for turn, _ in limits]
    off, lvs, vertical = gb.limit_bands_many(
        so, vo, targets[..., :3], targets[..., 3:6], turns, [vs for _, vs in limits], alert
    )
    return [
        _bands_message(o, turn, off, lv, vs, vlv)
        for o, turn, lv, (vs, vlv) in zip(vo, turns, lvs, vertical, strict=True)
    ]


def _bands_message(vo, turn: float, off, lv, vs, vlv) -> dict:
    """One sample's /bands fields from its own velocity and its bands."""
    track0 = math.degrees(math.atan2(vo[0], vo[1])) % 360.0
    msg: dict = {
        "own_track_deg": track0,
        "turn_rate_dps": math.degrees(turn),
        "own_vs_mps": float(vo[2]),
        "vertical_accel_mps2": BANDS_VERTICAL_ACCEL_MPS2,
        "level_ahead": int(lv[np.argmin(np.abs(off))]),
        "recovery": bool((lv == db.RECOVERY).any()),
    }
    free = (lv == 0) | (lv == db.RECOVERY)
    left = free & (off <= 0)
    right = free & (off >= 0)
    if left.any():
        msg["free_left_deg"] = float(-off[left].max())
    if right.any():
        msg["free_right_deg"] = float(off[right].min()) + 0.0  # never -0.0
    msg["directions"] = [
        {
            "from_deg": (track0 + a) % 360.0,
            "to_deg": (track0 + b) % 360.0,
            "level": v,
            "region": BAND_REGIONS[v],
        }
        for a, b, v in db.band_intervals(off, lv)
    ]
    now = int(np.argmin(np.abs(vs - vo[2])))
    msg["level_vs_now"] = int(vlv[now])
    msg["vs_recovery"] = bool((vlv == db.RECOVERY).any())
    vfree = (vlv == 0) | (vlv == db.RECOVERY)
    up = vfree & (vs >= vo[2])
    down = vfree & (vs <= vo[2])
    if up.any():
        msg["free_up_mps"] = float(vs[up].min())
    if down.any():
        msg["free_down_mps"] = float(vs[down].max())
    msg["vertical_speeds"] = [
        {"from_mps": a, "to_mps": b, "level": v, "region": BAND_REGIONS[v]}
        for a, b, v in db.band_intervals(vs, vlv)
    ]
    return msg
