"""Whether an encounter's geometry can be resolved at all: the documented criterion.

Used by ``cosim encounters`` and by every run's summary (``targets[].resolvable``).

A geometry is *unresolvable* when no guidance could be expected to keep the own UAV out
of a target's protected region, for one of these reasons (first that applies):

``faster-target``
    the target is not slower than the own UAV: at constant own speed it can always
    catch up (the generator never draws one; the scenario loader refuses them).
``late-detection``
    the lag-limited escape fails: from the first guidance update after the target's
    first report is delivered (``appear_s`` on the data-link sample grid, plus the
    latency, rounded up to the guidance period), starting from the own UAV's state at
    that moment, it flies each of the 8 hardest manoeuvres its lags allow (bank command
    at 0 or +-limit combined with pitch command at 0 or +-limit, held, through the
    first-order lags ``tau_phi``, ``tau_theta``, at constant speed), and every one of
    them comes closer than ``1 + ESCAPE_GUARD`` (1.1) times the margined ellipsoid of
    this target or of another one already known. Detection came later than the time
    needed to turn clear of the region guidance protects, with a 10 % guard; the
    closest normalised radius of the best escape is ``escape_rho`` (compare it with
    ``1.1 * margin``).

A target that manoeuvres (``targets[].manoeuvres``) or follows a recorded track
(``targets[].track``) is judged against its *true* track, not the straight line of its
initial velocity: the escapes must keep out of the region where the target really is.
A manoeuvre is judged from the moment guidance could know it (:func:`manoeuvre_known`:
the second data-link sample after its start, since a turn rate takes two reports, plus
the latency, rounded up to the guidance period): from the own state then, the 8
escapes are flown again against the true tracks; the target is resolvable when the
check passes at its first reaction time and at each of its manoeuvres' moments within
the run. ``straight_resolvable`` is the verdict the scenario's initial velocities alone
give (None for a target that flies straight); a run's summary warns where the two differ.

An encounter is unresolvable when the check fails for any target. In a sweep the own
state at each reaction time is taken from the run itself (:class:`ReactionStates`), so a
target that appears while the UAV is already turning away from another is judged from
where the UAV really was; what guidance does after that moment plays no part. Before a
run (``assess`` without states) each target is checked on its own from the straight
start path: the pairwise criterion, blind to interactions between targets.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from typing import Any

import numpy as np

import guidance
from cosim import regions
from cosim.scenario import Scenario
from cosim.traffic import flies_straight, sampled_entry, true_positions
from plant import model as plant_model

__all__ = [
    "ASSESS_COLUMNS",
    "ESCAPE_GUARD",
    "Assessment",
    "ReactionStates",
    "TargetAssessment",
    "assess",
    "assess_targets",
    "escape_manoeuvres",
    "escape_paths",
    "manoeuvre_known",
    "reaction_time",
    "straight_entry",
    "straight_state",
    "true_entry",
    "true_positions",
]

# The best escape must clear the margined region with this much to spare (relative):
# guidance flies the least deviation that grazes the margined region, not the hardest
# escape, and loses in geometries where even the hardest one barely clears it
# (docs/sweep.md: every such intrusion measured had escape_rho / margin <= 1.09).
ESCAPE_GUARD = 0.1

# Columns the assessment adds to an encounter table (after the labels).
ASSESS_COLUMNS = (
    "resolvable",
    "unresolvable_reason",
    "detect_lead_s",
    "escape_rho",
    "escape_miss_m",
    "resolvable_straight",
)


def _rotation(tgt) -> np.ndarray | None:
    """A target's region orientation (3, 3) for its scenario velocity, None if aligned."""
    rot = regions.rotations([tgt], tgt.velocity[None, :])
    return None if rot is None else rot[0]


