"""Deviation between a definition (a surface or a model) and an artifact (trimmed faces or a triangle mesh).

Both directions are distances from points to a target:

- artifact -> definition: the artifact's points (a B-rep artifact's faces sampled on a grid of their own
  parameters inside their loops, plus points on the loops; a mesh's vertices and triangle centroids) projected
  globally onto the definition (``TrimmedFaces.closest``);
- definition -> artifact: the definition sampled the same way (``sample_faces``), each sample's distance to
  the artifact: to its trimmed faces (``TrimmedFaces.closest``) or to its triangles (``TriangleMesh.closest``).

Distance to a trimmed face (``TrimmedFaces.closest``): the global foot on the face's untrimmed surface
(``converters.ops.project.project``, branch and bound on the exact Bézier pieces); when the foot lies inside
the face's loops that is the distance; otherwise the distance to the face's boundary, a polyline through the
loops mapped onto the surface (its measured chord error is reported as ``boundary_chord``). Each point visits
the faces by the distance to the bounding box of their control points (a lower bound of every distance to the
face), nearest first, and stops at the first box no nearer than its best distance so far; each face's search
structure is built once per surface object (``project.prepared``).

Distance to a triangle mesh (``TriangleMesh.closest``): exact point-to-triangle distances (Ericson's
closest-point regions), the triangles grouped in clusters of ``CLUSTER`` along a Morton order, clusters pruned
by their bounding boxes against the best distance found so far.

The distances are numpy alone; the artifact is read by the importer (``read_artifact``: B-rep files, OCCT loaded
on first use) or by the mesh module (``read_mesh``: trimesh's readers).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass
from dataclasses import field as dataclass_field
from typing import Any

import numpy as np

from ..core.errors import InvalidInput
from ..core.model import Face, Model
from ..core.surface import Surface
from .project import project

__all__ = [
    "BrepArtifact",
    "read_artifact",
    "CLUSTER",
    "BOUNDARY_SAMPLES",
    "TrimmedFace",
    "TrimmedFaces",
    "Closest",
    "Samples",
    "TriangleMesh",
    "Summary",
    "point_triangle",
    "faces_of_model",
    "faces_of_surface",
    "sample_faces",
    "projection_cost",
    "COST_MAPPED",
    "COST_APPROXIMATE",
    "summarize",
    "read_mesh",
]

#: triangles per cluster of ``TriangleMesh`` (the unit of its box pruning).
CLUSTER = 32
#: polyline points per knot span and degree of a loop curve (the trim test and the boundary distance).
BOUNDARY_SAMPLES = 24
#: grid values per direction of the points giving ``TrimmedFaces.closest`` its first upper bounds.
UPPER_SAMPLES = 5
#: golden-section steps refining a boundary distance along its loop curve (0.618^60: 3e-13 of the bracket).
GOLDEN_STEPS = 60
#: a foot within this x the domain's diagonal of a loop polyline is on the face.
ON_LOOP = 1e-9
#: (point, item) pairs per block of the vectorised distance computations.
PAIR_BLOCK = 1 << 20
#: a point's projection onto a face whose exact conversion is not affine (a triangular patch: the foot carried
#: back by a dense-grid search), in projections onto an affine one (measured: 0.39 ms a point against the
#: compare's 0.22 ms a point, everything included, of an exact B-spline face, bench/compare.py).
COST_MAPPED = 2
#: a point's projection onto an approximate conversion (curved knots: searched on the approximation, polished
#: on the construction's own evaluator; or the dense-grid search): measured 2.6-2.8 ms a point, 13 x 0.22 ms.
COST_APPROXIMATE = 13


# ----------------------------------------------------------------- geometry primitives
def point_triangle(p: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Closest points of triangles (a, b, c) to points ``p`` (all (k, 3), row by row): Ericson's Voronoi
    regions of the vertices, edges and face (Real-Time Collision Detection, 5.1.5). Degenerate triangles fall
    to their edges or vertices."""
    ab, ac, ap = b - a, c - a, p - a
    d1 = np.einsum("ij,ij->i", ab, ap)
    d2 = np.einsum("ij,ij->i", ac, ap)
    bp = p - b
    d3 = np.einsum("ij,ij->i", ab, bp)
    d4 = np.einsum("ij,ij->i", ac, bp)
    cp = p - c
    d5 = np.einsum("ij,ij->i", ab, cp)
    d6 = np.einsum("ij,ij->i", ac, cp)
    va = d3 * d6 - d5 * d4
    vb = d5 * d2 - d1 * d6
    vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0.0)
        w = np.where(denom != 0, vc / denom, 0.0)
        out = a + ab * v[:, None] + ac * w[:, None]  # inside the face
        # edge bc
        t_bc = np.clip((d4 - d3) / ((d4 - d3) + (d5 - d6)), 0.0, 1.0)
        e_bc = (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0)
        out = np.where(e_bc[:, None], b + (c - b) * np.nan_to_num(t_bc)[:, None], out)
        # edge ac
        t_ac = np.clip(d2 / (d2 - d6), 0.0, 1.0)
        e_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
        out = np.where(e_ac[:, None], a + ac * np.nan_to_num(t_ac)[:, None], out)
        # edge ab
        t_ab = np.clip(d1 / (d1 - d3), 0.0, 1.0)
        e_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
        out = np.where(e_ab[:, None], a + ab * np.nan_to_num(t_ab)[:, None], out)
    out = np.where(((d6 >= 0) & (d5 <= d6))[:, None], c, out)
    out = np.where(((d3 >= 0) & (d4 <= d3))[:, None], b, out)
    out = np.where(((d1 <= 0) & (d2 <= 0))[:, None], a, out)
    return np.asarray(out)


