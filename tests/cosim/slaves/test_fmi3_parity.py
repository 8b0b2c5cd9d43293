"""Issue 6: the FMI 3.0 build of the plant flies every scenario as the FMI 2.0 build does."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from cosim.slaves.factory import fmu_plant, make_plant

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
#: fields of a RunResult that depend on the wall clock or the log, not on the flight
WALL_CLOCK = {"wall_time_s", "realtime_factor", "log"}


def _flight(result) -> dict:
    return {k: v for k, v in result.to_dict().items() if k not in WALL_CLOCK}


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_fmi3_build_flies_like_the_fmi2_build(path, plant_fmu2, plant_fmu3, trace):
    scn = load_scenario(path)
    runs = {}
    for version, fmu in ((2, plant_fmu2), (3, plant_fmu3)):
        obs = trace()
        result = run_scenario(scn, log=False, plant=fmu_plant(fmu, scn), observers=[obs])
        assert obs.provenance["fmi_version"] == str(version)
        runs[version] = (result, obs)
    (r2, t2), (r3, t3) = runs[2], runs[3]
    assert r2.status == "complete"
    # the same C model behind two FMI interfaces: the same numbers, bit for bit
    assert _flight(r3) == _flight(r2)
    np.testing.assert_array_equal(t3.own, t2.own)
    np.testing.assert_array_equal(t3.targets, t2.targets)
    np.testing.assert_array_equal(t3.cmd, t2.cmd)


def test_a_scenario_selects_the_fmi3_build():
    text = (ROOT / "scenarios" / "pairwise.yaml").read_text()
    scn = parse_scenario(text, overrides={"plant.fmi_version": 3})
    plant = make_plant(scn)
    try:
        assert plant.provenance["fmi_version"] == "3"
    finally:
        plant.terminate()


def test_byo_plant_with_fmi3_builtin_targets(ned_aircraft_fmu, tmp_path):
    """A system of an FMI 2.0 (pythonfmu) and an FMI 3.0 FMU flies as the FMI 2.0 pair."""
    import yaml

    byo_map = yaml.safe_load((ROOT / "scenarios" / "byo" / "ned_aircraft.map.yaml").read_text())
    results = {}
    for version in (2, 3):
        byo_map["targets"] = [{"fmu": "builtin", "fmi_version": version}]
        path = tmp_path / f"fmi{version}.map.yaml"
        path.write_text(yaml.safe_dump(byo_map))
        scn = parse_scenario(
            (ROOT / "scenarios" / "pairwise.yaml").read_text(),
            overrides={"plant.fmu": str(ned_aircraft_fmu), "plant.map": str(path)},
        )
        plant = make_plant(scn)
        assert plant.provenance["targets_1_fmi_version"] == str(version)
        results[version] = run_scenario(scn, log=False, plant=plant)
    assert _flight(results[3]) == _flight(results[2])
