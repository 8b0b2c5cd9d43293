"""A full disk: refused before a run starts, or, when it fills during the run, one clear
error (exit code 1, "no space left on device") and a log readable up to its last
complete chunk; outputs are written whole or not at all.

Each case runs twice: on a real, tiny tmpfs when this process may mount one (root with
CAP_SYS_ADMIN, as on the development machine), and with ENOSPC injected into the
writes, which works everywhere (CI containers may not mount).
"""

from __future__ import annotations

import errno
import os
import pathlib
import subprocess

import numpy as np
import pytest

from cosim.log.reader import read_log

STEP = 0.01
SCENARIO = f"""\
name: full
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: {STEP}, duration_s: 60}}
"""
N_STEPS = 6001
LOG_BUDGET = 400_000  # bytes the disk takes before it is full (the whole log is ~1.6 MB)


@pytest.fixture(params=["tmpfs", "injected"])
def full_disk(request, tmp_path, monkeypatch):
    """``(folder, fill)``: a folder whose disk takes about LOG_BUDGET more bytes; ``fill()``
    makes it take none at all."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if request.param == "tmpfs":
        size = 1 << 20
        proc = subprocess.run(
            ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(disk)],
            capture_output=True,
            check=False,
        )
        if proc.returncode != 0:
            pytest.skip(f"cannot mount a tmpfs here: {proc.stderr.decode().strip()}")
        request.addfinalizer(lambda: subprocess.run(["umount", "-l", str(disk)], check=False))
        filler = disk / "filler"
        filler.write_bytes(b"\0" * (size - LOG_BUDGET))

        def fill():
            try:
                with open(disk / "filler2", "wb") as f:
                    while True:
                        f.write(b"\0" * 4096)
                        f.flush()
            except OSError:
                pass

        return disk, fill

    # injected: every write under the folder fails with ENOSPC once the budget is spent
    budget = {"left": LOG_BUDGET}
    real_pwrite = os.pwrite

    def pwrite(fd, data, offset):
        if budget["left"] <= 0:
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
        n = min(len(data), budget["left"])
        budget["left"] -= n
        return real_pwrite(fd, data[:n] if n < len(data) else data, offset)

    monkeypatch.setattr(os, "pwrite", pwrite)

    def fill():
        import shutil

        budget["left"] = 0
        usage = shutil.disk_usage(disk)
        monkeypatch.setattr(shutil, "disk_usage", lambda p: usage._replace(free=0))

    return disk, fill


def test_disk_filling_during_the_run_is_one_clear_error(full_disk, tmp_path, cli, clean_error):
    disk, _ = full_disk
    scn = tmp_path / "full.yaml"
    scn.write_text(SCENARIO)
    code, out, err = cli(["run", scn, "--log-dir", disk / "logs"])
    message = clean_error(code, err, expected_code=1)
    assert "no space left on device" in message
    assert "McapError" not in err and "panicked" not in err
    assert err.count("\n") == 1, err  # one line, not one per message
    assert out == ""
    (path,) = (disk / "logs").glob("*.mcap")
    assert str(path) in message
    runlog = read_log(path)  # readable up to its last complete chunk
    assert runlog.truncated
    assert 0 < runlog.steps < N_STEPS
    k = np.rint(runlog.t / STEP)
    np.testing.assert_array_equal(k, np.arange(runlog.steps))
    assert "scenario.yaml" in runlog.attachments


def test_a_full_disk_is_refused_before_the_run(full_disk, tmp_path, cli, clean_error):
    disk, fill = full_disk
    scn = tmp_path / "full.yaml"
    scn.write_text(SCENARIO)
    fill()
    for argv in (
        ["run", scn, "--no-log", "--json", disk / "summary.json"],
        ["run", scn, "--log-dir", disk / "logs"],
    ):
        code, out, err = cli(argv)
        message = clean_error(code, err, expected_code=1)
        assert "no space left on device" in message
        assert out == ""  # refused before the run: no summary
    assert not (disk / "summary.json").exists()
    assert not (disk / "logs").exists()


def test_output_file_is_written_whole_or_not_at_all(tmp_path, monkeypatch):
    """A full disk while --json is written: the old file stays, no 0-byte file, no debris."""
    from cosim.cli.common import write_output_file
    from cosim.errors import RunError

    path = tmp_path / "summary.json"
    path.write_text('{"old": true}\n')

    def fsync(fd):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fsync", fsync)
    with pytest.raises(RunError, match="no space left on device"):
        write_output_file(path, '{"new": true}\n', "--json")
    assert path.read_text() == '{"old": true}\n'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]
    monkeypatch.undo()
    new = tmp_path / "new.json"
    monkeypatch.setattr(os, "fsync", fsync)
    with pytest.raises(RunError):
        write_output_file(new, "{}\n", "--json")
    assert not new.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_unwritable_outputs_are_refused_before_any_work(tmp_path, cli, clean_error):
    """/proc refuses new files even to root, whom os.access lets write anywhere."""
    scn = tmp_path / "s.yaml"
    scn.write_text(SCENARIO.replace("duration_s: 60", "duration_s: 0.5"))
    proc = pathlib.Path("/proc/cosim-test")
    for argv, flag in (
        (["run", scn, "--no-log", "--json", proc / "s.json"], "--json"),
        (["run", scn, "--log-dir", proc / "logs"], "the log folder"),
        (
            [
                "design",
                "--tau-phi",
                "0.5",
                "--tau-theta",
                "0.5",
                "--step",
                "0.05",
                "--out",
                proc / "g.yaml",
            ],
            "--out",
        ),
        (
            ["design", "--tau-phi", "0.5", "--tau-theta", "0.5", "--step", "0.05", "--plots", proc],
            "--plots",
        ),
        (["sweep", scn, "--vary", "tau=0.5,1", "--out", proc / "t.csv"], "--out"),
        (
            ["sweep", scn, "--vary", "tau=0.5,1", "--out", tmp_path / "t.csv", "--plots", proc],
            "--plots",
        ),
        (["encounters", "--n", "2", "--json", proc / "e.json"], "--json"),
        (["encounters", "--n", "2", "--mcap", proc], "--mcap"),
        (["plant", "build", "--out", proc / "pb"], "--out"),
    ):
        code, out, err = cli(argv)
        message = clean_error(code, err)
        assert flag in message and "/proc" in message, message
        assert "cannot write" in message
        assert out == ""
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.yaml"]
