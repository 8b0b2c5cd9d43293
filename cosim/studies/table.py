"""The sweep table: one row per case, streamed to CSV (or Parquet when closed).

Table columns, in order (:func:`table_columns`):

``case``            index of the case in the grid (0-based, row-major over the axes)
``status``          ok | invalid | failed (interrupted: a run stopped inside a worker;
                    ``--resume`` runs it again)
label columns       the varied values, one column per axis, named as given
                    (encounter tables add their own, see cosim.studies.encounters)
``min_miss_m``      smallest miss distance over all targets, m (negative: intrusion)
``max_intrusion_m`` depth of the deepest intrusion over all targets, m (0 if none)
``intruded``        any target's true region was entered
``<target>.min_miss_m``, ``<target>.t_min_miss_s``, ``<target>.intrusion_m``
                    per target, named after the base scenario's targets
``path_deviation_m``, ``peak_bank_deg``
                    as in the run summary (cosim.summary)
``margin``          the semi-axis scale factor guidance used (``auto`` resolved)
``steps``, ``wall_time_s``
                    steps run and wall-clock time of the case on its worker, s
``log``             the case's MCAP file, when per-case logs were asked for
``error``           the loader's or the run's message for invalid and failed cases

The table is CSV (streamed row by row) or Parquet (``.parquet``: streamed to a CSV
beside it and converted when the sweep ends or is interrupted; needs pyarrow).

Beside the table, ``<table>.sweep.json`` holds the sweep's fingerprint
(:func:`sweep_fingerprint`: a SHA-256 of every case's scenario, overrides and labels,
and of the columns); a Parquet table carries it in its metadata too. ``--resume``
continues a table only when the fingerprint is the same: a changed scenario or changed
axes would append rows of another sweep to the old table.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import os
import pathlib
import tempfile
import time
from collections.abc import Iterable, Sequence
from typing import Any

from cosim.errors import InputError
from cosim.paths import safe_name
from cosim.studies.keys import Case

__all__ = [
    "FINGERPRINT_KEY",
    "PARQUET_FROM_CASES",
    "STATUSES",
    "TARGET_FIELDS",
    "TableWriter",
    "cell",
    "decode_cell",
    "default_suffix",
    "default_table_path",
    "error_row",
    "existing_table",
    "fingerprint_path",
    "read_fingerprint",
    "read_table",
    "read_table_rows",
    "result_row",
    "sweep_fingerprint",
    "table_columns",
    "table_exists",
]

STATUSES = ("ok", "invalid", "failed", "interrupted")
STATUS_OF = {"complete": "ok"}  # RunResult.status -> table status

OUTCOME_HEAD = ("min_miss_m", "max_intrusion_m", "intruded")
TARGET_FIELDS = ("min_miss_m", "t_min_miss_s", "intrusion_m")
OUTCOME_TAIL = ("path_deviation_m", "peak_bank_deg", "margin", "steps", "wall_time_s")


def table_columns(labels: Sequence[str], target_names: Sequence[str]) -> list[str]:
    """Column names of a table with these label columns and targets (module notes)."""
    cols = ["case", "status", *labels, *OUTCOME_HEAD]
    for name in target_names:
        cols.extend(f"{name}.{f}" for f in TARGET_FIELDS)
    cols.extend(OUTCOME_TAIL)
    cols.extend(("log", "error"))
    return cols


def cell(value: Any) -> Any:
    """A value as a table cell: lists and mappings as JSON text."""
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(value)
    return value


def result_row(case: Case, res, margin: float | None, wall: float) -> dict[str, Any]:
    """A table row from a case and its RunResult."""
    row: dict[str, Any] = {"case": case.index, "status": STATUS_OF.get(res.status, res.status)}
    row.update({k: cell(v) for k, v in case.labels.items()})
    if res.targets:
        row["min_miss_m"] = min(t.min_miss_distance_m for t in res.targets)
        row["max_intrusion_m"] = max(t.max_intrusion_m for t in res.targets)
        row["intruded"] = any(t.intruded for t in res.targets)
    for i, t in enumerate(res.targets):
        row[f"#{i}.min_miss_m"] = t.min_miss_distance_m
        row[f"#{i}.t_min_miss_s"] = t.time_of_min_miss_s
        row[f"#{i}.intrusion_m"] = t.max_intrusion_m
    row["path_deviation_m"] = res.path_deviation_m
    row["peak_bank_deg"] = res.peak_bank_deg
    row["margin"] = margin
    row["steps"] = res.steps
    row["wall_time_s"] = wall
    row["log"] = res.log
    row["error"] = res.error
    return row


def error_row(case: Case, status: str, message: str, wall: float) -> dict[str, Any]:
    row: dict[str, Any] = {"case": case.index, "status": status}
    row.update({k: cell(v) for k, v in case.labels.items()})
    row["wall_time_s"] = wall
    row["error"] = message
    return row


FINGERPRINT_KEY = b"uav-cosim.sweep.fingerprint"


def sweep_fingerprint(cases: Iterable[Case], columns: Sequence[str]) -> str:
    """SHA-256 (hex) of what a sweep runs: the columns and every case's index, scenario,
    overrides and labels (each distinct scenario mapping serialised once)."""
    digest = hashlib.sha256(json.dumps(list(columns)).encode())
    seen: dict[int, str] = {}
    for case in cases:
        key = id(case.scenario)
        if key not in seen:
            text = json.dumps(case.scenario, sort_keys=True, default=str)
            seen[key] = hashlib.sha256(text.encode()).hexdigest()
        item = [case.index, seen[key], case.overrides, case.labels]
        digest.update(json.dumps(item, sort_keys=True, default=str).encode())
    return digest.hexdigest()


def fingerprint_path(table: str | pathlib.Path) -> pathlib.Path:
    """``<table>.sweep.json``: where a table's fingerprint is kept."""
    table = pathlib.Path(table)
    return table.with_name(table.name + ".sweep.json")


