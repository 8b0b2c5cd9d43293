"""Unpacked FMUs never outlive their process (cosim.slaves.unpack).

Every FMU is unpacked into a folder of its own under the unpack root; the folder goes
when the instance is freed, when unpacking or instantiating fails, after an internal
error, after the start check refuses the plant, when the disk fills while unpacking,
and, after a SIGKILL, at the next extraction of any process.
"""

from __future__ import annotations

import errno
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from cosim.errors import InputError
from cosim.slaves import unpack

SCENARIO = """\
name: unpack
{plant}
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: {duration}}}
"""


@pytest.fixture
def root(tmp_path, monkeypatch) -> pathlib.Path:
    """The unpack root of this test (empty at the start)."""
    folder = tmp_path / "unpack"
    monkeypatch.setenv("COSIM_FMU_UNPACK_DIR", str(folder))
    return folder


def _left(root: pathlib.Path) -> list[str]:
    return sorted(os.listdir(root)) if root.exists() else []


def _scenario(tmp_path, fmu="", duration=1) -> pathlib.Path:
    path = tmp_path / "s.yaml"
    plant = f"plant: {{fmu: {fmu}}}" if fmu else ""
    path.write_text(SCENARIO.format(plant=plant, duration=duration))
    return path


def test_a_run_and_a_faulty_run_leave_nothing(tmp_path, root, cli, make_fault_variant):
    code, _, err = cli(["run", _scenario(tmp_path), "--no-log"])
    assert code == 0, err
    assert root.exists() and _left(root) == []
    make_fault_variant(tmp_path / "error.fmu", "error", at_s=0.5)
    code, _, err = cli(["run", _scenario(tmp_path, "error.fmu"), "--no-log"])
    assert code == 1, err
    assert _left(root) == []


def test_an_internal_error_after_instantiation_leaves_nothing(tmp_path, root, cli, monkeypatch):
    from cosim.slaves.base import SlavePlant

    real = SlavePlant.setup

    def setup(self, scenario):
        real(self, scenario)
        raise KeyError("a bug in the set-up")

    monkeypatch.setattr(SlavePlant, "setup", setup)
    code, _, err = cli(["run", _scenario(tmp_path), "--no-log"])
    assert code == 1 and "internal error: KeyError" in err
    assert _left(root) == []
    # Plants kept for reuse by earlier tests of this process live under another root.
    assert [f for f in unpack.live_extractions() if f.startswith(str(root))] == []


def test_instantiation_failure_leaves_nothing_and_the_cwd(tmp_path, root, cli, make_fault_variant):
    make_fault_variant(tmp_path / "construct.fmu", "construct")
    cwd = os.getcwd()
    code, _, err = cli(["run", _scenario(tmp_path, "construct.fmu"), "--no-log"])
    assert code == 2 and "cannot be instantiated" in err, err
    assert os.getcwd() == cwd  # fmpy changes into the binaries folder and stays there
    assert _left(root) == []


def test_a_full_disk_while_unpacking(tmp_path, root, cli, monkeypatch, clean_error):
    """ENOSPC while the FMU is written out: exit 1, the message says so, nothing left."""
    real_open = open

    class Full:
        def __init__(self, f):
            self.f = f

        def write(self, data):
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

    def full_open(path, mode="r", *args, **kwargs):
        f = real_open(path, mode, *args, **kwargs)
        return Full(f) if "w" in mode else f

    monkeypatch.setattr(unpack, "open", full_open, raising=False)
    code, _, err = cli(["run", _scenario(tmp_path), "--no-log"])
    message = clean_error(code, err, expected_code=1)
    assert "no space left on device unpacking" in message
    assert "UAVPlant" in message
    assert _left(root) == []


def test_unpacking_counts_the_bytes_whatever_the_headers_say(tmp_path, root, monkeypatch):
    monkeypatch.setattr(unpack, "check_archive", lambda path: None)
    monkeypatch.setattr(unpack, "MAX_UNPACKED_BYTES", 1000)
    import zipfile

    fmu = tmp_path / "big.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("resources/a.bin", b"\0" * 5000)
    with pytest.raises(InputError, match="unpacks to more than the limit"):
        unpack.extract_fmu(fmu)
    assert _left(root) == []


def test_stale_folders_of_dead_processes_are_removed(tmp_path, root):
    root.mkdir()
    dead = 2**22 + 12345  # above the usual pid_max: no such process
    while True:
        try:
            os.kill(dead, 0)
            dead += 1
        except ProcessLookupError:
            break
    (root / f"fmu-{dead}-abc").mkdir()
    (root / f"fmu-{os.getppid()}-def").mkdir()  # alive: kept
    (root / "unrelated").mkdir()
    removed = unpack.clean_stale_extractions(root)
    assert [p.name for p in removed] == [f"fmu-{dead}-abc"]
    assert _left(root) == sorted([f"fmu-{os.getppid()}-def", "unrelated"])


LONG = """\
name: long
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: oncoming
    position_m: [9000, 100, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {step_s: 0.01, duration_s: 3000}
"""


def test_sigkill_leaves_a_folder_the_next_extraction_removes(tmp_path, root, plant_fmu2):
    (tmp_path / "long.yaml").write_text(LONG)
    env = dict(os.environ, COSIM_FMU_UNPACK_DIR=str(root))
    proc = subprocess.Popen(
        [sys.executable, "-m", "cosim.cli", "run", "long.yaml", "--no-log", "--realtime", "50"],
        cwd=tmp_path,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )
    try:
        mine = f"fmu-{proc.pid}-"
        deadline = time.monotonic() + 120
        while not any(n.startswith(mine) for n in _left(root)):
            assert proc.poll() is None, proc.stderr.read()
            assert time.monotonic() < deadline, "the run did not unpack its FMU"
            time.sleep(0.05)
        proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stderr.close()
    left = [n for n in _left(root) if n.startswith(mine)]
    assert left, "SIGKILL leaves no chance to clean: the folder is still there"
    # the next extraction, by any process, removes it
    folder = unpack.extract_fmu(plant_fmu2)  # this process: cleans first, then unpacks
    try:
        assert not any(n.startswith(mine) for n in _left(root))
    finally:
        unpack.remove_extraction(folder)
    assert _left(root) == []


def test_an_oversized_model_description_is_refused_before_fmpy_reads_it(tmp_path, monkeypatch):
    import zipfile

    monkeypatch.setattr(unpack, "MAX_XML_BYTES", 1000)
    fmu = tmp_path / "xml.fmu"
    with zipfile.ZipFile(fmu, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("modelDescription.xml", "<" + " " * 5000 + "/>")
    with pytest.raises(InputError, match=r"modelDescription\.xml is 0 MiB, more than the limit"):
        unpack.check_archive(fmu)
