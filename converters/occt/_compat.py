"""Every difference between the OCP 7.9 and 8.0 lines, and numpy <-> OCCT container marshalling.

OCP 7.9 binds OCCT's ``TColgp_*`` / ``TColStd_*`` array classes and suffixes static methods with
``_s`` (``TopoDS.Face_s``); OCP 8.0 binds the NCollection templates instead
(``OCP.OCP.collections.Array2_gp_Pnt``, ``Array1_double``, ``Array1_int``, ``Array2_double``) and
dropped the suffix in places (``TopoDS.Face``). No other module of the door names a container class
or a static method spelling. Poles and weights are read one at a time (``Pole(i, j)``,
``Weight(i, j)``): in OCP 8.0.1 ``Geom_BSplineSurface.Weights()`` corrupts the heap (abort at exit).
"""

from __future__ import annotations

import contextlib
import io
import os
import tempfile
from collections.abc import Callable, Iterator
from importlib import metadata
from typing import Any

import numpy as np
import OCP
from OCP import TColgp
from OCP.BRep import BRep_Builder, BRep_Tool
from OCP.BRepTools import BRepTools
from OCP.Geom import Geom_BSplineSurface, Geom_Surface
from OCP.GeomConvert import GeomConvert
from OCP.gp import gp_Pnt, gp_Pnt2d
from OCP.Interface import Interface_Static
from OCP.Message import Message
from OCP.Poly import Poly_Triangulation
from OCP.TopLoc import TopLoc_Location
from OCP.TopoDS import TopoDS, TopoDS_Face, TopoDS_Shape

from ..core.errors import KernelError

__all__ = [
    "OCP_LINE",
    "occt_version",
    "static",
    "points_1d",
    "points_2d",
    "read_points_1d",
    "read_reals_1d",
    "hreals_1d",
    "reals_1d",
    "reals_2d",
    "ints_1d",
    "read_poles",
    "read_weights",
    "read_knots",
    "as_face",
    "face_surface",
    "face_uv_bounds",
    "face_triangulation",
    "surface_to_bspline",
    "set_static_text",
    "set_static_int",
    "write_brep_stream",
    "read_brep_stream",
    "read_with",
    "quiet",
    "points2d_1d",
    "label_sequence",
    "new_xcaf_document",
    "curve_on_face",
    "shape_key",
    "label_name",
    "set_label_name",
]

if hasattr(TColgp, "TColgp_Array2OfPnt"):  # OCP <= 7.9
    from OCP.TColgp import TColgp_Array1OfPnt as _Array1OfPnt
    from OCP.TColgp import TColgp_Array1OfPnt2d as _Array1OfPnt2d
    from OCP.TColgp import TColgp_Array2OfPnt as _Array2OfPnt
    from OCP.TColStd import TColStd_Array1OfInteger as _Array1OfInt
    from OCP.TColStd import TColStd_Array1OfReal as _Array1OfReal
    from OCP.TColStd import TColStd_Array2OfReal as _Array2OfReal
    from OCP.TColStd import TColStd_HArray1OfReal as _HArray1OfReal
    from OCP.TDF import TDF_LabelSequence as _LabelSequence

    #: which OCP line is installed: "7" (TColgp/TColStd arrays) or "8" (NCollection templates).
    OCP_LINE = "7"
else:  # OCP 8.0: NCollection templates; OCP.TColgp is an empty module
    from OCP.OCP.collections import Array1_double as _Array1OfReal
    from OCP.OCP.collections import Array1_gp_Pnt as _Array1OfPnt
    from OCP.OCP.collections import Array1_gp_Pnt2d as _Array1OfPnt2d
    from OCP.OCP.collections import Array1_int as _Array1OfInt
    from OCP.OCP.collections import Array2_double as _Array2OfReal
    from OCP.OCP.collections import Array2_gp_Pnt as _Array2OfPnt
    from OCP.OCP.collections import HArray1_double as _HArray1OfReal
    from OCP.OCP.collections import Sequence_TDF_Label as _LabelSequence

    OCP_LINE = "8"


