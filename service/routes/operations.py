"""``/v1/operations/*``: split, elevate, insert knots, extract Bézier patches, analyze, iso-curves, T-spline
refinement; each result is checked against the input and OCCT."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter
from fastapi.responses import JSONResponse, Response

from .. import engine
from ..arrow import arrow_content, arrow_responses
from ..errors import NotFound
from ..offload import JobRoute
from ..pool import Pool
from ..schemas import (
    AnalyzeRequest,
    AnalyzeResponse,
    ElevateRequest,
    ExtractBezierRequest,
    InsertKnotsRequest,
    IsocurveRequest,
    IsocurveResponse,
    OperationResponse,
    Problem,
    SplitRequest,
    TSplineRefineRequest,
    TSplineRefineResponse,
)
from ..settings import Settings
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)

#: the answers of an operation that returns nets: JSON, or Arrow (``service.arrow.route_answer``).
NET_RESPONSES = {
    **ERRORS,
    **arrow_responses("the nets as an Arrow IPC stream: one poles column of all patches, the rest in the metadata"),
}


def _operation(name: str, req: Any, pool: Pool, settings: Settings, exclude: frozenset[str] = frozenset()) -> Any:
    """Run operation ``name`` on ``req.surface``; the request's other fields (less ``exclude``) are its body."""
    body = req.model_dump(exclude={"surface", *exclude})
    return pool.run("operation", {"op": name, "surface": job_surface(req.surface), "body": body, "settings": settings})


@router.post("/v1/operations/split", tags=["operations"], responses=NET_RESPONSES)
def op_split(req: SplitRequest, s: SettingsDep, pool: PoolDep) -> OperationResponse:
    """Subdivide: a Bézier patch at (u, v) by de Casteljau (corrected SurfaceSplit), a B-spline by knot
    insertion. Checked against the input and OCCT's Segment."""
    return OperationResponse.model_validate(_operation("split", req, pool, s))


@router.post("/v1/operations/elevate", tags=["operations"], responses=NET_RESPONSES)
def op_elevate(req: ElevateRequest, s: SettingsDep, pool: PoolDep) -> OperationResponse:
    """Degree elevation, checked against the input and OCCT's IncreaseDegree."""
    return OperationResponse.model_validate(_operation("elevate", req, pool, s))


@router.post("/v1/operations/insert-knots", tags=["operations"], responses=NET_RESPONSES)
def op_insert(req: InsertKnotsRequest, s: SettingsDep, pool: PoolDep) -> OperationResponse:
    """Knot insertion / refinement (Boehm), checked against the input and OCCT's InsertUKnot/InsertVKnot."""
    return OperationResponse.model_validate(_operation("insert-knots", req, pool, s))


@router.post("/v1/operations/extract-bezier", tags=["operations"], responses=NET_RESPONSES)
def op_extract(req: ExtractBezierRequest, s: SettingsDep, pool: PoolDep) -> OperationResponse:
    """Bézier extraction: one patch per knot span, checked against the input and OCCT's Segment."""
    return OperationResponse.model_validate(_operation("extract-bezier", req, pool, s))


@router.post("/v1/operations/analyze", tags=["operations"], responses=ERRORS)
def op_analyze(req: AnalyzeRequest, s: SettingsDep, pool: PoolDep) -> AnalyzeResponse:
    """Corner twists, the normal surface as a Bézier net (7.2.5) checked against S_u x S_v, the convexity
    condition of Bézier nets (with a sampled check), and the convex hull property."""
    return AnalyzeResponse.model_validate(_operation("analyze", req, pool, s))


@router.post(
    "/v1/operations/isocurve",
    tags=["operations"],
    responses={
        **ERRORS,
        **arrow_responses("the curves' poles as an Arrow IPC stream (one poles column, the rest in the metadata)"),
        200: {
            "content": {"model/step": {}, "model/iges": {}, **arrow_content()},
            "description": "the report (JSON or, asked for, Arrow), or the curve file when format is step or iges",
        },
    },
    response_model=IsocurveResponse,
)
def op_isocurve(req: IsocurveRequest, s: SettingsDep, pool: PoolDep) -> Any:
    """The iso-parametric curve S(at, v) or S(u, at) of any kind as exact Bézier/B-spline curve(s) (the
    text's control curve), checked against the native evaluator and OCCT's UIso / VIso; with ``format``
    step or iges, the curve(s) as a file."""
    if req.format != "json":
        out = pool.run(
            "isocurve_file",
            {
                "surface": job_surface(req.surface),
                "direction": req.direction,
                "at": req.at,
                "format": req.format,
                "settings": s,
            },
        )
        headers = {"Content-Disposition": f'attachment; filename="{out.filename}"'}
        return Response(out.data, media_type=out.media_type, headers=headers)
    return IsocurveResponse.model_validate(_operation("isocurve", req, pool, s, exclude=frozenset({"format"})))


@router.post("/v1/operations/tspline-refine", tags=["operations"], responses=ERRORS)
def op_tspline_refine(req: TSplineRefineRequest, s: SettingsDep, pool: PoolDep) -> TSplineRefineResponse:
    """Local T-spline refinement (Sederberg 2004): insert control points, resolve violations; the surface
    is unchanged (the report gives the measured deviation)."""
    return TSplineRefineResponse.model_validate(_operation("tspline-refine", req, pool, s))


@router.post("/v1/operations/{op}", tags=["operations"], responses={404: {"model": Problem}}, include_in_schema=False)
def op_unknown(op: str) -> JSONResponse:
    raise NotFound(f"unknown operation {op!r}; available: {', '.join(sorted(engine.OPERATIONS))}", field=("op",))
