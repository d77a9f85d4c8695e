"""Curved-knot B-spline surfaces (Ch.9 §5): interior knots that are polynomials in the other parameter.

math-spec §9. The u-knots are functions of v and the v-knots functions of u,

    u_0 <= u_1(v) <= ... <= u_{m+p}(v),    v_0 <= v_1(u) <= ... <= v_{n+q}(u),

with the boundary knots (the first and last degree + 1 of each vector, which fix the rectangular
domain) constant, and ``S(u, v) = Σ_i Σ_j P_ij N^v_{i,p}(u) N^u_{j,q}(v)``: at every (u, v) the
u-basis is Cox-de Boor on the u-knot vector frozen at that v, the v-basis Cox-de Boor on the
v-knot vector frozen at that u (when both directions are curved, u-knots depend on v and v-knots
on u, TV-9.2). Each knot entry is a polynomial ``c0 + c1 t + c2 t² + ...`` in the *value* of the
other parameter (over that parameter's domain, [0, 1] in the textbook examples).

Native evaluation is vectorized Cox-de Boor with a different knot vector per point (Piegl & Tiller
A2.2 run on per-point knot arrays). Derivatives are computed by forward-mode automatic
differentiation in truncated bivariate Taylor arithmetic: u, v and every knot polynomial are carried
as jets ``f + f_u du + f_v dv + f_uu du²/2 + f_uv du dv + f_vv dv²/2`` through the same recursion,
so ``∂/∂v`` includes the dependence of the u-knots on v (the chain rule through the knots) and the
second derivatives are exact too (no step size, rounding only). Where two knot functions touch
(the multiplicity rises at one point) the recursion takes the usual 0/0 := 0 convention; there the
derivatives are those of the frozen basis. On a tensor grid (``derivatives_grid``) the same jets run
line by line: on the line v = v_b the u-knot vector is frozen once (and on u = u_a the v-knot vector),
so the knot jets and the inverted Cox-de Boor denominators are computed per line, a straight
direction's basis once per line (contracted with the poles first), and only the products of the
recursion and the final contraction are per point.

Not a tensor-product NURBS: between knot curves each piece is rational in (u, v) over a domain
trimmed by the curves. The conversion is therefore an approximation, made in straightened
parameters: ``Reparametrization`` maps (u, v) to (s, t), piecewise linearly between the frozen knots,
so that every knot curve u = u_i(v) becomes the line s = s_i (s_i = the mean of u_i over v; constant
knots keep their value) and likewise for the v-knots. In (s, t) the surface is smooth inside every
rectangle between those lines, so a tensor B-spline of degree >= 5 with knots of full multiplicity on
the lines converges at its full rate and keeps a crease (multiplicity = degree) as a true C0 knot
line. ``fit_surface`` fits it by least squares on a dense tensor grid (which contains the knot
curves: they are grid lines), refining until the tolerance is met or ``FIT_MAX_POLES`` is reached,
and measures the error on a separate check grid (its lines include every knot curve) plus a local
search around its worst points (``exact=False``, ``max_error`` measured). ``param_map`` is the
straightening map (not affine: ``scales`` is None; ``Reparametrization.jacobian`` gives the chain
rule for derivatives). When both directions are curved the inverse map is a fixed point; should it
not converge the fit is made in (u, v) itself, with the knot curves sampled as curves.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from math import comb, factorial
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.basis import expand_knots
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.evaluation import rational_quotient
from ..core.fitting import fit_grid, lobatto_nodes
from ..core.surface import Conversion, Domain, Surface, identity_map
from ..core.validate import (
    as_float_array,
    check_degree,
    check_nder,
    check_pole_grid,
    check_tolerance,
    check_weights,
    frozen,
)

__all__ = [
    "CurvedKnotSurface",
    "Fit",
    "fit_surface",
    "Reparametrization",
    "polynomial_minimum",
    "knot_values",
    "MAX_KNOT_POLY_DEGREE",
    "CROSS_TOLERANCE",
    "FIT_MAX_POLES",
    "FIT_MAX_GRID",
    "DEFAULT_FIT_RELATIVE_TARGET",
    "EXAMPLES",
]

Spec = dict[str, Any]

#: highest degree of a knot polynomial.
MAX_KNOT_POLY_DEGREE = 12
#: knot differences down to -CROSS_TOLERANCE x (knot range) count as touching (rounding), not crossing.
CROSS_TOLERANCE = 1e-12
#: most poles per direction a fitted conversion may use.
FIT_MAX_POLES = 160
#: most fitting-grid (or check-grid) points per refinement step.
FIT_MAX_GRID = 400_000
#: the fit's target deviation, relative to the model's size, when no ``tolerance`` is given.
DEFAULT_FIT_RELATIVE_TARGET = 1e-9
#: refinement steps of the fit.
FIT_MAX_STEPS = 14
#: lowest degree of a fit (the pieces between knot curves are rational, not polynomial).
FIT_MIN_DEGREE = 5
#: Gauss-Seidel sweeps and relative step tolerance of the inverse reparametrization (both directions curved).
INVERSE_ITERATIONS = 200
INVERSE_TOLERANCE = 1e-15
#: parameters per chunk in the native evaluator (bounds the (M, k, L) jet temporaries).
_CHUNK = 32768
#: grid points per chunk in the grid evaluator.
_GRID_CHUNK = 8192


# ============================================================ knot polynomials
def knot_values(coeffs: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Every knot polynomial at every t (Horner): (len(t), L) for coefficients (L, D+1), increasing powers."""
    t = np.asarray(t, dtype=np.float64).ravel()
    out = np.broadcast_to(coeffs[:, -1], (t.size, coeffs.shape[0])).copy()
    for d in range(coeffs.shape[1] - 2, -1, -1):
        out = out * t[:, None] + coeffs[:, d]
    return out


def _polyval(c: np.ndarray, t: np.ndarray) -> np.ndarray:
    out = np.full(np.shape(t), c[-1], dtype=np.float64)
    for x in c[-2::-1]:
        out = out * t + x
    return out


def polynomial_minimum(c: Sequence[float] | np.ndarray, a: float, b: float) -> tuple[float, float]:
    """The minimum of ``c0 + c1 t + ...`` over [a, b] and a t where it is attained.

    Candidates: both ends, the real parts of the roots of the derivative inside [a, b]
    (``numpy.roots``; near-multiple roots come back slightly complex, their real parts are still
    candidates) and 65 equally spaced points (a safety net). Every candidate lies in [a, b], so the
    value returned is never below the true minimum; it reaches it up to rounding at the critical
    points.
    """
    c = np.trim_zeros(np.asarray(c, dtype=np.float64), "b")
    if c.size <= 1:
        return (float(c[0]) if c.size else 0.0), float(a)
    cand = [np.linspace(a, b, 65)]
    dc = c[1:] * np.arange(1, c.size)
    if dc.size > 1:
        roots = np.roots(dc[::-1])
        re = roots.real[np.abs(roots.imag) <= 1e-6 * max(1.0, abs(b - a)) + 1e-3 * np.abs(roots)]
        cand.append(re[(re >= a) & (re <= b)])
    t = np.concatenate(cand)
    vals = _polyval(c, t)
    i = int(np.argmin(vals))
    return float(vals[i]), float(t[i])


def _crossing(c: np.ndarray, a: float, b: float, at: float) -> float | None:
    """Where two knot functions cross: the last root of ``c`` in [a, b] before the most negative point
    ``at`` (the first one after it if there is none), or None."""
    c = np.trim_zeros(np.asarray(c, dtype=np.float64), "b")
    if c.size <= 1:
        return None
    roots = np.roots(c[::-1])
    re = roots.real[np.abs(roots.imag) <= 1e-9 * max(1.0, abs(b - a))]
    re = re[(re >= a - 1e-12) & (re <= b + 1e-12)]
    if re.size == 0:
        return None
    before = re[re <= at]
    return float(np.clip(before.max() if before.size else re.min(), a, b))


