"""Tracker law: geometry, limits, feed-forward, anti-windup, and closed loop on a Python plant.

The plant here is the FMU's model (docs/method.md) integrated with RK4 sub-steps
and driven the way the stepped master drives the FMU: read at t_k, command, hold over
[t_k, t_k + h). The same checks on the real FMU are in test_tracker_fmu.py.
"""

from __future__ import annotations

import dataclasses
import itertools
import math

import control
import numpy as np
import pytest

from guidance.design import DesignSpec, G, analyze_gains, design_gains
from guidance.tracker import Tracker, wrap_angle

V = 187.0
DEG = math.pi / 180.0
BANK = 60.0 * DEG
PITCH = 30.0 * DEG
PHI_CLAMP = 85.0 * DEG


def _unit(psi: float, gamma: float) -> np.ndarray:
    return np.array(
        [math.cos(gamma) * math.cos(psi), math.cos(gamma) * math.sin(psi), math.sin(gamma)]
    )


def _fly(
    tracker,
    reference,
    *,
    tau_phi,
    tau_theta,
    h,
    t_end,
    V=V,
    psi0=0.0,
    theta0=0.0,
    delay=0,
    substeps=4,
    pitch_bias=0.0,
):
    """Close the loop; return times and columns psi (unwrapped), theta, phi, phi_com, theta_com.

    ``reference(t)`` returns a direction (3,) or a tuple ``(psi_ref, gamma_ref)``.
    ``delay`` holds each command back that many extra steps; ``pitch_bias`` is a
    constant disturbance on theta' (rad/s), a plant whose trim the model does not know.
    """
    psi, phi, th = psi0, 0.0, theta0
    n = round(t_end / h)
    out = np.empty((n + 1, 5))
    out[0] = (psi, th, phi, 0.0, 0.0)
    queue = [(0.0, 0.0)] * delay
    dt = h / substeps
    for k in range(n):
        ref = reference(k * h)
        vh = V * math.cos(th)
        if isinstance(ref, tuple):
            cmd = tracker.command_angles(ref[0], ref[1], wrap_angle(psi), th, phi, vh)
        else:
            cmd = tracker.command(ref, wrap_angle(psi), th, phi, vh)
        if delay:
            queue.append(cmd)
            cmd = queue.pop(0)
        pc, tc = cmd

        def f(psi_, phi_, th_, pc=pc, tc=tc):
            return (
                G * math.tan(phi_) / (V * math.cos(th_)),
                (pc - phi_) / tau_phi,
                (tc - th_) / tau_theta - pitch_bias,
            )

        for _ in range(substeps):
            a1 = f(psi, phi, th)
            a2 = f(psi + dt / 2 * a1[0], phi + dt / 2 * a1[1], th + dt / 2 * a1[2])
            a3 = f(psi + dt / 2 * a2[0], phi + dt / 2 * a2[1], th + dt / 2 * a2[2])
            a4 = f(psi + dt * a3[0], phi + dt * a3[1], th + dt * a3[2])
            psi += dt / 6 * (a1[0] + 2 * a2[0] + 2 * a3[0] + a4[0])
            phi += dt / 6 * (a1[1] + 2 * a2[1] + 2 * a3[1] + a4[1])
            th += dt / 6 * (a1[2] + 2 * a2[2] + 2 * a3[2] + a4[2])
            phi = max(-PHI_CLAMP, min(PHI_CLAMP, phi))
        out[k + 1] = (psi, th, phi, pc, tc)
    return np.arange(n + 1) * h, out


# -------------------------------------------------------------------------------------
# Geometry and limits


def test_wrap_angle_maps_into_minus_pi_pi():
    for a in np.linspace(-20, 20, 4001):
        w = wrap_angle(float(a))
        assert -math.pi < w <= math.pi
        assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-12)
        assert math.isclose(math.sin(w), math.sin(a), abs_tol=1e-12)
    assert wrap_angle(math.pi) == math.pi
    assert wrap_angle(-math.pi) == math.pi


@pytest.fixture
def gains():
    return design_gains(0.5, 0.5, 0.05, V)


