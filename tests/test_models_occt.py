"""Models through OCCT: constructed parts built, meshed, written and read back against closed forms.

Oracles: closed forms (a unit cube's volume and area, a hemisphere's volume, a square's area less a
circle's), an independent integration in numpy (Green's theorem over the loops, ``_green``), OCCT's own
counts (``TopExp`` on build123d shapes), and round trips (model -> OCCT -> STEP / IGES / BREP -> OCCT ->
model).
"""

from __future__ import annotations

import io
import math
import re
from typing import Any

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters import occt
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.model import Body, Face, Loop, Model
from surfbridge.converters.core.surface import Conversion, Surface

# ----------------------------------------------------------------- building blocks


def _line(a: Any, b: Any) -> dict[str, Any]:
    return {"kind": "bezier_curve", "poles": [list(map(float, a)), list(map(float, b))]}


def _coons(p00: Any, p10: Any, p01: Any, p11: Any) -> Surface:
    """The bilinear Coons patch of four straight sides (corners at u, v = 0, 1)."""
    return build(
        {
            "kind": "coons_bilinear",
            "at_u0": _line(p00, p01),
            "at_u1": _line(p10, p11),
            "at_v0": _line(p00, p10),
            "at_v1": _line(p01, p11),
        }
    )


def _cube(origin: Any = (0.0, 0.0, 0.0), side: float = 1.0) -> list[Face]:
    """Six Coons patches closing a cube, each with du x dv outward."""
    o = np.asarray(origin, dtype=float)

    def c(x: float, y: float, z: float) -> np.ndarray:
        return o + side * np.array([x, y, z])

    quads = [
        (c(0, 0, 0), c(0, 1, 0), c(1, 0, 0), c(1, 1, 0)),  # z = 0: du = y, dv = x, normal -z
        (c(0, 0, 1), c(1, 0, 1), c(0, 1, 1), c(1, 1, 1)),  # z = 1
        (c(0, 0, 0), c(1, 0, 0), c(0, 0, 1), c(1, 0, 1)),  # y = 0
        (c(0, 1, 0), c(0, 1, 1), c(1, 1, 0), c(1, 1, 1)),  # y = 1
        (c(0, 0, 0), c(0, 0, 1), c(0, 1, 0), c(0, 1, 1)),  # x = 0
        (c(1, 0, 0), c(1, 1, 0), c(1, 0, 1), c(1, 1, 1)),  # x = 1
    ]
    return [Face(_coons(*q), name=f"side {i}") for i, q in enumerate(quads)]


def _circle9(cx: float, cy: float, r: float) -> BSplineCurve:
    """The 9-point rational quadratic circle (weights 1, sqrt(2)/2, ...), counterclockwise."""
    w = math.sqrt(0.5)
    pts = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
    poles = np.array([[cx + r * x, cy + r * y, 0.0] for x, y in pts])
    return BSplineCurve(
        2, np.array([0, 0.25, 0.5, 0.75, 1.0]), np.array([3, 2, 2, 2, 3]), poles, np.array([1, w] * 4 + [1])
    )


def _circle7(cx: float, cy: float, r: float) -> BSplineCurve:
    """The 7-point rational quadratic circle on its circumscribed triangle (weights 1, 1/2, ...)."""
    angles = np.radians([0, 60, 120, 180, 240, 300, 360])
    radii = np.array([r, 2 * r, r, 2 * r, r, 2 * r, r])
    poles = np.stack([cx + radii * np.cos(angles), cy + radii * np.sin(angles), np.zeros(7)], axis=1)
    return BSplineCurve(
        2, np.array([0, 1 / 3, 2 / 3, 1.0]), np.array([3, 2, 2, 3]), poles, np.array([1, 0.5] * 3 + [1])
    )


