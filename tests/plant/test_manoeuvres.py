"""Manoeuvring targets inside the plant FMU (FMI 2.0 and 3.0) and in plant.model.

A target holds a turn rate, a vertical rate and a horizontal acceleration from each
manoeuvre's start time on, integrated by the FMU's RK4 (plant/uav/readme.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.slaves.base import target_parameters
from plant import constants
from plant.model import Manoeuvre, TargetMotion, TrackMotion, track_text

FIELDS = ("x", "y", "z", "vx", "vy", "vz")


def _names(k: int) -> list[str]:
    return [f"target{k}_{f}" for f in FIELDS]


@pytest.mark.parametrize("omega_dps", [3.0, -6.0])
def test_a_constant_turn_flies_the_analytic_circle(version, make_plant, omega_dps):
    """Acceptance: radius V / omega, 120 s, to 1e-6 relative (of the radius)."""
    omega = math.radians(omega_dps)
    p0, v = np.array([1000.0, -2000.0, 3000.0]), np.array([60.0, 20.0, 0.0])
    fmu = make_plant(version, target_parameters(1, p0, v, [Manoeuvre(0.0, turn_rate=omega)]))
    h, n = 0.05, 2400
    t, out = fmu.run(h, n, _names(1))
    vh, chi0 = math.hypot(v[0], v[1]), math.atan2(v[1], v[0])
    radius = vh / omega  # signed: negative turns clockwise
    centre = p0[:2] + radius * np.array([-math.sin(chi0), math.cos(chi0)])
    chi = chi0 + omega * t
    want = centre + radius * np.stack([np.sin(chi), -np.cos(chi)], axis=1)
    err = np.max(np.linalg.norm(out[:, :2] - want, axis=1)) / abs(radius)
    assert err < 1e-6, err
    np.testing.assert_allclose(out[:, 2], p0[2], rtol=0, atol=1e-9)
    speed = np.hypot(out[:, 3], out[:, 4])
    np.testing.assert_allclose(speed, vh, rtol=1e-12)
    print(f"FMI {version}, {omega_dps} deg/s: circle error {err:.2e} of R = {abs(radius):.1f} m")


def test_manoeuvre_times_inside_a_step_and_the_vertical_rate(version, make_plant):
    """Breakpoints off the step grid: the step is cut there, so a climb that starts at
    2.013 s and a level-off at 7.5 s give z exactly piecewise linear."""
    p0, v = np.array([0.0, 0.0, 500.0]), np.array([50.0, 0.0, -2.0])
    schedule = [Manoeuvre(2.013, vertical_rate=5.0), Manoeuvre(7.5, vertical_rate=0.0)]
    fmu = make_plant(version, target_parameters(2, p0, v, schedule))
    t, out = fmu.run(0.1, 100, _names(2))
    z = np.where(t < 2.013, 500 - 2 * t, np.where(t < 7.5, 500 - 2 * 2.013 + 5 * (t - 2.013), 0))
    z[t >= 7.5] = 500 - 2 * 2.013 + 5 * (7.5 - 2.013)
    np.testing.assert_allclose(out[:, 2], z, rtol=0, atol=1e-9)
    assert out[20, 5] == -2.0 and out[21, 5] == 5.0 and out[-1, 5] == 0.0
    np.testing.assert_allclose(out[:, 0], 50.0 * t, rtol=1e-12, atol=1e-9)


def _random_schedule(rng) -> list[Manoeuvre]:
    times = np.sort(rng.uniform(0.0, 30.0, int(rng.integers(1, constants.MAX_MANOEUVRES + 1))))
    return [
        Manoeuvre(
            float(at),
            turn_rate=float(rng.uniform(-0.1, 0.1)),
            vertical_rate=float(rng.uniform(-10, 10)),
            accel=float(rng.uniform(-0.5, 0.5)),
        )
        for at in times
    ]


@pytest.mark.parametrize("seed", range(3))
def test_python_model_flies_the_targets_as_the_fmu(version, make_plant, seed):
    """plant.model.TargetMotion against the FMU: random schedules (times off the step
    grid), three slots, a step of 37 ms and a start time of 1.5 s."""
    rng = np.random.default_rng(50 + seed)
    params, motions = {"max_substep": 0.01}, {}
    for k in (1, 5, 16):
        p0 = rng.uniform(-5e3, 5e3, 3)
        v = np.array([*rng.uniform(-60, 60, 2), rng.uniform(-5, 5)])
        schedule = _random_schedule(rng)
        params.update(target_parameters(k, p0, v, schedule))
        motions[k] = TargetMotion(p0, v, tuple(schedule), start_s=1.5, max_substep=0.01)
    fmu = make_plant(version, params, start_time=1.5)
    h = 0.037
    for i in range(800):
        t = 1.5 + i * h
        fmu.do_step(t, h)
        for k, motion in motions.items():
            motion.step(t, h)
            want = fmu.get(_names(k))
            got = motion.outputs(1.5 + (i + 1) * h)
            err = np.abs(got - want) / np.maximum(np.abs(want), 1.0)
            assert err.max() <= 1e-12, (i, k, got, want)


def test_no_manoeuvres_is_constant_velocity_to_the_bit(version, make_plant):
    p0, v = np.array([100.0, 200.0, 300.0]), np.array([-30.0, 40.0, 2.5])
    params = target_parameters(3, p0, v, [])
    fmu = make_plant(version, params, start_time=2.0)
    motion = TargetMotion(p0, v, (), start_s=2.0)
    for k in range(200):
        fmu.do_step(2.0 + k * 0.05, 0.05)
        t = fmu.fmu_time()  # (2 + k h) + h, as the master passes it
        out = fmu.get(_names(3))
        np.testing.assert_array_equal(out, np.concatenate([p0 + v * (t - 2.0), v]))
        np.testing.assert_array_equal(motion.outputs(t), out)


def test_the_fmu_refuses_a_bad_schedule(version, make_plant):
    from fmpy.fmi1 import FMICallException

    fmu = make_plant(version, initialize=False)
    with pytest.raises(FMICallException):
        fmu.set(target1_manoeuvres=constants.MAX_MANOEUVRES + 1)
    assert any("target1_manoeuvres = 9 is not allowed" in m for m in fmu.messages)
    bad = target_parameters(1, [0, 0, 0], [1, 0, 0], [Manoeuvre(5.0), Manoeuvre(4.0)])
    fmu2 = make_plant(version, bad, initialize=False)
    with pytest.raises(FMICallException):
        fmu2.exit_initialization()
    assert any("target1_m2_at = 4 s is not allowed" in m for m in fmu2.messages), fmu2.messages


def test_the_count_reads_back(version, make_plant):
    fmu = make_plant(
        version, target_parameters(4, [0, 0, 0], [1, 0, 0], [Manoeuvre(1.0), Manoeuvre(2.0)])
    )
    vr = [fmu.vr("target4_manoeuvres")]
    got = fmu.fmu.getInteger(vr) if version == 2 else fmu.fmu.getInt32(vr)
    assert list(got) == [2]


# --------------------------------------------------------------------------- recorded tracks


def _track(rng, n: int, width: int) -> np.ndarray:
    t = np.cumsum(rng.uniform(0.3, 2.0, n)) - 1.0
    d = np.column_stack([t, rng.uniform(-5e3, 5e3, (n, 3))])
    if width == 7:
        d = np.column_stack([d, rng.uniform(-60, 60, (n, 3))])
    return d


@pytest.mark.parametrize("width", [4, 7])
def test_a_track_reproduces_its_samples_and_the_python_model(version, make_plant, width):
    """Acceptance: at its sample times the FMU's target is at the samples (1e-9 m);
    between and beyond them it is plant.model.TrackMotion's interpolation to the bit."""
    rng = np.random.default_rng(7 + width)
    samples = _track(rng, 40, width)
    fmu = make_plant(version, {"target2_active": True, "target2_track": track_text(samples)})
    motion = TrackMotion(samples)
    # step exactly onto every sample time, then past the end
    t = 0.0
    times = [s for s in samples[:, 0] if s > 0.0] + [samples[-1, 0] + 3.7]
    worst = 0.0
    for target_t in times:
        fmu.do_step(t, target_t - t)
        t = fmu.fmu_time()
        got = fmu.get(_names(2))
        np.testing.assert_array_equal(got, motion.outputs(t))
        row = (
            samples[np.searchsorted(samples[:, 0], target_t)] if target_t in samples[:, 0] else None
        )
        if row is not None:
            worst = max(worst, float(np.max(np.abs(got[:3] - row[1:4]))))
            if width == 7:
                np.testing.assert_allclose(got[3:], row[4:], rtol=0, atol=1e-9)
    assert worst <= 1e-9, worst
    # in between: a fine grid
    for tt in np.linspace(samples[0, 0] - 2.0, samples[-1, 0] + 2.0, 301):
        assert np.all(np.isfinite(motion.outputs(float(tt))))


