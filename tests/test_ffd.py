"""Free-form deformation (math-spec §8): TV-8.1 (2-D), TV-8.2 (3-D), TV-8.3 (exact composite of
bidegree (6, 6)), the closed form of a sparse displacement, the chain rule, the exact composition
against pointwise deformation (rational and multi-patch targets too), the approximations (degree above
25, outside="unchanged"), the cross-check through OCCT, and bad inputs."""

from __future__ import annotations

import json
from math import comb
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from surfbridge import build
from surfbridge.converters.constructions.curved_knot import EXAMPLES as CURVED_EXAMPLES
from surfbridge.converters.constructions.curved_knot import CurvedKnotSurface
from surfbridge.converters.constructions.ffd import (
    EXAMPLES,
    FFDSurface,
    Lattice,
    bernstein_product,
    compose_bezier,
    deform_points,
)
from surfbridge.converters.core.basis import bernstein
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck
from surfbridge.converters.examples import EXAMPLES as BASE_EXAMPLES
from surfbridge.schema import build_lattice

from .conftest import spec_build

TV_8_2 = {
    "origin": [1.0, 2.0, 0.0],
    "axes": [[2.0, 0.0, 0.0], [0.5, 1.5, 0.0], [0.0, 0.3, 1.0]],
    "degrees": [2, 1, 3],
}


def ffd(name: str) -> FFDSurface:
    return spec_build(FFDSurface, EXAMPLES[name][1]())


def converted(s: FFDSurface, u: np.ndarray, v: np.ndarray, nder: int = 0) -> np.ndarray:
    """The converted patches at the mapped parameters (derivatives scaled back to the construction's)."""
    conv = s.to_bspline()
    idx, pu, pv = conv.param_map(u, v)
    su, sv = (np.ones(u.size), np.ones(u.size)) if conv.scales is None else conv.scales(u, v)
    out = np.zeros((u.size, nder + 1, nder + 1, 3))
    for k in np.unique(idx):
        sel = idx == k
        out[sel] = conv.patches[int(k)].derivatives(pu[sel], pv[sel], nder)
    i, j = np.arange(nder + 1)[:, None], np.arange(nder + 1)[None, :]
    return out * (su[:, None, None] ** i * sv[:, None, None] ** j)[..., None]


def box_lattice(points: np.ndarray, degrees: list[int], r: np.random.Generator, scale: float = 0.2) -> dict[str, Any]:
    lo, hi = points.min(0) - 0.1, points.max(0) + 0.1
    disp = [
        {
            "index": [int(r.integers(0, d + 1)) for d in degrees],
            "offset": (scale * r.normal(size=3) * (hi - lo)).tolist(),
        }
        for _ in range(3)
    ]
    uniq = {tuple(d["index"]): d for d in disp}
    return {
        "origin": lo.tolist(),
        "axes": np.diag(hi - lo).tolist(),
        "degrees": degrees,
        "displacements": list(uniq.values()),
    }


# ----------------------------------------------------------------- test vectors
def test_tv_8_1_planar() -> None:
    lat = build_lattice(
        {
            "origin": [0, 0],
            "axes": [[1, 0], [0, 1]],
            "degrees": [2, 3],
            "displacements": [{"index": [1, 2], "offset": [0.1, -0.2]}],
        }
    )
    got = deform_points(lat, [[0.3, 0.8, 7.0], [0.5, 0.5, -2.0]])
    np.testing.assert_allclose(got, [[0.316128, 0.767744, 7.0], [0.51875, 0.4625, -2.0]], atol=1e-12)
    # identity lattices on any parallelogram reproduce the points (linear precision), z untouched
    r = np.random.default_rng(0)
    for _ in range(5):
        lat = Lattice(
            r.normal(size=2), r.normal(size=(2, 2)) + 2 * np.eye(2), (int(r.integers(1, 5)), int(r.integers(1, 5)))
        )
        pts = r.normal(size=(100, 3))
        np.testing.assert_allclose(deform_points(lat, pts), pts, atol=1e-12)


