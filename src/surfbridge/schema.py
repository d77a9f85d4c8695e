"""The JSON form of surfbridge's values, one pydantic model per surface kind and curve: the one source of
each kind's structure (field names, shapes, types, bounds, defaults and the descriptions in OpenAPI).

``build(spec)`` validates a surface object through these models (exactly as the HTTP API does) and
makes the construction through the model's ``build()``, the one place where a validated model becomes
a ``Surface``; the construction's class then checks the mathematics. ``KINDS`` ties each kind's name to
its model and its class.
"""

from __future__ import annotations

import contextlib
import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, TypeAdapter, ValidationError

from .converters.constructions.coons import CoonsBicubic, CoonsBilinear, CoonsBiquintic
from .converters.constructions.curved_knot import CurvedKnotSurface, knot_coefficients
from .converters.constructions.ffd import FFDSurface, Lattice
from .converters.constructions.function import FunctionSurface
from .converters.constructions.interpolation import InterpolationSurface, SkinningSurface
from .converters.constructions.quadrics import EllipsoidSurface, HemisphereSurface, SphereOctantSurface, SphereSurface
from .converters.constructions.revolution import FULL_TURN_SLACK, RevolutionSurface, TorusSurface
from .converters.constructions.translational import TranslationalSurface
from .converters.constructions.triangular import TriangularBezierSurface
from .converters.constructions.tspline import TSplineSurface, vertex_arrays
from .converters.constructions.tspline_skinning import TSplineSkinningSurface
from .converters.core import limits
from .converters.core.bezier import BezierSurface
from .converters.core.bspline import BSplineSurface, knots_and_mults
from .converters.core.curves import BSplineCurve
from .converters.core.errors import InvalidInput, prefixed
from .converters.core.model import Body, Face, Loop, Model
from .converters.core.surface import Surface

__all__ = [
    "KINDS",
    "Kind",
    "SurfaceModel",
    "CurveModel",
    "BezierCurveModel",
    "BSplineCurveModel",
    "LatticeModel",
    "build",
    "build_curve",
    "build_model",
    "CadModel",
    "BodyModel",
    "FaceModel",
    "LoopModel",
    "build_lattice",
    "invalid_input",
    "validated",
]


@contextlib.contextmanager
def _at(where: Sequence[str | int]) -> Iterator[None]:
    """Errors raised inside name their field under ``where``."""
    try:
        yield
    except InvalidInput as exc:
        raise prefixed(exc, *where) from None


def _curves(model: BaseModel, names: Sequence[str]) -> dict[str, Any]:
    return {name: getattr(model, name).build(name) for name in names}


def _corners(model: BaseModel, cls: type[CoonsBicubic] | type[CoonsBiquintic]) -> dict[str, Any]:
    return {name: getattr(model, name) for name in cls._corner_fields.values()}


#: JSON numbers only: a string ("1") or a boolean (true) where a number belongs is refused, not coerced.
Real = Annotated[float, Strict()]
#: JSON integers only (3.0, "3" and true are refused).
Whole = Annotated[int, Strict()]
Point = Annotated[list[Real], Field(description="[x, y, z]")]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class _SurfaceKind(_Model):
    """A surface kind's structure; ``build()`` makes its construction (the one place that does)."""

    kind: str

    def build(self) -> Surface:  # pragma: no cover - every kind overrides it
        raise NotImplementedError


class BezierModel(_SurfaceKind):
    """Tensor-product (rational) Bézier surface of degree (m, n) on [0,1]²."""

    kind: Literal["bezier"]
    poles: list[list[Point]] = Field(
        description=f"(m+1) x (n+1) control points [x, y, z], i along u; 1 <= m, n <= {limits.MAX_DEGREE}"
    )
    weights: list[list[Real]] | None = Field(None, description="(m+1) x (n+1) weights > 0; rational iff given")

    def build(self) -> BezierSurface:
        return BezierSurface(self.poles, self.weights)  # type: ignore[arg-type]


