"""Triangular Bernstein–Bézier patches: math-spec §10 TVs, three evaluators, derivatives, tangent plane,
elevation (Thm 7.3.1), blossom subdivision (E13), exact conversions (degenerate / three quads) through OCCT
and STEP, bad inputs."""

from __future__ import annotations

import json
import math
from math import comb, factorial

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.triangular import (
    EXAMPLES,
    JACOBIAN_SUPPORTED,
    TriangularBezierSurface,
    bernstein_sum,
    bilinear_patch_net,
    blossom,
    cartesian_to_barycentric,
    de_casteljau,
    de_casteljau_levels,
    degenerate_net,
    domain_form,
    octant_quartic_net,
    subdivide_net,
    tangent_plane_points,
    three_quad_nets,
    to_dense,
    triangle_indices,
)
from surfbridge.converters.core.errors import InvalidInput, OutOfDomain
from surfbridge.converters.core.evaluation import rational_quotient, unit_normals
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build

CUBIC = EXAMPLES["triangular_cubic"][1]


def build(spec: dict) -> TriangularBezierSurface:
    return spec_build(TriangularBezierSurface, spec)


def random_patch(
    rng: np.random.Generator, n: int, rational: bool, conversion: str = "degenerate", triangle: object = None
) -> TriangularBezierSurface:
    """A bumpy patch over the unit triangle with random (positive) weights."""
    idx = triangle_indices(n)
    base = np.c_[(idx / n) @ np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]), np.zeros(idx.shape[0])]
    poles = base + rng.normal(scale=0.25, size=base.shape)
    weights = rng.uniform(0.3, 3.0, idx.shape[0]) if rational else None
    return TriangularBezierSurface(n, poles, weights, triangle, conversion)


def random_bary(rng: np.random.Generator, k: int) -> np.ndarray:
    b = rng.dirichlet(np.ones(3), size=k)
    return np.concatenate([b, np.eye(3), [[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]]])


