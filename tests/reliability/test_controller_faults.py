"""Issue 29: the controller FMU under faults and bad input.

- item 2: an exported UavController built for another scenario is refused with one
  message naming every value that differs; non-finite outputs and unnamed status codes
  are faults (tests/models/fixed_turn_controller.py, ``nan_at_s``, ``bad_code_at_s``);
- item 5: ``cosim controller build`` names its files with the same sanitiser as a run's
  log: a name with ``..``, slashes, a newline or 300 characters stays in the cache;
- item 7: a controller FMU whose doStep hangs (``hang_at_s``) is stopped by
  ``--step-timeout``, and a second SIGINT during the hung doStep ends the run at once.
"""

from __future__ import annotations

import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
import yaml

from cosim.errors import InputError, RunError
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario

ROOT = pathlib.Path(__file__).resolve().parents[2]
FIXED_TURN_MAP = ROOT / "scenarios" / "byo" / "fixed_turn.map.yaml"


def small(name: str = "small", axes=(300, 300, 150), extra: str = "") -> str:
    return f"""\
name: {name!r}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: {list(axes)}
simulation: {{step_s: 0.05, duration_s: 2}}
{extra}"""


def parse(text: str, path: pathlib.Path):
    path.write_text(text)
    return parse_scenario(text, origin=str(path), path=path)


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    from cosim.controller.export import build_controller_fmu

    folder = tmp_path_factory.mktemp("built")
    return build_controller_fmu(parse(small(), folder / "small.yaml"))


def with_controller(tmp_path, text: str, fmu, cmap) -> pathlib.Path:
    path = tmp_path / "flown.yaml"
    path.write_text(text + f"controller: {{fmu: {fmu}, map: {cmap}}}\n")
    return path


def test_a_controller_built_for_its_scenario_flies(built, tmp_path):
    path = with_controller(tmp_path, small(), built.path, built.map_path)
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    assert run_scenario(scn, log=False).status == "complete"


def test_a_controller_built_for_other_semi_axes_is_refused(built, tmp_path, cli, clean_error):
    path = with_controller(tmp_path, small(axes=(900, 900, 450)), built.path, built.map_path)
    code, _, err = cli(["run", path, "--log-dir", tmp_path / "logs"])
    message = clean_error(code, err)
    assert "built for another scenario" in message
    assert "target1_a = 300 m but the scenario's targets[0].semi_axes_m (ahead) is 900 m" in message
    assert "target1_c = 150 m" in message
    assert not (tmp_path / "logs").exists() or not list((tmp_path / "logs").iterdir())


def test_every_built_in_value_is_checked(built, tmp_path):
    text = small(axes=(300, 300, 150)).replace(
        "  velocity_mps: [60, 0, 0]\n",
        "  velocity_mps: [60, 0, 0]\n  tau_phi_s: 0.7\n  bank_limit_deg: 40\n",
        1,
    )
    text += "guidance: {mode: paper, rate_hz: 5, look_ahead_s: 60, margin: 1.3}\n"
    path = with_controller(tmp_path, text, built.path, built.map_path)
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    with pytest.raises(InputError) as info:
        run_scenario(scn, log=False)
    message = str(info.value)
    for fragment in (
        "design_tau_phi = ",
        "ownship.tau_phi_s is 0.7 s",
        "bank_limit = ",
        "guidance_mode = 1 but the scenario's guidance.mode is paper",
        "guidance_every = 2 steps but the scenario's guidance.rate_hz 5 is every 4 steps",
        "look_ahead = ",
        "margin = ",
    ):
        assert fragment in message, (fragment, message)


def test_a_controller_built_for_more_targets_is_refused(built, tmp_path):
    text = small()
    text = text[: text.index("targets:")] + "targets: []\n" + text[text.index("simulation:") :]
    path = with_controller(tmp_path, text, built.path, built.map_path)
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    with pytest.raises(InputError, match=r"1 target slot\(s\) .* but the scenario has 0"):
        run_scenario(scn, log=False)