def test_tv_8_2_local_coordinates_identity_and_moved_pole() -> None:
    x = np.array([[2.1, 2.9, 0.55]])
    lat = build_lattice(TV_8_2)
    s_, t_, u_ = lat.local(x)[0]
    # Sederberg–Parry's cross-product formulas
    x0, (sa, ta, ua) = np.array(TV_8_2["origin"]), np.array(TV_8_2["axes"])
    d = x[0] - x0
    ref = (
        np.cross(ta, ua) @ d / (np.cross(ta, ua) @ sa),
        np.cross(sa, ua) @ d / (np.cross(sa, ua) @ ta),
        np.cross(sa, ta) @ d / (np.cross(sa, ta) @ ua),
    )
    np.testing.assert_allclose((s_, t_, u_), ref, atol=1e-15)
    np.testing.assert_allclose((s_, t_, u_), (0.4275, 0.49, 0.55), atol=1e-14)
    np.testing.assert_allclose(deform_points(lat, x), x, atol=1e-14)
    moved = build_lattice({**TV_8_2, "displacements": [{"index": [1, 1, 2], "offset": [0, 0, 0.5]}]})
    got = deform_points(moved, x)[0]
    np.testing.assert_allclose(got, [2.1, 2.9, 0.5989741421641], atol=1e-12)
    # closed form: X + B_1^2(s) B_1^1(t) B_2^3(u) · offset
    dz = 0.5 * 2 * s_ * (1 - s_) * t_ * 3 * u_**2 * (1 - u_)
    assert got[2] == pytest.approx(0.55 + dz, abs=1e-15)


def test_tv_8_3_exact_bidegree_6() -> None:
    s = ffd("ffd_tv_8_3")
    got = s.derivatives(np.array([0.13]), np.array([0.9]), 0)[0, 0, 0]
    np.testing.assert_allclose(got, [1.5097, 3.193, 0.8302756165663], atol=1e-12)
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0 and len(conv.patches) == 1
    patch = conv.patches[0]
    assert (patch.u_degree, patch.v_degree, patch.shape) == (6, 6, (7, 7)) and not patch.rational
    g = np.linspace(0, 1, 31)
    uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    assert np.abs(converted(s, uu, vv, 2) - s.derivatives(uu, vv, 2)).max() <= 1e-11
    # the composite is of degree 6 indeed: a least-squares (5, 5) Bézier misses by far more than rounding
    pts = s.derivatives(uu, vv, 0)[:, 0, 0].reshape(31, 31, 3)
    for deg, small in ((6, True), (5, False)):
        b = bernstein(deg, g)
        coef = np.linalg.lstsq(np.kron(b, b), pts.reshape(-1, 3), rcond=None)[0]
        res = np.abs(np.kron(b, b) @ coef - pts.reshape(-1, 3)).max()
        assert (res <= 1e-12) if small else (res >= 1e-7), (deg, res)


def test_bernstein_product_is_the_product() -> None:
    r = np.random.default_rng(1)
    f, g = r.normal(size=(3, 4)), r.normal(size=(2, 5, 3))
    h = bernstein_product(f, g)
    t, w = r.uniform(size=(2, 50))

    def ev(c: np.ndarray) -> np.ndarray:
        return np.einsum("ki,ij...,kj->k...", bernstein(c.shape[0] - 1, t), c, bernstein(c.shape[1] - 1, w))

    np.testing.assert_allclose(ev(h), ev(f)[:, None] * ev(g), atol=1e-13)


# ----------------------------------------------------------------- closed forms and invariants
@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), dim=st.sampled_from([2, 3]))
def test_sparse_displacements_are_the_bernstein_closed_form_and_affine(seed: int, dim: int) -> None:
    """identity + Σ offsets: FFD(X) = X + Σ_d B_d(local(X)) offset_d (linear precision); and the FFD
    of an affinely moved lattice and point set is the moved FFD."""
    r = np.random.default_rng(seed)
    degrees = [int(x) for x in r.integers(1, 5, size=dim)]
    origin = r.normal(size=dim)
    axes = r.normal(size=(dim, dim)) + 2.5 * np.eye(dim)
    keys = {tuple(int(r.integers(0, d + 1)) for d in degrees) for _ in range(4)}
    disp = [(list(k), r.normal(size=dim).tolist()) for k in keys]
    lat = Lattice.from_displacements(origin, axes, degrees, disp)
    pts = r.normal(size=(64, 3)) * 2.0
    got = deform_points(lat, pts)
    loc = (pts[:, :dim] - origin) @ np.linalg.inv(axes)
    expect = pts.copy()
    for key, off in disp:
        b = np.ones(64)
        for a, (i, d) in enumerate(zip(key, degrees, strict=True)):
            b *= comb(d, i) * loc[:, a] ** i * (1 - loc[:, a]) ** (d - i)
        expect[:, :dim] += b[:, None] * np.asarray(off)
    assert np.abs(got - expect).max() <= 1e-10 * max(1.0, np.abs(expect).max())
    if dim == 3:
        m = r.normal(size=(3, 3)) + 2 * np.eye(3)
        c = r.normal(size=3)
        moved = Lattice(origin @ m.T + c, axes @ m.T, tuple(degrees), np.asarray(lat.poles) @ m.T + c)
        assert np.abs(deform_points(moved, pts @ m.T + c) - (got @ m.T + c)).max() <= 1e-9 * max(1.0, np.abs(got).max())


