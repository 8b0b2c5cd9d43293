"""Port maps: fly a third-party plant FMU through the roles the master needs.

The master speaks roles, in SI units and the project's frame (x east, y north, z up;
heading from +x, counter-clockwise; see :mod:`cosim.slaves.base`). A port map is a YAML
file that says which variable of an FMU plays each role, in which unit and frame:

.. code-block:: yaml

    frame: NED                      # ENU (default) or NED
    ownship:
      bank_cmd:  {var: bank_cmd_deg, unit: deg}
      pitch_cmd: {var: pitch_cmd_deg, unit: deg}
      position:  {vars: [pos_north_ft, pos_east_ft, pos_down_ft], unit: ft}
      velocity:  {vars: [vel_north_kt, vel_east_kt, vel_down_fpm], unit: [kt, kt, ft/min]}
      heading:   {var: heading_deg, unit: deg}
      bank:      {var: bank_deg, unit: deg}
      pitch:     {var: pitch_deg, unit: deg}
    initial: ...                    # the scenario's start state -> FMU parameters
    dynamics: ...                   # the scenario's lags and sub-step -> FMU parameters
    parameters: {mass_kg: 25.0}     # fixed values
    targets: builtin                # or FMUs mapped to target roles

The shared parts (ports, units, frames) are in :mod:`cosim.portschema`. The full
format is in docs/byo-fmu.md. Conversions are a gather,
a scale and an offset applied to the slave's output buffer once per step
(:mod:`cosim.slaves.system`), plus the axis swap and heading convention of the frame; commands
are converted on write.

Frames. ``ENU``: x east, y north, z up. ``NED``: x north, y east, z down. The heading
convention defaults to the frame's (``east_ccw`` for ENU: from +x, counter-clockwise;
``north_cw`` for NED: from north, clockwise, psi_ENU = pi/2 - psi_NED) and may be set
with ``heading_convention``. Positive bank turns towards increasing heading, so a
``north_cw`` bank (right wing down positive) is the negative of the master's. Pitch and
flight-path angle are positive nose up / climbing in every frame.
"""

from __future__ import annotations

import dataclasses
import hashlib
import pathlib
from dataclasses import dataclass
from typing import Annotated, Any, Literal

import yaml
from pydantic import Field, ValidationError, field_validator, model_validator

from cosim.errors import InputError
from cosim.inputs import load_yaml, read_input_text
from cosim.portschema import (
    RolePorts,
    Scalar,
    StrictModel,
    Vector,
    map_kind,
    validation_problems,
)

__all__ = [
    "DYNAMICS_ROLES",
    "INITIAL_ROLES",
    "INPUT_ROLES",
    "OWN_ROLES",
    "TARGET_ROLES",
    "DynamicsPorts",
    "InitialPorts",
    "MapSpec",
    "OwnPorts",
    "PortMap",
    "TargetInitialPorts",
    "TargetPorts",
    "TargetSource",
    "load_port_map",
    "parse_port_map",
    "replace_targets",
    "role_conflicts",
    "target_counts",
]


# --------------------------------------------------------------------------- roles

#: dimension of every role, by section
OWN_ROLES = {
    "bank_cmd": "angle",
    "pitch_cmd": "angle",
    "position": "length",
    "velocity": "speed",
    "heading": "angle",
    "flight_path": "angle",
    "speed": "speed",
    "bank": "angle",
    "pitch": "angle",
}
INPUT_ROLES = ("bank_cmd", "pitch_cmd")
INITIAL_ROLES = {k: OWN_ROLES[k] for k in OWN_ROLES if k not in INPUT_ROLES}
DYNAMICS_ROLES = {"tau_bank": "time", "tau_pitch": "time", "max_substep": "time"}
TARGET_ROLES = {"position": "length", "velocity": "speed"}


class OwnPorts(RolePorts):
    """The own-UAV roles: commands in, state out."""

    roles = OWN_ROLES
    bank_cmd: Scalar
    pitch_cmd: Scalar
    position: Vector
    velocity: Vector | None = None
    heading: Scalar | None = None
    flight_path: Scalar | None = None
    speed: Scalar | None = None
    bank: Scalar
    pitch: Scalar

    @model_validator(mode="after")
    def _velocity_or_polar(self) -> OwnPorts:
        polar = (self.heading, self.flight_path, self.speed)
        if self.velocity is None and any(p is None for p in polar):
            missing = [
                n
                for n, p in zip(("heading", "flight_path", "speed"), polar, strict=True)
                if p is None
            ]
            raise ValueError(
                "map the velocity: either 'velocity' (three components) or all of "
                f"'heading', 'flight_path' and 'speed' (missing: {', '.join(missing)})"
            )
        return self


class InitialPorts(RolePorts):
    """FMU parameters that receive the scenario's start state."""

    roles = INITIAL_ROLES
    position: Vector | None = None
    velocity: Vector | None = None
    heading: Scalar | None = None
    flight_path: Scalar | None = None
    speed: Scalar | None = None
    bank: Scalar | None = None
    pitch: Scalar | None = None


