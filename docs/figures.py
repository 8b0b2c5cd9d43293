"""Regenerate docs/results.md: the paper's two encounters in both guidance modes.

Runs scenarios/pairwise.yaml and scenarios/two_targets.yaml with ``guidance.mode``
exact and paper on the built-in FMU (FMI 2.0), writes each run's figures
(``cosim analyze``) to ``docs/img/<scenario>-<mode>/`` and prints the results table
in Markdown. Run from the repository root: ``python docs/figures.py``.
"""

from __future__ import annotations

import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]

from cosim.analysis import analyze_log, write_figures  # noqa: E402
from cosim.run import run_scenario  # noqa: E402
from cosim.scenario import parse_scenario  # noqa: E402

CASES = [(name, mode) for name in ("pairwise", "two_targets") for mode in ("exact", "paper")]


def main() -> int:
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, mode in CASES:
            path = ROOT / "scenarios" / f"{name}.yaml"
            scn = parse_scenario(
                path.read_text(), origin=str(path), path=path, overrides={"guidance.mode": mode}
            )
            res = run_scenario(scn, log_dir=tmp)
            runlog, again = analyze_log(res.log)
            out = ROOT / "docs" / "img" / f"{name}-{mode}"
            write_figures(runlog, out)
            for tr, ta in zip(res.targets, again.targets, strict=True):
                assert abs(tr.min_miss_distance_m - ta.min_miss_distance_m) < 1e-6, "log disagrees"
                rows.append(
                    f"| {name} | {mode} | {tr.name} | {tr.predicted_conflict_s:.1f} s "
                    f"| {tr.min_miss_distance_m:.1f} m | {tr.time_of_min_miss_s:.1f} s "
                    f"| {'yes' if tr.intruded else 'no'} | {res.path_deviation_m:.0f} m |"
                )
    print(
        "| scenario | mode | target | predicted conflict | min miss distance | at | intruded "
        "| path deviation |"
    )
    print("|---|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
