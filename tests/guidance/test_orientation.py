"""Oriented regions (guidance.orientation): the convention, and every geometry routine
against an independent computation in the region's own axes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import brentq, minimize_scalar

import guidance
from guidance.design import design_gains
from guidance.envelope import constrain_flight_path
from guidance.flight import FlightComputer
from guidance.orientation import rotation_matrix, to_body, to_world, velocity_frame

N_GEOMETRIES = 200


def _random_rotation(rng) -> np.ndarray:
    yaw = rng.uniform(-math.pi, math.pi)
    pitch = rng.uniform(-0.5 * math.pi, 0.5 * math.pi)
    roll = rng.uniform(-math.pi, math.pi)
    return rotation_matrix(yaw, pitch, roll)


def _body_level(r, v, s, R):
    """f(t) = |(R^T (r + v t)) / s|^2 - 1 in the region's own axes, built by hand."""
    Rt = np.array(R, dtype=float).T

    def f(t: float) -> float:
        x = Rt @ (np.asarray(r) + t * np.asarray(v))
        return float(np.sum((x / s) ** 2) - 1.0)

    return f


def _body_crossings(r, v, s, R):
    """Entry and exit times by bracketing the body-frame level function's roots around
    its minimum (no quadratic formula), or None when the line misses the region."""
    f = _body_level(r, v, s, R)
    speed = float(np.linalg.norm(v))
    span = 10.0 * (float(np.linalg.norm(r)) + 2.0 * float(np.max(s))) / speed
    best = minimize_scalar(f, bounds=(-span, span), method="bounded", options={"xatol": 1e-12})
    t_min = float(best.x)
    if f(t_min) >= 0.0:
        return None
    lo, hi = t_min - span, t_min + span
    entry = brentq(f, lo, t_min, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=500)
    exit_ = brentq(f, t_min, hi, xtol=1e-14, rtol=4 * np.finfo(float).eps, maxiter=500)
    return entry, exit_


def _body_distance(p, c, s, R) -> float:
    """Signed distance to the region by the Lagrange multiplier of the closest point in
    its own axes: x_i = y_i s_i^2 / (s_i^2 + lam), sum((x_i / s_i)^2) = 1, with lam on
    (-min s^2, inf), where that sum decreases monotonically."""
    y = np.array(R, dtype=float).T @ (np.asarray(p) - np.asarray(c))
    s2 = np.asarray(s) ** 2

    def g(lam: float) -> float:
        return float(np.sum(y * y * s2 / (s2 + lam) ** 2) - 1.0)

    lo = -float(s2.min()) * (1.0 - 1e-15)
    hi = 1.0
    while g(hi) > 0.0:
        hi *= 4.0
    lam = brentq(g, lo, hi, xtol=1e-13, rtol=4 * np.finfo(float).eps, maxiter=1000)
    x = y * s2 / (s2 + lam)
    d = float(np.linalg.norm(x - y))
    inside = float(np.sum(y * y / s2)) < 1.0
    return -d if inside else d


def _geometry(rng):
    R = _random_rotation(rng)
    s = rng.uniform(50.0, 600.0, 3)
    # a line that passes near the region: aimed at a random point of a ball around it
    r0 = rng.normal(size=3)
    r0 *= rng.uniform(1.5, 6.0) * float(s.max()) / np.linalg.norm(r0)
    aim = rng.normal(size=3) * 0.7 * float(s.max())
    v = (aim - r0) / rng.uniform(5.0, 60.0)
    return R, s, r0, v


def test_convention_first_axis_follows_yaw_and_pitch():
    R = rotation_matrix(math.radians(90.0), 0.0, 0.0)
    np.testing.assert_allclose(R[:, 0], [0.0, 1.0, 0.0], atol=1e-15)  # yaw from east to north
    np.testing.assert_allclose(R[:, 1], [-1.0, 0.0, 0.0], atol=1e-15)  # second axis: left
    R = rotation_matrix(0.0, math.radians(30.0), 0.0)
    np.testing.assert_allclose(R[:, 0], [math.cos(math.pi / 6), 0.0, 0.5], atol=1e-15)
    R = rotation_matrix(0.0, 0.0, math.radians(90.0))
    np.testing.assert_allclose(R[:, 1], [0.0, 0.0, 1.0], atol=1e-15)  # roll lifts the left axis
    assert (rotation_matrix(0.0, 0.0, 0.0) == np.eye(3)).all()


def test_velocity_frame():
    v = np.array([3.0, -4.0, 2.0])
    R = velocity_frame(v)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    np.testing.assert_allclose(np.linalg.det(R), 1.0, atol=1e-15)
    np.testing.assert_allclose(R[:, 0], v / np.linalg.norm(v), atol=1e-15)  # along track
    assert abs(R[2, 1]) < 1e-15  # across track is horizontal
    assert R[2, 2] > 0.0  # and the third axis points up
    assert (velocity_frame(np.zeros(3)) == np.eye(3)).all()


