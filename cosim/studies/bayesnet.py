"""Bayesian-network encounter-model parameter files: read, check, sample.

The file format
---------------
MIT Lincoln Laboratory's encounter models are dynamic Bayesian networks over discretised
variables, published as a text file of ``# section`` headers, each followed by its rows:

=====================  ===============================================================
``labels_initial``     the n variable names, quoted, comma separated
``G_initial``          n rows of n 0/1 flags: ``G[i, j] = 1`` makes variable i a parent
                       of variable j (rows are parents, columns children); acyclic
``r_initial``          the number of bins of each variable
``N_initial``          the counts (sufficient statistics) on one row: for each variable
                       in order, its ``r_i x q_i`` table (``q_i`` the product of its
                       parents' bin counts), column-major; column ``j`` is the parents'
                       configuration, the first parent (lowest index) varying fastest
``labels_transition``  the m >= n variables of the one-second transition network: the
                       n initial ones (the dynamic ones written ``x(t)``) then the
                       dynamic ones at the next second, ``x(t+1)``
``G_transition``,      as above, for the transition network; ``N_transition`` holds
``r_transition``,      tables only for the ``x(t+1)`` variables
``N_transition``
``boundaries``         n rows: each variable's bin edges (r_i + 1 numbers, increasing),
                       or ``*`` for a variable whose bins are categories
``resample_rates``     n numbers in [0, 1]: per second, the probability that a variable
                       takes a new value within its current bin
=====================  ===============================================================

Sampling
--------
The initial network is sampled ancestrally (parents first): each variable's bin from its
counts column for the parents' bins, plus a constant Dirichlet pseudo-count ``prior``
(0 by default, as the model's own tools use it: the bin frequencies of the data). A
transition table column without any count (a combination the data never showed) keeps
the variable in its bin. A bin is turned into a value uniformly within its edges, except
a bin that straddles zero (``[-0.25, 0.25]`` kt/s and the like: "no manoeuvre"), which
gives exactly 0; a variable with ``*`` boundaries stays its bin number (1-based).

This module reads the format and knows nothing of one model's variables; the
uncorrelated model's units and its pairing with the own UAV are :mod:`cosim.studies.uncor`.
Written from the format's public description and MIT LL's public MATLAB tools
(em-model-manned-bayes), without their code.
"""

from __future__ import annotations

import bisect
import pathlib
import re
from dataclasses import dataclass

import numpy as np

from cosim.errors import InputError

__all__ = [
    "SECTIONS",
    "BayesNet",
    "EncounterModel",
    "Uniforms",
    "read_model",
]

SECTIONS = (
    "labels_initial",
    "G_initial",
    "r_initial",
    "N_initial",
    "labels_transition",
    "G_transition",
    "r_transition",
    "N_transition",
    "boundaries",
    "resample_rates",
)

_LABEL = re.compile(r'^\s*"([^"]*)"\s*$')


class Uniforms:
    """A generator's ``random()`` draws read ahead in blocks: the same doubles, in the
    same order, for a fraction of a call each (an intruder's seconds loop draws about
    fifteen a second, one at a time). :meth:`close` leaves the generator as if only the
    draws taken had been made, so whatever it draws next is unchanged.

    Only a PCG family bit generator (numpy's default) is read ahead: a double is one of
    its 64-bit outputs, so the state before the block advanced by the draws taken (its
    buffered 32-bit half put back, which doubles never touch) is where single draws
    would have left it. Any other bit generator is drawn as asked, no further.
    """

    def __init__(self, rng: np.random.Generator, block: int) -> None:
        self.rng = rng
        self.ahead = isinstance(rng.bit_generator, (np.random.PCG64, np.random.PCG64DXSM))
        self.block = max(1, int(block))
        self._start = rng.bit_generator.state if self.ahead else None
        self._buf: list[float] = []
        self.taken = 0

    def _more(self, n: int) -> None:
        need = self.taken + n - len(self._buf)
        self._buf += self.rng.random(max(need, self.block) if self.ahead else need).tolist()

    def random(self) -> float:
        """The next draw (as ``rng.random()``)."""
        if self.taken >= len(self._buf):
            self._more(1)
        self.taken += 1
        return self._buf[self.taken - 1]

    def take(self, n: int) -> list[float]:
        """The next ``n`` draws (as ``rng.random(n).tolist()``)."""
        if self.taken + n > len(self._buf):
            self._more(n)
        self.taken += n
        return self._buf[self.taken - n : self.taken]

    def close(self) -> None:
        """Put the generator where ``taken`` single draws would have left it."""
        if not self.ahead:
            return
        bg = self.rng.bit_generator
        bg.state = self._start
        bg.advance(self.taken)
        state = bg.state  # advance clears the buffered 32-bit half
        state["has_uint32"] = self._start["has_uint32"]
        state["uinteger"] = self._start["uinteger"]
        bg.state = state


