"""Bases, vectorized over many parameters: Bernstein (univariate and triangular) and B-spline, with derivatives.

The one place basis functions are computed (B-spline spans and basis: the compiled kernels of
``_kernels``). The one exception is the mesher: its compiled loop (``meshing.kernels``) and its
Python twin ``mesher._bernstein`` take powers by repeated products, which its rational bound
depends on to the last bit (see there). Every function takes an array of parameters and returns
arrays with the parameter axis first. ``derivative_net`` is the coefficient side of the same idea:
the Bernstein coefficients of a derivative (math-spec §1.2).
"""

from __future__ import annotations

from math import comb, factorial

import numpy as np

from . import _kernels

__all__ = [
    "binomials",
    "bernstein",
    "bernstein_triangle",
    "triangle_indices",
    "derivative_net",
    "expand_knots",
    "compress_knots",
    "find_spans",
    "basis_derivatives",
    "collocation_matrix",
    "greville",
]


def binomials(n: int) -> np.ndarray:
    """(n+1,) the binomial coefficients ``C(n, 0), ..., C(n, n)`` as floats (each correctly rounded)."""
    return np.array([comb(n, i) for i in range(n + 1)], dtype=np.float64)


def bernstein(n: int, t: np.ndarray, nder: int = 0) -> np.ndarray:
    """The Bernstein polynomials of degree ``n`` at ``t``, or their ``nder``-th derivatives.

    Values ``B_i^n(t) = C(n,i) t^i (1-t)^(n-i)``; derivatives by the recurrence
    ``d/dt B_i^n = n (B_{i-1}^{n-1} - B_i^{n-1})`` (``B_{-1} = B_{n} = 0``) applied ``nder`` times,
    zero for ``nder > n``.

    Args:
        n: degree (>= 0).
        t: parameters, shape (k,).
        nder: derivative order (>= 0; 0 gives the values).

    Returns:
        (k, n+1) array, ``B[:, i] = d^nder/dt^nder B_i^n(t)``.

    Raises:
        ValueError: ``nder < 0``.
    """
    t = np.asarray(t, dtype=np.float64).ravel()
    if nder < 0:
        raise ValueError(f"nder must be >= 0, got {nder}")
    if nder == 0:
        i = np.arange(n + 1)
        return binomials(n) * t[:, None] ** i * (1.0 - t[:, None]) ** (n - i)  # type: ignore[no-any-return]
    out = np.zeros((t.size, n + 1))
    if nder > n:
        return out
    low = bernstein(n - 1, t, nder - 1)
    out[:, :-1] -= low
    out[:, 1:] += low
    return out * n  # type: ignore[no-any-return]


def triangle_indices(n: int) -> np.ndarray:
    """(m, 3) integer array of the indices (i, j, k), i + j + k = n, in canonical order (i outer, j inner)."""
    return np.array([(i, j, n - i - j) for i in range(n + 1) for j in range(n + 1 - i)], dtype=np.int64)


