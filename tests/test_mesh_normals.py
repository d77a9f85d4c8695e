"""Meshes carry their normals: one type (trimesh.Trimesh) from every mesher, and GLB, PLY and OBJ files
whose vertex normals are the surface's unit normals at the vertices and whose uvs are the vertices'
parameters.

Oracles: closed forms (sphere: ±(p - c)/R; torus: (p - q)/r with q the nearest point of the core circle;
cylinder and caps of a build123d part) and the surface's own evaluator at each vertex's (u, v). The
files are read back by trimesh, and GLB's accessors also straight from the bytes.
"""

from __future__ import annotations

import io
import json
import struct
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import trimesh
from fastapi.testclient import TestClient

from surfbridge import build
from surfbridge.converters import occt
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.examples import example
from surfbridge.converters.meshing import mesher
from surfbridge.converters.meshing.mesh import MESHERS, vertex_uv
from surfbridge.converters.meshing.trimmed import mesh_model

from .conftest import random_nurbs

#: float32 files (GLB, PLY) and 8-decimal OBJ keep a unit normal within this of the float64 one.
FILE_TOL = 1e-6
#: the meshers' own float64 normals against the evaluator's.
EXACT_TOL = 1e-12
FORMATS = ("glb", "ply", "obj")


# ------------------------------------------------------------------ oracles and readers
def surface_normals(patch: BSplineSurface, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(unit normals du x dv / |du x dv|, |du x dv| relative to |du| |dv|) of the patch at ``uv``."""
    d = patch.derivatives(uv[:, 0].copy(), uv[:, 1].copy(), 1)
    cr = np.cross(d[:, 1, 0], d[:, 0, 1])
    ln = np.linalg.norm(cr, axis=1)
    scale = np.linalg.norm(d[:, 1, 0], axis=1) * np.linalg.norm(d[:, 0, 1], axis=1)
    return cr / np.where(ln > 0, ln, 1.0)[:, None], ln / np.where(scale > 0, scale, 1.0)


def read_back(data: bytes, fmt: str) -> trimesh.Trimesh:
    """The file's one mesh as trimesh reads it (no processing: vertices in the file's order)."""
    got = trimesh.load(io.BytesIO(data), file_type=fmt, process=False)
    if isinstance(got, trimesh.Scene):
        assert len(got.geometry) == 1
        got = next(iter(got.geometry.values()))
    assert isinstance(got, trimesh.Trimesh)
    return got


def glb_attributes(data: bytes) -> dict[str, dict[str, np.ndarray]]:
    """Per mesh name (the node's name when a node names it), the primitive's accessors read from the
    GLB's own bytes: ``POSITION``, ``NORMAL``, ``TEXCOORD_0`` (float32)."""
    magic, _version, length = struct.unpack_from("<4sII", data, 0)
    assert magic == b"glTF" and length == len(data)
    n_json, kind = struct.unpack_from("<I4s", data, 12)
    assert kind == b"JSON"
    doc = json.loads(data[20 : 20 + n_json])
    n_bin, kind = struct.unpack_from("<I4s", data, 20 + n_json)
    assert kind == b"BIN\x00"
    blob = data[28 + n_json : 28 + n_json + n_bin]
    width = {"VEC2": 2, "VEC3": 3}

    def accessor(i: int) -> np.ndarray:
        acc = doc["accessors"][i]
        view = doc["bufferViews"][acc["bufferView"]]
        assert acc["componentType"] == 5126 and view.get("byteStride", 4 * width[acc["type"]]) == 4 * width[acc["type"]]
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        return np.frombuffer(blob, "<f4", acc["count"] * width[acc["type"]], start).reshape(-1, width[acc["type"]])

    names = {node["mesh"]: node.get("name") for node in doc.get("nodes", []) if "mesh" in node}
    out = {}
    for k, m in enumerate(doc["meshes"]):
        (prim,) = m["primitives"]
        out[names.get(k) or m.get("name") or str(k)] = {a: accessor(i) for a, i in prim["attributes"].items()}
    return out


def files_of(mesh: trimesh.Trimesh) -> dict[str, bytes]:
    return {fmt: occt.mesh_bytes(mesh, fmt) for fmt in FORMATS}


def assert_files_carry(mesh: trimesh.Trimesh, expected_normals: np.ndarray, uv: np.ndarray | None = None) -> None:
    """Every format read back: the same vertices in the same order, the expected unit normals and the uvs;
    GLB's raw NORMAL and TEXCOORD_0 accessors too (glTF's texture origin: TEXCOORD_0 = (u, 1 - v))."""
    for fmt, data in files_of(mesh).items():
        back = read_back(data, fmt)
        assert back.vertices.shape == mesh.vertices.shape, fmt
        assert np.abs(back.vertices - mesh.vertices).max() <= 1e-6 * max(1.0, np.abs(mesh.vertices).max()), fmt
        assert np.array_equal(back.faces, mesh.faces), fmt
        got = np.asarray(back.vertex_normals)
        assert np.abs(got - expected_normals).max() <= FILE_TOL, (fmt, np.abs(got - expected_normals).max())
        if uv is not None:
            back_uv = vertex_uv(back)
            assert back_uv is not None, fmt
            tol = 1e-15 if fmt == "ply" else 1e-6 * max(1.0, np.abs(uv).max())  # PLY's s t are float64
            assert np.abs(back_uv - uv).max() <= tol, (fmt, np.abs(back_uv - uv).max())
        if fmt == "glb":
            (attrs,) = glb_attributes(data).values()
            assert np.abs(attrs["NORMAL"] - expected_normals).max() <= FILE_TOL
            if uv is not None:
                raw = attrs["TEXCOORD_0"].astype(np.float64)
                assert np.abs(raw[:, 0] - uv[:, 0]).max() <= 1e-6 * max(1.0, np.abs(uv).max())
                assert np.abs((1.0 - raw[:, 1]) - uv[:, 1]).max() <= 1e-6 * max(1.0, np.abs(uv).max())
        if fmt == "obj":
            text = data.decode()
            assert "\nvn " in text and "\nvt " in text and "mtllib" not in text
            first_face = next(line for line in text.splitlines() if line.startswith("f "))
            assert all(len(c.split("/")) == 3 for c in first_face.split()[1:]), first_face  # f v/vt/vn
        if fmt == "ply":
            header = data[: data.index(b"end_header")].decode()
            for prop in ("nx", "ny", "nz", "s", "t"):
                assert f"property float {prop}\n" in header or f"property double {prop}\n" in header, prop


def winding_agrees(mesh: trimesh.Trimesh, normals: np.ndarray) -> float:
    """The fraction of triangles whose geometric normal points the way of their corners' vertex normals."""
    v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    fn = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    return float(np.mean(np.einsum("ij,ij->i", fn, normals[f].sum(axis=1)) > 0))


# ------------------------------------------------------------------ the one type
def test_every_mesher_returns_a_trimesh_with_its_normals_cached() -> None:
    s = build(example("nurbs_wave"))
    patches = list(s.to_bspline().patches)
    native = mesher.mesh_patches(patches, 1e-2 * s.size())
    brep = occt.mesh(occt.make_shape(patches), 1e-2 * s.size(), 0.5)
    model = build_model_of(patches[0])
    trimmed = mesh_model(model, 1e-2 * s.size()).faces[0]
    for m, name in ((native, "native"), (brep, "brepmesh"), (trimmed, "native-trimmed")):
        assert isinstance(m, trimesh.Trimesh)
        assert m.metadata["mesher"] == name and name in MESHERS
        assert m.metadata["face_index"].shape == (m.faces.shape[0],)
        assert m.metadata["linear_deflection"] == pytest.approx(1e-2 * s.size())
        before = np.array(m.vertex_normals)
        assert "vertex_normals" in m._cache  # the mesher's, not recomputed from the faces
        np.testing.assert_allclose(np.linalg.norm(before, axis=1), 1.0, atol=1e-12)
        assert not np.allclose(before, trimesh.Trimesh(m.vertices, m.faces, process=False).vertex_normals, atol=1e-9)
        for fmt in ("stl", *FORMATS):  # writing never replaces them
            occt.mesh_bytes(m, fmt)
        _ = m.face_normals, m.area, m.is_watertight
        assert np.array_equal(m.vertex_normals, before)
    assert native.metadata["bound"] <= native.metadata["linear_deflection"]
    assert native.metadata["pieces"] >= 1 and native.metadata["corner_uv"].shape == (native.faces.shape[0], 3, 2)
    assert brep.metadata["bound"] is None and brep.metadata["angular_deflection"] == 0.5
    assert trimmed.metadata["bound"] <= trimmed.metadata["linear_deflection"]
    assert trimmed.metadata["vertex_id"].shape == (trimmed.vertices.shape[0],)
    with pytest.raises(ValueError):
        native.metadata["face_index"][0] = 1  # read-only


def build_model_of(patch: BSplineSurface) -> Any:
    from surfbridge.service.engine import build_model

    return build_model({"bodies": [{"kind": "faces", "faces": [{"surface": patch.to_spec()}]}]})


def test_the_same_mesh_gives_the_same_bytes() -> None:
    s = build(example("torus_9"))
    patches = list(s.to_bspline().patches)
    a = mesher.mesh_patches(patches, 1e-2 * s.size())
    b = mesher.mesh_patches(patches, 1e-2 * s.size())
    for fmt in ("stl", *FORMATS):
        assert occt.mesh_bytes(a, fmt) == occt.mesh_bytes(b, fmt), fmt


# ------------------------------------------------------------------ native mesher: closed forms and evaluators
def test_torus_normals_are_the_closed_form_in_every_format() -> None:
    spec = example("torus_9")
    big, small = float(spec["major_radius"]), float(spec["minor_radius"])
    s = build(spec)
    m = mesher.mesh_patches(list(s.to_bspline().patches), 1e-3 * s.size())
    p = np.asarray(m.vertices)
    ring = p.copy()
    ring[:, 2] = 0.0
    q = big * ring / np.linalg.norm(ring, axis=1)[:, None]
    exact = (p - q) / small
    np.testing.assert_allclose(np.linalg.norm(p - q, axis=1), small, atol=1e-12 * s.size())
    sign = np.sign(np.einsum("ij,ij->i", m.vertex_normals, exact))
    assert np.all(sign == sign[0])  # one orientation for the whole closed torus
    expected = sign[0] * exact
    assert np.abs(m.vertex_normals - expected).max() <= 1e-12
    assert winding_agrees(m, expected) == 1.0
    assert_files_carry(m, expected, vertex_uv(m))


def test_sphere_octant_normals_are_radial_the_pole_included() -> None:
    spec = example("sphere_octant")
    s = build(spec)
    center, radius = np.array(spec.get("center", [0.0, 0.0, 0.0]), float), float(spec["radius"])
    patches = list(s.to_bspline().patches)
    m = mesher.mesh_patches(patches, 1e-3 * s.size())
    radial = (np.asarray(m.vertices) - center) / radius
    np.testing.assert_allclose(np.linalg.norm(radial, axis=1), 1.0, atol=1e-12)
    sign = float(np.sign(np.einsum("ij,ij->i", m.vertex_normals, radial)).mean())
    assert abs(sign) == 1.0
    expected = sign * radial
    # regular vertices: du x dv, the closed form to rounding; at the pole (du x dv = 0) its limit from inside
    (patch,) = patches
    _, regular = surface_normals(patch, vertex_uv(m))
    assert (regular <= 1e-8).sum() == 1
    assert np.abs(m.vertex_normals - expected).max() <= 1e-12
    assert_files_carry(m, np.asarray(m.vertex_normals), vertex_uv(m))
    assert np.abs(read_back(occt.mesh_bytes(m, "glb"), "glb").vertex_normals - expected).max() <= FILE_TOL


@pytest.mark.parametrize("rational", [True, False])
def test_bezier_and_bspline_normals_are_the_evaluators(rational: bool) -> None:
    rng = np.random.default_rng(16 + rational)
    cases = [random_nurbs(rng, 3, 2, rational=rational, spans=3)]
    poles = rng.normal(size=(4, 4, 3))
    poles[..., 0] += np.arange(4)[:, None]
    poles[..., 1] += np.arange(4)[None, :]
    bez = {"kind": "bezier", "poles": poles.tolist()}
    if rational:
        bez["weights"] = rng.uniform(0.5, 2.0, size=(4, 4)).tolist()
    cases.append(build(bez).to_bspline().patches[0])
    for patch in cases:
        size = float(np.linalg.norm(np.ptp(patch.poles.reshape(-1, 3), axis=0)))
        m = mesher.mesh_patches([patch], 2e-3 * size)
        uv = vertex_uv(m)
        assert uv is not None
        pts = patch.derivatives(uv[:, 0].copy(), uv[:, 1].copy(), 0)[:, 0, 0]
        assert np.abs(pts - m.vertices).max() <= 1e-12 * size  # the uvs are the vertices' parameters
        exact, regular = surface_normals(patch, uv)
        assert regular.min() > 1e-6
        assert np.abs(m.vertex_normals - exact).max() <= EXACT_TOL * 1e3, np.abs(m.vertex_normals - exact).max()
        # (random nets fold: the triangles' winding is checked on the closed forms and BRepMesh's patch)
        assert_files_carry(m, exact, uv)


# ------------------------------------------------------------------ BRepMesh
def test_brepmesh_normals_are_the_surfaces_with_the_face_orientation() -> None:
    rng = np.random.default_rng(61)
    patch = random_nurbs(rng, 3, 3, rational=True, spans=2)
    size = float(np.linalg.norm(np.ptp(patch.poles.reshape(-1, 3), axis=0)))
    face = occt.make_face(patch)
    for shape, sign in ((face, 1.0), (face.Reversed(), -1.0)):
        m = occt.mesh(shape, 2e-3 * size, 0.5)
        uv = vertex_uv(m)
        assert uv is not None
        assert (
            np.abs(patch.derivatives(uv[:, 0].copy(), uv[:, 1].copy(), 0)[:, 0, 0] - m.vertices).max() <= 1e-12 * size
        )
        exact, regular = surface_normals(patch, uv)
        assert regular.min() > 1e-6
        expected = sign * exact
        assert np.abs(m.vertex_normals - expected).max() <= 1e-9
        assert winding_agrees(m, expected) >= 0.99  # the triangles follow the face (a random net folds in places)
        assert_files_carry(m, expected, uv)


def test_a_build123d_part_has_its_closed_form_normals() -> None:
    bd = pytest.importorskip("build123d")
    sphere = bd.Sphere(2.0)
    m = occt.mesh(sphere, 2e-3, 0.3)
    radial = np.asarray(m.vertices) / 2.0
    np.testing.assert_allclose(np.linalg.norm(radial, axis=1), 1.0, atol=1e-9)
    # outward everywhere, the poles included (OCCT's triangle normals where the surface's is undefined)
    cos = np.einsum("ij,ij->i", m.vertex_normals, radial)
    assert cos.min() > 1 - 1e-6
    assert np.abs(m.vertex_normals - radial).max() <= 1e-9 or np.sort(np.abs(cos - 1))[-3] <= 1e-12
    assert_files_carry(m, np.asarray(m.vertex_normals), vertex_uv(m))
    # a cylinder: side normals radial, caps along ±z (each face keeps its own vertices)
    cyl = bd.Cylinder(1.0, 2.0)
    m = occt.mesh(cyl, 2e-3, 0.3)
    v, n, fi = np.asarray(m.vertices), np.asarray(m.vertex_normals), m.metadata["face_index"]
    expected = np.empty_like(v)
    for k in np.unique(fi):
        ids = np.unique(m.faces[fi == k])
        z = v[ids, 2]
        if np.ptp(z) < 1e-12:  # a cap at z = ±1
            expected[ids] = [0.0, 0.0, np.sign(z[0])]
        else:
            r = v[ids].copy()
            r[:, 2] = 0.0
            expected[ids] = r / np.linalg.norm(r, axis=1)[:, None]
    assert np.abs(n - expected).max() <= 1e-9
    assert winding_agrees(m, expected) == 1.0
    assert_files_carry(m, expected, vertex_uv(m))


# ------------------------------------------------------------------ trimmed faces of a real model
def test_a_real_models_trimmed_faces_carry_their_surfaces_normals() -> None:
    from .test_trimmed_mesh import _read

    imported = _read("io1-ug-214.stp")
    model = imported.model
    d = 1e-3 * model.size()
    mm = mesh_model(model, d, tolerance=imported.tolerance)
    assert mm.fallback == ()
    worst = 0.0
    signs = []
    for fm in mm.faces:
        face = model.bodies[fm.metadata["body"]].faces[fm.metadata["face"]]
        patches = face.surface.to_bspline().patches
        uv = vertex_uv(fm)
        assert uv is not None
        exact = np.empty_like(np.asarray(fm.vertices))
        regular = np.ones(uv.shape[0], dtype=bool)
        for k in np.unique(fm.metadata["face_index"]):  # each vertex on the patch of its triangles
            ids = np.unique(fm.faces[fm.metadata["face_index"] == k])
            exact[ids], reg = surface_normals(patches[int(k)], uv[ids])
            regular[ids] = reg > 1e-8
        placement = model.bodies[fm.metadata["body"]].placement
        if placement is not None:
            exact = exact @ np.linalg.inv(placement[:3, :3])
            exact /= np.linalg.norm(exact, axis=1)[:, None]
        cos = np.einsum("ij,ij->i", fm.vertex_normals, exact)[regular]
        sign = float(np.sign(cos.mean()))
        signs.append(sign)
        worst = max(worst, float(np.abs(fm.vertex_normals[regular] - sign * exact[regular]).max()))
        assert winding_agrees(fm, np.asarray(fm.vertex_normals)) >= 0.99
    assert worst <= 1e-9, worst
    assert {1.0, -1.0} >= set(signs)
    # the closed solid's normals point outward: its signed volume is positive
    merged = mm.merged()
    v, t = np.asarray(merged.vertices), np.asarray(merged.faces)
    assert float(np.einsum("ij,ij->i", v[t[:, 0]], np.cross(v[t[:, 1]], v[t[:, 2]])).sum()) > 0
    # files: one face's GLB node, and the model's OBJ / PLY with every face's own vertices
    fm = max(mm.faces, key=lambda f: f.faces.shape[0])
    assert_files_carry(fm, np.asarray(fm.vertex_normals), vertex_uv(fm))


# ------------------------------------------------------------------ over HTTP
@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    from surfbridge.service.app import create_app
    from surfbridge.service.settings import Settings

    with TestClient(create_app(Settings(workers=0))) as c:
        yield c


@pytest.mark.parametrize("mesher_name", ["native", "brepmesh"])
def test_export_over_http_carries_the_sphere_normals(client: TestClient, mesher_name: str) -> None:
    spec = example("sphere_octants")
    center, radius = np.array(spec["center"], float), float(spec["radius"])
    for fmt in FORMATS:
        r = client.post(
            f"/v1/export/{fmt}",
            json={"surface": spec, "mesh": {"linear_deflection": 0.01, "mesher": mesher_name}},
        )
        assert r.status_code == 200, r.text
        assert r.headers["X-Surfbridge-Mesher"] == mesher_name
        back = read_back(r.content, fmt)
        assert back.faces.shape[0] == int(r.headers["X-Surfbridge-Triangles"])
        radial = (np.asarray(back.vertices) - center) / radius
        cos = np.einsum("ij,ij->i", back.vertex_normals, radial)
        assert np.all(cos > 0), fmt  # outward
        # every vertex's normal is the sphere's (float32 / 8 decimals); BRepMesh's poles (where du x dv
        # vanishes) take OCCT's own normals there, its triangles' (a handful of vertices)
        err = np.linalg.norm(back.vertex_normals - radial, axis=1)
        if mesher_name == "native":
            assert err.max() <= FILE_TOL, (fmt, err.max())
        else:
            assert np.sort(err)[-17] <= FILE_TOL and err.max() <= 0.05, (fmt, np.sort(err)[-17:])
        if fmt == "glb":
            (attrs,) = glb_attributes(r.content).values()
            assert np.abs(attrs["NORMAL"] - back.vertex_normals).max() <= 1e-7
            assert "TEXCOORD_0" in attrs


def test_model_export_over_http_carries_each_faces_normals(client: TestClient) -> None:
    from .test_models_service import box

    for fmt in FORMATS:
        r = client.post(f"/v1/export/{fmt}", json={"model": box(), "mesh": {"linear_deflection": 1e-3}})
        assert r.status_code == 200, r.text
        assert r.headers["X-Surfbridge-Mesher"] == "native"
        if fmt == "glb":
            faces = glb_attributes(r.content)
            assert set(faces) == {f"model.bodies.0.faces.{f}" for f in range(6)}
            for attrs in faces.values():
                n, p = attrs["NORMAL"].astype(float), attrs["POSITION"].astype(float)
                # a face of the unit cube [0, 1]³: one outward axis normal, on its plane
                axis = int(np.argmax(np.abs(n[0])))
                out = np.zeros(3)
                out[axis] = np.sign(p[0, axis] - 0.5)
                assert np.abs(n - out).max() == 0.0 and np.ptp(p[:, axis]) == 0.0
            continue
        back = read_back(r.content, fmt)
        p, n = np.asarray(back.vertices), np.asarray(back.vertex_normals)
        # the faces side by side: each vertex carries its own face's outward normal
        assert np.all(np.abs(n).max(axis=1) == 1.0) and np.all(np.abs(n).sum(axis=1) == 1.0)
        axis = np.argmax(np.abs(n), axis=1)
        on = p[np.arange(p.shape[0]), axis]
        assert np.all(np.sign(n[np.arange(p.shape[0]), axis]) == np.where(on > 0.5, 1.0, -1.0))
        assert back.faces.shape[0] == int(r.headers["X-Surfbridge-Triangles"])