def _unit_square() -> Surface:
    """The unit square in z = 0 as a degree-1 Bezier patch (u, v) -> (u, v, 0)."""
    return build({"kind": "bezier", "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]})


def _hemisphere_with_disc(radius: float, center: Any) -> list[Face]:
    """The hemisphere y >= cy (kind hemisphere) and the planar disc closing it.

    The disc is a degree-1 patch of the plane y = cy (u along x, v along z); its loop is the preimage of
    the hemisphere's two boundary half circles (v = 0 and v = 1), so that both faces share their edges'
    parametrizations (sewing re-approximates nothing).
    """
    cx, cy, cz = (float(x) for x in center)
    h = build({"kind": "hemisphere", "radius": radius, "center": [cx, cy, cz]})
    disc = build(
        {
            "kind": "bezier",
            "poles": [
                [[cx - radius, cy, cz - radius], [cx - radius, cy, cz + radius]],
                [[cx + radius, cy, cz - radius], [cx + radius, cy, cz + radius]],
            ],
        }
    )
    patch = h.to_bspline().patches[0]

    def preimage(v: float) -> BSplineCurve:
        c = occt.iso_curve(patch, "v", v)
        assert np.abs(c.poles[:, 1] - cy).max() < 1e-12 * radius, "the boundary lies in the plane y = cy"
        uv = np.zeros_like(c.poles)
        uv[:, 0] = (c.poles[:, 0] - (cx - radius)) / (2 * radius)
        uv[:, 1] = (c.poles[:, 2] - (cz - radius)) / (2 * radius)
        return BSplineCurve(c.degree, c.knots, c.mults, uv, c.weights)

    a, b = preimage(0.0), preimage(1.0)
    back = BSplineCurve(b.degree, 1.0 - b.knots[::-1], b.mults[::-1], b.poles[::-1], b.weights[::-1])
    return [Face(h, name="dome", color=(0.9, 0.1, 0.1)), Face(disc, outer=Loop((a, back)), name="base")]


def _square_with_hole(circle: BSplineCurve, name: str = "plate") -> Face:
    return Face(_unit_square(), holes=(Loop((circle,)),), name=name, color=(0.25, 0.5, 0.75))


def _green(face: Face, ng: int = 12, sub: int = 4) -> tuple[float, float]:
    """(area, volume contribution) of a face by Green's theorem in numpy: an independent integration.

    The area is the integral of |S_u x S_v| over the trimmed domain D, and the volume contribution the
    integral of S . (S_u x S_v) / 3 (negated for a reversed face); both are written as loop integrals
    of F(u, v) dv with F the integral from the domain's start u0 to u (composite Gauss-Legendre, split at
    the surface's and the curves' knots).
    """
    s = face.surface.to_bspline().patches[0]
    (u0, u1), (v0, v1) = s.domain()
    uk = np.unique(s.u_knots)
    xg, wg = np.polynomial.legendre.leggauss(ng)

    def nodes(cuts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        pts, ws = [], []
        for p, q in zip(cuts[:-1], cuts[1:], strict=True):
            e = np.linspace(p, q, sub + 1)
            for a, b in zip(e[:-1], e[1:], strict=True):
                pts.append(a + (b - a) * (xg + 1) / 2)
                ws.append(wg * (b - a) / 2)
        return np.concatenate(pts), np.concatenate(ws)

    outer = face.outer
    if outer is None:  # the whole domain, counterclockwise
        corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1), (u0, v0)]
        outer = Loop(
            tuple(BSplineCurve.bezier([[*a, 0.0], [*b, 0.0]]) for a, b in zip(corners, corners[1:], strict=False))
        )
    loops = [outer, *face.holes]
    us, vs, ws = [], [], []
    for lp in loops:
        for c in lp.curves:
            t, wt = nodes(np.unique(c.knots))
            d = c.derivatives(t, 1)
            for (uu, vv), dv, w in zip(d[:, 0, :2], d[:, 1, 1], wt, strict=True):
                cuts = np.concatenate([[u0], uk[(uk > u0) & (uk < uu)], [uu]])
                ss, sw = nodes(cuts)
                us.append(ss)
                vs.append(np.full(ss.size, vv))
                ws.append(sw * w * dv)
    u, v, w = np.concatenate(us), np.concatenate(vs), np.concatenate(ws)
    d = s.evaluate(np.clip(u, u0, u1), np.clip(v, v0, v1), 1)
    n = np.cross(d["du"], d["dv"])
    area = float(np.sum(w * np.linalg.norm(n, axis=1)))
    volume = float(np.sum(w * np.einsum("ij,ij->i", d["points"], n))) / 3.0
    return area, -volume if face.reversed else volume


def _counts(model: Model) -> tuple[int, int, int, int]:
    """(bodies, faces, faces with holes, solids)."""
    faces = [f for b in model.bodies for f in b.faces]
    return (
        len(model.bodies),
        len(faces),
        sum(bool(f.holes) for f in faces),
        sum(b.kind == "solid" for b in model.bodies),
    )


def _roundtrip(model: Model, fmt: str) -> tuple[occt.BuiltModel, occt.ImportedModel, occt.BuiltModel]:
    built = occt.model_shape(model)
    imported = occt.read_model(occt.write_model(built, fmt), fmt)
    return built, imported, occt.model_shape(imported.model)


# ----------------------------------------------------------------- constructed solids


def test_six_coons_patches_close_a_unit_cube() -> None:
    model = Model((Body("solid", tuple(_cube()), name="cube"),), name="box")
    built = occt.model_shape(model)
    (body,) = built.bodies
    assert body.kind == "solid" and body.valid and body.free_edges == 0
    assert body.volume == pytest.approx(1.0, rel=1e-12)
    assert body.area == pytest.approx(6.0, rel=1e-12)
    assert sum(_green(f)[1] for f in model.bodies[0].faces) == pytest.approx(1.0, rel=1e-12)


def test_hemisphere_closed_by_a_disc_is_a_solid_of_volume_two_thirds_pi_r_cubed() -> None:
    r, center = 1.5, (0.3, -0.2, 0.1)
    faces = _hemisphere_with_disc(r, center)
    model = Model((Body("solid", tuple(faces), name="dome"),))
    (body,) = occt.model_shape(model).bodies
    assert body.kind == "solid" and body.valid and body.free_edges == 0
    assert body.volume == pytest.approx(2 * math.pi / 3 * r**3, rel=1e-9)
    assert body.area == pytest.approx(3 * math.pi * r**2, rel=1e-9)  # 2 pi r^2 + pi r^2
    # the numpy integration of the model's own faces agrees (the oracle is independent of OCCT)
    assert sum(_green(f)[1] for f in faces) == pytest.approx(2 * math.pi / 3 * r**3, rel=1e-9)


def test_a_disc_with_a_differently_parametrized_circle_still_closes() -> None:
    """A 9-point circle against the hemisphere's cubic half circles: sewing re-approximates one side's
    pcurves (the parametrizations differ), within the sewing tolerance."""
    h = build({"kind": "hemisphere", "radius": 1.0, "center": [0, 0, 0]})
    disc = build({"kind": "bezier", "poles": [[[-1, 0, -1], [-1, 0, 1]], [[1, 0, -1], [1, 0, 1]]]})
    model = Model(
        (
            Body(
                "solid",
                (Face(h), Face(disc, outer=Loop((_circle9(0.5, 0.5, 0.5),)))),
            ),
        )
    )
    (body,) = occt.model_shape(model).bodies
    assert body.kind == "solid" and body.valid and body.free_edges == 0
    assert body.volume == pytest.approx(2 * math.pi / 3, rel=1e-9)  # the disc's plane holds the origin
    assert body.area == pytest.approx(3 * math.pi, rel=1e-6)


@pytest.mark.parametrize("circle", [_circle9, _circle7], ids=["9-point", "7-point"])
def test_square_with_a_circular_hole_has_area_one_less_pi_over_16(circle: Any) -> None:
    face = _square_with_hole(circle(0.5, 0.5, 0.25))
    built = occt.model_shape(Model((Body("faces", (face,)),)))
    (body,) = built.bodies
    assert body.valid
    assert body.area == pytest.approx(1 - math.pi / 16, rel=1e-9)
    assert _green(face)[0] == pytest.approx(1 - math.pi / 16, rel=1e-9)


def test_the_mesh_of_a_holed_face_stays_out_of_the_hole() -> None:
    face = _square_with_hole(_circle9(0.5, 0.5, 0.25))
    built = occt.model_shape(Model((Body("faces", (face,)),)))
    mesh = occt.mesh(built.shape, 0.002, 0.2)
    tri = mesh.vertices[mesh.faces]
    centroids = tri.mean(axis=1)
    dist = np.hypot(centroids[:, 0] - 0.5, centroids[:, 1] - 0.5)
    assert mesh.faces.shape[0] > 50
    assert dist.min() > 0.25 - 1e-9, f"a triangle's centroid lies in the hole at distance {dist.min():.6g}"
    # the triangles cover the face: their area is the face's within the chords' deviation
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1).sum()
    assert area == pytest.approx(1 - math.pi / 16, abs=2 * math.pi * 0.25 * 0.002)
    stl = occt.mesh_bytes(mesh, "stl")
    assert len(stl) == 84 + 50 * mesh.faces.shape[0]


