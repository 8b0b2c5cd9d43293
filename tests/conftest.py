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


MODELS = pathlib.Path(__file__).resolve().parent / "models"

# Import the installed pythonfmu now. An FMU exported by the pythonfmu CLI carries a copy
# of the package (without its binaries) in resources/; loading such an FMU in this process
# puts that folder on sys.path, and a later first `import pythonfmu` would pick the copy,
# whose builder then writes FMUs with no binaries/ ("Cannot find shared library").
import pythonfmu.builder  # noqa: E402


def _pythonfmu(script: str, factory: pytest.TempPathFactory) -> pathlib.Path:
    import zipfile

    fmu = pythonfmu.builder.FmuBuilder.build_FMU(
        MODELS / script, dest=factory.mktemp(script.removesuffix(".py"))
    )
    with zipfile.ZipFile(fmu) as z:
        assert any(n.startswith("binaries/") for n in z.namelist()), (
            f"pythonfmu ({pythonfmu.builder.__file__}) built {fmu} without binaries"
        )
    return fmu


@pytest.fixture(scope="session")
def ned_aircraft_fmu(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """NedAircraft.fmu (tests/models/ned_aircraft.py) exported with pythonfmu for this session."""
    return _pythonfmu("ned_aircraft.py", tmp_path_factory)


@pytest.fixture(scope="session")
def ned_traffic_fmu(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """NedTraffic.fmu (tests/models/ned_traffic.py) exported with pythonfmu for this session."""
    return _pythonfmu("ned_traffic.py", tmp_path_factory)


@pytest.fixture(scope="session")
def fixed_turn_fmu(tmp_path_factory: pytest.TempPathFactory) -> pathlib.Path:
    """FixedTurnController.fmu (tests/models/fixed_turn_controller.py): a controller FMU
    that ignores the targets and flies a fixed turn, exported for this session."""
    return _pythonfmu("fixed_turn_controller.py", tmp_path_factory)


class _Trace:
    """Observer that keeps every step's own state, target states and commands."""

    def simulation_initialized(self, ctx) -> None:
        self.provenance = dict(ctx.provenance)
        self._own: list = []
        self._targets: list = []
        self._cmd: list = []

    def step_complete(self, rec) -> None:
        self._own.append(rec.own.copy())
        self._targets.append(rec.targets.copy())
        self._cmd.append((rec.phi_com, rec.theta_com))

    def simulation_finished(self, status: str, error: str | None) -> None:
        import numpy as np

        self.own = np.array(self._own)  # (K, 10)
        self.targets = np.array(self._targets)  # (K, N, 6)
        self.cmd = np.array(self._cmd)  # (K, 2)


@pytest.fixture(scope="session")
def trace():
    """Factory of observers that record a run's trajectory: ``obs = trace()``."""
    return _Trace


def _identity_map(targets: str = "same") -> dict:
    """The built-in plant's own variables spelt out as a port map (ENU, SI). ``targets``:
    ``same`` (target 1 from the same FMU, one slot) or ``builtin`` (from a second,
    built-in instance, as many as the scenario has)."""
    out: dict = {
        "frame": "ENU",
        "ownship": {
            "bank_cmd": "phi_com",
            "pitch_cmd": "theta_com",
            "position": ["x", "y", "z"],
            "velocity": ["vx", "vy", "vz"],
            "heading": "psi",
            "bank": "phi",
            "pitch": "theta",
        },
        "initial": {
            "position": ["x0", "y0", "z0"],
            "heading": "psi0",
            "flight_path": "theta0",
            "speed": "V",
            "bank": "phi0",
        },
        "dynamics": {"tau_bank": "tau_phi", "tau_pitch": "tau_theta", "max_substep": "max_substep"},
    }
    if targets == "builtin":
        out["targets"] = [{"fmu": "builtin", "fmi_version": 3}]
        return out
    out["parameters"] = {"target1_active": True}
    out["targets"] = [
        {
            "fmu": "same",
            "slots": [
                {
                    "position": ["target1_x", "target1_y", "target1_z"],
                    "velocity": ["target1_vx", "target1_vy", "target1_vz"],
                    "initial": {
                        "position": ["target1_x0", "target1_y0", "target1_z0"],
                        "velocity": ["target1_vx0", "target1_vy0", "target1_vz0"],
                    },
                }
            ],
        }
    ]
    return out


@pytest.fixture
def identity_map():
    """A factory of the built-in plant's identity port map: ``identity_map()`` (target 1
    from the same FMU) or ``identity_map("builtin")`` (targets from a built-in instance)."""
    return _identity_map


def _lichtblick_definitions(schema: dict, type_name: str = "root", path: tuple = ()) -> dict:
    """The message definitions Lichtblick derives from a JSON Schema, by the rules of its
    parser (lichtblick-suite/lichtblick, packages/mcap-support/src/parseJsonSchema.ts):
    every object's ``properties``, each with ONE ``type`` (boolean, string, number,
    integer, object, or an array of one of the others but arrays), or a ``oneOf`` of
    numeric constants. Raises ValueError where that parser throws."""
    if schema.get("type") != "object":
        raise ValueError(f"expected type object for {type_name}, got {schema.get('type')!r}")
    out: dict = {}
    fields = []
    for name, field in (schema.get("properties") or {}).items():
        where = ".".join((*path, name))
        if isinstance(field.get("oneOf"), list):
            if not all(isinstance(a.get("const"), int | float) for a in field["oneOf"]):
                raise ValueError(f"unsupported type for {where}: oneOf of non-numbers")
            fields.append((name, "uint32"))
            continue
        kind = field.get("type")
        if kind in ("boolean", "number", "integer"):
            fields.append((name, kind))
        elif kind == "string":
            if field.get("contentEncoding") not in (None, "base64"):
                raise ValueError(f"unsupported contentEncoding in {where}")
            fields.append((name, kind))
        elif kind == "object":
            out.update(_lichtblick_definitions(field, f"{type_name}.{name}", (*path, name)))
            fields.append((name, f"{type_name}.{name}"))
        elif kind == "array":
            item = field.get("items") or {}
            ik = item.get("type")
            if ik == "object":
                out.update(_lichtblick_definitions(item, f"{type_name}.{name}", (*path, name)))
            elif ik not in ("boolean", "string", "number", "integer"):
                raise ValueError(f"unsupported type {ik!r} for array item {where}")
            elif ik == "string" and item.get("contentEncoding") is not None:
                raise ValueError(f"unsupported contentEncoding for array item {where}")
            fields.append((name, f"{ik}[]"))
        else:
            raise ValueError(f"unsupported type {kind!r} for {where}")
    out[type_name] = fields
    return out


@pytest.fixture
def lichtblick_definitions():
    """Lichtblick's JSON-schema parser rules as a function: ``lichtblick_definitions(schema)``
    returns the message definitions or raises ValueError as that parser throws."""
    return _lichtblick_definitions


@pytest.fixture(autouse=True)
def _no_exact_kernel_left_over():
    """Exact mode's compiled path is process state (guidance.compiled): a run installs
    it. Each test starts without it, so the numpy code's own tests never depend on the
    order the tests ran in; a test or run that wants it installs it."""
    import guidance.compiled

    guidance.compiled.use_exact_kernel(None)
    yield
    guidance.compiled.use_exact_kernel(None)
