"""Intruders from MIT Lincoln Laboratory's uncorrelated encounter model, paired with the own UAV.

The model
---------
``uncor_1200code_v2p1.txt`` (package data, ``cosim/studies/data/uncor/``, BSD-2 with its
distribution statement) is a dynamic Bayesian network over seven variables: geographic
domain G, airspace class A, altitude layer L (500-1200-3000-5000-12500 ft AGL), airspeed
v (kt), acceleration v-dot (kt/s), vertical rate h-dot (ft/min) and turn rate psi-dot
(deg/s). :mod:`cosim.studies.bayesnet` reads and samples it; this module converts the
model's units to SI once (:data:`KT_MPS`, :data:`FT_M`, :data:`FPM_MPS`) and builds
encounters.

An intruder
-----------
1. The initial network is sampled ancestrally (Dirichlet pseudo-count 0, the model's
   default), conditioned on the altitude layer of the own UAV's altitude when it lies in
   the model's 500-12,500 ft (rejection: the other variables keep their conditional
   distribution given that layer). Bins become values uniformly within their edges, the
   "no manoeuvre" bins (|v-dot| < 0.25 kt/s, |h-dot| < 250 ft/min, |psi-dot| < 1.5 deg/s)
   exactly 0.
2. Every second the transition network draws the next bins of v-dot, h-dot and psi-dot
   given the previous ones (and L, v, A, which do not change); a variable whose bin
   changed takes a new value in its new bin; one whose bin stayed takes a new value in
   that bin with the file's resample probability per second (0.0125 for v-dot, 0.0369
   for h-dot, 0.0771 for psi-dot), otherwise keeps its value. The rates are thus
   piecewise constant between whole seconds: the manoeuvre schedule.
3. The speed follows from the acceleration; a track whose speed leaves
   [``min_speed_kt``, 300 kt] or whose vertical rate reaches its speed is drawn again.

Pairing (importance sampling)
-----------------------------
The own UAV keeps its scenario (straight and level at its speed, on a random heading).
At the time of closest approach ``t_cpa`` the intruder's heading relative to the own is
drawn with density proportional to the relative speed there (rejection against the
head-on relative speed: encounters happen at the rate the aircraft close). The signed
horizontal miss distance (HMD, across the horizontal relative velocity) and the vertical
miss distance (VMD, intruder minus own) are drawn from *proposal* distributions that
favour close encounters (piecewise uniform; by default MIT LL's example proposal:
HMD bins at +-500, +-1500, +-18,240 ft with relative densities 1, 1/1.25, 1/1.5; VMD
bins at +-100, +-500, +-1500 ft with 1, 1/1.5, 1/2), and the intruder's track is rotated
and moved so that it is at that offset at ``t_cpa``. The *nominal* distributions are
uniform over the same ranges (uncorrelated traffic is locally uniform in space), so the
encounter's importance weight is::

    w = mean relative speed over all relative headings
        x (nominal HMD density / proposal HMD density)
        x (nominal VMD density / proposal VMD density)

(the first factor, ``4 sqrt(A) E(4 V u / A) / (2 pi)`` with ``A = (V + u)^2 + dz^2``,
``E`` the complete elliptic integral of the second kind, is how often an intruder of
that speed meets the own UAV). Every study metric is weighted by ``w``
(:mod:`cosim.studies.metrics`). An encounter whose flown geometry misses the drawn one
(the true HMD off by more than 500 ft or the VMD there by more than 20 ft: a manoeuvre
near the CPA), or that starts with less than 1.5 nmi and 800 ft separation or inside
1.5 times the target's region, is drawn again (new heading, HMD, VMD), as MIT LL's tool
does.

Written from MIT LL's public documentation and MATLAB tools (em-model-manned-bayes,
em-pairing-uncor-importancesampling), without their code.
"""

from __future__ import annotations

import concurrent.futures
import functools
import importlib.resources
import itertools
import math
import multiprocessing
import os
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.special import ellipe

from cosim.errors import InputError
from cosim.studies.bayesnet import EncounterModel, Uniforms, read_model

