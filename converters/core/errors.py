"""The exception tree of surfbridge's geometry layer.

::

    SurfbridgeError                 base of everything raised on purpose
    ├── InvalidInput (ValueError)   an input breaks a stated rule; carries `code` and `field`
    │   └── OutOfDomain             a parameter lies outside the surface's domain
    ├── KernelError                 OCCT failed on input that passed validation (a missing rule)
    └── Unsupported                 a valid request this build cannot serve (e.g. no cadquery)

`field` is a path of keys and indices relative to the object being validated, e.g.
``("u_knots", 3)``; the service prefixes it with the request's own location.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["SurfbridgeError", "InvalidInput", "OutOfDomain", "KernelError", "Unsupported", "prefixed"]

FieldPath = tuple[str | int, ...]


class SurfbridgeError(Exception):
    """Base class: every error surfbridge raises on purpose."""

    code = "surfbridge_error"

    def __init__(self, message: str, *, code: str | None = None, field: Sequence[str | int] = ()) -> None:
        super().__init__(message)
        self.message = message
        if code is not None:
            self.code = code
        self.field: FieldPath = tuple(field)

    def __reduce__(self) -> tuple[object, ...]:
        # keep code and field across process boundaries (the service's worker pool pickles errors)
        return (_rebuild, (type(self), self.message, self.code, self.field))

    def __str__(self) -> str:
        where = ".".join(str(p) for p in self.field)
        return f"{where}: {self.message}" if where else self.message


class InvalidInput(SurfbridgeError, ValueError):
    """An input violates a documented rule (shape, finiteness, knot order, weights, degree ...)."""

    code = "invalid_input"


class OutOfDomain(InvalidInput):
    """A parameter value lies outside the surface's parameter domain."""

    code = "out_of_domain"


class KernelError(SurfbridgeError):
    """OCCT raised or returned a failure status on input that passed validation."""

    code = "kernel_error"


class Unsupported(SurfbridgeError):
    """A request that is valid but not available in this installation."""

    code = "unsupported"


def _rebuild(cls: type[SurfbridgeError], message: str, code: str, field: FieldPath) -> SurfbridgeError:
    return cls(message, code=code, field=field)


def prefixed(err: SurfbridgeError, *prefix: str | int) -> SurfbridgeError:
    """Return ``err`` with ``prefix`` prepended to its field path (mutates and returns it)."""
    err.field = tuple(prefix) + err.field
    return err
