"""Exact B-spline operations on homogeneous poles: knot insertion, segment/split, Bézier extraction,
degree elevation.

Every operation works one parameter direction at a time on the flat knot vector and the
homogeneous poles (w x, w y, w z, w), so rational surfaces stay exact (math-spec §0, §3).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from . import limits
from .basis import compress_knots, expand_knots
from .bspline import BSplineSurface
from .errors import InvalidInput

__all__ = [
    "insert_knot_1d",
    "insert_knots",
    "segment",
    "split",
    "extract_bezier",
    "elevate",
    "elevate_1d",
    "clamp",
]

Direction = str  # "u" or "v"


def _axis(direction: Direction) -> int:
    if direction not in ("u", "v"):
        raise InvalidInput('direction must be "u" or "v"', code="bad_direction", field=("direction",))
    return 0 if direction == "u" else 1


def insert_knot_1d(flat: np.ndarray, p: int, h: np.ndarray, x: float, times: int = 1) -> tuple[np.ndarray, np.ndarray]:
    """Insert ``x`` ``times`` times into a flat knot vector (Boehm; Piegl & Tiller A5.1).

    Args:
        flat: flat knot vector.
        p: degree.
        h: homogeneous poles with the control index on axis 0: (n, ..., 4).
        x: knot value, inside [flat[p], flat[n]].
        times: how many copies to add.

    Returns:
        (new flat vector, new poles).
    """
    for _ in range(times):
        n = h.shape[0]
        k = int(np.searchsorted(flat, x, side="right") - 1)
        k = min(max(k, p), n - 1)
        new = np.empty((n + 1,) + h.shape[1:])
        new[: k - p + 1] = h[: k - p + 1]
        new[k + 1 :] = h[k:]
        for i in range(k - p + 1, k + 1):
            den = flat[i + p] - flat[i]
            a = 0.0 if den == 0.0 else (x - flat[i]) / den
            new[i] = a * h[i] + (1.0 - a) * h[i - 1]
        flat = np.insert(flat, k + 1, x)
        h = new
    return flat, h


def _directional(s: BSplineSurface, direction: Direction) -> tuple[int, np.ndarray, np.ndarray, int]:
    axis = _axis(direction)
    s = s.unrolled()
    u_flat, v_flat = s.flat_knots()
    flat = u_flat if axis == 0 else v_flat
    p = s.u_degree if axis == 0 else s.v_degree
    h = np.moveaxis(s.homogeneous(), axis, 0)
    return axis, flat, h, p


def _rebuild(s: BSplineSurface, axis: int, flat: np.ndarray, h: np.ndarray) -> BSplineSurface:
    s = s.unrolled()
    u_flat, v_flat = s.flat_knots()
    hh = np.moveaxis(h, 0, axis)
    if axis == 0:
        return BSplineSurface.from_homogeneous(s.u_degree, s.v_degree, flat, v_flat, hh, s.rational)
    return BSplineSurface.from_homogeneous(s.u_degree, s.v_degree, u_flat, flat, hh, s.rational)


def insert_knots(
    s: BSplineSurface, direction: Direction, knots: Sequence[float], times: Sequence[int] | None = None
) -> BSplineSurface:
    """Insert knots along one direction (knot refinement by repeated Boehm insertion).

    Args:
        s: the surface (periodic directions are unrolled first).
        direction: "u" or "v".
        knots: values inside the domain.
        times: copies of each knot to add (default 1 each); the resulting multiplicity may not
            exceed the degree.

    Raises:
        InvalidInput: a knot outside the domain or a resulting multiplicity above the degree.
    """
    axis, flat, h, p = _directional(s, direction)
    (a, b) = s.domain()[axis]
    times = [1] * len(knots) if times is None else list(times)
    if len(times) != len(knots):
        raise InvalidInput("times must have one entry per knot", code="length_mismatch", field=("times",))
    for i, (x, t) in enumerate(zip(knots, times, strict=True)):
        x = float(x)
        if not np.isfinite(x) or not a < x < b:
            raise InvalidInput(
                f"knot {x!r} must lie strictly inside the domain ({a:g}, {b:g})",
                code="knot_outside_domain",
                field=("knots", i),
            )
        if int(t) < 1:
            raise InvalidInput("times must be >= 1", code="mult_out_of_range", field=("times", i))
        have = int(np.sum(flat == x))
        if have + int(t) > p:
            raise InvalidInput(
                f"inserting {x!r} {t} time(s) gives multiplicity {have + int(t)} > degree {p}",
                code="mult_out_of_range",
                field=("times", i),
            )
        flat, h = insert_knot_1d(flat, p, h, x, int(t))
    return _rebuild(s, axis, flat, h)


def _saturate(flat: np.ndarray, p: int, h: np.ndarray, x: float, target: int) -> tuple[np.ndarray, np.ndarray]:
    have = int(np.sum(flat == x))
    if have < target:
        flat, h = insert_knot_1d(flat, p, h, x, target - have)
    return flat, h


def _snap_to_knot(flat: np.ndarray, x: float) -> float:
    """``x``, or the existing knot it is a rounding error away from (no knots 1e-16 apart)."""
    near = flat[np.abs(flat - x) <= limits.MIN_KNOT_SPACING * float(flat[-1] - flat[0])]
    return float(near[0]) if near.size else x


def _segment_1d(flat: np.ndarray, p: int, h: np.ndarray, a: float, b: float) -> tuple[np.ndarray, np.ndarray]:
    """The part over [a, b] of a 1-D B-spline, clamped at both ends (math-spec §3.3)."""
    a, b = _snap_to_knot(flat, a), _snap_to_knot(flat, b)
    flat, h = _saturate(flat, p, h, a, p)
    flat, h = _saturate(flat, p, h, b, p)
    last_a = int(np.flatnonzero(flat == a)[-1])
    first_b = int(np.flatnonzero(flat == b)[0])
    k = last_a - p + 1  # the last p copies of a sit at k .. k+p-1; pole k-1 is S(a)
    i0, i1 = k - 1, first_b - 1
    new_flat = np.concatenate(([a] * (p + 1), flat[last_a + 1 : first_b], [b] * (p + 1)))
    return new_flat, h[i0 : i1 + 1]


def segment(s: BSplineSurface, u0: float, u1: float, v0: float, v1: float) -> BSplineSurface:
    """The part of ``s`` over [u0, u1] x [v0, v1], clamped (OCCT ``Segment``, exactly).

    Raises:
        InvalidInput: bounds outside the domain or empty.
    """
    out = s.unrolled()
    for axis, (a, b), names in ((0, (u0, u1), ("u0", "u1")), (1, (v0, v1), ("v0", "v1"))):
        lo, hi = out.domain()[axis]
        a, b = float(a), float(b)
        slack = 1e-12 * max(hi - lo, 1.0)
        if not (np.isfinite(a) and np.isfinite(b)) or a < lo - slack or b > hi + slack:
            raise InvalidInput(
                f"segment bounds [{a:g}, {b:g}] must lie inside the domain [{lo:g}, {hi:g}]",
                code="segment_outside_domain",
                field=(names[0],),
            )
        if not b - a > slack:
            raise InvalidInput(
                f"segment must have positive extent along {'uv'[axis]} (got [{a:g}, {b:g}])",
                code="empty_segment",
                field=(names[1],),
            )
        a, b = max(a, lo), min(b, hi)
        _, flat, h, p = _directional(out, "uv"[axis])
        flat, h = _segment_1d(flat, p, h, a, b)
        out = _rebuild(out, axis, flat, h)
    return out


def clamp(s: BSplineSurface) -> BSplineSurface:
    """The same surface over its domain with end multiplicities degree + 1 (math-spec §3.3)."""
    (u0, u1), (v0, v1) = s.domain()
    return segment(s, u0, u1, v0, v1)


def split(s: BSplineSurface, direction: Direction, at: float) -> tuple[BSplineSurface, BSplineSurface]:
    """Split into the parts before and after the parameter ``at`` along ``direction``."""
    axis = _axis(direction)
    (u0, u1), (v0, v1) = s.domain()
    lo, hi = (u0, u1) if axis == 0 else (v0, v1)
    if not np.isfinite(at) or not lo < at < hi:
        raise InvalidInput(
            f"split parameter must lie strictly inside ({lo:g}, {hi:g}), got {at!r}",
            code="split_outside_domain",
            field=("at",),
        )
    if axis == 0:
        return segment(s, u0, at, v0, v1), segment(s, at, u1, v0, v1)
    return segment(s, u0, u1, v0, at), segment(s, u0, u1, at, v1)


def extract_bezier(s: BSplineSurface) -> list[list[BSplineSurface]]:
    """Bézier extraction: every knot span as a Bézier patch (Piegl & Tiller A5.6), exact.

    Returns:
        patches[a][b] over the a-th u span and b-th v span of the domain, each with knots
        {u_a, u_{a+1}} and end multiplicities degree + 1 (its own parameter range kept).
    """
    c = clamp(s)
    p, q = c.u_degree, c.v_degree
    h = c.homogeneous()
    u_flat, v_flat = c.flat_knots()
    for x in c.u_knots[1:-1]:
        u_flat, hh = _saturate(u_flat, p, h, float(x), p)
        h = hh
    h = np.swapaxes(h, 0, 1)
    for x in c.v_knots[1:-1]:
        v_flat, h = _saturate(v_flat, q, h, float(x), q)
    h = np.swapaxes(h, 0, 1)
    uk, vk = c.u_knots, c.v_knots
    out: list[list[BSplineSurface]] = []
    for a in range(uk.size - 1):
        row = []
        for b in range(vk.size - 1):
            net = h[a * p : a * p + p + 1, b * q : b * q + q + 1]
            row.append(
                BSplineSurface.from_homogeneous(
                    p,
                    q,
                    np.array([uk[a]] * (p + 1) + [uk[a + 1]] * (p + 1)),
                    np.array([vk[b]] * (q + 1) + [vk[b + 1]] * (q + 1)),
                    net,
                    c.rational,
                )
            )
        out.append(row)
    return out


def _blossom(flat: np.ndarray, p: int, h: np.ndarray, r: int, args: np.ndarray) -> np.ndarray:
    """The blossom of the polynomial piece on span r at the p values ``args`` (de Boor with a
    different argument at each level)."""
    d = h[r - p : r + 1].copy()
    for lvl in range(1, p + 1):
        y = args[lvl - 1]
        i = np.arange(r - p + lvl, r + 1)
        den = flat[i + p + 1 - lvl] - flat[i]
        alpha = ((y - flat[i]) / den).reshape((-1,) + (1,) * (h.ndim - 1))
        d = (1.0 - alpha) * d[:-1] + alpha * d[1:]
    return d[0]


def _elevate_once(flat: np.ndarray, p: int, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Raise a clamped B-spline's degree by one (every knot's multiplicity + 1), by blossoming:
    new pole j = mean over k of b(t_{j+1}, ..., t_{j+p+1} without t_{j+1+k}) (Prautzsch)."""
    knots, mults = compress_knots(flat)
    new_flat = expand_knots(knots, mults + 1)
    q = p + 1
    n_new = new_flat.size - q - 1
    n_old = h.shape[0]
    out = np.empty((n_new,) + h.shape[1:])
    for j in range(n_new):
        args = new_flat[j + 1 : j + q + 1]
        a = j
        while a < j + q and not new_flat[a] < new_flat[a + 1]:
            a += 1
        r = int(np.clip(np.searchsorted(flat, new_flat[a], side="right") - 1, p, n_old - 1))
        acc = np.zeros(h.shape[1:])
        for k in range(q):
            acc += _blossom(flat, p, h, r, np.delete(args, k))
        out[j] = acc / q
    return new_flat, out


