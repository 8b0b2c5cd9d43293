"""The FMU slave: an FMI 2.0 or 3.0 co-simulation FMU driven through fmpy.

Value references are resolved once; the per-step calls go straight to the FMU's C
functions. An FMU that declares ``canGetAndSetFMUstate`` (FMI 2.0) or
``canGetAndSetFMUState`` (FMI 3.0) can save its state into one slot and go back to it
(`FMUSlave.save_state`, `FMUSlave.restore_state`): the plant-verified look-ahead
(cosim.verify) flies ahead on the FMU itself and then restores it.
"""

from __future__ import annotations

import ctypes
import pathlib
import shutil
from collections.abc import Mapping, Sequence

import numpy as np

from cosim.errors import InputError, RunError

__all__ = ["FMUSlave"]

_STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}


class FMUSlave:
    """An FMI 2.0 or 3.0 co-simulation FMU driven through fmpy.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.fmu`` file.
    name : str
        Instance name (also used in messages).
    """

    def __init__(self, path: str | pathlib.Path, name: str = "plant") -> None:
        import fmpy
        from fmpy.model_description import ModelDescription

        self.path = pathlib.Path(path)
        self.name = name
        if not self.path.is_file():
            raise InputError(f"{self.path}: FMU file not found")
        try:
            md: ModelDescription = fmpy.read_model_description(str(self.path))
        except Exception as exc:  # fmpy raises plain Exceptions for bad archives
            raise InputError(f"{self.path}: not a readable FMU ({exc})") from None
        if md.coSimulation is None:
            raise InputError(
                f"{self.path}: the FMU has no co-simulation interface (it is model exchange "
                "only); the master needs an FMI 2.0 or 3.0 co-simulation FMU"
            )
        self.model_description = md
        self.fmi_version = int(md.fmiVersion.split(".")[0])
        if self.fmi_version not in (2, 3):
            raise InputError(f"{self.path}: FMI version {md.fmiVersion} is not supported (2 or 3)")
        self.guid = md.guid
        self.variables = {v.name: v for v in md.modelVariables}
        #: the FMU declares that it can save and restore its state (fmi2GetFMUstate ...)
        self.can_save_state = bool(getattr(md.coSimulation, "canGetAndSetFMUstate", False))
        self._state: ctypes.c_void_p | None = None  # the one saved FMU state
        self.messages: list[str] = []
        self._unzipdir: str | None = None
        self._fmu = None
        self._instantiated = False
        self._initialised = False
        self._fatal = False  # a call returned Fatal: the FMI standard allows no further call
        self.input_names: tuple[str, ...] = ()
        self.output_names: tuple[str, ...] = ()

    # -- set-up ------------------------------------------------------------------

    def _check_names(self, names: Sequence[str], causalities: set[str], what: str) -> list[str]:
        import difflib

        problems = []
        for n in names:
            v = self.variables.get(n)
            if v is None:
                close = difflib.get_close_matches(n, list(self.variables), n=3)
                hint = f" (closest: {', '.join(close)})" if close else ""
                problems.append(f"{what} '{n}' is not a variable of the FMU{hint}")
            elif v.causality not in causalities:
                problems.append(
                    f"{what} '{n}' has causality '{v.causality}', expected "
                    f"{' or '.join(sorted(causalities))}"
                )
            elif v.type not in ("Real", "Float64", "Float32"):
                problems.append(f"{what} '{n}' has type {v.type}, expected a real (Float64)")
        return problems

    def configure(self, inputs: Sequence[str], outputs: Sequence[str]) -> None:
        """Resolve the value references of ``inputs`` and ``outputs`` once."""
        problems = self._check_names(inputs, {"input", "parameter"}, "input")
        problems += self._check_names(
            outputs, {"output", "local", "parameter", "calculatedParameter"}, "output"
        )
        if problems:
            raise InputError(f"{self.path}: " + "; ".join(problems))
        self.input_names = tuple(inputs)
        self.output_names = tuple(outputs)
        vr_t = ctypes.c_uint32
        self._in_vr = (vr_t * len(inputs))(*[self.variables[n].valueReference for n in inputs])
        self._out_vr = (vr_t * len(outputs))(*[self.variables[n].valueReference for n in outputs])
        self._in_buf = (ctypes.c_double * len(inputs))()
        self._out_buf = (ctypes.c_double * len(outputs))()
        self._out = np.frombuffer(self._out_buf, dtype=np.float64)
        self._n_in = len(inputs)
        self._n_out = len(outputs)

    def _instantiate(self) -> None:
        from fmpy import extract

        self._unzipdir = extract(str(self.path))
        md = self.model_description
        kwargs = dict(
            guid=md.guid,
            unzipDirectory=self._unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=self.name,
        )
        if self.fmi_version == 2:
            from fmpy.fmi2 import (
                FMU2Slave,
                fmi2CallbackAllocateMemoryTYPE,
                fmi2CallbackFreeMemoryTYPE,
                fmi2CallbackFunctions,
                fmi2CallbackLoggerTYPE,
            )

            fmu = FMU2Slave(**kwargs)

            def logger(env, instance, status, category, message):
                self._log(status, category, message)

            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(logger)
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(_libc.free)
            # No fmpy.logging.addLoggerProxy: it is process-global and would route every
            # instance's messages to the last one registered. Messages arrive unformatted.
            self._callbacks = cb
            fmu.instantiate(callbacks=cb, loggingOn=False)
            f = fmu._functions
            self._c_do_step = f["fmi2DoStep"]
            self._c_get = f["fmi2GetReal"]
            self._c_set = f["fmi2SetReal"]
            names = ("fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate")
        else:
            from fmpy.fmi3 import FMU3Slave

            fmu = FMU3Slave(**kwargs)

            def log_message(env, status, category, message):
                self._log(status, category, message)

            fmu.instantiate(logMessage=log_message, loggingOn=False)
            f = fmu._functions
            self._c_do_step = f["fmi3DoStep"]
            self._c_get = f["fmi3GetFloat64"]
            self._c_set = f["fmi3SetFloat64"]
            names = ("fmi3GetFMUState", "fmi3SetFMUState", "fmi3FreeFMUState")
            self._ev = ctypes.c_bool()
            self._term = ctypes.c_bool()
            self._early = ctypes.c_bool()
            self._last = ctypes.c_double()
        # state functions: looked up only when the FMU says it has them
        self._c_state = tuple(f.get(n) for n in names) if self.can_save_state else ()
        self._fmu = fmu
        self._comp = fmu.component
        self._instantiated = True

    def _log(self, status: int, category: bytes | None, message: bytes | None) -> None:
        text = message.decode("utf-8", "replace") if message else ""
        cat = category.decode("utf-8", "replace") if category else ""
        self.messages.append(f"[{_STATUS.get(status, status)}] {cat}: {text}".strip())

    def _fail(self, what: str, status: int = 3) -> RunError:
        self._fatal = self._fatal or status == 4
        tail = f": {self.messages[-1]}" if self.messages else ""
        return RunError(f"FMU '{self.name}' ({self.path.name}): {what}{tail}")

    def setup(self, start_time: float, parameters: Mapping[str, float | bool]) -> None:
        """Instantiate (or reset), set ``parameters``, and initialise at ``start_time``."""
        from fmpy.fmi1 import FMICallException

        if not self._instantiated:
            self._instantiate()
        elif self._initialised:
            self._fmu.reset()
        self.messages.clear()
        fmu = self._fmu
        problems = []
        for n in parameters:
            if n not in self.variables:
                problems.append(f"parameter '{n}' is not a variable of the FMU")
        if problems:
            raise InputError(f"{self.path}: " + "; ".join(problems))
        try:
            if self.fmi_version == 2:
                fmu.setupExperiment(startTime=start_time)
            else:
                fmu.enterInitializationMode(startTime=start_time)
            for n, value in parameters.items():
                var = self.variables[n]
                vr = [var.valueReference]
                if var.type == "Boolean":
                    fmu.setBoolean(vr, [bool(value)])
                elif var.type in ("Integer", "Int32", "Int64", "Enumeration"):
                    fmu.setInteger(vr, [int(value)]) if self.fmi_version == 2 else (
                        fmu.setInt32(vr, [int(value)])
                    )
                elif self.fmi_version == 2:
                    fmu.setReal(vr, [float(value)])
                else:
                    fmu.setFloat64(vr, [float(value)])
            if self.fmi_version == 2:
                fmu.enterInitializationMode()
            fmu.exitInitializationMode()
        except FMICallException as exc:
            raise InputError(
                f"{self.path}: the FMU refused its parameters ({exc})"
                + (f": {'; '.join(self.messages)}" if self.messages else "")
            ) from None
        self._initialised = True

    # -- per step ------------------------------------------------------------------

    def read(self) -> np.ndarray:
        """Return the configured outputs (a view of an internal buffer)."""
        if self.fmi_version == 2:
            status = self._c_get(self._comp, self._out_vr, self._n_out, self._out_buf)
        else:
            status = self._c_get(self._comp, self._out_vr, self._n_out, self._out_buf, self._n_out)
        if status > 1:
            raise self._fail(f"get outputs returned {_STATUS.get(status, status)}", status)
        return self._out

    def write(self, values: Sequence[float]) -> None:
        """Set the configured inputs, in order."""
        buf = self._in_buf
        buf[:] = values
        if self.fmi_version == 2:
            status = self._c_set(self._comp, self._in_vr, self._n_in, buf)
        else:
            status = self._c_set(self._comp, self._in_vr, self._n_in, buf, self._n_in)
        if status > 1:
            raise self._fail(f"set inputs returned {_STATUS.get(status, status)}", status)

    def do_step(self, t: float, h: float) -> None:
        """Advance from ``t`` to ``t + h`` (one ``doStep`` call)."""
        if self.fmi_version == 2:
            status = self._c_do_step(self._comp, t, h, 1)
        else:
            status = self._c_do_step(
                self._comp,
                t,
                h,
                True,
                ctypes.byref(self._ev),
                ctypes.byref(self._term),
                ctypes.byref(self._early),
                ctypes.byref(self._last),
            )
        if status > 1:
            raise self._fail(
                f"doStep at t = {t:.6f} s returned {_STATUS.get(status, status)}", status
            )

    # -- saving and restoring the state -------------------------------------------------

    def save_state(self) -> None:
        """Save the FMU's current state in this slave's slot (fmi2GetFMUstate /
        fmi3GetFMUState), replacing the one saved before. RunError if the FMU cannot."""
        if not self._c_state or None in self._c_state:
            raise RunError(
                f"FMU '{self.name}' ({self.path.name}) cannot save its state "
                "(canGetAndSetFMUstate is not true)"
            )
        get, _, free = self._c_state
        if self._state is not None:  # freed, not passed back: not every FMU reuses it
            free(self._comp, ctypes.byref(self._state))
            self._state = None
        state = ctypes.c_void_p()
        status = get(self._comp, ctypes.byref(state))
        if status > 1:
            raise self._fail(f"get FMU state returned {_STATUS.get(status, status)}", status)
        self._state = state

    def restore_state(self) -> None:
        """Go back to the state `save_state` saved (fmi2SetFMUstate / fmi3SetFMUState);
        the state stays saved, so it can be restored again."""
        if self._state is None:
            raise RunError(f"FMU '{self.name}' ({self.path.name}): no saved state to restore")
        status = self._c_state[1](self._comp, self._state)
        if status > 1:
            raise self._fail(f"set FMU state returned {_STATUS.get(status, status)}", status)

    def terminate(self) -> None:
        """Terminate, free the instance and remove the extracted files."""
        if self._fatal:  # after Fatal, no call at all (pythonfmu FMUs crash the process)
            self._fmu = None
            self._fatal = False
            self._state = None
        if self._fmu is not None:
            if self._state is not None:
                try:
                    self._c_state[2](self._comp, ctypes.byref(self._state))
                except Exception:
                    pass
                self._state = None
            try:
                if self._initialised:
                    self._fmu.terminate()
            except Exception:
                pass
            try:
                self._fmu.freeInstance()
                self._fmu.freeLibrary()
            except Exception:
                pass
            self._fmu = None
        if self._unzipdir:
            shutil.rmtree(self._unzipdir, ignore_errors=True)
            self._unzipdir = None
        self._instantiated = self._initialised = False


class _LibC:
    def __init__(self) -> None:
        import ctypes.util

        libc = ctypes.CDLL(ctypes.util.find_library("c"))
        self.calloc = libc.calloc
        self.calloc.restype = ctypes.c_void_p
        self.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
        self.free = libc.free
        self.free.argtypes = [ctypes.c_void_p]


_libc = _LibC()
