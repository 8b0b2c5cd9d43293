"""``cosim sweep --resume`` continues only the sweep that wrote the table.

The table's fingerprint (a SHA-256 of every case's scenario, overrides and labels) is
kept beside it (``<table>.sweep.json``) and, in a Parquet table, in its metadata; a
resume whose scenario or axes changed is refused (it appended rows of the new sweep to
the old table), and so is a table that is not one (a garbage file was an internal
UnicodeDecodeError).
"""

from __future__ import annotations

import csv
import pathlib

import pytest

from cosim.errors import InputError
from cosim.studies.keys import Case

SCENARIO = """\
name: resume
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


def _rows(table: pathlib.Path) -> list[dict]:
    with open(table, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def swept(tmp_path_factory):
    """A finished two-case sweep: (folder, scenario, table), run once for the module."""
    from cosim.cli import main

    folder = tmp_path_factory.mktemp("resume")
    scn = folder / "s.yaml"
    scn.write_text(SCENARIO)
    table = folder / "table.csv"
    argv = ["sweep", scn, "--vary", "tau=0.5,1", "--out", table, "--no-plots", "--no-progress"]
    assert main([str(a) for a in ["--debug", *argv]] + ["--workers", "1"]) == 0
    return folder, scn, table


def test_resume_of_the_same_sweep_runs_nothing_again(swept, cli):
    _, scn, table = swept
    before = _rows(table)
    code, out, err = cli(
        ["sweep", scn, "--vary", "tau=0.5,1", "--out", table, "--resume", "--no-plots"]
    )
    assert code == 0, err
    assert "2 already in the table" in out
    assert _rows(table) == before


@pytest.mark.parametrize(
    ("change", "vary"),
    [
        ("scenario", "tau=0.5,1"),  # the target moved
        ("axes", "tau=0.5,2"),  # another value
        ("key", "tau_phi=0.5,1"),  # another key, same label values
    ],
)
def test_resume_of_a_changed_sweep_is_refused(change, vary, swept, cli, clean_error, tmp_path):
    _, scn, table = swept
    if change == "scenario":
        scn = tmp_path / "s.yaml"
        scn.write_text(SCENARIO.replace("[3000, 0, 1000]", "[3500, 0, 1000]"))
    before = table.read_bytes()
    code, _, err = cli(["sweep", scn, "--vary", vary, "--out", table, "--resume", "--no-plots"])
    message = clean_error(code, err)
    assert str(table) in message and "cannot resume" in message
    assert "written by another sweep" in message
    assert table.read_bytes() == before  # not a row appended


def test_resume_of_a_garbage_table_is_refused(tmp_path, cli, clean_error):
    scn = tmp_path / "s.yaml"
    scn.write_text(SCENARIO)
    for name, data in (("bin.csv", bytes(range(256)) * 4), ("text.csv", b"just,some\n1,2\n")):
        table = tmp_path / name
        table.write_bytes(data)
        code, _, err = cli(["sweep", scn, "--vary", "tau=0.5,1", "--out", table, "--resume"])
        message = clean_error(code, err)
        assert str(table) in message and "cannot resume" in message
        assert table.read_bytes() == data


def test_garbage_tables_are_input_errors_when_read(tmp_path):
    from cosim.studies.table import read_table_rows

    bad = tmp_path / "bad.csv"
    bad.write_bytes(b"case,status\n\xff\xfe\x00")
    with pytest.raises(InputError, match="not UTF-8"):
        read_table_rows(bad)
    bad.write_text("a,b\n1,2\n")
    with pytest.raises(InputError, match="not a sweep table"):
        read_table_rows(bad)


def test_parquet_tables_carry_the_fingerprint(tmp_path):
    pytest.importorskip("pyarrow")
    from cosim.studies.table import (
        TableWriter,
        fingerprint_path,
        read_fingerprint,
        sweep_fingerprint,
        table_columns,
    )

    cols = table_columns(["tau"], ["ahead"])
    cases = [Case(index=i, labels={"tau": v}, scenario={"a": 1}) for i, v in enumerate((1, 2))]
    fp = sweep_fingerprint(cases, cols)
    out = tmp_path / "t.parquet"
    w = TableWriter(out, cols, fingerprint=fp)
    w.write([{"case": 0, "status": "ok", "tau": 1, "log": "", "error": ""}])
    w.close()
    fingerprint_path(out).unlink()  # the metadata alone still tells
    assert read_fingerprint(out) == fp
    other = sweep_fingerprint(cases[:1], cols)
    with pytest.raises(InputError, match="written by another sweep"):
        TableWriter(out, cols, resume=True, fingerprint=other)
    assert sweep_fingerprint(list(reversed(cases)), cols) != fp
