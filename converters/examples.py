"""Built-in textbook examples as API surface objects (served by GET /v1/examples)."""

from __future__ import annotations

from collections.abc import Callable
from math import sqrt
from typing import Any

import numpy as np

from .core.errors import InvalidInput

__all__ = ["EXAMPLES", "example", "example_names"]

Spec = dict[str, Any]


def _bicubic_matrix_form() -> Spec:
    """TV-1.1: the scalar net P_ij = i + 10j + i²j as heights over the unit square (erratum E1)."""
    net = [[[i / 3, j / 3, (i + 10 * j + i * i * j) / 10] for j in range(4)] for i in range(4)]
    return {"kind": "bezier", "poles": net}


def _saddle() -> Spec:
    """Ch.9 §2: the bilinear patch P00=0, P01=e_x, P10=e_y, P11=e_z, the hyperbolic paraboloid (X+Z)(Y+Z)=Z."""
    return {"kind": "bezier", "poles": [[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [0, 0, 1]]]}


def _twist_net() -> Spec:
    """TV-1.4: the (3, 2) net P_ij = (i, j, 0.1ij + 0.2(i mod 2) - 0.1j²) (twist and normal surface)."""
    net = [[[i, j, 0.1 * i * j + 0.2 * (i % 2) - 0.1 * j * j] for j in range(3)] for i in range(4)]
    return {"kind": "bezier", "poles": net}


def _octant() -> Spec:
    """Ex. 7.6.1 / math-spec §2.3: the rational biquadratic sphere octant (row 2 collapses to the pole)."""
    s = 1 / sqrt(2)
    return {
        "kind": "bezier",
        "poles": [
            [[1, 0, 0], [1, 1, 0], [0, 1, 0]],
            [[1, 0, 1], [1, 1, 1], [0, 1, 1]],
            [[0, 0, 1], [0, 0, 1], [0, 0, 1]],
        ],
        "weights": [[1, s, 1], [s, 0.5, s], [1, s, 1]],
    }


def _hemisphere() -> Spec:
    """Ex. 7.6.2 / math-spec §2.4: the rational bicubic hemisphere y >= 0 (weights g_i h_j, g = h = (3,1,1,3))."""
    g = [3, 1, 1, 3]
    rows = [
        [[0, 0, -1]] * 4,
        [[-2, 0, -1], [-2, 4, -1], [2, 4, -1], [2, 0, -1]],
        [[-2, 0, 1], [-2, 4, 1], [2, 4, 1], [2, 0, 1]],
        [[0, 0, 1]] * 4,
    ]
    return {"kind": "bezier", "poles": rows, "weights": [[gi * hj for hj in g] for gi in g]}


def _nurbs_wave() -> Spec:
    """A bicubic rational B-spline with a double interior knot in u and non-uniform v knots."""
    nu, nv = 7, 6
    poles = [[[i, j, 0.4 * np.sin(i) * np.cos(0.7 * j)] for j in range(nv)] for i in range(nu)]
    weights = [[1.0 + 0.5 * ((i + 2 * j) % 3) for j in range(nv)] for i in range(nu)]
    return {
        "kind": "bspline",
        "u_degree": 3,
        "v_degree": 3,
        "u_knots": [0, 0.4, 0.6, 1],
        "u_mults": [4, 2, 1, 4],
        "v_knots": [0, 0.3, 0.5, 1],
        "v_mults": [4, 1, 1, 4],
        "poles": poles,
        "weights": weights,
    }


def _periodic_tube() -> Spec:
    """A tube periodic in u (OCCT's periodic convention: 8 poles, knots 0..8, mults 1)."""
    n = 8
    poles = [
        [[np.cos(2 * np.pi * i / n) * (1 + 0.2 * j), np.sin(2 * np.pi * i / n) * (1 + 0.2 * j), j] for j in range(4)]
        for i in range(n)
    ]
    return {
        "kind": "bspline",
        "u_degree": 3,
        "v_degree": 2,
        "u_knots": list(range(n + 1)),
        "u_mults": [1] * (n + 1),
        "u_periodic": True,
        "v_knot_vector": [0, 0, 0, 0.5, 1, 1, 1],
        "poles": poles,
    }


#: name -> (one-line description, builder)
BASE_EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "bicubic_matrix_form": ("TV-1.1 bicubic net, evaluated by U·M·P·Mᵀ·Vᵀ (erratum E1)", _bicubic_matrix_form),
    "bilinear_saddle": ("bilinear patch = hyperbolic paraboloid (X+Z)(Y+Z)=Z", _saddle),
    "twist_net": ("TV-1.4 (3,2) net: twist vector and normal surface", _twist_net),
    "sphere_octant_bezier": ("rational biquadratic sphere octant (Ex. 7.6.1)", _octant),
    "hemisphere_bezier": ("rational bicubic hemisphere (Ex. 7.6.2)", _hemisphere),
    "nurbs_wave": ("bicubic NURBS with a double interior knot", _nurbs_wave),
    "periodic_tube": ("B-spline surface periodic in u", _periodic_tube),
}


def _merged() -> dict[str, tuple[str, Callable[[], Spec]]]:
    from .constructions import (
        coons,
        curved_knot,
        ffd,
        function,
        interpolation,
        quadrics,
        revolution,
        translational,
        triangular,
        tspline,
        tspline_skinning,
    )

    out = dict(BASE_EXAMPLES)
    modules = (
        function,
        translational,
        coons,
        revolution,
        quadrics,
        interpolation,
        tspline,
        tspline_skinning,
        curved_knot,
        ffd,
        triangular,
    )
    for mod in modules:
        clash = set(out) & set(mod.EXAMPLES)
        if clash:  # pragma: no cover - caught by the examples test
            raise RuntimeError(f"duplicate example names: {sorted(clash)}")
        out.update(mod.EXAMPLES)
    return out


EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = _merged()


def example_names() -> list[str]:
    return sorted(EXAMPLES)


def example(name: str) -> Spec:
    """The surface object of a built-in example.

    Raises:
        InvalidInput: unknown name (code ``unknown_example``).
    """
    if name not in EXAMPLES:
        raise InvalidInput(
            f"unknown example {name!r}; known: {', '.join(example_names())}", code="unknown_example", field=("name",)
        )
    spec = EXAMPLES[name][1]()
    return {k: (np.asarray(v).tolist() if isinstance(v, np.ndarray) else v) for k, v in spec.items()}