class BSplineModel(_SurfaceKind):
    """(Rational) B-spline surface in OCCT's data model."""

    kind: Literal["bspline"]
    u_degree: Whole = Field(description=f"1..{limits.MAX_DEGREE}")
    v_degree: Whole = Field(description=f"1..{limits.MAX_DEGREE}")
    poles: list[list[Point]] = Field(description="nu x nv control points, i along u (Euclidean, not premultiplied)")
    weights: list[list[Real]] | None = Field(None, description="nu x nv weights > 0; rational iff given")
    u_knots: list[Real] | None = Field(None, description="distinct knots, strictly increasing (with u_mults)")
    u_mults: list[Whole] | None = Field(
        None, description="multiplicities; sum = nu + u_degree + 1 (periodic: sum - last = nu); interior <= degree"
    )
    u_knot_vector: list[Real] | None = Field(
        None, description="flat non-decreasing knot vector (instead of knots+mults)"
    )
    v_knots: list[Real] | None = None
    v_mults: list[Whole] | None = None
    v_knot_vector: list[Real] | None = None
    u_periodic: bool = Field(False, description="OCCT periodic convention (knots+mults only)")
    v_periodic: bool = False

    def build(self) -> BSplineSurface:
        uk, um = knots_and_mults(self.u_knots, self.u_mults, self.u_knot_vector, self.u_periodic, "u_")
        vk, vm = knots_and_mults(self.v_knots, self.v_mults, self.v_knot_vector, self.v_periodic, "v_")
        return BSplineSurface(
            self.u_degree,
            self.v_degree,
            uk,
            um,
            vk,
            vm,
            self.poles,  # type: ignore[arg-type]
            self.weights,  # type: ignore[arg-type]
            self.u_periodic,
            self.v_periodic,
        )


class BezierCurveModel(_Model):
    """A (rational) Bézier curve on [0, 1]."""

    kind: Literal["bezier_curve"]
    poles: list[Point] = Field(description="n+1 control points, 1 <= n <= 25")
    weights: list[Real] | None = None

    def build(self, *where: str | int) -> BSplineCurve:
        """The curve; errors name ``where`` (the field holding the curve)."""
        with _at(where):
            return BSplineCurve.bezier(self.poles, self.weights)


class BSplineCurveModel(_Model):
    """A (rational) B-spline curve; knots as knots+mults or a flat knot_vector."""

    kind: Literal["bspline_curve"]
    degree: Whole = Field(description=f"1..{limits.MAX_DEGREE}")
    poles: list[Point]
    weights: list[Real] | None = None
    knots: list[Real] | None = None
    mults: list[Whole] | None = None
    knot_vector: list[Real] | None = None

    def build(self, *where: str | int) -> BSplineCurve:
        """The curve; errors name ``where`` (the field holding the curve)."""
        with _at(where):
            k, m = knots_and_mults(self.knots, self.mults, self.knot_vector)
            return BSplineCurve(self.degree, k, m, self.poles, self.weights)  # type: ignore[arg-type]


CurveModel = Annotated[BezierCurveModel | BSplineCurveModel, Field(discriminator="kind")]


Range = Annotated[list[Real], Field(min_length=2, max_length=2)]
TAU = math.tau


class FunctionModel(_SurfaceKind):
    """z = f(x, y) = Σ b_ij B_i^m(x') B_j^n(y') over x_range x y_range (Ch.9 §2(4))."""

    kind: Literal["function"]
    coefficients: list[list[Real]] = Field(description="(m+1) x (n+1) Bernstein coefficients b_ij")
    x_range: Range = Field([0.0, 1.0], description="[x0, x1], x0 < x1")
    y_range: Range = Field([0.0, 1.0], description="[y0, y1], y0 < y1")

    def build(self) -> FunctionSurface:
        return FunctionSurface(self.coefficients, self.x_range, self.y_range)  # type: ignore[arg-type]


class _CoonsBoundaries(_SurfaceKind):
    at_u0: CurveModel = Field(description="S(0, v)")
    at_u1: CurveModel = Field(description="S(1, v)")
    at_v0: CurveModel = Field(description="S(u, 0)")
    at_v1: CurveModel = Field(description="S(u, 1)")


class CoonsBilinearModel(_CoonsBoundaries):
    """Bilinearly blended Coons patch of four boundary curves (each reparametrized to [0, 1])."""

    kind: Literal["coons_bilinear"]

    def build(self) -> CoonsBilinear:
        return CoonsBilinear(**_curves(self, ("at_u0", "at_u1", "at_v0", "at_v1")))


