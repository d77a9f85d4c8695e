"""Positivity and convexity of functional triangular Bernstein–Bézier patches (Ch.7 §7.3.2, math-spec §10.6).

A triangular patch is *functional* when its poles are ``((i/n) V1 + (j/n) V2 + (k/n) V3, f_ijk)`` for a
triangle V1 V2 V3 of the (x, y) plane (linear precision): it is then the graph of the Bernstein
polynomial ``f(u, v, w) = Σ B^n_ijk f_ijk`` over that triangle, and (x, y) ↔ (u, v) is affine, so
positivity and convexity can be read in barycentric coordinates.

Predicates (each answer names the inequality that fails and where):

* positivity — Theorem 7.3.2 on each edge (``f0, f2 >= 0, f1 + sqrt(f0 f2) >= 0``) and Theorem 7.3.3
  for n = 2 (copositivity of K = [[A, c, b], [c, B, a], [b, a, C]]: (7.3.17) and [(7.3.18) or
  (7.3.19) det K >= 0], Hadeler 1983), exact; for other degrees the convex-hull sufficient condition
  (all coefficients >= 0) and the necessary one (corner coefficients >= 0). Compared with a
  brute-force minimisation on a triangular grid refined around its best points, and for n = 2 with
  the exact minimum over the faces of the triangle (vertices, edge critical points, the interior
  critical point);
* convexity — the three-direction condition ∇_l T_ijk >= 0 (7.3.32)–(7.3.34) (sufficient, Thm 7.3.6;
  equivalent to a convex B-net, Thm 7.3.8), weak convexity (7.3.36) (sufficient, Thm 7.3.7; also
  necessary for n = 2, 3), and the pointwise conditions of Theorems 7.3.4–7.3.5
  (``D1 + D3 >= 0, D2 + D3 >= 0, D1 D2 + D2 D3 + D3 D1 >= 0`` with D_l = n(n-1) Σ B^{n-2} ∇_l T,
  (7.3.35)) sampled; the brute-force check samples the Hessian of the surface's own evaluator
  (positive semidefinite ⇔ convex; in barycentric coordinates it is [[D1 + D3, D3], [D3, D2 + D3]]).

Inequalities are tested as ``>= -tol`` with ``tol = rtol x scale^h`` (scale = max |f_ijk|, h the
inequality's degree of homogeneity), so that exact boundary cases (a minimum of 0) count as holding.
"""

from __future__ import annotations

from math import sqrt
from typing import Any

import numpy as np

from ..constructions.triangular import TriangularBezierSurface, de_casteljau, to_dense, triangle_indices
from ..core.errors import InvalidInput

__all__ = [
    "analyze_triangular",
    "functional_coefficients",
    "bernstein2_nonnegative",
    "quadratic_positivity",
    "quadratic_minimum",
    "brute_force_minimum",
    "nabla_nets",
    "three_direction_convexity",
    "weak_convexity",
    "pointwise_convexity",
    "sampled_hessian",
    "RTOL",
    "MAX_FAILURES",
]

#: relative tolerance of every inequality (x the coefficients' scale to the inequality's homogeneity).
RTOL = 1e-12
#: relative tolerance of the linear-precision test for functional patches (x the poles' size).
FUNCTIONAL_RTOL = 1e-12
#: at most this many failing entries are listed per condition (``failure_count`` has the total).
MAX_FAILURES = 50
#: subdivisions of the brute-force grids.
BRUTE_FORCE_GRID = 48
#: zoom steps of the brute-force refinement.
BRUTE_FORCE_REFINEMENTS = 12

_EDGES = (
    ("u = 0 (edge T2T3)", 1, 2),
    ("v = 0 (edge T3T1)", 2, 0),
    ("w = 0 (edge T1T2)", 0, 1),
)


def _fl(x: Any) -> float:
    return float(x)


def _bary_grid(m: int) -> np.ndarray:
    ij = np.array([(i, j) for i in range(m + 1) for j in range(m + 1 - i)], dtype=np.float64) / m
    return np.c_[ij, 1.0 - ij.sum(axis=1)]


def _evaluate(coeffs: np.ndarray, n: int, bary: np.ndarray) -> np.ndarray:
    """(k,) values of the scalar Bernstein polynomial (de Casteljau)."""
    return de_casteljau(np.asarray(coeffs, dtype=np.float64)[:, None], n, bary)[:, 0, 0, 0]  # type: ignore[no-any-return]


