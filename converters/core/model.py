"""Models: bodies of faces, each face a surface bounded by loops of 2-D curves in its own parameters.

A ``Model`` is what ``/v1/import`` answers and what ``/v1/export`` takes in place of one surface
(design.md, "Models"). Its values are pure numpy and validated at construction:

- a loop is a closed chain of 2-D curves (each curve's end the next one's start, within
  ``LOOP_CLOSURE`` x the face's parameter extent): ``loop_not_closed`` names the gap;
- a loop lies in its surface's domain (within the same tolerance): ``loop_outside_domain``;
- no two loops of a face cross, and no loop crosses itself: ``loops_cross``;
- every hole lies inside the outer loop: ``hole_outside_outer``;
- the outer loop runs counterclockwise and holes clockwise (u to the right, v up): a loop given the
  other way is reversed, not refused (``Face.outer`` / ``Face.holes`` hold the oriented loops).

Whether a ``solid`` body closes is a question for the kernel (sewing): ``converters.occt`` answers it.
The loops are checked on polylines sampled from the curves (``LOOP_SAMPLES`` per span and degree), which
is exact for the closure and the domain (end points and the control polygon's hull) and a dense test
for the crossings.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from . import _kernels
from .curves import BSplineCurve
from .errors import InvalidInput
from .surface import Conversion, Surface, identity_map

__all__ = [
    "Loop", "Face", "Body", "Model", "affine_patch_map", "BODY_KINDS", "LOOP_CLOSURE", "loop_polyline", "signed_area",
]  # fmt: skip

#: a loop's curves must meet within this x the face's parameter extent (the domain's diagonal).
LOOP_CLOSURE = 1e-7
#: polyline samples per curve span and degree for the crossing and containment tests.
LOOP_SAMPLES = 4
#: the crossing test compares chunks of this many segments whose bounding boxes meet ...
_CHUNK = 32
BODY_KINDS = ("solid", "shell", "faces")


def _uv(curve: BSplineCurve, t: np.ndarray) -> np.ndarray:
    return curve.derivatives(t, 0)[:, 0, :2]


@dataclass(frozen=True, eq=False)
class Loop:
    """A closed chain of 2-D curves in a face surface's (u, v) parameters.

    Attributes:
        curves: the chain, each a ``BSplineCurve`` whose poles are (u, v, 0).
    """

    curves: tuple[BSplineCurve, ...]

    def __post_init__(self) -> None:
        if not self.curves:
            raise InvalidInput("a loop needs at least one curve", code="empty_loop", field=("curves",))
        for i, c in enumerate(self.curves):
            if not isinstance(c, BSplineCurve):
                raise InvalidInput("a loop's curves must be curves", code="bad_type", field=("curves", i))
            if np.any(c.poles[:, 2] != 0.0):
                raise InvalidInput(
                    "a loop's curves are 2-D, in the surface's (u, v)", code="bad_shape", field=("curves", i, "poles")
                )
        object.__setattr__(self, "curves", tuple(self.curves))

    def ends(self) -> list[tuple[np.ndarray, np.ndarray]]:
        """(start, end) (u, v) of each curve."""
        out = []
        for c in self.curves:
            f, p = c.flat, c.degree
            if f[0] == f[p] and f[-1] == f[-p - 1]:  # clamped: the ends are the end poles
                out.append((c.poles[0, :2].copy(), c.poles[-1, :2].copy()))
                continue
            a, b = c.domain()
            pts = _uv(c, np.array([a, b]))
            out.append((pts[0], pts[1]))
        return out

    def reversed(self) -> Loop:
        return Loop(tuple(_reverse(c) for c in reversed(self.curves)))

    def to_spec(self) -> dict[str, Any]:
        """``{curves: [bspline_curve with 2-D poles [u, v]]}``."""
        curves = []
        for c in self.curves:
            spec = c.to_spec()
            spec["poles"] = [p[:2] for p in spec["poles"]]
            curves.append(spec)
        return {"curves": curves}


def _reverse(c: BSplineCurve) -> BSplineCurve:
    """The same curve run backwards over the same domain (t -> a + b - t)."""
    a, b = c.domain()
    knots = (a + b) - c.knots[::-1]
    w = None if c.weights is None else c.weights[::-1]
    return BSplineCurve(c.degree, knots, c.mults[::-1], c.poles[::-1], w)


def loop_polyline(loop: Loop) -> np.ndarray:
    """(k, 2) closed polyline through the loop (first point not repeated), sampled per span and degree."""
    pts: list[np.ndarray] = []
    for c in loop.curves:
        spans = max(1, c.knots.size - 1)
        n = max(2, LOOP_SAMPLES * spans * c.degree)
        per = n // spans
        k = np.asarray(c.knots, dtype=float)
        frac = np.arange(per) / per
        edges = (k[:-1, None] + (k[1:] - k[:-1])[:, None] * frac[None, :]).ravel() if k.size > 1 else k
        pts.append(_uv(c, edges))
    return np.concatenate(pts)


def signed_area(poly: np.ndarray) -> float:
    """The shoelace area of a closed polyline: > 0 counterclockwise."""
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _segments_cross(p: np.ndarray, q: np.ndarray, same: bool) -> tuple[int, int] | None:
    """The first pair of segments of closed polylines ``p`` and ``q`` that cross or touch (within one
    polyline, neighbouring segments share their end and are not compared).

    Compiled (``_kernels.segments_cross``): the segments are taken in chunks of ``_CHUNK``, and only chunks
    whose bounding boxes meet are compared segment by segment, so the cost grows with the length of the
    loops, not its square.
    """
    i, j = _kernels.segments_cross(_kernels.c64(p), _kernels.c64(q), same, _CHUNK)
    return None if i < 0 else (int(i), int(j))


def _inside(point: np.ndarray, poly: np.ndarray) -> bool:
    """Even-odd rule."""
    x, y = float(point[0]), float(point[1])
    xs, ys = poly[:, 0], poly[:, 1]
    xn, yn = np.roll(xs, -1), np.roll(ys, -1)
    cond = (ys > y) != (yn > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xcross = xs + (y - ys) * (xn - xs) / (yn - ys)
    return bool(np.count_nonzero(cond & (x < xcross)) % 2)


def _domain_loop(surface: Surface) -> Loop:
    (u0, u1), (v0, v1) = surface.domain()
    corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1), (u0, v0)]
    return Loop(
        tuple(
            BSplineCurve.bezier([[a[0], a[1], 0.0], [b[0], b[1], 0.0]])
            for a, b in zip(corners[:-1], corners[1:], strict=True)
        )
    )


@dataclass(frozen=True, eq=False)
class Face:
    """One trimmed face.

    Attributes:
        surface: the face's surface, of any kind with a tensor (u, v) domain.
        outer: the outer loop, counterclockwise (None: the surface's whole domain).
        holes: inner loops, clockwise.
        reversed: the face's normal is -(S_u x S_v).
        name, color: optional metadata (color: (3,) in 0..1).
    """

    surface: Surface
    outer: Loop | None = None
    holes: tuple[Loop, ...] = ()
    reversed: bool = False
    name: str | None = None
    color: tuple[float, float, float] | None = None
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        if not isinstance(self.surface, Surface):
            raise InvalidInput("a face needs a surface", code="bad_type", field=("surface",))
        if not self.surface.tensor_domain:
            raise InvalidInput(
                f"a face's surface needs a rectangular (u, v) domain; {self.surface.kind} has none",
                code="unsupported_face_surface",
                field=("surface", "kind"),
            )
        (u0, u1), (v0, v1) = self.surface.domain()
        extent = float(np.hypot(u1 - u0, v1 - v0))
        tol = LOOP_CLOSURE * extent
        polys: list[tuple[tuple[str | int, ...], np.ndarray]] = []
        oriented_holes = []
        outer = self.outer
        todo: list[tuple[tuple[str | int, ...], Loop | None, bool]] = [(("outer",), outer, True)]
        todo += [(("holes", i), h, False) for i, h in enumerate(self.holes)]
        for where, loop, want_ccw in todo:
            if loop is None:
                continue
            _check_closed(loop, tol, where)
            poly = loop_polyline(loop)
            lo = np.array([u0, v0]) - tol
            hi = np.array([u1, v1]) + tol
            out_of = np.flatnonzero(np.any((poly < lo) | (poly > hi), axis=1))
            if out_of.size:
                k = int(out_of[0])
                raise InvalidInput(
                    f"the loop leaves the surface's domain [{u0:g}, {u1:g}] x [{v0:g}, {v1:g}] at (u, v) = "
                    f"({poly[k, 0]:.6g}, {poly[k, 1]:.6g})",
                    code="loop_outside_domain",
                    field=where,
                )
            ccw = signed_area(poly) > 0
            if ccw != want_ccw:
                loop = loop.reversed()
                poly = poly[::-1]
            if where[0] == "outer":
                outer = loop
            else:
                oriented_holes.append(loop)
            crossing = _segments_cross(poly, poly, same=True)
            if crossing is not None:
                raise InvalidInput("the loop crosses itself", code="loops_cross", field=where)
            polys.append((where, poly))
        for i in range(len(polys)):
            for j in range(i + 1, len(polys)):
                if _segments_cross(polys[i][1], polys[j][1], same=False) is not None:
                    raise InvalidInput(
                        f"loops {'.'.join(map(str, polys[i][0]))} and {'.'.join(map(str, polys[j][0]))} cross",
                        code="loops_cross",
                        field=polys[j][0],
                    )
        outer_poly = polys[0][1] if outer is not None else loop_polyline(_domain_loop(self.surface))
        for hole_where, poly in polys:
            if hole_where[0] != "holes":
                continue
            where = hole_where
            if not _inside(poly[0], outer_poly):
                raise InvalidInput(
                    f"hole {where[1]} lies outside the outer loop", code="hole_outside_outer", field=where
                )
            for other_where, other in polys:
                if other_where[0] == "holes" and other_where != where and _inside(poly[0], other):
                    raise InvalidInput(
                        f"hole {where[1]} lies inside hole {other_where[1]}", code="hole_inside_hole", field=where
                    )
        if self.color is not None:
            object.__setattr__(self, "color", _color(self.color, ("color",)))
        object.__setattr__(self, "outer", outer)
        object.__setattr__(self, "holes", tuple(oriented_holes))
        object.__setattr__(self, "reversed", bool(self.reversed))

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {"surface": self.surface.to_spec()}
        if self.reversed:
            out["reversed"] = True
        if self.outer is not None:
            out["outer"] = self.outer.to_spec()
        if self.holes:
            out["holes"] = [h.to_spec() for h in self.holes]
        if self.name is not None:
            out["name"] = self.name
        if self.color is not None:
            out["color"] = list(self.color)
        return out


def _check_closed(loop: Loop, tol: float, where: tuple[str | int, ...]) -> None:
    ends = loop.ends()
    for k, (_, end) in enumerate(ends):
        start = ends[(k + 1) % len(ends)][0]
        gap = float(np.linalg.norm(end - start))
        if gap > tol:
            nxt = (k + 1) % len(ends)
            raise InvalidInput(
                f"the loop does not close: curve {k} ends at ({end[0]:.9g}, {end[1]:.9g}), curve {nxt} starts at "
                f"({start[0]:.9g}, {start[1]:.9g}); gap {gap:.3g} (allowed {tol:.3g})",
                code="loop_not_closed",
                field=(*where, "curves", k),
            )


def _color(value: Sequence[float], where: tuple[str | int, ...]) -> tuple[float, float, float]:
    c = np.asarray(value, dtype=np.float64)
    if c.shape != (3,) or not np.all(np.isfinite(c)) or np.any((c < 0) | (c > 1)):
        raise InvalidInput("a color is [r, g, b] with each in 0..1", code="bad_color", field=where)
    return (float(c[0]), float(c[1]), float(c[2]))


@dataclass(frozen=True, eq=False)
class Body:
    """A solid, a shell or loose faces, with its faces, name, color and placement.

    Attributes:
        kind: ``solid`` (the faces must close), ``shell`` (sewn, may be open) or ``faces``.
        faces: the faces.
        name, color: optional metadata.
        placement: (4, 4) row-major rigid placement of the body, or None (identity).
    """

    kind: str
    faces: tuple[Face, ...]
    name: str | None = None
    color: tuple[float, float, float] | None = None
    placement: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.kind not in BODY_KINDS:
            raise InvalidInput(
                f"body kind must be one of {', '.join(BODY_KINDS)}", code="unknown_body_kind", field=("kind",)
            )
        if not self.faces:
            raise InvalidInput("a body needs at least one face", code="empty_body", field=("faces",))
        if self.color is not None:
            object.__setattr__(self, "color", _color(self.color, ("color",)))
        if self.placement is not None:
            m = np.asarray(self.placement, dtype=np.float64)
            if m.shape != (4, 4) or not np.all(np.isfinite(m)):
                raise InvalidInput("placement is a 4 x 4 matrix", code="bad_shape", field=("placement",))
            r = m[:3, :3]
            if not np.allclose(r @ r.T, np.eye(3), atol=1e-9) or not np.allclose(m[3], [0, 0, 0, 1], atol=1e-12):
                raise InvalidInput(
                    "placement must be a rigid motion: an orthonormal rotation, a translation, last row [0, 0, 0, 1]",
                    code="placement_not_rigid",
                    field=("placement",),
                )
            m.setflags(write=False)
            object.__setattr__(self, "placement", m)
        object.__setattr__(self, "faces", tuple(self.faces))

    def to_spec(self) -> dict[str, Any]:
        out: dict[str, Any] = {"kind": self.kind, "faces": [f.to_spec() for f in self.faces]}
        if self.name is not None:
            out["name"] = self.name
        if self.color is not None:
            out["color"] = list(self.color)
        if self.placement is not None:
            out["placement"] = self.placement.tolist()
        return out


@dataclass(frozen=True, eq=False)
class Model:
    """A part or an assembly: bodies of faces.

    Attributes:
        bodies: the bodies.
        name: the root product's name.
        tolerance: the sewing tolerance of shells and solids in model units, or None (1e-6 x the model's
            size); an imported file's own (its largest edge or vertex tolerance) rebuilds its solids.
    """

    bodies: tuple[Body, ...]
    name: str | None = None
    tolerance: float | None = None

    def __post_init__(self) -> None:
        if not self.bodies:
            raise InvalidInput("a model needs at least one body", code="empty_model", field=("bodies",))
        if self.tolerance is not None and not (math.isfinite(self.tolerance) and self.tolerance > 0):
            raise InvalidInput("tolerance must be a positive finite number", code="bad_tolerance", field=("tolerance",))
        object.__setattr__(self, "bodies", tuple(self.bodies))

    def to_spec(self) -> dict[str, Any]:
        """The model's JSON object (design.md, "Models")."""
        out: dict[str, Any] = {"bodies": [b.to_spec() for b in self.bodies]}
        if self.name is not None:
            out["name"] = self.name
        if self.tolerance is not None:
            out["tolerance"] = self.tolerance
        return out

    def faces(self) -> list[tuple[int, int, Face]]:
        """(body index, face index, face) of every face."""
        return [(b, f, face) for b, body in enumerate(self.bodies) for f, face in enumerate(body.faces)]

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lo, hi) corners of the bounding box of every face surface's control points."""
        lo = np.full(3, np.inf)
        hi = np.full(3, -np.inf)
        for _, _, face in self.faces():
            for p in face.surface.to_bspline().patches:
                pts = p.poles.reshape(-1, 3)
                lo, hi = np.minimum(lo, pts.min(axis=0)), np.maximum(hi, pts.max(axis=0))
        return lo, hi

    def size(self) -> float:
        """The bounding-box diagonal of every face surface's control points."""
        lo, hi = self.bounds()
        return float(np.linalg.norm(hi - lo))


