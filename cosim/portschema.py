"""The port schema: how a map names an FMU's variables, for plants and controllers alike.

A plant's port map (:mod:`cosim.slaves.portmap`) and a controller map (this module's
second half) are both YAML files of ports, ``{var: NAME, unit: UNIT}`` for one variable
and ``{vars: [A, B, C], unit: U or [U, U, U]}`` for three in the map's frame. This module
holds what both share (units, ports, frames, the error lines of a map that fails its
schema, telling the two kinds apart) and the controller map, so the FMU side
(``cosim.slaves``) and the controller seam (``cosim.controller``) both import it and
neither imports the other's schema.

Controller maps: fly an external controller FMU through the roles the master exchanges.
The master *writes* the own state and the target reports to the controller's inputs
every step and *reads* its commands, and optionally its guidance status and desired
direction, from its outputs.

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

The full format is in docs/controller-fmu.md; :func:`map_kind` tells a plant map from a
controller map (``kind``, else the top-level keys).
"""

from __future__ import annotations

import math
import pathlib
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cosim.errors import InputError
from cosim.inputs import describe_error, load_yaml, read_input_text, yaml_line
from guidance.flight import STATUS_CODES

__all__ = [
    "COMMAND_ROLES",
    "CONTROLLER_INPUT_ROLES",
    "CONTROLLER_KEYS",
    "DEG",
    "FT",
    "KINDS",
    "SI_UNIT",
    "UNITS",
    "UNIT_ALIASES",
    "CommandPorts",
    "ControllerMap",
    "ControllerMapSpec",
    "ControllerTargetPorts",
    "Frame",
    "GuidancePorts",
    "RolePorts",
    "Scalar",
    "StatePorts",
    "StrictModel",
    "Vector",
    "factors",
    "fmu_unit",
    "frame_of",
    "load_controller_map",
    "map_kind",
    "parse_controller_map",
    "resolve_fmu",
    "unit_of",
    "validation_problems",
]


# --------------------------------------------------------------------------- units

DEG = math.pi / 180.0
FT = 0.3048

#: Units a map may declare, per dimension: name -> factor to SI.
UNITS: dict[str, dict[str, float]] = {
    "angle": {"rad": 1.0, "deg": DEG},
    "length": {"m": 1.0, "ft": FT, "km": 1000.0, "nmi": 1852.0},
    "speed": {
        "m/s": 1.0,
        "kt": 1852.0 / 3600.0,
        "ft/min": FT / 60.0,
        "ft/s": FT,
        "km/h": 1.0 / 3.6,
    },
    "time": {"s": 1.0, "ms": 1e-3},
}
SI_UNIT = {"angle": "rad", "length": "m", "speed": "m/s", "time": "s"}

#: Other spellings of the same units, as FMUs declare them.
UNIT_ALIASES = {
    "degree": "deg",
    "degrees": "deg",
    "radian": "rad",
    "meter": "m",
    "metre": "m",
    "foot": "ft",
    "feet": "ft",
    "knot": "kt",
    "knots": "kt",
    "kn": "kt",
    "kts": "kt",
    "fpm": "ft/min",
    "m.s-1": "m/s",
    "mps": "m/s",
    "ft/sec": "ft/s",
    "sec": "s",
}

# SI base-unit exponents (FMI BaseUnit) of each dimension
_DIMENSION_OF_BASE = {
    (("rad", 1),): "angle",
    (("m", 1),): "length",
    (("m", 1), ("s", -1)): "speed",
    (("s", 1),): "time",
}


def unit_of(name: str) -> tuple[str, float] | None:
    """Dimension and factor to SI of a unit name (aliases allowed), or None."""
    name = UNIT_ALIASES.get(name, name)
    for dim, table in UNITS.items():
        if name in table:
            return dim, table[name]
    return None


def fmu_unit(var: Any, unit_definitions: list[Any]) -> tuple[str | None, str | None, float | None]:
    """What unit an FMU declares for a variable: (name, dimension, factor to SI).

    The unit is the variable's own or its declared type's. Its meaning comes from the
    FMU's UnitDefinitions (BaseUnit exponents and factor) when given there, else from
    the name; a unit that is neither has dimension and factor None.
    """
    name = var.unit or (var.declaredType.unit if var.declaredType is not None else None)
    if not name:
        return None, None, None
    for u in unit_definitions:
        if u.name == name and u.baseUnit is not None:
            b = u.baseUnit
            exps = tuple(
                (k, getattr(b, k))
                for k in ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
                if getattr(b, k)
            )
            dim = _DIMENSION_OF_BASE.get(exps)
            if dim is not None and not b.offset:
                return name, dim, float(b.factor)
    known = unit_of(name)
    if known is not None:
        return name, known[0], known[1]
    return name, None, None


class StrictModel(BaseModel):
    """A frozen pydantic model that refuses unknown keys (every map section)."""

    model_config = ConfigDict(extra="forbid", frozen=True)


def _shorthand(value: Any, key: str) -> Any:
    # `role: name` / `role: [a, b, c]` mean the variable(s) in SI units
    if isinstance(value, str):
        return {"var": value} if key == "var" else value
    if isinstance(value, list):
        return {"vars": value}
    return value


class Scalar(StrictModel):
    """One variable: ``{var: NAME, unit: UNIT}`` (unit default: SI)."""

    var: Annotated[str, Field(min_length=1)]
    unit: str | None = None

    @model_validator(mode="before")
    @classmethod
    def _short(cls, value: Any) -> Any:
        return _shorthand(value, "var")

    def units(self) -> tuple[str | None, ...]:
        return (self.unit,)

    def names(self) -> tuple[str, ...]:
        return (self.var,)


