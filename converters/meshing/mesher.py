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

for every point T(x) of the mesh and the surface point S(x) at the same parameters. The mesh's
``metadata["bound"]`` is the maximum of this figure over the triangles (plus rounding and weld
allowances). The triangles tile each patch's parameter domain, so it bounds from above the distance
from every mesh point to the surface and from every surface point to the mesh (the two-sided Hausdorff distance).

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
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core import _kernels
from ..core.basis import binomials, derivative_net
from ..core.bezier import elevate_net
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.operations import clamp
from . import kernels
from .mesh import make_mesh

if TYPE_CHECKING:
    from .mesh import Trimesh

__all__ = [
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
    h = c.homogeneous()  # (nu, nv, 4)
    u_flat, v_flat = (_kernels.c64(f) for f in c.flat_knots())
    na, nb = c.u_knots.size - 1, c.v_knots.size - 1
    nu, nv = h.shape[:2]
    seg_u = np.empty((na, p + 1, nv * 4))
    kernels.bezier_segments(u_flat, p, _kernels.c64(h.reshape(nu, nv * 4)), seg_u)
    # along v: the v index first, every u-coefficient and channel as a column
    hv = _kernels.c64(seg_u.reshape(na * (p + 1), nv, 4).transpose(1, 0, 2).reshape(nv, na * (p + 1) * 4))
    seg_v = np.empty((nb, q + 1, na * (p + 1) * 4))
    kernels.bezier_segments(v_flat, q, hv, seg_v)
    nets = np.ascontiguousarray(seg_v.reshape(nb, q + 1, na, p + 1, 4).transpose(2, 0, 3, 1, 4))  # (A, B, p+1, q+1, 4)
    return Pieces(nets, np.asarray(c.u_knots, float), np.asarray(c.v_knots, float), c.rational)


# ============================================================ Bernstein algebra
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


def _bernstein(n: int, t: np.ndarray, nder: int = 0) -> np.ndarray:
    """(len(t), n+1): the degree-n Bernstein basis at t, or its ``nder``-th derivative (nder <= n).

    ``basis.bernstein``'s recurrence, with the powers by repeated products as in the compiled loop
    ``kernels._bernstein_into`` (no pow calls). Kept apart on purpose: the rational bound inverts a
    degree-3p Bernstein matrix at Chebyshev nodes (``_collocation_map``), which amplifies the last
    bit of these values (pow-based values move ``chord_constants`` by 2e-8 relative at p = 12).
    """
    t = np.asarray(t, dtype=np.float64).ravel()
    if nder > 0:
        out = np.zeros((t.size, n + 1))
        low = _bernstein(n - 1, t, nder - 1)
        out[:, :-1] -= low
        out[:, 1:] += low
        return out * n
    a = np.empty((t.size, n + 1))
    b = np.empty((t.size, n + 1))
    a[:, 0] = 1.0
    b[:, n] = 1.0
    s = 1.0 - t
    for i in range(1, n + 1):
        a[:, i] = a[:, i - 1] * t
        b[:, n - i] = b[:, n - i + 1] * s
    return a * b * binomials(n)[None, :]


def _elevate_to_two(h: np.ndarray) -> np.ndarray:
    """Degree-elevate batched nets (N, m+1, n+1, c) to degree >= 2 in both directions (exact, ``elevate_net``)."""
    du, dv = max(0, 3 - h.shape[1]), max(0, 3 - h.shape[2])
    if du == dv == 0:
        return h
    return np.moveaxis(elevate_net(np.moveaxis(h, 0, -1), du, dv), -1, 0)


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
            d = np.moveaxis(derivative_net(np.moveaxis(g, 0, -1), a, b), -1, 0)  # (N, p-a+1, q-b+1, 3)
            lu = _subdivision(p - a, k).reshape(-1, p - a + 1)
            sub = _subcells(d, lu, _subdivision(q - b, k).reshape(-1, q - b + 1), k)
            out.append(np.sqrt(np.einsum("...c,...c->...", sub, sub).max(axis=(3, 4))))
        return _finish(np.stack(out, axis=-1), k, per_subcell)
    su, sv = _cheb(3 * p + 1), _cheb(3 * q + 1)
    nu, nv, n_p = su.size, sv.size, h.shape[0]
    # grid-first layout (index u, index v, channel, piece): every product below is a plain GEMM
    hg = np.ascontiguousarray(np.concatenate([g, w], axis=-1).transpose(1, 2, 3, 0))  # (p+1, q+1, 4, N)
    bv = [_bernstein(q, sv, r) for r in range(3)]
    rows = [(_bernstein(p, su, r) @ hg.reshape(p + 1, -1)).reshape(nu, q + 1, -1) for r in range(3)]
    der = np.empty((6, nu, nv, 4 * n_p))
    for o, (a, b) in enumerate(((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))):
        np.matmul(bv[b], rows[a], out=der[o])
    # N_ss, N_st, N_tt and D = w³ at the samples; all polynomials of degree (3p, 3q)
    vals = np.empty((nu * nv, 10, n_p))
    mx = np.empty((7, n_p))
    kernels.rational_bound_values(der.reshape(6, nu * nv, 4, n_p), vals, mx)
    # one map from grid values to sub-cell coefficients
    lu, lv = _collocation_map(3 * p, k), _collocation_map(3 * q, k)
    sub = (lu @ vals.reshape(nu, -1)).reshape(lu.shape[0], nv, -1)
    sub = np.matmul(lv, sub).reshape(lu.shape[0], lv.shape[0], 10, n_p)
    # rounding of the coefficients: (value error) x (the map's infinity norms)
    eps = np.finfo(np.float64).eps
    amp = np.abs(lu).sum(axis=1).max() * np.abs(lv).sum(axis=1).max() * 4.0 * (p + q + 8) * eps
    # sum of the terms' magnitudes, bounded per piece by products of per-piece maxima (cheap, from above)
    m00, m10, m01, m20, m11, m02, w_max = mx  # |G| and |W| share the maxima (conservative)
    mags = np.stack(
        [
            (m00 * m00 * m20 + 2.0 * m00 * m10 * m10 + (2.0 * m10 * m10 + m00 * m20) * m00) * amp,
            (m00 * m00 * m11 + m00 * m01 * m10 + m00 * m10 * m01 + (2.0 * m10 * m01 + m00 * m11) * m00) * amp,
            (m00 * m00 * m02 + 2.0 * m00 * m01 * m01 + (2.0 * m01 * m01 + m00 * m02) * m00) * amp,
        ]
    )
    bounds = np.empty((n_p, k, k, 3))
    # N / D is a convex combination of the ratios of coefficients (D's coefficients are positive)
    if not kernels.rational_bound_finish(sub, mags, w_max**3 * amp, k, bounds):  # pragma: no cover - extreme rounding
        raise InvalidInput("weights too close to zero to bound the mesh", code="bad_weights", field=("weights",))
    return _finish(bounds, k, per_subcell)


def _finish(c: np.ndarray, k: int, per_subcell: bool) -> np.ndarray:
    """(N, k, k, 3) sub-cell bounds in piece parameters -> the piece maxima, or sub-cell parameters."""
    c = c * (1.0 + _REL_MARGIN)
    return c / float(k * k) if per_subcell else c.max(axis=(1, 2))


# ============================================================ grid sizing
#: candidate k_u (k_v) per piece, as multiples of the smallest feasible count (``grid_counts``).
_GRID_FACTORS = np.array([1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.65, 1.8, 2.0, 2.3, 2.7, 3.2, 4.0])


def grid_counts(constants: np.ndarray, deflection: float) -> np.ndarray:
    """Per piece (k_u, k_v) with the fewest cells among the candidates and the chord bound <= ``deflection``.

    Candidates: k_u from the smallest feasible count times ``_GRID_FACTORS`` (and the next three
    counts), each with its smallest k_v (a root of the bound's quadratic), and the same with u and v
    swapped; k_v is then stepped up until the bound holds in floating point.

    Args:
        constants: (N, 3) second-derivative bounds (``chord_constants``).
        deflection: the target bound.

    Returns:
        (N, 2) float counts (integers; floats so that huge values do not overflow before the budget check).
    """
    m = _kernels.c64(constants)
    out = np.empty((m.shape[0], 2))
    kernels.grid_counts(m, float(deflection), _GRID_FACTORS, out)
    return out


def _check_budget(n_triangles: float, max_triangles: int | None, qualifier: str = "") -> None:
    """Refuse a mesh of more than ``max_triangles`` triangles (None: no limit)."""
    if max_triangles is not None and n_triangles > max_triangles:
        raise InvalidInput(
            f"the mesh would have {qualifier}{n_triangles:.10g} triangles, over the budget of {max_triangles};"
            " use a larger linear_deflection",
            code="triangle_budget",
            field=_FIELD,
        )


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
    fine, counts, consts = _plan_pieces(pieces, [target] * len(pieces))
    return fine, counts, consts, size


def _subcell_count(pc: Pieces) -> int:
    """Sub-cells per direction of each piece on which its bounds are taken (more when the patch has few pieces)."""
    a, b = pc.nets.shape[:2]
    return 8 if a * b * 64 <= SUBCELL_BUDGET else 4 if a * b * 16 <= SUBCELL_BUDGET else SUBCELLS


def _batched_constants(pieces: Sequence[Pieces]) -> list[np.ndarray | InvalidInput]:
    """``chord_constants(per_subcell=True)`` of every patch's pieces, one call per (degrees, rational,
    sub-cells) group of patches (each piece's bound is its own: the same figures as one call per patch);
    a group whose call fails is retried per patch, so the failure stays with its patch."""
    out: list[np.ndarray | InvalidInput] = [InvalidInput("unplanned")] * len(pieces)
    groups: dict[tuple[int, int, bool, int], list[int]] = {}
    for i, pc in enumerate(pieces):
        groups.setdefault((pc.nets.shape[2], pc.nets.shape[3], pc.rational, _subcell_count(pc)), []).append(i)
    for (_, _, rational, kc), ids in groups.items():
        nets = [pieces[i].nets.reshape(-1, *pieces[i].nets.shape[2:]) for i in ids]
        try:
            c = chord_constants(np.concatenate(nets), rational, kc, per_subcell=True)
        except InvalidInput as exc:
            if len(ids) == 1:
                out[ids[0]] = exc
                continue
            for i, got in zip(ids, _batched_constants([pieces[i] for i in ids]), strict=True):
                out[i] = got
            continue
        at = 0
        for i, n in zip(ids, [x.shape[0] for x in nets], strict=True):
            out[i] = c[at : at + n]
            at += n
    return out


def _plan_pieces(
    pieces: Sequence[Pieces], targets: Sequence[float]
) -> tuple[list[Pieces], list[np.ndarray], list[np.ndarray]]:
    """Per patch its fine pieces, their grid counts and constants at its target (``_plan``).

    Raises:
        InvalidInput: ``bad_weights`` (a rational patch's weights too close to zero to bound it).
    """
    consts, fine, counts = [], [], []
    for pc, target, c in zip(pieces, targets, _batched_constants(pieces), strict=True):
        if isinstance(c, InvalidInput):
            raise c
        f, cnt, ck = _split_patch(pc, c, _subcell_count(pc), target)
        fine.append(f)
        counts.append(cnt)
        consts.append(ck)
    return fine, counts, consts


def plan_each(
    patches: Sequence[BSplineSurface], deflection: float
) -> list[tuple[Pieces, np.ndarray, np.ndarray] | str]:
    """``_plan([patch], deflection)`` of every patch at once: its (fine pieces, grid counts, constants), each
    patch with its own size's allowances, or the reason it cannot be planned. The derivative bounds are
    taken per (degrees, rational) group of patches in one call."""
    pieces = [bezier_pieces(s) for s in patches]
    out: list[tuple[Pieces, np.ndarray, np.ndarray] | str] = []
    for pc, c in zip(pieces, _batched_constants(pieces), strict=True):
        size = _model_size([pc])
        target = (deflection - _ABS_MARGIN * size - WELD_TOLERANCE * size * math.sqrt(3.0)) * (1.0 - 1e-11)
        if target <= 0.0:
            out.append(
                f"linear_deflection {deflection:g} is below what floating point can certify for a model of size"
                f" {size:.3g}"
            )
        elif isinstance(c, InvalidInput):
            out.append(str(c))
        else:
            out.append(_split_patch(pc, c, _subcell_count(pc), target))
    return out


def _split_patch(pc: Pieces, c: np.ndarray, kc: int, target: float) -> tuple[Pieces, np.ndarray, np.ndarray]:
    """A patch's pieces cut into the k x k sub-pieces (k a divisor of ``kc``) with the fewest triangles at
    ``target``, from the pieces' per-sub-cell bounds ``c``; (fine pieces, counts, constants)."""
    a, b = pc.nets.shape[:2]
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
    return Pieces(nets, ub, vb, pc.rational), cnt, ck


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


# ============================================================ the mesher
def mesh_patches(
    patches: Sequence[BSplineSurface],
    linear_deflection: float,
    *,
    max_triangles: int | None = DEFAULT_MAX_TRIANGLES,
) -> Trimesh:
    """Triangulate B-spline patches with a certified chord bound (see the module docstring).

    Args:
        patches: the conversion's patches (rational or not, periodic or not).
        linear_deflection: the guaranteed maximum deviation, model units (> 0).
        max_triangles: refuse when the mesh would have more triangles: first from the grid counts
            alone (before anything is allocated), then from the exact count (before evaluation).
            None lifts the limit.

    Returns:
        The mesh (``meshing.mesh.make_mesh``): ``faces`` counter-clockwise along du x dv; ``vertex_normals``
        the unit surface normals du x dv / |du x dv| at the vertices (where the parametrization is
        degenerate, at poles, the limit of du x dv from inside the patch, or where that vanishes too
        the area-weighted normals of the vertex's triangles); ``visual.uv`` each
        vertex's parameters on its patch (a welded vertex keeps one patch's). ``metadata``: ``mesher``
        ``"native"``; ``bound`` (<= ``linear_deflection``), the certified deviation: every mesh point
        lies within it of the surface point with the same parameters (hence of the surface), and every
        surface point within it of the mesh; ``linear_deflection``; ``pieces``, the Bézier pieces meshed;
        ``face_index`` (m,), the patch of each triangle; ``corner_uv`` (m, 3, 2), the patch parameters
        of each triangle's corners (exact on seams, where a welded vertex has two parameter pairs): a
        triangle's point with barycentric weights λ is certified against the surface at
        ``Σ λ_i corner_uv[i]`` on patch ``face_index``.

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
    _check_budget(sum(float((2.0 * k[:, 0] * k[:, 1]).sum()) for k in counts), max_triangles, "at least ")
    # ---------------------------------------------------------------- numbering
    pts: list[_Patch] = []
    n_piece = n_corner = n_uedge = 0
    for i, pc in enumerate(pieces):
        na, nb = pc.nets.shape[:2]
        pts.append(
            _Patch(
                i,
                _kernels.c64(pc.nets.reshape(na * nb, *pc.nets.shape[2:])),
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
    ku, kv = np.ascontiguousarray(k[:, 0]), np.ascontiguousarray(k[:, 1])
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

    # ---------------------------------------------------------------- boundary triangles: ring or chains
    ccount = np.maximum(ku - 2, 0) * np.maximum(kv - 2, 0)
    loop_len = ekmax[side_edge].sum(axis=1)
    room = int((loop_len + 2 * (ku + kv) + 2).sum() + 2 * ccount.sum())
    tris = np.empty((room, 3), dtype=np.int64)
    tri_piece = np.empty(room, dtype=np.int64)
    n_ring = kernels.mesh_triangles(
        ku,
        kv,
        _kernels.c64(side_edge, np.int64),
        ekmax,
        e_lo,
        e_hi,
        esoff,
        n_corner,
        base_interior,
        ioff,
        tris,
        tri_piece,
    )
    _check_budget(n_ring + 2 * int(ccount.sum()), max_triangles)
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
        pxyz = np.empty((sel.size, 3))
        pnrm = np.empty((sel.size, 4))
        kernels.bezier_points(pt.nets, local, s_, t_, pxyz, pnrm)
        xyz[sel] = pxyz
        # a vanishing partial (a pole) makes the normal undefined: flagged by an infinite scale
        nrm[sel], nscale[sel] = pnrm[:, :3], pnrm[:, 3]
        a_, b_ = local // pt.nb, local % pt.nb
        u0, u1 = pt.ub[a_], pt.ub[a_ + 1]
        v0, v1 = pt.vb[b_], pt.vb[b_ + 1]
        uv[sel, 0] = np.where(s_ == 1.0, u1, u0 + (u1 - u0) * s_)
        uv[sel, 1] = np.where(t_ == 1.0, v1, v0 + (v1 - v0) * t_)
    # ---------------------------------------------------------------- triangles
    # inner cells: split along the shorter diagonal (BL-TR or BR-TL)
    n_tris = kernels.cell_triangles(ku, kv, base_interior, ioff, xyz, tris, tri_piece, n_ring)
    tris, tri_piece = tris[:n_tris], tri_piece[:n_tris]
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
    # and, after the weld, the face normals: welded duplicates and collapsed edges leave triangles of
    # (near) zero area, which are dropped
    corner_uv = np.empty((n_tris, 3, 2))
    fn = np.empty((n_tris, 3))
    ok = np.empty(n_tris, dtype=np.bool_)
    worst = kernels.triangle_pass(
        tris,
        tri_piece,
        uv,
        piece_box,
        _kernels.c64(np.concatenate(consts)),
        remap,
        xyz,
        (1e-13 * size) ** 4,
        corner_uv,
        fn,
        ok,
    )
    bound = worst * (1.0 + 1e-12) + _ABS_MARGIN * size + weld_tol * math.sqrt(3.0)
    if not ok.all():
        tris, tri_piece, fn, corner_uv = tris[ok], tri_piece[ok], fn[ok], corner_uv[ok]
    used = np.zeros(n_vert, dtype=bool)
    used[tris.ravel()] = True
    if not used.all():
        new_index = np.cumsum(used) - 1
        tris = new_index[tris]
        xyz, uv = xyz[used], uv[used]
        nrm, nscale = nrm[used], nscale[used]
        v_patch = v_patch[used]
    ln = np.linalg.norm(nrm, axis=1)
    bad = ~(ln > 1e-8 * nscale)
    if bad.any():  # degenerate parametrization (poles): the limit normal, else the area-weighted triangles'
        acc = np.zeros_like(nrm)
        for c in range(3):
            for corner in range(3):
                acc[:, c] += np.bincount(tris[:, corner], weights=fn[:, c], minlength=xyz.shape[0])
        at = np.flatnonzero(bad)
        for k in np.unique(v_patch[at]):
            sel = at[v_patch[at] == k]
            nrm[sel] = _pole_normals(patches[int(k)], uv[sel], acc[sel])
    ln = np.linalg.norm(nrm, axis=1)
    vnormals = nrm / np.where(ln > 0, ln, 1.0)[:, None]
    return make_mesh(
        xyz,
        tris,
        vnormals,
        uv,
        mesher="native",
        bound=float(bound),
        linear_deflection=d,
        pieces=int(n_piece),
        face_index=pp[tri_piece].astype(np.int64),
        corner_uv=corner_uv,
    )


def _pole_normals(s: BSplineSurface, uv: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """Normals at points of a domain edge where du x dv vanishes: the limit of du x dv from inside.

    Where dv = 0 along an edge u = u0 (a pole row), dv ~ (u - u0) duv, so du x dv tends to the direction of
    ±du x duv (+ when u0 is the domain's lower end); where du = 0 along v = v0, to ±duv x dv. A point where
    that limit vanishes too, or leaves the side of ``fallback`` (the triangles' area-weighted normal) by
    more than 60°, keeps ``fallback``.
    """
    d = s.derivatives(np.ascontiguousarray(uv[:, 0]), np.ascontiguousarray(uv[:, 1]), 2)
    su, sv, suv = d[:, 1, 0], d[:, 0, 1], d[:, 1, 1]
    (u0, u1), (v0, v1) = s.domain()
    side_u = np.where(np.abs(uv[:, 0] - u1) < np.abs(uv[:, 0] - u0), -1.0, 1.0)[:, None]
    side_v = np.where(np.abs(uv[:, 1] - v1) < np.abs(uv[:, 1] - v0), -1.0, 1.0)[:, None]
    dv_gone = (np.linalg.norm(sv, axis=1) <= np.linalg.norm(su, axis=1))[:, None]
    lim = np.where(dv_gone, side_u * np.cross(su, suv), side_v * np.cross(suv, sv))
    ln = np.linalg.norm(lim, axis=1)
    lf = np.linalg.norm(fallback, axis=1)
    scale = np.linalg.norm(su, axis=1) * np.linalg.norm(suv, axis=1) + np.linalg.norm(sv, axis=1) * np.linalg.norm(
        suv, axis=1
    )
    agree = np.einsum("ij,ij->i", lim, fallback) > 0.5 * ln * lf
    use = (ln > 1e-8 * scale) & agree
    return np.where(use[:, None], lim / np.where(ln > 0, ln, 1.0)[:, None], fallback)


def warm_up() -> None:
    """Compile (or load from the cache) the mesher's kernels: a tiny rational and a tiny polynomial patch."""
    poles = np.zeros((3, 3, 3))
    poles[..., 0], poles[..., 1] = np.meshgrid(np.arange(3.0), np.arange(3.0), indexing="ij")
    poles[1, 1, 2] = 1.0
    w = np.ones((3, 3))
    w[1, 1] = 2.0
    for weights in (w, None):
        knots, mults = np.array([0.0, 1.0]), np.array([3, 3])
        s = BSplineSurface(2, 2, knots, mults, knots, mults, poles, weights)
        for d in (0.3, 0.01):  # strips and rings
            mesh_patches([s], d)
