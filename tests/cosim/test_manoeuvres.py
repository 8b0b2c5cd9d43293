"""targets[].manoeuvres: the scenario key, its checks, and a run through the compiled loop
with the log, the summary and ``cosim analyze`` (the FMU's side: tests/plant)."""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest
from mcap.reader import make_reader

from cosim.cli import main as cosim_main
from cosim.errors import InputError
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from cosim.slaves.python_plant import python_plant
from plant.model import TargetMotion

ROOT = pathlib.Path(__file__).resolve().parents[2]
TURNING = ROOT / "scenarios" / "turning_intruder.yaml"

BASE = """
ownship: {position_m: [0, 0, 1000], velocity_mps: [60, 0, 0]}
targets:
  - name: t1
    position_m: [5000, 1500, 1000]
    velocity_mps: [-40, 0, 0]
    semi_axes_m: [300, 300, 150]
    manoeuvres: MANOEUVRES
simulation: {step_s: 0.05, duration_s: 60}
"""


def _scenario(manoeuvres: str, **extra):
    return parse_scenario(BASE.replace("MANOEUVRES", manoeuvres), overrides=extra or None)


def test_the_yaml_in_si():
    scn = _scenario("[{at_s: 4, turn_rate_dps: 3, vertical_rate_mps: -2}, {at_s: 9.5}]")
    (m1, m2) = scn.targets[0].manoeuvres
    assert (m1.at_s, m1.turn_rate, m1.vertical_rate, m1.accel) == (4.0, math.radians(3), -2, 0)
    assert (m2.at_s, m2.turn_rate, m2.vertical_rate, m2.accel) == (9.5, 0.0, 0.0, 0.0)
    assert _scenario("[]").targets[0].manoeuvres == ()


@pytest.mark.parametrize(
    ("manoeuvres", "extra", "message"),
    [
        ("[{at_s: 5}, {at_s: 5}]", {}, r"times must increase: at_s = 5 s follows at_s = 5 s"),
        ("[{at_s: 1, turn_rate: 3}]", {}, r"turn_rate.*(unknown|Extra)"),
        ("[{at_s: 1, turn_rate_dps: 400}]", {}, r"turn_rate_dps"),
        ("[" + ", ".join(f"{{at_s: {i}}}" for i in range(9)) + "]", {}, r"at most 8"),
        ("[{at_s: 1, accel_mps2: 1}]", {}, r"reaches 99\.\d m/s, not below the own speed 60"),
        ("[{at_s: 1, accel_mps2: -1}]", {}, r"horizontal speed below zero"),
        ("[{at_s: 1, vertical_rate_mps: 50}]", {}, r"reaches 64\.0 m/s"),
        ("[{at_s: 1}]", {"simulation.start_s": 2.0}, r"before simulation.start_s = 2 s"),
    ],
)
def test_bad_manoeuvres_are_input_errors(manoeuvres, extra, message):
    with pytest.raises(InputError, match=message) as err:
        _scenario(manoeuvres, **extra)
    assert "manoeuvres" in str(err.value)


def test_manoeuvres_need_the_builtin_plant(tmp_path):
    text = BASE.replace("MANOEUVRES", "[{at_s: 1, turn_rate_dps: 2}]")
    text += "plant: {fmu: other.fmu}\n"
    with pytest.raises(InputError, match=r"flown by the built-in plant's targets"):
        parse_scenario(text)


