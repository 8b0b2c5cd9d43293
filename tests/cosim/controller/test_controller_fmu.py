"""Issue 20: the controller as an FMU, built by `cosim controller build` and flown by
`cosim run` (scenario key ``controller: {fmu, map}``) through a controller map.

The exported UavController must fly as the built-in Python guidance and tracker do
(within 1 % of the minimum miss distance and 0.5 s of its time, no intrusion); a
deliberately different controller (tests/models/fixed_turn_controller.py, fixture
``fixed_turn_fmu``) must fly a different track. Bad input is refused with every problem
named at once (exit 2), a faulting controller FMU is a RunError (exit 1) with a readable
log. Runs in other masters (libcosim, ecos) are in test_controller_masters.py.
"""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
import yaml

import cosim
from cosim.cli import main as cli_main
from cosim.controller.export import build_controller_fmu, default_map
from cosim.errors import InputError, RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from cosim.slaves.fmucheck import check_fmu

ROOT = pathlib.Path(__file__).resolve().parents[3]
PAIRWISE = ROOT / "scenarios" / "pairwise.yaml"
TWO_TARGETS = ROOT / "scenarios" / "two_targets.yaml"
FIXED_TURN_MAP = ROOT / "scenarios" / "byo" / "fixed_turn.map.yaml"


def scenario(path: pathlib.Path, **over):
    over.setdefault("log.mcap", False)
    return parse_scenario(path.read_text(), origin=str(path), path=path, overrides=over)


def write_map(tmp_path: pathlib.Path, data: dict, name: str = "ctl.map.yaml") -> pathlib.Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def built():
    """The exported controllers of pairwise and two_targets (the session cache)."""
    return {p.stem: build_controller_fmu(load_scenario(p)) for p in (PAIRWISE, TWO_TARGETS)}


@pytest.fixture(scope="module")
def reference(python_controller_runs):
    """cosim run with the built-in Python controller."""
    return {name: res for name, (res, _) in python_controller_runs.items()}


def assert_same_flight(ref, res):
    assert [t.name for t in res.targets] == [t.name for t in ref.targets]
    for a, b in zip(ref.targets, res.targets, strict=True):
        assert not b.intruded
        assert b.min_miss_distance_m == pytest.approx(a.min_miss_distance_m, rel=0.01)
        assert abs(b.time_of_min_miss_s - a.time_of_min_miss_s) <= 0.5


# --------------------------------------------------------------------------- the build


def test_the_controller_face():
    import cosim.controller

    for name in cosim.controller.__all__:
        assert getattr(cosim.controller, name) is not None, name