__all__ = [
    "FPM_MPS",
    "FT_M",
    "KT_MPS",
    "MODEL_FILE",
    "PROPOSALS",
    "UNCOR_LABEL_COLUMNS",
    "IntruderTrack",
    "Pairing",
    "UncorConfig",
    "generate_uncor",
    "generate_uncor_many",
    "mean_relative_speed",
    "model_path",
    "pair",
    "piecewise_density",
    "sample_intruder",
    "track_positions",
    "uncor_model",
]

KT_MPS = 1852.0 / 3600.0  # knot -> m/s
FT_M = 0.3048  # foot -> m
FPM_MPS = FT_M / 60.0  # ft/min -> m/s
NMI_M = 1852.0

MODEL_FILE = "uncor_1200code_v2p1.txt"

UNCOR_LABEL_COLUMNS = (
    "encounter",
    "kind",
    "n_targets",
    "own_speed_mps",
    "intruder_speed_mps",
    "closing_speed_mps",
    "min_semi_axis_m",
    "t_cpa_s",
    "hmd_m",
    "vmd_m",
    "weight",
    "airspace",
    "altitude_layer",
    "n_manoeuvres",
    "dropped_manoeuvres",
)


def model_path() -> str:
    """Path of the packaged parameter file."""
    return str(importlib.resources.files("cosim.studies") / "data" / "uncor" / MODEL_FILE)


@functools.cache
def uncor_model(path: str | None = None) -> EncounterModel:
    """The uncorrelated model (read once per process), checked for its seven variables."""
    model = read_model(path or model_path())
    for label in ("L", "v", "\\dot v", "\\dot h", "\\dot \\psi"):
        model.index(label)
    return model


# --------------------------------------------------------------------------- intruder


@dataclass(frozen=True)
class IntruderTrack:
    """One intruder drawn from the model, in SI units.

    ``at_s`` are the whole seconds where the rates change (the first is 0); the rate
    arrays hold the value from that breakpoint on. ``turn_rate_dps`` is positive
    counter-clockwise seen from above (the ENU convention; the model's psi-dot is
    positive clockwise, as headings are)."""

    bins: tuple[int, ...]  # 0-based initial-network bins
    altitude_ft: float  # drawn within the altitude layer
    speed_mps: float  # initial horizontal speed
    at_s: np.ndarray
    turn_rate_dps: np.ndarray
    vertical_rate_mps: np.ndarray
    accel_mps2: np.ndarray
    per_second: np.ndarray = field(repr=False)  # (T, 3): dv kt/s, dh ft/min, dpsi deg/s
    dropped: int = 0  # rate changes left out to fit ``max_breakpoints``


def _cap(series: np.ndarray, max_breakpoints: int) -> tuple[np.ndarray, int]:
    """Hold the rates from the ``max_breakpoints``-th change on; the changes dropped."""
    change = np.flatnonzero(np.any(series[1:] != series[:-1], axis=1)) + 1
    keep = max(0, max_breakpoints - 1)  # the first breakpoint is at 0 s
    if change.size <= keep:
        return series, 0
    out = series.copy()
    cut = change[keep]
    out[cut:] = series[cut - 1]
    return out, int(change.size - keep)


def _rates_series(
    model: EncounterModel, rng: np.random.Generator, bins: np.ndarray, values, duration_s: int
):
    """(T, 3) per-second values of the dynamic variables (model units) and their bins."""
    dyn = [a for a, _ in model.temporal]
    rates = model.resample_rates
    out = np.empty((duration_s, len(dyn)))
    out[0] = values
    cur = [int(b) for b in bins]
    vals = [float(v) for v in values]
    rate = [float(rates[i]) for i in dyn]
    m = model.transition_size
    draws = Uniforms(rng, duration_s * (m + len(dyn)))  # rng's own draws, read ahead
    try:
        for t in range(1, duration_s):
            nxt = model.step_uniforms(draws.take(m), cur)
            for k, i in enumerate(dyn):
                if nxt[i] != cur[i] or draws.random() < rate[k]:
                    vals[k] = model.value_of_bin(draws, i, nxt[i])
            cur = nxt
            out[t] = vals
    finally:
        draws.close()
    return out