def straight_entry(r0: np.ndarray, v_rel: np.ndarray, s: np.ndarray) -> float | None:
    """Entry time of r0 + v_rel t into the ellipsoid with semi-axes s (None if never)."""
    a = float(np.sum((v_rel / s) ** 2))
    b = 2.0 * float(np.sum(r0 * v_rel / s**2))
    c = float(np.sum((r0 / s) ** 2)) - 1.0
    disc = b * b - 4 * a * c
    if a <= 0 or disc <= 0:
        return None
    t1 = (-b - math.sqrt(disc)) / (2 * a)
    t2 = (-b + math.sqrt(disc)) / (2 * a)
    if t2 < 0:
        return None
    return max(t1, 0.0)


@dataclass(frozen=True)
class Assessment:
    """Whether an encounter's geometry can be resolved (module notes)."""

    resolvable: bool
    reason: str  # "" when resolvable, else faster-target | late-detection
    detect_lead_s: float  # min over targets: straight-path entry minus reaction time, s
    escape_rho: float  # min over targets of the best escape's closest normalised radius
    escape_miss_m: float  # min over targets of the best escape's miss distance (true), m
    # the verdict against the targets' initial velocities (straight tracks): differs from
    # ``resolvable`` only where a manoeuvre or a recorded track changed it
    straight_resolvable: bool | None = None

    def as_columns(self) -> dict[str, Any]:
        straight = self.resolvable if self.straight_resolvable is None else self.straight_resolvable
        return {
            "resolvable": self.resolvable,
            "unresolvable_reason": self.reason,
            "detect_lead_s": self.detect_lead_s,
            "escape_rho": self.escape_rho,
            "escape_miss_m": self.escape_miss_m,
            "resolvable_straight": straight,
        }


def _update_after_sample(scn, k: int) -> float | None:
    """The first guidance update that has the data-link sample of step ``k`` (plus the
    latency, rounded up to the guidance period), s; None after the run."""
    k += scn.latency_steps
    g = scn.guidance_every
    k = math.ceil(k / g - 1e-9) * g
    if k > scn.n_steps:
        return None
    return scn.start_s + k * scn.step_s


def manoeuvre_known(scn, target_index: int) -> list[tuple[int, float]]:
    """``(j, t)`` for each manoeuvre ``j`` of the target that guidance could know within
    the run: ``t`` the first guidance update with the second data-link sample at or after
    the manoeuvre's start (a turn rate takes two reports of the turn), plus the latency,
    rounded up to the guidance period, s. (The sensor range is not applied here.)"""
    h, t0, k_dl = scn.step_s, scn.start_s, scn.datalink_every
    out = []
    for j, m in enumerate(scn.targets[target_index].manoeuvres):
        k = math.ceil((m.at_s - t0) / h - 1e-9)
        k = max(0, math.ceil(k / k_dl - 1e-9) * k_dl) + k_dl
        t = _update_after_sample(scn, k)
        if t is not None:
            out.append((j, t))
    return out


def true_entry(scn, target_index: int, semi_axes, dt: float = 0.05) -> float | None:
    """Entry time (s after the start) of the own UAV's straight start path into the
    region ``semi_axes`` around the target's true track (None if never within the run):
    :func:`straight_entry` for a target flying straight; else
    :func:`cosim.traffic.sampled_entry` (every ``dt``, the crossing interpolated)."""
    tgt = scn.targets[target_index]
    s = np.asarray(semi_axes, float)
    if flies_straight(tgt):
        return straight_entry(scn.position - tgt.position, scn.velocity - tgt.velocity, s)
    return sampled_entry(scn, target_index, scn.velocity, s, dt)


def reaction_time(scn, target_index: int) -> float | None:
    """First guidance update that knows the target (straight flight until then), s.

    The first data-link sample at or after ``appear_s`` (and within sensor range along
    the straight paths), plus the latency, rounded up to the guidance period. None if
    the target is never reported within the run.
    """
    h = scn.step_s
    t0 = scn.start_s
    tgt = scn.targets[target_index]
    k_dl = scn.datalink_every
    k = math.ceil((tgt.appear_s - t0) / h - 1e-9)
    k = max(0, math.ceil(k / k_dl - 1e-9) * k_dl)
    if scn.range_m is not None:
        ks = np.arange(k, scn.n_steps + 1, k_dl)
        t = ks * h
        d = (scn.position - tgt.position) + np.outer(t, scn.velocity - tgt.velocity)
        within = np.flatnonzero(np.linalg.norm(d, axis=1) <= scn.range_m)
        if not within.size:
            return None
        k = int(ks[within[0]])
    k += scn.latency_steps
    g = scn.guidance_every
    k = math.ceil(k / g - 1e-9) * g
    if k > scn.n_steps:
        return None
    return t0 + k * h


