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
from dataclasses import asdict, dataclass, field, fields
from typing import TYPE_CHECKING

import numpy as np

# python-control is imported inside the functions that use it: it takes about 0.7 s to
# load, and the tracker and the gains-file reader, which import this module, need none of it.
if TYPE_CHECKING:
    import control

    from guidance.tracker_loops import LoopSignals, TrackerLoops

G = 9.80665  # m/s^2, standard gravity; the plant FMU's default ``g``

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


class GainsFormatError(ValueError):
    """A gains mapping has a missing or bad entry; ``key`` names it."""

    def __init__(self, key: str, message: str) -> None:
        super().__init__(f"{key}: {message}")
        self.key = key


class SpecNotMetWarning(UserWarning):
    """The design had to slow a loop down to meet the damping and margin floors."""


@dataclass(frozen=True)
class DesignSpec:
    """Physical specs the gain design aims for.

    Parameters
    ----------
    heading_time_constant_s : float
        T_psi, s. Time constant with which a small heading error decays when the bank
        actuator is fast; it sets the LQR weight on heading error (module docstring).
        With a slow bank actuator LQR makes the two heading poles a well-damped pair
        near ``1 / sqrt(tau_phi T_psi)`` rad/s instead.
    flight_path_time_constant_s : float
        T_gamma, s. Likewise for a flight-path error; the loop is never slower than
        the pitch actuator itself (``tau_theta``).
    damping_min : float
        Floor on the damping ratio of every closed-loop pole of both loops (poles
        mapped to ``s = ln(z) / h``). 0.8 keeps the linear step overshoot near 1.5 %.
    phase_margin_min_deg : float
        Floor on the phase margin of both loops, deg, broken at the plant input.
    gain_margin_min_db : float
        Floor on the gain margin of both loops, dB.
    heading_integral_time_s, flight_path_integral_time_s : float or None
        T_i, s. If set, the loop integrates its tracking error and the LQR weighs the
        integral ``z`` (rad s) by ``(1 / (c T_i))^2``: a smaller ``T_i`` removes a steady
        error (from a plant whose trim differs from the model) faster. Off by default:
        the built-in plant needs none (the heading loop is type 1, the flight-path
        loop has unit DC gain and a reference feed-forward), and an integrator makes a
        step overshoot, since its state must return to zero.
    """

    heading_time_constant_s: float = 2.0
    flight_path_time_constant_s: float = 1.0
    damping_min: float = 0.8
    phase_margin_min_deg: float = 50.0
    gain_margin_min_db: float = 8.0
    heading_integral_time_s: float | None = None
    flight_path_integral_time_s: float | None = None

    def __post_init__(self) -> None:
        for name in ("heading_time_constant_s", "flight_path_time_constant_s"):
            _check_positive(name, getattr(self, name))
        for name in ("heading_integral_time_s", "flight_path_integral_time_s"):
            value = getattr(self, name)
            if value is not None:
                _check_positive(name, value)
        if not 0.0 <= self.damping_min < 1.0:
            raise ValueError(f"damping_min must be in [0, 1), got {self.damping_min!r}")
        if not 0.0 <= self.phase_margin_min_deg < 90.0:
            raise ValueError(
                f"phase_margin_min_deg must be in [0, 90), got {self.phase_margin_min_deg!r}"
            )
        if not self.gain_margin_min_db >= 0.0:
            raise ValueError(f"gain_margin_min_db must be >= 0, got {self.gain_margin_min_db!r}")

    def to_dict(self) -> dict[str, float | None]:
        """Return the spec as a plain mapping (floats or None)."""
        return {k: (None if v is None else float(v)) for k, v in asdict(self).items()}

    @classmethod
    def from_dict(cls, data: dict) -> DesignSpec:
        """Build a spec from `to_dict` output; unknown keys raise `GainsFormatError`."""
        known = {f.name for f in fields(cls)}
        for key in data:
            if key not in known:
                raise GainsFormatError(
                    f"design_spec.{key}", f"unknown key; expected one of {sorted(known)}"
                )
        kwargs = {}
        for key, value in data.items():
            if value is None and key.endswith("integral_time_s"):
                kwargs[key] = None
            else:
                kwargs[key] = _as_float(f"design_spec.{key}", value)
        try:
            return cls(**kwargs)
        except ValueError as exc:
            raise GainsFormatError("design_spec", str(exc)) from None


