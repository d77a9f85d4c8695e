"""A ``Model`` to OCCT shapes (``model_shape``) and to STEP, IGES or BREP bytes (``write_model``).

Faces: each ``Face`` becomes ``TopoDS_Face``\\ s on its surface's conversion. A face with loops needs a
conversion of one patch (else ``multi_patch_trimmed_face``) whose parameter map is affine (checked on a
grid, else ``loops_need_affine_map``): the loops, written in the construction's parameters, are mapped
onto the patch by that affine map (exact: an affine image of a B-spline curve is the curve of the
images of its poles). Each loop curve becomes an edge on the surface (``BRepBuilderAPI_MakeEdge`` from
the ``Geom2d_BSplineCurve`` and the surface, between vertices shared with its neighbours; a curve whose
3-D image is a point becomes a degenerate edge), ``BRepLib::BuildCurves3d`` gives the edges' 3-D
curves, and ``BRepBuilderAPI_MakeFace(surface, outer wire)`` + ``Add(hole wires)`` the face (outer
counterclockwise, holes clockwise: forward on the patch). A face without loops gives one face per
patch, bounded by the patch's domain (``shapes.make_face``). The face is reversed when ``Face.reversed``
says so, counting the sign of the map's Jacobian (the patch's du x dv against the construction's).

Bodies: ``faces`` -> a compound; ``shell`` / ``solid`` -> ``BRepBuilderAPI_Sewing`` (tolerance: the
argument, default ``SEWING_TOLERANCE`` x ``model.size()``); a ``solid`` must sew without free edges
(else ``solid_not_closed``, field ``bodies.<i>``, with their count and the largest gap) and becomes
``BRepBuilderAPI_MakeSolid`` of the sewn shells, oriented outward (``BRepLib::OrientClosedSolid``, then
reversed if its volume is still negative). Placements become the bodies' ``TopLoc_Location``. Bodies
whose faces are the same ``Face`` objects (the instances ``read_model`` gives) are built once and
placed several times: the shape keeps the instancing, and STEP writes one part with several instances.

Writing STEP goes through an XCAF document (``STEPCAFControl_Writer``): an assembly named
``model.name`` with one component per body, each a part named ``body.name`` with its color, its faces'
names and colors as sub-shapes; colors are sRGB as STEP's ``COLOUR_RGB`` holds them. A ``faces``
body's color is written on each face without one (STEP keeps no color on a compound of faces;
``read_model`` moves a color shared by every loose face back to the body). IGES goes through
``IGESCAFControl_Writer`` (colors and names where IGES has them), BREP through ``BRepTools::Write``
(no metadata). Reals are written to 17 significant digits, as in ``exchange``.
"""

from __future__ import annotations

import functools
import io
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve
from OCP.BRepBuilderAPI import (
    BRepBuilderAPI_MakeEdge,
    BRepBuilderAPI_MakeFace,
    BRepBuilderAPI_MakeSolid,
    BRepBuilderAPI_MakeVertex,
    BRepBuilderAPI_Sewing,
)
from OCP.BRepCheck import BRepCheck_Analyzer
from OCP.BRepExtrema import BRepExtrema_DistShapeShape
from OCP.BRepGProp import BRepGProp
from OCP.BRepLib import BRepLib
from OCP.Geom import Geom_BSplineCurve, Geom_BSplineSurface
from OCP.Geom2d import Geom2d_BSplineCurve
from OCP.GeomAbs import GeomAbs_Shape
from OCP.gp import gp_Pnt, gp_Trsf
from OCP.GProp import GProp_GProps
from OCP.IGESCAFControl import IGESCAFControl_Writer
from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
from OCP.STEPCAFControl import STEPCAFControl_Writer
from OCP.STEPControl import STEPControl_AsIs
from OCP.StepData import StepData_Protocol, StepData_StepWriter
from OCP.TopAbs import (
    TopAbs_EDGE,
    TopAbs_FACE,
    TopAbs_FORWARD,
    TopAbs_REVERSED,
    TopAbs_SHELL,
    TopAbs_SOLID,
    TopAbs_WIRE,
)
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Edge, TopoDS_Face, TopoDS_Shape, TopoDS_Shell, TopoDS_Wire
from OCP.XCAFDoc import XCAFDoc_ColorType, XCAFDoc_DocumentTool, XCAFDoc_ShapeTool

from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput, KernelError
from ..core.model import Body, Face, Model, affine_patch_map
from ..core.surface import Conversion, identity_map
from . import _compat
from ._errors import occt_door
from .exchange import _STEP_STRING, REAL_FORMAT, STEP_SCHEMAS, _check_finite, _may_hold_nonfinite, iges_bytes
from .geom import curve_to_geom, to_geom
from .shapes import _compound, as_shape, make_face

__all__ = [
    "BuiltBody",
    "BuiltModel",
    "SEWING_TOLERANCE",
    "WRITE_FORMATS",
    "model_shape",
    "shape_figures",
    "write_model",
]