class _CoonsHermite(_CoonsBoundaries):
    du_at_u0: CurveModel = Field(description="S_u(0, v), a curve in v")
    du_at_u1: CurveModel = Field(description="S_u(1, v)")
    dv_at_v0: CurveModel = Field(description="S_v(u, 0), a curve in u")
    dv_at_v1: CurveModel = Field(description="S_v(u, 1)")
    twists: list[list[Point]] | None = Field(
        None, description="[[S_uv(0,0), S_uv(0,1)], [S_uv(1,0), S_uv(1,1)]]; default: implied by the derivative curves"
    )


class CoonsBicubicModel(_CoonsHermite):
    """Bicubically blended Coons patch: boundaries, cross-boundary derivatives and corner twists."""

    kind: Literal["coons_bicubic"]

    def build(self) -> CoonsBicubic:
        return CoonsBicubic(**_curves(self, CoonsBicubic._fields), **_corners(self, CoonsBicubic))


class CoonsBiquinticModel(_CoonsHermite):
    """Biquintically blended Coons patch: boundaries, first and second cross-boundary derivatives, corner data."""

    kind: Literal["coons_biquintic"]
    duu_at_u0: CurveModel = Field(description="S_uu(0, v), a curve in v")
    duu_at_u1: CurveModel = Field(description="S_uu(1, v)")
    dvv_at_v0: CurveModel = Field(description="S_vv(u, 0), a curve in u")
    dvv_at_v1: CurveModel = Field(description="S_vv(u, 1)")
    duuv_at_corners: list[list[Point]] | None = Field(
        None, description="[[S_uuv(0,0), S_uuv(0,1)], [S_uuv(1,0), S_uuv(1,1)]]; default: implied by the curves"
    )
    duvv_at_corners: list[list[Point]] | None = Field(
        None, description="[[S_uvv(0,0), S_uvv(0,1)], [S_uvv(1,0), S_uvv(1,1)]]; default: implied by the curves"
    )
    duuvv_at_corners: list[list[Point]] | None = Field(
        None, description="[[S_uuvv(0,0), S_uuvv(0,1)], [S_uuvv(1,0), S_uuvv(1,1)]]; default: implied by the curves"
    )

    def build(self) -> CoonsBiquintic:
        return CoonsBiquintic(**_curves(self, CoonsBiquintic._fields), **_corners(self, CoonsBiquintic))


class TranslationalModel(_SurfaceKind):
    """t(u, v) = c1(u) + c2(v) - a with a = c1(0) = c2(0)."""

    kind: Literal["translational"]
    c1: CurveModel
    c2: CurveModel

    def build(self) -> TranslationalSurface:
        return TranslationalSurface(self.c1.build("c1"), self.c2.build("c2"))


class RevolutionModel(_SurfaceKind):
    """A generatrix curve revolved about an axis (default: the z axis through the origin)."""

    kind: Literal["revolution"]
    generatrix: CurveModel = Field(description="e.g. in the xz-plane for the z axis; must not cross the axis")
    axis_origin: Point = Field([0.0, 0.0, 0.0])
    axis_direction: Point = Field([0.0, 0.0, 1.0])
    angle: Real = Field(
        TAU,
        gt=0,
        le=TAU * (1.0 + FULL_TURN_SLACK),
        description="radians, 0 < angle <= 2π; within 1e-12 relative of 2π it is a full turn",
    )
    method: Literal["auto", "seven_point", "nine_point", "biquadratic", "bicubic"] = Field(
        "auto",
        description="full turn: seven_point (the text's circle) or nine_point; any angle: biquadratic "
        "(Thm 7.5.1: ceil(angle / (π/2)) equal pieces, each of sweep <= π/2) or bicubic (ceil(angle / π) equal "
        "pieces: Thm 7.5.3 for half turns, the corrected Thm 7.5.2 for shorter ones); auto: seven_point for a "
        "full turn, else biquadratic",
    )

    def build(self) -> RevolutionSurface:
        return RevolutionSurface(
            self.generatrix.build("generatrix"), self.axis_origin, self.axis_direction, self.angle, self.method
        )