def fixed_turn_run(tmp_path, fmu, **params) -> pathlib.Path:
    data = yaml.safe_load(FIXED_TURN_MAP.read_text())
    data["parameters"].update(params)
    cmap = tmp_path / "fixed.map.yaml"
    cmap.write_text(yaml.safe_dump(data))
    return with_controller(tmp_path, small(), fmu, cmap)


@pytest.mark.parametrize(
    ("param", "said"),
    [
        ("nan_at_s", "returned a non-finite direction (dir_n = "),
        ("bad_code_at_s", "returned status 7, which its map's status_codes do not name"),
    ],
)
def test_a_controller_output_that_makes_no_sense_is_a_fault(fixed_turn_fmu, tmp_path, param, said):
    path = fixed_turn_run(tmp_path, fixed_turn_fmu, **{param: 1.0})
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    with pytest.raises(RunError) as info:
        run_scenario(scn, log_dir=tmp_path / "logs")
    assert said in str(info.value) and "step 20 of 40" in str(info.value)
    (log,) = (tmp_path / "logs").glob("*.mcap")
    assert read_log(log).status == "failed"


def start(tmp_path, argv):
    env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(tmp_path / "unpack"))
    env.pop("PYTHONWARNINGS", None)
    return subprocess.Popen(
        [sys.executable, "-m", "cosim.cli", *map(str, argv)],
        cwd=tmp_path,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def test_a_hung_controller_dostep_is_stopped_by_the_step_timeout(fixed_turn_fmu, tmp_path):
    path = fixed_turn_run(tmp_path, fixed_turn_fmu, hang_at_s=1.0)
    t0 = time.monotonic()
    proc = start(tmp_path, ["run", path, "--log-dir", "logs", "--step-timeout", "0.5"])
    try:
        _, err = proc.communicate(timeout=45)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert time.monotonic() - t0 < 30, "the 60 s doStep was waited for"
    assert proc.returncode == 1, err
    assert "Traceback" not in err
    assert "FMU 'controller'" in err and "doStep did not return within --step-timeout" in err
    (log,) = (tmp_path / "logs").glob("*.mcap")
    runlog = read_log(log)
    assert runlog.status == "failed" and runlog.steps == 20


def test_a_second_sigint_ends_a_hung_controller_at_once(fixed_turn_fmu, tmp_path):
    path = fixed_turn_run(tmp_path, fixed_turn_fmu, hang_at_s=1.0)
    proc = start(tmp_path, ["run", path, "--log-dir", "logs"])
    try:
        deadline = time.monotonic() + 60
        while not list((tmp_path / "logs").glob("*.mcap")):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        time.sleep(1.5)  # 20 quick steps, then the hung doStep
        proc.send_signal(signal.SIGINT)
        time.sleep(0.3)
        assert proc.poll() is None
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=20)
        assert time.monotonic() - t0 < 10
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 130, err
    assert "a second SIGTERM during a doStep that had not returned" in err
    assert "FMU 'controller'" in err
    (log,) = (tmp_path / "logs").glob("*.mcap")
    assert read_log(log).status == "interrupted"


@pytest.mark.parametrize(
    "name",
    ["q/../../../x/deep/p", "x" * 300, "two\nlines", "../.."],
    ids=["traversal", "300-chars", "newline", "dots"],
)
def test_controller_build_keeps_any_name_inside_the_cache(name, tmp_path, monkeypatch, cli):
    cache = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    work = tmp_path / "work"
    work.mkdir()
    (work / "s.yaml").write_text(small(name=name))
    before = set(tmp_path.rglob("*"))
    code, out, err = cli(["controller", "build", work / "s.yaml"])
    assert code == 0, err
    fmu = pathlib.Path(out.strip().splitlines()[-1])
    assert fmu.is_file() and (cache / "uav-cosim" / "controllers") in fmu.parents
    assert "\n" not in fmu.name and len(fmu.name) < 200
    new = set(tmp_path.rglob("*")) - before
    outside = [p for p in new if cache not in p.parents and p != cache]
    assert outside == []
    assert not (tmp_path / "x").exists()
