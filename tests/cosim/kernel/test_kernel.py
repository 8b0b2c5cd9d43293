"""The step loop (cosim.kernel): the compiled runs of held steps against the Python ones.

The kernel's tracker is checked against guidance.tracker.Tracker bit for bit on long
random sequences (with and without delay memory, integral action, the rate estimate);
whole runs of every scenario give the same log messages, byte for byte, with the kernel
and with COSIM_KERNEL=0, and with every step an event (no runs of held steps at all);
the kernel is used exactly when the run allows it, and refuses a library whose structs
are not the ones its views are generated from.
"""

from __future__ import annotations

import ctypes
import math
import pathlib
import random

import numpy as np
import pytest
from mcap.reader import make_reader

from cosim.kernel.binding import (
    TrackerConfig,
    TrackerState,
    load_kernel,
    load_state,
    store_state,
    tracker_config,
)
from cosim.observers import Pacer
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from guidance.design import design_gains
from guidance.gains import DesignSpec
from guidance.tracker import Tracker, reference_angles

SCENARIOS = pathlib.Path(__file__).resolve().parents[3] / "scenarios"
FLIGHT = pathlib.Path(__file__).resolve().parents[1] / "flight"
NAMES = sorted(p.stem for p in SCENARIOS.glob("*.yaml"))


def use_loop(monkeypatch, loop: str) -> None:
    """Make the next runs take the ``loop`` ("python" or "compiled")."""
    if loop == "python":
        monkeypatch.setenv("COSIM_KERNEL", "0")
    else:
        monkeypatch.delenv("COSIM_KERNEL", raising=False)


def kernel():
    lib, why = load_kernel()
    assert lib is not None, why  # the plant is built with the same compiler: it must load
    return lib


GAINS = {
    "plain": dict(tau=0.5, step=0.01, delay=0, spec=None),
    "delay memory": dict(tau=0.5, step=0.02, delay=2, spec=None),
    "integral": dict(
        tau=1.0,
        step=0.05,
        delay=1,
        spec=DesignSpec(heading_integral_time_s=20.0, flight_path_integral_time_s=20.0),
    ),
}


@pytest.mark.parametrize("shape", [True, False], ids=["rate estimate", "raw reference"])
@pytest.mark.parametrize("which", list(GAINS))
def test_the_c_tracker_is_the_python_tracker_bit_for_bit(which, shape):
    g = GAINS[which]
    gains = design_gains(
        g["tau"], g["tau"], g["step"], 120.0, spec=g["spec"], delay_steps=g["delay"]
    )
    py = Tracker(gains, math.radians(60), math.radians(45), shape_reference=shape)
    assert len(py.law_constants()["k_bank_d"]) == g["delay"]
    lib = kernel()
    cfg, state = TrackerConfig(), TrackerState()
    tracker_config(cfg, py)
    load_state(state, py)
    phi_c, theta_c = ctypes.c_double(), ctypes.c_double()
    rng = random.Random(f"{which} {shape}")
    d = [1.0, 0.2, -0.1]
    saturated = 0
    for i in range(40_000):
        r = rng.random()
        if r < 0.3:  # a sliding reference (a rotation), a wobble, or a jump
            d = [d[0] + 0.01 * d[1], d[1] - 0.01 * d[0], d[2] + rng.gauss(0, 0.003)]
        elif r < 0.32:
            d = [rng.gauss(0, 1), rng.gauss(0, 1), rng.gauss(0, 0.5)]
        elif r < 0.321:
            d = [0.0, 0.0, 1.0]  # vertical: the heading reference is kept
        x = (
            rng.uniform(-4, 4),
            rng.uniform(-0.9, 0.9),
            rng.uniform(-1.3, 1.3),
            rng.uniform(0, 200),
        )
        want = py.command(d, *x)
        psi_ref, gamma_ref = reference_angles(d)
        if psi_ref is None:
            psi_ref = state.psi_last if state.started else x[0]
        lib.cosim_tracker_command(
            ctypes.byref(cfg), ctypes.byref(state), psi_ref, gamma_ref, *x,
            ctypes.byref(phi_c), ctypes.byref(theta_c),
        )  # fmt: skip
        assert (phi_c.value, theta_c.value) == want, f"step {i}"
        saturated += abs(want[0]) >= math.radians(60) - 1e-12
    assert saturated > 100  # the limits were reached (the anti-windup branches ran)
    other = Tracker(gains, math.radians(60), math.radians(45), shape_reference=shape)
    store_state(state, other)
    assert other.snapshot() == py.snapshot()


