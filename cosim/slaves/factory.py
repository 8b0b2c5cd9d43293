"""One way from a scenario to its plant: the built-in FMU, an FMU with the built-in
names, or a third-party FMU (and its target FMUs) through a port map."""

from __future__ import annotations

import pathlib

from cosim.errors import InputError
from cosim.portschema import resolve_fmu
from cosim.scenario import Scenario
from cosim.slaves.base import Plant, SlavePlant, builtin_fmu, sha256_of
from cosim.slaves.fmu import FMUSlave
from cosim.slaves.fmucheck import check_fmu
from cosim.slaves.portmap import load_port_map, target_counts
from cosim.slaves.system import SystemPlant, build_system

__all__ = ["builtin_plant", "fmu_plant", "make_plant", "mapped_plant"]


def builtin_plant(scn: Scenario) -> SlavePlant:
    """The built-in plant FMU (built on first use) for ``scn``'s FMI version."""
    path = builtin_fmu(scn.fmi_version)
    return fmu_plant(path, scn)


def fmu_plant(path: pathlib.Path, scn: Scenario) -> SlavePlant:
    """A plant from an FMU that offers the built-in plant's variable names."""
    slave = FMUSlave(path, name="plant")
    try:
        plant = SlavePlant(slave, len(scn.targets), {})
    except InputError as exc:
        slave.terminate()
        raise InputError(
            f"{exc}\n{path}: without plant.map an FMU must offer the built-in plant's "
            "variable names; for any other FMU give plant.map (docs/byo-fmu.md, or "
            "`cosim check-fmu` to list its variables)"
        ) from None
    plant.provenance = {
        "fmu_path": str(path),
        "fmu_sha256": sha256_of(path),
        "fmu_guid": slave.guid,
        "fmi_version": str(slave.fmi_version),
        "generator": str(slave.model_description.generationTool),
    }
    return plant


def mapped_plant(path: pathlib.Path, scn: Scenario) -> SystemPlant:
    """The plant for a scenario whose ``plant.fmu`` is a third-party FMU with a port map.

    The FMU (and any target FMU the map names) is checked against the map first
    (:func:`cosim.slaves.fmucheck.check_fmu`); every problem is reported at once as an
    InputError before anything is instantiated.
    """
    base = scn.path.parent if scn.path is not None else pathlib.Path.cwd()
    pmap = load_port_map(resolve_fmu(scn.port_map, base))
    report = check_fmu(path, pmap)
    if not report.ok:
        raise InputError(report.problem_text())
    counts = target_counts(pmap, len(scn.targets))
    return build_system(path, pmap, scn, counts)


def make_plant(scn: Scenario) -> Plant:
    """The plant a scenario asks for: the built-in FMU, or an FMU file with its map."""
    if scn.fmu == "builtin":
        return builtin_plant(scn)
    base = scn.path.parent if scn.path is not None else pathlib.Path.cwd()
    path = pathlib.Path(scn.fmu)
    if not path.is_absolute():
        path = base / path
    if scn.port_map is not None:
        return mapped_plant(path, scn)
    return fmu_plant(path, scn)
