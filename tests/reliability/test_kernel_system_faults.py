"""Faults of a port-mapped plant and of a target FMU in the compiled loop: the Python loop's.

The faulty FMU (tests/models/faulty_plant.py) flies either the own UAV through a port
map (one FMU whose roles the kernel converts) or target 1 as a second FMU beside the
built-in plant (then the failing call is the second FMU's, and the messages name it).
It answers Error or Discard from doStep, turns an output NaN or 1e300, or stalls a
doStep past ``simulation.step_timeout_s``: the run must stop at the same step with the
same message and log the same messages with the kernel as without it (COSIM_KERNEL=0),
and the compiled run must have been the kernel's.
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys

import pytest
import yaml
from mcap.reader import make_reader

from cosim.log.reader import read_log

# Both loops fly in one child process that ends with os._exit: pythonfmu's exported FMUs
# may abort in their library finalizer at exit (see test_kernel_faults.py).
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

SCENARIO = """\
name: faulty_system
plant: {{fmu: {fmu}, map: plant.map.yaml}}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: 2.0{extra}}}
"""


def messages(path: pathlib.Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _, ch, m in make_reader(f).iter_messages()
            if ch.topic != "/timing"  # wall clock
        ]


def run_both(scn: pathlib.Path, tmp_path: pathlib.Path) -> dict:
    env = dict(os.environ)
    env.pop("COSIM_KERNEL", None)
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(scn), str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=180,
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


def _slot1() -> dict:
    comps = ("x", "y", "z")
    return {
        "position": [f"target1_{c}" for c in comps],
        "velocity": [f"target1_v{c}" for c in comps],
        "initial": {
            "position": [f"target1_{c}0" for c in comps],
            "velocity": [f"target1_v{c}0" for c in comps],
        },
    }


def write_case(tmp_path, where, fault_fmu, plant_fmu, identity_map, timeout="") -> pathlib.Path:
    """The scenario and its map: the faulty FMU as the own UAV (``own``) or as target 1's
    FMU beside the built-in plant (``target``)."""
    if where == "own":
        data, fmu = identity_map(), fault_fmu.name
    else:
        data, fmu = identity_map("builtin"), str(plant_fmu)
        data["targets"] = [
            {"fmu": fault_fmu.name, "parameters": {"target1_active": True}, "slots": [_slot1()]}
        ]
    (tmp_path / "plant.map.yaml").write_text(yaml.safe_dump(data, sort_keys=False))
    extra = f", step_timeout_s: {timeout}" if timeout else ""
    scn = tmp_path / "faulty.yaml"
    scn.write_text(SCENARIO.format(fmu=fmu, extra=extra))
    return scn


CASES = [("own", "error", "y"), ("own", "nan", "y"), ("own", "huge", "target1_x")]
CASES += [("target", "error", "y"), ("target", "discard", "y")]
CASES += [("target", "nan", "target1_x"), ("target", "huge", "target1_vz")]


@pytest.mark.parametrize("at_s", [1.0, 1.05], ids=["on a guidance step", "between two"])
@pytest.mark.parametrize(("where", "mode", "output"), CASES, ids=["-".join(c) for c in CASES])
def test_a_fault_in_a_mapped_plant_stops_both_loops_alike(
    where, mode, output, at_s, tmp_path, make_fault_variant, plant_fmu2, identity_map
):
    fault = make_fault_variant(tmp_path / f"{mode}.fmu", mode, at_s=at_s, output=output)
    scn = write_case(tmp_path, where, fault, plant_fmu2, identity_map)
    out = run_both(scn, tmp_path)
    assert out["compiled"][3] == "compiled"
    assert out["python"][3].startswith("python")
    assert out["compiled"][:3] == out["python"][:3]
    msg = out["compiled"][0]
    if mode in ("error", "discard", "huge"):  # the FMU's own fault: it is named
        name = "plant" if where == "own" else "targets1"
        assert f"FMU '{name}' ({mode}.fmu)" in msg, msg
    if mode in ("error", "discard"):
        assert f"step {round(at_s / 0.05)}" in msg, msg
    assert out["compiled"][4] == out["python"][4]  # every message, byte for byte


@pytest.mark.parametrize("where", ["own", "target"])
def test_a_stalled_dostep_of_either_fmu_is_the_same_timeout_in_both_loops(
    where, tmp_path, make_fault_variant, plant_fmu2, identity_map
):
    fault = make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=1.0, sleep_s=0.5)
    scn = write_case(tmp_path, where, fault, plant_fmu2, identity_map, timeout="0.2")
    out = run_both(scn, tmp_path)
    assert out["compiled"][3] == "compiled"
    msg_c, msg_p = out["compiled"][0], out["python"][0]
    name = "plant" if where == "own" else "targets1"
    assert f"FMU '{name}' (sleep.fmu): doStep at t = 1.000000 s took" in msg_c, msg_c
    assert "longer than simulation.step_timeout_s = 0.2 s" in msg_c
    # the measured duration differs run to run: compare what comes before and after it
    assert msg_c.split(" took ")[0] == msg_p.split(" took ")[0]
    assert msg_c.split(" longer than ")[1] == msg_p.split(" longer than ")[1]
    assert out["compiled"][1:3] == out["python"][1:3]
    assert out["compiled"][4] == out["python"][4]


def test_the_hard_stop_names_the_stalled_target_fmu_and_keeps_the_steps_before(
    tmp_path, make_fault_variant, plant_fmu2, identity_map
):
    """`cosim run` with its watchdog thread, guidance at 1 Hz: the target FMU's doStep of
    step 30 stalls inside a run of steps (the kernel's, over two FMUs). The thread takes
    the run over from that doStep, names that FMU, and the log holds steps 0 to 29, in
    both loops."""
    fault = make_fault_variant(tmp_path / "sleep.fmu", "sleep", at_s=1.5, sleep_s=30)
    scn = write_case(tmp_path, "target", fault, plant_fmu2, identity_map, timeout="0.5")
    scn.write_text(scn.read_text() + "guidance: {rate_hz: 1}\n")
    got = {}
    for loop in ("python", "compiled"):
        env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(tmp_path / "unpack"))
        env.pop("COSIM_KERNEL", None)
        if loop == "python":
            env["COSIM_KERNEL"] = "0"
        proc = subprocess.run(
            [sys.executable, "-m", "cosim.cli", "run", scn.name, "--log-dir", f"logs-{loop}"],
            cwd=tmp_path,
            env=env,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
            timeout=90,
            check=False,
        )
        assert proc.returncode == 1, proc.stderr
        assert "FMU 'targets1' (sleep.fmu)" in proc.stderr, proc.stderr
        assert "step 30 of 40" in proc.stderr, proc.stderr
        (log,) = (tmp_path / f"logs-{loop}").glob("*.mcap")
        runlog = read_log(log)
        assert runlog.metadata["provenance"]["step_loop"].startswith(loop)
        got[loop] = (runlog.steps, runlog.status, messages(log))
    assert got["compiled"][0] == 30
    assert got["compiled"] == got["python"]