def messages(path: pathlib.Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _, ch, m in make_reader(f).iter_messages()
            if ch.topic != "/timing"  # wall clock
        ]


def provenance_loop(path: pathlib.Path) -> str:
    """Which loop made the steps: the log's provenance (``step_loop``)."""
    from cosim.log.reader import read_log

    return read_log(path).metadata["provenance"]["step_loop"]


@pytest.mark.parametrize("name", NAMES)
def test_every_scenario_logs_the_same_bytes_with_and_without_the_kernel(
    name, tmp_path, monkeypatch
):
    path = SCENARIOS / f"{name}.yaml"
    logs = {}
    for loop in ("python", "compiled"):
        use_loop(monkeypatch, loop)
        res = run_scenario(path, log_dir=tmp_path / loop, progress=False)
        logs[loop] = pathlib.Path(res.log)
        assert provenance_loop(logs[loop]).startswith(loop)
    a, b = messages(logs["python"]), messages(logs["compiled"])
    assert len(a) == len(b) > 0
    assert a == b


@pytest.mark.parametrize(
    "path",
    [SCENARIOS / "two_targets.yaml", FLIGHT / "popup_crossing_link.yaml"],
    ids=["two_targets", "popup over a late link"],
)
def test_runs_of_held_steps_fly_as_every_step_an_event(path, tmp_path, monkeypatch):
    """The oracle of the events: a controller that does not say when it guides next
    makes every step an event (guidance asked and the data link updated at each); the
    runs of held steps between the events the built-in controller names, in C, give the
    same log bytes."""
    from cosim.controller.builtin import PythonController

    use_loop(monkeypatch, "compiled")
    held = run_scenario(path, log_dir=tmp_path / "held", progress=False)
    assert provenance_loop(pathlib.Path(held.log)) == "compiled"
    use_loop(monkeypatch, "python")
    monkeypatch.setattr(PythonController, "next_guidance", None)
    each = run_scenario(path, log_dir=tmp_path / "each", progress=False)
    assert messages(pathlib.Path(held.log)) == messages(pathlib.Path(each.log))


def test_guidance_off_one_run_of_held_steps_over_many_traces(tmp_path, monkeypatch):
    """Guidance off and an ideal link: one run of held steps from the start to the end,
    handed over to the log a trace (500 rows) at a time inside the run: the same log."""
    path = SCENARIOS / "pairwise.yaml"
    logs = {}
    for loop in ("python", "compiled"):
        use_loop(monkeypatch, loop)
        scn = parse_scenario(
            path.read_text(),
            path=path,
            overrides={"guidance.mode": "off", "simulation.duration_s": 23.45},
        )
        res = run_scenario(scn, log_dir=tmp_path / loop, progress=False)
        logs[loop] = pathlib.Path(res.log)
        assert provenance_loop(logs[loop]).startswith(loop)
    assert messages(logs["python"]) == messages(logs["compiled"])


def test_a_library_whose_structs_differ_from_the_views_is_refused(monkeypatch):
    """The C header and the ctypes views come from one table (cosim.kernel.structs); a
    library built from another (a stale cache) is never called."""
    from cosim.kernel import binding

    wider = type(
        "Stop", (ctypes.Structure,), {"_fields_": [*binding.Stop._fields_, ("x", ctypes.c_double)]}
    )
    monkeypatch.setitem(binding._VIEWS, "Stop", wider)
    binding._library.cache_clear()
    try:
        lib, why = binding._library()
        assert lib is None
        assert "Stop" in why and "stale" in why
    finally:
        binding._library.cache_clear()