def bernstein_triangle(n: int, bary: np.ndarray) -> np.ndarray:
    """The triangular Bernstein polynomials ``n!/(i! j! k!) u^i v^j w^k`` of degree ``n`` (Ch.7 (7.3.5)).

    Args:
        n: degree (>= 0).
        bary: (k, 3) barycentric points (u, v, w) (need not lie in the triangle).

    Returns:
        (k, m) array, m = (n+1)(n+2)/2, columns in ``triangle_indices(n)`` order.
    """
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    idx = triangle_indices(n)
    coef = np.array([factorial(n) // (factorial(i) * factorial(j) * factorial(k)) for i, j, k in idx], dtype=float)
    return coef * np.prod(b[:, None, :] ** idx[None, :, :], axis=-1)  # type: ignore[no-any-return]


def derivative_net(c: np.ndarray, *orders: int) -> np.ndarray:
    """Bernstein coefficients of a derivative: ``m!/(m-a)! n!/(n-b)! ... Δ1^a Δ2^b ... c`` (math-spec §1.2).

    Args:
        c: (m+1, n+1, ..., trailing) Bernstein coefficients (a net), one leading axis per order.
        orders: derivative order along axis 0, 1, ... (each at most that axis' degree).

    Returns:
        the differenced net, (m-a+1, n-b+1, ..., trailing): ``Σ d_i B_i^{m-a}`` is the derivative of
        ``Σ c_i B_i^m`` (tensor products alike).

    Raises:
        ValueError: an order below 0 or above its axis' degree.
    """
    d = np.asarray(c, dtype=np.float64)
    degrees = d.shape[: len(orders)]
    if len(degrees) < len(orders) or any(a < 0 or a >= size for size, a in zip(degrees, orders, strict=False)):
        raise ValueError(f"derivative orders {orders} must lie in [0, degree] of a net of shape {d.shape}")
    for axis, a in enumerate(orders):
        d = np.diff(d, n=a, axis=axis) if a else d
    for size, a in zip(degrees, orders, strict=True):
        d = d * (factorial(size - 1) / factorial(size - 1 - a))
    return d


def expand_knots(knots: np.ndarray, mults: np.ndarray) -> np.ndarray:
    """Distinct knots + multiplicities -> the flat knot vector."""
    return np.repeat(np.asarray(knots, dtype=np.float64), np.asarray(mults, dtype=np.int64))


def compress_knots(flat: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A flat non-decreasing knot vector -> (distinct knots, multiplicities)."""
    flat = np.asarray(flat, dtype=np.float64)
    starts = np.concatenate(([True], np.diff(flat) != 0.0))
    knots = flat[starts]
    idx = np.flatnonzero(starts)
    mults = np.diff(np.concatenate((idx, [flat.size])))
    return knots, mults.astype(np.int64)


def find_spans(flat: np.ndarray, p: int, n_poles: int, t: np.ndarray) -> np.ndarray:
    """Span index k with ``flat[k] <= t < flat[k+1]`` for each t, restricted to p <= k <= n_poles-1.

    The last non-empty span is used for ``t == flat[n_poles]`` (the domain end); parameters
    outside the domain fall into the first or last span (extrapolation). Piegl & Tiller A2.1.
    """
    t = np.asarray(t, dtype=np.float64)
    out = np.empty(t.size, dtype=np.int64)
    _kernels.find_spans(_kernels.c64(flat), int(p), int(n_poles), _kernels.c64(t.ravel()), out)
    return out.reshape(t.shape)


def basis_derivatives(flat: np.ndarray, p: int, spans: np.ndarray, t: np.ndarray, nder: int) -> np.ndarray:
    """Non-zero B-spline basis functions and derivatives (Piegl & Tiller A2.3, compiled).

    Args:
        flat: flat knot vector.
        p: degree.
        spans: span index per parameter (from ``find_spans``), shape (k,).
        t: parameters, shape (k,).
        nder: highest derivative order wanted (orders above p are zero).

    Returns:
        (k, nder+1, p+1) array: ``D[:, d, r]`` is the d-th derivative of ``N_{span-p+r, p}``.
    """
    t = _kernels.c64(np.asarray(t, dtype=np.float64).ravel())
    spans = _kernels.c64(np.asarray(spans).ravel(), np.int64)
    flat = _kernels.c64(flat)
    if spans.size != t.size or nder < 0:
        raise ValueError("one span per parameter and nder >= 0 are required")
    if t.size and (spans.min() < p or spans.max() + p + 1 > flat.size):
        raise ValueError("spans must lie in [p, len(flat) - p - 1]")
    out = np.empty((t.size, int(nder) + 1, int(p) + 1))
    _kernels.basis_derivatives(flat, int(p), spans, t, int(nder), out)
    return out


def collocation_matrix(flat: np.ndarray, p: int, n_poles: int, t: np.ndarray, nder: int = 0) -> np.ndarray:
    """Dense matrix ``A[k, i] = d^nder/dt^nder N_{i,p}(t_k)`` over all ``n_poles`` basis functions."""
    t = np.asarray(t, dtype=np.float64)
    spans = find_spans(flat, p, n_poles, t)
    vals = basis_derivatives(flat, p, spans, t, nder)[:, nder, :]
    out = np.zeros((t.shape[0], n_poles))
    rows = np.arange(t.shape[0])[:, None]
    cols = spans[:, None] - p + np.arange(p + 1)[None, :]
    out[rows, cols] = vals
    return out


def greville(flat: np.ndarray, p: int) -> np.ndarray:
    """Greville abscissae ``(u_{i+1} + ... + u_{i+p}) / p`` of a flat knot vector."""
    n_poles = flat.size - p - 1
    c = np.concatenate(([0.0], np.cumsum(flat)))
    return (c[p + 1 : p + 1 + n_poles] - c[1 : 1 + n_poles]) / p