def sample_intruder(
    rng: np.random.Generator,
    duration_s: float,
    *,
    layer: int | None = None,
    min_speed_kt: float = 10.0,
    max_speed_mps: float = math.inf,
    manoeuvres: bool = True,
    max_breakpoints: int | None = None,
    model: EncounterModel | None = None,
    max_tries: int = 10_000,
) -> IntruderTrack:
    """Draw one intruder (module notes); ``layer`` (0-based) conditions the altitude layer.

    With ``manoeuvres=False`` the intruder flies at constant velocity (its initial speed
    and vertical rate; no turn, no acceleration; the transition network is not
    stepped). ``max_breakpoints`` caps the schedule (the plant's slots per target): the
    rates after the last kept breakpoint are held, and ``dropped`` counts the changes
    left out."""
    model = model or uncor_model()
    iL, iv = model.index("L"), model.index("v")
    idv, idh, ipsi = model.index("\\dot v"), model.index("\\dot h"), model.index("\\dot \\psi")
    dyn = [a for a, _ in model.temporal]
    if sorted(dyn) != sorted([idv, idh, ipsi]):
        raise InputError(f"{model.path}: the dynamic variables must be v-dot, h-dot, psi-dot")
    T = max(1, math.ceil(duration_s))
    v_max_kt = float(model.boundaries[iv][-1])
    pool: list[np.ndarray] = []
    for _ in range(max_tries):
        while not pool:  # initial states in blocks (the layer condition rejects most)
            block = model.sample_initial_bins(rng, 64)
            pool = [b for b in block if layer is None or b[iL] == layer][::-1]
        bins = pool.pop()
        vals = [model.value_of_bin(rng, i, int(bins[i])) for i in dyn]
        v_kt = model.value_of_bin(rng, iv, int(bins[iv]))
        alt_ft = model.value_of_bin(rng, iL, int(bins[iL]))
        dropped = 0
        if manoeuvres:
            series = _rates_series(model, rng, bins, vals, T)
            if max_breakpoints is not None:
                series, dropped = _cap(series, max_breakpoints)
        else:  # constant velocity: the initial speed and vertical rate, no turn, no accel
            still = [v if i == idh else 0.0 for i, v in zip(dyn, vals, strict=True)]
            series = np.tile(np.array(still), (T, 1))
        k_dv, k_dh, k_psi = (dyn.index(i) for i in (idv, idh, ipsi))
        dh = series[:, k_dh] * FPM_MPS
        v0 = v_kt * KT_MPS
        if abs(dh[0]) >= v0:
            continue
        u0 = math.sqrt(v0**2 - dh[0] ** 2)  # horizontal speed
        accel = series[:, k_dv] * KT_MPS
        speed = u0 + np.concatenate([[0.0], np.cumsum(accel)])  # at whole seconds
        if speed.min() < min_speed_kt * KT_MPS or speed.max() > v_max_kt * KT_MPS:
            continue
        if np.any(np.abs(dh) >= speed[:-1]) or np.any(np.abs(dh) >= speed[1:]):
            continue
        if np.any(np.hypot(speed[:-1], dh) >= max_speed_mps) or np.any(
            np.hypot(speed[1:], dh) >= max_speed_mps
        ):
            continue
        turn = 0.0 - series[:, k_psi]  # clockwise heading rate -> counter-clockwise yaw rate
        change = np.ones(T, dtype=bool)
        change[1:] = np.any(series[1:] != series[:-1], axis=1)
        at = np.flatnonzero(change)
        return IntruderTrack(
            bins=tuple(int(b) for b in bins),
            altitude_ft=alt_ft,
            speed_mps=u0,
            at_s=at.astype(float),
            turn_rate_dps=turn[at],
            vertical_rate_mps=dh[at],
            accel_mps2=accel[at],
            per_second=series,
            dropped=dropped,
        )
    raise InputError(f"uncor: no acceptable intruder in {max_tries} draws (layer {layer})")


