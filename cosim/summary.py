"""Run results: the summary observer, the frozen result types and their text/JSON forms.

Miss distance is the signed Euclidean distance from the own UAV to the nearest point of
a target's true ellipsoid surface (negative inside), evaluated at every communication
step. Path deviation is the largest distance of the flown path from the nominal straight
line (start point along the nominal direction); with a goal, it and the peak bank
describe the flight up to the goal's capture (the avoidance), and the goal's arrival is
reported on its own.

Per target, ``resolvable`` says whether the geometry could be resolved at all, by the
criterion of :mod:`cosim.lookahead.resolvability` (the one ``cosim encounters`` uses), judged
from where the UAV was at the first guidance update that knew the target. The command
figures read the tracker's output: the peak bank command, its sign reversals outside a
+-2 deg band (chatter), and the time spent with the bank or pitch command at its limit.
"""

from __future__ import annotations

import dataclasses
import json
import math
import time
from dataclasses import asdict, dataclass

import numpy as np

from cosim import regions
from cosim.daa import daa_outcome
from cosim.errors import InputError
from cosim.lookahead.resolvability import assess_targets, manoeuvre_known
from cosim.margins import scenario_warnings
from cosim.observers import RunContext, Trace
from cosim.scenario import Scenario
from guidance.distance import miss_near_minimum

__all__ = [
    "REVERSAL_BAND_DEG",
    "STEP_BYTES",
    "TARGET_STEP_BYTES",
    "RunResult",
    "SummaryObserver",
    "TargetResult",
    "available_memory",
    "check_memory",
    "command_metrics",
    "format_table",
    "miss_near_minimum",
    "outcome_from_arrays",
    "path_deviation",
    "run_result",
    "trajectory_bytes",
]

REVERSAL_BAND_DEG = 2.0  # bank command sign changes count only outside +-this band


@dataclass(frozen=True)
class TargetResult:
    """Outcome for one target."""

    name: str
    predicted_conflict_s: float | None  # entry time along the unmodified straight path
    min_miss_distance_m: float
    time_of_min_miss_s: float
    intruded: bool
    max_intrusion_m: float  # depth of the deepest intrusion, 0 if none
    resolvable: bool | None = None  # could any guidance keep out (cosim.lookahead.resolvability)
    unresolvable_reason: str = ""  # faster-target | late-detection, "" when resolvable
    known_from_s: float | None = None  # first guidance update that knew the target
    # DO-365 (cosim.daa): Phase I well clear lost, for how long, NMAC; the first time at
    # or above each DO-365B alert level (None: never) and the time at each level
    lowc: bool | None = None
    lowc_time_s: float = 0.0
    nmac: bool | None = None
    first_preventive_s: float | None = None
    first_corrective_s: float | None = None
    first_warning_s: float | None = None
    time_preventive_s: float = 0.0
    time_corrective_s: float = 0.0
    time_warning_s: float = 0.0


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
    peak_bank_cmd_deg: float = 0.0  # largest |phi_com| (up to the goal, with one)
    bank_cmd_reversals: int = 0  # sign changes of phi_com outside +-REVERSAL_BAND_DEG
    time_at_limits_s: float = 0.0  # with |phi_com| or |theta_com| at its limit
    goal_reached_s: float | None = None  # first time within ownship.goal_capture_m
    goal_miss_m: float | None = None  # closest distance to the goal
    warnings: tuple[str, ...] = ()  # configurations known to be unsafe (margins)

    def to_dict(self) -> dict:
        """Plain-JSON form (the keys `cosim run --json` writes)."""
        d = asdict(self)
        d["targets"] = [asdict(t) for t in self.targets]
        d["warnings"] = list(self.warnings)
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
    miss: np.ndarray | None = None,
    rotations: np.ndarray | None = None,
) -> tuple[TargetResult, ...]:
    """Per-target outcome from sampled positions (shared by the run and `cosim analyze`).

    ``t`` (K,), ``own_pos`` (K, 3), ``target_pos`` (K, N, 3), ``semi_axes`` (N, 3);
    ``miss`` (K, N): the miss distances, when the caller has them already; ``rotations``
    (K, N, 3, 3): the regions' orientations at each sample (None: aligned with ENU).
    """
    out = []
    for i, name in enumerate(names):
        if miss is not None:
            d = miss[:, i]
        else:
            rot = None if rotations is None else rotations[:, i]
            d = miss_near_minimum(own_pos, target_pos[:, i, :], semi_axes[i], rot)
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


