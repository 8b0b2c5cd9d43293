"""Parameter sweeps: a grid of scenario cases run on Dask, one table row per case.

A sweep is a base scenario plus *axes*: each axis is a scenario key (a dotted path as
in the YAML, ``ownship.tau_phi_s``, ``targets[0].appear_s``, or a short alias from
:data:`ALIASES`) with a list of values. The cases are the Cartesian product of the
axes; each case is the base scenario with that combination applied through
:func:`cosim.scenario.parse_scenario` overrides, and is its own simulation.

Cases run on Dask distributed (a ``LocalCluster`` of one single-threaded worker process
per core by default, or an existing cluster by scheduler address). Tasks carry a batch
of cases each, to keep the scheduler's per-task cost (a few ms on this machine) small
next to the simulations; every finished task's rows are appended to the table file at
once, so an interrupted sweep keeps every row of every finished task (``--resume``
continues it; Ctrl-C and SIGTERM are noticed within a fraction of a second). A case
whose combination the loader rejects (a guidance rate that does not divide the step, a
negative lag) becomes a row with status ``invalid`` and the loader's message; a case
whose run fails, or whose task is lost with its worker, becomes ``failed``: neither
stops the sweep.

Table columns, in order (:func:`table_columns`):

``case``            index of the case in the grid (0-based, row-major over the axes)
``status``          ok | invalid | failed (interrupted: a run stopped inside a worker;
                    ``--resume`` runs it again)
label columns       the varied values, one column per axis, named as given
                    (encounter tables add their own, see cosim.encounters)
``min_miss_m``      smallest miss distance over all targets, m (negative: intrusion)
``max_intrusion_m`` depth of the deepest intrusion over all targets, m (0 if none)
``intruded``        any target's true region was entered
``<target>.min_miss_m``, ``<target>.t_min_miss_s``, ``<target>.intrusion_m``
                    per target, named after the base scenario's targets
``path_deviation_m``, ``peak_bank_deg``
                    as in the run summary (cosim.summary)
``margin``          the semi-axis scale factor guidance used (``auto`` resolved)
``steps``, ``wall_time_s``
                    steps run and wall-clock time of the case on its worker, s
``log``             the case's MCAP file, when per-case logs were asked for
``error``           the loader's or the run's message for invalid and failed cases

The table is CSV (streamed row by row) or Parquet (``.parquet``: streamed to a CSV
beside it and converted when the sweep ends or is interrupted; needs pyarrow).
"""

from __future__ import annotations

import csv
import difflib
import functools
import itertools
import json
import math
import os
import pathlib
import re
import time
import typing
import uuid
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

import yaml

from cosim.errors import InputError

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
    "look_ahead": ("guidance.look_ahead_s",),
    "bank_limit": ("ownship.bank_limit_deg",),
    "duration": ("simulation.duration_s",),
}

STATUSES = ("ok", "invalid", "failed", "interrupted")
_STATUS_OF = {"complete": "ok"}  # RunResult.status -> table status

