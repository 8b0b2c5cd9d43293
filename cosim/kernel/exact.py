"""Exact mode's compiled resolution (``resolve.c``), installed into `guidance.resolution`.

`guidance.resolution._exact` resolves several targets by sampling every grazing curve,
testing every sample against every other cone and refining the vertices where two
curves cross: numpy calls on arrays of K x M x K, where a call's fixed cost dominates
for the few targets of an encounter. ``resolve.c`` is the same computation, operation
for operation, in C (built into the step kernel's library on first use): `install`
hands it to `guidance.compiled.use_exact_kernel`, and exact mode with aligned
regions then calls it for the considered targets. Where it declines (no direction
clears every whole cone, a tie-break that rests on rounding) the numpy code decides, as
it does for oriented regions, with ``COSIM_EXACT_KERNEL=0``, or without a C compiler.
The numpy code is the oracle (tests/cosim/kernel/test_compiled_exact.py).
"""

from __future__ import annotations

import ctypes
import functools
import os
import struct
import threading
from itertools import compress

import numpy as np

import guidance.resolution as resolution
from cosim.kernel.binding import library
from guidance import compiled, detection
from guidance.decision import FEASIBILITY_TOL, INFLATE, TIE
from guidance.single import APART, ROUNDING, SAMPLES_MAX, SAMPLES_MIN, SAMPLES_PER_RATIO

__all__ = ["CompiledExact", "install", "resolved"]

_d = ctypes.c_double
_i64 = ctypes.c_int64
_p = ctypes.c_void_p


class _Buffers:
    """One thread's input, output and workspace of the kernel (grown when a call needs
    more): the C call releases the GIL, so threads never share them."""

    def __init__(self, head: list[float]) -> None:
        self.head = head
        self.rows = -1
        self.grow(16)
        self.more_work(1 << 16)

    def grow(self, rows: int) -> None:
        self.inp = (_d * (len(self.head) + 9 * rows))(*self.head)
        self.out = (_d * (3 + 4 * rows))()
        self.in_at = ctypes.addressof(self.inp)
        self.out_at = ctypes.addressof(self.out)
        self.rows = rows

    def more_work(self, n: int) -> None:
        self.work = (_d * n)()
        self.work_at = ctypes.addressof(self.work)
        self.work_n = n


