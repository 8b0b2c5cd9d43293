"""Flight-worthy avoidance: no command spikes or chatter, a graceful graze, an honest
"unavoidable", safe defaults under latency, a goal that ends.

Every figure is read from the log of a real run on the built-in FMU (the /control
topic: commanded against flown bank), not from the summary alone.
"""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np
import pytest

import guidance
from cosim.cli import main as cli
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import load_scenario, parse_scenario
from cosim.summary import command_metrics
from guidance.design import design_gains
from guidance.tracker import Tracker

ROOT = pathlib.Path(__file__).resolve().parents[2]
FLIGHT = pathlib.Path(__file__).with_name("flight")
DEG = math.pi / 180.0


def fly(path, tmp_path, **overrides):
    scn = load_scenario(path)
    if overrides:
        scn = parse_scenario(scn.path.read_text(), origin=str(path), overrides=overrides)
    res = run_scenario(scn, log_dir=tmp_path)
    log = read_log(res.log)
    return scn, res, log


def bank(log):
    """(peak |phi_com| deg, peak |phi| deg, reversals, s at a limit) from the log."""
    c = log.control
    cmd = np.column_stack([c["phi_com"], c["theta_com"]])[:-1]
    return cmd, float(np.degrees(np.max(np.abs(c["phi"]))))


@pytest.mark.parametrize(
    ("name", "entries"), [("pairwise", [95.6]), ("two_targets", [95.6, 104.0])]
)
def test_paper_scenarios_fly_without_spikes_or_chatter(tmp_path, name, entries):
    scn, res, log = fly(ROOT / "scenarios" / f"{name}.yaml", tmp_path)
    cmd, peak_phi = bank(log)
    peak_cmd, reversals, _ = command_metrics(
        cmd, scn.bank_limit_rad, scn.pitch_limit_rad, scn.step_s
    )
    assert peak_cmd <= 2.0 * peak_phi + 2.0, (peak_cmd, peak_phi)
    assert reversals <= 6
    for tr, entry in zip(res.targets, entries, strict=True):
        assert tr.predicted_conflict_s == pytest.approx(entry, abs=0.05)
        assert not tr.intruded
        assert tr.resolvable
    assert min(t.min_miss_distance_m for t in res.targets) <= 300.0  # a graze
    assert (res.peak_bank_cmd_deg, res.bank_cmd_reversals) == (pytest.approx(peak_cmd), reversals)


def test_sliding_into_the_margin_surface_is_not_a_full_deflection(tmp_path):
    """At about 80 s the UAV is millimetres inside the margin surface (10 m outside the
    true one): before, guidance said 'infeasible' and the tracker went to both limits."""
    scn, res, log = fly(FLIGHT / "crossing_margin.yaml", tmp_path)
    cmd, _ = bank(log)
    peak_cmd, _, at_limits = command_metrics(
        cmd, scn.bank_limit_rad, scn.pitch_limit_rad, scn.step_s
    )
    assert at_limits == 0.0
    assert peak_cmd <= 15.0
    assert not res.targets[0].intruded


def test_slow_data_link_head_on_gives_no_pulse_per_report(tmp_path):
    scn, _, log = fly(FLIGHT / "headon_link_1hz.yaml", tmp_path)
    cmd, peak_phi = bank(log)
    peak_cmd, reversals, _ = command_metrics(
        cmd, scn.bank_limit_rad, scn.pitch_limit_rad, scn.step_s
    )
    assert peak_cmd <= 2.0 * peak_phi + 2.0
    assert reversals <= 6


def test_latency_with_the_defaults_does_not_intrude(tmp_path):
    """A 1 Hz link, 1.5 s latency: dead-reckoning is on by default and clears it."""
    scn, res, _ = fly(FLIGHT / "popup_crossing_link.yaml", tmp_path)
    assert scn.datalink_extrapolate
    assert res.targets[0].resolvable and not res.targets[0].intruded
    assert not res.warnings