def track_positions(track: IntruderTrack, t: np.ndarray, heading0: float = 0.0) -> np.ndarray:
    """Positions (len(t), 3) of ``track`` started at the origin on ``heading0`` (rad,
    counter-clockwise from +x), exact for its piecewise-constant rates; and the states.

    Returns ``(pos, vel)``: velocity (len(t), 3) too."""
    t = np.asarray(t, dtype=float)
    pos = np.zeros((t.size, 3))
    vel = np.zeros((t.size, 3))
    starts = [*track.at_s.tolist(), math.inf]
    c = 0j
    z = 0.0
    th = heading0
    u = track.speed_mps
    for k in range(len(track.at_s)):
        t0, t1 = starts[k], starts[k + 1]
        w = math.radians(track.turn_rate_dps[k])
        a = float(track.accel_mps2[k])
        vz = float(track.vertical_rate_mps[k])
        sel = (t >= t0) & (t < t1) if k + 1 < len(track.at_s) else t >= t0
        if k == 0:
            sel |= t < t0

        def F(tau, w=w, a=a, u=u):
            if abs(w) < 1e-9:
                return u * tau + a * tau**2 / 2 + 1j * w * (u * tau**2 / 2 + a * tau**3 / 3)
            e = np.exp(1j * w * tau)
            return ((u + a * tau) * e - u) / (1j * w) + a * (e - 1) / w**2

        tau = t[sel] - t0
        rot = np.exp(1j * th)
        cc = c + rot * F(tau)
        pos[sel, 0], pos[sel, 1], pos[sel, 2] = cc.real, cc.imag, z + vz * tau
        sp = u + a * tau
        hd = th + w * tau
        vel[sel, 0], vel[sel, 1], vel[sel, 2] = sp * np.cos(hd), sp * np.sin(hd), vz
        if math.isfinite(t1):
            d = t1 - t0
            c = c + rot * F(np.array(d))
            z += vz * d
            th += w * d
            u += a * d
    return pos, vel


# --------------------------------------------------------------------------- pairing


def piecewise_density(edges: Sequence[float], weights: Sequence[float]):
    """A piecewise-uniform density: ``(pdf(x), sample(rng))`` over ``edges`` with the
    relative densities ``weights`` (one per bin)."""
    e = np.asarray(edges, dtype=float)
    w = np.asarray(weights, dtype=float)
    if e.ndim != 1 or e.size != w.size + 1 or np.any(np.diff(e) <= 0) or np.any(w < 0):
        raise InputError(
            f"proposal: {e.size} increasing edges need {e.size - 1} densities >= 0, got {w.size}"
        )
    mass = w * np.diff(e)
    if mass.sum() <= 0:
        raise InputError("proposal: the densities must not all be 0")
    dens = w / mass.sum()
    cdf = np.concatenate([[0.0], np.cumsum(mass / mass.sum())])

    def pdf(x):
        x = np.asarray(x, dtype=float)
        b = np.clip(np.searchsorted(e, x, side="right") - 1, 0, w.size - 1)
        return np.where((x >= e[0]) & (x <= e[-1]), dens[b], 0.0)

    def sample(rng):
        u = rng.random()
        b = min(int(np.searchsorted(cdf, u, side="right") - 1), w.size - 1)
        return float(e[b] + (e[b + 1] - e[b]) * rng.random())

    return pdf, sample


def mean_relative_speed(v_own: float, v_int: float, dz: float) -> float:
    """Mean of the relative speed ``|v_int - v_own|`` over a uniform relative heading,
    for horizontal speeds ``v_own``, ``v_int`` and vertical-rate difference ``dz``."""
    A = (v_own + v_int) ** 2 + dz**2
    if A <= 0:
        return 0.0
    return float(4.0 * math.sqrt(A) * ellipe(4.0 * v_own * v_int / A) / (2.0 * math.pi))


#: Proposal distributions of the signed HMD and VMD (edges ft, relative densities):
#: ``ll`` is MIT LL's example set-up (em-pairing-uncor-importancesampling's
#: UncorVsUncor.ini); ``close`` puts about 17 % of the encounters within 500 ft
#: horizontally and 25 % within 100 ft vertically, for NMAC and risk-ratio studies.
PROPOSALS = {
    "ll": (
        (-18240.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 18240.0),
        (1 / 1.5, 1 / 1.25, 1.0, 1.0, 1 / 1.25, 1 / 1.5),
        (-1500.0, -500.0, -100.0, 0.0, 100.0, 500.0, 1500.0),
        (1 / 2, 1 / 1.5, 1.0, 1.0, 1 / 1.5, 1 / 2),
    ),
    "close": (
        (-18240.0, -4000.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 4000.0, 18240.0),
        (0.05, 0.3, 1.0, 1.0, 1.0, 1.0, 0.3, 0.05),
        (-1500.0, -500.0, -100.0, 0.0, 100.0, 500.0, 1500.0),
        (0.1, 0.5, 1.0, 1.0, 0.5, 0.1),
    ),
}


