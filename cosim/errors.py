"""Errors the toolchain raises on purpose.

Every message says what was wrong, where (file, key, variable or line) and what would
be accepted. The CLI turns `InputError` into exit code 2 and `RunError` into exit code 1,
without a traceback unless ``--debug`` is given.
"""

from __future__ import annotations

__all__ = [
    "CosimError",
    "InputError",
    "RunError",
    "Terminated",
]


class CosimError(Exception):
    """Base class of the toolchain's deliberate errors."""

    exit_code = 1


class InputError(CosimError, ValueError):
    """Bad input from the user: a scenario, a map, an FMU file or a command-line value."""

    exit_code = 2


class RunError(CosimError, RuntimeError):
    """A fault during a run: the FMU failed, returned NaN, or the run was interrupted."""

    exit_code = 1


class Terminated(KeyboardInterrupt):
    """SIGTERM outside the stepping loop, raised like Ctrl-C's KeyboardInterrupt so that
    every ``finally`` runs (temporary folders go); the CLI exits with 143."""
