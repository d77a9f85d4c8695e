"""OCCT oracles for surfaces through data: OCCT's own interpolation of the same points or sections.

Three geometry types, each answering one distance per sample ``(u, v)``:

``bspline_interpolation`` (exact, pass/fail)
    The same collocation problem solved by OCCT: ``BSplCLib::Interpolate`` on the same flat knots
    and parameters, column by column and then row by row (``data``: a point grid), or — for
    skinning (``sections``) — the sections made compatible by OCCT's ``GeomFill_SectionGenerator``
    (its profiler elevates and merges knots independently of surfbridge) and their pole columns
    interpolated in homogeneous form (``Interpolate`` with weights). The resulting
    ``Geom_BSplineSurface`` is evaluated (``D0``) at the same parameters and compared with the native
    points. OCCT's profiler maps every section to one common range and rescales the weights of
    rational sections; the range is mapped back affinely and each section's weights are rescaled to
    surfbridge's homogeneous convention (``section_first_weights``: the first weight of each
    compatible section; a rational curve's weights are defined only up to a factor, and the factor
    changes the homogeneous interpolant between the sections).
``points_to_bspline`` (informative)
    ``GeomAPI_PointsToBSplineSurface::Interpolate(points, ParType)``: OCCT's bicubic C2 interpolation
    of the same points, with OCCT's own parametrization (``Approx_ChordLength``, ``Approx_Centripetal``
    or ``Approx_IsoParametric``, the latter for ``uniform``) and knots; neither can be imposed, so the
    surfaces agree at the data points only. The figure is the distance from each native sample to
    OCCT's surface (``GeomAPI_ProjectPointOnSurf``), not a parameter-wise difference.
``skinning`` (informative)
    ``GeomFill_AppSurf`` with ``GeomFill_SectionGenerator`` (the machinery of
    ``BRepOffsetAPI_ThruSections``), given the same section parameters (``KnownParameters``) and
    ``DegMin = DegMax = u_degree``. AppSurf's sections run along its V direction; it approximates
    across the sections with its own knots and OCCT's rescaled weights, so between sections it
    agrees only when those coincide with surfbridge's (non-rational sections, K <= u_degree). AppSurf
    fails for u_degree 1 (OCCT builds ruled skins another way), so that case is refused here and the
    skinning construction does not ask for it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from OCP.Approx import Approx_ParametrizationType
from OCP.BSplCLib import BSplCLib
from OCP.Geom import Geom_BSplineSurface
from OCP.GeomAbs import GeomAbs_Shape
from OCP.GeomAPI import GeomAPI_PointsToBSplineSurface, GeomAPI_ProjectPointOnSurf
from OCP.GeomFill import GeomFill_AppSurf, GeomFill_Line, GeomFill_SectionGenerator
from OCP.gp import gp_Pnt

from ...core.basis import compress_knots
from ...core.curves import BSplineCurve
from ...core.errors import InvalidInput, KernelError
from .. import _compat
from .._errors import occt_door
from ..geom import curve_to_geom

__all__ = ["ORACLES", "bspline_interpolation", "points_to_bspline", "skinning"]

#: parametrization name -> OCCT's Approx_ParametrizationType
_PARTYPE = {
    "chord_length": Approx_ParametrizationType.Approx_ChordLength,
    "centripetal": Approx_ParametrizationType.Approx_Centripetal,
    "uniform": Approx_ParametrizationType.Approx_IsoParametric,
}


def _interpolate(
    degree: int, flat: np.ndarray, params: np.ndarray, data: np.ndarray, weights: np.ndarray | None
) -> Any:
    """``BSplCLib::Interpolate`` of one row of points (and weights): poles (n, 3) and weights (n,)."""
    n = int(params.size)
    if flat.size != n + degree + 1:
        raise InvalidInput(
            f"{flat.size} flat knots for {n} parameters and degree {degree}", code="bad_oracle", field=("u_flat_knots",)
        )
    poles = _compat.points_1d(data)
    contact = _compat.ints_1d(np.zeros(n, dtype=np.int64))
    fn = _compat.static(BSplCLib, "Interpolate")
    if weights is None:
        status = fn(degree, _compat.reals_1d(flat), _compat.reals_1d(params), contact, poles)
        w_out = None
    else:
        warr = _compat.reals_1d(weights)
        status = fn(degree, _compat.reals_1d(flat), _compat.reals_1d(params), contact, poles, warr)
        w_out = _compat.read_reals_1d(warr)
    problem = int(status[0]) if isinstance(status, tuple) else int(status)
    if problem != 0:
        raise KernelError(f"BSplCLib::Interpolate failed (pivot {problem})", code="occt_not_done")
    return _compat.read_points_1d(poles), w_out


def _surface(
    poles: np.ndarray, weights: np.ndarray | None, u_flat: np.ndarray, v_flat: np.ndarray, p: int, q: int
) -> Geom_BSplineSurface:
    uk, um = compress_knots(u_flat)
    vk, vm = compress_knots(v_flat)
    args = (_compat.reals_1d(uk), _compat.reals_1d(vk), _compat.ints_1d(um), _compat.ints_1d(vm), p, q)
    if weights is None:
        return Geom_BSplineSurface(_compat.points_2d(poles), *args)
    return Geom_BSplineSurface(_compat.points_2d(poles), _compat.reals_2d(weights), *args)


def _values(g: Any, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    out = np.empty((u.size, 3))
    p = gp_Pnt()
    for k, (a, b) in enumerate(zip(u.tolist(), v.tolist(), strict=True)):
        g.D0(a, b, p)
        out[k] = (p.X(), p.Y(), p.Z())
    return out


def _sections(geometry: dict[str, Any]) -> list[BSplineCurve]:
    raw = geometry.get("sections")
    if not isinstance(raw, list) or len(raw) < 2 or not all(isinstance(c, BSplineCurve) for c in raw):
        raise InvalidInput("sections: a list of at least 2 curves is required", code="bad_oracle", field=("sections",))
    return list(raw)


def _profile(curves: Sequence[BSplineCurve]) -> tuple[GeomFill_SectionGenerator, int, np.ndarray, float, float]:
    """OCCT's common profile: the generator, degree, flat knots and the common range."""
    gen = GeomFill_SectionGenerator()
    for c in curves:
        gen.AddCurve(curve_to_geom(c))
    gen.Perform(1e-12)
    nk = gen.NbKnots()
    knots = _compat.reals_1d(np.zeros(nk))
    mults = _compat.ints_1d(np.zeros(nk, dtype=np.int64))
    gen.KnotsAndMults(knots, mults)
    k, m = _compat.read_reals_1d(knots), np.array([mults.Value(i) for i in range(1, nk + 1)], dtype=np.int64)
    return gen, int(gen.Degree()), np.repeat(k, m), float(k[0]), float(k[-1])