_OUTCOME_HEAD = ("min_miss_m", "max_intrusion_m", "intruded")
_TARGET_FIELDS = ("min_miss_m", "t_min_miss_s", "intrusion_m")
_OUTCOME_TAIL = ("path_deviation_m", "peak_bank_deg", "margin", "steps", "wall_time_s")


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

    A key is valid when every part names a field of the scenario format (README.md) and
    every list index exists in ``base`` (``targets[2]`` needs three targets).
    """
    from cosim.scenario import ScenarioSpec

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
        values = yaml.safe_load(f"[{text}]")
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
    if len({json.dumps(v, sort_keys=True) for v in values}) != len(values):
        raise InputError(f"{origin}: '{name}' lists a value twice ({values})")
    return Axis(name=name, keys=keys, values=tuple(values))


def _linspace(spec: dict[str, Any], origin: str) -> list[float]:
    unknown = set(spec) - {"start", "stop", "num"}
    if unknown or not {"start", "stop", "num"} <= set(spec):
        raise InputError(
            f"{origin}: a value range is a mapping with start, stop and num, got {spec}"
        )
    num = spec["num"]
    if not isinstance(num, int) or num < 1:
        raise InputError(f"{origin}: num must be a whole number >= 1, got {num!r}")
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


@dataclass(frozen=True)
class Sweep:
    """A base scenario, fixed overrides and the axes of the grid."""

    name: str
    base: dict[str, Any]
    origin: str
    axes: tuple[Axis, ...]
    fixed: dict[str, Any] = field(default_factory=dict)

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
            out.append(Case(index=i, labels=labels, scenario=self.base, overrides=overrides))
        return out


def _read_yaml_mapping(path: pathlib.Path, what: str) -> dict[str, Any]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{path}: {what} file not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read {what} file ({exc})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise InputError(f"{path}: YAML syntax error: {exc}") from None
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
    for text in vary:
        key, values = parse_assignment(text, option="--vary")
        axes_values[key] = values
    fixed_values = dict(file_set)
    for text in sets:
        key, values = parse_assignment(text, option="--set")
        if len(values) != 1:
            raise InputError(f"--set {text!r}: give one value (use --vary for several)")
        fixed_values[key] = values[0]
    if not axes_values:
        raise InputError(
            f"{path}: nothing to vary; give --vary KEY=V1,V2,... or a sweep file with 'vary:'"
        )
    axes = tuple(
        make_axis(k, v, base, origin="--vary" if k not in file_axes else f"{path}: vary")
        for k, v in axes_values.items()
    )
    fixed: dict[str, Any] = {}
    for key, value in fixed_values.items():
        for k in expand_key(key):
            check_key(k, base, origin="--set")
            fixed[k] = value
    varied = {k for a in axes for k in a.keys}
    both = sorted(varied & set(fixed))
    if both:
        raise InputError(f"--set: {', '.join(both)} is also varied; give it once")
    sweep = Sweep(name=name, base=base, origin=origin, axes=axes, fixed=fixed)
    # the base itself must load (with the fixed overrides): otherwise every case is invalid
    from cosim.scenario import parse_scenario

    parse_scenario(base, origin=origin, overrides=fixed or None)
    return sweep


# --------------------------------------------------------------------------- rows


def table_columns(labels: Sequence[str], target_names: Sequence[str]) -> list[str]:
    """Column names of a table with these label columns and targets (module notes)."""
    cols = ["case", "status", *labels, *_OUTCOME_HEAD]
    for name in target_names:
        cols.extend(f"{name}.{f}" for f in _TARGET_FIELDS)
    cols.extend(_OUTCOME_TAIL)
    cols.extend(("log", "error"))
    return cols


def _cell(value: Any) -> Any:
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    return value


def result_row(case: Case, res, margin: float | None, wall: float) -> dict[str, Any]:
    """A table row from a case and its RunResult."""
    row: dict[str, Any] = {"case": case.index, "status": _STATUS_OF.get(res.status, res.status)}
    row.update({k: _cell(v) for k, v in case.labels.items()})
    if res.targets:
        row["min_miss_m"] = min(t.min_miss_distance_m for t in res.targets)
        row["max_intrusion_m"] = max(t.max_intrusion_m for t in res.targets)
        row["intruded"] = any(t.intruded for t in res.targets)
    for i, t in enumerate(res.targets):
        row[f"#{i}.min_miss_m"] = t.min_miss_distance_m
        row[f"#{i}.t_min_miss_s"] = t.time_of_min_miss_s
        row[f"#{i}.intrusion_m"] = t.max_intrusion_m
    row["path_deviation_m"] = res.path_deviation_m
    row["peak_bank_deg"] = res.peak_bank_deg
    row["margin"] = margin
    row["steps"] = res.steps
    row["wall_time_s"] = wall
    row["log"] = res.log
    row["error"] = res.error
    return row


def _error_row(case: Case, status: str, message: str, wall: float) -> dict[str, Any]:
    row: dict[str, Any] = {"case": case.index, "status": status}
    row.update({k: _cell(v) for k, v in case.labels.items()})
    row["wall_time_s"] = wall
    row["error"] = message
    return row


# --------------------------------------------------------------------------- workers


@dataclass(frozen=True)
class WorkerOptions:
    """What every task needs besides its cases."""

    fmu_paths: dict[int, str] = field(default_factory=dict)  # FMI version -> built plant
    mcap_dir: str | None = None
    assess: bool = False  # add the encounter resolvability columns (cosim.encounters)


_PLANTS: dict[tuple[str, int], Any] = {}


def _plant_for(scn, options: WorkerOptions):
    """The built-in plant, loaded once per worker process and reused across cases."""
    if scn.fmu != "builtin":
        return None
    path = options.fmu_paths.get(scn.fmi_version)
    if path is None or not os.path.isfile(path):
        from plant.build import build_fmu  # a remote worker builds (cached by hash)

        path = str(build_fmu(fmi_version=scn.fmi_version))
    key = (path, len(scn.targets))
    plant = _PLANTS.get(key)
    if plant is None:
        from cosim.plantsys import fmu_plant

        plant = _PLANTS[key] = fmu_plant(pathlib.Path(path), scn)
    return plant


REFERENCE_SPEED_MPS = 100.0  # designs are made here and scheduled to each case's speed


@functools.lru_cache(maxsize=64)
def _reference_gains(tau_phi_s: float, tau_theta_s: float, step_s: float):
    from cosim.run import _designed

    return _designed(tau_phi_s, tau_theta_s, step_s, REFERENCE_SPEED_MPS)


def sweep_gains(scn):
    """The tracker gains a case flies with: what ``cosim run`` would use, designed once
    per (tau_phi, tau_theta, step) per worker instead of once per speed.

    The design is speed-free: the tracker schedules the heading-error gains on
    ``V_H / speed_mps`` (guidance.design), so a design at one speed with ``k_psi`` (and
    its integral) scaled by ``V / V_ref`` is the design at ``V`` (equal to about 1e-13;
    tests/cosim/test_sweep.py checks it). Monte Carlo encounters draw a new speed each,
    and a design costs more than a short run. Gains with a delay model, and gains
    files, are taken as ``cosim run`` takes them.
    """
    import dataclasses

    from cosim.run import scenario_gains

    if scn.gains_path is not None:
        return scenario_gains(scn)
    try:
        ref = _reference_gains(scn.tau_phi_s, scn.tau_theta_s, scn.step_s)
    except ValueError:  # no design for these lags and step: let cosim.run say why
        return scenario_gains(scn)
    if ref.delay_steps or ref.k_bank_delay or ref.k_pitch_delay:
        return scenario_gains(scn)
    ratio = scn.speed / ref.speed_mps
    return dataclasses.replace(
        ref, k_psi=ref.k_psi * ratio, k_psi_int=ref.k_psi_int * ratio, speed_mps=scn.speed
    )


def fly(scn, margin: float, *, plant=None, mcap_dir: str | None = None, observers=()):
    """Fly one case as ``cosim.run.run_scenario`` does (summary, optional MCAP log), with
    :func:`sweep_gains` and any more ``observers``; returns the RunResult."""
    from cosim.master import Master
    from cosim.summary import SummaryObserver

    gains = sweep_gains(scn)
    if plant is None:
        from cosim.plantsys import make_plant

        plant = make_plant(scn)
    summary = SummaryObserver()
    obs: list[Any] = [summary]
    if mcap_dir is not None:
        from cosim.mcaplog import McapObserver, new_log_path

        path = new_log_path(mcap_dir, scn.name)
        summary.log_path = str(path)
        obs.append(McapObserver(path, summary=summary))
    obs.extend(observers)
    Master(scn, plant, gains, margin, obs).run()
    assert summary.result is not None
    return summary.result


def run_case(case: Case, options: WorkerOptions) -> dict[str, Any]:
    """Run one case; return its table row. Never raises for a bad case."""
    from cosim.run import scenario_margin
    from cosim.scenario import parse_scenario

    t0 = time.perf_counter()
    try:
        overrides = dict(case.overrides)
        if options.mcap_dir is not None:
            base_name = overrides.get("name", case.scenario.get("name") or "sweep")
            overrides["name"] = f"{base_name}-case{case.index:05d}"
        scn = parse_scenario(case.scenario, origin=f"case {case.index}", overrides=overrides)
        margin = scenario_margin(scn)
    except InputError as exc:
        return _error_row(case, "invalid", str(exc), time.perf_counter() - t0)
    except Exception as exc:  # a bug in a margin rule or loader: report it, keep going
        return _error_row(case, "failed", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
    watch = []
    if options.assess:
        from cosim.encounters import ReactionStates

        watch.append(ReactionStates(scn))
    try:
        res = fly(
            scn, margin, plant=_plant_for(scn, options), mcap_dir=options.mcap_dir, observers=watch
        )
    except InputError as exc:
        row = _error_row(case, "invalid", str(exc), time.perf_counter() - t0)
    except Exception as exc:
        row = _error_row(case, "failed", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
    else:
        row = result_row(case, res, margin, time.perf_counter() - t0)
    if options.assess:
        from cosim.encounters import assess

        row.update(assess(scn, margin, watch[0].states).as_columns())
    return row


def run_batch(cases: Sequence[Case], options: WorkerOptions) -> list[dict[str, Any]]:
    """Run several cases in one task (the unit Dask schedules)."""
    return [run_case(c, options) for c in cases]


# --------------------------------------------------------------------------- table file


class TableWriter:
    """Appends rows to a CSV table as they arrive; converts to Parquet when closed.

    ``path`` ending in ``.parquet`` streams to ``<path>.partial.csv`` and writes the
    Parquet file (pyarrow) on :meth:`close`, interrupted or not; any other suffix is CSV.
    With ``resume`` an existing table is continued (its header must match).
    """

    def __init__(
        self, path: str | pathlib.Path, columns: Sequence[str], *, resume: bool = False
    ) -> None:
        self.path = pathlib.Path(path)
        self.columns = list(columns)
        self.parquet = self.path.suffix == ".parquet"
        if self.parquet:
            _require_pyarrow()
            self.csv_path = self.path.with_name(self.path.name + ".partial.csv")
        else:
            self.csv_path = self.path
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.done: set[int] = set()
        existing = self.csv_path if self.csv_path.exists() else None
        if self.parquet and existing is None and self.path.exists():
            existing = self.path
        if existing is not None and not resume:
            raise InputError(
                f"{self.path}: the table exists; pass --resume to continue it, or choose "
                "another --out"
            )
        mode = "w"
        if existing is not None:
            header, rows = read_table_rows(existing)
            if header != self.columns:
                raise InputError(
                    f"{existing}: cannot resume: its columns differ from this sweep's "
                    f"(found {len(header)} columns, expected {len(self.columns)}); is it "
                    "the same sweep?"
                )
            # keep complete rows of finished cases (a killed writer may leave a cut line)
            kept = [
                r
                for r in rows
                if r.get(self.columns[-1]) is not None
                and str(r.get("case", "")).isdigit()
                and r.get("status") in ("ok", "invalid", "failed")
            ]
            self.done = {int(r["case"]) for r in kept}
            _write_csv(self.csv_path, self.columns, kept)
            mode = "a"
        self._file = open(self.csv_path, mode, newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=self.columns, restval="")
        if mode == "w":
            self._writer.writeheader()
            self._file.flush()

    def write(self, rows: Iterable[dict[str, Any]]) -> None:
        for row in rows:
            self._writer.writerow(row)
            self.done.add(int(row["case"]))
        self._file.flush()

    def close(self) -> None:
        """Close the file, rewritten in case order (every row kept); Parquet if asked."""
        if self._file.closed:
            return
        self._file.close()
        header, rows = read_table_rows(self.csv_path)
        rows.sort(key=lambda r: int(r["case"]))
        tmp = self.csv_path.with_name(self.csv_path.name + ".sorting")
        _write_csv(tmp, header, rows)
        os.replace(tmp, self.csv_path)
        if self.parquet:
            import pyarrow.csv as pacsv
            import pyarrow.parquet as pq

            table = pacsv.read_csv(self.csv_path)
            pq.write_table(table, self.path)
            self.csv_path.unlink()


def _require_pyarrow() -> None:
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        raise InputError(
            "a .parquet table needs pyarrow, which is not installed; use a .csv table"
        ) from None


def _write_csv(path: pathlib.Path, columns: Sequence[str], rows: Iterable[dict]) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(columns), restval="")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def read_table_rows(path: str | pathlib.Path) -> tuple[list[str], list[dict[str, str]]]:
    """Header and rows (as strings) of a sweep table, CSV or Parquet."""
    path = pathlib.Path(path)
    if path.suffix == ".parquet":
        _require_pyarrow()
        import pyarrow.parquet as pq

        table = pq.read_table(path)
        cols = table.column_names
        data = table.to_pylist()
        return cols, [{k: "" if v is None else str(v) for k, v in r.items()} for r in data]
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        return list(reader.fieldnames or []), rows


def read_table(path: str | pathlib.Path) -> list[dict[str, Any]]:
    """Rows of a sweep table with numbers, booleans and blanks decoded."""
    _, rows = read_table_rows(path)
    return [{k: decode_cell(v) for k, v in r.items()} for r in rows]


def decode_cell(text: str) -> Any:
    """A table cell back as a Python value: '' -> None, numbers, True/False, text."""
    if text == "":
        return None
    if text in ("True", "False", "true", "false"):
        return text in ("True", "true")
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


# --------------------------------------------------------------------------- running


@dataclass
class SweepRun:
    """What a finished or interrupted sweep produced."""

    table: pathlib.Path
    rows: list[dict[str, Any]]
    n_cases: int
    skipped: int
    interrupted: bool
    wall_time_s: float
    n_workers: int

    @property
    def counts(self) -> dict[str, int]:
        out = dict.fromkeys(STATUSES, 0)
        for r in self.rows:
            out[r["status"]] = out.get(r["status"], 0) + 1
        return out


def default_workers() -> int:
    """Worker processes for a local cluster: one per usable core."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover (not Linux)
        return max(1, os.cpu_count() or 1)


