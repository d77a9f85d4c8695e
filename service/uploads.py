"""Upload bytes checked in Python before any reader sees them: STEP and IGES layout, size and complexity.

OCCT's exchange readers crash on some malformed input (STEP nested ~100k parentheses deep) and spend
seconds on huge entity counts, so every upload is checked here, in the server process and without
the kernel, against the limits in ``Settings``: a violation answers 422 naming ``file``.

STEP (ISO 10303-21): the ``ISO-10303-21;`` start, a ``HEADER;`` section and a ``DATA;`` section each
closed by ``ENDSEC;``, the ``END-ISO-10303-21;`` end, at most ``max_step_entities`` instances and
parentheses nested at most ``max_step_depth`` deep (strings and comments excluded), balanced.
The checks run in the worker that reads the file (the ``import`` job), never on the server's event loop;
they are linear in the file's size (16 MiB of adversarial text is refused in well under a second).
IGES: 80-column records (section letter in column 73, sequence number in 74-80), section letters S, G,
D, P, T in order, the T record's counts, and at most
``max_iges_entities`` directory entries.
"""

from __future__ import annotations

import asyncio
import hashlib
import re
import threading
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import numpy as np

from surfbridge.converters.core.errors import InvalidInput

__all__ = ["UploadLimits", "sniff_format", "check_step", "check_iges", "check_upload", "CrashMemory", "run_upload"]

#: a string literal or a comment, whichever starts first (one left-to-right pass: an apostrophe inside a
#: comment starts no string, and ``/*`` inside a string starts no comment). A quote inside a string is
#: written '' (two strings back to back here, the same for the checks). Linear time: an unterminated string
#: or comment runs to the end of the text instead of being retried from every later start (the lazy
#: ``/\*.*?\*/`` was quadratic on ``/* `` x 20,000: 9 s).
_STEP_STRING_OR_COMMENT = re.compile(rb"'[^']*(?:'|\Z)|/\*(?:.*?\*/|.*\Z)", re.S)
_STEP_ENTITY = re.compile(rb"#\s*\d+\s*=")
_FIELD = ("file",)


@dataclass(frozen=True)
class UploadLimits:
    """The upload limits (taken from ``Settings``)."""

    max_step_entities: int = 200_000
    max_step_depth: int = 64
    max_iges_entities: int = 200_000

    @classmethod
    def from_settings(cls, settings: Any) -> UploadLimits:
        return cls(settings.max_step_entities, settings.max_step_depth, settings.max_iges_entities)


def _refuse(message: str, code: str) -> InvalidInput:
    return InvalidInput(message, code=code, field=_FIELD)


def sniff_format(data: bytes) -> str:
    """'step', 'iges' or 'brep' from the file's first bytes.

    Raises:
        InvalidInput: ``bad_file`` when the bytes are neither.
    """
    head = data[:4096].lstrip()
    if head.startswith(b"ISO-10303-21"):
        return "step"
    first = data.split(b"\n", 1)[0].rstrip(b"\r")
    if len(first) >= 73 and first[72:73] == b"S":
        return "iges"
    if b"CASCADE Topology V" in head[:200]:
        return "brep"
    raise _refuse(
        "the upload is neither STEP (starts with ISO-10303-21), IGES (S in column 73 of line 1) nor OCCT BREP "
        "(CASCADE Topology)",
        "bad_file",
    )


def _max_depth(text: bytes) -> tuple[int, int]:
    """(deepest parenthesis nesting, final balance) of ``text`` (strings and comments already removed)."""
    arr = np.frombuffer(text, dtype=np.uint8)
    step = (arr == 0x28).view(np.int8) - (arr == 0x29).view(np.int8)
    if step.size == 0:
        return 0, 0
    depth = np.cumsum(step, dtype=np.int32)
    if depth.min() < 0:
        return int(depth.max()), -1
    return int(depth.max()), int(depth[-1])


