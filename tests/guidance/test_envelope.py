"""Exact-mode resolution held inside the flight-path envelope |gamma| <= gamma_max."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import guidance
from guidance.envelope import constrain_flight_path, flight_path_angle


def _band_samples(g_max: float, n_psi: int = 720, n_g: int = 121) -> np.ndarray:
    psi = np.linspace(0.0, 2.0 * math.pi, n_psi, endpoint=False)
    g = np.linspace(-g_max, g_max, n_g)
    G, P = np.meshgrid(g, psi, indexing="ij")
    return np.stack([np.cos(G) * np.cos(P), np.cos(G) * np.sin(P), np.sin(G)], -1).reshape(-1, 3)


def _clears_whole_cones(U, V, p_own, P, VT, S) -> np.ndarray:
    out = np.ones(U.shape[0], bool)
    for k in range(P.shape[0]):
        cd = guidance.conflicts(
            np.broadcast_to(p_own - P[k], U.shape), V * U - VT[k], np.broadcast_to(S[k], U.shape)
        )
        out &= ~cd.conflict
    return out


def _solve(p_own, V, n, P, VT, S, g_max, margin=1.0):
    dec = guidance.resolve(p_own, V, n, P, VT, S, mode="exact", margin=margin)
    return dec, constrain_flight_path(
        dec, p_own, V, n, P, VT, S, max_flight_path_rad=g_max, margin=margin
    )


def test_a_steep_optimum_is_brought_into_the_band_and_still_clears():
    # a wide, flat region straight ahead, slightly above the path: the least turn is a dive
    p_own = np.array([0.0, 0.0, 0.0])
    n = np.array([1.0, 0.0, 0.0])
    P = np.array([[8000.0, 0.0, 300.0]])
    VT = np.zeros((1, 3))
    S = np.array([[1500.0, 6000.0, 1500.0]])
    V = 150.0
    dec, band = _solve(p_own, V, n, P, VT, S, math.radians(5.0))
    assert flight_path_angle(dec.direction) < -math.radians(5.0)  # the free optimum is steep
    assert abs(flight_path_angle(band.direction)) <= math.radians(5.0) + 1e-9
    assert band.status == "avoiding" and band.clears
    assert _clears_whole_cones(band.direction[None], V, p_own, P, VT, S).all()
    assert np.linalg.norm(band.direction) == pytest.approx(1.0, abs=1e-12)
    assert "flight-path limit" in band.reason


def test_inside_the_band_the_decision_is_unchanged():
    p_own = np.zeros(3)
    n = np.array([1.0, 0.0, 0.0])
    P = np.array([[6000.0, 200.0, 0.0]])
    VT = np.array([[-50.0, 0.0, 0.0]])
    S = np.array([[500.0, 500.0, 300.0]])
    dec, band = _solve(p_own, 120.0, n, P, VT, S, math.radians(30.0))
    assert abs(flight_path_angle(dec.direction)) <= math.radians(30.0)
    assert band is dec


def test_no_conflict_is_left_alone():
    dec, band = _solve(
        np.zeros(3), 100.0, [1, 0, 0], [[0.0, 9000.0, 0.0]], [[0, 0, 0]], [[100, 100, 100]], 0.1
    )
    assert dec.status == "clear" and band is dec


@settings(max_examples=150, deadline=None)
@given(
    st.floats(-0.3, 0.3),
    st.floats(-0.6, 0.6),
    st.floats(300.0, 3000.0),
    st.floats(1.0, 15.0),
    st.integers(1, 3),
    st.floats(1.0, 5.0),
    st.integers(0, 2**31 - 1),
)
def test_band_answer_is_feasible_and_as_good_as_dense_sampling(dz, dy, size, g_deg, k, wide, seed):
    # regions wide across the track (wide) make the free optimum climb or dive: about a
    # third of the examples need the band search
    rng = np.random.default_rng(seed)
    V = 150.0
    p_own = np.zeros(3)
    n = np.array([1.0, 0.0, 0.0])
    P = np.array([[8000.0, dy * 4000.0, dz * 4000.0]]) + rng.normal(0, 1500.0, (k, 3))
    VT = rng.normal(0.0, 20.0, (k, 3))
    S = (np.abs(rng.normal(size, size / 3.0, (k, 3))) + 100.0) * [1.0, wide, 1.0]
    inside = ((p_own - P) ** 2 / S**2).sum(axis=1) < 1.0
    if inside.any():
        return
    g_max = math.radians(g_deg)
    dec, band = _solve(p_own, V, n, P, VT, S, g_max)
    assert np.isfinite(band.direction).all()
    assert abs(flight_path_angle(band.direction)) <= g_max + 1e-9
    idx = np.asarray(dec.considered, int)
    U = _band_samples(g_max)
    ok = _clears_whole_cones(U, V, p_own, P[idx], VT[idx], S[idx])
    if band is dec:
        return
    if ok.any():  # some band direction clears every cone: the search must find one
        assert "every considered cone" in band.reason
        assert _clears_whole_cones(band.direction[None], V, p_own, P[idx], VT[idx], S[idx]).all()
        # and it is at least as good as the best of ~87,000 band samples, to sampling
        assert band.direction @ n >= (U[ok] @ n).max() - 1e-4
