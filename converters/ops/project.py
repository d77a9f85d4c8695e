"""Global closest points on a surface of any kind: branch and bound on the exact Bézier pieces, then Newton.

For a construction whose exact conversion maps each patch affinely (every tensor kind but the curved-knot
one), the search runs on the exact Bézier pieces of the conversion (Piegl & Tiller A5.6):

1. a cell hierarchy, built once per surface: each piece is cut into ``n0 x n0`` cells, and every level halves
   each cell in both directions (``LEVELS`` levels). A cell's net is the blossom of its piece's net at the
   cell's corners; with positive weights the cell's surface lies in the convex hull of its Euclidean poles,
   so inside the axis-aligned bounding box of its net;
2. for a query point p, the distance to the box bounds the cell from below, and the distance to the surface
   at the cells' centres bounds the minimum from above. Level by level, the cells whose lower bound exceeds
   the best upper bound are dropped and the others are split (a compiled depth-first search per point); where
   most top cells survive their boxes (a focal point, a point far away), and in the second round below, a cell
   is also dropped by the Bernstein bound of its squared distance (``|X - pW|²`` over ``W²``, both Bézier
   polynomials of twice the degree: the least ratio of their coefficients), which is exact at a sphere's
   centre, where every cell's box is nearer than the radius;
3. from the surviving leaves of each point whose centre is no farther than their 8 neighbours' (one start
   per basin of the distance, at most ``STARTS``, nearest first), projected Newton on
   ½|S - p|² (exact second derivatives, Gauss-Newton where the Hessian is not positive definite, steps
   halved until the distance decreases), clamped to the patch's domain, so that minima on the boundary
   count; then the same, clamped to the leaf, from every other surviving leaf whose lower bound is below
   that distance by more than ``TOLERANCE`` (and whose squared-distance bound is too); the smallest distance
   found, polished by Newton free in its patch's domain, is the answer (within ``TOLERANCE`` relative of the
   global minimum).

The leaf holding the global minimiser always survives step 2; a Newton start descends, so the answer is
never farther than the best leaf centre. An exact conversion whose map is not affine (a triangular patch on
its collapsed square) is searched the same way on its patches, and each foot is carried back to the
construction's parameters by the dense-grid search of the foot itself (distance 0 there: the global minimum;
checked within 1e-9 x size, else that point keeps the dense-grid answer and ``method`` says "sampled").
An approximate conversion (curved knots) within ``APPROXIMATE_LIMIT`` x size is searched the same way on its
B-spline, the feet carried back likewise and polished by Gauss-Newton on the construction's own evaluator:
global within the conversion's error (the answer's ``reason`` says so, with the error). Without a conversion,
or with a coarser one, the search starts from a 65 x 65 grid of the construction's own parameters, 4 nearest
starts then Gauss-Newton (``method == "sampled"``, ``reason`` = ``SAMPLED_REASON``): not guaranteed global.
"""

from __future__ import annotations

import dataclasses
import threading
import weakref
from collections import OrderedDict
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..core import _project_kernels as _pk
from ..core._kernels import c64
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.operations import _saturate, clamp
from ..core.surface import Conversion, Surface
from ..core.validate import check_points

__all__ = [
    "Projection",
    "Hierarchy",
    "Prepared",
    "project",
    "hierarchy_of",
    "prepared",
    "PREPARED_CACHE",
    "PREPARED_CACHE_BYTES",
    "LEVELS",
    "TOP_CELLS",
    "STARTS",
    "TOLERANCE",
    "SAMPLED_REASON",
    "APPROXIMATE_LIMIT",
    "LEAF_NET_POLES",
    "NEWTON_STEPS",
    "BACKTRACK",
]

