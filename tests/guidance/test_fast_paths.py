"""The exact mode's cheaper paths against the reference numpy code they replace.

`guidance.resolution.FAST_PATHS` switches between them: the plain-float start for a few
targets, and one target to the answer with its curve maxima from a trig basis
(`guidance.cones.loop_maxima`), must give the reference's decisions, and its directions
to rounding; where the reference's tie-break rests on the last bits (a symmetric
encounter) they must give its answer bit for bit.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from guidance import resolution, resolve
from guidance.cones import Curves, loop_maxima, make_cones, one_loop

V = 150.0


def _encounters(seed: int, k: int, n: int, fast_targets: bool = False):
    """n resolve() argument sets with k targets, the first one on the nominal path."""
    rng = np.random.default_rng(seed)
    sets = []
    while len(sets) < n:
        P = np.column_stack(
            [rng.uniform(3e3, 3e4, k), rng.uniform(-8e3, 8e3, k), rng.uniform(-8e3, 8e3, k)]
        )
        S = rng.uniform(300.0, 1500.0, (k, 3))
        VT = rng.normal(size=(k, 3)) * 30.0
        P[0] = [rng.uniform(4e3, 8e3), rng.uniform(-300, 300), rng.uniform(-300, 300)]
        S[0] = rng.uniform(800.0, 1500.0, 3)
        VT[0] = rng.normal(size=3) * 40.0
        if fast_targets:  # faster than the own UAV: a curve of two branches
            VT[0] *= V * rng.uniform(1.05, 1.5) / np.linalg.norm(VT[0])
        if np.any(np.sum((P / S) ** 2, axis=1) < 1.05):
            continue
        cur = np.array([1.0, 0.0, 0.0]) + rng.normal(size=3) * 0.05
        sets.append(
            (np.zeros(3), V, np.array([1.0, 0.0, 0.0]), P, VT, S, cur / np.linalg.norm(cur))
        )
    return sets


def _both(monkeypatch, p, speed, n, P, VT, S, cur, **kw):
    kw = dict(mode="exact", look_ahead_s=120.0, margin=1.05, current=cur, **kw)
    monkeypatch.setattr(resolution, "FAST_PATHS", True)
    fast = resolve(p, speed, n, P, VT, S, **kw)
    monkeypatch.setattr(resolution, "FAST_PATHS", False)
    ref = resolve(p, speed, n, P, VT, S, **kw)
    return fast, ref


def _same_decision(fast, ref, tol=1e-9):
    assert fast.status == ref.status
    assert fast.reason == ref.reason
    assert fast.active == ref.active and fast.considered == ref.considered
    assert fast.conflicting == ref.conflicting and fast.clears == ref.clears
    np.testing.assert_array_equal(fast.t_entry_s, ref.t_entry_s)
    assert np.abs(fast.direction - ref.direction).max() <= tol
    assert abs(fast.turn_rad - ref.turn_rad) <= tol


@pytest.mark.parametrize("k", [1, 2, 4, 16])
def test_resolve_fast_paths_match_the_reference(monkeypatch, k):
    n_avoiding = 0
    for *args, cur in _encounters(17 + k, k, 40 if k < 16 else 8):
        fast, ref = _both(monkeypatch, *args, cur)
        _same_decision(fast, ref)
        n_avoiding += ref.status == "avoiding"
    assert n_avoiding >= (5 if k < 16 else 1)  # the cases exercise the avoiding path


def test_faster_targets_take_the_reference_path(monkeypatch):
    for *args, cur in _encounters(5, 1, 20, fast_targets=True):
        fast, ref = _both(monkeypatch, *args, cur)
        _same_decision(fast, ref, tol=0.0)


def test_one_loop_is_make_cones_and_curves_for_one_target():
    rng = np.random.default_rng(3)
    for _ in range(50):
        s = rng.uniform(200.0, 3000.0, 3)
        r = rng.normal(size=3) * s * rng.uniform(1.1, 10.0)
        vt = rng.normal(size=3) * 40.0
        c0, e1, e2, v, cc = one_loop(r.tolist(), s.tolist(), vt.tolist(), V)
        curves = Curves(make_cones(r[None, :], s[None, :], vt[None, :]), V)
        for mine, ref in ((c0, curves.c0s), (e1, curves.e1s), (e2, curves.e2s)):
            np.testing.assert_allclose(mine, ref[0], rtol=1e-14, atol=1e-9)
        assert v == vt.tolist()
        assert cc == pytest.approx(float(curves.cc[0]), rel=1e-14)


@pytest.mark.parametrize("m", [128, 256, 1024])
@pytest.mark.parametrize("vmax", [40.0, 140.0])  # one form of rho, or both
def test_loop_maxima_are_the_curve_maxima(m, vmax):
    rng = np.random.default_rng(m + int(vmax))
    for _ in range(30):
        K = int(rng.integers(1, 5))
        s = rng.uniform(200.0, 3000.0, (K, 3))
        r = rng.normal(size=(K, 3)) * s * rng.uniform(1.1, 10.0, (K, 1))
        vt = rng.normal(size=(K, 3))
        vt *= rng.uniform(0.0, vmax, (K, 1)) / np.linalg.norm(vt, axis=1)[:, None]
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        curves = Curves(make_cones(r, s, vt), V)
        k0, _, phi0, f0, u0, _ = curves.maxima(n, m, 1)
        loops = [one_loop(r[i].tolist(), s[i].tolist(), vt[i].tolist(), V) for i in range(K)]
        k1, phi1, f1, u1 = loop_maxima(loops, V, n.tolist(), m)
        assert k1 == k0.tolist()
        np.testing.assert_allclose(phi1, phi0, rtol=0.0, atol=1e-9)
        np.testing.assert_allclose(f1, f0, rtol=0.0, atol=1e-12)
        np.testing.assert_allclose(np.reshape(u1, (-1, 3)), u0, rtol=0.0, atol=1e-9)


def test_a_symmetric_tie_is_broken_as_the_reference_does(monkeypatch):
    """A target dead ahead, symmetric about the horizontal plane: climbing and descending
    tie in u . n and u . current, so the reference's choice rests on its last bits; the
    fast path hands it over and the answer is the reference's, to the bit."""
    P = np.array([[6000.0, 0.0, 0.0]])
    S = np.array([[1000.0, 1000.0, 800.0]])
    n = np.array([1.0, 0.0, 0.0])
    for vy in (0.0, 10.0, -15.0):
        VT = np.array([[-40.0, vy, 0.0]])
        fast, ref = _both(monkeypatch, np.zeros(3), V, n, P, VT, S, n)
        assert fast.status == ref.status == "avoiding"
        np.testing.assert_array_equal(fast.direction, ref.direction)