def test_the_tracker_structs_are_the_tracker_tables():
    """Field for field, in order: the kernel's tracker structs are guidance.tracker's."""
    from cosim.kernel.binding import TrackerConfig, TrackerState
    from guidance.tracker import TRACKER_CONSTANTS, TRACKER_STATE

    for view, table in ((TrackerConfig, TRACKER_CONSTANTS), (TrackerState, TRACKER_STATE)):
        assert [f[0] for f in view._fields_] == [name for name, _ in table]
    gains = design_gains(0.5, 0.5, 0.02, 120.0, delay_steps=2)
    py = Tracker(gains, math.radians(60), math.radians(45))
    assert list(py.law_constants()) == [name for name, _ in TRACKER_CONSTANTS]
    assert len(py.snapshot()) == len(TRACKER_STATE)


def test_fmi3_plant_runs_compiled_and_flies_the_same(tmp_path, monkeypatch):
    path = SCENARIOS / "two_targets.yaml"
    logs = {}
    for loop in ("python", "compiled"):
        use_loop(monkeypatch, loop)
        scn = parse_scenario(path.read_text(), path=path, overrides={"plant.fmi_version": 3})
        res = run_scenario(scn, log_dir=tmp_path / loop, progress=False)
        logs[loop] = pathlib.Path(res.log)
    assert provenance_loop(logs["compiled"]) == "compiled"
    assert messages(logs["python"]) == messages(logs["compiled"])


def test_a_per_step_observer_takes_the_python_loop(tmp_path):
    res = run_scenario(
        SCENARIOS / "pairwise.yaml",
        log_dir=tmp_path,
        progress=False,
        observers=[_Every()],
    )
    assert provenance_loop(pathlib.Path(res.log)).startswith("python (a per-step observer")


def test_the_progress_bar_does_not_take_the_kernel_away(tmp_path):
    res = run_scenario(SCENARIOS / "pairwise.yaml", log_dir=tmp_path, progress=True)
    assert provenance_loop(pathlib.Path(res.log)) == "compiled"


def test_pacer_is_a_per_step_observer():
    assert hasattr(Pacer(1.0), "step_complete")


class _Every:
    def simulation_initialized(self, ctx) -> None:
        self.n = 0

    def step_complete(self, rec) -> None:
        self.n += 1

    def simulation_finished(self, status, error) -> None:
        pass


def test_interrupt_stops_the_compiled_loop_at_a_step_boundary():
    """The master's interrupted flag, set from a batch observer, ends the run between two
    runs of steps, where the Python loop ends it: the same steps, the same result."""
    from cosim.gains import scenario_gains
    from cosim.margins import scenario_margin
    from cosim.master import Master
    from cosim.slaves.factory import make_plant
    from cosim.summary import SummaryObserver

    path = SCENARIOS / "pairwise.yaml"
    scn = parse_scenario(path.read_text(), path=path, overrides={"log.mcap": False})
    results = {}
    for compiled in (False, True):
        summary, stopper = SummaryObserver(), _Stopper()
        master = Master(
            scn, make_plant(scn), scenario_gains(scn), scenario_margin(scn), [summary, stopper]
        )
        stopper.master = master
        master.compiled = compiled
        assert master.run() == "interrupted"
        assert (master.kernel is not None) == compiled
        results[compiled] = summary.result
    assert 999 <= results[True].steps < 1100
    a, b = results[False], results[True]
    assert (a.steps, a.path_deviation_m, a.targets) == (b.steps, b.path_deviation_m, b.targets)


