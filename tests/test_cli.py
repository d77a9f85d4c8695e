"""The command line: convert, check, examples, op, serve, openapi; its exit codes, errors, stdin/stdout, and the
same contract as the HTTP API."""

from __future__ import annotations

import io
import json
import re
import subprocess
import sys
from collections.abc import Iterator
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import example, occt
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.service import engine
from surfbridge.service.app import create_app
from surfbridge.service.cli import OPERATIONS, main
from surfbridge.service.settings import Settings

from .conftest import spec_build


def test_convert_check_and_errors(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    spec = tmp_path / "wave.json"
    spec.write_text(json.dumps(example("nurbs_wave")))
    out = tmp_path / "wave.step"
    assert main(["convert", str(spec), "-o", str(out)]) == 0
    text = capsys.readouterr().out
    assert "cross-check PASSED" in text and "step_roundtrip" in text
    faces = occt.read_step(out.read_bytes())
    ref = spec_build(BSplineSurface, example("nurbs_wave"))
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
    ref = spec_build(BSplineSurface, example("nurbs_wave"))
    t = np.linspace(0, 1, 9)
    assert np.abs(back[0](t) - ref.evaluate(t, np.full(9, 0.25))["points"]).max() < 1e-12
    assert main(["op", "split", str(spec), "--args", '{"u": 7}']) == 2


# --------------------------------------------------------------------------- the CLI conventions

WAVE = example("nurbs_wave")
SPHERE = {"kind": "sphere", "radius": 2.0}
ERROR_LINE = re.compile(r"^surfbridge: error \[(?P<code>[a-z_]+)\] (?P<field>[^ :]+): (?P<rule>.+)$")


def _stdin(monkeypatch: pytest.MonkeyPatch, data: bytes) -> None:
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(data), encoding="utf-8"))


def _error(err: str) -> re.Match[str]:
    """The one stderr line of an invalid input, parsed (and never a traceback)."""
    assert "Traceback" not in err
    lines = err.splitlines()
    assert len(lines) == 1, err
    m = ERROR_LINE.match(lines[0])
    assert m is not None, lines[0]
    return m


@pytest.fixture
def wave(tmp_path: Path) -> Path:
    p = tmp_path / "wave.json"
    p.write_text(json.dumps(WAVE))
    return p


