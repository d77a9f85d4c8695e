"""STEP, IGES and BREP bytes in and out, in memory: shapes to bytes, bytes to B-spline patches."""

from __future__ import annotations

import io
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from OCP.BRepBuilderAPI import BRepBuilderAPI_NurbsConvert
from OCP.Geom import Geom_BoundedSurface, Geom_BSplineSurface, Geom_RectangularTrimmedSurface, Geom_Surface
from OCP.IFSelect import IFSelect_RetDone
from OCP.IGESControl import IGESControl_Reader, IGESControl_Writer
from OCP.IGESData import IGESData_IGESWriter
from OCP.IGESSelect import IGESSelect_WorkLibrary
from OCP.STEPControl import STEPControl_AsIs, STEPControl_Reader, STEPControl_Writer
from OCP.StepData import StepData_Protocol, StepData_StepWriter
from OCP.TopAbs import TopAbs_FACE
from OCP.TopExp import TopExp_Explorer
from OCP.TopoDS import TopoDS_Face, TopoDS_Shape

from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput, KernelError, SurfbridgeError
from . import _compat
from ._errors import code_for, occt_door
from .geom import from_geom
from .shapes import as_shape

__all__ = [
    "ImportedFace",
    "STEP_SCHEMAS",
    "write_step",
    "read_step",
    "write_iges",
    "read_iges",
    "write_brep",
    "read_brep",
]

#: the ``schema`` argument of ``write_step`` -> OCCT's ``write.step.schema`` value.
STEP_SCHEMAS = {"AP214": "AP214IS", "AP242": "AP242DIS"}

#: printf format of every real written to STEP and IGES: 17 significant digits (doubles round-trip),
#: always with a decimal point and an exponent (a valid REAL in ISO 10303-21 and in IGES).
REAL_FORMAT = "%.16E"
#: a NaN / infinity token where a number belongs (Python's repr and C printf spellings).
_NONFINITE = re.compile(rb"(?<![A-Za-z0-9_.])[-+]?(?:NAN|INF(?:INITY)?|1\.#(?:QNAN|IND|INF))(?![A-Za-z0-9_])", re.I)
#: a STEP string literal ('' escapes a quote inside).
_STEP_STRING = re.compile(rb"'(?:[^']|'')*'")


@dataclass(frozen=True)
class ImportedFace:
    """One face read from an exchange file, as a B-spline patch.

    Attributes:
        surface: the face's surface: a B-spline surface whole (the face's trimming is not applied);
            an unbounded surface (plane, cylinder, sphere, revolution ...) converted over the face's
            parameter bounds; a bounded one (Bézier, rectangular trimmed) converted whole.
        converted: True when the file's surface was not a B-spline and OCCT converted it
            (``GeomConvert::SurfaceToBSplineSurface``, else ``BRepBuilderAPI_NurbsConvert``). The
            conversion is exact except for offset surfaces, which OCCT approximates.
        source_type: OCCT class of the surface in the file, e.g. ``"Geom_BSplineSurface"``,
            ``"Geom_Plane"``, ``"Geom_SphericalSurface"``.
    """

    surface: BSplineSurface
    converted: bool
    source_type: str


# ----------------------------------------------------------------- writers
@occt_door
def write_step(shape: Any, schema: str = "AP214") -> bytes:
    """STEP (ISO 10303-21) bytes of a shape, written in memory, reals to 17 significant digits.

    Args:
        shape: a TopoDS_Shape, a build123d / cadquery shape, or B-spline patches (see ``make_shape``).
        schema: ``"AP214"`` (AP214IS) or ``"AP242"`` (AP242DIS).

    Returns:
        The file's bytes.

    Raises:
        InvalidInput: unknown schema, null shape, or not a shape.
        KernelError: transfer or write failed (``step_transfer_failed``, ``step_write_failed``), or the
            output holds NaN / infinity tokens (``non_finite_output``).
    """
    if schema not in STEP_SCHEMAS:
        raise InvalidInput(
            f"schema must be one of {sorted(STEP_SCHEMAS)}, got {schema!r}", code="bad_schema", field=("schema",)
        )
    sh = as_shape(shape)
    with _compat.quiet():
        writer = STEPControl_Writer()  # initialises the STEP parameters set next
        _compat.set_static_text("write.step.schema", STEP_SCHEMAS[schema])
        status = writer.Transfer(sh, STEPControl_AsIs)
        if status != IFSelect_RetDone:
            raise KernelError(f"STEP transfer failed ({status})", code="step_transfer_failed")
        # What STEPControl_Writer::WriteStream does, with a float format that round-trips doubles
        # (OCCT's default writes 12 decimals in [0.1, 1000), 13 significant digits elsewhere).
        model = writer.Model()
        protocol = model.Protocol()
        if model.NbEntities() == 0 or not isinstance(protocol, StepData_Protocol):
            raise KernelError("the STEP model is empty", code="step_transfer_failed")
        step = StepData_StepWriter(model)
        step.FloatWriter().SetFormat(REAL_FORMAT)  # also turns OCCT's zero suppression off
        step.SendModel(protocol, False)
        buf = io.BytesIO()
        ok = step.Print(buf)
    data = buf.getvalue()
    if not ok or not data:
        raise KernelError("STEP write failed", code="step_write_failed")
    if _may_hold_nonfinite(data):  # only then pay for the string-aware scan
        _check_finite(_STEP_STRING.sub(b"''", data), "STEP")
    return data


