"""``cosim check-fmu X.fmu [--map MAP.yaml]``: validate an FMU and check a port map."""

from __future__ import annotations

import argparse
import pathlib

from cosim.errors import InputError

__all__ = [
    "main",
    "register",
]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``check-fmu`` command."""
    p = subparsers.add_parser(
        "check-fmu",
        help="validate an FMU, list its variables, check a port or controller map against it",
        description=(
            "Validate an FMU with fmpy (findings are warnings), list its variables (name, "
            "causality, type, unit) and, with --map, check every variable the map names: "
            "missing (with the closest names), wrong causality, wrong type, unit mismatch. "
            "The map is a plant's port map or a controller map (kind: controller, or a "
            "commands/guidance key). Unsafe archives (absolute or backslashed entry names, "
            "more than 1 GiB unpacked) are refused, and an FMU without a binary for this "
            "platform is a problem. Exit code 2 when there is any problem."
        ),
    )
    p.add_argument("fmu", type=pathlib.Path, help="the .fmu file")
    p.add_argument(
        "--map",
        type=pathlib.Path,
        default=None,
        metavar="MAP.yaml",
        help="port map or controller map to check",
    )
    p.add_argument("--no-variables", action="store_true", help="do not list the FMU's variables")
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from cosim.slaves.fmucheck import check_fmu

    report = check_fmu(args.fmu, args.map, load=True)  # the binary loaded in a child
    print(report.format(variables=not args.no_variables))
    if not report.ok:  # the report above lists them; one error line says so
        raise InputError(report.problem_text())
    return 0
