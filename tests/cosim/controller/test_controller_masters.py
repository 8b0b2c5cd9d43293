"""Issue 20: the exported controller FMU against the plant FMU in other masters.

libcosim (libcosimpy 0.0.6, FMI 2 only) and ecos (ecospy, from PyPI; it needs libtbb,
which the ``tbb`` wheel ships) step the plant FMU and the controller FMU together, each
from the values the other gave after the previous step: the controller runs with its
default ``delay_steps = 1``. Both must fly as ``cosim run`` does with the built-in
Python controller: no intrusion, the minimum miss distance within 1 % and its time
within 0.5 s, on pairwise and two_targets. The libcosim runs use the script of
docs/controller-fmu.md (docs/controller_libcosim.py): pairwise through the OSP
system-structure file it writes, two_targets through libcosimpy's API.
"""

from __future__ import annotations

import ctypes
import importlib.util
import pathlib
import sys

import numpy as np
import pytest

import guidance
from cosim.controller.export import build_controller_fmu
from cosim.scenario import load_scenario

ROOT = pathlib.Path(__file__).resolve().parents[3]
SCENARIOS = {n: ROOT / "scenarios" / f"{n}.yaml" for n in ("pairwise", "two_targets")}
SCRIPT = ROOT / "docs" / "controller_libcosim.py"
DOC = ROOT / "docs" / "controller-fmu.md"


def _load_script():
    spec = importlib.util.spec_from_file_location("controller_libcosim", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def reference(python_controller_runs):
    """cosim run with the built-in Python controller, per scenario."""
    return {name: res for name, (res, _) in python_controller_runs.items()}


@pytest.fixture(scope="module")
def controllers():
    return {name: build_controller_fmu(load_scenario(p)).path for name, p in SCENARIOS.items()}


def assert_matches(name, reference, t, own, targets):
    scn = load_scenario(SCENARIOS[name])
    for i, (tgt, ref) in enumerate(zip(scn.targets, reference[name].targets, strict=True)):
        d = guidance.miss_distance(own, targets[:, i], tgt.semi_axes)
        j = int(np.argmin(d))
        assert d[j] > 0, f"{tgt.name} intruded"
        assert d[j] == pytest.approx(ref.min_miss_distance_m, rel=0.01), tgt.name
        assert abs(t[j] - ref.time_of_min_miss_s) <= 0.5, tgt.name


# --------------------------------------------------------------------------- libcosim


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_libcosim_flies_the_controller_fmu_like_cosim_run(
    name, reference, controllers, plant_fmu2, tmp_path
):
    fly = _load_script().fly
    osp = tmp_path / "osp" if name == "pairwise" else None
    t, own, targets = fly(SCENARIOS[name], plant_fmu2, controllers[name], osp_dir=osp)
    assert len(t) == load_scenario(SCENARIOS[name]).n_steps + 1
    assert_matches(name, reference, t, own, targets)
    if osp is not None:
        assert (osp / "OspSystemStructure.xml").is_file()


def test_the_docs_show_the_tested_script():
    """docs/controller-fmu.md carries docs/controller_libcosim.py verbatim."""
    text = DOC.read_text()
    code = SCRIPT.read_text()
    assert f"```python\n{code}```" in text


# --------------------------------------------------------------------------- ecos


def _ecospy():
    """ecospy with its libtbb loaded first, or a skip saying why not."""
    candidates = [pathlib.Path(sys.prefix, "lib", "libtbb.so.12")]
    # pip install tbb puts it in <prefix>/lib, two levels above site-packages
    candidates += [
        pathlib.Path(p).parents[1] / "libtbb.so.12"
        for p in sys.path
        if p and len(pathlib.Path(p).parents) > 1
    ]
    for lib in ["libtbb.so.12", *map(str, candidates)]:
        try:
            ctypes.CDLL(lib, mode=ctypes.RTLD_GLOBAL)
            break
        except OSError:
            continue
    try:
        import ecospy
    except ImportError:
        pytest.skip("ecospy is not installed (pip install ecospy tbb)")
    except OSError as exc:  # its libecosc.so needs libtbb.so.12
        pytest.skip(f"ecospy does not load here: {exc} (pip install tbb)")
    return ecospy


def _ecos_fly(ecospy, scn, plant_fmu, controller_fmu, csv_path):
    """Run the scenario in ecos; ``(t, own_xyz, target_xyz)`` per step from its CSV writer
    (values with 6 decimals: micrometres)."""
    script = _load_script()
    ecospy.EcosLib.set_log_level("warn")
    structure = ecospy.EcosSimulationStructure()
    structure.add_model("plant", str(plant_fmu))
    structure.add_model("controller", str(controller_fmu))
    values = {
        f"{sim}::{var}": value if isinstance(value, bool) else float(value)
        for sim, vals in script.initial_values(scn).items()
        for var, value in vals.items()
    }
    structure.add_parameter_set("initial", values)
    for src, out, dst, inp in script.connections(scn):
        structure.make_real_connection(f"{src}::{out}", f"{dst}::{inp}")
    recorded = ["plant::x", "plant::y", "plant::z"]
    for k in range(1, len(scn.targets) + 1):
        recorded += [f"plant::target{k}_{a}" for a in "xyz"]
    with ecospy.EcosSimulation(structure=structure, step_size=scn.step_s) as sim:
        sim.add_csv_writer(str(csv_path), identifiers=recorded)
        sim.init(parameter_set="initial")
        sim.step(scn.n_steps)
        sim.terminate()
    header = [
        c.strip().removesuffix("[REAL]") for c in csv_path.read_text().split("\n", 1)[0].split(",")
    ]
    data = np.loadtxt(csv_path, delimiter=",", skiprows=1, ndmin=2)
    cols = np.column_stack([data[:, header.index(v)] for v in recorded])
    n = len(data)
    return data[:, header.index("time")], cols[:, :3], cols[:, 3:].reshape(n, -1, 3)


@pytest.mark.parametrize("name", ["pairwise", "two_targets"])
def test_ecos_flies_the_controller_fmu_like_cosim_run(
    name, reference, controllers, plant_fmu2, tmp_path
):
    ecospy = _ecospy()
    scn = load_scenario(SCENARIOS[name])
    t, own, targets = _ecos_fly(ecospy, scn, plant_fmu2, controllers[name], tmp_path / "r.csv")
    # ecos sums its time (t += h): the controller counts its steps from it, rounded
    np.testing.assert_allclose(t, scn.start_s + np.arange(scn.n_steps + 1) * scn.step_s, atol=1e-6)
    assert_matches(name, reference, t, own, targets)


# --------------------------------------------------------------------------- the docs' snippet


def _intro_section() -> str:
    """docs/controller-fmu.md up to its first sub-section: the libcosimpy snippet."""
    text = DOC.read_text()
    return text[: text.index("\n## ")]


def test_the_docs_snippet_runs(monkeypatch, capsys, python_controller_runs):
    """The short libcosimpy snippet of docs/controller-fmu.md flies pairwise to its end."""
    code = _intro_section().split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(ROOT)
    exec(compile(code, "controller-fmu.md", "exec"), {"__name__": "docs"})
    end = np.array(eval(capsys.readouterr().out.strip().splitlines()[-1]))
    # where the flight ends, within a metre of cosim run's (one-step delay, 150 s)
    assert np.linalg.norm(end - python_controller_runs["pairwise"][1]) < 1.0