def test_a_trimmed_face_on_a_coons_patch_maps_its_loops_affinely() -> None:
    """Loops are in the construction's parameters: a Coons patch over a 2 x 1 rectangle whose conversion
    is a patch in [0, 1]^2 (an affine map, here the identity) keeps the hole where it was drawn."""
    surface = _coons((0, 0, 0), (2, 0, 0), (0, 1, 0), (2, 1, 0))
    face = Face(surface, holes=(Loop((_circle9(0.5, 0.5, 0.2),)),))
    (body,) = occt.model_shape(Model((Body("faces", (face,)),))).bodies
    assert body.area == pytest.approx(2 * (1 - math.pi * 0.2**2), rel=1e-9)


# ----------------------------------------------------------------- round trips


def _models() -> dict[str, Model]:
    cube = Body("solid", tuple(_cube()), name="cube", color=(0.2, 0.4, 0.6))
    dome = Body("solid", tuple(_hemisphere_with_disc(1.5, (0.3, -0.2, 0.1))), name="dome")
    plate = Body("faces", (_square_with_hole(_circle9(0.5, 0.5, 0.25)),), name="plate", color=(0.5, 0.5, 0.0))
    return {"cube": Model((cube,), name="cube model"), "dome": Model((dome,)), "plate": Model((plate,))}