class SphereOctantModel(_SurfaceKind):
    """The rational biquadratic sphere octant (Ex. 7.6.1)."""

    kind: Literal["sphere_octant"]
    radius: Real = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])

    def build(self) -> SphereOctantSurface:
        return SphereOctantSurface(self.radius, self.center)


class HemisphereModel(_SurfaceKind):
    """The rational bicubic hemisphere (Ex. 7.6.2)."""

    kind: Literal["hemisphere"]
    radius: Real = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])

    def build(self) -> HemisphereSurface:
        return HemisphereSurface(self.radius, self.center)


class SphereModel(_SurfaceKind):
    """A closed sphere as rational patches."""

    kind: Literal["sphere"]
    radius: Real = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["revolution", "octants", "hemispheres"] = "revolution"

    def build(self) -> SphereSurface:
        return SphereSurface(self.radius, self.center, self.method)


class TorusModel(_SurfaceKind):
    """The torus as a revolved circle (7x7 net with the text's circle, or 9x9)."""

    kind: Literal["torus"]
    major_radius: Real = Field(gt=0)
    minor_radius: Real = Field(gt=0, description="< major_radius (ring torus)")
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["seven_point", "nine_point"] = "seven_point"

    def build(self) -> TorusSurface:
        return TorusSurface(self.major_radius, self.minor_radius, self.center, self.method)


class EllipsoidModel(_SurfaceKind):
    """x²/a² + y²/b² + z²/c² = 1 (shifted by center)."""

    kind: Literal["ellipsoid"]
    a: Real = Field(gt=0)
    b: Real = Field(gt=0)
    c: Real = Field(gt=0)
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["affine_sphere", "quadric"] = Field(
        "affine_sphere", description="affine image of the NURBS sphere (closed), or the text's quadric patch"
    )

    def build(self) -> EllipsoidSurface:
        return EllipsoidSurface(self.a, self.b, self.c, self.center, self.method)


class InterpolationModel(_SurfaceKind):
    """A tensor-product surface through a grid of points."""

    kind: Literal["interpolation"]
    points: list[list[Point]] = Field(description="nu x nv data points, i along u")
    u_params: list[Real] | None = Field(None, description="strictly increasing; default from parametrization")
    v_params: list[Real] | None = None
    method: Literal["bezier", "bspline"] = "bspline"
    u_degree: Whole = Field(3, ge=1, le=limits.MAX_DEGREE, description="bspline only (bezier: nu - 1)")
    v_degree: Whole = Field(3, ge=1, le=limits.MAX_DEGREE)
    parametrization: Literal["chord_length", "centripetal", "uniform"] = "chord_length"
    bezier_solver: Literal["matrix", "two_pass"] = Field("matrix", description="P = U⁻¹XV⁻¹ or two curve passes")

    def build(self) -> InterpolationSurface:
        return InterpolationSurface(
            self.points,  # type: ignore[arg-type]
            self.u_params,  # type: ignore[arg-type]
            self.v_params,  # type: ignore[arg-type]
            self.method,
            self.u_degree,
            self.v_degree,
            self.parametrization,
            self.bezier_solver,
        )


class SkinningModel(_SurfaceKind):
    """A B-spline surface through section curves (made compatible, columns interpolated)."""

    kind: Literal["skinning"]
    sections: list[CurveModel] = Field(min_length=2, description="C_k(v), k = 0..K")
    u_params: list[Real] | None = Field(None, description="u_k, strictly increasing in [0, 1]")
    u_degree: Whole = Field(3, ge=1, le=limits.MAX_DEGREE, description="lowered to K when K < degree")
    parametrization: Literal["chord_length", "centripetal", "uniform"] = "chord_length"

    def build(self) -> SkinningSurface:
        sections = tuple(c.build("sections", i) for i, c in enumerate(self.sections))
        return SkinningSurface(sections, self.u_params, self.u_degree, self.parametrization)  # type: ignore[arg-type]


class TriangularPole(_Model):
    index: Annotated[list[Whole], Field(min_length=3, max_length=3)] = Field(
        description="[i, j, k], i + j + k = degree"
    )
    point: Point
    weight: Real | None = Field(None, description="> 0; rational iff any pole has a weight (then all must)")