def read_fingerprint(table: str | pathlib.Path) -> str | None:
    """The fingerprint stored for a table (beside it, or in a Parquet file's metadata)."""
    table = pathlib.Path(table)
    side = fingerprint_path(table)
    if side.is_file():
        try:
            data = json.loads(side.read_text(encoding="utf-8")[:100_000])
            return str(data["fingerprint"])
        except (OSError, ValueError, KeyError, TypeError):
            raise InputError(f"{side}: not a sweep fingerprint file (it is damaged)") from None
    if table.suffix == ".parquet" and table.is_file():
        _require_pyarrow()
        import pyarrow.parquet as pq

        try:
            meta = pq.read_schema(table).metadata or {}
        except Exception as exc:  # pyarrow raises its own kinds for damaged files
            raise InputError(f"{table}: cannot resume: not a Parquet table ({exc})") from None
        value = meta.get(FINGERPRINT_KEY)
        return value.decode() if value else None
    return None


def _write_fingerprint(table: pathlib.Path, fingerprint: str) -> None:
    side = fingerprint_path(table)
    tmp = side.with_name(side.name + ".tmp")
    doc = {"fingerprint": fingerprint, "table": table.name, "written_utc": _utc()}
    tmp.write_text(json.dumps(doc, indent=2) + "\n", encoding="utf-8")
    os.replace(tmp, side)


def _utc() -> str:
    return time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())


def existing_table(path: str | pathlib.Path) -> pathlib.Path | None:
    """The file a study's table ``path`` already has: the CSV, or for a Parquet table the
    Parquet file or its unfinished ``.partial.csv``; None when there is none."""
    path = pathlib.Path(path)
    if path.suffix == ".parquet":
        partial = path.with_name(path.name + ".partial.csv")
        if partial.exists():
            return partial
    return path if path.exists() else None


def table_exists(path: str | pathlib.Path) -> InputError:
    """The error for a table that exists where a study that does not resume would write."""
    return InputError(
        f"{path}: the table exists; pass --resume to continue it, or choose another --out"
    )


