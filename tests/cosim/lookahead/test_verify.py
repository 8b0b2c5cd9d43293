"""Issue 16: the plant-verified look-ahead (guidance.verify: plant | model | off).

Saved FMU states restore bit for bit (FMI 2 and 3, every member of a multi-FMU system);
a late geometry that intrudes at margin 1.0 clears once its plan is flown ahead; a run
whose predictions were never needed logs what the unverified run logs; an FMU that
cannot save its state falls back to the model, with a note. The fault inside a fly-ahead
is in tests/reliability/test_verify_faults.py.
"""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest
import yaml
from mcap.reader import make_reader

from cosim.errors import InputError
from cosim.log.layouts import VERIFY_TOPIC
from cosim.log.reader import read_log
from cosim.lookahead.verify import GUARD_M
from cosim.run import run_scenario
from cosim.scenario import parse_scenario
from cosim.slaves.factory import fmu_plant, make_plant
from cosim.slaves.fmucheck import check_fmu
from cosim.slaves.python_plant import python_plant
from cosim.studies.encounters import EncounterConfig, generate

ROOT = pathlib.Path(__file__).resolve().parents[3]

# the acceptance sweep's generator: 40 s, CPA at 55-75 %, detection 0.5-8 s ahead
CFG = EncounterConfig(duration_s=40.0, lead_s=(0.5, 8.0), cpa_fraction=(0.55, 0.75))


def encounter(kind: str, index: int, seed: int = 77, **over) -> object:
    enc = generate(kind, index, seed, CFG)
    return parse_scenario(enc.scenario, overrides={"guidance.margin": 1.0, **over})


def steps(plant, k0: int, k1: int, h: float) -> np.ndarray:
    """Step the plant from k0 to k1 under a turning command; the outputs after each."""
    out = []
    for k in range(k0, k1):
        plant.write(0.4 * math.sin(0.05 * k), 0.1 * math.cos(0.03 * k))
        plant.do_step(k * h, h)
        own, targets = plant.read()
        out.append(np.concatenate([own, targets.ravel()]))
    return np.array(out)


# --------------------------------------------------------------------------- state


@pytest.mark.parametrize("version", [2, 3])
def test_a_restored_state_steps_again_bit_for_bit(version, plant_fmu2, plant_fmu3):
    scn = encounter("crossing", 1)
    plant = fmu_plant(plant_fmu2 if version == 2 else plant_fmu3, scn)
    assert plant.can_save_state
    try:
        plant.setup(scn)
        h = scn.step_s
        steps(plant, 0, 50, h)
        plant.save_state()
        first = steps(plant, 50, 250, h)
        for _ in range(2):  # the saved state stays: restore it again and again
            plant.restore_state()
            again = steps(plant, 50, 250, h)
            assert first.tobytes() == again.tobytes()
        plant.restore_state()
        plant.save_state()  # a new save replaces the old one
        assert steps(plant, 50, 60, h).tobytes() == first[:10].tobytes()
    finally:
        plant.terminate()


def test_a_system_saves_and_restores_every_member(plant_fmu2, tmp_path, identity_map):
    path = tmp_path / "identity.map.yaml"
    path.write_text(yaml.safe_dump(identity_map("builtin")))
    enc = generate("head-on", 0, 77, CFG)
    over = {"plant.fmu": str(plant_fmu2), "plant.map": str(path), "guidance.margin": 1.0}
    scn = parse_scenario(enc.scenario, overrides=over)
    plant = make_plant(scn)
    assert len(plant.members) == 2 and plant.can_save_state
    try:
        plant.setup(scn)
        steps(plant, 0, 20, scn.step_s)
        plant.save_state()
        first = steps(plant, 20, 120, scn.step_s)
        plant.restore_state()
        assert steps(plant, 20, 120, scn.step_s).tobytes() == first.tobytes()
    finally:
        plant.terminate()


# --------------------------------------------------------------------------- the look-ahead


def test_a_late_geometry_that_grazes_at_margin_1_clears_by_the_guard_when_verified(
    plant_fmu2, trace
):
    """A head-on target reported 3.2 s before the straight-path entry: guidance alone at
    margin 1.0 grazes the true region (the tracker flies the late turn without a
    reference model's lag, to a few centimetres); flown ahead on the plant, the plan is
    found to pass closer than the guard and is moved out until the flown track clears."""
    runs = {}
    for verify in ("off", "plant"):
        scn = encounter("head-on", 0, **{"guidance.verify": verify})
        runs[verify] = run_scenario(scn, log=False, plant=fmu_plant(plant_fmu2, scn))
    (off,), (on,) = runs["off"].targets, runs["plant"].targets
    assert off.resolvable and on.resolvable
    assert off.min_miss_distance_m < 0.5 * GUARD_M  # grazes without verification
    assert on.min_miss_distance_m >= GUARD_M  # clears with it, by the guard
    # at the cost of a few metres of path
    assert runs["off"].path_deviation_m < runs["plant"].path_deviation_m
    assert runs["plant"].path_deviation_m < runs["off"].path_deviation_m + 10.0


