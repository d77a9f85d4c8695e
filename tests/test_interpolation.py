"""Interpolation of point grids and skinning of sections: test vectors, the defining property (the
surface passes through its data) checked natively and through OCCT, OCCT's own interpolation of the same
data, the full cross-check, and bad inputs."""

from __future__ import annotations

from math import sqrt
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.interpolation import (
    EXAMPLES,
    InterpolationSurface,
    SkinningSurface,
    averaged_knots,
    averaged_parameters,
    bezier_interpolation_matrix,
    bezier_interpolation_two_pass,
)
from surfbridge.converters.core.basis import bernstein, collocation_matrix
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck
from surfbridge.schema import build_curve

from .conftest import spec_build


def _build(name: str) -> InterpolationSurface | SkinningSurface:
    spec = EXAMPLES[name][1]()
    cls = InterpolationSurface if spec["kind"] == "interpolation" else SkinningSurface
    return spec_build(cls, spec)


def _data_size(points: np.ndarray) -> float:
    pts = points.reshape(-1, 3)
    return max(float(np.linalg.norm(pts.max(0) - pts.min(0))), 1.0)


# ----------------------------------------------------------------- TV-1.5 and the two Bézier solvers
def test_tv_1_5_bezier_interpolation_both_solvers() -> None:
    spec = EXAMPLES["interpolation_tv_1_5"][1]()
    mat = spec_build(InterpolationSurface, {**spec, "bezier_solver": "matrix"})
    two = spec_build(InterpolationSurface, {**spec, "bezier_solver": "two_pass"})
    for s in (mat, two):
        assert isinstance(s.interpolant, BezierSurface)
        net = s.interpolant.poles
        np.testing.assert_allclose(net[..., 2], [[0, 0, 1], [0, 0, 1], [0, 0.5, 2]], atol=1e-12)
        np.testing.assert_allclose(net[..., 0], [[0, 0, 0], [0.5, 0.5, 0.5], [1, 1, 1]], atol=1e-12)
        np.testing.assert_allclose(net[..., 1], [[0, 0.5, 1], [0, 0.5, 1], [0, 0.5, 1]], atol=1e-12)
        assert s.degrees == (2, 2)
    assert np.abs(mat.interpolant.poles - two.interpolant.poles).max() <= 1e-12
    # the surface is x(u, v) = (u, v, u² v + v²) itself (polynomial of degree (2, 2) reproduced)
    u, v = np.random.default_rng(3).uniform(size=(2, 50))
    pts = mat.derivatives(u, v, 0)[:, 0, 0]
    np.testing.assert_allclose(pts, np.stack([u, v, u * u * v + v * v], -1), atol=1e-14)


def test_two_pass_equals_matrix_on_random_grids(rng: np.random.Generator) -> None:
    for m, n in ((1, 1), (3, 2), (5, 6), (8, 4)):
        u = np.sort(np.concatenate([[0, 1], rng.uniform(0.05, 0.95, m - 1)]))
        v = np.sort(np.concatenate([[0, 1], rng.uniform(0.05, 0.95, n - 1)]))
        x = rng.normal(size=(m + 1, n + 1, 3))
        a = bezier_interpolation_matrix(x, u, v)
        b = bezier_interpolation_two_pass(x, u, v)
        assert np.abs(a - b).max() <= 1e-9 * np.abs(a).max()
        back = np.einsum("ki,ijc,lj->klc", bernstein(m, u), a, bernstein(n, v))
        assert np.abs(back - x).max() <= 1e-10