@dataclass(frozen=True)
class BayesNet:
    """One network: labels, graph, bin counts, and per child its counts table.

    ``counts[i]`` is an ``(r_i, q_i)`` float array (None for a variable without a table:
    the transition network's ``x(t)`` variables are given, not sampled); ``parents[i]``
    the parent indices in increasing order; ``order`` a topological order.
    """

    labels: tuple[str, ...]
    graph: np.ndarray  # (n, n) bool, graph[i, j]: i is a parent of j
    bins: tuple[int, ...]
    counts: tuple[np.ndarray | None, ...]
    parents: tuple[tuple[int, ...], ...]
    order: tuple[int, ...]

    def column(self, i: int, bins_of: np.ndarray) -> np.ndarray:
        """Parent-configuration column of variable ``i`` for 0-based bins ``(..., n)``."""
        j = np.zeros(bins_of.shape[:-1], dtype=np.int64)
        stride = 1
        for p in self.parents[i]:
            j = j + stride * bins_of[..., p]
            stride *= self.bins[p]
        return j


@dataclass(frozen=True)
class EncounterModel:
    """A parameter file: the initial and transition networks, edges and rates."""

    path: str
    initial: BayesNet
    transition: BayesNet
    boundaries: tuple[np.ndarray | None, ...]  # per initial variable; None for ``*``
    resample_rates: np.ndarray  # (n,)
    temporal: tuple[tuple[int, int], ...]  # (index at t, index at t+1) in the transition net
    zero_bins: tuple[int | None, ...]  # per initial variable, the 0-based bin that gives 0

    @property
    def labels(self) -> tuple[str, ...]:
        return self.initial.labels

    def index(self, label: str) -> int:
        """Index of an initial-network variable by its label."""
        try:
            return self.initial.labels.index(label)
        except ValueError:
            raise InputError(
                f"{self.path}: no variable {label!r} in labels_initial "
                f"(it has {', '.join(self.initial.labels)})"
            ) from None

    # ---------------------------------------------------------------- probabilities

    def initial_marginals(self, prior: float = 0.0) -> list[np.ndarray]:
        """Exact marginal bin probabilities of every initial variable (the network's
        joint summed out), with the Dirichlet pseudo-count ``prior``."""
        net = self.initial
        n = len(net.labels)
        # the joint over all variables is small for these models (4*4*4*8*5*7*7 = 250,880)
        joint = np.ones((1,) * n)
        for i in net.order:
            table = net.counts[i] + prior
            table = table / np.where(table.sum(0) > 0, table.sum(0), 1.0)
            shape = [1] * n
            shape[i] = net.bins[i]
            for p in net.parents[i]:
                shape[p] = net.bins[p]
            # reorder the (r_i, q_i) table, column-major over the parents, onto the axes
            cond = table.reshape([net.bins[i], *[net.bins[p] for p in net.parents[i]][::-1]])
            axes_now = [i, *list(net.parents[i])[::-1]]
            cond = np.moveaxis(cond, range(len(axes_now)), np.argsort(np.argsort(axes_now)))
            joint = joint * cond.reshape([shape[k] for k in range(n)])
        return [joint.sum(axis=tuple(k for k in range(n) if k != i)) for i in range(n)]

    # ---------------------------------------------------------------- sampling

    def _cdfs(self, net: BayesNet, prior: float) -> list[np.ndarray | None]:
        """Cumulative counts (plus ``prior``) down each column, per variable (cached)."""
        cache = self.__dict__.setdefault("_cdf_cache", {})
        key = (id(net), float(prior))
        if key not in cache:
            cache[key] = [
                None if c is None else np.ascontiguousarray(np.cumsum(c + prior, axis=0).T)
                for c in net.counts
            ]
        return cache[key]

    def sample_initial_bins(
        self, rng: np.random.Generator, n: int, prior: float = 0.0
    ) -> np.ndarray:
        """``(n, k)`` 0-based bins of ``n`` ancestral samples of the initial network."""
        net = self.initial
        cdfs = self._cdfs(net, prior)
        out = np.zeros((n, len(net.labels)), dtype=np.int64)
        u_all = rng.random((n, len(net.labels)))
        for i in net.order:
            cdf = cdfs[i][net.column(i, out)]  # (n, r_i)
            u = u_all[:, i] * cdf[:, -1]
            # the first bin whose cumulative count reaches u (u == 0 only with no counts)
            b = (cdf < u[:, None]).sum(axis=1)
            out[:, i] = np.minimum(b, net.bins[i] - 1)
        return out

    def _cdf_rows(self, net: BayesNet, prior: float) -> list[list[list[float]] | None]:
        """`_cdfs` as lists of rows of floats (cached): one second of one intruder reads
        a row per variable, and `bisect` on a list costs a fraction of a numpy call."""
        cache = self.__dict__.setdefault("_cdf_rows_cache", {})
        key = (id(net), float(prior))
        if key not in cache:
            cache[key] = [None if c is None else c.tolist() for c in self._cdfs(net, prior)]
        return cache[key]

    def step_bins(self, rng: np.random.Generator, bins: np.ndarray, prior: float = 0.0):
        """One second of the transition network: the dynamic variables' next bins.

        ``bins`` is ``(k,)`` (0-based, initial-network order); returns a new array. A
        column without counts (a combination the data never showed) keeps the bin."""
        out = np.array(bins, copy=True)
        out[:] = self.step_list(rng, [int(b) for b in bins], prior)
        return out

    def step_list(self, rng: np.random.Generator, bins: list[int], prior: float = 0.0):
        """`step_bins` on a list of ints (a new list): what an intruder's seconds loop
        calls. Each variable's bin is the first whose cumulative count reaches its
        uniform draw times the column's total (numpy.searchsorted's "left", as
        `bisect_left` on the cached rows)."""
        return self.step_uniforms(rng.random(self.transition_size).tolist(), bins, prior)

    @property
    def transition_size(self) -> int:
        """Variables of the transition network: the draws one of its seconds takes."""
        return len(self.transition.labels)

    def step_uniforms(self, u: list[float], bins: list[int], prior: float = 0.0):
        """`step_list` with its draws given (``transition_size`` uniforms, as a list)."""
        n, plan = self._step_plan(prior)
        x = bins + [0] * (n - len(bins))
        for i, parents, rows, last in plan:
            j = 0
            for p, stride in parents:
                j += stride * x[p]
            cdf = rows[j]
            total = cdf[-1]
            if total <= 0:
                x[i] = x[self._source(i)]
                continue
            b = bisect.bisect_left(cdf, u[i] * total)
            x[i] = b if b < last else last
        out = list(bins)
        for a, b in self.temporal:
            out[a] = x[b]
        return out

    def _step_plan(self, prior: float):
        """The transition network's sampling order as (variable, (parent, stride) pairs,
        its cumulative rows, its last bin), for the variables with counts (cached)."""
        cache = self.__dict__.setdefault("_step_plan_cache", {})
        key = float(prior)
        if key not in cache:
            net = self.transition
            rows = self._cdf_rows(net, prior)
            plan = []
            for i in net.order:
                if rows[i] is None:
                    continue
                parents, stride = [], 1
                for p in net.parents[i]:
                    parents.append((p, stride))
                    stride *= net.bins[p]
                plan.append((i, tuple(parents), rows[i], net.bins[i] - 1))
            cache[key] = (len(net.labels), tuple(plan))
        return cache[key]

    def _source(self, b: int) -> int:
        return next(a for a, bb in self.temporal if bb == b)

    def value_in_bin(self, rng: np.random.Generator, i: int, b: np.ndarray) -> np.ndarray:
        """Values of variable ``i`` for 0-based bins ``b``: uniform within the bin's
        edges, 0 in its zero bin, the 1-based bin number for a ``*`` variable."""
        b = np.asarray(b)
        edges = self.boundaries[i]
        if edges is None:
            return b.astype(float) + 1.0
        lo, hi = edges[b], edges[b + 1]
        val = lo + (hi - lo) * rng.random(b.shape)
        if self.zero_bins[i] is not None:
            val = np.where(b == self.zero_bins[i], 0.0, val)
        return val

    def value_of_bin(self, rng: np.random.Generator | Uniforms, i: int, b: int) -> float:
        """`value_in_bin` for one bin ``b``, as a float (the same draw and operations)."""
        edges = self.boundaries[i]
        if edges is None:
            return float(b) + 1.0
        lo, hi = float(edges[b]), float(edges[b + 1])
        val = lo + (hi - lo) * rng.random()
        zero = self.zero_bins[i]
        return 0.0 if zero is not None and b == zero else val


