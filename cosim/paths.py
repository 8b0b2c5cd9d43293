"""File names derived from input, and output paths that stay inside their folder."""

from __future__ import annotations

import re

__all__ = ["safe_name"]


def safe_name(name: str) -> str:
    """``name`` as one file-name component: runs of anything but letters, digits, ``_``,
    ``.`` and ``-`` become ``_``; never empty, never ``.`` or ``..``."""
    out = re.sub(r"[^A-Za-z0-9_.-]+", "_", name).strip("_.")
    return out or "run"
