"""Curved-knot B-spline surfaces (math-spec §9): TV-9.1/9.2, the frozen-knot definition against the
project's tensor Cox-de Boor, derivatives against an independent complex-step Cox-de Boor (first) and
difference quotients of the exact first derivatives (second), the knot-crossing rules, the fitted
conversion's reported error against independent dense sampling, and the cross-check through OCCT."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.curved_knot import (
    EXAMPLES,
    CurvedKnotSurface,
    knot_values,
    polynomial_minimum,
)
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build


def build(name: str, **kw: Any) -> CurvedKnotSurface:
    spec = EXAMPLES[name][1]()
    spec.update(kw)
    return spec_build(CurvedKnotSurface, spec)


def frozen_tensor(s: CurvedKnotSurface, u: float, v: float) -> BSplineSurface:
    """The definition: the tensor B-spline with U frozen at v and V frozen at u (BSplineSurface's own Cox-de Boor)."""
    uk = knot_values(s.u_knot_vector, np.array([v]))[0]
    vk = knot_values(s.v_knot_vector, np.array([u]))[0]
    return BSplineSurface.from_flat(s.u_degree, s.v_degree, uk, vk, s.poles, s.weights)


# ----------------------------------------------------------------- an independent Cox-de Boor (complex-step)
def _cdb(i: int, p: int, x: complex, t: list[complex], last: int) -> complex:
    """The recursive Cox-de Boor definition with complex knots and parameter (indicator on real parts)."""
    if p == 0:
        lo, hi = t[i].real, t[i + 1].real
        if lo <= x.real < hi or (i == last and x.real == hi):
            return 1.0
        return 0.0
    out: complex = 0.0
    d1 = t[i + p] - t[i]
    if d1 != 0:
        out += (x - t[i]) / d1 * _cdb(i, p - 1, x, t, last)
    d2 = t[i + p + 1] - t[i + 1]
    if d2 != 0:
        out += (t[i + p + 1] - x) / d2 * _cdb(i + 1, p - 1, x, t, last)
    return out


def _poly(c: np.ndarray, x: complex) -> complex:
    out: complex = 0.0
    for a in c[::-1]:
        out = out * x + a
    return out


def complex_surface(s: CurvedKnotSurface, u: complex, v: complex) -> np.ndarray:
    p, q = s.u_degree, s.v_degree
    nu, nv = s.poles.shape[:2]
    tu = [_poly(c, v) for c in s.u_knot_vector]
    tv = [_poly(c, u) for c in s.v_knot_vector]
    w = np.ones((nu, nv)) if s.weights is None else s.weights
    num = np.zeros(3, dtype=complex)
    den: complex = 0.0
    for i in range(nu):
        ni = _cdb(i, p, u, tu, nu - 1)
        if ni == 0:
            continue
        for j in range(nv):
            b = ni * _cdb(j, q, v, tv, nv - 1) * w[i, j]
            num += b * s.poles[i, j]
            den += b
    return num / den  # type: ignore[no-any-return]


def complex_step(s: CurvedKnotSurface, u: float, v: float) -> tuple[np.ndarray, np.ndarray]:
    h = 1e-30
    su = complex_surface(s, complex(u, h), complex(v, 0.0)).imag / h
    sv = complex_surface(s, complex(u, 0.0), complex(v, h)).imag / h
    return su, sv


def rational_crease() -> CurvedKnotSurface:
    spec = EXAMPLES["curved_knot_crease"][1]()
    nu, nv = np.asarray(spec["poles"]).shape[:2]
    spec["weights"] = (1.0 + 0.6 * np.sin(np.add.outer(np.arange(nu), 2 * np.arange(nv))) ** 2).tolist()
    return spec_build(CurvedKnotSurface, spec)


# ----------------------------------------------------------------- test vectors
def test_tv_9_1() -> None:
    s = build("curved_knot_tv_9_1")
    u, v = np.array([0.6, 0.25, 0.5]), np.array([0.1, 0.5, 0.5])
    expect = [
        [0.6375880012244, 0.1266666666667, 0.6246740128558],
        [0.2916666666667, 0.5, 0.53125],
        [0.5, 0.5, 0.375],
    ]
    np.testing.assert_allclose(s.derivatives(u, v, 0)[:, 0, 0], expect, atol=1e-12)
    r = np.random.default_rng(1)
    a, b = r.uniform(size=(2, 400))
    np.testing.assert_allclose(s.basis_sum(a, b), 1.0, atol=1e-14)
    # k(0.5) = 0.5: the row v = 0.5 is the tensor B-spline with U = [0,0,0,½,1,1,1]
    tensor = BSplineSurface.from_flat(2, 2, [0, 0, 0, 0.5, 1, 1, 1], [0, 0, 0, 0.5, 1, 1, 1], s.poles)
    us = np.linspace(0, 1, 41)
    row = s.derivatives(us, np.full(41, 0.5), 0)[:, 0, 0]
    np.testing.assert_allclose(row, tensor.derivatives(us, np.full(41, 0.5), 0)[:, 0, 0], atol=1e-15)


def test_tv_9_2_both_directions_curved() -> None:
    s = build("curved_knot_tv_9_2")
    assert s.u_curved and s.v_curved
    got = s.derivatives(np.array([0.25, 0.6]), np.array([0.5, 0.1]), 0)[:, 0, 0]
    np.testing.assert_allclose(
        got,
        [[0.2916666666667, 0.5179063360882, 0.5485537190083], [0.6375880012244, 0.1222879684418, 0.6280835520346]],
        atol=1e-12,
    )


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_native_is_the_frozen_knot_tensor_spline(name: str) -> None:
    """Per point, S equals the tensor B-spline on U(v) and V(u) (the seed's definition), rational too."""
    surfaces = [build(name)] + ([rational_crease()] if name == "curved_knot_crease" else [])
    r = np.random.default_rng(7)
    for s in surfaces:
        u, v = r.uniform(size=(2, 60))
        native = s.derivatives(u, v, 1)
        for k in range(u.size):
            ref = frozen_tensor(s, u[k], v[k]).derivatives(u[k : k + 1], v[k : k + 1], 1)[0]
            assert np.abs(native[k, 0, 0] - ref[0, 0]).max() <= 1e-13
            # du is the derivative along u of the frozen spline only when the v-knots do not depend on u
            if not s.v_curved:
                assert np.abs(native[k, 1, 0] - ref[1, 0]).max() <= 1e-12


# ----------------------------------------------------------------- derivatives
def test_constant_knots_equal_the_tensor_spline_to_second_order() -> None:
    r = np.random.default_rng(3)
    poles = r.normal(size=(6, 5, 3))
    weights = r.uniform(0.3, 3.0, size=(6, 5))
    uv = [0, 0, 0, 0, 0.3, 0.55, 1, 1, 1, 1]
    vv = [0, 0, 0, 0.5, 0.5, 1, 1, 1]
    for w in (None, weights):
        spec: dict[str, Any] = {
            "kind": "curved_knot",
            "u_degree": 3,
            "v_degree": 2,
            "u_knot_vector": uv,
            "v_knot_vector": [0, 0, 0, {"poly": [0.5]}, 0.5, 1, 1, 1],  # a degree-0 poly is a constant
            "poles": poles.tolist(),
        }
        if w is not None:
            spec["weights"] = w.tolist()
        s = spec_build(CurvedKnotSurface, spec)
        t = BSplineSurface.from_flat(3, 2, uv, vv, poles, w)
        u, v = r.uniform(size=(2, 300))
        d1, d2 = s.derivatives(u, v, 2), t.derivatives(u, v, 2)
        scale = np.abs(d2).max()
        assert np.abs(d1 - d2).max() <= 1e-12 * scale


@pytest.mark.parametrize("which", ["curved_knot_tv_9_2", "curved_knot_crease", "rational_crease"])
def test_first_derivatives_equal_complex_step(which: str) -> None:
    """d/dv includes the u-knots' dependence on v (and d/du the v-knots' on u): an independent complex-step
    Cox-de Boor (recursive definition, complex knots) agrees to rounding."""
    s = rational_crease() if which == "rational_crease" else build(which)
    r = np.random.default_rng(11)
    u, v = r.uniform(0.01, 0.99, size=(2, 25))
    native = s.derivatives(u, v, 1)
    for k in range(u.size):
        su, sv = complex_step(s, float(u[k]), float(v[k]))
        assert np.abs(native[k, 1, 0] - su).max() <= 1e-12 * max(1.0, np.abs(su).max()), (u[k], v[k])
        assert np.abs(native[k, 0, 1] - sv).max() <= 1e-12 * max(1.0, np.abs(sv).max()), (u[k], v[k])
    # the chain rule through the knots matters: the frozen-knot derivative along v differs
    if s.u_curved:
        k = 3
        frozen_dv = frozen_tensor(s, u[k], v[k]).derivatives(u[k : k + 1], v[k : k + 1], 1)[0, 0, 1]
        assert np.abs(frozen_dv - native[k, 0, 1]).max() > 1e-3


@pytest.mark.parametrize("which", ["curved_knot_tv_9_2", "rational_crease"])
def test_second_derivatives_equal_differences_of_the_first(which: str) -> None:
    """Taylor-mode second derivatives vs central differences (h = 1e-6) of the exact first derivatives."""
    s = rational_crease() if which == "rational_crease" else build(which)
    r = np.random.default_rng(5)
    u, v = r.uniform(0.02, 0.98, size=(2, 200))
    # keep away from the knot curves (one-sided pieces)
    keep = np.min(np.abs(knot_values(s.u_knot_vector, v) - u[:, None]), axis=1) > 1e-3
    keep &= np.min(np.abs(knot_values(s.v_knot_vector, u) - v[:, None]), axis=1) > 1e-3
    u, v = u[keep], v[keep]
    d = s.derivatives(u, v, 2)
    h = 1e-6
    dup, dum = s.derivatives(u + h, v, 1), s.derivatives(u - h, v, 1)
    dvp, dvm = s.derivatives(u, v + h, 1), s.derivatives(u, v - h, 1)
    scale = np.abs(d[:, 1:, :]).max() + np.abs(d[:, :, 1:]).max()
    assert np.abs((dup[:, 1, 0] - dum[:, 1, 0]) / (2 * h) - d[:, 2, 0]).max() <= 1e-7 * scale
    assert np.abs((dvp[:, 0, 1] - dvm[:, 0, 1]) / (2 * h) - d[:, 0, 2]).max() <= 1e-7 * scale
    assert np.abs((dvp[:, 1, 0] - dvm[:, 1, 0]) / (2 * h) - d[:, 1, 1]).max() <= 1e-7 * scale
    assert np.abs((dup[:, 0, 1] - dum[:, 0, 1]) / (2 * h) - d[:, 1, 1]).max() <= 1e-7 * scale
    # entries with k + l > nder stay zero
    assert np.all(d[:, 2, 1:] == 0.0) and np.all(d[:, 1:, 2] == 0.0)


def test_crease_is_c0_at_v0_and_smooth_toward_v1() -> None:
    """The example's claim: where the two knot functions meet (v = 0) du jumps across u = 0.45; at v = 1
    the knots are apart (simple knots, degree 2) and du is continuous across both knot curves."""
    s = build("curved_knot_crease")
    eps = 1e-9
    at0 = s.derivatives(np.array([0.45 - eps, 0.45 + eps]), np.zeros(2), 1)[:, 1, 0]
    assert np.linalg.norm(at0[0] - at0[1]) > 1.0
    k1, k2 = knot_values(s.u_knot_vector[4:6], np.array([1.0]))[0]
    for k in (k1, k2):
        d = s.derivatives(np.array([k - eps, k + eps]), np.ones(2), 1)[:, 1, 0]
        assert np.linalg.norm(d[0] - d[1]) <= 1e-6
    # the crease point itself is the apex pole row's curve (the surface passes through P_3j at v = 0)
    assert s.derivatives(np.array([0.45]), np.array([0.0]), 0)[0, 0, 0][2] == pytest.approx(0.7, abs=1e-12)


# ----------------------------------------------------------------- invariants (hypothesis)
@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    p=st.integers(1, 3),
    q=st.integers(1, 3),
    extra_u=st.integers(0, 3),
    extra_v=st.integers(0, 2),
    rational=st.booleans(),
    seed=st.integers(0, 2**31 - 1),
)
def test_random_curved_knots_partition_affine_frozen(
    p: int, q: int, extra_u: int, extra_v: int, rational: bool, seed: int
) -> None:
    r = np.random.default_rng(seed)
    nu, nv = p + 1 + extra_u, q + 1 + extra_v
    inner_u = _curved_only(r, extra_u)
    inner_v = _curved_only(r, extra_v)
    spec: dict[str, Any] = {
        "kind": "curved_knot",
        "u_degree": p,
        "v_degree": q,
        "u_knot_vector": [0.0] * (p + 1) + inner_u + [1.0] * (p + 1),
        "v_knot_vector": [0.0] * (q + 1) + inner_v + [1.0] * (q + 1),
        "poles": r.normal(size=(nu, nv, 3)).tolist(),
    }
    if rational:
        spec["weights"] = r.uniform(0.3, 3.0, size=(nu, nv)).tolist()
    s = spec_build(CurvedKnotSurface, spec)
    u, v = r.uniform(size=(2, 40))
    np.testing.assert_allclose(s.basis_sum(u, v), 1.0, atol=1e-13)
    pts = s.derivatives(u, v, 1)
    for k in range(0, 40, 8):
        ref = frozen_tensor(s, u[k], v[k]).derivatives(u[k : k + 1], v[k : k + 1], 0)[0, 0, 0]
        assert np.abs(pts[k, 0, 0] - ref).max() <= 1e-12
    m = r.normal(size=(3, 3)) + 2 * np.eye(3)
    b = r.normal(size=3)
    moved = spec_build(CurvedKnotSurface, {**spec, "poles": (np.asarray(spec["poles"]) @ m.T + b).tolist()})
    got = moved.derivatives(u, v, 1)
    assert np.abs(got[:, 0, 0] - (pts[:, 0, 0] @ m.T + b)).max() <= 1e-11
    assert np.abs(got[:, 0, 1] - pts[:, 0, 1] @ m.T).max() <= 1e-9 * max(1.0, np.abs(pts[:, 0, 1]).max())
    again = spec_build(CurvedKnotSurface, json.loads(json.dumps(s.to_spec())))
    assert again.to_spec() == s.to_spec()


