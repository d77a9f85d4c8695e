"""``POST /v1/batch``: many JSON geometry requests in one stateless call, answered as a stream in input order.

The body is JSON Lines (``application/x-ndjson`` or ``application/jsonl``): one ``{"op": ..., "body": {...}}``
object per line; blank lines are skipped. ``op`` names a JSON geometry route by its path after ``/v1/``
(``batch_ops``: ``evaluate``, ``convert``, ``crosscheck``, ``export/step`` ... ``export/ply``,
``operations/split`` ...); ``body`` is exactly that route's request body. Uploads (``import``, ``ffd/mesh``)
are not batch operations: they take files, not JSON.

The answer streams one JSON line per item, in input order, as soon as the item and every item before it are
done: ``{"index": i, "op": op, "status": s, "body": ...}`` where ``body`` is what the single route would answer
(its JSON, or its problem+json for a 4xx/5xx, without a ``request_id``); a file answer (exports, an isocurve
file) is ``{"media_type", "headers", "content_base64"}``. A bad line or a bad item is answered in place (422
``invalid_item`` or ``unknown_op`` naming ``items.<i>``...); it never fails the batch. The batch itself is
refused with 422 only when the body is not JSON Lines at all, has the wrong media type, or is over a limit
(``max_batch_items``, ``max_batch_bytes``); these are checked before any work.

Each item is one pool job, the same ``route`` job a single request makes (``service.offload.serve`` in a worker,
so validation and encoding happen there), under the same deadline and lane (``cheap_request``). At most
``workers`` items of a batch run at once (one per general worker: a batch never queues behind itself for longer
than one job), and at most ``4 x`` that many are held done but unsent, waiting for an earlier item. An item that
finds every worker busy with other requests (503 ``service_busy``) is tried again after the pool's
``Retry-After`` while the batch's time lasts; items not started within ``max_batch_seconds`` are answered 504
``batch_deadline`` in place.
"""

from __future__ import annotations

import asyncio
import base64
import logging
import time
from collections import deque
from collections.abc import AsyncIterator, Iterable
from dataclasses import dataclass

import orjson
from fastapi import APIRouter, Request
from fastapi.responses import StreamingResponse
from fastapi.routing import APIRoute
from starlette.routing import BaseRoute

from surfbridge.converters.core.errors import InvalidInput, KernelError, SurfbridgeError

from ..errors import RequestInvalid, field_path, problem, status_of
from ..offload import _offloadable, cheap_request, route_key
from ..pool import PoolBusy
from ..schemas import BatchItem, BatchResult
from ..settings import Settings

__all__ = ["router", "BATCH_MEDIA_TYPES", "batch_ops", "BatchOp"]

router = APIRouter()
log = logging.getLogger("surfbridge")

#: the media types a batch body may be sent as (parameters such as ``charset`` are ignored).
BATCH_MEDIA_TYPES = ("application/x-ndjson", "application/jsonl", "application/json-lines", "application/ndjson")
#: the answer's media type.
NDJSON = "application/x-ndjson"
#: items held done but unsent (waiting for an earlier one), per item running.
WINDOW_PER_RUNNING = 4


@dataclass(frozen=True)
class BatchOp:
    """One batch operation: the route it runs (its ``route_key``), its path parameters, its path (for the lane)."""

    key: str
    path: str
    path_params: tuple[tuple[str, str], ...] = ()


def _path_values(route: APIRoute) -> list[dict[str, str]]:
    """Every value of the route's path parameters: ``[{}]`` without any; the enum's values otherwise."""
    import enum
    import inspect
    from typing import get_type_hints

    from ..offload import _base

    names = list(route.param_convertors)
    if not names:
        return [{}]
    hints = get_type_hints(route.endpoint, include_extras=True)
    out: list[dict[str, str]] = [{}]
    for name in names:
        kind = _base(hints.get(name)) if name in inspect.signature(route.endpoint).parameters else None
        if not (isinstance(kind, type) and issubclass(kind, enum.Enum)):
            return []  # a free path parameter (no fixed set of values): not a batch operation
        out = [{**done, name: str(member.value)} for done in out for member in kind]
    return out


