"""Iso-parametric curves (Ch.9 §2(1), §3(3)): control curves, knot insertion, multi-patch pieces, OCCT's
UIso / VIso pole for pole, STEP / IGES round trips of the curves."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge import build
from surfbridge.converters.constructions.coons import EXAMPLES as COONS_EXAMPLES
from surfbridge.converters.constructions.coons import CoonsBilinear, CoonsBiquintic
from surfbridge.converters.core.basis import bernstein
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.surface import Conversion, Surface
from surfbridge.converters.examples import EXAMPLES, example
from surfbridge.converters.ops.isocurve import (
    control_curve_poles,
    curve_pole_deviation,
    isocurve,
    isocurve_pieces,
    isocurve_report,
    patch_isocurve,
)
from tests.conftest import random_nurbs

from .conftest import spec_build

ALL_EXAMPLES = sorted(set(EXAMPLES) | {"coons_biquintic_from_surface"})


@pytest.fixture(scope="module")
def occt_curves():  # type: ignore[no-untyped-def]
    """The OCCT side of the iso-curve report (``converters.occt.curves`` satisfies ``CurveKernel``)."""
    from surfbridge.converters.occt import curves

    return curves


def _build(name: str):  # type: ignore[no-untyped-def]
    if name == "coons_biquintic_from_surface":  # not yet registered in converters.kinds
        return spec_build(CoonsBiquintic, COONS_EXAMPLES[name][1]())
    return build(example(name))


# ----------------------------------------------------------------- the text's control curves
def test_control_curves_are_the_bernstein_sums_of_the_columns(rng: np.random.Generator) -> None:
    """Q_j(c) = Σ_i P_ij B_i^m(c) (de Casteljau on each column) and R_i(c) = Σ_j P_ij B_j^n(c), homogeneous."""
    m, n = 4, 3
    net = rng.normal(size=(m + 1, n + 1, 4))
    c = 0.37
    q = control_curve_poles(net, "u", c)
    r = control_curve_poles(net, "v", c)
    assert q.shape == (n + 1, 4) and r.shape == (m + 1, 4)
    assert np.abs(q - np.einsum("i,ijc->jc", bernstein(m, np.array([c]))[0], net)).max() <= 1e-15
    assert np.abs(r - np.einsum("j,ijc->ic", bernstein(n, np.array([c]))[0], net)).max() <= 1e-15


def test_bezier_isocurve_is_the_surface_line_rational(rng: np.random.Generator) -> None:
    poles = rng.normal(size=(4, 6, 3))
    weights = rng.uniform(0.3, 3.0, (4, 6))
    s = BezierSurface(poles, weights)
    for direction, at in (("u", 0.0), ("u", 0.61), ("v", 0.25), ("v", 1.0)):
        curves, meta = isocurve(s, direction, at)
        assert len(curves) == 1 and curves[0].rational and "de Casteljau" in meta["method"]
        c = curves[0]
        assert c.degree == (5 if direction == "u" else 3) and c.domain() == (0.0, 1.0)
        t = np.linspace(0, 1, 41)
        fixed = np.full_like(t, at)
        uu, vv = (fixed, t) if direction == "u" else (t, fixed)
        assert np.abs(c(t) - s.derivatives(uu, vv, 0)[:, 0, 0]).max() <= 1e-14
        assert meta["native_max_deviation"] <= 1e-14 and meta["exact"] and meta["pieces"][0]["range"] == [0.0, 1.0]
    # the TV-1.4 net: S(0.37, 0.61) = (1.11, 1.22, 0.0372424) lies on both iso-curves through it
    tv = spec_build(BezierSurface, example("twist_net"))
    cu, _ = isocurve(tv, "u", 0.37)
    cv, _ = isocurve(tv, "v", 0.61)
    expect = [1.11, 1.22, 0.0372424]
    assert np.abs(cu[0](0.61)[0] - expect).max() <= 1e-12 and np.abs(cv[0](0.37)[0] - expect).max() <= 1e-12


# ----------------------------------------------------------------- knot insertion on B-spline patches
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), p=st.integers(1, 5), q=st.integers(1, 5), direction=st.sampled_from("uv"))
def test_knot_insertion_isocurve_equals_the_surface(seed: int, p: int, q: int, direction: str) -> None:
    """For random (rational, repeated-knot) NURBS and c anywhere in the domain, including the knots."""
    r = np.random.default_rng(seed)
    s = random_nurbs(r, p, q, rational=bool(r.random() < 0.7))
    axis = 0 if direction == "u" else 1
    knots = s.u_knots if axis == 0 else s.v_knots
    for at in (float(r.uniform()), float(r.choice(knots))):
        c = patch_isocurve(s, direction, at)
        assert c.degree == (q if axis == 0 else p) and c.rational == s.rational
        t = np.concatenate([r.uniform(size=40), s.v_knots if axis == 0 else s.u_knots])
        fixed = np.full_like(t, at)
        uu, vv = (fixed, t) if axis == 0 else (t, fixed)
        ref = s.derivatives(uu, vv, 0)[:, 0, 0]
        assert np.abs(c(t) - ref).max() <= 1e-13 * max(1.0, np.abs(ref).max())


def test_patch_isocurves_equal_occt_uiso_viso_pole_for_pole(rng: np.random.Generator, occt_curves) -> None:  # type: ignore[no-untyped-def]
    worst = 0.0
    for _ in range(12):
        s = random_nurbs(rng, int(rng.integers(1, 5)), int(rng.integers(1, 5)), rational=bool(rng.random() < 0.6))
        for direction in "uv":
            at = float(rng.uniform())
            ours, theirs = patch_isocurve(s, direction, at), occt_curves.iso_curve(s, direction, at)
            worst = max(worst, curve_pole_deviation(ours, theirs))
            t = rng.uniform(size=20)
            pts = occt_curves.evaluate_iso_curve(s, direction, at, t)
            worst = max(worst, float(np.abs(ours(t) - pts).max()))
    assert worst <= 1e-14


def test_periodic_direction_is_unrolled_like_occt(occt_curves) -> None:  # type: ignore[no-untyped-def]
    s = build(example("periodic_tube"))
    ours = patch_isocurve(s, "v", 0.3)  # runs along the periodic u
    theirs = occt_curves.iso_curve(s, "v", 0.3)  # OCCT's periodic VIso, read through SetNotPeriodic
    assert ours.knots.size == theirs.knots.size == 9 and ours.mults[0] == 4  # unrolled, then clamped to [0, 8]
    assert curve_pole_deviation(ours, theirs) == 0.0
    curves, meta = isocurve(s, "v", 0.3)
    c = curves[0]
    assert c.domain() == (0.0, 8.0) and c.mults[0] == c.mults[-1] == 4  # the returned curve is clamped
    assert meta["native_max_deviation"] <= 1e-15 * s.size() * 10
    # at is wrapped on a periodic direction, as the evaluator does
    a, _ = isocurve(s, "u", 2.5)
    b, _ = isocurve(s, "u", 2.5 + 8.0)
    t = np.linspace(0, 1, 9)
    assert np.abs(a[0](t) - b[0](t)).max() <= 1e-14


# ----------------------------------------------------------------- every kind, multi-patch conversions, OCCT
@pytest.mark.parametrize("name", ALL_EXAMPLES)
def test_every_example_isocurves_match_native_and_occt(name: str, occt_curves) -> None:  # type: ignore[no-untyped-def]
    s = _build(name)
    if not s.tensor_domain or s.kind == "curved_knot":
        # a triangle's iso-lines are not lines of its rectangle; a curved-knot patch is fitted in straightened
        # parameters, so its iso-lines are not the patch's (both refused, naming the surface)
        with pytest.raises(InvalidInput) as info:
            isocurve(s, "u", float(np.mean(s.domain()[0])))
        assert info.value.code in ("not_a_tensor_domain", "unsupported_param_map") and info.value.field == ("surface",)
        return
    (u0, u1), (v0, v1) = s.domain()
    ku, kv = s.knot_lines()
    inner_u = ku[(ku > u0) & (ku < u1)]
    inner_v = kv[(kv > v0) & (kv < v1)]
    cases = [("u", u0), ("u", u0 + 0.37 * (u1 - u0)), ("u", u1), ("v", v0), ("v", v0 + 0.61 * (v1 - v0)), ("v", v1)]
    cases += [("u", float(inner_u[0]))] if inner_u.size else []
    cases += [("v", float(inner_v[-1]))] if inner_v.size else []
    for direction, at in cases:
        rep = isocurve_report(s, direction, at, occt_curves, samples=33)
        assert rep["passed"], (direction, at, rep["native"], rep["occt"])
        assert rep["native"]["max_deviation"] <= 1e-13 * rep["size"] + rep["conversion_max_error"]
        assert rep["occt"]["max_pole_deviation"] <= 1e-13 * rep["size"]
        assert rep["occt"]["max_sample_deviation"] <= 1e-13 * rep["size"]
        assert rep["occt"]["algorithm"] == (
            "Geom_BSplineSurface::UIso" if direction == "u" else "Geom_BSplineSurface::VIso"
        )
        # the pieces tile the running domain in order, and the curves are JSON bspline_curve objects
        lo, hi = (v0, v1) if direction == "u" else (u0, u1)
        ranges = [p["range"] for p in rep["pieces"]]
        assert ranges[0][0] == lo and ranges[-1][1] == hi
        assert all(a[1] == b[0] for a, b in zip(ranges, ranges[1:], strict=False))
        assert len(rep["curves"]) == len(ranges) and all(c["kind"] == "bspline_curve" for c in rep["curves"])


def test_multi_patch_pieces_and_parameter_ranges() -> None:
    """Octant sphere (4 x 2 patches over [0,1]²): a line of fixed u crosses 2 patches, of fixed v 4; a fixed value
    on a patch boundary belongs to the patch above it (the parameter map's rule)."""
    s = build(example("sphere_octants"))
    pieces = isocurve_pieces(s, "v", 0.3)
    assert [p.range for p in pieces] == [(0.0, 0.25), (0.25, 0.5), (0.5, 0.75), (0.75, 1.0)]
    assert all(p.patch_range == (0.0, 1.0) for p in pieces)
    assert len({p.patch for p in pieces}) == 4 and all(p.patch_at == pytest.approx(0.6) for p in pieces)
    on_break = isocurve_pieces(s, "u", 0.5)
    assert [p.range for p in on_break] == [(0.0, 0.5), (0.5, 1.0)] and all(p.patch_at == 0.0 for p in on_break)
    curves, meta = isocurve(s, "v", 0.3)
    radius, center = s.to_spec()["radius"], np.array(s.to_spec()["center"])
    for c, p in zip(curves, meta["pieces"], strict=True):
        assert c.domain() == tuple(p["range"])
        t = np.linspace(*c.domain(), 17)
        assert np.abs(np.linalg.norm(c(t) - center, axis=-1) - radius).max() <= 1e-14 * radius  # on the sphere


def test_isocurve_of_an_approximate_conversion_reports_it() -> None:
    """Rational degree-13 Coons boundaries (approximated, test_coons): the curve is the approximation's, and
    its native deviation is bounded by the conversion's measured error."""
    r = np.random.default_rng(5)
    t = np.linspace(0, 1, 14)[:, None]
    corners = {"00": np.zeros(3), "10": np.array([1.0, 0, 0.2]), "01": np.array([0.0, 1, 0.1]), "11": np.ones(3)}

    def rational(a: np.ndarray, b: np.ndarray, phase: float) -> BSplineCurve:
        poles = (1 - t) * a + t * b + 0.1 * r.normal(size=(14, 3))
        poles[0], poles[-1] = a, b
        return BSplineCurve.bezier(poles, 1.0 + 0.2 * np.sin(np.arange(14) + phase))

    line = lambda a, b: BSplineCurve.bezier(np.stack([a, b]))  # noqa: E731
    s = CoonsBilinear(
        at_u0=line(corners["00"], corners["01"]),
        at_u1=line(corners["10"], corners["11"]),
        at_v0=rational(corners["00"], corners["10"], 0.0),
        at_v1=rational(corners["01"], corners["11"], 1.0),
    )
    _, meta = isocurve(s, "u", 0.4)
    assert not meta["exact"] and meta["conversion_max_error"] > 0.0
    assert meta["native_max_deviation"] <= 1.01 * meta["conversion_max_error"]


# ----------------------------------------------------------------- validation
@pytest.mark.parametrize(
    ("direction", "at", "code", "field"),
    [
        ("u", 1.5, "out_of_domain", ("at",)),
        ("v", -0.01, "out_of_domain", ("at",)),
        ("w", 0.5, "bad_direction", ("direction",)),
        ("u", float("nan"), "not_finite", ("at",)),
        ("u", "0.5", "bad_type", ("at",)),
        ("v", True, "bad_type", ("at",)),
    ],
)
def test_bad_requests(direction: str, at: object, code: str, field: tuple) -> None:  # type: ignore[type-arg]
    for name in ("coons_bilinear_tv71", "sphere_octants", "bilinear_saddle"):
        with pytest.raises(InvalidInput) as info:
            isocurve(build(example(name)), direction, at)  # type: ignore[arg-type]
        assert info.value.code == code and info.value.field == field, info.value


def test_report_validates_samples(occt_curves) -> None:  # type: ignore[no-untyped-def]
    s = build(example("nurbs_wave"))
    for bad in (1, 5000, 2.5):
        with pytest.raises(InvalidInput) as info:
            isocurve_report(s, "u", 0.5, occt_curves, samples=bad)  # type: ignore[arg-type]
        assert info.value.code == "samples_out_of_range" and info.value.field == ("samples",)
    rep = isocurve_report(s, "u", 0.5, occt_curves)
    assert rep["native"]["samples"] >= 65 and rep["occt"]["occt_version"].count(".") == 2


def test_occt_iso_curve_validates(occt_curves) -> None:  # type: ignore[no-untyped-def]
    s = build(example("nurbs_wave"))
    with pytest.raises(InvalidInput) as info:
        occt_curves.iso_curve(s, "u", 2.0)
    assert info.value.code == "out_of_domain"
    with pytest.raises(InvalidInput) as info:
        occt_curves.iso_curve(s, "x", 0.5)
    assert info.value.code == "bad_direction"


# ----------------------------------------------------------------- curves through STEP and IGES
@pytest.mark.parametrize("fmt", ["step", "iges"])
def test_isocurves_round_trip_through_step_and_iges(fmt: str, occt_curves) -> None:  # type: ignore[no-untyped-def]
    curves = []
    for name, direction, at in (
        ("sphere_octants", "v", 0.3),  # four rational quadratic arcs
        ("nurbs_wave", "u", 0.37),
        ("coons_bilinear_mixed", "v", 0.8),
        ("periodic_tube", "v", 0.5),
    ):
        curves += isocurve(build(example(name)), direction, at)[0]
    data = occt_curves.write_curves_step(curves) if fmt == "step" else occt_curves.write_curves_iges(curves)
    assert data.startswith(b"ISO-10303-21") if fmt == "step" else data[72:73] == b"S"
    back = occt_curves.read_curves_step(data) if fmt == "step" else occt_curves.read_curves_iges(data)
    assert len(back) == len(curves)
    worst = 0.0
    for a, b in zip(curves, back, strict=True):
        assert b.domain() == pytest.approx(a.domain(), abs=1e-15) and b.rational == a.rational
        t = np.linspace(*a.domain(), 23)
        worst = max(worst, float(np.abs(a(t) - b(t)).max()), curve_pole_deviation(a, b))
    assert worst <= 1e-15
    # OCCT's own evaluation of a written curve agrees with numpy
    t = np.linspace(*curves[0].domain(), 11)
    assert np.abs(occt_curves.evaluate_curve(curves[0], t, 2) - curves[0].derivatives(t, 2)).max() <= 1e-12


def test_degenerate_and_bad_curves_are_refused_before_occt(occt_curves) -> None:  # type: ignore[no-untyped-def]
    pole_line, _ = isocurve(build(example("sphere_octant")), "u", 1.0)  # the octant's collapsed row
    assert np.ptp(pole_line[0].poles, axis=0).max() == 0.0
    with pytest.raises(InvalidInput) as info:
        occt_curves.make_edges(pole_line)
    assert info.value.code == "degenerate_curve" and info.value.field == ("curves", 0)
    with pytest.raises(InvalidInput) as info:
        occt_curves.write_curves_step([])
    assert info.value.code == "no_curves"
    with pytest.raises(InvalidInput) as info:
        occt_curves.read_curves_step(b"ISO-10303-21;\nnot a step file\n")
    assert info.value.code == "bad_file"


class _Mapped(Surface):
    """S(u, v) = patch(g(u), v) on [0, 1]²: a construction whose conversion is the patch with param map g."""

    kind = "mapped_test"

    def __init__(self, patch: BSplineSurface, g, dg) -> None:  # type: ignore[no-untyped-def]
        self.patch, self.g, self.dg = patch, g, dg

    def domain(self):  # type: ignore[no-untyped-def]
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u, v, nder):  # type: ignore[no-untyped-def]
        assert nder <= 1  # the chain rule below is first order (the iso-curve checks use points)
        d = self.patch.derivatives(self.g(np.asarray(u, float)), v, nder)
        if nder == 1:
            d[:, 1, 0] *= self.dg(np.asarray(u, float))[:, None]
        return d

    def to_bspline(self) -> Conversion:
        def pmap(u, v):  # type: ignore[no-untyped-def]
            u = np.asarray(u, float)
            return np.zeros(u.shape, dtype=np.int64), self.g(u), np.asarray(v, float)

        return Conversion((self.patch,), True, 0.0, pmap, "mapped")

    def to_spec(self):  # type: ignore[no-untyped-def]
        return {"kind": self.kind}