def _curved_only(r: np.random.Generator, count: int) -> list[Any]:
    inc = r.uniform(0.1, 1.0, size=(count + 1, 3))
    power = np.stack([inc[:, 0], 2 * inc[:, 1] - 2 * inc[:, 0], inc[:, 0] - 2 * inc[:, 1] + inc[:, 2]], axis=1)
    cum = np.cumsum(power, axis=0)[:count] / inc.max(axis=1).sum()
    return [{"poly": c.tolist()} for c in cum]


# ----------------------------------------------------------------- the knot rules
def test_polynomial_minimum_against_dense_sampling() -> None:
    r = np.random.default_rng(2)
    for _ in range(200):
        c = r.normal(size=int(r.integers(1, 8)))
        a, b = sorted(r.uniform(-2, 2, size=2))
        m, at = polynomial_minimum(c, a, b)
        t = np.linspace(a, b, 20001)
        dense = np.polyval(c[::-1], t).min()
        assert a <= at <= b
        assert m <= dense + 1e-12 * max(1.0, abs(dense))
        assert m >= dense - 1e-6 * max(1.0, float(np.abs(c).sum()))  # never below the true minimum by much
    # a double root (touching) is found as zero, not as a crossing
    m, at = polynomial_minimum([0.25, -1.0, 1.0], 0.0, 1.0)  # (v - 0.5)^2
    assert abs(m) <= 1e-15 and at == pytest.approx(0.5)


