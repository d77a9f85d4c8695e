"""OCCT oracles: OCCT's own analytic surfaces (sphere, torus, surface of revolution; ellipsoid via the sphere).

Each entry of ``ORACLES`` is ``fn(geometry, u, v, points) -> distances``, one per native sample:

* ``sphere`` ``{center, radius}`` -> ``Geom_SphericalSurface``; ``torus`` ``{center, axis?, major_radius,
  minor_radius}`` -> ``Geom_ToroidalSurface``: the distance OCCT's projection
  (``GeomAPI_ProjectPointOnSurf::LowerDistance``, analytic extrema for these surfaces) reports for
  every native point.
* ``revolution`` ``{generatrix, axis_origin, axis_direction}`` -> ``Geom_SurfaceOfRevolution`` of the
  generatrix as a ``Geom_BSplineCurve`` about a ``gp_Ax1``. The construction's v is mapped affinely
  onto the curve's parameter range; the rotation angle is *read off the native point* (the signed
  angle about the axis between OCCT's curve point C(t) and the point, both projected onto the
  plane normal to the axis), OCCT evaluates its surface at (angle, t), and the answer is the
  distance between that and the native point. That is an upper bound of the distance to OCCT's
  surface and does not reuse surfbridge's rational angle map.
* ``ellipsoid`` ``{center, radii: [a, b, c]}``: OCCT has no ellipsoid; the point is mapped by
  diag(1/a, 1/b, 1/c) onto the unit ``Geom_SphericalSurface`` and projected there. The distance d'
  found there times max(a, b, c) bounds the true distance from above (the nearest point on the unit
  sphere maps back onto the ellipsoid, and the map stretches by at most max(a, b, c)).

An empty projection (OCCT found no extremum) reports ``inf``, which fails the check.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from OCP.Geom import (
    Geom_SphericalSurface,
    Geom_Surface,
    Geom_SurfaceOfRevolution,
    Geom_ToroidalSurface,
)
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.gp import gp_Ax1, gp_Ax3, gp_Dir, gp_Pnt

from ...core.curves import BSplineCurve
from ...core.errors import InvalidInput
from .._errors import occt_door
from ..geom import curve_to_geom

__all__ = ["ORACLES", "sphere_distances", "torus_distances", "revolution_distances", "ellipsoid_distances"]


def _vec(geometry: dict[str, Any], key: str, default: Any = None) -> np.ndarray:
    value = geometry.get(key, default)
    arr = np.asarray(value, dtype=np.float64)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise InvalidInput(f"oracle geometry needs {key} = [x, y, z]", code="bad_oracle", field=(key,))
    return arr


def _positive(geometry: dict[str, Any], key: str) -> float:
    x = float(geometry.get(key, float("nan")))
    if not (math.isfinite(x) and x > 0.0):
        raise InvalidInput(f"oracle geometry needs {key} > 0", code="bad_oracle", field=(key,))
    return x


def _ax3(center: np.ndarray, axis: np.ndarray) -> gp_Ax3:
    return gp_Ax3(gp_Pnt(*center.tolist()), gp_Dir(*axis.tolist()))


def _project(surface: Geom_Surface, points: np.ndarray) -> np.ndarray:
    """LowerDistance of OCCT's projection of every point (inf where OCCT found none)."""
    proj = GeomAPI_ProjectPointOnSurf()
    u0, u1, v0, v1 = surface.Bounds()
    proj.Init(surface, u0, u1, v0, v1)
    out = np.empty(points.shape[0])
    for k, p in enumerate(points.tolist()):
        proj.Perform(gp_Pnt(*p))
        out[k] = proj.LowerDistance() if proj.IsDone() and proj.NbPoints() > 0 else math.inf
    return out


@occt_door
def sphere_distances(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distances of ``points`` from OCCT's ``Geom_SphericalSurface`` {center, radius}."""
    center = _vec(geometry, "center", [0.0, 0.0, 0.0])
    surface = Geom_SphericalSurface(_ax3(center, np.array([0.0, 0.0, 1.0])), _positive(geometry, "radius"))
    return _project(surface, np.asarray(points, dtype=np.float64).reshape(-1, 3))


@occt_door
def torus_distances(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distances of ``points`` from OCCT's ``Geom_ToroidalSurface`` {center, axis, major_radius, minor_radius}."""
    center = _vec(geometry, "center", [0.0, 0.0, 0.0])
    axis = _vec(geometry, "axis", [0.0, 0.0, 1.0])
    surface = Geom_ToroidalSurface(
        _ax3(center, axis), _positive(geometry, "major_radius"), _positive(geometry, "minor_radius")
    )
    return _project(surface, np.asarray(points, dtype=np.float64).reshape(-1, 3))


@occt_door
def revolution_distances(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """|OCCT surface of revolution at (angle of the point, t(v)) − point| (see the module docstring)."""
    generatrix = geometry.get("generatrix")
    if not isinstance(generatrix, BSplineCurve):
        raise InvalidInput("a curve is required", code="bad_oracle", field=("generatrix",))
    curve = curve_to_geom(generatrix)
    origin = _vec(geometry, "axis_origin", [0.0, 0.0, 0.0])
    direction = _vec(geometry, "axis_direction", [0.0, 0.0, 1.0])
    axis = direction / np.linalg.norm(direction)
    surface = Geom_SurfaceOfRevolution(curve, gp_Ax1(gp_Pnt(*origin.tolist()), gp_Dir(*axis.tolist())))
    t0, t1 = curve.FirstParameter(), curve.LastParameter()
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    vv = np.asarray(v, dtype=np.float64).ravel()
    out = np.empty(pts.shape[0])
    for k in range(pts.shape[0]):
        t = min(max(t0 + float(vv[k]) * (t1 - t0), t0), t1)
        c = curve.Value(t)
        dc = np.array([c.X(), c.Y(), c.Z()]) - origin
        dp = pts[k] - origin
        rc = dc - (dc @ axis) * axis
        rp = dp - (dp @ axis) * axis
        angle = math.atan2(float(axis @ np.cross(rc, rp)), float(rc @ rp)) % (2.0 * math.pi)
        s = surface.Value(angle, t)
        out[k] = math.dist((s.X(), s.Y(), s.Z()), pts[k].tolist())
    return out


@occt_door
def ellipsoid_distances(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Upper bounds of the distances from the ellipsoid {center, radii} through OCCT's unit sphere."""
    center = _vec(geometry, "center", [0.0, 0.0, 0.0])
    radii = _vec(geometry, "radii")
    if np.any(radii <= 0.0):
        raise InvalidInput("oracle geometry needs radii > 0", code="bad_oracle", field=("radii",))
    unit = Geom_SphericalSurface(_ax3(np.zeros(3), np.array([0.0, 0.0, 1.0])), 1.0)
    scaled = (np.asarray(points, dtype=np.float64).reshape(-1, 3) - center) / radii
    return _project(unit, scaled) * float(radii.max())


ORACLES: dict[str, Callable[[dict[str, Any], np.ndarray, np.ndarray, np.ndarray], np.ndarray]] = {
    "sphere": sphere_distances,
    "torus": torus_distances,
    "revolution": revolution_distances,
    "ellipsoid": ellipsoid_distances,
}
