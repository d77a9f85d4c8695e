"""Tensor-product (rational) Bézier surfaces: de Casteljau, matrix form, elevation, subdivision.

math-spec §1–§2. The defining evaluator is de Casteljau on homogeneous poles; derivatives use the
forward-difference nets (``basis.derivative_net``, math-spec §1.2) evaluated the same way.
``elevate_net`` is the one Bézier-net degree elevation (B-spline elevation: ``operations.elevate``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from . import limits
from .basis import derivative_net
from .bspline import BSplineSurface
from .errors import InvalidInput
from .evaluation import rational_quotient
from .surface import Conversion, Domain, Surface, identity_map
from .validate import check_points, check_weights, frozen

__all__ = [
    "BezierSurface",
    "de_casteljau",
    "bicubic_matrix_form",
    "BICUBIC_M",
    "elevate_net",
    "split_net",
    "split_1d",
]

#: parameters per chunk in scattered de Casteljau (bounds the (k, m+1, n+1, 4) temporaries).
_CHUNK = 16384

#: Bicubic basis matrix: Bernstein = (1, t, t², t³) · M.
BICUBIC_M = np.array([[1, 0, 0, 0], [-3, 3, 0, 0], [3, -6, 3, 0], [-1, 3, -3, 1]], dtype=np.float64)


def de_casteljau(points: np.ndarray, t: np.ndarray, axis: int) -> np.ndarray:
    """Reduce ``points`` along ``axis`` by de Casteljau at per-item parameters ``t``.

    Args:
        points: (k, ..., n+1, ..., c) with the curve index at ``axis`` (``axis >= 1``).
        t: (k,) parameters, one per leading item.
        axis: the axis holding the control points.

    Returns:
        the array with ``axis`` removed.
    """
    pts = np.moveaxis(points, axis, 1)
    tt = t.reshape((-1,) + (1,) * (pts.ndim - 1))
    work = pts.copy()
    for r in range(pts.shape[1] - 1, 0, -1):
        work = (1.0 - tt) * work[:, :r] + tt * work[:, 1 : r + 1]
    return work[:, 0]


def bicubic_matrix_form(poles: np.ndarray, u: float, v: float) -> np.ndarray:
    """``U · M · P · Mᵀ · Vᵀ`` for a bicubic net (P_ij with i along u; erratum E1)."""
    uu = np.array([1.0, u, u * u, u**3])
    vv = np.array([1.0, v, v * v, v**3])
    a = uu @ BICUBIC_M
    b = vv @ BICUBIC_M
    return np.einsum("i,ij...,j->...", a, np.asarray(poles, dtype=np.float64), b)


def elevate_net(h: np.ndarray, du: int = 1, dv: int = 0) -> np.ndarray:
    """Raise the degrees of a (homogeneous) net by ``du`` along axis 0 and ``dv`` along axis 1 (math-spec §1.3).

    The one tensor Bézier elevation formula ``P*_i = i/(m+1) P_{i-1} + (1 - i/(m+1)) P_i``; any
    trailing axes (coordinates, batches) ride along.
    """
    out = h
    for _ in range(du):
        m = out.shape[0] - 1
        a = (np.arange(m + 2) / (m + 1)).reshape((-1,) + (1,) * (out.ndim - 1))
        pad_lo = np.concatenate([out[:1] * 0.0, out], axis=0)
        pad_hi = np.concatenate([out, out[:1] * 0.0], axis=0)
        out = a * pad_lo + (1.0 - a) * pad_hi
    for _ in range(dv):
        out = np.swapaxes(elevate_net(np.swapaxes(out, 0, 1), 1, 0), 0, 1)
    return out


def split_1d(h: np.ndarray, t: float, axis: int) -> tuple[np.ndarray, np.ndarray]:
    """Both halves of a net split at ``t`` along ``axis`` (de Casteljau's triangle edges)."""
    w = np.moveaxis(h, axis, 0).copy()
    n = w.shape[0] - 1
    left = [w[0].copy()]
    right = [w[n].copy()]
    for _ in range(n):
        w = (1.0 - t) * w[:-1] + t * w[1:]
        left.append(w[0].copy())
        right.append(w[-1].copy())
    lo = np.moveaxis(np.stack(left), 0, axis)
    hi = np.moveaxis(np.stack(right[::-1]), 0, axis)
    return lo, hi


def split_net(h: np.ndarray, g: float, k: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The four sub-nets at (g, k) ∈ (0,1)²: G (u≤g,v≤k), Q (u≤g,v≥k), R (u≥g,v≤k), W (u≥g,v≥k).

    math-spec §1.4 (Ch.7 (7.2.7)–(7.2.10) with erratum E3). Works on any trailing coordinates.
    """
    lo, hi = split_1d(h, g, 0)
    gg, qq = split_1d(lo, k, 1)
    rr, ww = split_1d(hi, k, 1)
    return gg, qq, rr, ww


@dataclass(frozen=True, eq=False)
class BezierSurface(Surface):
    """A tensor-product Bézier surface of degree (m, n) on [0, 1]².

    Attributes:
        poles: (m+1, n+1, 3) control points, i along u.
        weights: (m+1, n+1) positive weights, or None.
    """

    kind = "bezier"

    poles: np.ndarray
    weights: np.ndarray | None = None

    def __post_init__(self) -> None:
        poles = check_points(self.poles, ("poles",), ndim=2)
        m, n = poles.shape[0] - 1, poles.shape[1] - 1
        for name, d in (("u", m), ("v", n)):
            if not 1 <= d <= limits.MAX_DEGREE:
                raise InvalidInput(
                    f"Bézier degree along {name} is {d} (poles - 1); it must be between 1 and {limits.MAX_DEGREE}",
                    code="degree_out_of_range",
                    field=("poles",),
                )
        w = None if self.weights is None else check_weights(self.weights, poles.shape[:2], ("weights",))
        object.__setattr__(self, "poles", frozen(poles))
        object.__setattr__(self, "weights", None if w is None else frozen(w))

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": "bezier", "poles": self.poles.tolist()}
        if self.weights is not None:
            out["weights"] = self.weights.tolist()
        return out

    @classmethod
    def from_homogeneous(cls, h: np.ndarray, rational: bool) -> BezierSurface:
        w = h[..., 3]
        return cls(h[..., :3] / w[..., None], w if rational else None)

    @property
    def degrees(self) -> tuple[int, int]:
        return self.poles.shape[0] - 1, self.poles.shape[1] - 1

    @property
    def rational(self) -> bool:
        return self.weights is not None

    def homogeneous(self) -> np.ndarray:
        w = np.ones(self.poles.shape[:2]) if self.weights is None else self.weights
        return np.concatenate([self.poles * w[..., None], w[..., None]], axis=-1)

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def control_points(self) -> np.ndarray:
        return self.poles.reshape(-1, 3)

    def homogeneous_derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, K, K, 4) by de Casteljau on the difference nets."""
        h = self.homogeneous()
        m, n = self.degrees
        u = np.asarray(u, float).ravel()
        v = np.asarray(v, float).ravel()
        out = np.zeros((u.size, nder + 1, nder + 1, 4))
        for a in range(min(nder, m) + 1):
            for b in range(min(nder - a, n) + 1):
                net = derivative_net(h, a, b)
                for s in range(0, u.size, _CHUNK):
                    uu, vv = u[s : s + _CHUNK], v[s : s + _CHUNK]
                    tiled = np.broadcast_to(net, (uu.size, *net.shape))
                    rows = de_casteljau(tiled, uu, axis=1)  # (k, n-b+1, 4): the control curve Q_j(u)
                    out[s : s + _CHUNK, a, b] = de_casteljau(rows, vv, axis=1)
        return out

    def homogeneous_derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """(a, b, K, K, 4): control curves Q_j(u) once per u value, then de Casteljau in v."""
        h = self.homogeneous()
        m, n = self.degrees
        us = np.asarray(us, float).ravel()
        vs = np.asarray(vs, float).ravel()
        out = np.zeros((us.size, vs.size, nder + 1, nder + 1, 4))
        for a in range(min(nder, m) + 1):
            for b in range(min(nder - a, n) + 1):
                net = derivative_net(h, a, b)
                rows = de_casteljau(np.broadcast_to(net, (us.size, *net.shape)), us, axis=1)  # (a, n-b+1, 4)
                for s in range(0, vs.size, max(1, _CHUNK // max(us.size, 1))):
                    vv = vs[s : s + max(1, _CHUNK // max(us.size, 1))]
                    tiled = np.broadcast_to(rows[None], (vv.size, *rows.shape))  # (bv, a, n-b+1, 4)
                    val = de_casteljau(tiled, vv, axis=2)  # (bv, a, 4)
                    out[:, s : s + vv.size, a, b] = np.swapaxes(val, 0, 1)
        return out

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        h = self.homogeneous_derivatives(u, v, nder)
        return rational_quotient(h, nder) if self.rational else h[..., :3]

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        h = self.homogeneous_derivatives_grid(us, vs, nder)
        return rational_quotient(h, nder) if self.rational else h[..., :3]

    def as_bspline(self) -> BSplineSurface:
        """The same surface as a B-spline with knots {0, 1} and end multiplicities degree + 1."""
        m, n = self.degrees
        ends = np.array([0.0, 1.0])
        return BSplineSurface(m, n, ends, np.array([m + 1] * 2), ends, np.array([n + 1] * 2), self.poles, self.weights)

    def to_bspline(self) -> Conversion:
        return Conversion((self.as_bspline(),), True, 0.0, identity_map, "bezier_as_bspline")

    def elevate(self, du: int, dv: int) -> BezierSurface:
        """Degree elevation by (du, dv) on homogeneous poles (math-spec §1.3)."""
        m, n = self.degrees
        if m + du > limits.MAX_DEGREE or n + dv > limits.MAX_DEGREE:
            raise InvalidInput(
                f"elevated degree ({m + du}, {n + dv}) exceeds {limits.MAX_DEGREE}",
                code="degree_out_of_range",
                field=("u_degree" if m + du > limits.MAX_DEGREE else "v_degree",),
            )
        return BezierSurface.from_homogeneous(elevate_net(self.homogeneous(), du, dv), self.rational)

    def split(self, g: float, k: float) -> tuple[BezierSurface, BezierSurface, BezierSurface, BezierSurface]:
        """The four sub-patches at (g, k) ∈ (0,1)², each re-parametrized to [0, 1]²."""
        for name, t in (("u", g), ("v", k)):
            if not 0.0 < t < 1.0:
                raise InvalidInput(
                    f"split parameter {name} must lie strictly inside (0, 1), got {t!r}",
                    code="split_outside_domain",
                    field=(name,),
                )
        nets = split_net(self.homogeneous(), g, k)
        return tuple(BezierSurface.from_homogeneous(x, self.rational) for x in nets)  # type: ignore[return-value]
