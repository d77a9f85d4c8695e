"""STEP, IGES and BREP bytes to a ``Model``: trimmed faces, bodies and assemblies (``read_model``).

Reading:

- STEP: ``STEPCAFControl_Reader`` into an XCAF document (product names, colors, face names, the
  assembly tree with the placements of its instances);
- IGES: ``IGESCAFControl_Reader`` into an XCAF document (its layout checked first, as
  ``exchange.read_iges``; B-spline continuity kept as written);
- BREP: ``BRepTools::Read`` (no names, no colors).

The reader's load check list (Fail and Warning messages) goes to ``ImportedModel.warnings``: a file is
refused (``InvalidInput`` ``bad_file``) only when nothing can be transferred (status not
``RetDone``, no root, a null shape, no face).

Bodies (see ``models`` for the whole convention): one per solid (``solid``), per free shell of two or
more faces (``shell``) and one for the loose faces of a part (``faces``; a free shell of one face is a
loose face: STEP writes loose faces as one-face open shells). Single-face parts that follow each other
at the same placement (IGES free surfaces) share one ``faces`` body, the part's name and color going to
the face. Each placed instance of a part is its own body, ``placement`` = where the instance sits (the
assembly chain times the shape's own location, 4 x 4 row-major; None for the identity), its faces in
the part's own coordinates; instances share their ``Face`` objects.

Faces: the surface as OCCT holds it when it is a ``Geom_BSplineSurface``; otherwise the body's
non-B-spline faces are converted together by ``BRepBuilderAPI_NurbsConvert`` (surface and pcurves
converted as one, so that the loops stay in the converted surface's parameters; a full-turn cylinder
a hair over 2 pi converts like any other). A loop is the wire's pcurves in ``BRepTools_WireExplorer``
order (``BRep_Tool::CurveOnSurface``, trimmed to the edge's range, reversed for reversed edges,
``Geom2dConvert`` to clamped B-splines with poles (u, v, 0)); the outer loop is ``BRepTools::OuterWire``.

What OCCT's data needs before ``converters.core.model.Face`` accepts it, found on the real-world corpus:

- periodic surfaces (dm1's B-spline cylinders, NurbsConvert's of io1) become non-periodic over their
  first period with the same parameters (``_unperiodic``; loops in another period are shifted, loops
  across the seam get the segment over their range);
- pcurves computed by projection stop short of each other (917_fusee: up to 0.08 mm, within vertex
  tolerances of 0.1 mm): the ends meet at their midpoint when the 3-D gap is within the tolerances of
  the edges there, the change confined to the last 1e-3 of each curve (``_close_loop``, ``_with_ends``);
- pcurves run a little outside their surface's domain (OCCT extrapolates there): the surface is
  extended exactly, its end spans continued (``_fit_domain``, ``_blossom_end``);
- OCCT's own approximations leave knots 1e-12 apart: removed where OCCT can within 1e-9
  (``_spaced_knots``).

A face that still breaks a rule is reported in ``failed_faces`` (its body then reads as a ``shell``).
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepAdaptor import BRepAdaptor_Curve, BRepAdaptor_Surface
from OCP.BRepBuilderAPI import BRepBuilderAPI_NurbsConvert
from OCP.BRepTools import BRepTools, BRepTools_WireExplorer
from OCP.Geom import Geom_BSplineSurface
from OCP.Geom2d import Geom2d_BSplineCurve, Geom2d_Curve, Geom2d_TrimmedCurve
from OCP.Geom2dConvert import Geom2dConvert
from OCP.gp import gp_Pnt, gp_Vec
from OCP.IFSelect import IFSelect_RetDone
from OCP.IGESCAFControl import IGESCAFControl_Reader
from OCP.Quantity import Quantity_Color, Quantity_TypeOfColor
from OCP.STEPCAFControl import STEPCAFControl_Reader
from OCP.TCollection import TCollection_AsciiString
from OCP.TDF import TDF_Label, TDF_Tool
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED, TopAbs_SHELL, TopAbs_SOLID, TopAbs_VERTEX, TopAbs_WIRE
from OCP.TopExp import TopExp_Explorer
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Face, TopoDS_Shape
from OCP.XCAFDoc import XCAFDoc_ColorTool, XCAFDoc_ColorType, XCAFDoc_DocumentTool, XCAFDoc_ShapeTool

from ..core import limits
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput, SurfbridgeError
from ..core.model import LOOP_CLOSURE, Body, Face, Loop, Model, loop_polyline
from ..core.operations import _segment_1d
from . import _compat
from ._errors import code_for, occt_door
from .exchange import SYNTAX_ERROR, _check_iges_layout, _check_input, brep_shape
from .geom import from_geom
from .model_write import SEWING_TOLERANCE

__all__ = ["ImportedFaceInfo", "ImportedModel", "READ_FORMATS", "read_model"]

READ_FORMATS = ("step", "iges", "brep")
#: at most this many messages of OCCT's check list are kept in ``warnings`` (one more line counts the rest).
MAX_CHECK_MESSAGES = 50
#: assemblies nested deeper than this are refused (a cycle in a damaged file).
MAX_ASSEMBLY_DEPTH = 64
#: a gap or an excursion out of the domain is repaired when its 3-D size is within this x the tolerance
#: of the edges and vertices involved (two points each within the vertex's tolerance of it).
TOLERANCE_FACTOR = 2.0
#: the largest repair, relative to the face's parameter extent: beyond it the gap is not a tolerance artefact.
MAX_REPAIR = 1e-2
#: a knot closer to its neighbour than ``limits.MIN_KNOT_SPACING`` is removed when that moves the pcurve
#: (in (u, v)) or the surface by less than this (``_spaced_knots``).
KNOT_REMOVAL_TOLERANCE = 1e-9
#: interior points at which an edge's 3-D curve is compared with its pcurve on the face (``_edge_tolerance``).
DEVIATION_SAMPLES = 3
#: a moved loop end changes its curve over this fraction of the curve's domain only (``_with_ends``).
SNAP_SPAN = 1e-3
#: the snapping tried in turn: within ``SNAP_SPAN`` of the end, then over the curve's whole end span (a
#: pcurve that overshoots its neighbour's start crosses it near the junction unless its end span moves).
SNAP_SPANS: tuple[float | None, ...] = (SNAP_SPAN, None)

_S = _compat.static
_RGB = Quantity_TypeOfColor.Quantity_TOC_sRGB
_COLOR_TYPES = (XCAFDoc_ColorType.XCAFDoc_ColorSurf, XCAFDoc_ColorType.XCAFDoc_ColorGen)

Color = tuple[float, float, float]


@dataclass(frozen=True)
class ImportedFaceInfo:
    """Where a face of the model came from.

    Attributes:
        body, face: the face's place in the model (``model.bodies[body].faces[face]``).
        source_type: OCCT class of the surface in the file, e.g. ``"Geom_Plane"``, ``"Geom_BSplineSurface"``.
        converted: True when the file's surface was not a B-spline and ``BRepBuilderAPI_NurbsConvert``
            converted it (exactly, except for offset surfaces, which OCCT approximates).
        tolerance: the largest distance the file lets this face's boundary lie from its edges (edge and
            vertex tolerances, and the deviations measured between the edges and the face's pcurves).
        gap: the largest 3-D gap closed between consecutive pcurves of the face's loops (0.0 when they
            met within ``LOOP_CLOSURE``). OCCT integrates a face over its pcurves as they are: with a gap
            g its area is only defined to about g x the face's diameter.
    """

    body: int
    face: int
    source_type: str
    converted: bool
    tolerance: float = 0.0
    gap: float = 0.0


@dataclass(frozen=True)
class ImportedModel:
    """A model read from an exchange file, with what happened on the way.

    Attributes:
        model: the model.
        faces: one entry per face of the model, in ``model.faces()`` order.
        warnings: OCCT's load check messages (``entity N: ...``) and the repairs made to loops.
        failed_faces: ``{"index": k, "reason": str}`` for each face of the file that could not be
            represented; ``k`` counts every face met, in the order the model lists them.
        tolerance: the sewing tolerance that rebuilds the file's solids, model units (also
            ``model.tolerance``): twice the largest distance the file lets a face's boundary lie from its
            edge (the edges' and vertices' tolerances, and the deviations measured between edges and
            pcurves: how far apart two neighbouring faces' boundaries can be), at least
            ``SEWING_TOLERANCE`` x the model's size.
    """

    model: Model
    faces: list[ImportedFaceInfo]
    warnings: list[str]
    failed_faces: list[dict[str, Any]]
    tolerance: float = 0.0


# ----------------------------------------------------------------- what the file holds
@dataclass
class _Part:
    """A leaf shape of the file: its shape as stored, where it is placed, its metadata."""

    shape: TopoDS_Shape
    location: TopLoc_Location
    name: str | None = None
    color: Color | None = None
    #: sub-shape labels: shape_key -> [(shape, name, color)]
    subs: dict[int, list[tuple[TopoDS_Shape, str | None, Color | None]]] = field(default_factory=dict)

    def sub(self, shape: TopoDS_Shape) -> tuple[str | None, Color | None]:
        for other, name, color in self.subs.get(_compat.shape_key(shape), ()):
            if other.IsPartner(shape):
                return name, color
        return None, None


@dataclass
class _Source:
    """A body to be: its kind, its shape at the origin, its placement and metadata."""

    kind: str
    shape: TopoDS_Shape
    location: TopLoc_Location
    part: _Part
    name: str | None
    color: Color | None
    single: bool = False  # a part of one loose face (merged with its neighbours)


@dataclass
class _Repairs:
    """What reading changed, for the warnings."""

    gaps: int = 0
    largest_gap: float = 0.0
    extended: int = 0
    largest_extension: float = 0.0
    periodic: int = 0

    def add(self, other: _Repairs) -> None:
        self.gaps += other.gaps
        self.largest_gap = max(self.largest_gap, other.largest_gap)
        self.extended += other.extended
        self.largest_extension = max(self.largest_extension, other.largest_extension)
        self.periodic += other.periodic


_SYNTAX_ERROR = SYNTAX_ERROR  # the one refusing load message (exchange.SYNTAX_ERROR); the others become warnings


class _FaceFailure(Exception):
    """A face that cannot be represented (the reason is the message)."""


# ----------------------------------------------------------------- loading
def _check_messages(reader: Any) -> list[str]:
    """The Fail and Warning messages of the reader's load check list."""
    out: list[str] = []
    more = 0
    checks = reader.WS().ModelCheckList()
    if checks.IsEmpty(False):
        return out
    checks.Start()
    while checks.More():
        check = checks.Value()
        for kind, count, text in (
            ("fail", check.NbFails(), check.CFail),
            ("warning", check.NbWarnings(), check.CWarning),
        ):
            for i in range(1, count + 1):
                if len(out) < MAX_CHECK_MESSAGES:
                    out.append(f"OCCT load {kind}, entity {checks.Number()}: {str(text(i)).strip()}")
                else:
                    more += 1
        checks.Next()
    if more:
        out.append(f"... and {more} more OCCT load messages")
    return out


def _load_xcaf(reader: Any, data: bytes, name: str, what: str, stream: bool) -> tuple[Any, list[str]]:
    doc = _compat.new_xcaf_document()
    reader.SetNameMode(True)
    reader.SetColorMode(True)
    with _compat.quiet():
        status = _compat.read_with(reader, data, name, stream)
        if status != IFSelect_RetDone:
            raise InvalidInput(f"OCCT could not read the {what} file ({status})", code="bad_file")
        inner = reader.Reader() if hasattr(reader, "Reader") else reader
        messages = _check_messages(inner)
        syntax = next((m for m in messages if _SYNTAX_ERROR in m), None)
        if syntax is not None:  # a record OCCT could not parse is read as garbage (uninitialised values)
            raise InvalidInput(f"the {what} file is damaged: {syntax}", code="bad_file")
        if inner.NbRootsForTransfer() == 0:
            raise InvalidInput(f"the {what} file holds no shape to transfer", code="bad_file")
        if not reader.Transfer(doc):
            raise InvalidInput(f"the {what} file's shapes could not be transferred", code="bad_file")
    return doc, messages


def _label_name(label: TDF_Label) -> str | None:
    text = _compat.label_name(label)
    return text.strip() or None if text is not None else None


def _label_color(label: TDF_Label) -> Color | None:
    col = Quantity_Color()
    for kind in _COLOR_TYPES:
        if _S(XCAFDoc_ColorTool, "GetColor")(label, kind, col):
            r, g, b = col.Values(_RGB)
            return (min(max(float(r), 0.0), 1.0), min(max(float(g), 0.0), 1.0), min(max(float(b), 0.0), 1.0))
    return None


def _xcaf_parts(doc: Any) -> tuple[str | None, list[_Part]]:
    """The model's name and its leaf parts, each instance of a part once with its placement."""
    tool = _S(XCAFDoc_DocumentTool, "ShapeTool")(doc.Main())
    free = _compat.label_sequence()
    tool.GetFreeShapes(free)
    roots = [free.Value(i) for i in range(1, free.Length() + 1)]
    parts: list[_Part] = []
    subs_cache: dict[str, dict[int, list[tuple[TopoDS_Shape, str | None, Color | None]]]] = {}

    def subs_of(label: TDF_Label) -> dict[int, list[tuple[TopoDS_Shape, str | None, Color | None]]]:
        entry = _entry(label)
        if entry not in subs_cache:
            seq = _compat.label_sequence()
            _S(XCAFDoc_ShapeTool, "GetSubShapes")(label, seq)
            table: dict[int, list[tuple[TopoDS_Shape, str | None, Color | None]]] = {}
            for i in range(1, seq.Length() + 1):
                sub = seq.Value(i)
                shape = _S(XCAFDoc_ShapeTool, "GetShape")(sub)
                if shape.IsNull():
                    continue
                table.setdefault(_compat.shape_key(shape), []).append((shape, _label_name(sub), _label_color(sub)))
            subs_cache[entry] = table
        return subs_cache[entry]

    def visit(label: TDF_Label, loc: TopLoc_Location, color: Color | None, depth: int) -> None:
        if depth > MAX_ASSEMBLY_DEPTH:
            raise InvalidInput(
                f"the assembly is nested deeper than {MAX_ASSEMBLY_DEPTH} levels (a cycle?)", code="bad_file"
            )
        if _S(XCAFDoc_ShapeTool, "IsReference")(label):
            ref = TDF_Label()
            _S(XCAFDoc_ShapeTool, "GetReferredShape")(label, ref)
            here = loc.Multiplied(_S(XCAFDoc_ShapeTool, "GetLocation")(label))
            visit(ref, here, _label_color(label) or color, depth + 1)
            return
        if _S(XCAFDoc_ShapeTool, "IsAssembly")(label):
            comps = _compat.label_sequence()
            _S(XCAFDoc_ShapeTool, "GetComponents")(label, comps, False)
            own = color or _label_color(label)
            for i in range(1, comps.Length() + 1):
                visit(comps.Value(i), loc, own, depth + 1)
            return
        shape = _S(XCAFDoc_ShapeTool, "GetShape")(label)
        if shape.IsNull():
            return
        parts.append(_Part(shape, loc, _label_name(label), color or _label_color(label), subs_of(label)))

    for root in roots:
        visit(root, TopLoc_Location(), None, 0)
    name = None
    if len(roots) == 1:
        root = roots[0]
        name = _label_name(root)
        if _S(XCAFDoc_ShapeTool, "IsReference")(root):
            ref = TDF_Label()
            _S(XCAFDoc_ShapeTool, "GetReferredShape")(root, ref)
            name = _label_name(ref) or name
    return name, parts


def _entry(label: TDF_Label) -> str:
    """The label's entry (``0:1:1:3``): a key for its sub-shape table."""
    out = TCollection_AsciiString()
    _S(TDF_Tool, "Entry")(label, out)
    return str(out.ToCString())


def _read_step(raw: bytes) -> tuple[str | None, list[_Part], list[str]]:
    reader = STEPCAFControl_Reader()  # initialises the STEP parameters set next
    _compat.set_static_int("read.stepcaf.subshapes.name", 1)
    doc, messages = _load_xcaf(reader, raw, "input.step", "STEP", stream=True)
    name, parts = _xcaf_parts(doc)
    return name, parts, messages


def _read_iges(raw: bytes) -> tuple[str | None, list[_Part], list[str]]:
    _check_iges_layout(raw)
    reader = IGESCAFControl_Reader()
    # OCCT's default (1) splits or reapproximates C0 B-splines on reading: keep them as written.
    _compat.set_static_int("read.iges.bspline.continuity", 0)
    doc, messages = _load_xcaf(reader, raw, "input.igs", "IGES", stream=False)
    name, parts = _xcaf_parts(doc)
    return name, parts, messages


def _read_brep(raw: bytes) -> tuple[str | None, list[_Part], list[str]]:
    return None, [_Part(brep_shape(raw), TopLoc_Location())], []


_READERS = {"step": _read_step, "iges": _read_iges, "brep": _read_brep}


# ----------------------------------------------------------------- parts to bodies
def _explore(shape: TopoDS_Shape, what: Any, avoid: Any = None) -> Iterator[TopoDS_Shape]:
    exp = TopExp_Explorer(shape, what) if avoid is None else TopExp_Explorer(shape, what, avoid)
    while exp.More():
        yield exp.Current()
        exp.Next()


def _count_faces(shape: TopoDS_Shape) -> int:
    return sum(1 for _ in _explore(shape, TopAbs_FACE))


def _sources(part: _Part) -> list[_Source]:
    """The bodies of a part: its solids, its free shells of two or more faces, its loose faces."""
    base_loc = part.location.Multiplied(part.shape.Location())
    shape = part.shape.Located(TopLoc_Location())
    out: list[_Source] = []
    loose: list[TopoDS_Shape] = []
    for kind, sub in [("solid", s) for s in _explore(shape, TopAbs_SOLID)] + [
        ("shell", s) for s in _explore(shape, TopAbs_SHELL, TopAbs_SOLID)
    ]:
        if kind == "shell" and _count_faces(sub) < 2:
            loose.extend(_explore(sub, TopAbs_FACE))
            continue
        name, color = part.sub(sub)
        out.append(
            _Source(
                kind,
                sub.Located(TopLoc_Location()),
                base_loc.Multiplied(sub.Location()),
                part,
                name or part.name,
                color or part.color,
            )
        )
    loose.extend(_explore(shape, TopAbs_FACE, TopAbs_SHELL))
    if loose:
        comp = TopoDS_Compound()
        builder = BRep_Builder()
        builder.MakeCompound(comp)
        for f in loose:
            builder.Add(comp, f)
        single = len(loose) == 1 and not out
        out.append(_Source("faces", comp, base_loc, part, part.name, part.color, single))
    return out


def _placement(loc: TopLoc_Location) -> np.ndarray | None:
    if loc.IsIdentity():
        return None
    trsf = loc.Transformation()
    m = np.eye(4)
    for r in range(3):
        for c in range(4):
            m[r, c] = trsf.Value(r + 1, c + 1)
    if np.array_equal(m, np.eye(4)):
        return None
    return m


# ----------------------------------------------------------------- faces
def _curve2d(g: Geom2d_Curve, first: float, last: float, reverse: bool) -> BSplineCurve:
    """An edge's pcurve over [first, last] (reversed for a reversed edge) as a numpy curve (u, v, 0)."""
    bs = g if isinstance(g, Geom2d_BSplineCurve) else None
    if bs is None or bs.IsPeriodic() or first != bs.FirstParameter() or last != bs.LastParameter():
        bs = _S(Geom2dConvert, "CurveToBSplineCurve")(Geom2d_TrimmedCurve(g, first, last))
    periodic = bool(bs.IsPeriodic())
    if periodic:
        bs = bs.Copy()
        bs.SetNotPeriodic()
    bs = _spaced_knots(bs, bs.NbKnots, bs.Knot, bs.RemoveKnot, KNOT_REMOVAL_TOLERANCE)
    n = bs.NbPoles()
    poles = np.zeros((n, 3))
    for i in range(n):
        p = bs.Pole(i + 1)
        poles[i, 0], poles[i, 1] = p.X(), p.Y()
    nk = bs.NbKnots()
    knots = np.array([bs.Knot(i) for i in range(1, nk + 1)], dtype=np.float64)
    mults = np.array([bs.Multiplicity(i) for i in range(1, nk + 1)], dtype=np.int64)
    weights = np.array([bs.Weight(i) for i in range(1, n + 1)], dtype=np.float64) if bs.IsRational() else None
    degree = int(bs.Degree())
    if periodic or mults[0] <= degree or mults[-1] <= degree:  # clamped: the end poles are the ends
        c = BSplineCurve(degree, knots, mults, poles, weights)
        c = c.reparametrized(*c.domain())
        if not reverse:
            return c
        knots, mults, poles, weights = c.knots, c.mults, c.poles, c.weights
    if reverse:
        a, b = float(knots[0]), float(knots[-1])
        knots, mults, poles = (a + b) - knots[::-1], mults[::-1], poles[::-1]
        weights = None if weights is None else weights[::-1]
    return BSplineCurve(degree, knots, mults, poles, weights)


def _spaced_knots(g: Any, count: Any, knot: Any, remove: Any, tol: float) -> Any:
    """``g`` (or a copy) without knots closer than ``limits.MIN_KNOT_SPACING`` x the knot range to a
    neighbour, removed by OCCT (``RemoveKnot``) where that moves the curve or surface by less than
    ``tol`` (OCCT's approximations, e.g. sewing's pcurves, leave knots 1e-12 apart); the rest are left
    to the rules of ``converters.core``. ``count``, ``knot`` and ``remove`` are ``g``'s methods for one
    direction."""

    def close() -> int | None:
        n = count()
        k = [knot(i) for i in range(1, n + 1)]
        span = k[-1] - k[0]
        for i in range(1, n):  # the pair k[i - 1], k[i]: 1-based indices i and i + 1
            if k[i] - k[i - 1] < limits.MIN_KNOT_SPACING * span:
                for j in (i + 1, i):  # an interior knot of the pair
                    if 2 <= j <= n - 1:
                        return j
        return None

    i = close()
    if i is None:
        return g
    g = g.Copy()
    count, knot, remove = (getattr(g, f.__name__) for f in (count, knot, remove))
    while i is not None:
        if not remove(i, 0, tol):
            return g
        i = close()
    return g


def _edge_tolerance(edge: Any, surface: BRepAdaptor_Surface, pcurve: Geom2d_Curve, first: float, last: float) -> float:
    """How far the edge's pcurve on the face may lie from the edge: its tolerance, its vertices', and the
    deviation measured between the 3-D curve and the surface along the pcurve (``DEVIATION_SAMPLES``
    points). OCCT can record 1e-7 for a pcurve 7e-3 away (dm1-id-214.stp's hole edges, SameParameter
    set): what the faces really do counts."""
    tol = float(_S(BRep_Tool, "Tolerance")(edge))
    for v in _explore(edge, TopAbs_VERTEX):
        tol = max(tol, float(_S(BRep_Tool, "Tolerance")(_S(TopoDS, "Vertex")(v))))
    if _S(BRep_Tool, "Degenerated")(edge):
        return tol
    curve = BRepAdaptor_Curve(edge)
    for t in np.linspace(first, last, DEVIATION_SAMPLES + 2)[1:-1].tolist():
        uv = pcurve.Value(t)
        tol = max(tol, float(curve.Value(t).Distance(surface.Value(uv.X(), uv.Y()))))
    return tol


def _wire_curves(wire: Any, face: TopoDS_Face, surface: BRepAdaptor_Surface) -> list[tuple[BSplineCurve, float]]:
    out: list[tuple[BSplineCurve, float]] = []
    we = BRepTools_WireExplorer(wire, face)
    while we.More():
        edge = we.Current()
        pcurve, first, last = _compat.curve_on_face(edge, face)
        if pcurve is None:
            raise _FaceFailure("an edge has no pcurve on the face")
        if not (np.isfinite(first) and np.isfinite(last)) or first == last:
            raise _FaceFailure(f"an edge has an empty or infinite range [{first:g}, {last:g}]")
        try:
            c = _curve2d(pcurve, first, last, edge.Orientation() == TopAbs_REVERSED)
        except InvalidInput as exc:
            raise _FaceFailure(f"an edge's pcurve breaks a curve rule ({exc.code}: {exc})") from exc
        out.append((c, _edge_tolerance(edge, surface, pcurve, first, last)))
        we.Next()
    if not out:
        raise _FaceFailure("a wire has no edge")
    return out


def _with_ends(
    c: BSplineCurve, start: np.ndarray | None, end: np.ndarray | None, span: float | None = SNAP_SPAN
) -> BSplineCurve:
    """The curve with its start and / or end moved, the rest kept: a knot inserted ``span`` x the domain
    from a moved end (unless one is that close) confines the change to that last span (a clamped curve's
    end pole acts on its end span only); moving the end pole of a straight pcurve would turn the whole
    line and change the face's area by the gap x the line's length. ``span=None``: the end pole alone."""
    a, b = c.domain()
    inner = c.knots[1:-1]
    new = []
    # a knot within twice the span already confines the change (and a second one next to it would be too close)
    if span is not None and start is not None and not np.any(inner <= a + 2 * span * (b - a)):
        new.append(a + span * (b - a))
    if span is not None and end is not None and not np.any(inner >= b - 2 * span * (b - a)):
        new.append(b - span * (b - a))
    if new:
        flat = np.sort(np.concatenate([c.flat, new]))
        c = c.refined(flat)
    poles = np.array(c.poles)
    if start is not None:
        poles[0, :2] = start
    if end is not None:
        poles[-1, :2] = end
    return BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights)


