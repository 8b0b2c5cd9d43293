"""Build the compiled step loop (``stepper.c``) with the system C compiler, on first use.

Its structs come from one declaration: ``cosim_structs.h`` is generated from
:mod:`cosim.kernel.structs` (`c_header`) into a scratch directory on the include path,
never written by hand. The library is cached next to the plant FMU
(:func:`plant.build.cache_dir`), keyed by a SHA-256 of the source, the generated header,
the compiler's identity and the flags, and written under a temporary name and moved
into place, so concurrent first runs (a sweep's workers) never
load a half-written file. Without a C compiler there is no library and the master runs
its Python loop (:func:`cosim.kernel.binding.load_kernel` says why).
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
from plant.build import CFLAGS, PlantBuildError, cache_dir, compiler_identity, find_compiler

__all__ = ["KERNEL_CFLAGS", "KERNEL_SOURCE", "KernelBuildError", "build_kernel"]

KERNEL_SOURCE = pathlib.Path(__file__).resolve().parent / "stepper.c"

#: the plant's flags (plant.build.CFLAGS: no fused multiply-add, so the tracker rounds as
#: the Python one does) in C11, for <stdatomic.h>
KERNEL_CFLAGS = (*("-std=c11" if f == "-std=c99" else f for f in CFLAGS), "-fno-fast-math")
_RECIPE = b"uav-cosim step kernel 2"


class KernelBuildError(RuntimeError):
    """The step kernel could not be built (no C compiler, or compilation failed)."""


def _suffix() -> str:
    return {"win32": ".dll", "darwin": ".dylib"}.get(sys.platform, ".so")


def build_kernel() -> pathlib.Path:
    """The step kernel's shared library: from the cache, or compiled now.

    Raises KernelBuildError when there is no compiler or the compilation fails.
    """
    try:
        compiler = find_compiler()
        identity = compiler_identity(tuple(compiler))
    except PlantBuildError as exc:
        raise KernelBuildError(str(exc)) from None
    header = c_header().encode()
    digest = hashlib.sha256(_RECIPE)
    for part in (KERNEL_SOURCE.read_bytes(), header, identity):
        digest.update(len(part).to_bytes(8, "little") + part)
    digest.update(" ".join(KERNEL_CFLAGS).encode())
    cache = cache_dir()
    cache.mkdir(parents=True, exist_ok=True)
    lib = cache / f"cosim-kernel-{digest.hexdigest()[:16]}{_suffix()}"
    if lib.is_file():
        return lib
    fd, tmp = tempfile.mkstemp(dir=cache, prefix=".kernel-", suffix=_suffix())
    os.close(fd)
    include = tempfile.TemporaryDirectory(dir=cache, prefix=".kernel-include-")
    (pathlib.Path(include.name) / "cosim_structs.h").write_bytes(header)
    cmd = [*compiler, *KERNEL_CFLAGS, "-I", include.name, str(KERNEL_SOURCE), "-o", tmp, "-lm"]
    try:
        try:
            res = subprocess.run(cmd, capture_output=True, text=True, check=False, timeout=300)
        except OSError as exc:
            raise KernelBuildError(f"cannot run the C compiler: {exc}") from None
        if res.returncode != 0:
            output = (res.stdout + res.stderr).strip() or "(no output)"
            raise KernelBuildError(
                f"compiling the step kernel failed (exit {res.returncode}).\n"
                f"command: {shlex.join(cmd)}\n{output}"
            )
        os.replace(tmp, lib)
    finally:
        pathlib.Path(tmp).unlink(missing_ok=True)
        include.cleanup()
    return lib
