"""The HTTP contract end to end through the FastAPI app (TestClient, in process)."""

from __future__ import annotations

import io
import json
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge import build
from surfbridge.converters import example, occt
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings

from .conftest import random_nurbs, spec_build

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(max_body_bytes=4 * 1024 * 1024, workers=1))) as c:
        yield c


def _problem(r, status: int, code: str | None = None, field: str | None = None) -> dict:  # type: ignore[no-untyped-def]
    assert r.status_code == status, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    body = r.json()
    assert body["status"] == status and body["detail"] and body["title"]
    if code is not None:
        assert body["code"] == code, body
    if field is not None:
        assert body["field"] == field, body
    return body


def test_health_version_examples(client: TestClient) -> None:
    assert client.get("/healthz").json() == {"status": "ok"}
    v = client.get("/v1/version").json()
    assert v["occt"][:1] in ("7", "8") and v["python"].startswith("3.") and v["surfbridge"]
    names = [e["name"] for e in client.get("/v1/examples").json()]
    assert "hemisphere_bezier" in names and len(names) >= 5
    spec = client.get("/v1/examples/hemisphere_bezier").json()
    assert spec["kind"] == "bezier" and len(spec["poles"]) == 4
    _problem(client.get("/v1/examples/nope"), 404, "not_found")


def test_evaluate_params_and_grid_agree_with_numpy(client: TestClient, rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 3, 4)
    uv = rng.uniform(size=(50, 2))
    r = client.post(
        "/v1/evaluate", json={"surface": s.to_spec(), "params": uv.tolist(), "derivatives": 2, "normals": True}
    )
    assert r.status_code == 200, r.text
    body = r.json()
    ref = s.evaluate(uv[:, 0], uv[:, 1], 2, normals=True)
    for key in ("points", "du", "dv", "duu", "duv", "dvv", "normals"):
        assert np.allclose(body[key], ref[key], atol=1e-12 * max(1, np.abs(ref[key]).max())), key
    assert np.allclose(np.linalg.norm(body["normals"], axis=1), 1.0)
    g = client.post("/v1/evaluate", json={"surface": s.to_spec(), "grid": {"nu": 4, "nv": 3}}).json()
    assert g["grid"] == {"nu": 4, "nv": 3} and len(g["points"]) == 12
    p = np.array(g["params"])
    assert p[0].tolist() == [0, 0] and p[-1].tolist() == [1, 1]
    assert np.allclose(g["points"], s.evaluate(p[:, 0], p[:, 1])["points"], atol=1e-13)


def test_evaluate_domain_rule_and_clamp(client: TestClient) -> None:
    spec = example("bilinear_saddle")
    _problem(
        client.post("/v1/evaluate", json={"surface": spec, "params": [[0.5, 0.5], [1.5, 0.2]]}),
        422,
        "out_of_domain",
        "params.1",
    )
    r = client.post("/v1/evaluate", json={"surface": spec, "params": [[1.5, 0.2]], "clamp": True}).json()
    assert r["params"] == [[1.0, 0.2]]
    assert np.allclose(r["points"], build(spec).evaluate([1.0], [0.2])["points"])
    _problem(client.post("/v1/evaluate", json={"surface": spec}), 422, "params_or_grid")


