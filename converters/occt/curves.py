"""OCCT-side curve work: OCCT's own iso-curves of a B-spline patch, curve evaluation, and curves in STEP / IGES.

``iso_curve`` is ``Geom_BSplineSurface::UIso`` / ``VIso`` read back into the numpy value type
``converters.curves.BSplineCurve``; curves leave as edges (``BRepBuilderAPI_MakeEdge``) in a
compound, written by the same ``write_step`` / ``write_iges`` that write faces
(``converters.occt.exchange``; both take any non-null ``TopoDS_Shape``), and come back through the
same readers' loading step. This module, with ``occt_version``, satisfies
``converters.isocurve.CurveKernel``.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
from OCP.Geom import Geom_BSplineCurve, Geom_Curve, Geom_TrimmedCurve
from OCP.GeomConvert import GeomConvert
from OCP.gp import gp_Pnt, gp_Vec
from OCP.IGESControl import IGESControl_Reader
from OCP.STEPControl import STEPControl_Reader
from OCP.TopAbs import TopAbs_EDGE
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Edge, TopoDS_Shape

from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput, KernelError
from . import _compat
from ._compat import occt_version
from ._errors import occt_door
from .exchange import _check_iges_layout, _check_input, _read_xs, write_iges, write_step
from .geom import curve_to_geom, to_geom

__all__ = [
    "ISO_ALGORITHMS",
    "curve_from_geom",
    "iso_curve",
    "evaluate_iso_curve",
    "evaluate_curve",
    "make_edges",
    "write_curves_step",
    "write_curves_iges",
    "read_curves_step",
    "read_curves_iges",
    "occt_version",
]

#: direction -> the OCCT algorithm ``iso_curve`` calls (direction "u" fixes u: the curve runs in v).
ISO_ALGORITHMS = {"u": "Geom_BSplineSurface::UIso", "v": "Geom_BSplineSurface::VIso"}
#: curves whose poles all lie within this distance x their size of one point are refused as edges.
DEGENERATE_RTOL = 1e-12


@occt_door
def curve_from_geom(g: Geom_BSplineCurve) -> BSplineCurve:
    """Read an OCCT B-spline curve into the numpy value type.

    A periodic curve is read from a non-periodic copy (``SetNotPeriodic``: the unrolled, unclamped form
    over the same domain), then clamped to that domain (numpy knot insertion, exact); poles and
    weights are read one by one (``Pole(i)``, ``Weight(i)``).

    Raises:
        InvalidInput: ``g`` is not a ``Geom_BSplineCurve`` or breaks one of surfbridge's curve rules.
        KernelError: OCCT raised while being read.
    """
    if not isinstance(g, Geom_BSplineCurve):
        raise InvalidInput(f"expected a Geom_BSplineCurve, got {type(g).__name__}", code="bad_type")
    periodic = bool(g.IsPeriodic())
    if periodic:
        g = g.Copy()
        g.SetNotPeriodic()
    n = g.NbPoles()
    poles = np.array([[g.Pole(i).X(), g.Pole(i).Y(), g.Pole(i).Z()] for i in range(1, n + 1)], dtype=np.float64)
    knots = np.array([g.Knot(i) for i in range(1, g.NbKnots() + 1)], dtype=np.float64)
    mults = np.array([g.Multiplicity(i) for i in range(1, g.NbKnots() + 1)], dtype=np.int64)
    weights = np.array([g.Weight(i) for i in range(1, n + 1)], dtype=np.float64) if g.IsRational() else None
    c = BSplineCurve(int(g.Degree()), knots, mults, poles, weights)
    return c.reparametrized(*c.domain()) if periodic else c


def _direction(direction: Any) -> str:
    if direction not in ISO_ALGORITHMS:
        raise InvalidInput(
            f'direction must be "u" or "v", got {direction!r}', code="bad_direction", field=("direction",)
        )
    return str(direction)


def _geom_iso(s: BSplineSurface, direction: str, at: float) -> Geom_Curve:
    if not isinstance(s, BSplineSurface):
        raise InvalidInput(f"expected a BSplineSurface, got {type(s).__name__}", code="bad_type")
    d = _direction(direction)
    x = float(at)
    (u0, u1), (v0, v1) = s.domain()
    lo, hi = (u0, u1) if d == "u" else (v0, v1)
    slack = 1e-12 * max(hi - lo, 1.0)
    if not (np.isfinite(x) and lo - slack <= x <= hi + slack):
        raise InvalidInput(
            f"at = {x!r} lies outside the {d} domain [{lo:g}, {hi:g}]", code="out_of_domain", field=("at",)
        )
    g = to_geom(s)
    return g.UIso(x) if d == "u" else g.VIso(x)


@occt_door
def iso_curve(s: BSplineSurface, direction: str, at: float) -> BSplineCurve:
    """OCCT's iso-curve of a patch (``UIso(at)`` for direction ``"u"``, ``VIso(at)`` for ``"v"``) as numpy.

    Args:
        s: the patch.
        direction: ``"u"`` (u fixed, the curve runs in v) or ``"v"``.
        at: the fixed parameter, inside the patch's domain.

    Raises:
        InvalidInput: bad direction, ``at`` outside the domain or not finite, not a BSplineSurface.
        KernelError: OCCT raised.
    """
    g = _geom_iso(s, direction, at)
    if not isinstance(g, Geom_BSplineCurve):  # pragma: no cover - a B-spline surface's isos are B-splines
        raise KernelError(f"OCCT returned a {g.DynamicType().Name()} iso-curve", code="conversion_failed")
    return curve_from_geom(g)


def _points(g: Geom_Curve, t: np.ndarray, nder: int) -> np.ndarray:
    if isinstance(nder, bool) or not isinstance(nder, int | np.integer) or not 0 <= int(nder) <= 2:
        raise InvalidInput(f"nder must be 0, 1 or 2, got {nder!r}", code="bad_derivative_order", field=("nder",))
    tt = np.asarray(t, dtype=np.float64).ravel()
    if not np.all(np.isfinite(tt)):
        raise InvalidInput("parameters must be finite", code="not_finite", field=("t",))
    out = np.zeros((tt.size, int(nder) + 1, 3))
    p, d1, d2 = gp_Pnt(), gp_Vec(), gp_Vec()
    for k, x in enumerate(tt.tolist()):
        g.D0(x, p)  # points from D0 (see geom.evaluate)
        out[k, 0] = (p.X(), p.Y(), p.Z())
        if nder == 1:
            g.D1(x, gp_Pnt(), d1)
            out[k, 1] = (d1.X(), d1.Y(), d1.Z())
        elif nder == 2:
            g.D2(x, gp_Pnt(), d1, d2)
            out[k, 1], out[k, 2] = (d1.X(), d1.Y(), d1.Z()), (d2.X(), d2.Y(), d2.Z())
    return out


@occt_door
def evaluate_iso_curve(s: BSplineSurface, direction: str, at: float, t: np.ndarray, nder: int = 0) -> np.ndarray:
    """Points (and derivatives) of OCCT's own iso-curve, evaluated by OCCT (``Geom_Curve::D0/D1/D2``).

    Returns:
        (k, 3) points for ``nder == 0``; otherwise (k, nder+1, 3).

    Raises:
        InvalidInput: see ``iso_curve``; nder outside 0..2; non-finite parameters.
        KernelError: OCCT raised.
    """
    d = _points(_geom_iso(s, direction, at), t, nder)
    return d[:, 0] if nder == 0 else d


@occt_door
def evaluate_curve(c: BSplineCurve, t: np.ndarray, nder: int = 0) -> np.ndarray:
    """A numpy curve evaluated by OCCT (``Geom_BSplineCurve::D0/D1/D2``): (k, nder+1, 3).

    Raises:
        InvalidInput: not a BSplineCurve, nder outside 0..2, non-finite parameters.
        KernelError: OCCT raised.
    """
    if not isinstance(c, BSplineCurve):
        raise InvalidInput(f"expected a BSplineCurve, got {type(c).__name__}", code="bad_type")
    return _points(curve_to_geom(c), t, nder)


def _curve_list(curves: BSplineCurve | Sequence[BSplineCurve]) -> list[BSplineCurve]:
    items = [curves] if isinstance(curves, BSplineCurve) else list(curves)
    if not items:
        raise InvalidInput("at least one curve is needed", code="no_curves", field=("curves",))
    for i, c in enumerate(items):
        if not isinstance(c, BSplineCurve):
            raise InvalidInput(f"expected a BSplineCurve, got {type(c).__name__}", code="bad_type", field=("curves", i))
        spread = float(np.linalg.norm(np.ptp(c.poles, axis=0)))
        scale = max(1.0, float(np.abs(c.poles).max()))
        if spread <= DEGENERATE_RTOL * scale:
            raise InvalidInput(
                f"curve {i} is a single point (its poles coincide): it cannot be an edge",
                code="degenerate_curve",
                field=("curves", i),
            )
    return items


@occt_door
def make_edges(curves: BSplineCurve | Sequence[BSplineCurve]) -> TopoDS_Compound:
    """A compound of one edge per curve (``BRepBuilderAPI_MakeEdge`` on the curve's whole domain).

    Raises:
        InvalidInput: no curves, not a BSplineCurve, a curve collapsed to a point (``degenerate_curve``).
        KernelError: OCCT did not build an edge (``edge_not_done``).
    """
    items = _curve_list(curves)
    comp = TopoDS_Compound()
    builder = BRep_Builder()
    builder.MakeCompound(comp)
    for i, c in enumerate(items):
        maker = BRepBuilderAPI_MakeEdge(curve_to_geom(c))
        if not maker.IsDone():
            raise KernelError(
                f"BRepBuilderAPI_MakeEdge failed on curve {i} (error {maker.Error()})", code="edge_not_done"
            )
        builder.Add(comp, maker.Edge())
    return comp


def write_curves_step(curves: BSplineCurve | Sequence[BSplineCurve], schema: str = "AP214") -> bytes:
    """STEP bytes of the curves as edges in a compound (``exchange.write_step``, reals to 17 digits).

    Raises:
        InvalidInput, KernelError: see ``make_edges`` and ``exchange.write_step``.
    """
    return write_step(make_edges(curves), schema)


def write_curves_iges(curves: BSplineCurve | Sequence[BSplineCurve]) -> bytes:
    """IGES bytes of the curves as edges in a compound (``exchange.write_iges``: 126 entities, 17 digits).

    Raises:
        InvalidInput, KernelError: see ``make_edges`` and ``exchange.write_iges``.
    """
    return write_iges(make_edges(curves))


def _edge_curves(shape: TopoDS_Shape, what: str) -> list[BSplineCurve]:
    out: list[BSplineCurve] = []
    exp = TopExp_Explorer(shape, TopAbs_EDGE)
    while exp.More():
        edge: TopoDS_Edge = _compat.static(TopoDS, "Edge")(exp.Current())
        g = _compat.static(BRep_Tool, "Curve")(edge, 0.0, 0.0)
        if g is None:  # pragma: no cover - an edge without a 3-D curve
            raise KernelError(f"an edge of the {what} file has no 3-D curve", code="conversion_failed")
        first, last = _compat.static(BRep_Tool, "Range")(edge)
        if not isinstance(g, Geom_BSplineCurve) or (first, last) != (g.FirstParameter(), g.LastParameter()):
            g = _compat.static(GeomConvert, "CurveToBSplineCurve")(Geom_TrimmedCurve(g, first, last))
        out.append(curve_from_geom(g))
        exp.Next()
    if not out:
        raise InvalidInput(f"the {what} file holds no curve", code="bad_file")
    return out


@occt_door
def read_curves_step(data: bytes) -> list[BSplineCurve]:
    """The edges' curves of a STEP file, in OCCT's exploration order, as B-spline curves.

    Raises:
        InvalidInput: ``bad_file`` (unreadable, damaged, nothing to transfer, no edge).
        KernelError: OCCT raised while converting a curve.
    """
    raw = _check_input(data, "STEP")
    return _edge_curves(_read_xs(STEPControl_Reader(), raw, "input.step", "STEP"), "STEP")


@occt_door
def read_curves_iges(data: bytes) -> list[BSplineCurve]:
    """The edges' curves of an IGES file (layout checked first, as ``exchange.read_iges``).

    Raises:
        InvalidInput: ``bad_file``.
        KernelError: OCCT raised while converting a curve.
    """
    raw = _check_input(data, "IGES")
    _check_iges_layout(raw)
    reader = IGESControl_Reader()
    _compat.set_static_int("read.iges.bspline.continuity", 0)
    return _edge_curves(_read_xs(reader, raw, "input.igs", "IGES", stream=False), "IGES")
