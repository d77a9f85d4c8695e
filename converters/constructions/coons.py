"""Coons patches: Boolean sums of Hermite-blended boundary data, evaluated natively and converted exactly.

math-spec §7 (Ch.7 §7.1 (7.1.4)–(7.1.8), Ch.9 §4(3)). One engine serves every blending order r:
the Hermite basis of degree ``n = 2r + 1`` (r = 0: ``1 - t, t``; r = 1: ``F0, F1, G0, G1``; r = 2:
the quintic basis of ``coons_biquintic``), the data

* ``u_curves[2k + e] = ∂_u^k S(e, ·)`` (curves in v), ``v_curves[2l + e] = ∂_v^l S(·, e)`` (curves in u),
* the corner information matrix ``K[2k + e, 2l + f] = ∂_u^k ∂_v^l S(e, f)``,

and the Boolean sum ``S = P1 f + P2 f - P1P2 f`` with
``P1 f = Σ_m H_m(u) u_curves[m](v)``, ``P2 f = Σ_m H_m(v) v_curves[m](u)``,
``P1P2 f = H(u) · K · H(v)ᵀ``.

Exact B-spline form (polynomial data): each tensor part is a Bernstein polynomial of degree n in
one direction times a spline in the other (``H2B`` maps Hermite data to Bernstein coefficients,
math-spec §7.3); a Bernstein polynomial of degree n is written in the spline space (P, U) of the
other part by its blossom (dual functionals; for n = 1 these are the Greville abscissae of
math-spec §7.2: ``1 - u = Σ (1 - ξ_i) N_i``); the three nets are then added and subtracted.
Rational data: the exact common-denominator form of math-spec §7.2, recovered by least squares
in the exact product space; if that space needs a degree above 25 the conversion is a fitted
approximation whose measured error is reported.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from math import comb, factorial, sqrt
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.basis import collocation_matrix, compress_knots, derivative_net, expand_knots, greville
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve, make_compatible
from ..core.errors import InvalidInput
from ..core.fitting import fit_grid, lobatto_nodes
from ..core.surface import Conversion, Domain, Oracle, Surface, identity_map
from ..core.validate import as_float_array
from .translational import JOIN_TOLERANCE, curves_size

__all__ = [
    "CoonsBilinear",
    "CoonsBicubic",
    "CoonsBiquintic",
    "BlendingData",
    "hermite_power",
    "hermite_to_bernstein",
    "hermite_values",
    "bernstein_in_spline_space",
    "boolean_sum",
    "boolean_sum_grid",
    "boolean_sum_patch",
    "corner_matrix",
    "orient_boundaries",
    "harmonize_knots",
    "reversed_curve",
    "translational_combination",
    "bezier_boundary_data",
    "EXAMPLES",
]

#: an approximate conversion stops refining once its measured error is below this x size.
FIT_RELATIVE_TARGET = 1e-11
#: most poles per direction an approximate conversion may use.
FIT_MAX_POLES = 400
#: most native evaluations (fitting nodes) an approximate conversion may use.
FIT_MAX_SAMPLES = 250_000


# ----------------------------------------------------------------- Hermite basis (exact rationals)
def _fraction_inverse(a: list[list[Fraction]]) -> list[list[Fraction]]:
    n = len(a)
    work = [row[:] + [Fraction(int(i == j)) for j in range(n)] for i, row in enumerate(a)]
    for col in range(n):
        piv = next(r for r in range(col, n) if work[r][col] != 0)
        work[col], work[piv] = work[piv], work[col]
        p = work[col][col]
        work[col] = [x / p for x in work[col]]
        for r in range(n):
            if r != col and work[r][col] != 0:
                f = work[r][col]
                work[r] = [x - f * y for x, y in zip(work[r], work[col], strict=True)]
    return [row[n:] for row in work]


@functools.cache
def _hermite_exact(order: int) -> tuple[tuple[Fraction, ...], ...]:
    """Power coefficients ``c[m][i]`` (basis function m = 2k + e, monomial t^i) of the degree 2r+1 Hermite basis.

    ``d^j/dt^j H_{2k+e}(f) = δ_jk δ_ef`` for j <= r and f in {0, 1}.
    """
    n = 2 * order + 1
    rows = [[Fraction(0)] * (n + 1) for _ in range(n + 1)]
    for j in range(order + 1):
        for e in (0, 1):
            for i in range(j, n + 1):
                if e == 1:
                    rows[2 * j + e][i] = Fraction(factorial(i), factorial(i - j))
                elif i == j:
                    rows[2 * j + e][i] = Fraction(factorial(j))
    inv = _fraction_inverse(rows)
    return tuple(tuple(inv[i][m] for i in range(n + 1)) for m in range(n + 1))


def hermite_power(order: int) -> np.ndarray:
    """(2r+2, 2r+2) power-basis coefficients of the Hermite basis of degree 2r+1; row m = 2k + e.

    r = 1 gives F0 = 2t³ - 3t² + 1, F1 = -2t³ + 3t², G0 = t³ - 2t² + t, G1 = t³ - t² (math-spec §7.3).
    """
    return np.array([[float(x) for x in row] for row in _hermite_exact(order)])


@functools.cache
def _h2b(order: int) -> np.ndarray:
    n = 2 * order + 1
    c = _hermite_exact(order)
    out = [
        [sum((Fraction(comb(j, i), comb(n, i)) * c[m][i] for i in range(j + 1)), Fraction(0)) for m in range(n + 1)]
        for j in range(n + 1)
    ]
    arr = np.array([[float(x) for x in row] for row in out])
    arr.setflags(write=False)
    return arr


def hermite_to_bernstein(order: int) -> np.ndarray:
    """``H2B``: (n+1, 2r+2) matrix, Bernstein coefficients (rows) of each Hermite basis function (columns).

    r = 1: (p0, p1, d0, d1) -> (p0, p0 + d0/3, p1 - d1/3, p1) (math-spec §7.3).
    """
    return _h2b(order).copy()


def hermite_values(order: int, t: np.ndarray, nder: int) -> np.ndarray:
    """(k, nder+1, 2r+2): the Hermite basis functions and their derivatives at ``t`` (power form)."""
    t = np.asarray(t, dtype=np.float64).ravel()
    c = hermite_power(order)  # (M, n+1)
    n = c.shape[1] - 1
    out = np.zeros((t.size, nder + 1, c.shape[0]))
    for d in range(min(nder, n) + 1):
        i = np.arange(d, n + 1)
        fall = np.array([factorial(int(x)) / factorial(int(x) - d) for x in i])
        powers = t[:, None] ** (i - d)[None, :]  # (k, n-d+1)
        out[:, d] = powers @ (c[:, d:] * fall[None, :]).T
    return out


def bernstein_in_spline_space(n: int, degree: int, flat: np.ndarray) -> np.ndarray:
    """Coefficients ``T[a, i]`` with ``B_i^n(t) = Σ_a T[a, i] N_{a,degree}(t)`` on a clamped [0, 1] knot vector.

    The coefficient of a polynomial of degree <= P in the space (P, flat) is its P-blossom at
    ``(t_{a+1}, ..., t_{a+P})``; the P-blossom of ``B_i^n`` is ``[z^i][w^n] Π_s (1 + w (1 - x_s + x_s z)) / C(P, n)``.
    For n = 1 this is ``(1 - ξ_a, ξ_a)`` with the Greville abscissae ξ (math-spec §7.2).

    Raises:
        ValueError: ``n > degree`` (the polynomial is not in the space).
    """
    flat = np.asarray(flat, dtype=np.float64)
    if n > degree:
        raise ValueError(f"a degree-{n} polynomial does not lie in a degree-{degree} spline space")
    n_poles = flat.size - degree - 1
    if n == 1:
        xi = greville(flat, degree)
        return np.stack([1.0 - xi, xi], axis=1)
    out = np.empty((n_poles, n + 1))
    scale = 1.0 / comb(degree, n)
    for a in range(n_poles):
        poly = np.zeros((n + 1, n + 1))  # [power of w][power of z]
        poly[0, 0] = 1.0
        for x in flat[a + 1 : a + degree + 1]:
            new = poly.copy()
            new[1:, :] += (1.0 - x) * poly[:-1, :]
            new[1:, 1:] += x * poly[:-1, :-1]
            poly = new
        out[a] = poly[n] * scale
    return out


# ----------------------------------------------------------------- curves: reversal, orientation, snapping
def reversed_curve(c: BSplineCurve) -> BSplineCurve:
    """The same curve traversed backwards on its domain [a, b]: ``r(t) = c(a + b - t)``."""
    a, b = c.domain()
    knots = (a + b) - c.knots[::-1]
    knots[0], knots[-1] = c.knots[0], c.knots[-1]
    w = None if c.weights is None else c.weights[::-1]
    return BSplineCurve(c.degree, knots, c.mults[::-1], c.poles[::-1], w)


def _with_ends(c: BSplineCurve, start: np.ndarray | None, end: np.ndarray | None) -> BSplineCurve:
    poles = np.array(c.poles)
    if start is not None:
        poles[0] = start
    if end is not None:
        poles[-1] = end
    return BSplineCurve(c.degree, c.knots, c.mults, poles, c.weights)


#: interior knots of curves of one family closer than this are the same knot (rounding of reversal
#: and re-parametrization); farther apart but closer than ``limits.MIN_KNOT_SPACING`` they are refused.
KNOT_SNAP = 1e-12


def harmonize_knots(curves: Mapping[str, BSplineCurve], family: Sequence[str]) -> dict[str, BSplineCurve]:
    """Make equal the interior knots that curves of one family share up to rounding.

    The conversion merges the knot vectors of a family (``make_compatible``); knots a rounding
    apart (e.g. 0.3 and 1 - 0.7) would become two knots ~1e-16 apart. Knots within ``KNOT_SNAP``
    are set to the first one met; the curves move by a rounding.

    Raises:
        InvalidInput: ``knots_too_close`` when two curves have knots closer than
            ``limits.MIN_KNOT_SPACING`` but farther apart than ``KNOT_SNAP`` (the merged knot
            vector would be degenerate).
    """
    out = dict(curves)
    seen: list[tuple[float, str]] = []
    for name in family:
        c = out[name]
        knots = np.array(c.knots)
        for i in range(1, knots.size - 1):
            x = float(knots[i])
            near = [(y, other) for y, other in seen if abs(y - x) < limits.MIN_KNOT_SPACING and other != name]
            if not near:
                seen.append((x, name))
                continue
            y, other = near[0]
            if abs(y - x) > KNOT_SNAP:
                raise InvalidInput(
                    f"knot {x:.17g} of {name} and knot {y:.17g} of {other} are {abs(y - x):.3g} apart: knots of curves "
                    f"along the same direction must coincide or be at least {limits.MIN_KNOT_SPACING:g} apart",
                    code="knots_too_close",
                    field=(name, "knots", i),
                )
            knots[i] = y
        if not np.array_equal(knots, c.knots):
            out[name] = BSplineCurve(c.degree, knots, c.mults, c.poles, c.weights)
    return out


def _canonical(value: Any, name: str) -> BSplineCurve:
    if not isinstance(value, BSplineCurve):
        raise InvalidInput(f"{name} must be a BSplineCurve, got {type(value).__name__}", code="bad_type", field=(name,))
    return value.reparametrized(0.0, 1.0)


#: corner (e_u, e_v) -> the two (boundary, end) pairs that meet there.
_CORNERS: dict[tuple[int, int], tuple[tuple[str, int], tuple[str, int]]] = {
    (0, 0): (("at_v0", 0), ("at_u0", 0)),
    (1, 0): (("at_v0", 1), ("at_u1", 0)),
    (0, 1): (("at_v1", 0), ("at_u0", 1)),
    (1, 1): (("at_v1", 1), ("at_u1", 1)),
}
#: order in which boundaries are preferred to keep their orientation.
_BOUNDARIES = ("at_v0", "at_u0", "at_u1", "at_v1")
#: order in which a boundary is blamed for a corner mismatch when the corners do not decide.
_BLAME = ("at_v1", "at_u1", "at_u0", "at_v0")


def orient_boundaries(
    curves: Mapping[str, BSplineCurve], tol: float
) -> tuple[dict[str, BSplineCurve], tuple[str, ...]]:
    """Re-orient the four boundaries so that they meet at the corners, and snap the corners.

    Every combination of reversals is tried; the one with the fewest mismatched corners, then the
    fewest reversals (at_v0 is the last to be reversed), wins (math-spec §7.5; as OCCT's
    ``GeomFill_BSplineCurves`` Arrange). Matching corners (within ``tol``) are then set exactly to
    the mean of the two end points (the curves move by at most tol / 2).

    Args:
        curves: ``at_u0`` = S(0, ·), ``at_u1`` = S(1, ·), ``at_v0`` = S(·, 0), ``at_v1`` = S(·, 1),
            each clamped on [0, 1].
        tol: largest accepted corner gap.

    Returns:
        (the oriented, snapped curves; the names of the curves that were reversed).

    Raises:
        InvalidInput: ``corner_mismatch`` naming the boundary that touches most of the corners that
            no orientation closes.
    """
    ends = {name: (curves[name](0.0)[0], curves[name](1.0)[0]) for name in _BOUNDARIES}
    best: tuple[Any, ...] | None = None
    for flags in itertools.product((False, True), repeat=4):
        flip = dict(zip(_BOUNDARIES, flags, strict=True))

        def end(name: str, e: int, flip: dict[str, bool] = flip) -> np.ndarray:
            return ends[name][1 - e if flip[name] else e]

        gaps = {c: float(np.linalg.norm(end(*a) - end(*b))) for c, (a, b) in _CORNERS.items()}
        failing = tuple(c for c, g in gaps.items() if g > tol)
        key = (len(failing), sum(flags), flags)
        if best is None or key < best[0]:
            best = (key, flip, gaps, failing, end)
    assert best is not None  # the loop runs 16 times
    _, flip, gaps, failing, end = best
    if failing:
        touch = {name: {c for c, pairs in _CORNERS.items() if any(p[0] == name for p in pairs)} for name in _BOUNDARIES}
        culprit = max(_BLAME, key=lambda nm: (len(touch[nm] & set(failing)), -_BLAME.index(nm)))
        corner = next(c for c in failing if c in touch[culprit])
        (a, ea), (b, eb) = _CORNERS[corner]
        raise InvalidInput(
            f"{culprit} does not meet the other boundaries at corner S{corner}: {a}({ea}) = {end(a, ea).tolist()} "
            f"but {b}({eb}) = {end(b, eb).tolist()} (gap {gaps[corner]:.3g} > tolerance {tol:.3g}, in either "
            "orientation)",
            code="corner_mismatch",
            field=(culprit,),
        )
    out = {name: reversed_curve(curves[name]) if flip[name] else curves[name] for name in _BOUNDARIES}
    new_ends: dict[str, list[np.ndarray | None]] = {name: [None, None] for name in _BOUNDARIES}
    for (a, ea), (b, eb) in _CORNERS.values():
        mean = 0.5 * (out[a](float(ea))[0] + out[b](float(eb))[0])
        new_ends[a][ea] = mean
        new_ends[b][eb] = mean
    snapped = {name: _with_ends(out[name], *new_ends[name]) for name in _BOUNDARIES}
    return snapped, tuple(name for name in _BOUNDARIES if flip[name])


# ----------------------------------------------------------------- the blending engine
@dataclass(frozen=True, eq=False)
class BlendingData:
    """Everything a Boolean sum of order r needs (module docstring).

    Attributes:
        order: r (0 bilinear, 1 bicubic, 2 biquintic).
        u_curves: 2r+2 curves in v, ``u_curves[2k + e] = ∂_u^k S(e, ·)``, clamped on [0, 1].
        v_curves: 2r+2 curves in u, ``v_curves[2l + e] = ∂_v^l S(·, e)``.
        corners: (2r+2, 2r+2, 3) corner matrix ``K[2k + e, 2l + f] = ∂_u^k ∂_v^l S(e, f)``.
    """

    order: int
    u_curves: tuple[BSplineCurve, ...]
    v_curves: tuple[BSplineCurve, ...]
    corners: np.ndarray

    @property
    def rational(self) -> bool:
        return any(not _polynomial(c) for c in self.u_curves + self.v_curves)


def _polynomial(c: BSplineCurve) -> bool:
    """No weights, or weights equal up to rounding (a constant denominator)."""
    return c.weights is None or bool(np.ptp(c.weights) <= 1e-14 * float(c.weights.max()))


def corner_matrix(
    order: int,
    u_curves: Sequence[BSplineCurve],
    v_curves: Sequence[BSplineCurve],
    u_names: Sequence[str],
    v_names: Sequence[str],
    size: float,
    given: Mapping[tuple[int, int, int, int], tuple[np.ndarray, tuple[str | int, ...]]] | None = None,
    twist_field: Callable[[int, int, int, int], tuple[str | int, ...]] | None = None,
) -> np.ndarray:
    """The corner information matrix K, checking that both curve families (and given values) agree.

    ``∂_u^k ∂_v^l S(e, f)`` is read from ``u_curves[2k+e]`` (its l-th derivative at v = f) and from
    ``v_curves[2l+f]`` (its k-th derivative at u = e); ``given[(k, e, l, f)] = (value, field)`` adds
    a third opinion (the bicubic's twists). K holds the mean of the opinions.

    Raises:
        InvalidInput: opinions differing by more than 1e-9 x max(size, largest corner derivative):
            ``corner_mismatch`` (k = l = 0), ``inconsistent_cross_derivative`` (one of k, l is 0,
            naming the derivative curve), ``inconsistent_twist`` (k, l >= 1, naming
            ``twist_field(k, e, l, f)``).
    """
    m_count = 2 * (order + 1)
    ends = np.array([0.0, 1.0])
    du = [c.derivatives(ends, order) for c in u_curves]  # (2 ends, order+1, 3)
    dv = [c.derivatives(ends, order) for c in v_curves]
    # vectors only (derivatives), so that the tolerance does not depend on where the patch lies
    vectors = [d[:, 1:] for d in du[:2] + dv[:2]] + du[2:] + dv[2:] + [g[0] for g in (given or {}).values()]
    scale = max([size] + [float(np.abs(x).max()) for x in vectors if x.size])
    tol = JOIN_TOLERANCE * scale
    k_mat = np.zeros((m_count, m_count, 3))
    for k, l in sorted(itertools.product(range(order + 1), repeat=2), key=sum):
        for e, f in itertools.product((0, 1), repeat=2):
            a = du[2 * k + e][f, l]
            b = dv[2 * l + f][e, k]
            values = [a, b]
            gap = float(np.linalg.norm(a - b))
            if gap > tol:
                where: tuple[str | int, ...]
                if k == 0 and l == 0:
                    code, where = "corner_mismatch", (u_names[e],)
                    what = f"{u_names[e]}({f}) = {a.tolist()} but {v_names[f]}({e}) = {b.tolist()}"
                elif k == 0:
                    code, where = "inconsistent_cross_derivative", (v_names[2 * l + f],)
                    what = (
                        f"{v_names[2 * l + f]}({e}) = {b.tolist()} must equal d^{l}/dv^{l} of {u_names[e]} at v = {f}, "
                        f"{a.tolist()}"
                    )
                elif l == 0:
                    code, where = "inconsistent_cross_derivative", (u_names[2 * k + e],)
                    what = (
                        f"{u_names[2 * k + e]}({f}) = {a.tolist()} must equal d^{k}/du^{k} of {v_names[f]} at u = {e}, "
                        f"{b.tolist()}"
                    )
                else:
                    code = "inconsistent_twist"
                    where = twist_field(k, e, l, f) if twist_field else (v_names[2 * l + f],)
                    what = (
                        f"the cross-derivative curves imply different twists at corner ({e}, {f}): "
                        f"d^{k}/du^{k} {v_names[2 * l + f]}({e}) = {b.tolist()} but "
                        f"d^{l}/dv^{l} {u_names[2 * k + e]}({f}) = {a.tolist()}"
                    )
                raise InvalidInput(f"{what} (gap {gap:.3g} > tolerance {tol:.3g})", code=code, field=where)
            if given and (k, e, l, f) in given:
                g, where_g = given[(k, e, l, f)]
                gap = float(np.linalg.norm(g - 0.5 * (a + b)))
                if gap > tol:
                    raise InvalidInput(
                        f"given value {g.tolist()} at corner ({e}, {f}) disagrees with the one the curves imply, "
                        f"{(0.5 * (a + b)).tolist()} (gap {gap:.3g} > tolerance {tol:.3g})",
                        code="inconsistent_twist" if k and l else "inconsistent_cross_derivative",
                        field=where_g,
                    )
                values.append(g)
            k_mat[2 * k + e, 2 * l + f] = np.mean(values, axis=0)
    return k_mat


def boolean_sum(data: BlendingData, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
    """Native evaluation of ``P1 f + P2 f - P1P2 f`` and its partial derivatives: (k, nder+1, nder+1, 3).

    The Hermite basis is evaluated in power form and the curves by their own (rational) evaluator;
    ``∂_u^a ∂_v^b`` differentiates each term (math-spec (7.1.4), (7.1.5)–(7.1.7)).
    """
    u = np.asarray(u, dtype=np.float64).ravel()
    v = np.asarray(v, dtype=np.float64).ravel()
    hu = hermite_values(data.order, u, nder)  # (k, K, M)
    hv = hermite_values(data.order, v, nder)
    cu = np.stack([c.derivatives(v, nder) for c in data.u_curves], axis=2)  # (k, K, M, 3): d^b/dv^b
    cv = np.stack([c.derivatives(u, nder) for c in data.v_curves], axis=2)  # d^a/du^a
    out = np.zeros((u.size, nder + 1, nder + 1, 3))
    for a in range(nder + 1):
        for b in range(nder + 1 - a):
            p1 = np.einsum("km,kmc->kc", hu[:, a], cu[:, b])
            p2 = np.einsum("km,kmc->kc", hv[:, b], cv[:, a])
            p12 = np.einsum("km,mnc,kn->kc", hu[:, a], data.corners, hv[:, b])
            out[:, a, b] = p1 + p2 - p12
    return out


def boolean_sum_grid(data: BlendingData, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
    """``boolean_sum`` on the tensor grid us x vs, (len(us), len(vs), nder+1, nder+1, 3), curves evaluated once."""
    us = np.asarray(us, dtype=np.float64).ravel()
    vs = np.asarray(vs, dtype=np.float64).ravel()
    hu = hermite_values(data.order, us, nder)  # (nu, K, M)
    hv = hermite_values(data.order, vs, nder)
    cu = np.stack([c.derivatives(vs, nder) for c in data.u_curves], axis=2)  # (nv, K, M, 3)
    cv = np.stack([c.derivatives(us, nder) for c in data.v_curves], axis=2)  # (nu, K, M, 3)
    nu, nv, m = us.size, vs.size, hu.shape[2]
    out = np.zeros((nu, nv, nder + 1, nder + 1, 3))
    for a in range(nder + 1):
        # P2 f - P1P2 f = Σ_n (cv[i, n] - Σ_m hu[i, m] K[m, n]) hv[j, n]: one product along v per order a
        rest = cv[:, a] - np.einsum("im,mnc->inc", hu[:, a], data.corners)  # (nu, M, 3)
        rest_t = np.ascontiguousarray(rest.transpose(0, 2, 1))  # (nu, 3, M)
        for b in range(nder + 1 - a):
            p1 = (hu[:, a] @ cu[:, b].transpose(1, 0, 2).reshape(m, nv * 3)).reshape(nu, nv, 3)
            p2 = (rest_t @ hv[:, b].T).transpose(0, 2, 1)  # (nu, nv, 3)
            out[:, :, a, b] = p1 + p2
    return out


def _compatible(curves: Sequence[BSplineCurve], min_degree: int) -> tuple[int, np.ndarray, list[BSplineCurve]]:
    """Common degree (>= min_degree) and knots of curves on [0, 1] (exact elevation and refinement)."""
    deg = max(min_degree, max(c.degree for c in curves))
    cs = make_compatible([c.elevated(deg) for c in curves])
    return deg, cs[0].flat, cs


def boolean_sum_patch(data: BlendingData) -> BSplineSurface:
    """The exact B-spline form of the Boolean sum for polynomial curves (math-spec §7.2, §7.3).

    u: degree P = max(n, degree of v_curves), knots of the v_curves made compatible; v likewise.
    ``P1 f`` has Bernstein rows ``H2B · u_curves`` (splines in v), ``P2 f`` Bernstein columns
    ``H2B · v_curves``, ``P1P2 f`` the net ``H2B · K · H2Bᵀ``; each Bernstein factor is written in
    the spline space of the other direction (``bernstein_in_spline_space``), then the nets are summed.

    Raises:
        ValueError: rational data (use the common-denominator form).
    """
    if data.rational:
        raise ValueError("boolean_sum_patch takes polynomial curves only")
    n = 2 * data.order + 1
    h2b = _h2b(data.order)
    p, u_flat, vcs = _compatible(data.v_curves, n)
    q, v_flat, ucs = _compatible(data.u_curves, n)
    tu = bernstein_in_spline_space(n, p, u_flat)  # (Nu, n+1)
    tv = bernstein_in_spline_space(n, q, v_flat)  # (Nv, n+1)
    a_u = np.stack([c.poles for c in vcs])  # (M, Nu, 3): v_curves' poles, along u
    b_v = np.stack([c.poles for c in ucs])  # (M, Nv, 3)
    p1 = np.einsum("ai,im,mbc->abc", tu, h2b, b_v)
    p2 = np.einsum("bj,jm,mac->abc", tv, h2b, a_u)
    p12 = np.einsum("ai,im,mnc,jn,bj->abc", tu, h2b, data.corners, h2b, tv)
    return BSplineSurface.from_homogeneous(
        p, q, u_flat, v_flat, np.concatenate([p1 + p2 - p12, np.ones(p1.shape[:2] + (1,))], axis=-1), False
    )


def _weight_functions(curves: Sequence[BSplineCurve]) -> tuple[list[np.ndarray], bool]:
    """Distinct non-constant weight vectors (scaled to max 1) of compatible curves, and whether any is constant."""
    distinct: list[np.ndarray] = []
    constant = False
    for c in curves:
        if _polynomial(c):
            constant = True
            continue
        assert c.weights is not None
        w = c.weights / c.weights.max()
        if not any(np.allclose(w, o, rtol=0.0, atol=1e-13) for o in distinct):
            distinct.append(w)
    return distinct, constant


def _product_space(curves: Sequence[BSplineCurve], n: int) -> tuple[int, np.ndarray, int, np.ndarray, list[np.ndarray]]:
    """One direction of the common-denominator form: (P, target flat knots, p, curve flat knots, weights)."""
    p, flat, cs = _compatible(curves, 1)
    ws, constant = _weight_functions(cs)
    deg = len(ws) * p + max(n, p if constant else 0)
    knots, mults = compress_knots(flat)
    target = mults + (deg - p)
    target[0] = target[-1] = deg + 1
    return deg, expand_knots(knots, target), p, flat, ws


def _project(
    values: Callable[[np.ndarray, np.ndarray], np.ndarray], p: int, u_flat: np.ndarray, q: int, v_flat: np.ndarray
) -> np.ndarray:
    """Homogeneous tensor net (Nu, Nv, 4) fitting ``values(us, vs)`` by least squares on ``lobatto_nodes``.

    A function of the space is reproduced exactly (every span holds p + 2 nodes, more than a
    degree-p piece needs, so the collocation matrix has full column rank). The per-span Chebyshev
    nodes keep the rounding small at high degree: on a rational Coons patch of bidegree (12, 25),
    interpolation at the Greville abscissae was off by 2e-10 (points, relative) and 7e-9 (first
    derivatives); these nodes by 2e-15 and 1e-13 (measured).
    """
    us, vs = lobatto_nodes(u_flat, p), lobatto_nodes(v_flat, q)
    return fit_grid(values(us, vs), u_flat, p, us, v_flat, q, vs, "svd")


def _grid_points(data: BlendingData, us: np.ndarray, vs: np.ndarray) -> np.ndarray:
    return boolean_sum_grid(data, us, vs, 0)[:, :, 0, 0]


def _check_grid(patch: BSplineSurface, data: BlendingData) -> float:
    """Largest distance between the Boolean sum and ``patch`` on a grid between and at the fitting nodes."""
    axes = []
    for flat, deg in ((patch.flat_knots()[0], patch.u_degree), (patch.flat_knots()[1], patch.v_degree)):
        nodes = lobatto_nodes(flat, deg)
        t = np.unique(np.concatenate([nodes, 0.5 * (nodes[1:] + nodes[:-1])]))
        axes.append(t if t.size <= 1001 else np.linspace(0.0, 1.0, 1001))
    diff = patch.derivatives_grid(axes[0], axes[1], 0)[:, :, 0, 0] - _grid_points(data, axes[0], axes[1])
    return float(np.linalg.norm(diff, axis=-1).max())


def _fits_limits(p: int, q: int, u_flat: np.ndarray, v_flat: np.ndarray) -> bool:
    nu, nv = u_flat.size - p - 1, v_flat.size - q - 1
    return (
        max(p, q) <= limits.MAX_DEGREE and max(nu, nv) <= limits.MAX_POLES_PER_DIRECTION and nu * nv <= limits.MAX_POLES
    )


def common_denominator_patch(data: BlendingData) -> BSplineSurface | None:
    """The exact rational form with denominator D = D_u(u) D_v(v), or None beyond OCCT's degree 25.

    D_u is the product of the distinct weight functions of the v_curves (after making them
    compatible), D_v that of the u_curves (math-spec §7.2: W0 W1 V0 V1, or W V when W0 = W1 and
    V0 = V1). The numerator D·S and D itself lie in the spline space of degree
    ``P = deg D_u + max(n, p if some v_curve is polynomial else 0)`` whose knots are those of the
    curves with multiplicities raised by P - p (the curves' continuity is kept); the homogeneous net
    is recovered from samples of (D·S, D) by ``_project`` (exact in exact arithmetic; only rounding
    remains, which ``blended_conversion`` measures).
    """
    n = 2 * data.order + 1
    pu, u_flat, p, cu_flat, wu = _product_space(data.v_curves, n)
    pv, v_flat, q, cv_flat, wv = _product_space(data.u_curves, n)
    if not _fits_limits(pu, pv, u_flat, v_flat):
        return None

    def denominator(flat: np.ndarray, deg: int, ws: list[np.ndarray], t: np.ndarray) -> np.ndarray:
        out = np.ones(t.size)
        if ws:
            basis = collocation_matrix(flat, deg, ws[0].size, t)
            for w in ws:
                out = out * (basis @ w)
        return out

    def values(us: np.ndarray, vs: np.ndarray) -> np.ndarray:
        s = _grid_points(data, us, vs)
        d = denominator(cu_flat, p, wu, us)[:, None] * denominator(cv_flat, q, wv, vs)[None, :]
        return np.concatenate([s * d[..., None], d[..., None]], axis=-1)

    h = _project(values, pu, u_flat, pv, v_flat)
    if not np.all(h[..., 3] > limits.MIN_WEIGHT * np.abs(h[..., 3]).max()):
        return None
    return BSplineSurface.from_homogeneous(pu, pv, u_flat, v_flat, h, True)


def _refined_flat(flat: np.ndarray, p: int, deg: int, pieces: int) -> np.ndarray:
    """Knots of ``flat`` (continuity kept at degree ``deg``) with every span split into ``pieces``."""
    knots, mults = compress_knots(flat)
    out_k: list[float] = []
    out_m: list[int] = []
    for i, (x, m) in enumerate(zip(knots, mults, strict=True)):
        out_k.append(float(x))
        out_m.append(deg + 1 if i in (0, knots.size - 1) else min(deg, max(1, int(m) + deg - p)))
        if i + 1 < knots.size:
            for s in range(1, pieces):
                out_k.append(float(x + (knots[i + 1] - x) * s / pieces))
                out_m.append(1)
    return expand_knots(np.array(out_k), np.array(out_m))


def fitted_patch(data: BlendingData, size: float) -> tuple[BSplineSurface, float, str]:
    """A polynomial B-spline approximation with its error measured on a check grid.

    Degree max(3, curve degrees) (at most 25) on the curves' knots, every span split into 1, 2,
    4, ... 64 pieces until the measured error is below ``FIT_RELATIVE_TARGET`` x size or
    ``FIT_MAX_POLES`` / ``FIT_MAX_SAMPLES`` is reached; least squares on ``lobatto_nodes``. Returns
    (patch, measured max error, description); the best attempt is kept.
    """
    p0, cu_flat, _ = _compatible(data.v_curves, 1)
    q0, cv_flat, _ = _compatible(data.u_curves, 1)
    p, q = min(limits.MAX_DEGREE, max(3, p0)), min(limits.MAX_DEGREE, max(3, q0))

    def values(us: np.ndarray, vs: np.ndarray) -> np.ndarray:
        s = _grid_points(data, us, vs)
        return np.concatenate([s, np.ones(s.shape[:2] + (1,))], axis=-1)

    best: tuple[BSplineSurface, float, str] | None = None
    pieces = 1
    while pieces <= 64:
        u_flat = _refined_flat(cu_flat, p0, p, pieces)
        v_flat = _refined_flat(cv_flat, q0, q, pieces)
        samples = lobatto_nodes(u_flat, p).size * lobatto_nodes(v_flat, q).size
        if best is not None and (
            max(u_flat.size - p - 1, v_flat.size - q - 1) > FIT_MAX_POLES or samples > FIT_MAX_SAMPLES
        ):
            break
        patch = BSplineSurface.from_homogeneous(p, q, u_flat, v_flat, _project(values, p, u_flat, q, v_flat), False)
        err = _check_grid(patch, data)
        if best is None or err < best[1]:
            desc = f"a least-squares fit of bidegree ({p}, {q}) with {patch.shape[0]} x {patch.shape[1]} poles"
            best = (patch, err, desc)
        if err <= FIT_RELATIVE_TARGET * size:
            break
        pieces *= 2
    assert best is not None  # the loop runs at least once
    return best


def blended_conversion(data: BlendingData, size: float, label: str, note: str = "") -> Conversion:
    """The conversion of a Boolean sum: exact polynomial, exact rational, or reported approximation.

    The rational common-denominator form is exact in exact arithmetic; its rounding is measured on
    a check grid and, should it exceed ``FIT_RELATIVE_TARGET`` x size, reported as ``max_error``
    with ``exact=False``.

    Raises:
        InvalidInput: the merged knot vectors need more poles than ``limits`` allow (``too_many_poles``).
    """
    if not data.rational:
        patch = boolean_sum_patch(data)
        method = (
            f"{label}: Boolean sum of three tensor B-splines, Hermite blends in the curves' spline spaces "
            f"({'Greville abscissae, math-spec 7.2' if data.order == 0 else 'H2B + blossoms, math-spec 7.3'}), "
            f"bidegree ({patch.u_degree}, {patch.v_degree}), exact"
        )
        return Conversion((patch,), True, 0.0, identity_map, method + note)
    exact = common_denominator_patch(data)
    if exact is not None:
        err = _check_grid(exact, data)
        ok = err <= FIT_RELATIVE_TARGET * size
        method = (
            f"{label}: rational boundaries, common-denominator form (math-spec 7.2) of bidegree "
            f"({exact.u_degree}, {exact.v_degree}), least squares in the exact product space, "
            + ("exact" if ok else f"rounding {err:.3g} measured on the check grid")
        )
        return Conversion((exact,), ok, 0.0 if ok else err, identity_map, method + note)
    patch, err, desc = fitted_patch(data, size)
    method = (
        f"{label}: rational boundaries whose exact form exceeds degree {limits.MAX_DEGREE}; approximated by {desc}, "
        f"max error {err:.3g} on the check grid"
    )
    return Conversion((patch,), False, err, identity_map, method + note)


def translational_combination(
    at_u0: BSplineCurve, at_u1: BSplineCurve, at_v0: BSplineCurve, at_v1: BSplineCurve, u: np.ndarray, v: np.ndarray
) -> np.ndarray:
    """Ch.9 §4(3): the convex combination ``[1-u, u] [[t00, t01], [t10, t11]] [1-v, v]ᵀ`` of translational surfaces.

    ``t00 = b0 + c0 - P00``, ``t01 = b1 + c0 - P01``, ``t10 = b0 + c1 - P10``, ``t11 = b1 + c1 - P11``
    with b0 = at_v0, b1 = at_v1, c0 = at_u0, c1 = at_u1 (on [0, 1], corners shared). Identical to
    the Boolean sum (7.1.4) (math-spec §7.1). Returns (k, 3) points.
    """
    u = np.asarray(u, dtype=np.float64).ravel()
    v = np.asarray(v, dtype=np.float64).ravel()
    b0, b1, c0, c1 = at_v0(u), at_v1(u), at_u0(v), at_u1(v)
    p00, p01, p10, p11 = at_v0(0.0)[0], at_v1(0.0)[0], at_v0(1.0)[0], at_v1(1.0)[0]
    t00, t01, t10, t11 = b0 + c0 - p00, b1 + c0 - p01, b0 + c1 - p10, b1 + c1 - p11
    uu, vv = u[:, None], v[:, None]
    return (1 - uu) * ((1 - vv) * t00 + vv * t01) + uu * ((1 - vv) * t10 + vv * t11)  # type: ignore[no-any-return]


# ----------------------------------------------------------------- the surface kinds
class _BlendedCoons(Surface):
    """What every Coons kind shares: native evaluator, conversion, knot lines, closed forms."""

    _order: int
    _u_names: tuple[str, ...]
    _v_names: tuple[str, ...]
    _cache: dict[str, Any]
    reversed_on_input: tuple[str, ...]

    def data(self) -> BlendingData:
        """The blending data (curves and corner matrix) this patch is the Boolean sum of."""
        return self._cache["data"]  # type: ignore[no-any-return]

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: the Boolean sum of the boundary data (never the converted B-spline)."""
        return boolean_sum(self.data(), u, v, nder)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """Native on a tensor grid (each curve evaluated once per grid line)."""
        return boolean_sum_grid(self.data(), us, vs, nder)

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            note = (
                f"; boundaries reversed on input: {', '.join(self.reversed_on_input)}" if self.reversed_on_input else ""
            )
            self._cache["conversion"] = blended_conversion(self.data(), self._cache["size"], self.kind, note)
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        d = self.data()
        ku = np.unique(np.concatenate([c.knots for c in d.v_curves]))
        kv = np.unique(np.concatenate([c.knots for c in d.u_curves]))
        return ku, kv

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """Interpolation of the boundary data on boundary samples (0 elsewhere).

        * ``boundary``: distance between the native point and the boundary curve there;
        * ``cross_boundary`` (order >= 1): |∂_u^k S(e, v) - u_curves[2k+e](v)| and likewise along v.
        """
        d = self.data()
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        res = [np.zeros(u.size), np.zeros(u.size)]
        for along, (t_edge, t_run, curves) in enumerate(((u, v, d.u_curves), (v, u, d.v_curves))):
            for e in (0, 1):
                on = t_edge == float(e)
                if not on.any():
                    continue
                ders = self.derivatives(u[on], v[on], d.order)
                for k in range(d.order + 1):
                    ref = curves[2 * k + e].derivatives(t_run[on], 0)[:, 0]
                    val = ders[:, k, 0] if along == 0 else ders[:, 0, k]
                    if k == 0:
                        val = points[on]
                    r = np.linalg.norm(val - ref, axis=-1)
                    slot = res[min(k, 1)]
                    slot[on] = np.maximum(slot[on], r)
        out = [("boundary", res[0])]
        if d.order >= 1:
            out.append(("cross_boundary", res[1]))
        return out


def _curves_spec(obj: Any, names: Sequence[str]) -> dict[str, Any]:
    return {name: getattr(obj, name).to_spec() for name in names}


@dataclass(frozen=True, eq=False)
class CoonsBilinear(_BlendedCoons):
    """The bilinearly blended Coons patch (7.1.4) of four boundary curves.

    Attributes:
        at_u0, at_u1: S(0, v), S(1, v) (curves in v).
        at_v0, at_v1: S(u, 0), S(u, 1) (curves in u).
        reversed_on_input: boundaries that were given backwards and have been reversed.

    At construction every curve is re-parametrized onto [0, 1], the boundaries are re-oriented to
    meet at the corners (``orient_boundaries``) and the corners snapped; the attributes hold these
    canonical curves.
    """

    kind = "coons_bilinear"
    _order = 0
    _u_names = ("at_u0", "at_u1")
    _v_names = ("at_v0", "at_v1")

    at_u0: BSplineCurve
    at_u1: BSplineCurve
    at_v0: BSplineCurve
    at_v1: BSplineCurve
    reversed_on_input: tuple[str, ...] = field(init=False, default=())
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        curves = {name: _canonical(getattr(self, name), name) for name in _BOUNDARIES}
        size = curves_size(list(curves.values()))
        oriented, flipped = orient_boundaries(curves, JOIN_TOLERANCE * size)
        oriented = harmonize_knots(oriented, self._u_names)
        oriented = harmonize_knots(oriented, self._v_names)
        for name, c in oriented.items():
            object.__setattr__(self, name, c)
        object.__setattr__(self, "reversed_on_input", flipped)
        uc = (self.at_u0, self.at_u1)
        vc = (self.at_v0, self.at_v1)
        k_mat = corner_matrix(0, uc, vc, self._u_names, self._v_names, size)
        self._cache["data"] = BlendingData(0, uc, vc, k_mat)
        self._cache["size"] = size

    def to_spec(self) -> dict[str, Any]:
        """The canonical form: curves on [0, 1], oriented, corners snapped."""
        return {"kind": self.kind, **_curves_spec(self, ("at_u0", "at_u1", "at_v0", "at_v1"))}

    def translational_combination(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Ch.9's convex combination of four translational surfaces at (u, v): (k, 3)."""
        return translational_combination(self.at_u0, self.at_u1, self.at_v0, self.at_v1, u, v)

    def oracles(self) -> list[Oracle]:
        """OCCT's ``GeomFill_BSplineCurves`` styles (informative: not this patch in general, math-spec §7.4).

        Stretch always; Coons style for polynomial boundaries only (for rational ones OCCT blends the
        weights with a Boolean sum too, which can make them non-positive: OCCT then refuses).
        """
        curves = {name: getattr(self, name) for name in ("at_u0", "at_u1", "at_v0", "at_v1")}
        out = [Oracle("geomfill_stretch", {"type": "geomfill_coons", "style": "stretch", **curves}, informative=True)]
        if not self.data().rational:
            out.append(
                Oracle("geomfill_coons", {"type": "geomfill_coons", "style": "coons", **curves}, informative=True)
            )
        return out


_BICUBIC_FIELDS = ("at_u0", "at_u1", "at_v0", "at_v1", "du_at_u0", "du_at_u1", "dv_at_v0", "dv_at_v1")
_BIQUINTIC_FIELDS = _BICUBIC_FIELDS + ("duu_at_u0", "duu_at_u1", "dvv_at_v0", "dvv_at_v1")
#: a boundary and the cross-boundary derivative curves parametrized along with it.
_COMPANION = {"at_u0": "du_at_u0", "at_u1": "du_at_u1", "at_v0": "dv_at_v0", "at_v1": "dv_at_v1"}


class _HermiteCoons(_BlendedCoons):
    """Coons patches of blending order r >= 1: boundaries, cross-boundary derivative curves up to
    order r, and optional corner data ``∂_u^k ∂_v^l S`` (k, l >= 1) at the four corners.

    Subclasses name their fields: ``_fields`` (every curve), ``_u_names`` / ``_v_names`` (the
    engine's ``u_curves`` / ``v_curves`` in the order 2k + e), ``_corner_fields`` ((k, l) -> the
    optional (2, 2, 3) field holding ``∂_u^k ∂_v^l S(e, f)`` at ``[e][f]``).
    """

    _fields: ClassVar[tuple[str, ...]]
    _corner_fields: ClassVar[dict[tuple[int, int], str]]

    def _setup(self) -> None:
        curves = {name: _canonical(getattr(self, name), name) for name in self._fields}
        size = curves_size([curves[n] for n in _BOUNDARIES])
        oriented, flipped = orient_boundaries({n: curves[n] for n in _BOUNDARIES}, JOIN_TOLERANCE * size)
        curves.update(oriented)
        for name in flipped:  # the derivative curves along a reversed boundary run backwards too
            for companion in self._companions(name):
                curves[companion] = reversed_curve(curves[companion])
        curves = harmonize_knots(harmonize_knots(curves, self._u_names), self._v_names)
        for name, c in curves.items():
            object.__setattr__(self, name, c)
        object.__setattr__(self, "reversed_on_input", flipped)
        given: dict[tuple[int, int, int, int], tuple[np.ndarray, tuple[str | int, ...]]] = {}
        for (k, l), name in self._corner_fields.items():
            if getattr(self, name) is None:
                continue
            arr = as_float_array(getattr(self, name), (name,), ndim=3)
            if arr.shape != (2, 2, 3):
                d = "u" * k + "v" * l
                raise InvalidInput(
                    f"{name} must be [[S_{d}(0,0), S_{d}(0,1)], [S_{d}(1,0), S_{d}(1,1)]] (shape 2 x 2 x 3), got "
                    f"shape {list(arr.shape)}",
                    code="bad_shape",
                    field=(name,),
                )
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)
            given.update({(k, e, l, f): (arr[e, f], (name, e, f)) for e in (0, 1) for f in (0, 1)})
        uc = tuple(curves[n] for n in self._u_names)
        vc = tuple(curves[n] for n in self._v_names)
        fields = self._corner_fields
        k_mat = corner_matrix(
            self._order, uc, vc, self._u_names, self._v_names, size, given, lambda k, e, l, f: (fields[(k, l)], e, f)
        )
        self._cache["data"] = BlendingData(self._order, uc, vc, k_mat)
        self._cache["size"] = size

    def _companions(self, boundary: str) -> tuple[str, ...]:
        """The derivative curves parametrized along ``boundary`` (``du_at_u0``, ``duu_at_u0`` for at_u0)."""
        first = _COMPANION[boundary]
        return tuple(first[:1] + first[1] * k + first[2:] for k in range(1, self._order + 1))

    def to_spec(self) -> dict[str, Any]:
        """The canonical form: curves on [0, 1], oriented, corners snapped; corner data as given."""
        out: dict[str, Any] = {"kind": self.kind, **_curves_spec(self, self._fields)}
        for name in self._corner_fields.values():
            if getattr(self, name) is not None:
                out[name] = np.asarray(getattr(self, name)).tolist()
        return out


@dataclass(frozen=True, eq=False)
class CoonsBicubic(_HermiteCoons):
    """The bicubically blended Coons patch (7.1.5)–(7.1.7): boundaries, cross-boundary derivatives, twists.

    Attributes:
        at_u0, at_u1, at_v0, at_v1: boundaries as in ``CoonsBilinear``.
        du_at_u0, du_at_u1: S_u(0, v), S_u(1, v) (curves in v).
        dv_at_v0, dv_at_v1: S_v(u, 0), S_v(u, 1) (curves in u).
        twists: (2, 2, 3) ``[[S_uv(0,0), S_uv(0,1)], [S_uv(1,0), S_uv(1,1)]]`` or None (implied by the
            derivative curves, which must agree).
        reversed_on_input: boundaries given backwards (each reversed with its derivative curve).
    """

    kind = "coons_bicubic"
    _order = 1
    _fields = _BICUBIC_FIELDS
    _u_names = ("at_u0", "at_u1", "du_at_u0", "du_at_u1")
    _v_names = ("at_v0", "at_v1", "dv_at_v0", "dv_at_v1")
    _corner_fields = {(1, 1): "twists"}

    at_u0: BSplineCurve
    at_u1: BSplineCurve
    at_v0: BSplineCurve
    at_v1: BSplineCurve
    du_at_u0: BSplineCurve
    du_at_u1: BSplineCurve
    dv_at_v0: BSplineCurve
    dv_at_v1: BSplineCurve
    twists: np.ndarray | None = None
    reversed_on_input: tuple[str, ...] = field(init=False, default=())
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        self._setup()

@dataclass(frozen=True, eq=False)
class CoonsBiquintic(_HermiteCoons):
    """The biquintically blended Coons patch (Ch.7 §7.1, quintic Hermite basis; erratum E6 for the names).

    The Boolean sum ``P1 f + P2 f - P1P2 f`` of the shared engine at order 2: the quintic Hermite
    basis interpolates value, first and second derivative at both ends, so the patch takes the four
    boundaries, their first and second cross-boundary derivatives, and the 6 x 6 corner information
    matrix ``K[2k+e, 2l+f] = ∂_u^k ∂_v^l S(e, f)`` (k, l = 0, 1, 2). Every entry of K is read twice,
    from ``u_curves[2k+e]`` (its l-th v-derivative at v = f) and from ``v_curves[2l+f]`` (its k-th
    u-derivative at u = e), with the u-curves ``at_u*, du_at_u*, duu_at_u*`` and the v-curves
    ``at_v*, dv_at_v*, dvv_at_v*``; a given corner field is a third opinion; K holds the mean.

    Attributes:
        at_u0, at_u1, at_v0, at_v1: boundaries as in ``CoonsBilinear``.
        du_at_u0, du_at_u1, dv_at_v0, dv_at_v1: first cross-boundary derivatives as in ``CoonsBicubic``.
        duu_at_u0, duu_at_u1: S_uu(0, v), S_uu(1, v) (curves in v).
        dvv_at_v0, dvv_at_v1: S_vv(u, 0), S_vv(u, 1) (curves in u).
        twists, duuv_at_corners, duvv_at_corners, duuvv_at_corners: (2, 2, 3) ``[[X(0,0), X(0,1)],
            [X(1,0), X(1,1)]]`` for X = S_uv, S_uuv, S_uvv, S_uuvv, or None (implied by the curves).
        reversed_on_input: boundaries given backwards (each reversed with its derivative curves).
    """

    kind = "coons_biquintic"
    _order = 2
    _fields = _BIQUINTIC_FIELDS
    _u_names = ("at_u0", "at_u1", "du_at_u0", "du_at_u1", "duu_at_u0", "duu_at_u1")
    _v_names = ("at_v0", "at_v1", "dv_at_v0", "dv_at_v1", "dvv_at_v0", "dvv_at_v1")
    _corner_fields = {
        (1, 1): "twists",
        (2, 1): "duuv_at_corners",
        (1, 2): "duvv_at_corners",
        (2, 2): "duuvv_at_corners",
    }

    at_u0: BSplineCurve
    at_u1: BSplineCurve
    at_v0: BSplineCurve
    at_v1: BSplineCurve
    du_at_u0: BSplineCurve
    du_at_u1: BSplineCurve
    dv_at_v0: BSplineCurve
    dv_at_v1: BSplineCurve
    duu_at_u0: BSplineCurve
    duu_at_u1: BSplineCurve
    dvv_at_v0: BSplineCurve
    dvv_at_v1: BSplineCurve
    twists: np.ndarray | None = None
    duuv_at_corners: np.ndarray | None = None
    duvv_at_corners: np.ndarray | None = None
    duuvv_at_corners: np.ndarray | None = None
    reversed_on_input: tuple[str, ...] = field(init=False, default=())
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        self._setup()

# ----------------------------------------------------------------- examples
def _bspline(
    degree: int, knot_vector: list[float], poles: list[list[float]], weights: list[float] | None = None
) -> dict[str, Any]:
    out: dict[str, Any] = {"kind": "bspline_curve", "degree": degree, "knot_vector": knot_vector, "poles": poles}
    if weights is not None:
        out["weights"] = weights
    return out


def _tv71() -> dict[str, Any]:
    """TV-7.1: cubic b0, b1 (one interior knot) and quadratic c0, c1 (one interior knot)."""
    u_kv = [0, 0, 0, 0, 0.3, 1, 1, 1, 1]
    v_kv = [0, 0, 0, 0.5, 1, 1, 1]
    return {
        "kind": "coons_bilinear",
        "at_v0": _bspline(3, u_kv, [[0, 0, 0], [0.3, -0.2, 0.4], [0.5, 0.1, 0.6], [0.8, -0.1, 0.3], [1, 0, 0]]),
        "at_v1": _bspline(3, u_kv, [[0, 1, 0], [0.25, 1.2, 0.8], [0.6, 0.9, 1], [0.85, 1.1, 0.2], [1, 1, 0.1]]),
        "at_u0": _bspline(2, v_kv, [[0, 0, 0], [-0.1, 0.3, 0.5], [0.1, 0.7, 0.4], [0, 1, 0]]),
        "at_u1": _bspline(2, v_kv, [[1, 0, 0], [1.2, 0.35, 0.2], [0.9, 0.8, 0.3], [1, 1, 0.1]]),
    }


def _mixed() -> dict[str, Any]:
    """Four non-planar boundaries, every one with its own degree and knots (one given backwards)."""
    return {
        "kind": "coons_bilinear",
        "at_v0": _bspline(
            3,
            [0, 0, 0, 0, 0.3, 1, 1, 1, 1],
            [[0, 0, 0], [0.3, -0.2, 0.4], [0.5, 0.1, 0.6], [0.8, -0.1, 0.3], [2, 0, 0]],
        ),
        "at_v1": _bspline(
            2,
            [0, 0, 0, 0.4, 0.7, 1, 1, 1],
            [[0, 2, 0.2], [0.6, 2.3, 0.9], [1.1, 1.8, 1.2], [1.6, 2.2, 0.4], [2, 2, 0.3]],
        ),
        "at_u0": {"kind": "bezier_curve", "poles": [[0, 0, 0], [-0.2, 0.7, 0.5], [0.1, 1.4, -0.3], [0, 2, 0.2]]},
        # given backwards (from S(1,1) to S(1,0)) and on the knot range [2, 5]: both are repaired
        "at_u1": _bspline(
            4,
            [2, 2, 2, 2, 2, 3.5, 5, 5, 5, 5, 5],
            [[2, 2, 0.3], [2.3, 1.6, 0.1], [1.8, 1.2, 0.8], [2.2, 0.7, 0.5], [2.1, 0.3, -0.2], [2, 0, 0]],
        ),
    }


def _rational() -> dict[str, Any]:
    """A circular arc (rational quadratic, 90°) as S(u, 0), polynomial curves elsewhere."""
    s = sqrt(0.5)
    return {
        "kind": "coons_bilinear",
        "at_v0": _bspline(2, [0, 0, 0, 1, 1, 1], [[0, 0, 0], [0.5, 0, 0.5], [1, 0, 0]], [1.0, s, 1.0]),
        "at_v1": _bspline(
            3,
            [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
            [[0, 1, 0.2], [0.3, 1.1, 0.5], [0.5, 0.9, 0.4], [0.8, 1.2, 0.6], [1, 1, 0.3]],
        ),
        "at_u0": {"kind": "bezier_curve", "poles": [[0, 0, 0], [-0.1, 0.5, 0.3], [0, 1, 0.2]]},
        "at_u1": {"kind": "bezier_curve", "poles": [[1, 0, 0], [1.2, 0.3, 0.1], [0.9, 0.7, 0.5], [1, 1, 0.3]]},
    }


def _tv72_net() -> np.ndarray:
    i, j = np.meshgrid(np.arange(5), np.arange(5), indexing="ij")
    return np.stack([i / 4, j / 4, 0.1 * i**2 - 0.2 * j + 0.3 * ((i + j) % 2)], axis=-1)


def bezier_boundary_data(net: np.ndarray, order: int = 1) -> dict[str, Any]:
    """Coons fields taken from a tensor Bézier net: boundaries, cross derivatives, corner data.

    Args:
        net: (m+1, n+1, 3) Bézier poles of a surface f on [0, 1]².
        order: 1 gives the ``coons_bicubic`` object (``du_at_*``, ``dv_at_*``, ``twists``); 2 the
            ``coons_biquintic`` one (also ``duu_at_*``, ``dvv_at_*`` and the corner fields
            ``duuv_at_corners``, ``duvv_at_corners``, ``duuvv_at_corners``).

    ``∂_u^k ∂_v^l f`` is the Bézier net ``m!/(m-k)! n!/(n-l)! Δ1^k Δ2^l P`` (math-spec §1.2); a
    derivative of order above the degree is the zero curve.
    """
    net = np.asarray(net, dtype=np.float64)
    m, n = net.shape[0] - 1, net.shape[1] - 1

    def diff(k: int, l: int) -> np.ndarray:
        if k > m or l > n:
            return np.zeros((max(m - k, 0) + 1, max(n - l, 0) + 1, 3))
        return derivative_net(net, k, l)

    def bez(poles: np.ndarray) -> dict[str, Any]:
        return {"kind": "bezier_curve", "poles": poles.tolist()}

    out: dict[str, Any] = {"kind": "coons_bicubic" if order == 1 else "coons_biquintic"}
    for k in range(order + 1):
        du, dv = diff(k, 0), diff(0, k)
        prefix_u, prefix_v = ("d" + "u" * k + "_", "d" + "v" * k + "_") if k else ("", "")
        out[f"{prefix_u}at_u0"], out[f"{prefix_u}at_u1"] = bez(du[0]), bez(du[-1])
        out[f"{prefix_v}at_v0"], out[f"{prefix_v}at_v1"] = bez(dv[:, 0]), bez(dv[:, -1])
    names = {(1, 1): "twists", (2, 1): "duuv_at_corners", (1, 2): "duvv_at_corners", (2, 2): "duuvv_at_corners"}
    for (k, l), name in names.items():
        if k <= order and l <= order:
            d = diff(k, l)
            out[name] = [[d[-e, -f].tolist() for f in (0, 1)] for e in (0, 1)]  # index -0 = 0, -1 = last
    return out


def _tv72() -> dict[str, Any]:
    """TV-7.2: the boundary data of the biquartic f with P_ij = (i/4, j/4, 0.1 i² - 0.2 j + 0.3((i+j) mod 2))."""
    return bezier_boundary_data(_tv72_net())


def _sextic_net() -> np.ndarray:
    i, j = np.meshgrid(np.arange(7), np.arange(7), indexing="ij")
    return np.stack([i / 6, j / 6, 0.05 * i**2 - 0.2 * j + 0.3 * ((i + j) % 2)], axis=-1)


def _biquintic_from_surface() -> dict[str, Any]:
    """The data to second order of the bisextic f with P_ij = (i/6, j/6, 0.05 i² - 0.2 j + 0.3((i+j) mod 2))."""
    return bezier_boundary_data(_sextic_net(), order=2)


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], dict[str, Any]]]] = {
    "coons_bilinear_tv71": ("TV-7.1 bilinear Coons patch of cubic and quadratic B-spline boundaries", _tv71),
    "coons_bilinear_mixed": (
        "bilinear Coons patch of four non-planar boundaries of degrees 3, 2, 3, 4 with different knots",
        _mixed,
    ),
    "coons_bilinear_rational": ("bilinear Coons patch with a circular-arc (rational) boundary", _rational),
    "coons_bicubic_tv72": ("TV-7.2 bicubic Coons patch from the boundary data of a biquartic surface", _tv72),
    "coons_biquintic_from_surface": (
        "biquintic Coons patch from the boundaries and first and second cross-boundary derivatives of a bisextic "
        "Bézier surface",
        _biquintic_from_surface,
    ),
}
