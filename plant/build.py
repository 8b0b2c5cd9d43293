"""Build the UAVPlant FMU (FMI 2.0 or 3.0 co-simulation) with the system C compiler.

``build_fmu`` compiles ``plant/uav`` and ``plant/src`` into one shared library, zips it
with its model description, and caches the result under ``$XDG_CACHE_HOME/uav-cosim/``
(default ``~/.cache/uav-cosim``), keyed by a SHA-256 of the sources, the FMI headers,
the compiler's identity and the flags. A cache hit costs one ``cc --version`` call and
a check of the FMU against the size and SHA-256 recorded when it was built
(:mod:`plant.cache`: a damaged FMU is rebuilt); without a usable compiler an FMU built
from the same sources by any compiler is taken from the cache. The cache folder is used
only when it is the user's own and private (:func:`plant.cache.private_folder`).
Every file is written to a temporary name and moved into place with ``os.replace``, so
two processes building at once both succeed and never see a half-written FMU.
Compilations are stopped after ``COSIM_COMPILE_TIMEOUT_S`` (default 120 s).

The constants header ``plant_constants.h`` and the model description are generated at
build time from the one table (``plant.constants``, ``plant.xmlgen``) and hashed as they
are generated, so an edit of the table rebuilds the FMU.

The instantiation token (FMI 2 GUID) is derived from the same hash: a rebuilt binary
never pairs with a stale model description.
"""

from __future__ import annotations

import functools
import hashlib
import os
import pathlib
import shlex
import shutil
import subprocess
import tempfile
import uuid
import zipfile

from plant.cache import fallback_folder, find_recorded, notice, private_folder, record_as, verify

__all__ = [
    "CFLAGS",
    "CONSTANTS_HEADER",
    "LDLIBS",
    "MODEL_DIR",
    "MODEL_IDENTIFIER",
    "PLANT_DIR",
    "SRC_DIR",
    "STALE_BUILD_S",
    "TOKEN_PLACEHOLDER",
    "PlantBuildError",
    "build_fmu",
    "cache_dir",
    "compile_timeout_s",
    "compiler_identity",
    "find_compiler",
    "instantiation_token",
    "recipe_hash",
    "source_hash",
]


PLANT_DIR = pathlib.Path(__file__).resolve().parent
MODEL_DIR = PLANT_DIR / "uav"
SRC_DIR = PLANT_DIR / "src"
MODEL_IDENTIFIER = "UAVPlant"
TOKEN_PLACEHOLDER = "@INSTANTIATION_TOKEN@"

CFLAGS = (
    "-O2",
    "-fPIC",
    "-shared",
    "-fvisibility=hidden",
    "-Wall",
    "-Wextra",
    "-Wpedantic",
    "-Werror",
    "-std=c99",
    # no fused multiply-add: the same results whatever -march a user's CC implies
    "-ffp-contract=off",
)
LDLIBS = ("-lm",)

_COMMON_SOURCES = ("src/cosimulation.c", "src/solver.c", "uav/model.c")
_GLUE = {2: "src/fmi2Functions.c", 3: "src/fmi3Functions.c"}
_XML = {2: "uav/FMI2.xml", 3: "uav/FMI3.xml"}
CONSTANTS_HEADER = "plant_constants.h"
_HEADERS = {
    2: ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"),
    3: ("fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"),
}
# Bump when the build recipe changes in a way the hashed inputs do not show.
_RECIPE_VERSION = b"uav-cosim plant build 2"


class PlantBuildError(RuntimeError):
    """The plant FMU could not be built (no C compiler, or compilation failed)."""


def cache_dir() -> pathlib.Path:
    """Return the FMU cache folder: ``$XDG_CACHE_HOME/uav-cosim`` or ``~/.cache/uav-cosim``,
    created mode 0700; one that is not the user's own and private (a link, another user's,
    writable by others) is replaced by a private temporary folder (plant.cache)."""
    root = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return private_folder(pathlib.Path(root) / "uav-cosim", "the FMU cache")


