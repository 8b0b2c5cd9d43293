"""Gain design: tau- and step-awareness, margins on the grid, the fixed-gain comparison."""

from __future__ import annotations

import dataclasses
import itertools
import math

import control
import numpy as np
import pytest

from guidance.design import (
    DesignReport,
    DesignSpec,
    GainsFormatError,
    SpecNotMetWarning,
    TrackerGains,
    analyze_gains,
    design_gains,
)

V = 187.0  # m/s, the paper scenario's speed
TAUS = (0.1, 0.5, 1.0, 2.0)
STEPS = (0.01, 0.05)


def _rel(a: float, b: float) -> float:
    return abs(a - b) / max(abs(a), abs(b))


def test_gains_change_with_tau_phi_and_only_the_heading_loop():
    fast = design_gains(0.1, 0.5, 0.05, V)
    slow = design_gains(2.0, 0.5, 0.05, V)
    # A slow bank actuator gets more bank feedback (LQR speeds it up).
    assert slow.k_bank > 5 * fast.k_bank > 0
    assert _rel(slow.k_psi, fast.k_psi) > 1e-3
    assert slow.k_gamma == fast.k_gamma


def test_gains_change_with_tau_theta_and_only_the_flight_path_loop():
    fast = design_gains(0.5, 0.1, 0.05, V)
    slow = design_gains(0.5, 2.0, 0.05, V)
    assert slow.k_gamma > 10 * fast.k_gamma > 0
    assert (slow.k_psi, slow.k_bank) == (fast.k_psi, fast.k_bank)


@pytest.mark.parametrize("tau", TAUS)
def test_gains_change_with_the_step(tau):
    fine = design_gains(tau, tau, 0.01, V)
    coarse = design_gains(tau, tau, 0.05, V)
    assert _rel(fine.k_psi, coarse.k_psi) > 5e-4
    assert _rel(fine.k_bank, coarse.k_bank) > 5e-4
    assert _rel(fine.k_gamma, coarse.k_gamma) > 5e-3
    assert (fine.step_s, coarse.step_s) == (0.01, 0.05)


def test_gains_record_what_they_were_designed_for():
    g = design_gains(0.7, 0.3, 0.02, 120.0, delay_steps=2)
    assert (g.tau_phi_s, g.tau_theta_s, g.step_s, g.speed_mps, g.delay_steps) == (
        0.7,
        0.3,
        0.02,
        120.0,
        2,
    )
    assert g.spec == DesignSpec()
    assert len(g.k_bank_delay) == len(g.k_pitch_delay) == 2


def _grid_reports():
    for tau_phi, tau_theta, h in itertools.product(TAUS, TAUS, STEPS):
        g = design_gains(tau_phi, tau_theta, h, V)
        yield (tau_phi, tau_theta, h), analyze_gains(g, tau_phi, tau_theta, h, V)


GRID = dict(_grid_reports())


@pytest.mark.parametrize("key", sorted(GRID), ids=lambda k: "tp{}-tt{}-h{}".format(*k))
def test_margins_on_the_discrete_loop_meet_the_acceptance_floors(key):
    report = GRID[key]
    for loop in (report.heading, report.flight_path):
        assert all(abs(p) < 1.0 for p in loop.poles), loop.name
        assert loop.phase_margin_deg >= 45.0, loop.name
        assert loop.gain_margin_db >= 6.0, loop.name
        assert loop.damping_min >= 0.8 - 1e-9, loop.name
        assert loop.overshoot_pct <= 5.0, loop.name


def test_heading_time_constant_follows_the_spec_when_the_actuator_is_fast():
    spec = DesignSpec(heading_time_constant_s=3.0)
    g = design_gains(0.1, 0.1, 0.01, V, spec=spec)
    r = analyze_gains(g, 0.1, 0.1, 0.01, V)
    assert r.heading.time_constant_s == pytest.approx(3.0, rel=0.02)
    # k_psi is the bank (tangent) per rad that removes the error in T: V / (g T).
    assert g.k_psi == pytest.approx(V / (9.80665 * 3.0), rel=0.02)