@occt_door
def write_iges(shape: Any) -> bytes:
    """IGES 5.3 bytes of a shape (faces as trimmed B-spline surfaces), in memory, reals to 17 digits.

    Args:
        shape: a TopoDS_Shape, a build123d / cadquery shape, or B-spline patches.

    Returns:
        The file's bytes.

    Raises:
        InvalidInput: null shape or not a shape.
        KernelError: OCCT did not accept the shape or failed to write (``iges_write_failed``).
    """
    sh = as_shape(shape)
    with _compat.quiet():
        writer = IGESControl_Writer()
        if not writer.AddShape(sh):
            raise KernelError("IGES writer did not accept the shape", code="iges_write_failed")
        return iges_bytes(writer)


def iges_bytes(writer: Any) -> bytes:
    """The IGES bytes of a writer that holds its shapes (``IGESControl_Writer`` or ``IGESCAFControl_Writer``):
    what ``IGESControl_Writer::Write`` does, with reals to 17 digits (OCCT's default keeps 10).

    Raises:
        KernelError: ``iges_write_failed`` (an empty model, or nothing printed).
    """
    writer.ComputeModel()
    model = writer.Model()
    if model.NbEntities() == 0:
        raise KernelError("the IGES model is empty", code="iges_write_failed")
    iges = IGESData_IGESWriter(model)
    iges.FloatWriter().SetFormat(REAL_FORMAT)
    iges.SendModel(_compat.static(IGESSelect_WorkLibrary, "DefineProtocol")())
    buf = io.BytesIO()
    ok = iges.Print(buf)
    data = buf.getvalue()
    if not ok or not data:
        raise KernelError("IGES write failed", code="iges_write_failed")
    return data


@occt_door
def write_brep(shape: Any) -> bytes:
    """OCCT's native ASCII BREP bytes of a shape (geometry to 17 significant digits, no mesh).

    Args:
        shape: a TopoDS_Shape, a build123d / cadquery shape, or B-spline patches.

    Raises:
        InvalidInput: null shape or not a shape.
        KernelError: empty output or NaN / infinity tokens in it.
    """
    sh = as_shape(shape)
    data = _compat.write_brep_stream(sh)
    if not data:
        raise KernelError("BREP write produced no bytes", code="brep_write_failed")
    _check_finite(data, "BREP")
    return data


def _may_hold_nonfinite(data: bytes) -> bool:
    """False when no spelling of NaN / infinity can occur in ``data`` (a fast substring test)."""
    low = data.lower()
    return b"nan" in low or b"inf" in low or b"1.#" in low


def _check_finite(data: bytes, what: str) -> None:
    m = _NONFINITE.search(data)
    if m is not None:
        raise KernelError(
            f"the {what} output holds a non-finite number ({m.group(0).decode(errors='replace')!r})",
            code="non_finite_output",
        )


# ----------------------------------------------------------------- readers
def _check_input(data: Any, what: str) -> bytes:
    if not isinstance(data, bytes | bytearray | memoryview):
        raise InvalidInput(f"{what} input must be bytes, got {type(data).__name__}", code="bad_type")
    raw = bytes(data)
    if not raw.strip():
        raise InvalidInput(f"the {what} file is empty", code="bad_file")
    return raw


