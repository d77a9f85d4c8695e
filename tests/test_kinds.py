"""The one registry of kinds: every kind complete, its rules stated once, and the library and the HTTP
API accepting and refusing exactly the same JSON with the same results."""

from __future__ import annotations

import dataclasses
import json
import math
import re
from collections.abc import Iterator
from pathlib import Path
from typing import Any, get_args

import numpy as np
import pytest
from fastapi.testclient import TestClient
from pydantic import BaseModel

import surfbridge
from surfbridge import KINDS, build
from surfbridge.converters.constructions import quadrics, revolution
from surfbridge.converters.core.surface import Surface
from surfbridge.converters.examples import EXAMPLES, example, example_names
from surfbridge.schema import RevolutionModel
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=0))) as c:
        yield c


def test_every_kind_is_complete() -> None:
    """Model, class, an example, a README row and an OpenAPI schema for each kind; nothing else registered."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = set(re.findall(r"^\| `([a-z_]+)`(?:, `([a-z_]+)`)? \|", readme, re.M))
    readme_kinds = {k for pair in rows for k in pair if k}
    spec = json.loads((ROOT / "openapi" / "openapi.json").read_text(encoding="utf-8"))
    schemas = spec["components"]["schemas"]
    example_kinds = {example(n)["kind"] for n in example_names()}
    assert len(KINDS) == 20
    for name, kind in KINDS.items():
        assert issubclass(kind.model, BaseModel) and get_args(kind.model.model_fields["kind"].annotation) == (name,)
        assert issubclass(kind.cls, Surface) and kind.cls.kind == name
        assert name in example_kinds, f"{name}: no built-in example"
        assert name in readme_kinds, f"{name}: no row in the README's kinds table"
        assert kind.model.__name__ in schemas, f"{name}: {kind.model.__name__} not in the OpenAPI components"
        assert schemas[kind.model.__name__]["properties"]["kind"].get("const", name) == name
    assert example_kinds <= set(KINDS)
    assert readme_kinds - set(KINDS) == set(), "README rows for kinds that do not exist"
    assert surfbridge.KINDS is KINDS and surfbridge.build is build


def _dataclass_defaults(cls: type) -> dict[str, Any]:
    out = {}
    for f in dataclasses.fields(cls):
        if f.name.startswith("_"):
            continue
        if f.default is not dataclasses.MISSING:
            out[f.name] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            out[f.name] = f.default_factory()
    return out


@pytest.mark.parametrize("name", sorted(KINDS))
def test_class_defaults_equal_the_models(name: str) -> None:
    """Where a class keeps a default for direct Python use, it is the model's (no second opinion)."""
    kind = KINDS[name]
    defaults = _dataclass_defaults(kind.cls)
    compared = 0
    for field_name, info in kind.model.model_fields.items():
        if field_name not in defaults or info.is_required():
            continue
        model_default, class_default = info.get_default(), defaults[field_name]
        if model_default is None or class_default is None:
            assert model_default is None and class_default is None, field_name
        else:
            assert (
                np.allclose(np.asarray(model_default, float), np.asarray(class_default, float))
                if not isinstance(model_default, str)
                else model_default == class_default
            ), (name, field_name, model_default, class_default)
        compared += 1
    if name in ("revolution", "sphere", "interpolation", "torus", "ellipsoid"):
        assert compared >= 2


@pytest.mark.parametrize(
    ("model_name", "field_name", "choices"),
    [
        ("revolution", "method", revolution.REVOLUTION_METHODS),
        ("torus", "method", revolution.TORUS_METHODS),
        ("sphere", "method", quadrics.SPHERE_METHODS),
        ("ellipsoid", "method", quadrics.ELLIPSOID_METHODS),
    ],
)
def test_model_choices_are_the_class_choices(model_name: str, field_name: str, choices: tuple[str, ...]) -> None:
    annotation = KINDS[model_name].model.model_fields[field_name].annotation
    assert set(get_args(annotation)) == set(choices)


def _generatrix() -> dict[str, Any]:
    return {"kind": "bezier_curve", "poles": [[1.0, 0, 0], [1.5, 0, 0.5], [1.0, 0, 1.0]]}


