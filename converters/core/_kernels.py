"""The compiled evaluation kernels (numba): spans, Cox-de Boor basis, span-wise contraction, quotient rule, normals;
and the crossing test of trimming loops' polylines (``segments_cross``).

The single implementation of B-spline evaluation: ``basis``, ``evaluation`` and ``bspline`` call these
kernels and add the Python-side checks. The native mesher's loops live beside it
(``converters/meshing/kernels.py``); this module knows nothing of them.

Every kernel is compiled once per machine (``cache=True`` stores the machine code in ``__pycache__``
beside this file, or where ``surfbridge._kernel_cache`` pointed ``NUMBA_CACHE_DIR``; with
``SURFBRIDGE_KERNEL_CACHE=0``, no writable folder found, each process compiles anew) and releases
the GIL. ``warm()`` compiles or loads all of them on a tiny input (call it when a worker process starts).

Array arguments are C-contiguous, writeable float64 (spans int64); ``c64`` brings an argument to that
form so that every call hits the one compiled signature.
"""

from __future__ import annotations

import os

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
    "segments_cross",
    "warm",
]

#: every kernel: compiled once per machine (cached), GIL released, IEEE arithmetic (no fast-math).
#: False when no writable cache folder exists (``surfbridge._kernel_cache``): numba would refuse to decorate.
_CACHE = os.environ.get("SURFBRIDGE_KERNEL_CACHE") != "0"
_JIT = njit(cache=_CACHE, nogil=True, fastmath=False)
#: inlined by numba before compilation: the evaluation passes (one copy per constant ``mode``: a mode
#: tested at run time inside the point loop costs 2-3x), the per-point stores and the tables the loops
#: read (seen as local arrays, they stay out of the stores' way). Measured: 24 ms vs 36 ms for 1M points
#: with first derivatives and normals.
_INLINE = njit(cache=_CACHE, nogil=True, fastmath=False, inline="always")
#: inlined by LLVM: as fast for these helpers and much cheaper to compile than numba's inlining.
_FORCE = njit(cache=_CACHE, nogil=True, fastmath=False, forceinline=True)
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


# ------------------------------------------------------------------ loops: the crossing test of polylines
@_FORCE
def _orient(ox: float, oy: float, sx: float, sy: float, tx: float, ty: float) -> float:  # pragma: no cover
    return (sx - ox) * (ty - oy) - (sy - oy) * (tx - ox)


@_JIT
def segments_cross(p: np.ndarray, q: np.ndarray, same: bool, chunk: int) -> tuple[int, int]:  # pragma: no cover
    """The first pair (i, j) of segments of the closed polylines ``p`` (n, 2) and ``q`` (m, 2) that cross
    or touch, (-1, -1) when none do. Segment i runs from point i to point i + 1 (the last closes the
    polyline). Within one polyline (``same``), only pairs j > i + 1 other than (0, n - 1) are compared
    (neighbours share their end). Segments are taken in chunks of ``chunk``, and only chunks whose
    bounding boxes meet are compared segment by segment. Touching counts, and collinear segments cross
    where their boxes overlap."""
    n, m = p.shape[0], q.shape[0]
    kp, kq = (n + chunk - 1) // chunk, (m + chunk - 1) // chunk
    plo = np.full((kp, 2), np.inf)
    phi = np.full((kp, 2), -np.inf)
    qlo = np.full((kq, 2), np.inf)
    qhi = np.full((kq, 2), -np.inf)
    for i in range(n):
        c, k = i // chunk, (i + 1) % n
        for d in range(2):
            plo[c, d] = min(plo[c, d], p[i, d], p[k, d])
            phi[c, d] = max(phi[c, d], p[i, d], p[k, d])
    for j in range(m):
        c, k = j // chunk, (j + 1) % m
        for d in range(2):
            qlo[c, d] = min(qlo[c, d], q[j, d], q[k, d])
            qhi[c, d] = max(qhi[c, d], q[j, d], q[k, d])
    for ci in range(kp):
        for cj in range(ci if same else 0, kq):
            if plo[ci, 0] > qhi[cj, 0] or qlo[cj, 0] > phi[ci, 0] or plo[ci, 1] > qhi[cj, 1] or qlo[cj, 1] > phi[ci, 1]:
                continue
            for i in range(ci * chunk, min(n, (ci + 1) * chunk)):
                ax, ay = p[i, 0], p[i, 1]
                bx, by = p[(i + 1) % n, 0], p[(i + 1) % n, 1]
                for j in range(cj * chunk, min(m, (cj + 1) * chunk)):
                    if same and (j - i <= 1 or (i == 0 and j == n - 1)):
                        continue
                    cx, cy = q[j, 0], q[j, 1]
                    dx, dy = q[(j + 1) % m, 0], q[(j + 1) % m, 1]
                    if max(min(ax, bx), min(cx, dx)) > min(max(ax, bx), max(cx, dx)):
                        continue
                    if max(min(ay, by), min(cy, dy)) > min(max(ay, by), max(cy, dy)):
                        continue
                    d1, d2 = _orient(ax, ay, bx, by, cx, cy), _orient(ax, ay, bx, by, dx, dy)
                    d3, d4 = _orient(cx, cy, dx, dy, ax, ay), _orient(cx, cy, dx, dy, bx, by)
                    if d1 * d2 <= 0.0 and d3 * d4 <= 0.0:
                        return i, j
    return -1, -1


def warm() -> None:
    """Compile (or load from the cache) every kernel on a tiny input."""
    square = c64([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    segments_cross(square, square, True, 32)
    segments_cross(square, square, False, 32)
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
    from . import _project_kernels  # the closest-point search's kernels (their own module)

    _project_kernels.warm()
