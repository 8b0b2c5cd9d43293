"""A study worker's per-case plant cost: a fresh instance against the kept one, reset.

    python benchmarks/worker_setup.py [--repeats 40]

Before, a worker unpacked, loaded and instantiated the built-in plant FMU for every case
and freed it at the end; now it keeps the instance (``SlavePlant.keep_instance``) and
``setup`` resets it. Prints the median of ``--repeats`` of each, the two taking turns in
this process on one generated encounter, and their ratio. A benchmark, not a test.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=40)
    args = p.parse_args()

    from cosim.scenario import parse_scenario
    from cosim.slaves.factory import fmu_plant
    from cosim.studies.encounters import EncounterConfig, generate
    from plant.build import build_fmu

    path = pathlib.Path(build_fmu(fmi_version=2))
    scn = parse_scenario(generate("head-on", 0, 1, EncounterConfig()).scenario)
    fresh = fmu_plant(path, scn)  # freed at every terminate: instantiated at every setup
    kept = fmu_plant(path, scn)
    kept.keep_instance = True
    kept.setup(scn)
    kept.terminate()
    before, now = [], []
    for _ in range(args.repeats):
        t0 = time.perf_counter()
        fresh.setup(scn)
        fresh.terminate()
        t1 = time.perf_counter()
        kept.setup(scn)
        kept.terminate()
        t2 = time.perf_counter()
        before.append(t1 - t0)
        now.append(t2 - t1)
    kept.close()
    b, n = statistics.median(before), statistics.median(now)
    print(f"plant per case: unpack + load + instantiate + set up + free {1e3 * b:.2f} ms; "
          f"reset + set up {1e3 * n:.3f} ms; ratio {b / n:.0f}")  # fmt: skip
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
