"""Issue 29: the caches and the FMU unpack folder, as a new user and as a hostile local
user finds them.

- items 10, 16 and the note on a zero-byte kernel: a cached kernel library or plant FMU
  that was cut short, emptied or replaced is rebuilt, with a note, never loaded; a user
  FMU whose binary was cut short is an InputError, and ``cosim check-fmu`` says so;
- item 11: without a usable C compiler a warm cache still runs (compiled loop), a cold
  one runs a user's FMU in the Python loop with one note, and the built-in plant says
  clearly that it needs a compiler;
- item 12: a cache path that is a file, or a cache that cannot be written: the run goes
  on (a private folder, or the Python loop) with one warning or note;
- item 9: a compiler that hangs is stopped by ``COSIM_COMPILE_TIMEOUT_S`` and by
  SIGTERM;
- item 4: an unpack or cache folder that another user owns, anyone may write, or that
  is a symbolic link or a file is not used (a private folder is, with one warning).

Every run here is a ``python -m cosim.cli`` process (a kernel loaded once stays loaded
in a process) on a copy of the session's warm cache, so no test compiles the plant.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import signal
import stat
import subprocess
import sys
import time
import zipfile

import pytest

from cosim.log.reader import read_log

NOBODY = 65534

SMALL = """\
name: small
{plant}ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: 0.05, duration_s: 2}}
"""


@pytest.fixture(scope="module")
def session_cache(plant_fmu2) -> pathlib.Path:
    """The session's FMU cache (plant FMI 2 and the kernel built, with their records)."""
    from cosim.kernel.build import build_kernel
    from plant.build import cache_dir

    build_kernel()
    return cache_dir()


@pytest.fixture
def xdg(tmp_path, session_cache) -> pathlib.Path:
    """A copy of the warm session cache as this test's XDG_CACHE_HOME."""
    root = tmp_path / "xdg"
    shutil.copytree(session_cache, root / "uav-cosim", ignore=shutil.ignore_patterns("controllers"))
    return root


def cached(xdg: pathlib.Path, pattern: str) -> pathlib.Path:
    (path,) = [p for p in (xdg / "uav-cosim").glob(pattern) if not p.name.endswith(".sha256")]
    return path


def scenario(tmp_path, plant_fmu: pathlib.Path | None = None) -> pathlib.Path:
    plant = "" if plant_fmu is None else f"plant: {{fmu: {plant_fmu}}}\n"
    path = tmp_path / "s.yaml"
    path.write_text(SMALL.format(plant=plant))
    return path


def run(tmp_path, xdg, *args, env=None, timeout=120) -> subprocess.CompletedProcess:
    full = dict(os.environ, XDG_CACHE_HOME=str(xdg), COSIM_FMU_UNPACK_DIR=str(tmp_path / "unpack"))
    full.pop("PYTHONWARNINGS", None)
    full.update(env or {})
    return subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", *map(str, args)],
        cwd=tmp_path,
        env=full,
        capture_output=True,
        text=True,
        timeout=timeout,
        stdin=subprocess.DEVNULL,
    )


def step_loop(logs: pathlib.Path) -> str:
    (path,) = logs.glob("*.mcap")
    runlog = read_log(path)
    assert runlog.status == "complete"
    return runlog.metadata["provenance"]["step_loop"]


def no_trouble(proc) -> None:
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr and "internal error" not in proc.stderr


# -- cached files that are not what was built (items 10, 16, zero-byte kernel) ----------


@pytest.mark.parametrize("size", [4000, 0], ids=["truncated", "zero-bytes"])
def test_a_damaged_cached_kernel_is_rebuilt_and_said(tmp_path, xdg, size):
    lib = cached(xdg, "cosim-kernel-*.so")
    good = lib.read_bytes()
    with open(lib, "r+b") as f:
        f.truncate(size)
    proc = run(tmp_path, xdg, scenario(tmp_path), "--log-dir", "logs")
    no_trouble(proc)
    assert f"cosim: note: the cached step kernel {lib} is not used" in proc.stderr
    assert f"it is {size:,} bytes, {len(good):,} when it was built" in proc.stderr
    assert "it is rebuilt" in proc.stderr
    assert step_loop(tmp_path / "logs") == "compiled"
    assert lib.stat().st_size == len(good)


def test_a_kernel_replaced_by_a_library_without_its_symbols_is_rebuilt(tmp_path, xdg):
    lib = cached(xdg, "cosim-kernel-*.so")
    with zipfile.ZipFile(cached(xdg, "UAVPlant-fmi2-*.fmu")) as zf:
        (binary,) = [n for n in zf.namelist() if n.startswith("binaries/")]
        lib.write_bytes(zf.read(binary))  # a valid shared library, not the kernel
    proc = run(tmp_path, xdg, scenario(tmp_path), "--log-dir", "logs")
    no_trouble(proc)
    assert f"the cached step kernel {lib} is not used" in proc.stderr
    assert step_loop(tmp_path / "logs") == "compiled"


