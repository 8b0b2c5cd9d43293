"""Every schema of a real run's log is one other tools accept, and every message fits it.

Short real runs (the built-in FMU, the paper's pairwise and two-target encounters cut
to a few seconds with ``parse_scenario`` overrides) are parsed with independent
readers: ``mcap-ros2-support`` parses each ros2msg schema (the ROS 2 rules, field names
included) and decodes every CDR message; Foxglove's published protobuf schemas
(``foxglove-schemas-protobuf``) decode every ``/scene`` and ``/tf`` message; the
``jsonschema`` package validates every ``/guidance`` message against the schema the
log carries. Then the scene's content, the attachments' simulated-time stamps, the
Foxglove layout, and logs written before the ROS 2 rename.
"""

from __future__ import annotations

import io
import json
import pathlib

import numpy as np
import pytest

from cosim.log.layouts import (
    DAA,
    LEGACY_FIELDS,
    OWN,
    TARGET,
    TIMING,
    CdrLayout,
    guidance_schema,
    schema_fields,
)
from cosim.log.reader import read_log
from cosim.log.scene import TRAIL_POINTS, attitude_quaternion
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from guidance.daa import LEVEL_NAMES

ROOT = pathlib.Path(__file__).resolve().parents[3]
START_S = 5.0  # a start time that is not 0, so sim-time stamps are told from zeros


def _run(name: str, out: pathlib.Path, **overrides):
    path = ROOT / "scenarios" / f"{name}.yaml"
    scn = parse_scenario(
        path.read_text(),
        origin=str(path),
        path=path,
        overrides={"simulation.duration_s": 6.0, **overrides},
    )
    result = run_scenario(scn, log_dir=out)
    return scn, result


@pytest.fixture(scope="module")
def runs(tmp_path_factory, plant_fmu2):
    out = tmp_path_factory.mktemp("schema-logs")
    return {
        "pairwise": _run("pairwise", out, **{"simulation.start_s": START_S}),
        # target 2 reported from 2 s on: the scene shows it unknown, then known
        "two_targets": _run("two_targets", out, **{"targets[1].appear_s": 2.0}),
    }


def _messages(path: pathlib.Path):
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        yield from make_reader(f).iter_messages(log_time_order=True)


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_every_ros2_schema_parses_and_every_message_decodes(runs, name):
    from mcap_ros2.decoder import DecoderFactory

    scn, result = runs[name]
    log = read_log(result.log)
    factory = DecoderFactory()
    decoders, decoded = {}, {}
    for schema, channel, msg in _messages(result.log):
        if channel.message_encoding != "cdr":
            continue
        assert schema.encoding == "ros2msg"
        if schema.id not in decoders:
            decoders[schema.id] = factory.decoder_for("cdr", schema)  # raises if refused
        decoded.setdefault(channel.topic, []).append(decoders[schema.id](msg.data))
    topics = {"/ownship/state", "/control", "/timing"} | {f"/targets/{t.name}" for t in scn.targets}
    topics |= {f"/daa/{t.name}" for t in scn.targets}
    assert set(decoded) == topics
    per_step = {k: v for k, v in decoded.items() if not k.startswith("/daa/")}
    assert {len(v) for v in per_step.values()} == {scn.n_steps + 1}
    # /daa at 1 Hz: every whole second and the last step
    assert {len(v) for k, v in decoded.items() if k.startswith("/daa/")} == {
        int(scn.duration_s) + 1 + (scn.duration_s % 1 > 0)
    }
    # mcap_ros2 decodes what the reader decodes, field by field
    for field in OWN.fields:
        got = np.array([getattr(m, field) for m in decoded["/ownship/state"]])
        want = log.t if field == "t" else log.own[field]
        np.testing.assert_array_equal(got, want, err_msg=field)
    for t in scn.targets:
        for field in TARGET.fields:
            got = np.array([getattr(m, field) for m in decoded[f"/targets/{t.name}"]])
            np.testing.assert_array_equal(got, log.targets[t.name][field], err_msg=field)
    for t in scn.targets:
        for field in DAA.fields:
            got = np.array([getattr(m, field) for m in decoded[f"/daa/{t.name}"]])
            np.testing.assert_array_equal(got, log.daa[t.name][field], err_msg=field)
    assert all(m.total_us > 0 for m in decoded["/timing"])


