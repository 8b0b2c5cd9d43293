"""The plant's model descriptions: valid, generated, and in agreement with config.h."""

from __future__ import annotations

import math
import re
import shutil

import fmpy
import numpy as np
import pytest
from fmpy.validation import validate_fmu

from plant import constants, xmlgen
from plant.build import MODEL_DIR

OWN_PARAMETERS = {
    "V": "m/s",
    "tau_phi": "s",
    "tau_theta": "s",
    "g": "m/s2",
    "x0": "m",
    "y0": "m",
    "z0": "m",
    "psi0": "rad",
    "theta0": "rad",
    "phi0": "rad",
    "max_substep": "s",
    "phi_clamp": "rad",
}
OWN_OUTPUTS = {
    "x": "m",
    "y": "m",
    "z": "m",
    "vx": "m/s",
    "vy": "m/s",
    "vz": "m/s",
    "psi": "rad",
    "theta": "rad",
    "phi": "rad",
    "V_H": "m/s",
}
TARGET_PARAMETERS = {
    "x0": "m",
    "y0": "m",
    "z0": "m",
    "vx0": "m/s",
    "vy0": "m/s",
    "vz0": "m/s",
    "a": "m",
    "b": "m",
    "c": "m",
}
TARGET_OUTPUTS = {"x": "m", "y": "m", "z": "m", "vx": "m/s", "vy": "m/s", "vz": "m/s"}


def config_h_value_references() -> dict[str, int]:
    """Name -> value reference as config.h defines them (own enum + target formula, its
    constants from the generated plant_constants.h)."""
    text = (MODEL_DIR / "config.h").read_text() + constants.c_header()
    own = {m[1]: int(m[2]) for m in re.finditer(r"\bvr_(\w+)\s*=\s*(\d+)", text)}
    fields = {m[1]: int(m[2]) for m in re.finditer(r"\btf_(\w+)\s*=\s*(\d+)", text)}
    base = int(re.search(r"#define VR_TARGET_BASE (\d+)", text)[1])
    stride = int(re.search(r"#define VR_TARGET_STRIDE (\d+)", text)[1])
    n = int(re.search(r"#define NUM_TARGETS (\d+)", text)[1])
    quantities = {m[1]: int(m[2]) for m in re.finditer(r"\bmf_(\w+)\s*=\s*(\d+)", text)}

    def define(name: str) -> int:
        return int(re.search(rf"#define {name} (\d+)", text)[1])

    count, track = define("TF_MANOEUVRES"), define("TF_TRACK")
    first, width, most = (
        define("MANOEUVRE_BASE"),
        define("NUM_MANOEUVRE_FIELDS"),
        define("MAX_MANOEUVRES"),
    )
    # the parse found everything
    assert len(own) == 26 and len(fields) == 16 and n == 16 and len(quantities) == width == 4
    out = dict(own)
    for k in range(1, n + 1):
        slot = base + stride * (k - 1)
        for name, f in fields.items():
            out[f"target{k}_{name}"] = slot + f
        out[f"target{k}_manoeuvres"] = slot + count
        out[f"target{k}_track"] = slot + track
        for j in range(1, most + 1):
            for name, q in quantities.items():
                out[f"target{k}_m{j}_{name}"] = slot + first + width * (j - 1) + q
    return out


@pytest.fixture(params=[2, 3], ids=["fmi2", "fmi3"])
def md(request, plant_dirs):
    return plant_dirs[request.param][1]


def test_fmpy_validation_finds_no_problems(plant_fmu2, plant_fmu3):
    assert validate_fmu(str(plant_fmu2)) == []
    assert validate_fmu(str(plant_fmu3)) == []


def test_value_references_agree_with_config_h(md):
    expected = config_h_value_references()
    if md.fmiVersion == "2.0":
        del expected["time"]  # implicit in FMI 2 (see plant/xmlgen.py)
    actual = {v.name: v.valueReference for v in md.modelVariables}
    assert actual == expected
    assert len(set(actual.values())) == len(actual), "value references must be unique"


def test_own_variables_are_listed_in_the_order_of_their_value_references():
    """model.c finds an own variable by bisection of its OWN table: the table must list
    every own value reference of config.h once, in increasing order."""
    text = (MODEL_DIR / "model.c").read_text()
    table = re.search(r"OwnVariable OWN\[\] = \{(.*?)\n\};", text, re.S)[1]
    listed = [config_h_value_references()[m] for m in re.findall(r"\{vr_(\w+),", table)]
    assert len(listed) == 26
    assert listed == sorted(set(listed))


def test_every_variable_reads_back_through_the_binary(plant_fmu2):
    """Each Float64 variable of the description is found by the binary's lookup."""
    md = fmpy.read_model_description(str(plant_fmu2))
    unzipped = fmpy.extract(str(plant_fmu2))
    fmu = fmpy.instantiate_fmu(unzipped, md)
    try:
        reals = [v for v in md.modelVariables if v.type == "Real"]
        values = fmu.getReal([v.valueReference for v in reals])
        assert len(values) == len(reals) and all(math.isfinite(x) for x in values)
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)


