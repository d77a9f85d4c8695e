"""``/v1/operations/project``: global closest points on a surface of any kind."""

from __future__ import annotations

from fastapi import APIRouter

from ..arrow import arrow_responses
from ..offload import JobRoute
from ..schemas import ProjectRequest, ProjectResponse
from ._common import ERRORS, PoolDep, SettingsDep, job_surface

__all__ = ["router"]

router = APIRouter(route_class=JobRoute)  # JSON routes run in a worker (service.offload)


@router.post(
    "/v1/operations/project",
    tags=["operations"],
    responses={**ERRORS, **arrow_responses("params, points and distances as an Arrow IPC stream")},
)
def op_project(req: ProjectRequest, s: SettingsDep, pool: PoolDep) -> ProjectResponse:
    """Foot parameters, foot points and distances of points projected onto the surface: the global minimum
    (Bézier-hull bounds on the exact pieces prune, projected Newton finishes, domain boundaries included)."""
    out = pool.run("project", {"surface": job_surface(req.surface), "points": req.points, "settings": s})
    return ProjectResponse.model_validate(out)
