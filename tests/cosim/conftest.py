"""Fixtures of the cosim tests: reference runs shared by the controller-FMU test files."""

from __future__ import annotations

import pathlib

import pytest

from cosim.run import run_scenario
from cosim.scenario import parse_scenario

SCENARIOS = pathlib.Path(__file__).resolve().parents[2] / "scenarios"


class _Final:
    """Observer that keeps the own position of the last step."""

    def simulation_initialized(self, ctx) -> None:
        pass

    def step_complete(self, rec) -> None:
        self.position = rec.own[:3].copy()

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass


@pytest.fixture(scope="session")
def python_controller_runs():
    """``{name: (RunResult, final own position)}`` of `cosim run` with the built-in Python
    controller on pairwise and two_targets (no log)."""
    out = {}
    for name in ("pairwise", "two_targets"):
        path = SCENARIOS / f"{name}.yaml"
        scn = parse_scenario(path.read_text(), path=path, overrides={"log.mcap": False})
        final = _Final()
        out[name] = (run_scenario(scn, observers=[final]), final.position)
    return out
