"""The doStep watchdog: a stalled FMU ends the run as a fault, a second Ctrl-C ends it at once.

The master's loop cannot be interrupted while the main thread is inside an FMU's
``doStep`` (a C call): Python runs signal handlers only when the call returns, so a
``doStep`` that hangs would hang the run, and SIGINT with it. The watchdog has two parts:

- the FMU slave (:class:`cosim.slaves.fmu.FMUSlave`) stamps the start of every
  ``doStep`` on it (:meth:`Watchdog.begin`, two attribute writes) and checks the time
  when it returns (:meth:`Watchdog.done`): a step that took longer than the timeout is
  a RunError (``simulation.step_timeout_s`` or ``--step-timeout``). That is all an
  in-process run (the API, a sweep case) gets.
- ``cosim run`` also starts a thread (:meth:`Watchdog.start`) that waits on the file
  descriptor :func:`signal.set_wakeup_fd` writes signal numbers to from C, so it sees
  SIGINT and SIGTERM even while the main thread is stuck. When a ``doStep`` overruns
  the timeout, or a second signal arrives during one ``doStep``, the thread closes the
  run's observers itself (the log is finalised with every complete step, marked failed
  or interrupted), removes the unpacked FMUs, prints one message and ends the process
  (exit code 1, or 130 for the signals): the stuck call is never waited for.

When the master's compiled loop (:mod:`cosim.kernel`) makes the doStep calls, it stamps
them in C instead: a ``seq`` number (odd during step k's doStep) with its start time,
which the thread reads (:meth:`Watchdog.attach`); the thread takes a run over with an
atomic exchange on ``seq`` and the loop, when its doStep returns, with another, so
exactly one of them goes on.

Cost per step: in the Python loop two attribute writes, a ``time.monotonic()`` call and
an uncontended lock in ``done``, about 0.3 us (measured in a micro-benchmark in the
previous round); in the compiled loop two clock reads and two atomic operations.
"""

from __future__ import annotations

import os
import select
import signal
import sys
import threading
import time
from collections.abc import Callable

from cosim.errors import RunError

__all__ = ["POLL_S", "Watchdog"]

#: How often the thread looks at the clock while a timeout is set.
POLL_S = 0.05

