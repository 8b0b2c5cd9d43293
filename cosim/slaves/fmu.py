"""The FMU slave: an FMI 2.0 or 3.0 co-simulation FMU driven through fmpy.

Value references are resolved once; the per-step calls go straight to the FMU's C
functions. Reals are what a plant exchanges; a controller FMU also takes Boolean
inputs (the known flags) and gives an Integer output (its status), configured with
``bool_inputs`` and ``int_outputs``.

An FMU that declares ``canGetAndSetFMUstate`` (FMI 2.0) or ``canGetAndSetFMUState``
(FMI 3.0) can save its state into one slot and go back to it (`FMUSlave.save_state`,
`FMUSlave.restore_state`): the plant-verified look-ahead (cosim.lookahead.verify) flies ahead on
the FMU itself and then restores it.
"""

from __future__ import annotations

import ctypes
import os
import pathlib
import time
from collections.abc import Mapping, Sequence

import numpy as np

from cosim.errors import InputError, RunError
from cosim.slaves.base import OUTPUT_BOUND
from cosim.slaves.unpack import binary_problem, check_archive, extract_fmu, remove_extraction

__all__ = ["FMUSlave"]

_monotonic = time.monotonic
_STATUS = {0: "OK", 1: "Warning", 2: "Discard", 3: "Error", 4: "Fatal", 5: "Pending"}
_DESCRIPTIONS: dict[tuple, object] = {}  # (path, size, mtime) -> fmpy ModelDescription


def _model_description(path: pathlib.Path):
    """fmpy's parsed model description, read once per file version in a process.

    A sweep or a benchmark runs the same FMU many times; parsing its description is a
    good part of a short run's set-up. The key holds the file's size and modification
    time, so a rebuilt or replaced FMU is read again. Callers only read the object.
    """
    import fmpy

    st = path.stat()
    key = (str(path.resolve()), st.st_size, st.st_mtime_ns, st.st_ino)
    md = _DESCRIPTIONS.get(key)
    if md is None:
        md = fmpy.read_model_description(str(path))
        if len(_DESCRIPTIONS) >= 64:
            _DESCRIPTIONS.clear()
        _DESCRIPTIONS[key] = md
    return md


