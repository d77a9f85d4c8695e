"""The analysis report of any surface: corner twists, the normal surface, convexity, the convex hull.

math-spec §1.2 (twist ``S_uv(0,0) = m n Δ^{1,1}P_00``; normal surface (7.2.5) of Ch.7 property 7.2.6),
Ch.9 §2 "保型问题" / §3 "保型性" (a control net that is convex in the sense of the theorem gives a
convex surface) and the convex hull property (Ch.9 §2, Ch.7 property 7.2.7). Each net formula is
compared with a brute-force evaluation:

* twists and the normal surface against the surface's own evaluator;
* the convexity theorem (a sufficient condition) against sampled second derivatives (the Hessian of
  z = f(x, y) for function nets, the principal curvatures otherwise);
* the convex hull property by support functions along many directions, and — for nets of at most
  ``MAX_HULL_POLES`` poles — against the facets of the exact convex hull (brute force over triples,
  numpy only).

A ``BezierSurface`` is analysed on its own net with the de Casteljau evaluator. Every other kind is
analysed on its converted B-spline patches (``to_bspline``): the corner twist by the clamped
B-spline end formula, the normal surface per knot span after Bézier extraction
(``operations.extract_bezier``), convexity and the hull on each patch's control net; the report's
``source`` field says which.
"""

from __future__ import annotations

from itertools import combinations
from typing import Any

import numpy as np

from ..core import limits, operations
from ..core.basis import bernstein, binomials
from ..core.bezier import BezierSurface
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.evaluation import unit_normals
from ..core.surface import Surface, identity_map

__all__ = [
    "analyze",
    "MAX_HULL_POLES",
    "corner_twist_net",
    "normal_surface_net",
    "evaluate_normal_net",
    "convexity_condition",
    "sampled_convexity",
    "hull_facets",
    "hull_check",
]

#: nets with more (distinct) poles get the support-function hull test only (the exact hull is O(n⁴)).
MAX_HULL_POLES = 64
#: relative tolerance (x the net's size) of the equalities and inequalities of the net tests.
NET_RTOL = 1e-10
#: at most this many per-span normal nets are returned in full.
MAX_NETS = 256
#: at most this many failing entries are listed (per net and in all; ``failure_count`` has the total).
MAX_FAILURES = 200
#: at most this many knot spans get their normal net compared with the evaluator.
MAX_SPANS = 4096
#: the supporting-face test costs faces x poles; larger nets skip it (and say so).
MAX_FACE_TESTS = 20_000_000
#: directions / facets per block in the hull tests (bounds the samples x block temporaries).
_CHUNK = 256

_CORNERS = (("u0v0", 0, 0), ("u1v0", 1, 0), ("u0v1", 0, 1), ("u1v1", 1, 1))


def _f(x: Any) -> float:
    return float(x)


def _size(points: np.ndarray) -> float:
    pts = points.reshape(-1, 3)
    return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)


# ----------------------------------------------------------------- twists
def corner_twist_net(s: BSplineSurface, corner_u: int, corner_v: int) -> np.ndarray:
    """``S_uv`` at a corner of a clamped non-rational B-spline patch from its net.

    ``S_uv = p q / ((t_a - t_b)(s_c - s_d)) Δ^{1,1} P`` at the corner's 2 x 2 poles, with the knot
    differences of the end derivative formula (P&T eq. 3.17): at u = u_min ``t_{p+1} - t_1``, at
    u = u_max ``t_{N+p-1} - t_{N-1}`` (N poles). For a Bézier patch this is ``m n Δ^{1,1}P``
    (math-spec §1.2).

    Args:
        s: a non-rational patch (clamped first with ``operations.clamp``).
        corner_u, corner_v: 0 for the low end, 1 for the high end of each direction.
    """
    c = operations.clamp(s)
    p, q = c.u_degree, c.v_degree
    tu, tv = c.flat_knots()
    nu, nv = c.shape
    i = 0 if corner_u == 0 else nu - 2
    j = 0 if corner_v == 0 else nv - 2
    du = tu[p + 1] - tu[1] if corner_u == 0 else tu[nu + p - 1] - tu[nu - 1]
    dv = tv[q + 1] - tv[1] if corner_v == 0 else tv[nv + q - 1] - tv[nv - 1]
    pp = c.poles
    d11 = pp[i + 1, j + 1] - pp[i + 1, j] - pp[i, j + 1] + pp[i, j]
    return (p * q / (du * dv)) * d11  # type: ignore[no-any-return]