def knot_coefficients(entries: Sequence[float | Sequence[float]], name: str) -> np.ndarray:
    """Knot vector entries (numbers, or coefficient lists c0, c1, ... of a polynomial in the other
    parameter) -> (L, D+1) coefficients in increasing powers.

    Raises:
        InvalidInput: ``empty_array``, ``not_finite`` (naming ``name.<i>`` or ``name.<i>.poly``).
    """
    rows: list[np.ndarray] = []
    for i, entry in enumerate(entries):
        if isinstance(entry, Sequence):
            rows.append(as_float_array(list(entry), (name, i, "poly"), ndim=1))
        else:
            rows.append(as_float_array([entry], (name, i), ndim=1))
    if not rows:
        raise InvalidInput(f"{name} must not be empty", code="empty_array", field=(name,))
    width = max(r.size for r in rows)
    out = np.zeros((len(rows), width))
    for i, r in enumerate(rows):
        out[i, : r.size] = r
    return out


def _trimmed(coeffs: np.ndarray) -> np.ndarray:
    """Drop all-zero high-order columns (a constant vector has one column)."""
    nz = np.flatnonzero(np.any(coeffs != 0.0, axis=0))
    width = int(nz[-1]) + 1 if nz.size else 1
    return coeffs[:, : max(width, 1)]