WRITE_FORMATS = ("step", "iges", "brep")
#: default sewing tolerance relative to the model's size (``Model.size()``).
SEWING_TOLERANCE = 1e-6
#: vertex and edge tolerance of built faces, relative to the model's size (OCCT's floor: 1e-7 absolute).
EDGE_TOLERANCE = 1e-9
#: the tolerances (x the edge tolerance) ``BRepLib::BuildCurves3d`` is asked for, in turn, until it succeeds.
CURVE_TOLERANCE_STEPS = (1.0, 10.0, 100.0, 1e3, 1e4)
#: areas and volumes are integrated (``BRepGProp``) on copies of the faces whose surfaces have at least this
#: many knot spans a direction (``_twin``).
INTEGRATION_SPANS = 4
#: relative precision asked of ``BRepGProp``'s adaptive integration of areas and volumes: its error
#: estimate is optimistic (a converted cylinder: 1.4e-7 off at 1e-9, 7e-10 at 1e-12; the default, fixed
#: Gauss order is 6e-4 off), so the request is well below the accuracy wanted.
PROPERTY_EPS = 1e-12
#: free edges looked at to report the largest gap of a solid that does not close.
MAX_GAP_EDGES = 64

_S = _compat.static
_RGB = Quantity_TypeOfColor.Quantity_TOC_sRGB


class _PartFigures:
    """OCCT's figures of one part, computed on first use and shared by its instances (rigid placements
    change none of them)."""

    def __init__(self, part: TopoDS_Shape, solid: bool) -> None:
        self._part = part
        self._solid = solid
        self._face_areas: list[float] | None = None

    @functools.cached_property
    def valid(self) -> bool:
        return bool(BRepCheck_Analyzer(self._part).IsValid())

    @functools.cached_property
    def area(self) -> float:
        if self._face_areas is not None:  # the same integration, face by face
            return float(sum(self._face_areas))
        return _figures(self._part, False)[0]

    @functools.cached_property
    def volume(self) -> float | None:
        return _volume(self._part) if self._solid else None

    def face_areas(self, faces: Sequence[TopoDS_Face]) -> list[float]:
        """``BRepGProp`` area of each face, by the integration of ``_figures`` (cached per part)."""
        if self._face_areas is None:
            out = []
            for f in faces:
                props = GProp_GProps()
                _S(BRepGProp, "SurfaceProperties")(_twin(f), props, PROPERTY_EPS)
                out.append(float(props.Mass()))
            self._face_areas = out
        return self._face_areas


@dataclass(frozen=True, eq=False)
class BuiltBody:
    """One body of a model as OCCT shapes, with OCCT's own figures for it.

    ``valid``, ``area`` and ``volume`` are computed on first use (writing a file needs none of them) and
    shared by the instances of one part.

    Attributes:
        kind: the body's kind.
        shape: the body at its placement (``part.Located(location)``).
        part: the body in its own coordinates (shared by instances of one part).
        location: the placement.
        faces: the body's ``TopoDS_Face``\\ s in ``part`` (after sewing), one or more per ``Body.faces``
            entry (several for an untrimmed face of several patches).
        face_of: for each entry of ``faces``, its index in ``Body.faces``.
        free_edges: edges bounding one face only after sewing (0 for a closed shell; seams and
            degenerate edges are not free; 0 for a ``faces`` body, which is not sewn).
        sewing_tolerance: the tolerance the faces were sewn with (None for ``faces``).
    """

    kind: str
    shape: TopoDS_Shape
    part: TopoDS_Shape
    location: TopLoc_Location
    faces: tuple[TopoDS_Face, ...]
    face_of: tuple[int, ...]
    free_edges: int
    sewing_tolerance: float | None
    _figures: _PartFigures = field(repr=False)

    @property
    def valid(self) -> bool:
        """``BRepCheck_Analyzer(shape).IsValid()``."""
        return self._figures.valid

    @property
    def area(self) -> float:
        """``BRepGProp::SurfaceProperties`` of the body's faces (see ``_figures``)."""
        return self._figures.area

    @property
    def volume(self) -> float | None:
        """``BRepGProp::VolumeProperties`` of a solid (> 0); None for other kinds."""
        return self._figures.volume

    def face_areas(self, count: int) -> list[float]:
        """``BRepGProp`` area of each of the body's ``count`` model faces (the OCCT faces of one model face
        summed, by ``face_of``)."""
        out = [0.0] * count
        for area, k in zip(self._figures.face_areas(self.faces), self.face_of, strict=True):
            out[k] += area
        return out


@dataclass(frozen=True, eq=False)
class BuiltModel:
    """A model as OCCT shapes.

    Attributes:
        model: the model built.
        shape: a compound of every body at its placement.
        bodies: one ``BuiltBody`` per ``model.bodies`` entry.
    """

    model: Model
    shape: TopoDS_Compound
    bodies: tuple[BuiltBody, ...]

    @property
    def area(self) -> float:
        """Total face area of the bodies."""
        return float(sum(b.area for b in self.bodies))

    @property
    def volume(self) -> float:
        """Total volume of the solid bodies."""
        return float(sum(b.volume or 0.0 for b in self.bodies))


# ----------------------------------------------------------------- faces
def _mapped(c: BSplineCurve, a: np.ndarray, b: np.ndarray) -> BSplineCurve:
    if np.array_equal(a, np.eye(2)) and not b.any():
        return c
    poles = np.zeros_like(c.poles)
    poles[:, :2] = c.poles[:, :2] @ a.T + b
    return BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights)


def _geom2d(c: BSplineCurve) -> Geom2d_BSplineCurve:
    poles = _compat.points2d_1d(c.poles[:, :2])
    knots, mults = _compat.reals_1d(c.knots), _compat.ints_1d(c.mults)
    if c.weights is None:
        return Geom2d_BSplineCurve(poles, knots, mults, c.degree, False)
    return Geom2d_BSplineCurve(poles, _compat.reals_1d(c.weights), knots, mults, c.degree, False)


