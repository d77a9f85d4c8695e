"""The named limits of ``converters/core/limits.py`` at their boundaries, and against OCCT where it has its own.

Each limit is accepted exactly at its value and refused just beyond with its problem code. Where OCCT has a
counterpart the constant is compared with the kernel's own figure through OCP (``Geom_*::MaxDegree()``,
``gp::Resolution()``, ``Precision::Confusion()``, ``Precision::Infinite()``), and OCCT is shown to accept what
surfbridge accepts at the limit (its evaluation agrees with a closed form or with numpy) and to refuse what
surfbridge refuses for the kernel's reason (degree 26, a zero weight, equal knots).
"""

from __future__ import annotations

import re
from typing import Any

import numpy as np
import pytest
from OCP.Geom import Geom_BezierCurve, Geom_BezierSurface, Geom_BSplineCurve, Geom_BSplineSurface
from OCP.gp import gp
from OCP.Precision import Precision

import surfbridge
from surfbridge.converters.core import limits
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.validate import check_nder
from surfbridge.converters.crosscheck import sample_params
from surfbridge.converters.occt._compat import ints_1d, points_2d, reals_1d, reals_2d, static

#: parameters where the degree-limit surfaces are compared with their closed form.
GRID = np.linspace(0.0, 1.0, 7)


def _uv() -> tuple[np.ndarray, np.ndarray]:
    uu, vv = np.meshgrid(GRID, GRID, indexing="ij")
    return uu.ravel(), vv.ravel()


def _parabola_net(flat: np.ndarray, degree: int) -> np.ndarray:
    """Poles along u of (u, u²) for the flat knot vector ``flat``: the blossoms of u and u² at
    (t_{i+1}, ..., t_{i+p}), i.e. the Greville abscissa and (Σt)² - Σt² over p(p - 1) (Marsden's identity)."""
    n = flat.size - degree - 1
    out = np.empty((n, 2))
    for i in range(n):
        t = flat[i + 1 : i + degree + 1]
        out[i] = (t.mean(), (t.sum() ** 2 - (t**2).sum()) / (degree * (degree - 1)))
    return out


def _spec(kind: str, degree: int, direction: str) -> dict[str, Any]:
    """A bezier or bspline surface object of ``degree`` along ``direction`` (1 along the other) whose surface is
    S(u, v) = (u, v, u²) (direction u) or (u, v, v²) (direction v)."""
    if kind == "bezier":
        flat = np.r_[np.zeros(degree + 1), np.ones(degree + 1)]
    else:  # two spans: a real B-spline, not a Bezier patch in disguise
        flat = np.r_[np.zeros(degree + 1), 0.5, np.ones(degree + 1)]
    curve = _parabola_net(flat, degree)
    # poles[i][j] along u with i: (x_i, j, z_i) for direction u
    poles = np.array([[[x, float(j), z] for j in range(2)] for x, z in curve])
    if direction == "v":
        poles = poles.transpose(1, 0, 2)[..., [1, 0, 2]]
    spec: dict[str, Any] = {"kind": kind, "poles": poles.tolist()}
    if kind == "bspline":
        knots, mults = ([0.0, 0.5, 1.0], [degree + 1, 1, degree + 1]), ([0.0, 1.0], [2, 2])
        along, other = (knots, mults) if direction == "u" else (mults, knots)
        spec.update(
            u_degree=degree if direction == "u" else 1,
            v_degree=1 if direction == "u" else degree,
            u_knots=along[0],
            u_mults=along[1],
            v_knots=other[0],
            v_mults=other[1],
        )
    return spec


