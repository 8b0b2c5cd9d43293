"""Wall time of the pairwise run against peers on the same FMU, measured in one process.

Cases, each the median of ``--repeat`` runs (15,000 steps of 10 ms):

- ``cosim``: `cosim.run.run_scenario` on scenarios/pairwise.yaml with guidance, tracker
  and the full MCAP log (every topic);
- ``cosim, Python loop``: the same with ``COSIM_KERNEL=0``: the master's Python loop
  instead of the compiled step loop (cosim.kernel), same results;
- ``cosim, no log``: the same without the MCAP observer;
- ``cosim, guidance off``: the same with the full log but guidance mode off (the UAV
  flies straight): what the master, the tracker and the log cost without guidance;
- ``simulate_fmu``: bare ``fmpy.simulate_fmu`` on the same built-in FMU for the same
  steps, with the same parameters and recording the same 16 outputs (no controller);
- ``libcosim + controller``: libcosimpy steps the same FMU one step at a time and the same
  Python guidance and tracker run between its steps (the master with a libcosim-backed
  plant, no log).

The cases take turns (one run of each per round, ``--repeat`` rounds), so a change in the
machine's speed during the benchmark (it is shared) reaches every case alike.

It also prints the per-step cost of each phase of the cosim run (median and mean over
steps, from the run's own ``/timing`` topic) next to the raw ctypes floor of the same FMU
calls, and the time guidance alone takes in the run against simulate_fmu's.
Then the cost against the number of targets (1, 4 and 16, guidance in exact mode; the
extra targets are seeded around the pairwise track, all within the look-ahead's reach
so that guidance considers every one), the start-up of ``cosim run`` in a fresh process
(imports, cached FMU and gains, instantiate, one step, log closed) and the same first run
with an empty cache (the FMU is built and the gains designed).
Run: ``python benchmarks/run.py [--repeat 5]``.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import statistics
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.log.reader import read_log  # noqa: E402
from cosim.run import run_scenario  # noqa: E402
from cosim.scenario import load_scenario, parse_scenario  # noqa: E402
from cosim.slaves.base import (  # noqa: E402
    OWN_ROLES,
    builtin_parameters,
    target_output_names,
)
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
    return median_times({"": fn}, repeat)[""]


def median_times(cases: dict, repeat: int) -> dict[str, float]:
    """Median wall time of each case, the cases taking turns round by round."""
    times: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(repeat):
        for name, fn in cases.items():
            start = time.perf_counter()
            fn()
            times[name].append(time.perf_counter() - start)
    return {name: statistics.median(t) for name, t in times.items()}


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
    from cosim.slaves.fmu import FMUSlave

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


def many_targets(scn_path: pathlib.Path, n: int, seed: int = 1):
    """The pairwise scenario with ``n`` targets: target1 and n - 1 seeded extra ones."""
    import yaml

    data = yaml.safe_load(scn_path.read_text())
    rng = np.random.default_rng(seed)
    own_p = np.array(data["ownship"]["position_m"], float)
    own_v = np.array(data["ownship"]["velocity_mps"], float)
    extra = []
    for i in range(n - 1):
        t_cpa = rng.uniform(40.0, 140.0)  # where the extra target meets the own track
        cpa = own_p + own_v * t_cpa + rng.normal(0.0, 1500.0, 3)
        v = rng.normal(0.0, 40.0, 3)
        extra.append(
            {
                "name": f"extra{i + 1}",
                "position_m": (cpa - v * t_cpa).round(1).tolist(),
                "velocity_mps": v.round(2).tolist(),
                "semi_axes_m": rng.uniform(300.0, 900.0, 3).round(0).tolist(),
            }
        )
    data["targets"] = data["targets"][:1] + extra
    data["name"] = f"pairwise_{n}_targets"
    return parse_scenario(data, origin=f"{scn_path} with {n} targets")


def resolve_alone(scn, repeat: int) -> float:
    """Median us of the exact-mode ``guidance.resolve`` calls of a run, replayed one by one
    (each ``repeat`` times, at least 3): the mean over calls of each call's median (the
    cost per call; most calls of a run are cheap clear-path answers, so the median call
    would understate it)."""
    import guidance.flight as flight

    calls = []
    real = flight.resolve

    def record(*a, **kw):
        # copies: the own state is a view of the FMU's output buffer, refilled every step
        keep = [x.copy() if isinstance(x, np.ndarray) else x for x in a]
        calls.append(
            (keep, {k: v.copy() if isinstance(v, np.ndarray) else v for k, v in kw.items()})
        )
        return real(*a, **kw)

    flight.resolve = record
    try:
        run_scenario(scn, log=False)
    finally:
        flight.resolve = real
    clock = time.perf_counter
    per_call = []
    for a, kw in calls[:: max(1, len(calls) // 300)]:  # about 300 calls across the run
        times = []
        for _ in range(max(3, repeat)):
            start = clock()
            real(*a, **kw)
            times.append(clock() - start)
        per_call.append(statistics.median(times))
    return statistics.fmean(per_call) * 1e6


def startup_time(repeat: int, cold: bool = False) -> float:
    """Median wall time of `cosim run` on a one-step pairwise run in a fresh process:
    with the FMU and the gains cached, or (``cold``) with an empty cache each time."""
    import os
    import subprocess

    text = SCENARIO.read_text().replace("duration_s: 150", "duration_s: 0.01")
    with tempfile.TemporaryDirectory() as tmp:
        path = pathlib.Path(tmp) / "short.yaml"
        path.write_text(text)
        cmd = [sys.executable, "-m", "cosim.cli", "run", str(path), "--log-dir", tmp]
        cmd.append("--no-progress")
        subprocess.run(cmd, check=True, capture_output=True)  # caches warm
        if not cold:
            return median_time(lambda: subprocess.run(cmd, check=True, capture_output=True), repeat)

        def first_run():
            with tempfile.TemporaryDirectory() as cache:
                env = dict(os.environ, XDG_CACHE_HOME=cache)
                subprocess.run(cmd, check=True, capture_output=True, env=env)

        return median_time(first_run, repeat)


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

    straight = parse_scenario(
        SCENARIO.read_text(), origin=str(SCENARIO), overrides={"guidance.mode": "off"}
    )

    def python_loop():  # the master's Python loop: the compiled step loop's oracle
        os.environ["COSIM_KERNEL"] = "0"
        try:
            run_scenario(scn, log_dir=tmp)
        finally:
            del os.environ["COSIM_KERNEL"]

    cases = {
        "cosim (full MCAP log)": cosim_logged,
        "cosim, Python loop": python_loop,
        "cosim, no log": lambda: run_scenario(scn, log=False),
        "cosim, guidance off": lambda: run_scenario(straight, log_dir=tmp),
        "fmpy.simulate_fmu": lambda: simulate_fmu_case(fmu, scn),
    }
    try:
        import libcosimpy  # noqa: F401

        cases["libcosim + controller"] = lambda: run_scenario(
            scn, log=False, plant=LibcosimPlant(fmu, len(scn.targets), scn.step_s)
        )
    except ImportError:
        pass
    times = median_times(cases, args.repeat)
    t_cosim, t_sim = times["cosim (full MCAP log)"], times["fmpy.simulate_fmu"]
    t_lc = times.get("libcosim + controller", float("nan"))

    n = scn.n_steps
    print(f"pairwise: {n} steps of {scn.step_s * 1e3:g} ms, median of {args.repeat} runs")
    print(f"{'case':<28} {'wall s':>8} {'us/step':>8} {'vs simulate_fmu':>16}")
    for name, t in times.items():
        print(f"{name:<28} {t:8.3f} {t / n * 1e6:8.1f} {t / t_sim:15.2f}x")
    print(f"libcosim + controller / cosim (full log): {t_lc / t_cosim:.2f}x")

    log = read_log(last["result"].log)
    print("\nper-step phases of the logged cosim run (median and mean over steps, us):")
    for key, col in log.timing.items():
        print(f"  {key:<14} median {np.median(col):7.2f}   mean {np.mean(col):7.2f}")
    floor = ctypes_floor(fmu, n, scn.step_s, 16)
    print(f"  raw ctypes floor (set 2, doStep, get 16): {floor:.2f} us/step")
    t_guidance = float(np.sum(log.timing["guidance_us"])) * 1e-6
    print(
        f"  guidance alone: {t_guidance:.3f} s in the logged run = {t_guidance / t_sim:.2f}x "
        "simulate_fmu's whole run"
    )

    step_us = t_sim / n * 1e6  # one simulate_fmu step
    print("\ncost against the number of targets (exact mode, full log):")
    head = (
        "targets",
        "wall s",
        "us/step",
        "guidance us/call",
        "in steps",
        "resolve us",
        "in steps",
    )
    print("{:>8} {:>8} {:>8} {:>17} {:>9} {:>11} {:>9}".format(*head))
    print(
        f"{'':>8} {'':>8} {'':>8} {'(whole phase)':>17} {'':>9} {'(replayed)':>11}"
        f"   (one simulate_fmu step: {step_us:.2f} us)"
    )
    for count in (1, 4, 16):
        many = many_targets(SCENARIO, count)
        out = {}

        def run_many(many=many, out=out):
            out["result"] = run_scenario(many, log_dir=tmp)

        t = median_time(run_many, args.repeat)
        timing = read_log(out["result"].log).timing["guidance_us"]
        per_call = float(np.sum(timing)) / (many.n_steps / many.guidance_every)
        alone = resolve_alone(many, args.repeat)
        print(
            f"{count:8d} {t:8.3f} {t / n * 1e6:8.1f} {per_call:17.1f} {per_call / step_us:9.2f}"
            f" {alone:11.1f} {alone / step_us:9.2f}"
        )
    print(
        "  guidance us/call: the run's whole guidance phase per guidance step (resolve, the\n"
        "  flight-path envelope, the flight computer); resolve: the run's exact-mode\n"
        "  guidance.resolve calls replayed one by one, mean over the calls (the goal for one\n"
        "  target: at most 3 simulate_fmu steps)"
    )

    print(
        f"\ncosim run start-up (fresh process, one step, log written): "
        f"{startup_time(args.repeat):.2f} s median of {args.repeat}; "
        f"first run with an empty cache (FMU build, gains design): "
        f"{startup_time(args.repeat, cold=True):.2f} s"
    )


if __name__ == "__main__":
    main()
