"""Grazing directions (eq. 7-10): the global solve against dense sampling, Lagrange, own speed."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from guidance import (
    LagrangeConvergenceError,
    conflict,
    grazing_direction,
    grazing_direction_at_speed,
    grazing_directions,
    lagrange_grazing,
)
from guidance.cones import Curves, cone_function, make_cones

KM = 1000.0
OWN_P = np.array([10.0, 20.0, 7.0]) * KM
OWN_V = np.array([-70.0, -130.0, -115.0])
T1_V = np.array([30.0, 70.0, -50.0])
T1_S = np.array([2.0, 1.5, 1.0]) * KM

unit3 = (
    st.tuples(*[st.floats(-1.0, 1.0)] * 3).map(np.array).filter(lambda x: np.linalg.norm(x) > 1e-2)
)
log_axes = st.tuples(*[st.floats(-2.0, 2.0)] * 3).map(lambda x: 1000.0 * np.exp(np.array(x)))


@st.composite
def geometries(draw):
    """(r, v, s): a point outside the ellipsoid at 1.05 to 20 'radii', any direction v."""
    s = draw(log_axes)
    d = draw(unit3)
    scale = draw(st.floats(1.05, 20.0))
    r = d / np.sqrt(np.sum((d / s) ** 2)) * scale
    v = draw(unit3) * draw(st.sampled_from([1.0, 150.0]))
    return r, v, s


def _scaled_tangency(r, u, s) -> float:
    """B^2 - AC in coordinates where the ellipsoid is the unit sphere, relative to |q|^2."""
    q = r / s
    w = (u / s) / np.linalg.norm(u / s)
    return abs(float(q @ w) ** 2 - (float(q @ q) - 1.0)) / float(q @ q)


def _curve_at(cones, s, phi):
    """Grazing directions (the forward cone's boundary curve) at the angles ``phi``."""
    w = -cones.cos_a[0] * cones.qh[0] + cones.sin_a[0] * (
        np.cos(phi)[:, None] * cones.e1[0] + np.sin(phi)[:, None] * cones.e2[0]
    )
    u = w * s
    return u / np.linalg.norm(u, axis=1)[:, None]


def _curve(r, s, m=40000):
    """Dense samples of the grazing directions (the forward cone's boundary curve)."""
    cones = make_cones(r[None, :], s[None, :])
    return _curve_at(cones, s, np.arange(m) * (2.0 * math.pi / m))


def _curve_best(r, s, vh, m=40000) -> float:
    """The best ``u . vh`` on the curve: the dense samples' best, refined over the two
    sample spacings around it (on a strongly stretched ellipsoid the 40,000 samples alone
    can miss the maximum by 1e-6)."""
    cones = make_cones(r[None, :], s[None, :])
    step = 2.0 * math.pi / m
    dense = _curve_at(cones, s, np.arange(m) * step) @ vh
    j = int(np.argmax(dense))
    fine = _curve_at(cones, s, j * step + np.linspace(-step, step, 4001)) @ vh
    return max(float(dense[j]), float(fine.max()))


# -- the global solve ----------------------------------------------------------------------


@settings(max_examples=200, deadline=None)
@given(geometries())
# found by hypothesis in CI: a 55:1 ellipsoid whose 40,000 samples miss the max by 1.1e-6
@example(
    g=(
        np.array([0.0, -270.48914931, 540.97829862]),
        np.array([0.0, 1.0, 0.0]),
        1000.0 * np.exp(np.array((-2.0, -2.0, 2.0))),
    )
)
def test_global_solve_is_a_unit_grazing_direction_and_the_best_on_the_curve(g):
    r, v, s = g
    u = grazing_direction(r, v, s)
    assert abs(np.linalg.norm(u) - 1.0) < 1e-12
    assert _scaled_tangency(r, u, s) < 1e-9
    assert float((u / s**2) @ r) < 0.0  # the target is ahead: forward nappe (B < 0)
    vh = v / np.linalg.norm(v)
    best = _curve_best(r, s, vh)
    # never below the best sample (no local maximum, minimum or saddle), and the sampling
    # cannot be much better than the true maximum either
    assert float(u @ vh) >= best - 1e-12
    assert float(u @ vh) <= best + 1e-6


@settings(max_examples=50, deadline=None)
@given(st.lists(geometries(), min_size=1, max_size=6))
def test_vectorised_grazing_directions_equal_the_scalar_solve(gs):
    r = np.array([g[0] for g in gs])
    v = np.array([g[1] for g in gs])
    s = np.array([g[2] for g in gs])
    many = grazing_directions(r, v, s)
    for i in range(len(gs)):
        one = grazing_direction(r[i], v[i], s[i])
        vh = v[i] / np.linalg.norm(v[i])
        # both are the global maximum: equal values, and equal directions unless two
        # maxima tie
        assert abs(float(many[i] @ vh) - float(one @ vh)) < 1e-9
        assert _scaled_tangency(r[i], many[i], s[i]) < 1e-9


def test_grazing_clears_the_paper_target_1_by_the_smallest_turn():
    r, v = OWN_P, OWN_V - T1_V
    assert conflict(r, v, T1_S).conflict
    u = grazing_direction(r, v, T1_S)
    d = conflict(r, u * np.linalg.norm(v), T1_S)
    assert not d.conflict
    assert abs(d.discriminant) <= 1e-9 * (d.B**2 + abs(d.A * d.C))  # tangency
    # rotating a little back towards v conflicts again
    back = u + 1e-4 * (v / np.linalg.norm(v) - u)
    assert conflict(r, back, T1_S).conflict


def test_sphere_grazing_angle_is_the_half_angle_of_the_cone():
    # sphere of radius 1 at distance 2 straight ahead: the grazing directions make 30 deg
    u = grazing_direction([-2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    np.testing.assert_allclose(u[0], math.cos(math.pi / 6), rtol=1e-12)


def test_inputs_inside_or_zero_velocity_are_rejected():
    with pytest.raises(ValueError, match="outside the ellipsoid"):
        grazing_direction([0.1, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="non-zero"):
        grazing_direction([2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="method must be"):
        grazing_direction([2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0], method="newton")


# -- the Lagrange reference ---------------------------------------------------------------


def test_lagrange_agrees_with_the_global_solve_on_the_paper_geometry():
    r, v = OWN_P, OWN_V - T1_V
    lag = lagrange_grazing(r, v, T1_S)
    assert lag.converged and lag.forward
    np.testing.assert_allclose(grazing_direction(r, v, T1_S, method="lagrange"), lag.direction)
    np.testing.assert_allclose(lag.direction, grazing_direction(r, v, T1_S), atol=1e-8)


def test_lagrange_is_never_better_and_sometimes_wrong():
    # the documented failure modes: non-convergence, the backward nappe, another
    # stationary point; the global solve is never beaten
    rng = np.random.default_rng(3)
    wrong = 0
    for _ in range(300):
        s = 1000.0 * np.exp(rng.uniform(-2, 2, 3))
        d = rng.normal(size=3)
        r = d / np.sqrt(np.sum((d / s) ** 2)) * rng.uniform(1.05, 20.0)
        v = rng.normal(size=3)
        u = grazing_direction(r, v, s)
        lag = lagrange_grazing(r, v, s)
        vh = v / np.linalg.norm(v)
        if lag.converged and lag.forward and lag.tangency < 1e-9:
            assert float(lag.direction @ vh) <= float(u @ vh) + 1e-9
        if not (lag.converged and lag.forward and float(lag.direction @ vh) > u @ vh - 1e-6):
            wrong += 1
    assert wrong > 0


def test_lagrange_convergence_error_is_raised_for_method_lagrange(monkeypatch):
    import guidance.grazing as grazing

    failed = grazing.LagrangeResult(np.zeros(3), False, False, 1.0, (0.0, 0.0), 1, "no")
    monkeypatch.setattr(grazing, "lagrange_grazing", lambda *a, **k: failed)
    with pytest.raises(LagrangeConvergenceError, match=r"eq\. 9-10"):
        grazing_direction([2.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 1.0], method="lagrange")


# -- constant own speed, moving target ----------------------------------------------------


@settings(max_examples=60, deadline=None)
@given(geometries(), unit3, st.floats(0.0, 0.9), unit3)
def test_own_speed_grazing_against_a_slower_target(g, vt_dir, ratio, nominal):
    r, _, s = g
    V = 150.0
    vt = vt_dir / np.linalg.norm(vt_dir) * ratio * V
    res = grazing_direction_at_speed(r, vt, V, s, nominal)
    assert res.exists and res.reason == "grazing"
    u = res.direction
    assert abs(np.linalg.norm(u) - 1.0) < 1e-12
    assert _scaled_tangency(r, V * u - vt, s) < 1e-7
    # closest to nominal among a dense sampling of the own-speed grazing curve
    cones = make_cones(r[None, :], s[None, :], vt[None, :])
    us, valid = Curves(cones, V).sample(20000)
    nh = nominal / np.linalg.norm(nominal)
    best = float((us[valid] @ nh).max())
    # (u is on the curve by the tangency check above, so the sampled best can only be
    # beaten by the sampling error, which is large on very elongated ellipsoids)
    assert float(u @ nh) >= best - 1e-9


def test_own_speed_with_a_stationary_target_is_the_global_solve():
    r, n = OWN_P, OWN_V / np.linalg.norm(OWN_V)
    res = grazing_direction_at_speed(r, np.zeros(3), 187.0, T1_S, n)
    np.testing.assert_allclose(res.direction, grazing_direction(r, n, T1_S), atol=1e-12)


def test_a_faster_target_may_leave_no_grazing_direction():
    s = np.ones(3) * 100.0
    # a fast target overtaking from behind, very close: every own direction conflicts
    always = grazing_direction_at_speed([150.0, 0, 0], [1000.0, 0, 0], 10.0, s, [1.0, 0, 0])
    assert not always.exists and always.reason == "always_conflicts"
    np.testing.assert_allclose(always.direction, [1.0, 0.0, 0.0])
    assert (
        cone_function(
            make_cones(np.array([[150.0, 0, 0]]), s[None], np.array([[1e3, 0, 0]])),
            np.array([10.0, 0, 0]),
        )[0]
        > 0
    )
    # a fast target moving away from us: no own direction at this speed meets it
    never = grazing_direction_at_speed([-1e4, 0, 0], [1000.0, 0, 0], 10.0, s, [1.0, 0, 0])
    assert not never.exists and never.reason == "never_conflicts"
    np.testing.assert_allclose(never.direction, [1.0, 0.0, 0.0])


def test_faster_target_with_a_grazing_curve():
    # a target faster than the own UAV crossing ahead: grazing directions exist
    r = np.array([-3000.0, 2000.0, 0.0])
    vt = np.array([0.0, 200.0, 0.0])
    res = grazing_direction_at_speed(r, vt, 150.0, np.array([500.0, 500, 500]), [1.0, 0, 0])
    assert res.exists and res.reason == "grazing"
    assert _scaled_tangency(r, 150.0 * res.direction - vt, np.array([500.0, 500, 500])) < 1e-7


# -- regressions found by the property tests ---------------------------------------------


def test_symmetric_geometry_where_the_stationarity_polynomial_loses_degree():
    # F is odd in phi here: the old scalar solve kept a tiny leading coefficient, got the
    # roots wrong and returned a worse stationary point (8.5e-5 below the maximum)
    r = np.array([1812.6120084, 1812.6120084, 1071.08891406])
    v = np.array([0.34375, 0.34375, 0.25])
    s = 1000.0 * np.exp(np.array([0.34375, 0.34375, 0.25]))
    vh = v / np.linalg.norm(v)
    best = float((_curve(r, s) @ vh).max())
    assert float(grazing_direction(r, v, s) @ vh) >= best - 1e-12
    assert float(grazing_directions(r[None], v[None], s[None])[0] @ vh) >= best - 1e-12


def test_own_speed_maximum_on_a_sharp_peak():
    # close to an elongated ellipsoid the peak of u . n is narrower than the samples: one
    # parabolic step overshot and stalled 1.8e-7 (and up to 4e-6) below the maximum
    r = np.array([204.05689057, 0.0, 0.0])
    s = 1000.0 * np.exp(np.array([-1.8125, -1.0, 0.0]))
    vt, V = np.array([0.0, 0.0, 37.5]), 150.0
    nominal = np.array([0.0, 1.0, 0.95703125])
    u = grazing_direction_at_speed(r, vt, V, s, nominal).direction
    cones = make_cones(r[None, :], s[None, :], vt[None, :])
    us, valid = Curves(cones, V).sample(200000)
    nh = nominal / np.linalg.norm(nominal)
    assert float(u @ nh) >= float((us[valid] @ nh).max()) - 1e-9


def test_own_speed_with_u_dot_n_constant_along_the_curve():
    # the nominal along the curve's axis of symmetry: every point is optimal, and one
    # exists (the old code found no strict maximum and said "never_conflicts")
    res = grazing_direction_at_speed(
        [0.0, 16500.0, 0.0], [0.0, 112.5, 0.0], 150.0, [1000.0, 1000, 1000], [0.0, 1.0, 0]
    )
    assert res.exists and res.reason == "grazing"
    assert (
        _scaled_tangency(
            np.array([0.0, 16500.0, 0]),
            150.0 * res.direction - np.array([0.0, 112.5, 0]),
            np.full(3, 1000.0),
        )
        < 1e-7
    )
