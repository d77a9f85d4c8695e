"""Faces and shells from B-spline patches, and the same shapes wrapped for build123d and cadquery users."""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Sequence
from types import ModuleType
from typing import Any

import numpy as np
from OCP.BRep import BRep_Builder
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeFace, BRepBuilderAPI_MakeSolid, BRepBuilderAPI_Sewing
from OCP.BRepCheck import BRepCheck_Analyzer, BRepCheck_NoError, BRepCheck_Shell
from OCP.BRepLib import BRepLib
from OCP.Geom import Geom_BSplineSurface
from OCP.TopAbs import TopAbs_COMPOUND, TopAbs_FACE, TopAbs_SHELL
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS, TopoDS_Compound, TopoDS_Face, TopoDS_Shape, TopoDS_Shell, TopoDS_Solid

from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput, KernelError, Unsupported
from . import _compat
from ._errors import occt_door
from .geom import to_geom

__all__ = ["make_face", "make_shape", "make_solid", "as_shape", "count_faces", "to_build123d", "to_cadquery"]

#: sewing tolerance relative to the patches' size (pole bounding-box diagonal).
SEWING_TOLERANCE = 1e-6


@occt_door
def make_face(s: BSplineSurface, tol_degen: float = 1e-7, geom: Geom_BSplineSurface | None = None) -> TopoDS_Face:
    """A face bounded by the surface's natural parameter domain (``BRepBuilderAPI_MakeFace``).

    Edges shorter than ``tol_degen`` (a row of equal poles, e.g. a sphere's pole) become degenerate
    edges.

    Args:
        s: the surface.
        tol_degen: absolute tolerance under which a boundary edge counts as degenerate (> 0).
        geom: ``to_geom(s)`` when the caller already built it (it is used as is, not copied).

    Returns:
        A face that ``BRepCheck_Analyzer`` reports valid.

    Raises:
        InvalidInput: ``s`` is not a BSplineSurface or ``tol_degen`` is not finite and > 0.
        KernelError: OCCT failed to build the face (``code="face_not_done"``) or built an invalid one
            (``code="invalid_face"``).
    """
    if not (np.isfinite(tol_degen) and tol_degen > 0.0):
        raise InvalidInput("tol_degen must be finite and > 0", code="bad_tolerance", field=("tol_degen",))
    if geom is not None and not isinstance(geom, Geom_BSplineSurface):
        raise InvalidInput("geom must be a Geom_BSplineSurface", code="bad_type", field=("geom",))
    maker = BRepBuilderAPI_MakeFace(to_geom(s) if geom is None else geom, float(tol_degen))
    if not maker.IsDone():
        raise KernelError(f"BRepBuilderAPI_MakeFace failed (error {maker.Error()})", code="face_not_done")
    face = maker.Face()
    if not BRepCheck_Analyzer(face).IsValid():
        raise KernelError("BRepCheck_Analyzer reports the face built from the surface invalid", code="invalid_face")
    return face


@occt_door
def make_shape(
    patches: BSplineSurface | Sequence[BSplineSurface],
    sewing_tolerance: float | None = None,
    sew: bool = False,
    geoms: Sequence[Geom_BSplineSurface] | None = None,
) -> TopoDS_Shape:
    """One face, or the faces of several patches sewn into a shell (a compound if sewing fails).

    Args:
        patches: one surface or a non-empty sequence of them.
        sewing_tolerance: absolute sewing tolerance; default ``SEWING_TOLERANCE`` x the patches' size.
        sew: sew a single patch too (closes the seams of a patch that closes on itself, e.g. a
            one-patch sphere, so that it bounds a solid and meshes watertight).
        geoms: the patches' ``to_geom`` surfaces when the caller already built them (one per patch).

    Returns:
        A face for one patch; otherwise the sewn shape (a shell, or a compound of shells for
        disconnected groups) when ``BRepCheck_Analyzer`` reports it valid and it kept every face,
        else a compound of the separate faces.

    Raises:
        InvalidInput: no patches, an element is not a BSplineSurface, a bad tolerance.
        KernelError: a face could not be built (see ``make_face``).
    """
    items = _patch_list(patches)
    if geoms is not None and len(geoms) != len(items):
        raise InvalidInput(f"{len(geoms)} geoms for {len(items)} patches", code="length_mismatch", field=("geoms",))
    faces = [make_face(p, geom=None if geoms is None else geoms[i]) for i, p in enumerate(items)]
    if len(faces) == 1 and not sew:
        return faces[0]
    if sewing_tolerance is None:
        pts = np.concatenate([p.poles.reshape(-1, 3) for p in items])
        size = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
        sewing_tolerance = SEWING_TOLERANCE * max(size, 1e-300)
    if not (np.isfinite(sewing_tolerance) and sewing_tolerance > 0.0):
        raise InvalidInput("sewing_tolerance must be finite and > 0", code="bad_tolerance", field=("sewing_tolerance",))
    sewing = BRepBuilderAPI_Sewing(float(sewing_tolerance))
    for f in faces:
        sewing.Add(f)
    sewing.Perform()
    sewn = sewing.SewedShape()
    if not sewn.IsNull() and sewn.ShapeType() == TopAbs_FACE:
        # sewing one face gives that face with its seam edges merged: put it in a shell
        shell = TopoDS_Shell()
        builder = BRep_Builder()
        builder.MakeShell(shell)
        builder.Add(shell, sewn)
        sewn = shell
    if (
        not sewn.IsNull()
        and sewn.ShapeType() in (TopAbs_SHELL, TopAbs_COMPOUND)
        and count_faces(sewn) == len(faces)
        and BRepCheck_Analyzer(sewn).IsValid()
    ):
        return sewn
    return _compound(faces)


