"""Miss distance: signed point-to-ellipsoid distance against brute force on the surface."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize
from hypothesis import example, given, settings
from hypothesis import strategies as st

from guidance import closest_point, miss_distance


def _surface(s: np.ndarray, theta, phi) -> np.ndarray:
    return np.stack(
        [
            s[0] * np.sin(theta) * np.cos(phi),
            s[1] * np.sin(theta) * np.sin(phi),
            s[2] * np.cos(theta),
        ],
        axis=-1,
    )


def _brute(p: np.ndarray, s: np.ndarray) -> float:
    """Distance to the surface by sampling: a dense parameter grid, then grids zoomed
    around the best sample, a Nelder-Mead polish from it, and a constrained polish
    (SLSQP on the unit sphere, x = s u) from the zoomed best. Each is a point on the
    surface, so the smallest is an upper bound. The angles alone are not tight for an
    extremely elongated ellipsoid, whose closest point can lie in a valley the grid
    misses near a pole; the constrained polish in Cartesian coordinates reaches it."""
    th, ph = np.meshgrid(np.linspace(0, np.pi, 241), np.linspace(0, 2 * np.pi, 481))
    d = np.linalg.norm(_surface(s, th, ph) - p, axis=-1)
    i = np.unravel_index(np.argmin(d), d.shape)
    best, t0, p0 = float(d[i]), float(th[i]), float(ph[i])
    h = np.pi / 240
    grid = np.linspace(-2.0, 2.0, 41)
    for _ in range(40):
        tt, pp = np.meshgrid(t0 + h * grid, p0 + h * grid)
        dd = np.linalg.norm(_surface(s, tt, pp) - p, axis=-1)
        k = np.unravel_index(np.argmin(dd), dd.shape)
        if dd[k] <= best:
            best, t0, p0 = float(dd[k]), float(tt[k]), float(pp[k])
        h /= 8.0
    fun = lambda a: float(np.linalg.norm(_surface(s, a[0], a[1]) - p))  # noqa: E731
    res = scipy.optimize.minimize(
        fun, [th[i], ph[i]], method="Nelder-Mead", options=dict(xatol=1e-13, fatol=1e-15)
    )
    on_sphere = scipy.optimize.minimize(
        lambda u: float(np.sum((s * u - p) ** 2)),
        _surface(np.ones(3), t0, p0),
        jac=lambda u: 2.0 * s * (s * u - p),
        constraints=[dict(type="eq", fun=lambda u: float(u @ u - 1.0), jac=lambda u: 2.0 * u)],
        method="SLSQP",
        options=dict(ftol=1e-16, maxiter=500),
    )
    u = on_sphere.x / np.linalg.norm(on_sphere.x)  # back onto the surface exactly
    return min(best, float(res.fun), float(np.linalg.norm(s * u - p)))


log_axes = st.tuples(*[st.floats(-3.0, 3.0)] * 3).map(lambda x: 1000.0 * np.exp(np.array(x)))
direction = (
    st.tuples(*[st.floats(-1.0, 1.0)] * 3).map(np.array).filter(lambda x: np.linalg.norm(x) > 1e-3)
)


@settings(max_examples=60, deadline=None)
@given(log_axes, direction, st.sampled_from([0.05, 0.5, 0.9, 0.999, 1.001, 1.2, 3.0, 30.0]))
# a needle 150,000 times longer than it is wide, the closest point near its tip: the
# angles' grid and polish alone stop 1.6e-6 short of the surface's nearest point
@example(s=1000.0 * np.exp(np.array((3.0, -2.0, -2.0))), d=np.array([1.0, 0.0, 1.0]), scale=0.5)
def test_miss_distance_agrees_with_brute_force(s, d, scale):
    p = d / np.sqrt(np.sum((d / s) ** 2)) * scale  # scale: the point's "radius" in axes
    got = miss_distance(p, np.zeros(3), s)
    want = _brute(p, s)
    assert np.sign(got) == np.sign(scale - 1.0)
    np.testing.assert_allclose(abs(got), want, rtol=1e-6, atol=1e-9 * s.max())


@settings(max_examples=150, deadline=None)
@given(log_axes, direction, st.floats(0.0, 5.0))
def test_closest_point_is_on_the_surface_and_normal_to_it(s, d, scale):
    p = d / np.sqrt(np.sum((d / s) ** 2)) * scale
    x, dist = closest_point(p, np.zeros(3), s)
    np.testing.assert_allclose(np.sum((x / s) ** 2), 1.0, rtol=1e-9)
    np.testing.assert_allclose(abs(dist), np.linalg.norm(p - x), rtol=1e-9, atol=1e-12 * s.max())
    # p - x is along the surface normal at x (M x), when p is off the surface
    if abs(dist) > 1e-9 * s.max():
        normal = x / s**2
        normal /= np.linalg.norm(normal)
        offset = (p - x) / np.linalg.norm(p - x)
        np.testing.assert_allclose(abs(offset @ normal), 1.0, atol=1e-7)


@pytest.mark.parametrize(
    ("s", "sampling_tight"),
    [
        (np.array([1.0, 1.0, 1.0]), True),
        (np.array([1.0, 1.0 + 1e-12, 1.0 - 1e-12]), True),  # nearly spherical
        (np.array([1.0, 1.0, 1e-6]), True),  # very flat
        (np.array([1000.0, 1.0, 1e-3]), False),  # very elongated: sampling misses valleys
        (np.array([3.0, 3.0, 1.0]), True),  # oblate spheroid
        (np.array([1.0, 3.0, 3.0]), True),  # prolate spheroid
    ],
)
def test_points_on_axes_planes_and_the_centre(s, sampling_tight):
    e = s.max()
    pts = [np.zeros(3)]
    for i in range(3):
        for k in (0.3, 0.999, 1.0, 1.5, 10.0):
            q = np.zeros(3)
            q[i] = k * s[i]
            pts.append(q)
    pts.append(np.array([0.4 * s[0], 0.3 * s[1], 0.0]))
    pts.append(np.array([0.0, 0.4 * s[1], 0.3 * s[2]]))
    pts.append(np.array([1.7 * s[0], 0.0, 0.2 * s[2]]))
    for p in pts:
        x, got = closest_point(p, np.zeros(3), s)
        want = _brute(p, s)
        inside = np.sum((p / s) ** 2) < 1.0
        assert (got < 0) == inside or got == 0.0
        # x is a surface point at distance |got|, and no sampled surface point is closer
        np.testing.assert_allclose(np.sum((x / s) ** 2), 1.0, rtol=1e-9)
        np.testing.assert_allclose(np.linalg.norm(p - x), abs(got), rtol=1e-9, atol=1e-15 * e)
        assert abs(got) <= want * (1.0 + 1e-6) + 1e-12 * e
        if sampling_tight:
            np.testing.assert_allclose(abs(got), want, rtol=1e-6, atol=1e-12 * e)


def test_inside_near_the_plane_of_the_smallest_axis():
    # the root of Eberly's G lies within 1e-16 of t = -1 (solved for t + 1 instead), or the
    # coordinate is so small that its square underflows (counted as zero)
    s = np.array([1000.0, 2718.28182846, 1000.0])
    p0 = np.array([0.0, 0.05 * s[1], 0.0])
    d0 = miss_distance(p0, np.zeros(3), s)  # Eberly's case without a root
    np.testing.assert_allclose(-d0, _brute(p0, s), rtol=1e-9)
    for eps in (1e-20, 1e-100, 1e-140, 1e-200, 5e-324):
        p = p0 + np.array([0.0, 0.0, eps])
        x, d = closest_point(p, np.zeros(3), s)
        np.testing.assert_allclose(np.sum((x / s) ** 2), 1.0, rtol=1e-12)
        np.testing.assert_allclose(d, d0, rtol=1e-12)  # continuous as eps -> 0
        many = miss_distance(np.stack([p, p]), np.zeros(3), s)
        np.testing.assert_allclose(many, d, rtol=1e-13)


def test_centre_of_a_sphere_and_of_an_ellipsoid():
    assert miss_distance(np.zeros(3), np.zeros(3), np.ones(3)) == -1.0
    np.testing.assert_allclose(miss_distance(np.zeros(3), np.zeros(3), [3.0, 2.0, 0.5]), -0.5)


def test_vectorised_over_points_centres_and_axes():
    rng = np.random.default_rng(4)
    p = rng.normal(size=(7, 5, 3)) * 3
    c = rng.normal(size=(5, 3))
    s = np.array([3.0, 2.0, 1.0])
    d = miss_distance(p, c, s)
    assert d.shape == (7, 5)
    for i in range(7):
        for j in range(5):
            np.testing.assert_allclose(d[i, j], miss_distance(p[i, j], c[j], s), rtol=1e-13)
    one = miss_distance(p[0, 0], c[0], s)
    assert isinstance(one, float)


def test_paper_initial_miss_distance_is_the_gap_to_target_1():
    own = np.array([10e3, 20e3, 7e3])
    d = miss_distance(own, np.zeros(3), np.array([2e3, 1.5e3, 1e3]))
    assert 22.0e3 - 2e3 < d < np.linalg.norm(own) - 1e3


def test_translation_invariance():
    p, c, s = np.array([5.0, -1.0, 2.0]), np.array([1e6, -2e6, 3e5]), np.array([2.0, 1.0, 0.5])
    np.testing.assert_allclose(
        miss_distance(p + c, c, s), miss_distance(p, np.zeros(3), s), rtol=1e-9
    )


@pytest.mark.parametrize(
    ("args", "match"),
    [
        (([1.0, 2.0], [0, 0, 0], [1, 1, 1.0]), r"p must have shape \(\.\.\., 3\)"),
        (([1.0, 2.0, 3.0], [0, 0, np.nan], [1, 1, 1.0]), "center must be finite"),
        (([1.0, 2.0, 3.0], [0, 0, 0], [1, 0, 1.0]), "semi_axes must be strictly positive"),
        ((np.zeros((4, 3)), np.zeros((3, 3)), [1, 1, 1.0]), "must broadcast"),
    ],
)
def test_rejects_bad_inputs(args, match):
    with pytest.raises(ValueError, match=match):
        miss_distance(*args)
