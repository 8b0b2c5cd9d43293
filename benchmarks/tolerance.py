"""Check that two sets of runs agree to the stated tolerance, every decision identical.

The rule of issue 17 ("Performance, second pass") for a change to the numerics: results
equal to a tolerance, decisions identical. For two logs of the same scenario:

- per target: the minimum miss distance within ``MISS_TOL_M`` (1 mm), its time within
  one simulation step, the predicted conflict time within ``CONFLICT_TOL_S`` (1 ms),
  and the intrusion and resolvable verdicts identical;
- the logged own track (x, y, z) within ``TRACK_TOL_M`` (1 mm) at every step, over the
  same steps;
- the sequence of ``/guidance`` statuses identical;
- the run status identical.

Run every scenario before and after the change into two folders, then

    python benchmarks/tolerance.py OLD_DIR NEW_DIR

Logs are paired by scenario name (the file name without its ``-<UTC>`` stamp). Each pair
prints "within tolerance" with its largest differences, or the problems found. Exit code
0 when every pair is within tolerance, 1 otherwise. `compare_rows` applies the same rule
to study tables (cosim.studies rows: ``min_miss_m`` within 1 mm, ``intruded`` and
``resolvable`` identical).
"""

from __future__ import annotations

import math
import pathlib
import re
import sys

import numpy as np

# run as a script, this file's folder comes first on sys.path, and its guidance.py
# would shadow the guidance package
_HERE = pathlib.Path(__file__).resolve().parent
ROOT = _HERE.parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from cosim.analysis import analyze_log  # noqa: E402

__all__ = [
    "CONFLICT_TOL_S",
    "MISS_TOL_M",
    "TRACK_TOL_M",
    "compare_rows",
    "compare_within_tolerance",
    "largest_differences",
    "main",
    "scenario_of",
]

MISS_TOL_M = 1e-3  # minimum miss distance per target, and the own track at every step
TRACK_TOL_M = 1e-3
CONFLICT_TOL_S = 1e-3  # predicted conflict time


def scenario_of(path: pathlib.Path) -> str:
    """Scenario name of a log file: its name without the ``-<UTC>`` stamp (and ``-<i>``)."""
    return re.sub(r"[-_]\d{8}T\d{6}Z?(-\d+)?$", "", pathlib.Path(path).stem)


def _track(runlog) -> np.ndarray:
    return np.column_stack([runlog.own["x"], runlog.own["y"], runlog.own["z"]])


def _statuses(runlog) -> list:
    return [g.get("status") for g in runlog.guidance]


def _step(runlog) -> float:
    t = np.asarray(runlog.t, float)
    return float(np.median(np.diff(t))) if t.size > 1 else 0.0


def _same_time(a, b, tol: float) -> bool:
    if a is None or b is None:
        return a is None and b is None
    a, b = float(a), float(b)
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return abs(a - b) <= tol


def largest_differences(old_log, new_log) -> dict:
    """The largest differences between two logs of one scenario (what the rule bounds).

    Returns a dict: ``track_m`` and ``track_t_s`` (largest own-position distance and its
    time), ``miss_m`` and ``miss_target`` (largest minimum-miss difference), and
    ``t_miss_s`` (largest difference of the time of minimum miss). nan where the two
    logs cannot be compared (different steps or targets).
    """
    (ra, a), (rb, b) = analyze_log(old_log), analyze_log(new_log)
    out = {"track_m": math.nan, "track_t_s": math.nan, "miss_m": math.nan, "miss_target": ""}
    out["t_miss_s"] = math.nan
    pa, pb = _track(ra), _track(rb)
    if pa.shape == pb.shape and pa.size:
        d = np.sqrt(np.sum((pa - pb) ** 2, axis=1))
        i = int(np.argmax(d))
        out["track_m"], out["track_t_s"] = float(d[i]), float(ra.t[i])
    if [t.name for t in a.targets] == [t.name for t in b.targets] and a.targets:
        dm = [
            abs(x.min_miss_distance_m - y.min_miss_distance_m)
            for x, y in zip(a.targets, b.targets, strict=False)
        ]
        j = int(np.argmax(dm))
        out["miss_m"], out["miss_target"] = float(dm[j]), a.targets[j].name
        out["t_miss_s"] = max(
            abs(x.time_of_min_miss_s - y.time_of_min_miss_s)
            for x, y in zip(a.targets, b.targets, strict=False)
        )
    return out