def test_committed_xml_is_what_xmlgen_writes():
    assert xmlgen.stale_files() == [], "run: python -m plant.xmlgen"


def test_fixed_interface_names_types_and_units(md):
    v = {x.name: x for x in md.modelVariables}
    real = "Real" if md.fmiVersion == "2.0" else "Float64"

    def check(name, causality, unit, type_=real):
        assert name in v, name
        assert (v[name].causality, v[name].type, v[name].unit) == (causality, type_, unit), name

    assert md.coSimulation.modelIdentifier == "UAVPlant"
    if md.fmiVersion == "2.0":
        assert "time" not in v  # implicit in FMI 2 (see plant/xmlgen.py)
    else:
        check("time", "independent", "s")
    check("phi_com", "input", "rad")
    check("theta_com", "input", "rad")
    for name, unit in OWN_PARAMETERS.items():
        check(name, "parameter", unit)
        assert v[name].variability == "fixed"
    check("ownship_active", "parameter", None, "Boolean")
    for name, unit in OWN_OUTPUTS.items():
        check(name, "output", unit)
    for k in range(1, 17):
        check(f"target{k}_active", "parameter", None, "Boolean")
        for field, unit in TARGET_PARAMETERS.items():
            check(f"target{k}_{field}", "parameter", unit)
        for field, unit in TARGET_OUTPUTS.items():
            check(f"target{k}_{field}", "output", unit)
    assert "target17_x" not in v
    declared = {u.name for u in md.unitDefinitions}
    assert declared == {"m", "m/s", "m/s2", "rad", "rad/s", "s"}
    for k in (1, 16):
        check(f"target{k}_manoeuvres", "parameter", None, "Integer" if real == "Real" else "Int32")
        check(f"target{k}_track", "parameter", None, "String")
        check(f"target{k}_m8_turn_rate", "parameter", "rad/s")
        check(f"target{k}_m1_at", "parameter", "s")


def test_capabilities(md):
    cs = md.coSimulation
    # fmpy spells the FMI 3 attributes (canGetAndSetFMUState ...) the FMI 2 way
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canInterpolateInputs


def test_documented_defaults(md):
    start = {v.name: v.start for v in md.modelVariables}
    speed = math.sqrt(70**2 + 130**2 + 115**2)
    np.testing.assert_allclose(float(start["V"]), speed, rtol=1e-15)
    np.testing.assert_allclose(float(start["psi0"]), math.atan2(-130, -70), rtol=1e-15)
    np.testing.assert_allclose(float(start["theta0"]), math.asin(-115 / speed), rtol=1e-15)
    np.testing.assert_allclose(float(start["phi_clamp"]), math.radians(85), rtol=1e-15)
    assert float(start["g"]) == 9.80665
    assert float(start["max_substep"]) <= 0.01
    assert (float(start["x0"]), float(start["y0"]), float(start["z0"])) == (1e4, 2e4, 7e3)
    assert start["ownship_active"] in ("true", True)
    assert start["target16_active"] in ("false", False)
    assert float(start["target9_b"]) == 1000.0


def test_binary_start_values_match_the_xml(version, make_plant, plant_dirs):
    """Before any set, the C start values equal the XML start values to the bit."""
    md = plant_dirs[version][1]
    plant = make_plant(version, initialize=False)
    for v in md.modelVariables:
        if v.causality != "parameter" and v.causality != "input":
            continue
        if v.type == "Boolean":
            assert plant.get_boolean(v.name) == (v.start in ("true", True)), v.name
        elif v.type in ("Integer", "Int32"):
            vr = [plant.vr(v.name)]
            got = plant.fmu.getInteger(vr) if version == 2 else plant.fmu.getInt32(vr)
            assert list(got) == [int(v.start)], v.name
        elif v.type == "String":
            got = plant.fmu.getString([plant.vr(v.name)])[0]
            got = got.decode() if isinstance(got, bytes) else got
            assert got == (v.start or ""), v.name
        else:
            np.testing.assert_allclose(plant.get([v.name])[0], float(v.start), rtol=0, atol=0)


def test_zip_layout(plant_fmu2, plant_fmu3):
    import zipfile

    with zipfile.ZipFile(plant_fmu2) as zf:
        assert sorted(zf.namelist()) == [
            f"binaries/{fmpy.platform}/UAVPlant{fmpy.sharedLibraryExtension}",
            "modelDescription.xml",
        ]
    with zipfile.ZipFile(plant_fmu3) as zf:
        assert sorted(zf.namelist()) == [
            f"binaries/{fmpy.platform_tuple}/UAVPlant{fmpy.sharedLibraryExtension}",
            "modelDescription.xml",
        ]