class _Stopper:
    """A batch observer that asks the master to stop once 1,000 steps are done."""

    master = None

    def simulation_initialized(self, ctx) -> None:
        pass

    def steps_complete(self, trace) -> None:
        if trace.k0 + trace.n >= 1000:
            self.master.interrupted = True

    def simulation_finished(self, status, error) -> None:
        pass


def test_sweep_encounters_give_the_same_rows_with_and_without_the_kernel(monkeypatch):
    """Seeded encounters of every kind (pop-up targets: the data link reports a target
    only from its appear_s on), as a sweep worker runs them: identical table rows."""
    from cosim.studies.encounters import (
        KINDS,
        AssessHook,
        EncounterConfig,
        encounter_cases,
        generate_many,
    )
    from cosim.studies.runner import WorkerOptions, run_case

    encounters = generate_many(KINDS, 12, 4711, EncounterConfig(duration_s=60.0, step_s=0.02))
    options = WorkerOptions(hook=AssessHook())
    rows = {}
    for loop in ("python", "compiled"):
        use_loop(monkeypatch, loop)
        rows[loop] = [run_case(c, options) for c in encounter_cases(encounters)]
    for a, b in zip(rows["python"], rows["compiled"], strict=True):
        assert a.pop("wall_time_s") >= 0 and b.pop("wall_time_s") >= 0
        assert a == b


def test_the_look_ahead_flies_the_same_with_and_without_the_kernel(monkeypatch):
    """guidance.verify: plant at margin 1.0 on late detections (the look-ahead's own
    acceptance geometry): its fly-aheads, raised margins, raw-reference tries and held
    escape commands give identical table rows in both loops, and escapes were flown."""
    from cosim.studies.encounters import (
        KINDS,
        AssessHook,
        EncounterConfig,
        encounter_cases,
        generate_many,
    )
    from cosim.studies.runner import WorkerOptions, run_case

    cfg = EncounterConfig(
        duration_s=40.0, step_s=0.02, lead_s=(0.5, 8.0), cpa_fraction=(0.55, 0.75)
    )
    # encounters 21, 44 and 59 of this seed fly escape manoeuvres (held commands)
    encounters = [generate_many(KINDS, 60, 4711, cfg)[i] for i in (0, 3, 7, 21, 44, 59)]
    fixed = {"guidance.margin": 1.0, "guidance.verify": "plant"}
    options = WorkerOptions(hook=AssessHook())
    rows, held = {}, {}
    from cosim.lookahead.verify import Pilot

    real_hold = Pilot.hold_for

    def counting_hold(self, commands, steps):
        held[loop] = held.get(loop, 0) + 1
        return real_hold(self, commands, steps)

    monkeypatch.setattr(Pilot, "hold_for", counting_hold)
    from cosim.kernel.loop import CompiledSteps

    compiled_runs = []
    real_start = CompiledSteps.start

    def counting_start(self, known):
        compiled_runs.append(self)
        return real_start(self, known)

    monkeypatch.setattr(CompiledSteps, "start", counting_start)
    for loop in ("python", "compiled"):
        use_loop(monkeypatch, loop)
        rows[loop] = [run_case(c, options) for c in encounter_cases(encounters, fixed=fixed)]
    assert held.get("compiled", 0) > 0 and held["compiled"] == held["python"]
    assert len(compiled_runs) == len(encounters)  # the compiled runs were the kernel's
    for a, b in zip(rows["python"], rows["compiled"], strict=True):
        assert a.pop("wall_time_s") >= 0 and b.pop("wall_time_s") >= 0
        assert a == b


def test_datalink_first_step_at_appear_time():
    from cosim.master import DataLink

    path = SCENARIOS / "pairwise.yaml"
    for appear, want in ((0.0, 0), (0.01, 1), (0.015, 2), (1.0, 100), (0.3, 30)):
        scn = parse_scenario(path.read_text(), path=path, overrides={"targets[0].appear_s": appear})
        link = DataLink(scn)
        assert (link.instant and not link.ideal) or appear == 0.0
        k = link.appear_k[0]
        assert k == want
        t = scn.start_s + k * scn.step_s
        assert appear <= t + 1e-12
        assert k == 0 or not appear <= scn.start_s + (k - 1) * scn.step_s + 1e-12


