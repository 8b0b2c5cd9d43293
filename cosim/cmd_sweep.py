"""``cosim sweep SCENARIO --vary KEY=V1,V2,...``: a grid of cases on Dask, one row each."""

from __future__ import annotations

import argparse
import pathlib
import sys

from cosim.errors import InputError


def add_cluster_options(p: argparse.ArgumentParser) -> None:
    """Options shared by ``sweep`` and ``encounters``: where cases run, how they report."""
    p.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        default=None,
        help="address of an existing Dask scheduler (tcp://host:8786); default: a "
        "LocalCluster of one single-threaded worker process per core",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        metavar="N",
        help="worker processes of the local cluster (default: one per core)",
    )
    p.add_argument(
        "--batch",
        type=int,
        default=None,
        metavar="N",
        help="cases per Dask task (default: chosen from the number of cases and workers)",
    )
    p.add_argument(
        "--mcap",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="also write one MCAP log per case to DIR (default: no logs)",
    )
    p.add_argument(
        "--resume",
        action="store_true",
        help="continue an existing --out table: cases already in it are not run again",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")


def check_cluster_options(args: argparse.Namespace) -> None:
    if args.workers is not None and args.workers < 1:
        raise InputError(f"--workers must be >= 1, got {args.workers}")
    if args.batch is not None and args.batch < 1:
        raise InputError(f"--batch must be >= 1, got {args.batch}")
    if args.workers is not None and args.scheduler is not None:
        raise InputError("--workers sizes a local cluster; it cannot be used with --scheduler")


def check_table_path(out: pathlib.Path) -> None:
    if out.suffix not in (".csv", ".parquet"):
        raise InputError(f"--out {out}: the table must end in .csv or .parquet")
    if out.is_dir():
        raise InputError(f"--out {out}: is a directory; give a file path")


def register(sub: argparse._SubParsersAction) -> None:
    from cosim.sweep import aliases_help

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


def print_run(run, stream=None) -> None:
    """One line: how many cases ran, how, in what time, on how many workers."""
    stream = sys.stdout if stream is None else stream
    counts = ", ".join(f"{v} {k}" for k, v in run.counts.items() if v)
    done = len(run.rows) + run.skipped
    state = "interrupted" if run.interrupted else "done"
    extra = f", {run.skipped} already in the table" if run.skipped else ""
    print(
        f"{state}: {done}/{run.n_cases} cases ({counts or 'none run'}{extra}) in "
        f"{run.wall_time_s:.1f} s on {run.n_workers} worker(s)",
        file=stream,
    )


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
    from cosim.sweep import default_table_path, load_sweep, plot_sweep, read_table, run_sweep

    check_cluster_options(args)
    sweep = load_sweep(args.scenario, vary=args.vary, sets=args.sets)
    out = args.out or default_table_path(sweep.name)
    check_table_path(out)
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
    if not args.no_plots and rows:
        plots = args.plots or run.table.with_suffix("")
        for path in plot_sweep(rows, sweep.axes, plots, sweep.name):
            print(f"plot: {path}")
    if run.interrupted:
        return 130
    return 1 if any(r["status"] == "failed" for r in rows) else 0
