"""FMU archives: checked before they are read, unpacked bounded, always cleaned up.

An FMU is a zip file, and every zip is input: :func:`check_archive` refuses, before
fmpy reads a byte of it, an archive whose entries have absolute paths, drive letters,
backslashes or ``..`` components, are symbolic links, number more than ``MAX_ENTRIES``
or unpack to more than ``MAX_UNPACKED_BYTES`` (an FMU of 2.7 MB can hold 1.9 GB of
zeros), or whose modelDescription.xml is over ``MAX_XML_BYTES``; :func:`binary_problem`
says when it has no binary for this platform.
:func:`extract_fmu` unpacks it (counting the bytes as they come, whatever the headers
claim) into a folder of its own under :func:`extraction_root` named after this
process, removed by :func:`remove_extraction` when the instance is freed, on any
failure while unpacking, at exit, and, for a process that was killed (SIGKILL leaves no
chance), by the next extraction of any process, which removes the folders of processes
that no longer exist.
"""

from __future__ import annotations

import atexit
import os
import pathlib
import re
import shutil
import stat
import tempfile
import zipfile
from typing import Any

from cosim.errors import InputError, RunError
from cosim.paths import NO_SPACE
from plant.cache import private_folder

__all__ = [
    "EXTRACT_PREFIX",
    "MAX_ENTRIES",
    "MAX_UNPACKED_BYTES",
    "MAX_XML_BYTES",
    "binary_path",
    "binary_problem",
    "check_archive",
    "clean_stale_extractions",
    "elf_problem",
    "extract_fmu",
    "extraction_root",
    "live_extractions",
    "load_problem",
    "remove_all_extractions",
    "remove_extraction",
]

#: Most bytes an FMU may unpack to.
MAX_UNPACKED_BYTES = 1 << 30
#: Most entries an FMU archive may have.
MAX_ENTRIES = 100_000
#: Largest modelDescription.xml read (fmpy parses it whole, in memory).
MAX_XML_BYTES = 64 << 20
#: Extraction folders are ``<root>/<prefix><pid>-<random>``.
EXTRACT_PREFIX = "fmu-"

_LIVE: set[str] = set()  # this process's extraction folders


def extraction_root() -> pathlib.Path:
    """Where FMUs are unpacked: ``$COSIM_FMU_UNPACK_DIR``, else ``<tmp>/uav-cosim-<uid>``,
    created mode 0700. A folder there that is not the user's own and private (another
    user's, one anyone may write, a symbolic link, a plain file) is not used: a private
    ``mkdtemp`` folder of this process is, with one warning (plant.cache.private_folder),
    so another local user cannot swap a binary while it is unpacked and loaded."""
    env = os.environ.get("COSIM_FMU_UNPACK_DIR")
    if env:
        return private_folder(pathlib.Path(env), "the FMU unpack folder")
    uid = os.getuid() if hasattr(os, "getuid") else 0
    root = pathlib.Path(tempfile.gettempdir()) / f"uav-cosim-{uid}"
    return private_folder(root, "the FMU unpack folder")


# --------------------------------------------------------------------------- checks


def _entry_problem(info: zipfile.ZipInfo) -> str | None:
    name = info.filename
    if "\\" in name:
        return "has a backslash (zip entries use forward slashes)"
    if name.startswith("/") or re.match(r"^[A-Za-z]:", name):
        return "is an absolute path"
    if "\0" in name:
        return "has a NUL character"
    if ".." in name.split("/"):
        return "climbs out of the archive with '..'"
    if stat.S_ISLNK(info.external_attr >> 16):
        return "is a symbolic link"
    return None


def check_archive(path: pathlib.Path) -> None:
    """Refuse an unsafe or oversized FMU archive (module notes) before anything reads it.

    A file that is not a zip archive passes: fmpy says so in its own words.
    """
    try:
        with zipfile.ZipFile(path) as zf:
            infos = zf.infolist()
    except (zipfile.BadZipFile, OSError, ValueError, EOFError):
        return
    if len(infos) > MAX_ENTRIES:
        raise InputError(
            f"{path}: not a usable FMU: {len(infos):,} zip entries, more than the "
            f"{MAX_ENTRIES:,} an FMU may have"
        )
    for info in infos:
        why = _entry_problem(info)
        if why is not None:
            raise InputError(
                f"{path}: not a safe FMU: the zip entry {info.filename!r} {why}; an FMU's "
                "entries are relative paths with forward slashes inside the archive"
            )
    for info in infos:
        if info.filename == "modelDescription.xml" and info.file_size > MAX_XML_BYTES:
            raise InputError(
                f"{path}: not a usable FMU: its modelDescription.xml is "
                f"{info.file_size / (1 << 20):,.0f} MiB, more than the limit of "
                f"{MAX_XML_BYTES >> 20} MiB (fmpy reads it whole)"
            )
    total = sum(i.file_size for i in infos)
    if total > MAX_UNPACKED_BYTES:
        raise InputError(
            f"{path}: not a usable FMU: it unpacks to {total / (1 << 20):,.0f} MiB, more "
            f"than the limit of {MAX_UNPACKED_BYTES / (1 << 20):,.0f} MiB"
        )


