"""plant.build and ``cosim plant build``: caching, atomic writes, errors, the token."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess
import sys
import zipfile

import fmpy
import pytest

from cosim.cli import main as cosim_main
from plant import build
from plant.build import PlantBuildError, build_fmu, instantiation_token, source_hash


@pytest.fixture
def cache(tmp_path, monkeypatch) -> pathlib.Path:
    """A fresh, empty FMU cache for this test."""
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    return tmp_path / "xdg" / "uav-cosim"


@pytest.fixture
def plant_copy(tmp_path, monkeypatch) -> pathlib.Path:
    """A private copy of the C sources that build.py compiles instead of the real ones."""
    root = tmp_path / "plant"
    for sub in ("uav", "src"):
        shutil.copytree(build.PLANT_DIR / sub, root / sub)
    monkeypatch.setattr(build, "PLANT_DIR", root)
    monkeypatch.setattr(build, "MODEL_DIR", root / "uav")
    monkeypatch.setattr(build, "SRC_DIR", root / "src")
    return root


def test_second_build_is_a_cache_hit(cache):
    first = build_fmu(2)
    assert first.parent == cache and first.suffix == ".fmu"
    stamp = first.stat().st_mtime_ns
    assert build_fmu(2) == first
    assert first.stat().st_mtime_ns == stamp  # not rewritten
    # no temp files left; the FMU and its record (size and hash, plant.cache)
    assert sorted(p.name for p in cache.iterdir()) == [first.name, first.name + ".sha256"]


def test_force_rebuilds_the_same_fmu(cache):
    first = build_fmu(3)
    inode = first.stat().st_ino
    content = first.read_bytes()
    again = build_fmu(3, force=True)
    assert again == first and again.stat().st_ino != inode  # replaced, not edited in place
    assert again.read_bytes() == content  # deterministic: same sources, same bytes


def test_out_dir_gets_a_copy(cache, tmp_path):
    out = build_fmu(2, tmp_path / "dist" / "fmus")
    assert out == tmp_path / "dist" / "fmus" / "UAVPlant-fmi2.fmu"
    assert out.read_bytes() == build_fmu(2).read_bytes()


def test_versions_and_sources_key_the_cache(cache, plant_copy):
    digest2, digest3 = source_hash(2), source_hash(3)
    assert digest2 != digest3
    model = plant_copy / "uav" / "model.c"
    model.write_text(model.read_text() + "\n/* edited */\n")
    edited = source_hash(2)
    assert edited != digest2
    (plant_copy / "uav" / "readme.md").write_text("docs do not change the binary")
    assert source_hash(2) == edited


def test_token_comes_from_the_hash_and_the_binary_checks_it(plant_fmu2, plant_fmu3):
    for version, fmu in ((2, plant_fmu2), (3, plant_fmu3)):
        md = fmpy.read_model_description(str(fmu))
        token = md.guid if version == 2 else md.instantiationToken
        # the session fixtures were built from these sources with this compiler
        assert token == instantiation_token(source_hash(version))
        with zipfile.ZipFile(fmu) as zf:
            library = next(n for n in zf.namelist() if n.startswith("binaries/"))
            assert token.encode() in zf.read(library)


def test_compile_error_is_reported_with_the_compiler_output(cache, plant_copy):
    model = plant_copy / "uav" / "model.c"
    model.write_text(model.read_text() + "\nstatic int unused_and_broken(void) { return }\n")
    with pytest.raises(PlantBuildError, match="compiling the UAVPlant FMI 2 FMU failed") as err:
        build_fmu(2)
    assert isinstance(err.value, RuntimeError)
    assert "model.c" in str(err.value) and "error" in str(err.value)
    assert not cache.exists() or not list(cache.glob("*.fmu"))


def test_warnings_are_errors(cache, plant_copy):
    model = plant_copy / "uav" / "model.c"
    model.write_text(model.read_text() + "\nint plant_unused_parameter(int a) { return 0; }\n")
    with pytest.raises(PlantBuildError, match="unused parameter"):
        build_fmu(2)


def test_no_compiler(cache, monkeypatch, tmp_path):
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    with pytest.raises(PlantBuildError, match="no C compiler found"):
        build_fmu(2)
    monkeypatch.setenv("CC", "no-such-cc --flag")
    with pytest.raises(PlantBuildError, match="CC='no-such-cc --flag' is not an executable"):
        build_fmu(2)


def test_bad_version():
    with pytest.raises(ValueError, match="fmi_version must be 2 or 3"):
        build_fmu(4)


def test_two_processes_building_at_once(tmp_path):
    """Both succeed and leave one valid FMU: every write is a rename into place."""
    env = dict(os.environ, XDG_CACHE_HOME=str(tmp_path / "xdg"))
    code = "from plant.build import build_fmu; print(build_fmu(2, force=True))"
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", code], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE
        )
        for _ in range(2)
    ]
    results = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], results
    paths = {out.decode().strip() for out, _ in results}
    assert len(paths) == 1
    fmu = pathlib.Path(paths.pop())
    assert fmpy.validation.validate_fmu(str(fmu)) == []
    assert sorted(p.name for p in fmu.parent.iterdir()) == [fmu.name, fmu.name + ".sha256"]


def test_cli_build_prints_the_path_last(cache, tmp_path, capsys):
    assert cosim_main(["plant", "build", "--fmi", "3", "--out", str(tmp_path / "o")]) == 0
    last = capsys.readouterr().out.strip().splitlines()[-1]
    assert pathlib.Path(last) == tmp_path / "o" / "UAVPlant-fmi3.fmu"
    assert fmpy.read_model_description(last).fmiVersion == "3.0"
    assert cosim_main(["plant", "build"]) == 0
    assert pathlib.Path(capsys.readouterr().out.strip().splitlines()[-1]).parent == cache


def test_cli_errors(cache, tmp_path, capsys, monkeypatch):
    a_file = tmp_path / "f"
    a_file.write_text("")
    assert cosim_main(["plant", "build", "--out", str(a_file)]) == 2
    assert "--out" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        cosim_main(["plant", "build", "--fmi", "4"])
    assert exit_.value.code == 2
    monkeypatch.setenv("CC", "no-such-cc")
    assert cosim_main(["plant", "build"]) == 1
    assert "cosim: error: CC='no-such-cc'" in capsys.readouterr().err