def test_version_is_the_installed_metadata_version(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--version"]) == 0
    assert capsys.readouterr().out == f"surfbridge {metadata.version('surfbridge')}\n"


def test_version_through_the_console_script() -> None:
    script = Path(sys.executable).with_name("surfbridge")
    if not script.is_file():
        pytest.skip("no console script next to the interpreter")
    done = subprocess.run([str(script), "--version"], capture_output=True, text=True, timeout=120)
    assert (done.returncode, done.stdout, done.stderr) == (0, f"surfbridge {metadata.version('surfbridge')}\n", "")


def _bad_files(tmp: Path) -> dict[str, Path]:
    files = {
        "not_json": ("not json {", ""),
        "array": (json.dumps([WAVE]), ""),
        "number": ("42", ""),
        "schema_type": (json.dumps({**WAVE, "u_degree": "three"}), ""),
        "schema_extra": (json.dumps({**WAVE, "colour": "red"}), ""),
        "body_extra": (json.dumps({"surface": {**WAVE, "colour": "red"}}), ""),
        "rule": (json.dumps({**WAVE, "u_mults": [4, 3, 1, 4]}), ""),
    }
    out = {}
    for name, (text, _) in files.items():
        out[name] = tmp / f"{name}.json"
        out[name].write_text(text)
    return out


INVALID = [
    # (argv with {name} for a file of _bad_files / {wave} / {tmp}, code, field, a phrase of the rule)
    (["check", "{tmp}/missing.json"], "unreadable_file", "spec", "No such file or directory"),
    (["check", "{tmp}"], "unreadable_file", "spec", "cannot read"),
    (["check", "{not_json}"], "invalid_json", "spec", "is not JSON"),
    (["check", "{array}"], "not_an_object", "spec", "holds a JSON array, not an object"),
    (["convert", "{number}", "-o", "{tmp}/x.step"], "not_an_object", "spec", "holds a JSON number, not an object"),
    (["check", "{schema_type}"], "schema_int_type", "surface.u_degree", "Input should be a valid integer"),
    (["check", "{schema_extra}"], "schema_extra_forbidden", "surface.colour", "Extra inputs are not permitted"),
    (["convert", "{body_extra}", "-o", "{tmp}/x.step"], "schema_extra_forbidden", "surface.colour", "not permitted"),
    (["check", "{rule}"], "mults_poles_mismatch", "surface.u_mults", "the knots call for 8"),
    (["check", "{wave}", "--samples", "1"], "schema_greater_than_equal", "samples", "greater than or equal to 2"),
    (["check", "{wave}", "--tolerance", "-1"], "schema_greater_than", "tolerance", "greater than 0"),
    (["convert", "{wave}", "-o", "-"], "missing_format", "format", "add --format"),
    (["convert", "{wave}", "-o", "{tmp}/x.stl", "--format", "step"], "format_mismatch", "format", "contradicts"),
    (["convert", "{wave}", "-o", "{tmp}/x.xyz"], "unknown_format", "format", "unknown export format 'xyz'"),
    (["convert", "{wave}", "-o", "{tmp}/x"], "unknown_format", "format", "no extension"),
    (["convert", "{wave}", "-o", "-", "--format", "dxf"], "unknown_format", "format", "unknown export format 'dxf'"),
    (["convert", "{wave}", "-o", "{wave}/x.step"], "unwritable_file", "output", "cannot write"),
    (
        ["convert", "{wave}", "-o", "{tmp}/x.stl", "--linear-deflection", "-1"],
        "schema_greater_than",
        "mesh.linear_deflection",
        "greater than 0",
    ),
    (["convert", "{wave}", "-o", "{tmp}/x.step", "--solid"], "not_closed", "solid", "not closed"),
    (["op", "elevate", "{wave}", "--args", "{{u_increase: 1}}"], "invalid_json", "args", "--args is not JSON"),
    (["op", "elevate", "{wave}", "--args", "[1]"], "not_an_object", "args", "holds a JSON array"),
    (
        ["op", "elevate", "{wave}", "--args", '{{"u_increse": 1}}'],
        "schema_extra_forbidden",
        "u_increse",
        "Extra inputs are not permitted",
    ),
    (["op", "elevate", "{wave}", "--args", '{{"surface": {{}}}}'], "surface_in_args", "surface", "from SPEC.json"),
    (
        ["op", "isocurve", "{wave}", "--args", '{{"direction": "w", "at": 0.5}}'],
        "schema_literal_error",
        "direction",
        "Input should be 'u' or 'v'",
    ),
    (["op", "insert-knots", "{wave}", "--args", '{{"direction": "u"}}'], "schema_missing", "knots", "Field required"),
    (
        ["op", "tspline-refine", "{wave}", "--args", '{{"insert": [[0.5, 0.5]]}}'],
        "schema_literal_error",
        "surface.kind",
        "Input should be 'tspline'",
    ),
    (["op", "split", "{not_json}"], "invalid_json", "spec", "is not JSON"),
]


@pytest.mark.parametrize(("argv", "code", "field", "rule"), INVALID, ids=[f"{a[0]}-{c}-{f}" for a, c, f, _ in INVALID])
def test_invalid_input_exits_2_naming_the_field_and_the_rule(
    argv: list[str], code: str, field: str, rule: str, wave: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    names = {k: str(v) for k, v in _bad_files(tmp_path).items()}
    assert main([a.format(tmp=tmp_path, wave=wave, **names) for a in argv]) == 2
    captured = capsys.readouterr()
    m = _error(captured.err)
    assert (m["code"], m["field"]) == (code, field)
    assert rule in m["rule"]
    assert captured.out == ""
    assert not (tmp_path / "x.step").exists()


def test_stdin_that_is_not_an_object_exits_2(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b'"a string"')
    assert main(["check", "-"]) == 2
    m = _error(capsys.readouterr().err)
    assert (m["code"], m["field"], m["rule"]) == ("not_an_object", "spec", "stdin holds a JSON string, not an object")
    _stdin(monkeypatch, b"\xff\xfe{")
    assert main(["convert", "-", "-o", "-", "--format", "step"]) == 2
    assert _error(capsys.readouterr().err)["code"] == "invalid_json"


def test_usage_errors_exit_2_on_one_line(wave: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["op", "frobnicate", str(wave)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "invalid choice: 'frobnicate'" in err and "[usage]" in err
    assert main(["convert", str(wave)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "-o/--output" in err


def test_a_failed_cross_check_exits_1(wave: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["check", str(wave), "--tolerance", "1e-300"]) == 1
    out = capsys.readouterr().out
    assert out.startswith("cross-check FAILED") and "FAIL points" in out


def test_an_internal_error_is_one_line_and_exit_3(
    wave: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    def broken(*args: Any, **kwargs: Any) -> None:
        raise RuntimeError("boom\nsecond line")

    monkeypatch.setattr(engine, "check", broken)
    assert main(["check", str(wave)]) == 3
    assert capsys.readouterr().err == "surfbridge: internal error RuntimeError: boom second line\n"


def test_convert_stdin_to_stdout_is_a_step_file_alone(
    monkeypatch: pytest.MonkeyPatch, capsysbinary: pytest.CaptureFixture[bytes]
) -> None:
    _stdin(monkeypatch, json.dumps(WAVE).encode())
    assert main(["convert", "-", "-o", "-", "--format", "step"]) == 0
    captured = capsysbinary.readouterr()
    data = captured.out
    assert data.startswith(b"ISO-10303-21;") and data.rstrip().endswith(b"END-ISO-10303-21;")
    assert b"cross-check" not in data and b"wrote" not in data
    err = captured.err.decode()
    assert "wrote stdout" in err and "cross-check PASSED" in err and "step_roundtrip" in err
    back = engine.import_file(data)
    assert back["format"] == "step"
    ref = engine.build_surface(WAVE)
    assert len(back["faces"]) == len(ref.to_bspline().patches) == 1
    face = engine.build_surface(back["patches"][0])
    g = np.linspace(0, 1, 7)
    assert np.abs(face.evaluate_grid(g, g)["points"] - ref.evaluate_grid(g, g)["points"]).max() < 1e-12


def test_convert_solid_to_stdout_is_a_manifold_solid(
    monkeypatch: pytest.MonkeyPatch, capsysbinary: pytest.CaptureFixture[bytes]
) -> None:
    _stdin(monkeypatch, json.dumps({"surface": SPHERE, "solid": False}).encode())  # a request body: its surface
    assert main(["convert", "-", "-o", "-", "--format", "stp", "--solid"]) == 0
    data = capsysbinary.readouterr().out
    assert data.startswith(b"ISO-10303-21;")
    assert b"MANIFOLD_SOLID_BREP" in data and b"CLOSED_SHELL" in data
    faces = engine.import_file(data)["faces"]
    assert len(faces) == len(engine.build_surface(SPHERE).to_bspline().patches)
    # without --solid: the same faces, no solid
    _stdin(monkeypatch, json.dumps(SPHERE).encode())
    assert main(["convert", "-", "-o", "-", "--format", "step"]) == 0
    assert b"MANIFOLD_SOLID_BREP" not in capsysbinary.readouterr().out


def test_convert_solid_to_a_file_and_the_api_refusal_of_an_open_surface(
    api: TestClient, wave: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    sphere = tmp_path / "sphere.json"
    sphere.write_text(json.dumps(SPHERE))
    out = tmp_path / "sphere.step"
    assert main(["convert", str(sphere), "-o", str(out), "--solid"]) == 0
    assert "step, solid" in capsys.readouterr().out
    assert b"MANIFOLD_SOLID_BREP" in out.read_bytes()
    # the open wave: the CLI's refusal is the API's (POST /v1/export/step with "solid": true)
    assert main(["convert", str(wave), "-o", str(tmp_path / "wave.step"), "--solid"]) == 2
    m = _error(capsys.readouterr().err)
    problem = api.post("/v1/export/step", json={"surface": WAVE, "solid": True, "crosscheck": False}).json()
    assert (m["code"], m["field"]) == ("not_closed", "solid")
    assert (m["code"], m["field"], m["rule"]) == (problem["code"], problem["field"], problem["detail"])


def test_check_reads_stdin(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    _stdin(monkeypatch, json.dumps(WAVE).encode())
    assert main(["check", "-", "--json", "--samples", "5"]) == 0
    rep = json.loads(capsys.readouterr().out)
    assert rep["passed"] is True and rep["samples"] >= 25 and rep["max_point_deviation"] < 1e-12 * rep["size"]


def test_op_reads_stdin_and_writes_a_curve_file_to_stdout(
    monkeypatch: pytest.MonkeyPatch, capsysbinary: pytest.CaptureFixture[bytes]
) -> None:
    _stdin(monkeypatch, json.dumps(WAVE).encode())
    assert main(["op", "isocurve", "-", "--args", '{"direction": "v", "at": 0.25, "format": "step"}']) == 0
    back = occt.read_curves_step(capsysbinary.readouterr().out)
    ref = engine.build_surface(WAVE)
    t = np.linspace(0, 1, 9)
    assert np.abs(back[0](t) - ref.evaluate(t, np.full(9, 0.25))["points"]).max() < 1e-12


# --------------------------------------------------------------------------- the same contract as the API


@pytest.fixture(scope="module")
def api() -> Iterator[TestClient]:
    """The HTTP app, its jobs run inline (workers = 0)."""
    with TestClient(create_app(Settings(workers=0))) as client:
        yield client


def _detail(problem: dict[str, Any]) -> str:
    return str(problem["detail"])


def test_the_op_table_is_the_api_s(api: TestClient, capsys: pytest.CaptureFixture[str]) -> None:
    assert set(OPERATIONS) == set(engine.OPERATIONS)
    doc = api.get("/openapi.json").json()
    for name, op in OPERATIONS.items():
        body = doc["paths"][f"/v1/operations/{name}"]["post"]["requestBody"]["content"]["application/json"]["schema"]
        assert body["$ref"].rsplit("/", 1)[-1] == op.request.__name__, name
        assert set(doc["components"]["schemas"][op.request.__name__]["properties"]) == set(
            op.request.model_json_schema(by_alias=True)["properties"]
        )
    # --help lists every operation, what it does and its --args fields
    assert main(["op", "--help"]) == 0
    text = capsys.readouterr().out
    for name, op in OPERATIONS.items():
        assert f"\n  {name}\n" in text and op.summary.split(";")[0][:40] in " ".join(text.split())
        for field in set(op.request.model_fields) - {"surface"}:
            assert re.search(rf"--args:.*\b{field}\b", text), (name, field)
    assert "u_increase=1, v_increase=1" in text and "direction*, knots*, times=null" in text


API_REFUSALS = [
    ("split", {"w": 0.5}),
    ("split", {"u": "middle"}),
    ("elevate", {"u_increse": 1}),
    ("elevate", {"u_increase": -1}),
    ("elevate", {"u_increase": 1.5}),
    ("insert-knots", {"direction": "w", "knots": [0.5]}),
    ("insert-knots", {"direction": "u"}),
    ("insert-knots", {"direction": "u", "knots": []}),
    ("extract-bezier", {"anything": 1}),
    ("analyze", {"grid": 1}),
    ("analyze", {"directions": 10**6}),
    ("isocurve", {"direction": "u", "at": "x"}),
    ("isocurve", {"direction": "u", "at": 0.5, "format": "dxf"}),
    ("isocurve", {"at": 0.5}),
    ("tspline-refine", {"insert": [[0.5, 0.5]]}),
    ("tspline-refine", {"insert": [[0.5]], "samples": 1}),
]


@pytest.mark.parametrize(("name", "args"), API_REFUSALS, ids=[f"{n}-{json.dumps(a)}" for n, a in API_REFUSALS])
def test_op_args_are_refused_exactly_as_the_api_refuses_them(
    api: TestClient, name: str, args: dict[str, Any], wave: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["op", name, str(wave), "--args", json.dumps(args)]) == 2
    m = _error(capsys.readouterr().err)
    r = api.post(f"/v1/operations/{name}", json={"surface": WAVE, **args})
    assert r.status_code == 422
    problem = r.json()
    assert (m["code"], m["field"]) == (problem["code"], problem["field"])
    first = problem["errors"][0]["message"] if problem.get("errors") else problem["detail"]
    assert m["rule"].startswith(first)


SURFACE_REFUSALS = [
    {**WAVE, "colour": "red"},
    {**WAVE, "u_degree": "three"},
    {**WAVE, "kind": "nurbs"},
    {k: v for k, v in WAVE.items() if k != "kind"},
    {"kind": "revolution", "generatrix": {"kind": "bspline_curve", "degree": 1, "poles": [[1, 0, 0]], "extra": 1}},
    {
        "kind": "ffd",
        "lattice": {"origin": [0, 0, 0], "axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "degrees": [1, 1, 1]},
        "target": {**WAVE, "colour": "red"},
    },
]


@pytest.mark.parametrize("surface", SURFACE_REFUSALS, ids=range(len(SURFACE_REFUSALS)))
def test_spec_schema_errors_are_named_as_the_api_names_them(
    api: TestClient, surface: dict[str, Any], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    spec = tmp_path / "s.json"
    spec.write_text(json.dumps(surface))
    for argv, path in (
        (["check", str(spec)], "/v1/crosscheck"),
        (["convert", str(spec), "-o", str(tmp_path / "s.step")], "/v1/export/step"),
        (["op", "analyze", str(spec)], "/v1/operations/analyze"),
    ):
        assert main(argv) == 2
        m = _error(capsys.readouterr().err)
        problem = api.post(path, json={"surface": surface}).json()
        assert (m["code"], m["field"]) == (problem["code"], problem["field"]), (argv[0], problem)
        assert m["rule"].startswith(problem["errors"][0]["message"])


def test_check_and_convert_options_are_refused_as_the_api_refuses_them(
    api: TestClient, wave: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for argv, path, body in (
        (["check", str(wave), "--samples", "100000"], "/v1/crosscheck", {"samples": 100000}),
        (["check", str(wave), "--tolerance", "0"], "/v1/crosscheck", {"tolerance": 0}),
        (
            ["convert", str(wave), "-o", str(tmp_path / "w.stl"), "--angular-deflection", "-0.5"],
            "/v1/export/stl",
            {"mesh": {"angular_deflection": -0.5}},
        ),
    ):
        assert main(argv) == 2
        m = _error(capsys.readouterr().err)
        problem = api.post(path, json={"surface": WAVE, **body}).json()
        assert (m["code"], f"{m['field']}: {m['rule']}") == (problem["code"], _detail(problem))


# --------------------------------------------------------------------------- serve and a real pipe


@pytest.mark.parametrize(("host", "shown"), [("127.0.0.1", "127.0.0.1"), ("::1", "[::1]")])
def test_serve_prints_the_addresses_before_uvicorn_starts(
    host: str, shown: str, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import uvicorn

    from surfbridge.service import logs, viewer

    seen: dict[str, Any] = {}

    def fake_run(app: Any, **kwargs: Any) -> None:
        seen.update(kwargs, app=app, printed=capsys.readouterr().out)

    monkeypatch.setattr(uvicorn, "run", fake_run)
    monkeypatch.setattr(logs, "configure", lambda *a, **k: None)
    assert main(["serve", "--host", host, "--port", "8765"]) == 0
    base = f"http://{shown}:8765"
    built = (viewer.STATIC / "index.html").is_file()
    view = f"viewer {base}/" if built else "viewer not built"
    assert seen["printed"] == f"surfbridge: {view}  API docs {base}/docs  OpenAPI {base}/openapi.json\n"
    assert (seen["host"], seen["port"], seen["access_log"]) == (host, 8765, False)
    # the addresses are the app's: the docs, the OpenAPI document and (when built) the viewer answer
    client = TestClient(seen["app"])
    assert client.get("/docs").status_code == 200
    assert client.get("/openapi.json").json()["info"]["title"] == "surfbridge"
    assert client.get("/").status_code == (200 if built else 404)


def test_convert_through_a_real_pipe(tmp_path: Path) -> None:
    """``surfbridge convert - -o - --format step < wave.json > wave.step``: the bytes of stdout are the file."""
    done = subprocess.run(
        [sys.executable, "-m", "surfbridge.service.cli", "convert", "-", "-o", "-", "--format", "step"],
        input=json.dumps(WAVE).encode(),
        capture_output=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr.decode()
    assert done.stdout.startswith(b"ISO-10303-21;") and b"cross-check PASSED" in done.stderr
    faces = occt.read_step(done.stdout)
    assert len(faces) == 1
    g = np.linspace(0, 1, 5)
    ref = engine.build_surface(WAVE)
    assert np.abs(faces[0].surface.evaluate_grid(g, g)["points"] - ref.evaluate_grid(g, g)["points"]).max() < 1e-12
