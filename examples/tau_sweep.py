"""Sweep the actuator lags: margins, closed-loop time constants and tracking lag vs tau.

For each lag ``tau`` (``tau_phi = tau_theta = tau``; the two loops are decoupled, so the
heading loop sees only ``tau_phi`` and the flight-path loop only ``tau_theta``) the
script designs tau-aware gains and also analyses one fixed gain set, designed once for
``--fixed-tau``, on the same plant. From the named python-control loops of
`guidance.design.loops` it takes

- the gain and phase margins of ``open_loop`` (``TrackerLoop.margins()``, the design
  report's; a gain margin at the Nyquist frequency is one python-control leaves out),
- the closed-loop time constant, ``-1 / Re(s)`` of the slowest pole of ``closed_loop``
  (``s = ln(z) / h``),
- the commanded-vs-achieved lag: how far the achieved angle (``psi``, ``theta``) trails
  a reference that guidance commands at a constant rate, in seconds, at steady state
  (``h C (I - A)^-2 B`` of ``closed_loop``, from its first moment), with the tracker's
  rate feed-forward (a reference updated every step) and without (``rate_estimate=
  False``, the reference seen as steps).

Usage (from the repository root, the package installed or ``PYTHONPATH=.``)::

    python examples/tau_sweep.py [OUT_DIR] [--step 0.01] [--speed 187] [--fixed-tau 0.2]

Writes ``tau_sweep.png`` and ``tau_sweep_bode.png`` to OUT_DIR (default: a new
temporary folder).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import tempfile
import warnings

import matplotlib

matplotlib.use("Agg")

import control
import matplotlib.pyplot as plt
import numpy as np

from guidance.design import SpecNotMetWarning, design_gains, loops

TAUS = tuple(float(t) for t in np.geomspace(0.1, 3.0, 9))
QUANTITIES = ("gm_db", "pm_deg", "T_s", "lag_ff_s", "lag_s")


def _time_constant_s(sys: control.StateSpace) -> float:
    """``-1 / Re(s)`` of the slowest closed-loop pole, s; nan if unstable."""
    z = sys.poles()
    if np.any(np.abs(z) >= 1.0):
        return math.nan
    z = z[np.abs(z) > 1e-6]  # deadbeat poles of stored commands or the rate estimate
    return -sys.dt / float(np.max(np.log(np.abs(z))))


def _ramp_lag_s(sys: control.StateSpace) -> float:
    """Steady lag behind a unit-rate ramp, s: ``-h T'(1)``; nan if unstable."""
    if np.any(np.abs(sys.poles()) >= 1.0):
        return math.nan
    A, B, C = (np.asarray(m, dtype=float) for m in (sys.A, sys.B, sys.C))
    eye = np.eye(A.shape[0])
    return float(sys.dt * (C @ np.linalg.solve(eye - A, np.linalg.solve(eye - A, B)))[0, 0])