def binary_path(md: Any) -> str:
    """The archive path of the co-simulation binary for this platform."""
    import fmpy

    fmi3 = str(md.fmiVersion).startswith("3")
    platform = fmpy.platform_tuple if fmi3 else fmpy.platform
    ident = md.coSimulation.modelIdentifier
    return f"binaries/{platform}/{ident}{fmpy.sharedLibraryExtension}"


#: Largest binary whose headers :func:`binary_problem` reads from the archive.
MAX_CHECKED_BINARY_BYTES = 256 << 20


def elf_problem(data: bytes) -> str | None:
    """Why an ELF shared library (its bytes) cannot be loaded whole, or None: a file
    cut short (a segment or the section table beyond its end) would be mapped by
    ``dlopen`` past the end of the file, and the first touch of that page kills the
    process with SIGBUS. Not an ELF file: None (the loader says what it thinks)."""
    import struct

    if data[:4] != b"\x7fELF":
        return None
    size = len(data)
    if size < 52 or data[4] not in (1, 2) or data[5] not in (1, 2):
        return f"it is {size:,} bytes, too short for its ELF header"
    end = "<" if data[5] == 1 else ">"
    if data[4] == 2:  # 64-bit
        if size < 64:
            return f"it is {size:,} bytes, too short for its ELF header"
        phoff, shoff = struct.unpack_from(end + "QQ", data, 32)
        phentsize, phnum, shentsize, shnum = struct.unpack_from(end + "HHHH", data, 54)
        ph_fmt, ph_fields = end + "IIQQQQ", (0, 2, 5)  # type, offset, filesz
    else:
        phoff, shoff = struct.unpack_from(end + "II", data, 28)
        phentsize, phnum, shentsize, shnum = struct.unpack_from(end + "HHHH", data, 42)
        ph_fmt, ph_fields = end + "IIIIII", (0, 1, 4)
    cut = f"it is cut short: {size:,} bytes, but"
    if phoff + phentsize * phnum > size:
        return f"{cut} its program headers end at byte {phoff + phentsize * phnum:,}"
    for i in range(phnum):
        fields = struct.unpack_from(ph_fmt, data, phoff + i * phentsize)
        kind, offset, filesz = (fields[j] for j in ph_fields)
        if kind == 1 and offset + filesz > size:  # PT_LOAD
            return f"{cut} a segment it loads ends at byte {offset + filesz:,}"
    if shoff and shoff + shentsize * shnum > size:
        return f"{cut} its section table ends at byte {shoff + shentsize * shnum:,}"
    return None


def binary_problem(path: pathlib.Path, md: Any) -> str | None:
    """Why the FMU cannot run on this platform (no binary for it, or one cut short that
    could not be loaded whole: :func:`elf_problem`), or None."""
    want = binary_path(md)
    try:
        with zipfile.ZipFile(path) as zf:
            names = zf.namelist()
            if want in names and zf.getinfo(want).file_size <= MAX_CHECKED_BINARY_BYTES:
                why = elf_problem(zf.read(want))
                if why is not None:
                    return f"its binary {want} is damaged: {why}"
    except (zipfile.BadZipFile, OSError, EOFError, ValueError):  # pragma: no cover - read before
        return None
    if want in names:
        return None
    platforms = sorted(
        {n.split("/")[1] for n in names if n.startswith("binaries/") and n.count("/") >= 2}
    )
    has = f"it has binaries for: {', '.join(platforms)}" if platforms else "it has no binaries"
    source = any(n.startswith("sources/") for n in names)
    hint = "; it holds sources: compile them first (fmpy can)" if source else ""
    return f"no binary for this platform: {want} is not in the FMU ({has}){hint}"


#: The child process :func:`load_problem` loads a binary in (it ends with os._exit: no
#: library finalizer of the FMU runs).
_LOAD_CHILD = "import ctypes, os, sys; ctypes.CDLL(sys.argv[1]); os._exit(0)"
#: Longest the child may take to load a binary.
LOAD_TIMEOUT_S = 60.0


