"""Pydantic models of the HTTP contract (v1): structure only; the mathematics is checked by
``converters`` when the surface is built."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from surfbridge.converters.core import limits

__all__ = [
    "BezierModel",
    "BSplineModel",
    "SurfaceModel",
    "Grid",
    "BezierCurveModel",
    "BSplineCurveModel",
    "CurveModel",
    "EvaluateRequest",
    "EvaluateResponse",
    "ConvertRequest",
    "ConvertResponse",
    "CrosscheckRequest",
    "CheckModel",
    "CrosscheckResponse",
    "MeshOptions",
    "ExportRequest",
    "ImportedFaceModel",
    "ImportResponse",
    "SplitRequest",
    "ElevateRequest",
    "InsertKnotsRequest",
    "ExtractBezierRequest",
    "OperationCheck",
    "AnalyzeRequest",
    "IsocurveRequest",
    "IsocurveResponse",
    "TSplineRefineRequest",
    "TSplineRefineResponse",
    "AnalyzeResponse",
    "OperationResponse",
    "ExampleInfo",
    "VersionResponse",
    "Problem",
]

Point = Annotated[list[float], Field(description="[x, y, z]")]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class BezierModel(_Model):
    """Tensor-product (rational) Bézier surface of degree (m, n) on [0,1]²."""

    kind: Literal["bezier"]
    poles: list[list[Point]] = Field(
        description=f"(m+1) x (n+1) control points [x, y, z], i along u; 1 <= m, n <= {limits.MAX_DEGREE}"
    )
    weights: list[list[float]] | None = Field(None, description="(m+1) x (n+1) weights > 0; rational iff given")


class BSplineModel(_Model):
    """(Rational) B-spline surface in OCCT's data model."""

    kind: Literal["bspline"]
    u_degree: int = Field(description=f"1..{limits.MAX_DEGREE}")
    v_degree: int = Field(description=f"1..{limits.MAX_DEGREE}")
    poles: list[list[Point]] = Field(description="nu x nv control points, i along u (Euclidean, not premultiplied)")
    weights: list[list[float]] | None = Field(None, description="nu x nv weights > 0; rational iff given")
    u_knots: list[float] | None = Field(None, description="distinct knots, strictly increasing (with u_mults)")
    u_mults: list[int] | None = Field(
        None, description="multiplicities; sum = nu + u_degree + 1 (periodic: sum - last = nu); interior <= degree"
    )
    u_knot_vector: list[float] | None = Field(
        None, description="flat non-decreasing knot vector (instead of knots+mults)"
    )
    v_knots: list[float] | None = None
    v_mults: list[int] | None = None
    v_knot_vector: list[float] | None = None
    u_periodic: bool = Field(False, description="OCCT periodic convention (knots+mults only)")
    v_periodic: bool = False


class BezierCurveModel(_Model):
    """A (rational) Bézier curve on [0, 1]."""

    kind: Literal["bezier_curve"]
    poles: list[Point] = Field(description="n+1 control points, 1 <= n <= 25")
    weights: list[float] | None = None


class BSplineCurveModel(_Model):
    """A (rational) B-spline curve; knots as knots+mults or a flat knot_vector."""

    kind: Literal["bspline_curve"]
    degree: int = Field(description=f"1..{limits.MAX_DEGREE}")
    poles: list[Point]
    weights: list[float] | None = None
    knots: list[float] | None = None
    mults: list[int] | None = None
    knot_vector: list[float] | None = None


CurveModel = Annotated[BezierCurveModel | BSplineCurveModel, Field(discriminator="kind")]


Range = Annotated[list[float], Field(min_length=2, max_length=2)]
TAU = 6.283185307179586


class FunctionModel(_Model):
    """z = f(x, y) = Σ b_ij B_i^m(x') B_j^n(y') over x_range x y_range (Ch.9 §2(4))."""

    kind: Literal["function"]
    coefficients: list[list[float]] = Field(description="(m+1) x (n+1) Bernstein coefficients b_ij")
    x_range: Range = Field([0.0, 1.0], description="[x0, x1], x0 < x1")
    y_range: Range = Field([0.0, 1.0], description="[y0, y1], y0 < y1")


