"""`cosim analyze`: the summary recomputed from a log, the figures, the command line."""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import math
import pathlib
import sys

import numpy as np
import pytest

from cosim.analysis import analyze_log, result_dict, write_figures
from cosim.cli import main as cli_main
from cosim.errors import InputError
from cosim.log.reader import read_log

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def _load_helpers():
    """test_logread.py's synthetic log writer (tests are not a package here)."""
    spec = importlib.util.spec_from_file_location(
        "_logread_helpers", HERE / "log" / "test_logread.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


write_log = _load_helpers().write_log


@pytest.fixture(scope="module")
def pairwise(tmp_path_factory):
    """A finished synthetic pairwise log, offset so the straight line misses target 1."""
    path = tmp_path_factory.mktemp("logs") / "pairwise-synthetic.mcap"
    scn, result = write_log(path, "pairwise.yaml", duration_s=120.0, offset=(2500.0, 0.0, 0.0))
    return path, scn, result


def assert_same_outcome(got, want, rtol=1e-9):
    assert got.scenario == want.scenario
    assert len(got.targets) == len(want.targets)
    for g, w in zip(got.targets, want.targets, strict=True):
        assert g.name == w.name
        assert g.min_miss_distance_m == pytest.approx(w.min_miss_distance_m, rel=rtol)
        assert g.time_of_min_miss_s == pytest.approx(w.time_of_min_miss_s, rel=rtol)
        assert g.intruded == w.intruded
        assert g.max_intrusion_m == pytest.approx(w.max_intrusion_m, rel=rtol, abs=1e-9)
        if w.predicted_conflict_s is None:
            assert g.predicted_conflict_s is None
        else:
            assert g.predicted_conflict_s == pytest.approx(w.predicted_conflict_s, rel=rtol)
    assert got.path_deviation_m == pytest.approx(want.path_deviation_m, rel=rtol, abs=1e-6)
    assert got.peak_bank_deg == pytest.approx(want.peak_bank_deg, rel=rtol)
    assert got.steps == want.steps
    assert got.sim_time_s == pytest.approx(want.sim_time_s, rel=rtol)


# --------------------------------------------------------------------------- summary


def test_summary_from_log_equals_the_runs_own(pairwise):
    path, _, result = pairwise
    runlog, got = analyze_log(path)
    assert_same_outcome(got, result)
    assert got.status == "complete"
    assert got.wall_time_s == result.wall_time_s  # the run's own measurement, from the log
    assert got.log == str(path)
    # The offset line passes target 1 outside: a positive minimum, before the end.
    tr = got.targets[0]
    assert not tr.intruded
    assert 0 < tr.min_miss_distance_m < 2000
    assert 0 < tr.time_of_min_miss_s < 120
    assert runlog.steps == 12001


def test_summary_of_two_targets(tmp_path):
    path = tmp_path / "two.mcap"
    _, result = write_log(path, "two_targets.yaml", duration_s=130.0)
    _, got = analyze_log(path)
    assert_same_outcome(got, result)
    assert [t.intruded for t in got.targets] == [True, True]  # a straight line hits both
    assert got.targets[1].predicted_conflict_s == pytest.approx(104.0, abs=0.1)


def test_json_has_the_run_keys_plus_truncated(pairwise):
    path, _, result = pairwise
    runlog, got = analyze_log(path)
    d = result_dict(runlog, got)
    want = result.to_dict()
    assert set(want) <= set(d)
    assert d["truncated"] is False
    assert d["status"] == "complete"
    assert d["steps"] == want["steps"]
    assert [t["name"] for t in d["targets"]] == ["target1"]
    assert set(want["targets"][0]) == set(d["targets"][0])
    json.dumps(d, allow_nan=False)


def test_missing_scenario_attachment(tmp_path):
    from mcap.writer import Writer

    from cosim.log.layouts import CONTROL, OWN, TIMING

    path = tmp_path / "bare.mcap"
    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start()
        for topic, layout in (("/ownship/state", OWN), ("/control", CONTROL), ("/timing", TIMING)):
            sid = w.register_schema(layout.name, "ros2msg", layout.schema)
            cid = w.register_channel(topic, "cdr", sid)
            w.add_message(cid, 0, layout.empty(1).tobytes(), 0)
        w.finish()
    with pytest.raises(InputError, match=r"bare\.mcap: the log has no scenario\.yaml attachment"):
        analyze_log(path)


# --------------------------------------------------------------------------- figures


def test_figures_are_written_without_pyplot_state(pairwise, tmp_path):
    from matplotlib.image import imread

    pyplot = sys.modules.get("matplotlib.pyplot")
    before = pyplot.get_fignums() if pyplot else None
    runlog = read_log(pairwise[0])
    paths = write_figures(runlog, tmp_path / "figs")
    names = [p.name for p in paths]
    assert names == ["trace.png", "miss_distance.png", "bank_pitch.png", "timing.png", "daa.png"]
    for p in paths:
        assert p.parent == tmp_path / "figs"
        img = imread(p)
        assert img.shape[0] > 400 and img.shape[1] > 700, p.name
        assert img[..., :3].std() > 0.05, f"{p.name} looks blank"
    if pyplot is None:
        assert "matplotlib.pyplot" not in sys.modules
    else:
        assert pyplot.get_fignums() == before


# --------------------------------------------------------------------------- CLI


def test_cli_prints_summary_writes_figures_and_json(pairwise, tmp_path, capsys):
    path = pairwise[0]
    out = tmp_path / "out"
    js = tmp_path / "summary.json"
    rc = cli_main(["analyze", str(path), "--out", str(out), "--json", str(js)])
    captured = capsys.readouterr()
    assert rc == 0
    assert "pairwise: complete" in captured.out
    assert "target1" in captured.out and "min miss" in captured.out
    assert captured.err == ""
    assert sorted(p.name for p in out.iterdir()) == [
        "bank_pitch.png",
        "daa.png",
        "miss_distance.png",
        "timing.png",
        "trace.png",
    ]
    d = json.loads(js.read_text())
    for key in ("targets", "wall_time_s", "steps", "log", "truncated", "status"):
        assert key in d
    t0 = d["targets"][0]
    for key in ("name", "predicted_conflict_s", "min_miss_distance_m", "time_of_min_miss_s"):
        assert key in t0
    assert t0["intruded"] is False
    assert d["log"] == str(path)


def test_cli_default_out_dir_is_next_to_the_log(tmp_path, capsys):
    path = tmp_path / "short.mcap"
    write_log(path, duration_s=2.0)
    assert cli_main(["analyze", str(path)]) == 0
    assert (tmp_path / "short" / "trace.png").is_file()
    capsys.readouterr()


def test_cli_truncated_log(pairwise, tmp_path, capsys):
    data = pairwise[0].read_bytes()
    cut = tmp_path / "killed.mcap"
    cut.write_bytes(data[: int(0.6 * len(data))])
    js = tmp_path / "k.json"
    rc = cli_main(["analyze", str(cut), "--json", str(js), "--no-figures"])
    captured = capsys.readouterr()
    assert rc == 0
    assert "truncated" in captured.err and str(cut) in captured.err
    assert "pairwise: truncated" in captured.out
    d = json.loads(js.read_text())
    assert d["truncated"] is True
    assert d["status"] == "truncated"
    assert "footer" in d["note"]
    assert 0 < d["steps"] < 12000
    assert not (tmp_path / "killed").exists()  # --no-figures


@pytest.mark.parametrize("status", ["interrupted", "failed"])
def test_cli_reports_interrupted_and_failed_runs(tmp_path, capsys, status):
    path = tmp_path / "run.mcap"
    write_log(path, duration_s=2.0, status=status)
    js = tmp_path / "s.json"
    assert cli_main(["analyze", str(path), "--json", str(js), "--no-figures"]) == 0
    captured = capsys.readouterr()
    assert f"was {status}" in captured.err
    assert f"pairwise: {status}" in captured.out
    d = json.loads(js.read_text())
    assert (d["status"], d["truncated"]) == (status, False)
    assert d["error"] == ("stopped by test" if status == "failed" else None)


@pytest.mark.parametrize(
    ("make", "match"),
    [
        (lambda p: None, "log file not found"),
        (lambda p: p.write_text("ownship: {}\n"), "not an MCAP file"),
        (lambda p: p.write_bytes(b""), "not an MCAP file"),
    ],
)
def test_cli_bad_input_is_one_line_exit_2(tmp_path, capsys, make, match):
    path = tmp_path / "in.mcap"
    make(path)
    rc = cli_main(["analyze", str(path)])
    captured = capsys.readouterr()
    assert rc == 2
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("cosim: error: ")
    assert str(path) in lines[0] and match in lines[0]
    assert "Traceback" not in captured.err
    assert captured.out == ""


def test_cli_help_lists_analyze(capsys):
    with pytest.raises(SystemExit) as info:
        cli_main(["analyze", "--help"])
    assert info.value.code == 0
    out = capsys.readouterr().out
    assert "--json" in out and "--out" in out


# --------------------------------------------------------------------------- a real run


@pytest.fixture(scope="module")
def real_run(tmp_path_factory):
    from cosim.run import run_scenario
    from cosim.scenario import parse_scenario
    from cosim.slaves.python_plant import python_plant

    src = ROOT / "scenarios" / "pairwise.yaml"
    # 110 s covers the encounter (closest approach near 100 s) at two thirds the cost.
    scn = parse_scenario(
        src.read_text(), origin=str(src), path=src, overrides={"simulation.duration_s": 110.0}
    )
    log_dir = tmp_path_factory.mktemp("real")
    result = run_scenario(scn, plant=python_plant(scn), log_dir=log_dir)
    assert result.log is not None
    return scn, result, pathlib.Path(result.log)


def test_real_run_summary_recomputed_from_its_log(real_run):
    scn, result, path = real_run
    runlog, got = analyze_log(path)
    assert not runlog.truncated
    assert got.status == result.status == "complete"
    assert_same_outcome(got, result)
    # No intrusion, checked independently of guidance.miss_distance: every logged own
    # position lies outside target 1's ellipsoid around its logged position.
    s = scn.targets[0].semi_axes
    rel = runlog.own_pos - runlog.target_pos[:, 0, :]
    radius = np.sqrt(np.sum((rel / s) ** 2, axis=1))
    assert radius.min() > 1.0
    assert not got.targets[0].intruded
    assert got.targets[0].min_miss_distance_m > 0
    # The logged miss distance column is the one the summary's minimum comes from.
    logged = runlog.targets["target1"]["miss_distance_m"]
    k = int(np.argmin(logged))
    assert logged[k] == pytest.approx(got.targets[0].min_miss_distance_m, rel=1e-9)
    assert runlog.t[k] == got.targets[0].time_of_min_miss_s


def test_real_run_cut_at_60_percent(real_run, tmp_path):
    from cosim.summary import outcome_from_arrays

    _, _, path = real_run
    full = read_log(path)
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: int(0.6 * len(data))])
    runlog, got = analyze_log(cut)
    assert runlog.truncated
    assert got.status == "truncated"
    k = runlog.steps
    assert 0.3 * full.steps < k < full.steps
    np.testing.assert_array_equal(runlog.own_pos, full.own_pos[:k])
    np.testing.assert_array_equal(runlog.control["phi_com"], full.control["phi_com"][:k])
    # The summary of the prefix is the summary of the first k steps of the complete log.
    _, whole = analyze_log(path)
    axes = np.array([t.semi_axes for t in real_run[0].targets])
    predicted = np.array(
        [
            np.nan if t.predicted_conflict_s is None else t.predicted_conflict_s
            for t in whole.targets
        ]
    )
    want = outcome_from_arrays(
        full.target_names, full.t[:k], full.own_pos[:k], full.target_pos[:k], axes, predicted
    )
    # the outcome of the complete steps; the verdict is the whole run's (known from t0)
    verdict = ("resolvable", "unresolvable_reason", "known_from_s")
    # (and the DO-365 figures, which outcome_from_arrays leaves out: tests/daa)
    daa_fields = ("lowc", "lowc_time_s", "nmac", "first_preventive_s", "first_corrective_s")
    daa_fields += ("first_warning_s", "time_preventive_s", "time_corrective_s", "time_warning_s")
    assert [
        dataclasses.replace(g, **{f: getattr(w, f) for f in verdict + daa_fields})
        for g, w in zip(got.targets, want, strict=True)
    ] == list(want)
    assert [(g.resolvable, g.known_from_s) for g in got.targets] == [
        (w.resolvable, w.known_from_s) for w in whole.targets
    ]
    assert math.isclose(got.sim_time_s, float(full.t[k - 1] - full.t[0]))
