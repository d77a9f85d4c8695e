"""T-splines (math-spec §11): the seed's blending formula against Cox-de Boor, the test vectors TV-11.1 ...
TV-11.6, the full grid against an independent NURBS, partition of unity on analysis-suitable meshes, local
refinement (geometry unchanged, B_old = B_new M, homogeneous updates E14, NURBS knot insertion), both exact
conversions, the cross-check through OCCT, and bad inputs."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.tspline import (
    EXAMPLES,
    TV_S,
    TV_T,
    TSplineSurface,
    bernstein_rows,
    bezier_element,
    blending_function,
    insert_blending_knot,
    refine,
    refine_report,
    refine_with_matrix,
    tv_mesh,
)
from surfbridge.converters.core import operations
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck, pole_deviation

from .conftest import spec_build


def _tv(junction: bool = True, rational: bool = True, conversion: str = "nurbs") -> TSplineSurface:
    return spec_build(TSplineSurface, {**tv_mesh(junction, rational), "conversion": conversion})


def _vertex(s: TSplineSurface, a: int, b: int) -> int:
    return int(np.flatnonzero((s.st[:, 0] == TV_S[a]) & (s.st[:, 1] == TV_T[b]))[0])


def _grid_spec(n: int = 5) -> dict[str, Any]:
    """A full n x n grid on 0..n-1 with z = s t / 10."""
    verts = [{"s": float(i), "t": float(j), "point": [i, j, 0.1 * i * j]} for i in range(n) for j in range(n)]
    edges = [[i * n + j, i * n + j + 1] for i in range(n) for j in range(n - 1)]
    edges += [[i * n + j, (i + 1) * n + j] for i in range(n - 1) for j in range(n)]
    return {"kind": "tspline", "vertices": verts, "edges": edges}


def _cox_de_boor(knots: np.ndarray, x: float, p: int = 3, i: int = 0, der: int = 0) -> float:
    """The textbook recursion (0/0 = 0, half-open spans) and its derivative formula: a second implementation."""
    if der > 0:
        if p == 0:
            return 0.0
        a = knots[i + p] - knots[i]
        b = knots[i + p + 1] - knots[i + 1]
        left = p / a * _cox_de_boor(knots, x, p - 1, i, der - 1) if a > 0 else 0.0
        right = p / b * _cox_de_boor(knots, x, p - 1, i + 1, der - 1) if b > 0 else 0.0
        return left - right
    if p == 0:
        return 1.0 if knots[i] <= x < knots[i + 1] else 0.0
    a = knots[i + p] - knots[i]
    b = knots[i + p + 1] - knots[i + 1]
    left = (x - knots[i]) / a * _cox_de_boor(knots, x, p - 1, i) if a > 0 else 0.0
    right = (knots[i + p + 1] - x) / b * _cox_de_boor(knots, x, p - 1, i + 1) if b > 0 else 0.0
    return left + right


# ----------------------------------------------------------------- TV-11.1 / TV-11.2: univariate
def test_tv_11_1_blending_values_and_the_seeds_example() -> None:
    cases = [
        ([0, 1, 2, 5, 7], 3.0, 0.6),
        ([0, 1, 3, 5, 6], 4.0, 23 / 60),
        ([1, 2, 4, 5, 7], 3.0, 7 / 15),
        ([1, 3, 5, 6, 7], 4.0, 0.55),
        ([0, 0, 0, 1, 2], 0.5, 0.59375),
        ([0, 1, 1, 1, 3], 1.5, 0.421875),
    ]
    for knots, x, want in cases:
        assert abs(blending_function(knots, x)[0, 0] - want) <= 1e-15, (knots, x)
    b10 = blending_function([0, 1, 2, 5, 7], 3.0)[0, 0] * blending_function([0, 1, 3, 5, 6], 4.0)[0, 0]
    b15 = blending_function([1, 2, 4, 5, 7], 3.0)[0, 0] * blending_function([1, 3, 5, 6, 7], 4.0)[0, 0]
    assert abs(b10 - 0.23) <= 1e-15 and abs(b15 - 77 / 300) <= 1e-15
    assert blending_function([-2, -1, 0, 1, 2], 3.0)[0, 0] == 0.0  # B_00(3, 4) = 0: 3 > s_04 = 2
    # the 4-fold knot caveat: the one-sided limit from inside the support, not the seed's 0
    assert blending_function([2, 2, 2, 2, 5], 2.0)[0, 0] == 1.0
    assert blending_function([2, 2, 2, 2, 5], 2.0 + 1e-9)[0, 0] == pytest.approx(1.0, abs=1e-8)


knot_sets = st.lists(st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.5, 3.0, 4.0, 6.0]), min_size=5, max_size=5).map(sorted)


@settings(max_examples=200, deadline=None)
@given(knot_sets, st.floats(0.0, 1.0))
def test_seed_formula_equals_cox_de_boor_with_derivatives(knots: list[float], frac: float) -> None:
    k = np.array(knots)
    if k[4] == k[0]:
        return
    x = k[0] + frac * (k[4] - k[0])
    if np.any(np.isclose(x, k, rtol=0, atol=1e-9)):  # at knots only one side of a derivative jump is defined
        return
    got = blending_function(k, x, nder=2)[0]
    for d in range(3):
        want = _cox_de_boor(k, x, der=d)
        assert abs(got[d] - want) <= 1e-11 * max(1.0, abs(want)), (knots, x, d)


@pytest.mark.parametrize(("k", "c", "d"), [(0.5, 0.125, 1.0), (1.7, 0.425, 0.86), (3.1, 0.775, 0.58), (5.0, 1.0, 0.2)])
def test_tv_11_2_knot_insertion_coefficients_and_identity(k: float, c: float, d: float) -> None:
    s = [0.0, 1.0, 2.5, 4.0, 6.0]
    (first, cc), (last, dd) = insert_blending_knot(s, k)
    assert abs(cc - c) <= 1e-15 and abs(dd - d) <= 1e-15
    assert sorted([*first, last[-1]]) == sorted([*s, k])
    x = np.linspace(0.0, 6.0, 601)
    lhs = blending_function(np.tile(s, (x.size, 1)), x)[:, 0]
    rhs = cc * blending_function(np.tile(first, (x.size, 1)), x)[:, 0]
    rhs += dd * blending_function(np.tile(last, (x.size, 1)), x)[:, 0]
    assert np.abs(lhs - rhs).max() <= 1e-15


@settings(max_examples=100, deadline=None)
@given(knot_sets, st.floats(0.01, 0.99))
def test_blending_refinement_identity_property(knots: list[float], frac: float) -> None:
    k = np.array(knots)
    if k[4] == k[0]:
        return
    new = k[0] + frac * (k[4] - k[0])
    (first, c), (last, d) = insert_blending_knot(k, new)
    assert 0.0 <= c <= 1.0 and 0.0 <= d <= 1.0
    x = np.linspace(k[0], k[4], 257)
    lhs = blending_function(np.tile(k, (x.size, 1)), x)[:, 0]
    rhs = c * blending_function(np.tile(first, (x.size, 1)), x)[:, 0]
    rhs += d * blending_function(np.tile(last, (x.size, 1)), x)[:, 0]
    assert np.abs(lhs - rhs).max() <= 1e-13


# ----------------------------------------------------------------- §11.7: knot inference
def test_inferred_knots_of_the_tv_mesh() -> None:
    s = _tv()
    assert s.st.shape[0] == 77 and s.domain() == ((1.0, 8.5), (1.0, 7.0))
    sk, tk = s.knot_vectors()
    expected = {
        (3, 5): ([1, 2.5, 3, 6, 7], [3.5, 4, 5, 6.5, 7]),
        (5, 5): ([2.5, 3, 6, 7, 8.5], [3.5, 4, 5, 6.5, 7]),
        (4, 4): ([2.5, 3, 4.5, 6, 7], [2, 3.5, 4, 5, 6.5]),
        (2, 4): ([0, 1, 2.5, 3, 4.5], [2, 3.5, 4, 5, 6.5]),
        (6, 6): ([3, 6, 7, 8.5, 9], [4, 5, 6.5, 7, 8]),
        (0, 0): ([0, 0, 0, 1, 2.5], [0, 0, 0, 1, 2]),
    }
    for (a, b), (es, et) in expected.items():
        i = _vertex(s, a, b)
        assert sk[i].tolist() == es and tk[i].tolist() == et, (a, b)
    # the missing vertices (4, 5..8): the s = 4.5 line stops at the T-junction (4.5, 4)
    assert not np.any((s.st[:, 0] == 4.5) & (s.st[:, 1] > 4.0))


# ----------------------------------------------------------------- TV-11.3: a full grid is a NURBS
TV_11_3 = {
    (4.0, 3.7): (3.806158310276, 3.774661505837, 0.4919359974356),
    (1.0, 1.0): (0.7980674746151, 0.9272846380609, 0.1975055898466),
    (8.5, 7.0): (8.730582524272, 6.973300970874, 2.43631967615),
    (2.2, 6.1): (2.340854852087, 6.321970374859, 1.218384942986),
}


def test_tv_11_3_full_grid_equals_the_nurbs_to_1e_13() -> None:
    s = spec_build(TSplineSurface, EXAMPLES["tspline_full_grid"][1]())
    grid = np.array([[[a, b, 0.1 * a * b - 0.05 * a * a + 0.3 * np.sin(b)] for b in TV_T] for a in TV_S])
    w = np.array([[1.0 + 0.5 * ((i + 2 * j) % 3) for j in range(9)] for i in range(9)])
    u_flat = [0, 0, 0, *TV_S[1:-1], 9, 9, 9]
    v_flat = [0, 0, 0, *TV_T[1:-1], 8, 8, 8]
    nurbs = BSplineSurface.from_flat(3, 3, u_flat, v_flat, grid, w)  # Cox-de Boor, independent of the seed formula
    assert nurbs.domain() == s.domain()
    uv = np.array(list(TV_11_3))
    got = s.derivatives(uv[:, 0], uv[:, 1], 0)[:, 0, 0]
    assert np.abs(got - np.array(list(TV_11_3.values()))).max() <= 1e-10
    u, v = s.samples(31)
    a, b = s.derivatives(u, v, 2), nurbs.derivatives(u, v, 2)
    assert np.abs(a[:, 0, 0] - b[:, 0, 0]).max() <= 1e-13
    scale = np.abs(b).max()
    assert np.abs(a - b).max() <= 1e-13 * scale


# ----------------------------------------------------------------- TV-11.4: the T-junction mesh
TV_11_4 = {
    (4.0, 5.5): ((3.73645021645, 5.530555555556, 1.136275078683), (3.752236908872, 5.545601561231, 1.165175882928)),
    (4.5, 6.0): ((4.380009319384, 6.144444444444, 1.591162606042), (4.5397349308, 6.207154847699, 1.672000720249)),
    (3.2, 4.7): ((2.978485704589, 4.5592, 0.6520791625904), (2.966827944699, 4.473932140171, 0.6357273863722)),
    (6.9, 2.2): ((6.87285, 2.174653968254, -0.7078030016303), (6.925989870962, 2.108238833783, -0.7771651750457)),
}


@pytest.mark.parametrize("rational", [False, True])
def test_tv_11_4_t_junction_mesh_values(rational: bool) -> None:
    s = _tv(rational=rational)
    uv = np.array(list(TV_11_4))
    want = np.array([v[int(rational)] for v in TV_11_4.values()])
    got = s.derivatives(uv[:, 0], uv[:, 1], 0)[:, 0, 0]
    assert np.abs(got - want).max() <= 1e-10


@pytest.mark.parametrize("name", ["tspline_one_junction", "tspline_several_junctions", "tspline_full_grid"])
def test_partition_of_unity_on_analysis_suitable_meshes(name: str) -> None:
    s = spec_build(TSplineSurface, EXAMPLES[name][1]())
    u, v = s.samples(61)
    b = s.blending_values(u, v)
    assert np.abs(b.sum(axis=1) - 1.0).max() <= 1e-14
    assert b.min() >= -1e-15  # non-negative up to rounding (the Taylor form cancels to ~1e-17 at support ends)
    # Σ B_i = 1 with unit weights: constant control points reproduce themselves
    spec = EXAMPLES[name][1]()
    for vx in spec["vertices"]:
        vx["point"] = [2.0, -1.0, 0.5]
        vx.pop("weight", None)
    const = spec_build(TSplineSurface, spec)
    assert np.abs(const.derivatives(u, v, 0)[:, 0, 0] - [2.0, -1.0, 0.5]).max() <= 1e-14


@pytest.mark.parametrize("name", ["tspline_one_junction", "tspline_several_junctions", "tspline_full_grid"])
def test_bilinear_precision_with_control_points_at_the_greville_abscissae(name: str) -> None:
    """P_i = (ξ_i, η_i, ξ_i η_i / 10) with ξ_i = (s_i1 + s_i2 + s_i3)/3 reproduces (s, t, s t / 10): a closed
    form that tests the inferred knots, the padding and the blending functions together."""
    spec = EXAMPLES[name][1]()
    sk, tk = spec_build(TSplineSurface, spec).knot_vectors()
    xi, eta = sk[:, 1:4].mean(axis=1), tk[:, 1:4].mean(axis=1)
    for vx, x, y in zip(spec["vertices"], xi, eta, strict=True):
        vx["point"] = [x, y, 0.1 * x * y]
        vx.pop("weight", None)
    s = spec_build(TSplineSurface, spec)
    u, v = s.samples(31)
    d = s.derivatives(u, v, 1)
    assert np.abs(d[:, 0, 0] - np.stack([u, v, 0.1 * u * v], -1)).max() <= 1e-13
    assert np.abs(d[:, 1, 0] - np.stack([np.ones_like(u), 0 * u, 0.1 * v], -1)).max() <= 1e-12


def test_native_derivatives_against_finite_differences() -> None:
    s = _tv()
    rng = np.random.default_rng(5)
    u, v = rng.uniform(1.2, 8.3, 40), rng.uniform(1.2, 6.8, 40)
    d = s.derivatives(u, v, 2)
    h = 1e-5
    for k, (du, dv) in ((1, (h, 0.0)), (2, (0.0, h))):
        fd = (s.derivatives(u + du, v + dv, 1) - s.derivatives(u - du, v - dv, 1)) / (2 * h)
        first = d[:, 1, 0] if k == 1 else d[:, 0, 1]
        assert np.abs(fd[:, 0, 0] - first).max() <= 1e-8
        second = (d[:, 2, 0], d[:, 1, 1]) if k == 1 else (d[:, 1, 1], d[:, 0, 2])
        assert np.abs(fd[:, 1, 0] - second[0]).max() <= 1e-6
        assert np.abs(fd[:, 0, 1] - second[1]).max() <= 1e-6
    assert d.shape == (40, 3, 3, 3)
    assert np.all(d[:, 1, 2] == 0.0) and np.all(d[:, 2, 1] == 0.0) and np.all(d[:, 2, 2] == 0.0)


# ----------------------------------------------------------------- TV-11.5: conversion (a)
def test_tv_11_5_global_refinement_to_one_nurbs() -> None:
    s = _tv()
    u_flat, v_flat, h = s.nurbs_coefficients()
    assert u_flat.tolist() == [0, 0, 0, *TV_S[1:-1], 9, 9, 9]
    assert h.shape == (9, 9, 4)
    w = h[..., 3]
    assert w.min() >= 1.0 - 1e-15 and w.max() <= 2.0 + 1e-15
    np.testing.assert_allclose(h[4, 6, :3] / w[4, 6], [4.846153846154, 6.5, 1.933766765657], atol=1e-11)
    np.testing.assert_allclose(h[4, 5, :3] / w[4, 5], [4.04347826087, 5.0, 0.8144966306445], atol=1e-11)
    assert abs(w[4, 6] - 1.444444444444) <= 1e-11 and abs(w[4, 5] - 1.277777777778) <= 1e-11
    n = s.to_nurbs()
    assert n.u_knots.tolist() == [1.0, 2.5, 3.0, 4.5, 6.0, 7.0, 8.5] and n.u_mults.tolist() == [4, 1, 1, 1, 1, 1, 4]
    assert n.v_knots.tolist() == [1.0, 2.0, 3.5, 4.0, 5.0, 6.5, 7.0] and n.v_mults.tolist() == [4, 1, 1, 1, 1, 1, 4]
    assert n.weights is not None and n.weights.min() > 0.0
    np.testing.assert_allclose(n.poles[0, 0], TV_11_3[(1.0, 1.0)], atol=1e-12)
    assert abs(n.weights[0, 0] - 1.45380952381) <= 1e-11
    u, v = s.samples(31)
    assert np.abs(n.derivatives(u, v, 0) - s.derivatives(u, v, 0)).max() <= 4e-14
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and len(conv.patches) == 1
    idx, pu, pv = conv.param_map(u, v)
    assert np.all(idx == 0) and np.array_equal(pu, u) and np.array_equal(pv, v)


# ----------------------------------------------------------------- TV-11.6: conversion (b)
def test_tv_11_6_extraction_rows_and_elements() -> None:
    np.testing.assert_allclose(bernstein_rows([1, 2, 4, 5, 7], 2, 4), [1 / 12, 1 / 4, 3 / 4, 13 / 20], atol=1e-15)
    np.testing.assert_allclose(
        bernstein_rows([2.5, 3, 4.5, 6, 7], 3, 4.5),
        [0.03571428571429, 0.1428571428571, 0.5714285714286, 0.5982142857143],
    )
    np.testing.assert_allclose(
        bernstein_rows([1, 2.5, 3, 6, 7], 3, 6), [0.4698412698413, 0.8888888888889, 0.2222222222222, 0.05555555555556]
    )
    assert bernstein_rows([1, 2, 4, 5, 7], 7, 8).tolist() == [0.0] * 4
    s = _tv()
    e = bezier_element(s, (3, 6), (6.5, 7))  # above the two-bay extension: no knot at 4.5
    assert e.weights is not None
    np.testing.assert_allclose(e.poles[0, 0], [2.76732611671, 6.655592882917, 1.554550745865], atol=1e-11)
    np.testing.assert_allclose(e.poles[3, 3], [6.255670103093, 6.979381443299, 2.54384276135], atol=1e-11)
    assert abs(e.weights[0, 0] - 1.594642857143) <= 1e-11 and abs(e.weights[3, 3] - 1.632996632997) <= 1e-11
    np.testing.assert_allclose(
        e.derivatives(np.array([4.5]), np.array([6.75]), 0)[0, 0, 0], [4.418074842821, 6.817173908442, 2.048985536142]
    )
    f = bezier_element(s, (3, 4.5), (5, 6.5))
    assert f.weights is not None and abs(f.weights[0, 0] - 1.444880952381) <= 1e-11
    np.testing.assert_allclose(f.poles[0, 0], [2.840226854522, 4.837329378485, 0.7421869759109], atol=1e-11)
    np.testing.assert_allclose(
        f.derivatives(np.array([3.75]), np.array([5.75]), 0)[0, 0, 0], [3.481439324348, 5.871117398702, 1.29584730252]
    )
    for el in (e, f):
        (a, b), (c, d) = el.domain()
        uu, vv = np.meshgrid(np.linspace(a, b, 5), np.linspace(c, d, 5), indexing="ij")
        assert (
            np.abs(el.derivatives(uu.ravel(), vv.ravel(), 1) - s.derivatives(uu.ravel(), vv.ravel(), 1)).max() <= 1e-13
        )
    with pytest.raises(InvalidInput) as exc:
        bezier_element(s, (3, 6), (3.5, 4))  # below the junction: 4.5 is a knot there
    assert exc.value.code == "element_not_polynomial"
    with pytest.raises(InvalidInput, match="inside the domain") as exc:
        bezier_element(s, (0, 6), (3.5, 4))
    assert exc.value.code == "element_outside_domain"


def test_bezier_extraction_equals_extracting_the_nurbs_and_the_native_surface() -> None:
    s = _tv(conversion="bezier_extraction")
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and conv.scales is None
    ours = conv.patches
    theirs = [p for row in operations.extract_bezier(s.to_nurbs()) for p in row]
    assert len(ours) == len(theirs) == 36
    assert max(pole_deviation(a, b) for a, b in zip(ours, theirs, strict=True)) <= 1e-13
    u, v = s.samples(25)
    idx, pu, pv = conv.param_map(u, v)
    assert np.array_equal(pu, u) and np.array_equal(pv, v)
    for k in np.unique(idx):
        sel = idx == k
        (a, b), (c, d) = ours[k].domain()
        assert np.all((u[sel] >= a) & (u[sel] <= b) & (v[sel] >= c) & (v[sel] <= d))
        got = ours[k].derivatives(pu[sel], pv[sel], 2)
        assert np.abs(got - s.derivatives(u[sel], v[sel], 2)).max() <= 1e-12
    # a point on an interior knot line belongs to the upper/right element, the domain end to the last one
    i0, _, _ = conv.param_map(np.array([3.0, 8.5]), np.array([5.0, 7.0]))
    assert ours[int(i0[0])].domain() == ((3.0, 4.5), (5.0, 6.5))
    assert ours[int(i0[1])].domain() == ((7.0, 8.5), (6.5, 7.0))
    ops = s.extraction_operators()
    assert len(ops) == 36
    a, c = ops[0]
    hom = s.homogeneous_points()
    np.testing.assert_allclose((c.T @ hom[a]).reshape(4, 4, 4), ours[0].homogeneous(), atol=1e-14)


# ----------------------------------------------------------------- the cross-check through OCCT
@pytest.mark.parametrize("conversion", ["nurbs", "bezier_extraction"])
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_crosscheck_through_occt(name: str, conversion: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = spec_build(TSplineSurface, {**EXAMPLES[name][1](), "conversion": conversion})
    rep = crosscheck(s, kernel, samples=17, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_error == 0.0
    assert rep.max_point_deviation <= 1e-12 * rep.size
    assert rep.max_derivative_deviation <= 1e-12
    assert rep.max_normal_angle_deg <= 1e-9
    step = next(c for c in rep.checks if c.name == "step_roundtrip")
    assert step.max_deviation <= 1e-12 * rep.size


def test_crosscheck_of_a_refined_tspline(kernel) -> None:  # type: ignore[no-untyped-def]
    s = refine(_tv(conversion="bezier_extraction"), [(3.7, 2.9), (5.0, 6.0)])
    rep = crosscheck(s, kernel, samples=13, step_roundtrip=True)
    assert rep.passed and rep.max_point_deviation <= 1e-12 * rep.size


# ----------------------------------------------------------------- local refinement
REFINE_CASES = [
    [(3.7, 2.9)],  # inside a face
    [(5.0, 4.0)],  # on a horizontal edge
    [(4.5, 6.5)],  # on the line of the T-junction, above it
    [(3.0, 4.4)],  # on a vertical edge
    [(3.3, 5.7), (7.7, 1.5), (4.5, 4.5)],
]


@pytest.mark.parametrize("insert", REFINE_CASES)
def test_refinement_leaves_the_surface_unchanged(insert: list[tuple[float, float]]) -> None:
    old = _tv()
    new, m = refine_with_matrix(old, insert)
    n_old = old.st.shape[0]
    assert np.array_equal(new.st[:n_old], old.st)  # old vertices kept, in order
    for p in insert:
        assert np.any(np.all(new.st == p, axis=1))
    assert new.domain() == old.domain()
    u, v = new.samples(31)
    a, b = old.derivatives(u, v, 2), new.derivatives(u, v, 2)
    assert np.abs(a[:, 0, 0] - b[:, 0, 0]).max() <= 1e-12 * old.size()
    assert np.abs(a - b).max() <= 1e-12 * np.abs(a).max()
    # the refinement matrix: B_old = B_new M, coefficients >= 0, P~^w = M P^w
    assert m.shape == (new.st.shape[0], n_old) and m.min() >= 0.0
    assert np.abs(old.blending_values(u, v) - new.blending_values(u, v) @ m).max() <= 1e-14
    assert np.abs(new.homogeneous_points() - m @ old.homogeneous_points()).max() <= 1e-13
    # the result is a valid T-mesh that round-trips through its spec
    back = spec_build(TSplineSurface, json.loads(json.dumps(new.to_spec())))
    assert np.array_equal(back.st, new.st) and np.abs(back.derivatives(u, v, 1) - new.derivatives(u, v, 1)).max() == 0.0
    rep = refine_report(old, new)
    assert rep["max_deviation"] <= 1e-12 * rep["size"] and rep["same_domain"]
    assert rep["vertices_before"] == 77 and rep["vertices_after"] == new.st.shape[0] > 77
    assert rep["edges_after"] > rep["edges_before"]


def test_rational_refinement_needs_homogeneous_updates_e14() -> None:
    old = _tv()
    new, m = refine_with_matrix(old, [(3.7, 2.9)])
    euclid_points = m @ old.points / m.sum(axis=1)[:, None]  # the seed's P~ = Σ c P (normalized), weights apart
    wrong = TSplineSurface(new.st, euclid_points, m @ old.weights, new.edges)  # type: ignore[operator]
    u, v = new.samples(21)
    good = np.abs(new.derivatives(u, v, 0) - old.derivatives(u, v, 0)).max()
    bad = np.abs(wrong.derivatives(u, v, 0) - old.derivatives(u, v, 0)).max()
    assert good <= 1e-12 and bad > 1e-3


def test_refining_a_full_grid_by_a_line_equals_nurbs_knot_insertion() -> None:
    old = spec_build(TSplineSurface, EXAMPLES["tspline_full_grid"][1]())
    k = 5.2
    new = refine(old, [(k, t) for t in TV_T[1:-1]])
    expected = operations.insert_knots(old.to_nurbs(), "u", [k])
    assert pole_deviation(new.to_nurbs(), expected) <= 1e-13
    u, v = new.samples(21)
    assert np.abs(new.derivatives(u, v, 1) - old.derivatives(u, v, 1)).max() <= 1e-12


def test_refinement_keeps_a_standard_tspline_standard_where_the_mesh_stays_analysis_suitable() -> None:
    old = _tv(rational=False)
    new = refine(old, [(5.0, 4.0)])  # on a full horizontal line next to the junction
    assert new.weights is None  # Σ_i M_ji = 1 for every new anchor
    u, v = new.samples(41)
    assert np.abs(new.blending_values(u, v).sum(axis=1) - 1.0).max() <= 1e-14


@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    st.lists(
        st.tuples(st.integers(11, 84).map(lambda i: i / 10), st.integers(11, 69).map(lambda j: j / 10)),
        min_size=1,
        max_size=3,
        unique=True,
    )
)
def test_refinement_invariance_property(insert: list[tuple[float, float]]) -> None:
    old = _tv()
    existing = {tuple(p) for p in old.st.tolist()}
    insert = [p for p in insert if p not in existing]
    if not insert:
        return
    new = refine(old, insert)
    rep = refine_report(old, new, samples=17)
    assert rep["max_deviation"] <= 1e-12 * rep["size"]


def test_refine_errors_name_the_insert() -> None:
    s = _tv()
    cases = [
        ([(0.5, 3.0)], "outside_domain", ("insert", 0)),
        ([(4.0, 4.0), (9.0, 4.0)], "outside_domain", ("insert", 1)),
        ([(3.0, 5.0)], "existing_vertex", ("insert", 0)),
        ([(3.7, 2.9), (3.7, 2.9)], "duplicate_insert", ("insert", 1)),
        ([(3.0 + 1e-13, 5.5)], "knots_too_close", ("insert", 0)),
        ([(3.7, 2.9, 1.0)], "bad_shape", ("insert", 0)),
        ([(float("nan"), 2.9)], "not_finite", ("insert", 0)),
        ([("a", 2.9)], "bad_type", ("insert", 0)),
        ("3.7,2.9", "bad_type", ("insert",)),
    ]
    for insert, code, where in cases:
        with pytest.raises(InvalidInput) as exc:
            refine(s, insert)
        assert exc.value.code == code and exc.value.field == where, (insert, exc.value)
    with pytest.raises(InvalidInput) as exc:
        refine_report(s, s, samples=1)
    assert exc.value.code == "samples_out_of_range"
    assert refine(s, []).st.shape == s.st.shape


# ----------------------------------------------------------------- spec, examples, protocol
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_are_json_ready_and_round_trip(name: str) -> None:
    assert name.startswith("tspline_")
    spec = json.loads(json.dumps(EXAMPLES[name][1]()))
    s = spec_build(TSplineSurface, spec)
    back = spec_build(TSplineSurface, json.loads(json.dumps(s.to_spec())))
    u, v = s.samples(11)
    assert np.array_equal(back.derivatives(u, v, 2), s.derivatives(u, v, 2))
    assert back.to_spec() == s.to_spec()
    assert s.kind == "tspline" and s.conversion == "nurbs"


def test_defaults_and_protocol_hooks() -> None:
    spec = _grid_spec()
    s = spec_build(TSplineSurface, spec)
    assert s.conversion == "nurbs" and s.weights is None and not s.rational
    assert s.domain() == ((1.0, 3.0), (1.0, 3.0))
    ku, kv = s.knot_lines()
    assert ku.tolist() == [1.0, 2.0, 3.0] and kv.tolist() == [1.0, 2.0, 3.0]
    assert s.faces().shape == (16, 4)
    assert np.array_equal(s.control_points(), s.points)
    assert "weight" not in s.to_spec()["vertices"][0]
    u, v = s.samples(9)
    with pytest.raises(InvalidInput) as exc:
        s.derivatives(u, v, -1)
    assert exc.value.code == "bad_value"
    # an edge through intermediate vertices is split there
    n = 5
    long = [e for e in spec["edges"] if not (e[0] // n == 0 and e[1] // n == 0)] + [[0, 4]]
    same = spec_build(TSplineSurface, {**spec, "edges": long})
    assert np.array_equal(same.derivatives(u, v, 1), s.derivatives(u, v, 1))


def _expect(spec: dict[str, Any], code: str, where: tuple[Any, ...], match: str | None = None) -> None:
    with pytest.raises(InvalidInput, match=match) as exc:
        spec_build(TSplineSurface, spec)
    assert exc.value.code == code, exc.value
    assert exc.value.field == where, exc.value


def test_bad_meshes() -> None:
    base = _grid_spec()
    n = 5

    def vid(i: int, j: int) -> int:
        return i * n + j

    edges = base["edges"]
    verts = base["vertices"]
    # an L-shaped face: remove the east and north edges of the interior vertex (2, 2) -> Rule 1
    no_l = [e for e in edges if sorted(e) not in (sorted([vid(2, 2), vid(3, 2)]), sorted([vid(2, 2), vid(2, 3)]))]
    _expect({**base, "edges": no_l}, "rule1_violated", ("vertices", vid(2, 2)), match="Rule 1")
    # the top-right cell removed: the outline is not a rectangle
    keep = [i for i in range(n * n) if i != vid(4, 4)]
    remap = {old: new for new, old in enumerate(keep)}
    cut = {
        **base,
        "vertices": [verts[i] for i in keep],
        "edges": [[remap[a], remap[b]] for a, b in edges if a in remap and b in remap],
    }
    _expect(cut, "non_rectangular_boundary", ("edges",))
    # a dangling edge into a face
    dang = {
        **base,
        "vertices": [*verts, {"s": 1.5, "t": 1.0, "point": [0, 0, 0]}, {"s": 1.5, "t": 1.5, "point": [0, 0, 0]}],
        "edges": [*edges, [25, 26]],
    }
    _expect(dang, "dangling_edge", ("edges", len(edges)))
    # a segment crossing horizontal edges where there is no vertex
    cross = {
        **base,
        "vertices": [*verts, {"s": 0.5, "t": 0.0, "point": [0, 0, 0]}, {"s": 0.5, "t": 4.0, "point": [0, 0, 0]}],
        "edges": [*edges, [25, 26]],
    }
    _expect(cross, "edges_cross", ("edges", len(edges)))
    # an isolated vertex, a floating square
    iso = {**base, "vertices": [*verts, {"s": 0.5, "t": 0.5, "point": [0, 0, 0]}]}
    _expect(iso, "isolated_vertex", ("vertices", 25))
    sq = [(0.25, 0.25), (0.75, 0.25), (0.75, 0.75), (0.25, 0.75)]
    floating = {
        **base,
        "vertices": [*verts, *({"s": a, "t": b, "point": [a, b, 0]} for a, b in sq)],
        "edges": [*edges, [25, 26], [26, 27], [27, 28], [28, 25]],
    }
    _expect(floating, "disconnected_mesh", ("edges",))
    # edges
    _expect({**base, "edges": [*edges, [vid(0, 0), vid(1, 1)]]}, "edge_not_axis_aligned", ("edges", len(edges)))
    _expect({**base, "edges": [*edges, [3, 3]]}, "degenerate_edge", ("edges", len(edges)))
    _expect({**base, "edges": [*edges, [0, 99]]}, "bad_index", ("edges", len(edges), 1))
    _expect({**base, "edges": [*edges, [1, 0]]}, "duplicate_edge", ("edges", len(edges)))
    _expect({**base, "edges": [*edges, [0, 2]]}, "duplicate_edge", ("edges", len(edges)))  # overlaps two edges
    _expect({**base, "edges": [*edges, [0]]}, "schema_too_short", ("edges", len(edges)))
    _expect({**base, "edges": [*edges, [0, 1.5]]}, "schema_int_type", ("edges", len(edges), 1))
    _expect({**base, "edges": None}, "schema_list_type", ("edges",))


def test_bad_vertices_and_fields() -> None:
    base = _grid_spec()
    verts = base["vertices"]

    def with_vertex(i: int, **change: Any) -> dict[str, Any]:
        vs = [dict(v) for v in verts]
        vs[i].update(change)
        return {**base, "vertices": vs}

    _expect({**base, "vertices": [*verts, dict(verts[3])]}, "duplicate_vertex", ("vertices", 25))
    _expect(with_vertex(7, weight=0.0), "weight_not_positive", ("vertices", 7, "weight"))
    _expect(with_vertex(7, weight=-2.0), "weight_not_positive", ("vertices", 7, "weight"))
    _expect(with_vertex(7, s=float("nan")), "not_finite", ("vertices", 7, "s"))
    _expect(with_vertex(7, t="x"), "schema_float_type", ("vertices", 7, "t"))
    _expect(with_vertex(7, point=[1, 2]), "bad_shape", ("vertices", 7, "point"))
    _expect(with_vertex(7, point=[1, 2, float("inf")]), "not_finite", ("vertices", 7, "point", 2))
    vs = [dict(v) for v in verts]
    del vs[4]["point"]
    _expect({**base, "vertices": vs}, "schema_missing", ("vertices", 4, "point"))
    _expect({**base, "vertices": "abc"}, "schema_list_type", ("vertices",))
    _expect({**base, "vertices": [*verts[:-1], 7]}, "schema_model_attributes_type", ("vertices", 24))
    _expect({**base, "conversion": "iges"}, "schema_literal_error", ("conversion",))
    _expect({**base, "vertices": verts[:3], "edges": [[0, 1], [1, 2]]}, "schema_too_short", ("vertices",))
    small = _grid_spec(3)
    _expect(small, "too_few_lines", ("vertices",))
    # a coordinate within 1e-9 x the range of another (here: s = 1 + 1e-12 on a shifted vertex)
    _expect(with_vertex(5, s=1.0 + 1e-12), "knots_too_close", ("vertices", 5, "s"))


def test_a_vertex_of_degree_two_on_a_line_is_an_anchor() -> None:
    """A vertex in the middle of an edge (no perpendicular edge) is a legal anchor; its own coordinate is
    the centre of its knot vector, and it adds no knot to its neighbours (the ray rule counts
    perpendicular edges only, E17). The surface stays exact in both conversions."""
    base = _grid_spec(6)
    verts = [*base["vertices"], {"s": 2.5, "t": 2.0, "point": [2.5, 2.0, 1.0], "weight": 2.0}]
    edges = [e for e in base["edges"] if sorted(e) != sorted([2 * 6 + 2, 3 * 6 + 2])]
    edges += [[2 * 6 + 2, 36], [36, 3 * 6 + 2]]
    s = spec_build(TSplineSurface, {**base, "vertices": verts, "edges": edges})
    sk, tk = s.knot_vectors()
    assert sk[36].tolist() == [1, 2, 2.5, 3, 4] and tk[36].tolist() == [0, 1, 2, 3, 4]
    assert sk[2 * 6 + 2].tolist() == [0, 1, 2, 3, 4]
    n = s.to_nurbs()
    u, v = s.samples(21)
    assert np.abs(n.derivatives(u, v, 1) - s.derivatives(u, v, 1)).max() <= 1e-13
