"""Named python-control loop models: parts, margins against the report, the tracker itself."""

from __future__ import annotations

import functools
import math

import control
import numpy as np
import pytest

from guidance.design import DesignSpec, G, analyze_gains, design_gains, loops
from guidance.tracker import Tracker, reference_time_constants
from guidance.tracker_loops import (
    FLIGHT_PATH_SIGNALS,
    HEADING_SIGNALS,
    TrackerLoop,
    TrackerLoops,
    passthrough_reference,
    tracker_reference,
)

V = 187.0  # m/s, the paper scenario's speed
H = 0.01  # s
TAUS = (0.2, 0.5, 2.0)
EPSW = 1e-6 / H  # below the crossovers, above the heading loop's pole at z = 1
INTEGRAL = DesignSpec(heading_integral_time_s=20.0, flight_path_integral_time_s=5.0)


@functools.cache
def _designed(tau: float, delay_steps: int = 0, spec: DesignSpec | None = None):
    g = design_gains(tau, tau, H, V, delay_steps=delay_steps, spec=spec)
    report = analyze_gains(g, tau, tau, H, V, delay_steps=delay_steps)
    return g, report


@pytest.mark.parametrize("tau", TAUS)
def test_parts_are_named_discrete_python_control_systems(tau):
    g, _ = _designed(tau)
    lp = loops(g)
    assert isinstance(lp, TrackerLoops)
    assert (lp.tau_phi_s, lp.tau_theta_s, lp.step_s, lp.speed_mps, lp.delay_steps) == (
        tau,
        tau,
        H,
        V,
        0,
    )
    for loop in lp:
        assert isinstance(loop, TrackerLoop)
        for part in (loop.plant, loop.controller, loop.reference, loop.open_loop, loop.closed_loop):
            assert isinstance(part, control.InputOutputSystem)
            assert isinstance(part, control.StateSpace)
            assert part.dt == H
        for part in (loop.open_loop, loop.closed_loop):
            assert isinstance(part, control.LinearICSystem)  # from control.interconnect

    hd, fp = lp.heading, lp.flight_path
    assert hd.plant.input_labels == ["w_com"]
    assert hd.plant.output_labels == ["psi", "w"]
    assert hd.plant.state_labels == ["psi", "w"]
    assert hd.controller.input_labels == ["psi_r", "psi_r_rate", "psi", "w"]
    assert hd.controller.output_labels == ["w_com"]
    assert hd.reference.input_labels == ["psi_ref"]
    assert hd.reference.output_labels == ["psi_r", "psi_r_rate"]
    assert hd.reference.state_labels == ["psi_ref_w", "psi_ref_prev"]
    assert hd.open_loop.input_labels == ["w_com"]
    assert hd.open_loop.output_labels == ["w_com_fb"]
    assert hd.open_loop.state_labels == ["heading_plant_psi", "heading_plant_w"]
    assert hd.closed_loop.input_labels == ["psi_ref"]
    assert hd.closed_loop.output_labels == ["psi"]
    assert set(hd.closed_loop.state_labels) == {
        "heading_reference_psi_ref_w",
        "heading_reference_psi_ref_prev",
        "heading_plant_psi",
        "heading_plant_w",
    }

    assert fp.plant.input_labels == ["theta_com"]
    assert fp.plant.output_labels == fp.plant.state_labels == ["theta"]
    assert fp.controller.input_labels == ["gamma_r", "gamma_r_rate", "theta"]
    assert fp.controller.output_labels == ["theta_com"]
    assert fp.open_loop.input_labels == ["theta_com"]
    assert fp.open_loop.output_labels == ["theta_com_fb"]
    assert fp.closed_loop.input_labels == ["gamma_ref"]
    assert fp.closed_loop.output_labels == ["theta"]


