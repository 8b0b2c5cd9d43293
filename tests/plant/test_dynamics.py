"""The plant's physics and stepping against closed-form answers (plant/uav/readme.md)."""

from __future__ import annotations

import math

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

G = 9.80665
V0 = math.sqrt(70**2 + 130**2 + 115**2)
TARGET_FIELDS = ("x", "y", "z", "vx", "vy", "vz")
OWN = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")


def test_initial_outputs_are_the_papers_start(version, make_plant):
    plant = make_plant(version)
    x, y, z, vx, vy, vz, psi, theta, phi, vh = plant.get(
        ["x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"]
    )
    np.testing.assert_allclose([x, y, z], [10000, 20000, 7000], rtol=0, atol=0)
    np.testing.assert_allclose([vx, vy, vz], [-70, -130, -115], rtol=1e-14)
    np.testing.assert_allclose(vh, math.hypot(70, 130), rtol=1e-14)
    np.testing.assert_allclose([psi, theta, phi], [math.atan2(-130, -70), math.asin(-115 / V0), 0])


def test_straight_flight_is_linear(version, make_plant):
    theta = -0.3
    plant = make_plant(version, {"theta0": theta, "phi0": 0.0}, {"theta_com": theta})
    t, out = plant.run(0.05, 2000, ["x", "y", "z", "psi", "vx", "vy", "vz"])
    psi0 = math.atan2(-130, -70)
    v = V0 * np.array(
        [math.cos(theta) * math.cos(psi0), math.cos(theta) * math.sin(psi0), math.sin(theta)]
    )
    expected = np.array([10000, 20000, 7000]) + np.outer(t, v)
    # 100 s of flight, 2e4 additions: only rounding (about 1e-12 of 2e4 m per addition)
    np.testing.assert_allclose(out[:, :3], expected, rtol=0, atol=1e-8)
    np.testing.assert_allclose(out[:, 3], psi0, rtol=0, atol=0)
    np.testing.assert_allclose(out[:, 4:], np.broadcast_to(v, (len(t), 3)), rtol=1e-14)


@pytest.mark.parametrize(("phi", "theta"), [(0.5, 0.0), (-0.9, 0.2), (1.2, -0.4)])
def test_steady_turn_rate_is_g_tan_phi_over_v_cos_theta(version, make_plant, phi, theta):
    params = {"phi0": phi, "theta0": theta, "psi0": 0.3, "V": 150.0}
    plant = make_plant(version, params, {"phi_com": phi, "theta_com": theta})
    t, out = plant.run(0.1, 600, ["psi", "x", "y", "vx", "vy", "V_H"])
    rate = G * math.tan(phi) / (150.0 * math.cos(theta))
    psi = np.unwrap(out[:, 0])
    np.testing.assert_allclose(np.diff(psi) / 0.1, rate, rtol=1e-9)
    np.testing.assert_allclose(psi, 0.3 + rate * t, rtol=0, atol=1e-9)
    # the horizontal path is a circle of radius V_H / rate
    vh = 150.0 * math.cos(theta)
    radius = vh / rate
    x = 10000 + radius * (np.sin(0.3 + rate * t) - math.sin(0.3))
    y = 20000 - radius * (np.cos(0.3 + rate * t) - math.cos(0.3))
    np.testing.assert_allclose(out[:, 1], x, rtol=0, atol=1e-6)
    np.testing.assert_allclose(out[:, 2], y, rtol=0, atol=1e-6)
    np.testing.assert_allclose(np.arctan2(out[:, 4], out[:, 3]), out[:, 0], rtol=0, atol=1e-12)
    np.testing.assert_allclose(out[:, 5], vh, rtol=1e-14)


def test_heading_output_is_wrapped(version, make_plant):
    plant = make_plant(version, {"phi0": 1.2, "psi0": 3.0}, {"phi_com": 1.2})
    _, out = plant.run(0.5, 400, ["psi"])
    psi = out[:, 0]
    assert np.all((psi > -math.pi) & (psi <= math.pi))
    assert np.ptp(np.unwrap(psi)) > 6 * math.pi  # it really went round several times


