"""POST /v1/compare and ``surfbridge compare``: a definition against artifacts with known deviations.

Oracles: the offset distance of OCCT's ``BRepOffsetAPI_MakeOffsetShape`` (and OCCT's own
``BRepExtrema_DistShapeShape`` at a few samples), the closed-form effect of one moved pole of a planar Bézier
patch (delta x B_i(u) B_j(v)), the exact distances to a sphere (| |x| - R |), and brute force over every
triangle for the mesh distances.
"""

from __future__ import annotations

import io
import json
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from fastapi.testclient import TestClient

from surfbridge.converters import example, occt
from surfbridge.converters.ops import compare as cmp
from surfbridge.service import engine
from surfbridge.service.app import create_app
from surfbridge.service.cli import main
from surfbridge.service.routes.compare import compare_job
from surfbridge.service.settings import Settings

SETTINGS = Settings(workers=0)  # jobs inline: the route, its limits and its answers (the pool is tested in test_pool)
REALWORLD = Path(os.environ.get("SURFBRIDGE_REALWORLD") or Path(__file__).resolve().parents[2] / "shared" / "realworld")
IN_CI = os.environ.get("CI", "").lower() == "true"


def _plane(n: int = 4, size: float = 3.0) -> dict[str, Any]:
    """A planar bicubic Bézier patch over [0, size]^2 (x = size u, y = size v, z = 0)."""
    step = size / (n - 1)
    return {"kind": "bezier", "poles": [[[step * i, step * j, 0.0] for j in range(n)] for i in range(n)]}


def _moved(spec: dict[str, Any], i: int, j: int, dz: float) -> dict[str, Any]:
    poles = [[list(p) for p in row] for row in spec["poles"]]
    poles[i][j][2] += dz
    return {**spec, "poles": poles}


def _model(face0: dict[str, Any], face1: dict[str, Any]) -> dict[str, Any]:
    """Two faces side by side; the first with a circular hole (trimming matters)."""
    w = 0.7071067811865476
    hole = {"curves": [{"kind": "bspline_curve", "degree": 2, "knots": [0, 0.25, 0.5, 0.75, 1],
                        "mults": [3, 2, 2, 2, 3],
                        "poles": [[0.75, 0.5], [0.75, 0.75], [0.5, 0.75], [0.25, 0.75], [0.25, 0.5], [0.25, 0.25],
                                  [0.5, 0.25], [0.75, 0.25], [0.75, 0.5]],
                        "weights": [1, w, 1, w, 1, w, 1, w, 1]}]}
    return {"bodies": [{"kind": "faces", "faces": [{"surface": face0, "holes": [hole]}, {"surface": face1}]}]}


def _shifted(spec: dict[str, Any], dx: float) -> dict[str, Any]:
    return {**spec, "poles": [[[p[0] + dx, p[1], p[2]] for p in row] for row in spec["poles"]]}


def _job(definition: dict[str, Any], data: bytes, fmt: str, **kw: Any) -> dict[str, Any]:
    args = {"surface": None, "model": None, "samples": kw.pop("samples", 33), "format": fmt, "data": data,
            "settings": Settings(), **definition, **kw}
    return compare_job(args)


def _step(spec: dict[str, Any]) -> bytes:
    return engine.export(engine.build_surface(spec), "step", Settings(), run_check=False).data


def _model_step(spec: dict[str, Any]) -> bytes:
    return engine.export_model(engine.build_model(spec), "step", Settings(), run_check=False).data


def _offset(shape: Any, d: float) -> Any:
    from OCP.BRepOffsetAPI import BRepOffsetAPI_MakeOffsetShape

    mk = BRepOffsetAPI_MakeOffsetShape()
    mk.PerformBySimple(shape, d)
    assert mk.IsDone()
    return mk.Shape()


def _occt_distance(shape: Any, p: np.ndarray) -> float:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
    from OCP.BRepExtrema import BRepExtrema_DistShapeShape
    from OCP.gp import gp_Pnt

    ext = BRepExtrema_DistShapeShape(BRepBuilderAPI_MakeVertex(gp_Pnt(*map(float, p))).Vertex(), shape)
    assert ext.IsDone()
    return float(ext.Value())


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(SETTINGS)) as c:
        yield c


