"""The step kernel's clear guard (cosim.kernel.loop.CompiledSteps.arm_guard): while
guidance's answer stays the clear nominal, the kernel flies through the guidance steps
itself and the run records the decisions guide would have taken there, with their
causes. The oracle is the same run with the guard never armed: the log's messages are
the same, byte for byte (the /timing topic aside: wall clock), also with traces so short
that guarded stretches cross their boundaries and end on them."""

from __future__ import annotations

import pathlib

import pytest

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


def _run(scn, out: pathlib.Path, monkeypatch, guard: bool) -> tuple[pathlib.Path, int]:
    took = []
    real = CompiledSteps._guarded

    def counted(self, tr, last):
        took.append(self.kernel.guard.count)
        return real(self, tr, last)

    monkeypatch.setattr(CompiledSteps, "_guarded", counted)
    if not guard:
        monkeypatch.setattr(CompiledSteps, "arm_guard", lambda *args: False)
    res = run_scenario(scn, log_dir=out, progress=False)
    monkeypatch.undo()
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