# ----------------------------------------------------------------- the B-spline method
def test_bspline_method_parameters_knots_and_poles_from_first_principles() -> None:
    s = _build("interpolation_wavy_bspline")
    pts = s.points
    # chord length per column, normalized, averaged (P&T eq. 9.5 + A9.3), computed here independently
    cols = []
    for j in range(pts.shape[1]):
        d = np.linalg.norm(np.diff(pts[:, j], axis=0), axis=1)
        cols.append(np.concatenate([[0.0], np.cumsum(d)]) / d.sum())
    u_ref = np.mean(cols, axis=0)
    u, v = s.params
    np.testing.assert_allclose(u, u_ref, atol=1e-15)
    assert s.degrees == (3, 3)
    patch = s.to_bspline().patches[0]
    u_flat, v_flat = patch.flat_knots()
    p = 3
    inner = [sum(u_ref[j : j + p]) / p for j in range(1, 7 - p)]
    np.testing.assert_allclose(u_flat, [0] * 4 + inner + [1] * 4, atol=1e-15)
    np.testing.assert_allclose(averaged_knots(v, 3), v_flat, atol=0)
    # the poles solve both collocation systems
    a_u = collocation_matrix(u_flat, 3, 7, u)
    a_v = collocation_matrix(v_flat, 3, 6, v)
    back = np.einsum("ki,ijc,lj->klc", a_u, patch.poles, a_v)
    assert np.abs(back - pts).max() <= 1e-12 * _data_size(pts)
    assert s.residuals().max() <= 1e-12 * _data_size(pts)


def test_bspline_degree_is_lowered_and_reported() -> None:
    pts = np.random.default_rng(5).normal(size=(3, 2, 3))
    s = spec_build(InterpolationSurface, {"kind": "interpolation", "points": pts.tolist(), "u_degree": 4})
    assert s.degrees == (2, 1)
    assert "u lowered from 4 (3 points)" in s.to_bspline().method
    assert "v lowered from 3 (2 points)" in s.to_bspline().method
    assert s.residuals().max() <= 1e-13 * _data_size(pts)