def test_a_turning_intruder_flies_the_compiled_loop_and_the_log_holds_its_turn(tmp_path):
    scn = load_scenario(TURNING)
    res = run_scenario(scn, log_dir=tmp_path)
    assert res.status == "complete"
    log = read_log(res.log)
    assert log.metadata["provenance"]["step_loop"] == "compiled"
    # the logged target is the model's manoeuvring target
    tgt = scn.targets[0]
    motion = TargetMotion(
        tgt.position,
        tgt.velocity,
        tgt.manoeuvres,
        start_s=scn.start_s,
        max_substep=scn.max_substep_s,
    )
    want = [motion.outputs(scn.start_s)]
    for k in range(scn.n_steps):
        motion.step(scn.time(k), scn.step_s)
        want.append(motion.outputs(scn.time(k + 1)))
    want = np.array(want)
    pos = log.target_pos[:, 0]
    assert len(pos) == len(want)
    np.testing.assert_allclose(pos, want[:, :3], rtol=0, atol=1e-9)
    heading = np.degrees(np.arctan2(want[:, 4], want[:, 3]))
    assert heading[0] == 180.0 and heading[-1] == pytest.approx(-135.0, abs=1e-9)
    # the summary, and cosim analyze from the log alone, agree
    assert res.targets[0].min_miss_distance_m > 0
    out = tmp_path / "analysis"
    args = ["analyze", str(res.log), "--out", str(out), "--json", str(out / "a.json")]
    assert cosim_main(args) == 0
    (again,) = json.loads((out / "a.json").read_text())["targets"]
    assert again["min_miss_distance_m"] == res.targets[0].min_miss_distance_m
    assert list(out.glob("*.png"))
    # the scene topic is written as for any target
    with open(res.log, "rb") as f:
        summary = make_reader(f).get_summary()
    scene = [c.id for c in summary.channels.values() if c.topic == "/scene"]
    assert scene and summary.statistics.channel_message_counts[scene[0]] > 10


def test_the_python_plant_flies_the_manoeuvres_as_the_fmu():
    scn = _scenario("[{at_s: 3.02, turn_rate_dps: -4, accel_mps2: 0.5}, {at_s: 20}]")
    a = run_scenario(scn, log=False)
    b = run_scenario(scn, log=False, plant=python_plant(scn))
    (ta,), (tb,) = a.targets, b.targets
    assert tb.min_miss_distance_m == pytest.approx(ta.min_miss_distance_m, abs=1e-9)
    assert tb.time_of_min_miss_s == ta.time_of_min_miss_s


# --------------------------------------------------------------------------- recorded tracks

TRACKED = """
ownship: {position_m: [0, 0, 1000], velocity_mps: [60, 0, 0]}
targets:
  - name: recorded
    track: TRACK
    semi_axes_m: [300, 300, 150]
simulation: {step_s: 0.05, duration_s: 40}
"""


def _write_track(folder: pathlib.Path, velocity: bool = False, name="track.csv") -> np.ndarray:
    """A recorded arc: 40 m/s on a 1.2 km circle, sampled at 0.5 s from -1 s to 41 s."""
    t = np.arange(-1.0, 41.01, 0.5)
    a = math.pi + 40.0 / 1200.0 * t
    x, y = 3000 + 1200 * np.cos(a), 1200 + 1200 * np.sin(a)
    z = 1000 - 0.5 * t
    cols = [t, x, y, z]
    header = "t_s,x_m,y_m,z_m"
    if velocity:
        cols += [-40 * np.sin(a), 40 * np.cos(a), np.full_like(t, -0.5)]
        header += ",vx_mps,vy_mps,vz_mps"
    d = np.column_stack(cols)
    lines = [header] + [",".join(repr(float(v)) for v in row) for row in d]
    (folder / name).write_text("\n".join(lines) + "\n")
    return d


