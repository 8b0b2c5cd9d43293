"""The master loop on the in-process Python plant: order of calls, time, faults, data link."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from cosim.errors import RunError
from cosim.gains import scenario_gains
from cosim.master import DataLink, Master
from cosim.observers import TRACE_ROWS
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario, predicted_entries
from cosim.slaves.python_plant import python_plant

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


class Batches:
    """A batch observer: keeps a copy of every trace it is handed."""

    def __init__(self):
        self.calls = []
        self.rows = []  # (k, t, own, targets, cmd, late_us) of every row handed over
        self.events = []

    def simulation_initialized(self, ctx):
        self.calls.append("init")

    def steps_complete(self, trace):
        self.calls.append(("batch", trace.k0, trace.n, trace.final))
        for i in range(trace.n):
            self.rows.append(
                (
                    trace.k0 + i,
                    float(trace.t[i]),
                    trace.own[i].copy(),
                    trace.targets[i].copy(),
                    trace.cmd[i].copy(),
                    float(trace.late_us[i]),
                )
            )
        self.events.extend((ev.k, ev.decision is None) for ev in trace.guidance)

    def simulation_finished(self, status, error):
        self.calls.append(("finished", status))


class Steps(Recorder):
    """A per-step observer that keeps the records, and marks late_us as a pacer would."""

    def __init__(self, stop_at=None):
        super().__init__(stop_at)
        self.records = []

    def step_complete(self, rec):
        rec.late_us = 1000.0 + rec.k
        self.records.append(
            (rec.k, rec.t, rec.own.copy(), rec.targets.copy(), (rec.phi_com, rec.theta_com))
        )
        super().step_complete(rec)


def test_batch_observers_get_every_step_once_in_order_as_the_records_were():
    text = BASE.replace("guidance: {mode: off}", "guidance: {mode: exact, rate_hz: 5}")
    # 2 TRACE_ROWS + 201 steps: three batches
    text = text.replace("duration_s: 5,", f"duration_s: {(2 * TRACE_ROWS + 200) * 0.05:g},")
    steps, batches = Steps(), Batches()
    scn, _, master = _master(text, [steps, batches])
    assert master.run() == "complete"
    n = scn.n_steps + 1
    assert [r[0] for r in batches.rows] == list(range(n))  # each step once, in order
    for (k, t, own, tg, cmd), (kb, tb, ownb, tgb, cmdb, late) in zip(
        steps.records, batches.rows, strict=True
    ):
        assert (k, t) == (kb, tb)
        np.testing.assert_array_equal(own, ownb)
        np.testing.assert_array_equal(tg, tgb)
        if k < n - 1:  # the final state has no command of its own
            assert tuple(cmdb) == cmd
        assert late == 1000.0 + k  # what the per-step observer before it wrote
    # handed over in full batches and a last, final one; then told the end once
    sizes = [c[2] for c in batches.calls if c[0] == "batch"]
    assert sizes == [TRACE_ROWS, TRACE_ROWS, n - 2 * TRACE_ROWS]
    assert [c[3] for c in batches.calls[1:-1]] == [False, False, True]
    assert batches.calls[0] == "init" and batches.calls[-1] == ("finished", "complete")
    # step 0 and every guidance update (5 Hz at 0.05 s steps: every 4 steps, not the final)
    assert [k for k, _ in batches.events] == list(range(0, n - 1, 4))


def test_a_fault_hands_over_the_steps_completed_before_it():
    batches = Batches()
    _scn, plant, master = _master(BASE, [batches])
    plant.slave.fail_at = 3.0
    with pytest.raises(RunError):
        master.run()
    ks = [r[0] for r in batches.rows]
    assert ks == list(range(len(ks))) and 2.0 + ks[-1] * 0.05 < 3.0 <= 2.0 + (ks[-1] + 1) * 0.05
    assert batches.calls[-1] == ("finished", "failed")


def test_an_interrupt_after_a_step_keeps_that_step_for_batch_observers():
    steps, batches = Steps(stop_at=10), Batches()
    _scn, _, master = _master(BASE, [batches, steps])
    steps.master = master
    assert master.run() == "interrupted"
    assert [r[0] for r in batches.rows] == list(range(11))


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


@pytest.mark.parametrize("extrapolate", [False, True])
def test_the_instant_link_before_every_target_appeared_is_the_general_path(extrapolate):
    """Sampled every step, no latency, no range, targets appearing one after another:
    the instant link's shortcuts leave it in the general path's state at every step,
    to the bit (the general path is run by a twin told the link is not instant)."""
    data = yaml.safe_load(BASE)
    data["datalink"] = {"extrapolate": extrapolate}
    second = dict(data["targets"][0], name="second", appear_s=2.37)  # the run starts at 2 s
    data["targets"][0]["appear_s"] = 2.12
    data["targets"].append(second)
    scn = parse_scenario(data)
    fast, general = DataLink(scn), DataLink(scn)
    assert fast.instant and not fast.ideal
    general.instant = False
    rng = np.random.default_rng(4)
    own = np.zeros(10)
    for k in range(40):
        t = scn.time(k)
        truth = rng.normal(0.0, 300.0, (2, 6))
        truth[0, 0], truth[0, 3] = -0.0, 5.0  # dead-reckoned by 0 s: -0.0 + 0.0 is +0.0
        for link in (fast, general):
            link.update(k, t, own, truth)
        assert fast.known.tolist() == general.known.tolist()
        assert fast.delivered_k == general.delivered_k
        for name in ("out", "reports", "report_t"):
            a, b = getattr(fast, name), getattr(general, name)
            assert np.array_equal(a, b, equal_nan=True), (k, name)
            assert np.array_equal(np.signbit(a), np.signbit(b)), (k, name)
    assert fast.known.all()