class _CoonsBoundaries(_Model):
    at_u0: CurveModel = Field(description="S(0, v)")
    at_u1: CurveModel = Field(description="S(1, v)")
    at_v0: CurveModel = Field(description="S(u, 0)")
    at_v1: CurveModel = Field(description="S(u, 1)")


class CoonsBilinearModel(_CoonsBoundaries):
    """Bilinearly blended Coons patch of four boundary curves (each reparametrized to [0, 1])."""

    kind: Literal["coons_bilinear"]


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


class TranslationalModel(_Model):
    """t(u, v) = c1(u) + c2(v) - a with a = c1(0) = c2(0)."""

    kind: Literal["translational"]
    c1: CurveModel
    c2: CurveModel


class RevolutionModel(_Model):
    """A generatrix curve revolved about an axis (default: the z axis through the origin)."""

    kind: Literal["revolution"]
    generatrix: CurveModel = Field(description="e.g. in the xz-plane for the z axis; must not cross the axis")
    axis_origin: Point = Field([0.0, 0.0, 0.0])
    axis_direction: Point = Field([0.0, 0.0, 1.0])
    angle: float = Field(TAU, gt=0, le=TAU, description="radians, 0 < angle <= 2π")
    method: Literal["auto", "seven_point", "nine_point", "biquadratic", "bicubic"] = Field(
        "auto",
        description="full turn: seven_point (the text's circle, default) or nine_point; partial angles: "
        "biquadratic (Thm 7.5.1, pieces < π/2) or bicubic (Thm 7.5.3, pieces of π/2)",
    )


class SphereOctantModel(_Model):
    """The rational biquadratic sphere octant (Ex. 7.6.1)."""

    kind: Literal["sphere_octant"]
    radius: float = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])


class HemisphereModel(_Model):
    """The rational bicubic hemisphere (Ex. 7.6.2)."""

    kind: Literal["hemisphere"]
    radius: float = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])


class SphereModel(_Model):
    """A closed sphere as rational patches."""

    kind: Literal["sphere"]
    radius: float = Field(1.0, gt=0)
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["revolution", "octants", "hemispheres"] = "revolution"


class TorusModel(_Model):
    """The torus as a revolved circle (7x7 net with the text's circle, or 9x9)."""

    kind: Literal["torus"]
    major_radius: float = Field(gt=0)
    minor_radius: float = Field(gt=0, description="< major_radius (ring torus)")
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["seven_point", "nine_point"] = "seven_point"


class EllipsoidModel(_Model):
    """x²/a² + y²/b² + z²/c² = 1 (shifted by center)."""

    kind: Literal["ellipsoid"]
    a: float = Field(gt=0)
    b: float = Field(gt=0)
    c: float = Field(gt=0)
    center: Point = Field([0.0, 0.0, 0.0])
    method: Literal["affine_sphere", "quadric"] = Field(
        "affine_sphere", description="affine image of the NURBS sphere (closed), or the text's quadric patch"
    )


class InterpolationModel(_Model):
    """A tensor-product surface through a grid of points."""

    kind: Literal["interpolation"]
    points: list[list[Point]] = Field(description="nu x nv data points, i along u")
    u_params: list[float] | None = Field(None, description="strictly increasing; default from parametrization")
    v_params: list[float] | None = None
    method: Literal["bezier", "bspline"] = "bspline"
    u_degree: int = Field(3, ge=1, le=limits.MAX_DEGREE, description="bspline only (bezier: nu - 1)")
    v_degree: int = Field(3, ge=1, le=limits.MAX_DEGREE)
    parametrization: Literal["chord_length", "centripetal", "uniform"] = "chord_length"
    bezier_solver: Literal["matrix", "two_pass"] = Field("matrix", description="P = U⁻¹XV⁻¹ or two curve passes")