def _analyse(gains, tau: float) -> dict[str, dict[str, float]]:
    with_ff = loops(gains, tau_phi_s=tau, tau_theta_s=tau)
    no_ff = loops(gains, tau_phi_s=tau, tau_theta_s=tau, rate_estimate=False)
    out = {}
    for loop, loop_no_ff in zip(with_ff, no_ff, strict=True):
        m = loop.margins()
        out[loop.name] = {
            "gm_db": m.gain_margin_db,
            "pm_deg": m.phase_margin_deg,
            "at_nyquist": m.gain_margin_at_nyquist,
            "T_s": _time_constant_s(loop_no_ff.closed_loop),
            "lag_ff_s": _ramp_lag_s(loop.closed_loop),
            "lag_s": _ramp_lag_s(loop_no_ff.closed_loop),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", nargs="?", help="folder for the PNGs (default: a temp folder)")
    parser.add_argument("--step", type=float, default=0.01, help="communication step h, s")
    parser.add_argument("--speed", type=float, default=187.0, help="speed, m/s")
    parser.add_argument(
        "--fixed-tau", type=float, default=0.2, help="lag the fixed gain set is designed for, s"
    )
    args = parser.parse_args(argv)
    out = (
        pathlib.Path(args.out_dir)
        if args.out_dir
        else pathlib.Path(tempfile.mkdtemp(prefix="tau_sweep-"))
    )
    out.mkdir(parents=True, exist_ok=True)
    h, V = args.step, args.speed

    fixed = design_gains(args.fixed_tau, args.fixed_tau, h, V)
    results = {"tau-aware": [], f"fixed (tau {args.fixed_tau:g} s)": []}
    aware_gains = []
    slowed = []
    for tau in TAUS:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", SpecNotMetWarning)
            gains = design_gains(tau, tau, h, V)
        slowed += [f"tau {tau:.3g} s: {w.message}" for w in caught]
        aware_gains.append(gains)
        for rows, g in zip(results.values(), (gains, fixed), strict=True):
            rows.append(_analyse(g, tau))

    for loop in ("heading", "flight_path"):
        print(f"\n{loop} loop (h {h:g} s, V {V:g} m/s); GM* = at the Nyquist frequency pi/h")
        print(
            f"{'tau [s]':>8} {'gains':>22} {'GM [dB]':>8} {'PM [deg]':>8} {'T [s]':>7}"
            f" {'lag ff [s]':>10} {'lag [s]':>8}"
        )
        for i, tau in enumerate(TAUS):
            for label, rows in results.items():
                r = rows[i][loop]
                star = "*" if r["at_nyquist"] else " "
                print(
                    f"{tau:8.3g} {label:>22} {r['gm_db']:7.1f}{star} {r['pm_deg']:8.1f}"
                    f" {r['T_s']:7.2f} {r['lag_ff_s']:10.4f} {r['lag_s']:8.3f}"
                )
    aware = results["tau-aware"]
    fixed_rows = results[f"fixed (tau {args.fixed_tau:g} s)"]
    print("\nFindings:")
    for loop in ("heading", "flight_path"):
        pm = [r[loop]["pm_deg"] for r in aware]
        pm_fixed = [r[loop]["pm_deg"] for r in fixed_rows]
        T = [r[loop]["T_s"] for r in aware]
        lag = [r[loop]["lag_s"] for r in aware]
        lag_ff = [r[loop]["lag_ff_s"] for r in aware]
        finite = [v for v in pm if math.isfinite(v)]
        pm_text = f"{min(finite):.1f} deg at least" if finite else "inf"
        if len(finite) < len(pm):
            pm_text += f" (inf at {len(pm) - len(finite)} of {len(pm)} lags: |L| < 1)"
        print(
            f"  {loop}: tau-aware PM {pm_text}; fixed gains PM {pm_fixed[0]:.1f} deg at tau"
            f" {TAUS[0]:g} s -> {pm_fixed[-1]:.1f} deg at {TAUS[-1]:g} s; closed-loop time"
            f" constant {T[0]:.2f} -> {T[-1]:.2f} s; ramp lag without a rate {lag[0]:.3f} ->"
            f" {lag[-1]:.3f} s, with the tracker's rate feed-forward"
            f" {max(abs(v) for v in lag_ff):.4f} s at most"
        )
    print(
        "  the fixed gains' pitch feed-forward leads by their own tau_theta: on a faster plant"
        "\n  the flight path then runs ahead of a ramp (negative lag), on a slower one behind it"
    )
    for note in slowed:
        print(f"  note: {note}")

    # One figure, python-control numbers: rows margins / time constant / lag, columns loops.
    fig, axes = plt.subplots(4, 2, figsize=(11, 11), sharex=True, layout="constrained")
    ylabels = {
        "gm_db": "gain margin [dB] (at pi/h)",
        "pm_deg": "phase margin [deg]",
        "T_s": "closed-loop time constant [s]",
        "lag_s": "ramp lag, commanded to achieved [s]",
    }
    for col, loop in enumerate(("heading", "flight_path")):
        for row, key in enumerate(ylabels):
            ax = axes[row, col]
            for i, ((label, rows), style) in enumerate(
                zip(results.items(), ("-o", "--s"), strict=True)
            ):
                values = [r[loop][key] for r in rows]
                name = f"{label}, no rate" if key == "lag_s" else label
                ax.plot(TAUS, values, style, ms=4, color=f"C{i}", label=name)
                if key == "lag_s":
                    ff = [r[loop]["lag_ff_s"] for r in rows]
                    ax.plot(
                        TAUS,
                        ff,
                        style[:-1] + "^",
                        ms=4,
                        color=f"C{i}",
                        alpha=0.5,
                        label=f"{label}, rate feed-forward",
                    )
                if key == "pm_deg" and not all(math.isfinite(v) for v in values):
                    ax.text(
                        0.02,
                        0.92 - 0.08 * i,
                        f"{label}: missing points are inf (|L| < 1)",
                        transform=ax.transAxes,
                        fontsize="small",
                        color=f"C{i}",
                    )
            ax.set_xscale("log")
            ax.grid(True, which="both", alpha=0.3)
            ax.set_ylabel(ylabels[key])
            if row == 0:
                ax.set_title(f"{loop} loop (tau = {'tau_phi' if col == 0 else 'tau_theta'})")
        axes[1, col].axhline(45.0, color="0.5", lw=0.8, ls=":")
        axes[0, col].axhline(6.0, color="0.5", lw=0.8, ls=":")
        axes[-1, col].set_xlabel("actuator lag tau [s]")
    axes[0, 0].legend(fontsize="small")
    axes[-1, 0].legend(fontsize="small")
    fig.suptitle(f"Tracker loops vs actuator lag (h {h:g} s, V {V:g} m/s)", fontsize="medium")
    sweep_path = out / "tau_sweep.png"
    fig.savefig(sweep_path, dpi=100)
    plt.close(fig)

    # Open-loop Bode plots of the tau-aware heading loops for a few lags.
    picks = (0, 5, len(TAUS) - 1)
    heading_loops = [loops(aware_gains[i]).heading.open_loop for i in picks]
    cplt = control.bode_plot(
        heading_loops,
        np.geomspace(1e-2, math.pi / h, 1500),
        label=[f"tau_phi {TAUS[i]:.2g} s" for i in picks],
        title=f"Tau-aware heading open loops (cut at w_com), h {h:g} s",
    )
    bode_path = out / "tau_sweep_bode.png"
    cplt.figure.savefig(bode_path, dpi=100)
    plt.close(cplt.figure)
    print(f"\nplots: {sweep_path}\n       {bode_path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
