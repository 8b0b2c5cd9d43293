"""NedTraffic: two constant-velocity intruders in NED axes, exported with pythonfmu.

A target source for the port-map tests that is neither the built-in plant nor the own
UAV's FMU: positions in feet (x north, y east, z down), horizontal velocity in knots,
vertical speed in ft/min, each intruder placed at ``p0 + v (t - t0)`` (time from the
step count's end, never a running sum). Units are declared in modelDescription.xml
(pythonfmu has no unit support, so ``to_xml`` adds them).

Built with ``pythonfmu build -f ned_traffic.py``; only the standard library is used
inside the FMU.
"""

from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real

FT = 0.3048  # m
KT = 1852.0 / 3600.0  # m/s
FPM = FT / 60.0  # m/s

UNITS = {
    "ft": ({"m": 1}, FT),
    "kt": ({"m": 1, "s": -1}, KT),
    "ft/min": ({"m": 1, "s": -1}, FPM),
}
N_INTRUDERS = 2
AXES = ("north", "east", "down")
SPEED_UNITS = ("kt", "kt", "ft/min")
SUFFIX = {"kt": "kt", "ft/min": "fpm"}  # variable names: intr1_vdown_fpm


class NedTraffic(Fmi2Slave):
    author = "uav-cosim tests"
    description = "Two constant-velocity intruders in NED axes, feet, knots and ft/min"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.units: dict[str, str] = {}
        self._t0 = 0.0
        for k in range(1, N_INTRUDERS + 1):
            for axis, vunit in zip(AXES, SPEED_UNITS, strict=True):
                self._real(f"intr{k}_{axis}0_ft", Fmi2Causality.parameter, "ft", 0.0)
                self._real(f"intr{k}_v{axis}0_{SUFFIX[vunit]}", Fmi2Causality.parameter, vunit, 0.0)
            for axis, vunit in zip(AXES, SPEED_UNITS, strict=True):
                self._real(f"intr{k}_{axis}_ft", Fmi2Causality.output, "ft", 0.0)
                self._real(f"intr{k}_v{axis}_{SUFFIX[vunit]}", Fmi2Causality.output, vunit, 0.0)

    def _real(self, name, causality, unit, value):
        setattr(self, name, value)
        self.units[name] = unit
        variability = (
            Fmi2Variability.fixed
            if causality == Fmi2Causality.parameter
            else Fmi2Variability.continuous
        )
        self.register_variable(Real(name, causality=causality, variability=variability))

    def to_xml(self, model_options=None):
        root = super().to_xml(model_options or {})
        defs = Element("UnitDefinitions")
        for name, (exponents, factor) in UNITS.items():
            unit = SubElement(defs, "Unit", {"name": name})
            SubElement(
                unit,
                "BaseUnit",
                {**{k: str(v) for k, v in exponents.items()}, "factor": repr(factor)},
            )
        root.insert(list(root).index(root.find("CoSimulation")) + 1, defs)
        for sv in root.iter("ScalarVariable"):
            unit = self.units.get(sv.get("name"))
            if unit is not None:
                sv.find("Real").set("unit", unit)
        return root

    def setup_experiment(self, start_time, stop_time=None, tolerance=None):
        self._t0 = start_time

    def exit_initialization_mode(self):
        self._place(self._t0)

    def do_step(self, current_time, step_size):
        self._place(current_time + step_size)
        return True

    def _place(self, t):
        dt = t - self._t0
        for k in range(1, N_INTRUDERS + 1):
            for axis, vunit in zip(AXES, SPEED_UNITS, strict=True):
                v = getattr(self, f"intr{k}_v{axis}0_{SUFFIX[vunit]}")
                ft_per_s = v * (KT / FT if vunit == "kt" else 1.0 / 60.0)
                p0 = getattr(self, f"intr{k}_{axis}0_ft")
                setattr(self, f"intr{k}_{axis}_ft", p0 + ft_per_s * dt)
                setattr(self, f"intr{k}_v{axis}_{SUFFIX[vunit]}", v)
