"""The stepped master: manipulators act, the plant steps, observers are told.

Shaped like libcosim's ``execution::step()``. For each integer step ``k`` (simulated
time ``t = t0 + k h``, never summed):

1. read the plant outputs at ``t``;
2. manipulators act: scenario events and the data link decide what guidance knows of
   each target; guidance runs every ``guidance_every`` steps; the tracker turns the
   desired direction into ``phi_com, theta_com`` and writes them to the plant;
3. the plant does its step from ``t`` to ``t + h`` (commands held over the step);
4. every observer sees ``step_complete`` with the step's record.

After the last step the final state (``k = n``) is read and shown to the observers too.
Nothing inside the loop prints; progress, logging and the summary are observers.

Observers that work on many steps at once (the log, the summary) implement
``steps_complete(trace)`` instead: a `TraceRecorder` copies each step's record into the
rows of a `Trace` and hands them the filled trace every `TRACE_ROWS` steps and at the end
(also after a fault or an interrupt, with the steps completed by then). That is one copy
of each step for all of them, and one Python call per batch instead of one per step.
"""

from __future__ import annotations

import math
import time
from collections import deque
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

import guidance
from cosim.errors import RunError
from cosim.plantsys import Plant
from cosim.scenario import Scenario
from guidance.envelope import constrain_flight_path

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


class Observer(Protocol):
    """Told about the run; must not change it."""

    def simulation_initialized(self, ctx: RunContext) -> None: ...
    def step_complete(self, rec: StepRecord) -> None: ...
    def simulation_finished(self, status: str, error: str | None) -> None: ...


class BatchObserver(Protocol):
    """Told about the run in batches of steps (see `TraceRecorder`); must not change it."""

    def simulation_initialized(self, ctx: RunContext) -> None: ...
    def steps_complete(self, trace: Trace) -> None: ...
    def simulation_finished(self, status: str, error: str | None) -> None: ...


TRACE_ROWS = 500  # steps a Trace holds before it is handed over


@dataclass
class GuidanceEvent:
    """A step with a guidance decision, or step 0 (what guidance was told and chose)."""

    k: int
    t: float
    decision: guidance.Decision | None
    direction: np.ndarray  # (3,) desired unit direction from this step on
    known: np.ndarray  # (N,) bool: targets guidance knew at this step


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


class TraceRecorder:
    """Observer that fills a `Trace` from the step records and hands it to batch observers.

    It must come after the observers that write into the record (the pacer's late_us).
    The master puts its batch observers behind one; tests can drive it by hand.
    """

    def __init__(self, observers: list[BatchObserver], rows: int = TRACE_ROWS) -> None:
        self.observers = list(observers)
        self.rows = rows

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
                GuidanceEvent(rec.k, rec.t, rec.decision, rec.direction, rec.known.copy())
            )
        tr.n = i + 1
        if rec.final or tr.n == self.rows:
            tr.final = rec.final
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


def predicted_entries(scn: Scenario) -> np.ndarray:
    """Entry time of each target's ellipsoid along the unmodified straight path (s)."""
    if not scn.targets:
        return np.zeros(0)
    p_t = np.array([t.position for t in scn.targets])
    v_t = np.array([t.velocity for t in scn.targets])
    axes = np.array([t.semi_axes for t in scn.targets])
    data = guidance.conflicts(scn.position - p_t, scn.velocity - v_t, axes)
    t_entry = np.where(data.conflict & (data.t_exit >= 0), np.maximum(data.t_entry, 0.0), np.nan)
    return scn.start_s + t_entry