def batch_ops(routes: Iterable[BaseRoute]) -> dict[str, BatchOp]:
    """Every JSON geometry route of ``routes`` (an app's: ``service.offload``'s offloaded routes) by its batch
    name: its path after ``/v1/`` with the path parameters filled in (``export/step``)."""
    ops: dict[str, BatchOp] = {}
    for route in routes:
        included = getattr(route, "original_router", None)  # an included router (FastAPI keeps it whole)
        if included is not None:
            ops.update(batch_ops(included.routes))
            continue
        if not isinstance(route, APIRoute) or not _offloadable(route):
            continue
        for values in _path_values(route):
            path = route.path_format.format(**values)
            ops[path.removeprefix("/v1/")] = BatchOp(route_key(route), route.path_format, tuple(values.items()))
    return ops


def _ops(request: Request) -> dict[str, BatchOp]:
    """The app's batch operations, computed once per app (its routes are complete once it serves)."""
    known = getattr(request.app.state, "batch_ops", None)
    if isinstance(known, dict):
        return known
    ops = batch_ops(request.app.routes)
    request.app.state.batch_ops = ops
    return ops


# ---------------------------------------------------------------------------------------------- the items


@dataclass(frozen=True)
class _Item:
    """One line: its op and body bytes, or the problem it is answered with at once."""

    index: int
    op: str | None
    body: bytes | None = None
    refused: SurfbridgeError | None = None


def _refusal(index: int, message: str, code: str, field: tuple[str | int, ...]) -> InvalidInput:
    return InvalidInput(message, code=code, field=("items", index, *field))


def _parse(raw: bytes, settings: Settings, ops: dict[str, BatchOp]) -> list[_Item]:
    """Split the body into items (in a thread: JSON parsing holds the GIL, never the event loop's turn).

    Raises:
        RequestInvalid: the body is empty, not UTF-8, has no line that is JSON, or has more than
            ``max_batch_items`` items.
    """
    if not raw.strip():
        raise RequestInvalid(
            "the batch body is required: JSON Lines of {op, body} items", code="schema_missing", field=("body",)
        )
    lines = [line for line in raw.split(b"\n") if line.strip()]
    if len(lines) > settings.max_batch_items:
        raise RequestInvalid(
            f"the batch has {len(lines)} items; at most {settings.max_batch_items} (max_batch_items)",
            code="too_many_items",
            field=("body",),
        )
    items: list[_Item] = []
    parsed = 0
    for i, line in enumerate(lines):
        try:
            value = orjson.loads(line)
        except orjson.JSONDecodeError as exc:
            items.append(_Item(i, None, refused=_refusal(i, f"line {i + 1} is not JSON ({exc})", "invalid_item", ())))
            continue
        parsed += 1
        if not isinstance(value, dict):
            items.append(_Item(i, None, refused=_refusal(i, "an item is a JSON object {op, body}", "invalid_item", ())))
            continue
        op = value.get("op")
        if not isinstance(op, str) or op not in ops:
            known = ", ".join(ops)
            items.append(
                _Item(
                    i,
                    op if isinstance(op, str) else None,
                    refused=_refusal(i, f"unknown op {op!r}; one of {known}", "unknown_op", ("op",)),
                )
            )
            continue
        extra = sorted(set(value) - {"op", "body"})
        if extra:
            refusal = _refusal(i, f"unknown item field {extra[0]!r} (an item is {{op, body}})", "invalid_item", ())
            items.append(_Item(i, op, refused=refusal))
            continue
        body = value.get("body")
        if not isinstance(body, dict):
            refusal = _refusal(i, "body: the route's request body, a JSON object", "invalid_item", ("body",))
            items.append(_Item(i, op, refused=refusal))
            continue
        items.append(_Item(i, op, orjson.dumps(body)))
    if parsed == 0:
        raise RequestInvalid(
            "the batch body is not JSON Lines: no line is a JSON value", code="invalid_body", field=("body",)
        )
    return items


