"""Surfaces through data: tensor-product interpolation of a point grid, and skinning of section curves.

math-spec §1.5 (Bézier interpolation, erratum E11), §3 and §5 (skinning, P&T §9.2.5 / §10.3).
Both constructions are *defined* as the tensor spline they solve for: the interpolant is the
Bézier or B-spline surface whose poles solve the collocation systems, so that surface's own
evaluator is the construction's native evaluator (de Casteljau for the Bézier method, Cox-de Boor
for the B-spline method and for skinning). What the cross-check adds on top of comparing that
evaluator with OCCT is the defining property itself (``closed_form``: the surface passes through
its points / sections) and OCCT's own interpolation of the same data (``oracles``).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from math import sqrt
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.basis import bernstein, collocation_matrix
from ..core.bezier import BezierSurface
from ..core.bspline import BSplineSurface
from ..core.curves import BSplineCurve, check_sections, make_compatible
from ..core.errors import InvalidInput, prefixed
from ..core.surface import Conversion, Domain, Oracle, Surface, identity_map
from ..core.validate import as_float_array, check_degree, check_points, frozen

__all__ = [
    "InterpolationSurface",
    "SkinningSurface",
    "PARAMETRIZATIONS",
    "MAX_CONDITION",
    "averaged_parameters",
    "averaged_knots",
    "bezier_interpolation_matrix",
    "bezier_interpolation_two_pass",
    "EXAMPLES",
]

#: how data parameters are computed when none are given.
PARAMETRIZATIONS = ("chord_length", "centripetal", "uniform")
#: collocation matrices with a larger 2-norm condition number are refused (numerically singular).
MAX_CONDITION = 1.0e12

Spec = dict[str, Any]


# ----------------------------------------------------------------- parameters and knots
def _choice(value: Any, allowed: Sequence[str], name: str) -> str:
    if not isinstance(value, str) or value not in allowed:
        raise InvalidInput(
            f"{name} must be one of {', '.join(allowed)}; got {value!r}", code="bad_value", field=(name,)
        )
    return value


def _check_increasing(t: np.ndarray, field_path: Callable[[int], tuple[str | int, ...]], what: str) -> None:
    """Strictly increasing with gaps >= MIN_KNOT_SPACING x range; repeated values are erratum E11."""
    d = np.diff(t)
    span = float(t[-1] - t[0])
    rep = d == 0.0
    if rep.any():
        i = int(np.flatnonzero(rep)[0]) + 1
        raise InvalidInput(
            f"{what} {i - 1} and {i} are equal ({t[i]:.17g}): the interpolation matrix is singular when two "
            "parameters coincide (math-spec erratum E11)",
            code="repeated_params",
            field=field_path(i),
        )
    dec = d < 0.0
    if dec.any():
        i = int(np.flatnonzero(dec)[0]) + 1
        raise InvalidInput(
            f"{what} must be strictly increasing ({what} {i} = {t[i]:.17g} < {t[i - 1]:.17g})",
            code="params_not_increasing",
            field=field_path(i),
        )
    close = d < limits.MIN_KNOT_SPACING * span
    if close.any():
        i = int(np.flatnonzero(close)[0]) + 1
        raise InvalidInput(
            f"{what} {i - 1} and {i} are closer than {limits.MIN_KNOT_SPACING:g} x their range: numerically "
            "repeated parameters (math-spec erratum E11)",
            code="repeated_params",
            field=field_path(i),
        )


def _given_params(value: Any, n: int, name: str, what: str = "data rows along that direction") -> np.ndarray:
    """Given parameters, validated and normalized affinely onto [0, 1]."""
    t = as_float_array(value, (name,), ndim=1)
    if t.size != n:
        raise InvalidInput(
            f"{name} has {t.size} values but there are {n} {what}",
            code="length_mismatch",
            field=(name,),
        )
    _check_increasing(t, lambda i: (name, i), name)
    out = (t - t[0]) / (t[-1] - t[0])
    out[0], out[-1] = 0.0, 1.0
    return out


def averaged_parameters(points: np.ndarray, method: str) -> np.ndarray:
    """Parameters for the rows of ``points`` along axis 0, averaged over the other axes.

    Chord length (P&T eq. 9.5) or centripetal (eq. 9.6) per column, normalized to [0, 1] and
    averaged over the columns whose total length is positive (P&T A9.3; §10.3 for skinning on the
    columns of compatible poles). ``uniform`` gives ``k / n``.

    Args:
        points: (n+1, ..., 3).
        method: one of ``PARAMETRIZATIONS``.

    Returns:
        (n+1,) non-decreasing values with t[0] = 0, t[-1] = 1 (not checked for repeats here).

    Raises:
        InvalidInput: every column has zero length (code ``degenerate_parametrization``).
    """
    n1 = points.shape[0]
    if method == "uniform":
        return np.linspace(0.0, 1.0, n1)
    d = np.linalg.norm(np.diff(points, axis=0), axis=-1).reshape(n1 - 1, -1)
    if method == "centripetal":
        d = np.sqrt(d)
    total = d.sum(axis=0)
    scale = float(np.abs(points).max()) if points.size else 0.0
    ok = total > 1e-14 * max(scale, 1e-300)
    if not ok.any():
        raise InvalidInput(
            f"{method} parameters are undefined: every row of points along this direction has zero length; "
            "give the parameters or use parametrization 'uniform'",
            code="degenerate_parametrization",
            field=("parametrization",),
        )
    cum = np.concatenate([np.zeros((1, int(ok.sum()))), np.cumsum(d[:, ok], axis=0) / total[ok]], axis=0)
    t = cum.mean(axis=1)
    t[0], t[-1] = 0.0, 1.0
    return t


def averaged_knots(t: np.ndarray, p: int) -> np.ndarray:
    """The flat knot vector of the averaging technique (P&T eq. 9.8) for parameters t_0..t_n, degree p.

    ``[0]*(p+1), (t_j + ... + t_{j+p-1}) / p for j = 1..n-p, [1]*(p+1)``; with it every basis
    function N_i is positive at t_i, so the collocation matrix is non-singular (Schoenberg–Whitney).
    """
    n = t.size - 1
    inner = [float(np.mean(t[j : j + p])) for j in range(1, n - p + 1)]
    return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])


def _check_condition(a: np.ndarray, name: str) -> None:
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        c = float(np.linalg.cond(a))
    if not np.isfinite(c) or c > MAX_CONDITION:
        raise InvalidInput(
            f"the {name} collocation matrix is numerically singular (condition number {c:.3g} > {MAX_CONDITION:g});"
            " spread the parameters or lower the degree",
            code="ill_conditioned",
            field=(name,),
        )


def bezier_interpolation_matrix(x: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``P = U⁻¹ X V⁻¹`` (Ch.9 §4(1) algorithm 1) with ``U[k,i] = B_i^m(u_k)``, ``V[j,l] = B_j^n(v_l)``.

    Args:
        x: (m+1, n+1, c) data, x[k, l] at (u_k, v_l).
        u, v: pairwise distinct parameters (m+1,), (n+1,).

    Returns:
        (m+1, n+1, c) Bézier control net.
    """
    m, n = u.size - 1, v.size - 1
    u_mat = bernstein(m, u)  # U[k, i]
    v_mat = bernstein(n, v).T  # V[j, l] = B_j(v_l)
    u_inv = np.linalg.inv(u_mat)
    v_inv = np.linalg.inv(v_mat)
    return np.einsum("ik,klc,lj->ijc", u_inv, x, v_inv)


