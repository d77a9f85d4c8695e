"""Function surfaces z = f(x, y) in Bernstein form (math-spec §1.6): native sum vs Bézier net vs OCCT."""

from __future__ import annotations

from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.function import EXAMPLES, FunctionSurface
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build


def _example() -> FunctionSurface:
    return spec_build(FunctionSurface, EXAMPLES["function_bicubic"][1]())


def _f_closed(b: np.ndarray, xr: tuple[float, float], yr: tuple[float, float], x: float, y: float) -> float:
    """f(x, y) = Σ b_ij B_i^m(x') B_j^n(y'), written out term by term (an independent evaluation)."""
    m, n = b.shape[0] - 1, b.shape[1] - 1
    s = (x - xr[0]) / (xr[1] - xr[0])
    t = (y - yr[0]) / (yr[1] - yr[0])
    return sum(
        b[i, j] * comb(m, i) * s**i * (1 - s) ** (m - i) * comb(n, j) * t**j * (1 - t) ** (n - j)
        for i in range(m + 1)
        for j in range(n + 1)
    )


def test_example_is_the_graph_of_its_bernstein_polynomial(rng: np.random.Generator) -> None:
    s = _example()
    assert s.degrees == (3, 3) and s.x_range.tolist() == [-1, 1] and s.y_range.tolist() == [0, 2]
    u, v = rng.uniform(size=50), rng.uniform(size=50)
    pts = s.derivatives(u, v, 0)[:, 0, 0]
    assert np.allclose(pts[:, 0], -1 + 2 * u, atol=1e-15) and np.allclose(pts[:, 1], 2 * v, atol=1e-15)
    expect = [_f_closed(s.coefficients, (-1, 1), (0, 2), x, y) for x, y in pts[:, :2]]
    assert np.abs(pts[:, 2] - expect).max() <= 1e-14
    ((name, res),) = s.closed_form(pts, u, v)
    assert name == "affine_xy" and res.max() <= 1e-15


def test_native_vs_conversion_points_and_derivatives(rng: np.random.Generator) -> None:
    s = _example()
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and len(conv.patches) == 1
    patch = conv.patches[0]
    assert (patch.u_degree, patch.v_degree) == (3, 3)
    u, v = rng.uniform(size=300), rng.uniform(size=300)
    a, b = s.derivatives(u, v, 2), patch.derivatives(u, v, 2)
    size = s.size()
    assert np.abs(a[:, 0, 0] - b[:, 0, 0]).max() <= 1e-12 * size
    for k, l in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        assert np.abs(a[:, k, l] - b[:, k, l]).max() <= 1e-12 * np.abs(a[:, k, l]).max()
    # the Bézier net is the linear-precision net of math-spec §1.6, evaluated here by de Casteljau
    bez = BezierSurface(s.bezier_net())
    assert np.abs(bez.derivatives(u, v, 1) - s.derivatives(u, v, 1)).max() <= 1e-13


def test_crosscheck_through_occt_with_step(kernel) -> None:  # type: ignore[no-untyped-def]
    s = _example()
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.max_point_deviation <= 1e-12 * rep.size
    assert rep.max_derivative_deviation <= 1e-12
    names = {c.name: c.max_deviation for c in rep.checks}
    assert names["closed_form_affine_xy"] <= 1e-15 * rep.size
    assert names["step_roundtrip"] <= 1e-12 * rep.size


def test_linear_precision_in_z() -> None:
    """b_ij = a + b i/m + c j/n gives the plane z = a + b x' + c y' (any degrees)."""
    m, n = 5, 2
    i, j = np.meshgrid(np.arange(m + 1), np.arange(n + 1), indexing="ij")
    s = FunctionSurface(0.5 + 2.0 * i / m - 1.5 * j / n, [2.0, 4.0], [-3.0, -1.0])
    u = np.linspace(0, 1, 7)
    pts = s.derivatives(u, u[::-1], 1)
    assert np.allclose(pts[:, 0, 0, 2], 0.5 + 2.0 * u - 1.5 * u[::-1], atol=1e-14)
    assert np.allclose(pts[:, 1, 0], [2.0, 0.0, 2.0], atol=1e-13)
    assert np.allclose(pts[:, 0, 1], [0.0, 2.0, -1.5], atol=1e-13)


