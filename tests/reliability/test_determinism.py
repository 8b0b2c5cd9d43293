"""Determinism: the same scenario and seed log the same run, bit for bit.

Two runs in this process and one in a fresh ``cosim run`` process fly the same scenario
(the built-in FMU, guidance avoiding two targets through a sampled, delayed data link)
and their MCAP files are compared message by message: every topic but ``/timing``
(wall-clock microseconds) must hold the same bytes at the same log and publish times
with the same sequence numbers, and the channels, schemas, metadata and attachments must
be equal once the wall-clock fields are removed: ``provenance.started_utc``,
``run.finished_utc``, and in the summary ``wall_time_s``, ``realtime_factor`` and ``log``
(the file name holds the UTC time).
The scenario is named by the same path each time (it is recorded in the provenance).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from mcap.reader import make_reader

from cosim.run import run_scenario
from cosim.scenario import load_scenario

SCENARIO = """\
name: determinism
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
  goal_m: [6000, 0, 1000]
targets:
  - name: oncoming
    position_m: [3000, 50, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
  - name: crossing
    position_m: [2400, -1500, 1000]
    velocity_mps: [0, 50, 0]
    semi_axes_m: [300, 300, 150]
guidance: {{mode: {mode}, rate_hz: 10, look_ahead_s: 60, margin: 1.1}}
datalink: {{rate_hz: 5, latency_s: 0.1, extrapolate: true}}
simulation: {{step_s: 0.01, duration_s: 50}}
seed: 7
"""
WALL_TOPICS = {"/timing"}
WALL_SUMMARY_KEYS = ("wall_time_s", "realtime_factor", "log")
WALL_PROVENANCE_KEYS = ("started_utc",)
WALL_RUN_KEYS = ("finished_utc",)


def _summary(text: str) -> dict:
    data = json.loads(text)
    for key in WALL_SUMMARY_KEYS:
        assert key in data
        data.pop(key)
    return data


def _provenance(fields: dict) -> dict:
    fields = dict(fields)
    for key in WALL_PROVENANCE_KEYS:
        assert key in fields
        fields.pop(key)
    return fields


def log_content(path) -> dict:
    """Everything in a log that must not depend on the wall clock."""
    with open(path, "rb") as fh:
        reader = make_reader(fh)
        summary = reader.get_summary()
        channels = sorted(
            (
                ch.topic,
                ch.message_encoding,
                summary.schemas[ch.schema_id].name,
                summary.schemas[ch.schema_id].encoding,
                bytes(summary.schemas[ch.schema_id].data),
            )
            if ch.schema_id
            else (ch.topic, ch.message_encoding)
            for ch in summary.channels.values()
        )
        messages: dict[str, list] = {}
        wall_times: dict[str, list] = {}
        for _, channel, msg in reader.iter_messages(log_time_order=False):
            if channel.topic in WALL_TOPICS:
                wall_times.setdefault(channel.topic, []).append((msg.log_time, msg.sequence))
                continue
            messages.setdefault(channel.topic, []).append(
                (msg.log_time, msg.publish_time, msg.sequence, bytes(msg.data))
            )
        metadata = {}
        for md in reader.iter_metadata():
            fields = dict(md.metadata)
            if md.name == "provenance":
                fields = _provenance(fields)
            elif md.name == "run":
                fields["summary"] = _summary(fields["summary"])
                for key in WALL_RUN_KEYS:
                    assert key in fields
                    fields.pop(key)
            metadata[md.name] = fields
        attachments = {}
        for att in reader.iter_attachments():
            data = bytes(att.data)
            if att.name == "summary.json":
                attachments[att.name] = _summary(data.decode())
            elif att.name == "provenance.json":
                attachments[att.name] = _provenance(json.loads(data))
            else:
                attachments[att.name] = (att.media_type, data)
    return {
        "channels": channels,
        "messages": messages,
        "wall_topic_times": wall_times,
        "metadata": metadata,
        "attachments": attachments,
    }


def assert_same(a: dict, b: dict) -> None:
    assert a["channels"] == b["channels"]
    assert a["messages"].keys() == b["messages"].keys()
    for topic in a["messages"]:
        ma, mb = a["messages"][topic], b["messages"][topic]
        assert len(ma) == len(mb), topic
        for i, (x, y) in enumerate(zip(ma, mb, strict=True)):
            assert x == y, f"{topic} message {i} (log time {x[0]} ns) differs"
    assert a["wall_topic_times"] == b["wall_topic_times"]  # same steps, other wall times
    assert a["metadata"] == b["metadata"]
    assert a["attachments"] == b["attachments"]


@pytest.mark.parametrize("mode", ["exact", "paper"])
def test_same_scenario_and_seed_log_the_same_run(mode, tmp_path, plant_fmu2):
    scenario = tmp_path / "determinism.yaml"
    scenario.write_text(SCENARIO.format(mode=mode))
    scn = load_scenario(scenario)
    first = run_scenario(scn, log_dir=tmp_path / "a")
    second = run_scenario(load_scenario(scenario), log_dir=tmp_path / "b")
    proc = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "run", str(scenario), "--log-dir", "c"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
        stdin=subprocess.DEVNULL,
    )
    assert proc.returncode == 0, proc.stderr
    (third,) = (tmp_path / "c").glob("*.mcap")

    a = log_content(first.log)
    # the comparison is not vacuous: guidance avoided, both targets were logged each step
    statuses = {json.loads(m[3])["status"] for m in a["messages"]["/guidance"]}
    assert "avoiding" in statuses, statuses
    n = scn.n_steps + 1
    for topic in ("/ownship/state", "/control", "/targets/oncoming", "/targets/crossing"):
        assert len(a["messages"][topic]) == n, topic
    assert len(a["wall_topic_times"]["/timing"]) == n

    assert_same(a, log_content(second.log))
    assert_same(a, log_content(third))


def test_timing_is_the_only_topic_that_differs(tmp_path, plant_fmu2):
    """/timing is excluded because it does differ: the comparison is not over-lenient."""
    scenario = tmp_path / "determinism.yaml"
    scenario.write_text(SCENARIO.format(mode="exact").replace("duration_s: 50", "duration_s: 5"))
    logs = [run_scenario(scenario, log_dir=tmp_path / d).log for d in ("a", "b")]

    def timing(path):
        with open(path, "rb") as fh:
            return [bytes(m.data) for _, ch, m in make_reader(fh).iter_messages(topics=["/timing"])]

    assert timing(logs[0]) != timing(logs[1])


# issue 26: seeded report errors (Gauss-Markov correlated, missed reports), the IMM
# estimator and the inflated regions: still the same bytes for the same seed
SURVEILLANCE = (
    SCENARIO.format(mode="exact")
    .replace("duration_s: 50", "duration_s: 30")
    .replace(
        "datalink: {rate_hz: 5, latency_s: 0.1, extrapolate: true}",
        "datalink:\n  preset: adsb\n  estimator: imm\n"
        "  errors: {correlation_s: 5, p_miss: 0.1}\n"
        "guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1, inflation: on}",
    )
    .replace("guidance: {mode: exact, rate_hz: 10, look_ahead_s: 60, margin: 1.1}\n", "", 1)
)


def test_same_seed_logs_the_same_noisy_reports_and_estimates(tmp_path, plant_fmu2):
    scenario = tmp_path / "surveillance.yaml"
    scenario.write_text(SURVEILLANCE)
    scn = load_scenario(scenario)
    assert scn.noisy_link and scn.estimator == "imm" and scn.inflation is not None
    first = run_scenario(scn, log_dir=tmp_path / "a")
    second = run_scenario(load_scenario(scenario), log_dir=tmp_path / "b")
    a = log_content(first.log)
    assert len(a["messages"]["/estimates/oncoming"]) > 100  # the estimates are there
    assert_same(a, log_content(second.log))
    # another seed draws other errors: the comparison sees them
    other = tmp_path / "other.yaml"
    other.write_text(SURVEILLANCE.replace("seed: 7", "seed: 8"))
    c = log_content(run_scenario(other, log_dir=tmp_path / "c").log)
    assert c["messages"]["/estimates/oncoming"] != a["messages"]["/estimates/oncoming"]
