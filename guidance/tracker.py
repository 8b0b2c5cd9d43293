"""Bank/pitch tracking law: desired direction in, ``(phi_com, theta_com)`` out.

The stepped master calls `Tracker.command` once per communication step ``h`` with the
outputs it read at ``t_k``; the command is then held over ``[t_k, t_k + h)``. The gains
come from `guidance.design.design_gains`, which models exactly that timing.

Symbols (SI; docs/method.md)
-----------------------------------
psi, psi_ref       heading and its reference, rad, from +x counter-clockwise
gamma_ref          flight-path reference, rad (elevation of the desired direction)
theta              flight-path angle, rad;  phi  bank angle, rad
V_H                horizontal speed, m/s;   g  gravity (`guidance.design.G`)
e_psi              ``wrap(psi - psi_ref)`` in (-pi, pi];  e_gamma = theta - gamma_ref
w, w_ff            ``tan(phi)`` and the feed-forward ``psi_ref_rate * V_H / g``
s                  gain schedule ``V_H / speed_mps`` of the heading-error gains
z_psi, z_gamma     integrated errors, rad s (only if the gains have integral action)
p_j, q_j           the bank-tangent and pitch commands applied ``j`` steps ago

Law
---
Heading (coordinated turn ``psi' = g tan(phi) / V_H``), in turn-rate-equivalent bank::

    u = w_ff - k_psi s e_psi - k_bank (w - w_ff) - k_psi_int s z_psi
        - sum_j k_bank_delay[j] (p_j - w_ff)
    phi_com = clamp(atan(u), +-bank_limit)

Flight path (pitch command through the lag ``tau_theta``)::

    u = gamma_ref + tau_theta gamma_ref_rate - k_gamma e_gamma - k_gamma_int z_gamma
        - sum_j k_pitch_delay[j] (q_j - gamma_ff)
    theta_com = clamp(u, +-pitch_limit)

Anti-windup: an integrator is not advanced in a step whose command is clamped and
whose increment would push it further into the limit (conditional integration).

Reference path (from guidance to the loops)
-------------------------------------------
Guidance updates its direction at a lower rate (10-50 Hz, or when a data-link report
arrives) and the master holds it in between, so the raw reference is a staircase whose
steps may be a few hundredths of a degree (a re-plan from a slightly different state)
or tens of degrees (a target that pops up). A step is flown by the designed feedback
loop (its step response is the design's: no feed-forward pulse). The feed-forward rate
is a smoothed estimate ``w_hat`` of the reference's own rate, which only a sustained
rotation sets::

    w_hat <- w_hat + (w_raw - w_hat) h / T_w          (clamped to +-r_max)
    psi_ref used = psi_ref + w_hat n h  while the reference rotates

``w_raw = delta / (n h)`` when a change of ``delta`` comes ``n`` steps after the
previous one, ``n h <= rate_window_s``, the same way as that one (a rotation, not a
wobble) and at a plausible rate (a turn within ``r_max``); else the change is a step,
and ``w_raw`` is 0 from ``rate_window_s`` after the last change on. ``T_w =
max(REFERENCE_TIME_MIN_S, tau_phi)`` (heading) or ``max(REFERENCE_TIME_MIN_S,
tau_theta)`` (flight path); ``r_max = g tan(bank_limit) / V_H`` for heading (the
fastest coordinated turn), ``g / V_H`` for flight path (one g of pull-up). A steadily
rotating reference (a grazing direction sliding along the ellipsoid) is followed
without lag once ``w_hat`` has found its rate; a one-update wobble of the direction, or
a new data-link report, gives no feed-forward at all, so a small change of direction
gives a bank command of the size of the turn it asks for (the feedback's), where the
staircase's raw differences gave pulses of tens of degrees. ``command_angles`` with
explicit rates bypasses the estimate (the caller then owns the reference path).
"""

from __future__ import annotations

import math

from guidance.gains import G, TrackerGains

__all__ = [
    "REFERENCE_TIME_MIN_S",
    "TRACKER_CONSTANTS",
    "TRACKER_STATE",
    "Tracker",
    "reference_angles",
    "reference_time_constants",
    "wrap_angle",
]

_TWO_PI = 2.0 * math.pi
_MIN_SPEED = 1e-6  # m/s: below this the heading loop is left without gain
REFERENCE_TIME_MIN_S = 1.0  # s: the shortest time constant of the rate estimate