def occt_version() -> str:
    """The OCCT version OCP was built against, e.g. ``"8.0.1"``.

    OCP numbers its releases after OCCT (``OCP.__version__ == "8.0.1.1"``: OCCT 8.0.1, OCP build 1);
    the wheels' metadata (``cadquery-ocp`` / ``cadquery-ocp-novtk``) is the fallback.
    """
    raw = str(getattr(OCP, "__version__", "") or "")
    if not raw:
        for dist in ("cadquery-ocp", "cadquery-ocp-novtk"):
            try:
                raw = metadata.version(dist)
                break
            except metadata.PackageNotFoundError:
                continue
    parts = [p for p in raw.split(".") if p.isdigit()]
    return ".".join(parts[:3]) if parts else "unknown"


def static(cls: Any, name: str) -> Callable[..., Any]:
    """A static method of an OCP class under either spelling (``Name_s`` in 7.9, ``Name`` in 8.0)."""
    fn = getattr(cls, f"{name}_s", None)
    if fn is None:
        fn = getattr(cls, name)
    return fn  # type: ignore[no-any-return]


# ----------------------------------------------------------------- numpy -> OCCT containers (1-based)
def points_2d(points: np.ndarray) -> Any:
    """(n, m, 3) float array -> OCCT 2-D array of gp_Pnt indexed [1..n, 1..m]."""
    n, m = int(points.shape[0]), int(points.shape[1])
    arr = _Array2OfPnt(1, n, 1, m)
    for i in range(n):
        for j in range(m):
            x, y, z = (float(c) for c in points[i, j])
            arr.SetValue(i + 1, j + 1, gp_Pnt(x, y, z))
    return arr


def reals_2d(values: np.ndarray) -> Any:
    """(n, m) float array -> OCCT 2-D array of doubles indexed [1..n, 1..m]."""
    n, m = int(values.shape[0]), int(values.shape[1])
    arr = _Array2OfReal(1, n, 1, m)
    for i in range(n):
        for j in range(m):
            arr.SetValue(i + 1, j + 1, float(values[i, j]))
    return arr


def points_1d(points: np.ndarray) -> Any:
    """(n, 3) float array -> OCCT 1-D array of gp_Pnt indexed [1..n]."""
    arr = _Array1OfPnt(1, int(points.shape[0]))
    for i, (x, y, z) in enumerate(np.asarray(points, dtype=np.float64).tolist()):
        arr.SetValue(i + 1, gp_Pnt(x, y, z))
    return arr


def read_points_1d(arr: Any) -> np.ndarray:
    """OCCT 1-D array of gp_Pnt -> (n, 3) float array."""
    return np.array(
        [[arr.Value(i).X(), arr.Value(i).Y(), arr.Value(i).Z()] for i in range(arr.Lower(), arr.Upper() + 1)],
        dtype=np.float64,
    )


def read_reals_1d(arr: Any) -> np.ndarray:
    """OCCT 1-D array of doubles -> (n,) float array."""
    return np.array([arr.Value(i) for i in range(arr.Lower(), arr.Upper() + 1)], dtype=np.float64)


def hreals_1d(values: Any) -> Any:
    """Values -> a handle-managed OCCT 1-D array of doubles [1..n] (``TColStd_HArray1OfReal``)."""
    arr = _HArray1OfReal(1, len(values))
    for i, x in enumerate(values):
        arr.SetValue(i + 1, float(x))
    return arr


def reals_1d(values: np.ndarray) -> Any:
    """(n,) float array -> OCCT 1-D array of doubles indexed [1..n]."""
    arr = _Array1OfReal(1, int(len(values)))
    for i, x in enumerate(values):
        arr.SetValue(i + 1, float(x))
    return arr


def points2d_1d(points: np.ndarray) -> Any:
    """(n, 2) float array -> OCCT 1-D array of gp_Pnt2d indexed [1..n]."""
    arr = _Array1OfPnt2d(1, int(points.shape[0]))
    for i, (x, y) in enumerate(np.asarray(points, dtype=np.float64)[:, :2].tolist()):
        arr.SetValue(i + 1, gp_Pnt2d(x, y))
    return arr


def ints_1d(values: np.ndarray) -> Any:
    """(n,) integer array -> OCCT 1-D array of ints indexed [1..n]."""
    arr = _Array1OfInt(1, int(len(values)))
    for i, x in enumerate(values):
        arr.SetValue(i + 1, int(x))
    return arr


# ----------------------------------------------------------------- OCCT -> numpy (element by element)
def read_poles(g: Geom_BSplineSurface) -> np.ndarray:
    """(nu, nv, 3) poles of a B-spline surface, read with ``Pole(i, j)`` (never ``Poles()``)."""
    nu, nv = g.NbUPoles(), g.NbVPoles()
    out = np.empty((nu, nv, 3))
    for i in range(nu):
        for j in range(nv):
            p = g.Pole(i + 1, j + 1)
            out[i, j] = (p.X(), p.Y(), p.Z())
    return out