def _published(name: str):
    """Foxglove's published message class and file descriptor of ``foxglove.<name>``."""
    import importlib

    mod = importlib.import_module(f"foxglove_schemas_protobuf.{name}_pb2")
    return getattr(mod, name)


def _same_descriptors(data: bytes) -> list[str]:
    """Differences between a log's FileDescriptorSet and Foxglove's published files."""
    from google.protobuf import descriptor_pb2, descriptor_pool

    pool = descriptor_pool.Default()
    problems = []
    for fd in descriptor_pb2.FileDescriptorSet.FromString(data).file:
        published = descriptor_pb2.FileDescriptorProto()
        pool.FindFileByName(fd.name).CopyToProto(published)

        def shape(f):
            return {
                m.name: [(x.name, x.number, x.type, x.label, x.type_name) for x in m.field]
                for m in f.message_type
            }, {e.name: [(v.name, v.number) for v in e.value] for e in f.enum_type}

        if shape(fd) != shape(published):
            problems.append(fd.name)
    return problems


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_scene_and_tf_fit_foxglove_published_schemas(runs, name):
    scn, result = runs[name]
    classes = {"/scene": _published("SceneUpdate"), "/tf": _published("FrameTransforms")}
    counts = dict.fromkeys(classes, 0)
    for schema, channel, msg in _messages(result.log):
        cls = classes.get(channel.topic)
        if cls is None:
            continue
        assert channel.message_encoding == "protobuf"
        assert schema.encoding == "protobuf"
        assert schema.name == cls.DESCRIPTOR.full_name
        if not counts[channel.topic]:
            assert _same_descriptors(schema.data) == []
        decoded = cls.FromString(msg.data)
        # every byte understood: the published class writes the same bytes back
        assert decoded.SerializeToString() == msg.data
        counts[channel.topic] += 1
    n_scenes = len(range(0, scn.n_steps + 1, scn.scene_every))
    assert counts == {"/scene": n_scenes, "/tf": n_scenes}


def _decoded(path: pathlib.Path, topic: str, name: str):
    cls = _published(name)
    return [
        (msg.log_time, cls.FromString(msg.data))
        for _, ch, msg in _messages(path)
        if ch.topic == topic
    ]


def test_scene_shows_states_shells_labels_trail_and_command(runs):
    scn, result = runs["two_targets"]
    log = read_log(result.log)
    scenes = _decoded(result.log, "/scene", "SceneUpdate")
    margin = float(log.metadata["provenance"]["margin"])
    names = [t.name for t in scn.targets]
    states = {n: [] for n in names}
    alerts = {n: set() for n in names}
    trail_lengths = []
    for ns, update in scenes:
        ents = {e.id: e for e in update.entities}
        daa = {f"daa/{n}" for n in names}
        assert set(ents) == {f"target/{n}" for n in names} | {"uav", "command", "trail"} | daa
        assert {e.frame_id for e in ents.values()} == {"world"}
        k = int(np.searchsorted(log.t, ns / 1e9 - 1e-9))
        assert log.t[k] == pytest.approx(ns / 1e9)
        for n in names:  # the alert level of the latest 1 Hz sample, as /daa/<name> has it
            cols = log.daa[n]
            j = int(np.searchsorted(cols["t"], ns / 1e9 + 1e-9)) - 1
            (meta,) = ents[f"daa/{n}"].metadata
            assert meta.key == "alert"
            assert meta.value == LEVEL_NAMES[int(cols["alert_level"][j])], (n, ns)
            alerts[n].add(meta.value)
        for t in scn.targets:
            e = ents[f"target/{t.name}"]
            body, shell = e.spheres
            axes = np.array(t.semi_axes)
            np.testing.assert_allclose([body.size.x, body.size.y, body.size.z], 2 * axes)
            np.testing.assert_allclose(
                [shell.size.x, shell.size.y, shell.size.z], 2 * axes * margin
            )
            assert shell.color.a < body.color.a  # the margin shell is the fainter one
            (label,) = e.texts
            assert label.text == t.name and label.billboard
            assert label.pose.position.z > body.pose.position.z
            tg = log.targets[t.name]
            np.testing.assert_allclose(
                [body.pose.position.x, body.pose.position.y], [tg["x"][k], tg["y"][k]]
            )
            (meta,) = e.metadata
            assert meta.key == "state"
            states[t.name].append(meta.value)
        (line,) = ents["trail"].lines
        trail_lengths.append(len(line.points))
        last = line.points[-1]
        np.testing.assert_allclose([last.x, last.y, last.z], log.own_pos[k])
        first = line.points[0]
        np.testing.assert_allclose([first.x, first.y, first.z], log.own_pos[0])
        (arrow,) = ents["command"].arrows
        assert arrow.shaft_length > 0
    # (the colours changing with the alert: tests/daa/test_run_bands.py, a longer run)
    assert set(alerts) == set(names)
    # target 2 is unknown until it appears at 2 s; target 1 conflicts from the start
    assert states["target2"][0] == "unknown" and states["target2"][-1] != "unknown"
    assert set(states["target1"]) <= {"conflicting", "clear"}
    assert "conflicting" in states["target1"]
    # the whole (thinned) trail in every update: about one point a second, bounded
    assert trail_lengths == sorted(trail_lengths)
    assert trail_lengths[-1] <= min(TRAIL_POINTS + 1, int(scn.duration_s) + 2)
    assert trail_lengths[-1] >= int(scn.duration_s)