#: The law's constants as `Tracker.command_angles` uses them (`Tracker.law_constants`),
#: declared once: ``(name, kind)``, kind ``float``, ``int`` or ``floats`` (one value per
#: stored command, ``d`` of them). The compiled copy of the law (cosim.kernel) generates
#: its C struct and its ctypes view from this table.
TRACKER_CONSTANTS: tuple[tuple[str, str], ...] = (
    ("g", "float"),  # gravity, m/s^2
    ("h", "float"),  # the step the gains were designed for, s
    ("bank_lim", "float"),  # rad
    ("tan_bank_lim", "float"),
    ("pitch_lim", "float"),  # rad
    ("tau_theta", "float"),  # s
    ("k_psi", "float"),  # heading-error gain per unit V_H
    ("k_psi_int", "float"),  # its integral gain per unit V_H
    ("k_bank", "float"),
    ("k_gamma", "float"),
    ("k_gamma_int", "float"),
    ("wn_psi", "float"),  # the rate estimate's bandwidths, rad/s
    ("wn_gamma", "float"),
    ("min_speed", "float"),  # m/s
    ("d", "int"),  # stored commands
    ("window_steps", "int"),  # the rate estimate's window, steps
    ("k_bank_d", "floats"),  # the stored commands' gains
    ("k_pitch_d", "floats"),
)

#: The tracker's state, declared once, in the order `Tracker.snapshot` returns it (kinds
#: as `TRACKER_CONSTANTS`', and ``bool``); the compiled law's state struct is generated
#: from it.
TRACKER_STATE: tuple[tuple[str, str], ...] = (
    ("psi_int", "float"),  # integrated heading error z_psi, rad s
    ("g_int", "float"),  # integrated flight-path error z_gamma, rad s
    ("p", "floats"),  # bank tangents commanded j steps ago
    ("q", "floats"),  # pitch commands j steps ago, rad
    ("started", "bool"),  # a reference has been seen
    ("psi_last", "float"),  # the raw references last seen, rad
    ("gamma_last", "float"),
    ("psi_raw", "float"),  # the staircase's rates, rad/s
    ("gamma_raw", "float"),
    ("psi_d", "float"),  # the last changes (0 after a pause), rad
    ("gamma_d", "float"),
    ("psi_w", "float"),  # their low-passed estimates w_hat, rad/s
    ("gamma_w", "float"),
    ("n_since", "int"),  # steps since the reference last changed
    ("shape", "bool"),  # the rate estimate feeds forward (`shape_reference`)
)
_STATE_SLOTS = tuple("_" + name for name, _ in TRACKER_STATE)
_LISTS = tuple(i for i, (_, kind) in enumerate(TRACKER_STATE) if kind == "floats")


def reference_time_constants(gains: TrackerGains) -> tuple[float, float]:
    """``(T_w heading, T_w flight path)``, s: the rate estimate's low-pass for ``gains``."""
    return (
        max(REFERENCE_TIME_MIN_S, float(gains.tau_phi_s)),
        max(REFERENCE_TIME_MIN_S, float(gains.tau_theta_s)),
    )


def reference_angles(direction) -> tuple[float | None, float]:
    """``(psi_ref, gamma_ref)``, rad, of a direction (any length > 0) as `Tracker.command`
    takes them; ``psi_ref`` is None for a vertical direction (the tracker then keeps its
    previous heading reference)."""
    dx, dy, dz = direction
    h2 = dx * dx + dy * dy
    # sqrt of the sum, not math.hypot (CPython's own algorithm): the step kernel
    # (cosim/kernel/stepper.c) computes the same bits for the directions it decides
    horiz = math.sqrt(h2) if 1e-280 < h2 < 1e280 else math.hypot(dx, dy)
    psi_ref = math.atan2(dy, dx) if horiz > 0.0 else None
    return psi_ref, math.atan2(dz, horiz)


def wrap_angle(angle: float) -> float:
    """Wrap an angle to (-pi, pi], rad."""
    wrapped = math.fmod(angle + math.pi, _TWO_PI)
    if wrapped <= 0.0:
        wrapped += _TWO_PI
    return wrapped - math.pi