def test_parametrizations_differ_and_are_normalized() -> None:
    pts = np.asarray(EXAMPLES["interpolation_wavy_bspline"][1]()["points"])
    ts = {m: averaged_parameters(pts, m) for m in ("chord_length", "centripetal", "uniform")}
    for t in ts.values():
        assert t[0] == 0.0 and t[-1] == 1.0 and np.all(np.diff(t) > 0)
    np.testing.assert_allclose(ts["uniform"], np.linspace(0, 1, 7))
    assert np.abs(ts["chord_length"] - ts["centripetal"]).max() > 1e-3
    # centripetal = chord length of the square-rooted chords
    d = np.sqrt(np.linalg.norm(np.diff(pts, axis=0), axis=-1))
    ref = np.mean(np.concatenate([np.zeros((1, 6)), np.cumsum(d, axis=0)]) / d.sum(axis=0), axis=1)
    np.testing.assert_allclose(ts["centripetal"], ref, atol=1e-15)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    nu=st.integers(2, 7),
    nv=st.integers(2, 7),
    method=st.sampled_from(["bezier", "bspline"]),
    par=st.sampled_from(["given", "chord_length", "centripetal", "uniform"]),
    deg=st.integers(1, 5),
    seed=st.integers(0, 2**31 - 1),
)
def test_interpolation_reproduces_its_points(nu: int, nv: int, method: str, par: str, deg: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    pts = np.stack([i, j, np.zeros_like(i)], -1) + rng.normal(scale=0.3, size=(nu, nv, 3))
    spec: dict[str, Any] = {"kind": "interpolation", "points": pts.tolist(), "method": method}
    spec.update(u_degree=deg, v_degree=max(1, 6 - deg))
    if par == "given":
        spec["u_params"] = np.cumsum(rng.uniform(0.2, 1.0, nu)).tolist()
        spec["v_params"] = np.cumsum(rng.uniform(0.2, 1.0, nv)).tolist()
    else:
        spec["parametrization"] = par
    s = spec_build(InterpolationSurface, spec)
    assert s.residuals().max() <= 1e-12 * _data_size(pts)
    again = spec_build(InterpolationSurface, s.to_spec())
    assert again.to_spec() == s.to_spec()
    np.testing.assert_array_equal(again.control_points(), s.control_points())


# ----------------------------------------------------------------- through OCCT
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_pass_the_crosscheck(name: str, kernel: Any) -> None:
    s = _build(name)
    rep = crosscheck(s, kernel, samples=13, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_error == 0.0
    assert rep.max_point_deviation <= 1e-12 * rep.size
    checks = {c.name: c for c in rep.checks}
    closed = "closed_form_interpolates_points" if s.kind == "interpolation" else "closed_form_interpolates_sections"
    assert checks[closed].max_deviation <= 1e-12 * rep.size
    assert checks["occt_bspline_interpolation"].max_deviation <= 1e-12 * rep.size  # OCCT's own solve, same space
    assert checks["step_roundtrip"].max_deviation <= 1e-12 * rep.size
    if s.kind == "interpolation":
        assert "informative" in checks["occt_points_to_bspline"].detail
    elif not s.surface.rational:
        assert "informative" in checks["occt_skinning"].detail
    else:  # GeomFill_AppSurf is not asked for rational sections (OCCT rescales their weights)
        assert "occt_skinning" not in checks


def test_occt_appsurf_reproduces_tv_5_1(kernel: Any) -> None:
    """With as many sections as u-degree + 1, GeomFill_AppSurf (given the same u_k) spans the same space as
    surfbridge's skinning, so OCCT's own lofting algorithm matches everywhere, not only at the sections."""
    s = _build("skinning_tv_5_1")
    (oracle,) = [o for o in s.oracles() if o.name == "skinning"]
    t = np.linspace(0, 1, 11)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    pts = s.derivatives(uu.ravel(), vv.ravel(), 0)[:, 0, 0]
    assert kernel.oracle(oracle.geometry, uu.ravel(), vv.ravel(), pts).max() <= 1e-12 * s.size()


@pytest.mark.parametrize("name", ["interpolation_tv_1_5", "interpolation_wavy_bspline"])
def test_occt_evaluation_of_the_conversion_passes_through_the_points(name: str, kernel: Any) -> None:
    s = _build(name)
    assert isinstance(s, InterpolationSurface)
    u, v = s.params
    uu, vv = np.meshgrid(u, v, indexing="ij")
    patch = s.to_bspline().patches[0]
    occt = kernel.evaluate(patch, uu.ravel(), vv.ravel(), 0)[:, 0, 0].reshape(s.points.shape)
    assert np.abs(occt - s.points).max() <= 1e-12 * _data_size(s.points)
    # native (de Casteljau for the Bézier method) vs the numpy evaluation of the converted patch
    t = np.random.default_rng(0).uniform(size=(2, 100))
    assert np.abs(s.derivatives(t[0], t[1], 2) - patch.derivatives(t[0], t[1], 2)).max() <= 1e-12 * s.size()


def test_random_bspline_interpolation_crosscheck(rng: np.random.Generator, kernel: Any) -> None:
    worst = 0.0
    for nu, nv, p, q in ((5, 4, 3, 2), (9, 6, 5, 3), (4, 8, 1, 4)):
        x = np.linspace(0, 2, nu)[:, None] + 0.1 * rng.normal(size=(nu, nv))
        y = np.linspace(0, 1, nv)[None, :] + 0.05 * rng.normal(size=(nu, nv))
        pts = np.stack([x, y, np.sin(2 * x) * np.cos(3 * y)], -1)
        s = InterpolationSurface(pts, u_degree=p, v_degree=q, parametrization="centripetal")
        rep = crosscheck(s, kernel, samples=9, operations_check=False)
        assert rep.passed, [c for c in rep.checks if not c.passed]
        worst = max(worst, rep.max_point_deviation / rep.size)
    assert worst <= 1e-12


def test_occt_points_to_bspline_passes_through_the_data_points(kernel: Any) -> None:
    """OCCT's own bicubic interpolant (its own parametrization and knots) also contains every data point;
    between them the two interpolants differ (hence informative)."""
    s = _build("interpolation_wavy_bspline")
    (oracle,) = [o for o in s.oracles() if o.name == "points_to_bspline"]
    assert oracle.informative
    pts = s.points.reshape(-1, 3)
    d = kernel.oracle(oracle.geometry, np.zeros(len(pts)), np.zeros(len(pts)), pts)
    assert d.max() <= 1e-7 * s.size()
    t = np.linspace(0.05, 0.95, 7)
    uu, vv = np.meshgrid(t, t, indexing="ij")
    between = s.derivatives(uu.ravel(), vv.ravel(), 0)[:, 0, 0]
    assert kernel.oracle(oracle.geometry, uu.ravel(), vv.ravel(), between).max() > 1e-4


# ----------------------------------------------------------------- skinning
def test_tv_5_1_skinning(kernel: Any) -> None:
    s = _build("skinning_tv_5_1")
    surf = s.surface
    assert (surf.u_degree, surf.v_degree) == (2, 2)
    np.testing.assert_allclose(surf.poles[1], [[0, 1, 2], [1, 1, 3.6], [2, 1, 3.85], [3, 1, 2]], atol=1e-12)
    np.testing.assert_allclose(surf.poles[0], s.sections[0].poles, atol=1e-15)
    np.testing.assert_allclose(surf.poles[2], s.sections[2].poles, atol=1e-15)
    np.testing.assert_allclose(s.derivatives(np.array([0.25]), np.array([0.4]), 0)[0, 0, 0], [1.28, 0.5, 1.634])
    patch = s.to_bspline().patches[0]
    occt = kernel.evaluate(patch, np.array([0.25, 0.5]), np.array([0.4, 0.77]), 0)[:, 0, 0]
    np.testing.assert_allclose(occt[0], [1.28, 0.5, 1.634], atol=1e-12)
    np.testing.assert_allclose(occt[1], [2.1858, 1, 1.7084], atol=1e-12)  # = C1(0.77)
    np.testing.assert_allclose(s.sections[1](0.77)[0], [2.1858, 1, 1.7084], atol=1e-12)


def test_sections_are_reproduced_through_occt(kernel: Any) -> None:
    """S(u_k, v) = C_k(v) for sections of different degrees, knots and domains, one rational."""
    s = _build("skinning_mixed_sections")
    patch = s.to_bspline().patches[0]
    assert patch.rational and patch.v_degree == 3
    vs = np.linspace(0, 1, 41)
    for c, uk in zip(s.sections, s.params, strict=True):
        a, b = c.domain()
        occt = kernel.evaluate(patch, np.full(vs.size, uk), vs, 0)[:, 0, 0]
        assert np.abs(occt - c(a + vs * (b - a))).max() <= 1e-12 * s.size()
    assert s.section_residuals().max() <= 1e-12 * s.size()
    assert s.params[0] == 0.0 and s.params[-1] == 1.0


def test_rational_circle_sections_give_a_surface_of_revolution(kernel: Any) -> None:
    """Homogeneous skinning of quarter circles (same weights) of radii r_k at heights z_k: S^w = Σ L_k(u)
    C_k^w(v), so the distance from the z-axis depends on u only and equals r_k at u_k."""
    s2 = 1 / sqrt(2)
    radii, heights = (1.0, 1.6, 0.7, 1.2, 2.0), (0.0, 0.5, 1.5, 2.0, 3.0)
    secs = [
        {
            "kind": "bezier_curve",
            "poles": [[r, 0, z], [r, r, z], [0, r, z]],
            "weights": [1, s2, 1],
        }
        for r, z in zip(radii, heights, strict=True)
    ]
    s = spec_build(SkinningSurface, {"kind": "skinning", "sections": secs, "u_degree": 3})
    patch = s.to_bspline().patches[0]
    us, vs = np.linspace(0, 1, 9), np.linspace(0, 1, 11)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    pts = kernel.evaluate(patch, uu.ravel(), vv.ravel(), 0)[:, 0, 0].reshape(9, 11, 3)
    rad = np.hypot(pts[..., 0], pts[..., 1])
    assert np.abs(rad - rad[:, :1]).max() <= 1e-12
    uk = np.array(s.params)
    at = kernel.evaluate(patch, np.repeat(uk, 11), np.tile(vs, 5), 0)[:, 0, 0].reshape(5, 11, 3)
    np.testing.assert_allclose(np.hypot(at[..., 0], at[..., 1]), np.array(radii)[:, None] * np.ones(11), atol=1e-12)
    np.testing.assert_allclose(at[..., 2], np.array(heights)[:, None] * np.ones(11), atol=1e-12)


def test_skinning_lowers_the_degree_and_round_trips() -> None:
    spec = EXAMPLES["skinning_tv_5_1"][1]()
    s = spec_build(SkinningSurface, {**spec, "u_degree": 5})
    assert s.surface.u_degree == 2 and "lowered from 5" in s.to_bspline().method
    again = spec_build(SkinningSurface, s.to_spec())
    assert again.to_spec() == s.to_spec()
    np.testing.assert_array_equal(again.surface.poles, s.surface.poles)
    # chord-length parameters over the compatible pole columns (P&T §10.3)
    t = spec_build(SkinningSurface, {**spec, "u_params": None})
    q = np.stack([c.poles for c in t.compatible_sections])
    d = np.linalg.norm(np.diff(q, axis=0), axis=-1)
    ref = np.mean(np.concatenate([np.zeros((1, q.shape[1])), np.cumsum(d, 0)]) / d.sum(0), axis=1)
    np.testing.assert_allclose(t.params, ref, atol=1e-15)


def test_skinning_equals_interpolating_the_section_poles_as_a_grid() -> None:
    """For non-rational sections on common knots, skinning with u_k = interpolation of the pole grid in u
    (same u-degree and parameters) followed by the sections' own v basis."""
    spec = EXAMPLES["skinning_tv_5_1"][1]()
    s = spec_build(SkinningSurface, spec)
    q = np.stack([build_curve(c).poles for c in spec["sections"]])
    u = np.array(spec["u_params"])
    a = collocation_matrix(averaged_knots(u, 2), 2, 3, u)
    np.testing.assert_allclose(s.surface.poles, np.linalg.solve(a, q.reshape(3, -1)).reshape(q.shape), atol=1e-14)
    assert isinstance(s.surface, BSplineSurface)


# ----------------------------------------------------------------- bad inputs
_TV15 = EXAMPLES["interpolation_tv_1_5"][1]()
_TV51 = EXAMPLES["skinning_tv_5_1"][1]()
_COINCIDENT = np.array(_TV15["points"])
_COINCIDENT[1] = _COINCIDENT[0]


@pytest.mark.parametrize(
    ("changes", "code", "field"),
    [
        ({"u_params": [0, 0.4, 0.4]}, "repeated_params", ("u_params", 2)),
        ({"v_params": [0, 0.5, 0.5 + 1e-12]}, "repeated_params", ("v_params", 2)),
        ({"u_params": [0, 0.6, 0.4]}, "params_not_increasing", ("u_params", 2)),
        ({"v_params": [0, 1]}, "length_mismatch", ("v_params",)),
        ({"u_params": [0, float("nan"), 1]}, "not_finite", ("u_params", 1)),
        ({"points": [[[0, 0, 0], [1, 0, 0]]]}, "too_few_points", ("points",)),
        ({"points": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0]]]}, "ragged_array", ("points",)),
        (
            {"points": np.zeros((27, 2, 3)).tolist(), "u_params": None, "v_params": None},
            "degree_out_of_range",
            ("points",),
        ),
        ({"points": _COINCIDENT.tolist(), "u_params": None}, "repeated_params", ("points", 1)),
        ({"method": "nurbs"}, "schema_literal_error", ("method",)),
        ({"parametrization": "foley"}, "schema_literal_error", ("parametrization",)),
        ({"bezier_solver": "lu"}, "schema_literal_error", ("bezier_solver",)),
        ({"method": "bspline", "u_degree": 0}, "schema_greater_than_equal", ("u_degree",)),
        ({"method": "bspline", "v_degree": 2.5}, "schema_int_type", ("v_degree",)),
    ],
)
def test_bad_interpolation_inputs(changes: dict[str, Any], code: str, field: tuple[Any, ...]) -> None:
    with pytest.raises(InvalidInput) as err:
        spec_build(InterpolationSurface, {**_TV15, **changes})
    assert err.value.code == code
    assert err.value.field == field