def test_bank_and_pitch_follow_first_order_lags(version, make_plant):
    params = {"phi0": 0.0, "theta0": 0.1, "tau_phi": 0.4, "tau_theta": 1.3}
    plant = make_plant(version, params, {"phi_com": 0.6, "theta_com": -0.2})
    t, out = plant.run(0.01, 600, ["phi", "theta"])
    # RK4 error of the lag response at max_substep/tau = 0.025: about 1e-9 of the step
    np.testing.assert_allclose(out[:, 0], 0.6 * (1 - np.exp(-t / 0.4)), rtol=0, atol=1e-9)
    np.testing.assert_allclose(out[:, 1], 0.1 - 0.3 * (1 - np.exp(-t / 1.3)), rtol=0, atol=1e-9)


def test_commanded_bank_is_clamped(version, make_plant):
    plant = make_plant(version, {"phi_clamp": 0.5, "phi0": -0.5}, {"phi_com": 3.0})
    t, out = plant.run(0.05, 100, ["phi"])
    np.testing.assert_allclose(out[:, 0], -0.5 + 1.0 * (1 - np.exp(-t / 0.5)), atol=1e-9)
    plant.set(phi_com=-100.0)
    _, out = plant.run(0.05, 200, ["phi"])
    np.testing.assert_allclose(out[-1, 0], -0.5, atol=1e-8)
    assert np.all(np.abs(out[:, 0]) <= 0.5)


def test_default_clamp_is_85_degrees(version, make_plant):
    plant = make_plant(version, inputs={"phi_com": math.pi / 2})
    _, out = plant.run(0.5, 40, ["phi"])
    np.testing.assert_allclose(out[-1, 0], math.radians(85), rtol=1e-12)


def _target_params():
    return {
        "target1_active": True,
        "target1_x0": 0.0,
        "target1_y0": 0.0,
        "target1_z0": 0.0,
        "target1_vx0": 30.0,
        "target1_vy0": 70.0,
        "target1_vz0": -50.0,
        "target1_a": 2000.0,
        "target1_b": 1500.0,
        "target1_c": 1000.0,
        "target7_active": True,
        "target7_x0": -1234.5,
        "target7_y0": 0.1,
        "target7_z0": 3e4,
        "target7_vx0": 0.3,
        "target16_active": True,
        "target16_y0": 1500.0,
        "target16_z0": -6000.0,
        # slot 9 is inactive but has motion: it still reports p0 + v t
        "target9_x0": 5.0,
        "target9_vz0": -2.5,
    }


def _expected_targets(params, k, t):
    def p(field):
        return params.get(f"target{k}_{field}", 0.0)

    pos = [p(f"{c}0") + p(f"v{c}0") * t for c in "xyz"]
    vel = [np.full_like(t, p(f"v{c}0")) for c in "xyz"]
    return np.column_stack(pos + vel)


def test_targets_move_exactly_from_time(version, make_plant):
    params = _target_params()
    plant = make_plant(version, params, {"phi_com": 0.4})
    names = [f"target{k}_{f}" for k in (1, 7, 9, 16, 3) for f in TARGET_FIELDS]
    times, outs = [], []
    for h in [0.1] * 30 + [0.037, 1.3, 0.001] * 10:  # the master may vary the step
        plant.do_step(plant.time, h)
        times.append(plant.fmu_time())
        outs.append(plant.get(names))
    t = np.array(times)
    out = np.array(outs).reshape(len(t), 5, 6)
    for i, k in enumerate((1, 7, 9, 16, 3)):
        # same IEEE operations as the C code (no fused multiply-add): equal to the bit
        np.testing.assert_allclose(out[:, i], _expected_targets(params, k, t), rtol=0, atol=0)
    np.testing.assert_allclose(out[-1, 0, :3], np.array([30, 70, -50]) * t[-1], rtol=1e-15)


def test_time_is_the_masters_point_plus_step(version, make_plant):
    plant = make_plant(version, start_time=2.5)
    t0, h = 2.5, 0.1
    for k in range(50):
        ccp = t0 + k * h  # the master's grid; a few ulps from the previous ccp + h
        plant.do_step(ccp, h)
        assert plant.fmu_time() == ccp + h  # exactly: no running sum in the FMU


