"""The compiled kernels (numba): spans, Cox-de Boor basis, span-wise contraction, quotient rule, normals; the mesher's.

The single implementation of B-spline evaluation: ``basis``, ``evaluation`` and ``bspline`` call these
kernels and add the Python-side checks. The native mesher (``converters/mesher.py``) runs its loops
here too: Bézier extraction, the rational chord bound's sample values and coefficient ratios, grid
counts, the boundary and cell triangles, Bézier piece evaluation and the per-triangle pass.

Every kernel is compiled once per machine (``cache=True`` stores the machine code in ``__pycache__``
beside this file) and releases the GIL. ``warm()`` compiles
or loads all of them on a tiny input (call it when a worker process starts).

Array arguments are C-contiguous, writeable float64 (spans int64); ``c64`` brings an argument to that
form so that every call hits the one compiled signature.
"""

from __future__ import annotations

import numpy as np
from numba import njit

__all__ = [
    "c64",
    "find_spans",
    "basis_derivatives",
    "rational_quotient",
    "unit_normals",
    "surface_points",
    "surface_grid",
    "bezier_segments",
    "rational_bound_values",
    "rational_bound_finish",
    "bezier_points",
    "grid_counts",
    "mesh_triangles",
    "cell_triangles",
    "triangle_pass",
    "warm",
]

#: every kernel: compiled once per machine (cached), GIL released, IEEE arithmetic (no fast-math).
_JIT = njit(cache=True, nogil=True, fastmath=False)
#: inlined by numba before compilation: the evaluation passes (one copy per constant ``mode``: a mode
#: tested at run time inside the point loop costs 2-3x), the per-point stores and the tables the loops
#: read (seen as local arrays, they stay out of the stores' way). Measured: 24 ms vs 36 ms for 1M points
#: with first derivatives and normals.
_INLINE = njit(cache=True, nogil=True, fastmath=False, inline="always")
#: inlined by LLVM: as fast for these helpers and much cheaper to compile than numba's inlining.
_FORCE = njit(cache=True, nogil=True, fastmath=False, forceinline=True)
#: the mesher's kernels: IEEE division (x / 0 is inf, as in numpy) instead of Python's ZeroDivisionError.
_MESH = njit(cache=True, nogil=True, fastmath=False, error_model="numpy")
_MESH_FORCE = njit(cache=True, nogil=True, fastmath=False, error_model="numpy", forceinline=True)
#: knot vectors with at most this many candidate spans are searched by counting, longer ones by bisection.
_LINEAR_SPANS = 32


def c64(x: object, dtype: type = np.float64) -> np.ndarray:
    """``x`` as a C-contiguous, writeable array of ``dtype`` (copied only when it is not already one)."""
    return np.require(x, dtype=dtype, requirements=["C", "W"])


# ------------------------------------------------------------------ univariate: spans and basis
@_FORCE
def _span(flat: np.ndarray, p: int, n: int, t: float) -> int:  # pragma: no cover - compiled
    """Largest k with ``flat[k] <= t``, clipped to ``p <= k <= n - 1`` (Piegl & Tiller A2.1)."""
    if n - p <= _LINEAR_SPANS:  # short vectors: count the knots <= t (no data-dependent branch)
        k = p
        for j in range(p + 1, n):
            k += flat[j] <= t
        return k
    lo, hi = p, n - 1  # flat[lo] <= t < flat[hi] once the ends are settled
    if t >= flat[hi]:
        return hi
    if not t >= flat[lo + 1]:
        return lo
    lo += 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if flat[mid] <= t:
            lo = mid
        else:
            hi = mid
    return lo


