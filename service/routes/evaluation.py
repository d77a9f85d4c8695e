"""``/v1/evaluate``: points, derivatives and normals of a surface, answered without FastAPI's per-element encoder."""

from __future__ import annotations

import json
from typing import Any

import numpy as np
from fastapi import APIRouter
from fastapi.responses import Response

from surfbridge.converters.core.errors import KernelError

from ..offload import JobRoute
from ..schemas import EvaluateRequest, EvaluateResponse
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)


def _fast_json(payload: dict[str, Any], status: int = 200) -> Response:
    """Serialize numpy-heavy payloads without FastAPI's per-element encoder."""

    def conv(o: Any) -> Any:
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, np.generic):
            return o.item()
        raise TypeError(type(o).__name__)

    try:
        text = json.dumps(payload, default=conv, allow_nan=False)
    except ValueError as exc:  # a non-finite number: never handed to the client (nor a 500)
        raise KernelError(
            "the evaluation gave non-finite numbers (the surface's values overflow); scale the surface down",
            code="non_finite_result",
            field=("surface",),
        ) from exc
    return Response(text, status_code=status, media_type="application/json")


@router.post("/v1/evaluate", tags=["geometry"], responses=ERRORS, response_model=EvaluateResponse)
def evaluate(req: EvaluateRequest, s: SettingsDep, pool: PoolDep) -> Response:
    """Points, derivatives up to order 3, unit normals and curvatures, vectorized: by the construction's own
    evaluator or, by default where exact, by the compiled B-spline evaluator on its converted patches
    (``evaluator``)."""
    out = pool.run(
        "evaluate",
        {
            "surface": job_surface(req.surface),
            "settings": s,
            "params": req.params,
            "grid": req.grid.model_dump() if req.grid else None,
            "derivatives": req.derivatives,
            "normals": req.normals,
            "curvature": req.curvature,
            "clamp": req.clamp,
            "evaluator": req.evaluator,
        },
    )
    return _fast_json(out)
