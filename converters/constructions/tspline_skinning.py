"""T-spline skinning (Ch.9 §6, last part): a bicubic T-spline through section curves that keeps every
section's own knots on its own line of the T-mesh, without NURBS skinning's knot merging.

References: Nasri, Sinno, Zheng, "Local T-spline surface skinning", The Visual Computer 28 (2012);
Yang, Zheng, "Approximate T-spline surface skinning", CAD 44 (2012); math-spec §5 (NURBS skinning) and
§11 (T-splines: ray rule, boundary convention "missing knots = boundary coordinate repeated").

**The T-mesh.** Sections C_0..C_K (cubic, domain mapped onto [0, 1], simple interior knots T_k) at
parameters 0 = u_0 < ... < u_K = 1. Every section owns three full-height vertical lines (constant s):
its *section line* s = u_k and two auxiliary lines s = u_k - h_k, u_k + h_k, h_k = min(Δ_{k-1}, Δ_k)/3
(one-sided at the ends), so the s-knot vector of every anchor is simple and the T-spline's s-domain
[s_1, s_{N-2}] is [u_0, u_K] = [0, 1]. In t the mesh runs from t_min = -δ to t_max = 1 + δ with full
horizontal lines at t_min, 0, 1, t_max; its t-domain is [0, 1]. Between two consecutive lines a
horizontal edge runs at every t of the gap's set: {t_min, 0, 1, t_max} plus, in the two gaps next to
a section line, the section's interior knots -- split between the two gaps (``layout="split"``: odd-
numbered knots to the left, even-numbered to the right) or all of them on both sides
(``layout="full"``; always used for rational sections). The knots of a line (the ray rule's t-knots of
each of its anchors) are the union of the sets of the two gaps next to it, so

* the section line carries exactly the section's own knots: its anchors' t-blending functions are
  the section's B-spline basis on the padded knots [t_min x3, 0, T_k, 1, t_max x3];
* each auxiliary line carries a subset of the same section's knots, never another section's;
* the T-junctions are the ends of the horizontal edges at the section's knots (on the auxiliary line,
  or on the section line where a split knot has an edge on one side only). All vertical lines are
  full, so there are no vertical T-junctions: the mesh is analysis-suitable and Σ B_i ≡ 1.

**Exact interpolation.** On s = u_k only the anchors of that section's three lines are non-zero, with
the s-blending values a, b, c (a + b + c = 1), so in homogeneous coordinates
``S^w(u_k, t) = a A_k^-(t) + b L_k(t) + c A_k^+(t)`` where A_k^±, L_k are the curves of the three
lines -- all in the section's own spline space. Choosing the auxiliary curves first and then
``L_k = (C_k^w - a A_k^- - c A_k^+) / b`` (b > 0) makes ``S(u_k, t) = C_k(t)`` exact on [0, 1]:
C_k^w is first "unclamped" onto the padded knots (its coefficients solve the knot-insertion relation
from [t_min x3, 0, T_k, 1, t_max x3] to the clamped vector), the auxiliary coefficients are carried
onto the section's knots by knot insertion (Boehm), and the combination is one linear formula.

**Tangent control (the fairness rule).** The cross derivative at u_k is
``a' A^- + b' L + c' A^+``. With ``A^∓ = I^∓ = C_k^w ∓ α_∓ T^w``, ``α_- = c / (a c' - a' c)``,
``α_+ = a / (a c' - a' c)``, the section line would carry C_k itself and the cross derivative would be
T exactly. T is Bessel's estimate: the derivative at u_k of the quadratic through (u_{k-1}, C_{k-1}(t)),
(u_k, C_k(t)), (u_{k+1}, C_{k+1}(t)) (the first or last three at the ends; the chord for two sections),
as a Euclidean field τ_k(t), with ``T^w = (w_k τ_k, 0)``. The auxiliary curves cannot be I^∓ exactly
(their spaces hold only part of the section's knots, and τ_k has the neighbours' knots), so they
minimize a fairness functional of the surface's deviation from that ideal Hermite surface near the
section, ``∫∫ |D|² + |h_t² D_tt|² + |h_s² D_ss|²`` (``_section_rows``); the section line absorbs the
rest, so the interpolation stays exact. (A plain least-squares fit of each auxiliary curve to I^∓
interpolates just as exactly but gave 3.6 x the v-curvature of the full layout on the six-section
example; with the functional the two layouts stay within 10 % of each other.) The symmetric spacing h_k
gives linear precision in s: sections C(t) + f(u_k), f affine, give S = C(t) + f(s) (for
``layout="full"``, or for any layout when C is one cubic polynomial).

**Approximate mode** (``mode="approximate"``, Yang & Zheng's aim of fewer knots): each section is
replaced by a non-rational cubic spline with simple knots -- the least-squares fit on its own distinct
knots (knots added at the worst span midpoints until the measured error is below the tolerance),
then one greedy pass of knot removal keeping the measured error <= tolerance -- and the simplified
sections are skinned exactly as above. Any degree, multiplicity or weights are accepted there.

**Parameters.** The construction's (u, v) are the T-spline's (s, t): domain [0, 1]², identity map;
``v`` is each section's own parameter mapped affinely onto [0, 1]. The native evaluator is the
T-spline's blending-function sum (``TSplineSurface.derivatives``); the conversion is the T-spline's exact
global refinement to one clamped bicubic NURBS.

Interpolate mode needs cubic C² sections (degree <= 3 elevated, every interior knot simple after
elevation): the T-mesh has one t-line per knot and no zero knot intervals, so a C¹ section (a quadratic
B-spline with interior knots, a double knot) has no exact place in it -- use the approximate mode.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from math import pi, sin, sqrt
from typing import Any, ClassVar, Protocol

import numpy as np

from ..core import limits
from ..core.basis import collocation_matrix
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve, check_sections
from ..core.errors import InvalidInput, prefixed
from ..core.fitting import least_squares
from ..core.operations import _segment_1d, insert_knot_1d
from ..core.surface import Conversion, Domain, Surface, identity_map
from ..core.validate import frozen
from .interpolation import SkinningSurface, _check_increasing, _given_params, averaged_parameters
from .tspline import MAX_VERTICES, TSplineSurface, blending_function

__all__ = [
    "TSplineSkinningSurface",
    "MODES",
    "LAYOUTS",
    "DEFAULT_APPROX_TOLERANCE",
    "MAX_APPROX_KNOTS",
    "bessel_weights",
    "simplify_section",
    "skinning_report",
    "EXAMPLES",
]

#: ``mode``: interpolate the sections exactly, or first simplify them within ``tolerance``.
MODES = ("interpolate", "approximate")
#: ``layout``: each section's interior knots split between its two auxiliary lines, or on both.
LAYOUTS = ("split", "full")
#: default ``tolerance`` of the approximate mode, relative to the sections' bounding-box diagonal.
DEFAULT_APPROX_TOLERANCE = 1.0e-4
#: distinct interior knots a section may have (or reach by refinement) in the approximate mode.
MAX_APPROX_KNOTS = 200
#: interior knots of different sections closer than this x the t-range are taken as the same knot.
SNAP_KNOTS = 1.0e-14
#: sample values of v per span for the least-squares fits (plus the knots).
_FIT_PER_SPAN = 6
#: sample values of v per span of the input section when measuring an approximation.
_MEASURE_PER_SPAN = 24
#: the approximate mode aims at this fraction of the tolerance on its sample (margin for the error between samples).
_APPROX_TARGET = 0.9
#: smallest distance of the mesh's t boundary lines from [0, 1] tried for rational sections (halving from span / 3).
_MIN_DELTA = 1.0e-6
#: evaluation samples along each section for the residual reports (plus every t-knot).
RESIDUAL_SAMPLES = 101

Spec = dict[str, Any]


class EvalKernel(Protocol):
    """What ``skinning_report`` needs from OCCT (``converters.occt`` provides it)."""

    def evaluate(self, s: BSplineSurface, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray: ...

    def occt_version(self) -> str: ...


# ======================================================================= small tools
def _choice(value: Any, allowed: Sequence[str], name: str) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise InvalidInput(
            f"{name} must be one of {', '.join(allowed)}; got {value!r}", code="bad_value", field=(name,)
        )
    return value


def _padded(inner: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """The flat t-knot vector of a mesh line with knots {t0, 0, inner, 1, t1}: [t0 x3, 0, inner, 1, t1 x3]."""
    return np.concatenate([[t0] * 3, [0.0], inner, [1.0], [t1] * 3])


def _insertion_matrix(flat: np.ndarray, extra: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(refined flat vector, R) with N_i^{flat} = Σ_l R[l, i] N_l^{refined} (Boehm, Piegl & Tiller A5.1)."""
    n = flat.size - 4
    h = np.eye(n)
    for x in np.sort(extra):
        flat, h = insert_knot_1d(flat, 3, h, float(x))
    return flat, h