def test_memory_delay_and_integrators_are_named_states():
    g, _ = _designed(0.5, delay_steps=2, spec=INTEGRAL)
    lp = loops(g)
    assert lp.heading.controller.state_labels == ["z_psi", "p_1", "p_2"]
    assert lp.flight_path.controller.state_labels == ["z_gamma", "q_1", "q_2"]
    assert lp.heading.plant.state_labels == ["psi", "w"]  # the delay is the stored commands
    # analysed with a longer data path than designed for: more stored commands
    assert loops(g, delay_steps=3).heading.controller.state_labels == [
        "z_psi",
        "p_1",
        "p_2",
        "p_3",
    ]


@pytest.mark.parametrize("tau", TAUS)
def test_python_control_margins_meet_the_floors_and_agree_with_the_report(tau):
    g, report = _designed(tau)
    lp = loops(g)
    for loop, rep in zip(lp, (report.heading, report.flight_path), strict=True):
        gm, pm, sm, wpc, wgc, _ = control.stability_margins(
            loop.open_loop, method="poly", epsw=EPSW
        )
        assert pm >= 45.0, loop.name
        assert 20.0 * math.log10(gm) >= 6.0, loop.name
        if math.isinf(rep.phase_margin_deg):
            assert math.isinf(pm), loop.name
        else:
            assert pm == pytest.approx(rep.phase_margin_deg, abs=1.0), loop.name
            assert wgc == pytest.approx(rep.gain_crossover_rad_s, rel=1e-3), loop.name
        assert sm == pytest.approx(rep.stability_margin, abs=1e-3), loop.name
        # Undelayed, the only phase crossover is the Nyquist frequency, z = -1: the report
        # counts it, python-control searches 0 <= angle(z) < pi and reports none.
        assert rep.gain_margin_at_nyquist, loop.name
        assert rep.phase_crossover_rad_s == pytest.approx(math.pi / H, rel=1e-12)
        assert math.isinf(gm) and math.isnan(wpc), loop.name
        at_nyquist = complex(np.squeeze(loop.open_loop(-1.0)))  # python-control's L(z = -1)
        assert at_nyquist.real < 0.0 and abs(at_nyquist.imag) < 1e-12
        assert rep.gain_margin_db == pytest.approx(-20.0 * math.log10(-at_nyquist.real), abs=1.0)
        # ... and it is a margin: the loop gain times it puts a closed-loop pole at z = -1
        poles = control.feedback(rep.gain_margin * loop.open_loop).poles()
        assert np.min(np.abs(poles + 1.0)) < 1e-9, loop.name
        assert 20.0 * math.log10(rep.gain_margin) >= 6.0
        # the loops' own margins are the report's
        own = loop.margins()
        assert own.gain_margin_db == pytest.approx(rep.gain_margin_db, abs=1e-9)
        assert own.gain_margin_at_nyquist
        if math.isfinite(rep.phase_margin_deg):
            assert own.phase_margin_deg == pytest.approx(rep.phase_margin_deg, abs=1e-9)


@pytest.mark.parametrize("tau", TAUS)
def test_python_control_gain_margin_agrees_below_the_nyquist_frequency(tau):
    """With a delay step the phase crosses -180 deg below pi / h, where both count it."""
    g, report = _designed(tau, delay_steps=1)
    for loop, rep in zip(loops(g), (report.heading, report.flight_path), strict=True):
        gm, pm, _, wpc, _, _ = control.stability_margins(loop.open_loop, method="poly", epsw=EPSW)
        assert not rep.gain_margin_at_nyquist
        assert 20.0 * math.log10(gm) == pytest.approx(rep.gain_margin_db, abs=1.0), loop.name
        assert wpc == pytest.approx(rep.phase_crossover_rad_s, rel=1e-3), loop.name
        if math.isfinite(rep.phase_margin_deg):
            assert pm == pytest.approx(rep.phase_margin_deg, abs=1.0), loop.name
        assert 20.0 * math.log10(gm) >= 6.0 and pm >= 45.0


