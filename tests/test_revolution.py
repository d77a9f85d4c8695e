"""Surfaces of revolution and the torus: math-spec TVs (§2.3–2.5, §4), native vs exact patches, OCCT oracles,
closed forms, watertight shells, bad inputs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from surfbridge.converters.constructions.revolution import (
    EXAMPLES,
    TAU,
    Arc,
    CircleScheme,
    RevolutionSurface,
    TorusSurface,
    bicubic_circle,
    bicubic_half_revolution_net,
    bicubic_revolution_net,
    biquadratic_circle,
    biquadratic_revolution_net,
    nine_point_circle,
    seven_point_circle,
)
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.surface import Conversion
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build

SQ2 = math.sqrt(2.0)


def build(spec: dict) -> RevolutionSurface | TorusSurface:
    return spec_build(TorusSurface, spec) if spec["kind"] == "torus" else spec_build(RevolutionSurface, spec)


def patch_derivatives(conv: Conversion, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
    """The converted patches' derivatives (BSplineSurface's Cox-de Boor) in the construction's parameters."""
    idx, pu, pv = conv.param_map(u, v)
    su, sv = (np.ones(u.size), np.ones(u.size)) if conv.scales is None else conv.scales(u, v)
    out = np.zeros((u.size, nder + 1, nder + 1, 3))
    for k in np.unique(idx):
        sel = idx == k
        out[sel] = conv.patches[int(k)].derivatives(pu[sel], pv[sel], nder)
    i, j = np.arange(nder + 1)[:, None], np.arange(nder + 1)[None, :]
    return out * (su[:, None, None] ** i * sv[:, None, None] ** j)[..., None]


def circle_curve(seg) -> BSplineCurve:  # type: ignore[no-untyped-def]
    pts = np.c_[seg.points, np.zeros(len(seg.weights))]
    return BSplineCurve(seg.degree, np.array(seg.knots), np.array(seg.mults), pts, seg.weights)


def vase(**kw: object) -> dict:
    spec = EXAMPLES["revolution_vase_seven_point"][1]()
    spec.update(kw)
    return spec


# ----------------------------------------------------------------- circles (§4.1, §4.2, TV-4.1)
def test_tv_4_1_seven_point_circle_native_and_bspline() -> None:
    scheme = seven_point_circle()
    u = np.array([0.1, 0.25, 0.3, 0.6, 0.8])
    expected = np.array([(15 / 17, 8 / 17), (0.0, 1.0), (-5 / 13, 12 / 13), (-15 / 17, -8 / 17), (5 / 13, -12 / 13)])
    native = scheme.circle.unit(u, 0)[:, 0]
    spline = circle_curve(scheme.segments[0])(u)[:, :2]
    assert np.abs(native - expected).max() <= 1e-15
    assert np.abs(spline - expected).max() <= 1e-15
    uu = np.linspace(0, 1, 101)
    assert np.abs(np.linalg.norm(scheme.circle.unit(uu, 0)[:, 0], axis=-1) - 1).max() < 5e-16
    assert np.abs(np.linalg.norm(circle_curve(scheme.segments[0])(uu)[:, :2], axis=-1) - 1).max() < 5e-16
    # the text's points and weights (erratum E19)
    seg = scheme.segments[0]
    assert seg.points.tolist() == [[1, 0], [1, 1], [-1, 1], [-1, 0], [-1, -1], [1, -1], [1, 0]]
    assert seg.weights.tolist() == [1, 0.5, 0.5, 1, 0.5, 0.5, 1]
    assert seg.knots == (0.0, 0.25, 0.5, 0.75, 1.0) and seg.mults == (3, 1, 2, 1, 3)


def test_nine_point_circle_tv() -> None:
    scheme = nine_point_circle()
    got = scheme.circle.unit(np.array([0.1]), 0)[0, 0]
    assert np.abs(got - (0.81382603605108, 0.58110858111492)).max() <= 1e-13
    assert np.abs(circle_curve(scheme.segments[0])(0.1)[0, :2] - got).max() <= 1e-15


