"""The one table from a surface ``kind`` to its class, and ``build`` from an API surface object."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .constructions.coons import CoonsBicubic, CoonsBilinear, CoonsBiquintic
from .constructions.curved_knot import CurvedKnotSurface
from .constructions.ffd import FFDSurface
from .constructions.function import FunctionSurface
from .constructions.interpolation import InterpolationSurface, SkinningSurface
from .constructions.quadrics import EllipsoidSurface, HemisphereSurface, SphereOctantSurface, SphereSurface
from .constructions.revolution import RevolutionSurface, TorusSurface
from .constructions.translational import TranslationalSurface
from .constructions.triangular import TriangularBezierSurface
from .constructions.tspline import TSplineSurface
from .constructions.tspline_skinning import TSplineSkinningSurface
from .core.bezier import BezierSurface
from .core.bspline import BSplineSurface
from .core.errors import InvalidInput
from .core.surface import Surface

__all__ = ["KINDS", "build"]

#: kind -> class; every class has ``from_spec`` and ``to_spec``.
KINDS: dict[str, type[Any]] = {
    "bezier": BezierSurface,
    "bspline": BSplineSurface,
    "function": FunctionSurface,
    "translational": TranslationalSurface,
    "coons_bilinear": CoonsBilinear,
    "coons_bicubic": CoonsBicubic,
    "coons_biquintic": CoonsBiquintic,
    "revolution": RevolutionSurface,
    "torus": TorusSurface,
    "sphere_octant": SphereOctantSurface,
    "hemisphere": HemisphereSurface,
    "sphere": SphereSurface,
    "ellipsoid": EllipsoidSurface,
    "interpolation": InterpolationSurface,
    "skinning": SkinningSurface,
    "tspline": TSplineSurface,
    "tspline_skinning": TSplineSkinningSurface,
    "curved_knot": CurvedKnotSurface,
    "ffd": FFDSurface,
    "triangular_bezier": TriangularBezierSurface,
}


def build(spec: Mapping[str, Any]) -> Surface:
    """Construct the surface described by an API surface object (validated by its class).

    Raises:
        InvalidInput: unknown ``kind`` or a rule of the kind's definition broken.
    """
    if not isinstance(spec, Mapping):
        raise InvalidInput("a surface must be a JSON object with a 'kind'", code="bad_type", field=())
    kind = spec.get("kind")
    cls = KINDS.get(kind) if isinstance(kind, str) else None
    if cls is None:
        raise InvalidInput(
            f"unknown surface kind {kind!r}; known kinds: {', '.join(sorted(KINDS))}",
            code="unknown_kind",
            field=("kind",),
        )
    surface: Surface = cls.from_spec(spec)
    return surface
