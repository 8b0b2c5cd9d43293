"""Exact mode's compiled resolution (cosim/kernel/resolve.c) against the numpy code.

The numpy code of guidance.resolution is the oracle: on seeded random encounters of 1 to
16 targets (slower and faster than the own UAV, round and elongated regions, conflicts
and clear paths, finite and infinite look-aheads) every field of the Decision is the
same with the compiled path installed and without it: status, reason, conflicting,
considered and active targets and the entry times exactly, the direction and the turn
to 1e-9, and to 1e-7 at a vertex of two cones: there both paths start from curves
sampled by a BLAS matrix product, whose last bits vary with the BLAS kernel
(OpenBLAS's Haswell and SkylakeX kernels on an AMD EPYC move a vertex direction by up
to 1.3e-8 in either path, the numpy code against itself included).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import guidance.compiled as compiled
from cosim.kernel.binding import library
from cosim.kernel.exact import CompiledExact, install
from cosim.log.reader import read_log
from cosim.run import run_scenario
from cosim.scenario import load_scenario
from guidance import resolve
from guidance.detection import conflicts_arrays


@pytest.fixture
def kernel():
    lib, why = library()
    assert lib is not None, why  # the plant is built with the same compiler: it must load
    assert install()
    return compiled.exact_kernel()


class Counting:
    """The compiled path, counting the calls it decided and declined."""

    def __init__(self, inner: CompiledExact) -> None:
        self.inner = inner
        self.decided = self.declined = 0

    def _count(self, got):
        if got is None:
            self.declined += 1
        else:
            self.decided += 1
        return got

    def resolve(self, *args):
        return self._count(self.inner.resolve(*args))

    def curves(self, *args):
        return self._count(self.inner.curves(*args))


def encounter(rng: np.random.Generator, k: int, speed: float, conflicts: bool):
    """resolve() arguments: k targets, every one in conflict on the nominal path if
    ``conflicts`` (else placed anywhere within 40 km), the own UAV outside every
    margined region."""
    while True:
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        elongation = rng.choice([1.0, 3.0, 12.0])
        S = rng.uniform(300.0, 2000.0, (k, 3)) * np.where(rng.random((k, 3)) < 0.3, elongation, 1)
        VT = rng.normal(0.0, rng.choice([20.0, 40.0, 120.0]), (k, 3))
        if conflicts:
            t_hit = rng.uniform(20.0, 110.0, k)
            inside = rng.uniform(-0.6, 0.6, (k, 3)) * S / math.sqrt(3.0)
            P = (speed * t_hit)[:, None] * n + inside - VT * t_hit[:, None]
        else:
            P = rng.uniform(-4e4, 4e4, (k, 3))
        r = -P
        if np.any(np.sum((r / (1.05 * S)) ** 2, axis=1) <= 1.0):
            continue
        if conflicts:
            Sm = 1.05 * S
            cd = conflicts_arrays(r, speed * n - VT, 1.0 / (Sm * Sm), 120.0)
            if not cd.conflict.all():
                continue
        cur = n + rng.normal(0.0, 0.2, 3)
        return np.zeros(3), speed, n, P, VT, S, cur / np.linalg.norm(cur)


def same(a, b) -> str | None:
    """The first field in which two decisions differ, or None."""
    tol = 1e-7 if a.reason.startswith("vertex") else 1e-9
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if f.name == "direction":
            if np.abs(x - y).max() > tol:
                return f"direction {x} against {y}"
        elif f.name == "t_entry_s":
            if not np.array_equal(x, y, equal_nan=True):
                return f"t_entry_s {x} against {y}"
        elif f.name == "turn_rad":
            if abs(x - y) > tol:
                return f"turn_rad {x} against {y}"
        elif x != y:
            return f"{f.name} {x!r} against {y!r}"
    return None


def both(args, look: float, kernel):
    p, V, n, P, VT, S, cur = args
    kw = dict(mode="exact", look_ahead_s=look, margin=1.05, current=cur)
    compiled.use_exact_kernel(None)
    ref = resolve(p, V, n, P, VT, S, **kw)
    compiled.use_exact_kernel(kernel)
    return ref, resolve(p, V, n, P, VT, S, **kw)


@pytest.mark.parametrize("k", [1, 2, 3, 4, 8, 9, 16])
def test_the_compiled_path_gives_the_numpy_codes_decision(kernel, k):
    rng = np.random.default_rng(20261223 + k)
    counting = Counting(kernel)
    kinds = set()
    for i in range(120 if k < 16 else 40):
        speed = 187.0 if i % 4 else 60.0  # a slow own UAV: faster targets, two branches
        args = encounter(rng, k, speed, conflicts=i % 5 != 0)
        look = 120.0 if i % 3 else math.inf
        ref, got = both(args, look, counting)
        where = same(ref, got)
        assert where is None, f"encounter {i} of {k} targets: {where}"
        kinds.add(ref.reason.split(" ")[0])
    # the compiled path decided nearly every call itself (it declines only the
    # look-ahead-only search and rounding ties), on several kinds of answer
    assert counting.decided >= 0.9 * (counting.decided + counting.declined)
    assert "nominal" in kinds and "single-cone" in kinds
    if k > 1:
        assert "vertex" in kinds


def test_it_declines_inside_a_margin_and_the_numpy_code_recovers(kernel):
    p, V, n = np.zeros(3), 187.0, np.array([1.0, 0.0, 0.0])
    P = np.array([[1000.0, 0.0, 0.0], [5000.0, 100.0, 0.0]])
    VT = np.zeros((2, 3))
    S = np.array([[980.0, 500.0, 500.0], [800.0, 800.0, 800.0]])  # inside the first's margin
    args = (p.tolist(), V, n.tolist(), n.tolist(), P.ravel().tolist(), VT.ravel().tolist())
    assert kernel.resolve(*args, (S * 1.05).ravel().tolist(), 120.0, 2) is None
    ref, got = both((p, V, n, P, VT, S, n), 120.0, kernel)
    assert got.status == ref.status == "recovering"
    assert same(ref, got) is None


def test_a_run_says_which_path_decided(monkeypatch, tmp_path):
    scn = load_scenario("scenarios/two_targets.yaml")
    runs = {}
    for label, env in (("compiled", None), ("numpy", "0")):
        if env is None:
            monkeypatch.delenv("COSIM_EXACT_KERNEL", raising=False)
        else:
            monkeypatch.setenv("COSIM_EXACT_KERNEL", env)
        res = run_scenario(scn, log_dir=tmp_path / label, progress=False)
        runs[label] = res
        prov = read_log(res.log).metadata["provenance"]
        assert prov["exact_kernel"] == label
    compiled.use_exact_kernel(None)
    a, b = (runs[x].targets for x in ("compiled", "numpy"))
    assert [t.name for t in a] == [t.name for t in b] and len(a) == 2
    for x, y in zip(a, b, strict=True):  # the same encounter to the tolerance rule's mm
        assert abs(x.min_miss_distance_m - y.min_miss_distance_m) < 1e-3
        assert x.intruded == y.intruded


def test_threads_calling_at_once_get_their_own_answers(kernel):
    """The C call releases the GIL: each thread keeps its own buffers (a worker with
    several threads runs a case in each)."""
    import concurrent.futures

    rng = np.random.default_rng(7)
    sets = [encounter(rng, 4, 187.0, conflicts=True) for _ in range(40)]

    def solve(args):
        p, V, n, P, VT, S, cur = args
        return resolve(p, V, n, P, VT, S, mode="exact", look_ahead_s=120.0, current=cur)

    alone = [solve(a) for a in sets]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        for _ in range(5):
            together = list(pool.map(solve, sets))
            for a, b in zip(alone, together, strict=True):
                assert same(a, b) is None


def test_the_circle_table_gives_the_angles_own_bits(kernel):
    """Every call reads its sample angles from one table of SAMPLES_MAX (cosim_circle);
    without it (a NULL table) the C code computes cos and sin of its own M angles. The
    answers are the same to the bit, for each M the regions' elongation asks for."""
    rng = np.random.default_rng(11)
    alone = CompiledExact(kernel.library)
    alone._circle_at = None  # NULL: the angles computed in the call
    ms = set()
    for i in range(60):
        k = 1 + i % 6
        p, V, n, P, VT, S, cur = encounter(rng, k, 187.0 if i % 3 else 60.0, conflicts=True)
        S = S * np.where(np.arange(3) == i % 3, 1.0 + (i % 25), 1.0)  # up to 25:1
        ratio = float((S.max(axis=1) / S.min(axis=1)).max())
        ms.add(next(m for m in (128, 256, 512, 1024) if m >= min(1024, 48.0 * ratio)))
        args = (p.tolist(), V, n.tolist(), cur.tolist(), P.ravel().tolist(),
                VT.ravel().tolist(), (S * 1.05).ravel().tolist(), 120.0, k)  # fmt: skip
        got, ref = kernel.resolve(*args), alone.resolve(*args)
        assert repr(got) == repr(ref), f"encounter {i}"
        r = (np.asarray(p) - P[:1]).tolist()
        c = kernel.curves(r, VT[:1].tolist(), (S[:1] * 1.05).tolist(), V, n.tolist(),
                          cur.tolist(), 256)  # fmt: skip
        assert repr(c) == repr(alone.curves(r, VT[:1].tolist(), (S[:1] * 1.05).tolist(), V,
                                            n.tolist(), cur.tolist(), 256))  # fmt: skip
    assert ms == {128, 256, 512, 1024}
