"""JSON geometry routes served in a worker: the body is validated, the route run and its answer encoded there.

The server process of a JSON geometry route (a sync ``POST`` endpoint with a pydantic body) only reads
the body's bytes and relays the bytes a worker answers: validating a large body (10^6 parameter pairs:
seconds of CPU with the GIL held), running the route and serializing its answer (millions of floats)
all happen in the worker, so the event loop never waits for them and ``/healthz`` answers at once.

The routers' ``route_class`` (``JobRoute``) gives every such route this handler; the endpoint functions are
unchanged and run in the worker with an ``InlinePool`` (the job runs right there). With ``workers = 0``
the same code runs in a thread of the server process. Errors keep the HTTP contract: a body that fails
validation answers 422 problem+json with the first ``MAX_ERRORS`` errors and their total count.

A request is *cheap* (the pool's cheap lane) when its body is small and its route's work is bounded by a
small number the body states (``cheap_request``).
"""

from __future__ import annotations

import contextlib
import inspect
import json
import mmap
import os
import re
from collections.abc import Callable, Coroutine, Iterator
from typing import Annotated, Any, get_args, get_origin, get_type_hints

from fastapi import Request
from fastapi.datastructures import DefaultPlaceholder
from fastapi.responses import JSONResponse, Response, StreamingResponse
from fastapi.routing import APIRoute
from pydantic import BaseModel, TypeAdapter, ValidationError
from pydantic_core import from_json

from . import arrow
from .arrow import AnswerFile, Edge, Encoded
from .errors import MAX_ERRORS, RequestInvalid, problem
from .pool import JOB_INFO, Pool
from .schemas import Problem
from .settings import Settings

__all__ = ["JobRoute", "NOT_ACCEPTABLE", "serve", "cheap_request", "route_key", "MAX_ERRORS", "CHEAP_BODY_BYTES"]

#: bodies up to this size may be cheap.
CHEAP_BODY_BYTES = 64 * 1024
#: points (params or grid) of a cheap evaluation.
CHEAP_EVAL_POINTS = 20_000
#: routes whose work is bounded by the body's own size (no mesh, no OCCT check grid).
_CHEAP_PATHS = frozenset(
    {
        "/v1/convert",
        "/v1/operations/split",
        "/v1/operations/elevate",
        "/v1/operations/insert-knots",
        "/v1/operations/extract-bezier",
    }
)


def route_key(route: APIRoute) -> str:
    """``"POST /v1/evaluate"``: how the server names a route to the worker."""
    return f"{','.join(sorted(route.methods or ()))} {route.path_format}"


def _base(annotation: Any) -> Any:
    return get_args(annotation)[0] if get_origin(annotation) is Annotated else annotation


def _body_param(route: APIRoute) -> tuple[str, type[BaseModel]] | None:
    hints = get_type_hints(route.endpoint, include_extras=True)
    for name in inspect.signature(route.endpoint).parameters:
        base = _base(hints.get(name))
        if isinstance(base, type) and issubclass(base, BaseModel):
            return name, base
    return None


def _offloadable_endpoint(endpoint: Callable[..., Any], methods: Any) -> bool:
    if set(methods or ()) != {"POST"} or inspect.iscoroutinefunction(endpoint):
        return False
    hints = get_type_hints(endpoint, include_extras=True)
    bases = {_base(hints.get(n)) for n in inspect.signature(endpoint).parameters}
    return Pool in bases and any(isinstance(b, type) and issubclass(b, BaseModel) for b in bases)


def _offloadable(route: APIRoute) -> bool:
    return _offloadable_endpoint(route.endpoint, route.methods) and _body_param(route) is not None


def cheap_request(path: str, body: bytes) -> bool:
    """True when a request's work is bounded by small numbers: a small body on a route that does no
    meshing and no OCCT check grid, or an evaluation of at most ``CHEAP_EVAL_POINTS`` points."""
    if len(body) > CHEAP_BODY_BYTES:
        return False
    if path in _CHEAP_PATHS:
        return True
    if path != "/v1/evaluate":
        return False
    try:
        spec = json.loads(body)
    except ValueError:
        return True  # refused at once by validation
    if not isinstance(spec, dict):
        return True
    grid, params = spec.get("grid"), spec.get("params")
    if isinstance(grid, dict):
        nu, nv = grid.get("nu"), grid.get("nv")
        return isinstance(nu, int) and isinstance(nv, int) and nu * nv <= CHEAP_EVAL_POINTS
    return not isinstance(params, list) or len(params) <= CHEAP_EVAL_POINTS


