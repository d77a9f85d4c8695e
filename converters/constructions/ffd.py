"""Free-form deformation (Ch.9 §4(2); Sederberg & Parry 1986): a Bézier lattice, point deformation,
and a deformed surface with its exact conversion.

math-spec §8. A 3-D lattice has an origin X0, edge vectors S, T, U (not coplanar, not necessarily
orthogonal) and degrees (l, m, n); a point's local coordinates solve X = X0 + s S + t T + u U
(Sederberg–Parry's cross-product formulas), and the deformed point is
``Σ B_i^l(s) B_j^m(t) B_k^n(u) P̂_ijk``. The identity lattice ``P_ijk = X0 + (i/l) S + (j/m) T +
(k/n) U`` reproduces every point (linear precision). A 2-D lattice (the text's planar FFD) has an
origin and edge vectors S, T in the xy-plane and degrees (m, n); it deforms (x, y) and keeps z.

Outside the lattice's parameter box: ``outside="extrapolate"`` (default) evaluates the same
polynomial; ``"unchanged"`` leaves such points where they are. The latter is continuous across the
box only where the deformation is the identity on the boundary, and C^k only if the outer k + 1
layers of poles are left unmoved (Sederberg–Parry's continuity remark): a general lattice tears or
creases the model there.

FFDSurface deforms a target surface: native evaluation deforms the target's native points, with
the chain rule ``d(F∘X) = J_F(X) dX`` and ``d²(F∘X) = H_F(X)[dX, dX] + J_F(X) d²X``. The exact
conversion composes each Bézier piece of each target patch with the trivariate Bernstein map: the
local coordinates are affine in X, so with X = A / w the composite is
``w^{-D} · Σ P̂_ijk C(l,i) s̃^i (w - s̃)^{l-i} ...`` (s̃ = s·w, D = l + m + n, or m + n in 2-D), a
rational Bézier patch of bidegree (pD, qD) with denominator w^D (polynomial when the target is). It
is computed by de Casteljau's algorithm run on polynomial-valued control points, with exact
Bernstein products (no interpolation, no solve), and the pieces are assembled into one B-spline per
target patch. Bidegrees above OCCT's 25 (or a target straddling the box with
``outside="unchanged"``) are approximated by a least-squares fit (``curved_knot.fit_surface``) and
reported with ``exact=False`` and the measured ``max_error``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from ..core import limits
from ..core.basis import bernstein, binomials, expand_knots
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.operations import clamp, extract_bezier
from ..core.surface import Conversion, Domain, Surface
from ..core.validate import as_float_array, check_degree, check_nder, check_tolerance, frozen
from .curved_knot import fit_surface

__all__ = [
    "Lattice",
    "FFDSurface",
    "deform_points",
    "bernstein_product",
    "compose_bezier",
    "OUTSIDE_MODES",
    "DEGENERACY_TOLERANCE",
    "INSIDE_SLACK",
    "DEFAULT_FIT_RELATIVE_TARGET",
    "FIT_DEGREE",
    "EXAMPLES",
]

Spec = dict[str, Any]

#: what happens to points outside the lattice's parameter box.
OUTSIDE_MODES = ("extrapolate", "unchanged")
#: |det(axes)| below this x the product of the axis lengths: coplanar (collinear) axes.
DEGENERACY_TOLERANCE = 1e-10
#: local coordinates within [-INSIDE_SLACK, 1 + INSIDE_SLACK] count as inside the box.
INSIDE_SLACK = 1e-12
#: the fit's target deviation (relative to the model's size) when no ``tolerance`` is given.
DEFAULT_FIT_RELATIVE_TARGET = 1e-9
#: highest degree of an approximating fit (the composite is smooth between the target's knots).
FIT_DEGREE = 7
#: points per chunk in the lattice evaluation (bounds the (k, m+1, n+1, 3) temporaries).
_CHUNK = 65536


# ============================================================ Bernstein helpers
def bernstein_product(f: np.ndarray, g: np.ndarray) -> np.ndarray:
    """The product of two tensor Bernstein polynomials, in Bernstein form (exact formula).

    Args:
        f: (a+1, b+1) scalar coefficients.
        g: (c+1, d+1, ...) coefficients (any trailing shape).

    Returns:
        (a+c+1, b+d+1, ...) with ``h_ij = Σ C(a,r) C(c,i-r) C(b,s) C(d,j-s) / (C(a+c,i) C(b+d,j)) f_rs g_{i-r,j-s}``.
    """
    a, b = f.shape[0] - 1, f.shape[1] - 1
    c, d = g.shape[0] - 1, g.shape[1] - 1
    tail = (1,) * (g.ndim - 2)
    fs = f * binomials(a)[:, None] * binomials(b)[None, :]
    gs = g * (binomials(c)[:, None] * binomials(d)[None, :]).reshape((c + 1, d + 1) + tail)
    h = np.zeros((a + c + 1, b + d + 1) + g.shape[2:])
    for r in range(a + 1):
        for s in range(b + 1):
            h[r : r + c + 1, s : s + d + 1] += fs[r, s] * gs
    return h / (binomials(a + c)[:, None] * binomials(b + d)[None, :]).reshape((a + c + 1, b + d + 1) + tail)


# ============================================================ the lattice
@dataclass(frozen=True, eq=False)
class Lattice:
    """A Bézier lattice of dimension 2 (planar FFD of x, y) or 3 (Sederberg–Parry).

    Attributes:
        origin: (dim,) X0.
        axes: (dim, dim) rows S, T (, U).
        degrees: (l, m (, n)), each 1..25.
        poles: (l+1, m+1 (, n+1), dim) absolute pole positions; None means the identity lattice.
        outside: ``"extrapolate"`` or ``"unchanged"`` (module docstring).

    Raises:
        InvalidInput: codes ``dimension_mismatch``, ``degenerate_lattice`` (coplanar / collinear or
            zero axes), ``bad_shape``, ``bad_value`` (outside), ``degree_out_of_range``, ``not_finite``,
            ``coordinate_too_large``.
    """

    origin: np.ndarray
    axes: np.ndarray
    degrees: tuple[int, ...]
    poles: np.ndarray | None = None
    outside: str = "extrapolate"
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        degs = self.degrees
        if isinstance(degs, str | bytes | Mapping) or not isinstance(degs, Sequence):
            raise InvalidInput("degrees must be a list of 2 or 3 integers", code="bad_type", field=("degrees",))
        if len(degs) not in (2, 3):
            raise InvalidInput(
                f"degrees must have 2 (planar) or 3 (spatial) entries, got {len(degs)}",
                code="dimension_mismatch",
                field=("degrees",),
            )
        degrees = tuple(check_degree(d, ("degrees", i)) for i, d in enumerate(degs))
        dim = len(degrees)
        origin = as_float_array(self.origin, ("origin",), ndim=1)
        if origin.shape != (dim,):
            raise InvalidInput(
                f"origin must have {dim} coordinates for a {dim}-D lattice, got {origin.size}",
                code="dimension_mismatch",
                field=("origin",),
            )
        axes = as_float_array(self.axes, ("axes",), ndim=2)
        if axes.shape != (dim, dim):
            raise InvalidInput(
                f"axes must be {dim} vectors of {dim} coordinates for a {dim}-D lattice, got shape {list(axes.shape)}",
                code="dimension_mismatch",
                field=("axes",),
            )
        for name, arr in (("origin", origin), ("axes", axes)):
            if np.any(np.abs(arr) > limits.MAX_COORDINATE):
                raise InvalidInput(
                    f"{name} coordinates must be <= {limits.MAX_COORDINATE:g} in magnitude",
                    code="coordinate_too_large",
                    field=(name,),
                )
        lengths = np.linalg.norm(axes, axis=1)
        det = float(np.linalg.det(axes))
        if np.any(lengths == 0.0) or abs(det) <= DEGENERACY_TOLERANCE * float(np.prod(lengths)):
            what = "coplanar" if dim == 3 else "collinear"
            raise InvalidInput(
                f"the lattice axes are {what} (or zero): |det| = {abs(det):.3g} <= {DEGENERACY_TOLERANCE:g} x the "
                "product of their lengths; the local coordinates are undefined",
                code="degenerate_lattice",
                field=("axes",),
            )
        if not isinstance(self.outside, str) or self.outside not in OUTSIDE_MODES:
            raise InvalidInput(
                f"outside must be one of {', '.join(OUTSIDE_MODES)}, got {self.outside!r}",
                code="bad_value",
                field=("outside",),
            )
        shape = tuple(d + 1 for d in degrees) + (dim,)
        identity = _identity_poles(origin, axes, degrees)
        if self.poles is None:
            poles = identity
        else:
            poles = as_float_array(self.poles, ("poles",), ndim=dim + 1)
            if poles.shape != shape:
                raise InvalidInput(
                    f"poles must have shape {list(shape)} for degrees {list(degrees)}, got {list(poles.shape)}",
                    code="bad_shape",
                    field=("poles",),
                )
            if np.any(np.abs(poles) > limits.MAX_COORDINATE):
                raise InvalidInput(
                    f"pole coordinates must be <= {limits.MAX_COORDINATE:g} in magnitude",
                    code="coordinate_too_large",
                    field=("poles",),
                )
        set_ = object.__setattr__
        set_(self, "degrees", degrees)
        set_(self, "origin", frozen(origin))
        set_(self, "axes", frozen(axes))
        set_(self, "poles", frozen(poles))
        self._cache.update(to_local=frozen(np.linalg.inv(axes)), identity=frozen(identity))

    # ----------------------------------------------------------------- construction
    @classmethod
    def from_displacements(
        cls,
        origin: Any,
        axes: Any,
        degrees: Any,
        displacements: Sequence[tuple[Any, Any]],
        outside: str = "extrapolate",
    ) -> Lattice:
        """The identity lattice with sparse offsets ``[(index, offset), ...]`` added.

        Raises:
            InvalidInput: ``index_out_of_range``, ``duplicate_index``, ``dimension_mismatch``.
        """
        base = cls(origin, axes, degrees, None, outside)
        poles = np.array(base.poles)
        dim = base.dim
        seen: set[tuple[int, ...]] = set()
        for n, (index, offset) in enumerate(displacements):
            if isinstance(index, str | bytes) or not isinstance(index, Sequence) or len(index) != dim:
                raise InvalidInput(
                    f"a displacement index must have {dim} entries for a {dim}-D lattice",
                    code="dimension_mismatch",
                    field=("displacements", n, "index"),
                )
            idx: list[int] = []
            for a, i in enumerate(index):
                if isinstance(i, bool) or not isinstance(i, int | np.integer):
                    raise InvalidInput(
                        "indices must be integers", code="bad_type", field=("displacements", n, "index", a)
                    )
                if not 0 <= int(i) <= base.degrees[a]:
                    raise InvalidInput(
                        f"index {int(i)} along lattice axis {a} is outside 0..{base.degrees[a]}",
                        code="index_out_of_range",
                        field=("displacements", n, "index", a),
                    )
                idx.append(int(i))
            key = tuple(idx)
            if key in seen:
                raise InvalidInput(
                    f"pole {list(key)} is displaced twice", code="duplicate_index", field=("displacements", n, "index")
                )
            seen.add(key)
            off = as_float_array(offset, ("displacements", n, "offset"), ndim=1)
            if off.shape != (dim,):
                raise InvalidInput(
                    f"an offset must have {dim} coordinates for a {dim}-D lattice",
                    code="dimension_mismatch",
                    field=("displacements", n, "offset"),
                )
            poles[key] = poles[key] + off
        return cls(base.origin, base.axes, base.degrees, poles, outside)

    def to_spec(self) -> dict[str, Any]:
        """The API's lattice object, with absolute ``poles`` (round-trips exactly)."""
        return {
            "origin": self.origin.tolist(),
            "axes": self.axes.tolist(),
            "degrees": list(self.degrees),
            "poles": np.asarray(self.poles).tolist(),
            "outside": self.outside,
        }

    # ----------------------------------------------------------------- geometry
    @property
    def dim(self) -> int:
        return len(self.degrees)

    @property
    def total_degree(self) -> int:
        """D = l + m + n (3-D) or m + n (2-D): the composite degree factor."""
        return int(sum(self.degrees))

    @property
    def to_local(self) -> np.ndarray:
        """(dim, dim) L with local = (X - X0) @ L (L = inverse of the axes matrix)."""
        return self._cache["to_local"]  # type: ignore[no-any-return]

    @property
    def identity_poles(self) -> np.ndarray:
        return self._cache["identity"]  # type: ignore[no-any-return]

    def local(self, points: np.ndarray) -> np.ndarray:
        """(k, dim) local coordinates (s, t (, u)) of (k, 3) points (2-D: of their x, y)."""
        x = np.asarray(points, dtype=np.float64)[:, : self.dim]
        return (x - self.origin) @ self.to_local  # type: ignore[no-any-return]

    def inside(self, local: np.ndarray, slack: float = INSIDE_SLACK) -> np.ndarray:
        """(k,) True where the local coordinates lie in the parameter box [0, 1]^dim."""
        return np.all((local >= -slack) & (local <= 1.0 + slack), axis=1)  # type: ignore[no-any-return]

    def _bernstein_map(self, c: np.ndarray, nder: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """G(c) = Σ P B B (B) at local coordinates c (k, dim), with derivatives with respect to c:
        values (k, dim), gradient (k, dim_out, dim), Hessian (k, dim_out, dim, dim)."""
        dim = self.dim
        k = c.shape[0]
        # (k, nder+1, d+1) per axis: the Bernstein basis and its derivatives
        bs = [np.stack([bernstein(d, c[:, a], r) for r in range(nder + 1)], axis=1) for a, d in enumerate(self.degrees)]
        poles = self.poles
        assert poles is not None

        flat = poles.reshape(poles.shape[0], -1)

        def contract(orders: Sequence[int]) -> np.ndarray:
            # Σ_i B_i (...): one matrix product per lattice axis, the point index kept
            acc = bs[0][:, orders[0]] @ flat  # (k, rest)
            for a in range(1, dim):
                acc = np.einsum("kj,kjr->kr", bs[a][:, orders[a]], acc.reshape(k, self.degrees[a] + 1, -1))
            return acc  # type: ignore[no-any-return]

        value = contract([0] * dim)
        grad = np.zeros((k, dim, dim))
        hess = np.zeros((k, dim, dim, dim))
        if nder >= 1:
            for a in range(dim):
                orders = [0] * dim
                orders[a] = 1
                grad[:, :, a] = contract(orders)
        if nder >= 2:
            for a in range(dim):
                for b in range(a, dim):
                    orders = [0] * dim
                    orders[a] += 1
                    orders[b] += 1
                    hess[:, :, a, b] = hess[:, :, b, a] = contract(orders)
        return value, grad, hess

    def deform(self, points: np.ndarray, nder: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The deformation F at (k, 3) points: F (k, 3), its Jacobian (k, 3, 3) ``J[o, b] = dF_o/dX_b``
        and Hessian (k, 3, 3, 3) (zeros beyond ``nder``)."""
        x = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        dim = self.dim
        k = x.shape[0]
        out = x.copy()
        jac = np.zeros((k, 3, 3))
        jac[:, [0, 1, 2], [0, 1, 2]] = 1.0
        hess = np.zeros((k, 3, 3, 3))
        lo = self.to_local
        for s in range(0, k, _CHUNK):
            sl = slice(s, s + _CHUNK)
            c = self.local(x[sl])
            sel = np.ones(c.shape[0], dtype=bool) if self.outside == "extrapolate" else self.inside(c)
            if not sel.any():
                continue
            val, g, h = self._bernstein_map(c[sel], nder)
            idx = np.arange(s, s + c.shape[0])[sel]
            out[idx, :dim] = val
            if nder >= 1:
                jac[idx, :dim, :dim] = np.einsum("koa,ba->kob", g, lo)
            if nder >= 2:
                hess[idx, :dim, :dim, :dim] = np.einsum("koac,ba,dc->kobd", h, lo, lo)
        return out, jac, hess

    def bezier_pieces_inside(self, poles: np.ndarray) -> bool:
        """True when every pole (k, 3) lies in the parameter box (the convex hull then does too)."""
        return bool(self.inside(self.local(np.asarray(poles, dtype=np.float64).reshape(-1, 3))).all())


def _identity_poles(origin: np.ndarray, axes: np.ndarray, degrees: tuple[int, ...]) -> np.ndarray:
    grids = np.meshgrid(*[np.arange(d + 1) / d for d in degrees], indexing="ij")
    local = np.stack(grids, axis=-1)  # (l+1, m+1, (n+1), dim)
    return origin + local @ axes  # type: ignore[no-any-return]


def deform_points(lattice: Lattice, points: Any) -> np.ndarray:
    """Deform (k, 3) points by the lattice (2-D lattices move x, y and keep z): (k, 3).

    Raises:
        InvalidInput: ``bad_shape`` (not (k, 3)), ``not_finite``.
    """
    x = as_float_array(points, ("points",), ndim=2)
    if x.shape[1] != 3:
        raise InvalidInput(f"points must be (k, 3), got {list(x.shape)}", code="bad_shape", field=("points",))
    return lattice.deform(x, 0)[0]


# ============================================================ exact composition
def compose_bezier(lattice: Lattice, h: np.ndarray, rational: bool) -> np.ndarray:
    """The lattice applied to a (rational) Bézier piece, exactly: homogeneous net (pD+1, qD+1, 4).

    de Casteljau on polynomial-valued control points with unnormalized parameters: with s̃ = w·s
    (affine in the homogeneous poles), each step ``Q ← (w - s̃) Q_i + s̃ Q_{i+1}`` multiplies by a
    Bernstein polynomial of bidegree (p, q) (``bernstein_product``); after D steps the numerator is
    ``w^D F(X)`` and the weight ``w^D``. Polynomial pieces (w ≡ 1) give weights 1.

    Args:
        lattice: the deformation (``outside`` is not consulted: the polynomial is used).
        h: (p+1, q+1, 4) homogeneous Bézier net (w x, w y, w z, w).
        rational: whether the weights matter (False: the weights are 1 and stay 1).
    """
    dim = lattice.dim
    w = h[..., 3] if rational else np.ones(h.shape[:2])
    num = h[..., :3] if rational else h[..., :3] / h[..., 3:4]
    local = np.einsum("pqd,da->pqa", num[..., :dim] - w[..., None] * lattice.origin, lattice.to_local)
    poles = lattice.poles
    assert poles is not None
    cur = poles.reshape((1, 1) + poles.shape)  # bidegree (0, 0), lattice axes in the tail
    for a, deg in enumerate(lattice.degrees):
        st = local[..., a]
        om = w - st
        for r in range(deg):
            cur = bernstein_product(om, cur[:, :, : deg - r]) + bernstein_product(st, cur[:, :, 1 : deg - r + 1])
        cur = cur[:, :, 0]
    d_total = lattice.total_degree
    w_pow = [w]  # w, w², ..., w^D
    for _ in range(d_total - 1):
        w_pow.append(bernstein_product(w, w_pow[-1]))
    if dim == 2:
        cur = np.concatenate([cur, bernstein_product(w_pow[-2], num[..., 2:3])], axis=-1)
    return np.concatenate([cur, w_pow[-1][..., None]], axis=-1)


def _compose_patch(lattice: Lattice, patch: BSplineSurface) -> BSplineSurface:
    """Every Bézier piece of ``patch`` composed exactly, assembled into one B-spline (C0 joins)."""
    pieces = extract_bezier(patch)
    d_total = lattice.total_degree
    p, q = patch.u_degree * d_total, patch.v_degree * d_total
    na, nb = len(pieces), len(pieces[0])
    big = np.zeros((na * p + 1, nb * q + 1, 4))
    for a, row in enumerate(pieces):
        for b, piece in enumerate(row):
            big[a * p : a * p + p + 1, b * q : b * q + q + 1] = compose_bezier(
                lattice, piece.homogeneous(), patch.rational
            )
    uk = [pieces[a][0].u_knots[0] for a in range(na)] + [pieces[-1][0].u_knots[-1]]
    vk = [pieces[0][b].v_knots[0] for b in range(nb)] + [pieces[0][-1].v_knots[-1]]
    u_flat = expand_knots(np.array(uk), np.array([p + 1] + [p] * (na - 1) + [p + 1]))
    v_flat = expand_knots(np.array(vk), np.array([q + 1] + [q] * (nb - 1) + [q + 1]))
    return BSplineSurface.from_homogeneous(p, q, u_flat, v_flat, big, patch.rational)


# ============================================================ the deformed surface
@dataclass(frozen=True, eq=False)
class FFDSurface(Surface):
    """A target surface deformed by a lattice (Ch.9 §4(2)); parameters and domain are the target's.

    Attributes:
        lattice: the deformation.
        target: any surface construction.
        tolerance: requested bound (absolute) for approximated compositions, or None.

    Raises:
        InvalidInput: ``bad_type`` (lattice / target of the wrong type), ``bad_tolerance``.
    """

    kind: ClassVar[str] = "ffd"

    lattice: Lattice
    target: Surface
    tolerance: float | None = None
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.lattice, Lattice):
            raise InvalidInput("lattice must be a Lattice", code="bad_type", field=("lattice",))
        if not isinstance(self.target, Surface):
            raise InvalidInput("target must be a surface", code="bad_type", field=("target",))
        tol = check_tolerance(self.tolerance)
        object.__setattr__(self, "tolerance", tol)
        # the parameter domain is the target's (a triangle for triangular kinds)
        object.__setattr__(self, "tensor_domain", self.target.tensor_domain)

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "lattice": self.lattice.to_spec(), "target": self.target.to_spec()}
        if self.tolerance is not None:
            out["tolerance"] = self.tolerance
        return out

    # ----------------------------------------------------------------- parameters: the target's
    def domain(self) -> Domain:
        return self.target.domain()

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        return self.target.knot_lines()

    def samples(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        return self.target.samples(n)

    def grid(self, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray]:
        return self.target.grid(nu, nv)

    def check_params(
        self, u: np.ndarray, v: np.ndarray, clamp: bool = False, field: str = "params"
    ) -> tuple[np.ndarray, np.ndarray]:
        return self.target.check_params(u, v, clamp, field)

    # ----------------------------------------------------------------- evaluation
    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: the target's native derivatives pushed through the deformation (chain rule)."""
        nder = check_nder(nder)
        d = self.target.derivatives(u, v, nder)
        f, jac, hess = self.lattice.deform(d[:, 0, 0], nder)
        out = np.zeros(d.shape)
        out[:, 0, 0] = f
        if nder >= 1:
            for a, b in ((1, 0), (0, 1)):
                out[:, a, b] = np.einsum("kob,kb->ko", jac, d[:, a, b])
        if nder >= 2:
            for (a, b), (i, j), (k, l) in (
                ((2, 0), (1, 0), (1, 0)),
                ((1, 1), (1, 0), (0, 1)),
                ((0, 2), (0, 1), (0, 1)),
            ):
                out[:, a, b] = np.einsum("kobc,kb,kc->ko", hess, d[:, i, j], d[:, k, l]) + np.einsum(
                    "kob,kb->ko", jac, d[:, a, b]
                )
        return out

    def control_points(self) -> np.ndarray:
        return np.concatenate([p.poles.reshape(-1, 3) for p in self.to_bspline().patches])

    # ----------------------------------------------------------------- conversion
    def _patch_needs_fit(self, patch: BSplineSurface) -> str:
        """Why a target patch cannot be composed exactly ("" when it can)."""
        d = self.lattice.total_degree
        if patch.u_degree * d > limits.MAX_DEGREE or patch.v_degree * d > limits.MAX_DEGREE:
            return f"composite bidegree ({patch.u_degree * d}, {patch.v_degree * d}) exceeds OCCT's {limits.MAX_DEGREE}"
        if self.lattice.outside == "unchanged" and not self.lattice.bezier_pieces_inside(patch.poles):
            pieces = extract_bezier(patch)
            if not all(self.lattice.bezier_pieces_inside(b.poles) for row in pieces for b in row):
                return 'outside="unchanged" and the target leaves the lattice box (the deformation is piecewise)'
        return ""

    def _fit_patch(self, patch: BSplineSurface, target: float) -> tuple[BSplineSurface, float, str]:
        c = clamp(patch)
        d = self.lattice.total_degree
        p, q = min(c.u_degree * d, FIT_DEGREE), min(c.v_degree * d, FIT_DEGREE)

        def points(a: np.ndarray, b: np.ndarray) -> np.ndarray:
            return self.lattice.deform(c.derivatives(a, b, 0)[:, 0, 0], 0)[0]

        def grid(us: np.ndarray, vs: np.ndarray) -> np.ndarray:
            pts = c.derivatives_grid(us, vs, 0)[:, :, 0, 0].reshape(-1, 3)
            return self.lattice.deform(pts, 0)[0].reshape(us.size, vs.size, 3)

        def flat(knots: np.ndarray, mults: np.ndarray, own: int, deg: int) -> np.ndarray:
            m = np.clip(mults + deg - own, 1, deg)
            m[0] = m[-1] = deg + 1
            return expand_knots(knots, m)

        f = fit_surface(
            grid,
            points,
            p,
            q,
            flat(c.u_knots, c.u_mults, c.u_degree, p),
            flat(c.v_knots, c.v_mults, c.v_degree, q),
            target,
        )
        return f.patch, f.max_error, f.description

    def to_bspline(self) -> Conversion:
        """Exact composition per Bézier piece (module docstring), or a reported approximation.

        Raises:
            InvalidInput: ``tolerance_not_met`` when an approximation cannot reach the requested
                ``tolerance`` (the message gives the achieved error).
        """
        if "conversion" in self._cache:
            return self._cache["conversion"]  # type: ignore[no-any-return]
        tc = self.target.to_bspline()
        d = self.lattice.total_degree
        goal = self.tolerance if self.tolerance is not None else None
        patches: list[BSplineSurface] = []
        notes: list[str] = []
        fit_error = 0.0
        for k, patch in enumerate(tc.patches):
            why = self._patch_needs_fit(patch)
            if not why:
                patches.append(_compose_patch(self.lattice, patch))
                continue
            if goal is None:
                size = float(np.linalg.norm(np.ptp(self.lattice.deform(patch.poles.reshape(-1, 3))[0], axis=0)))
                goal = DEFAULT_FIT_RELATIVE_TARGET * max(size, 1e-300)
            fitted, err, desc = self._fit_patch(patch, goal)
            patches.append(fitted)
            fit_error = max(fit_error, err)
            notes.append(f"patch {k}: {why}; approximated by a {desc}")
        exact = tc.exact and not notes
        max_error = 0.0
        if not exact:
            max_error = max(fit_error, self._measured_error(tuple(patches), tc))
        if self.tolerance is not None and not exact and max_error > self.tolerance:
            raise InvalidInput(
                f"the requested tolerance {self.tolerance:.3g} cannot be met: the approximation deviates by "
                f"{max_error:.3g} ({'; '.join(notes) or 'the target conversion is approximate'})",
                code="tolerance_not_met",
                field=("tolerance",),
            )
        lattice_desc = f"{self.lattice.dim}-D lattice of degrees {list(self.lattice.degrees)} (D = {d})"
        method = (
            f"FFD by a {lattice_desc}: each Bézier piece composed exactly by polynomial de Casteljau "
            f"(bidegree x{d}), assembled per target patch"
            + (f"; {'; '.join(notes)}" if notes else "")
            + ("" if tc.exact else f"; target conversion approximate ({tc.method})")
        )
        conv = Conversion(tuple(patches), exact, max_error, tc.param_map, method, tc.scales, tc.jacobian)
        self._cache["conversion"] = conv
        return conv

    def _measured_error(self, patches: tuple[BSplineSurface, ...], tc: Conversion) -> float:
        """Native deformed points against the converted patches on the target's sample grid."""
        u, v = self.samples(41)
        native = self.derivatives(u, v, 0)[:, 0, 0]
        idx, pu, pv = tc.param_map(u, v)
        out = np.zeros(u.size)
        for k in np.unique(idx):
            sel = idx == k
            pts = patches[int(k)].derivatives(pu[sel], pv[sel], 0)[:, 0, 0]
            out[sel] = np.linalg.norm(pts - native[sel], axis=-1)
        return float(out.max())


# ============================================================ examples
def _tv_8_2_lattice(moved: bool = True) -> Spec:
    """TV-8.2's lattice: X0 = (1,2,0), S = (2,0,0), T = (0.5,1.5,0), U = (0,0.3,1), degrees (2,1,3)."""
    out: Spec = {
        "origin": [1.0, 2.0, 0.0],
        "axes": [[2.0, 0.0, 0.0], [0.5, 1.5, 0.0], [0.0, 0.3, 1.0]],
        "degrees": [2, 1, 3],
    }
    if moved:
        out["displacements"] = [{"index": [1, 1, 2], "offset": [0.0, 0.0, 0.5]}]
    return out


def _tv_8_3() -> Spec:
    """TV-8.3: the bilinear patch (1.2,2.1,0.1),(1.3,3.3,0.9) / (2.8,2.2,0.2),(3.0,3.4,0.8) under TV-8.2's lattice."""
    net = [[[1.2, 2.1, 0.1], [1.3, 3.3, 0.9]], [[2.8, 2.2, 0.2], [3.0, 3.4, 0.8]]]
    return {"kind": "ffd", "lattice": _tv_8_2_lattice(), "target": {"kind": "bezier", "poles": net}}


def _twisted_patch() -> Spec:
    """A bicubic patch over [0,2]x[0,2] twisted by a 3-D lattice of degrees (2,2,1): top layer turned."""
    net = [[[2 * i / 3, 2 * j / 3, 0.3 * np.sin(i) * np.cos(j) + 0.5] for j in range(4)] for i in range(4)]
    disp = []
    for i in range(3):
        for j in range(3):
            x, y = -0.1 + 1.1 * i - 1.0, -0.1 + 1.1 * j - 1.0  # identity pole relative to the centre (1, 1)
            ang = 0.6
            dx = x * np.cos(ang) - y * np.sin(ang) - x
            dy = x * np.sin(ang) + y * np.cos(ang) - y
            disp.append({"index": [i, j, 1], "offset": [float(dx), float(dy), 0.2 * (i - 1)]})
    lattice = {
        "origin": [-0.1, -0.1, -0.2],
        "axes": [[2.2, 0.0, 0.0], [0.0, 2.2, 0.0], [0.0, 0.0, 1.2]],
        "degrees": [2, 2, 1],
        "displacements": disp,
    }
    return {"kind": "ffd", "lattice": lattice, "target": {"kind": "bezier", "poles": net}}


def _planar_wave() -> Spec:
    """A 2-D lattice (TV-8.1's degrees (2, 3)) bending the xy-footprint of a bicubic height field; z kept."""
    nu, nv = 6, 5
    poles = [
        [[i / (nu - 1), j / (nv - 1), 0.2 * np.sin(3.0 * i / (nu - 1)) * (j % 2)] for j in range(nv)] for i in range(nu)
    ]
    return {
        "kind": "ffd",
        "lattice": {
            "origin": [0.0, 0.0],
            "axes": [[1.0, 0.0], [0.0, 1.0]],
            "degrees": [2, 3],
            "displacements": [
                {"index": [1, 2], "offset": [0.1, -0.2]},
                {"index": [1, 0], "offset": [0.0, 0.15]},
                {"index": [2, 3], "offset": [0.2, 0.1]},
            ],
        },
        "target": {
            "kind": "bspline",
            "u_degree": 3,
            "v_degree": 3,
            "u_knot_vector": [0, 0, 0, 0, 0.4, 0.7, 1, 1, 1, 1],
            "v_knot_vector": [0, 0, 0, 0, 0.5, 1, 1, 1, 1],
            "poles": poles,
        },
    }


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], Spec]]] = {
    "ffd_tv_8_3": ("TV-8.3: a bilinear patch under TV-8.2's lattice, exact as a 6 x 6 Bézier patch", _tv_8_3),
    "ffd_twisted_patch": (
        "a bicubic patch twisted by a 3-D lattice of degrees (2, 2, 1): bidegree (15, 15)",
        _twisted_patch,
    ),
    "ffd_planar_wave": ("a bicubic B-spline's footprint bent by a 2-D lattice (degrees 2, 3; z kept)", _planar_wave),
}
