"""Conflict detection (eq. 6): definitions, special cases, the paper's entry times, checks."""

from __future__ import annotations

import math
from unittest import mock

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import guidance
from guidance import ConflictArrays, ConflictData, conflict, conflicts, detection

KM = 1000.0
OWN_P = np.array([10.0, 20.0, 7.0]) * KM
OWN_V = np.array([-70.0, -130.0, -115.0])
T1 = dict(p=np.zeros(3), v=np.array([30.0, 70.0, -50.0]), s=np.array([2.0, 1.5, 1.0]) * KM)
# target 2 with the erratum in docs/method.md: (0, 1.5, -6.0) km, not the printed (0, 15, -60)
T2 = dict(p=np.array([0.0, 1.5, -6.0]) * KM, v=np.zeros(3), s=np.array([5.0, 6.5, 3.0]) * KM)

finite = st.floats(-1.0, 1.0, allow_nan=False)
vec = st.tuples(finite, finite, finite).map(np.array)
axes = st.tuples(*[st.floats(0.2, 5.0)] * 3).map(np.array)


# -- the paper's scenarios --------------------------------------------------------------


def test_paper_entry_times_on_the_straight_path():
    d1 = conflict(OWN_P - T1["p"], OWN_V - T1["v"], T1["s"])
    d2 = conflict(OWN_P - T2["p"], OWN_V - T2["v"], T2["s"])
    assert d1.conflict and d1.upcoming and not d1.inside
    assert d2.conflict and d2.upcoming
    assert round(d1.t_entry, 1) == 95.6
    assert round(d2.t_entry, 1) == 104.0
    assert d1.t_entry < d1.t_closest < d1.t_exit


def test_printed_target_2_position_never_meets_the_path():
    # the OCR'd (0, 15, -60) km: B^2 - AC < 0, contradicting the paper's 104 s (erratum)
    d = conflict(OWN_P - np.array([0.0, 15.0, -60.0]) * KM, OWN_V, T2["s"])
    assert d.discriminant < 0.0
    assert not d.conflict
    assert math.isnan(d.t_entry) and math.isnan(d.t_exit)


def test_vectorised_matches_scalar_on_the_paper_targets():
    r = np.stack([OWN_P - T1["p"], OWN_P - T2["p"]])
    v = np.stack([OWN_V - T1["v"], OWN_V - T2["v"]])
    s = np.stack([T1["s"], T2["s"]])
    many = conflicts(r, v, s)
    assert isinstance(many, ConflictArrays)
    assert len(many) == 2
    for i in range(2):
        one = conflict(r[i], v[i], s[i])
        for name in ConflictData.__dataclass_fields__:
            np.testing.assert_allclose(getattr(many, name)[i], getattr(one, name), rtol=1e-15)


# -- definitions -------------------------------------------------------------------------


def _inside(points: np.ndarray, s: np.ndarray) -> np.ndarray:
    return np.sum((points / s) ** 2, axis=-1) < 1.0


@settings(max_examples=300, deadline=None)
@given(vec, vec, axes, st.floats(0.5, 4.0))
def test_conflict_agrees_with_points_sampled_along_the_line(r, v, s, scale):
    r = r * scale * s.max()
    d = conflict(r, v, s)
    tau = np.linspace(0.0, 200.0, 40001)
    inside = _inside(r + v * tau[:, None], s)
    if d.conflict:
        # every sample strictly between max(t_entry, 0) and t_exit is inside
        lo, hi = max(d.t_entry, 0.0), d.t_exit
        mid = (tau > lo + 1e-6 * (1 + hi)) & (tau < hi - 1e-6 * (1 + hi))
        assert inside[mid].all()
        assert not inside[(tau < d.t_entry - 1e-6 * (1 + abs(d.t_entry)))].any()
        assert not inside[(tau > hi + 1e-6 * (1 + hi))].any()
    else:
        assert not inside.any() or inside.sum() <= 2  # tangency touches at most a sample
    # on the surface at the roots; not where A is subnormal (a relative speed under about
    # 1e-154 m/s, e.g. v = (0, 0, 2.5e-161)): A then has too few significant bits
    # (test_vanishing_relative_velocity has those cases)
    if d.discriminant > 0.0 and d.A >= np.finfo(float).tiny:
        for t in (d.t_entry, d.t_exit):
            p = r + v * t
            np.testing.assert_allclose(np.sum((p / s) ** 2), 1.0, rtol=1e-8, atol=1e-8)


