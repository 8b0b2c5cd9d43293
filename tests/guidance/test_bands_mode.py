"""guidance.bands: the bands resolution (guidance.mode: bands)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance import daa_bands
from guidance.bands import BANDS_VERTICAL_ACCEL_MPS2, resolve_bands

BANK = math.radians(30.0)
PITCH = math.radians(20.0)


def _track_offset(d, v):
    """Offset of direction d from velocity v as the bands give it (deg, negative left)."""
    return -math.degrees(
        math.remainder(math.atan2(d[1], d[0]) - math.atan2(v[1], v[0]), 2 * math.pi)
    )


def test_clear_on_the_nominal_without_an_alert():
    p, v = np.zeros(3), np.array([100.0, 0.0, 0.0])
    dec, levels = resolve_bands(p, v, [1, 0, 0], [[40000, 0, 0]], [[-100, 0, 0]], BANK, PITCH)
    assert dec.status == "clear" and dec.mode == "bands"
    np.testing.assert_array_equal(dec.direction, [1, 0, 0])
    assert levels.tolist() == [0] and dec.conflicting == ()


def test_head_on_turns_to_the_closest_free_track():
    # head-on 15 km ahead: the own track is in a corrective band; the nominal is the track
    p, v = np.zeros(3), np.array([100.0, 0.0, 0.0])
    P, VT = np.array([[15000.0, 200.0, 0.0]]), np.array([[-100.0, 0.0, 0.0]])
    dec, levels = resolve_bands(p, v, [1, 0, 0], P, VT, BANK, PITCH)
    assert dec.status == "avoiding" and dec.conflicting == (0,)
    assert levels[0] >= 2
    turn = 9.80665 * math.tan(BANK) / 100.0
    off, lv = daa_bands.direction_bands(p, v, P, VT, turn, early_level=levels, recovery=True)
    free = off[lv == 0]
    want = free[np.argmin(np.abs(free))]
    assert _track_offset(dec.direction, v) == pytest.approx(want, abs=1e-9)
    assert dec.direction[2] == pytest.approx(0.0)  # at the nominal vertical speed
    assert np.linalg.norm(dec.direction) == pytest.approx(1.0)
    # the mirror image turns the other way
    dec2, _ = resolve_bands(p, v, [1, 0, 0], P * [1, -1, 1], VT, BANK, PITCH)
    assert _track_offset(dec2.direction, v) == pytest.approx(-want, abs=1e-9)


def test_vertical_speed_when_no_track_is_free_and_recovery_when_nothing_is():
    p, v = np.zeros(3), np.array([100.0, 0.0, 0.0])
    # 10 km head-on at the same altitude, a 2 deg bank: no track free, a climb or descent is
    P, VT = np.array([[10000.0, 0.0, 0.0]]), np.array([[-100.0, 0.0, 0.0]])
    slow = math.radians(2.0)
    dec, levels = resolve_bands(p, v, [1, 0, 0], P, VT, slow, math.radians(45.0))
    turn = 9.80665 * math.tan(slow) / 100.0
    _, lv = daa_bands.direction_bands(p, v, P, VT, turn, early_level=levels)
    vs, vlv = daa_bands.vertical_speed_bands(
        p, v, P, VT, BANDS_VERTICAL_ACCEL_MPS2, -100 * math.sin(math.radians(45.0)),
        100 * math.sin(math.radians(45.0)), early_level=levels,
    )  # fmt: skip
    assert (lv > 0).all() and (vlv == 0).any()
    assert dec.status == "avoiding"
    free = vs[vlv == 0]
    assert dec.direction[2] * 100.0 == pytest.approx(free[np.argmin(np.abs(free))], rel=1e-9)
    assert _track_offset(dec.direction, v) == pytest.approx(0.0, abs=1e-9)
    # 6 km: nothing is free; the recovery candidates
    P = np.array([[6000.0, 0.0, 0.0]])
    dec, levels = resolve_bands(p, v, [1, 0, 0], P, VT, slow, math.radians(45.0))
    assert dec.status == "recovering" and not dec.clears
    off, lv = daa_bands.direction_bands(p, v, P, VT, turn, early_level=levels, recovery=True)
    assert (lv != 0).all()
    rec = off[lv == daa_bands.RECOVERY]
    assert _track_offset(dec.direction, v) == pytest.approx(rec[np.argmin(np.abs(rec))], abs=1e-9)