def test_entry_exit_and_miss_distance_match_the_body_frame_computation():
    """The acceptance test: 200 random rotated geometries, to 1e-9."""
    rng = np.random.default_rng(20261223)
    crossings = 0
    worst_t = worst_d = 0.0
    for _ in range(N_GEOMETRIES):
        R, s, r0, v = _geometry(rng)
        cd = guidance.conflict(r0, v, s, rotation=R)
        want = _body_crossings(r0, v, s, R)
        if want is None:
            assert math.isnan(cd.t_entry) or cd.discriminant <= 0.0
        else:
            crossings += 1
            worst_t = max(worst_t, abs(cd.t_entry - want[0]), abs(cd.t_exit - want[1]))
        # the miss distance at a random point near the region (inside ones included)
        c = rng.normal(size=3) * 100.0
        p = c + rng.normal(size=3) * rng.uniform(0.3, 3.0) * float(s.max())
        d = guidance.miss_distance(p, c, s, R)
        worst_d = max(worst_d, abs(d - _body_distance(p, c, s, R)))
        # and the closest point lies on the rotated surface
        x, _ = guidance.closest_point(p, c, s, R)
        assert abs(float(np.sum((R.T @ (x - c) / s) ** 2)) - 1.0) < 1e-12
    assert crossings >= 0.25 * N_GEOMETRIES  # the draw makes both kinds
    assert worst_t <= 1e-9, worst_t
    assert worst_d <= 1e-9, worst_d


def test_vectorised_detection_and_distance_equal_the_single_calls():
    rng = np.random.default_rng(5)
    geos = [_geometry(rng) for _ in range(20)]
    R = np.array([g[0] for g in geos])
    S = np.array([g[1] for g in geos])
    r = np.array([g[2] for g in geos])
    v = np.array([g[3] for g in geos])
    cd = guidance.conflicts(r, v, S, rotations=R)
    for i in range(len(geos)):
        one = guidance.conflict(r[i], v[i], S[i], rotation=R[i])
        np.testing.assert_allclose([cd.t_entry[i], cd.t_exit[i]], [one.t_entry, one.t_exit])
        assert bool(cd.conflict[i]) == one.conflict
    d = guidance.miss_distance(r, np.zeros(3), S, R)
    d1 = [guidance.miss_distance(r[i], np.zeros(3), S[i], R[i]) for i in range(len(geos))]
    np.testing.assert_allclose(d, d1, rtol=1e-14)


def test_grazing_directions_graze_the_rotated_region():
    rng = np.random.default_rng(11)
    for _ in range(50):
        R, s, r0, v = _geometry(rng)
        u = guidance.grazing_direction(r0, v, s, rotation=R)
        f = _body_level(r0, u, s, R)
        best = minimize_scalar(f, bounds=(0.0, 1e5), method="bounded", options={"xatol": 1e-10})
        assert abs(f(float(best.x))) < 1e-6  # touches the surface, does not cross
        np.testing.assert_allclose(
            guidance.grazing_directions(r0[None], v[None], s, R[None])[0], u, atol=1e-12
        )


@pytest.mark.parametrize("fast", [True, False], ids=["whole-problem", "per-target"])
@pytest.mark.parametrize("mode", ["exact", "paper"])
def test_resolve_in_rotated_axes_equals_the_rotated_problem(mode, fast, monkeypatch):
    """One target: resolving against a rotated region equals rotating the whole problem
    into the region's axes, resolving there with an aligned region, and rotating back.
    With the fast paths off, the rotated call runs the per-target numpy code (each cone
    in its own axes) while the reference runs the aligned fast paths."""
    import guidance.resolution as resolution

    rotated_resolve = guidance.resolve
    if not fast:

        def rotated_resolve(*args, **kw):
            monkeypatch.setattr(resolution, "FAST_PATHS", False)
            try:
                return guidance.resolve(*args, **kw)
            finally:
                monkeypatch.setattr(resolution, "FAST_PATHS", True)

    rng = np.random.default_rng(3 if mode == "exact" else 4)
    worst = 0.0
    avoided = 0
    for _ in range(60):
        R = _random_rotation(rng)
        s = rng.uniform(80.0, 400.0, 3)
        P = np.array([1500.0, 0.0, 0.0]) + rng.normal(0.0, 120.0, 3)
        VT = rng.normal(0.0, 3.0, 3)
        n = np.array([1.0, 0.0, 0.0])
        dec = rotated_resolve(
            np.zeros(3), 30.0, n, P[None], VT[None], s, mode=mode, rotations=R[None]
        )
        ref = guidance.resolve(
            np.zeros(3),
            30.0,
            to_body(R, n),
            to_body(R, P)[None],
            to_body(R, VT)[None],
            s,
            mode=mode,
            current=to_body(R, n),
        )
        assert dec.status == ref.status
        worst = max(worst, float(np.linalg.norm(dec.direction - to_world(R, ref.direction))))
        avoided += dec.status == "avoiding"
    assert avoided >= 10
    assert worst < 1e-9, worst


