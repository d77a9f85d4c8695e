"""Named limits of the geometry layer: kernel limits and the sizes surfbridge accepts.

Kernel limits (``MAX_DEGREE``) are checked against OCCT in ``tests/test_limits.py``.
"""

from __future__ import annotations

__all__ = [
    "MAX_DEGREE",
    "MAX_POLES_PER_DIRECTION",
    "MAX_POLES",
    "MAX_COORDINATE",
    "MIN_WEIGHT",
    "MAX_WEIGHT_RATIO",
    "MIN_KNOT_SPACING",
    "MAX_EVAL_POINTS",
    "MAX_DERIVATIVE_ORDER",
    "MAX_CHECK_SAMPLES",
    "MIN_MODEL_SIZE",
    "MIN_LENGTH",
]

#: OCCT's Geom_BSplineSurface::MaxDegree() and Geom_BezierSurface::MaxDegree().
MAX_DEGREE = 25
#: poles along one parameter direction.
MAX_POLES_PER_DIRECTION = 1000
#: poles in one surface, all directions together.
MAX_POLES = 250_000
#: |coordinate| of any pole (model units).
MAX_COORDINATE = 1.0e9
#: smallest accepted weight (weights must be > 0; OCCT's own gp::Resolution is ~1e-290).
MIN_WEIGHT = 1.0e-9
#: largest accepted max(weight) / min(weight) in one surface.
MAX_WEIGHT_RATIO = 1.0e9
#: distinct knots closer than this, relative to the knot span of the vector, are refused.
MIN_KNOT_SPACING = 1.0e-9
#: parameter pairs in one evaluation request (params list or nu*nv grid).
MAX_EVAL_POINTS = 4_000_000
#: highest derivative order served by /v1/evaluate.
MAX_DERIVATIVE_ORDER = 2
#: samples per direction in a cross-check grid.
MAX_CHECK_SAMPLES = 200
#: smallest model size (bounding-box diagonal of the control points) sent to OCCT: below it the
#: kernel's own absolute tolerances (1e-7) swallow the geometry (faces without triangulation).
MIN_MODEL_SIZE = 1.0e-5
#: smallest radius / semi-axis of the analytic kinds (same reason).
MIN_LENGTH = 1.0e-5