def escape_manoeuvres(scn) -> np.ndarray:
    """The 8 hardest (bank, pitch) command pairs: 0 or +-limit each, not both 0."""
    out = [
        (b, p)
        for b in (-scn.bank_limit_rad, 0.0, scn.bank_limit_rad)
        for p in (-scn.pitch_limit_rad, 0.0, scn.pitch_limit_rad)
        if (b, p) != (0.0, 0.0)
    ]
    return np.array(out)


def straight_state(scn, t: float) -> np.ndarray:
    """Own state (10,) at ``t`` along the unmodified straight start path."""
    V = scn.speed
    v0 = scn.velocity
    p = scn.position + v0 * (t - scn.start_s)
    psi = math.atan2(v0[1], v0[0])
    theta = math.asin(max(-1.0, min(1.0, v0[2] / V)))
    return np.array([*p, *v0, psi, theta, 0.0, V * math.cos(theta)])


def escape_paths(
    scn, t_react: float, state: np.ndarray | None = None, dt: float = 0.05
) -> tuple[np.ndarray, np.ndarray]:
    """Own positions (M, K, 3) of each escape manoeuvre from ``t_react`` on, and t (K,).

    From ``state`` (the own state ``x, y, z, vx, vy, vz, psi, theta, phi, V_H`` at
    ``t_react``; default: the straight start path) the bank and pitch commands are held
    and flown by the plant's equations (:func:`plant.model.held_paths`: the lags in closed
    form, heading and position trapezoidal on a grid ``dt``), to the end of the run.
    """
    if state is None:
        state = straight_state(scn, t_react)
    t_end = scn.start_s + scn.duration_s
    t = np.arange(t_react, max(t_end, t_react) + 0.5 * dt, dt)
    seed = (*(float(c) for c in state[:3]), float(state[6]), float(state[8]), float(state[7]))
    pos = plant_model.held_paths(
        _own_parameters(scn), seed, escape_manoeuvres(scn), t - t_react, dt
    )
    return pos, t


def _own_parameters(scn) -> plant_model.OwnParameters:
    return plant_model.OwnParameters(
        V=scn.speed, tau_phi=scn.tau_phi_s, tau_theta=scn.tau_theta_s, max_substep=scn.max_substep_s
    )


class ReactionStates:
    """Observer: the own state at each target's reaction time (:func:`reaction_time`)
    and at each moment one of its manoeuvres could be known (:func:`manoeuvre_known`),
    so :func:`assess` can start the escapes from where the UAV really was."""

    reads_guidance = False

    def __init__(self, scn) -> None:
        pending: list[tuple[float, Any]] = [
            (t, i) for i in range(len(scn.targets)) if (t := reaction_time(scn, i)) is not None
        ]
        for i in range(len(scn.targets)):  # the moments each manoeuvre could be known
            pending += [(t, (i, j)) for j, t in manoeuvre_known(scn, i)]
        self.pending = sorted(pending, key=lambda p: p[0])
        # target index -> (t, state) at its reaction time; (target, manoeuvre) -> the
        # same at the moment that manoeuvre could be known
        self.states: dict[Any, tuple[float, np.ndarray]] = {}

    def simulation_initialized(self, ctx) -> None:
        pass

    def steps_complete(self, trace) -> None:
        """A batch observer (the master's compiled loop stays on): the first step at or
        after each reaction time, as a per-step observer would have seen it."""
        n = trace.n
        if not n:
            return
        t = trace.t[:n]
        while self.pending and t[-1] >= self.pending[0][0] - 1e-9:
            t_react, i = self.pending.pop(0)
            j = int(np.argmax(t >= t_react - 1e-9))
            self.states[i] = (float(t[j]), np.array(trace.own[j], dtype=float))

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass


@dataclass(frozen=True)
class TargetAssessment:
    """Whether one target's geometry can be resolved (module notes)."""

    resolvable: bool
    reason: str  # "" when resolvable, else faster-target | late-detection
    detect_lead_s: float  # straight-path entry (margined) minus reaction time, s (inf: none)
    escape_rho: float  # the best escape's closest normalised radius, times the margin
    escape_miss_m: float  # the best escape's miss distance (true regions), m
    # the verdict against the initial velocities alone (None: the target flies straight)
    straight_resolvable: bool | None = None
    judged_from_s: float | None = None  # the moment of the failing (else worst) check, s


def assess_targets(
    scn: Scenario,
    margin: float,
    states: dict[Any, tuple[float, np.ndarray]] | None = None,
    react: list[float | None] | None = None,
) -> list[TargetAssessment]:
    """Per target: can its geometry be resolved for the guidance margin ``margin``?

    At the target's reaction time (``react``, default :func:`reaction_time`; or the time
    in ``states``) the 8 hardest escapes are flown from the own state then (``states``,
    as :class:`ReactionStates` records them; default: the straight start path, checked
    against that target alone) and checked against every target known by then, each
    scaled by ``margin`` and on its true track (:func:`true_positions`); the target is
    resolvable when at least one escape keeps out of all of them with the guard
    ``ESCAPE_GUARD``. A manoeuvring target is checked again from each moment one of its
    manoeuvres could be known (``states[(i, j)]``, else the straight start path), and is
    resolvable when every check passes (module notes). A target whose straight path
    never meets its margined region (along its true track) is resolvable (lead and rho
    infinite).
    """
    V = scn.speed
    n = len(scn.targets)
    speeds = [float(np.linalg.norm(t.velocity)) for t in scn.targets]
    if any(s >= V for s in speeds):  # at constant own speed a target this fast catches up
        nan = math.nan
        return [
            TargetAssessment(s < V, "" if s < V else "faster-target", nan, nan, nan) for s in speeds
        ]
    t_end = scn.start_s + scn.duration_s
    if react is None:
        react = [reaction_time(scn, i) for i in range(n)]
    out = []
    for i, tgt in enumerate(scn.targets):
        straight = flies_straight(tgt)
        v_rel = scn.velocity - tgt.velocity
        r0 = scn.position - tgt.position
        rot = _rotation(tgt)
        if rot is not None:  # the region's own axes (held at the scenario velocity's)
            r0, v_rel = rot.T @ r0, rot.T @ v_rel
        t_straight = straight_entry(r0, v_rel, tgt.semi_axes * margin)
        t_entry = t_straight if straight else true_entry(scn, i, tgt.semi_axes * margin)
        t_i = react[i] if react[i] is not None else t_end
        verdict_straight = None
        if not straight:  # the verdict the initial velocities alone give
            if t_straight is None:
                verdict_straight = True
            else:
                rho_s, _ = _best_escape(scn, margin, i, t_i, react, states, True)
                verdict_straight = rho_s >= margin * (1.0 + ESCAPE_GUARD)
        if t_entry is None:  # the straight path never meets this target's margined region
            out.append(TargetAssessment(True, "", math.inf, math.inf, math.inf, verdict_straight))
            continue
        lead = t_entry + scn.start_s - t_i
        checks = [(t_i, i)]
        if not straight:
            checks += [(t_m, (i, j)) for j, t_m in manoeuvre_known(scn, i) if t_m > t_i]
        worst = None
        for t_c, key in checks:
            rho, miss = _best_escape(scn, margin, i, t_c, react, states, False, key)
            if worst is None or rho < worst[0]:
                worst = (rho, miss, t_c)
        best_rho, miss, t_w = worst
        ok = best_rho >= margin * (1.0 + ESCAPE_GUARD)
        out.append(
            TargetAssessment(
                ok,
                "" if ok else "late-detection",
                lead,
                best_rho,
                miss,
                verdict_straight,
                None if straight else t_w,
            )
        )
    return out


