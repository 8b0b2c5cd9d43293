"""``cosim controller build``: the guidance and the tracker of a scenario as an FMU.

:func:`build_controller_fmu` exports :mod:`cosim.controller.fmu_model` with pythonfmu
as an FMI 2.0 co-simulation FMU, ``UavController-<scenario>.fmu``. Everything the
scenario decides is resolved here, at build time, and written to
``resources/controller.json`` inside the FMU: the guidance mode and rate, the
look-ahead, the margin (``auto`` resolved by the lag-aware rule for each timing), the
bank and pitch limits, the own speed, the nominal direction or goal, the targets'
semi-axes, and two tracker designs for the scenario's lags and step: one for a master
that steps the controller before the plant (``delay_steps`` 0, cosim's master) and one
for a master that steps both together and so delivers every command a step late
(``delay_steps`` 1, libcosim, ecos). The FMU's ``delay_steps`` parameter picks one
(default 1). The FMU carries a copy of the ``guidance`` package (pythonfmu's project
files), so it runs where uav-cosim is not installed (it needs Python 3 with numpy).

Beside the FMU it writes ``UavController-<scenario>.map.yaml``, the controller map that
flies it from ``cosim run`` (``controller: {fmu: ..., map: ...}``): delay_steps 0 and
the margin for that timing. Results are cached under ``$XDG_CACHE_HOME/uav-cosim/
controllers`` by a hash of the settings and the sources; ``out_dir`` copies them out.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.metadata
import json
import os
import pathlib
import re
import shutil
import sys
import tempfile

import yaml

import guidance
from cosim.errors import InputError, RunError
from cosim.gains import scenario_gains
from cosim.margins import MAX_MARGIN, lag_clearance_m
from cosim.paths import safe_name
from cosim.scenario import Scenario
from guidance.design import design_gains
from guidance.flight import STATUS_CODES
from guidance.gains import TrackerGains
from plant import constants as plant_constants
from plant.build import cache_dir

__all__ = [
    "BUILT_IN_PARAMETERS",
    "DEFAULT_DELAY_STEPS",
    "MODEL_NAME",
    "ControllerBuild",
    "build_controller_fmu",
    "built_for_problems",
    "controller_config",
    "default_map",
    "timing_text",
]

MODEL_NAME = "UavController"
DEFAULT_DELAY_STEPS = 1  # the FMU's default: any master that steps it with the plant
_SCRIPT = pathlib.Path(__file__).with_name("fmu_model.py")
_MODULE = "uav_controller"  # the script's name inside the FMU


@dataclasses.dataclass(frozen=True)
class ControllerBuild:
    """What :func:`build_controller_fmu` made."""

    path: pathlib.Path  # the .fmu
    map_path: pathlib.Path  # the controller map for cosim's master
    warnings: tuple[str, ...]  # fmpy.validation.validate_fmu's findings
    config: dict  # resources/controller.json
    cached: bool  # taken from the cache, not built now


def _margin_for(scn: Scenario, delay_steps: int) -> float:
    """The margin for a timing: as given, or ``auto`` with ``delay_steps`` more steps of
    pure delay in the rule (cosim.margins)."""
    if scn.margin != "auto":
        return float(scn.margin)
    if not scn.targets:
        return 1.0
    s_min = min(float(min(t.semi_axes)) for t in scn.targets)
    d = lag_clearance_m(scn) + scn.speed * delay_steps * scn.step_s
    return min(MAX_MARGIN, max(1.0, 1.0 + d / s_min))


@functools.lru_cache(maxsize=32)
def _delayed_gains(gains: TrackerGains, delay_steps: int) -> TrackerGains:
    return design_gains(
        gains.tau_phi_s,
        gains.tau_theta_s,
        gains.step_s,
        gains.speed_mps,
        spec=gains.spec,
        delay_steps=delay_steps,
    )


def _gains_for(scn: Scenario) -> dict[str, TrackerGains]:
    """Tracker designs for delay 0 (the scenario's own: its gains file or the default
    design) and for delay 1 (the same lags, step, speed and spec, one step late)."""
    g0 = scenario_gains(scn)
    if g0.delay_steps != 0:
        raise InputError(
            f"{scn.path or scn.name}: tracker.gains: the gains file was designed for "
            f"delay_steps = {g0.delay_steps}; the controller FMU needs the undelayed design "
            "(delay_steps 0) and designs the delayed one itself"
        )
    try:
        g1 = _delayed_gains(g0, 1)
    except ValueError as exc:
        raise InputError(
            f"{scn.path or scn.name}: cannot design the one-step-delay tracker for "
            f"ownship.tau_phi_s = {scn.tau_phi_s:g} s, ownship.tau_theta_s = "
            f"{scn.tau_theta_s:g} s and simulation.step_s = {scn.step_s:g} s: {exc}"
        ) from None
    return {"0": g0, "1": g1}


def controller_config(scn: Scenario) -> dict:
    """The FMU's ``resources/controller.json`` for a scenario (plain JSON types)."""
    gains = _gains_for(scn)
    return {
        "format": 1,
        "scenario": scn.name,
        "start_s": float(scn.start_s),
        "duration_s": float(scn.duration_s),
        "step_s": float(scn.step_s),
        "guidance_every": int(scn.guidance_every),
        "mode": scn.guidance_mode,
        "look_ahead_s": float(scn.look_ahead_s),
        "margin_rule": "auto" if scn.margin == "auto" else "fixed",
        "margin": {d: _margin_for(scn, int(d)) for d in ("0", "1")},
        "bank_limit_rad": float(scn.bank_limit_rad),
        "pitch_limit_rad": float(scn.pitch_limit_rad),
        "speed_mps": float(scn.speed),
        "nominal_direction": [float(x) for x in scn.nominal_direction],
        "start_velocity": [float(x) for x in scn.velocity],
        "goal": None if scn.goal is None else [float(x) for x in scn.goal],
        "goal_capture_m": None if scn.goal_capture_m is None else float(scn.goal_capture_m),
        "seed": int(scn.seed),
        "target_names": [t.name for t in scn.targets],
        "semi_axes": [[float(x) for x in t.semi_axes] for t in scn.targets],
        # each region's orientation (cosim.regions): null, "velocity" or a rotation matrix
        "orientations": [_orientation_json(t.orientation) for t in scn.targets],
        "gains": {d: g.to_dict() for d, g in gains.items()},
        "default_delay_steps": DEFAULT_DELAY_STEPS,
        "status_codes": dict(STATUS_CODES),
    }


