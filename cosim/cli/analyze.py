"""``cosim analyze LOG.mcap``: the summary and the figures of a run, from its log alone."""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

from cosim.cli.common import check_output_dir, check_output_file, write_output_file
from cosim.errors import RunError
from cosim.paths import inside

__all__ = [
    "default_out_dir",
    "main",
    "register",
]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "analyze",
        help="recompute a run's summary from its MCAP log and plot it",
        description=(
            "Read a run log (complete, interrupted, or truncated by a killed run), "
            "recompute the summary from the logged trajectory and the attached scenario, "
            "print it, and write PNG figures: 3D trace with the ellipsoids, miss distance "
            "against time, commanded against achieved bank and pitch, step timing."
        ),
    )
    p.add_argument("log", type=pathlib.Path, help="the .mcap file a run wrote")
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="folder for the figures (default: next to the log, named after it)",
    )
    p.add_argument(
        "--json",
        type=pathlib.Path,
        default=None,
        metavar="PATH",
        help="also write the summary as JSON to PATH (the keys of `cosim run --json`, "
        "plus 'truncated')",
    )
    p.add_argument("--no-figures", action="store_true", help="only the summary, no PNG files")
    p.set_defaults(func=main)


def default_out_dir(log: pathlib.Path) -> pathlib.Path:
    """``logs/run.mcap`` -> ``logs/run/``: the figures go beside the log (the folder name
    made safe: a log named ``...mcap`` does not send them to ``logs/..``)."""
    out = inside(log.parent, log.stem, "the figure folder")
    return out if out != log else inside(log.parent, f"{log.name}.figures", "the figure folder")


def main(args: argparse.Namespace) -> int:
    from cosim.analysis import analyze_log, result_dict, summary_differences, write_figures
    from cosim.summary import format_table

    check_output_file(args.json, "--json")
    out = None
    if not args.no_figures:
        out = args.out if args.out is not None else default_out_dir(args.log)
        check_output_dir(out, "--out" if args.out is not None else "the figure folder")
    runlog, result = analyze_log(args.log)
    if runlog.truncated:
        print(
            f"cosim: warning: {args.log} is truncated ({runlog.note}); analysed its "
            f"{runlog.steps} complete steps, t = {runlog.t[0]:g} to {runlog.t[-1]:g} s",
            file=sys.stderr,
        )
    if runlog.status in ("interrupted", "failed"):
        why = f": {runlog.error}" if runlog.error else ""
        print(f"cosim: warning: the run in {args.log} was {runlog.status}{why}", file=sys.stderr)
    for what in runlog.corrupt:
        print(f"cosim: warning: {args.log}: {what}", file=sys.stderr)
    diffs = summary_differences(runlog, result)
    for d in diffs or []:
        print(f"cosim: warning: {args.log}: summary.json disagrees: {d}", file=sys.stderr)
    print(format_table(result))
    if out is not None:
        for path in write_figures(runlog, out):
            print(f"figure: {path}")
    if args.json is not None:
        text = json.dumps(result_dict(runlog, result), indent=2, allow_nan=False)
        write_output_file(args.json, text + "\n", "--json")
    # what could be read is above; a damaged or altered log is still a fault (exit 1)
    if runlog.corrupt:
        lost = f"{runlog.lost_steps:,} steps lost" if runlog.lost_steps else "no step lost"
        raise RunError(
            f"{args.log}: the log is corrupt: {len(runlog.corrupt)} damaged part(s), {lost}; "
            f"the summary above is of the {runlog.steps:,} steps that could be read"
        )
    if diffs:
        raise RunError(
            f"{args.log}: summary.json, the summary the run attached, disagrees with the "
            f"one recomputed from its steps in {len(diffs)} value(s) (the first: {diffs[0]}); "
            "the attachment was altered, or the steps were"
        )
    return 0