_LINE_COLUMN = re.compile(r"line (\d+) column (\d+)")


def _byte_offset(body: bytes, message: str) -> int | None:
    m = _LINE_COLUMN.search(message)
    if m is None:
        return None
    line, column = int(m.group(1)), int(m.group(2))
    lines = body.split(b"\n", line - 1)
    return sum(len(x) + 1 for x in lines[: line - 1]) + column - 1


def _parse_error(exc: ValidationError, body: bytes) -> RequestInvalid | None:
    """The body is not JSON (or is empty): 422 naming ``body`` with the byte offset in the detail."""
    first = exc.errors(include_url=False, include_input=False)[0]
    if first.get("type") != "json_invalid":
        return None
    if not body.strip():
        return RequestInvalid("the request body is required (a JSON object)", code="schema_missing", field=("body",))
    msg = str(first.get("msg", ""))
    offset = _byte_offset(body, msg)
    where = f" at byte offset {offset}" if offset is not None else ""
    return RequestInvalid(f"the request body could not be parsed{where} ({msg})", code="invalid_body", field=("body",))


#: bodies up to this size get their validation errors in the library's terms (``_as_library``).
_LIBRARY_ERRORS_BYTES = 256 * 1024


def _as_library(base: type[BaseModel], body: bytes, exc: ValidationError) -> ValidationError:
    """The errors of a body that is JSON but invalid, as the library reports them (``surfbridge.build`` and
    the CLI validate Python objects, ``from_attributes`` as FastAPI does): JSON-mode validation names some
    type errors differently (``dict_type`` for ``model_attributes_type``). Only on the error path, and only
    for bodies up to ``_LIBRARY_ERRORS_BYTES``: re-reading a large body (10⁶ parameter pairs: about 1.5 s)
    would cost more than the refusal is allowed to (F1); those keep the JSON-mode errors."""
    if len(body) > _LIBRARY_ERRORS_BYTES:
        return exc
    try:
        base.model_validate(from_json(body), from_attributes=True)
    except ValidationError as again:
        return again
    except (ValueError, RecursionError):  # pragma: no cover - the JSON parsed once already
        return exc
    return exc  # pragma: no cover - the two modes disagree on validity: keep the JSON-mode errors


def validation_problem(exc: ValidationError, prefix: tuple[str | int, ...] = ()) -> RequestInvalid:
    """A pydantic error as the 422 problem: the first ``MAX_ERRORS`` errors (field, code, message) and the count."""
    from surfbridge.schema import locate

    from .errors import field_path

    listed = []
    first_loc: tuple[str | int, ...] = ()
    for e in exc.errors(include_url=False, include_input=False, include_context=False)[:MAX_ERRORS]:
        loc = (*prefix, *locate(e.get("loc", ())))
        first_loc = first_loc or loc
        listed.append(
            {"field": field_path(loc), "code": str(e.get("type", "invalid")), "message": str(e.get("msg", ""))}
        )
    first = listed[0]
    out = RequestInvalid(
        f"{first['field']}: {first['message']}" if first["field"] else first["message"],
        code=f"schema_{first['code']}",
        field=first_loc or ("body",),
    )
    out.errors = listed
    out.error_count = exc.error_count()
    return out


def _encode(
    route: APIRoute, result: Any, edge: Edge | None = None
) -> tuple[int, str | None, list[tuple[str, str]], bytes | AnswerFile]:  # an Answer
    """The endpoint's return value as (status, media type, headers, body), as FastAPI would send it; an
    ``Encoded`` answer as it is (its body possibly in a file, ``service.arrow.AnswerFile``)."""
    if isinstance(result, Encoded):
        return result.status, result.media_type, [], result.body
    if edge is not None and edge.arrow and route.path_format in arrow.ARROW_ROUTES and isinstance(result, BaseModel):
        payload, columns = arrow.route_answer(route.path_format, result.model_dump(mode="json", by_alias=True))
        return route.status_code or 200, arrow.ARROW_STREAM, [], arrow.arrow_body(payload, columns, edge.files)
    if isinstance(result, Response):
        headers = [
            (k.decode("latin-1"), v.decode("latin-1")) for k, v in result.raw_headers if k.lower() != b"content-length"
        ]
        return result.status_code, result.media_type, headers, bytes(result.body)
    model = route.response_model
    adapter: TypeAdapter[Any] = TypeAdapter(model if model is not None else Any)
    value = (
        result
        if model is not None and isinstance(model, type) and isinstance(result, model)
        else adapter.validate_python(result)
    )
    return route.status_code or 200, "application/json", [], adapter.dump_json(value, by_alias=True)


