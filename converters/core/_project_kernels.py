"""The compiled kernels of the global closest-point search (``converters.ops.project``): rational Bézier
evaluation with second derivatives, projected Newton on ½|S - p|², and the per-point branch and bound over
the cell hierarchy.

Compiled once per machine and cached as the evaluation kernels are (``converters.core._kernels``: ``cache=True``
unless ``SURFBRIDGE_KERNEL_CACHE=0``), GIL released, IEEE arithmetic. ``warm()`` compiles or loads them.

Layout of the arguments (all C-contiguous float64, indices int64):

* pieces: ``nets`` (P, pmax+1, qmax+1, 4) the homogeneous Bézier nets (padded), ``degs`` (P, 2),
  ``pdom`` (P, 4) each piece's rectangle (s0, s1, t0, t1) in its patch's parameters, ``box`` (P, 4) the
  domain of the piece's patch (the Newton clamp), ``ppatch`` (P,) the patch of each piece;
* levels: ``lo``, ``hi``, ``sample`` (sum of cells, 3) concatenated over the levels, ``off`` (levels + 1,)
  the first cell of each level, ``ns`` (levels,) cells per piece side; a cell is (piece, a, b) at
  ``off[l] + piece n² + a n + b``;
* leaves (the last level): ``leaf_st`` (L, 2) the centre's parameters, ``leaf_rect`` (L, 4).
"""

from __future__ import annotations

import os

import numpy as np
from numba import njit

__all__ = ["bezier_eval", "newton", "search", "warm"]

_CACHE = os.environ.get("SURFBRIDGE_KERNEL_CACHE") != "0"
_JIT = njit(cache=_CACHE, nogil=True, fastmath=False)
_FORCE = njit(cache=_CACHE, nogil=True, fastmath=False, forceinline=True)


@_FORCE
def _bernstein(p: int, x: float, out: np.ndarray, tri: np.ndarray) -> None:  # pragma: no cover - compiled
    """``out[k, i]`` = k-th derivative (k <= 2) of B_i^p at x; ``tri`` (p+1,) scratch."""
    _lower(p, x, tri)
    for i in range(p + 1):
        out[0, i] = tri[i]
        out[1, i] = 0.0
        out[2, i] = 0.0
    if p >= 1:
        _lower(p - 1, x, tri)
        for i in range(p + 1):
            a = tri[i - 1] if i >= 1 else 0.0
            b = tri[i] if i <= p - 1 else 0.0
            out[1, i] = p * (a - b)
    if p >= 2:
        _lower(p - 2, x, tri)
        for i in range(p + 1):
            a = tri[i - 2] if i >= 2 else 0.0
            b = tri[i - 1] if 1 <= i <= p - 1 else 0.0
            c = tri[i] if i <= p - 2 else 0.0
            out[2, i] = p * (p - 1) * (a - 2.0 * b + c)


@_FORCE
def _lower(d: int, x: float, tri: np.ndarray) -> None:  # pragma: no cover - compiled
    """``tri[:d+1]`` = B_i^d(x)."""
    y = 1.0 - x
    tri[0] = 1.0
    for e in range(1, d + 1):
        saved = 0.0
        for i in range(e):
            t = tri[i]
            tri[i] = saved + y * t
            saved = x * t
        tri[e] = saved


