"""Bad parameters and bad calls fail with an FMI error and a message naming the culprit."""

from __future__ import annotations

import math

import fmpy
import pytest
from fmpy.fmi1 import FMICallException

# (parameters, text the logged message must contain)
BAD_PARAMETERS = [
    ({"V": 0.0}, "V = 0 m/s is not allowed"),
    ({"V": -5.0}, "V = -5 m/s is not allowed"),
    ({"tau_phi": 0.0}, "tau_phi = 0 s is not allowed"),
    ({"tau_theta": -0.1}, "tau_theta = -0.1 s is not allowed"),
    ({"g": 0.0}, "g = 0 m/s2 is not allowed"),
    ({"target1_a": 0.0}, "target1_a = 0 m is not allowed"),
    ({"target5_b": -1.0}, "target5_b = -1 m is not allowed"),
    ({"target16_c": 0.0}, "target16_c = 0 m is not allowed"),
    ({"max_substep": 0.0}, "max_substep = 0 s is not allowed"),
    ({"max_substep": 0.3}, "max_substep = 0.3 s is too large for tau_phi = 0.5 s"),
    ({"tau_theta": 0.01}, "max_substep = 0.01 s is too large"),
    ({"phi_clamp": math.pi / 2}, "phi_clamp = 1.5707963267948966 rad is not allowed"),
    ({"phi_clamp": 0.0}, "phi_clamp = 0 rad is not allowed"),
    ({"phi0": 1.5}, "phi0 = 1.5 rad is not allowed"),
    ({"theta0": -1.6}, "theta0 = -1.6000000000000001 rad is not allowed"),
]


@pytest.mark.parametrize(("params", "message"), BAD_PARAMETERS, ids=lambda x: str(x))
def test_bad_parameter_fails_initialization(version, make_plant, params, message):
    plant = make_plant(version, params, initialize=False)
    with pytest.raises(FMICallException, match="ExitInitializationMode failed with status 3"):
        plant.exit_initialization()
    assert any(message in m for m in plant.messages), plant.messages
    with pytest.raises(FMICallException):  # the instance refuses to step
        plant.do_step(0.0, 0.1)
    assert "not allowed after an error" in plant.messages[-1]


def test_every_violation_is_reported(version, make_plant):
    plant = make_plant(version, {"V": -1.0, "target3_a": 0.0, "tau_phi": 0.0}, initialize=False)
    with pytest.raises(FMICallException):
        plant.exit_initialization()
    text = "\n".join(plant.messages)
    for name in ("V = -1", "target3_a = 0", "tau_phi = 0"):
        assert name in text


def test_reset_after_a_failed_initialization(version, make_plant):
    plant = make_plant(version, {"V": -1.0}, initialize=False)
    with pytest.raises(FMICallException):
        plant.exit_initialization()
    plant.fmu.reset()
    plant.time = 0.0
    plant.setup({"V": 100.0})
    plant.do_step(0.0, 1.0)
    assert plant.get(["V_H"])[0] > 0


def test_non_finite_values_are_rejected_when_set(version, make_plant):
    plant = make_plant(version, initialize=False)
    with pytest.raises(FMICallException, match="failed with status 3"):
        plant.set(V=math.nan)
    assert "V = nan is not allowed: values must be finite" in plant.messages[-1]
    plant.exit_initialization()
    with pytest.raises(FMICallException):
        plant.set(phi_com=math.inf)
    assert "phi_com = inf" in plant.messages[-1]


def test_pitch_command_must_keep_horizontal_speed_positive(version, make_plant):
    plant = make_plant(version)
    plant.set(theta_com=1.5)  # fine
    with pytest.raises(FMICallException):
        plant.set(theta_com=math.pi / 2)
    assert "theta_com = 1.5707963267948966 rad is not allowed" in plant.messages[-1]


def test_parameters_are_fixed_after_initialization(version, make_plant):
    plant = make_plant(version)
    with pytest.raises(FMICallException):
        plant.set(V=100.0)
    assert "V is a fixed parameter" in plant.messages[-1]
    with pytest.raises(FMICallException):
        plant.set(target2_active=True)
    assert "target2_active is a fixed parameter" in plant.messages[-1]


def test_outputs_cannot_be_set(version, make_plant):
    plant = make_plant(version)
    with pytest.raises(FMICallException):
        plant.set(target4_vy=1.0)
    assert "target4_vy is an output and cannot be set" in plant.messages[-1]


def test_unknown_value_reference(version, make_plant):
    plant = make_plant(version)
    get = plant.fmu.getReal if version == 2 else plant.fmu.getFloat64
    with pytest.raises(FMICallException):
        get([99])
    assert "no Float64 variable with value reference 99" in plant.messages[-1]
    with pytest.raises(FMICallException):
        plant.fmu.getBoolean([30])  # x is a Float64
    assert "no Boolean variable with value reference 30" in plant.messages[-1]


def test_wrong_instantiation_token_is_refused(version, plant_dirs, capsys):
    unzipdir, _ = plant_dirs[version]
    plant_cls = fmpy.fmi2.FMU2Slave if version == 2 else fmpy.fmi3.FMU3Slave
    fmu = plant_cls(
        guid="{00000000-0000-0000-0000-000000000000}",
        unzipDirectory=str(unzipdir),
        modelIdentifier="UAVPlant",
    )
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate()  # fmpy's default logger prints the FMU's message
    assert "does not match the binary's" in capsys.readouterr().out
    fmu.freeLibrary()


def test_simulate_fmu_reports_the_bad_start_value(plant_fmu2, capsys):
    with pytest.raises(FMICallException):
        fmpy.simulate_fmu(str(plant_fmu2), stop_time=1.0, start_values={"tau_phi": -0.5})
    assert "tau_phi = -0.5 s is not allowed" in capsys.readouterr().out
