"""Faults inside the compiled step loop (cosim.kernel) are the Python loop's faults.

The faulty FMU (tests/models/faulty_plant.py) answers Error or Discard from doStep, or
turns an output NaN or 1e300 at t = 1 s; the run must stop at the same step with the
same message and keep the same steps in its log with the kernel as without it
(COSIM_KERNEL=0). A doStep longer than the timeout is the same fault too.
"""

from __future__ import annotations

import json
import pathlib

import pytest
from mcap.reader import make_reader

from cosim.errors import RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario


def step_loop(path: pathlib.Path) -> str:
    with open(path, "rb") as f:
        for att in make_reader(f).iter_attachments():
            if att.name == "provenance.json":
                return json.loads(att.data)["step_loop"]
    raise AssertionError("no provenance")


def run_both(scn: pathlib.Path, tmp_path: pathlib.Path, monkeypatch) -> dict:
    out = {}
    for loop in ("python", "compiled"):
        if loop == "python":
            monkeypatch.setenv("COSIM_KERNEL", "0")
        else:
            monkeypatch.delenv("COSIM_KERNEL", raising=False)
        logs = tmp_path / loop
        with pytest.raises(RunError) as err:
            run_scenario(scn, log_dir=logs, progress=False)
        (log,) = logs.glob("*.mcap")
        runlog = read_log(log)
        message = str(err.value).replace(str(log), "LOG")
        out[loop] = (message, runlog.steps, runlog.status, step_loop(log))
    return out


CASES = [("error", "y"), ("discard", "y"), ("nan", "y"), ("huge", "y")]
CASES += [("nan", "target1_x"), ("huge", "target1_x")]  # a target's output


@pytest.mark.parametrize(("mode", "output"), CASES, ids=[f"{m}-{o}" for m, o in CASES])
def test_a_fault_stops_both_loops_alike(
    fault_scenario, mode, output, tmp_path, make_fault_variant, monkeypatch
):
    make_fault_variant(tmp_path / f"{mode}.fmu", mode, at_s=1.0, output=output)
    scn = tmp_path / "faulty.yaml"
    scn.write_text(fault_scenario(f"{mode}.fmu"))
    out = run_both(scn, tmp_path, monkeypatch)
    assert out["compiled"][3] == "compiled"
    assert out["python"][3].startswith("python")
    assert out["compiled"][:3] == out["python"][:3]
    assert "step 20" in out["compiled"][0]


def test_a_long_dostep_is_the_same_fault_in_both_loops(
    fault_scenario, tmp_path, make_fault_variant, monkeypatch
):
    make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=1.0, sleep_s=0.5)
    scn = tmp_path / "stall.yaml"
    scn.write_text(fault_scenario("sleep.fmu", "0.2"))
    out = run_both(scn, tmp_path, monkeypatch)
    assert out["compiled"][3] == "compiled"
    msg_c, msg_p = out["compiled"][0], out["python"][0]
    assert "longer than simulation.step_timeout_s = 0.2 s" in msg_c
    # the measured duration differs run to run: compare what comes before and after it
    assert msg_c.split(" took ")[0] == msg_p.split(" took ")[0]
    assert msg_c.split(" longer than ")[1] == msg_p.split(" longer than ")[1]
    assert out["compiled"][1:3] == out["python"][1:3]
