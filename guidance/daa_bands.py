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
    "direction_bands_many",
    "vertical_speed_bands",
    "vertical_speed_bands_many",
]


# -- bands ------------------------------------------------------------------------------------

#: The band value of a recovery candidate (every candidate is in conflict, and this one
#: regains the well clear soonest): not an alert level.
RECOVERY = -1
#: Candidates whose time to regain the well clear is within this of the soonest are all
#: recovery candidates, s.
RECOVERY_TOLERANCE_S = 1.0


def _candidate_levels(pos, vel, t_k, si, vi, levels, banded, early, dt, groups):
    """Banded level of each candidate manoeuvre (S, K), and the relative states (S, K, N, 3).

    For S samples at once: own position ``pos`` and velocity ``vel`` (S, K, 3) at ``t_k``
    (S, K) when the manoeuvre is over, against the traffic ``si``, ``vi`` (S, N, 3) flying
    straight. A level applies when the straight line from there loses its volume within
    its alerting time (the early one where ``early`` (S, N) is that level). ``groups``:
    pairs of an index array (G,) of candidates ordered outward from the current state and
    which of them belong to the group in each sample ((S, G) bool, or None for all);
    along each, the candidates past the first whose line loses the most severe banded
    level's volume within ``dt`` (S,) (the manoeuvre would cross the loss) are
    unreachable and get that level.

    One `violation_interval` per distinct volume and per sample's longest horizon for
    every candidate at once: the start of the first loss interval does not depend on the
    look-ahead it is found within, as long as it lies inside, so a sample's longest
    horizon serves every level and the cut.
    """
    tpos = si[:, None] + vi[:, None] * t_k[:, :, None, None]  # (S, K, N, 3)
    s = pos[:, :, None, :] - tpos
    v = vel[:, :, None, :] - vi[:, None]
    top = max(banded)
    horizons = {
        lv: np.where(early == lv, levels[lv - 1].early_s, levels[lv - 1].alerting_time_s)
        for lv in banded
    }  # (S, N) each
    longest = np.maximum(np.max([h.max(axis=1) for h in horizons.values()], axis=0), dt)
    volumes = list(dict.fromkeys(levels[level - 1].volume for level in (*banded, top)))
    t_in = {vol: np.empty(s.shape[:3]) for vol in volumes}
    for value in np.unique(longest):  # the samples sharing a horizon at once
        rows = longest == value
        for vol in volumes:
            t_in[vol][rows] = violation_interval(s[rows], v[rows], vol, float(value))[0]
    lv = np.zeros(t_k.shape, dtype=np.int64)
    for level in sorted(banded):
        t = t_in[levels[level - 1].volume]
        red = ((t == 0) | (t < horizons[level][:, None, :])).any(axis=2)
        lv = np.where(red, level, lv)
    # nan compares False; a sample with no manoeuvre time (dt 0) has no cut
    los = (t_in[levels[top - 1].volume] < dt[:, None, None]).any(axis=2) & (dt > 0)[:, None]
    for idx, member in groups:
        hit = los[:, idx] if member is None else los[:, idx] & member
        past = np.logical_or.accumulate(hit, axis=1)  # from the first hit outward
        if member is not None:
            past &= member
        lv[:, idx] = np.where(past, top, lv[:, idx])
    return lv, s, v


def _mark_recovery(lv, s, v, t_k, volume, look_ahead_s):
    """In the samples where every candidate is in conflict, mark those that regain
    ``volume`` soonest.

    The time to regain along a candidate is the time its manoeuvre takes plus, along the
    straight line from there, the end of the first loss interval within the look-ahead
    (its end, the look-ahead, if the loss lasts past it; nothing if there is no loss),
    the latest over the traffic. The candidates within `RECOVERY_TOLERANCE_S` of the
    soonest get `RECOVERY`. The other samples' rows of ``lv`` (S, K) are unchanged.
    """
    every = (lv > 0).all(axis=1)
    if lv.shape[1] == 0 or not every.any():
        return lv
    _, t_out = violation_interval(s[every], v[every], volume, look_ahead_s)
    latest = np.nanmax(np.where(np.isnan(t_out), 0.0, t_out), axis=2)
    regain = t_k[every] + np.nan_to_num(latest)
    best = regain <= regain.min(axis=1, keepdims=True) + RECOVERY_TOLERANCE_S
    lv = lv.copy()
    lv[every] = np.where(best, RECOVERY, lv[every])
    return lv


def _early(early_level, shape):
    return np.broadcast_to(np.asarray(-1 if early_level is None else early_level), shape)


