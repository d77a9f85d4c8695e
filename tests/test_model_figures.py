"""Native area and volume of trimmed faces and models (``converters.core.mass``), and the model cross-check.

Oracles: closed forms (a square less a circle, a hemisphere closed by a disc, a cube, a sphere), the
parameter area of a loop by the shoelace formula on a dense polyline, OCCT's ``BRepGProp`` on the built
model (real files from ``../shared/realworld``), and the sign rule of reversed faces.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from surfbridge.converters import occt
from surfbridge.converters.core import mass
from surfbridge.converters.core.mass import face_figures, model_figures
from surfbridge.converters.core.model import Body, Face, Loop, Model, signed_area
from surfbridge.converters.crosscheck import FIGURE_RTOL, crosscheck_model

from .test_models_occt import _circle7, _circle9, _cube, _hemisphere_with_disc, _square_with_hole
from .test_realworld import REALWORLD


@pytest.mark.parametrize("circle", [_circle9, _circle7], ids=["9-point", "7-point"])
@pytest.mark.parametrize("r", [0.1, 0.25, 0.45])
def test_a_square_less_a_circle(circle: Any, r: float) -> None:
    fig = face_figures(_square_with_hole(circle(0.5, 0.5, r)))
    assert fig.area == pytest.approx(1.0 - math.pi * r * r, rel=1e-13, abs=1e-14)


def test_the_loop_integral_is_the_shoelace_area_in_parameters(monkeypatch: pytest.MonkeyPatch) -> None:
    """With f = 1 the face's 'area' is its parameter area: the shoelace area of a dense polyline of the loop."""
    face = Face(_square_with_hole(_circle9(0.5, 0.5, 0.3)).surface, outer=Loop((_circle9(0.45, 0.55, 0.4),)))
    monkeypatch.setattr(mass, "_integrands", lambda s, u, v, c, sign: np.stack([np.ones_like(u), u * v], axis=1))
    got = face_figures(face, scale=1.0).area
    curve = face.outer.curves[0]
    a, b = curve.domain()
    poly = curve.derivatives(np.linspace(a, b, 400_001)[:-1], 0)[:, 0, :2]
    assert got == pytest.approx(signed_area(poly), rel=1e-8)  # the polyline's own error
    assert got == pytest.approx(math.pi * 0.4**2, rel=1e-12)


@pytest.mark.parametrize("radius", [0.5, 2.0, 30.0])
def test_a_hemisphere_closed_by_a_disc(radius: float) -> None:
    faces = _hemisphere_with_disc(radius, (1.0, -2.0, 3.0))
    fig = model_figures(Model((Body("solid", tuple(faces)),)))
    assert fig.faces[0].area == pytest.approx(2 * math.pi * radius**2, rel=1e-12)
    assert fig.faces[1].area == pytest.approx(math.pi * radius**2, rel=1e-12)
    assert fig.body_volumes[0] == pytest.approx(2 / 3 * math.pi * radius**3, rel=1e-11)


def test_a_cube_away_from_the_origin() -> None:
    fig = model_figures(Model((Body("solid", tuple(_cube((10.0, -20.0, 5.0), 2.5))),)))
    assert fig.area == pytest.approx(6 * 2.5**2, rel=1e-14)
    assert fig.volume == pytest.approx(2.5**3, rel=1e-13)
    assert fig.body_areas == (fig.area,)


def test_a_reversed_face_turns_the_volume_and_not_the_area() -> None:
    faces = _cube(side=2.0)
    flipped = [Face(f.surface, reversed=True, name=f.name) for f in faces]
    out, inside = (model_figures(Model((Body("solid", tuple(fs)),))) for fs in (faces, flipped))
    assert inside.area == pytest.approx(out.area, rel=1e-15)
    assert inside.volume == pytest.approx(-out.volume, rel=1e-14)
    assert out.volume == pytest.approx(8.0, rel=1e-13)


def test_only_solids_carry_a_volume() -> None:
    fig = model_figures(Model((Body("shell", tuple(_cube())), Body("solid", tuple(_cube((3, 0, 0)))))))
    assert fig.body_volumes[0] is None
    assert fig.body_volumes[1] == pytest.approx(1.0, rel=1e-13)
    assert fig.volume == pytest.approx(1.0, rel=1e-13)
    assert fig.area == pytest.approx(12.0, rel=1e-14)