def _read_xs(reader: Any, data: bytes, name: str, what: str, stream: bool = True) -> TopoDS_Shape:
    with _compat.quiet():
        status = _compat.read_with(reader, data, name, stream)
        if status != IFSelect_RetDone:
            raise InvalidInput(f"OCCT could not read the {what} file ({status})", code="bad_file")
        fail = _first_load_fail(reader)
        if fail is not None:  # an unparsed entity is read as garbage (uninitialised poles): refuse the file
            raise InvalidInput(f"the {what} file is damaged: {fail}", code="bad_file")
        if reader.NbRootsForTransfer() == 0:
            raise InvalidInput(f"the {what} file holds no shape to transfer", code="bad_file")
        reader.TransferRoots()
        if reader.NbShapes() == 0:
            raise InvalidInput(f"the {what} file's shapes could not be transferred", code="bad_file")
        shape = reader.OneShape()
    if shape.IsNull():
        raise InvalidInput(f"the {what} file's shapes could not be transferred", code="bad_file")
    return shape  # type: ignore[no-any-return]


#: OCCT's message for a record it could not parse: the file is syntactically damaged, and the entity is
#: read with uninitialised values. Other load messages (presentation styling, a date field, a seam curve)
#: leave the geometry intact: the file is read (``read_model`` reports them as warnings).
SYNTAX_ERROR = "Undefined Parsing"


def _first_load_fail(reader: Any) -> str | None:
    """The first syntax failure (``SYNTAX_ERROR``) recorded while loading the file, or None."""
    checks = reader.WS().ModelCheckList()
    if checks.IsEmpty(True):
        return None
    checks.Start()
    while checks.More():
        check = checks.Value()
        for i in range(1, check.NbFails() + 1):
            text = str(check.CFail(i))
            if SYNTAX_ERROR in text:
                return f"entity {checks.Number()}: {text.strip()}"
        checks.Next()
    return None


def _check_iges_layout(data: bytes) -> None:
    """Refuse IGES bytes whose fixed-format sections are incomplete before OCCT parses them.

    OCCT's IGES reader crashes (SIGSEGV) on some truncated files and reads others as garbage. Every
    record is 80 columns with its section letter in column 73, sections come in the order S, G, D, P
    and the single T record at the end counts the records of each; a truncated file fails the count.

    Raises:
        InvalidInput: ``code="bad_file"`` naming the rule that failed.
    """
    lines = data.splitlines()
    if len(lines) == 1 and len(data) % 80 == 0:  # records without line breaks
        lines = [data[i : i + 80] for i in range(0, len(data), 80)]
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines or any(len(line) < 73 for line in lines):
        raise InvalidInput(
            "not an IGES file: records must be 80 columns (section letter in column 73)", code="bad_file"
        )
    letters = bytes(line[72] for line in lines)
    if letters[:1] == b"C" or b"C" in letters:
        raise InvalidInput("compressed IGES is not supported", code="bad_file")
    m = re.fullmatch(rb"(S*)(G+)(D+)(P+)T", letters)
    if m is None:
        raise InvalidInput("not a complete IGES file: sections must be S, G, D, P, then one T record", code="bad_file")
    counts = re.fullmatch(rb"S\s*(\d+)G\s*(\d+)D\s*(\d+)P\s*(\d+)\s*", lines[-1][:72])
    actual = tuple(len(g) for g in m.groups())
    if counts is None or tuple(int(c) for c in counts.groups()) != actual or actual[2] % 2:
        raise InvalidInput(
            f"the IGES file is truncated or damaged: its T record does not match the {actual} S/G/D/P records",
            code="bad_file",
        )


@occt_door
def read_step(data: bytes) -> list[ImportedFace]:
    """The faces of a STEP file as B-spline patches.

    Args:
        data: the file's bytes.

    Returns:
        One ImportedFace per face, in OCCT's exploration order.

    Raises:
        InvalidInput: ``code="bad_file"`` when OCCT cannot read the bytes, records a syntax failure
            (an entity it could not parse), finds nothing to transfer or no face; other codes when a surface
            breaks one of surfbridge's rules.
        KernelError: a face's surface could not be converted to a B-spline.
    """
    raw = _check_input(data, "STEP")
    return _faces(_read_xs(STEPControl_Reader(), raw, "input.step", "STEP"), "STEP")


