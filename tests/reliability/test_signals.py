"""Signals on a real ``cosim run`` process with the built-in FMU.

SIGINT (and SIGTERM) stop the run at the next step boundary: it finishes, prints its
summary, exits 130, and its log is closed whole and marked interrupted. SIGKILL leaves no
chance to close anything: the file is still readable up to its last complete chunk, the
trajectory in it is the one the run flew, and ``cosim analyze`` reads it and says it is
truncated.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import time

import numpy as np
import pytest

from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from cosim.slaves.factory import builtin_plant

STEP = 0.01
LONG = f"""\
name: long
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  goal_m: [200000, 0, 1000]
targets:
  - name: oncoming
    position_m: [9000, 100, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: {STEP}, duration_s: 3000}}
"""
# 300,000 steps paced at 50x real time: a minute if no signal comes
REALTIME = "50"


def start(tmp_path, cosim_command):
    (tmp_path / "long.yaml").write_text(LONG)
    env = dict(os.environ)
    proc = subprocess.Popen(
        [*cosim_command, "run", "long.yaml", "--log-dir", "logs", "--realtime", REALTIME],
        cwd=tmp_path,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        text=True,
        env=env,
    )
    return proc


def wait_for_log(proc, logs, min_bytes: int, timeout: float = 120.0):
    """The run's log once it holds at least ``min_bytes`` (the run is flying by then)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        files = list(logs.glob("*.mcap")) if logs.exists() else []
        if files and files[0].stat().st_size >= min_bytes:
            return files[0]
        if proc.poll() is not None:
            _, err = proc.communicate()
            pytest.fail(f"cosim run ended early ({proc.returncode}): {err}")
        time.sleep(0.05)
    pytest.fail("the run's log did not grow in time")


@pytest.fixture
def cosim_command():
    import sys

    return [sys.executable, "-m", "cosim.cli"]


@pytest.fixture
def running(tmp_path, cosim_command, plant_fmu2):
    """A started ``cosim run`` of a long scenario; killed at teardown if still alive."""
    proc = start(tmp_path, cosim_command)
    yield proc
    if proc.poll() is None:
        proc.kill()
        proc.communicate()


def _check_steps(runlog, first_t=0.0):
    assert runlog.steps > 0
    k = np.rint((runlog.t - first_t) / STEP)
    np.testing.assert_array_equal(k, np.arange(runlog.steps))
    assert np.isfinite(runlog.own_pos).all()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_interrupt_finishes_with_a_readable_log_marked_interrupted(running, tmp_path, sig):
    logs = tmp_path / "logs"
    path = wait_for_log(running, logs, min_bytes=100_000)
    running.send_signal(sig)
    out, err = running.communicate(timeout=60)
    assert running.returncode == 130, err
    assert "Traceback" not in err
    assert "interrupted after" in err and "marked interrupted" in err
    assert "long: interrupted" in out and str(path.name) in out
    runlog = read_log(path)
    assert not runlog.truncated, runlog.note
    assert runlog.status == "interrupted"
    assert runlog.metadata["run"]["status"] == "interrupted"
    _check_steps(runlog)
    assert runlog.steps < 300_001
    summary = json.loads(runlog.attachments["summary.json"])
    assert summary["status"] == "interrupted"
    assert summary["steps"] == runlog.steps - 1
    assert [p.name for p in logs.iterdir()] == [path.name]


def test_sigkill_leaves_a_truncated_but_readable_log(running, tmp_path, cosim_command):
    logs = tmp_path / "logs"
    path = wait_for_log(running, logs, min_bytes=600_000)
    running.send_signal(signal.SIGKILL)
    running.communicate(timeout=60)
    assert running.returncode == -signal.SIGKILL
    size = path.stat().st_size

    runlog = read_log(path)
    assert runlog.truncated
    assert runlog.status == "truncated"
    assert "killed run" in runlog.note or "footer" in runlog.note
    _check_steps(runlog)
    k = runlog.steps
    assert k >= 1000  # several flushed chunks made it to the disk
    assert "scenario.yaml" in runlog.attachments

    # What the truncated log holds is the run that was flown, bit for bit: the same
    # scenario, cut to those steps, flown again in this process gives the same states.
    text = LONG.replace("duration_s: 3000", f"duration_s: {(k - 1) * STEP:.2f}")
    scn = parse_scenario(text)
    again = []

    class Keep:
        def simulation_initialized(self, ctx):
            pass

        def step_complete(self, rec):
            again.append(rec.own.copy())

        def simulation_finished(self, status, error):
            pass

    run_scenario(scn, plant=builtin_plant(scn), log=False, observers=[Keep()])
    again = np.array(again)
    assert again.shape[0] == k
    for j, name in enumerate(("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "v_h")):
        np.testing.assert_array_equal(runlog.own[name], again[:, j], err_msg=name)

    # cosim analyze reads it and says it is truncated (a real process, as a user would)
    proc = subprocess.run(
        [*cosim_command, "analyze", str(path), "--no-figures", "--json", "summary.json"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        stdin=subprocess.DEVNULL,
    )
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "is truncated" in proc.stderr
    assert f"analysed its {k} complete steps" in proc.stderr
    assert "long: truncated" in proc.stdout
    result = json.loads((tmp_path / "summary.json").read_text())
    assert result["truncated"] is True
    assert result["steps"] == k - 1
    assert path.stat().st_size == size  # reading never writes