def test_resolve_clears_several_differently_rotated_regions():
    rng = np.random.default_rng(8)
    cleared = 0
    for _ in range(40):
        R = np.array([_random_rotation(rng) for _ in range(3)])
        S = rng.uniform(100.0, 400.0, (3, 3))
        P = np.array([1500.0, 0.0, 0.0]) + rng.normal(0.0, 400.0, (3, 3))
        VT = rng.normal(0.0, 10.0, (3, 3))
        dec = guidance.resolve(np.zeros(3), 30.0, [1, 0, 0], P, VT, S, rotations=R)
        if dec.status != "avoiding" or not dec.clears:
            continue
        cleared += 1
        for k in range(3):  # independently: the new line never enters region k
            want = _body_crossings(-P[k], 30.0 * dec.direction - VT[k], S[k], R[k])
            assert want is None or want[1] <= 1e-6
    assert cleared >= 3


def test_flight_path_envelope_with_rotated_regions():
    """The band is the world's: the constrained answer keeps |gamma| <= gamma_max and
    clears the rotated region."""
    R = rotation_matrix(0.3, 0.6, 0.2)
    s = np.array([600.0, 900.0, 80.0])
    P = np.array([[1200.0, 0.0, 0.0]])
    VT = np.zeros((1, 3))
    g_max = math.radians(5.0)
    args = (np.zeros(3), 30.0, [1.0, 0.0, 0.0], P, VT, s)
    common = dict(rotations=R[None], look_ahead_s=120.0)
    dec = constrain_flight_path(
        guidance.resolve(*args, **common), *args, max_flight_path_rad=g_max, **common
    )
    u = dec.direction
    assert abs(math.asin(u[2])) <= g_max + 1e-9
    want = _body_crossings(-P[0], 30.0 * u, s, R)
    assert dec.clears and (want is None or want[1] <= 1e-6)


def _computer(orientations):
    gains = design_gains(0.5, 0.5, 0.01, 30.0)
    return FlightComputer(
        gains,
        speed_mps=30.0,
        semi_axes=[[400.0, 100.0, 50.0]],
        margin=1.0,
        mode="exact",
        guidance_every=1,
        look_ahead_s=120.0,
        bank_limit_rad=1.0,
        pitch_limit_rad=0.7,
        nominal_direction=[1.0, 0.0, 0.0],
        start_velocity=[30.0, 0.0, 0.0],
        orientations=orientations,
    )


def test_flight_computer_velocity_orientation():
    own = np.array([0.0, 0.0, 0.0, 30.0, 0.0, 0.0, 0.0, 0.0, 0.0, 30.0])
    # a target crossing from the north-east at an angle: its region lies along its track
    v_t = np.array([-6.0, -8.0, 0.0])
    reports = np.array([[1000.0, 700.0, 0.0, *v_t]])
    known = np.array([True])
    fc = _computer(["velocity"])
    fc.guide(0, own, reports, known)
    np.testing.assert_allclose(fc.rotations_used[0], velocity_frame(v_t), atol=1e-15)
    want = guidance.resolve(
        own[:3], 30.0, [1, 0, 0], reports[:, :3], reports[:, 3:], fc.axes,
        rotations=velocity_frame(v_t)[None], current=[1, 0, 0], look_ahead_s=120.0,
    )  # fmt: skip
    np.testing.assert_array_equal(fc.direction, want.direction)
    # aligned (None, or every slot None) is today's path: bit for bit
    a, b = _computer(None), _computer([None])
    a.guide(0, own, reports, known)
    b.guide(0, own, reports, known)
    assert a.rotations is None and b.rotations is None
    np.testing.assert_array_equal(a.direction, b.direction)
    with pytest.raises(ValueError, match="orientations"):
        _computer(["sideways"])


def test_inflation_grows_the_axes_by_the_uncertainty_in_the_region_axes():
    """Pitch 90 deg puts the region's first axis up: a vertical position error grows the
    first two semi-axes (the horizontal rule in the region's axes), not the third."""
    from guidance.prediction import Inflation

    own = np.array([0.0, 0.0, 0.0, 30.0, 0.0, 0.0, 0.0, 0.0, 0.0, 30.0])
    reports = np.array([[3000.0, 0.0, 0.0, 0.0, 0.0, 0.0]])
    cov = np.zeros((1, 6, 6))
    cov[0, 2, 2] = 10.0**2  # 10 m vertical position sigma
    z = Inflation(h_pos=2.0, h_vel=0.0, v_pos=1.0, v_vel=0.0)
    aligned = _computer(None)
    aligned.inflation = z
    aligned.guide(0, own, reports, np.array([True]), cov)
    np.testing.assert_allclose(aligned.axes_used[0], [400.0, 100.0, 60.0])
    tilted = _computer([rotation_matrix(0.0, 0.5 * math.pi, 0.0)])
    tilted.inflation = z
    tilted.guide(0, own, reports, np.array([True]), cov)
    np.testing.assert_allclose(tilted.axes_used[0], [420.0, 120.0, 50.0], atol=1e-9)