@occt_door
def read_iges(data: bytes) -> list[ImportedFace]:
    """The faces of an IGES file as B-spline patches (B-spline continuity left as written).

    The fixed-format layout is checked before OCCT parses the bytes (its parser crashes on some
    truncated files); damaged input OCCT does not recognise can still crash it: run untrusted files
    where a crash can be survived.

    Args:
        data: the file's bytes.

    Raises:
        InvalidInput: ``code="bad_file"`` for a broken layout, unreadable input, load failures or no
            face (see ``read_step``).
        KernelError: a face's surface could not be converted to a B-spline.
    """
    raw = _check_input(data, "IGES")
    _check_iges_layout(raw)
    reader = IGESControl_Reader()  # initialises the IGES parameters set next
    # OCCT's default (1) splits or reapproximates C0 B-splines on reading: keep them as written.
    _compat.set_static_int("read.iges.bspline.continuity", 0)
    return _faces(_read_xs(reader, raw, "input.igs", "IGES", stream=False), "IGES")


@occt_door
def read_brep(data: bytes) -> list[ImportedFace]:
    """The faces of an OCCT BREP file as B-spline patches.

    Args:
        data: the file's bytes.

    Raises:
        InvalidInput: ``code="bad_file"`` for unreadable input or no face.
        KernelError: a face's surface could not be converted to a B-spline.
    """
    return _faces(brep_shape(_check_input(data, "BREP")), "BREP")


def brep_shape(raw: bytes) -> TopoDS_Shape:
    """The shape of OCCT BREP bytes.

    Raises:
        InvalidInput: ``bad_file`` when OCCT cannot read them or reads a null shape.
    """
    with _compat.quiet():
        try:
            shape = _compat.read_brep_stream(raw)
        except Exception as exc:
            if code_for(type(exc)) is None:
                raise
            raise InvalidInput(f"OCCT could not read the BREP file: {exc}", code="bad_file") from exc
    if shape.IsNull():
        raise InvalidInput("OCCT could not read the BREP file", code="bad_file")
    return shape  # type: ignore[no-any-return]


def _faces(shape: TopoDS_Shape, what: str) -> list[ImportedFace]:
    out: list[ImportedFace] = []
    exp = TopExp_Explorer(shape, TopAbs_FACE)
    while exp.More():
        out.append(_import_face(_compat.as_face(exp.Current())))
        exp.Next()
    if not out:
        raise InvalidInput(f"the {what} file holds no face", code="bad_file")
    return out


def _import_face(face: TopoDS_Face) -> ImportedFace:
    surface: Geom_Surface = _compat.face_surface(face)
    source = str(surface.DynamicType().Name())
    if isinstance(surface, Geom_BSplineSurface):
        return ImportedFace(from_geom(surface), False, source)
    attempts: list[Callable[[], Geom_BSplineSurface]] = [
        lambda: _compat.surface_to_bspline(_bounded(surface, face)),
        lambda: _nurbs_convert(face),
    ]
    failure: Exception | None = None
    for attempt in attempts:
        try:
            bs = attempt()
        except SurfbridgeError:
            raise
        except Exception as exc:
            if code_for(type(exc)) is None:
                raise
            failure = exc
            continue
        return ImportedFace(from_geom(bs), True, source)
    raise KernelError(
        f"could not convert a {source} face to a B-spline surface ({type(failure).__name__}: {failure})",
        code="conversion_failed",
    ) from failure


def _bounded(surface: Geom_Surface, face: TopoDS_Face) -> Geom_Surface:
    """The surface itself when bounded (Bézier, trimmed ...), else trimmed to the face's UV box."""
    if isinstance(surface, Geom_BoundedSurface):
        return surface
    u0, u1, v0, v1 = _compat.face_uv_bounds(face)
    return Geom_RectangularTrimmedSurface(surface, u0, u1, v0, v1)


def _nurbs_convert(face: TopoDS_Face) -> Geom_BSplineSurface:
    conv = BRepBuilderAPI_NurbsConvert(face, True)
    exp = TopExp_Explorer(conv.Shape(), TopAbs_FACE)
    if exp.More():
        surf = _compat.face_surface(_compat.as_face(exp.Current()))
        if isinstance(surf, Geom_BSplineSurface):
            return surf
    raise KernelError("BRepBuilderAPI_NurbsConvert gave no B-spline face", code="conversion_failed")