@occt_door
def make_solid(shape: Any) -> TopoDS_Solid:
    """A solid bounded by the closed shell(s) of a shape, oriented outward (``BRepLib::OrientClosedSolid``).

    Args:
        shape: a TopoDS_Shape (e.g. from ``make_shape``), a build123d / cadquery shape, or patches.

    Returns:
        A solid that ``BRepCheck_Analyzer`` reports valid.

    Raises:
        InvalidInput: the shape has no shell, or a shell is not closed (``code="not_closed"``).
        KernelError: OCCT could not build or orient a valid solid (``code="invalid_solid"``).
    """
    sh = as_shape(shape)
    maker = BRepBuilderAPI_MakeSolid()
    n = 0
    exp = TopExp_Explorer(sh, TopAbs_SHELL)
    while exp.More():
        shell = _compat.static(TopoDS, "Shell")(exp.Current())
        if BRepCheck_Shell(shell).Closed() != BRepCheck_NoError:
            raise InvalidInput(f"shell {n} is not closed: a solid needs closed shells", code="not_closed")
        maker.Add(shell)
        n += 1
        exp.Next()
    if n == 0:
        raise InvalidInput("the shape has no shell: a solid needs closed shells (sew the patches)", code="not_closed")
    solid = maker.Solid()
    if not _compat.static(BRepLib, "OrientClosedSolid")(solid) or not BRepCheck_Analyzer(solid).IsValid():
        raise KernelError("OCCT could not build a valid, outward-oriented solid", code="invalid_solid")
    return solid


def _patch_list(patches: BSplineSurface | Sequence[BSplineSurface]) -> list[BSplineSurface]:
    items = [patches] if isinstance(patches, BSplineSurface) else list(patches)
    if not items:
        raise InvalidInput("at least one patch is needed", code="no_patches", field=("patches",))
    for i, p in enumerate(items):
        if not isinstance(p, BSplineSurface):
            raise InvalidInput(
                f"expected a BSplineSurface, got {type(p).__name__}", code="bad_type", field=("patches", i)
            )
    return items


def _compound(shapes: Sequence[TopoDS_Shape]) -> TopoDS_Compound:
    comp = TopoDS_Compound()
    builder = BRep_Builder()
    builder.MakeCompound(comp)
    for sh in shapes:
        builder.Add(comp, sh)
    return comp


def count_faces(shape: TopoDS_Shape) -> int:
    """Number of faces met exploring the shape."""
    n = 0
    exp = TopExp_Explorer(shape, TopAbs_FACE)
    while exp.More():
        n += 1
        exp.Next()
    return n


def as_shape(shape: Any) -> TopoDS_Shape:
    """A non-null TopoDS_Shape from a TopoDS shape, a build123d/cadquery shape, or B-spline patches.

    Raises:
        InvalidInput: anything else, or a null shape (OCCT crashes on null shapes).
        KernelError: a face could not be built from the patches.
    """
    if isinstance(shape, BSplineSurface) or (
        isinstance(shape, Sequence) and shape and all(isinstance(p, BSplineSurface) for p in shape)
    ):
        return make_shape(shape)
    raw = getattr(shape, "wrapped", shape)
    if not isinstance(raw, TopoDS_Shape):
        raise InvalidInput(f"expected a shape or B-spline patches, got {type(shape).__name__}", code="bad_type")
    if raw.IsNull():
        raise InvalidInput("the shape is null", code="null_shape")
    return raw


def _optional(module: str, extra: str) -> ModuleType:
    try:
        with warnings.catch_warnings():  # third-party import-time warnings are not ours to raise
            warnings.simplefilter("ignore")
            return importlib.import_module(module)
    except ImportError as exc:
        raise Unsupported(
            f"{module} is not installed; install it with `pip install {extra}` to get {module} shapes",
            code=f"{module}_missing",
        ) from exc


def _wrap(mod: ModuleType, shape: TopoDS_Shape) -> Any:
    kind = shape.ShapeType()
    if kind == TopAbs_FACE:
        return mod.Face(shape)
    if kind == TopAbs_SHELL:
        return mod.Shell(shape)
    return mod.Compound(shape)


@occt_door
def to_build123d(s_or_patches: BSplineSurface | Sequence[BSplineSurface]) -> Any:
    """A build123d ``Face`` (one patch), ``Shell`` (sewn patches) or ``Compound``.

    Raises:
        Unsupported: build123d is not installed.
        InvalidInput, KernelError: see ``make_shape``.
    """
    mod = _optional("build123d", "build123d")
    return _wrap(mod, make_shape(s_or_patches))


@occt_door
def to_cadquery(s_or_patches: BSplineSurface | Sequence[BSplineSurface]) -> Any:
    """A cadquery ``Face`` (one patch), ``Shell`` (sewn patches) or ``Compound``.

    cadquery 2.x runs on OCP 7.9; it must share the OCP installation this module imported.

    Raises:
        Unsupported: cadquery is not installed.
        InvalidInput, KernelError: see ``make_shape``.
    """
    mod = _optional("cadquery", "surfbridge[cadquery]")
    return _wrap(mod, make_shape(s_or_patches))