def test_chain_rule_against_differences() -> None:
    s = ffd("ffd_twisted_patch")
    r = np.random.default_rng(2)
    u, v = r.uniform(0.05, 0.95, size=(2, 100))
    d = s.derivatives(u, v, 2)
    h = 1e-6
    dup, dum = s.derivatives(u + h, v, 1), s.derivatives(u - h, v, 1)
    dvp, dvm = s.derivatives(u, v + h, 1), s.derivatives(u, v - h, 1)
    scale = np.abs(d[:, 1:, :]).max()
    assert np.abs((dup[:, 0, 0] - dum[:, 0, 0]) / (2 * h) - d[:, 1, 0]).max() <= 1e-8 * scale
    assert np.abs((dvp[:, 0, 0] - dvm[:, 0, 0]) / (2 * h) - d[:, 0, 1]).max() <= 1e-8 * scale
    assert np.abs((dup[:, 1, 0] - dum[:, 1, 0]) / (2 * h) - d[:, 2, 0]).max() <= 1e-7 * scale
    assert np.abs((dvp[:, 1, 0] - dvm[:, 1, 0]) / (2 * h) - d[:, 1, 1]).max() <= 1e-7 * scale
    assert np.abs((dvp[:, 0, 1] - dvm[:, 0, 1]) / (2 * h) - d[:, 0, 2]).max() <= 1e-7 * scale
    # and the deformation does something: the twisted patch is not the target
    assert np.abs(d[:, 0, 0] - s.target.derivatives(u, v, 0)[:, 0, 0]).max() > 0.1


# ----------------------------------------------------------------- exact composition
@pytest.mark.parametrize(
    "target",
    ["sphere_octant_bezier", "nurbs_wave", "sphere_octants", "periodic_tube", "revolution_partial_biquadratic"],
)
def test_exact_composition_equals_pointwise_deformation(target: str) -> None:
    """Rational, multi-patch (param_map + scales), periodic targets: the composed patches equal the
    deformed native points (and derivatives) to rounding."""
    spec = BASE_EXAMPLES[target][1]()
    r = np.random.default_rng(3)
    lat = box_lattice(build(spec).control_points(), [2, 1, 2], r)
    s = spec_build(FFDSurface, {"kind": "ffd", "lattice": lat, "target": spec})
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0
    assert len(conv.patches) == len(s.target.to_bspline().patches)
    assert all(p.rational == tp.rational for p, tp in zip(conv.patches, s.target.to_bspline().patches, strict=True))
    u, v = s.samples(15)
    nat, con = s.derivatives(u, v, 2), converted(s, u, v, 2)
    size = s.size()
    assert np.abs(nat[:, 0, 0] - con[:, 0, 0]).max() <= 1e-11 * size
    assert np.abs(nat - con).max() <= 1e-9 * max(size, np.abs(nat).max())


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    seed=st.integers(0, 2**31 - 1),
    dim=st.sampled_from([2, 3]),
    rational=st.booleans(),
    m=st.integers(1, 3),
    n=st.integers(1, 3),
)
def test_random_exact_composition(seed: int, dim: int, rational: bool, m: int, n: int) -> None:
    r = np.random.default_rng(seed)
    poles = r.normal(size=(m + 1, n + 1, 3))
    weights = r.uniform(0.5, 2.0, size=(m + 1, n + 1)) if rational else None
    target = BezierSurface(poles, weights)
    degrees = [int(x) for x in r.integers(1, 3, size=dim)]
    lo, hi = poles.reshape(-1, 3).min(0), poles.reshape(-1, 3).max(0)
    base = Lattice(lo[:dim], np.diag(hi - lo)[:dim, :dim] + 0.2 * r.normal(size=(dim, dim)), tuple(degrees))
    lat = Lattice(
        base.origin, base.axes, base.degrees, np.asarray(base.poles) + 0.3 * r.normal(size=np.shape(base.poles))
    )
    s = FFDSurface(lat, target)
    conv = s.to_bspline()
    assert conv.exact
    d = sum(degrees)
    assert (conv.patches[0].u_degree, conv.patches[0].v_degree) == (m * d, n * d)
    u, v = r.uniform(size=(2, 200))
    nat = s.derivatives(u, v, 1)
    con = converted(s, u, v, 1)
    size = max(s.size(), 1.0)
    assert np.abs(nat[:, 0, 0] - con[:, 0, 0]).max() <= 1e-11 * size
    assert np.abs(nat - con).max() <= 1e-9 * max(size, np.abs(nat).max())
    # compose_bezier directly on the homogeneous net
    net = compose_bezier(lat, target.to_bspline().patches[0].homogeneous(), rational)
    assert net.shape == (m * d + 1, n * d + 1, 4)