def test_build_writes_a_valid_fmu_that_says_its_timing(built, tmp_path, capsys):
    b = built["pairwise"]
    # the one known pythonfmu finding, reported (not hidden)
    assert len(b.warnings) == 1 and "ModelStructure/InitialUnknowns" in b.warnings[0]
    md = fmpy.read_model_description(str(b.path), validate=False)
    assert md.fmiVersion == "2.0" and md.coSimulation is not None
    assert not md.coSimulation.canHandleVariableCommunicationStepSize
    assert md.defaultExperiment.stepSize == "0.01"
    assert "0.01 s" in md.description and "delay_steps" in md.description
    v = {x.name: x for x in md.modelVariables}
    ins = ["x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"]
    ins += [f"target1_{f}" for f in ("x", "y", "z", "vx", "vy", "vz")]
    assert all(v[n].causality == "input" and v[n].type == "Real" for n in ins)
    assert (v["x"].unit, v["vx"].unit, v["psi"].unit, v["V_H"].unit) == ("m", "m/s", "rad", "m/s")
    assert v["target1_known"].type == "Boolean" and v["target1_known"].causality == "input"
    assert [v[n].causality for n in ("phi_com", "theta_com", "status", "dir_x")] == ["output"] * 4
    assert v["status"].type == "Integer" and v["phi_com"].unit == "rad"
    assert v["delay_steps"].start == "1" and v["margin"].start == "1.05"
    assert (v["look_ahead"].start, v["look_ahead"].unit) == ("120", "s")
    assert (v["target1_a"].start, v["target1_a"].unit) == ("2000", "m")
    assert v["design_step"].causality == "calculatedParameter" and v["design_step"].unit == "s"
    with zipfile.ZipFile(b.path) as z:
        names = z.namelist()
        cfg = json.loads(z.read("resources/controller.json"))
    assert "resources/guidance/flight.py" in names and "resources/uav_controller.py" in names
    assert cfg["gains"]["0"]["delay_steps"] == 0 and cfg["gains"]["1"]["delay_steps"] == 1
    assert cfg["gains"]["1"]["k_bank_delay"]  # the delayed design keeps past commands
    assert yaml.safe_load(b.map_path.read_text())["parameters"] == {
        "delay_steps": 0,
        "margin": 1.05,
    }
    # the command: findings, the timing, the path last
    assert cli_main(["controller", "build", str(PAIRWISE), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert out[-1] == str(tmp_path / "UavController-pairwise.fmu")
    assert (
        pathlib.Path(out[-1]).is_file() and (tmp_path / "UavController-pairwise.map.yaml").is_file()
    )
    text = "\n".join(out)
    assert "ModelStructure/InitialUnknowns" in text and "fixed communication step of 0.01 s" in text
    assert cli_main(["controller", "build", str(PAIRWISE), "--fmi", "3"]) == 2
    assert "FMI 2.0 only" in capsys.readouterr().err


def test_auto_margin_is_resolved_for_each_timing(tmp_path):
    src = PAIRWISE.read_text().replace("margin: 1.05", "margin: auto")
    path = tmp_path / "auto.yaml"
    path.write_text(src)
    cfg = build_controller_fmu(load_scenario(path)).config
    m0, m1 = cfg["margin"]["0"], cfg["margin"]["1"]
    assert m0 == pytest.approx(cosim.margins.scenario_margin(load_scenario(path)))
    # one step more of pure delay: V h more clearance over the smallest semi-axis
    assert m1 - m0 == pytest.approx(load_scenario(path).speed * 0.01 / 1000.0)


def test_fmu_runs_where_uav_cosim_is_not_installed(built, tmp_path):
    """The FMU's own copy of guidance does the work in a Python that cannot import
    uav-cosim (no repository on the path, the editable install's finder removed)."""
    b = built["pairwise"]
    scn = load_scenario(PAIRWISE)
    start = dict(zip(["x", "y", "z"], scn.position.tolist(), strict=True))
    start |= dict(zip(["vx", "vy", "vz"], scn.velocity.tolist(), strict=True))
    start |= {"psi": float(np.arctan2(scn.velocity[1], scn.velocity[0])), "theta": -0.6617}
    start |= {"phi": 0.0, "V_H": float(np.hypot(*scn.velocity[:2])), "target1_known": True}
    t1 = scn.targets[0]
    start |= {f"target1_{a}": float(t1.position[i]) for i, a in enumerate("xyz")}
    start |= {f"target1_v{a}": float(t1.velocity[i]) for i, a in enumerate("xyz")}
    script = tmp_path / "bare.py"
    script.write_text(
        "import importlib.util, json, sys\n"
        "sys.meta_path[:] = [f for f in sys.meta_path\n"
        "                    if not getattr(f, '__module__', '').startswith('__editable__')]\n"
        f"repo = {str(ROOT)!r}\n"
        "import os\n"
        "sys.path[:] = [p for p in sys.path if '__editable__' not in p\n"
        "               and os.path.realpath(p or '.') != os.path.realpath(repo)]\n"
        "assert importlib.util.find_spec('guidance') is None, 'guidance is importable'\n"
        "assert importlib.util.find_spec('cosim') is None, 'cosim is importable'\n"
        "import fmpy\n"
        "start = json.loads(sys.argv[2])\n"
        "res = fmpy.simulate_fmu(sys.argv[1], validate=False, stop_time=0.5,\n"
        "                        output_interval=0.01, start_values=start,\n"
        "                        output=['phi_com', 'theta_com', 'status', 'dir_x'])\n"
        "cols = {n: res[n].tolist() for n in res.dtype.names}\n"
        "print(json.dumps({'guidance': sys.modules['guidance'].__file__, 'cols': cols}))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    proc = subprocess.run(
        [sys.executable, str(script), str(b.path), json.dumps(start)],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    out = json.loads(proc.stdout.strip().splitlines()[-1])
    assert str(ROOT) not in out["guidance"] and "resources" in out["guidance"]
    cols = out["cols"]
    assert cols["status"][-1] == 1  # avoiding: guidance ran, with the bundled code
    # the same numbers as this process's guidance gives the same FMU
    here = fmpy.simulate_fmu(
        str(b.path),
        validate=False,
        stop_time=0.5,
        output_interval=0.01,
        start_values=start,
        output=["phi_com", "theta_com", "status", "dir_x"],
    )
    for name, values in cols.items():
        np.testing.assert_array_equal(values, here[name], err_msg=name)


# --------------------------------------------------------------------------- cosim run


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_cosim_run_with_the_exported_controller_flies_like_python(name, built, reference):
    b = built[name]
    path = {"pairwise": PAIRWISE, "two_targets": TWO_TARGETS}[name]
    res = run_scenario(
        scenario(path, **{"controller.fmu": str(b.path), "controller.map": str(b.map_path)})
    )
    assert res.status == "complete"
    assert_same_flight(reference[name], res)


def test_delay_steps_selects_the_tracker_design(built, trace):
    """delay_steps 0 (what cosim's master sets) flies the Python controller's commands bit
    for bit; 1, the design for a master that delivers them a step late, commands others."""
    b = built["pairwise"]
    short = {"simulation.duration_s": 3}
    runs = {}
    for label, over in (
        ("python", {}),
        ("fmu0", {"controller.fmu": str(b.path)}),
        ("fmu1", {"controller.fmu": str(b.path), "controller.map": str(b.map_path)}),
    ):
        obs = trace()
        scn = scenario(PAIRWISE, **short, **over)
        if label == "fmu1":  # the map's parameters, with delay_steps 1
            data = yaml.safe_load(b.map_path.read_text())
            data["parameters"]["delay_steps"] = 1
            path = b.map_path.with_name("delay1.map.yaml")
            path.write_text(yaml.safe_dump(data))
            scn = scenario(PAIRWISE, **short, **{**over, "controller.map": str(path)})
        run_scenario(scn, observers=[obs])
        runs[label] = obs.cmd[:-1]
    np.testing.assert_array_equal(runs["fmu0"], runs["python"])
    assert np.max(np.abs(runs["fmu1"] - runs["python"])) > 1e-6


def test_controller_fmu_log_and_analyze(built, reference, tmp_path):
    """Without a map the exported names are used and delay_steps is set to 0; the log's
    /guidance carries the FMU's status as names, and `cosim analyze` works unchanged."""
    b = built["pairwise"]
    scn = scenario(PAIRWISE, **{"controller.fmu": str(b.path), "log.mcap": True})
    res = run_scenario(scn, log_dir=tmp_path)
    assert_same_flight(reference["pairwise"], res)
    log = read_log(res.log)
    prov = log.metadata["provenance"]
    assert prov["controller.fmu_path"] == str(b.path)
    assert json.loads(prov["controller.parameters"]) == {"delay_steps": 0}
    assert len(log.guidance) == 1500  # 10 Hz over 150 s
    assert log.guidance[0]["status"] == "avoiding"
    assert {g["status"] for g in log.guidance} <= {"avoiding", "clear"}
    assert all(abs(np.linalg.norm(g["direction"]) - 1) < 1e-12 for g in log.guidance)
    assert "gains.yaml" not in log.attachments  # the FMU brings its own tracker
    _, again = cosim.analyze_log(res.log)
    assert again.targets[0].min_miss_distance_m == pytest.approx(
        res.targets[0].min_miss_distance_m, rel=1e-12
    )


def test_a_different_controller_flies_a_different_track(fixed_turn_fmu, tmp_path):
    """FixedTurnController (NED, feet, degrees, its own names) banks 20 deg from 5 s on."""
    over = {"simulation.duration_s": 30, "log.mcap": True}
    ref = run_scenario(scenario(PAIRWISE, **over), log_dir=tmp_path)
    over |= {"controller.fmu": str(fixed_turn_fmu), "controller.map": str(FIXED_TURN_MAP)}
    res = run_scenario(scenario(PAIRWISE, **over), log_dir=tmp_path)
    a, b = read_log(ref.log), read_log(res.log)
    psi_a, psi_b = np.unwrap(a.own["psi"]), np.unwrap(b.own["psi"])
    # a clockwise compass bank of 20 deg is a right turn: psi (from +x, ccw) decreases
    assert psi_b[-1] - psi_b[0] < -0.3 and abs(psi_a[-1] - psi_a[0]) < 0.05
    gap = np.hypot(a.own["x"] - b.own["x"], a.own["y"] - b.own["y"])
    assert gap[-1] > 500.0
    cmd, t = b.control["phi_com"], b.t
    assert np.all(cmd[t < 4.995] == 0.0)
    np.testing.assert_allclose(cmd[t > 5.005], -np.radians(20.0), rtol=1e-12)
    status = {round(g["t"], 2): g["status"] for g in b.guidance}
    assert status[0.0] == "clear" and status[10.0] == "avoiding"  # its codes, mapped


def test_a_controller_without_guidance_outputs_logs_no_guidance(fixed_turn_fmu, tmp_path):
    data = yaml.safe_load(FIXED_TURN_MAP.read_text())
    del data["guidance"], data["status_codes"]
    cmap = write_map(tmp_path, data)
    over = {"simulation.duration_s": 2, "log.mcap": True}
    over |= {"controller.fmu": str(fixed_turn_fmu), "controller.map": str(cmap)}
    res = run_scenario(scenario(PAIRWISE, **over), log_dir=tmp_path)
    log = read_log(res.log)
    assert log.guidance == ()
    assert "no /guidance topic" in log.metadata["provenance"]["controller.guidance"]
    _, again = cosim.analyze_log(res.log)
    assert again.status == "complete"


# --------------------------------------------------------------------------- bad input


def test_check_fmu_reports_every_problem_of_a_bad_controller_map(built, tmp_path, capsys):
    b = built["pairwise"]
    good = yaml.safe_load(b.map_path.read_text())
    assert check_fmu(b.path, b.map_path).ok  # detected by 'kind: controller'
    nokind = dict(good)
    del nokind["kind"]
    assert check_fmu(b.path, write_map(tmp_path, nokind, "nokind.yaml")).map_kind == "controller"
    bad = default_map(1)
    bad["ownship"]["position"]["vars"][0] = "pos_x"  # missing
    bad["ownship"]["heading"] = {"var": "psi", "unit": "deg"}  # unit mismatch
    bad["commands"]["bank_cmd"]["var"] = "phi"  # an input, not an output
    bad["guidance"]["status"] = "dir_x"  # a Real, not an Integer
    bad["targets"][0]["known"] = "target1_x"  # a Real, not a Boolean; written twice
    bad["parameters"] = {"delay_steps": 0.5}
    path = write_map(tmp_path, bad, "bad.map.yaml")
    report = check_fmu(b.path, path)
    text = "\n".join(report.problems)
    assert len(report.problems) == 7, text
    for needle in (
        "ownship.position.vars[0]: 'pos_x' is not a variable",
        "is not a variable of UavController-pairwise.fmu (closest: ",
        "ownship.heading.var: unit mismatch: 'psi' is declared in 'rad', the map says 'deg'",
        "commands.bank_cmd.var: 'phi' has causality 'input'",
        "guidance.status.var: 'dir_x' has type Real, the status output needs an Integer",
        "targets[0].known.var: 'target1_x' has type Real, the known-flag input needs a Boolean",
        "'target1_x' is written by targets[0].position.vars[0] already",
        "parameters.delay_steps: 'delay_steps' has type Integer, the map gives float 0.5",
    ):
        assert needle in text, needle
    assert cli_main(["check-fmu", str(b.path), "--map", str(path), "--no-variables"]) == 2
    out = capsys.readouterr().out
    assert f"controller map {path}: 7 problem(s)" in out
    # a controller map given as a plant map, and an unknown kind
    with pytest.raises(InputError, match=r"controller map .* not plant.map"):
        cosim.slaves.load_port_map(b.map_path)
    with pytest.raises(InputError, match=r"kind: 'motor' is not a map kind"):
        check_fmu(b.path, write_map(tmp_path, {**good, "kind": "motor"}, "kind.yaml"))


def test_cosim_run_refuses_a_controller_that_does_not_fit(built, fixed_turn_fmu, tmp_path):
    b = built["pairwise"]
    two = build_controller_fmu(load_scenario(TWO_TARGETS))
    # the pairwise controller has one slot, two_targets has two targets
    scn = scenario(
        TWO_TARGETS, **{"controller.fmu": str(b.path), "controller.map": str(b.map_path)}
    )
    with pytest.raises(InputError, match=r"has 1 target slot.* the scenario has 2 target"):
        run_scenario(scn)
    # no map, and an FMU without the exported names
    scn = scenario(PAIRWISE, **{"controller.fmu": str(fixed_turn_fmu)})
    with pytest.raises(InputError, match=r"without controller.map the FMU must offer") as exc:
        run_scenario(scn)
    assert "commands.bank_cmd.var: 'phi_com' is not a variable" in str(exc.value)
    # built for 10 ms, flown at 20 ms
    over = {"controller.fmu": str(two.path), "simulation.step_s": 0.02}
    with pytest.raises(InputError, match=r"designed for a communication step of 0.01 s"):
        run_scenario(scenario(TWO_TARGETS, **over))
    # a parameter the FMU refuses
    data = yaml.safe_load(b.map_path.read_text())
    data["parameters"]["delay_steps"] = 7
    over = {"controller.fmu": str(b.path), "controller.map": str(write_map(tmp_path, data))}
    with pytest.raises(
        InputError, match=r"(?s)refused its parameters.*delay_steps = 7: accepted 0 or 1"
    ):
        run_scenario(scenario(PAIRWISE, **over))
    # tracker gains do not apply to a controller FMU
    with pytest.raises(InputError, match=r"tracker.gains applies to the built-in controller"):
        scenario(PAIRWISE, **{"controller.fmu": "x.fmu", "tracker.gains": "g.yaml"})
    # exit codes through the command line, no traceback
    bad = tmp_path / "missing.yaml"
    bad.write_text(PAIRWISE.read_text() + "controller:\n  fmu: nowhere.fmu\n")
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", str(bad), "--no-log"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=120,
        check=False,
    )
    assert proc.returncode == 2 and "nowhere.fmu: FMU file not found" in proc.stderr
    assert "Traceback" not in proc.stderr


def test_a_faulting_controller_fmu_is_a_run_error_with_a_readable_log(fixed_turn_fmu, tmp_path):
    data = yaml.safe_load(FIXED_TURN_MAP.read_text())
    data["parameters"]["fail_at_s"] = 1.0
    over = {"simulation.duration_s": 3, "log.mcap": True, "controller.fmu": str(fixed_turn_fmu)}
    over["controller.map"] = str(write_map(tmp_path, data))
    with pytest.raises(RunError) as exc:
        run_scenario(scenario(PAIRWISE, **over), log_dir=tmp_path)
    text = str(exc.value)
    assert "step 100 of 300 (t = 1.000000 s): controller FMU 'controller'" in text
    assert "injected fault at t = 1.000000 s" in text and "the log up to the fault" in text
    (log_path,) = tmp_path.glob("*.mcap")
    log = read_log(log_path)
    assert log.status == "failed" and "injected fault" in log.error
    assert len(log.t) == 100  # steps 0 .. 99 completed


def test_a_controller_map_goes_through_the_bounded_loader(tmp_path):
    """A controller map is an input like a plant map: an alias bomb is refused at once."""
    from cosim.errors import InputError
    from cosim.portschema import load_controller_map

    lines = ["kind: controller", "a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    path = tmp_path / "bomb.map.yaml"
    path.write_text("\n".join(lines) + "\n")
    bounded = r"bomb\.map\.yaml: line \d+: the YAML anchors and aliases"
    with pytest.raises(InputError, match=bounded):
        load_controller_map(path)


def test_the_exported_controller_flies_the_bands_mode_like_python(tmp_path):
    """guidance.mode: bands (mode code 3) in the controller FMU's copy of guidance: the
    same flight as the built-in controller."""
    path = ROOT / "scenarios" / "overtaking.yaml"
    scn = scenario(path, **{"guidance.mode": "bands"})
    ref = run_scenario(scn)
    b = build_controller_fmu(scn)
    res = run_scenario(
        scenario(
            path,
            **{
                "guidance.mode": "bands",
                "controller.fmu": str(b.path),
                "controller.map": str(b.map_path),
            },
        )
    )
    assert res.status == "complete"
    (a,) = ref.targets
    (c,) = res.targets
    assert c.min_miss_distance_m == pytest.approx(a.min_miss_distance_m, rel=0.01)
    assert abs(c.time_of_min_miss_s - a.time_of_min_miss_s) <= 0.5
    assert a.min_miss_distance_m > 500.0  # it manoeuvred (straight on, it flies through)
