"""Faults inside the loop: the run stops at the faulty step, says where, logs it, exits 1.

The faulty FMU is tests/models/faulty_plant.py built with pythonfmu (an exception in
doStep reaches the master as fmi2Fatal or fmi2Error, a False return as fmi2Discard, and
its outputs can turn NaN); the in-process Python plant's ``fail_at`` gives fmi2-style
Error without an FMU, and the built-in C FMU has its doStep answer Error through the
real FMUSlave code path.
"""

from __future__ import annotations

import math
import pathlib
import re

import numpy as np
import pytest

from cosim.errors import RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from cosim.slaves.factory import fmu_plant
from cosim.slaves.python_plant import python_plant

STEP, DURATION, FAULT_AT = 0.05, 2.0, 1.0
FAULT_STEP = round(FAULT_AT / STEP)  # 20
N_STEPS = round(DURATION / STEP)  # 40


def scenario_text(fmu: str) -> str:
    return f"""\
name: faulty
plant: {{fmu: {fmu}}}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: {STEP}, duration_s: {DURATION}}}
"""


def the_log(logs: pathlib.Path):
    files = sorted(logs.glob("*.mcap"))
    assert len(files) == 1, files
    return files[0], read_log(files[0])


def check_failed_log(path: pathlib.Path, runlog, message_part: str) -> None:
    """Closed whole, marked failed, the error recorded, every step before the fault kept."""
    assert not runlog.truncated, runlog.note
    assert runlog.status == "failed"
    assert message_part in runlog.error
    assert f"step {FAULT_STEP}" in runlog.error
    assert runlog.steps == FAULT_STEP  # steps 0 .. FAULT_STEP - 1 completed
    np.testing.assert_allclose(runlog.t, np.arange(FAULT_STEP) * STEP, rtol=0, atol=1e-12)
    assert np.isfinite(runlog.own_pos).all()
    assert "summary.json" in runlog.attachments
    assert runlog.metadata["run"]["status"] == "failed"


FMU_FAULTS = [
    # mode, what the message says the FMU answered
    ("error", r"doStep at t = 1\.000000 s returned (Error|Fatal)"),
    ("discard", r"doStep at t = 1\.000000 s returned Discard"),
    ("nan", r"non-finite outputs at step 20 \(t = 1\.000000 s\): y"),
    # finite but no physical value: overflow warnings and an internal JSON error before
    ("huge", r"output y = 1e\+300 at step 20 \(t = 1\.000000 s\) is beyond any physical"),
]


@pytest.mark.parametrize(("mode", "said"), FMU_FAULTS, ids=[m for m, _ in FMU_FAULTS])
def test_faulty_fmu_stops_the_run(mode, said, tmp_path, make_fault_variant, cli, clean_error):
    make_fault_variant(tmp_path / f"{mode}.fmu", mode, at_s=FAULT_AT)
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text(f"{mode}.fmu"))
    logs = tmp_path / "logs"
    code, out, err = cli(["run", scn, "--log-dir", logs])
    message = clean_error(code, err, expected_code=1)
    assert re.search(said, message), message
    assert f"step {FAULT_STEP}" in message
    assert "t = 1.000000 s" in message
    path, runlog = the_log(logs)
    assert str(path) in message  # where the log up to the fault is
    check_failed_log(path, runlog, re.search(said, message).group(0))
    assert out == ""  # no summary table for a failed run: the error says it all

    # cosim analyze reads the failed run's log and says it failed
    code, out, err = cli(["analyze", path, "--no-figures"])
    assert code == 0, err
    assert "was failed" in err and f"step {FAULT_STEP}" in err
    assert "faulty: failed" in out