#: cells aimed at on the top level over the whole surface.
TOP_CELLS = 64
#: subdivision levels below the top (each multiplies the cells by 4).
LEVELS = 3
#: Newton starts per point at most (the surviving leaves that are discrete local minima, nearest first).
STARTS = 8
#: relative improvement below which a leaf is not searched in the second round.
TOLERANCE = 1e-10
#: Newton iterations per start.
NEWTON_STEPS = 16
#: halvings of a Newton step that does not decrease the distance (then as many of the gradient step).
BACKTRACK = 8
#: approximate conversions within this error (relative to the surface's size) are searched on the conversion.
APPROXIMATE_LIMIT = 1e-6
#: what a "sampled" answer says of itself.
SAMPLED_REASON = (
    "no exact conversion to bound: searched from a 65 x 65 grid of the construction's own parameters (the 4 "
    "nearest grid points per query, then Gauss-Newton clamped to the domain); a local minimum is possible "
    "where the distance has another basin narrower than the grid's spacing, 1/64 of the domain"
)
#: Gauss-Newton iterations of the dense-grid search (kinds without an affine exact conversion).
SAMPLED_STEPS = 80
#: the leaves' nets are kept (for the second round's rotated-box bound) up to this many poles in all.
LEAF_NET_POLES = 1 << 21
#: points per block of the dense-grid search.
CHUNK = 4096
#: surfaces whose conversion and cell hierarchy are kept per process (least recently used dropped beyond).
PREPARED_CACHE = 512
#: bytes of arrays the kept searches may hold in all (a bicubic face's is about 3.2 MB: 512 of them would be
#: 1.6 GB, near a worker's memory limit); least recently used dropped beyond, a larger one alone not kept.
PREPARED_CACHE_BYTES = 256 * 1024 * 1024