def _samples(c: BSplineCurve) -> np.ndarray:
    """(k, 2) points of the curve where ``core.model.Face`` checks a loop (``loop_polyline``: every knot
    and ``LOOP_SAMPLES`` x degree points a span): what the domain test sees."""
    return loop_polyline(Loop((c,)))


def _point3(g: Geom_BSplineSurface, uv: np.ndarray) -> np.ndarray:
    p = g.Value(float(uv[0]), float(uv[1]))
    return np.array([p.X(), p.Y(), p.Z()])


def _speed(g: Geom_BSplineSurface, uv: np.ndarray) -> tuple[float, float]:
    p, du, dv = gp_Pnt(), gp_Vec(), gp_Vec()
    g.D1(float(uv[0]), float(uv[1]), p, du, dv)
    return du.Magnitude(), dv.Magnitude()


def _close_loop(
    curves: list[tuple[BSplineCurve, float]],
    g: Geom_BSplineSurface,
    extent: float,
    repairs: _Repairs,
    span: float | None = SNAP_SPAN,
) -> Loop:
    """The loop with its gaps closed: both ends moved to their midpoint when the 3-D gap is within the
    tolerances of the edges (and their vertices) that meet there. A gap under ``LOOP_CLOSURE`` x the
    extent moves the end poles alone (under 1 % of it, nothing moves: the writer's vertices take it); a
    larger one is confined to ``span`` (``_with_ends``)."""
    cs = [c for c, _ in curves]
    tols = [t for _, t in curves]
    n = len(cs)
    starts: list[np.ndarray | None] = [None] * n
    ends: list[np.ndarray | None] = [None] * n
    wide = [False] * n  # a curve with an end moved by more than a rounding error
    for k in range(n):
        nxt = (k + 1) % n
        end = cs[k].poles[-1, :2]  # the curves are clamped (``_curve2d``): the end poles are the ends
        start = cs[nxt].poles[0, :2]
        gap_uv = float(np.hypot(*(end - start)))
        if gap_uv <= 0.01 * LOOP_CLOSURE * extent:  # closed as far as the model's rule can tell
            continue
        if gap_uv > LOOP_CLOSURE * extent:
            gap = float(np.linalg.norm(_point3(g, end) - _point3(g, start)))
            tol = max(tols[k], tols[nxt])
            if gap > TOLERANCE_FACTOR * tol or gap_uv > MAX_REPAIR * extent:
                raise _FaceFailure(
                    f"the loop does not close: curves {k} and {nxt} are {gap:.3g} apart in 3-D ({gap_uv:.3g} in "
                    f"(u, v)), more than the edges' tolerance {tol:.3g} allows"
                )
            wide[k] = wide[nxt] = True
            repairs.gaps += 1
            repairs.largest_gap = max(repairs.largest_gap, gap)
        mid = 0.5 * (end + start)
        ends[k], starts[nxt] = mid, mid
    for k in range(n):
        if starts[k] is not None or ends[k] is not None:
            cs[k] = _with_ends(cs[k], starts[k], ends[k], span if wide[k] else None)
    return Loop(tuple(cs))