def _twists(surface: Surface, bezier: BezierSurface | None, conv_patches: Any, conversion: Any) -> dict[str, Any]:
    (u0, u1), (v0, v1) = surface.domain()
    cu = np.array([u0 if a == 0 else u1 for _, a, _ in _CORNERS])
    cv = np.array([v0 if b == 0 else v1 for _, _, b in _CORNERS])
    native = surface.derivatives(cu, cv, 2)[:, 1, 1]
    rows: list[dict[str, Any]] = []
    if bezier is not None:
        formula = "S_uv = m n Δ^{1,1}P at the corner's 2 x 2 poles (math-spec §1.2)"
        m, n = bezier.degrees
        for k, (name, a, b) in enumerate(_CORNERS):
            row: dict[str, Any] = {"corner": name, "param": [_f(cu[k]), _f(cv[k])], "native": native[k].tolist()}
            if bezier.rational:
                row.update(net=None, deviation=None, note="rational: S_uv is not a difference of the poles")
            else:
                pp = bezier.poles
                i, j = (0 if a == 0 else m - 1), (0 if b == 0 else n - 1)
                net = m * n * (pp[i + 1, j + 1] - pp[i + 1, j] - pp[i, j + 1] + pp[i, j])
                row.update(net=net.tolist(), deviation=_f(np.linalg.norm(net - native[k])))
            rows.append(row)
    else:
        formula = (
            "S_uv = p q / (Δt_u Δt_v) Δ^{1,1}P at the corner of the converted (clamped) B-spline patch the "
            "construction's corner maps to, times the parameter map's scales (P&T eq. 3.17)"
        )
        idx, pu, pv = conversion.param_map(cu, cv)
        su, sv = (np.ones(4), np.ones(4)) if conversion.scales is None else conversion.scales(cu, cv)
        for k, (name, _, _) in enumerate(_CORNERS):
            row = {"corner": name, "param": [_f(cu[k]), _f(cv[k])], "native": native[k].tolist()}
            patch: BSplineSurface = conv_patches[int(idx[k])]
            (a0, a1), (b0, b1) = patch.domain()
            eps_u, eps_v = 1e-12 * max(a1 - a0, 1.0), 1e-12 * max(b1 - b0, 1.0)
            at_u = 0 if abs(pu[k] - a0) <= eps_u else (1 if abs(pu[k] - a1) <= eps_u else None)
            at_v = 0 if abs(pv[k] - b0) <= eps_v else (1 if abs(pv[k] - b1) <= eps_v else None)
            if patch.rational:
                row.update(net=None, deviation=None, note="rational patch: S_uv is not a difference of the poles")
            elif at_u is None or at_v is None:
                row.update(net=None, deviation=None, note="the corner does not map to a corner of a converted patch")
            else:
                net = corner_twist_net(patch, at_u, at_v) * su[k] * sv[k]
                row.update(net=net.tolist(), deviation=_f(np.linalg.norm(net - native[k])), patch=int(idx[k]))
            rows.append(row)
    devs = [r["deviation"] for r in rows if r["deviation"] is not None]
    return {"formula": formula, "corners": rows, "max_deviation": max(devs) if devs else None}


# ----------------------------------------------------------------- normal surface
def normal_surface_net(poles: np.ndarray) -> np.ndarray:
    """The (2m) x (2n) net N_ij of (7.2.5): ``S_u × S_v = m n Σ N_ij B_i^{2m-1}(u) B_j^{2n-1}(v)``.

    ``N_ij = Σ_k Σ_h C(m-1,k) C(m,i-k) C(n-1,h) C(n,j-h) / (C(2m-1,i) C(2n-1,j)) · Δ1P_{k,j-h} × Δ2P_{i-k,h}``
    over max(0, i-m) <= k <= min(m-1, i), max(0, j-n) <= h <= min(n-1, j) (math-spec §1.2; Ch.7 property
    7.2.6, correct with C(a, b) = 0 outside 0 <= b <= a), computed as a 2-D convolution of the weighted
    difference nets.

    Args:
        poles: (m+1, n+1, 3) polynomial Bézier net, m, n >= 1.
    """
    m, n = poles.shape[0] - 1, poles.shape[1] - 1
    d1 = np.diff(poles, axis=0)  # (m, n+1, 3): Δ1 P_kl
    d2 = np.diff(poles, axis=1)  # (m+1, n, 3): Δ2 P_rh
    c1 = np.outer(binomials(m - 1), binomials(n))  # C(m-1,k) C(n,l)
    c2 = np.outer(binomials(m), binomials(n - 1))  # C(m,r) C(n-1,h)
    a = d1 * c1[..., None]
    b = d2 * c2[..., None]
    out = np.zeros((2 * m, 2 * n, 3))
    for k in range(m):
        for l in range(n + 1):
            out[k : k + m + 1, l : l + n] += np.cross(a[k, l], b)  # i = k + r, j = l + h
    den = np.outer(binomials(2 * m - 1), binomials(2 * n - 1))
    return out / den[..., None]  # type: ignore[no-any-return]