@_FORCE
def bezier_eval(
    nets: np.ndarray,
    degs: np.ndarray,
    pdom: np.ndarray,
    k: int,
    s: float,
    t: float,
    bu: np.ndarray,
    bv: np.ndarray,
    tri: np.ndarray,
    acc: np.ndarray,
    out: np.ndarray,
    nder: int,
) -> None:  # pragma: no cover - compiled
    """Piece ``k`` at (s, t) of its patch's parameters: ``out`` (6, 3) = S, Su, Sv, Suu, Suv, Svv (the first
    ``1 + 2 nder (nder + 1) / 2`` rows filled: nder 0 or 2). ``acc`` (6, 4) scratch."""
    p, q = degs[k, 0], degs[k, 1]
    s0, s1, t0, t1 = pdom[k, 0], pdom[k, 1], pdom[k, 2], pdom[k, 3]
    hs, ht = 1.0 / (s1 - s0), 1.0 / (t1 - t0)
    x = (s - s0) * hs
    y = (t - t0) * ht
    _bernstein(p, x, bu, tri)
    _bernstein(q, y, bv, tri)
    for r in range(6):
        for c in range(4):
            acc[r, c] = 0.0
    if nder == 0:
        for i in range(p + 1):
            for c in range(4):
                row = 0.0
                for j in range(q + 1):
                    row += bv[0, j] * nets[k, i, j, c]
                acc[0, c] += bu[0, i] * row
        w = acc[0, 3]
        for c in range(3):
            out[0, c] = acc[0, c] / w
        return
    for i in range(p + 1):
        for c in range(4):
            r0 = 0.0
            r1 = 0.0
            r2 = 0.0
            for j in range(q + 1):
                h = nets[k, i, j, c]
                r0 += bv[0, j] * h
                r1 += bv[1, j] * h
                r2 += bv[2, j] * h
            acc[0, c] += bu[0, i] * r0
            acc[1, c] += bu[1, i] * r0
            acc[2, c] += bu[0, i] * r1
            acc[3, c] += bu[2, i] * r0
            acc[4, c] += bu[1, i] * r1
            acc[5, c] += bu[0, i] * r2
    for c in range(4):
        acc[1, c] *= hs
        acc[2, c] *= ht
        acc[3, c] *= hs * hs
        acc[4, c] *= hs * ht
        acc[5, c] *= ht * ht
    w, wu, wv, wuu, wuv, wvv = acc[0, 3], acc[1, 3], acc[2, 3], acc[3, 3], acc[4, 3], acc[5, 3]
    for c in range(3):
        s_ = acc[0, c] / w
        su = (acc[1, c] - wu * s_) / w
        sv = (acc[2, c] - wv * s_) / w
        out[0, c] = s_
        out[1, c] = su
        out[2, c] = sv
        out[3, c] = (acc[3, c] - 2.0 * wu * su - wuu * s_) / w
        out[4, c] = (acc[4, c] - wu * sv - wv * su - wuv * s_) / w
        out[5, c] = (acc[5, c] - 2.0 * wv * sv - wvv * s_) / w


@_FORCE
def _piece_of(
    pdom: np.ndarray, ppatch: np.ndarray, first: np.ndarray, grid: np.ndarray, patch: int, s: float, t: float
) -> int:  # pragma: no cover
    """The piece of ``patch`` whose rectangle holds (s, t) (pieces of a patch are a grid ``grid[patch]``
    = (rows, cols) from piece ``first[patch]``, row-major in s then t)."""
    rows, cols = grid[patch, 0], grid[patch, 1]
    k0 = first[patch]
    a = 0
    while a < rows - 1 and s > pdom[k0 + a * cols, 1]:
        a += 1
    b = 0
    while b < cols - 1 and t > pdom[k0 + a * cols + b, 3]:
        b += 1
    return k0 + a * cols + b


