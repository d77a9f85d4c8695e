"""The one mesh type: ``trimesh.Trimesh``, with the mesher's unit vertex normals, uvs and certificate.

Every mesher returns a ``trimesh.Trimesh`` made by ``make_mesh``: ``process=False`` (vertices and faces
exactly as meshed, nothing merged or reordered), ``vertex_normals`` the mesher's unit surface normals
(trimesh keeps them in its cache for as long as the vertices and faces are unchanged, and writes them
to GLB, OBJ and PLY), the vertex parameters as ``visual.uv`` (a ``TextureVisuals``) where they are
known, and ``metadata``:

- ``mesher``: ``"native"`` (``mesher.mesh_patches``), ``"native-trimmed"`` (a model face of
  ``trimmed.mesh_model``) or ``"brepmesh"`` (``occt.mesh``, ``occt.model_face_meshes``);
- ``bound``: the certified two-sided deviation (None for BRepMesh, which states none);
- ``linear_deflection``, and ``angular_deflection`` / ``relative`` for BRepMesh;
- ``face_index``: (m,) int64, the patch (native), the shape's face in exploration order (BRepMesh) or
  the model face (trimmed) each triangle belongs to;
- the mesher's own extras: ``pieces`` and ``corner_uv`` (native), ``body``, ``face`` and ``vertex_id``
  (model faces).

``mesh_file`` writes such a mesh as STL (the true triangle normals), OBJ (``v``, ``vn``, ``vt``, faces
``f v/vt/vn``), GLB (``POSITION``, ``NORMAL``, ``TEXCOORD_0``) or PLY (``x y z nx ny nz s t``), in memory,
the same bytes for the same mesh. Formats store float32 (GLB, PLY positions and normals) or 8 decimals
(OBJ); PLY's ``s t`` are float64. glTF puts the texture origin at the top left: ``TEXCOORD_0`` holds
``(u, 1 - v)`` and trimesh reads it back as ``(u, v)``.
"""

from __future__ import annotations

import io
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from trimesh import Trimesh as Trimesh  # re-exported for the meshers' annotations

__all__ = ["MESHERS", "MESH_FORMATS", "READ_FORMATS", "make_mesh", "mesh_file", "vertex_uv", "read_mesh_arrays"]

#: the values of ``metadata["mesher"]``.
MESHERS = ("native", "native-trimmed", "brepmesh")
#: the mesh file formats ``mesh_file`` writes.
MESH_FORMATS = ("stl", "obj", "glb", "ply")
#: the mesh file formats ``read_mesh_arrays`` reads (an artifact of ``/v1/compare``).
READ_FORMATS = ("stl", "obj", "ply")


def make_mesh(
    vertices: np.ndarray,
    faces: np.ndarray,
    normals: np.ndarray | None,
    uv: np.ndarray | None = None,
    material: Any = None,
    **metadata: Any,
) -> Trimesh:
    """A ``trimesh.Trimesh`` holding exactly these arrays (``process=False``).

    Args:
        vertices: (n, 3) positions.
        faces: (m, 3) vertex indices, counter-clockwise seen from the outside.
        normals: (n, 3) unit vertex normals (the surface's), or None to leave them to trimesh.
        uv: (n, 2) vertex parameters, or None.
        material: a trimesh material (a model face's color), or None.
        **metadata: ``mesher``, ``bound``, ``linear_deflection``, ``face_index`` and the mesher's extras
            (module docstring); arrays are stored read-only.

    Returns:
        The mesh; ``vertex_normals`` is ``normals`` (float64, the same values).
    """
    import trimesh  # heavy: loaded on the first mesh
    from trimesh.visual.material import PBRMaterial
    from trimesh.visual.texture import TextureVisuals

    v = np.ascontiguousarray(vertices, dtype=np.float64).reshape(-1, 3)
    f = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
    meta: dict[str, Any] = {}
    for key, value in metadata.items():
        if isinstance(value, np.ndarray):
            value = np.array(value)
            value.setflags(write=False)
        meta[key] = value
    visual = None
    if uv is not None or material is not None:
        # a material of its own even when plain: without one, trimesh would write a default texture image
        visual = TextureVisuals(
            uv=None if uv is None else np.array(uv, dtype=np.float64).reshape(-1, 2),
            material=PBRMaterial() if material is None else material,
        )
    nrm = None
    if normals is not None:
        nrm = np.array(normals, dtype=np.float64).reshape(-1, 3)
        if nrm.shape != v.shape:
            raise ValueError(f"normals have shape {nrm.shape}, the vertices {v.shape}")
    return trimesh.Trimesh(
        vertices=v, faces=f, vertex_normals=nrm, process=False, validate=False, visual=visual, metadata=meta
    )


