"""Exercise 1 of Ch.9 §2: the pyramid (bivariate) de Casteljau algorithm, and exact operation counts of it
and of the control-curve algorithm.

A tensor Bézier net P (m+1)×(n+1) is reduced at (u, v) by the operator form
``S = [(1-u)I + uE1]^m [(1-v)I + vE2]^n P_00`` (Ch.9 §2(1)) taken one factor of each at a time:

    P^r_ij = (1-u)(1-v) P^{r-1}_ij + u(1-v) P^{r-1}_{i+1,j} + (1-u)v P^{r-1}_{i,j+1} + uv P^{r-1}_{i+1,j+1}

(bilinear interpolation of every 2×2 cell), min(m, n) times, leaving a row of |m - n| + 1 points
that univariate de Casteljau finishes. The control-curve algorithm (``converters.bezier``,
math-spec §1.1) runs de Casteljau on every column along u, then once along v. Both work on any
trailing coordinates: rational nets go in as homogeneous points (w x, w y, w z, w).

Operation counts per evaluation point, for a net of ``dim`` coordinates (``pyramid_counts``,
``control_curve_counts``; tests count the operations the code actually performs):

* pyramid, k = min(m, n), d = |m - n|: B = Σ_{s<k} (m-s)(n-s) = k m n - (m+n) k(k-1)/2 + (k-1)k(2k-1)/6
  bilinear steps (4 products, 3 sums per coordinate, weights (1-u)(1-v), u(1-v), (1-u)v, uv made
  once: 2 subtractions, 4 products) and L = d(d+1)/2 lerps ((1-t) a + t b: 2 products, 1 sum);
* control curve (u first, as the text and ``BezierSurface``): L = (n+1) m(m+1)/2 + n(n+1)/2 lerps,
  plus the m + n subtractions ``1 - t`` that ``bezier.de_casteljau`` forms at each level.

For m = n the pyramid needs ``(2/3) n(n+1)(2n+1)`` products per coordinate against
``n(n+1)(n+2)`` (fewer for n <= 3, equal at n = 4, more beyond; asymptotically 4/3 as many), and
``n(n+1)(2n+1)/2`` sums against ``n(n+1)(n+2)/2``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.bezier import de_casteljau

__all__ = [
    "OpCounts",
    "pyramid_steps",
    "pyramid_de_casteljau",
    "control_curve_de_casteljau",
    "control_curve_steps",
    "pyramid_counts",
    "control_curve_counts",
    "bilinear_step_count",
]

#: evaluation points per chunk (bounds the (k, m+1, n+1, dim) temporaries).
_CHUNK = 16384


@dataclass(frozen=True)
class OpCounts:
    """Arithmetic of one evaluation point.

    Attributes:
        bilinear: bilinear interpolations of a 2×2 cell (pyramid steps).
        lerps: univariate de Casteljau steps ``(1-t) a + t b``.
        multiplications: scalar products (every coordinate counted, weights included).
        additions: scalar sums.
        subtractions: scalar ``1 - t``.
    """

    bilinear: int
    lerps: int
    multiplications: int
    additions: int
    subtractions: int

    @property
    def flops(self) -> int:
        return self.multiplications + self.additions + self.subtractions


def _degrees(m: int, n: int) -> tuple[int, int]:
    for name, d in (("m", m), ("n", n)):
        if isinstance(d, bool) or not isinstance(d, int | np.integer) or int(d) < 1:
            raise ValueError(f"{name} must be an integer >= 1, got {d!r}")
    return int(m), int(n)


def bilinear_step_count(m: int, n: int) -> int:
    """``Σ_{s=0}^{k-1} (m-s)(n-s)`` with k = min(m, n), in closed form (n(n+1)(2n+1)/6 for m = n)."""
    m, n = _degrees(m, n)
    k = min(m, n)
    return k * m * n - (m + n) * k * (k - 1) // 2 + (k - 1) * k * (2 * k - 1) // 6


def pyramid_counts(m: int, n: int, dim: int = 3) -> OpCounts:
    """Exact counts of ``pyramid_de_casteljau`` per point for a degree (m, n) net of ``dim`` coordinates."""
    b = bilinear_step_count(m, n)
    d = abs(int(m) - int(n))
    lerps = d * (d + 1) // 2
    return OpCounts(b, lerps, 4 + dim * (4 * b + 2 * lerps), dim * (3 * b + lerps), 2)


def control_curve_counts(m: int, n: int, dim: int = 3) -> OpCounts:
    """Exact counts of ``control_curve_de_casteljau`` (u first) per point for a degree (m, n) net."""
    m, n = _degrees(m, n)
    lerps = (n + 1) * m * (m + 1) // 2 + n * (n + 1) // 2
    return OpCounts(0, lerps, dim * 2 * lerps, dim * lerps, m + n)


def pyramid_steps(nets: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The pyramid on per-point nets, any dtype (an object array of counting numbers counts the operations).

    Args:
        nets: (k, m+1, n+1, dim) one net per point (a broadcast view is fine).
        u, v: (k,) parameters.

    Returns:
        (k, dim) the points S(u, v).
    """
    k = nets.shape[0]
    uu = u.reshape(k, 1, 1, 1)
    vv = v.reshape(k, 1, 1, 1)
    a, b = 1.0 - uu, 1.0 - vv
    w00, w10, w01, w11 = a * b, uu * b, a * vv, uu * vv
    work = nets
    for _ in range(min(nets.shape[1], nets.shape[2]) - 1):
        work = w00 * work[:, :-1, :-1] + w10 * work[:, 1:, :-1] + w01 * work[:, :-1, 1:] + w11 * work[:, 1:, 1:]
    if work.shape[1] > 1:  # m > n: a column of m - n + 1 points left, finish along u
        line, s, t = work[:, :, 0], a[:, :, 0], uu[:, :, 0]
    else:  # n >= m: a row, finish along v (nothing left when m = n)
        line, s, t = work[:, 0], b[:, 0], vv[:, 0]
    while line.shape[1] > 1:
        line = s * line[:, :-1] + t * line[:, 1:]
    return line[:, 0]  # type: ignore[no-any-return]


