"""The design report: per loop its poles, margins and step metrics (`analyze_gains`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from guidance.gains import DesignSpec
from guidance.loop_margins import is_nyquist

if TYPE_CHECKING:
    import control

__all__ = ["DesignReport", "LoopReport"]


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
        return is_nyquist(self.phase_crossover_rad_s, float(self.loop.dt))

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
