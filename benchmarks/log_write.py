"""Per-step cost of writing the MCAP log alone, replayed from a recorded run.

The scenario is run once with a recorder in place of nothing: every `Trace` the master
hands over is copied. Those traces are then written again and again by a fresh
:class:`cosim.log.writer.McapObserver` (into a temporary folder), without the plant,
guidance or the master, so the figure is the log's own cost (topics, encoding, the SDK,
compression and flushes), in microseconds per step: the median of ``--repeat`` writes,
in wall time and in CPU time (the process's, every thread; steadier on a shared machine).

    python benchmarks/log_write.py [SCENARIO ...] [--repeat 7] [--profile]

``--profile`` prints cProfile's top functions of one more write.
"""

from __future__ import annotations

import argparse
import copy
import cProfile
import pathlib
import pstats
import statistics
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.log.writer import McapObserver  # noqa: E402
from cosim.observers import Trace  # noqa: E402
from cosim.run import run_scenario  # noqa: E402


class Recorder:
    """A batch observer keeping a copy of every trace (and the run context)."""

    def simulation_initialized(self, ctx) -> None:
        self.ctx = ctx
        self.traces: list[Trace] = []

    def steps_complete(self, trace: Trace) -> None:
        self.traces.append(copy.deepcopy(trace))

    def simulation_finished(self, status: str, error: str | None) -> None:
        self.status = status


def record(scenario: pathlib.Path) -> Recorder:
    rec = Recorder()  # a batch observer: the master hands it its traces
    run_scenario(scenario, log=False, observers=[rec])
    return rec


def write(rec: Recorder, folder: pathlib.Path, name: str) -> tuple[float, float]:
    """Seconds (wall, CPU) to write the recorded run's log once."""
    obs = McapObserver(folder / f"{name}.mcap")
    start, cpu = time.perf_counter(), time.process_time()
    obs.simulation_initialized(rec.ctx)
    for trace in rec.traces:
        obs.steps_complete(trace)
    obs.simulation_finished(rec.status, None)
    return time.perf_counter() - start, time.process_time() - cpu


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", nargs="*", default=["scenarios/pairwise.yaml"])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--profile", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        for scn in args.scenarios:
            rec = record(ROOT / scn)
            steps = sum(tr.n for tr in rec.traces)
            stem = pathlib.Path(scn).stem
            runs = [write(rec, folder, f"{stem}-{i}") for i in range(args.repeat)]
            wall, cpu = zip(*runs, strict=True)
            us = 1e6 / steps
            print(
                f"{scn}: {steps} steps, log written in {statistics.median(wall) * us:.2f} us/step "
                f"wall (min {min(wall) * us:.2f}), {statistics.median(cpu) * us:.2f} us/step CPU "
                f"(min {min(cpu) * us:.2f}); median of {args.repeat}"
            )
            if args.profile:
                pr = cProfile.Profile()
                pr.enable()
                write(rec, folder, f"{pathlib.Path(scn).stem}-profiled")
                pr.disable()
                pstats.Stats(pr).sort_stats("tottime").print_stats(25)


if __name__ == "__main__":
    main()
