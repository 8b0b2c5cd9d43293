"""``cosim sweep SCENARIO --vary KEY=V1,V2,...``: a grid of cases on Dask, one row each."""

from __future__ import annotations

import argparse
import pathlib
import sys

from cosim.cli.common import (
    add_cluster_options,
    check_cluster_options,
    check_output_dir,
    check_table_path,
    print_run,
    run_exit_code,
    worker_timeout,
)
from cosim.errors import InputError

__all__ = [
    "format_rows",
    "main",
    "register",
]


def register(sub: argparse._SubParsersAction) -> None:
    from cosim.studies.keys import aliases_help

    p = sub.add_parser(
        "sweep",
        help="run a grid of scenario variants on Dask and tabulate the outcomes",
        description=(
            "Run every combination of the varied scenario keys as its own simulation, on "
            "a Dask LocalCluster (or --scheduler), and write one table row per case: the "
            "varied values, min miss distance and intrusion depth per target, path "
            "deviation, peak bank, wall time. Then draw PNG plots: clearance against each "
            "varied key, a heat map for each pair. Ctrl-C stops the sweep and keeps every "
            "finished row (continue with --resume)."
        ),
        epilog=f"Aliases: {aliases_help()}.",
    )
    p.add_argument(
        "scenario",
        type=pathlib.Path,
        help="a scenario YAML, or a sweep YAML (scenario:, vary:, set:)",
    )
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=V1,V2,...",
        help="vary a scenario key (dotted, e.g. ownship.tau_phi_s, targets[0].appear_s, "
        "or an alias) over the values; repeat for a grid",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        dest="sets",
        metavar="KEY=VALUE",
        help="set a scenario key for every case",
    )
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        metavar="TABLE",
        help="table file, .csv or .parquet (default: logs/sweep-<name>-<UTC>.csv)",
    )
    p.add_argument(
        "--plots",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="folder for the PNG plots (default: beside the table, named after it)",
    )
    p.add_argument("--no-plots", action="store_true", help="no PNG plots")
    add_cluster_options(p)
    p.set_defaults(func=main)


def _fmt(v) -> str:
    if isinstance(v, float):
        return f"{v:.4g}"
    return "-" if v is None else str(v)


def format_rows(rows, labels) -> str:
    cols = ["case", "status", *labels, "min_miss_m", "max_intrusion_m", "peak_bank_deg"]
    cols.append("wall_time_s")
    table = [cols] + [[_fmt(r.get(c)) for c in cols] for r in rows]
    widths = [max(len(row[i]) for row in table) for i in range(len(cols))]
    return "\n".join(
        "  ".join(c.rjust(w) for c, w in zip(row, widths, strict=True)) for row in table
    )


def main(args: argparse.Namespace) -> int:
    from cosim.studies.keys import load_sweep
    from cosim.studies.plots import plot_sweep
    from cosim.studies.runner import run_sweep
    from cosim.studies.table import default_table_path, read_table

    check_cluster_options(args)
    sweep = load_sweep(args.scenario, vary=args.vary, sets=args.sets)
    out = args.out or default_table_path(sweep.name, n_cases=sweep.n_cases)
    check_table_path(out)
    if not args.no_plots:
        check_output_dir(args.plots or out.with_suffix(""), "--plots")
    check_output_dir(args.mcap, "--mcap")
    print(
        f"sweep {sweep.name}: {sweep.n_cases} cases over "
        + " x ".join(f"{a.name} ({len(a.values)})" for a in sweep.axes),
        file=sys.stderr,
    )
    run = run_sweep(
        sweep,
        out,
        scheduler=args.scheduler,
        n_workers=args.workers,
        batch=args.batch,
        mcap_dir=args.mcap,
        resume=args.resume,
        progress=not args.no_progress,
        worker_timeout_s=worker_timeout(args),
    )
    rows = read_table(run.table)
    labels = [a.name for a in sweep.axes]
    if len(rows) <= 60:
        print(format_rows(rows, labels))
    print_run(run)
    print(f"table: {run.table}")
    for r in rows:
        if r["status"] in ("invalid", "failed"):
            print(f"case {r['case']} {r['status']}: {r['error']}", file=sys.stderr)
    if rows and all(r["status"] == "invalid" for r in rows):  # every case refused
        raise InputError(
            f"{args.scenario}: none of the {len(rows):,} cases is valid (the loader refused "
            f"each one; case {rows[0]['case']}: {rows[0]['error']})"
        )
    if not args.no_plots and rows:
        plots = args.plots or run.table.with_suffix("")
        for path in plot_sweep(rows, sweep.axes, plots, sweep.name):
            print(f"plot: {path}")
    return run_exit_code(run, rows)
