"""The protocol every construction follows, and the result of converting one to B-spline patches."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from .errors import InvalidInput, OutOfDomain
from .evaluation import NAMES, named

if TYPE_CHECKING:
    from .bspline import BSplineSurface

__all__ = ["Surface", "Conversion", "Domain", "ParamMap", "Oracle", "identity_map"]

Domain = tuple[tuple[float, float], tuple[float, float]]
#: (u, v) of the construction -> (patch index, u, v) of the converted patches.
ParamMap = Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray]]

#: tolerance, relative to the domain's extent, within which a parameter counts as inside.
DOMAIN_SLACK = 1e-12
#: grid evaluation through the patches is tried for conversions of at most this many patches.
MAX_GRID_PIECES = 64


def identity_map(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The parameter map of a single patch with the construction's own parametrization."""
    return np.zeros(np.shape(u), dtype=np.int64), np.asarray(u), np.asarray(v)


@dataclass(frozen=True)
class Conversion:
    """A construction converted to OCCT's data model.

    Attributes:
        patches: one or more B-spline surfaces.
        exact: True when the patches represent the construction exactly.
        max_error: 0.0 when exact; otherwise the deviation measured on a check grid.
        param_map: (u, v) of the construction -> (patch, u, v).
        method: a short name of the conversion used.
        scales: for affine per-patch maps, (u, v) -> (du_patch/du, dv_patch/dv) per sample, so
            that derivatives can be compared; None means 1.
        jacobian: for maps that are not affine per patch, (u, v) -> (k, 2, 2)
            ``[[ds/du, ds/dv], [dt/du, dt/dv]]`` of the patch parameters (s, t); when given it is used
            instead of ``scales`` (OCCT's patch derivatives are carried to the construction's parameters).
        inverse_jacobian: the other direction, for maps whose forward Jacobian is singular somewhere
            (a triangle onto a square with a collapsed edge): (u, v) -> (k, 2, 2)
            ``J[:, a, b] = d(construction param b) / d(patch param a)``; the native derivatives are
            carried into the patches' parameters, and normals are skipped where that pair is degenerate.
            Takes precedence over ``jacobian`` and ``scales``.
        separable: the map is a product of two one-dimensional maps (patch row and ``u`` of the patch
            from ``u`` alone, patch column and ``v`` from ``v`` alone, scales likewise), so that a grid of
            the construction is a grid on every patch.
    """

    patches: tuple[BSplineSurface, ...]
    exact: bool
    max_error: float
    param_map: ParamMap
    method: str
    scales: Callable[[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]] | None = None
    jacobian: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None
    inverse_jacobian: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None
    separable: bool = False


@dataclass(frozen=True)
class Oracle:
    """A second opinion from OCCT on the same geometry, for the cross-check.

    Attributes:
        name: check name (reported as ``occt_<name>``).
        geometry: what OCCT should build, as plain data, e.g. ``{"type": "sphere", "center": [0, 0, 0],
            "radius": 1.0}``; the kernel's ``oracle(geometry, u, v, points)`` answers one distance per
            sample (projection onto an analytic surface, or evaluation at the same parameters for OCCT
            algorithms that reproduce the construction).
        informative: the figure is reported but does not decide ``passed`` (e.g. OCCT's GeomFill
            Coons, which is not the textbook patch).
    """

    name: str
    geometry: dict[str, Any]
    informative: bool = False


