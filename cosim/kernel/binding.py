"""ctypes view of the step kernel (``stepper.c``): its structs and one call per run of steps.

`StepKernel` holds, for one run, the kernel's configuration (the FMU's functions and
value references from :meth:`cosim.slaves.fmu.FMUSlave.c_interface`, the tracker's
constants from :meth:`guidance.tracker.Tracker.law_constants`), the tracker state it
advances, the watchdog's view of the doStep in progress, and the row pointers of the
trace it fills. The Python `guidance.tracker.Tracker` stays the reference: its state is
copied in before the loop and back after it (`load_tracker`, `store_tracker`).
"""

from __future__ import annotations

import ctypes
import functools
import math
import os

import numpy as np

from cosim.kernel.build import KernelBuildError, build_kernel

__all__ = [
    "BAD_OUTPUTS",
    "DONE",
    "GET_FAILED",
    "MAX_DELAY",
    "SET_FAILED",
    "STEP_FAILED",
    "STOPPED",
    "TAKEN_OVER",
    "TIMED_OUT",
    "Config",
    "StepKernel",
    "Stop",
    "TrackerState",
    "WatchView",
    "load_kernel",
]

MAX_DELAY = 16  # stored commands the kernel's tracker holds (stepper.c)
DONE, BAD_OUTPUTS, SET_FAILED, STEP_FAILED, TIMED_OUT, TAKEN_OVER, GET_FAILED, STOPPED = range(8)

_d = ctypes.c_double
_i64 = ctypes.c_int64
_p = ctypes.c_void_p


class Config(ctypes.Structure):
    _fields_ = [
        ("fmi_version", _i64),
        ("component", _p),
        ("get_real", _p),
        ("set_real", _p),
        ("do_step", _p),
        ("out_vr", _p),
        ("in_vr", _p),
        ("n_out", _i64),
        ("n_targets", _i64),
        ("t0", _d),
        ("h", _d),
        ("output_bound", _d),
        ("g", _d),
        ("bank_lim", _d),
        ("tan_bank_lim", _d),
        ("pitch_lim", _d),
        ("tau_theta", _d),
        ("k_psi", _d),
        ("k_psi_int", _d),
        ("k_bank", _d),
        ("k_gamma", _d),
        ("k_gamma_int", _d),
        ("wn_psi", _d),
        ("wn_gamma", _d),
        ("min_speed", _d),
        ("d", _i64),
        ("window_steps", _i64),
        ("shape", _i64),
        ("k_bank_d", _d * MAX_DELAY),
        ("k_pitch_d", _d * MAX_DELAY),
        ("timeout_s", _d),
    ]


class TrackerState(ctypes.Structure):
    _fields_ = [
        ("psi_int", _d),
        ("g_int", _d),
        ("p", _d * MAX_DELAY),
        ("q", _d * MAX_DELAY),
        ("started", _i64),
        ("psi_last", _d),
        ("gamma_last", _d),
        ("psi_raw", _d),
        ("gamma_raw", _d),
        ("psi_d", _d),
        ("gamma_d", _d),
        ("psi_w", _d),
        ("gamma_w", _d),
        ("n_since", _i64),
    ]


class WatchView(ctypes.Structure):
    """The doStep in progress as the watchdog thread sees it (see stepper.c)."""

    _fields_ = [("seq", _i64), ("since", _d), ("t", _d), ("stop", _i64)]


class Stop(ctypes.Structure):
    _fields_ = [
        ("k", _i64),
        ("status", _i64),
        ("took_s", _d),
        ("phi_com", _d),
        ("theta_com", _d),
        ("read_ns", _i64),
    ]


