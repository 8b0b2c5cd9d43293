"""Build the compiled step loop (``stepper.c``, with exact mode's compiled resolution,
``resolve.c``) with the system C compiler, on first use.

Its structs come from one declaration: ``cosim_structs.h`` is generated from
:mod:`cosim.kernel.structs` (`c_header`) into a scratch directory on the include path,
never written by hand. The library is cached next to the plant FMU
(:func:`plant.build.cache_dir`), keyed by a SHA-256 of the source, the generated header,
the compiler's identity and the flags, and written under a temporary name and moved
into place, so concurrent first runs (a sweep's workers) never load a half-written file.
Each library's size and hash are recorded beside it when it is built and checked before
it is loaded (:mod:`plant.cache`): a truncated, emptied or replaced library is rebuilt,
with a note, never handed to ``dlopen`` (which would kill the process with SIGBUS).
Without a usable C compiler a library built from the same source, header and flags by
any compiler is taken from the cache; without either, or when the compilation fails or
takes longer than ``COSIM_COMPILE_TIMEOUT_S``, the master runs its Python loop, and one
note on stderr says why (:func:`cosim.kernel.binding.load_kernel`).
"""

from __future__ import annotations

import hashlib
import os
import pathlib
import shlex
import subprocess
import sys
import tempfile

from cosim.kernel.structs import c_header
from plant.build import (
    CFLAGS,
    PlantBuildError,
    cache_dir,
    compile_timeout_s,
    compiler_identity,
    find_compiler,
)
from plant.cache import find_recorded, notice, record_as, verify

__all__ = ["KERNEL_CFLAGS", "KERNEL_SOURCE", "KERNEL_SOURCES", "KernelBuildError", "build_kernel"]

KERNEL_SOURCE = pathlib.Path(__file__).resolve().parent / "stepper.c"
#: every source compiled into the one library: the step loop and exact mode's
#: compiled resolution (``resolve.c``)
KERNEL_SOURCES = (KERNEL_SOURCE, KERNEL_SOURCE.with_name("resolve.c"))

#: the plant's flags (plant.build.CFLAGS: no fused multiply-add, so the tracker rounds as
#: the Python one does) in C11, for <stdatomic.h>; loops vectorized where the compiler
#: can, with neither errno nor floating-point traps to keep (the kernel reads neither):
#: the values are the same to the bit, as nothing is reassociated or contracted
KERNEL_CFLAGS = (
    *("-std=c11" if f == "-std=c99" else f for f in CFLAGS),
    "-fno-fast-math",
    "-ftree-vectorize",
    "-fno-math-errno",
    "-fno-trapping-math",
)
_RECIPE = b"uav-cosim step kernel 2"


class KernelBuildError(RuntimeError):
    """The step kernel could not be built (no C compiler, or compilation failed)."""


def _suffix() -> str:
    return {"win32": ".dll", "darwin": ".dylib"}.get(sys.platform, ".so")


def build_kernel() -> pathlib.Path:
    """The step kernel's shared library: from the cache (checked), or compiled now.

    Raises KernelBuildError when there is no library and none can be built (no usable
    compiler, a failed or too long compilation, a cache that cannot be written); a note
    on stderr says so once, as the run goes on in the Python loop.
    """
    try:
        return _build_kernel()
    except KernelBuildError as exc:
        first = str(exc).splitlines()[0]
        notice(f"the step kernel cannot be built ({first}): runs take the Python loop")
        raise


def _recipe(source: bytes, header: bytes) -> str:
    """The source, header and flags without the compiler: what a cached library was
    built from (recorded beside it, so a warm cache is found without a compiler)."""
    digest = hashlib.sha256(_RECIPE)
    for part in (source, header):
        digest.update(len(part).to_bytes(8, "little") + part)
    digest.update(" ".join(KERNEL_CFLAGS).encode())
    return digest.hexdigest()


def _build_kernel() -> pathlib.Path:
    source = b"".join(
        len(b := path.read_bytes()).to_bytes(8, "little") + b for path in KERNEL_SOURCES
    )
    header = c_header().encode()
    recipe = _recipe(source, header)
    cache = cache_dir()
    try:
        compiler = find_compiler()
        identity = compiler_identity(tuple(compiler))
    except PlantBuildError as exc:
        warm = find_recorded(cache, f"cosim-kernel-*{_suffix()}", recipe)
        if warm is not None:  # a warm cache needs no compiler
            return warm
        raise KernelBuildError(str(exc)) from None
    digest = hashlib.sha256(_RECIPE)
    for part in (source, header, identity):
        digest.update(len(part).to_bytes(8, "little") + part)
    digest.update(" ".join(KERNEL_CFLAGS).encode())
    lib = cache / f"cosim-kernel-{digest.hexdigest()[:16]}{_suffix()}"
    if lib.exists():
        bad = verify(lib)
        if bad is None:
            return lib
        notice(f"the cached step kernel {lib} is not used ({bad}): it is rebuilt")
    try:
        fd, tmp = tempfile.mkstemp(dir=cache, prefix=".kernel-", suffix=_suffix())
    except OSError as exc:
        raise KernelBuildError(
            f"cannot write in the cache {cache}: {exc.strerror or exc}"
        ) from None
    os.close(fd)
    timeout = compile_timeout_s()
    try:
        include = tempfile.TemporaryDirectory(dir=cache, prefix=".kernel-include-")
        (pathlib.Path(include.name) / "cosim_structs.h").write_bytes(header)
    except OSError as exc:
        pathlib.Path(tmp).unlink(missing_ok=True)
        why = exc.strerror or exc
        raise KernelBuildError(f"cannot write in the cache {cache}: {why}") from None
    sources = [str(path) for path in KERNEL_SOURCES]
    cmd = [*compiler, *KERNEL_CFLAGS, "-I", include.name, *sources, "-o", tmp, "-lm"]
    try:
        try:  # SIGINT and SIGTERM (as cosim raises them) stop the compiler too
            res = subprocess.run(
                cmd,
                capture_output=True,
                text=True,
                check=False,
                timeout=timeout,
                stdin=subprocess.DEVNULL,
            )
        except OSError as exc:
            raise KernelBuildError(f"cannot run the C compiler: {exc}") from None
        except subprocess.TimeoutExpired:
            raise KernelBuildError(
                f"compiling the step kernel took longer than {timeout:g} s "
                f"(COSIM_COMPILE_TIMEOUT_S) and was stopped; command: {shlex.join(cmd)}"
            ) from None
        if res.returncode != 0:
            output = (res.stdout + res.stderr).strip() or "(no output)"
            raise KernelBuildError(
                f"compiling the step kernel failed (exit {res.returncode}).\n"
                f"command: {shlex.join(cmd)}\n{output}"
            )
        try:
            record_as(tmp, lib, recipe)  # its size and hash, before it is in place
            os.replace(tmp, lib)
        except OSError as exc:
            raise KernelBuildError(
                f"cannot write in the cache {cache}: {exc.strerror or exc}"
            ) from None
    finally:
        pathlib.Path(tmp).unlink(missing_ok=True)
        include.cleanup()
    return lib
