"""The FastAPI application: ``create_app(settings)`` and the v1 routes."""

from __future__ import annotations

import json
import logging
import platform
import time
import uuid
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from enum import Enum
from importlib import metadata
from typing import Annotated, Any

import numpy as np
from fastapi import Depends, FastAPI, Path, Query, Request
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import JSONResponse, Response
from pydantic import ValidationError
from starlette.types import ASGIApp, Message, Receive, Scope, Send

import surfbridge
import surfbridge.converters as converters
from surfbridge.converters.examples import EXAMPLES, example

from . import engine
from .errors import NotFound, PayloadTooLarge, install_handlers, problem
from .logs import log_request
from .pool import JOB_INFO, InlinePool, PoolConfig, WorkerCrashed, WorkerPool
from .schemas import (
    AnalyzeRequest,
    AnalyzeResponse,
    ConvertRequest,
    ConvertResponse,
    CrosscheckRequest,
    CrosscheckResponse,
    ElevateRequest,
    EvaluateRequest,
    EvaluateResponse,
    ExampleInfo,
    ExportRequest,
    ExtractBezierRequest,
    ImportResponse,
    InsertKnotsRequest,
    IsocurveRequest,
    IsocurveResponse,
    LatticeModel,
    OperationResponse,
    Problem,
    SplitRequest,
    TSplineRefineRequest,
    TSplineRefineResponse,
    VersionResponse,
)
from .settings import Settings, get_settings, limits_summary
from .uploads import UploadLimits, check_upload
from .viewer import mount_viewer

__all__ = ["create_app", "app_version"]

log = logging.getLogger("surfbridge")

ERRORS: dict[int | str, dict[str, Any]] = {
    422: {
        "model": Problem,
        "description": "invalid input, or geometry OCCT refuses (problem+json naming the field and the rule)",
    },
    413: {"model": Problem, "description": "request body over the size limit"},
    500: {"model": Problem, "description": "the geometry worker crashed (it was replaced)"},
    503: {"model": Problem, "description": "no worker available"},
    504: {"model": Problem, "description": "the job exceeded its deadline (the worker was replaced)"},
}

SettingsDep = Annotated[Settings, Depends(get_settings)]
#: the export formats as a path-parameter enum, made from the one table in ``engine``.
ExportFormat = Enum("ExportFormat", {k: k for k in engine.EXPORT_FORMATS}, type=str)  # type: ignore[misc]


def make_pool(settings: Settings) -> WorkerPool | InlinePool:
    """The job runner the settings ask for (supervised processes, or inline when workers = 0).

    The compiled evaluation kernels are compiled (first run on a machine, ~25 s) or loaded from their
    cache here, once, before any worker starts: the workers then load them from the cache.
    """
    converters.warm()
    if settings.workers <= 0:
        return InlinePool()
    return WorkerPool(
        PoolConfig(
            workers=settings.workers,
            job_timeout=settings.job_timeout,
            max_jobs=settings.max_jobs_per_worker,
            max_rss_mb=settings.max_worker_rss_mb,
            memory_limit_mb=settings.worker_memory_limit_mb,
        )
    )


def get_pool(request: Request) -> Any:
    return request.app.state.pool


PoolDep = Annotated[Any, Depends(get_pool)]


def _spec(model: Any) -> dict[str, Any]:
    """A validated surface model as the plain dict the geometry layer builds from."""
    return dict(model.model_dump(exclude_none=True))


def app_version() -> str:
    return surfbridge.__version__


