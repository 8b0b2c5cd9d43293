"""ctypes view of the step kernel (``stepper.c``): its structs and one call per run of steps.

`StepKernel` holds, for one run, the kernel's small explicit objects: the plant (each
FMU's functions, value references and output buffer,
:meth:`cosim.slaves.fmu.FMUSlave.c_interface`, and, for a port-mapped plant or target
FMUs, the gather, scales and offsets that make the roles of their outputs), the timing, the
tracker's constants and state, the watchdog's view of the doStep in progress, and the
rows of the trace it fills. Every struct is declared once, in :mod:`cosim.kernel.structs`
(the tracker's in `guidance.tracker.TRACKER_CONSTANTS` and ``TRACKER_STATE``); the C
header and these ctypes views are both generated from it. The Python
`guidance.tracker.Tracker` stays the reference: its state is copied in before a run of
steps and back after it (`load_tracker`, `store_tracker`).
"""

from __future__ import annotations

import ctypes
import functools
import math
import os

import numpy as np

from cosim.kernel.build import KernelBuildError, build_kernel
from cosim.kernel.structs import MAX_DELAY, STRUCTS, ctypes_struct
from guidance.tracker import TRACKER_CONSTANTS, TRACKER_STATE

__all__ = [
    "BAD_OUTPUTS",
    "DONE",
    "GET_FAILED",
    "GUIDE",
    "MAX_DELAY",
    "SET_FAILED",
    "STEP_FAILED",
    "STOPPED",
    "TAKEN_OVER",
    "TIMED_OUT",
    "Fmu",
    "Guard",
    "Plant",
    "Rows",
    "Run",
    "StepKernel",
    "Stop",
    "Timing",
    "TrackerConfig",
    "TrackerState",
    "WatchView",
    "fly",
    "fmu_view",
    "library",
    "load_kernel",
    "load_state",
    "store_state",
    "tracker_config",
]

DONE, BAD_OUTPUTS, SET_FAILED, STEP_FAILED, TIMED_OUT, TAKEN_OVER, GET_FAILED, STOPPED = range(8)
GUIDE = 8  # the guard stopped at a guidance step: Python guides there

_d = ctypes.c_double
_i64 = ctypes.c_int64
_p = ctypes.c_void_p

_VIEWS = {name: ctypes_struct(name) for name in STRUCTS}  # in COSIM_STRUCTS' order
TrackerConfig = _VIEWS["TrackerConfig"]
TrackerState = _VIEWS["TrackerState"]
Fmu = _VIEWS["Fmu"]
Plant = _VIEWS["Plant"]
Timing = _VIEWS["Timing"]
Rows = _VIEWS["Rows"]
Run = _VIEWS["Run"]
WatchView = _VIEWS["Watch"]  # the doStep in progress as the watchdog thread sees it
Stop = _VIEWS["Stop"]
Guard = _VIEWS["Guard"]


