"""Run sweep cases on Dask: a LocalCluster (or an existing scheduler), batches of cases per task.

Cases run on Dask distributed (a ``LocalCluster`` of one single-threaded worker process
per core by default, or an existing cluster by scheduler address). Tasks carry a batch
of cases each, to keep the scheduler's per-task cost (a few ms on this machine) small
next to the simulations; every finished task's rows are appended to the table file at
once, so an interrupted sweep keeps every row of every finished task (``--resume``
continues it; Ctrl-C and SIGTERM are noticed within a fraction of a second). A case
whose combination the loader rejects (a guidance rate that does not divide the step, a
negative lag) becomes a row with status ``invalid`` and the loader's message; a case
whose run fails, or whose task is lost with its worker, becomes ``failed``: neither
stops the sweep.

The runner knows no particular study: a :class:`CaseHook` adds observers to each case's
run and columns to its row (``cosim encounters`` adds the resolvability assessment).
"""

from __future__ import annotations

import asyncio
import contextlib
import math
import os
import pathlib
import threading
import time
import uuid
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from cosim.errors import InputError
from cosim.gains import study_gains
from cosim.log.writer import new_log_path
from cosim.margins import scenario_margin
from cosim.master import Master
from cosim.observers import Observer
from cosim.paths import safe_name
from cosim.run import run_observers
from cosim.scenario import Scenario, parse_scenario
from cosim.slaves.base import Plant
from cosim.slaves.factory import fmu_plant, make_plant
from cosim.studies.keys import Case, Sweep
from cosim.summary import RunResult
from cosim.watchdog import Watchdog
from plant.build import build_fmu

__all__ = [
    "CaseHook",
    "SweepRun",
    "WorkerOptions",
    "auto_batch",
    "default_workers",
    "first_valid_case",
    "fly",
    "prebuild_plants",
    "probe_scheduler",
    "run_batch",
    "run_case",
    "run_cases",
    "run_sweep",
]
from cosim.studies.table import (
    STATUSES,
    TARGET_FIELDS,
    TableWriter,
    error_row,
    result_row,
    sweep_fingerprint,
    table_columns,
)

#: ``_stream``'s ending when Ctrl-C or SIGTERM stopped it.
INTERRUPTED = "interrupted"
#: Seconds a sweep waits with no worker on its cluster before it stops (a batch system
#: may take minutes to start the first worker: ``--worker-timeout``).
WORKER_TIMEOUT_S = 300.0
#: Seconds an existing scheduler has to answer as one before ``--scheduler`` is refused.
SCHEDULER_TIMEOUT_S = 10.0
#: Seconds between the checks for workers while a sweep runs.
WORKER_CHECK_S = 1.0


class CaseHook(Protocol):
    """What a study adds to each case: observers on its run, columns in its row.

    A hook is sent to the workers with the cases, so it must pickle (a module-level
    class, as :class:`cosim.studies.encounters.AssessHook`).
    """

    columns: tuple[str, ...]  # the columns :meth:`row` adds, after the labels

    def observers(self, scn: Scenario) -> list[Observer]:
        """Observers to fly the case with (told after the summary and the log)."""

    def row(self, scn: Scenario, margin: float, observers: list[Observer]) -> dict[str, Any]:
        """The columns for this case, from the observers after the run (or a failed one)."""


@dataclass(frozen=True)
class WorkerOptions:
    """What every task needs besides its cases."""

    fmu_paths: dict[int, str] = field(default_factory=dict)  # FMI version -> built plant
    mcap_dir: str | None = None
    hook: CaseHook | None = None


# (plant FMU, target count, thread) -> the plant kept for the cases a worker thread runs
# (a worker with several threads runs several cases at once: one instance each)
_PLANTS: dict[tuple[str, int, int], Plant] = {}


def _plant_for(scn: Scenario, options: WorkerOptions) -> Plant | None:
    """The built-in plant, loaded once per worker process and reused across cases."""
    if scn.fmu != "builtin":
        return None
    path = options.fmu_paths.get(scn.fmi_version)
    if path is None or not os.path.isfile(path):
        path = str(build_fmu(fmi_version=scn.fmi_version))  # a remote worker builds (cached)
    key = (path, len(scn.targets), threading.get_ident())
    plant = _PLANTS.get(key)
    if plant is None:
        plant = _PLANTS[key] = fmu_plant(pathlib.Path(path), scn)
        plant.keep_instance = True  # reset between cases, not loaded and instantiated
    return plant


