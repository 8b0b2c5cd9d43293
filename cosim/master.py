"""The stepped master: manipulators act, the plant steps, observers are told.

Shaped like libcosim's ``execution::step()``. For each integer step ``k`` (simulated
time ``t = t0 + k h``, never summed):

1. read the plant outputs at ``t``;
2. manipulators act: scenario events and the data link decide what guidance knows of
   each target; the controller (:mod:`cosim.controller`: the built-in guidance and
   tracker, or a controller FMU) runs guidance every ``guidance_every`` steps and turns
   the desired direction into ``phi_com, theta_com``, which are written to the plant;
3. the plant does its step from ``t`` to ``t + h`` (commands held over the step);
4. every observer sees ``step_complete`` with the step's record.

After the last step the final state (``k = n``) is read and shown to the observers too.
Nothing inside the loop prints; progress, logging and the summary are observers.

The loop is written once (`cosim.kernel.loop.event_loop`). Steps 1 and 2 matter only
on *event* steps: a guidance step of the controller (`Controller.next_guidance`; every
step for a controller that does not say), a step the data link has to be updated on
(`DataLink.next_update`) and the last step. Between two events the commands come from
the tracker on the held direction alone, so the steps up to the next event are one *run
of held steps*, made by :mod:`cosim.kernel.loop`: in Python (`PythonSteps`, any plant,
controller and observer) or in C (`CompiledSteps`, when the run allows it). Both give
the same results, bit for bit; the provenance's ``step_loop`` says which made the steps.
Exact-mode guidance against aligned regions runs compiled too (:mod:`cosim.kernel.exact`,
the same answers to rounding), and ``exact_kernel`` says so; the compiled runs also fly
through guidance steps whose answer stays "clear" (`CompiledSteps.arm_guard`, the same
decisions and log).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from cosim.controller.base import Controller
from cosim.controller.builtin import PythonController
from cosim.controller.factory import make_controller
from cosim.errors import RunError
from cosim.estimation import TargetFilter
from cosim.kernel.exact import install as install_exact
from cosim.kernel.loop import PythonSteps, compiled_steps, event_loop
from cosim.kernel.track import install as install_track
from cosim.observers import PACED_BATCH_S, TRACE_ROWS, Observer, Pacer, RunContext, TraceRecorder
from cosim.scenario import Scenario, predicted_entries
from cosim.slaves.base import Plant
from cosim.surveillance import ErrorSource
from guidance.prediction import TurnRateEstimator, predict_arcs, predict_states, transition

__all__ = [
    "TURN_WINDOW_S",
    "DataLink",
    "Master",
]


#: s: with report errors the turning prediction's turn rate is the heading's slope over
#: the reports of this window (noise-free reports: the two latest)
TURN_WINDOW_S = 2.0


class DataLink:
    """What guidance knows of each target: sampled reports delivered after a latency.

    Reports of all targets are sampled every ``every`` steps and delivered
    ``latency_steps`` later; a target is reported only once it has appeared
    (``appear_s``) and, with a sensor range, while it is within range. With
    ``extrapolate`` the receiver dead-reckons each report to the current time
    (`guidance.prediction.predict_states`).

    With report errors (``scn.report_errors``, :mod:`cosim.surveillance`) each sample
    gets its seeded error and may be missed; with an estimator (``scn.estimator``,
    :mod:`cosim.estimation`) every delivered report goes to its target's filter and
    ``out`` is each filter's estimate predicted to the current time (whatever
    ``extrapolate`` says). Then ``cov`` (N, 6, 6) is what guidance knows of each
    estimate's uncertainty (the filter's covariance; without a filter the report error's,
    carried forward by the dead-reckoning) and ``turn_rates`` (N,) the estimated turn
    rates; both, and ``out``, are brought up to date on guidance steps and deliveries,
    the steps guidance reads them on. Without errors or an estimator ``cov`` is None.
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
        self.delivered_k = -1  # the last step a report was delivered on
        self.out = np.zeros((n, 6))
        if self.ideal:  # every target known from the start, reports are the true states
            self.known[:] = True
        # Sampled every step, delivered at once, no sensor range: the state after an
        # update at step k depends on k alone (what has appeared by then), so updates
        # between guidance steps change nothing but `known`, and that only on the step
        # a target appears (`appear_k`: the first step whose time reaches appear_s).
        self.instant = self.every == 1 and self.latency == 0 and self.range is None
        t0, h = scn.start_s, scn.step_s
        self.appear_k = [_first_step_at(a, t0, h) for a in self.appear.tolist()]
        self.all_known_k = max(self.appear_k, default=0)  # from here on all are reported
        # surveillance: report errors, the estimator (None: neither, today's link)
        self.source: ErrorSource | None = None
        self.filters: list[TargetFilter] | None = None
        self.cov: np.ndarray | None = None
        self.turn_rates = np.zeros(n)
        # the turning prediction (guidance.prediction: turning): each slot's turn rate from
        # its delivered reports (noisy reports: over TURN_WINDOW_S), guidance's to use
        self.turns: TurnRateEstimator | None = None
        if n and scn.prediction == "turning":
            window = TURN_WINDOW_S if scn.noisy_link else 0.0
            self.turns = TurnRateEstimator(n, window)
        errs = tuple(scn.report_errors)
        if n and (scn.noisy_link or scn.estimator != "off"):
            self.ideal = self.instant = False
            self.known[:] = False  # known from the first report delivered
            if scn.noisy_link:
                self.source = ErrorSource(errs, self.every * h, scn.seed)
            self.R = np.array([e.covariance for e in errs]).reshape(n, 6, 6)
            self.cov = np.zeros((n, 6, 6))
            self.guide_every = scn.guidance_every
            if scn.estimator != "off":
                q_h, q_v = scn.estimator_noise
                self.filters = [TargetFilter(scn.estimator, R, q_h, q_v) for R in self.R]
                self.extrapolate = True  # the filters predict to the current time

    def next_update(self, k: int) -> int | None:
        """The first step after ``k`` on which `update` has to run for the link to be in
        the state per-step updates would leave it in, or None: when every target is
        known from the start, never; with an instant link, a target's first step; else
        the next sample or delivery. (Guidance steps update it anyway.)"""
        if self.ideal:
            return None
        if self.instant:
            later = [a for a in self.appear_k if a > k]
            return min(later) if later else None
        nxt = (k // self.every + 1) * self.every
        if self.queue:
            nxt = min(nxt, max(k + 1, self.queue[0][0]))
        return nxt

    def truth_view(self, k: int) -> tuple[bool, bool] | None:
        """``(dead_reckoned, delivers)`` when every update from step ``k`` up to the
        next one `next_update` names leaves ``out`` the plant's target states as read
        for every target ``known`` at ``k`` (with ``dead_reckoned`` the positions as
        ``p + v * 0.0``, the bits of a report dead-reckoned by 0 s) and ``delivers``
        says whether each update delivers a report (``delivered_k`` becomes its step);
        None when the link does more than that (a sampling period, a latency, a range,
        report errors, an estimator, the turning prediction). The step kernel's guard
        (cosim.kernel.loop) reads the plant's outputs so, in a run that ends at that
        next update."""
        if self.cov is not None or self.turns is not None:
            return None
        if self.ideal:
            return False, False
        if self.instant:  # known: the targets that have appeared by k, reported each step
            return self.extrapolate, bool(self.known.any())
        return None

    def update(self, k: int, t: float, own: np.ndarray, targets: np.ndarray) -> None:
        """Sample and deliver reports for step ``k`` at time ``t``."""
        if self.ideal:
            self.out = targets  # no copy: guidance reads it before the plant steps again
            if self.turns is not None:
                self._observe_turns(t, targets, range(len(targets)))
            return
        if self.instant and k >= self.all_known_k:
            # every target has appeared: what the general path below does then, without
            # its queue and masks (sampled and delivered now, dead-reckoned by 0 s)
            self.reports[:] = targets
            self.report_t.fill(t)
            self.known[:] = True
            self.delivered_k = k
            if self.turns is not None:
                self._observe_turns(t, targets, range(len(targets)))
            out = self.out
            out[:] = targets
            if self.extrapolate:
                out[:, :3] += targets[:, 3:] * 0.0  # as `+= v * (t - t)`: the same bits
            return
        if self.instant and self.turns is None:
            # not every target has appeared yet: what the general path below does then,
            # without its queue and masks (a target is visible from its first step on)
            vis = [i for i, a in enumerate(self.appear_k) if k >= a]
            if vis:
                self.reports[vis] = targets[vis]
                self.report_t[vis] = t
                self.known[vis] = True
                self.delivered_k = k
            out = self.out
            out[:] = self.reports
            if self.extrapolate and vis:
                out[:, :3] += self.reports[:, 3:] * 0.0  # dt = t - t for the known: the same bits
            return
        delivered = False
        if k % self.every == 0:
            visible = self.appear <= t + 1e-12
            if self.range is not None:
                visible &= np.linalg.norm(targets[:, :3] - own[:3], axis=1) <= self.range
            states = targets.copy()
            if self.source is not None:  # the report's error, and whether it is missed
                err, missed = self.source.draw()
                states += err
                visible &= ~missed
            self.queue.append((k + self.latency, t, states, visible))
        while self.queue and self.queue[0][0] <= k:
            _, ts, states, visible = self.queue.popleft()
            self.reports[visible] = states[visible]
            self.report_t[visible] = ts
            self.known |= visible
            if visible.any():
                self.delivered_k = k
                delivered = True
                if self.turns is not None:
                    self._observe_turns(ts, states, np.flatnonzero(visible).tolist())
            if self.filters is not None:
                for i in np.flatnonzero(visible).tolist():
                    self.filters[i].update(ts, states[i])
        if self.cov is not None:
            if delivered or k % self.guide_every == 0:
                self._uncertain(t)
            return
        self.out[:] = self.reports
        if self.extrapolate and self.known.any():
            dt = np.where(self.known, t - self.report_t, 0.0)
            predict_states(self.reports, dt, out=self.out)
            if self.turns is not None:  # dead-reckoned along the arcs
                for i in np.flatnonzero(self.known & (self.turns.rates != 0.0)).tolist():
                    rep = self.reports[i : i + 1]
                    pos, vel = predict_arcs(
                        rep[:, :3], rep[:, 3:], self.turns.rates[i : i + 1], dt[i : i + 1]
                    )
                    self.out[i, :3], self.out[i, 3:] = pos[0, 0], vel[0, 0]

    @property
    def turn_estimates(self) -> np.ndarray | None:
        """Each slot's turn rate as the turning prediction estimates it from the reports,
        rad/s (None: constant-velocity prediction)."""
        return None if self.turns is None else self.turns.rates

    def _observe_turns(self, ts: float, states: np.ndarray, slots) -> None:
        for i in slots:
            self.turns.observe(i, ts, states[i, 3:])

    def _uncertain(self, t: float) -> None:
        """``out``, ``cov`` and ``turn_rates`` at ``t`` with report errors or an estimator."""
        known = np.flatnonzero(self.known).tolist()
        if self.filters is not None:
            for i in known:
                est = self.filters[i].estimate(t)
                self.out[i, :3] = est.position
                self.out[i, 3:] = est.velocity
                self.cov[i] = est.covariance
                self.turn_rates[i] = est.turn_rate
            return
        self.out[:] = self.reports
        w = self.turns.rates if self.turns is not None else np.zeros(len(self.out))
        for i in known:  # the report's error, carried forward by the dead-reckoning
            if self.extrapolate:
                F = transition(t - float(self.report_t[i]), float(w[i]))
                self.out[i] = F @ self.reports[i]
                self.cov[i] = F @ self.R[i] @ F.T
            else:
                self.cov[i] = self.R[i]


def _first_step_at(appear_s: float, t0: float, h: float) -> int:
    """The first step ``k >= 0`` whose time ``t0 + k h`` reaches ``appear_s`` as
    `DataLink.update` tests it (``appear_s <= t + 1e-12``)."""
    k = max(0, math.ceil((appear_s - t0) / h) - 1)
    while not appear_s <= t0 + k * h + 1e-12:
        k += 1
    while k > 0 and appear_s <= t0 + (k - 1) * h + 1e-12:
        k -= 1
    return k


class Master:
    """Runs one scenario on one plant with a controller (guidance and tracker) in the loop.

    ``controller`` defaults to what the scenario asks for (`make_controller`): the
    built-in guidance and tracker with ``gains`` and ``margin``, or its controller FMU.
    """

    def __init__(
        self,
        scn: Scenario,
        plant: Plant,
        gains: object,
        margin: float,
        observers: list[Observer] | None = None,
        controller: Controller | None = None,
    ) -> None:
        self.scn = scn
        self.plant = plant
        self.gains = gains
        self.margin = margin
        self.observers = _with_recorder(list(observers or []), scn.step_s)
        self.datalink = DataLink(scn)
        # the built-in controller flies guidance.verify's look-ahead on this plant
        self.controller = (
            controller
            if controller is not None
            else make_controller(scn, gains, margin, plant=plant, link=self.datalink)
        )
        self.semi_axes = np.array([t.semi_axes for t in scn.targets]).reshape(-1, 3)
        self.interrupted = False
        #: make the runs of held steps in C when the run allows it (cosim.kernel.loop);
        #: False: always in Python
        self.compiled = True
        self.kernel = None
        self.loop_note = ""
        self.exact_kernel = False  # exact mode's compiled path installed (cosim.kernel.exact)

    def context(self) -> RunContext:
        return RunContext(
            scenario=self.scn,
            gains=self.gains,
            margin=self.margin,
            target_names=tuple(t.name for t in self.scn.targets),
            semi_axes=self.semi_axes,
            predicted_entry_s=predicted_entries(self.scn),
            provenance={**self.plant.provenance, **self.controller.provenance},
            step_loop="compiled" if self.kernel is not None else f"python ({self.loop_note})",
            exact_kernel="compiled" if self.exact_kernel else "numpy",
            guidance_note=self.controller.guidance_note,
            # optional on a controller: the look-ahead it flies (cosim.lookahead.verify) and notes
            verify=getattr(self.controller, "verify", "off"),
            notes=tuple(getattr(self.controller, "notes", ())),
        )

    def run(self) -> str:
        """Run to the end (or until interrupted); return "complete" or "interrupted".

        Raises RunError on a plant fault; observers have been told either way.
        """
        scn = self.scn
        plant = self.plant
        plant.setup(scn)
        try:
            self.controller.setup(scn)
            steps = self._steps()
            ctx = self.context()
            for obs in self.observers:
                obs.simulation_initialized(ctx)
        except BaseException:  # e.g. the log file cannot be created: no run, no leftovers
            self.controller.terminate()
            plant.terminate()
            raise
        status, error = "complete", None
        try:
            try:
                steps.start(self.datalink.known)
                self._loop(steps)
            finally:
                steps.close()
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
            self.controller.terminate()
            plant.terminate()
        return status

    def _steps(self):
        """The runs of held steps for this run: compiled when the run allows it (and
        `compiled` is true), else in Python; sets `kernel` and `loop_note`."""
        scn = self.scn
        # exact mode's compiled resolution, whichever loop makes the steps (the numpy
        # code with COSIM_KERNEL=0 or without a C compiler)
        self.exact_kernel = install_exact()
        install_track()  # true tracks for the summary, flown by the plant FMU in C
        timing = dict(n=scn.n_steps, t0=scn.start_s, h=scn.step_s)
        interrupted = self._interrupted
        ctl = self.controller
        if not self.compiled:
            steps, self.loop_note = None, "the Python loop was asked for"
        elif type(ctl) is not PythonController:
            steps, self.loop_note = None, "the controller is not the built-in one"
        else:
            pilot = None if ctl.verifier is None else ctl.verifier.pilot
            steps, self.loop_note = compiled_steps(
                self.plant, ctl.fc, pilot, self.observers, **timing, interrupted=interrupted
            )
        if steps is None:
            steps = PythonSteps(
                self.plant, self.controller, self.observers, **timing, interrupted=interrupted
            )
        self.kernel = steps.kernel
        return steps

    def _interrupted(self) -> bool:
        return self.interrupted

    def _loop(self, steps) -> None:
        scn = self.scn
        event_loop(
            steps,
            self.controller,
            self.datalink,
            self.observers,
            k0=0,
            end=lambda: scn.n_steps,
            t0=scn.start_s,
            h=scn.step_s,
            n_targets=len(scn.targets),
            direction=scn.velocity / scn.speed,
            interrupted=self._interrupted,
        )


def _with_recorder(observers: list, step_s: float) -> list:
    """The observers with the batch observers behind one TraceRecorder, which takes the
    place of the last of them: per-step observers listed before it (the pacer) have
    written into the record by then, and those after it see the step already recorded.
    A paced run's batches hold at most ``PACED_BATCH_S`` of wall-clock time, so that its
    log reaches the disk as it goes."""
    batch = [i for i, obs in enumerate(observers) if hasattr(obs, "steps_complete")]
    if not batch:
        return observers
    rows = TRACE_ROWS
    for obs in observers:
        if isinstance(obs, Pacer):
            rows = max(1, min(rows, math.floor(PACED_BATCH_S * obs.factor / step_s + 1e-9)))
    out = [obs for i, obs in enumerate(observers) if i not in batch or i == batch[-1]]
    recorder = TraceRecorder([observers[i] for i in batch], rows=rows)
    out[out.index(observers[batch[-1]])] = recorder
    return out
