"""Native certified triangulation of trimmed faces: every face of a model, within its loops, watertight.

What is guaranteed (the untrimmed mesher's certificate, ``mesher`` module docstring, carried to loops).

- **Grid.** Each face's patch is cut into its Bézier pieces and sub-pieces (``mesher._plan``: the same
  pieces, derivative bounds and per-piece counts). The face's grid is their tensor product: each
  column of pieces gets the largest count of its pieces along u, each row the largest along v, so the
  lines run through the whole patch and every cell lies inside one piece with a box no larger than the
  piece's own cells. A triangle inside one piece's parameter box ``W_s x W_t`` has chord error at most
  ``(M_ss W_s² + 2 M_st W_s W_t + M_tt W_t²) / 8`` (Filip, Magedson & Markot), computed per triangle.
- **Loops.** Each loop curve c (in the patch's parameters) is sampled so that the 3-D polyline through
  ``γ(t_i) = S(c(t_i))`` is within the deflection of the curve's 3-D image: ``|γ''| <= M_ss s'² +
  2 M_st |s' t'| + M_tt t'² + G_s |s''| + G_t |t''|`` with ``M`` the pieces' second-derivative bounds,
  ``G`` their first-derivative bounds (control nets; rational pieces by the same convex-combination
  argument as ``chord_constants``: ``w² S_s = w G_s - w_s G`` over ``w²``) and the curve's first and
  second derivative bounds (``w² c' = w P' - w' P``, ``w³ c'' = w² P'' - 2 w w' P' + (2 w'² - w w'') P``),
  taken over the pieces the curve's control hull meets; the chord bound ``|γ''| Δt² / 8`` then bounds
  every loop edge. The exact crossings of the curve with the grid lines are added to the samples
  (bisection, snapped onto the line), so consecutive samples share a closed cell and every loop edge
  is a triangle edge inside one cell.
- **Clipping.** A cell crossed by a loop is clipped exactly against the polygonal region: the loop's
  chains inside the cell and the cell's boundary between them (walked counterclockwise) bound the
  cell's part of the region, which is ear-clipped; every triangle lies inside its cell. No loop lies
  inside a single cell (a grid line is added through such a loop), so the parts have no holes. The
  triangles' parameter area equals the polygonal region's area (checked per face: a face that fails
  any check falls back, with its reason).
- **Watertight.** The model has no edge ids: loop curves whose 3-D images coincide within the model's
  tolerance at five parameter fractions (forward or reversed) are one edge; both sides get the union
  of their samples (as fractions of the curve's domain, reversed for the other side), and the matched
  vertices are welded (the bound adds the largest weld displacement).

``ModelMesh.bound`` is the largest of the triangle bounds, the loop chord bounds and the welds' moves
(plus rounding allowances): every mesh point lies within it of the surface point with the same
parameters, and every loop edge within it of the loop's 3-D image.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..core import _kernels
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput, SurfbridgeError
from ..core.model import Face, Loop, Model, affine_patch_map, signed_area
from ..core.surface import identity_map
from . import kernels
from .mesh import make_mesh, vertex_uv
from .mesher import (
    _ABS_MARGIN,
    DEFAULT_MAX_TRIANGLES,
    _check_budget,
    _check_deflection,
    _pole_normals,
    _subdivision,
    plan_each,
)

if TYPE_CHECKING:
    from .mesh import Trimesh

__all__ = [
    "ModelMesh",
    "mesh_model",
    "face_patch_map",
    "MATCH_TOLERANCE",
    "first_derivative_bounds",
]

#: shared edges are matched within the model's tolerance, or this x the model's size when it has none.
MATCH_TOLERANCE = 1e-6
#: loop points this close to the patch domain's edge (x its extent) are put on it.
_SNAP = 1e-9
#: loop samples this close to a grid line (x the lines' extent) are put on it (the move is in the bound).
_LINE_SNAP = 1e-10
#: the bisection of a grid-line crossing runs this many halvings.
_BISECT = 60
#: sample fractions of a loop curve closer than this are one sample.
_FRACTION_GAP = 1e-12
#: a loop curve whose five matching points coincide within this x the model's size is a pole, not an edge.
_DEGENERATE = 1e-12
#: relative allowance for rounding on derivative bounds.
_REL = 1e-9


# ============================================================ values
@dataclass(frozen=True, eq=False)
class ModelMesh:
    """Every face of a model meshed natively, or listed as fallen back with its reason.

    Attributes:
        faces: the face meshes (``meshing.mesh.make_mesh``), in model order (fallen-back faces absent), in
            the model's coordinates (the body's placement applied): ``faces`` counter-clockwise seen from
            the face's outside, ``vertex_normals`` the unit surface normals on the face's outside,
            ``visual.uv`` the vertices' parameters on the face's patch ``face_index`` (of
            ``face.surface.to_bspline().patches``); ``metadata``: ``mesher`` ``"native-trimmed"``,
            ``body``, ``face``, ``bound`` (the face's certified bound: triangles and loop edges),
            ``linear_deflection``, ``pieces`` (the Bézier pieces of its patches), ``face_index`` (m,) and
            ``vertex_id`` (n,), each vertex's index in its body's welded vertex set (shared edges share ids).
        bound: the certified deviation over every native face (``<= linear_deflection``).
        linear_deflection: the requested deflection.
        fallback: (body, face, reason) of every face the native mesher could not certify.
        free_edges: per body, edges used by one triangle only in the native faces' welded mesh.
    """

    faces: tuple[Trimesh, ...]
    bound: float
    linear_deflection: float
    fallback: tuple[tuple[int, int, str], ...] = ()
    free_edges: tuple[int, ...] = field(default_factory=tuple)

    @property
    def triangles(self) -> int:
        return int(sum(f.faces.shape[0] for f in self.faces))

    def merged(self) -> Trimesh:
        """The faces welded per body by ``vertex_id`` (one vertex per point of a shared edge), as one mesh:
        ``vertex_normals`` the faces' normals averaged at shared vertices (a crease's vertex gets the mean
        of its faces'), ``metadata["owner"]`` (m, 2) the (body, face) of each triangle, ``mesher``,
        ``bound`` and ``linear_deflection`` the model's."""
        verts, tris, nrms, owner = [], [], [], []
        base = 0
        for b in sorted({int(f.metadata["body"]) for f in self.faces}):
            faces = [f for f in self.faces if f.metadata["body"] == b]
            n = max((int(f.metadata["vertex_id"].max()) + 1 for f in faces if f.vertices.shape[0]), default=0)
            v = np.zeros((n, 3))
            nr = np.zeros((n, 3))
            for f in faces:
                vid = f.metadata["vertex_id"]
                v[vid] = f.vertices
                nr[vid] += f.vertex_normals
                tris.append(vid[f.faces] + base)
                owner.append(np.tile([b, int(f.metadata["face"])], (f.faces.shape[0], 1)))
            ln = np.linalg.norm(nr, axis=1)
            nrms.append(nr / np.where(ln > 0, ln, 1.0)[:, None])
            verts.append(v)
            base += n
        meta: dict[str, Any] = {
            "mesher": "native-trimmed",
            "bound": self.bound,
            "linear_deflection": self.linear_deflection,
        }
        if not verts:
            empty = np.zeros((0, 3), np.int64)
            return make_mesh(np.zeros((0, 3)), empty, None, owner=np.zeros((0, 2), np.int64), **meta)
        return make_mesh(
            np.concatenate(verts), np.concatenate(tris), np.concatenate(nrms), owner=np.concatenate(owner), **meta
        )


class _Fallback(Exception):
    """A face the native mesher cannot certify (its reason)."""


# ============================================================ Bernstein helpers
def _bmul(f: np.ndarray, g: np.ndarray, axes: int) -> np.ndarray:
    """Product of batched Bernstein polynomials along the first ``axes`` axes after the batch axis.

    ``f`` (N, a+1[, b+1], C) and ``g`` (N, c+1[, d+1], C) -> (N, a+c+1[, b+d+1], C) (Farin, the product rule
    ``h_k = Σ C(a,i) C(c,k-i) / C(a+c,k) f_i g_(k-i)`` in each direction)."""
    da = [f.shape[1 + k] - 1 for k in range(axes)]
    dc = [g.shape[1 + k] - 1 for k in range(axes)]
    tail = np.broadcast_shapes(f.shape[1 + axes :], g.shape[1 + axes :])
    out = np.zeros((f.shape[0], *[a + c + 1 for a, c in zip(da, dc, strict=True)], *tail))
    coef = [_product_weights(a, c) for a, c in zip(da, dc, strict=True)]
    if axes == 1:
        for i in range(da[0] + 1):
            w = coef[0][i][None, :, None]
            out[:, i : i + dc[0] + 1] += w * f[:, i : i + 1] * g
        return out
    for i in range(da[0] + 1):
        for j in range(da[1] + 1):
            w = (coef[0][i][:, None] * coef[1][j][None, :])[None, :, :, None]
            out[:, i : i + dc[0] + 1, j : j + dc[1] + 1] += w * f[:, i : i + 1, j : j + 1] * g
    return out


@functools.lru_cache(maxsize=256)
def _product_weights(a: int, c: int) -> np.ndarray:
    """(a+1, c+1): C(a, i) C(c, k) / C(a+c, i+k), the Bernstein product's weights."""
    out = np.array(
        [[math.comb(a, i) * math.comb(c, k) / math.comb(a + c, i + k) for k in range(c + 1)] for i in range(a + 1)]
    )
    out.setflags(write=False)
    return out


def _diff(c: np.ndarray, axis: int) -> np.ndarray:
    """The derivative's Bernstein coefficients along ``axis`` (degree n -> n - 1; degree 0 -> zero)."""
    n = c.shape[axis] - 1
    if n == 0:
        return np.zeros_like(c)
    return n * np.diff(c, axis=axis)


def _elevate(c: np.ndarray, axis: int, times: int) -> np.ndarray:
    """Degree elevation along ``axis`` (exact)."""
    for _ in range(times):
        x = np.moveaxis(c, axis, 0)
        n = x.shape[0] - 1
        i = np.arange(n + 2, dtype=np.float64).reshape((-1,) + (1,) * (x.ndim - 1)) / (n + 1)
        lo = np.concatenate([np.zeros_like(x[:1]), x])
        hi = np.concatenate([x, np.zeros_like(x[:1])])
        c = np.moveaxis(i * lo + (1.0 - i) * hi, 0, axis)
    return c


def _sum1(*terms: np.ndarray) -> np.ndarray:
    """Sum of batched 1-D Bernstein polynomials of different degrees (each elevated to the highest)."""
    top = max(t.shape[1] for t in terms)
    return sum((_elevate(t, 1, top - t.shape[1]) for t in terms), np.zeros((terms[0].shape[0], top, terms[0].shape[2])))


def _ratio_bound(num: np.ndarray, den: np.ndarray, axes: tuple[int, ...]) -> np.ndarray:
    """max_k |num_k| / den_k over ``axes`` (num's last axis is the vector): a bound on |num / den| when
    every den_k > 0 (a convex combination of the ratios)."""
    if not np.all(den > 0.0):
        raise _Fallback("weights too close to zero to bound the derivatives")
    r = np.linalg.norm(num, axis=-1) / den
    return r.max(axis=axes) * (1.0 + _REL)


def first_derivative_bounds(nets: np.ndarray, rational: bool) -> np.ndarray:
    """Bounds on |S_s| and |S_t| over Bézier pieces, in each piece's [0, 1]² parameters.

    Args:
        nets: (N, p+1, q+1, 4) homogeneous nets.
        rational: False when every weight is 1.

    Returns:
        (N, 2): ``G_s, G_t`` with ``|S_s| <= G_s`` and ``|S_t| <= G_t`` over each piece.
    """
    h = np.asarray(nets, dtype=np.float64)
    w = h[..., 3:4]
    centre = (h[..., :3] / w).mean(axis=(1, 2))
    g = h[..., :3] - centre[:, None, None, :] * w
    out = np.empty((h.shape[0], 2))
    for k, axis in enumerate((1, 2)):
        if not rational:
            out[:, k] = np.linalg.norm(_diff(g, axis), axis=-1).max(axis=(1, 2)) * (1.0 + _REL)
            continue
        num = _bmul(w, _diff(g, axis), 2) - _bmul(_diff(w, axis), g, 2)
        if h.shape[axis] > 1:
            num = _elevate(num, axis, 1)
        out[:, k] = _ratio_bound(num, _bmul(w, w, 2)[..., 0], (1, 2))
    return out


def _curve_bounds(seg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bounds on |c'| and |c''| per component over homogeneous 2-D Bézier segments (M, d+1, 3) in [0, 1].

    Returns:
        (M, 2) first-derivative bounds (|u'|, |v'|) and (M, 2) second-derivative bounds.
    """
    p, w = seg[..., :2], seg[..., 2:3]
    p1, w1 = _diff(p, 1), _diff(w, 1)
    p2, w2 = _diff(p1, 1), _diff(w1, 1)
    n1 = _sum1(_bmul(w, p1, 1), -_bmul(w1, p, 1))
    d1 = _bmul(w, w, 1)
    n2 = _sum1(
        _bmul(d1, p2, 1),
        -2.0 * _bmul(_bmul(w, w1, 1), p1, 1),
        _bmul(_sum1(2.0 * _bmul(w1, w1, 1), -_bmul(w, w2, 1)), p, 1),
    )
    d2 = _bmul(d1, w, 1)
    n1 = _elevate(n1, 1, (d1.shape[1] - 1) - (n1.shape[1] - 1))
    n2 = _elevate(n2, 1, (d2.shape[1] - 1) - (n2.shape[1] - 1))
    if not (np.all(d1 > 0) and np.all(d2 > 0)):
        raise _Fallback("a loop curve's weights are too close to zero to bound it")
    b1 = (np.abs(n1) / d1).max(axis=1) * (1.0 + _REL)
    b2 = (np.abs(n2) / d2).max(axis=1) * (1.0 + _REL)
    return b1, b2


# ============================================================ faces -> patch regions
def face_patch_map(face: Face) -> tuple[BSplineSurface, np.ndarray, np.ndarray]:
    """(patch, A, b) with patch (s, t) = A (u, v) + b for a face with loops (one patch, affine map).

    Raises:
        InvalidInput: ``multi_patch_trimmed_face`` or ``loops_need_affine_map`` (as the OCCT door's builder).
    """
    conv = face.surface.to_bspline()
    if len(conv.patches) != 1:
        raise InvalidInput(
            f"a face with loops needs a surface converted to one patch; {face.surface.kind} gives {len(conv.patches)}",
            code="multi_patch_trimmed_face",
        )
    a, b = affine_patch_map(face, conv)
    return conv.patches[0], a, b


def _orientation(face: Face, conv: Any, k: int) -> float:
    """sign(det d(patch k)/d(construction)) at a construction point mapping into patch k (+1 if none)."""
    if conv.param_map is identity_map:
        return 1.0
    (u0, u1), (v0, v1) = face.surface.domain()
    uu, vv = np.meshgrid(np.linspace(u0, u1, 11)[1:-1], np.linspace(v0, v1, 11)[1:-1], indexing="ij")
    u, v = uu.ravel(), vv.ravel()
    idx = np.asarray(conv.param_map(u, v)[0]).ravel()
    hit = np.flatnonzero(idx == k)
    if hit.size == 0:
        return 1.0
    i = int(hit[0])
    h = 1e-6 * max(u1 - u0, v1 - v0)
    kk, s, t = (
        np.asarray(a, dtype=np.float64).ravel()
        for a in conv.param_map(np.array([u[i], u[i] + h, u[i]]), np.array([v[i], v[i], v[i] + h]))
    )
    if np.any(kk != k):
        return 1.0
    return -1.0 if (s[1] - s[0]) * (t[2] - t[0]) - (s[2] - s[0]) * (t[1] - t[0]) < 0 else 1.0


def _line(a: Sequence[float], b: Sequence[float]) -> BSplineCurve:
    return BSplineCurve.bezier([[a[0], a[1], 0.0], [b[0], b[1], 0.0]])


def _domain_curves(s: BSplineSurface) -> list[BSplineCurve]:
    (u0, u1), (v0, v1) = s.domain()
    c = [(u0, v0), (u1, v0), (u1, v1), (u0, v1), (u0, v0)]
    return [_line(a, b) for a, b in zip(c[:-1], c[1:], strict=True)]


def _mapped(c: BSplineCurve, a: np.ndarray, b: np.ndarray) -> BSplineCurve:
    if not b.any() and np.array_equal(a, np.eye(2)):
        return c
    poles = np.zeros_like(c.poles)
    poles[:, :2] = c.poles[:, :2] @ a.T + b
    return BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights)


@dataclass
class _Curve:
    """One loop curve of a region, clamped on [0, 1] (fractions), as homogeneous 2-D Bézier segments."""

    region: int
    loop: int
    seg: np.ndarray  # (S, D+1, 3) homogeneous (u w, v w, w), padded to the model's common degree
    breaks: np.ndarray  # (S+1,) fractions
    need: np.ndarray  # fractions the loop's chord bound needs (sorted, 0 and 1 included)
    chord: float = 0.0  # the largest loop chord bound over its samples
    ends3: np.ndarray = field(default_factory=lambda: np.zeros((5, 3)))


@dataclass
class _Region:
    """One patch of one face with its loops in the patch's parameters."""

    body: int
    face: int
    patch: BSplineSurface
    flip: bool
    loops: list[list[int]]  # curve indices per loop (outer first, counterclockwise)
    patch_index: int = 0  # the patch's index in the face's conversion
    nets: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (P, p+1, q+1, 4)
    ub: np.ndarray = field(default_factory=lambda: np.zeros(0))  # fine piece breaks
    vb: np.ndarray = field(default_factory=lambda: np.zeros(0))
    consts: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (P, 3)
    gconst: np.ndarray = field(default_factory=lambda: np.zeros(0))  # (P, 2)
    U: np.ndarray = field(default_factory=lambda: np.zeros(0))  # grid lines
    V: np.ndarray = field(default_factory=lambda: np.zeros(0))
    domain: tuple[float, ...] | None = None  # (u0, u1, v0, v1), the patch's


def _regions_of(face: Face, b: int, f: int) -> list[tuple[BSplineSurface, bool, list[list[BSplineCurve]]]]:
    """(patch, flip, loops in patch parameters: outer counterclockwise, holes clockwise) per patch of a face."""
    conv = face.surface.to_bspline()
    if face.outer is None and not face.holes:
        return [
            (p, face.reversed != (_orientation(face, conv, k) < 0), [_domain_curves(p)])
            for k, p in enumerate(conv.patches)
        ]
    patch, a, off = face_patch_map(face)
    det = float(np.linalg.det(a))
    loops: list[Loop | None] = [face.outer, *face.holes]
    out: list[list[BSplineCurve]] = []
    for loop in loops:
        if loop is None:
            out.append(_domain_curves(patch))
            continue
        curves = [_mapped(c, a, off) for c in loop.curves]
        if det < 0:
            curves = [Loop((c,)).reversed().curves[0] for c in reversed(curves)]
        out.append(curves)
    return [(patch, face.reversed != (det < 0), out)]


# ============================================================ evaluation helpers
def _piece_of(r: _Region, uv: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(piece index, s, t) of patch parameters on the region's fine pieces (piece = a * B + b)."""
    na, nb = r.ub.size - 1, r.vb.size - 1
    a = np.minimum(np.maximum(np.searchsorted(r.ub, uv[:, 0], side="right") - 1, 0), na - 1)
    b = np.minimum(np.maximum(np.searchsorted(r.vb, uv[:, 1], side="right") - 1, 0), nb - 1)
    s = (uv[:, 0] - r.ub[a]) / (r.ub[a + 1] - r.ub[a])
    t = (uv[:, 1] - r.vb[b]) / (r.vb[b + 1] - r.vb[b])
    return a * nb + b, np.minimum(np.maximum(s, 0.0), 1.0), np.minimum(np.maximum(t, 0.0), 1.0)


def _surface_points(r: _Region, uv: np.ndarray, normals: bool) -> tuple[np.ndarray, np.ndarray]:
    piece, s, t = _piece_of(r, uv)
    xyz = np.empty((uv.shape[0], 3))
    nrm = np.empty((uv.shape[0] if normals else 0, 4))
    kernels.bezier_points(r.nets, _kernels.c64(piece, np.int64), _kernels.c64(s), _kernels.c64(t), xyz, nrm)
    return xyz, nrm


def _curves_uv(curves: list[_Curve], ids: Sequence[int], fr: Sequence[np.ndarray]) -> list[np.ndarray]:
    """``_curve_uv`` of several curves at once (one ``kernels.curves_points`` call per degree): the points
    of curve ``ids[i]`` at its fractions ``fr[i]``."""
    out: list[np.ndarray] = [np.zeros((0, 2))] * len(ids)
    by_degree: dict[int, list[int]] = {}
    for i, ci in enumerate(ids):
        by_degree.setdefault(curves[ci].seg.shape[1], []).append(i)
    for group in by_degree.values():
        cs = [curves[ids[i]] for i in group]
        sizes = [fr[i].size for i in group]
        pts = np.empty((sum(sizes), 2))
        kernels.curves_points(
            _kernels.c64(np.concatenate([c.seg for c in cs])),
            _offsets([c.seg.shape[0] for c in cs]),
            _kernels.c64(np.concatenate([c.breaks for c in cs])),
            _offsets([c.breaks.size for c in cs]),
            _kernels.c64(np.concatenate([fr[i] for i in group])),
            _offsets(sizes),
            pts,
        )
        for i, part in zip(group, np.split(pts, np.cumsum(sizes)[:-1]), strict=True):
            out[i] = part
    return out


def _curve_uv(c: _Curve, f: np.ndarray) -> np.ndarray:
    k = np.clip(np.searchsorted(c.breaks, f, side="right") - 1, 0, c.seg.shape[0] - 1)
    t = (f - c.breaks[k]) / (c.breaks[k + 1] - c.breaks[k])
    out = np.empty((f.size, 2))
    kernels.curve_points(c.seg, _kernels.c64(k, np.int64), _kernels.c64(np.clip(t, 0.0, 1.0)), out)
    return out


# ============================================================ the mesher
def mesh_model(
    model: Model,
    linear_deflection: float,
    max_triangles: int | None = DEFAULT_MAX_TRIANGLES,
    tolerance: float | None = None,
) -> ModelMesh:
    """Triangulate every face of ``model`` within its loops, certified and watertight (module docstring).

    Args:
        model: the model.
        linear_deflection: the guaranteed maximum deviation, model units (> 0).
        max_triangles: refuse when the native faces would have more triangles (None: no limit).
        tolerance: the distance within which loop curves of two faces are one edge; default the model's
            tolerance, else ``MATCH_TOLERANCE`` x the model's size.

    Returns:
        The per-face meshes, the bound, and the faces that fell back (index and reason).

    Raises:
        InvalidInput: ``bad_deflection`` or ``triangle_budget`` (field ``mesh.linear_deflection``).
    """
    d = _check_deflection(linear_deflection)
    size = max(model.size(), 1e-300)
    tol = float(tolerance) if tolerance is not None else (model.tolerance or MATCH_TOLERANCE * size)
    # the welds may move a vertex by up to the matching tolerance: the grid and the loops get the rest
    target = (d - tol - 4 * _ABS_MARGIN * size) * (1.0 - 1e-9)
    fallback: list[tuple[int, int, str]] = []
    if target <= 0.25 * d:
        return ModelMesh(
            (),
            math.nan,
            d,
            tuple(
                (b, f, f"the model's tolerance {tol:.3g} leaves no room for the deflection {d:.3g}")
                for b, f, _ in model.faces()
            ),
            (),
        )
    faces_out: list[Trimesh] = []
    worst = 0.0
    free: list[int] = []
    total = 0
    for b, body in enumerate(model.bodies):
        res = _mesh_body(body, b, target, size, tol, fallback)
        for fm in res[0]:
            total += fm.faces.shape[0]
            _check_budget(total, max_triangles)
        faces_out.extend(res[0])
        worst = max(worst, res[1])
        free.append(res[2])
    bound = worst * (1.0 + 1e-12) + _ABS_MARGIN * size if faces_out else math.nan
    placed = [_placed(fm, model.bodies[int(fm.metadata["body"])].placement, d) for fm in faces_out]
    return ModelMesh(tuple(placed), bound, d, tuple(fallback), tuple(free))


def _placed(fm: Trimesh, m: np.ndarray | None, d: float) -> Trimesh:
    """The face mesh in the model's coordinates, with the requested deflection in its metadata."""
    meta = {**fm.metadata, "linear_deflection": d}
    v, nrm = np.asarray(fm.vertices), np.asarray(fm.vertex_normals)
    if m is not None:
        r, t = m[:3, :3], m[:3, 3]
        v = v @ r.T + t
        nrm = nrm @ np.linalg.inv(r)  # normals transform by the inverse transpose
        ln = np.linalg.norm(nrm, axis=1)
        nrm = nrm / np.where(ln > 0, ln, 1.0)[:, None]
    return make_mesh(v, np.asarray(fm.faces), nrm, vertex_uv(fm), **meta)


def _mesh_body(
    body: Any, b: int, target: float, size: float, tol: float, fallback: list[tuple[int, int, str]]
) -> tuple[list[Trimesh], float, int]:
    """The native faces of one body, welded along their shared edges; (faces, worst bound, free edges)."""
    regions: list[_Region] = []
    curves: list[_Curve] = []
    failed: set[int] = set()
    pending: list[_Region] = []
    pending_loops: list[list[list[BSplineCurve]]] = []
    for f, face in enumerate(body.faces):
        try:
            of_face = _regions_of(face, b, f)
        except (_Fallback, SurfbridgeError) as exc:
            fallback.append((b, f, str(exc)))
            failed.add(f)
            continue
        for k, (patch, flip, loops) in enumerate(of_face):
            pending.append(_Region(b, f, patch, flip, [], patch_index=k))
            pending_loops.append(loops)
    reasons = _plan_regions(pending, target)
    planned = [i for i, why in enumerate(reasons) if why is None]
    made = _make_curves([pending[i] for i in planned], [pending_loops[i] for i in planned], target)
    for i, mk in zip(planned, made, strict=True):
        if isinstance(mk, str):
            reasons[i] = mk
    for r, why in zip(pending, reasons, strict=True):  # a face falls back with its first region's reason
        if why is not None and r.face not in failed:
            fallback.append((b, r.face, why))
            failed.add(r.face)
    for i, mk in zip(planned, made, strict=True):
        r = pending[i]
        if r.face in failed or isinstance(mk, str):
            continue
        for made_curve in mk:
            made_curve.region = len(regions)
        for li in range(len(pending_loops[i])):
            r.loops.append([len(curves) + k for k, c in enumerate(mk) if c.loop == li])
        curves.extend(mk)
        regions.append(r)
    _split_lonely_loops(regions, curves)
    if not regions:
        return [], 0.0, 0
    # ---------------------------------------------------------------- shared edges
    pairs = _match_curves(curves, regions, tol, size)
    try:
        groups = _sample_sets(curves, regions, pairs)
    except _Fallback as exc:
        fallback.extend((b, f, str(exc)) for f in sorted({r.face for r in regions} - failed))
        return [], 0.0, 0
    # ---------------------------------------------------------------- each region
    out_regions: list[tuple[_Region, dict[str, Any], float]] = []
    every = list(range(len(curves)))
    flat = _curves_uv_clipped(curves, regions, every, groups)
    curve_uv = np.split(flat, np.cumsum([g.size for g in groups])[:-1])
    for r in regions:
        if r.face in failed:
            continue
        try:
            out_regions.append((r, *_mesh_region(r, curves, groups, curve_uv, size)))
        except _Fallback as exc:
            fallback.append((b, r.face, str(exc)))
            failed.add(r.face)
    out_regions = [x for x in out_regions if x[0].face not in failed]
    # ---------------------------------------------------------------- weld by the matched samples
    offsets: dict[int, int] = {}
    n = 0
    for r, m, _ in out_regions:
        offsets[id(r)] = n
        n += m["xyz"].shape[0]
    parent = np.arange(n)
    xyz_all = np.concatenate([m["xyz"] for _, m, _ in out_regions]) if out_regions else np.zeros((0, 3))
    where: dict[int, np.ndarray] = {}  # curve -> global vertex ids of its samples
    for r, m, _ in out_regions:
        for ci, ids in m["curve_vids"].items():
            where[ci] = ids + offsets[id(r)]
    moved = 0.0
    links: list[tuple[np.ndarray, np.ndarray]] = []
    for i, j, rev in pairs:
        if i in where and j in where:
            a, bb = where[i], where[j][::-1] if rev else where[j]
            if a.size == bb.size:
                links.append((a, bb))
    for ci, ids in where.items():  # a degenerate curve (a pole) is one vertex
        e3 = curves[ci].ends3
        if ids.size and np.abs(e3 - e3[0]).max() <= _DEGENERATE * size:
            links.append((ids, np.full(ids.size, ids[0])))
    for r, m, _ in out_regions:  # exact duplicates inside a face (a loop sample on a grid node)
        base = offsets[id(r)]
        _, first, inv = np.unique(m["uv"], axis=0, return_index=True, return_inverse=True)
        links.append((base + np.arange(m["uv"].shape[0]), base + first[inv.ravel()]))
    if links:
        a = np.concatenate([x for x, _ in links])
        c = np.concatenate([y for _, y in links])
        parent = _union(n, a, c)
        moved = float(np.linalg.norm(xyz_all - xyz_all[parent], axis=1).max()) if n else 0.0
    _, vid = np.unique(parent, return_inverse=True)
    vid = vid.ravel()
    faces: dict[int, list[tuple[_Region, dict[str, Any]]]] = {}
    worst = 0.0
    for r, m, bnd in out_regions:
        faces.setdefault(r.face, []).append((r, m))
        worst = max(worst, bnd)
    worst += moved
    result = []
    all_tris = []
    for f in sorted(faces):
        parts = faces[f]
        vs, ts, ns, uvs, ids, owner = [], [], [], [], [], []
        base = 0
        fb = 0.0
        n_pieces = 0
        for r, m in parts:
            off = offsets[id(r)]
            g = vid[off : off + m["xyz"].shape[0]]
            tri = m["tris"]
            keep = (g[tri[:, 0]] != g[tri[:, 1]]) & (g[tri[:, 1]] != g[tri[:, 2]]) & (g[tri[:, 2]] != g[tri[:, 0]])
            vs.append(xyz_all[parent[off : off + m["xyz"].shape[0]]])
            ts.append(tri[keep] + base)
            ns.append(m["normals"])
            uvs.append(m["uv"])
            ids.append(g)
            owner.append(np.full(int(keep.sum()), r.patch_index, dtype=np.int64))
            base += m["xyz"].shape[0]
            fb = max(fb, float(m["bound"]))
            n_pieces += int(r.nets.shape[0])
        vertex_id = np.concatenate(ids)
        faces_tri = np.concatenate(ts)
        result.append(
            make_mesh(
                np.concatenate(vs),
                faces_tri,
                np.concatenate(ns),
                np.concatenate(uvs),
                mesher="native-trimmed",
                body=b,
                face=f,
                bound=fb + moved,
                pieces=n_pieces,
                face_index=np.concatenate(owner),
                vertex_id=vertex_id,
            )
        )
        all_tris.append(vertex_id[faces_tri])
    from .mesher import free_edges

    nfree = free_edges(np.concatenate(all_tris))[0] if all_tris else 0
    return result, worst, nfree


def _union(n: int, a: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Representatives (the smallest id) of the classes joined by the pairs (a_k, c_k)."""
    parent = np.arange(n)
    a, c = a.astype(np.int64), c.astype(np.int64)
    while True:
        pa, pc = parent[a], parent[c]
        lo = np.minimum(pa, pc)
        changed = np.any(pa != pc)
        np.minimum.at(parent, pa, lo)
        np.minimum.at(parent, pc, lo)
        parent = parent[parent]
        while True:
            nxt = parent[parent]
            if np.array_equal(nxt, parent):
                break
            parent = nxt
        if not changed:
            return parent


# ============================================================ planning
def _plan_regions(regions: list[_Region], target: float) -> list[str | None]:
    """Every region's fine pieces, their bounds and the tensor-product grid lines (``mesher.plan_each``: the
    second-derivative bounds per (degrees, rational) group of patches, the first-derivative bounds per
    group of fine nets); per region None, or the reason it cannot be planned."""
    out: list[str | None] = [None] * len(regions)
    plans = plan_each([r.patch for r in regions], target)
    groups: dict[tuple[int, ...], list[int]] = {}
    for i, (r, plan) in enumerate(zip(regions, plans, strict=True)):
        if isinstance(plan, str):
            out[i] = plan
            continue
        fine, counts, consts = plan
        na, nb = fine.nets.shape[:2]
        r.nets = _kernels.c64(fine.nets.reshape(na * nb, *fine.nets.shape[2:]))
        r.ub, r.vb = np.asarray(fine.u_breaks, float), np.asarray(fine.v_breaks, float)
        r.consts = _kernels.c64(consts)
        if not (np.all(np.isfinite(counts)) and np.all(np.isfinite(r.consts))):
            out[i] = "the surface's derivative bounds are not finite"
            continue
        k = counts.reshape(na, nb, 2)
        ku = k[:, :, 0].max(axis=1).astype(np.int64)
        kv = k[:, :, 1].max(axis=0).astype(np.int64)
        r.U = _lines(r.ub, ku)
        r.V = _lines(r.vb, kv)
        groups.setdefault((*r.nets.shape[1:3], int(fine.rational)), []).append(i)
    for (_, _, rational), ids in groups.items():
        try:
            g = first_derivative_bounds(np.concatenate([regions[i].nets for i in ids]), bool(rational))
        except _Fallback:
            g = None
        at = 0
        for i in ids:
            n = regions[i].nets.shape[0]
            if g is None:
                try:
                    regions[i].gconst = first_derivative_bounds(regions[i].nets, bool(rational))
                except _Fallback as exc:
                    out[i] = str(exc)
            else:
                regions[i].gconst = g[at : at + n]
            at += n
    return out


def _split_lonely_loops(regions: list[_Region], curves: list[_Curve]) -> None:
    """A grid line (along v, at the middle of its u range) through each loop whose u range holds no grid
    line: then every loop crosses a cell boundary, so it falls into chains from boundary to boundary and
    each cell's part of the region has no hole. (Every region's loops evaluated at once.)"""
    every = [c for r in regions for ids in r.loops for c in ids]
    pts = _curves_uv(curves, every, [curves[c].need for c in every])
    at = 0
    for r in regions:
        for ids in r.loops:
            uv = _clip_domain(r, np.concatenate(pts[at : at + len(ids)]))
            at += len(ids)
            lo, hi = float(uv[:, 0].min()), float(uv[:, 0].max())
            if not np.any((r.U > lo) & (r.U < hi)) and hi > lo:
                r.U = np.unique(np.append(r.U, 0.5 * (lo + hi)))


def _lines(breaks: np.ndarray, counts: np.ndarray) -> np.ndarray:
    parts = [breaks[i] + (breaks[i + 1] - breaks[i]) * np.arange(counts[i]) / counts[i] for i in range(counts.size)]
    return np.append(np.concatenate(parts), breaks[-1])


def _segments(c: BSplineCurve) -> tuple[np.ndarray, np.ndarray]:
    """A loop curve's homogeneous 2-D Bézier segments (S, p+1, 3) and their breaks as fractions of its domain."""
    p = c.degree
    if not (c.mults[0] == p + 1 and c.mults[-1] == p + 1):
        c = c.reparametrized(0.0, 1.0)
    w = np.ones(c.poles.shape[0]) if c.weights is None else c.weights
    h = np.stack([c.poles[:, 0] * w, c.poles[:, 1] * w, w], axis=1)
    seg = np.empty((c.knots.size - 1, p + 1, 3))
    kernels.bezier_segments(_kernels.c64(c.flat), p, _kernels.c64(h), seg)
    a, b = float(c.knots[0]), float(c.knots[-1])
    breaks = (np.asarray(c.knots, float) - a) / (b - a)
    breaks[0], breaks[-1] = 0.0, 1.0
    return seg, breaks


def _make_curves(
    regions: list[_Region], loops: list[list[list[BSplineCurve]]], target: float
) -> list[list[_Curve] | str]:
    """Per region its loop curves with the fractions their chord bounds need, or the reason it has none.

    Each (region, degree) cuts its segments into m parts (more where their hulls meet more pieces); the
    parts' derivative bounds are taken in one batch per (degree, m) over every region, and their sample
    counts per (region, degree) against the region's pieces."""
    out: list[list[_Curve] | str] = [[] for _ in regions]
    made: list[list[tuple[int, np.ndarray, np.ndarray]]] = []
    for i, lps in enumerate(loops):
        try:
            made.append([(li, *_segments(c)) for li, loop in enumerate(lps) for c in loop])
        except SurfbridgeError as exc:
            made.append([])
            out[i] = str(exc)
    need: list[list[np.ndarray]] = [[np.zeros(0)] * len(m) for m in made]
    chords: list[list[float]] = [[0.0] * len(m) for m in made]
    # jobs: (region, degree, the region's curves of that degree, their segments, m)
    jobs: dict[tuple[int, int], list[tuple[int, list[int], np.ndarray, int]]] = {}
    for i, (r, mk) in enumerate(zip(regions, made, strict=True)):
        if isinstance(out[i], str):
            continue
        for p in sorted({seg.shape[1] - 1 for _, seg, _ in mk}):
            ids = [k for k, (_, seg, _) in enumerate(mk) if seg.shape[1] - 1 == p]
            seg = np.concatenate([mk[k][1] for k in ids])
            hull = seg[:, :, :2] / seg[:, :, 2:3]
            ia = np.searchsorted(r.ub, np.stack([hull[..., 0].min(1), hull[..., 0].max(1)], 1), side="right")
            ib = np.searchsorted(r.vb, np.stack([hull[..., 1].min(1), hull[..., 1].max(1)], 1), side="right")
            m = int(min(8, int(((ia[:, 1] - ia[:, 0]) + (ib[:, 1] - ib[:, 0])).max()) + 1))
            jobs.setdefault((p, m), []).append((i, ids, seg, m))
    for (p, m), group in jobs.items():
        mat = _subdivision(p, m)
        subs = [np.einsum("mij,sjc->smic", mat, seg).reshape(-1, p + 1, 3) for _, _, seg, _ in group]
        try:
            bounds: list[tuple[np.ndarray, np.ndarray] | None] = []
            b1, b2 = _curve_bounds(np.concatenate(subs))
            at = 0
            for sub in subs:
                bounds.append((b1[at : at + sub.shape[0]], b2[at : at + sub.shape[0]]))
                at += sub.shape[0]
        except _Fallback:
            bounds = []
            for (i, _, _, _), sub in zip(group, subs, strict=True):
                try:
                    bounds.append(_curve_bounds(sub))
                except _Fallback as exc:
                    bounds.append(None)
                    out[i] = str(exc)
        for (i, ids, seg, _), sub, bb in zip(group, subs, bounds, strict=True):
            if bb is None or isinstance(out[i], str):
                continue
            r, mk = regions[i], made[i]
            lo_b = np.concatenate([mk[k][2][:-1] for k in ids])
            hi_b = np.concatenate([mk[k][2][1:] for k in ids])
            pts = sub[:, :, :2] / sub[:, :, 2:3]
            n = np.empty(sub.shape[0], dtype=np.int64)
            chord = np.empty(sub.shape[0])
            kernels.loop_counts(
                _kernels.c64(pts.min(axis=1)), _kernels.c64(pts.max(axis=1)), _kernels.c64(bb[0]),
                _kernels.c64(bb[1]), r.ub, r.vb, r.consts, r.gconst, float(target), n, chord,
            )  # fmt: skip
            if np.any(n == 0):
                out[i] = "a loop curve would need more than a million samples"
                continue
            j = np.tile(np.arange(m), seg.shape[0])
            a = np.repeat(lo_b, m) + np.repeat(hi_b - lo_b, m) * j / m
            b = np.repeat(lo_b, m) + np.repeat(hi_b - lo_b, m) * (j + 1) / m
            q = np.repeat(np.arange(n.size), n)
            local = np.arange(q.size) - (np.cumsum(n) - n)[q]
            fr = a[q] + (b[q] - a[q]) * local / n[q]
            # each curve's parts are consecutive, and so are their fractions
            starts = _offsets([mk[k][1].shape[0] * m for k in ids])[:-1]
            per_curve = np.add.reduceat(n, starts)
            worst = np.maximum.reduceat(chord, starts)
            for k, part, ch in zip(ids, np.split(fr, np.cumsum(per_curve)[:-1]), worst.tolist(), strict=True):
                need[i][k] = np.unique(np.append(part, 1.0))
                chords[i][k] = float(ch)
    for i, mk in enumerate(made):
        if not isinstance(out[i], str):
            out[i] = [
                _Curve(-1, li, _kernels.c64(seg), _kernels.c64(breaks), need[i][k], chords[i][k])
                for k, (li, seg, breaks) in enumerate(mk)
            ]
    return out


# ============================================================ shared edges
def _match_curves(curves: list[_Curve], regions: list[_Region], tol: float, size: float) -> list[tuple[int, int, bool]]:
    """Pairs (i, j, reversed) of loop curves whose 3-D images coincide within ``tol`` at five fractions.

    A curve is degenerate (a pole, no edge) only when its five points coincide within ``_DEGENERATE`` x
    the model's size: a curve shorter than the tolerance is still an edge. Each curve takes the candidate
    with the smallest deviation (forward or reversed), so short curves near each other are not swapped."""
    f = np.linspace(0.0, 1.0, 5)
    pts = np.empty((len(curves), 5, 3))
    by_region: dict[int, list[int]] = {}
    for i, c in enumerate(curves):
        by_region.setdefault(c.region, []).append(i)
    uv_all = _curves_uv_clipped(curves, regions, range(len(curves)), [f] * len(curves)).reshape(-1, 5, 2)
    for ri, ids in by_region.items():
        uv = uv_all[ids].reshape(-1, 2)
        pts[ids] = _surface_points(regions[ri], uv, False)[0].reshape(len(ids), 5, 3)
    for i, c in enumerate(curves):
        c.ends3 = pts[i]
    live = np.flatnonzero(np.abs(pts - pts[:, :1]).max(axis=(1, 2)) > _DEGENERATE * size)
    out: list[tuple[int, int, bool]] = []
    if live.size < 2:
        return out
    # candidates: curves whose middle points fall in neighbouring cells of side 64 tol (the middle point is
    # the same sample forward and reversed), every pair once, found by sorted cell keys
    cell = np.floor(pts[live, 2] / (64.0 * tol + 1e-300)).astype(np.int64)
    cell -= cell.min(axis=0) - 1
    span = int(cell.max()) + 2
    key = (cell[:, 0] * span + cell[:, 1]) * span + cell[:, 2]
    order = np.argsort(key, kind="stable")
    sk = key[order]
    ii, jj = [], []
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            for dz in (-1, 0, 1):
                nk = key + (dx * span + dy) * span + dz
                lo, hi = np.searchsorted(sk, nk, side="left"), np.searchsorted(sk, nk, side="right")
                cnt = hi - lo
                a = np.repeat(np.arange(live.size), cnt)
                b = order[np.repeat(lo, cnt) + (np.arange(a.size) - np.repeat(np.cumsum(cnt) - cnt, cnt))]
                ii.append(a)
                jj.append(b)
    a, b = np.concatenate(ii), np.concatenate(jj)
    a, b = live[a[a < b]], live[b[a < b]]
    fwd = np.abs(pts[b] - pts[a]).max(axis=(1, 2))
    rev = np.abs(pts[b][:, ::-1] - pts[a]).max(axis=(1, 2))
    dev = np.minimum(fwd, rev)
    ok = np.flatnonzero(dev <= tol)
    found = sorted(zip(dev[ok].tolist(), a[ok].tolist(), b[ok].tolist(), (rev[ok] < fwd[ok]).tolist(), strict=True))
    used: set[int] = set()
    for _, i, j, rev_ in found:
        if i in used or j in used:
            continue
        out.append((i, j, rev_))
        used.update((i, j))
    return out


def _clip_domain(r: _Region, uv: np.ndarray) -> np.ndarray:
    if r.domain is None:
        r.domain = tuple(float(x) for pair in r.patch.domain() for x in pair)
    u0, u1, v0, v1 = r.domain
    out = np.minimum(np.maximum(uv, (u0, v0)), (u1, v1))
    eu, ev = _SNAP * (u1 - u0), _SNAP * (v1 - v0)
    for k, (lo, hi, e) in enumerate(((u0, u1, eu), (v0, v1, ev))):
        out[np.abs(out[:, k] - lo) <= e, k] = lo
        out[np.abs(out[:, k] - hi) <= e, k] = hi
    return out


def _sample_sets(curves: list[_Curve], regions: list[_Region], pairs: list[tuple[int, int, bool]]) -> list[np.ndarray]:
    """Per curve the fractions it is sampled at: its own needs, its partner's (reversed if so), and the
    exact crossings of either side with its grid lines, until no side needs more."""
    partner: dict[int, tuple[int, bool]] = {}
    for i, j, rev in pairs:
        partner[i] = (j, rev)
        partner[j] = (i, rev)
    sets = [c.need.copy() for c in curves]

    def merged(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        u = np.unique(np.concatenate([a, b]))
        keep = np.ones(u.size, dtype=bool)
        keep[1:] = np.diff(u) > _FRACTION_GAP
        keep[-1] = True
        if u.size > 1 and u[-1] - u[-2] <= _FRACTION_GAP:
            keep[-2] = False
        return u[keep]

    def mirror(i: int) -> None:
        if i in partner:
            j, rev = partner[i]
            sets[j] = (1.0 - sets[i][::-1]) if rev else sets[i].copy()
            sets[j][0], sets[j][-1] = 0.0, 1.0

    for i, (j, rev) in partner.items():
        if i < j:
            sets[i] = merged(sets[i], (1.0 - sets[j][::-1]) if rev else sets[j])
            mirror(i)
    todo = set(range(len(curves)))
    lines = _region_lines(regions)
    for _ in range(50):
        if not todo:
            return sets
        nxt: set[int] = set()
        ids = sorted(todo)
        for i, extra in zip(ids, _all_crossings(curves, regions, lines, ids, sets), strict=True):
            if extra.size == 0:
                continue
            sets[i] = merged(sets[i], extra)
            mirror(i)
            nxt.add(i)
            if i in partner:
                nxt.add(partner[i][0])
        todo = nxt
    raise _Fallback("the loop samples did not settle on the grid")


def _region_lines(regions: list[_Region]) -> tuple[np.ndarray, np.ndarray]:
    """Every region's grid lines (U then V) in one array and their offsets (2 R + 1,)."""
    parts = [x for r in regions for x in (r.U, r.V)]
    at = np.concatenate([[0], np.cumsum([x.size for x in parts])]).astype(np.int64)
    return _kernels.c64(np.concatenate(parts) if parts else np.zeros(0)), at


def _domains(regions: list[_Region]) -> np.ndarray:
    """(R, 4) every region's patch domain (u0, u1, v0, v1)."""
    for r in regions:
        if r.domain is None:
            r.domain = tuple(float(x) for pair in r.patch.domain() for x in pair)
    return np.array([r.domain for r in regions], dtype=np.float64).reshape(-1, 4)


def _clip_domains(uv: np.ndarray, dom: np.ndarray) -> np.ndarray:
    """``_clip_domain`` of points each with its own region's domain ``dom`` (n, 4)."""
    lo, hi = dom[:, [0, 2]], dom[:, [1, 3]]
    out = np.minimum(np.maximum(uv, lo), hi)
    e = _SNAP * (hi - lo)
    out = np.where(np.abs(out - lo) <= e, lo, out)
    return np.where(np.abs(out - hi) <= e, hi, out)


def _curves_uv_clipped(
    curves: list[_Curve], regions: list[_Region], ids: Sequence[int], fr: Sequence[np.ndarray]
) -> np.ndarray:
    """The points of curves ``ids`` at fractions ``fr`` (concatenated), on their regions' domains."""
    pts = _curves_uv(curves, ids, fr)
    dom = _domains(regions)[np.repeat([curves[i].region for i in ids], [f.size for f in fr])]
    return _clip_domains(np.concatenate(pts) if pts else np.zeros((0, 2)), dom)


def _offsets(sizes: Sequence[int]) -> np.ndarray:
    """(n + 1,) int64 start offsets of consecutive parts of the given sizes."""
    return np.concatenate([[0], np.cumsum(sizes, dtype=np.int64)]).astype(np.int64)


def _all_crossings(
    curves: list[_Curve],
    regions: list[_Region],
    lines: tuple[np.ndarray, np.ndarray],
    ids: Sequence[int],
    sets: list[np.ndarray],
) -> list[np.ndarray]:
    """``_crossings`` of the curves ``ids`` at their fractions ``sets[i]``: one count and one bisection
    kernel call per degree (``kernels.loop_crossings``)."""
    out: list[np.ndarray] = [np.zeros(0)] * len(ids)
    by_degree: dict[int, list[int]] = {}
    for k, i in enumerate(ids):
        by_degree.setdefault(curves[i].seg.shape[1], []).append(k)
    for group in by_degree.values():
        gi = [ids[k] for k in group]
        fr = [sets[i] for i in gi]
        uv = _kernels.c64(_curves_uv_clipped(curves, regions, gi, fr))
        i64 = np.int64
        offsets = _offsets
        args = (
            _kernels.c64(np.concatenate([curves[i].seg for i in gi])),
            offsets([curves[i].seg.shape[0] for i in gi]),
            _kernels.c64(np.concatenate([curves[i].breaks for i in gi])),
            offsets([curves[i].breaks.size for i in gi]),
            _kernels.c64(np.concatenate(fr)),
            uv,
            offsets([f.size for f in fr]),
            np.array([curves[i].region for i in gi], dtype=i64),
            lines[0],
            lines[1],
            _BISECT,
            _FRACTION_GAP,
        )
        kept = np.zeros(len(gi), dtype=i64)
        kernels.loop_crossings(*args, np.zeros(0), np.zeros(len(gi) + 1, dtype=i64), kept)
        if not kept.any():
            continue
        at = offsets(kept.tolist())
        x = np.empty(int(at[-1]))
        kernels.loop_crossings(*args, x, at, kept)
        for k, a, n in zip(group, at[:-1].tolist(), kept.tolist(), strict=True):
            out[k] = x[a : a + n]
    return out


def _crossings(c: _Curve, r: _Region, f: np.ndarray) -> np.ndarray:
    """Fractions where the curve crosses a grid line strictly between consecutive samples ``f``.

    The reference of ``kernels.loop_crossings`` (the mesher calls the kernel; the tests compare the two)."""
    uv = _clip_domain(r, _curve_uv(c, f))
    out = []
    for k, lines in ((0, r.U), (1, r.V)):
        x0, x1 = uv[:-1, k], uv[1:, k]
        lo, hi = np.minimum(x0, x1), np.maximum(x0, x1)
        ia = np.searchsorted(lines, lo, side="right")
        ib = np.searchsorted(lines, hi, side="left")
        cnt = np.maximum(ib - ia, 0)
        if not cnt.any():
            continue
        seg = np.repeat(np.arange(cnt.size), cnt)
        first = np.cumsum(cnt) - cnt
        line = lines[ia[seg] + (np.arange(seg.size) - first[seg])]
        x = np.empty(seg.size)
        kernels.curve_crossings(
            c.seg,
            c.breaks,
            _kernels.c64(f[seg]),
            _kernels.c64(f[seg + 1]),
            _kernels.c64(line),
            np.full(seg.size, k, dtype=np.int64),
            _BISECT,
            x,
        )
        out.append(x)
    if not out:
        return np.zeros(0)
    x = np.concatenate(out)
    at = np.clip(np.searchsorted(f, x), 1, f.size - 1)
    near = np.minimum(np.abs(x - f[at - 1]), np.abs(f[at] - x)) <= _FRACTION_GAP
    return x[~near]


# ============================================================ one region
def _mesh_region(
    r: _Region, curves: list[_Curve], sets: list[np.ndarray], curve_uv: list[np.ndarray], size: float
) -> tuple[dict[str, Any], float]:
    """The triangles of one region (cells inside, cells clipped) and its bound; ``curve_uv[i]`` the points
    of curve i at its fractions ``sets[i]`` (on the domain)."""
    U, V = r.U, r.V
    nu, nv = U.size - 1, V.size - 1
    # ---------------------------------------------------------------- loop polylines (samples snapped on lines)
    loop_uv: list[np.ndarray] = []
    loop_raw: list[np.ndarray] = []  # the same samples before the snap onto the grid lines
    loop_curve: list[list[tuple[int, int, int]]] = []  # per loop: (curve, start index in the loop, count)
    chord = 0.0
    for ids in r.loops:
        raw, spans = [], []
        at = 0
        for ci in ids:
            fr = sets[ci]
            raw.append(curve_uv[ci][:-1])  # the end is the next curve's start
            spans.append((ci, at, fr.size))
            at += fr.size - 1
            chord = max(chord, curves[ci].chord)
        loop_raw.append(np.concatenate(raw))
        loop_curve.append(spans)
    snapped_all = _snap(np.concatenate(loop_raw), U, V)
    loop_uv = np.split(snapped_all, np.cumsum([x.shape[0] for x in loop_raw])[:-1])
    nu, nv = U.size - 1, V.size - 1
    # ---------------------------------------------------------------- vertices: grid nodes, then loop samples
    gu, gv = np.meshgrid(U, V, indexing="ij")
    grid_uv = np.stack([gu.ravel(), gv.ravel()], axis=1)  # node (i, j) -> i * (nv + 1) + j
    n_grid = grid_uv.shape[0]
    loop_off = np.cumsum([0] + [p.shape[0] for p in loop_uv])
    all_uv = np.concatenate([grid_uv, *loop_uv])
    # ---------------------------------------------------------------- segments and their cells
    rep, sa, sb, cell, seg_next, seg_prev, _ = _loop_segments(loop_uv, all_uv, n_grid, U, V)
    pa, pb = all_uv[sa], all_uv[sb]
    # ---------------------------------------------------------------- cells without loops: inside or out
    crossed = np.zeros(nu * nv, dtype=bool)
    crossed[cell] = True
    centres = np.stack(np.meshgrid(0.5 * (U[:-1] + U[1:]), 0.5 * (V[:-1] + V[1:]), indexing="ij"), -1).reshape(-1, 2)
    inside = np.zeros(nu * nv, dtype=bool)
    free_cells = np.flatnonzero(~crossed)
    if free_cells.size:
        flags = np.empty(free_cells.size, dtype=np.bool_)
        kernels.even_odd(_kernels.c64(centres[free_cells]), _kernels.c64(pa), _kernels.c64(pb), flags)
        inside[free_cells] = flags
    full = np.flatnonzero(inside)
    fi, fj = full // nv, full % nv
    bl = fi * (nv + 1) + fj
    br, tl = bl + (nv + 1), bl + 1
    tr = br + 1
    tris = [np.stack([bl, br, tr], 1), np.stack([bl, tr, tl], 1)]
    tri_cell = [full, full]
    # ---------------------------------------------------------------- crossed cells: walk and ear-clip
    order = np.argsort(cell, kind="stable")
    bounds = np.flatnonzero(np.diff(cell[order])) + 1
    clipped_tris, clipped_cells = _clip_cells_compiled(order, bounds, cell, sa, sb, seg_next, seg_prev, all_uv, U, V)
    tris.append(clipped_tris)
    tri_cell.append(clipped_cells)
    tri = np.concatenate(tris).astype(np.int64)
    tcell = np.concatenate(tri_cell).astype(np.int64)
    # ---------------------------------------------------------------- area check
    area_t = _tri_area(all_uv, tri)
    area_r = sum(signed_area(p) for p in loop_uv)
    if not abs(area_t - area_r) <= 1e-9 * max(abs(area_r), 1e-300) + 1e-12 * (U[-1] - U[0]) * (V[-1] - V[0]):
        raise _Fallback(f"the triangles' parameter area {area_t:.12g} differs from the region's {area_r:.12g}")
    # ---------------------------------------------------------------- unused vertices out, evaluation
    used = np.zeros(all_uv.shape[0], dtype=bool)
    used[tri.ravel()] = True
    used[rep[n_grid:]] = True  # every loop sample is kept (the shared edges' welds index them)
    new = np.cumsum(used) - 1
    tri = new[tri]
    uv = all_uv[used]
    xyz, nrm = _surface_points(r, uv, True)
    # the snap moved loop samples onto grid lines: the loop polyline moves by at most the largest move
    raw_uv = np.concatenate(loop_raw)
    snapped = np.flatnonzero(np.any(raw_uv != all_uv[n_grid:], axis=1))
    snap_move = 0.0
    if snapped.size:
        a3 = _surface_points(r, raw_uv[snapped], False)[0]
        b3 = _surface_points(r, all_uv[n_grid + snapped], False)[0]
        snap_move = float(np.linalg.norm(a3 - b3, axis=1).max())
    # ---------------------------------------------------------------- bound per triangle (its cell's piece)
    piece, _, _ = _piece_of(r, centres[tcell])
    nb = r.vb.size - 1
    box = np.stack([r.ub[piece // nb], r.ub[piece // nb + 1], r.vb[piece % nb], r.vb[piece % nb + 1]], axis=1)
    corner = np.empty((tri.shape[0], 3, 2))
    fn = np.empty((tri.shape[0], 3))
    ok = np.empty(tri.shape[0], dtype=np.bool_)
    t64 = _kernels.c64(tri, np.int64)
    worst = kernels.triangle_pass(
        t64,
        _kernels.c64(np.arange(tri.shape[0]), np.int64),
        _kernels.c64(uv),
        _kernels.c64(box),
        _kernels.c64(r.consts[piece]),
        np.arange(uv.shape[0]),
        xyz,
        -1.0,
        corner,
        fn,
        ok,
    )
    bound = max(worst, chord + snap_move) * (1.0 + 1e-12) + _ABS_MARGIN * size
    # ---------------------------------------------------------------- normals, orientation
    ln = np.linalg.norm(nrm[:, :3], axis=1)
    bad = ~(ln > 1e-8 * nrm[:, 3])
    normals = nrm[:, :3].copy()
    if bad.any():  # a pole: the limit of du x dv from inside the patch, else the triangles' normal
        acc = np.zeros_like(normals)
        for c in range(3):
            for k in range(3):
                acc[:, c] += np.bincount(tri[:, k], weights=fn[:, c], minlength=uv.shape[0])
        normals[bad] = _pole_normals(r.patch, uv[bad], acc[bad])
    ln = np.linalg.norm(normals, axis=1)
    normals = normals / np.where(ln > 0, ln, 1.0)[:, None]
    if r.flip:
        tri = tri[:, [0, 2, 1]]
        normals = -normals
    curve_vids: dict[int, np.ndarray] = {}
    for li, spans in enumerate(loop_curve):
        n = loop_uv[li].shape[0]
        for ci2, at, cnt in spans:
            idx = n_grid + loop_off[li] + (at + np.arange(cnt)) % n
            curve_vids[ci2] = new[rep[idx]]
    return {"xyz": xyz, "tris": tri, "normals": normals, "uv": uv, "curve_vids": curve_vids, "bound": bound}, bound


def _loop_segments(
    loop_uv: list[np.ndarray], all_uv: np.ndarray, n_grid: int, U: np.ndarray, V: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The loops' segments between distinct consecutive samples and the cell each lies in.

    Args:
        loop_uv: per loop its samples (n_k, 2), on the grid lines where they cross them.
        all_uv: the grid nodes (``n_grid`` of them) then every loop's samples.
        U, V: the grid lines.

    Returns:
        (rep, sa, sb, cell, seg_next, seg_prev, loop_kept): each vertex's representative (a repeated
        sample is one vertex), each segment's end vertices, its cell ``i * nv + j`` (a segment on a grid
        line: the cell on its left), the loop's next and previous segments, the segments per loop.
    """
    nu, nv = U.size - 1, V.size - 1
    loop_off = np.cumsum([0] + [p.shape[0] for p in loop_uv])
    # repeated points (a closing sample, a crossing on a sample) are one vertex: rep maps them to it
    rep = np.arange(all_uv.shape[0])
    seg_a, seg_b, loop_kept = [], [], []
    for li, poly in enumerate(loop_uv):
        n = poly.shape[0]
        ids = n_grid + loop_off[li] + np.arange(n)
        same = np.zeros(n, dtype=bool)
        same[1:] = np.all(poly[1:] == poly[:-1], axis=1)
        local = np.maximum.accumulate(np.where(same, 0, np.arange(n)))
        last = local[-1]
        if last != 0 and np.all(poly[last] == poly[0]):
            local[local == last] = 0
            same[last] = True
        rep[ids] = ids[local]
        kept = ids[~same]
        if kept.size < 3:
            raise _Fallback("a loop collapses to fewer than three points in the parameters")
        seg_a.append(kept)
        seg_b.append(np.roll(kept, -1))
        loop_kept.append(kept.size)
    sa, sb = np.concatenate(seg_a), np.concatenate(seg_b)
    pa, pb = all_uv[sa], all_uv[sb]
    mid = 0.5 * (pa + pb)
    ci = np.clip(np.searchsorted(U, mid[:, 0], side="right") - 1, 0, nu - 1)
    cj = np.clip(np.searchsorted(V, mid[:, 1], side="right") - 1, 0, nv - 1)
    # on a vertical line: the cell on the segment's left; on a horizontal line likewise
    i_line = np.searchsorted(U, pa[:, 0])
    vert = (pa[:, 0] == pb[:, 0]) & (U[np.minimum(i_line, nu)] == pa[:, 0])  # on a line: its index
    ci = np.where(vert, np.where(pb[:, 1] > pa[:, 1], i_line - 1, i_line), ci)
    j_line = np.searchsorted(V, pa[:, 1])
    hor = (pa[:, 1] == pb[:, 1]) & (V[np.minimum(j_line, nv)] == pa[:, 1])
    cj = np.where(hor, np.where(pb[:, 0] > pa[:, 0], j_line, j_line - 1), cj)
    if np.any((ci < 0) | (ci >= nu) | (cj < 0) | (cj >= nv)):
        k = int(np.flatnonzero((ci < 0) | (ci >= nu) | (cj < 0) | (cj >= nv))[0])
        raise _Fallback(
            f"a loop runs along the domain's edge with the face outside it (from {pa[k].tolist()} to {pb[k].tolist()})"
        )
    seg_next = np.empty(sa.size, dtype=np.int64)
    seg_prev = np.empty(sa.size, dtype=np.int64)
    start = 0
    for n in loop_kept:
        seg_next[start : start + n] = start + (np.arange(n) + 1) % n
        seg_prev[start : start + n] = start + (np.arange(n) - 1) % n
        start += n
    return rep, sa, sb, ci * nv + cj, seg_next, seg_prev, np.asarray(loop_kept, dtype=np.int64)


def _snap(uv: np.ndarray, U: np.ndarray, V: np.ndarray) -> np.ndarray:
    """Points within ``_LINE_SNAP`` x the lines' extent of a grid line put on it (the crossings found by
    bisection land within rounding of the curve's parameter speed; the caller bounds the 3-D move)."""
    out = uv.copy()
    for k, lines in ((0, U), (1, V)):
        e = _LINE_SNAP * (lines[-1] - lines[0])
        i = np.clip(np.searchsorted(lines, out[:, k]), 1, lines.size - 1)
        for cand in (lines[i - 1], lines[i]):
            close = np.abs(out[:, k] - cand) <= e
            out[close, k] = cand[close]
    return out


def _tri_area(uv: np.ndarray, tri: np.ndarray) -> float:
    a, b, c = uv[tri[:, 0]], uv[tri[:, 1]], uv[tri[:, 2]]
    return 0.5 * float(np.sum((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])))


def _perimeter(x: float, y: float, box: tuple[float, float, float, float]) -> float:
    """Counterclockwise position of a boundary point of a cell in [0, 4): bottom, right, top, left."""
    x0, x1, y0, y1 = box
    d = (abs(y - y0), abs(x - x1), abs(y - y1), abs(x - x0))
    side = int(np.argmin(d))
    if side == 0:
        return (x - x0) / (x1 - x0) % 4.0
    if side == 1:
        return 1.0 + (y - y0) / (y1 - y0)
    if side == 2:
        return 2.0 + (x1 - x) / (x1 - x0)
    p = 3.0 + (y1 - y) / (y1 - y0)
    return 0.0 if p >= 4.0 else p


_CLIP_ERRORS = {
    -1: "a loop lies inside one grid cell",
    -2: "the cell's boundary walk did not close",
    -3: "a cell's part of the region could not be triangulated",
}


def _clip_cells_compiled(
    order: np.ndarray,
    bounds: np.ndarray,
    cell: np.ndarray,
    sa: np.ndarray,
    sb: np.ndarray,
    seg_next: np.ndarray,
    seg_prev: np.ndarray,
    uv: np.ndarray,
    U: np.ndarray,
    V: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """``_clip_cells`` in one kernel call (``kernels.clip_cells``): the segments ``order`` sorted by cell,
    each cell's run starting at 0 and at ``bounds``."""
    group = np.concatenate([[0], bounds, [order.size]]).astype(np.int64)
    tris = np.empty((6 * sa.size + 8, 3), dtype=np.int64)
    tcell = np.empty(6 * sa.size + 8, dtype=np.int64)
    i64 = np.int64
    got = kernels.clip_cells(
        _kernels.c64(order, i64), group, _kernels.c64(cell, i64), _kernels.c64(sa, i64), _kernels.c64(sb, i64),
        _kernels.c64(seg_next, i64), _kernels.c64(seg_prev, i64), _kernels.c64(uv), _kernels.c64(U),
        _kernels.c64(V), tris, tcell,
    )  # fmt: skip
    if got < 0:
        raise _Fallback(_CLIP_ERRORS[got])
    return tris[:got], tcell[:got]


def _clip_cells(
    groups: list[np.ndarray],
    cell: np.ndarray,
    sa: np.ndarray,
    sb: np.ndarray,
    seg_next: np.ndarray,
    seg_prev: np.ndarray,
    uv: np.ndarray,
    U: np.ndarray,
    V: np.ndarray,
    nv: int,
) -> tuple[np.ndarray, np.ndarray]:
    """Each crossed cell's part of the region (the loops' chains in it and the cell boundary between
    them, counterclockwise), ear-clipped. Returns the triangles (vertex ids) and their cells.

    The reference of ``kernels.clip_cells`` (the mesher calls the kernel; the tests compare the two)."""
    out_t: list[np.ndarray] = []
    out_c: list[int] = []
    for segs in groups:
        if segs.size == 0:
            continue
        c = int(cell[segs[0]])
        i, j = c // nv, c % nv
        box = (float(U[i]), float(U[i + 1]), float(V[j]), float(V[j + 1]))
        mine = set(segs.tolist())
        # chains: runs of consecutive segments in this cell
        starts = [s for s in segs.tolist() if int(seg_prev[s]) not in mine]
        if not starts:
            raise _Fallback("a loop lies inside one grid cell")
        chains = []
        for s in starts:
            run = [int(s)]
            while int(seg_next[run[-1]]) in mine and int(seg_next[run[-1]]) != run[0]:
                run.append(int(seg_next[run[-1]]))
            verts = [int(sa[k]) for k in run] + [int(sb[run[-1]])]
            chains.append(verts)
        pos_s = [_perimeter(uv[ch[0], 0], uv[ch[0], 1], box) for ch in chains]
        pos_e = [_perimeter(uv[ch[-1], 0], uv[ch[-1], 1], box) for ch in chains]
        corners = [(0.0, (i, j)), (1.0, (i + 1, j)), (2.0, (i + 1, j + 1)), (3.0, (i, j + 1))]
        left = set(range(len(chains)))
        while left:
            k0 = min(left)
            poly: list[int] = []
            k = k0
            for _ in range(len(chains) + 1):
                left.discard(k)
                poly.extend(chains[k][:-1])
                pe = pos_e[k]
                # the next chain start counterclockwise from pe (0 distance allowed)
                dist = [((pos_s[m] - pe) % 4.0, m) for m in range(len(chains)) if m in left or m == k0]
                gap, nxt = min(dist)
                poly.append(chains[k][-1])
                for cp, (gi, gj) in sorted(((cp - pe) % 4.0, g) for cp, g in corners):
                    if 0.0 < cp < gap:
                        poly.append(gi * (nv + 1) + gj)
                if nxt == k0:
                    break
                k = nxt
            else:
                raise _Fallback("the cell's boundary walk did not close")
            # drop the repeated start of the next chain (it is the appended end when they touch)
            ids = [v for n, v in enumerate(poly) if v != poly[n - 1]] if len(poly) > 1 else poly
            pts = _kernels.c64(uv[ids])
            tri = np.empty((max(len(ids) - 2, 0), 3), dtype=np.int64)
            if len(ids) < 3:
                continue
            got = kernels.ear_clip(pts, tri)
            if got < 0:
                raise _Fallback("a cell's part of the region could not be triangulated")
            out_t.append(np.asarray(ids, dtype=np.int64)[tri[:got]])
            out_c.extend([c] * got)
    if not out_t:
        return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(out_t), np.asarray(out_c, dtype=np.int64)