def _drop_plant(plant: Plant | None) -> None:
    """Free a kept plant after a case that failed: the next case gets a fresh one."""
    for key, kept in list(_PLANTS.items()):
        if kept is plant:
            del _PLANTS[key]
            with contextlib.suppress(Exception):
                kept.close()


def fly(
    scn: Scenario,
    margin: float,
    *,
    plant: Plant | None = None,
    mcap_dir: str | None = None,
    observers: Sequence[Observer] = (),
) -> RunResult:
    """Fly one case as ``cosim run`` does (the same observers, :func:`cosim.run.run_observers`),
    with the gains shared across speeds (:func:`cosim.gains.study_gains`)."""
    if plant is None:
        plant = make_plant(scn)
    watch = None  # a doStep longer than simulation.step_timeout_s fails the case once it returns
    if scn.step_timeout_s is not None:
        watch = Watchdog(
            scn.step_timeout_s, start_s=scn.start_s, step_s=scn.step_s, n_steps=scn.n_steps
        )
    for slave in getattr(plant, "slaves", ()):
        if hasattr(slave, "watch"):
            slave.watch = watch
    log_path = None if mcap_dir is None else new_log_path(mcap_dir, scn.name)
    summary, obs = run_observers(log_path=log_path, extra=observers)
    Master(scn, plant, study_gains(scn), margin, obs).run()
    assert summary.result is not None
    return summary.result


