"""Microseconds per call of the guidance library, and the Lagrange reference's success rate.

Prints the median time per call of:

- the conflict test (eq. 6): `conflict` for one target, `conflicts` vectorised over 1
  and 32 targets;
- the global grazing solve: one call (`grazing_direction`) and vectorised over all the
  geometries (`grazing_directions`, per geometry);
- `resolve` in exact mode with 1, 2, 8 and 32 targets (random encounters with at least
  one conflict on the nominal path, a look-ahead of 120 s as in the scenarios), and for
  1 target also what `guidance.flight.FlightComputer.guide` adds on top (the decision
  confined to a 45 deg flight-path band by `constrain_flight_path`): issue 17's budget
  for one target is three simulate_fmu steps (about 27 us here);
- the paper's Lagrange system (`lagrange_grazing`, scipy's root finder) on N random
  geometries (default 10,000), with its success rate against the global solve: a run
  succeeds when it converged to a forward grazing point whose u . v equals the global
  maximum (to 1e-9). The global solve itself is checked on every geometry: unit norm,
  tangency (B^2 - AC, in coordinates where the ellipsoid is the unit sphere, below 1e-9
  of |q|^2) and no sample of the grazing curve (2048 angles) better than it.

Target: the global solve at least 50x faster than Lagrange and right on every geometry.
Times are medians over single calls (time.perf_counter_ns around each); the machine may
be shared, so the absolute figures are noisy and the medians are the ones to compare.
Run: ``python benchmarks/guidance.py [--geometries N] [--seed S]``.
"""

from __future__ import annotations

import argparse
import math
import os
import pathlib
import statistics
import sys
import time

# run as a script, this file's folder comes first on sys.path and its name would shadow
# the guidance package
_HERE = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]

import numpy as np  # noqa: E402

from guidance import (  # noqa: E402
    conflict,
    conflicts,
    grazing_direction,
    grazing_directions,
    lagrange_grazing,
    resolve,
)
from guidance.cones import make_cones  # noqa: E402
from guidance.envelope import constrain_flight_path  # noqa: E402


def _median_us(fn, args_list, repeat: int = 1) -> float:
    times = []
    for _ in range(repeat):
        for args in args_list:
            t0 = time.perf_counter_ns()
            fn(*args)
            times.append(time.perf_counter_ns() - t0)
    return statistics.median(times) / 1000.0


def _geometries(rng: np.random.Generator, n: int):
    """n random (r, v, s): axes 135 m to 7.4 km, the point 1.05 to 20 'radii' out."""
    s = 1000.0 * np.exp(rng.uniform(-2.0, 2.0, (n, 3)))
    d = rng.normal(size=(n, 3))
    r = d / np.sqrt(np.sum((d / s) ** 2, axis=1))[:, None] * rng.uniform(1.05, 20.0, (n, 1))
    v = rng.normal(size=(n, 3)) * 150.0
    return r, v, s


def _curve_best(r, v, s, m: int = 2048) -> np.ndarray:
    """Best u . v/|v| over m samples of each grazing curve (vectorised in chunks)."""
    out = np.empty(r.shape[0])
    phi = np.arange(m) * (2.0 * math.pi / m)
    c, sn = np.cos(phi)[None, :, None], np.sin(phi)[None, :, None]
    for a in range(0, r.shape[0], 500):
        b = slice(a, a + 500)
        cones = make_cones(r[b], s[b])
        w = (-cones.cos_a[:, None] * cones.qh)[:, None, :] + cones.sin_a[:, None, None] * (
            c * cones.e1[:, None, :] + sn * cones.e2[:, None, :]
        )
        u = w * s[b][:, None, :]
        u /= np.linalg.norm(u, axis=2)[..., None]
        vh = v[b] / np.linalg.norm(v[b], axis=1)[:, None]
        out[b] = np.einsum("kmi,ki->km", u, vh).max(axis=1)
    return out


