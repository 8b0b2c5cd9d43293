"""Traffic in a scenario: targets' manoeuvres and recorded tracks (docs/scenario-traffic.md).

The scenario's keys (:class:`ManoeuvreSpec` under ``targets[].manoeuvres``,
``targets[].track``), the track file reader, and the checks a scenario's targets must
pass; :mod:`cosim.scenario` calls them. The motion itself is the built-in plant's (its
FMU, or the same equations in :mod:`plant.model`)."""

from __future__ import annotations

import functools
import itertools
import math
import pathlib
from typing import Annotated

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from cosim.errors import InputError
from plant.constants import MAX_TRACK_SAMPLES
from plant.model import Manoeuvre, TargetMotion, TrackMotion

__all__ = [
    "MAX_ACCEL_MPS2",
    "MAX_LENGTH_M",
    "MAX_TIME_S",
    "MAX_TURN_RATE_DPS",
    "MAX_VERTICAL_RATE_MPS",
    "TRACK_ATTACHMENT",
    "TRACK_COLUMNS",
    "TRACK_VELOCITY_COLUMNS",
    "TRUE_TRACK_S",
    "ManoeuvreSpec",
    "check_increasing",
    "check_motion",
    "check_prediction",
    "flies_straight",
    "load_track",
    "manoeuvre_problems",
    "read_track",
    "sampled_entry",
    "speed_range",
    "target_motion",
    "track_problems",
    "true_entries",
    "true_positions",
    "use_plant_flight",
]

# Largest position (m) accepted in a track (as cosim.scenario's positions), and the
# latest time (s) a manoeuvre may start (cosim.scenario's MAX_TIME_S).
MAX_LENGTH_M = 1e9
MAX_TIME_S = 1e9
TimeOrZero = Annotated[float, Field(ge=0, le=MAX_TIME_S, allow_inf_nan=False, strict=True)]

# Largest turn rate (deg/s), vertical rate (m/s) and acceleration (m/s^2) a manoeuvre
# may hold: beyond any aircraft, small enough that a mistyped unit is caught.
MAX_TURN_RATE_DPS = 360.0
MAX_VERTICAL_RATE_MPS = 1e3
MAX_ACCEL_MPS2 = 1e3


class ManoeuvreSpec(BaseModel):
    """Rates a target holds from ``at_s`` on (a key left out is 0)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    at_s: TimeOrZero
    turn_rate_dps: Annotated[
        float, Field(ge=-MAX_TURN_RATE_DPS, le=MAX_TURN_RATE_DPS, allow_inf_nan=False, strict=True)
    ] = 0.0
    vertical_rate_mps: Annotated[
        float,
        Field(
            ge=-MAX_VERTICAL_RATE_MPS,
            le=MAX_VERTICAL_RATE_MPS,
            allow_inf_nan=False,
            strict=True,
        ),
    ] = 0.0
    accel_mps2: Annotated[
        float, Field(ge=-MAX_ACCEL_MPS2, le=MAX_ACCEL_MPS2, allow_inf_nan=False, strict=True)
    ] = 0.0


def speed_range(tgt, t0: float, t_end: float) -> tuple[float, float]:
    """A manoeuvring target's least horizontal speed and largest speed (m/s) from ``t0``
    to ``t_end``. Per
    segment the horizontal speed is linear and the vertical one constant, so the
    extremes lie at the segments' ends."""
    inside = [m for m in tgt.manoeuvres if m.at_s < t_end]
    times = [t0, *(m.at_s for m in inside), t_end]
    rates = [(0.0, float(tgt.velocity[2]))] + [(m.accel, m.vertical_rate) for m in inside]
    vh = math.hypot(tgt.velocity[0], tgt.velocity[1])
    lo, hi = vh, 0.0
    for (a, w), t_a, t_b in zip(rates, times[:-1], times[1:], strict=True):
        vh_end = vh + a * (t_b - t_a)
        lo = min(lo, vh, vh_end)
        hi = max(hi, math.hypot(vh, w), math.hypot(vh_end, w))
        vh = vh_end
    return lo, hi