class TriangularBezierModel(_SurfaceKind):
    """A (rational) triangular Bernstein–Bézier patch of degree n (Ch.7 §7.3)."""

    kind: Literal["triangular_bezier"]
    degree: Whole = Field(ge=1, le=limits.MAX_DEGREE)
    poles: list[TriangularPole] = Field(description="(n+1)(n+2)/2 poles, every index exactly once")
    domain_triangle: list[Annotated[list[Real], Field(min_length=2, max_length=2)]] | None = Field(
        None,
        min_length=3,
        max_length=3,
        description="[[x1,y1],[x2,y2],[x3,y3]]: params are then Cartesian (x, y) in this triangle",
    )
    conversion: Literal["degenerate", "three_quads"] = Field(
        "degenerate", description="one n x n patch with a collapsed edge, or three quads without one"
    )

    def build(self) -> TriangularBezierSurface:
        poles = [(p.index, p.point, p.weight) for p in self.poles]
        return TriangularBezierSurface.from_poles(self.degree, poles, self.domain_triangle, self.conversion)


class TVertex(_Model):
    s: Real
    t: Real
    point: Point
    weight: Real | None = Field(None, description="> 0 (default 1)")


class TSplineModel(_SurfaceKind):
    """A bicubic T-spline: a T-mesh of vertices at knot coordinates (s, t) and edges between them."""

    kind: Literal["tspline"]
    vertices: list[TVertex] = Field(min_length=4)
    edges: list[Annotated[list[Whole], Field(min_length=2, max_length=2)]] = Field(
        description="pairs of vertex indices on a common s or t line"
    )
    conversion: Literal["nurbs", "bezier_extraction"] = Field(
        "nurbs", description="one clamped NURBS by global refinement, or one rational bicubic Bézier patch per element"
    )

    def build(self) -> TSplineSurface:
        st, points, weights = vertex_arrays([(v.s, v.t, v.point, v.weight) for v in self.vertices])
        return TSplineSurface(st, points, weights, self.edges, self.conversion)  # type: ignore[arg-type]


class TSplineSkinningModel(_SurfaceKind):
    """A bicubic T-spline through section curves, each keeping its own knots on its own T-mesh lines."""

    kind: Literal["tspline_skinning"]
    sections: list[CurveModel] = Field(min_length=2, description="C_k(v), k = 0..K, each with its own knots")
    u_params: list[Real] | None = Field(
        None, description="u_k, strictly increasing, one per section (normalized onto [0, 1])"
    )
    mode: Literal["interpolate", "approximate"] = "interpolate"
    tolerance: Real | None = Field(
        None,
        description='mode "approximate" only: largest distance of a simplified section from its input; '
        "default 1e-4 x the sections' bounding-box diagonal",
    )
    layout: Literal["split", "full"] = Field(
        "split", description="each section's knots split between its two auxiliary lines, or on both"
    )

    def build(self) -> TSplineSkinningSurface:
        sections = tuple(c.build("sections", i) for i, c in enumerate(self.sections))
        return TSplineSkinningSurface(sections, self.u_params, self.mode, self.tolerance, self.layout)  # type: ignore[arg-type]


class PolyKnot(_Model):
    poly: list[Real] = Field(
        min_length=1, description="coefficients c0, c1, ... of a polynomial in the other parameter"
    )


class CurvedKnotModel(_SurfaceKind):
    """A B-spline surface whose interior knots may be polynomials in the other parameter (Ch.9 §5)."""

    kind: Literal["curved_knot"]
    u_degree: Whole = Field(ge=1, le=limits.MAX_DEGREE)
    v_degree: Whole = Field(ge=1, le=limits.MAX_DEGREE)
    poles: list[list[Point]]
    weights: list[list[Real]] | None = None
    u_knot_vector: list[Real | PolyKnot] = Field(description="flat; interior entries may be {poly: [...]} in v")
    v_knot_vector: list[Real | PolyKnot] = Field(description="flat; interior entries may be {poly: [...]} in u")
    tolerance: Real | None = Field(
        None, gt=0, description="requested approximation tolerance, absolute in model units (422 if not met)"
    )

    def build(self) -> CurvedKnotSurface:
        def rows(entries: list[float | PolyKnot]) -> list[float | list[float]]:
            return [e.poly if isinstance(e, PolyKnot) else e for e in entries]

        return CurvedKnotSurface(
            self.u_degree,
            self.v_degree,
            knot_coefficients(rows(self.u_knot_vector), "u_knot_vector"),
            knot_coefficients(rows(self.v_knot_vector), "v_knot_vector"),
            self.poles,  # type: ignore[arg-type]
            self.weights,  # type: ignore[arg-type]
            self.tolerance,
        )


