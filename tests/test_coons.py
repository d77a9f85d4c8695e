"""Coons patches (math-spec §7): TV-7.1 / TV-7.2, precision properties, exact conversions, OCCT GeomFill."""

from __future__ import annotations

from math import factorial

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.coons import (
    EXAMPLES,
    BlendingData,
    CoonsBicubic,
    CoonsBilinear,
    bernstein_in_spline_space,
    bezier_boundary_data,
    boolean_sum,
    boolean_sum_patch,
    corner_matrix,
    hermite_power,
    hermite_to_bernstein,
    hermite_values,
    reversed_curve,
    translational_combination,
)
from surfbridge.converters.constructions.translational import TranslationalSurface
from surfbridge.converters.core.basis import bernstein, collocation_matrix, expand_knots, greville
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build

CORNERS = {
    "00": np.array([0.0, 0.0, 0.0]),
    "10": np.array([1.0, 0.0, 0.2]),
    "01": np.array([0.0, 1.0, 0.1]),
    "11": np.array([1.0, 1.0, 0.5]),
}


def _build(spec: dict) -> CoonsBilinear | CoonsBicubic:  # type: ignore[type-arg]
    from surfbridge import build

    return build(spec)  # type: ignore[return-value]  # each example through its own kind


def _curve(r: np.random.Generator, a: np.ndarray, b: np.ndarray, rational: bool, bezier: bool = False) -> BSplineCurve:
    """A random clamped curve from a to b: degree 1..4, random knots (Bézier if asked), optional weights."""
    p = int(r.integers(1, 5)) if not bezier else int(r.integers(3, 7))
    inner = np.array([]) if bezier else np.sort(r.uniform(0.1, 0.9, int(r.integers(0, 3))))
    inner = inner[np.concatenate(([True], np.diff(inner) > 0.05))] if inner.size else inner
    knots = np.concatenate(([0.0], inner, [1.0]))
    mults = np.array([p + 1] + [int(r.integers(1, p + 1)) for _ in inner] + [p + 1])
    n = int(mults.sum()) - p - 1
    t = np.linspace(0, 1, n)[:, None]
    poles = (1 - t) * a + t * b + r.normal(scale=0.25, size=(n, 3))
    poles[0], poles[-1] = a, b
    return BSplineCurve(p, knots, mults, poles, r.uniform(0.5, 2.0, n) if rational else None)


def _random_bilinear(r: np.random.Generator, rational: bool = False, bezier: bool = False) -> CoonsBilinear:
    c = CORNERS
    return CoonsBilinear(
        at_u0=_curve(r, c["00"], c["01"], rational and r.random() < 0.5, bezier),
        at_u1=_curve(r, c["10"], c["11"], False, bezier),
        at_v0=_curve(r, c["00"], c["10"], rational, bezier),
        at_v1=_curve(r, c["01"], c["11"], False, bezier),
    )


def _max_dev(s: CoonsBilinear | CoonsBicubic, u: np.ndarray, v: np.ndarray, nder: int = 2) -> list[float]:
    """Native vs numpy-converted: [points / size, then each derivative relative to max(its largest value, size)]."""
    a = s.derivatives(u, v, nder)
    b = s.to_bspline().patches[0].derivatives(u, v, nder)
    out = [float(np.abs(a[:, 0, 0] - b[:, 0, 0]).max() / s.size())]
    for k in range(nder + 1):
        for l in range(nder + 1 - k):
            if k + l:
                out.append(float(np.abs(a[:, k, l] - b[:, k, l]).max() / max(np.abs(a[:, k, l]).max(), s.size())))
    return out


# ----------------------------------------------------------------- the Hermite engine
def test_hermite_basis_is_the_textbook_one() -> None:
    # F0 = 2t³ - 3t² + 1, F1 = -2t³ + 3t², G0 = t³ - 2t² + t, G1 = t³ - t² (power coefficients 1, t, t², t³)
    expect = [[1, 0, -3, 2], [0, 0, 3, -2], [0, 1, -2, 1], [0, 0, -1, 1]]
    assert hermite_power(1).tolist() == expect
    assert hermite_power(0).tolist() == [[1, -1], [0, 1]]
    # H2B: (p0, p1, d0, d1) -> (p0, p0 + d0/3, p1 - d1/3, p1) (math-spec §7.3)
    h2b = hermite_to_bernstein(1)
    assert np.allclose(h2b, [[1, 0, 0, 0], [1, 0, 1 / 3, 0], [0, 1, 0, -1 / 3], [0, 1, 0, 0]], atol=1e-16)
    # the Bernstein form and the power form are the same polynomials
    t = np.linspace(0, 1, 11)
    for order in (0, 1, 2):
        n = 2 * order + 1
        assert np.abs(bernstein(n, t) @ hermite_to_bernstein(order) - hermite_values(order, t, 0)[:, 0]).max() <= 4e-15


@pytest.mark.parametrize("order", [0, 1, 2])
def test_hermite_interpolation_conditions(order: int) -> None:
    """d^j H_{2k+e}(f) = δ_jk δ_ef for j <= order: the basis of the bilinear, bicubic and biquintic patches."""
    vals = hermite_values(order, np.array([0.0, 1.0]), order)  # (2 ends, order+1, M)
    for k in range(order + 1):
        for e in (0, 1):
            for j in range(order + 1):
                for f in (0, 1):
                    assert vals[f, j, 2 * k + e] == pytest.approx(float(j == k and e == f), abs=1e-13)


