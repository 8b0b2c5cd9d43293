"""The master's loop with the steps between guidance updates made by the step kernel.

`compiled_plan` says whether a run can use it: the built-in controller (with or without
the plant-verified look-ahead), one FMU slave behind a `cosim.slaves.base.SlavePlant`,
only batch observers (the log, the summary, the progress bar) and the kernel library at
hand. `run_compiled` is then the master's loop: at every *event* step (a guidance step,
a data-link sample or delivery, the last step and the first row of a trace) it does in
Python what `cosim.master.Master` does every step (read and check the outputs, update the
data link, run guidance, record the decision), then hands the kernel the steps up to
the next event: it reads, checks, runs the tracker on the held direction, writes the
commands, calls doStep and fills the trace's rows, in C. With the look-ahead
(`cosim.lookahead.verify`) the Python tracker is brought up to date before each guidance decision
(the verifier flies a copy of it ahead, and may change it) and taken back after, and an
escape's held commands are flown by the kernel as runs of held steps (what
`cosim.lookahead.verify.Pilot.command` does step by step). The results are those of the Python
loop bit for bit (tests/cosim/kernel/test_kernel.py runs both).
"""

from __future__ import annotations

import time
from collections.abc import Callable

from cosim.errors import RunError
from cosim.kernel.binding import (
    BAD_OUTPUTS,
    DONE,
    GET_FAILED,
    MAX_DELAY,
    SET_FAILED,
    STEP_FAILED,
    STOPPED,
    TAKEN_OVER,
    TIMED_OUT,
    StepKernel,
    load_kernel,
)
from cosim.observers import TRACE_ROWS, GuidanceEvent, StepRecord, Trace, TraceRecorder
from cosim.slaves.base import OUTPUT_BOUND, SlavePlant, check_outputs
from guidance.tracker import reference_angles

__all__ = ["compiled_plan", "run_compiled"]


def compiled_plan(master) -> tuple[StepKernel | None, str]:
    """The kernel for this master's run, or None and why the Python loop runs instead.

    Called after the plant and the controller are set up (the FMU is instantiated).
    """
    from cosim.controller.builtin import PythonController
    from cosim.slaves.fmu import FMUSlave

    ctl, plant = master.controller, master.plant
    if type(ctl) is not PythonController:
        return None, "the controller is not the built-in one"
    if type(plant) is not SlavePlant or type(plant.slave) is not FMUSlave:
        return None, "the plant is not one FMU without a port map"
    obs = master.observers  # the master's one TraceRecorder, holding every batch observer
    if len(obs) > 1 or any(type(o) is not TraceRecorder for o in obs):
        return None, "a per-step observer (pacer, live view) watches the run"
    if len(ctl.fc.tracker.gains.k_bank_delay) > MAX_DELAY:
        return None, "the gains store more commands than the kernel holds"
    lib, why = load_kernel()
    if lib is None:
        return None, why
    slave = plant.slave
    iface = slave.c_interface()
    if iface is None:
        return None, "the FMU's calls are not its C functions"
    watch = slave.watch
    try:
        kernel = StepKernel(
            lib,
            iface,
            ctl.fc.tracker,
            n_targets=plant.n_targets,
            t0=master.scn.start_s,
            h=master.scn.step_s,
            output_bound=OUTPUT_BOUND,
            watched=watch is not None,
            timeout_s=None if watch is None else watch.timeout,
        )
    except ValueError as exc:  # a slave configured other than the kernel reads and writes
        return None, f"the step kernel cannot drive this FMU ({exc})"
    return kernel, ""