@pytest.mark.parametrize("velocity", [False, True])
def test_a_track_target_reproduces_its_samples_in_the_log(tmp_path, velocity):
    """Acceptance: the logged target is at each sample (1e-9 m); the path in YAML is
    relative to the scenario file; `cosim analyze` reads the track from the log."""
    (tmp_path / "data").mkdir()
    samples = _write_track(tmp_path / "data", velocity)
    yaml_path = tmp_path / "s.yaml"
    yaml_path.write_text(TRACKED.replace("TRACK", "data/track.csv"))
    scn = load_scenario(yaml_path)
    tgt = scn.targets[0]
    np.testing.assert_allclose(tgt.position, samples[2, 1:4], atol=1e-9)  # t = 0
    res = run_scenario(scn, log_dir=tmp_path / "logs")
    assert res.status == "complete"
    log = read_log(res.log)
    assert log.metadata["provenance"]["step_loop"] == "compiled"
    pos = log.target_pos[:, 0]
    for row in samples[2:-2]:  # the samples inside the run, every 10th step
        k = round(row[0] / 0.05)
        assert abs(log.t[k] - row[0]) < 1e-9
        np.testing.assert_allclose(pos[k], row[1:4], rtol=0, atol=1e-9)
    out = tmp_path / "analysis"
    args = ["analyze", str(res.log), "--out", str(out), "--json", str(out / "a.json")]
    (tmp_path / "data" / "track.csv").unlink()  # the log alone
    assert cosim_main(args) == 0
    (again,) = json.loads((out / "a.json").read_text())["targets"]
    assert again["min_miss_distance_m"] == res.targets[0].min_miss_distance_m
    # the Python plant flies the same track
    b = run_scenario(scn, log=False, plant=python_plant(scn))
    assert b.targets[0].min_miss_distance_m == pytest.approx(
        res.targets[0].min_miss_distance_m, abs=1e-9
    )


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("t_s,x_m,y_m\n0,1,2\n", r"track.csv:1: the header must name the columns t_s, x_m"),
        ("t_s,x_m,y_m,z_m,vx_mps\n", r"optionally all of vx_mps, vy_mps, vz_mps"),
        ("t_s,x_m,y_m,z_m\n-1,0,0,0\n50,1,abc,0\n", r"track.csv:3: 'abc' is not a number"),
        ("t_s,x_m,y_m,z_m\n-1,0,0,0\n5,0,0,0\n5,1,0,0\n", r"track.csv:4: t_s = 5 s does not"),
        ("t_s,x_m,y_m,z_m\n-1,0,0,0\n50,1,0\n", r"track.csv:3: 3 values, the header has 4"),
        ("t_s,x_m,y_m,z_m\n-1,0,0,0\n", r"at least two samples"),
        ("t_s,x_m,y_m,z_m\n0,0,0,0\n20,1,0,0\n", r"covers t = 0 .. 20 s; the run needs 0 .. 40"),
        ("t_s,x_m,y_m,z_m\n0,0,0,0\n40,4000,0,0\n", r"reaches 100.0 m/s, not below"),
        ("", r"the track is empty"),
    ],
)
def test_bad_track_files_are_input_errors_naming_file_and_line(tmp_path, text, message):
    (tmp_path / "track.csv").write_text(text)
    yaml_path = tmp_path / "s.yaml"
    yaml_path.write_text(TRACKED.replace("TRACK", "track.csv"))
    with pytest.raises(InputError, match=message) as err:
        load_scenario(yaml_path)
    assert str(yaml_path) in str(err.value) and "targets[0].track (recorded)" in str(err.value)


def test_track_keys_are_checked(tmp_path):
    yaml_path = tmp_path / "s.yaml"
    yaml_path.write_text(TRACKED.replace("TRACK", "missing.csv"))
    with pytest.raises(InputError, match=r"cannot read the track .*missing.csv"):
        load_scenario(yaml_path)
    _write_track(tmp_path)
    both = TRACKED.replace("TRACK", "track.csv").replace(
        "    semi_axes_m", "    position_m: [1, 2, 3]\n    semi_axes_m"
    )
    with pytest.raises(InputError, match=r"give track or position_m, not both"):
        parse_scenario(both, path=yaml_path)
    neither = TRACKED.replace("    track: TRACK\n", "")
    with pytest.raises(InputError, match=r"position_m is required \(or a track"):
        parse_scenario(neither)