class DynamicsPorts(RolePorts):
    """FMU parameters that receive the scenario's lags and RK4 sub-step."""

    roles = DYNAMICS_ROLES
    tau_bank: Scalar | None = None
    tau_pitch: Scalar | None = None
    max_substep: Scalar | None = None


class TargetInitialPorts(RolePorts):
    """FMU parameters that receive a scenario target's start state."""

    roles = TARGET_ROLES
    position: Vector | None = None
    velocity: Vector | None = None


class TargetPorts(RolePorts):
    """One scenario target from an FMU: its position and velocity."""

    roles = TARGET_ROLES
    position: Vector
    velocity: Vector
    initial: TargetInitialPorts | None = None


# strict: a quoted "2.0" is text, not a number, and a boolean is not a number
ParamValue = (
    Annotated[bool, Field(strict=True)]
    | Annotated[int, Field(strict=True)]
    | Annotated[float, Field(strict=True)]
)


class TargetSource(StrictModel):
    """Where some of the scenario's targets come from.

    ``fmu``: ``builtin`` (a second instance of the built-in plant with its own UAV
    disabled, carrying ``count`` targets, default: all that are left), ``same`` (the
    plant FMU itself) or a path to another FMU (relative to the map file). ``slots``
    maps one entry per target, in the scenario's order, for ``same`` and FMU files.
    """

    fmu: Annotated[str, Field(min_length=1)]
    fmi_version: Literal[2, 3] | None = None
    count: Annotated[int, Field(ge=1, le=16, strict=True)] | None = None
    frame: Literal["ENU", "NED"] | None = None
    heading_convention: Literal["east_ccw", "north_cw"] | None = None
    parameters: dict[str, ParamValue] = Field(default_factory=dict)
    slots: list[TargetPorts] = Field(default_factory=list)

    @model_validator(mode="after")
    def _consistent(self) -> TargetSource:
        if self.fmu == "builtin":
            if self.slots:
                raise ValueError(
                    "the built-in plant's target slots are mapped already: give 'count', "
                    "not 'slots'"
                )
            if self.frame is not None or self.parameters:
                raise ValueError("'frame' and 'parameters' do not apply to fmu: builtin")
        else:
            if self.fmi_version is not None or self.count is not None:
                raise ValueError(
                    "'fmi_version' and 'count' apply to fmu: builtin only; map 'slots' instead"
                )
            if not self.slots:
                raise ValueError(
                    f"fmu: {self.fmu}: map each target in 'slots' (position and velocity)"
                )
            if self.fmu == "same" and (self.frame is not None or self.parameters):
                raise ValueError(
                    "fmu: same uses the map's own frame and parameters; "
                    "give 'frame' and 'parameters' at the top of the map"
                )
        return self


class MapSpec(StrictModel):
    """A port map file (``kind: plant`` may be given; controller maps are
    cosim.portschema's)."""

    kind: Literal["plant"] = "plant"
    frame: Literal["ENU", "NED"] = "ENU"
    heading_convention: Literal["east_ccw", "north_cw"] | None = None
    ownship: OwnPorts
    initial: InitialPorts | None = None
    dynamics: DynamicsPorts | None = None
    parameters: dict[str, ParamValue] = Field(default_factory=dict)
    check_start: Annotated[bool, Field(strict=True)] = True
    targets: list[TargetSource] = Field(default_factory=lambda: [TargetSource(fmu="builtin")])

    @field_validator("targets", mode="before")
    @classmethod
    def _targets_shorthand(cls, value: Any) -> Any:
        if value == "builtin":
            return [{"fmu": "builtin"}]
        if value in ("none", None):
            return []
        if isinstance(value, dict):
            return [value]
        return value


# --------------------------------------------------------------------------- loading


@dataclass(frozen=True)
class PortMap:
    """A validated port map and where it came from."""

    spec: MapSpec
    path: pathlib.Path | None
    source: str

    @property
    def origin(self) -> str:
        return str(self.path) if self.path is not None else "<map>"

    @property
    def base(self) -> pathlib.Path:
        """Folder that relative FMU paths in the map are relative to."""
        return self.path.parent if self.path is not None else pathlib.Path.cwd()

    def sha256(self) -> str:
        return hashlib.sha256(self.source.encode()).hexdigest()


def parse_port_map(
    text: str | dict[str, Any], *, origin: str = "<map>", path: pathlib.Path | None = None
) -> PortMap:
    """Validate a port map (YAML text or a mapping).

    Raises
    ------
    cosim.errors.InputError
        Naming the map file, the key (and its line) and what is accepted, for every
        problem at once.
    """
    node = None
    if isinstance(text, str):
        source = text
        data, node = load_yaml(text, origin)
    else:
        data = text
        source = yaml.safe_dump(text, sort_keys=False)
    if not isinstance(data, dict):
        raise InputError(
            f"{origin}: a port map must be a YAML mapping (frame, ownship, initial, "
            f"dynamics, parameters, targets), got {type(data).__name__}"
        )
    if map_kind(data) == "controller":
        raise InputError(
            f"{origin}: this is a controller map (kind: controller, or a commands/guidance "
            "key): give it as controller.map, not plant.map"
        )
    try:
        spec = MapSpec.model_validate(data)
    except ValidationError as exc:
        problems = validation_problems(exc, node, MapSpec)
        if len(problems) == 1:
            raise InputError(f"{origin}: {problems[0]}") from None
        body = "\n".join(f"  - {p}" for p in problems)
        raise InputError(f"{origin}: {len(problems)} problems:\n{body}") from None
    return PortMap(spec=spec, path=path, source=source)