# --------------------------------------------------------------------------- reading


class _Reader:
    def __init__(self, path: str, lines: list[str]) -> None:
        self.path = path
        self.lines = lines
        self.sections: dict[str, int] = {}  # name -> 0-based index of its header line
        for k, line in enumerate(lines):
            s = line.strip()
            if s.startswith("#"):
                name = s[1:].strip()
                if name not in SECTIONS:
                    self.fail(
                        k,
                        f"unknown section '# {name}' (accepted: {', '.join(SECTIONS)})",
                    )
                if name in self.sections:
                    self.fail(k, f"section '# {name}' given twice")
                self.sections[name] = k
        missing = [s for s in SECTIONS if s not in self.sections]
        if missing:
            raise InputError(
                f"{path}: not an encounter-model parameter file: missing section(s) "
                f"{', '.join('# ' + m for m in missing)}"
            )

    def fail(self, k: int, what: str):
        raise InputError(f"{self.path}, line {k + 1}: {what}")

    def rows(self, name: str, count: int) -> list[tuple[int, str]]:
        start = self.sections[name] + 1
        out = []
        for k in range(start, start + count):
            if k >= len(self.lines) or self.lines[k].strip().startswith("#"):
                self.fail(
                    min(k, len(self.lines) - 1),
                    f"section '# {name}' has {len(out)} row(s), expected {count}",
                )
            out.append((k, self.lines[k]))
        return out

    def numbers(self, k: int, text: str, what: str, *, integer: bool = False) -> np.ndarray:
        try:
            vals = np.array([float(x) for x in text.split()], dtype=float)
        except ValueError:
            bad = next(x for x in text.split() if not _is_float(x))
            self.fail(k, f"{what}: {bad[:40]!r} is not a number")
        if not np.all(np.isfinite(vals)):
            self.fail(k, f"{what}: values must be finite numbers")
        if integer and np.any(vals != np.round(vals)):
            self.fail(k, f"{what}: values must be whole numbers")
        return vals

    def labels(self, name: str) -> tuple[str, ...]:
        ((k, text),) = self.rows(name, 1)
        out = []
        for item in text.split(","):
            m = _LABEL.match(item)
            if not m:
                self.fail(k, f"{name}: expected quoted labels separated by commas, got {item!r}")
            out.append(m.group(1))
        if len(set(out)) != len(out):
            self.fail(k, f"{name}: a label is given twice")
        return tuple(out)

    def graph(self, name: str, n: int) -> np.ndarray:
        g = np.zeros((n, n), dtype=bool)
        for row, (k, text) in enumerate(self.rows(name, n)):
            vals = self.numbers(k, text, name, integer=True)
            if vals.size != n:
                self.fail(k, f"{name}: row {row + 1} has {vals.size} entries, expected {n}")
            if np.any((vals != 0) & (vals != 1)):
                self.fail(k, f"{name}: entries must be 0 or 1")
            g[row] = vals == 1
        if np.any(np.diag(g)):
            self.fail(self.sections[name] + 1, f"{name}: a variable is its own parent")
        return g

    def bins(self, name: str, n: int) -> tuple[int, ...]:
        ((k, text),) = self.rows(name, 1)
        vals = self.numbers(k, text, name, integer=True)
        if vals.size != n:
            self.fail(k, f"{name}: {vals.size} bin counts, expected {n} (one per label)")
        if np.any(vals < 1):
            self.fail(k, f"{name}: every variable needs at least one bin")
        return tuple(int(v) for v in vals)


