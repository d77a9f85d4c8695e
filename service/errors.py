"""The one table from domain errors to HTTP statuses, and the problem+json (RFC 9457) handlers."""

from __future__ import annotations

import logging
import uuid
from collections.abc import Sequence
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from surfbridge.converters.core.errors import InvalidInput, KernelError, OutOfDomain, SurfbridgeError, Unsupported
from surfbridge.schema import locate

from .pool import JobTimeout, PoolBusy, PoolClosed, WorkerCrashed

__all__ = [
    "STATUS",
    "PayloadTooLarge",
    "NotFound",
    "RequestInvalid",
    "BodyTimeout",
    "MAX_ERRORS",
    "problem",
    "install_handlers",
    "field_path",
]

#: validation errors listed in one answer; ``error_count`` gives the total.
MAX_ERRORS = 20

log = logging.getLogger("surfbridge")

PROBLEM_TYPE = "application/problem+json"


class PayloadTooLarge(SurfbridgeError):
    code = "payload_too_large"


class NotFound(SurfbridgeError):
    code = "not_found"


class BodyTimeout(SurfbridgeError):
    """The request body did not arrive within ``body_timeout`` seconds."""

    code = "body_timeout"


class RequestInvalid(InvalidInput):
    """A request body that fails its schema: the first error names the field; ``errors`` lists at most
    ``MAX_ERRORS`` of them and ``error_count`` counts them all."""

    code = "schema_invalid"

    def __init__(self, message: str, *, code: str | None = None, field: Sequence[str | int] = ()) -> None:
        super().__init__(message, code=code, field=field)
        self.errors: list[dict[str, Any]] = []
        self.error_count = 0

    def __reduce__(self) -> tuple[object, ...]:
        return (_rebuild_invalid, (self.message, self.code, self.field, self.errors, self.error_count))


def _rebuild_invalid(
    message: str, code: str, field: Sequence[str | int], errors: list[dict[str, Any]], count: int
) -> RequestInvalid:
    out = RequestInvalid(message, code=code, field=field)
    out.errors, out.error_count = errors, count
    return out


#: domain error class -> (HTTP status, title). Most specific class first.
STATUS: dict[type[SurfbridgeError], tuple[int, str]] = {
    JobTimeout: (504, "Job deadline exceeded"),
    BodyTimeout: (408, "Request body timeout"),
    PoolBusy: (503, "Service busy"),
    WorkerCrashed: (500, "Geometry worker crashed"),
    PoolClosed: (503, "Service unavailable"),
    OutOfDomain: (422, "Parameter outside the domain"),
    RequestInvalid: (422, "Invalid request"),
    InvalidInput: (422, "Invalid input"),
    PayloadTooLarge: (413, "Payload too large"),
    NotFound: (404, "Not found"),
    Unsupported: (501, "Not supported by this installation"),
    # OCCT refusing validated geometry (an invalid face, no triangulation ...): the input is degenerate
    # for the kernel, so the client gets a 422 naming the kernel's reason, never a 500
    KernelError: (422, "Geometry the kernel cannot process"),
    SurfbridgeError: (500, "Internal error"),
}


def field_path(parts: Sequence[str | int]) -> str:
    """('surface', 'poles', 2) -> 'surface.poles.2'."""
    return ".".join(str(p) for p in parts)


def _request_id(request: Request) -> str:
    rid = getattr(request.state, "request_id", None)
    return rid if isinstance(rid, str) else uuid.uuid4().hex