def command_metrics(
    cmd: np.ndarray, bank_limit_rad: float, pitch_limit_rad: float, step_s: float
) -> tuple[float, int, float]:
    """``(peak |phi_com| deg, reversals, time at the limits s)`` of commands (K, 2)."""
    if not len(cmd):
        return 0.0, 0, 0.0
    phi = np.abs(cmd[:, 0])
    big = cmd[np.degrees(phi) > REVERSAL_BAND_DEG, 0]
    reversals = int(np.count_nonzero(np.signbit(big[1:]) != np.signbit(big[:-1])))
    at = (phi >= bank_limit_rad * (1 - 1e-9)) | (np.abs(cmd[:, 1]) >= pitch_limit_rad * (1 - 1e-9))
    return math.degrees(float(np.max(phi))), reversals, float(np.count_nonzero(at)) * step_s


def _first_known(scn: Scenario, known: np.ndarray) -> list[int | None]:
    """Per target: the first row that is a guidance update and knows it (None: never)."""
    out: list[int | None] = []
    g = scn.guidance_every
    for i in range(known.shape[1]):
        rows = np.flatnonzero(known[::g, i])
        out.append(int(rows[0]) * g if rows.size else None)
    return out


def run_result(
    scn: Scenario,
    margin: float,
    names: tuple[str, ...],
    semi_axes: np.ndarray,
    predicted: np.ndarray,
    t: np.ndarray,
    own: np.ndarray,
    target_pos: np.ndarray,
    known: np.ndarray,
    cmd: np.ndarray,
    **rest,
) -> RunResult:
    """The RunResult of a flown trajectory (shared by the run and `cosim analyze`).

    ``t`` (K,), ``own`` (K, 10) as the master's own state, ``target_pos`` (K, N, 3),
    ``known`` (K, N) what guidance knew, ``cmd`` (K, 2) ``phi_com, theta_com`` held over
    each step (the final row's is not flown); ``rest``: status, steps, sim_time_s,
    wall_time_s, realtime_factor, log, error, and optionally ``miss`` (K, N), the miss
    distances when the caller has them (else `miss_near_minimum`), and ``target_vel``
    (K, N, 3), the targets' velocities, for the DO-365 figures (cosim.daa; without it
    they stay None).
    """
    m = len(t)
    pos = own[:, :3]
    miss = rest.pop("miss", None)
    target_vel = rest.pop("target_vel", None)
    rot = None
    if miss is None and regions.any_oriented(scn.targets):
        if target_vel is None:
            raise ValueError("oriented regions need the targets' velocities (target_vel)")
        by_name = {tg.name: tg for tg in scn.targets}
        rot = regions.rotations([by_name[n] for n in names], target_vel)
    targets = (
        outcome_from_arrays(names, t, pos, target_pos, semi_axes, predicted, miss, rot) if m else ()
    )
    if targets and target_vel is not None:
        daa = daa_outcome(t, own, target_pos, target_vel)
        targets = tuple(dataclasses.replace(tr, **d) for tr, d in zip(targets, daa, strict=True))
    manoeuvre_notes: tuple[str, ...] = ()
    if targets:
        rows = _first_known(scn, known)
        react = [None if r is None else float(t[r]) for r in rows]
        states = {i: (float(t[r]), own[r].copy()) for i, r in enumerate(rows) if r is not None}
        for i in range(len(scn.targets)):  # the own state when each manoeuvre could be known
            for j, t_m in manoeuvre_known(scn, i):
                r = int(np.searchsorted(t, t_m - 1e-9))
                if r < m:
                    states[(i, j)] = (float(t[r]), own[r].copy())
        verdicts = assess_targets(scn, margin, states, react)
        manoeuvre_notes = _verdict_warnings(names, verdicts)
        targets = tuple(
            dataclasses.replace(
                tr,
                resolvable=v.resolvable,
                unresolvable_reason=v.reason,
                known_from_s=react[i],
            )
            for i, (tr, v) in enumerate(zip(targets, verdicts, strict=True))
        )
    cut = m
    goal_reached = goal_miss = None
    if scn.goal is not None and m:
        d = np.linalg.norm(pos - scn.goal, axis=1)
        goal_miss = float(np.min(d))
        inside = np.flatnonzero(d <= scn.goal_capture_m)
        if inside.size:
            cut = int(inside[0]) + 1
            goal_reached = float(t[inside[0]])
    flown = cmd[: max(min(cut, m - 1), 0)]
    peak_cmd, reversals, at_limits = command_metrics(
        flown, scn.bank_limit_rad, scn.pitch_limit_rad, scn.step_s
    )
    return RunResult(
        scenario=scn.name,
        targets=targets,
        path_deviation_m=path_deviation(pos[:cut], scn.position, scn.nominal_direction),
        peak_bank_deg=math.degrees(float(np.max(np.abs(own[:cut, 8])))) if m else 0.0,
        peak_bank_cmd_deg=peak_cmd,
        bank_cmd_reversals=reversals,
        time_at_limits_s=at_limits,
        goal_reached_s=goal_reached,
        goal_miss_m=goal_miss,
        warnings=scenario_warnings(scn, margin) + manoeuvre_notes,
        **rest,
    )


