"""Check that two sets of runs logged the same results: every message equal, byte for byte.

    python benchmarks/compare_logs.py OLD_DIR NEW_DIR               # byte for byte
    python benchmarks/compare_logs.py --tolerance OLD_DIR NEW_DIR   # to the stated tolerance

``--tolerance`` applies the rule of ``benchmarks/tolerance.py`` instead (miss distances
within 1 mm, their times within a step, conflict times within 1 ms, the own track within
1 mm at every step, every verdict and guidance status identical) and says where the
largest difference is.

Used to prove that a performance change did not change any result (issue 9's rule):
run every scenario before and after the change into two folders, then

    python benchmarks/compare_logs.py OLD_DIR NEW_DIR [--skip TOPIC ...]

Logs are paired by scenario name (the file name without its UTC time stamp). For each
pair every message of every topic is compared, log time and bytes, except three topics,
skipped and said so: the wall-clock topic ``/timing`` (no other topic carries
wall-clock time), and the viewing topics ``/scene`` and ``/tf`` (the 3D view: how it is
drawn changes without any result changing; ``/tf`` is new), and any ``--skip`` topic (a
topic one set logs and the other does not, such as ``/guidance/verify`` of runs with
``guidance.verify`` against runs without). Exit code 0 when all pairs agree, 1 otherwise.

The field lists of the ros2msg schemas are compared too, after mapping the field names
of logs written before the ROS 2 rename to today's (``V_H`` -> ``v_h``, ``A``, ``B``,
``C`` -> ``a_vv``, ``b_rv``, ``c_rr``: ``cosim.log.layouts.LEGACY_FIELDS``); the
renamed fields sit at the same place in the same bytes, so such logs compare equal.

One difference in bytes is not one in results: the sign and payload bits of a NaN
("none", in ``t_entry_s`` and ``t_exit_s``). CDR messages whose bytes differ are decoded
with their layout and compared again with every NaN made the same; a pair that agrees
only that way is reported as "same (NaN bits differ)".
"""

from __future__ import annotations

import pathlib
import re
import sys

import numpy as np
from mcap.reader import make_reader

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.log.layouts import CONTROL, LEGACY_FIELDS, OWN, TARGET, schema_fields  # noqa: E402

SKIP = {"/timing": "wall clock", "/scene": "viewing", "/tf": "viewing"}
LAYOUTS = {layout.name: layout for layout in (OWN, CONTROL, TARGET)}


def messages(
    path: pathlib.Path,
) -> tuple[dict[str, list[tuple[int, bytes, str]]], dict[str, tuple[str, ...]]]:
    """Messages by topic (log time, bytes, schema name), and each ros2msg topic's fields
    under today's names."""
    out: dict[str, list[tuple[int, bytes, str]]] = {}
    fields: dict[str, tuple[str, ...]] = {}
    with open(path, "rb") as f:
        for schema, channel, msg in make_reader(f).iter_messages(log_time_order=True):
            if channel.topic not in SKIP:
                name = schema.name if schema is not None else ""
                out.setdefault(channel.topic, []).append((msg.log_time, msg.data, name))
                if schema is not None and schema.encoding == "ros2msg":
                    fields.setdefault(
                        channel.topic,
                        tuple(LEGACY_FIELDS.get(x, x) for x in schema_fields(schema.data)),
                    )
    return out, fields


def same_but_nan_bits(a: bytes, b: bytes, schema: str) -> bool:
    """Whether two CDR messages agree once every NaN is the same NaN."""
    layout = LAYOUTS.get(schema)
    if layout is None or len(a) != len(b) or len(a) != layout.dtype.itemsize:
        return False
    x, y = (np.frombuffer(m, dtype=layout.dtype).copy() for m in (a, b))
    for f in layout.floats:
        x[f] = np.where(np.isnan(x[f]), np.nan, x[f])
        y[f] = np.where(np.isnan(y[f]), np.nan, y[f])
    return x.tobytes() == y.tobytes()


def scenario_of(path: pathlib.Path) -> str:
    return re.sub(r"[-_]\d{8}T\d{6}.*$", "", path.stem)


def compare(old: pathlib.Path, new: pathlib.Path) -> tuple[list[str], int]:
    """The differences between two logs, and how many messages differ in NaN bits only."""
    (a, fa), (b, fb) = messages(old), messages(new)
    problems, nan_only = [], 0
    for topic in sorted(set(fa) & set(fb)):
        if fa[topic] != fb[topic]:
            problems.append(f"{topic}: schema fields {fa[topic]} before, {fb[topic]} after")
    for topic in sorted(set(a) | set(b)):
        ma, mb = a.get(topic, []), b.get(topic, [])
        if len(ma) != len(mb):
            problems.append(f"{topic}: {len(ma)} messages before, {len(mb)} after")
            continue
        for i, (x, y) in enumerate(zip(ma, mb, strict=True)):
            if x == y:
                continue
            if x[0] == y[0] and x[2] == y[2] and same_but_nan_bits(x[1], y[1], x[2]):
                nan_only += 1
                continue
            problems.append(f"{topic}: message {i} (log time {x[0]} ns) differs")
            break
    return problems, nan_only


def main(argv: list[str]) -> int:
    if argv[:1] == ["--tolerance"]:  # results to the stated tolerance (benchmarks/tolerance.py)
        if len(argv) != 3:
            print(__doc__, file=sys.stderr)
            return 2
        import importlib.util

        spec = importlib.util.spec_from_file_location(
            "tolerance", pathlib.Path(__file__).with_name("tolerance.py")
        )
        tolerance = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(tolerance)
        return tolerance.main(argv[1], argv[2])
    argv = list(argv)
    while "--skip" in argv:
        i = argv.index("--skip")
        if i + 1 >= len(argv):
            print(__doc__, file=sys.stderr)
            return 2
        SKIP[argv[i + 1]] = "--skip"
        del argv[i : i + 2]
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    old = {scenario_of(p): p for p in sorted(pathlib.Path(argv[0]).glob("*.mcap"))}
    new = {scenario_of(p): p for p in sorted(pathlib.Path(argv[1]).glob("*.mcap"))}
    bad = 0
    print("skipped: " + ", ".join(f"{t} ({why})" for t, why in SKIP.items()))
    for name in sorted(set(old) | set(new)):
        if name not in old or name not in new:
            print(f"{name}: only in {'the old' if name in old else 'the new'} folder")
            bad += 1
            continue
        problems, nan_only = compare(old[name], new[name])
        verdict = "DIFFERENT" if problems else "same"
        if nan_only and not problems:
            verdict += f" ({nan_only} messages differ in NaN bits only)"
        print(f"{name}: {verdict}")
        for p in problems:
            print(f"  {p}")
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