# ----------------------------------------------------------------- the oracles
@occt_door
def bspline_interpolation(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """The same interpolation solved by OCCT (``BSplCLib::Interpolate``); |OCCT(u, v) - native(u, v)| per sample.

    Geometry fields: ``u_degree``, ``u_flat_knots``, ``u_params`` and either ``data`` ((nu, nv, 3) points)
    with ``v_degree``, ``v_flat_knots``, ``v_params``, or ``sections`` (curve specs) with optional
    ``section_first_weights``.
    """
    p = int(geometry["u_degree"])
    u_flat = np.asarray(geometry["u_flat_knots"], dtype=np.float64)
    u_par = np.asarray(geometry["u_params"], dtype=np.float64)
    if "data" in geometry:
        data = np.asarray(geometry["data"], dtype=np.float64)
        q = int(geometry["v_degree"])
        v_flat = np.asarray(geometry["v_flat_knots"], dtype=np.float64)
        v_par = np.asarray(geometry["v_params"], dtype=np.float64)
        nu, nv = data.shape[:2]
        tmp = np.empty_like(data)
        for j in range(nv):
            tmp[:, j], _ = _interpolate(p, u_flat, u_par, data[:, j], None)
        net = np.empty_like(data)
        for i in range(nu):
            net[i], _ = _interpolate(q, v_flat, v_par, tmp[i], None)
        g = _surface(net, None, u_flat, v_flat, p, q)
        return np.linalg.norm(_values(g, np.asarray(u, float), np.asarray(v, float)) - points, axis=-1)  # type: ignore[no-any-return]
    curves = _sections(geometry)
    gen, q, v_flat, v0, v1 = _profile(curves)
    n_v = v_flat.size - q - 1
    rational = any(c.rational for c in curves)
    first = geometry.get("section_first_weights")
    poles = np.empty((len(curves), n_v, 3))
    weights = np.ones((len(curves), n_v))
    for k in range(len(curves)):
        arr = _compat.points_1d(np.zeros((n_v, 3)))
        warr = _compat.reals_1d(np.ones(n_v))
        gen.Poles(k + 1, arr)
        gen.Weights(k + 1, warr)
        poles[k] = _compat.read_points_1d(arr)
        weights[k] = _compat.read_reals_1d(warr)
        target = 1.0 if first is None else float(first[k])
        weights[k] *= target / weights[k, 0]
    net = np.empty_like(poles)
    net_w = np.empty_like(weights)
    for j in range(n_v):
        net[:, j], w_out = _interpolate(p, u_flat, u_par, poles[:, j], weights[:, j] if rational else None)
        net_w[:, j] = 1.0 if w_out is None else w_out
    g = _surface(net, net_w if rational else None, u_flat, v_flat, p, q)
    vv = v0 + np.asarray(v, float) * (v1 - v0)
    return np.linalg.norm(_values(g, np.asarray(u, float), vv) - points, axis=-1)  # type: ignore[no-any-return]


def _project(g: Any, points: np.ndarray) -> np.ndarray:
    """Distance from each point to OCCT's surface (``GeomAPI_ProjectPointOnSurf::LowerDistance``).

    Where OCCT finds no orthogonal projection (a point beyond the boundary), the distance to the nearest
    of 101 x 101 OCCT points on the surface is used instead (an upper bound).
    """
    out = np.empty(points.shape[0])
    proj = GeomAPI_ProjectPointOnSurf()
    u0, u1, v0, v1 = g.Bounds()
    cloud: np.ndarray | None = None
    for k, p in enumerate(points):
        proj.Init(gp_Pnt(*(float(c) for c in p)), g, u0, u1, v0, v1)
        if proj.NbPoints() > 0:
            out[k] = proj.LowerDistance()
            continue
        if cloud is None:
            uu, vv = np.meshgrid(np.linspace(u0, u1, 101), np.linspace(v0, v1, 101), indexing="ij")
            cloud = _values(g, uu.ravel(), vv.ravel())
        out[k] = float(np.linalg.norm(cloud - p, axis=-1).min())
    return out


@occt_door
def points_to_bspline(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """OCCT's own bicubic interpolation of ``points`` (its parametrization and knots); projection distances."""
    data = np.asarray(geometry["points"], dtype=np.float64)
    par = geometry.get("parametrization", "chord_length")
    if par not in _PARTYPE:
        raise InvalidInput(f"unknown parametrization {par!r}", code="bad_oracle", field=("parametrization",))
    algo = GeomAPI_PointsToBSplineSurface()
    algo.Interpolate(_compat.points_2d(data), _PARTYPE[par])
    if not algo.IsDone():
        raise KernelError("GeomAPI_PointsToBSplineSurface::Interpolate did not finish", code="occt_not_done")
    return _project(algo.Surface(), np.asarray(points, dtype=np.float64))


@occt_door
def skinning(geometry: dict[str, Any], u: np.ndarray, v: np.ndarray, points: np.ndarray) -> np.ndarray:
    """``GeomFill_AppSurf`` through the same sections at the same u_k; |OCCT(v', u) - native(u, v)| per sample
    (AppSurf's sections run along its V; v' maps [0, 1] onto OCCT's common profile range)."""
    curves = _sections(geometry)
    p = int(geometry["u_degree"])
    gen, _, _, v0, v1 = _profile(curves)
    gen.SetParam(_compat.hreals_1d([float(x) for x in geometry["u_params"]]))
    if p < 2:
        raise InvalidInput(
            "GeomFill_AppSurf does not build degree 1 across the sections (OCCT skins those as ruled surfaces)",
            code="bad_oracle",
            field=("u_degree",),
        )
    app = GeomFill_AppSurf(p, p, 1e-12, 1e-12, 0, True)
    app.SetContinuity(GeomAbs_Shape.GeomAbs_C1 if p == 2 else GeomAbs_Shape.GeomAbs_C2)  # default C2 needs p >= 3
    app.Perform(GeomFill_Line(len(curves)), gen, False)
    if not app.IsDone():
        raise KernelError("GeomFill_AppSurf did not finish", code="occt_not_done")
    ud, vd, nup, nvp, nuk, nvk = app.SurfShape()
    poles = _compat.points_2d(np.zeros((nup, nvp, 3)))
    weights = _compat.reals_2d(np.ones((nup, nvp)))
    uk, vk = _compat.reals_1d(np.zeros(nuk)), _compat.reals_1d(np.zeros(nvk))
    um, vm = _compat.ints_1d(np.zeros(nuk, dtype=np.int64)), _compat.ints_1d(np.zeros(nvk, dtype=np.int64))
    app.Surface(poles, weights, uk, vk, um, vm)  # copies out; reading SurfPoles() & co. aborted OCP 8.0.1
    g = Geom_BSplineSurface(poles, weights, uk, vk, um, vm, ud, vd)
    vv = v0 + np.asarray(v, float) * (v1 - v0)
    return np.linalg.norm(_values(g, vv, np.asarray(u, float)) - points, axis=-1)  # type: ignore[no-any-return]


ORACLES: dict[str, Callable[[dict[str, Any], np.ndarray, np.ndarray, np.ndarray], np.ndarray]] = {
    "bspline_interpolation": bspline_interpolation,
    "points_to_bspline": points_to_bspline,
    "skinning": skinning,
}