def test_tf_carries_uav_and_every_target(runs):
    scn, result = runs["two_targets"]
    log = read_log(result.log)
    tfs = _decoded(result.log, "/tf", "FrameTransforms")
    assert tfs
    for ns, msg in tfs:
        k = int(np.searchsorted(log.t, ns / 1e9 - 1e-9))
        by_child = {tf.child_frame_id: tf for tf in msg.transforms}
        assert set(by_child) == {"uav", *(t.name for t in scn.targets)}
        assert {tf.parent_frame_id for tf in msg.transforms} == {"world"}
        uav = by_child["uav"]
        np.testing.assert_allclose(
            [uav.translation.x, uav.translation.y, uav.translation.z], log.own_pos[k]
        )
        q = np.array([uav.rotation.x, uav.rotation.y, uav.rotation.z, uav.rotation.w])
        assert np.linalg.norm(q) == pytest.approx(1.0)
        # the body x axis (the rotated +x) is along the velocity (no sideslip, no alpha)
        x, y, z, w = q
        nose = [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)]
        v = np.array([log.own["vx"][k], log.own["vy"][k], log.own["vz"][k]])
        np.testing.assert_allclose(nose, v / np.linalg.norm(v), atol=1e-9)
        for t in scn.targets:
            tr = by_child[t.name].translation
            tg = log.targets[t.name]
            np.testing.assert_allclose([tr.x, tr.y, tr.z], [tg["x"][k], tg["y"][k], tg["z"][k]])


def test_attitude_quaternion_yaw_pitch_and_bank_signs():
    """psi from +x counter-clockwise, theta nose up, a positive bank turns left (the
    plant's psi' = g tan(phi) / V_H), so it puts the left wing (body +y) down."""

    def rotate(q, v):
        x, y, z, w = q
        u = np.array([x, y, z])
        v = np.asarray(v, float)
        return v + 2 * np.cross(u, np.cross(u, v) + w * v)

    np.testing.assert_allclose(
        rotate(attitude_quaternion(np.pi / 2, 0, 0), [1, 0, 0]), [0, 1, 0], atol=1e-12
    )
    np.testing.assert_allclose(
        rotate(attitude_quaternion(0, 0.3, 0), [1, 0, 0]), [np.cos(0.3), 0, np.sin(0.3)]
    )
    left_wing = rotate(attitude_quaternion(0, 0, 0.3), [0, 1, 0])
    np.testing.assert_allclose(left_wing, [0, np.cos(0.3), -np.sin(0.3)], atol=1e-12)


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_guidance_messages_fit_their_json_schema(runs, name):
    import jsonschema

    scn, result = runs[name]
    schema = None
    n = 0
    for sch, channel, msg in _messages(result.log):
        if channel.topic != "/guidance":
            continue
        assert channel.message_encoding == "json" and sch.encoding == "jsonschema"
        if schema is None:
            schema = json.loads(sch.data)
            jsonschema.Draft202012Validator.check_schema(schema)
            validator = jsonschema.Draft202012Validator(schema)
        validator.validate(json.loads(msg.data))
        n += 1
    assert n == 1 + (scn.n_steps - 1) // scn.guidance_every
    names = [t.name for t in scn.targets]
    assert schema == guidance_schema(names)
    assert list(schema["properties"]["t_entry_s"]["properties"]) == names

    # Foxglove builds its message definition from "properties": every object has them
    def objects(node):
        if isinstance(node, dict):
            if node.get("type") == "object":
                yield node
            for v in node.values():
                yield from objects(v)

    assert all("properties" in o for o in objects(schema))