class TableWriter:
    """Appends rows to a CSV table as they arrive; converts to Parquet when closed.

    ``path`` ending in ``.parquet`` streams to ``<path>.partial.csv`` and writes the
    Parquet file (pyarrow) on :meth:`close`, interrupted or not; any other suffix is CSV.
    With ``resume`` an existing table is continued: its header must match and, when
    ``fingerprint`` is given, its stored fingerprint (:func:`sweep_fingerprint`) too.

    Rows are written whole or not at all: each call's rows are one ``write`` at the end
    of the file, and a write that fails (a full disk) is cut back to where it started
    before the error is raised (:class:`cosim.errors.RunError`, naming the table and
    how many rows it keeps). A table whose last line was cut anyway (a machine that
    lost power) is read back without that line. Files are replaced, never rewritten in
    place: a sort or a Parquet conversion that fails leaves the table as it was.
    """

    def __init__(
        self,
        path: str | pathlib.Path,
        columns: Sequence[str],
        *,
        resume: bool = False,
        fingerprint: str | None = None,
    ) -> None:
        self.path = pathlib.Path(path)
        self.columns = list(columns)
        self.fingerprint = fingerprint
        self.parquet = self.path.suffix == ".parquet"
        if self.parquet:
            _require_pyarrow()
            self.csv_path = self.path.with_name(self.path.name + ".partial.csv")
        else:
            self.csv_path = self.path
        self.done: set[int] = set()
        self.rows_written = 0  # rows in the file (kept ones of a resumed table included)
        self.note: str | None = None  # what close() could not do (the table stays valid)
        self._fd: int | None = None
        existing = existing_table(self.path)
        if existing is not None and not resume:
            raise table_exists(self.path)
        if existing is not None and fingerprint is not None:
            stored = read_fingerprint(self.path)
            if stored is None:
                raise InputError(
                    f"{self.path}: cannot resume: the table has no sweep fingerprint "
                    f"({fingerprint_path(self.path).name} is missing), so it cannot be told "
                    "to come from this sweep; run into a new --out"
                )
            if stored != fingerprint:
                raise InputError(
                    f"{self.path}: cannot resume: the table was written by another sweep (its "
                    f"fingerprint {stored[:12]} is not this sweep's {fingerprint[:12]}: the "
                    "scenario, the varied keys or their values changed); run this sweep into "
                    "a new --out"
                )
        self._guard(lambda: self.path.parent.mkdir(parents=True, exist_ok=True))
        if existing is not None:
            header, rows = read_table_rows(existing, complete_lines=True)
            if header != self.columns:
                raise InputError(
                    f"{existing}: cannot resume: its columns differ from this sweep's "
                    f"(found {len(header)} columns, expected {len(self.columns)}); is it "
                    "the same sweep?"
                )
            # keep complete rows of finished cases (a killed writer may leave a cut line)
            kept = [
                r
                for r in rows
                if r.get(self.columns[-1]) is not None
                and str(r.get("case", "")).isdigit()
                and r.get("status") in ("ok", "invalid", "failed")
            ]
            self.done = {int(r["case"]) for r in kept}
            self._guard(lambda: _replace_csv(self.csv_path, self.columns, kept))
            self.rows_written = len(kept)
            self._fd = self._guard(lambda: os.open(self.csv_path, os.O_WRONLY | os.O_APPEND))
        else:
            flags = os.O_WRONLY | os.O_APPEND | os.O_CREAT | os.O_TRUNC
            self._fd = self._guard(lambda: os.open(self.csv_path, flags, 0o666))
            try:
                self._append(_csv_text(self.columns, [], header=True), 0)
                if fingerprint is not None:
                    self._guard(lambda: _write_fingerprint(self.path, fingerprint))
            except BaseException:  # nothing half-made is left: no table, no fingerprint
                os.close(self._fd)
                self._fd = None
                self.csv_path.unlink(missing_ok=True)
                raise

    def _guard(self, action):
        """``action()``; an OSError becomes one clear error naming the table."""
        try:
            return action()
        except OSError as exc:
            raise _write_error(self.path, exc, self.rows_written) from None

    def _append(self, text: str, n_rows: int) -> None:
        """Append ``text`` (whole rows) at the end of the file, or nothing at all."""
        assert self._fd is not None
        data = text.encode("utf-8")
        start = os.fstat(self._fd).st_size
        try:
            view = memoryview(data)
            while view:
                n = os.write(self._fd, view)
                view = view[n:]
        except OSError as exc:
            with contextlib.suppress(OSError):  # cutting back needs no space
                os.ftruncate(self._fd, start)
            raise _write_error(self.path, exc, self.rows_written) from None
        self.rows_written += n_rows

    def write(self, rows: Iterable[dict[str, Any]]) -> None:
        """Append ``rows``: all of them, or (on an error) none."""
        rows = list(rows)
        if not rows:
            return
        self._append(_csv_text(self.columns, rows), len(rows))
        self.done.update(int(row["case"]) for row in rows)

    @property
    def closed(self) -> bool:
        return self._fd is None

    def close(self) -> None:
        """Close the file, rewritten in case order (every row kept); Parquet if asked.

        Never raises for a full disk: the table then stays as written (valid, in the
        order the rows came; a Parquet table stays ``<table>.partial.csv``) and
        :attr:`note` says so.
        """
        if self._fd is None:
            return
        os.close(self._fd)
        self._fd = None
        try:
            header, rows = read_table_rows(self.csv_path, complete_lines=True)
            rows.sort(key=lambda r: int(r["case"]))
            _replace_csv(self.csv_path, header, rows)
        except OSError as exc:
            self.note = (
                f"{self.csv_path}: left in the order the rows came (sorting it failed: "
                f"{exc.strerror or exc})"
            )
            return
        if self.parquet:
            import pyarrow.csv as pacsv
            import pyarrow.parquet as pq

            tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
            try:
                table = pacsv.read_csv(self.csv_path)
                if self.fingerprint is not None:
                    meta = dict(table.schema.metadata or {})
                    meta[FINGERPRINT_KEY] = self.fingerprint.encode()
                    table = table.replace_schema_metadata(meta)
                pq.write_table(table, tmp)
                os.replace(tmp, self.path)
            except OSError as exc:  # pyarrow's errors are OSErrors too
                tmp.unlink(missing_ok=True)
                self.note = (
                    f"{self.path}: not written ({exc}); the rows are in {self.csv_path.name}, "
                    "which --resume continues"
                )
                return
            self.csv_path.unlink()