def _orientation_json(orientation):
    """`Target.orientation` as JSON: None, "velocity" or a (3, 3) list of lists."""
    if orientation is None or isinstance(orientation, str):
        return orientation
    return [[float(x) for x in row] for row in orientation]


#: the parameters of an exported UavController that hold what it was built for
BUILT_IN_PARAMETERS = re.compile(
    r"target\d+_[abc]|design_tau_(phi|theta)|(bank|pitch)_limit|speed|look_ahead|margin|"
    r"guidance_(mode|every)|has_goal|goal_[xyz]|goal_capture|nominal_[xyz]|delay_steps"
)


def built_for_problems(values: dict, scn: Scenario, delay_steps: int) -> list[str]:
    """What an exported UavController flies that differs from ``scn``: one line per
    variable, from ``values`` (the FMU's parameters after set-up, by name: what it was
    built with, or what its map set). Empty when it was built for this scenario.

    Checked: the target slots and their semi-axes, the lags the tracker was designed
    for, the bank and pitch limits, the guidance mode, rate, look-ahead and margin (for
    ``delay_steps``), the own speed, the nominal direction and the goal.
    """
    problems: list[str] = []

    def differ(a: float, b: float) -> bool:
        return not abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))

    def real(name: str, want: float, what: str, unit: str = "") -> None:
        got = values.get(name)
        if got is not None and differ(float(got), float(want)):
            problems.append(f"{name} = {float(got):.9g}{unit} but the scenario's {what} is "
                            f"{float(want):.9g}{unit}")  # fmt: skip

    slots = 0
    while f"target{slots + 1}_a" in values:
        slots += 1
    if slots != len(scn.targets):
        problems.append(
            f"{slots} target slot(s) (target<k>_a/b/c) but the scenario has "
            f"{len(scn.targets)} target(s)"
        )
    for k, t in enumerate(scn.targets[:slots], start=1):
        for axis, want in zip("abc", t.semi_axes.tolist(), strict=True):
            real(f"target{k}_{axis}", want, f"targets[{k - 1}].semi_axes_m ({t.name})", " m")
    real("design_tau_phi", scn.tau_phi_s, "ownship.tau_phi_s", " s")
    real("design_tau_theta", scn.tau_theta_s, "ownship.tau_theta_s", " s")
    real("bank_limit", scn.bank_limit_rad, "ownship.bank_limit_deg (in rad)", " rad")
    real("pitch_limit", scn.pitch_limit_rad, "ownship.pitch_limit_deg (in rad)", " rad")
    real("speed", scn.speed, "own speed", " m/s")
    real("look_ahead", scn.look_ahead_s, "guidance.look_ahead_s", " s")
    real("margin", _margin_for(scn, delay_steps), f"guidance.margin ({scn.margin})")
    mode = values.get("guidance_mode")
    want_mode = {"off": 0, "exact": 1, "paper": 2, "bands": 3}.get(scn.guidance_mode)
    if mode is not None and want_mode is not None and int(mode) != want_mode:
        problems.append(
            f"guidance_mode = {int(mode)} but the scenario's guidance.mode is "
            f"{scn.guidance_mode} ({want_mode}; 0 off, 1 exact, 2 paper, 3 bands)"
        )
    every = values.get("guidance_every")
    if every is not None and int(every) != scn.guidance_every:
        problems.append(
            f"guidance_every = {int(every)} steps but the scenario's guidance.rate_hz "
            f"{scn.guidance_rate_hz:g} is every {scn.guidance_every} steps"
        )
    has_goal = values.get("has_goal")
    if has_goal is not None and bool(has_goal) != (scn.goal is not None):
        problems.append(
            f"has_goal = {bool(has_goal)} but the scenario has "
            + ("a goal" if scn.goal is not None else "no goal")
        )
    elif scn.goal is not None:
        for axis, want in zip("xyz", scn.goal.tolist(), strict=True):
            real(f"goal_{axis}", want, "ownship.goal_m", " m")
        real("goal_capture", scn.goal_capture_m or 0.0, "goal capture radius", " m")
    for axis, want in zip("xyz", scn.nominal_direction.tolist(), strict=True):
        real(f"nominal_{axis}", want, "nominal direction")
    return problems


