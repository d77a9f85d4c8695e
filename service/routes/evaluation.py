"""``/v1/evaluate``: points, derivatives and normals of a surface, answered without FastAPI's per-element encoder."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from ..arrow import ARROW_STREAM, EdgeDep, arrow_request_body, arrow_responses
from ..offload import JobRoute
from ..schemas import EvaluateRequest, EvaluateResponse
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router", "EVALUATE_COLUMNS"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)


#: the columns of an evaluation's Arrow answer (those the answer has), in this order.
EVALUATE_COLUMNS = (
    "params",
    "points",
    "du",
    "dv",
    "duu",
    "duv",
    "dvv",
    "normals",
    "duuu",
    "duuv",
    "duvv",
    "dvvv",
    *(f"curvature.{k}" for k in ("gaussian", "mean", "k1", "k2", "dir1", "dir2", "status", "reason")),
)


@router.post(
    "/v1/evaluate",
    tags=["geometry"],
    responses={**ERRORS, **arrow_responses("the points as an Arrow IPC stream (Accept: " + ARROW_STREAM + ")")},
    response_model=EvaluateResponse,
    openapi_extra=arrow_request_body(),
)
def evaluate(req: EvaluateRequest, s: SettingsDep, pool: PoolDep, edge: EdgeDep) -> Any:
    """Points, derivatives up to order 3, unit normals and curvatures, vectorized: by the construction's own
    evaluator or, by default where exact, by the compiled B-spline evaluator on its converted patches
    (``evaluator``).

    Answers JSON, or an Arrow IPC stream with ``Accept: application/vnd.apache.arrow.stream`` (one record
    batch; a column per array, the other fields as JSON in the schema metadata under ``surfbridge``).
    Scattered params may come in Arrow too: an Arrow stream body with the request's JSON in its schema
    metadata under ``surfbridge.request``, or a multipart body with ``request`` and ``params`` parts."""
    params = edge.params if edge.params is not None else req.params
    out = pool.run(
        "evaluate",
        {
            "surface": job_surface(req.surface),
            "settings": s,
            "params": params,
            "grid": req.grid.model_dump() if req.grid else None,
            "derivatives": req.derivatives,
            "normals": req.normals,
            "curvature": req.curvature,
            "clamp": req.clamp,
            "evaluator": req.evaluator,
            "arrow": edge.arrow,
            "include_params": req.include_params,
        },
    )
    return edge.answer(out, EVALUATE_COLUMNS)
