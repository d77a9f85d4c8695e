"""Tensor-product Bézier surfaces against math-spec §1–§2 test vectors and invariants."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge import build
from surfbridge.converters.core.bezier import BezierSurface, bicubic_matrix_form, split_net
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.examples import example

TV11 = np.array([[0, 10, 20, 30], [1, 12, 23, 34], [2, 16, 30, 44], [3, 22, 41, 60]], dtype=float)


def surface_split_half(p: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The text's SurfaceSplit procedure at (½, ½), as corrected in math-spec §1.4 (errata E2, E3).

    Written as the text writes it (in-place averaging with the Q/W bookkeeping): a second,
    independent implementation that the library's ``split_net`` must equal.
    """
    m, n = p.shape[0] - 1, p.shape[1] - 1
    w = np.array(p, dtype=np.float64, copy=True)
    q = np.zeros_like(w)
    for j in range(n + 1):
        for i in range(m):
            q[i, j] = w[0, j]
            for r in range(m - i):
                w[r, j] = (w[r, j] + w[r + 1, j]) / 2.0
        q[m, j] = w[0, j]
    g = np.zeros_like(w)
    rr = np.zeros_like(w)
    for i in range(m + 1):
        for j in range(n):
            g[i, j] = q[i, 0]
            rr[i, j] = w[i, 0]
            for r in range(n - j):
                q[i, r] = (q[i, r] + q[i, r + 1]) / 2.0
                w[i, r] = (w[i, r] + w[i, r + 1]) / 2.0
        g[i, n] = q[i, 0]
        rr[i, n] = w[i, 0]
    # Step 2 leaves Q = u∈[0,½] half and W = u∈[½,1] half; step 3 splits each in v:
    # G, Q ← lower / upper v of the first half; R, W ← lower / upper v of the second.
    return g, q, rr, w


def test_tv11_matrix_form_and_erratum_e1() -> None:
    assert bicubic_matrix_form(TV11, 0.3, 0.7) == pytest.approx(24.924, abs=1e-12)
    # the text's U M P^T M^T V^T gives 15.636 (wrong)
    assert bicubic_matrix_form(TV11.T, 0.3, 0.7) == pytest.approx(15.636, abs=1e-12)
    net = np.stack([np.zeros((4, 4)), np.zeros((4, 4)), TV11], axis=-1)
    s = BezierSurface(net)
    assert s.evaluate([0.3], [0.7])["points"][0, 2] == pytest.approx(24.924, abs=1e-12)


def test_tv12_degree_elevation() -> None:
    p = np.array([[(0, 0, 0), (1, 0, 2), (2, 0, 0)], [(0, 1, 1), (1, 1, 3), (2, 1, -1)]], dtype=float)
    s = BezierSurface(p)
    e = s.elevate(1, 1)
    expect = np.array(
        [
            [(0, 0, 0), (2 / 3, 0, 4 / 3), (4 / 3, 0, 4 / 3), (2, 0, 0)],
            [(0, 0.5, 0.5), (2 / 3, 0.5, 11 / 6), (4 / 3, 0.5, 1.5), (2, 0.5, -0.5)],
            [(0, 1, 1), (2 / 3, 1, 7 / 3), (4 / 3, 1, 5 / 3), (2, 1, -1)],
        ]
    )
    assert np.allclose(e.poles, expect, atol=1e-14)
    for surf in (s, e):
        pts = surf.evaluate([0.3, 0.9], [0.7, 0.15])["points"]
        assert np.allclose(pts, [[1.4, 0.3, 0.846], [0.3, 0.9, 1.3695]], atol=1e-12)


def test_tv13_surface_split_corrected() -> None:
    p = np.array([[0, 1], [4, 2], [8, 16]], dtype=float)
    g, q, r, w = surface_split_half(p)
    assert g.tolist() == [[0, 0.5], [2, 1.75], [4, 4.625]]
    assert q.tolist() == [[0.5, 1], [1.75, 1.5], [4.625, 5.25]]
    assert r.tolist() == [[4, 4.625], [6, 7.5], [8, 12]]
    assert w.tolist() == [[4.625, 5.25], [7.5, 9], [12, 16]]
    for a, b in zip(split_net(p, 0.5, 0.5), (g, q, r, w), strict=True):
        assert np.allclose(a, b, atol=1e-15)


def test_tv14_twist_and_normal() -> None:
    s = build(example("twist_net"))
    d = s.derivatives(np.array([0.37, 0.0]), np.array([0.61, 0.0]), 2)
    assert np.allclose(d[0, 0, 0], [1.11, 1.22, 0.0372424], atol=1e-12)
    assert np.allclose(d[1, 1, 1], [0, 0, 0.6], atol=1e-12)
    assert np.allclose(np.cross(d[0, 1, 0], d[0, 0, 1]), [-0.81312, 0.666, 6], atol=1e-12)


def test_saddle_is_hyperbolic_paraboloid(rng: np.random.Generator) -> None:
    s = build(example("bilinear_saddle"))
    x, y, z = s.evaluate(rng.uniform(size=100), rng.uniform(size=100))["points"].T
    assert np.allclose((x + z) * (y + z), z, atol=1e-15)