# ----------------------------------------------------------------- primitives against brute force
def test_point_triangle_against_dense_barycentric_sampling() -> None:
    rng = np.random.default_rng(3)
    for _ in range(10):
        tri = rng.normal(size=(3, 3))
        w = rng.dirichlet([1, 1, 1], 100_000)
        dense = w @ tri
        p = rng.normal(size=(1, 3)) * 2
        q = cmp.point_triangle(p, tri[0:1], tri[1:2], tri[2:3])
        d = float(np.linalg.norm(p - q))
        brute = float(np.linalg.norm(dense - p, axis=1).min())
        assert d <= brute + 1e-12 and brute - d < 2e-2 * np.linalg.norm(tri[1] - tri[0])


def test_mesh_distance_is_the_brute_force_minimum_over_every_triangle() -> None:
    m = trimesh.creation.icosphere(subdivisions=3)
    target = cmp.TriangleMesh.adapt(m)
    p = np.random.default_rng(5).normal(size=(200, 3)) * 1.5
    got = target.closest(p)
    v, f = np.asarray(m.vertices), np.asarray(m.faces)
    for k in range(p.shape[0]):
        pp = np.repeat(p[k : k + 1], len(f), axis=0)
        q = cmp.point_triangle(pp, v[f[:, 0]], v[f[:, 1]], v[f[:, 2]])
        d = np.linalg.norm(pp - q, axis=1)
        assert got.distances[k] == pytest.approx(d.min(), abs=1e-14)
        assert int(got.faces[k]) in set(np.flatnonzero(d <= d.min() + 1e-14).tolist())


# ----------------------------------------------------------------- (a) the exact export
def test_a_surface_against_its_own_step_export() -> None:
    spec = example("nurbs_wave")
    out = _job({"surface": spec}, _step(spec), "step")
    assert out["passed"] and out["max"] < 1e-12 * out["size"]
    assert out["artifact_to_definition"]["count"] > 1000 and out["definition_to_artifact"]["count"] == 33 * 33
    assert out["artifact"]["faces"] == 1 and out["artifact"]["source_types"] == {"Geom_BSplineSurface": 1}
    assert out["tolerance"] == pytest.approx(1e-6 * out["size"])


def test_a_trimmed_model_against_its_own_step_export() -> None:
    spec = _model(_plane(), _shifted(_moved(_plane(), 1, 2, 0.4), 3.0))
    out = _job({"model": spec}, _model_step(spec), "step")
    assert out["passed"] and out["max"] < 1e-9 * out["size"]
    fields = [f["field"] for f in out["faces"]]
    assert fields == ["model.bodies.0.faces.0", "model.bodies.0.faces.1"]
    # the hole is not sampled: no sample of face 0 lies inside the circle of radius 0.75 about (1.5, 1.5)
    pts = np.array(out["deviation_map"]["points"])
    face0 = np.array(out["deviation_map"]["faces"]) == "model.bodies.0.faces.0"
    r = np.hypot(pts[face0, 0] - 1.5, pts[face0, 1] - 1.5)
    assert r.min() >= 0.75 - 0.02 and np.any(np.abs(r - 0.75) < 1e-3)


# ----------------------------------------------------------------- (b) offset copies written by OCCT
def test_b_offset_copy_of_a_surface_both_ways_at_the_offset_distance() -> None:
    spec = example("nurbs_wave")
    s = engine.build_surface(spec)
    d = 0.05
    shape = _offset(occt.make_shape(s.to_bspline().patches), d)
    out = _job({"surface": spec}, occt.write_step(shape), "step", samples=21)
    a, b = out["artifact_to_definition"], out["definition_to_artifact"]
    assert a["max"] == pytest.approx(d, rel=1e-3) and a["rms"] == pytest.approx(d, rel=1e-3)
    assert b["max"] == pytest.approx(d, rel=1e-3) and b["rms"] == pytest.approx(d, rel=1e-3)
    assert min(out["deviation_map"]["deviation"]) == pytest.approx(d, rel=1e-3)
    assert not out["passed"] and out["artifact"]["approximated_faces"] == ["artifact.bodies.0.faces.0"]
    # OCCT's own distance from a few samples to the offset shape agrees
    pts = np.array(out["deviation_map"]["points"])[:: 97]
    dev = np.array(out["deviation_map"]["deviation"])[:: 97]
    for p, got in zip(pts, dev, strict=True):
        assert got == pytest.approx(_occt_distance(shape, p), abs=1e-5 * d + 1e-9)
    assert _job({"surface": spec}, occt.write_step(shape), "step", samples=9, tolerance=1.01 * d)["passed"]


