"""Iso-parametric curves of any construction as exact B-spline curves, checked against its native evaluator.

Ch.9 §2(1) and §3(3): fixing one parameter of a tensor surface leaves a curve whose control
points are the control curves at that value,

    S(c, v) = Σ_j [Σ_i P_ij B_i^m(c)] B_j^n(v) = Σ_j Q_j(c) B_j^n(v),

so the iso-curve is exact, of the surface's degree and knots in the running direction. For a
Bézier surface the poles Q_j(c) are computed as the text does, by de Casteljau on each column (each
row for a fixed v). For every other kind the curve is read off the converted B-spline patch(es) by
knot insertion (Boehm, Piegl & Tiller A5.1) to full multiplicity at c in the fixed direction and
taking the pole row or column there; both work on homogeneous poles, so rational surfaces give
rational curves. A multi-patch conversion gives one curve per patch the line crosses, each
re-parametrized onto the construction's parameter range it covers.

``isocurve_report`` adds the OCCT side (``Geom_BSplineSurface::UIso`` / ``VIso`` of the same
patches) through a kernel passed in, as the cross-check does: this module stays pure numpy.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np

from ..core.basis import expand_knots
from ..core.bezier import BezierSurface, de_casteljau
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve
from ..core.errors import InvalidInput, OutOfDomain
from ..core.operations import _segment_1d, insert_knot_1d
from ..core.surface import Surface
from ..crosscheck import DEFAULT_RELATIVE_TOLERANCE

__all__ = [
    "IsoPiece",
    "CurveKernel",
    "control_curve_poles",
    "patch_isocurve",
    "isocurve_pieces",
    "isocurve",
    "isocurve_report",
    "curve_pole_deviation",
    "NATIVE_SAMPLES",
]

#: sample parameters per piece of the native and OCCT checks (the piece's knots are added).
NATIVE_SAMPLES = 65
#: samples along the line used to discover which patches it crosses (doubled while a patch gets < 3).
_PROBE_SAMPLES = 257
_PROBE_MAX = 1 << 15
#: |fixed patch parameter spread| and affine-fit residual (relative to the patch's range) accepted
#: along one piece: the parameter map must be affine per patch and keep the directions.
_MAP_RTOL = 1e-10


class CurveKernel(Protocol):
    """What ``isocurve_report`` needs from OCCT (``converters.occt.curves`` provides it)."""

    def iso_curve(self, s: BSplineSurface, direction: str, at: float) -> BSplineCurve: ...

    def evaluate_iso_curve(self, s: BSplineSurface, direction: str, at: float, t: np.ndarray) -> np.ndarray: ...

    def occt_version(self) -> str: ...


@dataclass(frozen=True)
class IsoPiece:
    """The part of an iso-line that lies on one converted patch.

    Attributes:
        patch: index of the patch in the conversion.
        patch_at: the fixed parameter in the patch's own parameters.
        range: (s0, s1), the running parameter range of the construction this piece covers.
        patch_range: (t0, t1), the same range in the patch's running parameter.
        curve: the iso-curve on ``range``, parametrized by the construction's running parameter
            (clamped): ``curve(s) = S(c, s)`` (direction u) or ``S(s, c)`` (direction v).
        patch_curve: the patch's whole iso-curve in the patch's parameters (its running knots as they
            are, a periodic direction unrolled and clamped): what OCCT's ``UIso`` / ``VIso`` of the patch
            is, read by ``occt.curves.curve_from_geom``.
    """

    patch: int
    patch_at: float
    range: tuple[float, float]
    patch_range: tuple[float, float]
    curve: BSplineCurve
    patch_curve: BSplineCurve


def _axis(direction: Any) -> int:
    if direction not in ("u", "v"):
        raise InvalidInput(
            f'direction must be "u" (u fixed: the curve S(c, v)) or "v" (v fixed: S(u, c)), got {direction!r}',
            code="bad_direction",
            field=("direction",),
        )
    return 0 if direction == "u" else 1


def _check_at(surface: Surface, direction: str, at: Any) -> float:
    """``at`` as a float inside the domain of the fixed direction (a periodic B-spline direction wraps)."""
    axis = _axis(direction)
    if isinstance(at, bool) or not isinstance(at, int | float | np.integer | np.floating):
        raise InvalidInput(f"at must be a number, got {type(at).__name__}", code="bad_type", field=("at",))
    x = float(at)
    if not np.isfinite(x):
        raise InvalidInput("at must be finite", code="not_finite", field=("at",))
    if not surface.tensor_domain:
        raise InvalidInput(
            f"iso-parametric lines of a {surface.kind} surface are not lines of a rectangular parameter domain",
            code="not_a_tensor_domain",
            field=("surface",),
        )
    (u0, _), (v0, _) = surface.domain()
    pair = [np.array([x]), np.array([v0 if axis == 0 else u0])]
    if axis == 1:
        pair.reverse()
    try:
        u, v = surface.check_params(pair[0], pair[1])
    except OutOfDomain as exc:
        (a, b) = surface.domain()[axis]
        raise OutOfDomain(f"at = {x:.17g} lies outside the {direction} domain [{a:g}, {b:g}]", field=("at",)) from exc
    return float((u if axis == 0 else v)[0])


def control_curve_poles(h: np.ndarray, direction: str, at: float) -> np.ndarray:
    """The control curves of a (homogeneous) Bézier net at a fixed parameter (Ch.9 §2(1)).

    Args:
        h: (m+1, n+1, c) net, i along u.
        direction: ``"u"``: ``Q_j(c) = Σ_i P_ij B_i^m(c)``, de Casteljau on each column j, (n+1, c);
            ``"v"``: ``R_i(c) = Σ_j P_ij B_j^n(c)``, de Casteljau on each row i, (m+1, c).
        at: the parameter c.
    """
    axis = _axis(direction)
    net = np.asarray(h)
    if axis == 1:
        net = np.swapaxes(net, 0, 1)
    cols = np.swapaxes(net, 0, 1)[None]  # (1, n+1, m+1, c): one curve per column, control index on axis 2
    return de_casteljau(cols, np.array([float(at)]), axis=2)[0]  # type: ignore[no-any-return]


def _pole_at(flat: np.ndarray, p: int, h: np.ndarray, x: float) -> np.ndarray:
    """Boehm insertion of x up to multiplicity p; the one pole whose basis function is 1 at x."""
    have = int(np.sum(flat == x))
    if have < p:
        flat, h = insert_knot_1d(flat, p, h, x, p - have)
    first = int(np.flatnonzero(flat == x)[0])
    return h[0] if first == 0 else h[first - 1]  # type: ignore[no-any-return]


def patch_isocurve(patch: BSplineSurface, direction: str, at: float) -> BSplineCurve:
    """The iso-curve of a B-spline patch by knot insertion (homogeneous, rational kept).

    ``at`` is inserted in the fixed direction until its multiplicity is the degree (Piegl & Tiller
    A5.1); the pole row (direction ``"u"``: ``P_k·``) or column whose basis function equals 1 there
    is the curve's homogeneous control polygon; the running knots are the patch's own (a periodic
    direction unrolled and clamped to its period, as ``occt.curves.curve_from_geom`` reads OCCT's
    periodic iso-curves).

    Args:
        patch: the surface.
        direction: ``"u"`` (u fixed: S(at, v)) or ``"v"`` (v fixed: S(u, at)).
        at: inside the patch's domain along the fixed direction (a periodic one is wrapped).

    Raises:
        InvalidInput: bad direction (``bad_direction``), ``at`` outside the domain (``out_of_domain``).
    """
    axis = _axis(direction)
    s = patch.unrolled()
    x = _check_at(patch, direction, at)
    u_flat, v_flat = s.flat_knots()
    h = np.moveaxis(s.homogeneous(), axis, 0)
    flat, other = (u_flat, v_flat) if axis == 0 else (v_flat, u_flat)
    p, q = (s.u_degree, s.v_degree) if axis == 0 else (s.v_degree, s.u_degree)
    row = _pole_at(flat, p, h, x)
    curve = BSplineCurve.from_homogeneous(q, other, row, s.rational)
    periodic = patch.v_periodic if axis == 0 else patch.u_periodic
    return curve.reparametrized(*curve.domain()) if periodic else curve


def _segment_curve(c: BSplineCurve, t0: float, t1: float, s0: float, s1: float) -> BSplineCurve:
    """The part of ``c`` over [t0, t1] (t0 != t1, either order), clamped and mapped affinely onto [s0, s1]."""
    lo, hi = min(t0, t1), max(t0, t1)
    flat, h = _segment_1d(c.flat, c.degree, c.homogeneous(), lo, hi)
    if t0 > t1:  # the construction runs the other way: reverse
        flat, h = (lo + hi) - flat[::-1], h[::-1]
    flat = s0 + (flat - lo) * (s1 - s0) / (hi - lo)
    flat[: c.degree + 1], flat[-c.degree - 1 :] = s0, s1
    return BSplineCurve.from_homogeneous(c.degree, flat, h, c.rational)


def _snap(x: float, targets: np.ndarray, scale: float) -> float:
    if targets.size:
        i = int(np.argmin(np.abs(targets - x)))
        if abs(float(targets[i]) - x) <= 1e-12 * scale:
            return float(targets[i])
    return x


def isocurve_pieces(surface: Surface, direction: str, at: float) -> list[IsoPiece]:
    """Every patch piece of the iso-line ``direction = at`` of ``surface``, in running order.

    A ``bezier`` surface gives one piece whose poles are the text's control curves (de Casteljau,
    ``control_curve_poles``); any other kind is converted (``to_bspline``) and the line is located
    on the patches through the conversion's parameter map, which must be affine per patch and keep
    u along u (every conversion of surfbridge's kinds does).

    Raises:
        InvalidInput: ``bad_direction``; ``out_of_domain`` (field ``at``); ``not_a_tensor_domain`` for
            kinds whose parameters are not a rectangle; ``unsupported_param_map`` for a parameter map
            that is not affine per patch.
    """
    axis = _axis(direction)
    c = _check_at(surface, direction, at)
    run = 1 - axis
    (a, b) = surface.domain()[run]
    if isinstance(surface, BezierSurface):
        h = control_curve_poles(surface.homogeneous(), direction, c)
        curve = BSplineCurve.from_homogeneous(
            h.shape[0] - 1, expand_knots(np.array([0.0, 1.0]), np.array([h.shape[0]] * 2)), h, surface.rational
        )
        return [IsoPiece(0, c, (a, b), (a, b), curve, curve)]
    conv = surface.to_bspline()
    knots_run = surface.knot_lines()[run]
    n = _PROBE_SAMPLES
    while True:
        s = np.unique(np.concatenate([np.linspace(a, b, n), knots_run[(knots_run >= a) & (knots_run <= b)]]))
        fixed = np.full(s.size, c)
        uu, vv = (fixed, s) if axis == 0 else (s, fixed)
        idx, pu, pv = (np.asarray(x).ravel() for x in conv.param_map(uu, vv))
        loc_fixed, loc_run = (pu, pv) if axis == 0 else (pv, pu)
        cuts = np.flatnonzero(np.diff(idx) != 0) + 1
        runs = np.split(np.arange(s.size), cuts)
        if min(r.size for r in runs) >= 3 or n >= _PROBE_MAX:
            break
        n = 2 * n - 1
    pieces: list[IsoPiece] = []
    for r in runs:
        k = int(idx[r[0]])
        patch = conv.patches[k]
        (pa, pb) = patch.domain()[run]
        width = pb - pa
        if r.size < 2:
            raise InvalidInput(
                f"patch {k} holds a piece of the iso-line too short to locate",
                code="unsupported_param_map",
                field=("surface",),
            )
        beta = (loc_run[r[-1]] - loc_run[r[0]]) / (s[r[-1]] - s[r[0]])
        alpha = loc_run[r[0]] - beta * s[r[0]]
        fit = float(np.abs(alpha + beta * s[r] - loc_run[r]).max())
        spread = float(np.ptp(loc_fixed[r]))
        if beta == 0.0 or fit > _MAP_RTOL * width or spread > _MAP_RTOL * width:
            raise InvalidInput(
                f"the parameter map of the {surface.kind} conversion is not affine along the line on patch {k} "
                f"(fit residual {fit:.3g}, fixed-parameter spread {spread:.3g}): iso-curves need per-patch affine maps",
                code="unsupported_param_map",
                field=("surface",),
            )
        # the construction range this patch covers: its running domain mapped back, inside [a, b]
        ends = sorted(((pa - alpha) / beta, (pb - alpha) / beta))
        lines = np.concatenate([knots_run, [a, b]])
        s0 = _snap(max(a, ends[0]), lines, b - a)
        s1 = _snap(min(b, ends[1]), lines, b - a)
        if pieces:
            s0 = pieces[-1].range[1]  # contiguous: the previous piece ends where this one starts
        t0 = _snap(alpha + beta * s0, np.array([pa, pb]), width)
        t1 = _snap(alpha + beta * s1, np.array([pa, pb]), width)
        patch_at = _snap(float(np.median(loc_fixed[r])), np.array(patch.domain()[axis]), width)
        full = patch_isocurve(patch, direction, patch_at)
        pieces.append(IsoPiece(k, patch_at, (s0, s1), (t0, t1), _segment_curve(full, t0, t1, s0, s1), full))
    return pieces


def _sample_params(piece: IsoPiece, samples: int) -> np.ndarray:
    s0, s1 = piece.range
    knots = piece.curve.knots
    return np.unique(np.concatenate([np.linspace(s0, s1, samples), knots[(knots >= s0) & (knots <= s1)]]))


def _native_deviation(
    surface: Surface, direction: str, c: float, pieces: Sequence[IsoPiece], samples: int
) -> tuple[float, int]:
    worst, count = 0.0, 0
    for piece in pieces:
        s = _sample_params(piece, samples)
        fixed = np.full(s.size, c)
        uu, vv = (fixed, s) if direction == "u" else (s, fixed)
        native = surface.derivatives(uu, vv, 0)[:, 0, 0]
        worst = max(worst, float(np.linalg.norm(piece.curve(s) - native, axis=-1).max()))
        count += s.size
    return worst, count


def _isocurve(surface: Surface, direction: str, at: float, samples: int) -> tuple[list[IsoPiece], dict[str, Any]]:
    pieces = isocurve_pieces(surface, direction, at)
    c = _check_at(surface, direction, at)
    dev, count = _native_deviation(surface, direction, c, pieces, samples)
    if isinstance(surface, BezierSurface):
        method = "control curves Q_j(c) by de Casteljau on each " + ("column" if direction == "u" else "row")
        exact, max_error = True, 0.0
    else:
        conv = surface.to_bspline()
        method = f"knot insertion to full multiplicity on the converted patch(es) ({conv.method})"
        exact, max_error = conv.exact, float(conv.max_error)
    meta: dict[str, Any] = {
        "direction": direction,
        "at": c,
        "kind": surface.kind,
        "method": method,
        "exact": bool(exact),
        "conversion_max_error": max_error,
        "pieces": [
            {"patch": p.patch, "patch_at": p.patch_at, "range": list(p.range), "patch_range": list(p.patch_range)}
            for p in pieces
        ],
        "native_max_deviation": dev,
        "native_samples": count,
    }
    return pieces, meta


def isocurve(surface: Surface, direction: str, at: float) -> tuple[list[BSplineCurve], dict[str, Any]]:
    """The iso-parametric curve(s) of any construction, exact, and the record of how they were made.

    Args:
        surface: any construction with a rectangular parameter domain.
        direction: ``"u"``: u = at is fixed, the curve is S(at, v); ``"v"``: S(u, at).
        at: the fixed parameter, inside the domain (a periodic B-spline direction is wrapped).

    Returns:
        (curves, meta): one clamped B-spline curve per patch piece, each parametrized by the
        construction's running parameter over its range (together they cover the domain, in order);
        meta is JSON-ready: ``direction``, ``at``, ``kind``, ``method``, ``exact`` and
        ``conversion_max_error`` (an approximate conversion gives curves of the approximation),
        ``pieces`` [{patch, patch_at, range, patch_range}], ``native_max_deviation`` (max distance
        between the curves and the construction's own evaluator along the line, on
        ``NATIVE_SAMPLES`` parameters per piece plus its knots) and ``native_samples``.

    Raises:
        InvalidInput: ``bad_direction`` (field ``direction``), ``bad_type`` / ``not_finite`` /
            ``out_of_domain`` (field ``at``), ``not_a_tensor_domain``, ``unsupported_param_map``.
    """
    pieces, meta = _isocurve(surface, direction, at, NATIVE_SAMPLES)
    return [p.curve for p in pieces], meta


def curve_pole_deviation(a: BSplineCurve, b: BSplineCurve) -> float:
    """Max difference of the Euclidean poles and of the weights (each curve's scaled by its first weight:
    weights are homogeneous), for curves with the same degree and knots; inf otherwise.

    A curve with equal weights and the same curve without weights (OCCT drops them) compare equal.
    """
    if a.degree != b.degree or a.poles.shape != b.poles.shape or a.knots.shape != b.knots.shape:
        return float("inf")
    if not np.array_equal(a.mults, b.mults) or float(np.abs(a.knots - b.knots).max()) > 1e-12 * max(
        1.0, float(np.abs(a.knots).max())
    ):
        return float("inf")
    wa = np.ones(a.poles.shape[0]) if a.weights is None else a.weights / a.weights[0]
    wb = np.ones(b.poles.shape[0]) if b.weights is None else b.weights / b.weights[0]
    return max(float(np.abs(a.poles - b.poles).max()), float(np.abs(wa - wb).max()))


def isocurve_report(
    surface: Surface, direction: str, at: float, kernel: CurveKernel, samples: int = NATIVE_SAMPLES
) -> dict[str, Any]:
    """``isocurve`` with its checks, JSON-ready (POST /v1/operations/isocurve).

    Args:
        surface: any construction with a rectangular parameter domain.
        direction, at: as in ``isocurve``.
        kernel: the OCCT side (``converters.occt.curves``): OCCT's ``UIso`` / ``VIso`` of each patch.
        samples: sample parameters per piece (2..1000; the piece's knots are added).

    Returns:
        ``isocurve``'s meta plus ``curves`` (``bspline_curve`` objects), ``size``, ``tolerance``
        (1e-9 x size, plus the conversion's error when it is approximate), ``native``
        {max_deviation, samples, passed}, ``occt`` {algorithm, max_pole_deviation (each patch's
        iso-curve against OCCT's, pole for pole), max_sample_deviation (the returned curves against
        OCCT evaluating its own iso-curve at the mapped parameters), samples, occt_version, passed},
        and ``passed``.

    Raises:
        InvalidInput: see ``isocurve``; ``samples_out_of_range``.
    """
    if isinstance(samples, bool) or not isinstance(samples, int | np.integer) or not 2 <= int(samples) <= 1000:
        raise InvalidInput("samples must be an integer in 2..1000", code="samples_out_of_range", field=("samples",))
    pieces, meta = _isocurve(surface, direction, at, int(samples))
    size = surface.size()
    tol = DEFAULT_RELATIVE_TOLERANCE * size + float(meta["conversion_max_error"])
    conv_patches = (surface.as_bspline(),) if isinstance(surface, BezierSurface) else surface.to_bspline().patches
    pole_dev, sample_dev, count = 0.0, 0.0, 0
    for piece in pieces:
        patch = conv_patches[piece.patch]
        theirs = kernel.iso_curve(patch, direction, piece.patch_at)
        pole_dev = max(pole_dev, curve_pole_deviation(piece.patch_curve, theirs))
        s = _sample_params(piece, int(samples))
        (s0, s1), (t0, t1) = piece.range, piece.patch_range
        t = t0 + (s - s0) * (t1 - t0) / (s1 - s0)
        occt_pts = kernel.evaluate_iso_curve(patch, direction, piece.patch_at, t)
        sample_dev = max(sample_dev, float(np.linalg.norm(piece.curve(s) - occt_pts, axis=-1).max()))
        count += s.size
    algorithm = "Geom_BSplineSurface::" + ("UIso" if direction == "u" else "VIso")
    native_ok = meta["native_max_deviation"] <= tol
    occt_ok = pole_dev <= DEFAULT_RELATIVE_TOLERANCE * size and sample_dev <= DEFAULT_RELATIVE_TOLERANCE * size
    out = dict(meta)
    out.update(
        curves=[p.curve.to_spec() for p in pieces],
        size=float(size),
        tolerance=float(tol),
        native={
            "max_deviation": float(meta["native_max_deviation"]),
            "samples": int(meta["native_samples"]),
            "passed": bool(native_ok),
        },
        occt={
            "algorithm": algorithm,
            "max_pole_deviation": float(pole_dev),
            "max_sample_deviation": float(sample_dev),
            "samples": count,
            "occt_version": kernel.occt_version(),
            "passed": bool(occt_ok),
        },
        passed=bool(native_ok and occt_ok),
    )
    return out
