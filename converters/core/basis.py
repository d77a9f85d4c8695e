"""Univariate bases, vectorized over many parameters: Bernstein and B-spline, with derivatives.

The one place basis functions are computed (B-spline spans and basis: the compiled kernels of
``_kernels``). Every function takes an array of parameters and returns arrays with the parameter
axis first.
"""

from __future__ import annotations

from math import comb

import numpy as np

from . import _kernels

__all__ = [
    "bernstein",
    "expand_knots",
    "compress_knots",
    "find_spans",
    "basis_derivatives",
    "collocation_matrix",
    "greville",
]


def bernstein(n: int, t: np.ndarray) -> np.ndarray:
    """All Bernstein polynomials of degree ``n`` at ``t``.

    Args:
        n: degree (>= 0).
        t: parameters, shape (k,).

    Returns:
        (k, n+1) array, ``B[:, i] = C(n,i) t^i (1-t)^(n-i)``.
    """
    t = np.asarray(t, dtype=np.float64)
    i = np.arange(n + 1)
    c = np.array([comb(n, int(j)) for j in i], dtype=np.float64)
    return c * t[:, None] ** i * (1.0 - t[:, None]) ** (n - i)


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