@pytest.mark.parametrize("fmt", ["step", "brep", "iges"])
@pytest.mark.parametrize("name", ["cube", "dome", "plate"])
def test_round_trip_keeps_counts_area_and_volume(name: str, fmt: str) -> None:
    model = _models()[name]
    built, imported, rebuilt = _roundtrip(model, fmt)
    assert imported.failed_faces == []
    assert _counts(imported.model) == _counts(model)
    assert [b.kind for b in imported.model.bodies] == [b.kind for b in model.bodies]
    assert rebuilt.area == pytest.approx(built.area, rel=1e-9)
    assert rebuilt.volume == pytest.approx(built.volume, rel=1e-9, abs=0.0)
    assert all(b.valid for b in rebuilt.bodies)


def test_step_writes_and_reads_back_names_and_colors() -> None:
    faces = _cube()
    faces[0] = Face(faces[0].surface, name="bottom", color=(0.9, 0.1, 0.2))
    model = Model(
        (
            Body("solid", tuple(faces), name="cube", color=(0.2, 0.4, 0.6)),
            Body("faces", (_square_with_hole(_circle7(0.5, 0.5, 0.25), "holed plate"),), name="plate"),
        ),
        name="assembly of two",
    )
    data = occt.write_model(model, "step")
    text = data.decode("latin-1")
    products = re.findall(r"PRODUCT\('([^']*)'", text)
    assert {"assembly of two", "cube", "plate"} <= set(products)
    assert "ADVANCED_FACE('bottom'" in text and "ADVANCED_FACE('holed plate'" in text
    colors = [tuple(float(x) for x in m) for m in re.findall(r"COLOUR_RGB\('[^']*',([^,]+),([^,]+),([^)]+)\)", text)]
    for want in [(0.2, 0.4, 0.6), (0.9, 0.1, 0.2), (0.25, 0.5, 0.75)]:
        assert any(np.allclose(c, want, atol=1e-6) for c in colors), (want, colors)
    back = occt.read_model(data, "step").model
    assert back.name == "assembly of two"
    cube, plate = back.bodies
    assert (cube.name, cube.kind, plate.name, plate.kind) == ("cube", "solid", "plate", "faces")
    assert np.allclose(cube.color, (0.2, 0.4, 0.6), atol=1e-6)
    bottom = [f for f in cube.faces if f.name == "bottom"]
    assert len(bottom) == 1 and np.allclose(bottom[0].color, (0.9, 0.1, 0.2), atol=1e-6)
    assert plate.faces[0].name == "holed plate" and np.allclose(plate.faces[0].color, (0.25, 0.5, 0.75), atol=1e-6)
    assert plate.color is None


