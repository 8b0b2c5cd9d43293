"""Faults inside the compiled step loop (cosim.kernel) are the Python loop's faults.

The faulty FMU (tests/models/faulty_plant.py) answers Error or Discard from doStep, or
turns an output NaN or 1e300 at t = 1 s; the run must stop at the same step with the
same message and keep the same steps and messages in its log with the kernel as without
it (COSIM_KERNEL=0), whether the fault falls on a guidance step (where the kernel's run
of steps begins) or between two. A doStep longer than the timeout is the same fault
too, and so are the watchdog's hard stop and a Ctrl-C in the middle of a run of steps.
"""

from __future__ import annotations

import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
from mcap.reader import make_reader

from cosim.errors import RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario


def messages(path: pathlib.Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _, ch, m in make_reader(f).iter_messages()
            if ch.topic != "/timing"  # wall clock
        ]


# Both loops of a case fly in one child process, which ends with os._exit: pythonfmu
# 0.7.0's exported FMUs (the faulty plant is one) read memory already freed by the exit
# handlers in their library finalizer (valgrind: finalizePythonInterpreter after
# __run_exit_handlers), so every copy loaded into a process is a chance of a heap abort
# when it exits. The test process itself loads none of these copies.
CHILD = """
import json, os, pathlib, sys
from cosim.errors import RunError
from cosim.run import run_scenario
scn, tmp = sys.argv[1], pathlib.Path(sys.argv[2])
out = {}
for loop in ("python", "compiled"):
    if loop == "python":
        os.environ["COSIM_KERNEL"] = "0"
    else:
        os.environ.pop("COSIM_KERNEL", None)
    try:
        run_scenario(scn, log_dir=tmp / loop, progress=False)
        out[loop] = None
    except RunError as exc:
        out[loop] = str(exc)
sys.stdout.write(json.dumps(out))
sys.stdout.flush()
os._exit(0)
"""


def run_both(scn: pathlib.Path, tmp_path: pathlib.Path) -> dict:
    env = dict(os.environ)
    env.pop("COSIM_KERNEL", None)
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(scn), str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    errors = json.loads(proc.stdout)
    out = {}
    for loop in ("python", "compiled"):
        assert errors[loop] is not None, f"the {loop} loop raised no RunError"
        (log,) = (tmp_path / loop).glob("*.mcap")
        runlog = read_log(log)
        message = errors[loop].replace(str(log), "LOG")
        step_loop = runlog.metadata["provenance"]["step_loop"]
        out[loop] = (message, runlog.steps, runlog.status, step_loop, messages(log))
    return out


CASES = [("error", "y"), ("discard", "y"), ("nan", "y"), ("huge", "y")]
CASES += [("nan", "target1_x"), ("huge", "target1_x")]  # a target's output
# guidance runs every other step (10 Hz at 50 ms): 1.0 s is a guidance step, 1.05 s not
AT = [1.0, 1.05]


@pytest.mark.parametrize("at_s", AT, ids=["on a guidance step", "between two"])
@pytest.mark.parametrize(("mode", "output"), CASES, ids=[f"{m}-{o}" for m, o in CASES])
def test_a_fault_stops_both_loops_alike(
    fault_scenario, mode, output, at_s, tmp_path, make_fault_variant
):
    make_fault_variant(tmp_path / f"{mode}.fmu", mode, at_s=at_s, output=output)
    scn = tmp_path / "faulty.yaml"
    scn.write_text(fault_scenario(f"{mode}.fmu"))
    out = run_both(scn, tmp_path)
    assert out["compiled"][3] == "compiled"
    assert out["python"][3].startswith("python")
    assert out["compiled"][:3] == out["python"][:3]
    assert f"step {round(at_s / 0.05)}" in out["compiled"][0]
    assert out["compiled"][4] == out["python"][4]  # every message, byte for byte


def test_a_long_dostep_is_the_same_fault_in_both_loops(
    fault_scenario, tmp_path, make_fault_variant
):
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=1.0, sleep_s=0.5)
    scn = tmp_path / "stall.yaml"
    scn.write_text(fault_scenario("sleep.fmu", "0.2"))
    out = run_both(scn, tmp_path)
    assert out["compiled"][3] == "compiled"
    msg_c, msg_p = out["compiled"][0], out["python"][0]
    assert "longer than simulation.step_timeout_s = 0.2 s" in msg_c
    # the measured duration differs run to run: compare what comes before and after it
    assert msg_c.split(" took ")[0] == msg_p.split(" took ")[0]
    assert msg_c.split(" longer than ")[1] == msg_p.split(" longer than ")[1]
    assert out["compiled"][1:3] == out["python"][1:3]
    assert out["compiled"][4] == out["python"][4]