@dataclass(frozen=True)
class TrackerGains:
    """Gains of the tracker and what they were designed for.

    The loop inputs are ``u = tan(phi_com)`` (heading) and ``theta_com`` (flight
    path); errors are measured minus reference (``e_psi`` wrapped to (-pi, pi]).

    Parameters
    ----------
    k_psi : float
        Bank-tangent command per rad of heading error at ``speed_mps``; the tracker
        scales it by ``V_H / speed_mps``.
    k_bank : float
        Per unit of ``tan(phi)`` deviation from the feed-forward bank.
    k_psi_int : float
        Per rad s of integrated heading error (scaled like ``k_psi``); 0 when off.
    k_bank_delay : tuple of float
        Per unit of each stored past bank command ``u_{k-1} .. u_{k-d}``.
    k_gamma : float
        Pitch command (rad) per rad of flight-path error, on top of the reference.
    k_gamma_int : float
        Per rad s of integrated flight-path error; 0 when off.
    k_pitch_delay : tuple of float
        Per rad of each stored past pitch command.
    tau_phi_s, tau_theta_s, step_s, speed_mps : float
        The plant lags, communication step and speed the gains were designed for.
    delay_steps : int
        Extra whole-step delay the design assumed.
    spec : DesignSpec
        The specs they were designed to.
    """

    k_psi: float
    k_bank: float
    k_gamma: float
    tau_phi_s: float
    tau_theta_s: float
    step_s: float
    speed_mps: float
    delay_steps: int = 0
    k_psi_int: float = 0.0
    k_gamma_int: float = 0.0
    k_bank_delay: tuple[float, ...] = ()
    k_pitch_delay: tuple[float, ...] = ()
    spec: DesignSpec = field(default_factory=DesignSpec)

    def __post_init__(self) -> None:
        for name in ("tau_phi_s", "tau_theta_s", "step_s", "speed_mps"):
            _check_positive(name, getattr(self, name))
        for name in ("k_psi", "k_bank", "k_gamma", "k_psi_int", "k_gamma_int"):
            if not math.isfinite(getattr(self, name)):
                raise ValueError(f"{name} must be finite, got {getattr(self, name)!r}")
        if isinstance(self.delay_steps, bool) or not isinstance(self.delay_steps, int):
            raise ValueError(f"delay_steps must be an int, got {self.delay_steps!r}")
        if self.delay_steps < 0:
            raise ValueError(f"delay_steps must be >= 0, got {self.delay_steps}")
        if len(self.k_bank_delay) != len(self.k_pitch_delay):
            raise ValueError("k_bank_delay and k_pitch_delay must have the same length")

    @property
    def memory_steps(self) -> int:
        """Number of past commands per loop the tracker keeps."""
        return len(self.k_bank_delay)

    def to_dict(self) -> dict:
        """Return the gains as plain floats, ints and lists (for YAML)."""
        return {
            "k_psi": float(self.k_psi),
            "k_bank": float(self.k_bank),
            "k_psi_int": float(self.k_psi_int),
            "k_bank_delay": [float(k) for k in self.k_bank_delay],
            "k_gamma": float(self.k_gamma),
            "k_gamma_int": float(self.k_gamma_int),
            "k_pitch_delay": [float(k) for k in self.k_pitch_delay],
            "tau_phi_s": float(self.tau_phi_s),
            "tau_theta_s": float(self.tau_theta_s),
            "step_s": float(self.step_s),
            "speed_mps": float(self.speed_mps),
            "delay_steps": int(self.delay_steps),
            "design_spec": self.spec.to_dict(),
        }

    @classmethod
    def from_dict(cls, data: dict) -> TrackerGains:
        """Build gains from a `to_dict` mapping.

        Raises
        ------
        GainsFormatError
            Naming the first missing, unknown or malformed key.
        """
        if not isinstance(data, dict):
            raise GainsFormatError("<top>", f"expected a mapping, got {type(data).__name__}")
        required = ("k_psi", "k_bank", "k_gamma", "tau_phi_s", "tau_theta_s", "step_s", "speed_mps")
        optional = (
            "k_psi_int",
            "k_gamma_int",
            "k_bank_delay",
            "k_pitch_delay",
            "delay_steps",
            "design_spec",
        )
        for key in data:
            if key not in required + optional:
                raise GainsFormatError(
                    key, f"unknown key; expected one of {sorted(required + optional)}"
                )
        for key in required:
            if key not in data:
                raise GainsFormatError(key, "missing")
        kw: dict = {key: _as_float(key, data[key]) for key in required}
        for key in ("k_psi_int", "k_gamma_int"):
            if key in data:
                kw[key] = _as_float(key, data[key])
        for key in ("k_bank_delay", "k_pitch_delay"):
            if key in data:
                seq = data[key]
                if not isinstance(seq, list | tuple):
                    raise GainsFormatError(key, f"expected a list of numbers, got {seq!r}")
                kw[key] = tuple(_as_float(f"{key}[{i}]", v) for i, v in enumerate(seq))
        if "delay_steps" in data:
            d = data["delay_steps"]
            if isinstance(d, bool) or not isinstance(d, int) or d < 0:
                raise GainsFormatError("delay_steps", f"expected an integer >= 0, got {d!r}")
            kw["delay_steps"] = d
        if "design_spec" in data:
            spec = data["design_spec"]
            if not isinstance(spec, dict):
                raise GainsFormatError("design_spec", f"expected a mapping, got {spec!r}")
            kw["spec"] = DesignSpec.from_dict(spec)
        try:
            return cls(**kw)
        except ValueError as exc:
            key = str(exc).split(" ", 1)[0]
            raise GainsFormatError(key, str(exc)) from None