def _segment_closest(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Closest points of segments a-b to points p (row by row) and their fractions along the segments."""
    d = b - a
    dd = np.einsum("ij,ij->i", d, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(dd > 0, np.einsum("ij,ij->i", p - a, d) / dd, 0.0)
    t = np.clip(t, 0.0, 1.0)
    return a + d * t[:, None], t


def _box_distance(p: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(k, m) distances from points (k, 3) to boxes (m, 3) x 2 (0 inside)."""
    gap = np.maximum(lo[None, :, :] - p[:, None, :], 0.0) + np.maximum(p[:, None, :] - hi[None, :, :], 0.0)
    return np.sqrt(np.einsum("ijk,ijk->ij", gap, gap))


def _morton(points: np.ndarray) -> np.ndarray:
    """The indices of points (k, 3) along a Morton order of their coordinates (10 bits per axis)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    q = np.clip(((points - lo) / np.maximum(hi - lo, 1e-300) * 1023).astype(np.int64), 0, 1023)
    code = np.zeros(points.shape[0], dtype=np.int64)
    for bit in range(10):
        for axis in range(3):
            code |= ((q[:, axis] >> bit) & 1) << (3 * bit + axis)
    return np.argsort(code, kind="stable")


def _placed(points: np.ndarray, placement: np.ndarray | None) -> np.ndarray:
    return points if placement is None else points @ placement[:3, :3].T + placement[:3, 3]


def _unplaced(points: np.ndarray, placement: np.ndarray | None) -> np.ndarray:
    return points if placement is None else (points - placement[:3, 3]) @ placement[:3, :3]


def _curve_params(c: Any, per_span: int) -> np.ndarray:
    """Parameters along a curve: ``per_span`` x degree per knot span, both ends included."""
    knots = np.asarray(c.knots, dtype=np.float64)
    n = max(2, per_span * max(1, int(c.degree)))
    if knots.size < 2:
        a, b = c.domain()
        return np.linspace(a, b, n + 1)
    frac = np.arange(n) / n
    ts = (knots[:-1, None] + (knots[1:] - knots[:-1])[:, None] * frac[None, :]).ravel()
    return np.append(ts, knots[-1])


def _curve_uv(c: Any, t: np.ndarray) -> np.ndarray:
    return np.asarray(c.derivatives(t, 0)[:, 0, :2], dtype=np.float64)


# ----------------------------------------------------------------- trimmed faces
@dataclass(frozen=True, eq=False)
class TrimmedFace:
    """One face as a distance target and a sampling domain.

    Attributes:
        field: where the face is in the request (``model.bodies.<b>.faces.<f>``, or ``surface``).
        surface: its surface (the face's own parameters).
        loops: the loops' curves, outer first (each a tuple of 2-D curves); empty: the whole domain.
        polylines: the loops as closed (u, v) polylines (``BOUNDARY_SAMPLES`` per span and degree), for the
            trim test (even-odd over all of them) and the boundary.
        placement: the body's 4 x 4 rigid placement, or None.
        lo, hi: the box of the surface's control points, placed (a lower bound of distances to the face).
        name, kind: the face's name and its surface's kind.
        cost: a point's projection onto the face, in projections onto an exact affine conversion (1;
            ``COST_MAPPED``, ``COST_APPROXIMATE``).
    """

    field: str
    surface: Surface
    loops: tuple[tuple[Any, ...], ...]
    polylines: tuple[np.ndarray, ...]
    placement: np.ndarray | None
    lo: np.ndarray
    hi: np.ndarray
    name: str | None = None
    kind: str = ""
    cost: int = 1
    _boundary: dict[str, Any] = dataclass_field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def of(
        cls,
        face_field: str,
        surface: Surface,
        loops: Sequence[Any],
        placement: np.ndarray | None,
        name: str | None = None,
    ) -> TrimmedFace:
        """A face from its surface, its ``Loop`` objects (outer first; none: the whole domain) and placement."""
        curves = tuple(tuple(loop.curves) for loop in loops)
        polys = []
        for chain in curves:
            pts = [_curve_uv(c, _curve_params(c, BOUNDARY_SAMPLES))[:-1] for c in chain]
            polys.append(np.concatenate(pts))
        if surface.tensor_domain:
            conv = surface.to_bspline()
            poles = np.concatenate([p.poles.reshape(-1, 3) for p in conv.patches])
            affine = conv.exact and conv.jacobian is None and conv.inverse_jacobian is None
            cost = 1 if affine else (COST_MAPPED if conv.exact else COST_APPROXIMATE)
        else:
            poles = surface.control_points()
            cost = COST_MAPPED
        placed = _placed(poles, placement)
        return cls(
            face_field,
            surface,
            curves,
            tuple(polys),
            placement,
            placed.min(axis=0),
            placed.max(axis=0),
            name,
            surface.kind,
            cost,
        )

    @property
    def trimmed(self) -> bool:
        return bool(self.loops)

    def inside(self, uv: np.ndarray) -> np.ndarray:
        """Even-odd test of parameters (k, 2) against every loop polyline (True: on the face)."""
        if not self.trimmed:
            return np.ones(uv.shape[0], dtype=bool)
        poly = self.polylines
        odd = np.zeros(uv.shape[0], dtype=bool)
        for ring in poly:
            xs, ys = ring[:, 0], ring[:, 1]
            xn, yn = np.roll(xs, -1), np.roll(ys, -1)
            step = max(1, PAIR_BLOCK // max(1, ring.shape[0]))
            for s in range(0, uv.shape[0], step):
                x, y = uv[s : s + step, 0:1], uv[s : s + step, 1:2]
                cond = (ys[None, :] > y) != (yn[None, :] > y)
                with np.errstate(divide="ignore", invalid="ignore"):
                    xc = xs[None, :] + (y - ys[None, :]) * (xn - xs)[None, :] / (yn - ys)[None, :]
                odd[s : s + step] ^= (np.count_nonzero(cond & (x < xc), axis=1) % 2).astype(bool)
        return odd

    def boundary(self) -> tuple[np.ndarray, np.ndarray, float]:
        """The face's boundary as 3-D segments (a (m, 3), b (m, 3), both in the body's own frame) and the chord
        error: the largest distance between a segment's midpoint and the boundary at its mid-parameter. Each
        segment's loop curve and parameter interval are kept (``_segment_curve``, ``_segment_t``) for the
        refinement of ``_boundary_closest``."""
        if "segments" not in self._boundary:
            starts, ends, curve, t0, t1, worst = [], [], [], [], [], 0.0
            flat = [c for chain in self.loops for c in chain]
            for ci, c in enumerate(flat):
                t = _curve_params(c, BOUNDARY_SAMPLES)
                tm = 0.5 * (t[:-1] + t[1:])
                pts = self._points(self._clip(_curve_uv(c, t)))
                mp = self._points(self._clip(_curve_uv(c, tm)))
                starts.append(pts[:-1])
                ends.append(pts[1:])
                curve.append(np.full(t.size - 1, ci))
                t0.append(t[:-1])
                t1.append(t[1:])
                worst = max(worst, float(np.linalg.norm(0.5 * (pts[:-1] + pts[1:]) - mp, axis=1).max()))
            self._boundary["segments"] = (np.concatenate(starts), np.concatenate(ends), worst)
            self._boundary["curves"] = (flat, np.concatenate(curve), np.concatenate(t0), np.concatenate(t1))
            uv = [_curve_uv(c, _curve_params(c, BOUNDARY_SAMPLES)) for c in flat]
            self._boundary["uv"] = (np.concatenate([u[:-1] for u in uv]), np.concatenate([u[1:] for u in uv]))
        out: tuple[np.ndarray, np.ndarray, float] = self._boundary["segments"]
        return out

    def on_loops(self, uv: np.ndarray) -> np.ndarray:
        """True where parameters (k, 2) lie on a loop polyline within ``ON_LOOP`` x the domain's diagonal
        (feet clamped onto the domain's edge, loops along the edge)."""
        self.boundary()
        a, b = self._boundary["uv"]
        (u0, u1), (v0, v1) = self.surface.domain()
        eps = ON_LOOP * float(np.hypot(u1 - u0, v1 - v0))
        out = np.zeros(uv.shape[0], dtype=bool)
        m = a.shape[0]
        step = max(1, PAIR_BLOCK // max(1, m))
        a3, b3 = np.c_[a, np.zeros(m)], np.c_[b, np.zeros(m)]
        for s in range(0, uv.shape[0], step):
            p = np.c_[uv[s : s + step], np.zeros(min(step, uv.shape[0] - s))]
            pp = np.repeat(p, m, axis=0)
            q, _ = _segment_closest(pp, np.tile(a3, (p.shape[0], 1)), np.tile(b3, (p.shape[0], 1)))
            out[s : s + step] = (np.linalg.norm(pp - q, axis=1).reshape(p.shape[0], m) <= eps).any(axis=1)
        return out

    def _clip(self, uv: np.ndarray) -> np.ndarray:
        (u0, u1), (v0, v1) = self.surface.domain()
        return np.c_[np.clip(uv[:, 0], u0, u1), np.clip(uv[:, 1], v0, v1)]

    def _points(self, uv: np.ndarray) -> np.ndarray:
        """Surface points at (u, v), in the body's own frame."""
        return np.asarray(self.surface.evaluate(uv[:, 0], uv[:, 1])["points"], dtype=np.float64)

    def points(self, uv: np.ndarray) -> np.ndarray:
        """Surface points at (u, v), placed."""
        return _placed(self._points(uv), self.placement)


@dataclass(frozen=True)
class Closest:
    """Distances from points to a target and where they are reached.

    Attributes:
        distances: (k,).
        feet: (k, 3) the closest points.
        faces: (k,) index of the target's face (or triangle, for a mesh) holding the foot.
        params: (k, 2) the foot's parameters on that face (NaN for a mesh).
        on_boundary: (k,) True where the foot is on the face's boundary (the untrimmed foot was outside).
        visits: (k,) faces each point was measured against (None for a mesh).
    """

    distances: np.ndarray
    feet: np.ndarray
    faces: np.ndarray
    params: np.ndarray
    on_boundary: np.ndarray
    visits: np.ndarray | None = None


def _boundary_closest(face: TrimmedFace, local: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distances from points (in the body's frame) to the face's boundary, and the closest points: the nearest
    segment of the boundary polyline, then a golden-section search of |S(c(t)) - p| along its loop curve over
    that segment and its two neighbours (``GOLDEN_STEPS`` steps): the distance to a point of the boundary itself."""
    a, b, _ = face.boundary()
    flat, seg_curve, seg_t0, seg_t1 = face._boundary["curves"]
    k, m = local.shape[0], a.shape[0]
    best = np.full(k, np.inf)
    feet = np.zeros((k, 3))
    seg = np.zeros(k, dtype=np.int64)
    step = max(1, PAIR_BLOCK // max(1, m))
    for s in range(0, k, step):
        p = local[s : s + step]
        pp = np.repeat(p, m, axis=0)
        q, _ = _segment_closest(pp, np.tile(a, (p.shape[0], 1)), np.tile(b, (p.shape[0], 1)))
        d = np.linalg.norm(pp - q, axis=1).reshape(p.shape[0], m)
        j = np.argmin(d, axis=1)
        best[s : s + step] = d[np.arange(p.shape[0]), j]
        feet[s : s + step] = q.reshape(p.shape[0], m, 3)[np.arange(p.shape[0]), j]
        seg[s : s + step] = j
    for ci in np.unique(seg_curve[seg]):
        c = flat[int(ci)]
        rows = np.flatnonzero(seg_curve[seg] == ci)
        j = seg[rows]
        span = seg_t1[j] - seg_t0[j]
        lo0, hi0 = c.domain()
        lo, hi = np.maximum(seg_t0[j] - span, lo0), np.minimum(seg_t1[j] + span, hi0)
        p = local[rows]

        def dist(t: np.ndarray, c: Any = c, p: np.ndarray = p) -> tuple[np.ndarray, np.ndarray]:
            x = face._points(face._clip(_curve_uv(c, t)))
            return np.linalg.norm(x - p, axis=1), x

        g = 0.5 * (np.sqrt(5.0) - 1.0)
        x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
        f1, _ = dist(x1)
        f2, _ = dist(x2)
        for _ in range(GOLDEN_STEPS):
            left = f1 < f2
            hi = np.where(left, x2, hi)
            lo = np.where(left, lo, x1)
            nx1 = np.where(left, hi - g * (hi - lo), x2)
            nx2 = np.where(left, x1, lo + g * (hi - lo))
            fn, _ = dist(np.where(left, nx1, nx2))
            f1, f2 = np.where(left, fn, f2), np.where(left, f1, fn)
            x1, x2 = nx1, nx2
        t = 0.5 * (lo + hi)
        d, x = dist(t)
        best[rows] = d  # a point of the boundary itself (a chord of a concave loop can be nearer than the loop)
        feet[rows] = x
    return best, feet


@dataclass(frozen=True)
class TrimmedFaces:
    """Trimmed faces as one distance target (a surface is one face without loops)."""

    faces: tuple[TrimmedFace, ...]

    @property
    def boundary_chord(self) -> float:
        """The largest chord error of the faces' boundary polylines met so far (0.0 when none was needed)."""
        return max((f._boundary["segments"][2] for f in self.faces if "segments" in f._boundary), default=0.0)

    def _upper(self, pts: np.ndarray) -> np.ndarray:
        """An upper bound of each point's distance to the faces: the distance to the nearest of a few points on
        them (``UPPER_SAMPLES`` x ``UPPER_SAMPLES`` per face inside its loops, and along its loops), so that a
        face whose box lies farther is never projected onto."""
        coarse = sample_faces(self, UPPER_SAMPLES).points
        q2 = np.einsum("ij,ij->i", coarse, coarse)
        out = np.empty(pts.shape[0])
        step = max(1, PAIR_BLOCK // max(1, coarse.shape[0]))
        for s in range(0, pts.shape[0], step):
            p = pts[s : s + step]
            d2 = np.einsum("ij,ij->i", p, p)[:, None] - 2.0 * (p @ coarse.T) + q2[None, :]
            j = np.argmin(d2, axis=1)
            out[s : s + step] = np.linalg.norm(p - coarse[j], axis=1)  # exact, not the expanded square
        lo = np.min([f.lo for f in self.faces], axis=0)
        hi = np.max([f.hi for f in self.faces], axis=0)
        return out * (1.0 + 1e-9) + 1e-9 * float(np.linalg.norm(hi - lo))  # over the boxes' rounding

    def closest(self, points: np.ndarray) -> Closest:
        """The closest point of the faces to each point (k, 3): the global foot on each face's surface when it
        lies inside the face's loops, else the closest point of the face's boundary; the nearest face wins.
        Each point visits the faces nearest control-point box first and stops at the first box that is not
        nearer than its best distance so far (a box bounds every distance to its face from below)."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        k = pts.shape[0]
        best = np.full(k, np.inf)
        feet = np.zeros((k, 3))
        which = np.full(k, -1, dtype=np.int64)
        params = np.full((k, 2), np.nan)
        edge = np.zeros(k, dtype=bool)
        if k == 0:
            return Closest(best, feet, which, params, edge)
        lo = np.stack([f.lo for f in self.faces])
        hi = np.stack([f.hi for f in self.faces])
        nf = lo.shape[0]
        upper = self._upper(pts) if nf > 1 else np.full(k, np.inf)
        visits = np.zeros(k, dtype=np.int64)
        # points in blocks along a Morton order (a block's points are near each other, so they share their
        # candidate faces); per block only the (point, face) pairs whose box is within the point's upper bound
        # are kept, the box distances in sub-blocks of at most PAIR_BLOCK (point, face) pairs
        order = _morton(pts)
        block = max(256, min(k, (4 * PAIR_BLOCK) // nf))
        sub = max(1, PAIR_BLOCK // (4 * nf))
        for s in range(0, k, block):
            self._block(order[s : s + block], pts, lo, hi, upper, sub, best, feet, which, params, edge, visits)
        return Closest(best, feet, which, params, edge, visits)

    def _block(
        self,
        idx: np.ndarray,
        pts: np.ndarray,
        lo: np.ndarray,
        hi: np.ndarray,
        upper: np.ndarray,
        sub: int,
        best: np.ndarray,
        feet: np.ndarray,
        which: np.ndarray,
        params: np.ndarray,
        edge: np.ndarray,
        visits: np.ndarray,
    ) -> None:
        """``closest`` for the points ``pts[idx]``: per point, its candidate faces (box no farther than its upper
        bound) nearest box first; round r visits each point's r-th candidate while that box is nearer than the
        best distance so far (a point whose r-th box is not nearer is done, as every later box is farther)."""
        n = idx.size
        rows, cols, lows = [], [], []
        for t in range(0, n, sub):
            lb = _box_distance(pts[idx[t : t + sub]], lo, hi)
            r, c = np.nonzero(lb <= upper[idx[t : t + sub], None])
            rows.append(r + t)
            cols.append(c)
            lows.append(lb[r, c])
        r, c, low = np.concatenate(rows), np.concatenate(cols), np.concatenate(lows)
        o = np.lexsort((c, low, r))  # by point, then box distance, then face index
        r, c, low = r[o], c[o], low[o]
        count = np.bincount(r, minlength=n)
        start = np.concatenate([[0], np.cumsum(count)[:-1]])
        active = count > 0
        for rnd in range(int(count.max(initial=0))):
            active &= count > rnd
            cand = np.flatnonzero(active)
            j = start[cand] + rnd
            active[cand] &= low[j] < best[idx[cand]]
            now = np.flatnonzero(active)
            if now.size == 0:
                break
            fr = c[start[now] + rnd]
            visits[idx[now]] += 1
            for fi in np.unique(fr):
                self._visit(int(fi), idx[now[fr == fi]], pts, best, feet, which, params, edge)

    def _visit(
        self,
        fi: int,
        sel: np.ndarray,
        pts: np.ndarray,
        best: np.ndarray,
        feet: np.ndarray,
        which: np.ndarray,
        params: np.ndarray,
        edge: np.ndarray,
    ) -> None:
        """The distances of points ``pts[sel]`` to face ``fi``; the nearer ones update the answers in place."""
        face = self.faces[fi]
        local = _unplaced(pts[sel], face.placement)
        pr = project(face.surface, local)
        d, foot, uv = np.asarray(pr.distances), np.asarray(pr.points), np.asarray(pr.params)
        on_edge = np.zeros(sel.size, dtype=bool)
        better = d < best[sel]  # the untrimmed distance bounds the face's from below
        if face.trimmed and better.any():
            out = np.flatnonzero(better)
            outside = out[~face.inside(uv[out])]
            if outside.size:
                outside = outside[~face.on_loops(uv[outside])]
            if outside.size:
                db, fb = _boundary_closest(face, local[outside])
                d = d.copy()
                foot = foot.copy()
                d[outside], foot[outside] = db, fb
                on_edge[outside] = True
        hit = d < best[sel]
        idx = sel[hit]
        best[idx] = d[hit]
        feet[idx] = _placed(foot[hit], face.placement)
        which[idx] = fi
        params[idx] = uv[hit]
        edge[idx] = on_edge[hit]


def faces_of_model(model: Model) -> TrimmedFaces:
    """A model's faces as a target, named ``model.bodies.<b>.faces.<f>``."""
    out = []
    for b, f, face in model.faces():
        out.append(_trimmed(f"model.bodies.{b}.faces.{f}", face, model.bodies[b].placement))
    return TrimmedFaces(tuple(out))


def _trimmed(name: str, face: Face, placement: np.ndarray | None) -> TrimmedFace:
    loops = ([face.outer] if face.outer is not None else []) + list(face.holes)
    if face.outer is None and face.holes:  # holes in the whole domain: the domain is the outer loop
        from ..core.model import _domain_loop

        loops = [_domain_loop(face.surface), *face.holes]
    return TrimmedFace.of(name, face.surface, loops, placement, face.name)


def faces_of_surface(surface: Surface) -> TrimmedFaces:
    """One surface as a target of one face without loops, named ``surface``."""
    return TrimmedFaces((TrimmedFace.of("surface", surface, (), None),))


# ----------------------------------------------------------------- sampling
@dataclass(frozen=True)
class Samples:
    """Points sampled on faces: ``points`` (k, 3) placed, ``params`` (k, 2) on their face, ``faces`` (k,) the
    face index, ``spacing`` the largest distance between neighbouring grid samples (a deviation narrower than
    this can fall between samples)."""

    points: np.ndarray
    params: np.ndarray
    faces: np.ndarray
    spacing: float


def projection_cost(target: TrimmedFaces) -> int:
    """The largest ``TrimmedFace.cost`` of the target's faces: what a point projected onto it costs, in
    projections onto an exact affine face (a bound, before work)."""
    return max((f.cost for f in target.faces), default=1)


def sample_count(target: TrimmedFaces, n: int) -> int:
    """Most samples ``sample_faces(target, n)`` returns: n x n per face + n per loop curve (a bound, before work)."""
    return sum(n * n + sum(len(ch) for ch in f.loops) * n for f in target.faces)


def sample_faces(target: TrimmedFaces, n: int) -> Samples:
    """Every face sampled on an n x n grid of its parameters (boundaries included), the samples outside its
    loops dropped, plus n points along each loop curve (the face's edges)."""
    pts, uvs, idx = [], [], []
    spacing = 0.0
    for i, face in enumerate(target.faces):
        s = face.surface
        if s.tensor_domain:
            (u0, u1), (v0, v1) = s.domain()
            uu, vv = np.meshgrid(np.linspace(u0, u1, n), np.linspace(v0, v1, n), indexing="ij")
            uv = np.c_[uu.ravel(), vv.ravel()]
        else:
            u, v = s.grid(n, n)
            uv = np.c_[np.asarray(u), np.asarray(v)]
        grid = face.points(uv)
        if s.tensor_domain and n > 1:
            g = grid.reshape(n, n, 3)
            spacing = max(
                spacing,
                float(np.linalg.norm(np.diff(g, axis=0), axis=2).max()),
                float(np.linalg.norm(np.diff(g, axis=1), axis=2).max()),
            )
        keep = face.inside(uv)
        pts.append(grid[keep])
        uvs.append(uv[keep])
        count = int(keep.sum())
        for chain in face.loops:
            for c in chain:
                a, b = c.domain()
                t = np.linspace(a, b, n + 1)[:-1]
                buv = face._clip(_curve_uv(c, t))
                pts.append(face.points(buv))
                uvs.append(buv)
                count += buv.shape[0]
        idx.append(np.full(count, i, dtype=np.int64))
    return Samples(np.concatenate(pts), np.concatenate(uvs), np.concatenate(idx), spacing)


# ----------------------------------------------------------------- meshes
@dataclass(frozen=True)
class TriangleMesh:
    """A triangle mesh as a distance target: ``vertices`` (n, 3), ``triangles`` (m, 3) int; the triangles
    are kept in a Morton order of their centroids, ``order`` maps back to the file's indices."""

    vertices: np.ndarray
    triangles: np.ndarray
    order: np.ndarray
    lo: np.ndarray
    hi: np.ndarray

    @classmethod
    def of(cls, vertices: Any, triangles: Any) -> TriangleMesh:
        """A mesh from any object with ``vertices`` and ``faces`` or ``triangles``, or from the two arrays."""
        v = np.asarray(vertices, dtype=np.float64).reshape(-1, 3)
        t = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
        order = _morton(v[t].mean(axis=1))
        tri = t[order]
        m = tri.shape[0]
        pad = (-m) % CLUSTER
        corners = v[np.concatenate([tri, np.repeat(tri[-1:], pad, axis=0)])].reshape(-1, CLUSTER * 3, 3)
        return cls(v, tri, order, corners.min(axis=1), corners.max(axis=1))

    @staticmethod
    def adapt(mesh: Any) -> TriangleMesh:
        """A ``trimesh.Trimesh`` (``vertices``, ``faces``) as a target."""
        return TriangleMesh.of(mesh.vertices, mesh.faces)

    def closest(self, points: np.ndarray) -> Closest:
        """The exact closest point of the mesh to each point: the cluster with the nearest box first (its
        triangles give an upper bound), then every cluster whose box is nearer than that bound."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        k, m = pts.shape[0], self.triangles.shape[0]
        best = np.full(k, np.inf)
        feet = np.zeros((k, 3))
        which = np.full(k, -1, dtype=np.int64)
        ncl = self.lo.shape[0]
        step = max(1, PAIR_BLOCK // (4 * max(1, ncl)))
        for s in range(0, k, step):
            p = pts[s : s + step]
            lb = _box_distance(p, self.lo, self.hi)
            first = np.argmin(lb, axis=1)
            rows = np.arange(p.shape[0])
            self._pairs(p, rows, first, best[s : s + step], feet[s : s + step], which[s : s + step])
            cand_r, cand_c = np.nonzero(lb < best[s : s + step, None])
            keep = cand_c != first[cand_r]
            cand_r, cand_c = cand_r[keep], cand_c[keep]
            block = max(1, PAIR_BLOCK // CLUSTER)
            for b in range(0, cand_r.size, block):
                self._pairs(
                    p,
                    cand_r[b : b + block],
                    cand_c[b : b + block],
                    best[s : s + step],
                    feet[s : s + step],
                    which[s : s + step],
                )
        tri = np.where(which >= 0, self.order[np.clip(which, 0, max(0, m - 1))], -1)
        return Closest(best, feet, tri, np.full((k, 2), np.nan), np.zeros(k, dtype=bool))

    def _pairs(
        self,
        p: np.ndarray,
        rows: np.ndarray,
        clusters: np.ndarray,
        best: np.ndarray,
        feet: np.ndarray,
        which: np.ndarray,
    ) -> None:
        """Exact distances of points ``p[rows]`` to every triangle of ``clusters`` (one per row); updates in place."""
        m = self.triangles.shape[0]
        ti = (clusters[:, None] * CLUSTER + np.arange(CLUSTER)[None, :]).ravel()
        ti = np.minimum(ti, m - 1)
        rr = np.repeat(rows, CLUSTER)
        tri = self.triangles[ti]
        q = point_triangle(p[rr], self.vertices[tri[:, 0]], self.vertices[tri[:, 1]], self.vertices[tri[:, 2]])
        d = np.linalg.norm(p[rr] - q, axis=1)
        # per row, the smallest over its pairs (rows may repeat across clusters: reduce by sorting)
        o = np.lexsort((d, rr))
        rr_o, first = np.unique(rr[o], return_index=True)
        j = o[first]
        better = d[j] < best[rr_o]
        r = rr_o[better]
        best[r] = d[j][better]
        feet[r] = q[j][better]
        which[r] = ti[j][better]


def read_mesh(data: bytes, fmt: str, max_points: int) -> TriangleMesh:
    """An STL, OBJ or PLY file as a ``TriangleMesh`` (trimesh's readers, no processing).

    Raises:
        InvalidInput: naming ``file``: ``bad_file`` (unreadable, no triangles, a face index out of range),
            ``not_finite``, ``coordinate_too_large``, ``too_many_points`` (vertices + triangles over
            ``max_points``, checked before any distance).
    """
    from ..meshing.mesh import READ_FORMATS, read_mesh_arrays

    if fmt not in READ_FORMATS:
        raise InvalidInput(
            f"mesh format must be one of {', '.join(READ_FORMATS)}, got {fmt!r}",
            code="unknown_format",
            field=("format",),
        )
    vertices, faces = read_mesh_arrays(data, fmt)
    if vertices.shape[0] + faces.shape[0] > max_points:
        raise InvalidInput(
            f"the mesh has {vertices.shape[0]} vertices and {faces.shape[0]} triangles: "
            f"{vertices.shape[0] + faces.shape[0]} "
            f"points to compare (vertices + triangle centroids), over the limit of {max_points} (max_compare_points)",
            code="too_many_points",
            field=("file",),
        )
    return TriangleMesh.of(vertices, faces)


# ----------------------------------------------------------------- B-rep artifacts
# A STEP, IGES or BREP file is read by the importer (``occt.model_read.read_model``: STEPControl / IGESControl /
# BRepTools through XCAF, every face's surface as an exact B-spline, converted by ``BRepBuilderAPI_NurbsConvert``
# when it was not one, which is exact except for offset surfaces, and its wires as loops of pcurves in the
# surface's own (u, v)). The comparison samples each face on a grid of those parameters inside its loops (and
# along its loops) and measures distances to the faces by global projection with the trim test, so that both
# directions treat the artifact's trimming exactly as the definition's.
@dataclass(frozen=True)
class BrepArtifact:
    """A B-rep file as a distance target: ``faces`` (named ``artifact.bodies.<b>.faces.<f>``) and ``info``
    (format, bodies, faces, source surface types, converted and failed faces, OCCT's warnings, tolerance)."""

    faces: TrimmedFaces
    info: dict[str, Any]


def read_artifact(data: bytes, fmt: str) -> BrepArtifact:
    """Read a STEP, IGES or BREP file (already layout-checked by ``service.uploads``) as trimmed faces.

    Raises:
        InvalidInput: ``bad_file`` when OCCT reads no face (``read_model``'s refusals).
    """
    from ..occt.model_read import read_model  # OCCT: loaded only for a B-rep artifact

    imported = read_model(data, fmt)
    model = imported.model
    faces: list[TrimmedFace] = []
    for b, f, face in model.faces():
        faces.append(_trimmed(f"artifact.bodies.{b}.faces.{f}", face, model.bodies[b].placement))
    types = Counter(info.source_type for info in imported.faces)
    approximated = [
        f"artifact.bodies.{info.body}.faces.{info.face}"
        for info in imported.faces
        if info.converted and "Offset" in info.source_type
    ]
    info = {
        "format": fmt,
        "kind": "brep",
        "bodies": len(model.bodies),
        "faces": len(faces),
        "source_types": dict(sorted(types.items())),
        "converted_faces": sum(1 for i in imported.faces if i.converted),
        "approximated_faces": approximated,
        "failed_faces": list(imported.failed_faces),
        "warnings": list(imported.warnings)[:50],
        "tolerance": float(imported.tolerance),
    }
    return BrepArtifact(TrimmedFaces(tuple(faces)), info)


# ----------------------------------------------------------------- figures
@dataclass(frozen=True)
class Summary:
    """Max, RMS and count of distances, and the index of the largest (-1 when empty)."""

    max: float
    rms: float
    count: int
    argmax: int

    def to_dict(self) -> dict[str, Any]:
        return {"max": self.max, "rms": self.rms, "count": self.count}


def summarize(d: np.ndarray) -> Summary:
    """The figures of distances ``d`` (0.0 and count 0 when empty)."""
    d = np.asarray(d, dtype=np.float64)
    if d.size == 0:
        return Summary(0.0, 0.0, 0, -1)
    i = int(np.argmax(d))
    return Summary(float(d[i]), float(np.sqrt(np.mean(d * d))), int(d.size), i)


#: the default tolerance, x the definition's size (its control points' bounding-box diagonal).
DEFAULT_RELATIVE_TOLERANCE = 1e-6


def _at(points: np.ndarray, cl: Closest, i: int, names: Sequence[str] | None) -> dict[str, Any]:
    """Where the largest distance occurs: the point, its foot, the target face (or triangle) and parameters."""
    if i < 0:
        return {}
    out: dict[str, Any] = {"point": points[i].tolist(), "foot": cl.feet[i].tolist(), "distance": float(cl.distances[i])}
    j = int(cl.faces[i])
    if names is None:
        out["triangle"] = j
    else:
        out["field"] = names[j] if j >= 0 else None
        out["params"] = [float(x) for x in cl.params[i]]
        out["on_boundary"] = bool(cl.on_boundary[i])
    return out


def _thin(k: int, limit: int) -> np.ndarray:
    """At most ``limit`` indices of 0..k-1, evenly spread (all of them when k <= limit)."""
    if k <= limit:
        return np.arange(k)
    return np.unique(np.linspace(0, k - 1, limit).round().astype(np.int64))


def compare(
    definition: TrimmedFaces,
    artifact: TrimmedFaces | TriangleMesh,
    samples: int,
    tolerance: float | None,
    size: float,
    max_map_points: int,
    artifact_samples: Samples | None = None,
) -> dict[str, Any]:
    """Deviation both ways between a definition and an artifact (the module's docstring gives the method).

    Args:
        definition: the definition's faces (``faces_of_surface`` or ``faces_of_model``).
        artifact: the artifact's trimmed faces (read by ``read_artifact``) or its triangles.
        samples: grid values per direction on each face of the definition (and of a B-rep artifact).
        tolerance: absolute; None: ``DEFAULT_RELATIVE_TOLERANCE`` x ``size``.
        size: the definition's size (bounding-box diagonal of its control points).
        max_map_points: most points of the deviation map (evenly thinned beyond).
        artifact_samples: the artifact's points when already sampled (a B-rep artifact), else sampled here.

    Returns:
        The JSON-ready figures (``service.schemas.CompareResponse``).
    """
    tol = float(tolerance) if tolerance is not None else DEFAULT_RELATIVE_TOLERANCE * size
    names = [f.field for f in definition.faces]
    # definition -> artifact: the definition's samples, each one's distance to the artifact
    dsamp = sample_faces(definition, samples)
    to_art = artifact.closest(dsamp.points)
    # artifact -> definition: the artifact's points projected onto the definition
    if isinstance(artifact, TriangleMesh):
        apts = np.concatenate([artifact.vertices, artifact.vertices[artifact.triangles].mean(axis=1)])
        art_names: list[str] | None = None
        asamp_spacing = 0.0
    else:
        asamp = artifact_samples if artifact_samples is not None else sample_faces(artifact, samples)
        apts = asamp.points
        art_names = [f.field for f in artifact.faces]
        asamp_spacing = asamp.spacing
    to_def = definition.closest(apts)
    s_ad, s_da = summarize(to_def.distances), summarize(to_art.distances)
    faces = []
    for i, f in enumerate(definition.faces):
        a = summarize(to_def.distances[to_def.faces == i])
        d = summarize(to_art.distances[dsamp.faces == i])
        both = np.concatenate([to_def.distances[to_def.faces == i], to_art.distances[dsamp.faces == i]])
        al = summarize(both)
        faces.append(
            {
                "field": f.field,
                "name": f.name,
                "kind": f.kind,
                "max": al.max,
                "rms": al.rms,
                "count": al.count,
                "passed": al.max <= tol,
                "artifact_to_definition": a.to_dict(),
                "definition_to_artifact": d.to_dict(),
            }
        )
    art_at = _at(apts, to_def, s_ad.argmax, names)
    def_at = _at(dsamp.points, to_art, s_da.argmax, art_names)
    if s_da.argmax >= 0:
        def_at["definition_field"] = names[int(dsamp.faces[s_da.argmax])]
        def_at["definition_params"] = [float(x) for x in dsamp.params[s_da.argmax]]
        if art_names is not None:
            def_at["artifact_field"] = def_at.pop("field")
            def_at["artifact_params"] = def_at.pop("params")
    if s_ad.argmax >= 0 and art_names is not None and artifact_samples is not None:
        art_at["artifact_field"] = art_names[int(artifact_samples.faces[s_ad.argmax])]
    keep = _thin(dsamp.points.shape[0], max_map_points)
    chord = definition.boundary_chord
    art_chord = artifact.boundary_chord if isinstance(artifact, TrimmedFaces) else 0.0
    return {
        "passed": bool(s_ad.max <= tol and s_da.max <= tol),
        "tolerance": tol,
        "size": float(size),
        "samples": int(samples),
        "max": max(s_ad.max, s_da.max),
        "artifact_to_definition": s_ad.to_dict() | {"at": art_at},
        "definition_to_artifact": s_da.to_dict() | {"at": def_at},
        "faces": faces,
        "deviation_map": {
            "points": dsamp.points[keep].tolist(),
            "deviation": to_art.distances[keep].tolist(),
            "params": dsamp.params[keep].tolist(),
            "faces": [names[int(j)] for j in dsamp.faces[keep]],
            "total": int(dsamp.points.shape[0]),
        },
        "uncertainty": {
            "definition_spacing": dsamp.spacing,
            "artifact_spacing": asamp_spacing,
            "definition_boundary_chord": chord,
            "artifact_boundary_chord": art_chord,
        },
    }