def test_without_a_compiler_the_python_loop_runs_and_says_why(monkeypatch, tmp_path):
    from cosim.gains import scenario_gains
    from cosim.kernel import binding
    from cosim.margins import scenario_margin
    from cosim.master import Master
    from cosim.slaves.factory import make_plant
    from cosim.summary import SummaryObserver

    path = SCENARIOS / "pairwise.yaml"
    scn = parse_scenario(
        path.read_text(), path=path, overrides={"log.mcap": False, "simulation.duration_s": 5}
    )
    plant = make_plant(scn)  # built (or cached) with the real compiler
    monkeypatch.setenv("CC", "no-such-compiler-here")
    # a cold cache: a warm one holds a kernel, which runs without a compiler (issue 29)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cold"))
    binding._library.cache_clear()
    try:
        summary = SummaryObserver()
        master = Master(scn, plant, scenario_gains(scn), scenario_margin(scn), [summary])
        assert master.run() == "complete"
        assert master.kernel is None
        assert "the step kernel is not available" in master.loop_note
        assert "no-such-compiler-here" in master.loop_note
        assert summary.result.steps == 500
    finally:
        monkeypatch.delenv("CC")
        binding._library.cache_clear()


def test_a_second_trace_recorder_takes_the_python_loop(tmp_path):
    """Only the master's own recorder is filled by the kernel: a caller's TraceRecorder
    (a per-step observer) gets every step from the Python loop."""
    from cosim.observers import TraceRecorder

    class Count:
        def simulation_initialized(self, ctx) -> None:
            self.steps = 0

        def steps_complete(self, trace) -> None:
            self.steps += trace.n

        def simulation_finished(self, status, error) -> None:
            pass

    count = Count()
    res = run_scenario(
        SCENARIOS / "pairwise.yaml",
        log_dir=tmp_path,
        progress=False,
        observers=[TraceRecorder([count])],
    )
    assert provenance_loop(pathlib.Path(res.log)).startswith("python (a per-step observer")
    assert count.steps == res.steps + 1  # every step and the final state


def test_the_instant_link_shortcut_is_the_general_update():
    """Once every target has appeared, an instant link's update (no queue, no masks)
    leaves the link as the general path does, bit for bit, step after step."""
    from cosim.master import DataLink

    path = SCENARIOS / "two_targets.yaml"
    scn = parse_scenario(
        path.read_text(),
        path=path,
        overrides={"targets[0].appear_s": 0.5, "targets[1].appear_s": 1.23},
    )
    fast, slow = DataLink(scn), DataLink(scn)
    assert fast.instant and fast.all_known_k == 123
    slow.all_known_k = 10**9  # never the shortcut
    rng = np.random.default_rng(3)
    for k in range(200):
        t = scn.start_s + k * scn.step_s
        targets = rng.normal(size=(2, 6)) * 1000
        own = rng.normal(size=10)
        fast.update(k, t, own, targets)
        slow.update(k, t, own, targets)
        assert np.array_equal(fast.known, slow.known)
        assert fast.delivered_k == slow.delivered_k
        assert fast.out.tobytes() == slow.out.tobytes()
        assert fast.report_t.tobytes() == slow.report_t.tobytes()


def test_a_plant_for_another_scenario_is_refused_not_overrun():
    """A plant built for two targets flying a one-target scenario: the kernel would write
    two targets into one-target rows; it refuses (the Python loop fails too)."""
    from cosim.scenario import load_scenario
    from cosim.slaves.factory import make_plant

    plant = make_plant(load_scenario(SCENARIOS / "two_targets.yaml"))
    with pytest.raises(ValueError, match="the kernel writes"):
        run_scenario(SCENARIOS / "pairwise.yaml", plant=plant, log=False, progress=False)