def test_the_prediction_is_the_flight(plant_fmu2, tmp_path, lichtblick_definitions):
    """In plant mode, with targets at constant velocity, what the chosen try predicted is
    what the run then flies: the logged clearance and polyline match the flight."""
    scn = encounter("head-on", 0, **{"guidance.verify": "plant", "log.mcap": True})
    res = run_scenario(scn, log_dir=tmp_path, plant=fmu_plant(plant_fmu2, scn))
    log = read_log(res.log)
    assert log.metadata["provenance"]["verify"] == "plant"
    msgs = verify_messages(res.log)
    assert msgs and msgs[0][1]["trigger"] == "first plan"
    t, first = msgs[0]
    assert first["mode"] == "plant"
    # guidance's own plan at margin 1.0 grazes the true region: by design too close, not
    # flown; the first try moves it out to AIM_M and clears (the tracker with its rate
    # estimate flies the turn closely enough: no other candidate is needed)
    assert first["skipped"] == {"margin": 1.0, "designed_clearance_m": 0.0}
    assert first["tries"][0]["margin"] > 1.0 and first["tries"][0]["shaped"]
    assert first["tries"][0]["cleared"] and first["cleared"] and first["chosen"] == 0
    chosen = first["tries"][first["chosen"]]
    assert chosen["margin"] == first["margin"]
    (tr,) = res.targets
    assert first["clearance_m"]["t1"] == pytest.approx(tr.min_miss_distance_m, abs=1e-6)
    # every message fits its schema, which Lichtblick's parser accepts (one type a field)
    import jsonschema

    from cosim.log.layouts import VERIFY_SCHEMA

    lichtblick_definitions(VERIFY_SCHEMA)
    for _, m in msgs:
        jsonschema.Draft202012Validator(VERIFY_SCHEMA).validate(m)
    # every 0.5 s (25 steps), then the last point
    poly = np.array([[p["x"], p["y"], p["z"]] for p in first["polyline"]])[:-1]
    k = int(np.searchsorted(log.t, t - 1e-9))
    own = log.own_pos[k : k + 25 * len(poly) : 25]
    assert len(own) == len(poly) > 5
    np.testing.assert_allclose(poly, own, rtol=0, atol=1e-6)


def verify_messages(path) -> list[tuple[float, dict]]:
    out = []
    with open(path, "rb") as f:
        for _, _, msg in make_reader(f).iter_messages(topics=[VERIFY_TOPIC]):
            out.append((msg.log_time / 1e9, json.loads(msg.data)))
    return out


def topic_messages(path, skip=("/timing", VERIFY_TOPIC)) -> dict:
    out: dict = {}
    with open(path, "rb") as f:
        for _, ch, msg in make_reader(f).iter_messages(log_time_order=True):
            if ch.topic not in skip:
                out.setdefault(ch.topic, []).append((msg.log_time, msg.data))
    return out


def test_a_run_whose_predictions_were_never_needed_is_the_unverified_run(plant_fmu2, tmp_path):
    """Detected 8 s ahead and flown at margin 1.1, every plan clears as guidance made it:
    every topic but /timing (and the new /guidance/verify) is the same, byte for byte."""
    logs = {}
    for verify in ("off", "plant"):
        over = {"guidance.verify": verify, "guidance.margin": 1.1, "log.mcap": True}
        scn = encounter("head-on", 30, **over)
        res = run_scenario(scn, log_dir=tmp_path / verify, plant=fmu_plant(plant_fmu2, scn))
        logs[verify] = res.log
    msgs = verify_messages(logs["plant"])
    assert msgs and all(m["chosen"] == 0 and m["tries"][0]["margin"] == 1.1 for _, m in msgs)
    assert not verify_messages(logs["off"])
    assert topic_messages(logs["plant"]) == topic_messages(logs["off"])


def test_model_mode_flies_like_plant_mode_on_the_builtin_plant(plant_fmu3):
    """The plant's equations (model mode) predict the built-in FMU (FMI 3.0 here) to
    rounding, so both modes choose the same plans."""
    results = []
    for verify in ("plant", "model"):
        scn = encounter("vertical", 3, **{"guidance.verify": verify, "plant.fmi_version": 3})
        results.append(run_scenario(scn, log=False, plant=fmu_plant(plant_fmu3, scn)))
    (a,), (b,) = results[0].targets, results[1].targets
    assert a.min_miss_distance_m >= GUARD_M
    assert b.min_miss_distance_m == pytest.approx(a.min_miss_distance_m, abs=1e-6)


