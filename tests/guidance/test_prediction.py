"""The target-prediction seam (guidance.prediction): models, transitions, inflation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance.prediction import (
    Inflation,
    TargetEstimate,
    inflated_semi_axes,
    predict,
    predict_states,
    process_noise,
    transition,
)


def test_constant_velocity_is_todays_dead_reckoning_bit_for_bit():
    rng = np.random.default_rng(1)
    states = rng.normal(0, 1000, (7, 6))
    dt = rng.uniform(0, 3, 7)
    old = states.copy()
    old[:, :3] += states[:, 3:] * dt[:, None]  # what cosim.master.DataLink did
    out = np.empty_like(states)
    assert np.array_equal(predict_states(states, dt, out=out), old)
    for i in range(7):
        p, v = predict(states[i, :3], states[i, 3:], float(dt[i]))
        assert np.array_equal(p, states[i, :3] + states[i, 3:] * dt[i])
        assert np.array_equal(v, states[i, 3:])


@pytest.mark.parametrize("w_dps", [3.0, -6.0, 0.5])
def test_turn_flies_the_circle_of_radius_speed_over_rate(w_dps):
    w = math.radians(w_dps)
    p0, v0 = np.array([100.0, -50.0, 900.0]), np.array([40.0, 30.0, -2.0])
    speed = math.hypot(40.0, 30.0)
    # the centre of the turn: left of the velocity for w > 0
    centre = p0[:2] + np.array([-v0[1], v0[0]]) / w
    for dt in np.linspace(0.0, 120.0, 41):
        p, v = predict(p0, v0, float(dt), w)
        assert math.hypot(*(p[:2] - centre)) == pytest.approx(speed / abs(w), rel=1e-12)
        assert math.hypot(v[0], v[1]) == pytest.approx(speed, rel=1e-12)
        assert p[2] == pytest.approx(p0[2] + v0[2] * dt, rel=1e-12)
        heading = math.atan2(v[1], v[0]) - math.atan2(v0[1], v0[0])
        assert math.remainder(heading - w * dt, 2 * math.pi) == pytest.approx(0.0, abs=1e-9)


def test_a_slow_turn_tends_to_the_straight_line():
    p0, v0 = np.zeros(3), np.array([50.0, 0.0, 1.0])
    straight, _ = predict(p0, v0, 10.0)
    for w in (1e-4, 1e-6, 1e-8):
        p, _ = predict(p0, v0, 10.0, w)
        # the turn bends the track by about |v| w dt^2 / 2 sideways
        assert np.linalg.norm(p - straight) <= 50.0 * w * 100.0 / 2 * 1.01 + 1e-9


@pytest.mark.parametrize("w", [0.0, math.radians(3), -math.radians(4.5)])
def test_transition_is_the_prediction_as_a_matrix(w):
    x = np.array([10.0, 20.0, 30.0, -40.0, 25.0, 1.5])
    for dt in (0.0, 0.5, 7.0):
        p, v = predict(x[:3], x[3:], dt, w)
        assert np.allclose(transition(dt, w) @ x, np.r_[p, v], rtol=1e-13, atol=1e-9)


def test_process_noise_is_symmetric_positive_and_scales_with_intensity():
    Q = process_noise(2.0, 0.05, 0.02)
    assert np.array_equal(Q, Q.T)
    assert np.all(np.linalg.eigvalsh(Q) > 0)
    assert Q[0, 0] == pytest.approx(0.05 * 8 / 3) and Q[3, 3] == pytest.approx(0.1)
    assert Q[2, 5] == pytest.approx(0.02 * 2.0) and Q[0, 1] == 0.0


def test_estimate_at_carries_the_covariance():
    P = np.diag([100.0, 100.0, 50.0, 1.0, 1.0, 0.5])
    est = TargetEstimate(2.0, np.zeros(3), np.array([10.0, 0.0, 0.0]), P)
    later = est.at(5.0)
    assert later.t == 5.0 and later.position[0] == pytest.approx(30.0)
    assert later.covariance[0, 0] == pytest.approx(100.0 + 9.0 * 1.0)  # P_pp + dt^2 P_vv
    assert TargetEstimate(0.0, np.zeros(3), np.zeros(3)).at(1.0).covariance is None


def test_inflation_adds_z_times_sigma_and_velocity_over_the_horizon():
    axes = np.array([[300.0, 300.0, 150.0], [500.0, 400.0, 200.0]])
    P = np.zeros((2, 6, 6))
    P[0] = np.diag([40.0**2, 10.0**2, 30.0**2, 2.0**2, 1.0**2, 1.5**2])
    z = Inflation(h_pos=1.5, h_vel=0.75, v_pos=0.75, v_vel=1.5)
    out = inflated_semi_axes(axes, P, z, np.array([10.0, 10.0]))
    grow_h = 1.5 * 40.0 + 0.75 * 2.0 * 10.0  # the major axes of the error ellipses
    grow_v = 0.75 * 30.0 + 1.5 * 1.5 * 10.0
    assert np.allclose(out[0], [300 + grow_h, 300 + grow_h, 150 + grow_v])
    assert np.array_equal(out[1], axes[1])  # no uncertainty: the true region
    # a correlated horizontal error: the ellipse's major semi-axis counts
    P[1, :2, :2] = [[25.0, 12.0], [12.0, 25.0]]  # eigenvalues 37 and 13
    out = inflated_semi_axes(axes, P, Inflation(1.0, 0.0, 0.0, 0.0), np.zeros(2))
    assert out[1, 0] == pytest.approx(500.0 + math.sqrt(37.0))


def test_inflation_refuses_negative_z():
    with pytest.raises(ValueError, match="h_vel"):
        Inflation(h_vel=-0.5)
