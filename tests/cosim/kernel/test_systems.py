"""The compiled loop over several FMUs: a port-mapped plant and target FMUs.

The kernel reads every FMU of a `cosim.slaves.system.SystemPlant` and converts their
outputs into the master's roles itself (a gather, a scale and an offset, then the
derived heading, velocity and V_H); the Python loop (`PythonSteps` over
`SystemPlant.read`) is the oracle: every run logs the same bytes in both loops. Its two
derived functions are checked against Python's on random values, bit for bit.
"""

from __future__ import annotations

import ctypes
import math
import pathlib
import random
import shutil

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader

from cosim.kernel.binding import load_kernel
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from cosim.slaves.system import TAU

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = ROOT / "scenarios"
NED_MAP = SCENARIOS / "byo" / "ned_aircraft.map.yaml"


def messages(path: pathlib.Path) -> list[tuple[str, int, bytes]]:
    with open(path, "rb") as f:
        return [
            (ch.topic, m.log_time, m.data)
            for _, ch, m in make_reader(f).iter_messages()
            if ch.topic != "/timing"  # wall clock
        ]


def both_loops(scn_path, tmp_path, monkeypatch, **overrides):
    """The scenario flown by the Python loop and by the compiled one: their logs."""
    logs = {}
    for loop in ("python", "compiled"):
        if loop == "python":
            monkeypatch.setenv("COSIM_KERNEL", "0")
        else:
            monkeypatch.delenv("COSIM_KERNEL", raising=False)
        scn = parse_scenario(
            scn_path.read_text(), origin=str(scn_path), path=scn_path, overrides=overrides
        )
        res = run_scenario(scn, log_dir=tmp_path / loop, progress=False)
        logs[loop] = pathlib.Path(res.log)
    prov = {loop: read_log(log).metadata["provenance"] for loop, log in logs.items()}
    assert prov["python"]["step_loop"] == "python (COSIM_KERNEL is off)"
    assert prov["compiled"]["step_loop"] == "compiled", prov["compiled"]["step_loop"]
    a, b = messages(logs["python"]), messages(logs["compiled"])
    assert len(a) == len(b) > 0
    return a, b


def write_map(tmp_path: pathlib.Path, data: dict) -> pathlib.Path:
    path = tmp_path / "plant.map.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def test_the_kernels_hypot_and_heading_wrap_are_pythons_bit_for_bit():
    """V_H is math.hypot (CPython's correctly rounded one, not libm's) and the heading
    wrap is cosim.slaves.system's, on random velocities and headings of every scale."""
    from cosim.slaves import system

    lib, why = load_kernel()
    assert lib is not None, why
    rng = random.Random(28)
    special = [0.0, -0.0, 5e-324, -5e-324, 2.2e-308, 1e-300, 1e300, 1.7e308, 3.0, 4.0]
    pairs = [(a, b) for a in special for b in special]
    for _ in range(200_000):
        a = rng.uniform(-1, 1) * 10 ** rng.uniform(-6, 4)
        b = a * rng.uniform(0.99, 1.01) if rng.random() < 0.2 else rng.uniform(-300, 300)
        pairs.append((a, b))
    bad = [(a, b) for a, b in pairs if lib.cosim_hypot(a, b) != math.hypot(a, b)]
    assert not bad, bad[:5]
    assert math.isnan(lib.cosim_hypot(math.nan, 1.0))
    assert lib.cosim_hypot(math.inf, math.nan) == math.inf
    psis = [0.0, -0.0, math.pi, -math.pi, TAU, -TAU, 3 * math.pi, -3 * math.pi, 1e6]
    psis += [rng.uniform(-50, 50) for _ in range(100_000)]
    psis += [math.radians(rng.uniform(-720, 720)) for _ in range(50_000)]
    wrap = system._wrap
    bad = [p for p in psis if ctypes.c_double(lib.cosim_wrap_heading(p)).value != wrap(p)]
    assert not bad, bad[:5]
    # -0.0 stays -0.0, as in Python
    assert math.copysign(1.0, lib.cosim_wrap_heading(-0.0)) == math.copysign(1.0, wrap(-0.0))


def test_a_port_mapped_plant_runs_compiled_and_logs_the_same_bytes(
    tmp_path, monkeypatch, plant_fmu2, identity_map
):
    """The built-in FMU as a third-party one (every role through the map, target 1 from
    the same FMU): one FMU, the roles converted by the kernel."""
    path = write_map(tmp_path, identity_map())
    a, b = both_loops(
        SCENARIOS / "pairwise.yaml",
        tmp_path,
        monkeypatch,
        **{"plant.fmu": str(plant_fmu2), "plant.map": str(path), "simulation.duration_s": 60},
    )
    assert a == b


def test_target_fmus_run_compiled_and_log_the_same_bytes(
    tmp_path, monkeypatch, plant_fmu2, identity_map
):
    """Own UAV mapped from the built-in FMU 2.0, both targets from a second instance of
    the built-in plant (FMI 3.0): two FMUs stepped by the kernel, of two FMI versions."""
    path = write_map(tmp_path, identity_map("builtin"))
    a, b = both_loops(
        SCENARIOS / "two_targets.yaml",
        tmp_path,
        monkeypatch,
        **{"plant.fmu": str(plant_fmu2), "plant.map": str(path)},
    )
    assert a == b


