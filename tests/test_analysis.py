"""The analysis report: twists and the normal surface against the evaluators (TV-1.4), the convexity
theorem against sampled Hessians / curvatures, and the convex hull property against exact hulls."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge import build
from surfbridge.converters.constructions.interpolation import EXAMPLES, InterpolationSurface, SkinningSurface
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.examples import EXAMPLES as BASE_EXAMPLES
from surfbridge.converters.ops.analysis import (
    analyze,
    convexity_condition,
    evaluate_normal_net,
    hull_check,
    hull_facets,
    normal_surface_net,
)

from .conftest import random_nurbs, spec_build

KEYS = {
    "kind",
    "source",
    "rational",
    "domain",
    "patches",
    "corner_twists",
    "normal_surface",
    "convexity",
    "convex_hull",
}


def _tv_1_4() -> np.ndarray:
    return np.array([[[i, j, 0.1 * i * j + 0.2 * (i % 2) - 0.1 * j * j] for j in range(3)] for i in range(4)], float)


def _function_net(b: np.ndarray) -> np.ndarray:
    m, n = b.shape[0] - 1, b.shape[1] - 1
    i, j = np.meshgrid(np.arange(m + 1) / m, np.arange(n + 1) / n, indexing="ij")
    return np.stack([i, j, b], -1)


def _json(rep: dict[str, Any]) -> dict[str, Any]:
    return json.loads(json.dumps(rep, allow_nan=False))  # type: ignore[no-any-return]


# ----------------------------------------------------------------- TV-1.4
def test_tv_1_4_twist_and_normal_surface() -> None:
    s = BezierSurface(_tv_1_4())
    rep = _json(analyze(s))
    assert set(rep) == KEYS and rep["kind"] == "bezier" and "native" in rep["source"]
    c00 = rep["corner_twists"]["corners"][0]
    assert c00["corner"] == "u0v0"
    np.testing.assert_allclose(c00["native"], [0, 0, 0.6], atol=1e-12)
    np.testing.assert_allclose(c00["net"], [0, 0, 0.6], atol=1e-12)
    assert rep["corner_twists"]["max_deviation"] <= 1e-13
    # the (7.2.5) net: a 6 x 4 net of degree (5, 3)
    ns = rep["normal_surface"]
    assert ns["applicable"] and ns["degree"] == [5, 3] and np.shape(ns["nets"][0]["net"]) == (6, 4, 3)
    assert ns["max_deviation"] <= 1e-13
    net = np.array(ns["nets"][0]["net"])
    from_net = evaluate_normal_net(net, 3, 2, np.array([0.37]), np.array([0.61]))[0]
    np.testing.assert_allclose(from_net, [-0.81312, 0.666, 6.0], atol=1e-12)
    d = s.derivatives(np.array([0.37]), np.array([0.61]), 1)[0]
    np.testing.assert_allclose(np.cross(d[1, 0], d[0, 1]), [-0.81312, 0.666, 6.0], atol=1e-12)


@settings(max_examples=25, deadline=None)
@given(m=st.integers(1, 6), n=st.integers(1, 6), seed=st.integers(0, 2**31 - 1))
def test_normal_surface_net_matches_the_cross_product(m: int, n: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    poles = rng.normal(size=(m + 1, n + 1, 3))
    s = BezierSurface(poles)
    u, v = rng.uniform(size=(2, 30))
    d = s.derivatives(u, v, 1)
    direct = np.cross(d[:, 1, 0], d[:, 0, 1])
    net = normal_surface_net(poles)
    assert net.shape == (2 * m, 2 * n, 3)
    assert np.abs(evaluate_normal_net(net, m, n, u, v) - direct).max() <= 1e-12 * max(1.0, np.abs(direct).max())


def test_twists_and_normal_nets_of_converted_patches(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 3, 2, rational=False, spans=3)
    rep = _json(analyze(s))
    assert "converted B-spline patches" in rep["source"]
    tw = rep["corner_twists"]
    assert all(c["net"] is not None for c in tw["corners"])
    ref = max(np.linalg.norm(c["native"]) for c in tw["corners"])
    assert tw["max_deviation"] <= 1e-12 * max(ref, 1.0)
    ns = rep["normal_surface"]
    spans = (len(s.knot_lines()[0]) - 1) * (len(s.knot_lines()[1]) - 1)
    assert ns["spans"] == spans and len(ns["nets"]) == spans and ns["degree"] == [5, 3]
    assert ns["relative_deviation"] <= 1e-12 and "native evaluator" in ns["source"]


def test_rational_and_constructed_kinds() -> None:
    octant = _json(analyze(build(BASE_EXAMPLES["sphere_octant_bezier"][1]())))
    assert octant["rational"] and not octant["normal_surface"]["applicable"]
    assert octant["corner_twists"]["corners"][0]["net"] is None
    assert octant["convexity"]["sampled"]["convex"] is True  # the sphere is convex
    assert octant["convex_hull"]["holds"]
    for name in EXAMPLES:
        spec = EXAMPLES[name][1]()
        s = spec_build(InterpolationSurface if spec["kind"] == "interpolation" else SkinningSurface, spec)
        rep = _json(analyze(s, grid=9))
        assert set(rep) == KEYS and rep["kind"] == spec["kind"]
        assert rep["convex_hull"]["holds"], name
        if not rep["rational"]:
            assert rep["corner_twists"]["max_deviation"] <= 1e-12 * s.size() * 100
            assert rep["normal_surface"]["relative_deviation"] <= 1e-12


# ----------------------------------------------------------------- convexity
def test_convex_function_net_passes() -> None:
    m, n = 4, 3
    a = np.array([0.0, -0.4, -0.5, -0.3, 0.4])  # Δ² = 0.3, 0.3, 0.9 > 0
    c = np.array([0.2, 0.0, 0.1, 0.5])  # Δ² = 0.3, 0.3 > 0
    s = BezierSurface(_function_net(a[:, None] + c[None, :]))
    conv = _json(analyze(s))["convexity"]
    assert conv["nets"][0]["net_type"] == "function"
    assert conv["passed"] is True and conv["failures"] == []
    assert conv["sampled"]["convex"] is True and conv["sampled"]["min_eigenvalue"] >= -1e-12
    assert conv["consistent"] is True
    assert len(conv["nets"][0]["inequalities"]) == 3 and m == 4 and n == 3


def test_non_convex_function_net_fails_with_named_entries() -> None:
    i, j = np.meshgrid(np.arange(5) / 4, np.arange(5) / 4, indexing="ij")
    b = i**2 + j**2
    b[2, 2] += 1.5  # a bump: four faces stop being parallelograms, the centre's Δ² becomes negative
    s = BezierSurface(_function_net(b))
    conv = _json(analyze(s))["convexity"]
    assert conv["passed"] is False
    got = {(f["rule"], tuple(f["index"])) for f in conv["failures"]}
    expected = {("parallelogram", (a, c)) for a in (1, 2) for c in (1, 2)} | {
        ("convex_u", (2, 2)),
        ("convex_v", (2, 2)),
    }
    assert got == expected
    for f in conv["failures"]:
        if f["rule"] == "parallelogram":
            assert abs(abs(f["value"]) - 1.5) <= 1e-12
        else:  # second divided difference Δ²b / (2 h²) at h = 1/4: (2/16 - 3) * 8
            assert f["value"] == pytest.approx((2 / 16 - 3.0) * 8, abs=1e-9)
    # z_xx at the centre: 2 + 1.5 (B_2^4)''(½) B_2^4(½) = 2 - 1.5 * 6 * 0.375 < 0
    assert conv["sampled"]["convex"] is False
    small = b.copy()
    small[2, 2] -= 1.2  # a bump of 0.3: the net still fails the theorem, the surface is still convex
    conv = analyze(BezierSurface(_function_net(small)))["convexity"]
    assert conv["passed"] is False and conv["sampled"]["convex"] is True and conv["consistent"] is True


def test_theorem_is_only_sufficient() -> None:
    """z = x² + xy + y² is convex, but its net's faces are not parallelograms."""
    b = np.array([[0, 0, 1], [0, 0.25, 1.5], [1, 1.5, 3]], float)  # Bernstein coefficients of x² + xy + y²
    s = BezierSurface(_function_net(b))
    x, y = np.random.default_rng(1).uniform(size=(2, 20))
    np.testing.assert_allclose(s.derivatives(x, y, 0)[:, 0, 0, 2], x * x + x * y + y * y, atol=1e-14)
    conv = analyze(s)["convexity"]
    assert conv["passed"] is False and {f["rule"] for f in conv["failures"]} == {"parallelogram"}
    assert conv["sampled"]["convex"] is True
    hess = np.array([[2, 1], [1, 2]])
    assert conv["sampled"]["min_eigenvalue"] == pytest.approx(np.linalg.eigvalsh(hess)[0], rel=1e-9)
    assert conv["sampled"]["max_eigenvalue"] == pytest.approx(np.linalg.eigvalsh(hess)[1], rel=1e-9)