def run_case(case: Case, options: WorkerOptions) -> dict[str, Any]:
    """Run one case; return its table row. Never raises for a bad case."""
    t0 = time.perf_counter()
    try:
        overrides = dict(case.overrides)
        if options.mcap_dir is not None:
            base_name = overrides.get("name", case.scenario.get("name") or "sweep")
            overrides["name"] = f"{base_name}-case{case.index:05d}"
        scn = parse_scenario(
            case.scenario, origin=f"case {case.index}", path=_path(case), overrides=overrides
        )
        margin = scenario_margin(scn)
    except InputError as exc:
        return error_row(case, "invalid", str(exc), time.perf_counter() - t0)
    except Exception as exc:  # a bug in a margin rule or loader: report it, keep going
        return error_row(case, "failed", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
    hook = options.hook
    watch = hook.observers(scn) if hook is not None else []
    plant = None
    try:
        plant = _plant_for(scn, options)
        res = fly(scn, margin, plant=plant, mcap_dir=options.mcap_dir, observers=watch)
    except InputError as exc:
        _drop_plant(plant)
        row = error_row(case, "invalid", str(exc), time.perf_counter() - t0)
    except Exception as exc:
        _drop_plant(plant)
        row = error_row(case, "failed", f"{type(exc).__name__}: {exc}", time.perf_counter() - t0)
    else:
        row = result_row(case, res, margin, time.perf_counter() - t0)
    if hook is not None:
        row.update(hook.row(scn, margin, watch))
    return row


def _path(case: Case) -> pathlib.Path | None:
    return None if case.path is None else pathlib.Path(case.path)


def run_batch(cases: Sequence[Case], options: WorkerOptions) -> list[dict[str, Any]]:
    """Run several cases in one task (the unit Dask schedules)."""
    return [run_case(c, options) for c in cases]


@dataclass
class SweepRun:
    """What a finished or interrupted sweep produced."""

    table: pathlib.Path
    rows: list[dict[str, Any]]
    n_cases: int
    skipped: int
    interrupted: bool
    wall_time_s: float
    n_workers: int
    stopped: str | None = None  # why the sweep stopped early without being interrupted
    notes: tuple[str, ...] = ()  # what the table writer could not do (the table is valid)

    @property
    def counts(self) -> dict[str, int]:
        out = dict.fromkeys(STATUSES, 0)
        for r in self.rows:
            out[r["status"]] = out.get(r["status"], 0) + 1
        return out


def default_workers() -> int:
    """Worker processes for a local cluster: one per usable core."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover (not Linux)
        return max(1, os.cpu_count() or 1)


def auto_batch(n_cases: int, n_workers: int, tasks_per_worker: int = 16) -> int:
    """Cases per task: about ``tasks_per_worker`` tasks per worker, at most 50 cases."""
    return max(1, min(50, math.ceil(n_cases / (n_workers * tasks_per_worker))))


def _batches(cases: Sequence[Case], size: int) -> Iterator[list[Case]]:
    for i in range(0, len(cases), size):
        yield list(cases[i : i + size])


def prebuild_plants(cases: Sequence[Case]) -> dict[int, str]:
    """Build (or find in the cache) the built-in plant FMU for every FMI version used."""
    versions = set()
    for c in cases:
        plant = dict(c.scenario.get("plant") or {})
        if c.overrides.get("plant.fmu", plant.get("fmu", "builtin")) != "builtin":
            continue
        versions.add(int(c.overrides.get("plant.fmi_version", plant.get("fmi_version", 2))))
    return {v: str(build_fmu(fmi_version=v)) for v in sorted(versions)}


def run_cases(
    cases: Sequence[Case],
    out: str | pathlib.Path,
    *,
    target_names: Sequence[str],
    scheduler: str | None = None,
    n_workers: int | None = None,
    batch: int | None = None,
    mcap_dir: str | pathlib.Path | None = None,
    hook: CaseHook | None = None,
    resume: bool = False,
    progress: bool = True,
    desc: str = "sweep",
    on_rows: Callable[[list[dict[str, Any]]], None] | None = None,
    origin: str | None = None,
    worker_timeout_s: float = WORKER_TIMEOUT_S,
) -> SweepRun:
    """Run cases on Dask and stream their rows to the table file ``out``.

    Parameters
    ----------
    cases : sequence of Case
        What to run (:meth:`Sweep.cases`, or encounters).
    out : path
        Table file (``.csv``, or ``.parquet`` with pyarrow).
    target_names : sequence of str
        Names used for the per-target columns (targets are matched by position).
    scheduler : str, optional
        Address of an existing Dask scheduler; default: a new ``LocalCluster``.
    n_workers : int, optional
        Workers of the local cluster (default: one per core); ignored with a scheduler.
    batch : int, optional
        Cases per task (default :func:`auto_batch`).
    mcap_dir : path, optional
        Write one MCAP log per case there.
    hook : CaseHook, optional
        Adds observers to every case's run and columns (``hook.columns``, after the
        labels) to its row.
    resume : bool
        Continue an existing table: cases already in it are not run again.
    progress : bool
        Show a tqdm progress bar (stderr).
    on_rows : callable, optional
        Called on the client with each finished task's rows (after they are written).
    origin : str, optional
        The scenario or sweep file, for messages (default ``desc``).
    worker_timeout_s : float
        Stop when the cluster has had no worker for this long (``stopped`` says so).

    Raises
    ------
    cosim.errors.InputError
        When the loader refuses every case (:func:`first_valid_case`), or the
        ``scheduler`` does not answer as a Dask scheduler within
        ``SCHEDULER_TIMEOUT_S``: nothing runs and nothing is written.

    Returns
    -------
    SweepRun
        Also when interrupted (Ctrl-C): ``interrupted`` is set and every row of every
        finished task is in the table; also when the cluster was lost (the connection
        to the scheduler, or every worker for ``worker_timeout_s``): ``stopped`` says
        what happened, the cases not run have no row and ``--resume`` runs them.
    """
    labels: list[str] = []
    for c in cases:
        for k in c.labels:
            if k not in labels:
                labels.append(k)
    extra = hook.columns if hook is not None else ()
    columns = table_columns([*labels, *extra], target_names)
    first_valid_case(cases, origin or desc)
    fingerprint = sweep_fingerprint(cases, columns)
    rename = {
        f"#{i}.{f}": f"{name}.{f}" for i, name in enumerate(target_names) for f in TARGET_FIELDS
    }
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    interrupted = False
    stopped = None
    workers = 0
    with contextlib.ExitStack() as stack:
        if scheduler:  # a lost connection is one message of ours, not Dask's tracebacks
            stack.enter_context(_quiet_dask_client())
        # an existing scheduler is asked first: one that does not answer leaves no table
        client = stack.enter_context(_client(scheduler, None)) if scheduler else None
        if mcap_dir is not None:
            try:
                pathlib.Path(mcap_dir).mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise InputError(
                    f"--mcap {mcap_dir}: cannot create the log folder ({exc})"
                ) from None
        writer = TableWriter(out, columns, resume=resume, fingerprint=fingerprint)
        stack.callback(writer.close)  # after the cluster: no rows come in any more
        todo = [c for c in cases if c.index not in writer.done]
        try:
            if todo:
                fmu_paths = prebuild_plants(todo)
                options = WorkerOptions(
                    fmu_paths=fmu_paths,
                    mcap_dir=None if mcap_dir is None else str(pathlib.Path(mcap_dir).resolve()),
                    hook=hook,
                )
                if client is None:
                    client = stack.enter_context(_client(None, n_workers))
                workers = max(1, _n_workers(client))
                size = batch or auto_batch(len(todo), workers)
                ending = _stream(
                    client,
                    todo,
                    size,
                    options,
                    writer,
                    rows,
                    rename,
                    _Feedback(progress, desc, on_rows, worker_timeout_s),
                )
                interrupted = ending == INTERRUPTED
                stopped = None if ending in (None, INTERRUPTED) else ending
        except KeyboardInterrupt:
            interrupted = True
    skipped = len(cases) - len(todo)
    rows.sort(key=lambda r: r["case"])
    return SweepRun(
        table=pathlib.Path(out),
        rows=rows,
        n_cases=len(cases),
        skipped=skipped,
        interrupted=interrupted,
        wall_time_s=time.perf_counter() - t0,
        n_workers=workers,
        stopped=stopped,
        notes=() if writer.note is None else (writer.note,),
    )


#: Cases the client validates, at most, looking for one the loader accepts.
PRECHECK_CASES = 10_000


def first_valid_case(cases: Sequence[Case], origin: str) -> int | None:
    """The index of the first case the loader accepts (of the first ``PRECHECK_CASES``).

    Raises InputError when none of them is valid and they are all there is: a sweep
    whose every case is invalid used to run them all on the cluster and exit 0.
    """
    first_error = None
    for case in cases[:PRECHECK_CASES]:
        try:
            parse_scenario(
                case.scenario,
                origin=f"case {case.index}",
                path=_path(case),
                overrides=case.overrides,
            )
        except InputError as exc:
            first_error = first_error or str(exc)
            continue
        return case.index
    if cases and len(cases) <= PRECHECK_CASES:
        raise InputError(
            f"{origin}: none of the {len(cases):,} cases is valid: the loader refuses every "
            f"one (the first: {first_error})"
        )
    return None


@dataclass(frozen=True)
class _Feedback:
    """What ``_stream`` tells and watches besides the rows."""

    progress: bool
    desc: str
    on_rows: Callable[[list[dict[str, Any]]], None] | None
    worker_timeout_s: float


def _n_workers(client) -> int:
    """Workers the scheduler knows now (0 when it cannot be asked)."""
    try:
        try:  # the count alone, without every worker's details
            info = client.scheduler_info(n_workers=0)
        except TypeError:  # a distributed without the argument
            info = client.scheduler_info()
        count = info.get("n_workers")
        return int(count) if count is not None else len(info.get("workers") or {})
    except Exception:  # a client that lost its scheduler: no workers it can use
        return 0


def _stream(client, todo, size, options, writer, rows, rename, feedback) -> str | None:
    """Submit the batches and write rows as tasks finish.

    Returns None when every task finished, ``INTERRUPTED``, or the message saying why
    the sweep stopped early: the connection to the scheduler was lost (its tasks are
    cancelled; their cases get no row), or no worker was left for
    ``feedback.worker_timeout_s``.

    SIGINT (Ctrl-C) and SIGTERM only set a flag here (in the main thread): the loop
    polls for finished tasks, so it notices the flag within a fraction of a second
    wherever Dask's client code happens to be, cancels what is left and returns.
    """
    from tqdm import tqdm

    token = uuid.uuid4().hex[:8]  # keys unique on a shared scheduler
    batches: dict[str, list[Case]] = {}
    pending = _Fetched()
    for i, b in enumerate(_batches(todo, size)):
        key = f"{safe_name(feedback.desc)}-{token}-{i}"
        batches[key] = b
        pending.add(client.submit(run_batch, b, options, pure=False, key=key))
    bar = tqdm(
        total=len(todo),
        unit="case",
        desc=feedback.desc,
        disable=not feedback.progress,
        smoothing=0.1,
    )
    stop = _StopFlag()
    lost = 0  # cases whose task was cancelled (the scheduler connection was lost)
    next_check = time.monotonic() + WORKER_CHECK_S
    alone_since = None  # when the cluster was first seen without a worker
    try:
        with stop:
            while not pending.is_empty():
                if stop.raised:
                    raise KeyboardInterrupt
                finished = pending.next_batch()
                if not finished:
                    now = time.monotonic()
                    if now >= next_check:
                        next_check = now + WORKER_CHECK_S
                        if _n_workers(client) > 0:
                            alone_since = None
                        elif alone_since is None:
                            alone_since = now
                        elif now - alone_since >= feedback.worker_timeout_s:
                            _cancel(client, pending)
                            return (
                                f"no Dask worker on the cluster for "
                                f"{feedback.worker_timeout_s:g} s ({_not_run(todo, rows)}); "
                                "start workers and continue with --resume"
                            )
                    time.sleep(0.05)
                    continue
                for key, status, value in finished:
                    cases = batches.pop(key)
                    if status == "cancelled":  # not run: no row, --resume runs them
                        lost += len(cases)
                        continue
                    batch_rows = _batch_rows(status, value, cases)
                    fixed = [{rename.get(k, k): v for k, v in r.items()} for r in batch_rows]
                    # a case with more targets than the header names keeps the first ones
                    fixed = [{k: v for k, v in r.items() if not k.startswith("#")} for r in fixed]
                    writer.write(fixed)
                    rows.extend(fixed)
                    bar.update(len(fixed))
                    if feedback.on_rows is not None:
                        feedback.on_rows(fixed)
    except KeyboardInterrupt:
        _cancel(client, pending)
        return INTERRUPTED
    finally:
        bar.close()
    if lost:
        return (
            f"the connection to the Dask scheduler was lost ({_not_run(todo, rows)}); "
            "continue with --resume once it is back"
        )
    return None


class _Fetched:
    """The sweep's tasks, each fetched the moment it finishes and released at once.

    Dask runs a task again when the worker holding its result dies while a client still
    holds the key: a result the client had not fetched and released yet was lost with a
    killed worker and its cases run twice. Here a done callback (Dask's callback thread)
    fetches each result and releases the future there, as soon as the task is done,
    whatever the main thread is doing (writing rows, drawing the bar); the main thread
    takes ``(key, status, value)`` from a queue. A killed worker then costs the tasks it
    was running and, at most, one whose result was on its way.
    """

    def __init__(self) -> None:
        import queue

        self.futures: dict[str, Any] = {}  # key -> future, not yet taken
        self.done: queue.SimpleQueue = queue.SimpleQueue()

    def add(self, fut) -> None:
        self.futures[fut.key] = fut
        fut.add_done_callback(self._fetch)

    def _fetch(self, fut) -> None:
        status, value = fut.status, None
        try:
            if status == "finished":
                value = fut.result()
            elif status != "cancelled":
                status, value = "error", fut.exception()
        except Exception as exc:  # lost between its status and its result
            status, value = ("cancelled", None) if fut.status == "cancelled" else ("error", exc)
        fut.release()  # the scheduler may forget it: the rows are here
        self.done.put((fut.key, status, value))

    def is_empty(self) -> bool:
        return not self.futures

    def next_batch(self) -> list[tuple[str, str, Any]]:
        """The tasks fetched since the last call (never waits)."""
        out = []
        while not self.done.empty():
            key, status, value = self.done.get()
            if self.futures.pop(key, None) is not None:
                out.append((key, status, value))
        return out

    def cancel(self, client) -> None:
        """Cancel the tasks not taken yet and forget them."""
        with contextlib.suppress(Exception):  # a client that lost its scheduler
            client.cancel(list(self.futures.values()))
        self.futures.clear()


def _cancel(client, pending: _Fetched) -> None:
    """Cancel the tasks not finished yet and forget them."""
    pending.cancel(client)


def _not_run(todo: Sequence[Case], rows: Sequence[dict[str, Any]]) -> str:
    left = len(todo) - len(rows)
    return f"{left:,} of {len(todo):,} cases not run, {len(rows):,} rows in the table"


def _batch_rows(status: str, value, cases: Sequence[Case]) -> list[dict[str, Any]]:
    """The rows a finished task returned (``value``); ``failed`` rows if the task itself
    failed (status "error", ``value`` the exception: a worker process that died, a
    result that could not be sent back)."""
    if status == "finished":
        return value
    error = value
    message = f"task failed: {type(error).__name__}: {error}"
    return [error_row(c, "failed", message, 0.0) for c in cases]


async def _identity(address: str, timeout_s: float) -> dict:
    from distributed.comm import connect

    comm = await asyncio.wait_for(connect(address, timeout=timeout_s), timeout_s)
    try:
        await asyncio.wait_for(comm.write({"op": "identity", "reply": True}), timeout_s)
        return await asyncio.wait_for(comm.read(), timeout_s)
    finally:
        comm.abort()


def probe_scheduler(address: str, timeout_s: float = SCHEDULER_TIMEOUT_S) -> dict:
    """Ask ``address`` who it is, within ``timeout_s`` in all; its identity if a Dask
    scheduler answered, else InputError (``distributed.Client`` on a server that
    accepts the connection but never answers waits for ever).
    """
    try:
        info = asyncio.run(asyncio.wait_for(_identity(address, timeout_s), timeout_s + 1))
    except TimeoutError:
        raise InputError(
            f"--scheduler {address}: no Dask scheduler answered within {timeout_s:g} s "
            "(is it the address `dask scheduler` printed?)"
        ) from None
    except (ValueError, TypeError) as exc:  # not an address (the CLI checks first)
        raise InputError(f"--scheduler {address!r}: not a Dask scheduler address ({exc})") from None
    except Exception as exc:  # refused, reset, or bytes that are not Dask's protocol
        raise InputError(
            f"--scheduler {address}: cannot connect to a Dask scheduler "
            f"({type(exc).__name__}: {str(exc)[:200] or 'no detail'})"
        ) from None
    if not isinstance(info, dict) or info.get("type") != "Scheduler":
        kind = info.get("type") if isinstance(info, dict) else type(info).__name__
        raise InputError(
            f"--scheduler {address}: the server there is not a Dask scheduler ({kind})"
        )
    return info


class _StopFlag:
    """While active (main thread only), SIGINT and SIGTERM set ``raised`` instead of
    interrupting wherever the main thread is."""

    def __init__(self) -> None:
        self.raised = False
        self._previous: dict[int, Any] = {}

    def _handler(self, signum, frame) -> None:
        self.raised = True

    def __enter__(self) -> _StopFlag:
        import signal
        import threading

        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                try:
                    self._previous[sig] = signal.signal(sig, self._handler)
                except (ValueError, OSError):  # pragma: no cover
                    pass
        return self

    def __exit__(self, *exc) -> None:
        import signal

        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()


@contextlib.contextmanager
def _quiet_dask_client():
    """Dask's client-side loggers only for critical records while a sweep runs: when the
    scheduler goes away they log tracebacks the sweep's own message replaces."""
    import logging

    names = ("distributed.client", "distributed.core", "distributed.comm", "distributed.batched")
    loggers = [logging.getLogger(n) for n in names]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)