def test_u_is_not_proportional_to_angle() -> None:
    """The rational parametrization is not arc length: the angle at u = 0.1 is atan2(8, 15), not 0.2π."""
    phi = seven_point_circle().circle.angles(np.array([0.1]), 0)[0, 0]
    assert phi == pytest.approx(math.atan2(8, 15), abs=1e-15)
    assert abs(phi - 0.1 * TAU) > 0.1


@pytest.mark.parametrize(
    "scheme",
    [
        seven_point_circle(),
        nine_point_circle(),
        biquadratic_circle(2.0),
        biquadratic_circle(TAU),
        bicubic_circle(math.pi),
        bicubic_circle(2.0),
        bicubic_circle(TAU),
        bicubic_circle(5.0),
    ],
    ids=lambda s: f"{s.name}-{len(s.segments)}",
)
def test_angle_map_equals_the_circles_control_data(scheme: CircleScheme, rng: np.random.Generator) -> None:
    """Native angle maps (module docstring formula) vs the rational B-spline arcs, derivatives to order 2."""
    u = np.concatenate([rng.uniform(size=200), np.array(scheme.circle.breaks)])
    native = scheme.circle.unit(u, 2)
    breaks = np.array(scheme.segment_breaks)
    k = np.clip(np.searchsorted(breaks, u, side="right") - 1, 0, len(scheme.segments) - 1)
    worst = np.zeros(3)
    for i, seg in enumerate(scheme.segments):
        sel = k == i
        if not sel.any():
            continue
        width = breaks[i + 1] - breaks[i]
        ref = circle_curve(seg).derivatives((u[sel] - breaks[i]) / width, 2)[:, :, :2]
        ref = ref / width ** np.arange(3)[None, :, None]
        scale = np.abs(ref).max(axis=(0, 2))
        worst = np.maximum(worst, np.abs(native[sel] - ref).max(axis=(0, 2)) / scale)
    # second derivatives jump at C1 knots; compare them off the breaks only
    assert worst[0] <= 1e-15 and worst[1] <= 1e-14
    interior = ~np.isin(u, breaks) & ~np.isin(u, scheme.circle.breaks)
    assert interior.sum() >= 150
    assert np.abs(np.linalg.norm(native[:, 0], axis=-1) - 1).max() <= 4e-16


def test_arc_second_derivative_matches_finite_differences() -> None:
    arc = Arc(0.3, 1.4, 1.7)
    t = np.linspace(0.05, 0.95, 7)
    h = 1e-5
    d = arc.angle(t, 2)
    fd1 = (arc.angle(t + h, 0)[:, 0] - arc.angle(t - h, 0)[:, 0]) / (2 * h)
    fd2 = (arc.angle(t + h, 1)[:, 1] - arc.angle(t - h, 1)[:, 1]) / (2 * h)
    assert np.abs(d[:, 1] - fd1).max() <= 1e-9
    assert np.abs(d[:, 2] - fd2).max() <= 1e-8


def test_arc_end_points_are_exact() -> None:
    """The end of an arc is its exactly rounded direction (a pole row is exactly degenerate)."""
    got = Arc(0.0, math.pi / 2).unit(np.array([0.0, 1.0]), 1)
    assert got[0, 0].tolist() == [1.0, 0.0] and got[1, 0].tolist() == [0.0, 1.0]


# ----------------------------------------------------------------- Thm 7.5.1, 7.5.2 (E8), 7.5.3 (E9)
def test_thm_7_5_1_unrotated_octant_tv_2_1() -> None:
    s = 1 / SQ2
    poles, weights = biquadratic_revolution_net([1, 1, 0], [0, 1, 1], [1, s, 1], math.pi / 4)
    assert np.allclose(weights, np.outer([1, s, 1], [1, s, 1]), atol=1e-16)
    got = BezierSurface(poles, weights).derivatives(np.array([0.3]), np.array([0.6]), 0)[0, 0, 0]
    assert np.abs(got - (0.14766862866042, 0.88514238024974, 0.44126742775258)).max() <= 1e-13
    with pytest.raises(InvalidInput, match="0 < θ < π/2") as e:
        biquadratic_revolution_net([1, 1, 0], [0, 1, 1], [1, s, 1], math.pi / 2)
    assert e.value.code == "angle_out_of_range"


