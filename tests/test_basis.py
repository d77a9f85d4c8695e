"""Bases: partition of unity, derivatives against finite differences and closed forms."""

from __future__ import annotations

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.core.basis import (
    basis_derivatives,
    bernstein,
    collocation_matrix,
    compress_knots,
    expand_knots,
    find_spans,
    greville,
)


def test_bernstein_closed_form_and_partition(rng: np.random.Generator) -> None:
    t = rng.uniform(size=50)
    for n in (1, 3, 7, 25):
        b = bernstein(n, t)
        assert np.allclose(b.sum(axis=1), 1.0, atol=1e-14)
        i = 4 % (n + 1)
        assert np.allclose(b[:, i], comb(n, i) * t**i * (1 - t) ** (n - i), rtol=1e-13)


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