def manoeuvre_problems(i: int, name: str, tgt, spec, own_speed: float) -> list[str]:
    """What is wrong with a target's manoeuvres (times, the built-in plant, speeds)."""
    sim = spec.simulation
    t0, t_end = sim.start_s, sim.start_s + sim.duration_s
    key = f"targets[{i}].manoeuvres ({name})"
    out = []
    if spec.plant.fmu != "builtin":
        out.append(
            f"{key}: manoeuvres are flown by the built-in plant's targets; plant.fmu is "
            f"'{spec.plant.fmu}' (give the target's motion to that FMU, or use plant.fmu: "
            "builtin)"
        )
    if tgt.manoeuvres[0].at_s < t0:
        out.append(
            f"{key}[0].at_s = {tgt.manoeuvres[0].at_s:g} s is before simulation.start_s = "
            f"{t0:g} s (accepted: at_s >= start_s)"
        )
        return out
    lo, hi = speed_range(tgt, t0, t_end)
    if lo < 0.0:
        out.append(
            f"{key}: accel_mps2 takes the horizontal speed below zero before the end of the "
            f"run (least {lo:.3g} m/s); a target turns round with turn_rate_dps, not by "
            "flying backwards"
        )
    if hi >= own_speed and spec.guidance.mode != "off":
        out.append(
            f"{key}: the target reaches {hi:.1f} m/s, not below the own speed "
            f"{own_speed:.1f} m/s (guidance can promise to avoid only slower targets; set "
            "guidance.mode: off to fly it without guidance)"
        )
    return out


TRACK_COLUMNS = ("t_s", "x_m", "y_m", "z_m")
#: A log attaches each track file as TRACK_ATTACHMENT + its targets[].track key.
TRACK_ATTACHMENT = "track/"
TRACK_VELOCITY_COLUMNS = ("vx_mps", "vy_mps", "vz_mps")


