"""Late turns towards the own UAV for the uniform encounter model (``--turn-rate``)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.errors import InputError
from cosim.scenario import parse_scenario
from cosim.studies.encounters import KINDS, EncounterConfig, generate, generate_many

CFG = EncounterConfig(turn_rate_dps=(3.0, 6.0), turn_start_s=(3.0, 10.0))


@pytest.mark.parametrize("kind", ["head-on", "crossing", "overtaking", "vertical"])
def test_turn_starts_late_turns_towards_the_own_uav_and_keeps_the_geometry(kind):
    for i in range(20):
        plain = generate(kind, i, 5)
        enc = generate(kind, i, 5, CFG)
        tgt, ref = enc.scenario["targets"][0], plain.scenario["targets"][0]
        assert tgt["position_m"] == ref["position_m"] and tgt["velocity_mps"] == ref["velocity_mps"]
        (m,) = tgt["manoeuvres"]
        t_cpa = enc.labels["t_cpa_s"]
        assert 3.0 - 0.02 <= t_cpa - m["at_s"] <= 10.0 + 0.03 or m["at_s"] == 0.0
        assert 3.0 <= abs(m["turn_rate_dps"]) <= 6.0
        # towards: the turn shrinks the angle between the target's velocity and the line
        # of sight to the own UAV at the turn's start
        own0 = np.array(enc.scenario["ownship"]["position_m"])
        own_v = np.array(enc.scenario["ownship"]["velocity_mps"])
        p, v = np.array(tgt["position_m"]), np.array(tgt["velocity_mps"])
        t = m["at_s"]
        los = (own0 + own_v * t - (p + v * t))[:2]
        ang = math.radians(m["turn_rate_dps"]) * 1e-3  # a millisecond of the turn
        v2 = np.array(
            [
                v[0] * math.cos(ang) - v[1] * math.sin(ang),
                v[0] * math.sin(ang) + v[1] * math.cos(ang),
            ]
        )

        def angle(a, b):
            return math.acos(np.clip(a @ b / np.linalg.norm(a) / np.linalg.norm(b), -1, 1))

        assert angle(v2, los) < angle(v[:2], los)
        assert m["vertical_rate_mps"] == pytest.approx(v[2])


def test_turning_encounters_load_and_bad_ranges_are_refused():
    for enc in generate_many(list(KINDS), 15, 3, CFG):
        scn = parse_scenario(enc.scenario, origin="test")
        assert all(len(t.manoeuvres) == 1 for t in scn.targets)
    with pytest.raises(InputError, match="--turn-rate"):
        generate_many(["head-on"], 2, 1, EncounterConfig(turn_rate_dps=(0.0, 3.0)))


def test_cli_turn_rate_is_for_the_uniform_model(capsys):
    from cosim.cli import main

    assert main(["encounters", "--model", "uncor", "--turn-rate", "3,6", "--n", "2"]) == 2
    assert "--turn-rate are for --model uniform" in capsys.readouterr().err