def _expected(direction: str, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.stack([u, v, (u if direction == "u" else v) ** 2], axis=-1)


@pytest.mark.parametrize("cls", [Geom_BSplineSurface, Geom_BezierSurface, Geom_BSplineCurve, Geom_BezierCurve])
def test_max_degree_is_occts(cls: Any) -> None:
    """MAX_DEGREE is OCCT's Geom_*::MaxDegree() for surfaces and curves (check_degree serves both)."""
    assert limits.MAX_DEGREE == static(cls, "MaxDegree")()


@pytest.mark.parametrize("direction", ["u", "v"])
@pytest.mark.parametrize("kind", ["bezier", "bspline"])
def test_max_degree_is_accepted_and_exact(kind: str, direction: str, kernel: Any) -> None:
    """Degree MAX_DEGREE builds, reaches OCCT with that degree, and both evaluators give the closed form
    S = (u, v, u²) (degree elevation and knot structure reproduce the parabola exactly)."""
    s = surfbridge.build(_spec(kind, limits.MAX_DEGREE, direction))
    (patch,) = s.to_bspline().patches
    g = kernel.to_geom(patch)
    assert (g.UDegree(), g.VDegree()) == ((limits.MAX_DEGREE, 1) if direction == "u" else (1, limits.MAX_DEGREE))
    u, v = _uv()
    expected = _expected(direction, u, v)
    # values of size <= 1 from convex combinations (de Casteljau / Cox-de Boor): a few ulps per level of the degree
    atol = 4 * limits.MAX_DEGREE * np.finfo(float).eps
    np.testing.assert_allclose(s.evaluate(u, v)["points"], expected, rtol=0, atol=atol)
    np.testing.assert_allclose(kernel.evaluate(patch, u, v, 0)[:, 0, 0], expected, rtol=0, atol=atol)


@pytest.mark.parametrize("direction", ["u", "v"])
@pytest.mark.parametrize("kind", ["bezier", "bspline"])
def test_degree_above_max_is_refused(kind: str, direction: str) -> None:
    """Degree MAX_DEGREE + 1 is refused before OCCT sees it, naming the rule and the field."""
    with pytest.raises(InvalidInput, match=re.escape(f"between 1 and {limits.MAX_DEGREE}")) as info:
        surfbridge.build(_spec(kind, limits.MAX_DEGREE + 1, direction))
    assert info.value.code == "degree_out_of_range"
    assert info.value.field == (("poles",) if kind == "bezier" else (f"{direction}_degree",))


def test_occt_itself_stops_at_max_degree() -> None:
    """The limit is OCCT's own: its constructors take degree MAX_DEGREE and refuse MAX_DEGREE + 1."""
    p = limits.MAX_DEGREE
    for degree in (p, p + 1):
        poles = points_2d(np.zeros((degree + 1, 2, 3)) + np.arange(degree + 1)[:, None, None])
        knots, mults = reals_1d(np.array([0.0, 1.0])), ints_1d(np.array([degree + 1, degree + 1]))
        v_knots, v_mults = reals_1d(np.array([0.0, 1.0])), ints_1d(np.array([2, 2]))
        if degree == p:
            assert Geom_BezierSurface(poles).UDegree() == p
            assert Geom_BSplineSurface(poles, knots, v_knots, mults, v_mults, degree, 1).UDegree() == p
            continue
        with pytest.raises(Exception) as bezier:  # OCP's exceptions derive from Exception only
            Geom_BezierSurface(poles)
        with pytest.raises(Exception, match="invalid degree") as bspline:
            Geom_BSplineSurface(poles, knots, v_knots, mults, v_mults, degree, 1)
        assert type(bezier.value).__name__ == type(bspline.value).__name__ == "Standard_ConstructionError"


def _bilinear(weights: list[list[float]] | None = None, u_knots: list[float] | None = None) -> dict[str, Any]:
    """A bilinear B-spline, optionally rational, optionally with more u knots (poles added along u)."""
    knots = [0.0, 1.0] if u_knots is None else u_knots
    mults = [2] + [1] * (len(knots) - 2) + [2]
    nu = len(knots)
    poles = [[[i / (nu - 1), float(j), float(i * j) / (nu - 1)] for j in range(2)] for i in range(nu)]
    spec: dict[str, Any] = {
        "kind": "bspline",
        "u_degree": 1,
        "v_degree": 1,
        "u_knots": knots,
        "u_mults": mults,
        "v_knots": [0.0, 1.0],
        "v_mults": [2, 2],
        "poles": poles,
    }
    if weights is not None:
        spec["weights"] = weights
    return spec


def test_min_weight_is_accepted_and_kernel_exact(kernel: Any) -> None:
    """Weights MIN_WEIGHT x W are accepted and, by projective invariance, give the surface of the weights W, in
    numpy and in OCCT; a weight just below MIN_WEIGHT is refused. OCCT's own floor, gp::Resolution(), lies far
    below: OCCT refuses a zero weight for that reason and accepts weights that surfbridge refuses."""
    w = np.array([[1.0, 2.0], [3.0, 4.0]])
    scaled = surfbridge.build(_bilinear((limits.MIN_WEIGHT * w).tolist()))
    plain = surfbridge.build(_bilinear(w.tolist()))
    u, v = _uv()
    reference = plain.evaluate(u, v)["points"]
    np.testing.assert_allclose(scaled.evaluate(u, v)["points"], reference, rtol=0, atol=1e-15)
    np.testing.assert_allclose(kernel.evaluate(scaled, u, v, 0)[:, 0, 0], reference, rtol=0, atol=1e-15)

    low = limits.MIN_WEIGHT * w
    low[0, 0] = limits.MIN_WEIGHT * (1.0 - 1e-9)
    with pytest.raises(InvalidInput, match=re.escape(f"at least {limits.MIN_WEIGHT:g}")) as info:
        surfbridge.build(_bilinear(low.tolist()))
    assert info.value.code == "weight_not_positive" and info.value.field == ("weights", 0)

    resolution = static(gp, "Resolution")()
    assert 0.0 < resolution < limits.MIN_WEIGHT
    poles = np.array(plain.to_bspline().patches[0].poles)
    ws = w.copy()
    ws[0, 0] = limits.MIN_WEIGHT * 1e-3
    assert _occt_bilinear(poles, ws).Weight(1, 1) == ws[0, 0]
    ws[0, 0] = 0.0
    with pytest.raises(Exception, match="Weights values too small"):  # OCP's exceptions derive from Exception only
        _occt_bilinear(poles, ws)


def _occt_bilinear(poles: np.ndarray, weights: np.ndarray) -> Geom_BSplineSurface:
    """OCCT's own rational bilinear B-spline on [0, 1]², built without surfbridge's validation."""
    knots, mults = reals_1d(np.array([0.0, 1.0])), ints_1d(np.array([2, 2]))
    return Geom_BSplineSurface(points_2d(poles), reals_2d(weights), knots, knots, mults, mults, 1, 1)


def test_max_weight_ratio_is_accepted_and_refused_beyond(kernel: Any) -> None:
    """max(w)/min(w) = MAX_WEIGHT_RATIO is accepted (OCCT agrees with numpy on it), a larger ratio is refused."""
    # the largest weight 2, not 1: 1 / MAX_WEIGHT_RATIO is MIN_WEIGHT, whose rule would answer first below it
    w = [[2.0, 2.0], [2.0, 2.0 / limits.MAX_WEIGHT_RATIO]]
    assert max(max(r) for r in w) / min(min(r) for r in w) <= limits.MAX_WEIGHT_RATIO
    s = surfbridge.build(_bilinear(w))
    u, v = _uv()
    np.testing.assert_allclose(kernel.evaluate(s, u, v, 0)[:, 0, 0], s.evaluate(u, v)["points"], rtol=0, atol=1e-12)
    w[1][1] = 1.5 / limits.MAX_WEIGHT_RATIO
    assert w[1][1] >= limits.MIN_WEIGHT
    with pytest.raises(InvalidInput, match=re.escape(f"must be <= {limits.MAX_WEIGHT_RATIO:g}")) as info:
        surfbridge.build(_bilinear(w))
    assert info.value.code == "weight_ratio_too_large"


def test_min_knot_spacing_is_accepted_and_stricter_than_occts(kernel: Any) -> None:
    """Distinct knots exactly MIN_KNOT_SPACING x the range apart are accepted (and OCCT agrees with numpy on the
    surface), closer ones are refused; OCCT's own rule only refuses knots within an ulp (equal knots)."""
    d = limits.MIN_KNOT_SPACING
    s = surfbridge.build(_bilinear(u_knots=[0.0, d, 1.0]))
    u, v = _uv()
    np.testing.assert_allclose(kernel.evaluate(s, u, v, 0)[:, 0, 0], s.evaluate(u, v)["points"], rtol=0, atol=1e-15)
    with pytest.raises(InvalidInput, match=re.escape(f"at least {d:g} x the knot range")) as info:
        surfbridge.build(_bilinear(u_knots=[0.0, d * (1.0 - 1e-6), 1.0]))
    assert info.value.code == "knots_too_close" and info.value.field == ("u_knots", 1)

    poles = points_2d(np.zeros((3, 2, 3)) + np.arange(3)[:, None, None])
    v_args = (reals_1d(np.array([0.0, 1.0])), ints_1d(np.array([2, 2])))
    for gap, accepted in ((d * 1e-3, True), (0.0, False)):
        knots, mults = reals_1d(np.array([0.0, gap, 1.0])), ints_1d(np.array([2, 1, 2]))
        if accepted:
            g = Geom_BSplineSurface(poles, knots, v_args[0], mults, v_args[1], 1, 1)
            assert g.UKnot(2) == gap
        else:
            with pytest.raises(Exception, match="too close"):
                Geom_BSplineSurface(poles, knots, v_args[0], mults, v_args[1], 1, 1)


def test_pole_counts_are_accepted_at_the_limit_and_refused_beyond() -> None:
    """MAX_POLES_PER_DIRECTION poles along u and MAX_POLES in all are accepted; one more is refused."""
    n, total = limits.MAX_POLES_PER_DIRECTION, limits.MAX_POLES
    side = int(np.sqrt(total))
    assert side * side == total and side <= n
    for nu, nv, ok in ((n, 2, True), (n + 1, 2, False), (side, side, True), (side + 1, side, False)):
        i, j = np.meshgrid(np.arange(nu) / (nu - 1), np.arange(nv) / (nv - 1), indexing="ij")
        poles = np.stack([i, j, i * j], axis=-1)
        spec = {
            "kind": "bspline",
            "u_degree": 1,
            "v_degree": 1,
            "u_knot_vector": np.r_[0.0, np.linspace(0.0, 1.0, nu), 1.0].tolist(),
            "v_knot_vector": np.r_[0.0, np.linspace(0.0, 1.0, nv), 1.0].tolist(),
            "poles": poles.tolist(),
        }
        if ok:
            assert surfbridge.build(spec).to_bspline().patches[0].shape == (nu, nv)
            continue
        with pytest.raises(
            InvalidInput, match=re.escape(f"at most {n} poles per direction and {total} in all")
        ) as info:
            surfbridge.build(spec)
        assert info.value.code == "too_many_poles", (nu, nv)


def test_max_coordinate_is_accepted_and_far_from_occts_infinity() -> None:
    """A pole coordinate of MAX_COORDINATE is accepted, a larger one refused; OCCT's Precision::Infinite() is far
    above it."""
    assert limits.MAX_COORDINATE < static(Precision, "Infinite")()
    spec = _bilinear()
    spec["poles"][1][1][2] = limits.MAX_COORDINATE
    assert surfbridge.build(spec).poles[1, 1, 2] == limits.MAX_COORDINATE
    spec["poles"][1][1][2] = np.nextafter(limits.MAX_COORDINATE, np.inf)
    with pytest.raises(InvalidInput, match=re.escape(f"<= {limits.MAX_COORDINATE:g}")) as info:
        surfbridge.build(spec)
    assert info.value.code == "coordinate_too_large"


def test_min_length_is_accepted_and_above_occts_confusion() -> None:
    """A radius of MIN_LENGTH is accepted, a smaller one refused; both MIN_LENGTH and MIN_MODEL_SIZE (enforced by
    the service, tests/test_service.py) lie above OCCT's absolute tolerance Precision::Confusion()."""
    confusion = static(Precision, "Confusion")()
    assert confusion < limits.MIN_LENGTH and confusion < limits.MIN_MODEL_SIZE
    s = surfbridge.build({"kind": "hemisphere", "radius": limits.MIN_LENGTH, "center": [0.0, 0.0, 0.0]})
    u, v = _uv()
    radii = np.linalg.norm(s.evaluate(u, v)["points"], axis=-1)
    np.testing.assert_allclose(radii, limits.MIN_LENGTH, rtol=1e-14)
    with pytest.raises(InvalidInput, match=re.escape(f">= {limits.MIN_LENGTH:g}")) as info:
        surfbridge.build({"kind": "hemisphere", "radius": limits.MIN_LENGTH * (1 - 1e-9), "center": [0.0, 0.0, 0.0]})
    assert info.value.code == "length_too_small"


def test_max_derivative_order_is_the_doors(kernel: Any) -> None:
    """The library's rule (check_nder) and the door's (occt.evaluate) agree: order MAX_DERIVATIVE_ORDER is served
    (OCCT's derivatives equal numpy's), one more is refused with the same code by both."""
    top = limits.MAX_DERIVATIVE_ORDER
    s = surfbridge.build(surfbridge.example("nurbs_wave"))
    u, v = _uv()
    assert check_nder(top) == top
    np.testing.assert_allclose(kernel.evaluate(s, u, v, top), s.derivatives(u, v, top), rtol=0, atol=1e-11)
    with pytest.raises(InvalidInput) as library:
        check_nder(top + 1)
    with pytest.raises(InvalidInput) as door:
        kernel.evaluate(s, u, v, top + 1)
    assert library.value.code == door.value.code == "bad_derivative_order"


def test_max_check_samples_is_accepted_and_refused_beyond() -> None:
    """The cross-check grid takes MAX_CHECK_SAMPLES samples per direction and refuses one more."""
    s = surfbridge.build(surfbridge.example("hemisphere"))
    u, _ = sample_params(s, limits.MAX_CHECK_SAMPLES)
    assert u.size >= limits.MAX_CHECK_SAMPLES**2
    with pytest.raises(InvalidInput, match=re.escape(f"between 2 and {limits.MAX_CHECK_SAMPLES}")) as info:
        sample_params(s, limits.MAX_CHECK_SAMPLES + 1)
    assert info.value.code == "samples_out_of_range"
