"""Parameter sweeps: a grid of scenario cases run on Dask, one table row per case.

A sweep is a base scenario plus *axes*: each axis is a scenario key (a dotted path as
in the YAML, ``ownship.tau_phi_s``, ``targets[0].appear_s``, or a short alias from
:data:`ALIASES`) with a list of values. The cases are the Cartesian product of the
axes; each case is the base scenario with that combination applied through
:func:`cosim.scenario.parse_scenario` overrides, and is its own simulation.

This module holds the keys, the axes and the cases; :mod:`cosim.studies.runner` runs
them, :mod:`cosim.studies.table` writes the table, :mod:`cosim.studies.plots` draws it.
"""

from __future__ import annotations

import difflib
import itertools
import json
import math
import pathlib
import re
import typing
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import yaml

from cosim.errors import InputError
from cosim.inputs import SafeLoader, load_yaml, read_input_text, short_repr
from cosim.scenario import ScenarioSpec, parse_scenario

__all__ = [
    "ALIASES",
    "MAX_CASES",
    "SWEEP_KEYS",
    "Axis",
    "Case",
    "Sweep",
    "aliases_help",
    "check_axes_apart",
    "check_key",
    "expand_key",
    "load_sweep",
    "make_axis",
    "parse_assignment",
]

# Short names for the keys a lag-and-timing study varies. An alias may stand for
# several keys that take the same value ("tau" sets both lags).
ALIASES: dict[str, tuple[str, ...]] = {
    "tau_phi": ("ownship.tau_phi_s",),
    "tau_theta": ("ownship.tau_theta_s",),
    "tau": ("ownship.tau_phi_s", "ownship.tau_theta_s"),
    "step": ("simulation.step_s",),
    "guidance_rate": ("guidance.rate_hz",),
    "latency": ("datalink.latency_s",),
    "datalink_rate": ("datalink.rate_hz",),
    "margin": ("guidance.margin",),
    "verify": ("guidance.verify",),
    "look_ahead": ("guidance.look_ahead_s",),
    "bank_limit": ("ownship.bank_limit_deg",),
    "duration": ("simulation.duration_s",),
}


#: Most cases one sweep (or encounter study) may have: each is a simulation, and the
#: list of cases is built before the first runs (about 0.8 kB each). Twice the most
#: encounters one command generates: an encounter-model study of 100,000 encounters
#: flies each with and without guidance.
MAX_CASES = 200_000


def aliases_help() -> str:
    """One line per alias, for ``--help``."""
    return "; ".join(f"{a} = {' + '.join(keys)}" for a, keys in ALIASES.items())


# --------------------------------------------------------------------------- keys


def _spec_model_of(annotation: Any) -> tuple[type | None, bool]:
    """The pydantic model inside an annotation, and whether it is a list of them."""
    from pydantic import BaseModel

    origin = typing.get_origin(annotation)
    args = typing.get_args(annotation)
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation, False
    if origin is list and args:
        inner, _ = _spec_model_of(args[0])
        return inner, True
    for arg in args:
        inner, is_list = _spec_model_of(arg)
        if inner is not None:
            return inner, is_list
    return None, False