@dataclass(frozen=True)
class UncorConfig:
    """What the uncor generator draws from (the own UAV as the uniform model draws it)."""

    duration_s: float = 120.0
    step_s: float = 0.02
    speed_mps: tuple[float, float] = (60.0, 150.0)  # own speed
    semi_axis_m: tuple[float, float] = (150.0, 600.0)
    cpa_fraction: tuple[float, float] = (0.45, 0.7)
    altitude_m: float = 3000.0
    hmd_edges_ft: tuple[float, ...] = PROPOSALS["ll"][0]
    hmd_weights: tuple[float, ...] = PROPOSALS["ll"][1]
    vmd_edges_ft: tuple[float, ...] = PROPOSALS["ll"][2]
    vmd_weights: tuple[float, ...] = PROPOSALS["ll"][3]
    min_speed_kt: float = 10.0
    manoeuvres: bool = True
    max_breakpoints: int | None = None  # the plant's manoeuvre slots per target
    # the project's guidance avoids only slower targets: draw intruders slower than the
    # own UAV (this fraction of its speed) throughout, unless False
    slower_than_own: bool = True
    slower_factor: float = 0.99
    min_start_range_nmi: float = 1.5
    min_start_dz_ft: float = 800.0

    def check(self) -> None:
        for name in ("speed_mps", "semi_axis_m", "cpa_fraction"):
            lo, hi = getattr(self, name)
            if not 0 < lo <= hi:
                raise InputError(f"uncor: {name} must be 0 < LOW <= HIGH, got {lo}, {hi}")
        if not self.cpa_fraction[1] < 1:
            raise InputError("uncor: cpa_fraction must stay below 1 (the CPA inside the run)")
        piecewise_density(self.hmd_edges_ft, self.hmd_weights)
        piecewise_density(self.vmd_edges_ft, self.vmd_weights)


@dataclass(frozen=True)
class Pairing:
    """Where the intruder was put: its start state, the drawn miss distances, the weight."""

    position_m: np.ndarray
    velocity_mps: np.ndarray
    hmd_m: float  # drawn, signed
    vmd_m: float  # drawn, intruder minus own
    weight: float
    relative_heading_rad: float
    flown_hmd_m: float  # along the nominal paths
    flown_vmd_m: float


def pair(
    rng: np.random.Generator,
    track: IntruderTrack,
    own0: np.ndarray,
    own_vel: np.ndarray,
    t_cpa: float,
    cfg: UncorConfig,
    semi_axes: np.ndarray,
    max_tries: int = 1000,
) -> Pairing | None:
    """Place ``track`` against the straight own path (module notes); None if no draw fits."""
    hmd_pdf, hmd_draw = piecewise_density(np.array(cfg.hmd_edges_ft) * FT_M, cfg.hmd_weights)
    vmd_pdf, vmd_draw = piecewise_density(np.array(cfg.vmd_edges_ft) * FT_M, cfg.vmd_weights)
    hmd_nom = 1.0 / ((cfg.hmd_edges_ft[-1] - cfg.hmd_edges_ft[0]) * FT_M)
    vmd_nom = 1.0 / ((cfg.vmd_edges_ft[-1] - cfg.vmd_edges_ft[0]) * FT_M)
    dt = 0.1
    tg = dt * np.arange(round(cfg.duration_s / dt) + 1)
    local, lvel = track_positions(track, tg)
    k_cpa = round(t_cpa / dt)
    t_cpa = tg[k_cpa]
    p_T, v_T = local[k_cpa], lvel[k_cpa]
    th_T = math.atan2(v_T[1], v_T[0])
    u_T = math.hypot(v_T[0], v_T[1])
    V = math.hypot(own_vel[0], own_vel[1])
    psi = math.atan2(own_vel[1], own_vel[0])
    vz_rel = v_T[2] - own_vel[2]
    vmax = math.sqrt((V + u_T) ** 2 + vz_rel**2)
    own = own0[None, :] + own_vel[None, :] * tg[:, None]
    mean_vrel = mean_relative_speed(V, u_T, vz_rel)
    for _ in range(max_tries):
        while True:  # relative heading with density proportional to the relative speed
            d = rng.uniform(-math.pi, math.pi)
            vr = math.sqrt(V**2 + u_T**2 - 2 * V * u_T * math.cos(d) + vz_rel**2)
            if rng.random() * vmax <= vr:
                break
        hmd = hmd_draw(rng)
        vmd = vmd_draw(rng)
        th_i = psi + d
        rot = th_i - th_T
        c, s = math.cos(rot), math.sin(rot)
        R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        path = (local - p_T) @ R.T
        vels = lvel @ R.T
        vrel_h = np.array([vels[k_cpa, 0] - own_vel[0], vels[k_cpa, 1] - own_vel[1]])
        nrm = np.linalg.norm(vrel_h)
        if nrm < 1e-9:
            continue
        n_hat = np.array([-vrel_h[1], vrel_h[0]]) / nrm
        anchor = own[k_cpa] + np.array([hmd * n_hat[0], hmd * n_hat[1], vmd])
        path = path + anchor
        rel = path - own
        h = np.hypot(rel[:, 0], rel[:, 1])
        k = int(np.argmin(h))
        flown_h, flown_v = float(h[k]), float(rel[k, 2])
        if abs(flown_h - abs(hmd)) > 500 * FT_M or abs(abs(flown_v) - abs(vmd)) > 20 * FT_M:
            continue
        r0 = own[0] - path[0]
        if (
            math.hypot(r0[0], r0[1]) < cfg.min_start_range_nmi * NMI_M
            and abs(r0[2]) < cfg.min_start_dz_ft * FT_M
        ):
            continue
        if float(np.sum((r0 / semi_axes) ** 2)) < 1.5**2:
            continue
        w = mean_vrel * hmd_nom / float(hmd_pdf(hmd)) * vmd_nom / float(vmd_pdf(vmd))
        return Pairing(
            position_m=path[0],
            velocity_mps=vels[0],
            hmd_m=hmd,
            vmd_m=vmd,
            weight=w,
            relative_heading_rad=d,
            flown_hmd_m=flown_h,
            flown_vmd_m=flown_v,
        )
    return None


