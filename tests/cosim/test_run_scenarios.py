"""Issue 5 acceptance on the real plant FMU: the paper's encounters and every scenario."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

from cosim.log.reader import read_log
from cosim.margins import scenario_margin
from cosim.run import run_scenario
from cosim.scenario import load_scenario

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))


def _brute_miss(p: np.ndarray, c: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Distance to a densely sampled ellipsoid surface (independent of guidance)."""
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 721), np.linspace(0, np.pi, 361))
    surf = np.stack(
        [s[0] * np.cos(u) * np.sin(v), s[1] * np.sin(u) * np.sin(v), s[2] * np.cos(v)], axis=-1
    ).reshape(-1, 3)
    return np.array(
        [np.min(np.linalg.norm(surf - (pi - ci), axis=1)) for pi, ci in zip(p, c, strict=True)]
    )


@pytest.fixture(scope="module")
def pairwise(tmp_path_factory):
    out = tmp_path_factory.mktemp("logs")
    result = run_scenario(ROOT / "scenarios" / "pairwise.yaml", log_dir=out)
    return result, read_log(result.log)


def test_pairwise_prediction_and_grazing(pairwise):
    result, _ = pairwise
    (t1,) = result.targets
    assert t1.predicted_conflict_s == pytest.approx(95.6, abs=0.3)
    assert not t1.intruded
    scn = load_scenario(ROOT / "scenarios" / "pairwise.yaml")
    margin_m = (scenario_margin(scn) - 1.0) * float(scn.targets[0].semi_axes.max())
    assert 0.0 < t1.min_miss_distance_m <= margin_m
    assert t1.min_miss_distance_m < 300.0
    # the paper reports the closest point near 98 s; the grazing pass is just after entry
    assert 95.0 < t1.time_of_min_miss_s < 106.0


def test_pairwise_no_intrusion_from_logged_positions(pairwise):
    result, log = pairwise
    own = np.column_stack([log.own["x"], log.own["y"], log.own["z"]])
    tgt = log.targets["target1"]
    centre = np.column_stack([tgt["x"], tgt["y"], tgt["z"]])
    s = np.array([2000.0, 1500.0, 1000.0])
    inside = np.sum(((own - centre) / s) ** 2, axis=1)
    assert np.all(inside > 1.0), "the UAV entered target 1's ellipsoid"
    # the logged closest approach, recomputed against a sampled surface
    j = int(np.argmin(inside))
    window = slice(max(j - 50, 0), j + 50)
    brute = _brute_miss(own[window], centre[window], s)
    assert brute.min() == pytest.approx(result.targets[0].min_miss_distance_m, abs=2.0)
    assert len(log.t) == result.steps + 1
    assert log.status == "complete" and not log.truncated


def test_two_targets():
    result = run_scenario(ROOT / "scenarios" / "two_targets.yaml", log=False)
    t1, t2 = result.targets
    assert t1.predicted_conflict_s == pytest.approx(95.6, abs=0.3)
    assert t2.predicted_conflict_s == pytest.approx(104.0, abs=0.3)
    assert not t1.intruded and not t2.intruded
    assert result.status == "complete"


@pytest.mark.parametrize("path", SCENARIOS, ids=lambda p: p.stem)
def test_every_scenario_runs_clean(path):
    result = run_scenario(path, log=False)
    assert result.status == "complete"
    assert result.steps == load_scenario(path).n_steps
    for tr in result.targets:
        assert not tr.intruded, f"{path.stem}: {tr.name} intruded by {tr.max_intrusion_m:.1f} m"
