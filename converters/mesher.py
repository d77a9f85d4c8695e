"""Native certified triangulation of B-spline patches: Bézier pieces, a rigorous chord bound, watertight grids.

What is guaranteed. Every triangle lies in the parameter rectangle of one grid cell of one Bézier
piece; its 3-D points are the affine image of its parameter triangle (vertex i -> S(x_i)). For a
point x of a parameter triangle with barycentric weights λ, Taylor's formula with integral
remainder gives ``S(x) - Σ λ_i S(x_i) = -Σ λ_i R_i`` with
``|R_i| <= ½ (M_ss du_i² + 2 M_st |du_i dv_i| + M_tt dv_i²)``, ``d_i = x_i - x`` and ``M`` bounds on
the second partial derivatives over the cell. ``Σ λ_i du_i²`` is the variance of a distribution
on an interval of length h_s, at most h_s²/4 (and Cauchy-Schwarz for the cross term), so::

    |S(x) - T(x)| <= (M_ss h_s² + 2 M_st h_s h_t + M_tt h_t²) / 8      (Filip, Magedson & Markot 1986)

for every point T(x) of the mesh and the surface point S(x) at the same parameters. The triangles
cover each patch's parameter domain exactly once, so this figure (``Mesh.bound``) bounds from above
the distance from every mesh point to the surface and from every surface point to the mesh (the
two-sided Hausdorff distance).

The derivative bounds come from control nets (convex hull of Bernstein coefficients), on sub-cells
obtained by subdivision. Polynomial pieces: the second-difference nets of the Bézier net. Rational
pieces S = G / w: ``w³ S_ss = w² G_ss - 2 w w_s G_s + (2 w_s² - w w_ss) G`` (and the analogues for
S_st, S_tt) are polynomials whose Bernstein coefficients are computed exactly by products; so
``|S_ss| <= max|coefficients| / min(weights)³`` on each sub-cell (weights are positive). A relative
margin covers floating-point rounding.

Watertight: neighbouring pieces share one vertex set on their common edge (the union of both
sides' grid nodes); a cell with extra nodes on its sides is fanned from a free corner (or its
centre). Edges on patch boundaries that coincide with another patch boundary (same points, same
parametrization up to reversal) share their samples too, and those vertices are welded by
position, which also collapses degenerate edges (sphere poles); triangles left with zero area are
dropped.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .bspline import BSplineSurface
from .errors import InvalidInput
from .operations import clamp, insert_knot_1d

__all__ = [
    "Mesh",
    "Pieces",
    "bezier_pieces",
    "chord_constants",
    "grid_counts",
    "estimate_triangles",
    "mesh_patches",
    "free_edges",
    "SUBCELLS",
]

#: sub-cells per direction of each Bézier piece on which the derivative bounds are taken (at least).
SUBCELLS = 2
#: patches with few pieces subdivide further, up to about this many sub-cells per patch (at most 8 x 8 per piece).
SUBCELL_BUDGET = 2048
#: relative margin for floating-point rounding in the bound (on the derivative constants).
_REL_MARGIN = 1e-9
#: absolute rounding allowance, relative to the model size (evaluation and interpolation).
_ABS_MARGIN = 1e-12
#: vertices on patch boundaries closer than this (relative to the model size) are welded.
WELD_TOLERANCE = 1e-9
_FIELD = ("mesh", "linear_deflection")


def _ro(a: np.ndarray) -> np.ndarray:
    a = np.ascontiguousarray(a)
    a.setflags(write=False)
    return a


@dataclass(frozen=True, eq=False)
class Mesh:
    """A triangle mesh (the fields of ``converters.occt.Mesh``, plus normals and the certified bound).

    Attributes:
        vertices: (n, 3) float64 positions, shared between triangles (one vertex per point).
        triangles: (m, 3) int64 vertex indices, counter-clockwise along du x dv.
        uv: (n, 2) parameters of each vertex on its patch (a welded vertex keeps one patch's).
        face_index: (m,) index of the patch each triangle belongs to.
        normals: (n, 3) unit surface normals at the vertices (du x dv; from the triangles where the
            surface normal is degenerate), or None.
        bound: the certified deviation: every mesh point lies within ``bound`` of the surface point
            with the same parameters (hence of the surface), and every surface point within ``bound``
            of the mesh.
        linear_deflection: the requested deflection (``bound <= linear_deflection``).
        pieces: number of Bézier pieces meshed.
        corner_uv: (m, 3, 2) patch parameters of each triangle's corners (exact on seams, where a
            welded vertex has two parameter pairs); a triangle's point with barycentric weights λ
            is certified against the surface at ``Σ λ_i corner_uv[i]`` on patch ``face_index``.
    """

    vertices: np.ndarray
    triangles: np.ndarray
    uv: np.ndarray | None = None
    face_index: np.ndarray | None = field(default=None)
    normals: np.ndarray | None = None
    bound: float = math.nan
    linear_deflection: float = math.nan
    pieces: int = 0
    corner_uv: np.ndarray | None = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "vertices", _ro(np.asarray(self.vertices, dtype=np.float64).reshape(-1, 3)))
        set_(self, "triangles", _ro(np.asarray(self.triangles, dtype=np.int64).reshape(-1, 3)))
        if self.uv is not None:
            set_(self, "uv", _ro(np.asarray(self.uv, dtype=np.float64).reshape(-1, 2)))
        if self.face_index is not None:
            set_(self, "face_index", _ro(np.asarray(self.face_index, dtype=np.int64).ravel()))
        if self.corner_uv is not None:
            set_(self, "corner_uv", _ro(np.asarray(self.corner_uv, dtype=np.float64).reshape(-1, 3, 2)))
        if self.normals is not None:
            set_(self, "normals", _ro(np.asarray(self.normals, dtype=np.float64).reshape(-1, 3)))


@dataclass(frozen=True, eq=False)
class Pieces:
    """The Bézier pieces of one patch.

    Attributes:
        nets: (A, B, p+1, q+1, 4) homogeneous Bézier nets, piece (a, b) over [u_a, u_a+1] x [v_b, v_b+1].
        u_breaks: (A+1,) knot values bounding the pieces along u.
        v_breaks: (B+1,) along v.
        rational: whether the patch has weights.
    """

    nets: np.ndarray
    u_breaks: np.ndarray
    v_breaks: np.ndarray
    rational: bool


# ============================================================ Bézier extraction
def bezier_pieces(s: BSplineSurface) -> Pieces:
    """Every knot span of ``s`` as a homogeneous Bézier net (Boehm insertion; Piegl & Tiller A5.6).

    The same nets as ``operations.extract_bezier`` without building a surface object per piece.
    """
    p, q = s.u_degree, s.v_degree
    c = s
    if s.u_periodic or s.v_periodic or s.u_mults[0] != p + 1 or s.u_mults[-1] != p + 1 or (
        s.v_mults[0] != q + 1 or s.v_mults[-1] != q + 1
    ):
        c = clamp(s)
    h = c.homogeneous()
    u_flat, v_flat = c.flat_knots()
    for x, m in zip(c.u_knots[1:-1], c.u_mults[1:-1], strict=True):
        if m < p:
            u_flat, h = insert_knot_1d(u_flat, p, h, float(x), int(p - m))
    h = np.swapaxes(h, 0, 1)
    for x, m in zip(c.v_knots[1:-1], c.v_mults[1:-1], strict=True):
        if m < q:
            v_flat, h = insert_knot_1d(v_flat, q, h, float(x), int(q - m))
    h = np.swapaxes(h, 0, 1)
    na, nb = c.u_knots.size - 1, c.v_knots.size - 1
    iu = np.arange(na)[:, None] * p + np.arange(p + 1)[None, :]
    iv = np.arange(nb)[:, None] * q + np.arange(q + 1)[None, :]
    nets = h[iu[:, None, :, None], iv[None, :, None, :]]  # (A, B, p+1, q+1, 4)
    return Pieces(nets, np.asarray(c.u_knots, float), np.asarray(c.v_knots, float), c.rational)


# ============================================================ Bernstein algebra
def _binom(n: int) -> np.ndarray:
    return np.array([math.comb(n, i) for i in range(n + 1)], dtype=np.float64)


def _subdivision(n: int, k: int) -> np.ndarray:
    """(k, n+1, n+1): Bézier coefficients of a degree-n polynomial on [i/k, (i+1)/k] from those on [0, 1].

    Row r of block i is the blossom f(a^(n-r), b^r) with a = i/k, b = (i+1)/k: the convolution of the
    Bernstein values B^r(b) and B^(n-r)(a).
    """
    out = np.empty((k, n + 1, n + 1))
    for i in range(k):
        a, b = np.array([i / k]), np.array([(i + 1) / k])
        for r in range(n + 1):
            out[i, r] = np.convolve(_bernstein(r, b)[0], _bernstein(n - r, a)[0])
    return out


def _apply(mat: np.ndarray, c: np.ndarray, axis: int) -> np.ndarray:
    """``mat @ c`` along ``axis`` of a batched array (one GEMM)."""
    x = np.moveaxis(c, axis, 0)
    y = (mat @ x.reshape(x.shape[0], -1)).reshape((mat.shape[0],) + x.shape[1:])
    return np.moveaxis(y, 0, axis)


def _subcells(c: np.ndarray, lu: np.ndarray, lv: np.ndarray, k: int) -> np.ndarray:
    """(N, k, k, m+1, n+1, ...) sub-cell coefficients from ``lu`` (k(m+1), .) and ``lv`` (k(n+1), .) maps."""
    x = _apply(lv, _apply(lu, c, 1), 2)
    n, mu, mv = x.shape[0], lu.shape[0] // k, lv.shape[0] // k
    x = x.reshape((n, k, mu, k, mv) + x.shape[3:])
    return np.swapaxes(x, 2, 3)


def _cheb(n: int) -> np.ndarray:
    return 0.5 - 0.5 * np.cos(np.pi * (np.arange(n) + 0.5) / n)


def _bernstein_all(n: int, t: np.ndarray, order: int) -> np.ndarray:
    """(len(t), n+1): the order-th derivative of the degree-n Bernstein basis at t."""
    if order == 0:
        return _bernstein(n, t)
    out = np.zeros((t.size, n + 1))
    low = _bernstein_all(n - 1, t, order - 1)
    out[:, :-1] -= low
    out[:, 1:] += low
    return out * n


def _elevate_to_two(h: np.ndarray) -> np.ndarray:
    """Degree-elevate batched nets (N, m+1, n+1, c) to degree >= 2 in both directions (exact)."""
    for axis in (1, 2):
        while h.shape[axis] < 3:
            m = h.shape[axis] - 1
            x = np.moveaxis(h, axis, 0)
            a = (np.arange(m + 2) / (m + 1)).reshape((-1,) + (1,) * (x.ndim - 1))
            zero = np.zeros_like(x[:1])
            x = a * np.concatenate([zero, x]) + (1.0 - a) * np.concatenate([x, zero])
            h = np.moveaxis(x, 0, axis)
    return h


def chord_constants(
    nets: np.ndarray, rational: bool, subcells: int = SUBCELLS, per_subcell: bool = False
) -> np.ndarray:
    """Rigorous bounds on the second derivatives of Bézier pieces, in each piece's [0, 1]² parameters.

    Polynomial pieces: the second-difference nets, subdivided. Rational pieces S = G / w: the
    polynomials ``N_ss = w³ S_ss = w² G_ss - 2 w w_s G_s + (2 w_s² - w w_ss) G``,
    ``N_st = w² G_st - w w_t G_s - w w_s G_t + (2 w_s w_t - w w_st) G``, ``N_tt`` and ``D = w³``, all
    of degree (3p, 3q), are sampled on a Chebyshev grid and turned into their sub-cells' Bernstein
    coefficients n_k, d_k by one linear map (exact for polynomials of that degree; its rounding is
    bounded by the map's infinity norms and added). D's coefficients are positive, so
    ``N / D = Σ (d_k B_k / D) (n_k / d_k)`` is a convex combination and ``|S_ss| <= max_k |n_k| / d_k``.

    Args:
        nets: (N, p+1, q+1, 4) homogeneous nets.
        rational: False when every weight is 1 (the polynomial bound is used).
        subcells: the bounds are maxima over subcells x subcells sub-cells (tighter as it grows).
        per_subcell: return the bounds of every sub-cell, in the sub-cell's own [0, 1]² parameters.

    Returns:
        (N, 3): ``M_ss, M_st, M_tt`` with ``|S_ss| <= M_ss`` etc. over each piece, or (N, k, k, 3)
        with ``per_subcell``.
    """
    h = _elevate_to_two(np.asarray(nets, dtype=np.float64))
    p, q = h.shape[1] - 1, h.shape[2] - 1
    k = max(int(subcells), 1)
    w = h[..., 3:4]
    centre = (h[..., :3] / w).mean(axis=(1, 2))
    g = h[..., :3] - centre[:, None, None, :] * w  # homogeneous net of S - centre (same derivatives)
    if not rational:
        out = []
        for a, b in ((2, 0), (1, 1), (0, 2)):
            d = np.diff(np.diff(g, n=a, axis=1), n=b, axis=2) * float(math.perm(p, a) * math.perm(q, b))
            lu = _subdivision(p - a, k).reshape(-1, p - a + 1)
            sub = _subcells(d, lu, _subdivision(q - b, k).reshape(-1, q - b + 1), k)
            out.append(np.sqrt(np.einsum("...c,...c->...", sub, sub).max(axis=(3, 4))))
        return _finish(np.stack(out, axis=-1), k, per_subcell)
    su, sv = _cheb(3 * p + 1), _cheb(3 * q + 1)
    nu, nv, n_p = su.size, sv.size, h.shape[0]
    # grid-first layout (index u, index v, channel, piece): every product below is a plain GEMM
    hg = np.ascontiguousarray(np.concatenate([g, w], axis=-1).transpose(1, 2, 3, 0))  # (p+1, q+1, 4, N)
    bv = [_bernstein_all(q, sv, r) for r in range(3)]
    rows = [(_bernstein_all(p, su, r) @ hg.reshape(p + 1, -1)).reshape(nu, q + 1, -1) for r in range(3)]
    val = {
        (a, b): np.matmul(bv[b], rows[a]).reshape(nu, nv, 4, n_p)
        for a, b in ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))
    }
    G = {key: v[:, :, :3] for key, v in val.items()}
    W = {key: v[:, :, 3:] for key, v in val.items()}
    w0, ws, wt = W[0, 0], W[1, 0], W[0, 1]
    ww = w0 * w0
    terms = (
        (ww * G[2, 0], (-2.0 * w0 * ws) * G[1, 0], (2.0 * ws * ws - w0 * W[2, 0]) * G[0, 0]),
        (ww * G[1, 1], (-w0 * wt) * G[1, 0], (-w0 * ws) * G[0, 1], (2.0 * ws * wt - w0 * W[1, 1]) * G[0, 0]),
        (ww * G[0, 2], (-2.0 * w0 * wt) * G[0, 1], (2.0 * wt * wt - w0 * W[0, 2]) * G[0, 0]),
    )
    # every N and D = w³ as a polynomial of degree (3p, 3q): one map from grid values to sub-cell coefficients
    lu = (_subdivision(3 * p, k) @ np.linalg.inv(_bernstein(3 * p, su))).reshape(-1, nu)
    lv = (_subdivision(3 * q, k) @ np.linalg.inv(_bernstein(3 * q, sv))).reshape(-1, nv)
    vals = np.concatenate([sum(t[1:], t[0]) for t in terms] + [ww * w0], axis=2)  # (nu, nv, 10, N)
    sub = (lu @ vals.reshape(nu, -1)).reshape(lu.shape[0], nv, -1)
    sub = np.matmul(lv, sub).reshape(k, 3 * p + 1, k, 3 * q + 1, 10, n_p)
    # rounding of the coefficients: (value error) x (the map's infinity norms)
    eps = np.finfo(np.float64).eps
    amp = np.abs(lu).sum(axis=1).max() * np.abs(lv).sum(axis=1).max() * 4.0 * (p + q + 8) * eps
    mags = [sum((np.abs(x) for x in t[1:]), np.abs(t[0])).max(axis=(0, 1, 2)) * amp for t in terms]
    den = sub[:, :, :, :, 9] - (w0[:, :, 0] ** 3).max(axis=(0, 1)) * amp
    if not np.all(den > 0.0):  # pragma: no cover - weights are positive; a failure means extreme rounding
        raise InvalidInput("weights too close to zero to bound the mesh", code="bad_weights", field=("weights",))
    out = []
    for c, mag in enumerate(mags):
        x = sub[:, :, :, :, 3 * c : 3 * c + 3]
        num = np.sqrt(np.einsum("abcdkn,abcdkn->abcdn", x, x))
        # N / D is a convex combination of the ratios of coefficients (D's coefficients are positive)
        out.append(((num + mag) / den).max(axis=(1, 3)))  # (k, k, N)
    return _finish(np.stack(out, axis=-1).transpose(2, 0, 1, 3), k, per_subcell)


def _finish(c: np.ndarray, k: int, per_subcell: bool) -> np.ndarray:
    """(N, k, k, 3) sub-cell bounds in piece parameters -> the piece maxima, or sub-cell parameters."""
    c = c * (1.0 + _REL_MARGIN)
    return c / float(k * k) if per_subcell else c.max(axis=(1, 2))


# ============================================================ grid sizing
def _kv_for(ku: np.ndarray, m: np.ndarray, budget: np.ndarray) -> np.ndarray:
    """Smallest k_v (float, inf when none) with (M_ss/ku² + 2 M_st/(ku kv) + M_tt/kv²) <= budget."""
    a = m[:, 2:3]
    b = 2.0 * m[:, 1:2] / ku
    c = m[:, 0:1] / ku**2 - budget[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = b * b - 4.0 * a * c
        x = np.where(a > 0, (-b + np.sqrt(np.maximum(disc, 0.0))) / (2.0 * a), np.where(b > 0, -c / b, np.inf))
        kv = np.where(c >= 0, np.inf, np.maximum(np.ceil(1.0 / x), 1.0))
    return kv


def grid_counts(constants: np.ndarray, deflection: float) -> np.ndarray:
    """Per piece (k_u, k_v) minimizing k_u k_v with the chord bound <= ``deflection`` (floats).

    Args:
        constants: (N, 3) second-derivative bounds (``chord_constants``).
        deflection: the target bound.

    Returns:
        (N, 2) float counts (integers; floats so that huge values do not overflow before the budget check).
    """
    m = np.asarray(constants, dtype=np.float64)
    budget = np.full(m.shape[0], 8.0 * deflection)
    factors = np.concatenate((np.linspace(1.0, 2.0, 21), np.linspace(2.1, 4.0, 12)))
    best = np.full((m.shape[0], 2), np.inf)
    for swap in (False, True):
        mm = m[:, ::-1] if swap else m
        k0 = np.floor(np.sqrt(mm[:, 0] / budget)) + 1.0
        cand = np.ceil(k0[:, None] * factors[None, :])
        cand = np.concatenate((cand, k0[:, None] + np.arange(1, 4)[None, :]), axis=1)
        kv = _kv_for(cand, mm, budget)
        prod = cand * kv
        i = np.argmin(prod, axis=1)
        r = np.arange(m.shape[0])
        ku_b, kv_b = cand[r, i], kv[r, i]
        pair = np.stack([kv_b, ku_b] if swap else [ku_b, kv_b], axis=1)
        better = pair[:, 0] * pair[:, 1] < best[:, 0] * best[:, 1]
        best[better] = pair[better]
    # rounding in the root: step k_v up until the bound holds exactly
    for _ in range(8):
        over = _cell_bound(m, best) > deflection
        if not over.any():
            break
        best[over, 1] += 1.0
    return best


def _cell_bound(m: np.ndarray, k: np.ndarray) -> np.ndarray:
    """(N,) the chord bound of a k_u x k_v grid of each piece."""
    return (m[:, 0] / k[:, 0] ** 2 + 2.0 * m[:, 1] / (k[:, 0] * k[:, 1]) + m[:, 2] / k[:, 1] ** 2) / 8.0


def _check_deflection(linear_deflection: Any) -> float:
    try:
        d = float(linear_deflection)
    except (TypeError, ValueError) as exc:
        raise InvalidInput("linear_deflection must be a number", code="bad_type", field=_FIELD) from exc
    if not math.isfinite(d) or d <= 0.0:
        raise InvalidInput(
            f"linear_deflection must be finite and > 0, got {linear_deflection!r}", code="bad_deflection", field=_FIELD
        )
    return d


def _model_size(pieces: Sequence[Pieces]) -> float:
    pts = np.concatenate([(pc.nets[..., :3] / pc.nets[..., 3:4]).reshape(-1, 3) for pc in pieces])
    return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)


def _plan(
    patches: Sequence[BSplineSurface], deflection: float
) -> tuple[list[Pieces], list[np.ndarray], list[np.ndarray], float]:
    """Bézier pieces, per-piece grid counts and derivative constants, and the model size."""
    pieces = [bezier_pieces(s) for s in patches]
    size = _model_size(pieces)
    margin = _ABS_MARGIN * size
    target = deflection - margin - WELD_TOLERANCE * size * math.sqrt(3.0)
    if target <= 0.0:
        target = 0.5 * deflection
    consts = []
    fine = []
    for pc in pieces:
        a, b = pc.nets.shape[:2]
        k = int(min(max(math.isqrt(SUBCELL_BUDGET // (a * b)), SUBCELLS), 8))
        c = chord_constants(pc.nets.reshape(a * b, *pc.nets.shape[2:]), pc.rational, k, per_subcell=True)
        # every sub-cell becomes a piece of its own (its net by subdivision): the grids adapt inside pieces
        p1, q1 = pc.nets.shape[2], pc.nets.shape[3]
        mu = _subdivision(p1 - 1, k).reshape(-1, p1)
        mv = _subdivision(q1 - 1, k).reshape(-1, q1)
        nets = _apply(mv, _apply(mu, pc.nets, 2), 3).reshape(a, b, k, p1, k, q1, 4)
        nets = nets.transpose(0, 2, 1, 4, 3, 5, 6).reshape(a * k, b * k, p1, q1, 4)
        frac = np.arange(k) / k
        ub = np.append((pc.u_breaks[:-1, None] + np.diff(pc.u_breaks)[:, None] * frac).ravel(), pc.u_breaks[-1])
        vb = np.append((pc.v_breaks[:-1, None] + np.diff(pc.v_breaks)[:, None] * frac).ravel(), pc.v_breaks[-1])
        fine.append(Pieces(nets, ub, vb, pc.rational))
        consts.append(c.reshape(a, b, k, k, 3).transpose(0, 2, 1, 3, 4).reshape(a * k * b * k, 3))
    counts = [
        _smooth(grid_counts(c, target), f.nets.shape[0], f.nets.shape[1]) for c, f in zip(consts, fine, strict=True)
    ]
    return fine, counts, consts, size


#: neighbouring pieces whose counts along their common edge differ by at most this ratio take the larger
#: count (one vertex set without transition fans costs fewer triangles than the fans).
SMOOTH_RATIO = 1.2


def _smooth(k: np.ndarray, na: int, nb: int, ratio: float | None = None) -> np.ndarray:
    """Raise per-piece counts to their neighbours' where they are close (the bound only improves)."""
    r = SMOOTH_RATIO if ratio is None else ratio
    k = k.reshape(na, nb, 2).copy()
    for _ in range(3):
        ku, kv = k[..., 0], k[..., 1]
        # k_u is shared across edges between (a, b) and (a, b + 1); k_v between (a, b) and (a + 1, b)
        if nb > 1:
            lo, hi = ku[:, :-1], ku[:, 1:]
            m = np.maximum(lo, hi)
            close = m <= r * np.minimum(lo, hi)
            ku[:, :-1] = np.where(close, m, lo)
            ku[:, 1:] = np.where(close, np.maximum(ku[:, 1:], m), ku[:, 1:])
        if na > 1:
            lo, hi = kv[:-1], kv[1:]
            m = np.maximum(lo, hi)
            close = m <= r * np.minimum(lo, hi)
            kv[:-1] = np.where(close, m, lo)
            kv[1:] = np.where(close, np.maximum(kv[1:], m), kv[1:])
    return k.reshape(na * nb, 2)


def estimate_triangles(patches: Sequence[BSplineSurface], linear_deflection: float) -> int:
    """A lower estimate of the native mesh's triangle count (2 per grid cell), computed from the bound alone."""
    d = _check_deflection(linear_deflection)
    _, counts, _, _ = _plan(patches, d)
    return int(min(sum(float((2.0 * k[:, 0] * k[:, 1]).sum()) for k in counts), 2.0**62))


# ============================================================ topology helpers
def _ragged(counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(owner, local): for counts c_i, owner repeats i c_i times and local runs 0..c_i-1."""
    counts = np.asarray(counts, dtype=np.int64)
    owner = np.repeat(np.arange(counts.size), counts)
    starts = np.cumsum(counts) - counts
    local = np.arange(owner.size) - starts[owner]
    return owner, local


def _bernstein(n: int, t: np.ndarray) -> np.ndarray:
    """(len(t), n+1) Bernstein basis values (powers by repeated products: no pow calls)."""
    t = np.asarray(t, dtype=np.float64).ravel()
    a = np.empty((t.size, n + 1))
    b = np.empty((t.size, n + 1))
    a[:, 0] = 1.0
    b[:, n] = 1.0
    s = 1.0 - t
    for i in range(1, n + 1):
        a[:, i] = a[:, i - 1] * t
        b[:, n - i] = b[:, n - i + 1] * s
    return a * b * _binom(n)[None, :]


def _bernstein_d1(n: int, t: np.ndarray) -> np.ndarray:
    if n == 0:
        return np.zeros((t.size, 1))
    b = _bernstein(n - 1, t)
    out = np.zeros((t.size, n + 1))
    out[:, :-1] -= b
    out[:, 1:] += b
    return out * n


@dataclass
class _Patch:
    """Per-patch bookkeeping of the topology (internal)."""

    index: int
    nets: np.ndarray  # (N, p+1, q+1, 4), piece n = a*B + b
    na: int
    nb: int
    ub: np.ndarray
    vb: np.ndarray
    k: np.ndarray  # (N, 2) int
    piece0: int  # global index of the first piece
    corner0: int = 0
    uedge0: int = 0
    vedge0: int = 0


def _boundary_edge_points(pt: _Patch) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Patch-boundary piece edges: global edge ids, pieces, sides, and (E, 5, 3) points at f = 0, ¼, ½, ¾, 1."""
    f = np.linspace(0.0, 1.0, 5)
    p, q = pt.nets.shape[1] - 1, pt.nets.shape[2] - 1
    bu, bv = _bernstein(p, f), _bernstein(q, f)
    nets = pt.nets.reshape(pt.na, pt.nb, p + 1, q + 1, 4)
    ar_a, ar_b = np.arange(pt.na), np.arange(pt.nb)
    top, right = pt.uedge0 + pt.nb * pt.na, pt.vedge0 + pt.na * pt.nb
    rows = [
        (np.einsum("fi,aic->afc", bu, nets[:, 0, :, 0]), pt.uedge0 + ar_a, ar_a * pt.nb, 0),
        (np.einsum("fi,aic->afc", bu, nets[:, -1, :, -1]), top + ar_a, ar_a * pt.nb + pt.nb - 1, 2),
        (np.einsum("fj,bjc->bfc", bv, nets[0, :, 0, :]), pt.vedge0 + ar_b, ar_b, 3),
        (np.einsum("fj,bjc->bfc", bv, nets[-1, :, -1, :]), right + ar_b, (pt.na - 1) * pt.nb + ar_b, 1),
    ]
    h = np.concatenate([r[0] for r in rows])
    eid = np.concatenate([r[1] for r in rows])
    piece = pt.piece0 + np.concatenate([r[2] for r in rows])
    side = np.concatenate([np.full(r[1].size, r[3]) for r in rows])
    return eid, piece, side, h[..., :3] / h[..., 3:4]


def _match_edges(
    eid: np.ndarray, piece: np.ndarray, side: np.ndarray, pts: np.ndarray, tol: float
) -> list[tuple[int, int, int, int, int, int, bool]]:
    """Pairs of patch-boundary piece edges that are the same curve, with the same parametrization up to
    reversal: (edge1, piece1, side1, edge2, piece2, side2, reversed). Collapsed edges are left out."""
    live = np.flatnonzero(np.abs(pts - pts[:, :1]).max(axis=(1, 2)) > tol)
    if live.size < 2:
        return []
    x = pts[live].reshape(live.size, -1)
    xr = pts[live][:, ::-1].reshape(live.size, -1)
    pairs = []
    for c in range(0, live.size, 256):
        blk = x[c : c + 256]
        fwd = np.abs(blk[:, None, :] - x[None, :, :]).max(axis=2) <= tol
        rev = np.abs(blk[:, None, :] - xr[None, :, :]).max(axis=2) <= tol
        for kind, hit in ((False, fwd), (True, rev)):
            i, j = np.nonzero(hit)
            i = i + c
            keep = j > i
            pairs.extend(zip(i[keep].tolist(), j[keep].tolist(), [kind] * int(keep.sum()), strict=True))
    used: set[int] = set()
    out = []
    for i, j, kind in sorted(pairs):
        if i in used or j in used:
            continue
        used.update((i, j))
        a, b = int(live[i]), int(live[j])
        out.append((int(eid[a]), int(piece[a]), int(side[a]), int(eid[b]), int(piece[b]), int(side[b]), kind))
    return out


def free_edges(triangles: np.ndarray) -> tuple[int, int]:
    """(edges used by one triangle, edges used by more than two) of a triangle list."""
    t = np.asarray(triangles, dtype=np.int64)
    if t.size == 0:
        return 0, 0
    e = np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), axis=1)
    key = e[:, 0] * (int(t.max()) + 1) + e[:, 1]
    _, counts = np.unique(key, return_counts=True)
    return int((counts == 1).sum()), int((counts > 2).sum())