def test_guidance_schema_takes_one_line_more_for_a_new_field(monkeypatch):
    from cosim.log import layouts

    monkeypatch.setitem(layouts.GUIDANCE_PROPERTIES, "reason", {"type": "string"})
    schema = layouts.guidance_schema(["a"])
    assert schema["properties"]["reason"] == {"type": "string"}
    assert schema["properties"]["t_entry_s"]["properties"] == {"a": {"type": "number"}}


@pytest.mark.parametrize(
    "floats, bools",
    [
        (("V_H",), ()),
        (("A", "b"), ()),
        (("x",), ("Known",)),
        (("a__b",), ()),
        (("speed_",), ()),
        (("1x",), ()),
        (("_x",), ()),
        (("x", "x"), ()),
    ],
)
def test_cdr_layout_refuses_names_ros2_refuses(floats, bools):
    with pytest.raises(ValueError, match="CdrLayout"):
        CdrLayout("cosim/msg/Test", floats, bools)


@pytest.mark.parametrize("name", ["cosim/OwnshipState", "Cosim/msg/State", "cosim/msg/state"])
def test_cdr_layout_refuses_bad_type_names(name):
    with pytest.raises(ValueError, match="type name"):
        CdrLayout(name, ("x",))


def test_every_layout_schema_parses_with_mcap_ros2():
    from mcap.records import Schema
    from mcap_ros2.decoder import DecoderFactory

    for i, layout in enumerate((OWN, TARGET, TIMING), 1):
        schema = Schema(id=i, name=layout.name, encoding="ros2msg", data=layout.schema)
        decode = DecoderFactory().decoder_for("cdr", schema)
        rows = layout.empty(1)
        msg = decode(rows.tobytes())
        assert [f for f in layout.fields if not hasattr(msg, f)] == []
        assert schema_fields(layout.schema) == layout.fields


def test_attachments_and_metadata_carry_simulated_time(runs):
    from mcap.reader import make_reader

    scn, result = runs["pairwise"]
    t0 = round(START_S * 1e9)
    t1 = round((START_S + scn.duration_s) * 1e9)
    with open(result.log, "rb") as f:
        reader = make_reader(f)
        stamps = {a.name: (a.log_time, a.create_time) for a in reader.iter_attachments()}
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
    assert stamps == {
        "scenario.yaml": (t0, t0),
        "gains.yaml": (t0, t0),
        "provenance.json": (t0, t0),
        "summary.json": (t1, t1),
    }
    assert meta["provenance"]["log_time_ns"] == str(t0)
    assert meta["run"]["log_time_ns"] == str(t1)
    # wall-clock times stay, as fields
    assert meta["provenance"]["started_utc"][:2] == "20"
    assert meta["run"]["finished_utc"] >= meta["provenance"]["started_utc"]


# --- the Foxglove layout -------------------------------------------------------------


def _log_paths(path: pathlib.Path) -> dict[str, set[str]]:
    """Topics of a log, each with the fields its schema names (empty for non-ros2msg)."""
    from mcap.reader import make_reader

    out: dict[str, set[str]] = {}
    # every channel the log declares (a topic such as /bands may have no message in a
    # run without an alert), from the summary
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    for channel in summary.channels.values():
        schema = summary.schemas[channel.schema_id]
        ros = schema.encoding == "ros2msg"
        out[channel.topic] = set(schema_fields(schema.data)) if ros else set()
    return out


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_layout_names_only_topics_and_fields_the_log_has(runs, name):
    from cosim.log.foxglove_layout import build_layout, layout_paths

    scn, result = runs[name]
    have = _log_paths(result.log)
    paths = layout_paths(build_layout([t.name for t in scn.targets]).to_json())
    assert {"/scene", "/guidance", "/control", "/timing"} <= {tp for tp, _ in paths}
    for topic, field in paths:
        assert topic in have, topic
        if have[topic]:  # a ros2msg topic: the plotted field is one of its schema's
            assert field in have[topic], (topic, field)


