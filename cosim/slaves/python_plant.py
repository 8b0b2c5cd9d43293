"""The built-in plant's equations in Python, behind the Slave interface (tests, no C compiler)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from cosim.errors import InputError, RunError
from cosim.scenario import Scenario
from cosim.slaves.base import N_TARGET_SLOTS, TARGET_FIELDS, SlavePlant

__all__ = ["PythonPlantSlave", "python_plant"]


class PythonPlantSlave:
    """The built-in plant's equations in Python, behind the same interface as FMUSlave.

    Used by tests of the master so they need no C compiler; RK4 with the same sub-step
    rule as the C model (n = ceil(h / max_substep) equal sub-steps). It can save and
    restore its state like an FMU (``can_save_state``; a test sets it False to play an
    FMU that cannot).
    """

    def __init__(self, name: str = "plant") -> None:
        self.name = name
        self.input_names: tuple[str, ...] = ()
        self.output_names: tuple[str, ...] = ()
        self.fail_at: float | None = None  # for fault-injection tests
        self.can_save_state = True
        self._saved: tuple | None = None

    def configure(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        known = {"phi_com", "theta_com"}
        for n in inputs:
            if n not in known:
                raise InputError(f"python plant: unknown input '{n}'")
        self.input_names = tuple(inputs)
        self.output_names = tuple(outputs)
        self._out = np.zeros(len(outputs))

    def setup(self, start_time: float, parameters: Mapping[str, float | bool]) -> None:
        p = {
            "V": 187.0,
            "tau_phi": 0.5,
            "tau_theta": 0.5,
            "g": 9.80665,
            "x0": 0.0,
            "y0": 0.0,
            "z0": 0.0,
            "psi0": 0.0,
            "theta0": 0.0,
            "phi0": 0.0,
            "max_substep": 0.01,
            "phi_clamp": math.radians(85.0),
        }
        p.update(parameters)
        for key in ("V", "tau_phi", "tau_theta", "max_substep"):
            if not float(p[key]) > 0:
                raise InputError(f"python plant: parameter {key} must be > 0")
        self.p = p
        self.t = start_time
        self.s = np.array([p["x0"], p["y0"], p["z0"], p["psi0"], p["phi0"], p["theta0"]], float)
        self.u = np.zeros(2)
        self.targets = {}
        for k in range(1, N_TARGET_SLOTS + 1):
            pre = f"target{k}_"
            if (pre + "x0") in p:
                self.targets[k] = (
                    np.array([p[pre + "x0"], p[pre + "y0"], p[pre + "z0"]], float),
                    np.array([p[pre + "vx0"], p[pre + "vy0"], p[pre + "vz0"]], float),
                )
        self.start = start_time

    def _f(self, s: np.ndarray) -> np.ndarray:
        p = self.p
        V, g = p["V"], p["g"]
        _, _, _, psi, phi, theta = s
        vh = V * math.cos(theta)
        clamp = p["phi_clamp"]
        phi_c = min(max(phi, -clamp), clamp)
        return np.array(
            [
                vh * math.cos(psi),
                vh * math.sin(psi),
                V * math.sin(theta),
                g * math.tan(phi_c) / vh,
                (self.u[0] - phi) / p["tau_phi"],
                (self.u[1] - theta) / p["tau_theta"],
            ]
        )

    def read(self) -> np.ndarray:
        V = self.p["V"]
        x, y, z, psi, phi, theta = self.s
        vh = V * math.cos(theta)
        values = {
            "x": x,
            "y": y,
            "z": z,
            "vx": vh * math.cos(psi),
            "vy": vh * math.sin(psi),
            "vz": V * math.sin(theta),
            "psi": math.remainder(psi, 2 * math.pi),
            "theta": theta,
            "phi": phi,
            "V_H": vh,
        }
        dt = self.t - self.start
        for i, n in enumerate(self.output_names):
            if n.startswith("target"):
                k_str, fld = n[len("target") :].split("_", 1)
                p0, v = self.targets[int(k_str)]
                j = TARGET_FIELDS.index(fld)
                self._out[i] = p0[j] + v[j] * dt if j < 3 else v[j - 3]
            else:
                self._out[i] = values[n]
        return self._out

    def write(self, values: Sequence[float]) -> None:
        for i, n in enumerate(self.input_names):
            self.u[0 if n == "phi_com" else 1] = values[i]

    def do_step(self, t: float, h: float) -> None:
        if self.fail_at is not None and t >= self.fail_at:
            raise RunError(
                f"python plant '{self.name}': doStep at t = {t:.6f} s returned Error "
                "(injected fault)"
            )
        n = max(1, math.ceil(h / self.p["max_substep"] - 1e-9))
        dt = h / n
        s = self.s
        for _ in range(n):
            k1 = self._f(s)
            k2 = self._f(s + 0.5 * dt * k1)
            k3 = self._f(s + 0.5 * dt * k2)
            k4 = self._f(s + dt * k3)
            s = s + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.s = s
        self.t = t + h

    def save_state(self) -> None:
        if not self.can_save_state:
            raise RunError(f"python plant '{self.name}' cannot save its state")
        self._saved = (self.s.copy(), self.u.copy(), self.t)

    def restore_state(self) -> None:
        if self._saved is None:
            raise RunError(f"python plant '{self.name}': no saved state to restore")
        s, u, self.t = self._saved
        self.s, self.u = s.copy(), u.copy()

    def terminate(self) -> None:
        self._saved = None


def python_plant(scn: Scenario) -> SlavePlant:
    """The in-process Python copy of the plant (tests, no C compiler)."""
    return SlavePlant(PythonPlantSlave(), len(scn.targets), {"fmu_path": "python-plant"})