def test_thm_7_5_3_tv_2_3_and_common_sign_e9() -> None:
    y, z, g = [0, 2, 2, 0], [-1, -1, 1, 1], [3, 1, 1, 3]
    h = [2, 1, 1 / 3, 1.5]
    poles, weights = bicubic_half_revolution_net(y, z, g, h)
    assert poles[1, 1, 1] == pytest.approx(2 * 2 * SQ2 / 3, abs=1e-14)  # √h(1) = 2√2/3
    assert poles[1, 2, 1] == pytest.approx(2 * 3 * SQ2, abs=1e-14)  # √h(2) = 3√2
    patch = BezierSurface(poles, weights)
    got = patch.derivatives(np.array([0.3]), np.array([0.6]), 0)[0, 0, 0]
    assert np.abs(got - (0.04259634888438, 0.72288401159842, -0.68965517241379)).max() <= 1e-13
    grid = patch.evaluate_grid(np.linspace(0, 1, 11), np.linspace(0, 1, 11))["points"]
    assert np.abs(np.linalg.norm(grid, axis=-1) - 1).max() <= 1e-15
    mixed = BezierSurface(*bicubic_half_revolution_net(y, z, g, h, signs=(1, -1)))
    p = mixed.derivatives(np.array([0.5]), np.array([0.4]), 0)[0, 0, 0]
    assert float(p @ p) - 1 == pytest.approx(-0.595, abs=5e-4)  # mixed signs: not a sphere
    with pytest.raises(InvalidInput, match="h0 h3 = 9 h1 h2") as e:
        bicubic_half_revolution_net(y, z, g, [1, 1, 1, 1])
    assert e.value.code == "bicubic_weight_condition"


def test_thm_7_5_2_corrected_tv_2_4_e8() -> None:
    y, z, g = [1, 1.5, 1.2, 0.6], [0.5, 0.9, 1.6, 2.0], [1, 0.7, 1.3, 1]
    traj = [[1, 0], [1, 2 - SQ2], [2 - SQ2, 1], [0, 1]]
    h = [1, (1 + SQ2) / 3, (1 + SQ2) / 3, 1]
    right = BezierSurface(*bicubic_revolution_net(y, z, g, traj, h))
    got = right.derivatives(np.array([0.4]), np.array([0.7]), 0)[0, 0, 0]
    assert np.abs(got - (0.5337269740693, 1.085404360605, 1.157190635452)).max() <= 1e-12
    gen = BSplineCurve.bezier(np.c_[y, np.zeros(4), z], g)(0.4)[0]
    assert math.hypot(got[0], got[1]) == pytest.approx(gen[0], abs=1e-13)  # radius 1.209531772575 = y(0.4)
    assert got[2] == pytest.approx(gen[2], abs=1e-13)
    literal = BezierSurface(*bicubic_revolution_net(y, z, g, traj, h, literal=True))
    assert literal.derivatives(np.array([0.4]), np.array([0.7]), 0)[0, 0, 0, 2] == pytest.approx(
        1.761956521739, abs=1e-12
    )
    with pytest.raises(InvalidInput) as e:
        bicubic_revolution_net([0, 1, 1, 0], z, g, traj, h)
    assert e.value.code == "zero_start_radius"