def serve(
    route: APIRoute,
    body: bytes,
    path_params: dict[str, str],
    settings: Settings,
    pool: Pool,
    accept: str | None = None,
    content_type: str | None = None,
    files: bool = False,
) -> tuple[int, str | None, list[tuple[str, str]], bytes | AnswerFile]:
    """Run ``route`` on a raw body (in a worker): validate, call the endpoint, encode its answer.

    ``accept`` negotiates the answer's format (``service.arrow.negotiate``); a ``content_type`` of an Arrow
    stream or multipart on a route that takes Arrow params (``service.arrow.ARROW_REQUEST_ROUTES``) is read
    by ``service.arrow.read_request``: the request's JSON is validated by the body model, the params are
    checked with numpy and handed to the endpoint's ``Edge`` parameter. With ``files`` a large answer may come
    back as a ``service.arrow.AnswerFile`` (the caller streams it and removes it), else always as bytes.

    ``pool`` is what the endpoint's ``Pool`` parameter receives: in a worker an ``InlinePool`` of the
    worker's own job table (the caller passes it, so that this module never imports the jobs or the routes
    it serves: the routers import ``JobRoute`` from here).

    Raises:
        RequestInvalid: the body or a path parameter fails validation (422, errors capped).
        SurfbridgeError: whatever the endpoint raises.
    """
    hints = get_type_hints(route.endpoint, include_extras=True)
    args: dict[str, Any] = {}
    params = None
    if route.path_format in arrow.ARROW_REQUEST_ROUTES and arrow.request_kind(content_type) != "json":
        body, params = arrow.read_request(body, str(content_type), settings.max_eval_points)
    edge = Edge(arrow=arrow.negotiate(accept) != "json", params=params, files=files)
    for name in inspect.signature(route.endpoint).parameters:
        base = _base(hints.get(name))
        if base is Settings:
            args[name] = settings
        elif base is Pool:
            args[name] = pool
        elif base is Edge:
            args[name] = edge
        elif isinstance(base, type) and issubclass(base, BaseModel):
            try:
                args[name] = base.model_validate_json(body)
            except ValidationError as exc:
                raise _parse_error(exc, body) or validation_problem(_as_library(base, body, exc)) from None
        else:
            try:
                args[name] = TypeAdapter(hints[name]).validate_python(path_params.get(name))
            except ValidationError as exc:
                raise validation_problem(exc, (name,)) from None
    return _encode(route, route.endpoint(**args), edge)


#: the chunks an answer file is sent in, bytes.
_CHUNK = 4 << 20


def _file_chunks(mm: mmap.mmap | None, size: int) -> Iterator[memoryview]:
    """The ``size`` bytes of the mapping ``mm`` as ``_CHUNK``-byte views: the transport sends straight from
    the file's pages (no read into a new bytes object per chunk). The mapping is closed after the last
    chunk (or, when a slice is still held by the transport or the stream never started, when collected)."""
    if mm is None:
        return
    view = memoryview(mm)
    try:
        for start in range(0, size, _CHUNK):
            yield view[start : start + _CHUNK]
    finally:
        view.release()
        with contextlib.suppress(BufferError):
            mm.close()


def _file_answer(
    ref: AnswerFile, status: int, media_type: str | None, headers: list[tuple[str, str]]
) -> StreamingResponse:
    """Stream an answer the worker wrote into a file; the file is removed at once (its read-only mapping
    keeps it until the last chunk is sent), so that a client that goes away leaves nothing behind."""
    try:
        fd = os.open(ref.path, os.O_RDONLY)
    finally:
        with contextlib.suppress(OSError):
            os.unlink(ref.path)
    try:
        mm = mmap.mmap(fd, ref.size, access=mmap.ACCESS_READ) if ref.size > 0 else None
    finally:
        os.close(fd)
    out = StreamingResponse(
        _file_chunks(mm, ref.size), status_code=status, media_type=media_type, headers=dict(headers)
    )
    out.headers["content-length"] = str(ref.size)
    return out


