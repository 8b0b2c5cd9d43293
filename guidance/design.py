"""Tau-aware gain design for the bank/pitch tracker, on python-control.

The tracker (``guidance.tracker``) runs two decoupled loops once per communication
step ``h`` of the stepped master. Both are designed here as discrete-time LQR state
feedback on exact zero-order-hold models of the plant's first-order actuator lags,
then checked by their closed-loop poles, margins and step metrics.

Symbols (SI; docs/method.md)
-----------------------------------
psi        heading, rad, from +x counter-clockwise
phi        bank angle, rad
theta      flight-path angle, rad (the plant's ``theta``)
V, V_H     speed and horizontal speed ``V cos(theta)``, m/s
g          gravity, m/s^2
a          turn-rate gain ``g / V_H`` of the coordinated turn, 1/s
tau_phi    bank actuator lag, s        phi'   = (phi_com - phi) / tau_phi
tau_theta  pitch actuator lag, s       theta' = (theta_com - theta) / tau_theta
h          communication step, s: the command computed from the state at t_k is held
           over [t_k, t_k + h) (zero-order hold, no further delay)
d          extra delay of whole steps (``delay_steps``) on the data path: the command
           computed at t_k is applied over [t_{k+d}, t_{k+d+1})
u          loop input: ``tan(phi_com)`` in the heading loop, ``theta_com`` in the
           flight-path loop

Linear models
-------------
Heading loop, in turn-rate-equivalent bank ``w = tan(phi)`` (so ``psi' = a w`` holds
at any bank, and ``w' = (u - w) / tau_phi`` to first order)::

    x = [psi, w]     A = [[0, a], [0, -1/tau_phi]]     B = [0, 1/tau_phi]'

Flight-path loop::

    x = [theta]      A = [[-1/tau_theta]]              B = [1/tau_theta]

Each is sampled with ``control.c2d(..., method="zoh")`` at ``h`` and augmented with
``d`` stored past commands ``u_{k-1} ... u_{k-d}`` (the plant sees ``u_{k-d}``) and,
if asked, with the integral of the tracking error. The tracker knows its own past
commands, so the feedback is on the whole augmented state.

Specs and weights (`DesignSpec`)
--------------------------------
The LQR cost per unit time is ``(e / c)^2 + (u - u_ff)^2`` with ``c`` the command
deviation that would remove a tracking error ``e`` within the spec'd time constant
``T``: ``c = e / (a T)`` of bank (tangent) for heading, ``c = e * tau_theta / T`` of
pitch command for flight path. So a heading error of 1 rad costs ``1 / (a T_psi)^2``
and a flight-path error ``(tau_theta / T_gamma)^2``, against a unit weight on the
command. With a fast actuator the loop then decays with time constant ``T``; with a
slow one LQR speeds the actuator up (feedback on ``w`` or more gain) as far as it pays.
If the closed loop misses the damping or margin floors of the spec, the error weight
is lowered (a slower loop) until it meets them: the report gives what was achieved.

Runtime scheduling: the tracker multiplies the heading-error gains by ``V_H /
speed_mps`` so that ``a * k_psi`` and hence the loop is the designed one at any
speed and flight-path angle. `analyze_gains` models the same scheduling.

Analysis and python-control
---------------------------
`analyze_gains` reports poles, margins (`loop_margins`, from the frequency response,
the Nyquist frequency ``pi / h`` included) and step metrics of both loops. `loops`
gives the same loops as named python-control systems (`guidance.tracker_loops`), for
``control.bode_plot``, ``control.step_response``, ``control.stability_margins`` and
further interconnection: the gain margin of an undelayed loop sits at ``pi / h``,
which ``control.stability_margins`` leaves out (`loop_margins` says why).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from guidance.design_report import DesignReport, LoopReport
from guidance.gains import (
    DesignSpec,
    G,
    GainsFormatError,
    SpecNotMetWarning,
    TrackerGains,
    check_delay_steps,
    check_positive,
)
from guidance.loop_margins import LoopMargins, loop_margins
from guidance.tracker import reference_time_constants
from guidance.tracker_loops import (
    FLIGHT_PATH_SIGNALS,
    HEADING_SIGNALS,
    LoopSignals,
    TrackerLoop,
    TrackerLoops,
    tracker_reference,
)

# python-control is imported inside the functions that use it: it takes about 0.7 s to
# load, and the tracker and the gains-file reader, which import this module, need none of it.
if TYPE_CHECKING:
    import control

__all__ = [
    "DesignReport",
    "DesignSpec",
    "G",
    "GainsFormatError",
    "LoopMargins",
    "LoopReport",
    "SpecNotMetWarning",
    "TrackerGains",
    "analyze_gains",
    "design_gains",
    "loop_margins",
    "loops",
]


# --------------------------------------------------------------------------------------
# Linear models


@dataclass(frozen=True)
class _Loop:
    """A sampled single-input loop, augmented with memory and an optional integrator.

    State order: ``X = [x (n), z (if integral), u_{k-1}, ..., u_{k-m}]`` with ``m``
    stored commands; the plant is driven by ``u_{k-d}`` (``u_k`` itself when ``d = 0``).
    ``A, B`` are the augmented open loop with the command ``u_k`` as input (what LQR
    designs on); ``A0`` is the same with the plant input left unconnected, ``Bp`` the
    plant input and ``Bm`` the memory input (for margins at the plant input).
    """

    A: np.ndarray
    B: np.ndarray
    A0: np.ndarray
    Bp: np.ndarray
    Bm: np.ndarray
    C: np.ndarray  # controlled angle (psi or theta)
    E: np.ndarray  # how the reference r enters the state update (integrator: -h)
    n: int  # plant states
    integral: bool
    memory: int
    delay: int
    h: float


def _heading_plant(tau_phi_s: float, speed_mps: float) -> control.StateSpace:
    import control

    a = G / speed_mps
    return control.ss(
        [[0.0, a], [0.0, -1.0 / tau_phi_s]], [[0.0], [1.0 / tau_phi_s]], [[1.0, 0.0]], [[0.0]]
    )


def _flight_path_plant(tau_theta_s: float) -> control.StateSpace:
    import control

    return control.ss([[-1.0 / tau_theta_s]], [[1.0 / tau_theta_s]], [[1.0]], [[0.0]])


def _augment(plant: control.StateSpace, h: float, delay: int, memory: int, integral: bool) -> _Loop:
    """Sample ``plant`` with ZOH at ``h`` and add stored commands and the integrator."""
    import control

    sampled = control.c2d(plant, h, method="zoh")
    Ad, Bd, Cd = (np.asarray(m, dtype=float) for m in (sampled.A, sampled.B, sampled.C))
    n = Ad.shape[0]
    m = max(memory, delay)
    ni = 1 if integral else 0
    N = n + ni + m
    A0 = np.zeros((N, N))
    A0[:n, :n] = Ad
    if integral:
        A0[n, :n] = h * Cd[0]  # z_{k+1} = z_k + h (y_k - r)
        A0[n, n] = 1.0
    for j in range(1, m):
        A0[n + ni + j, n + ni + j - 1] = 1.0
    Bp = np.zeros((N, 1))
    Bp[:n] = Bd
    Bm = np.zeros((N, 1))
    if m:
        Bm[n + ni, 0] = 1.0  # u_{k-1} at the next step is today's u_k
    A = A0.copy()
    if delay == 0:
        B = Bp + Bm
    else:
        A[:n, n + ni + delay - 1] = Bd[:, 0]
        B = Bm.copy()
    C = np.zeros((1, N))
    C[0, :n] = Cd[0]
    E = np.zeros((N, 1))
    if integral:
        E[n, 0] = -h
    return _Loop(A, B, A0, Bp, Bm, C, E, n, integral, m, delay, h)


def _dlqr(loop: _Loop, q_error: float, q_integral: float) -> np.ndarray:
    """LQR gain row on the augmented state; the cost is sampled as ``h * (x'Qx + u^2)``."""
    import control

    N = loop.A.shape[0]
    Q = np.zeros((N, N))
    Q[: loop.n, : loop.n] = q_error * (loop.C[:, : loop.n].T @ loop.C[:, : loop.n])
    if loop.integral:
        Q[loop.n, loop.n] = q_integral
    K, _, _ = control.dlqr(loop.A, loop.B, Q * loop.h, np.array([[loop.h]]))
    return np.asarray(K, dtype=float).reshape(-1)


# --------------------------------------------------------------------------------------
# Analysis


def _loop_report(
    name: str, loop: _Loop, K: np.ndarray, ff: float, *, with_step: bool = True
) -> LoopReport:
    """Analyse ``u_k = ff * r - K X_k`` on ``loop`` (step metrics nan if not ``with_step``)."""
    import control

    h = loop.h
    Kr = K.reshape(1, -1)
    # Loop broken at the plant input (after the delay): the stored-command feedback is
    # part of the controller there. Broken at u_k instead, a predictor-like design
    # would hide the delay (the loop transfer there is the undelayed one).
    if loop.delay == 0:
        loop_sys = control.ss(loop.A0 - loop.Bm @ Kr, loop.Bp, Kr, [[0.0]], h)
    else:
        pick = np.zeros((1, loop.A.shape[0]))
        pick[0, loop.n + (1 if loop.integral else 0) + loop.delay - 1] = 1.0
        loop_sys = control.ss(loop.A0 - loop.Bm @ Kr, loop.Bp, -pick, [[0.0]], h)
    Acl = loop.A - loop.B @ Kr
    # Reference r: enters the command through ff plus the gain on the controlled angle,
    # and the integrator through -h. The tracker feeds the stored commands back as
    # deviations from the feed-forward (``k_j (q_j - ff r)``), so ff enters through
    # their gains too (without, a flight-path loop with memory had a DC gain below 1).
    memory_gains = K[loop.n + (1 if loop.integral else 0) :]
    k_ref = ff * (1.0 + float(np.sum(memory_gains))) + float(K[: loop.n] @ loop.C[0, : loop.n])
    Bcl = loop.B * k_ref + loop.E
    closed = control.ss(Acl, Bcl, loop.C, [[0.0]], h)

    poles = np.linalg.eigvals(Acl)
    big = poles[np.abs(poles) > 1e-12]
    s = np.log(big.astype(complex)) / h
    if s.size:
        zeta = -s.real / np.abs(s)
        damping_min = float(np.min(zeta))
        slowest = float(np.max(s.real))
        time_constant = -1.0 / slowest if slowest < 0 else math.inf
    else:
        damping_min, time_constant = 1.0, 0.0

    margins = loop_margins(loop_sys)
    stable = bool(np.all(np.abs(poles) < 1.0))
    nan = math.nan
    info = {"RiseTime": nan, "SettlingTime": nan, "Overshoot": nan}
    if with_step and stable and math.isfinite(time_constant):
        t_end = max(12.0 * time_constant, 200.0 * h, 2.0)
        n_steps = min(math.ceil(t_end / h), 200_000)
        T = np.arange(n_steps + 1) * h
        y = np.squeeze(control.step_response(closed, T).outputs)
        final = float(np.squeeze(closed.dcgain()))
        # step_info indexes the first sample past 90 %: only call it when there is one
        if final > 0.0 and y.max() >= 0.9 * final:
            info = control.step_info(y, T=T, yfinal=final)
    return LoopReport(
        name=name,
        poles=tuple(complex(p) for p in poles),
        poles_s=tuple(complex(v) for v in s),
        damping_min=damping_min,
        time_constant_s=time_constant,
        gain_margin=margins.gain_margin,
        gain_margin_db=margins.gain_margin_db,
        phase_margin_deg=margins.phase_margin_deg,
        phase_crossover_rad_s=margins.phase_crossover_rad_s,
        gain_crossover_rad_s=margins.gain_crossover_rad_s,
        stability_margin=margins.stability_margin,
        rise_time_s=float(info["RiseTime"]),
        settling_time_s=float(info["SettlingTime"]),
        overshoot_pct=float(info["Overshoot"]),
        step_info=dict(info),
        loop=loop_sys,
        closed_loop=closed,
    )


def _heading_gain_row(gains: TrackerGains, memory: int, speed_mps: float) -> np.ndarray:
    scale = speed_mps / gains.speed_mps  # the tracker's V_H / speed_mps scheduling
    row = [gains.k_psi * scale, gains.k_bank]
    if _has_heading_integral(gains):
        row.append(gains.k_psi_int * scale)
    delays = list(gains.k_bank_delay) + [0.0] * (memory - len(gains.k_bank_delay))
    return np.array(row + delays)


def _pitch_gain_row(gains: TrackerGains, memory: int) -> np.ndarray:
    row = [gains.k_gamma]
    if _has_pitch_integral(gains):
        row.append(gains.k_gamma_int)
    delays = list(gains.k_pitch_delay) + [0.0] * (memory - len(gains.k_pitch_delay))
    return np.array(row + delays)


def _has_heading_integral(gains: TrackerGains) -> bool:
    return gains.spec.heading_integral_time_s is not None or gains.k_psi_int != 0.0


def _has_pitch_integral(gains: TrackerGains) -> bool:
    return gains.spec.flight_path_integral_time_s is not None or gains.k_gamma_int != 0.0


def analyze_gains(
    gains: TrackerGains,
    tau_phi_s: float,
    tau_theta_s: float,
    step_s: float,
    speed_mps: float,
    delay_steps: int = 0,
) -> DesignReport:
    """Analyse a gain set on the linear, sampled plant with the given lags and step.

    The plant need not be the one the gains were designed for: that is how a fixed
    gain set is compared with tau-aware ones. The heading gains are scheduled with
    speed as the tracker does (``k_psi * speed_mps / gains.speed_mps``).

    Parameters
    ----------
    gains : TrackerGains
        The gains to analyse.
    tau_phi_s, tau_theta_s : float
        Actuator lags of the plant, s.
    step_s : float
        Communication step h of the master, s.
    speed_mps : float
        Horizontal speed V_H of the plant, m/s.
    delay_steps : int
        Extra whole-step delay of the plant's data path.

    Returns
    -------
    DesignReport
        Closed-loop poles, margins and step metrics of both loops.
    """
    for name, value in (
        ("tau_phi_s", tau_phi_s),
        ("tau_theta_s", tau_theta_s),
        ("step_s", step_s),
        ("speed_mps", speed_mps),
    ):
        check_positive(name, value)
    check_delay_steps(delay_steps)
    memory = max(gains.memory_steps, delay_steps)
    hl = _augment(
        _heading_plant(tau_phi_s, speed_mps),
        step_s,
        delay_steps,
        memory,
        _has_heading_integral(gains),
    )
    fl = _augment(
        _flight_path_plant(tau_theta_s), step_s, delay_steps, memory, _has_pitch_integral(gains)
    )
    heading = _loop_report("heading", hl, _heading_gain_row(gains, memory, speed_mps), 0.0)
    flight = _loop_report("flight_path", fl, _pitch_gain_row(gains, memory), 1.0)
    return DesignReport(
        heading,
        flight,
        float(tau_phi_s),
        float(tau_theta_s),
        float(step_s),
        float(speed_mps),
        int(delay_steps),
    )


# --------------------------------------------------------------------------------------
# Named loop models


def loops(
    gains: TrackerGains,
    speed_mps: float | None = None,
    *,
    tau_phi_s: float | None = None,
    tau_theta_s: float | None = None,
    delay_steps: int | None = None,
    rate_estimate: bool = True,
) -> TrackerLoops:
    """The tracker's two loops as named python-control systems.

    Each loop (`guidance.tracker_loops.TrackerLoop`) holds its ``plant``, ``controller`` and
    ``reference`` blocks and the ``open_loop`` (broken at the plant input) and
    ``closed_loop`` (reference to controlled angle) that ``control.interconnect``
    assembles from them by signal name; all are discrete with ``dt = gains.step_s``.
    Signal and state names, the reference path and the cut are described in
    `guidance.tracker_loops`. The heading loop is in ``w = tan(phi)``: its command is
    ``w_com = tan(phi_com)``.

    The plant may differ from the one the gains were designed for (as in
    `analyze_gains`); by default it is that one. The heading-error gains are scheduled
    with speed as the tracker does. Then ``open_loop`` has the transfer of
    `LoopReport.loop`, ``loop.margins()`` the report's margins, and with
    ``rate_estimate=False`` ``closed_loop`` the transfer of `LoopReport.closed_loop`.

    Parameters
    ----------
    gains : TrackerGains
        The gains of the controllers; ``gains.step_s`` is the step.
    speed_mps : float, optional
        Horizontal speed V_H of the plant, m/s; ``gains.speed_mps`` by default.
    tau_phi_s, tau_theta_s : float, optional
        Actuator lags of the plant, s; the design's by default.
    delay_steps : int, optional
        Data-path delay of the plant, whole steps; the design's by default.
    rate_estimate : bool
        Whether the reference blocks estimate the reference rate as `Tracker.command`
        does for a reference updated every step (True), or give zero rate, as for the
        references the tracker takes as steps (`guidance.tracker_loops.tracker_reference`).

    Returns
    -------
    guidance.tracker_loops.TrackerLoops
        ``.heading`` and ``.flight_path``.
    """
    V = gains.speed_mps if speed_mps is None else speed_mps
    t_ref = reference_time_constants(gains)  # what the tracker shapes its references with
    tau_phi = gains.tau_phi_s if tau_phi_s is None else tau_phi_s
    tau_theta = gains.tau_theta_s if tau_theta_s is None else tau_theta_s
    d = gains.delay_steps if delay_steps is None else delay_steps
    for name, value in (("speed_mps", V), ("tau_phi_s", tau_phi), ("tau_theta_s", tau_theta)):
        check_positive(name, value)
    check_delay_steps(d)
    d = int(d)
    h = float(gains.step_s)

    # Heading: u = w_ff - k_psi s e - k_bank (w - w_ff) - k_psi_int s z - sum k_j (p_j - w_ff)
    # with e = psi - psi_r, w_ff = psi_r_rate V_H / g, s = V_H / gains.speed_mps.
    s = V / gains.speed_mps
    k_psi = gains.k_psi * s
    k_bank = gains.k_bank
    mem_h = float(sum(gains.k_bank_delay))
    heading_controller = _named_controller(
        "heading_controller",
        HEADING_SIGNALS,
        feedthrough=[k_psi, (V / G) * (1.0 + k_bank + mem_h), -k_psi, -k_bank],
        integral=("z_psi", gains.k_psi_int * s, [-h, 0.0, h, 0.0])
        if _has_heading_integral(gains)
        else None,
        memory=("p", gains.k_bank_delay),
        delay=d,
        step_s=h,
    )
    heading_plant = _named_plant(
        "heading_plant", _heading_plant(tau_phi, V), HEADING_SIGNALS, ("psi", "w"), h
    )
    heading = TrackerLoop.from_parts(
        "heading",
        HEADING_SIGNALS,
        heading_plant,
        heading_controller,
        tracker_reference(
            HEADING_SIGNALS, h, time_constant_s=t_ref[0], rate_estimate=rate_estimate
        ),
    )

    # Flight path: v = g_ff - k_gamma e - k_gamma_int z - sum k_j (q_j - g_ff)
    # with e = theta - gamma_r, g_ff = gamma_r + tau_theta gamma_r_rate (the gains' tau).
    k_gamma = gains.k_gamma
    mem_f = float(sum(gains.k_pitch_delay))
    flight_controller = _named_controller(
        "flight_path_controller",
        FLIGHT_PATH_SIGNALS,
        feedthrough=[1.0 + mem_f + k_gamma, gains.tau_theta_s * (1.0 + mem_f), -k_gamma],
        integral=("z_gamma", gains.k_gamma_int, [-h, 0.0, h])
        if _has_pitch_integral(gains)
        else None,
        memory=("q", gains.k_pitch_delay),
        delay=d,
        step_s=h,
    )
    flight_plant = _named_plant(
        "flight_path_plant", _flight_path_plant(tau_theta), FLIGHT_PATH_SIGNALS, ("theta",), h
    )
    flight_path = TrackerLoop.from_parts(
        "flight_path",
        FLIGHT_PATH_SIGNALS,
        flight_plant,
        flight_controller,
        tracker_reference(
            FLIGHT_PATH_SIGNALS, h, time_constant_s=t_ref[1], rate_estimate=rate_estimate
        ),
    )
    return TrackerLoops(
        heading=heading,
        flight_path=flight_path,
        gains=gains,
        tau_phi_s=float(tau_phi),
        tau_theta_s=float(tau_theta),
        step_s=h,
        speed_mps=float(V),
        delay_steps=d,
        rate_estimate=bool(rate_estimate),
    )


def _named_plant(
    name: str, plant: control.StateSpace, signals: LoopSignals, states: tuple[str, ...], h: float
) -> control.StateSpace:
    """``plant`` sampled with a zero-order hold at ``h``, every state an output."""
    import control

    sampled = control.c2d(plant, h, method="zoh")
    n = sampled.nstates
    return control.ss(
        sampled.A,
        sampled.B,
        np.eye(n),
        np.zeros((n, 1)),
        h,
        inputs=[signals.command],
        outputs=list(states),
        states=list(states),
        name=name,
    )


def _named_controller(
    name: str,
    signals: LoopSignals,
    *,
    feedthrough: list[float],
    integral: tuple[str, float, list[float]] | None,
    memory: tuple[str, tuple[float, ...]],
    delay: int,
    step_s: float,
) -> control.StateSpace:
    """The tracker's law ``u = D inputs - k_int z - sum k_j m_j``, behind the data path.

    ``integral`` is (state name, gain, row of ``z_{k+1} - z_k`` per input) and
    ``memory`` (state prefix, gains of the stored commands). The states are ``z`` and
    ``m_1 .. m_M``, the commands of the last ``M = max(len(gains), delay)`` steps; the
    output is ``u`` itself or, with a ``delay``, ``m_delay``: the tracker's stored
    commands and the data path hold the same values, so one chain serves both and the
    loop keeps a minimal realisation (two chains would make ``delay`` pole-zero
    cancellations at ``z = 0``, on which python-control's polynomial margins go wrong).
    """
    import control

    prefix, k_mem = memory
    ni = 0 if integral is None else 1
    m = max(len(k_mem), delay)
    N = ni + m
    n_in = len(signals.controller_inputs)
    D = np.array([feedthrough], dtype=float)
    C = np.zeros((1, N))
    A = np.zeros((N, N))
    B = np.zeros((N, n_in))
    names = []
    if integral is not None:
        z_name, k_int, z_row = integral
        names.append(z_name)
        C[0, 0] = -k_int
        A[0, 0] = 1.0
        B[0] = z_row
    C[0, ni : ni + len(k_mem)] = -np.asarray(k_mem, dtype=float)
    if m:
        A[ni] = C[0]  # m_1 at the next step is today's command
        B[ni] = D[0]
        for j in range(1, m):
            A[ni + j, ni + j - 1] = 1.0
    names += [f"{prefix}_{j}" for j in range(1, m + 1)]
    if delay:
        C = np.zeros((1, N))
        C[0, ni + delay - 1] = 1.0
        D = np.zeros((1, n_in))
    return control.ss(
        A,
        B,
        C,
        D,
        step_s,
        inputs=list(signals.controller_inputs),
        outputs=[signals.command],
        states=names,
        name=name,
    )


# --------------------------------------------------------------------------------------
# Design


def _design_loop(
    name: str, loop: _Loop, q_error: float, integral_time: float | None, ff: float, spec: DesignSpec
) -> tuple[np.ndarray, LoopReport]:
    """LQR at the spec'd weight; if the floors are missed, the largest weight that meets them."""

    def attempt(scale: float) -> tuple[np.ndarray, LoopReport]:
        q = q_error * scale
        qi = q / integral_time**2 if integral_time is not None else 0.0
        K = _dlqr(loop, q, qi)
        return K, _loop_report(name, loop, K, ff, with_step=False)

    K, report = attempt(1.0)
    if report.meets(spec):
        return K, _loop_report(name, loop, K, ff)
    lo, hi = -12.0, 0.0  # log10 of the weight scale: lo meets the floors, hi does not
    K_lo, rep_lo = attempt(10.0**lo)
    if not rep_lo.meets(spec):
        raise ValueError(
            f"{name} loop: no LQR weight meets damping >= {spec.damping_min}, "
            f"phase margin >= {spec.phase_margin_min_deg} deg and gain margin >= "
            f"{spec.gain_margin_min_db} dB with this lag, step and delay"
        )
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        K_mid, rep_mid = attempt(10.0**mid)
        if rep_mid.meets(spec):
            lo, K_lo, rep_lo = mid, K_mid, rep_mid
        else:
            hi = mid
        if hi - lo < 0.005:
            break
    warnings.warn(
        f"{name} loop: the spec'd time constant misses the damping or margin floors; "
        f"designed {rep_lo.time_constant_s:.3g} s instead",
        SpecNotMetWarning,
        stacklevel=3,
    )
    return K_lo, _loop_report(name, loop, K_lo, ff)


def design_gains(
    tau_phi_s: float,
    tau_theta_s: float,
    step_s: float,
    speed_mps: float,
    *,
    spec: DesignSpec | None = None,
    delay_steps: int = 0,
) -> TrackerGains:
    """Design tracker gains for the given actuator lags, communication step and speed.

    Parameters
    ----------
    tau_phi_s, tau_theta_s : float
        Bank and pitch actuator lags of the plant, s.
    step_s : float
        Communication step h of the stepped master, s.
    speed_mps : float
        Design speed V, m/s (the tracker schedules the heading gains on V_H).
    spec : DesignSpec, optional
        Time constants, damping and margin floors; `DesignSpec()` by default.
    delay_steps : int, optional
        Extra whole steps between reading the outputs and applying the command.

    Returns
    -------
    TrackerGains
        Gains plus what they were designed for.

    Raises
    ------
    ValueError
        A non-positive or non-finite lag, step or speed, a bad delay, or floors that
        no weight meets. A `SpecNotMetWarning` says a loop was slowed to meet them.
    """
    spec = DesignSpec() if spec is None else spec
    for name, value in (
        ("tau_phi_s", tau_phi_s),
        ("tau_theta_s", tau_theta_s),
        ("step_s", step_s),
        ("speed_mps", speed_mps),
    ):
        check_positive(name, value)
    check_delay_steps(delay_steps)
    d = delay_steps
    a = G / speed_mps
    hl = _augment(
        _heading_plant(tau_phi_s, speed_mps), step_s, d, d, spec.heading_integral_time_s is not None
    )
    fl = _augment(
        _flight_path_plant(tau_theta_s), step_s, d, d, spec.flight_path_integral_time_s is not None
    )
    q_psi = 1.0 / (a * spec.heading_time_constant_s) ** 2
    q_gamma = (tau_theta_s / spec.flight_path_time_constant_s) ** 2
    Kh, _ = _design_loop("heading", hl, q_psi, spec.heading_integral_time_s, 0.0, spec)
    Kg, _ = _design_loop("flight_path", fl, q_gamma, spec.flight_path_integral_time_s, 1.0, spec)
    ih = 1 if hl.integral else 0
    ig = 1 if fl.integral else 0
    return TrackerGains(
        k_psi=float(Kh[0]),
        k_bank=float(Kh[1]),
        k_psi_int=float(Kh[2]) if ih else 0.0,
        k_bank_delay=tuple(float(k) for k in Kh[2 + ih :]),
        k_gamma=float(Kg[0]),
        k_gamma_int=float(Kg[1]) if ig else 0.0,
        k_pitch_delay=tuple(float(k) for k in Kg[1 + ig :]),
        tau_phi_s=float(tau_phi_s),
        tau_theta_s=float(tau_theta_s),
        step_s=float(step_s),
        speed_mps=float(speed_mps),
        delay_steps=int(d),
        spec=spec,
    )


# --------------------------------------------------------------------------------------
# Checks