def _verdict_warnings(names, verdicts) -> tuple[str, ...]:
    """A warning per target whose manoeuvres (or recorded track) changed its resolvability
    verdict from the one its initial velocity gives."""
    out = []
    for name, v in zip(names, verdicts, strict=True):
        if v.straight_resolvable is None or v.straight_resolvable == v.resolvable:
            continue
        word = {True: "resolvable", False: "unresolvable"}
        when = "" if v.judged_from_s is None else f" (judged from {v.judged_from_s:.2f} s)"
        out.append(
            f"target '{name}': its manoeuvres change the resolvability verdict: "
            f"{word[v.straight_resolvable]} at its initial velocity, "
            f"{word[v.resolvable]} along its true track{when}"
        )
    return tuple(out)


#: Bytes the summary keeps per step (time 8, own state 80, commands 16) and per target
#: and step (position 24, velocity 24 for the DO-365 figures, known 1), in
#: SummaryObserver's arrays; the miss distances are solved at the end, a target at a time.
STEP_BYTES, TARGET_STEP_BYTES = 104, 49


def trajectory_bytes(n_steps: int, n_targets: int) -> int:
    """Memory a run's summary holds at its end (:class:`SummaryObserver`), bytes."""
    return (n_steps + 1) * (STEP_BYTES + TARGET_STEP_BYTES * n_targets)


def available_memory() -> int | None:
    """Bytes this process may still allocate: the system's available memory
    (``MemAvailable``), or less under an address-space limit (``ulimit -v``); None when
    neither can be read."""
    found: list[int] = []
    try:
        with open("/proc/meminfo", encoding="ascii") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    found.append(int(line.split()[1]) * 1024)
    except (OSError, ValueError, IndexError):
        pass
    try:
        import resource

        soft, _ = resource.getrlimit(resource.RLIMIT_AS)
        if soft != resource.RLIM_INFINITY:
            used = 0
            with open("/proc/self/status", encoding="ascii") as f:
                for line in f:
                    if line.startswith("VmSize:"):
                        used = int(line.split()[1]) * 1024
            found.append(max(0, soft - used))
    except (ImportError, OSError, ValueError, IndexError):
        pass
    return min(found) if found else None


def check_memory(scn: Scenario) -> None:
    """Refuse, before anything runs, a run whose trajectory cannot fit in memory
    (:func:`trajectory_bytes` against 90 % of :func:`available_memory`)."""
    need = trajectory_bytes(scn.n_steps, len(scn.targets))
    avail = available_memory()
    if avail is None or need <= 0.9 * avail:
        return
    where = scn.path or scn.name
    raise InputError(
        f"{where}: simulation.duration_s / simulation.step_s: {scn.n_steps:,} steps with "
        f"{len(scn.targets)} target(s) keep about {need / 2**30:.2f} GiB of trajectory in "
        f"memory ({STEP_BYTES} + {TARGET_STEP_BYTES} x targets bytes a step), more than "
        f"the {avail / 2**30:.2f} GiB this process can use; shorten the run, take a longer "
        "step, or fly fewer targets"
    )