@functools.lru_cache(maxsize=1)
def _library() -> tuple[ctypes.CDLL | None, str]:
    try:
        lib = ctypes.CDLL(str(build_kernel()))
    except (KernelBuildError, OSError) as exc:
        return None, f"the step kernel is not available ({exc})"
    ptr = ctypes.POINTER
    dp = ptr(_d)
    lib.cosim_struct_sizes.restype = None
    lib.cosim_struct_sizes.argtypes = [ptr(_i64)]
    sizes = (_i64 * len(STRUCTS))()
    lib.cosim_struct_sizes(sizes)
    for (name, view), size in zip(_VIEWS.items(), sizes, strict=True):
        if ctypes.sizeof(view) != size:  # a stale or foreign library: never call it
            return None, (
                f"the step kernel's {name} is {size} bytes, its ctypes view "
                f"{ctypes.sizeof(view)} (a stale library)"
            )
    lib.cosim_steps.restype = ctypes.c_int
    lib.cosim_steps.argtypes = [
        ptr(Plant), ptr(Timing), ptr(TrackerConfig), ptr(TrackerState), ptr(WatchView),
        ptr(Rows), ptr(Run), ptr(Stop), ptr(Guard),
    ]  # fmt: skip
    lib.cosim_tracker_command.restype = None
    lib.cosim_tracker_command.argtypes = [
        ptr(TrackerConfig), ptr(TrackerState), _d, _d, _d, _d, _d, _d, dp, dp,
    ]  # fmt: skip
    for name in ("cosim_hypot",):
        getattr(lib, name).restype = _d
        getattr(lib, name).argtypes = [_d, _d]
    lib.cosim_wrap_heading.restype = _d
    lib.cosim_wrap_heading.argtypes = [_d]
    lib.cosim_watch_take_over.restype = ctypes.c_int
    lib.cosim_watch_take_over.argtypes = [ptr(WatchView), _i64]
    lib.cosim_watch_seq.restype = _i64
    lib.cosim_watch_seq.argtypes = [ptr(WatchView)]
    lib.cosim_watch_request_stop.restype = None
    lib.cosim_watch_request_stop.argtypes = [ptr(WatchView)]
    lib.cosim_now_s.restype = _d
    lib.cosim_now_s.argtypes = []
    lib.cosim_fly.restype = _i64
    lib.cosim_fly.argtypes = [ptr(Fmu), _d, _d, _i64, _p, ptr(ctypes.c_int)]
    return lib, ""


def load_kernel() -> tuple[ctypes.CDLL | None, str]:
    """The kernel library (built on first use) and, when there is none, why.

    ``COSIM_KERNEL=0`` (or off, no, false) in the environment turns it off: every run
    then takes the Python loop."""
    if os.environ.get("COSIM_KERNEL", "").strip().lower() in ("0", "off", "no", "false"):
        return None, "COSIM_KERNEL is off"
    return _library()


def library() -> tuple[ctypes.CDLL | None, str]:
    """The kernel library whatever ``COSIM_KERNEL`` says (exact mode's compiled
    resolution, :mod:`cosim.kernel.exact`, has its own switch), or None and why."""
    return _library()


def tracker_config(cfg: TrackerConfig, tracker) -> None:
    """Put a `guidance.tracker.Tracker`'s constants (`Tracker.law_constants`) into ``cfg``."""
    constants = tracker.law_constants()
    for name, kind in TRACKER_CONSTANTS:
        value = constants[name]
        if kind == "floats":
            if len(value) > MAX_DELAY:
                raise ValueError(f"{len(value)} stored commands; the kernel holds {MAX_DELAY}")
            getattr(cfg, name)[: len(value)] = [float(v) for v in value]
        else:
            setattr(cfg, name, float(value) if kind == "float" else int(value))


def load_state(state: TrackerState, tracker) -> None:
    """Copy a Python tracker's state (`Tracker.snapshot`) into the kernel's."""
    for (name, kind), value in zip(TRACKER_STATE, tracker.snapshot(), strict=True):
        if kind == "floats":
            getattr(state, name)[: len(value)] = value
        else:
            setattr(state, name, value if kind == "float" else int(value))


def store_state(state: TrackerState, tracker) -> None:
    """Copy the kernel's tracker state back into the Python tracker."""
    d = len(tracker.gains.k_bank_delay)  # its stored commands
    out = []
    for name, kind in TRACKER_STATE:
        value = getattr(state, name)
        if kind == "floats":
            value = tuple(value[:d])
        elif kind != "float":
            value = bool(value) if kind == "bool" else int(value)
        out.append(value)
    tracker.restore(tuple(out))