class _client:
    """A Dask client on an existing scheduler, or on a fresh LocalCluster."""

    def __init__(self, scheduler: str | None, n_workers: int | None) -> None:
        self.scheduler = scheduler
        self.n_workers = n_workers
        self.cluster = None
        self.client = None

    def __enter__(self):
        from distributed import Client, LocalCluster

        if self.scheduler is not None:
            probe_scheduler(self.scheduler)
            try:
                self.client = Client(self.scheduler, timeout=f"{SCHEDULER_TIMEOUT_S:g}s")
            except (OSError, TimeoutError) as exc:
                raise InputError(f"--scheduler {self.scheduler}: cannot connect ({exc})") from None
            except (ValueError, TypeError) as exc:  # not an address (the CLI checks first)
                raise InputError(
                    f"--scheduler {self.scheduler!r}: not a Dask scheduler address ({exc})"
                ) from None
            return self.client
        self.cluster = LocalCluster(
            n_workers=self.n_workers or default_workers(),
            threads_per_worker=1,
            processes=True,
            dashboard_address="127.0.0.1:0",
        )
        self.client = Client(self.cluster)
        return self.client

    def __exit__(self, *exc) -> None:
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()


def run_sweep(sweep: Sweep, out: str | pathlib.Path, **kwargs: Any) -> SweepRun:
    """Run every case of ``sweep`` (see :func:`run_cases` for the options)."""
    base = parse_scenario(
        sweep.base,
        origin=sweep.origin,
        path=None if sweep.path is None else pathlib.Path(sweep.path),
        overrides=sweep.fixed or None,
    )
    kwargs.setdefault("desc", sweep.name)
    kwargs.setdefault("origin", sweep.origin)
    return run_cases(sweep.cases(), out, target_names=[t.name for t in base.targets], **kwargs)
