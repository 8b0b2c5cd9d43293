"""targets[].orientation and orientation_deg: the scenario keys, their errors, and a run
with a region that turns with its manoeuvring target (guidance, the compiled loop, the
log's conflict data and miss distance, the summary, `cosim analyze`, /scene and the
controller FMU)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cosim
import guidance
from cosim.cli import main as cosim_main
from cosim.controller.export import build_controller_fmu
from cosim.errors import InputError
from cosim.log.reader import read_log
from cosim.log.scene import SceneBuilder, _quaternion, region_quaternion
from cosim.lookahead.verify import GUARD_M
from cosim.observers import RunContext
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from guidance.orientation import rotation_matrix, velocity_frames

BASE = """
name: NAME
ownship: {position_m: [0, 0, 100], velocity_mps: [25, 0, 0]}
targets:
  - name: turner
    position_m: [1500, 300, 100]
    velocity_mps: [-5, -12, 0]
    semi_axes_m: [300, 60, 40]
    ORIENTATION
    manoeuvres: [{at_s: 20, turn_rate_dps: 4}]
simulation: {duration_s: 80}
"""


def _text(orientation: str, name: str = "oriented") -> str:
    return BASE.replace("ORIENTATION", orientation).replace("NAME", name)


def _scenario(orientation: str, **over):
    return parse_scenario(_text(orientation), overrides=over or None)


# ------------------------------------------------------------------------------ keys


def test_keys_give_the_orientation():
    assert _scenario("orientation: axes").targets[0].orientation is None
    assert _scenario("orientation_deg: [0, 0, 0]").targets[0].orientation is None
    assert _scenario("orientation: velocity").targets[0].orientation == "velocity"
    rot = _scenario("orientation_deg: [30, 10, -5]").targets[0].orientation
    want = rotation_matrix(math.radians(30), math.radians(10), math.radians(-5))
    np.testing.assert_allclose(rot, want, rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("line", "key", "words"),
    [
        ("orientation: sideways", "targets[0].orientation", "'axes' or 'velocity'"),
        ("orientation: 3", "targets[0].orientation", "'axes' or 'velocity'"),
        ("orientation_deg: [0, 95, 0]", "targets[0].orientation_deg", "[-90, 90]"),
        ("orientation_deg: [0, 1]", "targets[0].orientation_deg", "at least 3"),
        ("orientation_deg: [.nan, 0, 0]", "targets[0].orientation_deg", "finite"),
        (
            "{orientation: velocity, orientation_deg: [1, 0, 0]}",
            "targets[0]",
            "not both",
        ),
    ],
)
def test_bad_orientations_are_input_errors_naming_the_key(line, key, words, tmp_path, capsys):
    if line.startswith("{"):
        text = _text("").replace("    semi_axes_m: [300, 60, 40]\n", "")
        text = text.replace("    velocity_mps: [-5, -12, 0]\n", "")
        text = text.replace(
            "position_m: [1500, 300, 100]",
            "position_m: [1500, 300, 100]\n    velocity_mps: [-5, -12, 0]\n"
            "    semi_axes_m: [300, 60, 40]\n    orientation: velocity\n"
            "    orientation_deg: [1, 0, 0]",
        )
    else:
        text = _text(line)
    with pytest.raises(InputError) as err:
        parse_scenario(text, origin="x.yaml")
    assert key in str(err.value) and words in str(err.value)
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    assert cosim_main(["run", str(path), "--no-log", "--no-progress"]) == 2
    out = capsys.readouterr()
    assert key in out.err and "Traceback" not in out.err


SWAP = """
name: swap
ownship: {position_m: [0, 0, 100], velocity_mps: [25, 0, 0]}
targets:
  - name: t1
    position_m: [900, 30, 100]
    velocity_mps: [-12, 0, 0]
    semi_axes_m: AXES
    ORIENTATION
