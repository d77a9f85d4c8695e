"""The command line: convert, check, examples, openapi."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from surfbridge.converters import example, occt
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.service.cli import main


def test_convert_check_and_errors(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    spec = tmp_path / "wave.json"
    spec.write_text(json.dumps(example("nurbs_wave")))
    out = tmp_path / "wave.step"
    assert main(["convert", str(spec), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "cross-check PASSED" in text and "step_roundtrip" in text
    faces = occt.read_step(out.read_bytes())
    ref = BSplineSurface.from_spec(example("nurbs_wave"))
    g = np.linspace(0, 1, 7)
    assert np.abs(faces[0].surface.evaluate_grid(g, g)["points"] - ref.evaluate_grid(g, g)["points"]).max() < 1e-12
    assert main(["check", str(spec), "--json"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["passed"] is True and rep["max_point_deviation"] < 1e-12 * rep["size"]
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**example("nurbs_wave"), "u_mults": [4, 3, 1, 4]}))
    assert main(["check", str(bad)]) == 2
    assert "mult" in capsys.readouterr().err


def test_examples_command_writes_checked_files(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    assert main(["examples", "--out", str(tmp_path), "--formats", "step"]) == 0
    assert "examples passed" in capsys.readouterr().out
    steps = sorted(tmp_path.glob("*.step"))
    assert len(steps) >= 5
    for p in steps:
        assert occt.read_step(p.read_bytes())
        report = json.loads(p.with_suffix(".check.json").read_text())
        assert report["passed"] is True


def test_openapi_command(tmp_path: Path) -> None:
    target = tmp_path / "o.json"
    assert main(["openapi", "-o", str(target)]) == 0
    doc = json.loads(target.read_text())
    assert "/v1/crosscheck" in doc["paths"] and "/v1/export/{format}" in doc["paths"]


def test_operation_command(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    spec = tmp_path / "wave.json"
    spec.write_text(json.dumps(example("nurbs_wave")))
    assert main(["op", "elevate", str(spec), "--args", '{"u_increase": 1, "v_increase": 0}']) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["check"]["passed"] and out["patches"][0]["u_degree"] == 4
    assert main(["op", "analyze", str(spec)]) == 0
    assert "corner_twists" in json.loads(capsys.readouterr().out)
    curve = tmp_path / "iso.step"
    assert main(["op", "isocurve", str(spec), "--args", '{"direction": "v", "at": 0.25}', "-o", str(curve)]) == 0
    back = occt.read_curves_step(curve.read_bytes())
    ref = BSplineSurface.from_spec(example("nurbs_wave"))
    t = np.linspace(0, 1, 9)
    assert np.abs(back[0](t) - ref.evaluate(t, np.full(9, 0.25))["points"]).max() < 1e-12
    assert main(["op", "split", str(spec), "--args", '{"u": 7}']) == 2
