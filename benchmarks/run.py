"""Wall time of the pairwise run against peers on the same FMU, measured in one process.

Cases, each the median of ``--repeat`` runs (15,000 steps of 10 ms):

- ``cosim``: `cosim.run.run_scenario` on scenarios/pairwise.yaml with guidance, tracker
  and the full MCAP log (every topic);
- ``cosim, no log``: the same without the MCAP observer;
- ``simulate_fmu``: bare ``fmpy.simulate_fmu`` on the same built-in FMU for the same
  steps, with the same parameters and recording the same 16 outputs (no controller);
- ``libcosim + controller``: libcosimpy steps the same FMU one step at a time and the same
  Python guidance and tracker run between its steps (the master with a libcosim-backed
  plant, no log).

It also prints the per-step cost of each phase of the cosim run (median over steps, from
the run's own ``/timing`` topic) next to the raw ctypes floor of the same FMU calls.
Run: ``python benchmarks/run.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.logread import read_log  # noqa: E402
from cosim.plantsys import OWN_ROLES, builtin_parameters  # noqa: E402
from cosim.run import run_scenario  # noqa: E402
from cosim.scenario import load_scenario  # noqa: E402
from cosim.slaves import target_output_names  # noqa: E402
from plant.build import build_fmu  # noqa: E402

SCENARIO = ROOT / "scenarios" / "pairwise.yaml"


class LibcosimPlant:
    """The built-in FMU stepped by libcosim (libcosimpy), behind cosim's Plant protocol."""

    def __init__(self, fmu: pathlib.Path, n_targets: int, step_s: float) -> None:
        import fmpy
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
        from libcosimpy.CosimManipulator import CosimManipulator
        from libcosimpy.CosimObserver import CosimObserver
        from libcosimpy.CosimSlave import CosimLocalSlave

        log_output_level(CosimLogLevel.ERROR)
        md = fmpy.read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.n_targets = n_targets
        self.provenance = {"fmu_path": str(fmu), "master": "libcosim"}
        self.step_ns = round(step_s * 1e9)
        self.ex = CosimExecution.from_step_size(step_size=self.step_ns)
        self.idx = self.ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="p"))
        self.obs = CosimObserver.create_last_value()
        self.ex.add_observer(self.obs)
        self.man = CosimManipulator.create_override()
        self.ex.add_manipulator(self.man)
        names = list(OWN_ROLES)
        for k in range(1, n_targets + 1):
            names.extend(target_output_names(k))
        self.out_refs = [self.vr[n] for n in names]
        self.cmd_refs = [self.vr["phi_com"], self.vr["theta_com"]]

    def setup(self, scn) -> None:
        for name, value in builtin_parameters(scn).items():
            if isinstance(value, bool):
                self.ex.boolean_initial_value(self.idx, self.vr[name], value)
            else:
                self.ex.real_initial_value(self.idx, self.vr[name], float(value))
        self.ex.step(1)  # libcosim initialises on its first step; counted in the run

    def read(self):
        y = np.asarray(self.obs.last_real_values(self.idx, self.out_refs))
        return y[:10], y[10:].reshape(self.n_targets, 6)

    def write(self, phi_com: float, theta_com: float) -> None:
        self.man.slave_real_values(self.idx, self.cmd_refs, [phi_com, theta_com])

    def do_step(self, t: float, h: float) -> None:
        self.ex.step(1)

    def terminate(self) -> None:
        pass


def median_time(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def simulate_fmu_case(fmu: pathlib.Path, scn) -> None:
    import fmpy

    outputs = list(OWN_ROLES)
    for k in range(1, len(scn.targets) + 1):
        outputs.extend(target_output_names(k))
    fmpy.simulate_fmu(
        str(fmu),
        stop_time=scn.duration_s,
        step_size=scn.step_s,
        output_interval=scn.step_s,
        start_values=builtin_parameters(scn),
        output=outputs,
    )


def ctypes_floor(fmu: pathlib.Path, steps: int, h: float, n_out: int) -> float:
    """Microseconds per step of the bare C calls (set 2, doStep, get n_out) via ctypes."""
    from cosim.slaves import FMUSlave

    scn = load_scenario(SCENARIO)
    slave = FMUSlave(fmu)
    outs = list(OWN_ROLES) + list(target_output_names(1))
    slave.configure(["phi_com", "theta_com"], outs[:n_out])
    slave.setup(0.0, builtin_parameters(scn))
    comp, do_step, get, set_ = slave._comp, slave._c_do_step, slave._c_get, slave._c_set
    in_vr, out_vr, in_buf, out_buf = slave._in_vr, slave._out_vr, slave._in_buf, slave._out_buf
    n_in = len(in_buf)
    start = time.perf_counter()
    for k in range(steps):
        set_(comp, in_vr, n_in, in_buf)
        do_step(comp, k * h, h, 1)
        get(comp, out_vr, n_out, out_buf)
    elapsed = time.perf_counter() - start
    slave.terminate()
    return elapsed / steps * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    scn = load_scenario(SCENARIO)
    fmu = build_fmu(2)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="cosim-bench-"))
    run_scenario(scn, log=False)  # warm up: imports, gains design, FMU extraction

    last = {}

    def cosim_logged():
        last["result"] = run_scenario(scn, log_dir=tmp)

    t_cosim = median_time(cosim_logged, args.repeat)
    t_nolog = median_time(lambda: run_scenario(scn, log=False), args.repeat)
    t_sim = median_time(lambda: simulate_fmu_case(fmu, scn), args.repeat)
    try:
        import libcosimpy  # noqa: F401

        t_lc = median_time(
            lambda: run_scenario(
                scn, log=False, plant=LibcosimPlant(fmu, len(scn.targets), scn.step_s)
            ),
            args.repeat,
        )
    except ImportError:
        t_lc = float("nan")

    n = scn.n_steps
    print(f"pairwise: {n} steps of {scn.step_s * 1e3:g} ms, median of {args.repeat} runs")
    print(f"{'case':<28} {'wall s':>8} {'us/step':>8} {'vs simulate_fmu':>16}")
    for name, t in (
        ("cosim (full MCAP log)", t_cosim),
        ("cosim, no log", t_nolog),
        ("fmpy.simulate_fmu", t_sim),
        ("libcosim + controller", t_lc),
    ):
        print(f"{name:<28} {t:8.3f} {t / n * 1e6:8.1f} {t / t_sim:15.2f}x")
    print(f"libcosim + controller / cosim (full log): {t_lc / t_cosim:.2f}x")

    log = read_log(last["result"].log)
    print("\nper-step phases of the logged cosim run (median and mean over steps, us):")
    for key, col in log.timing.items():
        print(f"  {key:<14} median {np.median(col):7.2f}   mean {np.mean(col):7.2f}")
    floor = ctypes_floor(fmu, n, scn.step_s, 16)
    print(f"  raw ctypes floor (set 2, doStep, get 16): {floor:.2f} us/step")


if __name__ == "__main__":
    main()
