"""The linear closed-loop step next to the same step flown on the real plant FMU.

Designs gains for one lag, then steps heading and flight path by a small angle twice:
through the linear loops of ``guidance.design.loops`` (python-control), and on the
built-in plant FMU with the real tracker in the loop (``cosim.stepresponse``, the way the
master flies it). One figure, ``fmu_step.png``; the script prints the largest difference.

Usage (from the repository root, the package installed or ``PYTHONPATH=.``)::

    python examples/fmu_step.py [OUT_DIR] [--tau 0.5] [--step 0.01] [--speed 187]
"""

from __future__ import annotations

import argparse
import math
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np

from cosim.stepresponse import fmu_step_response, linear_step_response
from guidance.design import design_gains


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=pathlib.Path, default=None)
    parser.add_argument("--tau", type=float, default=0.5, help="tau_phi = tau_theta, s")
    parser.add_argument("--step", type=float, default=0.01, help="communication step, s")
    parser.add_argument("--speed", type=float, default=187.0, help="speed, m/s")
    args = parser.parse_args(argv)
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="fmu_step-"))
    out.mkdir(parents=True, exist_ok=True)

    gains = design_gains(args.tau, args.tau, args.step, args.speed)
    step = math.radians(2.0)
    lin = linear_step_response(gains, step_rad=step, duration_s=20.0)
    fmu = fmu_step_response(gains, step_rad=step, duration_s=20.0)

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    for ax, name, a, b in (
        (axes[0], "heading", lin.psi, fmu.psi),
        (axes[1], "flight path", lin.theta, fmu.theta),
    ):
        ax.plot(lin.t, np.degrees(a), label="linear (python-control)")
        ax.plot(fmu.t, np.degrees(b), "--", label="plant FMU + Tracker")
        ax.set_title(f"{name}: 2 deg reference step")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("angle [deg]")
        ax.grid(True, alpha=0.3)
        ax.legend()
        diff = float(np.max(np.abs(np.degrees(a - b))))
        print(f"{name}: largest difference linear vs FMU {diff:.4f} deg of a 2 deg step")
    fig.suptitle(f"tau {args.tau:g} s, h {args.step:g} s, V {args.speed:g} m/s")
    path = out / "fmu_step.png"
    fig.savefig(path, dpi=110)
    print(f"figure: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
