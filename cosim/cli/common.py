"""Helpers the sub-commands share: output-file checks and writes, the cluster options."""

from __future__ import annotations

import argparse
import math
import os
import pathlib
import sys
import tempfile

from cosim.errors import InputError, RunError
from cosim.paths import NO_SPACE, check_writable_folder, output_mode

__all__ = [
    "add_cluster_options",
    "check_cluster_options",
    "check_output_dir",
    "check_output_file",
    "check_scheduler_address",
    "check_table_path",
    "print_run",
    "run_exit_code",
    "worker_timeout",
    "write_output_file",
]


def check_output_file(path: pathlib.Path | None, flag: str) -> None:
    """Refuse an output file (``--json PATH``) that cannot be written, before any work.

    The file need not exist; its folder must (or be creatable), be a folder, be writable
    (a file is created there and removed: ``os.access`` says yes to root even on
    ``/proc``) and have space; the path itself must not be a folder.
    """
    if path is None:
        return
    if path.is_dir():
        raise InputError(f"{flag} {path}: is a directory; give a file path")
    if path.exists() and not path.is_file():
        raise InputError(f"{flag} {path}: not a regular file; give a file path")
    check_writable_folder(path.parent, flag, shown=path)
    if path.exists() and not os.access(path, os.W_OK):
        raise InputError(f"{flag} {path}: the file is not writable")


def check_output_dir(path: pathlib.Path | None, flag: str) -> None:
    """Refuse an output folder (``--plots DIR``) that cannot be written, before any work."""
    if path is None:
        return
    if path.exists() and not path.is_dir():
        raise InputError(f"{flag} {path}: is a file; give a folder")
    check_writable_folder(path, flag)


def write_output_file(path: pathlib.Path, text: str, flag: str) -> None:
    """Write ``text`` to ``path`` whole or not at all: a temporary file beside it, synced
    to the disk, then renamed over it; on a full disk the old file (if any) stays and
    nothing else is left."""
    tmp = None
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        os.fchmod(fd, output_mode(path))  # the user's usual mode, not mkstemp's 0600
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
        tmp = None
    except OSError as exc:
        if exc.errno in NO_SPACE:
            raise RunError(
                f"{flag} {path}: cannot write: no space left on device (nothing was written)"
            ) from None
        raise InputError(f"{flag} {path}: cannot write ({exc.strerror or exc})") from None
    finally:
        if tmp is not None:
            pathlib.Path(tmp).unlink(missing_ok=True)


def add_cluster_options(p: argparse.ArgumentParser) -> None:
    """Options shared by ``sweep`` and ``encounters``: where cases run, how they report."""
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="address of an existing Dask scheduler (tcp://host:8786); default: a "
        "LocalCluster of one single-threaded worker process per core",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="worker processes of the local cluster (default: one per core)",
    )
    p.add_argument(
        "--batch",
        type=int,
        default=None,
        metavar="N",
        help="cases per Dask task (default: chosen from the number of cases and workers)",
    )
    p.add_argument(
        "--mcap",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="also write one MCAP log per case to DIR (default: no logs)",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue an existing --out table: cases already in it are not run again",
    )
    p.add_argument(
        "--worker-timeout",
        type=float,
        default=None,
        metavar="S",
        help="stop when the cluster has had no worker for S seconds (default 300); the "
        "table keeps every finished row and --resume runs the rest",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def worker_timeout(args: argparse.Namespace) -> float:
    """``--worker-timeout`` in seconds (the runner's default when not given)."""
    from cosim.studies.runner import WORKER_TIMEOUT_S

    value = getattr(args, "worker_timeout", None)
    return WORKER_TIMEOUT_S if value is None else float(value)


def run_exit_code(run, rows) -> int:
    """A sweep's exit code: 130 interrupted, 1 if the cluster was lost or a case failed."""
    if run.interrupted:
        return 130
    if run.stopped is not None:
        return 1
    return 1 if any(r["status"] == "failed" for r in rows) else 0


def check_cluster_options(args: argparse.Namespace) -> None:
    if args.workers is not None and not 1 <= args.workers <= 512:
        raise InputError(f"--workers must be from 1 to 512, got {args.workers}")
    if args.batch is not None and not 1 <= args.batch <= 100_000:
        raise InputError(f"--batch must be from 1 to 100,000, got {args.batch}")
    timeout = getattr(args, "worker_timeout", None)
    if timeout is not None and not (math.isfinite(timeout) and 0 < timeout <= 86_400):
        raise InputError(f"--worker-timeout must be from 0 to 86400 s (one day), got {timeout}")
    if args.workers is not None and args.scheduler is not None:
        raise InputError("--workers sizes a local cluster; it cannot be used with --scheduler")
    if args.scheduler is not None:
        check_scheduler_address(args.scheduler)


def check_scheduler_address(address: str) -> None:
    """Refuse, before anything runs, a --scheduler that is no Dask address."""
    from distributed.comm.addressing import parse_address, parse_host_port

    try:
        scheme, location = parse_address(address)
        if scheme in ("tcp", "tls", "ws", "wss"):
            parse_host_port(location)
    except (ValueError, TypeError) as exc:
        raise InputError(
            f"--scheduler {address!r}: not a Dask scheduler address ({exc}); give "
            "tcp://HOST:PORT, as `dask scheduler` prints it"
        ) from None


def check_table_path(out: pathlib.Path) -> None:
    if out.suffix not in (".csv", ".parquet"):
        raise InputError(f"--out {out}: the table must end in .csv or .parquet")
    check_output_file(out, "--out")


def print_run(run, stream=None) -> None:
    """One line: how many cases ran, how, in what time, on how many workers."""
    stream = sys.stdout if stream is None else stream
    counts = ", ".join(f"{v} {k}" for k, v in run.counts.items() if v)
    done = len(run.rows) + run.skipped
    state = "interrupted" if run.interrupted else "done"
    extra = f", {run.skipped} already in the table" if run.skipped else ""
    if getattr(run, "stopped", None) is not None:
        state = "stopped"
    print(
        f"{state}: {done}/{run.n_cases} cases ({counts or 'none run'}{extra}) in "
        f"{run.wall_time_s:.1f} s on {run.n_workers} worker(s)",
        file=stream,
    )
    for note in getattr(run, "notes", ()):
        print(f"cosim: warning: {note}", file=sys.stderr)
    if getattr(run, "stopped", None) is not None:
        print(f"cosim: error: {run.stopped}", file=sys.stderr)
