"""Issue 6: a third-party plant FMU (pythonfmu, NED, feet, degrees) flown through a port map.

The FMUs are exported during the session from tests/models/ (fixtures ``ned_aircraft_fmu``
and ``ned_traffic_fmu`` in tests/conftest.py); no MCAP logs are written.
"""

from __future__ import annotations

import math
import pathlib
import re
import shutil

import numpy as np
import pytest
import yaml

from cosim.errors import InputError
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from cosim.slaves.factory import make_plant
from cosim.slaves.fmucheck import check_fmu
from cosim.slaves.portmap import parse_port_map, target_counts
from cosim.slaves.python_plant import python_plant
from cosim.slaves.system import SystemPlant

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"
PAIRWISE = SCENARIOS / "pairwise.yaml"
TWO_TARGETS = SCENARIOS / "two_targets.yaml"
NED_MAP = SCENARIOS / "byo" / "ned_aircraft.map.yaml"
DOC = ROOT / "docs" / "byo-fmu.md"


def byo_scenario(path: pathlib.Path, fmu: pathlib.Path, map_path: pathlib.Path, **over):
    """Scenario ``path`` with its own UAV flown by ``fmu`` through ``map_path``, no log."""
    overrides = {"plant.fmu": str(fmu), "plant.map": str(map_path), "log.mcap": False, **over}
    return parse_scenario(path.read_text(), origin=str(path), path=path, overrides=overrides)


def write_map(tmp_path: pathlib.Path, data: dict, name: str = "plant.map.yaml") -> pathlib.Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def ned_map(**changes) -> dict:
    """The shipped NedAircraft map as a mapping, with top-level keys replaced."""
    data = yaml.safe_load(NED_MAP.read_text())
    data.update(changes)
    return data


def traffic_slot(k: int) -> dict:
    """Slot ``k`` of NedTraffic.fmu (tests/models/ned_traffic.py) as a target-source entry."""
    p = f"intr{k}_"
    return {
        "position": {"vars": [p + "north_ft", p + "east_ft", p + "down_ft"], "unit": "ft"},
        "velocity": {
            "vars": [p + "vnorth_kt", p + "veast_kt", p + "vdown_fpm"],
            "unit": ["kt", "kt", "ft/min"],
        },
        "initial": {
            "position": {"vars": [p + "north0_ft", p + "east0_ft", p + "down0_ft"], "unit": "ft"},
            "velocity": {
                "vars": [p + "vnorth0_kt", p + "veast0_kt", p + "vdown0_fpm"],
                "unit": ["kt", "kt", "ft/min"],
            },
        },
    }


# --------------------------------------------------------------------------- acceptance


@pytest.fixture(scope="module")
def pairwise(ned_aircraft_fmu, trace):
    """Pairwise flown by the built-in plant and by NedAircraft.fmu through the NED map."""
    builtin_obs, byo_obs = trace(), trace()
    builtin = run_scenario(PAIRWISE, log=False, observers=[builtin_obs])
    byo = run_scenario(byo_scenario(PAIRWISE, ned_aircraft_fmu, NED_MAP), observers=[byo_obs])
    return builtin, byo, builtin_obs, byo_obs


def test_pythonfmu_plant_flies_pairwise_to_the_same_miss_distance(pairwise):
    builtin, byo, _, _ = pairwise
    assert builtin.status == byo.status == "complete"
    assert byo.steps == builtin.steps == 15000
    (b,) = builtin.targets
    (m,) = byo.targets
    print(
        f"\nmin miss distance: built-in {b.min_miss_distance_m:.6f} m at {b.time_of_min_miss_s} s,"
        f" NedAircraft.fmu via map {m.min_miss_distance_m:.6f} m at {m.time_of_min_miss_s} s"
    )
    assert m.min_miss_distance_m == pytest.approx(b.min_miss_distance_m, rel=0.01)
    assert m.time_of_min_miss_s == pytest.approx(b.time_of_min_miss_s, abs=0.05)
    assert not m.intruded
    assert m.predicted_conflict_s == pytest.approx(b.predicted_conflict_s)
    assert byo.path_deviation_m == pytest.approx(builtin.path_deviation_m, rel=0.01)
    assert byo.peak_bank_deg == pytest.approx(builtin.peak_bank_deg, rel=0.01)