def _encounters(rng: np.random.Generator, k: int, n: int):
    """n resolve() argument sets with k targets, the first one on the nominal path."""
    sets = []
    V, p, nominal = 150.0, np.zeros(3), np.array([1.0, 0.0, 0.0])
    while len(sets) < n:
        P = np.column_stack(
            [rng.uniform(3e3, 3e4, k), rng.uniform(-8e3, 8e3, k), rng.uniform(-8e3, 8e3, k)]
        )
        S = rng.uniform(300.0, 1500.0, (k, 3))
        VT = rng.normal(size=(k, 3)) * 30.0
        P[0] = [rng.uniform(4e3, 8e3), rng.uniform(-300, 300), rng.uniform(-300, 300)]
        S[0], VT[0] = rng.uniform(800.0, 1500.0), 0.0  # stationary, wide: a sure conflict
        if np.any(np.sum((P / S) ** 2, axis=1) < 1.0):
            continue
        sets.append((p, V, nominal, P, VT, S))
    return sets


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--geometries", type=int, default=10_000, help="Lagrange runs (10,000)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    print(f"guidance benchmark: medians over single calls, {os.cpu_count()} cores")
    print("note: the machine may be shared with other jobs; absolute times are noisy\n")

    # -- conflict test
    r, v, s = _geometries(rng, 2000)
    one = [(r[i], v[i], s[i]) for i in range(2000)]
    t_scalar = _median_us(conflict, one)
    t_vec1 = _median_us(
        conflicts, [(r[i : i + 1], v[i : i + 1], s[i : i + 1]) for i in range(2000)]
    )
    t_vec32 = _median_us(
        conflicts,
        [(r[i : i + 32], v[i : i + 32], s[i : i + 32]) for i in range(0, 2000 - 32, 32)],
        repeat=5,
    )
    print("conflict test (eq. 6)")
    print(f"  conflict(), 1 target              {t_scalar:8.2f} us")
    print(f"  conflicts(), 1 target             {t_vec1:8.2f} us")
    print(f"  conflicts(), 32 targets           {t_vec32:8.2f} us  ({t_vec32 / 32:.2f} us/target)")

    # -- grazing: global solve and Lagrange on the same geometries
    n = args.geometries
    r, v, s = _geometries(rng, n)
    glob = np.empty((n, 3))
    t_glob = []
    for i in range(n):
        t0 = time.perf_counter_ns()
        glob[i] = grazing_direction(r[i], v[i], s[i])
        t_glob.append(time.perf_counter_ns() - t0)
    vh = v / np.linalg.norm(v, axis=1)[:, None]
    f_glob = np.einsum("ki,ki->k", glob, vh)
    q = r / s
    w = glob / s
    w /= np.linalg.norm(w, axis=1)[:, None]
    qq = np.einsum("ki,ki->k", q, q)
    tangency = np.abs(np.einsum("ki,ki->k", q, w) ** 2 - (qq - 1.0)) / qq
    unit = np.abs(np.linalg.norm(glob, axis=1) - 1.0)
    best = _curve_best(r, v, s)
    glob_right = (unit < 1e-12) & (tangency < 1e-9) & (f_glob >= best - 1e-12)

    t_lag, lag_ok, lag_conv, lag_back = [], 0, 0, 0
    for i in range(n):
        t0 = time.perf_counter_ns()
        res = lagrange_grazing(r[i], v[i], s[i])
        t_lag.append(time.perf_counter_ns() - t0)
        lag_conv += res.converged
        lag_back += res.converged and not res.forward
        if res.converged and res.forward and res.tangency < 1e-9:
            lag_ok += abs(float(res.direction @ vh[i]) - f_glob[i]) <= 1e-9
    batch = []
    for _ in range(3):
        t0 = time.perf_counter_ns()
        many = grazing_directions(r, v, s)
        batch.append((time.perf_counter_ns() - t0) / n)
    tb = statistics.median(batch) / 1000.0
    many_right = np.abs(np.einsum("ki,ki->k", many, vh) - f_glob) <= 1e-9
    tg = statistics.median(t_glob) / 1000.0
    tl = statistics.median(t_lag) / 1000.0
    print(f"\ngrazing direction on {n} random geometries")
    print(
        f"  global solve, one call            {tg:8.2f} us   right on "
        f"{int(glob_right.sum())}/{n} (unit, tangent, no curve sample better)"
    )
    print(
        f"  global solve, vectorised          {tb:8.2f} us   per geometry (grazing_directions "
        f"on all {n}; the same optimum on {int(many_right.sum())}/{n})"
    )
    print(
        f"  Lagrange (eq. 9-10, scipy root)   {tl:8.2f} us   right on {lag_ok}/{n} "
        f"({100.0 * lag_ok / n:.1f} %): converged {lag_conv}, of which {lag_back} on the "
        f"backward nappe"
    )
    for label, t in (("one call", tg), ("vectorised", tb)):
        verdict = "met" if tl / t >= 50.0 and glob_right.all() else "NOT met"
        print(
            f"  global ({label}) is {tl / t:.0f}x faster than Lagrange; target (>= 50x and "
            f"right on every geometry): {verdict}"
        )

    # -- exact resolve
    print(
        "\nresolve(mode='exact', look_ahead_s=120), random encounters (targets within 30 km) "
        "with a conflict on the nominal path"
    )
    for k in (1, 2, 8, 32):
        sets = _encounters(rng, k, 300 if k < 32 else 100)
        t = _median_us(lambda *a: resolve(*a, mode="exact", look_ahead_s=120.0), sets)
        kinds: dict[str, int] = {}
        for a in sets:
            dec = resolve(*a, mode="exact", look_ahead_s=120.0)
            key = dec.status if dec.status != "avoiding" else dec.reason.split(" ")[0]
            kinds[key] = kinds.get(key, 0) + 1
        mix = ", ".join(f"{key} {val}" for key, val in sorted(kinds.items()))
        print(f"  {k:2d} targets                        {t:8.1f} us   ({mix})")
        if k == 1:
            tg = _median_us(_guide, sets, repeat=3)
            print(f"   1 target, resolve + envelope      {tg:8.1f} us   (as FlightComputer.guide)")


def _guide(*args):
    """What `FlightComputer.guide` calls in exact mode: resolve, then the envelope."""
    common = dict(look_ahead_s=120.0, margin=1.0, current=args[2])
    dec = resolve(*args, mode="exact", **common)
    return constrain_flight_path(dec, *args, max_flight_path_rad=math.radians(45.0), **common)


if __name__ == "__main__":
    main()