def test_step_from_the_wrong_time_is_rejected(version, make_plant):
    plant = make_plant(version)
    plant.do_step(0.0, 0.1)
    with pytest.raises(FMICallException):
        plant.do_step(0.2, 0.1)
    assert "currentCommunicationPoint = 0.20000000000000001 s" in plant.messages[-1]
    with pytest.raises(FMICallException):
        plant.do_step(0.1, 0.0)
    assert "communicationStepSize = 0 s" in plant.messages[-1]
    plant.do_step(0.1, 0.1)  # the rejected calls changed nothing
    np.testing.assert_allclose(plant.fmu_time(), 0.2, rtol=1e-15)


def test_step_size_independence_for_constant_inputs(version, make_plant):
    params = {"phi0": 0.0, "theta0": 0.0, "tau_phi": 0.5, "tau_theta": 0.3}
    inputs = {"phi_com": 0.5, "theta_com": 0.2}
    names = ["x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"]
    _, fine = make_plant(version, params, inputs).run(0.001, 20000, names)
    _, mid = make_plant(version, params, inputs).run(0.01, 2000, names)
    _, coarse = make_plant(version, params, inputs).run(0.1, 200, names)
    # the same 10 ms sub-steps, whether one per doStep or ten: identical to the bit
    np.testing.assert_allclose(mid[::10], coarse, rtol=0, atol=0)
    # 1 ms against 10 ms sub-steps over 20 s: rounding-level differences (measured ~1e-8 m)
    np.testing.assert_allclose(fine[::100, :3], coarse[:, :3], rtol=0, atol=1e-6)
    np.testing.assert_allclose(fine[::100, 3:6], coarse[:, 3:6], rtol=0, atol=1e-6)
    np.testing.assert_allclose(fine[::100, 6:9], coarse[:, 6:9], rtol=0, atol=1e-9)


def test_variable_steps_match_fixed_steps(version, make_plant):
    """Irregular steps on the 10 ms grid give the fixed-step trajectory (rounding only)."""
    params = {"phi0": 0.2, "theta0": -0.1}
    inputs = {"phi_com": -0.7, "theta_com": 0.15}
    names = ["x", "y", "z", "psi", "phi", "theta"]
    _, ref = make_plant(version, params, inputs).run(0.01, 1000, names)
    plant = make_plant(version, params, inputs)
    rng = np.random.default_rng(7)
    k = 0
    while k < 1000:
        m = min(int(rng.choice([1, 3, 7, 20, 45])), 1000 - k)
        plant.do_step(k * 0.01, m * 0.01)
        k += m
        np.testing.assert_allclose(plant.get(names)[:3], ref[k, :3], rtol=0, atol=1e-7)
        np.testing.assert_allclose(plant.get(names)[3:], ref[k, 3:], rtol=0, atol=1e-10)


def test_fmi2_and_fmi3_give_identical_trajectories(make_plant):
    params = _target_params() | {"tau_phi": 0.7, "tau_theta": 0.4}
    names = ["x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H", "target1_x"]
    runs = []
    for version in (2, 3):
        plant = make_plant(version, params)
        out = []
        for k in range(1500):  # time-varying commands, set before every step
            plant.set(phi_com=0.8 * math.sin(0.05 * k), theta_com=0.3 * math.cos(0.02 * k))
            plant.do_step(0.02 * k, 0.02)
            out.append(plant.get(names))
        runs.append(np.array(out))
    # one C core, same compiler and flags: the two builds agree to the bit
    np.testing.assert_allclose(runs[0], runs[1], rtol=0, atol=0)


def test_inactive_ownship_is_frozen_with_zero_outputs(version, make_plant):
    params = _target_params() | {"ownship_active": False}
    plant = make_plant(version, params, {"phi_com": 0.5})
    t, out = plant.run(0.1, 50, ["x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"])
    np.testing.assert_allclose(out, 0.0, rtol=0, atol=0)
    assert plant.get_boolean("ownship_active") is False
    pos = plant.get(["target1_x", "target1_y", "target1_z"])
    np.testing.assert_allclose(pos, np.array([30, 70, -50]) * t[-1], rtol=1e-14)