# ----------------------------------------------------------------- through OCCT
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_pass_the_crosscheck(name: str, kernel: Any) -> None:
    s = ffd(name)
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_error == 0.0
    assert rep.max_point_deviation <= 1e-11 * s.size()
    checks = {c.name: c for c in rep.checks}
    assert checks["step_roundtrip"].max_deviation <= 1e-11 * s.size()


def test_rational_multi_patch_target_crosscheck(kernel: Any) -> None:
    spec = BASE_EXAMPLES["sphere_octants"][1]()
    lat = box_lattice(build(spec).control_points(), [1, 2, 1], np.random.default_rng(8))
    s = spec_build(FFDSurface, {"kind": "ffd", "lattice": lat, "target": spec})
    rep = crosscheck(s, kernel, samples=13, step_roundtrip=True, operations_check=False)
    assert rep.passed and rep.patches == 8, [c for c in rep.checks if not c.passed]


# ----------------------------------------------------------------- outside the box, approximations
def test_outside_unchanged_and_the_continuity_caveat() -> None:
    base = {
        "origin": [0, 0, 0],
        "axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
        "degrees": [2, 2, 2],
        "outside": "unchanged",
    }
    inner = build_lattice({**base, "displacements": [{"index": [1, 1, 1], "offset": [0.0, 0.0, 0.3]}]})
    edge = build_lattice({**base, "displacements": [{"index": [1, 1, 2], "offset": [0.0, 0.0, 0.3]}]})
    extrap = build_lattice(
        {**base, "outside": "extrapolate", "displacements": [{"index": [1, 1, 2], "offset": [0, 0, 0.3]}]}
    )
    out = np.array([[0.5, 0.5, 1.2], [1.5, 0.2, 0.3], [-0.1, -0.1, -0.1]])
    np.testing.assert_array_equal(deform_points(inner, out), out)
    assert np.abs(deform_points(extrap, out) - out).max() > 1e-3  # the polynomial goes on outside
    eps = 1e-9
    across = np.array([[0.5, 0.5, 1.0 - eps], [0.5, 0.5, 1.0 + eps]])
    a, b = deform_points(inner, across)
    assert np.linalg.norm(a - b) <= 1e-8  # interior pole moved: continuous across the box
    a, b = deform_points(edge, across)
    assert np.linalg.norm(a - b) > 0.05  # a boundary pole moved (0.3 x B_1^2(½)²): the model tears at the box


