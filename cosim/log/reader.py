"""Read a run's MCAP log back into numpy arrays: the input of ``cosim analyze``.

The file is read front to back with :class:`mcap.stream_reader.StreamReader`, not through
its summary section, so a log whose writer was killed (no summary, no footer, maybe a
chunk cut in half) is read up to its last complete record and marked ``truncated``.
Per-step topics (``/ownship/state``, ``/control``, ``/timing``, ``/targets/<name>``) are
aligned on their common prefix of steps: a run killed while a batch was being written
may have a few more own-state rows than target rows, and those rows are dropped. The
Foxglove ``/scene`` topic is skipped (it is for viewing, not analysis).

The per-step topics are fixed-layout CDR messages (:mod:`cosim.log.layouts`), decoded with
one ``numpy.frombuffer`` per topic; ``/guidance`` is JSON. Each per-step topic's ros2msg
schema in the file is checked against the layout, field by field; logs written before
the ROS 2 rename (``V_H``, ``A``, ``B``, ``C``) are read with their fields under
today's names (``v_h``, ``a_vv``, ``b_rv``, ``c_rr``: :data:`cosim.log.layouts.LEGACY_FIELDS`).
"""

from __future__ import annotations

import json
import pathlib
import struct
from dataclasses import dataclass, field

import numpy as np

from cosim.errors import InputError
from cosim.log.layouts import (
    CONTROL,
    CONTROL_TOPIC,
    DAA,
    DAA_PREFIX,
    ESTIMATE,
    ESTIMATE_PREFIX,
    GUIDANCE_TOPIC,
    LEGACY_FIELDS,
    OWN,
    OWN_TOPIC,
    REQUIRED_TOPICS,
    TARGET,
    TARGET_PREFIX,
    TIMING,
    TIMING_TOPIC,
    CdrLayout,
    schema_fields,
)

__all__ = ["RunLog", "read_log"]

_BOOL_TARGET_FIELDS = ("known", "upcoming", "conflict")
_NO_FOOTER = "it ends without an MCAP footer, as a killed run leaves it"


