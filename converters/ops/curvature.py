"""Curvature of any construction from its first and second fundamental forms, and derivatives of order 3.

With ``S_u, S_v, S_uu, S_uv, S_vv`` at a point and the unit normal ``n = S_u x S_v / |S_u x S_v|``:

    E = S_u.S_u, F = S_u.S_v, G = S_v.S_v          (first fundamental form)
    L = S_uu.n,  M = S_uv.n,  N = S_vv.n           (second fundamental form)
    K = (LN - M²) / (EG - F²),   H = (EN - 2FM + GL) / (2 (EG - F²)),
    k1, k2 = H ± sqrt(H² - K)  (k1 >= k2),

and the principal directions are the eigenvectors of the shape operator ``[[E, F], [F, G]]^-1 [[L, M], [M, N]]``
mapped to space by ``(a, b) -> a S_u + b S_v`` (do Carmo §3.3). The sign of H, k1 and k2 follows the normal
``S_u x S_v``: a sphere with its normal outward has H = -1/R, as OCCT's ``GeomLProp_SLProps`` reports it.

Order-3 derivatives are taken on the exact B-spline patches of the conversion (the one B-spline evaluator,
carried to the construction's parameters by the map's constant per-patch scales), or natively for the kinds
listed in ``NATIVE_ORDER3_KINDS``, whose defining evaluators compute order 3 (checked by finite differences of
order 2 in ``tests/test_curvature.py``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.bezier import BezierSurface
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.surface import Surface

__all__ = [
    "Curvature",
    "curvature",
    "surface_curvature",
    "derivatives_order3",
    "THIRD_ORDER_NAMES",
    "MAX_EVALUATE_ORDER",
    "DEGENERATE_EPS",
    "UMBILIC_EPS",
    "NATIVE_ORDER3_KINDS",
]

#: highest derivative order ``/v1/evaluate`` serves (order 3 through ``derivatives_order3``).
MAX_EVALUATE_ORDER = 3
#: the normal is undefined where ``|S_u x S_v| <= DEGENERATE_EPS max(|S_u|, |S_v|)²``.
DEGENERATE_EPS = 1e-10
#: a point is an umbilic where ``k1 - k2 <= UMBILIC_EPS max(|k1|, |k2|, 1 / size)`` (the square root in
#: ``k1 - k2 = 2 sqrt(H² - K)`` turns rounding of 1e-16 into ~1e-8: the threshold sits above that).
UMBILIC_EPS = 1e-6
#: (k, l) -> API field name of the third derivatives.
THIRD_ORDER_NAMES = {(3, 0): "duuu", (2, 1): "duuv", (1, 2): "duvv", (0, 3): "dvvv"}
#: kinds without an exact constant-scale patch conversion whose own evaluator gives order 3.
NATIVE_ORDER3_KINDS = frozenset({"tspline", "tspline_skinning"})


@dataclass(frozen=True)
class Curvature:
    """Curvatures at k points; entries where ``status == "degenerate"`` are NaN here (None in ``to_dict``).

    Attributes:
        gaussian, mean, k1, k2: (k,), with ``k1 >= k2``.
        dir1, dir2: (k, 3) unit principal directions, orthonormal and tangent (``dir2 = n x dir1``).
        normal: (k, 3) the unit normal ``S_u x S_v / |S_u x S_v|`` the signs refer to.
        status: "ok", "umbilic" (any orthonormal tangent pair is principal; k1 = k2 = H there) or "degenerate".
        reason: why a point is degenerate or umbilic; None for "ok".
    """

    gaussian: np.ndarray
    mean: np.ndarray
    k1: np.ndarray
    k2: np.ndarray
    dir1: np.ndarray
    dir2: np.ndarray
    normal: np.ndarray
    status: list[str]
    reason: list[str | None]

    def to_dict(self) -> dict[str, Any]:
        """The API's ``curvature`` object: lists, with None (never NaN) where the point is degenerate."""

        def scalars(a: np.ndarray) -> list[float | None]:
            return [None if not np.isfinite(x) else float(x) for x in a.tolist()]

        def vectors(a: np.ndarray) -> list[list[float] | None]:
            return [None if not np.all(np.isfinite(r)) else [float(c) for c in r] for r in a.tolist()]

        return {
            "gaussian": scalars(self.gaussian),
            "mean": scalars(self.mean),
            "k1": scalars(self.k1),
            "k2": scalars(self.k2),
            "dir1": vectors(self.dir1),
            "dir2": vectors(self.dir2),
            "status": list(self.status),
            "reason": list(self.reason),
        }


