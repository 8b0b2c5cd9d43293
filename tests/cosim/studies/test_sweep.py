"""cosim sweep: key checks, the grid, the table file, and runs on a real Dask LocalCluster."""

from __future__ import annotations

import csv
import pathlib

import pytest
import yaml

from cosim.errors import InputError
from cosim.studies.keys import Case, check_key, load_sweep, parse_assignment
from cosim.studies.runner import WorkerOptions, run_case, run_cases, run_sweep
from cosim.studies.table import TableWriter, read_table, table_columns

ROOT = pathlib.Path(__file__).resolve().parents[3]
LATE = ROOT / "scenarios" / "late_detection.yaml"


@pytest.fixture(scope="module")
def cluster():
    """A real LocalCluster: 2 single-threaded worker processes, shared by this module."""
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address="127.0.0.1:0"
    ) as c:
        yield c


# --------------------------------------------------------------------------- keys, grid


def test_parse_assignment_reads_yaml_scalars():
    assert parse_assignment("tau=0.2,0.5,1") == ("tau", [0.2, 0.5, 1])
    assert parse_assignment("guidance.mode=exact,paper") == ("guidance.mode", ["exact", "paper"])
    assert parse_assignment("guidance.margin=auto,1.1") == ("guidance.margin", ["auto", 1.1])
    for bad in ("tau", "tau=", "=1,2", "tau=1,,2"):
        with pytest.raises(InputError, match="--vary"):
            parse_assignment(bad)


def test_check_key_names_the_problem():
    base = yaml.safe_load(LATE.read_text())
    check_key("ownship.tau_phi_s", base)
    check_key("targets[0].appear_s", base)
    check_key("datalink.latency_s", base)
    with pytest.raises(InputError, match="did you mean 'tau_phi_s'"):
        check_key("ownship.tau_phi", base)
    with pytest.raises(InputError, match=r"1 item\(s\) in 'targets', so \[1\] does not exist"):
        check_key("targets[1].appear_s", base)
    with pytest.raises(InputError, match="whole section"):
        check_key("ownship", base)
    with pytest.raises(InputError, match="is not a list"):
        check_key("ownship[0].tau_phi_s", base)
    with pytest.raises(InputError, match="unknown scenario key 'tua'"):
        check_key("tua", base)


def test_load_sweep_grid_and_aliases():
    sw = load_sweep(LATE, vary=["tau=0.2,1.0", "step=0.01,0.02", "latency=0,0.5"])
    assert sw.n_cases == 8
    cases = sw.cases()
    assert [c.index for c in cases] == list(range(8))
    # row-major: the last axis varies fastest
    assert cases[1].labels == {"tau": 0.2, "step": 0.01, "latency": 0.5}
    assert cases[1].overrides == {
        "ownship.tau_phi_s": 0.2,
        "ownship.tau_theta_s": 0.2,
        "simulation.step_s": 0.01,
        "datalink.latency_s": 0.5,
    }
    assert cases[7].labels == {"tau": 1.0, "step": 0.02, "latency": 0.5}


def test_load_sweep_file(tmp_path):
    (tmp_path / "s").mkdir()
    sweep_file = tmp_path / "s" / "study.yaml"
    sweep_file.write_text(
        yaml.safe_dump(
            {
                "name": "study",
                "scenario": str(pathlib.Path("..") / "late.yaml"),
                "vary": {
                    "tau_phi": [0.2, 0.5],
                    "targets[0].appear_s": {"start": 80, "stop": 90, "num": 3},
                },
                "set": {"guidance.margin": 1.1, "simulation.duration_s": 110},
            },
            sort_keys=False,
        )
    )
    (tmp_path / "late.yaml").write_text(LATE.read_text())
    sw = load_sweep(sweep_file, vary=["guidance_rate=5,10"])
    assert sw.name == "study"
    assert [a.name for a in sw.axes] == ["tau_phi", "targets[0].appear_s", "guidance_rate"]
    assert sw.axes[1].values == (80.0, 85.0, 90.0)
    assert sw.n_cases == 12
    assert sw.fixed == {"guidance.margin": 1.1, "simulation.duration_s": 110}
    with pytest.raises(InputError, match="also varied"):
        load_sweep(sweep_file, sets=["tau_phi=0.3"])


