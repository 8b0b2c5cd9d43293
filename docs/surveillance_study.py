"""The tables of docs/surveillance.md from `cosim encounters` tables.

    python docs/surveillance_study.py REFERENCE.csv OTHER.csv [OTHER.csv ...]
    python docs/surveillance_study.py --by datalink.error_scale GRID.csv [GRID.csv ...]

The first form compares runs of the same encounters (matched by ``case``) with the
first table (the noise-free reference): per table, the intrusions over all runs and
over the geometries the resolvability verdict calls resolvable (the verdict of the run
itself, which judges from the own state at the reaction, and the reference run's), the median path
deviation and its ratio to the reference's median on the same encounters. The second
form gives the same figures per value of a ``--vary`` column of each table. Prints
Markdown tables.
"""

from __future__ import annotations

import argparse
import pathlib

import numpy as np

from cosim.studies.table import read_table


def _ok(rows: list[dict]) -> list[dict]:
    return [r for r in rows if r.get("status") == "ok"]


def figures(rows: list[dict]) -> dict:
    """Intrusions (all, resolvable), median path deviation [m], median clearance [m]."""
    ok = _ok(rows)
    res = [r for r in ok if r.get("resolvable") is True]
    dev = np.array([float(r["path_deviation_m"]) for r in ok])
    clear = np.array([float(r["min_miss_m"]) for r in ok])
    return {
        "ok": len(ok),
        "intruded": sum(r.get("intruded") is True for r in ok),
        "resolvable": len(res),
        "resolvable_intruded": sum(r.get("intruded") is True for r in res),
        "median_path_deviation_m": float(np.median(dev)) if dev.size else float("nan"),
        "median_clearance_m": float(np.median(clear)) if clear.size else float("nan"),
    }


def _row(name: str, f: dict, ratio: float | None, ref_verdict: str = "") -> str:
    r = "" if ratio is None else f"{ratio:.3f}"
    return (
        f"| {name} | {f['ok']} | {f['intruded']} | {f['resolvable_intruded']} / "
        f"{f['resolvable']} | {ref_verdict} | {f['median_path_deviation_m']:.1f} | {r} | "
        f"{f['median_clearance_m']:.1f} |"
    )


HEAD = (
    "| run | runs ok | intrusions | resolvable intrusions (its own verdict) | resolvable "
    "intrusions (the reference's verdict) | median path deviation [m] | ratio to reference "
    "[1] | median clearance [m] |\n|---|---|---|---|---|---|---|---|"
)


def compare(paths: list[pathlib.Path]) -> str:
    tables = [read_table(p) for p in paths]
    ref = {r["case"]: r for r in _ok(tables[0])}
    lines = [HEAD]
    for path, rows in zip(paths, tables, strict=True):
        same = [r for r in _ok(rows) if r["case"] in ref]
        f = figures(same)
        base = figures([ref[r["case"]] for r in same])
        ratio = f["median_path_deviation_m"] / base["median_path_deviation_m"]
        res = [r for r in same if ref[r["case"]].get("resolvable") is True]
        verdict = f"{sum(r.get('intruded') is True for r in res)} / {len(res)}"
        lines.append(_row(path.stem, f, ratio, verdict))
    return "\n".join(lines)


def by_value(paths: list[pathlib.Path], column: str) -> str:
    """Per value of ``column``: the figures, the path deviation's ratio to the first
    value's median and the intrusions among the geometries the first value's runs call
    resolvable (matched by ``encounter``)."""
    lines = [HEAD.replace("| run |", f"| run, {column} |")]
    for path in paths:
        rows = read_table(path)
        values = sorted({r.get(column) for r in rows}, key=lambda v: float(v))
        first = {r["encounter"]: r for r in _ok(rows) if r.get(column) == values[0]}
        ref = figures(list(first.values()))["median_path_deviation_m"]
        for v in values:
            same = [r for r in _ok(rows) if r.get(column) == v and r["encounter"] in first]
            res = [r for r in same if first[r["encounter"]].get("resolvable") is True]
            verdict = f"{sum(r.get('intruded') is True for r in res)} / {len(res)}"
            f = figures([r for r in rows if r.get(column) == v])
            ratio = f["median_path_deviation_m"] / ref
            lines.append(_row(f"{path.stem}, {v}", f, ratio, verdict))
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tables", nargs="+", type=pathlib.Path)
    p.add_argument("--by", default=None, help="a --vary column: figures per value")
    args = p.parse_args()
    print(by_value(args.tables, args.by) if args.by else compare(args.tables))


if __name__ == "__main__":
    main()
