"""Tracker gains files: the YAML that ``cosim design`` writes and scenarios reference.

A gains file is one mapping: the entries of `guidance.design.TrackerGains.to_dict`
(the gains, what they were designed for, ``design_spec``) and, optionally, a
``report`` mapping with the linear analysis, for people; it is not read back::

    # Tracker gains: cosim design --tau-phi 0.5 --tau-theta 0.5 --step 0.05
    k_psi: 9.43
    k_bank: 0.223
    ...
    report:
      heading: {gain_margin_db: 39.0, phase_margin_deg: 88.0, ...}
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import importlib.metadata
import json
import os
import pathlib
import tempfile

import yaml

import guidance.design
from cosim.errors import InputError
from cosim.inputs import load_yaml, read_input_text, short_repr
from cosim.paths import output_mode
from cosim.scenario import Scenario
from guidance.design import DesignReport, GainsFormatError, TrackerGains, design_gains
from plant.build import cache_dir

__all__ = [
    "REFERENCE_SPEED_MPS",
    "design_key",
    "designed_gains",
    "memo_designed_gains",
    "read_gains_yaml",
    "report_dict",
    "scenario_gains",
    "study_gains",
    "write_gains_yaml",
]

_REPORT_KEY = "report"


def report_dict(report: DesignReport) -> dict:
    """The linear analysis as plain floats and lists, one mapping per loop."""
    out: dict = {}
    for loop, row in zip((report.heading, report.flight_path), report.rows(), strict=True):
        del row["loop"]
        row["gain_margin"] = float(loop.gain_margin)
        row["poles_z"] = [[float(p.real), float(p.imag)] for p in loop.poles]
        out[loop.name] = row
    out["designed_for"] = {
        "tau_phi_s": report.tau_phi_s,
        "tau_theta_s": report.tau_theta_s,
        "step_s": report.step_s,
        "speed_mps": report.speed_mps,
        "delay_steps": report.delay_steps,
    }
    return out


def write_gains_yaml(
    path: str | os.PathLike,
    gains: TrackerGains,
    report: DesignReport | None = None,
    *,
    comment: str | None = None,
) -> pathlib.Path:
    """Write ``gains`` (and, for people, ``report``) to a YAML file; return its path.

    The file is written to a temporary name beside ``path`` and moved into place, so a
    reader never sees half a file.
    """
    path = pathlib.Path(path)
    data = gains.to_dict()
    if report is not None:
        data[_REPORT_KEY] = report_dict(report)
    header = (
        "# Tracker gains for uav-cosim (guidance.tracker). Reference this file from a\n"
        "# scenario as tracker.gains; the 'report' section is information, not read back.\n"
    )
    if comment:
        header += "".join(f"# {line}\n" for line in comment.splitlines())
    text = header + yaml.safe_dump(data, sort_keys=False, default_flow_style=None)
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        os.fchmod(fd, output_mode(path))  # the user's usual mode, not mkstemp's 0600
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
        tmp = None
    except OSError as exc:
        raise InputError(f"{path}: cannot write the gains file: {exc.strerror or exc}") from None
    finally:  # an error or a signal between the two: no temporary file left behind
        if tmp is not None:
            pathlib.Path(tmp).unlink(missing_ok=True)
    return path


def read_gains_yaml(path: str | os.PathLike) -> TrackerGains:
    """Read a gains file written by `write_gains_yaml` (or by hand).

    Raises
    ------
    InputError
        Naming the file and, for bad content, the key and what would be accepted.
    """
    path = pathlib.Path(path)
    if not path.exists() and not path.is_symlink():
        raise InputError(
            f"{path}: gains file not found (write one with `cosim design ... --out {path}`)"
        )
    text = read_input_text(path, "gains")
    data, _ = load_yaml(text, str(path))
    if not isinstance(data, dict):
        raise InputError(
            f"{path}: a gains file is a mapping of k_psi, k_bank, k_gamma, tau_phi_s, ...; "
            f"got {type(data).__name__}"
        )
    data = dict(data)
    report = data.pop(_REPORT_KEY, None)
    if report is not None and not isinstance(report, dict):
        raise InputError(
            f"{path}: key '{_REPORT_KEY}': expected a mapping, got {short_repr(report)}"
        )
    for key in data:
        if not isinstance(key, str):
            raise InputError(f"{path}: key {short_repr(key)}: keys must be strings")
    try:
        gains = TrackerGains.from_dict(data)
    except GainsFormatError as exc:
        detail = str(exc).split(": ", 1)[1] if ": " in str(exc) else str(exc)
        if len(detail) > 200:  # guidance quotes the value whole
            detail = detail[:196] + " ..."
        raise InputError(f"{path}: key '{exc.key}': {detail}") from None
    _check_plausible(path, gains)
    return gains


def _check_plausible(path: pathlib.Path, gains: TrackerGains) -> None:
    """Reject gains that are unstable whatever the lag: the wrong feedback sign."""
    if not gains.k_psi > 0.0:
        raise InputError(
            f"{path}: key 'k_psi': {gains.k_psi!r} would not turn towards the reference; "
            "expected a number > 0"
        )
    if not gains.k_gamma > -1.0:
        raise InputError(
            f"{path}: key 'k_gamma': {gains.k_gamma!r} makes the flight-path loop unstable; "
            "expected a number > -1"
        )


def design_key(tau_phi_s: float, tau_theta_s: float, step_s: float, speed_mps: float) -> str:
    """Cache key of a default design: its inputs, the design code and python-control."""
    source = pathlib.Path(guidance.design.__file__).read_bytes()
    inputs = [repr(float(x)) for x in (tau_phi_s, tau_theta_s, step_s, speed_mps)]
    try:
        version = importlib.metadata.version("control")
    except importlib.metadata.PackageNotFoundError:  # pragma: no cover - a dependency
        version = "?"
    blob = json.dumps([inputs, hashlib.sha256(source).hexdigest(), version]).encode()
    return hashlib.sha256(blob).hexdigest()[:24]


def designed_gains(
    tau_phi_s: float, tau_theta_s: float, step_s: float, speed_mps: float
) -> TrackerGains:
    """Gains of the default design for these lags, step and speed, cached on disk.

    Designing imports python-control (about 2-3 s on this machine, most of a short run's
    start-up), so designs are kept as gains files under ``$XDG_CACHE_HOME/uav-cosim/gains``
    (beside the built FMUs), keyed by the inputs, the source of `guidance.design` and the
    python-control version. A cached file reads back to the same floats (YAML keeps the
    shortest repr); an unreadable or stale entry is designed again and replaced.
    """
    path = cache_dir() / "gains" / f"{design_key(tau_phi_s, tau_theta_s, step_s, speed_mps)}.yaml"
    try:
        data, _ = load_yaml(read_input_text(path, "cached gains"), str(path))
        data.pop(_REPORT_KEY, None)
        return TrackerGains.from_dict(data)
    except (InputError, AttributeError, GainsFormatError, TypeError, ValueError):
        pass  # not cached yet, or a damaged entry: design again
    gains = design_gains(tau_phi_s, tau_theta_s, step_s, speed_mps)
    try:
        write_gains_yaml(path, gains, comment="cached default design (cosim.gains.designed_gains)")
    except InputError:
        pass  # a read-only cache only costs the next run a design
    return gains


def scenario_gains(scn: Scenario) -> TrackerGains:
    """Tracker gains for a scenario: its gains file, or designed for its tau and step."""
    if scn.gains_path is not None:
        path = pathlib.Path(scn.gains_path)
        if not path.is_absolute() and scn.path is not None:
            path = scn.path.parent / path
        gains = read_gains_yaml(path)
        if abs(gains.step_s - scn.step_s) > 1e-9 * scn.step_s:
            raise InputError(
                f"{path}: gains were designed for step_s = {gains.step_s:g} s but the scenario's "
                f"simulation.step_s is {scn.step_s:g} s; the tracker runs at the design step "
                f"(redesign with: cosim design --step {scn.step_s:g} ...)"
            )
        return gains
    try:
        return memo_designed_gains(scn.tau_phi_s, scn.tau_theta_s, scn.step_s, scn.speed)
    except ValueError as exc:  # no gains meet the design floors for these lags and step
        raise InputError(
            f"{scn.path or scn.name}: cannot design tracker gains for ownship.tau_phi_s = "
            f"{scn.tau_phi_s:g} s, ownship.tau_theta_s = {scn.tau_theta_s:g} s and "
            f"simulation.step_s = {scn.step_s:g} s: {exc} (change the step or the lags, or "
            "give tracker.gains from `cosim design`)"
        ) from None


@functools.lru_cache(maxsize=256)
def memo_designed_gains(
    tau_phi_s: float, tau_theta_s: float, step_s: float, speed_mps: float
) -> TrackerGains:
    """:func:`designed_gains`, memoised in the process as well."""
    return designed_gains(tau_phi_s, tau_theta_s, step_s, speed_mps)


REFERENCE_SPEED_MPS = 100.0  # study designs are made here and scheduled to each case's speed


def study_gains(scn: Scenario) -> TrackerGains:
    """The tracker gains a sweep case flies with: what ``cosim run`` would use, designed
    once per (tau_phi, tau_theta, step) per process instead of once per speed.

    The design is speed-free: the tracker schedules the heading-error gains on
    ``V_H / speed_mps`` (guidance.design), so a design at one speed with ``k_psi`` (and
    its integral) scaled by ``V / V_ref`` is the design at ``V`` (equal to about 1e-13;
    tests/cosim/studies/test_sweep.py checks it). Monte Carlo encounters draw a new speed each,
    and a design costs more than a short run. Gains with a delay model, and gains
    files, are taken as ``cosim run`` takes them.
    """
    if scn.gains_path is not None:
        return scenario_gains(scn)
    try:
        ref = memo_designed_gains(scn.tau_phi_s, scn.tau_theta_s, scn.step_s, REFERENCE_SPEED_MPS)
    except ValueError:  # no design for these lags and step: let scenario_gains say why
        return scenario_gains(scn)
    if ref.delay_steps or ref.k_bank_delay or ref.k_pitch_delay:
        return scenario_gains(scn)
    ratio = scn.speed / ref.speed_mps
    return dataclasses.replace(
        ref, k_psi=ref.k_psi * ratio, k_psi_int=ref.k_psi_int * ratio, speed_mps=scn.speed
    )