def _unclamp(curve: BSplineCurve, padded: np.ndarray) -> np.ndarray:
    """Homogeneous coefficients of a clamped cubic on [0, 1] in the basis of the padded knots.

    Inserting 0 and 1 three times into the padded vector gives [t0 x3, 0 x4, T, 1 x4, t1 x3], whose
    functions 3 .. n+2 are the clamped basis on [0, 1]: the rows of the insertion matrix there map the
    padded coefficients onto the clamped poles; that square system is solved.
    """
    h = curve.homogeneous()
    _, r = _insertion_matrix(padded, np.array([0.0, 0.0, 0.0, 1.0, 1.0, 1.0]))
    n = h.shape[0]
    return np.asarray(np.linalg.solve(r[3 : 3 + n], h))


def _samples(knots: np.ndarray, per_span: int) -> np.ndarray:
    """``per_span`` values in every span of [0, 1] cut at ``knots``, the knots and the ends included."""
    b = np.unique(np.concatenate([[0.0, 1.0], knots]))
    f = np.linspace(0.0, 1.0, per_span + 1)[:-1]
    t = (b[:-1, None] + f[None, :] * np.diff(b)[:, None]).ravel()
    return np.unique(np.concatenate([t, b]))


def bessel_weights(u: np.ndarray, k: int) -> list[tuple[int, float]]:
    """Weights (section index, w) of Bessel's tangent at u_k: the derivative at u_k of the quadratic
    through three consecutive sections (k-1, k, k+1; the first or last three at the ends), or of the
    chord when there are two sections. ``Σ w = 0``; linear functions of u are reproduced exactly."""
    n = u.size
    if n == 2:
        d = float(u[1] - u[0])
        return [(0, -1.0 / d), (1, 1.0 / d)]
    idx = (0, 1, 2) if k == 0 else ((n - 3, n - 2, n - 1) if k == n - 1 else (k - 1, k, k + 1))
    x = float(u[k])
    out = []
    for i in idx:
        others = [j for j in idx if j != i]
        den = float(np.prod([u[i] - u[j] for j in others]))
        num = sum(float(x - u[m]) for m in others)  # d/dx Π_{j≠i}(x - u_j) for two factors
        out.append((i, num / den))
    return out


# ======================================================================= approximate mode
def _ls_curve(knots: np.ndarray, t: np.ndarray, pts: np.ndarray) -> tuple[BSplineCurve, float]:
    flat = np.concatenate([[0.0] * 4, knots, [1.0] * 4])
    n = flat.size - 4
    a = collocation_matrix(flat, 3, n, t)
    coef = least_squares(a, pts, "svd")
    err = float(np.linalg.norm(a @ coef - pts, axis=-1).max())
    c = BSplineCurve(3, np.concatenate([[0.0], knots, [1.0]]), np.array([4] + [1] * knots.size + [4]), coef)
    return c, err


def simplify_section(curve: BSplineCurve, tolerance: float) -> tuple[BSplineCurve, float]:
    """A non-rational cubic C² spline on [0, 1] within ``tolerance`` of ``curve`` with few knots.

    Least squares on the curve's own distinct interior knots (plus span midpoints where the measured
    error exceeds the tolerance), then one greedy pass removing each knot whose removal keeps the
    error <= tolerance (Yang & Zheng 2012 approximate the control curves the same way in spirit). The
    error is measured on a dense sample (``_MEASURE_PER_SPAN`` per span of the input curve and 513
    uniform values) and kept below 0.9 x the tolerance there, as a margin: it is not bounded between
    samples.

    Args:
        curve: any curve (its domain is mapped onto [0, 1]).
        tolerance: > 0, model units.

    Returns:
        (the cubic, its measured maximum distance from the curve).

    Raises:
        InvalidInput: more than MAX_APPROX_KNOTS knots needed (code ``tolerance_not_reached``).
    """
    c = curve.reparametrized(0.0, 1.0)
    knots = c.knots[1:-1].copy()
    if knots.size > MAX_APPROX_KNOTS:
        raise InvalidInput(
            f"the approximate mode takes sections with at most {MAX_APPROX_KNOTS} distinct interior knots",
            code="too_many_knots",
            field=("knots",),
        )
    t = _samples(knots, _MEASURE_PER_SPAN)
    t = np.unique(np.concatenate([t, np.linspace(0.0, 1.0, 513)]))
    pts = c(t)
    target = _APPROX_TARGET * tolerance
    fit, err = _ls_curve(knots, t, pts)
    while err > target:
        if knots.size >= MAX_APPROX_KNOTS:
            raise InvalidInput(
                f"the section cannot be approximated within {tolerance:g} with at most {MAX_APPROX_KNOTS} knots",
                code="tolerance_not_reached",
                field=("tolerance",),
            )
        d = np.linalg.norm(fit(t) - pts, axis=-1)
        b = np.concatenate([[0.0], knots, [1.0]])
        worst = int(np.clip(np.searchsorted(b, t[int(np.argmax(d))], side="right") - 1, 0, b.size - 2))
        knots = np.sort(np.append(knots, 0.5 * (b[worst] + b[worst + 1])))
        fit, err = _ls_curve(knots, t, pts)
    j = 0
    while j < knots.size:
        trial = np.delete(knots, j)
        f2, e2 = _ls_curve(trial, t, pts)
        if e2 <= target:
            knots, fit, err = trial, f2, e2
        else:
            j += 1
    return fit, err