@dataclass(frozen=True)
class RunLog:
    """A run log as arrays; every per-step array has the length ``K`` of ``t``.

    Attributes
    ----------
    path : pathlib.Path
        The file read.
    t : ndarray (K,)
        Simulated time of each logged step [s].
    own : dict of str to ndarray (K,)
        Own state columns ``x, y, z`` [m], ``vx, vy, vz`` [m/s], ``psi, theta, phi`` [rad],
        ``v_h`` [m/s] (``V_H`` in logs written before the ROS 2 rename).
    control : dict of str to ndarray (K,)
        ``phi_com, phi, theta_com, theta`` [rad]: commanded against achieved.
    targets : dict of str to dict of str to ndarray (K,)
        Per target name: true ``x, y, z, vx, vy, vz``, ``known``, conflict data
        ``a_vv, b_rv, c_rr, upcoming, conflict, t_entry_s, t_exit_s`` (nan where none;
        ``A, B, C`` in logs written before the ROS 2 rename) and the signed
        ``miss_distance_m`` logged by the run.
    timing : dict of str to ndarray (K,)
        Wall-clock time of each phase of each step, ``<phase>_us`` and ``total_us`` [us].
    guidance : tuple of dict
        The guidance messages in order; each has its log time added as ``t`` [s].
    metadata : dict of str to dict of str to str
        MCAP metadata records by name (``provenance``, ``run``).
    attachments : dict of str to bytes
        Attachments by name (``scenario.yaml``, ``provenance.json``, ``summary.json`` ...).
    truncated : bool
        The file ends before its footer (the writer was killed); what is here is every
        record that was complete.
    status : str
        The run's status from its ``run`` metadata (``complete``, ``interrupted``,
        ``failed``), or ``truncated`` when the run never wrote it.
    error : str
        The run's error message from its metadata, or ``""``.
    note : str
        Why the file counts as truncated (empty when it is not).
    corrupt : tuple of str
        The chunks that could not be decoded (a failed CRC, damaged compressed data),
        one description each; the chunks after them were read all the same (through
        the MCAP index when the damage broke the record stream).
    daa : dict of str to dict of str to ndarray (K,)
        Per target name, the ``/daa/<name>`` columns (cosim.daa, at 1 Hz): ``t`` [s],
        ``alert_level``, ``time_to_loss_s``, ``h_sep_m``, ``v_sep_m``, ``hmd_m``,
        ``vmd_m``, ``tcpa_s``, ``well_clear_lost``, ``nmac``; empty for logs written
        before them (or a run killed before its end).
    lost_steps : int
        Steps missing because of those chunks (counted against the file's statistics
        when it has them, else against the step grid between the first and last step).
    """

    path: pathlib.Path
    t: np.ndarray
    own: dict[str, np.ndarray]
    control: dict[str, np.ndarray]
    targets: dict[str, dict[str, np.ndarray]]
    timing: dict[str, np.ndarray]
    guidance: tuple[dict, ...]
    metadata: dict[str, dict[str, str]]
    attachments: dict[str, bytes]
    truncated: bool
    status: str
    error: str = ""
    note: str = ""
    corrupt: tuple[str, ...] = ()
    lost_steps: int = 0
    daa: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    #: per target name, the /estimates/<name> columns at each guidance update (``t``,
    #: ``x`` ... ``vz``, ``turn_rate``, ``cov_x_x`` ... ``cov_vz_vz``, ``a_m``, ``b_m``,
    #: ``c_m``, ``known``); empty for a link without report errors or an estimator
    estimates: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def steps(self) -> int:
        """Number of logged steps ``K``."""
        return len(self.t)

    @property
    def target_names(self) -> tuple[str, ...]:
        return tuple(self.targets)

    @property
    def own_pos(self) -> np.ndarray:
        """Own position (K, 3) [m]."""
        return np.column_stack([self.own["x"], self.own["y"], self.own["z"]])

    @property
    def target_pos(self) -> np.ndarray:
        """True target positions (K, N, 3) [m], targets in ``target_names`` order."""
        if not self.targets:
            return np.zeros((len(self.t), 0, 3))
        return np.stack(
            [np.column_stack([tg["x"], tg["y"], tg["z"]]) for tg in self.targets.values()],
            axis=1,
        )

    def attachment_text(self, name: str) -> str | None:
        """An attachment decoded as UTF-8, or None if the log has none of that name."""
        data = self.attachments.get(name)
        return None if data is None else data.decode("utf-8", errors="replace")


# Exceptions the mcap reader raises when the stream stops inside a record: EndOfFile
# when a read returns nothing, struct.error when a fixed-size field is cut short,
# UnicodeDecodeError when a string is, and zstd's error for a chunk whose data is cut short.
def _truncation_errors() -> tuple[type[BaseException], ...]:
    from mcap.exceptions import EndOfFile, McapError

    errors: list[type[BaseException]] = [
        EndOfFile,
        McapError,
        struct.error,
        UnicodeDecodeError,
    ]
    try:
        import zstandard

        errors.append(zstandard.ZstdError)
    except ImportError:  # pragma: no cover - zstandard is a dependency of the writer side
        pass
    return tuple(errors)


