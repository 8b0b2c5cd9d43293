"""The plant as the master sees it: own-UAV state, target states, two commands.

The master needs a handful of roles, not variable names: the own state
``x, y, z, vx, vy, vz, psi, theta, phi, V_H`` (SI, ENU, psi from +x counter-clockwise),
the state of each scenario target ``x, y, z, vx, vy, vz``, and the commands
``phi_com, theta_com``. A :class:`Plant` provides them from one or more slaves; the
built-in FMU maps them one to one (:func:`builtin_plant`).
"""

from __future__ import annotations

import hashlib
import math
import pathlib
from collections.abc import Mapping
from typing import Protocol

import numpy as np

from cosim.errors import InputError
from cosim.scenario import Scenario
from cosim.slaves import OWN_OUTPUTS, FMUSlave, PythonPlantSlave, Slave, target_output_names

OWN_ROLES = OWN_OUTPUTS  # x, y, z, vx, vy, vz, psi, theta, phi, V_H
COMMAND_ROLES = ("phi_com", "theta_com")


class Plant(Protocol):
    """Role-level access to the simulated aircraft and targets.

    ``read`` returns (own (10,), targets (N, 6)) in SI/ENU; the arrays may be views of a
    buffer the next ``read`` overwrites (the same objects every call is allowed), so the
    master copies what it keeps.
    """

    n_targets: int
    provenance: dict[str, str]

    def setup(self, scenario: Scenario) -> None: ...
    def read(self) -> tuple[np.ndarray, np.ndarray]: ...
    def write(self, phi_com: float, theta_com: float) -> None: ...
    def do_step(self, t: float, h: float) -> None: ...
    def terminate(self) -> None: ...


def builtin_parameters(scn: Scenario) -> dict[str, float | bool]:
    """Parameters of the built-in plant FMU for a scenario (SI)."""
    v = scn.velocity
    speed = float(np.linalg.norm(v))
    params: dict[str, float | bool] = {
        "V": speed,
        "tau_phi": scn.tau_phi_s,
        "tau_theta": scn.tau_theta_s,
        "x0": float(scn.position[0]),
        "y0": float(scn.position[1]),
        "z0": float(scn.position[2]),
        "psi0": math.atan2(v[1], v[0]),
        "theta0": math.asin(max(-1.0, min(1.0, v[2] / speed))),
        "phi0": 0.0,
        "max_substep": scn.max_substep_s,
    }
    for k, t in enumerate(scn.targets, start=1):
        params[f"target{k}_active"] = True
        for axis, i in (("x", 0), ("y", 1), ("z", 2)):
            params[f"target{k}_{axis}0"] = float(t.position[i])
            params[f"target{k}_v{axis}0"] = float(t.velocity[i])
        for name, i in (("a", 0), ("b", 1), ("c", 2)):
            params[f"target{k}_{name}"] = float(t.semi_axes[i])
    return params


class SlavePlant:
    """A plant whose roles all come from one slave, one variable per role, SI already."""

    def __init__(self, slave: Slave, n_targets: int, provenance: Mapping[str, str]) -> None:
        self.slave = slave
        self.n_targets = n_targets
        self.provenance = dict(provenance)
        outputs = list(OWN_ROLES)
        for k in range(1, n_targets + 1):
            outputs.extend(target_output_names(k))
        slave.configure(list(COMMAND_ROLES), outputs)
        self._y = None

    def _views(self, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        self._y = y
        self._own = y[:10]
        self._targets = y[10:].reshape(self.n_targets, 6)
        return self._own, self._targets

    def setup(self, scenario: Scenario) -> None:
        self.slave.setup(scenario.start_s, builtin_parameters(scenario))

    def read(self) -> tuple[np.ndarray, np.ndarray]:
        y = self.slave.read()
        if y is self._y:  # the slave refilled the same buffer: the views still hold
            return self._own, self._targets
        return self._views(y)

    def write(self, phi_com: float, theta_com: float) -> None:
        self.slave.write((phi_com, theta_com))

    def do_step(self, t: float, h: float) -> None:
        self.slave.do_step(t, h)

    def terminate(self) -> None:
        self.slave.terminate()


def sha256_of(path: pathlib.Path) -> str:
    """SHA-256 of a file, hex."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            digest.update(block)
    return digest.hexdigest()


def builtin_plant(scn: Scenario) -> SlavePlant:
    """The built-in plant FMU (built on first use) for ``scn``'s FMI version."""
    from plant.build import build_fmu

    path = build_fmu(fmi_version=scn.fmi_version)
    return fmu_plant(path, scn)


def fmu_plant(path: pathlib.Path, scn: Scenario) -> SlavePlant:
    """A plant from an FMU that offers the built-in plant's variable names."""
    slave = FMUSlave(path, name="plant")
    try:
        plant = SlavePlant(slave, len(scn.targets), {})
    except InputError as exc:
        slave.terminate()
        raise InputError(
            f"{exc}\n{path}: without plant.map an FMU must offer the built-in plant's "
            "variable names; for any other FMU give plant.map (README: 'Bring your own "
            "plant FMU', or `cosim check-fmu` to list its variables)"
        ) from None
    plant.provenance = {
        "fmu_path": str(path),
        "fmu_sha256": sha256_of(path),
        "fmu_guid": slave.guid,
        "fmi_version": str(slave.fmi_version),
        "generator": str(slave.model_description.generationTool),
    }
    return plant


def python_plant(scn: Scenario) -> SlavePlant:
    """The in-process Python copy of the plant (tests, no C compiler)."""
    return SlavePlant(PythonPlantSlave(), len(scn.targets), {"fmu_path": "python-plant"})


def make_plant(scn: Scenario) -> Plant:
    """The plant a scenario asks for: the built-in FMU, or an FMU file with its map."""
    if scn.fmu == "builtin":
        return builtin_plant(scn)
    if scn.fmu == "python":
        return python_plant(scn)
    base = scn.path.parent if scn.path is not None else pathlib.Path.cwd()
    path = pathlib.Path(scn.fmu)
    if not path.is_absolute():
        path = base / path
    if scn.port_map is not None:
        from cosim.portmap import mapped_plant  # third-party FMUs (port maps)

        return mapped_plant(path, scn)
    return fmu_plant(path, scn)
