"""OCCT oracles: ``GeomFill_BSplineCurves`` (Stretch and Coons styles) on the four boundaries of a Coons patch.

Informative only (math-spec §7.4): OCCT's styles are not the textbook bilinear Coons patch.
``GeomFill_StretchStyle`` blends poles with index-uniform factors (i-1)/(N-1): it equals the
Boolean sum (7.1.4) when every boundary's Greville abscissae are uniform (Bézier boundaries, or
degree 1 with uniform knots). ``GeomFill_CoonsStyle`` blends with the cubic Hermite F0/F1 written
in Bernstein coefficients of the pole count: for Bézier boundaries it is the Boolean sum with F0, F1
in place of 1-t, t (no derivative data); it needs 4 poles per side (curves are degree-elevated).

Geometry: ``{"type": "geomfill_coons", "style": "stretch" | "coons", "at_u0", "at_u1", "at_v0",
"at_v1": curve objects, "measure": "parameter" (default) | "projection"}``. The four curves are
passed to OCCT as the closed loop at_v0, at_u1, reversed at_v1, reversed at_u0 (OCCT's Arrange
then gives CC1 = at_v0, CC2 = at_u1, CC3 = at_v1, CC4 = at_u0), so OCCT's surface has the same
parametrization as the Coons patch on [0, 1]² (its edges are the curves, checked in
tests/test_coons.py). ``measure = "parameter"`` answers |native(u, v) - OCCT(u, v)| at the same
parameters; ``"projection"`` the distance from each native point to OCCT's surface
(``GeomAPI_ProjectPointOnSurf``), a shape difference that ignores parametrization.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from OCP.Geom import Geom_BSplineSurface
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.GeomFill import GeomFill_BSplineCurves, GeomFill_FillingStyle
from OCP.gp import gp_Pnt

from ...constructions.coons import CoonsBilinear, reversed_curve
from ...core.curves import BSplineCurve
from ...core.errors import InvalidInput
from .._errors import occt_door
from ..geom import curve_to_geom, from_geom

__all__ = ["ORACLES", "geomfill_surface"]

_STYLES = {
    "stretch": GeomFill_FillingStyle.GeomFill_StretchStyle,
    "coons": GeomFill_FillingStyle.GeomFill_CoonsStyle,
}
#: GeomFill_CoonsStyle refuses sides with fewer poles.
_COONS_MIN_POLES = 4


def _boundaries(geometry: dict[str, Any]) -> dict[str, BSplineCurve]:
    names = ("at_u0", "at_u1", "at_v0", "at_v1")
    curves = {}
    for name in names:
        if not isinstance(geometry.get(name), BSplineCurve):
            raise InvalidInput(f"{name}: a curve is required", code="bad_oracle", field=(name,))
        curves[name] = geometry[name]
    # the Coons kind re-parametrizes, orients and snaps the corners (OCCT's Arrange wants 1e-7)
    patch = CoonsBilinear(at_u0=curves["at_u0"], at_u1=curves["at_u1"], at_v0=curves["at_v0"], at_v1=curves["at_v1"])
    return {name: getattr(patch, name) for name in names}


@occt_door
def _geomfill(geometry: dict[str, Any]) -> Geom_BSplineSurface:
    style = geometry.get("style", "stretch")
    if style not in _STYLES:
        raise InvalidInput(
            f"style must be one of {sorted(_STYLES)}, got {style!r}", code="unknown_style", field=("style",)
        )
    c = _boundaries(geometry)
    if style == "coons":
        for name, curve in c.items():
            while curve.poles.shape[0] < _COONS_MIN_POLES:
                curve = curve.elevated(curve.degree + 1)
            c[name] = curve
    loop = (c["at_v0"], c["at_u1"], reversed_curve(c["at_v1"]), reversed_curve(c["at_u0"]))
    fill = GeomFill_BSplineCurves(*(curve_to_geom(x) for x in loop), _STYLES[style])
    return fill.Surface()


def geomfill_surface(geometry: dict[str, Any]) -> Any:
    """OCCT's GeomFill surface of the geometry, read back as a numpy ``BSplineSurface``.

    Raises:
        InvalidInput: unknown style, missing or inconsistent curves.
        KernelError: OCCT refused the curves.
    """
    return from_geom(_geomfill(geometry))


@occt_door
def _distances(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    g = _geomfill(geometry)
    measure = geometry.get("measure", "parameter")
    u = np.asarray(u, dtype=np.float64).ravel()
    v = np.asarray(v, dtype=np.float64).ravel()
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if measure == "parameter":
        p = gp_Pnt()
        out = np.empty(u.size)
        for k, (a, b) in enumerate(zip(u.tolist(), v.tolist(), strict=True)):
            g.D0(a, b, p)
            out[k] = np.linalg.norm(pts[k] - (p.X(), p.Y(), p.Z()))
        return out
    if measure == "projection":
        out = np.empty(pts.shape[0])
        for k, (x, y, z) in enumerate(pts.tolist()):
            proj = GeomAPI_ProjectPointOnSurf(gp_Pnt(x, y, z), g)
            out[k] = proj.LowerDistance() if proj.NbPoints() > 0 else np.inf
        return out
    raise InvalidInput(
        f'measure must be "parameter" or "projection", got {measure!r}', code="unknown_measure", field=("measure",)
    )


def geomfill_coons(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Per-sample distances between the native Coons points and OCCT's GeomFill surface (see module doc)."""
    return _distances(geometry, u, v, points)


ORACLES: dict[str, Any] = {"geomfill_coons": geomfill_coons}