# --------------------------------------------------------------------------- encounters


def _layer_of(model: EncounterModel, altitude_m: float) -> int | None:
    edges = model.boundaries[model.index("L")]
    alt_ft = altitude_m / FT_M
    if edges is None or not edges[0] <= alt_ft <= edges[-1]:
        return None
    return int(min(np.searchsorted(edges, alt_ft, side="right") - 1, edges.size - 2))


def manoeuvre_list(track: IntruderTrack) -> list[dict[str, float]]:
    """The track's schedule in the scenario's ``targets[].manoeuvres`` form."""
    return [
        {
            "at_s": float(track.at_s[k]),
            "turn_rate_dps": round(float(track.turn_rate_dps[k]), 9),
            "vertical_rate_mps": round(float(track.vertical_rate_mps[k]), 9),
            "accel_mps2": round(float(track.accel_mps2[k]), 9),
        }
        for k in range(len(track.at_s))
    ]


def generate_uncor(index: int, seed: int, cfg: UncorConfig = UncorConfig()):
    """Encounter ``index`` of ``seed`` (deterministic): an
    :class:`cosim.studies.encounters.Encounter` with one intruder from the model."""
    from cosim.studies.encounters import Encounter

    model = uncor_model()
    rng = np.random.default_rng([int(seed), int(index), 0x0C0E])
    T = cfg.duration_s
    V = rng.uniform(*cfg.speed_mps)
    psi = rng.uniform(0, 2 * math.pi)
    own_vel = V * np.array([math.cos(psi), math.sin(psi), 0.0])
    own0 = np.array([0.0, 0.0, cfg.altitude_m])
    t_cpa = rng.uniform(*cfg.cpa_fraction) * T
    layer = _layer_of(model, cfg.altitude_m)
    for _ in range(1000):
        track = sample_intruder(
            rng,
            T,
            layer=layer,
            min_speed_kt=cfg.min_speed_kt,
            max_speed_mps=cfg.slower_factor * V if cfg.slower_than_own else math.inf,
            manoeuvres=cfg.manoeuvres,
            max_breakpoints=cfg.max_breakpoints,
        )
        a = rng.uniform(*cfg.semi_axis_m)
        axes = np.array([a, a * rng.uniform(0.7, 1.0), a * rng.uniform(0.3, 0.7)])
        placed = pair(rng, track, own0, own_vel, t_cpa, cfg, axes)
        if placed is not None:
            break
    else:  # pragma: no cover (configurations that never fit)
        raise InputError(f"uncor encounter {index}: cannot place an intruder in 1000 draws")
    target: dict[str, Any] = {
        "name": "t1",
        "position_m": [round(float(x), 6) for x in placed.position_m],
        "velocity_mps": [round(float(x), 9) for x in placed.velocity_mps],
        "semi_axes_m": [round(float(x), 6) for x in axes],
    }
    if cfg.manoeuvres:
        target["manoeuvres"] = manoeuvre_list(track)
    scenario = {
        "name": f"enc-uncor-{index:05d}",
        "description": f"uncorrelated-model encounter {index}, seed {seed}",
        "ownship": {
            "position_m": [float(x) for x in own0],
            "velocity_mps": [round(float(x), 9) for x in own_vel],
        },
        "targets": [target],
        "guidance": {"margin": "auto"},
        "simulation": {"step_s": cfg.step_s, "duration_s": T},
        "log": {"mcap": False},
    }
    vrel = placed.velocity_mps - own_vel
    labels = {
        "encounter": index,
        "kind": "uncor",
        "n_targets": 1,
        "own_speed_mps": round(V, 3),
        "intruder_speed_mps": round(float(np.linalg.norm(placed.velocity_mps)), 3),
        "closing_speed_mps": round(float(np.linalg.norm(vrel)), 3),
        "min_semi_axis_m": round(float(axes.min()), 3),
        "t_cpa_s": round(t_cpa, 3),
        "hmd_m": round(placed.hmd_m, 3),
        "vmd_m": round(placed.vmd_m, 3),
        "weight": float(placed.weight),
        "airspace": int(track.bins[model.index("A")]) + 1,
        "altitude_layer": int(track.bins[model.index("L")]) + 1,
        "n_manoeuvres": len(track.at_s) - 1 if cfg.manoeuvres else 0,
        "dropped_manoeuvres": track.dropped,
    }
    return Encounter(index=index, kind="uncor", scenario=scenario, labels=labels)