def read_log(path: str | pathlib.Path) -> RunLog:
    """Read a cosim MCAP log, complete or truncated, into arrays.

    Parameters
    ----------
    path : str or pathlib.Path
        The ``.mcap`` file a run wrote.

    Raises
    ------
    cosim.errors.InputError
        If the file is missing or unreadable, is not an MCAP file, or has none of the
        cosim topics (or no complete step of them).
    """
    from mcap.exceptions import InvalidMagic, RecordLengthLimitExceeded
    from mcap.records import Attachment, Channel, Chunk, Footer, Message, Metadata, Schema

    path = pathlib.Path(path)
    try:
        fh = open(path, "rb")  # closed in the finally below
    except FileNotFoundError:
        raise InputError(f"{path}: log file not found") from None
    except IsADirectoryError:
        raise InputError(f"{path}: is a directory, not an MCAP log file") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read log file ({exc.strerror or exc})") from None

    topics: dict[int, str] = {}
    schemas: dict[int, int] = {}  # channel id -> schema id
    defs: dict[int, bytes] = {}  # schema id -> data
    bodies: dict[int, list[bytes]] = {}
    times: dict[int, list[int]] = {}
    metadata: dict[str, dict[str, str]] = {}
    attachments: dict[str, bytes] = {}
    footer = False
    note = ""
    corrupt: list[str] = []

    def take(rec) -> None:
        if isinstance(rec, Message):
            bodies.setdefault(rec.channel_id, []).append(rec.data)
            times.setdefault(rec.channel_id, []).append(rec.log_time)
        elif isinstance(rec, Channel):
            topics[rec.id] = rec.topic
            schemas[rec.id] = rec.schema_id
        elif isinstance(rec, Schema):
            defs[rec.id] = rec.data

    try:
        size = path.stat().st_size
        reader = _stream_reader(fh)
        records = reader.records
        try:
            for rec in records:
                if isinstance(rec, Chunk):  # a damaged one is skipped, the rest read on
                    _take_chunk(rec, path, topics, bodies, times, corrupt, schemas, defs)
                elif isinstance(rec, Message | Channel | Schema):
                    take(rec)
                elif isinstance(rec, Metadata):
                    metadata[rec.name] = dict(rec.metadata)
                elif isinstance(rec, Attachment):
                    attachments[rec.name] = rec.data
                elif isinstance(rec, Footer):
                    footer = True
        except InvalidMagic:
            if fh.tell() <= 8:
                raise InputError(
                    f"{path}: not an MCAP file (it does not start with the MCAP magic bytes)"
                ) from None
            note = "the closing magic bytes after the footer are missing or wrong"
        except _CorruptChunk as exc:
            note = f"the log is corrupt after its last good chunk ({exc})"
        except RecordLengthLimitExceeded as exc:
            if f"length {2**64 - 1} " in str(exc):  # the writer's placeholder, never patched
                note = (
                    "it ends inside a chunk the writer had not finished, as a killed run leaves it"
                )
            else:
                note = f"a record header is corrupt ({exc})"
        except _truncation_errors():  # EndOfFile at a record boundary, others inside one
            if size < 8:
                raise InputError(
                    f"{path}: not an MCAP file ({size} bytes, shorter than the MCAP magic)"
                ) from None
            note = _NO_FOOTER
    except OSError as exc:
        raise InputError(f"{path}: cannot read log file ({exc.strerror or exc})") from None
    finally:
        fh.close()
    if not footer and not note:  # pragma: no cover - the reader stops at a footer or an error
        note = _NO_FOOTER
    expected = None
    if note or corrupt:  # a file damaged in the middle may still have its index at the end
        indexed = _read_by_index(path)
        if indexed is not None:
            topics, bodies, times, metadata, attachments, corrupt, expected = indexed
            if note:  # the index got past where the record stream broke off
                corrupt.insert(
                    0, "a damaged record breaks its record stream off; read on by its index"
                )
            note = ""
    truncated = bool(note)

    by_topic = {topic: cid for cid, topic in topics.items()}
    missing = [tp for tp in REQUIRED_TOPICS if tp not in by_topic]
    if missing and truncated and not by_topic:
        raise InputError(
            f"{path}: truncated MCAP file ({note}) that ends before its first complete "
            "chunk: no step of the run is in it"
        )
    if missing:
        have = ", ".join(sorted(by_topic)) or "no channels at all"
        raise InputError(
            f"{path}: an MCAP file without the cosim topics {', '.join(missing)} "
            f"(it has: {have}); is it a log written by `cosim run`?"
        )

    def rows(topic: str) -> list[dict]:
        cid = by_topic[topic]
        data = bodies.get(cid, [])
        if not data:
            return []
        try:
            out = json.loads(b"[" + b",".join(data) + b"]")
        except ValueError as exc:
            raise InputError(
                f"{path}: topic {topic} holds a message that is not JSON ({exc})"
            ) from None
        return out

    def step_times(topic: str) -> np.ndarray:
        return np.asarray(times.get(by_topic[topic], []), dtype=np.int64)

    per_step = [OWN_TOPIC, CONTROL_TOPIC, TIMING_TOPIC]
    target_topics = sorted(
        (tp for tp in by_topic if tp.startswith(TARGET_PREFIX)),
        key=lambda tp: by_topic[tp],  # channel order = scenario order
    )
    per_step += target_topics
    daa_topics = sorted(
        (tp for tp in by_topic if tp.startswith(DAA_PREFIX)), key=lambda tp: by_topic[tp]
    )
    lost = 0
    if corrupt:  # steps are missing in the middle: keep those every per-step topic has
        lost = _align_by_time(by_topic, bodies, times, per_step, expected)
    n = min(len(bodies.get(by_topic[tp], [])) for tp in per_step)
    if n == 0:
        raise InputError(
            f"{path}: the log has the cosim topics but no complete step"
            + (f" ({note})" if truncated else "")
        )
    ref = step_times(OWN_TOPIC)[:n]
    for tp in per_step[1:]:
        if not np.array_equal(step_times(tp)[:n], ref):
            raise InputError(
                f"{path}: topic {tp} is not logged at the same times as {OWN_TOPIC}; "
                "the per-step topics of a cosim log share their step times"
            )

    def decode(layout: CdrLayout, topic: str) -> dict[str, np.ndarray]:
        cid = by_topic[topic]
        _check_fields(layout, defs.get(schemas.get(cid, 0)), path, topic)
        return _decode(layout, bodies[cid][:n], path, topic)

    own_all = decode(OWN, OWN_TOPIC)
    t = own_all.pop("t")
    control = decode(CONTROL, CONTROL_TOPIC)
    timing = decode(TIMING, TIMING_TOPIC)
    targets = {}
    for tp in target_topics:
        targets[tp[len(TARGET_PREFIX) :]] = decode(TARGET, tp)
    daa = {}
    for tp in daa_topics:  # at their own times (cosim.daa: 1 Hz)
        cid = by_topic[tp]
        _check_fields(DAA, defs.get(schemas.get(cid, 0)), path, tp)
        cols = _decode(DAA, bodies[cid], path, tp)
        cols["t"] = step_times(tp) / 1e9
        daa[tp[len(DAA_PREFIX) :]] = cols

    estimates = {}
    for tp in sorted(
        (tp for tp in by_topic if tp.startswith(ESTIMATE_PREFIX)), key=lambda tp: by_topic[tp]
    ):
        cid = by_topic[tp]
        _check_fields(ESTIMATE, defs.get(schemas.get(cid, 0)), path, tp)
        estimates[tp[len(ESTIMATE_PREFIX) :]] = _decode(ESTIMATE, bodies.get(cid, []), path, tp)

    guidance: list[dict] = []
    if GUIDANCE_TOPIC in by_topic:
        gt = step_times(GUIDANCE_TOPIC)
        for msg, ns in zip(rows(GUIDANCE_TOPIC), gt.tolist(), strict=True):
            msg["t"] = ns / 1e9
            guidance.append(msg)

    run = metadata.get("run", {})
    status = run.get("status") or ("truncated" if truncated else "unknown")
    return RunLog(
        path=path,
        t=_frozen(t),
        own=own_all,
        control=control,
        targets=targets,
        timing=timing,
        guidance=tuple(guidance),
        metadata=metadata,
        attachments=attachments,
        truncated=truncated,
        status=status,
        error=run.get("error", ""),
        note=note,
        corrupt=tuple(corrupt),
        lost_steps=lost,
        daa=daa,
        estimates=estimates,
    )