def _scale(coeffs: np.ndarray) -> float:
    return max(float(np.abs(coeffs).max()), 1e-300)


def _failures(mask: np.ndarray, values: np.ndarray, where: list[Any], key: str) -> dict[str, Any]:
    bad = np.flatnonzero(mask)
    return {
        "failure_count": int(bad.size),
        "failures": [{key: where[i], "value": _fl(values[i])} for i in bad[:MAX_FAILURES]],
    }


# ============================================================ functional patches
def functional_coefficients(surface: TriangularBezierSurface) -> tuple[np.ndarray | None, np.ndarray | None, str]:
    """The Bernstein coefficients f_ijk (z of the poles) and the triangle V1 V2 V3 of a functional patch.

    Returns:
        (coefficients (m,), triangle (3, 2), "") when the poles' (x, y) are the linear-precision positions
        ``(i/n) V1 + (j/n) V2 + (k/n) V3`` (within FUNCTIONAL_RTOL x size) of a triangle with non-zero
        area and the patch is polynomial (or has equal weights); else (None, None, reason).
    """
    if not isinstance(surface, TriangularBezierSurface):
        raise InvalidInput("expected a triangular_bezier surface", code="bad_type", field=())
    w = surface.weights
    if w is not None and float(np.ptp(w)) > FUNCTIONAL_RTOL * float(w.max()):
        return None, None, "rational patch with unequal weights: x, y are not linear in (u, v, w)"
    n = surface.degree
    idx = triangle_indices(n)
    corner = [int(np.flatnonzero(idx[:, c] == n)[0]) for c in range(3)]
    tri = surface.poles[corner, :2]
    size = max(float(np.linalg.norm(np.ptp(surface.poles, axis=0))), 1e-300)
    e1, e2 = tri[1] - tri[0], tri[2] - tri[0]
    longest = max(float(np.linalg.norm(tri[a] - tri[b])) for a, b in ((0, 1), (1, 2), (2, 0)))
    if not abs(float(e1[0] * e2[1] - e1[1] * e2[0])) > 1e-12 * longest * longest:
        return None, None, "the corner poles' (x, y) are collinear: no domain triangle"
    dev = np.linalg.norm(surface.poles[:, :2] - (idx / n) @ tri, axis=-1)
    if float(dev.max()) > FUNCTIONAL_RTOL * size:
        i = int(np.argmax(dev))
        return (
            None,
            None,
            f"pole {idx[i].tolist()} is {float(dev.max()):.3g} away from its linear-precision position "
            "(i/n) V1 + (j/n) V2 + (k/n) V3 in the (x, y) plane",
        )
    return surface.poles[:, 2].copy(), tri.copy(), ""


# ============================================================ positivity
def bernstein2_nonnegative(f0: float, f1: float, f2: float, tol: float = 0.0) -> dict[str, Any]:
    """Theorem 7.3.2: ``f0 (1-x)² + 2 f1 x (1-x) + f2 x² >= 0`` on [0, 1] ⇔ f0, f2 >= 0 and f1 + sqrt(f0 f2) >= 0."""
    checks = [
        ("f0 >= 0", f0, tol),
        ("f2 >= 0", f2, tol),
        ("f1 + sqrt(f0 f2) >= 0", f1 + sqrt(max(f0, 0.0) * max(f2, 0.0)), tol),
    ]
    failed = [{"condition": c, "value": _fl(v)} for c, v, t in checks if v < -t]
    return {"nonnegative": not failed, "failed": failed}


