"""Service settings: every limit the HTTP layer enforces, overridable by SURFBRIDGE_* variables."""

from __future__ import annotations

import os
from dataclasses import dataclass, fields, replace
from functools import lru_cache

from surfbridge.converters.core import limits
from surfbridge.converters.ops.curvature import MAX_EVALUATE_ORDER

__all__ = ["Settings", "get_settings", "SETTINGS_DOC", "GEOMETRY_LIMITS", "limits_markdown", "limits_summary"]


@dataclass(frozen=True)
class Settings:
    """Limits and defaults of the service (documented in the README and OpenAPI descriptions)."""

    host: str = "127.0.0.1"
    port: int = 8000
    #: largest request body (JSON or upload), bytes -> 413 beyond.
    max_body_bytes: int = 16 * 1024 * 1024
    #: parameter pairs in one /v1/evaluate request.
    max_eval_points: int = 1_000_000
    #: samples per direction in a cross-check.
    max_check_samples: int = limits.MAX_CHECK_SAMPLES
    #: smallest linear deflection, relative to the model's size (bounding-box diagonal).
    min_relative_deflection: float = 1e-4
    #: default linear deflection, relative to the model's size.
    default_relative_deflection: float = 1e-3
    #: angular deflection bounds, radians (OCCT hangs at 1e-3 and below).
    min_angular_deflection: float = 0.02
    max_angular_deflection: float = 1.0
    default_angular_deflection: float = 0.5
    #: triangle budget of one mesh (estimated before meshing, counted after) -> 422 triangle_budget.
    max_triangles: int = 100_000
    #: meshing work: estimated triangles x sqrt((p+1)(q+1)) (BRepMesh slows with the degree).
    max_mesh_work: float = 1_000_000.0
    #: numbers in one /v1/evaluate answer (points x (returned vectors x 3 + the curvature object's 12), + params
    #: when answered) -> 422 too_expensive.
    max_response_values: int = 3_000_000
    #: numbers in one /v1/evaluate answer in Arrow (8 bytes each, no text: 10^6 grid points with first
    #: derivatives and normals are 12 x 10^6) -> 422 too_expensive.
    max_arrow_response_values: int = 16_000_000
    #: evaluation work of one request: points x (p+1)(q+1) x derivative terms -> 422 too_expensive.
    max_eval_work: int = 500_000_000
    #: points of one /v1/operations/project request (measured, bench/project.py, one run on this 2-core machine
    #: under load, wall-clock, conversion and hierarchy included: 10^5 points 1.0-2.4 s near the surface,
    #: 1.2-4.6 s scattered in the box; 10^3 points at a sphere's centre, where every point is a foot, 32 µs a
    #: point: 100,000 points of any of these stay well inside the job deadline).
    max_project_points: int = 100_000
    #: /v1/compare: grid values per direction on each face (the definition's, and a B-rep artifact's).
    max_compare_samples: int = 129
    #: /v1/compare: points measured in one direction (the definition's samples; the artifact's samples, or a
    #: mesh's vertices + triangle centroids), counted before any distance, each point weighted by the cost of
    #: the faces it is projected onto (1 for an exact affine conversion, 2 for a triangular patch, 13 for a
    #: curved-knot approximation: measured 0.22, 0.39 and 2.6-2.8 ms a point). Measured (bench/compare.py): a
    #: 160-face STEP file against its own import, 15,058 points each way, 6.7 s CPU on this 2-core machine under
    #: load, against an OCCT offset copy 12 s. Points alone do not bound the time: the faces and the (point,
    #: face) pairs are bounded by max_compare_faces and max_compare_work.
    max_compare_points: int = 20_000
    #: /v1/compare: faces whose search structure is built (the definition's + a B-rep artifact's), checked
    #: before any distance (measured: about 11 ms a bilinear face unloaded; 1,600 faces against an 18,882-point
    #: OBJ 30 s CPU, 17 s of it the faces' structures; 4,900 faces 108 s under load, +0.8 GB).
    max_compare_faces: int = 1_000
    #: /v1/compare: (point, face) pairs of the projections before pruning (the artifact's points x the
    #: definition's faces + the definition's samples x a B-rep artifact's faces), checked before any distance
    #: (measured: about 0.2 us a pair, 30 M pairs 6 s CPU besides the faces' structures).
    max_compare_work: int = 40_000_000
    #: /v1/compare: points of the answer's deviation map (evenly thinned beyond).
    max_compare_map_points: int = 10_000
    #: cross-check samples (the grid merged with the knot lines) OCCT evaluates in one request.
    max_check_points: int = 40_000
    #: cross-check work: samples x basis products of OCCT's and the native evaluator (service.budget.check_work).
    max_check_work: float = 30_000_000.0
    #: native mesher: sub-cell Bezier coefficients its chord bounds hold (service.budget.native_mesh_volume).
    max_mesh_subcell_poles: float = 4_000_000.0
    #: poles of the converted surface (all patches) for kernel work: conversion, files, checks, operations.
    max_total_poles: int = 62_500
    #: Bezier patches one extraction may produce.
    max_patches: int = 400
    #: vertices of one T-mesh (its conversion grows with the count).
    max_tspline_vertices: int = 5_000
    #: T-mesh vertices of one T-spline skinning (2 x interior knots + 12 per section), estimated before building.
    max_tspline_skinning_vertices: int = 2_000
    #: data points of an interpolation the cross-check hands to OCCT's approximation (cost ~ count^2).
    max_interpolation_check_points: int = 1_200
    #: samples per direction of the cross-check an export runs (native vs OCCT points + closed forms).
    export_check_samples: int = 9
    #: worker processes for geometry jobs (0: run jobs in the server process, no isolation).
    workers: int = 2
    #: more worker processes that run cheap jobs only (small evaluations, conversions, knot operations).
    cheap_workers: int = 1
    #: jobs that may wait for a worker; one more answers 503 service_busy with Retry-After.
    max_queue: int = 64
    #: longest wait for a worker, seconds (503 service_busy with Retry-After beyond).
    queue_timeout: float = 30.0
    #: a worker's start-up window, seconds: extended while the starting worker is alive and uses CPU time; one
    #: that used none through a whole window (hung) is killed and started again.
    startup_timeout: float = 60.0
    #: seconds a request sent before any worker was ready (a fresh start compiling the kernels) may wait for one.
    first_start_wait: float = 600.0
    #: a request's headers must arrive within this many seconds (the connection is closed beyond).
    header_timeout: float = 10.0
    #: a request's body must arrive within this many seconds (408 body_timeout beyond).
    body_timeout: float = 30.0
    #: hard deadline of one job, seconds (504 beyond; the worker is killed and replaced).
    job_timeout: float = 60.0
    #: a worker is recycled after this many jobs ...
    max_jobs_per_worker: int = 500
    #: ... or when its resident memory exceeds this many MiB.
    max_worker_rss_mb: float = 2048.0
    #: address-space limit of a worker process, MiB (allocations beyond fail cleanly); lowered at start so
    #: that all workers' limits together stay within 75 % of the machine's memory.
    worker_memory_limit_mb: float = 6144.0
    #: entity instances in one uploaded STEP file.
    max_step_entities: int = 200_000
    #: parenthesis nesting depth in one uploaded STEP file (OCCT's parser crashes near 100,000).
    max_step_depth: int = 64
    #: directory entries (entities) in one uploaded IGES file.
    max_iges_entities: int = 200_000
    #: CORS origins (empty: CORS off).
    cors_origins: tuple[str, ...] = ()
    #: items (non-blank lines) of one POST /v1/batch -> 422 too_many_items.
    max_batch_items: int = 1000
    #: bytes of one POST /v1/batch body -> 422 batch_too_large (413 beyond max_body_bytes).
    max_batch_bytes: int = 16 * 1024 * 1024
    #: seconds one batch may take: items not started by then are answered 504 batch_deadline in place.
    max_batch_seconds: float = 600.0

    @classmethod
    def from_env(cls, environ: dict[str, str] | None = None) -> Settings:
        """Defaults overridden by ``SURFBRIDGE_<FIELD>`` environment variables."""
        env = os.environ if environ is None else environ
        out = cls()
        for f in fields(cls):
            key = f"SURFBRIDGE_{f.name.upper()}"
            if key not in env:
                continue
            raw = env[key]
            current = getattr(out, f.name)
            value: object
            if isinstance(current, bool):
                value = raw.lower() in ("1", "true", "yes")
            elif isinstance(current, int):
                value = int(raw)
            elif isinstance(current, float):
                value = float(raw)
            elif isinstance(current, tuple):
                value = tuple(x.strip() for x in raw.split(",") if x.strip())
            else:
                value = raw
            out = replace(out, **{f.name: value})  # type: ignore[arg-type]
        return out


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process's settings, read once from the environment (a FastAPI dependency)."""
    return Settings.from_env()


