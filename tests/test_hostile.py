"""Every known OCCT crash or hang trigger (occt-notes.md) is refused before OCCT: 422 with a code and the field.

The requests go through the HTTP API and the real worker pool: a trigger that reached the kernel would
answer 500 (worker_crashed) or 504 (job_timeout) and show in the pool's counters.
"""

from __future__ import annotations

import copy
import json
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import example
from surfbridge.converters.core import limits
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings

SETTINGS = Settings(workers=1, job_timeout=30.0)


def _wave() -> dict[str, Any]:
    return copy.deepcopy(example("nurbs_wave"))


def _with(path: list[str | int], value: Any) -> dict[str, Any]:
    spec = _wave()
    node: Any = spec
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value
    return spec


def _raw(body: dict[str, Any], **tokens: str) -> str:
    """JSON text with bare NaN / Infinity tokens substituted for placeholder strings (what a hostile client
    sends; Python's json module reads them)."""
    text = json.dumps(body)
    for key, token in tokens.items():
        text = text.replace(json.dumps(key), token)
    return text


def _knots_too_close() -> dict[str, Any]:
    spec = _wave()
    spec["u_knots"][2] = spec["u_knots"][1] + 1e-14
    return spec


def _periodic_few_poles() -> dict[str, Any]:
    spec = _wave()
    spec.update(u_periodic=True, u_knots=[0.0, 0.5, 1.0], u_mults=[1, 1, 1], poles=spec["poles"][:2])
    return spec


def _with_weights(first: Any) -> dict[str, Any]:
    """The wave with unit weights, the first one replaced by ``first``."""
    spec = _wave()
    spec["weights"] = [[1.0] * len(row) for row in spec["poles"]]
    spec["weights"][0][0] = first
    return spec