def default_map(n_slots: int, *, margin: float | None = None) -> dict:
    """The controller map of an exported UavController with ``n_slots`` target slots,
    for cosim's master (delay_steps 0; ``margin``, when given, set too)."""
    params: dict = {"delay_steps": 0}
    if margin is not None:
        params["margin"] = float(margin)
    return {
        "kind": "controller",
        "frame": "ENU",
        "ownship": {
            "position": {"vars": ["x", "y", "z"], "unit": "m"},
            "velocity": {"vars": ["vx", "vy", "vz"], "unit": "m/s"},
            "heading": {"var": "psi", "unit": "rad"},
            "pitch": {"var": "theta", "unit": "rad"},
            "bank": {"var": "phi", "unit": "rad"},
            "horizontal_speed": {"var": "V_H", "unit": "m/s"},
        },
        "commands": {
            "bank_cmd": {"var": "phi_com", "unit": "rad"},
            "pitch_cmd": {"var": "theta_com", "unit": "rad"},
        },
        "guidance": {"status": "status", "direction": {"vars": ["dir_x", "dir_y", "dir_z"]}},
        "targets": [
            {
                "position": {"vars": [f"target{k}_{a}" for a in "xyz"], "unit": "m"},
                "velocity": {"vars": [f"target{k}_v{a}" for a in "xyz"], "unit": "m/s"},
                "known": f"target{k}_known",
            }
            for k in range(1, n_slots + 1)
        ],
        "parameters": params,
    }


def timing_text(config: dict) -> str:
    """One paragraph: the master timing an exported controller was designed for."""
    h = config["step_s"]
    m0, m1 = config["margin"]["0"], config["margin"]["1"]
    margins = f"margin {m0:.6g}" if m0 == m1 else f"margin {m0:.6g} / {m1:.6g} (auto)"
    return (
        f"designed for a fixed communication step of {h:g} s from t0 = "
        f"{config['start_s']:g} s, guidance every {config['guidance_every']} steps; "
        f"delay_steps {config['default_delay_steps']} (default): the master steps the "
        "controller and the plant together, so the plant flies each command one step "
        "later (libcosim, ecos); delay_steps 0: it steps the controller first and gives "
        f"the plant the new command in the same step (cosim's master; the map sets it); "
        f"{margins} for delay_steps 0 / 1"
    )


def _source_digest(config_text: str) -> str:
    digest = hashlib.sha256(config_text.encode())
    root = pathlib.Path(guidance.__file__).parent
    for path in sorted(root.rglob("*.py")):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(path.read_bytes())
    digest.update(pathlib.Path(plant_constants.__file__).read_bytes())
    digest.update(_SCRIPT.read_bytes())
    digest.update(pathlib.Path(__file__).read_bytes())  # the build options and the map
    try:
        digest.update(importlib.metadata.version("pythonfmu").encode())
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover - a dependency
        pass
    return digest.hexdigest()[:16]