#: every Settings field -> (what it bounds, the problem code a violation answers). The README, the OpenAPI
#: description and docs/limits.md are made from this table (a test keeps docs/limits.md in step).
SETTINGS_DOC: dict[str, tuple[str, str]] = {
    "host": ("address the service binds to (loopback unless told otherwise)", "-"),
    "port": ("TCP port", "-"),
    "max_body_bytes": ("request body (JSON or upload), bytes", "413 payload_too_large"),
    "max_eval_points": (
        "parameter pairs (params or nu x nv grid) of one evaluation; vertices of an FFD mesh",
        "422 too_many_points",
    ),
    "max_check_samples": (
        "samples per direction of a cross-check, analysis or refinement check",
        "422 schema_less_than_equal",
    ),
    "min_relative_deflection": (
        "smallest linear deflection, x the model size (bounding-box diagonal)",
        "422 deflection_too_small",
    ),
    "default_relative_deflection": ("default linear deflection, x the model size", "-"),
    "min_angular_deflection": (
        "smallest angular deflection, radians (BRepMesh hangs at 1e-3)",
        "422 angular_deflection_out_of_range",
    ),
    "max_angular_deflection": ("largest angular deflection, radians", "422 angular_deflection_out_of_range"),
    "default_angular_deflection": ("default angular deflection, radians", "-"),
    "max_triangles": (
        "triangles of one mesh: 1.5 x the curvature estimate before meshing, the count after",
        "422 triangle_budget",
    ),
    "max_mesh_work": ("estimated triangles x sqrt((p+1)(q+1)) (BRepMesh slows with the degree)", "422 triangle_budget"),
    "max_response_values": (
        "numbers in one evaluation answer in JSON: points x (3 per returned vector, 12 for the curvature "
        "object) + params when answered",
        "422 too_expensive",
    ),
    "max_arrow_response_values": (
        "numbers in one evaluation answer in Arrow (Accept: application/vnd.apache.arrow.stream; 8 bytes each): "
        "points x (3 per returned vector, 12 for the curvature object), + params when answered",
        "422 too_expensive",
    ),
    "max_eval_work": (
        "basis products of one evaluation (points x (p+1)(q+1) x derivative terms); also the "
        "analysis, isocurve and refinement checks",
        "422 too_expensive",
    ),
    "max_project_points": ("points of one /v1/operations/project request", "422 too_many_points"),
    "max_compare_samples": (
        "grid values per direction on each face of a /v1/compare (the definition's and a B-rep artifact's)",
        "422 too_many_samples (field samples)",
    ),
    "max_compare_points": (
        "points of one /v1/compare direction: the definition's samples (faces x samples^2 + loop points), the "
        "artifact's samples, or a mesh's vertices + triangles, counted before any distance, each weighted by "
        "the cost of the faces it is projected onto (exact affine 1, triangular 2, curved-knot 13)",
        "422 too_many_points (field samples or file)",
    ),
    "max_compare_faces": (
        "faces of one /v1/compare whose search structure is built (the definition's + a B-rep artifact's), "
        "counted before any distance",
        "422 too_many_faces (field file)",
    ),
    "max_compare_work": (
        "(point, face) pairs of one /v1/compare before pruning: the artifact's points x the definition's faces "
        "+ the definition's samples x a B-rep artifact's faces",
        "422 too_expensive (field file or samples)",
    ),
    "max_compare_map_points": ("points of a /v1/compare deviation map (evenly thinned beyond)", "-"),
    "max_check_points": ("cross-check samples (the grid merged with the knot lines)", "422 too_expensive"),
    "max_check_work": (
        "cross-check work, estimated before it starts: samples x (OCCT's (p+1)(q+1) + the native evaluator's; "
        "de Casteljau for bezier), about 2.5 s at the default",
        "422 too_expensive (field samples)",
    ),
    "max_mesh_subcell_poles": (
        "native mesh: Bezier pieces x k^2 sub-cells x (p+1)(q+1), estimated before meshing (about 100 bytes "
        "and 1 us each: the default is about 400 MiB, 4 s)",
        "422 too_expensive (field surface)",
    ),
    "max_total_poles": (
        "poles of the converted surface, or of an operation's result, for kernel work",
        "422 too_expensive",
    ),
    "max_patches": ("Bezier patches of one extraction", "422 too_expensive"),
    "max_tspline_vertices": ("vertices of one T-mesh", "422 too_expensive"),
    "max_tspline_skinning_vertices": (
        "T-mesh vertices of one T-spline skinning (2 x a section's distinct interior knots + 12 per section, 3 x "
        "with layout full), counted before building (about 4 ms each)",
        "422 too_expensive (field surface.sections)",
    ),
    "max_interpolation_check_points": (
        "data points of an interpolation whose cross-check runs OCCT's approximation of them (cost grows as count^2)",
        "422 too_expensive",
    ),
    "export_check_samples": ("samples per direction of the point check every export runs", "-"),
    "workers": ("worker processes (0: jobs run in the server process, no isolation)", "-"),
    "cheap_workers": (
        "more worker processes for cheap jobs only (evaluations of <= 20,000 points, conversions, knot operations "
        "on bodies <= 64 KiB), so that these never wait behind expensive jobs",
        "-",
    ),
    "max_queue": ("jobs waiting for a worker", "503 service_busy (Retry-After)"),
    "queue_timeout": (
        "longest wait for a worker, seconds, while every worker the request may use is up; while one is "
        "starting the request waits up to `job_timeout` instead",
        "503 service_busy (Retry-After)",
    ),
    "startup_timeout": (
        "a worker's start-up window, seconds: extended while the starting worker is alive and uses CPU time "
        "(slow, not stuck); one that used no CPU time through a whole window is killed and started again",
        "-",
    ),
    "first_start_wait": (
        "seconds a request sent before the first worker is ready (a fresh machine compiles the kernels: minutes "
        "on a loaded 2-core machine) waits for it, when longer than `job_timeout`; the job's own deadline then "
        "counts the job alone",
        "503 service_busy (Retry-After)",
    ),
    "header_timeout": ("seconds for a request's headers to arrive; the connection is closed beyond", "-"),
    "body_timeout": ("seconds for a request's body to arrive", "408 body_timeout"),
    "job_timeout": ("hard deadline of one job, seconds; the worker is killed and replaced", "504 job_timeout"),
    "max_jobs_per_worker": ("jobs before a worker is recycled", "-"),
    "max_worker_rss_mb": ("resident memory (MiB) above which a worker is recycled after its job", "-"),
    "worker_memory_limit_mb": (
        "address-space limit of a worker (MiB), lowered at start so that all workers fit in 75 % of the "
        "machine's memory; an allocation beyond fails",
        "422 out_of_memory",
    ),
    "max_step_entities": ("entity instances in an uploaded STEP file", "422 step_too_complex"),
    "max_step_depth": (
        "parenthesis nesting in an uploaded STEP file (OCCT's parser crashes near 100,000)",
        "422 step_too_complex",
    ),
    "max_iges_entities": ("directory entries in an uploaded IGES file", "422 iges_too_complex"),
    "cors_origins": ("allowed CORS origins, comma-separated (empty: CORS off)", "-"),
    "max_batch_items": ("items (non-blank lines) of one POST /v1/batch, counted before any work", "422 too_many_items"),
    "max_batch_bytes": ("bytes of one POST /v1/batch body (413 beyond `max_body_bytes`)", "422 batch_too_large"),
    "max_batch_seconds": (
        "seconds of one batch (its items run `workers` at a time, each under `job_timeout`); items not started "
        "by then are answered in place",
        "504 batch_deadline (in the item's result line)",
    ),
}

