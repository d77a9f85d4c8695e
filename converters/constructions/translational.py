"""Translational surfaces t(u, v) = c1(u) + c2(v) - a and their exact tensor B-spline form.

math-spec §6 (Ch.9 §4(3)). Both curves are re-parametrized (clamped) onto [0, 1]; ``a = c1(0)``
and ``c2(0)`` must equal it within 1e-9 x the size of the curves' control polygons. The exact
B-spline has the knots of c1 along u and of c2 along v, poles ``A_i + B_j - a`` and weights
``wA_i wB_j``: its numerator is ``wB(v) A^w(u) + wA(u) B^w(v) - a wA(u) wB(v)``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from math import sqrt
from typing import Any

import numpy as np

from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput
from ..core.surface import Conversion, Domain, Surface, identity_map

__all__ = ["TranslationalSurface", "curves_size", "JOIN_TOLERANCE", "EXAMPLES"]

#: end points of curves that must meet may differ by this much, relative to the curves' size.
JOIN_TOLERANCE = 1e-9


def curves_size(curves: Sequence[BSplineCurve]) -> float:
    """Diagonal of the bounding box of all the curves' poles (at least 1e-300)."""
    pts = np.concatenate([c.poles for c in curves])
    return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)


def _as_curve(value: Any, name: str) -> BSplineCurve:
    if not isinstance(value, BSplineCurve):
        raise InvalidInput(f"{name} must be a BSplineCurve, got {type(value).__name__}", code="bad_type", field=(name,))
    return value.reparametrized(0.0, 1.0)


@dataclass(frozen=True, eq=False)
class TranslationalSurface(Surface):
    """``t(u, v) = c1(u) + c2(v) - c1(0)`` on [0, 1]².

    Attributes:
        c1: the curve along u (re-parametrized onto [0, 1] at construction).
        c2: the curve along v, starting where c1 starts.
    """

    kind = "translational"

    c1: BSplineCurve
    c2: BSplineCurve
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        c1 = _as_curve(self.c1, "c1")
        c2 = _as_curve(self.c2, "c2")
        size = curves_size([c1, c2])
        a, b = c1(0.0)[0], c2(0.0)[0]
        gap = float(np.linalg.norm(a - b))
        if gap > JOIN_TOLERANCE * size:
            raise InvalidInput(
                f"c2 must start where c1 starts: c1(0) = {a.tolist()} but c2(0) = {b.tolist()} "
                f"(gap {gap:.3g} > {JOIN_TOLERANCE:g} x size {size:.3g})",
                code="curves_not_joined",
                field=("c2",),
            )
        object.__setattr__(self, "c1", c1)
        object.__setattr__(self, "c2", c2)

    def to_spec(self) -> dict[str, Any]:
        return {"kind": self.kind, "c1": self.c1.to_spec(), "c2": self.c2.to_spec()}

    @property
    def origin(self) -> np.ndarray:
        """``a = c1(0)``."""
        return self.c1(0.0)[0]  # type: ignore[no-any-return]

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        return self.c1.knots.copy(), self.c2.knots.copy()

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: ``c1(u) + c2(v) - a``; u-derivatives are c1's, v-derivatives c2's, mixed ones vanish."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        d1 = self.c1.derivatives(u, nder)  # (k, nder+1, 3)
        d2 = self.c2.derivatives(v, nder)
        out = np.zeros((u.size, nder + 1, nder + 1, 3))
        out[:, 0, 0] = d1[:, 0] + d2[:, 0] - self.origin
        out[:, 1:, 0] = d1[:, 1:]
        out[:, 0, 1:] = d2[:, 1:]
        return out

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """The same sum on the grid us x vs: each curve evaluated once per grid line, then broadcast."""
        us = np.asarray(us, dtype=np.float64).ravel()
        vs = np.asarray(vs, dtype=np.float64).ravel()
        d1 = self.c1.derivatives(us, nder)
        d2 = self.c2.derivatives(vs, nder)
        out = np.zeros((us.size, vs.size, nder + 1, nder + 1, 3))
        out[:, :, 0, 0] = d1[:, None, 0] + (d2[None, :, 0] - self.origin)
        out[:, :, 1:, 0] = d1[:, None, 1:]
        out[:, :, 0, 1:] = d2[None, :, 1:]
        return out

    def to_bspline(self) -> Conversion:
        """Exact: knots of c1 (u) and c2 (v), poles ``A_i + B_j - a``, weights ``wA_i wB_j`` (math-spec §6)."""
        if "conversion" not in self._cache:
            c1, c2 = self.c1, self.c2
            poles = c1.poles[:, None, :] + c2.poles[None, :, :] - self.origin
            weights = None
            if c1.rational or c2.rational:
                wa = np.ones(c1.poles.shape[0]) if c1.weights is None else c1.weights
                wb = np.ones(c2.poles.shape[0]) if c2.weights is None else c2.weights
                weights = wa[:, None] * wb[None, :]
            patch = BSplineSurface(c1.degree, c2.degree, c1.knots, c1.mults, c2.knots, c2.mults, poles, weights)
            self._cache["conversion"] = Conversion(
                (patch,), True, 0.0, identity_map, "translational_tensor (poles A_i + B_j - a, weights wA_i wB_j)"
            )
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """Two per-sample identities of translational surfaces, checked against the converted patch.

        * ``parallelogram``: ``t(u, v) - [P(u, 0) + P(0, v) - P(0, 0)]`` with the native points t and
          the converted patch P (numpy's evaluator): the native surface is the translate of the
          conversion's own boundary curves.
        * ``twist``: ``|P_uv(u, v)|`` of the converted patch, which vanishes identically
          (``t_uv = 0``), rational weights included.
        """
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        patch = self.to_bspline().patches[0]
        zero = np.zeros_like(u)
        edge_u = patch.derivatives(u, zero, 0)[:, 0, 0]
        edge_v = patch.derivatives(zero, v, 0)[:, 0, 0]
        corner = patch.derivatives(np.zeros(1), np.zeros(1), 0)[0, 0, 0]
        par = np.linalg.norm(points - (edge_u + edge_v - corner), axis=-1)
        twist = np.linalg.norm(patch.derivatives(u, v, 2)[:, 1, 1], axis=-1)
        return [("parallelogram", par), ("twist", twist)]


def _tv61(rational_c2: bool) -> dict[str, Any]:
    """TV-6.1: a quarter circle translated along a cubic; optionally with c2 weights (1, 2, 0.5, 1)."""
    c2: dict[str, Any] = {
        "kind": "bspline_curve",
        "degree": 3,
        "knot_vector": [0, 0, 0, 0, 1, 1, 1, 1],
        "poles": [[1, 0, 0], [1.2, 0, 1], [0.8, 0, 2], [1, 0, 3]],
    }
    if rational_c2:
        c2["weights"] = [1.0, 2.0, 0.5, 1.0]
    return {
        "kind": "translational",
        "c1": {
            "kind": "bspline_curve",
            "degree": 2,
            "knot_vector": [0, 0, 0, 1, 1, 1],
            "poles": [[1, 0, 0], [1, 1, 0], [0, 1, 0]],
            "weights": [1.0, sqrt(0.5), 1.0],
        },
        "c2": c2,
    }


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], dict[str, Any]]]] = {
    "translational_tv61": ("TV-6.1: quarter circle translated along a cubic (math-spec §6)", lambda: _tv61(False)),
    "translational_tv61_rational": (
        "TV-6.1 with a rational cubic c2, weights (1, 2, 0.5, 1)",
        lambda: _tv61(True),
    ),
}
