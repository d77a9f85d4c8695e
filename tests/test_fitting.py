"""Least-squares fitting: exact reproduction of a spline-space function, the two solvers, the nodes."""

from __future__ import annotations

import numpy as np
import pytest

from surfbridge.converters.core.basis import collocation_matrix, expand_knots
from surfbridge.converters.core.fitting import Solver, fit_grid, least_squares, lobatto_nodes


def _flat(p: int, inner: list[float]) -> np.ndarray:
    return expand_knots(np.array([0.0, *inner, 1.0]), np.array([p + 1] + [1] * len(inner) + [p + 1]))


def test_lobatto_nodes_hold_p_plus_2_per_span_with_the_knots() -> None:
    flat = _flat(3, [0.25, 0.6])
    x = lobatto_nodes(flat, 3)
    assert x.size == 3 * 5 - 2  # 5 per span, shared span ends counted once
    for k in (0.0, 0.25, 0.6, 1.0):
        assert np.any(x == k)
    span = x[(x >= 0.25) & (x <= 0.6)]
    ref = 0.25 + 0.35 * (0.5 - 0.5 * np.cos(np.pi * np.arange(5) / 4))
    assert np.abs(span - ref).max() <= 1e-15


@pytest.mark.parametrize("solver", ["svd", "qr"])
def test_fit_grid_reproduces_a_function_of_the_space(solver: Solver, rng: np.random.Generator) -> None:
    """A tensor spline sampled on the nodes is recovered: poles and values (oracle: the sampled net)."""
    p, q = 3, 2
    u_flat, v_flat = _flat(p, [0.3, 0.7]), _flat(q, [0.5])
    nu, nv = u_flat.size - p - 1, v_flat.size - q - 1
    net = rng.normal(size=(nu, nv, 3))
    us, vs = lobatto_nodes(u_flat, p), lobatto_nodes(v_flat, q)
    au, av = collocation_matrix(u_flat, p, nu, us), collocation_matrix(v_flat, q, nv, vs)
    values = np.einsum("ia,abc,jb->ijc", au, net, av)
    got = fit_grid(values, u_flat, p, us, v_flat, q, vs, solver)
    assert got.shape == net.shape
    assert np.abs(got - net).max() <= 1e-12


def test_solvers_agree_on_a_well_conditioned_problem_and_minimize(rng: np.random.Generator) -> None:
    a = rng.normal(size=(30, 6))
    b = rng.normal(size=(30, 2))
    x_svd, x_qr = least_squares(a, b, "svd"), least_squares(a, b, "qr")
    assert np.abs(x_svd - x_qr).max() <= 1e-12
    # the residual is orthogonal to the columns (normal equations)
    assert np.abs(a.T @ (a @ x_svd - b)).max() <= 1e-12
    with pytest.raises(ValueError, match="unknown least-squares solver"):
        least_squares(a, b, "lu")  # type: ignore[arg-type]
