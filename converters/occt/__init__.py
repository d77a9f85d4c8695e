"""The door to OCCT: the only package of surfbridge that imports OCP, build123d or cadquery.

Everything here takes or returns the numpy value type ``converters.bspline.BSplineSurface``; OCCT
exceptions leave as ``converters.errors.KernelError`` (see ``_errors.OCCT_CODES``). It runs on both
OCP lines (7.9 with cadquery 2.x / build123d 0.12, 8.0 with build123d 0.13); their differences live
in ``_compat``.
"""

from __future__ import annotations

from ._compat import occt_version
from .curves import (
    evaluate_curve,
    evaluate_iso_curve,
    iso_curve,
    make_edges,
    read_curves_iges,
    read_curves_step,
    write_curves_iges,
    write_curves_step,
)
from .exchange import ImportedFace, read_brep, read_iges, read_step, write_brep, write_iges, write_step
from .geom import evaluate, from_geom, increase_degree, insert_knots, normals, segment, to_geom
from .meshing import mesh, mesh_bytes
from .models import BuiltBody, BuiltModel, ImportedFaceInfo, ImportedModel, model_shape, read_model, write_model
from .oracles import oracle
from .shapes import make_face, make_shape, make_solid, to_build123d, to_cadquery

__all__ = [
    "occt_version",
    "to_geom",
    "from_geom",
    "evaluate",
    "normals",
    "make_face",
    "make_shape",
    "make_solid",
    "write_step",
    "read_step",
    "write_iges",
    "read_iges",
    "write_brep",
    "read_brep",
    "ImportedFace",
    "mesh",
    "mesh_bytes",
    "increase_degree",
    "insert_knots",
    "segment",
    "to_build123d",
    "to_cadquery",
    "oracle",
    "iso_curve",
    "evaluate_iso_curve",
    "evaluate_curve",
    "make_edges",
    "write_curves_step",
    "write_curves_iges",
    "read_curves_step",
    "read_curves_iges",
    "read_model",
    "ImportedModel",
    "ImportedFaceInfo",
    "model_shape",
    "write_model",
    "BuiltModel",
    "BuiltBody",
]
