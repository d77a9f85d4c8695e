"""Input checks shared by every construction: arrays, finiteness, degrees, weights, knots."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import limits
from .errors import InvalidInput

__all__ = [
    "as_float_array",
    "check_points",
    "check_weights",
    "check_degree",
    "check_pole_grid",
    "check_tolerance",
    "number_field",
    "point_field",
    "choice_field",
    "check_nder",
    "check_knot_values",
    "frozen",
    "read_only",
]


def read_only(a: np.ndarray) -> np.ndarray:
    """``a`` as a C-contiguous read-only array of its own dtype (copied only when not contiguous)."""
    out = np.ascontiguousarray(a)
    out.setflags(write=False)
    return out


def frozen(a: np.ndarray) -> np.ndarray:
    """A read-only float64 copy of ``a``."""
    out = np.array(a, dtype=np.float64, copy=True)
    out.setflags(write=False)
    return out


def as_float_array(value: Any, field: Sequence[str | int], ndim: int | None = None) -> np.ndarray:
    """Convert ``value`` to a float64 array, refusing ragged, non-numeric and non-finite input."""
    try:
        arr = np.asarray(value, dtype=np.float64)
    except (ValueError, TypeError) as exc:
        raise InvalidInput(
            "must be a rectangular array of numbers (ragged or non-numeric input)",
            code="ragged_array",
            field=field,
        ) from exc
    if ndim is not None and arr.ndim != ndim:
        raise InvalidInput(
            f"must be a {ndim}-dimensional array, got {arr.ndim} dimension(s) with shape {arr.shape}",
            code="bad_shape",
            field=field,
        )
    if arr.size == 0:
        raise InvalidInput("must not be empty", code="empty_array", field=field)
    bad = ~np.isfinite(arr)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise InvalidInput(
            f"must be finite (NaN or infinity at index {list(idx)})",
            code="not_finite",
            field=tuple(field) + idx[:1],
        )
    return arr


def check_points(value: Any, field: Sequence[str | int], ndim: int) -> np.ndarray:
    """A grid of 3-D points with ``ndim`` index dimensions plus the coordinate axis."""
    arr = as_float_array(value, field, ndim=ndim + 1)
    if arr.shape[-1] != 3:
        raise InvalidInput(f"points must have 3 coordinates, got {arr.shape[-1]}", code="bad_shape", field=field)
    too_big = np.abs(arr) > limits.MAX_COORDINATE
    if too_big.any():
        idx = tuple(int(i) for i in np.argwhere(too_big)[0])
        raise InvalidInput(
            f"coordinate magnitude must be <= {limits.MAX_COORDINATE:g} (index {list(idx)})",
            code="coordinate_too_large",
            field=tuple(field) + idx[:1],
        )
    return arr


def check_weights(value: Any, shape: tuple[int, ...], field: Sequence[str | int]) -> np.ndarray:
    """Weights of the given shape, all > 0 and within the accepted ratio."""
    arr = as_float_array(value, field, ndim=len(shape))
    if arr.shape != shape:
        raise InvalidInput(
            f"weights must have shape {list(shape)} to match the poles, got {list(arr.shape)}",
            code="shape_mismatch",
            field=field,
        )
    low = arr < limits.MIN_WEIGHT
    if low.any():
        idx = tuple(int(i) for i in np.argwhere(low)[0])
        raise InvalidInput(
            f"weights must be > 0 (at least {limits.MIN_WEIGHT:g}); got {arr[idx]:g} at index {list(idx)}",
            code="weight_not_positive",
            field=tuple(field) + idx[:1],
        )
    ratio = float(arr.max() / arr.min())
    if ratio > limits.MAX_WEIGHT_RATIO:
        raise InvalidInput(
            f"max(weight)/min(weight) must be <= {limits.MAX_WEIGHT_RATIO:g}, got {ratio:g}",
            code="weight_ratio_too_large",
            field=field,
        )
    return arr


def check_degree(value: Any, field: Sequence[str | int]) -> int:
    """A degree in 1..MAX_DEGREE."""
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise InvalidInput("degree must be an integer", code="bad_type", field=field)
    deg = int(value)
    if not 1 <= deg <= limits.MAX_DEGREE:
        raise InvalidInput(
            f"degree must be between 1 and {limits.MAX_DEGREE} (OCCT's maximum), got {deg}",
            code="degree_out_of_range",
            field=field,
        )
    return deg


def check_pole_grid(value: Any, field: Sequence[str | int] = ("poles",)) -> np.ndarray:
    """A (nu, nv, 3) grid of poles within the pole-count limits."""
    poles = check_points(value, field, ndim=2)
    nu, nv = poles.shape[:2]
    if nu > limits.MAX_POLES_PER_DIRECTION or nv > limits.MAX_POLES_PER_DIRECTION or nu * nv > limits.MAX_POLES:
        raise InvalidInput(
            f"at most {limits.MAX_POLES_PER_DIRECTION} poles per direction and {limits.MAX_POLES} in all; "
            f"got {nu} x {nv}",
            code="too_many_poles",
            field=field,
        )
    return poles


def check_tolerance(value: Any, field: Sequence[str | int] = ("tolerance",)) -> float | None:
    """An optional requested tolerance: None, or a positive finite number."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InvalidInput("tolerance must be a number", code="bad_tolerance", field=field)
    tol = float(value)
    if not np.isfinite(tol) or tol <= 0.0:
        raise InvalidInput("tolerance must be a positive finite number", code="bad_tolerance", field=field)
    return tol


