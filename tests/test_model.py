"""Model values (converters.core.model) and their JSON (surfbridge.schema): every rule of a loop, a face
and a body refused with its code and the field, orientations normalized, the JSON round trip exact."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest

from surfbridge import InvalidInput
from surfbridge.converters.core.model import loop_polyline, signed_area
from surfbridge.schema import build_model

S2 = math.sqrt(0.5)
SQUARE = {"kind": "bezier", "poles": [[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]]}


def circle(cx: float, cy: float, r: float, ccw: bool = True) -> dict[str, Any]:
    """The 9-point rational quadratic circle (exact) as a 2-D bspline_curve."""
    unit = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
    if not ccw:
        unit = [(x, -y) for x, y in unit]
    return {
        "kind": "bspline_curve",
        "degree": 2,
        "knots": [0, 0.25, 0.5, 0.75, 1],
        "mults": [3, 2, 2, 2, 3],
        "poles": [[cx + r * x, cy + r * y] for x, y in unit],
        "weights": [1, S2, 1, S2, 1, S2, 1, S2, 1],
    }


def polygon(points: list[tuple[float, float]]) -> dict[str, Any]:
    """A closed polygon loop of degree-1 Bézier segments."""
    pts = [*points, points[0]]
    return {
        "curves": [
            {"kind": "bezier_curve", "poles": [list(a), list(b)]} for a, b in zip(pts[:-1], pts[1:], strict=True)
        ]
    }


def one_face(**face: Any) -> dict[str, Any]:
    return {"bodies": [{"kind": "faces", "faces": [{"surface": json.loads(json.dumps(SQUARE)), **face}]}]}


def refused(spec: dict[str, Any]) -> InvalidInput:
    with pytest.raises(InvalidInput) as err:
        build_model(spec)
    return err.value


def test_a_holed_face_is_oriented_and_its_hole_is_a_circle() -> None:
    m = build_model(one_face(holes=[{"curves": [circle(0.5, 0.5, 0.25)]}]))
    face = m.bodies[0].faces[0]
    (hole,) = face.holes
    poly = loop_polyline(hole)
    assert signed_area(poly) < 0  # given counterclockwise, stored clockwise
    r = np.linalg.norm(poly - 0.5, axis=1)
    assert np.abs(r - 0.25).max() <= 1e-15  # the rational circle is exact
    # the polyline's area tends to the disc's (inscribed polygon, error O(1/n^2))
    assert abs(-signed_area(poly) - math.pi / 16) < 2e-3


def test_json_round_trip_is_exact() -> None:
    spec = one_face(
        outer=polygon([(0, 0), (1, 0), (1, 1), (0, 1)]),
        holes=[{"curves": [circle(0.3, 0.3, 0.1, ccw=False)]}, polygon([(0.6, 0.6), (0.6, 0.8), (0.8, 0.8)])],
        name="plate",
        color=[0.2, 0.4, 0.6],
        reversed=True,
    )
    spec["bodies"][0].update(name="body", color=[1, 0, 0], placement=np.eye(4).tolist())
    spec["name"] = "root"
    m = build_model(spec)
    again = build_model(json.loads(json.dumps(m.to_spec())))
    assert json.dumps(again.to_spec()) == json.dumps(m.to_spec())
    face = again.bodies[0].faces[0]
    assert face.reversed and face.name == "plate" and face.color == (0.2, 0.4, 0.6) and again.name == "root"
    assert len(face.holes) == 2 and all(signed_area(loop_polyline(h)) < 0 for h in face.holes)
    assert signed_area(loop_polyline(face.outer)) > 0  # type: ignore[arg-type]


def test_an_open_loop_names_the_gap() -> None:
    loop = polygon([(0.2, 0.2), (0.8, 0.2), (0.8, 0.8)])
    loop["curves"][2]["poles"][1] = [0.21, 0.2]  # the last side stops 0.01 short of the start
    err = refused(one_face(holes=[loop]))
    assert err.code == "loop_not_closed"
    assert err.field == ("bodies", 0, "faces", 0, "holes", 0, "curves", 2)
    assert "gap 0.01" in err.message


def test_a_loop_outside_the_domain() -> None:
    err = refused(one_face(holes=[{"curves": [circle(0.9, 0.5, 0.25)]}]))
    assert (err.code, err.field) == ("loop_outside_domain", ("bodies", 0, "faces", 0, "holes", 0))
    assert "(1.15, 0.5)" in err.message


def test_crossing_loops_and_a_self_crossing_loop() -> None:
    err = refused(one_face(holes=[{"curves": [circle(0.4, 0.5, 0.2)]}, {"curves": [circle(0.6, 0.5, 0.2)]}]))
    assert (err.code, err.field) == ("loops_cross", ("bodies", 0, "faces", 0, "holes", 1))
    bow = polygon([(0.2, 0.2), (0.8, 0.8), (0.8, 0.2), (0.2, 0.8)])
    err = refused(one_face(holes=[bow]))
    assert (err.code, err.field) == ("loops_cross", ("bodies", 0, "faces", 0, "holes", 0))


def test_a_hole_outside_its_outer_loop_or_inside_another_hole() -> None:
    outer = polygon([(0, 0), (0.5, 0), (0.5, 0.5), (0, 0.5)])
    err = refused(one_face(outer=outer, holes=[{"curves": [circle(0.75, 0.75, 0.1)]}]))
    assert (err.code, err.field) == ("hole_outside_outer", ("bodies", 0, "faces", 0, "holes", 0))
    err = refused(one_face(holes=[{"curves": [circle(0.5, 0.5, 0.3)]}, {"curves": [circle(0.5, 0.5, 0.1)]}]))
    assert err.code == "hole_inside_hole" and err.field[:4] == ("bodies", 0, "faces", 0)


def test_structure_rules() -> None:
    loop = {"curves": [{**circle(0.5, 0.5, 0.2), "poles": [[0.5, 0.5, 0.0]] * 9}]}
    err = refused(one_face(holes=[loop]))
    assert (err.code, err.field) == ("bad_shape", ("bodies", 0, "faces", 0, "holes", 0, "curves", 0, "poles", 0))
    err = refused({"bodies": []})
    assert (err.code, err.field) == ("schema_too_short", ("bodies",))
    err = refused({"bodies": [{"kind": "lump", "faces": [{"surface": SQUARE}]}]})
    assert (err.code, err.field) == ("schema_literal_error", ("bodies", 0, "kind"))
    err = refused(one_face(color=[1.0, 0.5, 2.0]))
    assert (err.code, err.field) == ("bad_color", ("bodies", 0, "faces", 0, "color"))
    spec = one_face()
    spec["bodies"][0]["placement"] = [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    err = refused(spec)
    assert (err.code, err.field) == ("placement_not_rigid", ("bodies", 0, "placement"))
    tri = {
        "kind": "triangular_bezier",
        "degree": 1,
        "poles": [
            {"index": [1, 0, 0], "point": [0, 0, 0]},
            {"index": [0, 1, 0], "point": [1, 0, 0]},
            {"index": [0, 0, 1], "point": [0, 1, 0]},
        ],
    }
    err = refused({"bodies": [{"faces": [{"surface": tri}]}]})
    assert (err.code, err.field) == ("unsupported_face_surface", ("bodies", 0, "faces", 0, "surface", "kind"))
    err = refused({"bodies": [{"faces": [{"surface": {"kind": "sphere", "radius": -1}}]}]})
    assert (err.code, err.field) == ("schema_greater_than", ("bodies", 0, "faces", 0, "surface", "radius"))


def test_a_face_on_a_construction_takes_its_parameters() -> None:
    """Loops of a face on a construction live in the construction's [0, 1]^2 (a revolution here)."""
    spec = {
        "bodies": [
            {
                "faces": [
                    {
                        "surface": {
                            "kind": "revolution",
                            "generatrix": {"kind": "bezier_curve", "poles": [[1, 0, 0], [1.5, 0, 0.5], [1, 0, 1]]},
                            "angle": 1.5,
                            "method": "biquadratic",
                        },
                        "holes": [{"curves": [circle(0.5, 0.5, 0.2)]}],
                    }
                ]
            }
        ]
    }
    m = build_model(spec)
    assert m.bodies[0].faces[0].surface.kind == "revolution" and len(m.bodies[0].faces[0].holes) == 1