def test_b_offset_copy_of_a_trimmed_model_face() -> None:
    spec = _model(_moved(_plane(), 1, 1, 0.3), _shifted(_plane(), 3.0))
    model = engine.build_model(spec)
    d = 0.02
    off = _offset(occt.model_shape(model).shape, d)
    out = _job({"model": spec}, occt.write_brep(off), "brep", samples=17)
    for key in ("artifact_to_definition", "definition_to_artifact"):
        assert out[key]["max"] == pytest.approx(d, rel=2e-3), key
        assert out[key]["rms"] == pytest.approx(d, rel=2e-3), key
    assert all(f["max"] == pytest.approx(d, rel=2e-3) for f in out["faces"])


# ----------------------------------------------------------------- (c) a perturbed copy
def test_c_perturbed_pole_max_is_the_closed_form_and_located() -> None:
    spec = _plane()
    delta = 3e-3
    out = _job({"surface": spec}, _step(_moved(spec, 1, 1, delta)), "step", samples=31)
    bound = delta * (4 / 9) ** 2  # delta B_1(1/3) B_1(1/3), the bump's largest height (a grid sample: 31 values)
    a, b = out["artifact_to_definition"], out["definition_to_artifact"]
    assert a["max"] == pytest.approx(bound, rel=1e-9)  # the artifact's points project onto the plane: exact
    assert bound * (1 - 1e-5) <= b["max"] <= bound * (1 + 1e-9)  # to the bump, not vertically: slightly less
    assert a["at"]["params"] == pytest.approx([1 / 3, 1 / 3], abs=1e-9)
    assert b["at"]["definition_params"] == pytest.approx([1 / 3, 1 / 3], abs=1e-12)
    assert b["at"]["point"] == pytest.approx([1.0, 1.0, 0.0], abs=1e-12)
    # the whole map against the closed form (1 - x)(...) : delta B_1(u) B_1(v) >= distance >= that x (1 - 1e-5)
    uv = np.array(out["deviation_map"]["params"])
    closed = delta * 9 * uv[:, 0] * (1 - uv[:, 0]) ** 2 * uv[:, 1] * (1 - uv[:, 1]) ** 2
    dev = np.array(out["deviation_map"]["deviation"])
    assert np.all(dev <= closed + 1e-14) and np.all(dev >= closed * (1 - 1e-5) - 1e-14)


def test_c_perturbed_face_of_a_model_is_the_one_reported() -> None:
    delta = 2e-3
    spec = _model(_plane(), _shifted(_plane(), 3.0))
    bent = _model(_plane(), _shifted(_moved(_plane(), 2, 1, delta), 3.0))
    out = _job({"model": spec}, _model_step(bent), "step", samples=31)
    bound = delta * (4 / 9) ** 2  # B_2(2/3) B_1(1/3)
    faces = {f["field"]: f for f in out["faces"]}
    assert faces["model.bodies.0.faces.1"]["max"] == pytest.approx(bound, rel=1e-5)
    assert faces["model.bodies.0.faces.0"]["max"] < 1e-12
    assert out["artifact_to_definition"]["at"]["field"] == "model.bodies.0.faces.1"
    assert out["definition_to_artifact"]["at"]["definition_field"] == "model.bodies.0.faces.1"
    assert out["definition_to_artifact"]["at"]["point"] == pytest.approx([3.0 + 2.0, 1.0, 0.0], abs=1e-9)