def _is_float(x: str) -> bool:
    try:
        float(x)
    except ValueError:
        return False
    return True


def _topological(graph: np.ndarray, path: str, name: str) -> tuple[int, ...]:
    n = graph.shape[0]
    indeg = graph.sum(axis=0).astype(int)
    ready = [j for j in range(n) if indeg[j] == 0]
    order = []
    while ready:
        i = ready.pop(0)
        order.append(i)
        for j in np.flatnonzero(graph[i]):
            indeg[j] -= 1
            if indeg[j] == 0:
                ready.append(int(j))
        ready.sort()
    if len(order) != n:
        raise InputError(f"{path}: {name} has a cycle (a Bayesian network must be acyclic)")
    return tuple(order)


def _network(rd: _Reader, tag: str, n_given: int) -> BayesNet:
    labels = rd.labels(f"labels_{tag}")
    n = len(labels)
    graph = rd.graph(f"G_{tag}", n)
    bins = rd.bins(f"r_{tag}", n)
    order = _topological(graph, rd.path, f"G_{tag}")
    parents = tuple(tuple(int(p) for p in np.flatnonzero(graph[:, j])) for j in range(n))
    ((k, text),) = rd.rows(f"N_{tag}", 1)
    flat = rd.numbers(k, text, f"N_{tag}")
    if np.any(flat < 0):
        rd.fail(k, f"N_{tag}: counts must be >= 0")
    counts: list[np.ndarray | None] = []
    at = 0
    for j in range(n):
        if j < n_given:
            counts.append(None)
            continue
        q = int(np.prod([bins[p] for p in parents[j]])) if parents[j] else 1
        size = bins[j] * q
        if at + size > flat.size:
            rd.fail(
                k,
                f"N_{tag}: {flat.size} counts, too few for the graph and bin counts "
                f"(variable {labels[j]!r} alone needs {size}; expected "
                f"{_expected(bins, parents, n_given)} in all)",
            )
        counts.append(flat[at : at + size].reshape((bins[j], q), order="F"))
        at += size
    if at != flat.size:
        rd.fail(
            k,
            f"N_{tag}: {flat.size} counts, expected {at} for the graph and bin counts",
        )
    return BayesNet(labels, graph, bins, tuple(counts), parents, order)