@pytest.mark.parametrize(
    ("patch", "code", "field"),
    [
        ({"poles": [[[0, 0, 0]], [[1, 0, 0], [2, 0, 0]]]}, "ragged_array", "surface.poles"),
        ({"u_knots": [0, 0.5, 0.4, 1], "u_mults": [3, 1, 1, 3]}, "knots_not_increasing", "surface.u_knots.2"),
        ({"u_mults": [3, 2, 3]}, "mults_poles_mismatch", "surface.u_mults"),
        ({"u_mults": [2, 3, 2]}, "mult_out_of_range", "surface.u_mults.1"),
        ({"weights": [[1, 1], [1, 1], [0, 1], [1, 1]]}, "weight_not_positive", "surface.weights.2"),
        ({"u_degree": 0}, "degree_out_of_range", "surface.u_degree"),
        ({"v_degree": 30}, "degree_out_of_range", "surface.v_degree"),
        ({"kind": "nurbs"}, "schema_union_tag_invalid", "surface"),
        ({"u_degree": "two"}, "schema_int_type", "surface.u_degree"),
        ({"colour": "red"}, "schema_extra_forbidden", "surface.colour"),
    ],
)
def test_bad_surfaces_are_422_naming_the_field(client: TestClient, patch: dict, code: str, field: str) -> None:
    spec = {
        "kind": "bspline",
        "u_degree": 2,
        "v_degree": 1,
        "u_knots": [0, 0.5, 1],
        "u_mults": [3, 1, 3],
        "v_knots": [0, 1],
        "v_mults": [2, 2],
        "poles": np.zeros((4, 2, 3)).tolist(),
    }
    spec.update(patch)
    for path in ("/v1/evaluate", "/v1/convert", "/v1/crosscheck", "/v1/export/step"):
        body = {"surface": spec, "params": [[0, 0]]} if path == "/v1/evaluate" else {"surface": spec}
        _problem(client.post(path, json=body), 422, code, field)


def test_nan_in_json_is_refused(client: TestClient) -> None:
    raw = '{"surface": {"kind": "bezier", "poles": [[[0,0,0],[1,0,NaN]],[[0,1,0],[1,1,1]]]}}'
    r = client.post("/v1/convert", content=raw, headers={"content-type": "application/json"})
    _problem(r, 422, "not_finite", "surface.poles.0")


def test_body_limit_is_413(client: TestClient) -> None:
    big = json.dumps({"surface": {"kind": "bezier", "poles": np.zeros((600, 600, 3)).tolist()}})
    assert len(big) > 4 * 1024 * 1024
    _problem(
        client.post("/v1/convert", content=big, headers={"content-type": "application/json"}), 413, "payload_too_large"
    )


def test_convert_is_exact_bspline(client: TestClient) -> None:
    r = client.post("/v1/convert", json={"surface": example("hemisphere_bezier")}).json()
    assert r["exact"] is True and r["max_error"] == 0.0 and len(r["patches"]) == 1
    p = spec_build(BSplineSurface, r["patches"][0])
    g = np.linspace(0, 1, 9)
    pts = p.evaluate_grid(g, g)["points"]
    assert np.abs(np.sum(pts**2, axis=-1) - 1).max() < 1e-14
    assert p.u_mults.tolist() == [4, 4]


def test_crosscheck_report(client: TestClient, rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 5, 3)
    r = client.post("/v1/crosscheck", json={"surface": s.to_spec(), "step_roundtrip": True})
    assert r.status_code == 200, r.text
    rep = r.json()
    assert rep["passed"] is True, rep
    names = {c["name"] for c in rep["checks"]}
    assert {"points", "du", "dv", "normals", "op_elevate", "op_insert_knot", "op_segment", "step_roundtrip"} <= names
    assert rep["max_point_deviation"] <= 1e-12 * rep["size"]
    assert rep["samples"] >= 21 * 21
    assert rep["occt_version"][:1] in ("7", "8")


def test_crosscheck_deviation_map(client: TestClient) -> None:
    """The per-sample map: one entry per sample, its max is the report's, its points lie on the sphere."""
    spec = example("hemisphere_bezier")
    plain = client.post("/v1/crosscheck", json={"surface": spec, "samples": 9, "operations": False}).json()
    assert plain["deviation_map"] is None
    rep = client.post(
        "/v1/crosscheck", json={"surface": spec, "samples": 9, "operations": False, "deviation_map": True}
    ).json()
    m = rep["deviation_map"]
    assert len(m["u"]) == len(m["v"]) == len(m["points"]) == len(m["deviation"]) == rep["samples"] >= 81
    assert max(m["deviation"]) == rep["max_point_deviation"]
    # each deviation is |native - OCCT| at its sample: recomputed here with OCCT on the converted patch
    patch = build(spec).to_bspline().patches[0]
    theirs = occt.evaluate(patch, np.asarray(m["u"]), np.asarray(m["v"]), 0)[:, 0, 0]
    expected = np.linalg.norm(np.asarray(m["points"]) - theirs, axis=1)
    assert np.array_equal(np.asarray(m["deviation"]), expected)
    pts = np.asarray(m["points"])
    # the hemisphere of the example is centred at the origin: every native sample is at the same distance
    r = np.linalg.norm(pts, axis=1)
    assert np.abs(r - r[0]).max() <= 1e-13 * r[0]
    assert r[0] > 0.1
    # the parameters are the samples of the domain (boundaries included)
    assert min(m["u"]) == 0.0 and max(m["u"]) == 1.0 and min(m["v"]) == 0.0 and max(m["v"]) == 1.0


