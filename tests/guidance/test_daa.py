"""guidance.daa: the DO-365 well clear, its violation interval, alert levels and filters."""

from __future__ import annotations

import numpy as np
import pytest

from guidance import daa
from guidance.daa import FT, NMI, AlertFilter, AlertState, WellClear

VOLUMES = [
    daa.DO365_PHASE1,
    daa.DO365_PREVENTIVE,
    WellClear(dthr_m=1000.0, zthr_m=150.0, tthr_s=20.0, dmod_m=1500.0, hmd_m=800.0, tcoa_s=10.0),
    WellClear(dthr_m=1200.0, zthr_m=150.0, tthr_s=20.0, dmod_m=900.0, hmd_m=1500.0),
]


def _random_geometries(n, seed):
    rng = np.random.default_rng(seed)
    s = rng.uniform(-8000, 8000, (n, 3))
    s[:, 2] = rng.uniform(-600, 600, n)
    v = rng.uniform(-150, 150, (n, 3))
    v[:, 2] = rng.uniform(-15, 15, n)
    # half of them aimed near the intruder, so that many lose the well clear
    aim = -s / rng.uniform(40, 160, (n, 1)) + rng.normal(0, 15, (n, 3))
    v[::2] = aim[::2]
    return s, v


@pytest.mark.parametrize("vol", VOLUMES)
def test_interval_matches_sampled_instantaneous_test(vol):
    # The closed-form interval against the instantaneous test sampled along the line.
    s, v = _random_geometries(2000, 7)
    dt = 0.1
    ts = np.arange(0, 1801) * dt
    t_in, t_out = daa.violation_interval(s, v, vol, 180.0)
    lost = daa.well_clear_lost(s[None] + v[None] * ts[:, None, None], v[None], vol)
    seen = lost.any(axis=0)
    found = ~np.isnan(t_in)
    # every sampled loss is found; a found interval missed by the samples is shorter than dt
    assert not (seen & ~found).any()
    assert ((t_out - t_in)[found & ~seen] < dt).all()
    both = seen & found
    assert both.sum() > 150  # the sample has many losses
    first = ts[np.argmax(lost, axis=0)]
    assert np.all(np.abs(first - t_in)[both] <= dt + 1e-9)
    # the first interval ends where the sampled loss first ends (or at the look-ahead)
    after = ts[:, None] >= t_out[None, :] + dt
    ends_ok = ~(lost & after & (ts[:, None] <= t_out[None, :] + 2 * dt)).any(axis=0)
    assert ends_ok[both].all()


def test_head_on_level():
    # head-on at 100 m/s closure, same altitude, starting 10 km apart
    s = np.array([10_000.0, 0.0, 0.0])
    v = np.array([-100.0, 0.0, 0.0])
    d = 0.66 * NMI
    # tau_mod = (D^2 - r^2) / (r . v) = TTHR  <=>  r^2 - 35 * 100 r - D^2 = 0
    r = (3500.0 + np.sqrt(3500.0**2 + 4 * d**2)) / 2
    t_in, t_out = daa.violation_interval(s, v)
    assert t_in == pytest.approx((10_000 - r) / 100.0, rel=1e-12)
    assert t_out == pytest.approx((10_000 + d) / 100.0, rel=1e-12)
    assert daa.tcpa(s, v) == pytest.approx(100.0)
    assert daa.hmd(s, v) == pytest.approx(0.0, abs=1e-9)
    assert daa.hmd(s, v, look_ahead_s=50.0) == pytest.approx(5000.0)
    assert not daa.well_clear_lost(s, v)
    assert daa.well_clear_lost(s + v * (t_in + 0.01), v)
    # 451 ft above: never lost; 449 ft: lost
    assert np.isnan(daa.time_to_loss(s + np.array([0, 0, 451 * FT]), v))
    assert daa.time_to_loss(s + np.array([0, 0, 449 * FT]), v) == pytest.approx(t_in)


def test_hmd_filter_and_diverging():
    d = 0.66 * NMI
    v = np.array([-100.0, 0.0, 0.0])
    # passes 1.01 DTHR abeam: the tau test is filtered out by HMD*, never lost
    s = np.array([5000.0, 1.01 * d, 0.0])
    assert np.isnan(daa.time_to_loss(s, v))
    # diverging outside DTHR: not lost, no future loss
    s = np.array([-2000.0, 0.0, 0.0])
    assert not daa.well_clear_lost(s, v)
    assert np.isnan(daa.time_to_loss(s, v))
    # inside DTHR: lost now, t_in == 0
    s = np.array([500.0, 0.0, 50.0])
    assert daa.well_clear_lost(s, v) and daa.time_to_loss(s, v) == 0.0


def test_vertical_and_vmd():
    s = np.array([0.0, 0.0, 1000.0])
    v = np.array([0.0, 0.0, -10.0])  # co-located horizontally, closing 10 m/s vertically
    t_in, t_out = daa.violation_interval(s, v)
    assert t_in == pytest.approx((1000 - 450 * FT) / 10)
    assert t_out == pytest.approx((1000 + 450 * FT) / 10)
    assert daa.vmd(s, v) == 0.0
    assert daa.vmd(s, v, look_ahead_s=50.0) == pytest.approx(500.0)
    assert daa.vmd(s, -v) == pytest.approx(1000.0)