def test_parametric_nets_affine_invariance_and_saddle() -> None:
    i, j = np.meshgrid(np.arange(4), np.arange(3), indexing="ij")
    net = np.stack([i, j, (i - 1.5) ** 2 + (j - 1) ** 2], -1).astype(float)  # a translational convex net
    rot = np.array([[0.6, -0.8, 0.0], [0.48, 0.36, -0.8], [0.64, 0.48, 0.6]])  # orthogonal
    turned = net @ rot.T + [1.0, -2.0, 0.5]
    assert convexity_condition(net)["net_type"] == "function" and convexity_condition(net)["passed"]
    c = convexity_condition(turned)
    assert c["net_type"] == "parametric" and c["passed"] and c["failures"] == []
    conv = analyze(BezierSurface(turned))["convexity"]
    assert conv["passed"] and conv["sampled"]["convex"] and "principal curvatures" in conv["sampled"]["method"]
    # bend one interior pole: the faces around it are no longer planar parallelograms
    bent = turned.copy()
    bent[1, 1] += 0.5 * rot[:, 2]
    c = convexity_condition(bent)
    assert not c["passed"]
    assert {tuple(f["index"]) for f in c["failures"] if f["rule"] == "parallelogram"} == {
        (0, 0),
        (0, 1),
        (1, 0),
        (1, 1),
    }
    saddle = analyze(build(BASE_EXAMPLES["bilinear_saddle"][1]()))["convexity"]
    assert saddle["passed"] is False and saddle["sampled"]["convex"] is False
    assert {f["rule"] for f in saddle["failures"]} == {"parallelogram", "supporting_face"}


