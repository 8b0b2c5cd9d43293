"""Drive the UAVPlant FMU through fmpy, the same way for FMI 2 and FMI 3."""

from __future__ import annotations

import pathlib
from collections.abc import Iterator, Sequence

import fmpy
import numpy as np
import pytest
from fmpy import fmi2
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave

OWN_OUTPUTS = ("x", "y", "z", "vx", "vy", "vz", "psi", "theta", "phi", "V_H")


class Plant:
    """One instantiated plant FMU, with its log messages collected in ``messages``.

    ``setup`` sets parameters and inputs and initializes; with ``initialize=False`` the
    instance stays in initialization mode so a test can call ``exit_initialization``
    itself and see it fail.
    """

    def __init__(
        self,
        unzipdir: pathlib.Path,
        md: fmpy.model_description.ModelDescription,
        *,
        start_time: float = 0.0,
    ) -> None:
        self.version = int(md.fmiVersion[0])
        self.variables = {v.name: v for v in md.modelVariables}
        self.messages: list[str] = []
        self.time = start_time
        common = dict(
            unzipDirectory=str(unzipdir),
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName="plant",
        )
        if self.version == 2:
            self.fmu = FMU2Slave(guid=md.guid, **common)
            self._callbacks = fmi2.fmi2CallbackFunctions()
            self._callbacks.logger = fmi2.fmi2CallbackLoggerTYPE(self._log2)
            self._callbacks.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(fmpy.calloc)
            self._callbacks.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(fmpy.free)
            self.fmu.instantiate(callbacks=self._callbacks)
            self.fmu.setupExperiment(startTime=start_time)
        else:
            self.fmu = FMU3Slave(guid=md.instantiationToken, **common)
            self.fmu.instantiate(logMessage=self._log3)

    def setup(
        self,
        params: dict[str, float | bool] | None = None,
        inputs: dict[str, float] | None = None,
        *,
        initialize: bool = True,
    ) -> Plant:
        """Set parameters, enter initialization, set inputs, and (by default) exit it."""
        self.set(**(params or {}))
        self.enter_initialization(self.time)
        self.set(**(inputs or {}))
        if initialize:
            self.exit_initialization()
        return self

    def _log2(self, env, name, status, category, message) -> None:
        # UAVPlant passes a ready message as the format, '%' doubled, with no arguments, so
        # no formatting proxy is needed (fmpy's addLoggerProxy is process-global: it would
        # reroute every FMI 2 instance's messages, fmpy's default logger's too, to this one)
        self.messages.append(message.decode().replace("%%", "%"))

    def _log3(self, env, status, category, message) -> None:
        self.messages.append(message.decode())

    def enter_initialization(self, start_time: float = 0.0) -> None:
        if self.version == 2:
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=start_time)

    def exit_initialization(self) -> None:
        self.fmu.exitInitializationMode()

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def set(self, **values: float | bool) -> None:
        for name, value in values.items():
            vr = [self.vr(name)]
            if isinstance(value, bool):
                self.fmu.setBoolean(vr, [value])
            elif self.variables[name].type in ("Integer", "Int32"):
                setter = self.fmu.setInteger if self.version == 2 else self.fmu.setInt32
                setter(vr, [int(value)])
            elif self.version == 2:
                self.fmu.setReal(vr, [float(value)])
            else:
                self.fmu.setFloat64(vr, [float(value)])

    def get(self, names: Sequence[str]) -> np.ndarray:
        vrs = [self.vr(n) for n in names]
        if self.version == 2:
            return np.array(self.fmu.getReal(vrs))
        return np.array(self.fmu.getFloat64(vrs))

    def fmu_time(self) -> float:
        """The FMU's own time: ``time`` in FMI 3, the last successful time in FMI 2."""
        if self.version == 2:
            return self.fmu.getRealStatus(fmi2.fmi2LastSuccessfulTime)
        return float(self.get(["time"])[0])

    def get_boolean(self, name: str) -> bool:
        return bool(self.fmu.getBoolean([self.vr(name)])[0])

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        self.time = t + h

    def run(
        self, h: float, n: int, names: Sequence[str] = OWN_OUTPUTS
    ) -> tuple[np.ndarray, np.ndarray]:
        """Take n steps of h from the current time, as a master does: t_k = t0 + k h.

        Returns the times (n + 1, with the start) and the outputs (n + 1, len(names)).
        """
        t0 = self.time
        times = t0 + h * np.arange(n + 1)
        out = np.empty((n + 1, len(names)))
        out[0] = self.get(names)
        for k in range(n):
            self.do_step(t0 + k * h, h)
            out[k + 1] = self.get(names)
        return times, out

    def free(self) -> None:
        if self.fmu is not None:
            self.fmu.freeInstance()
            self.fmu = None


@pytest.fixture(scope="session")
def plant_dirs(plant_fmu2, plant_fmu3, tmp_path_factory) -> dict[int, tuple]:
    """Extracted FMU folder and model description for FMI 2 and FMI 3."""
    out = {}
    for version, fmu in ((2, plant_fmu2), (3, plant_fmu3)):
        unzipdir = pathlib.Path(fmpy.extract(str(fmu), str(tmp_path_factory.mktemp(f"x{version}"))))
        out[version] = (unzipdir, fmpy.read_model_description(str(unzipdir)))
    return out


@pytest.fixture
def make_plant(plant_dirs) -> Iterator:
    """Factory ``make_plant(version, params, inputs, start_time=, initialize=) -> Plant``.

    Every instance it makes is freed after the test.
    """
    made: list[Plant] = []

    def make(version, params=None, inputs=None, *, start_time=0.0, initialize=True) -> Plant:
        unzipdir, md = plant_dirs[version]
        plant = Plant(unzipdir, md, start_time=start_time)
        made.append(plant)  # freed even if setup fails
        return plant.setup(params, inputs, initialize=initialize)

    yield make
    for plant in made:
        plant.free()


@pytest.fixture(params=[2, 3], ids=["fmi2", "fmi3"])
def version(request) -> int:
    """Run a test against both FMI versions."""
    return request.param
