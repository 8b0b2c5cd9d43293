"""FixedTurnController: a deliberately different controller FMU for the controller-map tests.

It ignores the targets and flies a fixed coordinated turn: a constant bank command
``bank_deg`` (degrees) from ``turn_at_s`` on, wings level before, and holds the
flight-path angle it started with. Its names and units are its own, in NED with a
compass heading (so a map has to translate): inputs ``pos_n_ft, pos_e_ft, pos_d_ft``
[ft], ``hdg_deg`` [deg], ``gamma_deg`` [deg]; outputs ``bank_cmd_deg``, ``pitch_cmd_deg``
[deg], the Integer ``mode_code`` (0 straight, 1 turning) and the unit direction it flies
``dir_n, dir_e, dir_d``; parameters ``bank_deg``, ``turn_at_s`` [s] and ``fail_at_s`` [s]
(``doStep`` raises from that time on, for the fault tests; default never).

Built with ``pythonfmu build -f fixed_turn_controller.py``; only the standard library is
used inside the FMU.
"""

import math
from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real

DEG = math.pi / 180.0
UNITS = {"ft": ({"m": 1}, 0.3048), "deg": ({"rad": 1}, DEG), "s": ({"s": 1}, 1.0)}


class FixedTurnController(Fmi2Slave):
    author = "uav-cosim tests"
    description = "A fixed coordinated turn, whatever the targets do"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.units = {}
        self.pos_n_ft = self.pos_e_ft = self.pos_d_ft = 0.0
        self.hdg_deg = self.gamma_deg = 0.0
        for name, unit in (
            ("pos_n_ft", "ft"),
            ("pos_e_ft", "ft"),
            ("pos_d_ft", "ft"),
            ("hdg_deg", "deg"),
            ("gamma_deg", "deg"),
        ):
            self._real(name, Fmi2Causality.input, Fmi2Variability.continuous, unit)
        self.bank_cmd_deg = self.pitch_cmd_deg = 0.0
        self.dir_n = self.dir_e = self.dir_d = 0.0
        for name, unit in (
            ("bank_cmd_deg", "deg"),
            ("pitch_cmd_deg", "deg"),
            ("dir_n", None),
            ("dir_e", None),
            ("dir_d", None),
        ):
            self._real(name, Fmi2Causality.output, Fmi2Variability.continuous, unit)
        self.mode_code = 0
        self.register_variable(
            Integer(
                "mode_code",
                causality=Fmi2Causality.output,
                variability=Fmi2Variability.discrete,
            )
        )
        self.bank_deg = 20.0
        self.turn_at_s = 5.0
        self.fail_at_s = 1e300
        # more injected faults (reliability tests): from these times on doStep sleeps
        # (up to 60 s, a hang that still ends), returns a NaN direction, an unnamed code
        self.hang_at_s = self.nan_at_s = self.bad_code_at_s = 1e300
        for name in (
            "bank_deg",
            "turn_at_s",
            "fail_at_s",
            "hang_at_s",
            "nan_at_s",
            "bad_code_at_s",
        ):
            self._real(
                name,
                Fmi2Causality.parameter,
                Fmi2Variability.fixed,
                "deg" if name == "bank_deg" else "s",
            )
        self._gamma0 = None

    def _real(self, name, causality, variability, unit):
        if unit is not None:
            self.units[name] = unit
        self.register_variable(Real(name, causality=causality, variability=variability))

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

    def do_step(self, current_time, step_size):
        if current_time >= self.fail_at_s - 1e-9:
            raise RuntimeError(f"injected fault at t = {current_time:.6f} s")
        if current_time >= self.hang_at_s - 1e-9:
            import time

            end = time.monotonic() + 60.0
            while time.monotonic() < end:
                time.sleep(0.05)
        if self._gamma0 is None:
            self._gamma0 = self.gamma_deg
        turning = current_time >= self.turn_at_s - 1e-9
        self.mode_code = 1 if turning else 0
        self.bank_cmd_deg = self.bank_deg if turning else 0.0
        self.pitch_cmd_deg = self._gamma0
        h, g = self.hdg_deg * DEG, self.gamma_deg * DEG
        self.dir_n = math.cos(g) * math.cos(h)
        self.dir_e = math.cos(g) * math.sin(h)
        self.dir_d = -math.sin(g)
        if current_time >= self.nan_at_s - 1e-9:
            self.dir_e = math.nan
        if current_time >= self.bad_code_at_s - 1e-9:
            self.mode_code = 7
        return True
