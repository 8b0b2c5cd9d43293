"""plant.model, the one Python copy of the plant's equations, against the compiled FMU.

Random parameters and random command sequences (bank commands past the clamp included,
so the command clamp is exercised), FMI 2.0 and 3.0: every output of every step agrees
to RTOL relative (the arithmetic is written in the C order; on this machine the two
agree to the bit, which the test reports but does not require).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from plant import constants, model
from plant.model import OwnParameters

OWN = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")
RTOL = 1e-12  # relative, on max(|value|, 1): well inside the 1e-9 the project promises


def _case(rng: np.random.Generator) -> tuple[dict, list[tuple[float, float, float]]]:
    tau_phi, tau_theta = rng.uniform(0.2, 2.0, 2)
    clamp = float(rng.choice([constants.PHI_CLAMP, rng.uniform(0.3, 1.4)]))
    params = {
        "V": float(rng.uniform(40.0, 260.0)),
        "tau_phi": float(tau_phi),
        "tau_theta": float(tau_theta),
        "x0": float(rng.uniform(-5e3, 5e3)),
        "y0": float(rng.uniform(-5e3, 5e3)),
        "z0": float(rng.uniform(0.0, 5e3)),
        "psi0": float(rng.uniform(-math.pi, math.pi)),
        "theta0": float(rng.uniform(-0.4, 0.4)),
        "phi0": float(rng.uniform(-0.9, 0.9) * clamp),
        "max_substep": float(rng.choice([0.01, 0.004, 0.3 * min(tau_phi, tau_theta)])),
        "phi_clamp": clamp,
    }
    h = float(rng.choice([0.01, 0.02, 0.05, 0.1, 0.037]))
    steps = []
    while len(steps) < 400:
        hold = int(rng.integers(1, 60))
        phi_com = float(rng.uniform(-1.6, 1.6))  # past any clamp in (0, pi/2)
        theta_com = float(rng.uniform(-0.6, 0.6))
        steps += [(h, phi_com, theta_com)] * hold
    return params, steps[:400]


@pytest.mark.parametrize("seed", range(6))
def test_python_model_flies_as_the_fmu(version, make_plant, seed):
    rng = np.random.default_rng(1000 + seed)
    params, steps = _case(rng)
    fmu = make_plant(version, params)
    p = OwnParameters(
        **{k: params[k] for k in ("V", "tau_phi", "tau_theta", "max_substep", "phi_clamp")}
    )
    s = tuple(params[k] for k in ("x0", "y0", "z0", "psi0", "phi0", "theta0"))
    worst = 0.0
    t = 0.0
    for k, (h, phi_com, theta_com) in enumerate(steps):
        fmu.set(phi_com=phi_com, theta_com=theta_com)
        fmu.do_step(t, h)
        t = (k + 1) * h
        s = model.own_step(s, phi_com, theta_com, h, p)
        want = fmu.get(OWN)
        got = np.array(model.own_outputs(s, p.V))
        err = np.abs(got - want) / np.maximum(np.abs(want), 1.0)
        worst = max(worst, float(err.max()))
        assert err.max() <= RTOL, (k, OWN[int(err.argmax())], got, want)
    # the clamp is the command's: the achieved bank never passes it
    assert abs(s[4]) <= p.phi_clamp
    print(f"seed {seed} FMI {version}: largest relative difference {worst:.3g}")


def test_the_bank_clamp_is_on_the_command_in_both(version, make_plant):
    """A command past the clamp: the bank settles at the clamp, the turn rate at
    g tan(clamp) / V_H, in the FMU and in the model alike."""
    clamp = 0.6
    fmu = make_plant(version, {"phi_clamp": clamp, "V": 100.0, "theta0": 0.0})
    p = OwnParameters(V=100.0, phi_clamp=clamp)
    s = (10000.0, 20000.0, 7000.0, constants.DEFAULTS["psi0"], 0.0, 0.0)
    for k in range(2000):
        fmu.set(phi_com=1.5)
        fmu.do_step(k * 0.01, 0.01)
        s = model.own_step(s, 1.5, 0.0, 0.01, p)
    phi = fmu.get(["phi"])[0]
    assert phi == pytest.approx(clamp, rel=1e-12) and s[4] == pytest.approx(clamp, rel=1e-12)
    rate = model.own_derivatives(s, model.sat_bank(1.5, p), 0.0, p)[3]
    assert rate == pytest.approx(constants.G * math.tan(clamp) / 100.0, rel=1e-12)


def test_constants_header_is_the_table():
    """The generated C header holds the table's values, to the bit."""
    header = constants.c_header()
    for name, value in constants.C_CONSTANTS.items():
        line = next(x for x in header.splitlines() if x.startswith(f"#define {name} "))
        text = line.split(None, 2)[2].strip("()")
        assert (int(text) if isinstance(value, int) else float(text)) == value, name
    assert "#define DEFAULT_g (9.80665)" in header


def test_held_paths_fly_as_the_fmu(version, make_plant):
    """The resolvability criterion's fast flight (lags in closed form, heading and
    position trapezoidal on 50 ms) against the FMU under the same held commands."""
    params = {"V": 120.0, "tau_phi": 0.8, "tau_theta": 0.4, "phi0": 0.2, "theta0": 0.05}
    p = OwnParameters(V=120.0, tau_phi=0.8, tau_theta=0.4)
    commands = np.array([[1.0, 0.0], [-1.0, 0.2], [0.0, -0.2], [1.6, 0.1]])  # the last clamped
    state = (10000.0, 20000.0, 7000.0, constants.DEFAULTS["psi0"], 0.2, 0.05)
    dt, n = 0.05, 400
    pos = model.held_paths(p, state, commands, dt * np.arange(n + 1), dt)
    assert pos.shape == (4, n + 1, 3)
    for j, (phi_com, theta_com) in enumerate(commands):
        fmu = make_plant(version, params)
        flown = [fmu.get(["x", "y", "z"])]
        for k in range(5 * n):
            fmu.set(phi_com=float(phi_com), theta_com=float(theta_com))
            fmu.do_step(k * 0.01, 0.01)
            if (k + 1) % 5 == 0:
                flown.append(fmu.get(["x", "y", "z"]))
        assert np.max(np.linalg.norm(np.array(flown) - pos[j], axis=1)) < 0.1