def test_a_plant_that_cannot_save_its_state_falls_back_to_the_model_with_a_note():
    scn = encounter("head-on", 0, **{"guidance.verify": "plant"})
    plant = python_plant(scn)
    plant.slave.can_save_state = False
    res = run_scenario(scn, log=False, plant=plant)
    assert any("verify: model" in w and "cannot save" in w for w in res.warnings)
    (tr,) = res.targets
    assert tr.min_miss_distance_m >= GUARD_M  # the model flew ahead instead


def test_a_third_party_fmu_without_state_flies_ahead_on_the_model(ned_aircraft_fmu, tmp_path):
    """NedAircraft.fmu (pythonfmu, canGetAndSetFMUstate false) through the NED map:
    check-fmu says model, the run falls back to it and records it in its provenance."""
    ned_map = ROOT / "scenarios" / "byo" / "ned_aircraft.map.yaml"
    report = check_fmu(ned_aircraft_fmu, ned_map)
    assert report.verify_mode == "model" and report.no_state == (ned_aircraft_fmu.name,)
    assert "guidance.verify: model" in report.format(variables=False)
    over = {
        "plant.fmu": str(ned_aircraft_fmu),
        "plant.map": str(ned_map),
        "guidance.verify": "plant",
        "log.mcap": True,
    }
    scn = encounter("head-on", 0, **over)
    res = run_scenario(scn, log_dir=tmp_path)
    assert res.status == "complete"
    assert any("verify: model" in w for w in res.warnings)
    prov = read_log(res.log).metadata["provenance"]
    assert prov["verify"] == "model" and "cannot save" in prov["notes"]
    assert {m["mode"] for _, m in verify_messages(res.log)} == {"model"}
    (tr,) = res.targets
    assert tr.min_miss_distance_m > 0.0  # the model is close to this aircraft, not exact


def test_check_fmu_says_the_builtin_plant_flies_ahead_on_itself(plant_fmu2, plant_fmu3):
    for fmu in (plant_fmu2, plant_fmu3):
        report = check_fmu(fmu)
        assert report.verify_mode == "plant"
        assert "guidance.verify: plant" in report.format(variables=False)


# --------------------------------------------------------------------------- the key


def test_the_verify_key():
    base = generate("head-on", 0, 77, CFG).scenario
    assert parse_scenario(base).verify == "off"  # the default: every result as before
    for text, value in (("plant", "plant"), ("model", "model"), ("off", "off")):
        data = {**base, "guidance": {**base["guidance"], "verify": yaml.safe_load(text)}}
        assert parse_scenario(data).verify == value
    with pytest.raises(InputError, match=r"guidance\.verify"):
        parse_scenario({**base, "guidance": {"verify": "fmu"}})


def test_encounters_take_guidance_verify_like_any_key():
    import argparse

    from cosim.cli.encounters import build, register

    parser = argparse.ArgumentParser()
    register(parser.add_subparsers())

    def args(*extra):  # the command line's own defaults, so the test follows its options
        base = ["encounters", "--kind", "head-on", "--n", "2", "--seed", "1"]
        return parser.parse_args([*base, "--duration", "40", "--lead", "0.5,8", *extra])

    _, _, fixed, axes = build(args("--margin", "1.0", "--set", "guidance.verify=plant"))
    assert fixed["guidance.verify"] == "plant" and not axes
    # the alias; a bare off is YAML's false
    _, _, fixed, axes = build(args("--margin", "1.0", "--vary", "verify=off,model"))
    assert axes[0].keys == ("guidance.verify",) and axes[0].values == ("off", "model")


def test_the_prediction_holds_with_a_sampled_delayed_link_without_dead_reckoning():
    """scenarios/late_detection.yaml: reports at 1 Hz, 0.5 s late, not dead-reckoned. The
    fly-ahead emulates that link on the reports' prediction, so guidance's decisions in
    the run are those predicted: one verification, never one for a departure from it."""
    path = ROOT / "scenarios" / "late_detection.yaml"
    over = {"guidance.verify": "model", "log.mcap": False, "simulation.duration_s": 110}
    scn = parse_scenario(path.read_text(), overrides=over)
    reports = []

    class Reports:
        def simulation_initialized(self, ctx):
            pass

        def step_complete(self, rec):
            if rec.verify is not None:
                reports.append(rec.verify)

        def simulation_finished(self, status, error):
            pass

    run_scenario(scn, plant=python_plant(scn), observers=[Reports()])
    assert [r.trigger for r in reports] == ["first plan"]
    assert reports[0].cleared and reports[0].chosen == 0


def test_the_look_ahead_needs_the_builtin_controller():
    """guidance.verify flies the built-in controller ahead: with controller.fmu it is an
    input error, not silently ignored."""
    base = generate("head-on", 0, 77, CFG).scenario
    data = {
        **base,
        "guidance": {**base["guidance"], "verify": "plant"},
        "controller": {"fmu": "controller.fmu"},
    }
    with pytest.raises(InputError, match=r"guidance\.verify"):
        parse_scenario(data)
