"""Models over HTTP and the command line: export builds them, import keeps them, the round trip is the same
model, and the library and the API refuse the same bad models with the same code and field."""

from __future__ import annotations

import io
import json
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh
from fastapi.testclient import TestClient

from surfbridge import InvalidInput
from surfbridge.schema import build_model
from surfbridge.service.app import create_app
from surfbridge.service.cli import main
from surfbridge.service.settings import Settings

from .test_model import SQUARE, circle, polygon

R_HOLE = 0.25


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=0))) as c:
        yield c


def holed_plate(name: str = "plate", color: list[float] | None = None) -> dict[str, Any]:
    face: dict[str, Any] = {
        "surface": json.loads(json.dumps(SQUARE)),  # a copy: the tests mutate their models
        "holes": [{"curves": [circle(0.5, 0.5, R_HOLE)]}],
        "name": name,
    }
    if color is not None:
        face["color"] = color
    return {"name": "part", "bodies": [{"kind": "faces", "name": "body", "faces": [face]}]}


def box() -> dict[str, Any]:
    """The unit cube as six bilinear Coons patches (straight boundaries), one solid."""

    def line(a: tuple[float, ...], b: tuple[float, ...]) -> dict[str, Any]:
        return {"kind": "bezier_curve", "poles": [list(a), list(b)]}

    def quad(p00: tuple, p10: tuple, p01: tuple, p11: tuple) -> dict[str, Any]:
        return {
            "surface": {
                "kind": "coons_bilinear",
                "at_u0": line(p00, p01),
                "at_u1": line(p10, p11),
                "at_v0": line(p00, p10),
                "at_v1": line(p01, p11),
            }
        }

    c = [(x, y, z) for x in (0.0, 1.0) for y in (0.0, 1.0) for z in (0.0, 1.0)]
    i = {k: c[k] for k in range(8)}  # index = 4x + 2y + z
    faces = [
        quad(i[0], i[2], i[4], i[6]),  # z = 0
        quad(i[1], i[5], i[3], i[7]),  # z = 1
        quad(i[0], i[4], i[1], i[5]),  # y = 0
        quad(i[2], i[3], i[6], i[7]),  # y = 1
        quad(i[0], i[1], i[2], i[3]),  # x = 0
        quad(i[4], i[6], i[5], i[7]),  # x = 1
    ]
    return {"name": "cube", "bodies": [{"kind": "solid", "name": "cube", "color": [0.8, 0.1, 0.1], "faces": faces}]}


def export(client: TestClient, model: dict[str, Any], fmt: str, **extra: Any) -> Any:
    r = client.post(f"/v1/export/{fmt}", json={"model": model, **extra})
    assert r.status_code == 200, r.text
    return r


def test_a_holed_face_exports_with_its_exact_area(client: TestClient) -> None:
    r = export(client, holed_plate(), "step")
    assert float(r.headers["X-Surfbridge-Area"]) == pytest.approx(1 - math.pi * R_HOLE**2, rel=1e-9)
    assert r.headers["X-Surfbridge-Valid"] == "true" and r.headers["X-Surfbridge-Faces"] == "1"
    assert b"ISO-10303-21" in r.content[:100]


def test_the_box_is_a_solid_of_volume_one_with_its_name_and_color(client: TestClient) -> None:
    r = export(client, box(), "step")
    assert r.headers["X-Surfbridge-Solids"] == "1" and r.headers["X-Surfbridge-Free-Edges"] == "0"
    assert float(r.headers["X-Surfbridge-Volume"]) == pytest.approx(1.0, rel=1e-9)
    assert float(r.headers["X-Surfbridge-Area"]) == pytest.approx(6.0, rel=1e-9)
    text = r.content.decode("latin-1")
    assert "'cube'" in text and "COLOUR_RGB" in text


def test_an_open_solid_is_refused_naming_the_body(client: TestClient) -> None:
    model = box()
    model["bodies"][0]["faces"] = model["bodies"][0]["faces"][:5]
    r = client.post("/v1/export/step", json={"model": model})
    assert r.status_code == 422, r.text
    problem = r.json()
    assert problem["code"] == "solid_not_closed" and problem["field"].startswith("model.bodies.0")
    assert "4 free edge" in problem["detail"]  # the four edges of the missing face


