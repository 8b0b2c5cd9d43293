"""PNG plots of sweep and encounter tables (matplotlib, Agg)."""

from __future__ import annotations

import itertools
import json
import math
import pathlib
from collections.abc import Sequence
from typing import Any

import numpy as np

from cosim.lookahead.resolvability import ESCAPE_GUARD
from cosim.paths import safe_name as slug
from cosim.studies.keys import Axis, expand_key

__all__ = ["axes_from_table", "is_numeric", "plot_encounters", "plot_sweep", "slug", "value_key"]


def is_numeric(values: Sequence[Any]) -> bool:
    return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)


def value_key(value: Any) -> str:
    return json.dumps(value, sort_keys=True)


def plot_sweep(
    rows: Sequence[dict[str, Any]],
    axes: Sequence[Axis],
    out_dir: str | pathlib.Path,
    stem: str,
    *,
    metric: str = "min_miss_m",
) -> list[pathlib.Path]:
    """PNG plots of a sweep: clearance against each axis, a heat map per pair of axes.

    Clearance is ``metric`` (default the smallest miss distance over the targets, m;
    negative is an intrusion). Against one axis, each combination of the other axes is a
    line when there are at most six, otherwise the median with the min-max band. A heat
    map shows the worst (smallest) clearance over the other axes for each pair of values.
    Invalid and failed cases are left out (blank cells). Returns the files written.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from matplotlib.colors import TwoSlopeNorm

    out_dir = pathlib.Path(out_dir)
    stem = slug(stem)  # a sweep's name is input: one file-name component
    out_dir.mkdir(parents=True, exist_ok=True)
    ok = [r for r in rows if r.get("status") == "ok" and r.get(metric) is not None]
    written: list[pathlib.Path] = []

    def value_of(r, axis):
        v = r.get(axis.name)
        if isinstance(v, str) and v[:1] in "[{":
            v = json.loads(v)
        return v

    for axis in axes:
        others = [a for a in axes if a is not axis]
        values = list(axis.values)
        numeric = is_numeric(values)
        xs = values if numeric else list(range(len(values)))
        index = {value_key(v): i for i, v in enumerate(values)}
        groups: dict[tuple, list[float]] = {}
        for r in ok:
            g = tuple(value_key(value_of(r, a)) for a in others)
            arr = groups.setdefault(g, [math.nan] * len(values))
            i = index.get(value_key(value_of(r, axis)))
            if i is not None:
                arr[i] = float(r[metric])
        fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
        if len(groups) <= 6:
            for g, ys in sorted(groups.items()):
                label = ", ".join(
                    f"{a.name}={json.loads(k)}" for a, k in zip(others, g, strict=True)
                )
                ax.plot(xs, ys, "o-", label=label or None)
            if others:
                ax.legend(fontsize=8)
        else:
            data = np.array(list(groups.values()), dtype=float)
            with np.errstate(all="ignore"):
                import warnings

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    med = np.nanmedian(data, axis=0)
                    lo, hi = np.nanmin(data, axis=0), np.nanmax(data, axis=0)
            ax.fill_between(xs, lo, hi, alpha=0.25, label=f"min-max over {len(groups)} others")
            ax.plot(xs, med, "o-", label="median")
            ax.legend(fontsize=8)
        ax.axhline(0.0, color="tab:red", lw=1, ls="--")
        if not numeric:
            ax.set_xticks(xs, [str(v) for v in values])
        ax.set_xlabel(f"{axis.name} ({', '.join(axis.keys)})")
        ax.set_ylabel("clearance: min miss distance (m)")
        ax.set_title(f"{stem}: clearance against {axis.name}")
        ax.grid(True, alpha=0.3)
        path = out_dir / f"{stem}-clearance-{slug(axis.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    for ax1, ax2 in itertools.combinations(axes, 2):
        grid = np.full((len(ax2.values), len(ax1.values)), np.nan)
        i1 = {value_key(v): i for i, v in enumerate(ax1.values)}
        i2 = {value_key(v): i for i, v in enumerate(ax2.values)}
        for r in ok:
            a, b = i1.get(value_key(value_of(r, ax1))), i2.get(value_key(value_of(r, ax2)))
            if a is None or b is None:
                continue
            v = float(r[metric])
            grid[b, a] = v if math.isnan(grid[b, a]) else min(grid[b, a], v)
        fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
        finite = grid[np.isfinite(grid)]
        if finite.size:
            lo, hi = float(finite.min()), float(finite.max())
            span = max(abs(lo), abs(hi), 1e-9)
            norm = TwoSlopeNorm(vcenter=0.0, vmin=min(lo, -1e-3 * span), vmax=max(hi, 1e-3 * span))
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="RdYlGn", norm=norm)
            fig.colorbar(im, ax=ax, label="worst clearance (m)")
        for (b, a), v in np.ndenumerate(grid):
            ax.text(
                a, b, "-" if math.isnan(v) else f"{v:.0f}", ha="center", va="center", fontsize=8
            )
        ax.set_xticks(range(len(ax1.values)), [str(v) for v in ax1.values])
        ax.set_yticks(range(len(ax2.values)), [str(v) for v in ax2.values])
        ax.set_xlabel(ax1.name)
        ax.set_ylabel(ax2.name)
        ax.set_title(f"{stem}: worst clearance (m)")
        path = out_dir / f"{stem}-heatmap-{slug(ax1.name)}-{slug(ax2.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


def axes_from_table(rows: Sequence[dict[str, Any]], names: Sequence[str]) -> list[Axis]:
    """Axes recovered from a table's label columns (for plotting a table later)."""
    out = []
    for name in names:
        seen: dict[str, Any] = {}
        for r in rows:
            v = r.get(name)
            seen.setdefault(value_key(v), v)
        vals = list(seen.values())
        if is_numeric(vals):
            vals.sort()
        out.append(Axis(name=name, keys=expand_key(name), values=tuple(vals)))
    return out