class Surface(ABC):
    """A surface construction with its own defining evaluator and a conversion to B-splines."""

    kind: ClassVar[str]

    @abstractmethod
    def domain(self) -> Domain:
        """((u0, u1), (v0, v1)) of the construction's parameters."""

    @abstractmethod
    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native partial derivatives at scattered parameters: (k, nder+1, nder+1, 3)."""

    @abstractmethod
    def to_bspline(self) -> Conversion:
        """Exact (or reported-approximate) conversion to B-spline patches."""

    @abstractmethod
    def to_spec(self) -> dict[str, Any]:
        """The JSON-ready description of this surface (the API's surface object)."""

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """Native derivatives on the tensor grid us x vs: (len(us), len(vs), K, K, 3)."""
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        d = self.derivatives(uu.ravel(), vv.ravel(), nder)
        return d.reshape(len(us), len(vs), *d.shape[1:])

    #: False for kinds whose parameter domain is not the rectangle ``domain()`` (e.g. a triangle):
    #: they override ``samples`` and ``grid`` and check their own parameters.
    tensor_domain: ClassVar[bool] = True

    def samples(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Cross-check sample parameters, flattened: an n x n grid over the domain (boundaries
        included) merged with the knot lines."""
        (u0, u1), (v0, v1) = self.domain()
        ku, kv = self.knot_lines()
        us = np.unique(np.concatenate((np.linspace(u0, u1, n), ku)))
        vs = np.unique(np.concatenate((np.linspace(v0, v1, n), kv)))
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        return uu.ravel(), vv.ravel()

    def grid(self, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray]:
        """The parameters of a uniform nu x nv evaluation grid, flattened (u index outer)."""
        (u0, u1), (v0, v1) = self.domain()
        us = np.array([u0]) if nu == 1 else np.linspace(u0, u1, nu)
        vs = np.array([v0]) if nv == 1 else np.linspace(v0, v1, nv)
        uu, vv = np.meshgrid(us, vs, indexing="ij")
        return uu.ravel(), vv.ravel()

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        """Parameter lines where the construction changes piece (sampled by the cross-check)."""
        (u0, u1), (v0, v1) = self.domain()
        return np.array([u0, u1]), np.array([v0, v1])

    def oracles(self) -> list[Oracle]:
        """OCCT's own objects or algorithms for the same geometry (none by default)."""
        return []

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """Residuals of closed forms the surface satisfies (implicit equation, radius ...), per sample."""
        return []

    def control_points(self) -> np.ndarray:
        """Every control point, (k, 3): used for the model's size."""
        pts = np.concatenate([p.poles.reshape(-1, 3) for p in self.to_bspline().patches])
        return pts

    def size(self) -> float:
        """Diagonal of the control points' bounding box (at least 1e-300)."""
        pts = self.control_points()
        return max(float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))), 1e-300)

    def check_params(
        self, u: np.ndarray, v: np.ndarray, clamp: bool = False, field: str = "params"
    ) -> tuple[np.ndarray, np.ndarray]:
        """Refuse (or clamp) parameters outside the domain."""
        (u0, u1), (v0, v1) = self.domain()
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        if not (np.all(np.isfinite(u)) and np.all(np.isfinite(v))):
            raise InvalidInput("parameters must be finite", code="not_finite", field=(field,))
        if clamp:
            return np.clip(u, u0, u1), np.clip(v, v0, v1)
        su = DOMAIN_SLACK * max(u1 - u0, 1.0)
        sv = DOMAIN_SLACK * max(v1 - v0, 1.0)
        bad = (u < u0 - su) | (u > u1 + su) | (v < v0 - sv) | (v > v1 + sv)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise OutOfDomain(
                f"parameter ({u[i]:.17g}, {v[i]:.17g}) lies outside the domain "
                f'[{u0:g}, {u1:g}] x [{v0:g}, {v1:g}]; pass "clamp": true to clamp',
                field=(field, i),
            )
        return np.clip(u, u0, u1), np.clip(v, v0, v1)

    def evaluate(
        self, u: np.ndarray, v: np.ndarray, nder: int = 0, normals: bool = False, evaluator: str = "auto"
    ) -> dict[str, np.ndarray]:
        """Named evaluation at scattered parameters (points, du, dv, ..., normals); ``evaluator`` as in
        ``evaluate_grid`` (``"auto"`` takes the exact patches where the conversion's map has constant
        scales on each patch)."""
        u, v = np.asarray(u, dtype=np.float64).ravel(), np.asarray(v, dtype=np.float64).ravel()
        _check_evaluator(evaluator)
        if evaluator != "native":
            out = self._points_through_patches(u, v, nder, normals)
            if out is not None:
                return out
            if evaluator == "patches":
                raise _no_patches(self.kind)
        d = self.derivatives(u, v, max(nder, 1 if normals else 0))
        return named(d, nder, normals)

    def _exact_conversion(self, nder: int) -> Conversion | None:
        """The conversion when evaluation may go through its patches (exact, constant per-patch scales)."""
        if not self.tensor_domain or not 0 <= nder <= 2:
            return None
        try:
            conv = self.to_bspline()
        except InvalidInput:
            return None
        if not conv.exact or conv.jacobian is not None or conv.inverse_jacobian is not None:
            return None
        if len(conv.patches) == 1 and conv.patches[0] is self:
            return None
        return conv

    def _points_through_patches(
        self, u: np.ndarray, v: np.ndarray, nder: int, normals: bool
    ) -> dict[str, np.ndarray] | None:
        conv = self._exact_conversion(nder)
        if conv is None:
            return None
        if conv.param_map is identity_map and conv.scales is None and len(conv.patches) == 1:
            return conv.patches[0].evaluate(u, v, nder, normals)
        idx, pu, pv = (np.asarray(a) for a in conv.param_map(u, v))
        su, sv = (np.ones(u.size), np.ones(u.size)) if conv.scales is None else conv.scales(u, v)
        out: dict[str, np.ndarray] = {}
        for k in np.unique(idx):
            sel = np.flatnonzero(idx == k)
            a, b = np.asarray(su, dtype=np.float64)[sel], np.asarray(sv, dtype=np.float64)[sel]
            if np.any(a != a[0]) or np.any(b != b[0]):
                return None
            res = conv.patches[int(k)].evaluate(pu[sel], pv[sel], nder, normals)
            _place(out, (u.size,), sel, res, float(a[0]), float(b[0]))
        return out

    def evaluate_grid(
        self, us: np.ndarray, vs: np.ndarray, nder: int = 0, normals: bool = False, evaluator: str = "auto"
    ) -> dict[str, np.ndarray]:
        """Named evaluation on a tensor grid; arrays shaped (len(us), len(vs), 3).

        Args:
            us, vs: the grid's parameter values.
            nder: derivative order (0..2).
            normals: also the unit normals.
            evaluator: ``"native"`` — the construction's own defining evaluator; ``"patches"`` — the
                exact B-spline patches of its conversion through the one B-spline evaluator (the
                construction's parameters mapped piece by piece, derivatives carried by the map's
                scales); ``"auto"`` — the patches where the conversion is exact and the map keeps
                the grid a grid on every patch (the same speed for every kind), else native.

        Raises:
            InvalidInput: ``evaluator="patches"`` for a construction without such a conversion.
        """
        us, vs = np.asarray(us, dtype=np.float64), np.asarray(vs, dtype=np.float64)
        _check_evaluator(evaluator)
        if evaluator != "native":
            out = self._grid_through_patches(us, vs, nder, normals)
            if out is not None:
                return out
            if evaluator == "patches":  # a map that does not keep the grid a grid: the points one by one
                uu, vv = np.meshgrid(us, vs, indexing="ij")
                flat = self._points_through_patches(uu.ravel(), vv.ravel(), nder, normals)
                if flat is None:
                    raise _no_patches(self.kind)
                return {k: a.reshape((us.size, vs.size) + a.shape[1:]) for k, a in flat.items()}
        d = self.derivatives_grid(us, vs, max(nder, 1 if normals else 0))
        return named(d, nder, normals)

    def _grid_through_patches(
        self, us: np.ndarray, vs: np.ndarray, nder: int, normals: bool
    ) -> dict[str, np.ndarray] | None:
        """The grid evaluated on the exact patches, or None where that does not apply."""
        conv = self._exact_conversion(nder)
        if conv is None:
            return None
        if conv.param_map is identity_map and conv.scales is None and len(conv.patches) == 1:
            return conv.patches[0].evaluate_grid(us, vs, nder, normals)
        if len(conv.patches) > MAX_GRID_PIECES:
            return None
        return _pieces_on_grid(conv, us, vs, nder, normals)


