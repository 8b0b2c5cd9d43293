"""NedAircraft: a "third-party" plant for the port-map tests, exported with pythonfmu.

The same point mass as the built-in plant (plant/uav/readme.md): constant speed, a
coordinated turn, first-order lags from commanded to achieved bank and flight-path
angle, classical RK4 in ``n = ceil(h / dt_max_s - 1e-9)`` equal sub-steps. What differs
is everything a port map has to translate:

- frame NED: x north, y east, z down; heading from north, clockwise, in [0, 360) deg;
  positive bank turns right (clockwise), so it has the opposite sign of the built-in's;
- units: feet, degrees, knots, vertical speed in ft/min; the state is integrated in
  those units (ft, deg), not in SI;
- names: ``bank_cmd_deg``, ``pos_north_ft``, ``heading_deg`` ... and its own parameter
  names for the start state and the lags;
- it carries no targets, an unused ``mass_kg`` parameter, a Boolean and an Integer, and
  declares units in its modelDescription.xml (pythonfmu has no unit support, so
  ``to_xml`` adds them).

Built with ``pythonfmu build -f ned_aircraft.py``; only the standard library is used
inside the FMU.
"""

import math
from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

FT = 0.3048  # m
KT = 1852.0 / 3600.0  # m/s
FPM = FT / 60.0  # m/s
G_FT = 9.80665 / FT  # ft/s2
DEG = math.pi / 180.0
BANK_CLAMP_DEG = 85.0
KT_TO_FTS = KT / FT

# unit name: (exponents of m, s, rad; factor to the SI base unit)
UNITS = {
    "ft": ({"m": 1}, FT),
    "deg": ({"rad": 1}, DEG),
    "kt": ({"m": 1, "s": -1}, KT),
    "ft/min": ({"m": 1, "s": -1}, FPM),
    "s": ({"s": 1}, 1.0),
    "kg": ({"kg": 1}, 1.0),
}