#: (name, path, JSON text, expected code, expected field)
TRIGGERS: list[tuple[str, str, str, str, str]] = [
    # silent garbage in OCCT (NaN / inf accepted by the constructors, then hangs on STEP read-back)
    (
        "nan pole",
        "/v1/export/step",
        _raw({"surface": _with(["poles", 2, 1, 2], "NAN")}, NAN="NaN"),
        "not_finite",
        "surface.poles.2",
    ),
    (
        "inf pole",
        "/v1/convert",
        _raw({"surface": _with(["poles", 0, 0, 0], "INF")}, INF="-Infinity"),
        "not_finite",
        "surface.poles.0",
    ),
    (
        "nan weight",
        "/v1/export/step",
        _raw({"surface": _with_weights("NAN")}, NAN="NaN"),
        "not_finite",
        "surface.weights.0",
    ),
    (
        "inf knot",
        "/v1/export/iges",
        _raw({"surface": _with(["u_knots", 1], "INF")}, INF="Infinity"),
        "not_finite",
        "surface.u_knots.1",
    ),
    ("knots 1e-14 apart", "/v1/export/step", json.dumps({"surface": _knots_too_close()}), "knots_too_close",
     "surface.u_knots.2"),
    ("periodic, too few poles", "/v1/export/step", json.dumps({"surface": _periodic_few_poles()}), "too_few_poles",
     "surface.poles"),
    ("degree 0", "/v1/convert", json.dumps({"surface": _with(["u_degree"], 0)}), "degree_out_of_range",
     "surface.u_degree"),
    ("degree 26", "/v1/convert", json.dumps({"surface": _with(["v_degree"], 26)}), "degree_out_of_range",
     "surface.v_degree"),
    (
        "negative weight",
        "/v1/export/step",
        json.dumps({"surface": _with_weights(-1.0)}),
        "weight_not_positive",
        "surface.weights.0",
    ),
    (
        "coordinate 1e300",
        "/v1/export/step",
        json.dumps({"surface": _with(["poles", 1, 1, 0], 1e300)}),
        "coordinate_too_large",
        "surface.poles.1",
    ),
    (
        "model below the kernel's tolerance",
        "/v1/export/stl",
        json.dumps({"surface": {"kind": "sphere", "radius": 1e-300}}),
        "length_too_small",
        "surface.radius",
    ),
    # BRepMesh: NaN deflection hangs, 1e-6 ran out of 16 GB, angular <= 1e-3 hangs
    (
        "mesh NaN linear deflection",
        "/v1/export/stl",
        _raw({"surface": _wave(), "mesh": {"linear_deflection": "NAN"}}, NAN="NaN"),
        "schema_greater_than",
        "mesh.linear_deflection",
    ),
    (
        "mesh infinite linear deflection",
        "/v1/export/stl",
        _raw({"surface": _wave(), "mesh": {"linear_deflection": "INF"}}, INF="Infinity"),
        "deflection_too_small",
        "mesh.linear_deflection",
    ),
    (
        "mesh deflection 1e-6",
        "/v1/export/stl",
        json.dumps({"surface": _wave(), "mesh": {"linear_deflection": 1e-6}}),
        "deflection_too_small",
        "mesh.linear_deflection",
    ),
    (
        "mesh relative deflection 1e-8",
        "/v1/export/glb",
        json.dumps({"surface": _wave(), "mesh": {"linear_deflection": 1e-8, "relative": True}}),
        "deflection_too_small",
        "mesh.linear_deflection",
    ),
    (
        "mesh angular 1e-3",
        "/v1/export/obj",
        json.dumps({"surface": _wave(), "mesh": {"angular_deflection": 1e-3}}),
        "angular_deflection_out_of_range",
        "mesh.angular_deflection",
    ),
    (
        "mesh angular NaN",
        "/v1/export/ply",
        _raw({"surface": _wave(), "mesh": {"angular_deflection": "NAN"}}, NAN="NaN"),
        "schema_greater_than",
        "mesh.angular_deflection",
    ),
    # parameters that would extrapolate, or reach OCCT as NaN
    (
        "evaluate NaN parameter",
        "/v1/evaluate",
        _raw({"surface": _wave(), "params": [["NAN", 0.5]]}, NAN="NaN"),
        "not_finite",
        "params",
    ),
    (
        "evaluate outside the domain",
        "/v1/evaluate",
        json.dumps({"surface": _wave(), "params": [[0.5, 0.5], [1.5, 0.5]]}),
        "out_of_domain",
        "params.1",
    ),
    (
        "isocurve at infinity",
        "/v1/operations/isocurve",
        _raw({"surface": _wave(), "direction": "u", "at": "INF", "format": "step"}, INF="Infinity"),
        "not_finite",
        "at",
    ),
    (
        "insert a NaN knot",
        "/v1/operations/insert-knots",
        _raw({"surface": _wave(), "direction": "u", "knots": ["NAN"]}, NAN="NaN"),
        "knot_outside_domain",
        "knots.0",
    ),
    (
        "insert a knot 1e-15 from the end",
        "/v1/operations/insert-knots",
        json.dumps({"surface": _wave(), "direction": "u", "knots": [1e-15]}),
        "knots_too_close",
        "u_knots.1",
    ),
    (
        "elevate past degree 25",
        "/v1/operations/elevate",
        json.dumps({"surface": _wave(), "u_increase": limits.MAX_DEGREE}),
        "degree_out_of_range",
        "u_increase",
    ),
    (
        "split at NaN",
        "/v1/operations/split",
        _raw({"surface": example("twist_net"), "u": "NAN"}, NAN="NaN"),
        "split_outside_domain",
        "u",
    ),
    (
        "sphere of infinite radius",
        "/v1/export/step",
        _raw({"surface": {"kind": "sphere", "radius": "INF"}}, INF="Infinity"),
        "not_finite",
        "surface.radius",
    ),
    # bodies the JSON parser cannot take (recursion) are refused, not crashed on
    ("JSON nested 100k deep", "/v1/convert", "[" * 100_000 + "]" * 100_000, "invalid_body", "body"),
    ("empty body", "/v1/convert", "", "schema_missing", "body"),
]


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(SETTINGS)) as c:
        yield c


@pytest.mark.parametrize(("name", "path", "body", "code", "field"), TRIGGERS, ids=[t[0] for t in TRIGGERS])
def test_trigger_is_refused_before_occt(
    client: TestClient, name: str, path: str, body: str, code: str, field: str
) -> None:
    pool = client.app.state.pool  # type: ignore[attr-defined]
    before = dict(pool.stats)
    r = client.post(path, content=body, headers={"content-type": "application/json"})
    assert r.status_code == 422, (name, r.status_code, r.text[:300])
    assert r.headers["content-type"].startswith("application/problem+json")
    problem = r.json()
    assert (problem["code"], problem["field"]) == (code, field), (name, problem)
    assert problem["request_id"] == r.headers["x-request-id"]
    assert pool.stats["crashes"] == before["crashes"] and pool.stats["timeouts"] == before["timeouts"], name


def _step_with(head: bytes, data: bytes) -> bytes:
    return head + data + b"\nENDSEC;\nEND-ISO-10303-21;\n"


