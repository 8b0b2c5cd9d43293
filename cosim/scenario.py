"""Scenario files: YAML with units in the key names, validated once and converted to SI.

A scenario is loaded with :func:`load_scenario` (a file) or :func:`parse_scenario` (text
or a mapping) and comes back as a frozen :class:`Scenario` in SI units (m, m/s, s, rad).
Every problem is reported as :class:`cosim.errors.InputError` naming the file, the key
path (``targets[1].semi_axes_m``), the line where YAML knows it, what was wrong and what
is accepted. The format, with every key, unit and default, is documented in docs/scenario.md.

Beyond the per-key checks a scenario is refused when a key is given twice in one mapping
(YAML would keep the last silently); when the run would have more than ``MAX_STEPS``
steps; when a position exceeds ``MAX_LENGTH_M`` or a speed ``MAX_SPEED_MPS`` in
magnitude, or a semi-axis lies outside [``MIN_SEMI_AXIS_M``, ``MAX_LENGTH_M``]; when the
built-in plant's RK4 sub-step is too long for the lags (``max_substep_s <= 0.5 min(tau)``);
when the own UAV starts inside (or on) a target's ellipsoid; and, with guidance on, when
a target is at least as fast as the own UAV: guidance holds the own speed constant, so it
can promise to avoid only slower targets (with ``guidance.mode: off`` such a scenario runs).
"""

from __future__ import annotations

import copy
import difflib
import math
import pathlib
from dataclasses import dataclass, field
from typing import Annotated, Any, Literal

import numpy as np
import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

import guidance
from cosim import regions, traffic
from cosim import surveillance as sv
from cosim.errors import InputError
from cosim.inputs import (
    apply_overrides,
    describe_error,
    key_path,
    load_yaml,
    model_at,
    read_input_text,
    yaml_line,
)
from cosim.traffic import TRACK_ATTACHMENT, ManoeuvreSpec
from guidance.design import G
from guidance.prediction import Inflation
from plant.constants import MAX_MANOEUVRES
from plant.model import Manoeuvre

__all__ = [
    "MAX_LENGTH_M",
    "MAX_SPEED_MPS",
    "MAX_STEPS",
    "MAX_SUBSTEPS",
    "MAX_TIME_S",
    "MIN_SEMI_AXIS_M",
    "RESERVED_TARGET_NAMES",
    "TRACK_ATTACHMENT",
    "ControllerSpec",
    "DataLinkSpec",
    "GuidanceSpec",
    "LogSpec",
    "ManoeuvreSpec",
    "OwnshipSpec",
    "PlantSpec",
    "Scenario",
    "ScenarioSpec",
    "SimulationSpec",
    "Target",
    "TargetSpec",
    "TrackerSpec",
    "apply_overrides",
    "load_scenario",
    "parse_scenario",
    "predicted_entries",
]


# Relative tolerance for "a whole number of steps".
_WHOLE_TOL = 1e-9
# Most communication steps one run may have: the run keeps its trajectory in memory
# (about 40 bytes a step plus 24 a target), so a typo in a duration or a step must not
# turn into a run that fills the memory hours later.
MAX_STEPS = 10_000_000
# Largest position, semi-axis (m) or speed (m/s) accepted: far beyond any encounter, small
# enough that squares and products in guidance stay finite.
MAX_LENGTH_M = 1e9
MIN_SEMI_AXIS_M = 1e-3
MAX_SPEED_MPS = 1e6
# Latest simulated time a run may reach (start_s + duration_s, and every other time):
# about 31.7 years, far inside the log's uint64 nanoseconds (584 years) and where a
# float still resolves a microsecond.
MAX_TIME_S = 1e9
# Most RK4 sub-steps one communication step may take (step_s / plant.max_substep_s).
MAX_SUBSTEPS = 10_000

# Frame names the log's /tf uses for the own UAV and the fixed frame: a target of one of
# these names would give the scene two transforms of one frame, or world -> world.
RESERVED_TARGET_NAMES = frozenset({"uav", "world"})