def _dense_margins(loop: control.StateSpace, h: float) -> tuple[float, float]:
    """Phase margin (deg) and gain margin (dB) from a dense sweep up to the Nyquist frequency."""
    w = np.linspace(1e-4, math.pi / h, 100_001)
    A, B, C = (np.asarray(m, dtype=float) for m in (loop.A, loop.B, loop.C))
    z = np.exp(1j * w * h)
    lhs = z[:, None, None] * np.eye(A.shape[0]) - A  # C (zI - A)^-1 B at every z
    resp = (C @ np.linalg.solve(lhs, np.broadcast_to(B, (w.size, *B.shape))))[:, 0, 0]
    mag = np.abs(resp)
    gain_cross = np.nonzero(np.diff(np.sign(mag - 1.0)))[0]
    pm = min((180.0 + math.degrees(np.angle(resp[i])) for i in gain_cross), default=math.inf)
    # phase crossover: the response crosses the negative real axis (or ends on it at pi/h)
    phase_cross = [i for i in np.nonzero(np.diff(np.sign(resp.imag)))[0] if resp.real[i] < 0.0]
    gms = [1.0 / mag[i] for i in phase_cross]
    if resp.real[-1] < 0.0:
        gms.append(1.0 / mag[-1])
    gm_db = 20.0 * math.log10(min(gms)) if gms else math.inf
    return pm, gm_db


@pytest.mark.parametrize(("tau", "h", "delay"), [(0.1, 0.05, 0), (2.0, 0.01, 0), (1.0, 0.05, 2)])
def test_reported_margins_agree_with_a_dense_frequency_sweep(tau, h, delay):
    g = design_gains(tau, tau, h, V, delay_steps=delay)
    r = analyze_gains(g, tau, tau, h, V, delay_steps=delay)
    for loop in (r.heading, r.flight_path):
        pm, gm_db = _dense_margins(loop.loop, h)
        if math.isinf(pm):
            assert math.isinf(loop.phase_margin_deg)
        else:
            assert loop.phase_margin_deg == pytest.approx(pm, abs=0.2), loop.name
        assert loop.gain_margin_db == pytest.approx(gm_db, abs=0.2), loop.name
        assert math.isfinite(loop.gain_margin_db)  # the Nyquist crossing is counted


def test_step_metrics_match_a_simulation_of_the_closed_loop():
    g = design_gains(1.0, 1.0, 0.05, V)
    r = analyze_gains(g, 1.0, 1.0, 0.05, V)
    T = np.arange(2001) * 0.05
    resp = control.step_response(r.heading.closed_loop, T)
    y = np.squeeze(resp.outputs)
    assert y[-1] == pytest.approx(1.0, abs=1e-6)  # unit DC gain: no steady-state error
    t10 = T[np.argmax(y >= 0.1)]
    t90 = T[np.argmax(y >= 0.9)]
    assert r.heading.rise_time_s == pytest.approx(t90 - t10)
    assert r.heading.rise_time_s > 2.0  # a heading loop of T_psi = 2 s, not a jump


def test_a_fixed_tau_unaware_gain_set_loses_margin_and_overshoots_as_tau_grows():
    fixed = design_gains(0.1, 0.1, 0.05, V)  # tuned once, for a fast actuator
    pms, overshoots = [], []
    for tau in TAUS:
        fixed_rep = analyze_gains(fixed, tau, tau, 0.05, V)
        pms.append(fixed_rep.heading.phase_margin_deg)
        overshoots.append(fixed_rep.heading.overshoot_pct)
        aware = analyze_gains(design_gains(tau, tau, 0.05, V), tau, tau, 0.05, V)
        assert aware.heading.phase_margin_deg >= 45.0
        assert aware.heading.overshoot_pct <= 5.0
        assert aware.flight_path.time_constant_s <= DesignSpec().flight_path_time_constant_s
        if tau >= 1.0:
            # the fixed set leaves the pitch loop as slow as its actuator
            assert fixed_rep.flight_path.time_constant_s >= 0.95 * tau
    assert all(a > b for a, b in itertools.pairwise(pms)), pms
    assert pms[0] - pms[-1] > 25.0
    assert overshoots[0] < 1.0 and overshoots[-1] > 10.0, overshoots


def test_delay_steps_model_a_slower_data_path():
    h = 0.05
    base = design_gains(1.0, 1.0, h, V)
    delayed = design_gains(1.0, 1.0, h, V, delay_steps=3)
    assert base.k_bank_delay == () and len(delayed.k_bank_delay) == 3
    assert any(abs(k) > 1e-3 for k in delayed.k_bank_delay)
    # The same gains see less margin on a plant with the extra delay...
    r0 = analyze_gains(base, 1.0, 1.0, h, V)
    r3 = analyze_gains(base, 1.0, 1.0, h, V, delay_steps=3)
    assert r3.heading.gain_margin_db < r0.heading.gain_margin_db - 6.0
    assert r3.heading.phase_margin_deg < r0.heading.phase_margin_deg
    # ...and the delay-aware design meets the floors on it.
    rd = analyze_gains(delayed, 1.0, 1.0, h, V, delay_steps=3)
    assert rd.meets(DesignSpec())
    assert rd.heading.overshoot_pct <= 5.0