def load_problem(path: pathlib.Path, md: Any) -> str | None:
    """Why the FMU's binary does not load (``dlopen``), tried in a child process so that
    a binary that kills its loader (SIGBUS, SIGSEGV in its initialisers) kills only the
    child; None when it loads. For ``cosim check-fmu``: a run loads it in-process."""
    import signal
    import subprocess
    import sys

    want = binary_path(md)
    folder = extract_fmu(path)
    try:
        lib = folder / want
        if not lib.is_file():
            return None  # binary_problem says so
        try:
            res = subprocess.run(
                [sys.executable, "-c", _LOAD_CHILD, str(lib)],
                capture_output=True,
                text=True,
                timeout=LOAD_TIMEOUT_S,
                stdin=subprocess.DEVNULL,
                check=False,
            )
        except subprocess.TimeoutExpired:
            return (
                f"its binary {want} did not load within {LOAD_TIMEOUT_S:g} s (in a child process)"
            )
        if res.returncode == 0:
            return None
        if res.returncode < 0:
            try:
                name = signal.Signals(-res.returncode).name
            except ValueError:
                name = f"signal {-res.returncode}"
            return f"its binary {want} cannot be loaded: loading it (in a child) gave {name}"
        last = (res.stderr.strip().splitlines() or ["(no message)"])[-1]
        last = last.replace(f"{folder}{os.sep}", "")
        return f"its binary {want} cannot be loaded: {last}"
    finally:
        remove_extraction(folder)


# --------------------------------------------------------------------------- unpacking


def extract_fmu(path: pathlib.Path) -> pathlib.Path:
    """Unpack a checked FMU into a fresh folder of this process; return the folder.

    Raises InputError for an unsafe or oversized archive (also one whose entries turn
    out larger than their headers say) and RunError when the disk fills; the folder is
    removed before either is raised.
    """
    path = pathlib.Path(path)
    check_archive(path)
    root = extraction_root()  # the user's own, private (or a private mkdtemp folder)
    clean_stale_extractions(root)
    folder = pathlib.Path(tempfile.mkdtemp(prefix=f"{EXTRACT_PREFIX}{os.getpid()}-", dir=root))
    _LIVE.add(str(folder))
    try:
        _unpack(path, folder)
    except BaseException as exc:
        remove_extraction(folder)
        if isinstance(exc, OSError):
            if exc.errno in NO_SPACE:
                raise RunError(f"{path}: no space left on device unpacking it in {root}") from None
            raise InputError(f"{path}: cannot unpack the FMU ({exc.strerror or exc})") from None
        if isinstance(exc, (zipfile.BadZipFile, EOFError, ValueError)):
            raise InputError(f"{path}: not a readable FMU ({exc})") from None
        raise
    return folder


def _unpack(path: pathlib.Path, folder: pathlib.Path) -> None:
    budget = MAX_UNPACKED_BYTES
    base = folder.resolve()
    with zipfile.ZipFile(path) as zf:
        for info in zf.infolist():
            dest = (folder / info.filename).resolve()
            if dest != base and base not in dest.parents:  # pragma: no cover - checked
                raise InputError(f"{path}: the zip entry {info.filename!r} leaves the archive")
            if info.is_dir():
                dest.mkdir(parents=True, exist_ok=True)
                continue
            dest.parent.mkdir(parents=True, exist_ok=True)
            with zf.open(info) as src, open(dest, "wb") as out:
                while True:
                    block = src.read(1 << 20)
                    if not block:
                        break
                    budget -= len(block)
                    if budget < 0:
                        raise InputError(
                            f"{path}: not a usable FMU: it unpacks to more than the limit of "
                            f"{MAX_UNPACKED_BYTES / (1 << 20):,.0f} MiB (its zip headers "
                            "claim less)"
                        )
                    out.write(block)


def remove_extraction(folder: str | os.PathLike | None) -> None:
    """Remove an extraction folder (quietly: it may be gone already)."""
    if not folder:
        return
    shutil.rmtree(folder, ignore_errors=True)
    _LIVE.discard(str(folder))


def live_extractions() -> tuple[str, ...]:
    """This process's extraction folders that still exist."""
    return tuple(sorted(_LIVE))


def remove_all_extractions() -> None:
    """Remove every extraction folder of this process (at exit, or before a hard exit)."""
    for folder in list(_LIVE):
        remove_extraction(folder)


atexit.register(remove_all_extractions)


def clean_stale_extractions(root: pathlib.Path | None = None) -> list[pathlib.Path]:
    """Remove the extraction folders of processes that no longer exist; return them."""
    root = extraction_root() if root is None else root
    removed = []
    try:
        entries = list(os.scandir(root))
    except OSError:
        return removed
    for entry in entries:
        m = re.fullmatch(rf"{re.escape(EXTRACT_PREFIX)}(\d+)-.*", entry.name)
        if not m or not entry.is_dir(follow_symlinks=False):
            continue
        pid = int(m.group(1))
        if pid == os.getpid() or _alive(pid):
            continue
        shutil.rmtree(entry.path, ignore_errors=True)
        removed.append(pathlib.Path(entry.path))
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process: alive
        return True
    except OSError:  # pragma: no cover
        return True
    return True
