"""The reference surface of the performance benchmarks: a bicubic rational NURBS with 20 x 20 poles."""

from __future__ import annotations

import numpy as np

from surfbridge.converters.core.bspline import BSplineSurface


def reference_surface() -> BSplineSurface:
    """Bicubic, 20 x 20 poles, clamped knots with 16 seeded interior knots, a smooth wave, weights 0.5..2."""
    rng = np.random.default_rng(7)
    n = 20
    knots = np.concatenate(([0.0], np.sort(rng.uniform(0.05, 0.95, n - 4)), [1.0]))
    mults = np.array([4] + [1] * (n - 4) + [4])
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    poles = np.stack([i / (n - 1), j / (n - 1), 0.1 * np.sin(i) * np.cos(j)], axis=-1)
    weights = rng.uniform(0.5, 2.0, (n, n))
    return BSplineSurface(3, 3, knots, mults, knots, mults, poles, weights)