def _problem_body(exc: BaseException) -> tuple[int, bytes]:
    """An item's error as the single route answers it (``errors.install_handlers``), without a request id."""
    if not isinstance(exc, SurfbridgeError):
        return 500, bytes(problem(500, "Internal error", f"unexpected {type(exc).__name__}", "internal_error").body)
    status, title = status_of(exc)
    where = field_path(exc.field) or ("surface" if isinstance(exc, KernelError) else None)
    if isinstance(exc, RequestInvalid):
        answer = problem(status, title, exc.message, exc.code, where, None, exc.errors or None, exc.error_count)
    else:
        answer = problem(status, title, exc.message, exc.code, where)
    return status, bytes(answer.body)


def _line(index: int, op: str | None, status: int, body: bytes) -> bytes:
    head = orjson.dumps({"index": index, "op": op, "status": status})
    return head[:-1] + b',"body":' + body + b"}\n"


def _answer_body(media_type: str | None, headers: list[tuple[str, str]], content: bytes) -> bytes:
    if media_type is not None and (media_type == "application/json" or media_type.endswith("+json")):
        return content
    return orjson.dumps(
        {
            "media_type": media_type,
            "headers": dict(headers),
            "content_base64": base64.b64encode(content).decode("ascii"),
        }
    )


async def _run_item(
    request: Request, item: _Item, gate: asyncio.Semaphore, deadline: float, settings: Settings
) -> bytes:
    """One item's result line; never raises (but for cancellation): an unexpected error is its 500 line."""
    try:
        return await _answer_item(request, item, gate, deadline, settings)
    except Exception as exc:  # noqa: BLE001 - the last net: one item never ends the stream of the others
        log.error("batch item %s (%s) failed: %s", item.index, item.op, type(exc).__name__, exc_info=exc)
        return _line(item.index, item.op, *_problem_body(exc))


async def _answer_item(
    request: Request, item: _Item, gate: asyncio.Semaphore, deadline: float, settings: Settings
) -> bytes:
    if item.refused is not None:
        return _line(item.index, item.op, *_problem_body(item.refused))
    assert item.op is not None and item.body is not None
    op = _ops(request)[item.op]
    pool = request.app.state.pool
    async with gate:
        while True:
            if time.monotonic() > deadline:
                late = problem(
                    504,
                    "Batch deadline exceeded",
                    f"the batch's time ({settings.max_batch_seconds:g} s, max_batch_seconds) ran out before this "
                    "item started; send it again",
                    "batch_deadline",
                    field_path(("items", item.index)),
                )
                return _line(item.index, item.op, 504, bytes(late.body))
            try:
                status, media_type, headers, content = await pool.arun(
                    "route",
                    {"route": op.key, "body": item.body, "path_params": dict(op.path_params), "settings": settings},
                    cheap=cheap_request(op.path, item.body),
                )
            except PoolBusy as exc:  # other requests hold every worker: not this item's fault, try again
                await asyncio.sleep(max(0.1, float(exc.retry_after or 1)))
                continue
            except SurfbridgeError as exc:  # every error of an item is answered in place
                return _line(item.index, item.op, *_problem_body(exc))
            return _line(item.index, item.op, status, _answer_body(media_type, headers, content))


