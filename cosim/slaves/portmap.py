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

The full format is in docs/byo-fmu.md. Conversions are a gather,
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
import math
import pathlib
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cosim.errors import InputError
from cosim.inputs import load_yaml, read_input_text
from cosim.scenario import describe_error, yaml_line

__all__ = [
    "CONTROLLER_KEYS",
    "DEG",
    "DYNAMICS_ROLES",
    "FT",
    "INITIAL_ROLES",
    "INPUT_ROLES",
    "KINDS",
    "OWN_ROLES",
    "SI_UNIT",
    "TARGET_ROLES",
    "UNITS",
    "UNIT_ALIASES",
    "DynamicsPorts",
    "Frame",
    "InitialPorts",
    "MapSpec",
    "OwnPorts",
    "PortMap",
    "RolePorts",
    "Scalar",
    "StrictModel",
    "TargetInitialPorts",
    "TargetPorts",
    "TargetSource",
    "Vector",
    "factors",
    "fmu_unit",
    "frame_of",
    "load_port_map",
    "map_kind",
    "parse_port_map",
    "replace_targets",
    "resolve_fmu",
    "role_conflicts",
    "target_counts",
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
    cosim.controller.portmap's)."""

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


#: the kinds of map: a plant's port map, or a controller map (cosim.controller.portmap)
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


def _where(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif not str(item)[:1].isupper() and item not in ("function-after", "function-before"):
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "(top level)"


def validation_problems(
    exc: ValidationError, node: Any, root: type[BaseModel] | None = None
) -> list[str]:
    """One line per problem of a map that failed validation against ``root`` (default
    the plant map, `MapSpec`): the key, its YAML line when ``node`` is given, the text."""
    root = MapSpec if root is None else root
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
        problems = validation_problems(exc, node)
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
