"""Issue 29: outputs of simultaneous runs, and their permissions.

- item 14: runs of one scenario started in the same second into one folder each get a
  log of their own (the name's counter is raised when another run took the name first);
- note: ``--json`` files (and gains files) get the user's usual mode (the umask), not
  the 0600 of a temporary file.
"""

from __future__ import annotations

import os
import pathlib
import stat
import subprocess
import sys

import pytest

import cosim.run
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario

SMALL = """\
name: same
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {step_s: 0.05, duration_s: 1}
"""


def test_a_log_name_taken_meanwhile_gets_the_next_counter(tmp_path, monkeypatch):
    taken = []
    original = cosim.run.new_log_path

    def raced(log_dir, name):
        path = original(log_dir, name)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(b"another run's log")  # it started in the same second
        taken.append(path)
        return path

    monkeypatch.setattr(cosim.run, "new_log_path", raced)
    path = tmp_path / "s.yaml"
    path.write_text(SMALL)
    result = run_scenario(parse_scenario(SMALL, origin=str(path), path=path), log_dir=tmp_path)
    (first,) = taken
    assert first.read_bytes() == b"another run's log"
    assert result.log is not None and pathlib.Path(result.log) != first
    assert pathlib.Path(result.log).name == first.stem + "-2.mcap"
    assert read_log(result.log).status == "complete"


def test_four_simultaneous_runs_of_one_scenario_all_log(tmp_path):
    (tmp_path / "s.yaml").write_text(SMALL)
    env = dict(os.environ)
    env.pop("PYTHONWARNINGS", None)
    procs = [
        subprocess.Popen(
            [sys.executable, "-m", "cosim.cli", "run", "s.yaml", "--log-dir", "logs"],
            cwd=tmp_path,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for _ in range(4)
    ]
    results = [(p.wait(timeout=120), p.communicate()[1]) for p in procs]
    assert [code for code, _ in results] == [0, 0, 0, 0], results
    logs = sorted((tmp_path / "logs").glob("*.mcap"))
    assert len(logs) == 4
    assert all(read_log(p).status == "complete" for p in logs)


@pytest.mark.parametrize("umask", [0o022, 0o002])
def test_json_output_gets_the_users_usual_mode(tmp_path, cli, umask):
    (tmp_path / "s.yaml").write_text(SMALL)
    old = os.umask(umask)
    try:
        code, _, err = cli(["run", tmp_path / "s.yaml", "--no-log", "--json", tmp_path / "r.json"])
    finally:
        os.umask(old)
    assert code == 0, err
    assert stat.S_IMODE((tmp_path / "r.json").stat().st_mode) == 0o666 & ~umask


def test_json_output_over_a_file_keeps_its_mode(tmp_path, cli):
    (tmp_path / "s.yaml").write_text(SMALL)
    out = tmp_path / "r.json"
    out.write_text("{}")
    out.chmod(0o640)
    code, _, err = cli(["run", tmp_path / "s.yaml", "--no-log", "--json", out])
    assert code == 0, err
    assert stat.S_IMODE(out.stat().st_mode) == 0o640 and out.read_text() != "{}"


def sixteen_targets(duration_s: float, step_s: float) -> str:
    rows = "".join(
        f"  - name: t{i}\n    position_m: [{5000 + 1000 * i}, 0, 1000]\n"
        "    semi_axes_m: [300, 300, 150]\n"
        for i in range(16)
    )
    return (
        "name: big\nownship:\n  position_m: [0, 0, 1000]\n  velocity_mps: [60, 0, 0]\n"
        f"targets:\n{rows}simulation: {{step_s: {step_s}, duration_s: {duration_s}}}\n"
    )


def test_a_run_that_cannot_fit_in_memory_is_refused_before_it_starts(tmp_path):
    """Issue 29, note: 10 million steps with 16 targets keep about 5.9 GiB of trajectory;
    under a 3 GiB address-space limit the run is refused at once (exit 2, one message,
    no log), not killed or failed hours later."""
    import resource

    (tmp_path / "big.yaml").write_text(sixteen_targets(10000, 0.001))
    limit = 3 << 30

    def cap() -> None:
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))

    env = dict(os.environ)
    env.pop("PYTHONWARNINGS", None)
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", "big.yaml", "--log-dir", "logs"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
        stdin=subprocess.DEVNULL,
        preexec_fn=cap,
    )
    assert proc.returncode == 2, proc.stderr
    assert proc.stderr.count("cosim: error:") == 1 and "Traceback" not in proc.stderr
    assert "10,000,000 steps with 16 target(s) keep about 8.27 GiB" in proc.stderr
    assert "GiB this process can use" in proc.stderr
    assert not (tmp_path / "logs").exists() or not list((tmp_path / "logs").iterdir())


def test_the_memory_estimate_is_what_the_summary_keeps():
    from types import SimpleNamespace

    import numpy as np

    from cosim.summary import SummaryObserver, trajectory_bytes

    obs = SummaryObserver()
    scn = SimpleNamespace(n_steps=999, targets=[None] * 16)
    obs.simulation_initialized(SimpleNamespace(scenario=scn))
    kept = sum(v.nbytes for v in vars(obs).values() if isinstance(v, np.ndarray) and v.ndim)
    assert kept == trajectory_bytes(999, 16)
