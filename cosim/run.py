"""Run a scenario: the importable core of ``cosim run``.

:func:`run_observers` is the one place that assembles a run's observers (the summary,
the pacer, the live view, the MCAP log, the progress bar, then any more), for
``cosim run`` and for every sweep case alike.
"""

from __future__ import annotations

import contextlib
import pathlib
import signal
import threading
from collections.abc import Callable, Sequence

from cosim.errors import InputError, RunError
from cosim.gains import scenario_gains
from cosim.kernel.binding import load_kernel
from cosim.log.live import LiveObserver
from cosim.log.writer import McapObserver, new_log_path
from cosim.margins import scenario_margin
from cosim.master import Master
from cosim.observers import Observer, Pacer, ProgressObserver
from cosim.paths import check_writable_folder, nearest_existing
from cosim.scenario import Scenario, load_scenario
from cosim.slaves.base import Plant
from cosim.slaves.factory import make_plant
from cosim.slaves.unpack import remove_all_extractions
from cosim.summary import RunResult, SummaryObserver, check_memory
from cosim.watchdog import Watchdog

__all__ = ["check_log_dir", "log_write_error", "run_observers", "run_scenario"]


def run_observers(
    *,
    log_path: pathlib.Path | None = None,
    realtime: float | None = None,
    progress: bool = False,
    extra: Sequence[Observer] = (),
    live_port: int | None = None,
    live_host: str = "127.0.0.1",
    announce: Callable[[str], None] | None = None,
) -> tuple[SummaryObserver, list[Observer]]:
    """The observers of a run, in the order they must be told, and its summary.

    The summary comes first; the pacer (``realtime``) before the log, which records how
    late each step ended; the live view (``live_port``: a Foxglove WebSocket server on
    ``live_host``, which calls ``announce`` with its address) after the pacer and before
    the log, so a port that is taken stops the run before the log file is created; the
    log (``log_path``, an MCAP file that does not exist yet); the progress bar; then
    ``extra``, which see every step already logged; last the live view's closer, which
    stops its server once the log is finalised.
    """
    summary = SummaryObserver()
    obs: list[Observer] = [summary]
    if realtime is not None:
        obs.append(Pacer(realtime))
    live = None
    if live_port is not None:
        live = LiveObserver(live_port, host=live_host, realtime=realtime, announce=announce)
        obs.append(live)
    if log_path is not None:
        summary.log_path = str(log_path)
        obs.append(McapObserver(log_path, summary=summary))
    if progress:
        obs.append(ProgressObserver())
    obs.extend(extra)
    if live is not None:
        obs.append(live.closer)  # the live server stops last, once the log is finalised
    return summary, obs