def test_an_untitled_faces_body_gets_its_color_back_on_the_body() -> None:
    holed = Face(_unit_square(), holes=(Loop((_circle9(0.5, 0.5, 0.2),)),))
    body = Body("faces", (holed, Face(_unit_square())), color=(0.0, 0.5, 1.0))
    back = occt.read_model(occt.write_model(Model((body,)), "step"), "step").model
    (plate,) = back.bodies
    assert np.allclose(plate.color, (0.0, 0.5, 1.0), atol=1e-6)
    assert all(f.color is None for f in plate.faces)


def _rigid(angle: float, axis: Any, shift: Any) -> np.ndarray:
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    m = np.eye(4)
    m[:3, :3] = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k
    m[:3, 3] = shift
    return m


@pytest.mark.parametrize("fmt", ["step", "brep"])
def test_instances_keep_their_placements(fmt: str) -> None:
    faces = tuple(_cube())
    placements = [None, _rigid(0.7, (1, 2, 3), (5.0, 0.0, 0.0)), _rigid(-1.2, (0, 0, 1), (0.0, 4.0, 1.0))]
    model = Model(tuple(Body("solid", faces, name="cube", placement=p) for p in placements), name="three cubes")
    built = occt.model_shape(model)
    assert len({id(b.part) for b in built.bodies}) == 1, "one part built, placed three times"
    back = occt.read_model(occt.write_model(built, fmt), fmt)
    assert [b.kind for b in back.model.bodies] == ["solid"] * 3
    got = [np.eye(4) if b.placement is None else b.placement for b in back.model.bodies]
    for want, have in zip(placements, got, strict=True):
        assert np.allclose(np.eye(4) if want is None else want, have, atol=1e-12)
    # instances share their faces, so the rebuilt model keeps one part too
    assert back.model.bodies[1].faces[0] is back.model.bodies[2].faces[0]
    rebuilt = occt.model_shape(back.model)
    assert rebuilt.volume == pytest.approx(3.0, rel=1e-12)
    # the placed solids are where the placements put them: the volume centroid of each
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    for want, b in zip(placements, rebuilt.bodies, strict=True):
        props = GProp_GProps()
        BRepGProp.VolumeProperties_s(b.shape, props)
        c = np.array(props.CentreOfMass().Coord())
        m = np.eye(4) if want is None else want
        assert np.allclose(c, m[:3, :3] @ [0.5, 0.5, 0.5] + m[:3, 3], atol=1e-9)


# ----------------------------------------------------------------- build123d parts


def _topexp_counts(shape: Any) -> tuple[int, int, int]:
    """(faces, faces with more than one wire, solids) by OCCT's TopExp::MapShapes."""
    from OCP.TopAbs import TopAbs_FACE, TopAbs_SOLID, TopAbs_WIRE
    from OCP.TopExp import TopExp
    from OCP.TopoDS import TopoDS

    try:  # OCP 7.9
        from OCP.TopTools import TopTools_IndexedMapOfShape as IndexedMap
    except ImportError:  # OCP 8.0
        from OCP.OCP.collections import IndexedMap_TopoDS_Shape_TopTools_ShapeMapHasher as IndexedMap

    def mapped(s: Any, kind: Any) -> list[Any]:
        m = IndexedMap()
        getattr(TopExp, "MapShapes_s", getattr(TopExp, "MapShapes", None))(s, kind, m)
        return [m.FindKey(i) for i in range(1, m.Extent() + 1)]

    faces = mapped(shape, TopAbs_FACE)
    to_face = getattr(TopoDS, "Face_s", getattr(TopoDS, "Face", None))
    holed = sum(len(mapped(to_face(f), TopAbs_WIRE)) > 1 for f in faces)
    return len(faces), holed, len(mapped(shape, TopAbs_SOLID))