def _spec(u_vector: list[Any], **kw: Any) -> dict[str, Any]:
    spec = EXAMPLES["curved_knot_tv_9_1"][1]()
    spec["u_knot_vector"] = u_vector
    spec.update(kw)
    return spec


def test_knots_that_cross_are_refused_with_entry_and_parameter() -> None:
    # k(v) = 0.9 - 0.8 v crosses the constant knot 0.5 at v = 0.5
    spec = _spec([0, 0, 0, 0.5, {"poly": [0.9, -0.8]}, 1, 1, 1])
    spec["poles"] = np.random.default_rng(0).normal(size=(5, 4, 3)).tolist()
    with pytest.raises(InvalidInput, match=r"entries 3 and 4 cross at v = 0\.5\b.* -0\.4 at v = 1\b") as e:
        spec_build(CurvedKnotSurface, spec)
    assert e.value.code == "knots_cross" and e.value.field == ("u_knot_vector", 4)
    # a crossing only in the interior of the domain (a bump of a quadratic; both ends are in order)
    spec = _spec([0, 0, 0, {"poly": [0.4, 0.4, -0.4]}, {"poly": [0.45]}, 1, 1, 1])
    spec["poles"] = np.random.default_rng(0).normal(size=(5, 4, 3)).tolist()
    with pytest.raises(InvalidInput, match=r"cross at v = 0\.14644660\d*.* -0\.05 at v = 0\.5\b") as e:
        spec_build(CurvedKnotSurface, spec)
    assert e.value.code == "knots_cross" and e.value.field == ("u_knot_vector", 4)
    # v-knots are checked over the u-domain
    spec = EXAMPLES["curved_knot_tv_9_2"][1]()
    spec["v_knot_vector"] = [0, 0, 0, {"poly": [1.2, -1.0]}, 1, 1, 1]
    with pytest.raises(InvalidInput, match=r"cross at u = 0\.2\b") as e:
        spec_build(CurvedKnotSurface, spec)
    assert e.value.code == "knots_cross" and e.value.field == ("v_knot_vector", 4)