def test_bernstein_in_spline_space_reproduces_bernstein(rng: np.random.Generator) -> None:
    for n, p in ((1, 1), (1, 4), (3, 3), (3, 5), (5, 7)):
        inner = np.sort(rng.uniform(0.05, 0.95, 3))
        flat = expand_knots(np.concatenate(([0.0], inner, [1.0])), np.array([p + 1, 1, 2, min(p, 3), p + 1]))
        coef = bernstein_in_spline_space(n, p, flat)
        t = rng.uniform(size=50)
        spline = collocation_matrix(flat, p, coef.shape[0], t) @ coef
        assert np.abs(spline - bernstein(n, t)).max() <= 1e-14, (n, p)
        if n == 1:  # math-spec §7.2: (1 - ξ, ξ) with the Greville abscissae
            assert np.allclose(coef[:, 1], greville(flat, p), atol=1e-16)
    with pytest.raises(ValueError):
        bernstein_in_spline_space(3, 2, np.array([0, 0, 0, 1, 1, 1.0]))


# ----------------------------------------------------------------- TV-7.1 (bilinear, B-spline boundaries)
def test_tv71_values_greville_net_and_translational_form() -> None:
    s = _build(EXAMPLES["coons_bilinear_tv71"][1]())
    x = s.derivatives(np.array([0.3]), np.array([0.6]), 0)[0, 0, 0]
    assert np.abs(x - [0.4646, 0.621, 1.0392]).max() <= 1e-12
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and "Greville" in conv.method
    patch = conv.patches[0]
    u_flat, v_flat = patch.flat_knots()
    assert np.allclose(greville(u_flat, 3), [0, 0.1, 0.4333333333333, 0.7666666666667, 1], atol=1e-12)
    assert np.allclose(greville(v_flat, 2), [0, 0.25, 0.75, 1], atol=1e-12)
    assert np.abs(patch.poles[1, 1] - [0.2175, 0.205, 0.9675]).max() <= 1e-12
    assert np.abs(patch.poles[2, 2] - [0.5883333333333, 0.6933333333333, 1.224166666667]).max() <= 1e-12
    g = np.linspace(0, 1, 9)
    uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    native = s.derivatives(uu, vv, 0)[:, 0, 0]
    assert np.abs(patch.derivatives(uu, vv, 0)[:, 0, 0] - native).max() <= 1e-15
    assert np.abs(s.translational_combination(uu, vv) - native).max() <= 1e-15
    assert np.abs(patch.derivatives(np.array([0.3]), np.array([0.6]), 0)[0, 0, 0] - x).max() <= 1e-15


def test_convex_combination_of_translational_surfaces_equals_boolean_sum(rng: np.random.Generator) -> None:
    """Ch.9's formula, evaluated on its own from the four curves, equals (7.1.4) to 1e-15 (rational too)."""
    worst = 0.0
    for _ in range(20):
        s = _random_bilinear(rng, rational=bool(rng.random() < 0.5))
        u, v = rng.uniform(size=200), rng.uniform(size=200)
        comb_ = translational_combination(s.at_u0, s.at_u1, s.at_v0, s.at_v1, u, v)
        worst = max(worst, float(np.abs(comb_ - s.derivatives(u, v, 0)[:, 0, 0]).max()))
    assert worst <= 1e-15


def test_translational_surface_is_reproduced(rng: np.random.Generator) -> None:
    """The Coons patch of a translational surface's four edges is that surface (native and converted)."""
    a = np.array([0.2, -0.1, 0.3])
    c1 = _curve(rng, a, a + [1.0, 0.1, 0.4], rational=True)
    c2 = _curve(rng, a, a + [0.1, 1.0, -0.2], rational=False)
    t = TranslationalSurface(c1, c2)
    shift = lambda c, d: BSplineCurve(c.degree, c.knots, c.mults, c.poles + d, c.weights)  # noqa: E731
    s = CoonsBilinear(at_u0=c2, at_u1=shift(c2, c1(1.0)[0] - a), at_v0=c1, at_v1=shift(c1, c2(1.0)[0] - a))
    u, v = rng.uniform(size=100), rng.uniform(size=100)
    ref = t.derivatives(u, v, 1)
    assert np.abs(s.derivatives(u, v, 1) - ref).max() <= 1e-14 * max(1.0, np.abs(ref).max())
    assert np.abs(s.to_bspline().patches[0].derivatives(u, v, 0)[:, 0, 0] - ref[:, 0, 0]).max() <= 1e-12 * s.size()


def test_bilinear_surface_reproduced_exactly(rng: np.random.Generator) -> None:
    """Linear precision: the edges of X(u,v) = bilinear(P00..P11), given as refined and elevated
    B-splines with their linear parametrization, give back X (native and converted)."""
    c = CORNERS

    def edge(a: np.ndarray, b: np.ndarray, degree: int, knots: list[float]) -> BSplineCurve:
        line = BSplineCurve.bezier(np.stack([a, b])).elevated(degree)
        return line.refined(
            expand_knots(np.array([0.0, *knots, 1.0]), np.array([degree + 1] + [1] * len(knots) + [degree + 1]))
        )

    s = CoonsBilinear(
        at_u0=edge(c["00"], c["01"], 3, [0.3, 0.6]),
        at_u1=edge(c["10"], c["11"], 2, [0.5]),
        at_v0=edge(c["00"], c["10"], 4, []),
        at_v1=edge(c["01"], c["11"], 1, [0.2, 0.4, 0.9]),
    )
    u, v = rng.uniform(size=200), rng.uniform(size=200)
    uu, vv = u[:, None], v[:, None]
    x = (1 - uu) * (1 - vv) * c["00"] + uu * (1 - vv) * c["10"] + (1 - uu) * vv * c["01"] + uu * vv * c["11"]
    assert np.abs(s.derivatives(u, v, 0)[:, 0, 0] - x).max() <= 1e-15
    assert np.abs(s.to_bspline().patches[0].derivatives(u, v, 0)[:, 0, 0] - x).max() <= 1e-14


