"""One exact guidance call against 1, 4 and 16 targets, in simulate_fmu steps.

Fresh, seeded random geometries at the pairwise scenario's scale, every target in
conflict on the nominal path: the own UAV at the origin flies at 187 m/s (the pairwise
own speed) along a random unit direction; each target's protected ellipsoid (semi-axes
300 to 2,000 m) is placed so that the straight path passes through it between 30 and
110 s from now (the line through a point drawn inside 0.7 of its semi-axes), with a
velocity of N(0, 40 m/s) per axis. A set is kept only if the own UAV is outside every
margined region and ``guidance.conflicts`` reports every target in conflict within the
look-ahead (120 s, margin 1.05, as scenarios/pairwise.yaml).

Each set is a different geometry (no caches warm from the previous call): the time of
one ``guidance.resolve(mode="exact")`` call is the median over the sets of each set's
best of three calls. The peer, measured in the same run and interleaved with it in
rounds, is one step of bare ``fmpy.simulate_fmu`` on the project's plant FMU (the
pairwise scenario, 15,000 steps of 10 ms, the 16 outputs the master reads). Each
round's calls are divided by the peer runs on either side of them, and the figure is
the median of the rounds' ratios.

Everything here runs in one thread, and so does numpy's BLAS (OPENBLAS_NUM_THREADS and
its kin are set to 1 unless given): the numpy path's matrix products would otherwise
leave BLAS threads spinning on the other core while the peer and the compiled path
are timed, which on this 2-core machine slows the peer by half again and flatters the
ratios.

The goals (issue "Studies at the field's scale"): at most 2 steps for 1 target, 6 for
4 and 15 for 16. Run: ``python benchmarks/many_targets.py [--sets 200] [--seed 1]``.
"""

from __future__ import annotations

import argparse
import collections
import math
import os
import pathlib
import statistics
import sys
import time

_HERE = pathlib.Path(__file__).resolve().parent
ROOT = _HERE.parent
# run as a script, this file's folder comes first on sys.path (its guidance.py would
# shadow the guidance package)
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]
sys.path.insert(0, str(ROOT))

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")  # before numpy loads its BLAS (module notes)

import numpy as np  # noqa: E402

import guidance.compiled as compiled  # noqa: E402
from cosim.kernel.exact import install  # noqa: E402
from guidance import resolve  # noqa: E402
from guidance.detection import conflicts_arrays  # noqa: E402

SPEED_MPS = 187.0  # |(-70, -130, -115)| m/s, the pairwise own speed
LOOK_AHEAD_S = 120.0
MARGIN = 1.05
GOALS = {1: 2.0, 4: 6.0, 16: 15.0}


def geometry(rng: np.random.Generator, k: int):
    """resolve() arguments with k targets, every one in conflict on the nominal path."""
    while True:
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        S = rng.uniform(300.0, 2000.0, (k, 3))
        VT = rng.normal(0.0, 40.0, (k, 3))
        t_hit = rng.uniform(30.0, 110.0, k)
        inside = rng.uniform(-0.7, 0.7, (k, 3)) * S / math.sqrt(3.0)
        centre_then = (SPEED_MPS * t_hit)[:, None] * n + inside  # where the path meets it
        P = centre_then - VT * t_hit[:, None]
        r = -P
        Sm = S * MARGIN
        if np.any(np.sum((r / Sm) ** 2, axis=1) <= 1.0):
            continue
        cd = conflicts_arrays(r, SPEED_MPS * n - VT, 1.0 / (Sm * Sm), LOOK_AHEAD_S)
        if cd.conflict.all():
            return np.zeros(3), SPEED_MPS, n, P, VT, S


def call(args) -> tuple[float, str]:
    """Best of three wall times (s) of one exact-mode call, and its kind of answer."""
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        dec = resolve(*args, mode="exact", look_ahead_s=LOOK_AHEAD_S, margin=MARGIN)
        best = min(best, time.perf_counter() - t0)
    kind = dec.status if dec.status != "avoiding" else dec.reason.split(" ")[0]
    return best, kind


