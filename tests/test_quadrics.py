"""Sphere octant, hemisphere, closed sphere, ellipsoid: math-spec TVs (§2.2–2.4, §4.5), native vs exact patches,
OCCT oracles, closed shells with watertight meshes, the seed's quadric method, bad inputs."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from surfbridge.converters.constructions.quadrics import (
    EXAMPLES,
    EllipsoidSurface,
    HemisphereSurface,
    SphereOctantSurface,
    SphereSurface,
    ellipsoid_quadric_net,
    ellipsoid_seed_point,
    hemisphere_net,
    octant_net,
    quadric_point,
    stereographic_ellipsoid,
)
from surfbridge.converters.core.bezier import BezierSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.surface import Conversion, Surface
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build

S = 1 / math.sqrt(2.0)
CLASSES: dict[str, type] = {
    "sphere_octant": SphereOctantSurface,
    "hemisphere": HemisphereSurface,
    "sphere": SphereSurface,
    "ellipsoid": EllipsoidSurface,
}


def build(spec: dict) -> Surface:
    return spec_build(CLASSES[spec["kind"]], spec)  # type: ignore[no-any-return]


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


def both(s: Surface, u: list[float], v: list[float]) -> tuple[np.ndarray, np.ndarray]:
    uu, vv = np.array(u, dtype=float), np.array(v, dtype=float)
    return s.derivatives(uu, vv, 0)[:, 0, 0], patch_derivatives(s.to_bspline(), uu, vv, 0)[:, 0, 0]


# ----------------------------------------------------------------- octant (§2.3, TV-2.1)
def test_octant_net_is_the_texts_net() -> None:
    poles, weights = octant_net()
    printed = [
        [(1, 0, 0), (1, 1, 0), (0, 1, 0)],
        [(1, 0, 1), (1, 1, 1), (0, 1, 1)],
        [(0, 0, 1), (0, 0, 1), (0, 0, 1)],
    ]
    assert np.abs(poles - np.array(printed)).max() <= 1e-15
    assert np.abs(weights - [[1, S, 1], [S, 0.5, S], [1, S, 1]]).max() <= 1e-15


def test_tv_2_1_octant() -> None:
    s = SphereOctantSurface()
    expected = [
        (0.5214726906959, 0.7303076680845, 0.4412674277526),
        (0.5, 0.5, 0.7071067811865),
        (0.1433896392611, 0.9789983417013, 0.1449194890232),
    ]
    native, spline = both(s, [0.3, 0.5, 0.1], [0.6, 0.5, 0.9])
    assert np.abs(native - expected).max() <= 1e-12
    assert np.abs(spline - expected).max() <= 1e-12
    g = np.linspace(0, 1, 9)
    for pts in (s.evaluate_grid(g, g)["points"], s.to_bspline().patches[0].evaluate_grid(g, g)["points"]):
        assert np.abs(np.sum(pts * pts, axis=-1) - 1).max() < 1e-15 * 2
    scaled = SphereOctantSurface(2.5, [1.0, 2.0, 3.0])
    assert (
        np.abs(
            scaled.derivatives(np.array([0.3]), np.array([0.6]), 0)[0, 0, 0] - (2.5 * np.array(expected[0]) + [1, 2, 3])
        ).max()
        <= 1e-12
    )


def test_octant_revolution_form_equals_de_casteljau(rng: np.random.Generator) -> None:
    """The native (Thm 7.5.1 as a revolution) and the rational Bézier formula by de Casteljau agree."""
    s = SphereOctantSurface()
    bez = BezierSurface(*octant_net())
    u, v = rng.uniform(size=300), rng.uniform(size=300)
    a, b = s.derivatives(u, v, 2), bez.derivatives(u, v, 2)
    for k, l in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        assert np.abs(a[:, k, l] - b[:, k, l]).max() <= 1e-13 * max(1.0, np.abs(b[:, k, l]).max()), (k, l)


# ----------------------------------------------------------------- hemisphere (§2.4, TV-2.2)
def test_hemisphere_net_is_the_texts_net_on_a_cuboid() -> None:
    poles, weights = hemisphere_net()
    printed = [
        [(0, 0, -1)] * 4,
        [(-2, 0, -1), (-2, 4, -1), (2, 4, -1), (2, 0, -1)],
        [(-2, 0, 1), (-2, 4, 1), (2, 4, 1), (2, 0, 1)],
        [(0, 0, 1)] * 4,
    ]
    assert np.abs(poles - np.array(printed)).max() <= 1e-15
    g = np.array([3, 1, 1, 3])
    assert np.array_equal(weights, np.outer(g, g))
    assert poles.min(axis=(0, 1)).tolist() == [-2, 0, -1] and poles.max(axis=(0, 1)).tolist() == [2, 4, 1]  # E16


def test_tv_2_2_hemisphere() -> None:
    s = HemisphereSurface()
    expected = [(105 / 377, 252 / 377, -20 / 29), (0.0, 1.0, 0.0), (-0.4591104734577, 0.103299856528, -0.8823529411765)]
    native, spline = both(s, [0.3, 0.5, 0.2], [0.6, 0.5, 0.1])
    assert np.abs(native - expected).max() <= 1e-12
    assert np.abs(spline - expected).max() <= 1e-12
    g = np.linspace(0, 1, 11)
    pts = s.evaluate_grid(g, g)["points"]
    assert np.abs(np.linalg.norm(pts, axis=-1) - 1).max() <= 1e-15
    assert pts[..., 1].min() >= -1e-15  # the half y >= 0


# ----------------------------------------------------------------- closed sphere (§4.5, TV-4.5)
def test_tv_4_5_sphere_revolution() -> None:
    s = SphereSurface()
    (patch,) = s.to_bspline().patches
    assert patch.shape == (9, 5)
    native, spline = both(s, [0.1], [0.3])
    expected = (0.6623128169546, 0.472921293084, -0.5811085811149)
    assert np.abs(native[0] - expected).max() <= 1e-12 and np.abs(spline[0] - expected).max() <= 1e-12
    g = np.linspace(0, 1, 21)
    pts = patch.evaluate_grid(g, g)["points"]
    assert np.abs(np.sum(pts * pts, axis=-1) - 1).max() < 7e-16 * 2


@pytest.mark.parametrize("method", ["revolution", "octants", "hemispheres"])
def test_sphere_methods_native_vs_patches(method: str, rng: np.random.Generator) -> None:
    s = SphereSurface(1.75, [0.5, -1.0, 2.0], method)
    u, v = rng.uniform(size=400), rng.uniform(size=400)
    native = s.derivatives(u, v, 2)
    spline = patch_derivatives(s.to_bspline(), u, v, 2)
    assert np.abs(native[:, 0, 0] - spline[:, 0, 0]).max() <= 1e-14 * s.size()
    for k, l in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        assert np.abs(native[:, k, l] - spline[:, k, l]).max() <= 1e-12 * np.abs(native[:, k, l]).max(), (k, l)
    assert np.abs(np.linalg.norm(native[:, 0, 0] - s.center, axis=-1) - 1.75).max() <= 1e-14 * 1.75
    # u is the longitude from +x counter-clockwise, v the latitude from the south pole
    pole = s.derivatives(np.array([0.3, 0.3]), np.array([0.0, 1.0]), 0)[:, 0, 0] - s.center
    assert np.abs(pole - [[0, 0, -1.75], [0, 0, 1.75]]).max() <= 1e-15
    start = s.derivatives(np.array([0.0, 0.25]), np.array([0.5, 0.5]), 0)[:, 0, 0] - s.center
    assert np.abs(start - [[1.75, 0, 0], [0, 1.75, 0]]).max() <= 1e-14


def test_sphere_parameter_maps() -> None:
    conv = SphereSurface(method="octants").to_bspline()
    assert len(conv.patches) == 8
    idx, pu, pv = conv.param_map(np.array([0.1, 0.3, 0.99, 0.5, 1.0]), np.array([0.2, 0.7, 0.5, 0.0, 1.0]))
    assert idx.tolist() == [0, 3, 7, 4, 7]
    assert np.allclose(pu, [0.4, 0.2, 0.96, 0.0, 1.0]) and np.allclose(pv, [0.4, 0.4, 0.0, 0.0, 1.0])
    assert conv.scales is not None and [x.tolist() for x in conv.scales(np.array([0.5]), np.array([0.5]))] == [
        [4.0],
        [2.0],
    ]
    conv = SphereSurface(method="hemispheres").to_bspline()
    idx, pu, pv = conv.param_map(np.array([0.25, 0.75]), np.array([0.3, 0.3]))
    assert idx.tolist() == [0, 1] and np.allclose(pu, [0.5, 0.5]) and np.allclose(pv, [0.3, 0.3])
    assert conv.patches[0].poles[..., 1].min() >= 0.0  # patch 0 is the half y >= 0


def _closed_shell_checks(kernel, shape, radius: float) -> None:  # type: ignore[no-untyped-def]
    import trimesh
    from OCP.BRepCheck import BRepCheck_NoError, BRepCheck_Shell
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps
    from OCP.ShapeAnalysis import ShapeAnalysis_FreeBounds
    from OCP.TopAbs import TopAbs_EDGE, TopAbs_SHELL
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    from surfbridge.converters.occt._compat import static

    assert shape.ShapeType() == TopAbs_SHELL
    assert BRepCheck_Shell(TopoDS.Shell(shape)).Closed() == BRepCheck_NoError
    free = ShapeAnalysis_FreeBounds(shape, 1e-7, False, False)
    for wires in (free.GetClosedWires(), free.GetOpenWires()):
        assert not TopExp_Explorer(wires, TopAbs_EDGE).More()  # no free edge
    solid = kernel.make_solid(shape)
    props = GProp_GProps()
    static(BRepGProp, "VolumeProperties")(solid, props, 1e-10)  # adaptive: plain Gauss is off by 1 % here
    # the adaptive integration still converges slowly at collapsed pole rows (1e-6 for the bicubic halves)
    assert props.Mass() == pytest.approx(4 / 3 * math.pi * radius**3, rel=1e-5)
    m = kernel.mesh(shape, 0.005 * radius, 0.3)
    # merge the vertices the faces share along sewn edges; drop the zero-area triangles at the poles
    tm = trimesh.Trimesh(np.array(m.vertices), np.array(m.faces), process=True, validate=True)
    assert tm.is_watertight and tm.is_winding_consistent
    assert tm.volume == pytest.approx(4 / 3 * math.pi * radius**3, rel=2e-2)


@pytest.mark.parametrize("method", ["octants", "hemispheres"])
def test_multi_patch_sphere_is_a_closed_watertight_shell(method: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = SphereSurface(2.0, [1.0, -0.5, 0.25], method)
    _closed_shell_checks(kernel, kernel.make_shape(s.to_bspline().patches), 2.0)


def test_one_patch_sphere_sews_onto_itself(kernel) -> None:  # type: ignore[no-untyped-def]
    """The 9x5 sphere's seam (u = 0 and u = 1) sews into a closed shell too."""
    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Sewing
    from OCP.TopoDS import TopoDS_Shell

    (patch,) = SphereSurface().to_bspline().patches
    sewing = BRepBuilderAPI_Sewing(1e-6)
    sewing.Add(kernel.make_face(patch))
    sewing.Perform()
    shell = TopoDS_Shell()  # sewing one face gives that face, its seam edges merged
    builder = BRep_Builder()
    builder.MakeShell(shell)
    builder.Add(shell, sewing.SewedShape())
    _closed_shell_checks(kernel, shell, 1.0)


