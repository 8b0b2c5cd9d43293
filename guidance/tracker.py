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

Reference rate (turn-rate feed-forward)
---------------------------------------
`Tracker.command_angles` takes ``psi_ref_rate`` and ``gamma_ref_rate`` from the master
when it knows them. Otherwise (``None``, and always in `Tracker.command`) the tracker
estimates them from successive references: guidance updates its direction at a lower
rate (10-50 Hz) and the master holds it in between, so a reference *change* after
``n`` steps gives the rate ``delta / (n h)``. It is used, and the reference is
extrapolated with it, for as many steps as that interval lasted; then, if no new change
came, both fall back to the last reference and zero rate. A change is taken as a step
rather than a rotation if it came more than ``rate_window_s`` after the previous one,
or implies a heading rate beyond ``g tan(bank_limit) / V_H`` (or a flight-path rate
beyond ``g / V_H``, one g of pull-up).
"""

from __future__ import annotations

import math

from guidance.design import G, TrackerGains

__all__ = ["Tracker", "wrap_angle"]

_TWO_PI = 2.0 * math.pi
_MIN_SPEED = 1e-6  # m/s: below this the heading loop is left without gain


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
    rate_window_s : float, optional
        Longest interval between two reference changes that still counts as a
        rotating reference, s (module docstring); at least one step. Default 0.25 s
        (guidance at 4 Hz or faster); 0 turns the estimation off.
    """

    __slots__ = (
        "_bank_lim",
        "_d",
        "_g_int",
        "_gamma_a",
        "_gamma_rate",
        "_h",
        "_has_mem",
        "_interval",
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
        "_psi_a",
        "_psi_int",
        "_psi_rate",
        "_q",
        "_started",
        "_tan_bank_lim",
        "_tau_theta",
        "_window_steps",
        "gains",
    )

    def __init__(
        self,
        gains: TrackerGains,
        bank_limit_rad: float,
        pitch_limit_rad: float,
        *,
        rate_window_s: float = 0.25,
    ) -> None:
        for name, value in (
            ("bank_limit_rad", bank_limit_rad),
            ("pitch_limit_rad", pitch_limit_rad),
        ):
            if not (isinstance(value, int | float) and 0.0 < value < 0.5 * math.pi):
                raise ValueError(f"{name} must be in (0, pi/2) rad, got {value!r}")
        if not (isinstance(rate_window_s, int | float) and rate_window_s >= 0.0):
            raise ValueError(f"rate_window_s must be >= 0 s, got {rate_window_s!r}")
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
        # whole steps; at least one when on, as a master cannot update faster than h
        self._window_steps = (
            max(1, math.floor(rate_window_s / self._h + 1e-9)) if rate_window_s > 0 else 0
        )
        self._p = [0.0] * self._d
        self._q = [0.0] * self._d
        self.reset()

    def reset(self) -> None:
        """Forget integrators, stored commands and the reference history."""
        self._psi_int = 0.0
        self._g_int = 0.0
        for j in range(self._d):
            self._p[j] = 0.0
            self._q[j] = 0.0
        self._started = False
        self._psi_a = 0.0
        self._gamma_a = 0.0
        self._psi_rate = 0.0
        self._gamma_rate = 0.0
        self._n_since = 0
        self._interval = 0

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
        dx, dy, dz = direction
        horiz = math.hypot(dx, dy)
        if horiz > 0.0:
            psi_ref = math.atan2(dy, dx)
        elif self._started:
            psi_ref = self._psi_a
        else:
            psi_ref = psi
        gamma_ref = math.atan2(dz, horiz)
        return self.command_angles(psi_ref, gamma_ref, psi, theta, phi, V_H)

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

        # Reference rate: given, or estimated from the changes of the reference.
        if not self._started:
            self._started = True
            self._psi_a = psi_ref
            self._gamma_a = gamma_ref
            self._n_since = 0
            self._interval = 0
        elif psi_ref != self._psi_a or gamma_ref != self._gamma_a:
            n = self._n_since + 1
            dpsi = wrap_angle(psi_ref - self._psi_a)
            if n <= self._window_steps:
                t = n * self._h
                w_psi = dpsi / t
                w_gam = (gamma_ref - self._gamma_a) / t
                if abs(w_psi) * V_H > G * self._tan_bank_lim:
                    w_psi = 0.0
                if abs(w_gam) * V_H > G:
                    w_gam = 0.0
                self._psi_rate = w_psi
                self._gamma_rate = w_gam
                self._interval = n
            else:
                self._psi_rate = 0.0
                self._gamma_rate = 0.0
                self._interval = 0
            self._psi_a = psi_ref
            self._gamma_a = gamma_ref
            self._n_since = 0
        else:
            self._n_since += 1
        if psi_ref_rate is None:
            n = self._n_since
            if n < self._interval:
                psi_ref_rate = self._psi_rate
                psi_ref = psi_ref + psi_ref_rate * (n * self._h)
            else:
                psi_ref_rate = 0.0
        if gamma_ref_rate is None:
            n = self._n_since
            if n < self._interval:
                gamma_ref_rate = self._gamma_rate
                gamma_ref = gamma_ref + gamma_ref_rate * (n * self._h)
                if gamma_ref > pitch_lim:
                    gamma_ref = pitch_lim
                elif gamma_ref < -pitch_lim:
                    gamma_ref = -pitch_lim
            else:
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