def evaluate_normal_net(net: np.ndarray, m: int, n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``m n Σ N_ij B_i^{2m-1}(u) B_j^{2n-1}(v)`` at scattered (u, v): (k, 3)."""
    bu = bernstein(2 * m - 1, np.asarray(u, float).ravel())
    bv = bernstein(2 * n - 1, np.asarray(v, float).ravel())
    return m * n * np.einsum("ki,ijc,kj->kc", bu, net, bv)  # type: ignore[no-any-return]


def _normal_surface(
    surface: Surface, bezier: BezierSurface | None, patches: Any, conversion: Any, grid: int
) -> dict[str, Any]:
    if bezier is not None:
        m, n = bezier.degrees
        base = {"degree": [2 * m - 1, 2 * n - 1], "net_shape": [2 * m, 2 * n], "factor": m * n}
        if bezier.rational:
            return {
                "applicable": False,
                "reason": "rational patch: S_u × S_v is not a polynomial of degree (2m-1, 2n-1)",
                **base,
            }
        net = normal_surface_net(bezier.poles)
        us = np.linspace(0.0, 1.0, grid)
        d = surface.derivatives_grid(us, us, 1)
        direct = np.cross(d[:, :, 1, 0], d[:, :, 0, 1]).reshape(-1, 3)
        uu, vv = np.meshgrid(us, us, indexing="ij")
        from_net = evaluate_normal_net(net, m, n, uu.ravel(), vv.ravel())
        dev = float(np.linalg.norm(from_net - direct, axis=-1).max())
        ref = float(np.linalg.norm(direct, axis=-1).max())
        return {
            "applicable": True,
            "source": "the Bézier net; compared with S_u × S_v of the de Casteljau evaluator",
            **base,
            "nets": [{"patch": 0, "u_range": [0.0, 1.0], "v_range": [0.0, 1.0], "net": net.tolist()}],
            "grid": grid,
            "max_deviation": dev,
            "relative_deviation": dev / ref if ref > 0 else dev,
        }
    compare_native = conversion.param_map is identity_map and len(patches) == 1
    nets: list[dict[str, Any]] = []
    dev = ref = 0.0
    spans = 0
    skipped = 0
    per = max(3, min(grid, 7))
    total = 0
    for k, patch in enumerate(patches):
        if patch.rational:
            skipped += 1
            continue
        p, q = patch.u_degree, patch.v_degree
        for row in operations.extract_bezier(patch):
            for bez in row:
                total += 1
                if spans >= MAX_SPANS:
                    continue
                (a0, a1), (b0, b1) = bez.domain()
                net = normal_surface_net(bez.poles)
                t = (np.arange(per) + 0.5) / per  # span interiors: S_u, S_v are one-sided on C0 knot lines
                ss, tt = np.meshgrid(t, t, indexing="ij")
                uu, vv = a0 + ss.ravel() * (a1 - a0), b0 + tt.ravel() * (b1 - b0)
                evaluator = surface if compare_native else patch
                d = evaluator.derivatives(uu, vv, 1)
                direct = np.cross(d[:, 1, 0], d[:, 0, 1])
                from_net = evaluate_normal_net(net, p, q, ss.ravel(), tt.ravel()) / ((a1 - a0) * (b1 - b0))
                dev = max(dev, float(np.linalg.norm(from_net - direct, axis=-1).max()))
                ref = max(ref, float(np.linalg.norm(direct, axis=-1).max()))
                spans += 1
                if len(nets) < MAX_NETS:
                    nets.append(
                        {"patch": k, "u_range": [_f(a0), _f(a1)], "v_range": [_f(b0), _f(b1)], "net": net.tolist()}
                    )
    if spans == 0:
        return {"applicable": False, "reason": "every converted patch is rational", "nets": []}
    degs = sorted({(2 * p.u_degree - 1, 2 * p.v_degree - 1) for p in patches if not p.rational})
    return {
        "applicable": True,
        "source": (
            "per knot span of the converted B-spline patches (operations.extract_bezier); the span's net N gives "
            "S_u × S_v = p q / ((u1 - u0)(v1 - v0)) Σ N_ij B_i B_j in local parameters; compared at interior "
            "points of every span with "
            + ("the construction's native evaluator" if compare_native else "the converted patch's evaluator")
        ),
        "degree": list(degs[0]) if len(degs) == 1 else [list(d) for d in degs],
        "spans": total,
        "spans_checked": spans,
        "rational_patches_skipped": skipped,
        "nets": nets,
        "nets_truncated": total > len(nets),
        "grid": per,
        "max_deviation": dev,
        "relative_deviation": dev / ref if ref > 0 else dev,
    }


# ----------------------------------------------------------------- convexity
def _function_grid(poles: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray, tuple[int, int]] | None:
    """If the net is a function net z = f(x, y) on a tensor grid, its (c_i, c_j) coordinates and axes."""
    for ax_i, ax_j in ((0, 1), (1, 0)):
        ci = poles[:, :, ax_i]
        cj = poles[:, :, ax_j]
        if np.abs(ci - ci[:, :1]).max() > tol or np.abs(cj - cj[:1, :]).max() > tol:
            continue
        gi, gj = ci[:, 0], cj[0, :]
        di, dj = np.diff(gi), np.diff(gj)
        if (np.all(di > tol) or np.all(di < -tol)) and (np.all(dj > tol) or np.all(dj < -tol)):
            return gi, gj, (ax_i, ax_j)
    return None


def _divided2(c: np.ndarray, z: np.ndarray, axis: int) -> np.ndarray:
    """Second divided differences [c_{i-1}, c_i, c_{i+1}] z along ``axis`` (>= 0 for a convex polyline)."""
    z = np.moveaxis(z, axis, 0)
    shape = (-1,) + (1,) * (z.ndim - 1)
    s1 = (z[1:-1] - z[:-2]) / (c[1:-1] - c[:-2]).reshape(shape)
    s2 = (z[2:] - z[1:-1]) / (c[2:] - c[1:-1]).reshape(shape)
    return np.moveaxis((s2 - s1) / (c[2:] - c[:-2]).reshape(shape), 0, axis)  # type: ignore[no-any-return]


def convexity_condition(poles: np.ndarray, rtol: float = NET_RTOL) -> dict[str, Any]:
    """The shape-preservation theorem of Ch.9 §2 / §3 on one control net.

    The theorem: if (i) every vertex and edge of the net lies on the boundary of the net's convex hull
    and (ii) every face (topological rectangle) is a geometric parallelogram, the Bézier / B-spline
    surface is convex. Implemented as:

    * function nets ``P_ij = (c_i, c_j, b_ij)`` on a tensor grid (Bézier function surfaces,
      linear precision): (ii) ``T_ij = b_{i+1,j+1} - b_{i+1,j} - b_{i,j+1} + b_ij = 0``; given (ii),
      (i) is ``σ [c_{i-1}, c_i, c_{i+1}] b_{·j} >= 0`` and ``σ [c_{j-1}, c_j, c_{j+1}] b_{i·} >= 0`` (second
      divided differences, i.e. Δ²b >= 0 on uniform grids) with one sign σ (σ = +1 convex below,
      -1 concave);
    * other nets: (ii) ``|P_{i+1,j+1} - P_{i+1,j} - P_{i,j+1} + P_ij| = 0``; (i) in its decidable stronger
      form "every face's plane supports the net" (all poles on one side of it), which puts every
      vertex and edge on the hull boundary.

    Equalities and inequalities hold within ``rtol`` x the net's size (scaled by the grid spacing
    for divided differences).

    Returns:
        {"net_type", "inequalities", "passed", "failures": [{"rule", "index", "value"}], "orientation"}.
    """
    poles = np.asarray(poles, dtype=np.float64)
    size = _size(poles)
    tol = rtol * size
    failures: list[dict[str, Any]] = []
    grid = _function_grid(poles, tol)
    if grid is not None:
        gi, gj, (ax_i, ax_j) = grid
        ax_z = 3 - ax_i - ax_j
        b = poles[:, :, ax_z]
        t = b[1:, 1:] - b[1:, :-1] - b[:-1, 1:] + b[:-1, :-1]
        for i, j in np.argwhere(np.abs(t) > tol):
            failures.append({"rule": "parallelogram", "index": [int(i), int(j)], "value": _f(t[i, j])})
        du = _divided2(gi, b, 0) if gi.size >= 3 else np.zeros((0, b.shape[1]))
        dv = _divided2(gj, b, 1) if gj.size >= 3 else np.zeros((b.shape[0], 0))
        hmin = min(float(np.abs(np.diff(gi)).min()), float(np.abs(np.diff(gj)).min()))
        dtol = tol / hmin**2
        total = float(du.sum() + dv.sum())
        sigma = 1.0 if total >= 0.0 else -1.0
        for name, d, off in (("convex_u", du, (1, 0)), ("convex_v", dv, (0, 1))):
            for i, j in np.argwhere(sigma * d < -dtol):
                failures.append({"rule": name, "index": [int(i) + off[0], int(j) + off[1]], "value": _f(d[i, j])})
        axes = "xyz"
        return {
            "net_type": "function",
            "graph": f"{axes[ax_z]} = f({axes[ax_i]}, {axes[ax_j]}), {axes[ax_i]} along i, {axes[ax_j]} along j",
            "inequalities": [
                "parallelogram: T_ij = b_{i+1,j+1} - b_{i+1,j} - b_{i,j+1} + b_ij = 0 (|T_ij| <= tol)",
                "convex_u: σ [c_{i-1}, c_i, c_{i+1}] b_{·,j} >= 0 (second divided difference along i; Δ²_u b >= 0)",
                "convex_v: σ [c_{j-1}, c_j, c_{j+1}] b_{i,·} >= 0 (along j; Δ²_v b >= 0), one sign σ for all",
            ],
            "orientation": "convex (σ = +1: the graph lies above its tangent planes)"
            if sigma > 0
            else "concave (σ = -1)",
            "tolerance": tol,
            "passed": not failures,
            "failures": failures,
        }
    t = poles[1:, 1:] - poles[1:, :-1] - poles[:-1, 1:] + poles[:-1, :-1]
    tn = np.linalg.norm(t, axis=-1)
    for i, j in np.argwhere(tn > tol):
        failures.append({"rule": "parallelogram", "index": [int(i), int(j)], "value": _f(tn[i, j])})
    pts = poles.reshape(-1, 3)
    degenerate = 0
    n_faces = (poles.shape[0] - 1) * (poles.shape[1] - 1)
    face_test = n_faces * pts.shape[0] <= MAX_FACE_TESTS
    for i in range(poles.shape[0] - 1 if face_test else 0):
        for j in range(poles.shape[1] - 1):
            nrm = np.cross(poles[i + 1, j + 1] - poles[i, j], poles[i, j + 1] - poles[i + 1, j])
            ln = float(np.linalg.norm(nrm))
            if ln <= tol * size:
                degenerate += 1
                continue
            centre = poles[i : i + 2, j : j + 2].reshape(-1, 3).mean(axis=0)
            d = (pts - centre) @ (nrm / ln)
            viol = min(float(d.max()), float(-d.min()))
            if viol > tol:
                failures.append({"rule": "supporting_face", "index": [i, j], "value": viol})
    return {
        "net_type": "parametric",
        "inequalities": [
            "parallelogram: |P_{i+1,j+1} - P_{i+1,j} - P_{i,j+1} + P_ij| = 0 (<= tol)",
            "supporting_face: for the plane of face (i, j), min(max_kl d_kl, -min_kl d_kl) <= tol with d_kl the "
            "signed distance of P_kl (all poles on one side; implies every vertex and edge is on the hull boundary)",
        ],
        "degenerate_faces": degenerate,
        "supporting_face_tested": face_test,
        "tolerance": tol,
        "passed": not failures if face_test else (None if not failures else False),
        "failures": failures,
    }


def _eig2(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues (low, high) of the symmetric 2 x 2 matrices [[a, b], [b, c]]."""
    mean = 0.5 * (a + c)
    rad = np.sqrt(0.25 * (a - c) ** 2 + b * b)
    return mean - rad, mean + rad