def number_field(value: Any, name: str, positive: bool = False) -> float:
    """A finite real number (not a bool) with |x| <= ``limits.MAX_COORDINATE``; with ``positive`` a
    length >= ``limits.MIN_LENGTH``.

    Raises:
        InvalidInput: ``bad_type``, ``not_finite``, ``not_positive``, ``length_too_small`` or
            ``coordinate_too_large``.
    """
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InvalidInput(f"{name} must be a number, got {type(value).__name__}", code="bad_type", field=(name,))
    x = float(value)
    if not math.isfinite(x):
        raise InvalidInput(f"{name} must be finite", code="not_finite", field=(name,))
    if positive and x <= 0.0:
        raise InvalidInput(f"{name} must be > 0, got {x!r}", code="not_positive", field=(name,))
    if positive and x < limits.MIN_LENGTH:
        raise InvalidInput(
            f"{name} must be >= {limits.MIN_LENGTH:g} (OCCT's absolute tolerances are 1e-7), got {x!r}",
            code="length_too_small",
            field=(name,),
        )
    if abs(x) > limits.MAX_COORDINATE:
        raise InvalidInput(f"|{name}| must be <= {limits.MAX_COORDINATE:g}", code="coordinate_too_large", field=(name,))
    return x


def point_field(value: Any, name: str) -> np.ndarray:
    """A read-only [x, y, z] of finite numbers within ``limits.MAX_COORDINATE``.

    Raises:
        InvalidInput: ``ragged_array``, ``bad_shape``, ``not_finite`` or ``coordinate_too_large``.
    """
    arr = as_float_array(value, (name,), ndim=1)
    if arr.shape != (3,):
        raise InvalidInput(f"{name} must be [x, y, z], got {arr.size} values", code="bad_shape", field=(name,))
    if np.any(np.abs(arr) > limits.MAX_COORDINATE):
        raise InvalidInput(
            f"coordinates of {name} must be <= {limits.MAX_COORDINATE:g}", code="coordinate_too_large", field=(name,)
        )
    return frozen(arr)


def choice_field(value: Any, name: str, options: Sequence[str]) -> str:
    """One of ``options``.

    Raises:
        InvalidInput: ``unknown_method`` naming the known options.
    """
    if not isinstance(value, str) or value not in options:
        raise InvalidInput(
            f"{name} must be one of {', '.join(options)}, got {value!r}", code="unknown_method", field=(name,)
        )
    return value


def check_nder(nder: Any) -> int:
    """A derivative order 0..limits.MAX_DERIVATIVE_ORDER.

    Raises:
        InvalidInput: ``bad_derivative_order``.
    """
    if (
        isinstance(nder, bool)
        or not isinstance(nder, int | np.integer)
        or not 0 <= int(nder) <= limits.MAX_DERIVATIVE_ORDER
    ):
        raise InvalidInput(
            f"nder must be an integer between 0 and {limits.MAX_DERIVATIVE_ORDER}, got {nder!r}",
            code="bad_derivative_order",
            field=("nder",),
        )
    return int(nder)


def check_knot_values(knots: np.ndarray, field: Sequence[str | int]) -> np.ndarray:
    """Knot values (finite, sorted or not) within ``limits.MAX_KNOT``, whose range (last - first) is at least
    ``limits.MIN_KNOT_RANGE`` x max(1, |knot|): the range and every parameter in it are then finite numbers
    with digits to spare (knots near 1e308 overflowed the range to infinity).

    Raises:
        InvalidInput: ``knot_too_large`` naming the first knot over the limit, or ``knot_range_too_small``.
    """
    big = np.abs(knots) > limits.MAX_KNOT
    if big.any():
        i = int(np.flatnonzero(big)[0])
        raise InvalidInput(
            f"|knot| must be <= {limits.MAX_KNOT:g}, got {float(knots[i]):.17g}",
            code="knot_too_large",
            field=(*field, i),
        )
    if knots.size >= 2:
        scale = max(1.0, float(np.max(np.abs(knots))))
        span = float(knots[-1] - knots[0])
        if 0.0 < span < limits.MIN_KNOT_RANGE * scale:
            raise InvalidInput(
                f"the knot range {span:.3g} must be at least {limits.MIN_KNOT_RANGE:g} x max(1, |knot|) "
                f"= {limits.MIN_KNOT_RANGE * scale:.3g} (too few digits of the parameter are left)",
                code="knot_range_too_small",
                field=tuple(field),
            )
    return knots
