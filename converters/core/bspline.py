"""The canonical value type: a (rational) B-spline surface in OCCT's data model, and its evaluator."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _kernels, limits
from .basis import compress_knots, expand_knots
from .errors import InvalidInput
from .evaluation import NAMES, NORMAL_EPS
from .surface import Conversion, Domain, Surface, identity_map
from .validate import as_float_array, check_degree, check_knot_values, check_pole_grid, check_weights, frozen

__all__ = ["BSplineSurface", "check_knots", "unroll_periodic"]


def check_knots(
    knots: Any,
    mults: Any,
    degree: int,
    n_poles: int,
    periodic: bool,
    field_prefix: str,
) -> tuple[np.ndarray, np.ndarray]:
    """Validate distinct knots + multiplicities for one direction (OCCT's rules).

    Args:
        knots: distinct knot values, strictly increasing.
        mults: multiplicities (integers >= 1).
        degree: the direction's degree.
        n_poles: poles along the direction.
        periodic: OCCT periodic convention (first and last multiplicity equal, poles = sum - last).
        field_prefix: ``"u"`` or ``"v"`` (names the fields in errors).

    Raises:
        InvalidInput: naming the rule that failed.
    """
    kf, mf = (f"{field_prefix}_knots", f"{field_prefix}_mults") if field_prefix else ("knots", "mults")
    k = check_knot_values(as_float_array(knots, (kf,), ndim=1), (kf,))
    try:
        m_raw = np.asarray(mults)
    except (ValueError, TypeError) as exc:  # pragma: no cover - numpy accepts almost anything
        raise InvalidInput("multiplicities must be integers", code="bad_type", field=(mf,)) from exc
    if m_raw.ndim != 1 or m_raw.size == 0:
        raise InvalidInput("multiplicities must be a non-empty list of integers", code="bad_shape", field=(mf,))
    if not np.issubdtype(m_raw.dtype, np.integer):
        if not np.issubdtype(m_raw.dtype, np.floating) or np.any(m_raw != np.round(m_raw)):
            raise InvalidInput("multiplicities must be integers", code="bad_type", field=(mf,))
    m = m_raw.astype(np.int64)
    if k.size != m.size:
        raise InvalidInput(
            f"{kf} has {k.size} values but {mf} has {m.size}; they must have the same length",
            code="length_mismatch",
            field=(mf,),
        )
    if k.size < 2:
        raise InvalidInput("at least two distinct knots are needed", code="too_few_knots", field=(kf,))
    d = np.diff(k)
    if np.any(d <= 0.0):
        i = int(np.flatnonzero(d <= 0.0)[0]) + 1
        raise InvalidInput(
            f"distinct knots must be strictly increasing (knot {i} = {k[i]:.17g} <= knot {i - 1} = {k[i - 1]:.17g});"
            f" give repeated knots through {mf}",
            code="knots_not_increasing",
            field=(kf, i),
        )
    span = float(k[-1] - k[0])
    if np.any(d < limits.MIN_KNOT_SPACING * span):
        i = int(np.flatnonzero(d < limits.MIN_KNOT_SPACING * span)[0]) + 1
        raise InvalidInput(
            f"distinct knots must be at least {limits.MIN_KNOT_SPACING:g} x the knot range apart "
            f"(knots {i - 1} and {i} differ by {d[i - 1]:.3g})",
            code="knots_too_close",
            field=(kf, i),
        )
    if np.any(m < 1):
        i = int(np.flatnonzero(m < 1)[0])
        raise InvalidInput("multiplicities must be >= 1", code="mult_out_of_range", field=(mf, i))
    interior = m[1:-1]
    if np.any(interior > degree):
        i = int(np.flatnonzero(interior > degree)[0]) + 1
        raise InvalidInput(
            f"interior multiplicity must be <= degree ({degree}), got {m[i]} (OCCT refuses C^-1 knots; split "
            "the surface into two instead)",
            code="mult_out_of_range",
            field=(mf, i),
        )
    if periodic:
        if m[0] != m[-1]:
            raise InvalidInput(
                "periodic: first and last multiplicities must be equal", code="periodic_mults", field=(mf,)
            )
        if m[0] > degree:
            raise InvalidInput(
                f"periodic: end multiplicity must be <= degree ({degree})", code="mult_out_of_range", field=(mf, 0)
            )
        expected = int(m[:-1].sum())
        rule = "sum of multiplicities minus the last one"
    else:
        for end in (0, m.size - 1):
            if m[end] > degree + 1:
                raise InvalidInput(
                    f"end multiplicity must be <= degree + 1 ({degree + 1}), got {m[end]}",
                    code="mult_out_of_range",
                    field=(mf, end),
                )
        expected = int(m.sum()) - degree - 1
        rule = "sum of multiplicities - degree - 1"
    if expected != n_poles:
        raise InvalidInput(
            f"{n_poles} poles along {field_prefix} but the knots call for {expected} ({rule})",
            code="mults_poles_mismatch",
            field=(mf,),
        )
    if n_poles < degree + 1:
        raise InvalidInput(
            f"at least degree + 1 = {degree + 1} poles are needed along {field_prefix}, got {n_poles}",
            code="too_few_poles",
            field=("poles",),
        )
    if not periodic:
        flat = expand_knots(k, m)
        if not flat[degree] < flat[n_poles]:
            raise InvalidInput(
                f"the parameter domain [{flat[degree]:g}, {flat[n_poles]:g}] along {field_prefix} is empty",
                code="empty_domain",
                field=(kf,),
            )
    return k, m


def unroll_periodic(
    knots: np.ndarray, mults: np.ndarray, degree: int, poles_h: np.ndarray, axis: int
) -> tuple[np.ndarray, np.ndarray]:
    """A periodic direction as an equivalent non-periodic one (flat knots, wrapped poles).

    OCCT's convention: N = sum(mults) - mults[-1] poles; one period of the flat sequence is
    t_0..t_{N-1} (the first knot repeated m_0 times), extended by ``t_{i+N} = t_i + T``; the basis
    function starting at t_i carries pole ``(i + p - m_0 + 1) mod N`` (measured against OCCT for
    degrees 1-4 and first multiplicities 1-3 in tests/test_occt_door.py).
    """
    n = int(mults[:-1].sum())
    period = float(knots[-1] - knots[0])
    base = expand_knots(knots[:-1], mults[:-1])  # t_0 .. t_{N-1}
    idx = np.arange(-degree, n + degree + 1)
    flat = base[idx % n] + period * np.floor_divide(idx, n)
    pole_idx = (np.arange(-degree, n) + degree - int(mults[0]) + 1) % n
    return flat, np.take(poles_h, pole_idx, axis=axis)


@dataclass(frozen=True, eq=False)
class BSplineSurface(Surface):
    """A tensor-product (rational) B-spline surface.

    Attributes:
        u_degree, v_degree: degrees (1..25).
        u_knots, v_knots: distinct knots, strictly increasing.
        u_mults, v_mults: multiplicities.
        poles: (nu, nv, 3) Euclidean control points, ``poles[i, j]`` with i along u.
        weights: (nu, nv) positive weights, or None (non-rational).
        u_periodic, v_periodic: OCCT periodic convention.
    """

    kind = "bspline"

    u_degree: int
    v_degree: int
    u_knots: np.ndarray
    u_mults: np.ndarray
    v_knots: np.ndarray
    v_mults: np.ndarray
    poles: np.ndarray
    weights: np.ndarray | None = None
    u_periodic: bool = False
    v_periodic: bool = False
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        p = check_degree(self.u_degree, ("u_degree",))
        q = check_degree(self.v_degree, ("v_degree",))
        poles = check_pole_grid(self.poles)
        nu, nv = poles.shape[:2]
        uk, um = check_knots(self.u_knots, self.u_mults, p, nu, bool(self.u_periodic), "u")
        vk, vm = check_knots(self.v_knots, self.v_mults, q, nv, bool(self.v_periodic), "v")
        w = None if self.weights is None else check_weights(self.weights, (nu, nv), ("weights",))
        set_ = object.__setattr__
        set_(self, "u_degree", p)
        set_(self, "v_degree", q)
        set_(self, "poles", frozen(poles))
        set_(self, "weights", None if w is None else frozen(w))
        set_(self, "u_knots", frozen(uk))
        set_(self, "v_knots", frozen(vk))
        um, vm = um.copy(), vm.copy()
        um.setflags(write=False)
        vm.setflags(write=False)
        set_(self, "u_mults", um)
        set_(self, "v_mults", vm)
        set_(self, "u_periodic", bool(self.u_periodic))
        set_(self, "v_periodic", bool(self.v_periodic))

    # ----------------------------------------------------------------- construction helpers
    @classmethod
    def from_flat(
        cls,
        u_degree: int,
        v_degree: int,
        u_knot_vector: Sequence[float] | np.ndarray,
        v_knot_vector: Sequence[float] | np.ndarray,
        poles: Any,
        weights: Any = None,
    ) -> BSplineSurface:
        """Build from flat knot vectors (non-periodic)."""
        fu = _flat_vector(u_knot_vector, "u_knot_vector")
        fv = _flat_vector(v_knot_vector, "v_knot_vector")
        uk, um = compress_knots(fu)
        vk, vm = compress_knots(fv)
        return cls(u_degree, v_degree, uk, um, vk, vm, poles, weights)

    @classmethod
    def from_homogeneous(
        cls,
        u_degree: int,
        v_degree: int,
        u_flat: np.ndarray,
        v_flat: np.ndarray,
        poles_h: np.ndarray,
        rational: bool,
    ) -> BSplineSurface:
        """Build from flat knots and homogeneous poles (w x, w y, w z, w)."""
        uk, um = compress_knots(u_flat)
        vk, vm = compress_knots(v_flat)
        w = poles_h[..., 3]
        pts = poles_h[..., :3] / w[..., None]
        return cls(u_degree, v_degree, uk, um, vk, vm, pts, w if rational else None)

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "kind": "bspline",
            "u_degree": self.u_degree,
            "v_degree": self.v_degree,
            "u_knots": self.u_knots.tolist(),
            "u_mults": self.u_mults.tolist(),
            "v_knots": self.v_knots.tolist(),
            "v_mults": self.v_mults.tolist(),
            "poles": self.poles.tolist(),
        }
        if self.weights is not None:
            out["weights"] = self.weights.tolist()
        if self.u_periodic:
            out["u_periodic"] = True
        if self.v_periodic:
            out["v_periodic"] = True
        return out

    # ----------------------------------------------------------------- properties
    @property
    def rational(self) -> bool:
        return self.weights is not None

    @property
    def shape(self) -> tuple[int, int]:
        return int(self.poles.shape[0]), int(self.poles.shape[1])

    def homogeneous(self) -> np.ndarray:
        """(nu, nv, 4) poles (w x, w y, w z, w)."""
        w = np.ones(self.shape) if self.weights is None else self.weights
        return np.concatenate([self.poles * w[..., None], w[..., None]], axis=-1)

    def flat_knots(self) -> tuple[np.ndarray, np.ndarray]:
        """Flat knot vectors (u, v) of the non-periodic form (see ``unrolled``)."""
        u_flat, v_flat, _ = self._unrolled()
        return u_flat, v_flat

    def _unrolled(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if "unrolled" not in self._cache:
            h = self.homogeneous()
            if self.u_periodic:
                u_flat, h = unroll_periodic(self.u_knots, self.u_mults, self.u_degree, h, axis=0)
            else:
                u_flat = expand_knots(self.u_knots, self.u_mults)
            if self.v_periodic:
                v_flat, h = unroll_periodic(self.v_knots, self.v_mults, self.v_degree, h, axis=1)
            else:
                v_flat = expand_knots(self.v_knots, self.v_mults)
            self._cache["unrolled"] = (u_flat, v_flat, h)
        return self._cache["unrolled"]  # type: ignore[no-any-return]

    def unrolled(self) -> BSplineSurface:
        """The same surface with no periodic direction (knots extended, poles wrapped)."""
        if not (self.u_periodic or self.v_periodic):
            return self
        u_flat, v_flat, h = self._unrolled()
        return BSplineSurface.from_homogeneous(self.u_degree, self.v_degree, u_flat, v_flat, h, self.rational)

    def domain(self) -> Domain:
        u_flat, v_flat, h = self._unrolled()
        nu, nv = h.shape[:2]
        return (
            (float(u_flat[self.u_degree]), float(u_flat[nu])),
            (float(v_flat[self.v_degree]), float(v_flat[nv])),
        )

    def knot_lines(self) -> tuple[np.ndarray, np.ndarray]:
        (u0, u1), (v0, v1) = self.domain()
        uk = self.u_knots[(self.u_knots >= u0) & (self.u_knots <= u1)]
        vk = self.v_knots[(self.v_knots >= v0) & (self.v_knots <= v1)]
        return np.unique(np.concatenate(([u0, u1], uk))), np.unique(np.concatenate(([v0, v1], vk)))

    def control_points(self) -> np.ndarray:
        return self.poles.reshape(-1, 3)

    def to_bspline(self) -> Conversion:
        return Conversion((self,), True, 0.0, identity_map, "identity")

    def wrap(self, u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Bring parameters of periodic directions into the base period."""
        (u0, u1), (v0, v1) = self.domain()
        # parameters already in [u0, u1] stay (u1 keeps the last span at a C0 seam, as OCCT)
        if self.u_periodic:
            u = np.where((u >= u0) & (u <= u1), u, u0 + np.mod(u - u0, u1 - u0))
        if self.v_periodic:
            v = np.where((v >= v0) & (v <= v1), v, v0 + np.mod(v - v0, v1 - v0))
        return u, v

    def check_params(
        self, u: np.ndarray, v: np.ndarray, clamp: bool = False, field: str = "params"
    ) -> tuple[np.ndarray, np.ndarray]:
        u, v = self.wrap(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
        return super().check_params(u, v, clamp, field)

    # ----------------------------------------------------------------- evaluation (compiled, span-wise)
    def _kernel_args(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Flat knots and (nu, nv, 4) homogeneous poles of the non-periodic form, as the kernels take them."""
        if "kernel" not in self._cache:
            u_flat, v_flat, h = self._unrolled()
            self._cache["kernel"] = (_kernels.c64(u_flat), _kernels.c64(v_flat), _kernels.c64(h))
        return self._cache["kernel"]  # type: ignore[no-any-return]

    def _run(
        self,
        u: np.ndarray,
        v: np.ndarray,
        grid: bool,
        nder: int,
        mode: int,
        out: np.ndarray,
        slots: np.ndarray,
        nslot: int,
    ) -> None:
        """One kernel pass: scattered (u[i], v[i]) or the grid u x v, written into ``out`` (points, slots, dim)."""
        u_flat, v_flat, h = self._kernel_args()
        run = _kernels.surface_grid if grid else _kernels.surface_points
        run(
            u_flat,
            v_flat,
            self.u_degree,
            self.v_degree,
            h,
            _kernels.c64(u),
            _kernels.c64(v),
            nder,
            mode,
            out,
            slots,
            nslot,
            NORMAL_EPS,
        )

    def _params(self, u: np.ndarray, v: np.ndarray, grid: bool) -> tuple[np.ndarray, np.ndarray]:
        u = np.asarray(u, dtype=np.float64)
        v = np.asarray(v, dtype=np.float64)
        if not grid:
            u, v = np.broadcast_arrays(u, v)
        return self.wrap(u.ravel(), v.ravel())

    def _derivative_array(self, u: np.ndarray, v: np.ndarray, nder: int, grid: bool, mode: int) -> np.ndarray:
        nder = _order(nder)
        u, v = self._params(u, v, grid)
        kk = nder + 1
        k, l = np.meshgrid(np.arange(kk), np.arange(kk), indexing="ij")
        slots = np.where(k + l <= nder, k * kk + l, -1).astype(np.int64)
        npts = u.size * v.size if grid else u.size
        dim = 4 if mode == _kernels.HOMOGENEOUS else 3
        out = np.zeros((npts, kk, kk, dim))
        self._run(u, v, grid, nder, mode, out.reshape(npts, kk * kk, dim), slots, -1)
        return out.reshape(u.size, v.size, *out.shape[1:]) if grid else out

    def _mode(self) -> int:
        return _kernels.RATIONAL if self.rational else _kernels.POLYNOMIAL

    def homogeneous_derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """(k, K, K, 4) derivatives of the homogeneous surface at scattered (u, v)."""
        return self._derivative_array(u, v, nder, False, _kernels.HOMOGENEOUS)

    def homogeneous_derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        """(len(us), len(vs), K, K, 4) homogeneous derivatives on a grid, span-wise (banded)."""
        return self._derivative_array(us, vs, nder, True, _kernels.HOMOGENEOUS)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        return self._derivative_array(u, v, nder, False, self._mode())

    def derivatives_grid(self, us: np.ndarray, vs: np.ndarray, nder: int) -> np.ndarray:
        return self._derivative_array(us, vs, nder, True, self._mode())

    def _named(
        self, u: np.ndarray, v: np.ndarray, nder: int, normals: bool, grid: bool, into: np.ndarray | None = None
    ) -> dict[str, np.ndarray]:
        """The API's named fields in one kernel pass (normals from du x dv in the same pass); the fields
        are views of one (points, fields, 3) array, ``into`` when given (C-contiguous float64; the fields
        in ``NAMES`` order up to ``nder``, then the normals)."""
        nder = _order(nder)
        u, v = self._params(u, v, grid)
        order = max(nder, 1 if normals else 0)
        fields = [(kl, name) for kl, name in NAMES.items() if sum(kl) <= nder]
        slots = np.full((order + 1, order + 1), -1, dtype=np.int64)
        for f, ((k, l), _) in enumerate(fields):
            slots[k, l] = f
        npts = u.size * v.size if grid else u.size
        nf = len(fields) + (1 if normals else 0)
        out = np.empty((npts, nf, 3)) if into is None else into
        if out.shape != (npts, nf, 3) or out.dtype != np.float64 or not out.flags.c_contiguous:
            raise ValueError(f"into must be a C-contiguous float64 array of shape {(npts, nf, 3)}")
        self._run(u, v, grid, order, self._mode(), out, slots, len(fields) if normals else -1)
        shaped = out.reshape(u.size, v.size, nf, 3) if grid else out
        res = {name: shaped[..., f, :] for f, (_, name) in enumerate(fields)}
        if normals:
            res["normals"] = shaped[..., len(fields), :]
        return res

    def evaluate(
        self, u: np.ndarray, v: np.ndarray, nder: int = 0, normals: bool = False, evaluator: str = "auto"
    ) -> dict[str, np.ndarray]:
        if evaluator not in ("auto", "native", "patches"):  # the base class names the error
            return super().evaluate(u, v, nder, normals, evaluator)
        return self._named(u, v, nder, normals, grid=False)

    def evaluate_grid(
        self, us: np.ndarray, vs: np.ndarray, nder: int = 0, normals: bool = False, evaluator: str = "auto"
    ) -> dict[str, np.ndarray]:
        if evaluator not in ("auto", "native", "patches"):  # the base class names the error
            return super().evaluate_grid(us, vs, nder, normals, evaluator)
        return self._named(us, vs, nder, normals, grid=True)


def _order(nder: int) -> int:
    """A derivative order as a non-negative int."""
    n = int(nder)
    if n < 0 or n != nder:
        raise ValueError(f"derivative order must be a non-negative integer, got {nder!r}")
    return n


def _flat_vector(value: Any, name: str) -> np.ndarray:
    flat = as_float_array(value, (name,), ndim=1)
    d = np.diff(flat)
    if np.any(d < 0.0):
        i = int(np.flatnonzero(d < 0.0)[0]) + 1
        raise InvalidInput("knot vector must be non-decreasing", code="knots_not_increasing", field=(name, i))
    return flat


def knots_and_mults(
    knots: Any, mults: Any, knot_vector: Any, periodic: bool = False, prefix: str = ""
) -> tuple[Any, Any]:
    """One direction's knots as OCCT's distinct knots + multiplicities, from either form of the API.

    ``prefix`` names the fields (``"u_"`` gives ``u_knots``, ``u_mults``, ``u_knot_vector``; curves use
    ``""``).

    Raises:
        InvalidInput: ``conflicting_fields`` (both forms, or a flat vector on a periodic direction),
            ``missing_field`` (neither), ``knots_not_increasing`` (a decreasing flat vector).
    """
    vector_field = f"{prefix}knot_vector"
    if knot_vector is not None:
        if knots is not None or mults is not None:
            raise InvalidInput(
                f"give either {prefix}knots + {prefix}mults or {vector_field}, not both",
                code="conflicting_fields",
                field=(vector_field,),
            )
        if periodic:
            raise InvalidInput(
                f"a periodic direction takes {prefix}knots + {prefix}mults (OCCT's periodic convention), not a "
                "flat vector",
                code="conflicting_fields",
                field=(vector_field,),
            )
        return compress_knots(_flat_vector(knot_vector, vector_field))
    if knots is None or mults is None:
        raise InvalidInput(
            f"{prefix}knots and {prefix}mults (or {vector_field}) are required",
            code="missing_field",
            field=(f"{prefix}knots",),
        )
    return knots, mults