def test_reversed_and_non_affine_parameter_maps(rng: np.random.Generator) -> None:
    """A reversed affine map gives the patch's curve reversed; a non-affine one is refused along it (and is
    fine across it: u fixed, the running v is still mapped affinely)."""
    patch = random_nurbs(rng, 3, 2, rational=True)
    rev = _Mapped(patch, lambda u: 1.0 - u, lambda u: -np.ones_like(u))
    curves, meta = isocurve(rev, "v", 0.4)  # runs along the reversed u
    t = np.linspace(0, 1, 21)
    assert np.abs(curves[0](t) - patch.derivatives(1.0 - t, np.full_like(t, 0.4), 0)[:, 0, 0]).max() <= 1e-14
    assert meta["pieces"][0]["patch_range"] == [1.0, 0.0] and meta["native_max_deviation"] <= 1e-14
    square = _Mapped(patch, lambda u: u * u, lambda u: 2 * u)
    with pytest.raises(InvalidInput) as info:
        isocurve(square, "v", 0.4)
    assert info.value.code == "unsupported_param_map" and info.value.field == ("surface",)
    curves, meta = isocurve(square, "u", 0.6)  # u fixed: the patch's line u = 0.36
    assert meta["pieces"][0]["patch_at"] == pytest.approx(0.36, abs=1e-15) and meta["native_max_deviation"] <= 1e-14
