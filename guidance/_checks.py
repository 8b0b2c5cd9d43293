"""Input checks shared by the guidance modules.

Every public function of `guidance` converts its array arguments here, so a wrong shape, a
non-finite value or a non-positive semi-axis raises `ValueError` naming the argument and
what would be accepted.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "as_direction",
    "as_points",
    "as_positive_scalar",
    "as_rows",
    "as_semi_axes",
    "as_vector",
    "norm2",
    "vecdot",
]


def _vecdot_einsum(a, b):
    return np.einsum("...i,...i->...", a, b)


#: Dot product over the last axis, broadcasting (the ufunc of numpy >= 2, else einsum).
vecdot = getattr(np, "vecdot", _vecdot_einsum)


def _as_float_array(x, name: str) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of real numbers, got {x!r}") from exc
    return a


def _check_finite(a: np.ndarray, name: str) -> None:
    # A finite sum means every element is finite (nan and inf propagate); only a sum
    # that is not (an overflow, or a bad element) needs the element-wise test.
    if a.size <= 64 and math.isfinite(sum(a.ravel().tolist())):
        return
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite (no nan or inf), got {a!r}")


def as_vector(x, name: str) -> np.ndarray:
    """Return `x` as a finite float array of shape (3,)."""
    a = _as_float_array(x, name)
    if a.shape != (3,):
        raise ValueError(f"{name} must have shape (3,), got shape {a.shape}")
    x0, x1, x2 = a.tolist()
    if not (math.isfinite(x0) and math.isfinite(x1) and math.isfinite(x2)):
        raise ValueError(f"{name} must be finite (no nan or inf), got {a!r}")
    return a


def as_direction(x, name: str) -> np.ndarray:
    """Return `x` (shape (3,), finite, non-zero) divided by its length: a unit vector.

    A vector so short or long that its squared length under- or overflows is first
    scaled by a power of 2 (exactly), so the result is a unit vector all the same.
    The squared length is `norm2` (the squares summed left to right in plain floats,
    not numpy's dot, whose summation is the BLAS's choice): the one-target path of
    `guidance.single` normalises its lists with the same operations, to the same bits.
    """
    a = as_vector(x, name)
    n2 = norm2(a.tolist())
    if not 1e-280 < n2 < 1e280:
        big = float(np.abs(a).max())
        if big == 0.0:
            raise ValueError(f"{name} must be a non-zero direction vector (unit preferred)")
        a = np.ldexp(a, -math.frexp(big)[1])
        n2 = norm2(a.tolist())
    return a / math.sqrt(n2)


def norm2(x: list[float]) -> float:
    """Squared length of 3 floats, summed left to right (x0**2 + x1**2) + x2**2."""
    return x[0] * x[0] + x[1] * x[1] + x[2] * x[2]


def as_semi_axes(x, name: str = "semi_axes", shape: tuple[int, ...] | None = None) -> np.ndarray:
    """Return finite, strictly positive semi-axes; shape (3,) or `shape` if given."""
    a = _as_float_array(x, name)
    want = (3,) if shape is None else shape
    if a.shape != want:
        raise ValueError(f"{name} must have shape {want}, got shape {a.shape}")
    if want == (3,):
        x0, x1, x2 = a.tolist()
        if 0.0 < x0 < math.inf and 0.0 < x1 < math.inf and 0.0 < x2 < math.inf:
            return a
    elif a.size <= 24:  # a few rows: plain floats beat three numpy calls (nan fails)
        if all(0.0 < x < math.inf for x in a.ravel().tolist()):
            return a
    elif ((a > 0.0) & (a < math.inf)).all():  # the usual case in one pass (nan fails)
        return a
    _check_finite(a, name)
    if not (a > 0.0).all():
        raise ValueError(f"{name} must be strictly positive lengths in m, got {a!r}")
    return a


def as_rows(x, name: str, n: int | None = None) -> np.ndarray:
    """Return `x` as a finite float array of shape (N, 3); `n` fixes N when given."""
    a = _as_float_array(x, name)
    if a.ndim != 2 or a.shape[1] != 3 or (n is not None and a.shape[0] != n):
        want = "(N, 3)" if n is None else f"({n}, 3)"
        raise ValueError(f"{name} must have shape {want}, got shape {a.shape}")
    _check_finite(a, name)
    return a


def as_points(x, name: str) -> np.ndarray:
    """Return `x` as a finite float array of shape (..., 3)."""
    a = _as_float_array(x, name)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(f"{name} must have shape (..., 3), got shape {a.shape}")
    _check_finite(a, name)
    return a


def as_positive_scalar(x, name: str, *, allow_inf: bool = False) -> float:
    """Return `x` as a float > 0 (finite unless `allow_inf`)."""
    try:
        f = float(x)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be a positive number, got {x!r}") from exc
    if math.isnan(f) or f <= 0.0 or (math.isinf(f) and not allow_inf):
        accepted = "a positive number or inf" if allow_inf else "a finite positive number"
        raise ValueError(f"{name} must be {accepted}, got {x!r}")
    return f
