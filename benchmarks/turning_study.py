"""The tables of docs/turning.md from `cosim encounters` tables.

    python benchmarks/turning_study.py TABLE.csv [TABLE.csv ...]

Each table is one cell of the study (one traffic model and margin setting) run with
``--vary guidance.prediction=constant_velocity,turning``. Per table and prediction, of
the equipped runs (``guidance.mode`` exact; the uncor model's unequipped runs are
left out): the runs completed, the ellipsoid intrusions over all of them, the
geometries the manoeuvre-aware verdict calls resolvable and the intrusions among them,
the geometries whose verdict the manoeuvres changed (``resolvable_straight`` differs),
NMAC and DO-365 loss of well clear (unweighted counts, and for tables with a
``weight`` column the weighted probabilities), the median clearance and the median
path deviation. Prints one
Markdown table.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

from cosim.studies.table import read_table

HEADER = (
    "| cell | prediction | runs | intrusions | resolvable | intrusions (resolvable) "
    "| verdict changed | NMAC | LoWC | P(NMAC) | P(LoWC) | median clearance (m) "
    "| median path deviation (m) |"
)


def _weighted(rows: list[dict], key: str) -> float:
    w = np.array([float(r["weight"]) for r in rows])
    x = np.array([bool(r[key]) for r in rows], float)
    return float((w * x).sum() / w.sum()) if w.sum() > 0 else float("nan")


def cell_rows(path: pathlib.Path) -> list[str]:
    """The Markdown rows of one table, one per prediction."""
    rows = [r for r in read_table(path) if r.get("status") == "ok"]
    rows = [r for r in rows if r.get("guidance.mode", "exact") == "exact"]
    out = []
    for pred in ("constant_velocity", "turning"):
        rs = [r for r in rows if r.get("guidance.prediction") == pred]
        if not rs:
            continue
        res = [r for r in rs if r.get("resolvable") is True]
        changed = sum(
            r.get("resolvable_straight") is not None
            and r.get("resolvable_straight") != r.get("resolvable")
            for r in rs
        )
        weighted = "weight" in rs[0] and rs[0]["weight"] is not None
        p_nmac = f"{_weighted(rs, 'nmac'):.4g}" if weighted else "-"
        p_lowc = f"{_weighted(rs, 'lowc'):.4g}" if weighted else "-"
        clear = np.median([float(r["min_miss_m"]) for r in rs])
        dev = np.median([float(r["path_deviation_m"]) for r in rs])
        out.append(
            f"| {path.stem} | {pred} | {len(rs)} | {sum(r['intruded'] is True for r in rs)} "
            f"| {len(res)} | {sum(r['intruded'] is True for r in res)} | {changed} "
            f"| {sum(r['nmac'] is True for r in rs)} | {sum(r['lowc'] is True for r in rs)} "
            f"| {p_nmac} | {p_lowc} | {clear:.1f} | {dev:.1f} |"
        )
    return out


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("tables", nargs="+", type=pathlib.Path)
    args = ap.parse_args(argv)
    print(HEADER)
    print("|" + "---|" * HEADER.count(" | ") + "---|")
    for path in args.tables:
        for line in cell_rows(path):
            print(line)


if __name__ == "__main__":
    main()
