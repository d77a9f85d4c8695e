"""Native certified triangulation of B-spline patches: Bézier pieces, a rigorous chord bound, watertight grids.

What is guaranteed. Every triangle lies inside one piece (a Bézier piece of a patch, or a sub-piece
of it); its 3-D points are the affine image of its parameter triangle (vertex i -> S(x_i)). For a
point x of a parameter triangle with barycentric weights λ, Taylor's formula with integral
remainder gives ``S(x) - Σ λ_i S(x_i) = -Σ λ_i R_i`` with
``|R_i| <= ½ (M_ss du_i² + 2 M_st |du_i dv_i| + M_tt dv_i²)``, ``d_i = x_i - x`` and ``M`` bounds on
the second partial derivatives over the piece. ``Σ λ_i du_i²`` is the variance of a distribution
on an interval of length W_s (the triangle's parameter box), at most W_s²/4 (and Cauchy-Schwarz for
the cross term), so::

    |S(x) - T(x)| <= (M_ss W_s² + 2 M_st W_s W_t + M_tt W_t²) / 8      (Filip, Magedson & Markot 1986)

for every point T(x) of the mesh and the surface point S(x) at the same parameters. ``Mesh.bound``
is the maximum of this figure over the triangles (plus rounding and weld allowances). The triangles
tile each patch's parameter domain, so it bounds from above the distance from every mesh point to
the surface and from every surface point to the mesh (the two-sided Hausdorff distance).

The derivative bounds come from control nets (the convex hull of Bernstein coefficients), on
sub-cells obtained by subdivision. Polynomial pieces: the second-difference nets. Rational pieces
S = G / w: ``w³ S_ss = w² G_ss - 2 w w_s G_s + (2 w_s² - w w_ss) G`` (and the analogues for S_st,
S_tt) and ``w³`` are polynomials; with both in Bernstein form of one degree, ``S_ss`` is a convex
combination of the coefficient ratios, so ``|S_ss| <= max_k |n_k| / d_k`` (tight: within a few
percent of the sampled maximum). Relative and absolute margins cover floating-point rounding.

Grids: each piece gets k_u x k_v cells, the fewest with a bound <= the deflection; each piece may
first be cut into sub-pieces (per patch, the split with the fewest triangles), so the grid adapts
inside knot spans. Watertight: the edge shared by two pieces carries the finer side's uniform nodes;
each piece triangulates its inner grid regularly and the ring between its inner grid and its
boundary nodes by a merge along each side (pieces one cell across: a merge of two chains), every
triangle staying within a parameter box of one cell. Patch-boundary edges that coincide with another
(same points, same parametrization up to reversal) carry the same nodes, and those vertices are
welded by position, which also collapses degenerate edges (sphere poles); triangles left with zero
area are dropped.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .bspline import BSplineSurface
from .errors import InvalidInput
from .operations import clamp, insert_knot_1d
from .validate import read_only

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
    "DEFAULT_MAX_TRIANGLES",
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
#: the triangle budget when the caller gives none (memory stays bounded whatever the deflection).
DEFAULT_MAX_TRIANGLES = 20_000_000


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
        set_(self, "vertices", read_only(np.asarray(self.vertices, dtype=np.float64).reshape(-1, 3)))
        set_(self, "triangles", read_only(np.asarray(self.triangles, dtype=np.int64).reshape(-1, 3)))
        if self.uv is not None:
            set_(self, "uv", read_only(np.asarray(self.uv, dtype=np.float64).reshape(-1, 2)))
        if self.face_index is not None:
            set_(self, "face_index", read_only(np.asarray(self.face_index, dtype=np.int64).ravel()))
        if self.corner_uv is not None:
            set_(self, "corner_uv", read_only(np.asarray(self.corner_uv, dtype=np.float64).reshape(-1, 3, 2)))
        if self.normals is not None:
            set_(self, "normals", read_only(np.asarray(self.normals, dtype=np.float64).reshape(-1, 3)))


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
    if (
        s.u_periodic
        or s.v_periodic
        or s.u_mults[0] != p + 1
        or s.u_mults[-1] != p + 1
        or (s.v_mults[0] != q + 1 or s.v_mults[-1] != q + 1)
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


@functools.lru_cache(maxsize=64)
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
    out.setflags(write=False)  # cached: shared read-only
    return out


@functools.lru_cache(maxsize=64)
def _collocation_map(n: int, k: int) -> np.ndarray:
    """(k (n+1), n+1): values at ``_cheb(n + 1)`` -> Bernstein coefficients on each of k sub-intervals."""
    out = (_subdivision(n, k) @ np.linalg.inv(_bernstein(n, _cheb(n + 1)))).reshape(-1, n + 1)
    out.setflags(write=False)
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
    # every N and D = w³ as a polynomial of degree (3p, 3q): one map from grid values to sub-cell coefficients
    lu, lv = _collocation_map(3 * p, k), _collocation_map(3 * q, k)
    vals = np.empty((nu, nv, 10, n_p))
    n_ss, n_st, n_tt = vals[:, :, 0:3], vals[:, :, 3:6], vals[:, :, 6:9]
    np.multiply(ww, G[2, 0], out=n_ss)
    n_ss -= (2.0 * w0 * ws) * G[1, 0]
    n_ss += (2.0 * ws * ws - w0 * W[2, 0]) * G[0, 0]
    np.multiply(ww, G[1, 1], out=n_st)
    n_st -= (w0 * wt) * G[1, 0]
    n_st -= (w0 * ws) * G[0, 1]
    n_st += (2.0 * ws * wt - w0 * W[1, 1]) * G[0, 0]
    np.multiply(ww, G[0, 2], out=n_tt)
    n_tt -= (2.0 * w0 * wt) * G[0, 1]
    n_tt += (2.0 * wt * wt - w0 * W[0, 2]) * G[0, 0]
    np.multiply(ww, w0, out=vals[:, :, 9:10])
    sub = (lu @ vals.reshape(nu, -1)).reshape(lu.shape[0], nv, -1)
    sub = np.matmul(lv, sub).reshape(k, 3 * p + 1, k, 3 * q + 1, 10, n_p)
    # rounding of the coefficients: (value error) x (the map's infinity norms)
    eps = np.finfo(np.float64).eps
    amp = np.abs(lu).sum(axis=1).max() * np.abs(lv).sum(axis=1).max() * 4.0 * (p + q + 8) * eps
    # sum of the terms' magnitudes, bounded per piece by products of per-piece maxima (cheap, from above)
    mx = {key: np.abs(v).max(axis=(0, 1, 2)) for key, v in val.items()}
    m00, m10, m01 = mx[0, 0], mx[1, 0], mx[0, 1]  # |G| and |W| share the maxima (conservative)
    m20, m11, m02 = mx[2, 0], mx[1, 1], mx[0, 2]
    mags = [
        (m00 * m00 * m20 + 2.0 * m00 * m10 * m10 + (2.0 * m10 * m10 + m00 * m20) * m00) * amp,
        (m00 * m00 * m11 + m00 * m01 * m10 + m00 * m10 * m01 + (2.0 * m10 * m01 + m00 * m11) * m00) * amp,
        (m00 * m00 * m02 + 2.0 * m00 * m01 * m01 + (2.0 * m01 * m01 + m00 * m02) * m00) * amp,
    ]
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
    factors = np.array([1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.65, 1.8, 2.0, 2.3, 2.7, 3.2, 4.0])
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
    # the stated bound adds these allowances (and a 1e-12 relative one) back: it stays <= the deflection
    target = (deflection - margin - WELD_TOLERANCE * size * math.sqrt(3.0)) * (1.0 - 1e-11)
    if target <= 0.0:
        raise InvalidInput(
            f"linear_deflection {deflection:g} is below what floating point can certify for a model of size {size:.3g}",
            code="bad_deflection",
            field=_FIELD,
        )
    consts, fine, counts = [], [], []
    for pc in pieces:
        a, b = pc.nets.shape[:2]
        kc = 8 if a * b * 64 <= SUBCELL_BUDGET else 4 if a * b * 16 <= SUBCELL_BUDGET else SUBCELLS
        c = chord_constants(pc.nets.reshape(a * b, *pc.nets.shape[2:]), pc.rational, kc, per_subcell=True)
        # each piece is cut into k x k sub-pieces with their own grids (the grids adapt inside knot spans);
        # k (a divisor of kc) is the one with the fewest triangles (every sub-piece has at least 2 x 2 cells)
        best = None
        divisors = [m for m in (1, 2, 4, 8) if m <= kc and kc % m == 0]
        cands = []
        for ka in divisors:
            for kb in divisors:
                gu, gv = kc // ka, kc // kb
                scale = np.array([gu * gu, gu * gv, gv * gv], dtype=np.float64)  # to sub-piece parameters
                ck = c.reshape(a, b, ka, gu, kb, gv, 3).max(axis=(3, 5)) * scale
                cands.append((ka, kb, ck.transpose(0, 2, 1, 3, 4).reshape(a * ka * b * kb, 3)))
        allc = grid_counts(np.concatenate([x[2] for x in cands]), target)  # one call for every split
        start = 0
        for ka, kb, ck in cands:
            cnt = allc[start : start + ck.shape[0]]
            start += ck.shape[0]
            est = float((cnt[:, 0] * cnt[:, 1]).sum())
            if best is None or est < best[0]:
                best = (est, ka, kb, ck, cnt)
        assert best is not None
        _, ka, kb, ck, cnt = best
        p1, q1 = pc.nets.shape[2], pc.nets.shape[3]
        mu = _subdivision(p1 - 1, ka).reshape(-1, p1)
        mv = _subdivision(q1 - 1, kb).reshape(-1, q1)
        nets = _apply(mv, _apply(mu, pc.nets, 2), 3).reshape(a, b, ka, p1, kb, q1, 4)
        nets = nets.transpose(0, 2, 1, 4, 3, 5, 6).reshape(a * ka, b * kb, p1, q1, 4)
        fu, fv = np.arange(ka) / ka, np.arange(kb) / kb
        ub = np.append((pc.u_breaks[:-1, None] + np.diff(pc.u_breaks)[:, None] * fu).ravel(), pc.u_breaks[-1])
        vb = np.append((pc.v_breaks[:-1, None] + np.diff(pc.v_breaks)[:, None] * fv).ravel(), pc.v_breaks[-1])
        fine.append(Pieces(nets, ub, vb, pc.rational))
        consts.append(ck)
        counts.append(cnt)
    return fine, counts, consts, size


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
    # candidates: edges whose midpoints fall in the same cell of a grid much coarser than tol (a straddle
    # of a cell face would need the two copies of a point 1e-16 apart to sit on it: far below tol)
    cell = np.floor(pts[live][:, 2] / (64.0 * tol)).astype(np.int64)
    _, grp = np.unique(cell, axis=0, return_inverse=True)
    grp = grp.ravel()
    order = np.argsort(grp, kind="stable")
    gs = grp[order]
    bounds = np.flatnonzero(np.diff(gs)) + 1
    pairs: list[tuple[int, int, bool]] = []
    for members in np.split(order, bounds):
        if members.size < 2:
            continue
        blk, blk_r = x[members], xr[members]
        fwd = np.abs(blk[:, None, :] - blk[None, :, :]).max(axis=2) <= tol
        rev = np.abs(blk[:, None, :] - blk_r[None, :, :]).max(axis=2) <= tol
        for kind, hit in ((False, fwd), (True, rev)):
            ii, jj = np.nonzero(hit)
            keep = members[jj] > members[ii]
            first, second = members[ii[keep]].tolist(), members[jj[keep]].tolist()
            pairs.extend(zip(first, second, [kind] * len(first), strict=True))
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


def _strips(
    sel: np.ndarray,
    ku: np.ndarray,
    kv: np.ndarray,
    o_piece: np.ndarray,
    o_side: np.ndarray,
    o_n: np.ndarray,
    x: np.ndarray,
    o_vid: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Triangles of the pieces one cell across (k_u = 1 or k_v = 1): a merge of two chains from the
    bottom-left to the top-right corner, A = bottom + right sides and B = left + top sides (reversed),
    along the long direction; the short sides (caps) fan to the other chain's first / last node.

    Returns:
        (triangles (m, 3), their pieces (m,)).
    """
    keep = sel[o_piece]
    if not keep.any():
        return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    op, osd, on, ox, ov = o_piece[keep], o_side[keep], o_n[keep], x[keep], o_vid[keep]
    s_ = np.select([osd == 0, osd == 1, osd == 2], [ox, np.ones_like(ox), 1.0 - ox], 0.0)
    t_ = np.select([osd == 0, osd == 1, osd == 2], [np.zeros_like(ox), ox, np.ones_like(ox)], 1.0 - ox)
    vertical = ku[op] == 1  # merge along v (else along u)
    # chain A: sides 0, 1 in loop order, then TR (side 2, first node); chain B: BL, side 3 and side 2 reversed
    a_sel = osd <= 1
    tr = (osd == 2) & (on == 0)
    bl = (osd == 0) & (on == 0)
    b_sel = osd >= 2
    a_nodes = np.concatenate([np.flatnonzero(a_sel), np.flatnonzero(tr)])
    a_grp = np.concatenate([osd[a_sel], np.full(int(tr.sum()), 2)])
    a_ord = a_nodes[np.lexsort((on[a_nodes], a_grp, op[a_nodes]))]
    b_nodes = np.concatenate([np.flatnonzero(bl), np.flatnonzero(b_sel)])
    b_grp = np.concatenate([np.zeros(int(bl.sum()), dtype=np.int64), 4 - osd[b_sel]])  # BL, side 3, side 2
    b_ord = b_nodes[np.lexsort((-on[b_nodes], b_grp, op[b_nodes]))]
    eps = 1e-9

    def starts(order: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        pc = op[order]
        f = np.ones(order.size, dtype=bool)
        f[1:] = pc[1:] != pc[:-1]
        st = np.flatnonzero(f)
        ln = np.diff(np.append(st, order.size))
        return st, ln, np.arange(order.size) - np.repeat(st, ln)

    a_st, a_ln, a_i = starts(a_ord)
    b_st, b_ln, b_i = starts(b_ord)
    rep_a = np.repeat(np.arange(a_st.size), a_ln)
    rep_b = np.repeat(np.arange(b_st.size), b_ln)
    va, vb = vertical[a_ord], vertical[b_ord]
    sa, ta, sb, tb = s_[a_ord], t_[a_ord], s_[b_ord], t_[b_ord]
    sda, sdb = osd[a_ord], osd[b_ord]
    na_ = on[a_ord]
    # caps fan to a reference node of the other chain: they take its final key + eps, computed in the order
    # the references are reached (vertical: B_1 -> A's bottom cap ... A_-2 -> B's top cap; horizontal:
    # A_1 -> B's left cap ... B_-2 -> A's right cap); keys never decrease along a chain
    a_cap_v = (sda == 0) | ((sda == 1) & (na_ == 0))  # bottom side and BR
    b_cap_v = sdb == 2  # the top side (TL stays on the main chain: it is B_1 when the left side has no node)
    a_cap_h = (sda == 1) & (na_ >= 1)  # the right side above BR
    b_cap_h = sdb == 3  # the left side
    ka = np.where(va, ta, sa)
    kb = np.where(vb, tb, sb)
    ka[a_st], kb[b_st] = -1.0, -1.0
    ka[a_st + a_ln - 1] = 3.0  # TR closes chain A last
    kb_v = _group_cummax(np.where(b_cap_v, -1.0, kb), b_st, b_ln)  # B's main keys (vertical)
    ka = np.where(va & a_cap_v, kb_v[b_st + 1][rep_a] + eps, ka)
    ka_h = _group_cummax(np.where(a_cap_h, -1.0, ka), a_st, a_ln)  # A's main keys (horizontal)
    kb = np.where(~vb & b_cap_h, ka_h[a_st + 1][rep_b] + eps, kb)
    ka = _group_cummax(ka, a_st, a_ln)
    kb = _group_cummax(np.where(vb & b_cap_v, -1.0, kb), b_st, b_ln)
    kb = np.where(vb & b_cap_v, ka[a_st + a_ln - 2][rep_b] + eps, kb)
    kb = _group_cummax(kb, b_st, b_ln)
    ka = np.where(~va & a_cap_h, kb[b_st + b_ln - 2][rep_a] + eps, ka)
    ka[a_st + a_ln - 1] = 3.0
    ka = _group_cummax(ka, a_st, a_ln)
    # events: A_j and B_j for j >= 1, merged by key within each piece
    ea = np.flatnonzero(a_i >= 1)
    eb = np.flatnonzero(b_i >= 1)
    ev_p = np.concatenate([rep_a[ea], rep_b[eb]])
    ev_k = np.concatenate([ka[ea], kb[eb]])
    ev_t = np.concatenate([np.zeros(ea.size, dtype=np.int64), np.ones(eb.size, dtype=np.int64)])
    ev_j = np.concatenate([a_i[ea], b_i[eb]])
    o = np.lexsort((ev_j, ev_t, ev_k, ev_p))
    ev_p, ev_t, ev_j = ev_p[o], ev_t[o], ev_j[o]
    f = np.ones(o.size, dtype=bool)
    f[1:] = ev_p[1:] != ev_p[:-1]
    st = np.flatnonzero(f)
    ln = np.diff(np.append(st, o.size))
    isb = ev_t == 1
    cb, ca = np.cumsum(isb), np.cumsum(~isb)
    b_before = cb - isb - np.repeat(cb[st] - isb[st], ln)
    a_before = ca - (~isb) - np.repeat(ca[st] - (~isb)[st], ln)
    av, bv = ov[a_ord], ov[b_ord]
    tri = np.empty((o.size, 3), dtype=np.int64)
    ia, ib = np.flatnonzero(~isb), np.flatnonzero(isb)
    tri[ia, 0] = av[a_st[ev_p[ia]] + ev_j[ia] - 1]
    tri[ia, 1] = av[a_st[ev_p[ia]] + ev_j[ia]]
    tri[ia, 2] = bv[b_st[ev_p[ia]] + b_before[ia]]
    tri[ib, 0] = av[a_st[ev_p[ib]] + a_before[ib]]
    tri[ib, 1] = bv[b_st[ev_p[ib]] + ev_j[ib]]
    tri[ib, 2] = bv[b_st[ev_p[ib]] + ev_j[ib] - 1]
    pieces = op[a_ord[a_st]][ev_p]
    # the chains share their first and last nodes: those two events close nothing
    keep = (tri[:, 0] != tri[:, 1]) & (tri[:, 1] != tri[:, 2]) & (tri[:, 2] != tri[:, 0])
    return tri[keep], pieces[keep]


def _group_cummax(k: np.ndarray, st: np.ndarray, ln: np.ndarray) -> np.ndarray:
    """Running maximum restarted at every group start (groups contiguous)."""
    offset = np.repeat(np.arange(st.size) * 10.0, ln)  # keys lie in [-1, 3]: groups do not interact
    return np.maximum.accumulate(k + offset) - offset


# ============================================================ the mesher
def mesh_patches(
    patches: Sequence[BSplineSurface],
    linear_deflection: float,
    *,
    max_triangles: int | None = DEFAULT_MAX_TRIANGLES,
    normals: bool = False,
) -> Mesh:
    """Triangulate B-spline patches with a certified chord bound (see the module docstring).

    Args:
        patches: the conversion's patches (rational or not, periodic or not).
        linear_deflection: the guaranteed maximum deviation, model units (> 0).
        max_triangles: refuse when the mesh would have more triangles: first from the grid counts
            alone (before anything is allocated), then from the exact count (before evaluation).
            None lifts the limit.
        normals: also compute unit vertex normals (``Mesh.normals``; not needed for STL/OBJ/GLB/PLY bytes).

    Returns:
        The mesh; ``bound <= linear_deflection`` is the certified two-sided deviation.

    Raises:
        InvalidInput: ``bad_deflection`` (not finite or <= 0) or ``triangle_budget`` (over
            ``max_triangles``), field ``("mesh", "linear_deflection")``; ``no_patches``, ``bad_type``.
    """
    d = _check_deflection(linear_deflection)
    if len(patches) == 0:
        raise InvalidInput("there are no patches to mesh", code="no_patches", field=("surface",))
    for i, s in enumerate(patches):
        if not isinstance(s, BSplineSurface):
            raise InvalidInput(f"patch {i} is not a BSplineSurface", code="bad_type", field=("patches", i))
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
            _Patch(
                i,
                pc.nets.reshape(na * nb, *pc.nets.shape[2:]),
                na,
                nb,
                pc.u_breaks,
                pc.v_breaks,
                counts[i].astype(np.int64),
                n_piece,
            )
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
    # ---------------------------------------------------------------- edge samples: the finer side's nodes
    ekmax = np.zeros(n_edge, dtype=np.int64)
    np.maximum.at(ekmax, side_edge.ravel(), side_k.ravel())
    weld_tol = WELD_TOLERANCE * size
    be = [_boundary_edge_points(pt) for pt in pts]
    b_eid, b_piece, b_side, b_pts = (np.concatenate([b[i] for b in be]) for i in range(4))
    for e1, _p1, _s1, e2, _p2, _s2, _rev in _match_edges(b_eid, b_piece, b_side, b_pts, weld_tol):
        ekmax[e1] = ekmax[e2] = max(ekmax[e1], ekmax[e2])  # uniform samples: the same set either way round
    esoff = np.cumsum(ekmax - 1) - (ekmax - 1)
    n_esamples = int((ekmax - 1).sum())
    base_interior = n_corner + n_esamples
    icount = (ku - 1) * (kv - 1)
    ioff = np.cumsum(icount) - icount
    n_vert = base_interior + int(icount.sum())

    def sample_vid(e: np.ndarray, n: np.ndarray) -> np.ndarray:
        kk = ekmax[e]
        return np.where(n == 0, e_lo[e], np.where(n == kk, e_hi[e], n_corner + esoff[e] + n - 1))

    def inner_vid(piece: np.ndarray, i: np.ndarray, j: np.ndarray) -> np.ndarray:
        return base_interior + ioff[piece] + (i - 1) * (kv[piece] - 1) + (j - 1)

    # ---------------------------------------------------------------- outer loops (counter-clockwise)
    ps_edge = side_edge.ravel()
    o_owner, o_n = _ragged(ekmax[ps_edge])  # o_owner = 4 * piece + side
    o_piece, o_side = o_owner // 4, o_owner % 4
    o_e = ps_edge[o_owner]
    o_k = ekmax[o_e]
    rev_side = o_side >= 2
    o_vid = sample_vid(o_e, np.where(rev_side, o_k - o_n, o_n))
    x = o_n / o_k  # position along the side, counter-clockwise
    hk = np.stack([ku, kv, ku, kv], axis=1)  # own count along each side
    h_own = 1.0 / hk[o_piece, o_side]
    upper = (x > h_own) & (x >= 1.0 - h_own)
    o_chunk = np.where(upper, (o_side + 1) % 4, o_side)
    h_next = 1.0 / hk[o_piece, o_chunk]
    kappa = np.where(upper, h_next, np.clip(x, h_own, 1.0 - h_own))
    # loop position within the piece, and the chunk order (nodes from the previous side first)
    loop_len = ekmax[side_edge].sum(axis=1)
    loop_off = np.cumsum(loop_len) - loop_len
    o_pos = np.arange(o_owner.size) - loop_off[o_piece]
    o_gid = 4 * o_piece + o_chunk
    order = np.lexsort((o_pos, ~upper, o_gid))
    og, ovid, okap, opos, opiece = o_gid[order], o_vid[order], kappa[order], o_pos[order], o_piece[order]
    first = np.ones(og.size, dtype=bool)
    first[1:] = og[1:] != og[:-1]
    # every chunk's sequence: its cyclic predecessor in the loop, then its own nodes
    pred_pos = (opos[first] - 1) % loop_len[opiece[first]]
    pred_vid = o_vid[loop_off[opiece[first]] + pred_pos]
    n_chunk = 4 * n_piece
    c_count = np.bincount(og, minlength=n_chunk)  # own outer nodes per chunk (>= 1: its corner)
    seq_off = np.cumsum(c_count + 1) - (c_count + 1)
    seq = np.empty(int((c_count + 1).sum()), dtype=np.int64)
    seq[seq_off] = pred_vid
    grp_start = np.flatnonzero(first)
    within = np.arange(og.size) - np.repeat(grp_start, c_count)
    seq[seq_off[og] + 1 + within] = ovid
    # ---------------------------------------------------------------- inner rectangle sides (corner to corner)
    is_ring = (ku >= 2) & (kv >= 2)  # the other pieces (one cell across) are a strip between two chains
    in_len = (np.stack([ku - 1, kv - 1, ku - 1, kv - 1], axis=1) * is_ring[:, None]).ravel()
    i_owner, i_n = _ragged(in_len)
    ip, iside = i_owner // 4, i_owner % 4
    kup, kvp = ku[ip], kv[ip]
    gi = np.select([iside == 0, iside == 1, iside == 2], [1 + i_n, kup - 1, kup - 1 - i_n], 1)
    gj = np.select([iside == 0, iside == 1, iside == 2], [np.ones_like(i_n), 1 + i_n, kvp - 1], kvp - 1 - i_n)
    ivid = inner_vid(ip, gi, gj)
    ikap = np.select([iside == 0, iside == 1, iside == 2], [gi / kup, gj / kvp, 1.0 - gi / kup], 1.0 - gj / kvp)
    in_off = np.cumsum(in_len) - in_len
    # ---------------------------------------------------------------- the ring: a merge of both sequences per chunk
    # events: outer node j >= 1 of a chunk (advance outer) and inner node j >= 1 (advance inner)
    ro = is_ring[og // 4]
    ev_chunk = np.concatenate([og[ro], i_owner[i_n >= 1]])
    ev_kap = np.concatenate([okap[ro], ikap[i_n >= 1]])
    ev_type = np.concatenate([np.zeros(int(ro.sum()), dtype=np.int64), np.ones(int((i_n >= 1).sum()), dtype=np.int64)])
    ev_idx = np.concatenate([(1 + within)[ro], i_n[i_n >= 1]])
    eo = np.lexsort((ev_idx, ev_type, ev_kap, ev_chunk))
    ev_chunk, ev_type, ev_idx = ev_chunk[eo], ev_type[eo], ev_idx[eo]
    ev_first = np.ones(eo.size, dtype=bool)
    ev_first[1:] = ev_chunk[1:] != ev_chunk[:-1]
    start = np.flatnonzero(ev_first)
    glen = np.diff(np.append(start, eo.size))
    inner_ev = ev_type == 1
    cum_in = np.cumsum(inner_ev)
    cum_out = np.cumsum(~inner_ev)
    base_in = np.repeat(cum_in[start] - inner_ev[start], glen)
    base_out = np.repeat(cum_out[start] - (~inner_ev)[start], glen)
    b_before = cum_in - inner_ev - base_in
    a_before = cum_out - (~inner_ev) - base_out
    ring_a = np.empty(eo.size, dtype=np.int64)
    ring_b = np.empty(eo.size, dtype=np.int64)
    ring_c = np.empty(eo.size, dtype=np.int64)
    ie, oe = np.flatnonzero(inner_ev), np.flatnonzero(~inner_ev)
    # advancing the outer sequence: (o_{j-1}, o_j, current inner); the inner one: (current outer, i_j, i_{j-1})
    so, io = seq_off[ev_chunk], in_off[ev_chunk]
    ring_a[oe] = seq[so[oe] + ev_idx[oe] - 1]
    ring_b[oe] = seq[so[oe] + ev_idx[oe]]
    ring_c[oe] = ivid[io[oe] + b_before[oe]]
    ring_a[ie] = seq[so[ie] + a_before[ie]]
    ring_b[ie] = ivid[io[ie] + ev_idx[ie]]
    ring_c[ie] = ivid[io[ie] + ev_idx[ie] - 1]
    ring = np.stack([ring_a, ring_b, ring_c], axis=1)
    ring_piece = ev_chunk // 4
    chain, chain_piece = _strips(~is_ring, ku, kv, o_piece, o_side, o_n, x, o_vid)
    ring = np.concatenate([ring, chain])
    ring_piece = np.concatenate([ring_piece, chain_piece])
    # ---------------------------------------------------------------- inner cells
    ccount = np.maximum(ku - 2, 0) * np.maximum(kv - 2, 0)
    c_piece, c_local = _ragged(ccount)
    c_i = 1 + c_local // np.maximum(kv[c_piece] - 2, 1)
    c_j = 1 + c_local % np.maximum(kv[c_piece] - 2, 1)
    corner_vid = np.stack(
        [
            inner_vid(c_piece, c_i, c_j),
            inner_vid(c_piece, c_i + 1, c_j),
            inner_vid(c_piece, c_i + 1, c_j + 1),
            inner_vid(c_piece, c_i, c_j + 1),
        ],
        axis=1,
    )  # BL, BR, TR, TL
    n_tris = ring.shape[0] + 2 * c_piece.size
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
    for pt in pts:
        a, b = np.meshgrid(np.arange(pt.na + 1), np.arange(pt.nb + 1), indexing="ij")
        ids = pt.corner0 + a * (pt.nb + 1) + b
        v_piece[ids] = pt.piece0 + np.minimum(a, pt.na - 1) * pt.nb + np.minimum(b, pt.nb - 1)
        v_s[ids] = np.where(a == pt.na, 1.0, 0.0)
        v_t[ids] = np.where(b == pt.nb, 1.0, 0.0)
    # edge samples: evaluate on an adjacent piece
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
    s_edge, s_n = _ragged(ekmax - 1)
    s_f = (s_n + 1) / ekmax[s_edge]
    s_vid = n_corner + np.arange(s_edge.size)
    v_piece[s_vid] = edge_piece[s_edge]
    v_s[s_vid] = np.where(edge_is_u[s_edge], s_f, edge_fixed[s_edge])
    v_t[s_vid] = np.where(edge_is_u[s_edge], edge_fixed[s_edge], s_f)
    n_owner, n_local = _ragged(icount)
    n_i = 1 + n_local // np.maximum(kv[n_owner] - 1, 1)
    n_j = 1 + n_local % np.maximum(kv[n_owner] - 1, 1)
    iv_ids = base_interior + np.arange(n_owner.size)
    v_piece[iv_ids] = n_owner
    v_s[iv_ids] = n_i / ku[n_owner]
    v_t[iv_ids] = n_j / kv[n_owner]
    # ---------------------------------------------------------------- evaluation
    piece_box = np.empty((n_piece, 4))
    for pt in pts:
        a_, b_ = np.arange(pt.na * pt.nb) // pt.nb, np.arange(pt.na * pt.nb) % pt.nb
        piece_box[pt.piece0 : pt.piece0 + pt.na * pt.nb] = np.stack(
            [pt.ub[a_], pt.ub[a_ + 1], pt.vb[b_], pt.vb[b_ + 1]], axis=1
        )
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
        net = pt.nets[local].reshape(sel.size, p + 1, (q + 1) * 4)
        if normals:
            rows2 = np.matmul(np.stack([bu, _bernstein_d1(p, s_)], axis=1), net).reshape(sel.size, 2, q + 1, 4)
            rows = rows2[:, 0]
        else:
            rows = np.matmul(bu[:, None, :], net).reshape(sel.size, q + 1, 4)
        hpt = np.einsum("nb,nbc->nc", bv, rows)
        xyz[sel] = hpt[:, :3] / hpt[:, 3:4]
        if normals:
            hs = np.einsum("nb,nbc->nc", bv, rows2[:, 1])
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
    # inner cells: split along the shorter diagonal (BL-TR or BR-TL)
    p4 = xyz[corner_vid]
    d02 = ((p4[:, 0] - p4[:, 2]) ** 2).sum(axis=1)
    d13 = ((p4[:, 1] - p4[:, 3]) ** 2).sum(axis=1)
    alt = (d13 < d02)[:, None]
    t1 = np.where(alt, corner_vid[:, [1, 2, 3]], corner_vid[:, [0, 1, 2]])
    t2 = np.where(alt, corner_vid[:, [1, 3, 0]], corner_vid[:, [0, 2, 3]])
    tris = np.concatenate([ring, t1, t2])
    tri_piece = np.concatenate([ring_piece, c_piece, c_piece])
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
    on_pb[s_vid[rim_u[s_edge]]] = True  # samples of edges on a patch's rim
    remap = np.arange(n_vert)
    cand = np.flatnonzero(on_pb)
    if cand.size:
        lo = xyz.min(axis=0)
        key = np.floor((xyz[cand] - lo) / weld_tol).astype(np.int64)
        _, first, inv = np.unique(key, axis=0, return_index=True, return_inverse=True)
        remap[cand] = cand[first[inv.ravel()]]
    # the certified bound, triangle by triangle: the parameter box of each triangle (within one piece) in
    # the piece's [0, 1]² parameters, with that piece's second-derivative bounds (dropped slivers included)
    cst = np.concatenate(consts)
    cuv = uv[tris]
    u_a, u_b, u_c = cuv[:, 0, 0], cuv[:, 1, 0], cuv[:, 2, 0]
    v_a, v_b, v_c = cuv[:, 0, 1], cuv[:, 1, 1], cuv[:, 2, 1]
    span = piece_box[tri_piece]  # (m, 4): u0, u1, v0, v1
    ws = (np.maximum(np.maximum(u_a, u_b), u_c) - np.minimum(np.minimum(u_a, u_b), u_c)) / (span[:, 1] - span[:, 0])
    wt = (np.maximum(np.maximum(v_a, v_b), v_c) - np.minimum(np.minimum(v_a, v_b), v_c)) / (span[:, 3] - span[:, 2])
    ct = cst[tri_piece]
    tri_bound = (ct[:, 0] * ws * ws + 2.0 * ct[:, 1] * ws * wt + ct[:, 2] * wt * wt) / 8.0
    bound = float(tri_bound.max()) * (1.0 + 1e-12) + _ABS_MARGIN * size + weld_tol * math.sqrt(3.0)
    if cand.size:
        tris = remap[tris]
    # welded duplicates and collapsed edges leave triangles of (near) zero area: drop them
    p0, p1, p2 = xyz[tris[:, 0]], xyz[tris[:, 1]], xyz[tris[:, 2]]
    e1, e2 = p1 - p0, p2 - p0
    fn = np.empty_like(e1)
    fn[:, 0] = e1[:, 1] * e2[:, 2] - e1[:, 2] * e2[:, 1]
    fn[:, 1] = e1[:, 2] * e2[:, 0] - e1[:, 0] * e2[:, 2]
    fn[:, 2] = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]
    ok = np.einsum("ij,ij->i", fn, fn) > (1e-13 * size) ** 4
    corner_uv = cuv
    if not ok.all():
        tris, tri_piece, fn, corner_uv = tris[ok], tri_piece[ok], fn[ok], cuv[ok]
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
    return Mesh(xyz, tris, uv, pp[tri_piece], vnormals, bound, d, n_piece, corner_uv)