def test_touching_knots_are_allowed_and_raise_the_multiplicity_there() -> None:
    # (v - 0.5)^2 apart: a double knot at v = 0.5 only
    spec = _spec([0, 0, 0, {"poly": [0.45]}, {"poly": [0.7, -1.0, 1.0]}, 1, 1, 1])
    spec["poles"] = np.random.default_rng(0).normal(size=(5, 4, 3)).tolist()
    s = spec_build(CurvedKnotSurface, spec)
    eps = 1e-9
    # C0 across u = 0.45 at v = 0.5 (multiplicity 2 = degree), C1 elsewhere
    at = s.derivatives(np.array([0.45 - eps, 0.45 + eps]), np.full(2, 0.5), 1)[:, 1, 0]
    off = s.derivatives(np.array([0.45 - eps, 0.45 + eps]), np.full(2, 0.1), 1)[:, 1, 0]
    assert np.linalg.norm(at[0] - at[1]) > 1e-2 and np.linalg.norm(off[0] - off[1]) <= 1e-6
    np.testing.assert_allclose(s.basis_sum(np.array([0.45, 0.2]), np.array([0.5, 0.5])), 1.0, atol=1e-15)
    assert build("curved_knot_crease").u_curved  # the crease example touches at v = 0


@pytest.mark.parametrize(
    ("u_vector", "code", "field"),
    [
        ([0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1], "mult_out_of_range", ("u_knot_vector", 5)),
        ([0, 0, 0, {"poly": [0.0, 0.4]}, 1, 1, 1], "mult_out_of_range", ("u_knot_vector", 3)),
        ([0, 0, {"poly": [0.0, 0.1]}, 0.5, 1, 1, 1], "curved_boundary_knot", ("u_knot_vector", 2)),
        ([0, 0, 0, 0.5, {"poly": [1, 0.1]}, 1, 1], "curved_boundary_knot", ("u_knot_vector", 4)),
        ([0, 0, 0, 0.5, 1, 1], "knot_count_mismatch", ("u_knot_vector",)),
        # structure: the knot entry's union (a number or {poly}); pydantic reports the number's rule first
        ([0, 0, 0, {"poly": []}, 1, 1, 1], "schema_float_type", ("u_knot_vector", 3)),
        ([0, 0, 0, {"poly": [0.5], "x": 1}, 1, 1, 1], "schema_float_type", ("u_knot_vector", 3)),
        ([0, 0, 0, [0.5], 1, 1, 1], "schema_float_type", ("u_knot_vector", 3)),
        ([0, 0, 0, {"poly": [0.5, float("nan")]}, 1, 1, 1], "not_finite", ("u_knot_vector", 3, "poly", 1)),
        ([0, 0, 0, {"poly": [0.5] + [0.0] * 12 + [1e-3]}, 1, 1, 1], "poly_degree_too_high", ("u_knot_vector", 3)),
        ([1, 1, 1, 0.5, 0, 0, 0], "empty_domain", ("u_knot_vector",)),
        ("abc", "schema_list_type", ("u_knot_vector",)),
    ],
)
def test_bad_knot_vectors(u_vector: Any, code: str, field: tuple[Any, ...]) -> None:
    spec = _spec(u_vector)
    n = len(u_vector) - 3 if isinstance(u_vector, list) else 4
    if code not in ("knot_count_mismatch",) and isinstance(u_vector, list):
        spec["poles"] = np.random.default_rng(0).normal(size=(n, 4, 3)).tolist()
    with pytest.raises(InvalidInput) as e:
        spec_build(CurvedKnotSurface, spec)
    assert (e.value.code, e.value.field) == (code, field), str(e.value)