class Vector(StrictModel):
    """Three variables in the map's frame: ``{vars: [A, B, C], unit: U or [U, U, U]}``."""

    vars: Annotated[list[Annotated[str, Field(min_length=1)]], Field(min_length=3, max_length=3)]
    unit: str | Annotated[list[str], Field(min_length=3, max_length=3)] | None = None

    @model_validator(mode="before")
    @classmethod
    def _short(cls, value: Any) -> Any:
        return _shorthand(value, "vars")

    def units(self) -> tuple[str | None, ...]:
        if isinstance(self.unit, list):
            return tuple(self.unit)
        return (self.unit,) * 3

    def names(self) -> tuple[str, ...]:
        return tuple(self.vars)


def _check_units(port: Scalar | Vector | None, dim: str) -> None:
    if port is None:
        return
    for u in port.units():
        if u is None:
            continue
        known = unit_of(u)
        if known is None or known[0] != dim:
            raise ValueError(
                f"unit '{u}' is not a unit of {dim} "
                f"(accepted: {', '.join(UNITS[dim])}; default {SI_UNIT[dim]})"
            )


class RolePorts(StrictModel):
    """A map section of ports, each checked against its role's dimension (``roles``)."""

    roles: ClassVar[dict[str, str]] = {}

    @field_validator("*")
    @classmethod
    def _units(cls, value: Any, info: Any) -> Any:
        dim = cls.roles.get(info.field_name)
        if dim is not None and isinstance(value, Scalar | Vector):
            _check_units(value, dim)
        return value

    def ports(self) -> dict[str, Scalar | Vector]:
        """The roles that are mapped, by name."""
        return {k: v for k in type(self).model_fields if (v := getattr(self, k)) is not None}


def _where(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif not str(item)[:1].isupper() and item not in ("function-after", "function-before"):
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "(top level)"


def validation_problems(exc: ValidationError, node: Any, root: type[BaseModel]) -> list[str]:
    """One line per problem of a map that failed validation against ``root`` (the plant
    map's or the controller map's spec): the key, its YAML line when ``node`` is given,
    the text."""
    out = []
    seen = set()
    for err in exc.errors():
        loc = tuple(x for x in err["loc"] if not (isinstance(x, str) and x[:1].isupper()))
        where = _where(loc)
        # a union's failed branches repeat the same key; keep the first message per key
        text = describe_error(err, root)
        if (where, text) in seen:
            continue
        seen.add((where, text))
        line = yaml_line(node, loc) if node is not None else None
        at = f" (line {line})" if line else ""
        out.append(f"{where}{at}: {text}")
    return out


#: the kinds of map: a plant's port map (cosim.slaves.portmap), or a controller map
KINDS = ("plant", "controller")
#: top-level keys only a controller map has
CONTROLLER_KEYS = ("commands", "guidance", "status_codes")


def map_kind(data: Any) -> str:
    """``plant`` or ``controller``: the ``kind`` key, else a controller-only top-level key
    (``commands``, ``guidance``, ``status_codes``) makes it a controller map.

    Raises
    ------
    cosim.errors.InputError
        ``kind`` is neither.
    """
    if not isinstance(data, dict):
        return "plant"
    kind = data.get("kind")
    if kind is None:
        return "controller" if any(k in data for k in CONTROLLER_KEYS) else "plant"
    if kind not in KINDS:
        raise InputError(f"kind: {kind!r} is not a map kind; accepted: {', '.join(KINDS)}")
    return str(kind)


# --------------------------------------------------------------------------- frames


@dataclass(frozen=True)
class Frame:
    """Axes and heading convention of an FMU, relative to the master's ENU frame.

    ``perm[i]``: which FMU component is ENU axis ``i``; ``sign[i]``: its sign.
    Heading: ``psi_ENU = heading_offset + heading_sign * psi_FMU``; bank:
    ``phi_ENU = heading_sign * phi_FMU`` (positive bank turns towards increasing heading).
    """

    name: str
    perm: tuple[int, int, int]
    sign: tuple[float, float, float]
    heading_sign: float
    heading_offset: float

    def heading_to_fmu(self, psi_enu: float) -> float:
        """Heading in the FMU's convention, radians, wrapped as the convention expects."""
        psi = (psi_enu - self.heading_offset) * self.heading_sign
        if self.heading_sign < 0:  # compass heading: [0, 2 pi)
            return psi % (2 * math.pi)
        return math.remainder(psi, 2 * math.pi)


def frame_of(name: str, heading_convention: str | None) -> Frame:
    """The Frame for ``ENU``/``NED`` and a heading convention (default: the frame's)."""
    conv = heading_convention or ("north_cw" if name == "NED" else "east_ccw")
    if name == "NED":
        perm, sign = (1, 0, 2), (1.0, 1.0, -1.0)
    else:
        perm, sign = (0, 1, 2), (1.0, 1.0, 1.0)
    if conv == "north_cw":
        return Frame(name, perm, sign, -1.0, math.pi / 2)
    return Frame(name, perm, sign, 1.0, 0.0)


def factors(port: Scalar | Vector, dim: str) -> tuple[float, ...]:
    """Factor to SI of each component of a port (unit default: SI)."""
    return tuple(1.0 if u is None else unit_of(u)[1] for u in port.units())  # type: ignore[index]


# --------------------------------------------------------------------------- the plant


def resolve_fmu(ref: str, base: pathlib.Path) -> pathlib.Path:
    """An FMU path from a map or scenario, relative to ``base``."""
    p = pathlib.Path(ref).expanduser()
    return p if p.is_absolute() else base / p


# --------------------------------------------------------------------------- controller maps

#: dimension of every role the master writes (controller inputs)
CONTROLLER_INPUT_ROLES = {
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

    roles = CONTROLLER_INPUT_ROLES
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
