"""The array routes' answers in Arrow IPC or JSON (orjson, straight from numpy), and Arrow requests of params.

Everything here runs in a worker (``service.offload``): the server process only relays bytes.

*Answers.* A route whose JSON answer carries arrays answers an Arrow IPC **stream** (one schema, one record
batch) when the request's ``Accept`` prefers ``application/vnd.apache.arrow.stream`` (``negotiate``). Each
array field becomes a column named as the JSON field: an (n, k) float64 array a
``fixed_size_list<item: double not null>[k]`` column, an (n,) one a ``double`` column; a nested object's
arrays are named by their dotted path (``curvature.gaussian``). The rows are the points in the JSON
answer's order. Every other field, as the JSON object the JSON answer would have without the columns, is the
schema metadata under the key ``surfbridge`` (UTF-8 JSON). JSON answers are written by orjson from the
numpy arrays (shortest round-trip floats: equal to the arrays bit for bit); a non-finite number is never
written (422 ``non_finite_result``), in either format.

*Requests.* ``/v1/evaluate`` also takes its scattered params in Arrow (``read_request``): an Arrow IPC stream
body (``Content-Type: application/vnd.apache.arrow.stream``) whose batch has a ``params`` column
(``fixed_size_list<double>[2]``, or ``[3]`` barycentric) or two ``double`` columns ``u`` and ``v``, with the
rest of the request as JSON in the schema metadata under ``surfbridge.request``; or a ``multipart/form-data``
body with a ``request`` part (that JSON) and a ``params`` part (such a stream, its metadata unused). The
params are checked with numpy (type, nulls, finite, count), never through pydantic; every fault answers 422
naming ``params`` (or ``body``, ``request``) and the rule. The stream is read message by message
(``_read_stream``): compressed record batches and more rows than ``max_eval_points`` are refused from each
batch's flatbuffer metadata, before its body is decompressed or allocated.

*Answer files.* A large answer goes into a file (``_write_answer``) in ``/dev/shm`` or the temp dir, the
first with room for it (``os.statvfs``); with none, or when the write fails for want of room (ENOSPC, EFBIG,
EDQUOT), the partial file is removed and the answer goes through the worker's pipe as bytes.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import mmap
import os
import re
import secrets
import tempfile
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Annotated, Any

import numpy as np
import orjson
import pyarrow as pa
from fastapi import Depends

from surfbridge.converters.core.errors import InvalidInput, KernelError

__all__ = [
    "ARROW_STREAM",
    "ANSWER_KEY",
    "REQUEST_KEY",
    "ARROW_ROUTES",
    "ARROW_REQUEST_ROUTES",
    "AnswerFile",
    "Encoded",
    "Edge",
    "negotiate",
    "json_body",
    "arrow_body",
    "file_body",
    "params_of",
    "read_request",
    "request_kind",
    "FILE_ANSWER_BYTES",
    "EdgeDep",
    "arrow_responses",
    "arrow_content",
    "arrow_request_body",
    "route_answer",
    "clean_stale_answers",
]

#: the media type of Arrow IPC stream answers and requests.
ARROW_STREAM = "application/vnd.apache.arrow.stream"
#: the schema metadata key of an answer's non-array fields.
ANSWER_KEY = "surfbridge"
#: the schema metadata key of a binary request's JSON (the request without params).
REQUEST_KEY = "surfbridge.request"
#: routes that answer Arrow when asked; any other JSON route answers 406 when Arrow is the only acceptable type.
ARROW_ROUTES = frozenset(
    {
        "/v1/evaluate",
        "/v1/crosscheck",
        "/v1/operations/isocurve",
        "/v1/operations/project",
        "/v1/operations/split",
        "/v1/operations/elevate",
        "/v1/operations/insert-knots",
        "/v1/operations/extract-bezier",
    }
)
#: routes that take their params in Arrow (an Arrow stream body or multipart).
ARROW_REQUEST_ROUTES = frozenset({"/v1/evaluate"})
#: answers from this size on go from the worker to the server through a file in memory (``AnswerFile``),
#: not through the worker's pipe (no pickled copy on either side).
FILE_ANSWER_BYTES = 1 << 20

#: the JSON answer's type (``application/problem+json`` is no answer alternative: errors are always problem+json).
_JSON_TYPE = "application/json"


def _ranges(accept: str) -> Iterable[tuple[str, float]]:
    for item in accept.split(","):
        parts = [p.strip() for p in item.split(";")]
        media = parts[0].lower()
        if not media:
            continue
        q = 1.0
        for p in parts[1:]:
            key, _, value = p.partition("=")
            if key.strip().lower() == "q":
                try:
                    q = float(value.strip())
                except ValueError:
                    q = 0.0
        yield media, q if np.isfinite(q) else 0.0


def _quality(accept: str, media: str) -> tuple[float, int]:
    """(the q of ``media`` in ``accept``: that of its most specific matching range, or 0 when none matches;
    that range's position in the header)."""
    kind = media.split("/", 1)[0]
    best, rank, where = 0.0, -1, -1
    for i, (rng, q) in enumerate(_ranges(accept)):
        r = 2 if rng == media else 1 if rng == f"{kind}/*" else 0 if rng == "*/*" else -1
        if r > rank:
            best, rank, where = q, r, i
    return (best, where) if rank >= 0 else (0.0, -1)


def negotiate(accept: str | None) -> str:
    """The answer format an ``Accept`` header asks for: ``"arrow"`` when it prefers the Arrow stream type to
    JSON (a higher q, or the same q and listed first), ``"arrow_only"`` when moreover JSON
    (``application/json``; ``application/problem+json`` is no answer type) is not acceptable (a route without
    Arrow answers 406), else ``"json"`` (no header, ``*/*``, JSON preferred, or neither acceptable)."""
    if not accept or not accept.strip():
        return "json"
    arrow, arrow_at = _quality(accept, ARROW_STREAM)
    json_q, json_at = _quality(accept, _JSON_TYPE)
    if arrow > json_q or (arrow == json_q and arrow > 0 and arrow_at < json_at):
        return "arrow" if json_q > 0 else "arrow_only"
    return "json"


def request_kind(content_type: str | None) -> str:
    """``"arrow"``, ``"multipart"`` or ``"json"`` (anything else: read as JSON, as ever)."""
    media = (content_type or "").split(";", 1)[0].strip().lower()
    if media == ARROW_STREAM:
        return "arrow"
    if media == "multipart/form-data":
        return "multipart"
    return "json"


@dataclass(frozen=True)
class AnswerFile:
    """An answer the worker wrote into a file (in ``/dev/shm`` where it exists): the server streams it to the
    client and removes it. ``size`` in bytes."""

    path: str
    size: int


#: the free space an answer file leaves in its directory beyond its own size, bytes.
_FREE_MARGIN = 16 << 20
#: write failures that mean "no room for the answer file here" (the answer then goes through the pipe).
_NO_ROOM = frozenset({errno.ENOSPC, errno.EFBIG, errno.EDQUOT})


def _answer_dirs() -> list[str]:
    """Where answer files may go, best first: ``/dev/shm`` when writable, then the temp dir."""
    shm = "/dev/shm"
    dirs = [shm] if os.path.isdir(shm) and os.access(shm, os.W_OK) else []
    return [*dirs, tempfile.gettempdir()]


def _free_bytes(directory: str) -> int:
    try:
        st = os.statvfs(directory)
    except OSError:  # pragma: no cover - the directory went away
        return 0
    return st.f_bavail * st.f_frsize


def _answer_dir(size: int = 0) -> str | None:
    """The first of ``_answer_dirs`` with room for ``size`` bytes and ``_FREE_MARGIN`` more (``os.statvfs``);
    None when none has (the answer then goes through the worker's pipe)."""
    return next((d for d in _answer_dirs() if _free_bytes(d) >= size + _FREE_MARGIN), None)


def clean_stale_answers(directory: str | None = None) -> list[str]:
    """Remove answer files whose server is gone (named ``surfbridge-worker-<server pid>-answer-*``) from
    ``directory`` (default: every answer directory); a worker runs this before its first answer file in a
    directory. Returns the removed paths."""
    from .pool import TEMP_PREFIX, _pid_alive

    removed: list[str] = []
    for base in [directory] if directory else _answer_dirs():
        try:
            names = os.listdir(base)
        except OSError:  # pragma: no cover - no such directory
            continue
        for name in names:
            owner, _, rest = name[len(TEMP_PREFIX) :].partition("-")
            ours = name.startswith(TEMP_PREFIX) and rest.startswith("answer-") and owner.isdigit()
            if ours and not _pid_alive(int(owner)):
                path = os.path.join(base, name)
                try:
                    os.unlink(path)
                except OSError:  # pragma: no cover - removed meanwhile
                    continue
                removed.append(path)
    return removed


@functools.cache
def _cleaned(directory: str) -> bool:
    """``clean_stale_answers(directory)`` once per process and directory."""
    clean_stale_answers(directory)
    return True


def _write_answer(size: int, write: Callable[[int], None]) -> AnswerFile | None:
    """An answer of ``size`` bytes written by ``write`` (given the open file's descriptor) into a new answer
    file, in the first directory with room for it (``_answer_dir``). None when there is no room: no
    directory has it, or the write fails for want of room (ENOSPC, EFBIG, EDQUOT: a full ``/dev/shm``, a
    quota, a file size limit); the partial file is removed and the caller sends the answer through the pipe.
    Any other failure removes the file and propagates."""
    from .pool import TEMP_PREFIX

    directory = _answer_dir(size)
    if directory is None:
        return None
    _cleaned(directory)
    path = os.path.join(directory, f"{TEMP_PREFIX}{os.getppid()}-answer-{secrets.token_hex(8)}")
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        try:
            write(fd)
            written = os.fstat(fd).st_size
        finally:
            os.close(fd)
    except BaseException as exc:
        with contextlib.suppress(OSError):
            os.unlink(path)
        if isinstance(exc, OSError) and exc.errno in _NO_ROOM:
            return None
        raise
    return AnswerFile(path, written)


# ---------------------------------------------------------------------------------------------- answers


def _non_finite(where: str) -> KernelError:
    return KernelError(
        f"the evaluation gave non-finite numbers ({where}; the surface's values overflow); scale the surface down",
        code="non_finite_result",
        field=("surface",),
    )


def _finite(a: np.ndarray) -> bool:
    """All finite: min and max propagate NaN and show an infinity (two passes, no temporary array)."""
    return not a.size or bool(np.isfinite(a.min()) and np.isfinite(a.max()))


def _root(a: np.ndarray) -> np.ndarray:
    while isinstance(a.base, np.ndarray):
        a = a.base
    return a


def _check_arrays(value: Any) -> None:
    """Refuse non-finite numbers in the float arrays of ``value`` (a dict of fields). Views that together
    cover one contiguous array (the kernel's interleaved (points, fields, 3) block) are checked on that
    array in one pass: reductions over strided views are several times slower."""
    arrays = [v for v in value.values() if isinstance(v, np.ndarray) and v.dtype.kind == "f"]
    by_root: dict[int, list[np.ndarray]] = {}
    for a in arrays:
        by_root.setdefault(id(_root(a)), []).append(a)
    for views in by_root.values():
        root = _root(views[0])
        if root.flags.c_contiguous and sum(v.nbytes for v in views) == root.nbytes:
            if not _finite(root.reshape(-1)):
                raise _non_finite("answer")
        else:
            for v in views:
                if not _finite(v):
                    raise _non_finite("answer")


def _check_finite(value: Any, where: str = "answer") -> Any:
    """``value``, refusing non-finite numbers (its arrays are checked by ``_check_arrays`` first)."""
    if isinstance(value, np.ndarray):
        if value.dtype.kind == "f" and not _finite(value):
            raise _non_finite(where)
        return value
    if isinstance(value, float):
        if not np.isfinite(value):
            raise _non_finite(where)
        return value
    if isinstance(value, dict):
        _check_arrays(value)
        return {k: v if isinstance(v, np.ndarray) else _check_finite(v, str(k)) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_check_finite(v, where) for v in value]
    if isinstance(value, np.generic):
        return _check_finite(value.item(), where)
    return value


def _default(o: Any) -> Any:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    raise TypeError(type(o).__name__)


def json_body(payload: Mapping[str, Any]) -> bytes:
    """``payload`` as JSON by orjson, numpy arrays written straight from their memory.

    Raises:
        KernelError: ``non_finite_result`` when a number is not finite (orjson would write null).
    """
    checked = _contiguous(_check_finite(dict(payload)))
    return orjson.dumps(checked, option=orjson.OPT_SERIALIZE_NUMPY, default=_default)


def _contiguous(value: Any) -> Any:
    """``value`` with its strided numeric arrays (views of the kernel's interleaved block) copied contiguous:
    orjson writes a C-contiguous array straight from its memory (the same text as ``tolist()``, about twice
    as fast as through Python floats)."""
    if isinstance(value, np.ndarray):
        return value if value.flags.c_contiguous or value.dtype.kind not in "fiub" else np.ascontiguousarray(value)
    if isinstance(value, dict):
        return {k: _contiguous(v) for k, v in value.items()}
    return value


def _column(name: str, value: Any) -> pa.Array:
    """One answer field as an Arrow column (see the module's *Answers*)."""
    if isinstance(value, np.ndarray) and value.dtype.kind == "f":
        a = np.ascontiguousarray(value, dtype=np.float64)
        if a.ndim == 1:
            return pa.array(a, type=pa.float64())
        k = int(np.prod(a.shape[1:])) if a.ndim > 1 else 1
        values = pa.array(a.reshape(-1), type=pa.float64())
        return pa.FixedSizeListArray.from_arrays(values, type=pa.list_(pa.field("item", pa.float64(), False), k))
    if isinstance(value, np.ndarray):
        return pa.array(value)
    items = list(value)
    sample = next((x for x in items if x is not None), None)
    if isinstance(sample, (list, tuple)):
        k = len(sample)
        return pa.array(items, type=pa.list_(pa.field("item", pa.float64(), False), k))
    if isinstance(sample, str):
        return pa.array(items, type=pa.string())
    if isinstance(sample, bool):
        return pa.array(items, type=pa.bool_())
    if isinstance(sample, int) and not all(isinstance(x, int) or x is None for x in items):
        return pa.array(items, type=pa.float64())
    if isinstance(sample, int):
        return pa.array(items, type=pa.int64())
    return pa.array(items, type=pa.float64())


def _split(payload: Mapping[str, Any], columns: Sequence[str]) -> tuple[dict[str, Any], dict[str, Any]]:
    """(the column fields by dotted name, the rest as a nested object)."""
    rest: dict[str, Any] = {k: v for k, v in payload.items()}
    cols: dict[str, Any] = {}
    for name in columns:
        head, _, tail = name.partition(".")
        if tail:
            inner = rest.get(head)
            if isinstance(inner, dict) and tail in inner:
                inner = dict(inner)
                cols[name] = inner.pop(tail)
                rest[head] = inner
        elif head in rest and rest[head] is not None:
            cols[name] = rest.pop(head)
    return cols, {k: v for k, v in rest.items() if not (isinstance(v, dict) and not v)}


def _is_float_array(value: Any) -> bool:
    return isinstance(value, np.ndarray) and value.dtype == np.float64 and value.ndim >= 1


def _batch(
    payload: Mapping[str, Any], columns: Sequence[str], direct: bool = False
) -> tuple[pa.RecordBatch, dict[int, np.ndarray]]:
    """(the answer's record batch, its ``direct`` float64 columns by their values buffer's address).

    With ``direct`` the float64 array columns are not copied into Arrow memory: their values buffers are
    placeholders in an untouched anonymous mapping (never read, no memory committed), and the arrays
    (strided views of the kernel's block as they are) come back by the placeholder's address for
    ``_write_pieces`` to copy straight into the answer file."""
    checked = _check_finite(dict(payload))
    cols, rest = _split(checked, columns)
    sources: dict[int, np.ndarray] = {}
    arrays: dict[str, pa.Array] = {}
    direct_cols = {k: v for k, v in cols.items() if direct and _is_float_array(v) and v.size}
    fake = mmap.mmap(-1, sum(v.nbytes for v in direct_cols.values())) if direct_cols else None
    fake_buf = pa.py_buffer(fake) if fake is not None else None
    offset = 0
    for name, value in cols.items():
        if name not in direct_cols:
            arrays[name] = _column(name, value)
            continue
        assert fake_buf is not None
        values_buf = fake_buf.slice(offset, value.nbytes)
        offset += value.nbytes
        sources[values_buf.address] = value
        values = pa.Array.from_buffers(pa.float64(), value.size, [None, values_buf])
        if value.ndim == 1:
            arrays[name] = values
        else:
            k = int(np.prod(value.shape[1:]))
            item = pa.list_(pa.field("item", pa.float64(), False), k)
            arrays[name] = pa.FixedSizeListArray.from_arrays(values, type=item)
    lengths = {len(a) for a in arrays.values()}
    if len(lengths) > 1:  # pragma: no cover - a route lists columns of one length
        raise ValueError(f"columns of different lengths: { {k: len(a) for k, a in arrays.items()} }")
    meta = {ANSWER_KEY.encode(): orjson.dumps(rest, option=orjson.OPT_SERIALIZE_NUMPY, default=_default)}
    schema = pa.schema([pa.field(k, a.type, nullable=a.null_count > 0) for k, a in arrays.items()], metadata=meta)
    return pa.RecordBatch.from_arrays(list(arrays.values()), schema=schema), sources


class _Layout:
    """A write-only sink (``pa.PythonFile``) that records where the IPC writer puts each piece instead of
    writing it: small pieces (message framing, metadata, padding) by value, buffers by reference."""

    closed = False

    def __init__(self) -> None:
        self.pieces: list[tuple[int, bytes | pa.Buffer]] = []
        self.pos = 0

    def write(self, data: Any) -> int:
        if isinstance(data, pa.Buffer):
            piece: bytes | pa.Buffer = data
            size = data.size
        else:
            piece = bytes(data)
            size = len(piece)
        self.pieces.append((self.pos, piece))
        self.pos += size
        return size

    def tell(self) -> int:
        return self.pos

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self.closed = True


#: the rows of a column copied at a time into the cache-sized block that ``_write_pieces`` writes.
_BLOCK_BYTES = 1 << 20


def _write_all(fd: int, data: Any) -> None:
    view = memoryview(data).cast("B")
    while view:
        view = view[os.write(fd, view) :]


def _layout(batch: pa.RecordBatch, sources: Mapping[int, np.ndarray]) -> _Layout | None:
    """The IPC stream of ``batch`` as the IPC writer lays it out (``_Layout``); None when the writer did not
    hand every ``sources`` placeholder over as the buffer itself (each exactly once): the caller then writes
    the stream the ordinary way (never a placeholder's bytes in an answer)."""
    layout = _Layout()
    with pa.PythonFile(layout, mode="w") as sink, pa.ipc.new_stream(sink, batch.schema) as writer:
        writer.write_batch(batch)
    seen = [p.address for _, p in layout.pieces if isinstance(p, pa.Buffer) and p.address in sources]
    if len(seen) != len(sources) or set(seen) != set(sources):
        return None  # a pyarrow whose Python sink receives copies
    return layout


def _write_pieces(fd: int, layout: _Layout, sources: Mapping[int, np.ndarray]) -> None:
    """The stream of ``layout`` into ``fd``: the framing and metadata as the IPC writer made them, each
    ``sources`` column copied from the kernel's (strided) arrays through one cache-sized block
    (``_BLOCK_BYTES``) into the file: no full-size copy in memory. (Writing through a mapping of the file is
    slower: a page fault per fresh page of ``/dev/shm``.)"""
    block = np.empty(_BLOCK_BYTES // 8)
    for _, piece in layout.pieces:
        source = sources.get(piece.address) if isinstance(piece, pa.Buffer) else None
        if source is None:
            _write_all(fd, piece)
            continue
        rows = max(1, block.size // max(1, source.size // max(1, len(source))))
        for start in range(0, len(source), rows):
            part = source[start : start + rows]
            out = block[: part.size].reshape(part.shape)
            np.copyto(out, part)
            _write_all(fd, out)


def _write_stream(fd: int, batch: pa.RecordBatch) -> None:
    """The IPC stream of ``batch`` into ``fd`` by the IPC writer."""
    with open(fd, "wb", closefd=False) as fh, pa.PythonFile(fh, mode="w") as sink:
        with pa.ipc.new_stream(sink, batch.schema) as writer:
            writer.write_batch(batch)


def _stream_bytes(batch: pa.RecordBatch) -> bytes:
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, batch.schema) as writer:
        writer.write_batch(batch)
    return sink.getvalue().to_pybytes()


def _direct_bytes(payload: Mapping[str, Any], columns: Sequence[str]) -> int:
    """The bytes of the float64 array columns of an answer (what decides whether it goes into a file)."""
    total = 0
    for name in columns:
        head, _, tail = name.partition(".")
        value = payload.get(head)
        if tail and isinstance(value, Mapping):
            value = value.get(tail)
        if isinstance(value, np.ndarray):
            total += value.nbytes
    return total


def arrow_body(payload: Mapping[str, Any], columns: Sequence[str], files: bool = False) -> bytes | AnswerFile:
    """``payload`` as an Arrow IPC stream of one record batch: the fields named in ``columns`` (dotted for a
    nested object's field) as columns, the rest as JSON in the schema metadata (``ANSWER_KEY``). With
    ``files``, from ``FILE_ANSWER_BYTES`` of arrays on, the stream is written straight into a file
    (``AnswerFile``, ``_write_pieces``: each float64 array copied once, from the kernel's memory into the
    file), never held whole in memory.

    Raises:
        KernelError: ``non_finite_result`` when a number is not finite.
    """
    if files and _direct_bytes(payload, columns) >= FILE_ANSWER_BYTES:
        batch, sources = _batch(payload, columns, direct=True)
        layout = _layout(batch, sources)
        if layout is not None:
            written = _write_answer(layout.pos, lambda fd: _write_pieces(fd, layout, sources))
            if written is not None:
                return written
            files = False  # no room for a file: through the pipe
    batch, _ = _batch(payload, columns)
    if batch.nbytes < FILE_ANSWER_BYTES or not files:
        return _stream_bytes(batch)
    written = _write_answer(batch.nbytes, lambda fd: _write_stream(fd, batch))
    return written if written is not None else _stream_bytes(batch)


def file_body(data: bytes) -> bytes | AnswerFile:
    """A large encoded answer into a file (``AnswerFile``) for the server to stream; a small one, or one
    there is no room for (``_write_answer``), as is."""
    if len(data) < FILE_ANSWER_BYTES:
        return data
    written = _write_answer(len(data), lambda fd: _write_all(fd, data))
    return written if written is not None else data


@dataclass(frozen=True)
class Encoded:
    """A route's encoded answer as the worker hands it to the server: the body's bytes, or the file it is in."""

    media_type: str
    body: bytes | AnswerFile
    status: int = 200


@dataclass(frozen=True, eq=False)
class Edge:
    """How a request came in and how its answer goes out (built in the worker by ``service.offload``).

    ``arrow``: the answer in Arrow (else JSON); ``params``: the (n, 2) or (n, 3) float64 params of a binary
    request (else None: they are in the JSON body); ``files``: large answers may go into a file
    (``AnswerFile``: the server that asked for the job streams it).
    """

    arrow: bool = False
    params: np.ndarray | None = None
    files: bool = False

    def answer(self, payload: Mapping[str, Any], columns: Sequence[str]) -> Encoded:
        """The route's answer in the negotiated format (``columns`` as for ``arrow_body``), large ones in a file."""
        if self.arrow:
            return Encoded(ARROW_STREAM, arrow_body(payload, columns, self.files))
        data = json_body(payload)
        return Encoded("application/json", file_body(data) if self.files else data)


# ---------------------------------------------------------------------------------------------- requests


def _bad(message: str, code: str, field: str = "params") -> InvalidInput:
    return InvalidInput(message, code=code, field=(field,))


def _u(buf: bytes, pos: int, size: int, signed: bool = False) -> int:
    """A little-endian integer of ``size`` bytes at ``pos`` of a flatbuffer (ValueError when out of range)."""
    if pos < 0 or pos + size > len(buf):
        raise ValueError("flatbuffer offset out of range")
    return int.from_bytes(buf[pos : pos + size], "little", signed=signed)


def _fb_field(buf: bytes, table: int, index: int) -> int | None:
    """The position of field ``index`` of the flatbuffer table at ``table`` (None when absent)."""
    vtable = table - _u(buf, table, 4, signed=True)
    slot = 4 + 2 * index
    if slot + 2 > _u(buf, vtable, 2):
        return None
    offset = _u(buf, vtable + slot, 2)
    return table + offset if offset else None


def _fb_table(buf: bytes, table: int, index: int) -> int | None:
    """The table that field ``index`` (an offset field) of the table at ``table`` points to (None when absent)."""
    at = _fb_field(buf, table, index)
    return None if at is None else at + _u(buf, at, 4)


#: ``Message.header_type`` values (Arrow's Message.fbs) of the batches a params stream may hold.
_DICTIONARY_BATCH, _RECORD_BATCH = 2, 3


def _batch_header(metadata: bytes) -> tuple[int, bool]:
    """(rows, compressed) of a record-batch message's flatbuffer metadata: ``Message`` (field 1 the header's
    type, field 2 the header) -> ``RecordBatch`` (field 0 ``length``, field 3 ``compression``), read before
    its body is touched. A dictionary batch's own record batch (``DictionaryBatch`` field 1) likewise."""
    root = _u(metadata, 0, 4)
    at = _fb_field(metadata, root, 1)
    kind = _u(metadata, at, 1) if at is not None else 0
    header = _fb_table(metadata, root, 2)
    if header is not None and kind == _DICTIONARY_BATCH:
        header = _fb_table(metadata, header, 1)
    if header is None or kind not in (_DICTIONARY_BATCH, _RECORD_BATCH):
        raise ValueError("a batch message without a record batch header")
    at = _fb_field(metadata, header, 0)
    rows = _u(metadata, at, 8, signed=True) if at is not None else 0
    return rows, _fb_field(metadata, header, 3) is not None


def _read_stream(data: memoryview | bytes, field: str, max_points: int) -> pa.Table:
    """An Arrow IPC stream read message by message: each record batch's metadata is read first, and a
    compressed batch (``compressed_body``) or a stream of more than ``max_points`` rows in all
    (``too_many_points``) is refused before any body is decompressed or allocated (a small compressed body
    may stand for gigabytes); dictionary batches are refused (``bad_type``: params are plain doubles)."""
    try:
        reader = pa.ipc.MessageReader.open_stream(pa.py_buffer(data))
        schema = pa.ipc.read_schema(reader.read_next_message())
        batches: list[pa.RecordBatch] = []
        rows = 0
        for message in reader:
            if message.type != "record batch":
                if message.type in ("dictionary", "dictionary batch"):
                    raise _bad("params: dictionary-encoded columns are not taken (plain double)", "bad_type")
                raise ValueError(f"unexpected {message.type} message")
            length, compressed = _batch_header(message.metadata.to_pybytes())
            if compressed:
                raise _bad(
                    f"params: compressed Arrow record batches (zstd, lz4) are not taken in the {field}; "
                    "send them uncompressed",
                    "compressed_body",
                )
            rows += length
            if rows > max_points:
                raise _bad(
                    f"at most {max_points} parameter pairs per request, got more than {max_points} rows",
                    "too_many_points",
                )
            batch = pa.ipc.read_record_batch(message, schema)
            batch.validate()
            batches.append(batch)
        return pa.Table.from_batches(batches, schema=schema)
    except InvalidInput:
        raise
    except (pa.ArrowInvalid, pa.ArrowException, OSError, ValueError, TypeError, StopIteration) as exc:
        raise _bad(f"{field}: not an Arrow IPC stream ({exc})", "invalid_arrow", field) from None


def _float_values(col: pa.ChunkedArray, name: str) -> np.ndarray:
    if col.null_count:
        raise _bad(f"params: column {name!r} holds {col.null_count} null values", "null_value")
    if col.type != pa.float64():
        raise _bad(f"params: column {name!r} must be double (float64), got {col.type}", "bad_type")
    return col.to_numpy() if col.num_chunks != 1 else col.chunk(0).to_numpy(zero_copy_only=False)


def params_of(table: pa.Table, max_points: int) -> np.ndarray:
    """The (n, k) float64 params of a request's table (``params`` or ``u`` and ``v`` columns), checked.

    Raises:
        InvalidInput: naming ``params``: ``missing_column``, ``bad_type``, ``null_value``, ``bad_shape``,
            ``too_many_points``, ``empty_array``, ``not_finite``.
    """
    names = table.column_names
    if table.num_rows > max_points:
        raise _bad(f"at most {max_points} parameter pairs per request, got {table.num_rows}", "too_many_points")
    if "params" in names:
        col = table.column("params")
        if isinstance(col.type, pa.FixedShapeTensorType) and len(col.type.shape) == 1:
            col = pa.chunked_array([c.storage for c in col.chunks], type=col.type.storage_type)
        if not pa.types.is_fixed_size_list(col.type) or col.type.list_size not in (2, 3):
            raise _bad(
                f"params: the column must be fixed_size_list<double>[2] (or [3], barycentric), got {col.type}",
                "bad_type",
            )
        if col.null_count:
            raise _bad(f"params: {col.null_count} rows are null", "null_value")
        k = col.type.list_size
        flat = col.combine_chunks() if col.num_chunks != 1 else col.chunk(0)
        values = flat.flatten()
        if values.null_count:
            raise _bad(f"params: {values.null_count} values are null", "null_value")
        if values.type != pa.float64():
            raise _bad(f"params: the values must be double (float64), got {values.type}", "bad_type")
        uv = values.to_numpy(zero_copy_only=False).reshape(-1, k)
    elif "u" in names and "v" in names:
        uv = np.stack([_float_values(table.column("u"), "u"), _float_values(table.column("v"), "v")], axis=1)
    else:
        raise _bad(
            f"params: the Arrow batch has no 'params' column (nor 'u' and 'v'); columns: {names}", "missing_column"
        )
    if uv.shape[0] == 0:
        raise _bad("params must not be empty", "empty_array")
    finite = np.isfinite(uv).all(axis=1)
    if not finite.all():
        first = int(np.argmin(finite))
        raise _bad(f"params: row {first} is not finite ({uv[first].tolist()})", "not_finite")
    return uv


_BOUNDARY = re.compile(r'boundary="?([^";]+)"?', re.IGNORECASE)
_NAME = re.compile(rb'(?:^|;)\s*name="([^"]*)"', re.IGNORECASE | re.MULTILINE)


def _multipart(body: bytes, content_type: str) -> dict[str, memoryview]:
    """The parts of a ``multipart/form-data`` body by name (views into ``body``, no copies)."""
    m = _BOUNDARY.search(content_type)
    if m is None:
        raise _bad("the multipart Content-Type has no boundary", "invalid_multipart", "body")
    delim = b"--" + m.group(1).encode("latin-1")
    view = memoryview(body)
    parts: dict[str, memoryview] = {}
    pos = body.find(delim)
    if pos < 0:
        raise _bad("the multipart body holds no part", "invalid_multipart", "body")
    while True:
        pos += len(delim)
        if body[pos : pos + 2] == b"--":
            break
        head_end = body.find(b"\r\n\r\n", pos)
        nxt = body.find(b"\r\n" + delim, pos)
        if head_end < 0 or nxt < 0 or head_end > nxt:
            raise _bad("the multipart body is truncated or malformed", "invalid_multipart", "body")
        name = _NAME.search(body[pos:head_end])
        if name is not None:
            parts[name.group(1).decode("utf-8", "replace")] = view[head_end + 4 : nxt]
        pos = nxt + 2
    return parts


def read_request(body: bytes, content_type: str, max_points: int) -> tuple[bytes, np.ndarray]:
    """A binary evaluate request: (the request's JSON without params, the checked (n, k) params).

    Raises:
        InvalidInput: 422 naming ``params``, ``request`` or ``body`` and the rule (never anything else).
    """
    kind = request_kind(content_type)
    if kind == "arrow":
        table = _read_stream(body, "body", max_points)
        meta = table.schema.metadata or {}
        raw = meta.get(REQUEST_KEY.encode())
        if raw is None:
            raise _bad(
                f"the Arrow stream's schema metadata has no {REQUEST_KEY!r} key (the request's JSON)",
                "missing_metadata",
                "request",
            )
        request = bytes(raw)
    else:
        parts = _multipart(body, content_type)
        if "request" not in parts:
            raise _bad("the multipart body has no 'request' part (the request's JSON)", "missing_part", "request")
        if "params" not in parts:
            raise _bad("the multipart body has no 'params' part (an Arrow IPC stream)", "missing_part", "params")
        request = bytes(parts["request"])
        table = _read_stream(parts["params"], "params", max_points)
    try:
        spec = orjson.loads(request)
    except orjson.JSONDecodeError as exc:
        raise _bad(f"request: not JSON ({exc})", "invalid_body", "request") from None
    if isinstance(spec, dict) and "params" in spec:
        raise _bad("request: params come in the Arrow column, not in the JSON", "params_twice", "params")
    return request, params_of(table, max_points)


# ---------------------------------------------------------------------------------------------- routes


def _no_edge() -> Edge:
    """An endpoint's ``Edge`` outside a worker (never reached: ``service.offload`` passes the real one)."""
    return Edge()


#: an endpoint parameter receiving the request's ``Edge`` (filled by ``service.offload.serve``).
EdgeDep = Annotated[Edge, Depends(_no_edge)]

_BINARY = {"type": "string", "format": "binary"}


def arrow_content() -> dict[str, Any]:
    """The OpenAPI ``content`` entry of an Arrow answer."""
    return {
        ARROW_STREAM: {
            "schema": {
                **_BINARY,
                "description": "an Arrow IPC stream, one record batch: a column per array field of the JSON answer "
                "(fixed_size_list<double>[k] for (n, k), double for (n,)); the other fields as JSON in the schema "
                f"metadata under {ANSWER_KEY!r}",
            }
        }
    }


def arrow_responses(description: str) -> dict[int | str, dict[str, Any]]:
    """The OpenAPI ``responses`` entry of a route that answers Arrow: its 200 in both media types."""
    return {
        200: {"description": description, "content": arrow_content()},
    }


def arrow_request_body() -> dict[str, Any]:
    """The ``openapi_extra`` of a route that takes its params in Arrow: the request body's two more media types."""
    return {
        "requestBody": {
            "content": {
                ARROW_STREAM: {
                    "schema": {
                        **_BINARY,
                        "description": "an Arrow IPC stream, uncompressed (zstd or lz4 record batches answer 422 "
                        "compressed_body): a 'params' column (fixed_size_list<double>[2], or [3] barycentric (u, v, w) "
                        "for a triangle; a fixed_shape_tensor of shape [2] or [3] is read as its storage) or 'u' and "
                        "'v' double columns, no nulls, in one or more record batches; the request without params as "
                        f"JSON in the schema metadata under {REQUEST_KEY!r}",
                    }
                },
                "multipart/form-data": {
                    "schema": {
                        "type": "object",
                        "required": ["request", "params"],
                        "properties": {
                            "request": {"type": "string", "description": "the request without params (JSON)"},
                            "params": {
                                **_BINARY,
                                "description": "an Arrow IPC stream with the params column (as above)",
                            },
                        },
                    },
                    "encoding": {"request": {"contentType": "application/json"}},
                },
            }
        }
    }


# ---------------------------------------------------------------------------------------------- other array routes


def _net_columns(items: list[dict[str, Any]]) -> dict[str, Any]:
    """Nets (patches or curves) as one ``poles`` column of all their poles concatenated (each net's poles in
    its own order: i along u outer, then j along v), and a ``weights`` column (1.0 for a non-rational net) when
    any net is rational; each net keeps everything else and says where its poles are: ``poles_offset`` (first
    row), ``poles_shape`` ([nu, nv] of a patch, [n] of a curve) and ``rational``."""
    rows: list[np.ndarray] = []
    weights: list[np.ndarray] = []
    rational = False
    offset = 0
    nets = []
    for item in items:
        poles = np.asarray(item.get("poles", []), dtype=np.float64)
        shape = list(poles.shape[:-1])
        flat = poles.reshape(-1, 3)
        w = item.get("weights")
        rational = rational or w is not None
        weights.append(np.ones(len(flat)) if w is None else np.asarray(w, dtype=np.float64).reshape(-1))
        rows.append(flat)
        net = {k: v for k, v in item.items() if k not in ("poles", "weights")}
        net.update(poles_offset=offset, poles_shape=shape, rational=w is not None)
        nets.append(net)
        offset += len(flat)
    out: dict[str, Any] = {"nets": nets, "poles": np.concatenate(rows) if rows else np.zeros((0, 3))}
    if rational:
        out["weights"] = np.concatenate(weights)
    return out


def route_answer(path: str, payload: dict[str, Any]) -> tuple[dict[str, Any], tuple[str, ...]]:
    """A JSON answer of an array route other than ``/v1/evaluate`` as (payload, columns) for ``arrow_body``.

    - ``/v1/crosscheck``: ``deviation_map.u``, ``.v``, ``.points``, ``.deviation`` (no columns without a map);
    - ``/v1/operations/project``: ``params``, ``points``, ``distances``;
    - ``/v1/operations/isocurve`` (the curves) and the operations that return nets (``patches``): ``poles``
      and ``weights`` as in ``_net_columns``, the nets' other fields in the metadata in place of the list.
    """
    if path == "/v1/crosscheck":
        return payload, ("deviation_map.u", "deviation_map.v", "deviation_map.points", "deviation_map.deviation")
    if path == "/v1/operations/project":
        return payload, ("params", "points", "distances")
    key = "curves" if path == "/v1/operations/isocurve" else "patches"
    items = payload.get(key)
    if not isinstance(items, list):
        return payload, ()
    nets = _net_columns(items)
    out = {**payload, key: nets["nets"], "poles": nets["poles"]}
    if "weights" in nets:
        out["weights"] = nets["weights"]
    return out, ("poles", "weights")
