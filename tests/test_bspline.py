"""The canonical BSplineSurface: validation rules, evaluation invariants, periodic form."""

from __future__ import annotations

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters import BSplineSurface, InvalidInput
from surfbridge.converters.core.operations import clamp

from .conftest import random_nurbs


def _spec(**over: object) -> dict:
    base = {
        "kind": "bspline",
        "u_degree": 2,
        "v_degree": 1,
        "u_knots": [0, 0.5, 1],
        "u_mults": [3, 1, 3],
        "v_knots": [0, 1],
        "v_mults": [2, 2],
        "poles": np.arange(24, dtype=float).reshape(4, 2, 3).tolist(),
    }
    base.update(over)
    return base


def test_grid_equals_scattered_and_finite_differences(rng: np.random.Generator) -> None:
    for p, q in ((1, 1), (2, 3), (5, 4), (9, 2)):
        s = random_nurbs(rng, p, q)
        us, vs = rng.uniform(size=7), rng.uniform(size=6)
        g = s.derivatives_grid(us, vs, 2)
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        sc = s.derivatives(uu.ravel(), vv.ravel(), 2).reshape(g.shape)
        assert np.allclose(g, sc, atol=1e-10 * np.abs(g).max())
        u, v, h = np.array([0.4321]), np.array([0.5678]), 1e-6
        if np.min(np.abs(s.u_knots - u[0])) > 1e-3 and np.min(np.abs(s.v_knots - v[0])) > 1e-3:
            d = s.derivatives(u, v, 1)[0]
            fd = (s.derivatives(u + h, v, 0) - s.derivatives(u - h, v, 0))[0, 0, 0] / (2 * h)
            assert np.allclose(d[1, 0], fd, rtol=1e-5, atol=1e-5)


def test_flat_knot_vector_equals_knots_and_mults() -> None:
    a = build(_spec())
    b = build({**_spec(u_knots=None, u_mults=None), "u_knot_vector": [0, 0, 0, 0.5, 1, 1, 1]})
    u, v = np.linspace(0, 1, 11), np.linspace(0, 1, 11)
    assert np.allclose(a.evaluate(u, v)["points"], b.evaluate(u, v)["points"], atol=0)


def test_unclamped_domain_and_clamp(rng: np.random.Generator) -> None:
    s = BSplineSurface.from_flat(3, 2, np.arange(10.0), [0, 1, 2, 3, 4, 5, 6, 7], rng.normal(size=(6, 5, 3)))
    assert s.domain() == ((3.0, 6.0), (2.0, 5.0))
    c = clamp(s)
    assert c.u_mults[0] == 4 and c.v_mults[-1] == 3
    u, v = rng.uniform(3, 6, 50), rng.uniform(2, 5, 50)
    assert np.allclose(c.derivatives(u, v, 2), s.derivatives(u, v, 2), atol=1e-11)


def test_periodic_matches_its_unrolled_form_and_is_periodic(rng: np.random.Generator) -> None:
    n = 7
    poles = rng.normal(size=(n, 4, 3))
    s = BSplineSurface(3, 2, list(range(n + 1)), [1] * (n + 1), [0, 0.5, 1], [3, 1, 3], poles, None, u_periodic=True)
    assert s.domain()[0] == (0.0, 7.0)
    u = rng.uniform(0, 7, 40)
    v = rng.uniform(0, 1, 40)
    d0 = s.derivatives(u, v, 2)
    assert np.allclose(s.derivatives(u + 7.0, v, 2), d0, atol=1e-11)
    assert np.allclose(s.unrolled().derivatives(u, v, 2), d0, atol=1e-12)
    # C^2 across the seam: the values at both ends agree to second order
    e = s.derivatives(np.array([0.0, 7.0]), np.array([0.3, 0.3]), 2)
    assert np.allclose(e[0], e[1], atol=1e-10)


@pytest.mark.parametrize(
    ("over", "code", "field"),
    [
        ({"u_knots": [0, 0.5, 0.5, 1], "u_mults": [3, 1, 1, 3]}, "knots_not_increasing", ("u_knots", 2)),
        ({"u_knots": [0, 0.7, 0.5], "u_mults": [3, 1, 3]}, "knots_not_increasing", ("u_knots", 2)),
        ({"u_mults": [3, 2, 3]}, "mults_poles_mismatch", ("u_mults",)),
        ({"u_mults": [3, 3, 3], "poles": np.zeros((6, 2, 3)).tolist()}, "mult_out_of_range", ("u_mults", 1)),
        ({"u_mults": [4, 1, 2]}, "mult_out_of_range", ("u_mults", 0)),
        ({"u_mults": [3, 1]}, "length_mismatch", ("u_mults",)),
        ({"u_degree": 0}, "degree_out_of_range", ("u_degree",)),
        ({"u_degree": 26}, "degree_out_of_range", ("u_degree",)),
        ({"v_knots": [0, float("inf")]}, "not_finite", ("v_knots", 1)),
        ({"weights": [[1, 1], [1, 1], [1, -1], [1, 1]]}, "weight_not_positive", ("weights", 2)),
        ({"weights": [[1, 1], [1, 1]]}, "shape_mismatch", ("weights",)),
        ({"u_knot_vector": [0, 0, 0, 1, 1, 1]}, "conflicting_fields", ("u_knot_vector",)),
        ({"u_knots": None}, "missing_field", ("u_knots",)),
        ({"u_mults": [3, 1.5, 3]}, "schema_int_type", ("u_mults", 1)),
        (
            {"poles": [[[0, 0, 0], [1, 1, 1]], [[0, 0, 0]], [[0, 0, 0], [1, 1, 1]], [[0, 0, 0], [1, 1, 1]]]},
            "ragged_array",
            ("poles",),
        ),
        ({"poles": (np.ones((4, 2, 3)) * 1e12).tolist()}, "coordinate_too_large", ("poles", 0)),
        ({"u_knots": [0, 1e-12, 1], "u_mults": [3, 1, 3]}, "knots_too_close", ("u_knots", 1)),
    ],
)
def test_bad_inputs_name_field_and_rule(over: dict, code: str, field: tuple) -> None:
    with pytest.raises(InvalidInput) as err:
        build(_spec(**over))
    assert err.value.code == code, str(err.value)
    assert err.value.field == field
    assert err.value.message


def test_periodic_rules() -> None:
    with pytest.raises(InvalidInput, match="first and last multiplicities"):
        BSplineSurface(2, 1, [0, 1, 2, 3], [2, 1, 1, 1], [0, 1], [2, 2], np.zeros((4, 2, 3)), u_periodic=True)
    with pytest.raises(InvalidInput, match="poles along u"):
        BSplineSurface(2, 1, [0, 1, 2, 3], [1, 1, 1, 1], [0, 1], [2, 2], np.zeros((4, 2, 3)), u_periodic=True)


def test_values_are_frozen(rng: np.random.Generator) -> None:
    poles = rng.normal(size=(3, 3, 3))
    s = BSplineSurface(2, 2, [0, 1], [3, 3], [0, 1], [3, 3], poles)
    poles[0, 0, 0] = 99.0
    assert s.poles[0, 0, 0] != 99.0
    with pytest.raises(ValueError):
        s.poles[0, 0, 0] = 1.0
