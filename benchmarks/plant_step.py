"""Microseconds per communication step of the UAVPlant FMU under fmpy.

Measures, on the same FMI 2 FMU and the same constant inputs:

- the ``FMU2Slave`` loop a master runs: set the two commands, ``doStep``, get the ten
  own-UAV outputs;
- ``fmpy.simulate_fmu`` over the same number of steps, recording the same ten outputs
  (its time includes instantiation and initialization, a few ms per run);
- for reference, the same loop on the FMI 3 build, and ``doStep`` alone.

Each figure is the median of several runs; ratios are against the FMU2Slave loop
measured in the same process. Run: ``python benchmarks/plant_step.py [--steps N]``.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time

import fmpy
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

from plant.build import build_fmu

OUTPUTS = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")
COMMANDS = (0.3, -0.05)  # phi_com, theta_com [rad]


def _slave(unzipdir: str, md, version: int):
    cls = FMU2Slave if version == 2 else FMU3Slave
    guid = md.guid if version == 2 else md.instantiationToken
    fmu = cls(guid=guid, unzipDirectory=unzipdir, modelIdentifier="UAVPlant")
    fmu.instantiate()
    if version == 2:
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
    else:
        fmu.enterInitializationMode(startTime=0.0)
    fmu.exitInitializationMode()
    return fmu


def loop(unzipdir: str, md, version: int, steps: int, h: float, set_get: bool = True) -> float:
    """Return microseconds per step of a set/doStep/get loop (or doStep alone)."""
    vr = {v.name: v.valueReference for v in md.modelVariables}
    inputs = [vr["phi_com"], vr["theta_com"]]
    outputs = [vr[n] for n in OUTPUTS]
    fmu = _slave(unzipdir, md, version)
    set_, get = (fmu.setReal, fmu.getReal) if version == 2 else (fmu.setFloat64, fmu.getFloat64)
    set_(inputs, list(COMMANDS))
    do_step = fmu.doStep
    start = time.perf_counter()
    if set_get:
        for k in range(steps):
            set_(inputs, list(COMMANDS))
            do_step(k * h, h)
            get(outputs)
    else:
        for k in range(steps):
            do_step(k * h, h)
    elapsed = time.perf_counter() - start
    fmu.terminate()
    fmu.freeInstance()
    return elapsed / steps * 1e6


def simulate(unzipdir: str, steps: int, h: float) -> float:
    """Return microseconds per step of fmpy.simulate_fmu, instantiation included."""
    start = time.perf_counter()
    result = fmpy.simulate_fmu(
        unzipdir,
        stop_time=steps * h,
        step_size=h,
        output_interval=h,
        start_values={"phi_com": COMMANDS[0], "theta_com": COMMANDS[1]},
        output=list(OUTPUTS),
    )
    elapsed = time.perf_counter() - start
    assert len(result) == steps + 1, len(result)
    return elapsed / steps * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000, help="steps per run")
    parser.add_argument("--runs", type=int, default=7, help="runs per figure (median)")
    parser.add_argument("--step-size", type=float, default=0.01, help="h [s]")
    args = parser.parse_args()
    n, h = args.steps, args.step_size

    with tempfile.TemporaryDirectory() as tmp:
        dirs = {}
        for version in (2, 3):
            unzipdir = fmpy.extract(str(build_fmu(version)), f"{tmp}/fmi{version}")
            dirs[version] = (unzipdir, fmpy.read_model_description(unzipdir))
        cases = {
            "FMU2Slave set/doStep/get": lambda: loop(*dirs[2], 2, n, h),
            "fmpy.simulate_fmu": lambda: simulate(dirs[2][0], n, h),
            "FMU3Slave set/doStep/get": lambda: loop(*dirs[3], 3, n, h),
            "FMU2Slave doStep only": lambda: loop(*dirs[2], 2, n, h, set_get=False),
        }
        for case in cases.values():  # warm up: load libraries, fill caches
            case()
        medians = {}
        for name, case in cases.items():
            samples = [case() for _ in range(args.runs)]
            medians[name] = statistics.median(samples)

    base = medians["FMU2Slave set/doStep/get"]
    print(f"UAVPlant, h = {h} s (max_substep 0.01 s), {n} steps x {args.runs} runs, medians:")
    for name, us in medians.items():
        print(f"  {name:<26} {us:7.2f} us/step   {us / base:5.2f} x FMU2Slave loop")


if __name__ == "__main__":
    main()