def _expected(bins, parents, n_given) -> int:
    return sum(
        bins[j] * int(np.prod([bins[p] for p in parents[j]]))
        for j in range(len(bins))
        if j >= n_given
    )


def read_model(path: str | pathlib.Path) -> EncounterModel:
    """Read and check an encounter-model parameter file (module notes).

    Raises :class:`cosim.errors.InputError` naming the file and line of anything
    malformed: a missing or unknown section, a row of the wrong length, a non-number, a
    cyclic graph, counts that do not fit the graph and bin counts, edges that are not
    increasing, rates outside [0, 1]."""
    path = str(path)
    try:
        text = pathlib.Path(path).read_text(encoding="ascii")
    except FileNotFoundError:
        raise InputError(f"{path}: no such encounter-model file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read the encounter-model file ({exc})") from None
    rd = _Reader(path, text.splitlines())
    initial = _network(rd, "initial", 0)
    n = len(initial.labels)
    transition = _network(rd, "transition", n)
    kt = rd.sections["labels_transition"] + 1
    if len(transition.labels) < n:
        rd.fail(kt, f"labels_transition: {len(transition.labels)} labels, fewer than {n}")
    temporal = []
    for a in range(n):
        name = transition.labels[a]
        base_init = initial.labels[a]
        if name.endswith("(t)"):
            stem = name[: -len("(t)")]
            if stem.strip() != base_init.strip():
                rd.fail(kt, f"labels_transition: {name!r} does not match initial {base_init!r}")
            try:
                b = transition.labels.index(stem + "(t+1)")
            except ValueError:
                rd.fail(kt, f"labels_transition: {name!r} has no {stem + '(t+1)'!r}")
            temporal.append((a, b))
        elif name != base_init:
            rd.fail(kt, f"labels_transition: {name!r} does not match initial {base_init!r}")
    for b in range(n, len(transition.labels)):
        if not any(bb == b for _, bb in temporal):
            rd.fail(kt, f"labels_transition: {transition.labels[b]!r} is no (t+1) of a (t) label")
        if transition.bins[b] != initial.bins[next(a for a, bb in temporal if bb == b)]:
            rd.fail(rd.sections["r_transition"] + 1, "r_transition: a (t+1) variable's bins differ")
    for j in range(n):
        if transition.bins[j] != initial.bins[j]:
            rd.fail(rd.sections["r_transition"] + 1, "r_transition: bins differ from r_initial")
    boundaries: list[np.ndarray | None] = []
    zero_bins: list[int | None] = []
    for j, (k, line) in enumerate(rd.rows("boundaries", n)):
        if line.strip() == "*":
            boundaries.append(None)
            zero_bins.append(None)
            continue
        edges = rd.numbers(k, line, f"boundaries of {initial.labels[j]!r}")
        if edges.size != initial.bins[j] + 1:
            rd.fail(
                k,
                f"boundaries of {initial.labels[j]!r}: {edges.size} edges, expected "
                f"{initial.bins[j] + 1} ({initial.bins[j]} bins) or '*'",
            )
        if np.any(np.diff(edges) <= 0):
            rd.fail(k, f"boundaries of {initial.labels[j]!r}: edges must increase")
        boundaries.append(edges)
        zb = [b for b in range(edges.size - 1) if edges[b] < 0 < edges[b + 1]]
        zero_bins.append(zb[0] if zb else None)
    ((k, line),) = rd.rows("resample_rates", 1)
    rates = rd.numbers(k, line, "resample_rates")
    if rates.size != n:
        rd.fail(k, f"resample_rates: {rates.size} rates, expected {n} (one per initial label)")
    if np.any((rates < 0) | (rates > 1)):
        rd.fail(k, "resample_rates: rates are probabilities per second, in [0, 1]")
    return EncounterModel(
        path=path,
        initial=initial,
        transition=transition,
        boundaries=tuple(boundaries),
        resample_rates=rates,
        temporal=tuple(temporal),
        zero_bins=tuple(zero_bins),
    )