# ----------------------------------------------------------------- conversions and the cross-check
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_crosscheck_with_step(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = _build(EXAMPLES[name][1]())
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_point_deviation <= 1e-12 * rep.size
    assert rep.max_derivative_deviation <= 1e-12
    figures = {c.name: c for c in rep.checks}
    assert figures["closed_form_boundary"].max_deviation <= 1e-15 * rep.size
    assert figures["step_roundtrip"].max_deviation <= 1e-12 * rep.size
    if s.kind in ("coons_bicubic", "coons_biquintic"):
        assert figures["closed_form_cross_boundary"].max_deviation <= 1e-14 * rep.size
    else:  # OCCT GeomFill is reported (informative), finite, and not the textbook patch here
        informative = [c for c in rep.checks if c.name.startswith("occt_geomfill")]
        assert informative and all(np.isfinite(c.max_deviation) and c.passed for c in informative)
        assert all("informative" in c.detail for c in informative)
        assert all(c.max_deviation > 1e-3 for c in informative)


@pytest.mark.parametrize("name", ["coons_bilinear_tv71", "coons_bilinear_mixed", "coons_bilinear_rational"])
def test_boundaries_interpolated_through_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = _build(EXAMPLES[name][1]())
    patch = s.to_bspline().patches[0]
    t = np.linspace(0, 1, 41)
    zero, one = np.zeros_like(t), np.ones_like(t)
    for curve, (u, v) in (
        (s.at_u0, (zero, t)),
        (s.at_u1, (one, t)),
        (s.at_v0, (t, zero)),
        (s.at_v1, (t, one)),
    ):
        assert np.abs(kernel.evaluate(patch, u, v, 0)[:, 0, 0] - curve(t)).max() <= 1e-12 * s.size()


def test_rational_boundary_takes_the_exact_common_denominator_path(rng: np.random.Generator) -> None:
    s = _build(EXAMPLES["coons_bilinear_rational"][1]())
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and "common-denominator" in conv.method
    patch = conv.patches[0]
    # at_v0 is the only rational curve: D = W0(u), u-degree = deg W0 + max(1, 3) = 6, v-degree 3 (no denominator)
    assert patch.rational and (patch.u_degree, patch.v_degree) == (6, 3)
    u, v = rng.uniform(size=400), rng.uniform(size=400)
    dev = _max_dev(s, u, v)
    assert dev[0] <= 1e-14 and max(dev[1:]) <= 1e-12, dev
    # the arc boundary is a quarter circle: |S(u, 0) - centre| = radius
    pts = s.derivatives(u, np.zeros_like(u), 0)[:, 0, 0]
    assert np.abs(np.linalg.norm(pts - [0.5, 0, -0.5], axis=-1) - np.sqrt(0.5)).max() <= 1e-15
    # W0 = W1 and V0 = V1 gives the low-degree special case (p + 1, q + 1) of math-spec §7.2
    arc = s.at_v0
    lift = lambda c, d: BSplineCurve(c.degree, c.knots, c.mults, c.poles + d, c.weights)  # noqa: E731
    side = BSplineCurve.bezier([[0, 0, 0], [0, 0.5, 0.3], [0, 1, 0]], [1.0, 1.5, 1.0])
    t = CoonsBilinear(at_u0=side, at_u1=lift(side, [1, 0, 0]), at_v0=arc, at_v1=lift(arc, [0, 1, 0]))
    p2 = t.to_bspline().patches[0]
    assert (p2.u_degree, p2.v_degree) == (3, 3) and t.to_bspline().exact
    assert max(_max_dev(t, u, v)) <= 1e-12


def test_high_degree_rational_falls_back_to_a_reported_approximation(kernel) -> None:  # type: ignore[no-untyped-def]
    """Rational degree-13 boundaries with different weights need degree 27 > 25: approximated, error reported."""
    r = np.random.default_rng(5)
    c = CORNERS
    t = np.linspace(0, 1, 14)[:, None]

    def rational(a: np.ndarray, b: np.ndarray, phase: float) -> BSplineCurve:
        poles = (1 - t) * a + t * b + 0.1 * r.normal(size=(14, 3))
        poles[0], poles[-1] = a, b
        return BSplineCurve.bezier(poles, 1.0 + 0.2 * np.sin(np.arange(14) + phase))

    line = lambda a, b: BSplineCurve.bezier(np.stack([a, b]))  # noqa: E731
    s = CoonsBilinear(
        at_u0=line(c["00"], c["01"]),
        at_u1=line(c["10"], c["11"]),
        at_v0=rational(c["00"], c["10"], 0.0),
        at_v1=rational(c["01"], c["11"], 1.0),
    )
    conv = s.to_bspline()
    assert not conv.exact and 0.0 < conv.max_error <= 1e-9 * s.size()
    assert "approximated" in conv.method and "exceeds degree 25" in conv.method
    u, v = r.uniform(size=500), r.uniform(size=500)
    measured = np.abs(s.derivatives(u, v, 0)[:, 0, 0] - conv.patches[0].derivatives(u, v, 0)[:, 0, 0]).max()
    assert measured <= 1.01 * conv.max_error
    rep = crosscheck(s, kernel, samples=11, operations_check=False)
    approx = next(ch for ch in rep.checks if ch.name == "approximation")
    assert approx.max_deviation == conv.max_error and not rep.exact and rep.passed


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), rational=st.booleans())
def test_random_boundaries_native_equals_conversion_and_affine_invariance(seed: int, rational: bool) -> None:
    r = np.random.default_rng(seed)
    s = _random_bilinear(r, rational)
    u, v = r.uniform(size=60), r.uniform(size=60)
    dev = _max_dev(s, u, v, nder=1)
    assert dev[0] <= 1e-12 and max(dev[1:]) <= 1e-9, dev
    m = r.normal(size=(3, 3)) + 2 * np.eye(3)
    b = r.normal(size=3)

    def moved(c: BSplineCurve) -> BSplineCurve:
        return BSplineCurve(c.degree, c.knots, c.mults, c.poles @ m.T + b, c.weights)

    t = CoonsBilinear(at_u0=moved(s.at_u0), at_u1=moved(s.at_u1), at_v0=moved(s.at_v0), at_v1=moved(s.at_v1))
    expect = s.derivatives(u, v, 0)[:, 0, 0] @ m.T + b
    assert np.abs(t.derivatives(u, v, 0)[:, 0, 0] - expect).max() <= 1e-12 * t.size()