def plot_encounters(
    rows: Sequence[dict[str, Any]], axes: Sequence[Any], out_dir, stem: str
) -> list:
    """PNG plots of an encounter table; returns the files written.

    ``<stem>-clearance.png``: the distribution of clearance (min miss distance over the
    targets, m), resolvable and unresolvable geometries stacked; ``<stem>-escape.png``:
    clearance against ``escape_rho / margin`` (the resolvability criterion, resolvable
    right of ``1 + ESCAPE_GUARD``); per varied key ``<stem>-clearance-<key>.png``: min, 5 %
    and median clearance of the resolvable encounters and the intrusion rate against the
    value.
    """
    import pathlib

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = pathlib.Path(out_dir)
    stem = slug(stem)  # a sweep's name is input: one file-name component
    out_dir.mkdir(parents=True, exist_ok=True)
    ok = [r for r in rows if r.get("status") == "ok" and r.get("min_miss_m") is not None]
    written = []
    res = np.array([float(r["min_miss_m"]) for r in ok if r.get("resolvable") is True])
    unres = np.array([float(r["min_miss_m"]) for r in ok if r.get("resolvable") is False])
    fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
    both = np.concatenate([res, unres]) if res.size + unres.size else np.zeros(1)
    lo, hi = float(np.min(both)), float(np.percentile(both, 99)) if both.size else 1.0
    bins = np.linspace(min(lo, 0.0), max(hi, lo + 1.0), 41)
    ax.hist(
        [res, unres],
        bins=bins,
        stacked=True,
        label=[f"resolvable ({res.size})", f"unresolvable ({unres.size})"],
        color=["tab:green", "tab:gray"],
    )
    ax.axvline(0.0, color="tab:red", lw=1, ls="--")
    ax.set_xlabel("clearance: min miss distance over the targets (m; < 0 intrusion)")
    ax.set_ylabel("encounters")
    ax.set_title(f"{stem}: clearance ({len(ok)} runs)")
    ax.legend(fontsize=8)
    path = out_dir / f"{stem}-clearance.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    written.append(path)

    pts = [
        (
            float(r["escape_rho"]) / float(r["margin"]),
            float(r["min_miss_m"]),
            r.get("resolvable") is True,
        )
        for r in ok
        if isinstance(r.get("escape_rho"), (int, float))
        and math.isfinite(r["escape_rho"])
        and isinstance(r.get("margin"), (int, float))
    ]
    if pts:
        arr = np.array([(a, b) for a, b, _ in pts])
        good = np.array([c for _, _, c in pts])
        fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
        ax.scatter(arr[good, 0], arr[good, 1], s=8, c="tab:green", label="resolvable")
        ax.scatter(arr[~good, 0], arr[~good, 1], s=8, c="tab:gray", label="unresolvable")
        ax.axhline(0.0, color="tab:red", lw=1, ls="--")
        ax.axvline(1.0 + ESCAPE_GUARD, color="tab:gray", lw=1, ls=":")
        ax.set_xscale("log")
        ax.set_xlabel("best lag-limited escape: closest approach / margined surface")
        ax.set_ylabel("clearance flown (m)")
        ax.set_title(f"{stem}: clearance against the escape criterion")
        ax.legend(fontsize=8)
        path = out_dir / f"{stem}-escape.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    for axis in axes:
        values = list(axis.values)
        numeric = is_numeric(values)
        xs = values if numeric else list(range(len(values)))
        stats = []
        for v in values:
            sel = [r for r in ok if value_key(r.get(axis.name)) == value_key(v)]
            cl = np.array([float(r["min_miss_m"]) for r in sel if r.get("resolvable") is True])
            rate = sum(1 for r in sel if r.get("intruded") is True) / len(sel) if sel else math.nan
            if cl.size:
                stats.append((cl.min(), np.percentile(cl, 5), np.median(cl), rate))
            else:
                stats.append((math.nan, math.nan, math.nan, rate))
        st = np.array(stats, dtype=float).reshape(-1, 4)
        fig, ax = plt.subplots(figsize=(6.4, 4.2), constrained_layout=True)
        ax.plot(xs, st[:, 0], "o-", label="min (resolvable)")
        ax.plot(xs, st[:, 1], "s--", label="5 % (resolvable)")
        ax.plot(xs, st[:, 2], "^:", label="median (resolvable)")
        ax.axhline(0.0, color="tab:red", lw=1, ls="--")
        ax.set_xlabel(f"{axis.name} ({', '.join(axis.keys)})")
        ax.set_ylabel("clearance (m)")
        if not numeric:
            ax.set_xticks(xs, [str(v) for v in values])
        ax2 = ax.twinx()
        ax2.plot(xs, 100 * st[:, 3], "x-", color="tab:red", label="intrusion rate (all)")
        ax2.set_ylabel("intrusion rate, all geometries (%)", color="tab:red")
        ax.legend(fontsize=8, loc="upper left")
        ax.set_title(f"{stem}: clearance against {axis.name}")
        path = out_dir / f"{stem}-clearance-{slug(axis.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written
