"""Run a scenario: the importable core of ``cosim run``."""

from __future__ import annotations

import contextlib
import functools
import os
import pathlib
import signal
import threading
import time

from cosim.errors import InputError, RunError
from cosim.master import Master, Observer, RunContext, StepRecord
from cosim.scenario import Scenario, load_scenario
from cosim.summary import RunResult, SummaryObserver


def scenario_gains(scn: Scenario):
    """Tracker gains for a scenario: its gains file, or designed for its tau and step."""
    if scn.gains_path is not None:
        from cosim.gains import read_gains_yaml

        path = pathlib.Path(scn.gains_path)
        if not path.is_absolute() and scn.path is not None:
            path = scn.path.parent / path
        gains = read_gains_yaml(path)
        if abs(gains.step_s - scn.step_s) > 1e-9 * scn.step_s:
            raise InputError(
                f"{path}: gains were designed for step_s = {gains.step_s:g} s but the scenario's "
                f"simulation.step_s is {scn.step_s:g} s; the tracker runs at the design step "
                f"(redesign with: cosim design --step {scn.step_s:g} ...)"
            )
        return gains
    try:
        return _designed(scn.tau_phi_s, scn.tau_theta_s, scn.step_s, scn.speed)
    except ValueError as exc:  # no gains meet the design floors for these lags and step
        raise InputError(
            f"{scn.path or scn.name}: cannot design tracker gains for ownship.tau_phi_s = "
            f"{scn.tau_phi_s:g} s, ownship.tau_theta_s = {scn.tau_theta_s:g} s and "
            f"simulation.step_s = {scn.step_s:g} s: {exc} (change the step or the lags, or "
            "give tracker.gains from `cosim design`)"
        ) from None


@functools.lru_cache(maxsize=256)
def _designed(tau_phi_s: float, tau_theta_s: float, step_s: float, speed_mps: float):
    """Designed gains, memoised in the process and cached on disk (cosim.gains)."""
    from cosim.gains import designed_gains

    return designed_gains(tau_phi_s, tau_theta_s, step_s, speed_mps)


def scenario_margin(scn: Scenario) -> float:
    """The semi-axis scale factor guidance uses (``margin: auto`` resolved)."""
    if scn.margin == "auto":
        try:
            from cosim.margins import auto_margin
        except ModuleNotFoundError as exc:
            if exc.name != "cosim.margins":
                raise
            raise InputError(
                f"{scn.path or scn.name}: guidance.margin: 'auto' is not available in this "
                "installation (no cosim.margins); give a factor such as 1.1"
            ) from None

        return auto_margin(scn)
    return float(scn.margin)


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

    def __init__(self, stream=None) -> None:
        self.stream = stream

    def simulation_initialized(self, ctx: RunContext) -> None:
        from tqdm import tqdm

        scn = ctx.scenario
        self.every = max(1, scn.n_steps // 200)
        self.bar = tqdm(
            total=scn.n_steps,
            unit="step",
            delay=1.0,
            file=self.stream,
            desc=scn.name,
            leave=False,
            mininterval=0.2,
        )

    def step_complete(self, rec: StepRecord) -> None:
        if rec.k and rec.k % self.every == 0:
            self.bar.update(self.every)

    def simulation_finished(self, status: str, error: str | None) -> None:
        self.bar.close()


def run_scenario(
    scenario: str | pathlib.Path | Scenario,
    *,
    log_dir: str | pathlib.Path | None = None,
    log: bool | None = None,
    plant=None,
    observers: list[Observer] | None = None,
    progress: bool = False,
    realtime: float | None = None,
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
    """
    scn = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
    logging = scn.log_mcap if log is None else log
    if logging:
        log_dir = check_log_dir(log_dir if log_dir is not None else scn.log_dir)
    gains = scenario_gains(scn)
    margin = scenario_margin(scn)
    if plant is None:
        from cosim.plantsys import make_plant

        plant = make_plant(scn)
    summary = SummaryObserver()
    obs: list[Observer] = [summary]
    pacer = None
    if realtime is not None:
        pacer = Pacer(realtime)
        obs.append(pacer)
    writer = None
    if logging:
        from cosim.mcaplog import McapObserver, new_log_path

        try:
            path = new_log_path(log_dir, scn.name)
        except OSError as exc:
            raise InputError(f"{log_dir}: cannot use the log folder ({exc})") from None
        summary.log_path = str(path)
        writer = McapObserver(path, summary=summary)
        obs.append(writer)
    if progress:
        obs.append(ProgressObserver())
    obs.extend(observers or [])
    master = Master(scn, plant, gains, margin, obs)
    with _interrupt_to_flag(master):
        try:
            master.run()
        except RunError as exc:
            if summary.log_path is None:
                raise
            raise RunError(f"{exc} (the log up to the fault: {summary.log_path})") from exc
    assert summary.result is not None
    return summary.result


def check_log_dir(log_dir: str | pathlib.Path) -> pathlib.Path:
    """The log folder, checked before anything runs: a folder, or creatable as one.

    Nothing is created here; the log file itself is created (exclusively, never over an
    existing file) when the run starts.
    """
    log_dir = pathlib.Path(log_dir)
    probe = log_dir
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    if not probe.is_dir():
        what = "the log folder" if probe == log_dir else f"the log folder {log_dir}: its parent"
        raise InputError(f"{probe}: {what} (--log-dir, or log.dir in the scenario) is not a folder")
    if not os.access(probe, os.W_OK | os.X_OK):
        raise InputError(f"{probe}: the log folder is not writable (--log-dir, or log.dir)")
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