def _pieces_on_grid(
    conv: Conversion, us: np.ndarray, vs: np.ndarray, nder: int, normals: bool
) -> dict[str, np.ndarray] | None:
    """Evaluate a tensor grid patch by patch when the map sends each patch's share of the grid to a
    sub-grid of that patch (rows x columns, patch u by row, patch v by column, constant scales).

    Derivatives are carried to the construction's parameters with the scales s = d(patch)/d(construction):
    d/du = s_u d/ds, d2/du2 = s_u^2 d2/ds2, d2/dudv = s_u s_v d2/dsdt; normals flip with sign(s_u s_v).
    Returns None when some patch's share is not such a sub-grid.
    """
    if conv.separable:
        return _separable_on_grid(conv, us, vs, nder, normals)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    shape = (us.size, vs.size)
    idx, pu, pv = (np.asarray(a).reshape(shape) for a in conv.param_map(uu.ravel(), vv.ravel()))
    if conv.scales is None:
        su = sv = np.ones(shape)
    else:
        su, sv = (np.asarray(a, dtype=np.float64).reshape(shape) for a in conv.scales(uu.ravel(), vv.ravel()))
    out: dict[str, np.ndarray] = {}
    for k in np.unique(idx):
        sel = idx == k
        rows, cols = sel.any(axis=1), sel.any(axis=0)
        if not np.array_equal(sel, np.outer(rows, cols)):
            return None
        block = np.ix_(rows, cols)
        bu, bv, bsu, bsv = pu[block], pv[block], su[block], sv[block]
        separable = np.all(bu == bu[:, :1]) and np.all(bv == bv[:1, :])
        if not (separable and np.all(bsu == bsu[0, 0]) and np.all(bsv == bsv[0, 0])):
            return None
        res = conv.patches[int(k)].evaluate_grid(bu[:, 0], bv[0, :], nder, normals)
        _place(out, shape, block, res, float(bsu[0, 0]), float(bsv[0, 0]))
    return out