def run_scenario(
    scenario: str | pathlib.Path | Scenario,
    *,
    log_dir: str | pathlib.Path | None = None,
    log: bool | None = None,
    plant: Plant | None = None,
    observers: Sequence[Observer] = (),
    progress: bool = False,
    realtime: float | None = None,
    live_port: int | None = None,
    live_host: str = "127.0.0.1",
    announce: Callable[[str], None] | None = None,
    step_timeout_s: float | None = None,
    hard_stop: bool = False,
) -> RunResult:
    """Run one scenario to the end and return its result.

    Parameters
    ----------
    scenario : path or Scenario
        A scenario file or an already loaded scenario.
    log_dir : path, optional
        Where the MCAP log goes (default: the scenario's ``log.dir``, relative to the
        current directory).
    log : bool, optional
        Write the MCAP log (default: the scenario's ``log.mcap``).
    plant : Plant, optional
        The plant to fly (default: what the scenario names; the built-in FMU).
    observers : list, optional
        More observers, told after the summary and the log.
    progress : bool
        Show a progress bar (on a terminal, for runs longer than about a second).
    realtime : float, optional
        Pace the run at this multiple of real time.
    live_port : int, optional
        Also serve the run live to Foxglove on this port (0: any free port), over the
        Foxglove WebSocket protocol, with the log's topics (:mod:`cosim.log.live`); pair
        it with ``realtime`` to watch it at the pace of the wall clock.
    live_host : str
        The address the live server binds (default loopback only).
    announce : callable, optional
        Called with the live server's ``ws://`` address once it listens.
    step_timeout_s : float, optional
        Longest an FMU's ``doStep`` may take (default: the scenario's
        ``simulation.step_timeout_s``); a longer one is a RunError once it returns.
    hard_stop : bool
        ``cosim run``: also watch from a thread (:mod:`cosim.watchdog`), which ends the
        process, the log finalised, when a ``doStep`` overruns the timeout or a second
        SIGINT comes during one. Never for a run inside another program.
    """
    scn = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    check_memory(scn)  # a trajectory that cannot fit is refused before anything runs
    logging = scn.log_mcap if log is None else log
    if logging:
        log_dir = check_log_dir(log_dir if log_dir is not None else scn.log_dir)
    # a controller FMU brings its own tracker: no gains to design or read
    gains = scenario_gains(scn) if scn.controller_fmu is None else None
    margin = scenario_margin(scn)
    if plant is None:
        plant = make_plant(scn)
    log_path = None
    if logging:
        try:
            log_path = new_log_path(log_dir, scn.name)
        except OSError as exc:
            raise InputError(f"{log_dir}: cannot use the log folder ({exc})") from None
    summary, obs = run_observers(
        log_path=log_path,
        realtime=realtime,
        progress=progress,
        extra=observers,
        live_port=live_port,
        live_host=live_host,
        announce=announce,
    )
    master = Master(scn, plant, gains, margin, obs)
    source = "--step-timeout" if step_timeout_s is not None else "simulation.step_timeout_s"
    timeout = step_timeout_s if step_timeout_s is not None else scn.step_timeout_s
    watch = None
    if timeout is not None or hard_stop:
        watch = Watchdog(
            timeout, source=source, start_s=scn.start_s, step_s=scn.step_s, n_steps=scn.n_steps
        )
    try:
        if master.compiled and scn.controller_fmu is None:
            # the step kernel is built (or taken from the cache) here, before the run's
            # own signal handlers: SIGINT and SIGTERM stop a long compilation at once
            load_kernel()
        with _interrupt_to_flag(master), _watching(watch, master, summary, hard_stop):
            try:
                master.run()
            except RunError as exc:
                full = log_write_error(obs)
                if summary.log_path is None or str(exc) == full:
                    raise
                raise RunError(f"{exc} (the log up to the fault: {summary.log_path})") from exc
    finally:
        plant.terminate()  # again: the master skips it when the set-up itself fails
    full = log_write_error(obs)
    if full is not None:  # the disk filled while the last steps were written
        raise RunError(full)
    assert summary.result is not None
    return summary.result


@contextlib.contextmanager
def _watching(watch: Watchdog | None, master: Master, summary: SummaryObserver, hard: bool):
    """Time the plant's and a controller FMU's doStep calls with ``watch`` (and,
    ``hard``, from its thread)."""
    if watch is None:
        yield
        return
    slaves = [s for s in getattr(master.plant, "slaves", ()) if hasattr(s, "watch")]
    fmu_controller = getattr(getattr(master, "controller", None), "slave", None)
    if hasattr(fmu_controller, "watch"):  # a controller FMU steps like a plant's FMU
        slaves.append(fmu_controller)
    for s in slaves:
        s.watch = watch

    def finalise(status: str, message: str) -> str | None:
        observers, master.observers = master.observers, []  # told once, here
        for obs in observers:
            obs.simulation_finished(status, message)
        return summary.log_path

    if hard:
        watch.start(finalise, remove_all_extractions)
    try:
        yield
    finally:
        watch.stop()
        for s in slaves:
            s.watch = None


def log_write_error(observers: Sequence[Observer]) -> str | None:
    """Why a run's MCAP log could not be written (a full disk), or None."""
    for obs in observers:
        if isinstance(obs, McapObserver) and obs.write_error is not None:
            return obs.write_error
    return None


def check_log_dir(log_dir: str | pathlib.Path) -> pathlib.Path:
    """The log folder, checked before anything runs: a folder, or creatable as one, that
    can be written (a real probe: a file created and removed) and has space.

    Nothing is left behind here; the log file itself is created (exclusively, never over
    an existing file) when the run starts.
    """
    log_dir = pathlib.Path(log_dir)
    probe = nearest_existing(log_dir)
    if not probe.is_dir():
        what = "the log folder" if probe == log_dir else f"the log folder {log_dir}: its parent"
        raise InputError(f"{probe}: {what} (--log-dir, or log.dir in the scenario) is not a folder")
    check_writable_folder(log_dir, "the log folder (--log-dir, or log.dir in the scenario)")
    return log_dir


@contextlib.contextmanager
def _interrupt_to_flag(master: Master):
    """SIGINT or SIGTERM stops the master at the next step boundary instead of mid-step.

    The run then finishes as "interrupted": its log is closed whole and says so.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum, frame):
        master.interrupted = True

    signals = (signal.SIGINT, signal.SIGTERM)
    previous = [signal.signal(sig, handler) for sig in signals]
    try:
        yield
    finally:
        for sig, old in zip(signals, previous, strict=True):
            signal.signal(sig, old)