def test_the_full_turn_slack_is_reachable_through_the_model_and_http(client: TestClient) -> None:
    """The description's rule: within 1e-12 relative of 2π the angle is a full turn (closed, 7-point)."""
    angle = 2 * math.pi * (1 + 0.5 * revolution.FULL_TURN_SLACK)
    assert angle > 2 * math.pi
    spec = {"kind": "revolution", "generatrix": _generatrix(), "angle": angle}
    s = build(spec)
    assert s.angle == 2 * math.pi and s.scheme.name == "seven_point"
    first, last = s.evaluate(np.array([0.0, 1.0]), np.array([0.4, 0.4]))["points"]
    assert np.abs(first - last).max() <= 1e-14
    r = client.post("/v1/convert", json={"surface": spec})
    assert r.status_code == 200, r.text
    over = {**spec, "angle": 2 * math.pi * (1 + 2 * revolution.FULL_TURN_SLACK)}
    r = client.post("/v1/convert", json={"surface": over})
    assert r.status_code == 422 and r.json()["field"] == "surface.angle"
    with pytest.raises(surfbridge.InvalidInput) as err:
        build(over)
    assert err.value.field == ("angle",) and err.value.code == r.json()["code"]


@pytest.mark.parametrize("angle", [0.4, 1.2, math.pi / 2, 2.0, math.pi, 4.0, 5.5, 2 * math.pi])
def test_the_method_description_holds(angle: float) -> None:
    """biquadratic: ceil(angle / (π/2)) equal pieces of sweep <= π/2; bicubic: ceil(angle / π) pieces."""
    description = RevolutionModel.model_fields["method"].description or ""
    assert "ceil(angle / (π/2))" in description and "ceil(angle / π)" in description
    for method, max_sweep, degree in (("biquadratic", math.pi / 2, 2), ("bicubic", math.pi, 3)):
        s = build({"kind": "revolution", "generatrix": _generatrix(), "angle": angle, "method": method})
        pieces = len(s.scheme.circle.breaks) - 1
        assert pieces == math.ceil(angle / max_sweep - 1e-9), (method, angle, pieces)
        patches = s.to_bspline().patches
        assert {p.u_degree for p in patches} == {degree}
        # equal pieces: the circle's breaks are uniform in the construction's parameter
        assert np.allclose(np.diff(s.scheme.circle.breaks), 1.0 / pieces, atol=1e-15)
    auto = build({"kind": "revolution", "generatrix": _generatrix(), "angle": angle})
    assert auto.scheme.name == ("seven_point" if angle == 2 * math.pi else "biquadratic")


def _patch_json(surface: Surface) -> list[dict[str, Any]]:
    return json.loads(json.dumps([p.to_spec() for p in surface.to_bspline().patches]))


def _given(patch: dict[str, Any]) -> dict[str, Any]:
    """A patch object without the response model's unset optional fields (null, or the default False)."""
    return {k: v for k, v in patch.items() if v is not None and not (k.endswith("_periodic") and v is False)}


@pytest.mark.parametrize("name", example_names())
def test_every_example_converts_identically_through_http_and_the_library(client: TestClient, name: str) -> None:
    spec = example(name)
    r = client.post("/v1/convert", json={"surface": spec})
    assert r.status_code == 200, r.text
    s = build(spec)
    body = r.json()
    assert [_given(p) for p in body["patches"]] == _patch_json(s)
    assert body["exact"] == s.to_bspline().exact
    assert EXAMPLES[name][0]  # every example has its description