def _traffic(si, vi, n):
    """The traffic's positions and velocities as (S, N, 3) for ``n`` samples."""
    si = np.asarray(si, float)
    vi = np.asarray(vi, float)
    if si.ndim == 2:
        si = np.broadcast_to(si, (n, *si.shape))
    if vi.ndim == 2:
        vi = np.broadcast_to(vi, (n, *vi.shape))
    return si, vi


def _direction_candidates(so, vo, turn_rate_rps, n, step):
    """The turn candidates of S samples in the output's order: own positions and
    velocities (S, 2n+1, 3) when each track is reached, the times (S, 2n+1), and the time
    of one step (S,) (0 where the turn rate is 0: no turn, no time)."""
    k = np.arange(n + 1)
    vx, vy = vo[:, 0].tolist(), vo[:, 1].tolist()
    gs = np.array([math.hypot(a, b) for a, b in zip(vx, vy, strict=True)])
    psi0 = [math.atan2(b, a) for a, b in zip(vx, vy, strict=True)]  # from +x anticlockwise
    sin0 = np.array([math.sin(a) for a in psi0])
    cos0 = np.array([math.cos(a) for a in psi0])
    turning = turn_rate_rps > 0
    rate = np.where(turning, turn_rate_rps, 1.0)
    t_k = np.where(turning[:, None], k * step / rate[:, None], 0.0)  # (S, n+1)
    dt = np.where(turning, step / rate, 0.0)
    radius = gs / rate
    turns = turning[:, None]
    pz = so[:, 2:3] + vo[:, 2:3] * t_k
    sides = []
    for side in (1, -1):  # +1 left (counter-clockwise), -1 right
        psi = np.asarray(psi0)[:, None] + side * k * step
        # centre of the turn to the side of the turn, then along the circle
        cx = so[:, 0] - side * radius * sin0
        cy = so[:, 1] + side * radius * cos0
        arc = (side * radius)[:, None]
        px = np.where(turns, cx[:, None] + arc * np.sin(psi), so[:, :1])
        py = np.where(turns, cy[:, None] - arc * np.cos(psi), so[:, 1:2])
        pos = np.stack([px, py, pz], axis=-1)  # own position at the track
        g = gs[:, None]
        vel = np.stack(
            [g * np.cos(psi), g * np.sin(psi), np.broadcast_to(vo[:, 2:3], psi.shape)], axis=-1
        )
        sides.append((pos, vel))
    (lp, lvel), (rp, rvel) = sides
    # left from 180 deg to 0, then right from 1 deg to 180
    pos = np.concatenate([lp[:, ::-1], rp[:, 1:]], axis=1)
    vel = np.concatenate([lvel[:, ::-1], rvel[:, 1:]], axis=1)
    times = np.concatenate([t_k[:, ::-1], t_k[:, 1:]], axis=1)
    return pos, vel, times, dt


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
    the level of each (M,) int, 0 for a conflict-free track. `direction_bands_many` is
    the same for many samples at once.
    """
    si, vi = np.atleast_2d(np.asarray(si, float)), np.atleast_2d(np.asarray(vi, float))
    early = None if early_level is None else np.asarray(early_level)[None]
    off, lv = direction_bands_many(
        np.asarray(so, float)[None],
        np.asarray(vo, float)[None],
        si[None],
        vi[None],
        [turn_rate_rps],
        levels,
        step_deg,
        span_deg,
        banded,
        early,
        recovery,
        look_ahead_s,
    )
    return off, lv[0]


def direction_bands_many(
    so,
    vo,
    si,
    vi,
    turn_rate_rps,
    levels=DO365B_PHASE1_ALERTS,
    step_deg: float = 1.0,
    span_deg: float = 180.0,
    banded=(2, 3),
    early_level=None,
    recovery: bool = False,
    look_ahead_s: float = 180.0,
) -> tuple[np.ndarray, np.ndarray]:
    """`direction_bands` of S samples at once, each row the same as one call.

    ``so``, ``vo`` (S, 3); ``si``, ``vi`` (S, N, 3) (or (N, 3) for the same traffic in
    every sample); ``turn_rate_rps`` (S,); ``early_level`` None, an int or (S, N).
    Returns the track offsets (M,) and the levels (S, M).
    """
    so, vo = np.asarray(so, float), np.asarray(vo, float)
    turn = np.asarray(turn_rate_rps, float).reshape(-1)
    m = so.shape[0]
    si, vi = _traffic(si, vi, m)
    n = round(span_deg / step_deg)
    step = math.radians(step_deg)
    early = _early(early_level, si.shape[:2])
    pos, vel, times, dt = _direction_candidates(so, vo, turn, n, step)
    top = max(banded)
    groups = (
        (np.arange(n, -1, -1), None),
        (np.concatenate([[n], np.arange(n + 1, 2 * n + 1)]), None),
    )
    lv, s, v = _candidate_levels(pos, vel, times, si, vi, levels, banded, early, dt, groups)
    if recovery:
        lv = _mark_recovery(lv, s, v, times, levels[top - 1].volume, look_ahead_s)
    ang = np.arange(n + 1) * step
    offsets = -np.degrees(ang)
    right = -np.degrees(-ang)
    return np.concatenate([offsets[::-1], right[1:]]), lv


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
    `vertical_speed_bands_many` is the same for many samples at once.
    """
    si, vi = np.atleast_2d(np.asarray(si, float)), np.atleast_2d(np.asarray(vi, float))
    early = None if early_level is None else np.asarray(early_level)[None]
    ((vs, lv),) = vertical_speed_bands_many(
        np.asarray(so, float)[None],
        np.asarray(vo, float)[None],
        si[None],
        vi[None],
        vertical_accel_mps2,
        [vs_min_mps],
        [vs_max_mps],
        levels,
        step_mps,
        banded,
        early,
        recovery,
        look_ahead_s,
    )
    return vs, lv


