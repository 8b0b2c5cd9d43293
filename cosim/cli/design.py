"""``cosim design``: tracker gains for given actuator lags and step, with their analysis.

Prints the gains and a table of margins and step metrics per loop, optionally writes the
gains YAML a scenario references (``tracker.gains``) and PNG figures: step responses of
both loops, and Bode plots of both loop transfers with the margins marked.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import warnings

from cosim.cli.common import check_output_dir, check_output_file
from cosim.errors import InputError

__all__ = ["DEFAULT_SPEED_MPS", "format_report", "main", "register", "write_plots"]


DEFAULT_SPEED_MPS = 187.1  # the paper scenario's own speed


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "design",
        help="design tracker gains for given actuator lags and step",
        description=(
            "Design the bank/pitch tracker gains (discrete LQR on the zero-order-hold "
            "model of the actuator lags at the master's step), print margins and step "
            "metrics, and optionally write the gains YAML and PNG figures."
        ),
    )
    p.add_argument(
        "--tau-phi", type=float, required=True, metavar="S", help="bank actuator lag tau_phi, s"
    )
    p.add_argument(
        "--tau-theta",
        type=float,
        required=True,
        metavar="S",
        help="flight-path actuator lag tau_theta, s",
    )
    p.add_argument(
        "--step",
        type=float,
        required=True,
        metavar="S",
        help="communication step h of the master, s",
    )
    p.add_argument(
        "--speed",
        type=float,
        default=DEFAULT_SPEED_MPS,
        metavar="MPS",
        help=f"design speed, m/s (default {DEFAULT_SPEED_MPS}; the tracker "
        "schedules the heading gains on the actual V_H)",
    )
    p.add_argument(
        "--delay-steps",
        type=int,
        default=0,
        metavar="N",
        help="extra whole steps between reading outputs and applying the "
        "command (default 0: the stepped master's own timing)",
    )
    p.add_argument(
        "--out",
        type=pathlib.Path,
        default=None,
        metavar="PATH",
        help="write the gains YAML to PATH",
    )
    p.add_argument(
        "--plots",
        type=pathlib.Path,
        default=None,
        metavar="DIR",
        help="write step.png and bode.png to DIR",
    )
    p.add_argument(
        "--fmu",
        action="store_true",
        help="with --plots: fly the same step on the built-in plant FMU with the real "
        "tracker and draw it next to the linear one (builds the FMU on first use)",
    )
    spec = p.add_argument_group("specs (guidance.design.DesignSpec)")
    spec.add_argument(
        "--heading-time-constant",
        type=float,
        default=None,
        metavar="S",
        help="heading time constant T_psi, s (default 2)",
    )
    spec.add_argument(
        "--flight-path-time-constant",
        type=float,
        default=None,
        metavar="S",
        help="flight-path time constant T_gamma, s (default 1)",
    )
    spec.add_argument(
        "--damping",
        type=float,
        default=None,
        metavar="ZETA",
        help="floor on the closed-loop damping ratio (default 0.8)",
    )
    spec.add_argument(
        "--heading-integral",
        type=float,
        default=None,
        metavar="S",
        help="add heading integral action with time T_i, s (default off)",
    )
    spec.add_argument(
        "--flight-path-integral",
        type=float,
        default=None,
        metavar="S",
        help="add flight-path integral action with time T_i, s (default off)",
    )
    p.set_defaults(func=main)


def _check_value(flag: str, value: float, *, allow_zero: bool = False) -> None:
    ok = math.isfinite(value) and (value >= 0.0 if allow_zero else value > 0.0)
    if not ok:
        bound = ">= 0" if allow_zero else "> 0"
        raise InputError(f"{flag}: expected a number {bound}, got {value!r}")


def main(args: argparse.Namespace) -> int:
    """Run ``cosim design``; return the exit code."""
    from guidance.design import DesignSpec, SpecNotMetWarning, analyze_gains, design_gains

    _check_value("--tau-phi", args.tau_phi)
    _check_value("--tau-theta", args.tau_theta)
    _check_value("--step", args.step)
    _check_value("--speed", args.speed)
    if args.delay_steps < 0:
        raise InputError(f"--delay-steps: expected an integer >= 0, got {args.delay_steps}")
    overrides = {}
    for flag, attr, key in (
        ("--heading-time-constant", "heading_time_constant", "heading_time_constant_s"),
        ("--flight-path-time-constant", "flight_path_time_constant", "flight_path_time_constant_s"),
        ("--heading-integral", "heading_integral", "heading_integral_time_s"),
        ("--flight-path-integral", "flight_path_integral", "flight_path_integral_time_s"),
    ):
        value = getattr(args, attr)
        if value is not None:
            _check_value(flag, value)
            overrides[key] = value
    if args.damping is not None:
        if not (math.isfinite(args.damping) and 0.0 <= args.damping < 1.0):
            raise InputError(f"--damping: expected a number in [0, 1), got {args.damping!r}")
        overrides["damping_min"] = args.damping
    spec = DesignSpec(**overrides)
    check_output_file(args.out, "--out")
    check_output_dir(args.plots, "--plots")

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", SpecNotMetWarning)
        try:
            gains = design_gains(
                args.tau_phi,
                args.tau_theta,
                args.step,
                args.speed,
                spec=spec,
                delay_steps=args.delay_steps,
            )
        except ValueError as exc:
            raise InputError(f"cannot design gains: {exc}") from None
    notes = [str(w.message) for w in caught if issubclass(w.category, SpecNotMetWarning)]
    for w in caught:  # anything else goes on as it came
        if not issubclass(w.category, SpecNotMetWarning):
            warnings.warn_explicit(w.message, w.category, w.filename, w.lineno)
    report = analyze_gains(
        gains, args.tau_phi, args.tau_theta, args.step, args.speed, args.delay_steps
    )
    if args.plots is not None:
        # the plotting modules are imported before the report is printed: a Ctrl-C
        # during a C extension's import surfaces as ImportError, not KeyboardInterrupt
        import matplotlib.backends.backend_agg
        import matplotlib.figure  # noqa: F401
    print(format_report(gains, report))
    for note in notes:
        print(f"note: {note}")
    if args.out is not None:
        from cosim.gains import write_gains_yaml

        command = (
            f"cosim design --tau-phi {args.tau_phi:g} --tau-theta {args.tau_theta:g} "
            f"--step {args.step:g} --speed {args.speed:g}"
        )
        if args.delay_steps:
            command += f" --delay-steps {args.delay_steps}"
        path = write_gains_yaml(args.out, gains, report, comment=command)
        print(f"gains: {path}")
    if args.fmu and args.plots is None:
        raise InputError("--fmu draws into the step plot: give --plots DIR as well")
    if args.plots is not None:
        for path in write_plots(report, args.plots, gains=gains, fmu=args.fmu):
            print(f"plot: {path}")
    return 0


def _fmt(value: float, digits: int = 3) -> str:
    if math.isnan(value):
        return "-"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return f"{value:.{digits}g}"


def format_report(gains, report) -> str:
    """The gains and the per-loop analysis as a plain-text table."""
    lines = [
        f"Tracker gains for tau_phi {gains.tau_phi_s:g} s, tau_theta {gains.tau_theta_s:g} s, "
        f"step {gains.step_s:g} s, speed {gains.speed_mps:g} m/s, "
        f"delay {gains.delay_steps} steps",
        "",
        f"  k_psi        {gains.k_psi:10.5g}   tan(bank) per rad of heading error "
        f"(at {gains.speed_mps:g} m/s, scaled by V_H)",
        f"  k_bank       {gains.k_bank:10.5g}   per unit tan(bank) off the feed-forward",
        f"  k_gamma      {gains.k_gamma:10.5g}   pitch command per rad of flight-path error",
    ]
    if gains.k_psi_int or gains.k_gamma_int:
        lines.append(f"  k_psi_int    {gains.k_psi_int:10.5g}   per rad s of heading error")
        lines.append(f"  k_gamma_int  {gains.k_gamma_int:10.5g}   per rad s of flight-path error")
    if gains.k_bank_delay:
        lines.append("  k_bank_delay  " + ", ".join(f"{k:.4g}" for k in gains.k_bank_delay))
        lines.append("  k_pitch_delay " + ", ".join(f"{k:.4g}" for k in gains.k_pitch_delay))
    header = (
        "loop",
        "GM [dB]",
        "PM [deg]",
        "wc [rad/s]",
        "zeta min",
        "T [s]",
        "rise [s]",
        "settle [s]",
        "overshoot [%]",
    )
    rows = [header]
    for r in (report.heading, report.flight_path):
        rows.append(
            (
                r.name,
                _fmt(r.gain_margin_db),
                _fmt(r.phase_margin_deg),
                _fmt(r.gain_crossover_rad_s),
                _fmt(r.damping_min),
                _fmt(r.time_constant_s),
                _fmt(r.rise_time_s),
                _fmt(r.settling_time_s),
                _fmt(r.overshoot_pct, 2),
            )
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    lines.append("")
    for row in rows:
        lines.append(
            "  ".join(
                cell.rjust(w) if i else cell.ljust(w)
                for i, (cell, w) in enumerate(zip(row, widths, strict=True))
            )
        )
    lines.append("")
    for r in (report.heading, report.flight_path):
        poles = ", ".join(_fmt_complex(p) for p in r.poles)
        lines.append(f"  {r.name} closed-loop poles (z): {poles}")
    return "\n".join(lines)


def _fmt_complex(z: complex) -> str:
    if abs(z) < 1e-3:  # a deadbeat pole of the stored commands, split by round-off
        return "0"
    if abs(z.imag) < 1e-12:
        return f"{z.real:.5g}"
    sign = "+" if z.imag >= 0 else "-"
    return f"{z.real:.5g}{sign}{abs(z.imag):.4g}j"


def write_plots(
    report, out_dir: pathlib.Path, *, gains=None, fmu: bool = False
) -> list[pathlib.Path]:
    """Write ``step.png`` and ``bode.png`` for ``report`` to ``out_dir``; return the paths.

    The step plot shows the loop's linear step (the report's metrics) and, with ``fmu``
    and the ``gains``, the same step flown on the built-in plant FMU by the real tracker
    (a guidance step: the tracker's rate estimate gives it no feed-forward).
    """
    import control
    import numpy as np
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"--plots {out_dir}: cannot create the folder: {exc}") from None
    loops = (report.heading, report.flight_path)
    h = report.step_s
    title = (
        f"tau_phi {report.tau_phi_s:g} s, tau_theta {report.tau_theta_s:g} s, "
        f"h {h:g} s, V {report.speed_mps:g} m/s, delay {report.delay_steps}"
    )

    flown = None
    if gains is not None and fmu:
        from cosim.stepresponse import fmu_step_response

        t_end = max(
            40.0, *(5.0 * r.settling_time_s for r in loops if math.isfinite(r.settling_time_s))
        )
        small = math.radians(2.0)  # small: far from the bank and pitch limits
        flown = fmu_step_response(gains, step_rad=small, duration_s=t_end)

    fig = Figure(figsize=(9, 4.5), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, 2)
    for col, (ax, r) in enumerate(zip(axes, loops, strict=True)):
        t_end = max(
            5.0 * r.settling_time_s if math.isfinite(r.settling_time_s) else 0.0, 40.0 * h, 1.0
        )
        T = np.arange(math.ceil(t_end / h) + 1) * h
        y = np.squeeze(control.step_response(r.closed_loop, T).outputs)
        ax.step(T, y, where="post", label="linear, sampled")
        if flown is not None:
            yf = (flown.psi if col == 0 else flown.theta) / math.radians(2.0)
            keep = flown.t <= T[-1]
            ax.plot(flown.t[keep], yf[keep], "--", label="plant FMU + tracker (2 deg step)")
        ax.axhline(1.0, color="0.5", lw=0.8)
        ax.axhspan(0.98, 1.02, color="0.9", zorder=0, label="2 % band")
        if math.isfinite(r.rise_time_s):
            ax.axvline(
                r.settling_time_s,
                color="C2",
                lw=0.8,
                ls="--",
                label=f"settled {r.settling_time_s:.2f} s",
            )
        ax.set_title(
            f"{r.name}: rise {_fmt(r.rise_time_s)} s, overshoot {_fmt(r.overshoot_pct, 2)} %"
        )
        ax.set_xlabel("time [s]")
        ax.set_ylabel("response to a unit reference step")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="lower right", fontsize="small")
    fig.suptitle(f"Closed-loop step responses ({title})", fontsize="medium")
    step_path = out_dir / "step.png"
    fig.savefig(step_path, dpi=110)

    fig = Figure(figsize=(9, 6), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(2, 2, sharex="col")
    w_nyq = math.pi / h
    for col, r in enumerate(loops):
        omega = np.logspace(-3, math.log10(0.999 * w_nyq), 600)
        resp = control.frequency_response(r.loop, omega)
        mag_db = 20.0 * np.log10(np.squeeze(resp.magnitude))
        phase = np.degrees(np.unwrap(np.squeeze(resp.phase)))
        # show the phase near its -180 deg multiple
        phase -= 360.0 * round((phase[-1] + 180.0) / 360.0) if phase[-1] < -180.0 else 0.0
        ax_m, ax_p = axes[0, col], axes[1, col]
        ax_m.semilogx(omega, mag_db)
        ax_m.axhline(0.0, color="0.5", lw=0.8)
        ax_p.semilogx(omega, phase)
        ax_p.axhline(-180.0, color="0.5", lw=0.8)
        if math.isfinite(r.gain_crossover_rad_s):
            ax_m.axvline(r.gain_crossover_rad_s, color="C1", lw=0.8, ls="--")
            ax_p.axvline(
                r.gain_crossover_rad_s,
                color="C1",
                lw=0.8,
                ls="--",
                label=f"PM {_fmt(r.phase_margin_deg)} deg",
            )
        if math.isfinite(r.phase_crossover_rad_s) and r.phase_crossover_rad_s < w_nyq:
            ax_m.axvline(r.phase_crossover_rad_s, color="C3", lw=0.8, ls=":")
        ax_m.set_title(
            f"{r.name}: GM {_fmt(r.gain_margin_db)} dB, PM {_fmt(r.phase_margin_deg)} deg"
        )
        ax_m.set_ylabel("|L| [dB]")
        ax_p.set_ylabel("phase L [deg]")
        ax_p.set_xlabel("frequency [rad/s] (to the Nyquist frequency pi/h)")
        for ax in (ax_m, ax_p):
            ax.grid(True, which="both", alpha=0.3)
        if ax_p.get_legend_handles_labels()[0]:
            ax_p.legend(loc="lower left", fontsize="small")
    fig.suptitle(f"Loop transfer at the plant input ({title})", fontsize="medium")
    bode_path = out_dir / "bode.png"
    fig.savefig(bode_path, dpi=110)
    return [step_path, bode_path]