def _shifted(c: BSplineCurve, du: float, dv: float) -> BSplineCurve:
    poles = np.array(c.poles)
    poles[:, 0] += du
    poles[:, 1] += dv
    return BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights)


def _unperiodic(
    g: Geom_BSplineSurface, wires: list[list[tuple[BSplineCurve, float]]], repairs: _Repairs
) -> tuple[Geom_BSplineSurface, list[list[tuple[BSplineCurve, float]]]]:
    """A periodic surface as a non-periodic one with the same parameters over the loops' period.

    ``SetUNotPeriodic`` / ``SetVNotPeriodic`` keep the domain [u0, u1] (one period from the first knot).
    Loops lying in another period are shifted by whole periods; loops that cross the seam get the
    surface's segment over their range (``Segment`` on a periodic surface crosses the seam and keeps the
    parameters).
    """
    g = g.Copy()
    u0, u1, v0, v1 = g.Bounds()
    samples = np.concatenate([_samples(c) for w in wires for c, _ in w])
    lo, hi = samples.min(axis=0), samples.max(axis=0)
    shift = [0.0, 0.0]
    seg: list[tuple[float, float] | None] = [None, None]
    for axis, periodic, a, b, period in ((0, g.IsUPeriodic(), u0, u1, u1 - u0), (1, g.IsVPeriodic(), v0, v1, v1 - v0)):
        if not periodic:
            continue
        slack = 1e-9 * period
        k = np.floor((lo[axis] - a + slack) / period)
        if hi[axis] - k * period <= b + slack:
            shift[axis] = -float(k) * period
        elif hi[axis] - lo[axis] < period - slack:
            seg[axis] = (float(lo[axis]), float(hi[axis]))
        else:
            raise _FaceFailure(
                f"the loops run round the periodic {'uv'[axis]} direction across its seam ({lo[axis]:.6g} .. "
                f"{hi[axis]:.6g}, period {period:.6g}): no single period of the surface holds them"
            )
    if seg[0] is not None or seg[1] is not None:
        su = seg[0] or (u0, u1)
        sv = seg[1] or (v0, v1)
        g.Segment(su[0], su[1], sv[0], sv[1])
        repairs.periodic += 1
    if g.IsUPeriodic():
        g.SetUNotPeriodic()
    if g.IsVPeriodic():
        g.SetVNotPeriodic()
    if shift != [0.0, 0.0]:
        wires = [[(_shifted(c, shift[0], shift[1]), t) for c, t in w] for w in wires]
        repairs.periodic += 1
    return g, wires