def sampled_convexity(
    surface: Surface, us: np.ndarray, vs: np.ndarray, graph_axes: tuple[int, int] | None
) -> dict[str, Any]:
    """Brute-force convexity on a parameter grid from the native second derivatives.

    Function surfaces (``graph_axes`` = the (x, y) coordinate axes): the Hessian of z = f(x, y),
    ``H_f = J⁻ᵀ (H_z - f_x H_x - f_y H_y) J⁻¹`` with J the Jacobian of (x, y) in (u, v); convex iff its
    eigenvalues are >= 0 at every sample (concave: <= 0). Parametric surfaces: the principal
    curvatures (eigenvalues of I⁻¹ II with n = S_u × S_v / |.|); locally convex iff they never take
    both signs (K >= 0 with a consistent orientation). Tolerance: 1e-9 x the largest magnitude.
    """
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    d = surface.derivatives(uu.ravel(), vv.ravel(), 2)
    su, sv, suu, suv, svv = d[:, 1, 0], d[:, 0, 1], d[:, 2, 0], d[:, 1, 1], d[:, 0, 2]
    if graph_axes is not None:
        ax, ay = graph_axes
        az = 3 - ax - ay
        jac = np.stack([np.stack([su[:, ax], sv[:, ax]], -1), np.stack([su[:, ay], sv[:, ay]], -1)], -2)
        det = np.linalg.det(jac)
        ok = np.abs(det) > 1e-14 * np.maximum(np.abs(jac).max(axis=(1, 2)) ** 2, 1e-300)
        jinv = np.linalg.inv(np.where(ok[:, None, None], jac, np.eye(2)))
        grad = np.einsum("kba,kb->ka", jinv, np.stack([su[:, az], sv[:, az]], -1))  # J⁻ᵀ (z_u, z_v)

        def hess(c: int) -> np.ndarray:
            return np.stack([np.stack([suu[:, c], suv[:, c]], -1), np.stack([suv[:, c], svv[:, c]], -1)], -2)

        hz = hess(az) - grad[:, 0, None, None] * hess(ax) - grad[:, 1, None, None] * hess(ay)
        hf = np.einsum("kai,kab,kbj->kij", jinv, hz, jinv)
        lo, hi = _eig2(hf[:, 0, 0], hf[:, 0, 1], hf[:, 1, 1])
        lo, hi = lo[ok], hi[ok]
        method = "eigenvalues of the Hessian of z = f(x, y)"
    else:
        n = unit_normals(su, sv)
        ok = np.linalg.norm(n, axis=-1) > 0.5
        e, f, g = (np.sum(a * b, -1) for a, b in ((su, su), (su, sv), (sv, sv)))
        ll, mm, nn = (np.sum(a * n, -1) for a in (suu, suv, svv))
        det = np.where(ok, e * g - f * f, 1.0)
        # I⁻¹ II is similar to a symmetric matrix; its eigenvalues solve det(II - k I) = 0
        a2 = det
        a1 = -(e * nn + g * ll - 2 * f * mm)
        a0 = ll * nn - mm * mm
        disc = np.sqrt(np.maximum(a1 * a1 - 4 * a2 * a0, 0.0))
        lo = ((-a1 - disc) / (2 * a2))[ok]
        hi = ((-a1 + disc) / (2 * a2))[ok]
        method = "principal curvatures (eigenvalues of I⁻¹ II)"
    if lo.size == 0:
        return {"method": method, "samples": 0, "convex": None, "note": "no sample with a regular Jacobian"}
    scale = max(float(np.abs(lo).max()), float(np.abs(hi).max()), 1e-300)
    tol = 1e-9 * scale
    convex_up = bool(lo.min() >= -tol)
    convex_down = bool(hi.max() <= tol)
    params = np.stack([uu.ravel(), vv.ravel()], -1)[ok]
    k_lo, k_hi = int(np.argmin(lo)), int(np.argmax(hi))
    return {
        "method": method,
        "samples": int(lo.size),
        "min_eigenvalue": _f(lo.min()),
        "max_eigenvalue": _f(hi.max()),
        "at_min": params[k_lo].tolist(),
        "at_max": params[k_hi].tolist(),
        "tolerance": tol,
        "convex": convex_up or convex_down,
        "orientation": "convex (eigenvalues >= 0)"
        if convex_up
        else ("concave (eigenvalues <= 0)" if convex_down else "neither (eigenvalues of both signs)"),
    }