def read_weights(g: Geom_BSplineSurface) -> np.ndarray:
    """(nu, nv) weights, read with ``Weight(i, j)`` (``Weights()`` corrupts the heap in OCP 8.0.1)."""
    nu, nv = g.NbUPoles(), g.NbVPoles()
    out = np.empty((nu, nv))
    for i in range(nu):
        for j in range(nv):
            out[i, j] = g.Weight(i + 1, j + 1)
    return out


def read_knots(g: Geom_BSplineSurface, direction: str) -> tuple[np.ndarray, np.ndarray]:
    """Distinct knots and multiplicities of one direction (``"u"`` or ``"v"``)."""
    if direction == "u":
        n, knot, mult = g.NbUKnots(), g.UKnot, g.UMultiplicity
    else:
        n, knot, mult = g.NbVKnots(), g.VKnot, g.VMultiplicity
    knots = np.array([knot(i) for i in range(1, n + 1)], dtype=np.float64)
    mults = np.array([mult(i) for i in range(1, n + 1)], dtype=np.int64)
    return knots, mults


# ----------------------------------------------------------------- topology and geometry statics
def as_face(shape: TopoDS_Shape) -> TopoDS_Face:
    """Down-cast a shape known to be a face (``TopoDS.Face``)."""
    return static(TopoDS, "Face")(shape)  # type: ignore[no-any-return]


def face_surface(face: TopoDS_Face) -> Geom_Surface:
    """The face's surface with the face's location applied (``BRep_Tool::Surface``)."""
    return static(BRep_Tool, "Surface")(face)  # type: ignore[no-any-return]


def face_uv_bounds(face: TopoDS_Face) -> tuple[float, float, float, float]:
    """(u0, u1, v0, v1) of the face's parameter-space bounding box (``BRepTools::UVBounds``)."""
    u0, u1, v0, v1 = static(BRepTools, "UVBounds")(face)
    return float(u0), float(u1), float(v0), float(v1)


def face_triangulation(face: TopoDS_Face) -> tuple[Poly_Triangulation | None, TopLoc_Location]:
    """The face's triangulation (None if it has none) and the location to apply to its nodes."""
    loc = TopLoc_Location()
    tri = static(BRep_Tool, "Triangulation")(face, loc)
    return tri, loc


def surface_to_bspline(surface: Geom_Surface) -> Geom_BSplineSurface:
    """``GeomConvert::SurfaceToBSplineSurface`` (bounded surfaces only)."""
    return static(GeomConvert, "SurfaceToBSplineSurface")(surface)  # type: ignore[no-any-return]


def set_static_text(name: str, value: str) -> None:
    """Set an exchange parameter (``Interface_Static::SetCVal``); OCCT keeps these per process.

    Raises:
        KernelError: the parameter is unknown (its translator has not been initialised yet).
    """
    if not static(Interface_Static, "SetCVal")(name, value):
        raise KernelError(f"OCCT refused exchange parameter {name} = {value!r}", code="occt_parameter_refused")


def set_static_int(name: str, value: int) -> None:
    """Set an integer exchange parameter (``Interface_Static::SetIVal``).

    Raises:
        KernelError: the parameter is unknown (its translator has not been initialised yet).
    """
    if not static(Interface_Static, "SetIVal")(name, value):
        raise KernelError(f"OCCT refused exchange parameter {name} = {value!r}", code="occt_parameter_refused")


# ----------------------------------------------------------------- streams (temp files only as fallback)
def write_brep_stream(shape: TopoDS_Shape) -> bytes:
    """The shape in OCCT's ASCII BREP format (no triangulation), written to memory."""
    buf = io.BytesIO()
    static(BRepTools, "Write")(shape, buf)
    return buf.getvalue()


def read_brep_stream(data: bytes) -> TopoDS_Shape:
    """A shape read from OCCT BREP bytes (a null shape when OCCT could not read them)."""
    shape = TopoDS_Shape()
    static(BRepTools, "Read")(shape, io.BytesIO(data), BRep_Builder())
    return shape


