"""The field's metrics: NMAC and DO-365 well clear per state, per run (the observer), and
the weighted study estimates with their bootstrap intervals on data whose answer is known."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.observers import Trace
from cosim.studies.metrics import (
    DMOD_M,
    NMAC_H_M,
    NMAC_V_M,
    STUDY_KEYS,
    ZTHR_M,
    SeparationObserver,
    bootstrap,
    format_study,
    nmac,
    study_metrics,
    weighted_mean,
    well_clear_lost,
)

FT = 0.3048


def test_thresholds_are_the_published_ones():
    assert NMAC_H_M == pytest.approx(152.4)
    assert NMAC_V_M == pytest.approx(30.48)
    assert DMOD_M == pytest.approx(1222.32)
    assert ZTHR_M == pytest.approx(137.16)


def test_nmac_needs_both_separations_at_once():
    s = np.array(
        [[100.0, 100.0, 20.0], [100.0, 100.0, 40.0], [150.0, 30.0, 0.0], [0.0, 0.0, -30.0]]
    )
    assert list(nmac(s)) == [True, False, False, True]


@pytest.mark.parametrize(
    ("s", "v", "lost"),
    [
        ([1000.0, 0, 0], [0.0, 0, 0], True),  # inside DMOD, level
        ([1000.0, 0, 140.0], [0.0, 0, 0], False),  # inside DMOD, above ZTHR (137 m)
        ([1000.0, 0, -137.0], [0.0, 0, 0], True),
        # head-on at 100 m/s from 4,000 m: tau_mod = (DMOD^2 - r^2) / (s.v) = 36.3 s > 35
        ([4000.0, 0, 0], [-100.0, 0, 0], False),
        ([3800.0, 0, 0], [-100.0, 0, 0], True),  # 34.1 s
        ([3800.0, 0, 0], [100.0, 0, 0], False),  # diverging
        # closing fast but passing 1,300 m abeam: HMD > HMD* (1,222 m)
        ([2000.0, 1300.0, 0], [-200.0, 0, 0], False),
        ([2000.0, 1200.0, 0], [-200.0, 0, 0], True),
    ],
)
def test_well_clear_examples(s, v, lost):
    assert bool(well_clear_lost(np.array(s), np.array(v))) is lost


def test_well_clear_random_states_against_the_definition():
    rng = np.random.default_rng(4)
    s = rng.uniform(-6000, 6000, (5000, 3)) * np.array([1, 1, 0.1])
    v = rng.uniform(-250, 250, (5000, 3)) * np.array([1, 1, 0.05])
    got = well_clear_lost(s, v)
    for k in range(5000):
        sh, vh = s[k, :2], v[k, :2]
        r = math.hypot(*sh)
        sv = float(sh @ vh)
        if r <= DMOD_M:
            horiz = True
        elif sv < 0:
            t = -sv / float(vh @ vh)
            hmd = math.hypot(*(sh + t * vh))
            horiz = hmd <= DMOD_M and (DMOD_M**2 - r**2) / sv <= 35.0
        else:
            horiz = False
        assert bool(got[k]) == (horiz and abs(s[k, 2]) <= ZTHR_M)
    assert 0.02 < got.mean() < 0.5  # both outcomes are exercised


def test_separation_observer_over_batches():
    obs = SeparationObserver(2)
    tr = Trace(4, 2)
    t = np.arange(8) * 1.0
    own = np.zeros((8, 10))
    own[:, 0] = 100.0 * t
    own[:, 3] = 100.0
    tg = np.zeros((8, 2, 6))
    tg[:, 0, 0] = 700.0 - 100.0 * t  # head-on along x, 20 m above: meets at t = 3.5
    tg[:, 0, 2] = 20.0
    tg[:, 0, 3] = -100.0
    tg[:, 1, 1] = 5000.0  # far away abeam, 500 m above
    tg[:, 1, 2] = 500.0
    for b in range(2):
        tr.k0, tr.n = 4 * b, 4
        tr.t[:] = t[4 * b : 4 * b + 4]
        tr.own[:] = own[4 * b : 4 * b + 4]
        tr.targets[:] = tg[4 * b : 4 * b + 4]
        obs.steps_complete(tr)
    cols = obs.columns()
    assert cols["nmac"] is True and cols["lowc"] is True
    assert cols["min_hsep_m"] == pytest.approx(100.0)  # at t = 3 and 4: 100 m apart
    assert cols["min_vsep_m"] == pytest.approx(20.0)
    assert cols["vsep_at_min_hsep_m"] == pytest.approx(20.0)
    assert list(obs.nmac) == [True, False] and list(obs.lowc) == [True, False]


# --------------------------------------------------------------------------- estimates


def _rows(w, ne, nu, le=None, lu=None):
    le = ne if le is None else le
    lu = nu if lu is None else lu
    rows = []
    for i in range(len(w)):
        base = {"encounter": i, "weight": float(w[i]), "status": "ok"}
        rows.append({**base, "guidance.mode": "exact", "nmac": bool(ne[i]), "lowc": bool(le[i])})
        rows.append({**base, "guidance.mode": "off", "nmac": bool(nu[i]), "lowc": bool(lu[i])})
    return rows


def test_equal_weights_give_counts_and_duplicates_equal_double_weight():
    ne = np.array([0, 1, 0, 0, 1, 0])
    nu = np.array([1, 1, 0, 1, 1, 0])
    m = study_metrics(_rows(np.ones(6), ne, nu), n_boot=200).values
    assert m["p_nmac_equipped"] == pytest.approx(2 / 6)
    assert m["p_nmac_unequipped"] == pytest.approx(4 / 6)
    assert m["risk_ratio"] == pytest.approx(0.5)
    # encounter 1 twice with weight 1 == once with weight 2
    w2 = np.array([1, 2, 1, 1, 1, 1.0])
    a = study_metrics(_rows(w2, ne, nu), n_boot=10).values
    dup = _rows(np.ones(6), ne, nu) + [
        {**r, "encounter": 99} for r in _rows(np.ones(6), ne, nu) if r["encounter"] == 1
    ]
    b = study_metrics(dup, n_boot=10).values
    for key in ("p_nmac_equipped", "p_nmac_unequipped", "risk_ratio", "p_lowc_equipped"):
        assert a[key] == pytest.approx(b[key])
    assert set(STUDY_KEYS) <= set(a)


def test_importance_weights_recover_the_nominal_probability():
    # nominal x ~ U(0, 1), event x < 0.05 (p = 0.05); proposal density 10 on [0, 0.05)
    # and (1 - 0.5) / 0.95 elsewhere, so half the draws are events
    rng = np.random.default_rng(1)
    n = 20000
    inside = rng.random(n) < 0.5
    x = np.where(inside, rng.uniform(0, 0.05, n), rng.uniform(0.05, 1, n))
    q = np.where(x < 0.05, 10.0, 0.5 / 0.95)
    w = 1.0 / q
    ev = x < 0.05
    assert ev.mean() == pytest.approx(0.5, abs=0.02)
    assert weighted_mean(ev, w) == pytest.approx(0.05, rel=0.03)
    m = study_metrics(_rows(w, ev, ev), n_boot=300).values
    lo, hi = m["p_nmac_equipped_ci95"]
    assert lo < 0.05 < hi and hi - lo < 0.01


def test_bootstrap_interval_covers_the_truth_about_95_percent():
    rng = np.random.default_rng(7)
    p_true, n, covered, reps = 0.3, 300, 0, 200
    for _ in range(reps):
        w = rng.uniform(0.5, 2.0, n)
        x = rng.random(n) < p_true  # independent of w: the weighted mean estimates p_true
        (lo, hi), undefined = bootstrap(
            lambda i, x=x, w=w: weighted_mean(x[i], w[i]),
            n,
            n_boot=400,
            seed=int(rng.integers(1e9)),
        )
        assert undefined == 0
        covered += lo <= p_true <= hi
    assert 0.89 <= covered / reps <= 0.99


def test_study_intervals_are_each_statistics_own_bootstrap():
    """The study forms its six intervals from shared replicates and weighted sums; each
    is, to the bit, what `bootstrap` gives that statistic alone with the same seed."""
    from cosim.studies.metrics import _paired_intervals, _ratio

    rng = np.random.default_rng(11)
    n = 700
    w = rng.lognormal(0.0, 1.0, n)
    nu = rng.random(n) < 0.005  # rare: some replicates draw none
    ne = nu & (rng.random(n) < 0.3)
    lu = nu | (rng.random(n) < 0.2)
    le = lu & (rng.random(n) < 0.7)
    ne, nu, le, lu = (x.astype(float) for x in (ne, nu, le, lu))
    got = _paired_intervals(w, (ne, nu, le, lu), 300, 5)
    want = [
        bootstrap(lambda i, a=a, b=b: _ratio(a[i], b[i], w[i]), n, n_boot=300, seed=5)
        for a, b in ((ne, nu), (le, lu))
    ] + [
        bootstrap(lambda i, a=a: weighted_mean(a[i], w[i]), n, n_boot=300, seed=5)
        for a in (ne, nu, le, lu)
    ]
    assert got == want
    assert got[0][1] > 0  # some replicates without an unequipped NMAC: counted the same


def test_risk_ratio_of_a_known_system():
    # unequipped NMAC with probability 0.2; the system removes 3 in 4 of them
    rng = np.random.default_rng(3)
    n = 8000
    w = rng.uniform(0.2, 5.0, n)
    nu = rng.random(n) < 0.2
    ne = nu & (rng.random(n) < 0.25)
    lu = nu | (rng.random(n) < 0.3)
    le = lu & (rng.random(n) < 0.6)
    m = study_metrics(_rows(w, ne, nu, le, lu), n_boot=500).values
    lo, hi = m["risk_ratio_ci95"]
    assert lo < 0.25 < hi and hi - lo < 0.1
    true_lowc = 0.6  # P(le) / P(lu) = 0.6 by construction
    lo, hi = m["lowc_ratio_ci95"]
    assert lo < true_lowc < hi
    assert m["risk_ratio_undefined_replicates"] == 0
    text = format_study(study_metrics(_rows(w, ne, nu, le, lu), n_boot=50))
    assert "P(NMAC)" in text and "P(LoWC, DO-365 Phase I)" in text


def test_pairs_with_a_missing_or_failed_run_are_left_out():
    rows = _rows(np.ones(4), [0, 1, 0, 0], [1, 1, 0, 1])
    rows[0]["status"] = "failed"  # encounter 0's equipped run
    rows = [r for r in rows if not (r["encounter"] == 3 and r["guidance.mode"] == "off")]
    m = study_metrics(rows, n_boot=20).values
    assert m["encounters"] == 2 and m["encounters_left_out"] == 2
    assert m["p_nmac_unequipped"] == pytest.approx(0.5)


def test_no_unequipped_nmac_leaves_the_ratio_undefined():
    m = study_metrics(_rows(np.ones(5), [0] * 5, [0] * 5), n_boot=50)
    assert math.isnan(m.values["risk_ratio"])
    assert m.as_json()["risk_ratio"] is None and m.as_json()["risk_ratio_ci95"] == [None, None]


def test_unresolved_and_induced_nmacs_with_clopper_pearson():
    nu = np.array([1] * 20 + [0] * 30)
    ne = np.array([1] * 2 + [0] * 18 + [1] + [0] * 29)  # 2 kept, 1 induced
    m = study_metrics(_rows(np.ones(50), ne, nu), n_boot=20).values
    assert m["nmac_unresolved"] == 2 and m["nmac_induced"] == 1
    lo, hi = m["nmac_unresolved_share_ci95"]
    from scipy.stats import binomtest

    ref = binomtest(2, 20).proportion_ci(0.95, method="exact")
    assert (lo, hi) == pytest.approx((ref.low, ref.high), rel=1e-9)
    none = study_metrics(_rows(np.ones(50), np.zeros(50), nu), n_boot=20).values
    assert none["nmac_unresolved_share_ci95"][0] == 0.0
    assert none["nmac_unresolved_share_ci95"][1] == pytest.approx(1 - 0.025 ** (1 / 20))
    assert "bounds nothing" in format_study(study_metrics(_rows(np.ones(50), np.zeros(50), nu)))
