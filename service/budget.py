"""Cost budgets: the work a valid request would cost, estimated before the work, refused over the limits.

Every request is valid geometry by the time it gets here; some would still take the kernel minutes (a
mesh of millions of triangles, a cross-check on a quarter of a million samples, the JSON of ten million
floats). Each estimate counts what the job will do, from the converted patches and the request's own
numbers, and a request over a ``Settings`` budget answers 422 ``too_expensive`` (or ``triangle_budget``)
naming the field that drives the cost, in milliseconds instead of a 504 after the deadline.

Units: *evaluation work* counts basis-function products (points x (p+1)(q+1) x derivative terms);
*check points* count parameter samples OCCT evaluates; *check work* counts the cross-check's basis products
(OCCT's and the native evaluator's, see ``check_work``); *mesh sub-cell poles* count the Bezier coefficients
the native mesher's chord bounds hold at once (``native_mesh_volume``); *poles* count control points of the
result; *T-mesh vertices* count the anchors a T-spline skinning builds (``tspline_skinning_vertices``).

Every constant below that turns a count into time or bytes was measured on the reference machine (2 cores,
shared, December 2026); the figures are in the comments next to each constant.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.surface import Surface

from .settings import Settings

__all__ = [
    "check_spec",
    "tspline_skinning_vertices",
    "check_work",
    "native_mesh_volume",
    "check_native_mesh",
    "eval_terms",
    "answer_values",
    "CURVATURE_VALUES",
    "check_evaluate",
    "check_samples",
    "check_poles",
    "check_operation",
    "estimate_triangles",
    "check_mesh",
]


#: the triangle estimate is multiplied by this before it is compared with the budget.
TRIANGLE_MARGIN = 1.5
#: in relative mode the deflection is estimated as this x the relative value x the model size ...
RELATIVE_DEFLECTION_SCALE = 0.25
#: ... and each triangle as this many times dearer (measured: 95k triangles in 26 s relative, 35k in 0.9 s
#: absolute, on the same skinned surface).
RELATIVE_MESH_COST = 20.0


#: T-spline skinning: seconds per T-mesh vertex of the whole construction and conversion, measured 1.2-6 ms
#: (1,616 vertices in 2.0 s, 3,232 in 15 s, 6,416 in 40 s, 52,104 in 119 s: the fairness solve of each
#: section and the T-mesh's ray rule both grow with the vertices; the machine was loaded, factor 2-3 noise).
#: ``max_tspline_skinning_vertices`` (2,000) keeps a request to a few seconds.
TSPLINE_SKINNING_SECONDS_PER_VERTEX = 4e-3
#: the approximate mode's sections keep at most this many interior knots (``tspline_skinning.MAX_APPROX_KNOTS``).
_APPROX_KNOTS = 200


def _get(obj: Any, name: str) -> Any:
    return obj.get(name) if isinstance(obj, Mapping) else getattr(obj, name, None)


def _interior_knots(curve: Any) -> int:
    """Distinct interior knots of a curve model (a ``bezier_curve`` has none); 0 when they cannot be read."""
    knots, vector = _get(curve, "knots"), _get(curve, "knot_vector")
    try:
        if isinstance(knots, Sequence) and len(knots) >= 2:
            return max(0, len(knots) - 2)
        if isinstance(vector, Sequence) and len(vector) >= 2:
            return max(0, int(np.unique(np.asarray(vector, dtype=np.float64)).size) - 2)
    except (TypeError, ValueError):
        return 0
    return 0


def tspline_skinning_vertices(spec: Any) -> int:
    """The T-mesh vertex count of a ``tspline_skinning`` spec, before it is built.

    Every section owns three vertical lines (its section line and two auxiliary ones), each with the four
    boundary values of t plus interior knots: the section line all n_k of its section's distinct interior
    knots, the auxiliary lines half each (``layout="split"``) or all of them (``"full"``, and every rational
    section). So a section adds ``2 n_k + 12`` (split) or ``3 n_k + 12`` vertices; in the approximate mode
    n_k is at most the simplified section's knot limit (200). Exact for the interpolate mode (the count the
    construction refuses beyond ``tspline.MAX_VERTICES``).
    """
    sections = _get(spec, "sections")
    if not isinstance(sections, Sequence):
        return 0
    full = _get(spec, "layout") == "full"
    approximate = _get(spec, "mode") == "approximate"
    total = 0
    for c in sections:
        n = _interior_knots(c)
        if approximate:
            n = min(n, _APPROX_KNOTS)
        rational = _get(c, "weights") is not None and not approximate
        total += (3 * n if full or rational else 2 * n) + 12
    return total


def check_spec(spec: Any, settings: Settings) -> None:
    """Refuse a surface whose construction alone is over budget (before building it).

    ``spec`` is the validated surface model (or its JSON object).

    Raises:
        InvalidInput: ``too_expensive`` naming ``surface.vertices`` (a T-mesh over ``max_tspline_vertices``)
            or ``surface.sections`` (a T-spline skinning whose T-mesh, ``tspline_skinning_vertices``, is over
            ``max_tspline_skinning_vertices``).
    """
    kind = _get(spec, "kind")
    vertices = _get(spec, "vertices")
    if kind == "tspline" and isinstance(vertices, list) and len(vertices) > settings.max_tspline_vertices:
        raise _too_expensive(
            f"the T-mesh has {len(vertices)} vertices, over the limit of {settings.max_tspline_vertices} for one "
            "request (its conversion grows with the vertex count)",
            ("surface", "vertices"),
        )
    if kind == "tspline_skinning":
        n = tspline_skinning_vertices(spec)
        if n > settings.max_tspline_skinning_vertices:
            raise _too_expensive(
                f"the skinning's T-mesh would have {n} vertices (3 lines per section, each with the section's "
                f"distinct interior knots: 2 x knots + 12 per section, 3 x with layout full), over the limit of "
                f"{settings.max_tspline_skinning_vertices} (about {TSPLINE_SKINNING_SECONDS_PER_VERTEX * 1e3:g} ms "
                f"of construction per vertex, so about {n * TSPLINE_SKINNING_SECONDS_PER_VERTEX:.0f} s); use "
                'fewer sections or sections with fewer knots, or mode "approximate"',
                ("surface", "sections"),
            )


def _too_expensive(message: str, field: Sequence[str | int], code: str = "too_expensive") -> InvalidInput:
    return InvalidInput(message, code=code, field=tuple(field))


def _patches(surface: Surface) -> tuple[BSplineSurface, ...]:
    return tuple(surface.to_bspline().patches)


def _basis_size(patches: Sequence[BSplineSurface]) -> int:
    return max((p.u_degree + 1) * (p.v_degree + 1) for p in patches)


def _poles(patches: Sequence[BSplineSurface]) -> int:
    return sum(int(p.poles.shape[0] * p.poles.shape[1]) for p in patches)


def eval_terms(derivatives: int, normals: bool) -> int:
    """Arrays of 3 values returned per point: points, du/dv, duu/duv/dvv, duuu/duuv/duvv/dvvv, normals."""
    return (
        1
        + (2 if derivatives >= 1 else 0)
        + (3 if derivatives >= 2 else 0)
        + (4 if derivatives >= 3 else 0)
        + (1 if normals else 0)
    )


#: numbers per point of the ``curvature`` object: gaussian, mean, k1, k2, dir1 (3), dir2 (3), status, reason.
CURVATURE_VALUES = 12


def answer_values(points: int, derivatives: int, normals: bool, curvature: bool, params: bool) -> int:
    """The numbers an evaluation answer holds: 3 per returned vector, the curvature object's, and the params
    (2 a point) when the answer carries them."""
    per_point = 3 * eval_terms(derivatives, normals) + (CURVATURE_VALUES if curvature else 0) + (2 if params else 0)
    return points * per_point


def check_evaluate(
    surface: Surface,
    points: int,
    derivatives: int,
    normals: bool,
    settings: Settings,
    field: str,
    curvature: bool = False,
    params: bool = True,
) -> None:
    """Refuse an evaluation whose answer or work is over budget: the answer's numbers are counted as it
    will carry them (``answer_values``), the work at the derivative order the answer needs (curvature needs
    order 2).

    Raises:
        InvalidInput: ``too_expensive`` naming ``params`` or ``grid``.
    """
    values = answer_values(points, derivatives, normals, curvature, params)
    if values > settings.max_response_values:
        raise _too_expensive(
            f"the answer would hold {values} numbers ({points} points x {values // max(points, 1)} numbers), "
            f"over the limit of {settings.max_response_values}; ask for fewer points or derivatives",
            (field,),
        )
    order = max(derivatives, 2) if curvature else derivatives
    terms = (order + 1) * (order + 2) // 2
    work = points * _basis_size(_patches(surface)) * terms
    if work > settings.max_eval_work:
        raise _too_expensive(
            f"the evaluation would cost {work:.3g} basis products (points x (p+1)(q+1) x derivative terms), "
            f"over the budget of {settings.max_eval_work:.3g}; ask for fewer points",
            (field,),
        )


def check_samples(surface: Surface, samples: int, settings: Settings, field: str = "samples") -> int:
    """Refuse a cross-check over the sample budget; returns the number of samples (knot lines included).

    Raises:
        InvalidInput: ``too_expensive`` naming ``samples``.
    """
    data = getattr(surface, "points", None)
    if surface.kind == "interpolation" and isinstance(data, np.ndarray):
        count = int(np.prod(data.shape[:-1]))
        if count > settings.max_interpolation_check_points:
            # OCCT's own approximation of the data (an oracle of the cross-check) grows as count^2
            raise _too_expensive(
                f"the cross-check of an interpolation runs OCCT's approximation of the {count} data points, over "
                f"the limit of {settings.max_interpolation_check_points}",
                ("surface", "points"),
            )
    u, _ = surface.samples(samples)
    n = int(u.size)
    if n > settings.max_check_points:
        raise _too_expensive(
            f"the cross-check grid has {n} samples ({samples} per direction merged with the knot lines), over "
            f"the limit of {settings.max_check_points}; ask for fewer samples",
            (field,),
        )
    work = check_work(surface, n)
    if work > settings.max_check_work:
        raise _too_expensive(
            f"the cross-check would cost about {work:.3g} basis products ({n} samples: OCCT's points, "
            f"derivatives, normals and read-back, and the construction's own evaluator), over the budget of "
            f"{settings.max_check_work:.3g} (about {work * CHECK_SECONDS_PER_PRODUCT:.0f} s); ask for fewer samples",
            (field,),
        )
    return n


#: seconds per basis product of the cross-check (``check_work``). Measured: a degree-25 26 x 26 B-spline
#: ((p+1)(q+1) = 676), 200 samples (40,000 points) with the STEP round trip: 4.5 s of work (OCCT's Value/D1,
#: normals, operations and read-back, and the compiled native evaluator) for 40,000 x 2 x 676 products, i.e.
#: 8.3e-8 s per product (loaded machine; 7.5-9 s for the same request at load 6.5). ``max_check_work`` (3e7) is
#: about 2.5 s.
CHECK_SECONDS_PER_PRODUCT = 8.3e-8
#: the ``bezier`` kind's own evaluator is numpy de Casteljau on the point and both first-derivative nets:
#: (p+1)(q+1)(p+q+2)/2 blends per net and point. Measured: the degree-25 26 x 26 Bezier net at 40,000 points
#: took 58.5 s, i.e. 0.33 basis products per blend (58.5 s / 8.3e-8 s / (40,000 x 3 x 676 x 26)).
DE_CASTELJAU_PRODUCTS_PER_BLEND = 0.33


def check_work(surface: Surface, samples: int) -> float:
    """The cross-check's work for ``samples`` points, in OCCT basis products (``CHECK_SECONDS_PER_PRODUCT``).

    OCCT's side costs (p+1)(q+1) per point on the largest patch; the ``bezier`` kind's native de Casteljau
    adds ``DE_CASTELJAU_PRODUCTS_PER_BLEND`` x 3 nets x (p+1)(q+1)(p+q+2)/2 per point. Other kinds' native
    evaluators are counted as one more B-spline evaluation of their patches.
    """
    patches = _patches(surface)
    per_point = 2.0 * _basis_size(patches)
    if surface.kind == "bezier":
        p, q = (int(d) for d in getattr(surface, "degrees", (patches[0].u_degree, patches[0].v_degree)))
        per_point = _basis_size(patches) + DE_CASTELJAU_PRODUCTS_PER_BLEND * 3 * (p + 1) * (q + 1) * (p + q + 2) / 2
    return float(samples) * per_point


def check_poles(surface: Surface, settings: Settings, field: Sequence[str | int] = ("surface",)) -> int:
    """Refuse kernel work (conversion output, STEP/IGES files, operations) on more poles than the budget.

    Raises:
        InvalidInput: ``too_expensive`` naming ``surface``.
    """
    n = _poles(_patches(surface))
    if n > settings.max_total_poles:
        raise _too_expensive(
            f"the converted surface has {n} poles in all, over the limit of {settings.max_total_poles} for kernel work",
            field,
        )
    return n


def _spans(knots: np.ndarray) -> int:
    return max(1, int(np.asarray(knots).size) - 1)


def check_operation(op: str, surface: Surface, body: Mapping[str, Any], settings: Settings) -> None:
    """Refuse an operation whose result or work is over budget (before it runs).

    Raises:
        InvalidInput: ``too_expensive`` naming the request field that drives the cost.
    """
    patches = _patches(surface)
    check_poles(surface, settings)
    if op == "elevate":
        du, dv = int(body.get("u_increase", 1)), int(body.get("v_increase", 1))
        out = sum(
            (p.poles.shape[0] + du * _spans(p.u_knots)) * (p.poles.shape[1] + dv * _spans(p.v_knots)) for p in patches
        )
        if out > settings.max_total_poles:
            raise _too_expensive(
                f"the elevated surface would have {out} poles, over the limit of {settings.max_total_poles}",
                ("u_increase" if du >= dv else "v_increase",),
            )
    elif op == "insert-knots":
        times = body.get("times")
        added = int(sum(int(t) for t in times)) if times else len(body.get("knots", []))
        along = 0 if body.get("direction") == "u" else 1
        out = sum((p.poles.shape[along] + added) * p.poles.shape[1 - along] for p in patches)
        if out > settings.max_total_poles:
            raise _too_expensive(
                f"the refined surface would have {out} poles, over the limit of {settings.max_total_poles}",
                ("knots",),
            )
    elif op == "extract-bezier":
        pieces = sum(_spans(p.u_knots) * _spans(p.v_knots) for p in patches)
        out = pieces * _basis_size(patches)
        if pieces > settings.max_patches or out > settings.max_total_poles:
            raise _too_expensive(
                f"the extraction would give {pieces} Bezier patches ({out} poles), over the limits of "
                f"{settings.max_patches} patches and {settings.max_total_poles} poles",
                ("surface",),
            )
    elif op == "analyze":
        grid = int(body.get("grid", 11))
        directions = int(body.get("directions", 256))
        # the normal surface per knot span (degree 2p x 2q nets), then the sampled checks and the hull's
        # support functions (samples x directions); coefficients measured on this code
        pieces = 1 if surface.kind == "bezier" else sum(_spans(p.u_knots) * _spans(p.v_knots) for p in patches)
        size = max((2 * p.u_degree + 1) * (2 * p.v_degree + 1) for p in patches)
        work = pieces * size * 2000 + grid * grid * len(patches) * (directions + 3 * _basis_size(patches)) * 15
        if work > settings.max_eval_work:
            raise _too_expensive(
                f"the analysis would cost {work:.3g} basis products, over the budget of {settings.max_eval_work:.3g};"
                " use a smaller grid or fewer directions",
                ("grid",),
            )
    elif op == "isocurve":
        samples = int(body.get("samples", 65))
        along = 1 if body.get("direction") == "u" else 0
        pieces = sum(_spans(p.v_knots if along else p.u_knots) for p in patches)
        work = samples * pieces * _basis_size(patches) * 40
        if work > settings.max_eval_work:
            raise _too_expensive(
                f"the isocurve checks would cost {work:.3g} basis products ({pieces} pieces x {samples} samples), "
                f"over the budget of {settings.max_eval_work:.3g}; ask for fewer samples",
                ("samples",),
            )
    elif op == "tspline-refine":
        samples = int(body.get("samples", 41))
        work = samples * samples * _basis_size(patches) * len(patches) * 3
        if work > settings.max_eval_work:
            raise _too_expensive(
                f"the refinement check would cost {work:.3g} basis products, over the budget of "
                f"{settings.max_eval_work:.3g}; ask for fewer samples",
                ("samples",),
            )


def estimate_triangles(
    patches: Sequence[BSplineSurface], deflection: float, angle: float, relative: bool, size: float, grid: int = 24
) -> float:
    """BRepMesh's triangle count, estimated from the patches' curvature on a sample grid.

    Along each iso-line a chord of length ``h`` deviates ``h^2 |S''| / 8`` from an arc: the number of
    segments for deflection ``d`` is ``integral of sqrt(|S''| / (8 d))``; the angular limit adds the turning
    angle over ``angle``. Each patch needs about ``2 N_u N_v`` triangles.
    """
    # relative mode: OCCT scales the deflection by each edge's box (times 0.5..2), not the model's
    d = deflection * (RELATIVE_DEFLECTION_SCALE * size if relative else 1.0)
    total = 0.0
    for p in patches:
        (u0, u1), (v0, v1) = p.domain()
        us = np.linspace(u0, u1, grid)
        vs = np.linspace(v0, v1, grid)
        der = p.derivatives_grid(us, vs, 2)  # (nu, nv, 3, 3, 3)
        su, sv = der[:, :, 1, 0], der[:, :, 0, 1]
        suu, svv = der[:, :, 2, 0], der[:, :, 0, 2]
        # where a tangent vanishes (a collapsed edge) the turning rate is left to the chord rule
        n_su = np.maximum(np.linalg.norm(su, axis=-1) ** 2, 1e-12 * size * size)
        n_sv = np.maximum(np.linalg.norm(sv, axis=-1) ** 2, 1e-12 * size * size)
        turn_u = np.minimum(np.linalg.norm(np.cross(su, suu), axis=-1) / n_su, 1e6)  # dtheta / du
        turn_v = np.minimum(np.linalg.norm(np.cross(sv, svv), axis=-1) / n_sv, 1e6)
        rate_u = np.maximum(np.sqrt(np.linalg.norm(suu, axis=-1) / (8.0 * d)), turn_u / angle)
        rate_v = np.maximum(np.sqrt(np.linalg.norm(svv, axis=-1) / (8.0 * d)), turn_v / angle)
        nu = float(np.max(np.trapezoid(rate_u, us, axis=0))) if u1 > u0 else 1.0
        nv = float(np.max(np.trapezoid(rate_v, vs, axis=1))) if v1 > v0 else 1.0
        total += 2.0 * max(nu, 1.0) * max(nv, 1.0)
    return total


def check_mesh(surface: Surface, deflection: float, angle: float, relative: bool, settings: Settings) -> float:
    """Refuse a mesh whose estimated triangle count is over ``settings.max_triangles`` (before meshing).

    Raises:
        InvalidInput: ``triangle_budget`` naming ``mesh.linear_deflection``.
    """
    return check_mesh_patches(_patches(surface), surface.size(), deflection, angle, relative, settings)


#: bytes per sub-cell Bezier coefficient the native mesher's chord bounds hold at once (the sub-cell arrays of
#: the three second-difference nets and their copies). Measured as peak RSS over the 200 MB baseline:
#: 300 MB for 3.3e6 (degree 25, 35 x 35 spans), 130 MB for 1.7e6 (degree 25, 25 x 25), 340 MB for 3.9e6
#: (degree 10, 90 x 90): at most 100 bytes.
MESH_BYTES_PER_SUBCELL_POLE = 100.0
#: seconds per sub-cell coefficient: 2.4 s for 3.3e6, 5.0 s for 5.5e6 (degree 25, 45 x 45 spans), 3.8 s for
#: 3.9e6 (degree 10, 90 x 90), loaded machine: about 1 us.
MESH_SECONDS_PER_SUBCELL_POLE = 1e-6
#: the native mesher's sub-cells per piece and direction by the piece count (``meshing.mesher._plan``:
#: 8 up to 32 pieces, 4 up to 128, 2 beyond).
_SUBCELL_STEPS = ((32, 8), (128, 4))


def native_mesh_volume(patches: Sequence[BSplineSurface]) -> float:
    """The sub-cell Bezier coefficients the native mesher's chord bounds compute for ``patches``.

    Each knot span is a Bezier piece of (p+1)(q+1) coefficients, cut into k x k sub-cells (k = 8, 4 or 2 by
    the patch's piece count); memory and time of the mesh's planning are proportional to this count
    (``MESH_BYTES_PER_SUBCELL_POLE``, ``MESH_SECONDS_PER_SUBCELL_POLE``), whatever the deflection.
    """
    total = 0.0
    for p in patches:
        pieces = _spans(p.u_knots) * _spans(p.v_knots)
        k = next((k for limit, k in _SUBCELL_STEPS if pieces <= limit), 2)
        total += float(pieces) * k * k * (p.u_degree + 1) * (p.v_degree + 1)
    return total


def check_native_mesh(
    patches: Sequence[BSplineSurface], settings: Settings, field: Sequence[str | int] = ("surface",)
) -> float:
    """Refuse a native mesh whose planning would hold more than ``max_mesh_subcell_poles`` sub-cell
    coefficients (``native_mesh_volume``), before any of it is allocated; returns the volume.

    Raises:
        InvalidInput: ``too_expensive`` naming ``field`` with the memory and time estimates and the limit.
    """
    volume = native_mesh_volume(patches)
    if volume > settings.max_mesh_subcell_poles:
        pieces = sum(_spans(p.u_knots) * _spans(p.v_knots) for p in patches)
        raise _too_expensive(
            f"the native mesh would bound {pieces} Bezier pieces of degree up to "
            f"{max(max(p.u_degree, p.v_degree) for p in patches)}: {volume:.3g} sub-cell coefficients, over the "
            f"limit of {settings.max_mesh_subcell_poles:.3g} (about "
            f"{volume * MESH_BYTES_PER_SUBCELL_POLE / 2**20:.0f} MiB and {volume * MESH_SECONDS_PER_SUBCELL_POLE:.0f} s"
            "); use fewer poles or a lower degree",
            field,
        )
    return volume


def check_mesh_patches(
    patches: Sequence[BSplineSurface], size: float, deflection: float, angle: float, relative: bool, settings: Settings
) -> float:
    """``check_mesh`` for any set of patches (a model's faces: their whole surfaces bound the trimmed mesh).

    Raises:
        InvalidInput: ``triangle_budget`` naming ``mesh.linear_deflection``.
    """
    # the estimate is within a factor of ~2 of BRepMesh's count on curved models (measured): keep a margin
    estimate = TRIANGLE_MARGIN * estimate_triangles(patches, deflection, angle, relative, size)
    if not estimate <= settings.max_triangles:
        raise _too_expensive(
            f"the mesh would have about {estimate:.3g} triangles, over the budget of {settings.max_triangles}; "
            "use a larger linear_deflection (or angular_deflection)",
            ("mesh", "linear_deflection"),
            code="triangle_budget",
        )
    # BRepMesh's time per triangle grows with the degree (measured: ~25 us at degree 2, ~500 us at 25)
    work = estimate * float(np.sqrt(_basis_size(patches))) * (RELATIVE_MESH_COST if relative else 1.0)
    if work > settings.max_mesh_work:
        raise _too_expensive(
            f"meshing would cost about {work:.3g} units (estimated triangles x sqrt((p+1)(q+1))), over the budget "
            f"of {settings.max_mesh_work:.3g}; use a larger linear_deflection (or angular_deflection)",
            ("mesh", "linear_deflection"),
            code="triangle_budget",
        )
    return estimate