class BodyLimit:
    """ASGI middleware: 413 problem+json for bodies over ``max_bytes`` (declared or streamed); a request id
    on every request and one structured log line per request (``service.logs``)."""

    def __init__(self, app: ASGIApp, max_bytes: int) -> None:
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.monotonic()
        rid = uuid.uuid4().hex
        scope.setdefault("state", {})["request_id"] = rid
        info: dict[str, Any] = {}
        token = JOB_INFO.set(info)
        seen_status = 500
        problem_code: str | None = None
        problem_next = False

        async def tagged(msg: Message) -> None:
            nonlocal seen_status, problem_code, problem_next
            if msg["type"] == "http.response.start":
                seen_status = int(msg["status"])
                headers = list(msg.get("headers") or [])
                problem_next = any(k.lower() == b"content-type" and b"problem+json" in v for k, v in headers)
                if not any(k.lower() == b"x-request-id" for k, _ in headers):
                    headers.append((b"x-request-id", rid.encode()))
                msg["headers"] = headers
            elif msg["type"] == "http.response.body" and problem_next and problem_code is None:
                try:
                    problem_code = str(json.loads(msg.get("body", b"") or b"{}").get("code"))
                except (ValueError, AttributeError):
                    problem_code = "unknown"
            await send(msg)

        try:
            headers = dict(scope.get("headers") or [])
            declared = headers.get(b"content-length")
            if declared is not None and declared.isdigit() and int(declared) > self.max_bytes:
                await self._reject(scope, receive, tagged, rid)
                return
            seen = 0
            limit = self.max_bytes

            async def counted() -> Message:
                nonlocal seen
                msg = await receive()
                if msg["type"] == "http.request":
                    seen += len(msg.get("body", b""))
                    if seen > limit:
                        raise PayloadTooLarge(f"request body exceeds {limit} bytes")
                return msg

            await self.app(scope, counted, tagged)
        finally:
            JOB_INFO.reset(token)
            log_request(
                rid, str(scope.get("method", "")), str(scope.get("path", "")), seen_status, started, problem_code, info
            )

    async def _reject(self, scope: Scope, receive: Receive, send: Send, rid: str) -> None:
        resp = problem(
            413, "Payload too large", f"request body exceeds {self.max_bytes} bytes", "payload_too_large", None, rid
        )
        await resp(scope, receive, send)


def _upload_limits(settings: Settings) -> UploadLimits:
    return UploadLimits(settings.max_step_entities, settings.max_step_depth, settings.max_iges_entities)


def run_upload_job(pool: Any, name: str, kwargs: dict[str, Any]) -> Any:
    """Run a job reading a user's file: a kernel fault of the worker while it reads the file answers 422
    ``unreadable_file`` naming ``file`` (the file is what crashed the reader); any other crash stays 500."""
    try:
        return pool.run(name, kwargs)
    except WorkerCrashed as exc:
        if not exc.kernel_fault:
            raise
        raise converters.InvalidInput(
            f"the file crashed the reader (worker exit code {exc.exitcode}); it passed the layout checks but "
            "cannot be read",
            code="unreadable_file",
            field=("file",),
        ) from exc


def _fast_json(payload: dict[str, Any], status: int = 200) -> Response:
    """Serialize numpy-heavy payloads without FastAPI's per-element encoder."""

    def conv(o: Any) -> Any:
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, np.generic):
            return o.item()
        raise TypeError(type(o).__name__)

    return Response(
        json.dumps(payload, default=conv, allow_nan=False), status_code=status, media_type="application/json"
    )