class SkinningModel(_Model):
    """A B-spline surface through section curves (made compatible, columns interpolated)."""

    kind: Literal["skinning"]
    sections: list[CurveModel] = Field(min_length=2, description="C_k(v), k = 0..K")
    u_params: list[float] | None = Field(None, description="u_k, strictly increasing in [0, 1]")
    u_degree: int = Field(3, ge=1, le=limits.MAX_DEGREE, description="lowered to K when K < degree")
    parametrization: Literal["chord_length", "centripetal", "uniform"] = "chord_length"


class TriangularPole(_Model):
    index: Annotated[list[int], Field(min_length=3, max_length=3)] = Field(description="[i, j, k], i + j + k = degree")
    point: Point
    weight: float | None = Field(None, description="> 0; rational iff any pole has a weight (then all must)")


class TriangularBezierModel(_Model):
    """A (rational) triangular Bernstein–Bézier patch of degree n (Ch.7 §7.3)."""

    kind: Literal["triangular_bezier"]
    degree: int = Field(ge=1, le=limits.MAX_DEGREE)
    poles: list[TriangularPole] = Field(description="(n+1)(n+2)/2 poles, every index exactly once")
    domain_triangle: list[Annotated[list[float], Field(min_length=2, max_length=2)]] | None = Field(
        None,
        min_length=3,
        max_length=3,
        description="[[x1,y1],[x2,y2],[x3,y3]]: params are then Cartesian (x, y) in this triangle",
    )
    conversion: Literal["degenerate", "three_quads"] = Field(
        "degenerate", description="one n x n patch with a collapsed edge, or three quads without one"
    )


class TVertex(_Model):
    s: float
    t: float
    point: Point
    weight: float | None = Field(None, description="> 0 (default 1)")


class TSplineModel(_Model):
    """A bicubic T-spline: a T-mesh of vertices at knot coordinates (s, t) and edges between them."""

    kind: Literal["tspline"]
    vertices: list[TVertex] = Field(min_length=4)
    edges: list[Annotated[list[int], Field(min_length=2, max_length=2)]] = Field(
        description="pairs of vertex indices on a common s or t line"
    )
    conversion: Literal["nurbs", "bezier_extraction"] = Field(
        "nurbs", description="one clamped NURBS by global refinement, or one rational bicubic Bézier patch per element"
    )


class TSplineSkinningModel(_Model):
    """A bicubic T-spline through section curves, each keeping its own knots on its own T-mesh lines."""

    kind: Literal["tspline_skinning"]
    sections: list[CurveModel] = Field(min_length=2, description="C_k(v), k = 0..K, each with its own knots")
    u_params: list[float] | None = Field(
        None, description="u_k, strictly increasing, one per section (normalized onto [0, 1])"
    )
    mode: Literal["interpolate", "approximate"] = "interpolate"
    tolerance: float | None = Field(
        None,
        description='mode "approximate" only: largest distance of a simplified section from its input; '
        "default 1e-4 x the sections' bounding-box diagonal",
    )
    layout: Literal["split", "full"] = Field(
        "split", description="each section's knots split between its two auxiliary lines, or on both"
    )


class PolyKnot(_Model):
    poly: list[float] = Field(
        min_length=1, description="coefficients c0, c1, ... of a polynomial in the other parameter"
    )


class CurvedKnotModel(_Model):
    """A B-spline surface whose interior knots may be polynomials in the other parameter (Ch.9 §5)."""

    kind: Literal["curved_knot"]
    u_degree: int = Field(ge=1, le=limits.MAX_DEGREE)
    v_degree: int = Field(ge=1, le=limits.MAX_DEGREE)
    poles: list[list[Point]]
    weights: list[list[float]] | None = None
    u_knot_vector: list[float | PolyKnot] = Field(description="flat; interior entries may be {poly: [...]} in v")
    v_knot_vector: list[float | PolyKnot] = Field(description="flat; interior entries may be {poly: [...]} in u")
    tolerance: float | None = Field(
        None, gt=0, description="requested approximation tolerance, absolute in model units (422 if not met)"
    )