def test_heading_error_wraps_across_180_degrees(gains):
    # 179 deg -> -179 deg is a 2 deg left turn (psi increasing), not 358 deg right.
    across = Tracker(gains, 80 * DEG, PITCH).command_angles(-179 * DEG, 0.0, 179 * DEG, 0.0, 0.0, V)
    near0 = Tracker(gains, 80 * DEG, PITCH).command_angles(1 * DEG, 0.0, -1 * DEG, 0.0, 0.0, V)
    assert across[0] > 0.0
    assert across[0] == pytest.approx(near0[0], rel=1e-9)
    right = Tracker(gains, 80 * DEG, PITCH).command_angles(179 * DEG, 0.0, -179 * DEG, 0.0, 0.0, V)
    assert right[0] == pytest.approx(-near0[0], rel=1e-9)


def test_direction_and_angles_give_the_same_command(gains):
    a, b = Tracker(gains, BANK, PITCH), Tracker(gains, BANK, PITCH)
    rng = np.random.default_rng(1)
    for _ in range(50):
        psi_r, gam_r = rng.uniform(-math.pi, math.pi), rng.uniform(-0.4, 0.4)
        state = (
            rng.uniform(-math.pi, math.pi),
            rng.uniform(-0.3, 0.3),
            rng.uniform(-1, 1),
            rng.uniform(30, 250),
        )
        # any length, ndarray or list
        c1 = a.command(3.0 * _unit(psi_r, gam_r), *state)
        c2 = b.command_angles(psi_r, gam_r, *state)
        assert c1 == pytest.approx(c2, abs=1e-12)
        assert all(type(v) is float for v in c1)


def test_commands_stay_within_the_limits():
    rng = np.random.default_rng(2)
    for tau, d in itertools.product((0.1, 2.0), (0, 2)):
        g = design_gains(
            tau, tau, 0.05, V, delay_steps=d, spec=DesignSpec(flight_path_integral_time_s=3.0)
        )
        tr = Tracker(g, 35 * DEG, 12 * DEG)
        for _ in range(2000):
            phi_c, th_c = tr.command(
                rng.normal(size=3),
                rng.uniform(-4, 4),
                rng.uniform(-1, 1),
                rng.uniform(-1.4, 1.4),
                rng.uniform(1, 250),
            )
            assert abs(phi_c) <= 35 * DEG + 1e-15
            assert abs(th_c) <= 12 * DEG + 1e-15


def test_flight_path_reference_is_limited_and_vertical_direction_keeps_heading(gains):
    tr = Tracker(gains, BANK, PITCH, shape_reference=False)
    phi_c, th_c = tr.command(_unit(0.3, 0.0), 0.3, 0.0, 0.0, V)
    assert phi_c == pytest.approx(0.0, abs=1e-12) and th_c == pytest.approx(0.0, abs=1e-12)
    phi_c, th_c = tr.command(np.array([0.0, 0.0, -1.0]), 0.3, PITCH * -1, 0.0, V)
    assert phi_c == pytest.approx(0.0, abs=1e-12)  # heading reference kept at 0.3
    assert th_c == pytest.approx(-PITCH)


def test_bad_limits_are_rejected(gains):
    with pytest.raises(ValueError, match="bank_limit_rad"):
        Tracker(gains, 0.0, PITCH)
    with pytest.raises(ValueError, match="pitch_limit_rad"):
        Tracker(gains, BANK, math.pi / 2)


def test_reset_forgets_the_history():
    g = design_gains(
        1.0, 1.0, 0.05, V, delay_steps=2, spec=DesignSpec(heading_integral_time_s=30.0)
    )
    tr = Tracker(g, BANK, PITCH)
    first = [tr.command(_unit(0.1 * k, 0.05), 0.0, 0.0, 0.0, V) for k in range(20)]
    tr.reset()
    again = [tr.command(_unit(0.1 * k, 0.05), 0.0, 0.0, 0.0, V) for k in range(20)]
    assert first == again


# -------------------------------------------------------------------------------------
# Feed-forward and scheduling


def test_explicit_turn_rate_feeds_the_coordinated_turn_bank(gains):
    tr = Tracker(gains, BANK, PITCH)
    w = 2.0 * DEG
    phi_ff = math.atan(w * 150.0 / G)
    phi_c, _ = tr.command_angles(0.5, 0.0, 0.5, 0.0, phi_ff, 150.0, psi_ref_rate=w)
    assert phi_c == pytest.approx(phi_ff, rel=1e-12)