def test_huge_target_output_is_a_fault(tmp_path, make_fault_variant, cli, clean_error):
    """1e300 in a target's position: a fault naming the variable and the step."""
    make_fault_variant(tmp_path / "huge.fmu", "huge", at_s=FAULT_AT, output="target1_x")
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text("huge.fmu"))
    logs = tmp_path / "logs"
    code, out, err = cli(["run", scn, "--log-dir", logs])
    message = clean_error(code, err, expected_code=1)
    assert "output target1_x = 1e+300 at step 20 (t = 1.000000 s)" in message
    assert "Warning" not in err and out == ""
    path, runlog = the_log(logs)
    check_failed_log(path, runlog, "beyond any physical value")


def test_nan_in_a_target_output_is_caught(tmp_path, make_fault_variant, cli, clean_error):
    make_fault_variant(tmp_path / "nan_target.fmu", "nan", at_s=FAULT_AT, output="target1_x")
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text("nan_target.fmu"))
    logs = tmp_path / "logs"
    code, _, err = cli(["run", scn, "--log-dir", logs])
    message = clean_error(code, err, expected_code=1)
    assert "non-finite outputs at step 20 (t = 1.000000 s)" in message
    assert "target" in message
    path, runlog = the_log(logs)
    check_failed_log(path, runlog, "non-finite outputs")


@pytest.mark.parametrize(
    ("mode", "said"), [("error", "returned Fatal"), ("discard", "returned Discard")]
)
def test_faulty_fmu_through_a_real_process(mode, said, tmp_path, make_fault_variant, cosim_process):
    """Exit code 1, every time: after Fatal the FMU is not called again (the FMI rule), so
    a pythonfmu FMU whose doStep raised cannot crash the process on its way out."""
    make_fault_variant(tmp_path / f"{mode}.fmu", mode, at_s=FAULT_AT)
    (tmp_path / "faulty.yaml").write_text(scenario_text(f"{mode}.fmu"))
    for attempt in range(3 if mode == "error" else 1):
        logs = tmp_path / f"logs{attempt}"
        proc = cosim_process(["run", "faulty.yaml", "--log-dir", logs.name], cwd=tmp_path)
        assert proc.returncode == 1, proc.stderr
        assert "Traceback" not in proc.stderr
        assert proc.stderr.count("cosim: error:") == 1
        assert "step 20 of 40 (t = 1.000000 s)" in proc.stderr
        assert said in proc.stderr
        path, runlog = the_log(logs)
        check_failed_log(path, runlog, said)


def test_fatal_fmu_is_not_called_again(tmp_path, make_fault_variant):
    """After fmi2Fatal no FMI function is called: not terminate, not freeInstance."""
    import gc

    fmu = make_fault_variant(tmp_path / "error.fmu", "error", at_s=FAULT_AT)
    scn = parse_scenario(scenario_text("builtin"))
    for _ in range(3):
        plant = fmu_plant(fmu, scn)
        calls = []
        real_instantiate = plant.slave._instantiate

        def instantiate(slave=plant.slave, real=real_instantiate, calls=calls):
            real()
            for name in ("terminate", "freeInstance", "reset"):
                setattr(slave._fmu, name, lambda name=name: calls.append(name))

        plant.slave._instantiate = instantiate
        with pytest.raises(RunError, match="returned Fatal"):
            run_scenario(scn, plant=plant, log=False)
        assert calls == []
        gc.collect()  # a double free in the FMU would crash here


def test_faulty_fmu_without_fault_runs_clean(tmp_path, make_fault_variant, cli):
    """The faulty model itself is sound: with no fault it flies the scenario to the end."""
    make_fault_variant(tmp_path / "none.fmu", "none")
    scn = tmp_path / "faulty.yaml"
    scn.write_text(scenario_text("none.fmu"))
    code, _, err = cli(["run", scn, "--log-dir", tmp_path / "logs"])
    assert code == 0, err
    _, runlog = the_log(tmp_path / "logs")
    assert runlog.status == "complete" and runlog.steps == N_STEPS + 1