simulation: {duration_s: 60}
"""


def _verify_messages(path) -> list[dict]:
    import json

    from mcap.reader import make_reader

    from cosim.log.layouts import VERIFY_TOPIC

    with open(path, "rb") as f:
        reader = make_reader(f)
        return [json.loads(m.data) for _, _, m in reader.iter_messages(topics=[VERIFY_TOPIC])]


@pytest.mark.parametrize("verify", ["plant", "model"])
def test_plant_verified_look_ahead_flies_the_rotated_region(verify, tmp_path):
    """A region of 300 x 60 x 40 m turned 90 deg about up is the aligned region of
    60 x 300 x 40 m: flown ahead with guidance.verify, the two give the same
    verifications (triggers, tries, margins, choices) and clearances to 1e-6 m. At
    margin 1.0 guidance's plan grazes the region: the look-ahead must move it out."""
    over = {"guidance.verify": verify, "guidance.margin": 1.0, "log.mcap": True}
    runs = {}
    for name, axes, orient in (
        ("rotated", "[300, 60, 40]", "orientation_deg: [90, 0, 0]"),
        ("aligned", "[60, 300, 40]", "orientation: axes"),
    ):
        text = SWAP.replace("AXES", axes).replace("ORIENTATION", orient)
        res = run_scenario(parse_scenario(text, overrides=over), log_dir=tmp_path / name)
        runs[name] = (res, _verify_messages(res.log))
    (rot, rot_msgs), (ali, ali_msgs) = runs["rotated"], runs["aligned"]
    assert rot.status == ali.status == "complete"
    assert len(rot_msgs) == len(ali_msgs) >= 1
    assert rot_msgs[0]["skipped"]["margin"] == 1.0 and rot_msgs[0]["margin"] > 1.0
    for a, b in zip(rot_msgs, ali_msgs, strict=True):
        assert (a["trigger"], a["chosen"], a["cleared"]) == (
            b["trigger"],
            b["chosen"],
            b["cleared"],
        )
        assert a["margin"] == pytest.approx(b["margin"], abs=1e-9)
        assert a["clearance_m"]["t1"] == pytest.approx(b["clearance_m"]["t1"], abs=1e-6)
        for ta, tb in zip(a["tries"], b["tries"], strict=True):
            assert ta["margin"] == pytest.approx(tb["margin"], abs=1e-9)
            assert ta["clearance_m"] == pytest.approx(tb["clearance_m"], abs=1e-6)
    m_rot, m_ali = rot.targets[0].min_miss_distance_m, ali.targets[0].min_miss_distance_m
    assert m_rot == pytest.approx(m_ali, abs=1e-6)
    assert m_rot >= GUARD_M  # verified: clear of the true region by the guard


def test_plant_verified_look_ahead_with_a_region_turning_with_its_target(tmp_path):
    """The turning target, its region along its velocity, verified on the plant with the
    turning prediction: the look-ahead flies (in the compiled loop) and the run keeps
    out of the region by the guard."""
    scn = _scenario(
        "orientation: velocity",
        **{"guidance.verify": "plant", "guidance.prediction": "turning", "log.mcap": True},
    )
    res = run_scenario(scn, log_dir=tmp_path)
    assert res.status == "complete"
    assert read_log(res.log).metadata["provenance"]["step_loop"] == "compiled"
    msgs = _verify_messages(res.log)
    assert msgs and all(m["tries"] for m in msgs)
    assert res.targets[0].min_miss_distance_m >= GUARD_M


def test_start_inside_uses_the_rotated_region():
    # 200 m to the north: outside the aligned region (b = 60 m), inside when its long
    # axis (a = 300 m) points north
    text = _text("ORI").replace("position_m: [1500, 300, 100]", "position_m: [0, 200, 100]")
    parse_scenario(text.replace("ORI", "orientation: axes"))
    with pytest.raises(InputError, match="starts inside"):
        parse_scenario(text.replace("ORI", "orientation_deg: [90, 0, 0]"))


# ------------------------------------------------------------------------------ a run


@pytest.fixture(scope="module")
def oriented_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("oriented")
    scn = _scenario("orientation: velocity", **{"log.mcap": True})
    return run_scenario(scn, log_dir=out)


