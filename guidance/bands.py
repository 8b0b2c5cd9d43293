"""The industry's resolution as a baseline: steer by the DAA bands (``guidance.mode: bands``).

At each guidance update the own UAV computes the DO-365B alert level of every known
target and the kinematic bands against them (`guidance.daa_bands.direction_bands` at the turn
rate of its bank limit, `guidance.daa_bands.vertical_speed_bands` over minus to plus its speed
times the sine of its pitch limit, a quarter g), and flies, in this order:

1. the nominal direction, when its track and its vertical speed are both conflict-free
   (status "clear"; while the UAV flies the nominal, within 0.5 deg and 50 fpm, and no
   target is at a banded level, the bands of the nominal are its alert levels and are
   not computed);
2. else the conflict-free track closest to the nominal track (ties: the one closer to
   the current track), at the nominal vertical speed (the vertical-speed bands hold the
   current track, so they say nothing of another) ("avoiding");
3. else, with no track free, the current track at the conflict-free vertical speed
   closest to the nominal one ("avoiding");
4. else the recovery track closest to the nominal (the tracks that regain the well clear
   soonest), at the recovery vertical speed closest to the nominal one, or the current
   one if the vertical bands have none ("recovering").

The chosen track and vertical speed make the commanded unit direction at the own speed
(flight-path angle asin(vs / V)); the tracker, its lags and timing are those of the other
modes. The early alerting times apply against a target whose level at the previous
update was that level (``previous``), as in the alerting. Pure numerics, no I/O.
"""

from __future__ import annotations

import math

import numpy as np

from guidance import daa, daa_bands
from guidance.decision import Decision, angle_between
from guidance.gains import G

__all__ = [
    "BANDS_LOOK_AHEAD_S",
    "BANDS_VERTICAL_ACCEL_MPS2",
    "limit_bands_many",
    "limit_rates",
    "resolve_bands",
]

#: The alerting and recovery look-ahead, s (DAIDALUS's DO-365B configurations: 180 s).
BANDS_LOOK_AHEAD_S = 180.0
#: The vertical acceleration of the vertical-speed bands' manoeuvre (a quarter g), m/s^2.
BANDS_VERTICAL_ACCEL_MPS2 = 0.25 * G


def limit_rates(v_own, bank_limit_rad: float, pitch_limit_rad: float) -> tuple[float, float]:
    """The bands' manoeuvres for an own velocity ``v_own`` (3,): the turn rate of the bank
    limit at its ground speed (rad/s, 0 with no ground speed) and the largest vertical
    speed of the pitch limit at its speed (m/s)."""
    v = np.asarray(v_own, float)
    gs = math.hypot(v[0], v[1])
    turn = G * math.tan(bank_limit_rad) / gs if gs > 0 else 0.0
    return turn, float(np.linalg.norm(v)) * math.sin(pitch_limit_rad)


def limit_bands_many(so, vo, si, vi, turns, vs_max, early_level):
    """The own UAV's kinematic bands with recovery for S samples at once: the direction
    bands at the turn rates ``turns`` (S,) and the vertical-speed bands over minus to
    plus ``vs_max`` (S,) at a quarter g (`limit_rates` gives both), against the traffic
    ``si``, ``vi`` (S, N, 3) with alert levels ``early_level`` (S, N). Returns the track
    offsets (M,), their levels (S, M) and a (vertical speeds, levels) pair a sample."""
    vs_max = np.asarray(vs_max, float)
    off, lv = daa_bands.direction_bands_many(
        so, vo, si, vi, turns, early_level=early_level, recovery=True
    )
    vertical = daa_bands.vertical_speed_bands_many(
        so,
        vo,
        si,
        vi,
        BANDS_VERTICAL_ACCEL_MPS2,
        -vs_max,
        vs_max,
        early_level=early_level,
        recovery=True,
    )
    return off, lv, vertical


def _closest(values: np.ndarray, ok: np.ndarray, want: float, tie) -> int | None:
    """Index of the value nearest ``want`` among ``ok`` (ties: smallest ``tie``), or None."""
    idx = np.flatnonzero(ok)
    if idx.size == 0:
        return None
    key = np.lexsort((tie[idx], np.round(np.abs(values[idx] - want), 9)))
    return int(idx[key[0]])