def _convexity(surface: Surface, nets: list[tuple[int, np.ndarray, bool]], grid: int, source: str) -> dict[str, Any]:
    conds: list[dict[str, Any]] = []
    graph_axes: tuple[int, int] | None = None
    all_function = True
    for k, poles, rational in nets:
        if rational:
            conds.append(
                {"patch": k, "applicable": False, "reason": "the theorem is stated for polynomial (non-rational) nets"}
            )
            all_function = False
            continue
        c = convexity_condition(poles)
        c["patch"] = k
        c["applicable"] = True
        conds.append(c)
        if c["net_type"] == "function":
            g = _function_grid(poles, NET_RTOL * _size(poles))
            if g is not None and graph_axes in (None, g[2]):
                graph_axes = g[2]
            else:  # patches graphed over different axes: use the parametric test
                all_function = False
        else:
            all_function = False
    (u0, u1), (v0, v1) = surface.domain()
    sampled = sampled_convexity(
        surface, np.linspace(u0, u1, grid), np.linspace(v0, v1, grid), graph_axes if all_function else None
    )
    applicable = [c for c in conds if c.get("applicable")]
    verdicts = [c["passed"] for c in applicable]
    passed: bool | None = (
        None if not verdicts or (None in verdicts and False not in verdicts) else all(v is True for v in verdicts)
    )
    failures = [dict(f, patch=c["patch"]) for c in applicable for f in c["failures"]]
    for c in applicable:
        c["failure_count"] = len(c["failures"])
        c["failures"] = c["failures"][:MAX_FAILURES]
    return {
        "theorem": (
            "Ch.9 §2 保型问题 / §3 保型性: if (i) every vertex and edge of the control net lies on the boundary of "
            "its convex hull and (ii) every topological rectangle of the net is a geometric parallelogram, the "
            "surface is convex (a sufficient condition only)"
        ),
        "source": source,
        "nets": conds,
        "passed": passed,
        "failure_count": len(failures),
        "failures": failures[:MAX_FAILURES],
        "sampled": sampled,
        "consistent": None if passed is None or sampled.get("convex") is None else (not passed or sampled["convex"]),
    }


