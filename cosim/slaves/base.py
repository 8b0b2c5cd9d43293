"""What the master steps: the Slave and Plant protocols, the roles, the built-in slots.

A slave has named inputs and outputs chosen once with ``configure``; afterwards the
master moves plain float arrays in that order (``read``, ``write``) and steps it with
``do_step(t, h)``. A :class:`Plant` gives the master roles, not variable names: the own
state ``x, y, z, vx, vy, vz, psi, theta, phi, V_H`` (SI, ENU, psi from +x
counter-clockwise), the state of each scenario target ``x, y, z, vx, vy, vz``, and the
commands ``phi_com, theta_com``. :class:`SlavePlant` takes every role from one slave
whose variables carry the built-in plant's names (the built-in FMU, the in-process
Python plant).
"""

from __future__ import annotations

import hashlib
import math
import pathlib
from collections.abc import Mapping, Sequence
from typing import Protocol

import numpy as np

from cosim.errors import RunError
from cosim.scenario import Scenario
from plant import model as plant_model

__all__ = [
    "COMMAND_ROLES",
    "N_TARGET_SLOTS",
    "OUTPUT_BOUND",
    "OWN_OUTPUTS",
    "OWN_ROLES",
    "TARGET_FIELDS",
    "Plant",
    "Slave",
    "SlavePlant",
    "builtin_fmu",
    "builtin_parameters",
    "check_outputs",
    "sha256_of",
    "target_output_names",
]


