"""Service settings: every limit the HTTP layer enforces, overridable by SURFBRIDGE_* variables."""

from __future__ import annotations

import os
from dataclasses import dataclass, fields, replace
from functools import lru_cache

from converters import limits

__all__ = ["Settings", "get_settings"]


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
    #: numbers in one /v1/evaluate answer (points x returned vectors x 3, + params) -> 422 too_expensive.
    max_response_values: int = 3_000_000
    #: evaluation work of one request: points x (p+1)(q+1) x derivative terms -> 422 too_expensive.
    max_eval_work: int = 500_000_000
    #: cross-check samples (the grid merged with the knot lines) OCCT evaluates in one request.
    max_check_points: int = 40_000
    #: poles of the converted surface (all patches) for kernel work: conversion, files, checks, operations.
    max_total_poles: int = 62_500
    #: Bezier patches one extraction may produce.
    max_patches: int = 2_500
    #: samples per direction of the cross-check an export runs (native vs OCCT points + closed forms).
    export_check_samples: int = 9
    #: worker processes for geometry jobs (0: run jobs in the server process, no isolation).
    workers: int = 2
    #: hard deadline of one job, seconds (504 beyond; the worker is killed and replaced).
    job_timeout: float = 60.0
    #: a worker is recycled after this many jobs ...
    max_jobs_per_worker: int = 500
    #: ... or when its resident memory exceeds this many MiB.
    max_worker_rss_mb: float = 2048.0
    #: address-space limit of a worker process, MiB (allocations beyond fail cleanly).
    worker_memory_limit_mb: float = 8192.0
    #: entity instances in one uploaded STEP file.
    max_step_entities: int = 200_000
    #: parenthesis nesting depth in one uploaded STEP file (OCCT's parser crashes near 100,000).
    max_step_depth: int = 64
    #: directory entries (entities) in one uploaded IGES file.
    max_iges_entities: int = 200_000
    #: CORS origins (empty: CORS off).
    cors_origins: tuple[str, ...] = ()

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