@_FORCE
def _basis_into(
    flat: np.ndarray,
    p: int,
    span: int,
    t: float,
    nd: int,
    ndu: np.ndarray,
    left: np.ndarray,
    right: np.ndarray,
    a: np.ndarray,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Non-zero basis functions and derivatives up to ``nd`` at one parameter (Piegl & Tiller A2.3).

    ``out[d, r]`` is the d-th derivative of ``N_{span-p+r, p}``; rows past ``p`` (up to
    ``out.shape[0]``) are zero. ``ndu`` (p+1, p+1), ``left``/``right`` (p+1) and ``a`` (2, p+1) are
    scratch. A zero denominator (a repeated knot) contributes 0.
    """
    rows = out.shape[0]
    nd = min(nd, p, rows - 1)
    if nd <= 0:  # values only (A2.2): the triangle is built in place in out[0]
        out[0, 0] = 1.0
        for j in range(1, p + 1):
            left[j] = t - flat[span + 1 - j]
            right[j] = flat[span + j] - t
            saved = 0.0
            for r in range(j):
                den = right[r + 1] + left[j - r]
                temp = out[0, r] / den if den != 0.0 else 0.0
                out[0, r] = saved + right[r + 1] * temp
                saved = left[j - r] * temp
            out[0, j] = saved
        for k in range(1, rows):
            for r in range(p + 1):
                out[k, r] = 0.0
        return
    ndu[0, 0] = 1.0
    for j in range(1, p + 1):
        left[j] = t - flat[span + 1 - j]
        right[j] = flat[span + j] - t
        saved = 0.0
        for r in range(j):
            den = right[r + 1] + left[j - r]
            ndu[j, r] = den
            temp = ndu[r, j - 1] / den if den != 0.0 else 0.0
            ndu[r, j] = saved + right[r + 1] * temp
            saved = left[j - r] * temp
        ndu[j, j] = saved
    for r in range(p + 1):
        out[0, r] = ndu[r, p]
    for k in range(nd + 1, rows):
        for r in range(p + 1):
            out[k, r] = 0.0
    for r in range(p + 1):
        for i in range(2):
            for j in range(p + 1):
                a[i, j] = 0.0
        s1, s2 = 0, 1
        a[0, 0] = 1.0
        for k in range(1, nd + 1):
            d = 0.0
            rk = r - k
            pk = p - k
            if r >= k:
                den = ndu[pk + 1, rk]
                a[s2, 0] = a[s1, 0] / den if den != 0.0 else 0.0
                d = a[s2, 0] * ndu[rk, pk]
            j1 = 1 if rk >= -1 else -rk
            j2 = k - 1 if r - 1 <= pk else p - r
            for j in range(j1, j2 + 1):
                den = ndu[pk + 1, rk + j]
                a[s2, j] = (a[s1, j] - a[s1, j - 1]) / den if den != 0.0 else 0.0
                d = d + a[s2, j] * ndu[rk + j, pk]
            if r <= pk:
                den = ndu[pk + 1, r]
                a[s2, k] = -a[s1, k - 1] / den if den != 0.0 else 0.0
                d = d + a[s2, k] * ndu[r, pk]
            out[k, r] = d
            s1, s2 = s2, s1
    fac = float(p)
    for k in range(1, nd + 1):
        for r in range(p + 1):
            out[k, r] *= fac
        fac *= p - k


@_JIT
def find_spans(flat: np.ndarray, p: int, n_poles: int, t: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover
    """``out`` (int64): the span index of each parameter (see ``_span``)."""
    for i in range(t.shape[0]):
        out[i] = _span(flat, p, n_poles, t[i])


@_JIT
def basis_derivatives(
    flat: np.ndarray, p: int, spans: np.ndarray, t: np.ndarray, nder: int, out: np.ndarray
) -> None:  # pragma: no cover - compiled
    """``out`` (k, nder+1, p+1): basis functions and derivatives at the given spans (orders past p are 0)."""
    ndu = np.empty((p + 1, p + 1))
    left = np.empty(p + 1)
    right = np.empty(p + 1)
    a = np.empty((2, p + 1))
    for i in range(t.shape[0]):
        _basis_into(flat, p, spans[i], t[i], nder, ndu, left, right, a, out[i])


# ------------------------------------------------------------------ quotient rule and normals
@_JIT
def _binomials(n: int) -> np.ndarray:  # pragma: no cover - compiled
    """(n+1, n+1) table of C(k, i)."""
    c = np.zeros((n + 1, n + 1))
    for k in range(n + 1):
        c[k, 0] = 1.0
        for i in range(1, k + 1):
            c[k, i] = c[k - 1, i - 1] + c[k - 1, i]
    return c


@_FORCE
def _quotient_into(h: np.ndarray, nder: int, binom: np.ndarray, e: np.ndarray) -> None:  # pragma: no cover
    """Euclidean derivatives ``e`` (K, K, 3) of A / w from homogeneous ``h`` (K, K, 4), k + l <= nder (P&T A4.4)."""
    iw = 1.0 / h[0, 0, 3]
    for k in range(nder + 1):
        for l in range(nder - k + 1):
            for c in range(3):
                v = h[k, l, c]
                for j in range(1, l + 1):
                    v -= binom[l, j] * h[0, j, 3] * e[k, l - j, c]
                for i in range(1, k + 1):
                    v -= binom[k, i] * h[i, 0, 3] * e[k - i, l, c]
                    for j in range(1, l + 1):
                        v -= binom[k, i] * binom[l, j] * h[i, j, 3] * e[k - i, l - j, c]
                e[k, l, c] = v * iw


@_JIT
def rational_quotient(h: np.ndarray, nder: int, out: np.ndarray) -> None:  # pragma: no cover - compiled
    """(m, K, K, 4) homogeneous derivatives -> ``out`` (m, K, K, 3) Euclidean ones (k + l <= nder written).

    The arithmetic of ``_quotient_into`` term for term (the same bits), indexed in place: orders 0 and 1
    written out, higher orders by the general loops (a per-point view of each array cost 5-25x).
    """
    if nder == 0:
        for m in range(h.shape[0]):
            iw = 1.0 / h[m, 0, 0, 3]
            for c in range(3):
                out[m, 0, 0, c] = h[m, 0, 0, c] * iw
        return
    if nder == 1:
        for m in range(h.shape[0]):
            iw = 1.0 / h[m, 0, 0, 3]
            wu, wv = h[m, 1, 0, 3], h[m, 0, 1, 3]
            for c in range(3):
                e = h[m, 0, 0, c] * iw
                out[m, 0, 0, c] = e
                out[m, 0, 1, c] = (h[m, 0, 1, c] - wv * e) * iw
                out[m, 1, 0, c] = (h[m, 1, 0, c] - wu * e) * iw
        return
    binom = _binomials(nder)
    for m in range(h.shape[0]):
        iw = 1.0 / h[m, 0, 0, 3]
        for k in range(nder + 1):
            for l in range(nder - k + 1):
                for c in range(3):
                    v = h[m, k, l, c]
                    for j in range(1, l + 1):
                        v -= binom[l, j] * h[m, 0, j, 3] * out[m, k, l - j, c]
                    for i in range(1, k + 1):
                        v -= binom[k, i] * h[m, i, 0, 3] * out[m, k - i, l, c]
                        for j in range(1, l + 1):
                            v -= binom[k, i] * binom[l, j] * h[m, i, j, 3] * out[m, k - i, l - j, c]
                    out[m, k, l, c] = v * iw


@_INLINE
def _normal(
    a0: float, a1: float, a2: float, b0: float, b1: float, b2: float, eps: float
) -> tuple[float, float, float]:  # pragma: no cover - compiled
    """``a x b`` normalized; the zero vector where it is not longer than ``eps max(|a|, |b|)²`` (undefined).

    Measured against the longer tangent, a tangent that vanishes up to rounding (a collapsed edge, where
    the other tangent is of the surface's size) gives no normal, instead of the direction of its noise.
    """
    n0 = a1 * b2 - a2 * b1
    n1 = a2 * b0 - a0 * b2
    n2 = a0 * b1 - a1 * b0
    length = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    scale = max(a0 * a0 + a1 * a1 + a2 * a2, b0 * b0 + b1 * b1 + b2 * b2)
    if length > eps * max(scale, 1e-300):
        il = 1.0 / length
        return n0 * il, n1 * il, n2 * il
    return 0.0, 0.0, 0.0


@_JIT
def unit_normals(du: np.ndarray, dv: np.ndarray, eps: float, out: np.ndarray) -> None:  # pragma: no cover
    """``out`` (m, 3): unit normals of the (m, 3) tangent pairs (see ``_normal``)."""
    for m in range(du.shape[0]):
        out[m, 0], out[m, 1], out[m, 2] = _normal(du[m, 0], du[m, 1], du[m, 2], dv[m, 0], dv[m, 1], dv[m, 2], eps)


# ------------------------------------------------------------------ tensor-product surfaces
# A surface kernel writes, for point m, the derivative (k, l) into out[m, slots[k, l], :] (slots < 0
# are skipped) and the unit normal into out[m, nslot, :] when nslot >= 0. ``mode`` says what is written:
#: the homogeneous derivatives (4 coordinates), the Euclidean ones of a polynomial surface (the first
#: 3), or those of a rational surface (quotient rule).
HOMOGENEOUS, POLYNOMIAL, RATIONAL = 0, 1, 2


@_FORCE
def _store(
    hd: np.ndarray,
    e: np.ndarray,
    nder: int,
    mode: int,
    binom: np.ndarray,
    out: np.ndarray,
    m: int,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """Write one point's (K, K, 4) homogeneous derivatives ``hd`` (``e`` (K, K, 3) is scratch)."""
    if mode == RATIONAL:
        _quotient_into(hd, nder, binom, e)
    else:
        for k in range(nder + 1):
            for l in range(nder - k + 1):
                for c in range(3):
                    e[k, l, c] = hd[k, l, c]
    for k in range(nder + 1):
        for l in range(nder - k + 1):
            f = slots[k, l]
            if f >= 0:
                for c in range(3):
                    out[m, f, c] = e[k, l, c]
                if mode == HOMOGENEOUS:
                    out[m, f, 3] = hd[k, l, 3]
    if nslot >= 0:
        out[m, nslot, 0], out[m, nslot, 1], out[m, nslot, 2] = _normal(
            e[1, 0, 0], e[1, 0, 1], e[1, 0, 2], e[0, 1, 0], e[0, 1, 1], e[0, 1, 2], eps
        )


@_INLINE
def _store_point(
    x: float, y: float, z: float, w: float, mode: int, out: np.ndarray, m: int, f: int
) -> None:  # pragma: no cover - compiled
    """Write one point (order 0) into ``out[m, f]``."""
    if mode == RATIONAL:
        iw = 1.0 / w
        out[m, f, 0] = x * iw
        out[m, f, 1] = y * iw
        out[m, f, 2] = z * iw
    else:
        out[m, f, 0] = x
        out[m, f, 1] = y
        out[m, f, 2] = z
        if mode == HOMOGENEOUS:
            out[m, f, 3] = w


@_INLINE
def _first_slots(slots: np.ndarray, nslot: int) -> tuple[int, int, int]:  # pragma: no cover - compiled
    """Slots of the value, du and dv; a derivative that is not wanted is written where a later store
    overwrites it (the normal's slot, else the value's)."""
    f0 = slots[0, 0]
    spare = nslot if nslot >= 0 else f0
    fu = slots[1, 0] if slots[1, 0] >= 0 else spare
    fv = slots[0, 1] if slots[0, 1] >= 0 else spare
    return f0, fu, fv


@_INLINE
def _store_first(
    a: tuple[float, float, float, float],
    au: tuple[float, float, float, float],
    av: tuple[float, float, float, float],
    mode: int,
    out: np.ndarray,
    m: int,
    f: tuple[int, int, int],
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """Write one point's value and first derivatives from the homogeneous ones (quotient rule when
    rational) into the slots ``f`` (from ``_first_slots``) and, when ``nslot >= 0``, its unit normal."""
    x, y, z, w = a
    xu, yu, zu, wu = au
    xv, yv, zv, wv = av
    f0, fu, fv = f
    if mode == RATIONAL:  # one reciprocal: divisions would be issued even for polynomial surfaces
        iw = 1.0 / w
        x, y, z = x * iw, y * iw, z * iw
        xu, yu, zu = (xu - wu * x) * iw, (yu - wu * y) * iw, (zu - wu * z) * iw
        xv, yv, zv = (xv - wv * x) * iw, (yv - wv * y) * iw, (zv - wv * z) * iw
    out[m, fu, 0], out[m, fu, 1], out[m, fu, 2] = xu, yu, zu
    out[m, fv, 0], out[m, fv, 1], out[m, fv, 2] = xv, yv, zv
    if mode == HOMOGENEOUS:
        out[m, fu, 3] = wu
        out[m, fv, 3] = wv
    out[m, f0, 0], out[m, f0, 1], out[m, f0, 2] = x, y, z
    if mode == HOMOGENEOUS:
        out[m, f0, 3] = w
    if nslot >= 0:
        out[m, nslot, 0], out[m, nslot, 1], out[m, nslot, 2] = _normal(xu, yu, zu, xv, yv, zv, eps)


@_INLINE
def _points_values_pass(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    mode: int,
    out: np.ndarray,
    f: int,
) -> None:  # pragma: no cover - compiled
    """``surface_points`` for order 0 (its own loop, so that the compiler keeps it tight)."""
    nu, nv = h.shape[0], h.shape[1]
    ndu_u, left_u, right_u, a_u = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    ndu_v, left_v, right_v, a_v = np.empty((q + 1, q + 1)), np.empty(q + 1), np.empty(q + 1), np.empty((2, q + 1))
    bu = np.empty((1, p + 1))
    bv = np.empty((1, q + 1))
    for m in range(u.shape[0]):
        su = _span(u_flat, p, nu, u[m])
        sv = _span(v_flat, q, nv, v[m])
        _basis_into(u_flat, p, su, u[m], 0, ndu_u, left_u, right_u, a_u, bu)
        _basis_into(v_flat, q, sv, v[m], 0, ndu_v, left_v, right_v, a_v, bv)
        i0, j0 = su - p, sv - q
        x = y = z = w = 0.0
        for r in range(p + 1):
            tx = ty = tz = tw = 0.0
            for s in range(q + 1):
                b = bv[0, s]
                tx += b * h[i0 + r, j0 + s, 0]
                ty += b * h[i0 + r, j0 + s, 1]
                tz += b * h[i0 + r, j0 + s, 2]
                tw += b * h[i0 + r, j0 + s, 3]
            b = bu[0, r]
            x += b * tx
            y += b * ty
            z += b * tz
            w += b * tw
        _store_point(x, y, z, w, mode, out, m, f)


@_JIT
def _points_values(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    mode: int,
    out: np.ndarray,
    f: int,
) -> None:  # pragma: no cover - compiled
    """``_points_values_pass`` with ``mode`` a compile-time constant."""
    if mode == RATIONAL:
        _points_values_pass(u_flat, v_flat, p, q, h, u, v, RATIONAL, out, f)
    elif mode == POLYNOMIAL:
        _points_values_pass(u_flat, v_flat, p, q, h, u, v, POLYNOMIAL, out, f)
    else:
        _points_values_pass(u_flat, v_flat, p, q, h, u, v, HOMOGENEOUS, out, f)


@_INLINE
def _points_first_pass(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """``surface_points`` for order 1 (points, du, dv and normals in one pass)."""
    nu, nv = h.shape[0], h.shape[1]
    f = _first_slots(slots, nslot)
    ndu_u, left_u, right_u, a_u = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    ndu_v, left_v, right_v, a_v = np.empty((q + 1, q + 1)), np.empty(q + 1), np.empty(q + 1), np.empty((2, q + 1))
    bu = np.empty((2, p + 1))
    bv = np.empty((2, q + 1))
    for m in range(u.shape[0]):
        su = _span(u_flat, p, nu, u[m])
        sv = _span(v_flat, q, nv, v[m])
        _basis_into(u_flat, p, su, u[m], 1, ndu_u, left_u, right_u, a_u, bu)
        _basis_into(v_flat, q, sv, v[m], 1, ndu_v, left_v, right_v, a_v, bv)
        i0, j0 = su - p, sv - q
        x = y = z = w = xu = yu = zu = wu = xv = yv = zv = wv = 0.0
        for r in range(p + 1):
            tx = ty = tz = tw = sx = sy = sz = sw = 0.0
            for s in range(q + 1):
                b0, b1 = bv[0, s], bv[1, s]
                hx, hy, hz, hw = h[i0 + r, j0 + s, 0], h[i0 + r, j0 + s, 1], h[i0 + r, j0 + s, 2], h[i0 + r, j0 + s, 3]
                tx += b0 * hx
                ty += b0 * hy
                tz += b0 * hz
                tw += b0 * hw
                sx += b1 * hx
                sy += b1 * hy
                sz += b1 * hz
                sw += b1 * hw
            b0, b1 = bu[0, r], bu[1, r]
            x += b0 * tx
            y += b0 * ty
            z += b0 * tz
            w += b0 * tw
            xu += b1 * tx
            yu += b1 * ty
            zu += b1 * tz
            wu += b1 * tw
            xv += b0 * sx
            yv += b0 * sy
            zv += b0 * sz
            wv += b0 * sw
        _store_first((x, y, z, w), (xu, yu, zu, wu), (xv, yv, zv, wv), mode, out, m, f, nslot, eps)


@_JIT
def _points_first(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """``_points_first_pass`` with ``mode`` a compile-time constant."""
    if mode == RATIONAL:
        _points_first_pass(u_flat, v_flat, p, q, h, u, v, RATIONAL, out, slots, nslot, eps)
    elif mode == POLYNOMIAL:
        _points_first_pass(u_flat, v_flat, p, q, h, u, v, POLYNOMIAL, out, slots, nslot, eps)
    else:
        _points_first_pass(u_flat, v_flat, p, q, h, u, v, HOMOGENEOUS, out, slots, nslot, eps)


@_JIT
def surface_points(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    u: np.ndarray,
    v: np.ndarray,
    nder: int,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """Derivatives of a tensor-product B-spline at scattered (u, v): (p+1)(q+1) poles per point.

    Args:
        u_flat, v_flat: flat (non-periodic) knot vectors.
        p, q: degrees.
        h: (nu, nv, 4) homogeneous poles (w x, w y, w z, w).
        u, v: parameters, shape (k,).
        nder: highest total order.
        mode: ``HOMOGENEOUS``, ``POLYNOMIAL`` or ``RATIONAL``.
        out: (k, S, 3 or 4, for HOMOGENEOUS) filled in.
        slots: (nder+1, nder+1) slot of derivative (k, l) in ``out``, < 0 for not written.
        nslot: slot of the unit normal (needs nder >= 1), < 0 for none.
        eps: the normals' degeneracy threshold (relative to |du| |dv|).
    """
    if nder == 0 and nslot < 0:
        _points_values(u_flat, v_flat, p, q, h, u, v, mode, out, slots[0, 0])
        return
    if nder == 1:
        _points_first(u_flat, v_flat, p, q, h, u, v, mode, out, slots, nslot, eps)
        return
    nu, nv = h.shape[0], h.shape[1]
    kk = nder + 1
    du_n, dv_n = min(nder, p), min(nder, q)
    ndu_u, left_u, right_u, a_u = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    ndu_v, left_v, right_v, a_v = np.empty((q + 1, q + 1)), np.empty(q + 1), np.empty(q + 1), np.empty((2, q + 1))
    bu = np.empty((du_n + 1, p + 1))
    bv = np.empty((dv_n + 1, q + 1))
    t = np.empty((dv_n + 1, p + 1, 4))
    hd = np.zeros((kk, kk, 4))
    e = np.zeros((kk, kk, 3))
    binom = _binomials(nder)
    for m in range(u.shape[0]):
        su = _span(u_flat, p, nu, u[m])
        sv = _span(v_flat, q, nv, v[m])
        _basis_into(u_flat, p, su, u[m], du_n, ndu_u, left_u, right_u, a_u, bu)
        _basis_into(v_flat, q, sv, v[m], dv_n, ndu_v, left_v, right_v, a_v, bv)
        i0, j0 = su - p, sv - q
        # contract v first: t[l, r, c] = sum_s bv[l, s] h[i0 + r, j0 + s, c]
        for l in range(dv_n + 1):
            for r in range(p + 1):
                for c in range(4):
                    t[l, r, c] = 0.0
                for s in range(q + 1):
                    b = bv[l, s]
                    for c in range(4):
                        t[l, r, c] += b * h[i0 + r, j0 + s, c]
        for k in range(du_n + 1):
            for l in range(min(dv_n, nder - k) + 1):
                for c in range(4):
                    acc = 0.0
                    for r in range(p + 1):
                        acc += bu[k, r] * t[l, r, c]
                    hd[k, l, c] = acc
        _store(hd, e, nder, mode, binom, out, m, slots, nslot, eps)


@_INLINE
def _v_side(
    v_flat: np.ndarray, q: int, nv: int, vs: np.ndarray, nd: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # pragma: no cover - compiled
    """Spans and basis of every v parameter, and the pole columns they touch."""
    nb = vs.shape[0]
    ndu, left, right, a = np.empty((q + 1, q + 1)), np.empty(q + 1), np.empty(q + 1), np.empty((2, q + 1))
    sv = np.empty(nb, dtype=np.int64)
    bv = np.empty((nb, nd + 1, q + 1))
    need = np.zeros(nv, dtype=np.bool_)
    for j in range(nb):
        sv[j] = _span(v_flat, q, nv, vs[j])
        _basis_into(v_flat, q, sv[j], vs[j], nd, ndu, left, right, a, bv[j])
        for s in range(q + 1):
            need[sv[j] - q + s] = True
    return sv, bv, need


@_INLINE
def _u_rows(
    h: np.ndarray, bu: np.ndarray, i0: int, need: np.ndarray, rows: np.ndarray
) -> None:  # pragma: no cover - compiled
    """``rows[k, j, c] = sum_r bu[k, r] h[i0 + r, j, c]`` over the needed pole columns j."""
    for j in range(h.shape[1]):
        if need[j]:
            for k in range(bu.shape[0]):
                for c in range(4):
                    acc = 0.0
                    for r in range(bu.shape[1]):
                        acc += bu[k, r] * h[i0 + r, j, c]
                    rows[k, j, c] = acc


@_INLINE
def _grid_values_pass(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    us: np.ndarray,
    vs: np.ndarray,
    mode: int,
    out: np.ndarray,
    f: int,
) -> None:  # pragma: no cover - compiled
    """``surface_grid`` for order 0 (its own loop: the compiler keeps it tight)."""
    nu, nv = h.shape[0], h.shape[1]
    na, nb = us.shape[0], vs.shape[0]
    sv, bv, need = _v_side(v_flat, q, nv, vs, 0)
    ndu, left, right, a = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    bu = np.empty((1, p + 1))
    rows = np.zeros((1, nv, 4))
    for i in range(na):
        su = _span(u_flat, p, nu, us[i])
        _basis_into(u_flat, p, su, us[i], 0, ndu, left, right, a, bu)
        _u_rows(h, bu, su - p, need, rows)
        m0 = i * nb
        for j in range(nb):
            j0 = sv[j] - q
            x = y = z = w = 0.0
            for s in range(q + 1):
                b = bv[j, 0, s]
                x += b * rows[0, j0 + s, 0]
                y += b * rows[0, j0 + s, 1]
                z += b * rows[0, j0 + s, 2]
                w += b * rows[0, j0 + s, 3]
            _store_point(x, y, z, w, mode, out, m0 + j, f)


@_JIT
def _grid_values(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    us: np.ndarray,
    vs: np.ndarray,
    mode: int,
    out: np.ndarray,
    f: int,
) -> None:  # pragma: no cover - compiled
    """``_grid_values_pass`` with ``mode`` a compile-time constant."""
    if mode == RATIONAL:
        _grid_values_pass(u_flat, v_flat, p, q, h, us, vs, RATIONAL, out, f)
    elif mode == POLYNOMIAL:
        _grid_values_pass(u_flat, v_flat, p, q, h, us, vs, POLYNOMIAL, out, f)
    else:
        _grid_values_pass(u_flat, v_flat, p, q, h, us, vs, HOMOGENEOUS, out, f)


@_INLINE
def _grid_first_pass(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    us: np.ndarray,
    vs: np.ndarray,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """``surface_grid`` for order 1 (points, du, dv and normals in one pass)."""
    nu, nv = h.shape[0], h.shape[1]
    f = _first_slots(slots, nslot)
    na, nb = us.shape[0], vs.shape[0]
    sv, bv, need = _v_side(v_flat, q, nv, vs, 1)
    ndu, left, right, a = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    bu = np.empty((2, p + 1))
    rows = np.zeros((2, nv, 4))
    for i in range(na):
        su = _span(u_flat, p, nu, us[i])
        _basis_into(u_flat, p, su, us[i], 1, ndu, left, right, a, bu)
        _u_rows(h, bu, su - p, need, rows)
        m0 = i * nb
        for j in range(nb):
            j0 = sv[j] - q
            x = y = z = w = xu = yu = zu = wu = xv = yv = zv = wv = 0.0
            for s in range(q + 1):
                b0 = bv[j, 0, s]
                b1 = bv[j, 1, s]
                r0x, r0y, r0z, r0w = rows[0, j0 + s, 0], rows[0, j0 + s, 1], rows[0, j0 + s, 2], rows[0, j0 + s, 3]
                x += b0 * r0x
                y += b0 * r0y
                z += b0 * r0z
                w += b0 * r0w
                xv += b1 * r0x
                yv += b1 * r0y
                zv += b1 * r0z
                wv += b1 * r0w
                xu += b0 * rows[1, j0 + s, 0]
                yu += b0 * rows[1, j0 + s, 1]
                zu += b0 * rows[1, j0 + s, 2]
                wu += b0 * rows[1, j0 + s, 3]
            _store_first((x, y, z, w), (xu, yu, zu, wu), (xv, yv, zv, wv), mode, out, m0 + j, f, nslot, eps)


@_JIT
def _grid_first(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    us: np.ndarray,
    vs: np.ndarray,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """``_grid_first_pass`` with ``mode`` a compile-time constant."""
    if mode == RATIONAL:
        _grid_first_pass(u_flat, v_flat, p, q, h, us, vs, RATIONAL, out, slots, nslot, eps)
    elif mode == POLYNOMIAL:
        _grid_first_pass(u_flat, v_flat, p, q, h, us, vs, POLYNOMIAL, out, slots, nslot, eps)
    else:
        _grid_first_pass(u_flat, v_flat, p, q, h, us, vs, HOMOGENEOUS, out, slots, nslot, eps)


@_JIT
def surface_grid(
    u_flat: np.ndarray,
    v_flat: np.ndarray,
    p: int,
    q: int,
    h: np.ndarray,
    us: np.ndarray,
    vs: np.ndarray,
    nder: int,
    mode: int,
    out: np.ndarray,
    slots: np.ndarray,
    nslot: int,
    eps: float,
) -> None:  # pragma: no cover - compiled
    """Derivatives on the tensor grid us x vs, span-wise: rows contracted along u, then (q+1) poles per point.

    Arguments as ``surface_points``; point m = i * len(vs) + j is (us[i], vs[j]). Along u, only the
    pole columns that some v parameter's span touches are contracted.
    """
    if nder == 0 and nslot < 0:
        _grid_values(u_flat, v_flat, p, q, h, us, vs, mode, out, slots[0, 0])
        return
    if nder == 1:
        _grid_first(u_flat, v_flat, p, q, h, us, vs, mode, out, slots, nslot, eps)
        return
    nu, nv = h.shape[0], h.shape[1]
    nb = vs.shape[0]
    kk = nder + 1
    du_n, dv_n = min(nder, p), min(nder, q)
    sv, bv, need = _v_side(v_flat, q, nv, vs, dv_n)
    ndu, left, right, a = np.empty((p + 1, p + 1)), np.empty(p + 1), np.empty(p + 1), np.empty((2, p + 1))
    bu = np.empty((du_n + 1, p + 1))
    rows = np.zeros((du_n + 1, nv, 4))
    hd = np.zeros((kk, kk, 4))
    e = np.zeros((kk, kk, 3))
    binom = _binomials(nder)
    for i in range(us.shape[0]):
        su = _span(u_flat, p, nu, us[i])
        _basis_into(u_flat, p, su, us[i], du_n, ndu, left, right, a, bu)
        _u_rows(h, bu, su - p, need, rows)
        for j in range(nb):
            j0 = sv[j] - q
            for k in range(du_n + 1):
                for l in range(min(dv_n, nder - k) + 1):
                    for c in range(4):
                        acc = 0.0
                        for s in range(q + 1):
                            acc += bv[j, l, s] * rows[k, j0 + s, c]
                        hd[k, l, c] = acc
            _store(hd, e, nder, mode, binom, out, i * nb + j, slots, nslot, eps)


# ------------------------------------------------------------------ the mesher's kernels (converters/mesher.py)
@_MESH
def bezier_segments(flat: np.ndarray, p: int, h: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover
    """Bézier segments of a clamped B-spline along axis 0 (Piegl & Tiller A5.6, every column at once).

    Args:
        flat: clamped flat knot vector (n + p + 1 values).
        p: degree.
        h: (n, m) control values, the control index on axis 0.
        out: (A, p+1, m) the A knot spans' Bézier coefficients (A = distinct knots - 1).
    """
    n, m = h.shape[0], h.shape[1]
    last = n + p  # index of the last knot
    alphas = np.empty(max(p, 1))
    a, b, nb = p, p + 1, 0
    for i in range(p + 1):
        for c in range(m):
            out[0, i, c] = h[i, c]
    while b < last:
        i = b
        while b < last and flat[b + 1] == flat[b]:
            b += 1
        mult = b - i + 1
        if mult < p:
            numer = flat[b] - flat[a]
            for j in range(p, mult, -1):
                alphas[j - mult - 1] = numer / (flat[a + j] - flat[a])
            r = p - mult
            for j in range(1, r + 1):
                save, s = r - j, mult + j
                for k in range(p, s - 1, -1):
                    al = alphas[k - s]
                    for c in range(m):
                        out[nb, k, c] = al * out[nb, k, c] + (1.0 - al) * out[nb, k - 1, c]
                if b < last:
                    for c in range(m):
                        out[nb + 1, save, c] = out[nb, p, c]
        nb += 1
        if b < last:
            for i2 in range(p - mult, p + 1):
                for c in range(m):
                    out[nb, i2, c] = h[b - p + i2, c]
            a = b
            b += 1


@_MESH
def rational_bound_values(d: np.ndarray, vals: np.ndarray, mx: np.ndarray) -> None:  # pragma: no cover
    """The polynomials of the rational chord bound at sample parameters (elementwise), and maxima.

    Args:
        d: (6, M, 4, N) homogeneous derivatives (G, w) of orders (0,0), (1,0), (0,1), (2,0), (1,1), (0,2)
            at M samples of N pieces.
        vals: out (M, 10, N): ``N_ss`` (3), ``N_st`` (3), ``N_tt`` (3) and ``D = w³``.
        mx: out (7, N): per piece, max |.| of each order over the samples and the 4 channels; then max |w|.
    """
    mx[:] = 0.0
    for m in range(d.shape[1]):
        for o in range(6):
            for c in range(4):
                for n in range(d.shape[3]):
                    mx[o, n] = max(mx[o, n], abs(d[o, m, c, n]))
        for n in range(d.shape[3]):
            mx[6, n] = max(mx[6, n], abs(d[0, m, 3, n]))
        for n in range(d.shape[3]):
            w0, ws, wt = d[0, m, 3, n], d[1, m, 3, n], d[2, m, 3, n]
            ww = w0 * w0
            a_ss = 2.0 * ws * ws - w0 * d[3, m, 3, n]
            a_st = 2.0 * ws * wt - w0 * d[4, m, 3, n]
            a_tt = 2.0 * wt * wt - w0 * d[5, m, 3, n]
            for c in range(3):
                g, gs, gt = d[0, m, c, n], d[1, m, c, n], d[2, m, c, n]
                vals[m, c, n] = ww * d[3, m, c, n] - (2.0 * w0 * ws) * gs + a_ss * g
                vals[m, 3 + c, n] = ww * d[4, m, c, n] - (w0 * wt) * gs - (w0 * ws) * gt + a_st * g
                vals[m, 6 + c, n] = ww * d[5, m, c, n] - (2.0 * w0 * wt) * gt + a_tt * g
            vals[m, 9, n] = ww * w0


@_MESH
def rational_bound_finish(
    sub: np.ndarray, mags: np.ndarray, dmag: np.ndarray, k: int, out: np.ndarray
) -> bool:  # pragma: no cover - compiled
    """Per sub-cell an upper bound of ``max_k (|n_k| + mag) / (d_k - dmag)`` from the bound's coefficients:
    ``sqrt(max_k |n_k|² / e_k²) + mag / min_k e_k`` with ``e_k = d_k - dmag`` (one division per coefficient).

    Args:
        sub: (k (m+1), k (n+1), 10, N) sub-cell coefficients of ``rational_bound_values``' channels.
        mags: (3, N) rounding allowances of the three numerators; ``dmag`` (N,) of the denominator.
        k: sub-cells per direction.
        out: (N, k, k, 3) the bounds on |S_ss|, |S_st|, |S_tt| of each sub-cell.

    Returns:
        False when some denominator coefficient is not positive after its allowance.
    """
    ma, mb, npc = sub.shape[0] // k, sub.shape[1] // k, sub.shape[3]
    sq = np.zeros((k, k, 3, npc))
    lowest = np.full((k, k, npc), np.inf)
    for ia in range(sub.shape[0]):
        x = ia // ma
        for ib in range(sub.shape[1]):
            y = ib // mb
            for n in range(npc):
                e = sub[ia, ib, 9, n] - dmag[n]
                lowest[x, y, n] = min(lowest[x, y, n], e)
                r = 1.0 / e
                r2 = r * r
                for c in range(3):
                    a0, a1, a2 = sub[ia, ib, 3 * c, n], sub[ia, ib, 3 * c + 1, n], sub[ia, ib, 3 * c + 2, n]
                    sq[x, y, c, n] = max(sq[x, y, c, n], (a0 * a0 + a1 * a1 + a2 * a2) * r2)
    ok = True
    for n in range(npc):
        for x in range(k):
            for y in range(k):
                if not lowest[x, y, n] > 0.0:
                    ok = False
                for c in range(3):
                    out[n, x, y, c] = np.sqrt(sq[x, y, c, n]) + mags[c, n] / lowest[x, y, n]
    return ok


@_MESH_FORCE
def _bernstein_into(
    deg: int,
    x: float,
    cb: np.ndarray,
    cb1: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    out: np.ndarray,
    dout: np.ndarray,
    want: bool,
) -> None:  # pragma: no cover - compiled
    """Bernstein values B^deg_i(x) (binomials ``cb``) and, with ``want``, derivatives
    deg (B^(deg-1)_(i-1) - B^(deg-1)_i) (binomials ``cb1`` of deg - 1), from one table of powers."""
    lo[0] = 1.0
    hi[deg] = 1.0
    y = 1.0 - x
    for i in range(1, deg + 1):
        lo[i] = lo[i - 1] * x
        hi[deg - i] = hi[deg - i + 1] * y
    for i in range(deg + 1):
        out[i] = cb[i] * lo[i] * hi[i]
    if want:
        for i in range(deg + 1):
            v = 0.0
            if i >= 1:
                v += cb1[i - 1] * lo[i - 1] * hi[i]
            if i < deg:
                v -= cb1[i] * lo[i] * hi[i + 1]
            dout[i] = deg * v


@_MESH
def bezier_points(
    nets: np.ndarray, piece: np.ndarray, s: np.ndarray, t: np.ndarray, xyz: np.ndarray, nrm: np.ndarray
) -> None:  # pragma: no cover - compiled
    """Points of Bézier pieces at their own [0, 1]² parameters, and (when ``nrm`` has rows) normals.

    Args:
        nets: (P, p+1, q+1, 4) homogeneous nets; point m is on piece ``piece[m]`` at (s[m], t[m]).
        xyz: out (M, 3).
        nrm: out (M, 4) or (0, 4): the unscaled normal (the cross product of the homogeneous partials
            with the point's part removed) and ``|S_s| |S_t|`` in the same scale (inf where one partial
            is below 1e-8 of the other: the normal is undefined there).
    """
    p, q = nets.shape[1] - 1, nets.shape[2] - 1
    want = nrm.shape[0] > 0
    r = max(p, q) + 1
    bu, du, cu, cu1 = np.empty(p + 1), np.zeros(p + 1), np.empty(p + 1), np.ones(r)
    bv, dv, cv, cv1 = np.empty(q + 1), np.zeros(q + 1), np.empty(q + 1), np.ones(r)
    lo, hi = np.empty(r), np.empty(r)
    cu[0] = cv[0] = 1.0
    for i in range(1, p + 1):
        cu[i] = cu[i - 1] * (p - i + 1) / i
    for i in range(1, p):
        cu1[i] = cu1[i - 1] * (p - i) / i
    for j in range(1, q + 1):
        cv[j] = cv[j - 1] * (q - j + 1) / j
    for j in range(1, q):
        cv1[j] = cv1[j - 1] * (q - j) / j
    hp, hs, ht = np.empty(4), np.empty(4), np.empty(4)
    for m in range(piece.shape[0]):
        _bernstein_into(p, s[m], cu, cu1, lo, hi, bu, du, want)
        _bernstein_into(q, t[m], cv, cv1, lo, hi, bv, dv, want)
        pc = piece[m]
        for c in range(4):
            hp[c] = hs[c] = ht[c] = 0.0
        if want:
            for i in range(p + 1):
                for c in range(4):
                    r0 = r1 = 0.0
                    for j in range(q + 1):
                        x = nets[pc, i, j, c]
                        r0 += bv[j] * x
                        r1 += dv[j] * x
                    hp[c] += bu[i] * r0
                    hs[c] += du[i] * r0
                    ht[c] += bu[i] * r1
        else:
            for i in range(p + 1):
                for c in range(4):
                    r0 = 0.0
                    for j in range(q + 1):
                        r0 += bv[j] * nets[pc, i, j, c]
                    hp[c] += bu[i] * r0
        iw = 1.0 / hp[3]
        x0, x1, x2 = hp[0] * iw, hp[1] * iw, hp[2] * iw
        xyz[m, 0], xyz[m, 1], xyz[m, 2] = x0, x1, x2
        if want:
            a0, a1, a2 = hs[0] - hs[3] * x0, hs[1] - hs[3] * x1, hs[2] - hs[3] * x2
            b0, b1, b2 = ht[0] - ht[3] * x0, ht[1] - ht[3] * x1, ht[2] - ht[3] * x2
            nrm[m, 0] = a1 * b2 - a2 * b1
            nrm[m, 1] = a2 * b0 - a0 * b2
            nrm[m, 2] = a0 * b1 - a1 * b0
            ls = np.sqrt(a0 * a0 + a1 * a1 + a2 * a2)
            lt = np.sqrt(b0 * b0 + b1 * b1 + b2 * b2)
            nrm[m, 3] = ls * lt if min(ls, lt) > 1e-8 * max(ls, lt) else np.inf


@_MESH_FORCE
def _kv_for(ku: float, ss: float, st: float, tt: float, budget: float) -> float:  # pragma: no cover - compiled
    """Smallest k_v (inf when none) with ``ss/ku² + 2 st/(ku kv) + tt/kv² <= budget``."""
    b = 2.0 * st / ku
    c = ss / (ku * ku) - budget
    if c >= 0.0:
        return np.inf
    if tt > 0.0:
        x = (-b + np.sqrt(max(b * b - 4.0 * tt * c, 0.0))) / (2.0 * tt)
    elif b > 0.0:
        x = -c / b
    else:
        return 1.0
    return max(np.ceil(1.0 / x), 1.0)


@_MESH
def grid_counts(m: np.ndarray, deflection: float, factors: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover
    """Per piece the (k_u, k_v) with the fewest cells among candidates, chord bound <= ``deflection``.

    Args:
        m: (N, 3) second-derivative bounds M_ss, M_st, M_tt.
        factors: candidate k_u (k_v when swapped) as multiples of the smallest feasible count.
        out: (N, 2) float counts (inf when no count is feasible).
    """
    budget = 8.0 * deflection
    for n in range(m.shape[0]):
        best_u, best_v, best = np.inf, np.inf, np.inf
        for swap in range(2):
            ss, st, tt = (m[n, 2], m[n, 1], m[n, 0]) if swap else (m[n, 0], m[n, 1], m[n, 2])
            k0 = np.floor(np.sqrt(ss / budget)) + 1.0
            pick_k, pick_o, pick = np.inf, np.inf, np.inf
            for f in range(factors.shape[0] + 3):
                k = np.ceil(k0 * factors[f]) if f < factors.shape[0] else k0 + (f - factors.shape[0] + 1)
                o = _kv_for(k, ss, st, tt, budget)
                if k * o < pick:
                    pick_k, pick_o, pick = k, o, k * o
            cu, cv = (pick_o, pick_k) if swap else (pick_k, pick_o)
            if cu * cv < best:
                best_u, best_v, best = cu, cv, cu * cv
        for _ in range(8):  # rounding in the root: step k_v up until the bound holds exactly
            if (m[n, 0] / best_u**2 + 2.0 * m[n, 1] / (best_u * best_v) + m[n, 2] / best_v**2) / 8.0 <= deflection:
                break
            best_v += 1.0
        out[n, 0], out[n, 1] = best_u, best_v


@_MESH_FORCE
def _sample_vid(
    e: int, n: int, ekmax: np.ndarray, e_lo: np.ndarray, e_hi: np.ndarray, esoff: np.ndarray, n_corner: int
) -> int:  # pragma: no cover
    """Vertex of node n (0..k) of edge e: its corners at the ends, else its own samples."""
    if n == 0:
        return e_lo[e]
    if n == ekmax[e]:
        return e_hi[e]
    return n_corner + esoff[e] + n - 1


@_MESH_FORCE
def _along(side: int, x: float, vertical: bool) -> float:  # pragma: no cover - compiled
    """A boundary node's piece parameter t (``vertical``) or s, from its side and position x along it
    (counter-clockwise: bottom s = x, right t = x, top s = 1 - x, left t = 1 - x)."""
    if vertical:
        return 0.0 if side == 0 else (x if side == 1 else (1.0 if side == 2 else 1.0 - x))
    return x if side == 0 else (1.0 if side == 1 else (1.0 - x if side == 2 else 0.0))


@_MESH_FORCE
def _merge(
    ka: np.ndarray,
    va: np.ndarray,
    na: int,
    kb: np.ndarray,
    vb: np.ndarray,
    nb: int,
    pc: int,
    tris: np.ndarray,
    tri_piece: np.ndarray,
    t: int,
    drop_degenerate: bool,
) -> int:  # pragma: no cover - compiled
    """Triangles between two node sequences A, B (first nodes joined) merged by non-decreasing keys
    (ties: A first): an A step gives (A_j-1, A_j, B_cur), a B step (A_cur, B_j, B_j-1)."""
    a, b = 0, 0
    while a < na - 1 or b < nb - 1:
        if b == nb - 1 or (a < na - 1 and ka[a + 1] <= kb[b + 1]):
            x, y, z = va[a], va[a + 1], vb[b]
            a += 1
        else:
            x, y, z = va[a], vb[b + 1], vb[b]
            b += 1
        if drop_degenerate and (x == y or y == z or z == x):
            continue
        tris[t, 0], tris[t, 1], tris[t, 2] = x, y, z
        tri_piece[t] = pc
        t += 1
    return t


@_MESH
def mesh_triangles(
    ku: np.ndarray,
    kv: np.ndarray,
    side_edge: np.ndarray,
    ekmax: np.ndarray,
    e_lo: np.ndarray,
    e_hi: np.ndarray,
    esoff: np.ndarray,
    n_corner: int,
    base_interior: int,
    ioff: np.ndarray,
    tris: np.ndarray,
    tri_piece: np.ndarray,
) -> int:  # pragma: no cover - compiled
    """The mesher's boundary triangles of every piece (``converters/mesher.py`` explains the layout).

    Pieces with k_u, k_v >= 2: the ring between the boundary nodes and the inner grid, one merge per
    side (chunk): the chunk's outer nodes (those in the previous side's last cell first, then its own,
    after their cyclic predecessor) against the inner rectangle's side, by position along the side.
    Pieces one cell across: a merge of the chains A = bottom + right and B = left + top from the
    bottom-left to the top-right corner along the long direction; the short sides (caps) fan to the
    other chain's second / second-last node.

    Returns:
        The number of triangles written to ``tris`` / ``tri_piece``.
    """
    eps = 1e-9
    t = 0
    cap = 16
    for pc in range(ku.shape[0]):
        for c in range(4):
            cap = max(cap, ekmax[side_edge[pc, c]] + 2)
    cap = 4 * cap + 8
    lvid = np.empty(cap, dtype=np.int64)
    lside = np.empty(cap, dtype=np.int64)
    ln_ = np.empty(cap, dtype=np.int64)
    lx = np.empty(cap)
    lchunk = np.empty(cap, dtype=np.int64)
    lupper = np.empty(cap, dtype=np.bool_)
    lkap = np.empty(cap)
    sv = np.empty(cap, dtype=np.int64)
    sk = np.empty(cap)
    iv = np.empty(cap + 2 * (int(ku.max()) + int(kv.max())), dtype=np.int64)
    ik = np.empty(iv.shape[0])
    av = np.empty(cap, dtype=np.int64)
    ak = np.empty(cap)
    bvid = np.empty(cap, dtype=np.int64)
    bk = np.empty(cap)
    for pc in range(ku.shape[0]):
        nku, nkv = ku[pc], kv[pc]
        # ------------------------------------------------ the outer loop, counter-clockwise
        L = 0
        for side in range(4):
            e = side_edge[pc, side]
            ek = ekmax[e]
            h_own = 1.0 / (nku if side % 2 == 0 else nkv)
            nxt = (side + 1) % 4
            h_next = 1.0 / (nku if nxt % 2 == 0 else nkv)
            for n in range(ek):
                x = n / ek
                lvid[L] = _sample_vid(e, ek - n if side >= 2 else n, ekmax, e_lo, e_hi, esoff, n_corner)
                lside[L], ln_[L], lx[L] = side, n, x
                up = x > h_own and x >= 1.0 - h_own
                lupper[L] = up
                lchunk[L] = nxt if up else side
                lkap[L] = h_next if up else min(max(x, h_own), 1.0 - h_own)
                L += 1
        if nku >= 2 and nkv >= 2:
            # ------------------------------------------------ the ring: one merge per chunk
            for c in range(4):
                # the chunk's nodes: from the previous side (upper) first, then its own, in loop order
                m = 1
                first = -1
                for up_pass in (True, False):
                    for pos in range(L):
                        if lchunk[pos] == c and lupper[pos] == up_pass:
                            if first < 0:
                                first = pos
                            sv[m], sk[m] = lvid[pos], lkap[pos]
                            m += 1
                sv[0] = lvid[(first - 1) % L]
                sk[0] = -1.0
                # the inner rectangle's side c, corner to corner
                ni = (nku - 1) if c % 2 == 0 else (nkv - 1)
                for i_n in range(ni):
                    if c == 0:
                        gi, gj, kap = 1 + i_n, 1, (1 + i_n) / nku
                    elif c == 1:
                        gi, gj, kap = nku - 1, 1 + i_n, (1 + i_n) / nkv
                    elif c == 2:
                        gi, gj = nku - 1 - i_n, nkv - 1
                        kap = 1.0 - gi / nku
                    else:
                        gi, gj = 1, nkv - 1 - i_n
                        kap = 1.0 - gj / nkv
                    iv[i_n] = base_interior + ioff[pc] + (gi - 1) * (nkv - 1) + (gj - 1)
                    ik[i_n] = kap
                t = _merge(sk, sv, m, ik, iv, ni, pc, tris, tri_piece, t, False)
            continue
        # ---------------------------------------------------- one cell across: two chains
        vertical = nku == 1
        na = nb = 0
        for side in range(2):  # A: sides 0 and 1 in loop order
            for pos in range(L):
                if lside[pos] == side:
                    av[na] = pos
                    na += 1
        for pos in range(L):  # then TR (side 2, node 0)
            if lside[pos] == 2 and ln_[pos] == 0:
                av[na] = pos
                na += 1
        for pos in range(L):  # B: BL, then side 3 and side 2, each from its last node back
            if lside[pos] == 0 and ln_[pos] == 0:
                bvid[nb] = pos
                nb += 1
        for side in (3, 2):
            for pos in range(L - 1, -1, -1):
                if lside[pos] == side:
                    bvid[nb] = pos
                    nb += 1
        # keys: the node's position along the long direction; caps take a reference node's key + eps
        for j in range(na):
            ak[j] = _along(lside[av[j]], lx[av[j]], vertical)
        for j in range(nb):
            bk[j] = _along(lside[bvid[j]], lx[bvid[j]], vertical)
        ak[0] = bk[0] = -1.0
        ak[na - 1] = 3.0
        if vertical:
            # B's main keys (its top cap left out), running maximum: A's bottom cap (and BR) fans to B_1
            run = -np.inf
            ref = -1.0
            for j in range(nb):
                if lside[bvid[j]] != 2:
                    run = max(run, bk[j])
                else:
                    run = max(run, -1.0)
                if j == 1:
                    ref = run
            for j in range(na):
                pos = av[j]
                if lside[pos] == 0 or (lside[pos] == 1 and ln_[pos] == 0):
                    ak[j] = ref + eps
            run = -np.inf
            for j in range(na):
                run = max(run, ak[j])
                ak[j] = run
            # B's top cap fans to A's second-last node
            run = -np.inf
            for j in range(nb):
                if lside[bvid[j]] == 2:
                    bk[j] = ak[na - 2] + eps
                run = max(run, bk[j])
                bk[j] = run
        else:
            # A's main keys (its right cap left out): B's left cap fans to A_1
            run = -np.inf
            ref = -1.0
            for j in range(na):
                pos = av[j]
                if lside[pos] == 1 and ln_[pos] >= 1:
                    run = max(run, -1.0)
                else:
                    run = max(run, ak[j])
                if j == 1:
                    ref = run
            for j in range(nb):
                if lside[bvid[j]] == 3:
                    bk[j] = ref + eps
            run = -np.inf
            for j in range(nb):
                run = max(run, bk[j])
                bk[j] = run
            # A's right cap fans to B's second-last node
            for j in range(na):
                pos = av[j]
                if lside[pos] == 1 and ln_[pos] >= 1:
                    ak[j] = bk[nb - 2] + eps
            ak[na - 1] = 3.0
            run = -np.inf
            for j in range(na):
                run = max(run, ak[j])
                ak[j] = run
        for j in range(na):
            sv[j] = lvid[av[j]]
        for j in range(nb):
            iv[j] = lvid[bvid[j]]
        t = _merge(ak, sv, na, bk, iv, nb, pc, tris, tri_piece, t, True)
    return t


@_MESH
def cell_triangles(
    ku: np.ndarray,
    kv: np.ndarray,
    base_interior: int,
    ioff: np.ndarray,
    xyz: np.ndarray,
    tris: np.ndarray,
    tri_piece: np.ndarray,
    t: int,
) -> int:  # pragma: no cover - compiled
    """The inner grid cells of every piece, two triangles each, split along the shorter 3-D diagonal."""
    for pc in range(ku.shape[0]):
        w = kv[pc] - 1
        base = base_interior + ioff[pc]
        for i in range(1, ku[pc] - 1):
            for j in range(1, kv[pc] - 1):
                bl = base + (i - 1) * w + (j - 1)
                br, tl = bl + w, bl + 1
                tr = br + 1
                d02 = d13 = 0.0
                for c in range(3):
                    d02 += (xyz[bl, c] - xyz[tr, c]) ** 2
                    d13 += (xyz[br, c] - xyz[tl, c]) ** 2
                if d13 < d02:
                    tris[t, 0], tris[t, 1], tris[t, 2] = br, tr, tl
                    tris[t + 1, 0], tris[t + 1, 1], tris[t + 1, 2] = br, tl, bl
                else:
                    tris[t, 0], tris[t, 1], tris[t, 2] = bl, br, tr
                    tris[t + 1, 0], tris[t + 1, 1], tris[t + 1, 2] = bl, tr, tl
                tri_piece[t] = tri_piece[t + 1] = pc
                t += 2
    return t


@_MESH
def triangle_pass(
    tris: np.ndarray,
    tri_piece: np.ndarray,
    uv: np.ndarray,
    piece_box: np.ndarray,
    cst: np.ndarray,
    remap: np.ndarray,
    xyz: np.ndarray,
    min_area2: float,
    corner_uv: np.ndarray,
    fn: np.ndarray,
    ok: np.ndarray,
) -> float:  # pragma: no cover - compiled
    """Per triangle: the chord bound of its parameter box, its corners' (u, v), its vertices welded
    (``remap``, in place), its face normal and whether |normal|² > ``min_area2``.

    Args:
        tris: (m, 3) vertex ids (rewritten through ``remap``); ``tri_piece`` (m,) their pieces.
        uv: (V, 2) vertex parameters; ``piece_box`` (P, 4): each piece's u0, u1, v0, v1.
        cst: (P, 3) each piece's second-derivative bounds in its [0, 1]² parameters.
        corner_uv: out (m, 3, 2); ``fn`` out (m, 3); ``ok`` out (m,).

    Returns:
        The largest bound ``(M_ss W_s² + 2 M_st W_s W_t + M_tt W_t²) / 8`` over the triangles.
    """
    worst = 0.0
    for t in range(tris.shape[0]):
        pc = tri_piece[t]
        u_lo, u_hi, v_lo, v_hi = np.inf, -np.inf, np.inf, -np.inf
        for c in range(3):
            x, y = uv[tris[t, c], 0], uv[tris[t, c], 1]
            corner_uv[t, c, 0], corner_uv[t, c, 1] = x, y
            u_lo, u_hi, v_lo, v_hi = min(u_lo, x), max(u_hi, x), min(v_lo, y), max(v_hi, y)
        ws = (u_hi - u_lo) / (piece_box[pc, 1] - piece_box[pc, 0])
        wt = (v_hi - v_lo) / (piece_box[pc, 3] - piece_box[pc, 2])
        b = (cst[pc, 0] * ws * ws + 2.0 * cst[pc, 1] * ws * wt + cst[pc, 2] * wt * wt) / 8.0
        worst = max(worst, b)
        i0, i1, i2 = remap[tris[t, 0]], remap[tris[t, 1]], remap[tris[t, 2]]
        tris[t, 0], tris[t, 1], tris[t, 2] = i0, i1, i2
        a0, a1, a2 = xyz[i1, 0] - xyz[i0, 0], xyz[i1, 1] - xyz[i0, 1], xyz[i1, 2] - xyz[i0, 2]
        b0, b1, b2 = xyz[i2, 0] - xyz[i0, 0], xyz[i2, 1] - xyz[i0, 1], xyz[i2, 2] - xyz[i0, 2]
        n0, n1, n2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
        fn[t, 0], fn[t, 1], fn[t, 2] = n0, n1, n2
        ok[t] = n0 * n0 + n1 * n1 + n2 * n2 > min_area2
    return worst


def warm() -> None:
    """Compile (or load from the cache) every kernel on a tiny input."""
    flat = c64([0.0, 0.0, 1.0, 1.0])
    t = c64([0.25, 0.75])
    spans = np.empty(2, dtype=np.int64)
    find_spans(flat, 1, 2, t, spans)
    basis_derivatives(flat, 1, spans, t, 1, np.empty((2, 2, 2)))
    d = np.zeros((2, 2, 2, 3))
    rational_quotient(c64(np.ones((2, 2, 2, 4))), 1, d)
    unit_normals(c64(d[:, 1, 0]), c64(d[:, 0, 1]), 1e-14, np.empty((2, 3)))
    h = c64(np.ones((2, 2, 4)))
    for nder in (0, 1, 2):
        kk = nder + 1
        sl = np.arange(kk * kk, dtype=np.int64).reshape(kk, kk)
        for fn in (surface_points, surface_grid):
            for nslot in (-1, kk * kk) if nder else (-1,):
                fn(flat, flat, 1, 1, h, t, t, nder, RATIONAL, np.zeros((4, kk * kk + 1, 4)), sl, nslot, 1e-14)
    from .mesher import warm_up  # the mesher's kernels, with the argument types the mesher passes

    warm_up()
