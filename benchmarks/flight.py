"""How the controller flies: per scenario, the bank command against the bank flown.

Runs every scenario in ``scenarios/`` and the flight regression geometries in
``tests/cosim/flight/`` on the built-in FMU and reads each log's ``/control`` topic:

    peak |phi_com|, peak |phi|   deg, the largest bank commanded and flown
    ratio                        peak |phi_com| / peak |phi| (a command spike shows here)
    reversals                    sign changes of phi_com outside a +-2 deg band (chatter)
    at limits                    s with the bank or the pitch command at its limit
    min miss, resolvable         the closest approach to any target, m, and the verdict

    python benchmarks/flight.py [--out DIR]

Not a test: it prints the table (docs/flight.md's table is this output).
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from cosim.log.reader import read_log  # noqa: E402
from cosim.run import run_scenario  # noqa: E402
from cosim.scenario import load_scenario  # noqa: E402
from cosim.summary import command_metrics  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=None, help="log folder")
    args = parser.parse_args(argv)
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="flight-"))
    paths = sorted((ROOT / "scenarios").glob("*.yaml"))
    paths += sorted((ROOT / "tests" / "cosim" / "flight").glob("*.yaml"))
    head = (
        f"{'scenario':<22} {'peak cmd':>9} {'peak phi':>9} {'ratio':>6} {'reversals':>10} "
        f"{'at limits':>10} {'min miss':>9} {'resolvable':>10}"
    )
    print(head)
    print("-" * len(head))
    for path in paths:
        scn = load_scenario(path)
        res = run_scenario(scn, log_dir=out)
        log = read_log(res.log)
        c = log.control
        cmd = np.column_stack([c["phi_com"], c["theta_com"]])[:-1]
        peak_cmd, reversals, at_limits = command_metrics(
            cmd, scn.bank_limit_rad, scn.pitch_limit_rad, scn.step_s
        )
        peak_phi = math.degrees(float(np.max(np.abs(c["phi"]))))
        ratio = peak_cmd / peak_phi if peak_phi > 0.05 else math.nan
        miss = min((t.min_miss_distance_m for t in res.targets), default=math.nan)
        verdict = "yes" if all(t.resolvable for t in res.targets) else "NO"
        print(
            f"{scn.name:<22} {peak_cmd:>7.1f} d {peak_phi:>7.1f} d {ratio:>6.2f} "
            f"{reversals:>10d} {at_limits:>8.2f} s {miss:>7.1f} m {verdict:>10}"
        )
    print(f"\nlogs: {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