def test_a_build123d_block_with_a_through_hole_and_fillets() -> None:
    bd = pytest.importorskip("build123d")
    with bd.BuildPart() as p:
        bd.Box(40, 30, 10)
        bd.Hole(6)  # radius 6, through
        bd.fillet(p.edges().filter_by(bd.Axis.Z), 3)
    part = p.part
    buf = io.BytesIO()
    bd.export_step(part, buf)
    imported = occt.read_model(buf.getvalue(), "step")
    assert imported.failed_faces == []
    model = imported.model
    faces, holed, solids = _topexp_counts(part.wrapped)
    assert _counts(model)[1:] == (faces, holed, solids)
    rebuilt = occt.model_shape(model)
    assert rebuilt.bodies[0].valid and rebuilt.bodies[0].free_edges == 0
    assert rebuilt.area == pytest.approx(part.area, rel=1e-6)
    assert rebuilt.volume == pytest.approx(part.volume, rel=1e-6)
    exact = 40 * 30 * 10 - math.pi * 6**2 * 10 - 4 * (3**2 - math.pi * 3**2 / 4) * 10  # Hole(6): radius 6
    assert rebuilt.volume == pytest.approx(exact, rel=1e-9)


def test_a_full_turn_cylinder_face_a_hair_over_two_pi_is_converted() -> None:
    """build123d's cylinder swept through 360 deg + 2.3e-11 deg: a face whose u-span is 2 pi + 4e-13.

    ``exchange`` converts such a face with GeomConvert over its UV box; ``read_model`` converts the
    body's analytic faces with ``BRepBuilderAPI_NurbsConvert`` and keeps the loops."""
    bd = pytest.importorskip("build123d")
    solid = bd.Solid.make_cylinder(1.0, 2.0, angle=360 + 2.29e-11)
    from surfbridge.converters.occt import _compat

    spans = []
    for f in solid.faces():
        u0, u1, _, _ = _compat.face_uv_bounds(f.wrapped)
        spans.append(u1 - u0)
    assert any(4e-14 < s - 2 * math.pi < 1e-12 for s in spans), spans
    buf = io.BytesIO()
    bd.export_step(solid, buf)
    imported = occt.read_model(buf.getvalue(), "step")
    assert imported.failed_faces == [] and _counts(imported.model) == (1, 3, 0, 1)
    assert sorted(i.source_type for i in imported.faces) == ["Geom_CylindricalSurface", "Geom_Plane", "Geom_Plane"]
    assert all(i.converted for i in imported.faces)
    # the model's faces are exact (numpy integration); OCCT's own integration of the rebuilt solid
    # converges to ~1e-9 on its rational circles
    faces = imported.model.bodies[0].faces
    assert sum(_green(f)[0] for f in faces) == pytest.approx(6 * math.pi, rel=1e-12)
    assert sum(_green(f)[1] for f in faces) == pytest.approx(2 * math.pi, rel=1e-12)
    rebuilt = occt.model_shape(imported.model)
    assert rebuilt.volume == pytest.approx(2 * math.pi, rel=1e-8)


# ----------------------------------------------------------------- bad inputs


def test_a_solid_that_does_not_close_is_refused_with_its_free_edges() -> None:
    faces = _cube()
    with pytest.raises(InvalidInput, match=r"4 free edge\(s\)") as info:
        occt.model_shape(Model((Body("faces", (faces[0],)), Body("solid", tuple(faces[1:])))))
    assert info.value.code == "solid_not_closed" and info.value.field == ("bodies", 1)
    moved = list(faces)
    moved[1] = Face(_coons((0, 0, 1.01), (1, 0, 1.01), (0, 1, 1.01), (1, 1, 1.01)))
    with pytest.raises(InvalidInput, match=r"largest gap is 0\.01") as info:
        occt.model_shape(Model((Body("solid", tuple(moved)),)))
    assert info.value.code == "solid_not_closed"
    # the same faces as a shell are fine: a shell need not close
    (shell,) = occt.model_shape(Model((Body("shell", tuple(faces[1:])),))).bodies
    assert shell.kind == "shell" and shell.free_edges == 4


