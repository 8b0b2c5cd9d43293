"""The step kernel's guard (cosim.kernel.loop.CompiledSteps.arm_guard): while
guidance's answer is one the kernel decides (clear, or exact mode's compiled fast paths
inside the flight-path envelope), the kernel flies through the guidance steps itself
and the run records the decisions guide would have taken there, with their causes. The
oracle is the same run with the guard never armed: the log's messages are the same,
byte for byte (the /timing topic aside: wall clock), also with traces so short that
guarded stretches cross their boundaries and end on them."""

from __future__ import annotations

import math
import pathlib

import pytest

import cosim.controller.builtin
import cosim.kernel.loop
import cosim.master
from cosim.kernel.loop import CompiledSteps
from cosim.run import run_scenario
from cosim.scenario import parse_scenario

from .test_kernel import SCENARIOS, messages, provenance_loop, use_loop


def _scenario(name: str, overrides: dict):
    path = SCENARIOS / f"{name}.yaml"
    return parse_scenario(path.read_text(), path=path, overrides=overrides or None)


#: (scenario, overrides): links that pass the truth, one target and more; each run ends
#: some 15 s after its last closest approach (clear again by then)
_END = {"simulation.duration_s": 115.0}
CASES = {
    "pairwise": ("pairwise", _END),  # every target known from the start
    # the conflict seen beyond the look-ahead first: clear answers with entry times
    "short look-ahead": ("pairwise", {**_END, "guidance.look_ahead_s": 20.0}),
    "two targets": (  # more than one: the compiled conflict test
        "two_targets",
        {"simulation.duration_s": 130.0, "guidance.look_ahead_s": 20.0},
    ),
    "crossing": ("crossing", {"ownship.goal_m": None}),  # a fixed nominal
    "late target, dead-reckoned": (
        "pairwise",
        {**_END, "targets[0].appear_s": 30.0, "datalink.extrapolate": True},
    ),
    "late target, as sampled": (
        "pairwise",
        {**_END, "targets[0].appear_s": 30.0, "datalink.extrapolate": False},
    ),
}


def _run(scn, out: pathlib.Path, monkeypatch, guard: bool, avoided: list | None = None):
    """``(log, decisions the guard took)``; ``avoided`` gets the avoiding ones' count."""
    took, avoiding = [], []
    real = CompiledSteps._guarded

    def counted(self, tr, last):
        count = self.kernel.guard.count
        took.append(count)
        avoiding.append(int((self._guard[3][:count, 1] == 1.0).sum()))
        return real(self, tr, last)

    monkeypatch.setattr(CompiledSteps, "_guarded", counted)
    if not guard:
        monkeypatch.setattr(CompiledSteps, "arm_guard", lambda *args: False)
    res = run_scenario(scn, log_dir=out, progress=False)
    monkeypatch.undo()
    if avoided is not None:
        avoided.append(sum(avoiding))
    return pathlib.Path(res.log), sum(took)


# on the runs' own traces of 1,000 rows, and two cases whose clear stretches end in an
# avoidance on traces of 37 rows too (stretches that cross trace boundaries and end on
# them; every batch costs the log, so the rest stay at 1,000)
TRACES = [(case, 1000) for case in CASES] + [
    ("short look-ahead", 37),
    ("late target, dead-reckoned", 37),
]


@pytest.mark.parametrize("case, rows", TRACES, ids=lambda x: str(x))
def test_the_guarded_run_logs_what_guidance_decides_step_by_step(case, rows, tmp_path, monkeypatch):
    scn = _scenario(*CASES[case])
    logs = {}
    for guard in (True, False):
        use_loop(monkeypatch, "compiled")
        monkeypatch.setattr(cosim.master, "TRACE_ROWS", rows)
        logs[guard] = _run(scn, tmp_path / str(guard), monkeypatch, guard)
    (guarded, took), (plain, none) = logs[True], logs[False]
    assert provenance_loop(guarded) == provenance_loop(plain) == "compiled"
    assert took > 0 and none == 0  # the guard took decisions, and only where armed
    assert messages(guarded) == messages(plain)