@settings(max_examples=30, deadline=None)
@given(
    m=st.integers(1, 7),
    n=st.integers(1, 7),
    seed=st.integers(0, 2**31 - 1),
    x0=st.floats(-5, 5),
    dx=st.floats(0.1, 10),
    y0=st.floats(-5, 5),
    dy=st.floats(0.1, 10),
)
def test_native_equals_conversion_and_affine_invariance(
    m: int, n: int, seed: int, x0: float, dx: float, y0: float, dy: float
) -> None:
    r = np.random.default_rng(seed)
    b = r.normal(size=(m + 1, n + 1))
    s = FunctionSurface(b, [x0, x0 + dx], [y0, y0 + dy])
    u, v = r.uniform(size=40), r.uniform(size=40)
    a = s.derivatives(u, v, 1)
    c = s.to_bspline().patches[0].derivatives(u, v, 1)
    assert np.abs(a - c).max() <= 1e-12 * max(s.size(), np.abs(a).max())
    # scaling and shifting the heights and the ranges acts on the points the same way
    t = FunctionSurface(3.0 * b - 1.0, [2 * x0 + 1, 2 * (x0 + dx) + 1], [y0 - 4, y0 + dy - 4])
    p = a[:, 0, 0]
    assert np.abs(
        t.derivatives(u, v, 0)[:, 0, 0] - np.stack([2 * p[:, 0] + 1, p[:, 1] - 4, 3 * p[:, 2] - 1], -1)
    ).max() <= (1e-12 * max(1.0, np.abs(p).max()))


def test_spec_round_trip_and_defaults() -> None:
    s = _example()
    t = spec_build(FunctionSurface, s.to_spec())
    assert t.to_spec() == s.to_spec()
    d = spec_build(FunctionSurface, {"kind": "function", "coefficients": [[0, 1], [2, 3]]})
    assert d.x_range.tolist() == [0, 1] and d.y_range.tolist() == [0, 1]
    assert np.allclose(d.derivatives([0.5], [0.5], 0)[0, 0, 0], [0.5, 0.5, 1.5])


@pytest.mark.parametrize(
    ("patch", "code", "field"),
    [
        ({"coefficients": None}, "schema_list_type", ("coefficients",)),
        ({"coefficients": [[0, 1], [2]]}, "ragged_array", ("coefficients",)),
        ({"coefficients": [0, 1, 2]}, "schema_list_type", ("coefficients", 0)),
        ({"coefficients": [[0, 1, 2]]}, "degree_out_of_range", ("coefficients",)),
        ({"coefficients": np.zeros((27, 2)).tolist()}, "degree_out_of_range", ("coefficients",)),
        ({"coefficients": [[0, 1], [float("nan"), 3]]}, "not_finite", ("coefficients", 1)),
        ({"coefficients": [[0, 1], [2, 1e12]]}, "coordinate_too_large", ("coefficients", 1)),
        ({"x_range": [1, 1]}, "empty_range", ("x_range", 1)),
        ({"y_range": [2, -1]}, "empty_range", ("y_range", 1)),
        ({"x_range": [0, 1, 2]}, "schema_too_long", ("x_range",)),
        ({"y_range": [0, float("inf")]}, "not_finite", ("y_range", 1)),
    ],
)
def test_bad_inputs(patch: dict, code: str, field: tuple) -> None:  # type: ignore[type-arg]
    spec = {"kind": "function", "coefficients": [[0, 1], [2, 3]], **patch}
    with pytest.raises(InvalidInput) as info:
        spec_build(FunctionSurface, spec)
    assert info.value.code == code and info.value.field == field, info.value