def test_other_bad_inputs() -> None:
    good = EXAMPLES["curved_knot_tv_9_1"][1]()
    cases: list[tuple[dict[str, Any], str, tuple[Any, ...]]] = [
        ({**good, "color": 1}, "schema_extra_forbidden", ("color",)),
        ({k: v for k, v in good.items() if k != "v_knot_vector"}, "schema_missing", ("v_knot_vector",)),
        ({**good, "kind": "bspline"}, "schema_float_type", ("u_knot_vector", 3)),  # a bspline's knots are numbers
        ({**good, "u_degree": 0}, "schema_greater_than_equal", ("u_degree",)),
        ({**good, "poles": [[[0, 0, 0]] * 4] * 2, "u_knot_vector": [0, 0, 0, 1, 1]}, "too_few_poles", ("poles",)),
        ({**good, "weights": [[1.0] * 4] * 3 + [[1, 1, 0, 1]]}, "weight_not_positive", ("weights", 3)),
        ({**good, "tolerance": 0.0}, "schema_greater_than", ("tolerance",)),
        ({**good, "tolerance": float("inf")}, "bad_tolerance", ("tolerance",)),
        (
            {**good, "u_knot_vector": [0, 0, 0, {"poly": [0.3, 2e9]}, 1, 1, 1]},
            "coordinate_too_large",
            ("u_knot_vector", 3),
        ),
    ]
    for spec, code, field in cases:
        with pytest.raises(InvalidInput) as e:
            spec_build(CurvedKnotSurface, spec)
        assert (e.value.code, e.value.field) == (code, field), (code, str(e.value))


# ----------------------------------------------------------------- the conversion
def _independent_max_error(s: CurvedKnotSurface, n_random: int = 150_000) -> float:
    """Native vs converted at random points, a 401 x 401 grid and 4001 points along every knot curve."""
    conv = s.to_bspline()
    r = np.random.default_rng(99)
    u, v = r.uniform(size=(2, n_random))
    g = np.linspace(0.0, 1.0, 401)
    gu, gv = (x.ravel() for x in np.meshgrid(g, g, indexing="ij"))
    t = np.linspace(0.0, 1.0, 4001)
    cu, cv = s.knot_curves(t, t)
    u, v = np.concatenate([u, gu, cu]), np.concatenate([v, gv, cv])
    idx, pu, pv = conv.param_map(u, v)
    assert np.all(idx == 0)
    got = conv.patches[0].derivatives(pu, pv, 0)[:, 0, 0]
    return float(np.linalg.norm(got - s.derivatives(u, v, 0)[:, 0, 0], axis=-1).max())