def test_a_bad_track_is_refused_by_the_fmu(version, make_plant):
    from fmpy.fmi1 import FMICallException

    fmu = make_plant(version, initialize=False)
    for text, message in [
        ("0,1,2,3;1,1,2", "sample 2 has 3 values"),
        ("0,1,2,3;0,1,2,4", "sample 2: t = 0 s does not follow"),
        ("0,1,2,x", "sample 1: expected a finite number"),
    ]:
        with pytest.raises(FMICallException):
            fmu.set(target1_track=text)
        assert any(message in m for m in fmu.messages), (message, fmu.messages)


def test_the_target_integrator_is_rk4_of_the_target_equations_to_the_bit():
    """plant.model.target_rk4 (the second and third stages' derivative computed once)
    against the generic rk4 of target_derivatives: random states, rates, steps and
    sub-step counts, every bit the same."""
    from plant.model import rk4, target_derivatives, target_rk4

    rng = np.random.default_rng(3)
    for i in range(600):  # positions near 0 too, where every bit of an increment shows
        s = (
            *rng.normal(0.0, 5e3 if i % 2 else 1.0, 3),
            rng.uniform(-4.0, 4.0),
            rng.uniform(0.0, 80.0),
        )
        rates = (rng.normal(0.0, 0.1), rng.normal(0.0, 5.0), rng.normal(0.0, 2.0))
        h, n = rng.uniform(1e-3, 0.5), int(rng.integers(1, 6))
        ref = rk4(lambda y, r=rates: target_derivatives(y, r), tuple(map(float, s)), h, n)
        assert target_rk4(tuple(map(float, s)), tuple(map(float, rates)), h, n) == ref