def test_upload_triggers_are_refused_before_the_reader(client: TestClient) -> None:
    """STEP nested 100k deep crashed OCCT's parser (SIGSEGV): refused by the layout checks, like the rest."""
    step = client.post("/v1/export/step", json={"surface": _wave(), "crosscheck": False}).content
    head = step[: step.index(b"DATA;") + 5] + b"\n"
    pool = client.app.state.pool  # type: ignore[attr-defined]
    before = dict(pool.stats)
    cases = {
        "step_too_complex": _step_with(head, b"#1=A(" + b"(" * 100_000 + b")" * 100_000 + b");"),
        "malformed_step": step[: len(step) // 2],
    }
    for code, data in cases.items():
        r = client.post("/v1/import", content=data, headers={"content-type": "application/octet-stream"})
        assert r.status_code == 422, r.text
        assert (r.json()["code"], r.json()["field"]) == (code, "file")
    assert pool.stats["crashes"] == before["crashes"]


def test_a_reader_crash_on_a_checked_file_answers_422_unreadable_file(client: TestClient) -> None:
    """A kernel fault while reading a user's file names the file (422), and the service keeps serving."""
    from surfbridge.service.app import run_upload_job

    pool = client.app.state.pool  # type: ignore[attr-defined]
    from surfbridge.converters import InvalidInput

    with pytest.raises(InvalidInput) as err:
        run_upload_job(pool, "_selftest", {"mode": "crash"})
    assert (err.value.code, err.value.field) == ("unreadable_file", ("file",))
    r = client.post("/v1/convert", json={"surface": _wave()})
    assert r.status_code == 200 and r.json()["exact"] is True


def test_service_still_answers_after_every_trigger(client: TestClient) -> None:
    pool = client.app.state.pool  # type: ignore[attr-defined]
    r = client.post("/v1/export/step", json={"surface": _wave()})
    assert r.status_code == 200 and r.content.startswith(b"ISO-10303-21")
    assert r.headers["x-surfbridge-check-passed"] == "true"
    assert pool.stats["timeouts"] == 0


def test_every_limit_is_documented() -> None:
    """docs/limits.md is generated from the one table of settings and names every Settings field."""
    from dataclasses import fields
    from pathlib import Path

    from surfbridge.service.settings import SETTINGS_DOC, limits_markdown

    text = (Path(__file__).resolve().parents[1] / "docs" / "limits.md").read_text(encoding="utf-8")
    assert text == limits_markdown(), "docs/limits.md drifted: regenerate it from service.settings.limits_markdown()"
    names = [f.name for f in fields(Settings)]
    assert sorted(SETTINGS_DOC) == sorted(names)
    for name in names:
        assert f"`{name}` | `SURFBRIDGE_{name.upper()}`" in text, name
    assert Settings.from_env({"SURFBRIDGE_MAX_TRIANGLES": "123"}).max_triangles == 123


def _grid_bspline(n: int, degree: int, zig: float = 0.0) -> dict[str, Any]:
    """An n x n clamped uniform B-spline on the unit square (z alternates by ``zig``: a wildly curved net)."""
    k = n - degree
    knots = [i / k for i in range(k + 1)]
    mults = [degree + 1] + [1] * (k - 1) + [degree + 1]
    poles = [[[i / (n - 1), j / (n - 1), zig * (-1) ** (i + j)] for j in range(n)] for i in range(n)]
    return {"kind": "bspline", "u_degree": degree, "v_degree": degree, "u_knots": knots, "u_mults": mults,
            "v_knots": knots, "v_mults": mults, "poles": poles}


def _tgrid(n: int) -> dict[str, Any]:
    """A full n x n T-mesh (every vertex on a regular grid)."""
    vertices = [{"s": float(i), "t": float(j), "point": [float(i), float(j), 0.0]} for i in range(n) for j in range(n)]
    edges = [[i * n + j, (i + 1) * n + j] for i in range(n - 1) for j in range(n)]
    edges += [[i * n + j, i * n + j + 1] for i in range(n) for j in range(n - 1)]
    return {"kind": "tspline", "vertices": vertices, "edges": edges}


#: (name, path, body, code, field): valid requests whose cost is over a budget of SETTINGS.
EXPENSIVE: list[tuple[str, str, dict[str, Any], str, str]] = [
    ("evaluate 10^6 points with derivatives", "/v1/evaluate",
     {"surface": _grid_bspline(20, 3), "grid": {"nu": 1000, "nv": 1000}, "derivatives": 2}, "too_expensive", "grid"),
    ("cross-check on 200 samples + 97 knot lines", "/v1/crosscheck",
     {"surface": _grid_bspline(100, 3), "samples": 200}, "too_expensive", "samples"),
    ("convert 260 x 260 poles", "/v1/convert", {"surface": _grid_bspline(260, 3)}, "too_expensive", "surface"),
    ("mesh a wildly curved net at the finest deflection", "/v1/export/stl",
     {"surface": _grid_bspline(100, 3, zig=0.05), "mesh": {"linear_deflection": 2e-4, "angular_deflection": 0.02}},
     "triangle_budget", "mesh.linear_deflection"),
    ("elevate 30 x 30 bicubic by 22", "/v1/operations/elevate",
     {"surface": _grid_bspline(30, 3), "u_increase": 22, "v_increase": 22}, "too_expensive", "u_increase"),
    ("extract 35 x 35 spans of degree 25", "/v1/operations/extract-bezier",
     {"surface": _grid_bspline(60, 25)}, "too_expensive", "surface"),
    ("analyze 15 x 15 spans of degree 25", "/v1/operations/analyze",
     {"surface": _grid_bspline(40, 25)}, "too_expensive", "grid"),
    ("cross-check of a 50 x 50 interpolation (OCCT's approximation oracle)", "/v1/crosscheck",
     {"surface": {"kind": "interpolation", "method": "bspline",
                  "points": [[[i, j, (i * j % 7) / 7] for j in range(50)] for i in range(50)]}},
     "too_expensive", "surface.points"),
    ("a T-mesh of 5,041 vertices", "/v1/convert", {"surface": _tgrid(71)}, "too_expensive", "surface.vertices"),
    # found by fuzzing: 95k triangles in 26 s (relative mode scales the deflection by each edge's box)
    ("relative-mode mesh of a folded skin at angular 0.05", "/v1/export/stl",
     {"surface": {"kind": "skinning", "u_degree": 3, "parametrization": "chord_length", "sections": [
         {"kind": "bezier_curve", "poles": [[0, 0, 0], [1, 0, 0.8], [2, 0, 0.6], [-2.999999999999, 0, 0]]},
         {"kind": "bspline_curve", "degree": 2, "knot_vector": [0, 0, 0, 0.3, 1, 1, 1],
          "poles": [[0, 1, 0.2], [0.8, 1.1, 1.0], [2.2, 0.9, 1.1], [3, 1, 0.1]]},
         {"kind": "bspline_curve", "degree": 2, "knots": [0, 1], "mults": [3, 3],
          "poles": [[0, 2.2, 0], [1.5, 2.2, 1.5], [3, 2.2, 0]], "weights": [1, 0.7071067811865475, 1]},
         {"kind": "bspline_curve", "degree": 3, "knots": [0, 0.5, 1.2, 2], "mults": [4, 1, 1, 4],
          "poles": [[0, 3, 0], [0.5, 3.1, 0.4], [1.2, 3, 0.9], [2.0, 2.9, 0.8], [2.6, 3, 0.3], [3, 3, 0]]}]},
      "mesh": {"relative": True, "linear_deflection": 0.001, "angular_deflection": 0.05}},
     "triangle_budget", "mesh.linear_deflection"),
    ("isocurve checks on 75 pieces of degree 25", "/v1/operations/isocurve",
     {"surface": _grid_bspline(100, 25), "direction": "u", "at": 0.5, "samples": 1000}, "too_expensive", "samples"),
]


@pytest.mark.parametrize(("name", "path", "body", "code", "field"), EXPENSIVE, ids=[t[0] for t in EXPENSIVE])
def test_expensive_requests_are_refused_before_the_work(
    client: TestClient, name: str, path: str, body: dict[str, Any], code: str, field: str
) -> None:
    r = client.post(path, json=body)
    assert r.status_code == 422, (name, r.status_code, r.text[:300])
    assert (r.json()["code"], r.json()["field"]) == (code, field), (name, r.json())


def test_ffd_of_a_large_mesh_by_a_high_degree_lattice_is_refused(client: TestClient) -> None:
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=6)  # 40,962 vertices
    data = sphere.export(file_type="ply")
    lattice = {"origin": [-1, -1, -1], "axes": [[2, 0, 0], [0, 2, 0], [0, 0, 2]], "degrees": [25, 25, 25]}
    r = client.post("/v1/ffd/mesh", files={"file": ("s.ply", data)}, data={"lattice": json.dumps(lattice)})
    assert r.status_code == 422, r.text[:300]
    assert (r.json()["code"], r.json()["field"]) == ("too_expensive", "file")
    small = {**lattice, "degrees": [1, 1, 1]}
    ok = client.post("/v1/ffd/mesh", files={"file": ("s.ply", data)}, data={"lattice": json.dumps(small)})
    assert ok.status_code == 200 and ok.headers["x-surfbridge-vertices"] == str(len(sphere.vertices))