def _point(g: Geom_BSplineSurface, uv: np.ndarray) -> np.ndarray:
    p = g.Value(float(uv[0]), float(uv[1]))
    return np.array([p.X(), p.Y(), p.Z()])


def _ends(c: BSplineCurve) -> tuple[np.ndarray, np.ndarray]:
    """(start, end) (u, v) of a loop curve: its end poles when clamped."""
    if c.mults[0] == c.degree + 1 and c.mults[-1] == c.degree + 1:
        return c.poles[0, :2], c.poles[-1, :2]
    a, b = c.domain()
    pts = c(np.array([a, b]))
    return pts[0, :2], pts[1, :2]


def _images(patch: BSplineSurface, curves: Sequence[BSplineCurve]) -> list[np.ndarray]:
    """Points of each curve's 3-D image (a few per span and degree; numpy, in one evaluation)."""
    uvs = []
    for c in curves:
        spans = max(1, c.knots.size - 1)
        t = np.linspace(c.knots[0], c.knots[-1], 2 * spans * c.degree + 3)
        uvs.append(c.derivatives(t, 0)[:, 0, :2])
    (u0, u1), (v0, v1) = patch.domain()
    allp = np.concatenate(uvs)
    pts = patch.evaluate(np.clip(allp[:, 0], u0, u1), np.clip(allp[:, 1], v0, v1))["points"]
    return np.split(pts, np.cumsum([len(x) for x in uvs])[:-1])


def _wire(
    curves: Sequence[BSplineCurve],
    g: Geom_BSplineSurface,
    patch: BSplineSurface,
    tol: float,
    where: tuple[str | int, ...],
) -> TopoDS_Wire:
    """A wire of edges on the surface along the loop's curves (in the patch's parameters)."""
    builder = BRep_Builder()
    n = len(curves)
    ends = [_ends(c) for c in curves]
    vertices: list[Any] = []
    made: list[tuple[np.ndarray, Any]] = []  # one vertex per 3-D point: a closed edge (a full circle,
    for k in range(n):  # a degenerate edge) starts and ends at the same vertex
        prev_end, start = ends[k - 1][1], ends[k][0]
        pa, pb = _point(g, prev_end), _point(g, start)
        p = 0.5 * (pa + pb)
        vtol = max(tol, 1.5 * float(np.linalg.norm(pa - pb)))
        vertex = next((v for q, v in made if float(np.linalg.norm(q - p)) <= tol), None)
        if vertex is None:
            vertex = BRepBuilderAPI_MakeVertex(gp_Pnt(*p.tolist())).Vertex()
            made.append((p, vertex))
        builder.UpdateVertex(vertex, vtol)
        vertices.append(vertex)
    images = _images(patch, curves)
    seams = _seams(curves, images, tol)
    affine = _affine_surface(g)
    edges: list[Any] = [None] * n
    for k, c in enumerate(curves):
        if edges[k] is not None:
            continue
        v1, v2 = vertices[k], vertices[(k + 1) % n]
        t0, t1 = c.domain()
        g2 = _geom2d(c)
        image = images[k]
        if float(np.linalg.norm(image - image[0], axis=1).max()) <= tol:
            edges[k] = _degenerate_edge(g2, g, v1, v2, t0, t1, tol)
            continue
        maker = BRepBuilderAPI_MakeEdge(g2, g, v1, v2, t0, t1)
        if not maker.IsDone():
            raise KernelError(
                f"BRepBuilderAPI_MakeEdge failed on curve {k} of a loop (error {maker.Error()})", code="edge_not_done"
            )
        edge = maker.Edge()
        exact = _exact_curve3d(c, g, affine)
        if exact is not None:
            builder.UpdateEdge(edge, exact, tol)
            builder.Range(edge, t0, t1, True)
            builder.SameParameter(edge, True)
            builder.SameRange(edge, True)
        else:
            _curve3d(edge, tol)
        j = seams.get(k)
        if j is not None:  # the same edge runs back along curve j: one seam edge with two pcurves
            back = curves[j]
            pc2 = BSplineCurve(1, np.array([t0, t1]), np.array([2, 2]), back.poles[::-1].copy())
            builder.UpdateEdge(edge, g2, _geom2d(pc2), g, TopLoc_Location(), tol)
            edges[j] = edge.Reversed()
        edges[k] = edge
    wire = TopoDS_Wire()
    builder.MakeWire(wire)
    for edge in edges:
        builder.Add(wire, edge)
    return wire


def _is_segment(c: BSplineCurve) -> bool:
    """A straight segment from its first pole to its last (degree 1, two poles, clamped)."""
    return c.degree == 1 and c.poles.shape[0] == 2 and c.mults.tolist() == [2, 2]


def _seams(curves: Sequence[BSplineCurve], images: Sequence[np.ndarray], tol: float) -> dict[int, int]:
    """Pairs (k -> j) of straight loop curves that run along the same 3-D line in opposite directions: the
    two sides of a closed surface's seam (a full cylinder's u = 0 and u = 2 pi)."""
    lines = [k for k, c in enumerate(curves) if _is_segment(c)]
    out: dict[int, int] = {}
    used: set[int] = set()
    for a in lines:
        if a in used:
            continue
        ia = images[a]
        if float(np.linalg.norm(ia - ia[0], axis=1).max()) <= tol:
            continue
        for b in lines:
            if b == a or b in used or images[b].shape != ia.shape:
                continue
            if float(np.linalg.norm(ia - images[b][::-1], axis=1).max()) <= tol:
                out[a] = b
                used.update((a, b))
                break
    return out