def _quantity(key: str) -> tuple[str, str]:
    """What a map key stands for, whichever section names it: ``ownship.speed.var`` and
    ``initial.speed.var`` are both the speed (a constant-speed parameter is set and read
    back), and pitch is the flight-path angle for a point-mass model."""
    *head, role, comp = key.split(".")
    role = "flight_path" if role == "pitch" else role
    slot = ".".join(h for h in head if h.startswith("slots[") or h.startswith("targets["))
    return f"{slot}.{role}", comp


def _port_keys(section: str, ports: Any) -> list[tuple[str, str]]:
    if ports is None:
        return []
    out = []
    for role, port in ports.ports().items():
        if isinstance(port, Vector):
            out += [(f"{section}.{role}.vars[{j}]", v) for j, v in enumerate(port.vars)]
        elif isinstance(port, Scalar):
            out.append((f"{section}.{role}.var", port.var))
    return out


def _slot_keys(src: TargetSource, i: int) -> list[tuple[str, str]]:
    out = []
    for k, slot in enumerate(src.slots):
        base = f"targets[{i}].slots[{k}]"
        out += _port_keys(base, slot)
        out += _port_keys(f"{base}.initial", slot.initial)
    return out


def _conflicts(entries: list[tuple[str, str]]) -> list[str]:
    by_var: dict[str, list[str]] = {}
    for key, var in entries:
        by_var.setdefault(var, []).append(key)
    out = []
    for var, keys in by_var.items():
        if len({_quantity(k) for k in keys}) < 2:
            continue
        out.append(
            f"{keys[1]}: '{var}' is also {', '.join(keys[:1] + keys[2:])}; a variable plays "
            "one role (an output and the parameter that sets its start may share one, and "
            "pitch and flight_path may)"
        )
    return out


def role_conflicts(spec: MapSpec) -> list[str]:
    """Variables a map gives two roles (an input read back as a state, a parameter set
    to two values, one output for two components), per FMU; one problem per variable."""
    entries = _port_keys("ownship", spec.ownship)
    entries += _port_keys("initial", spec.initial)
    entries += _port_keys("dynamics", spec.dynamics)
    entries += [(f"parameters.{name}", name) for name in spec.parameters]
    problems = []
    for i, src in enumerate(spec.targets):
        if src.fmu == "same":
            entries += _slot_keys(src, i)
        elif src.fmu != "builtin":  # another FMU: its own variables
            own = _slot_keys(src, i) + [
                (f"targets[{i}].parameters.{name}", name) for name in src.parameters
            ]
            problems += _conflicts(own)
    return _conflicts(entries) + problems


def load_port_map(path: str | pathlib.Path) -> PortMap:
    """Load and validate a port map file (format in docs/byo-fmu.md)."""
    path = pathlib.Path(path)
    text = read_input_text(path, "port map")
    return parse_port_map(text, origin=str(path), path=path)


def target_counts(pmap: PortMap, n_targets: int) -> list[int]:
    """How many scenario targets each target source carries, in the map's order.

    A ``builtin`` source without ``count`` takes the targets the other sources leave.

    Raises
    ------
    cosim.errors.InputError
        If the sources do not carry exactly the scenario's targets.
    """
    sources = pmap.spec.targets
    fixed = [
        None if (s.fmu == "builtin" and s.count is None) else (s.count or len(s.slots))
        for s in sources
    ]
    open_ = [i for i, c in enumerate(fixed) if c is None]
    given = sum(c for c in fixed if c is not None)
    counts = [c if c is not None else max(n_targets - given, 0) for c in fixed]
    if len(open_) > 1 or sum(counts) != n_targets:
        listed = ", ".join(
            f"{s.fmu}: {'rest' if c is None else c}" for s, c in zip(sources, fixed, strict=True)
        )
        why = (
            "only one built-in source may leave out 'count'"
            if len(open_) > 1
            else "map one slot per scenario target, in the scenario's order"
        )
        raise InputError(
            f"{pmap.origin}: targets: the map provides {given} target(s) "
            f"({listed or 'no source'}) but the scenario has {n_targets}; {why}"
        )
    return counts


def replace_targets(scn: Any, first: int, count: int) -> Any:
    """The scenario with only targets ``first .. first + count - 1`` (for a builtin source)."""
    return dataclasses.replace(scn, targets=tuple(scn.targets[first : first + count]))