def test_pythonfmu_trajectory_follows_the_builtin_one(pairwise):
    # the same equations integrated in ft/deg instead of m/rad: only rounding differs
    _, _, b, m = pairwise
    assert m.own.shape == b.own.shape
    np.testing.assert_allclose(m.own[:, :3], b.own[:, :3], rtol=0, atol=0.01)  # m
    np.testing.assert_allclose(m.own[:, 3:6], b.own[:, 3:6], rtol=0, atol=1e-4)  # m/s
    np.testing.assert_allclose(m.own[:, 6:9], b.own[:, 6:9], rtol=0, atol=1e-6)  # rad
    np.testing.assert_allclose(m.targets, b.targets, rtol=0, atol=1e-9)
    np.testing.assert_allclose(m.cmd, b.cmd, rtol=0, atol=1e-6)


def test_targets_come_from_a_second_instance_of_the_builtin_plant(pairwise, ned_aircraft_fmu):
    _, _, _, m = pairwise
    prov = m.provenance
    assert prov["generator"].startswith("PythonFMU")
    assert prov["fmu_path"] == str(ned_aircraft_fmu)
    assert prov["port_map"] == str(NED_MAP)
    assert "UAVPlant" in pathlib.Path(prov["targets_1_fmu_path"]).name
    scn = byo_scenario(PAIRWISE, ned_aircraft_fmu, NED_MAP)
    plant = make_plant(scn)
    try:
        assert isinstance(plant, SystemPlant)
        own, targets = plant.members
        assert own.own is not None and own.targets == [] and len(own.inputs) == 2
        assert targets.own is None and targets.inputs == []
        params = targets.parameters(scn)
        assert params["ownship_active"] is False
        assert params["target1_active"] is True and "target2_active" not in params
    finally:
        plant.terminate()


# --------------------------------------------------------------------------- conversions


def test_state_and_commands_are_converted_at_the_fmu_edge(ned_aircraft_fmu):
    """Start state in ENU/SI, then the same response to commands as the Python plant."""
    scn = byo_scenario(PAIRWISE, ned_aircraft_fmu, NED_MAP)
    plant = make_plant(scn)
    ref = python_plant(scn)
    try:
        plant.setup(scn)
        ref.setup(scn)
        own, targets = plant.read()
        v = scn.velocity
        np.testing.assert_allclose(own[:3], scn.position, atol=1e-9)
        np.testing.assert_allclose(own[3:6], v, atol=1e-9)
        assert own[6] == pytest.approx(math.atan2(v[1], v[0]), abs=1e-12)
        assert own[7] == pytest.approx(math.asin(v[2] / np.linalg.norm(v)), abs=1e-12)
        assert own[9] == pytest.approx(math.hypot(v[0], v[1]), abs=1e-9)
        np.testing.assert_allclose(targets[0], [0, 0, 0, 30, 70, -50], atol=1e-12)
        # the FMU's own variables: NED, feet, degrees, compass heading
        slave = plant.members[0].slave
        raw = dict(zip(slave.output_names, slave.read(), strict=True))
        assert raw["pos_down_ft"] == pytest.approx(-7000 / 0.3048)
        assert raw["pos_north_ft"] == pytest.approx(20000 / 0.3048)
        assert raw["heading_deg"] == pytest.approx(
            (90 - math.degrees(math.atan2(v[1], v[0]))) % 360
        )
        h = scn.step_s
        for k in range(300):
            phi_com = 0.6 * math.sin(0.02 * k)
            theta_com = 0.1 * math.cos(0.03 * k)
            plant.write(phi_com, theta_com)
            ref.write(phi_com, theta_com)
            plant.do_step(scn.time(k), h)
            ref.do_step(scn.time(k), h)
        own, _ = plant.read()
        own_ref, _ = ref.read()
        np.testing.assert_allclose(own[:3], own_ref[:3], rtol=0, atol=1e-6)
        np.testing.assert_allclose(own[3:], own_ref[3:], rtol=0, atol=1e-9)
        raw = dict(zip(slave.output_names, slave.read(), strict=True))
        # a positive (counter-clockwise) bank of the master is a left bank in NED
        assert abs(own[8]) > 0.1
        assert raw["bank_deg"] == pytest.approx(-math.degrees(own[8]))
    finally:
        plant.terminate()


