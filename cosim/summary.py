"""Run results: the summary observer, the frozen result types and their text/JSON forms.

Miss distance is the signed Euclidean distance from the own UAV to the nearest point of
a target's true ellipsoid surface (negative inside), evaluated at every communication
step. Path deviation is the largest distance of the flown path from the nominal straight
line (start point along the nominal direction).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass

import numpy as np

import guidance
from cosim.observers import RunContext, Trace

__all__ = [
    "RunResult",
    "SummaryObserver",
    "TargetResult",
    "format_table",
    "outcome_from_arrays",
    "path_deviation",
]


@dataclass(frozen=True)
class TargetResult:
    """Outcome for one target."""

    name: str
    predicted_conflict_s: float | None  # entry time along the unmodified straight path
    min_miss_distance_m: float
    time_of_min_miss_s: float
    intruded: bool
    max_intrusion_m: float  # depth of the deepest intrusion, 0 if none


@dataclass(frozen=True)
class RunResult:
    """Outcome of one run."""

    scenario: str
    status: str  # complete | interrupted | failed
    targets: tuple[TargetResult, ...]
    path_deviation_m: float
    peak_bank_deg: float
    steps: int
    sim_time_s: float
    wall_time_s: float
    realtime_factor: float
    log: str | None = None
    error: str | None = None

    def to_dict(self) -> dict:
        """Plain-JSON form (the keys `cosim run --json` writes)."""
        d = asdict(self)
        d["targets"] = [asdict(t) for t in self.targets]
        return d

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, allow_nan=False)


def outcome_from_arrays(
    names: tuple[str, ...],
    t: np.ndarray,
    own_pos: np.ndarray,
    target_pos: np.ndarray,
    semi_axes: np.ndarray,
    predicted: np.ndarray,
) -> tuple[TargetResult, ...]:
    """Per-target outcome from sampled positions (shared by the run and `cosim analyze`).

    ``t`` (K,), ``own_pos`` (K, 3), ``target_pos`` (K, N, 3), ``semi_axes`` (N, 3).
    """
    out = []
    for i, name in enumerate(names):
        d = guidance.miss_distance(own_pos, target_pos[:, i, :], semi_axes[i])
        j = int(np.argmin(d))
        pred = float(predicted[i]) if np.isfinite(predicted[i]) else None
        out.append(
            TargetResult(
                name=name,
                predicted_conflict_s=pred,
                min_miss_distance_m=float(d[j]),
                time_of_min_miss_s=float(t[j]),
                intruded=bool(d[j] < 0),
                max_intrusion_m=float(max(0.0, -d[j])),
            )
        )
    return tuple(out)


def path_deviation(own_pos: np.ndarray, start: np.ndarray, nominal: np.ndarray) -> float:
    """Largest distance of ``own_pos`` (K, 3) from the line ``start + s * nominal``."""
    rel = own_pos - start
    along = rel @ nominal
    perp = rel - along[:, None] * nominal
    return float(np.max(np.linalg.norm(perp, axis=1))) if len(rel) else 0.0


class SummaryObserver:
    """Keeps the trajectory in preallocated arrays and computes the RunResult at the end."""

    def __init__(self) -> None:
        self.result: RunResult | None = None
        self.log_path: str | None = None

    def simulation_initialized(self, ctx: RunContext) -> None:
        scn = ctx.scenario
        n = scn.n_steps + 1
        self.ctx = ctx
        self.t = np.empty(n)
        self.own = np.empty((n, 3))
        self.tgt = np.empty((n, len(scn.targets), 3))
        self.phi = np.empty(n)
        self.count = 0
        import time

        self._wall0 = time.perf_counter()

    def steps_complete(self, trace: Trace) -> None:
        i, m = self.count, trace.n
        j = i + m
        self.t[i:j] = trace.t[:m]
        self.own[i:j] = trace.own[:m, :3]
        self.tgt[i:j] = trace.targets[:m, :, :3]
        self.phi[i:j] = trace.own[:m, 8]
        self.count = j

    def simulation_finished(self, status: str, error: str | None) -> None:
        import time

        wall = time.perf_counter() - self._wall0
        scn = self.ctx.scenario
        m = self.count
        t, own, tgt = self.t[:m], self.own[:m], self.tgt[:m]
        targets = ()
        if m:
            targets = outcome_from_arrays(
                self.ctx.target_names, t, own, tgt, self.ctx.semi_axes, self.ctx.predicted_entry_s
            )
        sim_time = float(t[-1] - t[0]) if m else 0.0
        self.result = RunResult(
            scenario=scn.name,
            status=status,
            targets=targets,
            path_deviation_m=path_deviation(own, scn.position, scn.nominal_direction),
            peak_bank_deg=math.degrees(float(np.max(np.abs(self.phi[:m])))) if m else 0.0,
            steps=max(m - 1, 0),
            sim_time_s=sim_time,
            wall_time_s=wall,
            realtime_factor=sim_time / wall if wall > 0 else math.inf,
            log=self.log_path,
            error=error,
        )


def format_table(res: RunResult) -> str:
    """The terminal summary of a run."""
    lines = [f"{res.scenario}: {res.status}" + (f" ({res.error})" if res.error else "")]
    header = f"{'target':<12} {'conflict@':>10} {'min miss':>11} {'at':>9} {'intruded':>9}"
    lines.append(header)
    lines.append("-" * len(header))
    for tr in res.targets:
        pred = "-" if tr.predicted_conflict_s is None else f"{tr.predicted_conflict_s:.1f} s"
        lines.append(
            f"{tr.name:<12} {pred:>10} {tr.min_miss_distance_m:>9.1f} m "
            f"{tr.time_of_min_miss_s:>7.2f} s {'YES' if tr.intruded else 'no':>9}"
        )
    lines.append(
        f"path deviation {res.path_deviation_m:.1f} m, peak bank {res.peak_bank_deg:.1f} deg, "
        f"{res.steps} steps, {res.sim_time_s:.1f} s simulated in {res.wall_time_s:.2f} s "
        f"(real-time factor {res.realtime_factor:.0f})"
    )
    if res.log:
        lines.append(f"log: {res.log}")
    return "\n".join(lines)