class FMUSlave:
    """An FMI 2.0 or 3.0 co-simulation FMU driven through fmpy.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.fmu`` file.
    name : str
        Instance name (also used in messages).
    logging_on : bool
        Instantiate with logging on: the FMU's own messages (a pythonfmu FMU's exception
        text, for one) reach the error messages. Default False.
    """

    def __init__(
        self, path: str | pathlib.Path, name: str = "plant", *, logging_on: bool = False
    ) -> None:
        from fmpy.model_description import ModelDescription

        self.path = pathlib.Path(path)
        self.name = name
        self.logging_on = bool(logging_on)
        if not self.path.is_file():
            raise InputError(f"{self.path}: FMU file not found")
        check_archive(self.path)  # unsafe entry names, zip bombs: before fmpy reads it
        try:
            md: ModelDescription = _model_description(self.path)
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
        missing = binary_problem(self.path, md)
        if missing is not None:
            raise InputError(f"{self.path}: FMU '{name}' cannot be instantiated: {missing}")
        self.guid = md.guid
        self.variables = {v.name: v for v in md.modelVariables}
        #: the FMU declares that it can save and restore its state (fmi2GetFMUstate ...)
        self.can_save_state = bool(getattr(md.coSimulation, "canGetAndSetFMUstate", False))
        self._state: ctypes.c_void_p | None = None  # the one saved FMU state
        self._c_state: tuple = ()  # get, set, free FMU state (after instantiate)
        self.messages: list[str] = []
        self._unzipdir: str | None = None
        self._fmu = None
        self._fmu_loading = None
        self._k, self._t = 0, 0.0
        self.watch = None  # a cosim.watchdog.Watchdog timing each doStep, or None
        self._instantiated = False
        self._initialised = False
        self._fatal = False  # a call returned Fatal: the FMI standard allows no further call
        self.input_names: tuple[str, ...] = ()
        self.output_names: tuple[str, ...] = ()
        self.bool_input_names: tuple[str, ...] = ()
        self.int_output_names: tuple[str, ...] = ()

    # -- set-up ------------------------------------------------------------------

    def _check_names(
        self,
        names: Sequence[str],
        causalities: set[str],
        what: str,
        types: tuple[str, ...] = ("Real", "Float64", "Float32"),
    ) -> list[str]:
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
            elif v.type not in types:
                want = "a real (Float64)" if "Real" in types else " or ".join(types)
                problems.append(f"{what} '{n}' has type {v.type}, expected {want}")
        return problems

    def configure(
        self,
        inputs: Sequence[str],
        outputs: Sequence[str],
        bool_inputs: Sequence[str] = (),
        int_outputs: Sequence[str] = (),
    ) -> None:
        """Resolve the value references of ``inputs`` and ``outputs`` (Reals) and of
        ``bool_inputs`` and ``int_outputs`` (`write_bools`, `read_ints`) once."""
        problems = self._check_names(inputs, {"input", "parameter"}, "input")
        problems += self._check_names(
            outputs, {"output", "local", "parameter", "calculatedParameter"}, "output"
        )
        problems += self._check_names(bool_inputs, {"input"}, "input", ("Boolean",))
        problems += self._check_names(
            int_outputs,
            {"output", "local"},
            "output",
            ("Integer", "Int32", "Enumeration"),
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
        self.bool_input_names = tuple(bool_inputs)
        self.int_output_names = tuple(int_outputs)
        self._bin_vr = (vr_t * len(bool_inputs))(
            *[self.variables[n].valueReference for n in bool_inputs]
        )
        self._iout_vr = (vr_t * len(int_outputs))(
            *[self.variables[n].valueReference for n in int_outputs]
        )
        b_t = ctypes.c_int if self.fmi_version == 2 else ctypes.c_bool
        self._bin_buf = (b_t * len(bool_inputs))()
        self._iout_buf = (ctypes.c_int32 * len(int_outputs))()

    def _instantiate(self) -> None:
        """Unpack (bounded, see cosim.slaves.unpack), load and instantiate the FMU.

        Anything that goes wrong (a library that does not load, a constructor that
        fails) is an InputError naming the FMU and the reason; the unpacked folder is
        removed and the working directory restored (fmpy leaves it in the binaries
        folder when loading fails).
        """
        cwd = os.getcwd()
        self._unzipdir = str(extract_fmu(self.path))
        try:
            self._load_and_instantiate()
        except BaseException as exc:
            fmu, self._fmu = getattr(self, "_fmu_loading", None), None
            if fmu is not None and getattr(fmu, "component", None) is None:
                try:
                    fmu.freeLibrary()
                except Exception:
                    pass
            os.chdir(cwd)
            unzipped, self._unzipdir = self._unzipdir, None
            remove_extraction(unzipped)
            if not isinstance(exc, Exception) or isinstance(exc, InputError):
                raise
            tail = f": {'; '.join(self.messages[-3:])}" if self.messages else ""
            # paths inside the unpacked folder, as the archive names them
            reason = str(exc).replace(f"{unzipped}{os.sep}", "") or type(exc).__name__
            if reason == "Failed to instantiate model":
                reason += (
                    f" ({'fmi2' if self.fmi_version == 2 else 'fmi3'}Instantiate returned none)"
                )
            raise InputError(
                f"{self.path}: FMU '{self.name}' cannot be instantiated: {reason}{tail}"
            ) from None
        finally:
            self._fmu_loading = None

    def _load_and_instantiate(self) -> None:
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

            fmu = self._fmu_loading = FMU2Slave(**kwargs)

            def logger(env, instance, status, category, message):
                self._log(status, category, message)

            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(logger)
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(_libc.calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(_libc.free)
            # No fmpy.logging.addLoggerProxy: it is process-global and would route every
            # instance's messages to the last one registered. Messages arrive unformatted.
            self._callbacks = cb
            fmu.instantiate(callbacks=cb, loggingOn=self.logging_on)
            f = fmu._functions
            self._c_do_step = f["fmi2DoStep"]
            self._c_get = f["fmi2GetReal"]
            self._c_set = f["fmi2SetReal"]
            self._c_set_bool = f["fmi2SetBoolean"]
            self._c_get_int = f["fmi2GetInteger"]
            names = ("fmi2GetFMUstate", "fmi2SetFMUstate", "fmi2FreeFMUstate")
        else:
            from fmpy.fmi3 import FMU3Slave

            fmu = self._fmu_loading = FMU3Slave(**kwargs)

            def log_message(env, status, category, message):
                self._log(status, category, message)

            fmu.instantiate(logMessage=log_message, loggingOn=self.logging_on)
            f = fmu._functions
            self._c_do_step = f["fmi3DoStep"]
            self._c_get = f["fmi3GetFloat64"]
            self._c_set = f["fmi3SetFloat64"]
            self._c_set_bool = f["fmi3SetBoolean"]
            self._c_get_int = f["fmi3GetInt32"]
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
                elif var.type == "String":
                    fmu.setString(vr, [str(value)])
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
            # after Fatal no further call (pythonfmu FMUs crash the process on one)
            self._fatal = self._fatal or getattr(exc, "status", 0) == 4
            raise InputError(
                f"{self.path}: the FMU refused its parameters ({exc})"
                + (f": {'; '.join(self.messages)}" if self.messages else "")
            ) from None
        self._initialised = True
        self._k, self._t = 0, start_time

    # -- per step ------------------------------------------------------------------

    def read(self) -> np.ndarray:
        """Return the configured outputs (a view of an internal buffer)."""
        if self.fmi_version == 2:
            status = self._c_get(self._comp, self._out_vr, self._n_out, self._out_buf)
        else:
            status = self._c_get(self._comp, self._out_vr, self._n_out, self._out_buf, self._n_out)
        if status > 1:
            raise self._fail(f"get outputs returned {_STATUS.get(status, status)}", status)
        y = self._out
        # |y| <= OUTPUT_BOUND: the cheapest test measured (about 1 us for 16 outputs);
        # no arithmetic that could overflow; NaN is left to the master, which reports
        # non-finite outputs in its own words
        v = y.tolist()
        if v and not (-OUTPUT_BOUND <= min(v) and max(v) <= OUTPUT_BOUND):
            self._beyond_bound(y)
        return y

    def _beyond_bound(self, y: np.ndarray) -> None:
        """Raise RunError for outputs beyond any physical value (finite ones only)."""
        if not np.isfinite(y).all():
            return  # the master reports non-finite outputs with its own message
        bad = [
            f"{name} = {value:.6g}"
            for name, value in zip(self.output_names, y.tolist(), strict=True)
            if abs(value) > OUTPUT_BOUND
        ]
        raise RunError(
            f"FMU '{self.name}' ({self.path.name}): output {', '.join(bad)} at step {self._k} "
            f"(t = {self._t:.6f} s) is beyond any physical value (|value| > "
            f"{OUTPUT_BOUND:g} in any unit): the model has diverged"
        )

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

    def get_reals(self, names: Sequence[str]) -> list[float]:
        """Values of any Real variables by name, now (a slow path: for checks, not steps)."""
        vrs = [self.variables[n].valueReference for n in names]
        if self.fmi_version == 2:
            return list(self._fmu.getReal(vrs))
        return list(self._fmu.getFloat64(vrs))

    def get_values(self, names: Sequence[str]) -> list[float | int | bool]:
        """Values of any Real, Integer or Boolean variables by name, now, each as its
        type (a slow path: for checks, not steps)."""
        fmu, v2 = self._fmu, self.fmi_version == 2
        out: list[float | int | bool] = []
        for n in names:
            var = self.variables[n]
            vr = [var.valueReference]
            if var.type == "Boolean":
                out.append(bool(fmu.getBoolean(vr)[0]))
            elif var.type in ("Integer", "Int32", "Int64", "Enumeration"):
                out.append(int((fmu.getInteger if v2 else fmu.getInt32)(vr)[0]))
            else:
                out.append(float((fmu.getReal if v2 else fmu.getFloat64)(vr)[0]))
        return out

    def write_bools(self, values: Sequence[bool]) -> None:
        """Set the configured Boolean inputs, in order."""
        n = len(self.bool_input_names)
        if not n:
            return
        buf = self._bin_buf
        buf[:] = [bool(v) for v in values]
        if self.fmi_version == 2:
            status = self._c_set_bool(self._comp, self._bin_vr, n, buf)
        else:
            status = self._c_set_bool(self._comp, self._bin_vr, n, buf, n)
        if status > 1:
            raise self._fail(f"set Boolean inputs returned {_STATUS.get(status, status)}", status)

    def read_ints(self) -> list[int]:
        """Current values of the configured Integer outputs."""
        n = len(self.int_output_names)
        if not n:
            return []
        if self.fmi_version == 2:
            status = self._c_get_int(self._comp, self._iout_vr, n, self._iout_buf)
        else:
            status = self._c_get_int(self._comp, self._iout_vr, n, self._iout_buf, n)
        if status > 1:
            raise self._fail(f"get Integer outputs returned {_STATUS.get(status, status)}", status)
        return list(self._iout_buf)

    def do_step(self, t: float, h: float) -> None:
        """Advance from ``t`` to ``t + h`` (one ``doStep`` call), timed by ``watch``
        (a :class:`cosim.watchdog.Watchdog`) when one is set."""
        w = self.watch
        if w is not None:  # Watchdog.begin, inlined: it runs every step
            w.slave = self
            w.t = t
            w.since = _monotonic()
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
        if w is not None:
            w.done()  # a RunError if the step took longer than the timeout
        if status > 1:
            raise self._fail(
                f"doStep at t = {t:.6f} s returned {_STATUS.get(status, status)}", status
            )
        self._k += 1  # where the outputs read next are, for messages
        self._t = t + h

    # -- the compiled step loop (cosim.kernel) ------------------------------------------

    def c_interface(self) -> dict[str, object] | None:
        """What a compiled loop needs to make this slave's per-step calls itself: the FMI
        version, the instance, the addresses of its get/set-real and doStep functions,
        the configured value references and the output buffer `read` fills. None when
        the slave is not instantiated or a call is not the FMU's C function (a test
        that wraps one in Python)."""
        calls = (self._c_get, self._c_set, self._c_do_step) if self._instantiated else ()
        if self._fatal or not calls or not all(isinstance(f, ctypes._CFuncPtr) for f in calls):
            return None
        addr = ctypes.cast
        return {
            "fmi_version": self.fmi_version,
            "component": self._comp,
            "get_real": addr(self._c_get, ctypes.c_void_p).value,
            "set_real": addr(self._c_set, ctypes.c_void_p).value,
            "do_step": addr(self._c_do_step, ctypes.c_void_p).value,
            "out_vr": self._out_vr,
            "in_vr": self._in_vr,
            "n_in": self._n_in,
            "out_buf": self._out_buf,
            "n_out": self._n_out,
        }

    def stepped_to(self, k: int, t_last: float, h: float) -> None:
        """A compiled loop made this slave's steps up to step ``k`` (its last doStep was
        from ``t_last``): where its messages place the outputs read next."""
        self._k = k
        self._t = t_last + h

    def call_failed(self, what: str, status: int) -> RunError:
        """The RunError `write` / `do_step` raise when a call returns ``status`` (> 1):
        ``what`` is "set inputs" or "doStep at t = ... s"."""
        return self._fail(f"{what} returned {_STATUS.get(status, status)}", status)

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
        self._state_kt = (self._k, self._t)  # where its outputs are, for messages

    def restore_state(self) -> None:
        """Go back to the state `save_state` saved (fmi2SetFMUstate / fmi3SetFMUState);
        the state stays saved, so it can be restored again."""
        if self._state is None:
            raise RunError(f"FMU '{self.name}' ({self.path.name}): no saved state to restore")
        status = self._c_state[1](self._comp, self._state)
        if status > 1:
            raise self._fail(f"set FMU state returned {_STATUS.get(status, status)}", status)
        self._k, self._t = self._state_kt

    def end_run(self) -> None:
        """End a run but keep the instance for the next (``setup`` resets it): what a
        study's worker does between cases instead of :meth:`terminate`, which unpacks,
        loads and instantiates again. A saved state is freed; after a fatal error
        (nothing may be called) this is :meth:`terminate`."""
        if self._fatal or self._fmu is None:
            self.terminate()
            return
        if self._state is not None:
            try:
                self._c_state[2](self._comp, ctypes.byref(self._state))
            except Exception:
                pass
            self._state = None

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
            remove_extraction(self._unzipdir)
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