def simulate_fmu_step() -> float:
    """Seconds per step of bare simulate_fmu on the pairwise scenario (one run)."""
    from benchmarks.run import SCENARIO, simulate_fmu_case
    from cosim.scenario import load_scenario
    from plant.build import build_fmu

    scn = load_scenario(SCENARIO)
    fmu = build_fmu(2)
    t0 = time.perf_counter()
    simulate_fmu_case(fmu, scn)
    return (time.perf_counter() - t0) / scn.n_steps


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sets", type=int, default=200, help="geometries per target count")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rounds", type=int, default=10, help="rounds of calls and peer runs")
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    sets = {k: [geometry(rng, k) for _ in range(args.sets)] for k in GOALS}
    if not install():
        sys.exit("the compiled exact path is not available (COSIM_KERNEL=0, no C compiler)")
    kernel = compiled.exact_kernel()
    paths = {"compiled": kernel, "numpy": None}
    simulate_fmu_step()  # warm: build or extract the FMU, import fmpy
    for k in GOALS:
        call(sets[k][0])

    # rounds: a peer run, then each path's share of the sets; a path's ratio in a round
    # is its median call over the mean of the peer runs just before and just after it
    # (the machine's speed drifts over seconds), and a path's figure is the median of
    # its rounds' ratios
    peer = [simulate_fmu_step()]
    times = {(p, k): [] for p in paths for k in GOALS}
    ratios = {(p, k): [] for p in paths for k in GOALS}
    kinds = {(p, k): collections.Counter() for p in paths for k in GOALS}
    per_round = max(1, args.sets // args.rounds)
    for r in range(args.rounds):
        for p, fn in paths.items():
            compiled.use_exact_kernel(fn)
            here = {k: [] for k in GOALS}
            for k in GOALS:
                for a in sets[k][r * per_round : (r + 1) * per_round]:
                    t, kind = call(a)
                    here[k].append(t)
                    kinds[p, k][kind] += 1
            peer.append(simulate_fmu_step())
            step = 0.5 * (peer[-2] + peer[-1])
            for k in GOALS:
                times[p, k] += here[k]
                ratios[p, k].append(statistics.median(here[k]) / step)
    compiled.use_exact_kernel(kernel)
    print(
        f"exact guidance on fresh random geometries, every target in conflict "
        f"({os.cpu_count()} cores; medians, the machine may be shared)"
    )
    print(
        f"one simulate_fmu step: {statistics.median(peer) * 1e6:.2f} us (median of "
        f"{len(peer)} runs, {min(peer) * 1e6:.2f} to {max(peer) * 1e6:.2f})\n"
    )
    print(
        f"{'targets':>8} {'calls':>6} {'path':>9} {'us/call':>9} {'steps':>7} "
        f"{'rounds':>13} {'goal':>5}  answers"
    )
    for p in paths:
        for k, goal in GOALS.items():
            t = statistics.median(times[p, k])
            ratio = statistics.median(ratios[p, k])
            spread = f"{min(ratios[p, k]):.1f}-{max(ratios[p, k]):.1f}"
            mix = ", ".join(f"{key} {val}" for key, val in sorted(kinds[p, k].items()))
            verdict = ("met" if ratio <= goal else "NOT met") if p == "compiled" else "-"
            print(
                f"{k:8d} {len(times[p, k]):6d} {p:>9} {t * 1e6:9.1f} {ratio:7.2f} "
                f"{spread:>13} {goal:5.0f}  {verdict}; {mix}"
            )
    print(
        "  steps: the median over the rounds of each round's ratio (its range under\n"
        "  'rounds'); us/call: the median call over every round"
    )
    print(
        "  compiled: as every run calls it (cosim.kernel.exact installed); numpy: the\n"
        "  reference code alone (guidance without a compiled path)"
    )


if __name__ == "__main__":
    main()