def problem(
    status: int,
    title: str,
    detail: str,
    code: str,
    field: str | None = None,
    request_id: str | None = None,
    errors: list[dict[str, Any]] | None = None,
    error_count: int | None = None,
    retry_after: int | None = None,
) -> JSONResponse:
    """The problem+json answer; ``errors`` is cut to ``MAX_ERRORS`` (``error_count`` gives the total)."""
    body: dict[str, Any] = {"type": "about:blank", "title": title, "status": status, "detail": detail, "code": code}
    if field is not None:
        body["field"] = field
    if errors:
        body["errors"] = errors[:MAX_ERRORS]
        body["error_count"] = max(len(errors), error_count or 0)
    if request_id:
        body["request_id"] = request_id
    headers = {"X-Request-ID": request_id} if request_id else {}
    if retry_after is not None:
        headers["Retry-After"] = str(retry_after)
    return JSONResponse(body, status_code=status, media_type=PROBLEM_TYPE, headers=headers or None)


def status_of(exc: SurfbridgeError) -> tuple[int, str]:
    for cls in type(exc).__mro__:
        if cls in STATUS:
            return STATUS[cls]
    return 500, "Internal error"  # pragma: no cover - SurfbridgeError is in the table


def _clean_loc(loc: Sequence[Any]) -> list[str | int]:
    """A request error's location as the client wrote the field: FastAPI's 'body' root dropped, then
    the same cleaning as the library's (``surfbridge.schema.locate``), so both name the same field."""
    parts = list(loc)
    if parts and parts[0] in ("body", "query", "path"):
        parts = parts[1:]
    return list(locate(parts))


def install_handlers(app: FastAPI) -> None:
    """Register the problem+json handlers: domain errors, request validation, HTTP errors, the rest."""

    @app.exception_handler(SurfbridgeError)
    async def _domain(request: Request, exc: SurfbridgeError) -> JSONResponse:
        status, title = status_of(exc)
        if status >= 500:
            log.error("request %s failed: %s", _request_id(request), exc, exc_info=exc)
        where = field_path(exc.field) or ("surface" if isinstance(exc, KernelError) else None)
        if isinstance(exc, RequestInvalid):
            errors = exc.errors or None
            return problem(status, title, exc.message, exc.code, where, _request_id(request), errors, exc.error_count)
        retry = exc.retry_after if isinstance(exc, PoolClosed) else None
        return problem(status, title, exc.message, exc.code, where, _request_id(request), retry_after=retry)

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError) -> JSONResponse:
        errors = []
        everything = exc.errors()
        for e in everything[:MAX_ERRORS]:
            loc = _clean_loc(e.get("loc", ()))
            if e.get("type") == "json_invalid":  # a byte offset, not a field: the body could not be parsed
                return problem(
                    422,
                    "Invalid request",
                    f"the request body could not be parsed at byte offset {loc[0] if loc else '?'} "
                    f"({e.get('msg', '')})",
                    "invalid_body",
                    "body",
                    _request_id(request),
                )
            errors.append(
                {"field": field_path(loc), "code": str(e.get("type", "invalid")), "message": e.get("msg", "")}
            )
        first = errors[0] if errors else {"field": None, "code": "invalid", "message": "invalid request"}
        detail = f"{first['field']}: {first['message']}" if first["field"] else str(first["message"])
        return problem(
            422,
            "Invalid request",
            detail,
            f"schema_{first['code']}",
            first["field"] or "body",
            _request_id(request),
            errors,
            len(everything),
        )

    @app.exception_handler(StarletteHTTPException)
    async def _http(request: Request, exc: StarletteHTTPException) -> JSONResponse:
        if exc.status_code == 400:  # FastAPI could not parse the body (not JSON, too deeply nested ...)
            return problem(
                422,
                "Invalid request",
                f"the request body could not be parsed ({exc.detail})",
                "invalid_body",
                "body",
                _request_id(request),
            )
        code = {404: "not_found", 405: "method_not_allowed", 413: "payload_too_large"}.get(
            exc.status_code, "http_error"
        )
        return problem(exc.status_code, str(exc.detail), str(exc.detail), code, None, _request_id(request))

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, exc: Exception) -> JSONResponse:
        rid = _request_id(request)
        log.error("request %s: unexpected %s", rid, type(exc).__name__, exc_info=exc)
        return problem(500, "Internal error", f"unexpected {type(exc).__name__}", "internal_error", None, rid)