def test_grid_evaluation_equals_scattered(rng: np.random.Generator) -> None:
    s = _build(EXAMPLES["coons_bicubic_tv72"][1]())
    us, vs = rng.uniform(size=7), rng.uniform(size=5)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    grid = s.derivatives_grid(us, vs, 2)
    assert np.abs(grid.reshape(35, 3, 3, 3) - s.derivatives(uu.ravel(), vv.ravel(), 2)).max() <= 1e-14


# ----------------------------------------------------------------- orientation and bad inputs
def test_reversed_boundary_is_reoriented_and_recorded() -> None:
    spec = EXAMPLES["coons_bilinear_tv71"][1]()
    ref = _build(spec)
    assert ref.reversed_on_input == () and "reversed" not in ref.to_bspline().method
    for name in ("at_u0", "at_u1", "at_v0", "at_v1"):
        flipped = dict(spec, **{name: reversed_curve(getattr(ref, name)).to_spec()})
        s = _build(flipped)
        assert s.reversed_on_input == (name,)
        assert f"boundaries reversed on input: {name}" in s.to_bspline().method
        g = np.linspace(0, 1, 6)
        uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
        assert np.abs(s.derivatives(uu, vv, 1) - ref.derivatives(uu, vv, 1)).max() <= 1e-14
    mixed = _build(EXAMPLES["coons_bilinear_mixed"][1]())
    assert mixed.reversed_on_input == ("at_u1",) and mixed.at_u1.domain() == (0.0, 1.0)


@pytest.mark.parametrize("name", ["at_u0", "at_u1", "at_v0", "at_v1"])
def test_corner_mismatch_names_the_curve(name: str) -> None:
    spec = EXAMPLES["coons_bilinear_tv71"][1]()
    spec[name] = {**spec[name], "poles": [[x + 0.05, y, z] for x, y, z in spec[name]["poles"]]}
    with pytest.raises(InvalidInput, match="does not meet the other boundaries") as info:
        _build(spec)
    assert info.value.code == "corner_mismatch" and info.value.field == (name,)


def test_corner_tolerance_and_snapping() -> None:
    spec = EXAMPLES["coons_bilinear_tv71"][1]()
    spec["at_u0"]["poles"][0] = [1e-10, 0, 0]  # within 1e-9 x size (2.27): accepted, corners snapped to the mean
    s = _build(spec)
    assert np.array_equal(s.at_u0.poles[0], s.at_v0.poles[0]) and s.at_u0.poles[0][0] == 0.5e-10
    assert s.closed_form(s.derivatives([0.0], [0.0], 0)[:, 0, 0], np.zeros(1), np.zeros(1))[0][1][0] == 0.0
    spec["at_u0"]["poles"][0] = [1e-8, 0, 0]
    with pytest.raises(InvalidInput) as info:
        _build(spec)
    assert info.value.code == "corner_mismatch" and info.value.field == ("at_u0",)


@pytest.mark.parametrize(
    ("kind", "mutate", "code", "field"),
    [
        ("coons_bilinear_tv71", lambda s: s.pop("at_v1"), "schema_missing", ("at_v1",)),
        (
            "coons_bilinear_tv71",
            lambda s: s["at_u0"]["poles"][2].__setitem__(1, float("inf")),
            "not_finite",
            ("at_u0", "poles", 2),
        ),
        ("coons_bilinear_tv71", lambda s: s["at_v0"].update(degree=0), "degree_out_of_range", ("at_v0", "degree")),
        ("coons_bicubic_tv72", lambda s: s.pop("du_at_u1"), "schema_missing", ("du_at_u1",)),
        ("coons_bicubic_tv72", lambda s: s.update(twists=[[1, 2, 3]]), "schema_list_type", ("twists", 0, 0)),
    ],
)
def test_bad_inputs(kind: str, mutate, code: str, field: tuple) -> None:  # type: ignore[no-untyped-def,type-arg]
    spec = EXAMPLES[kind][1]()
    mutate(spec)
    with pytest.raises(InvalidInput) as info:
        _build(spec)
    assert info.value.code == code and info.value.field == field, info.value


