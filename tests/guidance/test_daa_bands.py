"""guidance.daa_bands: vertical-speed bands, recovery candidates, band intervals.

The direction bands' own checks and the comparison of both kinds with DAIDALUS are in
tests/daa/test_daidalus_bands.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance import daa, daa_bands
from guidance.daa import FPM
from guidance.daa_bands import RECOVERY

G = 9.80665


def _geometries(n, seed):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        so = np.zeros(3)
        vo = np.array([*rng.uniform(-120, 120, 2), rng.uniform(-10, 10)])
        si = np.array([*rng.uniform(-9000, 9000, 2), rng.uniform(-400, 400)])
        vi = np.array([*rng.uniform(-100, 100, 2), rng.uniform(-8, 8)])
        if rng.random() < 0.6:  # aimed at the own path, many in conflict
            vi[:2] = (vo[:2] * rng.uniform(30, 90) - si[:2]) / rng.uniform(30, 90)
        out.append((so, vo, si[None], vi[None]))
    return out


@pytest.mark.parametrize("kind", ["direction", "vertical"])
def test_the_current_manoeuvre_has_the_raw_alert_level(kind):
    """The band of the current track (offset 0) or of the current vertical speed (on the
    grid) is the straight line's raw alert level where that is corrective or warning."""
    seen = set()
    for so, vo, si, vi in _geometries(400, 3):
        if kind == "direction":
            values, lv = daa_bands.direction_bands(so, vo, si, vi, math.radians(3.0))
            now = int(np.argmin(np.abs(values)))
        else:
            vo = vo.copy()
            vo[2] = round(vo[2] / (100 * FPM)) * 100 * FPM  # on the grid
            values, lv = daa_bands.vertical_speed_bands(so, vo, si, vi, G / 4, -30.0, 30.0)
            now = int(np.argmin(np.abs(values - vo[2])))
        raw = int(daa.raw_alert_level(so - si, vo - vi)[0])
        want = raw if raw >= 2 else 0
        # a current loss of well clear makes every candidate unreachable (the top level)
        assert lv[now] == want or (lv[now] == 3 and daa.well_clear_lost(so - si, vo - vi)[0])
        seen.add(want)
    assert seen == {0, 2, 3}


def test_vertical_bands_grid_and_symmetry():
    # a level target straight ahead, 200 ft above: climbing is the conflict, a descent of
    # a few thousand fpm is free; the mirror geometry (target below) gives mirror bands
    so, vo = np.zeros(3), np.array([100.0, 0.0, 0.0])
    up = daa_bands.vertical_speed_bands(
        so, vo, [[12000, 0, 200 * 0.3048]], [[-100, 0, 0]], G / 4, -6000 * FPM, 6000 * FPM
    )
    down = daa_bands.vertical_speed_bands(
        so, vo, [[12000, 0, -200 * 0.3048]], [[-100, 0, 0]], G / 4, -6000 * FPM, 6000 * FPM
    )
    vs, lv = up
    assert vs.shape == (121,) and vs[0] == pytest.approx(-6000 * FPM)
    np.testing.assert_allclose(np.diff(vs), 100 * FPM)
    # one warning band around level flight, reaching further up (to pass above the target
    # the climb must clear 650 ft by the encounter 60 s ahead, a descent only 250 ft)
    ((lo, hi, level),) = [b for b in daa_bands.band_intervals(vs / FPM, lv) if b[2]]
    assert level == 3 and lo < 0 < hi and hi > -lo
    assert lv[0] == 0 and lv[-1] == 0
    np.testing.assert_allclose(down[0], -vs[::-1])
    assert np.array_equal(down[1], lv[::-1])
    with pytest.raises(ValueError, match="vertical_accel_mps2"):
        daa_bands.vertical_speed_bands(so, vo, [[1, 0, 0]], [[0, 0, 0]], 0.0, -1.0, 1.0)


def _regain_by_sampling(s, v, t_k, look_ahead_s, dt=0.05):
    """Brute force: the time the straight line from each candidate regains the well clear
    (the end of its first loss within the look-ahead), plus the manoeuvre time."""
    t = np.arange(0.0, look_ahead_s + dt / 2, dt)
    out = np.zeros(len(t_k))
    for i in range(len(t_k)):
        worst = 0.0
        for j in range(s.shape[1]):
            lost = daa.well_clear_lost(
                s[i, j] + v[i, j] * t[:, None], np.broadcast_to(v[i, j], (len(t), 3))
            )
            if lost.any():
                first = int(np.argmax(lost))
                after = np.flatnonzero(~lost[first:])
                worst = max(worst, t[first + after[0]] if after.size else look_ahead_s)
        out[i] = t_k[i] + worst
    return out