class Displacement(_Model):
    index: list[Whole] = Field(min_length=2, max_length=3)
    offset: list[Real] = Field(min_length=2, max_length=3)


class LatticeModel(_Model):
    """A Bézier lattice (Sederberg–Parry): 3-D with three axes, or 2-D on a rectangle."""

    origin: list[Real] = Field(min_length=2, max_length=3)
    axes: list[list[Real]] = Field(min_length=2, max_length=3, description="edge vectors S, T (, U); not coplanar")
    degrees: list[Whole] = Field(min_length=2, max_length=3, description="l, m (, n) >= 1")
    poles: list[Any] | None = Field(None, description="the full displaced lattice (l+1) x (m+1) (x (n+1)) x dim")
    displacements: list[Displacement] | None = Field(None, description="sparse offsets from the identity lattice")
    outside: Literal["extrapolate", "unchanged"] = "extrapolate"

    def build(self) -> Lattice:
        """The lattice; errors name fields relative to it.

        Raises:
            InvalidInput: ``conflicting_fields`` (both ``poles`` and ``displacements``), a rule of ``Lattice``.
        """
        if self.displacements is not None:
            if self.poles is not None:
                raise InvalidInput(
                    "give either poles (the full lattice) or displacements (offsets from the identity), not both",
                    code="conflicting_fields",
                    field=("displacements",),
                )
            pairs = [(d.index, d.offset) for d in self.displacements]
            return Lattice.from_displacements(self.origin, self.axes, self.degrees, pairs, self.outside)
        return Lattice(self.origin, self.axes, self.degrees, self.poles, self.outside)  # type: ignore[arg-type]


class FFDModel(_SurfaceKind):
    """Free-form deformation of a target surface by a lattice."""

    kind: Literal["ffd"]
    lattice: LatticeModel
    target: SurfaceModel
    tolerance: Real | None = Field(None, gt=0, description="for approximate compositions (degree above 25)")

    def build(self) -> FFDSurface:
        with _at(("lattice",)):
            lattice = self.lattice.build()
        with _at(("target",)):
            target = self.target.build()
        return FFDSurface(lattice, target, self.tolerance)


SurfaceModel = Annotated[
    BezierModel
    | BSplineModel
    | FunctionModel
    | CoonsBilinearModel
    | CoonsBicubicModel
    | CoonsBiquinticModel
    | TranslationalModel
    | RevolutionModel
    | SphereOctantModel
    | HemisphereModel
    | SphereModel
    | TorusModel
    | EllipsoidModel
    | InterpolationModel
    | SkinningModel
    | TSplineModel
    | TSplineSkinningModel
    | CurvedKnotModel
    | FFDModel
    | TriangularBezierModel,
    Field(discriminator="kind"),
]
FFDModel.model_rebuild()  # its target is a SurfaceModel (recursive)


# ----------------------------------------------------------------- models (design.md, "Models")
Color = Annotated[list[Real], Field(min_length=3, max_length=3, description="[r, g, b], each in 0..1")]


def _curve_2d(curve: BezierCurveModel | BSplineCurveModel, where: tuple[str | int, ...]) -> BSplineCurve:
    """A loop's 2-D curve (poles [u, v]) as a curve with poles (u, v, 0)."""
    for i, p in enumerate(curve.poles):
        if len(p) != 2:
            raise InvalidInput(
                f"a loop's curves are 2-D: poles are [u, v], got {len(p)} values",
                code="bad_shape",
                field=(*where, "poles", i),
            )
    lifted = curve.model_copy(update={"poles": [[p[0], p[1], 0.0] for p in curve.poles]})
    return lifted.build(*where)


