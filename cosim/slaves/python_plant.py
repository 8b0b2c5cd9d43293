"""The built-in plant's equations (:mod:`plant.model`) behind the Slave interface (tests,
no C compiler)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

from cosim.errors import InputError, RunError
from cosim.scenario import Scenario
from cosim.slaves.base import N_TARGET_SLOTS, OWN_OUTPUTS, TARGET_FIELDS, SlavePlant
from plant import model as plant_model
from plant.constants import DEFAULTS, MANOEUVRE_FIELDS

__all__ = ["PythonPlantSlave", "python_plant"]


class PythonPlantSlave:
    """The built-in plant's equations (:mod:`plant.model`), behind the same interface as
    FMUSlave.

    Used by tests of the master so they need no C compiler. It can save and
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
        p: dict[str, float | bool] = dict(DEFAULTS)
        p.update(parameters)
        for key in ("V", "tau_phi", "tau_theta", "max_substep"):
            if not float(p[key]) > 0:
                raise InputError(f"python plant: parameter {key} must be > 0")
        self.p = p
        self.params = plant_model.OwnParameters(
            **{
                f: float(p[f])
                for f in ("V", "tau_phi", "tau_theta", "g", "max_substep", "phi_clamp")
            }
        )
        self.t = start_time
        self.s = tuple(float(p[f]) for f in ("x0", "y0", "z0", "psi0", "phi0", "theta0"))
        self.u = np.zeros(2)
        self.targets: dict[int, plant_model.TargetMotion] = {}
        for k in range(1, N_TARGET_SLOTS + 1):
            pre = f"target{k}_"
            if (pre + "x0") in p:
                n = int(p.get(pre + "manoeuvres", 0))
                manoeuvres = tuple(
                    plant_model.Manoeuvre(*(float(p[f"{pre}m{j}_{q}"]) for q in MANOEUVRE_FIELDS))
                    for j in range(1, n + 1)
                )
                self.targets[k] = plant_model.TargetMotion(
                    [p[pre + "x0"], p[pre + "y0"], p[pre + "z0"]],
                    [p[pre + "vx0"], p[pre + "vy0"], p[pre + "vz0"]],
                    manoeuvres,
                    start_s=start_time,
                    max_substep=self.params.max_substep,
                )

    def read(self) -> np.ndarray:
        values = dict(zip(OWN_OUTPUTS, plant_model.own_outputs(self.s, self.params.V), strict=True))
        states: dict[int, np.ndarray] = {}
        for i, n in enumerate(self.output_names):
            if n.startswith("target"):
                k_str, fld = n[len("target") :].split("_", 1)
                k = int(k_str)
                if k not in states:
                    states[k] = self.targets[k].outputs(self.t)
                self._out[i] = states[k][TARGET_FIELDS.index(fld)]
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
        self.s = plant_model.own_step(self.s, self.u[0], self.u[1], h, self.params)
        for motion in self.targets.values():
            motion.step(t, h)
        self.t = t + h

    def save_state(self) -> None:
        if not self.can_save_state:
            raise RunError(f"python plant '{self.name}' cannot save its state")
        targets = {k: m.s for k, m in self.targets.items()}
        self._saved = (self.s, self.u.copy(), self.t, targets)

    def restore_state(self) -> None:
        if self._saved is None:
            raise RunError(f"python plant '{self.name}': no saved state to restore")
        s, u, self.t, targets = self._saved
        self.s, self.u = s, u.copy()
        for k, state in targets.items():
            self.targets[k].s = state

    def terminate(self) -> None:
        self._saved = None


def python_plant(scn: Scenario) -> SlavePlant:
    """The in-process Python copy of the plant (tests, no C compiler)."""
    return SlavePlant(PythonPlantSlave(), len(scn.targets), {"fmu_path": "python-plant"})