def resolve_bands(
    p_own,
    v_own,
    nominal,
    p_targets,
    v_targets,
    bank_limit_rad: float,
    pitch_limit_rad: float,
    previous=None,
) -> tuple[Decision, np.ndarray]:
    """The bands resolution (module notes): the `Decision` and each target's alert level.

    ``p_own``, ``v_own`` (3,) the own position and velocity; ``nominal`` (3,) the unit
    direction it wants to fly; ``p_targets``, ``v_targets`` (N, 3); ``previous`` (N,) the
    targets' alert levels at the previous update (None: none). The Decision's
    ``conflicting`` are the targets at level 2 (corrective) or above, by time to loss of
    well clear, and its ``t_entry_s`` the time to loss of the DO-365 Phase I well clear
    along the current straight line (nan: none within the look-ahead).
    """
    p = np.asarray(p_own, float)
    v = np.asarray(v_own, float)
    n = np.asarray(nominal, float)
    P = np.asarray(p_targets, float).reshape(-1, 3)
    VT = np.asarray(v_targets, float).reshape(-1, 3)
    s, w = p - P, v - VT
    levels = daa.raw_alert_level(s, w, look_ahead_s=BANDS_LOOK_AHEAD_S, previous=previous)
    t_loss = daa.time_to_loss(s, w, daa.DO365_PHASE1, BANDS_LOOK_AHEAD_S)
    hot = np.flatnonzero(levels >= 2)
    conflicting = tuple(hot[np.argsort(t_loss[hot], kind="stable")].tolist())

    speed = float(np.linalg.norm(v))
    turn, vs_max = limit_rates(v, bank_limit_rad, pitch_limit_rad)
    psi0 = math.atan2(v[1], v[0])  # counter-clockwise from east
    psi_n = math.atan2(n[1], n[0])
    vs_n = float(np.clip(speed * n[2], -vs_max, vs_max))
    vz = float(v[2])

    # flying the nominal with no target at a banded level: the nominal's bands (no
    # manoeuvre) are the alert levels, all free; the bands need not be computed
    def _clear(reason: str) -> Decision:  # flying the nominal
        considered = tuple(range(len(P)))
        return Decision(
            n, "clear", "bands", conflicting, t_loss, considered=considered, reason=reason
        )

    on_nominal = (
        abs(math.remainder(psi_n - psi0, 2 * math.pi)) <= math.radians(0.5)
        and abs(vs_n - vz) <= 50.0 * daa.FPM
    )
    if on_nominal and not (levels >= 2).any():
        return _clear("flying the nominal, no alert"), levels
    off, lvs, ((vs, vlv),) = limit_bands_many(
        p[None], v[None], P[None], VT[None], [turn], [vs_max], levels[None]
    )
    lv = lvs[0]
    # the nominal track as an offset of the bands (negative: left, counter-clockwise)
    off_n = -math.degrees(math.remainder(psi_n - psi0, 2 * math.pi))
    k_n = int(np.argmin(np.abs(off - off_n)))
    j_n = int(np.argmin(np.abs(vs - vs_n))) if vs.size else None
    track_free = lv == 0
    vs_free = vlv == 0
    nominal_free = bool(track_free[k_n]) and (j_n is None or bool(vs_free[j_n]))
    tie_h = np.abs(off)
    tie_v = np.abs(vs - vz)
    if nominal_free:
        return _clear("nominal track and vertical speed free"), levels
    status, reason = "avoiding", ""
    k = _closest(off, track_free, off_n, tie_h)
    if k is not None:
        v_cmd = vs_n  # the vertical bands are those of the current track, not this one
        track = psi0 - math.radians(off[k])
        reason = f"free track {off[k]:+.0f} deg from the current"
    else:
        j = _closest(vs, vs_free, vs_n, tie_v)
        if j is not None:
            track, v_cmd = psi0, float(vs[j])
            reason = f"no free track; free vertical speed {v_cmd:+.2f} m/s"
        else:
            status = "recovering"
            k = _closest(off, lv == daa_bands.RECOVERY, off_n, tie_h)
            k = int(np.argmin(np.abs(off))) if k is None else k
            track = psi0 - math.radians(off[k])
            j = _closest(vs, vlv == daa_bands.RECOVERY, vs_n, tie_v)
            v_cmd = vz if j is None else float(vs[j])
            reason = f"no free band; recovery track {off[k]:+.0f} deg"
    gamma = math.asin(max(-1.0, min(1.0, v_cmd / speed))) if speed > 0 else 0.0
    d = np.array(
        [math.cos(gamma) * math.cos(track), math.cos(gamma) * math.sin(track), math.sin(gamma)]
    )
    dec = Decision(
        d,
        status,
        "bands",
        conflicting,
        t_loss,
        considered=tuple(range(len(P))),
        clears=status != "recovering",
        turn_rad=angle_between(n, d),
        reason=reason,
    )
    return dec, levels