def test_shipped_layout_is_the_generated_one_and_fits_the_paper_logs(runs, tmp_path):
    from cosim.cli import main
    from cosim.log.foxglove_layout import layout_json, layout_paths

    shipped = (ROOT / "docs" / "foxglove" / "cosim-layout.json").read_text()
    assert shipped == layout_json(), (
        "regenerate: cosim layout --out docs/foxglove/cosim-layout.json"
    )
    out = tmp_path / "layout.json"
    assert main(["layout", "--out", str(out)]) == 0
    assert out.read_text() == shipped
    data = json.loads(shipped)
    three_d = data["content"]["items"][0]["content"]
    assert three_d["panelType"] == "ThreeDee"
    assert three_d["config"]["followTf"] == "uav"
    assert three_d["config"]["cameraState"]["far"] >= 50_000  # the whole encounter
    have = _log_paths(runs["two_targets"][1].log)
    for topic, field in layout_paths(shipped):
        assert topic in have and (not have[topic] or field in have[topic]), (topic, field)


# --- logs written before the ROS 2 rename ---------------------------------------------

# The per-step layouts as they were before the rename, and how their schemas were
# written (CdrLayout.schema then): these generate the old-format fixture below.
OLD_FIELDS = {
    "cosim/msg/OwnshipState": (
        ("t", "x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H"),
        (),
    ),
    "cosim/msg/Target": (
        (
            "x",
            "y",
            "z",
            "vx",
            "vy",
            "vz",
            "A",
            "B",
            "C",
            "t_entry_s",
            "t_exit_s",
            "miss_distance_m",
        ),
        ("known", "upcoming", "conflict"),
    ),
}
OLD_UNITS = {"t": "s", "x": "m", "y": "m", "z": "m", "V_H": "m/s", "t_entry_s": "s, nan if none"}


def _old_schema(floats, bools) -> bytes:
    lines = [f"float64 {f}" + (f"  # [{OLD_UNITS[f]}]" if f in OLD_UNITS else "") for f in floats]
    lines += [f"bool {b}" for b in bools]
    return ("\n".join(lines) + "\n").encode()


