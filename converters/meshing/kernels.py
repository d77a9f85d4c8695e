"""The native mesher's compiled loops (numba): Bézier extraction, the rational chord bound's sample
values and coefficient ratios, grid counts, the boundary and cell triangles, Bézier piece evaluation
and the per-triangle pass (``mesher`` explains the layout and calls them); for trimmed faces (``trimmed``)
the loop curves' points (several curves per call), their grid-line crossings, the even-odd rule, and
the crossed cells' clipping with ear clipping (each kernel over every curve or cell of a call, checked
in the tests against its Python reference in ``trimmed``).

Compiled once per machine (``cache=True``, stored in ``__pycache__`` beside this file or in the folder
``surfbridge._kernel_cache`` chose; uncached with ``SURFBRIDGE_KERNEL_CACHE=0``), GIL released,
IEEE division (x / 0 is inf, as in numpy) instead of Python's ZeroDivisionError. Array arguments are
C-contiguous, writeable float64 (indices int64): ``core._kernels.c64`` brings them to that form.
``mesher.warm_up`` compiles or loads them with the argument types the mesher passes.
"""

from __future__ import annotations

import os

import numpy as np
from numba import njit

__all__ = [
    "bezier_segments",
    "rational_bound_values",
    "rational_bound_finish",
    "bezier_points",
    "grid_counts",
    "mesh_triangles",
    "cell_triangles",
    "triangle_pass",
    "curve_points",
    "curve_crossings",
    "loop_counts",
    "even_odd",
    "ear_clip",
    "clip_cells",
    "loop_crossings",
    "curves_points",
]

#: False when no writable cache folder exists (``surfbridge._kernel_cache``).
_CACHE = os.environ.get("SURFBRIDGE_KERNEL_CACHE") != "0"
_MESH = njit(cache=_CACHE, nogil=True, fastmath=False, error_model="numpy")
_MESH_FORCE = njit(cache=_CACHE, nogil=True, fastmath=False, error_model="numpy", forceinline=True)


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