def _next_event(k: int, n: int, fc, link, n_targets: int) -> int:
    """The first step after ``k`` on which Python has to act."""
    nxt = n
    if fc.mode != "off":
        nxt = min(nxt, (k // fc.every + 1) * fc.every)
    if n_targets:
        upd = link.next_update(k)
        if upd is not None:
            nxt = min(nxt, upd)
    return nxt


def run_compiled(master, kernel: StepKernel, cause: Callable) -> None:
    """The master's loop (`cosim.master.Master._loop`) with the kernel between events.

    ``cause(decision, last, report, goal)`` is the master's reason for a decision.
    """
    scn = master.scn
    plant, controller, link = master.plant, master.controller, master.datalink
    slave = plant.slave
    fc = controller.fc
    n, h, t0 = scn.n_steps, scn.step_s, scn.start_s
    n_t = len(scn.targets)
    clock = time.perf_counter_ns
    recorder = master.observers[0] if master.observers else TraceRecorder([])
    if not master.observers:
        recorder.trace = Trace(TRACE_ROWS, n_t)
    tr = recorder.trace
    kernel.bind(tr)
    kernel.bind_known(link.known)
    kernel.load_tracker(fc.tracker)
    first = kernel.first
    # the plant-verified look-ahead (cosim.lookahead.verify): it reads and changes the Python
    # tracker at guidance decisions, and its pilot may hold an escape's commands
    pilot = None if controller.verifier is None else controller.verifier.pilot
    watch = slave.watch
    if (watch is None) != (kernel.watch is None):  # the thread would read a view not there
        raise RunError("the step kernel was built for another watchdog than the slave's")
    if watch is not None:
        watch.attach(kernel, slave)

    own0, tg0 = plant.read()
    rec = StepRecord(k=0, t=t0, own=own0, targets=tg0, known=link.known, reports=link.out)
    direction = scn.velocity / scn.speed
    psi_ref, gamma_ref = reference_angles(fc.held_direction)
    last, last_k, why = None, -1, ""
    phi_com = theta_com = 0.0
    observers_ns = 0  # the hand-over's time, shown in the next row (as the Python loop)
    fresh = False  # the kernel has read and checked the outputs at k (its last run DONE)
    k = 0
    try:
        while True:
            c0 = clock()
            t = t0 + k * h
            if fresh:
                own, targets = plant.last_read()
                c1 = clock()
                read_ns = kernel.stop.read_ns
            else:  # the first step, or outputs the kernel found bad: read (and raise)
                own, targets = plant.read()
                check_outputs(k, t, own, own.tolist(), targets)
                c1 = clock()
                read_ns = c1 - c0
            if n_t:
                link.update(k, t, own, targets)
            c2 = clock()
            if k == n:  # the final state: recorded as the Python loop records it
                rec.k, rec.t, rec.own, rec.targets = k, t, own, targets
                rec.known, rec.reports = link.known, link.out
                rec.decision = rec.verify = None
                rec.final = True
                rec.phi_com, rec.theta_com = phi_com, theta_com
                rec.direction = direction
                timing = rec.timing_ns
                timing[0], timing[1] = read_ns, c2 - c1
                timing[2] = timing[3] = timing[4] = 0
                timing[5] = observers_ns
                recorder.step_complete(rec)
                return
            if pilot is not None:
                kernel.store_tracker(fc.tracker)  # the look-ahead flies a copy of it
            upd = controller.guide(k, t, own, link.out, link.known)
            if upd is not None:
                dec, direction = upd.decision, upd.direction
                why = cause(dec, last, link.delivered_k > last_k, upd.goal_reached)
                last, last_k = dec, k
                psi_ref, gamma_ref = reference_angles(fc.held_direction)
            c3 = clock()
            if tr.n == 0:
                tr.k0 = k
            dec = None if upd is None else upd.decision
            if dec is not None or k == 0:  # as TraceRecorder.step_complete records them
                tr.guidance.append(
                    GuidanceEvent(
                        k, t, dec, direction,
                        link.known.copy(), why, None if upd is None else upd.verify,
                        None if upd is None else upd.picture,
                    )
                )  # fmt: skip
            k_end = min(_next_event(k, n, fc, link, n_t), tr.k0 + tr.rows)
            hold = None
            if pilot is not None:  # what cosim.lookahead.verify.Pilot.command does, a run at a time
                if pilot.left > 0:
                    k_end = min(k_end, k + pilot.left)
                    hold = pilot.hold
                elif pilot.hold is not None:
                    pilot.release()  # the hold is over: the tracker, reference restarted
                kernel.load_tracker(fc.tracker)
            # late_us stays 0 (no pacer); the kernel copies link.known into the rows
            first[0], first[1], first[2], first[3] = read_ns, c2 - c1, c3 - c2, observers_ns
            code = kernel.steps(k, k_end, tr.k0, psi_ref, gamma_ref, hold)
            if code == TAKEN_OVER:  # the watchdog thread finalises the run: touch nothing
                watch.taken_over()
            fresh = code in (DONE, STOPPED)
            stop = kernel.stop
            k_stop = stop.k
            if hold is not None:
                pilot.left -= k_stop - k  # the held steps flown
            tr.n = k_stop - tr.k0
            if k_stop > k or code in (SET_FAILED, STEP_FAILED, TIMED_OUT):
                phi_com, theta_com = stop.phi_com, stop.theta_com
            slave.stepped_to(k_stop, t0 + (k_stop - 1) * h, h)
            if code not in (DONE, STOPPED):
                # the step at k_stop did not complete: nor did its guidance decision
                # (the Python loop records both when the step is done)
                tr.guidance = [ev for ev in tr.guidance if ev.k < k_stop]
                _stopped(code, kernel, slave, watch, n, t0, h)
            c4 = clock()
            observers_ns = 0
            if tr.n == tr.rows:
                recorder.flush()
                observers_ns = clock() - c4
            if master.interrupted:
                return
            k = k_stop
    finally:
        kernel.store_tracker(fc.tracker)
        if watch is not None:
            watch.attach(None)


def _stopped(code: int, kernel: StepKernel, slave, watch, n: int, t0: float, h: float) -> None:
    """Act on a run of steps the kernel ended early: raise what the Python loop raises,
    or return to let the next event step read (and report) bad outputs."""
    stop = kernel.stop
    k = stop.k
    t = t0 + k * h
    if code == BAD_OUTPUTS:
        return  # the event step at k reads the same outputs and raises the same error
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