def test_latency_without_dead_reckoning_warns(tmp_path):
    _, res, _ = fly(
        FLIGHT / "popup_crossing_link.yaml", tmp_path, **{"datalink.extrapolate": False}
    )
    assert len(res.warnings) == 1 and "extrapolate" in res.warnings[0]
    assert res.targets[0].intruded  # what the warning is about


def test_unavoidable_pop_up_is_reported_unresolvable(tmp_path):
    out = tmp_path / "r.json"
    code = cli(
        [
            "run",
            str(FLIGHT / "popup_unavoidable.yaml"),
            "--log-dir",
            str(tmp_path),
            "--json",
            str(out),
            "--no-progress",
        ]
    )
    assert code == 0  # the run itself completed
    doc = json.loads(out.read_text())
    target = doc["targets"][0]
    assert target["intruded"]
    assert target["resolvable"] is False
    assert target["unresolvable_reason"] == "late-detection"
    assert target["known_from_s"] == pytest.approx(18.0)


def test_goal_is_captured_and_then_held(tmp_path):
    scn, res, log = fly(FLIGHT / "goal_then_hold.yaml", tmp_path)
    assert res.goal_reached_s is not None and res.goal_miss_m < scn.goal_capture_m
    after = log.t >= res.goal_reached_s
    phi_com = np.abs(log.control["phi_com"][after])
    assert float(np.max(phi_com)) < scn.bank_limit_rad * 0.5  # no circling at the limit
    assert not res.targets[0].intruded


def test_predicted_conflict_follows_the_goal_path():
    text = (FLIGHT / "goal_then_hold.yaml").read_text()
    scn = parse_scenario(text, overrides={"ownship.velocity_mps": [0, 60, 0]})
    straight = parse_scenario(text)
    # the start velocity points away from the goal: the prediction still uses the goal path
    from cosim.scenario import predicted_entries

    np.testing.assert_allclose(predicted_entries(scn), predicted_entries(straight))


def test_guidance_log_says_why_the_command_changed(tmp_path):
    _, _, log = fly(FLIGHT / "headon_link_1hz.yaml", tmp_path)
    causes = {m["cause"] for m in log.guidance}
    assert "new report" in causes and "start" in causes
    assert all(isinstance(m["reason"], str) for m in log.guidance)


def test_a_fraction_of_a_degree_gives_a_bank_command_of_that_order():
    """The tracker's reference path: a 0.05 deg step of the direction at 187 m/s."""
    gains = design_gains(0.5, 0.5, 0.01, 187.0)
    tr = Tracker(gains, 60 * DEG, 45 * DEG)
    V, psi = 187.0, 0.3
    peak = 0.0
    for k in range(300):
        ref = psi + (0.05 * DEG if k >= 10 else 0.0)
        phi_c, _ = tr.command_angles(ref, 0.0, psi, 0.0, 0.0, V)
        peak = max(peak, abs(phi_c))
    assert peak < 1.5 * DEG
    assert peak > 0.05 * DEG  # it does turn


def test_just_inside_the_margin_steers_like_just_outside():
    """resolve: a millimetre inside the margin surface gives nearly the grazing answer."""
    s = np.array([400.0, 400.0, 200.0])
    margin = 1.05
    v_t = np.array([0.0, 0.0, 0.0])
    nominal = np.array([1.0, 0.0, 0.0])
    y = 400.0 * margin  # on the margin surface beside the target, flying along x
    outside = guidance.resolve(
        [0, y + 1e-3, 0], 80.0, nominal, [[0, 0, 0]], [v_t], s, margin=margin
    )
    inside = guidance.resolve([0, y - 1e-3, 0], 80.0, nominal, [[0, 0, 0]], [v_t], s, margin=margin)
    assert inside.status == "recovering"
    angle = math.acos(min(1.0, float(inside.direction @ outside.direction)))
    assert angle < 0.5 * DEG
    deeper = guidance.resolve(
        [0, 0.5 * (400 + y), 0], 80.0, nominal, [[0, 0, 0]], [v_t], s, margin=margin
    )
    assert deeper.direction[1] > inside.direction[1]  # deeper: steers out harder
