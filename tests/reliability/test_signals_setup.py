"""Signals outside the stepping loop: the FMU build, the gain design, the set-up, plotting.

SIGTERM used to kill the process at once (no message, a ``.build-*`` folder left in the
cache for good) and SIGINT was ignored where the process inherited it ignored (a
background job: ``cosim design`` plotted on and exited 0). Now both raise inside the
process wherever it is: every ``finally`` runs, the caches hold nothing half-made, and
the command ends with one line and 143 (SIGTERM) or 130 (SIGINT).
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

SCENARIO = """\
name: setup
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  tau_phi_s: {tau}
  tau_theta_s: {tau}
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: 1}}
"""


def _one_line(err: str, code: int, expected: int, what: str) -> None:
    assert code == expected, err
    assert "Traceback" not in err and "internal error" not in err, err
    lines = [ln for ln in err.splitlines() if ln.startswith("cosim:")]
    assert lines == [lines[0]] and what in lines[0], err


def _debris(cache) -> list[str]:
    """Anything half-made in a cache: build folders, temporary files."""
    return sorted(
        str(p.relative_to(cache))
        for p in cache.rglob("*")
        if p.name.startswith(".") or p.suffix == ".tmp"
    )


def test_sigterm_during_the_gain_design(tmp_path, cli, monkeypatch):
    """In-process: SIGTERM arrives while gains are designed for a fresh tau."""
    import cosim.gains

    real = cosim.gains.design_gains

    def design(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(30)  # the handler raises before this ends
        return real(*args, **kwargs)

    monkeypatch.setattr(cosim.gains, "design_gains", design)
    cosim.gains.memo_designed_gains.cache_clear()
    scn = tmp_path / "s.yaml"
    scn.write_text(SCENARIO.format(tau=0.517))
    t0 = time.monotonic()
    code, out, err = cli(["run", scn, "--log-dir", tmp_path / "logs"])
    assert time.monotonic() - t0 < 15  # far less than the 30 s, even on a loaded machine
    _one_line(err, code, 143, "terminated by SIGTERM")
    assert out == "" and not (tmp_path / "logs").exists()
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # put back for pytest


def test_sigint_while_design_plots(tmp_path, cli, monkeypatch):
    """In-process: Ctrl-C while `cosim design` draws its figures."""
    from matplotlib.figure import Figure

    def savefig(self, *args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)

    monkeypatch.setattr(Figure, "savefig", savefig)
    code, _, err = cli(
        ["design", "--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--plots", tmp_path]
    )
    _one_line(err, code, 130, "interrupted by SIGINT")


def _ignore_sigint():  # what a shell does for a background job
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def test_sigint_reaches_design_started_with_sigint_ignored(tmp_path):
    """A real process that inherits SIGINT ignored, as a background job does: Ctrl-C
    during the plots used to be swallowed, and the command exited 0."""
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    argv = ["design", "--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05"]
    argv += ["--plots", str(tmp_path / "plots")]
    # the figures take about 2 s; a parent that the loaded machine leaves unscheduled
    # for that long sent its signal after them (exit 0). The child's savefig waits
    # first, so the signal lands inside the plots however late it is sent.
    child = (
        "import sys, time\n"
        "from matplotlib.figure import Figure\n"
        "real = Figure.savefig\n"
        "def savefig(self, *a, **k):\n"
        "    time.sleep(300)\n"
        "    return real(self, *a, **k)\n"
        "Figure.savefig = savefig\n"
        "from cosim.cli import main\n"
        "sys.exit(main(sys.argv[1:]))\n"
    )
    proc = subprocess.Popen(
        [sys.executable, "-c", child, *argv],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_ignore_sigint,
    )
    try:
        first = proc.stdout.readline()  # the report is printed, the plots come next
        assert first.startswith("Tracker gains"), first
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    _one_line(err, proc.returncode, 130, "interrupted by SIGINT")
    assert "plot: " not in out


def test_sigterm_during_the_fmu_build_leaves_no_build_folder(tmp_path):
    """A real `cosim plant build --force` on a fresh cache, terminated while cc runs."""
    cache = tmp_path / "cache"
    env = dict(os.environ, XDG_CACHE_HOME=str(cache))
    proc = subprocess.Popen(
        [sys.executable, "-m", "cosim.cli", "plant", "build", "--force"],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 120
        while not list((cache / "uav-cosim").glob(".build-*")):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "the build did not start"
            time.sleep(0.005)
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    _one_line(err, proc.returncode, 143, "terminated by SIGTERM")
    assert out == ""
    assert _debris(cache) == []


def test_stale_build_folders_of_killed_builds_are_removed(tmp_path, monkeypatch):
    """SIGKILL leaves no chance: the next build removes what a killed one left."""
    from plant.build import STALE_BUILD_S, build_fmu

    cache = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    stale = cache / "uav-cosim" / ".build-killed"
    stale.mkdir(parents=True)
    (stale / "UAVPlant.so").write_bytes(b"half")
    old = time.time() - STALE_BUILD_S - 60
    os.utime(stale, (old, old))
    fresh = cache / "uav-cosim" / ".build-running"
    fresh.mkdir()
    build_fmu(2, force=True)
    assert not stale.exists()
    assert fresh.exists()  # another build may be running: young folders stay