def compile_timeout_s() -> float:
    """Longest a compilation may take: ``$COSIM_COMPILE_TIMEOUT_S``, default 120 s."""
    try:
        value = float(os.environ.get("COSIM_COMPILE_TIMEOUT_S", "") or 120.0)
    except ValueError:
        value = 120.0
    return value if 0 < value < float("inf") else 120.0


def find_compiler() -> list[str]:
    """Return the C compiler command: ``$CC`` if set, else the first of cc, gcc, clang."""
    cc = os.environ.get("CC", "").strip()
    if cc:
        argv = shlex.split(cc)
        if shutil.which(argv[0]) is None:
            raise PlantBuildError(f"CC={cc!r} is not an executable on PATH")
        return argv
    for name in ("cc", "gcc", "clang"):
        path = shutil.which(name)
        if path:
            return [path]
    raise PlantBuildError(
        "no C compiler found: looked for cc, gcc and clang on PATH; "
        "install one (e.g. apt-get install gcc) or set CC"
    )


@functools.lru_cache(maxsize=8)
def compiler_identity(argv: tuple[str, ...]) -> bytes:
    """What ``argv --version`` prints (stdout and stderr): the compiler's identity in a
    build hash. Cached per process."""
    try:
        out = subprocess.run(
            [*argv, "--version"],
            capture_output=True,
            check=False,
            timeout=min(30.0, compile_timeout_s()),
            stdin=subprocess.DEVNULL,
        )
    except (OSError, subprocess.TimeoutExpired) as exc:
        raise PlantBuildError(f"cannot run the C compiler {shlex.join(argv)}: {exc}") from exc
    if out.returncode != 0:
        raise PlantBuildError(
            f"the C compiler {shlex.join(argv)} is not usable: `{shlex.join(argv)} --version` "
            f"exited with {out.returncode}"
        )
    return out.stdout + out.stderr


def _fmi_header_dir() -> pathlib.Path:
    import fmpy

    return pathlib.Path(fmpy.__file__).resolve().parent / "c-code"


def _platform_dir(fmi_version: int) -> str:
    import fmpy

    return fmpy.platform if fmi_version == 2 else fmpy.platform_tuple


def _library_name() -> str:
    import fmpy

    return MODEL_IDENTIFIER + fmpy.sharedLibraryExtension


def _check_version(fmi_version: int) -> None:
    if fmi_version not in (2, 3):
        raise ValueError(f"fmi_version must be 2 or 3, not {fmi_version!r}")


def _source_files() -> list[pathlib.Path]:
    files = [
        p
        for folder in (MODEL_DIR, SRC_DIR)
        for p in folder.iterdir()
        if p.suffix in {".c", ".h", ".xml"} and p.is_file()
    ]
    return sorted(files, key=lambda p: p.relative_to(PLANT_DIR).as_posix())


@functools.cache
def _generated(fmi_version: int) -> dict[str, bytes]:
    """The files generated from the tables: the C constants header and the description.

    They depend on the Python tables alone, so they are made once per process (every run
    hashes them to find its FMU in the cache).
    """
    from plant import constants, xmlgen

    return {
        CONSTANTS_HEADER: constants.c_header().encode(),
        "modelDescription.xml": xmlgen.GENERATED[pathlib.Path(_XML[fmi_version]).name]().encode(),
    }


def source_hash(fmi_version: int, compiler: list[str] | None = None) -> str:
    """Return the SHA-256 (hex) that keys the cache for this FMI version.

    It covers every ``.c``, ``.h`` and ``.xml`` file under ``plant/uav`` and ``plant/src``,
    the generated constants header and model description, the FMI headers from fmpy, the
    compiler command and its ``--version`` output, the flags and the target platform.
    """
    _check_version(fmi_version)
    compiler = compiler or find_compiler()
    return _hash(fmi_version, compiler)


def recipe_hash(fmi_version: int) -> str:
    """:func:`source_hash` without the compiler: what a cached FMU was built from,
    recorded beside it, so that a warm cache is found without a compiler."""
    _check_version(fmi_version)
    return _hash(fmi_version, None)