def check_step(data: bytes, limits: UploadLimits) -> None:
    """Refuse STEP bytes whose layout is broken or whose complexity is over the limits.

    Raises:
        InvalidInput: ``malformed_step`` (layout) or ``step_too_complex`` (entities, nesting), field ``file``.
    """
    # strings and comments: a bounded number (each costs a Python call below)
    tokens = data.count(b"'") // 2 + data.count(b"/*")
    if tokens > 4 * limits.max_step_entities + 1000:
        raise _refuse(
            f"the STEP file holds about {tokens} strings and comments, over the limit of "
            f"{4 * limits.max_step_entities + 1000} (4 per entity instance)",
            "step_too_complex",
        )
    unterminated: list[bytes] = []

    def blank(m: re.Match[bytes]) -> bytes:
        text = m.group(0)
        if text[:1] == b"'":
            if len(text) == 1 or text[-1:] != b"'":
                unterminated.append(b"string")
            return b"''"
        if not text.endswith(b"*/") or len(text) < 4:
            unterminated.append(b"comment")
        return b" "

    body = _STEP_STRING_OR_COMMENT.sub(blank, data)
    if unterminated:
        raise _refuse(
            f"the STEP file has an unterminated {unterminated[0].decode()} (a truncated or damaged file)",
            "malformed_step",
        )
    text = body.lstrip()
    if not text.startswith(b"ISO-10303-21"):
        raise _refuse("a STEP file starts with ISO-10303-21;", "malformed_step")
    compact = text.translate(None, b" \t\r\n\f\v")
    for token in (b"HEADER;", b"DATA;", b"ENDSEC;"):
        if token not in compact:
            raise _refuse(f"the STEP file has no {token.decode()} (a truncated or damaged file)", "malformed_step")
    if not compact.rstrip().endswith(b"END-ISO-10303-21;"):
        raise _refuse("the STEP file does not end with END-ISO-10303-21; (a truncated file)", "malformed_step")
    h, d = compact.find(b"HEADER;"), compact.find(b"DATA;")
    if not h < d or compact.find(b"ENDSEC;", h) > d or compact.rfind(b"ENDSEC;") < d:
        raise _refuse("the STEP file's HEADER and DATA sections must each end with ENDSEC;", "malformed_step")
    depth, balance = _max_depth(body)
    if depth > limits.max_step_depth:
        raise _refuse(
            f"parentheses are nested {depth} deep, over the limit of {limits.max_step_depth}", "step_too_complex"
        )
    if balance != 0:
        raise _refuse("the STEP file's parentheses do not balance (a truncated or damaged file)", "malformed_step")
    count = 0
    for _ in _STEP_ENTITY.finditer(body):
        count += 1
        if count > limits.max_step_entities:
            raise _refuse(
                f"the STEP file holds more than {limits.max_step_entities} entity instances", "step_too_complex"
            )
    if count == 0:
        raise _refuse("the STEP file's DATA section holds no entity instance", "malformed_step")


def check_iges(data: bytes, limits: UploadLimits) -> None:
    """Refuse IGES bytes whose fixed-format layout is broken or whose entity count is over the limit.

    Every record is 80 columns with its section letter in column 73; sections come in the order
    S, G, D, P and the single T record at the end counts the records of each.

    Raises:
        InvalidInput: ``malformed_iges`` (layout) or ``iges_too_complex`` (entities), field ``file``.
    """
    lines = data.splitlines()
    if len(lines) == 1 and len(data) % 80 == 0:  # records without line breaks
        lines = [data[i : i + 80] for i in range(0, len(data), 80)]
    while lines and not lines[-1].strip():
        lines.pop()
    if not lines or any(len(line) != 80 for line in lines):
        raise _refuse(
            "IGES records must be 80 columns (section letter in column 73, sequence number in 74-80)",
            "malformed_iges",
        )
    letters = bytes(line[72] for line in lines)
    if b"C" in letters:
        raise _refuse("compressed IGES is not supported", "malformed_iges")
    m = re.fullmatch(rb"(S*)(G+)(D+)(P+)T", letters)
    if m is None:
        raise _refuse("IGES sections must be S, G, D, P, then one T record (a truncated file?)", "malformed_iges")
    actual = tuple(len(g) for g in m.groups())
    counts = re.fullmatch(rb"S\s*(\d+)G\s*(\d+)D\s*(\d+)P\s*(\d+)\s*", lines[-1][:72])
    if counts is None or tuple(int(c) for c in counts.groups()) != actual or actual[2] % 2:
        raise _refuse(
            f"the IGES T record does not match the {actual} S/G/D/P records (a truncated or damaged file)",
            "malformed_iges",
        )
    if actual[2] // 2 > limits.max_iges_entities:
        raise _refuse(
            f"the IGES file holds {actual[2] // 2} entities, over the limit of {limits.max_iges_entities}",
            "iges_too_complex",
        )


