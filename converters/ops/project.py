"""Global closest points on a surface of any kind: branch and bound on the exact Bézier pieces, then Newton.

For a construction whose exact conversion maps each patch affinely (every tensor kind but the curved-knot
one), the search runs on the exact Bézier pieces of the conversion (Piegl & Tiller A5.6):

1. a cell hierarchy, built once per surface: each piece is cut into ``n0 x n0`` cells, and every level halves
   each cell in both directions (``LEVELS`` levels). A cell's net is the blossom of its piece's net at the
   cell's corners; with positive weights the cell's surface lies in the convex hull of its Euclidean poles,
   so inside the axis-aligned bounding box of its net;
2. for a query point p, the distance to the box bounds the cell from below, and the distance to the surface
   at the cells' centres bounds the minimum from above. Level by level, the cells whose lower bound exceeds
   the best upper bound are dropped and the others are split (vectorised over (point, cell) pairs);
3. from the surviving leaves of each point whose centre is no farther than their 8 neighbours' (one start
   per basin of the distance, at most ``STARTS``, nearest first), projected Newton on
   ½|S - p|² (exact second derivatives, Gauss-Newton where the Hessian is not positive definite, steps
   halved until the distance decreases), clamped to the patch's domain, so that minima on the boundary
   count; then the same, clamped to the leaf, from every other surviving leaf whose lower bound is below
   that distance by more than ``TOLERANCE`` (at most ``SECOND``); the smallest distance found, polished by
   Newton free in its patch's domain, is the answer.

The leaf holding the global minimiser always survives step 2; a Newton start descends, so the answer is
never farther than the best leaf centre. Kinds without such a conversion (triangular, curved-knot,
approximate conversions) are searched from a dense grid of their own parameters (``method == "sampled"``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core.bspline import BSplineSurface
from ..core.operations import extract_bezier
from ..core.surface import Conversion, Surface
from ..core.validate import check_points

__all__ = [
    "Projection",
    "Hierarchy",
    "project",
    "hierarchy_of",
    "LEVELS",
    "TOP_CELLS",
    "STARTS",
    "SECOND",
    "TOLERANCE",
    "NEWTON_STEPS",
    "BACKTRACK",
]

#: cells aimed at on the top level over the whole surface.
TOP_CELLS = 64
#: subdivision levels below the top (each multiplies the cells by 4).
LEVELS = 3
#: Newton starts per point at most (the surviving leaves that are discrete local minima, nearest first).
STARTS = 8
#: second-round Newton starts per point at most (surviving leaves whose bound is below the first round's).
SECOND = 1 << 20
#: relative improvement below which a leaf is not searched in the second round.
TOLERANCE = 1e-10
#: Newton iterations per start.
NEWTON_STEPS = 16
#: halvings of a Newton step that does not decrease the distance (then as many of the gradient step).
BACKTRACK = 8
#: Gauss-Newton iterations of the dense-grid search (kinds without an affine exact conversion).
SAMPLED_STEPS = 80
#: (point, cell) pairs per block of the bound computations.
PAIR_BLOCK = 1 << 21
#: points per block.
CHUNK = 4096


@dataclass(frozen=True)
class Projection:
    """Foot points: ``params`` (k, 2) in the construction's parameters, ``points`` (k, 3), ``distances`` (k,),
    and ``method``: "bezier_bounds" (branch and bound on the hull boxes) or "sampled"."""

    params: np.ndarray
    points: np.ndarray
    distances: np.ndarray
    method: str

    def to_dict(self) -> dict[str, Any]:
        return {"params": self.params, "points": self.points, "distances": self.distances, "method": self.method}


@dataclass(frozen=True)
class Level:
    """One level of cells, ordered (piece, a, b) with ``n x n`` cells per piece: ``lo``, ``hi`` (L, 3) the
    bounding box of each cell's Euclidean net, ``sample`` (L, 3) the surface at the cell's centre
    ``sample_st`` (L, 2) and ``rect`` (L, 4) = (s0, s1, t0, t1) its rectangle, in the patch's parameters."""

    n: int
    lo: np.ndarray
    hi: np.ndarray
    sample: np.ndarray
    sample_st: np.ndarray
    rect: np.ndarray