def test_revolution_patches_are_the_theorems_nets() -> None:
    """For a generatrix in the xz-plane the pieces equal Thm 7.5.1 / 7.5.3 applied to its poles (turned)."""
    gen = {"kind": "bezier_curve", "poles": [[0.5, 0, 0], [1.5, 0, 0.7], [0.8, 0, 1.2]], "weights": [1, 0.6, 1]}
    x, z, g = [0.5, 1.5, 0.8], [0, 0.7, 1.2], [1, 0.6, 1]
    quad = spec_build(
        RevolutionSurface, {"kind": "revolution", "generatrix": gen, "angle": 1.2, "method": "biquadratic"}
    )
    (patch,) = quad.to_bspline().patches
    poles, weights = biquadratic_revolution_net(x, z, g, 0.6)
    # theorem frame: rotation about z from 90°+θ to 90°−θ; ours runs from 0 to 1.2: turn by θ − 90°, reverse j
    c, s = math.cos(0.6 - math.pi / 2), math.sin(0.6 - math.pi / 2)
    turned = np.stack([c * poles[..., 0] - s * poles[..., 1], s * poles[..., 0] + c * poles[..., 1], poles[..., 2]], -1)
    assert np.abs(patch.poles - np.swapaxes(turned[:, ::-1], 0, 1)).max() <= 1e-15
    assert np.abs(patch.weights - weights[:, ::-1].T).max() <= 1e-15
    half = spec_build(
        RevolutionSurface, {"kind": "revolution", "generatrix": gen, "angle": math.pi, "method": "bicubic"}
    )
    (patch,) = half.to_bspline().patches
    poles, weights = bicubic_half_revolution_net(x, z, g, [1, 1 / 3, 1 / 3, 1])
    # theorem frame runs from −x through +y to +x; ours from +x through +y to −x: mirror x
    mirrored = poles * np.array([-1.0, 1.0, 1.0])
    assert np.abs(patch.poles - np.swapaxes(mirrored, 0, 1)).max() <= 1e-15
    assert np.abs(patch.weights - weights.T).max() <= 1e-15


# ----------------------------------------------------------------- torus (§4.4, TV-4.2..4.4)
@pytest.mark.parametrize(
    ("method", "expected", "shape"),
    [
        ("seven_point", (30 / 13, 16 / 13, 12 / 13), (7, 7)),
        ("nine_point", (2.20236630354092, 1.57258910510655, 0.95586324610697), (9, 9)),
    ],
)
def test_torus_tvs(method: str, expected: tuple[float, float, float], shape: tuple[int, int]) -> None:
    t = TorusSurface(3.0, 1.0, method=method)
    u, v = np.array([0.1]), np.array([0.3])
    assert np.abs(t.derivatives(u, v, 0)[0, 0, 0] - expected).max() <= 1e-13
    (patch,) = t.to_bspline().patches
    assert patch.shape == shape
    assert np.abs(patch.derivatives(u, v, 0)[0, 0, 0] - expected).max() <= 1e-13
    g = np.linspace(0, 1, 13)
    for pts in (t.evaluate_grid(g, g)["points"], patch.evaluate_grid(g, g)["points"]):
        implicit = (np.hypot(pts[..., 0], pts[..., 1]) - 3) ** 2 + pts[..., 2] ** 2 - 1
        assert np.abs(implicit).max() <= 4e-15


def test_torus_7_weights_are_halves_and_root_half_fails_tv_4_3() -> None:
    (patch,) = TorusSurface(3.0, 1.0).to_bspline().patches
    w7 = np.array([1, 0.5, 0.5, 1, 0.5, 0.5, 1])
    assert np.array_equal(patch.weights, np.outer(w7, w7))
    # ω_ij = ω_0j · {1, √2/2} instead of ω_0j · {1, ½}: the revolution factor taken from the 9-point circle
    wrong_w = np.where(w7 == 0.5, math.sqrt(0.5), 1.0)
    wrong = BSplineSurface(
        2, 2, patch.u_knots, patch.u_mults, patch.v_knots, patch.v_mults, patch.poles, np.outer(wrong_w, w7)
    )
    x, y, z = wrong.derivatives(np.array([0.1]), np.array([0.3]), 0)[0, 0, 0]
    deviation = (math.hypot(x, y) - 3) ** 2 + z**2 - 1
    assert deviation == pytest.approx(-0.0464, abs=5e-4)


