"""The FastAPI application: ``create_app(settings)`` wires the routers, middleware, error handlers and the pool."""

from __future__ import annotations

import asyncio
import json
import logging
import os
import time
import uuid
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI
from fastapi.middleware.cors import CORSMiddleware
from starlette.types import ASGIApp, Message, Receive, Scope, Send

import surfbridge.converters as converters

from . import jobs
from .errors import BodyTimeout, PayloadTooLarge, install_handlers, problem
from .logs import log_request
from .metrics import Metrics, record_request
from .pool import JOB_INFO, InlinePool, Pool, PoolConfig, WorkerPool
from .routes import ROUTERS
from .routes._common import app_settings
from .routes.exchange import run_upload_job
from .routes.meta import app_version
from .settings import Settings, get_settings, limits_summary
from .uploads import CrashMemory
from .viewer import mount_viewer

__all__ = ["create_app", "app_version", "make_pool", "run_upload_job", "serve", "worker_memory_limit_mb"]

log = logging.getLogger("surfbridge")

#: the share of the machine's memory all workers' address-space limits may add up to.
MEMORY_SHARE = 0.75


def _machine_memory_mb() -> float | None:
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")) / 2**20
    except (ValueError, OSError, AttributeError):  # pragma: no cover - not POSIX
        return None


def worker_memory_limit_mb(settings: Settings, machine_mb: float | None = None) -> float:
    """The workers' address-space limit: ``worker_memory_limit_mb``, lowered so that every worker's limit
    together (general and cheap lanes) stays within ``MEMORY_SHARE`` of the machine's memory."""
    machine = _machine_memory_mb() if machine_mb is None else machine_mb
    count = max(1, settings.workers) + max(0, settings.cheap_workers)
    if machine is None:
        return settings.worker_memory_limit_mb
    return min(settings.worker_memory_limit_mb, MEMORY_SHARE * machine / count)


def make_pool(settings: Settings) -> Pool:
    """The job runner the settings ask for (supervised processes, or inline when workers = 0), running
    ``service.jobs``. It never waits for a worker: the caller (the lifespan) binds its socket at once.

    With workers, the server process never compiles the kernels: the first general worker starts alone and
    compiles them into their cache in its warm-up (first run on a machine: 25-60 s) or loads them, and the
    other workers start once it is ready and load the cache (``PoolConfig.first_alone``). Until then
    ``/readyz`` answers 503 and jobs wait for a worker up to their deadline (``WorkerPool``'s *Bounded
    waits*), or up to ``first_start_wait`` while no worker has been ready yet. Inline (workers = 0), the
    kernels are compiled or loaded here, before the pool is answered.
    """
    if settings.workers <= 0:
        converters.warm()
        return InlinePool(jobs.run)
    config = PoolConfig(
        workers=settings.workers,
        job_timeout=settings.job_timeout,
        max_jobs=settings.max_jobs_per_worker,
        max_rss_mb=settings.max_worker_rss_mb,
        memory_limit_mb=worker_memory_limit_mb(settings),
        cheap_workers=settings.cheap_workers,
        max_queue=settings.max_queue,
        queue_timeout=settings.queue_timeout,
        startup_timeout=settings.startup_timeout,
        first_alone=True,
        first_start_wait=settings.first_start_wait,
    )
    return WorkerPool(jobs.run, config, jobs.warm_up)


