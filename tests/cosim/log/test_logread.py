"""Reading run logs back: complete, interrupted, killed, cut short, and not logs at all.

The logs are written by driving ``McapObserver`` and the summary observer (through a
``TraceRecorder``, as the master does) directly with a synthetic straight-line trajectory,
so these tests need neither the FMU nor guidance's resolution; ``write_log`` is reused by
test_analyze.py.
"""

from __future__ import annotations

import io
import json
import pathlib
import shutil
import types

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.log.reader import read_log
from cosim.observers import PHASES, TRACE_ROWS, RunContext, StepRecord, TraceRecorder
from cosim.scenario import load_scenario, parse_scenario, predicted_entries

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"


def own_state(scn, t: float, offset=(0.0, 0.0, 0.0)) -> np.ndarray:
    """Own state at ``t`` on a straight line, with a gently oscillating bank angle."""
    v = scn.velocity
    p = scn.position + np.asarray(offset, float) + v * (t - scn.start_s)
    psi = np.arctan2(v[1], v[0])
    theta = np.arcsin(v[2] / np.linalg.norm(v))
    return np.r_[p, v, psi, theta, 0.1 * np.sin(t), np.hypot(v[0], v[1])]


def write_log(
    path: pathlib.Path,
    scenario: str = "pairwise.yaml",
    *,
    duration_s: float | None = None,
    status: str | None = "complete",
    offset=(0.0, 0.0, 0.0),
    kill_copy: pathlib.Path | None = None,
):
    """Write a log of a synthetic run and return (Scenario, RunResult of the summary).

    The own UAV flies the scenario's straight line (shifted by ``offset``), targets fly
    at constant velocity. ``status=None`` never closes the writer; with ``kill_copy`` the
    file is copied just before the end, as a SIGKILL would leave it.
    """
    from cosim.log.writer import McapObserver
    from cosim.summary import SummaryObserver

    src = SCENARIOS / scenario
    if duration_s is None:
        scn = load_scenario(src)
    else:
        scn = parse_scenario(
            src.read_text(),
            origin=str(src),
            path=src,
            overrides={"simulation.duration_s": duration_s},
        )
    names = tuple(t.name for t in scn.targets)
    axes = np.array([t.semi_axes for t in scn.targets], float).reshape(-1, 3)
    ctx = RunContext(
        scenario=scn,
        gains=None,
        margin=1.05,
        target_names=names,
        semi_axes=axes,
        predicted_entry_s=predicted_entries(scn),
        provenance={},
    )
    summary = SummaryObserver()
    writer = McapObserver(path, summary=summary)
    recorder = TraceRecorder([summary, writer])
    observers = (recorder,)
    for obs in observers:
        obs.simulation_initialized(ctx)
    n_t = len(names)
    tp0 = np.array([t.position for t in scn.targets], float).reshape(-1, 3)
    tv = np.array([t.velocity for t in scn.targets], float).reshape(-1, 3)
    known = np.ones(n_t, bool)
    rec = StepRecord(
        k=0,
        t=scn.start_s,
        own=np.zeros(10),
        targets=np.zeros((n_t, 6)),
        known=known,
        reports=np.zeros((n_t, 6)),
    )
    n = scn.n_steps
    for k in range(n + 1):
        t = scn.time(k)
        rec.k, rec.t, rec.final = k, t, k == n
        rec.own = own_state(scn, t, offset)
        rec.targets = np.hstack([tp0 + tv * (t - scn.start_s), tv])
        rec.phi_com = 0.1 * np.sin(t + 0.2)
        rec.theta_com = float(rec.own[7])
        rec.direction = scn.velocity / scn.speed
        rec.decision = None
        if k and k % scn.guidance_every == 0 and not rec.final:
            odd = (k // scn.guidance_every) % 2 == 1
            rec.decision = types.SimpleNamespace(
                status="avoiding" if odd else "clear",
                conflicting=[0] if n_t and odd else [],
                t_entry_s=np.full(n_t, 95.5),
                reason="synthetic",
            )
        rec.timing_ns[:] = 1000 * (1 + np.arange(len(PHASES))) + k % 7
        for obs in observers:
            obs.step_complete(rec)
    if kill_copy is not None:
        shutil.copyfile(path, kill_copy)
    if status is not None:
        for obs in observers:
            obs.simulation_finished(status, "stopped by test" if status == "failed" else None)
    else:
        writer._file.flush()
    return scn, summary.result


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A finished two-target log (200 s, 20,001 steps) and its scenario and result."""
    path = tmp_path_factory.mktemp("logs") / "two.mcap"
    scn, result = write_log(path, "two_targets.yaml")
    return path, scn, result


@pytest.fixture(scope="module")
def full(finished):
    """The finished log, read."""
    return read_log(finished[0])


def expected_chunk_counts(path: pathlib.Path, cut: int) -> dict[str, int]:
    """Messages per topic in the chunks of ``path`` that lie wholly before byte ``cut``.

    Uses the mcap package's own summary (chunk indexes) of the complete file.
    """
    from mcap.reader import make_reader
    from mcap.records import Chunk, Message
    from mcap.stream_reader import StreamReader, breakup_chunk

    with open(path, "rb") as fh:
        summary = make_reader(fh).get_summary()
        assert summary is not None
        counts: dict[str, int] = {}
        for ci in summary.chunk_indexes:
            if ci.chunk_start_offset + ci.chunk_length > cut:
                continue
            fh.seek(ci.chunk_start_offset)
            raw = io.BytesIO(fh.read(ci.chunk_length))
            chunk = next(iter(StreamReader(raw, skip_magic=True, emit_chunks=True).records))
            assert isinstance(chunk, Chunk)
            for rec in breakup_chunk(chunk):
                if isinstance(rec, Message):
                    topic = summary.channels[rec.channel_id].topic
                    counts[topic] = counts.get(topic, 0) + 1
    return counts


# --------------------------------------------------------------------------- complete


def test_finished_log_round_trips_every_column(finished, full):
    scn = finished[1]
    log = full
    n = scn.n_steps + 1
    assert not log.truncated
    assert log.status == "complete"
    assert log.error == ""
    assert log.note == ""
    assert log.steps == n
    t = np.array([scn.time(k) for k in range(n)])
    np.testing.assert_array_equal(log.t, t)  # floats survive JSON exactly (repr)
    own = np.array([own_state(scn, x) for x in t])
    for j, name in enumerate(("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "v_h")):
        np.testing.assert_array_equal(log.own[name], own[:, j], err_msg=name)
    np.testing.assert_array_equal(log.own_pos, own[:, :3])
    np.testing.assert_array_equal(log.control["phi"], own[:, 8])
    np.testing.assert_array_equal(log.control["theta"], own[:, 7])
    np.testing.assert_array_equal(log.control["phi_com"], 0.1 * np.sin(t + 0.2))
    assert log.target_names == ("target1", "target2")
    assert log.target_pos.shape == (n, 2, 3)
    tg1 = scn.targets[0]
    np.testing.assert_allclose(log.targets["target1"]["x"], tg1.position[0] + tg1.velocity[0] * t)
    np.testing.assert_array_equal(log.targets["target2"]["vy"], np.zeros(n))
    assert log.targets["target1"]["known"].dtype == bool
    assert log.targets["target1"]["known"].all()
    # The straight path conflicts with target 1 from the start; the entry time counts down.
    assert log.targets["target1"]["conflict"][0]
    np.testing.assert_allclose(
        log.targets["target1"]["t_entry_s"][:100], 95.637 - t[:100], atol=2e-3
    )
    assert log.targets["target1"]["t_exit_s"][-1] < 0  # the line's crossing is behind it
    # Timing: ns in, us out; total is the sum of the phases.
    k = np.arange(n)
    np.testing.assert_allclose(log.timing["read_us"], (1000 + k % 7) / 1000)
    np.testing.assert_allclose(log.timing["observers_us"], (6000 + k % 7) / 1000)
    phases = sum(log.timing[f"{p}_us"] for p in PHASES)
    np.testing.assert_allclose(log.timing["total_us"], phases)


def test_none_is_one_nan_in_the_target_topics(tmp_path):
    """t_entry_s / t_exit_s "none" has one bit pattern, whichever code path computed it:
    guidance.conflicts works in plain floats for a few rows (here the last batch, one
    step) and in numpy for many, where sqrt's NaN would carry the closing rate's sign."""
    path = tmp_path / "miss.mcap"  # 3 km east: the line misses both regions, passing them
    write_log(path, "two_targets.yaml", offset=(3e3, 0, 0))
    log = read_log(path)
    assert log.steps % TRACE_ROWS == 1  # the last batch is one step
    for name in log.target_names:
        closing = log.targets[name]["b_rv"] <= 0.0
        assert closing.any() and not closing.all()  # closing, then opening
    canonical = np.array(np.nan).view(np.uint64)
    for name in log.target_names:
        for field in ("t_entry_s", "t_exit_s"):
            col = log.targets[name][field]
            assert np.isnan(col).all(), (name, field)
            assert (col.view(np.uint64) == canonical).all(), (name, field)


def test_finished_log_keeps_guidance_metadata_and_attachments(finished, full):
    _, scn, result = finished
    log = full
    # One message at k = 0 (blind) and one per guidance update.
    assert len(log.guidance) == 1 + (scn.n_steps - 1) // scn.guidance_every
    assert log.guidance[0]["t"] == 0.0
    assert log.guidance[1]["t"] == pytest.approx(scn.guidance_every * scn.step_s)
    assert log.guidance[1]["status"] == "avoiding"
    assert log.guidance[1]["conflicting"] == ["target1"]
    assert log.guidance[2]["status"] == "clear"
    assert log.guidance[1]["t_entry_s"] == {"target1": 95.5, "target2": 95.5}
    assert log.attachments["scenario.yaml"].decode() == scn.source
    assert json.loads(log.attachments["summary.json"]) == result.to_dict()
    assert log.metadata["run"]["status"] == "complete"
    assert log.metadata["provenance"]["scenario"] == "two_targets"


def test_arrays_are_read_only(full):
    log = full
    for arr in (log.t, log.own["x"], log.control["phi"], log.targets["target1"]["miss_distance_m"]):
        with pytest.raises(ValueError, match="read-only"):
            arr[0] = 1.0


@pytest.mark.parametrize(("status", "error"), [("interrupted", ""), ("failed", "stopped by test")])
def test_run_status_from_metadata(tmp_path, status, error):
    path = tmp_path / "run.mcap"
    scn, _ = write_log(path, duration_s=3.0, status=status)
    log = read_log(path)
    assert (log.status, log.error, log.truncated) == (status, error, False)
    assert log.steps == scn.n_steps + 1


# --------------------------------------------------------------------------- truncated


def test_cut_at_60_percent_keeps_every_complete_chunk(finished, full, tmp_path):
    path = finished[0]
    size = path.stat().st_size
    cut = int(0.6 * size)
    part = tmp_path / "cut.mcap"
    part.write_bytes(path.read_bytes()[:cut])
    log = read_log(part)
    assert log.truncated
    assert log.status == "truncated"
    assert "footer" in log.note
    # Exactly the steps all per-step topics have in the chunks that were written whole.
    counts = expected_chunk_counts(path, cut)
    per_step = ["/ownship/state", "/control", "/timing", "/targets/target1", "/targets/target2"]
    expected = min(counts.get(tp, 0) for tp in per_step)
    assert 0.4 * full.steps < expected < 0.7 * full.steps
    assert log.steps == expected
    # ... and they are the same data as in the complete file.
    k = log.steps
    np.testing.assert_array_equal(log.t, full.t[:k])
    for name in full.own:
        np.testing.assert_array_equal(log.own[name], full.own[name][:k])
    for tgt in full.targets:
        for name, col in full.targets[tgt].items():
            np.testing.assert_array_equal(log.targets[tgt][name], col[:k])
    assert log.guidance == full.guidance[: len(log.guidance)]
    assert counts.get("/guidance", 0) == len(log.guidance)
    assert log.attachments["scenario.yaml"] == full.attachments["scenario.yaml"]
    assert "run" not in log.metadata


@pytest.mark.parametrize("fraction", [0.15, 0.35, 0.5, 0.8, 0.95, 0.999])
def test_cut_anywhere_in_the_data_is_read_as_truncated(finished, tmp_path, fraction):
    path = finished[0]
    data = path.read_bytes()
    part = tmp_path / "cut.mcap"
    part.write_bytes(data[: int(fraction * len(data))])
    log = read_log(part)
    assert log.truncated
    assert log.steps > 0
    full_t = np.array([finished[1].time(k) for k in range(finished[1].n_steps + 1)])
    np.testing.assert_array_equal(log.t, full_t[: log.steps])


def test_killed_writer_leaves_a_readable_prefix(tmp_path):
    """A copy taken while the writer is still open is what SIGKILL leaves behind."""
    path = tmp_path / "run.mcap"
    copy = tmp_path / "killed.mcap"
    scn, _ = write_log(path, duration_s=40.0, kill_copy=copy)
    log = read_log(copy)
    n = scn.n_steps + 1
    assert log.truncated
    assert log.status == "truncated"
    # The observer flushes every 1,000 steps: at most that many (plus a batch) are lost.
    assert n - 1100 <= log.steps < n
    np.testing.assert_array_equal(log.t, [scn.time(k) for k in range(log.steps)])
    assert "scenario.yaml" in log.attachments


def test_per_step_topics_are_cut_to_their_common_prefix(tmp_path):
    """A kill between the topics of one batch leaves more own rows than target rows."""
    from mcap.writer import Writer

    from cosim.log.layouts import CONTROL, OWN, TARGET, TIMING

    path = tmp_path / "hand.mcap"
    layouts = {"/ownship/state": OWN, "/control": CONTROL, "/timing": TIMING, "/targets/a": TARGET}
    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start()
        ids = {
            topic: w.register_channel(
                topic, "cdr", w.register_schema(layout.name, "ros2msg", layout.schema)
            )
            for topic, layout in layouts.items()
        }
        rows = {"/ownship/state": 5, "/control": 5, "/timing": 4, "/targets/a": 3}
        for topic, count in rows.items():
            for k in range(count):
                msg = layouts[topic].empty(1)
                for f in layouts[topic].floats:
                    msg[f] = k * 0.5 if f == "t" else np.nan if f == "t_exit_s" else 1.0
                if topic == "/targets/a":
                    for f in ("known", "upcoming", "conflict"):
                        msg[f] = k % 2 == 0
                w.add_message(ids[topic], round(k * 0.5e9), msg.tobytes(), 0)
        w.finish()
    log = read_log(path)
    assert not log.truncated
    assert log.status == "unknown"  # no run metadata
    assert log.steps == 3
    np.testing.assert_array_equal(log.t, [0.0, 0.5, 1.0])
    np.testing.assert_array_equal(log.targets["a"]["known"], [True, False, True])
    assert np.isnan(log.targets["a"]["t_exit_s"]).all()
    assert log.guidance == ()


# --------------------------------------------------------------------------- bad input


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match=r"nope\.mcap: log file not found"):
        read_log(tmp_path / "nope.mcap")


def test_directory(tmp_path):
    with pytest.raises(InputError, match="is a directory"):
        read_log(tmp_path)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        (b"", "not an MCAP file .0 bytes"),
        (b"\x89MC", "not an MCAP file .3 bytes"),
        (
            b"name: pairwise\nownship: {}\n",
            "not an MCAP file .it does not start with the MCAP magic",
        ),
    ],
)
def test_not_an_mcap_file(tmp_path, content, match):
    path = tmp_path / "bad.mcap"
    path.write_bytes(content)
    with pytest.raises(InputError, match=match) as info:
        read_log(path)
    assert str(path) in str(info.value)
    assert "\n" not in str(info.value)


def test_mcap_without_cosim_topics(tmp_path):
    from mcap.writer import Writer

    path = tmp_path / "other.mcap"
    with open(path, "wb") as fh:
        w = Writer(fh)
        w.start()
        sid = w.register_schema("s", "jsonschema", b"{}")
        cid = w.register_channel("/camera/info", "json", sid)
        w.add_message(cid, 0, b"{}", 0)
        w.finish()
    with pytest.raises(InputError, match=r"without the cosim topics /ownship/state") as info:
        read_log(path)
    assert str(path) in str(info.value)
    assert "/camera/info" in str(info.value)


def test_cut_before_the_first_chunk(finished, tmp_path):
    path = finished[0]
    part = tmp_path / "stub.mcap"
    part.write_bytes(path.read_bytes()[:2000])
    with pytest.raises(InputError, match="ends before its first complete chunk"):
        read_log(part)