def test_torus_native_is_the_product_of_circles(rng: np.random.Generator) -> None:
    t = TorusSurface(2.5, 0.75, center=[1.0, -2.0, 0.5], method="seven_point")
    u, v = rng.uniform(size=300), rng.uniform(size=300)
    lon = seven_point_circle().circle.unit(u, 0)[:, 0]
    tube = seven_point_circle().circle.unit(v, 0)[:, 0]
    expected = np.c_[(2.5 + 0.75 * tube[:, :1]) * lon, 0.75 * tube[:, 1]] + [1.0, -2.0, 0.5]
    assert np.abs(t.derivatives(u, v, 0)[:, 0, 0] - expected).max() <= 1e-15 * 4


# ----------------------------------------------------------------- native vs exact patches
ALL_SPECS = {name: builder for name, (_, builder) in EXAMPLES.items()}
ALL_SPECS.update(
    {
        "vase_biquadratic_full": lambda: vase(method="biquadratic"),
        "vase_bicubic_full": lambda: vase(method="bicubic"),
        "vase_bicubic_5rad": lambda: vase(method="bicubic", angle=5.0),
        "vase_auto_quarter": lambda: vase(method="auto", angle=math.pi / 2),
        "vase_tilted_axis": lambda: _tilted_vase(),
    }
)


def _rotation_z_to(d: np.ndarray) -> np.ndarray:
    d = d / np.linalg.norm(d)
    ax = np.cross([0.0, 0.0, 1.0], d)
    s, c = np.linalg.norm(ax), d[2]
    k = ax / s
    kx = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + s * kx + (1 - c) * kx @ kx


TILT = _rotation_z_to(np.array([1.0, 1.0, 1.0]))
SHIFT = np.array([1.0, 2.0, -3.0])


def _tilted_vase() -> dict:
    spec = vase(method="nine_point")
    spec["generatrix"]["poles"] = (np.array(spec["generatrix"]["poles"]) @ TILT.T + SHIFT).tolist()
    spec["axis_origin"] = SHIFT.tolist()
    spec["axis_direction"] = [1.0, 1.0, 1.0]
    return spec


@pytest.mark.parametrize("name", sorted(ALL_SPECS))
def test_native_equals_converted_patches_to_second_order(name: str, rng: np.random.Generator) -> None:
    s = build(ALL_SPECS[name]())
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0
    u, v = rng.uniform(size=400), rng.uniform(size=400)
    native = s.derivatives(u, v, 2)
    spline = patch_derivatives(conv, u, v, 2)
    size = s.size()
    assert np.abs(native[:, 0, 0] - spline[:, 0, 0]).max() <= 1e-14 * size
    for k, l in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        ref = np.abs(native[:, k, l]).max()
        assert np.abs(native[:, k, l] - spline[:, k, l]).max() <= 1e-12 * ref, (k, l)
    assert np.all(native[:, 2, 1:] == 0) and np.all(native[:, 1, 2] == 0)  # k + l > nder stays zero


def test_tilted_axis_is_the_rigid_image(rng: np.random.Generator) -> None:
    flat = build(vase(method="nine_point"))
    tilted = build(_tilted_vase())
    u, v = rng.uniform(size=100), rng.uniform(size=100)
    a, b = flat.derivatives(u, v, 1), tilted.derivatives(u, v, 1)
    assert np.abs(a[:, 0, 0] @ TILT.T + SHIFT - b[:, 0, 0]).max() <= 1e-14 * flat.size()
    assert np.abs(a[:, 1, 0] @ TILT.T - b[:, 1, 0]).max() <= 1e-13


