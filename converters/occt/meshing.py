"""Triangle meshes of shapes by OCCT's BRepMesh, and their STL / OBJ / GLB / PLY bytes (via trimesh).

Meshes are ``trimesh.Trimesh`` (``meshing.mesh.make_mesh``): BRepMesh's nodes and triangles, the
surface's unit normals at the nodes (du x dv of the face's surface at each node's (u, v) by
``BRepGProp_Face.Normal``, in float64, reversed on reversed faces; at degenerate points, poles, OCCT's own
``BRepLib_ToolTriangulatedShape.ComputeNormals``, the triangles' normals there, stored in float32),
the nodes' (u, v) as ``visual.uv``, and ``metadata`` ``mesher`` ``"brepmesh"``, ``bound`` None,
``linear_deflection``, ``angular_deflection``, ``relative`` and ``face_index``.

Models: ``model_face_meshes`` gives BRepMesh's mesh of each model face (body, face in model order);
``model_mesh_bytes`` writes any per-face meshes (native or BRepMesh) as one GLB scene (a node per body,
a child mesh node per face named ``model.bodies.<b>.faces.<f>``) or as one STL / OBJ / PLY.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

import numpy as np
from OCP.BRepBuilderAPI import BRepBuilderAPI_Copy
from OCP.BRepGProp import BRepGProp_Face
from OCP.BRepLib import BRepLib_ToolTriangulatedShape
from OCP.BRepMesh import BRepMesh_IncrementalMesh
from OCP.gp import gp_Pnt, gp_Vec
from OCP.TopAbs import TopAbs_FACE, TopAbs_REVERSED
from OCP.TopExp import TopExp_Explorer

from ..core.errors import InvalidInput, KernelError
from ..meshing.mesh import make_mesh, mesh_file, vertex_uv
from . import _compat
from ._errors import occt_door
from .shapes import as_shape

if TYPE_CHECKING:
    from ..meshing.mesh import Trimesh

__all__ = [
    "MESH_FORMATS",
    "MIN_ANGULAR_DEFLECTION",
    "mesh",
    "mesh_bytes",
    "model_face_meshes",
    "model_mesh_bytes",
    "face_node_name",
]

#: ``mesh_bytes`` format -> trimesh ``file_type``.
MESH_FORMATS = {"stl": "stl", "obj": "obj", "glb": "glb", "ply": "ply"}
#: BRepMesh hangs at an angular deflection of 1e-3 rad or less (measured, see occt-notes.md).
MIN_ANGULAR_DEFLECTION = 1e-3
#: a node whose |du x dv| is below this x the face's median is a degenerate point (a pole).
_DEGENERATE_NORMAL = 1e-8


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
def mesh(shape: Any, linear_deflection: float, angular_deflection: float, relative: bool = False) -> Trimesh:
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
        The mesh (module docstring); each face of the shape keeps its own vertices (no welding across
        edges), face locations applied; ``faces`` counter-clockwise seen from outside (along du x dv for
        a forward face, against it for a reversed one); ``visual.uv`` the nodes' surface parameters
        (absent when a face has none); ``metadata["face_index"]`` the shape's face (exploration order)
        of each triangle.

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
    compute_normals = _compat.static(BRepLib_ToolTriangulatedShape, "ComputeNormals")
    verts: list[np.ndarray] = []
    nrms: list[np.ndarray] = []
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
        reversed_ = face.Orientation() == TopAbs_REVERSED
        pts = np.empty((n, 3))
        for i in range(n):
            p = tri.Node(i + 1).Transformed(trsf)
            pts[i] = (p.X(), p.Y(), p.Z())
        nrm = np.zeros((n, 3))
        if tri.HasUVNodes():
            uv = np.empty((n, 2))
            # du x dv of the face's surface at each node, in float64 (the face's location applied and its
            # orientation: reversed on a reversed face)
            surface, at, du_dv = BRepGProp_Face(face), gp_Pnt(), gp_Vec()
            for i in range(n):
                w = tri.UVNode(i + 1)
                uv[i] = (w.X(), w.Y())
                surface.Normal(uv[i, 0], uv[i, 1], at, du_dv)
                nrm[i] = (du_dv.X(), du_dv.Y(), du_dv.Z())
            uvs.append(uv)
        else:
            has_uv = False
        ln = np.linalg.norm(nrm, axis=1)
        bad = ~(ln > _DEGENERATE_NORMAL * max(float(np.median(ln)), 1e-300))
        if bad.any():  # a pole, or no UV nodes: OCCT's normals there (the triangles' where the surface's vanishes)
            if not tri.HasNormals():
                compute_normals(face, tri)  # on the copy's triangulation; stored in float32
            for j in np.flatnonzero(bad):
                q = tri.Normal(int(j) + 1).Transformed(trsf)
                nrm[j] = (-1.0 if reversed_ else 1.0) * np.array([q.X(), q.Y(), q.Z()])
            ln = np.linalg.norm(nrm, axis=1)
        t = np.array([tri.Triangle(k + 1).Get() for k in range(m)], dtype=np.int64).reshape(m, 3) - 1
        if reversed_:
            t = t[:, [0, 2, 1]]
        verts.append(pts)
        nrms.append(nrm / np.where(ln > 0, ln, 1.0)[:, None])
        tris.append(t + offset)
        owner.append(np.full(m, index, dtype=np.int64))
        offset += n
        index += 1
        exp.Next()
    if not tris:
        raise KernelError("the mesh has no triangles", code="mesh_empty")
    return make_mesh(
        np.concatenate(verts),
        np.concatenate(tris),
        np.concatenate(nrms),
        np.concatenate(uvs) if has_uv else None,
        mesher="brepmesh",
        bound=None,
        linear_deflection=lin,
        angular_deflection=ang,
        relative=bool(relative),
        face_index=np.concatenate(owner),
    )


def _check_format(fmt: str) -> None:
    if fmt not in MESH_FORMATS:
        raise InvalidInput(
            f"format must be one of {sorted(MESH_FORMATS)}, got {fmt!r}", code="bad_format", field=("fmt",)
        )


def mesh_bytes(mesh: Trimesh, fmt: str) -> bytes:
    """A mesh file: binary STL, OBJ, binary GLB or binary PLY (``meshing.mesh.mesh_file``: with the vertex
    normals in GLB, OBJ and PLY and the uvs in GLB, OBJ and PLY; written by trimesh, in memory).

    Args:
        mesh: the mesh (any mesher's).
        fmt: ``"stl"``, ``"obj"``, ``"glb"`` or ``"ply"``.

    Raises:
        InvalidInput: unknown format, or an empty mesh.
    """
    _check_format(fmt)
    if mesh.faces.shape[0] == 0:
        raise InvalidInput("the mesh has no triangles", code="empty_mesh")
    return mesh_file(mesh, MESH_FORMATS[fmt])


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


def _face_mesh(
    b: int, f: int, pieces: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]], meta: dict[str, Any]
) -> Trimesh:
    """One model face's BRepMesh mesh from its pieces (vertices, triangles, normals, uv or None)."""
    offs = np.cumsum([0] + [v.shape[0] for v, _, _, _ in pieces])
    faces = np.concatenate([t + o for (_, t, _, _), o in zip(pieces, offs[:-1], strict=True)])
    uvs = [uv for _, _, _, uv in pieces]
    return make_mesh(
        np.concatenate([v for v, _, _, _ in pieces]),
        faces,
        np.concatenate([n for _, _, n, _ in pieces]),
        None if any(uv is None for uv in uvs) else np.concatenate([uv for uv in uvs if uv is not None]),
        **{**meta, "body": b, "face": f, "face_index": np.full(faces.shape[0], f, dtype=np.int64)},
    )


@occt_door
def model_face_meshes(
    built: Any,
    linear_deflection: float,
    angular_deflection: float,
    relative: bool = False,
    only: set[tuple[int, int]] | None = None,
) -> list[Trimesh]:
    """BRepMesh's mesh of a built model (``model_shape``), one mesh per model face in model order.

    Args:
        built: the ``BuiltModel``.
        only: mesh just these (body, face) pairs, each face alone (the native mesher's fallbacks);
            None meshes the whole shape at once (shared edges meshed once, so faces meet).

    Returns:
        Per face, ``mesh``'s vertices, triangles, normals and uvs of that face (in the model's
        coordinates), ``metadata`` as ``mesh``'s with ``body`` and ``face``, and ``face_index`` the face.

    Raises:
        InvalidInput, KernelError: as ``mesh``.
    """
    parts: dict[tuple[int, int], list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]]] = {}
    meta: dict[str, Any] = {}
    if only is not None:
        for b, bb in enumerate(built.bodies):
            for topo, f in zip(bb.faces, bb.face_of, strict=True):
                if (b, f) in only:
                    m = mesh(topo.Moved(bb.location), linear_deflection, angular_deflection, relative)
                    meta = {k: v for k, v in m.metadata.items() if k != "face_index"}
                    uv = vertex_uv(m)
                    parts.setdefault((b, f), []).append(
                        (np.array(m.vertices), np.array(m.faces), np.array(m.vertex_normals), uv)
                    )
    else:
        m = mesh(built.shape, linear_deflection, angular_deflection, relative)
        meta = {k: v for k, v in m.metadata.items() if k != "face_index"}
        owner: list[tuple[int, int]] = []
        for b, bb in enumerate(built.bodies):
            for e in _explore_faces(bb.shape):
                k = next((i for i, topo in enumerate(bb.faces) if e.IsPartner(topo)), None)
                owner.append((b, bb.face_of[k] if k is not None else -1))
        face_index = m.metadata["face_index"]
        if len(owner) != int(face_index.max()) + 1:
            raise KernelError("the mesh's faces do not match the model's", code="mesh_failed")
        all_uv = vertex_uv(m)
        all_n = np.asarray(m.vertex_normals)
        for k, (b, f) in enumerate(owner):
            sel = np.flatnonzero(face_index == k)
            if f < 0 or sel.size == 0:
                continue
            tri = np.array(m.faces[sel])
            used, inv = np.unique(tri, return_inverse=True)
            parts.setdefault((b, f), []).append(
                (
                    np.array(m.vertices[used]),
                    inv.reshape(-1, 3),
                    all_n[used],
                    None if all_uv is None else all_uv[used],
                )
            )
    return [_face_mesh(b, f, pieces, meta) for (b, f), pieces in sorted(parts.items())]