def _blossom_end(flat: np.ndarray, p: int, h: np.ndarray, new_end: float) -> tuple[np.ndarray, np.ndarray]:
    """A clamped direction (axis 0 of ``h``) extended exactly to ``new_end`` > its end.

    The last span's polynomial continues: the end knots move to ``new_end`` and the last p poles become the
    polynomial's blossoms at the new knots (de Boor's recurrence with the blossom's arguments; Ramshaw).
    """
    n = h.shape[0]
    k = n - 1  # the last span [flat[k], flat[k+1]]
    new = flat.copy()
    new[n:] = new_end
    out = h.copy()
    for j in range(n - p, n):
        args = new[j + 1 : j + p + 1]
        d = [h[i] for i in range(k - p, k + 1)]
        for r in range(1, p + 1):
            x = args[r - 1]
            for idx in range(p, r - 1, -1):
                i = k - p + idx
                alpha = (x - flat[i]) / (flat[i + p + 1 - r] - flat[i])
                d[idx] = (1.0 - alpha) * d[idx - 1] + alpha * d[idx]
        out[j] = d[p]
    return new, out


def _extend_direction(flat: np.ndarray, p: int, h: np.ndarray, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    n = h.shape[0]
    if (hi > flat[n] or lo < flat[p]) and (flat[0] != flat[p] or flat[n] != flat[-1]):
        flat, h = _segment_1d(flat, p, h, float(flat[p]), float(flat[n]))  # clamp first (exact)
    if hi > flat[-1]:
        flat, h = _blossom_end(flat, p, h, hi)
    if lo < flat[0]:  # the start: the same on the reversed direction
        rf, rh = _blossom_end(-flat[::-1], p, h[::-1], -lo)
        flat, h = -rf[::-1], rh[::-1]
    return flat, h


def _extended(s: BSplineSurface, lo: np.ndarray, hi: np.ndarray) -> BSplineSurface:
    """The surface over the larger domain [lo, hi] (each side at least the old one), exactly the same on the old."""
    fu, fv = s.flat_knots()
    h = s.homogeneous()
    fu, h = _extend_direction(fu, s.u_degree, h, float(lo[0]), float(hi[0]))
    fv, ht = _extend_direction(fv, s.v_degree, np.swapaxes(h, 0, 1), float(lo[1]), float(hi[1]))
    return BSplineSurface.from_homogeneous(s.u_degree, s.v_degree, fu, fv, np.swapaxes(ht, 0, 1), s.rational)


def _fit_domain(s: BSplineSurface, loops: list[Loop], repairs: _Repairs) -> BSplineSurface:
    """The surface extended (exactly) to hold loops that leave its domain by more than a rounding error.

    OCCT computes pcurves by projecting the edges onto the surface and lets them run a little outside
    its domain (it evaluates the surface there by extrapolation, as this extension does).
    """
    (u0, u1), (v0, v1) = s.domain()
    extent = float(np.hypot(u1 - u0, v1 - v0))
    slack = 0.5 * LOOP_CLOSURE * extent
    lo0, hi0 = np.array([u0, v0]), np.array([u1, v1])
    poles = np.concatenate([c.poles[:, :2] for lp in loops for c in lp.curves])
    if np.all((poles >= lo0 - slack) & (poles <= hi0 + slack)):
        return s
    samples = np.concatenate([_samples(c) for lp in loops for c in lp.curves])
    lo, hi = samples.min(axis=0), samples.max(axis=0)
    out_by = float(np.max(np.concatenate([lo0 - lo, hi - hi0])))
    if out_by <= slack:
        return s
    if out_by > MAX_REPAIR * extent:
        raise _FaceFailure(
            f"a loop leaves the surface's domain [{u0:g}, {u1:g}] x [{v0:g}, {v1:g}] by {out_by:.3g} in (u, v), "
            f"more than {MAX_REPAIR:g} x its extent"
        )
    margin = 4.0 * slack
    new_lo = np.where(lo < lo0 - slack, lo - margin, lo0)
    new_hi = np.where(hi > hi0 + slack, hi + margin, hi0)
    try:
        out = _extended(s, new_lo, new_hi)
    except InvalidInput as exc:  # a rational surface whose weights do not stay positive out there
        raise _FaceFailure(
            f"a loop leaves the surface's domain by {out_by:.3g} and the surface cannot be extended "
            f"to it ({exc.code}: {exc})"
        ) from exc
    repairs.extended += 1
    repairs.largest_extension = max(repairs.largest_extension, out_by / extent)
    return out


def _read_face(
    face: TopoDS_Face, repairs: _Repairs, span: float | None = SNAP_SPAN
) -> tuple[BSplineSurface, Loop | None, list[Loop], float]:
    """The face's surface and loops (outer, holes) and its largest tolerance; _FaceFailure when impossible."""
    g = _compat.face_surface(face)
    if not isinstance(g, Geom_BSplineSurface):
        raise _FaceFailure(f"the face's surface is a {g.DynamicType().Name()}, not a B-spline after conversion")
    outer_wire = _S(BRepTools, "OuterWire")(face)
    wires: list[list[tuple[BSplineCurve, float]]] = []
    is_outer: list[bool] = []
    adaptor = BRepAdaptor_Surface(face, False)
    for w in _explore(face, TopAbs_WIRE):
        wire = _S(TopoDS, "Wire")(w)
        wires.append(_wire_curves(wire, face, adaptor))
        is_outer.append(not outer_wire.IsNull() and wire.IsSame(outer_wire))
    if wires and not any(is_outer):
        is_outer[0] = True
    if wires and (g.IsUPeriodic() or g.IsVPeriodic()):
        g, wires = _unperiodic(g, wires, repairs)
    g = _spaced_knots(g, g.NbUKnots, g.UKnot, g.RemoveUKnot, KNOT_REMOVAL_TOLERANCE)
    g = _spaced_knots(g, g.NbVKnots, g.VKnot, g.RemoveVKnot, KNOT_REMOVAL_TOLERANCE)
    try:
        surface = from_geom(g)
    except InvalidInput as exc:
        raise _FaceFailure(f"the face's surface breaks a B-spline rule ({exc.code}: {exc})") from exc
    (u0, u1), (v0, v1) = surface.domain()
    extent = float(np.hypot(u1 - u0, v1 - v0))
    loops = [_close_loop(w, g, extent, repairs, span) for w in wires]
    if loops:
        surface = _fit_domain(surface, loops, repairs)
    outer = next((lp for lp, o in zip(loops, is_outer, strict=True) if o), None)
    holes = [lp for lp, o in zip(loops, is_outer, strict=True) if not o]
    tol = max([t for w in wires for _, t in w], default=0.0)
    return surface, outer, holes, tol


def _face(
    f: TopoDS_Face, reversed_: bool, name: str | None, color: Color | None, repairs: _Repairs
) -> tuple[Face, float, float]:
    """The model face of an OCCT face (``SNAP_SPANS`` tried in turn when the loops cross), its tolerance
    and the largest 3-D gap closed in its loops."""
    for span in SNAP_SPANS:
        trial = _Repairs()
        surface, outer, holes, tol = _read_face(f, trial, span)
        try:
            face = Face(surface, outer, tuple(holes), reversed_, name, color)
        except InvalidInput as exc:
            if exc.code == "loops_cross" and span is not SNAP_SPANS[-1]:
                continue
            raise
        repairs.add(trial)
        return face, tol, trial.largest_gap
    raise AssertionError("unreachable")  # pragma: no cover


@dataclass
class _Converted:
    """A body's faces, converted once per shape (instances share them)."""

    faces: list[Face | None]
    source_types: list[str]
    converted: list[bool]
    reasons: list[str]
    tolerances: list[float]
    gaps: list[float]
    tolerance: float


def _convert(src: _Source, repairs: _Repairs) -> _Converted:
    faces = [_compat.as_face(f) for f in _explore(src.shape, TopAbs_FACE)]
    surfaces = [_compat.face_surface(f) for f in faces]
    types = [str(s.DynamicType().Name()) for s in surfaces]
    need = [i for i, s in enumerate(surfaces) if not isinstance(s, Geom_BSplineSurface)]
    work = list(faces)
    if need:
        comp = TopoDS_Compound()
        builder = BRep_Builder()
        builder.MakeCompound(comp)
        for i in need:
            builder.Add(comp, faces[i])
        conv = BRepBuilderAPI_NurbsConvert(comp, True)
        for i in need:
            work[i] = _compat.as_face(conv.ModifiedShape(faces[i]))
    out = _Converted([], types, [i in need for i in range(len(faces))], [], [], [], 0.0)
    for i, (orig, f) in enumerate(zip(faces, work, strict=True)):
        out.tolerances.append(0.0)
        out.gaps.append(0.0)
        name, color = src.part.sub(orig)
        try:
            face, tol, gap = _face(f, orig.Orientation() == TopAbs_REVERSED, name, color, repairs)
        except _FaceFailure as exc:
            out.faces.append(None)
            out.reasons.append(f"{types[i]} face: {exc}")
            continue
        except SurfbridgeError as exc:
            out.faces.append(None)
            where = ".".join(str(p) for p in exc.field)
            out.reasons.append(f"{types[i]} face: {exc.code}" + (f" at {where}" if where else "") + f": {exc.message}")
            continue
        except Exception as exc:
            if code_for(type(exc)) is None:
                raise
            out.faces.append(None)
            out.reasons.append(f"{types[i]} face: OCCT {type(exc).__name__}: {str(exc).strip() or '(no message)'}")
            continue
        out.faces.append(face)
        out.reasons.append("")
        out.tolerances[-1] = tol
        out.gaps[-1] = gap
        out.tolerance = max(out.tolerance, tol)
    return out


# ----------------------------------------------------------------- the model
def _fmt(fmt: Any) -> str:
    key = str(fmt).lower().lstrip(".") if isinstance(fmt, str) else ""
    key = {"stp": "step", "igs": "iges", "brp": "brep"}.get(key, key)
    if key not in READ_FORMATS:
        raise InvalidInput(
            f"format must be one of {', '.join(READ_FORMATS)}, got {fmt!r}", code="bad_format", field=("fmt",)
        )
    return key


@occt_door
def read_model(data: bytes, fmt: str) -> ImportedModel:
    """The faces, bodies and assembly of a STEP, IGES or BREP file as a ``Model``.

    Args:
        data: the file's bytes.
        fmt: ``"step"``, ``"iges"`` or ``"brep"`` (``stp``, ``igs`` accepted).

    Returns:
        The model, where each face came from, OCCT's load messages and the repairs made, the faces that
        could not be represented, and the file's largest tolerance (see ``ImportedModel``).

    Raises:
        InvalidInput: ``bad_format``; ``bad_type`` (not bytes); ``bad_file`` when OCCT cannot read the
            bytes, finds nothing to transfer, transfers nothing, or no face can be represented.
        KernelError: OCCT raised outside a face's conversion (a face's own failure is reported in
            ``failed_faces`` instead).
    """
    key = _fmt(fmt)
    what = key.upper()
    raw = _check_input(data, what)
    name, parts, warnings = _READERS[key](raw)
    sources = [s for p in parts for s in _sources(p)]
    if not sources:
        raise InvalidInput(f"the {what} file holds no face", code="bad_file")
    repairs = _Repairs()
    cache: dict[tuple[int, int], list[tuple[TopoDS_Shape, _Converted]]] = {}
    bodies: list[Body] = []
    infos: list[ImportedFaceInfo] = []
    failed: list[dict[str, Any]] = []
    tolerance = 0.0
    index = 0
    Kept = tuple[Face, str, bool, float, float]
    pending: list[tuple[_Source, Kept]] = []  # single-face parts in a row, at one placement

    def emit(src: _Source, kind: str, kept: list[Kept]) -> None:
        faces = [f for f, *_ in kept]
        color = src.color
        if kind == "faces" and color is None:
            faces, color = _hoist_color(faces)
        try:
            body = Body(kind, tuple(faces), src.name, color, _placement(src.location))
        except InvalidInput as exc:
            if exc.code != "placement_not_rigid":
                raise
            raise InvalidInput(
                f"a placement of the file is not a rigid motion: {exc.message}", code="bad_file"
            ) from exc
        b = len(bodies)
        bodies.append(body)
        infos.extend(ImportedFaceInfo(b, i, t, c, tol, gap) for i, (_, t, c, tol, gap) in enumerate(kept))

    def flush() -> None:
        """One body for a lone single-face part; one ``faces`` body for a row of them (IGES free
        surfaces), each part's name and color going to its face."""
        nonlocal pending
        if len(pending) == 1:
            emit(pending[0][0], "faces", [pending[0][1]])
        elif pending:
            merged: list[Kept] = []
            for src, (face, t, c, tol, gap) in pending:
                if src.name is not None or src.color is not None:
                    face = Face(
                        face.surface,
                        face.outer,
                        face.holes,
                        face.reversed,
                        face.name or src.name,
                        face.color or src.color,
                    )
                merged.append((face, t, c, tol, gap))
            b = len(bodies)
            bodies.append(Body("faces", tuple(f for f, *_ in merged), placement=_placement(pending[0][0].location)))
            infos.extend(ImportedFaceInfo(b, i, t, c, tol, gap) for i, (_, t, c, tol, gap) in enumerate(merged))
        pending = []

    for src in sources:
        key2 = (_compat.shape_key(src.shape), int(src.shape.Orientation()))
        conv = next((c for s, c in cache.get(key2, ()) if s.IsPartner(src.shape) and s.IsSame(src.shape)), None)
        if conv is None:
            conv = _convert(src, repairs)
            cache.setdefault(key2, []).append((src.shape, conv))
        tolerance = max(tolerance, conv.tolerance)
        for reason in conv.reasons:
            if reason:
                failed.append({"index": index, "reason": reason})
            index += 1
        kept = [
            (f, t, c, tol, gap)
            for f, t, c, tol, gap in zip(
                conv.faces, conv.source_types, conv.converted, conv.tolerances, conv.gaps, strict=True
            )
            if f is not None
        ]
        if not kept:
            warnings.append(f"a {src.kind} body ({src.name or 'unnamed'}) lost every face and was left out")
            continue
        kind = src.kind
        if kind == "solid" and len(kept) < len(conv.faces):
            kind = "shell"
            warnings.append(
                f"a solid ({src.name or 'unnamed'}) lost {len(conv.faces) - len(kept)} face(s): read as a shell"
            )
        if src.single:
            if pending and not pending[0][0].location.IsEqual(src.location):
                flush()
            pending.append((src, kept[0]))
            continue
        flush()
        emit(src, kind, kept)
    flush()
    if not bodies:
        first = failed[0]["reason"] if failed else "no face"
        raise InvalidInput(f"no face of the {what} file could be represented ({first})", code="bad_file")
    if repairs.gaps:
        warnings.append(
            f"closed {repairs.gaps} gap(s) between the pcurves of loops (largest {repairs.largest_gap:.3g} in 3-D, "
            "within the edges' and vertices' tolerances)"
        )
    if repairs.extended:
        warnings.append(
            f"extended {repairs.extended} surface(s) exactly to hold pcurves that OCCT let run outside their domain "
            f"(by up to {repairs.largest_extension:.3g} x the parameter extent)"
        )
    if repairs.periodic:
        warnings.append(
            f"{repairs.periodic} periodic surface(s) read over another period than their first (loops shifted by "
            "whole periods, or the surface's segment across the seam)"
        )
    model = Model(tuple(bodies), name)
    sewing = max(TOLERANCE_FACTOR * tolerance, SEWING_TOLERANCE * model.size())
    return ImportedModel(Model(model.bodies, name, sewing), infos, warnings, failed, sewing)


def _hoist_color(faces: list[Face]) -> tuple[list[Face], Color | None]:
    """Two or more loose faces that all carry one color: the color moves to the body (STEP keeps no color
    on a compound of faces, so ``write_model`` writes a ``faces`` body's color on each face; a body of
    one face reads its color back on the face)."""
    colors = {f.color for f in faces}
    if len(faces) < 2 or len(colors) != 1 or None in colors:  # one face's color stays the face's
        return faces, None
    color = faces[0].color
    return [Face(f.surface, f.outer, f.holes, f.reversed, f.name, None) for f in faces], color