#: avoiding: the guard decides the avoiding steps (one target: one_target's compiled
#: curve search; more: the compiled resolution) as well as the clear ones; where the
#: answer leaves the flight-path envelope (a pitch limit just above the nominal's 35.9
#: deg descent) Python decides
AVOIDING = {
    "pairwise": ("pairwise", _END),
    "envelope binds": ("pairwise", {**_END, "ownship.pitch_limit_deg": 36.5}),
    "crossing": ("crossing", {"ownship.goal_m": None}),
    # more targets: the compiled resolution, on every target and on those known so far
    "two targets": ("two_targets", {"simulation.duration_s": 130.0}),
    "two targets, one late": (
        "two_targets",
        {"simulation.duration_s": 130.0, "targets[1].appear_s": 20.0},
    ),
}


@pytest.mark.parametrize("case", AVOIDING)
def test_the_guard_decides_avoiding_steps_as_guidance_does(case, tmp_path, monkeypatch):
    """The same log with and without the guard; nearly every avoiding step is the
    guard's (the unguarded run's Python decisions counted against the guard's). The
    late target's runs have traces of 37 rows: the reference the guard changed carries
    over from one call into the kernel to the next."""
    scn = _scenario(*AVOIDING[case])
    rows = 37 if "late" in case else cosim.master.TRACE_ROWS
    avoided, python = [], []
    real_guide = cosim.controller.builtin.PythonController.guide

    def guide(self, *args):
        upd = real_guide(self, *args)
        if upd is not None and upd.decision is not None and upd.decision.status == "avoiding":
            python.append(upd.decision.direction[2])
        return upd

    def patch():  # _run undoes every patch when it returns
        use_loop(monkeypatch, "compiled")
        monkeypatch.setattr(cosim.master, "TRACE_ROWS", rows)
        monkeypatch.setattr(cosim.controller.builtin.PythonController, "guide", guide)

    patch()
    guarded, _ = _run(scn, tmp_path / "g", monkeypatch, True, avoided)
    in_python = len(python)
    patch()
    plain, _ = _run(scn, tmp_path / "p", monkeypatch, False)
    assert messages(guarded) == messages(plain)
    assert avoided[0] > 0.9 * (len(python) - in_python)  # nearly every avoiding step
    if case == "envelope binds":  # Python decided where the answer is on the envelope
        edge = [z for z in python[:in_python] if abs(abs(math.asin(z)) - math.radians(36.5)) < 1e-9]
        assert edge


@pytest.mark.parametrize(
    "name, overrides",
    [
        ("pairwise", {"datalink.rate_hz": 5.0, "datalink.latency_s": 0.2}),
        ("crossing", {}),
        ("pairwise", {"guidance.verify": "model"}),
    ],
    ids=["a sampled, late link", "a goal", "a look-ahead to fly"],
)
def test_no_guard_where_guidance_does_more_than_the_conflict_test(
    name, overrides, tmp_path, monkeypatch
):
    """Where a guidance step may answer otherwise than by the nominal direction's
    conflict test on the plant's outputs, every guidance step goes back to Python."""
    use_loop(monkeypatch, "compiled")
    _, took = _run(_scenario(name, overrides), tmp_path, monkeypatch, guard=True)
    assert took == 0


class _Decisions:
    """A batch observer that reads every guidance event (no ``reads_guidance``)."""

    def __init__(self) -> None:
        self.seen: list[tuple] = []

    def simulation_initialized(self, ctx) -> None:
        pass

    def steps_complete(self, trace) -> None:
        for ev in trace.guidance:
            d = ev.decision
            self.seen.append(
                (ev.k, ev.cause, None if d is None else (d.status, repr(d.t_entry_s.tolist())))
            )

    def simulation_finished(self, status, error) -> None:
        pass