def test_degenerate_chord_length_is_refused() -> None:
    pts = np.zeros((3, 3, 3))
    pts[..., 1] = np.arange(3)[None, :]  # every column along u collapses to a point
    with pytest.raises(InvalidInput, match="uniform") as err:
        InterpolationSurface(pts)
    assert err.value.code == "degenerate_parametrization"
    s = InterpolationSurface(pts, parametrization="uniform")
    assert s.residuals().max() == 0.0


@pytest.mark.parametrize(
    ("changes", "code", "field"),
    [
        ({"u_params": [0, 0, 1]}, "repeated_params", ("u_params", 1)),
        ({"u_params": [0, 1]}, "length_mismatch", ("u_params",)),
        ({"sections": [_TV51["sections"][0], 5]}, "schema_model_attributes_type", ("sections", 1)),
        (
            {"sections": [_TV51["sections"][0], {"kind": "bezier", "poles": [[[0, 0, 0]]]}]},
            "schema_union_tag_invalid",
            ("sections", 1),
        ),
        ({"sections": _TV51["sections"][:1], "u_params": None}, "schema_too_short", ("sections",)),
        ({"sections": "abc"}, "schema_list_type", ("sections",)),
        (
            {"sections": [_TV51["sections"][0]] * 2 + [_TV51["sections"][1]], "u_params": None},
            "repeated_params",
            ("sections", 1),
        ),
        ({"u_degree": 26}, "schema_less_than_equal", ("u_degree",)),
        ({"parametrization": "chordal"}, "schema_literal_error", ("parametrization",)),
        (
            {"sections": [_TV51["sections"][0], {**_TV51["sections"][1], "poles": [[0, 0, float("inf")]] * 4}]},
            "not_finite",
            ("sections", 1, "poles", 0),
        ),
    ],
)
def test_bad_skinning_inputs(changes: dict[str, Any], code: str, field: tuple[Any, ...]) -> None:
    with pytest.raises(InvalidInput) as err:
        spec_build(SkinningSurface, {**_TV51, **changes})
    assert err.value.code == code
    assert err.value.field == field


def test_skinning_refuses_non_positive_interpolated_weights() -> None:
    s2 = 1 / sqrt(2)
    heavy = {"kind": "bezier_curve", "poles": [[1, 0, 1], [1, 1, 1], [0, 1, 1]], "weights": [1e-3, 1e-3 * s2, 1e-3]}
    light = {"kind": "bezier_curve", "poles": [[1, 0, 0], [1, 1, 0], [0, 1, 0]], "weights": [1, s2, 1]}
    with pytest.raises(InvalidInput) as err:
        spec_build(SkinningSurface, {"sections": [light, heavy, light, light], "u_params": [0, 0.45, 0.55, 1]})
    assert err.value.code == "weight_not_positive" and err.value.field == ("sections",)


def test_sections_must_be_curve_objects() -> None:
    with pytest.raises(InvalidInput) as err:
        SkinningSurface((build_curve(_TV51["sections"][0]), "x"))  # type: ignore[arg-type]
    assert err.value.code == "bad_type" and err.value.field == ("sections", 1)
