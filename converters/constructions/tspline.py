"""Bicubic T-splines (Ch.9 §6): the T-mesh, knot inference, blending functions, local refinement and
exact conversion to one NURBS or to rational Bézier elements.

math-spec §11 (with errata E14, E17, E18) and §3.3 (clamping). Sources: Sederberg, Zheng, Bakenov,
Nasri, "T-splines and T-NURCCs" (2003); Sederberg et al., "T-spline simplification and local
refinement" (2004); Scott et al., "Isogeometric finite element data structures based on Bézier
extraction of T-splines" (2011).

The T-mesh is given in its pre-image: vertices at knot coordinates (s, t) and axis-aligned edges
between them. It must be a subdivision of a rectangle into rectangles (Rule 1 in coordinates: the
knot-interval sums of opposite sides of every face are equal exactly when every face is a
rectangle whose sides are runs of mesh edges). Every vertex is an anchor; its knot vectors come from
the ray rule (half-lines from the anchor, the first two perpendicular edges hit, the start point
excluded, edge end points included; E17) padded with the boundary coordinate. The surface is
``P(s,t) = Σ w_i P_i B_i / Σ w_i B_i`` with ``B_i = N[s_i](s) N[t_i](t)`` from the seed's explicit
four-piece cubic formula (each anchor's pieces are tabulated once, in Taylor form about their span
start, and evaluated by Horner's rule), on the domain [s_1, s_{N-2}] x [t_1, t_{N-2}] of the distinct
coordinates s_0 < ... < s_{N-1}, t_0 < ... < t_{M-1}. Each point is evaluated from the polynomial
piece of the global cell it lies in (clamped into the domain), so values on knot lines and at the
domain end are one-sided limits from inside the domain.

Rule 2 of Sederberg 2003 (connect opposite T-junctions when Rule 1 allows) is not enforced: the
2004 ray rule defines the blending functions without it, and the refinement below does not need it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from math import sin
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.evaluation import rational_quotient
from ..core.operations import insert_knot_1d
from ..core.surface import Conversion, Domain, Surface, identity_map
from ..core.validate import as_float_array, check_points, frozen

__all__ = [
    "TSplineSurface",
    "CONVERSIONS",
    "MAX_VERTICES",
    "blending_function",
    "insert_blending_knot",
    "bernstein_rows",
    "bezier_element",
    "refine",
    "refine_with_matrix",
    "refine_report",
    "tv_mesh",
    "EXAMPLES",
]

#: the ``conversion`` field: one clamped NURBS by global refinement, or one rational Bézier patch per element.
CONVERSIONS = ("nurbs", "bezier_extraction")
#: vertices (anchors) in one T-mesh.
MAX_VERTICES = 20_000
#: refinement rounds (each adds mesh edges or vertices on the finite global grid) before giving up.
_MAX_REFINE_ROUNDS = 10_000
#: evaluation points per chunk (bounds temporary memory).
_CHUNK = 8192

Spec = dict[str, Any]
Knots = tuple[float, float, float, float, float]

# direction codes of the half-edge walk: east, north, west, south
_E, _N, _W, _S = 0, 1, 2, 3


# ======================================================================= univariate blending functions
#: The seed's explicit cubic N[x0..x4] (math-spec §11.2): per piece (span [x_j, x_{j+1}]), a list of
#: terms; a term is three linear factors (sign, knot index) -- sign +1 is (x - x_k), -1 is (x_k - x) --
#: over a product of three knot differences (x_a - x_b).
_PIECES: tuple[tuple[tuple[tuple[tuple[int, int], ...], tuple[tuple[int, int], ...]], ...], ...] = (
    ((((1, 0), (1, 0), (1, 0)), ((1, 0), (3, 0), (2, 0))),),
    (
        (((1, 0), (1, 0), (-1, 2)), ((2, 1), (3, 0), (2, 0))),
        (((-1, 3), (1, 0), (1, 1)), ((2, 1), (3, 1), (3, 0))),
        (((-1, 4), (1, 1), (1, 1)), ((2, 1), (4, 1), (3, 1))),
    ),
    (
        (((1, 0), (-1, 3), (-1, 3)), ((3, 2), (3, 1), (3, 0))),
        (((-1, 4), (-1, 3), (1, 1)), ((3, 2), (4, 1), (3, 1))),
        (((-1, 4), (-1, 4), (1, 2)), ((3, 2), (4, 2), (4, 1))),
    ),
    ((((-1, 4), (-1, 4), (-1, 4)), ((4, 3), (4, 2), (4, 1))),),
)


def _pieces(knots: np.ndarray, x: np.ndarray, span: np.ndarray, nder: int) -> np.ndarray:
    """The seed's formula on a given span, with derivatives (product rule on the linear factors).

    Args:
        knots: (m, 5) knot vectors x0..x4 (non-decreasing).
        x: (m,) parameters.
        span: (m,) piece index 0..3 (the span [x_j, x_{j+1}], which must be non-empty), or -1 for
            "outside the support" (zero).
        nder: highest derivative wanted.

    Returns:
        (m, nder+1) values and derivatives of N[x0..x4] from the polynomial piece ``span``.
    """
    out = np.zeros((x.shape[0], nder + 1))
    for j, terms in enumerate(_PIECES):
        sel = np.flatnonzero(span == j)
        if sel.size == 0:
            continue
        k = knots[sel]
        xs = x[sel]
        for factors, denominator in terms:
            den = np.ones(sel.size)
            for a, b in denominator:
                den = den * (k[:, a] - k[:, b])
            lin = [sg * (xs - k[:, idx]) for sg, idx in factors]
            sgn = [float(sg) for sg, _ in factors]
            l1, l2, l3 = lin
            s1, s2, s3 = sgn
            derivs = [
                l1 * l2 * l3,
                s1 * l2 * l3 + l1 * s2 * l3 + l1 * l2 * s3,
                2.0 * (s1 * s2 * l3 + s1 * l2 * s3 + l1 * s2 * s3),
                np.full(sel.size, 6.0 * s1 * s2 * s3),
            ]
            for d in range(min(nder, 3) + 1):
                out[sel, d] += derivs[d] / den
    return out


def _local_span(knots: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Piece index of x in each knot vector: the non-empty [x_j, x_{j+1}) containing x; x = x4 takes
    the last non-empty piece (the one-sided limit from inside the support); -1 outside."""
    j = (knots <= x[:, None]).sum(axis=1) - 1
    inside = (x >= knots[:, 0]) & (x <= knots[:, 4]) & (knots[:, 4] > knots[:, 0])
    at_end = x == knots[:, 4]
    # the last non-empty span: the largest j with knots[j] < knots[j+1]
    nonempty = knots[:, 1:] > knots[:, :-1]
    last = 3 - np.argmax(nonempty[:, ::-1], axis=1)
    j = np.where(at_end, last, np.clip(j, 0, 3))
    return np.where(inside, j, -1)


def _taylor_table(knots: np.ndarray) -> np.ndarray:
    """(n, 4, 4) Taylor coefficients N^(k)(x_j) / k! of every piece j of N[x0..x4] about its span start,
    from the seed's formula (zero for empty spans): the pieces in a form that evaluates by Horner's rule."""
    n = knots.shape[0]
    out = np.zeros((n, 4, 4))
    fact = np.array([1.0, 1.0, 2.0, 6.0])
    for j in range(4):
        span = np.where(knots[:, j + 1] > knots[:, j], j, -1)
        out[:, j, :] = _pieces(knots, knots[:, j].copy(), span, 3) / fact
    return out


def _taylor_eval(coef: np.ndarray, dx: np.ndarray, nder: int) -> np.ndarray:
    """Values and derivatives (..., nder+1) of c0 + c1 dx + c2 dx² + c3 dx³ (coef (..., 4))."""
    c0, c1, c2, c3 = coef[..., 0], coef[..., 1], coef[..., 2], coef[..., 3]
    terms = [
        ((c3 * dx + c2) * dx + c1) * dx + c0,
        (3.0 * c3 * dx + 2.0 * c2) * dx + c1,
        6.0 * c3 * dx + 2.0 * c2,
        6.0 * c3,
    ]
    out = np.zeros((*dx.shape, nder + 1))
    for d in range(min(nder, 3) + 1):
        out[..., d] = terms[d]
    return out


def blending_function(knots: Any, x: Any, nder: int = 0) -> np.ndarray:
    """The cubic B-spline N[x0, x1, x2, x3, x4](x) by the seed's explicit formula (math-spec §11.2).

    Repeated knots are allowed; at a 4-fold knot the value is the one-sided limit from inside the
    support (N[2,2,2,2,5](2) = 1, not the seed's 0).

    Args:
        knots: five non-decreasing knots, or (m, 5) of them (one vector per parameter).
        x: a parameter or (m,) parameters.
        nder: highest derivative wanted (>= 0).

    Returns:
        (m, nder+1) values and derivatives (m = 1 for scalar input).

    Raises:
        InvalidInput: knots not five non-decreasing finite values, or nder < 0.
    """
    k = as_float_array(knots, ("knots",))
    k = np.atleast_2d(k)
    if k.ndim != 2 or k.shape[1] != 5:
        raise InvalidInput("a cubic blending function has exactly five knots", code="bad_shape", field=("knots",))
    if np.any(np.diff(k, axis=1) < 0.0):
        raise InvalidInput("knots must be non-decreasing", code="knots_not_increasing", field=("knots",))
    if isinstance(nder, bool) or not isinstance(nder, int) or nder < 0:
        raise InvalidInput("nder must be an integer >= 0", code="bad_value", field=("nder",))
    xs = np.atleast_1d(as_float_array(x, ("x",)))
    if k.shape[0] == 1 and xs.size > 1:
        k = np.repeat(k, xs.size, axis=0)
    if k.shape[0] != xs.size:
        raise InvalidInput("one knot vector per parameter", code="length_mismatch", field=("x",))
    return _pieces(k, xs, _local_span(k, xs), nder)