def test_recovery_directions_regain_the_well_clear_soonest():
    # head-on, 6 km apart at the same altitude: every track is in conflict (a warning)
    so, vo = np.zeros(3), np.array([100.0, 0.0, 0.0])
    si, vi = np.array([[6000.0, 300.0, 0.0]]), np.array([[-100.0, 0.0, 0.0]])
    turn = math.radians(3.0)
    _, plain = daa_bands.direction_bands(so, vo, si, vi, turn, step_deg=10.0)
    off, lv = daa_bands.direction_bands(so, vo, si, vi, turn, step_deg=10.0, recovery=True)
    assert (plain > 0).all()
    rec = lv == RECOVERY
    assert rec.any() and not rec.all()
    assert np.array_equal(lv[~rec], plain[~rec])
    # the same candidates by brute force: own state when each track is reached
    k = np.abs(off) / 10.0
    t_k = np.radians(np.abs(off)) / turn
    radius = 100.0 / turn
    side = np.where(off <= 0, 1.0, -1.0)  # offsets < 0 are to the left (counter-clockwise)
    psi = side * np.radians(np.abs(off))
    pos = np.stack([side * radius * np.sin(psi), radius * (1 - np.cos(psi)), 0 * k], axis=-1)
    pos[:, 1] *= side
    vel = np.stack([100 * np.cos(psi), 100 * np.sin(psi), 0 * k], axis=-1)
    s = pos[:, None] - (si[None] + vi[None] * t_k[:, None, None])
    v = vel[:, None] - vi[None]
    regain = _regain_by_sampling(s, v, t_k, 180.0)
    best = regain.min()
    assert (regain[rec] <= best + daa_bands.RECOVERY_TOLERANCE_S + 0.1).all()
    assert (regain[~rec] > best + daa_bands.RECOVERY_TOLERANCE_S - 0.1).all()
    # with some track free there is no recovery
    _, lv = daa_bands.direction_bands(so, vo, [[15000, 0, 0]], vi, turn, recovery=True)
    assert (lv != RECOVERY).all() and (lv == 0).any()


def test_vertical_recovery_when_every_speed_is_in_conflict():
    so, vo = np.zeros(3), np.array([100.0, 0.0, 0.0])
    _, lv = daa_bands.vertical_speed_bands(
        so, vo, [[2500, 0, 0]], [[-100, 0, 0]], G / 4, -2000 * FPM, 2000 * FPM, recovery=True
    )
    assert (lv != 0).all() and (lv == RECOVERY).any()


def test_band_intervals():
    assert daa_bands.band_intervals([1, 2, 3, 4, 5], [0, 0, 2, 2, 0]) == [
        (1.0, 2.0, 0),
        (3.0, 4.0, 2),
        (5.0, 5.0, 0),
    ]
    assert daa_bands.band_intervals([], []) == []


def test_many_samples_at_once_are_each_sample_alone():
    """direction_bands_many and vertical_speed_bands_many: each row is the same as one call
    on that sample, with the samples' turn rates (one 0: no ground speed), vertical-speed
    ranges (so candidate sets of different sizes) and early levels all differing."""
    rng = np.random.default_rng(11)
    geo = _geometries(60, 12)
    so = np.array([g[0] for g in geo])
    vo = np.array([g[1] for g in geo])
    vo[7, :2] = 0.0
    si = np.array([np.vstack([g[2], g[2] * 0.7]) for g in geo])  # two traffic aircraft
    vi = np.array([np.vstack([g[3], -g[3]]) for g in geo])
    gs = np.hypot(vo[:, 0], vo[:, 1])
    turn = np.where(gs > 0, G * math.tan(math.radians(30)) / np.where(gs > 0, gs, 1), 0.0)
    early = rng.integers(-1, 4, (60, 2))
    vs_max = rng.uniform(0.5, 15.0, 60)
    off, lv = daa_bands.direction_bands_many(so, vo, si, vi, turn, early_level=early, recovery=True)
    vertical = daa_bands.vertical_speed_bands_many(
        so, vo, si, vi, G / 4, -vs_max, vs_max, early_level=early, recovery=True
    )
    assert lv.shape == (60, 361) and len({len(vs) for vs, _ in vertical}) > 3
    kinds = set()
    for j in range(60):
        o1, l1 = daa_bands.direction_bands(
            so[j], vo[j], si[j], vi[j], turn[j], early_level=early[j], recovery=True
        )
        np.testing.assert_array_equal(o1, off)
        np.testing.assert_array_equal(l1, lv[j])
        v1, w1 = daa_bands.vertical_speed_bands(
            so[j],
            vo[j],
            si[j],
            vi[j],
            G / 4,
            -vs_max[j],
            vs_max[j],
            early_level=early[j],
            recovery=True,
        )
        np.testing.assert_array_equal(v1, vertical[j][0])
        np.testing.assert_array_equal(w1, vertical[j][1])
        kinds.update(np.unique(np.concatenate([l1, w1])).tolist())
    assert kinds == {RECOVERY, 0, 2, 3}  # free, both levels and recovery all met
