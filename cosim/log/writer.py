"""The MCAP log of a run, written with foxglove-sdk, read back with ``mcap``.

One file a run; message log time is simulated time in nanoseconds. The topics, their
schemas and their messages are :class:`cosim.log.topics.RunTopics`' (the live view logs
the same ones to its WebSocket server): per-step fixed-layout CDR messages with ros2msg
schemas, ``/guidance`` JSON with a JSON Schema, ``/scene`` and ``/tf`` Foxglove's own
SceneUpdate and FrameTransforms.

It is a batch observer: the master hands it its `Trace` of recent steps
(`cosim.observers.TRACE_ROWS` at a time), whose rows are computed and written together
(the conflict data and miss distances vectorised); the writer is flushed every
``flush_every`` steps so a killed run leaves every finished chunk readable.

Chunks are compressed with lz4 by default (``log.compression``: lz4, zstd or none;
:func:`write_options`). Compression is the largest single cost of the log after the
per-message calls (some 700 bytes a step). Measured on pairwise (whole logged runs,
medians of 5, taking turns): lz4 17.4 us a step for a 4.9 MB file, zstd (level 1 in the
writing thread, which compresses as the messages come; worker threads did not help)
18.2 us for 3.9 MB, none 15.9 us for 10.4 MB. lz4 is the default as the cheapest that
still compresses; zstd when disk matters more (many logged sweep cases), none for the
last microseconds. A damaged lz4 chunk fails in the decompressor rather than at its CRC
check; the reader treats both alike (a corrupt chunk). The messages are the same bytes
whatever the compression.

Attachments: ``scenario.yaml``, ``gains.yaml``, ``provenance.json``, and at the end
``summary.json``; metadata records ``provenance`` and ``run`` (status, error, summary).
Attachments are stamped with simulated time (``log_time`` and ``create_time``, ns): the
start time for the first three, the last step's time for the summary. MCAP metadata
records carry no time, so each has a ``log_time_ns`` field (simulated, the same rule);
wall-clock times are fields: ``started_utc`` in the provenance, ``finished_utc`` in the
run record.
"""

from __future__ import annotations

import datetime as _dt
import functools
import json
import pathlib
import platform
from importlib import metadata as _md

import yaml

from cosim.errors import InputError, RunError
from cosim.log.guard import open_guarded
from cosim.log.topics import RunTopics
from cosim.observers import RunContext, Trace
from cosim.paths import inside, safe_name
from cosim.scenario import TRACK_ATTACHMENT

__all__ = ["McapObserver", "new_log_path", "versions", "write_options"]


def versions() -> dict[str, str]:
    """Versions of the packages a run depends on (a copy: see `_versions`)."""
    return dict(_versions())


@functools.cache
def _versions() -> dict[str, str]:
    """Looked up once a process: reading seven packages' metadata takes some 3 ms, as
    much as writing a thousand steps of the log, and a process does not see its installed
    packages change."""
    out = {"python": platform.python_version()}
    for pkg in ("uav-cosim", "fmpy", "numpy", "scipy", "control", "foxglove-sdk", "mcap"):
        try:
            out[pkg] = _md.version(pkg)
        except _md.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def new_log_path(log_dir: str | pathlib.Path, scenario: str) -> pathlib.Path:
    """A fresh file name ``<scenario>-<UTC time>.mcap`` that does not exist yet, inside
    ``log_dir`` whatever the scenario's name holds (:func:`cosim.paths.safe_name`).

    Nothing is created here: the observer creates the folder and the file when the run
    starts, so a run refused before its first step leaves nothing behind.
    """
    log_dir = pathlib.Path(log_dir)
    stamp = _dt.datetime.now(_dt.UTC).strftime("%Y%m%dT%H%M%SZ")
    base = f"{safe_name(scenario)}-{stamp}"  # the scenario's name is input: one component
    path = inside(log_dir, base, "the log folder", ".mcap")
    i = 1
    while path.exists():
        i += 1
        path = inside(log_dir, f"{base}-{i}", "the log folder", ".mcap")
    return path


def _next_free(path: pathlib.Path) -> pathlib.Path:
    """``path`` with its counter (``name-<stamp>-<i>.mcap``) raised until free."""
    stem = path.stem
    head, sep, tail = stem.rpartition("-")
    base, i = (head, int(tail)) if sep and tail.isdigit() and len(tail) < 6 else (stem, 1)
    while True:
        i += 1
        candidate = path.with_name(f"{base}-{i}{path.suffix}")
        if not candidate.exists():
            return candidate