def _plant_constants(tmp: pathlib.Path) -> pathlib.Path:
    """A ``plant`` package holding only the plant's table of constants (guidance reads
    g from it), for the FMU's copy of guidance: the rest of plant/ builds FMUs and is
    not needed inside one."""
    out = tmp / "plant"
    out.mkdir()
    (out / "__init__.py").write_text("__all__: list[str] = []\n", encoding="utf-8")
    shutil.copyfile(pathlib.Path(plant_constants.__file__), out / "constants.py")
    return out


def _pythonfmu_build(script: pathlib.Path, dest: pathlib.Path, files: list[pathlib.Path]):
    from pythonfmu.builder import FmuBuilder

    # pythonfmu's builder leaves the script's folder on sys.path and its module in
    # sys.modules; take both back so a later build (or FMU) starts clean
    path_before = list(sys.path)
    try:
        # a fixed step: the tracker is designed for one communication step
        return FmuBuilder.build_FMU(
            script, dest=dest, project_files=files, canHandleVariableCommunicationStepSize=False
        )
    finally:
        sys.path[:] = path_before
        sys.modules.pop(_MODULE, None)


def build_controller_fmu(
    scn: Scenario, out_dir: str | os.PathLike | None = None, *, force: bool = False
) -> ControllerBuild:
    """Export the scenario's guidance and tracker as ``UavController-<name>.fmu``.

    Parameters
    ----------
    scn : Scenario
        The scenario whose settings the controller is built for (module notes).
    out_dir : path, optional
        Also write the FMU and its map into this folder (created) and return those
        paths; without it the cached files are returned.
    force : bool
        Build even if the cache holds this build.

    Raises
    ------
    InputError
        The scenario's tracker cannot be designed for both timings, or ``out_dir`` is
        not a folder.
    RunError
        pythonfmu failed to build the FMU.
    """
    try:
        import pythonfmu.builder  # noqa: F401
    except ImportError:  # pragma: no cover - a dependency
        raise RunError(
            "cosim controller build needs pythonfmu (pip install pythonfmu==0.7.0)"
        ) from None
    from fmpy.validation import validate_fmu

    if out_dir is not None and pathlib.Path(out_dir).exists():
        if not pathlib.Path(out_dir).is_dir():
            raise InputError(f"--out {out_dir}: is a file; give a directory for the FMU")
    config = controller_config(scn)
    text = json.dumps(config, indent=1, sort_keys=True)
    digest = _source_digest(text)
    stem = f"{MODEL_NAME}-{safe_name(scn.name)}"  # the same sanitiser as a run's log
    cache = cache_dir() / "controllers" / f"{stem}-{digest}"
    fmu, map_path = cache / f"{stem}.fmu", cache / f"{stem}.map.yaml"
    cached = fmu.is_file() and map_path.is_file() and not force
    if not cached:
        cache.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryDirectory(dir=cache.parent, prefix=".build-") as tmp:
            tmp = pathlib.Path(tmp)
            src = tmp / "src"
            src.mkdir()
            script = src / f"{_MODULE}.py"
            shutil.copyfile(_SCRIPT, script)
            cfg = src / "controller.json"
            cfg.write_text(text, encoding="utf-8")
            staged = tmp / "out"
            staged.mkdir()
            try:
                built = _pythonfmu_build(
                    script,
                    staged / f"{stem}.fmu",
                    [pathlib.Path(guidance.__file__).parent, _plant_constants(tmp), cfg],
                )
            except Exception as exc:  # pythonfmu raises what its model script raised
                raise RunError(f"pythonfmu could not build {stem}.fmu: {exc}") from exc
            header = (
                f"# Controller map of {stem}.fmu (cosim controller build "
                f"{scn.path or safe_name(scn.name)}):\n"
                f"# fly it with `controller: {{fmu: {stem}.fmu, "
                f"map: {stem}.map.yaml}}` in a scenario.\n# {timing_text(config)}\n"
            )
            data = default_map(len(scn.targets), margin=config["margin"]["0"])
            (staged / map_path.name).write_text(
                header + yaml.safe_dump(data, sort_keys=False), encoding="utf-8"
            )
            if pathlib.Path(built) != staged / fmu.name:  # pragma: no cover - pythonfmu's
                os.replace(built, staged / fmu.name)
            if cache.exists():
                shutil.rmtree(cache)
            os.replace(staged, cache)
    warnings = tuple(validate_fmu(str(fmu)))
    if out_dir is not None:
        out = pathlib.Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        for src_file in (fmu, map_path):
            shutil.copyfile(src_file, out / src_file.name)
        fmu, map_path = out / fmu.name, out / map_path.name
    return ControllerBuild(
        path=fmu, map_path=map_path, warnings=warnings, config=config, cached=cached
    )