def test_spec_round_trips() -> None:
    for name in EXAMPLES:
        s = _build(EXAMPLES[name][1]())
        t = _build(s.to_spec())
        assert t.to_spec() == s.to_spec() and t.reversed_on_input == ()
        g = np.linspace(0, 1, 5)
        assert np.abs(t.derivatives(g, g[::-1], 1) - s.derivatives(g, g[::-1], 1)).max() == 0.0


# ----------------------------------------------------------------- OCCT GeomFill (informative oracle, math-spec §7.4)
def test_tv71_geomfill_stretch_figure_and_parametrization(kernel) -> None:  # type: ignore[no-untyped-def]
    from surfbridge.converters.occt.oracles.geomfill import geomfill_surface

    s = _build(EXAMPLES["coons_bilinear_tv71"][1]())
    oracles = {o.name: o for o in s.oracles()}
    assert set(oracles) == {"geomfill_stretch", "geomfill_coons"} and all(o.informative for o in oracles.values())
    stretch = geomfill_surface(oracles["geomfill_stretch"].geometry)
    u, v = np.array([0.3]), np.array([0.6])
    expect = np.array([0.4608133333333, 0.6255333333333, 1.0092])  # TV-7.1: the Stretch-style net
    assert np.abs(stretch.derivatives(u, v, 0)[0, 0, 0] - expect).max() <= 1e-12
    x = s.derivatives(u, v, 0)[:, 0, 0]
    d = kernel.oracle(oracles["geomfill_stretch"].geometry, u, v, x)
    assert d[0] == pytest.approx(np.linalg.norm(x[0] - expect), abs=1e-12)  # ~0.0306
    # OCCT's surface has the patch's parametrization: its edges are the four curves
    t = np.linspace(0, 1, 21)
    for style in ("geomfill_stretch", "geomfill_coons"):
        g = geomfill_surface(oracles[style].geometry)
        for curve, (a, b) in (
            (s.at_u0, (0 * t, t)),
            (s.at_u1, (0 * t + 1, t)),
            (s.at_v0, (t, 0 * t)),
            (s.at_v1, (t, 0 * t + 1)),
        ):
            assert np.abs(g.derivatives(a, b, 0)[:, 0, 0] - curve(t)).max() <= 1e-14
    proj = kernel.oracle({**oracles["geomfill_stretch"].geometry, "measure": "projection"}, u, v, x)
    assert 0.0 < proj[0] <= d[0] + 1e-12


def _f_blended(s: CoonsBilinear) -> BlendingData:
    """The Boolean sum with F0, F1 in place of 1 - t, t and no derivative data (OCCT's Coons style)."""
    d = s.data()
    zero = lambda c: BSplineCurve(c.degree, c.knots, c.mults, 0.0 * c.poles)  # noqa: E731
    k = np.zeros((4, 4, 3))
    k[:2, :2] = d.corners
    return BlendingData(1, d.u_curves + tuple(map(zero, d.u_curves)), d.v_curves + tuple(map(zero, d.v_curves)), k)