def test_heading_gain_is_scheduled_on_horizontal_speed(gains):
    # Same heading error: the bank command scales with V_H, so the turn rate does not.
    slow = Tracker(gains, 80 * DEG, PITCH).command_angles(0.01, 0.0, 0.0, 0.0, 0.0, 60.0)[0]
    fast = Tracker(gains, 80 * DEG, PITCH).command_angles(0.01, 0.0, 0.0, 0.0, 0.0, 180.0)[0]
    assert math.tan(fast) / 180.0 == pytest.approx(math.tan(slow) / 60.0, rel=1e-12)


@pytest.mark.parametrize("tau", [0.5, 2.0])
@pytest.mark.parametrize("guidance_hz", [10.0, 50.0])
def test_rotating_reference_is_tracked_without_lag(tau, guidance_hz):
    """Guidance holds a rotating direction between its updates; feed-forward removes the lag."""
    h, w = 0.02, 3.0 * DEG
    period = round(1.0 / guidance_hz / h) * h
    g = design_gains(tau, tau, h, V)

    def reference(t):  # direction sampled at the guidance rate and held
        t_held = math.floor(t / period + 1e-9) * period
        return _unit(w * t_held, 0.0)

    errors = {}
    for window in (0.25, 0.0):  # 0 s: rate estimation off
        tr = Tracker(g, BANK, PITCH, rate_window_s=window)
        t, out = _fly(tr, reference, tau_phi=tau, tau_theta=tau, h=h, t_end=40.0)
        last = t > 30.0
        errors[window] = np.max(np.abs(out[last, 0] - w * t[last]))
        if window:
            assert out[-1, 2] == pytest.approx(math.atan(w * V / G), abs=0.1 * DEG)
    assert errors[0.25] < 0.05 * DEG
    assert errors[0.0] > 3.0 * DEG  # without feed-forward a type-1 loop lags a ramp


def test_reference_steps_are_not_taken_for_a_rotation(gains):
    tr = Tracker(gains, BANK, PITCH)
    for _ in range(2):  # guidance at 10 Hz (h = 0.05): two equal updates
        tr.command_angles(0.0, 0.0, 0.0, 0.0, 0.0, V)
    tr.command_angles(30 * DEG, 0.0, 0.0, 0.0, 0.0, V)  # a 30 deg jump, 300 deg/s
    # next step: no extrapolation of the jump, so the command is the plain step command
    ref = Tracker(gains, BANK, PITCH)
    ref.command_angles(30 * DEG, 0.0, 0.0, 0.0, 0.0, V)
    assert tr.command_angles(30 * DEG, 0.0, 0.0, 0.0, 0.0, V) == ref.command_angles(
        30 * DEG, 0.0, 0.0, 0.0, 0.0, V
    )


# -------------------------------------------------------------------------------------
# Closed loop on the Python plant


@pytest.mark.parametrize(("tau", "h"), list(itertools.product((0.1, 0.5, 1.0, 2.0), (0.01, 0.05))))
def test_large_heading_and_flight_path_changes_settle_without_overshoot(tau, h):
    g = design_gains(tau, tau, h, V)
    tr = Tracker(g, BANK, PITCH)
    _, out = _fly(
        tr, lambda t: _unit(90 * DEG, 10 * DEG), tau_phi=tau, tau_theta=tau, h=h, t_end=60.0
    )
    psi, theta = out[:, 0], out[:, 1]
    assert psi.max() <= 90 * DEG * 1.05
    assert theta.max() <= 10 * DEG * 1.05
    assert psi[-1] == pytest.approx(90 * DEG, abs=1e-4 * DEG)
    assert theta[-1] == pytest.approx(10 * DEG, abs=1e-4 * DEG)
    assert np.max(np.abs(out[:, 3])) <= BANK + 1e-12  # the bank limit was hit and held