# ============================================================ truncated Taylor arithmetic (jets)
class _Jets:
    """Bivariate truncated Taylor series of total order ``n``: arrays (M, ...) whose first axis runs
    over the monomials du^a dv^b with a + b <= n (``mono[i] = (a, b)``; index 0 is the value)."""

    def __init__(self, n: int) -> None:
        self.n = n
        self.mono = [(a, t - a) for t in range(n + 1) for a in range(t, -1, -1)]
        self.index = {m: i for i, m in enumerate(self.mono)}
        self.size = len(self.mono)
        pairs = sorted(
            (self.index[(a1 + a2, b1 + b2)], i, j)
            for i, (a1, b1) in enumerate(self.mono)
            for j, (a2, b2) in enumerate(self.mono)
            if a1 + b1 + a2 + b2 <= n
        )
        out = np.array([c for c, _, _ in pairs])
        self.left = np.array([i for _, i, _ in pairs])
        self.right = np.array([j for _, _, j in pairs])
        self.starts = np.flatnonzero(np.concatenate(([True], np.diff(out) != 0)))
        #: per monomial of a product, its (left, right) pairs in the same order
        self.terms = [[(i, j) for c, i, j in pairs if c == k] for k in range(self.size)]

    def unit(self, shape: tuple[int, ...]) -> np.ndarray:
        out = np.zeros((self.size,) + shape)
        out[0] = 1.0
        return out

    def mul(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        if self.n == 0:
            return x * y
        return np.add.reduceat(x[self.left] * y[self.right], self.starts, axis=0)

    def product(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """``mul`` term by term into one array (no gathered (pairs, ...) temporaries; x and y broadcast):
        the grid evaluator's product, equal to ``mul`` up to the order of the additions."""
        if self.n == 0:
            return x * y
        out = np.empty(np.broadcast_shapes(x.shape, y.shape))
        for k, ((i0, j0), *rest) in enumerate(self.terms):
            np.multiply(x[i0], y[j0], out=out[k])
            for i, j in rest:
                out[k] += x[i] * y[j]
        return out

    def div_or_zero(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """x / y, and 0 where y's value is 0 (Cox-de Boor's 0/0 := 0)."""
        ok = y[0] != 0.0
        safe0 = np.where(ok, y[0], 1.0)
        if self.n == 0:
            return np.where(ok, x / safe0, 0.0)
        e = y / safe0
        e[0] = 0.0
        inv = self.unit(y.shape[1:])
        term = inv.copy()
        for _ in range(self.n):  # 1/(1 + e) = Σ (-e)^k, exact at this order (e has no constant term)
            term = -self.mul(term, e)
            inv = inv + term
        return np.where(ok, self.mul(x, inv) / safe0, 0.0)


def _knot_jets(alg: _Jets, coeffs: np.ndarray, t: np.ndarray, along: int) -> tuple[np.ndarray, np.ndarray]:
    """Values (k, L), made non-decreasing, and jets (M, k, L) of the knots at the other parameter t.

    ``along`` = 1: the knots vary with v (powers of dv); 0: with u (powers of du).
    """
    L, width = coeffs.shape
    jets = np.zeros((alg.size, t.size, L))
    vals = np.maximum.accumulate(knot_values(coeffs, t), axis=1)  # rounding never un-sorts the vector
    for r in range(1, min(alg.n, width - 1) + 1):
        # r-th Taylor coefficient: Σ_d c_d C(d, r) t^(d - r)
        cr = coeffs[:, r:] * np.array([comb(d, r) for d in range(r, width)], dtype=np.float64)
        jets[alg.index[(0, r) if along == 1 else (r, 0)]] = knot_values(cr, t)
    jets[0] = vals
    return vals, jets


def _basis_jets(
    alg: _Jets, vals: np.ndarray, knots: np.ndarray, x: np.ndarray, p: int, n_poles: int
) -> tuple[np.ndarray, np.ndarray]:
    """Spans (k,) and the p+1 non-zero basis functions as jets (M, k, p+1): Piegl & Tiller A2.2 per point.

    Args:
        vals: (k, L) frozen knot values; knots: (M, k, L) their jets; x: (M, k) the parameter's jet.
    """
    k = x.shape[1]
    span = np.clip(np.sum(vals <= x[0][:, None], axis=1) - 1, p, n_poles - 1)
    rows = np.arange(k)
    one = alg.unit((k,))
    basis = [one]
    left: list[np.ndarray] = [one]
    right: list[np.ndarray] = [one]
    for j in range(1, p + 1):
        left.append(x - knots[:, rows, span + 1 - j])
        right.append(knots[:, rows, span + j] - x)
        saved = np.zeros_like(one)
        for r in range(j):
            temp = alg.div_or_zero(basis[r], right[r + 1] + left[j - r])
            basis[r] = saved + alg.mul(right[r + 1], temp)
            saved = alg.mul(left[j - r], temp)
        basis.append(saved)
    return span, np.stack(basis, axis=-1)


# ============================================================ the grid evaluator
@dataclass(frozen=True)
class _Lines:
    """One direction's knot vectors frozen on the lines of a grid (one vector per value of the other
    parameter, or a single one when the direction is straight).

    Attributes:
        degree, n_poles: of that direction.
        vals: (R, L) frozen knot values (non-decreasing).
        jets: (M, R * L) their jets, line-major.
        inverse_gaps: (degree, M, R * L) jets of 1 / (t_{k+j} - t_k) at [j - 1, :, line * L + k]
            (0 where the gap is 0: Cox-de Boor's 0/0 := 0; entries past L - j unused).
    """

    degree: int
    n_poles: int
    vals: np.ndarray
    jets: np.ndarray
    inverse_gaps: np.ndarray


def _lines(alg: _Jets, coeffs: np.ndarray, t: np.ndarray, along: int, degree: int) -> _Lines:
    """The knot vectors frozen at the other parameter's grid values t (``_knot_jets``), with the
    Cox-de Boor denominators t_{k+j} - t_k inverted once per line: they do not depend on the point."""
    vals, jets = _knot_jets(alg, coeffs, t, along)
    rows, width = vals.shape
    inv = np.zeros((degree, alg.size, rows, width))
    for j in range(1, degree + 1):
        gap = jets[:, :, j:] - jets[:, :, :-j]
        inv[j - 1, :, :, : width - j] = alg.div_or_zero(alg.unit(gap.shape[1:]), gap)
    return _Lines(
        degree,
        coeffs.shape[0] - degree - 1,
        vals,
        jets.reshape(alg.size, -1),
        inv.reshape(degree, alg.size, -1),
    )


def _windows(a: np.ndarray, width: int, axis: int) -> np.ndarray:
    """The runs of ``width`` consecutive entries of ``a`` along ``axis``: (..., n - width + 1, width, ...)
    with the run axis right after ``axis`` (a copy, contiguous, so that one gather fetches a run)."""
    runs = np.lib.stride_tricks.sliding_window_view(a, width, axis=axis)
    return np.ascontiguousarray(np.moveaxis(runs, -1, axis + 1))


def _contract(alg: _Jets, basis: np.ndarray, runs: np.ndarray) -> np.ndarray:
    """Σ_i basis_i runs_i as jets: basis (M, *pts, n), runs (*pts, M, n, dim) -> (M, *pts, dim)."""
    lead = np.broadcast_shapes(basis.shape[1:-1], runs.shape[:-3])
    out = np.empty((alg.size,) + lead + runs.shape[-1:])
    for k, terms in enumerate(alg.terms):
        out[k] = sum(np.einsum("...i,...ic->...c", basis[a], runs[..., b, :, :]) for a, b in terms)
    return out


def _line_basis(alg: _Jets, d: _Lines, x: np.ndarray, line: np.ndarray, own: int) -> tuple[np.ndarray, np.ndarray]:
    """Spans and basis jets (M, *shape, p+1) at parameters x on lines ``line`` (broadcast together).

    Piegl & Tiller A2.2 as in ``_basis_jets``, the knots and inverted denominators looked up per line;
    ``own`` is the jet slot of x's own first derivative (du or dv).
    """
    p, width = d.degree, d.vals.shape[1]
    # the span as pointwise (the last knot <= x, clipped to p .. n - 1): p + the interior knots <= x
    span = np.full(np.broadcast_shapes(x.shape, line.shape), p, dtype=np.int64)
    for k in range(p + 1, d.n_poles):
        span += d.vals[line, k] <= x
    base = line * width + span
    xj = np.zeros((alg.size,) + x.shape)
    xj[0] = x
    if alg.n:
        xj[own] = 1.0
    one = alg.unit(span.shape)
    basis = [one]
    left: list[np.ndarray] = [one]
    right: list[np.ndarray] = [one]
    for j in range(1, p + 1):
        left.append(xj - d.jets[:, base + 1 - j])
        right.append(d.jets[:, base + j] - xj)
        saved = np.zeros_like(one)
        for r in range(j):
            # the denominator right[r + 1] + left[j - r] is the gap t_{k+j} - t_k at k = span + 1 - j + r
            inv = d.inverse_gaps[j - 1][:, base + 1 - j + r]
            temp = inv if j == 1 else alg.product(basis[r], inv)  # basis[0] is 1 on the first level
            basis[r] = saved + alg.product(right[r + 1], temp)
            saved = alg.product(left[j - r], temp)
        basis.append(saved)
    return span, np.stack(basis, axis=-1)


# ============================================================ least-squares fitting (shared with ffd)
@dataclass(frozen=True)
class Fit:
    """A fitted B-spline and its measured deviation.

    Attributes:
        patch: the non-rational B-spline surface.
        max_error: the largest distance to the function found on the check grid, the check curves and
            the local search around the worst check points.
        met: ``max_error <= target``.
        steps: refinement steps run.
        description: for ``Conversion.method``.
    """

    patch: BSplineSurface
    max_error: float
    met: bool
    steps: int
    description: str


#: span fractions of the check grid (none of them is a Chebyshev–Lobatto node for degrees 1..8).
_CHECK_FRACTIONS = np.array([0.0, 0.1, 0.3, 0.45, 0.55, 0.7, 0.9])
#: worst check points refined by the local search, its grid per point and its rounds.
_POLISH_SEEDS = 24
_POLISH_GRID = 9
_POLISH_ROUNDS = 4


def _check_axis(flat: np.ndarray) -> np.ndarray:
    knots = np.unique(flat)
    pts = [a + (b - a) * _CHECK_FRACTIONS for a, b in zip(knots[:-1], knots[1:], strict=True)]
    return np.unique(np.concatenate(pts + [knots[-1:]]))


def _refine(flat: np.ndarray, span_err: np.ndarray, target: float, budget: int) -> np.ndarray:
    """Split (at the midpoint) the worst spans whose error exceeds ``target``, at most ``budget`` of them."""
    knots = np.unique(flat)
    bad = np.flatnonzero(span_err > target)
    if bad.size == 0 or budget <= 0:
        return flat
    bad = bad[np.argsort(-span_err[bad])][:budget]
    mids = 0.5 * (knots[bad] + knots[bad + 1])
    return np.sort(np.concatenate([flat, mids]))


def _span_of(knots: np.ndarray, t: np.ndarray) -> np.ndarray:
    return np.clip(np.searchsorted(knots, t, side="right") - 1, 0, knots.size - 2)


def _polish(
    err_at: Callable[[np.ndarray, np.ndarray], np.ndarray],
    seeds_u: np.ndarray,
    seeds_v: np.ndarray,
    hu: float,
    hv: float,
    box: Domain,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Local search for the maximum of the error: shrinking 9 x 9 grids around the worst points."""
    (u0, u1), (v0, v1) = box
    g = np.linspace(-1.0, 1.0, _POLISH_GRID)
    all_u, all_v, all_e = [seeds_u], [seeds_v], [err_at(seeds_u, seeds_v)]
    su, sv = seeds_u, seeds_v
    for _ in range(_POLISH_ROUNDS):
        uu = np.clip(su[:, None, None] + hu * g[None, :, None], u0, u1) + 0.0 * g[None, None, :]
        vv = np.clip(sv[:, None, None] + hv * g[None, None, :], v0, v1) + 0.0 * g[None, :, None]
        uu, vv = uu.ravel(), vv.ravel()
        e = err_at(uu, vv)
        all_u.append(uu)
        all_v.append(vv)
        all_e.append(e)
        top = np.argsort(-e)[: su.size]
        su, sv = uu[top], vv[top]
        hu, hv = hu / 4.0, hv / 4.0
    return np.concatenate(all_u), np.concatenate(all_v), np.concatenate(all_e)


def fit_surface(
    grid_values: Callable[[np.ndarray, np.ndarray], np.ndarray],
    point_values: Callable[[np.ndarray, np.ndarray], np.ndarray],
    p: int,
    q: int,
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    target: float,
    curves: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None,
    max_poles: int = FIT_MAX_POLES,
) -> Fit:
    """Least-squares tensor B-spline fit of a function on a rectangle, refined adaptively.

    Each step fits the poles on a tensor grid of p + 2 (q + 2) Chebyshev–Lobatto nodes per knot
    span, merged with the parameters of the points that ``curves`` returns at the span ends (so the
    grid contains points of every special curve); the tensor least-squares problem is separable and
    solved direction by direction (``core.fitting.fit_grid``, QR). The error is then measured on a
    *different* grid (7 points per span at fractions 0, .1, .3, .45, .55, .7, .9, plus the domain end), at the points
    ``curves`` returns for the check grid's rows and columns, and by a local search (shrinking
    9 x 9 grids) around the 24 worst of those points; spans whose error exceeds ``target`` are
    halved (worst first, within ``max_poles``). The best step is returned.

    Args:
        grid_values: (us, vs) -> (len(us), len(vs), 3) values of the function on a tensor grid.
        point_values: (u, v) -> (k, 3) values at scattered parameters.
        p, q: degrees of the fit.
        u_flat, v_flat: starting clamped knot vectors (their domain and knots are kept).
        target: the deviation to reach.
        curves: (us, vs) -> scattered (u, v) on special curves (e.g. knot curves).
        max_poles: most poles per direction.

    Returns:
        The best fit found; ``met`` tells whether ``target`` was reached.
    """
    best: Fit | None = None
    step = 0
    box = ((float(u_flat[0]), float(u_flat[-1])), (float(v_flat[0]), float(v_flat[-1])))
    for step in range(1, FIT_MAX_STEPS + 1):
        us, vs = lobatto_nodes(u_flat, p), lobatto_nodes(v_flat, q)
        if curves is not None:
            cu, cv = curves(np.unique(u_flat), np.unique(v_flat))
            us = np.unique(np.concatenate([us, cu]))
            vs = np.unique(np.concatenate([vs, cv]))
        nu, nv = u_flat.size - p - 1, v_flat.size - q - 1
        if best is not None and us.size * vs.size > FIT_MAX_GRID:
            break
        # every span holds p + 2 (q + 2) nodes: full column rank, QR
        poles = fit_grid(grid_values(us, vs), u_flat, p, us, v_flat, q, vs, "qr")  # data (Mu, Mv, 3)
        patch = BSplineSurface.from_flat(p, q, u_flat, v_flat, poles)

        def err_at(a: np.ndarray, b: np.ndarray, patch: BSplineSurface = patch) -> np.ndarray:
            return np.linalg.norm(patch.derivatives(a, b, 0)[:, 0, 0] - point_values(a, b), axis=-1)  # type: ignore[no-any-return]

        cu_axis, cv_axis = _check_axis(u_flat), _check_axis(v_flat)
        while cu_axis.size * cv_axis.size > FIT_MAX_GRID:
            cu_axis, cv_axis = cu_axis[::2], cv_axis[::2]
        grid = patch.derivatives_grid(cu_axis, cv_axis, 0)[:, :, 0, 0] - grid_values(cu_axis, cv_axis)
        grid_err = np.linalg.norm(grid, axis=-1)
        uu, vv = np.meshgrid(cu_axis, cv_axis, indexing="ij")
        pu, pv, pe = uu.ravel(), vv.ravel(), grid_err.ravel()
        if curves is not None:
            ku, kv = curves(cu_axis, cv_axis)
            if ku.size:
                pu, pv, pe = np.concatenate([pu, ku]), np.concatenate([pv, kv]), np.concatenate([pe, err_at(ku, kv)])
        worst = np.argsort(-pe)[:_POLISH_SEEDS]
        hu = float(np.max(np.diff(cu_axis)))
        hv = float(np.max(np.diff(cv_axis)))
        lu, lv, le = _polish(err_at, pu[worst], pv[worst], hu, hv, box)
        pu, pv, pe = np.concatenate([pu, lu]), np.concatenate([pv, lv]), np.concatenate([pe, le])
        err = float(pe.max())
        uk, vk = np.unique(u_flat), np.unique(v_flat)
        span_u = np.zeros(uk.size - 1)
        span_v = np.zeros(vk.size - 1)
        np.maximum.at(span_u, _span_of(uk, pu), pe)
        np.maximum.at(span_v, _span_of(vk, pv), pe)
        if best is None or err < best.max_error:
            desc = (
                f"least-squares fit of bidegree ({p}, {q}) with {nu} x {nv} poles on a {us.size} x {vs.size} grid; "
                f"max error {err:.3g} on a {cu_axis.size} x {cv_axis.size} check grid"
                + (", the knot curves" if curves is not None else "")
                + " and a local search around its worst points"
            )
            best = Fit(patch, err, err <= target, step, desc)
        if err <= target:
            break
        new_u = _refine(u_flat, span_u, target, max_poles - nu)
        new_v = _refine(v_flat, span_v, target, max_poles - nv)
        if new_u.size == u_flat.size and new_v.size == v_flat.size:
            break
        u_flat, v_flat = new_u, new_v
    assert best is not None  # the loop runs at least once
    return Fit(best.patch, best.max_error, best.met, step, best.description)


# ============================================================ the surface
@dataclass(frozen=True, eq=False)
class CurvedKnotSurface(Surface):
    """A B-spline surface whose interior knots are polynomials in the other parameter (Ch.9 §5).

    Attributes:
        u_degree, v_degree: degrees p, q (1..25).
        u_knot_vector: (m+p+2, D+1) coefficients (increasing powers) of each u-knot as a polynomial
            in v; the first and last p+1 rows are constants (the domain).
        v_knot_vector: (n+q+2, E+1) the same for the v-knots as polynomials in u.
        poles: (m+1, n+1, 3) control points, ``poles[i, j]`` with i along u.
        weights: (m+1, n+1) positive weights or None.
        tolerance: requested approximation tolerance of the conversion (absolute), or None.

    Raises:
        InvalidInput: codes ``knot_count_mismatch`` (#knots != #poles + degree + 1), ``too_few_poles``,
            ``curved_boundary_knot`` (a boundary entry that is not a constant), ``empty_domain``,
            ``knots_cross`` (two consecutive knot functions cross somewhere in the other parameter's
            domain; touching is allowed), ``mult_out_of_range`` (degree + 1 consecutive knots meet in
            the interior, or degree + 2 at an end), ``poly_degree_too_high``, ``coordinate_too_large``,
            ``bad_tolerance``, and the shared pole/weight/degree codes.
    """

    kind: ClassVar[str] = "curved_knot"

    u_degree: int
    v_degree: int
    u_knot_vector: np.ndarray
    v_knot_vector: np.ndarray
    poles: np.ndarray
    weights: np.ndarray | None = None
    tolerance: float | None = None
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        p = check_degree(self.u_degree, ("u_degree",))
        q = check_degree(self.v_degree, ("v_degree",))
        poles = check_pole_grid(self.poles)
        nu, nv = poles.shape[:2]
        uk = self._check_vector(self.u_knot_vector, "u", p, nu)
        vk = self._check_vector(self.v_knot_vector, "v", q, nv)
        w = None if self.weights is None else check_weights(self.weights, (nu, nv), ("weights",))
        tol = check_tolerance(self.tolerance)
        u_dom = (float(uk[p, 0]), float(uk[nu, 0]))
        v_dom = (float(vk[q, 0]), float(vk[nv, 0]))
        # the u-knots are checked over the v-domain and the v-knots over the u-domain
        self._check_order(uk, "u", "v", p, nu, v_dom, u_dom)
        self._check_order(vk, "v", "u", q, nv, u_dom, v_dom)
        set_ = object.__setattr__
        set_(self, "u_degree", p)
        set_(self, "v_degree", q)
        set_(self, "u_knot_vector", frozen(uk))
        set_(self, "v_knot_vector", frozen(vk))
        set_(self, "poles", frozen(poles))
        set_(self, "weights", None if w is None else frozen(w))
        set_(self, "tolerance", tol)
        h = np.concatenate(
            [poles * (1.0 if w is None else w[..., None]), np.ones((nu, nv, 1)) if w is None else w[..., None]], axis=-1
        )
        self._cache.update(domain=(u_dom, v_dom), homogeneous=frozen(h))

    @staticmethod
    def _check_vector(value: Any, d: str, deg: int, n_poles: int) -> np.ndarray:
        name = f"{d}_knot_vector"
        c = as_float_array(value, (name,), ndim=2)
        c = _trimmed(c)
        if c.shape[1] - 1 > MAX_KNOT_POLY_DEGREE:
            i = int(np.flatnonzero(c[:, -1] != 0.0)[0])
            raise InvalidInput(
                f"knot polynomials may have degree at most {MAX_KNOT_POLY_DEGREE}, entry {i} has {c.shape[1] - 1}",
                code="poly_degree_too_high",
                field=(name, i),
            )
        if np.any(np.abs(c) > limits.MAX_COORDINATE):
            i = int(np.argwhere(np.abs(c) > limits.MAX_COORDINATE)[0, 0])
            raise InvalidInput(
                f"knot coefficients must be <= {limits.MAX_COORDINATE:g} in magnitude",
                code="coordinate_too_large",
                field=(name, i),
            )
        if c.shape[0] != n_poles + deg + 1:
            raise InvalidInput(
                f"{name} has {c.shape[0]} entries but {n_poles} poles along {d} and degree {deg} call for "
                f"{n_poles + deg + 1} (#knots = #poles + degree + 1)",
                code="knot_count_mismatch",
                field=(name,),
            )
        if n_poles < deg + 1:
            raise InvalidInput(
                f"at least degree + 1 = {deg + 1} poles are needed along {d}, got {n_poles}",
                code="too_few_poles",
                field=("poles",),
            )
        curved = np.any(c[:, 1:] != 0.0, axis=1) if c.shape[1] > 1 else np.zeros(c.shape[0], dtype=bool)
        boundary = np.r_[0 : deg + 1, n_poles : n_poles + deg + 1]
        bad = boundary[curved[boundary]]
        if bad.size:
            i = int(bad[0])
            raise InvalidInput(
                f"{name} entry {i} is a boundary knot (the first and last {deg + 1} entries fix the domain) and "
                "must be a constant number",
                code="curved_boundary_knot",
                field=(name, i),
            )
        a, b = float(c[deg, 0]), float(c[n_poles, 0])
        if not a < b:
            raise InvalidInput(
                f"the parameter domain [{a:g}, {b:g}] along {d} is empty", code="empty_domain", field=(name,)
            )
        return c

    @staticmethod
    def _check_order(
        c: np.ndarray,
        d: str,
        other: str,
        deg: int,
        n_poles: int,
        other_dom: tuple[float, float],
        own_dom: tuple[float, float],
    ) -> None:
        """Monotone over the whole domain of the other parameter (touching allowed), and no more than
        ``deg`` knots meeting in the interior (``deg + 1`` at an end)."""
        name = f"{d}_knot_vector"
        lo, hi = other_dom
        tol = CROSS_TOLERANCE * max(own_dom[1] - own_dom[0], abs(own_dom[0]), abs(own_dom[1]))
        for i in range(c.shape[0] - 1):
            m, at = polynomial_minimum(c[i + 1] - c[i], lo, hi)
            if m < -tol:
                where = _crossing(c[i + 1] - c[i], lo, hi, at)
                place = f"cross at {other} = {where:.12g}" if where is not None else "are in the wrong order"
                raise InvalidInput(
                    f"{name} entries {i} and {i + 1} {place}: {d}_{i + 1}({other}) - {d}_{i}({other}) reaches {m:.6g} "
                    f"at {other} = {at:.12g} (knot functions must be non-decreasing over the whole {other}-domain "
                    f"[{lo:g}, {hi:g}]; touching is allowed)",
                    code="knots_cross",
                    field=(name, i + 1),
                )
        for i in range(1, n_poles):
            m, at = polynomial_minimum(c[i + deg] - c[i], lo, hi)
            if m <= tol:
                raise InvalidInput(
                    f"{name} entries {i}..{i + deg} meet at {other} = {at:.12g}: multiplicity {deg + 1} exceeds the "
                    f"degree {deg} in the interior (or degree + 1 at an end), the surface would tear there",
                    code="mult_out_of_range",
                    field=(name, i + deg),
                )

    # ----------------------------------------------------------------- spec
    def to_spec(self) -> dict[str, Any]:
        def entries(c: np.ndarray) -> list[Any]:
            out: list[Any] = []
            for row in c:
                r = np.trim_zeros(row, "b")
                out.append(float(row[0]) if r.size <= 1 else {"poly": r.tolist()})
            return out

        out: dict[str, Any] = {
            "kind": self.kind,
            "u_degree": self.u_degree,
            "v_degree": self.v_degree,
            "u_knot_vector": entries(self.u_knot_vector),
            "v_knot_vector": entries(self.v_knot_vector),
            "poles": self.poles.tolist(),
        }
        if self.weights is not None:
            out["weights"] = self.weights.tolist()
        if self.tolerance is not None:
            out["tolerance"] = self.tolerance
        return out

    # ----------------------------------------------------------------- geometry
    @property
    def rational(self) -> bool:
        return self.weights is not None

    @property
    def u_curved(self) -> bool:
        """True when some u-knot depends on v."""
        return self.u_knot_vector.shape[1] > 1

    @property
    def v_curved(self) -> bool:
        """True when some v-knot depends on u."""
        return self.v_knot_vector.shape[1] > 1

    def domain(self) -> Domain:
        return self._cache["domain"]  # type: ignore[no-any-return]

    def control_points(self) -> np.ndarray:
        return self.poles.reshape(-1, 3)

    def frozen_knots(self, d: str, t: np.ndarray) -> np.ndarray:
        """The ``d``-knot vectors frozen at the other parameter's values t: (len(t), L)."""
        c = self.u_knot_vector if d == "u" else self.v_knot_vector
        return np.maximum.accumulate(knot_values(c, t), axis=1)

    def _constant_knots(self, d: str) -> np.ndarray:
        """The distinct constant knot values strictly inside the domain along ``d``."""
        c = self.u_knot_vector if d == "u" else self.v_knot_vector
        (a, b) = self.domain()[0 if d == "u" else 1]
        const = c[np.all(c[:, 1:] == 0.0, axis=1), 0] if c.shape[1] > 1 else c[:, 0]
        return np.unique(const[(const > a) & (const < b)])

    def _curved_rows(self, d: str) -> np.ndarray:
        c = self.u_knot_vector if d == "u" else self.v_knot_vector
        return np.flatnonzero(np.any(c[:, 1:] != 0.0, axis=1)) if c.shape[1] > 1 else np.zeros(0, dtype=np.int64)

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        """Domain ends and the constant interior knots (the curved knots are sampled by ``knot_curves``)."""
        (u0, u1), (v0, v1) = self.domain()
        return (
            np.unique(np.concatenate(([u0, u1], self._constant_knots("u")))),
            np.unique(np.concatenate(([v0, v1], self._constant_knots("v")))),
        )

    def knot_curves(self, us: np.ndarray, vs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Scattered (u, v) on every knot curve: (u_i(v), v) for v in ``vs``, (u, v_j(u)) for u in ``us``.

        Points are kept inside the domain (a curve may touch its boundary)."""
        (u0, u1), (v0, v1) = self.domain()
        vs = np.asarray(vs, dtype=np.float64).ravel()
        us = np.asarray(us, dtype=np.float64).ravel()
        pu: list[np.ndarray] = []
        pv: list[np.ndarray] = []
        ru = self._curved_rows("u")
        if ru.size:
            vals = knot_values(self.u_knot_vector[ru], vs)  # (len(vs), r)
            pu.append(np.clip(vals, u0, u1).ravel())
            pv.append(np.repeat(vs, ru.size))
        rv = self._curved_rows("v")
        if rv.size:
            vals = knot_values(self.v_knot_vector[rv], us)
            pu.append(np.repeat(us, rv.size))
            pv.append(np.clip(vals, v0, v1).ravel())
        if not pu:
            return np.zeros(0), np.zeros(0)
        return np.concatenate(pu), np.concatenate(pv)

    def samples(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The tensor grid of ``Surface.samples`` plus points on every knot curve at the grid's rows/columns."""
        u, v = super().samples(n)
        us, vs = np.unique(u), np.unique(v)
        cu, cv = self.knot_curves(us, vs)
        return np.concatenate([u, cu]), np.concatenate([v, cv])

    def homogeneous_derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, K, K, 4) derivatives of the homogeneous surface by Taylor-mode differentiation (module docstring)."""
        nder = check_nder(nder)
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        p, q = self.u_degree, self.v_degree
        h = self._cache["homogeneous"]
        nu, nv = h.shape[:2]
        alg = _Jets(nder)
        kk = nder + 1
        out = np.zeros((u.size, kk, kk, 4))
        for s in range(0, u.size, _CHUNK):
            uu, vv = u[s : s + _CHUNK], v[s : s + _CHUNK]
            ujet = np.zeros((alg.size, uu.size))
            ujet[0] = uu
            vjet = np.zeros((alg.size, vv.size))
            vjet[0] = vv
            if nder:
                ujet[alg.index[(1, 0)]] = 1.0
                vjet[alg.index[(0, 1)]] = 1.0
            uvals, ujets = _knot_jets(alg, self.u_knot_vector, vv, along=1)
            vvals, vjets = _knot_jets(alg, self.v_knot_vector, uu, along=0)
            su, a_jets = _basis_jets(alg, uvals, ujets, ujet, p, nu)  # (M, k, p+1)
            sv, b_jets = _basis_jets(alg, vvals, vjets, vjet, q, nv)  # (M, k, q+1)
            iu = (su - p)[:, None] + np.arange(p + 1)[None, :]
            iv = (sv - q)[:, None] + np.arange(q + 1)[None, :]
            local = h[iu[:, :, None], iv[:, None, :]]  # (k, p+1, q+1, 4)
            # Σ_ij P_ij A_i B_j as a jet: contract i with each monomial of A, then the jet product with B over j
            x = np.einsum("kijc,mki->mkjc", local, a_jets, optimize=True)
            if nder:
                prod = np.einsum("pkjc,pkj->pkc", x[alg.left], b_jets[alg.right], optimize=True)
                blk = np.add.reduceat(prod, alg.starts, axis=0)
            else:
                blk = np.einsum("pkjc,pkj->pkc", x, b_jets, optimize=True)
            for i, (a, b) in enumerate(alg.mono):
                out[s : s + _CHUNK, a, b] = blk[i] * (factorial(a) * factorial(b))
        return out

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: ``Σ P_ij N^v_i(u) N^u_j(v)`` with per-point frozen knot vectors (math-spec §9)."""
        hd = self.homogeneous_derivatives(u, v, nder)
        return rational_quotient(hd, nder) if self.rational else hd[..., :3]

    def homogeneous_derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """(len(us), len(vs), K, K, 4) homogeneous derivatives on the tensor grid us x vs (``_grid``)."""
        return self._grid(us, vs, nder, self._cache["homogeneous"], quotient=False)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """Native derivatives on the tensor grid us x vs, (len(us), len(vs), K, K, 3): the same values as
        ``derivatives`` on the meshgrid, computed line by line (``_grid``)."""
        if self.rational:
            return self._grid(us, vs, nder, self._cache["homogeneous"], quotient=True)
        return self._grid(us, vs, nder, self.poles, quotient=False)

    def _grid(self, us: np.ndarray, vs: np.ndarray, nder: int, h: np.ndarray, quotient: bool) -> np.ndarray:
        """The evaluator of ``homogeneous_derivatives`` arranged for a grid.

        On the grid line v = v_b the u-knot vector is frozen once for the whole line, on u = u_a the
        v-knot vector once: their jets and the inverted Cox-de Boor denominators t_{k+j} - t_k (which
        do not involve the parameter) are computed per line (``_lines``), so per point only the
        products of A2.2 and the (p+1)(q+1) contraction remain. A straight direction's basis is
        computed once per grid line and contracted with the poles first (a curve of poles per line).
        The jets carry the knots' motion exactly as pointwise, and ``h`` holds the poles (3 columns,
        ``quotient`` False) or the homogeneous poles (4; ``quotient``: the rational quotient rule).
        """
        nder = check_nder(nder)
        us = np.asarray(us, dtype=np.float64).ravel()
        vs = np.asarray(vs, dtype=np.float64).ravel()
        p, q = self.u_degree, self.v_degree
        nu, nv, dim = h.shape
        alg = _Jets(nder)
        kk = nder + 1
        out = np.zeros((us.size, vs.size, kk, kk, 3 if quotient else dim))
        if us.size == 0 or vs.size == 0:
            return out
        du, dv = (alg.index[(1, 0)], alg.index[(0, 1)]) if nder else (0, 0)
        scale = np.array([factorial(a) * factorial(b) for a, b in alg.mono], dtype=np.float64)
        both = self.u_curved and self.v_curved
        ul = _lines(alg, self.u_knot_vector, vs if self.u_curved else vs[:1], 1, p)
        vl = _lines(alg, self.v_knot_vector, us if self.v_curved else us[:1], 0, q)
        straight = np.zeros(1, dtype=np.int64)
        m = alg.size
        runs: np.ndarray  # rows gathered per point: pole blocks, or runs of a line's curve of poles
        if both:  # the (p+1) x (q+1) blocks of poles, one row each
            runs = np.swapaxes(_windows(_windows(h, p + 1, 0), q + 1, 2), 1, 2).reshape(-1, (p + 1) * (q + 1), dim)
        elif self.v_curved:  # the u-basis once per u: per u a curve of poles along v, in runs of q + 1
            su, a = _line_basis(alg, ul, us, straight, du)
            curves = np.einsum("mai,aijc->amjc", a, _windows(h, p + 1, 0)[su - p])  # (nu_grid, M, nv, dim)
            runs = np.swapaxes(_windows(curves, q + 1, 2), 1, 2).reshape(-1, m, q + 1, dim)
        else:  # the v-basis once per v: per v a curve of poles along u, in runs of p + 1
            sv, b = _line_basis(alg, vl, vs, straight, dv)
            cols = _windows(np.swapaxes(h, 0, 1), q + 1, 0)[sv - q]  # (nv_grid, q+1, nu, dim)
            curves = np.einsum("mbj,bjic->bmic", b, cols)  # (nv_grid, M, nu, dim)
            runs = np.swapaxes(_windows(curves, p + 1, 2), 1, 2).reshape(-1, m, p + 1, dim)
        step = max(1, _GRID_CHUNK // vs.size)
        lb = np.arange(vs.size)[None, :]
        for a0 in range(0, us.size, step):
            rows = slice(a0, a0 + step)
            la = np.arange(a0, min(a0 + step, us.size))[:, None]
            if both:
                su, a = _line_basis(alg, ul, us[rows, None], lb, du)
                sv, b = _line_basis(alg, vl, vs[None, :], la, dv)
                block = runs[(su - p) * (nv - q) + sv - q]  # (na, nb, (p+1)(q+1), dim)
                ab = alg.product(a[..., :, None], b[..., None, :]).reshape((m,) + block.shape[:-1])
                acc = np.stack([np.einsum("...k,...kc->...c", ab[k], block) for k in range(m)])
            elif self.v_curved:
                sv, b = _line_basis(alg, vl, vs[None, :], la, dv)
                acc = _contract(alg, b, runs[la * (nv - q) + sv - q])
            else:
                su, a = _line_basis(alg, ul, us[rows, None], lb if self.u_curved else straight[:, None], du)
                acc = _contract(alg, a, runs[lb * (nu - p) + su - p])
            blk = np.zeros((la.size, vs.size, kk, kk, dim)) if quotient else out[rows]
            for i, (ka, kb) in enumerate(alg.mono):
                blk[:, :, ka, kb] = acc[i] * scale[i] if scale[i] != 1.0 else acc[i]
            if quotient:
                out[rows] = rational_quotient(blk, nder)
        return out

    def basis_sum(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Σ_i Σ_j N^v_i(u) N^u_j(v) at each point, by the same evaluator (1: partition of unity)."""
        plain = CurvedKnotSurface(
            self.u_degree, self.v_degree, self.u_knot_vector, self.v_knot_vector, np.zeros(self.poles.shape)
        )
        return plain.homogeneous_derivatives(u, v, 0)[:, 0, 0, 3]

    # ----------------------------------------------------------------- conversion
    def reparametrization(self) -> Reparametrization:
        """The map (u, v) -> (s, t) that straightens the knot curves (see ``Reparametrization``)."""
        if "reparam" not in self._cache:
            self._cache["reparam"] = Reparametrization(self)
        return self._cache["reparam"]  # type: ignore[no-any-return]

    def _fit_flat(self, d: str, deg: int, breaks: np.ndarray | None) -> np.ndarray:
        """Clamped starting knots of degree ``deg`` along ``d``: domain ends and every cell split in two.

        Straightened direction (``breaks`` given): every breakpoint s_i with multiplicity ``deg`` (the
        piecewise-linear reparametrization is only C0 there). Otherwise the constant knots with the
        construction's continuity kept (multiplicity ``min(deg, μ + deg - degree)``).
        """
        c = self.u_knot_vector if d == "u" else self.v_knot_vector
        own = self.u_degree if d == "u" else self.v_degree
        (a, b) = self.domain()[0 if d == "u" else 1]
        if breaks is not None:
            vals = np.unique(breaks[(breaks > a) & (breaks < b)])
            mults = np.full(vals.size, deg, dtype=np.int64)
        else:
            const = c[np.all(c[:, 1:] == 0.0, axis=1), 0] if c.shape[1] > 1 else c[:, 0]
            vals, counts = np.unique(const[(const > a) & (const < b)], return_counts=True)
            mults = np.clip(counts + deg - own, 1, deg)
        cells = np.concatenate([[a], vals, [b]])
        mids = 0.5 * (cells[:-1] + cells[1:])
        knots = np.concatenate([cells, mids])
        mult = np.concatenate([[deg + 1], mults, [deg + 1], np.ones(mids.size, dtype=np.int64)])
        order = np.argsort(knots, kind="stable")
        return expand_knots(knots[order], mult[order])

    def fit(self, target: float | None = None, straighten: bool = True) -> tuple[Fit, Reparametrization | None]:
        """The least-squares B-spline approximation (``fit_surface``) to ``target`` (default: the
        requested tolerance, else ``DEFAULT_FIT_RELATIVE_TARGET`` x size).

        ``straighten`` (default): fit S∘r⁻¹ in the straightened parameters (s, t) of
        ``Reparametrization``, where every knot curve is a knot line of the fit; falls back to the plain
        fit in (u, v) (knot curves sampled as curves) when the inverse map does not converge.
        Returns the fit and the reparametrization used (None: the identity).
        """
        if target is None:
            target = self.tolerance if self.tolerance is not None else DEFAULT_FIT_RELATIVE_TARGET * self.size()
        key = f"fit:{float(target)!r}:{bool(straighten)}"
        if key in self._cache:
            return self._cache[key]  # type: ignore[no-any-return]
        rp = self.reparametrization() if straighten and (self.u_curved or self.v_curved) else None
        if rp is not None and not rp.invertible():
            rp = None
        p, q = max(self.u_degree, FIT_MIN_DEGREE), max(self.v_degree, FIT_MIN_DEGREE)

        def points(a: np.ndarray, b: np.ndarray) -> np.ndarray:
            if rp is not None:
                a, b, _ = rp.inverse(a, b)
            return self.derivatives(a, b, 0)[:, 0, 0]

        def grid(us: np.ndarray, vs: np.ndarray) -> np.ndarray:
            uu, vv = np.meshgrid(us, vs, indexing="ij")
            return points(uu.ravel(), vv.ravel()).reshape(us.size, vs.size, 3)

        result = fit_surface(
            grid,
            points,
            p,
            q,
            self._fit_flat("u", p, None if rp is None or not self.u_curved else rp.s_breaks),
            self._fit_flat("v", q, None if rp is None or not self.v_curved else rp.t_breaks),
            float(target),
            None if rp is not None else self.knot_curves,
        )
        self._cache[key] = (result, rp)
        return result, rp

    def to_bspline(self) -> Conversion:
        """An approximation (curved knots are not a tensor-product NURBS): ``exact=False`` and the
        deviation measured on the check grid (whose lines include every knot curve) and by a local
        search around its worst points.

        The patch is parametrized by the straightened (s, t) of ``Reparametrization``: ``param_map``
        sends (u, v) to them (piecewise linear in u between the frozen knots, not affine, so ``scales``
        is None and the patch's first derivatives are with respect to s and t).

        Raises:
            InvalidInput: ``tolerance_not_met`` when a requested ``tolerance`` cannot be reached within
                ``FIT_MAX_POLES`` poles per direction (the message gives the achieved error).
        """
        f, rp = self.fit()
        if self.tolerance is not None and not f.met:
            raise InvalidInput(
                f"the requested tolerance {self.tolerance:.3g} cannot be met: the best fit within "
                f"{FIT_MAX_POLES} poles per direction deviates by {f.max_error:.3g} ({f.description})",
                code="tolerance_not_met",
                field=("tolerance",),
            )
        curved = " and ".join(
            x for x, flag in (("u-knots in v", self.u_curved), ("v-knots in u", self.v_curved)) if flag
        )
        if rp is None:
            return Conversion(
                (f.patch,),
                False,
                f.max_error,
                identity_map,
                f"curved knots ({curved or 'none'}), in (u, v): {f.description}",
            )
        return Conversion(
            (f.patch,),
            False,
            f.max_error,
            rp.param_map,
            f"curved knots ({curved}), knot curves straightened to the lines s = s_i / t = t_j: {f.description}",
            jacobian=rp.jacobian,
        )


# ============================================================ straightening the knot curves
def _mean_values(c: np.ndarray, a: float, b: float) -> np.ndarray:
    """Mean of each polynomial row over [a, b]."""
    k = np.arange(c.shape[1])
    integ = (b ** (k + 1) - a ** (k + 1)) / (k + 1) / (b - a)
    return c @ integ  # type: ignore[no-any-return]


def _pl_forward(knots: np.ndarray, breaks: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Per point, the piecewise-linear map sending knots[:, i] to breaks[i], at x."""
    rows = np.arange(x.size)
    j = np.clip(np.sum(knots <= x[:, None], axis=1) - 1, 0, breaks.size - 2)
    k0, k1 = knots[rows, j], knots[rows, j + 1]
    w = k1 - k0
    lam = np.where(w > 0.0, (x - k0) / np.where(w > 0.0, w, 1.0), 0.0)
    return breaks[j] + lam * (breaks[j + 1] - breaks[j])  # type: ignore[no-any-return]


def _pl_inverse(knots: np.ndarray, breaks: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Per point, the inverse: breaks[i] -> knots[:, i], at s."""
    rows = np.arange(s.size)
    j = np.clip(np.searchsorted(breaks, s, side="right") - 1, 0, breaks.size - 2)
    w = breaks[j + 1] - breaks[j]
    lam = np.where(w > 0.0, (s - breaks[j]) / np.where(w > 0.0, w, 1.0), 0.0)
    k0 = knots[rows, j]
    return k0 + lam * (knots[rows, j + 1] - k0)  # type: ignore[no-any-return]


class Reparametrization:
    """(u, v) -> (s, t) with every knot curve mapped to a line (the conversion's parameters).

    Along a curved direction the domain knots u_p(v) .. u_n(v) are sent to constants s_i = the mean
    of u_i over the v-domain (non-decreasing; identical knot polynomials share one s_i; constant
    knots keep their value), piecewise linearly in u between the frozen knots: s = Φ(u; v). Likewise
    t = Ψ(v; u). In (s, t) each cell between the lines is the image of a region between knot curves,
    where the surface is smooth, so a tensor B-spline with knot lines at s_i, t_j converges at its full
    rate. The inverse is explicit when one direction is curved (u = Φ⁻¹(s; t), v = t) and a
    Gauss-Seidel fixed point when both are (u = Φ⁻¹(s; v), v = Ψ⁻¹(t; u)), which converges when the
    knot curves are not too steep against each other; ``invertible`` tests it on a grid.
    """

    def __init__(self, surf: CurvedKnotSurface) -> None:
        (u0, u1), (v0, v1) = surf.domain()
        p, q = surf.u_degree, surf.v_degree
        nu, nv = surf.poles.shape[:2]
        self.domain = ((u0, u1), (v0, v1))
        self.u_rows = surf.u_knot_vector[p : nu + 1]
        self.v_rows = surf.v_knot_vector[q : nv + 1]
        self.u_curved, self.v_curved = surf.u_curved, surf.v_curved
        su = np.maximum.accumulate(_mean_values(self.u_rows, v0, v1))
        sv = np.maximum.accumulate(_mean_values(self.v_rows, u0, u1))
        su[0], su[-1], sv[0], sv[-1] = u0, u1, v0, v1
        self.s_breaks, self.t_breaks = su, sv

    def _u_knots(self, v: np.ndarray) -> np.ndarray:
        return np.maximum.accumulate(knot_values(self.u_rows, v), axis=1)

    def _v_knots(self, u: np.ndarray) -> np.ndarray:
        return np.maximum.accumulate(knot_values(self.v_rows, u), axis=1)

    def forward(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        s = _pl_forward(self._u_knots(v), self.s_breaks, u) if self.u_curved else u
        t = _pl_forward(self._v_knots(u), self.t_breaks, v) if self.v_curved else v
        return s, t

    def inverse(self, s: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
        """(u, v) for (s, t), and whether the fixed point converged everywhere."""
        s = np.asarray(s, dtype=np.float64).ravel()
        t = np.asarray(t, dtype=np.float64).ravel()
        if not self.v_curved:
            return _pl_inverse(self._u_knots(t), self.s_breaks, s), t, True
        if not self.u_curved:
            return s, _pl_inverse(self._v_knots(s), self.t_breaks, t), True
        (u0, u1), (v0, v1) = self.domain
        eps = INVERSE_TOLERANCE * max(u1 - u0, v1 - v0)
        v = t.copy()
        u = _pl_inverse(self._u_knots(v), self.s_breaks, s)
        for _ in range(INVERSE_ITERATIONS):
            v_new = _pl_inverse(self._v_knots(u), self.t_breaks, t)
            u_new = _pl_inverse(self._u_knots(v_new), self.s_breaks, s)
            change = max(float(np.abs(u_new - u).max(initial=0.0)), float(np.abs(v_new - v).max(initial=0.0)))
            u, v = u_new, v_new
            if change <= eps:
                return u, v, True
        return u, v, False

    def invertible(self, n: int = 65) -> bool:
        """The fixed point converges on an n x n grid of (s, t) and maps back onto it (both curved)."""
        if not (self.u_curved and self.v_curved):
            return True
        (u0, u1), (v0, v1) = self.domain
        ss, tt = np.meshgrid(np.linspace(u0, u1, n), np.linspace(v0, v1, n), indexing="ij")
        u, v, ok = self.inverse(ss.ravel(), tt.ravel())
        if not ok:
            return False
        s2, t2 = self.forward(u, v)
        scale = max(u1 - u0, v1 - v0)
        return bool(max(np.abs(s2 - ss.ravel()).max(), np.abs(t2 - tt.ravel()).max()) <= 1e-10 * scale)

    def param_map(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        s, t = self.forward(u, v)
        return np.zeros(s.shape, dtype=np.int64), s, t

    def jacobian(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """(k, 2, 2) ``[[ds/du, ds/dv], [dt/du, dt/dv]]`` (one-sided on the knot curves), so that
        ``S_u = S_s ds/du + S_t dt/du`` and ``S_v = S_s ds/dv + S_t dt/dv`` for the fitted patch."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        out = np.zeros((u.size, 2, 2))
        out[:, 0, 0] = out[:, 1, 1] = 1.0
        for row, curved, x, y, rows, breaks in (
            (0, self.u_curved, u, v, self.u_rows, self.s_breaks),
            (1, self.v_curved, v, u, self.v_rows, self.t_breaks),
        ):
            if not curved:
                continue
            knots = np.maximum.accumulate(knot_values(rows, y), axis=1)
            slope_rows = rows[:, 1:] * np.arange(1, rows.shape[1])
            slopes = knot_values(slope_rows, y)
            idx = np.arange(x.size)
            j = np.clip(np.sum(knots <= x[:, None], axis=1) - 1, 0, breaks.size - 2)
            k0, k1 = knots[idx, j], knots[idx, j + 1]
            d0, d1 = slopes[idx, j], slopes[idx, j + 1]
            w = k1 - k0
            ok = w > 0.0
            sw = np.where(ok, w, 1.0)
            ds = breaks[j + 1] - breaks[j]
            own = np.where(ok, ds / sw, 0.0)
            cross = np.where(ok, -ds * (d0 * w + (x - k0) * (d1 - d0)) / sw**2, 0.0)
            out[:, row, row] = own
            out[:, row, 1 - row] = cross
        return out


# ============================================================ examples
def _tv_9_1_spec(v_curved: bool) -> Spec:
    poles = [[[i / 3, j / 3, ((i + 2 * j) % 3) / 2] for j in range(4)] for i in range(4)]
    v_mid: Any = {"poly": [0.4, 0.2]} if v_curved else 0.5
    return {
        "kind": "curved_knot",
        "u_degree": 2,
        "v_degree": 2,
        "u_knot_vector": [0, 0, 0, {"poly": [0.3, 0.4]}, 1, 1, 1],
        "v_knot_vector": [0, 0, 0, v_mid, 1, 1, 1],
        "poles": poles,
    }


def _tv_9_1() -> Spec:
    """TV-9.1: biquadratic, U(v) = [0,0,0, 0.3 + 0.4 v, 1,1,1], V = [0,0,0,½,1,1,1], P_ij as in math-spec §9."""
    return _tv_9_1_spec(False)


def _tv_9_2() -> Spec:
    """TV-9.2: TV-9.1 with V(u) = [0,0,0, 0.5 + 0.2(u − 0.5), 1,1,1] too (u-knots in v, v-knots in u)."""
    return _tv_9_1_spec(True)


def _crease() -> Spec:
    """A C0 crease that fades: degree 2 in u with knots c(v) ∓ 0.15 v², c(v) = 0.45 + 0.1 v.

    At v = 0 the two knot functions meet (multiplicity 2 = degree: a sharp C0 crease point on the
    boundary edge, where the ridge row of poles is reached); they separate as v grows, so the crease
    rounds off into a C1 ridge toward the boundary v = 1 (the text's "sharp point to smooth curve").
    Cubic in v with uniform knots.
    """
    nu, nv = 6, 5
    ridge = [0.0, 0.2, 0.4, 0.7, 0.35, 0.0]  # the tent profile across u; P_3 is the apex
    poles = []
    for i in range(nu):
        row = []
        for j in range(nv):
            x = i / (nu - 1)
            y = j / (nv - 1)
            z = ridge[i] + 0.08 * np.sin(2.0 * y)
            row.append([x, y, float(z)])
        poles.append(row)
    return {
        "kind": "curved_knot",
        "u_degree": 2,
        "v_degree": 3,
        "u_knot_vector": [0, 0, 0, 0.2, {"poly": [0.45, 0.1, -0.15]}, {"poly": [0.45, 0.1, 0.15]}, 1, 1, 1],
        "v_knot_vector": [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
        "poles": poles,
    }


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "curved_knot_tv_9_1": ("TV-9.1 biquadratic with one u-knot k(v) = 0.3 + 0.4 v", _tv_9_1),
    "curved_knot_tv_9_2": ("TV-9.2: u-knot in v and v-knot in u (both directions curved)", _tv_9_2),
    "curved_knot_crease": ("a sharp C0 crease at v = 0 that fades into a smooth ridge toward v = 1", _crease),
}