#: `generate_uncor_many` draws up to this many encounters in its own process; more, in a
#: pool of processes, one a core (100,000 took about 9.5 min in one)
SERIAL_DRAWS = 4_000


def _draw_range(start: int, stop: int, seed: int, cfg: UncorConfig) -> list:
    return [generate_uncor(i, seed, cfg) for i in range(start, stop)]


def generate_uncor_many(
    n: int, seed: int, cfg: UncorConfig = UncorConfig(), processes: int | None = None
) -> list:
    """``n`` uncor encounters (encounter ``i`` the same whatever ``n`` is: each is drawn
    from its own seeded generator, :func:`generate_uncor`).

    ``processes``: how many processes draw them (None: one a usable core once ``n``
    exceeds `SERIAL_DRAWS`, else this one); the encounters are the same either way, in
    order."""
    from cosim.studies.encounters import MAX_ENCOUNTERS

    if not 1 <= n <= MAX_ENCOUNTERS:
        raise InputError(f"--n must be from 1 to {MAX_ENCOUNTERS:,}, got {n:,}")
    cfg.check()
    if processes is None:
        processes = len(os.sched_getaffinity(0)) if n > SERIAL_DRAWS else 1
    processes = max(1, min(int(processes), n))
    if processes == 1:
        return _draw_range(0, n, seed, cfg)
    # a few pieces a process, so that none waits long for the last; spawned, so that a
    # caller's threads (a Dask client) are not forked
    edges = np.linspace(0, n, 4 * processes + 1).round().astype(int).tolist()
    pieces = [(a, b) for a, b in itertools.pairwise(edges) if b > a]
    ctx = multiprocessing.get_context("spawn")
    out: list = []
    try:
        with concurrent.futures.ProcessPoolExecutor(processes, mp_context=ctx) as pool:
            futures = [pool.submit(_draw_range, a, b, seed, cfg) for a, b in pieces]
            for fut in futures:
                out.extend(fut.result())
    except concurrent.futures.process.BrokenProcessPool:
        # a main module the spawned processes cannot import (a script read from stdin):
        # the same encounters, drawn here
        return _draw_range(0, n, seed, cfg)
    return out
