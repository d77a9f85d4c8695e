"""Whole parts and assemblies through OCCT: exchange files to ``Model`` and back (design.md, "Models").

``read_model(data, fmt)`` reads STEP, IGES or BREP into a ``converters.core.model.Model``
(``model_read``); ``model_shape(model, tolerance)`` builds it in OCCT and ``write_model`` writes it
as STEP, IGES or BREP (``model_write``); ``occt.mesh(built.shape, ...)`` meshes the built shape
(BRepMesh honours the faces' loops: no triangle falls in a hole).

The conventions both directions share, so that ``read_model(write_model(m))`` gives ``m`` back
(bodies, faces, holes, kinds, names, colors, placements, areas and volumes):

- **Bodies.** One per solid (``solid``), per free shell of two or more faces (``shell``), and one for
  the loose faces of a part (``faces``). STEP writes loose faces as one-face open shells, so a free
  shell of one face reads as a loose face, and a ``shell`` body of one face comes back as ``faces``.
- **Placements.** A body's ``placement`` is where its solid or shell sits in the file: the assembly
  instances' locations times the shape's own (4 x 4, row-major; None for the identity); its faces are
  in the body's own coordinates. Every placed instance of a part is its own body, and instances share
  their ``Face`` objects; ``model_shape`` builds such bodies once and places them (the shape keeps the
  instancing), and STEP writes them as one part with several instances.
- **Names.** ``Model.name`` is the root product's name (STEP: the assembly ``write_model`` puts every
  body under); ``Body.name`` the part's product name (a named solid inside a multi-body part: the
  solid's name); ``Face.name`` the face's name in the file. A part that is a single loose face (IGES
  free surfaces) gives its name and color to the face, and such parts share one ``faces`` body.
- **Colors.** sRGB in 0..1, as STEP's ``COLOUR_RGB`` holds them (OCCT keeps colors as 32-bit floats:
  they come back within ~1e-7). A body's color is its surface color (or its instance's); a face's its
  own. STEP keeps no color on a compound of faces: ``write_model`` writes a ``faces`` body's color on
  each face that has none, and ``read_model`` moves a color that two or more loose faces all share to
  the body (a one-face ``faces`` body's color comes back on its face).
- **Tolerances.** OCCT's pcurves meet, and stay in their surface's domain, only within the file's
  tolerances; reading closes those gaps and extends surfaces exactly where the tolerances allow (see
  ``model_read``) and reports it in ``warnings``. ``ImportedModel.tolerance`` is the sewing tolerance
  that rebuilds the file's solids: ``model_shape(imported.model, imported.tolerance)``.
"""

from __future__ import annotations

from .model_read import READ_FORMATS, ImportedFaceInfo, ImportedModel, read_model
from .model_write import (
    SEWING_TOLERANCE,
    WRITE_FORMATS,
    BuiltBody,
    BuiltModel,
    model_shape,
    shape_figures,
    write_model,
)

__all__ = [
    "READ_FORMATS",
    "WRITE_FORMATS",
    "SEWING_TOLERANCE",
    "ImportedFaceInfo",
    "ImportedModel",
    "BuiltBody",
    "BuiltModel",
    "read_model",
    "model_shape",
    "shape_figures",
    "write_model",
]
