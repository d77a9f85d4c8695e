"""Area and volume of trimmed faces and models, natively: Green's theorem on the loops, Gauss on the spans.

For a face with surface S over its trimmed region R (outer loop counterclockwise, holes clockwise),
and any integrand f(u, v), Green's theorem gives::

    ∫∫_R f du dv = ∮_∂R F dv,        F(u, v) = ∫_{u0}^{u} f(s, v) ds

(u0 the domain's start). The inner integral F is Gauss-Legendre on the surface's u spans (its knots,
so that every piece is smooth); the outer one runs along every loop curve, split at the curve's knots
and bisected adaptively (Gauss 7 against Kronrod 15) until the pieces agree within ``RTOL`` of the
face's size — which also resolves the kinks of F across the surface's v knots.

With f = |S_u x S_v| that is the face's area; with f = (S - c)·(S_u x S_v) (the sign flipped for a
reversed face), the sum over the faces of a closed, outward-oriented shell is three times the enclosed
volume (the divergence theorem; ``c`` any fixed point, taken at the model's centre for conditioning).
Placements are rigid motions: they change neither figure.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .curves import BSplineCurve
from .model import Face, Loop, Model, _domain_loop
from .surface import Surface

__all__ = ["FaceFigures", "ModelFigures", "face_figures", "model_figures", "RTOL"]

#: relative accuracy asked of the outer (loop) integrals, of the face's area scale.
RTOL = 1e-11
#: Gauss-Legendre points per piece of a u span (inner); the loop pieces take Gauss-Kronrod 7-15 (outer).
_INNER = 12
#: bisection depth of a loop piece, and pieces refined at once (bounds memory).
_MAX_DEPTH = 40
_BATCH = 256
#: u spans of a surface without knots of its own (its parameters smooth on the whole domain).
_SMOOTH_SPANS = 8
#: each u span is cut into this many pieces for the inner Gauss rule (a rational hemisphere patch on one
#: span: 7e-7 relative error with one piece, 1e-15 with two).
_SPAN_PIECES = 2

_GI, _WI = np.polynomial.legendre.leggauss(_INNER)
# Gauss-Kronrod 7-15 (the QUADPACK constants): Kronrod nodes and weights, and the Gauss weights on the
# same nodes (zero on the Kronrod-only ones)
_XK_HALF = np.array(
    [0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
     0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
     0.207784955007898467600689403773245, 0.0]
)
_WK_HALF = np.array(
    [0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
     0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
     0.204432940075298892414161999234649, 0.209482141084727828012999174891714]
)
_WG_HALF = np.array(
    [0.0, 0.129484966168869693270611432679082, 0.0, 0.279705391489276667901467771423780, 0.0,
     0.381830050505118944950369775488975, 0.0, 0.417959183673469387755102040816327]
)
_XK = np.concatenate([-_XK_HALF[:-1], _XK_HALF[::-1]])
_WK = np.concatenate([_WK_HALF[:-1], _WK_HALF[::-1]])
_WG = np.concatenate([_WG_HALF[:-1], _WG_HALF[::-1]])


@dataclass(frozen=True)
class FaceFigures:
    """A face's area and its volume term ``(1/3) ∫∫ (S - c)·N dA`` (signed by the face's orientation)."""

    area: float
    volume_term: float


@dataclass(frozen=True)
class ModelFigures:
    """Native figures of a model.

    Attributes:
        faces: per (body, face) in ``Model.faces()`` order.
        body_areas: per body, the sum of its faces' areas.
        body_volumes: per body, the enclosed volume for ``solid`` bodies (> 0 when the faces are oriented
            outward), None for the other kinds.
    """

    faces: tuple[FaceFigures, ...]
    body_areas: tuple[float, ...]
    body_volumes: tuple[float | None, ...]

    @property
    def area(self) -> float:
        return float(sum(self.body_areas))

    @property
    def volume(self) -> float:
        return float(sum(v for v in self.body_volumes if v is not None))


def _u_breaks(surface: Surface) -> np.ndarray:
    b = _knot_breaks(surface)
    t = np.linspace(0.0, 1.0, _SPAN_PIECES + 1)[:-1]
    return np.append((b[:-1, None] + (b[1:] - b[:-1])[:, None] * t[None, :]).ravel(), b[-1])


def _knot_breaks(surface: Surface) -> np.ndarray:
    (u0, u1), _ = surface.domain()
    knots = getattr(surface, "u_knots", None)
    if knots is not None:
        k = np.asarray(knots, dtype=float)
        return np.unique(np.clip(k, u0, u1))
    conv = surface.to_bspline()
    if len(conv.patches) == 1 and conv.scales is None and conv.jacobian is None and conv.inverse_jacobian is None:
        p = conv.patches[0]
        (pu0, pu1), _ = p.domain()
        if np.isclose(pu0, u0) and np.isclose(pu1, u1):
            return np.unique(np.clip(np.asarray(p.u_knots, dtype=float), u0, u1))
    return np.linspace(u0, u1, _SMOOTH_SPANS + 1)


def _integrands(surface: Surface, u: np.ndarray, v: np.ndarray, center: np.ndarray, sign: float) -> np.ndarray:
    """(k, 2): |S_u x S_v| and sign·(S - c)·(S_u x S_v) / 3."""
    d = surface.derivatives(u, v, 1)
    n = np.cross(d[:, 1, 0], d[:, 0, 1])
    out = np.empty((u.size, 2))
    out[:, 0] = np.linalg.norm(n, axis=-1)
    out[:, 1] = sign * np.einsum("ij,ij->i", d[:, 0, 0] - center, n) / 3.0
    return out


def _inner(
    surface: Surface, breaks: np.ndarray, u: np.ndarray, v: np.ndarray, center: np.ndarray, sign: float
) -> np.ndarray:
    """F(u, v) = ∫_{u0}^{u} f(s, v) ds for each (u, v): (k, 2)."""
    lo = breaks[:-1][None, :]
    hi = np.minimum(breaks[1:][None, :], u[:, None])
    length = np.maximum(hi - lo, 0.0)  # (k, spans)
    live = length > 0
    ki, si = np.nonzero(live)
    if ki.size == 0:
        return np.zeros((u.size, 2))
    a, h = lo[0, si], length[ki, si]
    s = a[:, None] + 0.5 * h[:, None] * (_GI[None, :] + 1.0)  # (m, g)
    vals = _integrands(surface, s.ravel(), np.repeat(v[ki], _INNER), center, sign).reshape(ki.size, _INNER, 2)
    piece = 0.5 * h[:, None] * np.einsum("g,mgc->mc", _WI, vals)
    out = np.zeros((u.size, 2))
    np.add.at(out, ki, piece)
    return out


def _rule(
    curve: BSplineCurve,
    a: np.ndarray,
    b: np.ndarray,
    surface: Surface,
    breaks: np.ndarray,
    center: np.ndarray,
    sign: float,
) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Kronrod 7-15 on each [a, b] of ``curve``: ∫ F(c(t)) v'(t) dt by Kronrod and by Gauss, (k, 2)
    each, ``_BATCH`` pieces at a time."""
    if a.size > _BATCH:
        parts = [
            _rule(curve, a[i : i + _BATCH], b[i : i + _BATCH], surface, breaks, center, sign)
            for i in range(0, a.size, _BATCH)
        ]
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    half = 0.5 * (b - a)
    t = (0.5 * (a + b))[:, None] + half[:, None] * _XK[None, :]
    d = curve.derivatives(t.ravel(), 1)
    uv, dv = d[:, 0, :2], d[:, 1, 1]
    F = _inner(surface, breaks, uv[:, 0], uv[:, 1], center, sign)
    g = (F * dv[:, None]).reshape(a.size, _XK.size, 2)
    return half[:, None] * np.einsum("g,kgc->kc", _WK, g), half[:, None] * np.einsum("g,kgc->kc", _WG, g)


