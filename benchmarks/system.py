"""Wall time of port-mapped plants and target FMUs, Python loop against compiled loop.

Cases on scenarios/pairwise.yaml (15,000 steps of 10 ms, guidance on, the full MCAP log),
each the median of ``--repeat`` runs, the cases taking turns round by round:

- ``built-in``: the built-in plant FMU carries the own UAV and the target (one FMU);
- ``target FMU``: the built-in FMU, given as a third-party FMU with an identity port map,
  flies the own UAV; the target comes from a second instance of the built-in plant
  (``targets: [{fmu: builtin}]``): two FMUs a step, the roles converted by the map;
- ``mapped plant``: the same map with the target from the same FMU (``fmu: same``):
  one FMU, every role through the map's gather, scale and offset;
- each of them through the Python loop (``COSIM_KERNEL=0``) and the compiled one;
- ``simulate_fmu``: bare ``fmpy.simulate_fmu`` on the same FMU, same steps, same
  parameters, recording the 16 outputs the master reads: the peer of every ratio.

A run's wall time includes its set-up (a port map is loaded and the FMUs checked against
it, about as long as a few hundred steps): the steps alone are each case minus a
one-step run of the same scenario (and simulate_fmu minus its own one-step run), also
medians, printed as the second ratio.

Run: ``python benchmarks/system.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
import tempfile

import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from run import median_times, simulate_fmu_case  # noqa: E402

from cosim.log.reader import read_log  # noqa: E402
from cosim.run import run_scenario  # noqa: E402
from cosim.scenario import parse_scenario  # noqa: E402
from plant.build import build_fmu  # noqa: E402

SCENARIO = ROOT / "scenarios" / "pairwise.yaml"


def identity_map(targets: str) -> dict:
    """The built-in plant's variables as a port map (ENU, SI): target 1 from the same
    FMU (``same``) or from a second instance of the built-in plant (``builtin``)."""
    out: dict = {
        "frame": "ENU",
        "ownship": {
            "bank_cmd": "phi_com",
            "pitch_cmd": "theta_com",
            "position": ["x", "y", "z"],
            "velocity": ["vx", "vy", "vz"],
            "heading": "psi",
            "bank": "phi",
            "pitch": "theta",
        },
        "initial": {
            "position": ["x0", "y0", "z0"],
            "heading": "psi0",
            "flight_path": "theta0",
            "speed": "V",
            "bank": "phi0",
        },
        "dynamics": {"tau_bank": "tau_phi", "tau_pitch": "tau_theta", "max_substep": "max_substep"},
    }
    if targets == "builtin":
        out["targets"] = [{"fmu": "builtin", "fmi_version": 2}]
        return out
    comps = ("x", "y", "z")
    out["parameters"] = {"target1_active": True}
    out["targets"] = [
        {
            "fmu": "same",
            "slots": [
                {
                    "position": [f"target1_{c}" for c in comps],
                    "velocity": [f"target1_v{c}" for c in comps],
                    "initial": {
                        "position": [f"target1_{c}0" for c in comps],
                        "velocity": [f"target1_v{c}0" for c in comps],
                    },
                }
            ],
        }
    ]
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    fmu = build_fmu(2)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="cosim-bench-system-"))
    overrides: dict[str, dict] = {"built-in": {}}
    for name, targets in (("target FMU", "builtin"), ("mapped plant", "same")):
        path = tmp / f"{targets}.map.yaml"
        path.write_text(yaml.safe_dump(identity_map(targets), sort_keys=False))
        overrides[name] = {"plant.fmu": str(fmu), "plant.map": str(path)}

    def scenario(name: str, **more):
        over = {**overrides[name], **more}
        return parse_scenario(
            SCENARIO.read_text(), origin=str(SCENARIO), path=SCENARIO, overrides=over
        )

    scenarios = {name: scenario(name) for name in overrides}
    one_steps = {
        name: scenario(name, **{"simulation.duration_s": scenarios[name].step_s})
        for name in overrides
    }
    loops: dict[str, str] = {}

    def case(name: str, loop: str, one_step: bool = False):
        scn = (one_steps if one_step else scenarios)[name]

        def run() -> None:
            if loop == "python":
                os.environ["COSIM_KERNEL"] = "0"
            try:
                res = run_scenario(scn, log_dir=tmp / "logs", progress=False)
            finally:
                os.environ.pop("COSIM_KERNEL", None)
            if f"{name}, {loop}" not in loops and not one_step:
                prov = read_log(res.log).metadata["provenance"]
                loops[f"{name}, {loop}"] = prov["step_loop"]

        return run

    base = scenarios["built-in"]
    for scn in scenarios.values():  # warm up: gains, FMU extraction, the kernel
        run_scenario(scn, log=False, progress=False)
    cases = {
        f"{name}, {loop}": case(name, loop) for name in scenarios for loop in ("compiled", "python")
    }
    cases["fmpy.simulate_fmu"] = lambda: simulate_fmu_case(fmu, base)
    for name in scenarios:  # the set-up: a one-step run (the same in either loop)
        cases[f"{name}, one step"] = case(name, "compiled", one_step=True)
    cases["fmpy.simulate_fmu, one step"] = lambda: simulate_fmu_case(fmu, one_steps["built-in"])
    times = median_times(cases, args.repeat)
    t_sim = times["fmpy.simulate_fmu"]
    steps_sim = t_sim - times["fmpy.simulate_fmu, one step"]

    def steps_only(name: str) -> float:
        """The case's time minus its set-up (a one-step run)."""
        return times[name] - times[name.rsplit(", ", 1)[0] + ", one step"]

    n = base.n_steps
    print(
        f"pairwise: {n} steps of {base.step_s * 1e3:g} ms, full MCAP log, "
        f"median of {args.repeat} runs"
    )
    print(
        f"{'case':<28} {'wall s':>8} {'us/step':>8} {'vs simulate_fmu':>16} "
        f"{'steps only':>11}  step loop"
    )
    for name, t in times.items():
        if name.endswith("one step"):
            continue
        print(
            f"{name:<28} {t:8.3f} {t / n * 1e6:8.1f} {t / t_sim:15.2f}x "
            f"{steps_only(name) / steps_sim:10.2f}x  {loops.get(name, '')}"
        )
    for name in (*scenarios, "fmpy.simulate_fmu"):
        print(f"set-up of {name} (a one-step run): {times[f'{name}, one step']:.3f} s")
    for name in scenarios:
        c, p = f"{name}, compiled", f"{name}, python"
        print(
            f"{name}: Python loop / compiled loop {times[p] / times[c]:.2f}x "
            f"(steps only {steps_only(p) / steps_only(c):.2f}x)"
        )
    for loop in ("compiled", "python"):
        t, b = f"target FMU, {loop}", f"built-in, {loop}"
        print(
            f"target FMU / built-in target, {loop} loop: {times[t] / times[b]:.2f}x "
            f"(steps only {steps_only(t) / steps_only(b):.2f}x)"
        )


if __name__ == "__main__":
    main()