class Slave(Protocol):
    """The interface the master needs from a simulator."""

    name: str
    input_names: tuple[str, ...]
    output_names: tuple[str, ...]

    def configure(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        """Choose which variables `write` sets and `read` returns, in that order."""

    def setup(self, start_time: float, parameters: Mapping[str, float | bool]) -> None:
        """Set parameters and initialise (instantiate on first use, reset afterwards)."""

    def read(self) -> np.ndarray:
        """Current values of the configured outputs (a buffer the next call overwrites)."""

    def write(self, values: Sequence[float]) -> None:
        """Set the configured inputs."""

    def do_step(self, t: float, h: float) -> None:
        """Advance from ``t`` to ``t + h``; raise RunError on failure."""

    def terminate(self) -> None:
        """Terminate and free the instance."""


OWN_OUTPUTS = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")
#: Largest magnitude a plant output may have, in any unit: beyond any physical value
#: (1e12 m is 7 astronomical units), small enough that guidance's squares stay finite.
#: An FMU output past it is a fault of the model (it has diverged), not a state.
OUTPUT_BOUND = 1e12
TARGET_FIELDS = ("x", "y", "z", "vx", "vy", "vz")
N_TARGET_SLOTS = 16


def target_output_names(k: int) -> tuple[str, ...]:
    """Output names of built-in target slot ``k`` (1-based)."""
    return tuple(f"target{k}_{f}" for f in TARGET_FIELDS)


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

    # Optional (the plant-verified look-ahead, cosim.lookahead.verify): a plant whose
    # ``can_save_state`` is true has ``save_state()`` (every slave's state into one slot)
    # and ``restore_state()`` (back to it, as often as needed).


def check_outputs(k: int, t: float, own: np.ndarray, x: list[float], targets: np.ndarray) -> None:
    """Raise RunError if the plant's outputs at step ``k`` (``own``, ``x`` = ``own`` as a
    list, ``targets``) are not all finite: the master's check after every read."""
    # A finite sum means every term is finite (nan and inf propagate); for a few
    # targets, summing a list is faster than numpy's sum.
    n_t = len(targets)
    if math.isfinite(sum(x)) and (
        not n_t
        or math.isfinite(sum(targets.ravel().tolist()) if n_t <= 8 else float(targets.sum()))
    ):
        return
    bad = [name for name, val in zip(OWN_ROLES, own, strict=True) if not math.isfinite(val)]
    raise RunError(
        f"the plant returned non-finite outputs at step {k} "
        f"(t = {t:.6f} s): {', '.join(bad) or 'target states'}"
    )


def builtin_parameters(scn: Scenario) -> dict[str, float | bool | int | str]:
    """Parameters of the built-in plant FMU for a scenario (SI)."""
    v = scn.velocity
    speed = float(np.linalg.norm(v))
    params: dict[str, float | bool | int | str] = {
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
        track = None if t.track is None else plant_model.track_text(t.track)
        params.update(
            target_parameters(k, t.position, t.velocity, t.manoeuvres, t.semi_axes, track)
        )
    return params


def target_parameters(
    k: int, position, velocity, manoeuvres=(), semi_axes=None, track: str | None = None
) -> dict[str, float | bool | int | str]:
    """The built-in plant's parameters of target slot ``k``: it flies from ``position`` (m)
    at ``velocity`` (m/s) with ``manoeuvres`` (:class:`plant.model.Manoeuvre`), or its
    ``track`` text; ``semi_axes`` (m) of its region (None: the slot's defaults)."""
    params: dict[str, float | bool | int | str] = {f"target{k}_active": True}
    for axis, i in (("x", 0), ("y", 1), ("z", 2)):
        params[f"target{k}_{axis}0"] = float(position[i])
        params[f"target{k}_v{axis}0"] = float(velocity[i])
    if semi_axes is not None:
        for name, i in (("a", 0), ("b", 1), ("c", 2)):
            params[f"target{k}_{name}"] = float(semi_axes[i])
    if track is not None:
        params[f"target{k}_track"] = track
    if manoeuvres:  # none: the slot's defaults, constant velocity
        params[f"target{k}_manoeuvres"] = len(manoeuvres)
        for j, m in enumerate(manoeuvres, start=1):
            params[f"target{k}_m{j}_at"] = m.at_s
            params[f"target{k}_m{j}_turn_rate"] = m.turn_rate
            params[f"target{k}_m{j}_vertical_rate"] = m.vertical_rate
            params[f"target{k}_m{j}_accel"] = m.accel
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

    def last_read(self) -> tuple[np.ndarray, np.ndarray]:
        """The own and target views `read` returned last: of the slave's output buffer,
        which the compiled loop (cosim.kernel) refills and checks itself."""
        return self._own, self._targets

    def write(self, phi_com: float, theta_com: float) -> None:
        self.slave.write((phi_com, theta_com))

    def do_step(self, t: float, h: float) -> None:
        self.slave.do_step(t, h)

    @property
    def can_save_state(self) -> bool:
        """Whether the slave can save and restore its state (cosim.lookahead.verify)."""
        return bool(getattr(self.slave, "can_save_state", False))

    def save_state(self) -> None:
        self.slave.save_state()

    def restore_state(self) -> None:
        self.slave.restore_state()

    #: When set (studies: one plant per worker for many runs), :meth:`terminate` ends
    #: the run but keeps the slave's instance, which the next :meth:`setup` resets
    #: instead of loading and instantiating the FMU again; :meth:`close` frees it.
    keep_instance: bool = False

    def terminate(self) -> None:
        end_run = getattr(self.slave, "end_run", None)
        if self.keep_instance and end_run is not None:
            end_run()
        else:
            self.slave.terminate()

    def close(self) -> None:
        """Free the slave's instance (also one kept with ``keep_instance``)."""
        self.slave.terminate()

    @property
    def slaves(self) -> tuple[Slave, ...]:
        """The slaves this plant steps (one)."""
        return (self.slave,)


def builtin_fmu(fmi_version: int) -> pathlib.Path:
    """The built-in plant FMU from the cache, built now if it is not there; a RunError
    that says why when it cannot be built (no usable C compiler and nothing cached, a
    failed compilation): a compiler is needed only when the FMU is not cached."""
    from plant.build import PlantBuildError, build_fmu

    try:
        return build_fmu(fmi_version=fmi_version)
    except PlantBuildError as exc:
        raise RunError(
            f"the built-in plant FMU (FMI {fmi_version}) cannot be built: {exc}"
        ) from None
    except OSError as exc:
        where = exc.filename or "the FMU cache"
        raise RunError(
            f"the built-in plant FMU (FMI {fmi_version}) cannot be built: {where}: "
            f"{exc.strerror or exc}"
        ) from None


def sha256_of(path: pathlib.Path) -> str:
    """SHA-256 of a file, hex."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            digest.update(block)
    return digest.hexdigest()