def _traffic_slot(k: int) -> dict:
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


@pytest.mark.parametrize("velocity", ["components", "polar"])
def test_units_and_frames_are_converted_alike_in_both_loops(
    velocity, tmp_path, monkeypatch, ned_aircraft_fmu, ned_traffic_fmu
):
    """Three FMUs from two exporters (NedAircraft and NedTraffic exported with pythonfmu,
    the built-in plant): NED axes, feet, knots, ft/min, degrees and a compass heading,
    the velocity as components or as heading, flight-path angle and speed. pythonfmu's
    FMUs are C libraries that call their Python model: the kernel calls them as any."""
    shutil.copy(ned_aircraft_fmu, tmp_path / "NedAircraft.fmu")
    shutil.copy(ned_traffic_fmu, tmp_path / "NedTraffic.fmu")
    data = yaml.safe_load(NED_MAP.read_text())
    if velocity == "polar":
        own = data["ownship"]
        del own["velocity"]
        own["flight_path"] = {"var": "gamma_deg", "unit": "deg"}
        own["speed"] = {"var": "airspeed_kt", "unit": "kt"}
    data["targets"] = [
        {"fmu": "builtin", "count": 1},
        {"fmu": "NedTraffic.fmu", "slots": [_traffic_slot(1)]},
    ]
    path = write_map(tmp_path, data)
    a, b = both_loops(
        SCENARIOS / "two_targets.yaml",
        tmp_path,
        monkeypatch,
        **{
            "plant.fmu": str(tmp_path / "NedAircraft.fmu"),
            "plant.map": str(path),
            "simulation.duration_s": 30,
        },
    )
    assert a == b


def test_the_kernel_plan_gathers_what_read_converts(plant_fmu2, identity_map, tmp_path):
    """`SystemPlant.kernel_plan` names, for every role, the output `read` takes it from
    and the same factors: the gather applied by hand to the slaves' buffers is `read`."""
    from cosim.slaves.factory import make_plant

    path = write_map(tmp_path, identity_map("builtin"))
    scn_path = SCENARIOS / "two_targets.yaml"
    scn = parse_scenario(
        scn_path.read_text(),
        path=scn_path,
        overrides={"plant.fmu": str(plant_fmu2), "plant.map": str(path), "log.mcap": False},
    )
    plant = make_plant(scn)
    try:
        plant.setup(scn)
        own, targets = (a.copy() for a in plant.read())
        plan = plant.kernel_plan()
        ys = [s.read().copy() for s in plant.slaves]
        gathered = np.array([ys[m][i] for m, i in plan["own_src"]])
        own9 = gathered * np.array(plan["own_scale"]) + np.array(plan["own_offset"])
        assert own9[:3].tolist() == own[:3].tolist()
        tg = np.array([ys[m][i] for m, i in plan["target_src"]]) * np.array(plan["target_scale"])
        assert tg.tolist() == targets.ravel().tolist()
        assert {m for m, _ in plan["target_src"]} == {1}  # both targets: the second FMU
        assert plant.last_read()[0] is plan["own_buf"]
    finally:
        plant.terminate()


def test_the_look_ahead_on_a_mapped_plant_with_a_target_fmu_flies_the_same(
    tmp_path, monkeypatch, plant_fmu2, identity_map
):
    """guidance.verify: plant saves and restores both FMUs at a decision and flies ahead
    from Python; the kernel then goes on from the restored roles: the same log bytes."""
    path = write_map(tmp_path, identity_map("builtin"))
    a, b = both_loops(
        SCENARIOS / "pairwise.yaml",
        tmp_path,
        monkeypatch,
        **{
            "plant.fmu": str(plant_fmu2),
            "plant.map": str(path),
            "guidance.verify": "plant",
            "simulation.duration_s": 60,
        },
    )
    assert a == b


def test_an_fmu_whose_calls_are_not_c_functions_keeps_the_python_loop(
    tmp_path, monkeypatch, plant_fmu2, identity_map
):
    """A target FMU whose calls the kernel cannot make itself (a test wraps one in
    Python): the run takes the Python loop and its provenance says which FMU and why."""
    from cosim.slaves.fmu import FMUSlave

    real = FMUSlave.c_interface

    def c_interface(self):
        return None if self.name == "targets1" else real(self)

    monkeypatch.setattr(FMUSlave, "c_interface", c_interface)
    monkeypatch.delenv("COSIM_KERNEL", raising=False)
    path = write_map(tmp_path, identity_map("builtin"))
    scn_path = SCENARIOS / "pairwise.yaml"
    scn = parse_scenario(
        scn_path.read_text(),
        path=scn_path,
        overrides={
            "plant.fmu": str(plant_fmu2),
            "plant.map": str(path),
            "simulation.duration_s": 2,
        },
    )
    res = run_scenario(scn, log_dir=tmp_path, progress=False)
    step_loop = read_log(res.log).metadata["provenance"]["step_loop"]
    assert step_loop == "python (the calls of FMU 'targets1' are not its C functions)"