def _not_acceptable(request: Request, route: APIRoute) -> Response | None:
    """The 406 (problem+json ``not_acceptable``, naming ``accept``) of a JSON-only route when the request's
    ``Accept`` takes only Arrow (``service.arrow.negotiate``), else None."""
    if arrow.negotiate(request.headers.get("accept")) != "arrow_only":
        return None
    rid = getattr(request.state, "request_id", None)
    return problem(
        406,
        "Not acceptable",
        f"{route.path_format} answers JSON only (application/json); Arrow ({arrow.ARROW_STREAM}) is "
        "for the routes whose answers carry arrays",
        "not_acceptable",
        "accept",
        rid if isinstance(rid, str) else None,
    )


def _json_only_handler(
    route: APIRoute, handler: Callable[[Request], Coroutine[Any, Any, Response]]
) -> Callable[[Request], Coroutine[Any, Any, Response]]:
    """``handler`` (FastAPI's own, of a route served in the server process) behind the 406 check."""

    async def handle(request: Request) -> Response:
        refused = _not_acceptable(request, route)
        return refused if refused is not None else await handler(request)

    return handle


def _answers_json(path: str, methods: Any, response_class: Any) -> bool:
    """A POST route served in the server process (an async upload route: ``/v1/import``, ``/v1/compare``)
    whose answer is FastAPI's JSON (no ``response_class`` of its own: not a file download)."""
    if isinstance(response_class, DefaultPlaceholder):
        response_class = response_class.value
    return (
        set(methods or ()) == {"POST"}
        and path not in arrow.ARROW_ROUTES
        and (response_class is None or (isinstance(response_class, type) and issubclass(response_class, JSONResponse)))
    )


def _handler(route: APIRoute) -> Callable[[Request], Coroutine[Any, Any, Response]]:
    key = route_key(route)

    async def handle(request: Request) -> Response:
        pool: Pool = request.app.state.pool
        settings: Settings = request.app.state.settings
        accept = request.headers.get("accept")
        if route.path_format not in arrow.ARROW_ROUTES and (refused := _not_acceptable(request, route)) is not None:
            return refused
        body = await request.body()
        content_type = request.headers.get("content-type")
        status, media_type, headers, content = await pool.arun(
            "route",
            {
                "route": key,
                "body": body,
                "path_params": dict(request.path_params),
                "settings": settings,
                "accept": accept,
                "content_type": content_type,
                "files": True,
            },
            cheap=arrow.request_kind(content_type) == "json" and cheap_request(route.path_format, body),
        )
        info = JOB_INFO.get()
        if info is not None:
            info["job"] = route.name
        if isinstance(content, AnswerFile):
            return _file_answer(content, status, media_type, headers)
        return Response(content, status_code=status, media_type=media_type, headers=dict(headers))

    return handle


#: the OpenAPI entry of the 406 that a JSON geometry route without Arrow answers (``JobRoute`` adds it).
NOT_ACCEPTABLE: dict[int | str, dict[str, Any]] = {
    406: {
        "model": Problem,
        "description": f"the Accept header takes only Arrow ({arrow.ARROW_STREAM}) and this route answers JSON "
        "only (problem+json not_acceptable, naming accept)",
    }
}


class JobRoute(APIRoute):
    """The route class of the geometry routers: a JSON geometry route (a sync POST endpoint with a pydantic body
    and the pool) is served through a worker (``serve``); any other route is FastAPI's own. A JSON route whose
    answers have no Arrow form (not in ``service.arrow.ARROW_ROUTES``), a geometry route or an upload route
    answering JSON (``_answers_json``), answers 406 when Arrow is the only acceptable type and lists that
    406 (``NOT_ACCEPTABLE``) in the OpenAPI document."""

    def __init__(self, path: str, endpoint: Callable[..., Any], **kwargs: Any) -> None:
        methods = kwargs.get("methods")
        if path not in arrow.ARROW_ROUTES and (
            _offloadable_endpoint(endpoint, methods) or _answers_json(path, methods, kwargs.get("response_class"))
        ):
            kwargs["responses"] = {**(kwargs.get("responses") or {}), **NOT_ACCEPTABLE}
        super().__init__(path, endpoint, **kwargs)

    def get_route_handler(self) -> Callable[[Request], Coroutine[Any, Any, Response]]:
        if _offloadable(self):
            return _handler(self)
        if _answers_json(self.path_format, self.methods, self.response_class):
            return _json_only_handler(self, super().get_route_handler())
        return super().get_route_handler()
