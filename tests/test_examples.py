"""Every script in examples/ runs as it is: exit 0, PNGs in the folder it is given."""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "examples").glob("*.py"))


def _run(script: pathlib.Path, *args: str, tmpdir: pathlib.Path) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    env["PYTHONPATH"] = os.pathsep.join(p for p in (str(ROOT), env.get("PYTHONPATH")) if p)
    env["TMPDIR"] = str(tmpdir)  # where a script's default output folder goes
    env["MPLCONFIGDIR"] = str(tmpdir / "mplconfig")
    # FMUs unpack under the extraction root (cosim.slaves.unpack), by default a folder
    # of TMPDIR that outlives the run: kept apart from the script's output folder
    env["COSIM_FMU_UNPACK_DIR"] = str(tmpdir / "fmu-unpack")
    return subprocess.run(
        [sys.executable, "-W", "error", str(script), *args],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=env,
        timeout=300,
        check=False,
    )


def test_there_are_examples():
    assert {p.name for p in EXAMPLES} >= {"design_margins.py", "tau_sweep.py"}


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_runs_and_writes_pngs(script, tmp_path):
    out = tmp_path / "out"
    proc = _run(script, str(out), tmpdir=tmp_path)
    assert proc.returncode == 0, proc.stderr
    pngs = sorted(out.glob("*.png"))
    assert pngs, proc.stdout
    for png in pngs:
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
        assert png.stat().st_size > 10_000, png
    assert proc.stdout.strip()  # it says what it found
    for png in pngs:
        assert str(png) in proc.stdout


@pytest.mark.parametrize("script", EXAMPLES, ids=lambda p: p.name)
def test_example_writes_to_a_fresh_temp_folder_by_default(script, tmp_path):
    proc = _run(script, tmpdir=tmp_path)
    assert proc.returncode == 0, proc.stderr
    folders = [
        p for p in tmp_path.iterdir() if p.is_dir() and p.name not in ("mplconfig", "fmu-unpack")
    ]
    assert len(folders) == 1, folders
    assert sorted(folders[0].glob("*.png"))