@dataclass(frozen=True)
class Hierarchy:
    """The cell levels of every Bézier piece; ``piece_patch`` (P,) the conversion patch of each piece."""

    levels: tuple[Level, ...]
    piece_patch: np.ndarray


def _sub_matrices(p: int, n: int) -> np.ndarray:
    """(n, p+1, p+1): block k maps a Bézier net on [0, 1] to its net on [k/n, (k+1)/n] (the blossoms at
    (a^{p-i}, b^i), by de Casteljau on the identity net)."""
    out = np.empty((n, p + 1, p + 1))
    for k in range(n):
        a, b = k / n, (k + 1) / n
        for i in range(p + 1):
            pts = np.eye(p + 1)
            for t in [a] * (p - i) + [b] * i:
                pts = (1.0 - t) * pts[:-1] + t * pts[1:]
            out[k, i] = pts[0]
    return out


def hierarchy_of(patches: tuple[BSplineSurface, ...]) -> Hierarchy:
    """The cell hierarchy of every patch's Bézier pieces (see the module's docstring)."""
    pieces: list[tuple[int, BSplineSurface]] = []
    for k, patch in enumerate(patches):
        for row in extract_bezier(patch):
            pieces.extend((k, piece) for piece in row)
    n0 = max(1, int(np.ceil(np.sqrt(TOP_CELLS / len(pieces)))))
    levels: list[Level] = []
    for level in range(LEVELS + 1):
        n = n0 << level
        lo, hi, st, rect = [], [], [], []
        for _, piece in pieces:
            h = piece.homogeneous()
            sub = np.einsum(
                "aip,bjq,pqd->abijd",
                _sub_matrices(piece.u_degree, n),
                _sub_matrices(piece.v_degree, n),
                h,
                optimize=True,
            )
            e = sub[..., :3] / sub[..., 3:]
            lo.append(e.min(axis=(2, 3)).reshape(-1, 3))
            hi.append(e.max(axis=(2, 3)).reshape(-1, 3))
            (s0, s1), (t0, t1) = piece.domain()
            cs = s0 + (np.arange(n) + 0.5) * (s1 - s0) / n
            ct = t0 + (np.arange(n) + 0.5) * (t1 - t0) / n
            ss, tt = np.meshgrid(cs, ct, indexing="ij")
            st.append(np.stack([ss.ravel(), tt.ravel()], axis=1))
            hs, ht = 0.5 * (s1 - s0) / n, 0.5 * (t1 - t0) / n
            rect.append(np.stack([ss.ravel() - hs, ss.ravel() + hs, tt.ravel() - ht, tt.ravel() + ht], axis=1))
        sample_st = np.concatenate(st)
        sample = np.empty((sample_st.shape[0], 3))
        for i, (k, _) in enumerate(pieces):
            sel = slice(i * n * n, (i + 1) * n * n)
            sample[sel] = patches[k].evaluate(sample_st[sel, 0], sample_st[sel, 1], 0)["points"]
        levels.append(Level(n, np.concatenate(lo), np.concatenate(hi), sample, sample_st, np.concatenate(rect)))
    return Hierarchy(tuple(levels), np.array([k for k, _ in pieces], dtype=np.int64))