def test_a_kernel_of_the_right_size_with_other_bytes_is_rebuilt(tmp_path, xdg):
    lib = cached(xdg, "cosim-kernel-*.so")
    data = bytearray(lib.read_bytes())
    data[len(data) // 2] ^= 0xFF
    lib.write_bytes(bytes(data))
    proc = run(tmp_path, xdg, scenario(tmp_path), "--log-dir", "logs")
    no_trouble(proc)
    assert "its SHA-256 differs from the one recorded when it was built" in proc.stderr
    assert step_loop(tmp_path / "logs") == "compiled"


def test_a_truncated_cached_plant_fmu_is_rebuilt(tmp_path, xdg):
    fmu = cached(xdg, "UAVPlant-fmi2-*.fmu")
    size = fmu.stat().st_size
    with open(fmu, "r+b") as f:
        f.truncate(size // 2)
    proc = run(tmp_path, xdg, scenario(tmp_path), "--no-log")
    no_trouble(proc)
    assert f"cosim: note: the cached plant FMU {fmu} is not used" in proc.stderr
    assert fmu.stat().st_size == size and zipfile.ZipFile(fmu).testzip() is None


def cut_binary(src: pathlib.Path, dest: pathlib.Path, size: int = 4000) -> pathlib.Path:
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dest, "w", zipfile.ZIP_DEFLATED) as zout:
        for info in zin.infolist():
            data = zin.read(info.filename)
            if info.filename.startswith("binaries/"):
                data = data[:size]
            zout.writestr(info, data)
    return dest


def test_a_user_fmu_with_a_truncated_binary_is_an_input_error(tmp_path, xdg, plant_fmu2):
    fmu = cut_binary(plant_fmu2, tmp_path / "cut.fmu")
    proc = run(tmp_path, xdg, scenario(tmp_path, fmu), "--no-log")
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert proc.stderr.count("cosim: error:") == 1 and "Traceback" not in proc.stderr
    assert "cut.fmu" in proc.stderr and "is damaged: it is cut short: 4,000 bytes" in proc.stderr


def test_check_fmu_reports_a_binary_that_kills_its_loader(tmp_path, xdg, plant_fmu2, monkeypatch):
    """The headers say nothing wrong, but loading the binary kills the loader (SIGBUS):
    ``cosim check-fmu`` loads it in a child process and reports it."""
    from cosim.slaves import unpack

    fmu = cut_binary(plant_fmu2, tmp_path / "cut.fmu")
    env = dict(os.environ, XDG_CACHE_HOME=str(xdg), COSIM_FMU_UNPACK_DIR=str(tmp_path / "u"))
    env.pop("PYTHONWARNINGS", None)
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "check-fmu", str(fmu)],
        env=env,
        capture_output=True,
        text=True,
        timeout=60,
        stdin=subprocess.DEVNULL,
    )
    assert proc.returncode == 2, (proc.returncode, proc.stderr)
    assert "is damaged: it is cut short" in proc.stdout + proc.stderr
    # with the header check out of the way, the child-process load still finds it
    monkeypatch.setattr(unpack, "elf_problem", lambda data: None)
    monkeypatch.setenv("COSIM_FMU_UNPACK_DIR", str(tmp_path / "u2"))
    import fmpy

    why = unpack.load_problem(fmu, fmpy.read_model_description(str(fmu)))
    assert why is not None and "cannot be loaded" in why
    assert os.listdir(tmp_path / "u2") == []


# -- no compiler (item 11) -----------------------------------------------------------


@pytest.mark.parametrize("how", ["CC=/bin/false", "no compiler on PATH"])
def test_a_warm_cache_runs_without_a_compiler(tmp_path, xdg, how):
    env = {"CC": "/bin/false"} if how.startswith("CC") else {"CC": "", "PATH": str(tmp_path)}
    proc = run(tmp_path, xdg, scenario(tmp_path), "--log-dir", "logs", env=env)
    no_trouble(proc)
    assert "cosim: note" not in proc.stderr and "cosim: warning" not in proc.stderr
    assert step_loop(tmp_path / "logs") == "compiled"


def test_a_cold_cache_without_a_compiler_runs_a_user_fmu_in_the_python_loop(tmp_path, plant_fmu2):
    proc = run(
        tmp_path, tmp_path / "cold", scenario(tmp_path, plant_fmu2), "--log-dir", "logs",
        env={"CC": "/bin/false"},
    )  # fmt: skip
    no_trouble(proc)
    notes = [line for line in proc.stderr.splitlines() if line.startswith("cosim: note:")]
    assert len(notes) == 1, proc.stderr
    assert "the step kernel cannot be built" in notes[0] and "/bin/false" in notes[0]
    assert "runs take the Python loop" in notes[0]
    assert step_loop(tmp_path / "logs").startswith("python")