@dataclass(frozen=True)
class LoopReport:
    """Linear analysis of one loop on its discrete model.

    The margins are those of `loop_margins` on ``loop`` (see there for how they relate
    to ``control.stability_margins``). In short: the gain margin of an undelayed loop
    sits at the Nyquist frequency ``pi / h`` (``phase_crossover_rad_s == pi / h``,
    `gain_margin_at_nyquist`), where the sampled loop transfer ``L(z = -1)`` is real
    and negative: a loop gain ``1 / |L(-1)|`` puts a closed-loop pole at ``z = -1``,
    a command alternating in sign every step. ``control.stability_margins`` and
    ``control.margin`` search crossings only for ``0 <= angle(z) < pi`` and leave that
    point out, so they return an infinite gain margin for the same loop (and their
    default method also misses crossings: pass ``method="poly", epsw=1e-6 / h``). With
    those, the phase margins and the gain margins of crossings below ``pi / h`` (loops
    with a delay) agree, as long as the polynomial method is accurate, which it is not
    for every loop with stored commands and integral action (`loop_margins`).

    Attributes
    ----------
    poles : tuple of complex
        Closed-loop poles in the z-plane.
    poles_s : tuple of complex
        Their continuous equivalents ``ln(z) / h``, 1/s (poles at z = 0, the stored
        commands of a deadbeat design, are left out).
    damping_min : float
        Smallest damping ratio among ``poles_s``.
    time_constant_s : float
        ``-1 / Re(s)`` of the slowest pole, s.
    gain_margin, gain_margin_db : float
        Gain margin (factor, dB), the Nyquist frequency included; inf if the loop
        never crosses the negative real axis.
    phase_margin_deg : float
        Phase margin, deg; inf if the loop gain never crosses 1.
    phase_crossover_rad_s, gain_crossover_rad_s : float
        Frequencies of the two margins, rad/s (nan if none); ``phase_crossover_rad_s``
        is exactly ``pi / h`` for a gain margin at the Nyquist frequency.
    stability_margin : float
        Smallest distance of the Nyquist curve from -1.
    rise_time_s, settling_time_s, overshoot_pct : float
        `control.step_info` metrics of the response to a small reference step (10-90 %
        rise, 2 % settling).
    step_info : dict
        All `control.step_info` entries.
    loop : control.StateSpace
        Loop transfer broken at the plant input (discrete, ``dt = h``), for Bode plots.
    closed_loop : control.StateSpace
        Reference to controlled angle (psi or theta), for step plots.
    """

    name: str
    poles: tuple[complex, ...]
    poles_s: tuple[complex, ...]
    damping_min: float
    time_constant_s: float
    gain_margin: float
    gain_margin_db: float
    phase_margin_deg: float
    phase_crossover_rad_s: float
    gain_crossover_rad_s: float
    stability_margin: float
    rise_time_s: float
    settling_time_s: float
    overshoot_pct: float
    step_info: dict = field(compare=False, repr=False)
    loop: control.StateSpace = field(compare=False, repr=False)
    closed_loop: control.StateSpace = field(compare=False, repr=False)

    @property
    def gain_margin_at_nyquist(self) -> bool:
        """Whether the gain margin sits at the Nyquist frequency ``pi / h``.

        Then ``control.stability_margins(self.loop)`` reports an infinite gain margin
        (it leaves ``z = -1`` out); the margin here is ``1 / |L(-1)|``.
        """
        return _is_nyquist(self.phase_crossover_rad_s, float(self.loop.dt))

    def meets(self, spec: DesignSpec) -> bool:
        """Whether this loop meets the damping and margin floors of ``spec``."""
        return (
            self.damping_min >= spec.damping_min - 1e-9
            and self.phase_margin_deg >= spec.phase_margin_min_deg
            and self.gain_margin_db >= spec.gain_margin_min_db
        )


