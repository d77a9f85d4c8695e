"""Sphere patches, the closed sphere and the ellipsoid as exact rational patches (math-spec §2.2–2.4, §4.5).

Every sphere here is a surface of revolution: a latitude arc (the generatrix) turned by a longitude
arc, both native rational circles (``converters.revolution.Arc``: the angle each parameter stands
for). The exact conversions come from the text's nets: the octant from Thm 7.5.1 (Ex. 7.6.1), the
hemisphere from Thm 7.5.3 (Ex. 7.6.2), the closed sphere from the 9-point circle x semicircle
(§4.5). The ellipsoid is the affine image of that sphere, or the text's one-patch quadric
parametrization (§2.2), whose native evaluator is the stereographic formula.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.evaluation import rational_quotient
from ..core.surface import Conversion, Domain, Oracle, Surface, identity_map
from ..core.validate import as_float_array, frozen
from .revolution import (
    TAU,
    Arc,
    CircleScheme,
    CircleSegment,
    RationalCircle,
    bicubic_circle,
    bicubic_half_revolution_net,
    biquadratic_circle,
    biquadratic_revolution_net,
    check_nder,
    choice_field,
    grid_param_map,
    nine_point_circle,
    number_field,
    point_field,
    revolve_derivatives,
    revolve_patches,
)

__all__ = [
    "SphereOctantSurface",
    "HemisphereSurface",
    "SphereSurface",
    "EllipsoidSurface",
    "octant_net",
    "hemisphere_net",
    "ellipsoid_quadric_net",
    "stereographic_ellipsoid",
    "quadric_point",
    "ellipsoid_seed_point",
    "EXAMPLES",
]

SPHERE_METHODS = ("revolution", "octants", "hemispheres")
ELLIPSOID_METHODS = ("affine_sphere", "quadric")
_S = math.sqrt(0.5)
_EYE = np.eye(3)
_EYE.setflags(write=False)


# ============================================================ the text's nets
def octant_net() -> tuple[np.ndarray, np.ndarray]:
    """The unit sphere octant x, y, z >= 0 of Ex. 7.6.1, built by Thm 7.5.1 (math-spec §2.3).

    The quarter circle (y, z) = (1,0), (1,1), (0,1), g = (1, 1/√2, 1), turned by ±45° (h = (1, 1/√2, 1)),
    then rotated by −45° about z and reversed in v: the net on the faces x=1, y=1, z=1 of the unit cube.

    Returns:
        (poles (3, 3, 3), weights (3, 3)); i (u) from the equator to the pole, j (v) from +x to +y.
    """
    poles, weights = biquadratic_revolution_net([1.0, 1.0, 0.0], [0.0, 1.0, 1.0], [1.0, _S, 1.0], math.pi / 4)
    c = math.cos(-math.pi / 4)
    s = math.sin(-math.pi / 4)
    turned = poles.copy()
    turned[..., 0] = c * poles[..., 0] - s * poles[..., 1]
    turned[..., 1] = s * poles[..., 0] + c * poles[..., 1]
    r = np.round(turned)
    turned = np.where(np.abs(turned - r) <= 1e-15, r, turned)  # cos45·sin45 sums: 1 ± 1 ulp -> 1
    return turned[:, ::-1].copy(), weights[:, ::-1].copy()


#: Thm 7.5.3's weights for the hemisphere: g = h = (3, 1, 1, 3) (≡ (1, ⅓, ⅓, 1)).
HEMISPHERE_WEIGHTS = (3.0, 1.0, 1.0, 3.0)


def hemisphere_net() -> tuple[np.ndarray, np.ndarray]:
    """The unit hemisphere y >= 0 of Ex. 7.6.2 by Thm 7.5.3 (math-spec §2.4, erratum E16).

    The semicircle (y, z) = (0,−1), (2,−1), (2,1), (0,1), g = (3,1,1,3), turned by ±π/2 with h = g;
    the net lies on five faces of the box [−2,2]x[0,4]x[−1,1].

    Returns:
        (poles (4, 4, 3), weights (4, 4)); i (u) from the south to the north pole, j (v) from −x to +x.
    """
    return bicubic_half_revolution_net(
        [0.0, 2.0, 2.0, 0.0], [-1.0, -1.0, 1.0, 1.0], HEMISPHERE_WEIGHTS, HEMISPHERE_WEIGHTS
    )


def ellipsoid_quadric_net(a: float, b: float, c: float) -> tuple[np.ndarray, np.ndarray]:
    """The text's bidegree (2,2) Bernstein form of the ellipsoid on [0,1]² (math-spec §2.2).

    Weights W = [[1,1,2],[1,1,2],[2,2,3]] (the Bernstein coefficients of 1 + u² + v²); the patch at
    (s, t) is the stereographic point at (u, v) = (s, t) (verified in tests/test_quadrics.py).
    """
    poles = np.array(
        [
            [(0, 0, -c), (0, b, -c), (0, b, 0)],
            [(a, 0, -c), (a, b, -c), (a / 2, b, 0)],
            [(a, 0, 0), (a, b / 2, 0), (2 * a / 3, 2 * b / 3, c / 3)],
        ],
        dtype=np.float64,
    )
    weights = np.array([[1, 1, 2], [1, 1, 2], [2, 2, 3]], dtype=np.float64)
    return poles, weights


def stereographic_ellipsoid(a: float, b: float, c: float, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
    """(k, K, K, 3) derivatives of ``(2au, 2bv, c(u²+v²−1)) / (1+u²+v²)`` (all but the north pole).

    The homogeneous numerator and denominator are polynomials of total degree 2; the Euclidean
    derivatives follow by the rational quotient rule.
    """
    uu = np.asarray(u, dtype=np.float64).ravel()
    vv = np.asarray(v, dtype=np.float64).ravel()
    big_k = nder + 1
    h = np.zeros((uu.size, big_k, big_k, 4))
    h[:, 0, 0] = np.stack([2 * a * uu, 2 * b * vv, c * (uu * uu + vv * vv - 1), 1 + uu * uu + vv * vv], axis=-1)
    if nder >= 1:
        zero = np.zeros_like(uu)
        h[:, 1, 0] = np.stack([zero + 2 * a, zero, 2 * c * uu, 2 * uu], axis=-1)
        h[:, 0, 1] = np.stack([zero, zero + 2 * b, 2 * c * vv, 2 * vv], axis=-1)
    if nder >= 2:
        h[:, 2, 0] = h[:, 0, 2] = (0.0, 0.0, 2 * c, 2.0)
    return rational_quotient(h, nder)


def quadric_point(quadratic: Sequence[float], linear: Sequence[float], u: Any, v: Any) -> np.ndarray:
    """The text's rational parametrization of a quadric through the origin (seed 000, math-spec §2.2).

    For ``F = Σ_{|α|=2} a_α x^α + Σ_{|α|=1} b_α x^α`` (no constant term) put x = u w, y = v w, z = w:
    ``w = −(b100 u + b010 v + b001) / (a200 u² + a020 v² + a002 + a110 uv + a101 u + a011 v)``.

    Args:
        quadratic: (a200, a020, a002, a110, a101, a011).
        linear: (b100, b010, b001).
        u, v: parameters (same shape).

    Returns:
        (k, 3) points (u w, v w, w).

    Raises:
        InvalidInput: wrong numbers of coefficients, or (u, v) a direction whose line through the origin
            lies in or is asymptotic to the quadric (zero denominator, ``asymptotic_direction``).
    """
    qa = as_float_array(quadratic, ("quadratic",), ndim=1)
    lb = as_float_array(linear, ("linear",), ndim=1)
    if qa.shape != (6,) or lb.shape != (3,):
        raise InvalidInput("need 6 quadratic and 3 linear coefficients", code="bad_shape", field=("quadratic",))
    uu = np.asarray(u, dtype=np.float64).ravel()
    vv = np.asarray(v, dtype=np.float64).ravel()
    den = qa[0] * uu**2 + qa[1] * vv**2 + qa[2] + qa[3] * uu * vv + qa[4] * uu + qa[5] * vv
    if np.any(den == 0.0):
        i = int(np.flatnonzero(den == 0.0)[0])
        raise InvalidInput(
            f"(u, v) = ({uu[i]:g}, {vv[i]:g}) is a direction along which the quadric has no second point",
            code="asymptotic_direction",
            field=("params", i),
        )
    w = -(lb[0] * uu + lb[1] * vv + lb[2]) / den
    return np.stack([uu * w, vv * w, w], axis=-1)


def ellipsoid_seed_point(a: float, b: float, c: float, u: Any, v: Any) -> np.ndarray:
    """The seed method for x²/a² + y²/b² + z²/c² = 1: shift by z' = z + c, then ``quadric_point``.

    ``w = (2/c) / (u²/a² + v²/b² + 1/c²)``, point ``(u w, v w, w − c)`` (math-spec §2.2, TV-2.5).
    """
    pts = quadric_point([1 / a**2, 1 / b**2, 1 / c**2, 0.0, 0.0, 0.0], [0.0, 0.0, -2.0 / c], u, v)
    pts[:, 2] -= c
    return pts


# ============================================================ sphere schemes (longitude x latitude)
def _semicircle_profile() -> CircleScheme:
    """The 5-point semicircle (x, z) = (0,−1),(1,−1),(1,0),(1,1),(0,1), w = (1,s,1,s,1), V = [0,0,0,½,½,1,1,1]."""
    pts = np.array([(0, -1), (1, -1), (1, 0), (1, 1), (0, 1)], dtype=np.float64)
    w = np.array([1, _S, 1, _S, 1], dtype=np.float64)
    seg = CircleSegment(2, (0.0, 0.5, 1.0), (3, 2, 3), frozen(pts), frozen(w))
    circle = RationalCircle((0.0, 0.5, 1.0), (Arc(-math.pi / 2, math.pi / 2), Arc(0.0, math.pi / 2)))
    return CircleScheme("semicircle", circle, (seg,), (0.0, 1.0))


def _sphere_schemes(method: str) -> tuple[CircleScheme, CircleScheme]:
    """(longitude scheme in u, latitude scheme in v from the south to the north pole)."""
    if method == "revolution":
        return nine_point_circle(), _semicircle_profile()
    if method == "octants":
        return biquadratic_circle(TAU), biquadratic_circle(math.pi).rotated(-math.pi / 2)
    return bicubic_circle(TAU), bicubic_circle(math.pi).rotated(-math.pi / 2)


def _sphere_derivatives(
    longitude: RationalCircle, latitude: RationalCircle, u: np.ndarray, v: np.ndarray, nder: int, grid: bool = False
) -> np.ndarray:
    """Unit sphere about the origin: (cos λ(v) cos φ(u), cos λ(v) sin φ(u), sin λ(v)) and derivatives:
    (k, K, K, 3) at the pairs (u_i, v_i), or (len(u), len(v), K, K, 3) on the grid u x v when ``grid``."""
    circle = longitude.unit(np.asarray(u, dtype=np.float64).ravel(), nder)
    lat = latitude.unit(np.asarray(v, dtype=np.float64).ravel(), nder)
    profile = np.zeros((lat.shape[0], nder + 1, 3))
    profile[:, :, 0] = lat[:, :, 0]
    profile[:, :, 2] = lat[:, :, 1]
    if grid:
        return revolve_derivatives(circle[:, None], profile[None, :], np.zeros(3), _EYE, nder)
    return revolve_derivatives(circle, profile, np.zeros(3), _EYE, nder)


def _swap_uv(d: np.ndarray, grid: bool) -> np.ndarray:
    """Derivatives computed with the roles of u and v exchanged, put back (points or grid layout)."""
    return np.transpose(d, (1, 0, 3, 2, 4)) if grid else np.swapaxes(d, 1, 2)


def _sphere_patches(longitude: CircleScheme, latitude: CircleScheme) -> list[BSplineSurface]:
    """Unit sphere patches, k along u (longitude) major, l along v (latitude) minor: index k·nv + l."""
    out: list[BSplineSurface] = []
    for useg in longitude.segments:
        for vseg in latitude.segments:
            local = np.zeros((len(vseg.weights), 3))
            local[:, 0] = vseg.points[:, 0]
            local[:, 2] = vseg.points[:, 1]
            out.extend(
                revolve_patches(
                    (useg,),
                    local,
                    vseg.weights,
                    vseg.degree,
                    np.array(vseg.knots),
                    np.array(vseg.mults),
                    np.zeros(3),
                    _EYE,
                )
            )
    return out


def _affine(patch: BSplineSurface, center: np.ndarray, scale: np.ndarray) -> BSplineSurface:
    """The patch with poles mapped by p -> center + scale * p (NURBS are affinely invariant)."""
    return BSplineSurface(
        patch.u_degree,
        patch.v_degree,
        patch.u_knots,
        patch.u_mults,
        patch.v_knots,
        patch.v_mults,
        center + scale * patch.poles,
        patch.weights,
    )


def _bezier_patch(poles: np.ndarray, weights: np.ndarray) -> BSplineSurface:
    m, n = poles.shape[0] - 1, poles.shape[1] - 1
    ends = np.array([0.0, 1.0])
    return BSplineSurface(m, n, ends, np.array([m + 1, m + 1]), ends, np.array([n + 1, n + 1]), poles, weights)


def _radius_residual(points: np.ndarray, center: np.ndarray, radius: float) -> list[tuple[str, np.ndarray]]:
    d = np.linalg.norm(np.asarray(points, dtype=np.float64).reshape(-1, 3) - center, axis=-1)
    return [("radius", np.abs(d - radius))]


def _sphere_oracle(center: np.ndarray, radius: float) -> list[Oracle]:
    return [Oracle("sphere", {"type": "sphere", "center": center.tolist(), "radius": radius})]


class _SpherePiece(Surface):
    """Shared parts of the sphere kinds: radius, center, the closed form and the OCCT sphere."""

    radius: float
    center: np.ndarray

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def oracles(self) -> list[Oracle]:
        return _sphere_oracle(self.center, self.radius)

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """| |p − c| − r |."""
        return _radius_residual(points, self.center, self.radius)

    def __post_init__(self) -> None:
        _validate_sphere(self)

    def to_spec(self) -> dict[str, Any]:
        return {"kind": self.kind, "radius": float(self.radius), "center": self.center.tolist()}


def _validate_sphere(obj: Any) -> None:
    object.__setattr__(obj, "radius", number_field(obj.radius, "radius", positive=True))
    object.__setattr__(obj, "center", point_field(obj.center, "center"))


# ============================================================ sphere octant
@dataclass(frozen=True, eq=False)
class SphereOctantSurface(_SpherePiece):
    """The rational biquadratic sphere octant x, y, z >= 0 about ``center`` (Ex. 7.6.1, TV-2.1).

    u runs from the equator (u = 0) to the pole (u = 1, a collapsed row), v from +x to +y, as in the
    text's net. Native evaluator: Thm 7.5.1 as a revolution — the quarter-circle generatrix at
    latitude λ(u) turned by the biquadratic arc's angle α(v), both standard rational quadratic arcs.

    Attributes:
        radius: > 0.
        center: (3,).
    """

    kind = "sphere_octant"

    radius: float = 1.0
    center: Any = (0.0, 0.0, 0.0)
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(u, v, nder, False)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(us, vs, nder, True)

    def _derivatives(self, u: np.ndarray, v: np.ndarray, nder: int, grid: bool) -> np.ndarray:
        nder = check_nder(nder)
        latitude = RationalCircle((0.0, 1.0), (Arc(0.0, math.pi / 2),))
        longitude = RationalCircle((0.0, 1.0), (Arc(0.0, math.pi / 2),))
        d = _sphere_derivatives(longitude, latitude, v, u, nder, grid)  # computed as (v, u): swap back
        d = _swap_uv(d, grid) * self.radius
        d[..., 0, 0, :] += self.center
        return d

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            poles, weights = octant_net()
            patch = _bezier_patch(self.center + self.radius * poles, weights)
            self._cache["conversion"] = Conversion((patch,), True, 0.0, identity_map, "octant_thm_7_5_1")
        return self._cache["conversion"]  # type: ignore[no-any-return]


# ============================================================ hemisphere
@dataclass(frozen=True, eq=False)
class HemisphereSurface(_SpherePiece):
    """The rational bicubic hemisphere y >= 0 about ``center`` (Ex. 7.6.2, TV-2.2).

    u runs from the south pole to the north pole (collapsed rows at u = 0, 1), v from −x through +y to
    +x, as in the text's net (weights g_i h_j, g = h = (3,1,1,3)). Native evaluator: Thm 7.5.3 as a
    revolution — the cubic semicircle at latitude λ(u) turned by the cubic half turn's angle ψ(v);
    both are half turns with c = sqrt(h0 / (3 h2)) = 1.

    Attributes:
        radius: > 0.
        center: (3,).
    """

    kind = "hemisphere"

    radius: float = 1.0
    center: Any = (0.0, 0.0, 0.0)
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(u, v, nder, False)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(us, vs, nder, True)

    def _derivatives(self, u: np.ndarray, v: np.ndarray, nder: int, grid: bool) -> np.ndarray:
        nder = check_nder(nder)
        g = h = HEMISPHERE_WEIGHTS
        latitude = RationalCircle((0.0, 1.0), (Arc(-math.pi / 2, math.pi, math.sqrt(g[0] / (3 * g[2]))),))
        rotation = RationalCircle((0.0, 1.0), (Arc(math.pi, -math.pi, math.sqrt(h[0] / (3 * h[2]))),))
        d = _sphere_derivatives(rotation, latitude, v, u, nder, grid)
        d = _swap_uv(d, grid) * self.radius
        d[..., 0, 0, :] += self.center
        return d

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            poles, weights = hemisphere_net()
            patch = _bezier_patch(self.center + self.radius * poles, weights)
            self._cache["conversion"] = Conversion((patch,), True, 0.0, identity_map, "hemisphere_thm_7_5_3")
        return self._cache["conversion"]  # type: ignore[no-any-return]


# ============================================================ closed sphere
@dataclass(frozen=True, eq=False)
class SphereSurface(_SpherePiece):
    """A closed sphere: u ∈ [0, 1] the longitude (counter-clockwise about +z from +x), v ∈ [0, 1] the
    latitude from the south pole to the north pole.

    Methods and their conversions:
        revolution: one 9x5 patch, 9-point circle x semicircle (§4.5, TV-4.5); identity map.
        octants: 8 biquadratic patches (Thm 7.5.1 arcs); patch k·2 + l covers
            u ∈ [k/4, (k+1)/4], v ∈ [l/2, (l+1)/2] (k = 0..3 quadrants, l = 0 south, 1 north),
            mapped affinely (scales 4, 2).
        hemispheres: 2 bicubic patches (Thm 7.5.3 half turns); patch k covers u ∈ [k/2, (k+1)/2]
            (k = 0: y >= 0), all of v (scales 2, 1).

    Attributes:
        radius: > 0.
        center: (3,).
        method: ``revolution``, ``octants`` or ``hemispheres``.
    """

    kind = "sphere"

    radius: float = 1.0
    center: Any = (0.0, 0.0, 0.0)
    method: str = "revolution"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        _validate_sphere(self)
        object.__setattr__(self, "method", choice_field(self.method, "method", SPHERE_METHODS))
        self._cache["schemes"] = _sphere_schemes(self.method)

    def to_spec(self) -> dict[str, Any]:
        return {"kind": self.kind, "radius": float(self.radius), "center": self.center.tolist(), "method": self.method}

    @property
    def schemes(self) -> tuple[CircleScheme, CircleScheme]:
        """(longitude scheme along u, latitude scheme along v)."""
        return self._cache["schemes"]  # type: ignore[no-any-return]

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(u, v, nder, False)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self._derivatives(us, vs, nder, True)

    def _derivatives(self, u: np.ndarray, v: np.ndarray, nder: int, grid: bool) -> np.ndarray:
        nder = check_nder(nder)
        lon, lat = self.schemes
        d = _sphere_derivatives(lon.circle, lat.circle, u, v, nder, grid) * self.radius
        d[..., 0, 0, :] += self.center
        return d

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            lon, lat = self.schemes
            scale = np.full(3, self.radius)
            patches = tuple(_affine(p, self.center, scale) for p in _sphere_patches(lon, lat))
            pmap, scales = grid_param_map(lon.segment_breaks, lat.segment_breaks)
            self._cache["conversion"] = Conversion(
                patches, True, 0.0, pmap, f"sphere_{self.method}", scales, separable=True
            )
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        lon, lat = self.schemes
        return np.array(lon.circle.breaks), np.array(lat.circle.breaks)


# ============================================================ ellipsoid
@dataclass(frozen=True, eq=False)
class EllipsoidSurface(Surface):
    """x²/a² + y²/b² + z²/c² = 1 shifted to ``center``.

    Methods:
        affine_sphere: the closed 9x5 NURBS sphere (§4.5) with poles scaled by (a, b, c); u the
            longitude, v the latitude from the south pole; native: the scaled native sphere.
        quadric: the text's one bidegree-(2,2) patch (§2.2) over (u, v) ∈ [0, 1]² (the part with
            x, y >= 0 from the south pole up to z = c/3); native: the stereographic formula
            (2au, 2bv, c(u²+v²−1))/(1+u²+v²) at the same (u, v).

    Attributes:
        a, b, c: semi-axes > 0.
        center: (3,).
        method: ``affine_sphere`` or ``quadric``.
    """

    kind = "ellipsoid"

    a: float
    b: float
    c: float
    center: Any = (0.0, 0.0, 0.0)
    method: str = "affine_sphere"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        for name in ("a", "b", "c"):
            set_(self, name, number_field(getattr(self, name), name, positive=True))
        set_(self, "center", point_field(self.center, "center"))
        set_(self, "method", choice_field(self.method, "method", ELLIPSOID_METHODS))

    def to_spec(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "a": float(self.a),
            "b": float(self.b),
            "c": float(self.c),
            "center": self.center.tolist(),
            "method": self.method,
        }

    @property
    def radii(self) -> np.ndarray:
        return np.array([self.a, self.b, self.c])

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        nder = check_nder(nder)
        if self.method == "quadric":
            d = stereographic_ellipsoid(self.a, self.b, self.c, u, v, nder)
        else:
            lon, lat = _sphere_schemes("revolution")
            d = _sphere_derivatives(lon.circle, lat.circle, u, v, nder) * self.radii
        d[:, 0, 0] += self.center
        return d

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            if self.method == "quadric":
                poles, weights = ellipsoid_quadric_net(self.a, self.b, self.c)
                patch = _bezier_patch(self.center + poles, weights)
                conv = Conversion((patch,), True, 0.0, identity_map, "ellipsoid_quadric")
            else:
                lon, lat = _sphere_schemes("revolution")
                patches = tuple(_affine(p, self.center, self.radii) for p in _sphere_patches(lon, lat))
                conv = Conversion(patches, True, 0.0, identity_map, "ellipsoid_affine_sphere")
            self._cache["conversion"] = conv
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        if self.method == "quadric":
            return np.array([0.0, 1.0]), np.array([0.0, 1.0])
        lon, lat = _sphere_schemes("revolution")
        return np.array(lon.circle.breaks), np.array(lat.circle.breaks)

    def oracles(self) -> list[Oracle]:
        return [
            Oracle("ellipsoid", {"type": "ellipsoid", "center": self.center.tolist(), "radii": self.radii.tolist()})
        ]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """x²/a² + y²/b² + z²/c² − 1 as a distance: |F| / |∇F| (first-order, Sampson)."""
        q = (np.asarray(points, dtype=np.float64).reshape(-1, 3) - self.center) / self.radii
        f = np.sum(q * q, axis=-1) - 1.0
        grad = 2.0 * np.linalg.norm(q / self.radii, axis=-1)
        return [("implicit", np.abs(f) / grad)]


# ============================================================ examples
def _spec(**kw: Any) -> Callable[[], dict[str, Any]]:
    def build() -> dict[str, Any]:
        return dict(kw)

    return build


#: name -> (one-line description, builder of the surface object)
EXAMPLES: dict[str, tuple[str, Callable[[], dict[str, Any]]]] = {
    "sphere_octant": (
        "unit sphere octant by Thm 7.5.1 (Ex. 7.6.1, TV-2.1)",
        _spec(kind="sphere_octant", radius=1.0, center=[0.0, 0.0, 0.0]),
    ),
    "hemisphere": (
        "unit hemisphere y >= 0 by Thm 7.5.3, weights (3,1,1,3)⊗(3,1,1,3) (Ex. 7.6.2, TV-2.2)",
        _spec(kind="hemisphere", radius=1.0, center=[0.0, 0.0, 0.0]),
    ),
    "sphere_revolution": (
        "closed unit sphere: 9-point circle x semicircle, one 9x5 patch (§4.5, TV-4.5)",
        _spec(kind="sphere", radius=1.0, center=[0.0, 0.0, 0.0], method="revolution"),
    ),
    "sphere_octants": (
        "closed sphere of radius 2 from 8 biquadratic octant patches (a watertight shell)",
        _spec(kind="sphere", radius=2.0, center=[1.0, -0.5, 0.25], method="octants"),
    ),
    "sphere_hemispheres": (
        "closed unit sphere from 2 bicubic hemisphere patches (a watertight shell)",
        _spec(kind="sphere", radius=1.0, center=[0.0, 0.0, 0.0], method="hemispheres"),
    ),
    "ellipsoid_affine_sphere": (
        "ellipsoid a=3, b=2, c=1.5: the 9x5 NURBS sphere scaled (closed)",
        _spec(kind="ellipsoid", a=3.0, b=2.0, c=1.5, center=[0.0, 0.0, 0.0], method="affine_sphere"),
    ),
    "ellipsoid_quadric": (
        "ellipsoid a=3, b=2, c=1.5: the text's bidegree (2,2) quadric patch (§2.2, TV-2.5)",
        _spec(kind="ellipsoid", a=3.0, b=2.0, c=1.5, center=[0.0, 0.0, 0.0], method="quadric"),
    ),
}