def quadratic_positivity(coeffs: Any, rtol: float = RTOL) -> dict[str, Any]:
    """Theorem 7.3.3 (exact): is the quadratic (u, v, w) K (u, v, w)ᵀ nonnegative on the triangle?

    Args:
        coeffs: the six coefficients in canonical order (T002, T011, T020, T101, T110, T200).
        rtol: relative tolerance (see the module docstring).

    Returns:
        ``{"nonnegative", "K", "det_K", "conditions": [{name, value, passed}], "failed": [...]}``; the
        (7.3.17) entries name the edge they belong to (Thm 7.3.2 on that edge).
    """
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    if f.shape != (6,):
        raise InvalidInput("a quadratic patch has six coefficients", code="bad_shape", field=("coefficients",))
    t = dict(zip(map(tuple, triangle_indices(2).tolist()), f.tolist(), strict=True))
    big_a, big_b, big_c = t[(2, 0, 0)], t[(0, 2, 0)], t[(0, 0, 2)]
    a, b, c = t[(0, 1, 1)], t[(1, 0, 1)], t[(1, 1, 0)]
    k = np.array([[big_a, c, b], [c, big_b, a], [b, a, big_c]])
    s = _scale(f)
    tol1, tol15, tol3 = rtol * s, rtol * s**1.5, rtol * s**3
    sa, sb, sc = (sqrt(max(x, 0.0)) for x in (big_a, big_b, big_c))
    det = big_a * (big_b * big_c - a * a) - c * (c * big_c - a * b) + b * (c * a - big_b * b)
    conds: list[tuple[str, float, float]] = [
        ("(7.3.17) A = T200 >= 0 (vertex T1)", big_a, tol1),
        ("(7.3.17) B = T020 >= 0 (vertex T2)", big_b, tol1),
        ("(7.3.17) C = T002 >= 0 (vertex T3)", big_c, tol1),
        ("(7.3.17) a + sqrt(BC) >= 0 (edge u = 0, T2T3)", a + sb * sc, tol1),
        ("(7.3.17) b + sqrt(CA) >= 0 (edge v = 0, T3T1)", b + sc * sa, tol1),
        ("(7.3.17) c + sqrt(AB) >= 0 (edge w = 0, T1T2)", c + sa * sb, tol1),
    ]
    edge_ok = all(v >= -tl for _, v, tl in conds)
    q18 = sa * sb * sc + a * sa + b * sb + c * sc
    c18, c19 = q18 >= -tol15, det >= -tol3
    out_conds = [{"name": nm, "value": _fl(v), "passed": bool(v >= -tl)} for nm, v, tl in conds]
    out_conds.append(
        {"name": "(7.3.18) sqrt(ABC) + a sqrt(A) + b sqrt(B) + c sqrt(C) >= 0", "value": q18, "passed": c18}
    )
    out_conds.append({"name": "(7.3.19) det K >= 0", "value": det, "passed": c19})
    failed = [c_ for c_ in out_conds[:6] if not c_["passed"]]
    if edge_ok and not (c18 or c19):
        failed.append({"name": "(7.3.18) or (7.3.19): neither holds", "value": max(q18, det), "passed": False})
    return {
        "nonnegative": bool(edge_ok and (c18 or c19)),
        "theorem": "7.3.3 (Hadeler 1983): necessary and sufficient",
        "K": k.tolist(),
        "det_K": det,
        "conditions": out_conds,
        "failed": failed,
    }


def quadratic_minimum(coeffs: Any) -> dict[str, Any]:
    """The exact minimum of a quadratic on the triangle, over the faces (brute force over the KKT candidates).

    Candidates: the three vertices, the critical point of each edge's quadratic, the critical point of
    the form restricted to the plane u + v + w = 1; the minimum over those inside the triangle.

    Returns:
        ``{"minimum", "at": [u, v, w]}``.
    """
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    t = dict(zip(map(tuple, triangle_indices(2).tolist()), f.tolist(), strict=True))
    k = np.array(
        [
            [t[(2, 0, 0)], t[(1, 1, 0)], t[(1, 0, 1)]],
            [t[(1, 1, 0)], t[(0, 2, 0)], t[(0, 1, 1)]],
            [t[(1, 0, 1)], t[(0, 1, 1)], t[(0, 0, 2)]],
        ]
    )
    cands = [np.eye(3)[i] for i in range(3)]
    for _, i, j in _EDGES:
        den = k[i, i] - 2 * k[i, j] + k[j, j]
        if den > 0:
            x = (k[i, i] - k[i, j]) / den
            if 0.0 < x < 1.0:
                p = np.zeros(3)
                p[i], p[j] = 1.0 - x, x
                cands.append(p)
    # interior: b = T3 + u (T1 - T3) + v (T2 - T3), grad = 0 is a 2 x 2 system (Cramer's rule)
    d1, d2, e3 = np.array([1.0, 0.0, -1.0]), np.array([0.0, 1.0, -1.0]), np.array([0.0, 0.0, 1.0])
    h11, h12, h22 = float(d1 @ k @ d1), float(d1 @ k @ d2), float(d2 @ k @ d2)
    g1, g2 = float(d1 @ k @ e3), float(d2 @ k @ e3)
    det2 = h11 * h22 - h12 * h12
    if abs(det2) > 1e-14 * max(h11 * h11, h22 * h22, h12 * h12, 1e-300):
        u, v = (-g1 * h22 + g2 * h12) / det2, (-g2 * h11 + g1 * h12) / det2
        p = e3 + u * d1 + v * d2
        if np.all(p >= 0.0):
            cands.append(p)
    vals = [float(p @ k @ p) for p in cands]
    best = int(np.argmin(vals))
    return {"minimum": vals[best], "at": cands[best].tolist()}


