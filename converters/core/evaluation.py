"""Derivative arrays shared by every evaluator: the rational quotient rule and unit normals.

A derivative array ``D`` has shape ``(..., K, K, dim)`` with ``K = nder + 1``; ``D[..., k, l, :]``
is ``d^{k+l} S / du^k dv^l`` (entries with ``k + l > nder`` are left at zero).
"""

from __future__ import annotations

import numpy as np

from . import _kernels

__all__ = ["rational_quotient", "unit_normals", "named", "NAMES", "NORMAL_EPS"]

#: a normal is undefined where ``|du x dv| <= NORMAL_EPS max(|du|, |dv|)²`` (a rounding-noise tangent
#: at a collapsed edge gives no normal; parametrizations with |du|/|dv| beyond ~1e14 count as degenerate).
NORMAL_EPS = 1e-14

#: (k, l) -> the field name used by the API.
NAMES = {(0, 0): "points", (1, 0): "du", (0, 1): "dv", (2, 0): "duu", (1, 1): "duv", (0, 2): "dvv"}


def rational_quotient(h: np.ndarray, nder: int) -> np.ndarray:
    """Euclidean derivatives of ``A / w`` from homogeneous ones (Piegl & Tiller A4.4, compiled).

    Args:
        h: (..., K, K, 4) derivatives of the homogeneous map (w x, w y, w z, w).
        nder: highest total order present (<= K - 1).

    Returns:
        (..., K, K, 3) derivatives of the Euclidean map.
    """
    h = np.asarray(h, dtype=np.float64)
    kk = h.shape[-2]
    if h.ndim < 3 or h.shape[-3] != kk or h.shape[-1] != 4 or not 0 <= nder < kk:
        raise ValueError("rational_quotient takes (..., K, K, 4) derivatives and 0 <= nder < K")
    lead = h.shape[:-3]
    out = np.zeros((*lead, kk, kk, 3))
    _kernels.rational_quotient(_kernels.c64(h.reshape(-1, kk, kk, 4)), int(nder), out.reshape(-1, kk, kk, 3))
    return out


def unit_normals(du: np.ndarray, dv: np.ndarray, rel_eps: float = NORMAL_EPS) -> np.ndarray:
    """``du x dv`` normalized; the zero vector where the normal is undefined (collapsed edge).

    Undefined means ``|du x dv| <= rel_eps max(|du|, |dv|)²`` (compiled; the surface kernels apply the same rule).
    """
    du, dv = np.broadcast_arrays(np.asarray(du, dtype=np.float64), np.asarray(dv, dtype=np.float64))
    shape = du.shape
    if shape[-1:] != (3,):
        raise ValueError("unit_normals takes (..., 3) vectors")
    out = np.empty(shape)
    _kernels.unit_normals(
        _kernels.c64(du.reshape(-1, 3)), _kernels.c64(dv.reshape(-1, 3)), float(rel_eps), out.reshape(-1, 3)
    )
    return out


def named(d: np.ndarray, nder: int, normals: bool = False) -> dict[str, np.ndarray]:
    """Split a derivative array into the API's named fields (``points``, ``du`` ... ``dvv``)."""
    out: dict[str, np.ndarray] = {}
    for (k, l), name in NAMES.items():
        if k + l <= nder:
            out[name] = d[..., k, l, :]
    if normals:
        out["normals"] = unit_normals(d[..., 1, 0, :], d[..., 0, 1, :])
    return out