class Tracker:
    """Bank/pitch command law for one UAV.

    Parameters
    ----------
    gains : TrackerGains
        Designed gains (`guidance.design.design_gains`); ``gains.step_s`` must be the
        master's communication step.
    bank_limit_rad : float
        Limit on ``|phi_com|``, rad, in (0, pi/2).
    pitch_limit_rad : float
        Limit on ``|theta_com|`` and on the flight-path reference, rad, in (0, pi/2).
    shape_reference : bool, optional
        Estimate the reference rate for the feed-forward (module notes). Default
        True; False gives the raw reference with zero feed-forward.
    rate_window_s : float, optional
        Longest interval between two reference changes that still counts as a
        rotating reference for ``w_hat``, s; at least one step. Default 0.25 s
        (guidance at 4 Hz or faster); 0 turns the rate estimate off.
    """

    __slots__ = (
        "_bank_lim",
        "_d",
        "_g_int",
        "_gamma_d",
        "_gamma_last",
        "_gamma_raw",
        "_gamma_w",
        "_h",
        "_has_mem",
        "_k_bank",
        "_k_bank_d",
        "_k_gamma",
        "_k_gamma_int",
        "_k_pitch_d",
        "_k_psi",
        "_k_psi_int",
        "_n_since",
        "_p",
        "_pitch_lim",
        "_psi_d",
        "_psi_int",
        "_psi_last",
        "_psi_raw",
        "_psi_w",
        "_q",
        "_shape",
        "_started",
        "_tan_bank_lim",
        "_tau_theta",
        "_window_steps",
        "_wn_gamma",
        "_wn_psi",
        "gains",
    )

    def __init__(
        self,
        gains: TrackerGains,
        bank_limit_rad: float,
        pitch_limit_rad: float,
        *,
        shape_reference: bool = True,
        rate_window_s: float = 0.25,
    ) -> None:
        for name, value in (
            ("bank_limit_rad", bank_limit_rad),
            ("pitch_limit_rad", pitch_limit_rad),
        ):
            if not (isinstance(value, int | float) and 0.0 < value < 0.5 * math.pi):
                raise ValueError(f"{name} must be in (0, pi/2) rad, got {value!r}")
        self.gains = gains
        self._bank_lim = float(bank_limit_rad)
        self._tan_bank_lim = math.tan(self._bank_lim)
        self._pitch_lim = float(pitch_limit_rad)
        self._h = float(gains.step_s)
        self._tau_theta = float(gains.tau_theta_s)
        # Heading-error gains per unit V_H (the schedule s = V_H / speed_mps).
        self._k_psi = float(gains.k_psi) / gains.speed_mps
        self._k_psi_int = float(gains.k_psi_int) / gains.speed_mps
        self._k_bank = float(gains.k_bank)
        self._k_gamma = float(gains.k_gamma)
        self._k_gamma_int = float(gains.k_gamma_int)
        self._k_bank_d = tuple(float(k) for k in gains.k_bank_delay)
        self._k_pitch_d = tuple(float(k) for k in gains.k_pitch_delay)
        self._d = len(self._k_bank_d)
        self._has_mem = self._d > 0
        if not (isinstance(rate_window_s, int | float) and rate_window_s >= 0.0):
            raise ValueError(f"rate_window_s must be >= 0 s, got {rate_window_s!r}")
        # whole steps; at least one when on, as a master cannot update faster than h
        self._window_steps = (
            max(1, math.floor(rate_window_s / self._h + 1e-9)) if rate_window_s > 0 else 0
        )
        t_psi, t_gamma = reference_time_constants(gains)
        self._wn_psi = 1.0 / t_psi
        self._wn_gamma = 1.0 / t_gamma
        self._shape = bool(shape_reference)
        self._p = [0.0] * self._d
        self._q = [0.0] * self._d
        self.reset()

    @property
    def shape_reference(self) -> bool:
        """Whether the feed-forward uses the rate estimate w_hat (module notes). Set it
        False to track the raw reference with zero feed-forward (the loops alone); set
        it True again and the reference history restarts (w_hat from 0) at the next
        command."""
        return self._shape

    @shape_reference.setter
    def shape_reference(self, on: bool) -> None:
        on = bool(on)
        if on and not self._shape:
            self.restart_reference()
        self._shape = on

    def restart_reference(self) -> None:
        """Forget the reference history only (not integrators or stored commands): the
        rate estimate starts again from 0 at the next command."""
        self._started = False
        self._psi_last = self._gamma_last = 0.0  # the raw references last seen
        self._psi_raw = self._gamma_raw = 0.0  # the staircase's rates, rad/s
        self._psi_d = self._gamma_d = 0.0  # the last changes (0 after a pause), rad
        self._psi_w = self._gamma_w = 0.0  # their low-passed estimates w_hat, rad/s
        self._n_since = 0

    def reset(self) -> None:
        """Forget integrators, stored commands and the reference history."""
        self._psi_int = 0.0
        self._g_int = 0.0
        for j in range(self._d):
            self._p[j] = 0.0
            self._q[j] = 0.0
        self.restart_reference()

    def snapshot(self) -> tuple:
        """The tracker's whole state as plain values, in `TRACKER_STATE`'s order
        (integrators, stored commands, the reference history, its rate estimate w_hat and
        the shape flag): `restore` it into this tracker or into another with the same
        gains and limits, and the commands that follow are the same, bit for bit. Cheap
        (one tuple); what a fly-ahead copies (cosim.lookahead.verify)."""
        state = [getattr(self, name) for name in _STATE_SLOTS]
        for i in _LISTS:
            state[i] = tuple(state[i])
        return tuple(state)

    def restore(self, state: tuple) -> None:
        """Set the state `snapshot` returned (of a tracker with the same gains)."""
        for i in _LISTS:
            if len(state[i]) != self._d:
                raise ValueError(
                    f"the state has {len(state[i])} stored commands, this tracker's gains {self._d}"
                )
        for i, (name, value) in enumerate(zip(_STATE_SLOTS, state, strict=True)):
            if i in _LISTS:
                getattr(self, name)[:] = value
            else:
                setattr(self, name, value)

    def copy(self) -> Tracker:
        """A new tracker with the same gains, limits, options and state."""
        other = Tracker.__new__(Tracker)
        for name in Tracker.__slots__:
            value = getattr(self, name)
            setattr(other, name, list(value) if isinstance(value, list) else value)
        return other

    def prime(self, phi_com: float, theta_com: float) -> None:
        """Take ``(phi_com, theta_com)``, rad, as the commands already sent in every
        stored step: the delay memory of gains with ``delay_steps > 0`` (a master that
        applies the commands a step late flies these until the first new one arrives).
        Without delay memory it changes nothing."""
        u = math.tan(max(-self._bank_lim, min(self._bank_lim, float(phi_com))))
        v = max(-self._pitch_lim, min(self._pitch_lim, float(theta_com)))
        for j in range(self._d):
            self._p[j] = u
            self._q[j] = v

    def command(
        self, direction, psi: float, theta: float, phi: float, V_H: float
    ) -> tuple[float, float]:
        """Return ``(phi_com, theta_com)``, rad, to fly along ``direction``.

        Parameters
        ----------
        direction : sequence of 3 floats
            Desired direction in ENU (x east, y north, z up); any length > 0. A vertical
            direction keeps the previous heading reference.
        psi, theta, phi : float
            Own heading, flight-path angle and bank, rad.
        V_H : float
            Own horizontal speed, m/s.
        """
        psi_ref, gamma_ref = reference_angles(direction)
        if psi_ref is None:  # vertical
            psi_ref = self._psi_last if self._started else psi
        return self.command_angles(psi_ref, gamma_ref, psi, theta, phi, V_H)

    def law_constants(self) -> dict[str, object]:
        """The constants of the law as `command_angles` uses them, by the names and in
        the order of `TRACKER_CONSTANTS` (gains per unit V_H, limits, the rate
        estimate's window and bandwidths): what a compiled copy of the law needs
        (cosim.kernel, which checks itself against this class)."""
        fixed = {"g": G, "min_speed": _MIN_SPEED}
        return {
            name: fixed[name] if name in fixed else getattr(self, "_" + name)
            for name, _ in TRACKER_CONSTANTS
        }

    def command_angles(
        self,
        psi_ref: float,
        gamma_ref: float,
        psi: float,
        theta: float,
        phi: float,
        V_H: float,
        psi_ref_rate: float | None = None,
        gamma_ref_rate: float | None = None,
    ) -> tuple[float, float]:
        """Return ``(phi_com, theta_com)``, rad, for a heading and flight-path reference.

        Parameters
        ----------
        psi_ref, gamma_ref : float
            Heading and flight-path references, rad.
        psi, theta, phi : float
            Own heading, flight-path angle and bank, rad.
        V_H : float
            Own horizontal speed, m/s.
        psi_ref_rate, gamma_ref_rate : float or None
            Reference rates, rad/s, for the feed-forward. ``None``: estimated from
            successive references (module docstring); given, they are used as they are.
        """
        if V_H < _MIN_SPEED:
            V_H = _MIN_SPEED
        pitch_lim = self._pitch_lim
        if gamma_ref > pitch_lim:
            gamma_ref = pitch_lim
        elif gamma_ref < -pitch_lim:
            gamma_ref = -pitch_lim

        # Reference path: explicit rates as given, else the shaped reference.
        if psi_ref_rate is None or gamma_ref_rate is None:
            r_max = G * self._tan_bank_lim / V_H
            g_max = G / V_H
            if not self._started:
                self._started = True
                self._psi_last, self._gamma_last = psi_ref, gamma_ref
            elif psi_ref != self._psi_last or gamma_ref != self._gamma_last:
                n = self._n_since + 1
                d_psi = wrap_angle(psi_ref - self._psi_last)
                d_gam = gamma_ref - self._gamma_last
                raw_psi = raw_gam = 0.0
                if n <= self._window_steps:
                    # a rotation: a second change within the window, the same way
                    if d_psi * self._psi_d > 0.0:
                        raw_psi = d_psi / (n * self._h)
                    if d_gam * self._gamma_d > 0.0:
                        raw_gam = d_gam / (n * self._h)
                    if abs(raw_psi) > r_max:  # faster than any turn: a step
                        raw_psi = 0.0
                    if abs(raw_gam) > g_max:
                        raw_gam = 0.0
                else:
                    d_psi = d_gam = 0.0  # after a pause, a change is a step
                self._psi_d, self._gamma_d = d_psi, d_gam
                self._psi_raw, self._gamma_raw = raw_psi, raw_gam
                self._psi_last, self._gamma_last = psi_ref, gamma_ref
                self._n_since = 0
            else:
                self._n_since += 1
                if self._n_since > self._window_steps:
                    self._psi_raw = self._gamma_raw = 0.0
                    self._psi_d = self._gamma_d = 0.0
            if self._shape:
                held = self._n_since * self._h
                h = self._h
                self._psi_w += (self._psi_raw - self._psi_w) * (h * self._wn_psi)
                self._gamma_w += (self._gamma_raw - self._gamma_w) * (h * self._wn_gamma)
                w_psi = max(-r_max, min(r_max, self._psi_w))
                w_gam = max(-g_max, min(g_max, self._gamma_w))
                if self._psi_raw:
                    psi_ref = self._psi_last + w_psi * held
                if self._gamma_raw:
                    gamma_ref = max(-pitch_lim, min(pitch_lim, self._gamma_last + w_gam * held))
                if psi_ref_rate is None:
                    psi_ref_rate = w_psi
                if gamma_ref_rate is None:
                    gamma_ref_rate = w_gam
            else:
                if psi_ref_rate is None:
                    psi_ref_rate = 0.0
                if gamma_ref_rate is None:
                    gamma_ref_rate = 0.0

        # Heading loop, in w = tan(phi) units.
        tan_lim = self._tan_bank_lim
        w_ff = psi_ref_rate * V_H / G
        if w_ff > tan_lim:
            w_ff = tan_lim
        elif w_ff < -tan_lim:
            w_ff = -tan_lim
        e_psi = wrap_angle(psi - psi_ref)
        k_psi = self._k_psi * V_H
        u = w_ff - k_psi * e_psi - self._k_bank * (math.tan(phi) - w_ff)
        k_int = self._k_psi_int * V_H
        if k_int != 0.0:
            u -= k_int * self._psi_int
        if self._has_mem:
            p = self._p
            for j, k in enumerate(self._k_bank_d):
                u -= k * (p[j] - w_ff)
        if u > tan_lim:
            u_sat = tan_lim
        elif u < -tan_lim:
            u_sat = -tan_lim
        else:
            u_sat = u
        if k_int != 0.0:
            dz = self._h * e_psi
            # Skip the step if it would drive a clamped command further into the limit.
            if u_sat == u or (u > u_sat) == (k_int * dz > 0.0):
                self._psi_int += dz
        phi_com = math.atan(u_sat)

        # Flight-path loop.
        g_ff = gamma_ref + self._tau_theta * gamma_ref_rate
        e_gam = theta - gamma_ref
        v = g_ff - self._k_gamma * e_gam
        k_gi = self._k_gamma_int
        if k_gi != 0.0:
            v -= k_gi * self._g_int
        if self._has_mem:
            q = self._q
            for j, k in enumerate(self._k_pitch_d):
                v -= k * (q[j] - g_ff)
        if v > pitch_lim:
            v_sat = pitch_lim
        elif v < -pitch_lim:
            v_sat = -pitch_lim
        else:
            v_sat = v
        if k_gi != 0.0:
            dz = self._h * e_gam
            if v_sat == v or (v > v_sat) == (k_gi * dz > 0.0):
                self._g_int += dz

        if self._has_mem:  # shift the stored commands: p[0] is the latest
            p = self._p
            q = self._q
            for j in range(self._d - 1, 0, -1):
                p[j] = p[j - 1]
                q[j] = q[j - 1]
            p[0] = u_sat
            q[0] = v_sat
        return phi_com, v_sat
