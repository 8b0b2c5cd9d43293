"""Detect-and-avoid metrics: the DO-365 well clear, its alert levels, and encounter metrics.

The one implementation of "loss of well clear" in the project: the run's `/daa` topic,
the summary, the encounter metrics of the studies and the `bands` resolution all call it.

Symbols (SI units; x east, y north, z up)
-------------------------------------------
s        relative position, own minus intruder, m, shape (..., 3)
v        relative velocity, own minus intruder, m/s, shape (..., 3)
sh, vh   their horizontal parts (x, y)
r2       |sh|**2, m**2
sv       sh . vh, m**2/s (< 0: horizontally closing)
a        |vh|**2, m**2/s**2
det      sh x vh (the z component), m**2/s; the horizontal miss distance on the infinite
         line is |det| / |vh|
tau_mod  modified tau (DMOD**2 - r2) / sv, s: time to reach DMOD when closing, minus a
         correction that keeps it finite for slow closures
tcpa     time of horizontal closest approach -sv / a, s
L        look-ahead time, s

The well clear (DO-365 "DWC", in its modified-tau form)
-------------------------------------------------------
The well clear is lost at an instant when BOTH
- horizontally: r2 <= DTHR**2, or the line's miss distance is <= HMD* while closing with
  0 <= tau_mod <= TTHR; and
- vertically: |sz| <= ZTHR, or (with a TCOA threshold) closing vertically with the time to
  co-altitude -sz / vz <= TCOA.
DO-365 Phase I (en route): DTHR = DMOD = HMD* = 0.66 nmi, TTHR = 35 s, ZTHR = 450 ft,
no TCOA. Boundaries count as lost (<=), which is also what NASA DAIDALUS does.

Along the straight relative line s + v t the set of instants with the well clear lost is
found in closed form: horizontally, the union of the DTHR circle's crossing and the
stretch before it where tau_mod <= TTHR (a quadratic in t); vertically, the slab
|sz + vz t| <= ZTHR (widened by TCOA while closing). `violation_interval` returns the
first such interval within [0, L].

Alerting (DO-365B Phase I levels)
---------------------------------
A level alerts when its volume is lost, on the straight-line projection, within its
alerting time; the alert level is the highest level that alerts (0 none, 1 preventive,
2 corrective, 3 warning). The level's early alerting time replaces the alerting time while
the previous output was that same level (it keeps an alert from flickering off at the
edge); hysteresis, persistence and M-of-N filters act on the raw level (`AlertFilter`).
The bands are in `guidance.daa_bands`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = [
    "DO365B_PHASE1_ALERTS",
    "DO365_PHASE1",
    "DO365_PREVENTIVE",
    "FPM",
    "FT",
    "KNOT",
    "LEVEL_NAMES",
    "NMAC_H_M",
    "NMAC_V_M",
    "NMI",
    "AlertFilter",
    "AlertLevel",
    "AlertState",
    "WellClear",
    "alert_levels",
    "hmd",
    "level_times",
    "nmac",
    "raw_alert_level",
    "tcpa",
    "time_to_loss",
    "violation_interval",
    "vmd",
    "well_clear_lost",
]

# -- units: the only place in the project where feet, nautical miles and knots are defined
FT = 0.3048  # m per foot
NMI = 1852.0  # m per nautical mile
FPM = FT / 60.0  # m/s per foot per minute
KNOT = NMI / 3600.0  # m/s per knot

NMAC_H_M = 500.0 * FT  # near mid-air collision: horizontal < 500 ft ...
NMAC_V_M = 100.0 * FT  # ... and vertical < 100 ft

#: Names of the alert levels 0..3 of `DO365B_PHASE1_ALERTS`.
LEVEL_NAMES = ("none", "preventive", "corrective", "warning")


@dataclass(frozen=True)
class WellClear:
    """A well-clear volume in the modified-tau form (all SI).

    dthr_m : horizontal distance threshold (a disc of this radius is always inside), m
    zthr_m : vertical threshold, m
    tthr_s : modified-tau threshold, s
    dmod_m : the distance in the modified tau, m
    hmd_m  : the horizontal miss distance filter HMD* (the tau test applies only when the
             straight line passes within it), m
    tcoa_s : time-to-co-altitude threshold, s; None for none (DO-365 Phase I)
    """

    dthr_m: float
    zthr_m: float
    tthr_s: float
    dmod_m: float
    hmd_m: float
    tcoa_s: float | None = None

    def __post_init__(self):
        for name in ("dthr_m", "zthr_m", "dmod_m", "hmd_m"):
            x = getattr(self, name)
            if not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0):
                raise ValueError(f"WellClear.{name} must be a positive number, got {x!r}")
        if not (math.isfinite(self.tthr_s) and self.tthr_s >= 0):
            raise ValueError(f"WellClear.tthr_s must be >= 0, got {self.tthr_s!r}")
        if self.tcoa_s is not None and not (math.isfinite(self.tcoa_s) and self.tcoa_s >= 0):
            raise ValueError(f"WellClear.tcoa_s must be >= 0 or None, got {self.tcoa_s!r}")


#: DO-365 Phase I (en route) well clear: 0.66 nmi (DTHR = DMOD = HMD*), 35 s, 450 ft, no TCOA.
DO365_PHASE1 = WellClear(
    dthr_m=0.66 * NMI, zthr_m=450.0 * FT, tthr_s=35.0, dmod_m=0.66 * NMI, hmd_m=0.66 * NMI
)
#: The preventive alert's volume: the same with ZTHR 700 ft.
DO365_PREVENTIVE = WellClear(
    dthr_m=0.66 * NMI, zthr_m=700.0 * FT, tthr_s=35.0, dmod_m=0.66 * NMI, hmd_m=0.66 * NMI
)


@dataclass(frozen=True)
class AlertLevel:
    """One alert level: its volume and how far ahead its loss raises the alert.

    early_alerting_time_s (None = the alerting time) applies while the previous output
    level was this one.
    """

    name: str
    volume: WellClear
    alerting_time_s: float
    early_alerting_time_s: float | None = None

    def __post_init__(self):
        if not (math.isfinite(self.alerting_time_s) and self.alerting_time_s > 0):
            raise ValueError(
                f"AlertLevel.alerting_time_s must be > 0, got {self.alerting_time_s!r}"
            )
        e = self.early_alerting_time_s
        if e is not None and not (math.isfinite(e) and e >= self.alerting_time_s):
            raise ValueError(
                "AlertLevel.early_alerting_time_s must be None or >= alerting_time_s, "
                f"got {e!r} < {self.alerting_time_s!r}"
            )

    @property
    def early_s(self) -> float:
        e = self.early_alerting_time_s
        return self.alerting_time_s if e is None else e


#: DO-365B Phase I alert levels 1..3 (preventive, corrective, warning).
DO365B_PHASE1_ALERTS = (
    AlertLevel("preventive", DO365_PREVENTIVE, 55.0, 75.0),
    AlertLevel("corrective", DO365_PHASE1, 55.0, 75.0),
    AlertLevel("warning", DO365_PHASE1, 25.0, 55.0),
)


def _sv(s, v):
    s = np.asarray(s, dtype=float)
    v = np.asarray(v, dtype=float)
    if s.shape[-1:] != (3,) or v.shape[-1:] != (3,):
        raise ValueError(
            f"s and v must have shape (..., 3), got shapes {np.shape(s)} and {np.shape(v)}"
        )
    return s, v


def _horizontal_terms(s, v):
    sx, sy = s[..., 0], s[..., 1]
    vx, vy = v[..., 0], v[..., 1]
    r2 = sx * sx + sy * sy
    sv = sx * vx + sy * vy
    a = vx * vx + vy * vy
    det = sx * vy - sy * vx
    return r2, sv, a, det


def _horizontal_lost(r2, sv, a, det, vol: WellClear):
    inside = r2 <= vol.dthr_m**2
    closing = sv < 0
    # 0 <= tau_mod <= TTHR, multiplied through by sv < 0 (no division):
    tau_ok = (r2 >= vol.dmod_m**2) & (r2 + vol.tthr_s * sv - vol.dmod_m**2 <= 0)
    hmd_ok = det * det <= vol.hmd_m**2 * a
    return inside | (closing & tau_ok & hmd_ok)


def _vertical_lost(sz, vz, vol: WellClear):
    lost = np.abs(sz) <= vol.zthr_m
    if vol.tcoa_s is not None and vol.tcoa_s > 0:
        lost = lost | ((sz * vz < 0) & (np.abs(sz) <= np.abs(vz) * vol.tcoa_s))
    return lost


def well_clear_lost(s, v, volume: WellClear = DO365_PHASE1) -> np.ndarray:
    """True where the well clear `volume` is lost now (boolean array of the leading shape)."""
    s, v = _sv(s, v)
    r2, sv, a, det = _horizontal_terms(s, v)
    return _horizontal_lost(r2, sv, a, det, volume) & _vertical_lost(s[..., 2], v[..., 2], volume)


def nmac(s) -> np.ndarray:
    """True where the separation is a near mid-air collision (< 500 ft and < 100 ft)."""
    s = np.asarray(s, dtype=float)
    return (np.hypot(s[..., 0], s[..., 1]) < NMAC_H_M) & (np.abs(s[..., 2]) < NMAC_V_M)


def _roots(qa, qb, qc, disc):
    """Both roots (smaller, larger) of qa t^2 + qb t + qc, qa > 0, disc = qb^2 - 4 qa qc >= 0.

    The stable form: the root away from zero from -qb - sign(qb) sqrt(disc), the other from
    the product of the roots, so neither suffers cancellation.
    """
    sq = np.sqrt(np.maximum(disc, 0.0))
    big = -0.5 * (qb + np.copysign(sq, qb))
    with np.errstate(divide="ignore", invalid="ignore"):
        r_a = big / qa
        r_b = np.where(big != 0, qc / big, 0.0)
    return np.minimum(r_a, r_b), np.maximum(r_a, r_b)


def _circle_times(r2, sv, a, det, radius):
    """Entry and exit times of the horizontal line s + v t through the circle `radius`.

    Where the line misses the circle both are nan; with a == 0 (no horizontal relative
    motion) they are (-inf, inf) inside and nan outside.
    """
    disc = a * radius**2 - det * det  # (a * (radius^2 - dcpa^2)); >= 0: the line meets it
    moving = a > 0
    meets = moving & (disc >= 0)
    sq = np.sqrt(np.where(meets, disc, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        # stable roots of a t^2 + 2 sv t + (r2 - radius^2) = 0
        c = r2 - radius**2
        big = -sv - np.copysign(sq, sv)  # |big| >= |sv|, no cancellation
        t_a = big / a
        t_b = np.where(big != 0, c / big, 0.0)
        t_in = np.minimum(t_a, t_b)
        t_out = np.maximum(t_a, t_b)
    still_inside = ~moving & (r2 <= radius**2)
    t_in = np.where(meets, t_in, np.where(still_inside, -np.inf, np.nan))
    t_out = np.where(meets, t_out, np.where(still_inside, np.inf, np.nan))
    return t_in, t_out


def _clip(lo, hi, w0, w1):
    """[lo, hi] intersected with [w0, w1]; nan where empty (lo >= hi after clipping)."""
    lo2 = np.maximum(lo, w0)
    hi2 = np.minimum(hi, w1)
    ok = lo2 < hi2  # nan compares False
    return np.where(ok, lo2, np.nan), np.where(ok, hi2, np.nan)


def _horizontal_pieces(r2, sv, a, det, vol: WellClear):
    """The horizontal loss along the whole line as (at most) two pieces, unclipped.

    Piece 1, the DTHR circle's crossing; piece 2, before tcpa, outside DMOD, with
    tau_mod <= TTHR and the line within HMD*: q(t) = a t^2 + (2 sv + TTHR a) t
    + (r2 + TTHR sv - DMOD^2) <= 0. nan where a piece is empty.
    """
    c_in, c_out = _circle_times(r2, sv, a, det, vol.dthr_m)
    qb = 2 * sv + vol.tthr_s * a
    qc = r2 + vol.tthr_s * sv - vol.dmod_m**2
    disc = qb * qb - 4 * a * qc
    moving = a > 0
    tau_ok = moving & (disc >= 0) & (det * det <= vol.hmd_m**2 * a)
    a1 = np.where(moving, a, 1.0)
    t1, t2 = _roots(a1, qb, qc, disc)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_cpa = -sv / a1
    if vol.dmod_m == vol.dthr_m:
        d_in = c_in
    else:
        d_in, _ = _circle_times(r2, sv, a, det, vol.dmod_m)
    end2 = np.minimum(np.minimum(t2, t_cpa), np.where(np.isnan(d_in), np.inf, d_in))
    return c_in, c_out, np.where(tau_ok, t1, np.nan), np.where(tau_ok, end2, np.nan)


def _vertical_window(sz, vz, vol: WellClear, look_ahead_s: float):
    """[w0, w1]: the vertical loss (entry with the TCOA-widened height while closing,
    exit at ZTHR) within [0, look_ahead_s]; w0 > w1 or nan where empty."""
    with np.errstate(divide="ignore", invalid="ignore"):
        h_act = (
            vol.zthr_m if vol.tcoa_s is None else np.maximum(vol.zthr_m, np.abs(vz) * vol.tcoa_s)
        )
        sgn = np.sign(vz)
        tz_in = (-sgn * h_act - sz) / vz
        tz_out = (sgn * vol.zthr_m - sz) / vz
    level = vz == 0
    if level.any():
        in_slab = np.abs(sz) <= vol.zthr_m
        tz_in = np.where(level, np.where(in_slab, -np.inf, np.nan), tz_in)
        tz_out = np.where(level, np.where(in_slab, np.inf, np.nan), tz_out)
    return np.maximum(tz_in, 0.0), np.minimum(tz_out, look_ahead_s)


def _first_interval(pieces, w0, w1):
    """The first loss interval: the two horizontal pieces clipped to the vertical window,
    the earlier one merged with the other where they touch."""
    c_in, c_out, p_lo, p_hi = pieces
    p_in, p_out = _clip(p_lo, p_hi, w0, w1)
    k_in, k_out = _clip(c_in, c_out, w0, w1)
    p_first = np.isnan(k_in) | (p_in < k_in)
    f_in = np.where(p_first, p_in, k_in)
    f_out = np.where(p_first, p_out, k_out)
    o_in = np.where(p_first, k_in, p_in)
    o_out = np.where(p_first, k_out, p_out)
    touch = o_in <= f_out  # nan compares False
    f_out = np.where(touch, np.maximum(f_out, o_out), f_out)
    f_in = np.where(np.isnan(f_in), o_in, f_in)
    f_out = np.where(np.isnan(f_out), o_out, f_out)
    return f_in, f_out


def _check_look_ahead(look_ahead_s) -> float:
    look_ahead_s = float(look_ahead_s)
    if not (math.isfinite(look_ahead_s) and look_ahead_s >= 0):
        raise ValueError(f"look_ahead_s must be a finite number >= 0, got {look_ahead_s!r}")
    return look_ahead_s


def violation_interval(
    s, v, volume: WellClear = DO365_PHASE1, look_ahead_s: float = 180.0
) -> tuple[np.ndarray, np.ndarray]:
    """First interval [t_in, t_out] within [0, look_ahead_s] with `volume` lost, s.

    For straight-line relative motion s + v t. Both are nan where the well clear is not
    lost within the look-ahead (a touch of zero length does not count); t_in is 0 where
    it is lost now and the loss continues.
    """
    s, v = _sv(s, v)
    look_ahead_s = _check_look_ahead(look_ahead_s)
    r2, sv, a, det = _horizontal_terms(s, v)
    pieces = _horizontal_pieces(r2, sv, a, det, volume)
    w0, w1 = _vertical_window(s[..., 2], v[..., 2], volume, look_ahead_s)
    return _first_interval(pieces, w0, w1)


def level_times(s, v, levels=DO365B_PHASE1_ALERTS, look_ahead_s: float = 180.0) -> np.ndarray:
    """Time to loss of each level's volume, shape (len(levels), ...) (nan: none).

    The same as `time_to_loss` per level; the horizontal part is computed once for the
    levels that share it (DO-365B's three levels differ only in ZTHR).
    """
    s, v = _sv(s, v)
    look_ahead_s = _check_look_ahead(look_ahead_s)
    r2, sv, a, det = _horizontal_terms(s, v)
    sz, vz = s[..., 2], v[..., 2]
    horizontal: dict = {}
    out = []
    for lv in levels:
        vol = lv.volume
        key = (vol.dthr_m, vol.tthr_s, vol.dmod_m, vol.hmd_m)
        if key not in horizontal:
            horizontal[key] = _horizontal_pieces(r2, sv, a, det, vol)
        w0, w1 = _vertical_window(sz, vz, vol, look_ahead_s)
        out.append(_first_interval(horizontal[key], w0, w1)[0])
    return np.stack(out)


def time_to_loss(s, v, volume: WellClear = DO365_PHASE1, look_ahead_s: float = 180.0) -> np.ndarray:
    """Time to loss of well clear on the straight line, s: 0 when lost now, nan for none."""
    return violation_interval(s, v, volume, look_ahead_s)[0]


def tcpa(s, v) -> np.ndarray:
    """Time of horizontal closest approach, s, >= 0 (0 when diverging or not moving)."""
    s, v = _sv(s, v)
    _, sv, a, _ = _horizontal_terms(s, v)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(a > 0, -sv / np.where(a > 0, a, 1.0), 0.0)
    return np.maximum(t, 0.0)


def hmd(s, v, look_ahead_s: float = 180.0) -> np.ndarray:
    """Projected horizontal miss distance within the look-ahead, m."""
    s, v = _sv(s, v)
    t = np.minimum(tcpa(s, v), look_ahead_s)[..., None]
    p = s[..., :2] + v[..., :2] * t
    return np.hypot(p[..., 0], p[..., 1])


def vmd(s, v, look_ahead_s: float = 180.0) -> np.ndarray:
    """Projected vertical miss distance within the look-ahead, m (0 if co-altitude comes first)."""
    s, v = _sv(s, v)
    sz, vz = s[..., 2], v[..., 2]
    converging = sz * vz < 0
    with np.errstate(divide="ignore", invalid="ignore"):
        t_coalt = np.where(converging, -sz / np.where(vz != 0, vz, 1.0), np.inf)
    at_end = np.abs(sz + look_ahead_s * vz)
    return np.where(converging, np.where(t_coalt <= look_ahead_s, 0.0, at_end), np.abs(sz))


def _raw_from_times(t_in, levels, previous):
    """Raw alert level from the per-level times to loss and the previous output level."""
    raw = np.zeros(t_in.shape[1:], dtype=np.int64)
    for k in range(len(levels), 0, -1):
        lv = levels[k - 1]
        horizon = np.where(previous == k, lv.early_s, lv.alerting_time_s)
        alert = (t_in[k - 1] == 0) | (t_in[k - 1] < horizon)
        raw = np.where((raw == 0) & alert, k, raw)
    return raw


def raw_alert_level(
    s, v, levels=DO365B_PHASE1_ALERTS, look_ahead_s: float = 180.0, previous=None
) -> np.ndarray:
    """Alert level 0..len(levels) now, before any filter (int array of the leading shape).

    `previous` (same shape, or None) is the previous output level: where it equals a
    level, that level's early alerting time applies.
    """
    t_in = level_times(s, v, levels, look_ahead_s)
    prev = np.zeros(t_in.shape[1:], dtype=np.int64) if previous is None else np.asarray(previous)
    return _raw_from_times(t_in, levels, prev)


@dataclass(frozen=True)
class AlertFilter:
    """Filters on the raw alert level, per target (DAIDALUS's names in brackets).

    hysteresis_s  [hysteresis_time]: the filter's memory (M-of-N window, persistence
                  timer, the previous level for the early alerting time) is kept only
                  while updates come at most this far apart; 0 keeps no memory between
                  updates except the previous level. None keeps it for ever.
    persistence_s [persistence_time]: a level once raised is held at least this long
                  before a lower level is reported.
    m, n          [alerting_m, alerting_n]: report the highest level reached by at least
                  m of the last n raw levels.
    """

    hysteresis_s: float | None = 0.0
    persistence_s: float = 0.0
    m: int = 1
    n: int = 1

    def __post_init__(self):
        if not (isinstance(self.m, int) and isinstance(self.n, int) and 1 <= self.m <= self.n):
            raise ValueError(
                f"AlertFilter needs integers 1 <= m <= n, got m={self.m!r}, n={self.n!r}"
            )
        if self.persistence_s < 0 or (self.hysteresis_s is not None and self.hysteresis_s < 0):
            raise ValueError("AlertFilter.hysteresis_s and persistence_s must be >= 0")


class AlertState:
    """The alerting state machine for a fixed set of targets (vectorised over them).

    `update(t, s, v)` takes the time (s) and the relative states (shape (n_targets, 3))
    and returns the output alert level per target. A pure state machine: no I/O.
    """

    def __init__(
        self,
        n_targets: int,
        levels=DO365B_PHASE1_ALERTS,
        filt: AlertFilter = AlertFilter(),
        look_ahead_s: float = 180.0,
    ):
        self.levels = tuple(levels)
        self.filt = filt
        self.look_ahead_s = float(look_ahead_s)
        n = int(n_targets)
        self.last_t = np.full(n, np.nan)
        self.last_out = np.full(n, -1, dtype=np.int64)
        self.raised_t = np.full(n, np.nan)  # when the current output level was raised
        self.window = np.full((n, filt.n), -1, dtype=np.int64)

    def update_raw(self, t: float, raw_of_previous) -> np.ndarray:
        """Advance with raw levels computed by `raw_of_previous(previous_output)`."""
        f = self.filt
        prev = np.where(np.isnan(self.last_t) | (self.last_t >= t), -1, self.last_out)
        raw = np.asarray(raw_of_previous(prev), dtype=np.int64)
        # hysteresis: forget the memory after a gap (or when time goes back)
        gap = np.isnan(self.last_t) | (t <= self.last_t)
        if f.hysteresis_s is not None:
            gap = gap | (t - self.last_t > f.hysteresis_s)
        if gap.any():
            # a reset window holds m copies of the current value (it passes at once)
            fresh = np.full((int(gap.sum()), f.n), -1, dtype=np.int64)
            fresh[:, : f.m] = raw[gap, None]
            self.window[gap] = fresh
            # new arrays, never writes into them: the caller keeps the returned levels
            self.last_out = np.where(gap, -1, self.last_out)
            self.raised_t = np.where(gap, np.nan, self.raised_t)
        self.window = np.concatenate([self.window[:, 1:], raw[:, None]], axis=1)
        # M of N: the highest level k with at least m window entries >= k
        top = int(max(self.window.max(initial=0), 0))
        mofn = np.zeros(raw.shape, dtype=np.int64)
        for k in range(1, top + 1):
            mofn = np.where((self.window >= k).sum(axis=1) >= f.m, k, mofn)
        # persistence: do not lower a raised level before persistence_s has passed
        hold = (
            (self.last_out > 0)
            & (mofn < self.last_out)
            & ~np.isnan(self.raised_t)
            & (t - self.raised_t < f.persistence_s)
        )
        out = np.where(hold, self.last_out, mofn)
        raised = (out > 0) & (out > self.last_out) & ~hold
        self.raised_t = np.where(raised, t, self.raised_t)
        self.last_out = out
        self.last_t = np.full_like(self.last_t, float(t))
        return out

    def update(self, t: float, s, v) -> np.ndarray:
        """Output alert level per target at time t for relative states s, v (n, 3)."""
        t_in = level_times(s, v, self.levels, self.look_ahead_s)
        return self.update_raw(t, lambda prev: _raw_from_times(t_in, self.levels, prev))


def _scan_levels(t_in, levels, previous):
    """Output levels (K, N) of the identity filter from per-level times to loss (L, K, N).

    The one dependence on the past is the early alerting time: with p the previous output,
    out[k] = max(g0[k], p if level p's loss is within its early alerting time else 0),
    g0 the level with no early time. Each step is a map of {0..L} to itself; their
    running composition (a prefix scan of log2(K) rounds) gives every step's output.
    """
    n_lv, n_k = t_in.shape[0], t_in.shape[1]
    zero = np.zeros(t_in.shape[1:], dtype=np.int64)
    g0 = _raw_from_times(t_in, levels, zero)  # (K, N)
    maps = np.empty((*g0.shape, n_lv + 1), dtype=np.int64)  # maps[k, i, p] = out | prev p
    maps[..., 0] = g0
    matters = False
    for p in range(1, n_lv + 1):
        lv = levels[p - 1]
        hold = (t_in[p - 1] == 0) | (t_in[p - 1] < lv.early_s)
        held = hold & (g0 < p)  # where a previous level p would be kept
        matters = matters or bool(held.any())
        maps[..., p] = np.where(held, p, g0)
    if not matters:  # no step where the previous level counts: each step's own level
        return g0
    shift = 1
    while shift < n_k:  # maps[k] <- maps[k] o maps[k - shift]
        maps[shift:] = np.take_along_axis(maps[shift:], maps[:-shift], axis=-1)
        shift *= 2
    prev = np.clip(np.asarray(previous, dtype=np.int64), 0, n_lv)
    prev = np.broadcast_to(prev, g0.shape[1:])
    return np.take_along_axis(maps, np.broadcast_to(prev, g0.shape)[..., None], axis=-1)[..., 0]


def _identity(filt: AlertFilter) -> bool:
    return filt.m == 1 and filt.n == 1 and filt.persistence_s == 0


def alert_levels(
    t,
    s,
    v,
    levels=DO365B_PHASE1_ALERTS,
    filt: AlertFilter = AlertFilter(),
    look_ahead_s: float = 180.0,
    previous=None,
    times=None,
) -> np.ndarray:
    """Output alert levels over a time series: t shape (T,), s and v shape (T, N, 3).

    ``times``: `level_times` of the same s, v, levels and look-ahead, if the caller has
    them (they are not recomputed).

    Returns int array (T, N). ``previous`` (N,) is the output level at the update before
    the first row (None: no previous update), so a long series can be taken in batches.
    The per-level times to loss are computed for all samples at once; with the identity
    filter (m = n = 1, no persistence) the early alerting times are applied by a prefix
    scan, otherwise the `AlertState` machine steps through time.
    """
    s, v = _sv(s, v)
    t = np.asarray(t, dtype=float)
    if s.ndim != 3 or s.shape[0] != t.shape[0] or v.shape != s.shape:
        raise ValueError(
            f"alert_levels needs t (T,) and s, v (T, N, 3), got {t.shape}, {s.shape}, {v.shape}"
        )
    levels = tuple(levels)
    if t.shape[0] == 0:
        return np.zeros(s.shape[:2], dtype=np.int64)
    t_in = level_times(s, v, levels, look_ahead_s) if times is None else times  # (L, T, N)
    prev0 = np.zeros(s.shape[1], dtype=np.int64) if previous is None else previous
    if _identity(filt):
        return _scan_levels(t_in, levels, prev0)
    state = AlertState(s.shape[1], levels, filt, look_ahead_s)
    if previous is not None:
        state.last_out = np.asarray(previous, dtype=np.int64).copy()
        state.last_t = np.full(s.shape[1], t[0] - 1.0)
    out = np.zeros(s.shape[:2], dtype=np.int64)
    for k in range(t.shape[0]):
        tk = t_in[:, k]

        def raw(prev, tk=tk):
            return _raw_from_times(tk, levels, prev)

        out[k] = state.update_raw(float(t[k]), raw)
    return out
