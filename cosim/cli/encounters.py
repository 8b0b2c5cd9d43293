"""``cosim encounters --kind KIND --n N --seed S``: seeded Monte Carlo encounters on Dask."""

from __future__ import annotations

import argparse
import json
import math
import pathlib
import sys

from cosim.cli.common import (
    add_cluster_options,
    check_cluster_options,
    check_output_dir,
    check_output_file,
    check_table_path,
    print_run,
    run_exit_code,
    worker_timeout,
    write_output_file,
)
from cosim.errors import InputError

__all__ = [
    "build",
    "main",
    "register",
]


def _pair(text: str, option: str) -> tuple[float, float]:
    try:
        parts = [float(x) for x in text.split(",")]
    except ValueError:
        parts = []
    if len(parts) == 1:
        parts = parts * 2
    if len(parts) != 2 or not all(math.isfinite(x) for x in parts) or parts[0] > parts[1]:
        raise InputError(f"{option} {text!r}: give LOW,HIGH (two numbers, LOW <= HIGH)")
    return parts[0], parts[1]


def register(sub: argparse._SubParsersAction) -> None:
    from cosim.studies.encounters import KINDS

    p = sub.add_parser(
        "encounters",
        help="run seeded Monte Carlo encounters and report intrusion and clearance",
        description=(
            "Generate N seeded encounters around a chosen closest point of approach, "
            "projected back in time (docs/sweep.md), run each as its own simulation "
            "through the sweep machinery, and report the intrusion rate, the clearance "
            "distribution and the share of geometries that cannot be resolved (the "
            "documented criterion). The margin defaults to auto (the lag-aware rule)."
        ),
    )
    p.add_argument(
        "--model",
        choices=("uniform", "uncor"),
        default="uniform",
        help="uniform: the project's own random geometries of --kind (default); uncor: "
        "intruders from MIT LL's uncorrelated encounter model, paired by importance "
        "sampling, each flown equipped and with guidance.mode off, scored by NMAC and "
        "DO-365 loss of well clear (docs/traffic.md)",
    )
    p.add_argument(
        "--kind",
        default=None,
        help=f"{' | '.join(KINDS)} | mixed, or a comma-separated list (default: mixed; "
        "with several, encounter i is of kind i mod their number); uniform model only",
    )
    p.add_argument(
        "--turn-rate",
        default=None,
        metavar="LOW,HIGH",
        help="uniform: every target turns towards the own UAV late, at a rate drawn from "
        "LOW..HIGH deg/s (default: none, straight targets)",
    )
    p.add_argument(
        "--turn-start",
        default="3,10",
        metavar="LOW,HIGH",
        help="uniform, with --turn-rate: the turn starts LOW..HIGH s before the target's "
        "closest approach (default 3,10)",
    )
    p.add_argument(
        "--intruder-manoeuvres",
        choices=("model", "none"),
        default="model",
        help="uncor: the model's turn-rate, vertical-rate and acceleration changes "
        "(default), or none (each intruder flies straight at its initial velocity)",
    )
    p.add_argument(
        "--proposal",
        choices=("ll", "close"),
        default="ll",
        help="uncor: the HMD/VMD proposal distributions: ll (MIT LL's example, default) "
        "or close (more encounters near NMAC; the weights correct either)",
    )
    p.add_argument(
        "--bootstrap",
        type=int,
        default=2000,
        metavar="N",
        help="uncor: bootstrap replicates of the 95 %% intervals (default 2000)",
    )
    p.add_argument("--n", type=int, default=100, help="number of encounters (default 100)")
    p.add_argument("--seed", type=int, default=0, help="seed (default 0)")
    p.add_argument(
        "--duration", type=float, default=120.0, metavar="S", help="run length, s (default 120)"
    )
    p.add_argument(
        "--step", type=float, default=0.02, metavar="S", help="communication step, s (default 0.02)"
    )
    p.add_argument(
        "--margin",
        default="auto",
        help="guidance.margin for every encounter: auto (default) or a factor >= 1",
    )
    p.add_argument(
        "--lead",
        default="2,45",
        metavar="LOW,HIGH",
        help="detection lead before the straight-path entry, s, drawn uniformly "
        "(default 2,45; e.g. 200,200 to know every target from the start)",
    )
    p.add_argument(
        "--cpa",
        default="0.45,0.7",
        metavar="LOW,HIGH",
        help="time of the closest point of approach as a fraction of the run, drawn "
        "uniformly (default 0.45,0.7)",
    )
    p.add_argument(
        "--speed", default="60,150", metavar="LOW,HIGH", help="own speed, m/s (default 60,150)"
    )
    p.add_argument(
        "--semi-axis",
        default="150,600",
        metavar="LOW,HIGH",
        help="horizontal semi-axis of the targets, m (default 150,600)",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        dest="sets",
        metavar="KEY=VALUE",
        help="set a scenario key for every encounter (e.g. tau=1.0, datalink.latency_s=0.2)",
    )
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="KEY=V1,V2,...",
        help="run every encounter at each value (a grid, as in cosim sweep)",
    )
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        metavar="TABLE",
        help="table file, .csv or .parquet (default: logs/encounters-<kind>-<UTC>.csv)",
    )
    p.add_argument(
        "--json", type=pathlib.Path, default=None, metavar="PATH", help="write the metrics as JSON"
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


def _check_n_seed(args: argparse.Namespace) -> None:
    """--n and --seed in range, before anything is generated (--n 1e9 took minutes)."""
    from cosim.studies.encounters import MAX_ENCOUNTERS

    if not 1 <= args.n <= MAX_ENCOUNTERS:
        raise InputError(f"--n must be from 1 to {MAX_ENCOUNTERS:,}, got {args.n:,}")
    if not 0 <= args.seed < 2**63:
        raise InputError(f"--seed must be a whole number from 0 to 2**63 - 1, got {args.seed}")


def _grid_size(args: argparse.Namespace) -> int:
    """Cases per encounter the --vary grid makes."""
    from cosim.studies.keys import parse_assignment

    size = 1
    for text in args.vary:
        size *= len(parse_assignment(text, option="--vary")[1])
    return size


def _check_apart(axes, fixed: dict) -> None:
    """No key both varied twice over, or both set and varied."""
    from cosim.studies.keys import check_axes_apart

    check_axes_apart(axes)
    both = sorted({k for a in axes for k in a.keys} & set(fixed))
    if both:
        raise InputError(f"{', '.join(both)} is both set and varied; give it once")


def build(args: argparse.Namespace):
    """Encounters, fixed overrides and axes from the parsed arguments (checked)."""
    from cosim.scenario import parse_scenario
    from cosim.studies.encounters import (
        EncounterConfig,
        generate_many,
        parse_kinds,
    )
    from cosim.studies.keys import (
        MAX_CASES,
        check_key,
        expand_key,
        make_axis,
        parse_assignment,
    )

    if args.model == "uncor":
        return _build_uncor(args)
    kinds = parse_kinds(args.kind if args.kind is not None else "mixed")
    _check_n_seed(args)
    if not 0 < args.duration <= 1e9 or not 0 < args.step <= args.duration:
        raise InputError(
            f"--duration and --step must be > 0 and finite, the step no longer than the "
            f"duration (got {args.duration:g} and {args.step:g})"
        )
    axes_cases = _grid_size(args)
    if args.n * axes_cases > MAX_CASES:
        raise InputError(
            f"--n {args.n:,} x the --vary grid ({axes_cases:,}) = {args.n * axes_cases:,} "
            f"cases, more than the {MAX_CASES:,} one command may run"
        )
    cfg = EncounterConfig(
        duration_s=args.duration,
        step_s=args.step,
        speed_mps=_pair(args.speed, "--speed"),
        semi_axis_m=_pair(args.semi_axis, "--semi-axis"),
        lead_s=_pair(args.lead, "--lead"),
        cpa_fraction=_pair(args.cpa, "--cpa"),
        turn_rate_dps=None if args.turn_rate is None else _pair(args.turn_rate, "--turn-rate"),
        turn_start_s=_pair(args.turn_start, "--turn-start"),
    )
    encounters = generate_many(kinds, args.n, args.seed, cfg)
    base = encounters[0].scenario
    fixed: dict = {}
    margin = args.margin if args.margin == "auto" else _margin(args.margin)
    fixed["guidance.margin"] = margin
    given: set[str] = set()
    for text in args.sets:
        key, values = parse_assignment(text, option="--set")
        if len(values) != 1:
            raise InputError(f"--set {text!r}: give one value (use --vary for several)")
        if key in given:
            raise InputError(f"--set {key}: given twice; give each key once")
        given.add(key)
        for k in expand_key(key):
            check_key(k, base, origin="--set")
            fixed[k] = values[0]
    axes = []
    for text in args.vary:
        key, values = parse_assignment(text, option="--vary")
        if any(a.name == key for a in axes):  # the last one silently won
            raise InputError(f"--vary {key}: given twice; give each key once, with all its values")
        axes.append(make_axis(key, values, base, origin="--vary"))
    _check_apart(axes, fixed)
    # the first encounter must load with the fixed keys, or every case would be invalid
    parse_scenario(base, origin="encounter 0", overrides=fixed)
    return kinds, encounters, fixed, axes


def _uncor_config(args: argparse.Namespace):
    from cosim.studies.uncor import PROPOSALS, UncorConfig

    if args.kind is not None or args.turn_rate is not None:
        raise InputError(
            "--kind and --turn-rate are for --model uniform; the uncor model draws its own "
            "intruders and their manoeuvres"
        )
    return UncorConfig(
        duration_s=args.duration,
        step_s=args.step,
        speed_mps=_pair(args.speed, "--speed"),
        semi_axis_m=_pair(args.semi_axis, "--semi-axis"),
        cpa_fraction=_pair(args.cpa, "--cpa"),
        manoeuvres=args.intruder_manoeuvres == "model",
        max_breakpoints=_manoeuvre_slots(),
        hmd_edges_ft=PROPOSALS[args.proposal][0],
        hmd_weights=PROPOSALS[args.proposal][1],
        vmd_edges_ft=PROPOSALS[args.proposal][2],
        vmd_weights=PROPOSALS[args.proposal][3],
    )


def _manoeuvre_slots() -> int:
    """Manoeuvre breakpoints one target may have (the plant's slots)."""
    from plant.constants import MAX_MANOEUVRES

    return MAX_MANOEUVRES


def _build_uncor(args: argparse.Namespace):
    """Encounters, fixed overrides and axes for ``--model uncor``: every encounter twice,
    equipped (the scenario's guidance mode) and unequipped (``guidance.mode: off``)."""
    from cosim.scenario import parse_scenario
    from cosim.studies.keys import (
        MAX_CASES,
        Axis,
        check_key,
        expand_key,
        make_axis,
        parse_assignment,
    )
    from cosim.studies.uncor import generate_uncor_many

    cfg = _uncor_config(args)
    _check_n_seed(args)
    if not 0 < args.duration <= 1e5 or not 0 < args.step <= args.duration:
        raise InputError(
            f"--duration and --step must be > 0, the step no longer than the duration "
            f"(got {args.duration:g} and {args.step:g})"
        )
    if not 1 <= args.bootstrap <= 100_000:
        raise InputError(f"--bootstrap must be from 1 to 100,000, got {args.bootstrap:,}")
    axes_cases = 2 * _grid_size(args)
    if args.n * axes_cases > MAX_CASES:
        raise InputError(
            f"--n {args.n:,} x 2 (equipped, unequipped) x the --vary grid = "
            f"{args.n * axes_cases:,} cases, more than the {MAX_CASES:,} one command may run"
        )
    encounters = generate_uncor_many(args.n, args.seed, cfg)
    base = encounters[0].scenario
    margin = args.margin if args.margin == "auto" else _margin(args.margin)
    fixed: dict = {"guidance.margin": margin}
    for text in args.sets:
        key, values = parse_assignment(text, option="--set")
        if len(values) != 1:
            raise InputError(f"--set {text!r}: give one value (use --vary for several)")
        for k in expand_key(key):
            if k in fixed and k != "guidance.margin":
                raise InputError(f"--set {key}: given twice; give each key once")
            check_key(k, base, origin="--set")
            fixed[k] = "off" if k == "guidance.mode" and values[0] is False else values[0]
    mode = fixed.pop("guidance.mode", "exact")
    if mode == "off":
        raise InputError(
            "--model uncor flies each encounter with and without guidance; "
            "--set guidance.mode to exact or paper, not off"
        )
    axes = []
    for text in args.vary:
        key, values = parse_assignment(text, option="--vary")
        if "guidance.mode" in expand_key(key):
            raise InputError("--model uncor varies guidance.mode itself (equipped, off)")
        if any(a.name == key for a in axes):
            raise InputError(f"--vary {key}: given twice; give each key once, with all its values")
        axes.append(make_axis(key, values, base, origin="--vary"))
    axes.append(Axis(name="guidance.mode", keys=("guidance.mode",), values=(mode, "off")))
    _check_apart(axes, fixed)
    parse_scenario(base, origin="encounter 0", overrides=fixed)
    return ("uncor",), encounters, fixed, axes


def _run(args: argparse.Namespace, encounters, out, fixed, axes, **extra):
    """The encounters run through the sweep machinery with the command line's cluster,
    batch, log, resume and progress options (``extra``: e.g. the metrics hook)."""
    from cosim.studies.encounters import run_encounters

    return run_encounters(
        encounters,
        out,
        fixed=fixed,
        axes=axes,
        scheduler=args.scheduler,
        n_workers=args.workers,
        batch=args.batch,
        mcap_dir=args.mcap,
        resume=args.resume,
        progress=not args.no_progress,
        worker_timeout_s=worker_timeout(args),
        **extra,
    )


def _margin(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not 1.0 <= value <= 10.0:
        raise InputError(f"--margin {text!r}: give auto or a factor in [1, 10]")
    return value


def main(args: argparse.Namespace) -> int:
    from cosim.studies.encounters import format_summary, summarize
    from cosim.studies.plots import plot_encounters
    from cosim.studies.table import default_table_path, existing_table, read_table, table_exists

    check_cluster_options(args)
    if args.out is not None and not args.resume and existing_table(args.out) is not None:
        raise table_exists(args.out)  # before the encounters are drawn (minutes for 100,000)
    kinds, encounters, fixed, axes = build(args)
    if args.model == "uncor":
        return _main_uncor(args, encounters, fixed, axes)
    name = "-".join(kinds) if len(kinds) < 5 else "mixed"
    n_cases = len(encounters) * math.prod(len(a.values) for a in axes)
    out = args.out or default_table_path(name, prefix="encounters", n_cases=n_cases)
    check_table_path(out)
    check_output_file(args.json, "--json")
    if not args.no_plots:
        check_output_dir(args.plots or out.with_suffix(""), "--plots")
    check_output_dir(args.mcap, "--mcap")
    print(
        f"encounters: {len(encounters)}"
        + "".join(f" x {len(a.values)} ({a.name})" for a in axes)
        + f" = {n_cases} cases, seed {args.seed}, kinds {', '.join(kinds)}",
        file=sys.stderr,
    )
    run = _run(args, encounters, out, fixed, axes)
    rows = read_table(run.table)
    groups = [a.name for a in axes]
    overall = summarize(rows, groups)
    by_kind = summarize(rows, ["kind", *groups]) if len(kinds) > 1 else []
    print(format_summary(overall, groups))
    if by_kind:
        print()
        print(format_summary(by_kind, ["kind", *groups]))
    print_run(run)
    print(f"table: {run.table}")
    bad = [r for r in rows if r["status"] in ("invalid", "failed")]
    for r in bad[:10]:
        print(f"case {r['case']} {r['status']}: {r['error']}", file=sys.stderr)
    if rows and all(r["status"] == "invalid" for r in rows):  # every case refused
        raise InputError(
            f"encounters: none of the {len(rows):,} cases is valid (the loader refused each "
            f"one; case {rows[0]['case']}: {rows[0]['error']})"
        )
    if args.json is not None:
        doc = {
            "seed": args.seed,
            "kinds": list(kinds),
            "n": len(encounters),
            "table": str(run.table),
            "interrupted": run.interrupted,
            "stopped": run.stopped,  # why the cluster could not finish (None: it did)
            "overall": overall,
            "by_kind": by_kind,
        }
        write_output_file(args.json, json.dumps(doc, indent=2, default=str) + "\n", "--json")
    if not args.no_plots and rows:
        plots = args.plots or run.table.with_suffix("")
        for path in plot_encounters(rows, axes, plots, out.stem):
            print(f"plot: {path}")
    return run_exit_code(run, rows)


def _main_uncor(args: argparse.Namespace, encounters, fixed, axes) -> int:
    from cosim.studies.metrics import format_study, study_metrics
    from cosim.studies.plots import plot_study
    from cosim.studies.table import default_table_path, read_table

    n_cases = len(encounters) * math.prod(len(a.values) for a in axes)
    out = args.out or default_table_path("uncor", prefix="encounters", n_cases=n_cases)
    check_table_path(out)
    check_output_file(args.json, "--json")
    if not args.no_plots:
        check_output_dir(args.plots or out.with_suffix(""), "--plots")
    check_output_dir(args.mcap, "--mcap")
    print(
        f"encounters: {len(encounters)} from the uncorrelated model x 2 (guidance "
        f"{axes[-1].values[0]}, off)"
        + "".join(f" x {len(a.values)} ({a.name})" for a in axes[:-1])
        + f" = {n_cases} cases, seed {args.seed}",
        file=sys.stderr,
    )
    run = _run(args, encounters, out, fixed, axes)  # the metrics and the verdicts
    rows = read_table(run.table)
    groups = [a.name for a in axes[:-1]]
    results = []
    by: dict[tuple, list] = {}
    for r in rows:
        by.setdefault(tuple(str(r.get(g)) for g in groups), []).append(r)
    for key, rs in sorted(by.items()):
        m = study_metrics(rs, n_boot=args.bootstrap, seed=args.seed)
        if groups:
            print(", ".join(f"{g} = {v}" for g, v in zip(groups, key, strict=True)))
        print(format_study(m))
        results.append((dict(zip(groups, key, strict=True)), m))
    print_run(run)
    print(f"table: {run.table}")
    bad = [r for r in rows if r["status"] in ("invalid", "failed")]
    for r in bad[:10]:
        print(f"case {r['case']} {r['status']}: {r['error']}", file=sys.stderr)
    if rows and all(r["status"] == "invalid" for r in rows):
        raise InputError(
            f"encounters: none of the {len(rows):,} cases is valid (case {rows[0]['case']}: "
            f"{rows[0]['error']})"
        )
    if args.json is not None:
        doc = {
            "model": "uncor",
            "seed": args.seed,
            "n": len(encounters),
            "table": str(run.table),
            "interrupted": run.interrupted,
            "stopped": run.stopped,  # why the cluster could not finish (None: it did)
        }
        if not groups:
            doc.update(results[0][1].as_json())
        doc["groups"] = [{**g, **m.as_json()} for g, m in results]
        write_output_file(args.json, json.dumps(doc, indent=2, default=str) + "\n", "--json")
    if not args.no_plots and rows and not groups:
        plots = args.plots or run.table.with_suffix("")
        for path in plot_study(rows, results[0][1], plots, out.stem):
            print(f"plot: {path}")
    return run_exit_code(run, rows)