def bezier_interpolation_two_pass(x: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Ch.9 §4(1) algorithm 2: ``X = D V`` row by row (curve interpolations in v), then ``D = U P`` column
    by column (curve interpolations in u)."""
    m, n = u.size - 1, v.size - 1
    bu = bernstein(m, u)  # (k, i)
    bv = bernstein(n, v)  # (l, j)
    d = np.empty((m + 1, n + 1, x.shape[-1]))
    for k in range(m + 1):  # curve through x[k, :] at v_l: sum_j D[k, j] B_j(v_l) = x[k, l]
        d[k] = np.linalg.solve(bv, x[k])
    p = np.empty_like(d)
    for j in range(n + 1):  # curve through D[:, j] at u_k: sum_i P[i, j] B_i(u_k) = D[k, j]
        p[:, j] = np.linalg.solve(bu, d[:, j])
    return p


def _int_field(spec: Mapping[str, Any], name: str, default: int) -> int:
    return check_degree(spec.get(name, default), (name,))


# ----------------------------------------------------------------- interpolation
@dataclass(frozen=True, eq=False)
class InterpolationSurface(Surface):
    """A tensor-product surface through a grid of points (Ch.9 §4(1); P&T §9.2.5).

    ``method="bezier"``: the Bézier surface of degree (nu-1, nv-1) with ``S(u_k, v_l) = x_kl``,
    solved as ``P = U⁻¹ X V⁻¹`` (``bezier_solver="matrix"``) or by two passes of curve
    interpolation (``"two_pass"``); evaluated by de Casteljau (``BezierSurface``).
    ``method="bspline"``: global interpolation of degrees (u_degree, v_degree), lowered to
    (nu-1, nv-1) when there are fewer points, on averaged knots (P&T eq. 9.8); evaluated by
    Cox-de Boor (``BSplineSurface``). The solved spline *is* the construction.

    Attributes:
        points: (nu, nv, 3) data, ``points[k, l]`` at ``(u_k, v_l)``; nu, nv >= 2.
        u_params, v_params: the given parameters (strictly increasing; normalized to [0, 1]) or None
            (computed by ``parametrization``, averaged over the rows / columns).
        method: ``"bezier"`` or ``"bspline"``.
        u_degree, v_degree: requested B-spline degrees (ignored by the Bézier method).
        parametrization: ``"chord_length"``, ``"centripetal"`` or ``"uniform"``.
        bezier_solver: ``"matrix"`` or ``"two_pass"``.

    Raises:
        InvalidInput: codes ``too_few_points``, ``length_mismatch``, ``repeated_params``,
            ``params_not_increasing``, ``degree_out_of_range``, ``bad_value``, ``ill_conditioned``,
            ``degenerate_parametrization`` and those of ``check_points``.
    """

    kind: ClassVar[str] = "interpolation"

    points: np.ndarray
    u_params: np.ndarray | None = None
    v_params: np.ndarray | None = None
    method: str = "bspline"
    u_degree: int = 3
    v_degree: int = 3
    parametrization: str = "chord_length"
    bezier_solver: str = "matrix"
    _solved: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        pts = check_points(self.points, ("points",), ndim=2)
        nu, nv = pts.shape[:2]
        if nu < 2 or nv < 2:
            raise InvalidInput(
                f"at least 2 x 2 points are needed, got {nu} x {nv}", code="too_few_points", field=("points",)
            )
        if nu > limits.MAX_POLES_PER_DIRECTION or nv > limits.MAX_POLES_PER_DIRECTION or nu * nv > limits.MAX_POLES:
            raise InvalidInput(
                f"at most {limits.MAX_POLES_PER_DIRECTION} points per direction and {limits.MAX_POLES} in all",
                code="too_many_points",
                field=("points",),
            )
        method = _choice(self.method, ("bezier", "bspline"), "method")
        par = _choice(self.parametrization, PARAMETRIZATIONS, "parametrization")
        solver = _choice(self.bezier_solver, ("matrix", "two_pass"), "bezier_solver")
        p_req = check_degree(self.u_degree, ("u_degree",))
        q_req = check_degree(self.v_degree, ("v_degree",))
        set_ = object.__setattr__
        set_(self, "points", frozen(pts))
        raw_u = None if self.u_params is None else frozen(as_float_array(self.u_params, ("u_params",), ndim=1))
        raw_v = None if self.v_params is None else frozen(as_float_array(self.v_params, ("v_params",), ndim=1))
        set_(self, "u_params", raw_u)
        set_(self, "v_params", raw_v)
        set_(self, "u_degree", p_req)
        set_(self, "v_degree", q_req)

        for name, d in (("u", nu - 1), ("v", nv - 1)):
            if method == "bezier" and d > limits.MAX_DEGREE:
                raise InvalidInput(
                    f"Bézier interpolation of {d + 1} points along {name} needs degree {d} > {limits.MAX_DEGREE} "
                    "(OCCT's maximum); use method 'bspline'",
                    code="degree_out_of_range",
                    field=("points",),
                )
        if raw_u is not None:
            u = _given_params(raw_u, nu, "u_params")
        else:
            u = averaged_parameters(pts, par)
            _check_increasing(u, lambda i: ("points", i), f"{par} u parameters of rows")
        if raw_v is not None:
            v = _given_params(raw_v, nv, "v_params")
        else:
            v = averaged_parameters(np.swapaxes(pts, 0, 1), par)
            _check_increasing(v, lambda j: ("points", 0, j), f"{par} v parameters of columns")

        if method == "bezier":
            _check_condition(bernstein(nu - 1, u), "u_params")
            _check_condition(bernstein(nv - 1, v), "v_params")
            solve = bezier_interpolation_matrix if solver == "matrix" else bezier_interpolation_two_pass
            net = solve(pts, u, v)
            interpolant: BezierSurface | BSplineSurface = BezierSurface(net)
            desc = f"Bézier interpolation, degree ({nu - 1}, {nv - 1}), solver {solver} (P = U⁻¹XV⁻¹)"
            p, q = nu - 1, nv - 1
        else:
            p, q = min(p_req, nu - 1), min(q_req, nv - 1)
            u_flat, v_flat = averaged_knots(u, p), averaged_knots(v, q)
            a_u = collocation_matrix(u_flat, p, nu, u)
            a_v = collocation_matrix(v_flat, q, nv, v)
            _check_condition(a_u, "u_params")
            _check_condition(a_v, "v_params")
            tmp = np.linalg.solve(a_u, pts.reshape(nu, -1)).reshape(nu, nv, 3)
            net = np.swapaxes(np.linalg.solve(a_v, np.swapaxes(tmp, 0, 1).reshape(nv, -1)).reshape(nv, nu, 3), 0, 1)
            interpolant = BSplineSurface.from_flat(p, q, u_flat, v_flat, net)
            lowered = [
                f"{d} lowered from {r} ({n} points)"
                for d, r, e, n in (("u", p_req, p, nu), ("v", q_req, q, nv))
                if e != r
            ]
            desc = f"B-spline global interpolation (P&T A9.4), averaged knots (P&T eq. 9.8), degrees ({p}, {q})"
            if lowered:
                desc += "; " + ", ".join(lowered)
        params_desc = "given" if raw_u is not None and raw_v is not None else par
        self._solved.update(
            u=frozen(u), v=frozen(v), p=p, q=q, interpolant=interpolant, method=desc + f"; parameters {params_desc}"
        )

    # ----------------------------------------------------------------- spec
    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": self.kind,
            "points": self.points.tolist(),
            "method": self.method,
            "u_degree": self.u_degree,
            "v_degree": self.v_degree,
            "parametrization": self.parametrization,
            "bezier_solver": self.bezier_solver,
        }
        if self.u_params is not None:
            out["u_params"] = self.u_params.tolist()
        if self.v_params is not None:
            out["v_params"] = self.v_params.tolist()
        return out

    # ----------------------------------------------------------------- results
    @property
    def interpolant(self) -> BezierSurface | BSplineSurface:
        """The solved surface (a ``BezierSurface`` for the Bézier method, else a ``BSplineSurface``)."""
        return self._solved["interpolant"]  # type: ignore[no-any-return]

    @property
    def params(self) -> tuple[np.ndarray, np.ndarray]:
        """The data parameters (u_k), (v_l), normalized to [0, 1]."""
        return self._solved["u"], self._solved["v"]

    @property
    def degrees(self) -> tuple[int, int]:
        """The degrees actually used (after lowering)."""
        return int(self._solved["p"]), int(self._solved["q"])

    @property
    def method_description(self) -> str:
        return str(self._solved["method"])

    # ----------------------------------------------------------------- Surface protocol
    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self.interpolant.derivatives(u, v, nder)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self.interpolant.derivatives_grid(us, vs, nder)

    def to_bspline(self) -> Conversion:
        s = self.interpolant
        patch = s.as_bspline() if isinstance(s, BezierSurface) else s
        return Conversion((patch,), True, 0.0, identity_map, self.method_description)

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        return self.interpolant.knot_lines()

    def control_points(self) -> np.ndarray:
        return self.interpolant.control_points()

    def residuals(self) -> np.ndarray:
        """(nu, nv) distances |S(u_k, v_l) - x_kl| at the data parameters."""
        u, v = self.params
        pts = self.derivatives_grid(u, v, 0)[:, :, 0, 0]
        return np.linalg.norm(pts - self.points, axis=-1)  # type: ignore[no-any-return]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """The interpolation residual at the data parameters (not at the sample grid, whose values are
        between the data): one entry per data point."""
        return [("interpolates_points", self.residuals().ravel())]

    def oracles(self) -> list[Oracle]:
        u, v = self.params
        p, q = self.degrees
        s = self.to_bspline().patches[0]
        u_flat, v_flat = s.flat_knots()
        exact = {
            "type": "bspline_interpolation",
            "data": self.points.tolist(),
            "u_degree": p,
            "v_degree": q,
            "u_flat_knots": u_flat.tolist(),
            "v_flat_knots": v_flat.tolist(),
            "u_params": u.tolist(),
            "v_params": v.tolist(),
        }
        occt_own = {
            "type": "points_to_bspline",
            "points": self.points.tolist(),
            "parametrization": self.parametrization,
        }
        return [
            Oracle("bspline_interpolation", exact),
            Oracle("points_to_bspline", occt_own, informative=True),
        ]


# ----------------------------------------------------------------- skinning
@dataclass(frozen=True, eq=False)
class SkinningSurface(Surface):
    """A B-spline surface through section curves, ``S(u_k, v) = C_k(v)`` (Ch.9 §4(5); P&T §10.3).

    Step 1: the sections are made compatible (``make_compatible``: common degree by elevation,
    domain [0, 1], common knots by refinement; exact). Step 2: parameters u_k given, or averaged
    chord length / centripetal / uniform over the columns of compatible poles. Step 3: u-degree
    p = min(u_degree, K), averaged u knots (P&T eq. 9.8), and each column j solved from
    ``Σ_i P_ij N_i(u_k) = Q_kj``. Rational sections are skinned on their homogeneous poles
    ``Q^w = (w x, w y, w z, w)``: exact in homogeneous space, so ``S(u_k, v) = C_k(v)`` holds for the
    rational surface too (the result depends on each section's weight scaling, which does not change
    the section itself). The native evaluator is that tensor B-spline (Cox-de Boor).

    Attributes:
        sections: K+1 >= 2 curves.
        u_params: given u_k (strictly increasing; normalized to [0, 1]) or None.
        u_degree: requested u-degree (lowered to K).
        parametrization: ``"chord_length"``, ``"centripetal"`` or ``"uniform"``.

    Raises:
        InvalidInput: codes ``too_few_sections``, ``bad_type`` (a section that is not a curve, field
            ``("sections", i)``), ``length_mismatch``, ``repeated_params``, ``params_not_increasing``,
            ``degree_out_of_range``, ``bad_value``, ``weight_not_positive`` (homogeneous interpolation
            gave a weight <= 0), ``ill_conditioned``.
    """

    kind: ClassVar[str] = "skinning"

    sections: tuple[BSplineCurve, ...]
    u_params: np.ndarray | None = None
    u_degree: int = 3
    parametrization: str = "chord_length"
    _solved: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        secs = check_sections(self.sections)
        par = _choice(self.parametrization, PARAMETRIZATIONS, "parametrization")
        p_req = check_degree(self.u_degree, ("u_degree",))
        set_ = object.__setattr__
        set_(self, "sections", tuple(secs))
        raw_u = None if self.u_params is None else frozen(as_float_array(self.u_params, ("u_params",), ndim=1))
        set_(self, "u_params", raw_u)
        set_(self, "u_degree", p_req)
        n_sec = len(secs)
        try:
            compat = make_compatible(list(secs))
        except InvalidInput as exc:
            raise prefixed(exc, "sections") from None
        q = compat[0].degree
        v_flat = compat[0].flat
        h = np.stack([c.homogeneous() for c in compat])  # (K+1, n_v, 4)
        rational = any(c.rational for c in secs)
        if raw_u is not None:
            u = _given_params(raw_u, n_sec, "u_params", "sections")
        else:
            u = averaged_parameters(np.stack([c.poles for c in compat]), par)
            _check_increasing(u, lambda k: ("sections", k), f"{par} parameters of sections")
        p = min(p_req, n_sec - 1)
        u_flat = averaged_knots(u, p)
        a = collocation_matrix(u_flat, p, n_sec, u)
        _check_condition(a, "u_params")
        ph = np.linalg.solve(a, h.reshape(n_sec, -1)).reshape(h.shape)
        if rational:
            w = ph[..., 3]
            bad = w < limits.MIN_WEIGHT
            if bad.any():
                i, j = (int(x) for x in np.argwhere(bad)[0])
                raise InvalidInput(
                    f"interpolating the homogeneous section poles gives weight {w[i, j]:.3g} <= 0 at pole ({i}, {j}); "
                    "rescale the sections' weights or change u_params",
                    code="weight_not_positive",
                    field=("sections",),
                )
        else:
            ph[..., 3] = 1.0
        try:
            surf = BSplineSurface.from_homogeneous(p, q, u_flat, v_flat, ph, rational)
        except InvalidInput as exc:  # e.g. too many sections, or a weight ratio above the limit
            raise InvalidInput(exc.message, code=exc.code, field=("sections",)) from None
        lowered = f"; u-degree lowered from {p_req} ({n_sec} sections)" if p != p_req else ""
        desc = (
            f"skinning (P&T §10.3): {n_sec} sections made compatible (degree {q}, {v_flat.size - q - 1} poles), "
            f"u-degree {p}{lowered}, averaged u knots, parameters {'given' if raw_u is not None else par}"
            + ("; homogeneous (rational) interpolation" if rational else "")
        )
        self._solved.update(u=frozen(u), p=p, surface=surf, compatible=tuple(compat), method=desc)

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": self.kind,
            "sections": [c.to_spec() for c in self.sections],
            "u_degree": self.u_degree,
            "parametrization": self.parametrization,
        }
        if self.u_params is not None:
            out["u_params"] = self.u_params.tolist()
        return out

    @property
    def surface(self) -> BSplineSurface:
        """The skinned tensor B-spline."""
        return self._solved["surface"]  # type: ignore[no-any-return]

    @property
    def params(self) -> np.ndarray:
        """u_k, normalized to [0, 1]."""
        return self._solved["u"]  # type: ignore[no-any-return]

    @property
    def compatible_sections(self) -> tuple[BSplineCurve, ...]:
        return self._solved["compatible"]  # type: ignore[no-any-return]

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self.surface.derivatives(u, v, nder)

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self.surface.derivatives_grid(us, vs, nder)

    def to_bspline(self) -> Conversion:
        return Conversion((self.surface,), True, 0.0, identity_map, str(self._solved["method"]))

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        return self.surface.knot_lines()

    def control_points(self) -> np.ndarray:
        return self.surface.control_points()

    def section_residuals(self, n: int = 101) -> np.ndarray:
        """(K+1, len(vs)) distances |S(u_k, v) - C_k(v)| with C_k on its own domain mapped onto [0, 1]."""
        vs = np.unique(np.concatenate([np.linspace(0.0, 1.0, n), self.surface.v_knots]))
        out = np.empty((len(self.sections), vs.size))
        for k, (c, uk) in enumerate(zip(self.sections, self.params, strict=True)):
            a, b = c.domain()
            ours = self.derivatives(np.full(vs.size, uk), vs, 0)[:, 0, 0]
            theirs = c(a + vs * (b - a))
            out[k] = np.linalg.norm(ours - theirs, axis=-1)
        return out

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """``S(u_k, v) - C_k(v)`` on 101 values of v per section (plus the v knots)."""
        return [("interpolates_sections", self.section_residuals().ravel())]

    def oracles(self) -> list[Oracle]:
        s = self.surface
        u_flat, _ = s.flat_knots()
        sections = list(self.sections)
        exact = {
            "type": "bspline_interpolation",
            "sections": sections,
            "u_degree": s.u_degree,
            "u_flat_knots": u_flat.tolist(),
            "u_params": self.params.tolist(),
            "section_first_weights": [float(c.homogeneous()[0, 3]) for c in self.compatible_sections],
        }
        appsurf = {"type": "skinning", "sections": sections, "u_params": self.params.tolist(), "u_degree": s.u_degree}
        out = [Oracle("bspline_interpolation", exact)]
        # GeomFill_AppSurf does not build degree 1 across the sections; with rational sections it works with
        # OCCT's rescaled weights (a different surface between the sections) and does not always finish
        if s.u_degree >= 2 and not s.rational:
            out.append(Oracle("skinning", appsurf, informative=True))
        return out


# ----------------------------------------------------------------- examples
def _tv_1_5() -> Spec:
    """TV-1.5: degree (2, 2), u = (0, 0.4, 1), v = (0, 0.5, 1), x_ij = (u_i, v_j, u_i² v_j + v_j²)."""
    us, vs = (0.0, 0.4, 1.0), (0.0, 0.5, 1.0)
    pts = [[[u, v, u * u * v + v * v] for v in vs] for u in us]
    return {"kind": "interpolation", "method": "bezier", "points": pts, "u_params": list(us), "v_params": list(vs)}


def _wavy_grid() -> Spec:
    """A 7 x 6 grid, unevenly spaced, sampled from z = 0.5 sin(0.9x) cos(0.7y) + 0.1xy; chord-length params."""
    xs = [6.0 * (i / 6) ** 1.3 for i in range(7)]
    ys = [4.0 * (j / 5) ** 0.8 for j in range(6)]
    pts = [
        [[x + 0.1 * np.sin(y), y + 0.05 * np.cos(x), 0.5 * np.sin(0.9 * x) * np.cos(0.7 * y) + 0.1 * x * y] for y in ys]
        for x in xs
    ]
    return {
        "kind": "interpolation",
        "method": "bspline",
        "u_degree": 3,
        "v_degree": 3,
        "parametrization": "chord_length",
        "points": np.asarray(pts).tolist(),
    }


def _tv_5_1() -> Spec:
    """TV-5.1: three quadratic sections on V = [0,0,0,½,1,1,1], u_k = (0, ½, 1), p = 2."""
    rows = [
        [[0, 0, 0], [1, 0, 0.5], [2, 0, 0.5], [3, 0, 0]],
        [[0, 1, 1], [1, 1, 2], [2, 1, 2], [3, 1, 1]],
        [[0, 2, 0], [1, 2, 0.3], [2, 2, -0.2], [3, 2, 0]],
    ]
    secs = [{"kind": "bspline_curve", "degree": 2, "knot_vector": [0, 0, 0, 0.5, 1, 1, 1], "poles": r} for r in rows]
    return {"kind": "skinning", "sections": secs, "u_params": [0.0, 0.5, 1.0], "u_degree": 2}


def _mixed_sections() -> Spec:
    """Four sections of different degrees, knots and domains, one rational (a circular arc); chord length."""
    s = 1 / sqrt(2)
    secs = [
        {"kind": "bezier_curve", "poles": [[0, 0, 0], [1, 0, 0.8], [2, 0, 0.6], [3, 0, 0]]},
        {
            "kind": "bspline_curve",
            "degree": 2,
            "knot_vector": [0, 0, 0, 0.3, 1, 1, 1],
            "poles": [[0, 1, 0.2], [0.8, 1.1, 1.0], [2.2, 0.9, 1.1], [3, 1, 0.1]],
        },
        {
            "kind": "bspline_curve",
            "degree": 2,
            "knots": [0, 1],
            "mults": [3, 3],
            "poles": [[0, 2.2, 0], [1.5, 2.2, 1.5], [3, 2.2, 0]],
            "weights": [1, s, 1],
        },
        {
            "kind": "bspline_curve",
            "degree": 3,
            "knots": [0, 0.5, 1.2, 2],
            "mults": [4, 1, 1, 4],
            "poles": [[0, 3, 0], [0.5, 3.1, 0.4], [1.2, 3, 0.9], [2.0, 2.9, 0.8], [2.6, 3, 0.3], [3, 3, 0]],
        },
    ]
    return {"kind": "skinning", "sections": secs, "u_degree": 3, "parametrization": "chord_length"}


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "interpolation_tv_1_5": ("TV-1.5 biquadratic Bézier interpolation with given parameters (E11)", _tv_1_5),
    "interpolation_wavy_bspline": ("bicubic B-spline interpolation of a 7 x 6 wavy grid, chord length", _wavy_grid),
    "skinning_tv_5_1": ("TV-5.1 skinning of three quadratic sections", _tv_5_1),
    "skinning_mixed_sections": ("skinning of 4 sections of different degrees/knots, one rational", _mixed_sections),
}
