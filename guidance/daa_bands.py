"""DAA bands: the alert level of each horizontal direction and vertical speed a manoeuvre
reaches (DAIDALUS's kinematic bands), and recovery candidates when none is free.

A candidate manoeuvre (a turn at a given rate to a track, or a change of vertical speed
at a given acceleration, then straight flight) is in conflict with an alert level of
`guidance.daa` when, from the moment it is complete, the straight line loses that
level's volume within its alerting time against some traffic aircraft. Candidates
beyond the first along which the well clear is lost during the manoeuvre are
unreachable. When every candidate is in conflict, the recovery candidates are those
that regain the well clear soonest (`RECOVERY`). Pure numerics (numpy).
"""

from __future__ import annotations

import math

import numpy as np

from guidance.daa import DO365B_PHASE1_ALERTS, FPM, violation_interval

__all__ = [
    "RECOVERY",
    "RECOVERY_TOLERANCE_S",
    "band_intervals",
    "direction_bands",
    "vertical_speed_bands",
]


# -- bands ------------------------------------------------------------------------------------

#: The band value of a recovery candidate (every candidate is in conflict, and this one
#: regains the well clear soonest): not an alert level.
RECOVERY = -1
#: Candidates whose time to regain the well clear is within this of the soonest are all
#: recovery candidates, s.
RECOVERY_TOLERANCE_S = 1.0


def _candidate_levels(pos, vel, t_k, si, vi, levels, banded, early, dt, groups):
    """Banded level of each candidate manoeuvre (K,), and the relative states (K, N, 3).

    Own position ``pos`` and velocity ``vel`` (K, 3) at ``t_k`` (K,) when the manoeuvre
    is over, against the traffic ``si``, ``vi`` (N, 3) flying straight. A level applies
    when the straight line from there loses its volume within its alerting time (the
    early one where ``early`` (N,) is that level). ``groups``: index arrays of the
    candidates ordered outward from the current state; along each, the candidates past
    the first whose line loses the most severe banded level's volume within ``dt`` (the
    manoeuvre would cross the loss) are unreachable and get that level.

    One `violation_interval` per distinct volume for every candidate at once: the start
    of the first loss interval does not depend on the look-ahead it is found within, as
    long as it lies inside, so the longest horizon serves every level and the cut.
    """
    tpos = si[None] + vi[None] * t_k[:, None, None]  # (K, N, 3)
    s = pos[:, None, :] - tpos
    v = vel[:, None, :] - vi[None]
    top = max(banded)
    horizons = {
        lv: np.where(early == lv, levels[lv - 1].early_s, levels[lv - 1].alerting_time_s)
        for lv in banded
    }  # (N,) each
    longest = max(max(float(h.max()) for h in horizons.values()), dt)
    t_in: dict = {}
    for level in (*banded, top):
        vol = levels[level - 1].volume
        if vol not in t_in:
            t_in[vol] = violation_interval(s, v, vol, longest)[0]
    lv = np.zeros(len(t_k), dtype=np.int64)
    for level in sorted(banded):
        t = t_in[levels[level - 1].volume]
        red = ((t == 0) | (t < horizons[level][None, :])).any(axis=1)
        lv = np.where(red, level, lv)
    if dt > 0:
        los = (t_in[levels[top - 1].volume] < dt).any(axis=1)  # nan compares False
        for idx in groups:
            hit = los[idx]
            if hit.any():
                lv[idx[int(np.argmax(hit)) :]] = top
    return lv, s, v


def _mark_recovery(lv, s, v, t_k, volume, look_ahead_s):
    """Where every candidate is in conflict, mark those that regain ``volume`` soonest.

    The time to regain along a candidate is the time its manoeuvre takes plus, along the
    straight line from there, the end of the first loss interval within the look-ahead
    (its end, the look-ahead, if the loss lasts past it; nothing if there is no loss),
    the latest over the traffic. The candidates within `RECOVERY_TOLERANCE_S` of the
    soonest get `RECOVERY`. Otherwise ``lv`` is returned unchanged.
    """
    if not (lv > 0).all():
        return lv
    _, t_out = violation_interval(s, v, volume, look_ahead_s)
    regain = t_k + np.nan_to_num(np.nanmax(np.where(np.isnan(t_out), 0.0, t_out), axis=1))
    best = regain <= regain.min() + RECOVERY_TOLERANCE_S
    return np.where(best, RECOVERY, lv)


