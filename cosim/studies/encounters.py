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

Every other scenario key keeps its default (docs/scenario.md) unless set by the sweep
(``--set``/``--vary``): tau 0.5 s, bank limit 60 deg, pitch limit 45 deg, exact
guidance at 10 Hz, an ideal data link. The margin defaults to ``auto``
(:mod:`cosim.margins`). Encounter ``i`` of seed ``S`` is drawn from
``numpy.random.default_rng([S, i])``: the same whatever ``n`` is.

Resolvability: :mod:`cosim.lookahead.resolvability` (the criterion every run's summary uses too).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from cosim.errors import InputError
from cosim.lookahead.resolvability import ASSESS_COLUMNS, ReactionStates, assess, straight_entry
from cosim.scenario import Scenario
from cosim.studies.keys import Case
from cosim.studies.metrics import METRIC_COLUMNS, MetricsHook
from cosim.studies.runner import run_cases

__all__ = [
    "KINDS",
    "LABEL_COLUMNS",
    "MAX_ENCOUNTERS",
    "PAIR_KINDS",
    "AssessHook",
    "AssessMetricsHook",
    "Encounter",
    "EncounterConfig",
    "encounter_cases",
    "format_summary",
    "generate",
    "generate_many",
    "parse_kinds",
    "run_encounters",
    "summarize",
    "target_columns",
]

PAIR_KINDS = ("head-on", "crossing", "overtaking", "vertical")
#: Most encounters one command may generate (about 0.2 ms each, and each is a run).
MAX_ENCOUNTERS = 100_000
KINDS = (*PAIR_KINDS, "multi")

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
    # late turns towards the own UAV (issue 25): |turn rate| deg/s, and how long before
    # the target's CPA the turn starts, s; None: every target flies straight
    turn_rate_dps: tuple[float, float] | None = None
    turn_start_s: tuple[float, float] = (3.0, 10.0)

    def check(self) -> None:
        if self.turn_rate_dps is not None:
            lo, hi = self.turn_rate_dps
            if not 0 < lo <= hi <= 90:
                raise InputError(
                    f"encounters: --turn-rate must be 0 < LOW <= HIGH <= 90 deg/s, got {lo}, {hi}"
                )
            lo, hi = self.turn_start_s
            if not 0 <= lo <= hi:
                raise InputError(
                    f"encounters: --turn-start must be 0 <= LOW <= HIGH (s before the CPA), "
                    f"got {lo}, {hi}"
                )
        for name, flag, top in (
            ("speed_mps", "--speed", 1e4),
            ("semi_axis_m", "--semi-axis", 1e6),
            ("cpa_fraction", "--cpa", 1.0),
            ("lead_s", "--lead", 1e6),
        ):
            lo, hi = getattr(self, name)
            if not (0 <= lo <= hi <= top):
                raise InputError(
                    f"encounters: {flag} ({name}) must be 0 <= LOW <= HIGH <= {top:g}, "
                    f"got {lo}, {hi}"
                )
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


def _late_turn(seed, index, j, cfg, t_cpa, own0, own_v, p_t0, v_t) -> dict[str, float]:
    """A turn of the target towards the own UAV, starting ``turn_start_s`` before its CPA
    (never before the start; a whole step), at a rate drawn from ``turn_rate_dps``; the
    target keeps its speed and vertical rate. Drawn from its own stream, so the
    encounter's geometry is that of the same seed without turns."""
    rng = np.random.default_rng([int(seed), int(index), 0x7E, int(j)])
    rate = rng.uniform(*cfg.turn_rate_dps)
    start = max(0.0, t_cpa - rng.uniform(*cfg.turn_start_s))
    start = math.floor(start / cfg.step_s) * cfg.step_s
    rel = (own0 + own_v * start) - (p_t0 + v_t * start)  # target -> own at the turn
    towards = 1.0 if v_t[0] * rel[1] - v_t[1] * rel[0] >= 0 else -1.0  # counter-clockwise
    return {
        "at_s": round(start, 9),
        "turn_rate_dps": round(towards * rate, 9),
        "vertical_rate_mps": round(float(v_t[2]), 9),
        "accel_mps2": 0.0,
    }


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
    turns: list[dict[str, float]] = []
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
            t_entry = straight_entry(r0, v_rel, s)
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
        target = {
            "name": f"t{j + 1}",
            "position_m": [round(float(x), 6) for x in p_t0],
            "velocity_mps": [round(float(x), 9) for x in v_t],
            "semi_axes_m": [round(float(x), 6) for x in s],
            "appear_s": round(appear, 9),
        }
        if cfg.turn_rate_dps is not None:
            turn = _late_turn(seed, index, j, cfg, t_cpa, own0, V * u, p_t0, v_t)
            target["manoeuvres"] = [turn]
            turns.append(turn)
        targets.append(target)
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
    if turns:  # the first target's turn (the one of a pair)
        labels["turn_rate_dps"] = turns[0]["turn_rate_dps"]
        labels["turn_start_s"] = turns[0]["at_s"]
    return Encounter(index=index, kind=kind, scenario=scenario, labels=labels)


def generate_many(
    kinds: Sequence[str], n: int, seed: int, cfg: EncounterConfig = EncounterConfig()
) -> list[Encounter]:
    """``n`` encounters; with several kinds, encounter ``i`` is of ``kinds[i % len]``."""
    if not 1 <= n <= MAX_ENCOUNTERS:
        raise InputError(f"--n must be from 1 to {MAX_ENCOUNTERS:,}, got {n:,}")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63:
        raise InputError(f"--seed must be a whole number from 0 to 2**63 - 1, got {seed}")
    cfg.check()
    return [generate(kinds[i % len(kinds)], i, seed, cfg) for i in range(n)]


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


# --------------------------------------------------------------------------- running


class AssessHook:
    """The resolvability assessment as a sweep hook: :class:`ReactionStates` on each run,
    the :data:`cosim.lookahead.resolvability.ASSESS_COLUMNS` in each row."""

    columns = ASSESS_COLUMNS

    def observers(self, scn: Scenario) -> list[ReactionStates]:
        return [ReactionStates(scn)]

    def row(self, scn: Scenario, margin: float, observers: list) -> dict[str, Any]:
        return assess(scn, margin, observers[0].states).as_columns()


class AssessMetricsHook:
    """:class:`AssessHook` and :class:`cosim.studies.metrics.MetricsHook` in one: the
    resolvability columns and the field's metrics (NMAC, DO-365 loss of well clear,
    separations) in each row, for either encounter model."""

    columns = ASSESS_COLUMNS + METRIC_COLUMNS

    def observers(self, scn: Scenario) -> list:
        return [ReactionStates(scn), *MetricsHook().observers(scn)]

    def row(self, scn: Scenario, margin: float, observers: list) -> dict[str, Any]:
        row = assess(scn, margin, observers[0].states).as_columns()
        row.update(MetricsHook().row(scn, margin, observers[1:]))
        return row


def encounter_cases(
    encounters: Sequence[Encounter],
    *,
    fixed: dict[str, Any] | None = None,
    axes: Sequence[Any] = (),
) -> list:
    """Sweep cases: every encounter crossed with every combination of ``axes``.

    ``fixed`` overrides (dotted scenario keys) apply to every case; ``axes`` are
    :class:`cosim.studies.keys.Axis` objects (their values vary fastest).
    """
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
    """Run encounters through :func:`cosim.studies.runner.run_cases` with the assessment columns."""
    cases = encounter_cases(encounters, fixed=fixed, axes=axes)
    kwargs.setdefault("desc", "encounters")
    kwargs.setdefault("hook", AssessMetricsHook())
    return run_cases(
        cases,
        out,
        target_names=target_columns(encounters),
        **kwargs,
    )
