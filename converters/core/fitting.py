"""Least-squares fitting in spline spaces: the solver, the sample nodes and the separable tensor fit.

Every least-squares fit of the constructions goes through ``least_squares`` (the Coons
common-denominator projection and its fallback fit, the curved-knot and FFD approximations, the
T-spline skinning section simplification). Two LAPACK solvers are offered because they differ in
rounding where it matters: ``"svd"`` (``gelsd``, the minimum-norm solution; robust when the
collocation matrix is ill-conditioned, as at degree 25) and ``"qr"`` (Householder, for a tall
full-rank matrix). The tensor fit is separable: one solve per direction.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from .basis import collocation_matrix

__all__ = ["Solver", "least_squares", "lobatto_nodes", "fit_grid"]

#: the least-squares solvers of ``least_squares``.
Solver = Literal["svd", "qr"]


def least_squares(a: np.ndarray, b: np.ndarray, solver: Solver = "svd") -> np.ndarray:
    """``x`` minimizing ``|a x - b|`` (column by column).

    Args:
        a: (M, N) matrix, M >= N.
        b: (M,) or (M, c) right-hand sides.
        solver: ``"svd"`` (``numpy.linalg.lstsq``, rank-revealing) or ``"qr"`` (``a = QR``, then
            ``R x = Qᵀ b``; ``a`` must have full column rank).

    Returns:
        (N,) or (N, c) solution.

    Raises:
        ValueError: an unknown solver.
    """
    if solver == "svd":
        return np.linalg.lstsq(a, b, rcond=None)[0]  # type: ignore[no-any-return]
    if solver == "qr":
        q, r = np.linalg.qr(a)
        return np.linalg.solve(r, q.T @ b)  # type: ignore[no-any-return]
    raise ValueError(f"unknown least-squares solver {solver!r}; expected 'svd' or 'qr'")


def lobatto_nodes(flat: np.ndarray, p: int) -> np.ndarray:
    """Sample parameters of a spline space: p + 2 Chebyshev–Lobatto nodes in every knot span (ends included).

    Every span holds more nodes than a degree-p piece needs, so the collocation matrix has full
    column rank; the clustering at the span ends keeps the rounding small at high degree.
    """
    knots = np.unique(np.asarray(flat, dtype=np.float64))
    x = 0.5 - 0.5 * np.cos(np.pi * np.arange(p + 2) / (p + 1))
    return np.unique(np.concatenate([a + (b - a) * x for a, b in zip(knots[:-1], knots[1:], strict=True)]))


def fit_grid(
    values: np.ndarray,
    u_flat: np.ndarray,
    p: int,
    us: np.ndarray,
    v_flat: np.ndarray,
    q: int,
    vs: np.ndarray,
    solver: Solver = "svd",
) -> np.ndarray:
    """The tensor B-spline net fitting grid samples by least squares, one direction after the other.

    Args:
        values: (len(us), len(vs), c) samples at the grid ``us`` x ``vs``.
        u_flat, v_flat: flat knot vectors of the spline spaces.
        p, q: their degrees.
        us, vs: the sample parameters (enough per span for full column rank).
        solver: see ``least_squares``.

    Returns:
        (nu, nv, c) poles (nu = len(u_flat) - p - 1, nv likewise).
    """
    nu, nv = u_flat.size - p - 1, v_flat.size - q - 1
    c = values.shape[-1]
    au = collocation_matrix(u_flat, p, nu, us)
    av = collocation_matrix(v_flat, q, nv, vs)
    tmp = least_squares(au, values.reshape(us.size, -1), solver).reshape(nu, vs.size, c)
    net = least_squares(av, np.swapaxes(tmp, 0, 1).reshape(vs.size, -1), solver).reshape(nv, nu, c)
    return np.swapaxes(net, 0, 1)