def test_export_formats(client: TestClient) -> None:
    spec = example("nurbs_wave")
    for fmt, magic in (
        ("step", b"ISO-10303-21"),
        ("iges", None),
        ("brep", b"CASCADE Topology"),
        ("stl", None),
        ("obj", b"v "),
        ("glb", b"glTF"),
        ("ply", b"ply"),
    ):
        r = client.post(f"/v1/export/{fmt}", json={"surface": spec})
        assert r.status_code == 200, (fmt, r.text[:300])
        assert f'.{fmt}"' in r.headers["content-disposition"]
        assert float(r.headers["x-surfbridge-max-deviation"]) < 1e-9
        if magic is not None:
            assert magic in r.content[:200], fmt
    r = client.post("/v1/export/step", json={"surface": spec, "schema": "AP242"})
    assert b"AP242" in r.content[:2000]
    _problem(client.post("/v1/export/dwg", json={"surface": spec}), 422, "schema_enum", "format")
    _problem(
        client.post("/v1/export/stl", json={"surface": spec, "mesh": {"linear_deflection": 1e-9}}),
        422,
        "deflection_too_small",
        "mesh.linear_deflection",
    )
    _problem(
        client.post("/v1/export/stl", json={"surface": spec, "mesh": {"angular_deflection": 1e-4}}),
        422,
        "angular_deflection_out_of_range",
        "mesh.angular_deflection",
    )


def test_stl_vertices_lie_on_the_surface(client: TestClient) -> None:
    import trimesh

    spec = example("hemisphere_bezier")
    r = client.post("/v1/export/stl", json={"surface": spec, "mesh": {"linear_deflection": 1e-3}})
    m = trimesh.load(io.BytesIO(r.content), file_type="stl")
    assert len(m.faces) == int(r.headers["x-surfbridge-triangles"]) > 100
    radius = np.linalg.norm(m.vertices, axis=1)
    assert np.abs(radius - 1).max() < 1e-6  # STL stores float32
    centroid_r = np.linalg.norm(m.triangles_center, axis=1)
    assert (1 - centroid_r).max() <= 1e-3 + 1e-6


