"""Bases: partition of unity, derivatives against finite differences, closed forms and a second implementation."""

from __future__ import annotations

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.core.basis import (
    basis_derivatives,
    bernstein,
    bernstein_triangle,
    binomials,
    collocation_matrix,
    compress_knots,
    derivative_net,
    expand_knots,
    find_spans,
    greville,
    triangle_indices,
)


def test_bernstein_closed_form_and_partition(rng: np.random.Generator) -> None:
    t = rng.uniform(size=50)
    for n in (1, 3, 7, 25):
        b = bernstein(n, t)
        assert np.allclose(b.sum(axis=1), 1.0, atol=1e-14)
        i = 4 % (n + 1)
        assert np.allclose(b[:, i], comb(n, i) * t**i * (1 - t) ** (n - i), rtol=1e-13)


def test_binomials_are_pascal_rows() -> None:
    for n in (0, 1, 5, 25, 49):
        b = binomials(n)
        assert b.tolist() == [float(comb(n, i)) for i in range(n + 1)]
        assert b.sum() == 2.0**n


@pytest.mark.parametrize("n", [1, 2, 5, 12, 25])
def test_bernstein_derivatives_equal_the_clamped_bspline_basis(n: int, rng: np.random.Generator) -> None:
    """Second implementation: on the knots [0^(n+1), 1^(n+1)] the B-spline basis (P&T A2.3) is Bernstein's."""
    t = np.concatenate((rng.uniform(size=40), [0.0, 1.0]))
    flat = np.array([0.0] * (n + 1) + [1.0] * (n + 1))
    ref = basis_derivatives(flat, n, find_spans(flat, n, n + 1, t), t, n + 1)
    for r in range(n + 2):
        got = bernstein(n, t, r)
        scale = max(1.0, float(np.abs(ref[:, r]).max()))
        assert got.shape == (t.size, n + 1)
        assert np.abs(got - ref[:, r]).max() <= 1e-12 * scale, (n, r)
    assert np.array_equal(bernstein(n, t, 0), bernstein(n, t))
    assert not bernstein(n, t, n + 1).any()  # above the degree: zero


def test_bernstein_derivative_closed_form(rng: np.random.Generator) -> None:
    """d/dt C(3,1) t (1-t)² = 3 (1 - 4t + 3t²); d²/dt² = 3 (6t - 4)."""
    t = rng.uniform(size=30)
    assert np.abs(bernstein(3, t, 1)[:, 1] - 3 * (1 - 4 * t + 3 * t * t)).max() <= 1e-14
    assert np.abs(bernstein(3, t, 2)[:, 1] - 3 * (6 * t - 4)).max() <= 1e-13
    with pytest.raises(ValueError, match="nder must be >= 0"):
        bernstein(3, t, -1)


def test_triangular_bernstein_partition_linear_precision_and_closed_form(rng: np.random.Generator) -> None:
    b = rng.uniform(size=(40, 3))
    b /= b.sum(axis=1, keepdims=True)
    for n in (1, 2, 4, 9):
        tb = bernstein_triangle(n, b)
        idx = triangle_indices(n)
        assert tb.shape == (40, idx.shape[0])
        assert np.abs(tb.sum(axis=1) - 1.0).max() <= 1e-14
        assert np.abs(tb @ (idx / n) - b).max() <= 1e-14  # Σ (i/n, j/n, k/n) B_ijk = (u, v, w)
    u, v, w = b.T
    quad = bernstein_triangle(2, b)  # order (0,0,2), (0,1,1), (0,2,0), (1,0,1), (1,1,0), (2,0,0)
    assert triangle_indices(2).tolist() == [[0, 0, 2], [0, 1, 1], [0, 2, 0], [1, 0, 1], [1, 1, 0], [2, 0, 0]]
    want = np.stack([w * w, 2 * v * w, v * v, 2 * u * w, 2 * u * v, u * u], axis=1)
    assert np.abs(quad - want).max() <= 1e-15


