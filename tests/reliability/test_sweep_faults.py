"""Sweeps under faults, in this process: a disk that fills while the table is written,
a table cut by a writer that died, and relative paths in a swept scenario.

(The cluster side, with separate Dask processes, is tests/reliability/test_cluster.py.)
"""

from __future__ import annotations

import csv
import errno
import os
import pathlib
import shutil

import pytest
import yaml

from cosim.errors import RunError
from cosim.studies.keys import Case
from cosim.studies.table import TableWriter, read_table_rows

COLUMNS = ["case", "status", "x", "min_miss_m", "log", "error"]


def _row(i: int) -> dict:
    return {"case": i, "status": "ok", "x": i * 0.5, "min_miss_m": 123.456789 + i, "error": ""}


def _lines(path: pathlib.Path) -> list[list[str]]:
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.reader(f))


@pytest.fixture
def disk_fills(monkeypatch):
    """``disk_fills(table, after)``: writes to ``table`` fail with ENOSPC once ``after``
    more bytes went in, the failing write storing the part that still fitted."""
    real_write = os.write

    def arm(table: pathlib.Path, after: int) -> None:
        budget = {"left": after}

        def write(fd, data):
            try:
                target = os.readlink(f"/proc/self/fd/{fd}")
            except OSError:
                target = ""
            if not target.endswith(table.name):
                return real_write(fd, data)
            if budget["left"] <= 0:
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
            n = min(len(data), budget["left"])
            budget["left"] -= n
            return real_write(fd, bytes(data[:n]))

        monkeypatch.setattr(os, "write", write)

    return arm


def test_a_full_disk_keeps_whole_rows_and_one_error(tmp_path, disk_fills):
    table = tmp_path / "t.csv"
    w = TableWriter(table, COLUMNS, fingerprint="f" * 64)
    w.write([_row(0), _row(1)])
    disk_fills(table, 10)  # the next write stops 10 bytes in
    with pytest.raises(RunError, match="no space left on device") as info:
        w.write([_row(2), _row(3)])
    assert "2 whole rows" in str(info.value) and str(table) in str(info.value)
    assert w.done == {0, 1}
    w.close()
    lines = _lines(table)
    assert lines[0] == COLUMNS and [x[0] for x in lines[1:]] == ["0", "1"]
    assert {len(x) for x in lines} == {len(COLUMNS)}
    assert table.read_bytes().endswith(b"\n")


def test_resume_of_a_cut_table_drops_the_cut_row(tmp_path):
    table = tmp_path / "t.csv"
    w = TableWriter(table, COLUMNS, fingerprint="f" * 64)
    w.write([_row(0), _row(1), _row(2)])
    w.close()
    data = table.read_bytes()
    table.write_bytes(data[: data.rindex(b"125.45") + 4])  # row 2 cut mid-number
    w = TableWriter(table, COLUMNS, resume=True, fingerprint="f" * 64)
    assert w.done == {0, 1}
    w.write([_row(2)])
    w.close()
    _, rows = read_table_rows(table)
    assert [r["case"] for r in rows] == ["0", "1", "2"]
    assert rows[2]["min_miss_m"] == str(_row(2)["min_miss_m"])


def test_resume_and_close_on_a_full_disk_leave_the_table_and_no_temporary_file(
    tmp_path, monkeypatch
):
    table = tmp_path / "t.csv"
    w = TableWriter(table, COLUMNS, fingerprint="f" * 64)
    w.write([_row(2), _row(0), _row(1)])
    before = table.read_bytes()
    real_fdopen = os.fdopen

    class FullFile:
        def __init__(self, f):
            self.f = f

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

        def write(self, text):
            self.f.write(text[: len(text) // 2])
            self.f.flush()
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    monkeypatch.setattr(os, "fdopen", lambda fd, *a, **k: FullFile(real_fdopen(fd, *a, **k)))
    w.close()  # the sort cannot be written: the table stays as it came, valid
    assert w.note is not None and "order the rows came" in w.note
    assert table.read_bytes() == before
    with pytest.raises(RunError, match="no space left on device"):
        TableWriter(table, COLUMNS, resume=True, fingerprint="f" * 64)
    assert table.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["t.csv", "t.csv.sweep.json"]
    monkeypatch.undo()
    w = TableWriter(table, COLUMNS, resume=True, fingerprint="f" * 64)
    assert w.done == {0, 1, 2}
    w.close()
    assert [r["case"] for r in read_table_rows(table)[1]] == ["0", "1", "2"]


def test_an_unwritable_header_leaves_no_table(tmp_path, disk_fills):
    table = tmp_path / "t.csv"
    disk_fills(table, 0)
    with pytest.raises(RunError, match="no space left on device"):
        TableWriter(table, COLUMNS, fingerprint="f" * 64)
    assert list(tmp_path.iterdir()) == []


# --------------------------------------------------------------------------- paths

SCENARIO = {
    "name": "mapped",
    "ownship": {"position_m": [0, 0, 1000], "velocity_mps": [60, 0, 0]},
    "targets": [
        {
            "name": "ahead",
            "position_m": [3000, 0, 1000],
            "velocity_mps": [-20, 0, 0],
            "semi_axes_m": [300, 300, 150],
        }
    ],
    "plant": {"fmu": "fmus/plant.fmu", "map": "fmus/plant.map.yaml"},
    "simulation": {"step_s": 0.05, "duration_s": 2},
    "log": {"mcap": False},
}


def test_sweep_resolves_plant_paths_against_the_scenario_folder(
    tmp_path, monkeypatch, cli, identity_map
):
    """``cosim run`` finds plant.fmu and plant.map beside the scenario; so must a sweep
    run from another folder (every case was ``invalid: port map file not found``)."""
    from plant.build import build_fmu

    folder = tmp_path / "study"
    (folder / "fmus").mkdir(parents=True)
    shutil.copy(build_fmu(fmi_version=2), folder / "fmus" / "plant.fmu")
    (folder / "fmus" / "plant.map.yaml").write_text(yaml.safe_dump(identity_map()))
    scn = folder / "mapped.yaml"
    scn.write_text(yaml.safe_dump(SCENARIO))
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    monkeypatch.chdir(elsewhere)
    out = tmp_path / "table.csv"
    argv = ["sweep", scn, "--vary", "tau=0.5,1", "--out", out, "--workers", "1"]
    code, _, err = cli([*argv, "--no-plots", "--no-progress"])
    assert code == 0, err
    rows = read_table_rows(out)[1]
    assert [r["status"] for r in rows] == ["ok", "ok"], [r["error"] for r in rows]


def test_cases_carry_the_scenario_file(tmp_path):
    from cosim.studies.keys import load_sweep

    scn = tmp_path / "s.yaml"
    scn.write_text(yaml.safe_dump(SCENARIO))
    sweep = load_sweep(os.path.relpath(scn), vary=["tau=0.5,1"])
    cases = sweep.cases()
    assert all(isinstance(c, Case) and c.path == str(scn.resolve()) for c in cases)