def curvature(
    du: np.ndarray,
    dv: np.ndarray,
    duu: np.ndarray,
    duv: np.ndarray,
    dvv: np.ndarray,
    size: float = 1.0,
) -> Curvature:
    """Gaussian, mean and principal curvatures and directions from first and second derivatives.

    Args:
        du, dv, duu, duv, dvv: (k, 3) partial derivatives.
        size: the model's size, the scale below which curvature differences count as zero (umbilics).

    Returns:
        The curvatures; never raises on degenerate points (they are flagged with a reason).
    """
    du, dv, duu, duv, dvv = (np.asarray(a, dtype=np.float64).reshape(-1, 3) for a in (du, dv, duu, duv, dvv))
    k = du.shape[0]
    cross = np.cross(du, dv)
    area = np.linalg.norm(cross, axis=1)
    lu, lv = np.linalg.norm(du, axis=1), np.linalg.norm(dv, axis=1)
    scale = np.maximum(lu, lv) ** 2
    finite = np.all(np.isfinite(np.concatenate([du, dv, duu, duv, dvv], axis=1)), axis=1)
    degenerate = ~finite | (area <= DEGENERATE_EPS * scale) | (scale == 0.0)
    ok = ~degenerate
    n = np.full((k, 3), np.nan)
    n[ok] = cross[ok] / area[ok, None]
    e = np.einsum("ij,ij->i", du, du)
    f = np.einsum("ij,ij->i", du, dv)
    g = np.einsum("ij,ij->i", dv, dv)
    ll = np.einsum("ij,ij->i", duu, n)
    mm = np.einsum("ij,ij->i", duv, n)
    nn = np.einsum("ij,ij->i", dvv, n)
    det = area**2  # EG - F² = |S_u x S_v|², without the cancellation
    with np.errstate(invalid="ignore", divide="ignore"):
        gauss = (ll * nn - mm * mm) / det
        mean = (e * nn - 2.0 * f * mm + g * ll) / (2.0 * det)
        disc = np.sqrt(np.maximum(mean * mean - gauss, 0.0))
    k1, k2 = mean + disc, mean - disc
    floor = UMBILIC_EPS * np.maximum(np.maximum(np.abs(k1), np.abs(k2)), 1.0 / max(size, 1e-300))
    umbilic = ok & (k1 - k2 <= floor)
    k1[umbilic] = k2[umbilic] = mean[umbilic]  # the square root's rounding noise, removed
    dir1 = np.full((k, 3), np.nan)
    # eigenvector (a, b) of the shape operator for k1, from the larger of the two rows of (II - k1 I)
    r1a, r1b = ll - k1 * e, mm - k1 * f
    r2a, r2b = mm - k1 * f, nn - k1 * g
    first = r1a**2 + r1b**2 >= r2a**2 + r2b**2
    a = np.where(first, -r1b, -r2b)
    b = np.where(first, r1a, r2a)
    vec = a[:, None] * du + b[:, None] * dv
    length = np.linalg.norm(vec, axis=1)
    plain = ok & ~umbilic & (length > 0)
    dir1[plain] = vec[plain] / length[plain, None]
    pick = ok & ~plain  # umbilics (and the rounding-level rest): S_u's direction
    dir1[pick] = du[pick] / lu[pick, None]
    # exact tangency and orthonormality: project on the tangent plane, then dir2 = n x dir1
    dir1[ok] -= np.einsum("ij,ij->i", dir1[ok], n[ok])[:, None] * n[ok]
    dir1[ok] /= np.linalg.norm(dir1[ok], axis=1)[:, None]
    dir2 = np.cross(n, dir1)
    for arr in (gauss, mean, k1, k2):
        arr[degenerate] = np.nan
    status: list[str] = []
    reason: list[str | None] = []
    for i in range(k):
        if not finite[i]:
            status.append("degenerate")
            reason.append("the derivatives are not finite")
        elif degenerate[i]:
            status.append("degenerate")
            reason.append(
                f"the normal is undefined: |S_u x S_v| = {area[i]:.3g} with |S_u| = {lu[i]:.3g}, |S_v| = {lv[i]:.3g}"
                " (a collapsed edge or a singular parametrization)"
            )
        elif umbilic[i]:
            status.append("umbilic")
            reason.append("k1 = k2: every tangent direction is principal (dir1 is S_u's direction)")
        else:
            status.append("ok")
            reason.append(None)
    return Curvature(gauss, mean, k1, k2, dir1, dir2, n, status, reason)


def surface_curvature(surface: Surface, u: np.ndarray, v: np.ndarray, evaluator: str = "auto") -> Curvature:
    """Curvatures of ``surface`` at scattered (u, v) inside its domain (see ``curvature``)."""
    res = surface.evaluate(u, v, 2, False, evaluator)
    return curvature(res["du"], res["dv"], res["duu"], res["duv"], res["dvv"], surface.size())


def derivatives_order3(surface: Surface, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(k, 4, 4, 3) derivatives up to total order 3 at scattered (u, v) of the construction's parameters.

    Through the exact patches of the conversion where its map has constant scales per patch
    (d^{a+b}/du^a dv^b = s_u^a s_v^b d^{a+b}/ds^a dt^b), else natively for ``NATIVE_ORDER3_KINDS``.

    Raises:
        InvalidInput: ``derivative_order_unavailable`` (naming ``derivatives``) for a kind that has neither.
    """
    u = np.asarray(u, dtype=np.float64).ravel()
    v = np.asarray(v, dtype=np.float64).ravel()
    if isinstance(surface, BSplineSurface | BezierSurface):
        return surface.derivatives(u, v, 3)
    conv = None
    if surface.tensor_domain:
        try:
            conv = surface.to_bspline()
        except InvalidInput:
            conv = None
    if conv is not None and conv.exact and conv.jacobian is None and conv.inverse_jacobian is None:
        idx, pu, pv = (np.asarray(a) for a in conv.param_map(u, v))
        if conv.scales is None:
            su, sv = np.ones(u.size), np.ones(u.size)
        else:
            su, sv = (np.asarray(a, dtype=np.float64) * np.ones(u.size) for a in conv.scales(u, v))
        out = np.zeros((u.size, 4, 4, 3))
        for p in np.unique(idx):
            sel = np.flatnonzero(idx == p)
            d = conv.patches[int(p)].derivatives(pu[sel], pv[sel], 3)
            for a in range(4):
                for b in range(4 - a):
                    out[sel, a, b] = d[:, a, b] * (su[sel] ** a * sv[sel] ** b)[:, None]
        return out
    if surface.kind in NATIVE_ORDER3_KINDS:
        return surface.derivatives(u, v, 3)
    raise InvalidInput(
        f"derivatives of order 3 are not available for {surface.kind}: it has no exact B-spline conversion with "
        "constant parameter scales per patch; ask for derivatives <= 2",
        code="derivative_order_unavailable",
        field=("derivatives",),
    )