def _loop_integral(
    loop: Loop, surface: Surface, breaks: np.ndarray, center: np.ndarray, sign: float, tol: np.ndarray
) -> np.ndarray:
    """∮ F dv along the loop: each curve from its knot spans, pieces bisected until Gauss 7 and Kronrod 15
    agree within their share of ``tol``."""
    total = np.zeros(2)
    for curve in loop.curves:
        k = np.asarray(curve.knots, dtype=float)
        a, b = k[:-1].copy(), k[1:].copy()
        depth = 0
        while a.size:
            fine, coarse = _rule(curve, a, b, surface, breaks, center, sign)
            share = (b - a) / (k[-1] - k[0])
            ok = np.all(np.abs(fine - coarse) <= tol[None, :] * share[:, None], axis=1) | (depth >= _MAX_DEPTH)
            total += fine[ok].sum(axis=0)
            m = 0.5 * (a + b)
            bad = ~ok
            a, b = np.concatenate([a[bad], m[bad]]), np.concatenate([m[bad], b[bad]])
            depth += 1
    return total


def face_figures(face: Face, center: np.ndarray | None = None, scale: float | None = None) -> FaceFigures:
    """The area of a trimmed face and its signed volume term (see the module's docstring).

    Args:
        face: the face (its loops oriented as ``Face`` holds them).
        center: the reference point ``c`` of the volume term (default the origin).
        scale: a length scale for the accuracy (default the surface's control-point extent).
    """
    surface = face.surface
    c = np.zeros(3) if center is None else np.asarray(center, dtype=float)
    if scale is None:
        pts = surface.to_bspline().patches[0].poles.reshape(-1, 3)
        scale = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))) or 1.0
    breaks = _u_breaks(surface)
    sign = -1.0 if face.reversed else 1.0
    tol = RTOL * np.array([scale**2, scale**3])
    loops = [face.outer if face.outer is not None else _domain_loop(surface), *face.holes]
    total = np.zeros(2)
    for loop in loops:
        total += _loop_integral(loop, surface, breaks, c, sign, tol)
    return FaceFigures(float(total[0]), float(total[1]))


def model_figures(model: Model) -> ModelFigures:
    """Per-face and per-body area, and the volume of each solid body (native; compare with OCCT's
    ``BRepGProp`` in the model cross-check)."""
    lo, hi = model.bounds()
    center = 0.5 * (lo + hi)
    size = float(np.linalg.norm(hi - lo)) or 1.0
    faces: list[FaceFigures] = []
    areas: list[float] = []
    volumes: list[float | None] = []
    for body in model.bodies:
        figs = [face_figures(f, center, size) for f in body.faces]
        faces.extend(figs)
        areas.append(float(sum(f.area for f in figs)))
        volumes.append(float(sum(f.volume_term for f in figs)) if body.kind == "solid" else None)
    return ModelFigures(tuple(faces), tuple(areas), tuple(volumes))