# ----------------------------------------------------------------- ellipsoid (§2.2, TV-2.5)
def test_tv_2_5_seed_method() -> None:
    got = ellipsoid_seed_point(3.0, 2.0, 1.5, 0.4, -1.3)[0]
    assert np.abs(got - (0.6028257456829, -1.959183673469, 0.007064364207221)).max() <= 1e-12
    assert abs(got[0] ** 2 / 9 + got[1] ** 2 / 4 + got[2] ** 2 / 2.25 - 1) <= 2e-16 * 2


def test_quadric_point_other_quadrics() -> None:
    rng = np.random.default_rng(7)
    u, v = rng.normal(size=50), rng.normal(size=50)
    # sphere through the origin: x² + y² + z² − 2z = 0
    p = quadric_point([1, 1, 1, 0, 0, 0], [0, 0, -2], u, v)
    assert np.abs(np.sum(p * p, axis=-1) - 2 * p[:, 2]).max() <= 1e-14
    # a general quadric with mixed terms: F = x² − y² + 0.5 z² + xy − yz + 0.3xz + x + 2y − z
    qa, lb = [1, -1, 0.5, 1, 0.3, -1], [1, 2, -1]
    x, y, z = quadric_point(qa, lb, u, v).T
    f = x * x - y * y + 0.5 * z * z + x * y + 0.3 * x * z - y * z + x + 2 * y - z
    assert np.abs(f).max() <= 1e-12 * max(1.0, np.abs(np.c_[x, y, z]).max() ** 2)
    with pytest.raises(InvalidInput, match="no second point") as e:  # cone direction of x² + y² − z² + z = 0
        quadric_point([1, 1, -1, 0, 0, 0], [0, 0, 1], [1.0], [0.0])
    assert e.value.code == "asymptotic_direction"