@_JIT
def newton(
    nets: np.ndarray,
    degs: np.ndarray,
    pdom: np.ndarray,
    ppatch: np.ndarray,
    first: np.ndarray,
    grid: np.ndarray,
    px: float,
    py: float,
    pz: float,
    patch: int,
    s: float,
    t: float,
    b0: float,
    b1: float,
    b2: float,
    b3: float,
    steps: int,
    backtrack: int,
    res: np.ndarray,
    bu: np.ndarray,
    bv: np.ndarray,
    tri: np.ndarray,
    acc: np.ndarray,
    ev: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Projected Newton on ½|S - p|² from (s, t) of ``patch`` within the box (b0, b1, t: b2, b3); ``res`` (6,)
    = (s, t, distance, foot x, y, z) of the best point met (never above the start's)."""
    s = min(max(s, b0), b1)
    t = min(max(t, b2), b3)
    k = _piece_of(pdom, ppatch, first, grid, patch, s, t)
    bezier_eval(nets, degs, pdom, k, s, t, bu, bv, tri, acc, ev, 2)
    dx, dy, dz = ev[0, 0] - px, ev[0, 1] - py, ev[0, 2] - pz
    dist = np.sqrt(dx * dx + dy * dy + dz * dz)
    res[0], res[1], res[2], res[3], res[4], res[5] = s, t, dist, ev[0, 0], ev[0, 1], ev[0, 2]
    for _ in range(steps):
        sux, suy, suz = ev[1, 0], ev[1, 1], ev[1, 2]
        svx, svy, svz = ev[2, 0], ev[2, 1], ev[2, 2]
        gu = dx * sux + dy * suy + dz * suz
        gv = dx * svx + dy * svy + dz * svz
        e = sux * sux + suy * suy + suz * suz
        f = sux * svx + suy * svy + suz * svz
        g = svx * svx + svy * svy + svz * svz
        huu = e + dx * ev[3, 0] + dy * ev[3, 1] + dz * ev[3, 2]
        huv = f + dx * ev[4, 0] + dy * ev[4, 1] + dz * ev[4, 2]
        hvv = g + dx * ev[5, 0] + dy * ev[5, 1] + dz * ev[5, 2]
        at_u = (s <= b0 and gu > 0.0) or (s >= b1 and gu < 0.0)
        at_v = (t <= b2 and gv > 0.0) or (t >= b3 and gv < 0.0)
        if at_u or at_v:  # a coordinate held at its bound: Newton in the other alone (its own curvature)
            du = 0.0 if at_u else gu / (huu if huu > 1e-12 * e else max(e, 1e-300))
            dv = 0.0 if at_v else gv / (hvv if hvv > 1e-12 * g else max(g, 1e-300))
        else:  # Newton, Gauss-Newton where the Hessian is not positive definite
            det = huu * hvv - huv * huv
            if det <= 1e-12 * max(e * g, 1e-300) or huu <= 0.0 or hvv <= 0.0:
                huu, huv, hvv = e, f, g
            det = max(huu * hvv - huv * huv, 1e-300)
            du = (hvv * gu - huv * gv) / det
            dv = (huu * gv - huv * gu) / det
        ns = min(max(s - du, b0), b1)
        nt = min(max(t - dv, b2), b3)
        gs = min(max(s - gu / max(e, 1e-300), b0), b1)
        gt = min(max(t - gv / max(g, 1e-300), b2), b3)
        tiny = 1e-15 * max(1.0, abs(s), abs(t))
        if max(abs(ns - s), abs(nt - t)) <= tiny and max(abs(gs - s), abs(gt - t)) <= tiny:
            break  # converged: neither step moves the parameters beyond rounding
        # converged: the decrease of ½|S - p|² the Newton model predicts is below the rounding of the distance
        scale = abs(px) + abs(py) + abs(pz) + abs(res[3]) + abs(res[4]) + abs(res[5])
        pred = 0.5 * (gu * (s - ns) + gv * (t - nt))
        if 0.0 <= pred <= 1e-15 * dist * scale:
            # the last Newton step (quadratic: its error is below rounding) is taken when the distance it
            # reaches is the same within rounding; the line search cannot see its decrease
            k = _piece_of(pdom, ppatch, first, grid, patch, ns, nt)
            bezier_eval(nets, degs, pdom, k, ns, nt, bu, bv, tri, acc, ev, 0)
            ex, ey, ez = ev[0, 0] - px, ev[0, 1] - py, ev[0, 2] - pz
            d = np.sqrt(ex * ex + ey * ey + ez * ez)
            if d <= dist + 4e-16 * scale:
                res[0], res[1], res[2], res[3], res[4], res[5] = ns, nt, d, ev[0, 0], ev[0, 1], ev[0, 2]
            break
        accepted = False
        for trial in range(2 * backtrack):
            if trial == backtrack:
                ns, nt = gs, gt
            elif max(abs(ns - s), abs(nt - t)) <= tiny:
                continue  # this direction has shrunk to nothing: try the other one, or stop
            k = _piece_of(pdom, ppatch, first, grid, patch, ns, nt)
            bezier_eval(nets, degs, pdom, k, ns, nt, bu, bv, tri, acc, ev, 0)
            ex, ey, ez = ev[0, 0] - px, ev[0, 1] - py, ev[0, 2] - pz
            d = np.sqrt(ex * ex + ey * ey + ez * ez)
            if d < dist:
                accepted = True
                break
            ns, nt = 0.5 * (ns + s), 0.5 * (nt + t)
        if not accepted:
            break
        moved = max(abs(ns - s), abs(nt - t))
        s, t, dist = ns, nt, d
        res[0], res[1], res[2], res[3], res[4], res[5] = s, t, dist, ev[0, 0], ev[0, 1], ev[0, 2]
        if moved <= 1e-15 * max(1.0, abs(s), abs(t)):
            break
        bezier_eval(nets, degs, pdom, k, s, t, bu, bv, tri, acc, ev, 2)
        dx, dy, dz = ev[0, 0] - px, ev[0, 1] - py, ev[0, 2] - pz


@_FORCE
def _box_dist(lo: np.ndarray, hi: np.ndarray, c: int, px: float, py: float, pz: float) -> float:  # pragma: no cover
    gx = max(lo[c, 0] - px, px - hi[c, 0], 0.0)
    gy = max(lo[c, 1] - py, py - hi[c, 1], 0.0)
    gz = max(lo[c, 2] - pz, pz - hi[c, 2], 0.0)
    return np.sqrt(gx * gx + gy * gy + gz * gz)


@_FORCE
def _pt_dist(a: np.ndarray, c: int, px: float, py: float, pz: float) -> float:  # pragma: no cover
    dx, dy, dz = a[c, 0] - px, a[c, 1] - py, a[c, 2] - pz
    return np.sqrt(dx * dx + dy * dy + dz * dz)


@_FORCE
def _frame_dist(
    nets: np.ndarray, c: int, px: float, py: float, pz: float, fx: float, fy: float, fz: float, d: float
) -> float:  # pragma: no cover - compiled
    """|p - box| for the box of leaf ``c``'s net in the orthonormal frame whose first axis is (p - f) / d (the
    normal of the best foot f so far): a lower bound of the distance to the leaf, tight beside that foot."""
    nx, ny, nz = (px - fx) / d, (py - fy) / d, (pz - fz) / d
    if abs(nx) < 0.6:  # e1: the normal crossed with the coordinate axis it is farthest from
        ax, ay, az = 0.0, nz, -ny
    elif abs(ny) < 0.6:
        ax, ay, az = -nz, 0.0, nx
    else:
        ax, ay, az = ny, -nx, 0.0
    na = np.sqrt(ax * ax + ay * ay + az * az)
    ax, ay, az = ax / na, ay / na, az / na
    bx, by, bz = ny * az - nz * ay, nz * ax - nx * az, nx * ay - ny * ax
    lo0, lo1, lo2 = np.inf, np.inf, np.inf
    hi0, hi1, hi2 = -np.inf, -np.inf, -np.inf
    for i in range(nets.shape[1]):
        qx, qy, qz = nets[c, i, 0] - px, nets[c, i, 1] - py, nets[c, i, 2] - pz
        a = qx * nx + qy * ny + qz * nz
        b = qx * ax + qy * ay + qz * az
        e = qx * bx + qy * by + qz * bz
        lo0, hi0 = min(lo0, a), max(hi0, a)
        lo1, hi1 = min(lo1, b), max(hi1, b)
        lo2, hi2 = min(lo2, e), max(hi2, e)
    g0 = max(lo0, -hi0, 0.0)
    g1 = max(lo1, -hi1, 0.0)
    g2 = max(lo2, -hi2, 0.0)
    return np.sqrt(g0 * g0 + g1 * g1 + g2 * g2)


@_FORCE
def _square_bound(
    nets: np.ndarray, c: int, p: int, q: int, px: float, py: float, pz: float, num: np.ndarray, den: np.ndarray,
    d: np.ndarray,
) -> float:  # pragma: no cover - compiled
    """A lower bound of |S - p|² over leaf ``c`` (``nets[c]``: (p+1)(q+1) rows of x, y, z, weight): with X the
    homogeneous numerator and W the weight, |S - p|² = N / W² where N = |X - pW|² and W² are Bézier polynomials
    of degree (2p, 2q) whose coefficients are sums of products of the net's (the binomial normalisation is
    common to both and cancels); W² > 0 has positive coefficients, so N / W² is a weighted mean of the
    coefficients' ratios and their minimum bounds it from below. Exact where N is a multiple of W² (the centre
    of a sphere: every ratio is R²), convergent as h² under subdivision. Each coefficient is lowered by its
    rounding bound. ``num``, ``den`` (2p+1, 2q+1) and ``d`` ((p+1)(q+1), 4) scratch."""
    m = (p + 1) * (q + 1)
    for r in range(m):
        w = nets[c, r, 3]
        d[r, 0] = w * (nets[c, r, 0] - px)
        d[r, 1] = w * (nets[c, r, 1] - py)
        d[r, 2] = w * (nets[c, r, 2] - pz)
        d[r, 3] = w
    for k in range(2 * p + 1):
        for l in range(2 * q + 1):
            num[k, l] = 0.0
            den[k, l] = 0.0
    for i in range(p + 1):
        for i2 in range(p + 1):
            fi = _BINOM[p, i] * _BINOM[p, i2]
            for j in range(q + 1):
                a = i * (q + 1) + j
                for j2 in range(q + 1):
                    b = i2 * (q + 1) + j2
                    f = fi * _BINOM[q, j] * _BINOM[q, j2]
                    num[i + i2, j + j2] += f * (d[a, 0] * d[b, 0] + d[a, 1] * d[b, 1] + d[a, 2] * d[b, 2])
                    den[i + i2, j + j2] += f * d[a, 3] * d[b, 3]
    # rounding: a coefficient sums C(2p, k) C(2q, l) (Vandermonde) weighted products of terms at most the
    # largest |d|² each, each product and sum rounded (at most 2m + 4 roundings of 2^-53 on a path)
    big = 0.0
    for r in range(m):
        big = max(big, d[r, 0] * d[r, 0] + d[r, 1] * d[r, 1] + d[r, 2] * d[r, 2])
    err = (2 * m + 4) * 1.2e-16 * big
    out = np.inf
    for k in range(2 * p + 1):
        for l in range(2 * q + 1):
            if den[k, l] <= 0.0:
                return 0.0  # not a positive weight function: no bound
            out = min(out, (num[k, l] - err * _BINOM[2 * p, k] * _BINOM[2 * q, l]) / den[k, l])
    return max(out, 0.0)


#: binomial coefficients up to degree 63 (the squared distance of a leaf of degree up to 31).
_BINOM = np.zeros((64, 64))
for _n in range(64):
    _BINOM[_n, 0] = 1.0
    for _k in range(1, _n + 1):
        _BINOM[_n, _k] = _BINOM[_n - 1, _k - 1] + (_BINOM[_n - 1, _k] if _k < _n else 0.0)


@_JIT
def search(
    nets: np.ndarray,
    degs: np.ndarray,
    pdom: np.ndarray,
    box: np.ndarray,
    ppatch: np.ndarray,
    first: np.ndarray,
    grid: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    sample: np.ndarray,
    off: np.ndarray,
    ns: np.ndarray,
    leaf_st: np.ndarray,
    leaf_rect: np.ndarray,
    leaf_nets: np.ndarray,
    top_nets: np.ndarray,
    top_st: np.ndarray,
    pts: np.ndarray,
    order: np.ndarray,
    slack: float,
    tolerance: float,
    starts: int,
    steps: int,
    backtrack: int,
    out_patch: np.ndarray,
    out: np.ndarray,
    stats: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """For each point ``pts[order[i]]``: the global closest point, ``out`` (k, 6) = (s, t, distance, foot) in
    the patch ``out_patch`` (k,). ``stats`` (4,) counts (leaves kept, Newton runs, second-round runs, leaves
    dropped by the squared-distance bound ``_square_bound``).

    Per point: an upper bound from Newton at the previous point's foot (the points come spatially sorted), a
    depth-first branch and bound over the levels (children nearest first; a cell is kept while its box is no
    farther than the best distance known + ``slack``; every visited cell's centre lowers that distance), Newton
    free in the patch from the kept leaves that are discrete local minima of the centre distance (nearest
    first, at most ``starts``), then Newton clamped to each kept leaf whose box is nearer than the best by
    more than ``tolerance`` (relative) + ``slack`` and whose rotated box (``_frame_dist``) and squared-distance
    bound (``_square_bound``) are too (starting at the leaf point nearest the best foot when they share a
    patch), and a final free Newton from the best."""
    nlev = ns.shape[0]
    leaf_n = ns[nlev - 1]
    leaf_off = off[nlev - 1]
    nleaf = leaf_st.shape[0]
    pmax = nets.shape[1]
    bu = np.empty((3, pmax))
    bv = np.empty((3, nets.shape[2]))
    tri = np.empty(max(pmax, nets.shape[2]) + 1)
    acc = np.empty((6, 4))
    ev = np.empty((6, 3))
    res = np.empty(6)
    stack_l = np.empty(4 * nlev * 4 + off[1] + 8, dtype=np.int64)
    stack_c = np.empty(stack_l.shape[0], dtype=np.int64)
    kept = np.empty(nleaf, dtype=np.int64)
    kept_lb = np.empty(nleaf)
    kept_d = np.empty(nleaf)
    cand = np.empty(nleaf, dtype=np.int64)
    child_lb = np.empty(4)
    child_c = np.empty(4, dtype=np.int64)
    sq_num = np.empty((2 * nets.shape[1] - 1, 2 * nets.shape[2] - 1))
    sq_den = np.empty_like(sq_num)
    sq_d = np.empty((nets.shape[1] * nets.shape[2], 4))
    have_prev = False
    prev_patch, prev_s, prev_t = 0, 0.0, 0.0
    ntop = off[1]
    for oi in range(order.shape[0]):
        i = order[oi]
        px, py, pz = pts[i, 0], pts[i, 1], pts[i, 2]
        free = True  # the best foot was found by a Newton free in its patch
        bd = np.inf  # the best foot found by Newton, and ``ub`` the best distance known (feet and centres)
        bpatch, bs, bt = 0, 0.0, 0.0
        bfx, bfy, bfz = 0.0, 0.0, 0.0
        if have_prev:
            newton(
                nets,
                degs,
                pdom,
                ppatch,
                first,
                grid,
                px,
                py,
                pz,
                prev_patch,
                prev_s,
                prev_t,
                box[prev_patch, 0],
                box[prev_patch, 1],
                box[prev_patch, 2],
                box[prev_patch, 3],
                steps,
                backtrack,
                res,
                bu,
                bv,
                tri,
                acc,
                ev,
            )
            stats[1] += 1
            bd, bpatch, bs, bt, bfx, bfy, bfz = res[2], prev_patch, res[0], res[1], res[3], res[4], res[5]
        ub = bd
        # top level: every cell's centre bounds the minimum from above
        if not have_prev:  # no foot yet: every top centre first (with a foot, only the kept cells' centres)
            for c in range(ntop):
                ub = min(ub, _pt_dist(sample, c, px, py, pz))
        nk = 0
        sp = 0
        for c in range(ntop - 1, -1, -1):
            if _box_dist(lo, hi, c, px, py, pz) <= ub + slack:
                if have_prev:
                    ub = min(ub, _pt_dist(sample, c, px, py, pz))
                stack_l[sp] = 0
                stack_c[sp] = c
                sp += 1
        # most top cells not pruned by their boxes (a focal point, a point far away): by the squared-distance
        # bound too; the best top centre then gets a Newton start of its own, below
        pruned_top = False
        if 2 * sp > ntop and top_nets.shape[0] > 0 and ub > slack:
            thr = ub * (1.0 - tolerance) - slack
            kept_sp = 0
            for r in range(sp):
                c = stack_c[r]
                piece = c // (ns[0] * ns[0])
                dp, dq = degs[piece, 0], degs[piece, 1]
                if thr > 0.0 and dp <= 31 and dq <= 31:
                    if _square_bound(top_nets, c, dp, dq, px, py, pz, sq_num, sq_den, sq_d) >= thr * thr:
                        pruned_top = True
                        continue
                stack_c[kept_sp] = c
                stack_l[kept_sp] = 0
                kept_sp += 1
            sp = kept_sp
        while sp > 0:
            sp -= 1
            lev, c = stack_l[sp], stack_c[sp]
            g = off[lev] + c
            lb = _box_dist(lo, hi, g, px, py, pz)
            if lb > ub + slack:
                continue
            if lev == nlev - 1:
                kept[nk] = c
                kept_lb[nk] = lb
                kept_d[nk] = _pt_dist(sample, g, px, py, pz)
                nk += 1
                continue
            n = ns[lev]
            piece = c // (n * n)
            rest = c - piece * n * n
            a, b = rest // n, rest - (rest // n) * n
            m = 2 * n
            for ci in range(4):
                cc = piece * m * m + (2 * a + ci // 2) * m + (2 * b + ci % 2)
                gg = off[lev + 1] + cc
                child_c[ci] = cc
                child_lb[ci] = _box_dist(lo, hi, gg, px, py, pz)
                ub = min(ub, _pt_dist(sample, gg, px, py, pz))
            for _ in range(4):  # the kept children pushed farthest first (the nearest is popped first)
                j = -1
                for ci in range(4):
                    if child_c[ci] >= 0 and (j < 0 or child_lb[ci] > child_lb[j]):
                        j = ci
                if child_lb[j] <= ub + slack:
                    stack_l[sp] = lev + 1
                    stack_c[sp] = child_c[j]
                    sp += 1
                child_c[j] = -1
        stats[0] += nk
        # first round (unless the previous point's foot led below every kept leaf's centre): free Newton from
        # the kept leaves that are discrete local minima of the centre distance
        nearest = np.inf
        for r in range(nk):
            nearest = min(nearest, kept_d[r])
        nc = 0
        for r in range(nk):
            if kept_lb[r] > ub + slack or bd <= nearest:
                continue
            c = kept[r]
            piece = c // (leaf_n * leaf_n)
            rest = c - piece * leaf_n * leaf_n
            a, b = rest // leaf_n, rest - (rest // leaf_n) * leaf_n
            ok = True
            for da in range(-1, 2):
                for db in range(-1, 2):
                    na, nb = a + da, b + db
                    if (da == 0 and db == 0) or na < 0 or na >= leaf_n or nb < 0 or nb >= leaf_n:
                        continue
                    nbr = leaf_off + piece * leaf_n * leaf_n + na * leaf_n + nb
                    if _pt_dist(sample, nbr, px, py, pz) < kept_d[r]:
                        ok = False
            if ok:
                cand[nc] = r
                nc += 1
        for sidx in range(min(starts, nc)):  # nearest centre first
            j = sidx
            for r in range(sidx + 1, nc):
                if kept_d[cand[r]] < kept_d[cand[j]]:
                    j = r
            cand[sidx], cand[j] = cand[j], cand[sidx]
            c = kept[cand[sidx]]
            pk = ppatch[c // (leaf_n * leaf_n)]
            newton(
                nets,
                degs,
                pdom,
                ppatch,
                first,
                grid,
                px,
                py,
                pz,
                pk,
                leaf_st[c, 0],
                leaf_st[c, 1],
                box[pk, 0],
                box[pk, 1],
                box[pk, 2],
                box[pk, 3],
                steps,
                backtrack,
                res,
                bu,
                bv,
                tri,
                acc,
                ev,
            )
            stats[1] += 1
            if res[2] < bd:
                bd, bpatch, bs, bt, bfx, bfy, bfz = res[2], pk, res[0], res[1], res[3], res[4], res[5]
        if pruned_top:  # the best top centre may lie in a pruned cell: Newton from it, free in its patch
            cbest, dbest = -1, bd
            for c in range(ntop):
                dc = _pt_dist(sample, c, px, py, pz)
                if dc < dbest:
                    cbest, dbest = c, dc
            if cbest >= 0:
                pk = ppatch[cbest // (ns[0] * ns[0])]
                newton(
                    nets, degs, pdom, ppatch, first, grid, px, py, pz, pk, top_st[cbest, 0], top_st[cbest, 1],
                    box[pk, 0], box[pk, 1], box[pk, 2], box[pk, 3], steps, backtrack, res, bu, bv, tri, acc, ev,
                )  # fmt: skip
                stats[1] += 1
                if res[2] < bd:
                    bd, bpatch, bs, bt, bfx, bfy, bfz = res[2], pk, res[0], res[1], res[3], res[4], res[5]
        # second round: every kept leaf whose box is nearer than the best foot by more than the tolerance,
        # nearest box first, Newton clamped to the leaf
        nc = 0
        for r in range(nk):
            if kept_lb[r] < bd * (1.0 - tolerance) - slack:
                cand[nc] = r
                nc += 1
        if nc > 32:  # many leaves (a focal point, a point far away): sorted once, not by selection
            ordered = cand[:nc][np.argsort(kept_lb[cand[:nc]], kind="mergesort")]
            cand[:nc] = ordered
        for sidx in range(nc):
            if nc <= 32:
                j = sidx
                for r in range(sidx + 1, nc):
                    if kept_lb[cand[r]] < kept_lb[cand[j]]:
                        j = r
                cand[sidx], cand[j] = cand[j], cand[sidx]
            r = cand[sidx]
            if kept_lb[r] >= bd * (1.0 - tolerance) - slack:
                break  # sorted: no later leaf can improve either
            c = kept[r]
            if leaf_nets.shape[0] > 0 and bd > slack:
                thr = bd * (1.0 - tolerance) - slack
                if _frame_dist(leaf_nets, c, px, py, pz, bfx, bfy, bfz, bd) >= thr:
                    continue  # the net's box in the frame of the best foot's normal is not nearer
                piece = c // (leaf_n * leaf_n)
                dp, dq = degs[piece, 0], degs[piece, 1]
                if thr > 0.0 and dp <= 31 and dq <= 31:
                    if _square_bound(leaf_nets, c, dp, dq, px, py, pz, sq_num, sq_den, sq_d) >= thr * thr:
                        stats[3] += 1
                        continue  # the Bernstein bound of the squared distance: not nearer either
            pk = ppatch[c // (leaf_n * leaf_n)]
            s0, s1, t0, t1 = leaf_rect[c, 0], leaf_rect[c, 1], leaf_rect[c, 2], leaf_rect[c, 3]
            ss, tt = leaf_st[c, 0], leaf_st[c, 1]
            cs, ct = min(max(bs, s0), s1), min(max(bt, t0), t1)
            if pk == bpatch and abs(cs - bs) <= s1 - s0 and abs(ct - bt) <= t1 - t0:
                # a leaf beside the best foot: from its point nearest that foot, where its part of the basin ends
                ss, tt = cs, ct
            newton(
                nets,
                degs,
                pdom,
                ppatch,
                first,
                grid,
                px,
                py,
                pz,
                pk,
                ss,
                tt,
                s0,
                s1,
                t0,
                t1,
                steps,
                backtrack,
                res,
                bu,
                bv,
                tri,
                acc,
                ev,
            )
            stats[2] += 1
            if res[2] < bd * (1.0 - tolerance):  # another basin: its minimum, free in the patch
                newton(
                    nets,
                    degs,
                    pdom,
                    ppatch,
                    first,
                    grid,
                    px,
                    py,
                    pz,
                    pk,
                    res[0],
                    res[1],
                    box[pk, 0],
                    box[pk, 1],
                    box[pk, 2],
                    box[pk, 3],
                    steps,
                    backtrack,
                    res,
                    bu,
                    bv,
                    tri,
                    acc,
                    ev,
                )
                stats[1] += 1
                if res[2] < bd:
                    free = True
            elif res[2] < bd:
                free = False  # a foot clamped to the leaf: polished below
            if res[2] < bd:
                bd, bpatch, bs, bt, bfx, bfy, bfz = res[2], pk, res[0], res[1], res[3], res[4], res[5]
        # polish: free in the patch from the best, unless it was found free
        if free:
            out_patch[i] = bpatch
            out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4], out[i, 5] = bs, bt, bd, bfx, bfy, bfz
            have_prev = True
            prev_patch, prev_s, prev_t = bpatch, bs, bt
            continue
        newton(
            nets,
            degs,
            pdom,
            ppatch,
            first,
            grid,
            px,
            py,
            pz,
            bpatch,
            bs,
            bt,
            box[bpatch, 0],
            box[bpatch, 1],
            box[bpatch, 2],
            box[bpatch, 3],
            steps,
            backtrack,
            res,
            bu,
            bv,
            tri,
            acc,
            ev,
        )
        if res[2] < bd:
            bd, bs, bt, bfx, bfy, bfz = res[2], res[0], res[1], res[3], res[4], res[5]
        out_patch[i] = bpatch
        out[i, 0], out[i, 1], out[i, 2], out[i, 3], out[i, 4], out[i, 5] = bs, bt, bd, bfx, bfy, bfz
        have_prev = True
        prev_patch, prev_s, prev_t = bpatch, bs, bt


def warm() -> None:
    """Compile (or load from the cache) the kernels on a bilinear square."""
    nets = np.zeros((1, 2, 2, 4))
    for i in range(2):
        for j in range(2):
            nets[0, i, j] = (i, j, 0.0, 1.0)
    degs = np.ones((1, 2), dtype=np.int64)
    dom = np.array([[0.0, 1.0, 0.0, 1.0]])
    zero = np.zeros(1, dtype=np.int64)
    grid = np.ones((1, 2), dtype=np.int64)
    lo = np.array([[0.0, 0.0, 0.0]])
    hi = np.array([[1.0, 1.0, 0.0]])
    sample = np.array([[0.5, 0.5, 0.0]])
    pts = np.array([[0.2, 0.3, 1.0]])
    out = np.empty((1, 6))
    search(
        nets,
        degs,
        dom,
        dom.copy(),
        zero,
        zero.copy(),
        grid,
        lo,
        hi,
        sample,
        np.array([0, 1], dtype=np.int64),
        np.ones(1, dtype=np.int64),
        np.array([[0.5, 0.5]]),
        dom.copy(),
        np.array([[[0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0]]]),
        np.array([[[0.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0], [1.0, 0.0, 0.0, 1.0], [1.0, 1.0, 0.0, 1.0]]]),
        np.array([[0.5, 0.5]]),
        pts,
        zero.copy(),
        1e-12,
        1e-10,
        8,
        16,
        8,
        np.empty(1, dtype=np.int64),
        out,
        np.zeros(4, dtype=np.int64),
    )