@functools.lru_cache(maxsize=1)
def _library() -> tuple[ctypes.CDLL | None, str]:
    try:
        lib = ctypes.CDLL(str(build_kernel()))
    except (KernelBuildError, OSError) as exc:
        return None, f"the step kernel is not available ({exc})"
    ptr = ctypes.POINTER
    dp = ptr(_d)
    lib.cosim_steps.restype = ctypes.c_int
    lib.cosim_steps.argtypes = [
        ptr(Config), ptr(TrackerState), ptr(WatchView), _i64, _i64, _i64, _d, _d, _i64,
        _p, dp, dp, dp, dp, ptr(_i64), _p, _p, ptr(_i64), _i64, _d, _d, ptr(Stop),
    ]  # fmt: skip
    lib.cosim_tracker_command.restype = None
    lib.cosim_tracker_command.argtypes = [
        ptr(Config), ptr(TrackerState), _d, _d, _d, _d, _d, _d, dp, dp,
    ]  # fmt: skip
    lib.cosim_watch_take_over.restype = ctypes.c_int
    lib.cosim_watch_take_over.argtypes = [ptr(WatchView), _i64]
    lib.cosim_watch_seq.restype = _i64
    lib.cosim_watch_seq.argtypes = [ptr(WatchView)]
    lib.cosim_watch_request_stop.restype = None
    lib.cosim_watch_request_stop.argtypes = [ptr(WatchView)]
    lib.cosim_now_s.restype = _d
    lib.cosim_now_s.argtypes = []
    return lib, ""


def load_kernel() -> tuple[ctypes.CDLL | None, str]:
    """The kernel library (built on first use) and, when there is none, why.

    ``COSIM_KERNEL=0`` (or off, no, false) in the environment turns it off: every run
    then takes the Python loop."""
    if os.environ.get("COSIM_KERNEL", "").strip().lower() in ("0", "off", "no", "false"):
        return None, "COSIM_KERNEL is off"
    return _library()


def tracker_config(cfg: Config, tracker) -> None:
    """Put a `guidance.tracker.Tracker`'s constants into ``cfg``."""
    c = tracker.law_constants()
    for name in (
        "g", "h", "bank_lim", "tan_bank_lim", "pitch_lim", "tau_theta", "k_psi",
        "k_psi_int", "k_bank", "k_gamma", "k_gamma_int", "wn_psi", "wn_gamma", "min_speed",
    ):  # fmt: skip
        setattr(cfg, name, float(c[name]))
    kb, kp = c["k_bank_delay"], c["k_pitch_delay"]
    if len(kb) > MAX_DELAY:
        raise ValueError(f"{len(kb)} stored commands; the kernel holds {MAX_DELAY}")
    cfg.d = len(kb)
    cfg.window_steps = int(c["window_steps"])
    cfg.k_bank_d[: len(kb)] = [float(k) for k in kb]
    cfg.k_pitch_d[: len(kp)] = [float(k) for k in kp]
    cfg.shape = 1 if tracker.shape_reference else 0


def load_state(state: TrackerState, tracker) -> None:
    """Copy a Python tracker's state (`Tracker.snapshot`) into the kernel's."""
    snap = tracker.snapshot()
    (
        state.psi_int, state.g_int, p, q, started, state.psi_last, state.gamma_last,
        state.psi_raw, state.gamma_raw, state.psi_d, state.gamma_d, state.psi_w,
        state.gamma_w, n_since, _shape,
    ) = snap  # fmt: skip
    state.p[: len(p)] = p
    state.q[: len(q)] = q
    state.started = 1 if started else 0
    state.n_since = int(n_since)


def store_state(state: TrackerState, tracker) -> None:
    """Copy the kernel's tracker state back into the Python tracker."""
    d = len(tracker.gains.k_bank_delay)  # its stored commands
    tracker.restore(
        (
            state.psi_int, state.g_int, tuple(state.p[:d]), tuple(state.q[:d]),
            bool(state.started), state.psi_last, state.gamma_last, state.psi_raw,
            state.gamma_raw, state.psi_d, state.gamma_d, state.psi_w, state.gamma_w,
            int(state.n_since), tracker.shape_reference,
        )
    )  # fmt: skip