def test_quadric_patch_is_the_stereographic_map_at_the_same_parameters() -> None:
    """The §2.2 Bernstein patch at (s, t) equals the stereographic point at (u, v) = (s, t)."""
    a, b, c = 3.0, 2.0, 1.5
    patch = BezierSurface(*ellipsoid_quadric_net(a, b, c))
    got = patch.derivatives(np.array([0.25]), np.array([0.8]), 0)[0, 0, 0]
    assert np.abs(got - (0.8810572687225, 1.879588839941, -0.2621145374449)).max() <= 1e-12
    g = np.linspace(0, 1, 17)
    uu, vv = np.meshgrid(g, g, indexing="ij")
    bern = patch.derivatives(uu.ravel(), vv.ravel(), 2)
    stereo = stereographic_ellipsoid(a, b, c, uu.ravel(), vv.ravel(), 2)
    assert np.abs(bern - stereo).max() <= 1e-14
    swapped = stereographic_ellipsoid(a, b, c, vv.ravel(), uu.ravel(), 0)  # any other map would not do
    assert np.abs(bern[:, 0, 0] - swapped[:, 0, 0]).max() > 0.1
    assert np.array_equal(ellipsoid_quadric_net(a, b, c)[1], [[1, 1, 2], [1, 1, 2], [2, 2, 3]])


