"""Cost budgets: the work a valid request would cost, estimated before the work, refused over the limits.

Every request is valid geometry by the time it gets here; some would still take the kernel minutes (a
mesh of millions of triangles, a cross-check on a quarter of a million samples, the JSON of ten million
floats). Each estimate counts what the job will do, from the converted patches and the request's own
numbers, and a request over a ``Settings`` budget answers 422 ``too_expensive`` (or ``triangle_budget``)
naming the field that drives the cost, in milliseconds instead of a 504 after the deadline.

Units: *evaluation work* counts basis-function products (points x (p+1)(q+1) x derivative terms);
*check points* count parameter samples OCCT evaluates; *poles* count control points of the result.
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
    "eval_terms",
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


def check_spec(spec: Any, settings: Settings) -> None:
    """Refuse a surface whose construction alone is over budget (before building it).

    ``spec`` is the validated surface model (or its JSON object).

    Raises:
        InvalidInput: ``too_expensive`` naming ``surface.vertices`` (a T-mesh over ``max_tspline_vertices``).
    """
    kind = spec.get("kind") if isinstance(spec, Mapping) else getattr(spec, "kind", None)
    vertices = spec.get("vertices") if isinstance(spec, Mapping) else getattr(spec, "vertices", None)
    if kind == "tspline" and isinstance(vertices, list) and len(vertices) > settings.max_tspline_vertices:
        raise _too_expensive(
            f"the T-mesh has {len(vertices)} vertices, over the limit of {settings.max_tspline_vertices} for one "
            "request (its conversion grows with the vertex count)",
            ("surface", "vertices"),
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
    """Arrays of 3 values returned per point: points, du/dv, duu/duv/dvv, normals."""
    return 1 + (2 if derivatives >= 1 else 0) + (3 if derivatives >= 2 else 0) + (1 if normals else 0)


def check_evaluate(
    surface: Surface, points: int, derivatives: int, normals: bool, settings: Settings, field: str
) -> None:
    """Refuse an evaluation whose answer or work is over budget.

    Raises:
        InvalidInput: ``too_expensive`` naming ``params`` or ``grid``.
    """
    values = points * (3 * eval_terms(derivatives, normals) + 2)
    if values > settings.max_response_values:
        raise _too_expensive(
            f"the answer would hold {values} numbers ({points} points x {eval_terms(derivatives, normals)} "
            f"vectors), over the limit of {settings.max_response_values}; ask for fewer points or derivatives",
            (field,),
        )
    terms = (derivatives + 1) * (derivatives + 2) // 2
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
    return n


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
