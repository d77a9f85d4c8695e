"""The v1 routes, one ``APIRouter`` per concern; ``ROUTERS`` in the order ``create_app`` includes them.

- ``meta``: ``/healthz``, ``/v1/version``, ``/v1/examples``, ``/v1/examples/{name}``;
- ``evaluation``: ``/v1/evaluate``;
- ``conversion``: ``/v1/convert``, ``/v1/crosscheck``;
- ``exchange``: ``/v1/export/{format}``, ``/v1/import``, ``/v1/ffd/mesh``;
- ``analysis``: ``/v1/operations/project``;
- ``compare``: ``/v1/compare`` (a definition against an uploaded artifact);
- ``operations``: ``/v1/operations/*``;
- ``batch``: ``/v1/batch`` (JSON Lines of the routes above, run as their single requests are).

Their dependencies (the settings, the pool) come through ``_common``'s ``Depends``; a request's surface
reaches its job through ``_common.job_surface`` only.
"""

from __future__ import annotations

from fastapi import APIRouter

from . import analysis, batch, compare, conversion, evaluation, exchange, meta, operations

__all__ = ["ROUTERS"]

#: the routes are matched, and listed in the OpenAPI document, in this order.
ROUTERS: tuple[APIRouter, ...] = (
    meta.router,
    evaluation.router,
    conversion.router,
    exchange.router,
    compare.router,
    analysis.router,  # before operations: its /v1/operations/{op} catch-all would answer 404 for project
    operations.router,
    batch.router,
)