def auto_batch(n_cases: int, n_workers: int, tasks_per_worker: int = 16) -> int:
    """Cases per task: about ``tasks_per_worker`` tasks per worker, at most 50 cases."""
    return max(1, min(50, math.ceil(n_cases / (n_workers * tasks_per_worker))))


def _batches(cases: Sequence[Case], size: int) -> Iterator[list[Case]]:
    for i in range(0, len(cases), size):
        yield list(cases[i : i + size])


def prebuild_plants(cases: Sequence[Case]) -> dict[int, str]:
    """Build (or find in the cache) the built-in plant FMU for every FMI version used."""
    from plant.build import build_fmu

    versions = set()
    for c in cases:
        plant = dict(c.scenario.get("plant") or {})
        if c.overrides.get("plant.fmu", plant.get("fmu", "builtin")) != "builtin":
            continue
        versions.add(int(c.overrides.get("plant.fmi_version", plant.get("fmi_version", 2))))
    return {v: str(build_fmu(fmi_version=v)) for v in sorted(versions)}


def run_cases(
    cases: Sequence[Case],
    out: str | pathlib.Path,
    *,
    target_names: Sequence[str],
    extra_columns: Sequence[str] = (),
    scheduler: str | None = None,
    n_workers: int | None = None,
    batch: int | None = None,
    mcap_dir: str | pathlib.Path | None = None,
    assess: bool = False,
    resume: bool = False,
    progress: bool = True,
    desc: str = "sweep",
    on_rows: Callable[[list[dict[str, Any]]], None] | None = None,
) -> SweepRun:
    """Run cases on Dask and stream their rows to the table file ``out``.

    Parameters
    ----------
    cases : sequence of Case
        What to run (:meth:`Sweep.cases`, or encounters).
    out : path
        Table file (``.csv``, or ``.parquet`` with pyarrow).
    target_names : sequence of str
        Names used for the per-target columns (targets are matched by position).
    extra_columns : sequence of str
        Columns added after the labels (the encounter assessment).
    scheduler : str, optional
        Address of an existing Dask scheduler; default: a new ``LocalCluster``.
    n_workers : int, optional
        Workers of the local cluster (default: one per core); ignored with a scheduler.
    batch : int, optional
        Cases per task (default :func:`auto_batch`).
    mcap_dir : path, optional
        Write one MCAP log per case there.
    assess : bool
        Compute the encounter resolvability columns for each case.
    resume : bool
        Continue an existing table: cases already in it are not run again.
    progress : bool
        Show a tqdm progress bar (stderr).
    on_rows : callable, optional
        Called on the client with each finished task's rows (after they are written).

    Returns
    -------
    SweepRun
        Also when interrupted (Ctrl-C): ``interrupted`` is set and every row of every
        finished task is in the table.
    """
    labels: list[str] = []
    for c in cases:
        for k in c.labels:
            if k not in labels:
                labels.append(k)
    if mcap_dir is not None:
        try:
            pathlib.Path(mcap_dir).mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(f"--mcap {mcap_dir}: cannot create the log folder ({exc})") from None
    columns = table_columns([*labels, *extra_columns], target_names)
    writer = TableWriter(out, columns, resume=resume)
    todo = [c for c in cases if c.index not in writer.done]
    skipped = len(cases) - len(todo)
    rename = {
        f"#{i}.{f}": f"{name}.{f}" for i, name in enumerate(target_names) for f in _TARGET_FIELDS
    }
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    interrupted = False
    workers = 0
    try:
        if todo:
            fmu_paths = prebuild_plants(todo)
            options = WorkerOptions(
                fmu_paths=fmu_paths,
                mcap_dir=None if mcap_dir is None else str(pathlib.Path(mcap_dir).resolve()),
                assess=assess,
            )
            with _client(scheduler, n_workers) as client:
                workers = max(1, len(client.scheduler_info(n_workers=-1)["workers"]))
                size = batch or auto_batch(len(todo), workers)
                interrupted = _stream(
                    client, todo, size, options, writer, rows, rename, progress, desc, on_rows
                )
    except KeyboardInterrupt:
        interrupted = True
    finally:
        writer.close()
    rows.sort(key=lambda r: r["case"])
    return SweepRun(
        table=pathlib.Path(out),
        rows=rows,
        n_cases=len(cases),
        skipped=skipped,
        interrupted=interrupted,
        wall_time_s=time.perf_counter() - t0,
        n_workers=workers,
    )


