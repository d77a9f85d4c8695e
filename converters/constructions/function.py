"""Function surfaces z = f(x, y) in Bernstein form over a rectangle, and their exact Bézier net.

math-spec §1.6 (Ch.9 §2(4)): ``f(x, y) = Σ b_ij B_i^m(x') B_j^n(y')`` with ``x' = (x - x0) / (x1 - x0)``,
``y' = (y - y0) / (y1 - y0)``. As a parametric surface over [0, 1]²,
``S(u, v) = (x0 + u Δx, y0 + v Δy, f)``; by linear precision of the Bernstein basis
(``Σ (i/m) B_i^m(u) = u``) it is exactly the Bézier surface with net
``P_ij = (x0 + (i/m) Δx, y0 + (j/n) Δy, b_ij)``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core import limits
from ..core.basis import bernstein, derivative_net
from ..core.bspline import BSplineSurface
from ..core.errors import InvalidInput
from ..core.surface import Conversion, Domain, Surface, identity_map
from ..core.validate import as_float_array, frozen

__all__ = ["FunctionSurface", "bernstein_derivatives", "EXAMPLES"]


def bernstein_derivatives(coefficients: np.ndarray, t: np.ndarray, nder: int) -> np.ndarray:
    """Derivatives of the Bernstein sum ``Σ c_i B_i^m(t)`` (math-spec §1.2, one direction).

    Args:
        coefficients: (m+1, ...) Bernstein coefficients along axis 0 (any trailing shape).
        t: (k,) parameters.
        nder: highest derivative order.

    Returns:
        (k, nder+1, ...) array; order d uses ``m!/(m-d)! Σ Δ^d c_i B_i^{m-d}(t)`` and is 0 for d > m.
    """
    c = np.asarray(coefficients, dtype=np.float64)
    t = np.asarray(t, dtype=np.float64).ravel()
    m = c.shape[0] - 1
    out = np.zeros((t.size, nder + 1) + c.shape[1:])
    for d in range(min(nder, m) + 1):
        out[:, d] = np.tensordot(bernstein(m - d, t), derivative_net(c, d), axes=(1, 0))
    return out


def _range(value: Any, name: str) -> np.ndarray:
    arr = as_float_array(value, (name,), ndim=1)
    if arr.size != 2:
        raise InvalidInput(f"{name} must be [low, high], got {arr.size} values", code="bad_shape", field=(name,))
    if np.any(np.abs(arr) > limits.MAX_COORDINATE):
        raise InvalidInput(
            f"{name} values must be <= {limits.MAX_COORDINATE:g} in magnitude",
            code="coordinate_too_large",
            field=(name,),
        )
    if not arr[1] > arr[0]:
        raise InvalidInput(
            f"{name} must be increasing: [{arr[0]:.17g}, {arr[1]:.17g}] is empty", code="empty_range", field=(name, 1)
        )
    return arr


@dataclass(frozen=True, eq=False)
class FunctionSurface(Surface):
    """The graph of a bivariate Bernstein polynomial over ``x_range`` x ``y_range``.

    Attributes:
        coefficients: (m+1, n+1) Bernstein coefficients b_ij, 1 <= m, n <= 25.
        x_range: (2,) [x0, x1] with x0 < x1.
        y_range: (2,) [y0, y1] with y0 < y1.
    """

    kind = "function"

    coefficients: np.ndarray
    x_range: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0]))
    y_range: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0]))
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        b = as_float_array(self.coefficients, ("coefficients",), ndim=2)
        m, n = b.shape[0] - 1, b.shape[1] - 1
        for name, d in (("x", m), ("y", n)):
            if not 1 <= d <= limits.MAX_DEGREE:
                raise InvalidInput(
                    f"degree along {name} is {d} (coefficients - 1); it must be between 1 and {limits.MAX_DEGREE}",
                    code="degree_out_of_range",
                    field=("coefficients",),
                )
        big = np.abs(b) > limits.MAX_COORDINATE
        if big.any():
            i = int(np.argwhere(big)[0][0])
            raise InvalidInput(
                f"coefficients must be <= {limits.MAX_COORDINATE:g} in magnitude",
                code="coordinate_too_large",
                field=("coefficients", i),
            )
        object.__setattr__(self, "coefficients", frozen(b))
        object.__setattr__(self, "x_range", frozen(_range(self.x_range, "x_range")))
        object.__setattr__(self, "y_range", frozen(_range(self.y_range, "y_range")))

    def to_spec(self) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "coefficients": self.coefficients.tolist(),
            "x_range": self.x_range.tolist(),
            "y_range": self.y_range.tolist(),
        }

    @property
    def degrees(self) -> tuple[int, int]:
        return self.coefficients.shape[0] - 1, self.coefficients.shape[1] - 1

    def domain(self) -> Domain:
        return (0.0, 1.0), (0.0, 1.0)

    def derivatives(self, u: np.ndarray, v: np.ndarray, nder: int) -> np.ndarray:
        """Native: the Bernstein sum for z (difference coefficients for derivatives), affine x and y."""
        u = np.asarray(u, dtype=np.float64).ravel()
        v = np.asarray(v, dtype=np.float64).ravel()
        (x0, x1), (y0, y1) = self.x_range, self.y_range
        out = np.zeros((u.size, nder + 1, nder + 1, 3))
        # z: contract along u first (per sample), then along v
        du = bernstein_derivatives(self.coefficients, u, nder)  # (k, nder+1, n+1)
        n = self.degrees[1]
        for a in range(nder + 1):
            for b in range(min(nder - a, n) + 1):
                diff = derivative_net(du[:, a].T, b).T  # (k, n-b+1)
                out[:, a, b, 2] = np.einsum("kj,kj->k", diff, bernstein(n - b, v))
        out[:, 0, 0, 0] = x0 + u * (x1 - x0)
        out[:, 0, 0, 1] = y0 + v * (y1 - y0)
        if nder >= 1:
            out[:, 1, 0, 0] = x1 - x0
            out[:, 0, 1, 1] = y1 - y0
        return out

    def bezier_net(self) -> np.ndarray:
        """(m+1, n+1, 3) net ``P_ij = (x0 + (i/m) Δx, y0 + (j/n) Δy, b_ij)`` (linear precision)."""
        m, n = self.degrees
        (x0, x1), (y0, y1) = self.x_range, self.y_range
        xs = x0 + np.arange(m + 1) / m * (x1 - x0)
        ys = y0 + np.arange(n + 1) / n * (y1 - y0)
        xx, yy = np.meshgrid(xs, ys, indexing="ij")
        return np.stack([xx, yy, self.coefficients], axis=-1)

    def to_bspline(self) -> Conversion:
        if "conversion" not in self._cache:
            m, n = self.degrees
            ends = np.array([0.0, 1.0])
            patch = BSplineSurface(m, n, ends, np.array([m + 1] * 2), ends, np.array([n + 1] * 2), self.bezier_net())
            self._cache["conversion"] = Conversion(
                (patch,), True, 0.0, identity_map, "function_bezier_net (linear precision, math-spec 1.6)"
            )
        return self._cache["conversion"]  # type: ignore[no-any-return]

    def closed_form(self, points: np.ndarray, u: np.ndarray, v: np.ndarray) -> list[tuple[str, np.ndarray]]:
        """``affine_xy``: the points' x, y are the affine images x0 + u Δx, y0 + v Δy of the parameters."""
        (x0, x1), (y0, y1) = self.x_range, self.y_range
        ex = points[:, 0] - (x0 + np.asarray(u) * (x1 - x0))
        ey = points[:, 1] - (y0 + np.asarray(v) * (y1 - y0))
        return [("affine_xy", np.hypot(ex, ey))]


def _bicubic_function() -> dict[str, Any]:
    """A bicubic height field over [-1, 1] x [0, 2]: a saddle-like bump with an asymmetric ridge."""
    b = [
        [0.0, 0.3, 0.1, -0.2],
        [0.4, 1.2, 0.9, 0.1],
        [-0.1, 0.8, 1.5, 0.6],
        [0.2, -0.3, 0.5, 1.0],
    ]
    return {"kind": "function", "coefficients": b, "x_range": [-1.0, 1.0], "y_range": [0.0, 2.0]}


#: name -> (one-line description, builder)
EXAMPLES: dict[str, tuple[str, Callable[[], dict[str, Any]]]] = {
    "function_bicubic": ("bicubic function surface z = f(x, y) over [-1, 1] x [0, 2] (Ch.9 §2(4))", _bicubic_function),
}