def patch_points(s: TriangularBezierSurface, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The converted patches (BSplineSurface Cox-de Boor) at the mapped parameters."""
    conv = s.to_bspline()
    idx, pu, pv = conv.param_map(u, v)
    out = np.zeros((u.size, 3))
    for k in np.unique(idx):
        sel = idx == k
        out[sel] = conv.patches[int(k)].derivatives(pu[sel], pv[sel], 0)[:, 0, 0]
    return out


def analytic_homogeneous(s: TriangularBezierSurface, bary: np.ndarray, nder: int) -> np.ndarray:
    """d^{a+b}/du^a dv^b (w = 1 - u - v) of Σ n!/(i!j!k!) u^i v^j w^k P^w_ijk, by differentiating the monomials."""
    n = s.degree
    h = s.homogeneous()
    u, v, w = bary.T
    out = np.zeros((bary.shape[0], nder + 1, nder + 1, 4))

    def fall(x: np.ndarray, e: int, d: int) -> np.ndarray:  # d-th derivative of x^e
        return np.zeros_like(x) if d > e else (factorial(e) // factorial(e - d)) * x ** (e - d)

    for c, (i, j, k) in enumerate(triangle_indices(n).tolist()):
        coef = factorial(n) // (factorial(i) * factorial(j) * factorial(k))
        for a in range(nder + 1):
            for b in range(nder + 1 - a):
                # ∂u^a ∂v^b with w = 1 - u - v: Leibniz over how many derivatives hit w (each gives -1)
                tot = np.zeros_like(u)
                for p in range(a + 1):
                    for q in range(b + 1):
                        dw = (a - p) + (b - q)
                        tot += comb(a, p) * comb(b, q) * (-1) ** dw * fall(u, i, p) * fall(v, j, q) * fall(w, k, dw)
                out[:, a, b] += coef * tot[:, None] * h[c]
    return out


# ----------------------------------------------------------------- §10.1 barycentric coordinates (E12)
def test_barycentric_tv_and_areas() -> None:
    tri = np.array([[0.0, 0.0], [4.0, 0.0], [1.0, 3.0]])
    b = cartesian_to_barycentric(tri, np.array([2.0]), np.array([1.0]))[0]
    assert np.abs(b - (0.25, 0.4166666666667, 0.3333333333333)).max() <= 1e-12

    def area(p, q, r):  # type: ignore[no-untyped-def]
        return 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]))

    p = np.array([2.0, 1.0])
    total = area(*tri)
    ratios = [area(p, tri[1], tri[2]) / total, area(tri[0], p, tri[2]) / total, area(tri[0], tri[1], p) / total]
    assert np.abs(b - ratios).max() <= 1e-15  # (7.3.1) directed-area ratios
    assert np.abs(b @ tri - p).max() <= 1e-15  # (7.3.3)


# ----------------------------------------------------------------- §10.2 evaluation (TV-10.1)
def test_tv_10_1_three_evaluators_and_the_elevated_net() -> None:
    s = build(CUBIC())
    u, v = np.array([0.2]), np.array([0.3])
    expected = (1.3, 0.5, -0.086)
    assert np.abs(s.derivatives(u, v, 0)[0, 0, 0] - expected).max() <= 1e-15
    assert np.abs(s.points_direct(u, v)[0] - expected).max() <= 1e-15
    assert np.abs(s.points_domain_form(u, v)[0] - expected).max() <= 1e-15
    quartic = s.elevate()
    assert quartic.degree == 4 and quartic.poles.shape == (15, 3)
    assert np.abs(quartic.derivatives(u, v, 0)[0, 0, 0] - expected).max() <= 1e-15
    plane = s.tangent_plane(u, v)[0]
    assert np.abs(plane[0] - (0.8666666666667, 0.3333333333333, 0.1866666666667)).max() <= 1e-12
    assert np.abs(plane[1] - (1.2, 0.3333333333333, 0.1666666666667)).max() <= 1e-12
    assert np.abs(plane[2] - (1.533333333333, 0.6666666666667, -0.3466666666667)).max() <= 1e-12
    assert np.array_equal(tangent_plane_points(s.homogeneous(), 3, np.array([[0.2, 0.3, 0.5]]))[0], plane)
    # the point is u T100 + v T010 + w T001 of the last step
    assert np.abs(0.2 * plane[0] + 0.3 * plane[1] + 0.5 * plane[2] - expected).max() <= 1e-15


def test_de_casteljau_levels_shapes_and_corners() -> None:
    s = build(CUBIC())
    levels = de_casteljau_levels(s.poles, 3, np.array([[0.2, 0.3, 0.5]]))
    assert [lv.shape for lv in levels] == [(1, 4 - r, 4 - r, 3) for r in range(4)]
    # at the vertices the patch interpolates the corner poles
    corners = s.derivatives(np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0]), 0)[:, 0, 0]
    idx = triangle_indices(3).tolist()
    assert np.array_equal(corners, s.poles[[idx.index([3, 0, 0]), idx.index([0, 3, 0]), idx.index([0, 0, 3])]])


@pytest.mark.parametrize("n", range(1, 9))
@pytest.mark.parametrize("rational", [False, True])
def test_three_evaluators_agree(n: int, rational: bool, rng: np.random.Generator) -> None:
    s = random_patch(rng, n, rational)
    b = random_bary(rng, 200)
    # outside the triangle too (Cor. 7.3.1: de Casteljau still evaluates the polynomial)
    b = np.concatenate([b, [[1.3, -0.2, -0.1], [-0.5, 0.75, 0.75]]])
    u, v = b[:, 0], b[:, 1]
    casteljau = s.derivatives(u, v, 0)[:, 0, 0]
    assert np.abs(s.points_direct(u, v) - casteljau).max() <= 1e-13 * s.size()
    assert np.abs(s.points_domain_form(u, v) - casteljau).max() <= 1e-11 * s.size()
    h = s.homogeneous()
    assert np.abs(bernstein_sum(h, n, b) - domain_form(h, n, u, v)).max() <= 1e-11 * np.abs(h).max()


# ----------------------------------------------------------------- derivatives and normals
@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
@pytest.mark.parametrize("rational", [False, True])
def test_derivatives_against_differentiated_monomials(n: int, rational: bool, rng: np.random.Generator) -> None:
    s = random_patch(rng, n, rational)
    b = random_bary(rng, 100)
    native = s.derivatives(b[:, 0], b[:, 1], 2)
    ref = analytic_homogeneous(s, b, 2)
    ref = rational_quotient(ref, 2) if rational else ref[..., :3]
    for a, c in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        scale = max(1.0, float(np.abs(ref[:, a, c]).max()))
        assert np.abs(native[:, a, c] - ref[:, a, c]).max() <= 1e-11 * scale, (a, c)
    assert not native[:, 2, 1:].any() and not native[:, 1, 2].any()  # k + l > nder stays zero
    if n == 1:
        assert not native[:, 2, 0].any() or rational


def test_cartesian_parameters_chain_rule(rng: np.random.Generator) -> None:
    tri = np.array([[1.0, -1.0], [4.0, 0.5], [0.5, 2.0]])
    bary_s = random_patch(rng, 4, True)
    cart = TriangularBezierSurface(4, bary_s.poles, bary_s.weights, tri)
    b = random_bary(rng, 50)
    xy = b @ tri
    d_xy = cart.derivatives(xy[:, 0], xy[:, 1], 2)
    d_uv = bary_s.derivatives(b[:, 0], b[:, 1], 2)
    assert np.abs(d_xy[:, 0, 0] - d_uv[:, 0, 0]).max() <= 1e-14
    # (u, v) = A (x, y) + c with A = d(u, v)/d(x, y) from M⁻¹ (E12)
    minv = np.linalg.inv(np.c_[np.ones(3), tri])
    a = minv[1:, :2].T  # a[p, q] = d(u, v)_p / d(x, y)_q
    tu, tv = d_uv[:, 1, 0], d_uv[:, 0, 1]
    assert np.abs(d_xy[:, 1, 0] - (a[0, 0] * tu + a[1, 0] * tv)).max() <= 1e-12
    assert np.abs(d_xy[:, 0, 1] - (a[0, 1] * tu + a[1, 1] * tv)).max() <= 1e-12
    tuu, tuv, tvv = d_uv[:, 2, 0], d_uv[:, 1, 1], d_uv[:, 0, 2]
    xx = a[0, 0] ** 2 * tuu + 2 * a[0, 0] * a[1, 0] * tuv + a[1, 0] ** 2 * tvv
    assert np.abs(d_xy[:, 2, 0] - xx).max() <= 1e-11 * max(1.0, float(np.abs(xx).max()))
    # finite differences in x as an independent oracle
    e = 1e-6
    fd = (cart.derivatives(xy[:, 0] + e, xy[:, 1], 0) - cart.derivatives(xy[:, 0] - e, xy[:, 1], 0))[:, 0, 0] / (2 * e)
    assert np.abs(fd - d_xy[:, 1, 0]).max() <= 1e-6 * max(1.0, float(np.abs(fd).max()))


@pytest.mark.parametrize("n", [1, 2, 4, 7])
@pytest.mark.parametrize("rational", [False, True])
def test_tangent_plane_normal_equals_the_derivative_normal(n: int, rational: bool, rng: np.random.Generator) -> None:
    """Property 7.3.5: the plane of T^{n-1}_100, T^{n-1}_010, T^{n-1}_001 is the tangent plane, same orientation."""
    s = random_patch(rng, n, rational)
    b = random_bary(rng, 200)
    d = s.evaluate(b[:, 0], b[:, 1], 1, normals=True)
    tp = s.tangent_plane_normals(b[:, 0], b[:, 1])
    ok = np.linalg.norm(d["normals"], axis=-1) > 0.5
    assert ok.sum() >= 190
    assert np.abs(tp[ok] - d["normals"][ok]).max() <= 1e-9
    plane = s.tangent_plane(b[:, 0], b[:, 1])
    nrm = np.cross(plane[:, 0] - plane[:, 2], plane[:, 1] - plane[:, 2])
    off = np.abs(np.sum((d["points"] - plane[:, 2]) * nrm, axis=-1)) / np.linalg.norm(nrm, axis=-1)
    assert off.max() <= 1e-12 * s.size()  # the point lies on the tangent plane
    # a clockwise domain triangle: normals follow d/dx x d/dy
    cw = TriangularBezierSurface(n, s.poles, s.weights, [[0, 0], [0, 1], [1, 0]])
    xy = b @ cw.domain_triangle
    dc = cw.evaluate(xy[:, 0], xy[:, 1], 1, normals=True)["normals"]
    assert np.abs(cw.tangent_plane_normals(xy[:, 0], xy[:, 1])[ok] - dc[ok]).max() <= 1e-9
    assert np.abs(dc[ok] + d["normals"][ok]).max() <= 1e-9


# ----------------------------------------------------------------- elevation (7.3.12) and Theorem 7.3.1
@pytest.mark.parametrize("n", range(1, 9))
@pytest.mark.parametrize("rational", [False, True])
def test_elevation_leaves_the_surface_unchanged(n: int, rational: bool, rng: np.random.Generator) -> None:
    s = random_patch(rng, n, rational)
    e = s.elevate(3)
    assert e.degree == n + 3 and e.rational == rational
    b = random_bary(rng, 300)
    assert np.abs(e.derivatives(b[:, 0], b[:, 1], 1) - s.derivatives(b[:, 0], b[:, 1], 1)).max() <= 1e-12 * max(
        1.0, float(np.abs(s.derivatives(b[:, 0], b[:, 1], 1)).max())
    )
    # (7.3.12) by hand for one interior pole of the first step
    one = s.elevate().homogeneous()
    h = to_dense(s.homogeneous(), n)
    i, j, k = 1, 0, n  # i + j + k = n + 1
    expected = (i * h[i - 1, j] + k * h[i, j]) / (n + 1)
    assert np.abs(one[triangle_indices(n + 1).tolist().index([i, j, k])] - expected).max() <= 1e-15 * np.abs(h).max()


def test_theorem_7_3_1_elevated_nets_converge_like_one_over_n() -> None:
    s = build(CUBIC())
    rows = s.elevation_convergence(117)
    deg = np.array([r["degree"] for r in rows])
    dist = np.array([r["distance"] for r in rows])
    assert deg[0] == 3 and deg[-1] == 120 and dist[0] > 0.1
    assert np.all(np.diff(dist) < 0)  # monotone
    prod = dist * deg
    # distance x N levels off (O(1/N)): the product changes by < 3 % over the last doubling of N
    assert abs(prod[-1] / prod[deg == 60][0] - 1) < 0.03
    # and it is not faster than 1/N: the ratio for N -> 2N is ~ 1/2, not 1/4
    assert 0.45 < dist[-1] / dist[deg == 60][0] < 0.55
    rat = build(EXAMPLES["triangular_octant_quartic"][1]()).elevation_convergence(60)
    d = np.array([r["distance"] for r in rat])
    assert d[-1] < d[0] / 8 and abs((d[-1] * 64) / (d[len(d) // 2 - 2] * 32) - 1) < 0.1
    with pytest.raises(InvalidInput) as e:
        s.elevation_convergence(-1)
    assert e.value.code == "bad_value"


# ----------------------------------------------------------------- blossom and subdivision (7.3.13)-(7.3.15), E13
def test_blossom_properties(rng: np.random.Generator) -> None:
    s = random_patch(rng, 4, False)
    h, n = s.homogeneous(), 4
    x = np.array([0.2, 0.5, 0.3])
    assert np.abs(blossom(h, n, np.tile(x, (n, 1)))[:3] - s.derivatives(x[:1], x[1:2], 0)[0, 0, 0]).max() <= 1e-15
    e = np.eye(3)
    for c, (i, j, k) in enumerate(triangle_indices(n).tolist()):
        args = np.concatenate([np.tile(e[0], (i, 1)), np.tile(e[1], (j, 1)), np.tile(e[2], (k, 1))])
        assert np.abs(blossom(h, n, args) - h[c]).max() <= 1e-15
    args = rng.dirichlet(np.ones(3), size=n)
    assert np.abs(blossom(h, n, args) - blossom(h, n, args[::-1])).max() <= 1e-14  # symmetric


def test_tv_10_2_subdivision_and_erratum_e13() -> None:
    s = build(CUBIC())
    h1 = np.array([0.2, 0.3, 0.5])
    sub = s.subdivide([h1, [0, 1, 0], [0, 0, 1]])
    got = sub.derivatives(np.array([0.3]), np.array([0.45]), 0)[0, 0, 0]
    assert np.abs(got - (1.34, 0.4, -0.106672)).max() <= 1e-13
    assert np.abs(s.derivatives(np.array([0.06]), np.array([0.54]), 0)[0, 0, 0] - got).max() <= 1e-15
    # T*_ijk = T^i_0jk(H1): level i of de Casteljau at H1 (the text's superscript n - 1 is wrong)
    levels = de_casteljau_levels(s.poles, 3, h1[None])
    for c, (i, j, _k) in enumerate(triangle_indices(3).tolist()):
        assert np.abs(sub.poles[c] - levels[i][0, 0, j]).max() <= 1e-15
    # the literal (7.3.15) T^{n-1}_0jk exists only for j + k <= 1 and differs where it exists
    assert np.abs(sub.poles[triangle_indices(3).tolist().index([2, 0, 1])] - levels[2][0, 0, 0]).max() <= 1e-15
    assert np.abs(sub.poles[triangle_indices(3).tolist().index([3, 0, 0])] - levels[2][0, 0, 0]).max() > 0.05


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
@pytest.mark.parametrize("rational", [False, True])
def test_subdivision_onto_any_triangle_reproduces_the_surface(n: int, rational: bool, rng: np.random.Generator) -> None:
    s = random_patch(rng, n, rational)
    # inside, partly outside (Cor. 7.3.1), and a reflected (clockwise) sub-triangle
    for corners in (
        rng.dirichlet(np.ones(3), size=3),
        np.array([[1.2, -0.1, -0.1], [0.1, 0.8, 0.1], [-0.3, 0.3, 1.0]]),
        np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [0.6, 0.2, 0.2]]),
    ):
        bs = random_bary(rng, 150)
        b = bs @ corners
        net = subdivide_net(s.homogeneous(), n, corners)  # homogeneous: weights may change sign outside T
        mine = de_casteljau(net, n, bs)[:, 0, 0]
        theirs = de_casteljau(s.homogeneous(), n, b)[:, 0, 0]
        assert np.abs(mine - theirs).max() <= 1e-12 * max(1.0, float(np.abs(theirs).max()))
        if net[:, 3].min() > 0:
            sub = s.subdivide(corners)
            got = sub.derivatives(bs[:, 0], bs[:, 1], 0)[:, 0, 0]
            assert np.abs(got - theirs[:, :3] / theirs[:, 3:]).max() <= 1e-12 * max(s.size(), float(np.abs(got).max()))
    # the three sub-triangles at an interior point H have the original corner poles
    hh = np.array([0.2, 0.3, 0.5])
    net = subdivide_net(s.homogeneous(), n, np.array([hh, [0, 1, 0], [0, 0, 1]]))
    idx = triangle_indices(n)
    keep = idx[:, 0] == 0
    assert np.abs(net[keep] - s.homogeneous()[keep]).max() <= 1e-15 * np.abs(net).max()


def test_subdivision_with_a_domain_triangle_keeps_cartesian_parameters(rng: np.random.Generator) -> None:
    tri = [[0.0, 0.0], [2.0, 0.0], [0.0, 1.0]]
    s = random_patch(rng, 3, True, triangle=tri)
    sub = s.subdivide([[0.5, 0.5, 0.0], [0.0, 0.5, 0.5], [0.5, 0.0, 0.5]])
    assert sub.domain_triangle is not None
    assert np.allclose(sub.domain_triangle, [[1.0, 0.0], [1.0, 0.5], [0.0, 0.5]])
    x, y = np.array([0.7, 0.9]), np.array([0.2, 0.3])
    assert np.abs(sub.derivatives(x, y, 1) - s.derivatives(x, y, 1)).max() <= 1e-12


# ----------------------------------------------------------------- §10.5 degenerate conversion (TV-10.3, TV-10.4)
def test_tv_10_3_degenerate_rectangle() -> None:
    s = build(CUBIC())
    (patch,) = s.to_bspline().patches
    assert (patch.u_degree, patch.v_degree) == (3, 3) and patch.weights is None
    assert (
        np.abs(patch.derivatives(np.array([0.35]), np.array([0.6]), 0)[0, 0, 0] - (0.91, 0.26, 0.303238)).max() <= 1e-13
    )
    assert np.abs(s.derivatives(np.array([0.35]), np.array([0.39]), 0)[0, 0, 0] - (0.91, 0.26, 0.303238)).max() <= 1e-15
    assert np.ptp(patch.poles[3], axis=0).max() == 0.0  # row i = n collapses exactly to T300
    # the quadratic example of §10.8
    quad = {
        (2, 0, 0): [1, 0, 0],
        (0, 2, 0): [0, 1, 0],
        (0, 0, 2): [0, 0, 0],
        (1, 1, 0): [0.5, 0.5, 1],
        (1, 0, 1): [0.5, 0, 0.5],
        (0, 1, 1): [0, 0.5, 0.5],
    }
    q = TriangularBezierSurface.from_net(quad)
    rows = degenerate_net(q.poles, 2)
    expected = [
        [(0, 0, 0), (0, 0.5, 0.5), (0, 1, 0)],
        [(0.5, 0, 0.5), (0.5, 0.25, 0.75), (0.5, 0.5, 1)],
        [(1, 0, 0)] * 3,
    ]
    assert np.abs(rows - np.array(expected)).max() <= 1e-15
    (qp,) = q.to_bspline().patches
    assert np.abs(qp.derivatives(np.array([0.3]), np.array([0.7]), 0)[0, 0, 0] - (0.3, 0.49, 0.4599)).max() <= 1e-15
    # parametric notes: s = 0 is the edge T2T3 (T3 at t = 0, T2 at t = 1)
    assert np.array_equal(rows[0, 0], quad[(0, 0, 2)]) and np.array_equal(rows[0, 2], quad[(0, 2, 0)])


def test_tv_10_4_rational_quartic_octant() -> None:
    s = build(EXAMPLES["triangular_octant_quartic"][1]())
    g = s.samples(60)
    pts = s.derivatives(*g, 0)[:, 0, 0]
    assert np.abs(np.sum(pts * pts, axis=-1) - 1).max() <= 2e-15  # a few ulp (math-spec: < 8e-16 on its grid)
    x = s.derivatives(np.array([0.2]), np.array([0.3]), 0)[0, 0, 0]
    assert np.abs(x - (0.3567180611145, 0.5093370228232, 0.7831526173463)).max() <= 1e-12
    c = s.derivatives(np.array([1 / 3]), np.array([1 / 3]), 0)[0, 0, 0]
    assert np.abs(c - np.ones(3) / math.sqrt(3)).max() <= 1e-15
    (patch,) = s.to_bspline().patches
    assert patch.weights is not None and abs(patch.weights.min() - 3.3447) < 1e-4  # math-spec: ">= 3.3447" (rounded)
    q = patch.derivatives(np.array([0.35]), np.array([0.6]), 0)[0, 0, 0]
    assert np.abs(q - (0.5976177608056, 0.6548049468503, 0.462691574972)).max() <= 1e-12
    assert abs(np.linalg.norm(q) - 1) <= 1e-15


def test_degenerate_net_is_the_bilinear_blossom_of_the_collapsed_square(rng: np.random.Generator) -> None:
    """§10.5's Q formula and the quad blossom agree for the square (T3, T1, T2, T1) (A = T3 first)."""
    for n in (1, 2, 5, 9):
        s = random_patch(rng, n, True)
        h = s.homogeneous()
        idx = triangle_indices(n)
        perm = np.zeros((n + 1, n + 1, 4))
        new = idx[:, [2, 0, 1]]
        perm[new[:, 0], new[:, 1]] = h
        e = np.eye(3)
        via_blossom = bilinear_patch_net(perm, n, e[1], e[2], e[1])
        assert np.abs(via_blossom - degenerate_net(h, n)).max() <= 1e-14 * np.abs(h).max()


# ----------------------------------------------------------------- three quads
@pytest.mark.parametrize("n", [1, 2, 4, 8])
@pytest.mark.parametrize("rational", [False, True])
def test_three_quads_reproduce_the_patch(n: int, rational: bool, rng: np.random.Generator) -> None:
    s = random_patch(rng, n, rational, "three_quads")
    conv = s.to_bspline()
    assert len(conv.patches) == 3 and conv.exact and conv.max_error == 0.0
    for p in conv.patches:
        assert (p.u_degree, p.v_degree) == (n, n) and p.rational == rational
        assert np.ptp(p.poles[-1], axis=0).max() > 1e-3 and np.ptp(p.poles[:, -1], axis=0).max() > 1e-3
    b = random_bary(rng, 300)
    assert (
        np.abs(patch_points(s, b[:, 0], b[:, 1]) - s.derivatives(b[:, 0], b[:, 1], 0)[:, 0, 0]).max()
        <= 1e-13 * s.size()
    )
    # the parameter map inverts the bilinear maps: quad q at (s, t) is the patch at L_q(s, t)
    idx, ps, pt = conv.param_map(b[:, 0], b[:, 1])
    assert set(idx.tolist()) == {0, 1, 2} and ps.min() >= 0 and ps.max() <= 1 and pt.min() >= 0 and pt.max() <= 1
    a, bb, d, c = np.eye(3)[0], np.array([0.5, 0.5, 0]), np.array([0.5, 0, 0.5]), np.ones(3) / 3
    frame = (1 - ps)[:, None] * (1 - pt)[:, None] * a + (ps * (1 - pt))[:, None] * bb
    frame += ((1 - ps) * pt)[:, None] * d + (ps * pt)[:, None] * c
    perms = np.array([(0, 1, 2), (1, 2, 0), (2, 0, 1)])[idx]
    back = np.zeros_like(frame)
    back[np.arange(b.shape[0])[:, None], perms] = frame
    assert np.abs(back - b).max() <= 1e-14


def test_three_quad_seams_and_corners(rng: np.random.Generator) -> None:
    s = random_patch(rng, 5, True, "three_quads")
    p0, p1, p2 = s.to_bspline().patches
    t = np.linspace(0, 1, 11)
    one, zero = np.ones_like(t), np.zeros_like(t)
    # quad 0's edge s = 1 (M12 -> C) is quad 1's edge t = 1 (M21 -> C)
    a = p0.derivatives(one, t, 0)[:, 0, 0]
    b = p1.derivatives(t, one, 0)[:, 0, 0]
    assert np.abs(a - b).max() <= 1e-14
    centre = s.derivatives(np.array([1 / 3]), np.array([1 / 3]), 0)[0, 0, 0]
    for p in (p0, p1, p2):
        assert np.abs(p.derivatives(one[:1], one[:1], 0)[0, 0, 0] - centre).max() <= 1e-14
    corner = p2.derivatives(zero[:1], zero[:1], 0)[0, 0, 0]
    assert np.abs(corner - s.derivatives(np.array([0.0]), np.array([0.0]), 0)[0, 0, 0]).max() <= 1e-15
    nets = three_quad_nets(s.homogeneous(), 5)
    assert len(nets) == 3 and nets[0].shape == (6, 6, 4) and nets[0][..., 3].min() > 0


# ----------------------------------------------------------------- OCCT: cross-check, faces, STEP, STL
def _occt_vs_native(s: TriangularBezierSurface, kernel, samples: int = 21) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Points, first derivatives (through the conversion's Jacobian) and normals against OCCT."""
    u, v = s.samples(samples)
    conv = s.to_bspline()
    idx, pu, pv = conv.param_map(u, v)
    occt = np.zeros((u.size, 2, 2, 3))
    nrm = np.zeros((u.size, 3))
    for k in np.unique(idx):
        sel = idx == k
        occt[sel] = kernel.evaluate(conv.patches[int(k)], pu[sel], pv[sel], 1)
        nrm[sel] = kernel.normals(conv.patches[int(k)], pu[sel], pv[sel])
    native = s.derivatives(u, v, 1)
    jac = s.conversion_jacobian(u, v)
    first = np.einsum("kab,kbc->kac", jac, np.stack([native[:, 1, 0], native[:, 0, 1]], axis=1))
    regular = np.abs(np.linalg.det(jac)) > 1e-12
    n_native = unit_normals(native[:, 1, 0], native[:, 0, 1])
    ok = regular & (np.linalg.norm(nrm, axis=-1) > 0.5)
    ang = np.arctan2(np.linalg.norm(np.cross(n_native[ok], nrm[ok]), axis=-1), np.sum(n_native[ok] * nrm[ok], axis=-1))
    return {
        "points": float(np.linalg.norm(native[:, 0, 0] - occt[:, 0, 0], axis=-1).max()),
        "du": float(
            np.linalg.norm(first[:, 0] - occt[:, 1, 0], axis=-1).max() / np.linalg.norm(first[:, 0], axis=-1).max()
        ),
        "dv": float(
            np.linalg.norm(first[:, 1] - occt[:, 0, 1], axis=-1).max() / np.linalg.norm(first[:, 1], axis=-1).max()
        ),
        "normals_deg": float(np.degrees(ang).max()),
        "singular": float((~regular).sum()),
    }


def _assert_crosscheck(s: TriangularBezierSurface, kernel, step: bool = True) -> dict[str, float]:  # type: ignore[no-untyped-def]
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=step)
    checks = {c.name: c for c in rep.checks}
    if JACOBIAN_SUPPORTED:
        assert rep.passed, [c for c in rep.checks if not c.passed]
    else:  # this build's cross-check compares derivatives by per-direction scales only (see the report's diff)
        assert {c.name for c in rep.checks if not c.passed} <= {"du", "dv", "normals"}
    own = _occt_vs_native(s, kernel)
    tol = 1e-12 * rep.size
    assert checks["points"].max_deviation <= tol and own["points"] <= tol, (checks["points"], own)
    assert own["du"] <= 1e-12 and own["dv"] <= 1e-12, own
    assert own["normals_deg"] <= 1e-7, own
    for key in ("closed_form_bernstein_sum", "op_elevate", "op_insert_knot", "op_segment") + (
        ("step_roundtrip",) if step else ()
    ):
        assert checks[key].passed and checks[key].max_deviation <= tol, checks[key]
    return {"points": checks["points"].max_deviation / rep.size, **own}


@pytest.mark.parametrize("n", range(1, 9))
@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("conversion", ["degenerate", "three_quads"])
def test_crosscheck_degrees_1_to_8(n: int, rational: bool, conversion: str, kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    s = random_patch(rng, n, rational, conversion)
    _assert_crosscheck(s, kernel, step=n in (1, 4, 8))


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_crosscheck_through_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = build(EXAMPLES[name][1]())
    _assert_crosscheck(s, kernel)
    assert s.to_bspline().method == f"triangular_{s.conversion}"


@pytest.mark.parametrize("conversion", ["degenerate", "three_quads"])
def test_cartesian_and_clockwise_domain_triangles_crosscheck(conversion: str, kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    for tri in ([[1.0, -1.0], [4.0, 0.5], [0.5, 2.0]], [[0.0, 0.0], [0.0, 3.0], [2.0, 0.0]]):
        s = random_patch(rng, 3, True, conversion, triangle=tri)
        _assert_crosscheck(s, kernel, step=False)


@pytest.mark.parametrize("name", ["triangular_octant_quartic", "triangular_octant_quartic_three_quads"])
def test_octant_through_occt_and_step_on_the_unit_sphere(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = build(EXAMPLES[name][1]())
    conv = s.to_bspline()
    u, v = s.samples(41)
    idx, pu, pv = conv.param_map(u, v)
    faces = kernel.read_step(kernel.write_step(kernel.make_shape(conv.patches)))
    assert len(faces) == len(conv.patches)
    worst_occt = worst_step = 0.0
    for k in np.unique(idx):
        sel = idx == k
        pts = kernel.evaluate(conv.patches[int(k)], pu[sel], pv[sel], 0)[:, 0, 0]
        worst_occt = max(worst_occt, float(np.abs(np.linalg.norm(pts, axis=-1) - 1).max()))
        back = faces[int(k)].surface
        assert back.shape == conv.patches[int(k)].shape
        pts = kernel.evaluate(back, pu[sel], pv[sel], 0)[:, 0, 0]
        worst_step = max(worst_step, float(np.abs(np.linalg.norm(pts, axis=-1) - 1).max()))
    assert worst_occt <= 1e-13 and worst_step <= 1e-13, (worst_occt, worst_step)


@pytest.mark.parametrize("conversion", ["degenerate", "three_quads"])
def test_faces_valid_shell_and_stl(conversion: str, kernel) -> None:  # type: ignore[no-untyped-def]
    from OCP.BRepCheck import BRepCheck_Analyzer
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SHELL

    s = build(EXAMPLES["triangular_octant_quartic"][1]() | {"conversion": conversion})
    patches = s.to_bspline().patches
    for p in patches:
        assert BRepCheck_Analyzer(kernel.make_face(p)).IsValid()
    shape = kernel.make_shape(patches)
    assert shape.ShapeType() == (TopAbs_FACE if conversion == "degenerate" else TopAbs_SHELL)
    m = kernel.mesh(shape, 1e-3, 0.3)
    verts = np.array(m.vertices)
    assert len(m.faces) > 50
    assert np.abs(np.linalg.norm(verts, axis=-1) - 1).max() <= 1e-6
    stl = kernel.mesh_bytes(m, "stl")
    assert len(stl) == 84 + 50 * len(m.faces)


# ----------------------------------------------------------------- parameters: check_params, samples, grid
def test_check_params_refuses_clamps_and_snaps() -> None:
    s = build(CUBIC())
    u, v = s.check_params(np.array([0.2, 1.0 + 5e-13, -5e-13]), np.array([0.3, 0.0, 0.5]))
    assert u.tolist()[0] == 0.2 and u[1] <= 1.0 and u[2] == 0.0 and np.all(u + v <= 1.0)
    with pytest.raises(OutOfDomain) as e:
        s.check_params(np.array([0.2, 0.6]), np.array([0.3, 0.5]), field="params")
    assert e.value.code == "out_of_domain" and e.value.field == ("params", 1)
    with pytest.raises(OutOfDomain) as e:
        s.check_params(np.array([-1e-9]), np.array([0.5]))
    assert e.value.field == ("params", 0)
    cu, cv = s.check_params(np.array([0.6, -0.5, 2.0]), np.array([0.6, 0.25, -1.0]), clamp=True)
    assert np.allclose(np.c_[cu, cv], [[0.5, 0.5], [0.0, 0.25], [1.0, 0.0]])
    with pytest.raises(InvalidInput) as e:
        s.check_params(np.array([np.nan]), np.array([0.0]))
    assert e.value.code == "not_finite"
    cart = build(CUBIC() | {"domain_triangle": [[0, 0], [4, 0], [1, 3]]})
    x, y = cart.check_params(np.array([2.0]), np.array([1.0]))
    assert (x[0], y[0]) == pytest.approx((2.0, 1.0), abs=1e-15)
    with pytest.raises(OutOfDomain) as e:
        cart.check_params(np.array([2.0, 5.0]), np.array([1.0, 1.0]))
    assert e.value.field == ("params", 1)
    x, y = cart.check_params(np.array([5.0]), np.array([0.0]), clamp=True)
    assert (x[0], y[0]) == pytest.approx((4.0, 0.0))


def test_from_barycentric() -> None:
    s = build(CUBIC())
    u, v = s.from_barycentric([[0.2, 0.3, 0.5], [1, 0, 0]])
    assert u.tolist() == [0.2, 1.0] and v.tolist() == [0.3, 0.0]
    with pytest.raises(InvalidInput) as e:
        s.from_barycentric([[0.2, 0.3, 0.5], [0.2, 0.3, 0.6]])
    assert e.value.code == "barycentric_sum" and e.value.field == ("params", 1)
    with pytest.raises(InvalidInput) as e:
        s.from_barycentric([[0.2, 0.8]])
    assert e.value.code == "bad_shape"
    cart = build(CUBIC() | {"domain_triangle": [[0, 0], [4, 0], [1, 3]]})
    x, y = cart.from_barycentric([[0.25, 5 / 12, 1 / 3]])
    assert (x[0], y[0]) == pytest.approx((2.0, 1.0), abs=1e-15)


def test_samples_and_grid() -> None:
    s = build(CUBIC())
    u, v = s.samples(5)
    pts = {(round(a, 12), round(b, 12)) for a, b in zip(u.tolist(), v.tolist(), strict=True)}
    assert {(1.0, 0.0), (0.0, 1.0), (0.0, 0.0), (0.5, 0.5), (0.25, 0.0)} <= pts
    assert (round(1 / 3, 12), round(1 / 3, 12)) in pts  # the centroid (three_quads' corner)
    assert np.all(u >= 0) and np.all(v >= 0) and np.all(u + v <= 1 + 1e-15)
    assert u.size == 15 + 27
    gu, gv = s.grid(3, 4)
    assert gu.size == 12 and np.allclose(gu[:4], 0.0) and np.allclose(gv[:4], [0, 1 / 3, 2 / 3, 1])
    assert np.allclose(gu[8:], 1.0) and np.allclose(gv[8:], 0.0)  # s = 1 collapses onto T1
    assert s.tensor_domain is False and s.domain() == ((0.0, 1.0), (0.0, 1.0))
    cart = build(CUBIC() | {"domain_triangle": [[0, 0], [4, 0], [1, 3]]})
    assert cart.domain() == ((0.0, 4.0), (0.0, 3.0))
    x, y = cart.samples(3)
    bu, bv = s.samples(3)
    assert np.abs(np.c_[x, y] - np.c_[bu, bv, 1 - bu - bv] @ cart.domain_triangle).max() <= 1e-15
    assert cartesian_to_barycentric(cart.domain_triangle, x, y).min() >= -1e-15


# ----------------------------------------------------------------- spec and bad inputs (§10.7)
def test_spec_round_trip_and_order_independence() -> None:
    for name, (_, make) in EXAMPLES.items():
        spec = make()
        json.dumps(spec)
        s = build(spec)
        again = build(json.loads(json.dumps(s.to_spec())))
        assert again.to_spec() == s.to_spec(), name
        assert np.array_equal(again.poles, s.poles)
        shuffled = dict(spec, poles=spec["poles"][::-1])
        assert np.array_equal(build(shuffled).poles, s.poles)
    assert len(EXAMPLES) == 5 and all(k.startswith("triangular_") for k in EXAMPLES)
    pts, wts = octant_quartic_net()
    assert len(pts) == 15 and min(wts.values()) > 0


def _bad(spec: dict, code: str, field: tuple) -> None:
    with pytest.raises(InvalidInput) as e:
        build(spec)
    assert (e.value.code, e.value.field) == (code, field), (e.value.code, e.value.field, e.value.message)


def test_bad_inputs() -> None:
    good = CUBIC()
    poles = good["poles"]
    _bad({k: v for k, v in good.items() if k != "degree"}, "schema_missing", ("degree",))
    _bad(good | {"degree": 0}, "schema_greater_than_equal", ("degree",))
    _bad(good | {"degree": 26}, "schema_less_than_equal", ("degree",))
    _bad(good | {"degree": 2.0}, "schema_int_type", ("degree",))
    _bad(good | {"poles": "abc"}, "schema_list_type", ("poles",))
    _bad(good | {"poles": poles[:-1]}, "missing_index", ("poles",))
    dup = [dict(p) for p in poles]
    dup[4] = dict(dup[4], index=dup[2]["index"])
    _bad(good | {"poles": dup}, "duplicate_index", ("poles", 4, "index"))
    bad_sum = [dict(p) for p in poles]
    bad_sum[3] = dict(bad_sum[3], index=[1, 1, 2])
    _bad(good | {"poles": bad_sum}, "bad_index", ("poles", 3, "index"))
    neg = [dict(p) for p in poles]
    neg[5] = dict(neg[5], index=[-1, 2, 2])
    _bad(good | {"poles": neg}, "bad_index", ("poles", 5, "index"))
    _bad(good | {"poles": poles + [dict(poles[0])]}, "duplicate_index", ("poles", 10, "index"))
    nan = [dict(p) for p in poles]
    nan[7] = dict(nan[7], point=[0.0, float("nan"), 0.0])
    _bad(good | {"poles": nan}, "not_finite", ("poles", 7, "point"))
    short = [dict(p) for p in poles]
    short[2] = dict(short[2], point=[0.0, 1.0])
    _bad(good | {"poles": short}, "bad_shape", ("poles", 2, "point"))
    some_w = [dict(p) for p in poles]
    some_w[0] = dict(some_w[0], weight=2.0)
    _bad(good | {"poles": some_w}, "weights_all_or_none", ("poles", 1, "weight"))
    zero_w = [dict(p, weight=1.0) for p in poles]
    zero_w[6] = dict(zero_w[6], weight=0.0)
    _bad(good | {"poles": zero_w}, "weight_not_positive", ("poles", 6, "weight"))
    _bad(good | {"domain_triangle": [[0, 0], [1, 1], [2, 2]]}, "degenerate_triangle", ("domain_triangle",))
    _bad(good | {"domain_triangle": [[0, 0], [1, 1]]}, "schema_too_short", ("domain_triangle",))
    _bad(good | {"conversion": "quads"}, "schema_literal_error", ("conversion",))
    _bad(good | {"colour": "red"}, "schema_extra_forbidden", ("colour",))
    _bad(good | {"kind": "bezier"}, "schema_list_type", ("poles", 0))
    extra = [dict(p) for p in poles]
    extra[0] = dict(extra[0], colour=1)
    _bad(good | {"poles": extra}, "schema_extra_forbidden", ("poles", 0, "colour"))
    with pytest.raises(InvalidInput) as e:
        TriangularBezierSurface(3, np.zeros((9, 3)))
    assert e.value.code == "wrong_pole_count"
    s = build(good)
    with pytest.raises(InvalidInput) as e:
        s.derivatives(np.array([0.1]), np.array([0.1]), 3)
    assert e.value.code == "bad_derivative_order"
    with pytest.raises(InvalidInput) as e:
        s.elevate(23)
    assert e.value.code == "degree_out_of_range"
    with pytest.raises(InvalidInput) as e:
        s.subdivide([[0.2, 0.3, 0.5], [0, 1, 0], [0.2, 0.3, 0.5]])
    assert e.value.code == "degenerate_triangle"
    with pytest.raises(InvalidInput) as e:
        s.subdivide([[0.2, 0.3, 0.4], [0, 1, 0], [0, 0, 1]])
    assert (e.value.code, e.value.field) == ("barycentric_sum", ("corners", 0))
    octant = build(EXAMPLES["triangular_octant_quartic"][1]())
    with pytest.raises(InvalidInput) as e:  # the weight polynomial changes sign far outside the triangle
        octant.subdivide([[6.0, -2.5, -2.5], [0, 1, 0], [0, 0, 1]])
    assert (e.value.code, e.value.field) == ("weight_not_positive", ("corners",))


# ----------------------------------------------------------------- property-based invariants
@settings(max_examples=25, deadline=None)
@given(
    n=st.integers(1, 7),
    rational=st.booleans(),
    seed=st.integers(0, 2**31 - 1),
)
def test_elevation_subdivision_and_conversion_invariants(n: int, rational: bool, seed: int) -> None:
    """Elevation, subdivision at a random point and both conversions leave the surface unchanged; affine invariance."""
    rng = np.random.default_rng(seed)
    s = random_patch(rng, n, rational)
    b = random_bary(rng, 40)
    ref = s.derivatives(b[:, 0], b[:, 1], 0)[:, 0, 0]
    tol = 1e-12 * max(s.size(), float(np.abs(ref).max()))
    assert np.abs(s.elevate().derivatives(b[:, 0], b[:, 1], 0)[:, 0, 0] - ref).max() <= tol
    h = rng.dirichlet(np.ones(3))
    for corners in ([h, [0, 1, 0], [0, 0, 1]], [[1, 0, 0], h, [0, 0, 1]], [[1, 0, 0], [0, 1, 0], h]):
        sub = s.subdivide(corners)
        bs = b @ np.array(corners, dtype=float)
        assert (
            np.abs(sub.derivatives(b[:, 0], b[:, 1], 0)[:, 0, 0] - s.derivatives(bs[:, 0], bs[:, 1], 0)[:, 0, 0]).max()
            <= tol
        )
    for conversion in ("degenerate", "three_quads"):
        c = TriangularBezierSurface(n, s.poles, s.weights, None, conversion)
        assert np.abs(patch_points(c, b[:, 0], b[:, 1]) - ref).max() <= tol
    a = rng.normal(size=(3, 3))
    t = rng.normal(size=3)
    moved = TriangularBezierSurface(n, s.poles @ a.T + t, s.weights)
    assert np.abs(moved.derivatives(b[:, 0], b[:, 1], 0)[:, 0, 0] - (ref @ a.T + t)).max() <= 1e-12 * max(
        1.0, float(np.abs(ref @ a.T).max())
    )