def brute_force_minimum(
    coeffs: Any, n: int, grid: int = BRUTE_FORCE_GRID, refinements: int = BRUTE_FORCE_REFINEMENTS
) -> dict[str, Any]:
    """The minimum of the scalar Bernstein polynomial on the triangle by sampling and zooming.

    A triangular grid of ``grid`` subdivisions, then ``refinements`` rounds around the five best points
    (a grid over the sub-triangle of half the previous size, clipped to the triangle).

    Returns:
        ``{"minimum", "at": [u, v, w], "evaluations"}``.
    """
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    pts = _bary_grid(grid)
    vals = _evaluate(f, n, pts)
    count = int(vals.size)
    h = 1.0 / grid
    local = _bary_grid(8) - 1.0 / 3.0  # a small triangle centred at 0
    for _ in range(refinements):
        best = pts[np.argsort(vals)[:5]]
        cand = (best[:, None, :] + 2.0 * h * local[None, :, :]).reshape(-1, 3)
        cand = np.clip(cand, 0.0, None)
        cand /= cand.sum(axis=1, keepdims=True)
        cv = _evaluate(f, n, cand)
        count += int(cv.size)
        pts, vals = np.concatenate([best, cand]), np.concatenate([np.sort(vals)[:5], cv])
        h *= 0.5
    i = int(np.argmin(vals))
    return {"minimum": float(vals[i]), "at": pts[i].tolist(), "evaluations": count}


def _positivity(f: np.ndarray, n: int, rtol: float) -> dict[str, Any]:
    idx = triangle_indices(n)
    s = _scale(f)
    tol = rtol * s
    corners = [int(np.flatnonzero(idx[:, c] == n)[0]) for c in range(3)]
    brute = brute_force_minimum(f, n)
    out: dict[str, Any] = {"brute_force": brute}
    neg_corner = [{"index": idx[c].tolist(), "value": _fl(f[c])} for c in corners if f[c] < -tol]
    if n == 1:
        out.update(
            nonnegative=not neg_corner,
            decided_by="linear: the three corner values (necessary and sufficient)",
            failed=neg_corner,
        )
    elif n == 2:
        q = quadratic_positivity(f, rtol)
        out.update(nonnegative=q["nonnegative"], decided_by=q["theorem"], theorem_7_3_3=q, failed=q["failed"])
        out["exact_minimum"] = quadratic_minimum(f)
        edges = {}
        for name, i, j in _EDGES:
            e = [np.zeros(3, int) for _ in range(3)]
            e[0][i], e[1][i], e[1][j], e[2][j] = 2, 1, 1, 2
            vals = [float(f[int(np.flatnonzero(np.all(idx == ee, axis=1))[0])]) for ee in e]
            edges[name] = bernstein2_nonnegative(vals[0], vals[1], vals[2], tol=tol)
        out["theorem_7_3_2_edges"] = edges
    else:
        neg = np.flatnonzero(f < -tol)
        if neg.size == 0:
            out.update(nonnegative=True, decided_by="all coefficients >= 0 (convex hull, property 7.3.1; sufficient)")
            out["failed"] = []
        elif neg_corner:
            out.update(nonnegative=False, decided_by="a corner coefficient < 0 (the value at that vertex)")
            out["failed"] = neg_corner
        else:
            verdict = False if brute["minimum"] < -tol else None
            out.update(
                nonnegative=verdict,
                decided_by="brute-force minimum < 0" if verdict is False else "undecided: no exact test for n > 2",
                failed=[{"index": idx[i].tolist(), "value": _fl(f[i])} for i in neg[:MAX_FAILURES]],
            )
    out["brute_force_agrees"] = out["nonnegative"] is None or (brute["minimum"] >= -tol) == out["nonnegative"]
    return out


