"""Tracker with designed gains on the real plant FMU, in closed loop without guidance.

Driven with fmpy's FMU2Slave the way the stepped master drives it: at t_k read the
outputs, compute the command, set it, ``doStep(t_k, h)``; one instance, ``reset()``
between cases.
"""

from __future__ import annotations

import itertools
import math
import shutil

import control
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from guidance.design import analyze_gains, design_gains
from guidance.tracker import Tracker

DEG = math.pi / 180.0
V = 187.1
BANK = 60.0 * DEG
PITCH = 30.0 * DEG
OUTPUTS = ("psi", "theta", "phi", "V_H")


class _Plant:
    """One FMU2Slave instance of the plant, re-run per case."""

    def __init__(self, path) -> None:
        md = read_model_description(path)
        self.unzipped = extract(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="tracker-test",
        )
        self.fmu.instantiate()
        self.fresh = True
        self.out_vrs = [self.vr[n] for n in OUTPUTS]
        self.in_vrs = [self.vr["phi_com"], self.vr["theta_com"]]

    def fly(self, tracker, reference, *, tau_phi, tau_theta, h, t_end, psi0=0.0, theta0=0.0):
        """Return times and columns psi (unwrapped), theta, phi; ``reference(t)`` gives
        a direction (3,) or ``(psi_ref, gamma_ref)``."""
        fmu = self.fmu
        if not self.fresh:
            fmu.reset()
        self.fresh = False
        fmu.setupExperiment(startTime=0.0)
        params = {
            "V": V,
            "tau_phi": tau_phi,
            "tau_theta": tau_theta,
            "psi0": psi0,
            "theta0": theta0,
            "phi0": 0.0,
            "x0": 0.0,
            "y0": 0.0,
            "z0": 5000.0,
        }
        fmu.setReal([self.vr[k] for k in params], list(params.values()))
        fmu.enterInitializationMode()
        fmu.exitInitializationMode()
        n = round(t_end / h)
        out = np.empty((n + 1, 3))
        tracker.reset()
        for k in range(n + 1):
            t = k * h
            psi, theta, phi, vh = fmu.getReal(self.out_vrs)
            out[k] = (psi, theta, phi)
            if k == n:
                break
            ref = reference(t)
            if isinstance(ref, tuple):
                cmd = tracker.command_angles(ref[0], ref[1], psi, theta, phi, vh)
            else:
                cmd = tracker.command(ref, psi, theta, phi, vh)
            fmu.setReal(self.in_vrs, list(cmd))
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out[:, 0] = np.unwrap(out[:, 0])
        return np.arange(n + 1) * h, out

    def close(self) -> None:
        self.fmu.terminate()
        self.fmu.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


@pytest.fixture(scope="module")
def plant(plant_fmu2):
    p = _Plant(plant_fmu2)
    yield p
    p.close()


def _unit(psi: float, gamma: float) -> np.ndarray:
    return np.array(
        [math.cos(gamma) * math.cos(psi), math.cos(gamma) * math.sin(psi), math.sin(gamma)]
    )


GRID = list(itertools.product((0.1, 0.5, 1.0, 2.0), (0.01, 0.05)))


@pytest.mark.parametrize(("tau", "h"), GRID, ids=[f"tau{t}-h{h}" for t, h in GRID])
def test_90_deg_turn_across_180_and_10_deg_climb_settle_without_overshoot(plant, tau, h):
    gains = design_gains(tau, tau, h, V)
    tracker = Tracker(gains, BANK, PITCH)
    # 135 deg -> -135 deg: a 90 deg left turn through +-180 deg, and a 10 deg climb
    t, out = plant.fly(
        tracker,
        lambda t: _unit(-135 * DEG, 10 * DEG),
        tau_phi=tau,
        tau_theta=tau,
        h=h,
        t_end=60.0,
        psi0=135 * DEG,
    )
    psi_change = out[:, 0] - 135 * DEG
    theta = out[:, 1]
    target_psi, target_theta = 90 * DEG, 10 * DEG
    assert psi_change.min() >= -1e-9  # it turned left, the short way (not 270 deg right)
    assert psi_change.max() <= 1.05 * target_psi
    assert theta.max() <= 1.05 * target_theta
    # settles into the 2 % band and stays; no steady-state error at the end
    settled = t >= 40.0
    assert np.all(np.abs(psi_change[settled] - target_psi) <= 0.02 * target_psi)
    assert np.all(np.abs(theta[settled] - target_theta) <= 0.02 * target_theta)
    assert psi_change[-1] == pytest.approx(target_psi, abs=1e-5 * DEG)
    assert theta[-1] == pytest.approx(target_theta, abs=1e-5 * DEG)


@pytest.mark.parametrize(("tau", "h"), [(0.1, 0.01), (0.5, 0.05), (1.0, 0.02), (2.0, 0.05)])
def test_small_step_rise_time_is_the_linear_prediction(plant, tau, h):
    gains = design_gains(tau, tau, h, V)
    report = analyze_gains(gains, tau, tau, h, V)
    step = 0.5 * DEG  # small: the bank command stays far from its limit
    t, out = plant.fly(
        Tracker(gains, BANK, PITCH, shape_reference=False),
        lambda t: (step, step),
        tau_phi=tau,
        tau_theta=tau,
        h=h,
        t_end=40.0,
    )
    for col, loop in ((0, report.heading), (1, report.flight_path)):
        info = control.step_info(out[:, col] / step, T=t, yfinal=1.0)
        assert info["RiseTime"] == pytest.approx(loop.rise_time_s, rel=0.10), loop.name
        assert info["Overshoot"] <= 5.0, loop.name
        assert out[-1, col] == pytest.approx(step, rel=1e-6), loop.name


def test_fixed_gains_overshoot_on_a_slow_actuator_where_designed_gains_do_not(plant):
    h, tau = 0.05, 2.0
    step = 2.0 * DEG
    fixed = design_gains(0.1, 0.1, h, V)  # tau-unaware: tuned once for a fast actuator
    overshoot = {}
    for name, gains in (("fixed", fixed), ("designed", design_gains(tau, tau, h, V))):
        _, out = plant.fly(
            Tracker(gains, BANK, PITCH),
            lambda t: (step, 0.0),
            tau_phi=tau,
            tau_theta=tau,
            h=h,
            t_end=60.0,
        )
        overshoot[name] = (out[:, 0].max() / step - 1.0) * 100.0
    assert overshoot["fixed"] > 10.0, overshoot
    assert overshoot["designed"] <= 5.0, overshoot


def test_rotating_reference_at_the_guidance_rate_is_tracked_with_feed_forward(plant):
    tau, h, period, rate = 1.0, 0.01, 0.1, 2.0 * DEG  # guidance at 10 Hz, held between
    gains = design_gains(tau, tau, h, V)

    def reference(t):
        return _unit(rate * math.floor(t / period + 1e-9) * period, 0.0)

    t, out = plant.fly(
        Tracker(gains, BANK, PITCH), reference, tau_phi=tau, tau_theta=tau, h=h, t_end=40.0
    )
    late = t >= 30.0
    assert np.max(np.abs(out[late, 0] - rate * t[late])) < 0.02 * DEG
    assert out[-1, 2] == pytest.approx(math.atan(rate * V / 9.80665), abs=0.05 * DEG)