def read_track(data: bytes, where: str) -> np.ndarray:
    """A track file's samples: (n, 4) ``t, x, y, z`` or (n, 7) with ``vx, vy, vz``.

    CSV with a header naming the columns ``t_s, x_m, y_m, z_m`` and optionally
    ``vx_mps, vy_mps, vz_mps`` (any order; ENU, SI); at least two rows, times
    increasing. ``where`` names the file in errors, with the line.
    """
    import csv
    import io

    try:
        text = data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(f"{where}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    rows = list(csv.reader(io.StringIO(text)))
    lines = [(i, r) for i, r in enumerate(rows, start=1) if r and any(c.strip() for c in r)]
    if not lines:
        raise InputError(f"{where}: the track is empty; it needs a header and samples")
    line, header = lines[0]
    names = [c.strip() for c in header]
    unknown = [n for n in names if n not in TRACK_COLUMNS + TRACK_VELOCITY_COLUMNS]
    missing = [n for n in TRACK_COLUMNS if n not in names]
    velocity = [n for n in TRACK_VELOCITY_COLUMNS if n in names]
    if unknown or missing or len(set(names)) != len(names) or len(velocity) not in (0, 3):
        raise InputError(
            f"{where}:{line}: the header must name the columns {', '.join(TRACK_COLUMNS)} "
            f"and optionally all of {', '.join(TRACK_VELOCITY_COLUMNS)}, each once; got "
            f"{', '.join(names) or '(nothing)'}"
        )
    order = [names.index(n) for n in TRACK_COLUMNS + tuple(velocity)]
    samples = []
    for line, row in lines[1:]:
        if len(row) != len(names):
            raise InputError(
                f"{where}:{line}: {len(row)} values, the header has {len(names)} columns"
            )
        try:
            values = [float(row[j]) for j in order]
        except ValueError:
            bad = next(c for c in (row[j] for j in order) if not _is_float(c))
            raise InputError(f"{where}:{line}: {bad.strip()!r} is not a number") from None
        if not all(math.isfinite(v) and abs(v) <= MAX_LENGTH_M for v in values):
            raise InputError(
                f"{where}:{line}: every value must be finite and at most {MAX_LENGTH_M:g} "
                "in magnitude"
            )
        if samples and not values[0] > samples[-1][0]:
            raise InputError(
                f"{where}:{line}: t_s = {values[0]:g} s does not follow the previous row's "
                f"t_s = {samples[-1][0]:g} s (times must increase)"
            )
        samples.append(values)
    if len(samples) < 2:
        raise InputError(f"{where}: a track needs at least two samples, found {len(samples)}")
    if len(samples) > MAX_TRACK_SAMPLES:
        raise InputError(
            f"{where}: {len(samples):,} samples, more than the {MAX_TRACK_SAMPLES:,} accepted"
        )
    return np.array(samples, dtype=float)


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def load_track(
    key: str,
    where: str,
    path: pathlib.Path | None,
    track_files: dict[str, bytes] | None,
    read: dict[str, bytes],
) -> np.ndarray:
    if track_files is not None:
        if key not in track_files:
            raise InputError(f"{where}: the track '{key}' is not among the files given")
        data = track_files[key]
        where = f"{where}: {key} (as given)"
    else:
        file = pathlib.Path(key)
        if not file.is_absolute() and path is not None:
            file = path.parent / file
        try:
            data = file.read_bytes()
        except OSError as exc:
            raise InputError(f"{where}: cannot read the track {file}: {exc.strerror}") from None
        where = f"{where}: {file}"
    read[key] = data
    return read_track(data, where)


def track_problems(
    i: int, name: str, samples: np.ndarray, spec, own_speed: float, where: str
) -> list[str]:
    sim = spec.simulation
    t0, t_end = sim.start_s, sim.start_s + sim.duration_s
    out = []
    if spec.plant.fmu != "builtin":
        out.append(
            f"targets[{i}].track ({name}): tracks are flown by the built-in plant's targets; "
            f"plant.fmu is '{spec.plant.fmu}'"
        )
    if samples[0, 0] > t0 or samples[-1, 0] < t_end:
        out.append(
            f"{where}: the track covers t = {samples[0, 0]:g} .. {samples[-1, 0]:g} s; the run "
            f"needs {t0:g} .. {t_end:g} s"
        )
    if samples.shape[1] == 7:
        speeds = np.linalg.norm(samples[:, 4:7], axis=1)
    else:
        speeds = np.linalg.norm(np.diff(samples[:, 1:4], axis=0), axis=1) / np.diff(samples[:, 0])
    if float(np.max(speeds)) >= own_speed and spec.guidance.mode != "off":
        out.append(
            f"{where}: the track reaches {float(np.max(speeds)):.1f} m/s, not below the own "
            f"speed {own_speed:.1f} m/s (guidance can promise to avoid only slower targets; "
            "set guidance.mode: off to fly it without guidance)"
        )
    return out


def target_motion(
    i: int,
    name: str,
    t,
    spec,
    own_speed: float,
    path: pathlib.Path | None,
    track_files: dict[str, bytes] | None,
    read: dict[str, bytes],
) -> tuple[dict, list[str]]:
    """A target's motion in SI (the keys ``position, velocity, manoeuvres, track`` of
    ``cosim.scenario.Target``) from its spec ``t``, and what is wrong with it. Raises
    InputError when its track cannot be read."""
    samples = None
    problems: list[str] = []
    if t.track is not None:
        where = f"targets[{i}].track ({name})"
        samples = load_track(t.track, where, path, track_files, read)
        problems += track_problems(i, name, samples, spec, own_speed, where)
        start = TrackMotion(samples).outputs(spec.simulation.start_s)
        position, velocity = start[:3], start[3:]
    else:
        position = np.array(t.position_m, dtype=float)
        velocity = np.array(t.velocity_mps or [0.0, 0.0, 0.0], dtype=float)
    manoeuvres = tuple(
        Manoeuvre(
            at_s=float(m.at_s),
            turn_rate=math.radians(m.turn_rate_dps),
            vertical_rate=float(m.vertical_rate_mps),
            accel=float(m.accel_mps2),
        )
        for m in t.manoeuvres
    )
    motion = {"position": position, "velocity": velocity, "manoeuvres": manoeuvres}
    motion["track"] = samples
    if manoeuvres:
        problems += manoeuvre_problems(i, name, _Motion(velocity, manoeuvres), spec, own_speed)
    return motion, problems


class _Motion:
    """What :func:`speed_range` reads of a target."""

    def __init__(self, velocity: np.ndarray, manoeuvres: tuple[Manoeuvre, ...]) -> None:
        self.velocity = velocity
        self.manoeuvres = manoeuvres


def check_increasing(value: list[ManoeuvreSpec]) -> list[ManoeuvreSpec]:
    """``targets[].manoeuvres``: the times must increase (a pydantic validator)."""
    for a, b in itertools.pairwise(value):
        if not b.at_s > a.at_s:
            raise ValueError(
                f"manoeuvre times must increase: at_s = {b.at_s:g} s follows at_s = {a.at_s:g} s"
            )
    return value


def check_motion(t):
    """A target spec gives its position, or a track without position, velocity and
    manoeuvres (a pydantic validator)."""
    if t.track is None:
        if t.position_m is None:
            raise ValueError("position_m is required (or a track: FILE.csv)")
        return t
    given = [k for k in ("position_m", "velocity_mps") if getattr(t, k) is not None]
    if given:
        raise ValueError(
            f"give track or {' and '.join(given)}, not both: the track gives the position "
            "and the velocity"
        )
    if t.manoeuvres:
        raise ValueError("give track or manoeuvres, not both")
    return t


def flies_straight(tgt) -> bool:
    """Whether a target flies at its initial velocity (no manoeuvres, no track)."""
    return not tgt.manoeuvres and tgt.track is None


#: s: the grid on which :func:`true_positions` flies a manoeuvring or recorded target once
#: (cubic Hermite between its samples, from their positions and velocities)
TRUE_TRACK_S = 0.05


def true_positions(scn, target_index: int, t: np.ndarray) -> np.ndarray:
    """The target's true positions (K, 3), m, at the times ``t`` (K,), s, within the run:
    its straight line (exact), or its manoeuvres flown by the built-in plant FMU (RK4
    sub-steps of at most ``TRUE_TRACK_S``, :func:`use_plant_flight`;
    :class:`plant.model.TargetMotion`, the same bits, without it), or
    its recorded track (:class:`plant.model.TrackMotion`), each sampled once every
    ``TRUE_TRACK_S`` from the start and interpolated by cubic Hermite from the sampled
    positions and velocities (off the plant's track by far less than a millimetre at any
    turn rate a manoeuvre accepts below 60 deg/s)."""
    tgt = scn.targets[target_index]
    t = np.asarray(t, float)
    if flies_straight(tgt):
        return tgt.position + np.outer(t - scn.start_s, tgt.velocity)
    grid_t, pos, vel = _sampled_track(_track_key(tgt), float(scn.start_s), float(scn.duration_s))
    return _hermite(grid_t, pos, vel, t)


def _track_key(tgt) -> tuple:
    """What a manoeuvring or recorded target's true track depends on (hashable)."""
    if tgt.track is not None:
        return ("track", np.asarray(tgt.track, float).tobytes(), tgt.track.shape)
    return ("motion", tuple(tgt.position.tolist()), tuple(tgt.velocity.tolist()), tgt.manoeuvres)


@functools.lru_cache(maxsize=64)
def _sampled_track(key: tuple, start_s: float, duration_s: float):
    """``(t, positions, velocities)`` of a target on the ``TRUE_TRACK_S`` grid covering the
    run (one sample past its end)."""
    k = math.ceil(duration_s / TRUE_TRACK_S - 1e-9) + 1
    t = start_s + np.arange(k + 1) * TRUE_TRACK_S
    out = np.empty((k + 1, 6))
    if key[0] == "track":
        samples = np.frombuffer(key[1], float).reshape(key[2])
        motion = TrackMotion(samples)
        for j, tj in enumerate(t.tolist()):
            out[j] = motion.outputs(tj)
    else:
        flight = _PLANT_FLIGHT
        rows = None if flight is None else flight(key[1], key[2], key[3], start_s, TRUE_TRACK_S, k)
        if rows is None:  # not installed: the Python model, the same operations
            motion = TargetMotion(
                np.array(key[1]), np.array(key[2]), key[3], start_s=start_s,
                max_substep=TRUE_TRACK_S,
            )  # fmt: skip
            rows = motion.fly_grid(t, TRUE_TRACK_S)
        out[:] = rows
    return t, out[:, :3], out[:, 3:]


_PLANT_FLIGHT = None  # the built-in plant's flight of a true track (use_plant_flight)


def use_plant_flight(flight) -> None:
    """Fly manoeuvring targets' true tracks with ``flight(p0, v, manoeuvres, start_s, h,
    n)``: the outputs (n + 1, 6) at ``start_s + j h`` with sub-steps of at most ``h``
    (:func:`cosim.kernel.track.install` installs the built-in plant FMU's); None: with
    :class:`plant.model.TargetMotion`, the same bits."""
    global _PLANT_FLIGHT
    _PLANT_FLIGHT = flight


def _hermite(grid_t, pos, vel, t) -> np.ndarray:
    """Cubic Hermite interpolation of samples (positions, velocities on ``grid_t``) at
    ``t``; held at the ends outside the grid."""
    h = float(grid_t[1] - grid_t[0])
    tt = np.clip(t, grid_t[0], grid_t[-1])
    j = np.clip(((tt - grid_t[0]) / h).astype(int), 0, len(grid_t) - 2)
    s = ((tt - grid_t[j]) / h)[:, None]
    s2, s3 = s**2, s**3
    h00 = 2 * s3 - 3 * s2 + 1
    h10 = s3 - 2 * s2 + s
    h01 = -2 * s3 + 3 * s2
    h11 = s3 - s2
    return h00 * pos[j] + h10 * h * vel[j] + h01 * pos[j + 1] + h11 * h * vel[j + 1]


def sampled_entry(scn, target_index: int, v_own, semi_axes, dt: float = 0.05) -> float | None:
    """Entry time (s after the start) of the own straight path ``position + v_own t`` into
    the region ``semi_axes`` around the target's true track (:func:`true_positions`),
    None if never within the run: sampled every ``dt`` s, the crossing interpolated
    linearly in the normalised radius squared (0 when inside at the start)."""
    tgt = scn.targets[target_index]
    if flies_straight(tgt):
        key: tuple = ("line", tuple(tgt.position.tolist()), tuple(tgt.velocity.tolist()))
    else:
        key = _track_key(tgt)
    return _entry_along(
        key,
        float(scn.start_s),
        float(scn.duration_s),
        tuple(np.asarray(scn.position, float).tolist()),
        tuple(np.asarray(v_own, float).tolist()),
        tuple(np.asarray(semi_axes, float).tolist()),
        float(dt),
    )


@functools.lru_cache(maxsize=256)
def _entry_along(key, start_s, duration_s, position, v_own, semi_axes, dt) -> float | None:
    """:func:`sampled_entry` of the target whose track is ``key`` (an equipped run and
    its unequipped twin, and the summary and a study's hook, ask the same question)."""
    s = np.asarray(semi_axes, float)
    t = start_s + np.arange(0.0, duration_s + 0.5 * dt, dt)
    own = np.asarray(position, float) + np.outer(t - start_s, np.asarray(v_own, float))
    if key[0] == "line":
        centres = np.asarray(key[1], float) + np.outer(t - start_s, np.asarray(key[2], float))
    else:
        centres = _hermite(*_sampled_track(key, start_s, duration_s), t)
    q = (own - centres) / s
    rho2 = np.einsum("ij,ij->i", q, q)
    inside = np.flatnonzero(rho2 <= 1.0)
    if not inside.size:
        return None
    j = int(inside[0])
    if j == 0:
        return 0.0
    a, b = rho2[j - 1] - 1.0, rho2[j] - 1.0
    return float(t[j - 1] - start_s + dt * a / (a - b))


def true_entries(scn, t_entry: np.ndarray, v_own, semi_axes) -> np.ndarray:
    """``t_entry`` (N,) straight-line entry times (s after the start, nan: none) with each
    manoeuvring or recorded target's replaced by its :func:`sampled_entry` along its true
    track (its regions' semi-axes ``semi_axes`` (N, 3) axis-aligned)."""
    out = np.array(t_entry, float)
    for i, tgt in enumerate(scn.targets):
        if not flies_straight(tgt):
            t_i = sampled_entry(scn, i, v_own, semi_axes[i])
            out[i] = np.nan if t_i is None else t_i
    return out


def check_prediction(spec) -> None:
    """``guidance.prediction: turning`` needs the built-in controller (a pydantic
    model check of the scenario)."""
    if spec.controller is not None and spec.guidance.prediction != "constant_velocity":
        raise ValueError(
            "guidance.prediction: turning is the built-in guidance's (it estimates the "
            "targets' turn rates from the link's reports); a controller FMU predicts its "
            "own way: with controller.fmu give guidance.prediction: constant_velocity"
        )