@pytest.mark.parametrize("method", ["affine_sphere", "quadric"])
def test_ellipsoid_closed_form_and_patches(method: str, rng: np.random.Generator) -> None:
    e = EllipsoidSurface(3.0, 2.0, 1.5, [0.5, 0.0, -1.0], method)
    g = np.linspace(0, 1, 21)
    for pts in (
        e.evaluate_grid(g, g)["points"],
        patch_derivatives(e.to_bspline(), *[x.ravel() for x in np.meshgrid(g, g, indexing="ij")], 0)[:, 0, 0],
    ):
        q = (pts.reshape(-1, 3) - e.center) / [3.0, 2.0, 1.5]
        assert np.abs(np.sum(q * q, axis=-1) - 1).max() <= 2e-15
    u, v = rng.uniform(size=300), rng.uniform(size=300)
    native, spline = e.derivatives(u, v, 2), patch_derivatives(e.to_bspline(), u, v, 2)
    for k, l in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        assert np.abs(native[:, k, l] - spline[:, k, l]).max() <= 1e-12 * max(1, np.abs(native[:, k, l]).max())


def test_affine_sphere_is_the_scaled_nurbs_sphere() -> None:
    (sphere,) = SphereSurface().to_bspline().patches
    (ell,) = EllipsoidSurface(3.0, 2.0, 1.5).to_bspline().patches
    assert np.array_equal(ell.poles, sphere.poles * [3.0, 2.0, 1.5])
    assert np.array_equal(ell.weights, sphere.weights)


def test_ellipsoid_closed_form_sees_a_displacement() -> None:
    e = EllipsoidSurface(3.0, 2.0, 1.5)
    u, v = np.linspace(0, 1, 9), np.linspace(0.1, 0.9, 9)
    pts = e.derivatives(u, v, 0)[:, 0, 0]
    q = pts / [9.0, 4.0, 2.25]
    n = q / np.linalg.norm(q, axis=-1)[:, None]
    ((name, r),) = e.closed_form(pts + 1e-6 * n, u, v)
    assert name == "implicit" and np.allclose(r, 1e-6, rtol=1e-4)


