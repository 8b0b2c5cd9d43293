"""Seeded Monte Carlo encounters, and whether their geometry can be resolved at all.

Generation
----------
An encounter is built around a chosen closest point of approach (CPA) and projected back
in time. For each target: the own UAV flies straight and level at speed ``V`` on a
random heading and passes its CPA point at ``t_cpa``; the target's velocity is drawn for
the kind (below); the relative position at the CPA is ``r_cpa = rho * R(e) * e``, ``e``
a random unit vector perpendicular to the relative velocity, ``R(e)`` the radius of the
target's ellipsoid along ``e`` and ``rho`` in ``[0, rho_max)``, so the straight paths
always conflict (``rho < 1``: the CPA is inside the ellipsoid). Both are then moved back
by ``t_cpa`` along their velocities to give the start state. The target is reported by
the data link from ``appear_s = t_entry - lead`` on (``t_entry`` the entry time along
the straight paths, ``lead`` drawn from ``lead_s``; never before the start), which is
what makes some geometries late.

=============  ==========================================================================
kind           target velocity (``k = |v_t| / V``)
=============  ==========================================================================
head-on        opposite the own heading +- 15 deg, level +- 3 deg, k in [0.3, 0.9]
crossing       own heading +- 30..150 deg (either side), level +- 3 deg, k in [0.3, 0.9]
overtaking     own heading +- 20 deg, level, k in [0.2, 0.6] (the own UAV catches up)
vertical       any heading, climbing or descending at 25..60 deg, k in [0.3, 0.9]
multi          2 to 4 targets, each of a random kind above, CPAs within +-8 s
=============  ==========================================================================

Every other scenario key keeps its default (README.md) unless set by the sweep
(``--set``/``--vary``): tau 0.5 s, bank limit 60 deg, pitch limit 45 deg, exact
guidance at 10 Hz, an ideal data link. The margin defaults to ``auto``
(:mod:`cosim.margins`). Encounter ``i`` of seed ``S`` is drawn from
``numpy.random.default_rng([S, i])``: the same whatever ``n`` is.

Resolvability (the documented criterion)
----------------------------------------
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

An encounter is unresolvable when the check fails for any target. In a sweep the own
state at each reaction time is taken from the run itself (:class:`ReactionStates`), so a
target that appears while the UAV is already turning away from another is judged from
where the UAV really was; what guidance does after that moment plays no part. Before a
run (``assess`` without states) each target is checked on its own from the straight
start path: the pairwise criterion, blind to interactions between targets.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from cosim.errors import InputError

G = 9.80665  # m/s^2, the plant's gravity

# The best escape must clear the margined region with this much to spare (relative):
# guidance flies the least deviation that grazes the margined region, not the hardest
# escape, and loses in geometries where even the hardest one barely clears it
# (docs/sweep.md: every such intrusion measured had escape_rho / margin <= 1.09).
ESCAPE_GUARD = 0.1

PAIR_KINDS = ("head-on", "crossing", "overtaking", "vertical")
KINDS = (*PAIR_KINDS, "multi")

# Columns the assessment adds to an encounter table (after the labels).
ASSESS_COLUMNS = (
    "resolvable",
    "unresolvable_reason",
    "detect_lead_s",
    "escape_rho",
    "escape_miss_m",
)
# Label columns of an encounter table (before any varied keys).
LABEL_COLUMNS = (
    "encounter",
    "kind",
    "n_targets",
    "own_speed_mps",
    "closing_speed_mps",
    "min_semi_axis_m",
    "cpa_rho",
    "t_cpa_s",
    "lead_s",
)


def parse_kinds(text: str | Sequence[str]) -> tuple[str, ...]:
    """``head-on,crossing`` or ``mixed`` (all five) -> a tuple of kinds; checked."""
    items = text.split(",") if isinstance(text, str) else list(text)
    out: list[str] = []
    for item in items:
        item = item.strip()
        if item in ("mixed", "all"):
            out.extend(k for k in KINDS if k not in out)
        elif item in KINDS:
            if item not in out:
                out.append(item)
        else:
            import difflib

            close = difflib.get_close_matches(item, [*KINDS, "mixed"], n=1)
            hint = f"; did you mean '{close[0]}'?" if close else ""
            raise InputError(
                f"--kind {item!r}: unknown encounter kind{hint} "
                f"(accepted: {', '.join(KINDS)}, mixed, or a comma-separated list)"
            )
    if not out:
        raise InputError("--kind: give at least one kind")
    return tuple(out)


# --------------------------------------------------------------------------- generation


@dataclass(frozen=True)
class EncounterConfig:
    """What the generator draws from (ranges are uniform, [low, high])."""

    duration_s: float = 120.0
    step_s: float = 0.02
    speed_mps: tuple[float, float] = (60.0, 150.0)
    semi_axis_m: tuple[float, float] = (150.0, 600.0)  # horizontal semi-axis a
    cpa_fraction: tuple[float, float] = (0.45, 0.7)  # t_cpa / duration
    rho_max: float = 0.9
    lead_s: tuple[float, float] = (2.0, 45.0)  # detection before the straight-path entry
    altitude_m: float = 3000.0

    def check(self) -> None:
        for name in ("speed_mps", "semi_axis_m", "cpa_fraction", "lead_s"):
            lo, hi = getattr(self, name)
            if not (0 <= lo <= hi and math.isfinite(hi)):
                raise InputError(f"encounters: {name} must be 0 <= low <= high, got {lo}, {hi}")
        for name in ("speed_mps", "semi_axis_m"):
            if not getattr(self, name)[0] > 0:
                raise InputError(f"encounters: {name} must be > 0, got {getattr(self, name)}")
        if not 0 <= self.rho_max < 1:
            raise InputError(f"encounters: rho_max must be in [0, 1), got {self.rho_max}")
        if not self.cpa_fraction[1] < 1:
            raise InputError("encounters: cpa_fraction must stay below 1 (the CPA inside the run)")


@dataclass(frozen=True)
class Encounter:
    """One generated encounter: its scenario mapping and what it was drawn from."""

    index: int
    kind: str
    scenario: dict[str, Any]
    labels: dict[str, Any]


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _heading_vec(psi: float, gamma: float = 0.0) -> np.ndarray:
    return np.array(
        [math.cos(gamma) * math.cos(psi), math.cos(gamma) * math.sin(psi), math.sin(gamma)]
    )


def _target_velocity(kind: str, rng: np.random.Generator, psi: float, V: float) -> np.ndarray:
    deg = math.radians
    if kind == "head-on":
        k = rng.uniform(0.3, 0.9)
        return (
            k * V * _heading_vec(psi + math.pi + deg(rng.uniform(-15, 15)), deg(rng.uniform(-3, 3)))
        )
    if kind == "crossing":
        k = rng.uniform(0.3, 0.9)
        side = 1.0 if rng.random() < 0.5 else -1.0
        rel = side * deg(rng.uniform(30, 150))
        return k * V * _heading_vec(psi + rel, deg(rng.uniform(-3, 3)))
    if kind == "overtaking":
        k = rng.uniform(0.2, 0.6)
        return k * V * _heading_vec(psi + deg(rng.uniform(-20, 20)))
    if kind == "vertical":
        k = rng.uniform(0.3, 0.9)
        sign = 1.0 if rng.random() < 0.5 else -1.0
        return k * V * _heading_vec(rng.uniform(0, 2 * math.pi), sign * deg(rng.uniform(25, 60)))
    raise ValueError(kind)  # pragma: no cover


def _ellipsoid_radius(e: np.ndarray, s: np.ndarray) -> float:
    """Distance from the centre to the surface along unit vector ``e``."""
    return 1.0 / math.sqrt(float(np.sum((e / s) ** 2)))


def _straight_entry(r0: np.ndarray, v_rel: np.ndarray, s: np.ndarray) -> float | None:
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


def generate(
    kind: str, index: int, seed: int, cfg: EncounterConfig = EncounterConfig()
) -> Encounter:
    """Encounter ``index`` of ``seed``, of ``kind`` (module notes); deterministic."""
    if kind not in KINDS:
        raise InputError(f"unknown encounter kind {kind!r} (accepted: {', '.join(KINDS)})")
    rng = np.random.default_rng([int(seed), int(index)])
    T = cfg.duration_s
    V = rng.uniform(*cfg.speed_mps)
    psi = rng.uniform(0, 2 * math.pi)
    u = _heading_vec(psi)
    own0 = np.array([0.0, 0.0, cfg.altitude_m])  # shifted below so the CPA point is near 0
    t_cpa0 = rng.uniform(*cfg.cpa_fraction) * T
    n_targets = int(rng.integers(2, 5)) if kind == "multi" else 1
    targets = []
    rhos, cpas, leads, closing, axes_min = [], [], [], [], []
    for j in range(n_targets):
        tkind = PAIR_KINDS[int(rng.integers(0, 4))] if kind == "multi" else kind
        t_cpa = t_cpa0 + (rng.uniform(-8, 8) if j else 0.0)
        for _attempt in range(100):
            v_t = _target_velocity(tkind, rng, psi, V)
            a = rng.uniform(*cfg.semi_axis_m)
            s = np.array([a, a * rng.uniform(0.7, 1.0), a * rng.uniform(0.3, 0.7)])
            v_rel = V * u - v_t  # d/dt (p_own - p_t)
            w = rng.normal(size=3)
            w -= (w @ v_rel) / (v_rel @ v_rel) * v_rel
            e = _unit(w)
            rho = rng.uniform(0.0, cfg.rho_max)
            r_cpa = rho * _ellipsoid_radius(e, s) * e
            r0 = r_cpa - v_rel * t_cpa  # p_own(0) - p_t(0)
            if float(np.sum((r0 / s) ** 2)) < 1.5**2:
                continue  # too slow a closure to start outside: draw again
            t_entry = _straight_entry(r0, v_rel, s)
            if t_entry is None or t_entry < 5.0:
                continue
            break
        else:  # pragma: no cover (ranges that never fit)
            raise InputError(f"encounter {index}: cannot place target {j + 1} in 100 draws")
        lead = rng.uniform(*cfg.lead_s)
        appear = max(0.0, t_entry - lead)
        appear = math.floor(appear / cfg.step_s) * cfg.step_s  # on the step grid
        p_own_cpa = own0 + V * u * t_cpa
        p_t_cpa = p_own_cpa - r_cpa
        p_t0 = p_t_cpa - v_t * t_cpa
        targets.append(
            {
                "name": f"t{j + 1}",
                "position_m": [round(float(x), 6) for x in p_t0],
                "velocity_mps": [round(float(x), 9) for x in v_t],
                "semi_axes_m": [round(float(x), 6) for x in s],
                "appear_s": round(appear, 9),
            }
        )
        rhos.append(rho)
        cpas.append(t_cpa)
        leads.append(t_entry - appear)
        closing.append(float(np.linalg.norm(v_rel)))
        axes_min.append(float(s.min()))
    scenario = {
        "name": f"enc-{kind}-{index:05d}",
        "description": f"generated {kind} encounter {index}, seed {seed}",
        "ownship": {
            "position_m": [float(x) for x in own0],
            "velocity_mps": [round(float(x), 9) for x in V * u],
        },
        "targets": targets,
        "guidance": {"margin": "auto"},
        "simulation": {"step_s": cfg.step_s, "duration_s": cfg.duration_s},
        "log": {"mcap": False},
    }
    labels = {
        "encounter": index,
        "kind": kind,
        "n_targets": n_targets,
        "own_speed_mps": round(V, 3),
        "closing_speed_mps": round(max(closing), 3),
        "min_semi_axis_m": round(min(axes_min), 3),
        "cpa_rho": round(min(rhos), 4),
        "t_cpa_s": round(t_cpa0, 3),
        "lead_s": round(min(leads), 3),
    }
    return Encounter(index=index, kind=kind, scenario=scenario, labels=labels)


def generate_many(
    kinds: Sequence[str], n: int, seed: int, cfg: EncounterConfig = EncounterConfig()
) -> list[Encounter]:
    """``n`` encounters; with several kinds, encounter ``i`` is of ``kinds[i % len]``."""
    if n < 1:
        raise InputError(f"--n must be >= 1, got {n}")
    cfg.check()
    return [generate(kinds[i % len(kinds)], i, seed, cfg) for i in range(n)]


# --------------------------------------------------------------------------- assessment


@dataclass(frozen=True)
class Assessment:
    """Whether an encounter's geometry can be resolved (module notes)."""

    resolvable: bool
    reason: str  # "" when resolvable, else faster-target | late-detection
    detect_lead_s: float  # min over targets: straight-path entry minus reaction time, s
    escape_rho: float  # min over targets of the best escape's closest normalised radius
    escape_miss_m: float  # min over targets of the best escape's miss distance (true), m

    def as_columns(self) -> dict[str, Any]:
        return {
            "resolvable": self.resolvable,
            "unresolvable_reason": self.reason,
            "detect_lead_s": self.detect_lead_s,
            "escape_rho": self.escape_rho,
            "escape_miss_m": self.escape_miss_m,
        }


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
    and followed through the first-order lags (closed form), the heading integrated from
    ``psi' = g tan(phi) / (V cos(theta))`` and the position from the velocity
    (trapezoidal, ``dt``), at constant speed V, to the end of the run.
    """
    V = scn.speed
    if state is None:
        state = straight_state(scn, t_react)
    p0 = np.asarray(state[:3], float)
    psi0, theta0, phi0 = float(state[6]), float(state[7]), float(state[8])
    t_end = scn.start_s + scn.duration_s
    t = np.arange(t_react, max(t_end, t_react) + 0.5 * dt, dt)
    cmds = escape_manoeuvres(scn)
    since = (t - t_react)[None, :]  # (1, K) time since the commands
    phi_c = cmds[:, 0:1]
    th_c = cmds[:, 1:2]
    phi = phi_c + (phi0 - phi_c) * np.exp(-since / scn.tau_phi_s)
    theta = th_c + (theta0 - th_c) * np.exp(-since / scn.tau_theta_s)
    clamp = math.radians(85.0)
    psi_dot = G * np.tan(np.clip(phi, -clamp, clamp)) / (V * np.cos(theta))
    psi = psi0 + np.concatenate(
        [np.zeros((len(cmds), 1)), np.cumsum(0.5 * (psi_dot[:, 1:] + psi_dot[:, :-1]) * dt, 1)],
        axis=1,
    )
    vel = V * np.stack(
        [np.cos(theta) * np.cos(psi), np.cos(theta) * np.sin(psi), np.sin(theta)], axis=-1
    )
    steps = 0.5 * (vel[:, 1:] + vel[:, :-1]) * dt
    pos = p0 + np.concatenate([np.zeros((len(cmds), 1, 3)), np.cumsum(steps, axis=1)], axis=1)
    return pos, t


class ReactionStates:
    """Observer: the own state at each target's reaction time (:func:`reaction_time`),
    so :func:`assess` can start the escapes from where the UAV really was."""

    def __init__(self, scn) -> None:
        self.pending = sorted(
            (t, i) for i in range(len(scn.targets)) if (t := reaction_time(scn, i)) is not None
        )
        self.states: dict[int, tuple[float, np.ndarray]] = {}

    def simulation_initialized(self, ctx) -> None:
        pass

    def step_complete(self, rec) -> None:
        while self.pending and rec.t >= self.pending[0][0] - 1e-9:
            _, i = self.pending.pop(0)
            self.states[i] = (float(rec.t), np.array(rec.own, dtype=float))

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass


def assess(
    scn, margin: float, states: dict[int, tuple[float, np.ndarray]] | None = None
) -> Assessment:
    """Resolvability of a scenario's geometry for the guidance margin ``margin``.

    For each target, at its reaction time, the 8 hardest escapes are flown from the own
    state then (``states`` from :class:`ReactionStates` after a run; default: the
    straight start path, checked against that target alone) and checked against every
    target known by then, each scaled by ``margin``; the target's geometry is resolvable
    when at least one escape keeps out of all of them (module notes).
    """
    import guidance

    V = scn.speed
    if any(float(np.linalg.norm(t.velocity)) >= V for t in scn.targets):
        return Assessment(False, "faster-target", math.nan, math.nan, math.nan)
    n = len(scn.targets)
    t_end = scn.start_s + scn.duration_s
    react = [reaction_time(scn, i) for i in range(n)]
    worst_rho, worst_miss, worst_lead = math.inf, math.inf, math.inf
    for i, tgt in enumerate(scn.targets):
        v_rel = scn.velocity - tgt.velocity
        r0 = scn.position - tgt.position
        t_entry = _straight_entry(r0, v_rel, tgt.semi_axes * margin)
        if t_entry is None:
            continue  # the straight path never meets this target's margined region
        t_i = react[i] if react[i] is not None else t_end
        worst_lead = min(worst_lead, t_entry + scn.start_s - t_i)
        state = None
        if states is not None and i in states:
            t_i, state = states[i]
        pos, t = escape_paths(scn, t_i, state)
        if state is None:  # no run: the straight path, this target on its own
            known = [i]
        else:
            known = [j for j in range(n) if react[j] is not None and react[j] <= t_i + 1e-9]
            known = known if i in known else [*known, i]
        rho = np.full(len(pos), np.inf)  # per escape: closest approach / margin, all known
        for j in known:
            tj = scn.targets[j]
            centre = tj.position + np.outer(t - scn.start_s, tj.velocity)
            rel = (pos - centre[None]) / (tj.semi_axes * margin)
            rho = np.minimum(rho, np.sqrt(np.min(np.sum(rel * rel, axis=-1), axis=1)))
        best = int(np.argmax(rho))
        worst_rho = min(worst_rho, float(rho[best]) * margin)
        for j in known:  # miss distance (true ellipsoids) of the best escape
            tj = scn.targets[j]
            centre = tj.position + np.outer(t - scn.start_s, tj.velocity)
            d = guidance.miss_distance(pos[best], centre, tj.semi_axes)
            worst_miss = min(worst_miss, float(np.min(d)))
    if not math.isfinite(worst_rho):
        return Assessment(True, "", math.inf, math.inf, math.inf)
    ok = worst_rho >= margin * (1.0 + ESCAPE_GUARD)
    return Assessment(ok, "" if ok else "late-detection", worst_lead, worst_rho, worst_miss)


# --------------------------------------------------------------------------- metrics


def summarize(rows: Sequence[dict[str, Any]], group_by: Sequence[str] = ()) -> list[dict]:
    """Monte Carlo metrics of an encounter table, overall or per group of label values.

    Per group: cases, runs that completed (ok), resolvable share, unresolvable share (and
    per reason), intrusion rate over all ok runs and over the resolvable ones, and the
    clearance distribution (min miss distance over the targets, m): min, 5 %, median,
    95 %, max.
    """
    groups: dict[tuple, list[dict[str, Any]]] = {}
    for r in rows:
        groups.setdefault(tuple(r.get(k) for k in group_by), []).append(r)
    out = []
    for key, rs in sorted(groups.items(), key=lambda kv: str(kv[0])):
        ok = [r for r in rs if r.get("status") == "ok"]
        res = [r for r in ok if r.get("resolvable") is True]
        unres = [r for r in ok if r.get("resolvable") is False]
        clear = np.array([float(r["min_miss_m"]) for r in ok if r.get("min_miss_m") is not None])
        q = np.percentile(clear, [0, 5, 50, 95, 100]).tolist() if clear.size else [math.nan] * 5
        reasons: dict[str, int] = {}
        for r in unres:
            reasons[str(r.get("unresolvable_reason"))] = (
                reasons.get(str(r.get("unresolvable_reason")), 0) + 1
            )
        item = dict(zip(group_by, key, strict=True))
        item.update(
            {
                "cases": len(rs),
                "ok": len(ok),
                "resolvable": len(res),
                "unresolvable_share": len(unres) / len(ok) if ok else math.nan,
                "unresolvable_reasons": reasons,
                "intrusions": sum(1 for r in ok if r.get("intruded") is True),
                "intrusion_rate": (
                    sum(1 for r in ok if r.get("intruded") is True) / len(ok) if ok else math.nan
                ),
                "resolvable_intrusions": sum(1 for r in res if r.get("intruded") is True),
                "resolvable_intrusion_rate": (
                    sum(1 for r in res if r.get("intruded") is True) / len(res) if res else math.nan
                ),
                "clearance_m": dict(zip(("min", "p5", "median", "p95", "max"), q, strict=True)),
            }
        )
        out.append(item)
    return out


def format_summary(items: Sequence[dict], group_by: Sequence[str] = ()) -> str:
    """A terminal table of :func:`summarize`'s output."""
    head = [
        *group_by,
        "ok",
        "unresolv.",
        "intr. all",
        "intr. resolv.",
        "clear. min",
        "p5",
        "median",
    ]
    lines = ["  ".join(f"{h:>12}" for h in head)]
    for it in items:
        c = it["clearance_m"]
        cells = [str(it[k]) for k in group_by] + [
            f"{it['ok']}/{it['cases']}",
            f"{100 * it['unresolvable_share']:.1f} %",
            f"{it['intrusions']} ({100 * it['intrusion_rate']:.1f} %)",
            f"{it['resolvable_intrusions']}/{it['resolvable']}",
            f"{c['min']:.1f} m",
            f"{c['p5']:.1f} m",
            f"{c['median']:.1f} m",
        ]
        lines.append("  ".join(f"{x:>12}" for x in cells))
    return "\n".join(lines)