# The last few escapes judged in this thread: a study case's summary and its hook ask
# for the verdict from moments and own states that are nearly always the same (the
# first step guidance knew a target, the data link's schedule). Keyed on everything
# `_best_escape` reads; an entry holds its scenario, so an id is never reused while
# the entry lives.
_ESCAPES = threading.local()
_ESCAPES_KEPT = 16


def _best_escape(scn, margin, i, t_i, react, states, straight_tracks, key=None):
    """The best escape's closest normalised radius (times the margin) and its true miss
    distance, m, flown from ``t_i`` (the own state ``states[key]`` when recorded, else the
    straight start path) against every target known by then; ``straight_tracks``: each
    target at its initial velocity (the verdict of the straight tracks) instead of its
    true track."""
    n = len(scn.targets)
    key = i if key is None else key
    state = None
    if states is not None and key in states:
        t_i, state = states[key]
    if state is None:  # no run: the straight path, this target on its own
        known = [i]
    else:
        known = [j for j in range(n) if react[j] is not None and react[j] <= t_i + 1e-9]
        known = known if i in known else [*known, i]
    memo = _ESCAPES.__dict__.setdefault("entries", {})
    own = None if state is None else np.asarray(state, float).tobytes()
    k = (id(scn), float(margin), float(t_i), own, bool(straight_tracks), tuple(known))
    hit = memo.get(k)
    if hit is not None and hit[0] is scn:
        return hit[1]
    out = _escape_figures(scn, margin, t_i, state, known, straight_tracks)
    if len(memo) >= _ESCAPES_KEPT:
        del memo[next(iter(memo))]  # the oldest
    memo[k] = (scn, out)
    return out


def _escape_figures(scn, margin, t_i, state, known, straight_tracks) -> tuple[float, float]:
    """`_best_escape` for the targets ``known``, flown from ``state`` at ``t_i``."""
    pos, t = escape_paths(scn, t_i, state)
    centres = {}
    for j in known:
        tj = scn.targets[j]
        if straight_tracks or flies_straight(tj):
            centres[j] = tj.position + np.outer(t - scn.start_s, tj.velocity)
        else:
            centres[j] = true_positions(scn, j, t)
    rho = np.full(len(pos), np.inf)  # per escape: closest approach / margin, all known
    for j in known:
        rel = pos - centres[j][None]
        rot = _rotation(scn.targets[j])
        rel = (rel if rot is None else rel @ rot) / (scn.targets[j].semi_axes * margin)
        rho = np.minimum(rho, np.sqrt(np.min(np.sum(rel * rel, axis=-1), axis=1)))
    best = int(np.argmax(rho))
    miss = math.inf
    for j in known:  # miss distance (true ellipsoids) of the best escape
        tj = scn.targets[j]
        d = guidance.miss_near_minimum(pos[best], centres[j], tj.semi_axes, _rotation(tj))
        miss = min(miss, float(np.min(d)))
    return float(rho[best]) * margin, miss


def assess(
    scn: Scenario, margin: float, states: dict[int, tuple[float, np.ndarray]] | None = None
) -> Assessment:
    """Resolvability of a scenario's geometry for the guidance margin ``margin``: every
    target's (:func:`assess_targets`), the worst one's figures."""
    per = assess_targets(scn, margin, states)
    if any(a.reason == "faster-target" for a in per):
        return Assessment(False, "faster-target", math.nan, math.nan, math.nan)
    straight = None
    if any(a.straight_resolvable is not None for a in per):
        straight = all(
            a.resolvable if a.straight_resolvable is None else a.straight_resolvable for a in per
        )
    rho = min((a.escape_rho for a in per), default=math.inf)
    if not math.isfinite(rho):
        return Assessment(True, "", math.inf, math.inf, math.inf, straight)
    miss = min(a.escape_miss_m for a in per)
    lead = min(a.detect_lead_s for a in per)
    ok = rho >= margin * (1.0 + ESCAPE_GUARD)
    return Assessment(ok, "" if ok else "late-detection", lead, rho, miss, straight)