@pytest.mark.parametrize(
    ("name", "tolerance"), [("curved_knot_tv_9_2", None), ("curved_knot_crease", None), ("curved_knot_crease", 1e-4)]
)
def test_reported_error_is_the_true_error_within_ten_percent(name: str, tolerance: float | None) -> None:
    s = build(name) if tolerance is None else build(name, tolerance=tolerance)
    conv = s.to_bspline()
    assert not conv.exact and conv.max_error > 0.0
    goal = 1e-9 * s.size() if tolerance is None else tolerance
    assert conv.max_error <= goal
    true = _independent_max_error(s)
    assert abs(conv.max_error - true) <= 0.1 * true, (conv.max_error, true)
    assert "knot curves straightened" in conv.method


def test_tv_9_1_straightened_is_polynomial() -> None:
    """With one linear knot curve, S in the straightened parameters (s = u/(2k(v)) left of the curve)
    is a polynomial of bidegree <= (2, 3): the bidegree-(5, 5) fit reproduces it to rounding."""
    s = build("curved_knot_tv_9_1")
    conv = s.to_bspline()
    assert conv.max_error <= 1e-13 and not conv.exact
    assert _independent_max_error(s, 20_000) <= 1e-13
    rp = s.reparametrization()
    np.testing.assert_allclose(rp.s_breaks, [0.0, 0.5, 1.0])  # mean of 0.3 + 0.4 v over [0, 1]
    s_, t_ = rp.forward(np.array([0.3 + 0.4 * 0.25]), np.array([0.25]))
    assert s_[0] == pytest.approx(0.5) and t_[0] == 0.25  # the knot curve is the line s = 0.5


def test_reparametrization_round_trip_and_jacobian() -> None:
    r = np.random.default_rng(4)
    for name in ("curved_knot_tv_9_2", "curved_knot_crease"):
        rp = build(name).reparametrization()
        u, v = r.uniform(size=(2, 500))
        s, t = rp.forward(u, v)
        uu, vv, ok = rp.inverse(s, t)
        assert ok and np.abs(uu - u).max() <= 1e-13 and np.abs(vv - v).max() <= 1e-13
        jac = rp.jacobian(u, v)
        h = 1e-7
        for col, (du, dv) in enumerate(((h, 0.0), (0.0, h))):
            sp, tp = rp.forward(u + du, v + dv)
            sm, tm = rp.forward(u - du, v - dv)
            np.testing.assert_allclose(jac[:, 0, col], (sp - sm) / (2 * h), atol=1e-6)
            np.testing.assert_allclose(jac[:, 1, col], (tp - tm) / (2 * h), atol=1e-6)


def test_steep_crossing_curves_fall_back_to_the_plain_fit() -> None:
    """Both directions curved along almost the same diagonal: the fixed point of the inverse map does
    not converge, so the fit is made in (u, v) with the knot curves sampled as curves."""
    spec = EXAMPLES["curved_knot_tv_9_2"][1]()
    spec["u_knot_vector"] = [0, 0, 0, {"poly": [0.02, 0.96]}, 1, 1, 1]
    spec["v_knot_vector"] = [0, 0, 0, {"poly": [0.02, 0.96]}, 1, 1, 1]
    s = spec_build(CurvedKnotSurface, spec)
    assert not s.reparametrization().invertible()
    conv = s.to_bspline()
    assert "in (u, v)" in conv.method and "knot curves" in conv.method
    u, v = np.random.default_rng(1).uniform(size=(2, 5))
    assert np.array_equal(conv.param_map(u, v)[1], u)
    true = _independent_max_error(s, 60_000)
    assert conv.max_error >= 0.9 * true  # never an under-report by more than 10%
    assert 1e-7 < conv.max_error < 5e-2


def test_tolerance_not_met_is_refused_with_the_achieved_error() -> None:
    s = build("curved_knot_tv_9_2", tolerance=1e-15)
    with pytest.raises(InvalidInput, match=r"cannot be met: the best fit .* deviates by \d") as e:
        s.to_bspline()
    assert e.value.code == "tolerance_not_met" and e.value.field == ("tolerance",)


def test_conversion_is_cached_and_native_is_not_the_conversion() -> None:
    s = build("curved_knot_crease")
    assert s.to_bspline().patches[0] is s.to_bspline().patches[0]
    # the native evaluator does not go through the fitted patch: it is exact at the crease point
    conv = s.to_bspline()
    _, a, b = conv.param_map(np.array([0.45]), np.array([0.0]))
    native = s.derivatives(np.array([0.45]), np.array([0.0]), 0)[0, 0, 0]
    fitted = conv.patches[0].derivatives(a, b, 0)[0, 0, 0]
    assert 0.0 < np.linalg.norm(native - fitted) <= conv.max_error