class Displacement(_Model):
    index: list[int] = Field(min_length=2, max_length=3)
    offset: list[float] = Field(min_length=2, max_length=3)


class LatticeModel(_Model):
    """A Bézier lattice (Sederberg–Parry): 3-D with three axes, or 2-D on a rectangle."""

    origin: list[float] = Field(min_length=2, max_length=3)
    axes: list[list[float]] = Field(min_length=2, max_length=3, description="edge vectors S, T (, U); not coplanar")
    degrees: list[int] = Field(min_length=2, max_length=3, description="l, m (, n) >= 1")
    poles: list[Any] | None = Field(None, description="the full displaced lattice (l+1) x (m+1) (x (n+1)) x dim")
    displacements: list[Displacement] | None = Field(None, description="sparse offsets from the identity lattice")
    outside: Literal["extrapolate", "unchanged"] = "extrapolate"


class FFDModel(_Model):
    """Free-form deformation of a target surface by a lattice."""

    kind: Literal["ffd"]
    lattice: LatticeModel
    target: SurfaceModel
    tolerance: float | None = Field(None, gt=0, description="for approximate compositions (degree above 25)")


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


class Grid(_Model):
    nu: int = Field(ge=1, description="values along u, boundaries included")
    nv: int = Field(ge=1, description="values along v, boundaries included")


class EvaluateRequest(_Model):
    surface: SurfaceModel
    params: list[Annotated[list[float], Field(min_length=2, max_length=3)]] | None = Field(
        None,
        description="[[u, v], ...] (give params or grid); triangular kinds also take barycentric [u, v, w] "
        "(summing to 1) or, with a domain_triangle, Cartesian [x, y]",
    )
    grid: Grid | None = Field(None, description="a uniform nu x nv grid over the domain, u index outer")
    derivatives: int = Field(0, ge=0, le=limits.MAX_DERIVATIVE_ORDER, description="0, 1 or 2")
    normals: bool = False
    clamp: bool = Field(False, description="clamp parameters into the domain instead of refusing them (422)")
    evaluator: Literal["auto", "native", "patches"] = Field(
        "auto",
        description='"native": the construction\'s own defining evaluator (de Casteljau, the Boolean sum, the '
        'blending-function sum ...); "patches": the compiled B-spline evaluator on the exact converted patches '
        "(the construction's parameters mapped onto each patch; 422 no_exact_patches where there is no exact "
        'conversion with constant per-patch parameter scales); "auto" (default): the patches where they apply, '
        "else native. Both agree to rounding (the cross-check measures it).",
    )


class EvaluateResponse(BaseModel):
    params: list[list[float]]
    points: list[list[float]]
    du: list[list[float]] | None = None
    dv: list[list[float]] | None = None
    duu: list[list[float]] | None = None
    duv: list[list[float]] | None = None
    dvv: list[list[float]] | None = None
    normals: list[list[float]] | None = Field(None, description="unit normals; [0,0,0] where undefined")
    grid: Grid | None = None


class ConvertRequest(_Model):
    surface: SurfaceModel


class ConvertResponse(BaseModel):
    patches: list[BSplineModel]
    exact: bool
    max_error: float = Field(description="0.0 when exact; else the deviation measured on a check grid")
    method: str


class CrosscheckRequest(_Model):
    surface: SurfaceModel
    samples: int = Field(21, ge=2, le=limits.MAX_CHECK_SAMPLES, description="grid values per direction (+ knot lines)")
    tolerance: float | None = Field(None, gt=0, description="absolute point tolerance; default 1e-9 x model size")
    step_roundtrip: bool = False
    operations: bool = Field(True, description="also compare elevation/insertion/segment with OCCT's algorithms")
    deviation_map: bool = Field(
        False, description="also return every sample's parameters, native point and |native - OCCT| (a colour map)"
    )


class CheckModel(BaseModel):
    name: str
    max_deviation: float
    tolerance: float
    passed: bool
    detail: str = ""