def _stream(client, todo, size, options, writer, rows, rename, progress, desc, on_rows) -> bool:
    """Submit the batches and write rows as tasks finish; True if interrupted.

    SIGINT (Ctrl-C) and SIGTERM only set a flag here (in the main thread): the loop
    polls for finished tasks, so it notices the flag within a fraction of a second
    wherever Dask's client code happens to be, cancels what is left and returns.
    """
    from distributed import as_completed
    from tqdm import tqdm

    token = uuid.uuid4().hex[:8]  # keys unique on a shared scheduler
    futures = []
    batches: dict[str, list[Case]] = {}
    for i, b in enumerate(_batches(todo, size)):
        f = client.submit(run_batch, b, options, pure=False, key=f"{_slug(desc)}-{token}-{i}")
        futures.append(f)
        batches[f.key] = b
    bar = tqdm(total=len(todo), unit="case", desc=desc, disable=not progress, smoothing=0.1)
    stop = _StopFlag()
    try:
        with stop:
            pending = as_completed(futures)
            while not pending.is_empty():
                if stop.raised:
                    raise KeyboardInterrupt
                finished = pending.next_batch(block=False)
                if not finished:
                    time.sleep(0.05)
                    continue
                for fut in finished:
                    batch_rows = _batch_rows(fut, batches[fut.key])
                    fixed = [{rename.get(k, k): v for k, v in r.items()} for r in batch_rows]
                    # a case with more targets than the header names keeps the first ones
                    fixed = [{k: v for k, v in r.items() if not k.startswith("#")} for r in fixed]
                    writer.write(fixed)
                    rows.extend(fixed)
                    bar.update(len(fixed))
                    if on_rows is not None:
                        on_rows(fixed)
    except KeyboardInterrupt:
        client.cancel(futures)
        return True
    finally:
        bar.close()
    return False