@pytest.mark.parametrize("delay", [0, 2])
@pytest.mark.parametrize("tau", TAUS)
def test_open_loop_is_the_reports_loop_and_closes_to_its_poles(tau, delay):
    g, report = _designed(tau, delay_steps=delay)
    lp = loops(g)
    z = np.exp(1j * np.linspace(1e-3, math.pi / H, 200) * H)
    for loop, rep in zip(lp, (report.heading, report.flight_path), strict=True):
        ours, theirs = np.squeeze(loop.open_loop(z)), np.squeeze(rep.loop(z))
        assert np.max(np.abs(ours - theirs) / np.abs(theirs)) < 1e-9, loop.name
        assert loop.open_loop.nstates == rep.loop.nstates  # minimal: no duplicate delay chain
        closed = np.sort_complex(control.feedback(loop.open_loop).poles())  # negative feedback
        assert closed == pytest.approx(np.sort_complex(np.array(rep.poles)), abs=1e-6)


@pytest.mark.parametrize("rate_estimate", [True, False])
@pytest.mark.parametrize(
    ("tau", "delay", "spec"),
    [(0.2, 0, None), (0.5, 0, None), (2.0, 0, None), (0.5, 2, None), (0.5, 1, INTEGRAL)],
)
def test_closed_loop_follows_the_reference_without_steady_error(tau, delay, spec, rate_estimate):
    g, _ = _designed(tau, delay_steps=delay, spec=spec)
    for loop in loops(g, rate_estimate=rate_estimate):
        poles = loop.closed_loop.poles()
        assert np.all(np.abs(poles) < 1.0), loop.name
        assert float(np.squeeze(loop.closed_loop.dcgain())) == pytest.approx(1.0, abs=1e-9)
        slowest = -1.0 / max(np.log(np.abs(p)) / H for p in poles if abs(p) > 1e-6)
        T = np.arange(math.ceil(12.0 * slowest / H)) * H
        y = np.squeeze(control.step_response(loop.closed_loop, T).outputs)
        assert y[-1] == pytest.approx(1.0, abs=2e-3), loop.name


def test_with_a_pass_through_reference_the_closed_loop_is_the_reports():
    """The report's step metrics are the feedback loop's: the reference model off."""
    for delay, spec in ((0, None), (2, None), (1, INTEGRAL)):
        g, report = _designed(0.5, delay_steps=delay, spec=spec)
        T = np.arange(3000) * H
        reports = (report.heading, report.flight_path)
        for loop, rep in zip(loops(g, rate_estimate=False), reports, strict=True):
            sig = HEADING_SIGNALS if loop.name == "heading" else FLIGHT_PATH_SIGNALS
            loop = loop.with_reference(passthrough_reference(sig, H))
            ours = np.squeeze(control.step_response(loop.closed_loop, T).outputs)
            theirs = np.squeeze(control.step_response(rep.closed_loop, T).outputs)
            assert np.max(np.abs(ours - theirs)) < 1e-9, (loop.name, delay)


def _run_tracker(g, lp: TrackerLoops, psi_ref, gamma_ref, *, rate_window_s):
    """The real `Tracker` on the sampled linear plant, in w = tan(phi); (psi, theta)."""
    tracker = Tracker(g, bank_limit_rad=0.6, pitch_limit_rad=0.4, rate_window_s=rate_window_s)
    hp, fp = lp.heading.plant, lp.flight_path.plant
    x_h, x_f = np.zeros(2), np.zeros(1)
    path_h, path_f = [0.0] * lp.delay_steps, [0.0] * lp.delay_steps  # the master's data path
    psi, theta = [], []
    for r_psi, r_gam in zip(psi_ref, gamma_ref, strict=True):
        psi.append(x_h[0])
        theta.append(x_f[0])
        phi_com, theta_com = tracker.command_angles(
            r_psi, r_gam, x_h[0], x_f[0], math.atan(x_h[1]), lp.speed_mps
        )
        u, v = math.tan(phi_com), theta_com
        if lp.delay_steps:
            path_h.insert(0, u)
            path_f.insert(0, v)
            u, v = path_h.pop(), path_f.pop()
        x_h = hp.A @ x_h + hp.B[:, 0] * u
        x_f = fp.A @ x_f + fp.B[:, 0] * v
    return np.array(psi), np.array(theta)