def _separable_on_grid(
    conv: Conversion, us: np.ndarray, vs: np.ndarray, nder: int, normals: bool
) -> dict[str, np.ndarray]:
    """``_pieces_on_grid`` for a product map: the map applied along each axis once (grid lines only)."""
    nu, nv = us.size, vs.size
    row_k, pu, _ = (np.asarray(a) for a in conv.param_map(us, np.full(nu, vs[0])))
    col_k, _, pv = (np.asarray(a) for a in conv.param_map(np.full(nv, us[0]), vs))
    if conv.scales is None:
        su, sv = np.ones(nu), np.ones(nv)
    else:
        su = np.asarray(conv.scales(us, np.full(nu, vs[0]))[0], dtype=np.float64)
        sv = np.asarray(conv.scales(np.full(nv, us[0]), vs)[1], dtype=np.float64)
    axes = _Axes(us, vs, row_k, col_k, pu, pv, su, sv)
    if np.unique(col_k).size == 1:  # bands of rows, each on one patch: written in place into one array
        banded = _row_bands_on_grid(conv, axes, nder, normals)
        if banded is not None:
            return banded
    return _separable_blocks(conv, axes, nder, normals)


@dataclass(frozen=True)
class _Axes:
    """A product map along the grid's axes: each row's and column's patch group, patch parameter and scale."""

    us: np.ndarray
    vs: np.ndarray
    row_k: np.ndarray
    col_k: np.ndarray
    pu: np.ndarray
    pv: np.ndarray
    su: np.ndarray
    sv: np.ndarray


def _separable_blocks(conv: Conversion, axes: _Axes, nder: int, normals: bool) -> dict[str, np.ndarray]:
    """``_separable_on_grid`` block by block: each (row group, column group) on its patch, then placed."""
    us, vs, row_k, col_k, pu, pv, su, sv = (
        axes.us,
        axes.vs,
        axes.row_k,
        axes.col_k,
        axes.pu,
        axes.pv,
        axes.su,
        axes.sv,
    )
    nu, nv = us.size, vs.size
    out: dict[str, np.ndarray] = {}
    for a in np.unique(row_k):
        rows = np.flatnonzero(row_k == a)
        for b in np.unique(col_k):
            cols = np.flatnonzero(col_k == b)
            k = int(np.asarray(conv.param_map(us[rows[:1]], vs[cols[:1]])[0])[0])
            res = conv.patches[k].evaluate_grid(pu[rows], pv[cols], nder, normals)
            rs, cs = _span_of(rows), _span_of(cols)
            where = (rs, cs) if isinstance(rs, slice) and isinstance(cs, slice) else np.ix_(rows, cols)
            _place(out, (nu, nv), where, res, _uniform(su[rows, None]), _uniform(sv[None, cols]))
    return out