class DataLink:
    """What guidance knows of each target: sampled reports delivered after a latency.

    Reports of all targets are sampled every ``every`` steps and delivered
    ``latency_steps`` later; a target is reported only once it has appeared
    (``appear_s``) and, with a sensor range, while it is within range. With
    ``extrapolate`` the receiver dead-reckons each report to the current time.
    """

    def __init__(self, scn: Scenario) -> None:
        n = len(scn.targets)
        self.every = scn.datalink_every
        self.latency = scn.latency_steps
        self.extrapolate = scn.datalink_extrapolate
        self.range = scn.range_m
        self.appear = np.array([t.appear_s for t in scn.targets], float)
        self.ideal = self.every == 1 and self.latency == 0 and self.range is None
        self.ideal = self.ideal and not np.any(self.appear > scn.start_s)
        self.queue: deque[tuple[int, float, np.ndarray, np.ndarray]] = deque()
        self.reports = np.zeros((n, 6))
        self.report_t = np.full(n, np.nan)
        self.known = np.zeros(n, bool)
        self.out = np.zeros((n, 6))
        if self.ideal:  # every target known from the start, reports are the true states
            self.known[:] = True

    def update(self, k: int, t: float, own: np.ndarray, targets: np.ndarray) -> None:
        """Sample and deliver reports for step ``k`` at time ``t``."""
        if self.ideal:
            self.out = targets  # no copy: guidance reads it before the plant steps again
            return
        if k % self.every == 0:
            visible = self.appear <= t + 1e-12
            if self.range is not None:
                visible &= np.linalg.norm(targets[:, :3] - own[:3], axis=1) <= self.range
            self.queue.append((k + self.latency, t, targets.copy(), visible))
        while self.queue and self.queue[0][0] <= k:
            _, ts, states, visible = self.queue.popleft()
            self.reports[visible] = states[visible]
            self.report_t[visible] = ts
            self.known |= visible
        self.out[:] = self.reports
        if self.extrapolate and self.known.any():
            dt = np.where(self.known, t - self.report_t, 0.0)
            self.out[:, :3] += self.reports[:, 3:] * dt[:, None]