def write_options(compression: str = "lz4"):
    """The MCAP writer's options for ``log.compression`` (lz4, zstd or none; the module
    docstring), else the SDK's defaults (1 MiB chunks, CRCs, message and chunk indexes,
    statistics, summary offsets)."""
    from foxglove.mcap import MCAPCompression, MCAPWriteOptions

    if compression == "zstd":  # level 1 in the writing thread
        return MCAPWriteOptions(
            compression=MCAPCompression.Zstd, compression_level=1, compression_threads=0
        )
    if compression == "none":
        return MCAPWriteOptions(compression=None)
    return MCAPWriteOptions(compression=MCAPCompression.Lz4)


class McapObserver:
    """Writes the run to an MCAP file; see the module docstring for the topics."""

    def __init__(self, path: str | pathlib.Path, *, summary=None, flush_every: int = 1000) -> None:
        self.path = pathlib.Path(path)
        self.summary = summary
        self.flush_every = flush_every
        self.writer = None

    def simulation_initialized(self, ctx: RunContext) -> None:
        import foxglove

        scn = ctx.scenario
        self.ctx = ctx
        self.context = foxglove.Context()
        # Exclusive create: never overwrite an existing log. A run that started in the
        # same second into the same folder may have taken the name: the next free one
        # (``-2``, ``-3``, ...) is taken instead, and the summary told.
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            for attempt in range(1, 1001):
                try:
                    self._file = open_guarded(self.path)  # a full disk: one RunError (guard.py)
                    break
                except FileExistsError:
                    if attempt == 1000:
                        raise
                    self.path = _next_free(self.path)
        except OSError as exc:
            raise InputError(f"{self.path}: cannot create the log file ({exc})") from None
        if self.summary is not None:
            self.summary.log_path = str(self.path)
        self.writer = foxglove.open_mcap(
            self._file,
            context=self.context,
            writer_options=write_options(ctx.scenario.log_compression),
        )
        self.topics = RunTopics(ctx, self.context, bands_at_end=True)
        self.steps_since_flush = 0

        t0 = _ns(scn.start_s)
        prov = {
            "scenario": scn.name,
            "scenario_file": str(scn.path) if scn.path else "",
            "seed": str(scn.seed),
            "started_utc": _dt.datetime.now(_dt.UTC).isoformat(),
            "log_time_ns": str(t0),
            "margin": repr(ctx.margin),
            "verify": ctx.verify,
            "step_loop": ctx.step_loop,
            "exact_kernel": ctx.exact_kernel,
            **({"notes": " | ".join(ctx.notes)} if ctx.notes else {}),
            **{
                (k if k.startswith("controller.") else f"plant.{k}"): v
                for k, v in ctx.provenance.items()
            },
            **({"controller.guidance": ctx.guidance_note} if ctx.guidance_note else {}),
            **{f"version.{k}": v for k, v in versions().items()},
        }
        self.writer.write_metadata("provenance", prov)
        self._attach(t0, "scenario.yaml", "application/yaml", scn.source.encode())
        for key, data in scn.track_files.items():  # targets[].track, as read
            self._attach(t0, TRACK_ATTACHMENT + key, "text/csv", data)
        gains = getattr(ctx.gains, "to_dict", None)
        if gains is not None:
            data = yaml.safe_dump(gains(), sort_keys=False).encode()
            self._attach(t0, "gains.yaml", "application/yaml", data)
        self._attach(t0, "provenance.json", "application/json", json.dumps(prov, indent=2).encode())

    def _attach(self, ns: int, name: str, media_type: str, data: bytes) -> None:
        self.writer.attach(log_time=ns, create_time=ns, name=name, media_type=media_type, data=data)

    def steps_complete(self, trace: Trace) -> None:
        self.topics.log(trace)
        self.steps_since_flush += trace.n
        if self.steps_since_flush >= self.flush_every:
            self.steps_since_flush = 0
            self.writer.flush()
        if self._file.raw.failed and not trace.final:  # the final batch: run.py says it
            raise RunError(self._file.raw.message())

    @property
    def write_error(self) -> str | None:
        """Why the log could not be written (a full disk), or None."""
        f = getattr(self, "_file", None)
        return f.raw.message() if f is not None and f.raw.failed else None

    def simulation_finished(self, status: str, error: str | None) -> None:
        if self.writer is None:
            return
        try:
            self.topics.finish()  # the /daa topics, evaluated once (cosim.daa)
            end = _ns(self.topics.last_t)
            run = {
                "status": status,
                "error": error or "",
                "log_time_ns": str(end),
                "finished_utc": _dt.datetime.now(_dt.UTC).isoformat(),
            }
            result = getattr(self.summary, "result", None)
            if result is not None:
                text = result.to_json()
                run["summary"] = text
                self._attach(end, "summary.json", "application/json", text.encode())
            self.writer.write_metadata("run", run)
        finally:
            self.writer.close()
            self._file.close()
            self.writer = None


def _ns(t: float) -> int:
    return round(t * 1e9)