def start(tmp_path, argv, loop: str):
    env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(tmp_path / "unpack"))
    env.pop("COSIM_KERNEL", None)
    if loop == "python":
        env["COSIM_KERNEL"] = "0"
    return subprocess.Popen(
        [sys.executable, "-m", "cosim.cli", *map(str, argv)],
        cwd=tmp_path,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_the_hard_stop_keeps_the_steps_of_the_run_of_steps_in_progress(
    fault_scenario, tmp_path, make_fault_variant
):
    """Guidance at 1 Hz: the doStep of step 30 stalls inside a run of steps that began at
    step 20. The watchdog's log must hold steps 0 to 29 in both loops."""
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=1.5, sleep_s=30)
    text = fault_scenario("sleep.fmu", "0.5") + "guidance: {rate_hz: 1}\n"
    (tmp_path / "stall.yaml").write_text(text)
    got = {}
    for loop in ("python", "compiled"):
        proc = start(tmp_path, ["run", "stall.yaml", "--log-dir", f"logs-{loop}"], loop)
        _, err = proc.communicate(timeout=60)
        assert proc.returncode == 1, err
        (log,) = (tmp_path / f"logs-{loop}").glob("*.mcap")
        runlog = read_log(log)
        assert runlog.metadata["provenance"]["step_loop"].startswith(loop)
        got[loop] = (runlog.steps, runlog.status, messages(log))
    assert got["compiled"][0] == 30
    assert got["compiled"] == got["python"]


def test_one_ctrl_c_ends_a_run_of_steps_at_the_next_step(
    fault_scenario, tmp_path, make_fault_variant
):
    """Guidance off: the kernel would run 40 steps at once. One SIGINT during the slow
    doStep of step 20 ends the run after that step, as the Python loop ends it. The
    doStep lasts 5 s so that a parent the loaded machine schedules late still signals
    inside it."""
    make_fault_variant(tmp_path / "slow.fmu", "sleep", at_s=1.0, sleep_s=5.0)
    text = fault_scenario("slow.fmu") + "guidance: {mode: 'off'}\n"
    (tmp_path / "slow.yaml").write_text(text)
    got = {}
    for loop in ("python", "compiled"):
        logs = tmp_path / f"logs-{loop}"
        proc = start(tmp_path, ["run", "slow.yaml", "--log-dir", logs.name], loop)
        try:
            deadline = time.monotonic() + 60
            while not list(logs.glob("*.mcap")):  # the run has started
                assert proc.poll() is None, proc.communicate()
                assert time.monotonic() < deadline
                time.sleep(0.02)
            time.sleep(1.5)  # inside the 5 s doStep of step 20
            proc.send_signal(signal.SIGINT)
            proc.communicate(timeout=30)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.communicate()
        (log,) = logs.glob("*.mcap")
        runlog = read_log(log)
        assert runlog.metadata["provenance"]["step_loop"].startswith(loop)
        got[loop] = (runlog.steps, runlog.status)
    assert got["compiled"] == got["python"] == (21, "interrupted")


def test_a_failed_get_outputs_inside_a_run_of_steps_is_raised(tmp_path, monkeypatch):
    """fmi2GetReal answers Error once, on its 57th call (inside a run of steps, not on a
    guidance step): both loops stop there with the same message; neither calls it again
    (after Error the FMU's outputs are not to be trusted)."""
    import ctypes

    from cosim.scenario import parse_scenario
    from cosim.slaves.fmu import FMUSlave

    real_load = FMUSlave._load_and_instantiate
    calls = []

    def load_with_a_failing_get(self):
        real_load(self)
        real_get = self._c_get
        proto = ctypes.CFUNCTYPE(
            ctypes.c_int,
            ctypes.c_void_p,
            ctypes.POINTER(ctypes.c_uint32),
            ctypes.c_size_t,
            ctypes.POINTER(ctypes.c_double),
        )

        def get(comp, vr, n, out):
            calls.append(1)
            if len(calls) == 57:
                return 3  # fmi2Error
            return real_get(comp, vr, n, out)

        self._c_get = proto(get)  # a C-callable function: the kernel calls it too
        self._keep = self._c_get

    monkeypatch.setattr(FMUSlave, "_load_and_instantiate", load_with_a_failing_get)
    path = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "pairwise.yaml"
    scn = parse_scenario(path.read_text(), path=path, overrides={"simulation.duration_s": 2.0})
    out = {}
    for loop in ("python", "compiled"):
        if loop == "python":
            monkeypatch.setenv("COSIM_KERNEL", "0")
        else:
            monkeypatch.delenv("COSIM_KERNEL", raising=False)
        calls.clear()
        with pytest.raises(RunError) as err:
            run_scenario(scn, log_dir=tmp_path / loop, progress=False)
        (log,) = (tmp_path / loop).glob("*.mcap")
        runlog = read_log(log)
        assert runlog.metadata["provenance"]["step_loop"].startswith(loop)
        out[loop] = (str(err.value).replace(str(log), "LOG"), runlog.steps, len(calls))
    assert "get outputs returned Error" in out["compiled"][0]
    assert out["compiled"] == out["python"]
