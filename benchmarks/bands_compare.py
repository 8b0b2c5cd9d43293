"""The exact / paper / bands comparison of docs/daa.md from an encounter study's table and logs.

    python -m cosim.cli encounters --n 50 --seed 27 --vary guidance.mode=exact,paper,bands \\
        --no-plots --workers 2 --mcap DIR/mcap --out DIR/enc.csv
    python benchmarks/bands_compare.py DIR/enc.csv

Per guidance mode, over the encounters every mode finished: the path deviation (the
table's), ellipsoid intrusions (the table's ``intruded``), and from each run's log the
DO-365 figures of `cosim.daa.daa_outcome` (every step for the loss of well clear and NMAC,
the 1 Hz alerting samples for the alert levels) and the smallest horizontal separation.
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import statistics
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.daa import daa_outcome  # noqa: E402
from cosim.log.reader import read_log  # noqa: E402


def case_figures(row: dict) -> dict:
    log = read_log(row["log"])
    names = list(log.targets)
    tg = [log.targets[n] for n in names]
    pos = np.stack([np.stack([t["x"], t["y"], t["z"]], axis=-1) for t in tg], axis=1)
    vel = np.stack([np.stack([t["vx"], t["vy"], t["vz"]], axis=-1) for t in tg], axis=1)
    own = np.concatenate([log.own_pos, np.stack([log.own[f] for f in ("vx", "vy", "vz")], -1)], 1)
    out = daa_outcome(log.t, own, pos, vel)
    firsts = [o["first_corrective_s"] for o in out if o["first_corrective_s"] is not None]
    hsep = np.hypot(own[:, None, 0] - pos[..., 0], own[:, None, 1] - pos[..., 1]).min()
    return {
        "lowc": any(o["lowc"] for o in out),
        "lowc_time_s": sum(o["lowc_time_s"] for o in out),
        "nmac": any(o["nmac"] for o in out),
        "first_corrective_s": min(firsts) if firsts else None,
        "min_hsep_m": float(hsep),
        "intruded": row["intruded"] == "True",
        "path_deviation_m": float(row["path_deviation_m"]),
        "max_intrusion_m": float(row["max_intrusion_m"] or 0.0),
    }


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("table", type=pathlib.Path)
    args = ap.parse_args(argv)
    rows = list(csv.DictReader(args.table.open()))
    modes = sorted({r["guidance.mode"] for r in rows})
    done: dict = {}
    for r in rows:
        if r["status"] == "ok" and r["log"]:
            done.setdefault(r["encounter"], {})[r["guidance.mode"]] = r
    every = [e for e, by in done.items() if set(by) == set(modes)]
    print(f"{len(every)} encounters finished in every mode ({', '.join(modes)})")
    figs = {m: [case_figures(done[e][m]) for e in every] for m in modes}
    head = (
        "| mode | path deviation median / mean, m | ellipsoid intrusions | loss of well clear "
        "| time without well clear, mean s | NMAC | first corrective alert, median s "
        "| smallest horizontal separation median, m |"
    )
    print(head)
    print("|" + "---|" * 8)
    for m in modes:
        f = figs[m]
        dev = [x["path_deviation_m"] for x in f]
        first = [x["first_corrective_s"] for x in f if x["first_corrective_s"] is not None]
        print(
            f"| {m} | {statistics.median(dev):.0f} / {statistics.mean(dev):.0f} "
            f"| {sum(x['intruded'] for x in f)} | {sum(x['lowc'] for x in f)} "
            f"| {statistics.mean(x['lowc_time_s'] for x in f):.1f} "
            f"| {sum(x['nmac'] for x in f)} "
            f"| {statistics.median(first):.1f} ({len(first)} alerted) "
            f"| {statistics.median(x['min_hsep_m'] for x in f):.0f} |"
        )
    # per kind: intrusions and losses of well clear
    kinds = sorted({done[e][modes[0]]["kind"] for e in every})
    print("\n| kind | n | " + " | ".join(f"{m} intr. / LoWC / NMAC" for m in modes) + " |")
    print("|" + "---|" * (2 + len(modes)))
    for k in kinds:
        es = [i for i, e in enumerate(every) if done[e][modes[0]]["kind"] == k]
        cells = []
        for m in modes:
            f = [figs[m][i] for i in es]
            cells.append(
                f"{sum(x['intruded'] for x in f)} / {sum(x['lowc'] for x in f)} / "
                f"{sum(x['nmac'] for x in f)}"
            )
        print(f"| {k} | {len(es)} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