# --------------------------------------------------------------------------- plots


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

    from cosim.sweep import _key, _numeric, _slug

    out_dir = pathlib.Path(out_dir)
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
        numeric = _numeric(values)
        xs = values if numeric else list(range(len(values)))
        stats = []
        for v in values:
            sel = [r for r in ok if _key(r.get(axis.name)) == _key(v)]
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
        path = out_dir / f"{stem}-clearance-{_slug(axis.name)}.png"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)
    return written


# --------------------------------------------------------------------------- running


def encounter_cases(
    encounters: Sequence[Encounter],
    *,
    fixed: dict[str, Any] | None = None,
    axes: Sequence[Any] = (),
) -> list:
    """Sweep cases: every encounter crossed with every combination of ``axes``.

    ``fixed`` overrides (dotted scenario keys) apply to every case; ``axes`` are
    :class:`cosim.sweep.Axis` objects (their values vary fastest).
    """
    import itertools

    from cosim.sweep import Case

    cases = []
    combos = list(itertools.product(*[a.values for a in axes])) if axes else [()]
    i = 0
    for enc in encounters:
        for combo in combos:
            overrides = dict(fixed or {})
            labels = dict(enc.labels)
            for axis, value in zip(axes, combo, strict=True):
                labels[axis.name] = value
                for key in axis.keys:
                    overrides[key] = value
            cases.append(Case(index=i, labels=labels, scenario=enc.scenario, overrides=overrides))
            i += 1
    return cases