#: the geometry layer's fixed rules (converters/core/limits.py): name -> (value, what, code).
GEOMETRY_LIMITS: dict[str, tuple[object, str, str]] = {
    "MAX_DEGREE": (limits.MAX_DEGREE, "degree in each direction, 1..25 (OCCT's maximum)", "degree_out_of_range"),
    "MAX_POLES_PER_DIRECTION": (limits.MAX_POLES_PER_DIRECTION, "poles along one direction", "too_many_poles"),
    "MAX_POLES": (limits.MAX_POLES, "poles of one surface", "too_many_poles"),
    "MAX_COORDINATE": (limits.MAX_COORDINATE, "|coordinate| of any pole or point", "coordinate_too_large"),
    "MIN_WEIGHT": (limits.MIN_WEIGHT, "smallest weight (weights must be > 0)", "weight_not_positive"),
    "MAX_WEIGHT_RATIO": (limits.MAX_WEIGHT_RATIO, "max(weight) / min(weight)", "weight_ratio_too_large"),
    "MAX_KNOT": (limits.MAX_KNOT, "|knot| of any knot vector (so that every knot range is finite)", "knot_too_large"),
    "MIN_KNOT_RANGE": (
        limits.MIN_KNOT_RANGE,
        "knot range (last - first) relative to max(1, |knot|): below it the knots lose their digits",
        "knot_range_too_small",
    ),
    "MIN_KNOT_SPACING": (
        limits.MIN_KNOT_SPACING,
        "distinct knots closer than this x the knot range",
        "knots_too_close",
    ),
    "MAX_DERIVATIVE_ORDER": (
        limits.MAX_DERIVATIVE_ORDER,
        "derivative order of the native evaluators (the library's nder)",
        "bad_derivative_order",
    ),
    "MAX_EVALUATE_ORDER": (
        MAX_EVALUATE_ORDER,
        "derivative order of /v1/evaluate (order 3 through the exact patches, or the T-spline kinds' own evaluator)",
        "schema_less_than_equal",
    ),
    "MIN_MODEL_SIZE": (limits.MIN_MODEL_SIZE, "model size (bounding-box diagonal) sent to OCCT", "model_too_small"),
    "MIN_LENGTH": (limits.MIN_LENGTH, "radius / semi-axis of the analytic kinds", "length_too_small"),
    "MAX_MODEL_FACES": (limits.MAX_MODEL_FACES, "faces of one model", "too_many_faces"),
    "MAX_FACE_HOLES": (limits.MAX_FACE_HOLES, "holes of one face", "schema_too_long"),
    "MAX_LOOP_CURVES": (limits.MAX_LOOP_CURVES, "curves of one loop", "schema_too_long"),
}


