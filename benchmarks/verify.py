"""What the plant-verified look-ahead (guidance.verify, cosim/verify.py) costs.

On the built-in plant FMU (FMI 2.0, and the same for 3.0), for the late head-on encounter
of the acceptance sweep (seed 77, encounter 0: 40 s at 20 ms, margin 1.0; its plan is
flown ahead three times at its first guidance update), medians over ``--repeat`` rounds
in which the cases take turns:

- ``simulate_fmu``: bare ``fmpy.simulate_fmu`` on the same FMU for the run's 2,000 steps
  (the built-in plant's parameters, the 16 outputs), per step;
- ``fly-ahead, stepping``: the fly-ahead's inner loop alone on the FMU (tracker copy,
  write, doStep, read, into plain floats) with the direction held, per step;
- ``fly-ahead, as flown``: every fly-ahead of a verified run (guidance re-planning at its
  rate, the clearance, the decisions at raised margins), per step flown ahead: the
  verifier's own counters (wall time / steps flown);
- ``fly-ahead, model``: the same run in model mode (the plant's equations in Python);
- ``save + restore``: one ``save_state`` and one ``restore_state`` of the FMU;
- the whole run with ``verify: off`` and with ``verify: plant``.

Run: ``python benchmarks/verify.py [--repeat 7] [--fmi 2]``.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.gains import study_gains  # noqa: E402
from cosim.master import Master  # noqa: E402
from cosim.run import run_observers  # noqa: E402
from cosim.scenario import parse_scenario  # noqa: E402
from cosim.slaves.base import OWN_ROLES, builtin_parameters, target_output_names  # noqa: E402
from cosim.slaves.factory import fmu_plant  # noqa: E402
from cosim.studies.encounters import EncounterConfig, generate  # noqa: E402
from guidance.tracker import Tracker  # noqa: E402
from plant.build import build_fmu  # noqa: E402

CFG = EncounterConfig(duration_s=40.0, lead_s=(0.5, 8.0), cpa_fraction=(0.55, 0.75))


def scenario(verify: str, fmi: int):
    enc = generate("head-on", 0, 77, CFG)
    over = {"guidance.margin": 1.0, "guidance.verify": verify, "plant.fmi_version": fmi}
    return parse_scenario(enc.scenario, overrides=over)


def simulate_fmu_us(fmu: pathlib.Path, scn) -> float:
    import fmpy

    outputs = list(OWN_ROLES) + list(target_output_names(1))
    start = time.perf_counter()
    fmpy.simulate_fmu(
        str(fmu),
        stop_time=scn.duration_s,
        step_size=scn.step_s,
        output_interval=scn.step_s,
        start_values=builtin_parameters(scn),
        output=outputs,
    )
    return (time.perf_counter() - start) / scn.n_steps * 1e6


def run_case(fmu: pathlib.Path, scn) -> tuple[float, object]:
    """Wall time of one run and its master (the verifier's counters)."""
    plant = fmu_plant(fmu, scn)
    _, obs = run_observers()
    master = Master(scn, plant, study_gains(scn), 1.0, obs)
    start = time.perf_counter()
    master.run()
    return time.perf_counter() - start, master


def stepping_us(fmu: pathlib.Path, scn, steps: int = 2000) -> float:
    """The fly-ahead's inner steps on the FMU (cosim.lookahead.flyahead.PlantEngine as a
    plant), direction held."""
    from cosim.lookahead.flyahead import PlantEngine

    plant = fmu_plant(fmu, scn)
    plant.setup(scn)
    try:
        own, _ = plant.read()
        x = own.tolist()
        engine = PlantEngine(plant, scn)
        engine.begin(x)
        engine.rewind()
        tracker = Tracker(study_gains(scn), scn.bank_limit_rad, scn.pitch_limit_rad)
        d = [0.6, 0.7, 0.3]
        command = tracker.command
        h, t0 = scn.step_s, scn.start_s
        start = time.perf_counter()
        for j in range(steps):
            phi_com, theta_com = command(d, x[6], x[7], x[8], x[9])
            engine.write(phi_com, theta_com)
            engine.do_step(t0 + j * h, h)
            x = engine.read()[0].tolist()
        elapsed = time.perf_counter() - start
        engine.finish()
    finally:
        plant.terminate()
    return elapsed / steps * 1e6


def save_restore_us(fmu: pathlib.Path, scn, n: int = 2000) -> float:
    plant = fmu_plant(fmu, scn)
    plant.setup(scn)
    try:
        start = time.perf_counter()
        for _ in range(n):
            plant.save_state()
            plant.restore_state()
        return (time.perf_counter() - start) / n * 1e6
    finally:
        plant.terminate()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--fmi", type=int, choices=(2, 3), default=2)
    args = p.parse_args(argv)
    fmu = build_fmu(fmi_version=args.fmi)
    off, on, model = (scenario(v, args.fmi) for v in ("off", "plant", "model"))
    rows: dict[str, list[float]] = {}
    counters = {}
    run_case(fmu, on)  # warm up: gains, imports
    for _ in range(args.repeat):
        rows.setdefault("simulate_fmu", []).append(simulate_fmu_us(fmu, off))
        rows.setdefault("stepping", []).append(stepping_us(fmu, off))
        rows.setdefault("save+restore", []).append(save_restore_us(fmu, off))
        wall, _ = run_case(fmu, off)
        rows.setdefault("run off", []).append(wall)
        for name, scn in (("plant", on), ("model", model)):
            wall, master = run_case(fmu, scn)
            v = master.controller.verifier
            rows.setdefault(f"run {name}", []).append(wall)
            rows.setdefault(f"fly {name}", []).append(v.wall_s / v.steps_flown * 1e6)
            counters[name] = (v.flights, v.steps_flown)
    med = {k: statistics.median(v) for k, v in rows.items()}
    sim = med["simulate_fmu"]
    print(f"built-in plant, FMI {args.fmi}.0, {off.n_steps} steps of {off.step_s * 1e3:g} ms;")
    print(f"medians of {args.repeat} rounds (the cases taking turns)")
    print()
    print(f"{'case':<44} {'us/step':>9} {'vs simulate_fmu':>16}")
    for label, key in (
        ("fmpy.simulate_fmu", "simulate_fmu"),
        ("fly-ahead, stepping (tracker + FMU, held)", "stepping"),
        ("fly-ahead, as flown (plant)", "fly plant"),
        ("fly-ahead, as flown (model)", "fly model"),
    ):
        print(f"{label:<44} {med[key]:>9.1f} {med[key] / sim:>15.2f}x")
    print(f"{'save_state + restore_state (per pair)':<44} {med['save+restore']:>9.1f}")
    print()
    print(f"{'whole run':<44} {'wall s':>9} {'vs off':>16}")
    for name in ("off", "plant", "model"):
        wall = med[f"run {name}"]
        extra = ""
        if name in counters:
            f, s = counters[name]
            extra = f"   ({f} fly-aheads, {s} steps flown ahead)"
        print(f"{'verify: ' + name:<44} {wall:>9.3f} {wall / med['run off']:>15.2f}x{extra}")
    lo, hi = np.min(rows["fly plant"]), np.max(rows["fly plant"])
    print(f"\nthe plant fly-ahead per step over the rounds: {lo:.1f} to {hi:.1f} us")
    return 0


if __name__ == "__main__":
    sys.exit(main())
