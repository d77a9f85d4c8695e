"""surfbridge's geometry layer: pure numpy constructions, conversions and the cross-check.

The folders are the layers, each importing only those listed before it:

- ``core``: values (``BSplineSurface``, Bézier values, curves), bases, the compiled evaluation
  kernels, exact B-spline algorithms, validation, limits, the error tree;
- ``constructions``: one module per family of the text (Coons, revolution, quadrics, T-splines, ...);
- ``crosscheck``: native evaluation against an OCCT-side ``Kernel`` passed in;
- ``ops``: operations and analysis on built surfaces;
- ``meshing``: the native certified mesher and its compiled loops;
- ``occt``: the only door to OCP, build123d and cadquery.

``examples`` holds the built-in textbook examples as surface objects; ``surfbridge.schema`` their JSON
models and the registry of kinds (``surfbridge.build`` makes a construction from a surface object).
"""

from .core.bezier import BezierSurface
from .core.bspline import BSplineSurface
from .core.errors import InvalidInput, KernelError, OutOfDomain, SurfbridgeError, Unsupported
from .core.surface import Conversion, Surface
from .crosscheck import Check, CrosscheckReport, Kernel, crosscheck, sample_params
from .examples import EXAMPLES, example, example_names

__all__ = [
    "BezierSurface",
    "BSplineSurface",
    "Check",
    "Conversion",
    "CrosscheckReport",
    "EXAMPLES",
    "InvalidInput",
    "Kernel",
    "KernelError",
    "OutOfDomain",
    "Surface",
    "SurfbridgeError",
    "Unsupported",
    "crosscheck",
    "example",
    "example_names",
    "sample_params",
    "warm",
]


def warm() -> None:
    """Compile (or load from their cache) every compiled kernel: evaluation, then the mesher's loops.

    Call it once per process before timing-sensitive work (a worker at start, a test session).
    """
    from .core import _kernels
    from .meshing.mesher import warm_up

    _kernels.warm()
    warm_up()
