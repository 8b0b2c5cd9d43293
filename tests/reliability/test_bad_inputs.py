"""The bad-input corpus (tests/bad_inputs/cases.yaml): one clear message, exit code 2.

Each case is copied into a fresh folder with the files it needs (broken FMUs are built
here, see MAKERS) and run through ``cosim.cli.main`` in this process; a few also run as a
real ``python -m cosim.cli`` process. Every case must give exactly one ``cosim: error:``
message holding the expected fragments (the file and the key or variable), exit code 2,
no traceback (``--debug`` shows it), and leave the log folder exactly as it was: an
earlier log keeps its bytes and mtime and no file appears.
"""

from __future__ import annotations

import os
import pathlib
import re
import shutil
import time
import zipfile

import pytest
import yaml

CORPUS = pathlib.Path(__file__).resolve().parents[1] / "bad_inputs"
CASES = yaml.safe_load((CORPUS / "cases.yaml").read_text(encoding="utf-8"))
BY_ID = {c["id"]: c for c in CASES}
DEFAULT_ARGS = ["run", "{file}", "--log-dir", "{logs}"]
EARLIER_LOG = b"\x89MCAP0\r\n an earlier run's log, which no failed command may touch"

# -- broken files, made in the case's folder ------------------------------------------

_ME_ONLY_XML = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MEOnly"
  guid="{8c4e810f-3df3-4a00-8276-176fa3c9f000}"
  numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="MEOnly"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="1"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"""

_FMI1_XML = """<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="1.0" modelName="Old" modelIdentifier="Old"
  guid="{8c4e810f-3df3-4a00-8276-176fa3c9f001}" numberOfContinuousStates="0"
  numberOfEventIndicators="0">
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <Implementation>
    <CoSimulation_StandAlone>
      <Capabilities canHandleVariableCommunicationStepSize="true"/>
    </CoSimulation_StandAlone>
  </Implementation>
</fmiModelDescription>
"""


def _alias_bomb(levels: int = 9) -> str:
    """A flow list of nine levels of anchors, each aliased nine times: about 600 bytes
    that expand to 10^9 values (a 'billion laughs')."""
    text = "&i1 [x, x, x, x, x, x, x, x, x, x]"
    for i in range(2, levels + 1):
        text = f"&i{i} [{text}" + f", *i{i - 1}" * 9 + "]"
    return text


_DUPLICATE_MAP = """\
frame: NED
ownship:
  bank_cmd: {var: bank_cmd_deg, unit: deg}
  pitch_cmd: {var: pitch_cmd_deg, unit: deg}
  bank_cmd: {var: pitch_cmd_deg, unit: deg}
  position: {vars: [n, e, d], unit: ft}
  velocity: {vars: [vn, ve, vd], unit: kt}
  bank: bank_deg
  pitch: pitch_deg
