"""surfbridge's HTTP service and command line: schemas, routes, the error table, settings, the worker pool.

``create_app``, ``Settings`` and ``get_settings`` are loaded on first use, so that importing a
submodule (the schemas, say) does not load FastAPI's application machinery.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .app import create_app
    from .settings import Settings, get_settings

__all__ = ["create_app", "Settings", "get_settings"]


def __getattr__(name: str) -> Any:
    if name == "create_app":
        from .app import create_app

        return create_app
    if name in ("Settings", "get_settings"):
        from . import settings

        return getattr(settings, name)
    raise AttributeError(f"module 'surfbridge.service' has no attribute {name!r}")