_monotonic = time.monotonic
_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Watchdog:
    """Times each ``doStep`` (see the module notes).

    Parameters
    ----------
    timeout_s : float or None
        Longest a ``doStep`` may take; None: no limit (the thread still sees signals).
    source : str
        Where the timeout came from, for messages (``simulation.step_timeout_s``).
    start_s, step_s, n_steps : float, float, int
        The run's time grid, to name the step in messages.
    """

    def __init__(
        self,
        timeout_s: float | None,
        *,
        source: str = "simulation.step_timeout_s",
        start_s: float = 0.0,
        step_s: float = 1.0,
        n_steps: int = 0,
    ) -> None:
        self.timeout = timeout_s
        self.limit = float("inf") if timeout_s is None else float(timeout_s)
        self.source = source
        self.start_s, self.step_s, self.n_steps = start_s, step_s, n_steps
        # the doStep in progress: when it began (monotonic s), its time, which FMU
        self.since: float | None = None
        self.t = 0.0
        self.slave: object = None
        self.fired: str | None = None  # set by the thread when it ends the run
        # a compiled loop (cosim.kernel) making the doStep calls: its view replaces
        # the slaves' stamps (see attach)
        self.kernel: object = None
        self._kernel_slaves: tuple = ()
        self._lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._pipe: tuple[int, int] | None = None
        self._old_fd = -1

    # -- the slave's side (every step) ----------------------------------------------

    def begin(self, slave: object, t: float) -> None:
        """A ``doStep`` from ``t`` starts now (FMUSlave.do_step inlines this)."""
        self.slave = slave
        self.t = t
        self.since = _monotonic()

    def done(self) -> None:
        """The ``doStep`` returned: raise RunError if it took longer than the timeout."""
        lock = self._lock
        lock.acquire()  # against the thread deciding, at this moment, to end the run
        since = self.since
        self.since = None
        fired = self.fired
        lock.release()
        if fired is not None:  # the thread is finalising the run and ending the process
            threading.Event().wait()
        if since is not None and _monotonic() - since > self.limit:
            raise RunError(
                f"{self._who()}: doStep at t = {self.t:.6f} s took "
                f"{_monotonic() - since:.3g} s, longer than {self.source} = {self.timeout:g} s"
            )

    # -- a compiled loop's side (cosim.kernel.loop) -------------------------------------

    def attach(self, kernel: object, *slaves: object) -> None:
        """The step kernel (a `cosim.kernel.binding.StepKernel` built with ``watched``)
        makes the doStep calls of ``slaves`` (in its stepping order) from now on: the
        thread reads the doStep in progress, and which slave's it is, from the kernel's
        view, and takes the run over through it (an atomic exchange, so a step that
        returns at that moment either sees it or is not taken over). ``None``: back to
        the slaves' own stamps."""
        self.kernel = kernel
        self._kernel_slaves = slaves
        if slaves:
            self.slave = slaves[0]

    def overrun(self, slave: object, t: float, took_s: float) -> str:
        """The message of a doStep at ``t`` that took ``took_s`` (what `done` raises)."""
        self.slave, self.t = slave, t
        return (
            f"{self._who()}: doStep at t = {t:.6f} s took {took_s:.3g} s, longer than "
            f"{self.source} = {self.timeout:g} s"
        )

    def taken_over(self) -> None:
        """The thread has taken the run over (it finalises and ends the process): wait."""
        threading.Event().wait()

    def _current(self) -> tuple[object, float | None]:
        """``(token, elapsed)`` of the doStep in progress (``(None, None)`` between
        steps): the token names that one doStep, ``elapsed`` is how long it has run, s.
        With a kernel attached, its doStep if one is in progress (timed on the kernel's
        own clock), else the slaves' own (the look-ahead's fly-ahead steps the FMU from
        Python)."""
        kernel = self.kernel
        if kernel is not None:
            seq = kernel.watch_seq()
            if seq > 0 and seq % 2 == 1:
                view = kernel.watch
                self.t = view.t
                slaves = self._kernel_slaves
                if slaves:  # the FMU whose doStep this is
                    self.slave = slaves[kernel.fmu_of(seq) % len(slaves)]
                return ("kernel", seq), kernel.elapsed_s(view.since)
        since = self.since
        if since is None:
            return None, None
        return ("slave", since), _monotonic() - since

    def _who(self) -> str:
        s = self.slave
        name, path = getattr(s, "name", "plant"), getattr(s, "path", None)
        return f"FMU '{name}'" + (f" ({path.name})" if path is not None else "")

    def _step(self) -> str:
        k = round((self.t - self.start_s) / self.step_s)
        return f"step {k} of {self.n_steps} (t = {self.t:.6f} s)"

    # -- the thread (cosim run) ------------------------------------------------------

    def start(
        self,
        finalise: Callable[[str, str], str | None],
        cleanup: Callable[[], None] = lambda: None,
    ) -> None:
        """Start the thread (main thread only). ``finalise(status, message)`` closes the
        run's observers and returns where its log is; ``cleanup()`` removes what the run
        unpacked. Call :meth:`stop` when the run is over."""
        if threading.current_thread() is not threading.main_thread():
            return
        r, w = os.pipe()
        os.set_blocking(r, False)
        os.set_blocking(w, False)
        try:
            self._old_fd = signal.set_wakeup_fd(w, warn_on_full_buffer=False)
        except ValueError:  # pragma: no cover - not the main thread after all
            os.close(r)
            os.close(w)
            return
        self._pipe = (r, w)
        self._finalise, self._cleanup = finalise, cleanup
        self._thread = threading.Thread(target=self._watch, name="cosim-watchdog", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Stop the thread and give the wakeup fd back."""
        if self._pipe is None:
            return
        r, w = self._pipe
        signal.set_wakeup_fd(self._old_fd)
        try:
            os.write(w, b"\0")  # 0 is no signal: the thread's cue to end
        except OSError:  # pragma: no cover - a full pipe is read by the thread anyway
            pass
        if self._thread is not None:
            self._thread.join(timeout=5)
        os.close(r)
        os.close(w)
        self._pipe = self._thread = None

    def _watch(self) -> None:
        r = self._pipe[0]  # type: ignore[index]
        first_signal_during: object = None  # the token of the doStep a signal came in
        while True:
            wait = POLL_S if self.timeout is not None else None
            ready, _, _ = select.select([r], [], [], wait)
            if ready:
                try:
                    data = os.read(r, 512)
                except BlockingIOError:  # pragma: no cover
                    data = b""
                for sig in data:
                    if sig == 0:
                        return
                    if sig not in _SIGNALS:
                        continue
                    kernel = self.kernel
                    if kernel is not None:  # the master's handler runs only between runs
                        kernel.request_stop()  # of steps: end this one at the next step
                    token, _ = self._current()
                    if token is None:  # between steps: the master's handler sees it
                        first_signal_during = None
                    elif first_signal_during == token:  # a second one in the same doStep
                        self._fire(
                            token,
                            "interrupted",
                            f"a second {signal.Signals(sig).name} during a doStep that had not "
                            f"returned ({self._step()}, {self._who()})",
                            130,
                        )
                    else:
                        first_signal_during = token
            token, elapsed = self._current()
            if elapsed is not None and elapsed > self.limit:
                self._fire(
                    token,
                    "failed",
                    f"{self._step()}: {self._who()}: doStep did not return within "
                    f"{self.source} = {self.timeout:g} s; the run is stopped as a fault",
                    1,
                )

    def _fire(self, token: object, status: str, message: str, code: int) -> None:
        with self._lock:
            kind, value = token  # type: ignore[misc]
            if kind == "kernel":
                if not self.kernel.take_over(value):  # the step returned meanwhile
                    return
            elif self.since != value:  # the step returned meanwhile: nothing to do
                return
            self.fired = message
        try:
            where = self._finalise(status, message)
        except BaseException as exc:  # still end the process, and say why the log is not
            where = None
            message += f" (closing the log failed: {type(exc).__name__}: {exc})"
        try:
            self._cleanup()
        finally:
            if status == "interrupted":
                tail = f"; the log {where} is closed and marked interrupted" if where else ""
                text = f"cosim: interrupted: {message}{tail}\n"
            else:
                tail = f" (the log up to the fault: {where})" if where else ""
                text = f"cosim: error: {message}{tail}\n"
            try:
                sys.stdout.flush()
                sys.stderr.write(text)
                sys.stderr.flush()
            finally:
                os._exit(code)