def test_the_model_cross_check_compares_native_and_occt_figures() -> None:
    faces = _hemisphere_with_disc(2.0, (0.0, 0.0, 0.0))
    plate = Body("faces", (_square_with_hole(_circle9(0.5, 0.5, 0.25)),))
    model = Model((Body("solid", tuple(faces), name="dome"), plate))
    built = occt.model_shape(model, model.tolerance)
    r = crosscheck_model(model, occt, samples=9, built=built)
    assert r.passed
    kinds = [(f.body, f.face, f.kind) for f in r.face_figures]
    assert kinds == [(0, 0, "hemisphere"), (0, 1, "bezier"), (1, 0, "bezier")]
    for f in r.face_figures:
        assert f.area_occt is not None
        assert f.area == pytest.approx(f.area_occt, rel=1e-9)
    dome, sheet = r.bodies
    assert (dome.kind, dome.name, dome.free_edges, dome.valid) == ("solid", "dome", 0, True)
    assert dome.volume == pytest.approx(16 / 3 * math.pi, rel=1e-11)
    assert dome.volume_occt == pytest.approx(dome.volume, rel=1e-8)
    assert sheet.volume is None and sheet.area == pytest.approx(1 - math.pi / 16, rel=1e-13)
    names = [c.name for c in r.body_checks]
    assert names == [
        *("bodies.0.area", "bodies.0.volume", "bodies.0.free_edges", "bodies.0.valid"),
        *("bodies.1.area", "bodies.1.valid"),
    ]
    assert r.area == pytest.approx(12 * math.pi + 1 - math.pi / 16, rel=1e-12)


def test_a_figure_off_by_more_than_the_tolerance_fails_the_check() -> None:
    model = Model((Body("solid", tuple(_cube())),))
    built = occt.model_shape(model, model.tolerance)
    r = crosscheck_model(model, occt, samples=5, built=built, figure_rtol=1e-30)
    area = next(c for c in r.body_checks if c.name == "bodies.0.area")
    # native and OCCT agree to rounding, but not to 1e-30 unless exactly equal
    assert area.passed == (area.max_deviation <= 1e-30)
    assert r.passed == all(c.passed for c in (*r.checks, *r.body_checks))


@pytest.mark.parametrize("name", ["io1-ug-214.stp", "dm1-id-214.stp", "as1-tu-203.stp", "sphere_Rhino3D_default.igs"])
def test_real_files_native_against_occt(name: str) -> None:
    path = REALWORLD / name
    if not path.is_file():
        pytest.skip(f"{path} missing")
    imp = occt.read_model(path.read_bytes(), "iges" if name.endswith(".igs") else "step")
    built = occt.model_shape(imp.model, imp.model.tolerance)
    fig = model_figures(imp.model)
    assert fig.area == pytest.approx(built.area, rel=1e-8)
    if built.volume:
        assert fig.volume == pytest.approx(built.volume, rel=1e-8)
    for (body, bb), area in zip(zip(imp.model.bodies, built.bodies, strict=True), fig.body_areas, strict=True):
        per_face = bb.face_areas(len(body.faces))
        assert sum(per_face) == pytest.approx(area, rel=1e-8)


def _model_file(tmp_path: Path) -> Path:
    faces = _hemisphere_with_disc(1.0, (0.0, 0.0, 0.0))
    spec = Model((Body("solid", tuple(faces), name="dome"),)).to_spec()
    path = tmp_path / "dome.json"
    path.write_text(json.dumps({"model": spec}))
    return path


def test_http_crosscheck_of_a_model(tmp_path: Path) -> None:
    from fastapi.testclient import TestClient

    from surfbridge.service.app import create_app

    spec = json.loads(_model_file(tmp_path).read_text())
    with TestClient(create_app()) as client:
        client.app.state.pool.wait_ready()  # type: ignore[attr-defined]
        r = client.post("/v1/crosscheck", json={**spec, "samples": 7})
        assert r.status_code == 200, r.text
        out = r.json()
        assert out["passed"] is True
        assert [f["field"] for f in out["faces"]] == ["model.bodies.0.faces.0", "model.bodies.0.faces.1"]
        assert out["faces"][0]["area"] == pytest.approx(2 * math.pi, rel=1e-12)
        assert out["faces"][1]["area"] == pytest.approx(math.pi, rel=1e-12)
        assert out["bodies"][0]["volume"] == pytest.approx(2 / 3 * math.pi, rel=1e-11)
        assert out["volume"]["occt"] == pytest.approx(2 / 3 * math.pi, rel=1e-8)
        assert all(c["passed"] and c["name"].startswith("model.bodies.0.") for c in out["checks"])
        both = client.post("/v1/crosscheck", json={**spec, "surface": {"kind": "bezier", "poles": [[[0, 0, 0]]]}})
        assert both.status_code == 422 and both.json()["code"] == "surface_or_model"
        bad = json.loads(json.dumps(spec))
        bad["model"]["bodies"][0]["faces"][1]["outer"]["curves"].pop()
        r = client.post("/v1/crosscheck", json=bad)
        assert r.status_code == 422
        assert r.json()["field"].startswith("model.bodies.0.faces.1.outer"), r.json()


def test_cli_check_of_a_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from surfbridge.service import cli

    assert cli.main(["check", str(_model_file(tmp_path)), "--samples", "7", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["area"]["native"] == pytest.approx(3 * math.pi, rel=1e-12)
    assert cli.main(["check", str(_model_file(tmp_path)), "--samples", "7"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("PASSED") and "model.bodies.0.volume" in text
    assert FIGURE_RTOL > 0
