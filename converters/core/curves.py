"""Curves (the inputs of Coons, translational, revolution and skinning surfaces): a (rational)
B-spline curve value type, its evaluator, and the operations that make curves compatible."""

from __future__ import annotations

import functools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import limits
from .basis import basis_derivatives, compress_knots, expand_knots, find_spans
from .bspline import check_knots
from .errors import InvalidInput
from .operations import _segment_1d, elevate_1d, insert_knot_1d
from .validate import check_points, check_weights, frozen

__all__ = ["BSplineCurve", "make_compatible", "check_sections"]


@dataclass(frozen=True, eq=False)
class BSplineCurve:
    """A clamped or unclamped (rational) B-spline curve in 3-D.

    Attributes:
        degree: 1..25.
        knots, mults: distinct knots and multiplicities (OCCT's model).
        poles: (n, 3) Euclidean control points.
        weights: (n,) positive weights or None.
    """

    degree: int
    knots: np.ndarray
    mults: np.ndarray
    poles: np.ndarray
    weights: np.ndarray | None = None

    def __post_init__(self) -> None:
        if isinstance(self.degree, bool) or not isinstance(self.degree, int | np.integer):
            raise InvalidInput("degree must be an integer", code="bad_type", field=("degree",))
        if not 1 <= int(self.degree) <= limits.MAX_DEGREE:
            raise InvalidInput(
                f"degree must be between 1 and {limits.MAX_DEGREE}, got {self.degree}",
                code="degree_out_of_range",
                field=("degree",),
            )
        poles = check_points(self.poles, ("poles",), ndim=1)
        if poles.shape[0] > limits.MAX_POLES_PER_DIRECTION:
            raise InvalidInput(
                f"at most {limits.MAX_POLES_PER_DIRECTION} poles", code="too_many_poles", field=("poles",)
            )
        k, m = check_knots(self.knots, self.mults, int(self.degree), poles.shape[0], False, "")
        w = None if self.weights is None else check_weights(self.weights, poles.shape[:1], ("weights",))
        object.__setattr__(self, "degree", int(self.degree))
        object.__setattr__(self, "poles", frozen(poles))
        object.__setattr__(self, "weights", None if w is None else frozen(w))
        object.__setattr__(self, "knots", frozen(k))
        m = m.copy()
        m.setflags(write=False)
        object.__setattr__(self, "mults", m)

    @classmethod
    def from_homogeneous(cls, degree: int, flat: np.ndarray, h: np.ndarray, rational: bool) -> BSplineCurve:
        k, m = compress_knots(flat)
        w = h[:, 3]
        return cls(degree, k, m, h[:, :3] / w[:, None], w if rational else None)

    @classmethod
    def bezier(cls, poles: Any, weights: Any = None) -> BSplineCurve:
        pts = check_points(poles, ("poles",), ndim=1)
        n = pts.shape[0] - 1
        if n < 1:
            raise InvalidInput("a Bézier curve needs at least 2 poles", code="too_few_poles", field=("poles",))
        return cls(n, np.array([0.0, 1.0]), np.array([n + 1, n + 1]), pts, weights)

    @property
    def rational(self) -> bool:
        return self.weights is not None

    @functools.cached_property
    def flat(self) -> np.ndarray:
        """The expanded knot vector (read-only; computed once: the curve is immutable)."""
        f = expand_knots(self.knots, self.mults)
        f.setflags(write=False)
        return f

    def homogeneous(self) -> np.ndarray:
        return self._homogeneous.copy()

    @functools.cached_property
    def _homogeneous(self) -> np.ndarray:
        w = np.ones(self.poles.shape[0]) if self.weights is None else self.weights
        h = np.concatenate([self.poles * w[:, None], w[:, None]], axis=1)
        h.setflags(write=False)
        return h

    def domain(self) -> tuple[float, float]:
        f = self.flat
        return float(f[self.degree]), float(f[self.poles.shape[0]])

    def homogeneous_derivatives(self, t: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1, 4) derivatives of the homogeneous curve."""
        t = np.asarray(t, dtype=np.float64).ravel()
        flat, p, h = self.flat, self.degree, self._homogeneous
        spans = find_spans(flat, p, h.shape[0], t)
        b = basis_derivatives(flat, p, spans, t, min(nder, p))
        idx = (spans - p)[:, None] + np.arange(p + 1)[None, :]
        out = np.zeros((t.size, nder + 1, 4))
        out[:, : b.shape[1]] = np.einsum("kdr,krc->kdc", b, h[idx])
        return out

    def derivatives(self, t: np.ndarray, nder: int = 0) -> np.ndarray:
        """(k, nder+1, 3) Euclidean derivatives (quotient rule for rational curves)."""
        from math import comb

        h = self.homogeneous_derivatives(t, nder)
        if not self.rational:
            return h[:, :, :3]
        a, w = h[:, :, :3], h[:, :, 3]
        out = np.zeros(a.shape)
        for k in range(nder + 1):
            v = a[:, k].copy()
            for i in range(1, k + 1):
                v -= comb(k, i) * w[:, i, None] * out[:, k - i]
            out[:, k] = v / w[:, 0, None]
        return out

    def __call__(self, t: Any) -> np.ndarray:
        return self.derivatives(np.atleast_1d(np.asarray(t, dtype=np.float64)), 0)[:, 0]

    def reparametrized(self, a: float = 0.0, b: float = 1.0) -> BSplineCurve:
        """The same curve clamped and with its domain mapped affinely onto [a, b]."""
        lo, hi = self.domain()
        flat, h = _segment_1d(self.flat, self.degree, self.homogeneous(), lo, hi)
        flat = a + (flat - lo) * (b - a) / (hi - lo)
        flat[: self.degree + 1] = a
        flat[-self.degree - 1 :] = b
        return BSplineCurve.from_homogeneous(self.degree, flat, h, self.rational)

    def elevated(self, degree: int) -> BSplineCurve:
        if degree == self.degree:
            return self
        flat, h = elevate_1d(self.flat, self.degree, self.homogeneous(), degree - self.degree)
        return BSplineCurve.from_homogeneous(degree, flat, h, self.rational)

    def refined(self, flat_target: np.ndarray) -> BSplineCurve:
        """Insert knots so that the flat knot vector becomes ``flat_target`` (a superset)."""
        flat, h = self.flat, self.homogeneous()
        tk, tm = compress_knots(flat_target)
        for x, m in zip(tk, tm, strict=True):
            have = int(np.sum(flat == x))
            if m > have:
                flat, h = insert_knot_1d(flat, self.degree, h, float(x), int(m - have))
        return BSplineCurve.from_homogeneous(self.degree, flat, h, self.rational)

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": "bspline_curve",
            "degree": self.degree,
            "knots": self.knots.tolist(),
            "mults": self.mults.tolist(),
            "poles": self.poles.tolist(),
        }
        if self.weights is not None:
            out["weights"] = self.weights.tolist()
        return out


def make_compatible(curves: Sequence[BSplineCurve]) -> list[BSplineCurve]:
    """Common degree (elevation), domain [0, 1] and knot vector (merging by refinement), exactly."""
    cs = [c.reparametrized(0.0, 1.0) for c in curves]
    p = max(c.degree for c in cs)
    cs = [c.elevated(p) for c in cs]
    knots = np.unique(np.concatenate([c.knots for c in cs]))
    mults = []
    for x in knots:
        mults.append(max(int(c.mults[np.searchsorted(c.knots, x)]) if x in c.knots else 0 for c in cs))
    target = expand_knots(knots, np.array(mults))
    return [c.refined(target) for c in cs]


def check_sections(secs: Any, max_sections: int | None = None) -> tuple[BSplineCurve, ...]:
    """A list of at least two ``BSplineCurve`` sections (skinning kinds).

    Raises:
        InvalidInput: ``bad_type``, ``too_few_sections`` or ``too_many_sections`` naming ``sections``.
    """
    if isinstance(secs, str | bytes | Mapping) or not isinstance(secs, Sequence):
        raise InvalidInput("sections must be a list of curves", code="bad_type", field=("sections",))
    if len(secs) < 2:
        raise InvalidInput(
            f"at least 2 sections are needed (K + 1 >= 2), got {len(secs)}",
            code="too_few_sections",
            field=("sections",),
        )
    if max_sections is not None and len(secs) > max_sections:
        raise InvalidInput(
            f"at most {max_sections} sections, got {len(secs)}", code="too_many_sections", field=("sections",)
        )
    for i, c in enumerate(secs):
        if not isinstance(c, BSplineCurve):
            raise InvalidInput(
                f"section {i} must be a curve, got {type(c).__name__}", code="bad_type", field=("sections", i)
            )
    return tuple(secs)
