"""Helpers shared by the reliability tests: the CLI in-process and as a process, FMUs."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ROOT / "tests" / "models"


def run_cli(argv: list[str], capsys) -> tuple[int, str, str]:
    """``cosim.cli.main(argv)`` in this process: (exit code, stdout, stderr)."""
    from cosim.cli import main

    capsys.readouterr()
    try:
        code = main([str(a) for a in argv])
    except SystemExit as exc:  # argparse usage errors
        code = exc.code if isinstance(exc.code, int) else 1
    out, err = capsys.readouterr()
    return code, out, err


def cosim_command() -> list[str]:
    """The ``cosim`` entry point as a process: ``python -m cosim.cli``."""
    return [sys.executable, "-m", "cosim.cli"]


def run_process(
    argv: list[str], cwd: pathlib.Path, timeout: float = 300
) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env.pop("PYTHONWARNINGS", None)
    return subprocess.run(
        [*cosim_command(), *[str(a) for a in argv]],
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=timeout,
        env=env,
        stdin=subprocess.DEVNULL,
    )


def assert_one_clean_error(code: int, err: str, expected_code: int = 2) -> str:
    """One ``cosim: error:`` message, the expected exit code, no traceback; the message."""
    assert code == expected_code, err
    assert "Traceback" not in err, err
    assert "internal error" not in err, err
    assert err.count("cosim: error:") == 1, err
    return err[err.index("cosim: error:") :]


# --------------------------------------------------------------------------- FaultyPlant


@pytest.fixture(scope="session")
def faulty_fmu(tmp_path_factory) -> pathlib.Path:
    """tests/models/faulty_plant.py built with pythonfmu once (no fault configured)."""
    out = tmp_path_factory.mktemp("faulty-plant")
    fault = out / "fault.json"
    fault.write_text(json.dumps({"mode": "none"}))
    pythonfmu = pathlib.Path(sys.executable).with_name("pythonfmu")
    cmd = [str(pythonfmu)] if pythonfmu.exists() else [sys.executable, "-m", "pythonfmu"]
    subprocess.run(
        [*cmd, "build", "-f", str(MODELS / "faulty_plant.py"), "-d", str(out), str(fault)],
        check=True,
        capture_output=True,
        cwd=out,
    )
    return out / "FaultyPlant.fmu"


def fault_variant(
    base: pathlib.Path,
    dest: pathlib.Path,
    mode: str,
    at_s: float = 1.0,
    output: str = "y",
    **extra,
) -> pathlib.Path:
    """A copy of the FaultyPlant FMU whose resources/fault.json asks for ``mode``."""
    cfg = json.dumps({"mode": mode, "at_s": at_s, "output": output, **extra}).encode()
    with zipfile.ZipFile(base) as src, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as out:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/fault.json":
                data = cfg
            out.writestr(item, data)
    return dest


# --------------------------------------------------------------------------- as fixtures
# (test modules are imported with --import-mode=importlib and cannot import this file)


@pytest.fixture
def cli(capsys):
    """``cli(argv) -> (code, stdout, stderr)``: cosim.cli.main in this process."""
    return lambda argv: run_cli(argv, capsys)


@pytest.fixture
def cosim_process():
    """``cosim_process(argv, cwd) -> CompletedProcess``: ``python -m cosim.cli``."""
    return run_process


@pytest.fixture
def clean_error():
    """``clean_error(code, stderr, expected_code=2) -> message``: see assert_one_clean_error."""
    return assert_one_clean_error


@pytest.fixture
def make_fault_variant(faulty_fmu):
    """``make_fault_variant(dest, mode, at_s=1.0, output="y", **extra) -> path`` of a
    FaultyPlant copy (``extra``: more fault.json entries, such as ``sleep_s``)."""
    return lambda dest, mode, at_s=1.0, output="y", **extra: fault_variant(
        faulty_fmu, dest, mode, at_s, output, **extra
    )


FAULT_STEP_S, FAULT_DURATION_S = 0.05, 2.0  # the faulty FMU's scenarios: 40 steps


def fault_scenario_text(fmu: str, timeout: str = "", name: str = "faulty") -> str:
    """A scenario on the FMU file ``fmu`` (one target ahead, 40 steps of 50 ms), with
    ``simulation.step_timeout_s`` when ``timeout`` is given."""
    extra = f", step_timeout_s: {timeout}" if timeout else ""
    return f"""\
name: {name}
plant: {{fmu: {fmu}}}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: {FAULT_STEP_S}, duration_s: {FAULT_DURATION_S}{extra}}}
"""


@pytest.fixture
def fault_scenario():
    """``fault_scenario(fmu, timeout="", name="faulty") -> YAML text``: the scenario the
    fault tests fly on a FaultyPlant copy."""
    return fault_scenario_text
