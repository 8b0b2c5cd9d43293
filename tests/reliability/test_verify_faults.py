"""Issue 16: a fault while guidance's plan is flown ahead on the plant stops the run.

The FaultyPlant FMU (tests/models/faulty_plant.py) can save and restore its state; a copy
that declares it (``canGetAndSetFMUstate="true"``) is flown with ``guidance.verify:
plant``. Its doStep fails from t = 3 s on; the main loop is still at t = 1 s when the
look-ahead, flying ahead from there, reaches 3 s. The run stops as for a fault in the main
loop: one clean error naming the step, the fly-ahead and the FMU's answer, exit code 1,
and a log closed whole with every step before it.
"""

from __future__ import annotations

import json
import pathlib
import re
import zipfile

import numpy as np

from cosim.log.reader import read_log

STEP, DURATION, APPEAR, FAULT_AT = 0.05, 6.0, 1.0, 3.0
VERIFY_STEP = round(APPEAR / STEP)  # 20: the first guidance update that knows the target


def scenario_text(fmu: str) -> str:
    return f"""\
name: faulty-verify
plant: {{fmu: {fmu}}}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
    appear_s: {APPEAR}
guidance: {{margin: 1.0, verify: plant}}
simulation: {{step_s: {STEP}, duration_s: {DURATION}}}
"""


def stateful_variant(base: pathlib.Path, dest: pathlib.Path, mode: str, at_s: float) -> None:
    """A FaultyPlant copy with ``mode`` at ``at_s`` that declares it can save its state."""
    cfg = json.dumps({"mode": mode, "at_s": at_s}).encode()
    with zipfile.ZipFile(base) as src, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as out:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/fault.json":
                data = cfg
            elif item.filename == "modelDescription.xml":
                data = data.replace(b'canGetAndSetFMUstate="false"', b'canGetAndSetFMUstate="true"')
                assert b'canGetAndSetFMUstate="true"' in data
            out.writestr(item, data)


def test_a_fault_while_flying_ahead_stops_the_run(tmp_path, faulty_fmu, cli, clean_error):
    stateful_variant(faulty_fmu, tmp_path / "faulty.fmu", "error", FAULT_AT)
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text("faulty.fmu"))
    logs = tmp_path / "logs"
    code, out, err = cli(["run", scn, "--log-dir", logs])
    message = clean_error(code, err, expected_code=1)
    assert f"step {VERIFY_STEP} of {round(DURATION / STEP)} (t = 1.000000 s)" in message
    assert "verifying guidance's plan (flying ahead on the plant)" in message
    assert re.search(r"doStep at t = 3\.000000 s returned (Error|Fatal)", message), message
    (path,) = sorted(logs.glob("*.mcap"))
    assert str(path) in message
    runlog = read_log(path)
    assert not runlog.truncated and runlog.status == "failed"
    assert "verifying guidance's plan" in runlog.error
    assert runlog.steps == VERIFY_STEP  # steps 0 .. 19 completed, as flown
    np.testing.assert_allclose(runlog.t, np.arange(VERIFY_STEP) * STEP, rtol=0, atol=1e-12)
    assert runlog.metadata["provenance"]["verify"] == "plant"
    assert out == ""


def test_without_state_the_same_fault_comes_in_the_main_loop(tmp_path, make_fault_variant, cli):
    """The default build declares no state: verify falls back to the model, which never
    touches the FMU, and the fault comes in the main loop at 3 s, as without verify."""
    make_fault_variant(tmp_path / "faulty.fmu", "error", at_s=FAULT_AT)
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text("faulty.fmu"))
    code, _, err = cli(["run", scn, "--log-dir", tmp_path / "logs"])
    assert code == 1
    assert f"step {round(FAULT_AT / STEP)} of" in err and "verifying" not in err
    (path,) = sorted((tmp_path / "logs").glob("*.mcap"))
    runlog = read_log(path)
    assert runlog.steps == round(FAULT_AT / STEP)
    assert runlog.metadata["provenance"]["verify"] == "model"


def test_a_state_restore_that_does_not_restore_is_a_fault(tmp_path, faulty_fmu, cli, clean_error):
    """Issue 29, item 3: an FMU that declares canGetAndSetFMUstate but restores only part
    of its state (its outputs and integrator stay where the fly-ahead left them) would
    make the UAV jump; the restore is checked and the run stops at once, saying so."""
    stateful_variant(faulty_fmu, tmp_path / "partial.fmu", "partial_restore", 0.0)
    scn = tmp_path / "partial.yaml"
    scn.write_text(scenario_text("partial.fmu"))
    logs = tmp_path / "logs"
    code, _, err = cli(["run", scn, "--log-dir", logs])
    message = clean_error(code, err, expected_code=1)
    assert f"step {VERIFY_STEP} of {round(DURATION / STEP)}" in message
    assert "declares canGetAndSetFMUstate but did not restore its state" in message
    assert "guidance.verify: model" in message and "x " in message
    (path,) = sorted(logs.glob("*.mcap"))
    runlog = read_log(path)
    assert runlog.status == "failed" and runlog.steps == VERIFY_STEP
    # no step of the log jumps: the fault came before the run flew on
    own = np.column_stack([runlog.own[a] for a in "xyz"])
    assert np.max(np.linalg.norm(np.diff(own, axis=0), axis=1)) < 60.0 * STEP * 1.01


def test_a_state_restore_that_restores_passes_the_check(tmp_path, faulty_fmu, cli):
    stateful_variant(faulty_fmu, tmp_path / "whole.fmu", "none", 1e300)
    scn = tmp_path / "whole.yaml"
    scn.write_text(scenario_text("whole.fmu"))
    code, _, err = cli(["run", scn, "--log-dir", tmp_path / "logs"])
    assert code == 0, err
    (path,) = sorted((tmp_path / "logs").glob("*.mcap"))
    assert read_log(path).metadata["provenance"]["verify"] == "plant"