@dataclass(frozen=True)
class DesignReport:
    """Linear analysis of a gain set on a plant (both loops)."""

    heading: LoopReport
    flight_path: LoopReport
    tau_phi_s: float
    tau_theta_s: float
    step_s: float
    speed_mps: float
    delay_steps: int

    def meets(self, spec: DesignSpec) -> bool:
        """Whether both loops meet the damping and margin floors of ``spec``."""
        return self.heading.meets(spec) and self.flight_path.meets(spec)

    def rows(self) -> list[dict[str, float | str]]:
        """One plain mapping per loop: the numbers a table or a YAML report shows.

        ``phase_crossover_rad_s`` is the frequency of ``gain_margin_db``; where it equals
        the Nyquist frequency ``pi / step_s`` (the undelayed loops), python-control's
        ``stability_margins``/``margin`` report an infinite gain margin instead
        (`LoopReport`, `loop_margins`).
        """
        out = []
        for r in (self.heading, self.flight_path):
            out.append(
                {
                    "loop": r.name,
                    "gain_margin_db": float(r.gain_margin_db),
                    "phase_crossover_rad_s": float(r.phase_crossover_rad_s),
                    "phase_margin_deg": float(r.phase_margin_deg),
                    "gain_crossover_rad_s": float(r.gain_crossover_rad_s),
                    "damping_min": float(r.damping_min),
                    "time_constant_s": float(r.time_constant_s),
                    "rise_time_s": float(r.rise_time_s),
                    "settling_time_s": float(r.settling_time_s),
                    "overshoot_pct": float(r.overshoot_pct),
                }
            )
        return out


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


@dataclass(frozen=True)
class LoopMargins:
    """Margins of a discrete loop transfer, as `loop_margins` finds them.

    Attributes
    ----------
    gain_margin, gain_margin_db : float
        Gain margin (factor, dB) closest to 0 dB, the Nyquist frequency included; inf
        if none. Below 1 (negative dB) it is a margin against a gain *decrease*.
    phase_margin_deg : float
        Phase margin closest to 0 deg, deg; inf if the loop gain never crosses 1.
    stability_margin : float
        Smallest distance of the Nyquist curve from -1.
    phase_crossover_rad_s, gain_crossover_rad_s : float
        Frequencies of the two margins, rad/s (nan if none).
    nyquist_rad_s : float
        ``pi / h``.
    """

    gain_margin: float
    gain_margin_db: float
    phase_margin_deg: float
    stability_margin: float
    phase_crossover_rad_s: float
    gain_crossover_rad_s: float
    nyquist_rad_s: float

    @property
    def gain_margin_at_nyquist(self) -> bool:
        """Whether the gain margin sits at ``pi / h``, which python-control leaves out."""
        return _is_nyquist(self.phase_crossover_rad_s, math.pi / self.nyquist_rad_s)


def _is_nyquist(omega_rad_s: float, step_s: float) -> bool:
    """Whether ``omega_rad_s`` is the Nyquist frequency ``pi / step_s`` (to 1e-9)."""
    nyquist = math.pi / step_s
    return bool(math.isfinite(omega_rad_s) and abs(omega_rad_s - nyquist) <= 1e-9 * nyquist)


_GRID_POINTS = 4000  # log-spaced frequencies from 1e-6 / h to pi / h (0.4 % apart)


