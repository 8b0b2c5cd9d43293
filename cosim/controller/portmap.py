"""Controller maps: fly an external controller FMU through the roles the master exchanges.

The mirror of a plant's port map (:mod:`cosim.slaves.portmap`, same ``{var, unit}`` /
``{vars, unit}`` ports, units and frames): the master *writes* the own state and the
target reports to the controller's inputs every step and *reads* its commands, and
optionally its guidance status and desired direction, from its outputs.

.. code-block:: yaml

    kind: controller               # tells it from a plant map (or: a 'commands' key)
    frame: ENU                     # ENU (default) or NED; heading_convention as for plants
    ownship:                       # inputs; every role optional
      position:  {vars: [x, y, z], unit: m}
      velocity:  {vars: [vx, vy, vz], unit: m/s}
      heading:   {var: psi, unit: rad}
      pitch:     {var: theta, unit: rad}       # flight-path angle
      bank:      {var: phi, unit: rad}
      horizontal_speed: {var: V_H, unit: m/s}
    commands:                      # outputs; required
      bank_cmd:  {var: phi_com, unit: rad}
      pitch_cmd: {var: theta_com, unit: rad}
    guidance:                      # outputs; optional (logged on /guidance)
      status: status               # an Integer output, codes as guidance.flight.STATUS_CODES
      direction: {vars: [dir_x, dir_y, dir_z]}
    targets:                       # one slot per scenario target, in order (inputs);
                                   # leave it out for a controller that takes none
      - position: {vars: [target1_x, target1_y, target1_z], unit: m}
        velocity: {vars: [target1_vx, target1_vy, target1_vz], unit: m/s}
        known: target1_known       # a Boolean input: guidance may use the slot
    parameters: {delay_steps: 0}   # fixed values, set before initialisation
    status_codes: {0: clear, 1: avoiding}   # optional: the FMU's own codes

The full format is in docs/controller-fmu.md; `cosim.slaves.portmap.map_kind` tells a
plant map from a controller map (``kind``, else the top-level keys).
"""

from __future__ import annotations

import pathlib
from dataclasses import dataclass
from typing import Any, ClassVar, Literal

import yaml
from pydantic import Field, ValidationError, field_validator

from cosim.errors import InputError
from cosim.inputs import load_yaml, read_input_text
from cosim.slaves.portmap import RolePorts, Scalar, StrictModel, Vector, validation_problems
from guidance.flight import STATUS_CODES

__all__ = [
    "COMMAND_ROLES",
    "INPUT_ROLES",
    "CommandPorts",
    "ControllerMap",
    "ControllerMapSpec",
    "ControllerTargetPorts",
    "GuidancePorts",
    "StatePorts",
    "load_controller_map",
    "parse_controller_map",
]

#: dimension of every role the master writes (controller inputs)
INPUT_ROLES = {
    "position": "length",
    "velocity": "speed",
    "heading": "angle",
    "pitch": "angle",
    "bank": "angle",
    "horizontal_speed": "speed",
}
#: dimension of every command the master reads (controller outputs)
COMMAND_ROLES = {"bank_cmd": "angle", "pitch_cmd": "angle"}


class StatePorts(RolePorts):
    """The own state the master writes to the controller (all optional)."""

    roles = INPUT_ROLES
    position: Vector | None = None
    velocity: Vector | None = None
    heading: Scalar | None = None
    pitch: Scalar | None = None
    bank: Scalar | None = None
    horizontal_speed: Scalar | None = None


class CommandPorts(RolePorts):
    """The commands the master reads from the controller."""

    roles = COMMAND_ROLES
    bank_cmd: Scalar
    pitch_cmd: Scalar