def test_a_target_flown_along_a_grid_gives_each_steps_outputs():
    """TargetMotion.fly_grid against step and outputs one grid time at a time, with
    manoeuvre times on and off the grid (and one out of order: the scan of the C
    model's order rather than the bisection)."""
    at = (3.3, 7.0, 7.0 + 1e-12, 12.25, 40.0)
    for times in (at, (7.0, 3.3, 12.25)):
        ms = tuple(
            Manoeuvre(at_s=a, turn_rate=0.02 * (j - 2), vertical_rate=1.5 - j, accel=0.3 * j)
            for j, a in enumerate(times)
        )
        t = 1.0 + np.arange(401) * 0.05
        one = TargetMotion([10.0, -20.0, 900.0], [60.0, -15.0, 2.0], ms, start_s=1.0)
        rows = [one.outputs(float(t[0]))]
        for j in range(len(t) - 1):
            one.step(float(t[j]), 0.05)
            rows.append(one.outputs(float(t[j + 1])))
        grid = TargetMotion([10.0, -20.0, 900.0], [60.0, -15.0, 2.0], ms, start_s=1.0)
        assert np.array_equal(grid.fly_grid(t, 0.05), np.array(rows))
        assert grid.s == one.s


def test_the_manoeuvre_flown_at_a_time_follows_the_c_models_rule():
    """segment_at: the count of the leading manoeuvre times <= t + TIME_SLACK max(1, |t|)
    (plant/uav/model.c), at, just before and just after each time and within the
    slack; by bisection for times in order, by the scan otherwise."""
    at = (0.5, 3.3, 7.0, 7.0 + 1e-12, 12.25, 40.0)
    for times in (at, (7.0, 3.3, 12.25)):
        m = TargetMotion([0.0, 0.0, 0.0], [50.0, 0.0, 0.0], tuple(Manoeuvre(a) for a in times))
        for a in times:
            slack = constants.TIME_SLACK * max(1.0, abs(a))
            for t in (a - 2 * slack, a - 0.5 * slack, a - 1e-15, a, a + 1e-15, a + slack):
                j = 0
                while j < len(times) and times[j] <= t + constants.TIME_SLACK * max(1.0, abs(t)):
                    j += 1
                assert m.segment_at(t) == j, (times, t)
