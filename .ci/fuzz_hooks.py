"""Schemathesis hooks of the CI fuzzing run (.ci/fuzz.sh, SCHEMATHESIS_HOOKS): the JSON Lines media types of
``POST /v1/batch``, whose schema is one line's, are written as one line of JSON (a list as one line each)."""

from __future__ import annotations

import json
from typing import Any

import schemathesis


@schemathesis.serializer("application/jsonl", "application/x-ndjson", "application/json-lines", "application/ndjson")
def json_lines(ctx: Any, value: Any) -> bytes:
    items = value if isinstance(value, list) else [value]
    return "".join(json.dumps(item, allow_nan=False) + "\n" for item in items).encode()
