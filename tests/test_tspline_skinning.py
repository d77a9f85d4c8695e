"""T-spline skinning: exact interpolation of every section (numpy and through OCCT), the full cross-check
with a STEP round trip, fewer control points than NURBS skinning, a valid T-mesh that keeps every
section's own knots on its own lines, linear precision, the approximate mode, and bad inputs."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.interpolation import SkinningSurface, averaged_parameters
from surfbridge.converters.constructions.tspline import TSplineSurface
from surfbridge.converters.constructions.tspline_skinning import (
    EXAMPLES,
    TSplineSkinningSurface,
    bessel_weights,
    simplify_section,
    skinning_report,
)
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck
from surfbridge.schema import build_curve

from .conftest import spec_build

EXACT = ("tspline_skinning_four_sections", "tspline_skinning_six_sections", "tspline_skinning_rational_mix")


def _build(name: str, **extra: Any) -> TSplineSkinningSurface:
    return spec_build(TSplineSkinningSurface, {**EXAMPLES[name][1](), **extra})


def _input_section(spec: dict[str, Any], k: int, v: np.ndarray) -> np.ndarray:
    """C_k(v) with its own domain mapped onto [0, 1], from the spec (independent of the construction)."""
    c = build_curve(spec["sections"][k])
    a, b = c.domain()
    return c(a + v * (b - a))


def _curve(knots: list[float], poles: np.ndarray, weights: np.ndarray | None = None) -> BSplineCurve:
    return BSplineCurve(3, np.array([0.0, *knots, 1.0]), np.array([4] + [1] * len(knots) + [4]), poles, weights)


# ----------------------------------------------------------------- exact interpolation
@pytest.mark.parametrize("name", EXACT)
@pytest.mark.parametrize("layout", ["split", "full"])
def test_every_section_is_interpolated_exactly_by_the_native_evaluator(name: str, layout: str) -> None:
    spec = EXAMPLES[name][1]()
    s = spec_build(TSplineSkinningSurface, {**spec, "layout": layout})
    size = s.size()
    v = np.unique(np.concatenate([np.linspace(0.0, 1.0, 301), np.random.default_rng(7).uniform(size=200)]))
    for k, uk in enumerate(s.params.tolist()):
        got = s.derivatives(np.full(v.size, uk), v, 0)[:, 0, 0]
        err = float(np.linalg.norm(got - _input_section(spec, k, v), axis=-1).max())
        assert err <= 1e-12 * size, (name, layout, k, err)
    assert s.section_residuals().max() <= 1e-12 * size


@pytest.mark.parametrize("name", EXACT)
def test_every_section_is_interpolated_exactly_through_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    spec = EXAMPLES[name][1]()
    s = spec_build(TSplineSkinningSurface, spec)
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and len(conv.patches) == 1
    v = np.linspace(0.0, 1.0, 157)
    for k, uk in enumerate(s.params.tolist()):
        occt = kernel.evaluate(conv.patches[0], np.full(v.size, uk), v, 0)[:, 0, 0]
        err = float(np.linalg.norm(occt - _input_section(spec, k, v), axis=-1).max())
        assert err <= 1e-12 * s.size(), (name, k, err)
    rep = skinning_report(s, kernel)
    assert rep["max_residual_occt"] <= 1e-12 * rep["size"]
    assert rep["max_residual_numpy"] <= 1e-12 * rep["size"]
    assert rep["occt_version"] == kernel.occt_version()


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_crosscheck_with_step_roundtrip(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = _build(name)
    rep = crosscheck(s, kernel, samples=11, step_roundtrip=True)
    checks = {c.name: c for c in rep.checks}
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.patches == 1
    assert rep.max_point_deviation <= 1e-12 * rep.size
    first = "interpolates_sections" if s.mode == "interpolate" else "interpolates_skinned_sections"
    for suffix in ("", "_occt", "_step"):
        c = checks[f"closed_form_{first}{suffix}"]
        assert c.max_deviation <= 1e-12 * rep.size, c
    assert checks["step_roundtrip"].passed
    if s.mode == "approximate":
        assert checks["closed_form_within_tolerance_step"].max_deviation == 0.0


def test_closed_form_uses_the_points_it_is_given() -> None:
    s = _build("tspline_skinning_four_sections")
    u, v = s.samples(9)
    pts = s.derivatives(u, v, 0)[:, 0, 0]
    ((name, res),) = s.closed_form(pts, u, v)
    assert name == "interpolates_sections" and res.size == 4 * np.unique(v).size
    assert res.max() <= 1e-12 * s.size()
    moved = pts + np.array([0.0, 0.0, 1e-3])
    assert s.closed_form(moved, u, v)[0][1].min() == pytest.approx(1e-3, rel=1e-9)
    assert s.closed_form(pts[:3], u[:3] + 0.5e-3, v[:3]) == []


# ----------------------------------------------------------------- control points against NURBS skinning
@pytest.mark.parametrize(
    ("name", "tspline", "nurbs"),
    [
        # 2 Σ m_k + 12 (K + 1) against (K + 1)(M + 4), M = distinct knots of all sections together
        ("tspline_skinning_four_sections", 2 * 24 + 12 * 4, 4 * (24 + 4)),
        ("tspline_skinning_six_sections", 2 * 35 + 12 * 6, 6 * (35 + 4)),
    ],
)
def test_fewer_control_points_than_nurbs_skinning(name: str, tspline: int, nurbs: int, kernel) -> None:  # type: ignore[no-untyped-def]
    s = _build(name)
    ref = SkinningSurface(s.sections, s.params, 3)
    assert ref.surface.poles.shape[0] * ref.surface.poles.shape[1] == nurbs
    assert s.as_tspline().st.shape[0] == tspline < nurbs
    rep = skinning_report(s, kernel)
    assert rep["tspline_control_points"] == tspline
    assert rep["nurbs_skinning"]["control_points"] == nurbs
    assert rep["control_point_ratio"] == pytest.approx(tspline / nurbs)
    assert rep["interior_knots_per_section"] == [c.knots.size - 2 for c in s.sections]
    assert sum(rep["vertices_per_line"]) == tspline


def test_approximate_mode_needs_far_fewer_points(kernel) -> None:  # type: ignore[no-untyped-def]
    s = _build("tspline_skinning_approximate")
    rep = skinning_report(s, kernel)
    assert rep["tspline_control_points"] < 0.5 * rep["nurbs_skinning"]["control_points"]
    assert all(
        a < b for a, b in zip(rep["interior_knots_per_section"], rep["input_interior_knots_per_section"], strict=True)
    )
    assert max(rep["approximation_errors"]) <= 0.9e-3
    assert rep["max_residual_occt"] <= 1e-3  # the input sections, through OCCT
    # the simplified sections are interpolated exactly
    v = np.linspace(0.0, 1.0, 211)
    for k, uk in enumerate(s.params.tolist()):
        got = s.derivatives(np.full(v.size, uk), v, 0)[:, 0, 0]
        assert np.linalg.norm(got - s.skinned_sections[k](v), axis=-1).max() <= 1e-12 * s.size()


# ----------------------------------------------------------------- the T-mesh
@pytest.mark.parametrize("name", EXACT)
@pytest.mark.parametrize("layout", ["split", "full"])
def test_the_tmesh_keeps_each_sections_own_knots_on_its_own_lines(name: str, layout: str) -> None:
    s = _build(name, layout=layout)
    ts = s.as_tspline()
    assert isinstance(ts, TSplineSurface) and ts.domain() == ((0.0, 1.0), (0.0, 1.0))
    sk, tk = ts.knot_vectors()
    lines = s.mesh_lines()
    assert len(lines) == 3 * len(s.sections)
    s_lines = np.array([ln["s"] for ln in lines])
    assert np.all(np.diff(s_lines) > 0) and [ln["s"] for ln in lines if ln["role"] == "section"] == s.params.tolist()
    t_all = np.unique(ts.st[:, 1])
    t0, t1 = float(t_all[0]), float(t_all[-1])
    assert t0 < 0.0 < 1.0 < t1
    pad_s = np.concatenate([[s_lines[0]] * 2, s_lines, [s_lines[-1]] * 2])
    for j, ln in enumerate(lines):
        own = s.skinned_sections[ln["section"]].knots[1:-1]
        knots = np.array(ln["knots"])
        if ln["role"] == "section":
            np.testing.assert_array_equal(knots, own)
        else:
            assert set(knots.tolist()) <= set(own.tolist())  # never another section's knot
        sel = np.flatnonzero(ts.st[:, 0] == ln["s"])
        sel = sel[np.argsort(ts.st[sel, 1])]
        padded = np.concatenate([[t0] * 3, [0.0], knots, [1.0], [t1] * 3])
        for m, i in enumerate(sel):
            np.testing.assert_array_equal(tk[i], padded[m : m + 5])  # the ray rule gives the line's own basis
            np.testing.assert_array_equal(sk[i], pad_s[j : j + 5])  # every vertical line is full
    for k in range(len(s.sections)):
        left, sec, right = lines[3 * k : 3 * k + 3]
        own = set(sec["knots"])
        if layout == "split" and not s.sections[k].rational:
            assert set(left["knots"]) | set(right["knots"]) == own and not set(left["knots"]) & set(right["knots"])
        else:
            assert set(left["knots"]) == set(right["knots"]) == own
    # analysis-suitable (no vertical T-junctions): the blending functions sum to one
    u, v = np.random.default_rng(3).uniform(size=(2, 400))
    np.testing.assert_allclose(ts.blending_values(u, v).sum(axis=1), 1.0, atol=1e-13)


def test_native_evaluator_and_conversion_are_the_tsplines_own() -> None:
    s = _build("tspline_skinning_rational_mix")
    ts = s.as_tspline()
    u, v = np.random.default_rng(5).uniform(size=(2, 300))
    np.testing.assert_array_equal(s.derivatives(u, v, 2), ts.derivatives(u, v, 2))
    mine, theirs = s.global_nurbs(), ts.to_nurbs()
    assert mine.poles.shape == theirs.poles.shape
    assert np.abs(mine.poles - theirs.poles).max() <= 1e-13 * s.size()
    assert mine.weights is not None and theirs.weights is not None
    assert np.abs(mine.weights - theirs.weights).max() <= 1e-13
    d = mine.derivatives(u, v, 2)
    ref = s.derivatives(u, v, 2)
    assert np.abs(d[:, 0, 0] - ref[:, 0, 0]).max() <= 1e-12 * s.size()
    assert np.abs(d[:, 1, 1] - ref[:, 1, 1]).max() <= 1e-9 * np.abs(ref[:, 1, 1]).max()
    assert ts.weights is not None and ts.weights.min() > 0.0
    # a non-rational skin stays polynomial
    assert _build("tspline_skinning_four_sections").as_tspline().weights is None


def test_the_rational_arc_section_lies_on_its_circle() -> None:
    s = _build("tspline_skinning_rational_mix")
    v = np.linspace(0.0, 1.0, 101)
    p = s.derivatives(np.full(v.size, s.params[1]), v, 0)[:, 0, 0]
    np.testing.assert_allclose(np.hypot(p[:, 0], p[:, 2]), 1.5, atol=1e-13)
    np.testing.assert_allclose(p[:, 1], 1.0, atol=1e-14)


# ----------------------------------------------------------------- the fairness rule
def _translated(base: BSplineCurve, u: np.ndarray, d: np.ndarray, rng: np.random.Generator) -> list[BSplineCurve]:
    """C_k = base + f(u_k), f(u) = d u, each section with its own extra knots (exact refinement)."""
    out = []
    for k, uk in enumerate(u.tolist()):
        extra = np.sort(rng.uniform(0.05, 0.95, k + 2))
        flat = np.concatenate([[0.0] * 4, np.sort(np.concatenate([base.knots[1:-1], extra])), [1.0] * 4])
        c = base.refined(flat)
        out.append(BSplineCurve(3, c.knots, c.mults, c.poles + uk * d))
    return out


def test_linear_precision_in_s() -> None:
    """Sections C(t) + d u_k (any u_k) give S(s, t) = C(t) + d s: Bessel's tangents reproduce lines and the
    symmetric line spacing puts the section line at its Greville abscissa."""
    rng = np.random.default_rng(11)
    u = np.array([0.0, 0.2, 0.55, 0.7, 1.0])
    d = np.array([0.3, 2.0, -0.5])
    spline = _curve([0.3, 0.6], rng.normal(size=(6, 3)))
    cubic = BSplineCurve.bezier(rng.normal(size=(4, 3)))
    uu, vv = rng.uniform(size=(2, 400))
    for base, layout in ((spline, "full"), (cubic, "split"), (cubic, "full")):
        s = TSplineSkinningSurface(tuple(_translated(base, u, d, rng)), u, layout=layout)
        got = s.derivatives(uu, vv, 1)
        np.testing.assert_allclose(got[:, 0, 0], base(vv) + uu[:, None] * d, atol=1e-12)
        np.testing.assert_allclose(got[:, 1, 0], np.broadcast_to(d, (uu.size, 3)), atol=1e-10)


def test_split_layout_is_as_fair_as_the_full_one() -> None:
    """The fairness functional keeps the split layout's v-curvature at the full layout's level (a plain
    least-squares fit of the auxiliary rows gave 3.6x on the six-section example)."""
    for name in ("tspline_skinning_four_sections", "tspline_skinning_six_sections"):
        g = np.linspace(0.0, 1.0, 121)
        uu, vv = (x.ravel() for x in np.meshgrid(g, g, indexing="ij"))
        split = _build(name).derivatives(uu, vv, 2)
        full = _build(name, layout="full").derivatives(uu, vv, 2)
        for a, b in ((0, 2), (2, 0)):
            ratio = np.linalg.norm(split[:, a, b], axis=-1).max() / np.linalg.norm(full[:, a, b], axis=-1).max()
            assert ratio < 1.15, (name, a, b, ratio)


def test_bessel_weights_differentiate_quadratics_exactly() -> None:
    u = np.array([0.0, 0.1, 0.45, 0.5, 1.0])
    f = [lambda x: 3.0 * x * x - x + 2.0, lambda x: x + 0.0 * x]
    df = [lambda x: 6.0 * x - 1.0, lambda x: 1.0 + 0.0 * x]
    for k in range(u.size):
        w = bessel_weights(u, k)
        assert abs(sum(x for _, x in w)) <= 1e-12
        for fn, dfn in zip(f, df, strict=True):
            assert sum(x * fn(u[i]) for i, x in w) == pytest.approx(dfn(u[k]), abs=1e-11)
    assert bessel_weights(np.array([0.0, 0.25]), 1) == [(0, -4.0), (1, 4.0)]


def test_default_parameters_are_the_averaged_chord_length_of_the_sampled_sections() -> None:
    spec = EXAMPLES["tspline_skinning_four_sections"][1]()
    s = spec_build(TSplineSkinningSurface, spec)
    vs = np.linspace(0.0, 1.0, 65)
    pts = np.stack([_input_section(spec, k, vs) for k in range(4)])
    np.testing.assert_allclose(s.params, averaged_parameters(pts, "chord_length"), atol=1e-15)
    given = spec_build(TSplineSkinningSurface, {**spec, "u_params": [2.0, 3.0, 5.0, 6.0]})
    np.testing.assert_allclose(given.params, [0.0, 0.25, 0.75, 1.0])


# ----------------------------------------------------------------- approximate mode
def test_simplify_section_removes_every_removable_knot() -> None:
    rng = np.random.default_rng(2)
    cubic = BSplineCurve.bezier(rng.normal(size=(4, 3)))
    dense = cubic.refined(np.concatenate([[0.0] * 4, np.linspace(0.05, 0.95, 19), [1.0] * 4]))
    fit, err = simplify_section(dense, 1e-9)
    assert fit.knots.size == 2 and err <= 1e-12  # one cubic polynomial: no knot is needed
    t = np.linspace(0.0, 1.0, 101)
    np.testing.assert_allclose(fit(t), cubic(t), atol=1e-12)
    wavy = _curve(
        list(np.linspace(0.04, 0.96, 24)), np.c_[np.linspace(0, 1, 28), np.sin(np.arange(28.0)), np.zeros(28)]
    )
    fit, err = simplify_section(wavy, 0.05)
    assert 0 < fit.knots.size - 2 < 24 and err <= 0.9 * 0.05
    assert np.linalg.norm(fit(t) - wavy(t), axis=-1).max() <= 0.05


def test_approximate_mode_accepts_any_degree_and_continuity() -> None:
    quintic = {"kind": "bezier_curve", "poles": [[0, 0, 0], [1, 0, 1], [2, 0, -1], [3, 0, 1], [4, 0, 0.5], [5, 0, 0]]}
    c1 = {
        "kind": "bspline_curve",
        "degree": 2,
        "knot_vector": [0, 0, 0, 0.4, 1, 1, 1],
        "poles": [[0, 1, 0], [2, 1, 1], [3, 1, -0.5], [5, 1, 0]],
    }
    arc = {"kind": "bezier_curve", "poles": [[0, 2, 0], [2.5, 2, 2.5], [5, 2, 0]], "weights": [1, 0.7, 1]}
    for secs in ([quintic, c1], [c1, arc, quintic]):
        with pytest.raises(InvalidInput) as e:
            spec_build(TSplineSkinningSurface, {"sections": secs})
        assert e.value.code in ("degree_too_high", "section_not_c2")
        s = spec_build(TSplineSkinningSurface, {"sections": secs, "mode": "approximate", "tolerance": 2e-3})
        assert s.effective_tolerance == 2e-3 and s.as_tspline().weights is None
        assert s.approximation_errors.max() <= 0.9 * 2e-3
        v = np.linspace(0.0, 1.0, 401)
        for k, uk in enumerate(s.params.tolist()):
            got = s.derivatives(np.full(v.size, uk), v, 0)[:, 0, 0]
            c = build_curve(secs[k])
            assert np.linalg.norm(got - c(v), axis=-1).max() <= 2e-3
    d = spec_build(TSplineSkinningSurface, {"sections": [quintic, c1], "mode": "approximate"})
    assert d.effective_tolerance == pytest.approx(1e-4 * np.linalg.norm([5.0, 1.0, 2.0]))
    assert d.to_spec().get("tolerance") is None


# ----------------------------------------------------------------- specs
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_are_json_ready_and_round_trip(name: str) -> None:
    spec = EXAMPLES[name][1]()
    assert json.loads(json.dumps(spec)) == spec and name.startswith("tspline_skinning_")
    s = spec_build(TSplineSkinningSurface, spec)
    again = spec_build(TSplineSkinningSurface, json.loads(json.dumps(s.to_spec())))
    assert again.to_spec() == s.to_spec()
    np.testing.assert_array_equal(again.as_tspline().points, s.as_tspline().points)
    np.testing.assert_array_equal(again.params, s.params)
    assert s.kind == "tspline_skinning" and s.domain() == ((0.0, 1.0), (0.0, 1.0))


def test_knots_a_rounding_error_apart_are_one_t_line() -> None:
    rng = np.random.default_rng(4)
    a = _curve([0.3, 0.7], rng.normal(size=(6, 3)))
    # the same knot 0.3 given on the domain [0, 3] (0.9 / 3 = 0.30000000000000004)
    b = BSplineCurve(3, np.array([0.0, 0.9, 1.5, 3.0]), np.array([4, 1, 1, 4]), rng.normal(size=(6, 3)) + [0, 0, 2])
    s = TSplineSkinningSurface((a, b))
    t = np.unique(s.as_tspline().st[:, 1])
    assert t[(t > 0.0) & (t < 1.0)].tolist() == [0.3, 0.5, 0.7]
    assert s.section_residuals().max() <= 1e-12 * s.size()


# ----------------------------------------------------------------- bad inputs
def _sec(z: float, knots: list[float] | None = None) -> dict[str, Any]:
    knots = knots if knots is not None else [0.5]
    n = len(knots) + 4
    return {
        "kind": "bspline_curve",
        "degree": 3,
        "knots": [0.0, *knots, 1.0],
        "mults": [4] + [1] * len(knots) + [4],
        "poles": [[i / (n - 1), z, 0.1 * i] for i in range(n)],
    }


@pytest.mark.parametrize(
    ("spec", "code", "field"),
    [
        ({"sections": [_sec(0)]}, "schema_too_short", ("sections",)),
        ({"sections": []}, "schema_too_short", ("sections",)),
        ({"sections": "no"}, "schema_list_type", ("sections",)),
        ({"sections": {"kind": "bezier_curve"}}, "schema_list_type", ("sections",)),
        ({"sections": [_sec(0), 3.0]}, "schema_model_attributes_type", ("sections", 1)),
        ({"sections": [_sec(0), {"kind": "bspline", "poles": []}]}, "schema_union_tag_invalid", ("sections", 1)),
        ({"sections": [_sec(0), {**_sec(1), "poles": [[0, 0, 0]] * 3}]}, None, ("sections", 1)),
        (
            {"sections": [_sec(0), _sec(1), _sec(2)], "u_params": [0.0, 0.6, 0.5]},
            "params_not_increasing",
            ("u_params", 2),
        ),
        ({"sections": [_sec(0), _sec(1), _sec(2)], "u_params": [0.0, 0.5, 0.5]}, "repeated_params", ("u_params", 2)),
        ({"sections": [_sec(0), _sec(1), _sec(2)], "u_params": [0.0, 1.0]}, "length_mismatch", ("u_params",)),
        ({"sections": [_sec(0), _sec(0)]}, "degenerate_parametrization", ("sections",)),
        ({"sections": [_sec(0), _sec(0), _sec(1)]}, "repeated_params", ("sections", 1)),
        ({"sections": [_sec(0), _sec(1)], "mode": "loft"}, "schema_literal_error", ("mode",)),
        ({"sections": [_sec(0), _sec(1)], "layout": "dense"}, "schema_literal_error", ("layout",)),
        ({"sections": [_sec(0), _sec(1)], "tolerance": 1e-3}, "conflicting_fields", ("tolerance",)),
        ({"sections": [_sec(0), _sec(1)], "mode": "approximate", "tolerance": 0.0}, "bad_value", ("tolerance",)),
        (
            {"sections": [_sec(0), _sec(1)], "mode": "approximate", "tolerance": "x"},
            "schema_float_type",
            ("tolerance",),
        ),
        ({"sections": [_sec(0), _sec(1, [0.5 + 1e-10])]}, "knots_too_close", ("sections", 1)),
        ({"sections": [_sec(0), _sec(1, [1e-10, 0.5])]}, "knots_too_close", ("sections", 1)),
        (
            {"sections": [_sec(0), {**_sec(1), "knots": [0, 0.5, 1], "mults": [4, 2, 4], "poles": [[0, 1, 0]] * 6}]},
            "section_not_c2",
            ("sections", 1),
        ),
        (
            {
                "sections": [
                    _sec(0),
                    {"kind": "bezier_curve", "poles": [[0, 1, 0], [1, 1, 1], [2, 1, 1], [3, 1, 0], [4, 1, 0]]},
                ]
            },
            "degree_too_high",
            ("sections", 1),
        ),
    ],
)
def test_bad_inputs_name_the_rule_and_the_field(spec: dict[str, Any], code: str | None, field: tuple[Any, ...]) -> None:
    with pytest.raises(InvalidInput) as e:
        spec_build(TSplineSkinningSurface, {"kind": "tspline_skinning", **spec})
    if code is not None:
        assert e.value.code == code, e.value
    assert e.value.field[: len(field)] == field, e.value


def test_direct_construction_refuses_non_curves() -> None:
    with pytest.raises(InvalidInput) as e:
        TSplineSkinningSurface((build_curve(_sec(0)), "curve"))  # type: ignore[arg-type]
    assert (e.value.code, e.value.field) == ("bad_type", ("sections", 1))


def test_a_quadratic_with_interior_knots_is_not_c2_but_a_bezier_of_any_low_degree_is_fine() -> None:
    quad = {"kind": "bspline_curve", "degree": 2, "knot_vector": [0, 0, 0, 0.5, 1, 1, 1], "poles": [[0, 0, 0]] * 4}
    with pytest.raises(InvalidInput) as e:
        spec_build(
            TSplineSkinningSurface,
            {"sections": [_sec(0), {**quad, "poles": [[0, 1, 0], [1, 1, 1], [2, 1, 1], [3, 1, 0]]}]},
        )
    assert (e.value.code, e.value.field) == ("section_not_c2", ("sections", 1))
    line = {"kind": "bezier_curve", "poles": [[0, 1, 0], [1, 1, 0.5]]}
    para = {"kind": "bezier_curve", "poles": [[0, 2, 0], [0.5, 2, 1], [1, 2, 0]]}
    s = spec_build(TSplineSkinningSurface, {"sections": [_sec(0), line, para]})
    assert s.section_residuals().max() <= 1e-12 * s.size()


# ----------------------------------------------------------------- property: random knot vectors
@st.composite
def _knot_sets(draw: st.DrawFn) -> list[list[float]]:
    n_sec = draw(st.integers(2, 4))
    out = []
    for _ in range(n_sec):
        raw = draw(st.lists(st.floats(0.02, 0.98), min_size=0, max_size=6))
        ks = sorted(set(round(x, 3) for x in raw))
        ks = [x for i, x in enumerate(ks) if i == 0 or x - ks[i - 1] > 0.01]
        out.append(ks)
    return out


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_knot_sets(), st.integers(0, 2**31 - 1), st.sampled_from(["split", "full"]))
def test_random_knot_vectors_are_interpolated_exactly(knot_sets: list[list[float]], seed: int, layout: str) -> None:
    rng = np.random.default_rng(seed)
    secs = []
    for k, ks in enumerate(knot_sets):
        n = len(ks) + 4
        poles = np.c_[np.linspace(0.0, 2.0, n), np.full(n, float(k)), rng.normal(scale=0.3, size=n)]
        weights = rng.uniform(0.5, 2.0, n) if k == 1 and seed % 3 == 0 else None
        secs.append(_curve(ks, poles, weights))
    s = TSplineSkinningSurface(tuple(secs), layout=layout)
    ts = s.as_tspline()
    # a valid T-mesh with the sections' own knots on their lines, no foreign knots, and fewer anchors
    # than a tensor mesh over the merged knots would need on the same lines
    for ln in s.mesh_lines():
        assert set(ln["knots"]) <= set(knot_sets[ln["section"]])
    n_merged = len({x for ks in knot_sets for x in ks})
    assert ts.st.shape[0] <= len(s.mesh_lines()) * (n_merged + 4)
    size = s.size()
    v = np.concatenate([np.linspace(0.0, 1.0, 41), rng.uniform(size=40)])
    for k, c in enumerate(secs):
        got = s.derivatives(np.full(v.size, s.params[k]), v, 0)[:, 0, 0]
        assert np.linalg.norm(got - c(v), axis=-1).max() <= 1e-12 * size
    # the converted NURBS is the same surface everywhere
    uu, vv = rng.uniform(size=(2, 60))
    nurbs = s.to_bspline().patches[0]
    assert np.abs(nurbs.derivatives(uu, vv, 0)[:, 0, 0] - s.derivatives(uu, vv, 0)[:, 0, 0]).max() <= 1e-12 * size