def test_an_observer_that_reads_the_events_gets_every_decision(monkeypatch):
    """Without a log, a run's own observers read no guidance event, and the guard builds
    none; an observer that does not say it reads none gets every one, as guide takes
    them, and the results are the same either way."""
    from cosim.run import run_scenario as run

    scn = _scenario("pairwise", {"guidance.look_ahead_s": 20.0, "log.mcap": False})
    use_loop(monkeypatch, "compiled")
    results, seen = {}, {}
    for guard in (True, False):
        if not guard:
            monkeypatch.setattr(CompiledSteps, "arm_guard", lambda *args: False)
        watch = _Decisions()
        results[guard] = run(scn, progress=False, observers=[watch])
        bare = run(scn, progress=False)  # only the run's own observers
        seen[guard] = watch.seen
        assert bare.targets == results[guard].targets
    assert seen[True] == seen[False]
    assert len(seen[True]) > 100  # every guidance step that knew the target
    assert results[True].targets == results[False].targets


@pytest.mark.parametrize("case", ["pairwise", "two targets"])
def test_a_workspace_too_small_is_grown_at_the_next_arm(case, tmp_path, monkeypatch):
    """The guard's first workspace holds 1,000 doubles, too few for any curve search:
    the first avoiding step goes back to Python, the next arm brings the workspace that
    step needed, and the guard decides the later ones; the log is the unguarded run's."""
    scn = _scenario(*AVOIDING[case])
    avoided = []
    use_loop(monkeypatch, "compiled")
    monkeypatch.setattr(cosim.kernel.loop, "GUARD_WORK", 1000)
    guarded, _ = _run(scn, tmp_path / "g", monkeypatch, True, avoided)
    use_loop(monkeypatch, "compiled")
    plain, _ = _run(scn, tmp_path / "p", monkeypatch, False)
    assert messages(guarded) == messages(plain)
    assert avoided[0] > 100


def test_a_study_of_random_encounters_has_the_same_rows_with_and_without_the_guard(
    monkeypatch,
):
    """40 generated encounters of every kind (one to four targets, late targets, the own
    UAV inside a margin), as a study's worker flies them: every row the same to the bit
    with the guard and with every guidance step decided in Python, and most guidance
    steps the guard's."""
    from cosim.studies.encounters import (
        AssessMetricsHook,
        EncounterConfig,
        encounter_cases,
        generate_many,
        parse_kinds,
    )
    from cosim.studies.runner import WorkerOptions, prebuild_plants, run_case

    cfg = EncounterConfig(duration_s=120.0, step_s=0.02)
    encs = generate_many(parse_kinds("mixed"), 40, 3, cfg)
    cases = encounter_cases(encs, fixed={"guidance.margin": "auto"}, axes=[])
    use_loop(monkeypatch, "compiled")
    options = WorkerOptions(fmu_paths=prebuild_plants(cases), hook=AssessMetricsHook())
    took = []
    real = CompiledSteps._guarded

    def counted(self, tr, last):
        took.append(self.kernel.guard.count)
        return real(self, tr, last)

    monkeypatch.setattr(CompiledSteps, "_guarded", counted)
    decided = []  # the guidance steps Python decided
    real_guide = cosim.controller.builtin.PythonController.guide

    def guide(self, *args):
        upd = real_guide(self, *args)
        decided.append(upd is not None and upd.decision is not None)
        return upd

    monkeypatch.setattr(cosim.controller.builtin.PythonController, "guide", guide)
    rows, in_python = {}, {}
    for guard in (True, False):
        if not guard:
            monkeypatch.setattr(CompiledSteps, "arm_guard", lambda *args: False)
        decided.clear()
        rows[guard] = [run_case(c, options) for c in cases]
        in_python[guard] = sum(decided)
        for r in rows[guard]:
            r.pop("wall_time_s")
    assert rows[True] == rows[False]
    assert all(r["status"] == "ok" for r in rows[True])
    assert in_python[True] + sum(took) == in_python[False]  # every step decided once
    assert sum(took) > 0.9 * in_python[False]