def test_import_keeps_what_export_wrote(client: TestClient) -> None:
    step = export(client, holed_plate(color=[0.1, 0.6, 0.3]), "step").content
    r = client.post("/v1/import", content=step, headers={"content-type": "model/step"})
    assert r.status_code == 200, r.text
    body = r.json()
    model = body["model"]
    faces = [f for b in model["bodies"] for f in b["faces"]]
    assert len(faces) == 1 and len(faces[0].get("holes", [])) == 1
    assert faces[0]["surface"]["kind"] == "bspline"
    # posted back unchanged, it exports to the same model: the same area
    again = export(client, model, "step")
    assert float(again.headers["X-Surfbridge-Area"]) == pytest.approx(1 - math.pi * R_HOLE**2, rel=1e-9)
    assert body["patches"] == [f["surface"] for f in body["faces"]]


def test_the_box_round_trips_as_a_solid(client: TestClient) -> None:
    step = export(client, box(), "step").content
    model = client.post("/v1/import", content=step, headers={"content-type": "model/step"}).json()["model"]
    assert [b["kind"] for b in model["bodies"]] == ["solid"]
    assert len(model["bodies"][0]["faces"]) == 6
    r = export(client, model, "brep")
    assert float(r.headers["X-Surfbridge-Volume"]) == pytest.approx(1.0, rel=1e-9)
    back = client.post("/v1/import", content=r.content, headers={"content-type": "application/octet-stream"})
    assert back.status_code == 200, back.text
    assert back.json()["format"] == "brep" and len(back.json()["model"]["bodies"][0]["faces"]) == 6


def test_the_mesh_has_no_triangle_in_the_hole(client: TestClient) -> None:
    r = export(client, holed_plate(), "stl", mesh={"linear_deflection": 1e-3})
    assert r.status_code == 200, r.text
    assert r.headers["X-Surfbridge-Mesher"] == "native" and "X-Surfbridge-Mesh-Fallback" not in r.headers
    mesh = trimesh.load(io.BytesIO(r.content), file_type="stl")
    centroids = mesh.triangles_center
    assert len(centroids) == int(r.headers["X-Surfbridge-Triangles"]) > 0
    dist = np.linalg.norm(centroids[:, :2] - 0.5, axis=1)
    assert dist.min() >= R_HOLE - 1e-3  # every triangle lies outside the hole (up to the deflection)
    # and the mesh covers the plate: its area is the face's within the chord error of the circle
    assert mesh.area == pytest.approx(1 - math.pi * R_HOLE**2, rel=1e-2)


def test_exactly_one_of_surface_and_model(client: TestClient) -> None:
    for body in ({}, {"surface": SQUARE, "model": holed_plate()}):
        r = client.post("/v1/export/step", json=body)
        assert r.status_code == 422 and r.json()["code"] == "surface_or_model", r.text


@pytest.mark.parametrize(
    "mutate",
    [
        lambda m: m["bodies"][0]["faces"][0]["holes"][0]["curves"][0]["poles"].__setitem__(0, [0.8, 0.55]),
        lambda m: m["bodies"][0]["faces"][0]["holes"].append({"curves": [circle(0.9, 0.5, 0.2)]}),
        lambda m: m["bodies"][0]["faces"][0].update(outer=polygon([(0, 0), (0.4, 0), (0.4, 0.4), (0, 0.4)])),
        lambda m: m["bodies"][0].update(kind="lump"),
        lambda m: m["bodies"][0]["faces"][0].update(color=[2, 0, 0]),
        lambda m: m["bodies"][0]["faces"][0]["surface"].update(poles="x"),
        lambda m: m.update(colour=1),
    ],
)
def test_bad_models_are_refused_alike_by_http_and_the_library(client: TestClient, mutate: Any) -> None:
    model = holed_plate()
    mutate(model)
    r = client.post("/v1/export/step", json={"model": model})
    assert r.status_code == 422, r.text
    with pytest.raises(InvalidInput) as err:
        build_model(model)
    field = ".".join(map(str, err.value.field))
    assert (r.json()["code"], r.json()["field"]) == (err.value.code, f"model.{field}" if field else "model")


def test_cli_import_and_convert(tmp_path: Path, client: TestClient, capsys: pytest.CaptureFixture[str]) -> None:
    step = tmp_path / "part.step"
    step.write_bytes(export(client, box(), "step").content)
    model_json = tmp_path / "model.json"
    assert main(["import", str(step), "-o", str(model_json)]) == 0
    assert "1 bodies (1 solids), 6 faces, 0 holes" in capsys.readouterr().out
    model = json.loads(model_json.read_text())
    assert [b["kind"] for b in model["bodies"]] == ["solid"]
    out = tmp_path / "again.step"
    assert main(["convert", str(model_json), "-o", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "volume: 1.0" in printed or "volume: 0.99999" in printed
    assert out.read_bytes().startswith(b"ISO-10303-21")