def insert_blending_knot(knots: Sequence[float], k: float) -> tuple[tuple[Knots, float], tuple[Knots, float]]:
    """Blending-function refinement (Ch.9 §6(5), math-spec §11.3): N[s] = c N[first five] + d N[last five].

    ``c = (k - s0)/(s3 - s0)`` if k < s3 else 1; ``d = (s4 - k)/(s4 - s1)`` if k > s1 else 1 (the seed's
    four cases, verified; Boehm's rule).

    Args:
        knots: s0..s4, non-decreasing.
        k: the knot to insert, s0 < k < s4.

    Returns:
        ((first five knots, c), (last five knots, d)).

    Raises:
        InvalidInput: k outside the open support (code ``knot_outside_support``).
    """
    s = [float(v) for v in knots]
    k = float(k)
    if not s[0] < k < s[4]:
        raise InvalidInput(
            f"the inserted knot {k!r} must lie strictly inside ({s[0]:g}, {s[4]:g})",
            code="knot_outside_support",
            field=("k",),
        )
    c = (k - s[0]) / (s[3] - s[0]) if k < s[3] else 1.0
    d = (s[4] - k) / (s[4] - s[1]) if k > s[1] else 1.0
    new = sorted([*s, k])
    first: Knots = (new[0], new[1], new[2], new[3], new[4])
    last: Knots = (new[1], new[2], new[3], new[4], new[5])
    return (first, c), (last, d)


def _bernstein_rows(knots: np.ndarray, e0: np.ndarray, e1: np.ndarray) -> np.ndarray:
    """Bernstein coefficients of N[x0..x4] on [e0, e1] (inside one span), vectorized (math-spec §11.5(b)).

    Row k is the blossom of the span's polynomial at (e0^(3-k), e1^k): the de Boor triangle on the
    padded knots [x0-3h, x0-2h, x0-h, x0..x4, x4+h, x4+2h, x4+3h] with coefficient vector e_3.
    """
    m = knots.shape[0]
    h = np.maximum(knots[:, 4] - knots[:, 0], 1.0)[:, None]
    tau = np.concatenate(
        [knots[:, :1] - h * np.array([3.0, 2.0, 1.0]), knots, knots[:, 4:] + h * np.array([1.0, 2.0, 3.0])], axis=1
    )
    # the span of tau containing [e0, e1] (callers pass elements inside the support: spans 3..6)
    span = np.clip((tau <= e0[:, None]).sum(axis=1) - 1, 3, 6)
    rows_idx = np.arange(m)
    out = np.empty((m, 4))
    for kk in range(4):
        args = [e0] * (3 - kk) + [e1] * kk
        # the coefficient vector is e_3: local coefficients d_i = [span - 3 + i == 3]
        d = np.stack([(span - 3 + i == 3).astype(np.float64) for i in range(4)], axis=1)
        for r in range(1, 4):
            a = args[r - 1]
            for i in range(3, r - 1, -1):
                g = span - 3 + i
                lo = tau[rows_idx, g]
                hi = tau[rows_idx, g + 4 - r]
                alpha = (a - lo) / (hi - lo)
                d[:, i] = (1.0 - alpha) * d[:, i - 1] + alpha * d[:, i]
        out[:, kk] = d[:, 3]
    return out


def bernstein_rows(knots: Sequence[float], e0: float, e1: float) -> np.ndarray:
    """The univariate Bézier-extraction row of N[knots] on [e0, e1] (Scott et al. 2011; math-spec §11.5(b)).

    Args:
        knots: five non-decreasing knots.
        e0, e1: an interval with no knot strictly inside, e0 < e1.

    Returns:
        (4,) Bernstein coefficients (all zero when [e0, e1] lies outside the support).

    Raises:
        InvalidInput: a knot strictly inside (e0, e1), or e0 >= e1.
    """
    k = np.asarray([float(v) for v in knots], dtype=np.float64)
    if k.shape != (5,) or np.any(np.diff(k) < 0):
        raise InvalidInput("five non-decreasing knots are needed", code="bad_shape", field=("knots",))
    if not e0 < e1:
        raise InvalidInput("the interval must have e0 < e1", code="empty_segment", field=("e1",))
    if np.any((k > e0) & (k < e1)):
        raise InvalidInput(
            f"a knot lies strictly inside [{e0:g}, {e1:g}]: the function is not one polynomial there",
            code="element_not_polynomial",
            field=("knots",),
        )
    if e1 <= k[0] or e0 >= k[4]:
        return np.zeros(4)
    return _bernstein_rows(k[None, :], np.array([float(e0)]), np.array([float(e1)]))[0]


# ======================================================================= T-mesh topology
@dataclass(frozen=True)
class _Lines:
    """The union of the mesh edges on each line of one orientation (closed intervals, merged)."""

    values: np.ndarray  # sorted line coordinates
    starts: tuple[np.ndarray, ...]
    ends: tuple[np.ndarray, ...]

    def covers(self, j: int, x: float) -> bool:
        st, en = self.starts[j], self.ends[j]
        k = int(np.searchsorted(st, x, side="right")) - 1
        return k >= 0 and bool(en[k] >= x)

    def covers_at(self, line: float, x: float) -> bool:
        j = int(np.searchsorted(self.values, line))
        return j < self.values.size and self.values[j] == line and self.covers(j, x)

    def ray(self, a: float, b: float, lo: float, hi: float) -> tuple[float, float, float, float]:
        """(left2, left1, right1, right2): the first two lines on each side of ``a`` covering ``b``,
        the start excluded, missing ones padded with the boundary ``lo`` / ``hi`` (math-spec §11.1)."""
        right: list[float] = []
        j = int(np.searchsorted(self.values, a, side="right"))
        while j < self.values.size and len(right) < 2:
            if self.covers(j, b):
                right.append(float(self.values[j]))
            j += 1
        left: list[float] = []
        j = int(np.searchsorted(self.values, a, side="left")) - 1
        while j >= 0 and len(left) < 2:
            if self.covers(j, b):
                left.append(float(self.values[j]))
            j -= 1
        right += [hi] * (2 - len(right))
        left += [lo] * (2 - len(left))
        return left[1], left[0], right[0], right[1]


def _lines(st: np.ndarray, edges: np.ndarray, vertical: bool) -> _Lines:
    """Merge the elementary edges of one orientation line by line."""
    a, b = st[edges[:, 0]], st[edges[:, 1]]
    fixed, moving = (0, 1) if vertical else (1, 0)
    sel = a[:, fixed] == b[:, fixed]
    line = a[sel, fixed]
    lo = np.minimum(a[sel, moving], b[sel, moving])
    hi = np.maximum(a[sel, moving], b[sel, moving])
    order = np.lexsort((lo, line))
    line, lo, hi = line[order], lo[order], hi[order]
    values, first = np.unique(line, return_index=True)
    bounds = [*first.tolist(), line.size]
    starts: list[np.ndarray] = []
    ends: list[np.ndarray] = []
    for j in range(values.size):
        ls, hs = lo[bounds[j] : bounds[j + 1]], hi[bounds[j] : bounds[j + 1]]
        ms: list[float] = []
        me: list[float] = []
        for x0, x1 in zip(ls.tolist(), hs.tolist(), strict=True):
            if me and x0 <= me[-1]:
                me[-1] = max(me[-1], x1)
            else:
                ms.append(x0)
                me.append(x1)
        starts.append(np.array(ms))
        ends.append(np.array(me))
    return _Lines(values, tuple(starts), tuple(ends))


@dataclass(frozen=True)
class _Topology:
    """A validated T-mesh: elementary edges, neighbours by direction, faces, and the lines."""

    st: np.ndarray  # (n, 2)
    edges: np.ndarray  # (E, 2) elementary edges
    source: np.ndarray  # (E,) index of the input edge each elementary edge comes from
    nbr: np.ndarray  # (n, 4) neighbour east/north/west/south or -1
    faces: np.ndarray  # (F, 4) s0, s1, t0, t1
    vlines: _Lines  # vertical edges (constant s), by s
    hlines: _Lines  # horizontal edges (constant t), by t
    bbox: tuple[float, float, float, float]  # s_min, s_max, t_min, t_max

    def knots(self, s: float, t: float) -> tuple[Knots, Knots]:
        """The ray-rule knot vectors of an anchor at (s, t) (any point of the mesh rectangle)."""
        s_lo, s_hi, t_lo, t_hi = self.bbox
        l2, l1, r1, r2 = self.vlines.ray(s, t, s_lo, s_hi)
        d2, d1, u1, u2 = self.hlines.ray(t, s, t_lo, t_hi)
        return (l2, l1, s, r1, r2), (d2, d1, t, u1, u2)