# ============================================================ the mesher
def mesh_patches(
    patches: Sequence[BSplineSurface],
    linear_deflection: float,
    *,
    max_triangles: int | None = None,
    normals: bool = True,
) -> Mesh:
    """Triangulate B-spline patches with a certified chord bound (see the module docstring).

    Args:
        patches: the conversion's patches (rational or not, periodic or not).
        linear_deflection: the guaranteed maximum deviation, model units (> 0).
        max_triangles: refuse (before building) when the mesh would have more triangles.
        normals: compute unit vertex normals.

    Returns:
        The mesh; ``bound <= linear_deflection`` is the certified two-sided deviation.

    Raises:
        InvalidInput: ``bad_deflection`` (not finite or <= 0), ``triangle_budget`` (over
            ``max_triangles``), ``no_patches``; field ``("mesh", "linear_deflection")``.
    """
    d = _check_deflection(linear_deflection)
    if len(patches) == 0:
        raise InvalidInput("there are no patches to mesh", code="no_patches", field=("surface",))
    pieces, counts, consts, size = _plan(patches, d)
    estimate = sum(float((2.0 * k[:, 0] * k[:, 1]).sum()) for k in counts)
    if max_triangles is not None and estimate > max_triangles:
        raise InvalidInput(
            f"the mesh would have at least {estimate:.4g} triangles, over the budget of {max_triangles};"
            " use a larger linear_deflection",
            code="triangle_budget",
            field=_FIELD,
        )
    # ---------------------------------------------------------------- numbering
    pts: list[_Patch] = []
    n_piece = n_corner = n_uedge = 0
    for i, pc in enumerate(pieces):
        na, nb = pc.nets.shape[:2]
        pts.append(
            _Patch(i, pc.nets.reshape(na * nb, *pc.nets.shape[2:]), na, nb, pc.u_breaks, pc.v_breaks,
                   counts[i].astype(np.int64), n_piece)
        )
        n_piece += na * nb
    for pt in pts:
        pt.corner0 = n_corner
        n_corner += (pt.na + 1) * (pt.nb + 1)
        pt.uedge0 = n_uedge
        n_uedge += pt.na * (pt.nb + 1)
    n_edge = n_uedge
    for pt in pts:
        pt.vedge0 = n_edge
        n_edge += (pt.na + 1) * pt.nb
    # per-piece global arrays
    pa = np.concatenate([np.repeat(np.arange(pt.na), pt.nb) for pt in pts])
    pb = np.concatenate([np.tile(np.arange(pt.nb), pt.na) for pt in pts])
    pp = np.concatenate([np.full(pt.na * pt.nb, pt.index) for pt in pts])
    k = np.concatenate([pt.k for pt in pts])
    ku, kv = k[:, 0], k[:, 1]
    nb_of = np.array([pt.nb for pt in pts])[pp]
    na_of = np.array([pt.na for pt in pts])[pp]
    uedge0 = np.array([pt.uedge0 for pt in pts])[pp]
    vedge0 = np.array([pt.vedge0 for pt in pts])[pp]
    # edges of each piece, sides 0 bottom, 1 right, 2 top, 3 left (counter-clockwise)
    side_edge = np.stack(
        [
            uedge0 + pb * na_of + pa,
            vedge0 + (pa + 1) * nb_of + pb,
            uedge0 + (pb + 1) * na_of + pa,
            vedge0 + pa * nb_of + pb,
        ],
        axis=1,
    )
    side_k = np.stack([ku, kv, ku, kv], axis=1)
    # edge endpoints: corner ids at f = 0 and f = 1
    e_lo = np.empty(n_edge, dtype=np.int64)
    e_hi = np.empty(n_edge, dtype=np.int64)
    for pt in pts:
        a, b = np.meshgrid(np.arange(pt.na), np.arange(pt.nb + 1), indexing="ij")
        ids = pt.uedge0 + b * pt.na + a
        e_lo[ids] = pt.corner0 + a * (pt.nb + 1) + b
        e_hi[ids] = pt.corner0 + (a + 1) * (pt.nb + 1) + b
        a, b = np.meshgrid(np.arange(pt.na + 1), np.arange(pt.nb), indexing="ij")
        ids = pt.vedge0 + a * pt.nb + b
        e_lo[ids] = pt.corner0 + a * (pt.nb + 1) + b
        e_hi[ids] = pt.corner0 + a * (pt.nb + 1) + b + 1
    # ---------------------------------------------------------------- edge samples (union of both sides)
    ps_owner, ps_n = _ragged((side_k + 1).ravel())  # own nodes of every piece side
    ps_piece, ps_side = ps_owner // 4, ps_owner % 4
    cand_edge = side_edge.ravel()[ps_owner]
    cand_num = ps_n
    cand_den = side_k.ravel()[ps_owner]
    cand_own = np.arange(ps_owner.size)
    extra_edge: list[np.ndarray] = []
    extra_num: list[np.ndarray] = []
    extra_den: list[np.ndarray] = []
    weld_tol = WELD_TOLERANCE * size
    be = [_boundary_edge_points(pt) for pt in pts]
    matches = _match_edges(*(np.concatenate([b[i] for b in be]) for i in range(4)), weld_tol)
    for e1, p1, s1, e2, p2, s2, rev in matches:
        for (ea, _pa, _sa), (_eb, pbb, sb) in (((e1, p1, s1), (e2, p2, s2)), ((e2, p2, s2), (e1, p1, s1))):
            kk = int(side_k[pbb, sb])
            n = np.arange(kk + 1)
            extra_edge.append(np.full(kk + 1, ea))
            extra_num.append(kk - n if rev else n)
            extra_den.append(np.full(kk + 1, kk))
    if extra_edge:
        cand_edge = np.concatenate([cand_edge, *extra_edge])
        cand_num = np.concatenate([cand_num, *extra_num])
        cand_den = np.concatenate([cand_den, *extra_den])
    cand_f = cand_num / cand_den
    order = np.lexsort((cand_f, cand_edge))
    se, sf = cand_edge[order], cand_f[order]
    new = np.ones(order.size, dtype=bool)
    new[1:] = (se[1:] != se[:-1]) | (sf[1:] != sf[:-1])
    sample_of_sorted = np.cumsum(new) - 1
    sample_of = np.empty(order.size, dtype=np.int64)
    sample_of[order] = sample_of_sorted
    s_edge, s_f = se[new], sf[new]
    # vertex ids: corners first, then edge-interior samples, then piece-interior nodes, then centres
    interior_sample = (s_f > 0.0) & (s_f < 1.0)
    s_vid = np.where(s_f == 0.0, e_lo[s_edge], e_hi[s_edge])
    n_int_samples = int(interior_sample.sum())
    s_vid[interior_sample] = n_corner + np.arange(n_int_samples)
    own_sample = sample_of[cand_own]  # sample id of every own node (piece, side, n)
    own_vid = s_vid[own_sample]
    # ---------------------------------------------------------------- piece grids
    gsize = (ku + 1) * (kv + 1)
    goff = np.cumsum(gsize) - gsize
    gid = np.full(int(gsize.sum()), -1, dtype=np.int64)
    # boundary nodes from the sides
    gi = np.where(ps_side == 0, ps_n, np.where(ps_side == 1, ku[ps_piece], np.where(ps_side == 2, ps_n, 0)))
    gj = np.where(ps_side == 0, 0, np.where(ps_side == 1, ps_n, np.where(ps_side == 2, kv[ps_piece], ps_n)))
    gid[goff[ps_piece] + gi * (kv[ps_piece] + 1) + gj] = own_vid
    # interior nodes
    icount = np.maximum(ku - 1, 0) * np.maximum(kv - 1, 0)
    i_owner, i_local = _ragged(icount)
    i_i = 1 + i_local // np.maximum(kv[i_owner] - 1, 1)
    i_j = 1 + i_local % np.maximum(kv[i_owner] - 1, 1)
    base_interior = n_corner + n_int_samples
    gid[goff[i_owner] + i_i * (kv[i_owner] + 1) + i_j] = base_interior + np.arange(i_owner.size)
    # ---------------------------------------------------------------- cells and their side segments
    ccount = ku * kv
    coff = np.cumsum(ccount) - ccount
    c_piece, c_local = _ragged(ccount)
    c_i, c_j = c_local // kv[c_piece], c_local % kv[c_piece]
    n_cell = c_piece.size
    g0 = goff[c_piece]
    row = kv[c_piece] + 1
    corner_vid = np.stack(
        [gid[g0 + c_i * row + c_j], gid[g0 + (c_i + 1) * row + c_j], gid[g0 + (c_i + 1) * row + c_j + 1],
         gid[g0 + c_i * row + c_j + 1]],
        axis=1,
    )  # BL, BR, TR, TL
    # boundary side intervals: own node n -> n+1 of each piece side spans samples own_sample[n] .. [n+1]
    ps_last = np.concatenate([ps_n[1:] == 0, [True]])  # the last own node of each piece side
    iv_first = np.flatnonzero(~ps_last)
    iv_piece, iv_side, iv_n = ps_piece[iv_first], ps_side[iv_first], ps_n[iv_first]
    iv_count = own_sample[iv_first + 1] - own_sample[iv_first]
    iv_cell_i = np.where(iv_side == 0, iv_n, np.where(iv_side == 1, ku[iv_piece] - 1, np.where(iv_side == 2, iv_n, 0)))
    iv_cell_j = np.where(iv_side == 0, 0, np.where(iv_side == 1, iv_n, np.where(iv_side == 2, kv[iv_piece] - 1, iv_n)))
    iv_cell = coff[iv_piece] + iv_cell_i * kv[iv_piece] + iv_cell_j
    side_count = np.ones((n_cell, 4), dtype=np.int64)
    side_count[iv_cell, iv_side] = iv_count
    extra = side_count > 1
    # apex: the first corner whose two sides carry no extra node, else the cell centre
    free = ~(extra | np.roll(extra, 1, axis=1))  # corner c touches sides c and c-1
    has_free = free.any(axis=1)
    apex_corner = np.where(has_free, np.argmax(free, axis=1), -1)
    centre_cells = np.flatnonzero(~has_free)
    base_centre = base_interior + i_owner.size
    apex_vid = np.where(
        has_free, corner_vid[np.arange(n_cell), np.maximum(apex_corner, 0)], -1
    )
    apex_vid[centre_cells] = base_centre + np.arange(centre_cells.size)
    n_vert = base_centre + centre_cells.size
    n_tris = int(side_count.sum() - 2 * has_free.sum())
    if max_triangles is not None and n_tris > max_triangles:
        raise InvalidInput(
            f"the mesh would have {n_tris} triangles, over the budget of {max_triangles};"
            " use a larger linear_deflection",
            code="triangle_budget",
            field=_FIELD,
        )
    # ---------------------------------------------------------------- vertex parameters (piece, s, t)
    v_piece = np.empty(n_vert, dtype=np.int64)
    v_s = np.empty(n_vert)
    v_t = np.empty(n_vert)
    # samples (corners included): evaluate on an adjacent piece
    edge_piece = np.empty(n_edge, dtype=np.int64)
    edge_is_u = np.zeros(n_edge, dtype=bool)
    edge_fixed = np.empty(n_edge)
    for pt in pts:
        a, b = np.meshgrid(np.arange(pt.na), np.arange(pt.nb + 1), indexing="ij")
        ids = pt.uedge0 + b * pt.na + a
        edge_piece[ids] = pt.piece0 + a * pt.nb + np.minimum(b, pt.nb - 1)
        edge_is_u[ids] = True
        edge_fixed[ids] = np.where(b == pt.nb, 1.0, 0.0)
        a, b = np.meshgrid(np.arange(pt.na + 1), np.arange(pt.nb), indexing="ij")
        ids = pt.vedge0 + a * pt.nb + b
        edge_piece[ids] = pt.piece0 + np.minimum(a, pt.na - 1) * pt.nb + b
        edge_fixed[ids] = np.where(a == pt.na, 1.0, 0.0)
    v_piece[s_vid] = edge_piece[s_edge]
    v_s[s_vid] = np.where(edge_is_u[s_edge], s_f, edge_fixed[s_edge])
    v_t[s_vid] = np.where(edge_is_u[s_edge], edge_fixed[s_edge], s_f)
    iv_ids = base_interior + np.arange(i_owner.size)
    v_piece[iv_ids] = i_owner
    v_s[iv_ids] = i_i / ku[i_owner]
    v_t[iv_ids] = i_j / kv[i_owner]
    cc = centre_cells
    v_piece[base_centre + np.arange(cc.size)] = c_piece[cc]
    v_s[base_centre + np.arange(cc.size)] = (c_i[cc] + 0.5) / ku[c_piece[cc]]
    v_t[base_centre + np.arange(cc.size)] = (c_j[cc] + 0.5) / kv[c_piece[cc]]
    # ---------------------------------------------------------------- evaluation
    xyz = np.empty((n_vert, 3))
    nrm = np.zeros((n_vert, 3))
    nscale = np.zeros(n_vert)
    uv = np.empty((n_vert, 2))
    patch_of_piece = pp
    v_patch = patch_of_piece[v_piece]
    for pt in pts:
        sel = np.flatnonzero(v_patch == pt.index)
        if sel.size == 0:
            continue
        local = v_piece[sel] - pt.piece0
        s_, t_ = v_s[sel], v_t[sel]
        p, q = pt.nets.shape[1] - 1, pt.nets.shape[2] - 1
        bu, bv = _bernstein(p, s_), _bernstein(q, t_)
        rows = np.einsum("na,nabc->nbc", bu, pt.nets[local], optimize=True)
        hpt = np.einsum("nb,nbc->nc", bv, rows)
        xyz[sel] = hpt[:, :3] / hpt[:, 3:4]
        if normals:
            hs = np.einsum("nb,nbc->nc", bv, np.einsum("na,nabc->nbc", _bernstein_d1(p, s_), pt.nets[local]))
            ht = np.einsum("nb,nbc->nc", _bernstein_d1(q, t_), rows)
            pnt = xyz[sel]
            ds = hs[:, :3] - hs[:, 3:4] * pnt
            dt = ht[:, :3] - ht[:, 3:4] * pnt
            nrm[sel] = np.cross(ds, dt)
            ls, lt = np.linalg.norm(ds, axis=1), np.linalg.norm(dt, axis=1)
            # a vanishing partial (a pole) makes the normal undefined: flag it with a zero scale
            nscale[sel] = np.where(np.minimum(ls, lt) > 1e-8 * np.maximum(ls, lt), ls * lt, np.inf)
        a_, b_ = local // pt.nb, local % pt.nb
        u0, u1 = pt.ub[a_], pt.ub[a_ + 1]
        v0, v1 = pt.vb[b_], pt.vb[b_ + 1]
        uv[sel, 0] = np.where(s_ == 1.0, u1, u0 + (u1 - u0) * s_)
        uv[sel, 1] = np.where(t_ == 1.0, v1, v0 + (v1 - v0) * t_)
    # ---------------------------------------------------------------- triangles
    # cells without extra nodes: split along the shorter diagonal (apex BL -> BL-TR, apex BR -> BR-TL)
    regular = ~extra.any(axis=1)
    p = xyz[corner_vid]
    d02 = ((p[:, 0] - p[:, 2]) ** 2).sum(axis=1)
    d13 = ((p[:, 1] - p[:, 3]) ** 2).sum(axis=1)
    # cells with extra nodes: the free corner farthest from the others (never a collapsed pole corner)
    apex_corner = np.where(regular, np.where(d13 < d02, 1, 0), apex_corner)
    fan = np.flatnonzero(~regular & has_free)
    pf = p[fan]
    spread = np.sqrt(((pf[:, :, None, :] - pf[:, None, :, :]) ** 2).sum(axis=-1)).sum(axis=2)
    apex_corner[fan] = np.argmax(np.where(free[fan], spread, -1.0), axis=1)
    apex_vid = np.where(apex_corner >= 0, corner_vid[np.arange(n_cell), np.maximum(apex_corner, 0)], apex_vid)
    # segments: interior sides use the cell corners; boundary sides expand their intervals
    seg_cell: list[np.ndarray] = []
    seg_side: list[np.ndarray] = []
    seg_a: list[np.ndarray] = []
    seg_b: list[np.ndarray] = []
    ar = np.arange(n_cell)
    on_boundary = np.stack(
        [c_j == 0, c_i == ku[c_piece] - 1, c_j == kv[c_piece] - 1, c_i == 0], axis=1
    )
    for s in range(4):
        cells = ar[~on_boundary[:, s]]
        seg_cell.append(cells)
        seg_side.append(np.full(cells.size, s))
        seg_a.append(corner_vid[cells, s])
        seg_b.append(corner_vid[cells, (s + 1) % 4])
    o, loc = _ragged(iv_count)
    smp = own_sample[iv_first][o] + loc
    fwd = (iv_side[o] == 0) | (iv_side[o] == 1)
    va, vb = s_vid[smp], s_vid[smp + 1]
    seg_cell.append(iv_cell[o])
    seg_side.append(iv_side[o])
    seg_a.append(np.where(fwd, va, vb))
    seg_b.append(np.where(fwd, vb, va))
    sc, ss = np.concatenate(seg_cell), np.concatenate(seg_side)
    sa, sb = np.concatenate(seg_a), np.concatenate(seg_b)
    ac = apex_corner[sc]
    keep = (ac < 0) | ((ss != ac) & (ss != (ac + 3) % 4))
    tris = np.stack([apex_vid[sc[keep]], sa[keep], sb[keep]], axis=1)
    tri_piece = c_piece[sc[keep]]
    # ---------------------------------------------------------------- weld patch-boundary vertices
    on_pb = np.zeros(n_vert, dtype=bool)
    for pt in pts:
        a, b = np.meshgrid(np.arange(pt.na + 1), np.arange(pt.nb + 1), indexing="ij")
        rim = (a == 0) | (a == pt.na) | (b == 0) | (b == pt.nb)
        on_pb[(pt.corner0 + a * (pt.nb + 1) + b)[rim]] = True
    rim_u = np.zeros(n_edge, dtype=bool)
    for pt in pts:
        ar_a, ar_b = np.arange(pt.na), np.arange(pt.nb)
        rim_u[pt.uedge0 + ar_a] = True
        rim_u[pt.uedge0 + pt.nb * pt.na + ar_a] = True
        rim_u[pt.vedge0 + ar_b] = True
        rim_u[pt.vedge0 + pt.na * pt.nb + ar_b] = True
    on_pb[s_vid[rim_u[s_edge]]] = True
    remap = np.arange(n_vert)
    cand = np.flatnonzero(on_pb)
    if cand.size:
        lo = xyz.min(axis=0)
        key = np.floor((xyz[cand] - lo) / weld_tol).astype(np.int64)
        _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
        remap[cand] = cand[first[inv.ravel()]]
    pre = tris
    tris = remap[tris]
    # welded duplicates and collapsed edges leave triangles of (near) zero area: drop them
    c0 = xyz[tris[:, 0]]
    fn = np.cross(xyz[tris[:, 1]] - c0, xyz[tris[:, 2]] - c0)
    ok = np.einsum("ij,ij->i", fn, fn) > (1e-13 * size) ** 4
    if not ok.all():
        pre, tris, tri_piece, fn = pre[ok], tris[ok], tri_piece[ok], fn[ok]
    corner_uv = uv[pre]
    used = np.zeros(n_vert, dtype=bool)
    used[tris.ravel()] = True
    if not used.all():
        new_index = np.cumsum(used) - 1
        tris = new_index[tris]
        xyz, uv = xyz[used], uv[used]
        if normals:
            nrm, nscale = nrm[used], nscale[used]
    vnormals = None
    if normals:
        ln = np.linalg.norm(nrm, axis=1)
        bad = ~(ln > 1e-8 * nscale)
        if bad.any():  # degenerate parametrization (poles): the area-weighted triangle normals
            acc = np.zeros_like(nrm)
            for c in range(3):
                for corner in range(3):
                    acc[:, c] += np.bincount(tris[:, corner], weights=fn[:, c], minlength=xyz.shape[0])
            nrm[bad] = acc[bad]
        ln = np.linalg.norm(nrm, axis=1)
        vnormals = nrm / np.where(ln > 0, ln, 1.0)[:, None]
    # ---------------------------------------------------------------- the certified bound
    cst = np.concatenate(consts)
    bound = float(_cell_bound(cst, k.astype(np.float64)).max()) + _ABS_MARGIN * size + weld_tol * math.sqrt(3.0)
    return Mesh(xyz, tris, uv, pp[tri_piece], vnormals, bound, d, n_piece, corner_uv)
