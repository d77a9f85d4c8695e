"""BSplineSurface <-> Geom_BSplineSurface, OCCT-side evaluation, and OCCT's own B-spline algorithms."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from OCP.Geom import Geom_BSplineCurve, Geom_BSplineSurface, Geom_Surface
from OCP.GeomLProp import GeomLProp_SLProps
from OCP.gp import gp_Pnt, gp_Vec

from ..core import limits
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput
from . import _compat
from ._errors import occt_door

__all__ = [
    "curve_to_geom",
    "to_geom",
    "from_geom",
    "evaluate",
    "normals",
    "increase_degree",
    "insert_knots",
    "segment",
]


@occt_door
def to_geom(s: BSplineSurface) -> Geom_BSplineSurface:
    """Build OCCT's ``Geom_BSplineSurface`` from the numpy value type (a new handle each call).

    Poles are Euclidean, weights separate, knots distinct with multiplicities, periodic flags passed
    through; the surface is rational iff ``s.weights`` is not None.

    Args:
        s: the surface (already validated by its constructor).

    Returns:
        A new ``Geom_BSplineSurface``.

    Raises:
        InvalidInput: ``s`` is not a BSplineSurface.
        KernelError: OCCT refused the data (a validation rule in ``converters.bspline`` is missing).
    """
    if not isinstance(s, BSplineSurface):
        raise InvalidInput(f"expected a BSplineSurface, got {type(s).__name__}", code="bad_type")
    poles = _compat.points_2d(s.poles)
    knots = (
        _compat.reals_1d(s.u_knots),
        _compat.reals_1d(s.v_knots),
        _compat.ints_1d(s.u_mults),
        _compat.ints_1d(s.v_mults),
    )
    flags = (s.u_degree, s.v_degree, bool(s.u_periodic), bool(s.v_periodic))
    if s.weights is None:
        return Geom_BSplineSurface(poles, *knots, *flags)
    return Geom_BSplineSurface(poles, _compat.reals_2d(s.weights), *knots, *flags)


@occt_door
def from_geom(g: Geom_BSplineSurface) -> BSplineSurface:
    """Read an OCCT B-spline surface into the numpy value type.

    Poles and weights are read element by element (``Pole(i, j)``, ``Weight(i, j)``); weights are None
    unless OCCT reports the surface rational in u or v.

    Args:
        g: a ``Geom_BSplineSurface``.

    Returns:
        The equivalent BSplineSurface (periodic flags as in OCCT).

    Raises:
        InvalidInput: ``g`` is not a Geom_BSplineSurface, or its data break one of surfbridge's rules
            (e.g. too many poles, knots too close); the code names the rule.
        KernelError: OCCT raised while being read.
    """
    if not isinstance(g, Geom_BSplineSurface):
        raise InvalidInput(f"expected a Geom_BSplineSurface, got {type(g).__name__}", code="bad_type")
    u_knots, u_mults = _compat.read_knots(g, "u")
    v_knots, v_mults = _compat.read_knots(g, "v")
    rational = bool(g.IsURational() or g.IsVRational())
    return BSplineSurface(
        int(g.UDegree()),
        int(g.VDegree()),
        u_knots,
        u_mults,
        v_knots,
        v_mults,
        _compat.read_poles(g),
        _compat.read_weights(g) if rational else None,
        bool(g.IsUPeriodic()),
        bool(g.IsVPeriodic()),
    )


def _as_surface(s_or_geom: Any) -> Geom_Surface:
    if isinstance(s_or_geom, BSplineSurface):
        return to_geom(s_or_geom)
    if isinstance(s_or_geom, Geom_Surface):
        return s_or_geom
    raise InvalidInput(
        f"expected a BSplineSurface or an OCCT Geom_Surface, got {type(s_or_geom).__name__}", code="bad_type"
    )


def _params(u: Any, v: Any) -> tuple[np.ndarray, np.ndarray]:
    uu = np.asarray(u, dtype=np.float64).ravel()
    vv = np.asarray(v, dtype=np.float64).ravel()
    if uu.shape != vv.shape:
        raise InvalidInput(
            f"u and v must have the same number of values, got {uu.size} and {vv.size}",
            code="length_mismatch",
            field=("params",),
        )
    if not (np.all(np.isfinite(uu)) and np.all(np.isfinite(vv))):
        raise InvalidInput("parameters must be finite", code="not_finite", field=("params",))
    return uu, vv


@occt_door
def evaluate(s_or_geom: BSplineSurface | Geom_Surface, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
    """Points and partial derivatives computed by OCCT (``Geom_Surface::D0/D1/D2``, one call per point).

    Points always come from ``D0``: the point ``D1``/``D2`` return along with the derivatives is less
    accurate (up to ~6e-13 x size for rational surfaces of degree 7-9, against ~1e-15 for ``D0``).
    OCCT extrapolates outside the parameter domain and wraps periodic directions; checking the
    parameters against the domain is the caller's job.

    Args:
        s_or_geom: a BSplineSurface (converted with ``to_geom``) or any OCCT ``Geom_Surface``.
        u, v: parameters, same length k (flattened).
        nder: highest total derivative order, 0..2.

    Returns:
        (k, nder+1, nder+1, 3) array, ``D[:, a, b] = d^{a+b} S / du^a dv^b``; entries with
        ``a + b > nder`` are zero.

    Raises:
        InvalidInput: nder outside 0..2, u and v of different lengths, non-finite parameters.
        KernelError: OCCT raised (e.g. an undefined derivative).
    """
    if isinstance(nder, bool) or not isinstance(nder, int | np.integer) or not 0 <= int(nder) <= 2:
        raise InvalidInput(f"nder must be 0, 1 or 2, got {nder!r}", code="bad_derivative_order", field=("nder",))
    nder = int(nder)
    g = _as_surface(s_or_geom)
    uu, vv = _params(u, v)
    out = np.zeros((uu.size, nder + 1, nder + 1, 3))
    if uu.size == 0:
        return out
    p, q = gp_Pnt(), gp_Pnt()
    du, dv, duu, dvv, duv = gp_Vec(), gp_Vec(), gp_Vec(), gp_Vec(), gp_Vec()
    rows: list[tuple[float, ...]] = []
    for a, b in zip(uu.tolist(), vv.tolist(), strict=True):
        g.D0(a, b, p)
        if nder == 0:
            rows.append(p.Coord())
        elif nder == 1:
            g.D1(a, b, q, du, dv)
            rows.append(p.Coord() + du.Coord() + dv.Coord())
        else:
            g.D2(a, b, q, du, dv, duu, dvv, duv)
            rows.append(p.Coord() + du.Coord() + dv.Coord() + duu.Coord() + duv.Coord() + dvv.Coord())
    table = np.array(rows, dtype=np.float64).reshape(uu.size, -1, 3)
    out[:, 0, 0] = table[:, 0]
    if nder >= 1:
        out[:, 1, 0], out[:, 0, 1] = table[:, 1], table[:, 2]
    if nder == 2:
        out[:, 2, 0], out[:, 1, 1], out[:, 0, 2] = table[:, 3], table[:, 4], table[:, 5]
    return out


@occt_door
def normals(
    s_or_geom: BSplineSurface | Geom_Surface, u: np.ndarray, v: np.ndarray, tolerance: float = 1e-9
) -> np.ndarray:
    """Unit normals computed by OCCT (``GeomLProp_SLProps``, first order).

    Args:
        s_or_geom: a BSplineSurface or any OCCT ``Geom_Surface``.
        u, v: parameters, same length k.
        tolerance: OCCT's resolution for the normal: the sine of the angle between du and dv below
            which the normal counts as undefined.

    Returns:
        (k, 3) unit vectors along du x dv; the zero vector where OCCT reports the normal undefined
        (a collapsed edge or parallel first derivatives).

    Raises:
        InvalidInput: u and v of different lengths, non-finite parameters, tolerance not > 0.
        KernelError: OCCT raised.
    """
    if not (np.isfinite(tolerance) and tolerance > 0.0):
        raise InvalidInput("tolerance must be finite and > 0", code="bad_tolerance", field=("tolerance",))
    g = _as_surface(s_or_geom)
    uu, vv = _params(u, v)
    props = GeomLProp_SLProps(g, 1, float(tolerance))
    zero = (0.0, 0.0, 0.0)
    rows: list[tuple[float, float, float]] = []
    for a, b in zip(uu.tolist(), vv.tolist(), strict=True):
        props.SetParameters(a, b)
        rows.append(props.Normal().Coord() if props.IsNormalDefined() else zero)
    return np.array(rows, dtype=np.float64).reshape(uu.size, 3)


# ----------------------------------------------------------------- OCCT's algorithms as oracles
@occt_door
def increase_degree(s: BSplineSurface, u_degree: int, v_degree: int) -> BSplineSurface:
    """Degree elevation by OCCT (``Geom_BSplineSurface::IncreaseDegree``) on a fresh copy.

    Args:
        s: the surface (not modified).
        u_degree, v_degree: target degrees, each >= the current one and <= ``limits.MAX_DEGREE``.

    Returns:
        The elevated surface (same geometry, same distinct knots, multiplicities raised).

    Raises:
        InvalidInput: a target degree is not an integer, lower than the current one, or above the
            maximum.
        KernelError: OCCT raised.
    """
    targets = []
    for name, target, current in (("u_degree", u_degree, s.u_degree), ("v_degree", v_degree, s.v_degree)):
        if isinstance(target, bool) or not isinstance(target, int | np.integer):
            raise InvalidInput("degree must be an integer", code="bad_type", field=(name,))
        if not current <= int(target) <= limits.MAX_DEGREE:
            raise InvalidInput(
                f"target degree must be between the current degree ({current}) and {limits.MAX_DEGREE}, got {target}",
                code="degree_out_of_range",
                field=(name,),
            )
        targets.append(int(target))
    g = to_geom(s)
    g.IncreaseDegree(targets[0], targets[1])
    return from_geom(g)


@occt_door
def insert_knots(
    s: BSplineSurface, direction: str, knots: Sequence[float] | np.ndarray, mults: Sequence[int] | np.ndarray
) -> BSplineSurface:
    """Knot insertion by OCCT (``Geom_BSplineSurface::InsertUKnots`` / ``InsertVKnots``, ``Add=True``).

    ``mults`` are the multiplicities to ADD: inserting an existing knot raises its multiplicity by
    that much, a new knot gets it. OCCT caps every resulting multiplicity at the degree, and treats a
    knot within ``limits.MIN_KNOT_SPACING`` x the knot range of an existing one as that knot.

    Args:
        s: the surface (not modified).
        direction: ``"u"`` or ``"v"``.
        knots: knot values inside the parameter domain of that direction.
        mults: multiplicities to add, integers >= 1, one per knot.

    Returns:
        The refined surface (same geometry).

    Raises:
        InvalidInput: bad direction, knots outside the domain or non-finite, mults not integers >= 1,
            or lengths that differ.
        KernelError: OCCT raised.
    """
    if direction not in ("u", "v"):
        raise InvalidInput(
            f'direction must be "u" or "v", got {direction!r}', code="bad_direction", field=("direction",)
        )
    k = np.asarray(knots, dtype=np.float64).ravel()
    m_raw = np.asarray(mults).ravel()
    if k.size == 0 or k.size != m_raw.size:
        raise InvalidInput(
            f"knots and mults must be non-empty and of equal length, got {k.size} and {m_raw.size}",
            code="length_mismatch",
            field=("mults",),
        )
    if not np.all(np.isfinite(k)):
        raise InvalidInput("knots must be finite", code="not_finite", field=("knots",))
    if not np.issubdtype(m_raw.dtype, np.integer) or np.any(m_raw < 1):
        raise InvalidInput("mults must be integers >= 1", code="mult_out_of_range", field=("mults",))
    (u0, u1), (v0, v1) = s.domain()
    lo, hi = (u0, u1) if direction == "u" else (v0, v1)
    outside = (k < lo) | (k > hi)
    if outside.any():
        i = int(np.flatnonzero(outside)[0])
        raise InvalidInput(
            f"knot {k[i]:.17g} lies outside the {direction} domain [{lo:g}, {hi:g}]",
            code="knot_out_of_domain",
            field=("knots", i),
        )
    order = np.argsort(k, kind="stable")
    g = to_geom(s)
    arr_k, arr_m = _compat.reals_1d(k[order]), _compat.ints_1d(m_raw.astype(np.int64)[order])
    tol = limits.MIN_KNOT_SPACING * (hi - lo)
    if direction == "u":
        g.InsertUKnots(arr_k, arr_m, tol, True)
    else:
        g.InsertVKnots(arr_k, arr_m, tol, True)
    return from_geom(g)


@occt_door
def segment(s: BSplineSurface, u0: float, u1: float, v0: float, v1: float) -> BSplineSurface:
    """The part of the surface over [u0, u1] x [v0, v1] (``Geom_BSplineSurface::Segment``).

    Args:
        s: the surface (not modified).
        u0, u1, v0, v1: the sub-rectangle, ``u0 < u1`` and ``v0 < v1``, inside the domain.

    Returns:
        The segment, parametrised over exactly [u0, u1] x [v0, v1] (same geometry there).

    Raises:
        InvalidInput: bounds non-finite, empty, or outside the domain.
        KernelError: OCCT raised.
    """
    (du0, du1), (dv0, dv1) = s.domain()
    for name, a, b, lo, hi in (("u", u0, u1, du0, du1), ("v", v0, v1, dv0, dv1)):
        if not (np.isfinite(a) and np.isfinite(b)):
            raise InvalidInput("segment bounds must be finite", code="not_finite", field=(f"{name}0",))
        if not lo <= a < b <= hi:
            raise InvalidInput(
                f"need {lo:g} <= {name}0 < {name}1 <= {hi:g}, got [{a:.17g}, {b:.17g}]",
                code="bad_segment",
                field=(f"{name}0",),
            )
    g = to_geom(s)
    g.Segment(float(u0), float(u1), float(v0), float(v1))
    return from_geom(g)


@occt_door
def curve_to_geom(c: BSplineCurve) -> Geom_BSplineCurve:
    """OCCT's ``Geom_BSplineCurve`` of a numpy curve (Euclidean poles, weights separate, non-periodic)."""
    poles = _compat.points_1d(c.poles)
    knots, mults = _compat.reals_1d(c.knots), _compat.ints_1d(c.mults)
    if c.weights is None:
        return Geom_BSplineCurve(poles, knots, mults, int(c.degree), False)
    return Geom_BSplineCurve(poles, _compat.reals_1d(c.weights), knots, mults, int(c.degree), False)