def test_shapes_and_nmac():
    s, v = _random_geometries(24, 1)
    out = daa.well_clear_lost(s.reshape(2, 3, 4, 3), v.reshape(2, 3, 4, 3))
    assert out.shape == (2, 3, 4)
    assert np.array_equal(out.ravel(), daa.well_clear_lost(s, v))
    assert daa.nmac(
        np.array([[100.0, 100.0, 20.0], [160.0, 0.0, 0.0], [0.0, 0.0, 31.0]])
    ).tolist() == [
        True,
        False,
        False,
    ]
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 3\)"):
        daa.well_clear_lost(np.zeros(2), np.zeros(2))
    with pytest.raises(ValueError, match="dthr_m"):
        WellClear(dthr_m=-1, zthr_m=1, tthr_s=1, dmod_m=1, hmd_m=1)


def test_alert_levels_rise_in_order_head_on():
    # head-on closing at 100 m/s from 20 km: preventive/corrective before warning
    ts = np.arange(0, 260.0)
    s0 = np.array([20_000.0, 0.0, 0.0])
    v = np.array([-100.0, 0.0, 0.0])
    s = (s0 + v * ts[:, None])[:, None, :]
    vv = np.broadcast_to(v, s.shape)
    lv = daa.alert_levels(ts, s, vv)[:, 0]
    t_loss = daa.time_to_loss(s0, v)
    first = {k: ts[np.argmax(lv >= k)] for k in (1, 2, 3)}
    # level 2 alerts when the loss is less than 55 s ahead, level 3 when less than 25 s
    assert first[2] == np.floor(t_loss - 55) + 1
    assert first[3] == np.floor(t_loss - 25) + 1
    assert first[1] == first[2]  # same horizontal volume, same altitude
    assert lv.max() == 3 and lv[-1] == 0  # passed and diverging at the end


def test_early_alerting_time_keeps_level():
    # a time to loss that jumps from 20 s to 40 s: the warning is kept (early time 55 s)
    lvs = daa.DO365B_PHASE1_ALERTS
    st = AlertState(1, lvs)
    t_in = [20.0, 40.0, 60.0, 50.0, 70.0, 80.0]

    def raw(k):
        return lambda prev: daa._raw_from_times(np.full((3, 1), t_in[k]), lvs, prev)

    out = [int(st.update_raw(float(k), raw(k))[0]) for k in range(len(t_in))]
    # 40 s: warning kept (early 55 s); 60 s: nothing (corrective needs < 55 s from a
    # warning); 50 s: corrective; 70 s: corrective kept (early 75 s); 80 s: none
    assert out == [3, 3, 0, 2, 2, 0]


def test_m_of_n_and_persistence():
    def run(filt, raws, dt=1.0):
        st = AlertState(1, filt=filt)
        return [
            int(st.update_raw(k * dt, lambda prev, r=r: np.array([r]))[0])
            for k, r in enumerate(raws)
        ]

    raws = [0, 2, 0, 2, 2, 0, 0, 0, 3, 0]
    assert run(AlertFilter(), raws) == raws
    # 2 of 3: a level needs two of the last three raw levels
    assert run(AlertFilter(hysteresis_s=None, m=2, n=3), raws) == [0, 0, 0, 2, 2, 2, 0, 0, 0, 0]
    # persistence 3 s holds a level raised at 1 s until 4 s
    held = run(AlertFilter(hysteresis_s=10.0, persistence_s=3.0), raws)
    assert held == [0, 2, 2, 2, 2, 0, 0, 0, 3, 3]
    # hysteresis 0 forgets between updates: persistence has no effect
    assert run(AlertFilter(hysteresis_s=0.0, persistence_s=3.0), raws) == raws
    with pytest.raises(ValueError, match="m <= n"):
        AlertFilter(m=3, n=2)


def _noisy_series(k=1500, n=4, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(k) * 0.1
    s0 = rng.uniform(-9000, 9000, (n, 3))
    s0[:, 2] = rng.uniform(-300, 300, n)
    v = -s0 / rng.uniform(60, 150, (n, 1)) + rng.normal(0, 10, (n, 3))
    s = s0[None] + v[None] * t[:, None, None] + rng.normal(0, 30, (k, n, 3))
    vv = np.broadcast_to(v, (k, n, 3)) + rng.normal(0, 3, (k, n, 3))
    return t, s, vv


def test_scan_equals_the_state_machine_and_batches_chain():
    t, s, v = _noisy_series()
    fast = daa.alert_levels(t, s, v)
    st = AlertState(s.shape[1])
    ref = np.array([st.update(t[k], s[k], v[k]) for k in range(len(t))])
    assert np.array_equal(fast, ref)
    assert set(np.unique(fast).tolist()) == {0, 1, 2, 3}
    # the early alerting time matters on this series: without it the levels differ
    plain = tuple(
        daa.AlertLevel(lv.name, lv.volume, lv.alerting_time_s) for lv in daa.DO365B_PHASE1_ALERTS
    )
    assert not np.array_equal(daa.alert_levels(t, s, v, plain), fast)
    # in two batches, the second told the first's last level
    k = 700
    first = daa.alert_levels(t[:k], s[:k], v[:k])
    second = daa.alert_levels(t[k:], s[k:], v[k:], previous=first[-1])
    assert np.array_equal(np.concatenate([first, second]), fast)
    # a non-identity filter goes through the state machine, batches chain there too
    f = AlertFilter(hysteresis_s=None, m=2, n=3)
    whole = daa.alert_levels(t, s, v, filt=f)
    st = AlertState(s.shape[1], filt=f)
    ref = np.array([st.update(t[j], s[j], v[j]) for j in range(len(t))])
    assert np.array_equal(whole, ref)