def _hash(fmi_version: int, compiler: list[str] | None) -> str:
    digest = hashlib.sha256()

    def add(label: str, data: bytes) -> None:
        digest.update(label.encode() + b"\0" + len(data).to_bytes(8, "little") + data)

    add("recipe", _RECIPE_VERSION)
    add("fmi", str(fmi_version).encode())
    add("platform", _platform_dir(fmi_version).encode())
    if compiler is not None:
        add("compiler", shlex.join(compiler).encode())
        add("compiler-version", compiler_identity(tuple(compiler)))
    add("flags", " ".join(CFLAGS + LDLIBS).encode())
    for path in _source_files():
        add(path.relative_to(PLANT_DIR).as_posix(), path.read_bytes())
    for name, data in _generated(fmi_version).items():
        add("generated/" + name, data)
    headers = _fmi_header_dir()
    for name in _HEADERS[fmi_version]:
        add("fmpy/c-code/" + name, (headers / name).read_bytes())
    return digest.hexdigest()


def instantiation_token(digest: str) -> str:
    """Return the GUID-style token derived from a source hash: ``{8-4-4-4-12}``."""
    return "{" + str(uuid.UUID(hex=digest[:32])) + "}"


def _compile(fmi_version: int, compiler: list[str], token: str, out: pathlib.Path) -> None:
    sources = [str(PLANT_DIR / s) for s in (_GLUE[fmi_version], *_COMMON_SOURCES)]
    generated = out.parent / "generated"
    generated.mkdir(exist_ok=True)
    (generated / CONSTANTS_HEADER).write_bytes(_generated(fmi_version)[CONSTANTS_HEADER])
    cmd = [
        *compiler,
        *CFLAGS,
        f"-I{generated}",
        f"-I{MODEL_DIR}",
        f"-I{SRC_DIR}",
        f"-I{_fmi_header_dir()}",
        f'-DINSTANTIATION_TOKEN="{token}"',
        *sources,
        "-o",
        str(out),
        *LDLIBS,
    ]
    try:
        result = subprocess.run(
            cmd,
            capture_output=True,
            text=True,
            check=False,
            timeout=compile_timeout_s(),
            stdin=subprocess.DEVNULL,
        )
    except OSError as exc:
        raise PlantBuildError(f"cannot run the C compiler {shlex.join(compiler)}: {exc}") from exc
    except subprocess.TimeoutExpired:
        raise PlantBuildError(
            f"compiling the UAVPlant FMI {fmi_version} FMU took longer than "
            f"{compile_timeout_s():g} s (COSIM_COMPILE_TIMEOUT_S); it was stopped.\n"
            f"command: {shlex.join(cmd)}"
        ) from None
    if result.returncode != 0 or not out.is_file():
        output = (result.stdout + result.stderr).strip() or "(no output)"
        raise PlantBuildError(
            f"compiling the UAVPlant FMI {fmi_version} FMU failed (exit {result.returncode}).\n"
            f"command: {shlex.join(cmd)}\n{output}"
        )


