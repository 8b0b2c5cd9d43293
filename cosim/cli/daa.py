"""``cosim export-daa LOG.mcap``: a run as a NASA DAIDALUS ``.daa`` encounter file."""

from __future__ import annotations

import argparse
import pathlib

from cosim.cli.common import check_output_file, write_output_file
from cosim.errors import InputError

__all__ = ["main", "register"]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "export-daa",
        help="write a run log as a DAIDALUS .daa file",
        description=(
            "Write the ownship and the targets of a run log as a DAIDALUS .daa file: "
            "Euclidean columns (sx, sy, sz east-north-up in m, vx, vy, vz in m/s, time in "
            "s), the ownship first, sampled at --rate. `cosim run F.daa` flies one back."
        ),
    )
    p.add_argument("log", type=pathlib.Path, help="run log (.mcap)")
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        metavar="F.daa",
        help="output file (default: the log's name with .daa)",
    )
    p.add_argument(
        "--rate",
        type=float,
        default=1.0,
        metavar="HZ",
        help="sample rate, Hz (default 1; the log's step rate divided by a whole number)",
    )
    p.set_defaults(func=main)


def main(args: argparse.Namespace) -> int:
    from cosim.daafile import format_daa, log_states
    from cosim.log.reader import read_log

    out = args.out if args.out is not None else args.log.with_suffix(".daa")
    if out.resolve() == args.log.resolve():
        raise InputError(f"--out {out}: would overwrite the log itself")
    check_output_file(out, "--out")
    log = read_log(args.log)
    names, t, pos, vel = log_states(log, args.rate, origin=str(args.log))
    text = format_daa(
        names, t, pos, vel, comment=f"exported by cosim export-daa from {args.log.name}"
    )
    write_output_file(out, text, "--out")
    print(f"cosim: wrote {out} ({len(t)} times, {len(names) - 1} traffic)")
    return 0
