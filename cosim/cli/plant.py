"""``cosim plant build``: compile the built-in plant FMU and print its path."""

from __future__ import annotations

import argparse
import pathlib
import sys

from cosim.cli.common import check_output_dir
from cosim.errors import InputError, RunError
from cosim.paths import NO_SPACE

__all__ = [
    "register",
]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``plant`` command and its ``build`` action."""
    parser = subparsers.add_parser(
        "plant",
        help="build the built-in plant FMU",
        description="The built-in plant: own UAV and targets as a C co-simulation FMU.",
    )
    actions = parser.add_subparsers(dest="plant_action", metavar="ACTION")
    build = actions.add_parser(
        "build",
        help="compile and zip the FMU (cached by a hash of the sources)",
        description=(
            "Compile the UAVPlant FMU with the system C compiler (or $CC) and zip it. "
            "The result is cached under $XDG_CACHE_HOME/uav-cosim; the last line printed "
            "is the path of the FMU."
        ),
    )
    build.add_argument(
        "--fmi", type=int, choices=(2, 3), default=2, help="FMI version (default: 2)"
    )
    build.add_argument(
        "--out",
        type=pathlib.Path,
        metavar="DIR",
        help="also write UAVPlant-fmi<N>.fmu into DIR (created if missing)",
    )
    build.add_argument("--force", action="store_true", help="rebuild even if cached")
    build.set_defaults(func=_build)

    def _usage(args: argparse.Namespace) -> int:
        parser.print_help(sys.stderr)
        return 2

    parser.set_defaults(func=_usage)


def _build(args: argparse.Namespace) -> int:
    from plant.build import PlantBuildError, build_fmu

    if args.out is not None and args.out.exists() and not args.out.is_dir():
        raise InputError(f"--out {args.out}: is a file; give a directory for the FMU")
    check_output_dir(args.out, "--out")
    try:
        path = build_fmu(args.fmi, args.out, force=args.force)
    except PlantBuildError as exc:
        raise RunError(str(exc)) from exc
    except OSError as exc:  # the cache or --out could not be written after all
        where = exc.filename or args.out or "the FMU cache"
        if exc.errno in NO_SPACE:
            raise RunError(f"{where}: no space left on device while building the FMU") from None
        raise InputError(f"--out {where}: cannot write the FMU ({exc.strerror or exc})") from None
    print(path)
    return 0
