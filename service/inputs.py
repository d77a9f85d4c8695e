"""Inputs of the command line and of batch work: JSON objects read from files, request bodies validated
through the API's request models (so that the CLI and ``surfbridge batch`` accept and refuse exactly what
the HTTP routes do), and a SPEC.json unwrapped to its surface or model."""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from surfbridge.converters.core.errors import InvalidInput
from surfbridge.schema import locate

__all__ = ["json_type", "parse_object", "validate_request", "unwrap_spec"]

Model = TypeVar("Model", bound=BaseModel)


def json_type(value: Any) -> str:
    """The JSON name of a parsed value's type (``array``, ``string``, ...)."""
    names = {list: "array", str: "string", bool: "boolean", int: "number", float: "number", type(None): "null"}
    return names.get(type(value), type(value).__name__)


def parse_object(text: str | bytes, field: str, where: str) -> dict[str, Any]:
    """``text`` as a JSON object.

    Raises:
        InvalidInput: ``invalid_json`` (not JSON, not UTF-8, nested too deeply) or ``not_an_object``, naming ``field``.
    """
    try:
        value = json.loads(text)
    except (ValueError, RecursionError) as exc:  # JSONDecodeError and UnicodeDecodeError are ValueErrors
        reason = "nested too deeply" if isinstance(exc, RecursionError) else str(exc)
        raise InvalidInput(f"{where} is not JSON ({reason})", code="invalid_json", field=(field,)) from None
    if not isinstance(value, dict):
        raise InvalidInput(
            f"{where} holds a JSON {json_type(value)}, not an object", code="not_an_object", field=(field,)
        )
    return value


def unwrap_spec(raw: dict[str, Any]) -> Any:
    """A SPEC.json object as the surface object it holds, or ``{"model": ...}``: the object itself, its
    ``surface`` field when it is a request body (``surface`` and no ``kind``), its ``model`` field, or the
    object as a model when it has ``bodies`` (what ``surfbridge import`` writes)."""
    if "surface" in raw and "kind" not in raw:
        return raw["surface"]
    if "model" in raw and "kind" not in raw and "bodies" not in raw:
        return {"model": raw["model"]}
    if "bodies" in raw and "kind" not in raw:
        return {"model": raw}
    return raw


def validate_request(model: type[Model], body: Mapping[str, Any]) -> Model:
    """``body`` validated by the API's request ``model``.

    Raises:
        InvalidInput: the first schema error, coded like the API's (``schema_<pydantic type>``) and naming
        the field like the API's ``field`` (e.g. ``surface.u_mults``, ``u_increse``).
    """
    try:
        return model.model_validate(body)
    except ValidationError as exc:
        errors = exc.errors()
        first = errors[0]
        more = f" (and {len(errors) - 1} more error{'s' if len(errors) > 2 else ''})" if len(errors) > 1 else ""
        raise InvalidInput(
            f"{first['msg']}{more}", code=f"schema_{first['type']}", field=locate(first["loc"]) or ("body",)
        ) from None
