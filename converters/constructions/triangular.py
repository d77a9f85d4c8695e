"""Triangular Bernstein–Bézier patches: barycentric de Casteljau, blossom, elevation, exact OCCT conversion.

math-spec §10 (Ch.7 §7.3; Farin, CAGD 3 (1986) 83–127). A degree-n patch is
``T(u, v, w) = Σ_{i+j+k=n} n!/(i! j! k!) u^i v^j w^k T_ijk`` with u + v + w = 1 (7.3.5). Its native
evaluator is the barycentric de Casteljau algorithm (property 7.3.2), run on homogeneous points
(w x, w y, w z, w) for rational patches; derivatives are blossoms with direction arguments
(``n b(d, x^{n-1})``, ``n (n-1) b(d1, d2, x^{n-2})``), i.e. differences of the last de Casteljau
levels. Two more evaluators are kept for testing: the direct Bernstein sum (7.3.5) and the domain
form (7.3.7)/(7.3.10) expanded into the power basis ``Σ n!/(a! b! (n-a-b)!) u^a v^b Δ1^a Δ2^b T_00``.

Nets are held in two layouts: *flat* ``(m, d)`` in the canonical index order of ``triangle_indices``
(i outer, j inner, k = n - i - j; m = (n+1)(n+2)/2), and *dense* ``(n+1, n+1, d)`` with
``N[i, j] = T_{i, j, n-i-j}`` (entries with i + j > n are ignored). One de Casteljau step on a dense
net is ``u N[1:, :-1] + v N[:-1, 1:] + w N[:-1, :-1]`` — vectorized over points.

Exact conversions (OCCT has no triangular surface):

* ``degenerate`` (math-spec §10.5): (s, t) ∈ [0, 1]² → (u, v, w) = (s, (1-s) t, (1-s)(1-t)) gives one
  n x n Bézier patch ``Q_{i,l} = Σ_j C(n-i, j) C(i, l-j) / C(n, l) T_{i, j, n-i-j}``; row i = n
  collapses to T_n00 (the edge s = 1). Parameter map (u, v, w) → (s, t) = (u, v / (v + w)) (at the
  vertex u = 1: s = 1, t = 0; any t gives the same point).
* ``three_quads``: the triangle is split at its centroid C into the quads (T1, M12, C, M13),
  (T2, M23, C, M21), (T3, M31, C, M32) (M = edge midpoints). Each is the image of the unit square
  under the bilinear map ``L(s, t) = (1-s)(1-t) A + s (1-t) B + (1-s) t D + s t C`` and the patch
  composed with it is a rectangular patch of bidegree (n, n) whose net is read off the blossom:
  ``c_{a,b} = Σ_k C(a,k) C(n-a,b-k)/C(n,b) · b(C^k, B^{a-k}, D^{b-k}, A^{n-a-b+k})`` (exact; the
  same formula with the quad (T3, T1, T2, T1) reproduces ``degenerate``). In the quad's frame (its
  vertex first, then the next and the previous vertex) ``v' = s (3-t)/6``, ``w' = t (3-s)/6``; the
  inverse solves ``t² - (3 - 2v' + 2w') t + 6 w' = 0`` (smaller root) and ``s = 6 v' / (3 - t)``.

Neither map from the construction's (u, v) to a patch's (s, t) is a per-direction scale, so the
conversion carries ``inverse_jacobian``: ``J[:, a, b] = d(construction param b) / d(patch param a)``, with
which the cross-check pushes the native first derivatives into each patch's parameters (finite at
the collapsed edge, where the inverse map is singular). ``JACOBIAN_SUPPORTED`` tells whether this
build's ``Conversion`` has the field (see the report for the diff to ``surface.py`` and
``crosscheck.py``).

Parameters: without ``domain_triangle`` the surface's (u, v) are barycentric (w = 1 - u - v) on the
triangle u, v >= 0, u + v <= 1. With ``domain_triangle`` [[x1, y1], [x2, y2], [x3, y3]] they are
Cartesian (x, y) in that triangle, converted by (u, v, w) = [1 x y] · M⁻¹ with M's rows (1, x_i, y_i)
(erratum E12); derivatives are then with respect to x and y (chain rule: the direction vectors are
the rows 1 and 2 of M⁻¹).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from math import comb, factorial, sqrt
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.basis import bernstein_triangle, triangle_indices
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput, OutOfDomain, prefixed
from ..core.evaluation import rational_quotient, unit_normals
from ..core.surface import Conversion, Domain, Surface
from ..core.validate import (
    as_float_array,
    check_degree,
    check_nder,
    check_points,
    check_weights,
    frozen,
)

__all__ = [
    "TriangularBezierSurface",
    "CONVERSIONS",
    "BARYCENTRIC_TOLERANCE",
    "JACOBIAN_SUPPORTED",
    "triangle_indices",
    "to_dense",
    "to_flat",
    "cartesian_to_barycentric",
    "de_casteljau_levels",
    "de_casteljau",
    "tangent_plane_points",
    "bernstein_sum",
    "domain_form",
    "blossom",
    "elevate_net",
    "subdivide_net",
    "degenerate_net",
    "bilinear_patch_net",
    "three_quad_nets",
    "EXAMPLES",
]

#: conversions to OCCT offered by ``conversion``.
CONVERSIONS = ("degenerate", "three_quads")
#: barycentric coordinates may be this far below 0 (or sum this far from 1) and still count as valid.
BARYCENTRIC_TOLERANCE = 1e-12
#: |signed area| below this x (longest edge)² makes a triangle degenerate.
AREA_TOLERANCE = 1e-12
#: highest derivative order of the native evaluator.
MAX_NDER = 2
#: highest degree reached by ``elevation_convergence`` (bounds its O(N³) work).
MAX_CONVERGENCE_DEGREE = 400
#: points per chunk of the vectorized de Casteljau (cache-sized; measured fastest for degrees 3-25).
_CHUNK = 1024

#: whether ``Conversion`` has the ``jacobian`` field (the proposed change to surface.py / crosscheck.py).
JACOBIAN_SUPPORTED = "inverse_jacobian" in {f.name for f in dataclasses.fields(Conversion)}

#: barycentric directions d/du and d/dv of the domain form (w = 1 - u - v).
_BARY_DIRS = np.array([[1.0, 0.0, -1.0], [0.0, 1.0, -1.0]])
#: the quad split at the centroid, in the quad's own frame (its vertex is (1, 0, 0)): B, D, C.
_QUAD_B = np.array([0.5, 0.5, 0.0])
_QUAD_D = np.array([0.5, 0.0, 0.5])
_QUAD_C = np.array([1.0, 1.0, 1.0]) / 3.0
#: coordinate permutations putting quad q's vertex first, then the next vertex, then the previous one.
_QUAD_PERMS = ((0, 1, 2), (1, 2, 0), (2, 0, 1))

Spec = dict[str, Any]


# ============================================================ index layouts
def to_dense(flat: np.ndarray, n: int) -> np.ndarray:
    """Flat (m, d) net in canonical order -> dense (n+1, n+1, d), ``N[i, j] = T_{i, j, n-i-j}``, zeros elsewhere."""
    flat = np.asarray(flat, dtype=np.float64)
    idx = triangle_indices(n)
    out = np.zeros((n + 1, n + 1) + flat.shape[1:])
    out[idx[:, 0], idx[:, 1]] = flat
    return out


def to_flat(dense: np.ndarray, n: int) -> np.ndarray:
    """Dense (n+1, n+1, d) -> flat (m, d) in canonical order."""
    idx = triangle_indices(n)
    return np.asarray(dense[idx[:, 0], idx[:, 1]])


def _permuted(flat: np.ndarray, n: int, perm: Sequence[int]) -> np.ndarray:
    """The flat net with barycentric coordinates reordered: new coordinate c is old coordinate perm[c]."""
    idx = triangle_indices(n)
    new = idx[:, list(perm)]
    out = np.zeros((n + 1, n + 1) + flat.shape[1:])
    out[new[:, 0], new[:, 1]] = flat
    return out


def cartesian_to_barycentric(triangle: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """(k, 3) barycentric coordinates of (x, y) in ``triangle`` (3, 2): [1 x y] · M⁻¹ (math-spec §10.1, E12)."""
    m = np.c_[np.ones(3), triangle]
    rows = np.c_[np.ones(np.size(x)), np.ravel(x), np.ravel(y)]
    return np.asarray(rows @ np.linalg.inv(m))


# ============================================================ evaluators on nets
def _rows(dense: np.ndarray, k: int) -> list[np.ndarray]:
    """The dense net (r+1, r+1, d) as packed rows for k points: ``rows[i]`` is (r+1-i, d, k), entry j = T_{i,j}."""
    r = dense.shape[0] - 1
    d = dense.shape[-1]
    return [
        np.ascontiguousarray(np.broadcast_to(dense[i, : r + 1 - i, :, None], (r + 1 - i, d, k))) for i in range(r + 1)
    ]


def _step_rows(rows: list[np.ndarray], u: Any, v: Any, w: Any) -> list[np.ndarray]:
    """One de Casteljau (or direction) step on packed rows; u, v, w are (k,) arrays or numbers."""
    r = len(rows) - 1
    out = []
    for i in range(r):
        a = rows[i][: r - i] * w
        a += rows[i][1 : r - i + 1] * v
        a += rows[i + 1][: r - i] * u
        out.append(a)
    return out


def _rows_to_dense(rows: list[np.ndarray]) -> np.ndarray:
    """Packed rows of level r -> dense (k, r+1, r+1, d)."""
    r = len(rows) - 1
    d, k = rows[0].shape[1:]
    out = np.zeros((k, r + 1, r + 1, d))
    for i, row in enumerate(rows):
        out[:, i, : r + 1 - i] = np.moveaxis(row, 2, 0)
    return out


def _step(net: np.ndarray, b: np.ndarray) -> np.ndarray:
    """One de Casteljau step (or blossom step with a direction) on dense nets (k, r+1, r+1, d); b (k, 3)."""
    u, v, w = (b[:, c, None, None, None] for c in range(3))
    return u * net[:, 1:, :-1] + v * net[:, :-1, 1:] + w * net[:, :-1, :-1]  # type: ignore[no-any-return]


def de_casteljau_levels(flat: np.ndarray, n: int, bary: np.ndarray) -> list[np.ndarray]:
    """Every level of the barycentric de Casteljau algorithm (property 7.3.2).

    Args:
        flat: (m, d) control points in canonical order.
        n: the degree.
        bary: (k, 3) barycentric points (need not lie in the triangle: Cor. 7.3.1).

    Returns:
        ``levels[r]`` is the dense (k, n-r+1, n-r+1, d) net ``T^r_{i,j,k}`` stored at ``[:, i, j]``;
        ``levels[n][:, 0, 0]`` is the point.
    """
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    net = np.broadcast_to(to_dense(flat, n), (b.shape[0], n + 1, n + 1, flat.shape[-1]))
    out = [np.array(net)]
    for _ in range(n):
        out.append(_step(out[-1], b))
    return out


def de_casteljau(flat: np.ndarray, n: int, bary: np.ndarray, stop: int = 0) -> np.ndarray:
    """The de Casteljau net after ``n - stop`` steps at each point: (k, stop+1, stop+1, d) (chunked).

    ``stop = 0`` gives the points as ``[:, 0, 0]``; ``stop = 1`` the tangent-plane level ``T^{n-1}``.
    """
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    dense = to_dense(flat, n)
    out = np.empty((b.shape[0], stop + 1, stop + 1, dense.shape[-1]))
    for s in range(0, b.shape[0], _CHUNK):
        bb = b[s : s + _CHUNK]
        rows = _rows(dense, bb.shape[0])
        for _ in range(n - stop):
            rows = _step_rows(rows, bb[:, 0], bb[:, 1], bb[:, 2])
        out[s : s + _CHUNK] = _rows_to_dense(rows)
    return out


def tangent_plane_points(flat_h: np.ndarray, n: int, bary: np.ndarray) -> np.ndarray:
    """Property 7.3.5: (k, 3, 3) the points T^{n-1}_100, T^{n-1}_010, T^{n-1}_001 of the last de Casteljau step.

    Args:
        flat_h: (m, 4) homogeneous control points (w x, w y, w z, w) (weights 1 for a polynomial patch).
        n: the degree.
        bary: (k, 3) barycentric points.

    Returns:
        Their Euclidean images; the tangent plane at T(u, v, w) is the plane through them (the point is
        their combination with weights u w100, v w010, w w001).
    """
    lvl = de_casteljau(flat_h, n, bary, stop=1)
    h = np.stack([lvl[:, 1, 0], lvl[:, 0, 1], lvl[:, 0, 0]], axis=1)
    return h[..., :3] / h[..., 3:]  # type: ignore[no-any-return]


def bernstein_sum(flat: np.ndarray, n: int, bary: np.ndarray) -> np.ndarray:
    """The direct sum (7.3.5) ``Σ n!/(i! j! k!) u^i v^j w^k T_ijk`` (``basis.bernstein_triangle``): (k, d)."""
    return bernstein_triangle(n, bary) @ np.asarray(flat, dtype=np.float64)  # type: ignore[no-any-return]


def domain_form(flat: np.ndarray, n: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The domain form (7.3.7) on D = {u, v >= 0, u + v <= 1} through (7.3.10) in the power basis.

    ``T(u, v) = (I + u Δ1 + v Δ2)^n T_00 = Σ_{a+b<=n} n!/(a! b! (n-a-b)!) u^a v^b Δ1^a Δ2^b T_00`` with
    ``T_ij = T_{i, j, n-i-j}`` and the forward differences Δ1 = E1 - I, Δ2 = E2 - I. A third,
    independent evaluator for tests; the power form loses accuracy at high degree.
    """
    dense = to_dense(flat, n)
    uu, vv = np.ravel(u).astype(np.float64), np.ravel(v).astype(np.float64)
    out = np.zeros((uu.size, dense.shape[-1]))
    for a in range(n + 1):
        for b in range(n + 1 - a):
            diff = np.zeros(dense.shape[-1])
            for p in range(a + 1):
                for q in range(b + 1):
                    diff += (-1) ** (a - p + b - q) * comb(a, p) * comb(b, q) * dense[p, q]
            c = factorial(n) // (factorial(a) * factorial(b) * factorial(n - a - b))
            out += c * (uu**a * vv**b)[:, None] * diff
    return out