def _box_distance(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """|p - box| for pairs: p, lo, hi (m, 3)."""
    return np.linalg.norm(np.maximum(np.maximum(lo - p, p - hi), 0.0), axis=1)


def _bound(h: Hierarchy, pts: np.ndarray, slack: float) -> tuple[np.ndarray, np.ndarray]:
    """The surviving leaf pairs (point index, leaf index) after branch and bound over the levels."""
    top = h.levels[0]
    # the top level for every point at once, then the survivors' children as (point, cell) pairs
    gap = np.maximum(np.maximum(top.lo[None] - pts[:, None], pts[:, None] - top.hi[None]), 0.0)
    lower = np.sqrt(np.einsum("ijk,ijk->ij", gap, gap))
    upper = np.sqrt(((top.sample[None] - pts[:, None]) ** 2).sum(axis=-1)).min(axis=1)
    gi, ci = np.nonzero(lower <= upper[:, None] + slack)
    for depth, level in enumerate(h.levels):
        if depth > 0:
            lower = np.empty(gi.size)
            upper_pair = np.empty(gi.size)
            for b0 in range(0, gi.size, PAIR_BLOCK):
                g, c = gi[b0 : b0 + PAIR_BLOCK], ci[b0 : b0 + PAIR_BLOCK]
                p = pts[g]
                lower[b0 : b0 + PAIR_BLOCK] = _box_distance(p, level.lo[c], level.hi[c])
                upper_pair[b0 : b0 + PAIR_BLOCK] = np.linalg.norm(level.sample[c] - p, axis=1)
            np.minimum.at(upper, gi, upper_pair)  # the upper bound only shrinks, level by level
            keep = lower <= upper[gi] + slack
            gi, ci = gi[keep], ci[keep]
        if depth + 1 < len(h.levels):  # the four children of (piece, a, b) on the next level
            n = level.n
            piece, rest = np.divmod(ci, n * n)
            a, b = np.divmod(rest, n)
            m = 2 * n
            kids = [piece * m * m + (2 * a + i) * m + (2 * b + j) for i in (0, 1) for j in (0, 1)]
            ci = np.stack(kids, axis=1).ravel()
            gi = np.repeat(gi, 4)
    return gi, ci


def _newton_step(
    patch: BSplineSurface, p: np.ndarray, st: np.ndarray, box: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """One projected Newton step of ½|S - p|² from ``st`` within ``box`` (s0, s1, t0, t1); returns
    (Newton point, projected gradient point, S(st), |S(st) - p|)."""
    r = patch.evaluate(st[:, 0], st[:, 1], 2)
    diff = r["points"] - p
    su, sv = r["du"], r["dv"]
    gu, gv = np.einsum("ij,ij->i", diff, su), np.einsum("ij,ij->i", diff, sv)
    e, f, g = np.einsum("ij,ij->i", su, su), np.einsum("ij,ij->i", su, sv), np.einsum("ij,ij->i", sv, sv)
    huu = e + np.einsum("ij,ij->i", diff, r["duu"])
    huv = f + np.einsum("ij,ij->i", diff, r["duv"])
    hvv = g + np.einsum("ij,ij->i", diff, r["dvv"])
    det = huu * hvv - huv * huv
    indefinite = (det <= 1e-12 * np.maximum(e * g, 1e-300)) | (huu <= 0) | (hvv <= 0)
    huu, huv, hvv = np.where(indefinite, e, huu), np.where(indefinite, f, huv), np.where(indefinite, g, hvv)
    det = np.maximum(huu * hvv - huv * huv, 1e-300)
    du = (hvv * gu - huv * gv) / det
    dv = (huu * gv - huv * gu) / det
    # active bounds: a coordinate at its bound with the gradient pushing out stays, the other moves alone
    at_u = ((st[:, 0] <= box[:, 0]) & (gu > 0)) | ((st[:, 0] >= box[:, 1]) & (gu < 0))
    at_v = ((st[:, 1] <= box[:, 2]) & (gv > 0)) | ((st[:, 1] >= box[:, 3]) & (gv < 0))
    du = np.where(at_u, 0.0, np.where(at_v, gu / np.maximum(huu, 1e-300), du))
    dv = np.where(at_v, 0.0, np.where(at_u, gv / np.maximum(hvv, 1e-300), dv))
    nxt = np.stack([np.clip(st[:, 0] - du, box[:, 0], box[:, 1]), np.clip(st[:, 1] - dv, box[:, 2], box[:, 3])], axis=1)
    # the projected gradient step (diagonally scaled): a descent direction where the clamped Newton one is not
    grad = np.stack(
        [
            np.clip(st[:, 0] - gu / np.maximum(e, 1e-300), box[:, 0], box[:, 1]),
            np.clip(st[:, 1] - gv / np.maximum(g, 1e-300), box[:, 2], box[:, 3]),
        ],
        axis=1,
    )
    return nxt, grad, r["points"], np.linalg.norm(diff, axis=1)


def _newton(
    patches: tuple[BSplineSurface, ...],
    pts: np.ndarray,
    patch_of: np.ndarray,
    st: np.ndarray,
    boxes: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Projected Newton for pairs (query point ``pts`` (m, 3), patch, start ``st``), clamped to the patch's
    domain (or to ``boxes`` (m, 4)); returns the best (st, foot, distance) met by each pair (never above the start)."""
    m = pts.shape[0]
    if boxes is None:
        boxes = np.array([[*p.domain()[0], *p.domain()[1]] for p in patches])[patch_of]
    st = st.copy()
    dist, foot = np.empty(m), np.empty((m, 3))
    live = np.arange(m)  # pairs still moving
    for it in range(NEWTON_STEPS):
        cur = st[live]
        nxt, grad = np.empty_like(cur), np.empty_like(cur)
        f, d = np.empty((live.size, 3)), np.empty(live.size)
        for pk in np.unique(patch_of[live]):
            sel = np.flatnonzero(patch_of[live] == pk)
            idx = live[sel]
            nxt[sel], grad[sel], f[sel], d[sel] = _newton_step(patches[int(pk)], pts[idx], cur[sel], boxes[idx])
        if it == 0:
            dist[live], foot[live] = d, f
        # backtracking: the step (inside the box: the segment to the clamped Newton point) is halved until
        # the distance decreases; a pair whose step cannot decrease it has converged
        todo = np.arange(live.size)
        accepted = np.zeros(live.size, dtype=bool)
        for trial in range(2 * BACKTRACK):
            if trial == BACKTRACK:  # the clamped Newton segment does not descend: the gradient one does
                nxt[todo] = grad[todo]
            tp, tf, td = nxt[todo], np.empty((todo.size, 3)), np.empty(todo.size)
            for pk in np.unique(patch_of[live[todo]]):
                sel = np.flatnonzero(patch_of[live[todo]] == pk)
                tf[sel] = patches[int(pk)].evaluate(tp[sel, 0], tp[sel, 1], 0)["points"]
            td = np.linalg.norm(tf - pts[live[todo]], axis=1)
            ok = td < dist[live[todo]]
            w = live[todo[ok]]
            st[w], dist[w], foot[w] = tp[ok], td[ok], tf[ok]
            accepted[todo[ok]] = True
            todo = todo[~ok]
            if todo.size == 0:
                break
            nxt[todo] = 0.5 * (nxt[todo] + cur[todo])
        moved = np.abs(st[live] - cur).max(axis=1)
        live = live[accepted & (moved > 1e-15 * np.maximum(1.0, np.abs(cur).max(axis=1)))]
        if live.size == 0:
            break
    best_st, best_foot, best_d = st, foot, dist
    return best_st, best_foot, best_d


def _first(gi: np.ndarray, ci: np.ndarray, key: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``count`` pairs of smallest ``key`` per point (pairs (point ``gi``, leaf ``ci``))."""
    order = np.lexsort((key, gi))
    gi, ci = gi[order], ci[order]
    rank = np.arange(gi.size) - np.searchsorted(gi, gi)
    take = rank < count
    return gi[take], ci[take]


def _search(h: Hierarchy, patches: tuple[BSplineSurface, ...], pts: np.ndarray, size: float) -> tuple[np.ndarray, ...]:
    """(patch, st, foot, distance) per point: branch and bound, then Newton from the best leaves."""
    k = pts.shape[0]
    leaf = h.levels[-1]
    out_patch, out_st = np.zeros(k, dtype=np.int64), np.zeros((k, 2))
    out_foot, out_d = np.zeros((k, 3)), np.zeros(k)
    slack = 1e-12 * size
    for c0 in range(0, k, CHUNK):
        q = pts[c0 : c0 + CHUNK]
        gi, ci = _bound(h, q, slack)
        d = np.linalg.norm(leaf.sample[ci] - q[gi], axis=1)
        # starts: the surviving leaves whose centre is no farther than any of their 8 neighbours' (the discrete
        # local minima of the distance: one per basin, however close the basins' minima are)
        n = leaf.n
        piece, rest = np.divmod(ci, n * n)
        a, b = np.divmod(rest, n)
        start = np.ones(ci.size, dtype=bool)
        for da in (-1, 0, 1):
            for db in (-1, 0, 1):
                na, nb = a + da, b + db
                inside = (na >= 0) & (na < n) & (nb >= 0) & (nb < n) & ((da != 0) | (db != 0))
                nbr = piece * n * n + np.clip(na, 0, n - 1) * n + np.clip(nb, 0, n - 1)
                dn = np.linalg.norm(leaf.sample[nbr] - q[gi], axis=1)
                start &= ~inside | (d <= dn)
        lower = _box_distance(q[gi], leaf.lo[ci], leaf.hi[ci])
        first_gi, first_ci = _first(gi[start], ci[start], d[start], STARTS)
        patch_of = h.piece_patch[first_ci // (n * n)]
        st, foot, dist = _newton(patches, q[first_gi], patch_of, leaf.sample_st[first_ci])
        best = np.full(q.shape[0], np.inf)
        np.minimum.at(best, first_gi, dist)
        # second round: every other surviving leaf whose lower bound is below that minimum by more than the
        # tolerance might hold a smaller one (nearest lower bound first, at most SECOND per point)
        more = lower < best[gi] * (1.0 - TOLERANCE) - slack
        more_gi, more_ci = _first(gi[more], ci[more], lower[more], SECOND)
        more_patch = h.piece_patch[more_ci // (n * n)]
        st2, foot2, dist2 = _newton(patches, q[more_gi], more_patch, leaf.sample_st[more_ci], leaf.rect[more_ci])
        gi = np.concatenate([first_gi, more_gi])
        patch_of = np.concatenate([patch_of, more_patch])
        st, foot, dist = np.concatenate([st, st2]), np.concatenate([foot, foot2]), np.concatenate([dist, dist2])
        order = np.lexsort((dist, gi))
        head = order[np.r_[True, gi[order][1:] != gi[order][:-1]]]
        # polish: the best foot per point, free in its patch's domain (a foot clamped to a leaf's edge moves on)
        gh, ph = gi[head], patch_of[head]
        sh, fh, dh = _newton(patches, q[gh], ph, st[head])
        better = dh < dist[head]
        st[head[better]], foot[head[better]], dist[head[better]] = sh[better], fh[better], dh[better]
        rows = gh + c0
        out_patch[rows], out_st[rows], out_foot[rows], out_d[rows] = patch_of[head], st[head], foot[head], dist[head]
    return out_patch, out_st, out_foot, out_d


def _inverse_affine(surface: Surface, conv: Conversion) -> list[np.ndarray] | None:
    """Per patch the (3, 2) matrix ``[s, t, 1] @ M = [u, v]`` inverting an affine per-patch map, or None."""
    (u0, u1), (v0, v1) = surface.domain()
    uu, vv = surface.samples(9)
    idx, s, t = (np.asarray(a, dtype=np.float64) for a in conv.param_map(uu, vv))
    out: list[np.ndarray] = []
    tol = 1e-9 * max(u1 - u0, v1 - v0, 1.0)
    for k in range(len(conv.patches)):
        sel = idx == k
        if sel.sum() < 3:
            return None
        a = np.stack([s[sel], t[sel], np.ones(int(sel.sum()))], axis=1)
        b = np.stack([uu[sel], vv[sel]], axis=1)
        m, *_ = np.linalg.lstsq(a, b, rcond=None)
        if np.abs(a @ m - b).max() > tol:
            return None
        out.append(m)
    return out


def _sampled(surface: Surface, pts: np.ndarray) -> Projection:
    """Dense search in the construction's own parameters: the 4 nearest of a 65 x 65 grid, then Newton."""
    gu, gv = surface.grid(65, 65)
    gu, gv = surface.check_params(gu, gv, clamp=True)
    grid_pts = surface.evaluate(gu, gv, 0)["points"]
    gn = np.einsum("ij,ij->i", grid_pts, grid_pts)
    starts = []
    for c0 in range(0, pts.shape[0], CHUNK):
        q = pts[c0 : c0 + CHUNK]
        d2 = np.einsum("ij,ij->i", q, q)[:, None] - 2.0 * (q @ grid_pts.T) + gn[None, :]
        starts.append(np.argpartition(d2, 3, axis=1)[:, :4])
    idx = np.concatenate(starts)
    gi = np.repeat(np.arange(pts.shape[0]), 4)
    u, v = gu[idx.ravel()], gv[idx.ravel()]
    best_d = np.full(pts.shape[0], np.inf)
    best = np.zeros((pts.shape[0], 2))
    for _ in range(SAMPLED_STEPS):
        r = surface.evaluate(u, v, 2)
        diff = r["points"] - pts[gi]
        d = np.linalg.norm(diff, axis=1)
        better = d < best_d[gi]
        np.minimum.at(best_d, gi, d)
        hit = better & (d == best_d[gi])
        best[gi[hit]] = np.stack([u[hit], v[hit]], axis=1)
        gu_, gv_ = np.einsum("ij,ij->i", diff, r["du"]), np.einsum("ij,ij->i", diff, r["dv"])
        e, f, g = (np.einsum("ij,ij->i", a, b) for a, b in ((r["du"], r["du"]), (r["du"], r["dv"]), (r["dv"], r["dv"])))
        det = np.maximum(e * g - f * f, 1e-300)
        u, v = surface.check_params(u - (g * gu_ - f * gv_) / det, v - (e * gv_ - f * gu_) / det, clamp=True)
    foot = surface.evaluate(best[:, 0], best[:, 1], 0)["points"]
    return Projection(best, foot, np.linalg.norm(foot - pts, axis=1), "sampled")


def project(surface: Surface, points: Any, hierarchy: Hierarchy | None = None) -> Projection:
    """Closest points on ``surface`` to each of ``points`` (k, 3): the global minimum of the distance over the
    whole parameter domain, boundaries included (the search is described in the module's docstring).

    Args:
        surface: any construction.
        points: (k, 3) finite query points.
        hierarchy: a precomputed ``hierarchy_of(conversion patches)`` for repeated queries on one surface.

    Raises:
        InvalidInput: ``bad_shape``, ``ragged_array``, ``not_finite`` or ``coordinate_too_large`` naming
            ``points`` (``validate.check_points``).
    """
    if isinstance(points, np.ndarray) and points.ndim == 2 and points.shape[0] == 0:
        return Projection(np.zeros((0, 2)), np.zeros((0, 3)), np.zeros(0), "bezier_bounds")
    # [x, y, z] each, finite, within the coordinate limit (ragged lists and 1e140 refused, naming the point)
    pts = check_points(points, ("points",), ndim=1)
    if pts.shape[0] == 0:
        return Projection(np.zeros((0, 2)), np.zeros((0, 3)), np.zeros(0), "bezier_bounds")
    conv = surface.to_bspline() if surface.tensor_domain else None
    inverse = None
    if conv is not None and conv.exact and conv.jacobian is None and conv.inverse_jacobian is None:
        inverse = _inverse_affine(surface, conv)
    if conv is None or inverse is None:
        return _sampled(surface, pts)
    h = hierarchy if hierarchy is not None else hierarchy_of(conv.patches)
    patch, st, foot, dist = _search(h, conv.patches, pts, surface.size())
    uv = np.empty((pts.shape[0], 2))
    for k in np.unique(patch):
        sel = patch == k
        uv[sel] = np.c_[st[sel], np.ones(int(sel.sum()))] @ inverse[int(k)]
    u, v = surface.check_params(uv[:, 0], uv[:, 1], clamp=True)
    return Projection(np.stack([u, v], axis=1), foot, dist, "bezier_bounds")