def test_run_logs_the_rotated_conflict_data_and_miss_distance(oriented_run):
    res = oriented_run
    assert res.status == "complete"
    log = read_log(res.log)
    assert log.metadata["provenance"]["step_loop"] == "compiled"
    tg = log.targets["turner"]
    own = log.own_pos
    vel = np.stack([tg["vx"], tg["vy"], tg["vz"]], axis=-1)
    pos = np.stack([tg["x"], tg["y"], tg["z"]], axis=-1)
    assert np.ptp(np.degrees(np.arctan2(vel[:, 1], vel[:, 0]))) > 100  # it turned
    rot = velocity_frames(vel)
    s = np.array([300.0, 60.0, 40.0])
    # the logged miss distance is the one to the region along the target's velocity
    want = guidance.miss_distance(own, pos, s, rot)
    np.testing.assert_allclose(tg["miss_distance_m"], want, rtol=0, atol=1e-9)
    aligned = guidance.miss_distance(own, pos, s)
    assert np.max(np.abs(aligned - want)) > 10.0  # the orientation matters here
    # and the logged entry times are the body frame's
    own_v = np.column_stack([log.own["vx"], log.own["vy"], log.own["vz"]])
    cd = guidance.conflicts(own - pos, own_v - vel, s, rotations=rot)
    np.testing.assert_array_equal(tg["t_entry_s"], cd.t_entry)
    np.testing.assert_array_equal(tg["t_exit_s"], cd.t_exit)
    assert np.isfinite(cd.t_entry).any()
    # the summary's minimum is that of the logged distance, and cosim analyze agrees
    t = res.targets[0]
    assert t.min_miss_distance_m == pytest.approx(float(np.min(want)), abs=1e-9)
    _, again = cosim.analyze_log(res.log)
    assert again.targets[0].min_miss_distance_m == pytest.approx(t.min_miss_distance_m, abs=1e-9)


def test_guidance_avoids_the_turning_region(oriented_run):
    assert not oriented_run.targets[0].intruded
    # without guidance the own UAV flies into the region that turns with the target
    off = run_scenario(_scenario("orientation: velocity", **{"guidance.mode": "off"}))
    assert off.targets[0].intruded


def test_scene_spheres_carry_the_region_orientation():
    scn = _scenario("orientation: velocity")
    ctx = RunContext(
        scenario=scn,
        gains=None,
        margin=1.05,
        target_names=("turner",),
        semi_axes=np.array([[300.0, 60.0, 40.0]]),
        predicted_entry_s=np.full(1, np.nan),
        provenance={},
    )
    fast, ref = SceneBuilder(ctx), SceneBuilder(ctx)
    rng = np.random.default_rng(3)
    for k in range(50):
        own = rng.normal(0, 1000, 10)
        targets = rng.normal(0, 1000, (1, 6))
        args = (k * 0.5, own, targets, np.array([True]), np.array([k % 2 == 0]), np.eye(3)[0])
        scene, tf = fast.encode(*args)
        s_obj, tf_obj = ref.update(*args)
        assert scene == s_obj.encode() and tf == tf_obj.encode()
        want = region_quaternion("velocity", targets[0, 3:])
        assert scene.count(_quaternion(want)) == 2  # the region and its margin shell
        # the quaternion turns the first axis onto the target's velocity
        x, y, z, w = want
        first = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w)]
        v = targets[0, 3:]
        np.testing.assert_allclose(first, v / np.linalg.norm(v), atol=1e-12)


def test_controller_fmu_flies_the_oriented_regions_as_the_built_in(tmp_path, trace):
    path = tmp_path / "oriented.yaml"
    path.write_text(_text("orientation: velocity"))
    built = build_controller_fmu(load_scenario(path), out_dir=tmp_path)
    runs = {}
    aligned = _text("orientation: axes")
    for label, text, over in (
        ("python", path.read_text(), {}),
        ("fmu", path.read_text(), {"controller.fmu": str(built.path)}),
        ("aligned", aligned, {}),
    ):
        obs = trace()
        scn = parse_scenario(text, path=path, overrides={"log.mcap": False, **over})
        run_scenario(scn, observers=[obs])
        runs[label] = obs.cmd[:-1]
    np.testing.assert_array_equal(runs["fmu"], runs["python"])
    assert np.max(np.abs(runs["python"] - runs["aligned"])) > 1e-3  # the orientation counted


def test_analyze_draws_the_oriented_regions(oriented_run, tmp_path):
    assert cosim_main(["analyze", str(oriented_run.log), "--out", str(tmp_path)]) == 0
    assert (tmp_path / "trace.png").stat().st_size > 0