def test_heading_flight_path_and_speed_instead_of_velocity(tmp_path, ned_aircraft_fmu, pairwise):
    builtin, _, _, _ = pairwise
    data = ned_map()
    own = data["ownship"]
    del own["velocity"]
    own["flight_path"] = {"var": "gamma_deg", "unit": "deg"}
    own["speed"] = {"var": "airspeed_kt", "unit": "kt"}  # a parameter: constant speed
    polar = write_map(tmp_path, data)
    assert check_fmu(ned_aircraft_fmu, polar).ok
    res = run_scenario(byo_scenario(PAIRWISE, ned_aircraft_fmu, polar))
    assert res.status == "complete"
    assert res.targets[0].min_miss_distance_m == pytest.approx(
        builtin.targets[0].min_miss_distance_m, rel=0.01
    )


def test_builtin_plant_through_an_identity_map_with_its_own_targets(
    tmp_path, plant_fmu2, pairwise, identity_map
):
    """``targets: fmu: same``: the built-in FMU as a third-party one gives the same run."""
    builtin, _, _, _ = pairwise
    path = write_map(tmp_path, identity_map())
    assert check_fmu(plant_fmu2, path).ok
    res = run_scenario(byo_scenario(PAIRWISE, plant_fmu2, path))
    assert res.status == "complete"
    assert res.targets[0].min_miss_distance_m == pytest.approx(
        builtin.targets[0].min_miss_distance_m, rel=1e-6
    )
    assert res.path_deviation_m == pytest.approx(builtin.path_deviation_m, rel=1e-6)


# --------------------------------------------------------------------------- several FMUs


def test_three_fmus_from_two_exporters_fly_two_targets(
    tmp_path, ned_aircraft_fmu, ned_traffic_fmu, trace
):
    """Own UAV: NedAircraft; target 1: the built-in plant; target 2: NedTraffic (NED, ft)."""
    traffic_dir = tmp_path / "traffic"
    traffic_dir.mkdir()
    shutil.copy(ned_traffic_fmu, traffic_dir / "NedTraffic.fmu")
    data = ned_map(
        targets=[
            {"fmu": "builtin", "count": 1},
            {"fmu": "traffic/NedTraffic.fmu", "slots": [traffic_slot(1)]},  # relative to the map
        ]
    )
    path = write_map(tmp_path, data)
    report = check_fmu(ned_aircraft_fmu, path)
    assert report.ok, report.problems
    assert any(w.startswith("NedTraffic.fmu: ") for w in report.warnings)
    builtin_obs, system_obs = trace(), trace()
    builtin = run_scenario(TWO_TARGETS, log=False, observers=[builtin_obs])
    res = run_scenario(byo_scenario(TWO_TARGETS, ned_aircraft_fmu, path), observers=[system_obs])
    assert res.status == "complete"
    for got, want in zip(res.targets, builtin.targets, strict=True):
        assert got.min_miss_distance_m == pytest.approx(want.min_miss_distance_m, rel=0.01)
        assert not got.intruded
    np.testing.assert_allclose(system_obs.targets, builtin_obs.targets, rtol=0, atol=1e-6)
    prov = system_obs.provenance
    assert prov["targets_2_fmu_path"] == str(traffic_dir / "NedTraffic.fmu")
    assert "targets_1_fmu_path" in prov


