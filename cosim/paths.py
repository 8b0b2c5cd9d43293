"""File names derived from input, and output paths that stay inside their folder.

Every file name the toolchain derives from input (a scenario's ``name``, a sweep's name,
a varied key, a log's stem) goes through :func:`safe_name`, one sanitiser, and every
output path built from one through :func:`inside`, which also checks that the path stays
inside its folder: ``name: ../../escaped`` or ``name: /etc/x`` writes
``<folder>/escaped-...`` and never outside ``<folder>``.
"""

from __future__ import annotations

import os
import pathlib
import re

from cosim.errors import InputError

__all__ = ["MAX_NAME_CHARS", "check_inside", "inside", "safe_name"]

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