class _CorruptChunk(Exception):
    pass


_RECORD_HEAD = struct.Struct("<BQ")
_MESSAGE_HEAD = struct.Struct("<HIQ")  # channel id, sequence, log time (publish time follows)


def _chunk_messages(
    chunk,
    path: pathlib.Path,
    topics: dict[int, str],
    bodies: dict[int, list[bytes]],
    times: dict[int, list[int]],
    schemas: dict[int, int],
    defs: dict[int, bytes],
) -> None:
    """Collect the schemas, channels and messages of one complete chunk.

    The chunk's records are parsed here with ``struct`` rather than through the mcap
    reader's per-field stream (five times faster on a 100,000-message log).
    """
    import zlib
    from io import BytesIO

    from mcap.data_stream import ReadDataStream
    from mcap.opcode import Opcode
    from mcap.records import Channel, Schema

    if chunk.compression == "zstd":
        import zstandard

        try:
            data = zstandard.decompress(chunk.data, chunk.uncompressed_size)
        except zstandard.ZstdError as exc:  # damaged data the frame's own checks catch
            raise _CorruptChunk(f"a chunk's zstd data is damaged ({exc})") from None
    elif chunk.compression == "lz4":
        try:
            import lz4.frame
        except ImportError:
            raise InputError(
                f"{path}: the log has lz4-compressed chunks and the lz4 package is not installed"
            ) from None
        try:
            data = lz4.frame.decompress(chunk.data)
        except RuntimeError as exc:  # lz4's error for damaged or cut-short frames
            raise _CorruptChunk(f"a chunk's lz4 data is damaged ({exc})") from None
    elif chunk.compression == "":
        data = chunk.data
    else:
        raise InputError(f"{path}: unsupported chunk compression '{chunk.compression}'")
    if chunk.uncompressed_crc and zlib.crc32(data) != chunk.uncompressed_crc:
        raise _CorruptChunk("a chunk fails its CRC check")
    head, msg_head = _RECORD_HEAD.unpack_from, _MESSAGE_HEAD.unpack_from
    message, channel, schema = Opcode.MESSAGE, Opcode.CHANNEL, Opcode.SCHEMA
    end = len(data)
    i = 0
    while i < end:
        if i + 9 > end:
            raise _CorruptChunk("a chunk ends inside a record header")
        opcode, length = head(data, i)
        i += 9
        if i + length > end:
            raise _CorruptChunk("a chunk ends inside a record")
        if opcode == message:
            cid, _, log_time = msg_head(data, i)
            body = bodies.get(cid)
            if body is None:
                body = bodies[cid] = []
                times[cid] = []
            body.append(data[i + 22 : i + length])
            times[cid].append(log_time)
        elif opcode == channel:
            rec = Channel.read(ReadDataStream(BytesIO(data[i : i + length])))
            topics[rec.id] = rec.topic
            schemas[rec.id] = rec.schema_id
        elif opcode == schema:
            rec = Schema.read(ReadDataStream(BytesIO(data[i : i + length])))
            defs[rec.id] = rec.data
        i += length


