"""resolve(): the paper's scenarios, exact mode against sampled directions, paper mode."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import guidance
from guidance import Decision, conflicts, grazing_direction, resolve

KM = 1000.0
OWN_P = np.array([10.0, 20.0, 7.0]) * KM
OWN_V = np.array([-70.0, -130.0, -115.0])
SPEED = float(np.linalg.norm(OWN_V))
TARGETS_P = np.array([[0.0, 0.0, 0.0], [0.0, 1.5, -6.0]]) * KM  # target 2 corrected
TARGETS_V = np.array([[30.0, 70.0, -50.0], [0.0, 0.0, 0.0]])
TARGETS_S = np.array([[2.0, 1.5, 1.0], [5.0, 6.5, 3.0]]) * KM


def _fibonacci(k: int) -> np.ndarray:
    i = np.arange(k) + 0.5
    z = 1.0 - 2.0 * i / k
    t = math.pi * (1.0 + 5.0**0.5) * i
    rr = np.sqrt(1.0 - z * z)
    return np.stack([rr * np.cos(t), rr * np.sin(t), z], axis=1)


SPHERE = _fibonacci(20000)


def _clear_of_all(U, p, V, P, VT, S, look=math.inf, slack=0.0) -> np.ndarray:
    """(L,) directions U whose velocity V u has no conflict with any target (own test)."""
    L, N = U.shape[0], P.shape[0]
    S = np.broadcast_to(S, (N, 3)) * (1.0 + slack)
    vel = (V * U)[:, None, :] - VT[None, :, :]
    r = np.broadcast_to(p - P, (L, N, 3)).reshape(-1, 3)
    cd = conflicts(
        r, vel.reshape(-1, 3), np.broadcast_to(S, (L, N, 3)).reshape(-1, 3), look_ahead_s=look
    )
    return ~cd.conflict.reshape(L, N).any(axis=1)


# -- the paper's scenarios ----------------------------------------------------------------


def test_paper_entry_times_on_the_unmodified_straight_path():
    n = OWN_V / SPEED
    for mode in ("exact", "paper"):
        dec = resolve(OWN_P, SPEED, n, TARGETS_P, TARGETS_V, TARGETS_S, mode=mode)
        assert isinstance(dec, Decision)
        assert dec.conflicting == (0, 1)  # ordered by predicted entry
        np.testing.assert_allclose(dec.t_entry_s, [95.6, 104.0], atol=0.05)
        assert dec.status == "avoiding"
        assert dec.clears or mode == "paper"  # the paper's rule needs iterating (below)


def test_paper_pairwise_exact_direction_grazes_target_1():
    n = OWN_V / SPEED
    dec = resolve(OWN_P, SPEED, n, TARGETS_P[:1], TARGETS_V[:1], TARGETS_S[:1], margin=1.05)
    assert dec.status == "avoiding" and dec.active == (0,)
    rel = SPEED * dec.direction - TARGETS_V[0]
    d = guidance.conflict(OWN_P - TARGETS_P[0], rel, TARGETS_S[0] * 1.05)
    assert not d.conflict
    assert abs(d.discriminant) <= 1e-5 * (d.B**2 + abs(d.A * d.C))  # grazing
    assert 0.0 < dec.turn_rad < 0.5


def test_nominal_without_conflict_is_returned_unchanged():
    dec = resolve(OWN_P, SPEED, -OWN_V, TARGETS_P, TARGETS_V, TARGETS_S)
    assert dec.status == "clear" and dec.conflicting == ()
    np.testing.assert_allclose(dec.direction, -OWN_V / SPEED)
    assert (
        resolve(OWN_P, SPEED, OWN_V, np.zeros((0, 3)), np.zeros((0, 3)), [1.0, 1, 1]).status
        == "clear"
    )


def test_look_ahead_ignores_late_conflicts_and_margin_inflates():
    n = OWN_V / SPEED
    late = resolve(OWN_P, SPEED, n, TARGETS_P, TARGETS_V, TARGETS_S, look_ahead_s=60.0)
    assert late.status == "clear"  # first entry at 95.6 s
    np.testing.assert_allclose(late.t_entry_s, [95.6, 104.0], atol=0.05)  # still reported
    # a sphere the path passes 50 m outside of: a 10 % margin makes it a conflict
    P, S, VT = np.array([[5000.0, 1050.0, 0.0]]), np.full(3, 1000.0), np.zeros((1, 3))
    assert resolve(np.zeros(3), 100.0, [1.0, 0, 0], P, VT, S).status == "clear"
    dec = resolve(np.zeros(3), 100.0, [1.0, 0, 0], P, VT, S, margin=1.1)
    assert dec.status == "avoiding"
    assert not guidance.conflict(-P[0], 100.0 * dec.direction, S * 1.1).conflict


# -- exact mode -----------------------------------------------------------------------------


@st.composite
def encounters(draw):
    """Own UAV at the origin flying +x; K targets ahead, stationary or slower, outside."""
    k = draw(st.integers(1, 5))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    V = 150.0
    P = np.column_stack(
        [rng.uniform(2000, 12000, k), rng.uniform(-1500, 1500, k), rng.uniform(-1500, 1500, k)]
    )
    S = rng.uniform(500, 2500, (k, 3))
    moving = rng.random(k) < 0.5
    VT = rng.normal(size=(k, 3)) * rng.uniform(0, 0.5 * V, (k, 1)) * moving[:, None]
    outside = np.sum((P / S) ** 2, axis=1) > 1.2
    return P[outside], VT[outside], S[outside], V


@settings(max_examples=80, deadline=None)
@given(encounters())
def test_exact_clears_every_cone_and_nothing_sampled_beats_it(enc):
    P, VT, S, V = enc
    p, n = np.zeros(3), np.array([1.0, 0.0, 0.0])
    dec = resolve(p, V, n, P, VT, S, mode="exact")
    ok = _clear_of_all(SPHERE, p, V, P, VT, S, slack=1e-6)
    if dec.status == "clear":
        assert _clear_of_all(n[None], p, V, P, VT, S)[0]
        return
    if dec.status == "infeasible":
        assert not ok.any()  # no sampled direction clears every cone either
        return
    assert dec.status == "avoiding" and dec.clears
    assert abs(np.linalg.norm(dec.direction) - 1.0) < 1e-12
    assert _clear_of_all(dec.direction[None], p, V, P, VT, S)[0]  # every whole cone
    if ok.any():  # optimal: no sampled clear direction is closer to the nominal one
        assert float((SPHERE[ok] @ n).max()) <= float(dec.direction @ n) + 1e-6


@pytest.mark.parametrize("k", [2, 8, 32])
def test_exact_with_many_targets(k):
    rng = np.random.default_rng(k)
    V, p, n = 150.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.column_stack(
        [rng.uniform(3000, 30000, k), rng.uniform(-8000, 8000, k), rng.uniform(-8000, 8000, k)]
    )
    S = rng.uniform(300, 1500, (k, 3))
    VT = rng.normal(size=(k, 3)) * 30.0
    P[0], S[0], VT[0] = [5000.0, 0.0, 0.0], 1000.0, 0.0  # a conflict on the nominal path
    dec = resolve(p, V, n, P, VT, S, mode="exact", look_ahead_s=120.0)
    assert dec.status in ("avoiding", "infeasible")
    if dec.status == "avoiding":
        assert _clear_of_all(dec.direction[None], p, V, P, VT, S, look=120.0)[0]
        ok = _clear_of_all(SPHERE, p, V, P, VT, S, look=120.0, slack=1e-6)
        assert float((SPHERE[ok] @ n).max()) <= float(dec.direction @ n) + 1e-6
    else:
        assert not _clear_of_all(SPHERE, p, V, P, VT, S, look=120.0).any()


def test_exact_reports_when_no_direction_exists():
    # six large spheres close around the own UAV: every direction enters one of them
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.concatenate([np.eye(3), -np.eye(3)]) * 1200.0
    S = np.full(3, 1000.0)
    dec = resolve(p, V, n, P, np.zeros((6, 3)), S, mode="exact")
    assert not _clear_of_all(SPHERE, p, V, P, np.zeros((6, 3)), S).any()
    assert dec.status == "infeasible" and not dec.clears
    assert "no direction" in dec.reason
    assert np.all(np.isfinite(dec.direction))


def test_exact_vertex_between_two_overlapping_cones():
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.array([[5000.0, 900.0, 0.0], [5000.0, -900.0, 0.0]])
    S = np.full(3, 1000.0)
    dec = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="exact")
    assert dec.status == "avoiding" and dec.active == (0, 1)
    assert "vertex" in dec.reason
    # the vertex of the two cones: out of their plane, grazing both
    for i in range(2):
        d = guidance.conflict(p - P[i], V * dec.direction, S)
        assert not d.conflict
        assert abs(d.discriminant) <= 1e-5 * (d.B**2 + abs(d.A * d.C))


def test_inside_a_region_flies_the_shortest_way_out():
    P, S = np.array([[100.0, 0.0, 0.0]]), np.array([1000.0, 2000.0, 300.0])
    for mode in ("exact", "paper"):
        dec = resolve(np.zeros(3), 100.0, [1.0, 0, 0], P, np.zeros((1, 3)), S, mode=mode)
        assert dec.status == "infeasible" and dec.inside == (0,)
        x, d = guidance.closest_point(np.zeros(3), P[0], S)  # off the axis: x = 110 m
        assert d < 0.0
        np.testing.assert_allclose(dec.direction, x / np.linalg.norm(x), atol=1e-12)


# -- paper mode (section 4) ---------------------------------------------------------------


def test_paper_single_conflict_flies_its_grazing_direction():
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P, S = np.array([[5000.0, 300.0, 200.0]]), np.array([1000.0, 800.0, 600.0])
    dec = resolve(p, V, n, P, np.zeros((1, 3)), S, mode="paper")
    assert dec.status == "avoiding" and dec.considered == (0,) and not dec.perturbed
    np.testing.assert_allclose(dec.direction, grazing_direction(p - P[0], n, S), atol=1e-6)
    assert dec.clears


def test_paper_two_conflicts_sum_their_grazing_directions():
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.array([[4000.0, 600.0, 300.0], [6000.0, -700.0, -200.0]])
    S = np.array([[1000.0, 800.0, 700.0], [1500.0, 1200.0, 900.0]])
    dec = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper")
    assert dec.conflicting == (0, 1) and dec.considered == (0, 1)
    g = [grazing_direction(p - P[i], n, S[i]) for i in range(2)]
    want = (g[0] + g[1]) / np.linalg.norm(g[0] + g[1])
    np.testing.assert_allclose(dec.direction, want, atol=1e-6)


def test_paper_iteration_converges_to_the_contact_point():
    # fed back step after step, the vector sum settles where both cones are grazed: the
    # exact vertex
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.array([[5000.0, 700.0, 300.0], [5000.0, -700.0, 300.0]])
    S = np.full(3, 1000.0)
    u = n
    for _ in range(300):
        dec = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", current=u)
        u = dec.direction
    exact = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="exact")
    np.testing.assert_allclose(u, exact.direction, atol=1e-4)
    assert _clear_of_all(u[None], p, V, P, np.zeros((2, 3)), S, slack=-1e-4)[0]


def test_paper_parallel_case_is_perturbed_deterministically():
    # two equal spheres either side of the path: the deflections are antiparallel and the
    # plain vector sum stays on the line (and still conflicts with both)
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.array([[5000.0, 900.0, 0.0], [5000.0, -900.0, 0.0]])
    S = np.full(3, 1000.0)
    sides = set()
    for seed in range(8):
        a = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", seed=seed)
        b = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", seed=seed)
        assert a.perturbed and b.perturbed
        np.testing.assert_array_equal(a.direction, b.direction)  # same seed, same side
        assert abs(a.direction[1]) < 1e-9 < abs(a.direction[2])  # out of the targets' plane
        sides.add(bool(a.direction[2] > 0))
    assert sides == {True, False}  # the seed picks the side
    # fed back, the perturbed direction leaves the line and converges to a vertex
    u = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", seed=0).direction
    for _ in range(300):
        dec = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", current=u, seed=0)
        u = dec.direction
    assert not dec.perturbed and dec.clears
    exact = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="exact")
    np.testing.assert_allclose(np.abs(u), np.abs(exact.direction), atol=1e-4)


def test_paper_iterations_argument_equals_feeding_back():
    V, p, n = 100.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    P = np.array([[5000.0, 700.0, 300.0], [5000.0, -700.0, 300.0]])
    S = np.full(3, 1000.0)
    u = n
    for _ in range(5):
        u = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", current=u).direction
    five = resolve(p, V, n, P, np.zeros((2, 3)), S, mode="paper", iterations=5).direction
    np.testing.assert_allclose(five, u, atol=1e-12)


# -- inputs and package ---------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (dict(mode="fast"), "mode must be"),
        (dict(margin=0.9), "margin must be"),
        (dict(iterations=0), "iterations must be"),
        (dict(look_ahead_s=-1.0), "look_ahead_s"),
        (dict(current=[0.0, 0.0, 0.0]), "current must be a non-zero"),
    ],
)
def test_resolve_rejects_bad_inputs(kwargs, match):
    with pytest.raises(ValueError, match=match):
        resolve(OWN_P, SPEED, OWN_V, TARGETS_P, TARGETS_V, TARGETS_S, **kwargs)
    with pytest.raises(ValueError, match="speed"):
        resolve(OWN_P, 0.0, OWN_V, TARGETS_P, TARGETS_V, TARGETS_S)
    with pytest.raises(ValueError, match=r"v_targets must have shape \(2, 3\)"):
        resolve(OWN_P, SPEED, OWN_V, TARGETS_P, TARGETS_V[:1], TARGETS_S)


def test_public_names_and_a_light_import():
    for name in (
        "resolve",
        "Decision",
        "grazing_direction",
        "grazing_direction_at_speed",
        "lagrange_grazing",
        "Tracker",
        "TrackerGains",
        "DesignSpec",
        "design_gains",
        "analyze_gains",
    ):
        assert hasattr(guidance, name) and name in guidance.__all__
    code = "import sys, guidance; print('control' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"  # python-control loads only when designing