def _affine_surface(g: Geom_BSplineSurface) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """(origin, d/du, d/dv) when the surface is an affine map of its parameters (a bilinear parallelogram)."""
    if g.UDegree() != 1 or g.VDegree() != 1 or g.NbUPoles() != 2 or g.NbVPoles() != 2:
        return None
    if g.IsURational() or g.IsVRational():
        return None
    p = [[np.array(g.Pole(i, j).Coord()) for j in (1, 2)] for i in (1, 2)]
    twist = p[0][0] - p[1][0] - p[0][1] + p[1][1]
    size = max(float(np.linalg.norm(p[1][1] - p[0][0])), float(np.linalg.norm(p[1][0] - p[0][1])), 1e-300)
    if float(np.linalg.norm(twist)) > 1e-14 * size:
        return None
    u0, u1, v0, v1 = g.Bounds()
    du = (p[1][0] - p[0][0]) / (u1 - u0)
    dv = (p[0][1] - p[0][0]) / (v1 - v0)
    return p[0][0] - u0 * du - v0 * dv, du, dv


def _exact_curve3d(
    c: BSplineCurve, g: Geom_BSplineSurface, affine: tuple[np.ndarray, np.ndarray, np.ndarray] | None
) -> Any:
    """The exact 3-D image of a loop curve, parametrized like it, where it has a closed form: on an affine
    surface (the curve's poles mapped, weights kept) or along an iso-parameter line (the surface's iso
    curve, segmented and reparametrized affinely). None otherwise (``BRepLib::BuildCurve3d`` approximates)."""
    if affine is not None:
        o, du, dv = affine
        poles = o + np.outer(c.poles[:, 0], du) + np.outer(c.poles[:, 1], dv)
        return curve_to_geom(BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights))
    if not _is_segment(c):
        return None
    (a_u, a_v), (b_u, b_v) = c.poles[0, :2], c.poles[1, :2]
    t0, t1 = c.domain()
    if a_u == b_u and a_v != b_v:
        iso, lo, hi = g.UIso(float(a_u)), a_v, b_v
    elif a_v == b_v and a_u != b_u:
        iso, lo, hi = g.VIso(float(a_v)), a_u, b_u
    else:
        return None
    if not isinstance(iso, Geom_BSplineCurve):
        return None
    first, last = (lo, hi) if lo < hi else (hi, lo)
    if first > iso.FirstParameter() or last < iso.LastParameter():
        iso.Segment(float(first), float(last))
    if lo > hi:
        iso.Reverse()
    knots = np.array([iso.Knot(i) for i in range(1, iso.NbKnots() + 1)])
    a, b = float(iso.FirstParameter()), float(iso.LastParameter())  # not the end knots when unclamped
    iso.SetKnots(_compat.reals_1d(t0 + (knots - a) * (t1 - t0) / (b - a)))
    return iso


def _degenerate_edge(
    g2: Geom2d_BSplineCurve, g: Geom_BSplineSurface, v1: Any, v2: Any, t0: float, t1: float, tol: float
) -> TopoDS_Edge:
    """An edge whose 3-D image is a point (a collapsed side of the surface): pcurve only, flagged degenerate."""
    builder = BRep_Builder()
    edge = TopoDS_Edge()
    builder.MakeEdge(edge)
    builder.UpdateEdge(edge, g2, g, TopLoc_Location(), tol)
    builder.Range(edge, t0, t1)
    builder.Degenerated(edge, True)
    builder.Add(edge, v1.Oriented(TopAbs_FORWARD))
    builder.Add(edge, v2.Oriented(TopAbs_REVERSED))
    return edge


def _domain_loop(s: BSplineSurface) -> list[BSplineCurve]:
    (u0, u1), (v0, v1) = s.domain()
    corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1), (u0, v0)]
    return [
        BSplineCurve.bezier([[a[0], a[1], 0.0], [b[0], b[1], 0.0]])
        for a, b in zip(corners[:-1], corners[1:], strict=True)
    ]


def _orientation_sign(face: Face, conv: Conversion, k: int) -> float:
    """sign(det d(patch k)/d(construction)) at a construction point that maps into patch k (+1 if none found)."""
    (u0, u1), (v0, v1) = face.surface.domain()
    n = 9
    uu, vv = np.meshgrid(np.linspace(u0, u1, n + 2)[1:-1], np.linspace(v0, v1, n + 2)[1:-1], indexing="ij")
    u, v = uu.ravel(), vv.ravel()
    idx = np.asarray(conv.param_map(u, v)[0]).ravel()
    hit = np.flatnonzero(idx == k)
    if hit.size == 0:
        return 1.0
    i = int(hit[0])
    h = 1e-6 * max(u1 - u0, v1 - v0)
    pu = np.array([u[i], u[i] + h, u[i]])
    pv = np.array([v[i], v[i], v[i] + h])
    kk, s, t = (np.asarray(a, dtype=np.float64).ravel() for a in conv.param_map(pu, pv))
    if np.any(kk != k):
        return 1.0
    det = (s[1] - s[0]) * (t[2] - t[0]) - (s[2] - s[0]) * (t[1] - t[0])
    return -1.0 if det < 0 else 1.0