def _run_with_input_changes(plant, start_k, n):
    out = []
    for k in range(start_k, start_k + n):
        plant.set(phi_com=0.6 * math.sin(0.1 * k))
        plant.do_step(0.05 * k, 0.05)
        out.append(
            [*plant.get(["x", "y", "z", "psi", "phi", "theta", "target1_x"]), plant.fmu_time()]
        )
    return np.array(out)


def test_save_step_restore_step_is_identical(version, make_plant):
    plant = make_plant(version, _target_params(), {"theta_com": 0.1})
    _run_with_input_changes(plant, 0, 100)
    fmu = plant.fmu
    state = fmu.getFMUState() if version == 3 else fmu.getFMUstate()
    first = _run_with_input_changes(plant, 100, 200)
    fmu.setFMUState(state) if version == 3 else fmu.setFMUstate(state)
    second = _run_with_input_changes(plant, 100, 200)
    np.testing.assert_allclose(first, second, rtol=0, atol=0)
    fmu.freeFMUState(state) if version == 3 else fmu.freeFMUstate(state)


def test_serialized_state_restores_into_a_new_instance(version, make_plant):
    params = _target_params() | {"V": 120.0}
    plant = make_plant(version, params, {"theta_com": 0.1})
    _run_with_input_changes(plant, 0, 100)
    fmu = plant.fmu
    if version == 2:
        state = fmu.getFMUstate()
        data = fmu.serializeFMUstate(state)
        fmu.freeFMUstate(state)
    else:
        state = fmu.getFMUState()
        data = fmu.serializeFMUState(state)
        fmu.freeFMUState(state)
    first = _run_with_input_changes(plant, 100, 100)

    other = make_plant(version)  # default parameters: the state carries them all
    if version == 2:
        restored = other.fmu.deSerializeFMUstate(data)
        other.fmu.setFMUstate(restored)
        other.fmu.freeFMUstate(restored)
    else:
        restored = other.fmu.deserializeFMUState(data)
        other.fmu.setFMUState(restored)
        other.fmu.freeFMUState(restored)
    np.testing.assert_allclose(other.get(["V"]), [120.0], rtol=0, atol=0)
    second = _run_with_input_changes(other, 100, 100)
    np.testing.assert_allclose(first, second, rtol=0, atol=0)


def test_two_instances_in_one_process_are_independent(version, make_plant):
    """The master may run a second instance carrying only the targets: no shared state."""
    own = {"phi0": 0.1}
    targets = _target_params() | {"ownship_active": False}
    _, own_alone = make_plant(version, own, {"phi_com": 0.5}).run(0.1, 100)
    _, targets_alone = make_plant(version, targets).run(0.1, 100, ["target1_x", "target7_x"])
    a = make_plant(version, own, {"phi_com": 0.5})
    b = make_plant(version, targets)
    for k in range(100):  # interleaved, as a master steps its slaves
        a.do_step(0.1 * k, 0.1)
        b.do_step(0.1 * k, 0.1)
    np.testing.assert_allclose(a.get(OWN), own_alone[-1], rtol=0, atol=0)
    np.testing.assert_allclose(b.get(["target1_x", "target7_x"]), targets_alone[-1], rtol=0, atol=0)


def test_simulate_fmu_runs_both_builds(plant_fmu2, plant_fmu3, make_plant):
    inputs = {"phi_com": -0.4, "theta_com": 0.05}
    _, loop = make_plant(2, inputs=inputs).run(0.05, 200, ["x", "y", "psi"])
    for fmu in (plant_fmu2, plant_fmu3):
        result = fmpy.simulate_fmu(
            str(fmu),
            stop_time=10.0,
            step_size=0.05,
            output_interval=0.05,
            start_values=inputs,
            output=["x", "y", "psi"],
        )
        got = np.column_stack([result["x"], result["y"], result["psi"]])
        np.testing.assert_allclose(result["time"], 0.05 * np.arange(201), rtol=1e-14, atol=1e-14)
        np.testing.assert_allclose(got, loop, rtol=1e-12, atol=1e-9)
