"""``/v1/convert`` and ``/v1/crosscheck``: the exact B-spline patches OCCT receives, and the check against OCCT."""

from __future__ import annotations

from fastapi import APIRouter

from ..offload import JobRoute
from ..schemas import ConvertRequest, ConvertResponse, CrosscheckRequest, CrosscheckResponse
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)


@router.post("/v1/convert", tags=["geometry"], responses=ERRORS)
def convert(req: ConvertRequest, s: SettingsDep, pool: PoolDep) -> ConvertResponse:
    """The exact B-spline patches OCCT receives."""
    out = pool.run("convert", {"surface": job_surface(req.surface), "settings": s})
    return ConvertResponse.model_validate(out)


@router.post("/v1/crosscheck", tags=["geometry"], responses=ERRORS)
def crosscheck(req: CrosscheckRequest, s: SettingsDep, pool: PoolDep) -> CrosscheckResponse:
    """Native evaluator vs OCCT on a sample grid (+ operations, + optional STEP round trip)."""
    report = pool.run(
        "crosscheck",
        {
            "surface": job_surface(req.surface),
            "samples": req.samples,
            "tolerance": req.tolerance,
            "step_roundtrip": req.step_roundtrip,
            "operations": req.operations,
            "deviation_map": req.deviation_map,
            "settings": s,
        },
    )
    return CrosscheckResponse.model_validate(report)
