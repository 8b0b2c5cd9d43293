"""Exact mode respects the pitch limit: a late detection no longer ends in an intrusion.

Before guidance.envelope, two_targets.yaml with both targets first reported at 40 s had
exact mode ask for a 46.5 deg dive against a 45 deg pitch limit; the UAV held 45 deg
and entered target 1's region by 124 m.
"""

from __future__ import annotations

import math
import pathlib

import pytest

from cosim.run import run_scenario
from cosim.scenario import parse_scenario

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("appear_s", [40.0, 60.0])
def test_late_reports_two_targets_exact_mode_no_intrusion(appear_s, plant_fmu2):
    path = ROOT / "scenarios" / "two_targets.yaml"
    scn = parse_scenario(
        path.read_text(),
        origin=str(path),
        path=path,
        overrides={
            "guidance.mode": "exact",
            "targets[0].appear_s": appear_s,
            "targets[1].appear_s": appear_s,
        },
    )
    res = run_scenario(scn, log=False)
    assert res.status == "complete"
    for t in res.targets:
        assert not t.intruded, f"{t.name}: intruded by {t.max_intrusion_m:.1f} m"
        assert t.min_miss_distance_m > 0.0
    assert res.peak_bank_deg <= math.degrees(scn.bank_limit_rad) + 1e-6