def test_derivative_net_is_the_coefficient_side_of_bernstein_derivatives(rng: np.random.Generator) -> None:
    """``Σ Δ-net_i B_i^{m-d} = Σ c_i (B_i^m)^(d)``, on tensor nets too; the linear function t has net i/m."""
    t = rng.uniform(size=25)
    for m in (1, 3, 8):
        c = rng.normal(size=(m + 1, 2))
        for d in range(m + 1):
            lhs = bernstein(m - d, t) @ derivative_net(c, d)
            rhs = bernstein(m, t, d) @ c
            assert np.abs(lhs - rhs).max() <= 1e-11 * max(1.0, float(np.abs(rhs).max())), (m, d)
    line = np.arange(6) / 5.0
    assert np.allclose(derivative_net(line, 1), 1.0, rtol=0, atol=1e-15)
    assert np.allclose(derivative_net(line, 2), 0.0, rtol=0, atol=1e-13)
    net = rng.normal(size=(4, 3, 3))
    u, v = rng.uniform(size=(2, 10))
    got = np.einsum("ka,abc,kb->kc", bernstein(2, u), derivative_net(net, 1, 1), bernstein(1, v))
    want = np.einsum("ka,abc,kb->kc", bernstein(3, u, 1), net, bernstein(2, v, 1))
    assert np.abs(got - want).max() <= 1e-12
    with pytest.raises(ValueError, match="derivative orders"):
        derivative_net(net, 4, 0)


def test_knot_compression_round_trip() -> None:
    flat = np.array([0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1.0])
    k, m = compress_knots(flat)
    assert k.tolist() == [0, 0.25, 0.5, 0.75, 1] and m.tolist() == [3, 1, 2, 1, 3]
    assert np.array_equal(expand_knots(k, m), flat)


def test_clamped_basis_equals_bernstein(rng: np.random.Generator) -> None:
    p = 5
    flat = np.array([0.0] * (p + 1) + [1.0] * (p + 1))
    t = np.concatenate((rng.uniform(size=30), [0.0, 1.0]))
    spans = find_spans(flat, p, p + 1, t)
    d = basis_derivatives(flat, p, spans, t, 2)
    assert np.allclose(d[:, 0], bernstein(p, t), atol=1e-14)
    # d/dt B_i^n = n (B_{i-1}^{n-1} - B_i^{n-1})
    low = np.pad(bernstein(p - 1, t), ((0, 0), (1, 1)))
    assert np.allclose(d[:, 1], p * (low[:, :-1] - low[:, 1:]), atol=1e-12)


@settings(max_examples=60, deadline=None)
@given(
    p=st.integers(1, 9),
    seed=st.integers(0, 2**31 - 1),
)
def test_partition_of_unity_and_derivative_sums(p: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    inner = np.sort(rng.uniform(0, 1, 6))
    mults = rng.integers(1, p + 1, 6)
    flat = np.concatenate(([0.0] * (p + 1), np.repeat(inner, mults), [1.0] * (p + 1)))
    n = flat.size - p - 1
    t = rng.uniform(0, 1, 40)
    a = collocation_matrix(flat, p, n, t)
    assert np.allclose(a.sum(axis=1), 1.0, atol=1e-12)
    assert np.all(a >= -1e-15)
    if p >= 1:
        da = collocation_matrix(flat, p, n, t, nder=1)
        assert np.allclose(da.sum(axis=1), 0.0, atol=1e-8 * max(1.0, np.abs(da).max()))


def test_derivatives_match_finite_differences(rng: np.random.Generator) -> None:
    p = 4
    flat = np.array([0, 0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1, 1.0])
    n = flat.size - p - 1
    t = rng.uniform(0.01, 0.99, 20)
    t = t[np.min(np.abs(t[:, None] - np.array([0.2, 0.5, 0.7])[None]), axis=1) > 1e-3]
    h = 1e-6
    d1 = collocation_matrix(flat, p, n, t, 1)
    fd = (collocation_matrix(flat, p, n, t + h) - collocation_matrix(flat, p, n, t - h)) / (2 * h)
    assert np.allclose(d1, fd, atol=1e-6)
    d2 = collocation_matrix(flat, p, n, t, 2)
    fd2 = (collocation_matrix(flat, p, n, t + h, 1) - collocation_matrix(flat, p, n, t - h, 1)) / (2 * h)
    assert np.allclose(d2, fd2, atol=1e-4)


def test_linear_precision_of_greville() -> None:
    flat = np.array([0, 0, 0, 0, 0.3, 0.3, 0.6, 1, 1, 1, 1.0])
    p = 3
    g = greville(flat, p)
    t = np.linspace(0, 1, 17)
    # sum_i xi_i N_i(t) = t
    assert np.allclose(collocation_matrix(flat, p, g.size, t) @ g, t, atol=1e-14)


@pytest.mark.parametrize("t_end", [1.0])
def test_span_at_domain_end_is_last_nonempty(t_end: float) -> None:
    flat = np.array([0, 0, 0, 0.5, 1, 1, 1.0])
    assert find_spans(flat, 2, 4, np.array([t_end])).tolist() == [3]
