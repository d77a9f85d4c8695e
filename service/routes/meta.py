"""The service's own routes: liveness, readiness, metrics, versions and the built-in examples (the viewer is
``service.viewer``)."""

from __future__ import annotations

import platform
from importlib import metadata
from typing import Annotated, Any

import numpy as np
from fastapi import APIRouter, Path, Request
from fastapi.responses import JSONResponse, Response

import surfbridge
from surfbridge.converters.examples import EXAMPLES, example

from ..errors import NotFound
from ..metrics import CONTENT_TYPE, Metrics, ready
from ..pool import Pool
from ..schemas import ExampleInfo, Problem, VersionResponse

__all__ = ["router", "app_version"]

router = APIRouter()


def app_version() -> str:
    return surfbridge.__version__


@router.get("/healthz", tags=["meta"])
async def healthz() -> dict[str, str]:
    """Liveness: answered on the event loop, never waiting for a thread or a worker."""
    return {"status": "ok"}


@router.get(
    "/readyz",
    tags=["meta"],
    responses={
        200: {"description": "ready: the kernels are loaded and the worker pool is up"},
        503: {"description": "not ready yet (starting) or shutting down; retry"},
    },
)
async def readyz(request: Request) -> JSONResponse:
    """Readiness: 200 once the worker pool is up (the kernels compiled or loaded, every worker started), 503
    before and while shutting down. Answered on the event loop from the pool's state: it never waits."""
    if ready(request.app):
        return JSONResponse({"status": "ready"})
    return JSONResponse({"status": "starting"}, status_code=503, headers={"Retry-After": "1"})


@router.get(
    "/metrics",
    tags=["meta"],
    response_class=Response,
    responses={200: {"content": {"text/plain": {}}, "description": "Prometheus text exposition format"}},
)
async def metrics(request: Request) -> Response:
    """Prometheus metrics: requests by route template and status, latency histograms, problem answers by code,
    queue depth, workers (configured, idle, busy, ready) and pool jobs by outcome (done, timeout, crash,
    recycled, retried, refused_busy). Never waits for a worker."""
    registry: Metrics = request.app.state.metrics
    return Response(registry.exposition(), media_type=CONTENT_TYPE)


async def _occt_version(request: Request) -> str:
    """OCCT's version, asked of a worker once (cheap lane) and kept: the server process never loads OCP."""
    known = getattr(request.app.state, "occt_version", None)
    if isinstance(known, str):
        return known
    pool: Pool = request.app.state.pool
    found = str(await pool.arun("version", {}, cheap=True))
    request.app.state.occt_version = found
    return found


@router.get("/v1/version", tags=["meta"])
async def version(request: Request) -> VersionResponse:
    """surfbridge, OCCT, Python and numpy versions (OCCT's as a worker reports it)."""
    occt = await _occt_version(request)
    try:
        b3d: str | None = metadata.version("build123d")
    except metadata.PackageNotFoundError:  # pragma: no cover - build123d is a dependency
        b3d = None
    return VersionResponse(
        surfbridge=app_version(),
        occt=occt,
        python=platform.python_version(),
        numpy=np.__version__,
        build123d=b3d,
    )


@router.get("/v1/examples", tags=["examples"])
def examples() -> list[ExampleInfo]:
    """The built-in textbook examples."""
    return [ExampleInfo(name=n, description=EXAMPLES[n][0], kind=str(example(n)["kind"])) for n in sorted(EXAMPLES)]


@router.get("/v1/examples/{name}", tags=["examples"], responses={404: {"model": Problem}})
def example_surface(name: Annotated[str, Path(max_length=100)]) -> dict[str, Any]:
    """One built-in example as a surface object (ready for any POST endpoint's ``surface``)."""
    if name not in EXAMPLES:
        raise NotFound(f"unknown example {name!r}", field=("name",))
    return example(name)