def _assert_same(many: ConflictArrays, i: int, one: ConflictData) -> None:
    """Row i of the vectorised test equals the scalar one bit for bit (nan == nan)."""
    for name in ConflictData.__dataclass_fields__:
        np.testing.assert_array_equal(getattr(many, name)[i], getattr(one, name), err_msg=name)


tiny = st.sampled_from([0.0, 1e-300, 1.2e-226, 1e-160, 1e-154, 1e-100, 1e-30])
rough_vec = st.one_of(vec, st.tuples(tiny, tiny, tiny).map(np.array), vec.map(lambda x: x * 1e-160))


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.one_of(vec, rough_vec), rough_vec, axes), min_size=0, max_size=12))
def test_vectorised_conflicts_equal_the_scalar_test(rows):
    # including relative velocities so small that A underflows to 0 or to a subnormal,
    # and positions on the surface or at the centre
    r = np.array([x[0] * 3 for x in rows]).reshape(-1, 3)
    v = np.array([x[1] for x in rows]).reshape(-1, 3)
    s = np.array([x[2] for x in rows]).reshape(-1, 3)
    many = conflicts(r, v, s, look_ahead_s=2.0)
    with mock.patch.object(detection, "_FEW", 0):  # numpy for any number of targets
        with_numpy = conflicts(r, v, s, look_ahead_s=2.0)
    assert many.conflict.shape == with_numpy.conflict.shape == (len(rows),)
    for i in range(len(rows)):
        one = conflict(r[i], v[i], s[i], look_ahead_s=2.0)
        _assert_same(many, i, one)
        _assert_same(with_numpy, i, one)


@pytest.mark.parametrize(
    ("r", "v", "conflict_", "times"),
    [
        ([0.0, 1e-92, 0.0], [0.0, 1.2e-226, 0.0], True, (-math.inf, math.inf)),  # A underflows
        ([0.0, 1.0, 0.0], [0.0, 1.2e-226, 0.0], False, (math.nan, math.nan)),  # on the surface
        ([0.0, 2.0, 0.0], [0.0, -1e-160, 0.0], True, None),  # A subnormal: entry at 1e160 s
    ],
)
def test_vanishing_relative_velocity(r, v, conflict_, times):
    one = conflict(r, v, np.ones(3))
    many = conflicts(np.array([r]), np.array([v]), np.ones(3))
    _assert_same(many, 0, one)
    assert one.conflict is conflict_
    if times is not None:
        np.testing.assert_array_equal([one.t_entry, one.t_exit], times)


def test_inside_is_a_conflict_with_entry_in_the_past():
    s = np.array([2.0, 1.0, 1.0])
    d = conflict(np.array([0.5, 0.0, 0.0]), np.array([1.0, 0.0, 0.0]), s)
    assert d.inside and d.conflict
    assert d.t_entry < 0.0 < d.t_exit
    np.testing.assert_allclose([d.t_entry, d.t_exit], [-2.5, 1.5])
    assert not d.upcoming  # moving outwards: B > 0


def test_zero_relative_velocity():
    s = np.ones(3)
    inside = conflict(np.array([0.1, 0.0, 0.0]), np.zeros(3), s)
    assert inside.conflict and inside.t_entry == -math.inf and inside.t_exit == math.inf
    assert math.isnan(inside.t_closest)
    outside = conflict(np.array([2.0, 0.0, 0.0]), np.zeros(3), s)
    assert not outside.conflict
    assert math.isnan(outside.t_entry) and math.isnan(outside.t_exit)
    many = conflicts(np.array([[0.1, 0, 0], [2.0, 0, 0]]), np.zeros((2, 3)), s)
    np.testing.assert_array_equal(many.conflict, [True, False])
    assert many.t_entry[0] == -math.inf and math.isnan(many.t_entry[1])


def test_tangency_touches_but_is_not_a_conflict():
    s = np.array([3.0, 2.0, 1.0])
    d = conflict(np.array([-5.0, 2.0, 0.0]), np.array([1.0, 0.0, 0.0]), s)
    assert abs(d.discriminant) < 1e-15  # rounding of B^2 - AC: counts as zero
    assert not d.conflict
    np.testing.assert_allclose([d.t_entry, d.t_exit], [5.0, 5.0], rtol=1e-15)
    many = conflicts(np.array([[-5.0, 2.0, 0.0]]), np.array([[1.0, 0.0, 0.0]]), s)
    assert not many.conflict[0]
    np.testing.assert_allclose([many.t_entry[0], many.t_exit[0]], [5.0, 5.0], rtol=1e-15)


