"""Sweep throughput: Monte Carlo encounters per second on 1 and on 2 Dask workers.

    python benchmarks/sweep.py [--n 1000] [--duration 120] [--step 0.02] [--repeats 1]

Runs ``--n`` seeded encounters of mixed kinds (``margin: auto``, no MCAP) through the
sweep machinery on a fresh ``LocalCluster`` of 1 and then of 2 single-threaded worker
processes, and prints for each the wall time (cluster start-up excluded: it is started
and warmed before the clock starts), the throughput in encounters per second, and the
scaling efficiency ``throughput(2) / (2 * throughput(1))``. With ``--repeats R`` each is
run R times and the median is quoted. Also printed: the median and mean wall time of
one encounter on its worker (the simulation itself) and how busy the workers were (the
rest is Dask and the client). The goal in issue 7: 1,000 encounters of 120 s at 20 ms
in under 60 s on 2 cores. This is a benchmark, not a test: on a shared machine the
numbers move. First it prints the per-step ratio of one encounter against bare
``fmpy.simulate_fmu`` on the same scenario (``--ratio-sample`` encounters, in this
process, the two taking turns): the issue-17 goal is 2x.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def _warm(client) -> None:
    """Import the run path on every worker before the clock starts."""

    def warm():
        import cosim.studies.encounters
        import cosim.studies.runner  # noqa: F401

        return os.getpid()

    client.run(warm)


def run_once(encounters, n_workers: int, batch: int | None) -> tuple[float, list[float]]:
    """Wall time of one run of ``encounters`` on a fresh cluster, and per-case times."""
    from distributed import Client, LocalCluster

    from cosim.studies.encounters import run_encounters
    from cosim.studies.table import read_table

    with (
        LocalCluster(
            n_workers=n_workers,
            threads_per_worker=1,
            processes=True,
            dashboard_address="127.0.0.1:0",
        ) as cluster,
        Client(cluster) as client,
        tempfile.TemporaryDirectory() as tmp,
    ):
        _warm(client)
        out = Path(tmp) / "bench.csv"
        t0 = time.perf_counter()
        run = run_encounters(
            encounters, out, scheduler=cluster.scheduler_address, batch=batch, progress=False
        )
        wall = time.perf_counter() - t0
        rows = read_table(out)
    bad = [r for r in rows if r["status"] != "ok"]
    if bad or run.interrupted:
        raise SystemExit(f"benchmark run not clean: {len(bad)} rows not ok, {bad[:1]}")
    return wall, [float(r["wall_time_s"]) for r in rows]


def per_step_ratio(encounters, sample: int) -> tuple[float, float, float]:
    """``(median ratio, mean ratio, case us/step, simulate_fmu us/step)``: one encounter
    as its worker runs it
    (:func:`cosim.studies.runner.run_case`, the assessment hook, no MCAP) against bare
    ``fmpy.simulate_fmu`` of the same scenario (its FMU, steps and targets), here in
    this process, for the first ``sample`` encounters, the two taking turns; the ratio
    is the median over encounters of case time / simulate_fmu time."""
    from run import simulate_fmu_case

    from cosim.scenario import parse_scenario
    from cosim.studies.encounters import AssessHook, encounter_cases
    from cosim.studies.runner import WorkerOptions, run_case
    from plant.build import build_fmu

    options = WorkerOptions(fmu_paths={2: str(build_fmu(2))}, hook=AssessHook())
    fmu = Path(options.fmu_paths[2])
    ratios, case_us, sim_us = [], [], []
    for case in encounter_cases(list(encounters[:sample])):
        scn = parse_scenario(case.scenario, origin="bench", overrides=dict(case.overrides))
        run_case(case, options)  # warm: the plant of this target count is loaded once
        t0 = time.perf_counter()
        row = run_case(case, options)
        t1 = time.perf_counter()
        simulate_fmu_case(fmu, scn)
        t2 = time.perf_counter()
        if row["status"] != "ok":
            raise SystemExit(f"benchmark case not clean: {row}")
        ratios.append((t1 - t0) / (t2 - t1))
        case_us.append((t1 - t0) / scn.n_steps * 1e6)
        sim_us.append((t2 - t1) / scn.n_steps * 1e6)
    return (
        statistics.median(ratios),
        statistics.fmean(ratios),
        statistics.median(case_us),
        statistics.median(sim_us),
    )


def main(argv: list[str] | None = None) -> int:
    from cosim.studies.encounters import KINDS, EncounterConfig, generate_many

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--duration", type=float, default=120.0)
    ap.add_argument("--step", type=float, default=0.02)
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--batch", type=int, default=None, help="cases per task (default: auto)")
    ap.add_argument("--workers", default="1,2", help="worker counts to compare (default 1,2)")
    ap.add_argument(
        "--ratio-sample",
        type=int,
        default=40,
        help="encounters timed against simulate_fmu for the per-step ratio (default 40)",
    )
    args = ap.parse_args(argv)

    cfg = EncounterConfig(duration_s=args.duration, step_s=args.step)
    encounters = generate_many(KINDS, args.n, args.seed, cfg)
    print(
        f"{args.n} mixed encounters of {args.duration:g} s at {args.step * 1e3:g} ms "
        f"({round(args.duration / args.step)} steps each), margin auto, no MCAP; "
        f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f} at start"
    )
    ratio, mean_ratio, case_us, sim_us = per_step_ratio(encounters, args.ratio_sample)
    print(
        f"per step, one encounter in one process (median of {args.ratio_sample}): "
        f"{case_us:.1f} us against simulate_fmu's {sim_us:.1f} us on the same scenario: "
        f"{ratio:.2f}x, mean ratio {mean_ratio:.2f}x (goal 2x)",
        flush=True,
    )
    results: dict[int, tuple[float, float]] = {}
    for n_workers in [int(x) for x in args.workers.split(",")]:
        walls, per_case = [], []
        for r in range(args.repeats):
            wall, cases = run_once(encounters, n_workers, args.batch)
            walls.append(wall)
            per_case.extend(cases)
            print(
                f"  {n_workers} worker(s), run {r + 1}/{args.repeats}: {wall:7.1f} s, "
                f"{args.n / wall:6.1f} encounters/s (load {os.getloadavg()[0]:.1f})",
                flush=True,
            )
        med = statistics.median(walls)
        results[n_workers] = (med, args.n / med)
        busy = sum(per_case) / (sum(walls) * n_workers)
        print(
            f"{n_workers} worker(s): median {med:.1f} s, {args.n / med:.1f} encounters/s; "
            f"one encounter on its worker: median {statistics.median(per_case) * 1e3:.0f} ms, "
            f"mean {statistics.fmean(per_case) * 1e3:.0f} ms; workers busy {100 * busy:.0f} % "
            "of the wall time"
        )
    if 1 in results and 2 in results:
        eff = results[2][1] / (2 * results[1][1])
        print(f"scaling efficiency 1 -> 2 workers: {100 * eff:.0f} %")
        print(
            f"goal: {args.n} encounters in under 60 s on 2 cores: "
            f"{'met' if results[2][0] < 60 else 'not met'} ({results[2][0]:.1f} s)"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