def test_octant_and_hemisphere_vectors() -> None:
    o = build(example("sphere_octant_bezier"))
    pts = o.evaluate([0.3, 0.5, 0.1], [0.6, 0.5, 0.9])["points"]
    assert np.allclose(
        pts,
        [
            [0.5214726906959, 0.7303076680845, 0.4412674277526],
            [0.5, 0.5, 0.7071067811865],
            [0.1433896392611, 0.9789983417013, 0.1449194890232],
        ],
        atol=1e-12,
    )
    h = build(example("hemisphere_bezier"))
    pts = h.evaluate([0.3, 0.5, 0.2], [0.6, 0.5, 0.1])["points"]
    assert np.allclose(
        pts,
        [[105 / 377, 252 / 377, -20 / 29], [0, 1, 0], [-0.4591104734577, 0.103299856528, -0.8823529411765]],
        atol=1e-12,
    )
    g = np.linspace(0, 1, 13)
    for s in (o, h):
        r = s.evaluate_grid(g, g)["points"]
        assert np.abs(np.sum(r**2, axis=-1) - 1).max() < 1e-14


@settings(max_examples=40, deadline=None)
@given(m=st.integers(1, 6), n=st.integers(1, 6), seed=st.integers(0, 2**31 - 1), rational=st.booleans())
def test_decasteljau_equals_bspline_form_and_invariants(m: int, n: int, seed: int, rational: bool) -> None:
    rng = np.random.default_rng(seed)
    s = BezierSurface(rng.normal(size=(m + 1, n + 1, 3)), rng.uniform(0.2, 5, (m + 1, n + 1)) if rational else None)
    u, v = rng.uniform(size=25), rng.uniform(size=25)
    d = s.derivatives(u, v, 2)
    assert np.allclose(d, s.as_bspline().derivatives(u, v, 2), atol=1e-9 * max(1, np.abs(d).max()))
    assert np.allclose(
        s.derivatives_grid(u[:5], v[:4], 2),
        s.as_bspline().derivatives_grid(u[:5], v[:4], 2),
        atol=1e-9 * max(1, np.abs(d).max()),
    )
    # corner interpolation and boundary curve
    c = s.evaluate([0, 1, 0, 1], [0, 0, 1, 1])["points"]
    assert np.allclose(c, s.poles[[0, -1, 0, -1], [0, 0, -1, -1]], atol=1e-12)
    # elevation and subdivision leave the surface unchanged
    e = s.elevate(1, 2)
    assert np.allclose(e.evaluate(u, v)["points"], d[:, 0, 0], atol=1e-12)
    g, k = rng.uniform(0.1, 0.9, 2)
    G, Q, R, W = s.split(g, k)
    a, b = rng.uniform(size=10), rng.uniform(size=10)
    ref = s.evaluate
    assert np.allclose(G.evaluate(a, b)["points"], ref(a * g, b * k)["points"], atol=1e-12)
    assert np.allclose(Q.evaluate(a, b)["points"], ref(a * g, k + b * (1 - k))["points"], atol=1e-12)
    assert np.allclose(R.evaluate(a, b)["points"], ref(g + a * (1 - g), b * k)["points"], atol=1e-12)
    assert np.allclose(W.evaluate(a, b)["points"], ref(g + a * (1 - g), k + b * (1 - k))["points"], atol=1e-12)
    # affine invariance
    A = rng.normal(size=(3, 3))
    t = rng.normal(size=3)
    moved = BezierSurface(s.poles @ A.T + t, s.weights)
    assert np.allclose(moved.evaluate(u, v)["points"], d[:, 0, 0] @ A.T + t, atol=1e-10)


def test_bilinear_precision_every_degree(rng: np.random.Generator) -> None:
    for m in range(1, 6):
        for n in range(1, 6):
            c = rng.normal(size=(4, 3))
            X = lambda a, b, c=c: c[0] + a[..., None] * c[1] + b[..., None] * c[2] + (a * b)[..., None] * c[3]  # noqa: E731
            i, j = np.meshgrid(np.arange(m + 1) / m, np.arange(n + 1) / n, indexing="ij")
            s = BezierSurface(X(i, j))
            u, v = rng.uniform(size=20), rng.uniform(size=20)
            assert np.allclose(s.evaluate(u, v)["points"], X(u, v), atol=1e-13)


@pytest.mark.parametrize(
    ("spec", "code", "field"),
    [
        ({"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0]]]}, "ragged_array", ("poles",)),
        (
            {"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, float("nan")]]]},
            "not_finite",
            ("poles", 1),
        ),
        ({"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]]]}, "degree_out_of_range", ("poles",)),
        ({"kind": "bezier", "poles": [[[0, 0], [1, 0]], [[0, 1], [1, 1]]]}, "bad_shape", ("poles",)),
        (
            {"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, 0]]], "weights": [[1, 1], [1, 0]]},
            "weight_not_positive",
            ("weights", 1),
        ),
        ({"kind": "bezier", "poles": np.zeros((27, 2, 3)).tolist()}, "degree_out_of_range", ("poles",)),
        ({"kind": "nurbs"}, "schema_union_tag_invalid", ()),
    ],
)
def test_bad_bezier_inputs(spec: dict, code: str, field: tuple) -> None:
    with pytest.raises(InvalidInput) as err:
        build(spec)
    assert err.value.code == code
    assert err.value.field == field


def test_split_outside_domain_refused() -> None:
    s = build(example("bilinear_saddle"))
    with pytest.raises(InvalidInput, match="strictly inside"):
        s.split(1.0, 0.5)