def test_step_export_then_import_round_trip(client: TestClient, rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 4, 3)
    step = client.post("/v1/export/step", json={"surface": s.to_spec()}).content
    r = client.post("/v1/import", content=step, headers={"content-type": "application/octet-stream"})
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["format"] == "step" and len(body["patches"]) == 1
    back = spec_build(BSplineSurface, body["patches"][0])
    g = np.linspace(0, 1, 15)
    assert np.abs(back.evaluate_grid(g, g)["points"] - s.evaluate_grid(g, g)["points"]).max() <= 1e-12 * s.size()
    assert back.weights is not None and np.allclose(back.weights, s.weights, rtol=1e-12)
    files = {"file": ("s.step", step, "application/step")}
    assert client.post("/v1/import", files=files).json()["patches"] == body["patches"]
    _problem(client.post("/v1/import", content=b"garbage" * 20), 422, "bad_file", "file")
    _problem(client.post("/v1/import", content=step[: len(step) // 3]), 422, "malformed_step", "file")


def test_operations(client: TestClient, rng: np.random.Generator) -> None:
    bez = example("twist_net")
    r = client.post("/v1/operations/split", json={"surface": bez, "u": 0.3, "v": 0.6}).json()
    assert len(r["patches"]) == 4 and all(p["kind"] == "bezier" for p in r["patches"])
    assert r["check"]["passed"] and r["check"]["max_deviation_from_input"] <= 1e-12
    s = random_nurbs(rng, 3, 3)
    for op, extra in (
        ("split", {"u": 0.45}),
        ("split", {"u": 0.3, "v": 0.7}),
        ("elevate", {"u_increase": 1}),
        ("insert-knots", {"direction": "v", "knots": [0.33, 0.66], "times": [2, 1]}),
        ("extract-bezier", {}),
    ):
        r = client.post(f"/v1/operations/{op}", json={"surface": s.to_spec(), **extra})
        assert r.status_code == 200, (op, r.text)
        c = r.json()["check"]
        assert c["passed"], (op, c)
        assert c["max_deviation_from_input"] <= 1e-12 * s.size() * 10
        assert c["occt_pole_deviation"] <= 1e-12 * s.size() * 10
    _problem(client.post("/v1/operations/split", json={"surface": s.to_spec(), "u": 1.0}), 422, "split_outside_domain")
    _problem(
        client.post("/v1/operations/insert-knots", json={"surface": s.to_spec(), "direction": "u", "knots": [2.0]}),
        422,
        "knot_outside_domain",
    )
    _problem(client.post("/v1/operations/frobnicate", json={}), 404)


def test_committed_openapi_matches_the_app() -> None:
    from surfbridge.service.cli import openapi_json

    committed = (ROOT / "openapi" / "openapi.json").read_text(encoding="utf-8")
    assert committed == openapi_json(), "openapi/openapi.json drifted: run `surfbridge openapi`"


@pytest.mark.parametrize("name", [e for e in __import__("surfbridge").converters.example_names()])
def test_every_example_over_http(client: TestClient, name: str) -> None:
    spec = client.get(f"/v1/examples/{name}").json()
    rep = client.post("/v1/crosscheck", json={"surface": spec, "samples": 11}).json()
    assert rep["passed"] is True, rep
    bound = 1e-12 * rep["size"] if rep["exact"] else 1.1 * rep["max_error"] + 1e-12 * rep["size"]
    assert rep["max_point_deviation"] <= bound
    step = client.post("/v1/export/step", json={"surface": spec})
    assert step.status_code == 200 and step.content.startswith(b"ISO-10303-21")
    back = client.post("/v1/import", content=step.content).json()
    assert len(back["patches"]) == rep["patches"]
    stl = client.post("/v1/export/stl", json={"surface": spec})
    assert stl.status_code == 200 and int(stl.headers["x-surfbridge-triangles"]) > 0


def test_closed_sphere_exports_a_solid_and_a_watertight_mesh(client: TestClient) -> None:
    import trimesh

    for method in ("revolution", "octants", "hemispheres"):
        spec = {"kind": "sphere", "radius": 2.0, "center": [1, 0, -1], "method": method}
        step = client.post("/v1/export/step", json={"surface": spec, "solid": True})
        assert step.status_code == 200, step.text
        assert b"MANIFOLD_SOLID_BREP" in step.content
        stl = client.post("/v1/export/stl", json={"surface": spec, "solid": True})
        m = trimesh.load(io.BytesIO(stl.content), file_type="stl", process=True, validate=True)
        assert m.is_watertight, method
        assert np.abs(np.linalg.norm(m.vertices - [1, 0, -1], axis=1) - 2.0).max() < 1e-5
        # an inscribed mesh within the stated deflection d: (4/3)π(r-d)³ <= volume <= (4/3)π r³
        d = float(stl.headers["x-surfbridge-linear-deflection"])
        assert 4 / 3 * np.pi * (2 - d) ** 3 <= m.volume <= 4 / 3 * np.pi * 8 * (1 + 1e-9)


def test_open_surface_cannot_be_a_solid(client: TestClient) -> None:
    r = client.post("/v1/export/step", json={"surface": example("hemisphere_bezier"), "solid": True})
    body = _problem(r, 422)
    assert body["field"] == "solid"


@pytest.mark.parametrize(
    ("spec", "code", "field"),
    [
        ({"kind": "torus", "major_radius": 1.0, "minor_radius": 2.0}, "not_ring_torus", "surface.minor_radius"),
        ({"kind": "sphere", "radius": -1.0}, "schema_greater_than", "surface.radius"),
        (
            {"kind": "revolution", "generatrix": {"kind": "bezier_curve", "poles": [[-1, 0, 0], [1, 0, 1]]}},
            "generatrix_crosses_axis",
            None,
        ),
        (
            {"kind": "interpolation", "points": np.zeros((3, 3, 3)).tolist(), "u_params": [0, 0.5, 0.5]},
            "repeated_params",
            None,
        ),
        (
            {"kind": "skinning", "sections": [{"kind": "bezier_curve", "poles": [[0, 0, 0], [1, 0, 0]]}]},
            "schema_too_short",
            "surface.sections",
        ),
    ],
)
def test_bad_constructions_are_422(client: TestClient, spec: dict, code: str, field: str | None) -> None:
    body = _problem(client.post("/v1/convert", json={"surface": spec}), 422, code)
    if field is not None:
        assert body["field"] == field
    else:
        assert body["field"].startswith("surface.")


def test_tspline_refine_keeps_the_surface(client: TestClient) -> None:
    from surfbridge.converters.constructions.tspline import TSplineSurface

    spec = example("tspline_one_junction")
    old = build(spec)
    (s0, s1), (t0, t1) = old.domain()
    ins = [[0.5 * (s0 + s1) + 0.01, 0.5 * (t0 + t1) + 0.02]]
    r = client.post("/v1/operations/tspline-refine", json={"surface": spec, "insert": ins})
    assert r.status_code == 200, r.text
    body = r.json()
    new = build(body["surface"])
    assert isinstance(new, TSplineSurface)
    assert body["report"]["vertices_after"] > body["report"]["vertices_before"] == len(spec["vertices"])
    u, v = old.samples(15)
    assert np.abs(new.evaluate(u, v)["points"] - old.evaluate(u, v)["points"]).max() <= 1e-12 * old.size()
    assert body["report"]["max_deviation"] <= 1e-12 * old.size()
    _problem(
        client.post("/v1/operations/tspline-refine", json={"surface": spec, "insert": [[s1 + 5, t0]]}),
        422,
        "outside_domain",
        "insert.0",
    )


def test_ffd_mesh_upload_round_trip(client: TestClient) -> None:
    import trimesh

    from surfbridge.converters.constructions.ffd import deform_points
    from surfbridge.schema import build_lattice

    lattice = {
        "origin": [0, 0, 0],
        "axes": [[2, 0, 0], [0, 2, 0], [0, 0, 2]],
        "degrees": [2, 1, 1],
        "displacements": [{"index": [1, 1, 1], "offset": [0, 0, 0.5]}],
    }
    box = trimesh.creation.box(extents=[1, 1, 1])
    box.apply_translation([1, 1, 1])
    for fmt in ("stl", "obj", "ply"):
        data = box.export(file_type=fmt)
        data = data.encode() if isinstance(data, str) else data
        r = client.post("/v1/ffd/mesh", files={"file": (f"box.{fmt}", data)}, data={"lattice": json.dumps(lattice)})
        assert r.status_code == 200, r.text
        back = trimesh.load(io.BytesIO(r.content), file_type=fmt, process=False, force="mesh")
        src = trimesh.load(io.BytesIO(data), file_type=fmt, process=False, force="mesh")
        expect = deform_points(build_lattice(lattice), np.asarray(src.vertices, dtype=float))
        assert len(back.faces) == len(src.faces)
        assert np.abs(np.asarray(back.vertices) - expect).max() < 1e-5  # STL stores float32
        assert float(r.headers["x-surfbridge-max-displacement"]) > 0.01
    bad = {**lattice, "axes": [[1, 0, 0], [2, 0, 0], [0, 0, 1]]}
    r = client.post("/v1/ffd/mesh", files={"file": ("box.stl", b"solid x")}, data={"lattice": json.dumps(bad)})
    _problem(r, 422, "degenerate_lattice")
    r = client.post("/v1/ffd/mesh", files={"file": ("box.stl", b"\x00" * 10)}, data={"lattice": json.dumps(lattice)})
    _problem(r, 422, "bad_file", "file")


def test_triangular_and_isocurve_and_analyze_over_http(client: TestClient) -> None:
    spec = example("triangular_octant_quartic")
    r = client.post("/v1/evaluate", json={"surface": spec, "params": [[0.2, 0.3, 0.5]]})
    assert r.status_code == 200, r.text
    assert np.allclose(r.json()["points"], [[0.3567180611145, 0.5093370228232, 0.7831526173463]], atol=1e-12)
    _problem(client.post("/v1/evaluate", json={"surface": spec, "params": [[0.2, 0.3, 0.6]]}), 422, "barycentric_sum")
    _problem(client.post("/v1/evaluate", json={"surface": spec, "params": [[0.7, 0.6]]}), 422, "out_of_domain")
    g = client.post("/v1/evaluate", json={"surface": spec, "grid": {"nu": 5, "nv": 4}}).json()
    assert np.abs(np.linalg.norm(g["points"], axis=1) - 1).max() < 1e-14
    a = client.post("/v1/operations/analyze", json={"surface": example("triangular_convexity_counterexample")})
    assert a.status_code == 200, a.text
    assert a.json()["triangular"]["functional"] is True
    iso = client.post("/v1/operations/isocurve", json={"surface": example("nurbs_wave"), "direction": "u", "at": 0.3})
    assert iso.status_code == 200, iso.text
    body = iso.json()
    assert body["passed"] and body["occt"]["max_pole_deviation"] <= 1e-12 * body["size"]
    from surfbridge.schema import build_curve

    c = build_curve(body["curves"][0])
    t = np.linspace(0, 1, 7)
    ref = build(example("nurbs_wave")).evaluate(np.full(7, 0.3), t)["points"]
    assert np.abs(c(t) - ref).max() < 1e-12
    for fmt in ("step", "iges"):
        f = client.post(
            "/v1/operations/isocurve",
            json={"surface": example("nurbs_wave"), "direction": "u", "at": 0.3, "format": fmt},
        )
        assert f.status_code == 200, f.text
        reader = occt.read_curves_step if fmt == "step" else occt.read_curves_iges
        back = reader(f.content)
        assert len(back) == len(body["curves"])
        assert np.abs(back[0](t) - ref).max() < 1e-12
    _problem(
        client.post("/v1/operations/isocurve", json={"surface": example("nurbs_wave"), "direction": "u", "at": 1.5}),
        422,
        "out_of_domain",
        "at",
    )


def test_tspline_skinning_report_over_http(client: TestClient) -> None:
    spec = example("tspline_skinning_six_sections")
    r = client.post("/v1/operations/analyze", json={"surface": spec, "grid": 5, "directions": 16})
    assert r.status_code == 200, r.text
    rep = r.json()["skinning"]
    assert rep is not None
    text = json.dumps(rep)
    assert "nurbs" in text.lower()


@pytest.mark.parametrize(
    ("path", "body", "code"),
    [
        # found by fuzzing: models below OCCT's absolute tolerances used to answer 500
        (
            "/v1/operations/analyze",
            {"surface": {"kind": "hemisphere", "radius": 5.688493938133489e-161}},
            "length_too_small",
        ),
        (
            "/v1/export/stl",
            {
                "surface": {
                    "kind": "torus",
                    "method": "nine_point",
                    "major_radius": 5.96e-08,
                    "minor_radius": 2.888103434613304e-126,
                },
                "mesh": {"relative": True},
            },
            "length_too_small",
        ),
        (
            "/v1/export/stl",
            {"surface": {"kind": "bezier", "poles": (np.arange(12).reshape(2, 2, 3) * 1e-9).tolist()}},
            "model_too_small",
        ),
        ("/v1/crosscheck", {"surface": {"kind": "bezier", "poles": np.zeros((2, 2, 3)).tolist()}}, "model_too_small"),
    ],
)
def test_models_too_small_for_the_kernel_are_422(client: TestClient, path: str, body: dict, code: str) -> None:
    _problem(client.post(path, json=body), 422, code)


def test_geometry_the_kernel_refuses_is_422_not_500(client: TestClient) -> None:
    # a torus of aspect 1e-14: valid numbers, but OCCT cannot build a valid face from it
    spec = {"kind": "torus", "major_radius": 9e8, "minor_radius": 1e-5}
    body = _problem(client.post("/v1/export/step", json={"surface": spec}), 422)
    assert body["field"] == "surface" and body["code"].startswith(("invalid_", "occt_", "mesh_"))


def _stl_vertices(data: bytes) -> np.ndarray:
    import trimesh

    m = trimesh.load(io.BytesIO(data), file_type="stl", process=False)
    return np.asarray(m.vertices, dtype=np.float64)


def test_export_mesh_native_by_default_with_its_certified_bound(client: TestClient) -> None:
    spec = {"kind": "sphere", "radius": 2.0, "center": [1.0, -0.5, 0.25], "method": "octants"}
    r = client.post("/v1/export/stl", json={"surface": spec, "mesh": {"linear_deflection": 0.01}})
    assert r.status_code == 200, r.text
    assert r.headers["X-Surfbridge-Mesher"] == "native"
    bound = float(r.headers["X-Surfbridge-Mesh-Bound"])
    assert 0.0 < bound <= 0.01
    assert r.headers["X-Surfbridge-Mesh-Free-Edges"] == "0"  # a closed sphere: watertight
    pts = _stl_vertices(r.content)
    radius = np.linalg.norm(pts - np.array([1.0, -0.5, 0.25]), axis=1)
    assert np.abs(radius - 2.0).max() <= 1e-6  # STL stores float32
    # chord midpoints (inside the sphere) stay within the bound of it
    tri = pts.reshape(-1, 3, 3)
    mid = 0.5 * (tri[:, 0] + tri[:, 1])
    sag = 2.0 - np.linalg.norm(mid - np.array([1.0, -0.5, 0.25]), axis=1)
    assert sag.max() <= bound + 1e-6 and sag.max() > 0.1 * bound
    assert int(r.headers["X-Surfbridge-Triangles"]) == tri.shape[0]


def test_export_mesh_mesher_choice(client: TestClient) -> None:
    spec = example("hemisphere_bezier")
    r = client.post("/v1/export/stl", json={"surface": spec, "mesh": {"angular_deflection": 0.3}})
    assert r.status_code == 200 and r.headers["X-Surfbridge-Mesher"] == "brepmesh"
    assert "X-Surfbridge-Mesh-Bound" not in r.headers
    r = client.post("/v1/export/stl", json={"surface": spec, "mesh": {"mesher": "brepmesh"}})
    assert r.status_code == 200 and r.headers["X-Surfbridge-Mesher"] == "brepmesh"
    bad = client.post("/v1/export/stl", json={"surface": spec, "mesh": {"mesher": "native", "relative": True}})
    _problem(bad, 422, "unsupported_option", "mesh.relative")
    open_solid = client.post("/v1/export/stl", json={"surface": spec, "solid": True, "mesh": {"mesher": "native"}})
    _problem(open_solid, 422, "not_closed", "solid")


def test_evaluate_evaluator_choice(client: TestClient) -> None:
    spec = example("torus_7")
    body = {"surface": spec, "grid": {"nu": 9, "nv": 7}, "derivatives": 1, "normals": True}
    auto = client.post("/v1/evaluate", json=body).json()
    native = client.post("/v1/evaluate", json={**body, "evaluator": "native"}).json()
    for key in ("points", "du", "dv", "normals"):
        a, b = np.asarray(auto[key]), np.asarray(native[key])
        assert a.shape == b.shape == (63, 3)
        assert np.abs(a - b).max() <= 1e-12 * max(1.0, float(np.abs(b).max())), key
    patches = client.post("/v1/evaluate", json={**body, "evaluator": "patches"}).json()
    assert np.abs(np.asarray(patches["points"]) - np.asarray(native["points"])).max() <= 1e-12 * 8
    tri = example("triangular_convexity_counterexample")
    grid_tri = client.post("/v1/evaluate", json={"surface": tri, "grid": {"nu": 3, "nv": 3}, "evaluator": "patches"})
    _problem(grid_tri, 422, "no_exact_patches", "evaluator")
    r = client.post("/v1/evaluate", json={"surface": tri, "params": [[0.2, 0.3]], "evaluator": "patches"})
    _problem(r, 422, "no_exact_patches", "evaluator")
