"""Scenario loading: SI conversion, derived step counts, and the errors users see."""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.scenario import apply_overrides, load_scenario, parse_scenario

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))

MINIMAL = """
ownship:
  position_m: [0, 0, 1000]
  velocity_mps: [50, 0, 0]
simulation:
  duration_s: 10
"""


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_every_shipped_scenario_loads(path):
    scn = load_scenario(path)
    assert scn.n_steps * scn.step_s == pytest.approx(scn.duration_s)
    assert scn.speed > 0
    np.testing.assert_allclose(np.linalg.norm(scn.nominal_direction), 1.0)


def test_pairwise_in_si():
    scn = load_scenario(ROOT / "scenarios" / "pairwise.yaml")
    np.testing.assert_allclose(scn.position, [10000, 20000, 7000])
    assert scn.bank_limit_rad == pytest.approx(math.radians(60))
    assert scn.n_steps == 15000
    assert scn.guidance_every == 10
    assert scn.time(15000) == 150.0
    np.testing.assert_allclose(scn.targets[0].semi_axes, [2000, 1500, 1000])


def test_defaults_fill_in():
    scn = parse_scenario(MINIMAL)
    assert scn.step_s == 0.01
    assert scn.guidance_mode == "exact"
    assert scn.targets == ()
    assert scn.fmu == "builtin"


def test_unknown_key_suggests_closest():
    text = MINIMAL.replace("position_m", "positon_m")
    with pytest.raises(
        InputError,
        match=r"ownship\.positon_m \(line 3\): unknown key; did "
        r"you mean 'position_m'",
    ):
        parse_scenario(text, origin="s.yaml")


def test_yaml_syntax_error_has_line():
    with pytest.raises(InputError, match=r"s\.yaml: line 3, column \d+: YAML syntax error"):
        parse_scenario("ownship:\n  position_m: [0, 0\nsimulation: {}\n", origin="s.yaml")


def test_duration_must_be_whole_steps():
    with pytest.raises(
        InputError,
        match=r"simulation\.duration_s = 10\.005 s is not a whole "
        r"number of steps",
    ):
        parse_scenario(MINIMAL.replace("duration_s: 10", "duration_s: 10.005"))


def test_guidance_rate_must_divide_step():
    text = MINIMAL + "guidance: {rate_hz: 30}\n"
    with pytest.raises(InputError, match=r"1 / guidance\.rate_hz"):
        parse_scenario(text)


def test_start_inside_target_is_rejected():
    text = (
        MINIMAL
        + """
targets:
  - position_m: [100, 0, 1000]
    semi_axes_m: [300, 300, 300]
"""
    )
    with pytest.raises(InputError, match=r"targets\[0\] \(target1\): the own UAV starts inside"):
        parse_scenario(text)


def test_faster_target_is_rejected_with_reason():
    text = (
        MINIMAL
        + """
targets:
  - position_m: [5000, 0, 1000]
    velocity_mps: [-80, 0, 0]
    semi_axes_m: [300, 300, 300]
"""
    )
    with pytest.raises(InputError, match=r"not below the own speed.*cannot guarantee"):
        parse_scenario(text)


@pytest.mark.parametrize(
    ("old", "new", "match"),
    [
        ("duration_s: 10", "duration_s: -1", r"simulation\.duration_s.*greater than 0"),
        ("velocity_mps: [50, 0, 0]", "velocity_mps: [0, 0, 0]", r"own speed is zero"),
        ("velocity_mps: [50, 0, 0]", "velocity_mps: [50, 0]", r"ownship\.velocity_mps.*at least 3"),
        ("position_m: [0, 0, 1000]", "position_m: [0, x, 1000]", r"position_m\[1\]"),
    ],
)
def test_bad_values_name_the_key(old, new, match):
    with pytest.raises(InputError, match=match):
        parse_scenario(MINIMAL.replace(old, new))


def test_all_problems_reported_at_once():
    text = MINIMAL.replace("duration_s: 10", "duration_s: 0") + "guidance: {mode: fancy}\n"
    with pytest.raises(InputError, match=r"2 problems") as info:
        parse_scenario(text)
    assert "guidance.mode" in str(info.value)
    assert "simulation.duration_s" in str(info.value)


def test_overrides_apply_dotted_paths():
    scn = load_scenario(ROOT / "scenarios" / "pairwise.yaml")
    import yaml

    data = yaml.safe_load(scn.source)
    out = apply_overrides(data, {"ownship.tau_phi_s": 1.5, "targets[0].appear_s": 10})
    assert out["ownship"]["tau_phi_s"] == 1.5
    assert out["targets"][0]["appear_s"] == 10
    assert data["ownship"]["tau_phi_s"] == 0.5  # the original is untouched
    with pytest.raises(InputError, match=r"no item \[3\]"):
        apply_overrides(data, {"targets[3].appear_s": 1})


def test_missing_file():
    with pytest.raises(InputError, match=r"nope\.yaml: scenario file not found"):
        load_scenario("nope.yaml")


def test_a_mapping_s_source_is_its_yaml_as_parsed_whatever_happens_to_it_after():
    """A scenario given as a mapping (a study's case) keeps its YAML text for the log:
    the mapping as parsed, overrides applied, even when the caller changes the mapping
    afterwards; dumped once, when first asked for."""
    import yaml

    data = yaml.safe_load((ROOT / "scenarios" / "pairwise.yaml").read_text())
    plain = parse_scenario(data)
    over = parse_scenario(data, overrides={"ownship.tau_phi_s": 1.5})
    expect_plain = yaml.safe_dump(data, sort_keys=False)
    expect_over = yaml.safe_dump(apply_overrides(data, {"ownship.tau_phi_s": 1.5}), sort_keys=False)
    data["ownship"]["tau_phi_s"] = 9.0  # the caller's mapping changes after parsing
    data["targets"].clear()
    assert plain.source == expect_plain
    assert over.source == expect_over
    assert yaml.safe_load(over.source)["ownship"]["tau_phi_s"] == 1.5
    assert plain.source is plain.source  # dumped once
