"""Session fixtures shared by every test folder: the built plant FMUs.

Both FMUs are built once per session from a cold, session-private cache (so the tests
exercise the real compile, and never read or write the user's ``~/.cache``), then
copied to their own folder. Use them as paths: ``fmpy.read_model_description(plant_fmu2)``.
"""

from __future__ import annotations

import pathlib

import pytest

from plant.build import build_fmu


def _build(version: int, factory: pytest.TempPathFactory) -> pathlib.Path:
    cache = factory.getbasetemp() / "plant-cache"
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("XDG_CACHE_HOME", str(cache))
        return build_fmu(version, out_dir=factory.mktemp(f"plant-fmi{version}"))


@pytest.fixture(scope="session")
def plant_fmu2(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """Path of the UAVPlant FMI 2.0 co-simulation FMU, built for this session."""
    return _build(2, tmp_path_factory)


@pytest.fixture(scope="session")
def plant_fmu3(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """Path of the UAVPlant FMI 3.0 co-simulation FMU, built for this session."""
    return _build(3, tmp_path_factory)


@pytest.fixture(scope="session", autouse=True)
def _session_plant_cache(tmp_path_factory: pytest.TempPathFactory):
    """Every build in the session (runs, subprocesses, Dask workers) uses a private cache."""
    import os

    cache = tmp_path_factory.getbasetemp() / "plant-cache"
    old = os.environ.get("XDG_CACHE_HOME")
    os.environ["XDG_CACHE_HOME"] = str(cache)
    yield
    if old is None:
        os.environ.pop("XDG_CACHE_HOME", None)
    else:
        os.environ["XDG_CACHE_HOME"] = old