def _write_old_format(new: pathlib.Path, old: pathlib.Path) -> None:
    """Copy a log, with the ros2msg schemas of the layouts before the rename (the bytes of
    the messages were the same then: the renamed fields sit where they sat)."""
    from mcap.reader import make_reader
    from mcap.writer import Writer

    with open(new, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        attachments = list(reader.iter_attachments())
        metadata = list(reader.iter_metadata())
        messages = list(reader.iter_messages(log_time_order=False))
    buf = io.BytesIO()
    w = Writer(buf)
    w.start(profile="", library="old-format fixture")
    ids = {}
    for schema in summary.schemas.values():
        data = schema.data
        if schema.name in OLD_FIELDS:
            data = _old_schema(*OLD_FIELDS[schema.name])
        ids[schema.id] = w.register_schema(schema.name, schema.encoding, data)
    chans = {
        ch.id: w.register_channel(ch.topic, ch.message_encoding, ids.get(ch.schema_id, 0))
        for ch in summary.channels.values()
    }
    for _, ch, msg in messages:
        w.add_message(chans[ch.id], msg.log_time, msg.data, msg.publish_time, msg.sequence)
    for a in attachments:
        w.add_attachment(a.create_time, a.log_time, a.name, a.media_type, a.data)
    for m in metadata:
        w.add_metadata(m.name, m.metadata)
    w.finish()
    old.write_bytes(buf.getvalue())


def test_logs_before_the_rename_are_read_with_todays_names(runs, tmp_path):
    import importlib.util
    import sys

    from cosim.analysis import analyze_log

    _, result = runs["two_targets"]
    old = tmp_path / "two_targets-20260101T000000Z.mcap"
    _write_old_format(result.log, old)
    fields = {
        sch.name: schema_fields(sch.data) for sch, ch, _ in _messages(old) if ch.topic[:2] == "/t"
    }
    assert "A" in fields["cosim/msg/Target"]  # it is an old-format log
    a, b = read_log(result.log), read_log(old)
    assert set(b.own) == set(a.own) and "v_h" in b.own
    for k in a.own:
        np.testing.assert_array_equal(b.own[k], a.own[k])
    for name in a.target_names:
        assert set(b.targets[name]) == set(a.targets[name])
        for k in ("a_vv", "b_rv", "c_rr"):
            np.testing.assert_array_equal(b.targets[name][k], a.targets[name][k])
    summaries = [json.loads(analyze_log(p)[1].to_json()) for p in (old, result.log)]
    assert summaries[0].pop("log") != summaries[1].pop("log")
    assert summaries[0] == summaries[1]
    # compare_logs maps the old names too: old and new compare equal (loaded from its
    # file, sys.path as it was: benchmarks/ must not shadow the guidance package)
    saved = list(sys.path)
    try:
        spec = importlib.util.spec_from_file_location(
            "compare_logs", ROOT / "benchmarks" / "compare_logs.py"
        )
        compare_logs = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(compare_logs)
    finally:
        sys.path[:] = saved
    assert compare_logs.compare(old, result.log) == ([], 0)
    assert set(LEGACY_FIELDS) == {"V_H", "A", "B", "C"}


def test_a_schema_that_is_neither_old_nor_new_is_refused(runs, tmp_path):
    from cosim.errors import InputError

    _, result = runs["pairwise"]
    bad = tmp_path / "bad.mcap"
    OLD_FIELDS_SAVED = dict(OLD_FIELDS)
    try:
        OLD_FIELDS["cosim/msg/OwnshipState"] = (
            ("t", "x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "speed"),
            (),
        )
        _write_old_format(result.log, bad)
    finally:
        OLD_FIELDS.clear()
        OLD_FIELDS.update(OLD_FIELDS_SAVED)
    with pytest.raises(InputError, match=r"/ownship/state.*speed.*this cosim reads"):
        read_log(bad)


def test_lichtblick_rules_refuse_a_field_of_two_types(lichtblick_definitions):
    """The rules could fail: a field typed ["number", "null"] (a nullable entry time
    per target) and an array of arrays are what Lichtblick's parser throws on."""
    with pytest.raises(ValueError, match=r"t_entry_s\.target1"):
        lichtblick_definitions(
            {
                "type": "object",
                "properties": {
                    "t_entry_s": {
                        "type": "object",
                        "properties": {"target1": {"type": ["number", "null"]}},
                    }
                },
            }
        )
    with pytest.raises(ValueError, match="array item polyline"):
        lichtblick_definitions(
            {
                "type": "object",
                "properties": {
                    "polyline": {"type": "array", "items": {"type": "array", "items": {}}}
                },
            }
        )


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_every_json_topic_parses_with_lichtblicks_rules(runs, name, lichtblick_definitions):
    """Every JSON schema of a real run's log gives Lichtblick a message definition, and a
    message with a target that has no entry time leaves the key out (one type a field)."""
    import jsonschema

    _, result = runs[name]
    seen = set()
    for sch, channel, msg in _messages(result.log):
        if channel.message_encoding != "json":
            continue
        schema = json.loads(sch.data)
        if channel.topic not in seen:
            seen.add(channel.topic)
            defs = lichtblick_definitions(schema)
            assert defs["root"], channel.topic
        value = json.loads(msg.data)
        jsonschema.Draft202012Validator(schema).validate(value)
        if channel.topic == "/guidance":
            assert all(isinstance(v, float | int) for v in value["t_entry_s"].values())
    assert "/guidance" in seen


def test_verify_schema_parses_with_lichtblicks_rules(lichtblick_definitions):
    from cosim.log.layouts import VERIFY_SCHEMA

    defs = lichtblick_definitions(VERIFY_SCHEMA)
    assert ("polyline", "object[]") in defs["root"]