def test_unchanged_target_inside_is_exact_and_straddling_is_approximated() -> None:
    target = BASE_EXAMPLES["nurbs_wave"][1]()  # x in [0, 6], y in [0, 5]
    big = {
        "origin": [-0.5, -0.5, -1],
        "axes": [[7, 0, 0], [0, 6, 0], [0, 0, 2]],
        "degrees": [1, 2, 1],
        "outside": "unchanged",
    }
    big["displacements"] = [{"index": [1, 1, 1], "offset": [0.0, 0.0, 0.4]}]
    s = spec_build(FFDSurface, {"kind": "ffd", "lattice": big, "target": target})
    assert s.to_bspline().exact
    small = {
        "origin": [2, 1.5, -1],
        "axes": [[2, 0, 0], [0, 2, 0], [0, 0, 2]],
        "degrees": [2, 2, 2],
        "outside": "unchanged",
    }
    small["displacements"] = [{"index": [1, 1, 1], "offset": [0.0, 0.0, 0.4]}]
    s = spec_build(FFDSurface, {"kind": "ffd", "lattice": small, "target": target})
    conv = s.to_bspline()
    assert not conv.exact and "leaves the lattice box" in conv.method
    r = np.random.default_rng(4)
    u, v = r.uniform(size=(2, 100_000))
    true = float(np.linalg.norm(converted(s, u, v)[:, 0, 0] - s.derivatives(u, v, 0)[:, 0, 0], axis=-1).max())
    assert 1e-5 < true and conv.max_error >= 0.9 * true
    with pytest.raises(InvalidInput, match=r"cannot be met: the approximation deviates by \d") as e:
        spec_build(FFDSurface, {"kind": "ffd", "lattice": small, "target": target, "tolerance": 1e-6}).to_bspline()
    assert e.value.code == "tolerance_not_met" and e.value.field == ("tolerance",)


def test_composite_degree_above_25_is_approximated_and_reported() -> None:
    target = BASE_EXAMPLES["nurbs_wave"][1]()  # bicubic: D = 9 gives bidegree 27
    lat = {"origin": [-0.5, -0.5, -1], "axes": [[7, 0, 0], [0, 6, 0], [0, 0, 2]], "degrees": [3, 3, 3]}
    lat["displacements"] = [{"index": [1, 2, 2], "offset": [0.3, 0.2, 0.5]}]
    s = spec_build(FFDSurface, {"kind": "ffd", "lattice": lat, "target": target})
    conv = s.to_bspline()
    assert not conv.exact and "exceeds OCCT's 25" in conv.method
    assert all(max(p.u_degree, p.v_degree) <= 25 for p in conv.patches)
    assert 0.0 < conv.max_error <= 1e-9 * s.size()
    r = np.random.default_rng(6)
    u, v = r.uniform(size=(2, 100_000))
    true = float(np.linalg.norm(converted(s, u, v)[:, 0, 0] - s.derivatives(u, v, 0)[:, 0, 0], axis=-1).max())
    # the reported error is attained at a point the local search found (a lower bound of the true maximum)
    assert 0.9 * true <= conv.max_error <= 1.5 * true


def test_approximate_target_is_reported() -> None:
    """A curved-knot target (itself a fit): the composition of its patch is exact, the whole is not."""
    target = spec_build(CurvedKnotSurface, CURVED_EXAMPLES["curved_knot_crease"][1]())
    lat = Lattice.from_displacements(
        [-0.1, -0.1, -0.5], np.diag([1.2, 1.2, 1.5]), (1, 1, 2), [([1, 1, 1], [0.0, 0.0, 0.2])]
    )
    s = FFDSurface(lat, target)
    conv = s.to_bspline()
    assert not conv.exact and 0.0 < conv.max_error <= 1e-7
    assert "target conversion approximate" in conv.method


# ----------------------------------------------------------------- specs and bad inputs
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_round_trip_through_json(name: str) -> None:
    spec = EXAMPLES[name][1]()
    assert json.loads(json.dumps(spec)) == spec
    s = spec_build(FFDSurface, spec)
    again = spec_build(FFDSurface, json.loads(json.dumps(s.to_spec())))
    assert again.to_spec() == s.to_spec()
    np.testing.assert_array_equal(again.lattice.poles, s.lattice.poles)
    u, v = np.random.default_rng(0).uniform(size=(2, 20))
    np.testing.assert_array_equal(again.derivatives(u, v, 1), s.derivatives(u, v, 1))


def test_deform_points_large_and_bad() -> None:
    lat = build_lattice({**TV_8_2, "displacements": [{"index": [1, 1, 2], "offset": [0, 0, 0.5]}]})
    pts = np.random.default_rng(1).uniform(0, 3, size=(150_000, 3))
    got = deform_points(lat, pts)
    np.testing.assert_allclose(got[70_000:70_010], deform_points(lat, pts[70_000:70_010]), atol=1e-15)
    for bad, code in (([[1, 2]], "bad_shape"), ([1, 2, 3], "bad_shape"), ([[1, 2, float("nan")]], "not_finite")):
        with pytest.raises(InvalidInput) as e:
            deform_points(lat, bad)
        assert e.value.code == code