def compare_within_tolerance(old_log, new_log) -> list[str]:
    """Problems found between two logs of one scenario under the rule above; [] = pass.

    ``old_log`` and ``new_log`` are paths of ``.mcap`` run logs
    (:func:`cosim.analysis.analyze_log` reads them).
    """
    (ra, a), (rb, b) = analyze_log(old_log), analyze_log(new_log)
    problems: list[str] = []
    if a.status != b.status:
        problems.append(f"run status {a.status!r} -> {b.status!r}")
    names_a, names_b = [t.name for t in a.targets], [t.name for t in b.targets]
    if names_a != names_b:
        problems.append(f"targets {names_a} -> {names_b}")
    step = max(_step(ra), _step(rb))
    for x, y in zip(a.targets, b.targets, strict=False):
        dm = abs(x.min_miss_distance_m - y.min_miss_distance_m)
        if not dm <= MISS_TOL_M:
            problems.append(
                f"{x.name}: minimum miss {x.min_miss_distance_m:.6f} -> "
                f"{y.min_miss_distance_m:.6f} m (differs by {dm:.3g} m > {MISS_TOL_M} m)"
            )
        if not _same_time(x.time_of_min_miss_s, y.time_of_min_miss_s, step * (1.0 + 1e-9)):
            problems.append(
                f"{x.name}: time of minimum miss {x.time_of_min_miss_s} -> "
                f"{y.time_of_min_miss_s} s (more than one step, {step} s)"
            )
        if not _same_time(x.predicted_conflict_s, y.predicted_conflict_s, CONFLICT_TOL_S):
            problems.append(
                f"{x.name}: predicted conflict {x.predicted_conflict_s} -> "
                f"{y.predicted_conflict_s} s (more than {CONFLICT_TOL_S} s)"
            )
        if x.intruded != y.intruded:
            problems.append(f"{x.name}: intruded {x.intruded} -> {y.intruded}")
        if x.resolvable != y.resolvable:
            problems.append(f"{x.name}: resolvable {x.resolvable} -> {y.resolvable}")
    pa, pb = _track(ra), _track(rb)
    if pa.shape != pb.shape:
        problems.append(f"own track: {pa.shape[0]} -> {pb.shape[0]} steps")
    elif pa.size:
        d = np.sqrt(np.sum((pa - pb) ** 2, axis=1))
        i = int(np.argmax(d))
        if not d[i] <= TRACK_TOL_M:
            n_bad = int(np.count_nonzero(~(d <= TRACK_TOL_M)))
            problems.append(
                f"own track: {d[i]:.3g} m apart at t = {float(ra.t[i]):.3f} s "
                f"(step {i}; {n_bad} steps beyond {TRACK_TOL_M} m)"
            )
    sa, sb = _statuses(ra), _statuses(rb)
    if sa != sb:
        i = next(
            (k for k, (x, y) in enumerate(zip(sa, sb, strict=False)) if x != y),
            min(len(sa), len(sb)),
        )
        at = ra.guidance[i]["t"] if i < len(ra.guidance) else rb.guidance[i]["t"]
        x = sa[i] if i < len(sa) else "(none)"
        y = sb[i] if i < len(sb) else "(none)"
        problems.append(
            f"/guidance status: first difference at message {i} (t = {at:.3f} s): "
            f"{x!r} -> {y!r} ({len(sa)} and {len(sb)} messages)"
        )
    return problems


def compare_rows(old_rows, new_rows) -> list[str]:
    """`compare_within_tolerance` for study tables (lists of row dicts, same cases).

    Rows are paired by ``case``; per row ``status``, ``intruded`` and ``resolvable``
    must be identical and ``min_miss_m`` within ``MISS_TOL_M``.
    """
    old = {r["case"]: r for r in old_rows}
    new = {r["case"]: r for r in new_rows}
    problems = [
        f"case {c}: only in {'old' if c in old else 'new'}" for c in old.keys() ^ new.keys()
    ]
    for c in sorted(old.keys() & new.keys()):
        x, y = old[c], new[c]
        for key in ("status", "intruded", "resolvable"):
            if x.get(key) != y.get(key):
                problems.append(f"case {c}: {key} {x.get(key)!r} -> {y.get(key)!r}")
        mx, my = x.get("min_miss_m"), y.get("min_miss_m")
        if (mx is None) != (my is None) or (
            mx is not None and not abs(float(mx) - float(my)) <= MISS_TOL_M
        ):
            problems.append(f"case {c}: min_miss_m {mx} -> {my} (more than {MISS_TOL_M} m)")
    return problems


def main(old_dir, new_dir) -> int:
    """Compare the logs of two folders pair by pair; print one verdict per scenario."""
    old = {scenario_of(p): p for p in sorted(pathlib.Path(old_dir).glob("*.mcap"))}
    new = {scenario_of(p): p for p in sorted(pathlib.Path(new_dir).glob("*.mcap"))}
    bad = 0
    for name in sorted(set(old) | set(new)):
        if name not in old or name not in new:
            print(f"{name}: only in {'the old' if name in old else 'the new'} folder")
            bad += 1
            continue
        problems = compare_within_tolerance(old[name], new[name])
        big = largest_differences(old[name], new[name])
        largest = (
            f"largest: own track {big['track_m']:.3g} m at t = {big['track_t_s']:.2f} s, "
            f"minimum miss {big['miss_m']:.3g} m ({big['miss_target']}), "
            f"its time {big['t_miss_s']:.3g} s"
        )
        print(f"{name}: {'OUT OF TOLERANCE' if problems else 'within tolerance'} ({largest})")
        for p in problems:
            print(f"  {p}")
        bad += bool(problems)
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