class NedAircraft(Fmi2Slave):
    author = "uav-cosim tests"
    description = "Point-mass aircraft in NED axes, feet, degrees and knots"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.units: dict[str, str] = {}
        # inputs
        self.bank_cmd_deg = 0.0
        self.pitch_cmd_deg = 0.0
        # parameters
        self.airspeed_kt = 363.8
        self.tau_bank = 0.5
        self.tau_pitch = 0.5
        self.north0_ft = 0.0
        self.east0_ft = 0.0
        self.down0_ft = -10000.0
        self.heading0_deg = 0.0
        self.gamma0_deg = 0.0
        self.bank0_deg = 0.0
        self.dt_max_s = 0.01
        self.mass_kg = 25.0
        self.gear_down = False
        # state and outputs
        self.pos_north_ft = self.pos_east_ft = self.pos_down_ft = 0.0
        self.vel_north_kt = self.vel_east_kt = self.vel_down_fpm = 0.0
        self.heading_deg = self.pitch_deg = self.bank_deg = self.gamma_deg = 0.0
        self.flight_phase = 0
        self._psi = 0.0  # unwrapped heading, deg

        self._real("bank_cmd_deg", Fmi2Causality.input, "deg", Fmi2Variability.continuous)
        self._real("pitch_cmd_deg", Fmi2Causality.input, "deg", Fmi2Variability.continuous)
        for name, unit in (
            ("airspeed_kt", "kt"),
            ("tau_bank", "s"),
            ("tau_pitch", "s"),
            ("north0_ft", "ft"),
            ("east0_ft", "ft"),
            ("down0_ft", "ft"),
            ("heading0_deg", "deg"),
            ("gamma0_deg", "deg"),
            ("bank0_deg", "deg"),
            ("dt_max_s", "s"),
            ("mass_kg", "kg"),
        ):
            self._real(name, Fmi2Causality.parameter, unit, Fmi2Variability.fixed)
        self.register_variable(
            Boolean(
                "gear_down", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed
            )
        )
        for name, unit in (
            ("pos_north_ft", "ft"),
            ("pos_east_ft", "ft"),
            ("pos_down_ft", "ft"),
            ("vel_north_kt", "kt"),
            ("vel_east_kt", "kt"),
            ("vel_down_fpm", "ft/min"),
            ("heading_deg", "deg"),
            ("pitch_deg", "deg"),
            ("bank_deg", "deg"),
            ("gamma_deg", "deg"),
        ):
            self._real(name, Fmi2Causality.output, unit, Fmi2Variability.continuous)
        self.register_variable(
            Integer(
                "flight_phase", causality=Fmi2Causality.output, variability=Fmi2Variability.discrete
            )
        )

    def _real(self, name, causality, unit, variability):
        self.units[name] = unit
        self.register_variable(Real(name, causality=causality, variability=variability))

    # -- model description with units --------------------------------------------------

    def to_xml(self, model_options=None):
        root = super().to_xml(model_options or {})
        defs = Element("UnitDefinitions")
        for name, (exponents, factor) in UNITS.items():
            unit = SubElement(defs, "Unit", {"name": name})
            attrib = {k: str(v) for k, v in exponents.items()}
            if factor != 1.0:
                attrib["factor"] = repr(factor)
            SubElement(unit, "BaseUnit", attrib)
        root.insert(list(root).index(root.find("CoSimulation")) + 1, defs)
        for sv in root.iter("ScalarVariable"):
            unit = self.units.get(sv.get("name"))
            if unit is not None:
                sv.find("Real").set("unit", unit)
        return root

    # -- simulation -------------------------------------------------------------------

    def exit_initialization_mode(self):
        self._n, self._e, self._d = self.north0_ft, self.east0_ft, self.down0_ft
        self._psi = self.heading0_deg
        self._phi = self.bank0_deg
        self._gamma = self.gamma0_deg
        self._outputs()

    def _f(self, psi, phi, gamma):
        """Derivatives of (north, east, down) [ft/s] and (psi, phi, gamma) [deg/s]."""
        v = self.airspeed_kt * KT_TO_FTS
        vh = v * math.cos(gamma * DEG)
        phi_cmd = min(max(self.bank_cmd_deg, -BANK_CLAMP_DEG), BANK_CLAMP_DEG)
        return (
            vh * math.cos(psi * DEG),
            vh * math.sin(psi * DEG),
            -v * math.sin(gamma * DEG),
            G_FT * math.tan(phi * DEG) / vh / DEG,
            (phi_cmd - phi) / self.tau_bank,
            (self.pitch_cmd_deg - gamma) / self.tau_pitch,
        )

    def do_step(self, current_time, step_size):
        n = max(1, math.ceil(step_size / self.dt_max_s - 1e-9))
        dt = step_size / n
        s = [self._n, self._e, self._d, self._psi, self._phi, self._gamma]
        f = self._f
        for _ in range(n):
            k1 = f(s[3], s[4], s[5])
            a = [s[i] + 0.5 * dt * k1[i] for i in range(6)]
            k2 = f(a[3], a[4], a[5])
            b = [s[i] + 0.5 * dt * k2[i] for i in range(6)]
            k3 = f(b[3], b[4], b[5])
            c = [s[i] + dt * k3[i] for i in range(6)]
            k4 = f(c[3], c[4], c[5])
            s = [s[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) for i in range(6)]
        self._n, self._e, self._d, self._psi, self._phi, self._gamma = s
        self._outputs()
        return True

    def _outputs(self):
        v = self.airspeed_kt
        gamma = self._gamma * DEG
        vh = v * math.cos(gamma)
        self.pos_north_ft, self.pos_east_ft, self.pos_down_ft = self._n, self._e, self._d
        self.vel_north_kt = vh * math.cos(self._psi * DEG)
        self.vel_east_kt = vh * math.sin(self._psi * DEG)
        self.vel_down_fpm = -v * math.sin(gamma) * KT / FPM
        self.heading_deg = self._psi % 360.0
        self.bank_deg = self._phi
        self.pitch_deg = self.gamma_deg = self._gamma
        self.flight_phase = 2 if self._d < 0 else 0