def _direction(st: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    horiz = st[a, 1] == st[b, 1]
    return np.where(horiz, np.where(st[b, 0] > st[a, 0], _E, _W), np.where(st[b, 1] > st[a, 1], _N, _S))


def _elementary(st: np.ndarray, edges: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split every edge at the vertices lying strictly inside it; refuse overlaps (``duplicate_edge``)."""
    rows: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    cols: dict[float, tuple[np.ndarray, np.ndarray]] = {}
    for fixed, axis, table in ((1, 0, rows), (0, 1, cols)):
        order = np.lexsort((st[:, axis], st[:, fixed]))
        lines, first = np.unique(st[order, fixed], return_index=True)
        bounds = [*first.tolist(), order.size]
        for j, line in enumerate(lines.tolist()):
            idx = order[bounds[j] : bounds[j + 1]]
            table[line] = (st[idx, axis], idx)
    out: list[tuple[int, int]] = []
    src: list[int] = []
    seen: dict[tuple[int, int], int] = {}
    for i, (a, b) in enumerate(edges.tolist()):
        if st[a, 1] == st[b, 1]:
            coords, idx = rows[float(st[a, 1])]
            x0, x1 = sorted((float(st[a, 0]), float(st[b, 0])))
        else:
            coords, idx = cols[float(st[a, 0])]
            x0, x1 = sorted((float(st[a, 1]), float(st[b, 1])))
        j0 = int(np.searchsorted(coords, x0))
        j1 = int(np.searchsorted(coords, x1))
        chain = idx[j0 : j1 + 1].tolist()
        for p, q in zip(chain[:-1], chain[1:], strict=True):
            key = (min(p, q), max(p, q))
            if key in seen:
                raise InvalidInput(
                    f"edge {i} overlaps edge {seen[key]} (both cover the segment between vertices {key[0]} and "
                    f"{key[1]})",
                    code="duplicate_edge",
                    field=("edges", i),
                )
            seen[key] = i
            out.append(key)
            src.append(i)
    return np.array(out, dtype=np.int64).reshape(-1, 2), np.array(src, dtype=np.int64)


def _check_crossings(st: np.ndarray, edges: np.ndarray, source: np.ndarray) -> None:
    """Two edges may meet only at vertices (a planar subdivision): refuse crossings (``edges_cross``)."""
    a, b = st[edges[:, 0]], st[edges[:, 1]]
    horiz = a[:, 1] == b[:, 1]
    hi_ = np.flatnonzero(horiz)
    vi_ = np.flatnonzero(~horiz)
    if hi_.size == 0 or vi_.size == 0:
        return
    h_t = a[hi_, 1]
    h_lo = np.minimum(a[hi_, 0], b[hi_, 0])
    h_hi = np.maximum(a[hi_, 0], b[hi_, 0])
    v_s = a[vi_, 0]
    v_lo = np.minimum(a[vi_, 1], b[vi_, 1])
    v_hi = np.maximum(a[vi_, 1], b[vi_, 1])
    step = max(1, 2_000_000 // max(vi_.size, 1))
    for c in range(0, hi_.size, step):
        sl = slice(c, c + step)
        cross = (
            (h_lo[sl, None] < v_s[None, :])
            & (v_s[None, :] < h_hi[sl, None])
            & (v_lo[None, :] < h_t[sl, None])
            & (h_t[sl, None] < v_hi[None, :])
        )
        if cross.any():
            i, j = (int(x) for x in np.argwhere(cross)[0])
            e1, e2 = int(source[hi_[c + i]]), int(source[vi_[j]])
            raise InvalidInput(
                f"edges {min(e1, e2)} and {max(e1, e2)} cross at ({v_s[j]:g}, {h_t[c + i]:g}) where there is no "
                "vertex; put a vertex at the crossing and split both edges",
                code="edges_cross",
                field=("edges", max(e1, e2)),
            )


def _topology(st: np.ndarray, edges_in: np.ndarray, elementary: bool = False) -> _Topology:
    """Validate the T-mesh as a subdivision of a rectangle into rectangles and extract its faces.

    ``elementary``: the edges are known to contain no vertex inside and not to overlap (refinement's
    own meshes), so the splitting step is skipped.

    Raises:
        InvalidInput: ``duplicate_edge``, ``edges_cross``, ``isolated_vertex``, ``dangling_edge``,
            ``rule1_violated`` (a face that is not a rectangle), ``disconnected_mesh``,
            ``non_rectangular_boundary``.
    """
    n = st.shape[0]
    if elementary:
        edges, source = edges_in, np.arange(edges_in.shape[0])
    else:
        edges, source = _elementary(st, edges_in)
    _check_crossings(st, edges, source)
    nbr = np.full((n, 4), -1, dtype=np.int64)
    if edges.size:
        a, b = edges[:, 0], edges[:, 1]
        dirs = _direction(st, a, b)
        nbr[a, dirs] = b
        nbr[b, (dirs + 2) % 4] = a
    degree = (nbr >= 0).sum(axis=1)
    if np.any(degree == 0):
        i = int(np.flatnonzero(degree == 0)[0])
        raise InvalidInput(
            f"vertex {i} at ({st[i, 0]:g}, {st[i, 1]:g}) has no edge", code="isolated_vertex", field=("vertices", i)
        )
    if np.any(degree == 1):
        i = int(np.flatnonzero(degree == 1)[0])
        e = int(source[int(np.flatnonzero((edges[:, 0] == i) | (edges[:, 1] == i))[0])])
        raise InvalidInput(
            f"edge {e} dangles: its vertex {i} at ({st[i, 0]:g}, {st[i, 1]:g}) has no other edge (every edge must "
            "end on another edge)",
            code="dangling_edge",
            field=("edges", e),
        )
    s_min, s_max = float(st[:, 0].min()), float(st[:, 0].max())
    t_min, t_max = float(st[:, 1].min()), float(st[:, 1].max())
    nb = nbr.tolist()
    xy = st.tolist()
    visited = [[False] * 4 for _ in range(n)]
    faces: list[tuple[float, float, float, float]] = []
    outer: list[list[int]] = []
    for v0 in range(n):
        for d0 in range(4):
            if nb[v0][d0] < 0 or visited[v0][d0]:
                continue
            cycle: list[int] = []
            turns: list[int] = []
            v, d = v0, d0
            while not visited[v][d]:
                visited[v][d] = True
                cycle.append(v)
                w = nb[v][d]
                for turn in (1, 0, 3, 2):  # left first: the face lies on the left of the walk
                    nd = (d + turn) % 4
                    if nb[w][nd] >= 0:
                        break
                turns.append(turn)
                v, d = w, nd
            winding = turns.count(1) - turns.count(3)  # +4: a bounded face (counter-clockwise); -4: an outline
            if winding > 0:
                corners = [cycle[(k + 1) % len(cycle)] for k, tr in enumerate(turns) if tr != 0]
                if winding != 4 or len(corners) != 4:
                    bad = [cycle[(k + 1) % len(cycle)] for k, tr in enumerate(turns) if tr in (2, 3)]
                    where = bad[0] if bad else cycle[0]
                    raise InvalidInput(
                        f"Rule 1 violated: the face with corners {corners} is not a rectangle (a reflex corner at "
                        f"vertex {where}, ({xy[where][0]:g}, {xy[where][1]:g})), so the knot-interval sums of its "
                        "opposite sides differ; every face must be a rectangle",
                        code="rule1_violated",
                        field=("vertices", where),
                    )
                ss = [xy[c][0] for c in corners]
                ts = [xy[c][1] for c in corners]
                faces.append((min(ss), max(ss), min(ts), max(ts)))
            else:
                outer.append(cycle)
    if len(outer) != 1:
        raise InvalidInput(
            f"the mesh falls into {len(outer)} separate pieces; it must be one subdivision of a rectangle",
            code="disconnected_mesh",
            field=("edges",),
        )
    on_box = all(xy[c][0] in (s_min, s_max) or xy[c][1] in (t_min, t_max) for c in outer[0])
    area = sum((f[1] - f[0]) * (f[3] - f[2]) for f in faces)
    box = (s_max - s_min) * (t_max - t_min)
    if not on_box or abs(area - box) > 1e-12 * max(box, 1e-300):
        raise InvalidInput(
            f"the boundary of the mesh is not the rectangle [{s_min:g}, {s_max:g}] x [{t_min:g}, {t_max:g}] "
            "(its outline must be covered by edges)",
            code="non_rectangular_boundary",
            field=("edges",),
        )
    return _Topology(
        st=st,
        edges=edges,
        source=source,
        nbr=nbr,
        faces=np.array(faces, dtype=np.float64).reshape(-1, 4),
        vlines=_lines(st, edges, vertical=True),
        hlines=_lines(st, edges, vertical=False),
        bbox=(s_min, s_max, t_min, t_max),
    )


# ======================================================================= input arrays
def vertex_arrays(
    vertices: Sequence[tuple[float, float, Any, float | None]],
) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
    """``(s, t, point, weight or None)`` per vertex -> (n, 2) knot coordinates, (n, 3) points, weights.

    Weights are all-or-default: a vertex without a weight has weight 1 when any other has one.

    Raises:
        InvalidInput: ``not_finite`` (``vertices.<i>.s`` / ``.t``), a point rule (``vertices.<i>.point``).
    """
    st = np.empty((len(vertices), 2))
    pts: list[Any] = []
    w = np.ones(len(vertices))
    any_weight = False
    for i, (s, t, point, weight) in enumerate(vertices):
        for j, (name, x) in enumerate((("s", s), ("t", t))):
            if not np.isfinite(float(x)):
                raise InvalidInput(f"{name} must be finite", code="not_finite", field=("vertices", i, name))
            st[i, j] = float(x)
        pts.append(check_points(point, ("vertices", i, "point"), ndim=0))
        if weight is not None:
            any_weight = True
            w[i] = float(weight)
    points = np.array(pts, dtype=np.float64).reshape(-1, 3)
    return st, points, (w if any_weight else None)


def _edges_array(raw: Any, n: int) -> np.ndarray:
    if isinstance(raw, str | bytes | Mapping) or not isinstance(raw, Sequence):
        raise InvalidInput("edges must be a list of [a, b] vertex index pairs", code="bad_type", field=("edges",))
    out = np.empty((len(raw), 2), dtype=np.int64)
    for i, e in enumerate(raw):
        if isinstance(e, str | bytes | Mapping) or not isinstance(e, Sequence) or len(e) != 2:
            raise InvalidInput("an edge is a pair [a, b] of vertex indices", code="bad_shape", field=("edges", i))
        for j, x in enumerate(e):
            if isinstance(x, bool) or not isinstance(x, int | np.integer):
                raise InvalidInput("vertex indices must be integers", code="bad_type", field=("edges", i, j))
            if not 0 <= int(x) < n:
                raise InvalidInput(
                    f"vertex index {int(x)} out of range 0..{n - 1}", code="bad_index", field=("edges", i, j)
                )
            out[i, j] = int(x)
    return out


# ======================================================================= the surface
@dataclass(frozen=True, eq=False)
class TSplineSurface(Surface):
    """A bicubic (rational) T-spline on a T-mesh (Ch.9 §6; math-spec §11).

    Attributes:
        st: (n, 2) knot coordinates (s, t) of the vertices (= anchors), pairwise distinct.
        points: (n, 3) control points P_i.
        weights: (n,) weights w_i > 0, or None (all 1).
        edges: (m, 2) vertex index pairs, each on a common s or t line (an edge may pass through
            other vertices; it is split there).
        conversion: ``"nurbs"`` (one clamped NURBS by global refinement) or ``"bezier_extraction"``
            (one rational bicubic Bézier patch per cell of the global grid inside the domain).

    Raises:
        InvalidInput: ``too_few_vertices``, ``too_many_vertices``, ``duplicate_vertex``,
            ``knots_too_close``, ``too_few_lines``, ``too_many_lines``, ``bad_index``, ``degenerate_edge``,
            ``edge_not_axis_aligned``, ``duplicate_edge``, ``edges_cross``, ``isolated_vertex``,
            ``dangling_edge``, ``rule1_violated``, ``disconnected_mesh``, ``non_rectangular_boundary``,
            ``zero_denominator``, ``bad_value`` (conversion), and those of the point and weight checks.
    """

    kind: ClassVar[str] = "tspline"

    st: np.ndarray
    points: np.ndarray
    weights: np.ndarray | None
    edges: np.ndarray
    conversion: str = "nurbs"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        st = as_float_array(self.st, ("vertices",), ndim=2)
        if st.shape[1] != 2:
            raise InvalidInput("vertex coordinates must be (s, t) pairs", code="bad_shape", field=("vertices",))
        n = st.shape[0]
        if n < 4:
            raise InvalidInput(f"at least 4 vertices are needed, got {n}", code="too_few_vertices", field=("vertices",))
        if n > MAX_VERTICES:
            raise InvalidInput(
                f"at most {MAX_VERTICES} vertices, got {n}", code="too_many_vertices", field=("vertices",)
            )
        pts = check_points(self.points, ("points",), ndim=1)
        if pts.shape[0] != n:
            raise InvalidInput(f"{pts.shape[0]} points for {n} vertices", code="shape_mismatch", field=("vertices",))
        w: np.ndarray | None = None
        if self.weights is not None:
            w = as_float_array(self.weights, ("vertices",), ndim=1)
            if w.shape[0] != n:
                raise InvalidInput("one weight per vertex", code="shape_mismatch", field=("vertices",))
            low = w < limits.MIN_WEIGHT
            if low.any():
                i = int(np.flatnonzero(low)[0])
                raise InvalidInput(
                    f"weights must be > 0 (at least {limits.MIN_WEIGHT:g}); got {w[i]:g}",
                    code="weight_not_positive",
                    field=("vertices", i, "weight"),
                )
            if float(w.max() / w.min()) > limits.MAX_WEIGHT_RATIO:
                raise InvalidInput(
                    f"max(weight)/min(weight) must be <= {limits.MAX_WEIGHT_RATIO:g}",
                    code="weight_ratio_too_large",
                    field=("vertices",),
                )
        if not isinstance(self.conversion, str) or self.conversion not in CONVERSIONS:
            raise InvalidInput(
                f"conversion must be one of {', '.join(CONVERSIONS)}; got {self.conversion!r}",
                code="bad_value",
                field=("conversion",),
            )
        # duplicates
        order = np.lexsort((st[:, 1], st[:, 0]))
        same = np.all(st[order][1:] == st[order][:-1], axis=1)
        if same.any():
            k = int(np.flatnonzero(same)[0])
            i, j = sorted((int(order[k]), int(order[k + 1])))
            raise InvalidInput(
                f"vertices {i} and {j} have the same knot coordinates ({st[i, 0]:g}, {st[i, 1]:g})",
                code="duplicate_vertex",
                field=("vertices", j),
            )
        gs, gt = np.unique(st[:, 0]), np.unique(st[:, 1])
        for name, g, col in (("s", gs, 0), ("t", gt, 1)):
            if g.size < 4:
                raise InvalidInput(
                    f"at least 4 distinct {name} coordinates are needed for a non-empty bicubic domain, got {g.size}",
                    code="too_few_lines",
                    field=("vertices",),
                )
            if g.size > limits.MAX_POLES_PER_DIRECTION:
                raise InvalidInput(
                    f"at most {limits.MAX_POLES_PER_DIRECTION} distinct {name} coordinates, got {g.size}",
                    code="too_many_lines",
                    field=("vertices",),
                )
            gap = np.diff(g) < limits.MIN_KNOT_SPACING * float(g[-1] - g[0])
            if gap.any():
                x = float(g[int(np.flatnonzero(gap)[0]) + 1])
                i = int(np.flatnonzero(st[:, col] == x)[0])
                raise InvalidInput(
                    f"distinct {name} coordinates must be at least {limits.MIN_KNOT_SPACING:g} x their range apart "
                    f"(vertex {i}, {name} = {x:.17g})",
                    code="knots_too_close",
                    field=("vertices", i, name),
                )
        if gs.size * gt.size > limits.MAX_POLES:
            raise InvalidInput(
                f"the global grid {gs.size} x {gt.size} exceeds {limits.MAX_POLES} cells",
                code="too_many_lines",
                field=("vertices",),
            )
        e = np.asarray(self.edges)
        if e.ndim != 2 or (e.size and e.shape[1] != 2):
            raise InvalidInput("edges must be pairs of vertex indices", code="bad_shape", field=("edges",))
        e = _edges_array(e.tolist(), n)
        for i, (a, b) in enumerate(e.tolist()):
            if a == b:
                raise InvalidInput(f"edge {i} joins vertex {a} to itself", code="degenerate_edge", field=("edges", i))
            if st[a, 0] != st[b, 0] and st[a, 1] != st[b, 1]:
                raise InvalidInput(
                    f"edge {i} from ({st[a, 0]:g}, {st[a, 1]:g}) to ({st[b, 0]:g}, {st[b, 1]:g}) is not on a common "
                    "s or t line",
                    code="edge_not_axis_aligned",
                    field=("edges", i),
                )
        topo = _topology(st, e)
        set_ = object.__setattr__
        set_(self, "st", frozen(st))
        set_(self, "points", frozen(pts))
        set_(self, "weights", None if w is None else frozen(w))
        ee = e.copy()
        ee.setflags(write=False)
        set_(self, "edges", ee)
        self._cache["topology"] = topo
        self._prepare(topo, gs, gt)

    # ----------------------------------------------------------------- spec
    def to_spec(self) -> dict[str, Any]:
        verts: list[dict[str, Any]] = []
        for i in range(self.st.shape[0]):
            v: dict[str, Any] = {
                "s": float(self.st[i, 0]),
                "t": float(self.st[i, 1]),
                "point": self.points[i].tolist(),
            }
            if self.weights is not None:
                v["weight"] = float(self.weights[i])
            verts.append(v)
        return {
            "kind": self.kind,
            "vertices": verts,
            "edges": self.edges.tolist(),
            "conversion": self.conversion,
        }

    # ----------------------------------------------------------------- precomputation
    def _prepare(self, topo: _Topology, gs: np.ndarray, gt: np.ndarray) -> None:
        n = self.st.shape[0]
        sk = np.empty((n, 5))
        tk = np.empty((n, 5))
        for i in range(n):
            a, b = topo.knots(float(self.st[i, 0]), float(self.st[i, 1]))
            sk[i], tk[i] = a, b
        w = np.ones(n) if self.weights is None else self.weights
        hom = np.concatenate([self.points * w[:, None], w[:, None]], axis=1)
        # anchors covering each cell of the domain: cells ci = 1..Ns-3, cj = 1..Nt-3
        ncs, nct = gs.size - 3, gt.size - 3
        cs0 = np.clip(np.searchsorted(gs, sk[:, 0]), 1, gs.size - 2)
        cs1 = np.clip(np.searchsorted(gs, sk[:, 4]), 1, gs.size - 2)
        ct0 = np.clip(np.searchsorted(gt, tk[:, 0]), 1, gt.size - 2)
        ct1 = np.clip(np.searchsorted(gt, tk[:, 4]), 1, gt.size - 2)
        ns_, nt_ = np.maximum(cs1 - cs0, 0), np.maximum(ct1 - ct0, 0)
        counts = ns_ * nt_
        anchor = np.repeat(np.arange(n), counts)
        off = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
        ci = cs0[anchor] + off // np.maximum(nt_[anchor], 1)
        cj = ct0[anchor] + off % np.maximum(nt_[anchor], 1)
        cell = (ci - 1) * nct + (cj - 1)
        order = np.argsort(cell, kind="stable")
        cell, anchor, ci, cj = cell[order], anchor[order], ci[order], cj[order]
        per = np.bincount(cell, minlength=ncs * nct)
        if np.any(per == 0):
            c = int(np.flatnonzero(per == 0)[0])
            a0, b0 = c // nct + 1, c % nct + 1
            raise InvalidInput(
                f"no blending function covers the cell [{gs[a0]:g}, {gs[a0 + 1]:g}] x [{gt[b0]:g}, {gt[b0 + 1]:g}] of "
                "the domain: Σ w_i B_i = 0 there",
                code="zero_denominator",
                field=("vertices",),
            )
        width = int(per.max())
        slot = np.arange(cell.size) - np.repeat(np.cumsum(per) - per, per)
        table = np.full((ncs * nct, width), -1, dtype=np.int64)
        table[cell, slot] = anchor
        js = np.full((ncs * nct, width), -1, dtype=np.int64)
        jt = np.full((ncs * nct, width), -1, dtype=np.int64)
        js[cell, slot] = (sk[anchor] <= gs[ci][:, None]).sum(axis=1) - 1
        jt[cell, slot] = (tk[anchor] <= gt[cj][:, None]).sum(axis=1) - 1
        self._cache.update(
            s_knots=frozen(sk),
            t_knots=frozen(tk),
            s_taylor=frozen(_taylor_table(sk)),
            t_taylor=frozen(_taylor_table(tk)),
            hom=frozen(hom),
            gs=frozen(gs),
            gt=frozen(gt),
            table=table,
            js=js,
            jt=jt,
        )
        # the denominator at every node of the global grid inside the domain
        us, vs = gs[1 : gs.size - 1], gt[1 : gt.size - 1]
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        den = self._homogeneous(uu.ravel(), vv.ravel(), 0)[:, 0, 0, 3]
        if np.any(den <= 0.0):
            k = int(np.flatnonzero(den <= 0.0)[0])
            raise InvalidInput(
                f"Σ w_i B_i = 0 at ({uu.ravel()[k]:g}, {vv.ravel()[k]:g}) inside the domain",
                code="zero_denominator",
                field=("vertices",),
            )

    # ----------------------------------------------------------------- properties
    @property
    def topology(self) -> _Topology:
        return self._cache["topology"]  # type: ignore[no-any-return]

    @property
    def global_knots(self) -> tuple[np.ndarray, np.ndarray]:
        """The distinct s and t coordinates of the mesh (s_0 < ... < s_{N-1}), (t_0 < ... < t_{M-1})."""
        return self._cache["gs"], self._cache["gt"]

    def knot_vectors(self) -> tuple[np.ndarray, np.ndarray]:
        """(n, 5) s-knots and (n, 5) t-knots of every anchor by the ray rule (math-spec §11.1)."""
        return self._cache["s_knots"], self._cache["t_knots"]

    def faces(self) -> np.ndarray:
        """(F, 4) faces of the T-mesh as rectangles (s0, s1, t0, t1)."""
        return self.topology.faces.copy()

    def homogeneous_points(self) -> np.ndarray:
        """(n, 4) control points (w x, w y, w z, w)."""
        return self._cache["hom"]  # type: ignore[no-any-return]

    @property
    def rational(self) -> bool:
        return self.weights is not None and bool(np.any(self.weights != 1.0))

    # ----------------------------------------------------------------- evaluation
    def _cells(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        gs, gt = self.global_knots
        ci = np.clip(np.searchsorted(gs, u, side="right") - 1, 1, gs.size - 3)
        cj = np.clip(np.searchsorted(gt, v, side="right") - 1, 1, gt.size - 3)
        return ci, cj, (ci - 1) * (gt.size - 3) + (cj - 1)

    def _local(self, u: np.ndarray, v: np.ndarray, nder: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Anchors (m, K; -1 = none) active at each point and their factors N[s_i], N[t_i] with derivatives
        (the seed's pieces, precomputed per anchor in Taylor form about the span start)."""
        _, _, cell = self._cells(u, v)
        table, js, jt = self._cache["table"], self._cache["js"], self._cache["jt"]
        sk, tk = self.knot_vectors()
        a = table[cell]
        ok = a >= 0
        a0 = np.where(ok, a, 0)
        out = []
        for knots, spans, x, taylor in ((sk, js[cell], u, "s_taylor"), (tk, jt[cell], v, "t_taylor")):
            j = np.where(ok, spans, 0)
            coef = self._cache[taylor][a0, j] * ok[..., None]
            out.append(_taylor_eval(coef, x[:, None] - knots[a0, j], nder))
        return a, out[0], out[1]

    def _homogeneous(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, K, K, 4) derivatives of Σ w_i (P_i, 1) B_i at scattered points."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        hom = self.homogeneous_points()
        out = np.zeros((u.size, nder + 1, nder + 1, 4))
        mask = (np.add.outer(np.arange(nder + 1), np.arange(nder + 1)) <= nder).astype(np.float64)
        kk = nder + 1
        for c in range(0, u.size, _CHUNK):
            sl = slice(c, c + _CHUNK)
            a, fs, ft = self._local(u[sl], v[sl], nder)
            h = hom[np.where(a >= 0, a, 0)]  # the padding slots have zero factors
            # Σ_K fs[m,K,a] ft[m,K,b] h[m,K,:] as one batched product (m, a, K) @ (m, K, b*4)
            right = (ft[..., :, None] * h[..., None, :]).reshape(ft.shape[0], ft.shape[1], kk * 4)
            full = np.matmul(np.swapaxes(fs, 1, 2), right).reshape(-1, kk, kk, 4)
            out[sl] = full * mask[None, :, :, None]
        return out

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native derivatives from the blending-function sum (the seed's formula, rational quotient rule)."""
        if isinstance(nder, bool) or not isinstance(nder, int | np.integer) or nder < 0:
            raise InvalidInput("nder must be an integer >= 0", code="bad_value", field=("nder",))
        return rational_quotient(self._homogeneous(u, v, int(nder)), int(nder))

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """The blending-function sum on the tensor grid us x vs, cell block by cell block:
        (len(us), len(vs), nder+1, nder+1, 3).

        Inside one cell of the T-mesh the same anchors are active, their s-factors depend on u only and
        their t-factors on v only, so a block of the grid is one product
        (rows·(nder+1), K) @ (K, columns·(nder+1)·4) over the cell's K anchors.
        """
        if isinstance(nder, bool) or not isinstance(nder, int | np.integer) or nder < 0:
            raise InvalidInput("nder must be an integer >= 0", code="bad_value", field=("nder",))
        nder = int(nder)
        us = np.asarray(us, dtype=np.float64).ravel()
        vs = np.asarray(vs, dtype=np.float64).ravel()
        gs, gt = self.global_knots
        ci = np.clip(np.searchsorted(gs, us, side="right") - 1, 1, gs.size - 3)
        cj = np.clip(np.searchsorted(gt, vs, side="right") - 1, 1, gt.size - 3)
        table, js, jt = self._cache["table"], self._cache["js"], self._cache["jt"]
        sk, tk = self.knot_vectors()
        s_tay, t_tay = self._cache["s_taylor"], self._cache["t_taylor"]
        hom = self.homogeneous_points()
        kk = nder + 1
        mask = (np.add.outer(np.arange(kk), np.arange(kk)) <= nder).astype(np.float64)
        out = np.zeros((us.size, vs.size, kk, kk, 4))
        col_blocks = [(b, np.flatnonzero(cj == b)) for b in np.unique(cj)]
        for a in np.unique(ci):
            rows = np.flatnonzero(ci == a)
            for b, cols in col_blocks:
                cell = (int(a) - 1) * (gt.size - 3) + (int(b) - 1)
                ok = table[cell] >= 0
                anc, j_s, j_t = table[cell][ok], js[cell][ok], jt[cell][ok]
                fs = _taylor_eval(s_tay[anc, j_s][None], us[rows][:, None] - sk[anc, j_s][None], nder)
                ft = _taylor_eval(t_tay[anc, j_t][None], vs[cols][:, None] - tk[anc, j_t][None], nder)
                right = (ft[:, :, :, None] * hom[anc][None, :, None, :]).transpose(1, 0, 2, 3)
                left = fs.transpose(0, 2, 1).reshape(rows.size * kk, anc.size)
                blk = (left @ right.reshape(anc.size, -1)).reshape(rows.size, kk, cols.size, kk, 4)
                out[np.ix_(rows, cols)] = blk.transpose(0, 2, 1, 3, 4) * mask[None, None, :, :, None]
        d = rational_quotient(out.reshape(-1, kk, kk, 4), nder)
        return d.reshape(us.size, vs.size, kk, kk, 3)

    def blending_values(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, n) values B_i(s, t) of every anchor's blending function (unweighted), dense."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        a, fs, ft = self._local(u, v, 0)
        out = np.zeros((u.size, self.st.shape[0]))
        rows = np.repeat(np.arange(u.size), a.shape[1])
        ok = a.ravel() >= 0
        np.add.at(out, (rows[ok], a.ravel()[ok]), (fs[..., 0] * ft[..., 0]).ravel()[ok])
        return out

    # ----------------------------------------------------------------- Surface protocol
    def domain(self) -> Domain:
        gs, gt = self.global_knots
        return (float(gs[1]), float(gs[-2])), (float(gt[1]), float(gt[-2]))

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        gs, gt = self.global_knots
        return gs[1:-1].copy(), gt[1:-1].copy()

    def control_points(self) -> np.ndarray:
        return self.points

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            if self.conversion == "nurbs":
                patch = self.to_nurbs()
                conv = Conversion((patch,), True, 0.0, identity_map, "tspline_nurbs_global_refinement")
            else:
                patches = self.bezier_patches()
                conv = Conversion(patches, True, 0.0, self._element_map, "tspline_bezier_extraction")
            self._cache["conversion"] = conv
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def _element_map(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        _, _, cell = self._cells(u, v)
        return cell.astype(np.int64), u, v

    # ----------------------------------------------------------------- conversion (a): one NURBS
    def nurbs_coefficients(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Global refinement (math-spec §11.5(a)): the flat knots U, V (boundary triple) and the
        (N, M, 4) homogeneous poles ``C^w_ab = Σ_i w_i α_ia β_ib (P_i, 1)`` of the unclamped NURBS."""
        gs, gt = self.global_knots
        sk, tk = self.knot_vectors()
        u_flat = np.concatenate([[gs[0]] * 3, gs[1:-1], [gs[-1]] * 3])
        v_flat = np.concatenate([[gt[0]] * 3, gt[1:-1], [gt[-1]] * 3])
        alpha = _global_rows(sk, u_flat)
        beta = _global_rows(tk, v_flat)
        h = np.einsum("ia,ib,ic->abc", alpha, beta, self.homogeneous_points(), optimize=True)
        return u_flat, v_flat, h

    def to_nurbs(self) -> BSplineSurface:
        """One bicubic NURBS equal to the T-spline, clamped to the domain (math-spec §11.5(a), §3.3).

        Raises:
            InvalidInput: a pole over the domain gets weight 0 (code ``zero_weight_pole``).
        """
        u_flat, v_flat, h = self.nurbs_coefficients()
        (s0, s1), (t0, t1) = self.domain()
        u_flat, h = _clamp_1d(u_flat, h, s0, s1)
        hv = np.swapaxes(h, 0, 1)
        v_flat, hv = _clamp_1d(v_flat, hv, t0, t1)
        h = np.swapaxes(hv, 0, 1)
        return _patch_from_homogeneous(u_flat, v_flat, h)

    # ----------------------------------------------------------------- conversion (b): Bézier extraction
    def bezier_patches(self) -> tuple[BSplineSurface, ...]:
        """One rational bicubic Bézier patch per cell of the global grid inside the domain, in the order
        ``(i - 1) * (M - 3) + (j - 1)`` for the cell [s_i, s_{i+1}] x [t_j, t_{j+1}] (math-spec §11.5(b))."""
        gs, gt = self.global_knots
        table = self._cache["table"]
        nct = gt.size - 3
        cells = np.arange(table.shape[0])
        ci, cj = cells // nct + 1, cells % nct + 1
        q = _extract(self, table, gs[ci], gs[ci + 1], gt[cj], gt[cj + 1])
        out = []
        for c in range(cells.size):
            e0, e1, f0, f1 = gs[ci[c]], gs[ci[c] + 1], gt[cj[c]], gt[cj[c] + 1]
            out.append(_patch_from_homogeneous(np.array([e0] * 4 + [e1] * 4), np.array([f0] * 4 + [f1] * 4), q[c]))
        return tuple(out)

    def extraction_operators(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """Per element of ``bezier_patches``: (anchor indices (K,), extraction matrix (K, 16)) with
        ``Q^w[k*4+l] = Σ_K C[K, k*4+l] w_K (P_K, 1)`` (Scott et al. 2011)."""
        gs, gt = self.global_knots
        table = self._cache["table"]
        nct = gt.size - 3
        sk, tk = self.knot_vectors()
        out = []
        for c in range(table.shape[0]):
            a = table[c][table[c] >= 0]
            i, j = c // nct + 1, c % nct + 1
            k = a.size
            rs = _bernstein_rows(sk[a], np.full(k, gs[i]), np.full(k, gs[i + 1]))
            rt = _bernstein_rows(tk[a], np.full(k, gt[j]), np.full(k, gt[j + 1]))
            out.append((a.copy(), np.einsum("ak,al->akl", rs, rt).reshape(k, 16)))
        return out


# ----------------------------------------------------------------- conversion helpers
def _split_to(knots: Knots, targets: Sequence[float]) -> list[tuple[Knots, float]]:
    """Express N[knots] in the functions with every value of ``targets`` inside the support inserted
    (one value at a time into every piece, equal pieces merged: O(r^2), not 2^r paths)."""
    pieces: dict[Knots, float] = {knots: 1.0}
    for x in sorted({float(t) for t in targets}):
        if not knots[0] < x < knots[4]:
            continue
        nxt: dict[Knots, float] = {}
        for k, c in pieces.items():
            if k[0] < x < k[4] and x not in k:
                for kk, cc in insert_blending_knot(k, x):
                    if cc != 0.0:
                        nxt[kk] = nxt.get(kk, 0.0) + c * cc
            else:
                nxt[k] = nxt.get(k, 0.0) + c
        pieces = nxt
    return list(pieces.items())


def _global_rows(knots: np.ndarray, flat: np.ndarray) -> np.ndarray:
    """(n, N) coefficients α_ia of every anchor's N[s_i] in the basis of the flat knot vector."""
    windows = {tuple(flat[a : a + 5].tolist()): a for a in range(flat.size - 4)}
    values = sorted(set(flat.tolist()))
    out = np.zeros((knots.shape[0], flat.size - 4))
    for i in range(knots.shape[0]):
        k = knots[i].tolist()
        for piece, c in _split_to((k[0], k[1], k[2], k[3], k[4]), values):
            a = windows.get(piece)
            if a is None:  # pragma: no cover - knots are subsets of the global grid with its padding
                raise RuntimeError(f"refined knots {piece} are not a window of the global knot vector")
            out[i, a] += c
    return out


def _clamp_1d(flat: np.ndarray, h: np.ndarray, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    """The part over [a, b] of a cubic spline (axis 0 of ``h``), end multiplicities 4 (math-spec §3.3)."""
    p = 3
    for x in (a, b):
        have = int(np.sum(flat == x))
        if have < p:
            flat, h = insert_knot_1d(flat, p, h, x, p - have)
    last_a = int(np.flatnonzero(flat == a)[-1])
    first_b = int(np.flatnonzero(flat == b)[0])
    k = last_a - p + 1
    new_flat = np.concatenate(([a] * (p + 1), flat[last_a + 1 : first_b], [b] * (p + 1)))
    return new_flat, h[k - 1 : first_b]


def _patch_from_homogeneous(u_flat: np.ndarray, v_flat: np.ndarray, h: np.ndarray) -> BSplineSurface:
    w = h[..., 3]
    if np.any(w < limits.MIN_WEIGHT):
        i, j = (int(x) for x in np.argwhere(w < limits.MIN_WEIGHT)[0])
        raise InvalidInput(
            f"the converted patch gets weight {w[i, j]:.3g} <= 0 at pole ({i}, {j}); OCCT needs positive weights",
            code="zero_weight_pole",
            field=("vertices",),
        )
    rational = bool(np.abs(w - 1.0).max() > 1e-14)
    return BSplineSurface.from_homogeneous(3, 3, u_flat, v_flat, h, rational)


def _extract(
    surface: TSplineSurface, anchors: np.ndarray, e0: np.ndarray, e1: np.ndarray, f0: np.ndarray, f1: np.ndarray
) -> np.ndarray:
    """(c, 4, 4, 4) homogeneous Bézier nets of elements [e0,e1]x[f0,f1] from their anchors (c, K; -1 = none)."""
    sk, tk = surface.knot_vectors()
    hom = surface.homogeneous_points()
    c, k = anchors.shape
    ok = anchors >= 0
    a0 = np.where(ok, anchors, 0)
    rs = _bernstein_rows(sk[a0].reshape(-1, 5), np.repeat(e0, k), np.repeat(e1, k)).reshape(c, k, 4)
    rt = _bernstein_rows(tk[a0].reshape(-1, 5), np.repeat(f0, k), np.repeat(f1, k)).reshape(c, k, 4)
    h = np.where(ok[..., None], hom[a0], 0.0)
    return np.einsum("cak,cal,cax->cklx", rs, rt, h, optimize=True)


def bezier_element(surface: TSplineSurface, s_range: Sequence[float], t_range: Sequence[float]) -> BSplineSurface:
    """The rational bicubic Bézier patch of the T-spline over any element on which every blending
    function is one polynomial (e.g. the two-bay elements of Sederberg 2003 §5.2, or a global cell).

    Raises:
        InvalidInput: the element leaves the domain, is empty, or a blending function has a knot
            strictly inside it (code ``element_not_polynomial``).
    """
    e0, e1 = (float(x) for x in s_range)
    f0, f1 = (float(x) for x in t_range)
    (s0, s1), (t0, t1) = surface.domain()
    if not (s0 <= e0 < e1 <= s1 and t0 <= f0 < f1 <= t1):
        raise InvalidInput(
            f"the element [{e0:g}, {e1:g}] x [{f0:g}, {f1:g}] must be non-empty and inside the domain",
            code="element_outside_domain",
            field=("s_range",),
        )
    sk, tk = surface.knot_vectors()
    covers = (sk[:, 0] < e1) & (sk[:, 4] > e0) & (tk[:, 0] < f1) & (tk[:, 4] > f0)
    inner = np.any((sk > e0) & (sk < e1), axis=1) | np.any((tk > f0) & (tk < f1), axis=1)
    if np.any(covers & inner):
        i = int(np.flatnonzero(covers & inner)[0])
        raise InvalidInput(
            f"the blending function of vertex {i} has a knot inside the element: it is not one polynomial there",
            code="element_not_polynomial",
            field=("s_range",),
        )
    a = np.flatnonzero(covers)[None, :]
    q = _extract(surface, a, np.array([e0]), np.array([e1]), np.array([f0]), np.array([f1]))[0]
    return _patch_from_homogeneous(np.array([e0] * 4 + [e1] * 4), np.array([f0] * 4 + [f1] * 4), q)


# ======================================================================= local refinement
class _MeshBuilder:
    """A mutable T-mesh for refinement: vertices by coordinates, elementary edges, faces on demand."""

    def __init__(self, st: np.ndarray, edges: np.ndarray) -> None:
        self.coords: list[tuple[float, float]] = [(float(a), float(b)) for a, b in st.tolist()]
        self.index = {c: i for i, c in enumerate(self.coords)}
        self.edges: set[tuple[int, int]] = {(min(a, b), max(a, b)) for a, b in edges.tolist()}
        self._topo: _Topology | None = None

    def topology(self) -> _Topology:
        if self._topo is None:
            st = np.array(self.coords, dtype=np.float64)
            e = np.array(sorted(self.edges), dtype=np.int64).reshape(-1, 2)
            self._topo = _topology(st, e, elementary=True)
        return self._topo

    def _vertex(self, s: float, t: float) -> int:
        self.coords.append((s, t))
        self.index[(s, t)] = len(self.coords) - 1
        self._topo = None
        return len(self.coords) - 1

    def _edge_through(self, s: float, t: float) -> tuple[int, int] | None:
        """The elementary edge with (s, t) strictly inside it (a scan; no face extraction needed)."""
        for a, b in self.edges:
            (sa, ta), (sb, tb) = self.coords[a], self.coords[b]
            if ta == tb == t and min(sa, sb) < s < max(sa, sb):
                return (a, b)
            if sa == sb == s and min(ta, tb) < t < max(ta, tb):
                return (a, b)
        return None

    def _face(self, s: float, t: float) -> np.ndarray | None:
        f = self.topology().faces
        hit = np.flatnonzero((f[:, 0] < s) & (s < f[:, 1]) & (f[:, 2] < t) & (t < f[:, 3]))
        return None if hit.size == 0 else f[hit[0]]

    def _split(self, e: tuple[int, int], s: float, t: float) -> int:
        self.edges.discard(e)
        v = self._vertex(s, t)
        self.edges.add((min(e[0], v), max(e[0], v)))
        self.edges.add((min(e[1], v), max(e[1], v)))
        return v

    def _on_boundary(self, s: float, t: float) -> int:
        """A vertex at a point of the face boundaries (an existing vertex or a split edge)."""
        if (s, t) in self.index:
            return self.index[(s, t)]
        e = self._edge_through(s, t)
        if e is None:  # pragma: no cover - callers pass points on face sides
            raise RuntimeError(f"({s}, {t}) is not on an edge")
        return self._split(e, s, t)

    def _segment(self, vertical: bool, x: float, y0: float, y1: float) -> None:
        """Add the segment at s = x (vertical) or t = x from y0 to y1 through one face's interior."""
        pa = (x, y0) if vertical else (y0, x)
        pb = (x, y1) if vertical else (y1, x)
        a = self._on_boundary(*pa)
        b = self._on_boundary(*pb)
        self.edges.add((min(a, b), max(a, b)))
        self._topo = None

    def add_vertex(self, s: float, t: float, cross: bool = False) -> bool:
        """Make (s, t) a vertex: split the edge through it, or split its face by an s-edge (constant s)
        through it -- with ``cross``, by an s-edge and a t-edge (four faces, the point a cross)."""
        if (s, t) in self.index:
            return False
        f = self._face(s, t) if self._edge_through(s, t) is None else None
        if f is not None:
            self._segment(True, s, float(f[2]), float(f[3]))
        e = self._edge_through(s, t)
        if e is None:  # pragma: no cover - points come from inside the mesh rectangle
            raise RuntimeError(f"({s}, {t}) is outside the mesh")
        self._split(e, s, t)
        if f is not None and cross:
            self._segment(False, t, float(f[0]), s)
            self._segment(False, t, s, float(f[1]))
        return True

    def cover(self, vertical: bool, x: float, y: float) -> bool:
        """Make a vertical (s = x) or horizontal (t = x) edge contain the point at (x, y) (resp. (y, x))."""
        topo = self.topology()
        lines = topo.vlines if vertical else topo.hlines
        if lines.covers_at(x, y):
            return False
        s, t = (x, y) if vertical else (y, x)
        f = self._face(s, t)
        if f is not None:
            lo, hi = (float(f[2]), float(f[3])) if vertical else (float(f[0]), float(f[1]))
            self._segment(vertical, x, lo, hi)
            return True
        faces = topo.faces
        # the point lies on a perpendicular edge: grow into the face beyond it (above / right), else below / left
        if vertical:
            after = np.flatnonzero((faces[:, 0] < s) & (s < faces[:, 1]) & (faces[:, 2] == t))
            before = np.flatnonzero((faces[:, 0] < s) & (s < faces[:, 1]) & (faces[:, 3] == t))
        else:
            after = np.flatnonzero((faces[:, 2] < t) & (t < faces[:, 3]) & (faces[:, 0] == s))
            before = np.flatnonzero((faces[:, 2] < t) & (t < faces[:, 3]) & (faces[:, 1] == s))
        if after.size:
            g = faces[after[0]]
            self._segment(vertical, x, y, float(g[3] if vertical else g[1]))
        elif before.size:
            g = faces[before[0]]
            self._segment(vertical, x, float(g[2] if vertical else g[0]), y)
        else:  # pragma: no cover - a point on an edge always has a face on one side
            raise RuntimeError(f"no face next to ({s}, {t})")
        return True

    def has_direction(self, v: int, vertical: bool) -> bool:
        nbr = self.topology().nbr[v]
        return bool(nbr[_N] >= 0 or nbr[_S] >= 0) if vertical else bool(nbr[_E] >= 0 or nbr[_W] >= 0)


Piece = tuple[Knots, Knots]


def _check_inserts(surface: TSplineSurface, insert: Any) -> list[tuple[float, float]]:
    if isinstance(insert, str | bytes | Mapping) or not isinstance(insert, Sequence):
        raise InvalidInput("insert must be a list of (s, t) pairs", code="bad_type", field=("insert",))
    (s0, s1), (t0, t1) = surface.domain()
    gs, gt = surface.global_knots
    out: list[tuple[float, float]] = []
    seen: dict[tuple[float, float], int] = {}
    existing = {(float(a), float(b)) for a, b in surface.st.tolist()}
    new_s: dict[float, int] = {}
    new_t: dict[float, int] = {}
    for i, p in enumerate(insert):
        if isinstance(p, str | bytes | Mapping) or not isinstance(p, Sequence) or len(p) != 2:
            raise InvalidInput("an inserted point is a pair (s, t)", code="bad_shape", field=("insert", i))
        if any(isinstance(x, bool) or not isinstance(x, int | float | np.integer | np.floating) for x in p):
            raise InvalidInput("s and t must be numbers", code="bad_type", field=("insert", i))
        s, t = float(p[0]), float(p[1])
        if not (np.isfinite(s) and np.isfinite(t)):
            raise InvalidInput("s and t must be finite", code="not_finite", field=("insert", i))
        if not (s0 <= s <= s1 and t0 <= t <= t1):
            raise InvalidInput(
                f"({s:g}, {t:g}) lies outside the domain [{s0:g}, {s1:g}] x [{t0:g}, {t1:g}]",
                code="outside_domain",
                field=("insert", i),
            )
        if (s, t) in existing:
            raise InvalidInput(f"({s:g}, {t:g}) is already a vertex", code="existing_vertex", field=("insert", i))
        if (s, t) in seen:
            raise InvalidInput(
                f"({s:g}, {t:g}) is also insert {seen[(s, t)]}", code="duplicate_insert", field=("insert", i)
            )
        for x, g, new, name in ((s, gs, new_s, "s"), (t, gt, new_t, "t")):
            if x in g or x in new:
                continue
            near = np.abs(np.concatenate([g, list(new)]) - x).min()
            if near < limits.MIN_KNOT_SPACING * float(g[-1] - g[0]):
                raise InvalidInput(
                    f"{name} = {x:.17g} is closer than {limits.MIN_KNOT_SPACING:g} x the range to an existing "
                    f"{name} coordinate: the refined mesh would have knots too close",
                    code="knots_too_close",
                    field=("insert", i),
                )
            new[x] = i
        seen[(s, t)] = i
        out.append((s, t))
    return out


def _split_pieces(
    pieces: dict[Piece, dict[int, float]], knots_at: Callable[[float, float], tuple[Knots, Knots]]
) -> dict[Piece, dict[int, float]]:
    """Violation 1: refine every blending function missing a knot the mesh dictates at its anchor."""
    todo = list(pieces.items())
    out: dict[Piece, dict[int, float]] = {}
    while todo:
        (ks, kt), coef = todo.pop()
        ds, dt = knots_at(ks[2], kt[2])
        miss_s = [x for x in ds if ks[0] < x < ks[4] and x not in ks]
        miss_t = [y for y in dt if kt[0] < y < kt[4] and y not in kt]
        if miss_s or miss_t:
            if miss_s:
                (ka, ca), (kb, cb) = insert_blending_knot(ks, miss_s[0])
                parts = [((ka, kt), ca), ((kb, kt), cb)]
            else:
                (ka, ca), (kb, cb) = insert_blending_knot(kt, miss_t[0])
                parts = [((ks, ka), ca), ((ks, kb), cb)]
            for key, c in parts:
                if c != 0.0:
                    todo.append((key, {i: c * x for i, x in coef.items()}))
            continue
        acc = out.setdefault((ks, kt), {})
        for i, x in coef.items():
            acc[i] = acc.get(i, 0.0) + x
    return out


def _memo_knots(topo: _Topology) -> Callable[[float, float], tuple[Knots, Knots]]:
    memo: dict[tuple[float, float], tuple[Knots, Knots]] = {}

    def knots_at(s: float, t: float) -> tuple[Knots, Knots]:
        if (s, t) not in memo:
            memo[(s, t)] = topo.knots(s, t)
        return memo[(s, t)]

    return knots_at


def _extra_knot(have: Knots, want: Knots) -> float | None:
    """A knot of ``have`` the mesh does not dictate (Violation 2), once Violation 1 is resolved."""
    if have[3] != want[3]:
        return have[3]
    if have[4] != want[4]:
        return have[4]
    if have[1] != want[1]:
        return have[1]
    if have[0] != want[0]:
        return have[0]
    return None


def refine_with_matrix(surface: TSplineSurface, insert: Any) -> tuple[TSplineSurface, np.ndarray]:
    """Local refinement (Sederberg et al. 2004; math-spec §11.4) with its refinement matrix.

    Each point (s, t) of ``insert`` becomes a vertex: it splits the edge it lies on, or, strictly
    inside a face, the face is split into four by an s-edge and a t-edge crossing at the point. Then,
    until the T-mesh and the blending functions agree:

    1. Violation 1 -- a blending function lacks a knot the ray rule dictates at its anchor: refine it
       (``insert_blending_knot``; the pieces keep their coefficients, products of the c/d factors);
    2. a piece whose anchor (s_i2, t_i2) is not a vertex: add that vertex;
       Violation 2 -- a piece has a knot the mesh does not dictate: add the perpendicular edge that
       makes the ray hit it (splitting the face it crosses, or growing into the face beyond);
    3. Violation 3 -- a vertex without a blending function: add the perpendicular edge(s) through it.

    Every mesh change adds an edge or a vertex on the finite grid of coordinates, so the loop ends.
    Control points are updated in homogeneous coordinates, ``P̃^w = M P^w`` (erratum E14); the rows
    of M are the refinement coefficients, ``B_i = Σ_j M_ji B̃_j``. The refined mesh need not be
    analysis-suitable: where its blending functions do not sum to 1 the new weights absorb it, and
    a non-rational T-spline comes back rational (exactly the same surface).

    Args:
        surface: the T-spline.
        insert: points (s, t) inside the closed domain, not existing vertices.

    Returns:
        (the refined T-spline -- the old vertices first, in their order, then the new ones -- and the
        refinement matrix M, shape (n_new, n_old)).

    Raises:
        InvalidInput: naming ``insert.<i>``: ``bad_type``, ``bad_shape``, ``not_finite``,
            ``outside_domain``, ``existing_vertex``, ``duplicate_insert``, ``knots_too_close``;
            ``refinement_unresolved`` (field ``insert``) if the loop cannot make the mesh consistent.
    """
    if not isinstance(surface, TSplineSurface):
        raise InvalidInput("refine needs a tspline surface", code="bad_type", field=("surface",))
    points = _check_inserts(surface, insert)
    mesh = _MeshBuilder(surface.st, surface.topology.edges)
    for s, t in points:
        mesh.add_vertex(s, t, cross=True)
    sk, tk = surface.knot_vectors()
    pieces: dict[Piece, dict[int, float]] = {}
    for i in range(surface.st.shape[0]):
        a, b = sk[i].tolist(), tk[i].tolist()
        pieces[((a[0], a[1], a[2], a[3], a[4]), (b[0], b[1], b[2], b[3], b[4]))] = {i: 1.0}
    for _ in range(_MAX_REFINE_ROUNDS):
        topo = mesh.topology()
        knots_at = _memo_knots(topo)
        pieces = _split_pieces(pieces, knots_at)
        changed = False
        for ks, kt in list(pieces):
            if (ks[2], kt[2]) not in mesh.index:
                changed |= mesh.add_vertex(ks[2], kt[2])
        if changed:
            continue
        for ks, kt in list(pieces):
            ds, dt = knots_at(ks[2], kt[2])
            x = _extra_knot(ks, ds)
            if x is not None:
                changed |= mesh.cover(True, x, kt[2])
            y = _extra_knot(kt, dt)
            if y is not None:
                changed |= mesh.cover(False, y, ks[2])
        if changed:
            continue
        centres = {(ks[2], kt[2]) for ks, kt in pieces}
        lonely = [v for v, c in enumerate(mesh.coords) if c not in centres]
        if not lonely:
            break
        for v in lonely:
            s, t = mesh.coords[v]
            if not mesh.has_direction(v, vertical=True):
                changed |= mesh.cover(True, s, t)
            if not mesh.has_direction(v, vertical=False):
                changed |= mesh.cover(False, t, s)
        if not changed:
            raise InvalidInput(
                f"local refinement left {len(lonely)} control point(s) without a blending function "
                f"(first at {mesh.coords[lonely[0]]})",
                code="refinement_unresolved",
                field=("insert",),
            )
    else:  # pragma: no cover - bounded by the finite grid
        raise InvalidInput("local refinement did not converge", code="refinement_unresolved", field=("insert",))

    n_old, n_new = surface.st.shape[0], len(mesh.coords)
    matrix = np.zeros((n_new, n_old))
    for (ks, kt), coef in pieces.items():
        j = mesh.index[(ks[2], kt[2])]
        for i, x in coef.items():
            matrix[j, i] += x
    hom = matrix @ surface.homogeneous_points()
    w = hom[:, 3]
    weights: np.ndarray | None = w
    if surface.weights is None and float(np.abs(w - 1.0).max()) <= 1e-14:
        weights = None
    st = np.array(mesh.coords, dtype=np.float64)
    edges = np.array(sorted(mesh.edges), dtype=np.int64).reshape(-1, 2)
    try:
        new = TSplineSurface(st, hom[:, :3] / w[:, None], weights, edges, surface.conversion)
    except InvalidInput as exc:  # pragma: no cover - every mesh operation keeps the subdivision valid
        raise InvalidInput(
            f"local refinement produced an invalid mesh: {exc.message}", code="refinement_unresolved", field=("insert",)
        ) from exc
    return new, matrix


def refine(surface: TSplineSurface, insert: Any) -> TSplineSurface:
    """Local refinement: insert control points at ``insert`` = [(s, t), ...] without changing the
    surface (see ``refine_with_matrix`` for the algorithm and the errors)."""
    return refine_with_matrix(surface, insert)[0]


def refine_report(old: TSplineSurface, new: TSplineSurface, samples: int = 41) -> dict[str, Any]:
    """The check behind POST /v1/operations/tspline-refine: the old and new surfaces on a grid.

    The grid is ``samples`` x ``samples`` over the domain merged with every knot line of both meshes.

    Returns:
        ``{"max_deviation", "relative_deviation", "size", "samples", "vertices_before",
        "vertices_after", "edges_before", "edges_after", "same_domain"}``; deviations are
        Euclidean distances between the two evaluations.

    Raises:
        InvalidInput: samples outside 2..MAX_CHECK_SAMPLES (code ``samples_out_of_range``).
    """
    if isinstance(samples, bool) or not isinstance(samples, int) or not 2 <= samples <= limits.MAX_CHECK_SAMPLES:
        raise InvalidInput(
            f"samples must be between 2 and {limits.MAX_CHECK_SAMPLES}", code="samples_out_of_range", field=("samples",)
        )
    (s0, s1), (t0, t1) = old.domain()
    ku0, kv0 = old.knot_lines()
    ku1, kv1 = new.knot_lines()
    us = np.unique(np.concatenate([np.linspace(s0, s1, samples), ku0, ku1]))
    vs = np.unique(np.concatenate([np.linspace(t0, t1, samples), kv0, kv1]))
    us, vs = us[(us >= s0) & (us <= s1)], vs[(vs >= t0) & (vs <= t1)]
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    a = old.derivatives(uu.ravel(), vv.ravel(), 0)[:, 0, 0]
    b = new.derivatives(uu.ravel(), vv.ravel(), 0)[:, 0, 0]
    dev = float(np.linalg.norm(a - b, axis=-1).max())
    size = old.size()
    return {
        "max_deviation": dev,
        "relative_deviation": dev / size,
        "size": size,
        "samples": int(uu.size),
        "vertices_before": int(old.st.shape[0]),
        "vertices_after": int(new.st.shape[0]),
        "edges_before": int(old.topology.edges.shape[0]),
        "edges_after": int(new.topology.edges.shape[0]),
        "same_domain": old.domain() == new.domain(),
    }


# ======================================================================= examples
def _mesh_spec(
    s_lines: Mapping[float, tuple[float, float]],
    t_lines: Mapping[float, tuple[float, float]],
    point: Callable[[float, float], list[float]],
    weight: Callable[[float, float], float] | None,
) -> Spec:
    """A T-mesh from lines: vertical line s over [t_lo, t_hi], horizontal line t over [s_lo, s_hi];
    vertices at the intersections, edges between consecutive intersections along each line."""
    verts: dict[tuple[float, float], int] = {}
    for s, (a, b) in s_lines.items():
        for t, (c, d) in t_lines.items():
            if a <= t <= b and c <= s <= d:
                verts[(s, t)] = len(verts)
    edges: list[list[int]] = []
    for s in s_lines:
        col = sorted(t for (x, t) in verts if x == s)
        edges += [[verts[(s, p)], verts[(s, q)]] for p, q in zip(col[:-1], col[1:], strict=True)]
    for t in t_lines:
        row = sorted(x for (x, y) in verts if y == t)
        edges += [[verts[(p, t)], verts[(q, t)]] for p, q in zip(row[:-1], row[1:], strict=True)]
    vertices = []
    for (s, t), _ in sorted(verts.items(), key=lambda kv: kv[1]):
        v: dict[str, Any] = {"s": s, "t": t, "point": point(s, t)}
        if weight is not None:
            v["weight"] = weight(s, t)
        vertices.append(v)
    return {"kind": "tspline", "vertices": vertices, "edges": edges, "conversion": "nurbs"}


#: the T-mesh of math-spec §11.7 (TV-11.3 ... TV-11.6).
TV_S = (0.0, 1.0, 2.5, 3.0, 4.5, 6.0, 7.0, 8.5, 9.0)
TV_T = (0.0, 1.0, 2.0, 3.5, 4.0, 5.0, 6.5, 7.0, 8.0)


def _tv_point(s: float, t: float) -> list[float]:
    return [s, t, 0.1 * s * t - 0.05 * s * s + 0.3 * sin(t)]


def _tv_weight(s: float, t: float) -> float:
    a, b = TV_S.index(s), TV_T.index(t)
    return 1.0 + 0.5 * ((a + 2 * b) % 3)


def tv_mesh(junction: bool, rational: bool) -> Spec:
    """The math-spec §11.7 mesh: s_4 = 4.5 only for t <= 4 (``junction``) or full; weights w(a,b) or 1."""
    s_lines = {s: (0.0, 4.0 if (junction and s == 4.5) else 8.0) for s in TV_S}
    t_lines = {t: (0.0, 9.0) for t in TV_T}
    return _mesh_spec(s_lines, t_lines, _tv_point, _tv_weight if rational else None)


def _full_grid() -> Spec:
    """TV-11.3: the §11.7 mesh with every line full and rational weights: equals one NURBS."""
    return tv_mesh(junction=False, rational=True)


def _one_junction() -> Spec:
    """TV-11.4: the §11.7 mesh, one T-junction at (4.5, 4), rational weights w(a,b)."""
    return tv_mesh(junction=True, rational=True)


def _several_junctions() -> Spec:
    """T-junctions in both directions: two partial vertical lines and two partial horizontal lines,
    far enough apart that the T-junction extensions do not meet (analysis-suitable; Σ B_i = 1)."""
    ss = (0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0)
    ts = (0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0)
    s_lines = {s: (0.0, 9.0) for s in ss}
    t_lines = {t: (0.0, 10.0) for t in ts}
    s_lines[3.0] = (0.0, 4.0)  # T-junction (3, 4), pointing up
    s_lines[8.0] = (5.0, 9.0)  # T-junction (8, 5), pointing down
    t_lines[7.0] = (0.0, 5.0)  # T-junction (5, 7), pointing right
    t_lines[2.0] = (6.0, 10.0)  # T-junction (6, 2), pointing left

    def point(s: float, t: float) -> list[float]:
        return [s + 0.05 * t, t - 0.03 * s, 0.4 * sin(0.7 * s) + 0.02 * s * t]

    def weight(s: float, t: float) -> float:
        return 1.0 + 0.25 * ((int(s) + 3 * int(t)) % 4)

    return _mesh_spec(s_lines, t_lines, point, weight)


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "tspline_full_grid": ("TV-11.3 T-spline on a full grid with rational weights (equals one NURBS)", _full_grid),
    "tspline_one_junction": ("TV-11.4 T-mesh of math-spec §11.7: one T-junction at (4.5, 4), rational", _one_junction),
    "tspline_several_junctions": ("T-spline with T-junctions in both directions, rational", _several_junctions),
}