def test_multi_patch_parameter_map() -> None:
    s = build(vase(method="biquadratic", angle=2.0))
    conv = s.to_bspline()
    assert len(conv.patches) == 2
    idx, pu, pv = conv.param_map(np.array([0.0, 0.25, 0.5, 0.75, 1.0]), np.array([0.0, 0.3, 0.3, 0.6, 1.0]))
    assert idx.tolist() == [0, 0, 1, 1, 1]
    assert np.allclose(pu, [0, 0.5, 0, 0.5, 1]) and np.allclose(pv, [0, 0.3, 0.3, 0.6, 1])
    assert conv.scales is not None
    su, sv = conv.scales(np.array([0.2]), np.array([0.7]))
    assert su.tolist() == [2.0] and sv.tolist() == [1.0]
    ku, kv = s.knot_lines()
    assert ku.tolist() == [0.0, 0.5, 1.0] and kv.tolist() == [0.0, 0.4, 0.7, 1.0]


def test_generatrix_domain_other_than_unit_interval() -> None:
    spec = vase()
    spec["generatrix"]["knots"] = [2.0, 3.2, 4.1, 5.0]
    s = build(spec)
    ref = build(vase())
    u, v = np.linspace(0, 1, 7), np.linspace(0, 1, 7)
    assert np.abs(s.derivatives(u, v, 1) - ref.derivatives(u, v, 1)).max() <= 1e-13


def test_closed_form_radius_and_height_on_a_grid() -> None:
    s = build(vase())
    g = np.linspace(0, 1, 31)
    uu, vv = np.meshgrid(g, g, indexing="ij")
    pts = s.evaluate(uu.ravel(), vv.ravel())["points"]
    for name, r in s.closed_form(pts, uu.ravel(), vv.ravel()):
        assert r.max() <= 1e-14 * s.size(), name
    moved = pts * np.array([1.001, 1.001, 1.0])  # 0.1 % further from the axis: the radius check sees it
    radius = dict(s.closed_form(moved, uu.ravel(), vv.ravel()))["radius"]
    assert radius.max() >= 5e-4