def _row_bands_on_grid(conv: Conversion, axes: _Axes, nder: int, normals: bool) -> dict[str, np.ndarray] | None:
    """``_separable_on_grid`` when all columns share one patch per row: each patch writes its rows of one
    (nu, nv, fields, 3) array (consecutive rows are one contiguous block) and the scales are applied in
    place. None when a patch's rows are not consecutive or a patch is not a B-spline surface."""
    us, vs, row_k, pu, pv, su, sv = axes.us, axes.vs, axes.row_k, axes.pu, axes.pv, axes.su, axes.sv
    nu, nv = us.size, vs.size
    names = [name for kl, name in NAMES.items() if sum(kl) <= nder] + (["normals"] if normals else [])
    buf = np.empty((nu, nv, len(names), 3))
    for a in np.unique(row_k):
        rows = np.flatnonzero(row_k == a)
        k = int(np.asarray(conv.param_map(us[rows[:1]], vs[:1])[0])[0])
        patch = conv.patches[k]
        band = _span_of(rows)
        fill = getattr(patch, "_named", None)
        if not isinstance(band, slice) or fill is None:
            return None
        fill(pu[rows], pv, nder, normals, grid=True, into=buf[band].reshape(-1, len(names), 3))
        a_, b_ = _uniform(su[rows][:, None, None]), _uniform(sv[None, :, None])
        factors = [_factor(n, a_, b_) for n in names]
        view = buf[band]
        if all(isinstance(x, float) for x in factors):  # constant scales: one pass over the band
            if any(x != 1.0 for x in factors):
                view *= np.array(factors)[:, None]
            continue
        for f, x in enumerate(factors):
            if not np.all(np.asarray(x) == 1.0):
                view[:, :, f, :] *= x
    return {name: buf[:, :, f, :] for f, name in enumerate(names)}


def _span_of(idx: np.ndarray) -> slice | np.ndarray:
    """Increasing indices as a slice when they are consecutive (block writes without fancy indexing)."""
    if idx.size and int(idx[-1]) - int(idx[0]) == idx.size - 1:
        return slice(int(idx[0]), int(idx[-1]) + 1)
    return idx


def _uniform(x: np.ndarray) -> float | np.ndarray:
    """A scale array that holds one value, as that float."""
    return float(x.flat[0]) if x.size and bool(np.all(x == x.flat[0])) else x


def _place(
    out: dict[str, np.ndarray], shape: tuple[int, ...], where: Any, res: dict[str, np.ndarray], a: Any, b: Any
) -> None:
    """Write one patch's named results into ``out`` (arrays of ``shape`` + (3,), made on first use) at
    ``where``, carried to the construction's parameters by the scales a = ds/du and b = dt/dv (floats, or
    arrays broadcasting over the block): d/du = a d/ds, d2/du2 = a² d2/ds2, d2/dudv = a b d2/dsdt, and the
    normals flip with sign(a b)."""
    block = isinstance(where, tuple) and all(isinstance(w, slice) for w in where)
    for name, values in res.items():
        if name not in out:
            out[name] = np.empty(shape + values.shape[-1:])
        f = np.asarray(_factor(name, a, b), dtype=np.float64)
        if block:  # slices: a view, written in place
            target = out[name][where]
            if f.ndim == 0 and float(f) == 1.0:
                target[...] = values
            else:
                np.multiply(values, f[..., None], out=target)
        else:
            out[name][where] = values * f[..., None]


def _factor(name: str, a: Any, b: Any) -> Any:
    """The factor carrying a named patch result to the construction's parameters (scales a, b; see ``_place``)."""
    return {"du": a, "dv": b, "duu": a * a, "duv": a * b, "dvv": b * b, "normals": np.sign(a * b)}.get(name, 1.0)


def _check_evaluator(evaluator: str) -> None:
    if evaluator not in ("auto", "native", "patches"):
        raise InvalidInput(
            f"evaluator must be auto, native or patches; got {evaluator!r}", code="bad_value", field=("evaluator",)
        )


def _no_patches(kind: str) -> InvalidInput:
    return InvalidInput(
        f"{kind} has no exact B-spline conversion with constant parameter scales on each patch;"
        ' use evaluator "native" or "auto"',
        code="no_exact_patches",
        field=("evaluator",),
    )