def fmu_view(iface: dict) -> Fmu:
    """The kernel's view of one FMU slave (:meth:`cosim.slaves.fmu.FMUSlave.c_interface`)."""
    fmu = Fmu()
    fmu.fmi_version = int(iface["fmi_version"])
    fmu.component = iface["component"]
    fmu.get_real = iface["get_real"]
    fmu.set_real = iface["set_real"]
    fmu.do_step = iface["do_step"]
    fmu.out_vr = ctypes.cast(iface["out_vr"], _p)
    fmu.in_vr = ctypes.cast(iface["in_vr"], _p)
    fmu.n_out = int(iface["n_out"])
    fmu.n_in = int(iface["n_in"])
    fmu.y = ctypes.cast(iface["out_buf"], _p)
    return fmu


def fly(lib: ctypes.CDLL, iface: dict, t0: float, h: float, n: int) -> tuple[np.ndarray, int, int]:
    """An initialised FMU slave flown ``n`` steps of ``h`` from ``t0`` (step j from ``t0 +
    j h``), no inputs written: its outputs (n + 1, outputs) before the first step and after
    each, and ``(0, 0)``, or the 1-based step whose doStep or read failed (0: the first
    read) and its status (the rows after it unset)."""
    rows = np.empty((n + 1, int(iface["n_out"])))
    status = ctypes.c_int(0)
    fmu = fmu_view(iface)
    failed = int(lib.cosim_fly(ctypes.byref(fmu), t0, h, n, rows.ctypes.data, ctypes.byref(status)))
    return rows, failed, int(status.value)