def check_upload(data: bytes, fmt: str | None, limits: UploadLimits) -> str:
    """Check an exchange upload before any reader sees it; returns its format ('step', 'iges' or 'brep').

    Raises:
        InvalidInput: an empty upload (``bad_file``), a format mismatch, or a layout/complexity rule.
    """
    if not data or not data.strip():
        raise _refuse("the upload is empty", "bad_file")
    fmt = fmt or sniff_format(data)
    if fmt == "step":
        check_step(data, limits)
    elif fmt == "iges":
        check_iges(data, limits)
    elif fmt == "brep":
        if b"CASCADE Topology V" not in data[:4096]:
            raise _refuse("not an OCCT BREP file (no 'CASCADE Topology' header)", "bad_file")
    else:  # pragma: no cover - the route's pattern allows step, iges and brep only
        raise _refuse(f"unknown exchange format {fmt!r}", "unknown_format")
    return fmt


class CrashMemory:
    """Fingerprints (SHA-256) of uploads that crashed the reader, the most recent ``capacity`` of them: the same
    bytes sent again are refused at once, without costing another worker. Thread-safe."""

    def __init__(self, capacity: int = 10_000) -> None:
        self.capacity = capacity
        self._seen: OrderedDict[str, int | None] = OrderedDict()
        self._lock = threading.Lock()

    def remember(self, digest: str, exitcode: int | None) -> None:
        with self._lock:
            self._seen[digest] = exitcode
            self._seen.move_to_end(digest)
            while len(self._seen) > self.capacity:
                self._seen.popitem(last=False)

    def crashed(self, digest: str) -> bool:
        with self._lock:
            return digest in self._seen

    def __len__(self) -> int:
        return len(self._seen)


def _unreadable(message: str) -> InvalidInput:
    return InvalidInput(message, code="unreadable_file", field=_FIELD)


async def run_upload(pool: Any, memory: CrashMemory, name: str, kwargs: dict[str, Any]) -> Any:
    """Run a job reading the upload ``kwargs["data"]`` on the pool (waiting on the event loop).

    A kernel fault of the worker while it reads the file answers 422 ``unreadable_file`` naming ``file`` (the
    file is what crashed the reader) and its fingerprint is remembered: the same bytes are then refused at
    once. Any other crash stays 500.

    Raises:
        InvalidInput: ``unreadable_file``, or the job's own refusals (layout checks, ...).
    """
    from .pool import WorkerCrashed

    data: bytes = kwargs["data"]
    # hashlib releases the GIL on large buffers: the event loop keeps serving while 16 MiB are hashed
    digest = await asyncio.to_thread(lambda: hashlib.sha256(data).hexdigest())
    if memory.crashed(digest):
        raise _unreadable("this file crashed the reader before (same SHA-256); it cannot be read")
    try:
        return await pool.arun(name, kwargs)
    except WorkerCrashed as exc:
        if not exc.kernel_fault:
            raise
        memory.remember(digest, exc.exitcode)
        raise _unreadable(
            f"the file crashed the reader (worker exit code {exc.exitcode}); it passed the layout checks but "
            "cannot be read"
        ) from exc