def _bad_specs() -> list[tuple[str, dict[str, Any]]]:
    """For every kind: an unknown field, a missing or mistyped field, and a broken mathematical rule."""
    out: list[tuple[str, dict[str, Any]]] = []
    by_kind: dict[str, dict[str, Any]] = {}
    for n in example_names():
        by_kind.setdefault(example(n)["kind"], example(n))
    for kind, spec in sorted(by_kind.items()):
        out.append((f"{kind}-unknown-field", {**spec, "colour": 1}))
        required = [f for f, info in KINDS[kind].model.model_fields.items() if info.is_required() and f != "kind"]
        if required:
            out.append((f"{kind}-missing-{required[0]}", {k: v for k, v in spec.items() if k != required[0]}))
            out.append((f"{kind}-mistyped-{required[0]}", {**spec, required[0]: "x"}))
    out += [
        ("bezier-nan", {"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [1, 1, float("nan")]]]}),
        ("bspline-mults", {**example("nurbs_wave"), "u_mults": [4, 1, 1, 4]}),
        ("sphere-radius", {"kind": "sphere", "radius": -1.0}),
        ("torus-horn", {"kind": "torus", "major_radius": 1.0, "minor_radius": 2.0}),
        (
            "revolution-method",
            {"kind": "revolution", "generatrix": _generatrix(), "angle": 1.0, "method": "nine_point"},
        ),
        ("revolution-curve", {"kind": "revolution", "generatrix": {"kind": "bezier_curve", "poles": [[1, 0, 0]]}}),
        ("unknown-kind", {"kind": "nurbs"}),
        ("no-kind", {"poles": []}),
    ]
    return out


@pytest.mark.parametrize(("label", "spec"), _bad_specs(), ids=[label for label, _ in _bad_specs()])
def test_every_refusal_is_the_same_through_http_and_the_library(
    client: TestClient, label: str, spec: dict[str, Any]
) -> None:
    r = client.post("/v1/convert", content=json.dumps({"surface": spec}), headers={"content-type": "application/json"})
    assert r.status_code == 422, (label, r.text)
    problem = r.json()
    with pytest.raises(surfbridge.InvalidInput) as err:
        build(spec).to_bspline()
    field = ".".join(str(p) for p in err.value.field)
    assert problem["code"] == err.value.code, (label, problem, err.value)
    assert problem["field"] == ("surface." + field if field else "surface"), (label, problem["field"], field)


def _description(kind: str, field: str) -> str:
    return KINDS[kind].model.model_fields[field].description or ""


def _refused(spec: dict[str, Any]) -> surfbridge.InvalidInput:
    with pytest.raises(surfbridge.InvalidInput) as err:
        build(spec).to_bspline()
    return err.value


def test_skinning_degree_is_lowered_to_k() -> None:
    assert _description("skinning", "u_degree") == "lowered to K when K < degree"
    sections = example("skinning_tv_5_1")["sections"][:2]  # K = 1
    s = build({"kind": "skinning", "sections": sections, "u_degree": 3})
    assert {p.u_degree for p in s.to_bspline().patches} == {1}
    three = build({"kind": "skinning", "sections": example("skinning_tv_5_1")["sections"][:3], "u_degree": 5})
    assert {p.u_degree for p in three.to_bspline().patches} == {2}


def test_interpolation_degree_applies_to_bspline_only() -> None:
    assert "bezier: nu - 1" in _description("interpolation", "u_degree")
    spec = example("interpolation_tv_1_5")
    nu, nv = len(spec["points"]), len(spec["points"][0])
    bez = build({**spec, "method": "bezier", "u_degree": 1, "v_degree": 1})
    (patch,) = bez.to_bspline().patches
    assert (patch.u_degree, patch.v_degree) == (nu - 1, nv - 1)


def test_torus_minor_radius_below_major() -> None:
    assert _description("torus", "minor_radius") == "< major_radius (ring torus)"
    assert build({"kind": "torus", "major_radius": 2.0, "minor_radius": 1.999}).to_bspline().exact
    for minor in (2.0, 3.0):
        err = _refused({"kind": "torus", "major_radius": 2.0, "minor_radius": minor})
        assert (err.code, err.field) == ("not_ring_torus", ("minor_radius",))


def test_function_ranges_must_increase() -> None:
    assert _description("function", "x_range") == "[x0, x1], x0 < x1"
    base = {"kind": "function", "coefficients": [[0.0, 1.0], [2.0, 3.0]]}
    s = build({**base, "x_range": [-1.0, 3.0]})
    pts = s.evaluate(np.array([0.0, 1.0]), np.array([0.0, 0.0]))["points"]
    assert pts[:, 0].tolist() == [-1.0, 3.0]  # x spans the range, linear precision
    for bad in ([1.0, 1.0], [2.0, 1.0]):
        err = _refused({**base, "x_range": bad})
        assert err.field[0] == "x_range", err


def test_tspline_conversion_choices_do_what_they_say() -> None:
    assert "one clamped NURBS" in _description("tspline", "conversion")
    name = next(n for n in example_names() if example(n)["kind"] == "tspline")
    spec = example(name)
    nurbs = build({**spec, "conversion": "nurbs"}).to_bspline()
    per_element = build({**spec, "conversion": "bezier_extraction"}).to_bspline()
    assert len(nurbs.patches) == 1
    assert len(per_element.patches) > 1
    assert all(p.u_degree == p.v_degree == 3 and p.u_mults.tolist() == [4, 4] for p in per_element.patches)


def test_triangular_weights_are_all_or_none() -> None:
    from surfbridge.schema import TriangularPole

    assert "then all must" in (TriangularPole.model_fields["weight"].description or "")
    name = next(n for n in example_names() if example(n)["kind"] == "triangular_bezier")
    spec = example(name)
    some = [dict(p) for p in spec["poles"]]
    some[0]["weight"] = 2.0
    some = [{k: v for k, v in p.items() if k != "weight"} if i else p for i, p in enumerate(some)]
    err = _refused({**spec, "poles": some})
    assert err.code == "weights_all_or_none"


def test_bspline_degree_range_is_the_kernels() -> None:
    from surfbridge.converters.core import limits

    assert _description("bspline", "u_degree") == f"1..{limits.MAX_DEGREE}"
    err = _refused({**example("nurbs_wave"), "u_degree": limits.MAX_DEGREE + 1})
    assert (err.code, err.field) == ("degree_out_of_range", ("u_degree",))
    err = _refused({**example("nurbs_wave"), "v_degree": 0})
    assert (err.code, err.field) == ("degree_out_of_range", ("v_degree",))
