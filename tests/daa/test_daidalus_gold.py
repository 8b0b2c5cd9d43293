"""The project's DO-365 alerting against NASA DAIDALUS v2.0.4's, on its gold files.

tests/daa/data/README.md says how the gold files were made (benchmarks/daidalus_gold.sh):
DaidalusAlerting with DO_365B_no_SUM, hysteresis and persistence 0, alerting 1 of 1.
"""

from __future__ import annotations

import csv
import pathlib

import numpy as np
import pytest

from cosim.daafile import read_daa, relative_states
from guidance import daa

DATA = pathlib.Path(__file__).parent / "data"
FILES = sorted(DATA.glob("*/*.daa"))
UNIT = {"nmi": daa.NMI, "ft": daa.FT, "m": 1.0, "s": 1.0, "knot": daa.KNOT, "fpm": daa.FPM}


def _gold(path: pathlib.Path) -> dict[str, np.ndarray]:
    """The DaidalusAlerting CSV as SI columns (nan where empty or infinite)."""
    with path.open() as fh:
        rows = list(csv.reader(fh))
    head = [h.strip() for h in rows[0]]
    units = [u.strip().strip("[]") for u in rows[1]]
    out: dict[str, list] = {h: [] for h in head}
    for r in rows[2:]:
        for h, u, x in zip(head, units, r, strict=True):
            x = x.strip()
            if h in ("Ownship", "Traffic"):
                out[h].append(x)
                continue
            try:
                val = float(x)
            except ValueError:  # '', 'infty', '-infty'
                val = np.nan
            out[h].append(val * UNIT.get(u, 1.0))
    return {h: np.array(v) for h, v in out.items()}


def _compare(path: pathlib.Path):
    d = read_daa(path)
    s, v = relative_states(d)
    levels = daa.alert_levels(d.times, s, v)
    g = _gold(path.with_suffix(".alerting.csv"))
    ti = np.searchsorted(d.times, g["Time"])
    assert np.allclose(d.times[ti], g["Time"], atol=1e-6)
    ai = np.array([d.names.index(n) - 1 for n in g["Traffic"]])
    ss, vv = s[ti, ai], v[ti, ai]
    return {
        "level": (levels[ti, ai], g["Alert Level"].astype(int)),
        "hmd": (daa.hmd(ss, vv), g["Projected HMD"]),
        "vmd": (daa.vmd(ss, vv), g["Projected VMD"]),
        "tcpa": (daa.tcpa(ss, vv), g["Projected TCPA"]),
        "h_sep": (np.hypot(ss[:, 0], ss[:, 1]), g["Horizontal Separation"]),
        "t_corrective": (
            daa.time_to_loss(ss, vv, daa.DO365_PHASE1),
            g["Time to Volume of Alert(2)"],
        ),
    }


@pytest.fixture(scope="module")
def compared():
    assert len(FILES) >= 50, "the gold set has DAIDALUS's examples and 50 encounters"
    return {f: _compare(f) for f in FILES}


def test_gold_set_covers_every_level(compared):
    ref = np.concatenate([c["level"][1] for c in compared.values()])
    assert {0, 1, 2, 3} <= set(ref.tolist())
    assert any(f.parent.name == "daidalus" for f in compared)


def test_alert_level_matches_daidalus(compared):
    mine = np.concatenate([c["level"][0] for c in compared.values()])
    ref = np.concatenate([c["level"][1] for c in compared.values()])
    agree = float((mine == ref).mean())
    assert mine.size > 5000
    assert agree >= 0.99, f"alert level agrees on {agree:.2%} of {mine.size} (time, target) pairs"


@pytest.mark.parametrize("key", ["hmd", "vmd", "h_sep"])
def test_miss_distances_match_daidalus(compared, key):
    mine = np.concatenate([c[key][0] for c in compared.values()])
    ref = np.concatenate([c[key][1] for c in compared.values()])
    err = np.abs(mine - ref)
    assert (err <= np.maximum(1.0, 0.01 * np.abs(ref))).all(), np.max(err)


def test_tcpa_matches_daidalus(compared):
    mine = np.concatenate([c["tcpa"][0] for c in compared.values()])
    ref = np.concatenate([c["tcpa"][1] for c in compared.values()])
    err = np.abs(mine - ref)
    # 1 % (or 0.01 s near zero; DAIDALUS prints 10 decimals)
    assert (err <= np.maximum(0.01, 0.01 * ref)).all(), np.max(err)


def test_time_to_loss_matches_daidalus(compared):
    mine = np.concatenate([c["t_corrective"][0] for c in compared.values()])
    ref = np.concatenate([c["t_corrective"][1] for c in compared.values()])
    # DAIDALUS prints the look-ahead (180 s) or infinity where there is no loss
    ref = np.where(ref >= 180.0 - 1e-9, np.nan, ref)
    both = ~np.isnan(mine) & ~np.isnan(ref)
    assert float((np.isnan(mine) == np.isnan(ref)).mean()) >= 0.99
    assert both.sum() > 500
    err = np.abs(mine - ref)[both]
    assert float((err <= np.maximum(0.01, 0.01 * ref[both])).mean()) >= 0.99
