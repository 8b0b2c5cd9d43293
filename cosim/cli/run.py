"""``cosim run SCENARIO``: fly a scenario, log it to MCAP, print the summary."""

from __future__ import annotations

import argparse
import pathlib
import sys

from cosim.cli.common import check_output_file, write_output_file
from cosim.errors import InputError

__all__ = [
    "main",
    "register",
]


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "run",
        help="run a scenario and log it to MCAP",
        description="Run a scenario with guidance and tracker in the loop.",
        epilog=(
            "Exit codes: 0 the run completed; 1 it failed (the plant FMU returned an error, "
            "discard or fatal status, or non-finite outputs: the message gives the step and "
            "time, and the log, closed and readable, records the error); 2 bad input (the "
            "message names the file and the key or variable); 130 interrupted by SIGINT or "
            "SIGTERM (the run stops at a step boundary and its log is marked interrupted; a "
            "second SIGINT during a doStep that does not return ends it at once, the log "
            "finalised; SIGINT or SIGTERM before the run starts: 130 or 143). A doStep "
            "longer than --step-timeout (or simulation.step_timeout_s) is a fault (exit 1), "
            "even one that never returns; so are a full disk and FMU outputs beyond 1e12."
        ),
    )
    p.add_argument(
        "scenario", type=pathlib.Path, help="scenario YAML file, or a DAIDALUS .daa file"
    )
    p.add_argument(
        "--semi-axes",
        default=None,
        metavar="A,B,C",
        help="a .daa file's targets' region semi-axes, m (default: the DO-365 Phase I well "
        "clear's 0.66 nmi, 0.66 nmi, 450 ft)",
    )
    p.add_argument(
        "--log-dir",
        type=pathlib.Path,
        default=None,
        help="where the .mcap goes (default: the scenario's log.dir, 'logs')",
    )
    p.add_argument("--no-log", action="store_true", help="do not write an MCAP log")
    p.add_argument(
        "--json",
        type=pathlib.Path,
        default=None,
        metavar="PATH",
        help="also write the summary as JSON to PATH",
    )
    p.add_argument(
        "--realtime",
        type=float,
        nargs="?",
        const=1.0,
        default=None,
        metavar="FACTOR",
        help="pace the run at FACTOR x real time (default 1)",
    )
    p.add_argument(
        "--live",
        type=_port,
        nargs="?",
        const=LIVE_PORT,
        default=None,
        metavar="PORT",
        help=f"also serve the run live to Foxglove over its WebSocket protocol on PORT "
        f"(default {LIVE_PORT}; 0: any free port), with the log's topics; paced at real "
        "time unless --realtime says otherwise; the MCAP log is still written",
    )
    p.add_argument(
        "--live-host",
        default="127.0.0.1",
        metavar="HOST",
        help="address the live server binds (default 127.0.0.1, this machine only)",
    )
    p.add_argument(
        "--step-timeout",
        type=float,
        default=None,
        metavar="S",
        help="longest an FMU's doStep may take, s (default: the scenario's "
        "simulation.step_timeout_s; none); a stalled doStep ends the run as a fault",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.set_defaults(func=main)


LIVE_PORT = 8765


def _port(text: str) -> int:
    """argparse type of --live: a TCP port (a usage error, exit 2, otherwise)."""
    try:
        port = int(text)
    except ValueError:
        port = -1
    if not 0 <= port <= 65535:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a TCP port; give 0-65535 (0: any free port)"
        )
    return port


def _announce(url: str) -> None:
    print(
        f"cosim: live on {url} (Foxglove: Open connection, Foxglove WebSocket)",
        file=sys.stderr,
        flush=True,
    )


def _daa_scenario(path: pathlib.Path, semi_axes: str | None):
    """The scenario that flies a .daa file (cosim.daafile.scenario_data)."""
    from cosim.daafile import read_daa, scenario_data
    from cosim.scenario import parse_scenario

    axes = None
    if semi_axes is not None:
        try:
            axes = [float(x) for x in semi_axes.split(",")]
        except ValueError:
            axes = []
        if len(axes) != 3 or not all(0 < x < float("inf") for x in axes):
            raise InputError(
                f"--semi-axes {semi_axes!r}: give three lengths > 0 in metres, e.g. 1222,1222,137"
            )
    daa = read_daa(path)
    return parse_scenario(scenario_data(daa, semi_axes_m=axes), origin=str(path), path=path)


def main(args: argparse.Namespace) -> int:
    from cosim.run import run_scenario
    from cosim.summary import format_table

    check_output_file(args.json, "--json")
    if args.realtime is not None and not 0 < args.realtime < float("inf"):
        raise InputError(f"--realtime: factor must be > 0 and finite, got {args.realtime}")
    realtime = args.realtime
    if args.live is not None and realtime is None:
        realtime = 1.0  # a live run goes at the pace of the wall clock
    if args.step_timeout is not None and not 0.001 <= args.step_timeout <= 1e9:
        raise InputError(
            f"--step-timeout: seconds must be from 0.001 (> 0) to 1e9, got {args.step_timeout}"
        )
    scenario = args.scenario
    if scenario.suffix.lower() == ".daa":
        scenario = _daa_scenario(scenario, args.semi_axes)
    elif args.semi_axes is not None:
        raise InputError(
            f"--semi-axes applies to a .daa file; {args.scenario} gives its targets' "
            "semi_axes_m itself"
        )
    result = run_scenario(
        scenario,
        log_dir=args.log_dir,
        log=False if args.no_log else None,
        progress=not args.no_progress and sys.stderr.isatty(),
        realtime=realtime,
        live_port=args.live,
        live_host=args.live_host,
        announce=_announce,
        step_timeout_s=args.step_timeout,
        hard_stop=True,
    )
    print(format_table(result))
    if args.json is not None:
        write_output_file(args.json, result.to_json() + "\n", "--json")
    if result.status == "interrupted":
        where = f"; the log {result.log} is closed and marked interrupted" if result.log else ""
        print(
            f"cosim: interrupted after {result.steps} steps ({result.sim_time_s:g} s "
            f"simulated){where}",
            file=sys.stderr,
        )
        return 130
    return 0 if result.status == "complete" else 1
