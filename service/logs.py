"""Structured request logs: one JSON (or text) line per request on the ``surfbridge`` logger.

Each request's line carries ``ts``, ``level``, ``request_id``, ``method``, ``path``, ``status``,
``duration_ms``, the problem ``code`` for error answers and the ``worker_pid`` / ``job`` of the worker
that ran it. Request bodies are never logged.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from datetime import UTC, datetime
from typing import Any

__all__ = ["REQUEST_FIELDS", "JsonFormatter", "TextFormatter", "configure", "log_request"]

log = logging.getLogger("surfbridge")

#: the extra fields of a request line, in order.
REQUEST_FIELDS = ("request_id", "method", "path", "status", "duration_ms", "code", "worker_pid", "job")


def _ts(record: logging.LogRecord) -> str:
    return datetime.fromtimestamp(record.created, UTC).isoformat(timespec="milliseconds").replace("+00:00", "Z")


class JsonFormatter(logging.Formatter):
    """One JSON object per line: ts, level, logger, message, and the request fields when present."""

    def format(self, record: logging.LogRecord) -> str:
        out: dict[str, Any] = {
            "ts": _ts(record),
            "level": record.levelname.lower(),
            "logger": record.name,
            "message": record.getMessage(),
        }
        for key in REQUEST_FIELDS:
            value = getattr(record, key, None)
            if value is not None:
                out[key] = value
        if record.exc_info:
            out["exc"] = self.formatException(record.exc_info)
        return json.dumps(out, default=str)


class TextFormatter(logging.Formatter):
    """A human-readable line: ts level message key=value ..."""

    def format(self, record: logging.LogRecord) -> str:
        extras = " ".join(f"{k}={getattr(record, k)}" for k in REQUEST_FIELDS if getattr(record, k, None) is not None)
        line = f"{_ts(record)} {record.levelname.lower():7s} {record.getMessage()}"
        line = f"{line} {extras}" if extras else line
        if record.exc_info:
            line += "\n" + self.formatException(record.exc_info)
        return line


def configure(fmt: str = "json", level: str = "info") -> None:
    """Send the ``surfbridge`` logger's records to stderr as ``fmt`` ('json' or 'text') lines."""
    if fmt not in ("json", "text"):
        raise ValueError(f"log format must be json or text, got {fmt!r}")
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(JsonFormatter() if fmt == "json" else TextFormatter())
    root = logging.getLogger("surfbridge")
    for old in list(root.handlers):
        root.removeHandler(old)
    root.addHandler(handler)
    root.setLevel(level.upper())
    root.propagate = False


def log_request(
    request_id: str,
    method: str,
    path: str,
    status: int,
    started: float,
    code: str | None = None,
    info: dict[str, Any] | None = None,
) -> None:
    """Log one finished request (``started`` from ``time.monotonic()``)."""
    info = info or {}
    level = logging.ERROR if status >= 500 else logging.INFO
    log.log(
        level,
        "%s %s %d",
        method,
        path,
        status,
        extra={
            "request_id": request_id,
            "method": method,
            "path": path,
            "status": status,
            "duration_ms": round(1e3 * (time.monotonic() - started), 3),
            "code": code,
            "worker_pid": info.get("worker_pid"),
            "job": info.get("job"),
        },
    )