class CompiledExact:
    """The compiled path of `guidance.compiled` over the library's
    ``cosim_resolve_exact`` (`resolve`) and ``cosim_exact_core`` (`curves`).
    Values go in and out as lists of floats through ctypes arrays (for the few rows of
    an encounter that is cheaper than numpy's per-call overhead), kept per thread
    between calls."""

    def __init__(self, lib: ctypes.CDLL) -> None:
        for name in ("cosim_resolve_exact", "cosim_exact_core"):
            fn = getattr(lib, name)
            fn.restype = _i64
            fn.argtypes = (
                [ctypes.c_int, _p, _p, _p, _i64, _p]
                if name == "cosim_resolve_exact"
                else [ctypes.c_int, ctypes.c_int, _p, _p, _p, _i64, _p]
            )
        lib.cosim_circle.restype = None
        lib.cosim_circle.argtypes = [ctypes.c_int, _p]
        # the curves' sample angles, computed once (read only: threads share them)
        self._circle = (_d * (2 * SAMPLES_MAX))()
        lib.cosim_circle(SAMPLES_MAX, ctypes.addressof(self._circle))
        self._circle_at = ctypes.addressof(self._circle)
        lib.cosim_exact_header.restype = ctypes.c_int
        lib.cosim_exact_header.argtypes = []
        self.library = lib
        self._resolve = lib.cosim_resolve_exact
        self._core = lib.cosim_exact_core
        head = [
            *(0.0,) * 7,  # V, n, cur: per call
            INFLATE,
            FEASIBILITY_TOL,
            TIE,
            resolution._ILLINOIS_STEPS,
            resolution._ACTIVE,
            resolution._SLACK,
            resolution._CURVATURE,
            ROUNDING,
            APART,
            detection.DISCRIMINANT_ROUNDING,
            SAMPLES_MIN,
            SAMPLES_MAX,
            SAMPLES_PER_RATIO,
            *(0.0,) * 4,  # the own position and the look-ahead: per call
        ]
        if lib.cosim_exact_header() != len(head):  # a stale library: never call it
            raise RuntimeError("the kernel's cosim_resolve_exact takes another header")
        self._h = len(head)
        self._head = head
        self._local = threading.local()

    @property
    def header(self) -> list[float]:
        """The IN_* slots of resolve.c as every call starts them (the per-call ones 0)."""
        return list(self._head)

    @property
    def circle_at(self) -> int:
        """The address of the curves' sample angles (read only, shared by threads)."""
        return self._circle_at

    def _buffers(self, rows: int) -> _Buffers:
        buf = getattr(self._local, "buffers", None)
        if buf is None:
            buf = self._local.buffers = _Buffers(self._head)
        if rows > buf.rows:
            buf.grow(rows)
        return buf

    def _run(self, buf: _Buffers, call, *args) -> int:
        while True:
            code = call(*args, buf.in_at, self._circle_at, buf.work_at, buf.work_n, buf.out_at)
            if code >= 0:
                return code
            buf.more_work(-code)

    def resolve(self, p, V, n, cur, P, VT, S, look, N):
        """`resolve`'s exact mode from the conflict test on (guidance.compiled), on
        lists of floats (P, VT, S: 3 N each, S margined): None, or (status, u,
        t_entry, conflicting, considered, active)."""
        buf = self._buffers(N)
        _packer(7)(buf.inp, 0, V, *n, *cur)
        _packer(4 + 9 * N)(buf.inp, 8 * (self._h - 4), *p, look, *P, *VT, *S)
        code = self._run(buf, self._resolve, N)
        if code == 0:
            return None
        return resolved(code, n, buf.out[: 3 + 4 * N], N)

    def curves(self, r, vt, s, V, n, cur, m):
        """`_exact`'s steps 1 and 2 for considered rows given as lists of 3 floats
        (s margined): None, or (u, active) with u a list of 3 floats."""
        K = len(r)
        buf = self._buffers(K)
        inp, h = buf.inp, self._h
        inp[0:7] = [V, *n, *cur]
        inp[h : h + 9 * K] = [x for rows in (r, vt, s) for row in rows for x in row]
        if self._run(buf, self._core, K, m) == 0:
            return None
        out = buf.out[: 3 + K]
        return out[:3], list(compress(range(K), out[3:]))


@functools.lru_cache(maxsize=64)
def _packer(n: int):
    """Writes n floats into a buffer at a byte offset: half the cost of a ctypes slice
    assignment for the rows of a few targets."""
    return struct.Struct(f"{n}d").pack_into


def resolved(code: int, n: list[float], out: list[float], N: int) -> tuple:
    """``cosim_resolve_exact``'s answer (``code`` 1 or 2, ``out`` its 3 + 4 N outputs as
    floats) as `CompiledExact.resolve` returns it: (status, u, t_entry, conflicting,
    considered, active); ``n`` the unit nominal, the direction of a "clear" answer. The
    step loop's guard (cosim.kernel.loop) records its steps in the same layout."""
    t_entry = np.array(out[3 : 3 + N])
    if code == 1:
        return "clear", n, t_entry, (), (), ()
    by_entry = out[3 + N : 3 + 2 * N]  # the conflicts, then -1 after the last
    last = by_entry.index(-1.0) if -1.0 in by_entry else N
    conflicting = tuple(map(int, by_entry[:last]))
    considered = tuple(compress(range(N), out[3 + 2 * N : 3 + 3 * N]))
    active = tuple(compress(range(N), out[3 + 3 * N :]))
    return "avoiding", out[:3], t_entry, conflicting, considered, active


def install() -> bool:
    """Install the compiled path (the library built on first use, with the step loop's);
    False when there is none, and then the numpy code decides: ``COSIM_EXACT_KERNEL=0``
    (or off, no, false) in the environment, or no library (no C compiler: a note said
    why). ``COSIM_KERNEL`` is the step loop's switch and leaves this one alone."""
    if os.environ.get("COSIM_EXACT_KERNEL", "").strip().lower() in ("0", "off", "no", "false"):
        compiled.use_exact_kernel(None)
        return False
    lib, _ = library()
    if lib is None:
        compiled.use_exact_kernel(None)
        return False
    current = compiled.exact_kernel()
    if not (isinstance(current, CompiledExact) and current.library is lib):
        compiled.use_exact_kernel(CompiledExact(lib))
    return True