class GuidancePorts(StrictModel):
    """Optional guidance outputs: an Integer status code and the desired direction."""

    status: Scalar | None = None
    direction: Vector | None = None

    @field_validator("direction")
    @classmethod
    def _no_unit(cls, value: Vector | None) -> Vector | None:
        if value is not None and any(u is not None for u in value.units()):
            raise ValueError("the direction is a unit vector: give no unit")
        return value

    @field_validator("status")
    @classmethod
    def _no_status_unit(cls, value: Scalar | None) -> Scalar | None:
        if value is not None and value.unit is not None:
            raise ValueError("the status is an Integer code: give no unit")
        return value


class ControllerTargetPorts(RolePorts):
    """One target slot: the report (position, velocity) and its known flag."""

    roles: ClassVar[dict[str, str]] = {"position": "length", "velocity": "speed"}
    position: Vector
    velocity: Vector
    known: Scalar | None = None

    @field_validator("known")
    @classmethod
    def _no_unit(cls, value: Scalar | None) -> Scalar | None:
        if value is not None and value.unit is not None:
            raise ValueError("known is a Boolean flag: give no unit")
        return value


ParamValue = bool | int | float


class ControllerMapSpec(StrictModel):
    """A controller map file."""

    kind: Literal["controller"] = "controller"
    frame: Literal["ENU", "NED"] = "ENU"
    heading_convention: Literal["east_ccw", "north_cw"] | None = None
    ownship: StatePorts = Field(default_factory=StatePorts)
    commands: CommandPorts
    guidance: GuidancePorts = Field(default_factory=GuidancePorts)
    # None: the controller takes no target reports; a list: one slot per scenario target
    targets: list[ControllerTargetPorts] | None = Field(default=None, max_length=16)
    parameters: dict[str, ParamValue] = Field(default_factory=dict)
    status_codes: dict[int, str] = Field(default_factory=lambda: dict(_DEFAULT_NAMES))

    @field_validator("status_codes")
    @classmethod
    def _names(cls, value: dict[int, str]) -> dict[int, str]:
        bad = sorted({v for v in value.values() if v not in STATUS_CODES})
        if bad:
            raise ValueError(
                f"unknown status name(s) {', '.join(bad)}; accepted: {', '.join(STATUS_CODES)}"
            )
        return value


_DEFAULT_NAMES = {code: name for name, code in STATUS_CODES.items()}


@dataclass(frozen=True)
class ControllerMap:
    """A validated controller map and where it came from."""

    spec: ControllerMapSpec
    path: pathlib.Path | None
    source: str

    @property
    def origin(self) -> str:
        return str(self.path) if self.path is not None else "<controller map>"


def parse_controller_map(
    text: str | dict[str, Any], *, origin: str = "<controller map>", path=None
) -> ControllerMap:
    """Validate a controller map (YAML text or a mapping).

    Raises
    ------
    cosim.errors.InputError
        Naming the map file, the key (and its line) and what is accepted, for every
        problem at once.
    """
    node = None
    if isinstance(text, str):  # the bounded loader every input uses (cosim.inputs)
        source = text
        data, node = load_yaml(text, origin)
    else:
        data = text
        source = yaml.safe_dump(text, sort_keys=False)
    if not isinstance(data, dict):
        raise InputError(
            f"{origin}: a controller map must be a YAML mapping (kind, frame, ownship, "
            f"commands, guidance, targets, parameters), got {type(data).__name__}"
        )
    try:
        spec = ControllerMapSpec.model_validate(data)
    except ValidationError as exc:
        problems = validation_problems(exc, node, ControllerMapSpec)
        if len(problems) == 1:
            raise InputError(f"{origin}: {problems[0]}") from None
        body = "\n".join(f"  - {p}" for p in problems)
        raise InputError(f"{origin}: {len(problems)} problems:\n{body}") from None
    return ControllerMap(spec=spec, path=path, source=source)


def load_controller_map(path: str | pathlib.Path) -> ControllerMap:
    """Load and validate a controller map file (format in docs/controller-fmu.md)."""
    path = pathlib.Path(path)
    text = read_input_text(path, "controller map")
    return parse_controller_map(text, origin=str(path), path=path)