class Master:
    """Runs one scenario on one plant with guidance and tracker in the loop."""

    def __init__(
        self,
        scn: Scenario,
        plant: Plant,
        gains: object,
        margin: float,
        observers: list[Observer] | None = None,
    ) -> None:
        from guidance.tracker import Tracker

        self.scn = scn
        self.plant = plant
        self.gains = gains
        self.margin = margin
        self.observers = _with_recorder(list(observers or []))
        self.tracker = Tracker(gains, scn.bank_limit_rad, scn.pitch_limit_rad)
        self.datalink = DataLink(scn)
        self.semi_axes = np.array([t.semi_axes for t in scn.targets]).reshape(-1, 3)
        self.interrupted = False

    def context(self) -> RunContext:
        return RunContext(
            scenario=self.scn,
            gains=self.gains,
            margin=self.margin,
            target_names=tuple(t.name for t in self.scn.targets),
            semi_axes=self.semi_axes,
            predicted_entry_s=predicted_entries(self.scn),
            provenance=dict(self.plant.provenance),
        )

    def _nominal(self, p_own: np.ndarray) -> np.ndarray:
        scn = self.scn
        if scn.goal is None:
            return scn.nominal_direction
        d = scn.goal - p_own
        norm = float(np.linalg.norm(d))
        return scn.nominal_direction if norm < 1e-9 else d / norm

    def run(self) -> str:
        """Run to the end (or until interrupted); return "complete" or "interrupted".

        Raises RunError on a plant fault; observers have been told either way.
        """
        scn = self.scn
        plant = self.plant
        plant.setup(scn)
        try:
            ctx = self.context()
            for obs in self.observers:
                obs.simulation_initialized(ctx)
        except BaseException:  # e.g. the log file cannot be created: no run, no leftovers
            plant.terminate()
            raise
        status, error = "complete", None
        try:
            self._loop()
            if self.interrupted:
                status = "interrupted"
        except KeyboardInterrupt:
            status = "interrupted"
        except RunError as exc:
            status, error = "failed", str(exc)
            raise
        except Exception as exc:  # a bug or an unexpected plant error: still a failed run
            status, error = "failed", f"{type(exc).__name__}: {exc}"
            raise
        finally:
            for obs in self.observers:
                obs.simulation_finished(status, error)
            plant.terminate()
        return status

    def _loop(self) -> None:
        scn = self.scn
        plant, tracker, datalink = self.plant, self.tracker, self.datalink
        observers = self.observers
        n, h, t0 = scn.n_steps, scn.step_s, scn.start_s
        g_every = scn.guidance_every
        mode = scn.guidance_mode
        speed = scn.speed
        axes = self.semi_axes
        margin = self.margin
        look_ahead = scn.look_ahead_s
        seed = scn.seed
        pitch_limit = scn.pitch_limit_rad
        n_t = len(scn.targets)
        few = n_t <= 8
        clock = time.perf_counter_ns
        isfinite = math.isfinite

        own0, tg0 = plant.read()
        rec = StepRecord(
            k=0, t=t0, own=own0, targets=tg0, known=datalink.known, reports=datalink.out
        )
        timing = rec.timing_ns
        direction = scn.velocity / speed
        rec.direction = direction
        d_xyz = direction.tolist()
        phi_com = theta_com = 0.0
        for k in range(n + 1):
            c0 = clock()
            t = t0 + k * h
            own, targets = plant.read()
            # Python floats for the scalar code (tracker, checks): faster than numpy scalars.
            x = own.tolist()
            # A finite sum means every term is finite (nan and inf propagate); for a few
            # targets, summing a list is faster than numpy's sum.
            if not isfinite(sum(x)) or (
                n_t and not isfinite(sum(targets.ravel().tolist()) if few else targets.sum())
            ):
                bad = [
                    name for name, val in zip(_own_names(), own, strict=True) if not isfinite(val)
                ]
                raise RunError(
                    f"the plant returned non-finite outputs at step {k} "
                    f"(t = {t:.6f} s): {', '.join(bad) or 'target states'}"
                )
            rec.k, rec.t, rec.own, rec.targets = k, t, own, targets
            rec.decision = None
            rec.final = k == n
            c1 = clock()
            if n_t:
                datalink.update(k, t, own, targets)
                rec.reports = datalink.out
            c2 = clock()
            if k % g_every == 0 and mode != "off" and not rec.final:
                known = datalink.known
                nominal = self._nominal(own[:3])
                if known.any():
                    every = known.all()
                    rep = datalink.out if every else datalink.out[known]
                    args = (own[:3], speed, nominal, rep[:, :3], rep[:, 3:])
                    args += (axes if every else axes[known],)
                    common = dict(look_ahead_s=look_ahead, margin=margin, current=own[3:6] / speed)
                    dec = guidance.resolve(*args, mode=mode, seed=seed, **common)
                    if mode == "exact":  # fly only what the pitch limit lets it hold
                        dec = constrain_flight_path(
                            dec, *args, max_flight_path_rad=pitch_limit, **common
                        )
                    direction = dec.direction
                else:
                    dec = None
                    direction = nominal
                rec.decision = dec
                rec.direction = direction
                d_xyz = direction.tolist()
            c3 = clock()
            if not rec.final:
                phi_com, theta_com = tracker.command(d_xyz, x[6], x[7], x[8], x[9])
                rec.phi_com, rec.theta_com = phi_com, theta_com
                plant.write(phi_com, theta_com)
            c4 = clock()
            if not rec.final:
                try:
                    plant.do_step(t, h)
                except RunError as exc:
                    raise RunError(f"step {k} of {n} (t = {t:.6f} s): {exc}") from exc
            c5 = clock()
            timing[0] = c1 - c0
            timing[1] = c2 - c1
            timing[2] = c3 - c2
            timing[3] = c4 - c3
            timing[4] = c5 - c4
            for obs in observers:
                obs.step_complete(rec)
            timing[5] = clock() - c5  # observers see the previous step's observer time
            if self.interrupted:
                return


def _with_recorder(observers: list) -> list:
    """The observers with the batch observers behind one TraceRecorder, which takes the
    place of the last of them: per-step observers listed before it (the pacer) have
    written into the record by then, and those after it see the step already recorded."""
    batch = [i for i, obs in enumerate(observers) if hasattr(obs, "steps_complete")]
    if not batch:
        return observers
    out = [obs for i, obs in enumerate(observers) if i not in batch or i == batch[-1]]
    out[out.index(observers[batch[-1]])] = TraceRecorder([observers[i] for i in batch])
    return out


def _own_names() -> tuple[str, ...]:
    from cosim.plantsys import OWN_ROLES

    return OWN_ROLES
