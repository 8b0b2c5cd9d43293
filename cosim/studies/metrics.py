"""The field's encounter metrics: NMAC, loss of well clear, separations; weighted study estimates.

Per encounter (per target, every step of the run)
-------------------------------------------------
``nmac``          near mid-air collision: horizontal separation under 500 ft and
                  vertical separation under 100 ft at the same step
``lowc``          loss of DO-365 Phase I well clear at some step (:func:`well_clear_lost`:
                  horizontal threshold 0.66 nmi used as DMOD and HMD*, modified tau
                  35 s, ZTHR 450 ft, no TCOA)
``min_hsep_m``    smallest horizontal separation, m
``min_vsep_m``    smallest vertical separation, m
``vsep_at_min_hsep_m``  vertical separation at the step of smallest horizontal one, m
and, as today, the ellipsoid intrusion (the table's ``intruded``).

Per study
---------
Encounters are flown twice, equipped (the scenario's guidance) and unequipped
(``guidance.mode: off``), and compared pairwise. With importance weights ``w_i``:

    P(NMAC) = sum_i w_i NMAC_i / sum_i w_i   (self-normalised, per encounter set)
    risk ratio = P(NMAC | equipped) / P(NMAC | unequipped)
    LoWC ratio = P(LoWC | equipped) / P(LoWC | unequipped)

95 % intervals from a bootstrap over encounters (:func:`bootstrap`): encounters are drawn
with replacement, each keeping its weight and both its outcomes, so the pairing and the
weighting are in every replicate; the interval is the 2.5 and 97.5 percentiles of the
replicates' estimates (replicates whose ratio is undefined, no unequipped NMAC, are
left out and counted).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from guidance import daa

__all__ = [
    "DMOD_M",
    "METRIC_COLUMNS",
    "NMAC_H_M",
    "NMAC_V_M",
    "STUDY_KEYS",
    "TTHR_S",
    "ZTHR_M",
    "MetricsHook",
    "SeparationObserver",
    "StudyMetrics",
    "bootstrap",
    "format_study",
    "nmac",
    "study_metrics",
    "weighted_mean",
    "well_clear_lost",
]

NMAC_H_M = daa.NMAC_H_M  # 500 ft
NMAC_V_M = daa.NMAC_V_M  # 100 ft
DMOD_M = daa.DO365_PHASE1.dmod_m  # 0.66 nmi, DO-365 Phase I DTHR = DMOD = HMD*
TTHR_S = daa.DO365_PHASE1.tthr_s  # 35 s
ZTHR_M = daa.DO365_PHASE1.zthr_m  # 450 ft

METRIC_COLUMNS = ("nmac", "lowc", "min_hsep_m", "min_vsep_m", "vsep_at_min_hsep_m")

STUDY_KEYS = (
    "p_nmac_equipped",
    "p_nmac_unequipped",
    "risk_ratio",
    "risk_ratio_ci95",
    "p_lowc_equipped",
    "p_lowc_unequipped",
    "lowc_ratio",
    "lowc_ratio_ci95",
)


def nmac(s: np.ndarray) -> np.ndarray:
    """NMAC at each relative position ``s`` (..., 3), m (own minus intruder):
    :func:`guidance.daa.nmac`."""
    return daa.nmac(s)


def well_clear_lost(s: np.ndarray, v: np.ndarray) -> np.ndarray:
    """DO-365 Phase I well-clear violation at each relative state (own minus intruder):
    position ``s`` (..., 3) m, velocity ``v`` (..., 3) m/s (:func:`guidance.daa.well_clear_lost`,
    the project's one definition).

    Horizontal: inside DMOD, or closing (s.v < 0) with the modified tau
    ``(DMOD^2 - |s|^2) / (s.v)`` within [0, 35 s] and the horizontal miss distance at
    the horizontal CPA within HMD* (= DMOD). Vertical: |dz| within ZTHR (no TCOA)."""
    return daa.well_clear_lost(s, v, daa.DO365_PHASE1)


# --------------------------------------------------------------------------- observer


class SeparationObserver:
    """Batch observer: per target, NMAC, LoWC and the smallest separations of a run."""

    reads_guidance = False

    def __init__(self, n_targets: int) -> None:
        self.n = n_targets
        self.nmac = np.zeros(n_targets, bool)
        self.lowc = np.zeros(n_targets, bool)
        self.min_h = np.full(n_targets, math.inf)
        self.min_v = np.full(n_targets, math.inf)
        self.v_at_min_h = np.full(n_targets, math.nan)
        self.steps = 0

    def simulation_initialized(self, ctx) -> None:
        pass

    def steps_complete(self, trace) -> None:
        n = trace.n
        if not n:
            return
        own = trace.own[:n]
        s = own[:, None, 0:3] - trace.targets[:n, :, 0:3]  # (n, N, 3)
        v = own[:, None, 3:6] - trace.targets[:n, :, 3:6]
        h = np.hypot(s[..., 0], s[..., 1])
        dz = np.abs(s[..., 2])
        self.nmac |= np.any(nmac(s), axis=0)
        self.lowc |= np.any(well_clear_lost(s, v), axis=0)
        k = np.argmin(h, axis=0)
        cols = np.arange(self.n)
        better = h[k, cols] < self.min_h
        self.v_at_min_h = np.where(better, dz[k, cols], self.v_at_min_h)
        self.min_h = np.minimum(self.min_h, h.min(axis=0))
        self.min_v = np.minimum(self.min_v, dz.min(axis=0))
        self.steps += n

    def simulation_finished(self, status: str, error: str | None) -> None:
        pass

    def columns(self) -> dict[str, Any]:
        """The encounter's metric columns (over all its targets)."""
        if not self.steps or not self.n:
            return dict.fromkeys(METRIC_COLUMNS)
        k = int(np.argmin(self.min_h))
        return {
            "nmac": bool(self.nmac.any()),
            "lowc": bool(self.lowc.any()),
            "min_hsep_m": float(self.min_h.min()),
            "min_vsep_m": float(self.min_v.min()),
            "vsep_at_min_hsep_m": float(self.v_at_min_h[k]),
        }


class MetricsHook:
    """A sweep hook (:class:`cosim.studies.runner.CaseHook`): the metric columns per case."""

    columns = METRIC_COLUMNS

    def observers(self, scn) -> list[SeparationObserver]:
        return [SeparationObserver(len(scn.targets))]

    def row(self, scn, margin: float, observers: list) -> dict[str, Any]:
        return observers[0].columns()


# --------------------------------------------------------------------------- estimates


def weighted_mean(x: np.ndarray, w: np.ndarray) -> float:
    """Self-normalised weighted mean ``sum(w x) / sum(w)`` (nan when ``sum(w)`` is 0)."""
    x = np.asarray(x, dtype=float)
    w = np.asarray(w, dtype=float)
    total = w.sum()
    return float((w * x).sum() / total) if total > 0 else math.nan


def _ratio(a: np.ndarray, b: np.ndarray, w: np.ndarray) -> float:
    den = float((w * b).sum())
    return float((w * a).sum()) / den if den > 0 else math.nan


def bootstrap(
    stat, n: int, *, n_boot: int = 2000, seed: int = 0, level: float = 0.95
) -> tuple[tuple[float, float], int]:
    """Percentile bootstrap of ``stat(indices)`` over ``n`` items resampled with
    replacement: ``((low, high), replicates left out as undefined)``."""
    if n == 0:
        return (math.nan, math.nan), n_boot
    rng = np.random.default_rng(seed)
    vals = np.empty(n_boot)
    for b in range(n_boot):
        vals[b] = stat(rng.integers(0, n, n))
    return _interval(vals, n_boot, level)


def _interval(vals: np.ndarray, n_boot: int, level: float = 0.95):
    """The percentile interval of replicate values (the undefined ones left out, counted)."""
    ok = np.isfinite(vals)
    if not ok.any():
        return (math.nan, math.nan), n_boot
    alpha = (1 - level) / 2
    lo, hi = np.quantile(vals[ok], [alpha, 1 - alpha])
    return (float(lo), float(hi)), int((~ok).sum())


@dataclass(frozen=True)
class StudyMetrics:
    """The weighted study estimates (module notes) of one group of encounters."""

    values: dict[str, Any]

    def as_json(self) -> dict[str, Any]:
        return {k: _clean(v) for k, v in self.values.items()}


def _clean(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, tuple | list):
        return [_clean(x) for x in v]
    return v


def _truthy(x) -> bool:
    return x is True or x == 1 or (isinstance(x, str) and x.strip().lower() == "true")


def study_metrics(
    rows: Sequence[dict[str, Any]],
    *,
    mode_key: str = "guidance.mode",
    n_boot: int = 2000,
    seed: int = 0,
) -> StudyMetrics:
    """Pair the equipped and unequipped runs of each encounter in ``rows`` (table rows
    with ``encounter``, ``weight``, ``mode_key`` and the metric columns) and estimate the
    weighted probabilities, the ratios and their bootstrap intervals.

    Encounters whose two runs did not both complete are left out (and counted)."""
    pairs: dict[Any, dict[str, dict]] = {}
    for r in rows:
        side = "unequipped" if str(r.get(mode_key)) in ("off", "False") else "equipped"
        pairs.setdefault(r.get("encounter"), {})[side] = r
    keep = []
    dropped = 0
    for _enc, d in sorted(pairs.items(), key=lambda kv: str(kv[0])):
        e, u = d.get("equipped"), d.get("unequipped")
        if e is None or u is None or e.get("status") != "ok" or u.get("status") != "ok":
            dropped += 1
            continue
        if e.get("nmac") is None or u.get("nmac") is None:
            dropped += 1
            continue
        keep.append((e, u))
    # an encounter without an importance weight (the uniform model) counts once
    w = np.array([1.0 if e.get("weight") is None else float(e["weight"]) for e, _ in keep])
    ne = np.array([_truthy(e["nmac"]) for e, _ in keep], float)
    nu = np.array([_truthy(u["nmac"]) for _, u in keep], float)
    le = np.array([_truthy(e["lowc"]) for e, _ in keep], float)
    lu = np.array([_truthy(u["lowc"]) for _, u in keep], float)
    ie = np.array([_truthy(e.get("intruded")) for e, _ in keep], float)
    iu = np.array([_truthy(u.get("intruded")) for _, u in keep], float)
    n = len(keep)

    intervals = _paired_intervals(w, (ne, nu, le, lu), n_boot, seed)
    (rr_ci, rr_undef), (lr_ci, lr_undef) = intervals[:2]
    ne_ci, nu_ci, le_ci, lu_ci = (c for c, _ in intervals[2:])
    ess = float(w.sum() ** 2 / (w**2).sum()) if n else math.nan
    # unresolved: the equipped run keeps the unequipped NMAC; induced: a new one
    unresolved = int((ne * nu).sum())
    induced = int((ne * (1 - nu)).sum())
    k = int(nu.sum())
    from scipy.stats import beta

    share_ci = (
        (
            float(beta.ppf(0.025, unresolved, k - unresolved + 1)) if unresolved else 0.0,
            float(beta.ppf(0.975, unresolved + 1, k - unresolved)) if unresolved < k else 1.0,
        )
        if k
        else (math.nan, math.nan)
    )
    values = {
        "encounters": n,
        "encounters_left_out": dropped,
        "effective_sample_size": ess,
        "p_nmac_equipped": weighted_mean(ne, w),
        "p_nmac_equipped_ci95": ne_ci,
        "p_nmac_unequipped": weighted_mean(nu, w),
        "p_nmac_unequipped_ci95": nu_ci,
        "risk_ratio": _ratio(ne, nu, w),
        "risk_ratio_ci95": rr_ci,
        "risk_ratio_undefined_replicates": rr_undef,
        "p_lowc_equipped": weighted_mean(le, w),
        "p_lowc_equipped_ci95": le_ci,
        "p_lowc_unequipped": weighted_mean(lu, w),
        "p_lowc_unequipped_ci95": lu_ci,
        "lowc_ratio": _ratio(le, lu, w),
        "lowc_ratio_ci95": lr_ci,
        "lowc_ratio_undefined_replicates": lr_undef,
        "p_intrusion_equipped": weighted_mean(ie, w),
        "p_intrusion_unequipped": weighted_mean(iu, w),
        "nmac_unresolved": unresolved,
        "nmac_unresolved_share_ci95": share_ci,
        "nmac_induced": induced,
        "nmac_count_equipped": int(ne.sum()),
        "nmac_count_unequipped": int(nu.sum()),
        "lowc_count_equipped": int(le.sum()),
        "lowc_count_unequipped": int(lu.sum()),
        "bootstrap_replicates": n_boot,
    }
    return StudyMetrics(values)


def _paired_intervals(w, outcomes, n_boot: int, seed: int) -> list:
    """The study's bootstrap intervals, as :func:`bootstrap` gives each with ``seed``: the
    risk ratio, the LoWC ratio, then P(NMAC) and P(LoWC) equipped and unequipped.

    ``outcomes``: NMAC and LoWC, equipped and unequipped, (n,) each. Every interval uses
    the same replicates, so each draws its indices once, and each weighted sum is formed
    once from the products ``w * x`` (gathered, they are the replicate's own products):
    the doubles of :func:`weighted_mean` and of the ratio of two of them."""
    n = len(w)
    if n == 0:
        return [((math.nan, math.nan), n_boot)] * 6
    terms = [w, *(w * x for x in outcomes)]
    rng = np.random.default_rng(seed)
    vals = np.empty((6, n_boot))
    for b in range(n_boot):
        i = rng.integers(0, n, n)
        total, s_ne, s_nu, s_le, s_lu = (t[i].sum() for t in terms)
        vals[0, b] = float(s_ne) / float(s_nu) if s_nu > 0 else math.nan
        vals[1, b] = float(s_le) / float(s_lu) if s_lu > 0 else math.nan
        for k, s in enumerate((s_ne, s_nu, s_le, s_lu), start=2):
            vals[k, b] = float(s / total) if total > 0 else math.nan
    return [_interval(v, n_boot) for v in vals]


def format_study(m: StudyMetrics) -> str:
    """A terminal table of :func:`study_metrics`' output."""
    v = m.values

    def p(x):
        return "n/a" if not math.isfinite(x) else f"{x:.4g}"

    def c(pair):
        lo, hi = pair
        return "n/a" if not (math.isfinite(lo) and math.isfinite(hi)) else f"[{lo:.4g}, {hi:.4g}]"

    lines = [
        f"encounters paired: {v['encounters']} (left out: {v['encounters_left_out']}), "
        f"effective sample size {v['effective_sample_size']:.1f}",
        f"{'metric (weighted)':<28}{'equipped':>14}{'unequipped':>14}{'ratio':>10}  ratio 95 % CI",
        f"{'P(NMAC)':<28}{p(v['p_nmac_equipped']):>14}{p(v['p_nmac_unequipped']):>14}"
        f"{p(v['risk_ratio']):>10}  {c(v['risk_ratio_ci95'])}",
        f"{'P(LoWC, DO-365 Phase I)':<28}{p(v['p_lowc_equipped']):>14}"
        f"{p(v['p_lowc_unequipped']):>14}{p(v['lowc_ratio']):>10}  {c(v['lowc_ratio_ci95'])}",
        f"{'P(ellipsoid intrusion)':<28}{p(v['p_intrusion_equipped']):>14}"
        f"{p(v['p_intrusion_unequipped']):>14}",
        f"{'NMAC count (unweighted)':<28}{v['nmac_count_equipped']:>14}"
        f"{v['nmac_count_unequipped']:>14}",
        f"{'LoWC count (unweighted)':<28}{v['lowc_count_equipped']:>14}"
        f"{v['lowc_count_unequipped']:>14}",
    ]
    k = v["nmac_count_unequipped"]
    if k:
        lo, hi = v["nmac_unresolved_share_ci95"]
        lines.append(
            f"unequipped NMACs the equipped run kept: {v['nmac_unresolved']} of {k} "
            f"(95 % Clopper-Pearson [{lo:.3g}, {hi:.3g}], unweighted); NMACs induced: "
            f"{v['nmac_induced']}"
        )
    if v["nmac_count_equipped"] == 0 and k:
        lines.append(
            "no equipped NMAC: every bootstrap replicate's risk ratio is 0, so its interval "
            "[0, 0] bounds nothing; the line above bounds the unresolved share"
        )
    return "\n".join(lines)