@_MESH
def curve_points(seg: np.ndarray, k: np.ndarray, t: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover
    """Points of homogeneous 2-D Bézier segments ``seg`` (S, d+1, 3) at (segment k[m], parameter t[m]) -> out (M, 2)."""
    d = seg.shape[1] - 1
    cb = np.empty(d + 1)
    cb[0] = 1.0
    for i in range(1, d + 1):
        cb[i] = cb[i - 1] * (d - i + 1) / i
    lo, hi = np.empty(d + 1), np.empty(d + 1)
    for m in range(k.shape[0]):
        x = t[m]
        y = 1.0 - x
        lo[0] = 1.0
        hi[d] = 1.0
        for i in range(1, d + 1):
            lo[i] = lo[i - 1] * x
            hi[d - i] = hi[d - i + 1] * y
        a = b = w = 0.0
        for i in range(d + 1):
            bi = cb[i] * lo[i] * hi[i]
            a += bi * seg[k[m], i, 0]
            b += bi * seg[k[m], i, 1]
            w += bi * seg[k[m], i, 2]
        out[m, 0] = a / w
        out[m, 1] = b / w


@_MESH
def even_odd(pts: np.ndarray, a: np.ndarray, b: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover
    """Even-odd rule: out[m] is True when pts[m] is inside the closed polygons of segments a[k] -> b[k]."""
    for m in range(pts.shape[0]):
        x, y = pts[m, 0], pts[m, 1]
        inside = False
        for k in range(a.shape[0]):
            ya, yb = a[k, 1], b[k, 1]
            if (ya > y) != (yb > y):
                xc = a[k, 0] + (y - ya) * (b[k, 0] - a[k, 0]) / (yb - ya)
                if x < xc:
                    inside = not inside
        out[m] = inside


@_MESH_FORCE
def _orient(ax: float, ay: float, bx: float, by: float, cx: float, cy: float) -> float:  # pragma: no cover
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)


@_MESH
def ear_clip(pts: np.ndarray, tris: np.ndarray) -> int:  # pragma: no cover - compiled
    """Ear clipping of a simple counterclockwise polygon (collinear vertices allowed; no holes).

    An ear is a strictly convex vertex whose triangle holds no other remaining vertex (boundary
    included, apart from points equal to the triangle's corners). When rounding leaves no such ear
    (nearly collinear chains), a full turn without one relaxes the test to no vertex strictly inside,
    then to flat vertices (a zero-area triangle). Writes the triangles as indices into ``pts`` and
    returns their number, or -1 when even that finds none (a polygon that is not simple).
    """
    n = pts.shape[0]
    nxt = np.empty(n, dtype=np.int64)
    prv = np.empty(n, dtype=np.int64)
    for i in range(n):
        nxt[i] = (i + 1) % n
        prv[i] = (i - 1 + n) % n
    left = n
    t = 0
    i = 0
    misses = 0
    level = 0
    while left > 3:
        a, c = prv[i], nxt[i]
        ax, ay, bx, by, cx, cy = pts[a, 0], pts[a, 1], pts[i, 0], pts[i, 1], pts[c, 0], pts[c, 1]
        turn = _orient(ax, ay, bx, by, cx, cy)
        ear = turn > 0.0 or (level == 2 and turn == 0.0)
        if ear:
            k = nxt[c]
            while k != a:
                px, py = pts[k, 0], pts[k, 1]
                same = (px == ax and py == ay) or (px == bx and py == by) or (px == cx and py == cy)
                if not same:
                    o1 = _orient(ax, ay, bx, by, px, py)
                    o2 = _orient(bx, by, cx, cy, px, py)
                    o3 = _orient(cx, cy, ax, ay, px, py)
                    if (level == 0 and o1 >= 0.0 and o2 >= 0.0 and o3 >= 0.0) or (
                        level > 0 and o1 > 0.0 and o2 > 0.0 and o3 > 0.0
                    ):
                        ear = False
                        break
                k = nxt[k]
        if ear:
            tris[t, 0], tris[t, 1], tris[t, 2] = a, i, c
            t += 1
            nxt[a] = c
            prv[c] = a
            left -= 1
            i = a
            misses = 0
            level = 0
        else:
            i = nxt[i]
            misses += 1
            if misses > left:
                if level == 2:
                    return -1
                level += 1
                misses = 0
    a, c = prv[i], nxt[i]
    turn = _orient(pts[a, 0], pts[a, 1], pts[i, 0], pts[i, 1], pts[c, 0], pts[c, 1])
    if turn < 0.0:
        return -1
    tris[t, 0], tris[t, 1], tris[t, 2] = a, i, c
    return t + 1


@_MESH_FORCE
def _curve_coord(seg: np.ndarray, breaks: np.ndarray, f: float, axis: int, cb: np.ndarray) -> float:  # pragma: no cover
    """Coordinate ``axis`` of a curve of homogeneous Bézier segments at fraction f of its domain [0, 1]."""
    ns = seg.shape[0]
    k = np.searchsorted(breaks, f, side="right") - 1
    k = min(max(k, 0), ns - 1)
    t = (f - breaks[k]) / (breaks[k + 1] - breaks[k])
    t = min(max(t, 0.0), 1.0)
    d = seg.shape[1] - 1
    y = 1.0 - t
    a = w = 0.0
    for i in range(d + 1):
        bi = cb[i] * t**i * y ** (d - i)
        a += bi * seg[k, i, axis]
        w += bi * seg[k, i, 2]
    return a / w


@_MESH
def curve_crossings(
    seg: np.ndarray,
    breaks: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    line: np.ndarray,
    axis: np.ndarray,
    steps: int,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Bisection for the fraction where the curve's coordinate ``axis[m]`` crosses ``line[m]`` in
    [lo[m], hi[m]] (the signs at the ends differ); ``out[m]`` the midpoint of the last bracket."""
    d = seg.shape[1] - 1
    cb = np.empty(d + 1)
    cb[0] = 1.0
    for i in range(1, d + 1):
        cb[i] = cb[i - 1] * (d - i + 1) / i
    for m in range(lo.shape[0]):
        a, b = lo[m], hi[m]
        sa = _curve_coord(seg, breaks, a, axis[m], cb) - line[m] > 0.0
        for _ in range(steps):
            mid = 0.5 * (a + b)
            if (_curve_coord(seg, breaks, mid, axis[m], cb) - line[m] > 0.0) == sa:
                a = mid
            else:
                b = mid
        out[m] = 0.5 * (a + b)


@_MESH
def loop_counts(
    lo: np.ndarray,
    hi: np.ndarray,
    b1: np.ndarray,
    b2: np.ndarray,
    ub: np.ndarray,
    vb: np.ndarray,
    cst: np.ndarray,
    gst: np.ndarray,
    target: float,
    n_out: np.ndarray,
    chord_out: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Per loop-curve part: the uniform sample count whose 3-D chord bound is <= ``target``, and that bound.

    Args:
        lo, hi: (Q, 2) the part's (u, v) hull box; b1, b2: (Q, 2) bounds on |c'| and |c''| per component
            in the part's [0, 1] parameter.
        ub, vb: the patch's piece breaks; cst (P, 3), gst (P, 2): each piece's second- and first-derivative
            bounds in its [0, 1]² parameters (piece = a * B + b).
        n_out: out (Q,) counts (0 when a million would not do); chord_out: out (Q,) bounds
            ``K / (8 n²)`` with ``K >= |γ''|`` over the pieces the box meets.
    """
    na, nb = ub.shape[0] - 1, vb.shape[0] - 1
    for q in range(lo.shape[0]):
        a0 = min(max(np.searchsorted(ub, lo[q, 0], side="right") - 1, 0), na - 1)
        a1 = min(max(np.searchsorted(ub, hi[q, 0], side="right") - 1, 0), na - 1)
        c0 = min(max(np.searchsorted(vb, lo[q, 1], side="right") - 1, 0), nb - 1)
        c1 = min(max(np.searchsorted(vb, hi[q, 1], side="right") - 1, 0), nb - 1)
        k = 0.0
        for a in range(a0, a1 + 1):
            wu = ub[a + 1] - ub[a]
            su, suu = b1[q, 0] / wu, b2[q, 0] / wu
            for b in range(c0, c1 + 1):
                wv = vb[b + 1] - vb[b]
                sv, svv = b1[q, 1] / wv, b2[q, 1] / wv
                pc = a * nb + b
                x = cst[pc, 0] * su * su + 2.0 * cst[pc, 1] * su * sv + cst[pc, 2] * sv * sv
                x += gst[pc, 0] * suu + gst[pc, 1] * svv
                k = max(k, x)
        k *= 1.0 + 1e-9
        n = max(1.0, np.ceil(np.sqrt(k / (8.0 * target)))) if k > 0.0 else 1.0
        if n > 1e6:
            n_out[q] = 0
            chord_out[q] = np.inf
        else:
            n_out[q] = int(n)
            chord_out[q] = k / (8.0 * n * n)


@_MESH_FORCE
def _mod4(x: float) -> float:  # pragma: no cover - compiled
    """Python's ``x % 4.0`` (the result in [0, 4], 4 only by rounding of a tiny negative x)."""
    r = np.fmod(x, 4.0)
    if r != 0.0 and r < 0.0:
        r += 4.0
    return r


@_MESH_FORCE
def _perimeter(x: float, y: float, x0: float, x1: float, y0: float, y1: float) -> float:  # pragma: no cover
    """Counterclockwise position of a boundary point of the cell [x0, x1] x [y0, y1] in [0, 4)."""
    d0, d1, d2, d3 = abs(y - y0), abs(x - x1), abs(y - y1), abs(x - x0)
    side = 0
    best = d0
    if d1 < best:
        side, best = 1, d1
    if d2 < best:
        side, best = 2, d2
    if d3 < best:
        side = 3
    if side == 0:
        return _mod4((x - x0) / (x1 - x0))
    if side == 1:
        return 1.0 + (y - y0) / (y1 - y0)
    if side == 2:
        return 2.0 + (x1 - x) / (x1 - x0)
    p = 3.0 + (y1 - y) / (y1 - y0)
    return 0.0 if p >= 4.0 else p


@_MESH
def clip_cells(
    order: np.ndarray,
    group: np.ndarray,
    cell: np.ndarray,
    sa: np.ndarray,
    sb: np.ndarray,
    seg_next: np.ndarray,
    seg_prev: np.ndarray,
    uv: np.ndarray,
    U: np.ndarray,
    V: np.ndarray,
    tris: np.ndarray,
    tri_cell: np.ndarray,
) -> int:  # pragma: no cover - compiled
    """Each crossed cell's part of the region, ear-clipped (``trimmed._clip_cells`` is the reference).

    The loops' chains in the cell (runs of consecutive segments in it) and the cell's boundary between
    them, walked counterclockwise from each chain's end to the next chain start (corners in between),
    close into simple polygons without holes; each is ear-clipped (``ear_clip``).

    Args:
        order: the segments sorted by cell (stable); group: (G+1,) offsets of each cell's run in ``order``.
        cell: (S,) each segment's cell (i * nv + j); sa, sb: (S,) its vertex ids; seg_next, seg_prev: (S,)
            the loop's next and previous segments.
        uv: (n, 2) vertex parameters (grid node (i, j) is vertex i * (nv + 1) + j); U, V: the grid lines.
        tris: out (>= 6 S, 3) triangles (vertex ids); tri_cell: out their cells.

    Returns:
        The number of triangles, or -1 (a loop inside one cell), -2 (a boundary walk that does not close),
        -3 (a part that ear clipping cannot triangulate).
    """
    nv = V.shape[0] - 1
    ns = sa.shape[0]
    chain_at = np.empty(ns + 1, dtype=np.int64)  # chain k's vertices: cverts[chain_at[k] : chain_at[k + 1]]
    cverts = np.empty(2 * ns + 1, dtype=np.int64)
    pos_s = np.empty(ns)
    pos_e = np.empty(ns)
    left = np.empty(ns, dtype=np.bool_)
    poly = np.empty(6 * ns + 8, dtype=np.int64)
    ids = np.empty(6 * ns + 8, dtype=np.int64)
    pts = np.empty((6 * ns + 8, 2))
    local = np.empty((6 * ns + 8, 3), dtype=np.int64)
    cu = np.empty(4, dtype=np.int64)
    cv = np.empty(4, dtype=np.int64)
    cd = np.empty(4)
    t = 0
    for g in range(group.shape[0] - 1):
        g0, g1 = group[g], group[g + 1]
        if g1 == g0:
            continue
        c = cell[order[g0]]
        i, j = c // nv, c % nv
        x0, x1, y0, y1 = U[i], U[i + 1], V[j], V[j + 1]
        # chains: runs of consecutive segments in this cell, in the order of their first segments
        nch = 0
        nvx = 0
        for m in range(g0, g1):
            s = order[m]
            if cell[seg_prev[s]] == c:
                continue
            chain_at[nch] = nvx
            r = s
            cverts[nvx] = sa[r]
            nvx += 1
            while cell[seg_next[r]] == c and seg_next[r] != s:
                r = seg_next[r]
                cverts[nvx] = sa[r]
                nvx += 1
            cverts[nvx] = sb[r]
            nvx += 1
            nch += 1
        if nch == 0:
            return -1
        chain_at[nch] = nvx
        for k in range(nch):
            a, b = cverts[chain_at[k]], cverts[chain_at[k + 1] - 1]
            pos_s[k] = _perimeter(uv[a, 0], uv[a, 1], x0, x1, y0, y1)
            pos_e[k] = _perimeter(uv[b, 0], uv[b, 1], x0, x1, y0, y1)
            left[k] = True
        cu[0], cv[0], cu[1], cv[1], cu[2], cv[2], cu[3], cv[3] = i, j, i + 1, j, i + 1, j + 1, i, j + 1
        remaining = nch
        while remaining > 0:
            k0 = 0
            while not left[k0]:
                k0 += 1
            n = 0
            k = k0
            closed = False
            for _ in range(nch + 1):
                if left[k]:
                    left[k] = False
                    remaining -= 1
                for q in range(chain_at[k], chain_at[k + 1] - 1):
                    poly[n] = cverts[q]
                    n += 1
                pe = pos_e[k]
                # the next chain start counterclockwise from pe (0 distance allowed; ties: the lowest chain)
                gap = np.inf
                nxt = -1
                for m in range(nch):
                    if left[m] or m == k0:
                        dm = _mod4(pos_s[m] - pe)
                        if dm < gap:
                            gap, nxt = dm, m
                poly[n] = cverts[chain_at[k + 1] - 1]
                n += 1
                # the corners strictly between, counterclockwise
                for q in range(4):
                    cd[q] = _mod4(float(q) - pe)
                for _q in range(4):
                    best = -1
                    for q in range(4):
                        if cd[q] >= 0.0 and (best < 0 or cd[q] < cd[best]):
                            best = q
                    if best < 0:
                        break
                    if 0.0 < cd[best] < gap:
                        poly[n] = cu[best] * (nv + 1) + cv[best]
                        n += 1
                    cd[best] = -1.0
                if nxt == k0:
                    closed = True
                    break
                k = nxt
            if not closed:
                return -2
            # drop the repeated start of the next chain (it is the appended end when they touch)
            m = 0
            if n > 1:
                for q in range(n):
                    if poly[q] != poly[q - 1 if q > 0 else n - 1]:
                        ids[m] = poly[q]
                        m += 1
            else:
                for q in range(n):
                    ids[m] = poly[q]
                    m += 1
            if m < 3:
                continue
            for q in range(m):
                pts[q, 0] = uv[ids[q], 0]
                pts[q, 1] = uv[ids[q], 1]
            got = ear_clip(pts[:m], local)
            if got < 0:
                return -3
            for q in range(got):
                tris[t, 0] = ids[local[q, 0]]
                tris[t, 1] = ids[local[q, 1]]
                tris[t, 2] = ids[local[q, 2]]
                tri_cell[t] = c
                t += 1
    return t


@_MESH
def loop_crossings(
    seg: np.ndarray,
    seg_at: np.ndarray,
    breaks: np.ndarray,
    brk_at: np.ndarray,
    fr: np.ndarray,
    uv: np.ndarray,
    fr_at: np.ndarray,
    region: np.ndarray,
    lines: np.ndarray,
    line_at: np.ndarray,
    steps: int,
    gap: float,
    out: np.ndarray,
    out_at: np.ndarray,
    kept: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Every curve's crossings with its region's grid lines strictly between consecutive samples
    (``trimmed._crossings`` per curve is the reference: the same brackets, the same bisection).

    Curve m has the segments ``seg[seg_at[m]:seg_at[m+1]]`` with breaks ``breaks[brk_at[m]:brk_at[m+1]]``,
    the sample fractions ``fr[fr_at[m]:fr_at[m+1]]`` and their points ``uv`` (same rows); its region r =
    ``region[m]`` has the lines along u ``lines[line_at[2r]:line_at[2r+1]]`` and along v
    ``lines[line_at[2r+1]:line_at[2r+2]]``. With ``out_at`` (M+1,) zero, only the counts of brackets are
    written to ``kept`` (an upper bound per curve); otherwise curve m's crossings farther than ``gap`` from
    every sample go to ``out[out_at[m]:]`` (axis u first, then v, in sample order), their number to ``kept[m]``.
    """
    d = seg.shape[1] - 1
    cb = np.empty(d + 1)
    cb[0] = 1.0
    for i in range(1, d + 1):
        cb[i] = cb[i - 1] * (d - i + 1) / i
    count_only = out_at[out_at.shape[0] - 1] == 0
    for m in range(fr_at.shape[0] - 1):
        f0, f1 = fr_at[m], fr_at[m + 1]
        sg = seg[seg_at[m] : seg_at[m + 1]]
        bk = breaks[brk_at[m] : brk_at[m + 1]]
        r = region[m]
        n = 0
        for k in range(2):
            ln = lines[line_at[2 * r + k] : line_at[2 * r + k + 1]]
            for q in range(f0, f1 - 1):
                x0, x1 = uv[q, k], uv[q + 1, k]
                lo, hi = min(x0, x1), max(x0, x1)
                ia = np.searchsorted(ln, lo, side="right")
                ib = np.searchsorted(ln, hi, side="left")
                for li in range(ia, ib):
                    if count_only:
                        n += 1
                        continue
                    a, b = fr[q], fr[q + 1]
                    sa = _curve_coord(sg, bk, a, k, cb) - ln[li] > 0.0
                    for _ in range(steps):
                        mid = 0.5 * (a + b)
                        if (_curve_coord(sg, bk, mid, k, cb) - ln[li] > 0.0) == sa:
                            a = mid
                        else:
                            b = mid
                    x = 0.5 * (a + b)
                    # dropped when within the gap of a sample (its neighbours in the sorted fractions)
                    at = np.searchsorted(fr[f0:f1], x)
                    at = min(max(at, 1), f1 - f0 - 1)
                    if min(abs(x - fr[f0 + at - 1]), abs(fr[f0 + at] - x)) <= gap:
                        continue
                    out[out_at[m] + n] = x
                    n += 1
        kept[m] = n


@_MESH
def curves_points(
    seg: np.ndarray, seg_at: np.ndarray, breaks: np.ndarray, brk_at: np.ndarray, fr: np.ndarray, fr_at: np.ndarray,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Points of several curves at fractions of their domains: curve m (segments ``seg[seg_at[m]:seg_at[m+1]]``,
    breaks ``breaks[brk_at[m]:brk_at[m+1]]``) at ``fr[fr_at[m]:fr_at[m+1]]`` -> the same rows of out (n, 2).

    The segment of f is the last whose break is <= f (clamped), its parameter (f - b_k) / (b_(k+1) - b_k)
    clamped to [0, 1]; the evaluation is ``curve_points``'."""
    d = seg.shape[1] - 1
    cb = np.empty(d + 1)
    cb[0] = 1.0
    for i in range(1, d + 1):
        cb[i] = cb[i - 1] * (d - i + 1) / i
    lo, hi = np.empty(d + 1), np.empty(d + 1)
    for m in range(fr_at.shape[0] - 1):
        bk = breaks[brk_at[m] : brk_at[m + 1]]
        ns = seg_at[m + 1] - seg_at[m]
        for q in range(fr_at[m], fr_at[m + 1]):
            f = fr[q]
            k = min(max(np.searchsorted(bk, f, side="right") - 1, 0), ns - 1)
            x = (f - bk[k]) / (bk[k + 1] - bk[k])
            x = min(max(x, 0.0), 1.0)
            y = 1.0 - x
            lo[0] = 1.0
            hi[d] = 1.0
            for i in range(1, d + 1):
                lo[i] = lo[i - 1] * x
                hi[d - i] = hi[d - i + 1] * y
            a = b = w = 0.0
            g = seg_at[m] + k
            for i in range(d + 1):
                bi = cb[i] * lo[i] * hi[i]
                a += bi * seg[g, i, 0]
                b += bi * seg[g, i, 1]
                w += bi * seg[g, i, 2]
            out[q, 0] = a / w
            out[q, 1] = b / w
