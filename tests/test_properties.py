"""Property-based tests over the kinds (hypothesis, built-in examples and random variants):
affine invariance, convex hull, plane reproduction, patch reproduction, bilinear precision (Ch.9 §2 ex. 2)."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge import KINDS, build
from surfbridge.converters.constructions.coons import EXAMPLES as COONS_EXAMPLES
from surfbridge.converters.constructions.coons import CoonsBiquintic, bezier_boundary_data
from surfbridge.converters.constructions.interpolation import averaged_knots
from surfbridge.converters.core.basis import compress_knots
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.surface import Surface
from surfbridge.converters.examples import EXAMPLES, example
from surfbridge.converters.ops.isocurve import patch_isocurve
from surfbridge.schema import build_curve
from tests.conftest import random_nurbs

from .conftest import spec_build

Spec = dict[str, Any]
SEEDS = st.integers(0, 2**31 - 1)
#: boundary curves map affinely, derivative curves and corner data linearly
_DERIVATIVE_CURVES = (
    "du_at_u0",
    "du_at_u1",
    "dv_at_v0",
    "dv_at_v1",
    "duu_at_u0",
    "duu_at_u1",
    "dvv_at_v0",
    "dvv_at_v1",
)
_CORNER_DATA = ("twists", "duuv_at_corners", "duvv_at_corners", "duuvv_at_corners")
_BOUNDARIES = ("at_u0", "at_u1", "at_v0", "at_v1")


def make(spec: Mapping[str, Any]) -> Surface:
    """converters.kinds.build, with coons_biquintic until the lead registers it."""
    if spec["kind"] == "coons_biquintic" and "coons_biquintic" not in KINDS:
        return spec_build(CoonsBiquintic, spec)
    return build(spec)


def _examples(kind: str) -> list[str]:
    names = [n for n in sorted(EXAMPLES) if EXAMPLES[n][1]()["kind"] == kind]
    return names + [n for n in sorted(COONS_EXAMPLES) if n not in EXAMPLES and COONS_EXAMPLES[n][1]()["kind"] == kind]


def _example(name: str) -> Spec:
    return example(name) if name in EXAMPLES else COONS_EXAMPLES[name][1]()


# ----------------------------------------------------------------- spec transforms
def _curve(spec: Mapping[str, Any], fn: Callable[[np.ndarray], np.ndarray]) -> Spec:
    c = build_curve(spec)
    return BSplineCurve(c.degree, c.knots, c.mults, fn(c.poles), c.weights).to_spec()


def map_spec(spec: Mapping[str, Any], a: np.ndarray, b: np.ndarray) -> Spec:
    """The same construction on the control data mapped by x -> a x + b (vectors by x -> a x)."""
    aff = lambda p: np.asarray(p, dtype=float) @ a.T + b  # noqa: E731
    lin = lambda p: np.asarray(p, dtype=float) @ a.T  # noqa: E731
    out = dict(spec)
    kind = spec["kind"]
    if kind in ("bezier", "bspline"):
        out["poles"] = aff(spec["poles"]).tolist()
    elif kind == "interpolation":
        out["points"] = aff(spec["points"]).tolist()
    elif kind == "skinning":
        out["sections"] = [_curve(c, aff) for c in spec["sections"]]
    elif kind == "translational":
        out["c1"], out["c2"] = _curve(spec["c1"], aff), _curve(spec["c2"], aff)
    elif kind.startswith("coons_"):
        for name in _BOUNDARIES:
            out[name] = _curve(spec[name], aff)
        for name in _DERIVATIVE_CURVES:
            if name in spec:
                out[name] = _curve(spec[name], lin)
        for name in _CORNER_DATA:
            if spec.get(name) is not None:
                out[name] = lin(spec[name]).tolist()
    else:  # pragma: no cover - the strategies only draw the kinds above
        raise AssertionError(kind)
    return out


def _noisy_curve(spec: Mapping[str, Any], r: np.random.Generator, scale: float, keep_ends: bool) -> Spec:
    def move(p: np.ndarray) -> np.ndarray:
        q = p + r.normal(scale=scale, size=p.shape)
        if keep_ends:
            q[0], q[-1] = p[0], p[-1]
        return q

    return _curve(spec, move)


def _random_coons_bilinear(r: np.random.Generator) -> Spec:
    corners = r.normal(size=(2, 2, 3)) + np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]])

    def side(a: np.ndarray, b: np.ndarray) -> Spec:
        p = int(r.integers(1, 5))
        n = p + 1 + int(r.integers(0, 3))
        t = np.linspace(0, 1, n)[:, None]
        poles = (1 - t) * a + t * b + r.normal(scale=0.2, size=(n, 3))
        poles[0], poles[-1] = a, b
        inner = np.sort(r.uniform(0.1, 0.9, n - p - 1))
        knots = [0.0] * (p + 1) + inner.tolist() + [1.0] * (p + 1)
        w = r.uniform(0.5, 2.0, n).tolist() if r.random() < 0.3 else None
        return {"kind": "bspline_curve", "degree": p, "knot_vector": knots, "poles": poles.tolist(), "weights": w}

    c = corners
    return {
        "kind": "coons_bilinear",
        "at_u0": side(c[0, 0], c[0, 1]),
        "at_u1": side(c[1, 0], c[1, 1]),
        "at_v0": side(c[0, 0], c[1, 0]),
        "at_v1": side(c[0, 1], c[1, 1]),
    }


def _grid_net(r: np.random.Generator, m: int, n: int, noise: float = 0.3) -> np.ndarray:
    i, j = np.meshgrid(np.arange(m + 1) / m, np.arange(n + 1) / n, indexing="ij")
    return np.stack([i, j, 0 * i], -1) + r.normal(scale=noise, size=(m + 1, n + 1, 3))


def variant(kind: str, r: np.random.Generator, general_affine: bool = True) -> Spec:
    """A built-in example of ``kind`` or a random construction, with random perturbations of its data.

    ``general_affine``: give interpolation / skinning parameters that do not depend on the data (uniform
    or the example's own), since chord-length parameters are invariant under similarities only.
    """
    names = _examples(kind)
    use_example = bool(names) and r.random() < 0.5
    if kind == "bezier":
        if use_example:
            s = _example(str(r.choice(names)))
            poles = np.asarray(s["poles"], dtype=float)
            s["poles"] = (poles + r.normal(scale=0.05, size=poles.shape)).tolist()
            if s.get("weights") is not None:
                s["weights"] = (np.asarray(s["weights"]) * r.uniform(0.8, 1.25, np.shape(s["weights"]))).tolist()
            return s
        m, n = (int(x) for x in r.integers(1, 7, 2))
        w = r.uniform(0.3, 3.0, (m + 1, n + 1)).tolist() if r.random() < 0.5 else None
        return {"kind": "bezier", "poles": _grid_net(r, m, n).tolist(), "weights": w}
    if kind == "bspline":
        if use_example:
            s = _example(str(r.choice(names)))
            poles = np.asarray(s["poles"], dtype=float)
            s["poles"] = (poles + r.normal(scale=0.05, size=poles.shape)).tolist()
            return s
        return random_nurbs(r, int(r.integers(1, 5)), int(r.integers(1, 5)), rational=bool(r.random() < 0.5)).to_spec()
    if kind == "translational":
        s = _example(str(r.choice(names)))
        c1 = build_curve(_noisy_curve(s["c1"], r, 0.1, keep_ends=False))
        c2 = build_curve(_noisy_curve(s["c2"], r, 0.1, keep_ends=False))
        poles2 = np.array(c2.poles)
        poles2[0] = c1.poles[0]  # c1(0) = c2(0)
        return {
            "kind": "translational",
            "c1": c1.to_spec(),
            "c2": BSplineCurve(c2.degree, c2.knots, c2.mults, poles2, c2.weights).to_spec(),
        }
    if kind == "coons_bilinear":
        if use_example:
            s = _example(str(r.choice(names)))
            return {**s, **{n: _noisy_curve(s[n], r, 0.05, keep_ends=True) for n in _BOUNDARIES}}
        return _random_coons_bilinear(r)
    if kind in ("coons_bicubic", "coons_biquintic"):
        if use_example:
            return _example(str(r.choice(names)))
        m, n = (int(x) for x in r.integers(2, 7, 2))
        return bezier_boundary_data(_grid_net(r, m, n), order=1 if kind == "coons_bicubic" else 2)
    if kind == "interpolation":
        if use_example:
            s = _example(str(r.choice(names)))
            pts = np.asarray(s["points"], dtype=float)
            s["points"] = (pts + r.normal(scale=0.02, size=pts.shape)).tolist()
        else:
            m, n = (int(x) for x in r.integers(2, 7, 2))
            method = str(r.choice(["bezier", "bspline"]))
            s = {"kind": "interpolation", "method": method, "points": _grid_net(r, m, n, 0.1).tolist()}
        if general_affine and "u_params" not in s:
            s["parametrization"] = "uniform"
        return s
    if kind == "skinning":
        s = _example(str(r.choice(names)))
        s["sections"] = [_noisy_curve(c, r, 0.05, keep_ends=False) for c in s["sections"]]
        if general_affine and "u_params" not in s:
            s["parametrization"] = "uniform"
        return s
    raise AssertionError(kind)  # pragma: no cover


AFFINE_KINDS = [
    "bezier",
    "bspline",
    "translational",
    "coons_bilinear",
    "coons_bicubic",
    "coons_biquintic",
    "interpolation",
    "skinning",
]


def _params(s: Surface, r: np.random.Generator, k: int = 40) -> tuple[np.ndarray, np.ndarray]:
    (u0, u1), (v0, v1) = s.domain()
    u, v = u0 + (u1 - u0) * r.uniform(size=k), v0 + (v1 - v0) * r.uniform(size=k)
    u[:4], v[:4] = [u0, u1, u0, u1], [v0, v0, v1, v1]  # the corners too
    return u, v


def _random_affine(r: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    a = r.normal(size=(3, 3)) + 2.0 * np.eye(3)
    while abs(np.linalg.det(a)) < 0.2:
        a = r.normal(size=(3, 3)) + 2.0 * np.eye(3)
    return a, r.normal(scale=3.0, size=3)


# ----------------------------------------------------------------- (a) affine invariance
@settings(max_examples=40, deadline=None)
@given(seed=SEEDS, kind=st.sampled_from(AFFINE_KINDS))
def test_affine_invariance(seed: int, kind: str) -> None:
    """Mapping the control data (poles, curves, points, sections; derivative data by the linear part)
    maps the native surface points and derivatives by the same map."""
    r = np.random.default_rng(seed)
    spec = variant(kind, r)
    a, b = _random_affine(r)
    s, t = make(spec), make(map_spec(spec, a, b))
    u, v = _params(s, r)
    ds, dt = s.derivatives(u, v, 1), t.derivatives(u, v, 1)
    scale = max(1.0, float(np.abs(dt).max()))
    assert np.abs(dt[:, 0, 0] - (ds[:, 0, 0] @ a.T + b)).max() <= 1e-11 * scale
    assert np.abs(dt[:, 1, 0] - ds[:, 1, 0] @ a.T).max() <= 1e-10 * scale
    assert np.abs(dt[:, 0, 1] - ds[:, 0, 1] @ a.T).max() <= 1e-10 * scale


@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, kind=st.sampled_from(["interpolation", "skinning"]))
def test_similarity_invariance_with_chord_length_parameters(seed: int, kind: str) -> None:
    """Chord-length / centripetal parameters are invariant under similarities (rotation, uniform scale, shift)."""
    r = np.random.default_rng(seed)
    spec = variant(kind, r, general_affine=False)
    spec.pop("u_params", None)
    spec.pop("v_params", None)
    spec["parametrization"] = str(r.choice(["chord_length", "centripetal"]))
    q, _ = np.linalg.qr(r.normal(size=(3, 3)))
    a, b = float(r.uniform(0.2, 5.0)) * q, r.normal(scale=3.0, size=3)
    s, t = make(spec), make(map_spec(spec, a, b))
    u, v = _params(s, r)
    ref = s.derivatives(u, v, 0)[:, 0, 0] @ a.T + b
    assert np.abs(t.derivatives(u, v, 0)[:, 0, 0] - ref).max() <= 1e-11 * max(1.0, np.abs(ref).max())


@settings(max_examples=15, deadline=None)
@given(seed=SEEDS)
def test_function_surface_keeps_its_graph_form_under_graph_affine_maps(seed: int) -> None:
    """z = f(x, y) is not affine invariant in general (a rotation breaks the graph form); maps
    x' = sx x + tx, y' = sy y + ty (sx, sy > 0), z' = α z + β x + γ y + δ keep it: the coefficients
    become α b_ij + β x_i + γ y_j + δ on the mapped ranges (linear precision), and the points follow."""
    r = np.random.default_rng(seed)
    spec = _example("function_bicubic")
    coef = np.asarray(spec["coefficients"], dtype=float) + r.normal(scale=0.1, size=(4, 4))
    sx, sy = r.uniform(0.3, 3.0, 2)
    tx, ty, alpha, beta, gamma, delta = r.normal(size=6)
    (x0, x1), (y0, y1) = spec["x_range"], spec["y_range"]
    m, n = coef.shape[0] - 1, coef.shape[1] - 1
    xi = x0 + np.arange(m + 1) / m * (x1 - x0)
    yj = y0 + np.arange(n + 1) / n * (y1 - y0)
    mapped = {
        "kind": "function",
        "coefficients": (alpha * coef + beta * xi[:, None] + gamma * yj[None, :] + delta).tolist(),
        "x_range": [sx * x0 + tx, sx * x1 + tx],
        "y_range": [sy * y0 + ty, sy * y1 + ty],
    }
    s = make({**spec, "coefficients": coef.tolist()})
    t = make(mapped)
    u, v = _params(s, r)
    p = s.derivatives(u, v, 0)[:, 0, 0]
    want = np.stack(
        [sx * p[:, 0] + tx, sy * p[:, 1] + ty, alpha * p[:, 2] + beta * p[:, 0] + gamma * p[:, 1] + delta], -1
    )
    assert np.abs(t.derivatives(u, v, 0)[:, 0, 0] - want).max() <= 1e-12 * max(1.0, np.abs(want).max())


# ----------------------------------------------------------------- (b) convex hull
def _hull_violation(s: Surface, r: np.random.Generator, directions: int = 200) -> float:
    """max over samples and random directions d of d·x - max_i d·P_i (P: poles of the sample's patch), / size,
    less the conversion's own reported error (an approximation's poles bound the approximation)."""
    conv = s.to_bspline()
    u, v = s.samples(13)
    x = s.derivatives(u, v, 0)[:, 0, 0]
    idx, _, _ = conv.param_map(u, v)
    d = r.normal(size=(directions, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    worst = -np.inf
    for k in np.unique(idx):
        poles = conv.patches[int(k)].poles.reshape(-1, 3)
        support = (poles @ d.T).max(axis=0)
        worst = max(worst, float((x[idx == k] @ d.T - support).max()))
    return (worst - conv.max_error) / s.size()


HULL_KINDS = ["bezier", "bspline", "translational", "coons_bilinear", "coons_bicubic", "coons_biquintic"]
HULL_KINDS += ["interpolation", "skinning"]


@settings(max_examples=30, deadline=None)
@given(seed=SEEDS, kind=st.sampled_from(HULL_KINDS))
def test_convex_hull_of_the_converted_poles(seed: int, kind: str) -> None:
    """Native points lie in the convex hull of the converted patch's poles (support functions; rational
    variants have positive weights, for which the property holds as well)."""
    r = np.random.default_rng(seed)
    s = make(variant(kind, r))
    assert _hull_violation(s, r) <= 1e-12


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_convex_hull_for_every_example(name: str, rng: np.random.Generator) -> None:
    """Every built-in example (revolution, spheres and tori included: their weights are positive)."""
    assert _hull_violation(make(_example(name)), rng, 64) <= 1e-12


def test_hull_test_is_not_vacuous(rng: np.random.Generator) -> None:
    """A point pushed off the surface is caught: the support test fails for points outside the hull."""
    s = build(example("bilinear_saddle"))
    poles = s.to_bspline().patches[0].poles.reshape(-1, 3)
    d = rng.normal(size=(200, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    outside = poles.mean(axis=0) + 2.0 * s.size() * np.array([0.0, 0.0, 1.0])
    assert float((outside @ d.T - (poles @ d.T).max(axis=0)).max()) > 0.5 * s.size()


# ----------------------------------------------------------------- (c) plane reproduction
PLANE_KINDS = ["bezier", "bspline", "translational", "coons_bilinear", "coons_bicubic", "coons_biquintic"]
PLANE_KINDS += ["interpolation", "skinning"]


@settings(max_examples=30, deadline=None)
@given(seed=SEEDS, kind=st.sampled_from(PLANE_KINDS))
def test_plane_reproduction(seed: int, kind: str) -> None:
    """Data in a plane (random data projected onto a random plane, derivative data by the linear part) give
    a surface in that plane: native points, first derivatives and the converted poles."""
    r = np.random.default_rng(seed)
    spec = variant(kind, r, general_affine=bool(r.random() < 0.5))
    q, _ = np.linalg.qr(r.normal(size=(3, 3)))
    normal, origin = q[:, 2], r.normal(size=3)
    proj = np.eye(3) - np.outer(normal, normal)
    a = proj @ (r.normal(size=(3, 3)) + 2 * np.eye(3))  # singular: normal·(a x + origin) = normal·origin
    s = make(map_spec(spec, a, origin))
    u, v = _params(s, r)
    d = s.derivatives(u, v, 1)
    size = s.size()
    assert np.abs((d[:, 0, 0] - origin) @ normal).max() <= 1e-12 * max(1.0, size)
    assert np.abs(d[:, 1, 0] @ normal).max() <= 1e-11 * max(1.0, np.abs(d[:, 1, 0]).max())
    assert np.abs(d[:, 0, 1] @ normal).max() <= 1e-11 * max(1.0, np.abs(d[:, 0, 1]).max())
    poles = np.concatenate([p.poles.reshape(-1, 3) for p in s.to_bspline().patches])
    assert np.abs((poles - origin) @ normal).max() <= 1e-11 * max(1.0, size)


@settings(max_examples=10, deadline=None)
@given(seed=SEEDS)
def test_plane_reproduction_function(seed: int) -> None:
    """Coefficients b_ij = α + β x_i + γ y_j (data on a plane) give the plane z = α + β x + γ y."""
    r = np.random.default_rng(seed)
    m, n = (int(x) for x in r.integers(1, 8, 2))
    alpha, beta, gamma = r.normal(size=3)
    x0, y0 = r.normal(size=2)
    x1, y1 = x0 + r.uniform(0.5, 3), y0 + r.uniform(0.5, 3)
    xi, yj = x0 + np.arange(m + 1) / m * (x1 - x0), y0 + np.arange(n + 1) / n * (y1 - y0)
    coef = alpha + beta * xi[:, None] + gamma * yj[None, :]
    s = make({"kind": "function", "coefficients": coef.tolist(), "x_range": [x0, x1], "y_range": [y0, y1]})
    p = s.derivatives(*_params(s, r), 0)[:, 0, 0]
    assert np.abs(p[:, 2] - (alpha + beta * p[:, 0] + gamma * p[:, 1])).max() <= 1e-13 * max(1.0, np.abs(p).max())


# ----------------------------------------------------------------- (d) patch reproduction
@settings(max_examples=20, deadline=None)
@given(seed=SEEDS, order=st.sampled_from([0, 1, 2]))
def test_coons_patch_reproduces_the_bezier_patch_it_was_built_from(seed: int, order: int) -> None:
    """The bilinear / bicubic / biquintic Coons patch of the boundary (and cross-derivative) data of a random
    bilinear / bicubic / biquintic Bézier patch is that patch (native and converted)."""
    r = np.random.default_rng(seed)
    deg = 2 * order + 1
    net = _grid_net(r, deg, deg)
    f = BSplineSurface(deg, deg, [0, 1], [deg + 1] * 2, [0, 1], [deg + 1] * 2, net)
    if order == 0:
        bez = lambda p: {"kind": "bezier_curve", "poles": np.asarray(p).tolist()}  # noqa: E731
        spec: Spec = {
            "kind": "coons_bilinear",
            "at_u0": bez(net[0]),
            "at_u1": bez(net[-1]),
            "at_v0": bez(net[:, 0]),
            "at_v1": bez(net[:, -1]),
        }
    else:
        spec = bezier_boundary_data(net, order=order)
        if r.random() < 0.5:  # the corner data are optional: the curves imply them
            for name in _CORNER_DATA:
                spec.pop(name, None)
    s = make(spec)
    u, v = _params(s, r)
    ref = f.derivatives(u, v, 1)
    scale = max(1.0, float(np.abs(ref).max()))
    assert np.abs(s.derivatives(u, v, 1) - ref).max() <= 1e-12 * scale
    assert np.abs(s.to_bspline().patches[0].derivatives(u, v, 1) - ref).max() <= 1e-12 * scale


def _sorted_params(r: np.random.Generator, n: int) -> list[float]:
    inner = np.sort(r.uniform(0.05, 0.95, n - 2))
    while inner.size > 1 and np.diff(inner).min() < 0.05:
        inner = np.sort(r.uniform(0.05, 0.95, n - 2))
    return [0.0, *inner.tolist(), 1.0]


@settings(max_examples=20, deadline=None)
@given(seed=SEEDS, method=st.sampled_from(["bezier", "bspline"]))
def test_interpolation_reproduces_a_surface_of_its_own_space(seed: int, method: str) -> None:
    """Points sampled from f at the data parameters, f in the interpolant's space (Bézier of degree (m, n);
    B-spline with the averaged knots of the parameters), are interpolated by f itself."""
    r = np.random.default_rng(seed)
    nu, nv = (int(x) for x in r.integers(3, 8, 2))
    u_params, v_params = _sorted_params(r, nu), _sorted_params(r, nv)
    if method == "bezier":
        p, q = nu - 1, nv - 1
        f = BSplineSurface(p, q, [0, 1], [nu, nu], [0, 1], [nv, nv], _grid_net(r, p, q))
    else:
        p, q = min(3, nu - 1), min(int(r.integers(1, 4)), nv - 1)
        f = BSplineSurface.from_flat(
            p,
            q,
            averaged_knots(np.array(u_params), p),
            averaged_knots(np.array(v_params), q),
            _grid_net(r, nu - 1, nv - 1),
        )
    uu, vv = np.meshgrid(u_params, v_params, indexing="ij")
    points = f.derivatives(uu.ravel(), vv.ravel(), 0)[:, 0, 0].reshape(nu, nv, 3)
    spec: Spec = {
        "kind": "interpolation",
        "method": method,
        "points": points.tolist(),
        "u_params": u_params,
        "v_params": v_params,
        "u_degree": p,
        "v_degree": q,
    }
    s = make(spec)
    u, v = _params(s, r)
    ref = f.derivatives(u, v, 1)
    assert np.abs(s.derivatives(u, v, 1) - ref).max() <= 1e-10 * max(1.0, np.abs(ref).max())


@settings(max_examples=15, deadline=None)
@given(seed=SEEDS, rational=st.booleans())
def test_skinning_reproduces_a_surface_of_its_own_space(seed: int, rational: bool) -> None:
    """Sections that are iso-curves f(u_k, ·) of f, f's u-knots the averaged knots of u_k: skinning gives f
    (rational f on homogeneous poles)."""
    r = np.random.default_rng(seed)
    n_sec = int(r.integers(3, 7))
    p = min(int(r.integers(1, 4)), n_sec - 1)
    u_params = _sorted_params(r, n_sec)
    g = random_nurbs(r, 1, int(r.integers(1, 4)), rational=rational)  # borrow random v-knots and weights
    nv = g.shape[1]
    net = _grid_net(r, n_sec - 1, nv - 1)
    w = r.uniform(0.5, 2.0, (n_sec, nv)) if rational else None
    f = BSplineSurface(
        p, g.v_degree, *compress_knots(averaged_knots(np.array(u_params), p)), g.v_knots, g.v_mults, net, w
    )
    sections = [patch_isocurve(f, "u", x).to_spec() for x in u_params]
    s = make({"kind": "skinning", "sections": sections, "u_params": u_params, "u_degree": p})
    u, v = _params(s, r)
    ref = f.derivatives(u, v, 1)
    assert np.abs(s.derivatives(u, v, 1) - ref).max() <= 1e-10 * max(1.0, np.abs(ref).max())


# ----------------------------------------------------------------- (e) bilinear precision (Ch.9 §2 exercise 2)
@settings(max_examples=40, deadline=None)
@given(seed=SEEDS, m=st.integers(1, 15), n=st.integers(1, 15))
def test_bilinear_precision(seed: int, m: int, n: int) -> None:
    """P_ij = X(i/m, j/n) for a bilinear X: the Bézier surface of degree (m, n) is X, for every m, n
    (Σ_i (i/m) B_i^m(u) = u; the tensor product of the two linear-precision identities)."""
    r = np.random.default_rng(seed)
    c = r.normal(size=(2, 2, 3))

    def x(u: np.ndarray, v: np.ndarray) -> np.ndarray:
        uu, vv = np.asarray(u)[..., None], np.asarray(v)[..., None]
        return (1 - uu) * (1 - vv) * c[0, 0] + uu * (1 - vv) * c[1, 0] + (1 - uu) * vv * c[0, 1] + uu * vv * c[1, 1]

    i, j = np.meshgrid(np.arange(m + 1) / m, np.arange(n + 1) / n, indexing="ij")
    s = make({"kind": "bezier", "poles": x(i, j).tolist()})
    u, v = r.uniform(size=50), r.uniform(size=50)
    ref = x(u, v)
    scale = max(1.0, float(np.abs(c).max()))
    assert np.abs(s.derivatives(u, v, 0)[:, 0, 0] - ref).max() <= 1e-14 * scale * max(m, n)
    assert np.abs(s.to_bspline().patches[0].derivatives(u, v, 0)[:, 0, 0] - ref).max() <= 1e-14 * scale * max(m, n)
    # the twist is the bilinear one everywhere: S_uv = c11 - c10 - c01 + c00
    assert (
        np.abs(s.derivatives(u, v, 2)[:, 1, 1] - (c[1, 1] - c[1, 0] - c[0, 1] + c[0, 0])).max() <= 1e-12 * scale * m * n
    )
