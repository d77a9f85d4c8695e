"""Pydantic models of the HTTP contract (v1): requests and answers. The surface and curve models are
``surfbridge.schema``'s (one per kind, shared with the library); the mathematics is checked by the
constructions when a surface is built."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from surfbridge.converters.core import limits
from surfbridge.converters.ops.curvature import MAX_EVALUATE_ORDER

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
    "CurvatureResult",
    "ConvertRequest",
    "ConvertResponse",
    "CrosscheckRequest",
    "CheckModel",
    "CrosscheckResponse",
    "CurvatureComparisonModel",
    "MeshOptions",
    "ExportRequest",
    "ImportedFaceModel",
    "ImportResponse",
    "FailedFace",
    "SplitRequest",
    "ElevateRequest",
    "InsertKnotsRequest",
    "ExtractBezierRequest",
    "OperationCheck",
    "AnalyzeRequest",
    "IsocurveRequest",
    "IsocurveResponse",
    "TSplineRefineRequest",
    "ProjectRequest",
    "ProjectResponse",
    "CompareRequest",
    "CompareResponse",
    "TSplineRefineResponse",
    "AnalyzeResponse",
    "OperationResponse",
    "ExampleInfo",
    "VersionResponse",
    "Problem",
    "BatchItem",
    "BatchResult",
]

from surfbridge.schema import (  # noqa: F401 - the value models, re-exported for the API's requests
    BezierCurveModel,
    BezierModel,
    BSplineCurveModel,
    BSplineModel,
    CadModel,
    CoonsBicubicModel,
    CoonsBilinearModel,
    CoonsBiquinticModel,
    CurvedKnotModel,
    CurveModel,
    Displacement,
    EllipsoidModel,
    FFDModel,
    FunctionModel,
    HemisphereModel,
    InterpolationModel,
    LatticeModel,
    Point,
    PolyKnot,
    Real,
    RevolutionModel,
    SkinningModel,
    SphereModel,
    SphereOctantModel,
    SurfaceModel,
    TorusModel,
    TranslationalModel,
    TriangularBezierModel,
    TriangularPole,
    TSplineModel,
    TSplineSkinningModel,
    TVertex,
)


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid")


class Grid(_Model):
    nu: int = Field(ge=1, description="values along u, boundaries included")
    nv: int = Field(ge=1, description="values along v, boundaries included")


class EvaluateRequest(_Model):
    surface: SurfaceModel
    params: list[Annotated[list[Real], Field(min_length=2, max_length=3)]] | None = Field(
        None,
        fail_fast=True,  # the first bad pair refuses the body: 10^6 bad pairs cost no 10^6 errors
        description="[[u, v], ...] (give params or grid); triangular kinds also take barycentric [u, v, w] "
        "(summing to 1) or, with a domain_triangle, Cartesian [x, y]",
    )
    grid: Grid | None = Field(None, description="a uniform nu x nv grid over the domain, u index outer")
    derivatives: int = Field(
        0,
        ge=0,
        le=MAX_EVALUATE_ORDER,
        description="0, 1, 2 or 3 (order 3 through the exact patches, or natively for the T-spline kinds; 422 "
        "derivative_order_unavailable for a kind with neither)",
    )
    normals: bool = False
    curvature: bool = Field(
        False,
        description="also the Gaussian, mean and principal curvatures and principal directions (first and second "
        "fundamental forms; signs follow the normal du x dv, as OCCT's GeomLProp_SLProps)",
    )
    clamp: bool = Field(False, description="clamp parameters into the domain instead of refusing them (422)")
    evaluator: Literal["auto", "native", "patches"] = Field(
        "auto",
        description='"native": the construction\'s own defining evaluator (de Casteljau, the Boolean sum, the '
        'blending-function sum ...); "patches": the compiled B-spline evaluator on the exact converted patches '
        "(the construction's parameters mapped onto each patch; 422 no_exact_patches where there is no exact "
        'conversion with constant per-patch parameter scales); "auto" (default): the patches where they apply, '
        "else native. Both agree to rounding (the cross-check measures it).",
    )
    include_params: bool | None = Field(
        None,
        description="grid answers: also the full params list (nu x nv pairs) besides us and vs; null (default): "
        "true for JSON answers, false for Arrow answers. Scattered params are always answered, and so are the "
        "params of the grids of triangular kinds (not a tensor grid: no us, vs).",
    )


class CurvatureResult(BaseModel):
    """Per point, in the order of ``params``; null values (never NaN) where ``status`` is "degenerate"."""

    gaussian: list[float | None] = Field(description="K = (LN - M^2) / (EG - F^2)")
    mean: list[float | None] = Field(description="H = (EN - 2FM + GL) / (2 (EG - F^2)), sign by the normal du x dv")
    k1: list[float | None] = Field(description="the larger principal curvature, H + sqrt(H^2 - K)")
    k2: list[float | None] = Field(description="the smaller principal curvature, H - sqrt(H^2 - K)")
    dir1: list[list[float] | None] = Field(description="unit principal direction of k1 (tangent)")
    dir2: list[list[float] | None] = Field(description="unit principal direction of k2: normal x dir1")
    status: list[Literal["ok", "umbilic", "degenerate"]] = Field(
        description='"umbilic": k1 = k2 and dir1, dir2 are any orthonormal tangent pair; "degenerate": the normal '
        "is undefined (|du x dv| ~ 0)"
    )
    reason: list[str | None] = Field(description="why a point is umbilic or degenerate; null when ok")


class EvaluateResponse(BaseModel):
    params: list[list[float]] | None = Field(
        None, description="the points' parameters; on a grid only with include_params (default in JSON)"
    )
    us: list[float] | None = Field(None, description="a grid's u values (grid answers of tensor domains)")
    vs: list[float] | None = Field(None, description="a grid's v values; point i * nv + j is at (us[i], vs[j])")
    points: list[list[float]]
    du: list[list[float]] | None = None
    dv: list[list[float]] | None = None
    duu: list[list[float]] | None = None
    duv: list[list[float]] | None = None
    dvv: list[list[float]] | None = None
    normals: list[list[float]] | None = Field(None, description="unit normals; [0,0,0] where undefined")
    duuu: list[list[float]] | None = None
    duuv: list[list[float]] | None = None
    duvv: list[list[float]] | None = None
    dvvv: list[list[float]] | None = None
    curvature: CurvatureResult | None = Field(None, description="when asked for (curvature: true)")
    grid: Grid | None = None


class ConvertRequest(_Model):
    surface: SurfaceModel


class ConvertResponse(BaseModel):
    patches: list[BSplineModel]
    exact: bool
    max_error: float = Field(description="0.0 when exact; else the deviation measured on a check grid")
    method: str


class CrosscheckRequest(_Model):
    surface: SurfaceModel | None = Field(None, description="one surface of any kind (give surface or model)")
    model: CadModel | None = Field(
        None,
        description="a whole part or assembly (give surface or model): every face checked inside its loops, every "
        "body sewn and checked (BRepCheck), areas and volumes integrated natively against OCCT's; the answer is "
        "a ModelCrosscheckResponse. step_roundtrip, operations and deviation_map apply to a surface only",
    )
    samples: int = Field(21, ge=2, le=limits.MAX_CHECK_SAMPLES, description="grid values per direction (+ knot lines)")
    tolerance: float | None = Field(
        None,
        gt=0,
        description="absolute point tolerance; default 1e-11 x model size for an exact conversion, 1e-9 x for an "
        "approximate one",
    )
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


class CurvatureComparisonModel(BaseModel):
    max_relative: dict[str, float] = Field(
        description="gaussian, mean, k1, k2 -> largest |native - OCCT GeomLProp_SLProps| over the compared samples, "
        "relative to max(|k1|, |k2|, 1/size) (its square for gaussian)"
    )
    tolerance: float = Field(description="the pass/fail bound of every max_relative (1e-9)")
    passed: bool
    compared: int = Field(description="samples compared (neither side degenerate)")
    umbilics: int = Field(description="samples with k1 = k2 on either side: compared through gaussian and mean only")
    degenerate: int = Field(description="samples without a normal on either side: not compared, see reasons")
    flipped: int = Field(description="samples where OCCT's normal is opposite (signs and roles of k1, k2 swapped)")
    reasons: dict[str, int] = Field(description="why samples were counted apart -> how many")
    informative: bool = Field(description="true for an approximate conversion: reported, not a pass/fail criterion")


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
    curvature: CurvatureComparisonModel | None = Field(
        None, description="curvatures native against OCCT's GeomLProp_SLProps on the samples (checks curvature_*)"
    )


class FaceCheckModel(BaseModel):
    field: str = Field(description="the face's path, model.bodies.<b>.faces.<f>")
    body: int
    face: int
    name: str | None
    kind: str = Field(description="the face surface's kind")
    area: float = Field(description="native area of the trimmed face (Green's theorem on its loops)")
    area_occt: float | None = Field(description="BRepGProp's area of the face OCCT built")
    max_point_deviation: float = Field(description="native vs OCCT at samples inside the loops, model units")
    tolerance: float
    passed: bool
    samples: int


class BodyCheckModel(BaseModel):
    body: int
    name: str | None
    kind: Literal["solid", "shell", "faces"]
    faces: int
    free_edges: int = Field(description="edges bounding one face only after sewing")
    valid: bool = Field(description="BRepCheck_Analyzer")
    area: float = Field(description="native")
    area_occt: float
    volume: float | None = Field(description="native (divergence theorem), solids only")
    volume_occt: float | None


class FigurePair(BaseModel):
    native: float | None
    occt: float | None


class ModelCrosscheckResponse(BaseModel):
    passed: bool = Field(description="every face within its tolerance, solids closed, bodies valid, areas and "
                         "volumes within the relative tolerance (checks)")
    max_point_deviation: float
    samples: int
    occt_version: str
    faces: list[FaceCheckModel]
    bodies: list[BodyCheckModel]
    checks: list[CheckModel] = Field(description="per body: area, volume (relative difference), free_edges, valid")
    area: FigurePair
    volume: FigurePair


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
    surface: SurfaceModel | None = Field(None, description="one surface of any kind (give surface or model)")
    model: CadModel | None = Field(
        None,
        description="a whole part or assembly: bodies of trimmed faces (give surface or model); faces are built "
        "from their loops, shells and solids sewn (BRepBuilderAPI_Sewing), names and colors written to STEP",
    )
    mesh: MeshOptions | None = None
    solid: bool = Field(False, description="make a solid from a closed shell (422 when the faces are not closed)")
    schema_: Literal["AP214", "AP242"] = Field("AP214", alias="schema", description="STEP application protocol")
    crosscheck: bool = Field(
        True,
        description="run the cross-check and report it in X-Surfbridge-* headers (for a model also OCCT's area "
        "and volume, X-Surfbridge-Area and -Volume: seconds on a part of a few hundred faces; false skips them)",
    )


class ImportedFaceModel(BaseModel):
    surface: BSplineModel
    converted: bool = Field(description="True when the face was not a B-spline and OCCT converted it")
    source_type: str


class FailedFace(BaseModel):
    index: int = Field(description="the face's position in the file (OCCT's exploration order)")
    reason: str


class ImportResponse(BaseModel):
    format: Literal["step", "iges", "brep"]
    patches: list[BSplineModel] = Field(description="every face's whole surface (kept for compatibility: see model)")
    faces: list[ImportedFaceModel]
    model: CadModel | None = Field(
        None,
        description="the file as a model: bodies per solid and shell with names, colors and placements; each face "
        "a bspline surface with its loops and orientation (post it back to /v1/export to get the same model)",
    )
    warnings: list[str] = Field([], description="what OCCT recorded while loading the file (the file is still read)")
    failed_faces: list[FailedFace] = Field([], description="faces that could not be converted, with the reason")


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


class ProjectRequest(_Model):
    surface: SurfaceModel
    points: list[Annotated[list[Real], Field(min_length=3, max_length=3, description="[x, y, z]")]] = Field(
        min_length=1, fail_fast=True, description="[[x, y, z], ...] (at most max_project_points, see docs/limits.md)"
    )


class ProjectResponse(BaseModel):
    params: list[list[float]] = Field(description="foot parameters [u, v] in the construction's own parameters")
    points: list[list[float]] = Field(description="foot points on the surface")
    distances: list[float] = Field(description="|point - foot|, the global minimum over the domain")
    method: Literal["bezier_bounds", "sampled"] = Field(
        description='"bezier_bounds": pruned by the hull bounds of the exact Bézier pieces (every kind with an exact '
        'conversion, triangles included, and approximate conversions within 1e-6 x size, see reason); "sampled": '
        "searched from a dense grid of the construction's parameters, see reason"
    )
    reason: str | None = Field(
        None,
        description='why a search is "sampled" and what its grid guarantees, or the error within which an '
        "approximate conversion's bounds hold; null for an exact conversion",
    )


class CompareRequest(_Model):
    """The ``request`` part of POST /v1/compare (multipart, with the artifact as ``file``)."""

    surface: SurfaceModel | None = Field(None, description="the definition: one surface (give surface or model)")
    model: CadModel | None = Field(
        None, description="the definition: a model (give surface or model); its faces are compared inside their loops"
    )
    tolerance: float | None = Field(
        None,
        gt=0,
        allow_inf_nan=False,
        description="absolute pass/fail tolerance, model units; default 1e-6 x the definition's size (the "
        "bounding-box diagonal of its control points)",
    )
    samples: int = Field(
        33,
        ge=2,
        description="grid values per direction on each face of the definition (and of a B-rep artifact), "
        "boundaries included, plus as many points along each loop curve; at most max_compare_samples",
    )
    format: Literal["step", "iges", "brep", "stl", "obj", "ply"] | None = Field(
        None, description="the artifact's format; default: the file name's extension, else detected from the bytes"
    )


class DeviationFigures(BaseModel):
    max: float = Field(description="the largest distance, model units")
    rms: float
    count: int = Field(description="points measured")
    at: dict[str, Any] = Field(
        default_factory=dict,
        description="where the largest occurs: point, foot (the closest point), distance; onto the definition: "
        "field (its face), params, on_boundary (the foot is on the face's loops); onto a B-rep artifact: "
        "artifact_field, artifact_params, and the sample's definition_field and definition_params; onto a "
        "mesh: triangle (its index in the file)",
    )


class CompareFaceFigures(BaseModel):
    field: str = Field(description="the definition's face: model.bodies.<b>.faces.<f>, or surface")
    name: str | None = None
    kind: str
    max: float = Field(description="the larger of the face's two directions")
    rms: float
    count: int
    passed: bool
    artifact_to_definition: DeviationFigures = Field(description="the artifact's points nearest to this face")
    definition_to_artifact: DeviationFigures = Field(description="this face's samples")


class CompareMap(BaseModel):
    points: list[tuple[float, float, float]] = Field(description="samples of the definition")
    deviation: list[float] = Field(description="each sample's distance to the artifact")
    params: list[tuple[float, float]]
    faces: list[str] = Field(description="each sample's face")
    total: int = Field(description="samples measured (the map holds at most max_compare_map_points of them)")


class CompareResponse(BaseModel):
    passed: bool = Field(description="both directions' max within the tolerance")
    tolerance: float
    size: float = Field(description="the definition's size (bounding-box diagonal of its control points)")
    samples: int
    units: str = Field(description="the definition's model units; a STEP or IGES file's lengths as OCCT reads them")
    max: float = Field(description="the larger of the two directions' max")
    artifact_to_definition: DeviationFigures
    definition_to_artifact: DeviationFigures
    faces: list[CompareFaceFigures] = Field(
        description="per face of the definition (one, field surface, for a surface)"
    )
    deviation_map: CompareMap
    artifact: dict[str, Any] = Field(
        description="what the file holds: format, kind (brep or mesh); bodies, faces, source_types, converted_faces, "
        "approximated_faces, failed_faces, warnings, tolerance (B-rep); vertices, triangles (mesh)"
    )
    method: dict[str, str] = Field(description="how each direction was measured")
    uncertainty: dict[str, float] = Field(
        description="definition_spacing, artifact_spacing: the largest distance between neighbouring grid samples "
        "(a deviation narrower than this may fall between samples); definition_boundary_chord, "
        "artifact_boundary_chord: the chord error of the face boundaries used where a foot fell outside the loops"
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


class BatchItem(BaseModel):
    """One line of a ``POST /v1/batch`` body (JSON Lines)."""

    model_config = ConfigDict(extra="forbid")

    op: str = Field(
        description="a JSON geometry route's path after /v1/: evaluate, convert, crosscheck, export/step (iges, "
        "brep, stl, obj, glb, ply), operations/split, operations/elevate, operations/insert-knots, "
        "operations/extract-bezier, operations/analyze, operations/isocurve, operations/tspline-refine, "
        "operations/project"
    )
    body: dict[str, Any] = Field(description="that route's request body, exactly as it takes it")


class BatchResult(BaseModel):
    """One line of a ``POST /v1/batch`` answer (JSON Lines, in input order)."""

    index: int = Field(description="the item's position among the body's non-blank lines, from 0")
    op: str | None = Field(description="the item's op (null when the line had none)")
    status: int = Field(description="the status the single route answers: 200, or the problem's 4xx/5xx")
    body: dict[str, Any] = Field(
        description="the single route's JSON answer, or its problem+json; a file answer (exports) is "
        "{media_type, headers, content_base64}"
    )