def test_load_sweep_errors(tmp_path):
    with pytest.raises(InputError, match="nothing to vary"):
        load_sweep(LATE)
    with pytest.raises(InputError, match="lists a value twice"):
        load_sweep(LATE, vary=["tau=0.5,0.5"])
    with pytest.raises(InputError, match="did you mean"):
        load_sweep(LATE, vary=["ownship.tau_phi=1,2"])
    with pytest.raises(InputError, match="give one value"):
        load_sweep(LATE, vary=["tau=1,2"], sets=["step=0.01,0.02"])
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenario: missing.yaml\nvary: {tau: [1]}\n")
    with pytest.raises(InputError, match="not found"):
        load_sweep(bad)


def test_invalid_case_is_a_row_not_a_crash():
    base = yaml.safe_load(LATE.read_text())
    # 1 / guidance.rate_hz = 0.1 s is not a whole number of 0.03 s steps
    case = Case(0, {"step": 0.03}, base, {"simulation.step_s": 0.03})
    row = run_case(case, WorkerOptions())
    assert row["status"] == "invalid"
    assert "whole number of steps" in row["error"]
    assert row["step"] == 0.03


# --------------------------------------------------------------------------- table file


def test_table_writer_sorts_and_resumes(tmp_path):
    cols = table_columns(["tau"], ["target1"])
    assert cols[:3] == ["case", "status", "tau"]
    assert "target1.min_miss_m" in cols and cols[-2:] == ["log", "error"]
    out = tmp_path / "t.csv"
    w = TableWriter(out, cols)
    w.write([{"case": 2, "status": "ok", "tau": 1.0}, {"case": 0, "status": "ok", "tau": 0.2}])
    w.close()
    assert [r["case"] for r in read_table(out)] == [0, 2]
    with pytest.raises(InputError, match="--resume"):
        TableWriter(out, cols)
    # a killed writer may leave a cut last line: resuming drops it and reruns that case
    with open(out, "a", encoding="utf-8") as f:
        f.write("3,ok,0.5")
    w = TableWriter(out, cols, resume=True)
    assert w.done == {0, 2}
    w.write([{"case": 3, "status": "ok", "tau": 0.5}])
    w.close()
    with open(out, encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert [r["case"] for r in rows] == ["0", "2", "3"]
    with pytest.raises(InputError, match="columns differ"):
        TableWriter(out, table_columns(["step"], ["target1"]), resume=True)


def test_parquet_table(tmp_path):
    cols = table_columns(["tau"], ["target1"])
    w = TableWriter(tmp_path / "t.parquet", cols)
    w.write([{"case": 0, "status": "ok", "tau": 0.2, "min_miss_m": 1.5}])
    w.close()
    (row,) = read_table(tmp_path / "t.parquet")
    assert row["tau"] == 0.2 and row["min_miss_m"] == 1.5
    assert not (tmp_path / "t.parquet.partial.csv").exists()
    # a finished Parquet table can be resumed too
    w = TableWriter(tmp_path / "t.parquet", cols, resume=True)
    assert w.done == {0}
    w.write([{"case": 1, "status": "ok", "tau": 0.5, "min_miss_m": -2.0}])
    w.close()
    rows = read_table(tmp_path / "t.parquet")
    assert [(r["case"], r["tau"], r["min_miss_m"]) for r in rows] == [(0, 0.2, 1.5), (1, 0.5, -2.0)]


def test_parquet_rows_read_as_their_text_decodes(tmp_path):
    """A Parquet table's typed columns are read as they are; every value is what
    decoding its text gives (the CSV reading), blanks and text columns included."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    from cosim.studies.table import decode_cell, read_table_rows

    path = tmp_path / "t.parquet"
    cols = {
        "case": pa.array([0, 1, 2, 3], pa.int64()),
        "status": pa.array(["ok", "ok", "failed", "ok"]),
        "flag": pa.array([True, None, False, True]),
        "x_m": pa.array([0.1, -0.0, None, float("inf")]),
        "n": pa.array([None, 2, 3, -4], pa.int32()),
        "text": pa.array(["1.5", "True", "", None]),  # numbers and booleans as text
    }
    pq.write_table(pa.table(cols), path)
    rows = read_table(path)
    header, text = read_table_rows(path)
    expected = [{k: decode_cell(v) for k, v in r.items()} for r in text]
    assert [list(r) for r in rows] == [header] * 4
    assert repr(rows) == repr(expected)
    assert [type(r["x_m"]) for r in rows] == [type(r["x_m"]) for r in expected]
    assert rows[0]["text"] == 1.5 and rows[1]["text"] is True and rows[2]["text"] is None


def test_parquet_without_pyarrow_is_an_input_error(tmp_path, monkeypatch):
    import builtins

    real = builtins.__import__

    def fake(name, *a, **k):
        if name == "pyarrow" or name.startswith("pyarrow."):
            raise ImportError(name)
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", fake)
    with pytest.raises(InputError, match="pyarrow"):
        TableWriter(tmp_path / "t.parquet", ["case", "status"])


# --------------------------------------------------------------------------- on Dask


def test_sweep_on_local_cluster_tau_costs_clearance(cluster, tmp_path):
    """Acceptance: a 2x2 sweep on a real LocalCluster; one correct row per case; with the
    margin fixed, the larger tau leaves the smaller minimum clearance at every step."""
    sw = load_sweep(
        LATE,
        vary=["tau=0.5,2.0", "step=0.01,0.02"],
        sets=["targets[0].appear_s=93", "guidance.margin=1.05", "simulation.duration_s=110"],
    )
    out = tmp_path / "late.csv"
    run = run_sweep(sw, out, scheduler=cluster.scheduler_address, progress=False)
    assert not run.interrupted and run.n_workers == 2
    rows = read_table(out)
    assert [r["case"] for r in rows] == [0, 1, 2, 3]
    expected = [(0.5, 0.01), (0.5, 0.02), (2.0, 0.01), (2.0, 0.02)]
    assert [(r["tau"], r["step"]) for r in rows] == expected
    for r in rows:
        assert r["status"] == "ok", r["error"]
        assert r["steps"] == round(110 / r["step"])
        assert r["margin"] == 1.05
        assert r["min_miss_m"] == r["target1.min_miss_m"]
        assert r["max_intrusion_m"] == max(0.0, -r["min_miss_m"])
        assert r["intruded"] is (r["min_miss_m"] < 0)
        assert 90 < r["target1.t_min_miss_s"] < 110
        assert r["path_deviation_m"] > 0 and 0 < r["peak_bank_deg"] <= 60.0 + 1e-6
        assert r["wall_time_s"] > 0
    by = {(r["tau"], r["step"]): r["min_miss_m"] for r in rows}
    for step in (0.01, 0.02):
        assert by[(2.0, step)] < by[(0.5, step)] - 5.0, by


def test_interrupted_sweep_keeps_finished_rows_and_resumes(cluster, tmp_path):
    sw = load_sweep(
        LATE,
        vary=["tau=0.3,0.6,0.9,1.2"],
        sets=["simulation.duration_s=20", "step=0.02", "targets[0].appear_s=0"],
    )
    out = tmp_path / "cut.csv"
    seen = []

    def stop_after_first(rows):
        seen.extend(rows)
        raise KeyboardInterrupt

    run = run_sweep(
        sw,
        out,
        scheduler=cluster.scheduler_address,
        batch=1,
        progress=False,
        on_rows=stop_after_first,
    )
    assert run.interrupted
    kept = read_table(out)
    assert len(kept) == len(seen) == 1 and kept[0]["status"] == "ok"
    run2 = run_sweep(sw, out, scheduler=cluster.scheduler_address, resume=True, progress=False)
    assert run2.skipped == 1 and len(run2.rows) == 3 and not run2.interrupted
    rows = read_table(out)
    assert [r["case"] for r in rows] == [0, 1, 2, 3]
    assert [r["tau"] for r in rows] == [0.3, 0.6, 0.9, 1.2]


def test_per_case_mcap_and_failed_case(cluster, tmp_path):
    base = yaml.safe_load(LATE.read_text())
    over = {"simulation.duration_s": 2, "simulation.step_s": 0.02}
    cases = [
        Case(0, {"tau": 0.5}, base, {**over, "ownship.tau_phi_s": 0.5}),
        Case(1, {"tau": 0.5}, base, {**over, "plant.fmu": "no-such.fmu"}),
    ]
    run = run_cases(
        cases,
        tmp_path / "m.csv",
        target_names=["target1"],
        mcap_dir=tmp_path / "logs",
        scheduler=cluster.scheduler_address,
        progress=False,
    )
    ok, bad = run.rows
    assert ok["status"] == "ok" and pathlib.Path(ok["log"]).is_file()
    assert "case00000" in ok["log"]
    assert bad["status"] == "invalid" and "not found" in bad["error"]


def test_cli_sweep_local_cluster_and_plots(tmp_path, capsys):
    from cosim.cli import main

    out = tmp_path / "cli.csv"
    code = main(
        [
            "sweep",
            str(LATE),
            "--vary",
            "tau=0.5,1.0",
            "--vary",
            "latency=0,0.5",
            "--set",
            "simulation.duration_s=20",
            "--set",
            "step=0.02",
            "--out",
            str(out),
            "--workers",
            "2",
            "--no-progress",
        ]
    )
    cap = capsys.readouterr()
    text = cap.out
    assert code == 0, text + cap.err
    assert "done: 4/4 cases (4 ok) " in text and "on 2 worker(s)" in text
    assert len(read_table(out)) == 4
    plots = sorted(p.name for p in (tmp_path / "cli").glob("*.png"))
    assert plots == [
        "late_detection-clearance-latency.png",
        "late_detection-clearance-tau.png",
        "late_detection-heatmap-tau-latency.png",
    ]


def test_cli_sweep_input_errors(capsys):
    from cosim.cli import main

    assert main(["sweep", str(LATE), "--vary", "tau_ph=1,2"]) == 2
    assert "did you mean 'tau_phi'" in capsys.readouterr().err
    assert main(["sweep", str(LATE), "--vary", "tau=1,2", "--out", "x.txt"]) == 2
    assert main(["sweep", str(LATE), "--vary", "tau=1", "--workers", "0"]) == 2


@pytest.mark.parametrize("tau", [0.2, 0.5, 2.0])
def test_sweep_gains_equal_a_design_at_the_case_speed(tau):
    """Sweeps design once per (tau, step) and schedule to each speed: the same gains."""
    import dataclasses
    import warnings

    from cosim.gains import study_gains as sweep_gains
    from cosim.scenario import parse_scenario
    from guidance.design import design_gains

    base = yaml.safe_load(LATE.read_text())
    for v in ([-40.0, -70.0, -10.0], [90.0, 20.0, 0.0]):
        over = {"ownship.velocity_mps": v, "ownship.tau_phi_s": tau, "ownship.tau_theta_s": tau}
        scn = parse_scenario(base, overrides={**over, "guidance.mode": "off"})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a slow actuator may miss the design spec
            got = dataclasses.asdict(sweep_gains(scn))
            want = dataclasses.asdict(design_gains(tau, tau, scn.step_s, scn.speed))
        for key, value in want.items():
            if isinstance(value, float):
                assert got[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
            else:
                assert got[key] == value, key


def test_cli_sweep_on_an_existing_scheduler(cluster, tmp_path, capsys):
    from cosim.cli import main

    out = tmp_path / "sched.csv"
    code = main(
        [
            "sweep",
            str(LATE),
            "--vary",
            "guidance_rate=5,10,7",
            "--set",
            "simulation.duration_s=10",
            "--out",
            str(out),
            "--scheduler",
            cluster.scheduler_address,
            "--no-progress",
            "--no-plots",
        ]
    )
    cap = capsys.readouterr()
    assert code == 0, cap.out + cap.err
    rows = read_table(out)
    # 1 / 7 Hz is not a whole number of 10 ms steps: an invalid row, the sweep goes on
    assert [r["status"] for r in rows] == ["ok", "ok", "invalid"]
    assert "whole number of steps" in rows[2]["error"]
    assert "on 2 worker(s)" in cap.out and "case 2 invalid" in cap.err
