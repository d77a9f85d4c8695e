"""The compiled B-spline kernels against the definition: Cox-de Boor from scratch, closed forms, differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from surfbridge.converters.core import _kernels
from surfbridge.converters.core.basis import basis_derivatives, expand_knots, find_spans
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.evaluation import rational_quotient, unit_normals

from .conftest import random_nurbs


def _dense_basis(flat: np.ndarray, p: int, t: np.ndarray) -> np.ndarray:
    """All B-splines of degree p at t (t inside the domain), straight from the recursive definition."""
    n_int = flat.size - 1
    b = ((flat[None, :-1] <= t[:, None]) & (t[:, None] < flat[None, 1:])).astype(float)  # degree 0
    for d in range(1, p + 1):
        nxt = np.zeros((t.size, n_int - d))
        for i in range(n_int - d):
            den1 = flat[i + d] - flat[i]
            den2 = flat[i + d + 1] - flat[i + 1]
            if den1 > 0:
                nxt[:, i] += (t - flat[i]) / den1 * b[:, i]
            if den2 > 0:
                nxt[:, i] += (flat[i + d + 1] - t) / den2 * b[:, i + 1]
        b = nxt
    return b  # (k, n_poles)


def _dense_surface(s: BSplineSurface, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Sum over every pole of N_i(u) N_j(v) (w P)_ij / sum N_i N_j w_ij: no spans involved."""
    u_flat, v_flat = s.flat_knots()
    h = s.homogeneous()
    bu, bv = _dense_basis(u_flat, s.u_degree, u), _dense_basis(v_flat, s.v_degree, v)
    a = np.einsum("ki,kj,ijc->kc", bu, bv, h)
    return a[:, :3] / a[:, 3:]


def _surface(rng: np.random.Generator, p: int, q: int, nu: int, nv: int, rational: bool) -> BSplineSurface:
    """Clamped surface on [0, 1]^2 with nu x nv poles and random interior knots."""

    def knots(deg: int, n: int) -> np.ndarray:
        inner = np.sort(rng.uniform(0.02, 0.98, n - deg - 1))
        return np.concatenate(([0.0] * (deg + 1), inner, [1.0] * (deg + 1)))

    poles = rng.normal(size=(nu, nv, 3))
    w = rng.uniform(0.3, 3.0, (nu, nv)) if rational else None
    return BSplineSurface.from_flat(p, q, knots(p, nu), knots(q, nv), poles, w)


def _inside(s: BSplineSurface, rng: np.random.Generator, k: int) -> tuple[np.ndarray, np.ndarray]:
    (u0, u1), (v0, v1) = s.domain()
    return rng.uniform(u0, u1, k), rng.uniform(v0, v1, k)