class _Squared(Surface):
    """A test double: a construction whose conversion maps (u, v) -> (u^2, v) onto its patch."""

    kind = "squared_test_double"

    def __init__(self) -> None:
        self._patch = _unit_square().to_bspline().patches[0]

    def domain(self) -> Any:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self._patch.derivatives(np.asarray(u) ** 2, v, nder)

    def to_bspline(self) -> Conversion:
        def pmap(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return np.zeros(np.shape(u), dtype=np.int64), np.asarray(u) ** 2, np.asarray(v)

        return Conversion((self._patch,), True, 0.0, pmap, "squared")

    def to_spec(self) -> dict[str, Any]:
        return {"kind": self.kind}


def test_loops_on_a_non_affine_conversion_are_refused() -> None:
    face = Face(_Squared(), holes=(Loop((_circle9(0.5, 0.5, 0.2),)),))
    with pytest.raises(InvalidInput, match="non-affinely") as info:
        occt.model_shape(Model((Body("faces", (face,)),)))
    assert info.value.code == "loops_need_affine_map" and info.value.field == ("bodies", 0, "faces", 0, "surface")
    # without loops the face is its patches: no map needed
    assert occt.model_shape(Model((Body("faces", (Face(_Squared()),)),))).area == pytest.approx(1.0, rel=1e-12)


def test_loops_on_a_multi_patch_surface_are_refused() -> None:
    sphere = build({"kind": "sphere", "radius": 1.0, "center": [0, 0, 0], "method": "octants"})
    assert len(sphere.to_bspline().patches) > 1
    face = Face(sphere, holes=(Loop((_circle9(0.5, 0.5, 0.1),)),))
    with pytest.raises(InvalidInput, match="one patch") as info:
        occt.model_shape(Model((Body("faces", (face,)),)))
    assert info.value.code == "multi_patch_trimmed_face" and info.value.field == ("bodies", 0, "faces", 0)
    (body,) = occt.model_shape(Model((Body("faces", (Face(sphere),)),))).bodies
    assert len(body.faces) == len(sphere.to_bspline().patches)
    assert body.area == pytest.approx(4 * math.pi, rel=1e-9)


@pytest.mark.parametrize(
    ("data", "fmt", "code"),
    [
        (b"", "step", "bad_file"),
        (b"   \n", "iges", "bad_file"),
        (b"ISO-10303-21;\nHEADER;\nENDSEC;\n", "step", "bad_file"),
        (bytes(range(256)) * 16, "step", "bad_file"),
        (bytes(range(256)) * 16, "brep", "bad_file"),
        (b"not iges", "iges", "bad_file"),
        (b"x", "stl", "bad_format"),
    ],
)
def test_bad_files_answer_invalid_input(data: bytes, fmt: str, code: str) -> None:
    with pytest.raises(InvalidInput) as info:
        occt.read_model(data, fmt)
    assert info.value.code == code


def test_truncated_and_foreign_files_are_refused() -> None:
    step = occt.write_model(_models()["cube"], "step")
    iges = occt.write_model(_models()["cube"], "iges")
    for data, fmt in [
        (step[: len(step) // 2], "step"),
        (iges[: len(iges) // 3], "iges"),
        (step, "brep"),
        (step, "iges"),
    ]:
        with pytest.raises(InvalidInput) as info:
            occt.read_model(data, fmt)
        assert info.value.code == "bad_file", fmt
    with pytest.raises(InvalidInput) as info:
        occt.read_model("text", "step")  # type: ignore[arg-type]
    assert info.value.code == "bad_type"


def test_bad_arguments_of_the_writers() -> None:
    model = _models()["plate"]
    for bad in (0.0, -1.0, float("nan"), "x"):
        with pytest.raises(InvalidInput) as info:
            occt.model_shape(model, bad)  # type: ignore[arg-type]
        assert info.value.code == "bad_tolerance"
    with pytest.raises(InvalidInput) as info:
        occt.write_model(model, "dxf")
    assert info.value.code == "bad_format"
    with pytest.raises(InvalidInput) as info:
        occt.write_model(model, "step", schema="AP203")
    assert info.value.code == "bad_schema"
    with pytest.raises(InvalidInput) as info:
        occt.write_model("model", "step")  # type: ignore[arg-type]
    assert info.value.code == "bad_type"
    ap242 = occt.write_model(model, "step", schema="AP242")
    assert b"AP242" in ap242[:2000] or b"ap242" in ap242[:2000].lower()


def test_a_bspline_face_without_loops_is_its_whole_domain() -> None:
    rng = np.random.default_rng(3)
    uu, vv = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 3), indexing="ij")
    poles = np.stack([uu, vv, rng.normal(scale=0.1, size=(4, 3))], -1)
    s = BSplineSurface(3, 2, [0.0, 1.0], [4, 4], [0.0, 1.0], [3, 3], poles)
    face = Face(s, reversed=True)
    (body,) = occt.model_shape(Model((Body("faces", (face,)),))).bodies
    assert body.area == pytest.approx(_green(face)[0], rel=1e-9)
    back = occt.read_model(occt.write_model(Model((Body("faces", (face,)),)), "brep"), "brep").model
    (f,) = back.bodies[0].faces
    assert f.reversed and np.allclose(f.surface.poles, poles, atol=0)


def test_iges_keeps_the_solid_s_name_and_colors() -> None:
    faces = _cube()
    faces[0] = Face(faces[0].surface, name="bottom", color=(0.9, 0.1, 0.2))
    model = Model((Body("solid", tuple(faces), name="cube", color=(0.2, 0.4, 0.6)),), name="one cube")
    back = occt.read_model(occt.write_model(model, "iges"), "iges").model
    (cube,) = back.bodies
    assert (cube.kind, cube.name) == ("solid", "cube")
    assert np.allclose(cube.color, (0.2, 0.4, 0.6), atol=1e-6)
    (bottom,) = [f for f in cube.faces if f.name == "bottom"]
    assert np.allclose(bottom.color, (0.9, 0.1, 0.2), atol=1e-6)
    assert sorted(f.name for f in cube.faces) == sorted(f.name for f in faces)


def test_a_surface_is_extended_exactly_to_hold_pcurves_past_its_domain() -> None:
    """``model_read._extended`` continues the end spans (blossoms): OCCT's extrapolation, to rounding."""
    from surfbridge.converters.occt.model_read import _extended

    rng = np.random.default_rng(11)
    for p, q, rational in [(1, 1, False), (3, 2, True), (2, 4, False), (5, 3, True)]:
        nu, nv = p + 2, q + 2  # one interior knot a direction
        uu, vv = np.meshgrid(np.linspace(0, 1, nu), np.linspace(0, 1, nv), indexing="ij")
        poles = np.stack([uu, vv, rng.normal(scale=0.2, size=(nu, nv))], -1)
        weights = rng.uniform(0.5, 2.0, (nu, nv)) if rational else None
        s = BSplineSurface(p, q, [0.0, 0.4, 1.0], [p + 1, 1, p + 1], [0.0, 0.5, 1.0], [q + 1, 1, q + 1], poles, weights)
        lo, hi = np.array([-2e-3, -1e-3]), np.array([1 + 3e-3, 1 + 1e-3])
        e = _extended(s, lo, hi)
        assert e.domain() == ((lo[0], hi[0]), (lo[1], hi[1]))
        g = occt.to_geom(s)
        u = rng.uniform(lo[0], hi[0], 40)
        v = rng.uniform(lo[1], hi[1], 40)
        theirs = np.array([g.Value(a, b).Coord() for a, b in zip(u, v, strict=True)])
        assert np.abs(e.evaluate(u, v)["points"] - theirs).max() < 1e-13, (p, q, rational)