# ----------------------------------------------------------------- (d) meshes
@pytest.mark.parametrize("fmt", ["stl", "obj", "ply"])
def test_d_mesh_of_a_sphere_against_the_closed_form(fmt: str) -> None:
    radius = 2.0
    m = trimesh.creation.icosphere(subdivisions=3, radius=radius)
    data = m.export(file_type=fmt)
    data = data.encode() if isinstance(data, str) else bytes(data)
    out = _job({"surface": {"kind": "sphere", "radius": radius, "center": [0, 0, 0]}}, data, fmt, samples=17)
    back: Any = trimesh.load(io.BytesIO(data), file_type=fmt, process=False, force="mesh")  # STL holds float32
    v, f = np.asarray(back.vertices, dtype=np.float64), np.asarray(back.faces)
    centroids = v[f].mean(axis=1)
    exact = np.abs(np.linalg.norm(np.concatenate([v, centroids]), axis=1) - radius)
    assert out["artifact_to_definition"]["max"] == pytest.approx(exact.max(), rel=1e-9)
    assert out["artifact_to_definition"]["rms"] == pytest.approx(np.sqrt(np.mean(exact**2)), rel=1e-6)
    assert out["artifact_to_definition"]["count"] == len(v) + len(f)
    # definition -> mesh: at most the largest sagitta (R - the distance of a triangle's plane from the centre)
    n = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    plane = np.abs(np.einsum("ij,ij->i", n / np.linalg.norm(n, axis=1)[:, None], v[f[:, 0]]))
    sagitta = float((radius - plane).max())
    assert 0.3 * sagitta <= out["definition_to_artifact"]["max"] <= sagitta * (1 + 1e-9)
    assert out["artifact"] == {"format": fmt, "kind": "mesh", "vertices": len(v), "triangles": len(f)}


# ----------------------------------------------------------------- (e) a real file
def test_e_real_file_imported_as_a_model_against_its_own_file() -> None:
    path = REALWORLD / "io1-ug-214.stp"
    if not path.is_file():
        if IN_CI:
            pytest.fail(f"the real-world corpus is missing: {REALWORLD}")
        pytest.skip(f"the real-world corpus is missing: {REALWORLD}")
    data = path.read_bytes()
    model = engine.import_file(data, "step")["model"]
    out = _job({"model": model}, data, "step", samples=9)
    assert out["passed"] and out["max"] < 1e-9 * out["size"]
    assert len(out["faces"]) == out["artifact"]["faces"] == sum(len(b["faces"]) for b in model["bodies"])


# ----------------------------------------------------------------- (f) the route and the CLI
def _post(c: TestClient, request: Any, data: bytes | None, name: str = "part.step") -> Any:
    files: dict[str, Any] = {}
    if request is not None:
        files["request"] = ("request.json", request if isinstance(request, str) else json.dumps(request),
                            "application/json")
    if data is not None:
        files["file"] = (name, data)
    return c.post("/v1/compare", files=files)


def test_f_route_answers_the_viewers_fields(client: TestClient) -> None:
    spec = _plane()
    delta = 3e-3
    r = _post(client, {"surface": spec, "samples": 31, "tolerance": 1e-3}, _step(_moved(spec, 1, 1, delta)))
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["passed"] is True and out["tolerance"] == 1e-3
    assert out["artifact_to_definition"]["max"] == pytest.approx(delta * (4 / 9) ** 2, rel=1e-9)
    assert set(out["definition_to_artifact"]) >= {"max", "rms", "count"}
    assert out["faces"][0]["field"] == "surface" and out["faces"][0]["count"] > 0
    assert len(out["deviation_map"]["points"]) == len(out["deviation_map"]["deviation"]) == 31 * 31