# ----------------------------------------------------------------- through OCCT
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_crosscheck_through_occt(name: str, kernel: Any) -> None:
    s = build(name)
    conv = s.to_bspline()
    tol = max(1.01 * conv.max_error, 1e-12 * s.size())
    rep = crosscheck(s, kernel, samples=21, tolerance=tol, step_roundtrip=True)
    checks = {c.name: c for c in rep.checks}
    assert not rep.exact and rep.max_error == conv.max_error
    for key in ("points", "step_roundtrip", "approximation", "op_elevate", "op_insert_knot", "op_segment"):
        assert checks[key].passed, checks[key]
    assert rep.max_point_deviation <= conv.max_error
    # the samples include points on every knot curve
    u, v = s.samples(21)
    for c in s.u_knot_vector[s.u_degree + 1 : -s.u_degree - 1]:
        assert np.sum(np.abs(knot_values(c[None], v)[:, 0] - u) == 0.0) >= 21
    # derivatives through the reparametrization's Jacobian, evaluated by OCCT
    idx, pu, pv = conv.param_map(u, v)
    occt = kernel.evaluate(conv.patches[0], pu, pv, 1)
    jac = s.reparametrization().jacobian(u, v)
    du = occt[:, 1, 0] * jac[:, 0, 0, None] + occt[:, 0, 1] * jac[:, 1, 0, None]
    dv = occt[:, 1, 0] * jac[:, 0, 1, None] + occt[:, 0, 1] * jac[:, 1, 1, None]
    native = s.derivatives(u, v, 1)
    # away from the knot curves (where the derivative of the PL reparametrization is one-sided)
    away = np.min(np.abs(knot_values(s.u_knot_vector, v) - u[:, None]), axis=1) > 1e-9
    away &= np.min(np.abs(knot_values(s.v_knot_vector, u) - v[:, None]), axis=1) > 1e-9
    scale = np.abs(native[:, 1:, 0]).max() + np.abs(native[:, 0, 1:]).max()
    ddev = max(np.abs(du - native[:, 1, 0])[away].max(), np.abs(dv - native[:, 0, 1])[away].max()) / scale
    bound = 1e-9 if name == "curved_knot_tv_9_1" else 1e-3
    assert ddev <= bound, ddev


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_are_json_ready_and_round_trip(name: str) -> None:
    assert name.startswith("curved_knot_")
    spec = EXAMPLES[name][1]()
    assert json.loads(json.dumps(spec)) == spec
    s = spec_build(CurvedKnotSurface, spec)
    again = spec_build(CurvedKnotSurface, json.loads(json.dumps(s.to_spec())))
    assert again.to_spec() == s.to_spec()
    u, v = np.random.default_rng(0).uniform(size=(2, 20))
    np.testing.assert_array_equal(again.derivatives(u, v, 2), s.derivatives(u, v, 2))


# ----------------------------------------------------------------- the grid evaluator
def _u_curved_v_straight() -> CurvedKnotSurface:
    spec = EXAMPLES["curved_knot_tv_9_2"][1]()
    spec["u_knot_vector"] = [0, 0, 0, 0.5, 1, 1, 1]  # only the v-knot is curved (in u)
    return spec_build(CurvedKnotSurface, spec)


def _weighted(s: CurvedKnotSurface) -> CurvedKnotSurface:
    nu, nv = s.poles.shape[:2]
    w = 1.0 + 0.7 * np.cos(np.add.outer(1.3 * np.arange(nu), 0.9 * np.arange(nv))) ** 2
    return spec_build(CurvedKnotSurface, {**s.to_spec(), "weights": w.tolist()})


def _grid_cases() -> dict[str, CurvedKnotSurface]:
    base = {name: build(name) for name in sorted(EXAMPLES)}  # u-curved (9.1, crease), both (9.2)
    base["v_curved_only"] = _u_curved_v_straight()
    base["straight"] = spec_build(CurvedKnotSurface,
        {**EXAMPLES["curved_knot_tv_9_1"][1](), "u_knot_vector": [0, 0, 0, 0.3, 1, 1, 1]}
    )
    return {**base, **{f"{k}_rational": _weighted(s) for k, s in base.items()}}


GRID_CASES = _grid_cases()


def _grid_axes(s: CurvedKnotSurface, n: int = 29) -> tuple[np.ndarray, np.ndarray]:
    """Grid lines through the domain ends and through points of every knot curve (crossings on the grid)."""
    us, vs = np.linspace(0.0, 1.0, n), np.linspace(0.0, 1.0, n + 6)
    cu, cv = s.knot_curves(vs[::5], us[::5])
    return np.unique(np.concatenate([us, cu, [0.45, 0.5]])), np.unique(np.concatenate([vs, cv, [0.5]]))