"""


def _zip(path: pathlib.Path, files: dict[str, bytes | str]) -> None:
    with zipfile.ZipFile(path, "w") as zf:
        for name, data in files.items():
            zf.writestr(name, data)


def _rewrite_builtin(path: pathlib.Path, builtin: pathlib.Path, edit) -> None:
    """A copy of the built-in plant FMU with its modelDescription.xml passed through edit."""
    with zipfile.ZipFile(builtin) as src, zipfile.ZipFile(path, "w") as out:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = edit(data.decode("utf-8")).encode("utf-8")
            out.writestr(item, data)


def _repack_builtin(path: pathlib.Path, builtin: pathlib.Path, kind: str) -> None:
    """A copy of the built-in plant FMU with its binary moved to another platform's
    folder, its library replaced by garbage, or an extra entry of a given name."""
    what, _, arg = kind.partition(":")
    with zipfile.ZipFile(builtin) as src, zipfile.ZipFile(path, "w") as out:
        for item in src.infolist():
            data = src.read(item.filename)
            name = item.filename
            if name.startswith("binaries/"):
                if what == "builtin_platform":
                    name = name.replace("binaries/linux64/", f"binaries/{arg}/")
                elif what == "builtin_corrupt_library":
                    data = b"\x7fELF this is not a shared library" + b"\0" * 64
            out.writestr(name, data)
        if what == "builtin_extra":
            out.writestr(zipfile.ZipInfo(arg), b"an entry no FMU should have")


def _as_model_exchange(xml: str) -> str:
    new, n = re.subn(r"<CoSimulation [^>]*/>", '<ModelExchange modelIdentifier="UAVPlant"/>', xml)
    assert n == 1
    return new


def _rename(old: str, new: str):
    def edit(xml: str) -> str:
        assert xml.count(f'name="{old}"') == 1
        return xml.replace(f'name="{old}"', f'name="{new}"')

    return edit


def _causality(name: str, causality: str):
    """Give a variable another causality (and no start value, as a calculated one has)."""

    def edit(xml: str) -> str:
        pattern = rf'(name="{name}" valueReference="\d+" causality=")[a-zA-Z]+(".*?) start="[^"]*"'
        new, n = re.subn(pattern, rf"\g<1>{causality}\g<2>", xml, flags=re.DOTALL)
        assert n == 1
        return new

    return edit


def make(kind: str, path: pathlib.Path, request) -> None:
    """Create ``path`` as a broken input of the given kind (the ``make`` entries)."""
    if kind == "text":
        path.write_text("this is not a zip archive\n")
    elif kind == "empty":
        path.write_bytes(b"")
    elif kind == "directory":
        path.mkdir()
    elif kind == "latin1":
        path.write_bytes("# caf\xe9 crossing\nname: caf\xe9\n".encode("latin-1"))
    elif kind == "no_model_description":
        _zip(path, {"binaries/linux64/x.so": b"\x7fELF", "documentation/readme.txt": "hello"})
    elif kind == "broken_xml":
        _zip(path, {"modelDescription.xml": "<fmiModelDescription fmiVersion='2.0'"})
    elif kind == "model_exchange":
        _zip(path, {"modelDescription.xml": _ME_ONLY_XML})
    elif kind == "fmi1":
        _zip(path, {"modelDescription.xml": _FMI1_XML})
    elif kind == "alias_bomb_map":
        path.write_text(f"frame: NED\nparameters:\n  mass_kg: {_alias_bomb()}\n")
    elif kind == "alias_bomb_gains":
        path.write_text(f"k_psi: 1.0\nreport: {_alias_bomb()}\n")
    elif kind == "alias_bomb_sweep":
        path.write_text(f"scenario: nowhere.yaml\nvary:\n  tau: {_alias_bomb()}\n")
    elif kind == "duplicate_map":
        path.write_text(_DUPLICATE_MAP)
    elif kind == "deep_map":
        path.write_text("frame: ENU\nownship: " + "[" * 5000 + "]" * 5000 + "\n")
    elif kind.startswith("map:"):
        data = request.getfixturevalue("identity_map")()
        if kind == "map:two_roles":
            data["initial"]["bank"] = "psi0"
        elif kind == "map:no_initial":
            del data["initial"]
        path.write_text(yaml.safe_dump(data, sort_keys=False))
    elif kind == "builtin_copy":
        shutil.copyfile(request.getfixturevalue("plant_fmu2"), path)
    elif kind.startswith("gains:"):
        from cosim.gains import write_gains_yaml
        from guidance.design import design_gains

        write_gains_yaml(path, design_gains(0.5, 0.5, float(kind.split(":")[1]), 60.0))
    elif kind.startswith("faulty:"):
        request.getfixturevalue("make_fault_variant")(path, kind.split(":", 1)[1])
    elif kind == "zip_bomb":
        shutil.copyfile(request.getfixturevalue("zip_bomb_fmu"), path)
    elif kind.startswith(("builtin_platform:", "builtin_corrupt_library", "builtin_extra:")):
        _repack_builtin(path, request.getfixturevalue("plant_fmu2"), kind)
    elif kind.startswith("builtin"):
        builtin = request.getfixturevalue("plant_fmu2")
        what, _, arg = kind.partition(":")
        if what == "builtin_as_model_exchange":
            edit = _as_model_exchange
        elif what == "builtin_rename":
            edit = _rename(*arg.split("="))
        elif what == "builtin_causality":
            edit = _causality(*arg.split("="))
        else:
            raise ValueError(kind)
        _rewrite_builtin(path, builtin, edit)
    else:
        raise ValueError(f"unknown make kind {kind!r}")


# -- set-up and checks --------------------------------------------------------------------


def _snapshot(folder: pathlib.Path) -> dict[str, tuple[bytes, int]]:
    return {
        str(p.relative_to(folder)): (
            p.read_bytes() if p.is_file() else b"<dir>",
            p.stat().st_mtime_ns,
        )
        for p in sorted(folder.rglob("*"))
    }


def prepare(case: dict, tmp: pathlib.Path, request) -> tuple[list[str], pathlib.Path]:
    """Copy the case into ``tmp``; return its argv and the log folder."""
    logs = tmp / "logs"
    logs.mkdir()
    earlier = logs / "earlier-run.mcap"
    earlier.write_bytes(EARLIER_LOG)
    os.utime(earlier, ns=(1_000_000_000_000_000_000, 1_000_000_000_000_000_000))
    file = tmp / case["file"] if "file" in case else None
    if file is not None:
        shutil.copyfile(CORPUS / case["file"], file)
    for name, kind in (case.get("make") or {}).items():
        make(kind, tmp / name, request)
    values = ",".join(str(i) for i in range(1, 1001))
    subs = {"file": str(file), "tmp": str(tmp), "logs": str(logs), "values": values}
    argv = [a.format(**subs) for a in case.get("args", DEFAULT_ARGS)]
    return argv, logs


@pytest.fixture
def case_dir(tmp_path, monkeypatch):
    """A fresh folder, also the current directory (so a default ``logs/`` lands there);
    FMUs are unpacked in ``tmp_path/unpack``, which must be empty after each case."""
    folder = tmp_path / "case"
    folder.mkdir()
    monkeypatch.chdir(folder)
    monkeypatch.setenv("COSIM_FMU_UNPACK_DIR", str(tmp_path / "unpack"))
    return folder


def _left_unpacked(case_dir: pathlib.Path) -> list[str]:
    unpack = case_dir.parent / "unpack"
    return sorted(os.listdir(unpack)) if unpack.exists() else []


@pytest.fixture(scope="session")
def zip_bomb_fmu(plant_fmu2, tmp_path_factory) -> pathlib.Path:
    """The built-in plant FMU with 1.1 GiB of zeros in resources/: a 6 MB zip bomb."""
    path = tmp_path_factory.mktemp("zip-bomb") / "bomb.fmu"
    with zipfile.ZipFile(plant_fmu2) as src, zipfile.ZipFile(path, "w") as out:
        for item in src.infolist():
            out.writestr(item, src.read(item.filename))
    with zipfile.ZipFile(path, "a", zipfile.ZIP_DEFLATED, compresslevel=1) as out:
        with out.open("resources/zeros.bin", "w", force_zip64=True) as f:
            block = b"\0" * (1 << 24)
            for _ in range(70):
                f.write(block)
    return path


# -- the corpus --------------------------------------------------------------------------


def test_corpus_is_large_and_every_file_is_used():
    assert len(CASES) >= 40
    assert len(BY_ID) == len(CASES), "case ids must be unique"
    used = {c["file"] for c in CASES if "file" in c}
    on_disk = {p.name for p in [*CORPUS.glob("*.yaml"), *CORPUS.glob("*.daa")]} - {"cases.yaml"}
    assert used == on_disk
    for c in CASES:
        assert c.get("expect"), c["id"]
        assert c.get("what"), c["id"]


@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_bad_input_gives_one_clear_message(case, case_dir, request, cli, clean_error):
    argv, logs = prepare(case, case_dir, request)
    before = _snapshot(logs)
    listing = sorted(os.listdir(case_dir))
    start = time.monotonic()
    code, out, err = cli(argv)
    elapsed = time.monotonic() - start
    message = clean_error(code, err)
    if os.environ.get("COSIM_SHOW_MESSAGES"):
        print(f"\n[{case['id']}] {elapsed:.2f} s {message}")
    assert elapsed < 10.0, f"the answer took {elapsed:.1f} s"
    for fragment in case["expect"]:
        assert fragment in message, f"{fragment!r} not in {message!r}"
    assert _snapshot(logs) == before, "the log folder changed"
    assert sorted(os.listdir(case_dir)) == listing, "a file appeared"
    assert _left_unpacked(case_dir) == [], "an unpacked FMU was left behind"
    assert "log:" not in out


# A handful of cases through a real process: the same message, exit code 2, no traceback.
PROCESS_CASES = [
    "yaml_unclosed_list",
    "unknown_own_key",
    "zero_tau_phi",
    "target_faster",
    "fmu_model_exchange_only",
    "scenario_missing",
]


@pytest.mark.parametrize("case_id", PROCESS_CASES)
def test_bad_input_through_a_real_process(case_id, case_dir, request, cosim_process, clean_error):
    case = BY_ID[case_id]
    argv, logs = prepare(case, case_dir, request)
    before = _snapshot(logs)
    proc = cosim_process(argv, cwd=case_dir)
    message = clean_error(proc.returncode, proc.stderr)
    for fragment in case["expect"]:
        assert fragment in message
    assert _snapshot(logs) == before
    assert proc.stdout == ""


@pytest.mark.parametrize("case_id", ["zero_step", "fmu_not_a_zip", "target_faster"])
def test_debug_shows_the_traceback(case_id, case_dir, request, cli):
    argv, _ = prepare(BY_ID[case_id], case_dir, request)
    code, _, err = cli(["--debug", *argv])
    assert code == 2
    assert "Traceback (most recent call last)" in err
    assert "InputError" in err
    assert err.count("cosim: error:") == 1


def test_debug_through_a_real_process(case_dir, request, cosim_process):
    argv, _ = prepare(BY_ID["unknown_section"], case_dir, request)
    proc = cosim_process(["--debug", *argv], cwd=case_dir)
    assert proc.returncode == 2
    assert "Traceback (most recent call last)" in proc.stderr
    assert "did you mean 'simulation'" in proc.stderr


def test_usage_errors_exit_2_without_traceback(case_dir, cli):
    for argv in (["run"], ["run", "a.yaml", "--realtime", "fast"], ["no-such-command"], []):
        code, _, err = cli(argv)
        assert code == 2, argv
        assert "Traceback" not in err


def test_repo_logs_folder_is_untouched(case_dir, request, cli):
    """Bad inputs run from the repository's own folder leave its logs/ as it was."""
    repo_logs = pathlib.Path(__file__).resolve().parents[2] / "logs"
    before = _snapshot(repo_logs) if repo_logs.exists() else None
    argv, _ = prepare(BY_ID["zero_duration"], case_dir, request)
    os.chdir(repo_logs.parent)
    code, _, _ = cli([a for a in argv if a != "--log-dir"][:2])  # the default log folder
    assert code == 2
    assert (_snapshot(repo_logs) if repo_logs.exists() else None) == before
