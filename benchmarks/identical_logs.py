"""Compare two MCAP logs message by message, every topic: topic, log time, publish time,
sequence and bytes, plus the schema and channel records.

    python benchmarks/identical_logs.py OLD.mcap NEW.mcap

Unlike ``compare_logs.py`` nothing is skipped: ``/scene`` and ``/tf`` must be byte
identical too. ``/timing`` carries wall-clock times, so its bytes differ between any two
runs; its log and publish times and its count are still compared. Exit code 0 when
everything else is identical.
"""

from __future__ import annotations

import sys
from collections import defaultdict

from mcap.reader import make_reader

WALL_CLOCK = {"/timing"}


def load(path: str):
    msgs = defaultdict(list)
    schemas, channels = {}, {}
    with open(path, "rb") as f:
        reader = make_reader(f)
        for schema, channel, msg in reader.iter_messages(log_time_order=False):
            msgs[channel.topic].append((msg.log_time, msg.publish_time, msg.sequence, msg.data))
            schemas[channel.topic] = (schema.name, schema.encoding, schema.data) if schema else None
            channels[channel.topic] = (channel.message_encoding, dict(channel.metadata))
    return msgs, schemas, channels


def main() -> int:
    old, new = (load(p) for p in sys.argv[1:3])
    ok = True
    for topic in sorted(set(old[0]) | set(new[0])):
        a, b = old[0].get(topic, []), new[0].get(topic, [])
        if len(a) != len(b):
            print(f"{topic}: {len(a)} messages against {len(b)}")
            ok = False
            continue
        times = all(x[:3] == y[:3] for x, y in zip(a, b, strict=True))
        data = sum(x[3] != y[3] for x, y in zip(a, b, strict=True))
        same_meta = old[1][topic] == new[1][topic] and old[2][topic] == new[2][topic]
        note = " (wall clock: bytes differ by design)" if topic in WALL_CLOCK and data else ""
        verdict = "identical" if times and not data and same_meta else "DIFFERENT"
        if topic in WALL_CLOCK and times and same_meta:
            verdict = "times identical" + note
        else:
            ok = ok and verdict == "identical"
        print(
            f"{topic:24s} {len(a):6d} messages: {verdict}"
            + ("" if times else " [times differ]")
            + (f" [{data} bodies differ]" if data and not note else "")
            + ("" if same_meta else " [schema/channel differ]")
        )
    print("ALL IDENTICAL" if ok else "DIFFERENCES FOUND")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