class StepKernel:
    """One run's compiled step loop over a plant's FMU slaves with one tracker.

    ``ifaces`` are the slaves' :meth:`cosim.slaves.fmu.FMUSlave.c_interface`, in stepping
    order (the own UAV's first: it takes the two commands). ``mapping`` None: the first
    FMU's outputs are the roles (10 own, 6 a target: the built-in names); else
    :meth:`cosim.slaves.system.SystemPlant.kernel_plan`: where each role comes from (FMU,
    output), its scale and offset, and the buffers the roles go to. Steps are at
    ``t0 + k h``; ``timeout_s`` the watchdog's limit on each doStep (None: none). Call
    `bind` with the trace whose rows it fills, `load_tracker` before stepping and
    `store_tracker` after.
    """

    def __init__(
        self,
        lib: ctypes.CDLL,
        ifaces: list[dict],
        tracker,
        *,
        n_targets: int,
        t0: float,
        h: float,
        output_bound: float,
        watched: bool = False,
        timeout_s: float | None = None,
        mapping: dict | None = None,
    ) -> None:
        if not ifaces:
            raise ValueError("no FMU to step")
        if ifaces[0]["n_in"] != 2:
            raise ValueError("the kernel writes exactly two inputs (phi_com, theta_com)")
        if any(iface["n_in"] != 0 for iface in ifaces[1:]):
            raise ValueError("only the own UAV's FMU takes inputs")
        self.lib = lib
        self.ifaces = ifaces  # keeps the value-reference arrays and the buffers alive
        self.fmus = (Fmu * len(ifaces))(*[fmu_view(iface) for iface in ifaces])
        plant = self.plant = Plant()
        plant.fmus = ctypes.addressof(self.fmus)
        plant.n_fmu = len(ifaces)
        plant.n_targets = int(n_targets)
        plant.output_bound = float(output_bound)
        plant.timeout_s = math.inf if timeout_s is None else float(timeout_s)
        self.n_fmu = len(ifaces)
        self.n_targets = int(n_targets)
        if mapping is None:
            if self.fmus[0].n_out != 10 + 6 * n_targets or len(ifaces) != 1:
                raise ValueError(
                    f"{self.fmus[0].n_out} outputs; the kernel reads 10 + 6 per target"
                )
            y = ctypes.addressof(ifaces[0]["out_buf"])
            plant.mapped = 0
            plant.own, plant.targets = y, y + 10 * 8
            plant.cmd_scale[:] = (1.0, 1.0)
        else:
            self._map(mapping)
        self.timing = Timing(float(t0), float(h))
        self.cfg = TrackerConfig()
        tracker_config(self.cfg, tracker)
        self.state = TrackerState()
        self.watch = WatchView() if watched else None
        self.stop = Stop()
        #: the guard (CompiledSteps.arm_guard, cosim.kernel.loop, fills it; off until then)
        self.guard = Guard()
        self.rows = Rows()
        #: the run of steps `steps` asks for; its ``first_ns`` (the first row's read,
        #: datalink, guidance and observers times, ns) set by the caller before each call
        self.run = Run()
        self.first = self.run.first_ns
        ref = ctypes.byref
        self._args = (
            ref(plant), ref(self.timing), ref(self.cfg), ref(self.state),
            None if self.watch is None else ref(self.watch),
            ref(self.rows), ref(self.run), ref(self.stop), ref(self.guard),
        )  # fmt: skip
        self._watch_p = None if self.watch is None else ctypes.pointer(self.watch)
        self._call = lib.cosim_steps

    def _map(self, mapping: dict) -> None:
        """The gather of a port-mapped plant: the address of each role's FMU output."""
        plant, n_t = self.plant, self.n_targets
        own_buf, targets_buf = mapping["own_buf"], mapping["targets_buf"]
        for arr, shape in ((own_buf, (10,)), (targets_buf, (n_t, 6))):
            if arr.shape != shape or arr.dtype != np.float64 or not arr.flags.c_contiguous:
                raise ValueError(f"a role buffer is {arr.dtype}{list(arr.shape)}, not {shape}")
        n_out = [int(f.n_out) for f in self.fmus]
        bases = [ctypes.addressof(iface["out_buf"]) for iface in self.ifaces]

        def gather(src, n: int):
            if len(src) != n:
                raise ValueError(f"{len(src)} gathered roles, {n} expected")
            for m, i in src:
                if not (0 <= m < self.n_fmu and 0 <= i < n_out[m]):
                    raise ValueError(f"output {i} of FMU {m} is not one the kernel reads")
            return (ctypes.c_void_p * max(n, 1))(*[bases[m] + 8 * int(i) for m, i in src])

        def doubles(values, n: int):
            if len(values) != n:
                raise ValueError(f"{len(values)} factors, {n} expected")
            return (_d * max(n, 1))(*[float(v) for v in values])

        # kept alive with the kernel: the C side holds their addresses
        self._own_src = gather(mapping["own_src"], 9)
        self._own_scale = doubles(mapping["own_scale"], 9)
        self._own_offset = doubles(mapping["own_offset"], 9)
        self._target_src = gather(mapping["target_src"], 6 * n_t)
        self._target_scale = doubles(mapping["target_scale"], 6 * n_t)
        self._role_bufs = (own_buf, targets_buf)
        plant.mapped = 1
        plant.own, plant.targets = own_buf.ctypes.data, targets_buf.ctypes.data
        plant.own_src = ctypes.addressof(self._own_src)
        plant.own_scale = ctypes.addressof(self._own_scale)
        plant.own_offset = ctypes.addressof(self._own_offset)
        plant.target_src = ctypes.addressof(self._target_src)
        plant.target_scale = ctypes.addressof(self._target_scale)
        plant.polar = int(bool(mapping["polar"]))
        plant.has_heading = int(bool(mapping["has_heading"]))
        plant.cmd_scale[:] = [float(c) for c in mapping["cmd_scale"]]

    def bind(self, trace) -> None:
        """Fill the rows of this `cosim.observers.Trace` (its arrays are reused)."""
        rows, n_t = trace.rows, self.n_targets
        shapes = {  # what the kernel writes, row by row: it must fit
            "t": ((rows,), np.float64),
            "own": ((rows, 10), np.float64),
            "targets": ((rows, n_t, 6), np.float64),
            "cmd": ((rows, 2), np.float64),
            "timing_ns": ((rows, 6), np.int64),
            "known": ((rows, n_t), np.bool_),
        }
        for name, (shape, dtype) in shapes.items():
            arr = getattr(trace, name)
            if arr.shape != shape or arr.dtype != dtype or not arr.flags.c_contiguous:
                raise ValueError(
                    f"trace.{name} is {arr.dtype}{list(arr.shape)}; the kernel writes "
                    f"C-contiguous {np.dtype(dtype)}{list(shape)} (the plant has {n_t} "
                    "target(s))"
                )
            setattr(self.rows, name, arr.ctypes.data)
        self._trace = trace  # its arrays must outlive the pointers

    def bind_known(self, known: np.ndarray) -> None:
        """The data link's known flags (N,) bool, copied into every row (kept in place:
        the link updates this array, never replaces it)."""
        n_t = self.n_targets
        if known.shape != (n_t,) or known.dtype != np.bool_ or not known.flags.c_contiguous:
            raise ValueError(
                f"the known flags are {known.dtype}{list(known.shape)}; the kernel reads "
                f"C-contiguous bool[{n_t}]"
            )
        self._known = known
        self.rows.known_now = known.ctypes.data

    def load_tracker(self, tracker) -> None:
        """Take the Python tracker's state, its shape flag included (the look-ahead may
        turn the rate estimate off and on)."""
        load_state(self.state, tracker)

    def store_tracker(self, tracker) -> None:
        store_state(self.state, tracker)

    def steps(
        self,
        k_from: int,
        k_to: int,
        k_row0: int,
        psi_ref: float | None,
        gamma_ref: float,
        hold: tuple[float, float] | None = None,
    ) -> int:
        """Steps ``k_from .. k_to - 1`` flying the reference (``psi_ref`` None: a vertical
        direction); rows from ``k_row0`` on; the first row's read, datalink, guidance and
        observers times from `first` (ns); ``hold``: command these ``(phi, theta)``
        instead of the tracker's. Returns a status code of this module; where it stopped,
        the last commands and the final read's time are in `stop`."""
        rows = self._trace.rows
        if not (k_row0 <= k_from < k_to <= k_row0 + rows):  # every row inside the trace
            raise ValueError(f"steps {k_from}..{k_to} do not fit rows {k_row0}+{rows}")
        run = self.run
        run.k_from, run.k_to, run.k_row0 = k_from, k_to, k_row0
        run.vertical = psi_ref is None
        run.psi_ref = 0.0 if psi_ref is None else psi_ref
        run.gamma_ref = gamma_ref
        if hold is None:
            run.hold = 0
        else:
            run.hold, run.hold_phi, run.hold_theta = 1, hold[0], hold[1]
        return self._call(*self._args)

    # -- the watchdog thread's side ------------------------------------------------

    def watch_seq(self) -> int:
        """The doStep in progress: odd ``2 (k n + m) + 1`` during FMU ``m``'s doStep of
        step ``k`` (``n`` FMUs)."""
        return int(self.lib.cosim_watch_seq(self._watch_p))

    def fmu_of(self, seq: int) -> int:
        """Which FMU's doStep (its index in the stepping order) ``seq`` names."""
        return ((seq - 1) // 2) % self.n_fmu

    def take_over(self, seq: int) -> bool:
        """Take the run over from the doStep ``seq`` names, unless it has returned. Then
        the trace holds the steps before that one, as the Python loop's would (the stuck
        step's row and guidance decision are not complete)."""
        if not self.lib.cosim_watch_take_over(self._watch_p, seq):
            return False
        k = ((seq - 1) // 2) // self.n_fmu  # the stuck step
        tr = self._trace
        tr.n = max(0, k - tr.k0)
        tr.guidance = [ev for ev in tr.guidance if ev.k < k]
        return True

    def request_stop(self) -> None:
        """End the run of steps at the next step boundary (the thread saw a signal)."""
        self.lib.cosim_watch_request_stop(self._watch_p)

    def elapsed_s(self, since: float) -> float:
        """Seconds since ``since`` on the clock the kernel stamps doSteps with."""
        return float(self.lib.cosim_now_s()) - since