def model_mesh_bytes(model: Any, parts: list[Trimesh], fmt: str, merged: Trimesh | None = None) -> bytes:
    """A model's per-face meshes (``metadata`` ``body`` and ``face``) as a file.

    GLB: a scene, one node per body (named by the body's name or ``body.<b>``) with one child mesh node
    per face named ``face_node_name(b, f)``, extras ``{"body", "face", "name"}``, the face's or else the
    body's color as material, and each face's vertex normals and uvs. OBJ and PLY: one mesh, the faces
    side by side, each with its own vertices (so each vertex carries its face's normal and its face's
    parameters; the vertices of a shared edge are at the same positions in both faces). STL: ``merged``
    (the faces welded by the caller) when given, else the faces side by side.

    Raises:
        InvalidInput: unknown format, or no triangles.
    """
    import trimesh
    from trimesh.visual.material import PBRMaterial

    _check_format(fmt)
    if not parts or sum(p.faces.shape[0] for p in parts) == 0:
        raise InvalidInput("the mesh has no triangles", code="empty_mesh")
    if fmt != "glb":
        if merged is not None and fmt == "stl":
            return mesh_file(merged, "stl")
        offs = np.cumsum([0] + [p.vertices.shape[0] for p in parts])
        uvs = [vertex_uv(p) for p in parts]
        side = make_mesh(
            np.concatenate([p.vertices for p in parts]),
            np.concatenate([np.asarray(p.faces) + o for p, o in zip(parts, offs[:-1], strict=True)]),
            np.concatenate([p.vertex_normals for p in parts]),
            None if any(uv is None for uv in uvs) else np.concatenate([uv for uv in uvs if uv is not None]),
        )
        return mesh_file(side, MESH_FORMATS[fmt])
    scene = trimesh.Scene(base_frame="world")
    body_nodes: dict[int, str] = {}
    for p in parts:
        b, f = int(p.metadata["body"]), int(p.metadata["face"])
        body = model.bodies[b]
        if b not in body_nodes:
            name = body.name or f"body.{b}"
            while name in body_nodes.values() or name == "world":
                name += "_"
            body_nodes[b] = name
            scene.graph.update(frame_from="world", frame_to=name, metadata={"body": b, "name": body.name})
        face = body.faces[f]
        color = face.color if face.color is not None else body.color
        material = None if color is None else PBRMaterial(baseColorFactor=[*color, 1.0])
        tm = make_mesh(p.vertices, p.faces, p.vertex_normals, vertex_uv(p), material)
        node = face_node_name(b, f)
        scene.geometry[node] = tm
        scene.graph.update(
            frame_from=body_nodes[b],
            frame_to=node,
            geometry=node,
            metadata={"body": b, "face": f, "name": face.name},
        )
    return bytes(scene.export(file_type="glb", include_normals=True))