# ----------------------------------------------------------------- convex hull
def hull_facets(points: np.ndarray, tol: float) -> tuple[np.ndarray, np.ndarray] | None:
    """Facet planes (outward unit normals (f, 3), offsets (f,)) of the convex hull of a few points.

    Brute force: every plane through three points with all points on one side is a facet plane. None
    when the points do not span 3-D (within ``tol``) or there are more than ``MAX_HULL_POLES``.
    """
    raw = np.asarray(points, float).reshape(-1, 3)
    _, first_idx = np.unique(np.round(raw / max(tol, 1e-300)), axis=0, return_index=True)
    pts = raw[np.sort(first_idx)]
    if pts.shape[0] < 4 or pts.shape[0] > MAX_HULL_POLES:
        return None
    centred = pts - pts.mean(axis=0)
    if np.linalg.svd(centred, compute_uv=False)[2] <= tol:
        return None
    tri = np.array(list(combinations(range(pts.shape[0]), 3)))
    a, b, c = pts[tri[:, 0]], pts[tri[:, 1]], pts[tri[:, 2]]
    nrm = np.cross(b - a, c - a)
    ln = np.linalg.norm(nrm, axis=-1)
    keep = ln > tol * max(float(np.abs(centred).max()), 1e-300)
    nrm = nrm[keep] / ln[keep, None]
    off = np.sum(nrm * a[keep], axis=-1)
    side = pts @ nrm.T - off  # (n, f)
    below = np.all(side <= tol, axis=0)
    above = np.all(side >= -tol, axis=0)
    normals = np.concatenate([nrm[below], -nrm[above & ~below]])
    offsets = np.concatenate([off[below], -off[above & ~below]])
    scale = max(float(np.abs(pts).max()), 1e-300)
    key = np.round(np.concatenate([normals, offsets[:, None] / scale], axis=1), 9)
    _, first = np.unique(key, axis=0, return_index=True)
    return normals[np.sort(first)], offsets[np.sort(first)]