def loop_margins(open_loop: control.LTI) -> LoopMargins:
    """Gain, phase and stability margins of a discrete SISO loop transfer.

    ``open_loop`` is the loop broken at one point, negative feedback assumed (the
    closed loop is ``1 / (1 + L)``): `LoopReport.loop`, or ``open_loop`` of a
    `guidance.tracker_loops.TrackerLoop`. These are the margins `analyze_gains` reports.

    Method: the frequency response ``L(exp(j w h))`` is evaluated from the state-space
    model on ``w`` log-spaced from ``1e-6 / h`` to the Nyquist frequency ``pi / h``;
    every sign change of ``|L| - 1`` (gain crossover) and of ``Im L`` with ``Re L < 0``
    (phase crossover) is refined by bracketing, the point ``z = -1`` is added, and the
    margins closest to 0 dB and 0 deg are returned. A phase crossing counts only if
    scaling the loop gain through it changes the closed-loop stability.

    How they relate to ``control.stability_margins(open_loop)`` (python-control 0.10):

    - ``method``: its default ``'best'`` falls back (with a ``UserWarning``) to
      interpolated frequency data whenever the numerator coefficients are much smaller
      than the denominator's -- which they are for any loop sampled fast compared with
      its crossover (``L ~ h``) -- on a grid that starts a decade below the slowest
      pole or zero other than ``z = 1`` and stops short of ``pi / h``. It then misses
      crossings: the heading loop for ``tau_phi = 0.2 s, h = 0.01 s`` gets an infinite
      phase margin for a real 89.6 deg. Pass ``method="poly"``.
    - ``epsw``: the type-1 heading loop has a pole at ``z = 1``; without a lower
      frequency bound the polynomial method returns a crossing at DC (a gain margin of
      about 0, and a divide-by-zero warning). Pass ``epsw=1e-6 / h``, the bound here.
    - the Nyquist frequency: python-control keeps real-axis crossings only for
      ``0 <= angle(z) < pi``, so ``z = -1`` (``omega = pi / h``) is never a phase
      crossover. ``L(-1)`` of a real-coefficient loop is real; if it is negative, the
      Nyquist curve crosses the negative real axis there, and a gain ``1 / |L(-1)|``
      puts a closed-loop pole at ``z = -1``. That crossing is counted here: it is the
      only one, and so the gain margin, of every undelayed tracker loop (about 50 to 66
      dB at ``h = 0.01 s``), where python-control reports inf. This is a difference
      of definition, not of accuracy.
    - accuracy: the polynomial method finds the crossings as roots of polynomials in
      ``z`` built from the transfer function's coefficients. With the pole at ``z = 1``,
      an integrator's, and the stored commands' poles at ``z = 0`` those roots cluster,
      and a gain crossover near ``z = 1`` can come out off the unit circle (dropped) or
      displaced: with delay steps and integral action it misreports the phase margin by
      up to about 20 deg, and finds phase crossings near DC that are not margins.

    So ``control.stability_margins(open_loop, method="poly", epsw=1e-6 / h)`` gives
    these phase and gain margins for the undelayed loops without integral action
    (to 1e-6), except that its gain margin is inf where
    `LoopMargins.gain_margin_at_nyquist`.

    Raises
    ------
    ValueError
        ``open_loop`` is not a discrete SISO system with a numeric step.
    """
    import control
    from scipy import optimize

    dt = open_loop.dt
    if isinstance(dt, bool) or not isinstance(dt, int | float) or not dt > 0:
        raise ValueError(f"open_loop must be discrete with a step dt > 0, got dt={dt!r}")
    if open_loop.ninputs != 1 or open_loop.noutputs != 1:
        raise ValueError("open_loop must have one input and one output")
    h = float(dt)
    ss = control.ss(open_loop)
    A, B, C, D = (np.asarray(m, dtype=float) for m in (ss.A, ss.B, ss.C, ss.D))
    nyquist = math.pi / h
    w = np.geomspace(1e-6 / h, nyquist, _GRID_POINTS)[:-1]  # pi / h on its own below
    L = _siso_response(A, B, C, D, h, w)

    def at(x: float) -> complex:
        return complex(_siso_response(A, B, C, D, h, np.array([x]))[0])

    wgcs = _sign_changes(lambda x: abs(at(x)) - 1.0, w, np.abs(L) - 1.0)
    wpcs = _sign_changes(lambda x: at(x).imag, w, L.imag)
    cands = [(1.0 / abs(v.real), x) for x in wpcs if (v := at(x)).real < 0.0]
    at_nyquist = at(nyquist)
    if at_nyquist.real < 0.0:
        cands.append((1.0 / abs(at_nyquist.real), nyquist))

    def stable(c: float) -> bool:
        # u = -c y closes the loop: A - B c (1 + c D)^-1 C
        closed = A - (c / (1.0 + c * D[0, 0])) * (B @ C)
        return bool(np.max(np.abs(np.linalg.eigvals(closed))) < 1.0)

    genuine = [
        (g, x)
        for g, x in cands
        if math.isfinite(g) and g > 0.0 and stable(g * (1.0 - 1e-3)) != stable(g * (1.0 + 1e-3))
    ]
    if genuine:
        gm, wpc = min(genuine, key=lambda gw: abs(math.log(gw[0])))
    else:
        gm, wpc = math.inf, math.nan
    pms = [(float(np.remainder(math.degrees(np.angle(at(x))), 360.0) - 180.0), x) for x in wgcs]
    if pms:
        pm, wgc = min(pms, key=lambda pw: abs(pw[0]))
    else:
        pm, wgc = math.inf, math.nan
    dist = np.abs(1.0 + np.append(L, at_nyquist))
    k = int(np.argmin(dist))
    sm = float(dist[k])
    if 0 < k < w.size - 1:
        res = optimize.minimize_scalar(
            lambda x: abs(1.0 + at(x)), bounds=(w[k - 1], w[k + 1]), method="bounded"
        )
        sm = min(sm, float(res.fun))
    return LoopMargins(
        gain_margin=gm,
        gain_margin_db=20.0 * math.log10(gm) if gm > 0 else -math.inf,
        phase_margin_deg=pm,
        stability_margin=sm,
        phase_crossover_rad_s=wpc,
        gain_crossover_rad_s=wgc,
        nyquist_rad_s=nyquist,
    )