def _derivative_nets(dense_h: np.ndarray, n: int, bary: np.ndarray, dirs: np.ndarray, nder: int) -> np.ndarray:
    """(k, K, K, d): d^{a+b} / dd1^a dd2^b of the (homogeneous) patch along barycentric directions.

    ``n!/(n-a-b)! · b(d1^a, d2^b, x^{n-a-b})``: de Casteljau to level n - min(nder, n), then a steps
    with d1, b with d2 and the remaining steps at the point (the blossom is symmetric).
    """
    b = np.asarray(bary, dtype=np.float64).reshape(-1, 3)
    m = min(nder, n)
    out = np.zeros((b.shape[0], nder + 1, nder + 1, dense_h.shape[-1]))
    d1, d2 = (tuple(float(x) for x in d) for d in dirs)
    for s in range(0, b.shape[0], _CHUNK):
        bb = b[s : s + _CHUNK]
        pt = (bb[:, 0], bb[:, 1], bb[:, 2])
        rows = _rows(dense_h, bb.shape[0])
        for _ in range(n - m):
            rows = _step_rows(rows, *pt)
        for a in range(m + 1):
            for c in range(m + 1 - a):
                x = rows
                for _ in range(a):
                    x = _step_rows(x, *d1)
                for _ in range(c):
                    x = _step_rows(x, *d2)
                for _ in range(m - a - c):
                    x = _step_rows(x, *pt)
                out[s : s + _CHUNK, a, c] = (factorial(n) // factorial(n - a - c)) * x[0][0].T
    return out


def blossom(flat: np.ndarray, n: int, args: np.ndarray) -> np.ndarray:
    """The blossom (polar form) ``b(x_1, ..., x_n)`` of the net: n de Casteljau steps at the given points.

    Args:
        flat: (m, d) control points.
        n: the degree.
        args: (n, 3) barycentric points (or directions, rows summing to 0); order is irrelevant.

    Returns:
        (d,) the blossom value; ``b(x, ..., x) = T(x)`` and ``b(T1^i, T2^j, T3^k) = T_ijk``.
    """
    a = np.asarray(args, dtype=np.float64).reshape(n, 3)
    net = to_dense(flat, n)[None]
    for r in range(n):
        net = _step(net, a[r : r + 1])
    return net[0, 0, 0]  # type: ignore[no-any-return]


def elevate_net(flat: np.ndarray, n: int) -> np.ndarray:
    """Degree elevation (7.3.12): ``T̂_ijk = (i T_{i-1,j,k} + j T_{i,j-1,k} + k T_{i,j,k-1}) / (n+1)``.

    Returns:
        (m', d) flat net of degree n + 1 (apply to homogeneous points for rational patches).
    """
    dense = to_dense(flat, n)
    d = dense.shape[-1]
    pad = np.zeros((n + 2, n + 2, d))
    pad[: n + 1, : n + 1] = dense
    i = np.arange(n + 2)[:, None]
    j = np.arange(n + 2)[None, :]
    k = np.maximum(n + 1 - i - j, 0)
    shift_i = np.zeros_like(pad)
    shift_i[1:] = pad[:-1]
    shift_j = np.zeros_like(pad)
    shift_j[:, 1:] = pad[:, :-1]
    out = (i[..., None] * shift_i + j[..., None] * shift_j + k[..., None] * pad) / (n + 1)
    return to_flat(out, n + 1)


def subdivide_net(flat: np.ndarray, n: int, corners: np.ndarray) -> np.ndarray:
    """The net of the patch over the sub-triangle H1 H2 H3 (property 7.3.4, (7.3.13)–(7.3.14)).

    ``T*_ijk = b(H1^i, H2^j, H3^k)`` (the blossom). For H2 = T2, H3 = T3 this is ``T^i_{0jk}(H1)``,
    level i of de Casteljau at H1 (erratum E13). The H may lie outside the triangle (Cor. 7.3.1).

    Args:
        flat: (m, d) control points.
        n: the degree.
        corners: (3, 3) barycentric rows H1, H2, H3.

    Returns:
        (m, d) flat net over H1 H2 H3.
    """
    h = np.asarray(corners, dtype=np.float64).reshape(3, 3)
    out = np.zeros((n + 1, n + 1, flat.shape[-1]))
    n1 = to_dense(flat, n)[None]
    for i in range(n + 1):
        n2 = n1
        for j in range(n + 1 - i):
            n3 = n2
            for _ in range(n - i - j):
                n3 = _step(n3, h[2:3])
            out[i, j] = n3[0, 0, 0]
            if j < n - i:
                n2 = _step(n2, h[1:2])
        if i < n:
            n1 = _step(n1, h[0:1])
    return to_flat(out, n)


# ============================================================ exact conversions
def degenerate_net(flat: np.ndarray, n: int) -> np.ndarray:
    """The n x n Bézier net of T(s, (1-s) t, (1-s)(1-t)) (math-spec §10.5): (n+1, n+1, d).

    ``Q_{i,l} = Σ_{j=max(0,l-i)}^{min(n-i,l)} C(n-i, j) C(i, l-j) / C(n, l) T_{i, j, n-i-j}``; row i = n
    is T_n00 repeated (the collapsed edge s = 1). Apply to homogeneous points for rational patches.
    """
    dense = to_dense(flat, n)
    out = np.zeros((n + 1, n + 1, dense.shape[-1]))
    for i in range(n + 1):
        for l in range(n + 1):
            for j in range(max(0, l - i), min(n - i, l) + 1):
                out[i, l] += comb(n - i, j) * comb(i, l - j) / comb(n, l) * dense[i, j]
    return out


def bilinear_patch_net(dense: np.ndarray, n: int, b_pt: np.ndarray, d_pt: np.ndarray, c_pt: np.ndarray) -> np.ndarray:
    """The (n, n) Bézier net of the patch composed with a bilinear map of the unit square, by blossoming.

    The map is ``L(s, t) = (1-s)(1-t) A + s(1-t) B + (1-s) t D + s t C`` with A = (1, 0, 0), the first
    vertex of the net's frame (permute the net first for another vertex). Pairing the s- and
    t-arguments of the bi-blossom at random gives
    ``c_{a,b} = Σ_k C(a,k) C(n-a,b-k)/C(n,b) · b(C^k, B^{a-k}, D^{b-k}, A^{n-a-b+k})``; blossom steps at
    A = (1, 0, 0) only select entries, so the table costs C(n+3, 3) de Casteljau steps.

    Args:
        dense: (n+1, n+1, d) dense net.
        n: the degree.
        b_pt, d_pt, c_pt: barycentric (3,) images of (s, t) = (1, 0), (0, 1), (1, 1).

    Returns:
        (n+1, n+1, d), index [a, b] with a along s and b along t.
    """
    d = dense.shape[-1]
    table = np.zeros((n + 1, n + 1, n + 1, d))  # [kC, kD, kB]
    bc, bd, bb = (np.asarray(p, dtype=np.float64).reshape(1, 3) for p in (c_pt, d_pt, b_pt))
    n_c = dense[None]
    for kc in range(n + 1):
        n_d = n_c
        for kd in range(n + 1 - kc):
            n_b = n_d
            for kb in range(n + 1 - kc - kd):
                table[kc, kd, kb] = n_b[0, n - kc - kd - kb, 0]
                if kb < n - kc - kd:
                    n_b = _step(n_b, bb)
            if kd < n - kc:
                n_d = _step(n_d, bd)
        if kc < n:
            n_c = _step(n_c, bc)
    out = np.zeros((n + 1, n + 1, d))
    for a in range(n + 1):
        for b in range(n + 1):
            for k in range(max(0, a + b - n), min(a, b) + 1):
                out[a, b] += comb(a, k) * comb(n - a, b - k) / comb(n, b) * table[k, b - k, a - k]
    return out


def three_quad_nets(flat: np.ndarray, n: int) -> list[np.ndarray]:
    """The three (n+1, n+1, d) nets of the split at the centroid, quad q at vertex T_{q+1}.

    Quad q is (T_q, M_{q,next}, C, M_{q,prev}) with s running towards the next vertex's midpoint and
    t towards the previous one's (orientation of the triangle kept).
    """
    return [bilinear_patch_net(_permuted(flat, n, p), n, _QUAD_B, _QUAD_D, _QUAD_C) for p in _QUAD_PERMS]


def _quad_inverse(bp: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(s, t) of barycentric points given in the quad's frame (its vertex first)."""
    v, w = bp[:, 1], bp[:, 2]
    beta = 3.0 - 2.0 * v + 2.0 * w
    disc = np.sqrt(np.maximum(beta * beta - 24.0 * w, 0.0))
    t = np.clip(12.0 * w / (beta + disc), 0.0, 1.0)
    s = np.clip(6.0 * v / (3.0 - t), 0.0, 1.0)
    return s, t


def _quad_bary_derivatives(s: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """d(barycentric)/ds and /dt, (k, 3) each, in the quad's frame."""
    dv_ds, dv_dt = (3.0 - t) / 6.0, -s / 6.0
    dw_ds, dw_dt = -t / 6.0, (3.0 - s) / 6.0
    ds = np.stack([-(dv_ds + dw_ds), dv_ds, dw_ds], axis=1)
    dt = np.stack([-(dv_dt + dw_dt), dv_dt, dw_dt], axis=1)
    return ds, dt


def _bezier_patch(net_h: np.ndarray, rational: bool) -> BSplineSurface:
    n = net_h.shape[0] - 1
    ends = np.array([0.0] * (n + 1) + [1.0] * (n + 1))
    return BSplineSurface.from_homogeneous(n, n, ends, ends, net_h, rational)


# ============================================================ field validation
def _check_triangle(value: Any, name: str = "domain_triangle") -> np.ndarray:
    tri = as_float_array(value, (name,), ndim=2)
    if tri.shape != (3, 2):
        raise InvalidInput(
            f"{name} must be [[x1, y1], [x2, y2], [x3, y3]], got shape {list(tri.shape)}",
            code="bad_shape",
            field=(name,),
        )
    if np.any(np.abs(tri) > limits.MAX_COORDINATE):
        raise InvalidInput(
            f"coordinates of {name} must be <= {limits.MAX_COORDINATE:g}", code="coordinate_too_large", field=(name,)
        )
    e1, e2 = tri[1] - tri[0], tri[2] - tri[0]
    area2 = float(e1[0] * e2[1] - e1[1] * e2[0])
    longest = max(float(np.linalg.norm(tri[a] - tri[b])) for a, b in ((0, 1), (1, 2), (2, 0)))
    if not abs(area2) > AREA_TOLERANCE * longest * longest:
        raise InvalidInput(
            f"{name} has zero area (its vertices are collinear or coincide): barycentric coordinates are undefined",
            code="degenerate_triangle",
            field=(name,),
        )
    return tri


def _check_index(value: Any, n: int, p: int) -> tuple[int, int, int]:
    where = ("poles", p, "index")
    if isinstance(value, str | bytes) or not isinstance(value, Sequence) or len(value) != 3:
        raise InvalidInput("index must be [i, j, k]", code="bad_index", field=where)
    if any(isinstance(x, bool) or not isinstance(x, int | np.integer) for x in value):
        raise InvalidInput(f"index entries must be integers, got {list(value)!r}", code="bad_index", field=where)
    i, j, k = (int(x) for x in value)
    if min(i, j, k) < 0 or i + j + k != n:
        raise InvalidInput(
            f"index {[i, j, k]} must have entries >= 0 summing to the degree {n}", code="bad_index", field=where
        )
    return i, j, k


# ============================================================ the construction
@dataclass(frozen=True, eq=False)
class TriangularBezierSurface(Surface):
    """A (rational) triangular Bernstein–Bézier patch of degree n (Ch.7 §7.3, math-spec §10).

    Construction parameters: barycentric (u, v) with w = 1 - u - v on u, v >= 0, u + v <= 1; or, with
    ``domain_triangle``, Cartesian (x, y) in that triangle (then derivatives are d/dx, d/dy).

    Attributes:
        degree: n (1..25).
        poles: (m, 3) control points T_ijk in the canonical order of ``triangle_indices(n)``,
            m = (n+1)(n+2)/2.
        weights: (m,) positive weights, or None (polynomial patch).
        domain_triangle: (3, 2) vertices T1, T2, T3 in the (x, y) plane, or None.
        conversion: ``degenerate`` (one n x n patch, edge s = 1 collapsed) or ``three_quads``.
    """

    kind: ClassVar[str] = "triangular_bezier"
    tensor_domain: ClassVar[bool] = False

    degree: int
    poles: np.ndarray
    weights: np.ndarray | None = None
    domain_triangle: np.ndarray | None = None
    conversion: str = "degenerate"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        n = check_degree(self.degree, ("degree",))
        m = (n + 1) * (n + 2) // 2
        poles = check_points(self.poles, ("poles",), ndim=1)
        if poles.shape[0] != m:
            raise InvalidInput(
                f"a degree-{n} triangular patch has (n+1)(n+2)/2 = {m} poles, got {poles.shape[0]}",
                code="wrong_pole_count",
                field=("poles",),
            )
        w = None if self.weights is None else check_weights(self.weights, (m,), ("weights",))
        tri = None if self.domain_triangle is None else _check_triangle(self.domain_triangle)
        if not isinstance(self.conversion, str) or self.conversion not in CONVERSIONS:
            raise InvalidInput(
                f"conversion must be one of {', '.join(CONVERSIONS)}, got {self.conversion!r}",
                code="unknown_method",
                field=("conversion",),
            )
        set_ = object.__setattr__
        set_(self, "degree", n)
        set_(self, "poles", frozen(poles))
        set_(self, "weights", None if w is None else frozen(w))
        set_(self, "domain_triangle", None if tri is None else frozen(tri))

    # ----------------------------------------------------------------- spec
    @classmethod
    def from_poles(
        cls,
        degree: int,
        poles: Sequence[tuple[Sequence[int], Any, float | None]],
        domain_triangle: Any = None,
        conversion: str = "degenerate",
    ) -> TriangularBezierSurface:
        """Build from ``(index [i, j, k], point, weight or None)`` items in any order.

        Raises:
            InvalidInput: ``degree_out_of_range``, ``bad_index``, ``duplicate_index``, ``missing_index``,
                ``weights_all_or_none``, ``weight_not_positive``, ``weight_ratio_too_large``,
                ``not_finite``, ``coordinate_too_large``, ``bad_shape``, ``degenerate_triangle``,
                ``unknown_method``; the field path names the pole (``poles.<p>.index`` / ``.point`` /
                ``.weight``).
        """
        n = check_degree(degree, ("degree",))
        m = (n + 1) * (n + 2) // 2
        seen: dict[tuple[int, int, int], int] = {}
        points: list[np.ndarray] = []
        weights: list[float | None] = []
        for p, (index, point, wt) in enumerate(poles):
            ijk = _check_index(index, n, p)
            if ijk in seen:
                raise InvalidInput(
                    f"index {list(ijk)} appears twice (poles {seen[ijk]} and {p}); each index exactly once",
                    code="duplicate_index",
                    field=("poles", p, "index"),
                )
            seen[ijk] = p
            try:
                pt = check_points([point], ("point",), ndim=1)[0]
            except InvalidInput as exc:
                exc.field = ("point",)
                raise prefixed(exc, "poles", p) from None
            points.append(pt)
            weights.append(None if wt is None else float(wt))
        if len(seen) != m:
            missing = [list(ijk) for ijk in map(tuple, triangle_indices(n).tolist()) if ijk not in seen]
            raise InvalidInput(
                f"a degree-{n} patch needs all {m} indices i + j + k = {n} exactly once; missing {missing[:10]}"
                + (" ..." if len(missing) > 10 else ""),
                code="missing_index",
                field=("poles",),
            )
        given = [w is not None for w in weights]
        if any(given) and not all(given):
            p = given.index(not given[0])
            raise InvalidInput(
                "weights are all-or-none: give every pole a weight (rational) or none (polynomial)",
                code="weights_all_or_none",
                field=("poles", p, "weight"),
            )
        order = [seen[tuple(ijk)] for ijk in triangle_indices(n).tolist()]
        poles_arr = np.array([points[p] for p in order])
        w_arr = None
        if all(given):
            w_raw = np.array([weights[p] for p in order], dtype=np.float64)
            try:
                w_arr = check_weights(w_raw, (m,), ("weights",))
            except InvalidInput as exc:
                pos = exc.field[1] if len(exc.field) > 1 else None
                exc.field = ("poles",) if pos is None else ("poles", order[int(pos)], "weight")
                raise
        return cls(n, poles_arr, w_arr, domain_triangle, conversion)


    def to_spec(self) -> dict[str, Any]:
        items: list[dict[str, Any]] = []
        for c, ijk in enumerate(triangle_indices(self.degree).tolist()):
            item: dict[str, Any] = {"index": ijk, "point": self.poles[c].tolist()}
            if self.weights is not None:
                item["weight"] = float(self.weights[c])
            items.append(item)
        out: dict[str, Any] = {"kind": self.kind, "degree": self.degree, "poles": items, "conversion": self.conversion}
        if self.domain_triangle is not None:
            out["domain_triangle"] = self.domain_triangle.tolist()
        return out

    @classmethod
    def from_net(
        cls,
        net: Mapping[tuple[int, int, int], Any],
        weights: Mapping[tuple[int, int, int], float] | None = None,
        domain_triangle: Any = None,
        conversion: str = "degenerate",
    ) -> TriangularBezierSurface:
        """Build from ``{(i, j, k): point}`` (and ``{(i, j, k): weight}``); the degree is i + j + k."""
        n = int(sum(next(iter(net))))
        items = [(ijk, pt, None if weights is None else weights[ijk]) for ijk, pt in net.items()]
        return cls.from_poles(n, items, domain_triangle, conversion)

    @classmethod
    def functional(
        cls, degree: int, values: Any, triangle: Any, domain: bool = True, conversion: str = "degenerate"
    ) -> TriangularBezierSurface:
        """The functional patch z = Σ B_ijk f_ijk over ``triangle``: poles ((i/n) V1 + (j/n) V2 + (k/n) V3, f_ijk).

        Args:
            degree: n.
            values: (m,) Bernstein coefficients f_ijk in canonical order.
            triangle: (3, 2) vertices V1, V2, V3.
            domain: also use the triangle as ``domain_triangle`` (Cartesian parameters).
            conversion: see the class.
        """
        n = check_degree(degree, ("degree",))
        tri = _check_triangle(triangle, "triangle")
        f = as_float_array(values, ("values",), ndim=1)
        idx = triangle_indices(n)
        if f.shape[0] != idx.shape[0]:
            raise InvalidInput(
                f"a degree-{n} functional patch has {idx.shape[0]} coefficients, got {f.shape[0]}",
                code="wrong_pole_count",
                field=("values",),
            )
        xy = (idx / n) @ tri
        return cls(n, np.c_[xy, f], None, tri if domain else None, conversion)

    # ----------------------------------------------------------------- properties
    @property
    def rational(self) -> bool:
        return self.weights is not None

    @property
    def indices(self) -> np.ndarray:
        """(m, 3) the indices (i, j, k) of ``poles``' rows."""
        return triangle_indices(self.degree)

    def homogeneous(self) -> np.ndarray:
        """(m, 4) poles (w x, w y, w z, w)."""
        w = np.ones(self.poles.shape[0]) if self.weights is None else self.weights
        return np.c_[self.poles * w[:, None], w]

    def _dense_h(self) -> np.ndarray:
        if "dense_h" not in self._cache:
            self._cache["dense_h"] = to_dense(self.homogeneous(), self.degree)
        return self._cache["dense_h"]  # type: ignore[no-any-return]

    def control_points(self) -> np.ndarray:
        return self.poles

    def _with_net(self, flat_h: np.ndarray, degree: int, triangle: np.ndarray | None) -> TriangularBezierSurface:
        w = flat_h[:, 3]
        return TriangularBezierSurface(
            degree, flat_h[:, :3] / w[:, None], w if self.rational else None, triangle, self.conversion
        )

    # ----------------------------------------------------------------- parameters
    def _inverse_m(self) -> np.ndarray:
        """M⁻¹ (3, 3) with M's rows (1, x_i, y_i) (only with a domain triangle)."""
        if "minv" not in self._cache:
            assert self.domain_triangle is not None
            self._cache["minv"] = np.linalg.inv(np.c_[np.ones(3), self.domain_triangle])
        return self._cache["minv"]  # type: ignore[no-any-return]

    def _directions(self) -> np.ndarray:
        """(2, 3) barycentric directions of d/dp1, d/dp2 for the surface's own parameters."""
        return _BARY_DIRS if self.domain_triangle is None else self._inverse_m()[1:]

    def barycentric(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 3) barycentric coordinates of the surface's parameters (u, v) or (x, y); not checked."""
        uu = np.asarray(u, dtype=np.float64).ravel()
        vv = np.asarray(v, dtype=np.float64).ravel()
        if self.domain_triangle is None:
            return np.c_[uu, vv, 1.0 - uu - vv]
        return cartesian_to_barycentric(self.domain_triangle, uu, vv)

    def _params_of(self, bary: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The surface's parameters of barycentric points."""
        if self.domain_triangle is None:
            return bary[:, 0].copy(), bary[:, 1].copy()
        xy = bary @ self.domain_triangle
        return xy[:, 0], xy[:, 1]

    def from_barycentric(self, uvw: Any) -> tuple[np.ndarray, np.ndarray]:
        """The surface's parameters of barycentric rows (u, v, w): (u, v), or Cartesian (x, y) with a triangle.

        Raises:
            InvalidInput: not a (k, 3) array of finite numbers (``bad_shape`` / ``not_finite``), or a row not
                summing to 1 within ``BARYCENTRIC_TOLERANCE`` (``barycentric_sum``, field ("params", i)).
        """
        arr = as_float_array(uvw, ("params",), ndim=2)
        if arr.shape[1] != 3:
            raise InvalidInput(
                f"barycentric params must be [u, v, w] rows, got {arr.shape[1]} columns",
                code="bad_shape",
                field=("params",),
            )
        off = np.abs(arr.sum(axis=1) - 1.0) > BARYCENTRIC_TOLERANCE
        if off.any():
            i = int(np.flatnonzero(off)[0])
            raise InvalidInput(
                f"barycentric coordinates must sum to 1 (within {BARYCENTRIC_TOLERANCE:g}); row {i} sums to "
                f"{arr[i].sum():.17g}",
                code="barycentric_sum",
                field=("params", i),
            )
        return self._params_of(arr)

    def domain(self) -> Domain:
        """((0, 1), (0, 1)) for barycentric parameters (the triangle u, v >= 0, u + v <= 1 lies in it); the
        bounding box of ``domain_triangle`` for Cartesian ones. Not a tensor domain (``tensor_domain`` False)."""
        if self.domain_triangle is None:
            return (0.0, 1.0), (0.0, 1.0)
        lo, hi = self.domain_triangle.min(axis=0), self.domain_triangle.max(axis=0)
        return (float(lo[0]), float(hi[0])), (float(lo[1]), float(hi[1]))

    def _plane_triangle(self) -> np.ndarray:
        """(3, 2) the triangle in the parameter plane: (1, 0), (0, 1), (0, 0) or ``domain_triangle``."""
        return np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]) if self.domain_triangle is None else self.domain_triangle

    def check_params(
        self, u: np.ndarray, v: np.ndarray, clamp: bool = False, field: str = "params"
    ) -> tuple[np.ndarray, np.ndarray]:
        """Refuse (or, with ``clamp``, project onto the triangle) parameters outside the triangle.

        A point counts as inside when every barycentric coordinate is >= -``BARYCENTRIC_TOLERANCE``; such
        points are snapped onto the triangle. ``clamp`` replaces outside points by the nearest point of
        the triangle in the parameter plane.

        Raises:
            InvalidInput: non-finite parameters (``not_finite``).
            OutOfDomain: a point outside the triangle, field (field, i).
        """
        uu = np.asarray(u, dtype=np.float64).ravel()
        vv = np.asarray(v, dtype=np.float64).ravel()
        if uu.shape != vv.shape:
            raise InvalidInput("u and v must have the same length", code="length_mismatch", field=(field,))
        if not (np.all(np.isfinite(uu)) and np.all(np.isfinite(vv))):
            raise InvalidInput("parameters must be finite", code="not_finite", field=(field,))
        b = self.barycentric(uu, vv)
        outside = np.any(b < -BARYCENTRIC_TOLERANCE, axis=1)
        if outside.any() and not clamp:
            i = int(np.flatnonzero(outside)[0])
            where = (
                "the triangle u, v >= 0, u + v <= 1"
                if self.domain_triangle is None
                else f"the domain triangle {self.domain_triangle.tolist()}"
            )
            raise OutOfDomain(
                f"parameter ({uu[i]:.17g}, {vv[i]:.17g}) has barycentric coordinates "
                f'({b[i, 0]:.3g}, {b[i, 1]:.3g}, {b[i, 2]:.3g}) and lies outside {where}; pass "clamp": true to clamp',
                field=(field, i),
            )
        if outside.any():
            pu, pv = _project_onto_triangle(self._plane_triangle(), uu[outside], vv[outside])
            uu, vv = uu.copy(), vv.copy()
            uu[outside], vv[outside] = pu, pv
            b = self.barycentric(uu, vv)
        b = np.clip(b, 0.0, None)
        b /= b.sum(axis=1, keepdims=True)
        return self._params_of(b)

    def samples(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """A triangular grid ``(i, j) / (n - 1)``, i + j <= n - 1 (edges and vertices included), plus the
        centroid and the three split segments centroid–edge midpoint of ``three_quads``."""
        n = max(int(n), 2)
        g = [(i, j) for i in range(n) for j in range(n - i)]
        ij = np.array(g, dtype=np.float64) / (n - 1)
        bary = [np.c_[ij, 1.0 - ij.sum(axis=1)]]
        a = np.linspace(0.0, 1.0, 9)[:, None]
        for p in _QUAD_PERMS:
            mid = np.zeros(3)
            mid[list(p[:2])] = 0.5  # midpoint of edge T_q T_next
            bary.append((1.0 - a) * _QUAD_C + a * mid)
        b = np.concatenate(bary)
        return self._params_of(b)

    def grid(self, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray]:
        """An nu x nv grid (u index outer) by the collapsed square map (u, v) = (s, (1 - s) t), s, t uniform in
        [0, 1] (s = 0 is the edge T2T3, s = 1 the vertex T1); mapped into ``domain_triangle`` when given."""
        s = np.array([0.0]) if nu == 1 else np.linspace(0.0, 1.0, nu)
        t = np.array([0.0]) if nv == 1 else np.linspace(0.0, 1.0, nv)
        ss, tt = np.meshgrid(s, t, indexing="ij")
        ss, tt = ss.ravel(), tt.ravel()
        return self._params_of(np.c_[ss, (1.0 - ss) * tt, (1.0 - ss) * (1.0 - tt)])

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        """The lines u = 0 and v = 0 (edges) and u = 1, v = 1 (through the vertices T1, T2); a triangular
        patch has no interior knot lines, and ``three_quads``' seams u = v, v = w, w = u are not lines of
        constant u or v (``samples`` covers them). The domain's box ends for Cartesian parameters."""
        (u0, u1), (v0, v1) = self.domain()
        return np.array([u0, u1]), np.array([v0, v1])

    # ----------------------------------------------------------------- native evaluation
    def homogeneous_derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, K, K, 4) derivatives of the homogeneous patch w.r.t. the surface's parameters (de Casteljau)."""
        nder = _check_nder(nder)
        return _derivative_nets(self._dense_h(), self.degree, self.barycentric(u, v), self._directions(), nder)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: barycentric de Casteljau with direction steps (no conversion involved).

        Returns:
            (k, nder+1, nder+1, 3); ``[:, a, b]`` is d^{a+b} T / du^a dv^b with w = 1 - u - v (or
            d/dx^a dy^b with a domain triangle); entries a + b > nder are zero.

        Raises:
            InvalidInput: nder outside 0..2 (``bad_derivative_order``).
        """
        nder = _check_nder(nder)
        h = self.homogeneous_derivatives(u, v, nder)
        mask = (np.arange(nder + 1)[:, None] + np.arange(nder + 1)[None, :] <= nder)[..., None]
        out = rational_quotient(h, nder) if self.rational else h[..., :3]
        return out * mask  # type: ignore[no-any-return]

    def points_direct(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 3) by the direct Bernstein sum (7.3.5) on homogeneous points (a second evaluator)."""
        h = bernstein_sum(self.homogeneous(), self.degree, self.barycentric(u, v))
        return h[:, :3] / h[:, 3:]  # type: ignore[no-any-return]

    def points_domain_form(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 3) by the domain form (7.3.7)/(7.3.10) in the power basis (a third evaluator)."""
        b = self.barycentric(u, v)
        h = domain_form(self.homogeneous(), self.degree, b[:, 0], b[:, 1])
        return h[:, :3] / h[:, 3:]  # type: ignore[no-any-return]

    def tangent_plane(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 3, 3) the points T^{n-1}_100, T^{n-1}_010, T^{n-1}_001 of the last de Casteljau step.

        Property 7.3.5: the tangent plane at T(u, v, w) is the plane through these three points (for a
        rational patch, their Euclidean images; the point is on that plane with weights u w100, v w010,
        w w001).
        """
        return tangent_plane_points(self.homogeneous(), self.degree, self.barycentric(u, v))

    def tangent_plane_normals(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 3) unit normals of the tangent-plane triangle (T100 - T001) x (T010 - T001), oriented as
        du x dv of the barycentric parameters (as d/dx x d/dy when the domain triangle is counter-clockwise)."""
        p = self.tangent_plane(u, v)
        n = unit_normals(p[:, 0] - p[:, 2], p[:, 1] - p[:, 2])
        if self.domain_triangle is not None and np.linalg.det(np.c_[np.ones(3), self.domain_triangle]) < 0:
            n = -n
        return n

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """The direct Bernstein sum (7.3.5) against the de Casteljau points: one residual per sample."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        return [("bernstein_sum", np.linalg.norm(self.points_direct(u, v) - pts, axis=-1))]

    # ----------------------------------------------------------------- operations
    def elevate(self, times: int = 1) -> TriangularBezierSurface:
        """Degree elevation (7.3.12) ``times`` times on homogeneous points (the surface is unchanged).

        Raises:
            InvalidInput: times < 0 or the new degree above 25 (``degree_out_of_range``).
        """
        if isinstance(times, bool) or not isinstance(times, int | np.integer) or times < 0:
            raise InvalidInput("times must be an integer >= 0", code="bad_type", field=("times",))
        if self.degree + times > limits.MAX_DEGREE:
            raise InvalidInput(
                f"elevated degree {self.degree + times} exceeds {limits.MAX_DEGREE}",
                code="degree_out_of_range",
                field=("times",),
            )
        h, n = self.homogeneous(), self.degree
        for _ in range(int(times)):
            h, n = elevate_net(h, n), n + 1
        return self._with_net(h, n, self.domain_triangle)

    def subdivide(self, corners: Any) -> TriangularBezierSurface:
        """The patch over the sub-triangle H1 H2 H3 (barycentric rows w.r.t. this patch's triangle), by the blossom.

        The result's barycentric parameters are those of H1 H2 H3; with a domain triangle, its domain
        triangle is the Cartesian image of H1 H2 H3. The H may lie outside the triangle (extrapolation).

        Raises:
            InvalidInput: not (3, 3) finite (``bad_shape``/``not_finite``), a row not summing to 1
                (``barycentric_sum``, field ("corners", i)), a degenerate sub-triangle
                (``degenerate_triangle``), or a rational sub-patch with weights <= 0 (possible only
                when extrapolating: ``weight_not_positive``).
        """
        h = as_float_array(corners, ("corners",), ndim=2)
        if h.shape != (3, 3):
            raise InvalidInput("corners must be three barycentric rows [u, v, w]", code="bad_shape", field=("corners",))
        off = np.abs(h.sum(axis=1) - 1.0) > BARYCENTRIC_TOLERANCE
        if off.any():
            i = int(np.flatnonzero(off)[0])
            raise InvalidInput(
                f"corner {i} does not sum to 1 (sum {h[i].sum():.17g})", code="barycentric_sum", field=("corners", i)
            )
        if not abs(float(np.linalg.det(h))) > AREA_TOLERANCE * max(1.0, float(np.abs(h).max()) ** 2):
            raise InvalidInput(
                "the sub-triangle H1 H2 H3 has zero area", code="degenerate_triangle", field=("corners",)
            )
        net = subdivide_net(self.homogeneous(), self.degree, h)
        if self.rational and not float(net[:, 3].min()) >= limits.MIN_WEIGHT * float(net[:, 3].max()):
            raise InvalidInput(
                "the sub-patch's weights are not all positive (the weight polynomial of this rational patch changes "
                "sign on the extrapolated sub-triangle); use subdivide_net for the homogeneous net",
                code="weight_not_positive",
                field=("corners",),
            )
        tri = None if self.domain_triangle is None else h @ self.domain_triangle
        return self._with_net(net, self.degree, tri)

    def elevation_convergence(self, steps: int) -> list[dict[str, float]]:
        """Theorem 7.3.1: distance of the net elevated to degree N from the surface, N = n .. n + steps.

        The distance is ``max_{p+q+r=N} |T̂_pqr - T(p/N, q/N, r/N)|`` (Euclidean net points against the
        surface at the grid point the pole sits over); it falls like O(1/N).

        Raises:
            InvalidInput: steps < 0 or n + steps > ``MAX_CONVERGENCE_DEGREE`` (``bad_value``).
        """
        if isinstance(steps, bool) or not isinstance(steps, int | np.integer) or steps < 0:
            raise InvalidInput("steps must be an integer >= 0", code="bad_value", field=("steps",))
        if self.degree + steps > MAX_CONVERGENCE_DEGREE:
            raise InvalidInput(f"n + steps must be <= {MAX_CONVERGENCE_DEGREE}", code="bad_value", field=("steps",))
        h0, n = self.homogeneous(), self.degree
        h, out = h0, []
        for big_n in range(n, n + int(steps) + 1):
            if big_n > n:
                h = elevate_net(h, big_n - 1)
            idx = triangle_indices(big_n) / big_n
            surf = de_casteljau(h0, n, idx)[:, 0, 0]
            dist = np.linalg.norm(h[:, :3] / h[:, 3:] - surf[:, :3] / surf[:, 3:], axis=-1)
            out.append({"degree": float(big_n), "distance": float(dist.max())})
        return out

    # ----------------------------------------------------------------- conversion
    def _orientation(self) -> float:
        """+1 when the surface's parameters keep the barycentric orientation, -1 for a clockwise triangle."""
        if self.domain_triangle is None:
            return 1.0
        return 1.0 if np.linalg.det(np.c_[np.ones(3), self.domain_triangle]) > 0 else -1.0

    def _param_jacobian(self, db_ds: np.ndarray, db_dt: np.ndarray) -> np.ndarray:
        """(k, 2, 2): rows d(params)/ds and d(params)/dt from barycentric derivative vectors."""
        to_params = (
            np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]) if self.domain_triangle is None else self.domain_triangle
        )
        return np.stack([db_ds @ to_params, db_dt @ to_params], axis=1)

    def to_bspline(self) -> Conversion:
        """Exact conversion: ``degenerate`` (one n x n patch) or ``three_quads`` (three n x n patches).

        ``param_map`` takes the surface's parameters; ``jacobian`` (when ``Conversion`` has it) gives
        ``J[:, a, b] = d(param b)/d(patch param a)`` for the cross-check's derivative comparison. For a
        clockwise domain triangle the patches are reflected (t -> 1 - t, or s <-> t) so that their normals
        follow d/dx x d/dy.
        """
        if "conversion" in self._cache:
            return self._cache["conversion"]  # type: ignore[no-any-return]
        n, flip = self.degree, self._orientation() < 0
        h = self.homogeneous()
        if self.conversion == "degenerate":
            net = degenerate_net(h, n)
            patches: tuple[BSplineSurface, ...] = (_bezier_patch(net[:, ::-1] if flip else net, self.rational),)

            def param_map(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
                b = np.clip(self.barycentric(u, v), 0.0, None)
                s, t = _degenerate_inverse(b)
                return np.zeros(s.size, dtype=np.int64), s, (1.0 - t) if flip else t

            def jacobian(u: np.ndarray, v: np.ndarray) -> np.ndarray:
                b = np.clip(self.barycentric(u, v), 0.0, None)
                s, t = _degenerate_inverse(b)
                db_ds = np.stack([np.ones_like(s), -t, -(1.0 - t)], axis=1)
                db_dt = np.stack([np.zeros_like(s), 1.0 - s, -(1.0 - s)], axis=1)
                return self._param_jacobian(db_ds, -db_dt if flip else db_dt)

        else:
            nets = three_quad_nets(h, n)
            patches = tuple(_bezier_patch(np.swapaxes(q, 0, 1) if flip else q, self.rational) for q in nets)

            def locate(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
                b = np.clip(self.barycentric(u, v), 0.0, None)
                quad = np.argmax(b, axis=1)
                bp = b[np.arange(b.shape[0])[:, None], np.array(_QUAD_PERMS)[quad]]
                s, t = _quad_inverse(bp)
                return quad.astype(np.int64), s, t, b

            def param_map(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
                quad, s, t, _ = locate(u, v)
                return (quad, t, s) if flip else (quad, s, t)

            def jacobian(u: np.ndarray, v: np.ndarray) -> np.ndarray:
                quad, s, t, _ = locate(u, v)
                ds_p, dt_p = _quad_bary_derivatives(s, t)
                perms = np.array(_QUAD_PERMS)[quad]  # frame coordinate c is original coordinate perms[:, c]
                rows = np.arange(s.size)[:, None]
                db_ds, db_dt = np.zeros_like(ds_p), np.zeros_like(dt_p)
                db_ds[rows, perms] = ds_p
                db_dt[rows, perms] = dt_p
                return self._param_jacobian(db_dt, db_ds) if flip else self._param_jacobian(db_ds, db_dt)

        extra: dict[str, Any] = {"inverse_jacobian": jacobian} if JACOBIAN_SUPPORTED else {}
        conv = Conversion(patches, True, 0.0, param_map, f"triangular_{self.conversion}", None, **extra)
        self._cache["conversion"] = conv
        self._cache["jacobian"] = jacobian
        return conv

    def conversion_jacobian(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 2, 2) ``J[:, a, b] = d(param b) / d(patch param a)`` of the conversion at the mapped samples."""
        self.to_bspline()
        return self._cache["jacobian"](u, v)  # type: ignore[no-any-return]


def _degenerate_inverse(b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(s, t) = (u, v / (v + w)) of barycentric points; t = 0 at the vertex T1."""
    den = b[:, 1] + b[:, 2]
    safe = np.where(den > 0.0, den, 1.0)
    t = np.where(den > 0.0, b[:, 1] / safe, 0.0)
    return np.clip(b[:, 0], 0.0, 1.0), np.clip(t, 0.0, 1.0)


def _project_onto_triangle(tri: np.ndarray, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nearest points of the triangle ``tri`` (3, 2) to (x, y), for points outside it (nearest edge point)."""
    p = np.c_[x, y]
    best = np.full(p.shape[0], np.inf)
    out = p.copy()
    for a, b in ((0, 1), (1, 2), (2, 0)):
        e = tri[b] - tri[a]
        t = np.clip(((p - tri[a]) @ e) / float(e @ e), 0.0, 1.0)
        q = tri[a] + t[:, None] * e
        d = np.linalg.norm(p - q, axis=1)
        better = d < best
        best = np.where(better, d, best)
        out[better] = q[better]
    return out[:, 0], out[:, 1]


def _check_nder(nder: Any) -> int:
    return check_nder(nder)


# ============================================================ examples
def _cubic_net(conversion: str = "degenerate") -> Callable[[], Spec]:
    def build() -> Spec:
        """math-spec §10.8: T_ijk = ((j + 2k)/3, k/3, (ij - k + 2[j = 1])/3) (TV-10.1 .. TV-10.3)."""
        poles = [
            {"index": [i, j, k], "point": [(j + 2 * k) / 3, k / 3, (i * j - k + 2 * (j == 1)) / 3]}
            for i, j, k in triangle_indices(3).tolist()
        ]
        return {"kind": "triangular_bezier", "degree": 3, "poles": poles, "conversion": conversion}

    return build


def octant_quartic_net() -> tuple[dict[tuple[int, int, int], list[float]], dict[tuple[int, int, int], float]]:
    """TV-10.4: the rational quartic sphere octant (Farin–Piper–Worsey; Eberly's ``NURBSEighthSphereDegree4``)."""
    s2, s3 = sqrt(2.0), sqrt(3.0)
    a0 = (s3 - 1) / s3
    a1 = (s3 + 1) / (2 * s3)
    a2 = 1 - (5 - s2) * (7 - s3) / 46
    b0 = 4 * s3 * (s3 - 1)
    b1 = 3 * s2
    b2 = 4.0
    b3 = s2 * (3 + 2 * s2 - s3) / s3
    table = {
        (0, 0, 4): ((0, 0, 1), b0),
        (0, 1, 3): ((0, a0, 1), b1),
        (0, 2, 2): ((0, a1, a1), b2),
        (0, 3, 1): ((0, 1, a0), b1),
        (0, 4, 0): ((0, 1, 0), b0),
        (1, 0, 3): ((a0, 0, 1), b1),
        (1, 1, 2): ((a2, a2, 1), b3),
        (1, 2, 1): ((a2, 1, a2), b3),
        (1, 3, 0): ((a0, 1, 0), b1),
        (2, 0, 2): ((a1, 0, a1), b2),
        (2, 1, 1): ((1, a2, a2), b3),
        (2, 2, 0): ((a1, a1, 0), b2),
        (3, 0, 1): ((1, 0, a0), b1),
        (3, 1, 0): ((1, a0, 0), b1),
        (4, 0, 0): ((1, 0, 0), b0),
    }
    return {k: [float(x) for x in p] for k, (p, _) in table.items()}, {k: float(w) for k, (_, w) in table.items()}


def _octant(conversion: str = "degenerate") -> Callable[[], Spec]:
    def build() -> Spec:
        pts, wts = octant_quartic_net()
        poles = [{"index": list(k), "point": pts[k], "weight": wts[k]} for k in sorted(pts)]
        return {"kind": "triangular_bezier", "degree": 4, "poles": poles, "conversion": conversion}

    return build


def _convexity_counterexample() -> Spec:
    """Figure 7.3.7: the convex function f = max(0, v - w) (zero on T1 M T3, the plane through T1, M and A
    over T1 M T2, M the midpoint of T2T3, A above T2 at height 1) has the Bernstein polynomial
    T²(f) = v² + uv, which is not convex (between T1 and M it lies above the chord). Functional
    poles over T1 = (0, 0), T2 = (1, 0), T3 = (0, 1): f(i/2, j/2, k/2) = T200..T002 = 0, 1, 0, ½, 0, 0."""
    tri = np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    idx = triangle_indices(2)
    f = [max(0.0, (j - k) / 2) for _, j, k in idx.tolist()]
    xy = (idx / 2) @ tri
    poles = [
        {"index": ijk, "point": [float(x), float(y), z]} for ijk, (x, y), z in zip(idx.tolist(), xy, f, strict=True)
    ]
    return {"kind": "triangular_bezier", "degree": 2, "poles": poles, "domain_triangle": tri.tolist()}


#: name -> (one-line description, builder of the surface object)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "triangular_cubic": (
        "math-spec §10.8 cubic net T_ijk = ((j+2k)/3, k/3, (ij-k+2[j=1])/3) as one degenerate 3x3 patch (TV-10.1-10.3)",
        _cubic_net(),
    ),
    "triangular_cubic_three_quads": (
        "the same cubic patch as three non-degenerate 3x3 patches split at the centroid",
        _cubic_net("three_quads"),
    ),
    "triangular_octant_quartic": (
        "TV-10.4 rational quartic triangular sphere octant (Farin-Piper-Worsey), degenerate 4x4 rational patch",
        _octant(),
    ),
    "triangular_octant_quartic_three_quads": (
        "the quartic sphere octant as three rational 4x4 patches without a collapsed edge",
        _octant("three_quads"),
    ),
    "triangular_convexity_counterexample": (
        "Figure 7.3.7: convex data f = max(0, v - w) whose Bernstein polynomial v² + uv is not convex",
        _convexity_counterexample,
    ),
}