def test_geomfill_styles_match_where_math_spec_says(kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    """Bézier boundaries (>= 4 poles, any degrees): Stretch = the bilinear patch; Coons style = the F0/F1 blend."""
    worst_stretch = worst_coons = 0.0
    for _ in range(5):
        s = _random_bilinear(rng, bezier=True)
        o = {x.name: x.geometry for x in s.oracles()}
        u, v = rng.uniform(size=100), rng.uniform(size=100)
        worst_stretch = max(
            worst_stretch, float(kernel.oracle(o["geomfill_stretch"], u, v, s.derivatives(u, v, 0)[:, 0, 0]).max())
        )
        f_pts = boolean_sum(_f_blended(s), u, v, 0)[:, 0, 0]
        worst_coons = max(worst_coons, float(kernel.oracle(o["geomfill_coons"], u, v, f_pts).max()))
        assert kernel.oracle(o["geomfill_coons"], u, v, s.derivatives(u, v, 0)[:, 0, 0]).max() > 1e-3
    assert worst_stretch <= 1e-14 and worst_coons <= 1e-14


def test_geomfill_stretch_on_uniform_clamped_knots(kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    """Uniform clamped knots: Stretch = bilinear for degree 1 only (Greville of degree >= 2 is not index-uniform;
    math-spec §7.4's 'or uniform clamped knots' holds for degree 1)."""
    c = CORNERS

    def uniform(a: np.ndarray, b: np.ndarray, p: int, spans: int) -> BSplineCurve:
        n = p + spans
        t = np.linspace(0, 1, n)[:, None]
        poles = (1 - t) * a + t * b + rng.normal(scale=0.2, size=(n, 3))
        poles[0], poles[-1] = a, b
        return BSplineCurve(p, np.linspace(0, 1, spans + 1), np.array([p + 1] + [1] * (spans - 1) + [p + 1]), poles)

    figures = {}
    for p in (1, 2, 3):
        s = CoonsBilinear(
            at_u0=uniform(c["00"], c["01"], p, 3),
            at_u1=uniform(c["10"], c["11"], p, 3),
            at_v0=uniform(c["00"], c["10"], p, 4),
            at_v1=uniform(c["01"], c["11"], p, 4),
        )
        u, v = rng.uniform(size=100), rng.uniform(size=100)
        geo = next(o.geometry for o in s.oracles() if o.name == "geomfill_stretch")
        figures[p] = float(kernel.oracle(geo, u, v, s.derivatives(u, v, 0)[:, 0, 0]).max())
    assert figures[1] <= 1e-14 and figures[2] > 1e-3 and figures[3] > 1e-3, figures


# ----------------------------------------------------------------- bicubic Coons
def test_tv72_values() -> None:
    s = _build(EXAMPLES["coons_bicubic_tv72"][1]())
    assert isinstance(s, CoonsBicubic)
    u, v = np.array([0.3]), np.array([0.6])
    assert np.abs(s.derivatives(u, v, 0)[0, 0, 0] - [0.3, 0.6, -0.004464]).max() <= 1e-12
    k = s.data().corners
    assert np.allclose(k[2, 0], [1, 0, 1.6], atol=1e-13)  # 00_u
    assert np.allclose(k[0, 2], [0, 1, 0.4], atol=1e-13)  # 00_v
    assert np.allclose(k[2, 2], [0, 0, -9.6], atol=1e-13)  # 00_uv
    d = s.data()
    hu, hv = hermite_values(1, u, 0)[:, 0], hermite_values(1, v, 0)[:, 0]
    p1 = sum(hu[0, m] * d.u_curves[m](v)[0] for m in range(4))
    p2 = sum(hv[0, m] * d.v_curves[m](u)[0] for m in range(4))
    assert np.abs(p1 - [0.3, 0.6, -0.1018368]).max() <= 1e-12
    assert np.abs(p2 - [0.3, 0.6, -0.0984672]).max() <= 1e-12
    m_net = hermite_to_bernstein(1) @ k[..., 2] @ hermite_to_bernstein(1).T
    assert m_net[1, 1] == pytest.approx(-0.4, abs=1e-13)  # M_11 z (x, y = 1/3)
    patch = s.to_bspline().patches[0]
    assert (patch.u_degree, patch.v_degree) == (4, 4)
    assert np.abs(patch.poles[2, 2] - [0.5, 0.5, 1.066666666667]).max() <= 1e-12
    assert np.abs(patch.poles[1, 3] - [0.25, 0.75, -0.5]).max() <= 1e-12
    assert np.abs(patch.derivatives(u, v, 0)[0, 0, 0] - [0.3, 0.6, -0.004464]).max() <= 1e-12
    f = BSplineSurface(4, 4, [0, 1], [5, 5], [0, 1], [5, 5], _tv72_net())
    assert np.abs(f.derivatives(u, v, 0)[0, 0, 0] - [0.3, 0.6, -0.102006144]).max() <= 1e-12


def _tv72_net() -> np.ndarray:
    i, j = np.meshgrid(np.arange(5), np.arange(5), indexing="ij")
    return np.stack([i / 4, j / 4, 0.1 * i**2 - 0.2 * j + 0.3 * ((i + j) % 2)], axis=-1)


def _boundary_data(f: BSplineSurface) -> dict:  # type: ignore[type-arg]
    """coons_bicubic fields of a clamped B-spline surface f on [0, 1]²: its edges, cross derivatives, twists."""
    p, q = f.u_degree, f.v_degree
    u_flat, v_flat = f.flat_knots()
    poles = f.poles
    nu, nv = f.shape

    def curve(knots: np.ndarray, mults: np.ndarray, deg: int, pts: np.ndarray) -> dict:  # type: ignore[type-arg]
        return BSplineCurve(deg, knots, mults, pts).to_spec()

    du0 = p / (u_flat[p + 1] - u_flat[1]) * (poles[1] - poles[0])
    du1 = p / (u_flat[nu + p - 1] - u_flat[nu - 1]) * (poles[nu - 1] - poles[nu - 2])
    dv0 = q / (v_flat[q + 1] - v_flat[1]) * (poles[:, 1] - poles[:, 0])
    dv1 = q / (v_flat[nv + q - 1] - v_flat[nv - 1]) * (poles[:, nv - 1] - poles[:, nv - 2])
    e = np.array([0.0, 1.0])
    twists = f.derivatives(np.repeat(e, 2), np.tile(e, 2), 2)[:, 1, 1].reshape(2, 2, 3)
    return {
        "kind": "coons_bicubic",
        "at_u0": curve(f.v_knots, f.v_mults, q, poles[0]),
        "at_u1": curve(f.v_knots, f.v_mults, q, poles[-1]),
        "at_v0": curve(f.u_knots, f.u_mults, p, poles[:, 0]),
        "at_v1": curve(f.u_knots, f.u_mults, p, poles[:, -1]),
        "du_at_u0": curve(f.v_knots, f.v_mults, q, du0),
        "du_at_u1": curve(f.v_knots, f.v_mults, q, du1),
        "dv_at_v0": curve(f.u_knots, f.u_mults, p, dv0),
        "dv_at_v1": curve(f.u_knots, f.u_mults, p, dv1),
        "twists": twists.tolist(),
    }


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), p=st.integers(1, 3), q=st.integers(1, 3), v_spans=st.integers(1, 3))
def test_bicubic_precision(seed: int, p: int, q: int, v_spans: int) -> None:
    """f of degree <= 3 along u (one span) and a B-spline of degree <= 3 along v: its own data give back f."""
    r = np.random.default_rng(seed)
    v_inner = np.sort(r.uniform(0.1, 0.9, v_spans - 1))
    v_knots = np.concatenate(([0.0], v_inner, [1.0]))
    v_mults = np.array([q + 1] + [int(r.integers(1, q + 1)) for _ in v_inner] + [q + 1])
    nv = int(v_mults.sum()) - q - 1
    i, j = np.meshgrid(np.arange(p + 1), np.arange(nv), indexing="ij")
    poles = np.stack([i / p, j / max(nv - 1, 1), 0 * i], -1) + r.normal(scale=0.3, size=(p + 1, nv, 3))
    f = BSplineSurface(p, q, [0, 1], [p + 1, p + 1], v_knots, v_mults, poles)
    s = spec_build(CoonsBicubic, _boundary_data(f))
    u, v = r.uniform(size=80), r.uniform(size=80)
    ref = f.derivatives(u, v, 2)
    scale = max(1.0, np.abs(ref).max())
    assert np.abs(s.derivatives(u, v, 2) - ref).max() <= 1e-12 * scale
    assert np.abs(s.to_bspline().patches[0].derivatives(u, v, 2) - ref).max() <= 1e-12 * scale


