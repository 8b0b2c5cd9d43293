"""``cosim analyze`` on a damaged log: corruption is called corruption, what can be read
after it is read, the lost steps are counted, and an altered summary is noticed.

A log of 5,001 steps has five chunks of 1,000 steps. Damage to a chunk's compressed
data (its CRC fails) used to be called "no footer", and the 8,000 steps after it were
dropped with exit 0; damage to a record header broke the stream off the same way. Now
the damaged chunk is skipped (or the file is read through its index), the summary and
figures are of every step that could be read, and the command ends with exit 1 naming
the log and what was lost. A ``summary.json`` attachment that disagrees with the summary
recomputed from the steps is a warning, a field in ``--json`` and exit 1.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario

STEP = 0.01
SCENARIO = f"""\
name: chunks
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
simulation: {{step_s: {STEP}, duration_s: 50}}
"""
N = 5001


#: what the reader says of damaged compressed data, per log.compression
#: (where the flipped bytes land decides whether zstd's own frame checks or the CRC
#: of the decompressed data catch them)
DAMAGED = {
    "lz4": ("a chunk's lz4 data is damaged",),
    "zstd": ("a chunk fails its CRC check", "a chunk's zstd data is damaged"),
}


@pytest.fixture(scope="module", params=list(DAMAGED))
def log(tmp_path_factory, request):
    folder = tmp_path_factory.mktemp("chunks")
    scn = parse_scenario(SCENARIO, overrides={"log.compression": request.param})
    result = run_scenario(scn, log_dir=folder)
    path = folder / result.log.rsplit("/", 1)[-1]
    assert {c.compression for c in _chunks(path)} == {request.param}
    return path


def _chunks(path):
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        return sorted(
            make_reader(f).get_summary().chunk_indexes, key=lambda c: c.message_start_time
        )


def _third(path):
    """The chunk of steps 2,000 to 2,999 (t = 20 to 29.99 s; the run's end writes its
    1 Hz /daa topics in chunks of their own, which start at t = 0)."""
    return next(c for c in _chunks(path) if c.message_start_time == 20_000_000_000)


def _damaged(log, tmp_path, how: str):
    data = bytearray(log.read_bytes())
    ci = _third(log)
    if how == "data":  # inside the compressed data: the chunk fails its CRC
        for i in range(ci.chunk_start_offset + 4000, ci.chunk_start_offset + 4064):
            data[i] ^= 0xFF
    else:  # the record's length: the stream cannot find the next record
        data[ci.chunk_start_offset + 1 : ci.chunk_start_offset + 9] = (10**9).to_bytes(8, "little")
    path = tmp_path / f"{how}.mcap"
    path.write_bytes(bytes(data))
    return path


def test_a_corrupt_chunk_in_the_middle(log, tmp_path, cli, clean_error):
    path = _damaged(log, tmp_path, "data")
    code, out, err = cli(["analyze", path, "--no-figures", "--json", tmp_path / "a.json"])
    message = clean_error(code, err, expected_code=1)
    assert str(path) in message and "the log is corrupt" in message
    assert "1,000 steps lost" in message and "4,001 steps that could be read" in message
    said = DAMAGED[_third(log).compression]
    assert any(f"the chunk of t = 20 to 29.99 s is corrupt ({d}" in err for d in said), err
    assert "footer" not in err
    assert "chunks: complete" in out  # the summary of what was read
    doc = json.loads((tmp_path / "a.json").read_text())
    assert doc["lost_steps"] == 1000 and doc["steps"] == 4000 and doc["truncated"] is False
    assert doc["corrupt"] and doc["summary_attachment"]["agrees"] is None
    runlog = read_log(path)  # the steps after the damage are there
    assert runlog.steps == N - 1000 and runlog.lost_steps == 1000
    k = np.rint(runlog.t / STEP).astype(int)
    assert k[-1] == N - 1
    np.testing.assert_array_equal(k, np.r_[0:2000, 3000:N])


def test_a_damaged_record_header_is_read_past_by_the_index(log, tmp_path, cli, clean_error):
    path = _damaged(log, tmp_path, "length")
    code, _, err = cli(["analyze", path, "--no-figures"])
    message = clean_error(code, err, expected_code=1)
    assert "the log is corrupt" in message and "no step lost" in message
    assert f"{N:,} steps that could be read" in message
    assert "read on by its index" in err
    runlog = read_log(path)
    assert runlog.steps == N and not runlog.truncated and runlog.status == "complete"
    assert "summary.json" in runlog.attachments


def test_an_intact_log_agrees_with_its_summary(log, tmp_path, cli):
    code, _, err = cli(["analyze", log, "--no-figures", "--json", tmp_path / "a.json"])
    assert code == 0, err
    assert "warning" not in err
    doc = json.loads((tmp_path / "a.json").read_text())
    assert doc["summary_attachment"] == {"agrees": True, "differences": []}
    assert doc["corrupt"] == [] and doc["lost_steps"] == 0


def test_a_tampered_summary_attachment_is_noticed(tmp_path, cli, clean_error, monkeypatch):
    from cosim.summary import RunResult

    real = RunResult.to_json

    def tampered(self):
        d = json.loads(real(self))
        d["targets"][0]["min_miss_distance_m"] = 999.0
        d["peak_bank_deg"] = 1.0
        return json.dumps(d)

    monkeypatch.setattr(RunResult, "to_json", tampered)  # what the log attaches
    result = run_scenario(parse_scenario(SCENARIO.replace("50}", "5}")), log_dir=tmp_path)
    monkeypatch.undo()
    path = tmp_path / result.log.rsplit("/", 1)[-1]
    code, _, err = cli(["analyze", path, "--no-figures", "--json", tmp_path / "a.json"])
    message = clean_error(code, err, expected_code=1)
    assert "summary.json, the summary the run attached, disagrees" in message
    assert "2 value(s)" in message
    assert "warning" in err and "targets[0].min_miss_distance_m: attached 999.0" in err
    doc = json.loads((tmp_path / "a.json").read_text())
    assert doc["summary_attachment"]["agrees"] is False
    assert len(doc["summary_attachment"]["differences"]) == 2