# ----------------------------------------------------------------- spans and basis
@pytest.mark.parametrize("n_poles", [4, 20, 33, 34, 35, 60, 400])
def test_spans_equal_searchsorted_for_short_and_long_knot_vectors(rng: np.random.Generator, n_poles: int) -> None:
    p = 3
    inner = np.repeat(np.sort(rng.uniform(0.1, 0.9, (n_poles - p - 1) // 2)), 2)[: n_poles - p - 1]
    flat = np.concatenate(([0.0] * (p + 1), inner, [1.0] * (p + 1)))
    t = np.concatenate((rng.uniform(-0.5, 1.5, 500), flat, [0.0, 1.0, -1e300, 1e300]))
    expected = np.clip(np.searchsorted(flat, t, side="right") - 1, p, n_poles - 1)
    assert np.array_equal(find_spans(flat, p, n_poles, t), expected)


def test_basis_values_path_equals_derivative_path_and_definition(rng: np.random.Generator) -> None:
    for p in (1, 2, 3, 5, 8):
        n = p + 9
        flat = np.concatenate(([0.0] * (p + 1), np.sort(rng.uniform(0.05, 0.95, n - p - 1)), [1.0] * (p + 1)))
        t = rng.uniform(0, 1, 300)
        spans = find_spans(flat, p, n, t)
        values = basis_derivatives(flat, p, spans, t, 0)
        ders = basis_derivatives(flat, p, spans, t, p + 2)
        assert np.array_equal(values[:, 0], ders[:, 0])  # values only (A2.2) and with derivatives (A2.3)
        assert np.all(ders[:, p + 1 :] == 0.0)  # orders above the degree
        dense = _dense_basis(flat, p, t)
        cols = spans[:, None] - p + np.arange(p + 1)
        assert np.allclose(np.take_along_axis(dense, cols, axis=1), values[:, 0], atol=1e-14)
        assert np.allclose(dense.sum(axis=1), 1.0, atol=1e-14)


def test_basis_rejects_spans_outside_the_knot_vector() -> None:
    flat = np.array([0.0, 0.0, 1.0, 1.0])
    with pytest.raises(ValueError, match="spans"):
        basis_derivatives(flat, 1, np.array([5]), np.array([0.5]), 1)


# ----------------------------------------------------------------- surfaces
@pytest.mark.parametrize("n_poles", [(4, 5), (12, 9), (40, 7), (150, 120)])
@pytest.mark.parametrize("rational", [False, True])
def test_span_wise_evaluation_equals_the_dense_definition(
    rng: np.random.Generator, n_poles: tuple[int, int], rational: bool
) -> None:
    s = _surface(rng, 3, 2, *n_poles, rational)
    u, v = _inside(s, rng, 200)
    ref = _dense_surface(s, u, v)
    size = s.size()
    assert np.abs(s.derivatives(u, v, 0)[:, 0, 0] - ref).max() <= 1e-13 * size
    assert np.abs(s.evaluate(u, v)["points"] - ref).max() <= 1e-13 * size
    us, vs = np.sort(u[:13]), np.sort(v[:11])  # a few grid lines touch only some pole columns
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    grid = s.derivatives_grid(us, vs, 0)[:, :, 0, 0]
    assert np.abs(grid - _dense_surface(s, uu.ravel(), vv.ravel()).reshape(grid.shape)).max() <= 1e-13 * size


@pytest.mark.parametrize("nder", [0, 1, 2, 3])
def test_grid_equals_scattered_for_every_order_and_kind(rng: np.random.Generator, nder: int) -> None:
    for p, q, rational in ((1, 1, False), (3, 3, True), (2, 5, True), (4, 2, False)):
        s = random_nurbs(rng, p, q, rational=rational)
        us, vs = rng.uniform(0, 1, 9), rng.uniform(0, 1, 8)
        us[0], vs[-1] = 0.0, 1.0  # the domain ends (last span)
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        for grid_fn, scattered_fn in (
            (s.derivatives_grid, s.derivatives),
            (s.homogeneous_derivatives_grid, s.homogeneous_derivatives),
        ):
            g = grid_fn(us, vs, nder)
            sc = scattered_fn(uu.ravel(), vv.ravel(), nder).reshape(g.shape)
            assert np.allclose(g, sc, rtol=1e-13, atol=1e-13 * np.abs(g).max())
            k, l = np.meshgrid(np.arange(nder + 1), np.arange(nder + 1), indexing="ij")
            assert np.all(g[:, :, k + l > nder] == 0.0)
        named_g = s.evaluate_grid(us, vs, nder, normals=nder >= 1)
        named_s = s.evaluate(uu.ravel(), vv.ravel(), nder, normals=nder >= 1)
        assert named_g.keys() == named_s.keys()
        for key, val in named_g.items():
            assert np.allclose(val.reshape(-1, 3), named_s[key], rtol=1e-12, atol=1e-12 * np.abs(val).max()), key


def test_named_fields_are_the_derivative_array(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 3, 2)
    u, v = rng.uniform(0, 1, 50), rng.uniform(0, 1, 50)
    d = s.derivatives(u, v, 2)
    names = {"points": (0, 0), "du": (1, 0), "dv": (0, 1), "duu": (2, 0), "duv": (1, 1), "dvv": (0, 2)}
    for nder in (0, 1, 2):
        for normals in (False, True):
            e = s.evaluate(u, v, nder, normals)
            expected = {n for n, kl in names.items() if sum(kl) <= nder} | ({"normals"} if normals else set())
            assert set(e) == expected
            for name in expected - {"normals"}:
                assert np.allclose(e[name], d[:, names[name][0], names[name][1]], rtol=1e-13, atol=1e-13)
            if normals:
                assert np.allclose(e["normals"], unit_normals(d[:, 1, 0], d[:, 0, 1]), atol=1e-13)


def test_derivatives_against_central_differences(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 3, 3, spans=1)  # one span: smooth everywhere
    u, v = rng.uniform(0.2, 0.8, 30), rng.uniform(0.2, 0.8, 30)
    h = 1e-5
    d = s.derivatives(u, v, 2)

    def pts(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return s.derivatives(a, b, 1)

    du_fd = (pts(u + h, v) - pts(u - h, v)) / (2 * h)
    dv_fd = (pts(u, v + h) - pts(u, v - h)) / (2 * h)
    scale = np.abs(d).max()
    assert np.allclose(d[:, 1, 0], du_fd[:, 0, 0], atol=1e-7 * scale)
    assert np.allclose(d[:, 0, 1], dv_fd[:, 0, 0], atol=1e-7 * scale)
    assert np.allclose(d[:, 2, 0], du_fd[:, 1, 0], atol=1e-6 * scale)
    assert np.allclose(d[:, 1, 1], du_fd[:, 0, 1], atol=1e-6 * scale)
    assert np.allclose(d[:, 0, 2], dv_fd[:, 0, 1], atol=1e-6 * scale)
    g = s.evaluate_grid(u[:5], v[:4], 2, normals=True)
    uu, vv = np.meshgrid(u[:5], v[:4], indexing="ij")
    fd = (s.evaluate(uu.ravel() + h, vv.ravel())["points"] - s.evaluate(uu.ravel() - h, vv.ravel())["points"]) / (2 * h)
    assert np.allclose(g["du"].reshape(-1, 3), fd, atol=1e-7 * scale)


def test_rational_cylinder_closed_form() -> None:
    """A quarter of the unit cylinder (rational quadratic x linear): radius, tangents and normals exact."""
    c = np.sqrt(0.5)
    arc = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    poles = np.array([[[x, y, 0.0], [x, y, 2.0]] for x, y in arc])
    weights = np.array([[1.0, 1.0], [c, c], [1.0, 1.0]])
    s = BSplineSurface(2, 1, [0.0, 1.0], [3, 3], [0.0, 1.0], [2, 2], poles, weights)
    t = np.linspace(0.0, 1.0, 41)
    g = s.evaluate_grid(t, t, 2, normals=True)
    p = g["points"]
    assert np.allclose(np.hypot(p[..., 0], p[..., 1]), 1.0, atol=1e-15)
    assert np.allclose(p[..., 2], 2.0 * t[None, :], atol=1e-15)
    radial = np.concatenate([p[..., :2], np.zeros(p.shape[:2] + (1,))], axis=-1)
    assert np.allclose(np.sum(g["du"] * radial, axis=-1), 0.0, atol=1e-14)  # tangent to the circle
    assert np.allclose(g["dv"], [0.0, 0.0, 2.0], atol=1e-14)
    assert np.allclose(g["normals"], radial, atol=1e-14)  # du x dv points outwards
    assert np.allclose(g["dvv"], 0.0, atol=1e-13) and np.allclose(g["duv"], 0.0, atol=1e-13)
    # the homogeneous derivatives and the quotient rule give the Euclidean ones
    uu, vv = np.meshgrid(t, t, indexing="ij")
    hd = s.homogeneous_derivatives(uu.ravel(), vv.ravel(), 2)
    assert np.allclose(rational_quotient(hd, 2), s.derivatives(uu.ravel(), vv.ravel(), 2), atol=1e-14)
    assert np.allclose(hd[:, 0, 0, :3] / hd[:, 0, 0, 3:], p.reshape(-1, 3), atol=1e-15)


def test_periodic_grid_wraps_and_matches_the_unrolled_surface(rng: np.random.Generator) -> None:
    n = 8
    poles = rng.normal(size=(n, 4, 3))
    w = rng.uniform(0.5, 2.0, (n, 4))
    s = BSplineSurface(3, 2, list(range(n + 1)), [1] * (n + 1), [0, 0.4, 1], [3, 1, 3], poles, w, u_periodic=True)
    us = np.linspace(0.0, 8.0, 33)
    vs = np.linspace(0.0, 1.0, 7)
    g = s.derivatives_grid(us, vs, 2)
    assert np.allclose(s.derivatives_grid(us + 16.0, vs, 2), g, atol=1e-11)
    assert np.allclose(s.derivatives_grid(us - 8.0, vs, 2), g, atol=1e-11)
    assert np.allclose(s.unrolled().derivatives_grid(us, vs, 2), g, atol=1e-12)
    assert np.allclose(g[0], g[-1], atol=1e-10)  # C^2 across the seam
    e = s.evaluate_grid(us + 8.0, vs, 1, normals=True)
    assert np.allclose(e["normals"], unit_normals(g[:, :, 1, 0], g[:, :, 0, 1]), atol=1e-12)


def test_inputs_of_any_layout_and_broadcast_parameters(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 2, 3)
    base = rng.uniform(0, 1, 40)
    strided = base[::2]
    frozen = strided.copy()
    frozen.setflags(write=False)
    ref = s.derivatives(strided.copy(), frozen.copy(), 1)
    assert np.array_equal(s.derivatives(strided, frozen, 1), ref)
    assert np.array_equal(s.derivatives(strided, np.full(1, 0.3), 1), s.derivatives(strided, np.full(20, 0.3), 1))
    assert np.array_equal(s.derivatives(np.array([]), np.array([]), 1).shape, (0, 2, 2, 3))
    with pytest.raises(ValueError):
        s.derivatives(strided, frozen, -1)


def test_unit_normals_of_degenerate_pairs_are_zero() -> None:
    du = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1e-60, 0.0, 0.0]])
    dv = np.array([[0.0, 2.0, 0.0], [3.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1e-60, 0.0]])
    n = unit_normals(du, dv)
    assert np.array_equal(n, [[0.0, 0.0, 1.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    assert unit_normals(du.reshape(2, 2, 3), dv.reshape(2, 2, 3)).shape == (2, 2, 3)


def test_collapsed_edge_gives_zero_normals_in_the_kernel_pass() -> None:
    """A triangle as a bilinear patch with a collapsed edge (v = 1): no normal there, unit elsewhere."""
    poles = np.array([[[0.0, 0.0, 0.0], [0.5, 1.0, 0.0]], [[1.0, 0.0, 0.0], [0.5, 1.0, 0.0]]])
    s = BSplineSurface.from_flat(1, 1, [0, 0, 1, 1], [0, 0, 1, 1], poles)
    t = np.linspace(0, 1, 5)
    n = s.evaluate_grid(t, t, 0, normals=True)["normals"]
    assert np.array_equal(n[:, -1], np.zeros((5, 3)))
    assert np.allclose(n[:, :-1], [0.0, 0.0, 1.0], atol=1e-15)


def test_warm_compiles_every_kernel() -> None:
    _kernels.warm()
    flat = expand_knots(np.array([0.0, 1.0]), np.array([2, 2]))
    out = np.empty(3, dtype=np.int64)
    _kernels.find_spans(flat, 1, 2, np.array([0.0, 0.5, 1.0]), out)
    assert out.tolist() == [1, 1, 1]


@pytest.mark.parametrize("nder", [0, 1, 2])
def test_rational_quotient_is_the_per_point_rule_bit_for_bit(rng: np.random.Generator, nder: int) -> None:
    """The batched quotient (orders 0 and 1 written out) gives the same bits as the per-point rule the
    evaluation passes use (``_quotient_into``, run as Python here), and the quotient rule's values."""
    kk = nder + 1
    h = rng.uniform(0.5, 2.0, (300, kk, kk, 4))
    got = rational_quotient(h, nder)
    binom = np.array([[float(math.comb(k, i)) if i <= k else 0.0 for i in range(kk)] for k in range(kk)])
    for m in range(h.shape[0]):
        e = np.zeros((kk, kk, 3))
        _kernels._quotient_into.py_func(h[m], nder, binom, e)
        assert np.array_equal(got[m], e)
    # the values: A / w and, at order 1, (A_u - w_u S) / w
    s = h[:, 0, 0, :3] / h[:, 0, 0, 3:]
    assert np.allclose(got[:, 0, 0], s, rtol=1e-15, atol=0)
    if nder:
        su = (h[:, 1, 0, :3] - h[:, 1, 0, 3:] * s) / h[:, 0, 0, 3:]
        assert np.allclose(got[:, 1, 0], su, rtol=1e-13, atol=1e-15)