def test_f_cli_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    spec = _plane()
    (tmp_path / "spec.json").write_text(json.dumps(spec))
    (tmp_path / "same.step").write_bytes(_step(spec))
    (tmp_path / "bent.step").write_bytes(_step(_moved(spec, 1, 1, 3e-3)))
    assert main(["compare", str(tmp_path / "spec.json"), str(tmp_path / "same.step")]) == 0
    assert "PASSED" in capsys.readouterr().out
    assert main(["compare", str(tmp_path / "spec.json"), str(tmp_path / "bent.step"), "--json", "--samples", "31"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["artifact_to_definition"]["max"] == pytest.approx(3e-3 * (4 / 9) ** 2, rel=1e-9)
    assert main(["compare", str(tmp_path / "spec.json"), str(tmp_path / "bent.step"), "--tolerance", "1e-3"]) == 0
    capsys.readouterr()
    assert main(["compare", str(tmp_path / "spec.json"), str(tmp_path / "bent.step"), "--samples", "100000"]) == 2
    assert "[too_many_samples]" in capsys.readouterr().err
    assert main(["compare", str(tmp_path / "spec.json"), str(tmp_path / "missing.step")]) == 2


# ----------------------------------------------------------------- (g) bad inputs
def test_g_bad_inputs_answer_422_naming_the_field(client: TestClient) -> None:
    spec = _plane()
    step = _step(spec)
    cases: list[tuple[Any, bytes | None, str, str, str]] = [
        ({"surface": spec}, None, "part.step", "missing_field", "file"),
        (None, step, "part.step", "missing_field", "request"),
        ({"surface": spec}, b"", "part.step", "bad_file", "file"),
        ({"surface": spec}, b"   \n", "part.bin", "bad_file", "file"),
        ({"surface": spec}, b"\x00\x01 garbage garbage", "part.bin", "bad_file", "file"),
        ({"surface": spec}, b"ISO-10303-21;\nHEADER;\nthis is not step", "part.step", "malformed_step", "file"),
        ({"surface": spec, "format": "stl"}, step, "part.step", "bad_file", "file"),
        ({"surface": spec, "format": "iges"}, step, "part.step", "malformed_iges", "file"),
        ({"surface": spec, "samples": 100_000}, step, "part.step", "too_many_samples", "samples"),
        ({"surface": spec, "samples": 1}, step, "part.step", "schema_greater_than_equal", "request.samples"),
        ({"surface": spec, "tolerance": -1}, step, "part.step", "schema_greater_than", "request.tolerance"),
        ({"surface": spec, "format": "dwg"}, step, "part.step", "schema_literal_error", "request.format"),
        ({}, step, "part.step", "surface_or_model", "surface"),
        ({"surface": spec, "model": _model(_plane(), _plane())}, step, "part.step", "surface_or_model", "surface"),
        ({"surface": {"kind": "bezier", "poles": [[[0, 0, 0]]]}}, step, "part.step", "", "surface"),
        ("{not json", step, "part.step", "schema_json_invalid", "request"),
        ("", step, "part.step", "schema_json_invalid", "request"),
        ("[]", step, "part.step", "schema_model_type", "request"),
        ({"surface": spec, "bogus": 1}, step, "part.step", "", "request.bogus"),
    ]
    for request, data, name, code, field in cases:
        r = _post(client, request, data, name)
        assert r.status_code == 422, (request if not isinstance(request, dict) else list(request), name, r.text)
        body = r.json()
        assert body["code"] == code or not code, (code, body)
        assert str(body.get("field", "")).startswith(field), (field, body)
        assert body.get("field"), body  # every refusal names its field
    # a model whose definition samples exceed max_compare_points
    many = {"surface": spec, "samples": 129}
    with TestClient(create_app(Settings(workers=0, max_compare_points=1000))) as small:
        r = _post(small, many, step)
        assert r.status_code == 422 and r.json()["code"] == "too_many_points" and r.json()["field"] == "samples"
        big = trimesh.creation.icosphere(subdivisions=4).export(file_type="stl")
        r = _post(small, {"surface": spec, "samples": 9}, bytes(big), "big.stl")
        assert r.status_code == 422 and r.json()["code"] == "too_many_points" and r.json()["field"] == "file"
    # not multipart
    r = client.post("/v1/compare", json={"surface": spec})
    assert r.status_code == 422 and r.json()["field"] == "file"
    assert client.get("/healthz").status_code == 200


def test_artifact_read_names_faces_and_keeps_the_trim() -> None:
    spec = _model(_plane(), _shifted(_plane(), 3.0))
    centre = np.array([[1.5, 1.5, 0.0], [1.5, 1.5, 0.4]])
    # the definition: the point at the hole's centre is 0.75 from the hole's rim (an exact circle), not 0 from
    # the plane's untrimmed foot; 0.4 above it, hypot(0.75, 0.4)
    got = cmp.faces_of_model(engine.build_model(spec)).closest(centre)
    assert got.distances == pytest.approx([0.75, np.hypot(0.75, 0.4)], rel=1e-12) and got.on_boundary.all()
    assert got.faces.tolist() == [0, 0]
    art = cmp.read_artifact(_model_step(spec), "step")
    assert [f.field for f in art.faces.faces] == ["artifact.bodies.0.faces.0", "artifact.bodies.0.faces.1"]
    assert sorted(len(f.loops) for f in art.faces.faces) == [1, 2]
    got = art.faces.closest(centre)  # the file's rim: OCCT's pcurve of the circle, within its edge tolerance
    assert got.distances == pytest.approx([0.75, np.hypot(0.75, 0.4)], rel=1e-3) and got.on_boundary.all()


def test_iges_artifact_and_a_plain_string_request_part(client: TestClient) -> None:
    spec = example("nurbs_wave")
    iges = engine.export(engine.build_surface(spec), "iges", Settings(), run_check=False).data
    # curl -F 'request={...}' sends a plain form field, the viewer a JSON blob: both are read
    r = client.post("/v1/compare", files={"file": ("wave.igs", iges)}, data={"request": json.dumps({"surface": spec})})
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["passed"] and out["max"] < 1e-12 * out["size"] and out["artifact"]["format"] == "iges"


@pytest.mark.parametrize("fmt", ["stl", "ply"])
def test_d_trimmed_model_against_its_certified_mesh(fmt: str) -> None:
    """The native mesher certifies every mesh point within its bound of the surface and every surface point
    within it of the mesh: both directions' maxima are within the bound, and well above rounding."""
    spec = _model(_moved(_plane(), 1, 1, 0.5), _shifted(_plane(), 3.0))
    ex = engine.export_model(engine.build_model(spec), fmt, Settings(), mesh={"linear_deflection": 0.01},
                             run_check=False)
    bound = float(ex.headers["X-Surfbridge-Mesh-Bound"])
    out = _job({"model": spec}, ex.data, fmt, samples=33)
    for key in ("artifact_to_definition", "definition_to_artifact"):
        assert 0.05 * bound < out[key]["max"] <= bound * (1 + 1e-6), key
    # no sample of the holed face in its hole, no mesh point there either (it would be 0.75 from the rim)
    assert out["faces"][0]["max"] <= bound * (1 + 1e-6)
    assert out["artifact"]["triangles"] == int(ex.headers["X-Surfbridge-Triangles"])


def test_the_route_through_a_worker_process() -> None:
    spec = _plane()
    with TestClient(create_app(Settings(workers=1, cheap_workers=0, startup_timeout=120, queue_timeout=120))) as c:
        r = _post(c, {"surface": spec, "samples": 31}, _step(_moved(spec, 1, 1, 3e-3)))
        assert r.status_code == 200, r.text
        assert r.json()["artifact_to_definition"]["max"] == pytest.approx(3e-3 * (4 / 9) ** 2, rel=1e-9)
        broken = b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n#1=A((;\nENDSEC;\nEND-ISO-10303-21;\n"
        r = _post(c, {"surface": spec}, broken)
        assert r.status_code == 422 and r.json()["code"] == "malformed_step" and r.json()["field"] == "file"


def test_d_hemisphere_against_its_coarse_stl_with_trimesh_as_the_oracle() -> None:
    """The unit hemisphere against its own STL meshed coarsely: file -> definition by the closed form
    (| 1 - |p| | at the vertices and centroids), definition -> file sample by sample against trimesh's own
    closest point on every triangle (brute force)."""
    spec = example("hemisphere_bezier")
    s = engine.build_surface(spec)
    stl = engine.export(s, "stl", Settings(), mesh={"linear_deflection": 0.02}, run_check=False).data
    out = _job({"surface": spec}, stl, "stl", samples=33)
    mesh: Any = trimesh.load(io.BytesIO(stl), file_type="stl", process=False, force="mesh")
    probes = np.concatenate([np.asarray(mesh.vertices), np.asarray(mesh.triangles_center)])
    closed = np.abs(1.0 - np.linalg.norm(probes, axis=1))
    assert out["artifact_to_definition"]["max"] == pytest.approx(closed.max(), rel=1e-9, abs=1e-15)
    grid = np.asarray(out["deviation_map"]["points"])
    assert grid.shape == (33 * 33, 3)
    assert np.allclose(np.linalg.norm(grid, axis=1), 1.0, atol=1e-14)  # the samples are on the hemisphere
    tris = np.asarray(mesh.triangles)
    pairs = trimesh.triangles.closest_point(
        np.repeat(tris[None], len(grid), 0).reshape(-1, 3, 3), np.repeat(grid, len(tris), 0)
    )
    brute = np.linalg.norm(pairs - np.repeat(grid, len(tris), 0), axis=1).reshape(len(grid), len(tris)).min(axis=1)
    assert np.asarray(out["deviation_map"]["deviation"]) == pytest.approx(brute, abs=1e-12)
    assert out["definition_to_artifact"]["max"] <= 0.02 and out["definition_to_artifact"]["max"] > 1e-4


def test_g_an_artifact_occt_fails_on_answers_422_naming_the_file(monkeypatch: pytest.MonkeyPatch) -> None:
    """OCCT raising while it reads the artifact (as on an offset copy it wrote itself, "Knots interval values too
    close") is the upload's fault: InvalidInput ``bad_file`` naming ``file``, never the definition's field."""
    from surfbridge.converters.core.errors import InvalidInput, KernelError
    from surfbridge.converters.occt import model_read

    spec = _plane()
    data = _step(spec)

    def failing(*_a: Any, **_k: Any) -> Any:
        raise KernelError("OCCT Standard_ConstructionError in read_model: BSpline curve: Knots interval values "
                          "too close")

    monkeypatch.setattr(model_read, "read_model", failing)
    with pytest.raises(InvalidInput) as err:
        _job({"surface": spec}, data, "step", samples=5)
    assert err.value.code == "bad_file" and tuple(err.value.field) == ("file",)
    assert "Knots interval values too close" in str(err.value)


def test_g_a_request_part_over_one_mib_is_read(client: TestClient) -> None:
    """A ``request`` part of 2 MB (Starlette's default part limit is 1 MiB): read whole, the answer exact."""
    spec = _plane()
    delta = 3e-3
    body = json.dumps({"surface": spec, "samples": 31})
    text = body[:-1] + " " * (2 * 1024 * 1024 - len(body)) + "}"  # JSON whitespace: the same request
    assert len(text) == 2 * 1024 * 1024
    # a plain form field, as ``curl -F 'request=...'`` sends it (a file part has no such limit)
    files: dict[str, Any] = {"request": (None, text), "file": ("part.step", _step(_moved(spec, 1, 1, delta)))}
    r = client.post("/v1/compare", files=files)
    assert r.status_code == 200, r.text[:300]
    assert r.json()["artifact_to_definition"]["max"] == pytest.approx(delta * (4 / 9) ** 2, rel=1e-9)


def _tiles(n: int) -> cmp.TrimmedFaces:
    """n x n flat bilinear Bézier faces tiling the unit square at z = 0 (face i n + j: [i, i+1] x [j, j+1] / n)."""
    spec = {"bodies": [{"faces": [
        {"surface": {"kind": "bezier", "poles": [[[i / n, j / n, 0.0], [i / n, (j + 1) / n, 0.0]],
                                                 [[(i + 1) / n, j / n, 0.0], [(i + 1) / n, (j + 1) / n, 0.0]]]}}
        for i in range(n) for j in range(n)]}]}
    return cmp.faces_of_model(engine.build_model(spec))


def test_many_faces_in_blocks_match_the_closed_form(monkeypatch: pytest.MonkeyPatch) -> None:
    """Points in many blocks of a few faces' candidates (PAIR_BLOCK lowered: 8 blocks, box distances one point at
    a time) against the closed form of the distance to the tiled unit square: sqrt(z^2 + d_xy^2), d_xy the
    distance to [0, 1]^2; the foot's face is the tile holding the foot."""
    monkeypatch.setattr(cmp, "PAIR_BLOCK", 256)
    n = 12
    target = _tiles(n)
    p = np.random.default_rng(11).uniform([-0.5, -0.5, -0.5], [1.5, 1.5, 0.5], size=(2000, 3))
    got = target.closest(p)
    dxy = np.linalg.norm(p[:, :2] - np.clip(p[:, :2], 0.0, 1.0), axis=1)
    assert got.distances == pytest.approx(np.hypot(p[:, 2], dxy), abs=1e-12)
    foot = np.c_[np.clip(p[:, :2], 0.0, 1.0), np.zeros(len(p))]
    assert got.feet == pytest.approx(foot, abs=1e-12)
    ij = np.minimum((foot[:, :2] * n).astype(int), n - 1)
    i, j = got.faces // n, got.faces % n
    assert np.all((np.abs(i - ij[:, 0]) <= 1) & (np.abs(j - ij[:, 1]) <= 1))  # on a shared edge, either tile
    lo_i, lo_j = i / n - 1e-12, j / n - 1e-12
    assert np.all((foot[:, 0] >= lo_i) & (foot[:, 0] <= (i + 1) / n + 1e-12))
    assert np.all((foot[:, 1] >= lo_j) & (foot[:, 1] <= (j + 1) / n + 1e-12))
    assert got.visits is not None and got.visits.min() >= 1 and got.visits.max() <= 9  # pruned, not n^2 visits


def _tiles_obj(m: int) -> bytes:
    """An m x m vertex grid of the unit square at z = 1e-3 as an OBJ (2 (m-1)^2 triangles)."""
    g = [float(x) for x in np.linspace(0.0, 1.0, m)]
    lines = [f"v {x!r} {y!r} 0.001" for x in g for y in g]
    for a in range(m - 1):
        for b in range(m - 1):
            v = a * m + b + 1
            lines += [f"f {v} {v + m} {v + 1}", f"f {v + m} {v + m + 1} {v + 1}"]
    return ("\n".join(lines) + "\n").encode()


def test_g_work_limits_answer_422_before_the_distances(monkeypatch: pytest.MonkeyPatch) -> None:
    """The faces, the (point, face) pairs and the cost-weighted points are refused before any distance (the
    projection is never called), naming the field; just within the limits the answer is the closed form."""
    n, m = 6, 11
    model = {"bodies": [{"faces": [
        {"surface": {"kind": "bezier", "poles": [[[i / n, j / n, 0.0], [i / n, (j + 1) / n, 0.0]],
                                                 [[(i + 1) / n, j / n, 0.0], [(i + 1) / n, (j + 1) / n, 0.0]]]}}
        for i in range(n) for j in range(n)]}]}
    obj = _tiles_obj(m)
    points = m * m + 2 * (m - 1) ** 2  # vertices + triangle centroids
    pairs = points * n * n
    from surfbridge.converters.ops import project as proj

    calls: list[int] = []
    real = proj.project

    def counted(*a: Any, **k: Any) -> Any:
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(cmp, "project", counted)

    def refused(**limits: int) -> Any:
        with pytest.raises(cmp.InvalidInput) as err:
            compare_job({"model": model, "samples": 3, "format": "obj", "data": obj,
                         "settings": Settings(workers=0, **limits)})
        assert not calls
        return err.value

    e = refused(max_compare_faces=n * n - 1)
    assert e.code == "too_many_faces" and e.field == ("file",) and f"{n * n} faces" in str(e)
    e = refused(max_compare_work=pairs - 1)
    assert e.code == "too_expensive" and e.field == ("file",) and f"{pairs} (point, face) pairs" in str(e)
    out = compare_job({"model": model, "samples": 3, "format": "obj", "data": obj,
                       "settings": Settings(workers=0, max_compare_faces=n * n, max_compare_work=pairs)})
    assert out["artifact_to_definition"]["max"] == pytest.approx(1e-3, rel=1e-12)
    assert out["definition_to_artifact"]["max"] == pytest.approx(1e-3, rel=1e-12)
    assert calls


def test_g_approximate_conversions_weigh_their_measured_cost() -> None:
    """A curved-knot surface (searched on its approximation, polished on its own evaluator: 13 x an exact face's
    cost; a triangular patch's exact but non-affine conversion 2 x) against its own STL: refused before work
    at points x 13 over max_compare_points, naming the file."""
    from surfbridge.converters.constructions.triangular import EXAMPLES as TRI

    assert cmp.projection_cost(cmp.faces_of_surface(engine.build_surface(_plane()))) == 1
    tri = cmp.faces_of_surface(engine.build_surface(TRI["triangular_cubic"][1]()))
    assert cmp.projection_cost(tri) == cmp.COST_MAPPED == 2
    spec = example("curved_knot_tv_9_1")
    s = engine.build_surface(spec)
    knot = cmp.faces_of_surface(s)
    assert knot.faces[0].cost == cmp.COST_APPROXIMATE == cmp.projection_cost(knot) == 13
    stl = engine.export(s, "stl", Settings(), run_check=False).data
    mesh: Any = trimesh.load(io.BytesIO(stl), file_type="stl", process=False, force="mesh")
    points = len(mesh.vertices) + len(mesh.faces)
    with pytest.raises(cmp.InvalidInput) as err:
        compare_job({"surface": spec, "samples": 5, "format": "stl", "data": stl,
                     "settings": Settings(workers=0, max_compare_points=13 * points - 1)})
    assert err.value.code == "too_many_points" and err.value.field == ("file",)
    assert f"{13 * points} weighted points" in str(err.value)