def vertex_uv(tm: Trimesh) -> np.ndarray | None:
    """The (n, 2) vertex parameters of a mesh (``visual.uv``), or None when it has none."""
    uv = getattr(tm.visual, "uv", None)
    return None if uv is None else np.asarray(uv)


def _has_normals(tm: Trimesh) -> bool:
    return "vertex_normals" in tm._cache  # the mesher's, not ones trimesh would compute from the faces


def mesh_file(tm: Trimesh, fmt: str) -> bytes:
    """``tm`` as file bytes (module docstring): binary STL, OBJ, binary GLB or binary PLY.

    Args:
        tm: the mesh (``make_mesh``).
        fmt: ``"stl"``, ``"obj"``, ``"glb"`` or ``"ply"``.

    Raises:
        ValueError: an unknown format.
    """
    if fmt not in MESH_FORMATS:
        raise ValueError(f"format must be one of {list(MESH_FORMATS)}, got {fmt!r}")
    normals = _has_normals(tm)
    # the file carries the geometry alone: trimesh would write the metadata (face_index, corner_uv, ...)
    # into GLB's extras
    tm = make_mesh(
        tm.vertices,
        tm.faces,
        tm.vertex_normals if normals else None,
        vertex_uv(tm),
        getattr(tm.visual, "material", None),
    )
    if fmt == "obj":
        out: Any = tm.export(file_type="obj", include_normals=normals, include_texture=True)
        # a bare OBJ: no material file travels with the bytes, so no mtllib / usemtl line names one
        text = out if isinstance(out, str) else bytes(out).decode("utf-8")
        return "".join(
            line for line in text.splitlines(keepends=True) if not line.startswith(("mtllib ", "usemtl "))
        ).encode("utf-8")
    if fmt == "ply":
        out = tm.export(file_type="ply", vertex_normal=normals)
    elif fmt == "glb":
        out = tm.export(file_type="glb", include_normals=normals)
    else:
        out = tm.export(file_type="stl")
    if isinstance(out, str):  # pragma: no cover - text exports handled above
        return out.encode("utf-8")
    if isinstance(out, io.BytesIO):  # pragma: no cover - older trimesh
        return out.getvalue()
    return bytes(out)


def read_mesh_arrays(data: bytes, fmt: str) -> tuple[np.ndarray, np.ndarray]:
    """The vertices ((n, 3) float64) and triangles ((m, 3) int64) of an STL, OBJ or PLY file written by any
    system, read by trimesh without processing (nothing merged, reordered or dropped), and checked: at least
    one triangle, finite vertices within the coordinate limit, every index a vertex.

    Raises:
        InvalidInput: naming ``file``: ``bad_file`` (unreadable as that format, no triangle, an index out of
            range), ``not_finite``, ``coordinate_too_large``.
    """
    import trimesh

    from ..core import limits
    from ..core.errors import InvalidInput

    try:
        mesh = trimesh.load(io.BytesIO(data), file_type=fmt, process=False, force="mesh")
    except Exception as exc:  # noqa: BLE001 - trimesh raises many kinds on malformed files
        raise InvalidInput(
            f"the upload is not a readable {fmt.upper()} mesh ({type(exc).__name__})", code="bad_file", field=("file",)
        ) from exc
    vertices = np.asarray(getattr(mesh, "vertices", np.zeros((0, 3))), dtype=np.float64).reshape(-1, 3)
    faces = np.asarray(getattr(mesh, "faces", np.zeros((0, 3))), dtype=np.int64).reshape(-1, 3)
    if vertices.size == 0 or faces.size == 0:
        raise InvalidInput(f"the {fmt.upper()} file holds no triangle", code="bad_file", field=("file",))
    if not np.all(np.isfinite(vertices)):
        raise InvalidInput("the mesh has non-finite vertex coordinates", code="not_finite", field=("file",))
    if np.abs(vertices).max() > limits.MAX_COORDINATE:
        raise InvalidInput(
            f"vertex coordinates must be <= {limits.MAX_COORDINATE:g} in magnitude",
            code="coordinate_too_large",
            field=("file",),
        )
    if faces.min() < 0 or faces.max() >= vertices.shape[0]:
        raise InvalidInput(
            f"a triangle refers to a vertex outside 0..{vertices.shape[0] - 1}", code="bad_file", field=("file",)
        )
    return vertices, faces
