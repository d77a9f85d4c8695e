"""Triangle meshes of shapes by OCCT's BRepMesh, and their STL / OBJ / GLB / PLY bytes (via trimesh).

Models: ``model_face_meshes`` gives BRepMesh's triangles per model face (body, face in model order);
``model_mesh_bytes`` writes any per-face meshes (native or BRepMesh) as one GLB scene (a node per body,
a child mesh node per face named ``model.bodies.<b>.faces.<f>``) or as one merged STL / OBJ / PLY.
"""

from __future__ import annotations

import io
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from OCP.BRepBuilderAPI import BRepBuilderAPI_Copy
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer

from ..core.errors import InvalidInput, KernelError
from ..core.validate import read_only
from . import _compat
from ._errors import occt_door
from .shapes import as_shape

__all__ = [
    "Mesh",
    "MESH_FORMATS",
    "MIN_ANGULAR_DEFLECTION",
    "mesh",
    "mesh_bytes",
    "FacePart",
    "model_face_meshes",
    "model_mesh_bytes",
    "face_node_name",
]

#: ``mesh_bytes`` format -> trimesh ``file_type``.
MESH_FORMATS = {"stl": "stl", "obj": "obj", "glb": "glb", "ply": "ply"}
#: BRepMesh hangs at an angular deflection of 1e-3 rad or less (measured, see occt-notes.md).
MIN_ANGULAR_DEFLECTION = 1e-3


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh; each face of the shape keeps its own vertices (no welding across edges).

    Attributes:
        vertices: (n, 3) float64 positions (face locations applied).
        triangles: (m, 3) int64 vertex indices, counter-clockwise seen from outside: along du x dv
            for a forward face, against it for a reversed one.
        uv: (n, 2) surface parameters of each vertex, or None when the mesher gave none.
        face_index: (m,) index of the shape's face each triangle belongs to (exploration order).
    """

    vertices: np.ndarray
    triangles: np.ndarray
    uv: np.ndarray | None = None
    face_index: np.ndarray | None = field(default=None)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "vertices", read_only(np.asarray(self.vertices, dtype=np.float64).reshape(-1, 3)))
        set_(self, "triangles", read_only(np.asarray(self.triangles, dtype=np.int64).reshape(-1, 3)))
        if self.uv is not None:
            set_(self, "uv", read_only(np.asarray(self.uv, dtype=np.float64).reshape(-1, 2)))
        if self.face_index is not None:
            set_(self, "face_index", read_only(np.asarray(self.face_index, dtype=np.int64).ravel()))


def _check_deflection(value: Any, name: str, minimum: float) -> float:
    try:
        x = float(value)
    except (TypeError, ValueError) as exc:
        raise InvalidInput(f"{name} must be a number", code="bad_type", field=(name,)) from exc
    if not math.isfinite(x) or x <= minimum:
        raise InvalidInput(
            f"{name} must be finite and > {minimum:g}, got {value!r}", code="bad_deflection", field=(name,)
        )
    return x


@occt_door
def mesh(shape: Any, linear_deflection: float, angular_deflection: float, relative: bool = False) -> Mesh:
    """Triangulate with ``BRepMesh_IncrementalMesh`` (on a copy: the caller's shape is not modified).

    The caller bounds the deflections against the model's size and a triangle budget; this function
    only refuses values OCCT cannot survive (non-finite or non-positive; angular <= 1e-3 hangs).

    Args:
        shape: a TopoDS_Shape, a build123d / cadquery shape, or B-spline patches.
        linear_deflection: maximum chord deviation (model units, or a fraction of each edge's size
            when ``relative``).
        angular_deflection: maximum angle between adjacent triangles' normals, radians.
        relative: OCCT's relative-deflection mode.

    Returns:
        The mesh, with uv and face_index.

    Raises:
        InvalidInput: bad deflection values or not a shape.
        KernelError: a face got no triangulation, or no triangle at all was produced.
    """
    lin = _check_deflection(linear_deflection, "linear_deflection", 0.0)
    ang = _check_deflection(angular_deflection, "angular_deflection", MIN_ANGULAR_DEFLECTION)
    work = BRepBuilderAPI_Copy(as_shape(shape), True, False).Shape()
    mesher = BRepMesh_IncrementalMesh(work, lin, bool(relative), ang, False)
    if not mesher.IsDone():
        raise KernelError("BRepMesh_IncrementalMesh did not finish", code="mesh_failed")
    verts: list[np.ndarray] = []
    uvs: list[np.ndarray] = []
    tris: list[np.ndarray] = []
    owner: list[np.ndarray] = []
    has_uv = True
    offset = 0
    exp = TopExp_Explorer(work, TopAbs_FACE)
    index = 0
    while exp.More():
        face = _compat.as_face(exp.Current())
        tri, loc = _compat.face_triangulation(face)
        if tri is None or tri.NbTriangles() == 0:
            raise KernelError(f"face {index} got no triangulation", code="mesh_failed")
        trsf = loc.Transformation()
        n, m = tri.NbNodes(), tri.NbTriangles()
        pts = np.empty((n, 3))
        for i in range(n):
            p = tri.Node(i + 1).Transformed(trsf)
            pts[i] = (p.X(), p.Y(), p.Z())
        if tri.HasUVNodes():
            uv = np.empty((n, 2))
            for i in range(n):
                q = tri.UVNode(i + 1)
                uv[i] = (q.X(), q.Y())
            uvs.append(uv)
        else:
            has_uv = False
        t = np.array([tri.Triangle(k + 1).Get() for k in range(m)], dtype=np.int64).reshape(m, 3) - 1
        if face.Orientation() == TopAbs_REVERSED:
            t = t[:, [0, 2, 1]]
        verts.append(pts)
        tris.append(t + offset)
        owner.append(np.full(m, index, dtype=np.int64))
        offset += n
        index += 1
        exp.Next()
    if not tris:
        raise KernelError("the mesh has no triangles", code="mesh_empty")
    return Mesh(
        np.concatenate(verts),
        np.concatenate(tris),
        np.concatenate(uvs) if has_uv else None,
        np.concatenate(owner),
    )


def mesh_bytes(mesh: Mesh, fmt: str) -> bytes:
    """A mesh file: binary STL, OBJ, binary GLB or binary PLY (written by trimesh, in memory).

    Args:
        mesh: the mesh.
        fmt: ``"stl"``, ``"obj"``, ``"glb"`` or ``"ply"``.

    Raises:
        InvalidInput: unknown format, or an empty mesh.
    """
    import trimesh  # heavy; only needed here

    if fmt not in MESH_FORMATS:
        raise InvalidInput(
            f"format must be one of {sorted(MESH_FORMATS)}, got {fmt!r}", code="bad_format", field=("fmt",)
        )
    if mesh.triangles.shape[0] == 0:
        raise InvalidInput("the mesh has no triangles", code="empty_mesh")
    tm = trimesh.Trimesh(vertices=np.array(mesh.vertices), faces=np.array(mesh.triangles), process=False)
    out = tm.export(file_type=MESH_FORMATS[fmt])
    if isinstance(out, str):
        return out.encode("utf-8")
    if isinstance(out, io.BytesIO):  # pragma: no cover - older trimesh
        return out.getvalue()
    return bytes(out)


@dataclass(frozen=True, eq=False)
class FacePart:
    """The triangles of one model face, in the model's coordinates.

    Attributes:
        body, face: the face's indices in the model.
        vertices: (n, 3); triangles (m, 3) counter-clockwise seen from outside; normals (n, 3) or None.
    """

    body: int
    face: int
    vertices: np.ndarray
    triangles: np.ndarray
    normals: np.ndarray | None = None


def face_node_name(body: int, face: int) -> str:
    """The GLB node name of a model face (the viewer picks faces by it)."""
    return f"model.bodies.{body}.faces.{face}"


def _explore_faces(shape: Any) -> list[Any]:
    out = []
    exp = TopExp_Explorer(shape, TopAbs_FACE)
    while exp.More():
        out.append(exp.Current())
        exp.Next()
    return out


@occt_door
def model_face_meshes(
    built: Any,
    linear_deflection: float,
    angular_deflection: float,
    relative: bool = False,
    only: set[tuple[int, int]] | None = None,
) -> list[FacePart]:
    """BRepMesh's triangles of a built model (``model_shape``), per model face in model order.

    Args:
        built: the ``BuiltModel``.
        only: mesh just these (body, face) pairs, each face alone (the native mesher's fallbacks);
            None meshes the whole shape at once (shared edges meshed once, so faces meet).

    Raises:
        InvalidInput, KernelError: as ``mesh``.
    """
    parts: dict[tuple[int, int], list[tuple[np.ndarray, np.ndarray]]] = {}
    if only is not None:
        for b, bb in enumerate(built.bodies):
            for topo, f in zip(bb.faces, bb.face_of, strict=True):
                if (b, f) in only:
                    m = mesh(topo.Moved(bb.location), linear_deflection, angular_deflection, relative)
                    parts.setdefault((b, f), []).append((np.array(m.vertices), np.array(m.triangles)))
    else:
        m = mesh(built.shape, linear_deflection, angular_deflection, relative)
        owner: list[tuple[int, int]] = []
        for b, bb in enumerate(built.bodies):
            for e in _explore_faces(bb.shape):
                k = next((i for i, topo in enumerate(bb.faces) if e.IsPartner(topo)), None)
                owner.append((b, bb.face_of[k] if k is not None else -1))
        assert m.face_index is not None
        if len(owner) != int(m.face_index.max()) + 1:
            raise KernelError("the mesh's faces do not match the model's", code="mesh_failed")
        for k, (b, f) in enumerate(owner):
            sel = np.flatnonzero(m.face_index == k)
            if f < 0 or sel.size == 0:
                continue
            tri = np.array(m.triangles[sel])
            used, inv = np.unique(tri, return_inverse=True)
            parts.setdefault((b, f), []).append((np.array(m.vertices[used]), inv.reshape(-1, 3)))
    out = []
    for (b, f), pieces in sorted(parts.items()):
        offs = np.cumsum([0] + [v.shape[0] for v, _ in pieces])
        out.append(
            FacePart(
                b,
                f,
                np.concatenate([v for v, _ in pieces]),
                np.concatenate([t + o for (_, t), o in zip(pieces, offs[:-1], strict=True)]),
            )
        )
    return out


def model_mesh_bytes(
    model: Any,
    parts: list[FacePart],
    fmt: str,
    merged: tuple[np.ndarray, np.ndarray, np.ndarray | None] | None = None,
) -> bytes:
    """A model's per-face meshes as a file: GLB as a scene (one node per body, named by the body's name or
    ``body.<b>``, with one child mesh node per face named ``face_node_name(b, f)``, extras
    ``{"body", "face", "name"}``, the face's or else the body's color as material, vertex normals); STL,
    OBJ and PLY as one mesh (``merged`` = (vertices, triangles, normals) when the caller welded them,
    else the faces side by side).

    Raises:
        InvalidInput: unknown format, or no triangles.
    """
    import trimesh
    from trimesh.visual.material import PBRMaterial
    from trimesh.visual.texture import TextureVisuals

    if fmt not in MESH_FORMATS:
        raise InvalidInput(
            f"format must be one of {sorted(MESH_FORMATS)}, got {fmt!r}", code="bad_format", field=("fmt",)
        )
    if not parts or sum(p.triangles.shape[0] for p in parts) == 0:
        raise InvalidInput("the mesh has no triangles", code="empty_mesh")
    if fmt != "glb":
        if merged is None:
            offs = np.cumsum([0] + [p.vertices.shape[0] for p in parts])
            verts = np.concatenate([p.vertices for p in parts])
            tris = np.concatenate([p.triangles + o for p, o in zip(parts, offs[:-1], strict=True)])
            nrm = None
        else:
            verts, tris, nrm = merged
        kw: dict[str, Any] = {} if nrm is None or fmt == "stl" else {"vertex_normals": np.array(nrm)}
        tm = trimesh.Trimesh(vertices=np.array(verts), faces=np.array(tris), process=False, **kw)
        if fmt == "obj":
            out = tm.export(file_type="obj", include_normals=True)
        elif fmt == "ply":
            out = tm.export(file_type="ply", vertex_normal=True)
        else:
            out = tm.export(file_type=MESH_FORMATS[fmt])
        return out.encode("utf-8") if isinstance(out, str) else bytes(out)
    scene = trimesh.Scene(base_frame="world")
    body_nodes: dict[int, str] = {}
    for p in parts:
        body = model.bodies[p.body]
        if p.body not in body_nodes:
            name = body.name or f"body.{p.body}"
            while name in body_nodes.values() or name == "world":
                name += "_"
            body_nodes[p.body] = name
            scene.graph.update(frame_from="world", frame_to=name, metadata={"body": p.body, "name": body.name})
        face = body.faces[p.face]
        color = face.color if face.color is not None else body.color
        kw = {} if p.normals is None else {"vertex_normals": np.array(p.normals)}
        tm = trimesh.Trimesh(vertices=np.array(p.vertices), faces=np.array(p.triangles), process=False, **kw)
        if color is not None:
            tm.visual = TextureVisuals(material=PBRMaterial(baseColorFactor=[*color, 1.0]))
        node = face_node_name(p.body, p.face)
        scene.geometry[node] = tm
        scene.graph.update(
            frame_from=body_nodes[p.body],
            frame_to=node,
            geometry=node,
            metadata={"body": p.body, "face": p.face, "name": face.name},
        )
    out = scene.export(file_type="glb", include_normals=True)
    return bytes(out)
