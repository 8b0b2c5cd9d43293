"""Runs of held steps: what the master does between two events, in Python or in C.

The master's loop is written once, `event_loop`; the master (:mod:`cosim.master`) runs it,
and so does the plant-verified look-ahead's fly-ahead (:mod:`cosim.lookahead.flyahead`).
At an *event* step (a guidance step, a data-link sample or delivery, the last step,
every step of a controller that does not say when it guides next) it reads the outputs,
updates the data link, runs guidance and records the decision; the steps up to the next
event are a run of held steps, made by one of two implementations of one small
interface:

- ``read(k)``: the plant's outputs at step ``k``, checked (``own``, ``targets``, the
  read's time in ns);
- ``run(rec, k_to)``: steps ``rec.k .. k_to - 1``, ``rec`` the event step's record
  (its decision, direction, cause and phase times); returns `Stopped`: where the run
  stopped (``k_to``, or earlier after an interrupt or at a step boundary a signal
  asked for) and why. A plant fault raises RunError naming the step, as it did.

`PythonSteps` runs any plant and controller and tells every observer each step
(``step_complete``). `CompiledSteps` hands the steps to the C kernel
(:mod:`cosim.kernel.binding`): it reads, checks, runs the tracker on the held direction
(or an escape's held commands, :class:`cosim.lookahead.verify.Pilot`), writes the commands,
calls doStep and fills the trace's rows, in C. `compiled_steps` says whether a run can
use it: the built-in controller (with or without the look-ahead of ``guidance.verify``,
``plant`` or ``model``), a plant made of FMU slaves (one behind a
`cosim.slaves.base.SlavePlant`, or a port-mapped `cosim.slaves.system.SystemPlant` with
any target FMUs: the kernel converts their outputs as it does), only batch observers
(the log, the summary, the progress bar) and the kernel library at hand. The two give
the same results bit for bit (tests/cosim/kernel/test_kernel.py and test_systems.py run
both).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from cosim.errors import RunError
from cosim.kernel.binding import (
    BAD_OUTPUTS,
    DONE,
    GET_FAILED,
    GUIDE,
    MAX_DELAY,
    SET_FAILED,
    STEP_FAILED,
    STOPPED,
    TAKEN_OVER,
    TIMED_OUT,
    StepKernel,
    load_kernel,
)
from cosim.kernel.exact import CompiledExact, resolved
from cosim.observers import TRACE_ROWS, GuidanceEvent, StepRecord, Trace, TraceRecorder
from cosim.slaves.base import OUTPUT_BOUND, SlavePlant, check_outputs
from guidance.compiled import exact_kernel
from guidance.detection import DISCRIMINANT_ROUNDING
from guidance.single import resolved_decision
from guidance.tracker import reference_angles

__all__ = [
    "CompiledSteps",
    "PythonSteps",
    "Stopped",
    "compiled_steps",
    "decision_cause",
    "event_loop",
]


#: doubles of the guard's first workspace: enough for one target at the most samples
#: (resolve.c's core_size(1, 1024) is 98,593); a step that needs more goes back to
#: Python, and the next arm brings what it needed
GUARD_WORK = 1 << 17


def _guard_decision(n: list[float], row: np.ndarray, n_t: int):
    """The Decision `guide` takes at a step the guard decided: its record ``row`` (k,
    kind, then ``cosim_resolve_exact``'s outputs for ``n_t`` targets), ``n`` the unit
    nominal: "clear", or the compiled resolution's answer (with one target
    `guidance.single.exact_one`'s, the same fields), inside the flight-path envelope
    (`guidance.envelope.constrain_flight_path` keeps it)."""
    code = 1 if row[1] == 0.0 else 2
    return resolved_decision(n, resolved(code, n, row[2:].tolist(), n_t))


class Stopped(NamedTuple):
    """Where a run of held steps stopped: ``k`` (its outputs are read next) and why:
    ``"done"`` (``k`` is the run's ``k_to``), ``"interrupted"`` (the run's interrupt
    flag was set), ``"stopped"`` (a signal asked the kernel to end the run at a step
    boundary) or ``"bad outputs"`` (the outputs at ``k`` failed the check: reading them
    raises the error)."""

    k: int
    why: str


def event_loop(
    steps,
    controller,
    link,
    observers: list,
    *,
    k0: int,
    end: Callable[[], int],
    t0: float,
    h: float,
    n_targets: int,
    direction,
    interrupted: Callable[[], bool],
) -> None:
    """The master's loop (`cosim.master` module notes), from step ``k0`` to ``end()``.

    At each event step ``k`` (at ``t0 + k h``): the outputs ``steps.read(k)``, the data
    link ``link.update``, then at the last step (``k == end()``) the final state to
    every observer, else the controller's ``guide`` (a decision recorded with its cause)
    and ``steps.run`` up to the next event: the controller's next guidance step
    (``controller.next_guidance``; every step for a controller without it), the link's
    next update (``link.next_update``) or the end. ``end()`` is asked again after
    ``guide``: a controller may end the run there (a fly-ahead that has seen enough, its
    state at ``k`` the last). ``direction`` is the one flown before the first decision;
    ``interrupted()`` ends the loop after a run of steps. After a decision, ``steps`` may
    arm its guard (`CompiledSteps.arm_guard`): the run then goes on through the later
    guidance steps the kernel decides itself, recording their decisions, to the first it
    does not (or the next event).
    """
    clock = time.perf_counter_ns
    guidance_at = getattr(controller, "next_guidance", None)  # None: every step
    arm = getattr(steps, "arm_guard", None)  # the compiled runs' guard
    own, targets, read_ns = steps.read(k0)
    rec = StepRecord(
        k=k0, t=t0 + k0 * h, own=own, targets=targets, known=link.known, reports=link.out
    )
    timing = rec.timing_ns
    rec.direction = direction
    last = None  # the previous guidance decision
    k, last_k = k0, -1
    while True:
        c1 = clock()
        t = t0 + k * h
        if n_targets:
            link.update(k, t, own, targets)
        c2 = clock()
        rec.k, rec.t, rec.own, rec.targets = k, t, own, targets
        rec.reports = link.out
        rec.decision = rec.verify = rec.picture = None
        timing[0], timing[1] = read_ns, c2 - c1
        n = end()
        if k < n:
            # the controller seam (cosim.controller): guidance, then the commands
            upd = controller.guide(k, t, own, link.out, link.known)
            if upd is not None:
                dec = rec.decision = upd.decision
                rec.direction = upd.direction
                rec.verify, rec.picture = upd.verify, upd.picture
                rec.cause = decision_cause(dec, last, link.delivered_k > last_k, upd.goal_reached)
                last, last_k = dec, k
            n = end()
        if k >= n:  # the final state
            rec.final = True
            timing[2] = timing[3] = timing[4] = 0
            for obs in observers:
                obs.step_complete(rec)
            return
        timing[2] = clock() - c2
        # the next event: a guidance step, a data-link update or the end
        guarded = arm is not None and rec.decision is not None and arm(controller, link, k)
        if guarded:  # on through the guidance steps that stay clear (CompiledSteps.arm_guard)
            k_to = n
        elif guidance_at is None:
            k_to = k + 1
        else:
            nxt = guidance_at(k)
            k_to = n if nxt is None else min(n, nxt)
        if k_to > k + 1 and n_targets:
            upd_k = link.next_update(k)
            if upd_k is not None:
                k_to = min(k_to, upd_k)
        stopped = steps.run(rec, k_to)
        if guarded and steps.guided is not None:  # the last decision the guard took
            last, last_k = steps.guided
        if interrupted():
            return
        k = stopped.k
        own, targets, read_ns = steps.read(k)


def decision_cause(dec, last, report: bool, goal: bool) -> str:
    """Why guidance's command may have changed at this update (the log's /guidance cause).

    ``goal``: the goal was reached (the nominal is held from now on); ``report``: a
    data-link report arrived since the last update; then a change of status or of the
    conflicting targets; else the same decision re-planned from the new state ("graze
    refinement" while avoiding, "nominal" while clear).
    """
    if goal:
        return "goal reached"
    if report:
        return "new report"
    if dec is None or last is None:
        return "start" if last is None else "no target known"
    if dec.status != last.status:
        return f"status {last.status} -> {dec.status}"
    if dec.conflicting != last.conflicting:
        return "conflict set changed"
    return "nominal" if dec.status == "clear" else "graze refinement"


class PythonSteps:
    """Runs of held steps in Python, for any plant and controller, every observer told.

    Each step: the controller's commands from the outputs last read
    (``controller.command``), written to the plant, ``do_step``, the step's record to
    every observer, then the outputs of the next step read and checked. Steps are at
    ``t0 + k h``, ``n`` of them; ``interrupted()`` is asked after every step. A failed
    doStep raises RunError naming the step (``name_step`` False: as the plant raised it;
    a fly-ahead's caller names the master's step instead).
    """

    kernel = None

    def __init__(
        self,
        plant,
        controller,
        observers: list,
        *,
        n: int,
        t0: float,
        h: float,
        interrupted: Callable[[], bool],
        name_step: bool = True,
    ) -> None:
        self.plant, self.controller, self.observers = plant, controller, observers
        self.n, self.t0, self.h = n, t0, h
        self.interrupted = interrupted
        self.name_step = name_step
        self._x: list[float] = []

    def start(self, known) -> None:
        pass

    def read(self, k: int):
        c0 = time.perf_counter_ns()
        own, targets = self.plant.read()
        # Python floats for the scalar code (tracker, checks): faster than numpy scalars
        x = self._x = own.tolist()
        check_outputs(k, self.t0 + k * self.h, own, x, targets)
        return own, targets, time.perf_counter_ns() - c0

    def run(self, rec: StepRecord, k_to: int) -> Stopped:
        plant, command, observers = self.plant, self.controller.command, self.observers
        n, t0, h = self.n, self.t0, self.h
        clock = time.perf_counter_ns
        timing = rec.timing_ns
        k, x = rec.k, self._x
        while True:
            t = rec.t
            c3 = clock()
            phi_com, theta_com = command(x)
            rec.phi_com, rec.theta_com = phi_com, theta_com
            plant.write(phi_com, theta_com)
            c4 = clock()
            try:
                plant.do_step(t, h)
            except RunError as exc:
                if not self.name_step:
                    raise
                raise RunError(f"step {k} of {n} (t = {t:.6f} s): {exc}") from exc
            c5 = clock()
            timing[3] = c4 - c3
            timing[4] = c5 - c4
            for obs in observers:
                obs.step_complete(rec)
            timing[5] = clock() - c5  # observers see the previous step's observer time
            k += 1
            if self.interrupted():
                return Stopped(k, "interrupted")
            if k == k_to:
                return Stopped(k, "done")
            own, targets, read_ns = self.read(k)
            x = self._x
            rec.k, rec.t, rec.own, rec.targets = k, t0 + k * h, own, targets
            rec.decision = rec.verify = None
            timing[0], timing[1], timing[2] = read_ns, 0, 0

    def close(self) -> None:
        pass


def compiled_steps(
    plant, fc, pilot, observers: list, *, n: int, t0: float, h: float, interrupted
) -> tuple[CompiledSteps | None, str]:
    """The compiled runs of held steps for this run, or None and why the Python ones run.

    For the built-in controller: ``fc`` its `guidance.flight.FlightComputer`, ``pilot``
    its look-ahead's `cosim.lookahead.verify.Pilot` (None without one). Called after the
    plant and the controller are set up (the FMU is instantiated); ``observers`` are the
    master's (one `TraceRecorder` holding every batch observer, or none at all).
    """
    from cosim.slaves.fmu import FMUSlave
    from cosim.slaves.system import SystemPlant

    if type(plant) is SlavePlant and type(plant.slave) is FMUSlave:
        slaves, mapping = [plant.slave], None
    elif type(plant) is SystemPlant and all(type(s) is FMUSlave for s in plant.slaves):
        slaves, mapping = list(plant.slaves), plant.kernel_plan()
    else:
        return None, "the plant is not made of FMU slaves"
    if len(observers) > 1 or any(type(o) is not TraceRecorder for o in observers):
        return None, "a per-step observer (pacer, live view) watches the run"
    tracker = fc.tracker
    if len(tracker.gains.k_bank_delay) > MAX_DELAY:
        return None, "the gains store more commands than the kernel holds"
    lib, why = load_kernel()
    if lib is None:
        return None, why
    ifaces = []
    for slave in slaves:
        iface = slave.c_interface()
        if iface is None:
            return None, f"the calls of FMU '{slave.name}' are not its C functions"
        ifaces.append(iface)
    watches = {id(s.watch) for s in slaves}
    watch = slaves[0].watch
    if len(watches) > 1:
        return None, "the plant's FMUs have different watchdogs"
    try:
        kernel = StepKernel(
            lib,
            ifaces,
            tracker,
            n_targets=plant.n_targets,
            t0=t0,
            h=h,
            output_bound=OUTPUT_BOUND,
            watched=watch is not None,
            timeout_s=None if watch is None else watch.timeout,
            mapping=mapping,
        )
    except ValueError as exc:  # a slave configured other than the kernel reads and writes
        return None, f"the step kernel cannot drive this FMU ({exc})"
    recorder = observers[0] if observers else TraceRecorder([])
    steps = CompiledSteps(kernel, plant, fc, pilot, recorder, n=n, interrupted=interrupted)
    return steps, ""


class CompiledSteps:
    """Runs of held steps in C (`StepKernel`) over a plant's FMU slaves, into the rows of
    the master's one `TraceRecorder`.

    Its explicit objects: the kernel (the FMUs' functions, the gather of a port-mapped
    plant, the timing, the tracker's constants and state), the plant (its role views and
    slaves, the own UAV's first), the flight computer
    (``fc``: its tracker and the direction it holds), the look-ahead's pilot (None
    without ``guidance.verify``: it may hold an escape's commands; the Python tracker is
    then brought up to date after every run, as the look-ahead flies a copy of it at the
    next decision, and taken back before the next), the recorder and the data link's
    known flags (`start`).
    """

    def __init__(
        self,
        kernel: StepKernel,
        plant,
        fc,
        pilot,
        recorder: TraceRecorder,
        *,
        n: int,
        interrupted: Callable[[], bool],
    ) -> None:
        self.kernel, self.plant = kernel, plant
        self.slaves = list(plant.slaves)  # in stepping order: the kernel's FMUs
        self.fc, self.pilot, self.recorder = fc, pilot, recorder
        self.n = n
        self.t0, self.h = kernel.timing.t0, kernel.timing.h
        self.interrupted = interrupted
        self.watch = self.slaves[0].watch
        self._fresh = False  # the kernel has read and checked the outputs at the stop
        self._started = False
        #: after a guarded run (`arm_guard`): (the last decision the guard took, its
        #: step), or None when it took none
        self.guided: tuple | None = None
        # armed: (n, delivers, controller, records, rows, known), the C side holding addresses
        self._guard: tuple | None = None
        self._exact_bufs: tuple | None = None  # the guard's curve search (`_exact`)

    def start(self, known) -> None:
        """Bind the trace's rows and ``known`` (the data link's flags, updated in place),
        take the tracker's state, attach the watchdog."""
        rec = self.recorder
        if not hasattr(rec, "trace"):  # no observers: a trace of its own
            rec.trace = Trace(TRACE_ROWS, self.kernel.n_targets)
        kernel, watch = self.kernel, self.watch
        kernel.bind(rec.trace)
        kernel.bind_known(known)
        kernel.load_tracker(self.fc.tracker)
        if (watch is None) != (kernel.watch is None):  # the thread would read a view not there
            raise RunError("the step kernel was built for another watchdog than the slave's")
        if watch is not None:
            watch.attach(kernel, *self.slaves)
        self._started = True

    def arm_guard(self, controller, link, k: int) -> bool:
        """Arm the guard for the next run, from the guidance step ``k`` on whose decision
        guidance just took: True when it is armed. Then the kernel flies on through
        every later guidance step whose answer it decides as guidance would, on the
        plant's outputs as the data link passes them (`cosim.master.DataLink.truth_view`):
        the "clear" nominal while the nominal direction's line stays clear of every
        region (`guidance.resolution.clear_test`), and with exact mode's search compiled
        the avoiding answers of `resolve`'s fast paths inside the flight-path envelope
        (one target: `guidance.single.one_target`; more: the compiled resolution), on the
        targets guidance knows at ``k``. `run` records those decisions as `guide` would
        have, with their causes;
        at the first guidance step the kernel does not decide the run stops and Python
        guides. Not with a watchdog (its take-over must find every decision in the
        trace) or a pilot."""
        if self.watch is not None or self.pilot is not None:
            return False
        plan = getattr(controller, "guard_plan", None)
        view = getattr(link, "truth_view", None)
        if plan is None or view is None:
            return False
        seen = view(k)
        if seen is None:
            return False
        got = plan()
        slots = np.flatnonzero(link.known).astype(np.int64)  # the targets guidance knows
        n_t = len(slots)
        if got is None or n_t == 0 or len(got.s) != 3 * n_t:
            return False
        exact = self._exact()
        if exact is None and controller.fc.decision.status != "clear":
            return False  # only clear steps to fly: the next one would stop the guard
        every = got.every
        # a call makes at most a trace's rows of steps: a record per guidance step
        records = np.empty((self.recorder.trace.rows // max(1, every) + 2, 5 + 4 * n_t))
        s_rows = np.array(got.s, float)
        m_rows = 1.0 / (s_rows * s_rows)  # as plain_one's conflict test takes them
        g = self.kernel.guard
        g.on, g.check_first, g.every, g.dead_reckon = 1, 0, every, int(seen[0])
        g.V, g.look, g.rounding = got.V, got.look, DISCRIMINANT_ROUNDING
        g.n[:] = got.n
        g.m, g.rec, g.cap, g.count = m_rows.ctypes.data, records.ctypes.data, len(records), 0
        g.n_known, g.known = n_t, slots.ctypes.data
        psi_n, gamma_n = reference_angles(got.n)
        vertical = psi_n is None  # the tracker keeps its heading reference (stepper.c)
        g.psi_n, g.gamma_n, g.vertical_n = 0.0 if vertical else psi_n, gamma_n, int(vertical)
        g.s, g.g_max, g.avoid = s_rows.ctypes.data, got.g_max, 0
        if exact is not None:
            inp, circle_at, work = exact
            inp[0], inp[1:4] = got.V, got.n
            g.avoid, g.exact_in, g.circle = 1, inp.ctypes.data, circle_at
            g.work, g.work_n = work.ctypes.data, len(work)
        self._guard = (got.n, seen[1], controller, records, (m_rows, s_rows, slots), link.known)
        return True

    def _exact(self):
        """The guard's compiled search (`cosim.kernel.exact`): (its input buffer, the
        sample angles' address, a workspace), or None when exact mode's search is not
        this library's (``COSIM_EXACT_KERNEL=0``, none installed). The workspace grows
        to what a step the guard handed back lacked (``work_need``)."""
        bufs, need = self._exact_bufs, self.kernel.guard.work_need
        if bufs is None:
            kernel = exact_kernel()
            if not isinstance(kernel, CompiledExact) or kernel.library is not self.kernel.lib:
                return None
            inp = np.array([*kernel.header, *(0.0,) * (9 * self.kernel.n_targets)])
            bufs = self._exact_bufs = (inp, kernel.circle_at, np.empty(GUARD_WORK))
        if need > len(bufs[2]):
            bufs = self._exact_bufs = (bufs[0], bufs[1], np.empty(need))
            self.kernel.guard.work_need = 0
        return bufs

    def _guarded(self, tr: Trace, last) -> None:
        """The decisions the guard took in the kernel's last call, into the trace as
        `guide` and the event loop would have recorded them (`decision_cause`)."""
        g = self.kernel.guard
        count, g.count = g.count, 0
        if not count:
            return
        n, delivers, _, records, _, known = self._guard
        if not self.recorder.reads_guidance:  # no observer reads the events: the last only
            last = _guard_decision(n, records[count - 1], self.kernel.guard.n_known)
            self.guided = (last, int(records[count - 1, 0]))
            return
        t0, h, n_t = self.t0, self.h, self.kernel.guard.n_known
        knowns = np.repeat(known[None, :], count, axis=0)
        for i, row in enumerate(records[:count]):
            k = int(row[0])
            dec = _guard_decision(n, row, n_t)
            cause = decision_cause(dec, last, delivers, False)
            tr.guidance.append(GuidanceEvent(k, t0 + k * h, dec, dec.direction, knowns[i], cause))
            last = dec
        self.guided = (last, k)

    def read(self, k: int):
        if self._fresh:  # read and checked by the kernel at the end of its run
            own, targets = self.plant.last_read()
            return own, targets, self.kernel.stop.read_ns
        c0 = time.perf_counter_ns()  # the first step, or outputs the kernel found bad
        own, targets = self.plant.read()
        check_outputs(k, self.t0 + k * self.h, own, own.tolist(), targets)
        return own, targets, time.perf_counter_ns() - c0

    def run(self, rec: StepRecord, k_to: int) -> Stopped:
        kernel = self.kernel
        tr = self.recorder.trace
        k = rec.k
        if tr.n == 0:
            tr.k0 = k
        if rec.decision is not None or k == 0:  # as TraceRecorder.step_complete records it
            tr.guidance.append(
                GuidanceEvent(
                    k, rec.t, rec.decision, rec.direction, rec.known.copy(), rec.cause,
                    rec.verify, rec.picture,
                )
            )  # fmt: skip
        timing, first = rec.timing_ns, kernel.first
        # late_us stays 0 (no pacer); the kernel copies the known flags into the rows
        first[0], first[1], first[2], first[3] = timing[0], timing[1], timing[2], timing[5]
        psi_ref, gamma_ref = reference_angles(self.fc.held_direction)
        guard = self._guard
        self.guided = None
        try:
            return self._runs(rec, k_to, k, tr, timing, first, psi_ref, gamma_ref, guard)
        finally:
            if guard is not None:  # disarmed after each run; the controller flies the last
                self.kernel.guard.on = 0
                self._guard = None
                if self.guided is not None:
                    guard[2].adopt(self.guided[0])

    def _runs(self, rec, k_to, k, tr, timing, first, psi_ref, gamma_ref, guard) -> Stopped:
        kernel, pilot, tracker = self.kernel, self.pilot, self.fc.tracker
        while True:
            if tr.n == 0:  # a fresh trace (handed over mid-run): its rows start here
                tr.k0 = k
            k_end = min(k_to, tr.k0 + tr.rows)
            hold = None
            if pilot is not None:  # what cosim.lookahead.verify.Pilot.command does, a run at a time
                if pilot.left > 0:
                    k_end = min(k_end, k + pilot.left)
                    hold = pilot.hold
                elif pilot.hold is not None:
                    pilot.release()  # the hold is over: the tracker, reference restarted
                kernel.load_tracker(tracker)
            code = kernel.steps(k, k_end, tr.k0, psi_ref, gamma_ref, hold)
            if code == TAKEN_OVER:  # the watchdog thread finalises the run: touch nothing
                self.watch.taken_over()
            if guard is not None:
                self._guarded(tr, rec.decision if self.guided is None else self.guided[0])
                kernel.guard.check_first = 1  # a next call starts where this one stopped
                if self.guided is not None:  # and flies what the guard decided last
                    psi_ref, gamma_ref = reference_angles(self.guided[0].direction.tolist())
            self._fresh = code in (DONE, STOPPED, GUIDE)
            stop = kernel.stop
            k_stop = stop.k
            if pilot is not None:
                kernel.store_tracker(tracker)
                if hold is not None:
                    pilot.left -= k_stop - k  # the held steps flown
            tr.n = k_stop - tr.k0
            if k_stop > k or code in (SET_FAILED, STEP_FAILED, TIMED_OUT):
                rec.phi_com, rec.theta_com = stop.phi_com, stop.theta_com
            self._stepped_to(code, k_stop)
            if code not in (DONE, STOPPED, GUIDE):
                # the step at k_stop did not complete: nor did its guidance decision
                # (the Python runs record both when the step is done)
                tr.guidance = [ev for ev in tr.guidance if ev.k < k_stop]
                self._stopped(code)
                return Stopped(k_stop, "bad outputs")
            c4 = time.perf_counter_ns()
            observers_ns = 0
            if tr.n == tr.rows:
                self.recorder.flush()
                observers_ns = time.perf_counter_ns() - c4
            timing[5] = observers_ns  # shown in the next row, as the Python runs do
            if self.interrupted():
                return Stopped(k_stop, "interrupted")
            if code == STOPPED:
                return Stopped(k_stop, "stopped")
            if k_stop == k_to or code == GUIDE:
                return Stopped(k_stop, "done")
            # the trace was full or a hold ended: on from k_stop, nothing to do in between
            k = k_stop
            first[0], first[1], first[2], first[3] = stop.read_ns, 0, 0, observers_ns

    def close(self) -> None:
        if not self._started:
            return
        self.kernel.store_tracker(self.fc.tracker)
        if self.watch is not None:
            self.watch.attach(None)

    def _stepped_to(self, code: int, k_stop: int) -> None:
        """Tell each slave how far it has stepped (where its messages place its outputs):
        to ``k_stop``, or, where a doStep failed, the FMUs before it one step further (as
        the Python runs leave them)."""
        t0, h = self.t0, self.h
        done = self.kernel.stop.fmu if code in (STEP_FAILED, TIMED_OUT, TAKEN_OVER) else 0
        for m, slave in enumerate(self.slaves):
            k = k_stop + 1 if m < done else k_stop
            slave.stepped_to(k, t0 + (k - 1) * h, h)

    def _stopped(self, code: int) -> None:
        """Act on a run of steps the kernel ended early: raise what the Python runs
        raise, or return to let the next read report bad outputs."""
        stop, watch, n = self.kernel.stop, self.watch, self.n
        slave = self.slaves[stop.fmu]
        k = stop.k
        t = self.t0 + k * self.h
        if code == BAD_OUTPUTS:
            return  # the next read at k reads the same outputs and raises the same error
        if code == GET_FAILED:  # raised now: after Error or Fatal no second call
            raise slave.call_failed("get outputs", stop.status)
        if code == SET_FAILED:
            raise slave.call_failed("set inputs", stop.status)
        if code == STEP_FAILED:
            exc = slave.call_failed(f"doStep at t = {t:.6f} s", stop.status)
            raise RunError(f"step {k} of {n} (t = {t:.6f} s): {exc}")
        if code == TIMED_OUT:
            exc = watch.overrun(slave, t, stop.took_s)
            raise RunError(f"step {k} of {n} (t = {t:.6f} s): {exc}")
        raise RunError(f"the step kernel stopped with code {code} at step {k}")