def _siso_response(
    A: np.ndarray, B: np.ndarray, C: np.ndarray, D: np.ndarray, h: float, w: np.ndarray
) -> np.ndarray:
    """``C (zI - A)^-1 B + D`` at ``z = exp(j w h)`` for every ``w``."""
    z = np.exp(1j * w * h)
    if A.shape[0] == 0:
        return np.full(w.shape, complex(D[0, 0]))
    lhs = z[:, None, None] * np.eye(A.shape[0]) - A
    rhs = np.broadcast_to(B.astype(complex), (w.size, *B.shape))
    return (C @ np.linalg.solve(lhs, rhs))[:, 0, 0] + D[0, 0]


def _sign_changes(f, x: np.ndarray, values: np.ndarray) -> list[float]:
    """The roots of ``f`` between grid points where ``values`` changes sign, refined."""
    from scipy import optimize

    sign = np.sign(values)
    roots = [float(x[i]) for i in np.nonzero(sign == 0.0)[0]]
    for i in np.nonzero(sign[:-1] * sign[1:] < 0.0)[0]:
        roots.append(optimize.brentq(f, x[i], x[i + 1], xtol=1e-13 * x[i + 1], rtol=1e-15))
    return sorted(roots)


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
        _check_positive(name, value)
    _check_delay(delay_steps)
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
    from guidance.tracker_loops import (
        FLIGHT_PATH_SIGNALS,
        HEADING_SIGNALS,
        TrackerLoop,
        TrackerLoops,
        tracker_reference,
    )

    V = gains.speed_mps if speed_mps is None else speed_mps
    tau_phi = gains.tau_phi_s if tau_phi_s is None else tau_phi_s
    tau_theta = gains.tau_theta_s if tau_theta_s is None else tau_theta_s
    d = gains.delay_steps if delay_steps is None else delay_steps
    for name, value in (("speed_mps", V), ("tau_phi_s", tau_phi), ("tau_theta_s", tau_theta)):
        _check_positive(name, value)
    _check_delay(d)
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
        tracker_reference(HEADING_SIGNALS, h, rate_estimate=rate_estimate),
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
        tracker_reference(FLIGHT_PATH_SIGNALS, h, rate_estimate=rate_estimate),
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
        _check_positive(name, value)
    _check_delay(delay_steps)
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


def _check_positive(name: str, value: object) -> None:
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
        raise ValueError(f"{name} must be a number, got {value!r}")
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def _check_delay(delay_steps: object) -> None:
    if isinstance(delay_steps, bool) or not isinstance(delay_steps, int | np.integer):
        raise ValueError(f"delay_steps must be an int >= 0, got {delay_steps!r}")
    if delay_steps < 0:
        raise ValueError(f"delay_steps must be an int >= 0, got {delay_steps!r}")


def _as_float(key: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise GainsFormatError(key, f"expected a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise GainsFormatError(key, f"expected a finite number, got {value!r}")
    return value