@pytest.mark.parametrize(("delay", "spec"), [(0, None), (2, None), (1, INTEGRAL)])
@pytest.mark.parametrize("rate_estimate", [True, False])
@pytest.mark.parametrize("shape", ["step", "ramp"])
def test_closed_loop_is_what_the_tracker_does(delay, spec, rate_estimate, shape):
    """Small references, updated every step, through the tracker's reference model: a
    step is a step for the tracker (its first change after a pause sets no rate), so
    it is the model without the rate estimate, exactly; a ramp with the rate estimate
    (rate_window_s > 0) is the model with it once the tracker has seen two changes the
    same way (compared after the start transient), without it (rate_window_s = 0) exactly."""
    g, _ = _designed(0.5, delay_steps=delay, spec=spec)
    lp = loops(g, rate_estimate=rate_estimate and shape == "ramp")
    n = 800 if shape == "step" or not rate_estimate else 4000
    k = np.arange(n)
    if shape == "step":  # below h g tan(bank_limit) / V_H: taken as a rotation
        psi_ref = np.where(k >= 1, 1e-4, 0.0)
        gamma_ref = np.where(k >= 1, -1e-4, 0.0)
    else:  # a 0.01 rad/s turn and climb, changing from the first step on (a first
        # change after a hold longer than rate_window_s would be taken as a step)
        psi_ref = 0.01 * H * k
        gamma_ref = 0.002 * H * k  # below the pitch limit over the longest run
    psi, theta = _run_tracker(
        g, lp, psi_ref, gamma_ref, rate_window_s=0.25 if rate_estimate else 0.0
    )
    T = k * H
    lin_psi = np.squeeze(control.forced_response(lp.heading.closed_loop, T, psi_ref).outputs)
    lin_theta = np.squeeze(
        control.forced_response(lp.flight_path.closed_loop, T, gamma_ref).outputs
    )
    scale = np.max(np.abs(psi_ref))
    if shape == "ramp" and rate_estimate:  # after the start transient (30 s)
        late = T >= 30.0
        assert np.max(np.abs(lin_psi - psi)[late]) < 1e-5 * scale
        assert np.max(np.abs(lin_theta - theta)[late]) < 1e-5 * scale
        return
    assert np.max(np.abs(lin_psi - psi)) < 1e-9 * scale
    assert np.max(np.abs(lin_theta - theta)) < 1e-9 * scale


def _ramp_lag_s(sys: control.StateSpace) -> float:
    """Steady lag of the output behind a unit-rate ramp, s: ``-h T'(1) = h C (I - A)^-2 B``."""
    A, B, C = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C))
    eye = np.eye(A.shape[0])
    return float(sys.dt * (C @ np.linalg.solve(eye - A, np.linalg.solve(eye - A, B)))[0, 0])


@pytest.mark.parametrize("tau", TAUS)
def test_rate_feed_forward_removes_the_ramp_lag(tau):
    g, _ = _designed(tau)
    with_rate, without = loops(g), loops(g, rate_estimate=False)
    # heading: w_ff = psi_r_rate V_H / g is the steady turn, so no lag at all
    assert abs(_ramp_lag_s(with_rate.heading.closed_loop)) < 1e-6
    # flight path: tau_theta gamma_r_rate leads the lag; half a step of hold is left
    assert 0.0 < _ramp_lag_s(with_rate.flight_path.closed_loop) < 0.6 * H
    # without a rate: a type-1 heading loop and a unit-DC-gain flight-path loop lag
    assert _ramp_lag_s(without.heading.closed_loop) > 1.5
    assert _ramp_lag_s(without.flight_path.closed_loop) > 0.3 * tau


