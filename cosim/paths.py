"""File names derived from input, and output paths that stay inside their folder.

Every file name the toolchain derives from input (a scenario's ``name``, a sweep's name,
a varied key, a log's stem) goes through :func:`safe_name`, one sanitiser, and every
output path built from one through :func:`inside`, which also checks that the path stays
inside its folder: ``name: ../../escaped`` or ``name: /etc/x`` writes
``<folder>/escaped-...`` and never outside ``<folder>``.
"""

from __future__ import annotations

import errno
import os
import pathlib
import re
import shutil
import tempfile

from cosim.errors import InputError, RunError

__all__ = [
    "MIN_FREE_BYTES",
    "NO_SPACE",
    "check_inside",
    "check_writable_folder",
    "inside",
    "nearest_existing",
    "output_mode",
    "safe_name",
]

#: errno values that mean the disk (or the user's quota) is full
NO_SPACE = (errno.ENOSPC, errno.EDQUOT)
#: Least free space an output folder must have before a command starts: less is a full
#: disk (a run's log grows by about 1.6 MB a minute of simulated time at 10 ms steps; a
#: disk that fills during the run is reported then, see cosim.log.guard).
MIN_FREE_BYTES = 64 << 10

#: Longest name component :func:`safe_name` returns (file systems allow 255 bytes;
#: the rest is left for time stamps, counters and suffixes).
MAX_NAME_CHARS = 120


def safe_name(name: str) -> str:
    """``name`` as one file-name component: runs of anything but letters, digits, ``_``,
    ``.`` and ``-`` become ``_`` (slashes, backslashes, newlines, ``..``); leading and
    trailing ``_`` and ``.`` are dropped; at most ``MAX_NAME_CHARS`` characters; never
    empty, never ``.`` or ``..``."""
    out = re.sub(r"[^A-Za-z0-9_.-]+", "_", str(name))
    out = re.sub(r"\.{2,}", "_", out).strip("_.")[:MAX_NAME_CHARS].strip("_.")
    return out or "run"


def output_mode(path: str | os.PathLike) -> int:
    """The permission bits an output file written over ``path`` gets: those of the file
    it replaces, else what the user's umask leaves of 0666 (as ``open`` would give; a
    temporary file from ``mkstemp`` is 0600, which a rename would keep)."""
    try:
        return os.stat(path).st_mode & 0o7777
    except OSError:
        pass
    mask = os.umask(0o077)  # read it (there is no other portable way), then put it back
    os.umask(mask)
    return 0o666 & ~mask


def check_inside(folder: str | os.PathLike, path: str | os.PathLike, what: str) -> pathlib.Path:
    """``path``, after checking that it lies inside ``folder`` (symbolic links resolved).

    Raises InputError naming ``what`` (the flag or key the folder came from) otherwise.
    """
    folder = pathlib.Path(folder)
    path = pathlib.Path(path)
    base = folder.resolve()
    full = path.resolve()
    if full != base and base not in full.parents:
        raise InputError(
            f"{path}: {what}: the file would be written outside its folder {folder}; file "
            "names derived from input are kept inside it"
        )
    return path


def inside(folder: str | os.PathLike, name: str, what: str, suffix: str = "") -> pathlib.Path:
    """``folder / (safe_name(name) + suffix)``, checked to stay inside ``folder``."""
    return check_inside(folder, pathlib.Path(folder) / f"{safe_name(name)}{suffix}", what)


def nearest_existing(path: str | os.PathLike) -> pathlib.Path:
    """``path`` or its nearest ancestor that exists."""
    probe = pathlib.Path(path)
    while not probe.exists() and probe != probe.parent:
        probe = probe.parent
    return probe


def check_writable_folder(
    folder: str | os.PathLike, what: str, shown: str | os.PathLike | None = None
) -> None:
    """Refuse, before any work, an output folder that cannot be written.

    ``folder`` need not exist: its nearest existing ancestor is checked. The check is
    real, not ``os.access`` (which says yes to root everywhere): a temporary file is
    created there and removed. A folder on a full disk (less than ``MIN_FREE_BYTES``
    free) is refused too, as a RunError (exit code 1): it is not the input's fault.
    """
    folder = pathlib.Path(folder)
    probe = nearest_existing(folder)
    label = f"{what} {folder if shown is None else shown}"
    if not probe.is_dir():
        where = "" if probe == folder else f" (its parent {probe} is a file)"
        raise InputError(f"{label}: not a folder{where}")
    try:
        fd, tmp = tempfile.mkstemp(dir=probe, prefix=".cosim-probe-")
        os.close(fd)
        os.unlink(tmp)
    except OSError as exc:
        if exc.errno in NO_SPACE:
            raise RunError(f"{label}: no space left on device ({probe})") from None
        raise InputError(
            f"{label}: cannot write in {probe} ({exc.strerror or exc}); give a writable folder"
        ) from None
    try:
        free = shutil.disk_usage(probe).free
    except OSError:  # pragma: no cover - a file system that cannot say
        return
    if free < MIN_FREE_BYTES:
        raise RunError(
            f"{label}: no space left on device: {free:,} bytes free in {probe}, "
            f"less than the {MIN_FREE_BYTES // 1024} KiB a command needs to start"
        )
