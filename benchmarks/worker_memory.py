"""A study worker's memory: resident set size after encounter 1,000 and after 10,000.

    python benchmarks/worker_memory.py [--n 10000] [--at 1000] [--duration 20] [--step 0.05]

Runs ``--n`` seeded encounters of mixed kinds one after the other in this process, as a
Dask worker runs its tasks (:func:`cosim.studies.runner.run_batch` in batches of 50,
the assessment hook, the kept plant instances; no Dask, so that nothing but the case
path is measured), and prints the resident set size (``/proc/self/statm``) after
encounter ``--at`` and after the last, and the growth between them. The goal in issue
28: less than 10 % from encounter 1,000 to 10,000. Short encounters (30 s of flight at
50 ms steps) keep the run to minutes; memory per case does not depend on the length
(the summary keeps a few numbers per target, the trace is not kept without a log).
This is a benchmark, not a test.
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def rss_mib() -> float:
    """Resident set size of this process, MiB."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--n", type=int, default=10_000)
    p.add_argument("--at", type=int, default=1_000)
    p.add_argument("--duration", type=float, default=30.0)
    p.add_argument("--step", type=float, default=0.05)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--every", type=int, default=1000, help="also print the RSS every N")
    args = p.parse_args()

    from cosim.errors import InputError
    from cosim.studies.encounters import (
        KINDS,
        AssessHook,
        EncounterConfig,
        encounter_cases,
        generate,
    )
    from cosim.studies.runner import WorkerOptions, prebuild_plants, run_batch

    cfg = EncounterConfig(duration_s=args.duration, step_s=args.step)
    first = encounter_cases([generate(KINDS[0], 0, args.seed, cfg)])
    options = WorkerOptions(fmu_paths=prebuild_plants(first), hook=AssessHook())
    marks = {}
    bad = skipped = 0
    t0 = time.perf_counter()
    batch = 50
    for start in range(0, args.n, batch):
        stop = min(args.n, start + batch)
        kinds = [KINDS[i % len(KINDS)] for i in range(start, stop)]
        encounters = []
        for i, k in enumerate(kinds, start):
            try:
                encounters.append(generate(k, i, args.seed, cfg))
            except InputError:  # a geometry that does not fit so short a run: skipped
                skipped += 1
        cases = encounter_cases(encounters)
        rows = run_batch(cases, options)
        bad += sum(r["status"] != "ok" for r in rows)
        del encounters, cases, rows
        every = [m for m in range(args.every, stop + 1, args.every) if m > start]
        for mark in sorted({args.at, args.n, *every}):
            if start < mark <= stop and mark not in marks:
                gc.collect()
                marks[mark] = (rss_mib(), time.perf_counter() - t0)
                print(f"after encounter {mark:>6,}: RSS {marks[mark][0]:.1f} MiB "
                      f"({marks[mark][1]:.0f} s)", flush=True)  # fmt: skip
    (a, _), (b, wall) = marks[args.at], marks[args.n]
    print(f"growth from encounter {args.at:,} to {args.n:,}: {100 * (b - a) / a:+.2f} % "
          f"({b - a:+.1f} MiB); {args.n / wall:.1f} encounters/s in one process; "
          f"{bad} not ok, {skipped} not generated")  # fmt: skip
    return 0 if bad == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
