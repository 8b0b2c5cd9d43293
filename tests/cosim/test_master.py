"""The master loop on the in-process Python plant: order of calls, time, faults, data link."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from cosim.errors import RunError
from cosim.master import DataLink, Master, predicted_entries
from cosim.plantsys import python_plant
from cosim.run import run_scenario, scenario_gains
from cosim.scenario import load_scenario, parse_scenario

BASE = """
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [60, 0, 0]
targets:
  - name: ahead
    position_m: [3000, 0, 1000]
    velocity_mps: [-20, 0, 0]
    semi_axes_m: [300, 300, 150]
guidance: {mode: off}
simulation: {step_s: 0.05, duration_s: 5, start_s: 2}
log: {mcap: false}
"""


class Recorder:
    def __init__(self, stop_at=None):
        self.calls = []
        self.t = []
        self.k = []
        self.stop_at = stop_at
        self.master = None

    def simulation_initialized(self, ctx):
        self.calls.append("init")
        self.ctx = ctx

    def step_complete(self, rec):
        self.calls.append("step")
        self.t.append(rec.t)
        self.k.append(rec.k)
        if self.stop_at is not None and rec.k == self.stop_at:
            self.master.interrupted = True

    def simulation_finished(self, status, error):
        self.calls.append(("finished", status, error))


def _master(text, observers, **kw):
    scn = parse_scenario(text)
    plant = python_plant(scn)
    return scn, plant, Master(scn, plant, scenario_gains(scn), 1.0, observers, **kw)


def test_observers_see_every_step_with_exact_times():
    rec = Recorder()
    scn, _, master = _master(BASE, [rec])
    assert master.run() == "complete"
    assert rec.calls[0] == "init"
    assert rec.calls[-1] == ("finished", "complete", None)
    assert rec.calls.count("step") == scn.n_steps + 1
    assert rec.k == list(range(scn.n_steps + 1))
    # t = t0 + k*h exactly, never a running sum
    assert rec.t == [2.0 + k * 0.05 for k in range(scn.n_steps + 1)]


def test_straight_flight_with_guidance_off_is_exact():
    scn = parse_scenario(BASE)
    res = run_scenario(scn, plant=python_plant(scn), log=False)
    # no conflict within 5 s: min miss distance is at the end, along the straight line
    end = scn.position + scn.velocity * scn.duration_s
    tgt_end = scn.targets[0].position + scn.targets[0].velocity * scn.duration_s
    assert res.targets[0].time_of_min_miss_s == pytest.approx(7.0)
    expected = np.linalg.norm(end - tgt_end) - 300.0  # along the x axis, semi-axis a
    assert res.targets[0].min_miss_distance_m == pytest.approx(expected, rel=1e-9)
    assert res.path_deviation_m < 1e-6
    assert res.steps == 100


def test_predicted_entry_matches_closed_form():
    scn = parse_scenario(BASE)
    # closing speed 80 m/s, gap 3000 - 300 m, starting at t0 = 2 s
    np.testing.assert_allclose(predicted_entries(scn), [2.0 + 2700.0 / 80.0])


def test_paper_prediction_on_pairwise():
    scn = load_scenario("scenarios/two_targets.yaml")
    np.testing.assert_allclose(predicted_entries(scn), [95.6, 104.0], atol=0.05)


def test_plant_fault_stops_the_run_with_step_and_time():
    rec = Recorder()
    _scn, plant, master = _master(BASE, [rec])
    plant.slave.fail_at = 3.0
    with pytest.raises(RunError, match=r"doStep at t = 3\.000000 s"):
        master.run()
    assert rec.calls[-1][0:2] == ("finished", "failed")
    assert "injected fault" in rec.calls[-1][2]
    assert max(rec.t) < 3.0


def test_non_finite_output_is_caught():
    rec = Recorder()
    _scn, plant, master = _master(BASE, [rec])
    slave = plant.slave
    original = slave.read

    def bad_read():
        out = original()
        if slave.t >= 4.0 - 1e-9:
            out[1] = math.nan
        return out

    slave.read = bad_read
    with pytest.raises(RunError, match=r"non-finite outputs at step 40 \(t = 4\.000000 s\): y"):
        master.run()


def test_interrupt_flag_stops_at_a_step_boundary():
    rec = Recorder(stop_at=10)
    _scn, _, master = _master(BASE, [rec])
    rec.master = master
    assert master.run() == "interrupted"
    assert rec.k[-1] == 10
    assert rec.calls[-1] == ("finished", "interrupted", None)


def _datalink(rate_hz, latency_s, appear_s=0.0, extrapolate=False, range_m=None):
    data = yaml.safe_load(BASE)
    data["datalink"] = {"rate_hz": rate_hz, "latency_s": latency_s, "extrapolate": extrapolate}
    data["targets"][0]["appear_s"] = appear_s
    if range_m:
        data["guidance"]["range_m"] = range_m
    scn = parse_scenario(data)
    return scn, DataLink(scn)


def test_datalink_samples_and_delays_reports():
    scn, dl = _datalink(rate_hz=2, latency_s=0.2)  # every 10 steps, 4 steps late
    own = np.zeros(10)
    seen = []
    for k in range(30):
        t = scn.time(k)
        truth = np.array([[float(k), 0, 0, 0, 0, 0]])
        dl.update(k, t, own, truth)
        seen.append((bool(dl.known[0]), dl.out[0, 0]))
    assert [s[0] for s in seen[:4]] == [False] * 4
    assert seen[4] == (True, 0.0)  # sampled at k=0, delivered at k=4
    assert seen[13] == (True, 0.0)
    assert seen[14] == (True, 10.0)  # sampled at k=10, delivered at k=14
    assert seen[29] == (True, 20.0)


def test_datalink_appear_and_extrapolate():
    scn, dl = _datalink(rate_hz=1, latency_s=0.0, appear_s=3.0, extrapolate=True)
    own = np.zeros(10)
    for k in range(scn.n_steps + 1):
        t = scn.time(k)
        truth = np.array([[100.0 * t, 0, 0, 100.0, 0, 0]])
        dl.update(k, t, own, truth)
        if t < 3.0 - 1e-9:
            assert not dl.known[0]
        else:
            assert dl.known[0]
            assert dl.out[0, 0] == pytest.approx(100.0 * t)  # dead-reckoned exactly


def test_datalink_range_limit():
    _scn, dl = _datalink(rate_hz=None, latency_s=0.0, range_m=1000.0)
    truth = np.array([[1500.0, 0, 1000, 0, 0, 0]])
    own = np.zeros(10)
    own[2] = 1000.0
    dl.update(0, 2.0, own, truth)
    assert not dl.known[0]
    own[0] = 600.0
    dl.update(1, 2.05, own, truth)
    assert dl.known[0]