def _build_face(face: Face, tol: float, where: tuple[str | int, ...]) -> list[TopoDS_Face]:
    """The face's TopoDS_Faces (one per patch when it has no loops)."""
    conv = face.surface.to_bspline()
    if face.outer is None and not face.holes:
        out = []
        for k, patch in enumerate(conv.patches):
            f = make_face(patch)
            flip = (_orientation_sign(face, conv, k) < 0) if conv.param_map is not identity_map else False
            if face.reversed != flip:
                f = _S(TopoDS, "Face")(f.Reversed())
            out.append(f)
        return out
    if len(conv.patches) != 1:
        raise InvalidInput(
            f"a face with loops needs a surface converted to one patch; {face.surface.kind} gives "
            f"{len(conv.patches)} (split the face, one per patch, or give it a bspline surface)",
            code="multi_patch_trimmed_face",
            field=where,
        )
    a, b = affine_patch_map(face, conv, where)
    patch = conv.patches[0]
    g = to_geom(patch)
    outer = [_mapped(c, a, b) for c in face.outer.curves] if face.outer is not None else _domain_loop(patch)
    holes = [[_mapped(c, a, b) for c in h.curves] for h in face.holes]
    flip = float(np.linalg.det(a)) < 0
    if flip:  # the map turns the loops round: outer clockwise on the patch
        outer = [_reversed(c) for c in reversed(outer)] if face.outer is not None else outer
        holes = [[_reversed(c) for c in reversed(h)] for h in holes]
    maker = BRepBuilderAPI_MakeFace(g, _wire(outer, g, patch, tol, (*where, "outer")), True)
    for i, h in enumerate(holes):
        maker.Add(_wire(h, g, patch, tol, (*where, "holes", i)))
    if not maker.IsDone():
        raise KernelError(f"BRepBuilderAPI_MakeFace failed (error {maker.Error()})", code="face_not_done")
    f = maker.Face()
    if face.reversed != flip:
        f = _S(TopoDS, "Face")(f.Reversed())
    return [f]


def _curve3d(edge: TopoDS_Edge, tol: float) -> None:
    """The edge's 3-D curve (``BRepLib::BuildCurve3d`` from its pcurve), approximated within ``tol`` if OCCT
    can, else within the first of 10x, 100x ... 1e4x ``tol`` it reaches (the edge's tolerance records
    it; areas and volumes are integrated on the exact pcurves)."""
    build = _S(BRepLib, "BuildCurve3d")
    for factor in CURVE_TOLERANCE_STEPS:
        if build(edge, tol * factor, GeomAbs_Shape.GeomAbs_C1, 14, 256):
            return
    raise KernelError(
        f"BRepLib::BuildCurve3d could not approximate an edge within {tol * CURVE_TOLERANCE_STEPS[-1]:.3g}",
        code="edge_not_done",
    )


def _reversed(c: BSplineCurve) -> BSplineCurve:
    a, b = c.domain()
    w = None if c.weights is None else c.weights[::-1]
    return BSplineCurve(c.degree, (a + b) - c.knots[::-1], c.mults[::-1], c.poles[::-1], w)


# ----------------------------------------------------------------- bodies
def _explore(shape: TopoDS_Shape, what: Any) -> list[TopoDS_Shape]:
    out = []
    exp = TopExp_Explorer(shape, what)
    while exp.More():
        out.append(exp.Current())
        exp.Next()
    return out


def _location(m: np.ndarray | None) -> TopLoc_Location:
    if m is None:
        return TopLoc_Location()
    trsf = gp_Trsf()
    r = np.asarray(m, dtype=np.float64)
    trsf.SetValues(*(float(x) for x in r[:3, :4].ravel()))
    return TopLoc_Location(trsf)