#: the affine test of a face's conversion map: a grid of AFFINE_GRID x AFFINE_GRID construction parameters,
#: residual within AFFINE_RTOL x the patch's parameter diagonal (the OCCT builder and the mesher use this one rule).
AFFINE_GRID = 5
AFFINE_RTOL = 1e-12


def affine_patch_map(
    face: Face, conv: Conversion, where: tuple[str | int, ...] = ()
) -> tuple[np.ndarray, np.ndarray]:
    """(A, b) with patch (s, t) = A (u, v) + b on the construction's domain, checked on a grid.

    Raises:
        InvalidInput: ``loops_need_affine_map`` when the conversion's map is not affine (or leaves patch 0).
    """
    if conv.param_map is identity_map:
        return np.eye(2), np.zeros(2)
    (u0, u1), (v0, v1) = face.surface.domain()
    uu, vv = np.meshgrid(np.linspace(u0, u1, AFFINE_GRID), np.linspace(v0, v1, AFFINE_GRID), indexing="ij")
    u, v = uu.ravel(), vv.ravel()
    idx, s, t = (np.asarray(a, dtype=np.float64).ravel() for a in conv.param_map(u, v))
    (s0, s1), (t0, t1) = conv.patches[0].domain()
    scale = max(float(np.hypot(s1 - s0, t1 - t0)), 1e-300)
    design = np.stack([u, v, np.ones_like(u)], axis=1)
    coef, *_ = np.linalg.lstsq(design, np.stack([s, t], axis=1), rcond=None)
    residual = float(np.abs(design @ coef - np.stack([s, t], axis=1)).max())
    if np.any(idx != 0) or residual > AFFINE_RTOL * scale:
        raise InvalidInput(
            f"the loops are in the {face.surface.kind} construction's parameters, but its conversion "
            f"({conv.method}) maps them onto its patch non-affinely (deviation {residual:.3g}): give the face "
            "a bspline surface with loops in its own parameters",
            code="loops_need_affine_map",
            field=(*where, "surface"),
        )
    a = coef[:2].T
    b = coef[2]
    if abs(float(np.linalg.det(a))) <= 1e-300:
        raise InvalidInput("the conversion's map is singular", code="loops_need_affine_map", field=(*where, "surface"))
    return a, b