def test_the_builtin_plant_without_a_compiler_and_cache_says_so(tmp_path):
    proc = run(
        tmp_path, tmp_path / "cold", scenario(tmp_path), "--no-log", env={"CC": "/bin/false"}
    )
    assert proc.returncode == 1, proc.stderr
    assert proc.stderr.count("cosim: error:") == 1 and "internal error" not in proc.stderr
    assert "the built-in plant FMU (FMI 2) cannot be built" in proc.stderr
    assert "/bin/false --version` exited with 1" in proc.stderr
    assert "is not in the cache" in proc.stderr and "install a C compiler" in proc.stderr


# -- caches that cannot be used (item 12) ----------------------------------------------


def test_a_cache_path_that_is_a_file(tmp_path, plant_fmu2):
    xdg = tmp_path / "xdg"
    xdg.mkdir()
    (xdg / "uav-cosim").write_text("not a folder")
    proc = run(tmp_path, xdg, scenario(tmp_path, plant_fmu2), "--no-log", env={"CC": "/bin/false"})
    no_trouble(proc)
    assert f"cosim: warning: the FMU cache {xdg / 'uav-cosim'} is not a folder" in proc.stderr
    assert (xdg / "uav-cosim").read_text() == "not a folder"


@pytest.fixture
def immutable(tmp_path):
    """``immutable(folder)``: make it read-only even to root (chattr +i), undone after."""
    made = []

    def make(folder: pathlib.Path) -> pathlib.Path:
        folder.mkdir(parents=True, mode=0o700, exist_ok=True)
        if subprocess.run(["chattr", "+i", str(folder)], capture_output=True).returncode:
            pytest.skip("chattr +i is not available here")
        made.append(folder)
        return folder

    yield make
    for folder in made:
        subprocess.run(["chattr", "-i", str(folder)], check=False)


def test_a_read_only_empty_cache_runs_in_the_python_loop(tmp_path, plant_fmu2, immutable):
    xdg = tmp_path / "xdg"
    immutable(xdg / "uav-cosim")
    proc = run(tmp_path, xdg, scenario(tmp_path, plant_fmu2), "--log-dir", "logs")
    no_trouble(proc)
    assert "cosim: note: the step kernel cannot be built (cannot write in the cache" in proc.stderr
    assert step_loop(tmp_path / "logs").startswith("python")


# -- a compiler that hangs (item 9) ----------------------------------------------------


def fake_compiler(tmp_path) -> pathlib.Path:
    """A C compiler that knows its version but never finishes a compilation (it sleeps
    30 s, then fails: everything still ends by itself); it touches ``compiling`` first."""
    cc = tmp_path / "slowcc"
    cc.write_text(
        "#!/bin/sh\n"
        'if [ "$1" = --version ]; then echo "slowcc 1.0"; exit 0; fi\n'
        f"touch {tmp_path / 'compiling'}\n"
        "exec sleep 30\n"
    )
    cc.chmod(0o755)
    return cc


def test_a_hung_compiler_is_stopped_by_the_compile_timeout(tmp_path, xdg, plant_fmu2):
    env = {"CC": str(fake_compiler(tmp_path)), "COSIM_COMPILE_TIMEOUT_S": "1"}
    t0 = time.monotonic()
    proc = run(tmp_path, xdg, scenario(tmp_path, plant_fmu2), "--log-dir", "logs", env=env)
    took = time.monotonic() - t0
    no_trouble(proc)
    assert took < 20, f"the hung compiler was waited for ({took:.1f} s)"
    assert "compiling the step kernel took longer than 1 s" in proc.stderr
    assert step_loop(tmp_path / "logs").startswith("python")
    assert not list((xdg / "uav-cosim").glob(".kernel-*"))


def test_sigterm_stops_a_run_during_the_kernel_build(tmp_path, xdg, plant_fmu2):
    env = dict(os.environ, XDG_CACHE_HOME=str(xdg), CC=str(fake_compiler(tmp_path)))
    env["COSIM_FMU_UNPACK_DIR"] = str(tmp_path / "unpack")
    env.pop("PYTHONWARNINGS", None)
    argv = [sys.executable, "-m", "cosim.cli", "run", str(scenario(tmp_path, plant_fmu2))]
    proc = subprocess.Popen(
        [*argv, "--log-dir", "logs"],
        cwd=tmp_path,
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 60
        while not (tmp_path / "compiling").exists():
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.05)
        t0 = time.monotonic()
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=20)
        took = time.monotonic() - t0
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert took < 15, f"SIGTERM waited for the compiler ({took:.1f} s)"  # it sleeps 30 s
    assert proc.returncode == 143, err
    assert "terminated by SIGTERM" in err and "Traceback" not in err
    assert not list((xdg / "uav-cosim").glob(".kernel-*"))
    assert not (tmp_path / "logs").exists() or not list((tmp_path / "logs").glob("*.mcap"))


