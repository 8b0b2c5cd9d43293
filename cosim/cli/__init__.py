"""The ``cosim`` command line: a thin layer over importable functions.

Each sub-command lives in a module ``cosim.cli.<name>`` that provides
``register(subparsers)``; the parser it adds sets ``func`` to a callable taking the
parsed arguments and returning an exit code.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import signal
import sys
import threading
import traceback
from signal import SIGINT, SIGTERM

from cosim.errors import CosimError, Terminated

__all__ = ["build_parser", "main"]

# Sub-command modules, in the order `cosim --help` lists them.
COMMAND_MODULES = (
    "cosim.cli.run",
    "cosim.cli.analyze",
    "cosim.cli.layout",
    "cosim.cli.design",
    "cosim.cli.sweep",
    "cosim.cli.encounters",
    "cosim.cli.daa",
    "cosim.cli.check_fmu",
    "cosim.cli.plant",
    "cosim.cli.controller",
)


class _Parser(argparse.ArgumentParser):
    """Argument parser whose usage errors exit with code 2 and a one-line message."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """Build the ``cosim`` parser with every sub-command."""
    parser = _Parser(
        prog="cosim",
        description="Co-simulation toolchain for UAV collision avoidance.",
    )
    parser.add_argument("--debug", action="store_true", help="show the full traceback of an error")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        importlib.import_module(name).register(sub)
    return parser


@contextlib.contextmanager
def _signals_as_exceptions():
    """SIGINT raises KeyboardInterrupt and SIGTERM raises Terminated, whatever the
    process inherited (a background job starts with SIGINT ignored, and SIGTERM's
    default kills at once): every ``finally`` runs, nothing half-made is left in the
    caches, and the command ends with one line and 130 or 143. The stepping loop puts
    its own handlers over these (cosim.run): there a signal stops at a step boundary."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def on_int(signum, frame):
        raise KeyboardInterrupt

    def on_term(signum, frame):
        raise Terminated

    previous = {sig: signal.signal(sig, h) for sig, h in ((SIGINT, on_int), (SIGTERM, on_term))}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


def main(argv: list[str] | None = None) -> int:
    """Run the command line; return the process exit code."""
    with _signals_as_exceptions():
        try:
            return _main(argv)
        except Terminated:  # while parsing, or while printing the error of another
            print("cosim: terminated by SIGTERM", file=sys.stderr)
            return 143
        except KeyboardInterrupt:
            print("cosim: interrupted by SIGINT", file=sys.stderr)
            return 130


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help(sys.stderr)
        return 2
    try:
        return int(args.func(args) or 0)
    except CosimError as exc:
        if args.debug:
            traceback.print_exc()
        print(f"cosim: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt as exc:
        if args.debug:
            traceback.print_exc()
        term = isinstance(exc, Terminated)
        what = "terminated by SIGTERM" if term else "interrupted by SIGINT"
        print(f"cosim: {what} ({args.command} stopped)", file=sys.stderr)
        return 143 if term else 130
    except Exception as exc:  # a bug: say so in one line; --debug shows where
        if args.debug:
            traceback.print_exc()
        print(
            f"cosim: internal error: {type(exc).__name__}: {exc} "
            "(this is a bug; run with --debug for the traceback)",
            file=sys.stderr,
        )
        return 1