def _take_chunk(
    chunk, path, topics, bodies, times, corrupt: list[str], schemas=None, defs=None
) -> None:
    """Collect a chunk's messages (and its schemas, into ``schemas`` and ``defs``), or
    none of them: a chunk that cannot be decoded is noted in ``corrupt`` and whatever it
    had added is taken back."""
    sizes = {cid: len(b) for cid, b in bodies.items()}
    schemas = {} if schemas is None else schemas
    defs = {} if defs is None else defs
    try:
        _chunk_messages(chunk, path, topics, bodies, times, schemas, defs)
    except InputError:
        raise
    except (_CorruptChunk, *_truncation_errors(), ValueError, struct.error) as exc:
        for cid in list(bodies):
            keep = sizes.get(cid, 0)
            del bodies[cid][keep:], times[cid][keep:]
        t0, t1 = chunk.message_start_time / 1e9, chunk.message_end_time / 1e9
        why = str(exc) if isinstance(exc, _CorruptChunk) else f"{type(exc).__name__}: {exc}"
        corrupt.append(f"the chunk of t = {t0:g} to {t1:g} s is corrupt ({why})")


def _read_by_index(path: pathlib.Path):
    """Every chunk, attachment and metadata record read through the file's summary
    section (its index), each on its own: how a file damaged in the middle is read past
    the damage. None when the file has no readable summary (a killed run's log)."""
    from io import BytesIO

    from mcap.data_stream import ReadDataStream
    from mcap.reader import SeekingReader
    from mcap.records import Attachment, Chunk, Metadata

    def record(fh, offset: int, length: int, cls):
        fh.seek(offset)
        data = fh.read(length)
        if len(data) != length or length < 9:
            raise _CorruptChunk("the record is cut short")
        return cls.read(ReadDataStream(BytesIO(data[9:])))  # past opcode and length

    try:
        with open(path, "rb") as fh:
            try:
                summary = SeekingReader(fh, record_size_limit=2**31).get_summary()
            except Exception:  # no footer, a damaged summary: nothing to index from
                return None
            if summary is None or not summary.chunk_indexes:
                return None
            topics = {cid: ch.topic for cid, ch in summary.channels.items()}
            bodies: dict[int, list[bytes]] = {}
            times: dict[int, list[int]] = {}
            corrupt: list[str] = []
            for ci in sorted(summary.chunk_indexes, key=lambda c: c.chunk_start_offset):
                try:
                    chunk = record(fh, ci.chunk_start_offset, ci.chunk_length, Chunk)
                except Exception as exc:
                    t0, t1 = ci.message_start_time / 1e9, ci.message_end_time / 1e9
                    corrupt.append(f"the chunk of t = {t0:g} to {t1:g} s is unreadable ({exc})")
                    continue
                _take_chunk(chunk, path, topics, bodies, times, corrupt)
            attachments: dict[str, bytes] = {}
            for ai in summary.attachment_indexes:
                try:
                    att = record(fh, ai.offset, ai.length, Attachment)
                except Exception:
                    corrupt.append(f"the attachment {ai.name} is unreadable")
                    continue
                attachments[att.name] = att.data
            metadata: dict[str, dict[str, str]] = {}
            for mi in summary.metadata_indexes:
                try:
                    meta = record(fh, mi.offset, mi.length, Metadata)
                except Exception:
                    corrupt.append(f"the metadata record {mi.name} is unreadable")
                    continue
                metadata[meta.name] = dict(meta.metadata)
            stats = summary.statistics
            counts = dict(stats.channel_message_counts) if stats is not None else {}
    except OSError as exc:
        raise InputError(f"{path}: cannot read log file ({exc.strerror or exc})") from None
    own = [cid for cid, tp in topics.items() if tp == OWN_TOPIC]
    expected = counts.get(own[0]) if own else None
    return topics, bodies, times, metadata, attachments, corrupt, expected


