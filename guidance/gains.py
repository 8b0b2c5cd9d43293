"""The tracker's gains and the specs they are designed to (no python-control needed).

`TrackerGains` is what the tracker (``guidance.tracker``) runs with and what a gains
file holds; `DesignSpec` the physical specs `guidance.design.design_gains` aims for.
Symbols as in `guidance.design`.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields

import numpy as np

# standard gravity, m/s^2, from the plant's one table (the FMU's default ``g``)
from plant.constants import G

__all__ = [
    "DesignSpec",
    "G",
    "GainsFormatError",
    "SpecNotMetWarning",
    "TrackerGains",
    "check_delay_steps",
    "check_positive",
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
            check_positive(name, getattr(self, name))
        for name in ("heading_integral_time_s", "flight_path_integral_time_s"):
            value = getattr(self, name)
            if value is not None:
                check_positive(name, value)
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
            check_positive(name, getattr(self, name))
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


def check_positive(name: str, value: object) -> None:
    """Raise ValueError unless ``value`` is a finite number > 0 (``name`` says which)."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating):
        raise ValueError(f"{name} must be a number, got {value!r}")
    if not (math.isfinite(value) and value > 0.0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


def check_delay_steps(delay_steps: object) -> None:
    """Raise ValueError unless ``delay_steps`` is an int >= 0."""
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
