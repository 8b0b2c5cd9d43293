"""The doStep watchdog (cosim.watchdog): a stalled doStep is a fault, a second SIGINT
during one ends the run at once; either way the log is finalised to the last step.

The stall is tests/models/faulty_plant.py in mode ``sleep``: the doStep from t = 1 s
sleeps (30 s, or less for the in-process cases) before it steps.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from cosim.errors import RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario

STEP, DURATION, STALL_AT = 0.05, 2.0, 1.0
STALL_STEP = round(STALL_AT / STEP)  # 20


def the_log(logs):
    (path,) = logs.glob("*.mcap")
    return path, read_log(path)


def check_finalised(runlog, status):
    """Closed whole, with every step before the stalled one."""
    assert not runlog.truncated, runlog.note
    assert runlog.status == status
    assert runlog.steps == STALL_STEP
    np.testing.assert_allclose(runlog.t, np.arange(STALL_STEP) * STEP, atol=1e-12)
    assert "summary.json" in runlog.attachments
    # the doSteps were the compiled loop's (cosim.kernel): its watch view was taken over
    assert runlog.metadata["provenance"]["step_loop"] == "compiled"


def start(tmp_path, argv):
    env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(tmp_path / "unpack"))
    return subprocess.Popen(
        [sys.executable, "-m", "cosim.cli", *map(str, argv)],
        cwd=tmp_path,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


@pytest.mark.parametrize(
    ("timeout", "flag", "said"),
    [
        ("1", [], "simulation.step_timeout_s = 1 s"),
        ("", ["--step-timeout", "0.5"], "--step-timeout = 0.5 s"),
    ],
    ids=["scenario-key", "flag"],
)
def test_a_stalled_dostep_ends_the_run_as_a_fault(
    fault_scenario, timeout, flag, said, tmp_path, make_fault_variant, clean_error
):
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=STALL_AT, sleep_s=30)
    (tmp_path / "stall.yaml").write_text(fault_scenario("sleep.fmu", timeout, name="stall"))
    t0 = time.monotonic()
    proc = start(tmp_path, ["run", "stall.yaml", "--log-dir", "logs", *flag])
    out, err = proc.communicate(timeout=60)
    elapsed = time.monotonic() - t0
    message = clean_error(proc.returncode, err, expected_code=1)
    assert elapsed < 20, f"the 30 s doStep was waited for ({elapsed:.1f} s)"
    assert f"step {STALL_STEP} of 40 (t = 1.000000 s)" in message
    assert "FMU 'plant' (sleep.fmu): doStep did not return within " + said in message
    path, runlog = the_log(tmp_path / "logs")
    assert str(path.name) in message
    check_finalised(runlog, "failed")
    assert "did not return within" in runlog.error
    assert os.listdir(tmp_path / "unpack") == []  # the unpacked FMU is removed too
    assert out == ""


def test_a_second_sigint_ends_a_stalled_run_at_once(fault_scenario, tmp_path, make_fault_variant):
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=STALL_AT, sleep_s=30)
    (tmp_path / "stall.yaml").write_text(fault_scenario("sleep.fmu", name="stall"))
    proc = start(tmp_path, ["run", "stall.yaml", "--log-dir", "logs"])
    try:
        deadline = time.monotonic() + 60
        while not list((tmp_path / "logs").glob("*.mcap")):  # the run has started
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        time.sleep(1.0)  # 20 steps of a few microseconds, then the 30 s doStep
        proc.send_signal(signal.SIGINT)
        time.sleep(0.5)
        assert proc.poll() is None  # the first one waits for the step boundary
        t0 = time.monotonic()
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=20)
        assert time.monotonic() - t0 < 10
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "cosim: error" not in err
    assert "a second SIGINT during a doStep that had not returned" in err
    assert f"step {STALL_STEP} of 40" in err and "marked interrupted" in err
    _, runlog = the_log(tmp_path / "logs")
    check_finalised(runlog, "interrupted")
    assert os.listdir(tmp_path / "unpack") == []


def test_in_process_a_long_dostep_is_a_fault_once_it_returns(
    fault_scenario, tmp_path, make_fault_variant
):
    """Inside another program (the API, a sweep case) the step is not abandoned: it is
    timed, and a long one is a RunError when it returns."""
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=STALL_AT, sleep_s=1.0)
    path = tmp_path / "stall.yaml"
    path.write_text(fault_scenario("sleep.fmu", "0.2", name="stall"))
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    with pytest.raises(RunError) as info:
        run_scenario(scn, log_dir=tmp_path / "logs")
    message = str(info.value)
    assert f"step {STALL_STEP} of 40 (t = 1.000000 s)" in message
    assert "longer than simulation.step_timeout_s = 0.2 s" in message
    _, runlog = the_log(tmp_path / "logs")
    check_finalised(runlog, "failed")


def test_without_a_timeout_a_slow_step_is_no_fault(fault_scenario, tmp_path, make_fault_variant):
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=STALL_AT, sleep_s=0.3)
    path = tmp_path / "stall.yaml"
    path.write_text(fault_scenario("sleep.fmu", name="stall"))
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    assert run_scenario(scn, log=False).status == "complete"
