"""One way from a scenario to its controller: the built-in one, or a controller FMU."""

from __future__ import annotations

import pathlib

from cosim.controller.base import Controller
from cosim.controller.builtin import PythonController
from cosim.controller.export import default_map
from cosim.controller.fmu import FMUController
from cosim.errors import InputError
from cosim.portschema import ControllerMap, load_controller_map, parse_controller_map, resolve_fmu
from cosim.scenario import Scenario
from cosim.slaves.fmucheck import check_fmu, read_fmu

__all__ = ["fmu_controller", "make_controller"]


def fmu_controller(scn: Scenario) -> FMUController:
    """The scenario's ``controller.fmu`` through ``controller.map`` (both relative to the
    scenario file). Without a map the FMU must offer an exported UavController's
    variable names (`cosim.controller.export.default_map`).

    The FMU is checked against the map first (`cosim.slaves.fmucheck.check_fmu`);
    every problem is reported at once as an InputError before anything is instantiated.
    """
    base = scn.path.parent if scn.path is not None else pathlib.Path.cwd()
    path = resolve_fmu(scn.controller_fmu, base)
    if scn.controller_map is not None:
        cmap: ControllerMap = load_controller_map(resolve_fmu(scn.controller_map, base))
    else:
        md = read_fmu(path)  # the slots an exported controller has: its known flags
        slots = sum(1 for v in md.modelVariables if v.name.endswith("_known"))
        data = default_map(max(slots, len(scn.targets)))
        data["parameters"] = {}
        cmap = parse_controller_map(
            data, origin=f"{path.name} (no controller.map: UavController names)"
        )
    report = check_fmu(path, cmap)
    if report.problems:
        text = report.problem_text()
        if scn.controller_map is None:
            text += (
                "\nwithout controller.map the FMU must offer an exported UavController's "
                "variable names; for any other FMU give controller.map (docs/controller-fmu.md)"
            )
        raise InputError(text)
    return FMUController(path, cmap, scn)


def make_controller(
    scn: Scenario,
    gains: object,
    margin: float,
    *,
    plant: object | None = None,
    link: object | None = None,
) -> Controller:
    """The controller a scenario asks for: its ``controller.fmu`` through its map, or the
    built-in guidance and tracker with ``gains`` and ``margin`` (and, given the run's
    ``plant`` and data ``link``, ``guidance.verify``'s look-ahead on them)."""
    if scn.controller_fmu is not None:
        return fmu_controller(scn)
    return PythonController(scn, gains, margin, plant=plant, link=link)