def create_app(settings: Settings | None = None) -> FastAPI:
    """The surfbridge service."""
    settings = settings or get_settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        pool = make_pool(settings)
        app.state.pool = pool
        try:
            yield
        finally:
            pool.close()

    app = FastAPI(
        lifespan=lifespan,
        title="surfbridge",
        version=app_version(),
        description=(
            "Classical CAGD surface constructions evaluated natively (numpy), converted exactly to OCCT "
            "B-spline surfaces, cross-checked against OCCT, and exported as STEP, IGES, BREP, STL, OBJ, GLB "
            "or PLY. Errors are application/problem+json with a machine-readable `code` and the offending "
            "`field`.\n\n" + limits_summary(settings)
        ),
    )
    app.dependency_overrides[get_settings] = lambda: settings
    install_handlers(app)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=list(settings.cors_origins), allow_methods=["*"])
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes)

    @app.get("/healthz", tags=["meta"])
    def healthz() -> dict[str, str]:
        """Liveness."""
        return {"status": "ok"}

    @app.get("/v1/version", tags=["meta"])
    def version() -> VersionResponse:
        """surfbridge, OCCT, Python and numpy versions."""
        from surfbridge.converters import occt

        try:
            b3d: str | None = metadata.version("build123d")
        except metadata.PackageNotFoundError:  # pragma: no cover - build123d is a dependency
            b3d = None
        return VersionResponse(
            surfbridge=app_version(),
            occt=occt.occt_version(),
            python=platform.python_version(),
            numpy=np.__version__,
            build123d=b3d,
        )

    @app.get("/v1/examples", tags=["examples"])
    def examples() -> list[ExampleInfo]:
        """The built-in textbook examples."""
        return [ExampleInfo(name=n, description=EXAMPLES[n][0], kind=str(example(n)["kind"])) for n in sorted(EXAMPLES)]

    @app.get("/v1/examples/{name}", tags=["examples"], responses={404: {"model": Problem}})
    def example_surface(name: Annotated[str, Path(max_length=100)]) -> dict[str, Any]:
        """One built-in example as a surface object (ready for any POST endpoint's ``surface``)."""
        if name not in EXAMPLES:
            raise NotFound(f"unknown example {name!r}", field=("name",))
        return example(name)

    @app.post("/v1/evaluate", tags=["geometry"], responses=ERRORS, response_model=EvaluateResponse)
    def evaluate(req: EvaluateRequest, s: SettingsDep, pool: PoolDep) -> Response:
        """Points, derivatives up to order 2 and unit normals, vectorized: by the construction's own evaluator
        or, by default where exact, by the compiled B-spline evaluator on its converted patches (``evaluator``)."""
        out = pool.run(
            "evaluate",
            {
                "surface": _spec(req.surface),
                "settings": s,
                "params": req.params,
                "grid": req.grid.model_dump() if req.grid else None,
                "derivatives": req.derivatives,
                "normals": req.normals,
                "clamp": req.clamp,
                "evaluator": req.evaluator,
            },
        )
        return _fast_json(out)

    @app.post("/v1/convert", tags=["geometry"], responses=ERRORS)
    def convert(req: ConvertRequest, pool: PoolDep) -> ConvertResponse:
        """The exact B-spline patches OCCT receives."""
        out = pool.run("convert", {"surface": _spec(req.surface), "settings": settings})
        return ConvertResponse.model_validate(out)

    @app.post("/v1/crosscheck", tags=["geometry"], responses=ERRORS)
    def crosscheck(req: CrosscheckRequest, pool: PoolDep) -> CrosscheckResponse:
        """Native evaluator vs OCCT on a sample grid (+ operations, + optional STEP round trip)."""
        report = pool.run(
            "crosscheck",
            {
                "surface": _spec(req.surface),
                "samples": req.samples,
                "tolerance": req.tolerance,
                "step_roundtrip": req.step_roundtrip,
                "operations": req.operations,
                "deviation_map": req.deviation_map,
                "settings": settings,
            },
        )
        return CrosscheckResponse.model_validate(report)

    @app.post(
        "/v1/export/{format}",
        tags=["exchange"],
        responses={
            **ERRORS,
            200: {"content": {m: {} for m, _, _ in engine.EXPORT_FORMATS.values()}, "description": "the file"},
        },
        response_class=Response,
    )
    def export(
        req: ExportRequest,
        s: SettingsDep,
        pool: PoolDep,
        format: Annotated[ExportFormat, Path(description="step, iges, brep, stl, obj, glb or ply")],
    ) -> Response:
        """The surface as a file. Headers: X-Surfbridge-Max-Deviation (cross-check), X-Surfbridge-Exact,
        X-Surfbridge-Triangles (meshes)."""
        fmt = str(format.value)
        out = pool.run(
            "export",
            {
                "surface": _spec(req.surface),
                "format": fmt,
                "settings": s,
                "mesh": req.mesh.model_dump() if req.mesh else None,
                "solid": req.solid,
                "schema": req.schema_,
                "run_check": req.crosscheck,
            },
        )
        headers = {"Content-Disposition": f'attachment; filename="{out.filename}"', **out.headers}
        return Response(out.data, media_type=out.media_type, headers=headers)

    @app.post(
        "/v1/import",
        tags=["exchange"],
        responses=ERRORS,
        openapi_extra={
            "requestBody": {
                "required": True,
                "content": {
                    "application/octet-stream": {"schema": {"type": "string", "format": "binary"}},
                    "model/step": {"schema": {"type": "string", "format": "binary"}},
                    "model/iges": {"schema": {"type": "string", "format": "binary"}},
                    "multipart/form-data": {
                        "schema": {
                            "type": "object",
                            "properties": {"file": {"type": "string", "format": "binary"}},
                            "required": ["file"],
                        }
                    },
                },
            }
        },
    )
    async def import_(
        request: Request,
        format: Annotated[str | None, Query(pattern="^(step|iges)$", description="default: detected")] = None,
    ) -> ImportResponse:
        """A STEP or IGES file (raw body or multipart field ``file``) -> every face as B-spline JSON."""
        ctype = request.headers.get("content-type", "")
        if ctype.startswith("multipart/form-data"):
            async with request.form(max_files=1, max_fields=10) as form:
                upload = form.get("file")
                if upload is None or isinstance(upload, str):
                    raise converters.InvalidInput(
                        "multipart body needs a file field 'file'", code="missing_field", field=("file",)
                    )
                data = await upload.read()
        else:
            data = await request.body()
        from starlette.concurrency import run_in_threadpool

        fmt = await run_in_threadpool(check_upload, data, format, _upload_limits(settings))
        pool = request.app.state.pool
        result = await run_in_threadpool(run_upload_job, pool, "import", {"data": data, "format": fmt})
        return ImportResponse.model_validate(result)

    @app.post(
        "/v1/ffd/mesh",
        tags=["exchange"],
        responses={
            **ERRORS,
            200: {"content": {m: {} for m in engine.MESH_FORMATS.values()}, "description": "the mesh"},
        },
        response_class=Response,
        openapi_extra={
            "requestBody": {
                "required": True,
                "content": {
                    "multipart/form-data": {
                        "schema": {
                            "type": "object",
                            "properties": {
                                "file": {"type": "string", "format": "binary", "description": "STL, OBJ or PLY"},
                                "lattice": {
                                    "type": "string",
                                    "description": "the lattice object (LatticeModel) as JSON",
                                },
                            },
                            "required": ["file", "lattice"],
                        }
                    }
                },
            }
        },
    )
    async def ffd_mesh(
        request: Request,
        format: Annotated[
            str | None, Query(pattern="^(stl|obj|ply)$", description="default: the file name's extension")
        ] = None,
    ) -> Response:
        """Free-form deformation of an uploaded mesh (multipart: ``file`` + ``lattice`` JSON): the same mesh
        format back, every vertex moved by the trivariate (or planar) Bézier lattice."""
        ctype = request.headers.get("content-type", "")
        if not ctype.startswith("multipart/form-data"):
            raise converters.InvalidInput(
                "send multipart/form-data with 'file' and 'lattice'", code="bad_request", field=("file",)
            )
        async with request.form(max_files=1, max_fields=10) as form:
            upload, lattice_text = form.get("file"), form.get("lattice")
            if upload is None or isinstance(upload, str):
                raise converters.InvalidInput(
                    "multipart field 'file' is required", code="missing_field", field=("file",)
                )
            if not isinstance(lattice_text, str):
                raise converters.InvalidInput(
                    "multipart field 'lattice' (JSON) is required", code="missing_field", field=("lattice",)
                )
            data = await upload.read()
            name = upload.filename or ""
        fmt = format or (name.rsplit(".", 1)[-1].lower() if "." in name else "")
        try:
            lattice = LatticeModel.model_validate_json(lattice_text).model_dump(exclude_none=True)
        except ValidationError as exc:
            first = exc.errors()[0]
            loc = ("lattice", *(p for p in first["loc"]))
            raise converters.InvalidInput(first["msg"], code=f"schema_{first['type']}", field=loc) from None
        from starlette.concurrency import run_in_threadpool

        pool = request.app.state.pool
        out = await run_in_threadpool(
            run_upload_job, pool, "ffd_mesh", {"data": data, "format": fmt, "lattice": lattice, "settings": settings}
        )
        headers = {"Content-Disposition": f'attachment; filename="{out.filename}"', **out.headers}
        return Response(out.data, media_type=out.media_type, headers=headers)

    def _op(name: str, req: Any, pool: Any) -> OperationResponse:
        body = req.model_dump(exclude={"surface"})
        out = pool.run("operation", {"op": name, "surface": _spec(req.surface), "body": body, "settings": settings})
        return OperationResponse.model_validate(out)

    @app.post("/v1/operations/split", tags=["operations"], responses=ERRORS)
    def op_split(req: SplitRequest, pool: PoolDep) -> OperationResponse:
        """Subdivide: a Bézier patch at (u, v) by de Casteljau (corrected SurfaceSplit), a B-spline by knot
        insertion. Checked against the input and OCCT's Segment."""
        return _op("split", req, pool)

    @app.post("/v1/operations/elevate", tags=["operations"], responses=ERRORS)
    def op_elevate(req: ElevateRequest, pool: PoolDep) -> OperationResponse:
        """Degree elevation, checked against the input and OCCT's IncreaseDegree."""
        return _op("elevate", req, pool)

    @app.post("/v1/operations/insert-knots", tags=["operations"], responses=ERRORS)
    def op_insert(req: InsertKnotsRequest, pool: PoolDep) -> OperationResponse:
        """Knot insertion / refinement (Boehm), checked against the input and OCCT's InsertUKnot/InsertVKnot."""
        return _op("insert-knots", req, pool)

    @app.post("/v1/operations/extract-bezier", tags=["operations"], responses=ERRORS)
    def op_extract(req: ExtractBezierRequest, pool: PoolDep) -> OperationResponse:
        """Bézier extraction: one patch per knot span, checked against the input and OCCT's Segment."""
        return _op("extract-bezier", req, pool)

    @app.post("/v1/operations/analyze", tags=["operations"], responses=ERRORS)
    def op_analyze(req: AnalyzeRequest, pool: PoolDep) -> AnalyzeResponse:
        """Corner twists, the normal surface as a Bézier net (7.2.5) checked against S_u x S_v, the convexity
        condition of Bézier nets (with a sampled check), and the convex hull property."""
        body = req.model_dump(exclude={"surface"})
        out = pool.run(
            "operation", {"op": "analyze", "surface": _spec(req.surface), "body": body, "settings": settings}
        )
        return AnalyzeResponse.model_validate(out)

    @app.post(
        "/v1/operations/isocurve",
        tags=["operations"],
        responses={
            **ERRORS,
            200: {
                "content": {"model/step": {}, "model/iges": {}},
                "description": "the report (JSON), or the curve file when format is step or iges",
            },
        },
        response_model=IsocurveResponse,
    )
    def op_isocurve(req: IsocurveRequest, pool: PoolDep) -> Any:
        """The iso-parametric curve S(at, v) or S(u, at) of any kind as exact Bézier/B-spline curve(s) (the
        text's control curve), checked against the native evaluator and OCCT's UIso / VIso; with ``format``
        step or iges, the curve(s) as a file."""
        if req.format != "json":
            out = pool.run(
                "isocurve_file",
                {
                    "surface": _spec(req.surface),
                    "direction": req.direction,
                    "at": req.at,
                    "format": req.format,
                    "settings": settings,
                },
            )
            headers = {"Content-Disposition": f'attachment; filename="{out.filename}"'}
            return Response(out.data, media_type=out.media_type, headers=headers)
        body = req.model_dump(exclude={"surface", "format"})
        out = pool.run(
            "operation", {"op": "isocurve", "surface": _spec(req.surface), "body": body, "settings": settings}
        )
        return IsocurveResponse.model_validate(out)

    @app.post("/v1/operations/tspline-refine", tags=["operations"], responses=ERRORS)
    def op_tspline_refine(req: TSplineRefineRequest, pool: PoolDep) -> TSplineRefineResponse:
        """Local T-spline refinement (Sederberg 2004): insert control points, resolve violations; the surface
        is unchanged (the report gives the measured deviation)."""
        body = req.model_dump(exclude={"surface"})
        out = pool.run(
            "operation", {"op": "tspline-refine", "surface": _spec(req.surface), "body": body, "settings": settings}
        )
        return TSplineRefineResponse.model_validate(out)

    @app.post("/v1/operations/{op}", tags=["operations"], responses={404: {"model": Problem}}, include_in_schema=False)
    def op_unknown(op: str) -> JSONResponse:
        raise NotFound(f"unknown operation {op!r}; available: {', '.join(sorted(engine.OPERATIONS))}", field=("op",))

    mount_viewer(app)
    return app
