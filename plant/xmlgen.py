"""Generate ``plant/uav/FMI2.xml`` and ``plant/uav/FMI3.xml`` from one variable table.

Start values, the slot count and the value-reference layout come from the one table,
``plant.constants``. The 16 target slots make the descriptions long and FMI 2 refers to
outputs by their position in the variable list, so both files are written from the table
below rather than by hand. Run ``python -m plant.xmlgen`` after changing the table, and commit the
result (``plant.build`` generates the description it zips the same way, so the committed
files are for readers); ``python -m plant.xmlgen --check`` exits 1 if the files are stale
(a test runs the same check). Value references here must agree with
``plant/uav/config.h``; a test
reads the XML back with fmpy and compares it with that header.

The instantiation token (FMI 2 GUID) is the placeholder ``@INSTANTIATION_TOKEN@``;
``plant.build`` replaces it with a token derived from the hash of the sources.

FMI 3 requires the independent variable ``time`` to be declared; FMI 2 does not (it is
then implicitly ``time`` in s), and the FMI Library inside libcosim logs two spurious
"Start attribute is required" errors for a declared one, so FMI2.xml leaves it out. In
FMI 2 the FMU time is read with ``fmi2GetRealStatus(fmi2LastSuccessfulTime)``.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

from plant.constants import (
    DEFAULTS,
    MANOEUVRE_BASE,
    MANOEUVRE_FIELDS,
    MAX_MANOEUVRES,
    NUM_TARGETS,
    TARGET_AXIS_DEFAULT,
    TF_MANOEUVRES,
    VR_TARGET_BASE,
    VR_TARGET_STRIDE,
)

__all__ = [
    "DESCRIPTION",
    "GENERATED",
    "MODEL_DIR",
    "MODEL_IDENTIFIER",
    "NUM_TARGETS",
    "TARGET_FIELDS",
    "TOKEN_PLACEHOLDER",
    "UNITS",
    "VARIABLES",
    "VR_TARGET_BASE",
    "VR_TARGET_STRIDE",
    "Variable",
    "fmi2_xml",
    "fmi3_xml",
    "main",
    "stale_files",
]


MODEL_DIR = pathlib.Path(__file__).resolve().parent / "uav"
TOKEN_PLACEHOLDER = "@INSTANTIATION_TOKEN@"
MODEL_IDENTIFIER = "UAVPlant"

DESCRIPTION = (
    "Own UAV (constant-speed point mass, coordinated turn, first-order bank and pitch lags) "
    "and 16 targets, at constant velocity or manoeuvring, with ellipsoidal protection regions"
)


@dataclass(frozen=True)
class Variable:
    """One scalar variable of the plant FMU."""

    name: str
    vr: int
    causality: str  # independent, input, parameter, output
    description: str
    unit: str | None = None
    start: float | bool | None = None
    boolean: bool = False
    integer: bool = False

    @property
    def variability(self) -> str:
        return "fixed" if self.causality == "parameter" else "continuous"


def _own_variables() -> list[Variable]:
    v = Variable
    d = DEFAULTS
    return [
        v("time", 0, "independent", "Simulation time", "s"),
        v("phi_com", 1, "input", "Commanded bank angle (clamped to +-phi_clamp)", "rad", 0.0),
        v("theta_com", 2, "input", "Commanded flight-path angle, positive up", "rad", 0.0),
        v("V", 10, "parameter", "Own speed (constant)", "m/s", d["V"]),
        v("tau_phi", 11, "parameter", "Bank lag time constant", "s", d["tau_phi"]),
        v("tau_theta", 12, "parameter", "Flight-path angle lag time constant", "s", d["tau_theta"]),
        v("g", 13, "parameter", "Gravitational acceleration", "m/s2", d["g"]),
        v("x0", 14, "parameter", "Initial position east", "m", d["x0"]),
        v("y0", 15, "parameter", "Initial position north", "m", d["y0"]),
        v("z0", 16, "parameter", "Initial altitude (z up)", "m", d["z0"]),
        v("psi0", 17, "parameter", "Initial heading from +x, counter-clockwise", "rad", d["psi0"]),
        v("theta0", 18, "parameter", "Initial flight-path angle, positive up", "rad", d["theta0"]),
        v("phi0", 19, "parameter", "Initial bank angle", "rad", d["phi0"]),
        v(
            "max_substep",
            20,
            "parameter",
            "Largest RK4 sub-step inside doStep",
            "s",
            d["max_substep"],
        ),
        v("phi_clamp", 21, "parameter", "Bank limit, in (0, pi/2)", "rad", d["phi_clamp"]),
        v(
            "ownship_active",
            22,
            "parameter",
            "Simulate the own UAV; when false it is frozen and its outputs are zero",
            start=True,
            boolean=True,
        ),
        v("x", 30, "output", "Position east", "m"),
        v("y", 31, "output", "Position north", "m"),
        v("z", 32, "output", "Altitude (z up)", "m"),
        v("vx", 33, "output", "Velocity east", "m/s"),
        v("vy", 34, "output", "Velocity north", "m/s"),
        v("vz", 35, "output", "Vertical velocity (up)", "m/s"),
        v("psi", 36, "output", "Heading from +x, counter-clockwise, wrapped to (-pi, pi]", "rad"),
        v("theta", 37, "output", "Flight-path angle, positive up", "rad"),
        v("phi", 38, "output", "Bank angle", "rad"),
        v("V_H", 39, "output", "Horizontal speed V cos(theta)", "m/s"),
    ]


# Target fields in value-reference order: (suffix, causality, unit, start, description).
TARGET_FIELDS: tuple[tuple[str, str, str | None, float | bool | None, str], ...] = (
    ("active", "parameter", None, False, "Slot in use"),
    ("x0", "parameter", "m", 0.0, "Position east at the start time"),
    ("y0", "parameter", "m", 0.0, "Position north at the start time"),
    ("z0", "parameter", "m", 0.0, "Altitude at the start time"),
    ("vx0", "parameter", "m/s", 0.0, "Velocity east (constant)"),
    ("vy0", "parameter", "m/s", 0.0, "Velocity north (constant)"),
    ("vz0", "parameter", "m/s", 0.0, "Vertical velocity (constant)"),
    ("a", "parameter", "m", TARGET_AXIS_DEFAULT, "Ellipsoid semi-axis along x"),
    ("b", "parameter", "m", TARGET_AXIS_DEFAULT, "Ellipsoid semi-axis along y"),
    ("c", "parameter", "m", TARGET_AXIS_DEFAULT, "Ellipsoid semi-axis along z"),
    ("x", "output", "m", None, "Position east, x0 + vx0 (t - t_start)"),
    ("y", "output", "m", None, "Position north, y0 + vy0 (t - t_start)"),
    ("z", "output", "m", None, "Altitude, z0 + vz0 (t - t_start)"),
    ("vx", "output", "m/s", None, "Velocity east"),
    ("vy", "output", "m/s", None, "Velocity north"),
    ("vz", "output", "m/s", None, "Vertical velocity"),
)


# Manoeuvre fields, in MANOEUVRE_FIELDS order: (unit, description).
MANOEUVRE_TEXT = {
    "at": ("s", "start time (FMU time); its rates hold until the next manoeuvre's"),
    "turn_rate": ("rad/s", "turn rate of the course, counter-clockwise seen from above"),
    "vertical_rate": ("m/s", "vertical speed (up)"),
    "accel": ("m/s2", "horizontal acceleration along the course"),
}


def _target_variables() -> list[Variable]:
    out = []
    for k in range(1, NUM_TARGETS + 1):
        base = VR_TARGET_BASE + VR_TARGET_STRIDE * (k - 1)
        for field, (suffix, causality, unit, start, text) in enumerate(TARGET_FIELDS):
            out.append(
                Variable(
                    name=f"target{k}_{suffix}",
                    vr=base + field,
                    causality=causality,
                    description=f"Target {k}: {text}",
                    unit=unit,
                    start=start,
                    boolean=suffix == "active",
                )
            )
        out.append(
            Variable(
                name=f"target{k}_manoeuvres",
                vr=base + TF_MANOEUVRES,
                causality="parameter",
                description=f"Target {k}: manoeuvres in use (0..{MAX_MANOEUVRES}); "
                "0 flies at constant velocity",
                start=0,
                integer=True,
            )
        )
        for j in range(1, MAX_MANOEUVRES + 1):
            for q, quantity in enumerate(MANOEUVRE_FIELDS):
                unit, text = MANOEUVRE_TEXT[quantity]
                out.append(
                    Variable(
                        name=f"target{k}_m{j}_{quantity}",
                        vr=base + MANOEUVRE_BASE + len(MANOEUVRE_FIELDS) * (j - 1) + q,
                        causality="parameter",
                        description=f"Target {k}, manoeuvre {j}: {text}",
                        unit=unit,
                        start=0.0,
                    )
                )
    return out


VARIABLES: tuple[Variable, ...] = tuple(_own_variables() + _target_variables())

UNITS = (
    ("m", 'm="1"'),
    ("m/s", 'm="1" s="-1"'),
    ("m/s2", 'm="1" s="-2"'),
    ("rad", 'rad="1"'),
    ("rad/s", 'rad="1" s="-1"'),
    ("s", 's="1"'),
)


def _start(value: float | bool) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    return repr(float(value))


def _unit_definitions(lines: list[str]) -> None:
    lines.append("  <UnitDefinitions>")
    for name, base in UNITS:
        lines.append(f'    <Unit name="{name}">')
        lines.append(f"      <BaseUnit {base}/>")
        if name == "rad":
            lines.append(f'      <DisplayUnit name="deg" factor="{180.0 / math.pi!r}"/>')
        lines.append("    </Unit>")
    lines.append("  </UnitDefinitions>")


def _header(lines: list[str], version: str, token_attr: str) -> None:
    lines.append('<?xml version="1.0" encoding="UTF-8"?>')
    lines.append(
        f'<fmiModelDescription fmiVersion="{version}" modelName="{MODEL_IDENTIFIER}"'
        f' {token_attr}="{TOKEN_PLACEHOLDER}"'
    )
    lines.append(f"  description={quoteattr(DESCRIPTION)}")
    lines.append('  generationTool="uav-cosim plant.xmlgen" variableNamingConvention="flat"')
    lines.append('  version="1">')


def _common_tail(lines: list[str]) -> None:
    lines.append("  <LogCategories>")
    lines.append(
        '    <Category name="logStatusError" description="Errors, always reported,'
        ' each naming the variable or call at fault"/>'
    )
    lines.append("  </LogCategories>")
    lines.append('  <DefaultExperiment startTime="0" stopTime="200" stepSize="0.01"/>')


def _attrs(v: Variable) -> str:
    parts = [f'name="{v.name}"', f'valueReference="{v.vr}"', f'causality="{v.causality}"']
    parts.append(f'variability="{v.variability}"')
    if v.causality == "parameter":
        parts.append('initial="exact"')
    parts.append(f"description={quoteattr(v.description)}")
    return " ".join(parts)


def fmi2_xml() -> str:
    """Return the FMI 2.0 model description (token placeholder unreplaced)."""
    lines: list[str] = []
    _header(lines, "2.0", "guid")
    lines.append(
        f'  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}"'
        ' canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false"'
        ' maxOutputDerivativeOrder="0" canRunAsynchronuously="false"'
        ' canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="false"'
        ' canGetAndSetFMUstate="true" canSerializeFMUstate="true"'
        ' providesDirectionalDerivative="false"/>'
    )
    _unit_definitions(lines)
    _common_tail(lines)
    lines.append("  <ModelVariables>")
    outputs = []
    fmi2_variables = [v for v in VARIABLES if v.causality != "independent"]
    for index, v in enumerate(fmi2_variables, start=1):
        lines.append(f"    <!-- {index} -->")
        lines.append(f"    <ScalarVariable {_attrs(v)}>")
        if v.boolean:
            lines.append(f'      <Boolean start="{_start(v.start)}"/>')
        elif v.integer:
            lines.append(f'      <Integer start="{_start(v.start)}"/>')
        else:
            attrs = [f'unit="{v.unit}"'] if v.unit else []
            if v.unit == "rad":
                attrs.append('displayUnit="deg"')
            if v.start is not None:
                attrs.append(f'start="{_start(v.start)}"')
            lines.append(f"      <Real {' '.join(attrs)}/>")
        lines.append("    </ScalarVariable>")
        if v.causality == "output":
            outputs.append(index)
    lines.append("  </ModelVariables>")
    lines.append("  <ModelStructure>")
    lines.append("    <Outputs>")
    lines.extend(f'      <Unknown index="{i}" dependencies=""/>' for i in outputs)
    lines.append("    </Outputs>")
    lines.append("    <InitialUnknowns>")
    lines.extend(f'      <Unknown index="{i}"/>' for i in outputs)
    lines.append("    </InitialUnknowns>")
    lines.append("  </ModelStructure>")
    lines.append("</fmiModelDescription>")
    return "\n".join(lines) + "\n"


def fmi3_xml() -> str:
    """Return the FMI 3.0 model description (token placeholder unreplaced)."""
    lines: list[str] = []
    _header(lines, "3.0", "instantiationToken")
    lines.append(
        f'  <CoSimulation modelIdentifier="{MODEL_IDENTIFIER}"'
        ' canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true"'
        ' canSerializeFMUState="true" providesDirectionalDerivatives="false"'
        ' providesAdjointDerivatives="false" hasEventMode="false"'
        ' providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"'
        ' maxOutputDerivativeOrder="0"/>'
    )
    _unit_definitions(lines)
    _common_tail(lines)
    lines.append("  <ModelVariables>")
    for v in VARIABLES:
        attrs = _attrs(v)
        if v.boolean:
            lines.append(f'    <Boolean {attrs} start="{_start(v.start)}"/>')
            continue
        if v.integer:
            lines.append(f'    <Int32 {attrs} start="{_start(v.start)}"/>')
            continue
        extra = [f'unit="{v.unit}"'] if v.unit else []
        if v.unit == "rad":
            extra.append('displayUnit="deg"')
        if v.start is not None:
            extra.append(f'start="{_start(v.start)}"')
        lines.append(f"    <Float64 {attrs} {' '.join(extra)}/>")
    lines.append("  </ModelVariables>")
    lines.append("  <ModelStructure>")
    outputs = [v for v in VARIABLES if v.causality == "output"]
    lines.extend(f'    <Output valueReference="{v.vr}" dependencies=""/>' for v in outputs)
    lines.extend(f'    <InitialUnknown valueReference="{v.vr}"/>' for v in outputs)
    lines.append("  </ModelStructure>")
    lines.append("</fmiModelDescription>")
    return "\n".join(lines) + "\n"


GENERATED = {"FMI2.xml": fmi2_xml, "FMI3.xml": fmi3_xml}


def stale_files(model_dir: pathlib.Path = MODEL_DIR) -> list[str]:
    """Return the names of the XML files that differ from what the table generates."""
    stale = []
    for name, make in GENERATED.items():
        path = model_dir / name
        if not path.is_file() or path.read_text(encoding="utf-8") != make():
            stale.append(name)
    return stale


def main(argv: list[str] | None = None) -> int:
    """Write (or with ``--check`` verify) the two model descriptions."""
    parser = argparse.ArgumentParser(prog="python -m plant.xmlgen", description=__doc__)
    parser.add_argument("--check", action="store_true", help="exit 1 if the files are stale")
    args = parser.parse_args(argv)
    if args.check:
        stale = stale_files()
        for name in stale:
            print(f"{MODEL_DIR / name} is stale: run python -m plant.xmlgen", file=sys.stderr)
        return 1 if stale else 0
    for name, make in GENERATED.items():
        (MODEL_DIR / name).write_text(make(), encoding="utf-8")
        print(MODEL_DIR / name)
    return 0


if __name__ == "__main__":
    sys.exit(main())
