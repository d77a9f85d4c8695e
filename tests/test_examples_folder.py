"""The files in examples/: every surface file builds through the library and converts identically
over HTTP; the library script runs and writes files OCCT reads back."""

from __future__ import annotations

import json
import runpy
import sys
from pathlib import Path

import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge import build, occt
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
SURFACES = sorted(p for p in EXAMPLES.glob("*.json") if "surface" not in json.loads(p.read_text()))


def test_the_folder_has_surface_files_and_a_request() -> None:
    assert len(SURFACES) >= 4
    assert (EXAMPLES / "export_request.json").is_file()


@pytest.mark.parametrize("path", SURFACES, ids=[p.stem for p in SURFACES])
def test_every_surface_file_builds_and_passes_the_crosscheck(path: Path, kernel) -> None:  # type: ignore[no-untyped-def]
    from surfbridge import crosscheck

    s = build(json.loads(path.read_text(encoding="utf-8")))
    report = crosscheck(s, kernel, samples=9)
    assert report.passed, [c for c in report.checks if not c.passed]
    assert report.max_point_deviation <= 1e-9 * s.size()


def test_the_export_request_answers_a_step_file() -> None:
    body = json.loads((EXAMPLES / "export_request.json").read_text(encoding="utf-8"))
    with TestClient(create_app(Settings(workers=0))) as client:
        r = client.post("/v1/export/step", json=body)
    assert r.status_code == 200, r.text
    faces = occt.read_step(r.content)
    s = build(body["surface"])
    assert len(faces) == len(s.to_bspline().patches)
    u = np.linspace(0.1, 0.9, 5)
    got = occt.evaluate(faces[0].surface, u, u, 0)[:, 0, 0]
    want = s.to_bspline().patches[0].derivatives(u, u, 0)[:, 0, 0]
    assert np.abs(got - want).max() <= 1e-9 * s.size()


def test_the_library_script_writes_step_and_stl(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    spec = EXAMPLES / "hemisphere.json"
    monkeypatch.setattr(sys, "argv", ["library.py", str(spec), str(tmp_path)])
    with pytest.raises(SystemExit) as done:
        runpy.run_path(str(EXAMPLES / "library.py"), run_name="__main__")
    assert done.value.code == 0
    faces = occt.read_step((tmp_path / "hemisphere.step").read_bytes())
    assert len(faces) == len(build(json.loads(spec.read_text())).to_bspline().patches)
    stl = (tmp_path / "hemisphere.stl").read_bytes()
    import trimesh

    mesh = trimesh.load(trimesh.util.wrap_as_stream(stl), file_type="stl")
    radius = json.loads(spec.read_text()).get("radius", 1.0)
    center = np.asarray(json.loads(spec.read_text()).get("center", [0, 0, 0]), dtype=float)
    r = np.linalg.norm(mesh.vertices - center, axis=1)
    assert np.abs(r - radius).max() <= 2e-3 * radius  # vertices on the sphere (mesh deflection 1e-3 x size)