# ----------------------------------------------------------------- OCCT cross-check
@pytest.mark.parametrize("name", sorted(ALL_SPECS))
def test_crosscheck_through_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = build(ALL_SPECS[name]())
    rep = crosscheck(s, kernel, samples=17, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    checks = {c.name: c for c in rep.checks}
    oracle = "occt_torus" if isinstance(s, TorusSurface) else "occt_revolution"
    closed = ["closed_form_torus"] if isinstance(s, TorusSurface) else ["closed_form_radius", "closed_form_axial"]
    for key in ["points", "step_roundtrip", "op_elevate", "op_insert_knot", "op_segment", oracle, *closed]:
        assert checks[key].max_deviation <= 1e-12 * rep.size, (key, checks[key])
    assert checks["du"].max_deviation <= 1e-12 and checks["dv"].max_deviation <= 1e-12
    assert checks["normals"].max_deviation <= 1e-9


def test_occt_oracles_see_a_displacement(kernel) -> None:  # type: ignore[no-untyped-def]
    """The oracles are not vacuous: points pushed off the surface by δ report ≈ δ."""
    s = build(vase())
    u, v = np.linspace(0.05, 0.95, 9), np.linspace(0.1, 0.9, 9)
    pts = s.derivatives(u, v, 0)[:, 0, 0]
    (oracle,) = s.oracles()
    assert np.abs(kernel.oracle(oracle.geometry, u, v, pts)).max() <= 1e-14
    radial = pts * np.array([1.0, 1.0, 0.0])
    radial /= np.linalg.norm(radial, axis=-1)[:, None]
    assert np.allclose(kernel.oracle(oracle.geometry, u, v, pts + 1e-3 * radial), 1e-3, rtol=1e-6)
    t = TorusSurface(3.0, 1.0)
    (oracle,) = t.oracles()
    p = t.derivatives(u, v, 0)[:, 0, 0]
    assert np.abs(kernel.oracle(oracle.geometry, u, v, p)).max() <= 1e-14
    ring = 3.0 * p * np.array([1.0, 1.0, 0.0]) / np.hypot(p[:, :1], p[:, 1:2])  # the tube's centre circle
    assert np.allclose(kernel.oracle(oracle.geometry, u, v, p + 0.01 * (p - ring)), 0.01, rtol=1e-9)


def test_full_turn_of_a_semicircle_is_a_closed_watertight_sphere(kernel) -> None:  # type: ignore[no-untyped-def]
    """A profile touching the axis at both ends, turned by two Thm 7.5.3 half turns, sews into a closed shell."""
    import trimesh
    from OCP.BRepCheck import BRepCheck_NoError, BRepCheck_Shell
    from OCP.TopAbs import TopAbs_SHELL
    from OCP.TopoDS import TopoDS

    semicircle = {
        "kind": "bspline_curve",
        "degree": 2,
        "knots": [0.0, 0.5, 1.0],
        "mults": [3, 2, 3],
        "poles": [[0, 0, -1], [1, 0, -1], [1, 0, 0], [1, 0, 1], [0, 0, 1]],
        "weights": [1, 1 / SQ2, 1, 1 / SQ2, 1],
    }
    s = build({"kind": "revolution", "generatrix": semicircle, "method": "bicubic"})
    conv = s.to_bspline()
    assert len(conv.patches) == 2
    g = np.linspace(0, 1, 21)
    pts = s.evaluate_grid(g, g)["points"]
    assert np.abs(np.linalg.norm(pts, axis=-1) - 1).max() <= 1e-15
    shape = kernel.make_shape(conv.patches)
    assert shape.ShapeType() == TopAbs_SHELL
    assert BRepCheck_Shell(TopoDS.Shell(shape)).Closed() == BRepCheck_NoError
    m = kernel.mesh(shape, 0.01, 0.3)
    tm = trimesh.Trimesh(np.array(m.vertices), np.array(m.faces), process=True, validate=True)
    assert tm.is_watertight and tm.is_winding_consistent


# ----------------------------------------------------------------- specs and bad inputs
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_examples_are_json_ready_and_round_trip(name: str) -> None:
    spec = EXAMPLES[name][1]()
    assert json.loads(json.dumps(spec)) == spec
    s = build(spec)
    again = build(json.loads(json.dumps(s.to_spec())))
    assert again.to_spec() == s.to_spec()
    u, v = np.linspace(0, 1, 5), np.linspace(0, 1, 5)
    assert np.array_equal(again.derivatives(u, v, 1), s.derivatives(u, v, 1))


def test_defaults() -> None:
    s = spec_build(RevolutionSurface, {"kind": "revolution", "generatrix": vase()["generatrix"]})
    assert s.to_spec()["angle"] == TAU and s.method == "auto" and s.scheme.name == "seven_point"
    assert s.axis_origin.tolist() == [0, 0, 0] and s.axis_direction.tolist() == [0, 0, 1]
    assert build(vase(angle=2.0, method="auto")).scheme.name == "biquadratic"
    t = spec_build(TorusSurface, {"kind": "torus", "major_radius": 2, "minor_radius": 1})
    assert t.method == "seven_point" and t.center.tolist() == [0, 0, 0]


def test_touching_the_axis_gives_a_collapsed_pole_row() -> None:
    s = build(EXAMPLES["revolution_half_bicubic"][1]())
    (patch,) = s.to_bspline().patches
    assert np.abs(patch.poles[:, 0] - patch.poles[0, 0]).max() == 0.0
    d = s.derivatives(np.linspace(0, 1, 5), np.zeros(5), 1)
    assert np.all(d[:, 1, 0] == 0.0)  # du vanishes exactly on the axis


def _raises(spec: dict, code: str, fld: tuple, match: str, cls: type = RevolutionSurface) -> None:
    with pytest.raises(InvalidInput, match=match) as e:
        spec_build(cls, spec)
    assert e.value.code == code
    assert e.value.field == fld


def test_bad_revolution_inputs() -> None:
    gen = vase()["generatrix"]
    crossing = json.loads(json.dumps(gen))
    crossing["poles"][2] = [-0.5, 0.0, 1.0]
    _raises(
        {**vase(), "generatrix": crossing}, "generatrix_crosses_axis", ("generatrix", "poles", 2), "crosses the axis"
    )
    off = json.loads(json.dumps(gen))
    off["poles"][3] = [0.4, 0.2, 1.5]
    _raises({**vase(), "generatrix": off}, "generatrix_not_planar", ("generatrix", "poles", 3), "plane through")
    on_axis = {"kind": "bezier_curve", "poles": [[0, 0, 0], [0, 0, 1]]}
    _raises({**vase(), "generatrix": on_axis}, "generatrix_on_axis", ("generatrix", "poles"), "lies on the axis")
    _raises(vase(axis_direction=[0, 0, 0]), "zero_axis", ("axis_direction",), "zero vector")
    _raises(vase(axis_direction=[0, 1]), "bad_shape", ("axis_direction",), r"\[x, y, z\]")
    _raises(vase(axis_origin=[0, float("nan"), 0]), "not_finite", ("axis_origin", 1), "finite")
    for angle in (0.0, -1.0):
        _raises(vase(angle=angle), "schema_greater_than", ("angle",), "greater than 0")
    _raises(vase(angle=7.0), "schema_less_than_equal", ("angle",), "less than or equal to 6.28318530718")
    _raises(vase(angle="half"), "schema_float_type", ("angle",), "Input should be a valid number")
    _raises(vase(angle=True), "schema_float_type", ("angle",), "Input should be a valid number")
    _raises(vase(angle=2.0, method="seven_point"), "method_needs_full_turn", ("method",), "full circle")
    _raises(vase(angle=2.0, method="nine_point"), "method_needs_full_turn", ("method",), "full circle")
    _raises(vase(method="octic"), "schema_literal_error", ("method",), "Input should be 'auto', 'seven_point', '")
    _raises({"kind": "revolution"}, "schema_missing", ("generatrix",), "Field required")
    _raises(vase(axis=[0, 0, 1]), "schema_extra_forbidden", ("axis",), "Extra inputs are not permitted")
    _raises({**vase(), "kind": "torus"}, "schema_missing", ("major_radius",), "Field required")
    bad_knots = json.loads(json.dumps(gen))
    bad_knots["knots"] = [0.0, 0.7, 0.4, 1.0]
    _raises({**vase(), "generatrix": bad_knots}, "knots_not_increasing", ("generatrix", "knots", 2), "increasing")
    with pytest.raises(InvalidInput) as e:
        build(vase()).derivatives(np.array([0.5]), np.array([0.5]), 3)
    assert e.value.code == "bad_derivative_order"


def test_bad_torus_inputs() -> None:
    base = {"kind": "torus", "major_radius": 3.0, "minor_radius": 1.0}
    _raises(
        {**base, "minor_radius": 3.0}, "not_ring_torus", ("minor_radius",), "minor_radius < major_radius", TorusSurface
    )
    _raises({**base, "minor_radius": 4.0}, "not_ring_torus", ("minor_radius",), "ring torus", TorusSurface)
    _raises(
        {**base, "major_radius": -3.0},
        "schema_greater_than",
        ("major_radius",),
        "Input should be greater than 0",
        TorusSurface,
    )
    _raises(
        {**base, "minor_radius": 0.0},
        "schema_greater_than",
        ("minor_radius",),
        "Input should be greater than 0",
        TorusSurface,
    )
    _raises({**base, "minor_radius": float("inf")}, "not_finite", ("minor_radius",), "finite", TorusSurface)
    _raises({"kind": "torus", "minor_radius": 1.0}, "schema_missing", ("major_radius",), "Field required", TorusSurface)
    _raises(
        {**base, "method": "biquadratic"},
        "schema_literal_error",
        ("method",),
        "Input should be 'seven_point' or 'nine_p",
        TorusSurface,
    )
    _raises({**base, "center": [1, 2, 3, 4]}, "bad_shape", ("center",), r"\[x, y, z\]", TorusSurface)
    _raises(
        {**base, "angle": 1.0}, "schema_extra_forbidden", ("angle",), "Extra inputs are not permitted", TorusSurface
    )