class BodyLimit:
    """ASGI middleware: 413 problem+json for bodies over ``max_bytes`` (declared or streamed), 408 for a body
    that does not arrive within ``body_timeout`` seconds; a request id on every request and one structured
    log line per request (``service.logs``).

    It is also the last net: an exception no handler took is answered 500 problem+json here (or, when the
    answer had started, the answer is ended), so that it never reaches the server, which would reset the
    client's keep-alive connection.
    """

    def __init__(self, app: ASGIApp, max_bytes: int, body_timeout: float = 30.0) -> None:
        self.app = app
        self.max_bytes = max_bytes
        self.body_timeout = body_timeout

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
        started_answer = False
        finished_answer = False

        async def tagged(msg: Message) -> None:
            nonlocal seen_status, problem_code, problem_next, started_answer, finished_answer
            if msg["type"] == "http.response.body" and not msg.get("more_body", False):
                finished_answer = True
            if msg["type"] == "http.response.start":
                started_answer = True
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
            body_deadline = time.monotonic() + self.body_timeout

            async def counted() -> Message:
                nonlocal seen
                left = body_deadline - time.monotonic()
                try:
                    msg = await asyncio.wait_for(receive(), max(left, 0.001))
                except TimeoutError:
                    raise BodyTimeout(f"the request body did not arrive within {self.body_timeout:g} s") from None
                if msg["type"] == "http.request":
                    seen += len(msg.get("body", b""))
                    if seen > limit:
                        raise PayloadTooLarge(f"request body exceeds {limit} bytes")
                return msg

            try:
                await self.app(scope, counted, tagged)
            except Exception as exc:  # noqa: BLE001 - the last net: never let the server reset the connection
                log.error("request %s: unhandled %s", rid, type(exc).__name__, exc_info=exc)
                if not started_answer:
                    resp = problem(
                        500, "Internal error", f"unexpected {type(exc).__name__}", "internal_error", None, rid
                    )
                    await resp(scope, receive, tagged)
                elif not finished_answer:
                    await tagged({"type": "http.response.body", "body": b"", "more_body": False})
        finally:
            JOB_INFO.reset(token)
            record_request(scope, seen_status, started, problem_code)
            log_request(
                rid, str(scope.get("method", "")), str(scope.get("path", "")), seen_status, started, problem_code, info
            )

    async def _reject(self, scope: Scope, receive: Receive, send: Send, rid: str) -> None:
        resp = problem(
            413, "Payload too large", f"request body exceeds {self.max_bytes} bytes", "payload_too_large", None, rid
        )
        await resp(scope, receive, send)


@asynccontextmanager
async def _lifespan(app: FastAPI) -> AsyncIterator[None]:
    """Start the pool the app's settings ask for; close it on shutdown."""
    pool = make_pool(app.state.settings)
    app.state.pool = pool
    try:
        yield
    finally:
        pool.close()


def create_app(settings: Settings | None = None) -> FastAPI:
    """The surfbridge service: the routers of ``service.routes`` behind the body limit, with problem+json
    errors; the settings on ``app.state`` (the routes' ``get_settings``), the pool started by the lifespan."""
    settings = settings or get_settings()
    app = FastAPI(
        lifespan=_lifespan,
        title="surfbridge",
        # one schema per model (a model that import answers is what export takes, e.g. CadModel)
        separate_input_output_schemas=False,
        # /docs and /redoc from the package's own Swagger UI and ReDoc (mount_viewer -> mount_docs): no CDN
        docs_url=None,
        redoc_url=None,
        version=app_version(),
        description=(
            "Classical CAGD surface constructions evaluated natively (numpy), converted exactly to OCCT "
            "B-spline surfaces, cross-checked against OCCT, and exported as STEP, IGES, BREP, STL, OBJ, GLB "
            "or PLY; whole parts (models: bodies of trimmed faces) are imported and exported too. Errors are "
            "application/problem+json with a machine-readable `code` and the offending "
            "`field`.\n\n" + limits_summary(settings)
        ),
    )
    app.state.settings = settings
    app.state.metrics = Metrics(app)  # /metrics (service.metrics): this app's own registry
    app.state.crashed_files = CrashMemory()  # fingerprints of uploads that crashed the reader
    app.dependency_overrides[get_settings] = app_settings
    install_handlers(app)
    if settings.cors_origins:
        app.add_middleware(CORSMiddleware, allow_origins=list(settings.cors_origins), allow_methods=["*"])
    app.add_middleware(BodyLimit, max_bytes=settings.max_body_bytes, body_timeout=settings.body_timeout)
    for router in ROUTERS:
        app.include_router(router)
    mount_viewer(app)
    return app


def serve(app: FastAPI, host: str, port: int, log_level: str = "info") -> None:
    """Run ``app`` under uvicorn with the settings' header deadline (``header_timeout``: a connection whose
    request headers do not arrive in time is closed) and keep-alive timeout."""
    import uvicorn

    from .server import protocol_with_header_timeout

    settings: Settings = app.state.settings
    uvicorn.run(
        app,
        host=host,
        port=port,
        log_level=log_level,
        access_log=False,
        http=protocol_with_header_timeout(settings.header_timeout),
        timeout_keep_alive=5,
    )
