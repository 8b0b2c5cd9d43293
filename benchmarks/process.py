"""The pairwise run as a user starts it: `cosim run` in a fresh process, against bare
``fmpy.simulate_fmu`` in a fresh process, each minus a one-step run of the same command.

    python benchmarks/process.py [--repeat 7]

``cosim run scenarios/pairwise.yaml`` (every topic logged, the watchdog thread on, as
the command line runs it) and a script calling ``fmpy.simulate_fmu`` on the same
built-in FMU for the same 15,000 steps of 10 ms, recording the same 16 outputs; each
also with 0.01 s of simulated time (one step), so that the difference is what the
steps cost without the interpreter's start-up and imports. The four take turns,
``--repeat`` rounds; medians. This is how issue 17 first measured the run (5.0-7.6x).
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]

SIMULATE = """
import sys
import fmpy
from cosim.scenario import load_scenario
from cosim.slaves.base import OWN_ROLES, builtin_parameters, target_output_names
from plant.build import build_fmu
scn = load_scenario(sys.argv[1])
out = list(OWN_ROLES) + list(target_output_names(1))
fmpy.simulate_fmu(str(build_fmu(2)), stop_time=float(sys.argv[2]), step_size=scn.step_s,
                  output_interval=scn.step_s, start_values=builtin_parameters(scn), output=out)
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    scenario = ROOT / "scenarios" / "pairwise.yaml"
    with tempfile.TemporaryDirectory() as tmp:
        one = pathlib.Path(tmp) / "one-step.yaml"
        text = scenario.read_text()
        assert "duration_s: 150" in text
        one.write_text(text.replace("duration_s: 150", "duration_s: 0.01"))
        script = pathlib.Path(tmp) / "simulate.py"
        script.write_text(SIMULATE)
        cosim = [sys.executable, "-m", "cosim.cli", "run", "--log-dir", tmp, "--no-progress"]
        cases = {
            "cosim run": [*cosim, str(scenario)],
            "cosim run, one step": [*cosim, str(one)],
            "simulate_fmu": [sys.executable, str(script), str(scenario), "150"],
            "simulate_fmu, one step": [sys.executable, str(script), str(scenario), "0.01"],
        }
        times: dict[str, list[float]] = {name: [] for name in cases}
        for _ in range(args.repeat):
            for name, cmd in cases.items():
                start = time.perf_counter()
                subprocess.run(cmd, check=True, capture_output=True, cwd=ROOT)
                times[name].append(time.perf_counter() - start)
    med = {name: statistics.median(t) for name, t in times.items()}
    for name, t in med.items():
        print(f"{name:<24} {t:7.3f} s")
    run = med["cosim run"] - med["cosim run, one step"]
    sim = med["simulate_fmu"] - med["simulate_fmu, one step"]
    print(
        f"the steps alone: cosim run {run:.3f} s, simulate_fmu {sim:.3f} s: {run / sim:.2f}x "
        f"(medians of {args.repeat})"
    )


if __name__ == "__main__":
    main()