def _pointwise(s: CurvedKnotSurface, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    return s.derivatives(uu.ravel(), vv.ravel(), nder).reshape(us.size, vs.size, nder + 1, nder + 1, 3)


@pytest.mark.parametrize("name", sorted(GRID_CASES))
@pytest.mark.parametrize("nder", [0, 1, 2])
def test_grid_equals_the_pointwise_evaluator(name: str, nder: int) -> None:
    """The line-by-line grid path against ``derivatives`` on the meshgrid, every derivative order, on grids
    whose lines run through the knot curves and the domain boundary."""
    s = GRID_CASES[name]
    us, vs = _grid_axes(s)
    assert us[0] == vs[0] == 0.0 and us[-1] == vs[-1] == 1.0
    for c, own, other in ((s.u_knot_vector, us, vs), (s.v_knot_vector, vs, us)):
        curved = c[np.any(c[:, 1:] != 0.0, axis=1)] if c.shape[1] > 1 else c[:0]
        for row in curved:  # grid points lie exactly on every knot curve
            assert np.any(knot_values(row[None], other)[:, 0][None, :] == own[:, None])
    grid = s.derivatives_grid(us, vs, nder)
    ref = _pointwise(s, us, vs, nder)
    assert grid.shape == ref.shape
    for k in range(nder + 1):
        for l in range(nder + 1 - k):
            scale = max(1.0, float(np.abs(ref[:, :, k, l]).max()))
            dev = np.abs(grid[:, :, k, l] - ref[:, :, k, l]).max() / scale
            assert dev <= 1e-12, (name, k, l, dev)
    k, l = np.indices((nder + 1, nder + 1))
    assert np.all(grid[:, :, k + l > nder] == 0.0)  # orders past nder stay zero
    homogeneous = s.homogeneous_derivatives_grid(us[::3], vs[::4], nder)
    uu, vv = np.meshgrid(us[::3], vs[::4], indexing="ij")
    expect = s.homogeneous_derivatives(uu.ravel(), vv.ravel(), nder).reshape(homogeneous.shape)
    assert np.abs(homogeneous - expect).max() <= 1e-12 * max(1.0, np.abs(expect).max())


@pytest.mark.parametrize("name", ["curved_knot_crease", "curved_knot_tv_9_2_rational", "v_curved_only"])
def test_evaluate_grid_native_and_auto_take_the_grid_path_with_normals(name: str) -> None:
    s = GRID_CASES[name]
    us, vs = _grid_axes(s, 17)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    flat = s.evaluate(uu.ravel(), vv.ravel(), 2, True, evaluator="native")
    for evaluator in ("native", "auto"):
        got = s.evaluate_grid(us, vs, 2, True, evaluator=evaluator)
        assert set(got) == set(flat)
        for key, ref in flat.items():
            ref = ref.reshape(got[key].shape)
            scale = max(1.0, float(np.abs(ref).max()))
            assert np.abs(got[key] - ref).max() <= 1e-12 * scale, (evaluator, key)
        norms = np.linalg.norm(got["normals"], axis=-1)
        assert np.mean(np.abs(norms - 1.0) <= 1e-12) > 0.9


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    p=st.integers(1, 4),
    q=st.integers(1, 3),
    extra_u=st.integers(0, 3),
    extra_v=st.integers(0, 3),
    rational=st.booleans(),
    seed=st.integers(0, 2**31 - 1),
)
def test_random_grids_equal_the_pointwise_evaluator(
    p: int, q: int, extra_u: int, extra_v: int, rational: bool, seed: int
) -> None:
    r = np.random.default_rng(seed)
    nu, nv = p + 1 + extra_u, q + 1 + extra_v
    spec: dict[str, Any] = {
        "kind": "curved_knot",
        "u_degree": p,
        "v_degree": q,
        "u_knot_vector": [0.0] * (p + 1) + _curved_only(r, extra_u) + [1.0] * (p + 1),
        "v_knot_vector": [0.0] * (q + 1) + _curved_only(r, extra_v) + [1.0] * (q + 1),
        "poles": r.normal(size=(nu, nv, 3)).tolist(),
    }
    if rational:
        spec["weights"] = r.uniform(0.3, 3.0, size=(nu, nv)).tolist()
    s = spec_build(CurvedKnotSurface, spec)
    us = np.concatenate([[0.0, 1.0], r.uniform(size=9)])  # unsorted, ends included
    vs = np.concatenate([r.uniform(size=7), [1.0, 0.0]])
    cu, cv = s.knot_curves(vs[:3], us[:3])
    us, vs = np.concatenate([us, cu]), np.concatenate([vs, cv])
    for nder in (0, 1, 2):
        grid = s.derivatives_grid(us, vs, nder)
        ref = _pointwise(s, us, vs, nder)
        scale = np.abs(ref).max(axis=(0, 1), keepdims=True) + 1.0  # per derivative and coordinate
        assert np.all(np.abs(grid - ref) <= 1e-12 * scale), (nder, float((np.abs(grid - ref) / scale).max()))


def test_grid_of_one_line_and_empty_grids() -> None:
    s = GRID_CASES["curved_knot_tv_9_2_rational"]
    us = np.linspace(0.0, 1.0, 13)
    np.testing.assert_allclose(
        s.derivatives_grid(us, np.array([0.3]), 1), _pointwise(s, us, np.array([0.3]), 1), rtol=0, atol=1e-12
    )
    assert s.derivatives_grid(np.zeros(0), us, 1).shape == (0, 13, 2, 2, 3)