@dataclass(frozen=True)
class Projection:
    """Foot points: ``params`` (k, 2) in the construction's parameters, ``points`` (k, 3), ``distances`` (k,),
    and ``method``: "bezier_bounds" (branch and bound on the hull boxes) or "sampled"."""

    params: np.ndarray
    points: np.ndarray
    distances: np.ndarray
    method: str
    #: why the search is "sampled" and what that guarantees (None for "bezier_bounds").
    reason: str | None = None

    def to_dict(self) -> dict[str, Any]:
        return {
            "params": self.params,
            "points": self.points,
            "distances": self.distances,
            "method": self.method,
            "reason": self.reason,
        }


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
    """The cell levels of every Bézier piece, and the pieces as the compiled search reads them.

    ``piece_patch`` (P,) the conversion patch of each piece; ``nets`` (P, pmax+1, qmax+1, 4) their homogeneous
    Bézier nets (zero-padded), ``degrees`` (P, 2), ``piece_rect`` (P, 4) each piece's rectangle and
    ``patch_box`` (patches, 4) each patch's domain (s0, s1, t0, t1); ``first`` (patches,) the first piece of
    each patch and ``grid`` (patches, 2) its pieces' (rows, columns), row-major; ``leaf_nets`` (leaves, m, 4)
    the net of every leaf, Euclidean poles and their weights, row-major over its (p+1) x (q+1) poles (padded
    with its first pole; empty beyond ``LEAF_NET_POLES``), ``top_nets`` the same for the top level's cells."""

    levels: tuple[Level, ...]
    piece_patch: np.ndarray
    nets: np.ndarray
    degrees: np.ndarray
    piece_rect: np.ndarray
    patch_box: np.ndarray
    first: np.ndarray
    grid: np.ndarray
    leaf_nets: np.ndarray
    top_nets: np.ndarray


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
    homs: list[np.ndarray] = []  # the Bézier pieces (Piegl & Tiller A5.6, as ``extract_bezier``), by patch
    rects: list[tuple[float, float, float, float]] = []
    degs: list[tuple[int, int]] = []
    owner: list[int] = []
    first, grid = [], []
    for k, patch in enumerate(patches):
        c = clamp(patch)
        p, q = c.u_degree, c.v_degree
        h = c.homogeneous()
        u_flat, v_flat = c.flat_knots()
        for x in c.u_knots[1:-1]:
            u_flat, h = _saturate(u_flat, p, h, float(x), p)
        h = np.swapaxes(h, 0, 1)
        for x in c.v_knots[1:-1]:
            v_flat, h = _saturate(v_flat, q, h, float(x), q)
        h = np.swapaxes(h, 0, 1)
        uk, vk = c.u_knots, c.v_knots
        first.append(len(homs))
        grid.append((uk.size - 1, vk.size - 1))
        for a in range(uk.size - 1):
            for b in range(vk.size - 1):
                homs.append(h[a * p : a * p + p + 1, b * q : b * q + q + 1])
                rects.append((float(uk[a]), float(uk[a + 1]), float(vk[b]), float(vk[b + 1])))
                degs.append((p, q))
                owner.append(k)
    n0 = max(1, int(np.ceil(np.sqrt(TOP_CELLS / len(homs)))))
    pmax = max(hh.shape[0] for hh in homs)
    qmax = max(hh.shape[1] for hh in homs)
    nets = np.zeros((len(homs), pmax, qmax, 4))
    for i, hh in enumerate(homs):
        nets[i, : hh.shape[0], : hh.shape[1]] = hh
    degrees = np.array(degs, dtype=np.int64)
    piece_rect = np.array(rects)
    patch_box = np.array([[*pt.domain()[0], *pt.domain()[1]] for pt in patches])
    piece_patch = np.array(owner, dtype=np.int64)
    groups: dict[tuple[int, int], list[int]] = {}
    for i, (p, q) in enumerate(degrees.tolist()):
        groups.setdefault((p, q), []).append(i)
    levels: list[Level] = []
    leaves = len(homs) * (n0 << LEVELS) ** 2
    keep_nets = leaves * pmax * qmax <= LEAF_NET_POLES
    leaf_nets = np.empty((len(homs), leaves // len(homs) if keep_nets else 0, pmax * qmax if keep_nets else 0, 4))
    top_nets = np.empty((len(homs), n0 * n0 if keep_nets else 0, pmax * qmax if keep_nets else 0, 4))
    for level in range(LEVELS + 1):
        n = n0 << level
        lo, hi = np.empty((len(homs), n * n, 3)), np.empty((len(homs), n * n, 3))
        for (p, q), members in groups.items():  # the cells' nets: the blossoms of each piece's net, by degree
            sub = np.einsum(
                "aip,bjq,gpqd->gabijd",
                _sub_matrices(p, n),
                _sub_matrices(q, n),
                nets[members, : p + 1, : q + 1],
                optimize=True,
            )
            e = sub[..., :3] / sub[..., 3:]
            lo[members] = e.min(axis=(3, 4)).reshape(len(members), n * n, 3)
            hi[members] = e.max(axis=(3, 4)).reshape(len(members), n * n, 3)
            if level in (0, LEVELS) and keep_nets:  # the top cells' and leaves' nets, padded with their first pole
                flat = np.concatenate([e, sub[..., 3:]], axis=-1).reshape(len(members), n * n, (p + 1) * (q + 1), 4)
                for target in [top_nets] * (level == 0) + [leaf_nets] * (level == LEVELS):
                    target[members, :, : flat.shape[2]] = flat
                    target[members, :, flat.shape[2] :] = flat[:, :, :1]
        frac = (np.arange(n) + 0.5) / n
        fs, ft = (x.ravel() for x in np.meshgrid(frac, frac, indexing="ij"))
        r = piece_rect[:, None, :]
        ss = r[..., 0] + fs[None] * (r[..., 1] - r[..., 0])
        tt = r[..., 2] + ft[None] * (r[..., 3] - r[..., 2])
        hs, ht = 0.5 * (r[..., 1] - r[..., 0]) / n, 0.5 * (r[..., 3] - r[..., 2]) / n
        rect = np.stack([ss - hs, ss + hs, tt - ht, tt + ht], axis=-1).reshape(-1, 4)
        sample_st = np.stack([ss, tt], axis=-1).reshape(-1, 2)
        sample = np.empty((sample_st.shape[0], 3))
        cell_patch = np.repeat(piece_patch, n * n)
        for k, patch in enumerate(patches):
            sel = np.flatnonzero(cell_patch == k)
            sample[sel] = patch.evaluate(sample_st[sel, 0], sample_st[sel, 1], 0)["points"]
        levels.append(Level(n, lo.reshape(-1, 3), hi.reshape(-1, 3), sample, sample_st, rect))
    return Hierarchy(
        tuple(levels),
        piece_patch,
        nets,
        degrees,
        piece_rect,
        patch_box,
        np.array(first, dtype=np.int64),
        np.array(grid, dtype=np.int64),
        leaf_nets.reshape(-1, leaf_nets.shape[2], 4) if keep_nets else np.zeros((0, 1, 4)),
        top_nets.reshape(-1, top_nets.shape[2], 4) if keep_nets else np.zeros((0, 1, 4)),
    )


def _morton(pts: np.ndarray) -> np.ndarray:
    """The points' order along a Z curve of their bounding box (10 bits a coordinate): neighbours in that
    order are mostly neighbours in space, so that each point's search starts from a near foot."""
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    q = ((pts - lo) / np.maximum(hi - lo, 1e-300) * 1023.0).astype(np.int64)
    code = np.zeros(pts.shape[0], dtype=np.int64)
    for bit in range(10):
        for axis in range(3):
            code |= ((q[:, axis] >> bit) & 1) << (3 * bit + axis)
    return np.argsort(code, kind="stable")


@dataclass(frozen=True)
class _Flat:
    """The levels concatenated as the compiled search reads them."""

    lo: np.ndarray
    hi: np.ndarray
    sample: np.ndarray
    off: np.ndarray
    ns: np.ndarray


def _flat(h: Hierarchy) -> _Flat:
    off = np.cumsum([0] + [lv.lo.shape[0] for lv in h.levels]).astype(np.int64)
    return _Flat(
        c64(np.concatenate([lv.lo for lv in h.levels])),
        c64(np.concatenate([lv.hi for lv in h.levels])),
        c64(np.concatenate([lv.sample for lv in h.levels])),
        off,
        np.array([lv.n for lv in h.levels], dtype=np.int64),
    )


def _search(h: Hierarchy, pts: np.ndarray, size: float, f: _Flat | None = None) -> tuple[np.ndarray, ...]:
    """(patch, st, foot, distance) per point: the compiled branch and bound, then Newton (``search``)."""
    k = pts.shape[0]
    f = f if f is not None else _flat(h)
    leaf = h.levels[-1]
    out_patch = np.zeros(k, dtype=np.int64)
    out = np.zeros((k, 6))
    stats = np.zeros(4, dtype=np.int64)
    _pk.search(
        c64(h.nets), h.degrees, c64(h.piece_rect), c64(h.patch_box), h.piece_patch, h.first, h.grid,
        f.lo, f.hi, f.sample, f.off, f.ns, c64(leaf.sample_st), c64(leaf.rect), c64(h.leaf_nets),
        c64(h.top_nets), c64(h.levels[0].sample_st), c64(pts), _morton(pts), 1e-12 * size, TOLERANCE, STARTS,
        NEWTON_STEPS, BACKTRACK, out_patch, out, stats,
    )  # fmt: skip
    return out_patch, out[:, :2], out[:, 3:], out[:, 2]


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
    return Projection(best, foot, np.linalg.norm(foot - pts, axis=1), "sampled", SAMPLED_REASON)


def _polish(surface: Surface, pts: np.ndarray, uv: np.ndarray, steps: int = 12) -> tuple[np.ndarray, ...]:
    """Gauss-Newton on the construction's own evaluator from ``uv``, clamped to the domain, keeping the best
    point met (never farther than the start): (params, points, distances)."""
    u, v = uv[:, 0].copy(), uv[:, 1].copy()
    best_uv, best_pt = uv.copy(), surface.evaluate(u, v, 0)["points"]
    best_d = np.linalg.norm(best_pt - pts, axis=1)
    for _ in range(steps):
        r = surface.evaluate(u, v, 1)
        diff = r["points"] - pts
        d = np.linalg.norm(diff, axis=1)
        better = d < best_d
        best_uv[better] = np.stack([u[better], v[better]], axis=1)
        best_pt[better], best_d[better] = r["points"][better], d[better]
        a, b = np.einsum("ij,ij->i", diff, r["du"]), np.einsum("ij,ij->i", diff, r["dv"])
        e, f, g = (np.einsum("ij,ij->i", x, y) for x, y in ((r["du"], r["du"]), (r["du"], r["dv"]), (r["dv"], r["dv"])))
        det = np.maximum(e * g - f * f, 1e-300)
        u, v = surface.check_params(u - (g * a - f * b) / det, v - (e * b - f * a) / det, clamp=True)
    return best_uv, best_pt, best_d


def _recovered(
    surface: Surface, pts: np.ndarray, foot: np.ndarray, dist: np.ndarray, error: float = 0.0
) -> Projection:
    """The construction's parameters of feet found on its exact conversion: each foot F is projected onto the
    construction by the dense-grid search, where the distance 0 at F is the global minimum, so the parameters
    reached carry F (checked: within 1e-9 x size); a point whose foot is not recovered keeps the dense-grid
    search's own answer (when nearer than the recovered one)."""
    back = _sampled(surface, foot)
    at = surface.evaluate(back.params[:, 0], back.params[:, 1], 0)["points"]
    lost = np.linalg.norm(at - foot, axis=1) > max(1e-9 * surface.size(), 10.0 * error)
    if error > 0.0:  # the approximation's foot is within its error of the surface: polish on the construction
        params, points, distances = _polish(surface, pts, back.params)
    else:
        params, points, distances = back.params.copy(), at, np.linalg.norm(at - pts, axis=1)
    d = distances
    if lost.any():
        alone = _sampled(surface, pts[lost])
        idx = np.flatnonzero(lost)
        nearer = alone.distances < d[lost]
        params[idx[nearer]], points[idx[nearer]], distances[idx[nearer]] = (
            alone.params[nearer],
            alone.points[nearer],
            alone.distances[nearer],
        )
    if not lost.any():
        if error > 0.0:
            why = (
                f"approximate conversion (error {error:.3g}): bounded on its exact B-spline, the feet carried back "
                "and polished by Gauss-Newton on the construction's own evaluator: global within that error"
            )
            return Projection(params, points, distances, "bezier_bounds", why)
        return Projection(params, points, distances, "bezier_bounds")
    why = f"{int(lost.sum())} feet of the exact conversion not carried back to the construction's parameters: "
    return Projection(params, points, distances, "sampled", why + SAMPLED_REASON)


@dataclass(frozen=True)
class Prepared:
    """What ``project`` derives from a surface before any point: its conversion (None when it has none),
    the inverse of its affine per-patch maps (None when not affine), and, when the conversion is searched,
    its cell hierarchy and the levels concatenated as the compiled search reads them."""

    conv: Conversion | None
    inverse: list[np.ndarray] | None
    hierarchy: Hierarchy | None
    flat: _Flat | None
    size: float

    def nbytes(self) -> int:
        """Bytes of the arrays held by the search (the hierarchy and its flattened levels)."""
        return _array_bytes((self.hierarchy, self.flat, self.inverse))


def _array_bytes(obj: Any, depth: int = 0) -> int:
    """Bytes of the numpy arrays in ``obj``: arrays, dataclasses, lists, tuples and dicts of them."""
    if isinstance(obj, np.ndarray):
        return int(obj.nbytes)
    if depth > 6 or obj is None:
        return 0
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return sum(_array_bytes(getattr(obj, f.name), depth + 1) for f in dataclasses.fields(obj))
    if isinstance(obj, (list, tuple)):
        return sum(_array_bytes(x, depth + 1) for x in obj)
    if isinstance(obj, dict):
        return sum(_array_bytes(x, depth + 1) for x in obj.values())
    return 0


_CACHE: OrderedDict[int, tuple[weakref.ref[Surface], Prepared, int]] = OrderedDict()
_CACHE_LOCK = threading.Lock()
#: (key, reference) of collected surfaces, noted by the references' callbacks and dropped by ``prepared``.
_DEAD: list[tuple[int, weakref.ref[Surface]]] = []


def _prepare(surface: Surface) -> Prepared:
    try:
        conv = surface.to_bspline()
    except InvalidInput:
        conv = None
    inverse = None
    if conv is not None and conv.exact and conv.jacobian is None and conv.inverse_jacobian is None:
        inverse = _inverse_affine(surface, conv)
    size = float(surface.size())
    if conv is None or not np.isfinite(conv.max_error) or conv.max_error > APPROXIMATE_LIMIT * size:
        return Prepared(conv, inverse, None, None, size)
    h = hierarchy_of(conv.patches)
    return Prepared(conv, inverse, h, _flat(h), size)


def prepared(surface: Surface) -> Prepared:
    """The surface's ``Prepared`` search, built once per surface object and process: kept in a least
    recently used table of at most ``PREPARED_CACHE`` entries and ``PREPARED_CACHE_BYTES`` of arrays, keyed
    by the object's identity and checked by a weak reference (an entry whose surface was collected is
    dropped, never reused by a new object at the same address). Surfaces are frozen, so what is derived
    from one stays valid while it lives."""
    key = id(surface)
    with _CACHE_LOCK:
        while _DEAD:
            gone, gone_ref = _DEAD.pop()
            entry = _CACHE.get(gone)
            if entry is not None and entry[0] is gone_ref:
                del _CACHE[gone]
        hit = _CACHE.get(key)
        if hit is not None and hit[0]() is surface:
            _CACHE.move_to_end(key)
            return hit[1]
    out = _prepare(surface)
    try:
        ref: weakref.ref[Surface] = weakref.ref(surface, _forgetter(key))
    except TypeError:  # a surface that cannot be weakly referenced is not cached
        return out
    size = out.nbytes()
    if size > PREPARED_CACHE_BYTES:
        return out
    with _CACHE_LOCK:
        _CACHE[key] = (ref, out, size)
        _CACHE.move_to_end(key)
        held = sum(e[2] for e in _CACHE.values())
        while len(_CACHE) > PREPARED_CACHE or held > PREPARED_CACHE_BYTES:
            held -= _CACHE.popitem(last=False)[1][2]
    return out


def _forgetter(key: int) -> Any:
    """The weak reference's callback for ``key``: it only notes the key (a callback can run inside the table's
    lock, from a garbage collection there, so it takes no lock); ``prepared`` drops the noted entries."""
    dead = _DEAD

    def callback(ref: weakref.ref[Surface]) -> None:
        dead.append((key, ref))

    return callback


def project(surface: Surface, points: Any, hierarchy: Hierarchy | None = None) -> Projection:
    """Closest points on ``surface`` to each of ``points`` (k, 3): the global minimum of the distance over the
    whole parameter domain, boundaries included (the search is described in the module's docstring).

    Args:
        surface: any construction.
        points: (k, 3) finite query points.
        hierarchy: a precomputed ``hierarchy_of(conversion patches)``; by default the surface's own, built
            on its first projection and kept (``prepared``).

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
    prep = prepared(surface)
    conv, inverse = prep.conv, prep.inverse
    if conv is None or prep.hierarchy is None:
        return _sampled(surface, pts)
    if hierarchy is not None:
        patch, st, foot, dist = _search(hierarchy, pts, prep.size)
    else:
        patch, st, foot, dist = _search(prep.hierarchy, pts, prep.size, prep.flat)
    if not conv.exact:  # bounded on the approximation, carried back and polished on the construction's evaluator
        return _recovered(surface, pts, foot, dist, conv.max_error)
    if inverse is None:  # an exact conversion whose map is not affine (a triangle on a collapsed square)
        return _recovered(surface, pts, foot, dist)
    uv = np.empty((pts.shape[0], 2))
    for k in np.unique(patch):
        sel = patch == k
        uv[sel] = np.c_[st[sel], np.ones(int(sel.sum()))] @ inverse[int(k)]
    u, v = surface.check_params(uv[:, 0], uv[:, 1], clamp=True)
    return Projection(np.stack([u, v], axis=1), foot, dist, "bezier_bounds")