class SummaryObserver:
    """Keeps the trajectory in preallocated arrays and computes the RunResult at the end."""

    reads_guidance = False

    def __init__(self) -> None:
        self.result: RunResult | None = None
        self.log_path: str | None = None

    def simulation_initialized(self, ctx: RunContext) -> None:
        scn = ctx.scenario
        n = scn.n_steps + 1
        self.ctx = ctx
        self.t = np.empty(n)
        self.own = np.empty((n, 10))
        self.tgt = np.empty((n, len(scn.targets), 3))
        self.tgv = np.empty((n, len(scn.targets), 3))
        self.known = np.zeros((n, len(scn.targets)), bool)
        self.cmd = np.zeros((n, 2))
        self.count = 0
        self._wall0 = time.perf_counter()

    def steps_complete(self, trace: Trace) -> None:
        i, m = self.count, trace.n
        j = i + m
        self.t[i:j] = trace.t[:m]
        self.own[i:j] = trace.own[:m]
        self.tgt[i:j] = trace.targets[:m, :, :3]
        self.tgv[i:j] = trace.targets[:m, :, 3:6]
        self.known[i:j] = trace.known[:m]
        self.cmd[i:j] = trace.cmd[:m]
        self.count = j

    def simulation_finished(self, status: str, error: str | None) -> None:
        wall = time.perf_counter() - self._wall0
        ctx = self.ctx
        m = self.count
        t = self.t[:m]
        sim_time = float(t[-1] - t[0]) if m else 0.0
        self.result = run_result(
            ctx.scenario,
            ctx.margin,
            ctx.target_names,
            ctx.semi_axes,
            ctx.predicted_entry_s,
            t,
            self.own[:m],
            self.tgt[:m],
            self.known[:m],
            self.cmd[:m],
            target_vel=self.tgv[:m],
            status=status,
            steps=max(m - 1, 0),
            sim_time_s=sim_time,
            wall_time_s=wall,
            realtime_factor=sim_time / wall if wall > 0 else math.inf,
            log=self.log_path,
            error=error,
        )
        if (
            ctx.notes
        ):  # e.g. the look-ahead flown on the model, not the plant (cosim.lookahead.verify)
            warnings = self.result.warnings + tuple(ctx.notes)
            self.result = dataclasses.replace(self.result, warnings=warnings)


def format_table(res: RunResult) -> str:
    """The terminal summary of a run."""
    lines = [f"{res.scenario}: {res.status}" + (f" ({res.error})" if res.error else "")]
    header = (
        f"{'target':<12} {'conflict@':>10} {'min miss':>11} {'at':>9} {'intruded':>9} "
        f"{'resolvable':>11}"
    )
    lines.append(header)
    lines.append("-" * len(header))
    for tr in res.targets:
        pred = "-" if tr.predicted_conflict_s is None else f"{tr.predicted_conflict_s:.1f} s"
        lines.append(
            f"{tr.name:<12} {pred:>10} {tr.min_miss_distance_m:>9.1f} m "
            f"{tr.time_of_min_miss_s:>7.2f} s {'YES' if tr.intruded else 'no':>9} "
            f"{_verdict(tr):>11}"
        )
    lines.append(
        f"path deviation {res.path_deviation_m:.1f} m, peak bank {res.peak_bank_deg:.1f} deg, "
        f"{res.steps} steps, {res.sim_time_s:.1f} s simulated in {res.wall_time_s:.2f} s "
        f"(real-time factor {res.realtime_factor:.0f})"
    )
    lines.append(
        f"bank command: peak {res.peak_bank_cmd_deg:.1f} deg, {res.bank_cmd_reversals} "
        f"reversal(s), {res.time_at_limits_s:.2f} s at the bank or pitch limit"
    )
    if res.goal_miss_m is not None:
        lines.append(
            "goal: "
            + (
                f"reached at {res.goal_reached_s:.2f} s"
                if res.goal_reached_s is not None
                else "not reached"
            )
            + f", closest {res.goal_miss_m:.1f} m"
        )
    daa_line = _daa_line(res.targets)
    if daa_line:
        lines.append(daa_line)
    lines.extend(f"warning: {w}" for w in res.warnings)
    if res.log:
        lines.append(f"log: {res.log}")
    return "\n".join(lines)


def _daa_line(targets: tuple[TargetResult, ...]) -> str:
    """The DO-365 line: loss of well clear per target and the first time of each alert."""
    if not targets or any(tr.lowc is None for tr in targets):
        return ""
    lost = [f"{tr.name} {tr.lowc_time_s:.1f} s" for tr in targets if tr.lowc]
    first = []
    for level in ("preventive", "corrective", "warning"):
        times = [getattr(tr, f"first_{level}_s") for tr in targets]
        times = [x for x in times if x is not None]
        first.append(f"{level} {min(times):.1f} s" if times else f"{level} -")
    nmac = [tr.name for tr in targets if tr.nmac]
    return (
        "well clear (DO-365): "
        + (f"lost with {', '.join(lost)}" if lost else "kept")
        + f"; first alert: {', '.join(first)}"
        + (f"; NMAC with {', '.join(nmac)}" if nmac else "")
    )


def _verdict(tr: TargetResult) -> str:
    if tr.resolvable is None:
        return "-"
    return "yes" if tr.resolvable else f"NO ({tr.unresolvable_reason})"
