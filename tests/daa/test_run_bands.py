"""The DAA view of a whole run as it goes: /bands at the alerting samples and the
well-clear cylinders of /scene coloured by the alert level (cosim.log.topics)."""

from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

from cosim.daa import bands_message
from cosim.log.layouts import BANDS_SCHEMA, BANDS_TOPIC
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from guidance.daa import LEVEL_NAMES

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _messages(path, topic):
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        yield from (
            (msg.log_time, msg.data)
            for _, _, msg in make_reader(f).iter_messages(topics=[topic], log_time_order=True)
        )


@pytest.fixture(scope="module")
def crossing(tmp_path_factory, plant_fmu2):
    path = ROOT / "scenarios" / "crossing.yaml"
    scn = parse_scenario(path.read_text(), origin=str(path), path=path)
    result = run_scenario(scn, log_dir=tmp_path_factory.mktemp("bands"))
    return scn, result.log, read_log(result.log)


def test_bands_at_every_sample_computed_while_a_target_alerts(crossing, lichtblick_definitions):
    import jsonschema

    scn, path, log = crossing
    name = scn.targets[0].name
    cols = log.daa[name]
    msgs = [(ns / 1e9, json.loads(data)) for ns, data in _messages(path, BANDS_TOPIC)]
    lichtblick_definitions(BANDS_SCHEMA)
    check = jsonschema.Draft202012Validator(BANDS_SCHEMA)
    np.testing.assert_allclose([t for t, _ in msgs], cols["t"])  # one a sample
    computed = 0
    for (t, msg), level in zip(msgs, cols["alert_level"].tolist(), strict=True):
        check.validate(msg)
        assert msg["targets"] == [name]  # known from the start
        assert msg["computed"] == (level >= 1)
        if not msg["computed"]:
            assert set(msg) == {"targets", "computed"}
            continue
        computed += 1
        # the message is the bands of the logged states at that time
        k = int(np.argmin(np.abs(log.t - t)))
        own = np.concatenate([log.own_pos[k], [log.own[f][k] for f in ("vx", "vy", "vz")]])
        tg = log.targets[name]
        target = np.array([[tg[f][k] for f in ("x", "y", "z", "vx", "vy", "vz")]])
        limits = (scn.bank_limit_rad, scn.pitch_limit_rad)
        want = bands_message(own, target, np.array([level]), *limits)
        got = {key: v for key, v in msg.items() if key not in ("targets", "computed")}
        assert got == json.loads(json.dumps(want))
        # the own track's band is in conflict while the alert is corrective or warning
        if level >= 2:
            assert msg["level_ahead"] >= 2 or msg["recovery"]
        assert msg["directions"][0]["from_deg"] == pytest.approx((msg["own_track_deg"] - 180) % 360)
    assert computed >= 30  # the crossing alerts for most of its 100 s


def test_scene_cylinders_take_the_alert_level_of_the_latest_sample(crossing):
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    scn, path, log = crossing
    name = scn.targets[0].name
    cols = log.daa[name]
    seen = set()
    for ns, data in _messages(path, "/scene"):
        ents = {e.id: e for e in SceneUpdate.FromString(data).entities}
        (meta,) = ents[f"daa/{name}"].metadata
        j = int(np.searchsorted(cols["t"], ns / 1e9 + 1e-9)) - 1
        assert meta.value == LEVEL_NAMES[int(cols["alert_level"][j])]
        seen.add(meta.value)
    assert {"none", "warning"} <= seen


@pytest.mark.parametrize("name", ["overtaking", "head_on"])
def test_bands_mode_keeps_more_separation_than_flying_straight(name, plant_fmu2, tmp_path):
    """guidance.mode: bands through the same tracker and plant: the logged decisions are
    the bands mode's, it manoeuvres, and the closest horizontal approach is wider than
    with guidance off."""
    path = ROOT / "scenarios" / f"{name}.yaml"
    sep = {}
    for mode in ("bands", "off"):
        scn = parse_scenario(
            path.read_text(), origin=str(path), path=path, overrides={"guidance.mode": mode}
        )
        log = read_log(run_scenario(scn, log_dir=tmp_path / mode).log)
        tg = next(iter(log.targets.values()))
        dx = log.own_pos[:, 0] - tg["x"]
        dy = log.own_pos[:, 1] - tg["y"]
        sep[mode] = float(np.hypot(dx, dy).min())
        if mode == "bands":
            msgs = [json.loads(d) for _, d in _messages(run_path(tmp_path / mode), "/guidance")]
            assert {m["mode"] for m in msgs} == {"bands"}
            assert {"avoiding", "recovering"} & {m["status"] for m in msgs}
    assert sep["bands"] > sep["off"] + 300.0, sep


def run_path(folder):
    (log,) = folder.glob("*.mcap")
    return log


def test_bands_logged_as_the_run_goes_are_the_bands_logged_at_its_end(tmp_path, plant_fmu2):
    """A live view logs each batch's /bands as it comes (bands_at_end off), the log all of
    them when the run ends (every sample's bands at once): the same messages, byte for
    byte, at the same times. Late detection flying straight: the known targets change
    during the run, and the target alerts."""
    import foxglove

    from cosim.log.topics import RunTopics
    from cosim.observers import TraceRecorder

    class PerBatch:
        def simulation_initialized(self, ctx):
            self.context = foxglove.Context()
            self.writer = foxglove.open_mcap(tmp_path / "batches.mcap", context=self.context)
            self.topics = RunTopics(ctx, self.context, bands_at_end=False)

        def steps_complete(self, trace):
            self.topics.log(trace)

        def simulation_finished(self, status, error):
            self.writer.close()

    path = ROOT / "scenarios" / "late_detection.yaml"
    scn = parse_scenario(
        path.read_text(), origin=str(path), path=path, overrides={"guidance.mode": "off"}
    )
    # small batches: the samples of a run come in many of them
    recorder = TraceRecorder([PerBatch()], rows=64)
    result = run_scenario(scn, log_dir=tmp_path / "log", observers=[recorder])
    at_end = list(_messages(result.log, BANDS_TOPIC))
    as_it_goes = list(_messages(tmp_path / "batches.mcap", BANDS_TOPIC))
    assert len(at_end) == 151
    assert sum(b'"computed":true' in data for _, data in at_end) >= 10
    assert len({data.split(b',"computed"')[0] for _, data in at_end}) == 2  # known changes
    assert as_it_goes == at_end
