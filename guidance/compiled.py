"""The seam for a compiled twin of exact mode (aligned regions), and nothing else.

`guidance` is pure numerics with no I/O: it cannot build or load a library. A caller
that has one (cosim.kernel.exact, from the step kernel's library) installs it here with
`use_exact_kernel`; `guidance.resolution.resolve` and `guidance.single.exact_one` then
hand it their exact-mode work for aligned regions, and decide themselves wherever it
declines. Without one, or with ``guidance.resolution.FAST_PATHS = False``, the numpy
code decides every call: it is the oracle (tests/cosim/kernel/test_compiled_exact.py).

The kernel has two methods, each returning None where the numpy code is to decide:

- ``resolve(p, V, n, cur, P, VT, S, look, N)``, on `resolve`'s checked arguments as
  lists of floats (P, VT and S 3 N each, S the margined semi-axes):
  ``(status, u, t_entry, conflicting, considered, active)``, with status "clear" or
  "avoiding", the direction u (3 floats), the entry times (N,) and the index tuples of
  the Decision (`guidance.single.compiled_resolve`);
- ``curves(r, vt, s, V, n, cur, m)``, on the considered rows as lists of 3 floats (s
  margined, m samples per curve): ``(u, active)``, the steps of
  `guidance.resolution._exact` that search the grazing curves and their vertices.
"""

from __future__ import annotations

__all__ = ["exact_kernel", "use_exact_kernel"]

_EXACT = None


def use_exact_kernel(kernel) -> None:
    """Install ``kernel`` as exact mode's compiled path (None: remove it)."""
    global _EXACT
    _EXACT = kernel


def exact_kernel():
    """The installed compiled path of exact mode, or None."""
    return _EXACT