# ----------------------------------------------------------------- OCCT cross-check
@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_crosscheck_through_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = build(EXAMPLES[name][1]())
    rep = crosscheck(s, kernel, samples=17, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    checks = {c.name: c for c in rep.checks}
    oracle, closed = (
        ("occt_ellipsoid", "closed_form_implicit")
        if name.startswith("ellipsoid")
        else (
            "occt_sphere",
            "closed_form_radius",
        )
    )
    for key in ["points", "step_roundtrip", "op_elevate", "op_insert_knot", "op_segment", oracle, closed]:
        assert checks[key].max_deviation <= 1e-12 * rep.size, (key, checks[key])
    assert checks["du"].max_deviation <= 1e-12 and checks["dv"].max_deviation <= 1e-12
    assert checks["normals"].max_deviation <= 1e-9
    assert rep.patches == {"sphere_octants": 8, "sphere_hemispheres": 2}.get(name, 1)


def test_sphere_oracle_sees_a_displacement(kernel) -> None:  # type: ignore[no-untyped-def]
    s = SphereSurface(2.0, [1.0, 2.0, 3.0], "octants")
    u, v = np.linspace(0, 1, 11), np.linspace(0, 1, 11)
    pts = s.derivatives(u, v, 0)[:, 0, 0]
    (oracle,) = s.oracles()
    assert np.abs(kernel.oracle(oracle.geometry, u, v, pts)).max() <= 1e-14
    out = s.center + (pts - s.center) * 1.001
    assert np.allclose(kernel.oracle(oracle.geometry, u, v, out), 2e-3, rtol=1e-9)
    e = EllipsoidSurface(3.0, 2.0, 1.5)
    (oracle,) = e.oracles()
    p = e.derivatives(u, v, 0)[:, 0, 0]
    assert np.abs(kernel.oracle(oracle.geometry, u, v, p)).max() <= 1e-14
    assert kernel.oracle(oracle.geometry, u, v, p * 1.01).min() > 0.01 * 1.5 * 0.99  # an upper bound of the distance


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
    assert spec_build(SphereOctantSurface, {"kind": "sphere_octant"}).to_spec() == {
        "kind": "sphere_octant",
        "radius": 1.0,
        "center": [0.0, 0.0, 0.0],
    }
    assert spec_build(HemisphereSurface, {}).radius == 1.0
    assert spec_build(SphereSurface, {"kind": "sphere"}).method == "revolution"
    assert spec_build(EllipsoidSurface, {"a": 1, "b": 2, "c": 3}).method == "affine_sphere"


def _raises(cls: type, spec: dict, code: str, fld: tuple, match: str) -> None:
    with pytest.raises(InvalidInput, match=match) as e:
        spec_build(cls, spec)
    assert e.value.code == code
    assert e.value.field == fld


@pytest.mark.parametrize("cls", [SphereOctantSurface, HemisphereSurface, SphereSurface])
def test_bad_sphere_inputs(cls: type) -> None:
    _raises(cls, {"radius": 0.0}, "schema_greater_than", ("radius",), "Input should be greater than 0")
    _raises(cls, {"radius": -2.0}, "schema_greater_than", ("radius",), "Input should be greater than 0")
    _raises(cls, {"radius": float("nan")}, "schema_greater_than", ("radius",), "Input should be greater than 0")
    _raises(cls, {"radius": True}, "schema_float_type", ("radius",), "Input should be a valid number")
    _raises(cls, {"radius": "1"}, "schema_float_type", ("radius",), "Input should be a valid number")
    _raises(cls, {"center": [0, 0]}, "bad_shape", ("center",), r"\[x, y, z\]")
    _raises(cls, {"center": [0, 0, float("inf")]}, "not_finite", ("center", 2), "finite")
    _raises(cls, {"center": [0, 0, 1e12]}, "coordinate_too_large", ("center",), "<=")
    _raises(cls, {"kind": "torus"}, "schema_missing", ("major_radius",), "Field required")
    _raises(cls, {"weights": [1, 2]}, "schema_extra_forbidden", ("weights",), "Extra inputs are not permitted")
    with pytest.raises(InvalidInput) as e:
        cls().derivatives(np.array([0.5]), np.array([0.5]), 3)
    assert e.value.code == "bad_derivative_order"


def test_bad_method_and_ellipsoid_inputs() -> None:
    _raises(
        HemisphereSurface,
        {"method": "revolution"},
        "schema_extra_forbidden",
        ("method",),
        "Extra inputs are not permitted",
    )
    _raises(
        SphereSurface,
        {"method": "cube"},
        "schema_literal_error",
        ("method",),
        "Input should be 'revolution', 'octants' ",
    )
    base = {"kind": "ellipsoid", "a": 3.0, "b": 2.0, "c": 1.5}
    _raises(EllipsoidSurface, {**base, "c": None}, "schema_float_type", ("c",), "Input should be a valid number")
    _raises(EllipsoidSurface, {"kind": "ellipsoid", "a": 1.0, "b": 1.0}, "schema_missing", ("c",), "Field required")
    _raises(EllipsoidSurface, {**base, "a": -3.0}, "schema_greater_than", ("a",), "Input should be greater than 0")
    _raises(EllipsoidSurface, {**base, "b": 0}, "schema_greater_than", ("b",), "Input should be greater than 0")
    _raises(
        EllipsoidSurface,
        {**base, "method": "stereo"},
        "schema_literal_error",
        ("method",),
        "Input should be 'affine_sphere' or 'quad",
    )
    _raises(
        EllipsoidSurface,
        {**base, "radius": 1.0},
        "schema_extra_forbidden",
        ("radius",),
        "Extra inputs are not permitted",
    )