@pytest.mark.parametrize("tau", [0.1, 1.0, 2.0])
def test_small_step_rise_time_matches_the_linear_prediction(tau):
    # The feedback loop alone (the reference model off): what the design's linear model
    # describes; the shaped reference is a block before it (test_reference_model_*).
    h = 0.02
    g = design_gains(tau, tau, h, V)
    rep = analyze_gains(g, tau, tau, h, V)
    tr = Tracker(g, BANK, PITCH, shape_reference=False)
    step = 0.5 * DEG
    t, out = _fly(tr, lambda t: (step, step), tau_phi=tau, tau_theta=tau, h=h, t_end=40.0)
    for col, loop in ((0, rep.heading), (1, rep.flight_path)):
        info = control.step_info(out[:, col] / step, T=t, yfinal=1.0)
        assert info["RiseTime"] == pytest.approx(loop.rise_time_s, rel=0.10), loop.name
        assert info["RiseTime"] == pytest.approx(loop.rise_time_s, abs=1.5 * h), loop.name


def test_delay_aware_gains_keep_the_spec_on_a_delayed_plant():
    tau, h, d = 2.0, 0.05, 4
    aware = design_gains(tau, tau, h, V, delay_steps=d)
    tr = Tracker(aware, BANK, PITCH)
    _, out = _fly(
        tr, lambda t: (20 * DEG, 5 * DEG), tau_phi=tau, tau_theta=tau, h=h, t_end=60.0, delay=d
    )
    assert out[:, 0].max() <= 20 * DEG * 1.05
    assert out[-1, 0] == pytest.approx(20 * DEG, abs=1e-3 * DEG)
    assert out[:, 1].max() <= 5 * DEG * 1.05


def test_integral_action_removes_a_trim_error_and_does_not_wind_up():
    tau, h = 0.5, 0.05
    bias = 0.02  # rad/s on theta': the plant settles 0.01 rad (0.57 deg) low without integral
    plain = design_gains(tau, tau, h, V)
    integ = design_gains(tau, tau, h, V, spec=DesignSpec(flight_path_integral_time_s=2.0))
    ref = lambda t: (0.0, 5 * DEG)  # noqa: E731
    _, out_p = _fly(
        Tracker(plain, BANK, PITCH, shape_reference=False),
        ref,
        tau_phi=tau,
        tau_theta=tau,
        h=h,
        t_end=60.0,
        pitch_bias=bias,
    )
    _, out_i = _fly(
        Tracker(integ, BANK, PITCH, shape_reference=False),
        ref,
        tau_phi=tau,
        tau_theta=tau,
        h=h,
        t_end=60.0,
        pitch_bias=bias,
    )
    assert abs(out_p[-1, 1] - 5 * DEG) > 0.2 * DEG
    assert out_i[-1, 1] == pytest.approx(5 * DEG, abs=0.01 * DEG)
    # A 21 deg climb against a pitch limit of 12 deg: the command sits on the limit for
    # seconds; with conditional integration it leaves the limit without overshoot.
    slow = design_gains(tau, 2.0, h, V, spec=DesignSpec(flight_path_integral_time_s=2.0))
    tight = Tracker(slow, BANK, 12 * DEG, shape_reference=False)
    _, out_w = _fly(
        tight,
        lambda t: (0.0, 10.0 * DEG),
        tau_phi=tau,
        tau_theta=2.0,
        h=h,
        t_end=80.0,
        pitch_bias=bias / 4,  # the same 0.01 rad trim error with tau_theta = 2 s
        theta0=-11 * DEG,
    )
    assert np.sum(out_w[:, 4] >= 12 * DEG - 1e-12) * h > 1.0  # > 1 s on the limit
    assert out_w[:, 1].max() <= 10.0 * DEG + 0.05 * (21.0 * DEG)
    assert out_w[-1, 1] == pytest.approx(10.0 * DEG, abs=0.01 * DEG)


def test_fixed_gains_overshoot_a_slow_actuator_where_designed_ones_do_not():
    h, tau = 0.05, 2.0
    fixed = design_gains(0.1, 0.1, h, V)
    aware = design_gains(tau, tau, h, V)
    overshoot = {}
    for name, g in (("fixed", fixed), ("aware", aware)):
        _, out = _fly(
            Tracker(g, BANK, PITCH),
            lambda t: (2 * DEG, 0.0),
            tau_phi=tau,
            tau_theta=tau,
            h=h,
            t_end=60.0,
        )
        overshoot[name] = (out[:, 0].max() / (2 * DEG) - 1.0) * 100.0
    assert overshoot["fixed"] > 10.0
    assert overshoot["aware"] <= 5.0


