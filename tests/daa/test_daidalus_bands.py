"""Horizontal-direction and vertical-speed bands (guidance.daa) against DAIDALUS v2.0.4.

The gold files are DaidalusBatch's `Horizontal Direction Bands:` (tests/daa/data/README.md):
kinematic bands at 3 deg/s, DO-365B without SUM, hysteresis off. At every time, every
1-deg track offset more than 1 deg from a DAIDALUS band edge must have DAIDALUS's region
(NONE 0, MID corrective 2, NEAR warning 3): the band edges agree within 1 deg. Times at
which DAIDALUS shows recovery bands (every track in conflict) are left out: the project's
recovery rule is its own (guidance.daa: the candidates that regain the well clear
soonest), not DAIDALUS's.

The vertical-speed gold files are DaidalusBatch's `Vertical Speed Bands:` with the same
configuration (-6000 to 6000 fpm in 100 fpm steps, vertical acceleration 0.25 g): every
100-fpm candidate more than 100 fpm from a DAIDALUS band edge must have DAIDALUS's
region, recovery times and the times DAIDALUS gives no bands (the ownship's vertical
speed outside its range) left out.
"""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

from cosim.daafile import read_daa, relative_states
from guidance import daa, daa_bands

DATA = pathlib.Path(__file__).parent / "data"
REGION = {"NONE": 0, "FAR": 1, "MID": 2, "NEAR": 3}
LINE = re.compile(r"\s*\[(\S+) \[deg\], (\S+) \[deg\]\] (\w+)")


def _bands(path):
    out, t = {}, None
    for line in path.read_text().splitlines():
        if line.startswith("Time:"):
            t = float(line.split()[1])
            out[t] = [None, []]
        elif line.startswith("Ownship Horizontal Direction:"):
            out[t][0] = float(line.split()[3])
        elif line.startswith("  ["):
            m = LINE.match(line)
            out[t][1].append((float(m[1]), float(m[2]), m[3]))
    return out


def _compare(path, every=1):
    d = read_daa(path)
    gold = _bands(path.with_suffix(".hdir.txt"))
    s, v = relative_states(d)
    alert = daa.alert_levels(d.times, s, v)
    n = agree = recovery = 0
    for i in range(0, len(d.times), every):
        trk0, bands = gold[float(d.times[i])]
        if any(r == "RECOVERY" for *_, r in bands):
            recovery += 1
            continue
        off, lv = daa_bands.direction_bands(
            d.position[i, 0],
            d.velocity[i, 0],
            d.position[i, 1:],
            d.velocity[i, 1:],
            math.radians(3.0),
            early_level=alert[i],
        )
        edges = np.array([e for a, b, _ in bands for e in (a, b)])
        track = (trk0 + off) % 360
        near = np.abs((edges[None, :] - track[:, None] + 180) % 360 - 180).min(axis=1) <= 1.0
        lo = np.array([a for a, _, _ in bands])
        hi = np.array([b for _, b, _ in bands])
        reg = np.array([REGION[r] for *_, r in bands])
        inside = (track[:, None] >= lo[None]) & (track[:, None] <= hi[None])
        ref = reg[np.argmax(inside, axis=1)]
        keep = ~near
        n += int(keep.sum())
        agree += int((ref[keep] == lv[keep]).sum())
    return n, agree, recovery


@pytest.fixture(scope="module")
def compared():
    files = sorted(DATA.glob("*/*.daa"))
    assert len(files) >= 50
    # every other second of every file keeps the test short; the report covers them all
    return [_compare(f, every=2) for f in files]


def test_direction_bands_match_daidalus(compared):
    n = sum(c[0] for c in compared)
    agree = sum(c[1] for c in compared)
    assert n > 300_000
    assert agree / n >= 0.99, f"{agree / n:.4%} of {n} track samples agree"


def test_bands_shape_and_level():
    # head-on at the same altitude, 15 km apart, 100 m/s each: the loss is 39 s ahead,
    # a corrective band around the own track, the rest free
    off, lv = daa_bands.direction_bands(
        [0, 0, 0], [100, 0, 0], [[15000, 0, 0]], [[-100, 0, 0]], math.radians(3.0)
    )
    assert off.shape == lv.shape == (361,)
    assert off[0] == pytest.approx(-180) and off[-1] == pytest.approx(180)
    ahead = np.abs(off) <= 2
    assert (lv[ahead] == 2).all() and (lv[np.abs(off) >= 30] == 0).all()
    # a symmetric geometry gives symmetric bands
    assert np.array_equal(lv, lv[::-1])
    # 6 km apart every track is in conflict (DAIDALUS would show recovery bands)
    _, lv = daa_bands.direction_bands(
        [0, 0, 0], [100, 0, 0], [[6000, 0, 0]], [[-100, 0, 0]], math.radians(3.0)
    )
    assert (lv == 3).all()


VS_LINE = re.compile(r"\s*\[(\S+) \[fpm\], (\S+) \[fpm\]\] (\w+)")


def _vs_bands(path):
    out, t = {}, None
    for line in path.read_text().splitlines():
        if line.startswith("Time:"):
            t = float(line.split()[1])
            out[t] = []
        elif line.startswith("  ["):
            m = VS_LINE.match(line)
            out[t].append((float(m[1]), float(m[2]), m[3]))
    return out


def _compare_vs(path, every=2):
    d = read_daa(path)
    gold = _vs_bands(path.with_suffix(".vs.txt"))
    s, v = relative_states(d)
    alert = daa.alert_levels(d.times, s, v)
    n = agree = 0
    lim = 6000 * daa.FPM
    for i in range(0, len(d.times), every):
        bands = gold[float(d.times[i])]
        if not bands or any(r == "RECOVERY" for *_, r in bands):
            continue
        vs, lv = daa_bands.vertical_speed_bands(
            d.position[i, 0],
            d.velocity[i, 0],
            d.position[i, 1:],
            d.velocity[i, 1:],
            0.25 * 9.80665,
            -lim,
            lim,
            early_level=alert[i],
        )
        fpm = vs / daa.FPM
        edges = np.array([e for a, b, _ in bands for e in (a, b)])
        near = np.abs(edges[None, :] - fpm[:, None]).min(axis=1) <= 100.0 + 1e-6
        lo = np.array([a for a, _, _ in bands])
        hi = np.array([b for _, b, _ in bands])
        reg = np.array([REGION[r] for *_, r in bands])
        inside = (fpm[:, None] >= lo[None]) & (fpm[:, None] <= hi[None])
        ref = reg[np.argmax(inside, axis=1)]
        keep = ~near
        n += int(keep.sum())
        agree += int((ref[keep] == lv[keep]).sum())
    return n, agree


def test_vertical_speed_bands_match_daidalus():
    files = sorted(DATA.glob("*/*.daa"))
    assert len(files) >= 50 and all(f.with_suffix(".vs.txt").exists() for f in files)
    counts = [_compare_vs(f) for f in files]
    n = sum(c[0] for c in counts)
    agree = sum(c[1] for c in counts)
    assert n > 100_000
    assert agree / n >= 0.99, f"{agree / n:.4%} of {n} vertical-speed samples agree"