def _early(early_level, n):
    return np.broadcast_to(np.asarray(-1 if early_level is None else early_level), (n,))


def direction_bands(
    so,
    vo,
    si,
    vi,
    turn_rate_rps: float,
    levels=DO365B_PHASE1_ALERTS,
    step_deg: float = 1.0,
    span_deg: float = 180.0,
    banded=(2, 3),
    early_level=None,
    recovery: bool = False,
    look_ahead_s: float = 180.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Kinematic horizontal-direction bands: the alert level of each reachable track.

    The own aircraft (position ``so``, velocity ``vo``, shape (3,)) turns at
    ``turn_rate_rps`` (rad/s) at constant speed to a track ``k * step_deg`` left or right
    of its own (k = 0 .. span/step), then flies straight; the traffic (``si``, ``vi``,
    (N, 3)) flies straight. A track is in conflict with a level when, from the moment the
    turn reaches it, the straight line loses that level's volume within its alerting
    time (against any traffic aircraft); tracks past the first turn step along which the
    well clear (the most severe banded level's volume) is lost within one step are
    unreachable and count as in conflict at the most severe banded level. Only the levels
    in ``banded`` are shown (DO-365B: corrective and warning; the preventive level has no
    band). Against a traffic aircraft whose alert level is ``early_level`` (int or (N,),
    None for none), that level is judged over its early alerting time, as the alerting
    does. With ``recovery``, when no track is conflict-free, the tracks that regain that
    well clear soonest (`_mark_recovery`, over ``look_ahead_s``) are `RECOVERY`.

    Returns the track offsets (M,) in degrees (negative left, i.e. counter-clockwise) and
    the level of each (M,) int, 0 for a conflict-free track.
    """
    so, vo = np.asarray(so, float), np.asarray(vo, float)
    si, vi = np.atleast_2d(np.asarray(si, float)), np.atleast_2d(np.asarray(vi, float))
    n = round(span_deg / step_deg)
    k = np.arange(n + 1)
    early = _early(early_level, si.shape[0])
    gs = math.hypot(vo[0], vo[1])
    psi0 = math.atan2(vo[1], vo[0])  # from +x counter-clockwise
    step = math.radians(step_deg)
    t_k = k * step / turn_rate_rps if turn_rate_rps > 0 else np.zeros(n + 1)
    top = max(banded)
    dt = step / turn_rate_rps if turn_rate_rps > 0 else 0.0
    offsets, positions, velocities = [], [], []
    for side in (1, -1):  # +1 left (counter-clockwise), -1 right
        ang = side * k * step
        psi = psi0 + ang
        if turn_rate_rps > 0:
            radius = gs / turn_rate_rps
            # centre of the turn to the side of the turn, then along the circle
            cx = so[0] - side * radius * math.sin(psi0)
            cy = so[1] + side * radius * math.cos(psi0)
            px = cx + side * radius * np.sin(psi)
            py = cy - side * radius * np.cos(psi)
        else:
            px = np.full(n + 1, so[0])
            py = np.full(n + 1, so[1])
        pz = so[2] + vo[2] * t_k
        positions.append(np.stack([px, py, pz], axis=-1))  # own position at the track
        velocities.append(
            np.stack([gs * np.cos(psi), gs * np.sin(psi), np.full(n + 1, vo[2])], axis=-1)
        )
        offsets.append(-np.degrees(ang))
    # in the output's order: left from 180 deg to 0, then right from 1 deg to 180
    pos = np.concatenate([positions[0][::-1], positions[1][1:]])
    vel = np.concatenate([velocities[0][::-1], velocities[1][1:]])
    times = np.concatenate([t_k[::-1], t_k[1:]])
    groups = (np.arange(n, -1, -1), np.concatenate([[n], np.arange(n + 1, 2 * n + 1)]))
    lv, s, v = _candidate_levels(pos, vel, times, si, vi, levels, banded, early, dt, groups)
    if recovery:
        lv = _mark_recovery(lv, s, v, times, levels[top - 1].volume, look_ahead_s)
    return np.concatenate([offsets[0][::-1], offsets[1][1:]]), lv


def vertical_speed_bands(
    so,
    vo,
    si,
    vi,
    vertical_accel_mps2: float,
    vs_min_mps: float,
    vs_max_mps: float,
    levels=DO365B_PHASE1_ALERTS,
    step_mps: float = 100.0 * FPM,
    banded=(2, 3),
    early_level=None,
    recovery: bool = False,
    look_ahead_s: float = 180.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Kinematic vertical-speed bands: the alert level of each reachable vertical speed.

    The candidates are the multiples of ``step_mps`` (100 fpm) from ``vs_min_mps`` to
    ``vs_max_mps``. The own aircraft (``so``, ``vo``, (3,)) keeps its horizontal velocity
    and changes its vertical speed at ``vertical_accel_mps2`` to the candidate, then
    flies straight; the traffic (``si``, ``vi``, (N, 3)) flies straight. As in
    `direction_bands`: a candidate is in conflict with a level when, from the moment it
    is reached, the straight line loses that level's volume within its alerting time;
    going up (down) from the current vertical speed, the candidates past the first whose
    line loses the well clear within one step's manoeuvre time are unreachable (the most
    severe banded level); ``early_level`` and ``recovery`` as there.

    Returns the vertical speeds (M,) m/s, ascending, and the level of each (M,) int.
    """
    so, vo = np.asarray(so, float), np.asarray(vo, float)
    si, vi = np.atleast_2d(np.asarray(si, float)), np.atleast_2d(np.asarray(vi, float))
    if not (vertical_accel_mps2 > 0 and step_mps > 0 and vs_min_mps <= vs_max_mps):
        raise ValueError(
            "vertical_speed_bands needs vertical_accel_mps2 > 0, step_mps > 0 and "
            f"vs_min_mps <= vs_max_mps, got {vertical_accel_mps2!r}, {step_mps!r}, "
            f"{vs_min_mps!r}, {vs_max_mps!r}"
        )
    eps = 1e-9
    vs = step_mps * np.arange(
        math.ceil(vs_min_mps / step_mps - eps), math.floor(vs_max_mps / step_mps + eps) + 1
    )
    early = _early(early_level, si.shape[0])
    vz0 = float(vo[2])
    top = max(banded)
    dt = step_mps / vertical_accel_mps2
    t_k = np.abs(vs - vz0) / vertical_accel_mps2
    pos = np.empty((len(vs), 3))
    pos[:, :2] = so[:2] + vo[:2] * t_k[:, None]
    pos[:, 2] = so[2] + 0.5 * (vz0 + vs) * t_k
    vel = np.empty((len(vs), 3))
    vel[:, :2] = vo[:2]
    vel[:, 2] = vs
    groups = (np.flatnonzero(vs >= vz0), np.flatnonzero(vs < vz0)[::-1])  # up, down
    lv, s, v = _candidate_levels(pos, vel, t_k, si, vi, levels, banded, early, dt, groups)
    if recovery and len(vs):
        lv = _mark_recovery(lv, s, v, t_k, levels[top - 1].volume, look_ahead_s)
    return vs, lv


def band_intervals(values, lv) -> list[tuple[float, float, int]]:
    """The runs of equal band value as (first, last, value), in the order of ``values``."""
    lv = np.asarray(lv)
    if lv.size == 0:
        return []
    cut = np.flatnonzero(np.diff(lv)) + 1
    starts = np.concatenate([[0], cut])
    ends = np.concatenate([cut - 1, [lv.size - 1]])
    vals = np.asarray(values, dtype=float).tolist()
    pairs = zip(starts.tolist(), ends.tolist(), strict=True)
    return [(vals[a], vals[b], int(lv[a])) for a, b in pairs]