class DeviationMap(BaseModel):
    u: list[float] = Field(description="the samples' construction parameters")
    v: list[float]
    points: list[tuple[float, float, float]] = Field(description="the native evaluator's points")
    deviation: list[float] = Field(description="|native - OCCT| at each sample, model units")


class CrosscheckResponse(BaseModel):
    passed: bool
    max_point_deviation: float
    max_derivative_deviation: float = Field(description="relative to the largest first-derivative magnitude")
    max_normal_angle_deg: float
    rms_point_deviation: float
    samples: int
    exact: bool
    max_error: float
    tolerance: float
    size: float = Field(description="bounding-box diagonal of the control points")
    occt_version: str
    method: str
    patches: int
    checks: list[CheckModel]
    deviation_map: DeviationMap | None = Field(None, description="per-sample figures, when asked for")


class MeshOptions(_Model):
    linear_deflection: float | None = Field(
        None, gt=0, description="absolute chordal deflection; default 1e-3 x model size, at least 1e-4 x size"
    )
    angular_deflection: float | None = Field(None, gt=0, description="radians, 0.02..1.0; default 0.5")
    relative: bool = Field(False, description="linear_deflection is relative to each edge's size (BRepMesh)")
    mesher: Literal["auto", "native", "brepmesh"] = Field(
        "auto",
        description='"native": the certified mesher on the exact B-spline patches: every mesh point lies within '
        "the reported bound (X-Surfbridge-Mesh-Bound, <= linear_deflection) of the surface and every surface "
        "point within it of the mesh; watertight across patches and seams. "
        '"brepmesh": OCCT BRepMesh_IncrementalMesh (honours angular_deflection and relative, states no bound). '
        '"auto" (default): native, unless angular_deflection or relative is given (then brepmesh). The '
        "X-Surfbridge-Mesher header names the mesher used.",
    )


class ExportRequest(_Model):
    surface: SurfaceModel
    mesh: MeshOptions | None = None
    solid: bool = Field(False, description="make a solid from a closed shell (422 when the faces are not closed)")
    schema_: Literal["AP214", "AP242"] = Field("AP214", alias="schema", description="STEP application protocol")
    crosscheck: bool = Field(True, description="run the cross-check and report it in X-Surfbridge-* headers")


class ImportedFaceModel(BaseModel):
    surface: BSplineModel
    converted: bool = Field(description="True when the face was not a B-spline and OCCT converted it")
    source_type: str


class ImportResponse(BaseModel):
    format: Literal["step", "iges"]
    patches: list[BSplineModel]
    faces: list[ImportedFaceModel]


class SplitRequest(_Model):
    surface: SurfaceModel
    u: float | None = Field(None, description="split parameter along u (strictly inside the domain)")
    v: float | None = Field(None, description="split parameter along v")


class ElevateRequest(_Model):
    surface: SurfaceModel
    u_increase: int = Field(1, ge=0, le=limits.MAX_DEGREE)
    v_increase: int = Field(1, ge=0, le=limits.MAX_DEGREE)


class InsertKnotsRequest(_Model):
    surface: SurfaceModel
    direction: Literal["u", "v"]
    knots: list[float] = Field(min_length=1, max_length=1000)
    times: list[int] | None = Field(None, description="copies of each knot to add (default 1 each)")


class ExtractBezierRequest(_Model):
    surface: SurfaceModel


class AnalyzeRequest(_Model):
    surface: SurfaceModel
    grid: int = Field(11, ge=2, le=limits.MAX_CHECK_SAMPLES, description="samples per direction for the comparisons")
    directions: int = Field(256, ge=0, le=10000, description="random directions of the convex-hull support test")