def test_an_unreachable_spec_is_slowed_down_with_a_warning():
    spec = DesignSpec(heading_time_constant_s=0.2, phase_margin_min_deg=60.0)
    with pytest.warns(SpecNotMetWarning, match="heading loop"):
        g = design_gains(2.0, 0.5, 0.05, V, spec=spec, delay_steps=4)
    r = analyze_gains(g, 2.0, 0.5, 0.05, V, delay_steps=4)
    assert r.heading.meets(spec)
    assert r.heading.time_constant_s > 0.2


def test_integral_action_is_designed_when_asked_and_meets_the_floors():
    spec = DesignSpec(heading_integral_time_s=20.0, flight_path_integral_time_s=5.0)
    g = design_gains(0.5, 0.5, 0.05, V, spec=spec)
    assert g.k_psi_int > 0.0 and g.k_gamma_int > 0.0
    r = analyze_gains(g, 0.5, 0.5, 0.05, V)
    assert r.meets(spec)
    assert np.squeeze(
        control.step_response(r.flight_path.closed_loop, np.arange(4000) * 0.05).outputs
    )[-1] == pytest.approx(1.0, abs=1e-4)


def test_report_rows_are_plain_numbers():
    r = GRID[(0.5, 0.5, 0.05)]
    assert isinstance(r, DesignReport)
    rows = r.rows()
    assert [row["loop"] for row in rows] == ["heading", "flight_path"]
    assert all(isinstance(v, float) for row in rows for k, v in row.items() if k != "loop")


def test_to_dict_from_dict_round_trip():
    g = design_gains(
        0.5, 0.3, 0.05, V, delay_steps=1, spec=DesignSpec(flight_path_integral_time_s=8.0)
    )
    d = g.to_dict()
    assert all(
        isinstance(v, float) for k, v in d.items() if k.startswith("k_") and not k.endswith("delay")
    )
    assert isinstance(d["delay_steps"], int)
    assert TrackerGains.from_dict(d) == g


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"k_psi": "fast"}, "k_psi"),
        ({"k_bank": float("nan")}, "k_bank"),
        ({"tau_phi_s": -1.0}, "tau_phi_s"),
        ({"delay_steps": 1.5}, "delay_steps"),
        ({"k_bank_delay": 3.0}, "k_bank_delay"),
        ({"k_gain": 1.0}, "k_gain"),
        ({"design_spec": {"damping_min": 2.0}}, "design_spec"),
        ({"design_spec": {"bandwidth": 2.0}}, "design_spec.bandwidth"),
    ],
)
def test_from_dict_names_the_bad_key(change, key):
    d = design_gains(0.5, 0.5, 0.05, V).to_dict()
    d.update(change)
    with pytest.raises(GainsFormatError) as info:
        TrackerGains.from_dict(d)
    assert info.value.key == key
    assert key in str(info.value)


def test_from_dict_names_a_missing_key():
    d = design_gains(0.5, 0.5, 0.05, V).to_dict()
    del d["k_gamma"]
    with pytest.raises(GainsFormatError, match="k_gamma: missing"):
        TrackerGains.from_dict(d)


@pytest.mark.parametrize(
    ("args", "match"),
    [
        ((0.0, 0.5, 0.05, V), "tau_phi_s"),
        ((0.5, -1.0, 0.05, V), "tau_theta_s"),
        ((0.5, 0.5, 0.0, V), "step_s"),
        ((0.5, 0.5, 0.05, float("inf")), "speed_mps"),
    ],
)
def test_design_rejects_bad_values(args, match):
    with pytest.raises(ValueError, match=match):
        design_gains(*args)


def test_design_rejects_a_bad_delay_and_spec():
    with pytest.raises(ValueError, match="delay_steps"):
        design_gains(0.5, 0.5, 0.05, V, delay_steps=-1)
    with pytest.raises(ValueError, match="damping_min"):
        DesignSpec(damping_min=1.5)
    with pytest.raises(dataclasses.FrozenInstanceError):
        DesignSpec().damping_min = 0.5  # type: ignore[misc]
