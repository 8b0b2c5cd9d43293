"""Check that two sets of runs logged the same results: every message equal, byte for byte.

Used to prove that a performance change did not change any result (issue 9's rule):
run every scenario before and after the change into two folders, then

    python benchmarks/compare_logs.py OLD_DIR NEW_DIR

Logs are paired by scenario name (the file name without its UTC time stamp). For each
pair every message of every topic is compared, log time and bytes, except the wall-clock
topic ``/timing`` (no other topic carries wall-clock time). Exit code 0 when all pairs
agree, 1 otherwise.
"""

from __future__ import annotations

import pathlib
import re
import sys

from mcap.reader import make_reader

SKIP = {"/timing"}


def messages(path: pathlib.Path) -> dict[str, list[tuple[int, bytes]]]:
    out: dict[str, list[tuple[int, bytes]]] = {}
    with open(path, "rb") as f:
        for _schema, channel, msg in make_reader(f).iter_messages(log_time_order=True):
            if channel.topic not in SKIP:
                out.setdefault(channel.topic, []).append((msg.log_time, msg.data))
    return out


def scenario_of(path: pathlib.Path) -> str:
    return re.sub(r"[-_]\d{8}T\d{6}.*$", "", path.stem)


def compare(old: pathlib.Path, new: pathlib.Path) -> list[str]:
    a, b = messages(old), messages(new)
    problems = []
    for topic in sorted(set(a) | set(b)):
        ma, mb = a.get(topic, []), b.get(topic, [])
        if len(ma) != len(mb):
            problems.append(f"{topic}: {len(ma)} messages before, {len(mb)} after")
            continue
        for i, (x, y) in enumerate(zip(ma, mb, strict=True)):
            if x != y:
                problems.append(f"{topic}: message {i} (log time {x[0]} ns) differs")
                break
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    old = {scenario_of(p): p for p in sorted(pathlib.Path(argv[0]).glob("*.mcap"))}
    new = {scenario_of(p): p for p in sorted(pathlib.Path(argv[1]).glob("*.mcap"))}
    bad = 0
    for name in sorted(set(old) | set(new)):
        if name not in old or name not in new:
            print(f"{name}: only in {'the old' if name in old else 'the new'} folder")
            bad += 1
            continue
        problems = compare(old[name], new[name])
        print(f"{name}: {'same' if not problems else 'DIFFERENT'}")
        for p in problems:
            print(f"  {p}")
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