def _zip_fmu(fmi_version: int, library: pathlib.Path, token: str, out: pathlib.Path) -> None:
    xml = _generated(fmi_version)["modelDescription.xml"].decode("utf-8")
    if TOKEN_PLACEHOLDER not in xml:
        raise PlantBuildError(f"{_XML[fmi_version]} lacks the {TOKEN_PLACEHOLDER} placeholder")
    xml = xml.replace(TOKEN_PLACEHOLDER, token)
    members = [
        ("modelDescription.xml", xml.encode("utf-8")),
        (f"binaries/{_platform_dir(fmi_version)}/{_library_name()}", library.read_bytes()),
    ]
    with zipfile.ZipFile(out, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name, data in members:
            info = zipfile.ZipInfo(name, date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            info.external_attr = 0o644 << 16
            zf.writestr(info, data)


#: A build folder older than this was left by a killed build (a build takes seconds).
STALE_BUILD_S = 3600.0


def _remove_stale_builds(cache: pathlib.Path) -> None:
    """Remove ``.build-*`` folders a killed build (SIGKILL) left in the cache."""
    import time

    now = time.time()
    for entry in cache.glob(".build-*"):
        try:
            if now - entry.stat().st_mtime > STALE_BUILD_S:
                shutil.rmtree(entry, ignore_errors=True)
        except OSError:
            pass


def _atomic_copy(src: pathlib.Path, dst: pathlib.Path) -> None:
    fd, tmp = tempfile.mkstemp(dir=dst.parent, prefix=f".{dst.name}.", suffix=".tmp")
    os.close(fd)
    try:
        shutil.copyfile(src, tmp)
        os.replace(tmp, dst)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def build_fmu(
    fmi_version: int = 2, out_dir: pathlib.Path | None = None, *, force: bool = False
) -> pathlib.Path:
    """Build the UAVPlant co-simulation FMU, or take it from the cache.

    Parameters
    ----------
    fmi_version : int
        2 for FMI 2.0, 3 for FMI 3.0 co-simulation.
    out_dir : pathlib.Path, optional
        Also write the FMU to ``out_dir/UAVPlant-fmi{2,3}.fmu`` (the folder is created)
        and return that path. Without it the path inside the cache is returned.
    force : bool
        Compile even if the cache holds an FMU for the same hash.

    Returns
    -------
    pathlib.Path
        The ``.fmu`` file.

    Raises
    ------
    PlantBuildError
        No C compiler was found, or compilation failed (the message holds the compiler
        command and its output).
    """
    _check_version(fmi_version)
    cache = cache_dir()
    recipe = recipe_hash(fmi_version)
    try:
        compiler = find_compiler()
        digest = source_hash(fmi_version, compiler)
    except PlantBuildError as exc:
        # no usable compiler: an FMU built from these sources (by any compiler) will do
        warm = (
            None
            if force
            else find_recorded(cache, f"{MODEL_IDENTIFIER}-fmi{fmi_version}-*.fmu", recipe)
        )
        if warm is None:
            raise PlantBuildError(
                f"{exc}; the UAVPlant FMI {fmi_version} FMU is not in the cache {cache} "
                "either, so it cannot be built (install a C compiler, or set CC)"
            ) from None
        cached = warm
    else:
        cached = cache / f"{MODEL_IDENTIFIER}-fmi{fmi_version}-{digest[:16]}.fmu"
        bad = verify(cached) if cached.exists() and not force else None
        if bad is not None:
            notice(f"the cached plant FMU {cached} is not used ({bad}): it is rebuilt")
        if force or bad is not None or not cached.is_file():
            try:
                _build_into(cache, cached, fmi_version, compiler, digest, recipe)
            except OSError as exc:  # a read-only cache: build into a private folder
                why = f"cannot be written ({exc.strerror or exc})"
                cache = fallback_folder(cache, "the FMU cache", why)
                cached = cache / cached.name
                if verify(cached) is not None:
                    _build_into(cache, cached, fmi_version, compiler, digest, recipe)

    if out_dir is None:
        return cached
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    target = out_dir / f"{MODEL_IDENTIFIER}-fmi{fmi_version}.fmu"
    _atomic_copy(cached, target)
    return target


def _build_into(
    cache: pathlib.Path,
    cached: pathlib.Path,
    fmi_version: int,
    compiler: list[str],
    digest: str,
    recipe: str,
) -> None:
    """Compile and zip the FMU, record it (plant.cache) and move it into place."""
    token = instantiation_token(digest)
    _remove_stale_builds(cache)
    # removed on any exception, KeyboardInterrupt and SIGTERM (as cosim raises it) too
    with tempfile.TemporaryDirectory(dir=cache, prefix=".build-") as tmp:
        library = pathlib.Path(tmp) / _library_name()
        _compile(fmi_version, compiler, token, library)
        staged = pathlib.Path(tmp) / "staged.fmu"
        _zip_fmu(fmi_version, library, token, staged)
        record_as(staged, cached, recipe)  # its size and hash, before it is in place
        os.replace(staged, cached)  # same file system: atomic