def hull_check(
    poles: np.ndarray, samples: np.ndarray, directions: int = 256, seed: int = 0, rtol: float = 1e-12
) -> dict[str, Any]:
    """The convex hull property, numerically: are the samples inside the convex hull of the poles?

    Support functions: for unit directions d (± the axes, ``directions`` random ones, and the exact
    hull's facet normals), ``margin(d) = max_P d·P - max_samples d·p`` must be >= -tol (a sample
    outside the hull is separated from it along some direction). For nets of at most
    ``MAX_HULL_POLES`` distinct poles spanning 3-D, also the signed distance of every sample to every
    facet plane of the exact hull (positive inside): its minimum must be >= -tol.
    """
    pp = np.asarray(poles, float).reshape(-1, 3)
    ss = np.asarray(samples, float).reshape(-1, 3)
    tol = rtol * _size(pp)
    rng = np.random.default_rng(seed)
    rnd = rng.normal(size=(directions, 3))
    dirs = np.concatenate([np.eye(3), -np.eye(3), rnd / np.linalg.norm(rnd, axis=1, keepdims=True)])
    facets = hull_facets(pp, tol)
    out: dict[str, Any] = {"poles": int(pp.shape[0]), "samples": int(ss.shape[0]), "tolerance": tol}
    if facets is not None:
        normals, offsets = facets
        dirs = np.concatenate([dirs, normals])
        worst = min(
            float((offsets[None, s : s + _CHUNK] - ss @ normals[s : s + _CHUNK].T).min())  # >= 0 inside
            for s in range(0, normals.shape[0], _CHUNK)
        )
        out.update(facets=int(normals.shape[0]), min_signed_distance=worst)
    else:
        out.update(
            facets=None,
            min_signed_distance=None,
            facet_note=f"exact hull skipped (more than {MAX_HULL_POLES} poles, or poles not spanning 3-D)",
        )
    margin = np.concatenate(
        [
            (pp @ dirs[s : s + _CHUNK].T).max(axis=0) - (ss @ dirs[s : s + _CHUNK].T).max(axis=0)
            for s in range(0, dirs.shape[0], _CHUNK)
        ]
    )
    out.update(directions=int(dirs.shape[0]), min_support_margin=_f(margin.min()))
    holds = out["min_support_margin"] >= -tol and (facets is None or out["min_signed_distance"] >= -tol)
    out["holds"] = bool(holds)
    return out