def check_key(key: str, base: dict[str, Any], *, origin: str = "--vary") -> None:
    """Raise InputError unless ``key`` is a scenario key path the base scenario can take.

    A key is valid when every part names a field of the scenario format (docs/scenario.md) and
    every list index exists in ``base`` (``targets[2]`` needs three targets).
    """
    pieces = key.split(".")
    model: Any = ScenarioSpec
    node: Any = base
    path = ""
    for n, piece in enumerate(pieces):
        m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)", piece)
        if not m:
            raise InputError(
                f"{origin}: cannot parse key '{key}' (use a dotted key such as "
                f"ownship.tau_phi_s or targets[0].appear_s, or an alias: {', '.join(ALIASES)})"
            )
        name, idx = m.group(1), [int(i) for i in re.findall(r"\[(\d+)\]", m.group(2))]
        if model is None:
            raise InputError(f"{origin}: key '{key}': '{path}' has no sub-keys")
        fields = model.model_fields
        if name not in fields:
            valid = sorted(fields)
            extra = list(ALIASES) if n == 0 else []
            close = difflib.get_close_matches(name, valid + extra, n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            where = f" under '{path}'" if path else ""
            aliases = f"; aliases: {', '.join(ALIASES)}" if n == 0 else ""
            raise InputError(
                f"{origin}: unknown scenario key '{key}'{hint} "
                f"(valid keys{where}: {', '.join(valid)}{aliases})"
            )
        path = f"{path}.{name}" if path else name
        inner, is_list = _spec_model_of(fields[name].annotation)
        node = node.get(name) if isinstance(node, dict) else None
        if idx:
            if not is_list:
                raise InputError(f"{origin}: key '{key}': '{path}' is not a list")
            for i in idx:
                size = len(node) if isinstance(node, list) else 0
                if i >= size:
                    raise InputError(
                        f"{origin}: key '{key}': the scenario has {size} item(s) in "
                        f"'{path}', so [{i}] does not exist"
                    )
                node = node[i]
                path += f"[{i}]"
            model = inner
        else:
            model = None if is_list else inner
    if model is not None:
        raise InputError(
            f"{origin}: key '{key}' is a whole section; vary one of its keys "
            f"({', '.join(sorted(model.model_fields))})"
        )


def expand_key(name: str) -> tuple[str, ...]:
    """The dotted key paths an axis name stands for (an alias, or the name itself)."""
    return ALIASES.get(name, (name,))


# --------------------------------------------------------------------------- axes


@dataclass(frozen=True)
class Axis:
    """One varied key: its name as given, the key paths it sets, and its values."""

    name: str
    keys: tuple[str, ...]
    values: tuple[Any, ...]


def _parse_values(text: str, origin: str) -> list[Any]:
    try:
        values = yaml.load(f"[{text}]", Loader=SafeLoader)
    except yaml.YAMLError as exc:
        raise InputError(f"{origin}: cannot read the values '{text}' ({exc})") from None
    if not values or any(v is None for v in values):
        raise InputError(f"{origin}: give one or more comma-separated values, got '{text}'")
    return values


def parse_assignment(text: str, *, option: str = "--vary") -> tuple[str, list[Any]]:
    """Split ``KEY=V1,V2,...`` into the key and its values (read as YAML scalars)."""
    key, sep, rhs = text.partition("=")
    key = key.strip()
    if not sep or not key or not rhs.strip():
        raise InputError(
            f"{option} {text!r}: expected KEY=V1,V2,... (for example "
            f"{option} tau_phi=0.2,0.5,1.0 or {option} ownship.tau_phi_s=0.5)"
        )
    return key, _parse_values(rhs, f"{option} {key}")


def make_axis(name: str, values: Sequence[Any], base: dict[str, Any], *, origin: str) -> Axis:
    """An axis over ``name`` (alias or key path), checked against the base scenario."""
    values = list(values)
    if not values:
        raise InputError(f"{origin}: '{name}' has no values")
    keys = expand_key(name)
    for key in keys:
        check_key(key, base, origin=origin)
    if {"guidance.mode", "guidance.verify"} & set(keys):  # YAML 1.1 reads a bare off as false
        values = ["off" if v is False else v for v in values]
    if len({json.dumps(v, sort_keys=True) for v in values}) != len(values):
        raise InputError(f"{origin}: '{name}' lists a value twice ({short_repr(values)})")
    return Axis(name=name, keys=keys, values=tuple(values))


def check_axes_apart(axes: Sequence[Axis], origin: str = "--vary") -> None:
    """Refuse two axes that set the same scenario key (``tau`` and ``tau_phi`` both set
    ``ownship.tau_phi_s``: one would silently overwrite the other in every case)."""
    owner: dict[str, str] = {}
    for axis in axes:
        for key in axis.keys:
            if key in owner:
                raise InputError(
                    f"{origin}: '{axis.name}' and '{owner[key]}' both set {key}; vary it once"
                )
            owner[key] = axis.name


def _linspace(spec: dict[str, Any], origin: str) -> list[float]:
    unknown = set(spec) - {"start", "stop", "num"}
    if unknown or not {"start", "stop", "num"} <= set(spec):
        raise InputError(
            f"{origin}: a value range is a mapping with start, stop and num, got {short_repr(spec)}"
        )
    num = spec["num"]
    if isinstance(num, bool) or not isinstance(num, int) or not 1 <= num <= 100_000:
        raise InputError(
            f"{origin}: num must be a whole number from 1 to 100,000, got {short_repr(num)}"
        )
    for key in ("start", "stop"):
        v = spec[key]
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            raise InputError(f"{origin}: {key} must be a finite number, got {short_repr(v)}")
    start, stop = float(spec["start"]), float(spec["stop"])
    if num == 1:
        return [start]
    return [round(start + (stop - start) * i / (num - 1), 12) for i in range(num)]


# --------------------------------------------------------------------------- the sweep


@dataclass(frozen=True)
class Case:
    """One simulation of a sweep: a scenario mapping, overrides, and label columns."""

    index: int
    labels: dict[str, Any]
    scenario: dict[str, Any]
    overrides: dict[str, Any] = field(default_factory=dict)
    # the scenario's file, if it has one: relative paths in it (plant.fmu, plant.map,
    # tracker.gains) are resolved against its folder, as ``cosim run`` does
    path: str | None = None


@dataclass(frozen=True)
class Sweep:
    """A base scenario, fixed overrides and the axes of the grid."""

    name: str
    base: dict[str, Any]
    origin: str
    axes: tuple[Axis, ...]
    fixed: dict[str, Any] = field(default_factory=dict)
    path: str | None = None  # the base scenario's file (Case.path)

    @property
    def n_cases(self) -> int:
        return math.prod(len(a.values) for a in self.axes)

    def cases(self) -> list[Case]:
        """Every case of the grid, row-major over the axes (the last axis varies fastest)."""
        out = []
        grids = [a.values for a in self.axes]
        for i, combo in enumerate(itertools.product(*grids)):
            overrides = dict(self.fixed)
            labels = {}
            for axis, value in zip(self.axes, combo, strict=True):
                labels[axis.name] = value
                for key in axis.keys:
                    overrides[key] = value
            out.append(
                Case(
                    index=i,
                    labels=labels,
                    scenario=self.base,
                    overrides=overrides,
                    path=self.path,
                )
            )
        return out


def _read_yaml_mapping(path: pathlib.Path, what: str) -> dict[str, Any]:
    data, _ = load_yaml(read_input_text(path, what), str(path))
    if not isinstance(data, dict):
        raise InputError(f"{path}: a {what} must be a YAML mapping")
    return data


SWEEP_KEYS = ("name", "description", "scenario", "vary", "set")


def load_sweep(
    path: str | pathlib.Path,
    vary: Sequence[str] = (),
    sets: Sequence[str] = (),
) -> Sweep:
    """Read a scenario or a sweep YAML, and add ``--vary``/``--set`` assignments.

    A sweep YAML names its scenario (relative to the sweep file) and its axes::

        scenario: ../late_detection.yaml
        vary:
          tau: [0.2, 0.5, 1.0, 2.0]          # alias: both lags
          simulation.step_s: [0.01, 0.02]    # or any dotted scenario key
          targets[0].appear_s: {start: 70, stop: 90, num: 5}
        set:                                 # applied to every case
          guidance.margin: 1.05

    Command-line axes add to the file's (an axis given on both replaces the file's).
    Everything is checked here, before anything runs; problems raise InputError.
    """
    path = pathlib.Path(path)
    data = _read_yaml_mapping(path, "scenario or sweep")
    file_axes: dict[str, list[Any]] = {}
    file_set: dict[str, Any] = {}
    if "vary" in data:  # a sweep file
        unknown = sorted(set(data) - set(SWEEP_KEYS))
        if unknown:
            raise InputError(
                f"{path}: unknown sweep key(s) {', '.join(unknown)} "
                f"(a sweep file has {', '.join(SWEEP_KEYS)})"
            )
        if "scenario" not in data:
            raise InputError(f"{path}: a sweep file needs 'scenario: PATH'")
        scn_path = (path.parent / str(data["scenario"])).resolve()
        base = _read_yaml_mapping(scn_path, "scenario")
        origin = str(scn_path)
        name = str(data.get("name") or path.stem)
        if not isinstance(data["vary"], dict):
            raise InputError(f"{path}: vary must map keys to lists of values")
        for key, values in data["vary"].items():
            where = f"{path}: vary.{key}"
            if isinstance(values, dict):
                values = _linspace(values, where)
            elif not isinstance(values, list):
                values = [values]
            file_axes[str(key)] = values
        fixed = data.get("set") or {}
        if not isinstance(fixed, dict):
            raise InputError(f"{path}: set must map keys to values")
        file_set = {str(k): v for k, v in fixed.items()}
    else:
        base = data
        origin = str(path)
        name = str(data.get("name") or path.stem)

    axes_values = dict(file_axes)
    given: set[str] = set()
    for text in vary:
        key, values = parse_assignment(text, option="--vary")
        if key in given:  # the last one silently won
            raise InputError(f"--vary {key}: given twice; give each key once, with all its values")
        given.add(key)
        axes_values[key] = values
    fixed_values = dict(file_set)
    given = set()
    for text in sets:
        key, values = parse_assignment(text, option="--set")
        if len(values) != 1:
            raise InputError(f"--set {text!r}: give one value (use --vary for several)")
        if key in given:
            raise InputError(f"--set {key}: given twice; give each key once")
        given.add(key)
        fixed_values[key] = values[0]
    if not axes_values:
        raise InputError(
            f"{path}: nothing to vary; give --vary KEY=V1,V2,... or a sweep file with 'vary:'"
        )
    axes = tuple(
        make_axis(k, v, base, origin="--vary" if k not in file_axes else f"{path}: vary")
        for k, v in axes_values.items()
    )
    check_axes_apart(axes)
    fixed: dict[str, Any] = {}
    for key, value in fixed_values.items():
        for k in expand_key(key):
            check_key(k, base, origin="--set")
            fixed[k] = value
    varied = {k for a in axes for k in a.keys}
    both = sorted(varied & set(fixed))
    if both:
        raise InputError(f"--set: {', '.join(both)} is also varied; give it once")
    where = str(pathlib.Path(origin).resolve())  # workers may run in another folder
    sweep = Sweep(name=name, base=base, origin=origin, axes=axes, fixed=fixed, path=where)
    if sweep.n_cases > MAX_CASES:
        grid = " x ".join(f"{a.name} ({len(a.values)})" for a in axes)
        raise InputError(
            f"{path}: the grid {grid} is {sweep.n_cases:,} cases, more than the "
            f"{MAX_CASES:,} one sweep may run; vary fewer values"
        )
    # the base itself must load (with the fixed overrides): otherwise every case is invalid
    parse_scenario(base, origin=origin, overrides=fixed or None)
    return sweep


# --------------------------------------------------------------------------- rows