class LoopModel(_Model):
    """A closed chain of 2-D curves in the face surface's own (u, v) parameters."""

    curves: list[CurveModel] = Field(
        min_length=1,
        max_length=limits.MAX_LOOP_CURVES,
        description="each curve's end is the next one's start (the last's end the first's start); poles [u, v]",
    )

    def build(self) -> Loop:
        return Loop(tuple(_curve_2d(c, ("curves", i)) for i, c in enumerate(self.curves)))


class FaceModel(_Model):
    """A face: a surface of any kind with a rectangular domain, bounded by loops in its parameters."""

    surface: SurfaceModel
    reversed: bool = Field(False, description="the face's normal is -(S_u x S_v)")
    outer: LoopModel | None = Field(
        None, description="counterclockwise (u to the right, v up); absent: the surface's whole domain"
    )
    holes: list[LoopModel] = Field(
        [], max_length=limits.MAX_FACE_HOLES, description="clockwise; each inside the outer loop"
    )
    name: str | None = Field(None, max_length=200)
    color: Color | None = None

    def build(self) -> Face:
        with _at(("surface",)):
            surface = self.surface.build()
        outer = None
        if self.outer is not None:
            with _at(("outer",)):
                outer = self.outer.build()
        holes = []
        for i, h in enumerate(self.holes):
            with _at(("holes", i)):
                holes.append(h.build())
        return Face(surface, outer, tuple(holes), self.reversed, self.name, self.color)  # type: ignore[arg-type]


class BodyModel(_Model):
    """A solid (its faces close), a shell (sewn, may be open) or loose faces."""

    kind: Literal["solid", "shell", "faces"] = "faces"
    faces: list[FaceModel] = Field(min_length=1)
    name: str | None = Field(None, max_length=200)
    color: Color | None = None
    placement: list[Annotated[list[Real], Field(min_length=4, max_length=4)]] | None = Field(
        None, min_length=4, max_length=4, description="4 x 4 row-major rigid motion of the body; absent: identity"
    )

    def build(self) -> Body:
        faces = []
        for i, f in enumerate(self.faces):
            with _at(("faces", i)):
                faces.append(f.build())
        return Body(self.kind, tuple(faces), self.name, self.color, self.placement)  # type: ignore[arg-type]


class CadModel(_Model):
    """A whole part or assembly: bodies of faces."""

    name: str | None = Field(None, max_length=200, description="the STEP product name of the root")
    bodies: list[BodyModel] = Field(min_length=1)
    tolerance: Real | None = Field(
        None,
        gt=0,
        description="sewing tolerance of shells and solids, model units; default 1e-6 x the model size (an "
        "imported file's answer carries the file's own, its largest edge or vertex tolerance)",
    )

    def build(self) -> Model:
        """The model; errors name ``bodies.<b>.faces.<f>...``.

        Raises:
            InvalidInput: ``too_many_faces`` over ``limits.MAX_MODEL_FACES``, a structural rule, a rule of a
                face's surface or of its loops.
        """
        count = sum(len(b.faces) for b in self.bodies)
        if count > limits.MAX_MODEL_FACES:
            raise InvalidInput(
                f"at most {limits.MAX_MODEL_FACES} faces per model, got {count}",
                code="too_many_faces",
                field=("bodies",),
            )
        bodies = []
        for i, b in enumerate(self.bodies):
            with _at(("bodies", i)):
                bodies.append(b.build())
        return Model(tuple(bodies), self.name, self.tolerance)


@dataclass(frozen=True)
class Kind:
    """One surface kind: its name, its model (structure) and its construction's class (mathematics)."""

    name: str
    model: type[_SurfaceKind]
    cls: type[Surface]


def _kinds() -> dict[str, Kind]:
    out: dict[str, Kind] = {}
    for model in SurfaceModel.__origin__.__args__:  # type: ignore[attr-defined]
        name = model.model_fields["kind"].annotation.__args__[0]
        cls = model.build.__annotations__["return"]
        out[name] = Kind(name, model, globals()[cls] if isinstance(cls, str) else cls)
    return out


