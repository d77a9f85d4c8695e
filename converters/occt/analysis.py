"""OCCT's own surface analysis, as second opinions: curvatures (``GeomLProp_SLProps``), foot points
(``GeomAPI_ProjectPointOnSurf``) and distances to a shape (``BRepExtrema_DistShapeShape``)."""

from __future__ import annotations

from typing import Any

import numpy as np
from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeVertex
from OCP.BRepExtrema import BRepExtrema_DistShapeShape
from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
from OCP.GeomLProp import GeomLProp_SLProps
from OCP.gp import gp_Dir, gp_Pnt

from ..core.bspline import BSplineSurface
from ._errors import occt_door
from .geom import _as_surface, _params

__all__ = ["curvatures", "project_points", "shape_distances"]


@occt_door
def curvatures(
    s_or_geom: BSplineSurface | Any, u: np.ndarray, v: np.ndarray, tolerance: float = 1e-9
) -> dict[str, Any]:
    """Curvatures by ``GeomLProp_SLProps`` (order 2), one call per point.

    Returns:
        ``{gaussian, mean, k1, k2: (k,), dir1, dir2, normal: (k, 3), defined: (k,) bool, umbilic: (k,) bool}``;
        ``k1`` is OCCT's ``MaxCurvature`` and ``dir1`` its ``MaxCurvatureDirection``; NaN where OCCT reports
        the curvature undefined.
    """
    g = _as_surface(s_or_geom)
    uu, vv = _params(u, v)
    props = GeomLProp_SLProps(g, 2, tolerance)
    k = uu.size
    out = {name: np.full(k, np.nan) for name in ("gaussian", "mean", "k1", "k2")}
    vec = {name: np.full((k, 3), np.nan) for name in ("dir1", "dir2", "normal")}
    defined = np.zeros(k, dtype=bool)
    umbilic = np.zeros(k, dtype=bool)
    d1, d2 = gp_Dir(), gp_Dir()
    for i, (a, b) in enumerate(zip(uu.tolist(), vv.tolist(), strict=True)):
        props.SetParameters(a, b)
        if not props.IsCurvatureDefined():
            continue
        defined[i] = True
        out["gaussian"][i] = props.GaussianCurvature()
        out["mean"][i] = props.MeanCurvature()
        out["k1"][i] = props.MaxCurvature()
        out["k2"][i] = props.MinCurvature()
        if props.IsNormalDefined():
            vec["normal"][i] = props.Normal().Coord()
        if props.IsUmbilic():
            umbilic[i] = True
            continue
        props.CurvatureDirections(d1, d2)
        vec["dir1"][i] = d1.Coord()
        vec["dir2"][i] = d2.Coord()
    return {**out, **vec, "defined": defined, "umbilic": umbilic}


@occt_door
def project_points(s_or_geom: BSplineSurface | Any, points: np.ndarray) -> dict[str, np.ndarray]:
    """``GeomAPI_ProjectPointOnSurf`` per point (its nearest extremum, ``LowerDistance``).

    Returns:
        ``{params: (k, 2), points: (k, 3), distances: (k,), found: (k,) bool}``; NaN where OCCT finds nothing.
    """
    g = _as_surface(s_or_geom)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    k = pts.shape[0]
    params = np.full((k, 2), np.nan)
    feet = np.full((k, 3), np.nan)
    dist = np.full(k, np.nan)
    found = np.zeros(k, dtype=bool)
    u0, u1, v0, v1 = g.Bounds()
    proj = GeomAPI_ProjectPointOnSurf()
    for i, (x, y, z) in enumerate(pts.tolist()):
        proj.Init(gp_Pnt(x, y, z), g, u0, u1, v0, v1)
        if proj.NbPoints() == 0:
            continue
        a, b = proj.LowerDistanceParameters()
        params[i] = (a, b)
        feet[i] = proj.NearestPoint().Coord()
        dist[i] = proj.LowerDistance()
        found[i] = True
    return {"params": params, "points": feet, "distances": dist, "found": found}


@occt_door
def shape_distances(shape: Any, points: np.ndarray) -> np.ndarray:
    """Distance from each point to an OCCT shape (``BRepExtrema_DistShapeShape``, vertex to shape), (k,)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    out = np.empty(pts.shape[0])
    for i, (x, y, z) in enumerate(pts.tolist()):
        vertex = BRepBuilderAPI_MakeVertex(gp_Pnt(x, y, z)).Vertex()
        ext = BRepExtrema_DistShapeShape(vertex, shape)
        out[i] = ext.Value() if ext.IsDone() else np.nan
    return out