def test_bicubic_precision_random_bicubic_bezier(kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    f_net = (
        rng.normal(size=(4, 4, 3))
        + np.stack(np.meshgrid(np.arange(4), np.arange(4), [0], indexing="ij"), -1)[..., 0, :]
    )
    s = spec_build(CoonsBicubic, bezier_boundary_data(f_net))
    f = BSplineSurface(3, 3, [0, 1], [4, 4], [0, 1], [4, 4], f_net)
    g = np.linspace(0, 1, 13)
    uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    ref = f.derivatives(uu, vv, 2)
    assert np.abs(s.derivatives(uu, vv, 2) - ref).max() <= 1e-12 * np.abs(ref).max()
    patch = s.to_bspline().patches[0]
    assert (patch.u_degree, patch.v_degree) == (3, 3) and np.abs(patch.poles - f_net).max() <= 1e-13
    assert np.abs(
        kernel.evaluate(patch, uu, vv, 1) - ref[:, :2, :2] * np.array([[1, 1], [1, 0]])[None, :, :, None]
    ).max() <= (1e-12 * np.abs(ref).max())


def test_cross_boundary_derivatives_interpolated(kernel) -> None:  # type: ignore[no-untyped-def]
    """S_u(0, v) = du_at_u0(v), ... on all four edges: native, numpy on the conversion, OCCT on the conversion."""
    s = _build(EXAMPLES["coons_bicubic_tv72"][1]())
    assert isinstance(s, CoonsBicubic)
    patch = s.to_bspline().patches[0]
    t = np.linspace(0, 1, 31)
    zero, one = np.zeros_like(t), np.ones_like(t)
    cases = (
        (s.du_at_u0, zero, t, (1, 0)),
        (s.du_at_u1, one, t, (1, 0)),
        (s.dv_at_v0, t, zero, (0, 1)),
        (s.dv_at_v1, t, one, (0, 1)),
    )
    ref_scale = max(np.abs(c.poles).max() for c, *_ in cases)
    for curve, u, v, (k, l) in cases:
        want = curve(t)
        for got in (s.derivatives(u, v, 1), patch.derivatives(u, v, 1), kernel.evaluate(patch, u, v, 1)):
            assert np.abs(got[:, k, l] - want).max() <= 1e-12 * ref_scale


def test_bicubic_with_a_rational_boundary(kernel) -> None:  # type: ignore[no-untyped-def]
    """TV-7.2's data with at_v0 replaced by a rational quartic keeping its ends and end tangents."""
    spec = EXAMPLES["coons_bicubic_tv72"][1]()
    ref = _build(spec)
    a, b = ref.at_v0(0.0)[0], ref.at_v0(1.0)[0]
    t0, t1 = ref.at_v0.derivatives(np.array([0.0, 1.0]), 1)[:, 1]
    w = [1.0, 2.0, 0.5, 2.0, 1.0]  # rational Bézier: C'(0) = 4 (w1/w0)(P1 - P0)
    poles = [a, a + t0 / 8, [0.5, 0.1, 0.4], b - t1 / 8, b]
    spec["at_v0"] = {"kind": "bezier_curve", "poles": np.asarray(poles).tolist(), "weights": w}
    s = spec_build(CoonsBicubic, spec)
    conv = s.to_bspline()
    assert conv.exact and "common-denominator" in conv.method
    rep = crosscheck(s, kernel, samples=15)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    figures = {c.name: c.max_deviation for c in rep.checks}
    assert figures["closed_form_boundary"] <= 1e-14 and figures["closed_form_cross_boundary"] <= 1e-12
    u = np.linspace(0, 1, 11)
    dv = conv.patches[0].derivatives(u, np.zeros_like(u), 1)[:, 0, 1]
    assert np.abs(dv - s.dv_at_v0(u)).max() <= 1e-11


def test_biquintic_precision_with_the_same_engine() -> None:
    """Order 2 of the engine (what a coons_biquintic would use): a biquintic f is reproduced from its
    boundary data up to second cross derivatives, natively and by boolean_sum_patch."""
    r = np.random.default_rng(7)
    m = n = 5
    net = r.normal(size=(m + 1, n + 1, 3))

    def bez(p: np.ndarray) -> BSplineCurve:
        return BSplineCurve.bezier(p)

    def fall(d: int, k: int) -> float:
        return factorial(d) / factorial(d - k)

    u_curves, v_curves = [], []
    for k in range(3):
        for e in (0, 1):
            diff_u = np.diff(net, n=k, axis=0) * fall(m, k)
            diff_v = np.diff(net, n=k, axis=1) * fall(n, k)
            u_curves.append(bez(diff_u[0] if e == 0 else diff_u[-1]))
            v_curves.append(bez(diff_v[:, 0] if e == 0 else diff_v[:, -1]))
    names_u = [f"u{i}" for i in range(6)]
    names_v = [f"v{i}" for i in range(6)]
    k_mat = corner_matrix(2, u_curves, v_curves, names_u, names_v, 1.0)
    data = BlendingData(2, tuple(u_curves), tuple(v_curves), k_mat)
    f = BSplineSurface(m, n, [0, 1], [6, 6], [0, 1], [6, 6], net)
    u, v = r.uniform(size=60), r.uniform(size=60)
    ref = f.derivatives(u, v, 2)
    assert np.abs(boolean_sum(data, u, v, 2) - ref).max() <= 1e-11 * np.abs(ref).max()
    patch = boolean_sum_patch(data)
    assert (patch.u_degree, patch.v_degree) == (5, 5) and np.abs(patch.poles - net).max() <= 1e-12
    assert k_mat.shape == (6, 6, 3)  # the quintic Hermite basis has 6 functions


@pytest.mark.parametrize(
    ("mutate", "code", "field"),
    [
        # S_u(0, 0) must be at_v0'(0): move du_at_u0's first pole
        (lambda s: s["du_at_u0"]["poles"][0].__setitem__(2, 9.0), "inconsistent_cross_derivative", ("du_at_u0",)),
        # S_v(1, 1) must be at_u1'(1): move dv_at_v1's last pole
        (lambda s: s["dv_at_v1"]["poles"][-1].__setitem__(0, 9.0), "inconsistent_cross_derivative", ("dv_at_v1",)),
        # a given twist that differs from the one the curves imply
        (lambda s: s["twists"][1][0].__setitem__(2, 5.0), "inconsistent_twist", ("twists", 1, 0)),
        # d/du dv_at_v0 at u = 0 differs from d/dv du_at_u0 at v = 0 (no twists given)
        (
            lambda s: (s.pop("twists"), s["dv_at_v0"]["poles"][1].__setitem__(2, 3.0)),
            "inconsistent_twist",
            ("twists", 0, 0),
        ),
    ],
)
def test_bicubic_consistency_rules(mutate, code: str, field: tuple) -> None:  # type: ignore[no-untyped-def,type-arg]
    spec = EXAMPLES["coons_bicubic_tv72"][1]()
    mutate(spec)
    with pytest.raises(InvalidInput) as info:
        spec_build(CoonsBicubic, spec)
    assert info.value.code == code and info.value.field == field, info.value


def test_bicubic_without_twists_and_reversed_boundary() -> None:
    spec = EXAMPLES["coons_bicubic_tv72"][1]()
    ref = spec_build(CoonsBicubic, spec)
    spec.pop("twists")
    s = spec_build(CoonsBicubic, spec)
    assert s.twists is None and np.abs(s.data().corners - ref.data().corners).max() <= 1e-13
    # at_u1 and its derivative curve given backwards: both are reversed, the patch is unchanged
    spec["at_u1"] = reversed_curve(ref.at_u1).to_spec()
    spec["du_at_u1"] = reversed_curve(ref.du_at_u1).to_spec()
    t = spec_build(CoonsBicubic, spec)
    assert t.reversed_on_input == ("at_u1",)
    g = np.linspace(0, 1, 7)
    assert np.abs(t.derivatives(g, g[::-1], 2) - ref.derivatives(g, g[::-1], 2)).max() <= 1e-13


def test_degenerate_boundary_is_allowed(kernel) -> None:  # type: ignore[no-untyped-def]
    """A boundary collapsed to a point (math-spec §7.5): a triangle-like patch, converted and checked."""
    apex = [0.5, 1.0, 0.8]
    spec = {
        "kind": "coons_bilinear",
        "at_v0": {"kind": "bezier_curve", "poles": [[0, 0, 0], [0.5, -0.2, 0.3], [1, 0, 0]]},
        "at_v1": {"kind": "bezier_curve", "poles": [apex, apex]},
        "at_u0": {"kind": "bezier_curve", "poles": [[0, 0, 0], [0.1, 0.5, 0.6], apex]},
        "at_u1": {"kind": "bezier_curve", "poles": [[1, 0, 0], [0.9, 0.6, 0.5], apex]},
    }
    s = spec_build(CoonsBilinear, spec)
    t = np.linspace(0, 1, 9)
    assert np.abs(s.derivatives(t, np.ones_like(t), 0)[:, 0, 0] - apex).max() <= 1e-15
    rep = crosscheck(s, kernel, samples=15, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.max_point_deviation <= 1e-12 * rep.size


def test_knots_of_one_direction_must_coincide_or_be_apart() -> None:
    spec = EXAMPLES["coons_bilinear_tv71"][1]()
    spec["at_v1"] = {**spec["at_v1"], "knot_vector": [0, 0, 0, 0, 0.3 + 1e-10, 1, 1, 1, 1]}
    with pytest.raises(InvalidInput) as info:
        _build(spec)
    assert info.value.code == "knots_too_close" and info.value.field == ("at_v1", "knots", 1)
    spec["at_v1"]["knot_vector"][4] = 0.3 + 1e-15  # a rounding apart: the same knot
    s = _build(spec)
    assert s.at_v1.knots[1] == s.at_v0.knots[1] == 0.3