class StepKernel:
    """One run's compiled step loop over one FMU slave with one tracker.

    ``iface`` is :meth:`cosim.slaves.fmu.FMUSlave.c_interface`; ``timeout_s`` the
    watchdog's doStep limit (None: none). Call `bind` with the trace whose rows it fills,
    `load_tracker` before stepping and `store_tracker` after.
    """

    def __init__(
        self,
        lib: ctypes.CDLL,
        iface: dict,
        tracker,
        *,
        n_targets: int,
        t0: float,
        h: float,
        output_bound: float,
        watched: bool = False,
        timeout_s: float | None = None,
    ) -> None:
        if iface["n_in"] != 2:
            raise ValueError("the kernel writes exactly two inputs (phi_com, theta_com)")
        self.lib = lib
        self.iface = iface  # keeps the value-reference arrays and the buffer alive
        cfg = self.cfg = Config()
        cfg.fmi_version = int(iface["fmi_version"])
        cfg.component = iface["component"]
        cfg.get_real = iface["get_real"]
        cfg.set_real = iface["set_real"]
        cfg.do_step = iface["do_step"]
        cfg.out_vr = ctypes.cast(iface["out_vr"], _p)
        cfg.in_vr = ctypes.cast(iface["in_vr"], _p)
        cfg.n_out = int(iface["n_out"])
        cfg.n_targets = int(n_targets)
        if cfg.n_out != 10 + 6 * n_targets:
            raise ValueError(f"{cfg.n_out} outputs; the kernel reads 10 + 6 per target")
        cfg.t0 = float(t0)
        cfg.h = float(h)
        cfg.output_bound = float(output_bound)
        cfg.timeout_s = math.inf if timeout_s is None else float(timeout_s)
        tracker_config(cfg, tracker)
        self.state = TrackerState()
        self.watch = WatchView() if watched else None
        self.stop = Stop()
        self._cfg_p = ctypes.pointer(cfg)
        self._state_p = ctypes.pointer(self.state)
        self._watch_p = ctypes.pointer(self.watch) if watched else None
        self._stop_p = ctypes.pointer(self.stop)
        self._y = ctypes.cast(iface["out_buf"], _p)
        self._call = lib.cosim_steps
        #: the first row's read, datalink, guidance and observers times (ns), set by the
        #: caller before each `steps`
        self.first = (_i64 * 4)()
        self._first_p = ctypes.cast(self.first, ctypes.POINTER(_i64))

    def bind(self, trace) -> None:
        """Fill the rows of this `cosim.observers.Trace` (its arrays are reused)."""
        dp = ctypes.POINTER(_d)
        rows, n_t = trace.rows, int(self.cfg.n_targets)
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
        self._rows = (
            trace.t.ctypes.data_as(dp),
            trace.own.ctypes.data_as(dp),
            trace.targets.ctypes.data_as(dp),
            trace.cmd.ctypes.data_as(dp),
            trace.timing_ns.ctypes.data_as(ctypes.POINTER(_i64)),
            trace.known.ctypes.data_as(_p),
        )
        self._trace = trace  # its arrays must outlive the pointers

    def bind_known(self, known: np.ndarray) -> None:
        """The data link's known flags (N,) bool, copied into every row (kept in place:
        the link updates this array, never replaces it)."""
        n_t = int(self.cfg.n_targets)
        if known.shape != (n_t,) or known.dtype != np.bool_ or not known.flags.c_contiguous:
            raise ValueError(
                f"the known flags are {known.dtype}{list(known.shape)}; the kernel reads "
                f"C-contiguous bool[{n_t}]"
            )
        self._known = known
        self._known_p = known.ctypes.data_as(_p)

    def load_tracker(self, tracker) -> None:
        """Take the Python tracker's state and its shape flag (the look-ahead may turn the
        rate estimate off and on)."""
        load_state(self.state, tracker)
        self.cfg.shape = 1 if tracker.shape_reference else 0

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
        t, own, tg, cmd, timing, known_rows = self._rows
        vertical = psi_ref is None
        held = (0, 0.0, 0.0) if hold is None else (1, hold[0], hold[1])
        return self._call(
            self._cfg_p, self._state_p, self._watch_p, k_from, k_to, k_row0,
            0.0 if vertical else psi_ref, gamma_ref, 1 if vertical else 0,
            self._y, t, own, tg, cmd, timing, self._known_p, known_rows, self._first_p,
            *held, self._stop_p,
        )  # fmt: skip

    # -- the watchdog thread's side ------------------------------------------------

    def watch_seq(self) -> int:
        """The doStep in progress: odd ``2k + 1`` during step ``k``'s doStep."""
        return int(self.lib.cosim_watch_seq(self._watch_p))

    def take_over(self, seq: int) -> bool:
        """Take the run over from the doStep ``seq`` names, unless it has returned. Then
        the trace holds the steps before that one, as the Python loop's would (the stuck
        step's row and guidance decision are not complete)."""
        if not self.lib.cosim_watch_take_over(self._watch_p, seq):
            return False
        k = (seq - 1) // 2  # the stuck step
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
