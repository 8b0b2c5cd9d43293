"""What observers see, and the observers every run can use.

An observer is told about the run and must not change it: ``simulation_initialized``
with the :class:`RunContext`, ``step_complete`` with each step's :class:`StepRecord`,
``simulation_finished`` with the status. Batch observers (the log, the summary) get
``steps_complete(trace)`` instead: a :class:`TraceRecorder` copies each step into the
rows of a :class:`Trace` and hands them the filled trace every ``TRACE_ROWS`` steps and
at the end. :class:`Pacer` (``--realtime``) is a per-step observer, :class:`ProgressObserver`
a batch one.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

import guidance
from cosim import regions
from cosim.errors import InputError
from cosim.scenario import Scenario

__all__ = [
    "PACED_BATCH_S",
    "PHASES",
    "TRACE_ROWS",
    "BatchObserver",
    "GuidanceEvent",
    "Observer",
    "Pacer",
    "ProgressObserver",
    "RunContext",
    "StepRecord",
    "Trace",
    "TraceRecorder",
]

PHASES = ("read", "datalink", "guidance", "tracker", "fmu", "observers")


@dataclass
class StepRecord:
    """What one step did. One instance is reused for every step: copy what you keep."""

    k: int
    t: float
    own: np.ndarray  # (10,) x, y, z, vx, vy, vz, psi, theta, phi, V_H at t
    targets: np.ndarray  # (N, 6) true target states at t
    known: np.ndarray  # (N,) bool: guidance knows the target at t
    reports: np.ndarray  # (N, 6) what guidance uses for each target
    phi_com: float = 0.0
    theta_com: float = 0.0
    direction: np.ndarray = field(default_factory=lambda: np.zeros(3))
    decision: guidance.Decision | None = None  # set on steps where guidance ran
    cause: str = ""  # why the command may have changed (kernel.loop.decision_cause)
    # cosim.lookahead.verify.VerifyReport on steps that verified a plan
    verify: object | None = None
    # guidance.prediction.TargetPicture on guidance steps of a link with uncertainty
    picture: object | None = None
    timing_ns: np.ndarray = field(default_factory=lambda: np.zeros(len(PHASES), np.int64))
    late_us: float = 0.0  # with --realtime: how far the step ended behind the wall clock
    final: bool = False


@dataclass(frozen=True)
class RunContext:
    """What observers learn before the first step."""

    scenario: Scenario
    gains: object
    margin: float
    target_names: tuple[str, ...]
    semi_axes: np.ndarray  # (N, 3) true semi-axes
    predicted_entry_s: np.ndarray  # (N,) along the unmodified straight path, nan if none
    provenance: dict[str, str]
    # why there are no guidance decisions to log (a controller FMU without guidance
    # outputs); None: the controller reports its decisions
    guidance_note: str | None = None
    verify: str = "off"  # the look-ahead flown: plant | model | off (cosim.lookahead.verify)
    notes: tuple[str, ...] = ()  # what the run chose differently from the scenario, and why
    # which loop made the steps: "compiled" (cosim.kernel) or "python (<why>)"
    step_loop: str = "python"
    # exact-mode guidance: "compiled" (cosim.kernel.exact) or "numpy"
    exact_kernel: str = "numpy"


class Observer(Protocol):
    """Told about the run; must not change it."""

    def simulation_initialized(self, ctx: RunContext) -> None: ...
    def step_complete(self, rec: StepRecord) -> None: ...
    def simulation_finished(self, status: str, error: str | None) -> None: ...


class BatchObserver(Protocol):
    """Told about the run in batches of steps (see `TraceRecorder`); must not change it.

    An observer that never reads ``trace.guidance`` may say so with a class attribute
    ``reads_guidance = False``: when none of a run's batch observers reads it, the
    compiled loop's guard builds no events for the guidance steps it decided (only the
    log records them; the controller gets the last). Without the attribute an observer
    gets every event."""

    def simulation_initialized(self, ctx: RunContext) -> None: ...
    def steps_complete(self, trace: Trace) -> None: ...
    def simulation_finished(self, status: str, error: str | None) -> None: ...


#: Steps a Trace holds before it is handed over. Each hand-over costs the batch
#: observers a fixed amount (numpy calls, the compiled loop's return to Python), so
#: fewer, larger batches are faster; at this size the log is flushed with every batch
#: (`cosim.log.writer.McapObserver`'s ``flush_every``), as it was every other batch of
#: 500, so its chunks and what a killed run leaves are the same.
TRACE_ROWS = 1000
#: Wall-clock seconds of steps a paced run's batch holds at most (``--realtime``).
PACED_BATCH_S = 5.0


@dataclass
class GuidanceEvent:
    """A step with a guidance decision, or step 0 (what guidance was told and chose)."""

    k: int
    t: float
    decision: guidance.Decision | None
    direction: np.ndarray  # (3,) desired unit direction from this step on
    known: np.ndarray  # (N,) bool: targets guidance knew at this step
    cause: str = ""  # why the command may have changed (kernel.loop.decision_cause)
    verify: object | None = None  # cosim.lookahead.verify.VerifyReport when verified
    picture: object | None = None  # guidance.prediction.TargetPicture (link uncertainty)


class Trace:
    """Consecutive steps ``k0 .. k0 + n - 1`` of a run, one row each.

    The arrays are reused for the next batch: copy what you keep. ``late_us`` is what the
    per-step observers (the pacer) left in the record; ``timing_ns`` the step's phases as
    in `StepRecord`. ``final`` is true when the last row is the final state (k = n).
    """

    def __init__(self, rows: int, n_targets: int) -> None:
        self.rows = rows
        self.k0 = 0
        self.n = 0
        self.final = False
        self.t = np.empty(rows)
        self.own = np.empty((rows, 10))
        self.targets = np.empty((rows, n_targets, 6))
        self.known = np.empty((rows, n_targets), bool)
        self.cmd = np.empty((rows, 2))  # phi_com, theta_com held over the step (rad)
        self.timing_ns = np.empty((rows, len(PHASES)), np.int64)
        self.late_us = np.zeros(rows)
        self.guidance: list[GuidanceEvent] = []

    def miss_distances(self, semi_axes: np.ndarray, targets=()) -> np.ndarray:
        """``(n, N)`` signed miss distance of each row's own position to each target's
        ellipsoid with ``semi_axes`` (N, 3) (`guidance.miss_distance`), m, for the log (the
        summary solves only near each minimum, `guidance.miss_near_minimum`).
        ``targets`` (the scenario's) orient the regions (cosim.regions; default:
        aligned)."""
        n = self.n
        own = self.own[:n, None, :3]
        rot = self.rotations(targets)
        d = guidance.miss_distance(own, self.targets[:n, :, :3], semi_axes, rot)
        return np.asarray(d, float).reshape(n, -1)

    def rotations(self, targets) -> np.ndarray | None:
        """``(n, N, 3, 3)`` each row's region orientations from the targets' true
        velocities (cosim.regions), or None when every region is aligned."""
        if not regions.any_oriented(targets):
            return None
        return regions.rotations(targets, self.targets[: self.n, :, 3:])


class TraceRecorder:
    """Observer that fills a `Trace` from the step records and hands it to batch observers.

    It must come after the observers that write into the record (the pacer's late_us).
    The master puts its batch observers behind one; tests can drive it by hand.
    """

    def __init__(self, observers: list[BatchObserver], rows: int = TRACE_ROWS) -> None:
        self.observers = list(observers)
        self.rows = rows
        #: whether some observer reads the trace's guidance events (`BatchObserver`)
        self.reads_guidance = any(getattr(o, "reads_guidance", True) for o in self.observers)

    def simulation_initialized(self, ctx: RunContext) -> None:
        self.trace = Trace(self.rows, len(ctx.target_names))
        for obs in self.observers:
            obs.simulation_initialized(ctx)

    def step_complete(self, rec: StepRecord) -> None:
        tr = self.trace
        i = tr.n
        if i == 0:
            tr.k0 = rec.k
        tr.t[i] = rec.t
        tr.own[i] = rec.own
        tr.targets[i] = rec.targets
        tr.known[i] = rec.known
        cmd = tr.cmd
        cmd[i, 0] = rec.phi_com
        cmd[i, 1] = rec.theta_com
        tr.timing_ns[i] = rec.timing_ns
        tr.late_us[i] = rec.late_us
        if rec.decision is not None or rec.k == 0:
            tr.guidance.append(
                GuidanceEvent(
                    rec.k,
                    rec.t,
                    rec.decision,
                    rec.direction,
                    rec.known.copy(),
                    rec.cause,
                    rec.verify,
                    rec.picture,
                )
            )
        tr.n = i + 1
        if rec.final or tr.n == self.rows:
            tr.final = rec.final
            self._hand_over()

    def flush(self) -> None:
        """Hand the rows filled so far to the batch observers (a compiled loop that
        fills the trace's rows itself calls it when the trace is full)."""
        self._hand_over()

    def _hand_over(self) -> None:
        tr = self.trace
        if tr.n == 0:
            return
        for obs in self.observers:
            obs.steps_complete(tr)
        tr.n = 0
        tr.guidance = []

    def simulation_finished(self, status: str, error: str | None) -> None:
        try:
            self._hand_over()  # the steps completed before a fault or an interrupt
        finally:
            for obs in self.observers:
                obs.simulation_finished(status, error)


class Pacer:
    """Observer that paces the run against the wall clock (``--realtime FACTOR``).

    It sleeps until each step is due; a step that ends more than one step late counts
    as an overrun. It runs before the log, which records ``late_us`` on ``/timing``.
    """

    def __init__(self, factor: float) -> None:
        if not factor > 0:
            raise InputError(f"--realtime: factor must be > 0, got {factor}")
        self.factor = factor
        self.overruns = 0

    def simulation_initialized(self, ctx: RunContext) -> None:
        self.t0 = ctx.scenario.start_s
        self.h = ctx.scenario.step_s
        self.wall0 = time.perf_counter()

    def step_complete(self, rec: StepRecord) -> None:
        due = self.wall0 + (rec.t + self.h - self.t0) / self.factor
        lag = due - time.perf_counter()
        if lag > 0:
            time.sleep(lag)
            rec.late_us = 0.0
        else:
            rec.late_us = -lag * 1e6
            if lag < -self.h / self.factor:
                self.overruns += 1

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass


class ProgressObserver:
    """A tqdm progress bar, shown only after the run has taken a second."""

    reads_guidance = False

    def __init__(self, stream=None) -> None:
        self.stream = stream

    def simulation_initialized(self, ctx: RunContext) -> None:
        from tqdm import tqdm

        scn = ctx.scenario
        self.bar = tqdm(
            total=scn.n_steps,
            unit="step",
            delay=1.0,
            file=self.stream,
            desc=scn.name,
            leave=False,
            mininterval=0.2,
        )

    def steps_complete(self, trace: Trace) -> None:
        """A batch observer: the bar moves by the trace's steps (TRACE_ROWS at a time), so it
        leaves the master's compiled loop (cosim.kernel) in place."""
        self.bar.update(trace.n - (1 if trace.final else 0))

    def simulation_finished(self, status: str, error: str | None) -> None:
        self.bar.close()