def vertical_speed_bands_many(
    so,
    vo,
    si,
    vi,
    vertical_accel_mps2: float,
    vs_min_mps,
    vs_max_mps,
    levels=DO365B_PHASE1_ALERTS,
    step_mps: float = 100.0 * FPM,
    banded=(2, 3),
    early_level=None,
    recovery: bool = False,
    look_ahead_s: float = 180.0,
) -> list[tuple[np.ndarray, np.ndarray]]:
    """`vertical_speed_bands` of S samples at once: a (vertical speeds, levels) pair per
    sample, each the same as one call.

    ``so``, ``vo`` (S, 3); ``si``, ``vi`` (S, N, 3) (or (N, 3)); ``vs_min_mps`` and
    ``vs_max_mps`` (S,); ``early_level`` None, an int or (S, N). The samples whose
    candidates are the same speeds are computed together.
    """
    so, vo = np.asarray(so, float), np.asarray(vo, float)
    m = so.shape[0]
    lo = np.asarray(vs_min_mps, float).reshape(-1)
    hi = np.asarray(vs_max_mps, float).reshape(-1)
    if not (vertical_accel_mps2 > 0 and step_mps > 0 and (lo <= hi).all()):
        bad = int(np.argmin(lo <= hi)) if lo.size else 0
        raise ValueError(
            "vertical_speed_bands needs vertical_accel_mps2 > 0, step_mps > 0 and "
            f"vs_min_mps <= vs_max_mps, got {vertical_accel_mps2!r}, {step_mps!r}, "
            f"{float(lo[bad])!r}, {float(hi[bad])!r}"
        )
    si, vi = _traffic(si, vi, m)
    early = _early(early_level, si.shape[:2])
    eps = 1e-9
    first = [math.ceil(float(a) / step_mps - eps) for a in lo]
    last = [math.floor(float(b) / step_mps + eps) + 1 for b in hi]
    top = max(banded)
    dt = step_mps / vertical_accel_mps2
    out: list = [None] * m
    for grid in dict.fromkeys(zip(first, last, strict=True)):  # one candidate set at a time
        rows = np.flatnonzero([(a, b) == grid for a, b in zip(first, last, strict=True)])
        vs = step_mps * np.arange(*grid)
        vz0 = vo[rows, 2]
        t_k = np.abs(vs[None] - vz0[:, None]) / vertical_accel_mps2  # (R, M)
        pos = np.empty((len(rows), len(vs), 3))
        pos[..., :2] = so[rows, None, :2] + vo[rows, None, :2] * t_k[..., None]
        pos[..., 2] = so[rows, None, 2] + 0.5 * (vz0[:, None] + vs[None]) * t_k
        vel = np.empty((len(rows), len(vs), 3))
        vel[..., :2] = vo[rows, None, :2]
        vel[..., 2] = vs[None]
        up = vs[None] >= vz0[:, None]
        order = np.arange(len(vs))
        groups = ((order, up), (order[::-1], ~up[:, ::-1]))  # up, down
        lv, s, v = _candidate_levels(
            pos,
            vel,
            t_k,
            si[rows],
            vi[rows],
            levels,
            banded,
            early[rows],
            np.full(len(rows), dt),
            groups,
        )
        if recovery:
            lv = _mark_recovery(lv, s, v, t_k, levels[top - 1].volume, look_ahead_s)
        for j, r in enumerate(rows.tolist()):
            out[r] = (vs, lv[j])
    return out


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