def _batch_rows(fut, cases: Sequence[Case]) -> list[dict[str, Any]]:
    """The rows a finished task returned; ``failed`` rows if the task itself failed
    (a worker process that died, a result that could not be sent back)."""
    if fut.status == "finished":
        try:
            return fut.result()
        except Exception as exc:  # pragma: no cover (lost between status and result)
            error = exc
    else:
        error = fut.exception()
    message = f"task failed: {type(error).__name__}: {error}"
    return [_error_row(c, "failed", message, 0.0) for c in cases]


class _StopFlag:
    """While active (main thread only), SIGINT and SIGTERM set ``raised`` instead of
    interrupting wherever the main thread is."""

    def __init__(self) -> None:
        self.raised = False
        self._previous: dict[int, Any] = {}

    def _handler(self, signum, frame) -> None:
        self.raised = True

    def __enter__(self) -> _StopFlag:
        import signal
        import threading

        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                try:
                    self._previous[sig] = signal.signal(sig, self._handler)
                except (ValueError, OSError):  # pragma: no cover
                    pass
        return self

    def __exit__(self, *exc) -> None:
        import signal

        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()


class _client:
    """A Dask client on an existing scheduler, or on a fresh LocalCluster."""

    def __init__(self, scheduler: str | None, n_workers: int | None) -> None:
        self.scheduler = scheduler
        self.n_workers = n_workers
        self.cluster = None
        self.client = None

    def __enter__(self):
        from distributed import Client, LocalCluster

        if self.scheduler is not None:
            try:
                self.client = Client(self.scheduler, timeout="10s")
            except (OSError, TimeoutError) as exc:
                raise InputError(f"--scheduler {self.scheduler}: cannot connect ({exc})") from None
            return self.client
        self.cluster = LocalCluster(
            n_workers=self.n_workers or default_workers(),
            threads_per_worker=1,
            processes=True,
            dashboard_address="127.0.0.1:0",
        )
        self.client = Client(self.cluster)
        return self.client

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def run_sweep(sweep: Sweep, out: str | pathlib.Path, **kwargs: Any) -> SweepRun:
    """Run every case of ``sweep`` (see :func:`run_cases` for the options)."""
    from cosim.scenario import parse_scenario

    base = parse_scenario(sweep.base, origin=sweep.origin, overrides=sweep.fixed or None)
    kwargs.setdefault("desc", sweep.name)
    return run_cases(sweep.cases(), out, target_names=[t.name for t in base.targets], **kwargs)