def test_fast_path_is_deterministic():
    for *args, cur in _encounters(9, 1, 10):
        a = resolve(*args, look_ahead_s=120.0, margin=1.05, current=cur)
        b = resolve(*args, look_ahead_s=120.0, margin=1.05, current=cur)
        assert a.direction.tobytes() == b.direction.tobytes()
        assert math.isclose(a.turn_rad, b.turn_rad, rel_tol=0.0, abs_tol=0.0)


def test_clear_and_inside_the_margin_are_the_references_to_the_bit(monkeypatch):
    """The plain-float start gives the same bits on the way to "clear", and hands a UAV
    inside a margin (recovering, or the way out of a true region) to the general code."""
    P = np.array([[6000.0, 0.0, 0.0], [0.0, 9000.0, 0.0]])
    S = np.array([[1000.0, 1000.0, 800.0], [900.0, 700.0, 600.0]])
    VT = np.array([[-40.0, 5.0, 0.0], [0.0, -20.0, 3.0]])
    n = np.array([1.0, 0.0, 0.0])
    own = (
        np.zeros(3),  # conflicts ahead
        np.array([0.0, 0.0, 5000.0]),  # clear
        np.array([4970.0, 0.0, 0.0]),  # inside target 0's margin (1.05), not its region
        np.array([5500.0, 0.0, 0.0]),  # inside target 0's true region
    )
    for p in own:
        for k in (1, 2):
            fast, ref = _both(monkeypatch, p, V, n, P[:k], VT[:k], S[:k], n)
            _same_decision(fast, ref, tol=1e-12)
            if ref.status != "avoiding":
                assert fast.direction.tobytes() == ref.direction.tobytes()