def test_gains_are_frozen(gains):
    with pytest.raises(dataclasses.FrozenInstanceError):
        gains.k_psi = 1.0  # type: ignore[misc]


# -------------------------------------------------------------------------------------
# The reference model (the shaped path from guidance to the loops)


def test_a_reference_step_is_the_feedback_step_with_no_feed_forward_pulse(gains):
    """A 10 deg heading step: the rate estimate sets no feed-forward for a step, so the
    response is the designed feedback loop's (the same as with the estimate off)."""
    h = gains.step_s
    kw = dict(tau_phi=gains.tau_phi_s, tau_theta=gains.tau_theta_s, h=h, t_end=30.0)
    tr = Tracker(gains, BANK, PITCH)
    _, out = _fly(tr, lambda t: _unit(10 * DEG if t >= 1.0 else 0.0, 0.0), **kw)
    raw = Tracker(gains, BANK, PITCH, shape_reference=False)
    _, out_raw = _fly(raw, lambda t: _unit(10 * DEG if t >= 1.0 else 0.0, 0.0), **kw)
    np.testing.assert_array_equal(out, out_raw)
    assert out[:, 0].max() <= 10 * DEG * 1.05


def test_reference_model_turns_a_one_update_wobble_into_a_small_command(gains):
    """Guidance re-plans a direction 0.08 deg off for one 0.1 s update and back."""
    h = gains.step_s
    tr = Tracker(gains, BANK, PITCH)
    peak = 0.0
    for k in range(400):
        ref = 0.3 + (0.08 * DEG if 1.0 <= k * h < 1.1 else 0.0)
        phi_c, _ = tr.command_angles(ref, 0.0, 0.3, 0.0, 0.0, V)
        peak = max(peak, abs(phi_c))
    assert peak < 1.0 * DEG  # the feedback's answer to 0.08 deg; no feed-forward pulse


# --------------------------------------------------------------------------- state (issue 16)


def _commands(tracker, k0: int, n: int) -> list[tuple[float, float]]:
    """Commands for a rotating direction seen from a drifting state, steps k0 .. k0 + n."""
    out = []
    for k in range(k0, k0 + n):
        d = _unit(0.02 * (k // 5), 0.1 * math.sin(0.01 * (k // 5)))
        out.append(tracker.command(d, 0.01 * k, 0.0005 * k, 0.001 * k, V))
    return out


@pytest.mark.parametrize("delay", [0, 2])
def test_snapshot_restore_and_copy_repeat_the_commands_bit_for_bit(delay):
    spec = DesignSpec(heading_integral_time_s=30.0)  # every kind of state: integrators too
    gains = design_gains(0.5, 0.5, 0.02, V, delay_steps=delay, spec=spec)
    tr = Tracker(gains, BANK, PITCH)
    _commands(tr, 0, 37)
    state = tr.snapshot()
    twin = tr.copy()
    first = _commands(tr, 37, 80)
    assert _commands(twin, 37, 80) == first  # a copy carries the whole state
    tr.restore(state)
    assert _commands(tr, 37, 80) == first  # so does a snapshot, into the same tracker
    other = Tracker(gains, BANK, PITCH)
    other.restore(state)
    assert _commands(other, 37, 80) == first  # or into another with the same gains


def test_switching_the_rate_estimate_off_and_on():
    gains = design_gains(0.5, 0.5, 0.02, V)
    shaped, raw = Tracker(gains, BANK, PITCH), Tracker(gains, BANK, PITCH, shape_reference=False)
    tr = Tracker(gains, BANK, PITCH)
    tr.shape_reference = False
    assert not tr.shape_reference
    assert _commands(tr, 0, 20) == _commands(raw, 0, 20)  # raw: the loops alone
    tr.shape_reference = True  # on again: the reference history restarts
    fresh = Tracker(gains, BANK, PITCH)
    assert _commands(tr, 20, 30) == _commands(fresh, 20, 30)
    assert _commands(shaped, 0, 20) != _commands(raw, 0, 20)