def _write_error(table: pathlib.Path, exc: OSError, kept: int) -> Exception:
    """The one error a failed table write becomes."""
    from cosim.errors import RunError
    from cosim.paths import NO_SPACE

    what = "no space left on device" if exc.errno in NO_SPACE else (exc.strerror or str(exc))
    return RunError(
        f"{table}: cannot write the table: {what}; it keeps the {kept:,} whole rows written "
        "before; free space and continue it with --resume"
    )


def _csv_text(columns: Sequence[str], rows: Iterable[dict], *, header: bool = False) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(columns), restval="", lineterminator="\r\n")
    if header:
        w.writeheader()
    for r in rows:
        w.writerow(r)
    return buf.getvalue()


def _replace_csv(path: pathlib.Path, columns: Sequence[str], rows: Iterable[dict]) -> None:
    """Write a CSV table to a temporary file beside ``path`` and move it into place;
    on any error the temporary file goes and ``path`` is as it was."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".sorting")
    try:
        with os.fdopen(fd, "w", newline="", encoding="utf-8") as f:
            f.write(_csv_text(columns, rows, header=True))
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def _require_pyarrow() -> None:
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        raise InputError(
            "a .parquet table needs pyarrow, which is not installed; use a .csv table"
        ) from None


def read_table_rows(
    path: str | pathlib.Path, *, complete_lines: bool = False
) -> tuple[list[str], list[dict[str, str]]]:
    """Header and rows (as strings) of a sweep table, CSV or Parquet.

    With ``complete_lines`` a CSV table's text after its last line end (a row cut by a
    writer that died mid-write) is left out.
    """
    path = pathlib.Path(path)
    if path.suffix == ".parquet":
        table = _read_parquet(path)
        cols = table.column_names
        data = table.to_pylist()
        return cols, [{k: "" if v is None else str(v) for k, v in r.items()} for r in data]
    reader = None
    try:
        data = path.read_bytes()
        if complete_lines and not data.endswith(b"\n"):
            data = data[: data.rfind(b"\n") + 1]
        reader = csv.DictReader(io.StringIO(data.decode("utf-8"), newline=""))
        rows = list(reader)
        header = list(reader.fieldnames or [])
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{path}: not a sweep table (it is not UTF-8 text: byte {exc.start})"
        ) from None
    except csv.Error as exc:
        line = reader.line_num if reader is not None else 0
        raise InputError(f"{path}: not a sweep table (line {line}: {exc})") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read the table ({exc.strerror or exc})") from None
    if header[:2] != ["case", "status"]:
        raise InputError(f"{path}: not a sweep table (its first columns are not case and status)")
    return header, rows


def _read_parquet(path: pathlib.Path):
    _require_pyarrow()
    import pyarrow.parquet as pq

    try:
        return pq.read_table(path)
    except Exception as exc:  # pyarrow raises its own kinds for damaged files
        raise InputError(f"{path}: not a readable sweep table ({exc})") from None


def read_table(path: str | pathlib.Path) -> list[dict[str, Any]]:
    """Rows of a sweep table with numbers, booleans and blanks decoded."""
    path = pathlib.Path(path)
    if path.suffix != ".parquet":
        _, rows = read_table_rows(path)
        return [{k: decode_cell(v) for k, v in r.items()} for r in rows]
    import pyarrow as pa

    table = _read_parquet(path)
    columns = []
    for col in table.columns:
        values = col.to_pylist()
        t = col.type
        if not (pa.types.is_boolean(t) or pa.types.is_integer(t) or pa.types.is_floating(t)):
            values = [decode_cell("" if v is None else str(v)) for v in values]
        # a typed column's values are what decoding their text gives (None for a blank)
        columns.append(values)
    names = table.column_names
    return [dict(zip(names, vals, strict=True)) for vals in zip(*columns, strict=True)]


def decode_cell(text: str) -> Any:
    """A table cell back as a Python value: '' -> None, numbers, True/False, text."""
    if text == "":
        return None
    if text in ("True", "False", "true", "false"):
        return text in ("True", "true")
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


#: Studies of at least this many cases write a Parquet table by default (when pyarrow
#: is installed): a tenth of the CSV's size, and typed columns for the analysis.
PARQUET_FROM_CASES = 10_000


def default_suffix(n_cases: int | None) -> str:
    """``.parquet`` for a study of ``PARQUET_FROM_CASES`` cases or more (pyarrow
    installed), else ``.csv``."""
    if n_cases is None or n_cases < PARQUET_FROM_CASES:
        return ".csv"
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return ".csv"
    return ".parquet"


def default_table_path(
    name: str,
    log_dir: str | pathlib.Path = "logs",
    suffix: str | None = None,
    prefix: str = "sweep",
    n_cases: int | None = None,
) -> pathlib.Path:
    """``logs/<prefix>-<name>-<UTC time><suffix>``; the suffix by default from the number
    of cases (:func:`default_suffix`)."""
    suffix = default_suffix(n_cases) if suffix is None else suffix
    stamp = time.strftime("%Y%m%dT%H%M%SZ", time.gmtime())
    return pathlib.Path(log_dir) / f"{prefix}-{safe_name(name)}-{stamp}{suffix}"


# --------------------------------------------------------------------------- plots