def default_table_path(
    name: str, log_dir: str | pathlib.Path = "logs", suffix: str = ".csv", prefix: str = "sweep"
) -> pathlib.Path:
    """``logs/<prefix>-<name>-<UTC time>.csv``."""
    stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
    return pathlib.Path(log_dir) / f"{prefix}-{_slug(name)}-{stamp}{suffix}"


# --------------------------------------------------------------------------- plots


def _numeric(values: Sequence[Any]) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def _key(value: Any) -> str:
    return json.dumps(value, sort_keys=True)


def plot_sweep(
    rows: Sequence[dict[str, Any]],
    axes: Sequence[Axis],
    out_dir: str | pathlib.Path,
    stem: str,
    *,
    metric: str = "min_miss_m",
) -> list[pathlib.Path]:
    """PNG plots of a sweep: clearance against each axis, a heat map per pair of axes.

    Clearance is ``metric`` (default the smallest miss distance over the targets, m;
    negative is an intrusion). Against one axis, each combination of the other axes is a
    line when there are at most six, otherwise the median with the min-max band. A heat
    map shows the worst (smallest) clearance over the other axes for each pair of values.
    Invalid and failed cases are left out (blank cells). Returns the files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import TwoSlopeNorm

    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    ok = [r for r in rows if r.get("status") == "ok" and r.get(metric) is not None]
    written: list[pathlib.Path] = []

    def value_of(r, axis):
        v = r.get(axis.name)
        if isinstance(v, str) and v[:1] in "[{":
            v = json.loads(v)
        return v

    for axis in axes:
        others = [a for a in axes if a is not axis]
        values = list(axis.values)
        numeric = _numeric(values)
        xs = values if numeric else list(range(len(values)))
        index = {_key(v): i for i, v in enumerate(values)}
        groups: dict[tuple, list[float]] = {}
        for r in ok:
            g = tuple(_key(value_of(r, a)) for a in others)
            arr = groups.setdefault(g, [math.nan] * len(values))
            i = index.get(_key(value_of(r, axis)))
            if i is not None:
                arr[i] = float(r[metric])
        fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
        if len(groups) <= 6:
            for g, ys in sorted(groups.items()):
                label = ", ".join(
                    f"{a.name}={json.loads(k)}" for a, k in zip(others, g, strict=True)
                )
                ax.plot(xs, ys, "o-", label=label or None)
            if others:
                ax.legend(fontsize=8)
        else:
            data = np.array(list(groups.values()), dtype=float)
            with np.errstate(all="ignore"):
                import warnings

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    med = np.nanmedian(data, axis=0)
                    lo, hi = np.nanmin(data, axis=0), np.nanmax(data, axis=0)
            ax.fill_between(xs, lo, hi, alpha=0.25, label=f"min-max over {len(groups)} others")
            ax.plot(xs, med, "o-", label="median")
            ax.legend(fontsize=8)
        ax.axhline(0.0, color="tab:red", lw=1, ls="--")
        if not numeric:
            ax.set_xticks(xs, [str(v) for v in values])
        ax.set_xlabel(f"{axis.name} ({', '.join(axis.keys)})")
        ax.set_ylabel("clearance: min miss distance (m)")
        ax.set_title(f"{stem}: clearance against {axis.name}")
        ax.grid(True, alpha=0.3)
        path = out_dir / f"{stem}-clearance-{_slug(axis.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    for ax1, ax2 in itertools.combinations(axes, 2):
        grid = np.full((len(ax2.values), len(ax1.values)), np.nan)
        i1 = {_key(v): i for i, v in enumerate(ax1.values)}
        i2 = {_key(v): i for i, v in enumerate(ax2.values)}
        for r in ok:
            a, b = i1.get(_key(value_of(r, ax1))), i2.get(_key(value_of(r, ax2)))
            if a is None or b is None:
                continue
            v = float(r[metric])
            grid[b, a] = v if math.isnan(grid[b, a]) else min(grid[b, a], v)
        fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
        finite = grid[np.isfinite(grid)]
        if finite.size:
            lo, hi = float(finite.min()), float(finite.max())
            span = max(abs(lo), abs(hi), 1e-9)
            norm = TwoSlopeNorm(vcenter=0.0, vmin=min(lo, -1e-3 * span), vmax=max(hi, 1e-3 * span))
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="RdYlGn", norm=norm)
            fig.colorbar(im, ax=ax, label="worst clearance (m)")
        for (b, a), v in np.ndenumerate(grid):
            ax.text(
                a, b, "-" if math.isnan(v) else f"{v:.0f}", ha="center", va="center", fontsize=8
            )
        ax.set_xticks(range(len(ax1.values)), [str(v) for v in ax1.values])
        ax.set_yticks(range(len(ax2.values)), [str(v) for v in ax2.values])
        ax.set_xlabel(ax1.name)
        ax.set_ylabel(ax2.name)
        ax.set_title(f"{stem}: worst clearance (m)")
        path = out_dir / f"{stem}-heatmap-{_slug(ax1.name)}-{_slug(ax2.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def _slug(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_")


def axes_from_table(rows: Sequence[dict[str, Any]], names: Sequence[str]) -> list[Axis]:
    """Axes recovered from a table's label columns (for plotting a table later)."""
    out = []
    for name in names:
        seen: dict[str, Any] = {}
        for r in rows:
            v = r.get(name)
            seen.setdefault(_key(v), v)
        vals = list(seen.values())
        if _numeric(vals):
            vals.sort()
        out.append(Axis(name=name, keys=expand_key(name), values=tuple(vals)))
    return out


__all__ = [
    "ALIASES",
    "Axis",
    "Case",
    "Sweep",
    "SweepRun",
    "TableWriter",
    "WorkerOptions",
    "auto_batch",
    "check_key",
    "default_table_path",
    "load_sweep",
    "make_axis",
    "parse_assignment",
    "plot_sweep",
    "read_table",
    "run_batch",
    "run_case",
    "run_cases",
    "run_sweep",
    "table_columns",
]