def elevate_1d(flat: np.ndarray, p: int, h: np.ndarray, t: int) -> tuple[np.ndarray, np.ndarray]:
    """Raise a clamped B-spline's degree by ``t`` along axis 0: every knot's multiplicity + t.

    The one B-spline degree elevation (``elevate`` and ``BSplineCurve.elevated`` call it; a Bézier
    net's closed formula is ``bezier.elevate_net``). One degree at a time by blossoming (exact and
    well conditioned at any degree; the earlier collocation at Greville points lost 7e-5 from
    degree 24 to 25).

    Args:
        flat: clamped flat knot vector.
        p: degree.
        h: homogeneous poles with the control index on axis 0: (n, ..., 4).
        t: degrees to add (>= 0).

    Returns:
        (new flat vector, new poles).
    """
    for step in range(t):
        flat, h = _elevate_once(flat, p + step, h)
    return flat, h


def elevate(s: BSplineSurface, du: int, dv: int) -> BSplineSurface:
    """Degree elevation by (du, dv); knot multiplicities rise by the same amount (as OCCT's
    ``IncreaseDegree``).

    Raises:
        InvalidInput: negative increments or a resulting degree above 25.
    """
    for name, d, deg in (("u", du, s.u_degree), ("v", dv, s.v_degree)):
        if int(d) < 0:
            raise InvalidInput("degree increments must be >= 0", code="bad_increment", field=(f"{name}_increase",))
        if deg + int(d) > limits.MAX_DEGREE:
            raise InvalidInput(
                f"elevated {name} degree {deg + int(d)} exceeds {limits.MAX_DEGREE}",
                code="degree_out_of_range",
                field=(f"{name}_increase",),
            )
    out = clamp(s)
    for axis, d in ((0, int(du)), (1, int(dv))):
        if d == 0:
            continue
        _, flat, h, p = _directional(out, "uv"[axis])
        flat, h = elevate_1d(flat, p, h, d)
        u_flat, v_flat = out.flat_knots()
        hh = np.moveaxis(h, 0, axis)
        if axis == 0:
            out = BSplineSurface.from_homogeneous(out.u_degree + d, out.v_degree, flat, v_flat, hh, out.rational)
        else:
            out = BSplineSurface.from_homogeneous(out.u_degree, out.v_degree + d, u_flat, flat, hh, out.rational)
    return out