# -- folders another user made (item 4) ------------------------------------------------


@pytest.fixture
def fresh_folders(monkeypatch):
    """plant.cache's per-process memory of stand-in folders and said warnings, emptied."""
    from plant import cache

    monkeypatch.setattr(cache, "_FALLBACK", {})
    monkeypatch.setattr(cache, "_SAID", set())
    return cache


def shared(path: pathlib.Path, owner: int | None = NOBODY, mode: int = 0o777) -> pathlib.Path:
    path.mkdir()
    os.chmod(path, mode)
    if owner is not None:
        os.chown(path, owner, -1)
    return path


@pytest.mark.parametrize(
    ("make", "why"),
    [
        (lambda p: shared(p), "is owned by another user (uid 65534)"),
        (lambda p: shared(p, owner=None), "can be written by other users (mode 0777)"),
        (lambda p: shared(p, mode=0o700), "is owned by another user (uid 65534)"),
        (
            lambda p: p.symlink_to(shared(p.with_name("elsewhere"), owner=None, mode=0o700)),
            "is a symbolic link",
        ),
        (lambda p: p.write_text("in the way"), "is not a folder"),
    ],
    ids=["other-user-0777", "mine-0777", "other-user-0700", "symlink", "file"],
)
def test_an_unpack_folder_not_private_is_not_used(
    tmp_path, fresh_folders, monkeypatch, capsys, make, why
):
    from cosim.slaves import unpack

    root = tmp_path / "uav-cosim-0"
    make(root)
    monkeypatch.setenv("COSIM_FMU_UNPACK_DIR", str(root))
    got = unpack.extraction_root()
    assert got != root and root not in got.parents
    st = os.lstat(got)
    assert st.st_uid == os.getuid() and stat.S_IMODE(st.st_mode) == 0o700
    err = capsys.readouterr().err
    assert f"cosim: warning: the FMU unpack folder {root} {why}: it is not used" in err
    assert unpack.extraction_root() == got  # one stand-in, one warning, per process
    assert capsys.readouterr().err == ""


def test_a_private_folder_of_ones_own_is_used_and_made_0700(tmp_path, fresh_folders, capsys):
    mine = shared(tmp_path / "mine", owner=None, mode=0o755)
    assert fresh_folders.private_folder(mine, "the FMU cache") == mine
    assert stat.S_IMODE(mine.stat().st_mode) == 0o700
    new = fresh_folders.private_folder(tmp_path / "new" / "uav-cosim", "the FMU cache")
    assert new == tmp_path / "new" / "uav-cosim" and stat.S_IMODE(new.stat().st_mode) == 0o700
    assert capsys.readouterr().err == ""


def test_a_shared_default_unpack_folder_is_not_used_by_a_run(tmp_path, xdg, plant_fmu2):
    """The issue's case: another user made $TMPDIR/uav-cosim-<uid> first (mode 0777)."""
    tmpdir = tmp_path / "tmp"
    tmpdir.mkdir()
    trap = shared(tmpdir / f"uav-cosim-{os.getuid()}")
    env = {"TMPDIR": str(tmpdir)}
    full = dict(os.environ, XDG_CACHE_HOME=str(xdg), **env)
    full.pop("COSIM_FMU_UNPACK_DIR", None)
    full.pop("PYTHONWARNINGS", None)
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", str(scenario(tmp_path, plant_fmu2)), "--no-log"],
        cwd=tmp_path,
        env=full,
        capture_output=True,
        text=True,
        timeout=120,
        stdin=subprocess.DEVNULL,
    )
    no_trouble(proc)
    assert f"the FMU unpack folder {trap} is owned by another user (uid 65534)" in proc.stderr
    assert os.listdir(trap) == []  # nothing of the run was unpacked where others write
    assert [p.name for p in tmpdir.iterdir()] == [trap.name]  # the stand-in is gone too


def test_a_cache_another_user_owns_is_not_used(tmp_path, session_cache, plant_fmu2):
    xdg = tmp_path / "xdg"
    xdg.mkdir()
    trap = shared(xdg / "uav-cosim")
    proc = run(tmp_path, xdg, scenario(tmp_path, plant_fmu2), "--no-log", env={"CC": "/bin/false"})
    no_trouble(proc)
    assert f"cosim: warning: the FMU cache {trap} is owned by another user" in proc.stderr
    assert os.listdir(trap) == []