def target_columns(encounters: Sequence[Encounter]) -> list[str]:
    """Per-target column names: t1 .. the most targets any encounter has."""
    n = max(len(e.scenario["targets"]) for e in encounters)
    return [f"t{j + 1}" for j in range(n)]


def run_encounters(
    encounters: Sequence[Encounter],
    out,
    *,
    fixed: dict[str, Any] | None = None,
    axes: Sequence[Any] = (),
    **kwargs: Any,
):
    """Run encounters through :func:`cosim.sweep.run_cases` with the assessment columns."""
    from cosim.sweep import run_cases

    cases = encounter_cases(encounters, fixed=fixed, axes=axes)
    kwargs.setdefault("desc", "encounters")
    return run_cases(
        cases,
        out,
        target_names=target_columns(encounters),
        extra_columns=ASSESS_COLUMNS,
        assess=True,
        **kwargs,
    )


__all__ = [
    "ASSESS_COLUMNS",
    "ESCAPE_GUARD",
    "KINDS",
    "LABEL_COLUMNS",
    "Assessment",
    "Encounter",
    "EncounterConfig",
    "ReactionStates",
    "assess",
    "encounter_cases",
    "escape_paths",
    "format_summary",
    "generate",
    "generate_many",
    "parse_kinds",
    "plot_encounters",
    "reaction_time",
    "run_encounters",
    "summarize",
    "target_columns",
]
