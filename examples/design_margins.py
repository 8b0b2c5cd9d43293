"""Design tracker gains for one actuator lag, print the margins, plot Bode and step.

The loops come from `guidance.design.loops` as named python-control systems, so the
margins and plots are python-control's own (``control.stability_margins``,
``control.bode_plot``, ``control.step_response(...).plot()``). The script prints the
design report's margins next to python-control's and says where and why they differ.

Usage (from the repository root, the package installed or ``PYTHONPATH=.``)::

    python examples/design_margins.py [OUT_DIR] [--tau 0.5] [--tau-theta T] [--step 0.01]
                                      [--speed 187]

Writes ``bode.png`` and ``step.png`` to OUT_DIR (default: a new temporary folder).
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

from guidance.design import analyze_gains, design_gains, loops


def _db(gain: float) -> float:
    return 20.0 * math.log10(gain) if gain > 0 else -math.inf


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out_dir", nargs="?", help="folder for the PNGs (default: a temp folder)")
    parser.add_argument("--tau", type=float, default=0.5, help="bank lag tau_phi, s")
    parser.add_argument("--tau-theta", type=float, help="pitch lag tau_theta, s (default: --tau)")
    parser.add_argument("--step", type=float, default=0.01, help="communication step h, s")
    parser.add_argument("--speed", type=float, default=187.0, help="speed, m/s")
    args = parser.parse_args(argv)
    out = (
        pathlib.Path(args.out_dir)
        if args.out_dir
        else pathlib.Path(tempfile.mkdtemp(prefix="design_margins-"))
    )
    out.mkdir(parents=True, exist_ok=True)
    tau_phi = args.tau
    tau_theta = args.tau if args.tau_theta is None else args.tau_theta
    h, V = args.step, args.speed

    gains = design_gains(tau_phi, tau_theta, h, V)
    report = analyze_gains(gains, tau_phi, tau_theta, h, V)
    lp = loops(gains)
    print(
        f"Gains for tau_phi {tau_phi:g} s, tau_theta {tau_theta:g} s, h {h:g} s, V {V:g} m/s:"
        f" k_psi {gains.k_psi:.4g}, k_bank {gains.k_bank:.4g}, k_gamma {gains.k_gamma:.4g}"
    )
    print(f"Nyquist frequency pi/h = {math.pi / h:.1f} rad/s\n")

    print(
        f"{'loop':12} {'':28} {'GM [dB]':>8} {'at [rad/s]':>10} {'PM [deg]':>9} {'at [rad/s]':>10}"
    )
    for loop, rep in zip(lp, (report.heading, report.flight_path), strict=True):
        rows = [("design report", rep.gain_margin, rep.phase_crossover_rad_s, rep.phase_margin_deg,
                 rep.gain_crossover_rad_s)]  # fmt: skip
        gm, pm, _, wpc, wgc, _ = control.stability_margins(
            loop.open_loop, method="poly", epsw=1e-6 / h
        )
        rows.append(("stability_margins(poly,epsw)", gm, wpc, pm, wgc))
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            gm0, pm0, _, wpc0, wgc0, _ = control.stability_margins(loop.open_loop)
        rows.append(("stability_margins() default", gm0, wpc0, pm0, wgc0))
        for label, g_, wp, p_, wg in rows:
            print(f"{loop.name:12} {label:28} {_db(g_):8.2f} {wp:10.2f} {p_:9.2f} {wg:10.3f}")
        if caught:
            print(f"{'':12} (default call warned: {str(caught[0].message)[:70]}...)")
        if rep.gain_margin_at_nyquist:
            L = complex(np.squeeze(loop.open_loop(-1.0)))
            print(
                f"{'':12} the report's gain margin sits at pi/h, z = -1: L(-1) = {L.real:.4g},"
                f" 1/|L(-1)| = {_db(1.0 / abs(L.real)):.2f} dB; python-control searches"
                " 0 <= angle(z) < pi only"
            )
    print(
        "\npython-control's default method='best' falls back to frequency data on a grid"
        "\nthat stops short of pi/h (and, at small tau, starts above the crossover); pass"
        "\nmethod='poly' and epsw > 0 (the heading loop has a pole at z = 1)."
    )

    # Bode plots of both open loops, python-control's own; margins marked by hand, since
    # bode_plot(display_margins=True) calls stability_margins without epsw.
    omega = np.geomspace(1e-2, math.pi / h, 1500)
    cplt = control.bode_plot(
        [lp.heading.open_loop, lp.flight_path.open_loop],
        omega,
        label=["heading L (cut at w_com)", "flight path L (cut at theta_com)"],
        title=f"Open loops, tau_phi {tau_phi:g} s, tau_theta {tau_theta:g} s, h {h:g} s",
    )
    mag_ax, phase_ax = cplt.axes[0, 0], cplt.axes[1, 0]
    notes = []
    for i, rep in enumerate((report.heading, report.flight_path)):
        color = f"C{i}"
        if math.isfinite(rep.gain_margin):
            mag_ax.plot(rep.phase_crossover_rad_s, 1.0 / rep.gain_margin, "o", color=color)
            where = (
                "pi/h" if rep.gain_margin_at_nyquist else f"{rep.phase_crossover_rad_s:.3g} rad/s"
            )
            notes.append(f"{rep.name}: GM {rep.gain_margin_db:.1f} dB at {where}")
        if math.isfinite(rep.phase_margin_deg):
            phase = rep.phase_margin_deg - 180.0
            phase_ax.plot(rep.gain_crossover_rad_s, phase, "o", color=color)
            phase_ax.annotate(
                f"PM {rep.phase_margin_deg:.1f} deg",
                (rep.gain_crossover_rad_s, phase),
                textcoords="offset points",
                xytext=(8, -12 - 12 * i),
                color=color,
                fontsize="small",
            )
    mag_ax.text(
        0.02,
        0.05,
        "\n".join(notes),
        transform=mag_ax.transAxes,
        fontsize="small",
        bbox={"facecolor": "white", "alpha": 0.8, "edgecolor": "0.7"},
    )
    mag_ax.axhline(1.0, color="0.5", lw=0.8)
    phase_ax.axhline(-180.0, color="0.5", lw=0.8)
    bode_path = out / "bode.png"
    cplt.figure.savefig(bode_path, dpi=110)
    plt.close(cplt.figure)

    # Step responses: a reference step as the tracker takes any real step (no rate, what
    # the report's metrics assume), and a small step the tracker differentiates.
    plain = loops(gains, rate_estimate=False)
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
    T = np.arange(round(12.0 / h) + 1) * h
    for ax, loop, loop_ff, rep in zip(
        axes, plain, lp, (report.heading, report.flight_path), strict=True
    ):
        control.step_response(loop.closed_loop, T).plot(
            ax=np.array([[ax]]), label="step taken as a step (no rate)", color="C0"
        )
        control.step_response(loop_ff.closed_loop, T).plot(
            ax=np.array([[ax]]), label="small step, rate estimated", color="C1", linestyle="--"
        )
        info = control.step_info(loop.closed_loop, T)
        ax.set_title(
            f"{loop.name}: rise {info['RiseTime']:.2f} s, settle {info['SettlingTime']:.2f} s,"
            f" overshoot {info['Overshoot']:.2f} %",
            fontsize="medium",
        )
        print(
            f"{loop.name:12} step: rise {info['RiseTime']:.2f} s (report {rep.rise_time_s:.2f}),"
            f" settling {info['SettlingTime']:.2f} s (report {rep.settling_time_s:.2f}),"
            f" overshoot {info['Overshoot']:.2f} % (report {rep.overshoot_pct:.2f}),"
            f" DC gain {float(np.squeeze(loop.closed_loop.dcgain())):.6f}"
        )
    print(
        "(a reference change below h g tan(bank_limit) / V_H the tracker takes as a rotation:"
        "\n its one-step rate estimate kicks the command, the dashed responses)"
    )
    step_path = out / "step.png"
    fig.savefig(step_path, dpi=110)
    plt.close(fig)
    print(f"\nplots: {bode_path}\n       {step_path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