# ============================================================ convexity
def nabla_nets(coeffs: Any, n: int) -> np.ndarray:
    """(3, m_{n-2}) ∇1, ∇2, ∇3 T_ijk (i + j + k = n - 2, canonical order) of (7.3.32)–(7.3.34).

    ``∇1 T_ijk = (E1 - E2)(E1 - E3) T_ijk = T_{i+2,j,k} - T_{i+1,j+1,k} - T_{i+1,j,k+1} + T_{i,j+1,k+1}``
    and cyclically.
    """
    if n < 2:
        return np.zeros((3, 0))
    d = to_dense(np.asarray(coeffs, dtype=np.float64)[:, None], n)[..., 0]

    def t(i: int, j: int) -> float:
        return float(d[i, j])

    out = np.zeros((3, (n - 1) * n // 2))
    for r, (i, j, _k) in enumerate(triangle_indices(n - 2).tolist()):
        # E_a E_b T_ijk in the dense layout (the third index is implied by the first two)
        e11, e22, e33 = t(i + 2, j), t(i, j + 2), t(i, j)
        e12, e13, e23 = t(i + 1, j + 1), t(i + 1, j), t(i, j + 1)
        out[0, r] = e11 - e12 - e13 + e23
        out[1, r] = e22 - e23 - e12 + e13
        out[2, r] = e33 - e13 - e23 + e12
    return out


def three_direction_convexity(coeffs: Any, n: int, rtol: float = RTOL) -> dict[str, Any]:
    """Definition 7.3.7: ∇_l T_ijk >= 0 for l = 1, 2, 3 (u-, v-, w-direction convex); Thm 7.3.6 (sufficient)."""
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    nab = nabla_nets(f, n)
    tol = rtol * _scale(f)
    where = triangle_indices(max(n - 2, 0)).tolist() if n >= 2 else []
    out: dict[str, Any] = {"holds": bool(np.all(nab >= -tol))}
    for l, eq in enumerate(("(7.3.32) ∇1 (u-direction)", "(7.3.33) ∇2 (v-direction)", "(7.3.34) ∇3 (w-direction)")):
        out[eq] = _failures(nab[l] < -tol, nab[l], where, "index")
    return out


def weak_convexity(coeffs: Any, n: int, rtol: float = RTOL) -> dict[str, Any]:
    """(7.3.36): (∇1 + ∇3) T >= 0, (∇2 + ∇3) T >= 0, ∇1∇2 + ∇2∇3 + ∇3∇1 >= 0; Thm 7.3.7 (sufficient,
    necessary for n = 2, 3)."""
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    nab = nabla_nets(f, n)
    s = _scale(f)
    where = triangle_indices(max(n - 2, 0)).tolist() if n >= 2 else []
    parts = {
        "(∇1 + ∇3) T >= 0": (nab[0] + nab[2], rtol * s),
        "(∇2 + ∇3) T >= 0": (nab[1] + nab[2], rtol * s),
        "∇1∇2 + ∇2∇3 + ∇3∇1 >= 0": (nab[0] * nab[1] + nab[1] * nab[2] + nab[2] * nab[0], rtol * s * s),
    }
    out: dict[str, Any] = {"holds": all(bool(np.all(v >= -tl)) for v, tl in parts.values())}
    for name, (v, tl) in parts.items():
        out[name] = _failures(v < -tl, v, where, "index")
    return out


def pointwise_convexity(coeffs: Any, n: int, bary: np.ndarray, rtol: float = RTOL) -> dict[str, Any]:
    """Theorems 7.3.4–7.3.5 at sample points: D_l = n(n-1) Σ B^{n-2}_ijk ∇_l T_ijk (7.3.35) and (7.3.31).

    Returns:
        ``{"holds", "D": (k, 3) list, conditions with failures "at": [u, v, w]}``.
    """
    f = np.asarray(coeffs, dtype=np.float64).ravel()
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    if n < 2:
        dd = np.zeros((b.shape[0], 3))
    else:
        nab = nabla_nets(f, n)
        dd = n * (n - 1) * de_casteljau(nab.T, n - 2, b)[:, 0, 0, :]
    s = _scale(f) * max(n * (n - 1), 1)
    where = b.tolist()
    parts = {
        "D1 + D3 >= 0": (dd[:, 0] + dd[:, 2], rtol * s),
        "D2 + D3 >= 0": (dd[:, 1] + dd[:, 2], rtol * s),
        "D1 D2 + D2 D3 + D3 D1 >= 0": (
            dd[:, 0] * dd[:, 1] + dd[:, 1] * dd[:, 2] + dd[:, 2] * dd[:, 0],
            rtol * s * s,
        ),
    }
    out: dict[str, Any] = {"holds": all(bool(np.all(v >= -tl)) for v, tl in parts.values()), "samples": b.shape[0]}
    for name, (v, tl) in parts.items():
        out[name] = _failures(v < -tl, v, where, "at")
    out["D"] = dd
    return out


def sampled_hessian(surface: TriangularBezierSurface, bary: np.ndarray, rtol: float = RTOL) -> dict[str, Any]:
    """Brute force: the smallest eigenvalue of the Hessian of z over the surface's own parameters, sampled.

    Uses the surface's native second derivatives (z component; d/dx with a domain triangle, else
    d/du with w = 1 - u - v); the patch is convex iff the Hessian is positive semidefinite everywhere.
    """
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    u, v = surface.from_barycentric(b)
    d = surface.derivatives(u, v, 2)[..., 2]
    h11, h12, h22 = d[:, 2, 0], d[:, 1, 1], d[:, 0, 2]
    lam = 0.5 * (h11 + h22) - np.sqrt((0.5 * (h11 - h22)) ** 2 + h12 * h12)
    scale = max(float(np.abs(d[:, 2, 0]).max()), float(np.abs(d[:, 0, 2]).max()), float(np.abs(h12).max()), 1e-300)
    n = surface.degree
    scale = max(scale, _scale(surface.poles[:, 2]) * max(n * (n - 1), 1))
    tol = rtol * scale
    i = int(np.argmin(lam))
    return {
        "convex": bool(lam.min() >= -tol),
        "min_eigenvalue": float(lam.min()),
        "at": b[i].tolist(),
        "samples": b.shape[0],
        "violations": int((lam < -tol).sum()),
    }


def _convexity(surface: TriangularBezierSurface, f: np.ndarray, n: int, samples: int, rtol: float) -> dict[str, Any]:
    bary = _bary_grid(samples)
    three = three_direction_convexity(f, n, rtol)
    weak = weak_convexity(f, n, rtol)
    point = pointwise_convexity(f, n, bary, rtol)
    point.pop("D")
    brute = sampled_hessian(surface, bary, rtol)
    if n <= 1:
        verdict: bool | None = True
        by = "linear"
    elif n <= 3:
        verdict = weak["holds"]
        by = "(7.3.36) weak convexity: necessary and sufficient for n = 2, 3 (Thm 7.3.7)"
    elif three["holds"] or weak["holds"]:
        verdict = True
        by = "(7.3.32-34) three-direction convexity" if three["holds"] else "(7.3.36) weak convexity (sufficient)"
    elif not point["holds"]:
        verdict = False
        by = "(7.3.31) fails at a sample point (Thm 7.3.5)"
    else:
        verdict = None
        by = "undecided: the sufficient net conditions fail and (7.3.31) holds at every sample"
    return {
        "convex": verdict,
        "decided_by": by,
        "three_direction": three,
        "weak": weak,
        "pointwise": point,
        "brute_force_hessian": brute,
        "brute_force_agrees": verdict is None or verdict == brute["convex"],
    }


def analyze_triangular(surface: TriangularBezierSurface, samples: int = 24, rtol: float = RTOL) -> dict[str, Any]:
    """The JSON-ready positivity and convexity report of a functional triangular patch.

    Args:
        surface: a ``TriangularBezierSurface``.
        samples: subdivisions of the triangular sample grid of the pointwise and Hessian checks.
        rtol: relative tolerance of the inequalities.

    Returns:
        ``{"functional": False, "reason"}`` for a patch that is not functional; else ``{"functional": True,
        "degree", "triangle", "coefficients", "positivity", "convexity"}``.

    Raises:
        InvalidInput: not a triangular patch (``bad_type``), samples outside 2..200 (``bad_value``).
    """
    if isinstance(samples, bool) or not isinstance(samples, int | np.integer) or not 2 <= samples <= 200:
        raise InvalidInput("samples must be an integer in 2..200", code="bad_value", field=("samples",))
    f, tri, reason = functional_coefficients(surface)
    if f is None or tri is None:
        return {"functional": False, "reason": reason}
    n = surface.degree
    out = {
        "functional": True,
        "degree": n,
        "triangle": tri.tolist(),
        "coefficients": [
            {"index": ijk, "value": _fl(x)} for ijk, x in zip(triangle_indices(n).tolist(), f, strict=True)
        ],
        "positivity": _positivity(f, n, rtol),
        "convexity": _convexity(surface, f, n, int(samples), rtol),
    }
    return _jsonable(out)  # type: ignore[no-any-return]


def _jsonable(x: Any) -> Any:
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, list | tuple):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x