def read_with(reader: Any, data: bytes, name: str, stream: bool = True) -> Any:
    """Load ``data`` into an XSControl reader (STEP or IGES); returns the IFSelect status.

    With ``stream`` (and a reader that binds it) through ``ReadStream``; otherwise through
    ``ReadFile`` on a file in a private temporary directory, deleted before returning. The IGES
    reader needs the file: its ``ReadStream`` returns ``IFSelect_RetFail`` on valid input (7.9, 8.0).
    """
    if stream and hasattr(reader, "ReadStream"):
        return reader.ReadStream(name, io.BytesIO(data))
    with tempfile.TemporaryDirectory(prefix="surfbridge-") as tmp:
        path = os.path.join(tmp, name)
        with open(path, "wb") as fh:
            fh.write(data)
        return reader.ReadFile(path)


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Detach the printers of OCCT's default messenger for the block (transfer statistics, parse errors).

    The same printers are attached again afterwards. Output OCCT writes straight to ``std::cout``
    (a few BREP reader messages) is not affected.
    """
    messenger = static(Message, "DefaultMessenger")()
    printers = list(messenger.Printers())
    for p in printers:
        messenger.RemovePrinter(p)
    try:
        yield
    finally:
        for p in printers:
            messenger.AddPrinter(p)


# ----------------------------------------------------------------- XCAF documents and labels
def label_sequence() -> Any:
    """An empty sequence of TDF labels (``TDF_LabelSequence`` in 7.9, ``Sequence_TDF_Label`` in 8.0)."""
    return _LabelSequence()


def new_xcaf_document() -> Any:
    """A new, initialised XCAF document (``XCAFApp_Application::InitDocument`` on ``MDTV-XCAF``)."""
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDocStd import TDocStd_Document
    from OCP.XCAFApp import XCAFApp_Application

    doc = TDocStd_Document(TCollection_ExtendedString("MDTV-XCAF"))
    static(XCAFApp_Application, "GetApplication")().InitDocument(doc)
    return doc


def curve_on_face(edge: Any, face: TopoDS_Face) -> tuple[Any, float, float]:
    """The edge's pcurve on the face and its parameter range (``BRep_Tool::CurveOnSurface`` + ``Range``).

    OCP drops the ``First`` / ``Last`` outputs of ``CurveOnSurface(E, F, First, Last)`` in 8.0 (they come
    back as a tuple in some builds): the range is read with ``BRep_Tool::Range(E, F)`` either way. The
    pcurve is the one of the edge's orientation relative to the face (seam edges have two). None when
    the edge has no pcurve on the face.
    """
    got = static(BRep_Tool, "CurveOnSurface")(edge, face, 0.0, 0.0)
    curve = got[0] if isinstance(got, tuple) else got
    first, last = static(BRep_Tool, "Range")(edge, face)
    return curve, float(first), float(last)


def shape_key(shape: TopoDS_Shape) -> int:
    """A hash of the shape's TShape alone (location and orientation ignored), for caches keyed by geometry.

    ``hash(shape.TShape())`` is the Python wrapper's identity (it changes when the wrapper is collected);
    ``TopoDS_Shape.__hash__`` is OCCT's (TShape and location): taken on the shape moved to the origin.
    Equal keys are a hint, not a proof: confirm with ``IsPartner``.
    """
    return hash(shape.Located(TopLoc_Location()))


def label_name(label: Any) -> str | None:
    """The label's ``TDataStd_Name`` as text, or None when it has none.

    ``TDF_Label::FindAttribute`` crashes the interpreter (SIGSEGV, OCP 8.0.1) when the label has no such
    attribute: ``IsAttribute`` is asked first. ``TCollection_AsciiString(ExtendedString)`` converts to
    UTF-8 (``ToExtString`` crashed on names of U_Joint_2.stp).
    """
    from OCP.TCollection import TCollection_AsciiString
    from OCP.TDataStd import TDataStd_Name

    guid = static(TDataStd_Name, "GetID")()
    if not label.IsAttribute(guid):
        return None
    attr = TDataStd_Name()
    if not label.FindAttribute(guid, attr):
        return None
    return str(TCollection_AsciiString(attr.Get()).ToCString())


def set_label_name(label: Any, name: str) -> None:
    """Attach a ``TDataStd_Name`` to the label (``TDataStd_Name::Set``)."""
    from OCP.TCollection import TCollection_ExtendedString
    from OCP.TDataStd import TDataStd_Name

    static(TDataStd_Name, "Set")(label, TCollection_ExtendedString(name, True))