# Numbers are strict: a boolean is not a number (YAML `true` would fly as 1) and a
# quoted "2.0" is text, not a number. Integers are accepted where floats are.
Number = Annotated[float, Field(strict=True)]
Vec3 = Annotated[list[Number], Field(min_length=3, max_length=3)]
Positive = Annotated[float, Field(gt=0, allow_inf_nan=False, strict=True)]
NonNegative = Annotated[float, Field(ge=0, allow_inf_nan=False, strict=True)]
Time = Annotated[float, Field(gt=0, le=MAX_TIME_S, allow_inf_nan=False, strict=True)]
TimeOrZero = Annotated[float, Field(ge=0, le=MAX_TIME_S, allow_inf_nan=False, strict=True)]
# An actuator lag: beyond 1000 s no aircraft, and the gain design overflows.
Lag = Annotated[float, Field(gt=0, le=1000.0, allow_inf_nan=False, strict=True)]
Flag = Annotated[bool, Field(strict=True)]


def _check_vector(value: list[float], name: str) -> None:
    if not all(math.isfinite(x) for x in value):
        raise ValueError("must be three finite numbers")
    limit, unit = (MAX_SPEED_MPS, "m/s") if name == "velocity_mps" else (MAX_LENGTH_M, "m")
    if name != "nominal_direction" and not all(abs(x) <= limit for x in value):
        raise ValueError(f"must be three numbers of magnitude at most {limit:g} {unit}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class PlantSpec(_Strict):
    fmu: str = "builtin"
    fmi_version: Literal[2, 3] = 2
    max_substep_s: Positive = 0.01
    map: str | None = None

    @model_validator(mode="after")
    def _map_needs_fmu_file(self) -> PlantSpec:
        if self.map is not None and self.fmu == "builtin":
            raise ValueError(
                f"'map' (a port map) applies to an FMU file (fmu: PATH), not to "
                f"fmu: {self.fmu}, whose variables the master knows already"
            )
        return self


class OwnshipSpec(_Strict):
    position_m: Vec3
    velocity_mps: Vec3
    tau_phi_s: Lag = 0.5
    tau_theta_s: Lag = 0.5
    bank_limit_deg: Annotated[float, Field(ge=0.1, lt=85, strict=True)] = 60.0
    pitch_limit_deg: Annotated[float, Field(ge=0.1, lt=90, strict=True)] = 45.0
    goal_m: Vec3 | None = None
    goal_capture_m: Positive | None = None
    nominal_direction: Vec3 | None = None

    @field_validator("position_m", "velocity_mps", "goal_m", "nominal_direction")
    @classmethod
    def _finite(cls, value: list[float] | None, info) -> list[float] | None:
        if value is not None:
            _check_vector(value, info.field_name)
        return value

    @model_validator(mode="after")
    def _checks(self) -> OwnshipSpec:
        speed = math.hypot(*self.velocity_mps)
        if speed <= 0:
            raise ValueError(
                "velocity_mps: own speed is zero; the model flies at constant speed > 0"
            )
        horizontal = math.hypot(self.velocity_mps[0], self.velocity_mps[1])
        if horizontal <= 1e-6 * speed:
            raise ValueError(
                "velocity_mps: purely vertical flight has no heading; give a horizontal component"
            )
        if self.goal_m is not None and self.nominal_direction is not None:
            raise ValueError("give goal_m or nominal_direction, not both")
        if self.goal_capture_m is not None and self.goal_m is None:
            raise ValueError("goal_capture_m needs goal_m")
        if self.nominal_direction is not None and math.hypot(*self.nominal_direction) == 0:
            raise ValueError("nominal_direction: must not be the zero vector")
        return self


class TargetSpec(_Strict):
    name: str | None = None
    position_m: Vec3 | None = None  # required unless track is given
    velocity_mps: Vec3 | None = None  # default [0, 0, 0]; none with a track
    semi_axes_m: Vec3
    appear_s: TimeOrZero = 0.0
    manoeuvres: Annotated[list[ManoeuvreSpec], Field(max_length=MAX_MANOEUVRES)] = Field(
        default_factory=list
    )

    @field_validator("manoeuvres")
    @classmethod
    def _increasing(cls, value: list[ManoeuvreSpec]) -> list[ManoeuvreSpec]:
        return traffic.check_increasing(value)

    track: Annotated[str, Field(min_length=1, strict=True)] | None = None
    report_errors: sv.ReportErrorsSpec | None = None
    # the region's axes (cosim.regions): fixed to ENU ("axes", the default), turning with
    # the target's velocity ("velocity"), or rotated by orientation_deg
    orientation: Literal["axes", "velocity"] = "axes"
    orientation_deg: Vec3 | None = None

    @field_validator("orientation_deg")
    @classmethod
    def _angles(cls, value: list[float] | None) -> list[float] | None:
        if value is not None:
            regions.check_angles(value)
        return value

    @model_validator(mode="after")
    def _one_orientation(self) -> TargetSpec:
        if self.orientation == "velocity" and self.orientation_deg is not None:
            raise ValueError(
                "give orientation: velocity or orientation_deg, not both (orientation_deg "
                "fixes the region's rotation; velocity turns it with the target)"
            )
        return self

    @field_validator("position_m", "velocity_mps")
    @classmethod
    def _finite(cls, value: list[float] | None, info) -> list[float] | None:
        if value is not None:
            _check_vector(value, info.field_name)
        return value

    @model_validator(mode="after")
    def _motion(self) -> TargetSpec:
        return traffic.check_motion(self)

    @field_validator("semi_axes_m")
    @classmethod
    def _positive(cls, value: list[float]) -> list[float]:
        if not all(math.isfinite(x) and MIN_SEMI_AXIS_M <= x <= MAX_LENGTH_M for x in value):
            raise ValueError(
                f"semi-axes must be three finite numbers > 0 (metres, from {MIN_SEMI_AXIS_M:g} "
                f"to {MAX_LENGTH_M:g})"
            )
        return value


class GuidanceSpec(_Strict):
    # bands: steer by the DAA bands (guidance.bands), the industry's baseline
    mode: Literal["exact", "paper", "bands", "off"] = "exact"
    rate_hz: Positive = 10.0
    look_ahead_s: Time = 120.0
    margin: Annotated[float, Field(ge=1.0, le=10.0, strict=True)] | Literal["auto"] = 1.05
    range_m: Annotated[float, Field(gt=0, le=MAX_LENGTH_M, strict=True)] | None = None
    # the plant-verified look-ahead (cosim.lookahead.verify); a bare YAML `off` is read as "off"
    verify: Literal["off", "plant", "model"] = "off"
    prediction: Literal["constant_velocity", "turning"] = "constant_velocity"
    # regions grown by each target's uncertainty: off, on (the default z-scores) or z-scores
    inflation: sv.InflationSpec | None = None

    _inflation = field_validator("inflation", mode="before")(staticmethod(sv.inflation_value))

    @field_validator("mode", "verify", mode="before")
    @classmethod
    def _yaml_off(cls, value: Any) -> Any:
        # YAML 1.1 reads a bare `off` as false; it means the mode "off" here.
        return "off" if value is False else value

    @model_validator(mode="after")
    def _bands_alone(self):
        if self.mode == "bands" and self.verify != "off":
            raise ValueError(
                f"verify: {self.verify} re-plans at other margins, which guidance.mode: bands "
                "has none of; use verify: off with mode bands (or mode exact or paper)"
            )
        return self


class TrackerSpec(_Strict):
    gains: str | None = None


class ControllerSpec(_Strict):
    fmu: Annotated[str, Field(min_length=1)]
    map: str | None = None


class DataLinkSpec(_Strict):
    preset: Literal[tuple(sv.PRESETS)] | None = None  # type: ignore[valid-type]
    rate_hz: Positive | None = None
    latency_s: TimeOrZero = 0.0
    extrapolate: Flag = True
    errors: sv.ReportErrorsSpec | None = None
    # every sigma times this (0: the preset's rate and latency without its errors)
    error_scale: Annotated[float, Field(ge=0, le=1e3, allow_inf_nan=False, strict=True)] = 1.0
    estimator: sv.EstimatorSpec | None = None

    _estimator = field_validator("estimator", mode="before")(staticmethod(sv.estimator_value))


class SimulationSpec(_Strict):
    step_s: Time = 0.01
    duration_s: Time
    start_s: TimeOrZero = 0.0
    step_timeout_s: Annotated[float, Field(ge=0.001, le=MAX_TIME_S, strict=True)] | None = None

    @model_validator(mode="after")
    def _end_in_range(self) -> SimulationSpec:
        if not self.start_s + self.duration_s <= MAX_TIME_S:
            raise ValueError(
                f"start_s + duration_s = {self.start_s + self.duration_s:g} s is past the "
                f"latest time a run may reach, {MAX_TIME_S:g} s (about 31 years)"
            )
        return self


class LogSpec(_Strict):
    dir: str = "logs"
    mcap: Flag = True
    scene_rate_hz: Positive = 5.0
    # chunk compression of the MCAP file (cosim.log.writer.write_options)
    compression: Literal["lz4", "zstd", "none"] = "lz4"


class ScenarioSpec(_Strict):
    name: str | None = None
    description: str = ""
    plant: PlantSpec = Field(default_factory=PlantSpec)
    ownship: OwnshipSpec
    targets: list[TargetSpec] = Field(default_factory=list, max_length=16)
    guidance: GuidanceSpec = Field(default_factory=GuidanceSpec)
    tracker: TrackerSpec = Field(default_factory=TrackerSpec)
    controller: ControllerSpec | None = None
    datalink: DataLinkSpec = Field(default_factory=DataLinkSpec)
    simulation: SimulationSpec
    log: LogSpec = Field(default_factory=LogSpec)
    seed: Annotated[int, Field(ge=0, le=2**63 - 1, strict=True)] = 0

    @model_validator(mode="after")
    def _one_tracker(self) -> ScenarioSpec:
        if self.controller is not None and self.tracker.gains is not None:
            raise ValueError(
                "tracker.gains applies to the built-in controller; with controller.fmu the "
                "controller FMU brings its own tracker: give one of them"
            )
        if self.controller is not None and self.guidance.inflation is not None:
            raise ValueError(
                "guidance.inflation: the built-in guidance grows the regions by the "
                "estimates' uncertainty; a controller FMU gets the estimates without it: "
                "with controller.fmu give guidance.inflation: off"
            )
        if self.controller is not None and self.guidance.verify != "off":
            raise ValueError(
                "guidance.verify: the look-ahead flies the built-in controller ahead; with "
                "controller.fmu give guidance.verify: off"
            )
        traffic.check_prediction(self)
        return self


# --------------------------------------------------------------------------- SI form


@dataclass(frozen=True)
class Target:
    """One target in SI units."""

    name: str
    position: np.ndarray
    velocity: np.ndarray
    semi_axes: np.ndarray
    appear_s: float
    manoeuvres: tuple[Manoeuvre, ...] = ()  # SI; none: constant velocity
    track: np.ndarray | None = None  # (n, 4) t, x, y, z or (n, 7) with vx, vy, vz; SI
    #: the region's orientation (cosim.regions): None (aligned with ENU), "velocity", or
    #: a fixed rotation (3, 3) whose columns are the semi-axes' directions
    orientation: str | np.ndarray | None = None


@dataclass(frozen=True)
class Scenario:
    """A validated scenario in SI units (m, m/s, s, rad); ``source`` is the YAML text."""

    name: str
    description: str
    path: pathlib.Path | None
    #: the YAML text, or the mapping it is dumped from when first asked for (`source`)
    yaml_source: str | dict[str, Any] = field(repr=False)
    # plant
    fmu: str
    fmi_version: int
    max_substep_s: float
    port_map: str | None
    # ownship
    position: np.ndarray
    velocity: np.ndarray
    tau_phi_s: float
    tau_theta_s: float
    bank_limit_rad: float
    pitch_limit_rad: float
    goal: np.ndarray | None
    goal_capture_m: float | None  # the goal counts as reached this close (None: no goal)
    nominal_direction: np.ndarray
    targets: tuple[Target, ...]
    # guidance
    guidance_mode: str
    guidance_rate_hz: float
    look_ahead_s: float
    margin: float | str
    range_m: float | None
    verify: str  # plant | model | off: the plant-verified look-ahead (cosim.lookahead.verify)
    # tracker
    gains_path: str | None
    # an external controller FMU in place of guidance and tracker (None: built in)
    controller_fmu: str | None
    controller_map: str | None
    # data link
    datalink_rate_hz: float | None
    datalink_latency_s: float
    datalink_extrapolate: bool
    # time
    step_s: float
    duration_s: float
    start_s: float
    step_timeout_s: float | None
    n_steps: int
    guidance_every: int
    datalink_every: int
    latency_steps: int
    # log
    log_dir: str
    log_mcap: bool
    scene_every: int
    log_compression: str
    seed: int
    spec: ScenarioSpec = field(repr=False)
    # the track files as read (targets[].track -> bytes), attached to the log
    track_files: dict[str, bytes] = field(default_factory=dict, repr=False)
    # surveillance (cosim.surveillance, cosim.estimation): one ReportErrors per target
    # (the link's, the target's own keys over it, times datalink.error_scale)
    report_errors: tuple[sv.ReportErrors, ...] = ()
    estimator: str = "off"  # off | kalman | imm
    estimator_noise: tuple[float, float] = (0.05, 0.02)  # q_h, q_v, m^2/s^3
    inflation: Inflation | None = None  # None: guidance avoids the true-size regions
    datalink_preset: str | None = None
    prediction: str = "constant_velocity"  # guidance.prediction (or "turning")

    @property
    def source(self) -> str:
        """The scenario's YAML text (what a log attaches as ``scenario.yaml``): as read,
        or dumped from the mapping it was given as, once, when first asked for (a study
        that writes no log never dumps its cases)."""
        src = self.yaml_source
        if not isinstance(src, str):
            src = yaml.safe_dump(src, sort_keys=False)
            object.__setattr__(self, "yaml_source", src)
        return src

    @property
    def noisy_link(self) -> bool:
        """True when some target's reports have errors or may be missed."""
        return any(e.noisy for e in self.report_errors)

    @property
    def speed(self) -> float:
        """Own constant speed V in m/s."""
        return float(np.linalg.norm(self.velocity))

    def time(self, k: int) -> float:
        """Simulated time of step ``k``: ``start_s + k * step_s`` (never a running sum)."""
        return self.start_s + k * self.step_s


# --------------------------------------------------------------------------- errors


def _model_at(loc: tuple[Any, ...]) -> type[BaseModel] | None:
    return model_at(ScenarioSpec, loc)


def _fail(origin: str, problems: list[str]) -> InputError:
    if len(problems) == 1:
        return InputError(f"{origin}: {problems[0]}")
    body = "\n".join(f"  - {p}" for p in problems)
    return InputError(f"{origin}: {len(problems)} problems:\n{body}")


# --------------------------------------------------------------------------- loading


def load_scenario(path: str | pathlib.Path) -> Scenario:
    """Load and validate a scenario file; return it in SI units.

    Parameters
    ----------
    path : str or pathlib.Path
        A YAML scenario file (format in docs/scenario.md).

    Raises
    ------
    cosim.errors.InputError
        If the file cannot be read, is not valid YAML, or any key is wrong; the message
        names the file, the key and its line.
    """
    path = pathlib.Path(path)
    text = read_input_text(path, "scenario")
    return parse_scenario(text, origin=str(path), path=path)


def parse_scenario(
    text: str | dict[str, Any],
    *,
    origin: str = "<scenario>",
    path: pathlib.Path | None = None,
    overrides: dict[str, Any] | None = None,
    track_files: dict[str, bytes] | None = None,
) -> Scenario:
    """Validate scenario text (or an already-parsed mapping) and convert it to SI.

    ``overrides`` maps dotted key paths (``ownship.tau_phi_s``, ``targets[0].appear_s``)
    to values applied before validation; sweeps use it. ``targets[].track`` files are
    read relative to the scenario file's folder (the working directory without ``path``),
    or taken from ``track_files`` (``targets[].track`` -> the file's bytes, as a log
    attaches them).
    """
    node = None
    if isinstance(text, str):
        source = text
        data, node = load_yaml(text, origin)
    else:
        data = text
        source = None  # the mapping, dumped if asked for (Scenario.source)
    if data is None:
        raise InputError(
            f"{origin}: the scenario is empty; it needs at least the sections ownship and "
            "simulation (see docs/scenario.md)"
        )
    if not isinstance(data, dict):
        raise InputError(
            f"{origin}: a scenario must be a YAML mapping of sections, got {type(data).__name__}"
        )
    if overrides:
        data = apply_overrides(data, overrides, origin=origin)
        source = data  # a deep copy of its own
        node = None
    elif source is None:
        source = copy.deepcopy(data)  # as given now, whatever the caller does with it
    try:
        spec = ScenarioSpec.model_validate(data)
    except ValidationError as exc:
        problems = []
        errors = exc.errors()
        # A misspelt required key gives "unknown key" and "missing" both: keep the first,
        # which names the line and the key meant.
        meant = set()
        for err in errors:
            if err["type"] == "extra_forbidden":
                model = _model_at(tuple(err["loc"]))
                valid = list(model.model_fields) if model else []
                for close in difflib.get_close_matches(str(err["loc"][-1]), valid, n=1):
                    meant.add((*tuple(err["loc"])[:-1], close))
        for err in errors:
            loc = tuple(err["loc"])
            if err["type"] == "missing" and loc in meant:
                continue
            line = yaml_line(node, loc) if node is not None else None
            at = f" (line {line})" if line else ""
            problems.append(f"{key_path(loc)}{at}: {describe_error(err, ScenarioSpec)}")
        raise _fail(origin, problems) from None
    return _to_si(spec, source=source, origin=origin, path=path, track_files=track_files)


def _whole(value: float, unit: float, what: str, origin: str) -> int:
    ratio = value / unit
    if not ratio <= MAX_STEPS:
        raise InputError(
            f"{origin}: {what} = {value:g} s is {ratio:.3g} steps of simulation.step_s = "
            f"{unit:g} s, over the limit of {MAX_STEPS:,} steps a run may have "
            "(shorten it or lengthen the step)"
        )
    n = round(ratio)
    if n < 1 or abs(n * unit - value) > _WHOLE_TOL * max(abs(value), unit):
        raise InputError(
            f"{origin}: {what} = {value:g} s is not a whole number of steps of "
            f"simulation.step_s = {unit:g} s (accepted: an integer multiple, such as "
            f"{max(n, 1) * unit:g} s)"
        )
    return n


def _to_si(
    spec: ScenarioSpec,
    *,
    source: str | dict[str, Any],
    origin: str,
    path: pathlib.Path | None,
    track_files: dict[str, bytes] | None = None,
) -> Scenario:
    own, sim, gd, dl = spec.ownship, spec.simulation, spec.guidance, spec.datalink
    h = sim.step_s
    n_steps = _whole(sim.duration_s, h, "simulation.duration_s", origin)
    g_period = 1.0 / gd.rate_hz
    guidance_every = _whole(g_period, h, "1 / guidance.rate_hz", origin)
    rate_hz, latency_s, link_errors = sv.link_figures(dl)  # the preset's, the keys' over it
    named = f" (preset {dl.preset})"
    what = "1 / datalink.rate_hz" + ("" if dl.rate_hz == rate_hz else named)
    datalink_every = 1 if rate_hz is None else _whole(1.0 / rate_hz, h, what, origin)
    what = "datalink.latency_s" + ("" if dl.latency_s == latency_s else named)
    latency_steps = _whole(latency_s, h, what, origin) if latency_s > 0 else 0
    if h / spec.plant.max_substep_s > MAX_SUBSTEPS:
        raise InputError(
            f"{origin}: plant.max_substep_s = {spec.plant.max_substep_s:g} s is "
            f"{h / spec.plant.max_substep_s:.3g} RK4 sub-steps per step of simulation.step_s = "
            f"{h:g} s, more than the {MAX_SUBSTEPS:,} a step may have (accepted: at least "
            f"{h / MAX_SUBSTEPS:.3g} s)"
        )
    scenes_per_step = spec.log.scene_rate_hz * h
    if not scenes_per_step * MAX_STEPS >= 1.0:  # tiny rates underflow or overflow 1 / (r h)
        raise InputError(
            f"{origin}: log.scene_rate_hz = {spec.log.scene_rate_hz:g} Hz is one scene every "
            f"more than {MAX_STEPS:,} steps of simulation.step_s = {h:g} s (accepted: at "
            f"least {1.0 / (MAX_STEPS * h):.3g} Hz)"
        )
    scene_every = max(1, round(1.0 / scenes_per_step))

    position = np.array(own.position_m, dtype=float)
    velocity = np.array(own.velocity_mps, dtype=float)
    goal = None if own.goal_m is None else np.array(own.goal_m, dtype=float)
    if own.nominal_direction is not None:
        nominal = np.array(own.nominal_direction, dtype=float)
    elif goal is not None:
        nominal = goal - position
        if np.linalg.norm(nominal) == 0:
            raise InputError(f"{origin}: ownship.goal_m equals ownship.position_m")
    else:
        nominal = velocity.copy()
    nominal = nominal / np.max(np.abs(nominal))  # scaled first: |1e-200 ...| stays > 0
    nominal = nominal / np.linalg.norm(nominal)
    goal_capture = None
    if goal is not None:
        goal_capture = own.goal_capture_m
        if goal_capture is None:  # the tightest turn's radius: closer, it cannot steer at it
            speed = float(np.linalg.norm(velocity))
            goal_capture = speed * speed / (G * math.tan(math.radians(own.bank_limit_deg)))

    names: set[str] = set()
    targets = []
    problems = []
    tau = min(own.tau_phi_s, own.tau_theta_s)
    if spec.plant.fmu == "builtin" and spec.plant.max_substep_s > 0.5 * tau:
        problems.append(
            f"plant.max_substep_s = {spec.plant.max_substep_s:g} s is too large for "
            f"ownship.tau_phi_s = {own.tau_phi_s:g} s and ownship.tau_theta_s = "
            f"{own.tau_theta_s:g} s: the built-in plant's RK4 needs max_substep_s <= "
            f"0.5 * min(tau) = {0.5 * tau:g} s"
        )
    speed = float(np.linalg.norm(velocity))
    read_tracks: dict[str, bytes] = {}
    for i, t in enumerate(spec.targets):
        name = t.name or f"target{i + 1}"
        if name in names:
            problems.append(f"targets[{i}].name: duplicate name '{name}'")
        elif name in RESERVED_TARGET_NAMES:
            problems.append(
                f"targets[{i}].name: '{name}' is reserved (the log's frames "
                f"{', '.join(sorted(RESERVED_TARGET_NAMES))} are named so); give another name"
            )
        names.add(name)
        try:
            motion, found = traffic.target_motion(
                i, name, t, spec, speed, path, track_files, read_tracks
            )
        except InputError as exc:  # the track could not be read
            problems.append(str(exc))
            continue
        problems += found
        tgt = Target(
            name=name,
            semi_axes=np.array(t.semi_axes_m, dtype=float),
            appear_s=float(t.appear_s),
            orientation=regions.orientation_of(t.orientation, t.orientation_deg),
            **motion,
        )
        rel = position - tgt.position
        rot0 = regions.rotations([tgt], tgt.velocity[None, :])
        if rot0 is not None:
            rel = rot0[0].T @ rel
        inside = float(np.sum((rel / tgt.semi_axes) ** 2))
        if inside <= 1.0:
            problems.append(
                f"targets[{i}] ({name}): the own UAV starts inside this target's ellipsoid "
                f"(normalised radius {math.sqrt(inside):.3f} <= 1); move the start or the target"
            )
        if float(np.linalg.norm(tgt.velocity)) >= speed and spec.guidance.mode != "off":
            problems.append(
                f"targets[{i}].velocity_mps ({name}): target speed "
                f"{np.linalg.norm(tgt.velocity):.1f} m/s is not below the own speed "
                f"{speed:.1f} m/s. Guidance holds the own speed constant, so it can promise to "
                "avoid only targets slower than the own UAV: it cannot guarantee to avoid one "
                "at least as fast, which can close in from directions no turn escapes (set "
                "guidance.mode: off to fly the scenario without guidance)"
            )
        targets.append(tgt)
    if problems:
        raise _fail(origin, problems)

    name = spec.name or (path.stem if path is not None else "scenario")
    return Scenario(
        name=name,
        description=spec.description,
        path=path,
        yaml_source=source,
        fmu=spec.plant.fmu,
        fmi_version=spec.plant.fmi_version,
        max_substep_s=spec.plant.max_substep_s,
        port_map=spec.plant.map,
        position=position,
        velocity=velocity,
        tau_phi_s=own.tau_phi_s,
        tau_theta_s=own.tau_theta_s,
        bank_limit_rad=math.radians(own.bank_limit_deg),
        pitch_limit_rad=math.radians(own.pitch_limit_deg),
        goal=goal,
        goal_capture_m=goal_capture,
        nominal_direction=nominal,
        targets=tuple(targets),
        guidance_mode=gd.mode,
        guidance_rate_hz=gd.rate_hz,
        look_ahead_s=gd.look_ahead_s,
        margin=gd.margin,
        range_m=gd.range_m,
        verify=gd.verify,
        gains_path=spec.tracker.gains,
        controller_fmu=None if spec.controller is None else spec.controller.fmu,
        controller_map=None if spec.controller is None else spec.controller.map,
        datalink_rate_hz=rate_hz,
        datalink_latency_s=latency_s,
        datalink_extrapolate=dl.extrapolate,
        step_s=h,
        duration_s=sim.duration_s,
        start_s=sim.start_s,
        step_timeout_s=sim.step_timeout_s,
        n_steps=n_steps,
        guidance_every=guidance_every,
        datalink_every=datalink_every,
        latency_steps=latency_steps,
        log_dir=spec.log.dir,
        log_mcap=spec.log.mcap,
        scene_every=scene_every,
        log_compression=spec.log.compression,
        seed=spec.seed,
        spec=spec,
        track_files=read_tracks,
        prediction=gd.prediction,
        **sv.scenario_fields(link_errors, dl, gd, spec.targets),
    )


def predicted_entries(scn: Scenario) -> np.ndarray:
    """Entry time of each target's ellipsoid along the unmodified straight path (s): at
    the own speed along the nominal direction (towards the goal, when there is one); a
    manoeuvring target's along its true track (``cosim.traffic.true_entries``)."""
    if not scn.targets:
        return np.zeros(0)
    p_t = np.array([t.position for t in scn.targets])
    v_t = np.array([t.velocity for t in scn.targets])
    axes = np.array([t.semi_axes for t in scn.targets])
    v_own = scn.speed * scn.nominal_direction
    rot = regions.rotations(scn.targets, v_t)  # at the start, held along the straight line
    data = guidance.conflicts(scn.position - p_t, v_own - v_t, axes, rotations=rot)
    t_entry = np.where(data.conflict & (data.t_exit >= 0), np.maximum(data.t_entry, 0.0), np.nan)
    return scn.start_s + traffic.true_entries(scn, t_entry, v_own, axes)
