"""OCCT's second opinions for the cross-check: analytic surfaces and OCCT's own algorithms.

``oracle(geometry, u, v, points)`` answers one distance per sample. Each submodule contributes a
table ``ORACLES: {type: fn(geometry, u, v, points) -> distances}``; this module merges them.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ...core.errors import InvalidInput
from . import analytic, fitting, geomfill

__all__ = ["oracle", "ORACLES"]

ORACLES: dict[str, Any] = {**analytic.ORACLES, **geomfill.ORACLES, **fitting.ORACLES}


def oracle(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distances between ``points`` (the native evaluation at (u, v)) and OCCT's version of ``geometry``.

    Raises:
        InvalidInput: unknown geometry type.
    """
    kind = geometry.get("type")
    fn = ORACLES.get(kind) if isinstance(kind, str) else None
    if fn is None:
        raise InvalidInput(f"no OCCT oracle for {kind!r}", code="unknown_oracle", field=("type",))
    return np.asarray(fn(geometry, np.asarray(u), np.asarray(v), np.asarray(points)), dtype=np.float64)
