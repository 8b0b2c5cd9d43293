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

from guidance import resolution, resolve, single
from guidance.cones import Curves, loop_maxima, make_cones, one_loop, one_loop_maxima
from guidance.decision import Decision, avoiding_decision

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


# -- the one-target path from the arguments (guidance.single, issue 17) ------------------


def _fields(dec):
    return {name: getattr(dec, name) for name in Decision.__dataclass_fields__}


def _bitwise_same(a, b):
    fa, fb = _fields(a), _fields(b)
    for name in fa:
        x, y = fa[name], fb[name]
        if isinstance(x, np.ndarray):
            assert type(y) is np.ndarray and x.dtype == y.dtype, name
            assert x.tobytes() == y.tobytes(), name
        else:
            assert type(x) is type(y) and (x == y or (x != x and y != y)), name


@pytest.mark.parametrize("m", [128, 256, 512, 1024])
@pytest.mark.parametrize("vmax", [40.0, 140.0])  # one form of rho, or both
def test_one_loop_maxima_is_loop_maxima_of_one_loop_to_the_bit(m, vmax):
    """The fused kernel of the one-target path: the same operations in the same order,
    so the same bits as the general `loop_maxima` (itself held against Curves.maxima)."""
    rng = np.random.default_rng(m + 7 * int(vmax))
    for _ in range(300):
        s = rng.uniform(200.0, 3000.0, 3)
        r = rng.normal(size=3) * s * rng.uniform(1.01, 20.0)
        vt = rng.normal(size=3)
        vt *= rng.uniform(0.0, vmax) / np.linalg.norm(vt)
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        args = (r.tolist(), s.tolist(), vt.tolist(), V)
        _, phi, f, u = loop_maxima([one_loop(*args)], V, n.tolist(), m)
        assert one_loop_maxima(*args, n.tolist(), m) == (phi, f, u)


def test_one_loop_maxima_finds_maxima_at_the_wrap_around():
    """Samples 0 and m - 1 (whose neighbours wrap around the loop) are maxima exactly
    when the general code finds them there: n turned so the best sample is each in turn."""
    s, r, vt = [900.0, 700.0, 500.0], [6000.0, 300.0, -200.0], [-20.0, 10.0, 5.0]
    loop = one_loop(r, s, vt, V)
    seen = set()
    for a in np.linspace(0.0, 2.0 * math.pi, 721):
        for b in (-0.6, 0.0, 0.6):
            n = [math.cos(a) * math.cos(b), math.sin(a) * math.cos(b), math.sin(b)]
            ref = loop_maxima([loop], V, n, 128)
            assert one_loop_maxima(r, s, vt, V, n, 128) == ref[1:]
            seen.update(round(phi / (2.0 * math.pi / 128)) % 128 for phi in ref[1])
    assert {0, 127} <= seen  # both wrap-around samples were maxima at some n


def test_avoiding_decision_is_the_constructor():
    d, t = np.array([0.6, 0.8, 0.0]), np.array([12.5])
    kw = dict(considered=(0,), active=(0,), clears=True, turn_rad=0.25, reason="why")
    _bitwise_same(
        avoiding_decision(d, (0,), t, (0,), 0.25, "why"),
        Decision(d, "avoiding", "exact", (0,), t, **kw),
    )
    _bitwise_same(
        avoiding_decision(d, (), t, (), 0.0, "clear", status="clear"),
        Decision(d, "clear", "exact", (), t, reason="clear"),
    )


def test_resolve_one_takes_the_call_and_gives_the_general_codes_bits():
    """With ndarray arguments the one-target path answers (it does not decline), and its
    decision is the one of the plain-float start for lists (`_few_exact`), bit for bit;
    both are the reference's to rounding (test_resolve_fast_paths_match_the_reference)."""
    answered = 0
    for p, speed, n, P, VT, S, cur in _encounters(31, 1, 60):
        kw = dict(mode="exact", look_ahead_s=120.0, margin=1.05, current=cur)
        one = single.resolve_one(p, speed, n, P, VT, S, 120.0, 1.05, cur)
        lists = resolve(p.tolist(), speed, n.tolist(), P.tolist(), VT.tolist(), S.tolist(), **kw)
        assert single.resolve_one(p.tolist(), speed, n, P, VT, S, 120.0, 1.05, cur) is None
        if one is None:
            continue
        answered += 1
        _bitwise_same(one, lists)
        _bitwise_same(resolve(p, speed, n, P, VT, S, **kw), one)
        for shared_axes in (S[0],):  # semi-axes (3,), shared by the one target
            _bitwise_same(
                single.resolve_one(p, speed, n, P, VT, shared_axes, 120.0, 1.05, cur), one
            )
        assert single.resolve_one(p, speed, n, P, VT, S, 120.0, 1.05, None) is not None
    assert answered >= 50


def test_resolve_one_declines_what_it_does_not_check():
    """Anything but float64 ndarrays of the expected shapes, float scalars and valid
    values goes to the general code, which converts, checks and raises as documented."""
    p, speed, n, P, VT, S, cur = _encounters(2, 1, 1)[0]
    good = dict(
        p_own=p, speed=speed, nominal=n, p_targets=P, v_targets=VT, semi_axes=S,
        look_ahead_s=120.0, margin=1.05, current=cur,
    )  # fmt: skip
    assert single.resolve_one(**good) is not None
    bad = {
        "p_own": [p.tolist(), p.astype(np.float32), np.array([0.0, math.nan, 0.0]), p[:2]],
        "speed": [150, np.float64(150.0), -1.0, math.nan, math.inf],
        "nominal": [np.zeros(3), np.array([1e-200, 0.0, 0.0]), n.astype(int)],
        "p_targets": [P[0], np.vstack([P, P]), np.array([[math.inf, 0.0, 0.0]])],
        "v_targets": [VT.tolist(), np.array([[0.0, -math.inf, 0.0]])],
        "semi_axes": [-S, S * 0.0, S.astype(int), np.array([[math.nan, 1.0, 1.0]])],
        "look_ahead_s": [0.0, -1.0, math.nan, 120],
        "margin": [0.9, math.inf, math.nan, 1],
        "current": [np.zeros(3), np.array([math.nan, 1.0, 0.0]), cur.tolist()],
    }
    for name, values in bad.items():
        for value in values:
            assert single.resolve_one(**dict(good, **{name: value})) is None, (name, value)


def test_resolve_still_raises_on_bad_arguments():
    p, speed, n, P, VT, S, cur = _encounters(2, 1, 1)[0]
    with pytest.raises(ValueError, match="p_own"):
        resolve(np.array([0.0, math.nan, 0.0]), speed, n, P, VT, S, current=cur)
    with pytest.raises(ValueError, match="nominal"):
        resolve(p, speed, np.zeros(3), P, VT, S, current=cur)
    with pytest.raises(ValueError, match="semi_axes"):
        resolve(p, speed, n, P, VT, -S, current=cur)
    with pytest.raises(ValueError, match="margin"):
        resolve(p, speed, n, P, VT, S, current=cur, margin=0.5)
    with pytest.raises(ValueError, match="iterations"):
        resolve(p, speed, n, P, VT, S, current=cur, iterations=0)


def test_resolve_one_on_unpickled_arrays():
    """Arrays that crossed a process boundary (pickled: a float64 dtype object of their
    own, not numpy's shared one) take the one-target path all the same."""
    import pickle

    p, speed, n, P, VT, S, cur = pickle.loads(pickle.dumps(_encounters(2, 1, 1)[0]))
    assert single.resolve_one(p, speed, n, P, VT, S, 120.0, 1.05, cur) is not None