@pytest.mark.parametrize(
    ("lattice", "code", "field"),
    [
        ({**TV_8_2, "axes": [[1, 0, 0], [0, 1, 0], [1, 1, 0]]}, "degenerate_lattice", ("axes",)),
        ({**TV_8_2, "axes": [[1, 0, 0], [0, 0, 0], [0, 0, 1]]}, "degenerate_lattice", ("axes",)),
        ({"origin": [0, 0], "axes": [[1, 2], [2, 4]], "degrees": [2, 2]}, "degenerate_lattice", ("axes",)),
        ({**TV_8_2, "origin": [0, 0]}, "dimension_mismatch", ("origin",)),
        ({**TV_8_2, "axes": [[1, 0], [0, 1]]}, "dimension_mismatch", ("axes",)),
        ({**TV_8_2, "degrees": [1, 1, 1, 1]}, "schema_too_long", ("degrees",)),
        ({**TV_8_2, "degrees": [2, 0, 3]}, "degree_out_of_range", ("degrees", 1)),
        ({**TV_8_2, "outside": "clip"}, "schema_literal_error", ("outside",)),
        ({**TV_8_2, "poles": [[[0, 0, 0]]]}, "bad_shape", ("poles",)),
        (
            {**TV_8_2, "displacements": [{"index": [1, 1], "offset": [0, 0, 1]}]},
            "dimension_mismatch",
            ("displacements", 0, "index"),
        ),
        (
            {**TV_8_2, "displacements": [{"index": [3, 0, 0], "offset": [0, 0, 1]}]},
            "index_out_of_range",
            ("displacements", 0, "index", 0),
        ),
        (
            {**TV_8_2, "displacements": [{"index": [0, 0, 0], "offset": [0, 1]}]},
            "dimension_mismatch",
            ("displacements", 0, "offset"),
        ),
        (
            {
                **TV_8_2,
                "displacements": [{"index": [0, 0, 0], "offset": [0, 0, 1]}, {"index": [0, 0, 0], "offset": [1, 0, 0]}],
            },
            "duplicate_index",
            ("displacements", 1, "index"),
        ),
        ({**TV_8_2, "displacements": [{"index": [0, 0, 0]}]}, "schema_missing", ("displacements", 0, "offset")),
        ({**TV_8_2, "displacements": [], "poles": [[[[0, 0, 0]]]]}, "conflicting_fields", ("displacements",)),
        ({**TV_8_2, "colour": "red"}, "schema_extra_forbidden", ("colour",)),
        ({"axes": TV_8_2["axes"], "degrees": [1, 1, 1]}, "schema_missing", ("origin",)),
    ],
)
def test_bad_lattices(lattice: dict[str, Any], code: str, field: tuple[Any, ...]) -> None:
    spec = {
        "kind": "ffd",
        "lattice": lattice,
        "target": {"kind": "bezier", "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 1]]]},
    }
    with pytest.raises(InvalidInput) as e:
        spec_build(FFDSurface, spec)
    assert (e.value.code, e.value.field) == (code, ("lattice",) + field), str(e.value)


def test_bad_ffd_fields() -> None:
    good = EXAMPLES["ffd_tv_8_3"][1]()
    cases: list[tuple[dict[str, Any], str, tuple[Any, ...]]] = [
        (
            {**good, "target": {"kind": "bezier", "poles": [[[0, 0, float("inf")]]]}},
            "not_finite",
            ("target", "poles", 0),
        ),
        ({**good, "target": {"kind": "teapot"}}, "schema_union_tag_invalid", ("target",)),
        ({k: v for k, v in good.items() if k != "target"}, "schema_missing", ("target",)),
        ({**good, "scale": 2}, "schema_extra_forbidden", ("scale",)),
        ({**good, "tolerance": -1.0}, "schema_greater_than", ("tolerance",)),
        ({**good, "lattice": [1, 2]}, "schema_model_attributes_type", ("lattice",)),
    ]
    for spec, code, field in cases:
        with pytest.raises(InvalidInput) as e:
            spec_build(FFDSurface, spec)
        assert (e.value.code, e.value.field) == (code, field), (code, str(e.value))