def test_on_the_surface_moving_in_and_out():
    s = np.array([2.0, 1.0, 1.0])
    going_in = conflict(np.array([2.0, 0.0, 0.0]), np.array([-1.0, 0.0, 0.0]), s)
    assert going_in.conflict and going_in.t_entry == 0.0
    np.testing.assert_allclose(going_in.t_exit, 4.0)
    going_out = conflict(np.array([2.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0]), s)
    assert not going_out.conflict


def test_past_crossing_keeps_times_but_is_not_a_conflict():
    d = conflict(np.array([5.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0]), np.ones(3))
    assert not d.upcoming and not d.conflict
    np.testing.assert_allclose([d.t_entry, d.t_exit], [-6.0, -4.0])


def test_look_ahead_cuts_late_conflicts():
    r, v, s = np.array([-10.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0]), np.ones(3)
    assert conflict(r, v, s, look_ahead_s=9.0).conflict
    assert not conflict(r, v, s, look_ahead_s=8.9).conflict
    inside = conflict(np.zeros(3), v, s, look_ahead_s=1e-3)
    assert inside.conflict  # already inside counts whatever the horizon


def test_empty_and_shared_semi_axes():
    empty = conflicts(np.zeros((0, 3)), np.zeros((0, 3)), np.ones(3))
    assert len(empty) == 0 and empty.conflict.dtype == bool
    r = np.array([[-10.0, 0, 0], [-10.0, 5.0, 0]])
    v = np.array([[1.0, 0, 0], [1.0, 0, 0]])
    np.testing.assert_array_equal(conflicts(r, v, np.ones(3)).conflict, [True, False])
    broadcast = np.broadcast_to(np.ones(3), (2, 3))  # what the master passes
    np.testing.assert_array_equal(conflicts(r, v, broadcast).conflict, [True, False])


def test_public_names():
    for name in ("conflict", "conflicts", "ConflictData", "ConflictArrays", "miss_distance"):
        assert hasattr(guidance, name)


# -- input checks ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (dict(r=[1.0, 2.0], v=[0, 0, 1.0], semi_axes=[1, 1, 1.0]), r"r must have shape \(3,\)"),
        (dict(r=[1.0, 2, 3], v=[0, 0, np.nan], semi_axes=[1, 1, 1.0]), "v must be finite"),
        (dict(r=[1.0, 2, 3], v=[0, 0, 1.0], semi_axes=[1, 0, 1.0]), "semi_axes must be strictly"),
        (dict(r=[1.0, 2, 3], v=[0, 0, 1.0], semi_axes=[1, -1, 1.0]), "semi_axes must be strictly"),
        (dict(r=[1.0, 2, 3], v=[0, 0, 1.0], semi_axes=[1, np.inf, 1.0]), "semi_axes must be"),
        (dict(r="abc", v=[0, 0, 1.0], semi_axes=[1, 1, 1.0]), "r must be an array of real"),
    ],
)
def test_conflict_rejects_bad_inputs(kwargs, match):
    with pytest.raises(ValueError, match=match):
        conflict(**kwargs)


def test_conflict_rejects_bad_look_ahead():
    with pytest.raises(ValueError, match="look_ahead_s must be a positive number or inf"):
        conflict([1.0, 0, 0], [1.0, 0, 0], [1.0, 1, 1], look_ahead_s=0.0)


def test_conflicts_rejects_bad_shapes():
    with pytest.raises(ValueError, match=r"r must have shape \(N, 3\)"):
        conflicts(np.zeros(3), np.zeros(3), np.ones(3))
    with pytest.raises(ValueError, match=r"v must have shape \(2, 3\)"):
        conflicts(np.zeros((2, 3)), np.zeros((3, 3)), np.ones(3))
    with pytest.raises(ValueError, match=r"semi_axes must have shape \(2, 3\)"):
        conflicts(np.zeros((2, 3)), np.zeros((2, 3)), np.ones((3, 3)))
    with pytest.raises(ValueError, match="r must be finite"):
        conflicts(np.full((1, 3), np.inf), np.zeros((1, 3)), np.ones(3))
