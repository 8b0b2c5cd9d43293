"""The lag-aware margin rule (``guidance.margin: auto``)."""

from __future__ import annotations

import pathlib

import pytest

from cosim.errors import InputError
from cosim.margins import C0_S, C_TAU, auto_margin, delay_s, lag_clearance_m, scenario_margin
from cosim.scenario import load_scenario, parse_scenario

ROOT = pathlib.Path(__file__).resolve().parents[2]
BASE = {
    "ownship": {"position_m": [0, 0, 1000], "velocity_mps": [100, 0, 0]},
    "targets": [{"position_m": [5000, 0, 1000], "semi_axes_m": [400, 300, 200]}],
    "guidance": {"margin": "auto"},
    "simulation": {"step_s": 0.02, "duration_s": 10},
}


def _scn(**overrides):
    return parse_scenario(BASE, overrides=overrides or None)


def test_auto_is_accepted_and_resolved():
    scn = _scn()
    assert scn.margin == "auto"
    assert scenario_margin(scn) == auto_margin(scn)
    assert scenario_margin(_scn(**{"guidance.margin": 1.2})) == 1.2
    with pytest.raises(InputError, match=r"guidance\.margin"):
        _scn(**{"guidance.margin": "automatic"})
    with pytest.raises(InputError, match=r"guidance\.margin"):
        _scn(**{"guidance.margin": 0.9})


def test_rule_value():
    scn = _scn()
    # tau 0.5, step 0.02, guidance every 0.1 s, ideal link: d = V (C0 + C_TAU tau + 0.12)
    assert delay_s(scn) == pytest.approx(0.12)
    d = 100.0 * (C0_S + C_TAU * 0.5 + 0.12)
    assert lag_clearance_m(scn) == pytest.approx(d)
    assert auto_margin(scn) == pytest.approx(1.0 + d / 200.0)


def test_rule_grows_with_lag_delays_and_speed_and_shrinks_with_size():
    m = auto_margin(_scn())
    assert auto_margin(_scn(**{"ownship.tau_phi_s": 1.0})) > m
    assert auto_margin(_scn(**{"ownship.tau_theta_s": 1.0})) > m
    assert auto_margin(_scn(**{"simulation.step_s": 0.05})) > m
    assert auto_margin(_scn(**{"guidance.rate_hz": 2})) > m
    assert auto_margin(_scn(**{"datalink.latency_s": 0.5})) > m
    assert auto_margin(_scn(**{"datalink.rate_hz": 1})) > m
    assert auto_margin(_scn(**{"ownship.velocity_mps": [150, 0, 0]})) > m
    assert auto_margin(_scn(**{"targets[0].semi_axes_m": [800, 600, 400]})) < m


def test_rule_is_clipped_and_handles_no_targets():
    huge = _scn(**{"ownship.tau_phi_s": 50.0, "targets[0].semi_axes_m": [10, 10, 10]})
    assert auto_margin(huge) == 10.0
    assert auto_margin(parse_scenario({**BASE, "targets": []})) == 1.0


def test_auto_margin_in_a_scenario_file(tmp_path):
    text = (ROOT / "scenarios" / "late_detection.yaml").read_text()
    path = tmp_path / "late_auto.yaml"
    path.write_text(text.replace("margin: 1.05", "margin: auto"))
    scn = load_scenario(path)
    assert scn.margin == "auto"
    m = scenario_margin(scn)
    # V = 187 m/s, tau 0.5, step 0.01, 10 Hz guidance, 0.5 s latency, 1 Hz link
    d = 187.0 * (C0_S + C_TAU * 0.5 + 0.01 + 0.1 + 0.5 + 1.0)
    assert m == pytest.approx(1.0 + d / 1000.0, rel=1e-3)
