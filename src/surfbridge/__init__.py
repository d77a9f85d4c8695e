"""surfbridge: classical CAGD surfaces built exactly, cross-checked against OCCT, delivered as files.

The public API:

- ``build(spec)``: a surface object (JSON-like dict) -> a ``Surface`` (its construction's class);
- ``KINDS``: the one registry of surface kinds (name -> ``Kind``: its pydantic model and its class);
- ``example(name)``, ``example_names()``: the built-in textbook examples;
- ``crosscheck(surface, occt)``: the native evaluator against OCCT;
- ``Surface``, ``BSplineSurface`` and the error tree (``SurfbridgeError`` > ``InvalidInput``,
  ``OutOfDomain``, ``Unsupported``, ``KernelError``);
- ``occt``: the door to OCCT (imported on first use: it loads OCP).

The compiled kernels' cache folder is chosen on import, before numba loads (``surfbridge._kernel_cache``):
``NUMBA_CACHE_DIR``, else ``SURFBRIDGE_CACHE_DIR``, else the package's ``__pycache__``, the user cache dir or a
private temp dir, whichever is writable first; with none, the kernels compile uncached.

Subpackages: ``surfbridge.converters`` (the geometry, pure numpy) and ``surfbridge.service`` (the
HTTP service and the command line).
"""

from __future__ import annotations

from importlib import metadata
from typing import TYPE_CHECKING, Any

from . import _kernel_cache

_kernel_cache.configure()  # before numba is imported: a writable cache folder, or none (read-only installs)

from .converters import (  # noqa: E402 - numba's cache location is chosen first
    EXAMPLES,
    BSplineSurface,
    CrosscheckReport,
    InvalidInput,
    KernelError,
    OutOfDomain,
    Surface,
    SurfbridgeError,
    Unsupported,
    crosscheck,
    example,
    example_names,
)
from .schema import KINDS, Kind, build  # noqa: E402

if TYPE_CHECKING:
    from .converters import occt

__all__ = [
    "EXAMPLES",
    "KINDS",
    "Kind",
    "BSplineSurface",
    "CrosscheckReport",
    "InvalidInput",
    "KernelError",
    "OutOfDomain",
    "Surface",
    "SurfbridgeError",
    "Unsupported",
    "__version__",
    "build",
    "crosscheck",
    "example",
    "example_names",
    "occt",
]

try:
    __version__ = metadata.version("surfbridge")
except metadata.PackageNotFoundError:  # pragma: no cover - running from a bare checkout
    __version__ = "0.0.0"


def __getattr__(name: str) -> Any:
    if name == "occt":  # OCP costs ~1-4 s and ~300 MB: load it only when asked for
        from .converters import occt

        return occt
    raise AttributeError(f"module 'surfbridge' has no attribute {name!r}")
