"""Surfaces of revolution and the torus: a generatrix turned by exact rational circles (math-spec §2.3–2.5, §4).

A rational circle parametrization does not run at constant speed: the angle the parameter stands for is
a Möbius-type function of it. Every rational quadratic circular arc of sweep Θ (|Θ| <= π) whose end
weights are w0, w2 (so that w1² = w0 w2 cos²(Θ/2)) sweeps the angle

    γ(t) = 2·atan2(p t, q0 (1 - t) + q1 t),   T = tan(Θ/4), p = 2T, q0 = (1 + T²) c, q1 = 1 - T²,

with ``c = sqrt(w0 / w2)`` (c = 1 in standard form; the 7-point circle's quarters have c = √2 and 1/√2).
(Proof: in standard form tan(β/2) is odd-linear in 2t - 1 about the arc's middle; the weight change
w_i -> w_i c^i is the reparametrization s = t / (c (1 - t) + t).) Thm 7.5.3's cubic half turn with
h0 h3 = 9 h1 h2 is a quadratic half turn with its middle point at infinity times a linear factor; it
sweeps γ(t) = 2·atan2(t, c (1 - t)) with ``c = sqrt(h0 / (3 h2))`` — the same formula at Θ = π.
These angle maps are the native evaluators (``Arc``, ``RationalCircle``); the exact conversions use
the circles' own control points (§4.1 seven-point, §4.2 nine-point, Thm 7.5.1 biquadratic pieces,
Thm 7.5.3 / corrected Thm 7.5.2 bicubic pieces), so the cross-check compares two descriptions.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.bezier import elevate_net
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput
from ..core.surface import Conversion, Domain, Oracle, ParamMap, Surface, identity_map
from ..core.validate import (
    as_float_array,
    check_nder,
    choice_field,
    frozen,
    number_field,
    point_field,
)

__all__ = [
    "RevolutionSurface",
    "TorusSurface",
    "Arc",
    "RationalCircle",
    "CircleSegment",
    "CircleScheme",
    "seven_point_circle",
    "nine_point_circle",
    "biquadratic_circle",
    "bicubic_circle",
    "biquadratic_revolution_net",
    "bicubic_half_revolution_net",
    "bicubic_revolution_net",
    "revolve_derivatives",
    "revolve_patches",
    "grid_param_map",
    "EXAMPLES",
    "TAU",
]

TAU = 2.0 * math.pi
#: |angle - 2π| below which a revolution counts as a full turn (and the largest accepted excess).
FULL_TURN_SLACK = 1e-12
#: pole distances from the axis below this x the generatrix's extent count as touching the axis.
AXIS_TOUCH_TOLERANCE = 1e-12
#: pole distances from the plane through the axis above this x the extent: the generatrix is not planar.
PLANARITY_TOLERANCE = 1e-9
#: relative tolerance of Thm 7.5.3's weight condition h0 h3 = 9 h1 h2.
BICUBIC_CONDITION_TOLERANCE = 1e-12
#: highest derivative order of the native evaluators.
MAX_NDER = 2

REVOLUTION_METHODS = ("auto", "seven_point", "nine_point", "biquadratic", "bicubic")
TORUS_METHODS = ("seven_point", "nine_point")


# ============================================================ field validation shared by the constructions
# ============================================================ the rational circle, natively
@dataclass(frozen=True)
class Arc:
    """A rational circular arc described by the angle its parameter t ∈ [0, 1] stands for.

    Attributes:
        start: angle at t = 0 (radians).
        sweep: signed angle swept from t = 0 to t = 1, 0 < |sweep| <= π.
        ratio: the weight ratio c of the module docstring (sqrt(w0/w2) for a quadratic arc,
            sqrt(h0/(3 h2)) for Thm 7.5.3's cubic half turn); 1 for standard form.
    """

    start: float
    sweep: float
    ratio: float = 1.0

    def angle(self, t: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1): the angle start + γ(t) and its derivatives in t."""
        out = self._sweep_angle(t, nder)
        out[:, 0] += self.start
        return out

    def _sweep_angle(self, t: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1): γ(t) (the angle swept since t = 0) and its derivatives."""
        tt = np.asarray(t, dtype=np.float64).ravel()
        big_t = math.tan(self.sweep / 4.0)
        p = 2.0 * big_t
        q0 = (1.0 + big_t * big_t) * self.ratio
        q1 = 1.0 - big_t * big_t
        num = p * tt
        den = q0 * (1.0 - tt) + q1 * tt
        out = np.zeros((tt.size, nder + 1))
        out[:, 0] = 2.0 * np.arctan2(num, den)
        if nder >= 1:
            n2 = num * num + den * den
            out[:, 1] = 2.0 * p * q0 / n2
            if nder >= 2:
                out[:, 2] = -4.0 * p * q0 * (p * num + (q1 - q0) * den) / (n2 * n2)
        return out

    def reversed(self) -> Arc:
        """The same arc run backwards: from start + sweep, sweeping −sweep, ratio 1/c (weights reversed)."""
        return Arc(self.start + self.sweep, -self.sweep, 1.0 / self.ratio)

    def unit(self, t: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1, 2): derivatives in t of (cos φ(t), sin φ(t)).

        The first half is measured from the start, the second half from the end (the reversed arc at
        1 − t), each turned by the exactly rounded direction of its end point: the arc's end points
        come out exact (cos(π/2) is 0, not 6e-17), so a pole row is exactly degenerate.
        """
        tt = np.asarray(t, dtype=np.float64).ravel()
        out = np.zeros((tt.size, nder + 1, 2))
        lo = tt < 0.5
        for sel, arc, s, sign in ((lo, self, tt, 1.0), (~lo, self.reversed(), 1.0 - tt, -1.0)):
            if not sel.any():
                continue
            delta = arc._sweep_angle(s[sel], nder) * (sign ** np.arange(nder + 1))
            local = _unit_derivatives(delta)
            cb, sb = _snap(np.array([math.cos(arc.start), math.sin(arc.start)]))
            out[sel, :, 0] = cb * local[..., 0] - sb * local[..., 1]
            out[sel, :, 1] = sb * local[..., 0] + cb * local[..., 1]
        return out


def _unit_derivatives(phi: np.ndarray) -> np.ndarray:
    """(k, K, 2) derivatives of (cos φ, sin φ) from (k, K) derivatives of φ (K <= 3)."""
    k, big_k = phi.shape
    c, s = np.cos(phi[:, 0]), np.sin(phi[:, 0])
    out = np.zeros((k, big_k, 2))
    out[:, 0, 0], out[:, 0, 1] = c, s
    if big_k > 1:
        d1 = phi[:, 1]
        out[:, 1, 0], out[:, 1, 1] = -s * d1, c * d1
    if big_k > 2:
        d1, d2 = phi[:, 1], phi[:, 2]
        out[:, 2, 0] = -s * d2 - c * d1 * d1
        out[:, 2, 1] = c * d2 - s * d1 * d1
    return out


@dataclass(frozen=True)
class RationalCircle:
    """A piecewise rational circle parametrization over [0, 1]: arc k runs over [breaks[k], breaks[k+1]].

    At an interior break the arc on the right is used (as OCCT and the B-spline evaluator do).
    """

    breaks: tuple[float, ...]
    arcs: tuple[Arc, ...]

    def locate(self, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(piece index, local t, dt/du) for each u."""
        b = np.asarray(self.breaks)
        uu = np.asarray(u, dtype=np.float64).ravel()
        k = np.clip(np.searchsorted(b, uu, side="right") - 1, 0, len(self.arcs) - 1)
        width = b[k + 1] - b[k]
        return k, (uu - b[k]) / width, 1.0 / width

    def angles(self, u: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1): φ(u) and its derivatives in u."""
        k, t, scale = self.locate(u)
        out = np.zeros((t.size, nder + 1))
        for i, arc in enumerate(self.arcs):
            sel = k == i
            if sel.any():
                out[sel] = arc.angle(t[sel], nder) * (scale[sel, None] ** np.arange(nder + 1))
        return out

    def unit(self, u: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1, 2): derivatives in u of the point (cos φ(u), sin φ(u)) on the unit circle."""
        k, t, scale = self.locate(u)
        out = np.zeros((t.size, nder + 1, 2))
        for i, arc in enumerate(self.arcs):
            sel = k == i
            if sel.any():
                out[sel] = arc.unit(t[sel], nder) * (scale[sel, None, None] ** np.arange(nder + 1)[None, :, None])
        return out


@dataclass(frozen=True)
class CircleSegment:
    """Control data of (part of) a unit circle as a 2-D rational B-spline over [0, 1].

    Attributes:
        degree: 2 or 3.
        knots, mults: distinct knots on [0, 1] and multiplicities.
        points: (n, 2) Euclidean control points on the unit scale.
        weights: (n,) positive weights.
    """

    degree: int
    knots: tuple[float, ...]
    mults: tuple[int, ...]
    points: np.ndarray
    weights: np.ndarray

    @classmethod
    def bezier(cls, points: np.ndarray, weights: np.ndarray) -> CircleSegment:
        d = len(weights) - 1
        return cls(d, (0.0, 1.0), (d + 1, d + 1), frozen(points), frozen(weights))


@dataclass(frozen=True)
class CircleScheme:
    """A circle construction: its native angle map and its exact control data.

    Attributes:
        name: the method's name.
        circle: the native parametrization (angle maps per arc).
        segments: one B-spline over the whole of [0, 1], or one Bézier arc per piece of
            ``segment_breaks``.
        segment_breaks: parameter values where the segments (patches) meet, (0, 1) for one segment.
    """

    name: str
    circle: RationalCircle
    segments: tuple[CircleSegment, ...]
    segment_breaks: tuple[float, ...]

    def rotated(self, alpha: float) -> CircleScheme:
        """The same scheme turned by ``alpha`` radians (arcs start later, control points rotated)."""
        ca, sa = math.cos(alpha), math.sin(alpha)
        rot = np.array([[ca, sa], [-sa, ca]])  # row vectors: p @ rot = R(alpha) p
        segs = tuple(
            CircleSegment(s.degree, s.knots, s.mults, frozen(_snap(s.points @ rot)), s.weights) for s in self.segments
        )
        arcs = tuple(Arc(a.start + alpha, a.sweep, a.ratio) for a in self.circle.arcs)
        return CircleScheme(self.name, RationalCircle(self.circle.breaks, arcs), segs, self.segment_breaks)


def _snap(points: np.ndarray) -> np.ndarray:
    """Round coordinates within 4 ulp of an integer (cos(π/2) = 6e-17 -> 0) so adjacent patches share poles."""
    r = np.round(points)
    return np.where(np.abs(points - r) <= 4 * np.finfo(np.float64).eps * np.maximum(np.abs(r), 1.0), r, points)


_S = math.sqrt(0.5)


def seven_point_circle() -> CircleScheme:
    """The text's square-based 7-point circle (math-spec §4.1, erratum E19).

    Knots [0,0,0,¼,½,½,¾,1,1,1]; points (1,0),(1,1),(−1,1),(−1,0),(−1,−1),(1,−1),(1,0);
    weights (1,½,½,1,½,½,1). Split at its knots it is four quarter arcs with Bézier weights
    (1,½,½), (½,½,1), (1,½,½), (½,½,1), so c = √2, 1/√2, √2, 1/√2.
    """
    pts = np.array([(1, 0), (1, 1), (-1, 1), (-1, 0), (-1, -1), (1, -1), (1, 0)], dtype=np.float64)
    w = np.array([1, 0.5, 0.5, 1, 0.5, 0.5, 1], dtype=np.float64)
    seg = CircleSegment(2, (0.0, 0.25, 0.5, 0.75, 1.0), (3, 1, 2, 1, 3), frozen(pts), frozen(w))
    r2 = math.sqrt(2.0)
    arcs = tuple(Arc(k * math.pi / 2, math.pi / 2, r2 if k % 2 == 0 else 1.0 / r2) for k in range(4))
    return CircleScheme("seven_point", RationalCircle((0.0, 0.25, 0.5, 0.75, 1.0), arcs), (seg,), (0.0, 1.0))


def nine_point_circle() -> CircleScheme:
    """The 9-point circle (math-spec §4.2): knots [0,0,0,¼,¼,½,½,¾,¾,1,1,1], weights (1,s,1,...), s = √2/2."""
    pts = np.array([(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)], dtype=np.float64)
    w = np.array([1, _S, 1, _S, 1, _S, 1, _S, 1], dtype=np.float64)
    seg = CircleSegment(2, (0.0, 0.25, 0.5, 0.75, 1.0), (3, 2, 2, 2, 3), frozen(pts), frozen(w))
    arcs = tuple(Arc(k * math.pi / 2, math.pi / 2) for k in range(4))
    return CircleScheme("nine_point", RationalCircle((0.0, 0.25, 0.5, 0.75, 1.0), arcs), (seg,), (0.0, 1.0))


def _to_world(points_t: np.ndarray, x_axis: tuple[float, float], y_axis: tuple[float, float]) -> np.ndarray:
    """Map 2-D points of a theorem's frame (x_T, y_T) into the rotation plane: x_T·x_axis + y_T·y_axis."""
    return points_t[:, :1] * np.asarray(x_axis)[None, :] + points_t[:, 1:2] * np.asarray(y_axis)[None, :]


def _pieces(angle: float, max_sweep: float) -> int:
    """Fewest equal pieces of sweep <= max_sweep (1e-9 relative slack)."""
    return max(1, math.ceil(angle / max_sweep - 1e-9))


def _uniform_breaks(n: int) -> tuple[float, ...]:
    return tuple(k / n for k in range(n + 1))


def biquadratic_circle(angle: float) -> CircleScheme:
    """Arcs of Thm 7.5.1: n = ceil(angle / (π/2)) equal pieces, each a rational quadratic of sweep <= π/2.

    Each piece is the theorem's rotation by ±θ (θ = sweep/2 <= π/4 < π/2) of the unit point
    (y, z) = (1, 0): R_0 = (−sinθ, cosθ), R_1 = (0, 1/cosθ), R_2 = (sinθ, cosθ), weights
    h = (1, cosθ, 1) (h1² = h0 h2 cos²θ), placed so that piece k starts at k·sweep.
    """
    n = _pieces(angle, math.pi / 2)
    sweep = angle / n
    theta = sweep / 2.0
    unit_net, unit_w = biquadratic_revolution_net([1.0, 1.0], [0.0, 0.0], [1.0, 1.0], theta)
    local = unit_net[0, :, :2]  # rotation row of the unit generatrix point, theorem frame (x_T, y_T)
    segs = []
    arcs = []
    for k in range(n):
        mid = k * sweep + theta
        pts = _snap(_to_world(local, (-math.sin(mid), math.cos(mid)), (math.cos(mid), math.sin(mid))))
        segs.append(CircleSegment.bezier(pts, unit_w[0]))
        arcs.append(Arc(k * sweep, sweep))
    breaks = _uniform_breaks(n)
    return CircleScheme("biquadratic", RationalCircle(breaks, tuple(arcs)), tuple(segs), breaks)


def bicubic_circle(angle: float) -> CircleScheme:
    """Arcs of Thm 7.5.3 (half turns) or of the corrected Thm 7.5.2: n = ceil(angle / π) equal pieces.

    A piece of sweep π is Thm 7.5.3's rotation by ±π/2 of the unit point with h = (1, ⅓, ⅓, 1)
    (h0 h3 = 9 h1 h2, common sign σ = +1, erratum E9): control points (−1,0), (−1,2), (1,2), (1,0).
    A piece of sweep < π uses Thm 7.5.2 (erratum E8) with the degree-elevated quadratic arc as the
    trajectory: h = (1, (1+2cosθ)/3, (1+2cosθ)/3, 1), θ = sweep/2.
    """
    n = _pieces(angle, math.pi)
    sweep = angle / n
    segs = []
    arcs = []
    if sweep >= math.pi * (1.0 - 1e-9):  # a half turn (within 1e-9 relative): Thm 7.5.3
        sweep = math.pi
        h = np.array([1.0, 1.0 / 3.0, 1.0 / 3.0, 1.0])
        unit_net, unit_w = bicubic_half_revolution_net([1.0, 1.0], [0.0, 0.0], [1.0, 1.0], h)
        local = unit_net[0, :, :2]
        weights = unit_w[0]
        ratio = math.sqrt(h[0] / (3.0 * h[2]))
        for k in range(n):
            a = k * sweep
            pts = _snap(_to_world(local, (-math.cos(a), -math.sin(a)), (-math.sin(a), math.cos(a))))
            segs.append(CircleSegment.bezier(pts, weights))
            arcs.append(Arc(a, sweep, ratio))
    else:
        theta = sweep / 2.0
        quad = np.array(
            [
                [math.cos(theta), -math.sin(theta), 1.0],
                [1.0, 0.0, math.cos(theta)],  # (1/cosθ, 0) with weight cosθ: homogeneous (1, 0, cosθ)
                [math.cos(theta), math.sin(theta), 1.0],
            ]
        )
        cubic = elevate_net(quad, 1, 0)  # homogeneous (x w, y w, w), the trajectory of Thm 7.5.2
        weights = cubic[:, 2]
        local = cubic[:, :2] / weights[:, None]
        for k in range(n):
            mid = k * sweep + theta
            pts = _snap(_to_world(local, (math.cos(mid), math.sin(mid)), (-math.sin(mid), math.cos(mid))))
            segs.append(CircleSegment.bezier(pts, weights))
            arcs.append(Arc(k * sweep, sweep))
    breaks = _uniform_breaks(n)
    return CircleScheme("bicubic", RationalCircle(breaks, tuple(arcs)), tuple(segs), breaks)


# ============================================================ the theorems of Ch.7 §7.5, literally
def _generatrix_arrays(y: Any, z: Any, g: Any, n: int | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    yy = as_float_array(y, ("y",), ndim=1)
    zz = as_float_array(z, ("z",), ndim=1)
    gg = as_float_array(g, ("g",), ndim=1)
    if not (yy.size == zz.size == gg.size) or (n is not None and yy.size != n):
        want = f"{n}" if n is not None else "the same number of"
        raise InvalidInput(f"y, z and g need {want} values", code="length_mismatch", field=("y",))
    if np.any(gg <= 0.0):
        raise InvalidInput("generatrix weights g must be > 0", code="weight_not_positive", field=("g",))
    scale = max(float(np.abs(yy).max()), 1e-300)
    if yy.min() < -AXIS_TOUCH_TOLERANCE * scale and yy.max() > AXIS_TOUCH_TOLERANCE * scale:
        raise InvalidInput(
            "the generatrix has points on both sides of the axis (y of mixed sign): the surface would intersect itself",
            code="generatrix_crosses_axis",
            field=("y",),
        )
    return yy, zz, gg


def biquadratic_revolution_net(
    y: Any, z: Any, g: Any, theta: float, h0: float = 1.0, h2: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """Thm 7.5.1: the generatrix (y_i, z_i), weights g_i, in the yz-plane rotated by ±θ about z.

    ``R_i0 = (−y_i sinθ, y_i cosθ, z_i)``, ``R_i1 = (0, y_i/cosθ, z_i)``, ``R_i2 = (y_i sinθ, y_i cosθ, z_i)``,
    ``ω_ij = g_i h_j`` with ``h1² = h0 h2 cos²θ`` (math-spec §2.3). Any number of generatrix points
    (the theorem's quadratic generatrix is the case of 3).

    Args:
        y, z, g: generatrix control points (distance from the axis, height) and weights.
        theta: half the rotation angle, 0 < θ < π/2.
        h0, h2: end weights of the rotation (> 0).

    Returns:
        (poles (m+1, 3, 3), weights (m+1, 3)), i along the generatrix, j along the rotation.

    Raises:
        InvalidInput: θ outside (0, π/2) (``angle_out_of_range``), non-positive weights, y of mixed sign.
    """
    yy, zz, gg = _generatrix_arrays(y, z, g)
    if not (isinstance(theta, int | float) and 0.0 < theta < math.pi / 2):
        raise InvalidInput("Thm 7.5.1 needs 0 < θ < π/2", code="angle_out_of_range", field=("theta",))
    if not (h0 > 0.0 and h2 > 0.0):
        raise InvalidInput("rotation weights must be > 0", code="weight_not_positive", field=("h",))
    st, ct = math.sin(theta), math.cos(theta)
    h = np.array([h0, math.sqrt(h0 * h2) * ct, h2])
    poles = np.zeros((yy.size, 3, 3))
    poles[:, 0] = np.stack([-yy * st, yy * ct, zz], axis=-1)
    poles[:, 1] = np.stack([0.0 * yy, yy / ct, zz], axis=-1)
    poles[:, 2] = np.stack([yy * st, yy * ct, zz], axis=-1)
    return poles, np.outer(gg, h)


def bicubic_half_revolution_net(
    y: Any, z: Any, g: Any, h: Any, signs: tuple[int, int] = (1, 1)
) -> tuple[np.ndarray, np.ndarray]:
    """Thm 7.5.3: the generatrix (y_i >= 0, z_i), weights g_i, rotated by ±π/2 about z (a half turn).

    ``z_ij = z_i``; ``x_i0 = x_i1 = −y_i``, ``x_i2 = x_i3 = y_i``; ``y_i0 = y_i3 = 0``;
    ``y_i1 = σ1 √h⁽¹⁾ y_i``, ``y_i2 = σ2 √h⁽²⁾ y_i`` with ``h⁽¹⁾ = 4h0h2/(3h1²)``, ``h⁽²⁾ = 4h1h3/(3h2²)``
    and the condition ``h0 h3 = 9 h1 h2``; weights ``g_i h_j`` (math-spec §2.4). Only one common sign
    σ1 = σ2 gives a circle (erratum E9); ``signs`` exists to demonstrate that.

    Args:
        y, z, g: generatrix control points and weights (any number of them).
        h: the four rotation weights.
        signs: (σ1, σ2), each ±1.

    Returns:
        (poles (m+1, 4, 3), weights (m+1, 4)), i along the generatrix, j along the rotation.

    Raises:
        InvalidInput: the weight condition fails (``bicubic_weight_condition``), weights not > 0,
            signs not ±1, y of mixed sign.
    """
    yy, zz, gg = _generatrix_arrays(y, z, g)
    hh = as_float_array(h, ("h",), ndim=1)
    if hh.shape != (4,) or np.any(hh <= 0.0):
        raise InvalidInput("h must be four weights > 0", code="weight_not_positive", field=("h",))
    lhs, rhs = hh[0] * hh[3], 9.0 * hh[1] * hh[2]
    if abs(lhs - rhs) > BICUBIC_CONDITION_TOLERANCE * max(lhs, rhs):
        raise InvalidInput(
            f"Thm 7.5.3 needs h0 h3 = 9 h1 h2 (got {lhs:.17g} vs {rhs:.17g}); otherwise the result is no "
            "surface of revolution",
            code="bicubic_weight_condition",
            field=("h",),
        )
    if any(s not in (1, -1) for s in signs):
        raise InvalidInput("signs must be +1 or -1", code="bad_sign", field=("signs",))
    r1 = signs[0] * math.sqrt(4.0 * hh[0] * hh[2] / (3.0 * hh[1] ** 2))
    r2 = signs[1] * math.sqrt(4.0 * hh[1] * hh[3] / (3.0 * hh[2] ** 2))
    poles = np.zeros((yy.size, 4, 3))
    poles[:, :, 2] = zz[:, None]
    poles[:, 0, 0] = poles[:, 1, 0] = -yy
    poles[:, 2, 0] = poles[:, 3, 0] = yy
    poles[:, 1, 1] = r1 * yy
    poles[:, 2, 1] = r2 * yy
    return poles, np.outer(gg, hh)


def bicubic_revolution_net(
    y: Any, z: Any, g: Any, trajectory: Any, h: Any, literal: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Thm 7.5.2, corrected (erratum E8): ``R_ij = (y_i / y_0) R̂_j + z_i k``, ``ω_ij = g_i h_j``.

    ``R̂_j`` are the xy-components of the control points of the circle arc (radius y_0 about the z axis)
    traced by the generatrix's first point. Read literally the text uses the trajectory's full control
    points R_j(0) = (x̂_j, ŷ_j, z_0), which shifts the surface by y_i z_0 / y_0 along z
    (``literal=True`` reproduces that, for the record: TV-2.4).

    Args:
        y, z, g: generatrix control points (distance, height) and weights, y_0 != 0.
        trajectory: (n+1, 2) xy control points of the arc of radius |y_0|.
        h: (n+1,) its weights.
        literal: use the text's unreduced R_j(0) (wrong; documents E8).

    Returns:
        (poles (m+1, n+1, 3), weights (m+1, n+1)).

    Raises:
        InvalidInput: y_0 = 0 (``zero_start_radius``), shapes, weights.
    """
    yy, zz, gg = _generatrix_arrays(y, z, g)
    traj = as_float_array(trajectory, ("trajectory",), ndim=2)
    hh = as_float_array(h, ("h",), ndim=1)
    if traj.shape[1] != 2 or traj.shape[0] != hh.size or hh.size < 2:
        raise InvalidInput("trajectory must be (n+1, 2) with n+1 weights h", code="bad_shape", field=("trajectory",))
    if np.any(hh <= 0.0):
        raise InvalidInput("h must be > 0", code="weight_not_positive", field=("h",))
    if yy[0] == 0.0:
        raise InvalidInput("Thm 7.5.2 needs y_0 != 0", code="zero_start_radius", field=("y", 0))
    ratio = yy / yy[0]
    poles = np.zeros((yy.size, hh.size, 3))
    poles[:, :, :2] = ratio[:, None, None] * traj[None, :, :]
    poles[:, :, 2] = zz[:, None] + (ratio[:, None] * zz[0] if literal else 0.0)
    return poles, np.outer(gg, hh)


# ============================================================ native derivatives and exact patches
def revolve_derivatives(
    circle: np.ndarray, profile: np.ndarray, origin: np.ndarray, frame: np.ndarray, nder: int
) -> np.ndarray:
    """Derivatives of ``S(u, v) = O + z(v) a + x(v) E(u) + y(v) E⊥(u)``, E = cos φ e1 + sin φ e2.

    Args:
        circle: (..., K, 2) derivatives in u of (cos φ(u), sin φ(u)).
        profile: (..., K, 3) derivatives in v of the generatrix's local coordinates (x, y, z) in the frame;
            the leading shapes of ``circle`` and ``profile`` broadcast: (k,) and (k,) for scattered
            points, (nu, 1) and (1, nv) for a grid.
        origin: (3,) a point of the axis.
        frame: (3, 3) rows e1, e2, a (orthonormal, right-handed).
        nder: highest total order.

    Returns:
        (..., K, K, 3), entry [..., i, j] = ∂^{i+j} S / ∂u^i ∂v^j, zero where i + j > nder.
    """
    e1, e2, ax = frame
    cs, sn = circle[..., 0:1], circle[..., 1:2]
    big_e = cs * e1 + sn * e2  # (..., K, 3)
    big_ep = -sn * e1 + cs * e2
    x, y, z = profile[..., 0], profile[..., 1], profile[..., 2]
    big_k = nder + 1
    out = np.zeros(np.broadcast_shapes(circle.shape[:-2], profile.shape[:-2]) + (big_k, big_k, 3))
    for i in range(big_k):
        for j in range(big_k - i):
            val = x[..., j, None] * big_e[..., i, :] + y[..., j, None] * big_ep[..., i, :]
            if i == 0:
                val = val + z[..., j, None] * ax
            out[..., i, j, :] = val
    out[..., 0, 0, :] += origin
    return out


def revolve_patches(
    segments: Sequence[CircleSegment],
    local_poles: np.ndarray,
    weights: np.ndarray | None,
    degree: int,
    knots: np.ndarray,
    mults: np.ndarray,
    origin: np.ndarray,
    frame: np.ndarray,
) -> tuple[BSplineSurface, ...]:
    """The exact patches: ``P_ij = O + z_j a + (x_j c_i − y_j s_i) e1 + (x_j s_i + y_j c_i) e2``, ``ω_ij = w_i g_j``.

    This is §4.3 (P&T A8.1) and the corrected Thm 7.5.2 for each circle segment (c_i, s_i; w_i)
    and the generatrix poles in local coordinates (x_j, y_j, z_j; g_j); y_j is the out-of-plane part
    (zero for a generatrix in a plane through the axis).

    Args:
        segments: the circle's control data (one patch per segment).
        local_poles: (n, 3) generatrix poles in the frame's coordinates, relative to ``origin``.
        weights: (n,) generatrix weights or None.
        degree, knots, mults: the generatrix's degree, distinct knots on [0, 1] and multiplicities.
        origin: (3,) a point of the axis.
        frame: (3, 3) rows e1, e2, a.

    Returns:
        One BSplineSurface per circle segment, u along the circle, v along the generatrix.
    """
    e1, e2, ax = frame
    x, y, z = local_poles[:, 0], local_poles[:, 1], local_poles[:, 2]
    g = np.ones(len(x)) if weights is None else np.asarray(weights)
    out = []
    for seg in segments:
        c, s = seg.points[:, 0:1], seg.points[:, 1:2]
        along_e1 = x[None, :] * c - y[None, :] * s  # (n_circle, n_gen)
        along_e2 = x[None, :] * s + y[None, :] * c
        poles = origin + z[None, :, None] * ax + along_e1[..., None] * e1 + along_e2[..., None] * e2
        out.append(
            BSplineSurface(
                seg.degree,
                degree,
                np.array(seg.knots),
                np.array(seg.mults),
                np.asarray(knots),
                np.asarray(mults),
                poles,
                np.outer(seg.weights, g),
            )
        )
    return tuple(out)


def grid_param_map(
    u_breaks: Sequence[float], v_breaks: Sequence[float]
) -> tuple[ParamMap, Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]] | None]:
    """Parameter map of a grid of patches over [0, 1]²: patch index ``k * nv + l`` (k along u, l along v).

    Patch (k, l) covers [u_k, u_{k+1}] x [v_l, v_{l+1}], re-parametrized affinely onto [0, 1]²; a
    parameter on an interior break belongs to the patch on its right (upper) side. One segment in a
    direction keeps the construction's parameter. Returns (param_map, scales); scales is None for a
    single patch.
    """
    ub = np.asarray(u_breaks, dtype=np.float64)
    vb = np.asarray(v_breaks, dtype=np.float64)
    nu, nv = ub.size - 1, vb.size - 1
    if nu == 1 and nv == 1:
        return identity_map, None

    def locate(b: np.ndarray, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        k = np.clip(np.searchsorted(b, x, side="right") - 1, 0, b.size - 2)
        width = b[k + 1] - b[k]
        return k, (x - b[k]) / width, 1.0 / width

    def param_map(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        uu, vv = np.asarray(u, dtype=np.float64).ravel(), np.asarray(v, dtype=np.float64).ravel()
        k, pu, _ = locate(ub, uu)
        l, pv, _ = locate(vb, vv)
        return (k * nv + l).astype(np.int64), pu, pv

    def scales(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        _, _, su = locate(ub, np.asarray(u, dtype=np.float64).ravel())
        _, _, sv = locate(vb, np.asarray(v, dtype=np.float64).ravel())
        return su, sv

    return param_map, scales


def _scheme_for(method: str, angle: float) -> CircleScheme:
    if method == "seven_point":
        return seven_point_circle()
    if method == "nine_point":
        return nine_point_circle()
    if method == "biquadratic":
        return biquadratic_circle(angle)
    return bicubic_circle(angle)


# ============================================================ surface of revolution
@dataclass(frozen=True, eq=False)
class RevolutionSurface(Surface):
    """A generatrix curve turned about an axis by ``angle`` (math-spec §4.3; Thm 7.5.1–7.5.3).

    Construction parameters: u ∈ [0, 1] along the rotation (the angle the rational circle's u stands
    for, see the module docstring), v ∈ [0, 1] along the generatrix (its own domain mapped affinely).

    Attributes:
        generatrix: the curve; it must lie in a plane through the axis and must not cross it
            (touching it is allowed: that pole row collapses).
        axis_origin: (3,) a point on the axis.
        axis_direction: (3,) the axis direction (normalized on construction); rotation is
            counter-clockwise about it.
        angle: radians, 0 < angle <= 2π.
        method: ``auto`` (seven_point for a full turn, else biquadratic), ``seven_point`` or
            ``nine_point`` (full turn only), ``biquadratic`` (pieces <= π/2), ``bicubic`` (pieces <= π).
    """

    kind = "revolution"

    generatrix: BSplineCurve
    axis_origin: Any = (0.0, 0.0, 0.0)
    axis_direction: Any = (0.0, 0.0, 1.0)
    angle: float = TAU
    method: str = "auto"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.generatrix, BSplineCurve):
            raise InvalidInput("generatrix must be a curve", code="bad_type", field=("generatrix",))
        origin = point_field(self.axis_origin, "axis_origin")
        direction = point_field(self.axis_direction, "axis_direction")
        norm = float(np.linalg.norm(direction))
        if not norm > 1e-300 or not np.isfinite(norm):
            raise InvalidInput(
                "axis_direction must not be the zero vector", code="zero_axis", field=("axis_direction",)
            )
        ax = direction / norm
        angle = number_field(self.angle, "angle")
        if not 0.0 < angle <= TAU * (1.0 + FULL_TURN_SLACK):
            raise InvalidInput(
                f"angle must lie in (0, 2π] radians, got {angle!r}", code="angle_out_of_range", field=("angle",)
            )
        full = abs(angle - TAU) <= TAU * FULL_TURN_SLACK
        if full:
            angle = TAU
        method = choice_field(self.method, "method", REVOLUTION_METHODS)
        resolved = ("seven_point" if full else "biquadratic") if method == "auto" else method
        if resolved in ("seven_point", "nine_point") and not full:
            raise InvalidInput(
                f"method {resolved} builds a full circle; it needs angle = 2π (use biquadratic or bicubic for "
                f"{angle:g} rad)",
                code="method_needs_full_turn",
                field=("method",),
            )
        frame = _axis_frame(self.generatrix.poles, origin, ax)
        set_ = object.__setattr__
        set_(self, "axis_origin", origin)
        set_(self, "axis_direction", frozen(ax))
        set_(self, "angle", angle)
        set_(self, "method", method)
        self._cache["frame"] = frame
        self._cache["scheme"] = _scheme_for(resolved, angle)

    # ----------------------------------------------------------------- spec
    def to_spec(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "generatrix": self.generatrix.to_spec(),
            "axis_origin": self.axis_origin.tolist(),
            "axis_direction": self.axis_direction.tolist(),
            "angle": float(self.angle),
            "method": self.method,
        }

    # ----------------------------------------------------------------- geometry
    @property
    def scheme(self) -> CircleScheme:
        """The circle construction in use (``method`` resolved)."""
        return self._cache["scheme"]  # type: ignore[no-any-return]

    @property
    def frame(self) -> np.ndarray:
        """(3, 3) rows e1 (towards the generatrix), e2 = a x e1, a (the axis)."""
        return self._cache["frame"]  # type: ignore[no-any-return]

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def _local_generatrix(self, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1, 3) derivatives in v of the generatrix in the frame's coordinates (x, y, z)."""
        t0, t1 = self.generatrix.domain()
        vv = np.asarray(v, dtype=np.float64).ravel()
        d = self.generatrix.derivatives(np.clip(t0 + vv * (t1 - t0), t0, t1), nder).copy()
        d[:, 0] -= self.axis_origin
        d = d * ((t1 - t0) ** np.arange(nder + 1))[None, :, None]
        return np.asarray(d @ self.frame.T)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: the generatrix point c(v) turned by the angle φ(u) of the rational circle.

        ``S = O + z(v) a + x(v) E(φ(u)) + y(v) E⊥(φ(u))`` with φ from the arcs' angle maps.
        """
        nder = check_nder(nder)
        uu = np.asarray(u, dtype=np.float64).ravel()
        circle = self.scheme.circle.unit(uu, nder)
        profile = self._local_generatrix(v, nder)
        return revolve_derivatives(circle, profile, self.axis_origin, self.frame, nder)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """The same product on the grid us x vs: the circle once per u, the generatrix once per v."""
        nder = check_nder(nder)
        circle = self.scheme.circle.unit(np.asarray(us, dtype=np.float64).ravel(), nder)
        profile = self._local_generatrix(vs, nder)
        return revolve_derivatives(circle[:, None], profile[None, :], self.axis_origin, self.frame, nder)

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            gen = self.generatrix.reparametrized(0.0, 1.0)
            local = (gen.poles - self.axis_origin) @ self.frame.T
            patches = revolve_patches(
                self.scheme.segments, local, gen.weights, gen.degree, gen.knots, gen.mults, self.axis_origin, self.frame
            )
            pmap, scales = grid_param_map(self.scheme.segment_breaks, (0.0, 1.0))
            self._cache["conversion"] = Conversion(
                patches, True, 0.0, pmap, f"revolution_{self.scheme.name}", scales, separable=True
            )
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        t0, t1 = self.generatrix.domain()
        kv = (self.generatrix.knots - t0) / (t1 - t0)
        kv = kv[(kv >= 0.0) & (kv <= 1.0)]
        return np.unique(np.array(self.scheme.circle.breaks)), np.unique(np.concatenate(([0.0, 1.0], kv)))

    def oracles(self) -> list[Oracle]:
        return [
            Oracle(
                "revolution",
                {
                    "type": "revolution",
                    "generatrix": self.generatrix,
                    "axis_origin": self.axis_origin.tolist(),
                    "axis_direction": self.axis_direction.tolist(),
                },
            )
        ]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """Distance to the axis = the generatrix's distance at the same v; height along the axis equal."""
        local = self._local_generatrix(v, 0)[:, 0]
        d = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.axis_origin
        height = d @ self.axis_direction
        radial = np.linalg.norm(d - height[:, None] * self.axis_direction, axis=-1)
        return [
            ("radius", np.abs(radial - np.hypot(local[:, 0], local[:, 1]))),
            ("axial", np.abs(height - local[:, 2])),
        ]


def _axis_frame(poles: np.ndarray, origin: np.ndarray, ax: np.ndarray) -> np.ndarray:
    """(3, 3) rows e1, e2, a: e1 points from the axis to the farthest pole.

    Raises:
        InvalidInput: the generatrix lies on the axis (``generatrix_on_axis``), is not in a plane through
            the axis (``generatrix_not_planar``), or has poles on both sides of it
            (``generatrix_crosses_axis``).
    """
    d = poles - origin
    radial = d - (d @ ax)[:, None] * ax
    dist = np.linalg.norm(radial, axis=-1)
    extent = max(float(np.linalg.norm(d, axis=-1).max()), float(np.ptp(poles, axis=0).max()), 1e-300)
    far = int(np.argmax(dist))
    if dist[far] <= AXIS_TOUCH_TOLERANCE * extent:
        raise InvalidInput(
            "the generatrix lies on the axis: the surface would be degenerate",
            code="generatrix_on_axis",
            field=("generatrix", "poles"),
        )
    e1 = radial[far] / dist[far]
    e2 = np.cross(ax, e1)
    off = np.abs(d @ e2)
    if off.max() > PLANARITY_TOLERANCE * extent:
        i = int(np.argmax(off))
        raise InvalidInput(
            f"the generatrix must lie in a plane through the axis; pole {i} is {off[i]:.3g} off that plane",
            code="generatrix_not_planar",
            field=("generatrix", "poles", i),
        )
    signed = d @ e1
    if signed.min() < -AXIS_TOUCH_TOLERANCE * extent:
        i = int(np.argmin(signed))
        raise InvalidInput(
            f"the generatrix crosses the axis (pole {i} lies on the other side of it): the surface would "
            "intersect itself; touching the axis is allowed",
            code="generatrix_crosses_axis",
            field=("generatrix", "poles", i),
        )
    frame = np.stack([e1, e2, ax])
    frame.setflags(write=False)
    return frame


# ============================================================ torus
@dataclass(frozen=True, eq=False)
class TorusSurface(Surface):
    """The ring torus about the z axis through ``center`` (math-spec §4.4).

    u ∈ [0, 1] turns about the axis, v ∈ [0, 1] runs round the tube; both are the same rational
    circle (7-point: 7x7 net with weights (1,½,½,1,½,½,1)⊗(same); 9-point: 9x9).

    Attributes:
        major_radius: R > minor_radius.
        minor_radius: r > 0.
        center: (3,).
        method: ``seven_point`` or ``nine_point``.
    """

    kind = "torus"

    major_radius: float
    minor_radius: float
    center: Any = (0.0, 0.0, 0.0)
    method: str = "seven_point"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        big_r = number_field(self.major_radius, "major_radius", positive=True)
        r = number_field(self.minor_radius, "minor_radius", positive=True)
        if not r < big_r:
            raise InvalidInput(
                f"a ring torus needs minor_radius < major_radius, got {r:g} >= {big_r:g}",
                code="not_ring_torus",
                field=("minor_radius",),
            )
        set_ = object.__setattr__
        set_(self, "major_radius", big_r)
        set_(self, "minor_radius", r)
        set_(self, "center", point_field(self.center, "center"))
        set_(self, "method", choice_field(self.method, "method", TORUS_METHODS))
        self._cache["scheme"] = _scheme_for(self.method, TAU)

    def to_spec(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "major_radius": float(self.major_radius),
            "minor_radius": float(self.minor_radius),
            "center": self.center.tolist(),
            "method": self.method,
        }

    @property
    def scheme(self) -> CircleScheme:
        return self._cache["scheme"]  # type: ignore[no-any-return]

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: the product of two rational circles, (R + r cos λ(v)) E(φ(u)) + r sin λ(v) z."""
        nder = check_nder(nder)
        circle_u = self.scheme.circle.unit(np.asarray(u, dtype=np.float64).ravel(), nder)
        return revolve_derivatives(circle_u, self._tube(v, nder), self.center, np.eye(3), nder)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """The same product on the grid us x vs: each circle evaluated once per grid line."""
        nder = check_nder(nder)
        circle_u = self.scheme.circle.unit(np.asarray(us, dtype=np.float64).ravel(), nder)
        return revolve_derivatives(circle_u[:, None], self._tube(vs, nder)[None, :], self.center, np.eye(3), nder)

    def _tube(self, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, nder+1, 3) derivatives in v of the tube circle (R + r cos λ, 0, r sin λ)."""
        tube = self.scheme.circle.unit(np.asarray(v, dtype=np.float64).ravel(), nder)
        profile = np.zeros((tube.shape[0], nder + 1, 3))
        profile[:, :, 0] = self.minor_radius * tube[:, :, 0]
        profile[:, 0, 0] += self.major_radius
        profile[:, :, 2] = self.minor_radius * tube[:, :, 1]
        return profile

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            seg = self.scheme.segments[0]
            local = np.zeros((len(seg.weights), 3))
            local[:, 0] = self.major_radius + self.minor_radius * seg.points[:, 0]
            local[:, 2] = self.minor_radius * seg.points[:, 1]
            patches = revolve_patches(
                self.scheme.segments,
                local,
                seg.weights,
                seg.degree,
                np.array(seg.knots),
                np.array(seg.mults),
                self.center,
                np.eye(3),
            )
            self._cache["conversion"] = Conversion(patches, True, 0.0, identity_map, f"torus_{self.method}")
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        b = np.array(self.scheme.circle.breaks)
        return b, b.copy()

    def oracles(self) -> list[Oracle]:
        return [
            Oracle(
                "torus",
                {
                    "type": "torus",
                    "center": self.center.tolist(),
                    "axis": [0.0, 0.0, 1.0],
                    "major_radius": self.major_radius,
                    "minor_radius": self.minor_radius,
                },
            )
        ]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """|sqrt((sqrt(x²+y²) − R)² + z²) − r| (the implicit equation as a distance)."""
        d = np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.center
        tube = np.hypot(np.hypot(d[:, 0], d[:, 1]) - self.major_radius, d[:, 2])
        return [("torus", np.abs(tube - self.minor_radius))]


# ============================================================ examples
def _vase_generatrix() -> dict[str, Any]:
    """A rational cubic B-spline profile in the xz-plane (x > 0), two interior knots."""
    return {
        "kind": "bspline_curve",
        "degree": 3,
        "knots": [0.0, 0.4, 0.7, 1.0],
        "mults": [4, 1, 1, 4],
        "poles": [
            [0.6, 0.0, 0.0],
            [1.2, 0.0, 0.3],
            [0.5, 0.0, 1.0],
            [0.4, 0.0, 1.5],
            [0.9, 0.0, 2.0],
            [0.8, 0.0, 2.4],
        ],
        "weights": [1.0, 1.3, 0.8, 1.0, 1.2, 1.0],
    }


def _vase(method: str, angle: float = TAU) -> Callable[[], dict[str, Any]]:
    def build() -> dict[str, Any]:
        return {"kind": "revolution", "generatrix": _vase_generatrix(), "angle": angle, "method": method}

    return build


def _half_cup() -> dict[str, Any]:
    """A quadratic profile touching the axis at its start (degenerate pole row), half a turn, Thm 7.5.3."""
    return {
        "kind": "revolution",
        "generatrix": {"kind": "bezier_curve", "poles": [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 1.0]]},
        "angle": math.pi,
        "method": "bicubic",
    }


def _torus(method: str) -> Callable[[], dict[str, Any]]:
    def build() -> dict[str, Any]:
        return {"kind": "torus", "major_radius": 3.0, "minor_radius": 1.0, "center": [0.0, 0.0, 0.0], "method": method}

    return build


#: name -> (one-line description, builder of the surface object)
EXAMPLES: dict[str, tuple[str, Callable[[], dict[str, Any]]]] = {
    "revolution_vase_seven_point": (
        "rational cubic profile turned a full turn with the text's 7-point circle (§4.1, §4.3)",
        _vase("seven_point"),
    ),
    "revolution_vase_nine_point": ("the same vase with the 9-point circle (§4.2)", _vase("nine_point")),
    "revolution_partial_biquadratic": (
        "the vase profile turned 2.0 rad by Thm 7.5.1 pieces (two biquadratic patches)",
        _vase("biquadratic", 2.0),
    ),
    "revolution_half_bicubic": (
        "a profile touching the axis turned half a turn by Thm 7.5.3 (h0 h3 = 9 h1 h2, one sign σ)",
        _half_cup,
    ),
    "torus_7": ("torus R=3, r=1: 7x7 net, weights (1,½,½,1,½,½,1)⊗(same) (TV-4.2)", _torus("seven_point")),
    "torus_9": ("torus R=3, r=1: 9x9 net with the 9-point circle (TV-4.4)", _torus("nine_point")),
}