def _align_by_time(by_topic, bodies, times, per_step, expected: int | None) -> int:
    """Keep, in every per-step topic, the steps all of them have (a lost chunk may cut
    the topics at different steps); return how many steps are lost."""
    kept = None
    for tp in per_step:
        t = np.asarray(times.get(by_topic[tp], []), dtype=np.int64)
        kept = t if kept is None else np.intersect1d(kept, t)
    kept = np.unique(kept) if kept is not None else np.zeros(0, np.int64)
    for tp in per_step:
        cid = by_topic[tp]
        t = np.asarray(times.get(cid, []), dtype=np.int64)
        _, first = np.unique(t, return_index=True)  # one message per step
        keep = first[np.isin(t[first], kept)]
        bodies[cid] = [bodies[cid][i] for i in keep.tolist()]
        times[cid] = t[keep].tolist()
    if expected is not None:
        return max(int(expected) - len(kept), 0)
    if len(kept) < 2:
        return 0
    h = int(np.median(np.diff(kept)))
    return max(round((int(kept[-1]) - int(kept[0])) / h) + 1 - len(kept), 0) if h else 0


def _stream_reader(fh):
    from mcap.stream_reader import StreamReader

    # Chunks come whole (emit_chunks) so that one cut short is dropped as a unit.
    return StreamReader(fh, emit_chunks=True, record_size_limit=2**31)


def _frozen(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


def _check_fields(layout: CdrLayout, schema: bytes | None, path: pathlib.Path, topic: str) -> None:
    """The topic's ros2msg schema names the layout's fields (under a legacy name or not)."""
    if schema is None:  # no schema record read (the layout's byte size is checked anyway)
        return
    fields = tuple(LEGACY_FIELDS.get(f, f) for f in schema_fields(schema))
    if fields != layout.fields:
        raise InputError(
            f"{path}: topic {topic}: its schema has the fields {', '.join(fields) or 'none'}; "
            f"this cosim reads {', '.join(layout.fields)}; is it a log of this cosim version?"
        )


def _decode(
    layout: CdrLayout, data: list[bytes], path: pathlib.Path, topic: str
) -> dict[str, np.ndarray]:
    """Columns of a per-step topic's CDR messages (read-only arrays)."""
    try:
        cols = layout.decode(data)
    except ValueError as exc:
        raise InputError(
            f"{path}: topic {topic}: {exc}; is it a log of this cosim version?"
        ) from None
    return {k: _frozen(v) for k, v in cols.items()}