def test_feed_forward_uses_the_speed_of_the_plant():
    g = design_gains(0.5, 0.5, H, V)
    c = loops(g, speed_mps=120.0).heading.controller
    # psi_r_rate -> w_com: (V_H / g) (1 + k_bank) with no stored commands
    assert c.D[0, 1] == pytest.approx(120.0 / G * (1.0 + g.k_bank))
    # heading-error gain scheduled with V_H / speed_mps, as the tracker does
    assert c.D[0, 0] == pytest.approx(g.k_psi * 120.0 / V)


def test_a_reference_shaper_can_replace_the_reference_block():
    g = design_gains(0.5, 0.5, H, V)
    hd = loops(g).heading
    a = math.exp(-H / 1.5)  # first-order shaper, 1.5 s: psi_r and its exact rate
    shaper = control.ss(
        [[a]],
        [[1.0 - a]],
        [[1.0], [-(1.0 - a) / H]],
        [[0.0], [(1.0 - a) / H]],
        H,
        inputs=["psi_ref"],
        outputs=["psi_r", "psi_r_rate"],
        states=["psi_s"],
        name="shaper",
    )
    shaped = hd.with_reference(shaper)
    assert shaped.open_loop is hd.open_loop and shaped.reference is shaper
    assert "shaper_psi_s" in shaped.closed_loop.state_labels
    assert float(np.squeeze(shaped.closed_loop.dcgain())) == pytest.approx(1.0, abs=1e-9)
    T = np.arange(4000) * H
    y = np.squeeze(control.step_response(shaped.closed_loop, T).outputs)
    assert y[-1] == pytest.approx(1.0, abs=1e-3)
    # the shaper lags the command: slower than the raw loop at 1 s
    y_raw = np.squeeze(control.step_response(hd.closed_loop, T).outputs)
    assert y[100] < y_raw[100]


def test_tracker_reference_is_the_trackers_reference_path():
    """The linear block: the reference as it is, and the low-passed rate of a ramp (the
    feed-forward) that converges to the ramp's rate; a pass-through without it.
    `test_closed_loop_is_what_the_tracker_does` checks it against the real Tracker."""
    g = design_gains(0.5, 0.5, H, V)
    t_w = reference_time_constants(g)[0]
    steps = np.arange(3000)
    ramp = tracker_reference(HEADING_SIGNALS, H, time_constant_s=t_w, rate_estimate=True)
    out = control.forced_response(ramp, steps * H, H * steps).outputs
    assert out[0] == pytest.approx(H * steps)  # the reference as it is
    assert out[1][-1] == pytest.approx(1.0, abs=1e-6)  # its rate, the feed-forward
    assert out[1][100] == pytest.approx(1.0 - math.exp(-100 * H / t_w), abs=2e-2)
    plain = passthrough_reference(FLIGHT_PATH_SIGNALS, H)
    assert plain.nstates == 0 and plain.output_labels == ["gamma_r", "gamma_r_rate"]
    assert np.squeeze(plain.D) == pytest.approx([1.0, 0.0])


def test_bad_parts_are_rejected():
    g = design_gains(0.5, 0.5, H, V)
    hd = loops(g).heading
    wrong_names = passthrough_reference(FLIGHT_PATH_SIGNALS, H)
    with pytest.raises(ValueError, match="reference inputs"):
        hd.with_reference(wrong_names)
    with pytest.raises(ValueError, match="dt"):
        hd.with_reference(passthrough_reference(HEADING_SIGNALS, 2 * H))
    with pytest.raises(ValueError, match=r"must be a control\.StateSpace"):
        hd.with_reference(control.tf([1], [1, 0], H))
    with pytest.raises(ValueError, match="tau_phi_s"):
        loops(g, tau_phi_s=0.0)
    with pytest.raises(ValueError, match="delay_steps"):
        loops(g, delay_steps=-1)