#: kind -> its model and class: the one registry of surface kinds (order: the OpenAPI union's).
KINDS: dict[str, Kind] = _kinds()

_SURFACE = TypeAdapter(SurfaceModel)
_LATTICE = TypeAdapter(LatticeModel)
#: pydantic's union tags of the surface kinds, dropped from error locations (``surface.bspline.poles``
#: reads ``surface.poles``) where a surface stands: at the top, or under ``surface`` / ``target``.
_HOLDERS = ("surface", "target")
#: pydantic's labels of the members of a plain union (field names are never these, nor capitalized)
_TYPE_LABELS = frozenset({"float", "int", "str", "bool", "list", "dict"})


def locate(loc: Sequence[Any]) -> tuple[str | Whole, ...]:
    """An error location as the client wrote the field: without the surface kinds' union tags and
    without pydantic's labels of plain unions (``u_knot_vector.3.Real`` reads ``u_knot_vector.3``)."""
    out: list[str | Whole] = []
    for part in loc:
        if isinstance(part, str) and part in KINDS and (not out or out[-1] in _HOLDERS):
            continue
        if isinstance(part, str) and (part in _TYPE_LABELS or part[:1].isupper()):
            continue
        out.append(part)
    return tuple(out)


def invalid_input(exc: ValidationError) -> InvalidInput:
    """The first error of a pydantic validation as surfbridge's ``InvalidInput`` (code ``schema_<type>``)."""
    errors = exc.errors()
    first = errors[0] if errors else {"type": "invalid", "msg": "invalid input", "loc": ()}
    return InvalidInput(
        str(first.get("msg", "")), code=f"schema_{first.get('type', 'invalid')}", field=locate(first.get("loc", ()))
    )


def validated(spec: Any) -> _SurfaceKind:
    """A surface object validated through its kind's model, as FastAPI validates a request body.

    Raises:
        InvalidInput: ``schema_<type>`` naming the field (an unknown kind is ``schema_union_tag_invalid``).
    """
    if isinstance(spec, _SurfaceKind):
        return spec
    try:
        return _SURFACE.validate_python(spec, from_attributes=True)  # type: ignore[no-any-return]
    except ValidationError as exc:
        raise invalid_input(exc) from None


def build(spec: Mapping[str, Any] | _SurfaceKind) -> Surface:
    """The construction a surface object describes: validated by its model, built by ``model.build()``,
    its mathematics checked by its class.

    Raises:
        InvalidInput: a structural rule (``schema_*``) or a rule of the kind's mathematics, naming the field.
    """
    return validated(spec).build()


_CURVE = TypeAdapter(CurveModel)


def build_curve(spec: Mapping[str, Any] | BezierCurveModel | BSplineCurveModel) -> BSplineCurve:
    """A curve from its JSON object (``bezier_curve`` or ``bspline_curve``), validated as the API does.

    Raises:
        InvalidInput: ``schema_*`` or a rule of ``BSplineCurve``.
    """
    if not isinstance(spec, BezierCurveModel | BSplineCurveModel):
        try:
            spec = _CURVE.validate_python(spec, from_attributes=True)
        except ValidationError as exc:
            raise invalid_input(exc) from None
    return spec.build()


_MODEL = TypeAdapter(CadModel)


def build_model(spec: Mapping[str, Any] | CadModel) -> Model:
    """A model from its JSON object (design.md, "Models"), validated as the API does; errors name
    ``bodies.<b>.faces.<f>...`` relative to the model.

    Raises:
        InvalidInput: ``schema_*`` or a rule of a face, a loop or a body.
    """
    if not isinstance(spec, CadModel):
        try:
            spec = _MODEL.validate_python(spec, from_attributes=True)
        except ValidationError as exc:
            raise invalid_input(exc) from None
    return spec.build()


def build_lattice(spec: Mapping[str, Any] | LatticeModel) -> Lattice:
    """An FFD lattice from its JSON object (fields relative to the lattice).

    Raises:
        InvalidInput: ``schema_*`` or a rule of ``Lattice``.
    """
    if not isinstance(spec, LatticeModel):
        try:
            spec = _LATTICE.validate_python(spec, from_attributes=True)
        except ValidationError as exc:
            raise invalid_input(exc) from None
    return spec.build()