class AnalyzeResponse(BaseModel):
    """Corner twists, the normal surface (7.2.5), the convexity condition and the convex hull property,
    each compared with a brute-force evaluation."""

    kind: str
    source: str = Field(description="which net was analysed (the Bézier net, or the converted B-spline patches)")
    rational: bool | None = None
    domain: list[list[float]] | None = None
    patches: int | None = None
    corner_twists: dict[str, Any] | None = Field(
        None, description="{formula, corners: [{corner, param, native, net, deviation}]}"
    )
    normal_surface: dict[str, Any] | None = Field(None, description="{applicable, degree, nets, max_deviation, ...}")
    convexity: dict[str, Any] | None = Field(
        None, description="{theorem, nets: [{inequalities, passed, failures}], sampled, ...}"
    )
    convex_hull: dict[str, Any] | None = Field(
        None, description="{property, min_signed_distance, min_support_margin, holds}"
    )
    skinning: dict[str, Any] | None = Field(
        None, description="tspline_skinning only: control points of the T-spline vs NURBS skinning, residuals"
    )
    triangular: dict[str, Any] | None = Field(
        None,
        description="triangular_bezier only: {functional, degree, triangle, coefficients, positivity (Thms "
        "7.3.2-7.3.3), convexity (7.3.32-34, 7.3.36, Thms 7.3.4-7.3.5)} with a brute-force comparison",
    )


class TSplineRefineRequest(_Model):
    surface: TSplineModel
    insert: list[Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        min_length=1, max_length=1000, description="[[s, t], ...] control points to insert (on edges or inside faces)"
    )
    samples: int = Field(41, ge=2, le=limits.MAX_CHECK_SAMPLES, description="grid for the unchanged-surface check")


class TSplineRefineResponse(BaseModel):
    operation: str
    surface: TSplineModel = Field(description="the refined T-mesh (old vertices first, in order)")
    report: dict[str, Any] = Field(
        description="{max_deviation, relative_deviation, size, samples, vertices_before, vertices_after, ...}"
    )


class IsocurveRequest(_Model):
    surface: SurfaceModel
    direction: Literal["u", "v"] = Field(description='"u": the curve S(at, v); "v": the curve S(u, at)')
    at: float = Field(description="the fixed parameter, inside the domain")
    samples: int = Field(65, ge=2, le=1000, description="samples per piece for the checks")
    format: Literal["json", "step", "iges"] = Field(
        "json", description="json: the report; step / iges: the curve(s) as a file of edges"
    )


class IsocurvePiece(BaseModel):
    patch: int
    patch_at: float
    range: list[float]
    patch_range: list[float]


class IsocurveResponse(BaseModel):
    """The iso-parametric curve(s) as exact B-spline curves, checked against the native evaluator and
    OCCT's own UIso / VIso."""

    curves: list[BSplineCurveModel]
    pieces: list[IsocurvePiece]
    size: float
    tolerance: float
    native: dict[str, Any] = Field(description="{max_deviation, samples, passed}")
    occt: dict[str, Any] = Field(
        description="{algorithm, max_pole_deviation, max_sample_deviation, samples, occt_version, passed}"
    )
    passed: bool


class OperationCheck(BaseModel):
    max_deviation_from_input: float = Field(description="max |result - input| on a sample grid")
    occt_pole_deviation: float | None = Field(None, description="max pole/weight difference to OCCT's algorithm")
    occt_algorithm: str | None = None
    tolerance: float
    passed: bool


class OperationResponse(BaseModel):
    operation: str
    patches: list[BezierModel | BSplineModel] = Field(description="Bézier in, Bézier out; otherwise B-spline patches")
    layout: str = Field(description="order of the patches")
    check: OperationCheck


class ExampleInfo(BaseModel):
    name: str
    description: str
    kind: str


class VersionResponse(BaseModel):
    surfbridge: str
    occt: str
    python: str
    numpy: str
    build123d: str | None = None


class Problem(BaseModel):
    """RFC 9457 problem details with surfbridge's machine-readable ``code`` and ``field``."""

    type: str = "about:blank"
    title: str
    status: int
    detail: str
    code: str
    field: str | None = Field(None, description="dotted path of the offending field, e.g. surface.poles.2")
    errors: list[dict[str, Any]] | None = None
    request_id: str | None = None