def limits_summary(settings: Settings) -> str:
    """One paragraph of the limits (the OpenAPI description): ``name=value`` for every limit setting."""
    parts = [f"{f.name}={getattr(settings, f.name)}" for f in fields(Settings) if SETTINGS_DOC[f.name][1] != "-"]
    return (
        "Limits (each a SURFBRIDGE_* environment variable; docs/limits.md gives the answer each violation gets): "
        + ", ".join(parts)
        + ". Requests over a cost budget are refused with 422 too_expensive / triangle_budget before any work."
    )


def limits_markdown(settings: Settings | None = None) -> str:
    """docs/limits.md: every Settings field (env var, default, code) and the fixed geometry rules."""
    settings = settings or Settings()
    out = [
        "# Limits",
        "",
        "Every limit the service enforces, its environment variable, its default and the problem code a "
        "violation answers (application/problem+json with `code` and the offending `field`). Generated from "
        "`service/settings.py` (`SETTINGS_DOC`, `GEOMETRY_LIMITS`); `tests/test_hostile.py` keeps this file "
        "in step. Validation errors list the first 20 errors (`errors`) and their count (`error_count`).",
        "",
        "## Service settings (`Settings`, overridable by environment variables)",
        "",
        "| setting | environment variable | default | bounds | answer |",
        "|---|---|---|---|---|",
    ]
    for f in fields(Settings):
        what, code = SETTINGS_DOC[f.name]
        value = getattr(settings, f.name)
        if isinstance(value, tuple):
            shown = ",".join(value)
        elif isinstance(value, int) and not isinstance(value, bool) and value >= 10_000:
            shown = f"{value:_}"
        else:
            shown = str(value)
        out.append(f"| `{f.name}` | `SURFBRIDGE_{f.name.upper()}` | `{shown}` | {what} | {code} |")
    out += [
        "",
        "## Geometry rules (`converters/core/limits.py`, fixed)",
        "",
        "| constant | value | bounds | code |",
        "|---|---|---|---|",
    ]
    for name, (value, what, code) in GEOMETRY_LIMITS.items():
        out.append(f"| `{name}` | `{value:g}` | {what} | 422 {code} |")
    out += [
        "",
        "## Failures that are not the request's fault",
        "",
        "| status | code | when |",
        "|---|---|---|",
        "| 500 | worker_crashed | a geometry worker died on a JSON request (a missing validation rule: please "
        "report it); the worker is replaced and other requests are unaffected |",
        "| 422 | unreadable_file | a worker died of a fault signal while reading an uploaded file that passed "
        "the layout checks: the file is what crashed the reader |",
        "| 503 | service_busy | every worker is busy and `max_queue` jobs wait, or no worker became free within "
        "`queue_timeout` (within `job_timeout` while a worker the request may use is starting); the answer "
        "carries Retry-After |",
        "| 503 | service_unavailable | the pool is shutting down, or every worker tried was gone before the "
        "job started; retry |",
        "| 504 | job_timeout | the job outlived `job_timeout`; the worker was killed and replaced |",
        "",
    ]
    return "\n".join(out)