def test_target_counts_share_the_scenario_targets_out():
    def counts(targets, n):
        return target_counts(parse_port_map(ned_map(targets=targets)), n)

    slot = traffic_slot(1)
    assert counts("builtin", 3) == [3]
    assert counts("none", 0) == []
    assert counts([{"fmu": "x.fmu", "slots": [slot]}, {"fmu": "builtin"}], 4) == [1, 3]
    assert counts([{"fmu": "builtin", "count": 2}, {"fmu": "y.fmu", "slots": [slot]}], 3) == [2, 1]
    with pytest.raises(InputError, match=r"provides 0 target\(s\).*scenario has 1"):
        counts("none", 1)
    with pytest.raises(InputError, match="scenario has 1"):
        counts([{"fmu": "builtin", "count": 2}], 1)
    with pytest.raises(InputError, match="only one built-in source"):
        counts([{"fmu": "builtin"}, {"fmu": "builtin"}], 2)


# --------------------------------------------------------------------------- refused maps


def test_a_map_without_the_start_state_is_refused_at_setup(tmp_path, ned_aircraft_fmu):
    data = ned_map()
    del data["initial"]
    scn = byo_scenario(PAIRWISE, ned_aircraft_fmu, write_map(tmp_path, data))
    logs = tmp_path / "new" / "logs"
    with pytest.raises(InputError, match="does not start where the scenario does") as exc:
        run_scenario(scn, log_dir=logs)
    assert "own UAV (NedAircraft.fmu): starts at" in str(exc.value)
    assert not (tmp_path / "new").exists()  # refused before the first step: no log folder


def test_a_map_without_targets_for_the_scenario_is_refused(tmp_path, ned_aircraft_fmu):
    scn = byo_scenario(PAIRWISE, ned_aircraft_fmu, write_map(tmp_path, ned_map(targets="none")))
    with pytest.raises(InputError, match=r"the map provides 0 target\(s\).*scenario has 1"):
        make_plant(scn)


def test_a_map_needs_an_fmu_file():
    with pytest.raises(InputError, match="applies to an FMU file"):
        parse_scenario(PAIRWISE.read_text(), overrides={"plant.map": "x.map.yaml"})


# --------------------------------------------------------------------------- shipped files


def test_shipped_example_scenario_is_pairwise_with_the_ned_plant(tmp_path, ned_aircraft_fmu):
    for f in (SCENARIOS / "byo").glob("*.yaml"):
        shutil.copy(f, tmp_path / f.name)
    shutil.copy(ned_aircraft_fmu, tmp_path / "NedAircraft.fmu")
    example = load_scenario(tmp_path / "pairwise_ned.yaml")
    base = load_scenario(PAIRWISE)
    skip = {"name", "description", "plant"}
    assert {k: v for k, v in example.spec.model_dump().items() if k not in skip} == {
        k: v for k, v in base.spec.model_dump().items() if k not in skip
    }
    plant = make_plant(example)  # the map is found beside the scenario and fits
    try:
        assert isinstance(plant, SystemPlant) and len(plant.members) == 2
    finally:
        plant.terminate()


def test_the_documented_example_map_fits_the_fmu(ned_aircraft_fmu):
    text = DOC.read_text()
    section = text[text.index("## A complete example map") :]
    block = re.search(r"```yaml\n(.*?)```", section, re.S).group(1)
    pmap = parse_port_map(block, origin="docs/byo-fmu.md")
    assert pmap.spec == parse_port_map(NED_MAP.read_text()).spec
    report = check_fmu(ned_aircraft_fmu, pmap)
    assert report.ok, report.problems


def test_an_fmu_without_a_map_points_to_plant_map(ned_aircraft_fmu):
    scn = parse_scenario(
        (ROOT / "scenarios" / "pairwise.yaml").read_text(),
        origin="pairwise.yaml",
        overrides={"plant.fmu": str(ned_aircraft_fmu)},
    )
    with pytest.raises(InputError) as info:
        make_plant(scn)
    text = str(info.value)
    assert "phi_com" in text  # the built-in name it looked for
    assert "plant.map" in text and "check-fmu" in text
