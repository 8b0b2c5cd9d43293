"""The turning prediction's numerics: arcs of many targets, the tangent lines the
straight-line conflict test takes, the turn-rate estimate from the reports, and the
flight computer that uses them (guidance.prediction: turning)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance.detection import conflicts
from guidance.prediction import TurnRateEstimator, predict, predict_arcs, tangent_lines

RNG = np.random.default_rng(25)


def test_predict_arcs_is_predict_for_every_target_and_time():
    P = RNG.normal(0, 500, (5, 3))
    V = RNG.normal(0, 30, (5, 3))
    W = np.array([0.0, 0.05, -0.1, 1e-13, 0.3])
    dt = np.array([0.0, 0.5, 3.0, 40.0])
    pos, vel = predict_arcs(P, V, W, dt)
    assert pos.shape == vel.shape == (4, 5, 3)
    for k, t in enumerate(dt.tolist()):
        for i in range(5):
            p, v = predict(P[i], V[i], t, float(W[i]))
            np.testing.assert_allclose(pos[k, i], p, rtol=0, atol=1e-9)
            np.testing.assert_allclose(vel[k, i], v, rtol=0, atol=1e-12)
    # a zero turn rate: p + v dt, bit for bit
    assert np.array_equal(pos[:, 0], P[0] + V[0] * dt[:, None])


def test_a_circle_of_radius_v_over_omega():
    w = math.radians(6.0)
    V = np.array([[40.0, 0.0, 0.0]])
    t = np.linspace(0, 60, 121)
    pos, vel = predict_arcs(np.zeros((1, 3)), V, [w], t)
    centre = np.array([0.0, 40.0 / w])
    r = np.linalg.norm(pos[:, 0, :2] - centre, axis=1)
    np.testing.assert_allclose(r, 40.0 / w, rtol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(vel[:, 0], axis=1), 40.0, rtol=1e-12)


def test_straight_targets_keep_their_lines():
    P = RNG.normal(0, 500, (3, 3))
    V = RNG.normal(0, 30, (3, 3))
    P2, V2 = tangent_lines([0, 0, 0], [60, 0, 0], P, V, [0.0, 0.0, 0.0], [300, 300, 150], 60)
    assert np.array_equal(P2, P) and np.array_equal(V2, V)


def _late_turner(w):
    """A target 450 m to the side, head-on, turning towards the own track."""
    p_own, v_own = np.zeros(3), np.array([60.0, 0.0, 0.0])
    P = np.array([[3000.0, 450.0, 0.0]])
    V = np.array([[-40.0, 0.0, 0.0]])
    return p_own, v_own, P, V, np.array([w])


def test_the_tangent_line_touches_the_arc_where_it_comes_closest():
    p_own, v_own, P, V, W = _late_turner(math.radians(3.0))
    S = np.array([[300.0, 300.0, 150.0]])
    P2, V2 = tangent_lines(p_own, v_own, P, V, W, S, 60.0)
    # the line's closest sample to the own UAV is where the arc's is, and there they agree
    t = np.arange(0, 60.0001, 0.25)
    arc, vel = predict_arcs(P, V, W, t)
    q = (p_own + np.outer(t, v_own) - arc[:, 0]) / S[0]
    j = int(np.argmin(np.einsum("ij,ij->i", q, q)))
    np.testing.assert_allclose(P2[0] + V2[0] * t[j], arc[j, 0], atol=1e-9)
    np.testing.assert_allclose(V2[0], vel[j, 0], atol=1e-12)
    assert 0 < t[j] < 60


def test_a_turn_towards_the_own_track_is_a_conflict_only_for_the_turning_prediction():
    p_own, v_own, P, V, W = _late_turner(math.radians(1.5))
    S = np.array([[300.0, 300.0, 150.0]])
    straight = conflicts(p_own - P, v_own - V, S)
    assert not straight.conflict[0]
    P2, V2 = tangent_lines(p_own, v_own, P, V, W, S, 60.0)
    turning = conflicts(p_own - P2, v_own - V2, S)
    assert turning.conflict[0]
    # and the arc itself does enter the region
    t = np.arange(0, 60.0001, 0.05)
    arc, _ = predict_arcs(P, V, W, t)
    q = (p_own + np.outer(t, v_own) - arc[:, 0]) / S[0]
    assert np.min(np.einsum("ij,ij->i", q, q)) < 1.0


def test_an_infinite_look_ahead_is_sampled_over_a_bounded_arc():
    p_own, v_own, P, V, W = _late_turner(0.05)
    P2, V2 = tangent_lines(p_own, v_own, P, V, W, [300, 300, 150], math.inf)
    assert np.all(np.isfinite(P2)) and np.all(np.isfinite(V2))


def test_the_turn_rate_of_noise_free_reports_is_exact():
    w = math.radians(4.5)
    est = TurnRateEstimator(2)
    for k in range(5):
        t = 0.1 * k
        _, v = predict([0, 0, 0], [-30.0, 5.0, 1.0], t, w)
        est.observe(0, t, v)
        est.observe(1, t, [30.0, 0.0, 0.0])
    assert est.rates[0] == pytest.approx(w, rel=1e-9)
    assert est.rates[1] == 0.0
    est.observe(0, 0.4, [0.0, 50.0, 0.0])  # not newer than the last report: ignored
    assert est.rates[0] == pytest.approx(w, rel=1e-9)


def test_the_heading_is_unwrapped_across_pi():
    w = -math.radians(10.0)
    est = TurnRateEstimator(1)
    for k in range(30):  # heading from 175 deg through 180 to beyond
        _, v = predict(
            [0, 0, 0], [-math.cos(math.radians(5)), math.sin(math.radians(5)), 0], 0.1 * k, -w
        )
        est.observe(0, 0.1 * k, v)
    assert est.rates[0] == pytest.approx(-w, rel=1e-9)


def test_a_window_averages_noisy_headings():
    rng = np.random.default_rng(3)
    w = math.radians(3.0)
    raw, smooth = TurnRateEstimator(1), TurnRateEstimator(1, window_s=2.0)
    errs_raw, errs_smooth = [], []
    for k in range(200):
        t = 0.1 * k
        _, v = predict([0, 0, 0], [40.0, 0.0, 0.0], t, w)
        v = v + rng.normal(0, 0.5, 3)
        raw.observe(0, t, v)
        smooth.observe(0, t, v)
        if k > 30:
            errs_raw.append(raw.rates[0] - w)
            errs_smooth.append(smooth.rates[0] - w)
    assert np.std(errs_smooth) < 0.1 * np.std(errs_raw)
    assert abs(np.mean(errs_smooth)) < math.radians(0.3)


def test_no_heading_without_horizontal_speed():
    est = TurnRateEstimator(1)
    est.observe(0, 0.0, [10.0, 0.0, 0.0])
    est.observe(0, 0.1, [10.0, 1.0, 0.0])
    assert est.rates[0] != 0.0
    est.observe(0, 0.2, [0.0, 0.0, 5.0])
    assert est.rates[0] == 0.0