def _refined(g: Geom_BSplineSurface) -> Geom_BSplineSurface:
    """A copy of the surface with knots inserted until each direction has ``INTEGRATION_SPANS`` spans
    (uniformly within each span; the surface and its parameters are unchanged)."""
    r = g.Copy()
    for direction in ("u", "v"):
        nk = r.NbUKnots() if direction == "u" else r.NbVKnots()
        knot = r.UKnot if direction == "u" else r.VKnot
        spans = nk - 1
        if spans >= INTEGRATION_SPANS:
            continue
        per = -(-INTEGRATION_SPANS // spans)  # ceil
        new = [knot(i) + (knot(i + 1) - knot(i)) * j / per for i in range(1, nk) for j in range(1, per)]
        arr, mults = _compat.reals_1d(np.array(new)), _compat.ints_1d(np.ones(len(new), dtype=np.int64))
        if direction == "u":
            r.InsertUKnots(arr, mults, 0.0, True)
        else:
            r.InsertVKnots(arr, mults, 0.0, True)
    return r  # type: ignore[no-any-return]


def _twin(face: TopoDS_Face) -> TopoDS_Face:
    """The face on its refined surface (``_refined``) with the same pcurves: what OCCT integrates.

    ``BRepGProp`` integrates a face with a fixed Gauss order per knot span of its surface (from the
    degrees): on a rational patch of one span (a Bezier hemisphere) its area is off by 2e-5; four
    spans a direction bring it to 1e-15. The twin holds only what the integration reads (surface,
    pcurves, ranges, orientations).
    """
    loc = TopLoc_Location()
    g = _S(BRep_Tool, "Surface")(face, loc)
    if not isinstance(g, Geom_BSplineSurface) or min(g.NbUKnots(), g.NbVKnots()) - 1 >= INTEGRATION_SPANS:
        return face
    r = _refined(g)
    builder = BRep_Builder()
    fwd = _S(TopoDS, "Face")(face.Oriented(TopAbs_FORWARD))
    twin = TopoDS_Face()
    builder.MakeFace(twin, r, loc, _S(BRep_Tool, "Tolerance")(fwd))
    for w in _explore(fwd, TopAbs_WIRE):
        wire = TopoDS_Wire()
        builder.MakeWire(wire)
        for e in _explore(w, TopAbs_EDGE):
            edge = _S(TopoDS, "Edge")(e)
            tol = _S(BRep_Tool, "Tolerance")(edge)
            new = TopoDS_Edge()
            builder.MakeEdge(new)
            first, last = _S(BRep_Tool, "Range")(edge, fwd)
            if _S(BRep_Tool, "IsClosed")(edge, fwd):
                c1 = _compat.curve_on_face(_S(TopoDS, "Edge")(edge.Oriented(TopAbs_FORWARD)), fwd)[0]
                c2 = _compat.curve_on_face(_S(TopoDS, "Edge")(edge.Oriented(TopAbs_REVERSED)), fwd)[0]
                builder.UpdateEdge(new, c1, c2, r, loc, tol)
            else:
                builder.UpdateEdge(new, _compat.curve_on_face(edge, fwd)[0], r, loc, tol)
            builder.Range(new, r, loc, first, last)
            builder.Degenerated(new, _S(BRep_Tool, "Degenerated")(edge))
            builder.Add(wire, new.Oriented(edge.Orientation()))  # the explorer composed the wire's orientation
        builder.Add(twin, wire)
    return _S(TopoDS, "Face")(twin.Oriented(face.Orientation()))


@occt_door
def shape_figures(shape: Any) -> tuple[float, float]:
    """(area, volume) of any shape by the integration ``BuiltBody`` uses (``_figures``): the volume sums
    the shape's solids (0.0 without one). For comparing a model's figures with a file's own shape.

    Raises:
        InvalidInput: not a shape.
    """
    sh = as_shape(shape)
    area = _figures(sh, False)[0]
    volume = sum(_figures(s, True)[1] or 0.0 for s in _explore(sh, TopAbs_SOLID))
    return area, float(volume)


def _figures(shape: TopoDS_Shape, solid: bool) -> tuple[float, float | None]:
    """(area, volume or None) of the shape's faces by ``BRepGProp``: adaptive Gauss integration to
    ``PROPERTY_EPS`` (the pcurves: a rational circle needs it) on the faces' twins (the surface's spans)."""
    faces = [_twin(_S(TopoDS, "Face")(f)) for f in _explore(shape, TopAbs_FACE)]
    comp = _compound(faces)
    props = GProp_GProps()
    _S(BRepGProp, "SurfaceProperties")(comp, props, PROPERTY_EPS)
    area = float(props.Mass())
    if not solid:
        return area, None
    return area, _volume(shape, faces)


def _volume(shape: TopoDS_Shape, twins: Sequence[TopoDS_Face] | None = None) -> float:
    """``BRepGProp::VolumeProperties`` of the shape's faces (their twins), to ``PROPERTY_EPS``."""
    faces = [_twin(_S(TopoDS, "Face")(f)) for f in _explore(shape, TopAbs_FACE)] if twins is None else twins
    props = GProp_GProps()
    _S(BRepGProp, "VolumeProperties")(_compound(faces), props, PROPERTY_EPS)
    return float(props.Mass())


def _largest_gap(sewing: BRepBuilderAPI_Sewing) -> float | None:
    """The largest distance from a free edge's midpoint to the nearest other free edge (None for one edge)."""
    edges = [sewing.FreeEdge(i) for i in range(1, min(sewing.NbFreeEdges(), MAX_GAP_EDGES) + 1)]
    if len(edges) < 2:
        return None
    worst = 0.0
    for i, e in enumerate(edges):
        curve = BRepAdaptor_Curve(e)
        mid = curve.Value(0.5 * (curve.FirstParameter() + curve.LastParameter()))
        vertex = BRepBuilderAPI_MakeVertex(mid).Vertex()
        best = np.inf
        for j, other in enumerate(edges):
            if i != j:
                dist = BRepExtrema_DistShapeShape(vertex, other)
                if dist.IsDone():
                    best = min(best, float(dist.Value()))
        worst = max(worst, best)
    return worst


def _sew(faces: Sequence[TopoDS_Face], tol: float) -> tuple[BRepBuilderAPI_Sewing, TopoDS_Shape]:
    sewing = BRepBuilderAPI_Sewing(tol)
    for f in faces:
        sewing.Add(f)
    sewing.Perform()
    sewn = sewing.SewedShape()
    if sewn.IsNull():
        raise KernelError("BRepBuilderAPI_Sewing gave a null shape", code="sewing_failed")
    if sewn.ShapeType() == TopAbs_FACE:  # one face sewn onto itself: put it in a shell
        shell = TopoDS_Shell()
        builder = BRep_Builder()
        builder.MakeShell(shell)
        builder.Add(shell, sewn)
        sewn = shell
    return sewing, sewn


def _solid(shells: Sequence[TopoDS_Shape]) -> TopoDS_Shape:
    maker = BRepBuilderAPI_MakeSolid()
    for sh in shells:
        maker.Add(_S(TopoDS, "Shell")(sh))
    solid = maker.Solid()
    if not _S(BRepLib, "OrientClosedSolid")(solid):  # OCCT could not classify: the volume's sign decides
        props = GProp_GProps()
        _S(BRepGProp, "VolumeProperties")(solid, props)  # the sign only: the default (fast) integration
        if props.Mass() < 0.0:
            solid = _S(TopoDS, "Solid")(solid.Reversed())
    return solid


def _build_part(
    body: Body, b: int, tol: float, sew_tol: float
) -> tuple[TopoDS_Shape, list[TopoDS_Face], list[int], int, float | None]:
    """A body's shape in its own coordinates.

    Returns:
        (shape, its faces, each face's index in ``body.faces``, free edges, sewing tolerance).
    """
    faces: list[TopoDS_Face] = []
    owner: list[int] = []
    for i, face in enumerate(body.faces):
        built = _build_face(face, tol, ("bodies", b, "faces", i))
        faces.extend(built)
        owner.extend([i] * len(built))
    if body.kind == "faces":
        return _compound(faces), faces, owner, 0, None
    sewing, sewn = _sew(faces, sew_tol)
    free = int(sewing.NbFreeEdges())
    final = [_S(TopoDS, "Face")(sewing.Modified(f)) if sewing.IsModified(f) else f for f in faces]
    if body.kind == "shell":
        return sewn, final, owner, free, sew_tol
    if free:
        gap = _largest_gap(sewing)
        detail = f"the largest gap is {gap:.3g}" if gap is not None else "no other free edge to meet it"
        raise InvalidInput(
            f"the solid's faces do not close: sewn with tolerance {sew_tol:.3g}, {free} free edge(s) remain ({detail})",
            code="solid_not_closed",
            field=("bodies", b),
        )
    shells = _explore(sewn, TopAbs_SHELL)
    if not shells:
        raise InvalidInput("the solid's faces sew into no shell", code="solid_not_closed", field=("bodies", b))
    return _solid(shells), final, owner, 0, sew_tol


@occt_door
def model_shape(model: Model, tolerance: float | None = None) -> BuiltModel:
    """Build every body of the model in OCCT (see the module docstring for the rules).

    Args:
        model: the model.
        tolerance: the sewing tolerance for ``shell`` and ``solid`` bodies (model units); default
            ``model.tolerance``, else ``SEWING_TOLERANCE`` x ``model.size()``. ``read_model`` sets a
            file's own (``ImportedModel.tolerance``): it sews what OCCT sewed.

    Returns:
        The shapes with, per body, OCCT's free edge count, validity, area and volume.

    Raises:
        InvalidInput: not a Model; a bad tolerance; ``multi_patch_trimmed_face``,
            ``loops_need_affine_map`` (field ``bodies.<i>.faces.<j>``); ``solid_not_closed`` (field
            ``bodies.<i>``).
        KernelError: OCCT failed to build an edge, a face or a solid that passed these checks.
    """
    if not isinstance(model, Model):
        raise InvalidInput(f"expected a Model, got {type(model).__name__}", code="bad_type")
    size = max(model.size(), 1e-300)
    if tolerance is None:
        tolerance = model.tolerance if model.tolerance is not None else SEWING_TOLERANCE * size
    try:
        sew_tol = float(tolerance)
    except (TypeError, ValueError) as exc:
        raise InvalidInput("tolerance must be a number", code="bad_tolerance", field=("tolerance",)) from exc
    if not (np.isfinite(sew_tol) and sew_tol > 0.0):
        raise InvalidInput("tolerance must be finite and > 0", code="bad_tolerance", field=("tolerance",))
    edge_tol = max(1e-7, EDGE_TOLERANCE * size)
    parts: dict[tuple[Any, ...], tuple[TopoDS_Shape, list[TopoDS_Face], list[int], int, float | None]] = {}
    figures: dict[tuple[Any, ...], _PartFigures] = {}
    built: list[BuiltBody] = []
    for b, body in enumerate(model.bodies):
        key = (body.kind, *(id(f) for f in body.faces))
        if key not in parts:
            parts[key] = _build_part(body, b, edge_tol, sew_tol)
            figures[key] = _PartFigures(parts[key][0], body.kind == "solid")
        part, faces, owner, free, used_tol = parts[key]
        loc = _location(body.placement)
        placed = part.Located(loc) if body.placement is not None else part
        built.append(BuiltBody(body.kind, placed, part, loc, tuple(faces), tuple(owner), free, used_tol, figures[key]))
    return BuiltModel(model, _compound([bb.shape for bb in built]), tuple(built))


# ----------------------------------------------------------------- writing
def _color(rgb: tuple[float, float, float]) -> Quantity_Color:
    return Quantity_Color(float(rgb[0]), float(rgb[1]), float(rgb[2]), _RGB)


def _xcaf(built: BuiltModel) -> Any:
    """An XCAF document: an assembly (the model) of one component per body, parts named and colored."""
    doc = _compat.new_xcaf_document()
    tool = _S(XCAFDoc_DocumentTool, "ShapeTool")(doc.Main())
    colors = _S(XCAFDoc_DocumentTool, "ColorTool")(doc.Main())
    _S(XCAFDoc_ShapeTool, "SetAutoNaming")(False)
    root = tool.NewShape()
    _compat.set_label_name(root, built.model.name or "model")
    labels: list[tuple[TopoDS_Shape, Any]] = []
    surf = XCAFDoc_ColorType.XCAFDoc_ColorSurf
    for body, bb in zip(built.model.bodies, built.bodies, strict=True):
        label = next((lab for shape, lab in labels if shape.IsSame(bb.part)), None)
        if label is None:
            label = tool.AddShape(bb.part, False, False)
            labels.append((bb.part, label))
            if body.name:
                _compat.set_label_name(label, body.name)
            if body.color is not None:
                colors.SetColor(label, _color(body.color), surf)
            for f, i in zip(bb.faces, bb.face_of, strict=True):
                face = body.faces[i]
                color = face.color if face.color is not None else (body.color if body.kind == "faces" else None)
                if face.name is None and color is None:
                    continue
                sub = tool.AddSubShape(label, f)
                if sub.IsNull():
                    continue
                if face.name:
                    _compat.set_label_name(sub, face.name)
                if color is not None:
                    colors.SetColor(sub, _color(color), surf)
        comp = tool.AddComponent(root, label, bb.location)
        if body.name and not comp.IsNull():
            _compat.set_label_name(comp, body.name)
    tool.UpdateAssemblies()
    return doc


def _write_step(built: BuiltModel, schema: str) -> bytes:
    if schema not in STEP_SCHEMAS:
        raise InvalidInput(
            f"schema must be one of {sorted(STEP_SCHEMAS)}, got {schema!r}", code="bad_schema", field=("schema",)
        )
    doc = _xcaf(built)
    with _compat.quiet():
        writer = STEPCAFControl_Writer()  # initialises the STEP parameters set next
        writer.SetNameMode(True)
        writer.SetColorMode(True)
        _compat.set_static_text("write.step.schema", STEP_SCHEMAS[schema])
        _compat.set_static_int("write.stepcaf.subshapes.name", 1)
        if not writer.Transfer(doc, STEPControl_AsIs):
            raise KernelError("STEP transfer of the model failed", code="step_transfer_failed")
        model = writer.ChangeWriter().Model()
        protocol = model.Protocol()
        if model.NbEntities() == 0 or not isinstance(protocol, StepData_Protocol):
            raise KernelError("the STEP model is empty", code="step_transfer_failed")
        step = StepData_StepWriter(model)
        step.FloatWriter().SetFormat(REAL_FORMAT)
        step.SendModel(protocol, False)
        buf = io.BytesIO()
        ok = step.Print(buf)
    data = buf.getvalue()
    if not ok or not data:
        raise KernelError("STEP write failed", code="step_write_failed")
    if _may_hold_nonfinite(data):
        _check_finite(_STEP_STRING.sub(b"''", data), "STEP")
    return data


def _write_iges(built: BuiltModel) -> bytes:
    doc = _xcaf(built)
    with _compat.quiet():
        IGESCAFControl_Writer()  # initialises the IGES parameters set next (a writer reads them when made)
        _compat.set_static_int("write.iges.brep.mode", 1)  # solids and shells as B-rep entities (186, 514)
        writer = IGESCAFControl_Writer()
        writer.SetNameMode(True)
        writer.SetColorMode(True)
        if not writer.Transfer(doc):
            raise KernelError("IGES transfer of the model failed", code="iges_write_failed")
        data = iges_bytes(writer)
    if _may_hold_nonfinite(data):
        _check_finite(data, "IGES")
    return data


def _write_brep(built: BuiltModel) -> bytes:
    data = _compat.write_brep_stream(built.shape)
    if not data:
        raise KernelError("BREP write produced no bytes", code="brep_write_failed")
    _check_finite(data, "BREP")
    return data


@occt_door
def write_model(model_or_built: Model | BuiltModel, fmt: str, schema: str = "AP214") -> bytes:
    """STEP, IGES or BREP bytes of a model (names, colors and the assembly where the format has them).

    Args:
        model_or_built: a Model (built with ``model_shape`` at its default tolerance) or a BuiltModel.
        fmt: ``"step"``, ``"iges"`` or ``"brep"``.
        schema: STEP only: ``"AP214"`` or ``"AP242"``.

    Returns:
        The file's bytes.

    Raises:
        InvalidInput: ``bad_format``, ``bad_schema``, ``bad_type``, or see ``model_shape``.
        KernelError: OCCT's transfer or write failed, or the output holds non-finite numbers.
    """
    key = str(fmt).lower().lstrip(".") if isinstance(fmt, str) else ""
    key = {"stp": "step", "igs": "iges", "brp": "brep"}.get(key, key)
    if key not in WRITE_FORMATS:
        raise InvalidInput(
            f"format must be one of {', '.join(WRITE_FORMATS)}, got {fmt!r}", code="bad_format", field=("fmt",)
        )
    if isinstance(model_or_built, BuiltModel):
        built = model_or_built
    elif isinstance(model_or_built, Model):
        built = model_shape(model_or_built)
    else:
        raise InvalidInput(f"expected a Model or a BuiltModel, got {type(model_or_built).__name__}", code="bad_type")
    if key == "step":
        return _write_step(built, schema)
    if key == "iges":
        return _write_iges(built)
    return _write_brep(built)