def _hull(
    surface: Surface, bezier: BezierSurface | None, patches: Any, grid: int, directions: int, seed: int
) -> dict[str, Any]:
    rng = np.random.default_rng(seed + 1)
    results = []
    if bezier is not None:
        t = np.linspace(0.0, 1.0, grid)
        uu, vv = np.meshgrid(t, t, indexing="ij")
        u = np.concatenate([uu.ravel(), rng.uniform(size=200)])
        v = np.concatenate([vv.ravel(), rng.uniform(size=200)])
        pts = surface.derivatives(u, v, 0)[:, 0, 0]
        r = hull_check(bezier.poles, pts, directions, seed)
        r["patch"] = 0
        results.append(r)
        source = "the Bézier net; samples from the de Casteljau evaluator (grid plus 200 random parameters)"
    else:
        for k, patch in enumerate(patches):
            (a0, a1), (b0, b1) = patch.domain()
            uu, vv = np.meshgrid(np.linspace(a0, a1, grid), np.linspace(b0, b1, grid), indexing="ij")
            u = np.concatenate([uu.ravel(), rng.uniform(a0, a1, 200)])
            v = np.concatenate([vv.ravel(), rng.uniform(b0, b1, 200)])
            pts = patch.derivatives(u, v, 0)[:, 0, 0]
            r = hull_check(patch.poles, pts, directions, seed)
            r["patch"] = k
            results.append(r)
        source = "each converted B-spline patch's net; samples from the patch's evaluator"
    sd = [r["min_signed_distance"] for r in results if r["min_signed_distance"] is not None]
    return {
        "property": "the surface lies in the convex hull of its control points (positive weights for rational nets)",
        "source": source,
        "patches": results,
        "min_signed_distance": min(sd) if sd else None,
        "min_support_margin": min(r["min_support_margin"] for r in results),
        "holds": all(r["holds"] for r in results),
    }


# ----------------------------------------------------------------- the report
def analyze(surface: Surface, grid: int = 11, directions: int = 256, seed: int = 0) -> dict[str, Any]:
    """The analysis report of a surface (JSON-ready), for POST /v1/operations/analyze.

    Args:
        surface: any construction.
        grid: samples per direction for the comparisons (2..``limits.MAX_CHECK_SAMPLES``).
        directions: random directions of the support-function hull test (0..10000).
        seed: seed of the random directions and parameters (the report is deterministic).

    Returns:
        ``{"kind", "source", "rational", "domain", "patches", "corner_twists", "normal_surface",
        "convexity", "convex_hull"}``; see the module docstring and each section's ``formula`` /
        ``theorem`` / ``property`` text.

    Raises:
        InvalidInput: ``grid`` or ``directions`` out of range (codes ``samples_out_of_range``,
            ``bad_value``).
    """
    if isinstance(grid, bool) or not isinstance(grid, int | np.integer) or not 2 <= grid <= limits.MAX_CHECK_SAMPLES:
        raise InvalidInput(
            f"grid must be an integer between 2 and {limits.MAX_CHECK_SAMPLES}",
            code="samples_out_of_range",
            field=("grid",),
        )
    if isinstance(directions, bool) or not isinstance(directions, int | np.integer) or not 0 <= directions <= 10000:
        raise InvalidInput("directions must be an integer between 0 and 10000", code="bad_value", field=("directions",))
    grid, directions = int(grid), int(directions)
    bezier = surface if isinstance(surface, BezierSurface) else None
    conversion = surface.to_bspline()
    patches = conversion.patches
    if bezier is not None:
        source = "native Bézier net (de Casteljau evaluator)"
        nets = [(0, bezier.poles, bezier.rational)]
        rational = bezier.rational
    else:
        source = (
            f"converted B-spline patches ({len(patches)}; conversion '{conversion.method}'); per-span Bézier "
            "extraction for the normal surface"
        )
        nets = [(k, p.poles, p.rational) for k, p in enumerate(patches)]
        rational = any(p.rational for p in patches)
    (u0, u1), (v0, v1) = surface.domain()
    return {
        "kind": surface.kind,
        "source": source,
        "rational": bool(rational),
        "domain": [[_f(u0), _f(u1)], [_f(v0), _f(v1)]],
        "patches": len(patches),
        "corner_twists": _twists(surface, bezier, patches, conversion),
        "normal_surface": _normal_surface(surface, bezier, patches, conversion, grid),
        "convexity": _convexity(surface, nets, grid, source),
        "convex_hull": _hull(surface, bezier, patches, grid, directions, seed),
    }
