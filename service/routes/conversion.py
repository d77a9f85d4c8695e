"""``/v1/convert`` and ``/v1/crosscheck``: the exact B-spline patches OCCT receives, and the check against OCCT."""

from __future__ import annotations

from fastapi import APIRouter

from surfbridge.converters.core.errors import InvalidInput

from ..arrow import arrow_responses
from ..offload import JobRoute
from ..schemas import ConvertRequest, ConvertResponse, CrosscheckRequest, CrosscheckResponse, ModelCrosscheckResponse
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)


@router.post("/v1/convert", tags=["geometry"], responses=ERRORS)
def convert(req: ConvertRequest, s: SettingsDep, pool: PoolDep) -> ConvertResponse:
    """The exact B-spline patches OCCT receives."""
    out = pool.run("convert", {"surface": job_surface(req.surface), "settings": s})
    return ConvertResponse.model_validate(out)


@router.post(
    "/v1/crosscheck",
    tags=["geometry"],
    responses={**ERRORS, **arrow_responses("the report as an Arrow IPC stream: the deviation map's columns")},
)
def crosscheck(req: CrosscheckRequest, s: SettingsDep, pool: PoolDep) -> CrosscheckResponse | ModelCrosscheckResponse:
    """Native evaluator vs OCCT on a sample grid (+ operations, + optional STEP round trip); for a model,
    every face inside its loops and every body's sewing, validity, area and volume."""
    if (req.surface is None) == (req.model is None):
        raise InvalidInput("give exactly one of surface and model", code="surface_or_model", field=("surface",))
    if req.model is not None:
        out = pool.run(
            "crosscheck_model",
            {"model": req.model, "samples": req.samples, "tolerance": req.tolerance, "settings": s},
        )
        return ModelCrosscheckResponse.model_validate(out)
    assert req.surface is not None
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
