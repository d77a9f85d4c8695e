"""A B-rep artifact (STEP, IGES, BREP) for ``converters.ops.compare``: its faces read by OCCT, as trimmed faces.

The file is read by the importer (``model_read.read_model``: STEPControl / IGESControl / BRepTools through
XCAF, every face's surface as an exact B-spline, converted by ``BRepBuilderAPI_NurbsConvert`` when it was not
one, which is exact except for offset surfaces, and its wires as loops of pcurves in the surface's own (u, v)).
The comparison then samples each face on a grid of those parameters inside its loops (and along its loops),
and measures distances to the faces by global projection with the trim test, so that both directions treat
the artifact's trimming exactly as the definition's.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from typing import Any

from ..ops.compare import TrimmedFace, TrimmedFaces, _trimmed
from .model_read import read_model

__all__ = ["BrepArtifact", "read_artifact"]


@dataclass(frozen=True)
class BrepArtifact:
    """A B-rep file as a distance target: ``faces`` (named ``artifact.bodies.<b>.faces.<f>``) and ``info``
    (format, bodies, faces, source surface types, converted and failed faces, OCCT's warnings, tolerance)."""

    faces: TrimmedFaces
    info: dict[str, Any]


def read_artifact(data: bytes, fmt: str) -> BrepArtifact:
    """Read a STEP, IGES or BREP file (already layout-checked by ``service.uploads``) as trimmed faces.

    Raises:
        InvalidInput: ``bad_file`` when OCCT reads no face (``read_model``'s refusals).
    """
    imported = read_model(data, fmt)
    model = imported.model
    faces: list[TrimmedFace] = []
    for b, f, face in model.faces():
        faces.append(_trimmed(f"artifact.bodies.{b}.faces.{f}", face, model.bodies[b].placement))
    types = Counter(info.source_type for info in imported.faces)
    approximated = [
        f"artifact.bodies.{info.body}.faces.{info.face}"
        for info in imported.faces
        if info.converted and "Offset" in info.source_type
    ]
    info = {
        "format": fmt,
        "kind": "brep",
        "bodies": len(model.bodies),
        "faces": len(faces),
        "source_types": dict(sorted(types.items())),
        "converted_faces": sum(1 for i in imported.faces if i.converted),
        "approximated_faces": approximated,
        "failed_faces": list(imported.failed_faces),
        "warnings": list(imported.warnings)[:50],
        "tolerance": float(imported.tolerance),
    }
    return BrepArtifact(TrimmedFaces(tuple(faces)), info)
