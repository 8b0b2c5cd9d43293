"""``cosim layout [SCENARIO ...]``: write the Foxglove layout of the log's topics."""

from __future__ import annotations

import argparse
import pathlib

from cosim.cli.common import check_output_file, write_output_file

__all__ = [
    "register",
]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "layout",
        help="write a Foxglove layout for cosim logs",
        description=(
            "Write a Foxglove layout (JSON, built with foxglove-sdk's foxglove.layouts): a "
            "3D panel following the UAV with /scene, plots of commanded against achieved "
            "bank and pitch, each target's miss distance, the step phases, and the raw "
            "/guidance messages. Import it in Foxglove (Layouts, Import from file) and "
            "open a log or a live run (cosim run --live)."
        ),
    )
    p.add_argument(
        "scenarios",
        nargs="*",
        type=pathlib.Path,
        metavar="SCENARIO",
        help="plot the miss distance of these scenarios' targets (default: the paper "
        "scenarios' target1 and target2)",
    )
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=pathlib.Path("cosim-layout.json"),
        metavar="PATH",
        help="where the layout goes (default: cosim-layout.json; the repository's is "
        "docs/foxglove/cosim-layout.json)",
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from cosim.log.foxglove_layout import PAPER_TARGETS, layout_json
    from cosim.scenario import load_scenario

    check_output_file(args.out, "--out")
    names: list[str] = []
    for path in args.scenarios:
        for t in load_scenario(path).targets:
            if t.name not in names:
                names.append(t.name)
    write_output_file(args.out, layout_json(names if args.scenarios else PAPER_TARGETS), "--out")
    print(f"layout: {args.out}")
    return 0