# ======================================================================= one section's three lines
def _blend(pad: np.ndarray, i: int, x: np.ndarray, nder: int) -> np.ndarray:
    """(len(x), nder+1) values of the s-blending function of line i (knots pad[i:i+5])."""
    return blending_function(np.repeat(pad[i : i + 5][None, :], x.size, axis=0), x, nder)


def _trapezoid(x: np.ndarray) -> np.ndarray:
    """Quadrature weights of the trapezoidal rule on the sorted samples x."""
    d = np.diff(x)
    return np.concatenate([[0.0], d]) * 0.5 + np.concatenate([d, [0.0]]) * 0.5


def _section_rows(
    used: Sequence[BSplineCurve],
    u: np.ndarray,
    k: int,
    inner: Sequence[np.ndarray],
    left: np.ndarray,
    right: np.ndarray,
    pad: np.ndarray,
    s_all: np.ndarray,
    h: float,
    t0: float,
    t1: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Homogeneous coefficients (n, 4) of the left auxiliary, section and right auxiliary lines of section k.

    On s = u_k the three lines' s-blending values are a, b, c (derivatives a', b', c'). The ideal
    auxiliary curves are ``I^∓ = C_k^w ∓ α_∓ (w_k τ_k, 0)`` (module docstring). The auxiliary curves
    A^∓ (in the spline spaces of their own knots) minimize the fairness functional of the surface
    defect ``D(s, t) = φ_-(s) (A^- - I^-)(t) + φ_+(s) (A^+ - I^+)(t)``, ``φ_∓ = N_∓ - (a or c)/b N_L``
    -- what the surface differs from the ideal Hermite surface once the section line has absorbed the
    interpolation condition --

        ∫∫ |D|² + |h_t² D_tt|² + |h_s² D_ss|²  ds dt,   h_t = 1 / (m_k + 1),  h_s = h,

    over the s-support of the three lines inside the domain and t in [0, 1]. D is separable, so the
    normal equations are ``Σ_b [(G_ab + h_s⁴ G''_ab) B_a^T W B_b + h_t⁴ G_ab B_a''^T W B_b''] x_b = ...`` with
    the 2 x 2 Gram matrices G, G'' of φ_∓ and φ_∓'' (trapezoidal rule on 41 values of s) and the
    trapezoidal weights W on the t samples. Then ``L = (C_k^w - a A^- - c A^+) / b`` in the section's
    basis makes S(u_k, t) = C_k(t) exact. When the ideals lie in the auxiliary spaces (full layout with
    tangents in the section's space) the minimum is D = 0: the ideal rows themselves.
    """
    j = 3 * k + 1
    x = np.array([float(s_all[j])])
    (a, da), (b, _), (c, dc) = (tuple(_blend(pad, i, x, 1)[0].tolist()) for i in (j - 1, j, j + 1))
    den = a * dc - da * c
    alpha_m, alpha_p = c / den, a / den
    sec = used[k]
    d_k = _unclamp(sec, _padded(inner[k], t0, t1))
    # the ideal curves and their second derivatives on a dense t sample
    bw = bessel_weights(u, k)
    neigh = sorted({i for i, _ in bw} | {k})
    t = _samples(np.concatenate([inner[i] for i in neigh]), _FIT_PER_SPAN)
    wt = _trapezoid(t)
    eu = {i: used[i].derivatives(t, 2) for i in neigh}  # Euclidean (m, 3, 3)
    tau = np.zeros_like(eu[k])  # (m, 3, 3): τ, τ', τ''
    for i, wgt in bw:
        tau += wgt * eu[i]
    hk = sec.homogeneous_derivatives(t, 2)  # (m, 3, 4)
    w = hk[:, :, 3]
    wtau = w[:, 0, None] * tau[:, 0]
    wtau2 = w[:, 2, None] * tau[:, 0] + 2.0 * w[:, 1, None] * tau[:, 1] + w[:, 0, None] * tau[:, 2]
    ideal = []
    for sign, alpha in ((-1.0, alpha_m), (1.0, alpha_p)):
        i0 = hk[:, 0].copy()
        i2 = hk[:, 2].copy()
        i0[:, :3] += sign * alpha * wtau
        i2[:, :3] += sign * alpha * wtau2
        ideal.append((i0, i2))
    # s-Gram matrices of φ_∓ and φ_∓'' over the support of the three lines inside the domain
    lo = float(s_all[max(j - 3, 1)])
    hi = float(s_all[min(j + 3, s_all.size - 2)])
    ss = np.linspace(lo, hi, 41)
    ws = _trapezoid(ss)
    nm, nl, np_ = (_blend(pad, i, ss, 2) for i in (j - 1, j, j + 1))
    phi = np.stack([nm - (a / b) * nl, np_ - (c / b) * nl])  # (2, len(ss), 3)
    g0 = np.einsum("as,bs,s->ab", phi[:, :, 0], phi[:, :, 0], ws)
    g2 = np.einsum("as,bs,s->ab", phi[:, :, 2], phi[:, :, 2], ws)
    ht4 = (1.0 / (inner[k].size + 1)) ** 4
    c0 = g0 + h**4 * g2
    c2 = ht4 * g0
    pads = [_padded(left, t0, t1), _padded(right, t0, t1)]
    bas = [(collocation_matrix(pp, 3, pp.size - 4, t), collocation_matrix(pp, 3, pp.size - 4, t, 2)) for pp in pads]
    sizes = [pp.size - 4 for pp in pads]
    off = [0, sizes[0]]
    lhs = np.zeros((sum(sizes), sum(sizes)))
    rhs = np.zeros((sum(sizes), 4))
    for p_ in range(2):
        b0p, b2p = bas[p_]
        sl_p = slice(off[p_], off[p_] + sizes[p_])
        for q in range(2):
            b0q, b2q = bas[q]
            sl_q = slice(off[q], off[q] + sizes[q])
            lhs[sl_p, sl_q] = c0[p_, q] * (b0p.T * wt) @ b0q + c2[p_, q] * (b2p.T * wt) @ b2q
            rhs[sl_p] += c0[p_, q] * (b0p.T * wt) @ ideal[q][0] + c2[p_, q] * (b2p.T * wt) @ ideal[q][1]
    sol = np.linalg.solve(lhs, rhs)
    out = []
    for p_, ks in enumerate((left, right)):
        coef = sol[off[p_] : off[p_] + sizes[p_]]
        _, r = _insertion_matrix(pads[p_], np.setdiff1d(inner[k], ks))
        out.append((coef, r @ coef))
    (cm, rm), (cp, rp) = out
    mid = (d_k - a * rm - c * rp) / b
    return cm, mid, cp


# ======================================================================= the construction
@dataclass(frozen=True)
class _Line:
    """One vertical line of the T-mesh: its s, the section it belongs to, its role and its t-knots."""

    s: float
    section: int
    role: str  # "left", "section", "right"
    inner: np.ndarray  # interior t-knots (0 < t < 1)


def _knot_error(exc: InvalidInput, i: int) -> InvalidInput:
    return prefixed(exc, "sections", i)  # type: ignore[return-value]


@dataclass(frozen=True, eq=False)
class TSplineSkinningSurface(Surface):
    """A bicubic T-spline through section curves, each keeping its own knots (module docstring).

    Attributes:
        sections: K+1 >= 2 curves (bezier_curve / bspline_curve), each with its own knots.
        u_params: u_k (strictly increasing, one per section; normalized onto [0, 1]) or None for the
            averaged chord length of the sections sampled at 65 common values of v (P&T eq. 9.5 + A9.3
            on samples instead of compatible poles).
        mode: ``"interpolate"`` (exact) or ``"approximate"`` (sections simplified within ``tolerance``).
        tolerance: approximate mode only: the largest distance of a simplified section from its input
            (model units); default DEFAULT_APPROX_TOLERANCE x the sections' bounding-box diagonal.
        layout: ``"split"`` (each aux line carries half of its section's interior knots) or ``"full"``
            (both carry all); rational sections always use ``"full"``.

    Raises:
        InvalidInput: ``bad_type`` (sections not a list; a section not a curve, field
            ``("sections", i)``), ``too_few_sections``, ``too_many_sections``, ``degree_too_high``,
            ``section_not_c2``, ``knots_too_close``, ``too_many_knots``, ``length_mismatch`` /
            ``params_not_increasing`` / ``repeated_params`` (``("u_params", i)``; chord length:
            ``("sections", i)``), ``bad_value`` (mode, layout, tolerance), ``conflicting_fields``
            (tolerance without the approximate mode), ``tolerance_not_reached``, ``degenerate_parametrization``
            (no u_params and all sections coincide),
            ``weight_not_positive``, and the curve checks of each section.
    """

    kind: ClassVar[str] = "tspline_skinning"

    sections: tuple[BSplineCurve, ...]
    u_params: np.ndarray | None = None
    mode: str = "interpolate"
    tolerance: float | None = None
    layout: str = "split"
    _built: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    # ----------------------------------------------------------------- validation and construction
    def __post_init__(self) -> None:
        # three mesh lines per section
        secs = check_sections(self.sections, limits.MAX_POLES_PER_DIRECTION // 3)
        mode = _choice(self.mode, MODES, "mode")
        layout = _choice(self.layout, LAYOUTS, "layout")
        tol: float | None = None
        if self.tolerance is not None:
            x = self.tolerance
            if mode != "approximate":
                raise InvalidInput(
                    'tolerance applies to mode "approximate" only', code="conflicting_fields", field=("tolerance",)
                )
            if isinstance(x, bool) or not isinstance(x, int | float | np.integer | np.floating):
                raise InvalidInput("tolerance must be a number", code="bad_type", field=("tolerance",))
            tol = float(x)
            if not np.isfinite(tol) or tol <= 0.0:
                raise InvalidInput(
                    f"tolerance must be a positive finite number, got {tol!r}", code="bad_value", field=("tolerance",)
                )
        set_ = object.__setattr__
        set_(self, "sections", tuple(secs))
        raw_u = None
        if self.u_params is not None:
            raw_u = frozen(_given_params(self.u_params, len(secs), "u_params", "sections"))
            set_(self, "u_params", frozen(np.asarray(self.u_params, dtype=np.float64)))
        set_(self, "tolerance", tol)

        used, approx = self._prepare_sections(mode, tol)
        if raw_u is not None:
            u = raw_u
        else:
            vs = np.linspace(0.0, 1.0, 65)
            pts = np.stack([c.reparametrized(0.0, 1.0)(vs) for c in self.sections])
            try:
                u = averaged_parameters(pts, "chord_length")
            except InvalidInput as exc:
                raise InvalidInput(
                    "chord-length parameters are undefined: all sections coincide; give u_params",
                    code=exc.code,
                    field=("sections",),
                ) from None
            # the same rule as SkinningSurface: strictly increasing, no numerically repeated values
            _check_increasing(u, lambda k: ("sections", k), "chord_length parameters of sections")
        self._built.update(u=frozen(u), used=used, approx=frozen(approx), mode=mode, layout=layout)
        self._build(used, u, layout)

    def _prepare_sections(self, mode: str, tol: float | None) -> tuple[tuple[BSplineCurve, ...], np.ndarray]:
        """The cubic C² sections on [0, 1] that are skinned, and each one's distance from its input."""
        out: list[BSplineCurve] = []
        errs = np.zeros(len(self.sections))
        if mode == "approximate":
            if tol is None:
                pts = np.concatenate([c.poles for c in self.sections])
                tol = DEFAULT_APPROX_TOLERANCE * max(float(np.linalg.norm(pts.max(0) - pts.min(0))), 1e-300)
                self._built["tolerance"] = tol
            for i, c in enumerate(self.sections):
                try:
                    fit, e = simplify_section(c, tol)
                except InvalidInput as exc:
                    if exc.field and exc.field[0] == "tolerance":
                        raise InvalidInput(f"section {i}: {exc.message}", code=exc.code, field=("tolerance",)) from None
                    raise _knot_error(exc, i) from None
                out.append(fit)
                errs[i] = e
            return tuple(out), errs
        for i, c in enumerate(self.sections):
            if c.degree > 3:
                raise InvalidInput(
                    f"section {i} has degree {c.degree}: T-spline skinning is bicubic; elevation cannot lower a "
                    'degree (use mode "approximate")',
                    code="degree_too_high",
                    field=("sections", i),
                )
            cc = c.reparametrized(0.0, 1.0).elevated(3)
            inner = cc.mults[1:-1]
            if np.any(inner > 1):
                j = int(np.flatnonzero(inner > 1)[0]) + 1
                raise InvalidInput(
                    f"section {i} is only C{3 - int(inner.max())} at its knot {float(cc.knots[j]):.17g} (multiplicity "
                    f"{int(cc.mults[j])} as a cubic): the T-mesh has one t-line per knot, so only cubic C² sections "
                    'are interpolated exactly (use mode "approximate")',
                    code="section_not_c2",
                    field=("sections", i),
                )
            out.append(cc)
        return tuple(out), errs

    def _build(self, used: tuple[BSplineCurve, ...], u: np.ndarray, layout: str) -> None:
        inner = self._snap([c.knots[1:-1].copy() for c in used])
        used = tuple(
            BSplineCurve(3, np.concatenate([[0.0], ks, [1.0]]), c.mults, c.poles, c.weights)
            for c, ks in zip(used, inner, strict=True)
        )
        self._built["used"] = used
        rational = [c.rational for c in used]
        spans = [np.diff(np.concatenate([[0.0], k, [1.0]])) for k in inner]
        delta = min(min(float(s[0]), float(s[-1])) for s in spans) / 3.0
        while delta >= _MIN_DELTA:
            try:
                self._assemble(used, inner, rational, u, layout, delta)
                return
            except _WeightRetry:
                delta *= 0.5
        raise InvalidInput(
            f"the rational sections' weights give a non-positive T-spline weight even with the t boundary lines "
            f"{_MIN_DELTA:g} outside [0, 1]; rescale the sections' weights",
            code="weight_not_positive",
            field=("sections",),
        )

    def _snap(self, inner: list[np.ndarray]) -> list[np.ndarray]:
        """Interior knots of different sections within SNAP_KNOTS are made equal; closer than the T-mesh's
        MIN_KNOT_SPACING otherwise is refused (the mesh needs distinct t-lines that far apart)."""
        seen: list[float] = [0.0, 1.0]
        owner: list[int] = [-1, -1]
        out = []
        for i, ks in enumerate(inner):
            new = ks.copy()
            for j, x in enumerate(ks.tolist()):
                arr = np.asarray(seen)
                d = np.abs(arr - x)
                m = int(np.argmin(d))
                if d[m] <= SNAP_KNOTS and owner[m] != -1:
                    new[j] = arr[m]
                    continue
                if d[m] < 2.0 * limits.MIN_KNOT_SPACING:  # the mesh's t-range is at most 5/3
                    other = "the domain end" if owner[m] == -1 else f"a knot of section {owner[m]}"
                    raise InvalidInput(
                        f"knot {x:.17g} of section {i} (domain mapped onto [0, 1]) is closer than "
                        f"{limits.MIN_KNOT_SPACING:g} to {other} ({arr[m]:.17g}): the T-mesh needs distinct t-lines",
                        code="knots_too_close",
                        field=("sections", i),
                    )
                seen.append(x)
                owner.append(i)
            out.append(new)
        return out

    def _assemble(
        self,
        used: tuple[BSplineCurve, ...],
        inner: list[np.ndarray],
        rational: list[bool],
        u: np.ndarray,
        layout: str,
        delta: float,
    ) -> None:
        n_sec = len(used)
        t0, t1 = -delta, 1.0 + delta
        any_rational = any(rational)
        # s-lines: (u_k - h_k, u_k, u_k + h_k), h_k = min of the neighbouring gaps / 3
        gaps = np.diff(u)
        h = np.array([min(gaps[max(k - 1, 0)], gaps[min(k, n_sec - 2)]) / 3.0 for k in range(n_sec)])
        lines: list[_Line] = []
        splits: list[tuple[np.ndarray, np.ndarray]] = []
        for k in range(n_sec):
            ks = inner[k]
            if layout == "full" or rational[k]:
                left, right = ks, ks
            else:
                left, right = ks[0::2], ks[1::2]
            splits.append((left, right))
            lines += [
                _Line(float(u[k] - h[k]), k, "left", left),
                _Line(float(u[k]), k, "section", ks),
                _Line(float(u[k] + h[k]), k, "right", right),
            ]
        s_all = np.array([ln.s for ln in lines])
        if np.any(np.diff(s_all) <= 0.0):  # pragma: no cover - u strictly increasing and h_k < gaps / 2
            raise RuntimeError("mesh lines out of order")
        n_lines = s_all.size
        pad = np.concatenate([[s_all[0]] * 2, s_all, [s_all[-1]] * 2])
        rows: list[np.ndarray] = []
        for k in range(n_sec):
            left, right = splits[k]
            cm, mid, cp = _section_rows(used, u, k, inner, left, right, pad, s_all, float(h[k]), t0, t1)
            if not rational[k]:
                cm[:, 3], mid[:, 3], cp[:, 3] = 1.0, 1.0, 1.0
            elif min(cm[:, 3].min(), cp[:, 3].min(), mid[:, 3].min()) < limits.MIN_WEIGHT:
                raise _WeightRetry
            rows += [cm, mid, cp]
        # vertices, line by line (bottom to top), and edges
        st: list[tuple[float, float]] = []
        hom_pts: list[np.ndarray] = []
        index: dict[tuple[int, float], int] = {}
        line_knots: list[np.ndarray] = []
        for j, ln in enumerate(lines):
            ts = np.concatenate([[t0, 0.0], ln.inner, [1.0, t1]])
            line_knots.append(ts)
            for m, tv in enumerate(ts.tolist()):
                index[(j, tv)] = len(st)
                st.append((ln.s, tv))
                hom_pts.append(rows[j][m])
        edges: list[tuple[int, int]] = []
        for j, ts in enumerate(line_knots):
            tl = ts.tolist()
            edges += [(index[(j, p)], index[(j, q)]) for p, q in zip(tl[:-1], tl[1:], strict=True)]
        boundary = (t0, 0.0, 1.0, t1)
        for j in range(n_lines - 1):
            a_ln, b_ln = lines[j], lines[j + 1]
            gap: tuple[float, ...] = boundary
            if a_ln.section == b_ln.section:  # left|section or section|right: the section's share
                share = a_ln.inner if a_ln.role == "left" else b_ln.inner
                gap = boundary + tuple(share.tolist())
            edges += [(index[(j, tv)], index[(j + 1, tv)]) for tv in sorted(gap)]
        if len(st) > MAX_VERTICES:
            raise InvalidInput(
                f"the T-mesh would have {len(st)} vertices (at most {MAX_VERTICES})",
                code="too_many_knots",
                field=("sections",),
            )
        n_t = np.unique(np.concatenate(line_knots)).size
        if n_t > limits.MAX_POLES_PER_DIRECTION or n_t * n_lines > limits.MAX_POLES:
            raise InvalidInput(
                f"the sections have {n_t - 4} distinct interior knots together; the T-spline's global grid "
                f"{n_lines} x {n_t} exceeds the limits ({limits.MAX_POLES_PER_DIRECTION} per direction, "
                f"{limits.MAX_POLES} in all)",
                code="too_many_knots",
                field=("sections",),
            )
        hom = np.array(hom_pts)
        weights = hom[:, 3] if any_rational else None
        points = hom[:, :3] / hom[:, 3:4]
        try:
            ts_surface = TSplineSurface(np.array(st), points, weights, np.array(edges, dtype=np.int64), "nurbs")
        except InvalidInput as exc:  # e.g. a weight ratio above the limit
            raise InvalidInput(exc.message, code=exc.code, field=("sections",)) from None
        self._built.update(
            rows=tuple(frozen(r) for r in rows),
            line_knots=tuple(frozen(k) for k in line_knots),
            rational=any_rational,
            tspline=ts_surface,
            lines=tuple(lines),
            inner=tuple(frozen(k) for k in inner),
            delta=delta,
            s_lines=frozen(s_all),
        )

    # ----------------------------------------------------------------- spec
    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": self.kind,
            "sections": [c.to_spec() for c in self.sections],
            "mode": self.mode,
            "layout": self.layout,
        }
        if self.u_params is not None:
            out["u_params"] = self.u_params.tolist()
        if self.tolerance is not None:
            out["tolerance"] = self.tolerance
        return out

    # ----------------------------------------------------------------- results
    def as_tspline(self) -> TSplineSurface:
        """The constructed T-spline (its (s, t) are this surface's (u, v))."""
        return self._built["tspline"]  # type: ignore[no-any-return]

    @property
    def params(self) -> np.ndarray:
        """u_k, normalized onto [0, 1]."""
        return self._built["u"]  # type: ignore[no-any-return]

    @property
    def skinned_sections(self) -> tuple[BSplineCurve, ...]:
        """The cubic C² sections on [0, 1] the T-spline interpolates (the inputs, or their simplifications)."""
        return self._built["used"]  # type: ignore[no-any-return]

    @property
    def approximation_errors(self) -> np.ndarray:
        """Per section, the measured distance of the skinned section from the input (0 when interpolating)."""
        return self._built["approx"]  # type: ignore[no-any-return]

    @property
    def effective_tolerance(self) -> float | None:
        """The approximate mode's tolerance (given or default); None when interpolating."""
        if self._built["mode"] != "approximate":
            return None
        return self.tolerance if self.tolerance is not None else float(self._built["tolerance"])

    def mesh_lines(self) -> list[dict[str, Any]]:
        """Per vertical line of the T-mesh: s, section, role (left / section / right), its t-knots inside (0, 1)."""
        return [
            {"s": ln.s, "section": ln.section, "role": ln.role, "knots": ln.inner.tolist()}
            for ln in self._built["lines"]
        ]

    def section_residuals(self, n: int = RESIDUAL_SAMPLES) -> np.ndarray:
        """(K+1, m) distances |S(u_k, v) - C_k(v)| (input sections; v on [0, 1] plus every t-knot)."""
        vs = self._residual_v(n)
        out = np.empty((len(self.sections), vs.size))
        for k, uk in enumerate(self.params.tolist()):
            ours = self.derivatives(np.full(vs.size, uk), vs, 0)[:, 0, 0]
            out[k] = np.linalg.norm(ours - self._section_points(k, vs), axis=-1)
        return out

    def _residual_v(self, n: int) -> np.ndarray:
        _, kv = self.knot_lines()
        return np.unique(np.concatenate([np.linspace(0.0, 1.0, n), kv]))

    def _section_points(self, k: int, v: np.ndarray, skinned: bool = False) -> np.ndarray:
        if skinned:
            return self.skinned_sections[k](v)
        c = self.sections[k]
        a, b = c.domain()
        return c(a + v * (b - a))

    # ----------------------------------------------------------------- Surface protocol
    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """The T-spline's blending-function sum (``TSplineSurface.derivatives``) at (s, t) = (u, v)."""
        return self.as_tspline().derivatives(u, v, nder)

    def to_bspline(self) -> Conversion:
        """The T-spline's global refinement to one clamped bicubic NURBS (math-spec §11.5(a)), exact."""
        if "conversion" not in self._built:
            self._built["conversion"] = Conversion(
                (self.global_nurbs(),),
                True,
                0.0,
                identity_map,
                "tspline_skinning: T-spline global refinement (line curves refined to the global t-knots)",
            )
        return self._built["conversion"]  # type: ignore[no-any-return]

    def global_nurbs(self) -> BSplineSurface:
        """math-spec §11.5(a) on this mesh, where every vertical line is full: each anchor's s-blending
        function is one function of the global s basis [s_0 x3, s_1, ..., s_{N-2}, s_{N-1} x3] (α = identity),
        so the NURBS is the line curves, each refined by Boehm insertion (P&T A5.1) to the union of all
        t-knots, stacked along s and clamped to [0, 1]² (§3.3). The same surface and poles as
        ``as_tspline().to_nurbs()`` (which refines anchor by anchor) at the cost of one knot insertion
        per line and knot."""
        s_lines = self._built["s_lines"]
        knots = self._built["line_knots"]
        t_all = np.unique(np.concatenate(knots))
        t0, t1 = float(t_all[0]), float(t_all[-1])
        inner_all = t_all[(t_all > 0.0) & (t_all < 1.0)]
        grid = []
        for ks, row in zip(knots, self._built["rows"], strict=True):
            own = ks[(ks > 0.0) & (ks < 1.0)]
            flat = _padded(own, t0, t1)
            h = np.array(row)
            for x in np.setdiff1d(inner_all, own):
                flat, h = insert_knot_1d(flat, 3, h, float(x))
            grid.append(h)
        hom = np.stack(grid)  # (N, M, 4)
        s_flat = np.concatenate([[s_lines[0]] * 3, s_lines, [s_lines[-1]] * 3])[1:-1]
        s_flat, hom = _segment_1d(s_flat, 3, hom, 0.0, 1.0)
        t_flat, hv = _segment_1d(_padded(inner_all, t0, t1), 3, np.swapaxes(hom, 0, 1), 0.0, 1.0)
        return BSplineSurface.from_homogeneous(3, 3, s_flat, t_flat, np.swapaxes(hv, 0, 1), self._built["rational"])

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        return self.as_tspline().knot_lines()

    def control_points(self) -> np.ndarray:
        return self.as_tspline().points

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """``S(u_k, v) - C_k(v)`` at the samples on the section lines u = u_k (exactly), from ``points``.

        Interpolate mode: ``interpolates_sections`` (distances to the input sections). Approximate mode:
        ``interpolates_skinned_sections`` (to the simplified sections, exact) and ``within_tolerance``
        (``max(0, |S - C_k| - tolerance)`` against the input sections).
        """
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        exact: list[np.ndarray] = []
        loose: list[np.ndarray] = []
        approximate = self._built["mode"] == "approximate"
        for k, uk in enumerate(self.params.tolist()):
            sel = np.flatnonzero(u == uk)
            if sel.size == 0:
                continue
            vv = np.clip(v[sel], 0.0, 1.0)
            exact.append(np.linalg.norm(pts[sel] - self._section_points(k, vv, skinned=approximate), axis=-1))
            if approximate:
                d = np.linalg.norm(pts[sel] - self._section_points(k, vv), axis=-1)
                loose.append(np.maximum(d - float(self.effective_tolerance or 0.0), 0.0))
        if not exact:
            return []
        if not approximate:
            return [("interpolates_sections", np.concatenate(exact))]
        return [
            ("interpolates_skinned_sections", np.concatenate(exact)),
            ("within_tolerance", np.concatenate(loose)),
        ]


class _WeightRetry(Exception):
    """Internal: a rational section's padded weights went non-positive; retry with a smaller δ."""


# ======================================================================= the report
def skinning_report(
    surface: TSplineSkinningSurface, kernel: EvalKernel, samples: int = RESIDUAL_SAMPLES
) -> dict[str, Any]:
    """Control points of the T-spline against NURBS skinning, and the interpolation residual through OCCT.

    The NURBS side is ``SkinningSurface`` of the same input sections with the same (normalized) u_params
    and u_degree 3 (lowered to K by that class for K < 3); its count is nu x nv poles. The OCCT residual
    evaluates the converted NURBS with the kernel (``Geom_BSplineSurface::D0``) at (u_k, v), v on
    ``samples`` values of [0, 1] plus every t-knot, against the input section C_k(v).

    Args:
        surface: a T-spline skinning.
        kernel: the OCCT side (``converters.occt``).
        samples: values of v per section (>= 2).

    Returns:
        A JSON-ready dict: ``sections``, ``mode``, ``layout``, ``u_params``, ``tspline_control_points``,
        ``tspline_mesh_lines``, ``tspline_edges``, ``vertices_per_line``, ``nurbs_skinning``
        (``control_points``, ``shape``, ``u_degree``, ``merged_interior_knots``, or ``error``),
        ``control_point_ratio``, ``interior_knots_per_section`` (skinned), ``input_interior_knots_per_section``,
        ``converted_nurbs_shape``, ``size``, ``max_residual_numpy``, ``max_residual_occt``,
        ``relative_residual_occt``, ``residual_samples_per_section``, ``occt_version``; approximate mode
        adds ``tolerance`` and ``approximation_errors``.

    Raises:
        InvalidInput: samples outside 2..MAX_CHECK_SAMPLES x 10 (code ``samples_out_of_range``).
    """
    if isinstance(samples, bool) or not isinstance(samples, int) or not 2 <= samples <= 10 * limits.MAX_CHECK_SAMPLES:
        raise InvalidInput(
            f"samples must be between 2 and {10 * limits.MAX_CHECK_SAMPLES}",
            code="samples_out_of_range",
            field=("samples",),
        )
    ts = surface.as_tspline()
    conv = surface.to_bspline()
    patch = conv.patches[0]
    vs = surface._residual_v(samples)
    native = surface.section_residuals(samples)
    occt_res = np.empty_like(native)
    for k, uk in enumerate(surface.params.tolist()):
        pts = kernel.evaluate(patch, np.full(vs.size, uk), vs, 0)[:, 0, 0]
        occt_res[k] = np.linalg.norm(pts - surface._section_points(k, vs), axis=-1)
    size = surface.size()
    nurbs: dict[str, Any]
    try:
        sk = SkinningSurface(surface.sections, surface.params, 3)
        nu, nv = sk.surface.poles.shape[:2]
        nurbs = {
            "control_points": int(nu * nv),
            "shape": [int(nu), int(nv)],
            "u_degree": int(sk.surface.u_degree),
            "merged_interior_knots": int(sk.surface.v_knots.size - 2),
        }
    except InvalidInput as exc:
        nurbs = {"control_points": None, "error": f"{exc.code}: {exc.message}"}
    n_t = int(ts.st.shape[0])
    lines = surface.mesh_lines()
    out: dict[str, Any] = {
        "sections": len(surface.sections),
        "mode": surface.mode,
        "layout": surface.layout,
        "u_params": surface.params.tolist(),
        "tspline_control_points": n_t,
        "tspline_mesh_lines": len(lines),
        "tspline_edges": int(ts.topology.edges.shape[0]),
        "vertices_per_line": [len(ln["knots"]) + 4 for ln in lines],
        "nurbs_skinning": nurbs,
        "control_point_ratio": (n_t / nurbs["control_points"]) if nurbs.get("control_points") else None,
        "interior_knots_per_section": [int(c.knots.size - 2) for c in surface.skinned_sections],
        "input_interior_knots_per_section": [int(c.knots.size - 2) for c in surface.sections],
        "converted_nurbs_shape": [int(x) for x in patch.poles.shape[:2]],
        "size": size,
        "max_residual_numpy": float(native.max()),
        "max_residual_occt": float(occt_res.max()),
        "relative_residual_occt": float(occt_res.max()) / size,
        "residual_samples_per_section": int(vs.size),
        "occt_version": kernel.occt_version(),
    }
    if surface.mode == "approximate":
        out["tolerance"] = surface.effective_tolerance
        out["approximation_errors"] = surface.approximation_errors.tolist()
    return out


# ======================================================================= examples
def _bspline_spec(
    knots: Sequence[float], poles: Sequence[Sequence[float]], weights: Sequence[float] | None = None
) -> Spec:
    """A clamped cubic B-spline curve spec on [0, 1] with the given interior knots."""
    out: Spec = {
        "kind": "bspline_curve",
        "degree": 3,
        "knots": [0.0, *[float(x) for x in knots], 1.0],
        "mults": [4] + [1] * len(knots) + [4],
        "poles": [[float(c) for c in p] for p in poles],
    }
    if weights is not None:
        out["weights"] = [float(w) for w in weights]
    return out


def _section(y: float, knots: Sequence[float], amp: float, freq: float, phase: float) -> Spec:
    """A cubic section in the plane y = const: x from 0 to 4, z a wave, poles at the Greville abscissae."""
    flat = np.concatenate([[0.0] * 4, np.asarray(knots, dtype=np.float64), [1.0] * 4])
    g = (flat[1:-3] + flat[2:-2] + flat[3:-1]) / 3.0
    poles = [[4.0 * x, y + 0.15 * sin(2.0 * pi * x), amp * sin(freq * pi * x + phase) + 0.3 * x] for x in g]
    return _bspline_spec(knots, poles)


def _four_sections() -> Spec:
    """Four cubic sections with 3, 5, 7 and 9 interior knots, no knot shared (24 distinct)."""
    knot_sets = [
        [0.21, 0.48, 0.77],
        [0.12, 0.31, 0.52, 0.69, 0.88],
        [0.09, 0.23, 0.36, 0.5, 0.62, 0.79, 0.91],
        [0.07, 0.17, 0.27, 0.39, 0.45, 0.56, 0.67, 0.74, 0.84],
    ]
    secs = [
        _section(0.0, knot_sets[0], 0.5, 1.0, 0.0),
        _section(1.2, knot_sets[1], 0.7, 2.0, 0.3),
        _section(2.1, knot_sets[2], 0.4, 3.0, 0.8),
        _section(3.5, knot_sets[3], 0.6, 2.5, 1.1),
    ]
    return {"kind": "tspline_skinning", "sections": secs}


def _six_sections() -> Spec:
    """Six cubic sections, 4 to 8 interior knots each at different places, given u_params."""
    rng_knots = [
        [0.15, 0.4, 0.6, 0.85],
        [0.1, 0.28, 0.47, 0.63, 0.81],
        [0.08, 0.2, 0.33, 0.55, 0.71, 0.9],
        [0.13, 0.26, 0.38, 0.5, 0.66, 0.78, 0.93],
        [0.05, 0.18, 0.3, 0.42, 0.58, 0.69, 0.8, 0.95],
        [0.22, 0.44, 0.57, 0.73, 0.87],
    ]
    secs = [_section(0.8 * k, ks, 0.3 + 0.1 * k, 1.5 + 0.4 * k, 0.5 * k) for k, ks in enumerate(rng_knots)]
    return {"kind": "tspline_skinning", "sections": secs, "u_params": [0.0, 0.15, 0.35, 0.5, 0.7, 1.0]}


def _rational_mix() -> Spec:
    """Four sections: a cubic Bézier, a rational cubic (a circular quarter arc, elevated), two B-splines."""
    r = 1.5
    # the quarter circle of radius r in the plane y = 1 as a rational quadratic, elevated to a cubic by hand
    s2 = 1.0 / sqrt(2.0)
    quad = [[r, 1.0, 0.0], [r, 1.0, r], [0.0, 1.0, r]]
    wq = [1.0, s2, 1.0]
    hom = [[p[0] * w, p[1] * w, p[2] * w, w] for p, w in zip(quad, wq, strict=True)]
    cub = [
        hom[0],
        [(hom[0][i] + 2 * hom[1][i]) / 3 for i in range(4)],
        [(2 * hom[1][i] + hom[2][i]) / 3 for i in range(4)],
        hom[2],
    ]
    arc = {
        "kind": "bezier_curve",
        "poles": [[c[0] / c[3], c[1] / c[3], c[2] / c[3]] for c in cub],
        "weights": [c[3] for c in cub],
    }
    first = {"kind": "bezier_curve", "poles": [[1.6, 0.0, 0.0], [1.7, 0.0, 0.8], [0.8, 0.0, 1.7], [0.0, 0.0, 1.6]]}
    third = _bspline_spec(
        [0.3, 0.55, 0.8],
        [
            [1.4, 2.0, 0.0],
            [1.5, 2.0, 0.4],
            [1.4, 2.1, 0.8],
            [1.1, 2.0, 1.1],
            [0.7, 1.9, 1.35],
            [0.3, 2.0, 1.45],
            [0.0, 2.0, 1.4],
        ],
    )
    fourth = _bspline_spec(
        [0.2, 0.4, 0.6, 0.7, 0.9],
        [
            [1.2, 3.0, 0.0],
            [1.25, 3.0, 0.3],
            [1.25, 3.05, 0.5],
            [1.2, 3.1, 0.7],
            [1.0, 3.0, 1.0],
            [0.8, 2.9, 1.1],
            [0.5, 3.0, 1.2],
            [0.25, 3.0, 1.25],
            [0.0, 3.0, 1.2],
        ],
    )
    return {"kind": "tspline_skinning", "sections": [first, arc, third, fourth]}


def _dense_sections() -> Spec:
    """Approximate mode: four sections given as cubic interpolants with 15-20 knots, simplified within 1e-3."""
    secs = []
    for k, n in enumerate((15, 17, 19, 20)):
        knots = [round((i + 0.3 * ((i * 7 + k) % 3) / 3.0) / (n + 1), 6) for i in range(1, n + 1)]
        secs.append(_section(1.0 * k, knots, 0.5 + 0.1 * k, 1.2 + 0.3 * k, 0.4 * k))
    return {"kind": "tspline_skinning", "sections": secs, "mode": "approximate", "tolerance": 1.0e-3}


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "tspline_skinning_four_sections": (
        "T-spline skinning of 4 cubic sections with 3, 5, 7, 9 interior knots (none shared)",
        _four_sections,
    ),
    "tspline_skinning_six_sections": (
        "T-spline skinning of 6 cubic sections with 4-8 interior knots each, given u_params",
        _six_sections,
    ),
    "tspline_skinning_rational_mix": (
        "T-spline skinning of 4 sections: Bézier, rational circular arc, two B-splines with different knots",
        _rational_mix,
    ),
    "tspline_skinning_approximate": (
        "approximate T-spline skinning: 4 dense sections simplified within 1e-3, then skinned exactly",
        _dense_sections,
    ),
}
