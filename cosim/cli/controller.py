"""``cosim controller build SCENARIO``: the scenario's guidance and tracker as an FMU."""

from __future__ import annotations

import argparse
import pathlib
import sys

from cosim.errors import InputError

__all__ = [
    "register",
]


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``controller`` command and its ``build`` action."""
    parser = subparsers.add_parser(
        "controller",
        help="export guidance and tracker as a controller FMU",
        description=(
            "The controller as an FMU: guidance and the designed tracker of one scenario, "
            "for other co-simulation masters (libcosim, ecos) or for `cosim run` with "
            "controller: {fmu: ..., map: ...}."
        ),
    )
    actions = parser.add_subparsers(dest="controller_action", metavar="ACTION")
    build = actions.add_parser(
        "build",
        help="build UavController-<scenario>.fmu (FMI 2.0, pythonfmu)",
        description=(
            "Export the scenario's guidance (mode, rate, look-ahead, margin with 'auto' "
            "resolved, limits, the targets' semi-axes) and the tracker designed for its lags "
            "and step, twice: for a master that steps the controller before the plant "
            "(delay_steps 0, cosim's master) and for one that steps both together (1, "
            "libcosim, ecos; the FMU's default). Writes the FMU and its controller map, "
            "validates the FMU with fmpy and prints its findings, the timing it was designed "
            "for, and last the path of the FMU. Cached under $XDG_CACHE_HOME/uav-cosim."
        ),
    )
    build.add_argument("scenario", type=pathlib.Path, help="scenario YAML file")
    build.add_argument(
        "--fmi",
        type=int,
        choices=(2, 3),
        default=2,
        help="FMI version (2 only: pythonfmu 0.7.0 exports FMI 2.0)",
    )
    build.add_argument(
        "--out",
        type=pathlib.Path,
        metavar="DIR",
        help="also write the FMU and its map into DIR (created if missing)",
    )
    build.add_argument("--force", action="store_true", help="rebuild even if cached")
    build.set_defaults(func=_build)

    def _usage(args: argparse.Namespace) -> int:
        parser.print_help(sys.stderr)
        return 2

    parser.set_defaults(func=_usage)


def _build(args: argparse.Namespace) -> int:
    from cosim.controller.export import build_controller_fmu, timing_text
    from cosim.scenario import load_scenario

    if args.fmi != 2:
        raise InputError(
            f"--fmi {args.fmi}: the controller FMU is exported with pythonfmu 0.7.0, which "
            "writes FMI 2.0 only; accepted: --fmi 2"
        )
    if args.out is not None and args.out.exists() and not args.out.is_dir():
        raise InputError(f"--out {args.out}: is a file; give a directory for the FMU")
    scn = load_scenario(args.scenario)
    built = build_controller_fmu(scn, args.out, force=args.force)
    n = len(built.warnings)
    print(f"fmpy.validation.validate_fmu: {n} finding(s)" + (":" if n else ""))
    for w in built.warnings:
        known = "ModelStructure/InitialUnknowns" in w
        print(
            f"  - {w}" + (" (pythonfmu writes no InitialUnknowns; the FMU runs)" if known else "")
        )
    print(f"{built.path.name}: {timing_text(built.config)}")
    print(f"controller map for cosim run: {built.map_path}")
    print(built.path)
    return 0
