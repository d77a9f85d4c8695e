"""Positivity and convexity of functional triangular patches (Ch.7 §7.3.2, math-spec §10.6): TV-10.5, the
-u²+2v²+2w² example, Figure 7.3.7, and the predicates against brute-force minimisation on thousands of random nets."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.triangular import (
    EXAMPLES,
    TriangularBezierSurface,
    de_casteljau,
    triangle_indices,
)
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.ops.triangular_analysis import (
    analyze_triangular,
    bernstein2_nonnegative,
    brute_force_minimum,
    functional_coefficients,
    nabla_nets,
    pointwise_convexity,
    quadratic_minimum,
    quadratic_positivity,
    sampled_hessian,
    three_direction_convexity,
    weak_convexity,
)

from .conftest import spec_build

UNIT = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
IDX2 = [tuple(x) for x in triangle_indices(2).tolist()]


def coeffs_of_k(k: np.ndarray) -> list[float]:
    """Canonical coefficients of (u, v, w) K (u, v, w)ᵀ: T200 = A, T020 = B, T002 = C, T011 = a, T101 = b, T110 = c."""
    t = {
        (2, 0, 0): k[0, 0],
        (0, 2, 0): k[1, 1],
        (0, 0, 2): k[2, 2],
        (1, 1, 0): k[0, 1],
        (1, 0, 1): k[0, 2],
        (0, 1, 1): k[1, 2],
    }
    return [float(t[i]) for i in IDX2]


def values(coeffs: list[float], n: int, bary: np.ndarray) -> np.ndarray:
    return de_casteljau(np.asarray(coeffs, dtype=float)[:, None], n, bary)[:, 0, 0, 0]  # type: ignore[no-any-return]


def grid(m: int) -> np.ndarray:
    ij = np.array([(i, j) for i in range(m + 1) for j in range(m + 1 - i)], dtype=float) / m
    return np.c_[ij, 1 - ij.sum(axis=1)]


# ----------------------------------------------------------------- TV-10.5 and Theorem 7.3.3
@pytest.mark.parametrize(
    ("k", "nonneg", "minimum"),
    [
        ([[1, -0.9, -0.9], [-0.9, 1, 0.5], [-0.9, 0.5, 1]], False, -0.0169),
        ([[1, -0.9, -0.9], [-0.9, 1, 0.9], [-0.9, 0.9, 1]], True, 0.03733),
        ([[1, -1, -1], [-1, 1, 1], [-1, 1, 1]], True, 0.0),
    ],
)
def test_tv_10_5_positivity(k: list, nonneg: bool, minimum: float) -> None:
    f = coeffs_of_k(np.array(k, dtype=float))
    q = quadratic_positivity(f)
    assert q["nonnegative"] is nonneg
    assert np.allclose(q["K"], k)
    exact = quadratic_minimum(f)
    assert exact["minimum"] == pytest.approx(minimum, abs=5e-5)
    at = np.array(exact["at"])
    assert values(f, 2, at[None])[0] == pytest.approx(exact["minimum"], abs=1e-15)
    brute = brute_force_minimum(f, 2)
    assert abs(brute["minimum"] - exact["minimum"]) <= 1e-10
    if not nonneg:  # the edges are fine; neither (7.3.18) nor (7.3.19) holds
        assert [c["name"] for c in q["failed"]] == ["(7.3.18) or (7.3.19): neither holds"]
        assert q["det_K"] < 0
    if minimum == 0.0:  # the boundary case: det K = 0 and (7.3.18) = 0
        assert q["det_K"] == pytest.approx(0.0, abs=1e-15)
    s = TriangularBezierSurface.functional(2, f, UNIT)
    rep = analyze_triangular(s)
    assert rep["positivity"]["nonnegative"] is nonneg and rep["positivity"]["brute_force_agrees"]
    json.dumps(rep)


def test_theorem_7_3_3_names_the_failing_edge() -> None:
    k = np.array([[1.0, 0.3, -2.0], [0.3, 1.0, 0.2], [-2.0, 0.2, 1.0]])  # b + sqrt(CA) = -1 < 0: edge v = 0
    q = quadratic_positivity(coeffs_of_k(k))
    assert not q["nonnegative"]
    assert [c["name"] for c in q["failed"]] == ["(7.3.17) b + sqrt(CA) >= 0 (edge v = 0, T3T1)"]
    assert q["failed"][0]["value"] == pytest.approx(-1.0)
    neg = quadratic_positivity(coeffs_of_k(np.diag([1.0, -0.5, 1.0])))
    assert "(7.3.17) B = T020 >= 0 (vertex T2)" in [c["name"] for c in neg["failed"]]


def test_theorem_7_3_2_against_sampling(rng: np.random.Generator) -> None:
    x = np.linspace(0, 1, 4001)
    disagree = 0
    for _ in range(2000):
        f0, f1, f2 = rng.uniform(-0.3, 1, 3) * [1, 2, 1]
        sampled = float(np.min(f0 * (1 - x) ** 2 + 2 * f1 * x * (1 - x) + f2 * x * x))
        got = bernstein2_nonnegative(f0, f1, f2)["nonnegative"]
        disagree += got != (sampled >= 0) and abs(sampled) > 1e-6  # grid spacing 2.5e-4: min error ~1e-7
    assert disagree == 0


def _random_k(rng: np.random.Generator) -> np.ndarray:
    a = rng.uniform(-1, 1, (3, 3))
    k = (a + a.T) / 2
    k[np.diag_indices(3)] = rng.uniform(-0.1, 1.0, 3)
    return k  # type: ignore[no-any-return]


def test_theorem_7_3_3_against_brute_force_on_thousands_of_nets(rng: np.random.Generator) -> None:
    """Predicate vs the exact minimum over the faces (5000 nets) and vs grid sampling with zooming (1000 nets)."""
    counts = {"nonneg": 0, "neg": 0, "boundary": 0}
    for trial in range(5000):
        k = _random_k(rng)
        if trial % 10 == 0:  # boundary cases: shift to make the minimum exactly 0 (up to round-off)
            k = k - quadratic_minimum(coeffs_of_k(k))["minimum"]
        f = coeffs_of_k(k)
        pred = quadratic_positivity(f)["nonnegative"]
        mn = quadratic_minimum(f)["minimum"]
        if abs(mn) <= 1e-12:
            counts["boundary"] += 1
            continue
        assert pred == (mn > 0), (k.tolist(), mn)
        counts["nonneg" if pred else "neg"] += 1
        if trial < 1000:
            brute = brute_force_minimum(f, 2)["minimum"]
            assert brute >= mn - 1e-15 and brute - mn <= 1e-9, (k.tolist(), brute, mn)
            assert pred == (brute > 0) or abs(brute) <= 1e-9
    assert min(counts.values()) >= 300, counts  # both outcomes and the boundary are well represented


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-1, 1), min_size=6, max_size=6))
def test_theorem_7_3_3_property(entries: list[float]) -> None:
    k = np.array(
        [
            [entries[0], entries[3], entries[4]],
            [entries[3], entries[1], entries[5]],
            [entries[4], entries[5], entries[2]],
        ]
    )
    f = coeffs_of_k(np.abs(k) * np.eye(3) + k * (1 - np.eye(3)))
    mn = quadratic_minimum(f)["minimum"]
    pred = quadratic_positivity(f)["nonnegative"]
    assert pred == (mn >= 0) or abs(mn) <= 1e-12


# ----------------------------------------------------------------- convexity
def test_identity_7_3_30(rng: np.random.Generator) -> None:
    for _ in range(100):
        k = _random_k(rng)
        xi, eta = rng.normal(size=2)
        d = np.array([xi, eta, -xi - eta])
        (bigA, c, b), (_, bigB, a), (_, _, bigC) = k
        rhs = (bigA + a - b - c) * d[0] ** 2 + (bigB + b - c - a) * d[1] ** 2 + (bigC + c - a - b) * d[2] ** 2
        assert d @ k @ d == pytest.approx(rhs, abs=1e-12)


def test_minus_u2_plus_2v2_plus_2w2() -> None:
    """§10.6: fails (7.3.32) (∇1 = -1) but satisfies (7.3.31) (D = (-2, 4, 4)) and is convex."""
    t = {(2, 0, 0): -1.0, (0, 2, 0): 2.0, (0, 0, 2): 2.0, (1, 1, 0): 0.0, (1, 0, 1): 0.0, (0, 1, 1): 0.0}
    f = [t[i] for i in IDX2]
    assert nabla_nets(f, 2)[:, 0].tolist() == [-1.0, 2.0, 2.0]
    three = three_direction_convexity(f, 2)
    assert not three["holds"]
    assert three["(7.3.32) ∇1 (u-direction)"]["failures"] == [{"index": [0, 0, 0], "value": -1.0}]
    assert three["(7.3.33) ∇2 (v-direction)"]["failure_count"] == 0
    point = pointwise_convexity(f, 2, grid(6))
    assert point["holds"] and np.allclose(point["D"], [-2.0, 4.0, 4.0])
    assert weak_convexity(f, 2)["holds"]
    s = TriangularBezierSurface.functional(2, f, UNIT)
    rep = analyze_triangular(s)["convexity"]
    assert rep["convex"] is True and rep["brute_force_hessian"]["convex"] and rep["brute_force_agrees"]
    assert not rep["three_direction"]["holds"]
    # it is -u² + 2v² + 2w² indeed
    b = grid(5)
    assert np.allclose(values(f, 2, b), -(b[:, 0] ** 2) + 2 * b[:, 1] ** 2 + 2 * b[:, 2] ** 2, atol=1e-15)


def test_figure_7_3_7_convex_data_with_a_non_convex_bernstein_polynomial(rng: np.random.Generator) -> None:
    s = spec_build(TriangularBezierSurface, EXAMPLES["triangular_convexity_counterexample"][1]())

    def data(b: np.ndarray) -> np.ndarray:  # f = max(0, v - w): zero on T1 M T3, the plane T1 M A on T1 M T2
        return np.maximum(0.0, b[..., 1] - b[..., 2])

    # the data f is convex: f(midpoint) <= mean of the ends for random pairs of points
    p, q = rng.dirichlet(np.ones(3), 2000), rng.dirichlet(np.ones(3), 2000)
    assert np.all(data((p + q) / 2) <= (data(p) + data(q)) / 2 + 1e-15)
    # its Bernstein polynomial is T²(f) = v² + uv (the native evaluator, over T1 = (0,0), T2 = (1,0), T3 = (0,1))
    b = grid(8)
    xy = b @ UNIT
    z = s.derivatives(xy[:, 0], xy[:, 1], 0)[:, 0, 0, 2]
    assert np.abs(z - (b[:, 1] ** 2 + b[:, 0] * b[:, 1])).max() <= 1e-15
    # ... which is not convex: take T1 and M (the text's check)
    t1, m = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.5, 0.5])
    zt1, zm, zmid = values(s.poles[:, 2].tolist(), 2, np.array([t1, m, (t1 + m) / 2]))
    assert (zt1, zm, zmid) == (0.0, 0.25, 0.1875) and zmid > (zt1 + zm) / 2
    rep = analyze_triangular(s)
    assert rep["functional"] and np.allclose(rep["triangle"], UNIT)
    conv = rep["convexity"]
    assert conv["convex"] is False and conv["brute_force_agrees"]
    assert conv["three_direction"]["(7.3.32) ∇1 (u-direction)"]["failures"] == [{"index": [0, 0, 0], "value": -0.5}]
    assert conv["weak"]["∇1∇2 + ∇2∇3 + ∇3∇1 >= 0"]["failures"] == [{"index": [0, 0, 0], "value": -0.25}]
    assert conv["weak"]["(∇1 + ∇3) T >= 0"]["failure_count"] == 0
    assert conv["pointwise"]["D1 D2 + D2 D3 + D3 D1 >= 0"]["failure_count"] == conv["pointwise"]["samples"]
    assert conv["brute_force_hessian"]["min_eigenvalue"] < -0.4
    assert rep["positivity"]["nonnegative"] is True


def _convexish_net(rng: np.random.Generator, n: int) -> list[float]:
    """Values at the domain points of a random quadratic, nearly convex, plus noise: half of them a rotated
    Hessian in (u, v), half a barycentric form (u, v, w) K (u, v, w)ᵀ with a dominant diagonal (whose nets are
    often three-direction convex: ∇1 ∝ A + a - b - c, (7.3.30))."""
    idx = triangle_indices(n) / n
    xy = idx[:, :2]
    if rng.random() < 0.5:
        lam = rng.uniform(-0.2, 1.0, 2)
        rot = np.linalg.qr(rng.normal(size=(2, 2)))[0]
        h = rot @ np.diag(lam) @ rot.T
        f = 0.5 * np.einsum("ki,ij,kj->k", xy, h, xy) + xy @ rng.normal(size=2)
    else:
        k = rng.uniform(-0.3, 0.3, (3, 3))
        k = (k + k.T) / 2
        k[np.diag_indices(3)] = rng.uniform(-0.1, 1.0, 3)
        f = np.einsum("ki,ij,kj->k", idx, k, idx)
    if n > 2:
        f += rng.normal(scale=0.1 / (n * (n - 1)), size=f.size)
    return f.tolist()  # type: ignore[no-any-return]


@pytest.mark.parametrize("n", [2, 3])
def test_weak_convexity_is_exact_for_degrees_2_and_3(n: int, rng: np.random.Generator) -> None:
    """Thm 7.3.7: (7.3.36) ⇔ convex for n = 2, 3 — against the sampled Hessian (affine in (u, v) for n <= 3, so
    a grid with the vertices decides); three-direction convexity implies convexity."""
    tally = {"convex": 0, "not": 0, "boundary": 0}
    for _ in range(1500):
        f = _convexish_net(rng, n)
        s = TriangularBezierSurface.functional(n, f, UNIT)
        weak = weak_convexity(f, n)["holds"]
        brute = sampled_hessian(s, grid(4))
        if abs(brute["min_eigenvalue"]) <= 1e-12:
            tally["boundary"] += 1
            continue
        assert weak == brute["convex"], (f, brute)
        if three_direction_convexity(f, n)["holds"]:
            assert brute["convex"]
        tally["convex" if weak else "not"] += 1
    assert tally["convex"] >= 200 and tally["not"] >= 200, tally


@pytest.mark.parametrize("n", [4, 5])
def test_sufficient_conditions_and_pointwise_d_for_higher_degrees(n: int, rng: np.random.Generator) -> None:
    b = grid(12)
    tally = {"three": 0, "weak": 0, "not_convex": 0}
    for _ in range(300):
        f = _convexish_net(rng, n)
        s = TriangularBezierSurface.functional(n, f, UNIT, domain=False)  # barycentric parameters
        brute = sampled_hessian(s, b)
        point = pointwise_convexity(f, n, b)
        # Theorem 7.3.5 at the samples is the Hessian test: T_uu = D1 + D3, T_uv = D3, T_vv = D2 + D3
        d2 = s.derivatives(b[:, 0], b[:, 1], 2)[..., 2]
        dd = point["D"]
        assert np.abs(d2[:, 2, 0] - (dd[:, 0] + dd[:, 2])).max() <= 1e-11
        assert np.abs(d2[:, 1, 1] - dd[:, 2]).max() <= 1e-11
        assert np.abs(d2[:, 0, 2] - (dd[:, 1] + dd[:, 2])).max() <= 1e-11
        if abs(brute["min_eigenvalue"]) > 1e-10:
            assert point["holds"] == brute["convex"]
        if three_direction_convexity(f, n)["holds"]:
            tally["three"] += 1
            assert brute["convex"] or abs(brute["min_eigenvalue"]) <= 1e-12
        if weak_convexity(f, n)["holds"]:
            tally["weak"] += 1
            assert brute["convex"] or abs(brute["min_eigenvalue"]) <= 1e-12
        tally["not_convex"] += not brute["convex"]
        rep = analyze_triangular(s, samples=12)["convexity"]
        assert rep["brute_force_agrees"]
    assert tally["weak"] >= tally["three"] >= 20 and tally["not_convex"] >= 50, tally


# ----------------------------------------------------------------- reports
def test_positivity_decisions_for_other_degrees() -> None:
    lin = TriangularBezierSurface.functional(1, [1.0, -0.5, 2.0], UNIT)
    rep = analyze_triangular(lin)["positivity"]
    assert rep["nonnegative"] is False and rep["failed"] == [{"index": [0, 1, 0], "value": -0.5}]
    n = 4
    idx = triangle_indices(n)
    pos = TriangularBezierSurface.functional(n, np.ones(len(idx)), UNIT)
    assert analyze_triangular(pos)["positivity"]["nonnegative"] is True
    f = np.ones(len(idx))
    f[idx.tolist().index([2, 1, 1])] = -40.0  # an interior coefficient that drags the surface below 0
    neg = analyze_triangular(TriangularBezierSurface.functional(n, f, UNIT))["positivity"]
    assert neg["nonnegative"] is False and neg["brute_force"]["minimum"] < 0
    f[idx.tolist().index([2, 1, 1])] = -0.1  # negative coefficient, positive polynomial: no exact test
    und = analyze_triangular(TriangularBezierSurface.functional(n, f, UNIT))["positivity"]
    assert und["nonnegative"] is None and und["brute_force"]["minimum"] > 0
    assert und["failed"] == [{"index": [2, 1, 1], "value": -0.1}]


def test_functional_detection_and_errors(rng: np.random.Generator) -> None:
    tri = np.array([[1.0, 2.0], [3.0, 2.5], [1.5, 4.0]])
    f = rng.normal(size=10)
    s = TriangularBezierSurface.functional(3, f, tri)
    coeffs, got_tri, reason = functional_coefficients(s)
    assert coeffs is not None and got_tri is not None and reason == ""
    assert np.array_equal(coeffs, f) and np.allclose(got_tri, tri)
    bumped = s.poles.copy()
    bumped[4, 0] += 1e-6
    rep = analyze_triangular(TriangularBezierSurface(3, bumped))
    assert rep == {"functional": False, "reason": rep["reason"]} and "linear-precision" in rep["reason"]
    octant = spec_build(TriangularBezierSurface, EXAMPLES["triangular_octant_quartic"][1]())
    assert "rational" in analyze_triangular(octant)["reason"]
    same_w = TriangularBezierSurface(3, s.poles, np.full(10, 2.0))
    assert analyze_triangular(same_w)["functional"]
    cubic = spec_build(TriangularBezierSurface, EXAMPLES["triangular_cubic"][1]())
    rep = analyze_triangular(cubic)  # its (x, y) = ((j + 2k)/3, k/3) are linear: functional over (0,0), (1,0), (2,1)
    assert rep["functional"] and np.allclose(rep["triangle"], [[0, 0], [1, 0], [2, 1]])
    collinear = TriangularBezierSurface(1, [[0, 0, 0], [1, 1, 0], [2, 2, 1]])
    assert "collinear" in analyze_triangular(collinear)["reason"]
    with pytest.raises(InvalidInput) as e:
        analyze_triangular(s, samples=1)
    assert e.value.code == "bad_value"
    with pytest.raises(InvalidInput) as e:
        functional_coefficients("not a surface")  # type: ignore[arg-type]
    assert e.value.code == "bad_type"
    with pytest.raises(InvalidInput) as e:
        quadratic_positivity([1.0, 2.0])
    assert e.value.code == "bad_shape"
    json.dumps(analyze_triangular(s))