def _check(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    h = np.asarray(net, dtype=np.float64)
    if h.ndim != 3 or h.shape[0] < 2 or h.shape[1] < 2:
        raise ValueError(f"net must be (m+1, n+1, dim) with m, n >= 1, got shape {h.shape}")
    uu = np.asarray(u, dtype=np.float64).ravel()
    vv = np.asarray(v, dtype=np.float64).ravel()
    if uu.shape != vv.shape:
        raise ValueError(f"u and v must have the same length, got {uu.size} and {vv.size}")
    return h, uu, vv


def pyramid_de_casteljau(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """S(u, v) of a tensor Bézier net by the pyramid algorithm, vectorized over points.

    Args:
        net: (m+1, n+1, dim) control points, i along u (homogeneous for a rational surface).
        u, v: parameters, same length k.

    Returns:
        (k, dim) points (homogeneous in, homogeneous out).

    Raises:
        ValueError: a net that is not (m+1, n+1, dim) with m, n >= 1, or u, v of different lengths.
    """
    h, uu, vv = _check(net, u, v)
    out = np.empty((uu.size, h.shape[2]))
    for s in range(0, uu.size, _CHUNK):
        a, b = uu[s : s + _CHUNK], vv[s : s + _CHUNK]
        out[s : s + a.size] = pyramid_steps(np.broadcast_to(h, (a.size, *h.shape)), a, b)
    return out


def control_curve_de_casteljau(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """S(u, v) by the control curves: ``bezier.de_casteljau`` on every column along u, then along v.

    The algorithm of ``BezierSurface`` (math-spec §1.1).

    Raises:
        ValueError: as ``pyramid_de_casteljau``.
    """
    h, uu, vv = _check(net, u, v)
    out = np.empty((uu.size, h.shape[2]))
    for s in range(0, uu.size, _CHUNK):
        a, b = uu[s : s + _CHUNK], vv[s : s + _CHUNK]
        out[s : s + a.size] = control_curve_steps(np.broadcast_to(h, (a.size, *h.shape)), a, b)
    return out


def control_curve_steps(nets: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The control-curve algorithm on per-point nets (k, m+1, n+1, dim), any dtype, as ``pyramid_steps``."""
    rows = de_casteljau(nets, u, axis=1)  # (k, n+1, dim): the control curve Q_j(u)
    return de_casteljau(rows, v, axis=1)  # type: ignore[no-any-return]
