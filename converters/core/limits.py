"""Named limits of the geometry layer: kernel limits and the sizes surfbridge accepts.

Every limit is checked at its boundary (accepted at the value, refused just beyond with its problem code) in
``tests/test_limits.py``, against OCCT's own figure through OCP where the kernel has one: ``MAX_DEGREE`` is
``Geom_*::MaxDegree()`` and OCCT's constructors stop there too; ``MIN_WEIGHT`` lies above ``gp::Resolution()``,
``MIN_KNOT_SPACING`` above OCCT's knot rule (one ulp), ``MIN_MODEL_SIZE`` and ``MIN_LENGTH`` above
``Precision::Confusion()``, ``MAX_COORDINATE`` below ``Precision::Infinite()``; ``MAX_DERIVATIVE_ORDER`` is
also the door's (``converters.occt.evaluate``). The refusals per kind and per field are in
``tests/test_bspline.py``, ``tests/test_bezier.py`` and the construction tests; over HTTP in
``tests/test_hostile.py`` and ``tests/test_service.py`` (``MIN_MODEL_SIZE`` is enforced by the service,
``service/engine.py``). Request sizes (parameter pairs per evaluation, cost budgets) are the service's
``Settings``, not limits of the geometry.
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
    "MAX_KNOT",
    "MIN_KNOT_RANGE",
    "MAX_DERIVATIVE_ORDER",
    "MAX_CHECK_SAMPLES",
    "MIN_MODEL_SIZE",
    "MIN_LENGTH",
]

#: OCCT's Geom_BSplineSurface::MaxDegree() and Geom_BezierSurface::MaxDegree() (and the curves').
MAX_DEGREE = 25
#: poles along one parameter direction.
MAX_POLES_PER_DIRECTION = 1000
#: poles in one surface, all directions together.
MAX_POLES = 250_000
#: |coordinate| of any pole (model units).
MAX_COORDINATE = 1.0e9
#: smallest accepted weight (weights must be > 0; OCCT's own floor, gp::Resolution(), is DBL_MIN ~2.2e-308).
MIN_WEIGHT = 1.0e-9
#: largest accepted max(weight) / min(weight) in one surface.
MAX_WEIGHT_RATIO = 1.0e9
#: distinct knots closer than this, relative to the knot span of the vector, are refused.
MIN_KNOT_SPACING = 1.0e-9
#: |knot| of any knot vector: every knot range (last - first) is then finite (knots near 1e308 overflowed it).
MAX_KNOT = 1.0e9
#: smallest knot range relative to max(1, |knot|): a narrower range keeps too few digits of the parameter.
MIN_KNOT_RANGE = 1.0e-9
#: highest derivative order served by /v1/evaluate.
MAX_DERIVATIVE_ORDER = 2
#: samples per direction in a cross-check grid.
MAX_CHECK_SAMPLES = 200
#: smallest model size (bounding-box diagonal of the control points) sent to OCCT: below it the
#: kernel's own absolute tolerances (1e-7) swallow the geometry (faces without triangulation).
MIN_MODEL_SIZE = 1.0e-5
#: smallest radius / semi-axis of the analytic kinds (same reason).
MIN_LENGTH = 1.0e-5
#: faces of one model (import answers and export requests).
MAX_MODEL_FACES = 5000
#: holes of one face.
MAX_FACE_HOLES = 1000
#: curves of one loop.
MAX_LOOP_CURVES = 1000
