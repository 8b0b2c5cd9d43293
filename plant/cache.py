"""Folders and files the toolchain keeps between runs, checked before they are trusted.

Every folder the project writes built code into (the FMU cache ``$XDG_CACHE_HOME/
uav-cosim`` with the plant FMUs, the step kernel and the controller FMUs, and the FMU
unpack folder ``$TMPDIR/uav-cosim-<uid>``) goes through :func:`private_folder`: it is
used only when it is a real folder (not a symbolic link) owned by the user that no one
else can write; it is then made mode 0700. Anything else (another user's folder, one
anyone may write, a link, a plain file in the way) is left alone and a private folder
from ``mkdtemp`` is used instead, for this process only, with one warning: another local
user can then neither swap the code a run loads nor point the writes elsewhere.

Every file built into a cache gets a record (:func:`record_as`): its size and SHA-256 in
``<file>.sha256`` beside it, and the recipe key it was built for (the sources and flags
without the compiler, so a warm cache is found without a compiler). :func:`verify`
checks a cached file against its record before it is used: a truncated, emptied or
replaced file (a disk that filled, a killed copy, a hand edit) is rebuilt, not loaded
(a truncated shared library loaded with ``dlopen`` kills the process with SIGBUS).
"""

from __future__ import annotations

import atexit
import hashlib
import json
import os
import pathlib
import shutil
import stat
import sys
import tempfile

__all__ = [
    "RECORD_SUFFIX",
    "fallback_folder",
    "find_recorded",
    "notice",
    "private_folder",
    "record_as",
    "verify",
]

#: the record beside each cached file: ``<file>.sha256`` (JSON: size, sha256, recipe)
RECORD_SUFFIX = ".sha256"

_FALLBACK: dict[str, pathlib.Path] = {}  # folder asked for -> this process's private one
_SAID: set[str] = set()


def notice(text: str, kind: str = "note") -> None:
    """Print ``cosim: <kind>: text`` on stderr once per process (same text, same kind)."""
    key = f"{kind}:{text}"
    if key in _SAID:
        return
    _SAID.add(key)
    print(f"cosim: {kind}: {text}", file=sys.stderr, flush=True)


def _why_not_private(path: pathlib.Path) -> str | None:
    """Why ``path`` (which exists) may not be trusted, or None (it may, perhaps after a
    chmod to 0700)."""
    st = os.lstat(path)
    if stat.S_ISLNK(st.st_mode):
        return "is a symbolic link"
    if not stat.S_ISDIR(st.st_mode):
        return "is not a folder"
    uid = os.getuid() if hasattr(os, "getuid") else st.st_uid
    if st.st_uid != uid:
        return f"is owned by another user (uid {st.st_uid})"
    if st.st_mode & 0o022:
        return f"can be written by other users (mode {stat.S_IMODE(st.st_mode):04o})"
    return None


def private_folder(path: str | os.PathLike, what: str) -> pathlib.Path:
    """``path``, created (mode 0700) if missing, when it may be trusted (module notes);
    otherwise a private temporary folder for this process, with one warning naming
    ``what`` (the FMU cache, the FMU unpack folder) and why. The temporary folder is
    removed when the process exits."""
    path = pathlib.Path(path)
    key = str(path)
    if key in _FALLBACK:
        return _FALLBACK[key]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            os.mkdir(path, 0o700)
        except FileExistsError:
            pass
        why = _why_not_private(path)
        if why is None:
            if stat.S_IMODE(os.lstat(path).st_mode) != 0o700:
                os.chmod(path, 0o700, follow_symlinks=False)
            return path
    except OSError as exc:
        why = f"cannot be created or used ({exc.strerror or exc})"
    return fallback_folder(path, what, why)


def fallback_folder(path: str | os.PathLike, what: str, why: str) -> pathlib.Path:
    """A private temporary folder that stands in for ``path`` in this process (the same
    one for every later call), removed at exit; one warning says ``what`` ``path`` is,
    ``why`` it is not used, and where the files go instead."""
    key = str(path)
    if key in _FALLBACK:
        return _FALLBACK[key]
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="uav-cosim-private-"))
    atexit.register(shutil.rmtree, tmp, True)
    _FALLBACK[key] = tmp
    notice(
        f"{what} {path} {why}: it is not used; this process uses the private folder {tmp} "
        f"instead (removed at exit; make {path} a writable folder of your own with mode "
        "0700 to keep what is built there)",
        "warning",
    )
    return tmp


def _digest(path: pathlib.Path) -> tuple[int, str]:
    h = hashlib.sha256()
    size = 0
    with open(path, "rb") as fh:
        while block := fh.read(1 << 20):
            size += len(block)
            h.update(block)
    return size, h.hexdigest()


def _write_record(path: pathlib.Path, data: dict, name: pathlib.Path | None = None) -> None:
    dest = pathlib.Path(str(name or path) + RECORD_SUFFIX)
    fd, tmp = tempfile.mkstemp(dir=dest.parent, prefix=f".{dest.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            json.dump(data, fh)
        os.replace(tmp, dest)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def record_as(staged: str | os.PathLike, final: str | os.PathLike, recipe: str = "") -> None:
    """The record of ``staged`` written as ``final``'s (before ``staged`` is renamed)."""
    size, digest = _digest(pathlib.Path(staged))
    _write_record(
        pathlib.Path(staged),
        {"size": size, "sha256": digest, "recipe": recipe},
        pathlib.Path(final),
    )


def _read_record(path: pathlib.Path) -> dict | None:
    try:
        data = json.loads(pathlib.Path(str(path) + RECORD_SUFFIX).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def verify(path: str | os.PathLike) -> str | None:
    """None when ``path`` matches its record; else what is wrong (no file, no record,
    another size, another hash), in words."""
    path = pathlib.Path(path)
    if not path.is_file():
        return "it is missing"
    rec = _read_record(path)
    if rec is None:
        return "it has no record of its size and hash"
    try:
        size, digest = _digest(path)
    except OSError as exc:
        return f"it cannot be read ({exc.strerror or exc})"
    want = rec.get("size")
    if size != want:
        return (
            f"it is {size:,} bytes, {want:,} when it was built"
            if isinstance(want, int)
            else ("its record is damaged")
        )
    if digest != rec.get("sha256"):
        return "its SHA-256 differs from the one recorded when it was built"
    return None


def find_recorded(folder: pathlib.Path, pattern: str, recipe: str) -> pathlib.Path | None:
    """The newest file in ``folder`` matching ``pattern`` whose record names ``recipe``
    and which passes :func:`verify` (a warm cache, found without the compiler)."""
    try:
        found = sorted(folder.glob(pattern), key=lambda p: p.stat().st_mtime, reverse=True)
    except OSError:
        return None
    for path in found:
        if path.name.endswith(RECORD_SUFFIX):
            continue
        rec = _read_record(path)
        if rec is not None and rec.get("recipe") == recipe and verify(path) is None:
            return path
    return None