async def _stream(request: Request, items: list[_Item], settings: Settings) -> AsyncIterator[bytes]:
    """The result lines in input order; at most ``running`` items run at once and ``window`` are started."""
    running = max(1, settings.workers)
    window = WINDOW_PER_RUNNING * running
    gate = asyncio.Semaphore(running)
    deadline = time.monotonic() + settings.max_batch_seconds
    pending: deque[asyncio.Task[bytes]] = deque()
    queue = iter(items)
    try:
        while True:
            while len(pending) < window:
                nxt = next(queue, None)
                if nxt is None:
                    break
                pending.append(asyncio.create_task(_run_item(request, nxt, gate, deadline, settings)))
            if not pending:
                return
            yield await pending.popleft()
    finally:  # the client went away (or the stream ended): nothing left runs for it
        for task in pending:
            task.cancel()


def _media_type_ok(value: str) -> bool:
    return value.split(";", 1)[0].strip().lower() in BATCH_MEDIA_TYPES


_ITEM_SCHEMA = BatchItem.model_json_schema()
_RESULT_SCHEMA = BatchResult.model_json_schema()


@router.post(
    "/v1/batch",
    tags=["batch"],
    response_class=StreamingResponse,
    openapi_extra={
        "requestBody": {
            "required": True,
            "description": "JSON Lines: one {op, body} object per line (blank lines are skipped)",
            "content": {m: {"schema": _ITEM_SCHEMA} for m in BATCH_MEDIA_TYPES[:2]},
        }
    },
    responses={
        200: {
            "description": "JSON Lines, one result per item in input order, streamed as they are done",
            "content": {NDJSON: {"schema": _RESULT_SCHEMA}},
        },
        422: {
            "description": "the body is not JSON Lines, has the wrong media type, or is over max_batch_items / "
            "max_batch_bytes (bad items are answered in place, never here)",
            "content": {"application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}},
        },
        413: {
            "description": "request body over max_body_bytes",
            "content": {"application/problem+json": {"schema": {"$ref": "#/components/schemas/Problem"}}},
        },
    },
)
async def batch(request: Request) -> StreamingResponse:
    """Many JSON geometry requests in one call: a JSON Lines body of ``{"op", "body"}`` items (op: a route's path
    after /v1/, e.g. ``evaluate``, ``export/step``, ``operations/split``; body: that route's request body),
    answered as JSON Lines ``{"index", "op", "status", "body"}`` in input order, streamed as items finish. Each
    item runs as its single route would (same worker pool, deadline and answers: a file as base64 in
    ``content_base64``); a bad item is answered in place with its problem+json and never fails the batch. At
    most ``workers`` items run at once. Limits: ``max_batch_items`` items, ``max_batch_bytes`` bytes,
    ``max_batch_seconds`` for the whole batch (items not started in time: 504 ``batch_deadline`` in place)."""
    settings: Settings = request.app.state.settings
    content_type = request.headers.get("content-type", "")
    if not _media_type_ok(content_type):
        raise RequestInvalid(
            f"the batch body is JSON Lines: Content-Type {' or '.join(BATCH_MEDIA_TYPES[:2])}, not "
            f"{content_type or 'none'!r}",
            code="unsupported_media_type",
            field=("content-type",),
        )
    declared = request.headers.get("content-length", "")
    if declared.isdigit() and int(declared) > settings.max_batch_bytes:
        raise RequestInvalid(
            f"the batch body has {declared} bytes; at most {settings.max_batch_bytes} (max_batch_bytes)",
            code="batch_too_large",
            field=("body",),
        )
    raw = bytearray()
    async for chunk in request.stream():
        raw += chunk
        if len(raw) > settings.max_batch_bytes:
            raise RequestInvalid(
                f"the batch body exceeds {settings.max_batch_bytes} bytes (max_batch_bytes)",
                code="batch_too_large",
                field=("body",),
            )
    try:
        text = bytes(raw)
        text.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise RequestInvalid(
            f"the batch body is not UTF-8 (byte offset {exc.start})", code="invalid_body", field=("body",)
        ) from None
    items = await asyncio.to_thread(_parse, text, settings, _ops(request))
    return StreamingResponse(_stream(request, items, settings), media_type=NDJSON)