# ----------------------------------------------------------------- convex hull
def test_exact_hull_of_a_cube() -> None:
    cube = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    inner = np.random.default_rng(2).uniform(0.1, 0.9, size=(10, 3))
    normals, offsets = hull_facets(np.concatenate([cube, inner]), 1e-12)  # type: ignore[misc]
    assert normals.shape == (6, 3)
    assert {tuple(np.round(nv).astype(int)) for nv in normals} == {
        (1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)
    }  # fmt: skip
    rep = hull_check(cube, inner, directions=50)
    assert rep["holds"] and rep["facets"] == 6
    assert rep["min_signed_distance"] == pytest.approx(min(inner.min(), 1 - inner.max()), abs=1e-15)
    outside = hull_check(cube, np.concatenate([inner, [[0.5, 0.5, 1.001]]]), directions=0)
    assert not outside["holds"] and outside["min_signed_distance"] == pytest.approx(-0.001, abs=1e-12)
    assert outside["min_support_margin"] == pytest.approx(-0.001, abs=1e-12)


@settings(max_examples=25, deadline=None)
@given(m=st.integers(1, 4), n=st.integers(1, 4), rational=st.booleans(), seed=st.integers(0, 2**31 - 1))
def test_hull_property_on_random_nets(m: int, n: int, rational: bool, seed: int) -> None:
    rng = np.random.default_rng(seed)
    poles = rng.normal(size=(m + 1, n + 1, 3))
    weights = rng.uniform(0.2, 5.0, (m + 1, n + 1)) if rational else None
    s = BezierSurface(poles, weights)
    hull = _json(analyze(s, grid=9, directions=64, seed=seed % 1000))["convex_hull"]
    assert hull["holds"]
    tol = 1e-12 * s.size()
    assert hull["min_support_margin"] >= -tol
    if hull["min_signed_distance"] is not None:
        assert hull["min_signed_distance"] >= -tol


def test_hull_property_of_bspline_patches(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 2, 3, rational=True, spans=2)
    hull = analyze(s, grid=9)["convex_hull"]
    assert hull["holds"] and "converted" in hull["source"]


def test_bad_analysis_arguments() -> None:
    s = BezierSurface(_tv_1_4())
    with pytest.raises(InvalidInput) as err:
        analyze(s, grid=1)
    assert err.value.code == "samples_out_of_range" and err.value.field == ("grid",)
    with pytest.raises(InvalidInput) as err:
        analyze(s, directions=-1)
    assert err.value.code == "bad_value" and err.value.field == ("directions",)