def test_python_plant_fail_at_is_logged(tmp_path):
    scn = parse_scenario(scenario_text("builtin"))
    plant = python_plant(scn)
    plant.slave.fail_at = FAULT_AT
    with pytest.raises(RunError) as info:
        run_scenario(scn, plant=plant, log_dir=tmp_path)
    message = str(info.value)
    assert "step 20 of 40 (t = 1.000000 s)" in message
    assert "returned Error (injected fault)" in message
    path, runlog = the_log(tmp_path)
    assert str(path) in message
    check_failed_log(path, runlog, "returned Error (injected fault)")


def test_builtin_fmu_answering_error_from_dostep(tmp_path, plant_fmu2):
    """The real FMUSlave path: the C FMU's doStep made to answer fmi2Error at t = 1 s."""
    scn = parse_scenario(scenario_text("builtin"))
    plant = fmu_plant(plant_fmu2, scn)
    slave = plant.slave
    instantiate = slave._instantiate

    def instantiate_with_fault():
        instantiate()
        real = slave._c_do_step

        def do_step(comp, t, h, flag, *rest):
            return 3 if t >= FAULT_AT - 1e-9 else real(comp, t, h, flag, *rest)

        slave._c_do_step = do_step

    slave._instantiate = instantiate_with_fault
    with pytest.raises(RunError, match=r"step 20 of 40 \(t = 1\.000000 s\).*returned Error"):
        run_scenario(scn, plant=plant, log_dir=tmp_path)
    path, runlog = the_log(tmp_path)
    check_failed_log(path, runlog, "doStep at t = 1.000000 s returned Error")
    assert slave._fmu is None  # terminated and freed after the fault


def test_unexpected_exception_still_closes_the_log_as_failed(tmp_path, cli):
    """A bug (not a RunError) in the plant: the log is closed, readable, marked failed."""
    scn = parse_scenario(scenario_text("builtin"))
    plant = python_plant(scn)
    slave = plant.slave
    step = slave.do_step

    def broken(t, h):
        if t >= FAULT_AT - 1e-9:
            raise ZeroDivisionError("float division by zero")
        step(t, h)

    slave.do_step = broken
    with pytest.raises(ZeroDivisionError):
        run_scenario(scn, plant=plant, log_dir=tmp_path)
    _, runlog = the_log(tmp_path)
    assert not runlog.truncated
    assert runlog.status == "failed"
    assert runlog.error == "ZeroDivisionError: float division by zero"
    assert runlog.steps == FAULT_STEP


def test_cli_reports_a_bug_in_one_line(tmp_path, cli, monkeypatch):
    """An exception that is not a CosimError: one line, exit 1, traceback only with --debug."""
    import cosim.run

    def boom(*args, **kwargs):
        raise KeyError("unexpected")

    monkeypatch.setattr(cosim.run, "run_scenario", boom)
    scn = tmp_path / "s.yaml"
    scn.write_text(scenario_text("builtin"))
    code, _, err = cli(["run", scn, "--no-log"])
    assert code == 1
    assert "Traceback" not in err
    assert "cosim: internal error: KeyError" in err and "--debug" in err
    code, _, err = cli(["--debug", "run", scn, "--no-log"])
    assert code == 1
    assert "Traceback (most recent call last)" in err


def test_interrupt_flag_closes_the_log_marked_interrupted(tmp_path):
    """In process: the master stops at a step boundary and the log says interrupted."""

    class StopAt:
        def __init__(self):
            self.master = None

        def simulation_initialized(self, ctx):
            pass

        def step_complete(self, rec):
            if rec.k == 10:
                raise KeyboardInterrupt  # as a Ctrl-C outside the signal handler would

        def simulation_finished(self, status, error):
            pass

    scn = parse_scenario(scenario_text("builtin"))
    result = run_scenario(scn, plant=python_plant(scn), log_dir=tmp_path, observers=[StopAt()])
    assert result.status == "interrupted"
    _, runlog = the_log(tmp_path)
    assert runlog.status == "interrupted" and not runlog.truncated
    assert runlog.steps == 11
    assert math.isclose(runlog.t[-1], 10 * STEP)
