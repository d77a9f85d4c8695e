"""Closest points: surfbridge's global projection against OCCT's ``GeomAPI_ProjectPointOnSurf``, in the same run.

    .venv/bin/python bench/project.py [--quick] [--repeat 3] [--occt-points 2000] [--out docs/benchmarks.md]

Surfaces: the 20 x 20 bicubic rational reference (``bench/reference.py``), a sphere octant, a torus, a
bicubic Coons patch and a B-spline from interpolation (built-in examples). Point sets, seeded: ``near``
(surface points moved along random directions by up to 1 % of the surface's size: what ``/v1/compare``
projects) and ``box`` (uniform in the control box grown by 30 % on every side). For 10³, 10⁴ and 10⁵ points
(``--quick``: 10³ and 10⁴), ``project(surface, points)`` is timed whole (conversion, cell hierarchy, search;
one thread, median of ``--repeat``) and the hierarchy alone. OCCT is timed one Python call per point on the
first ``--occt-points`` points of each set (on every patch of the exact conversion, the nearest kept) and
scaled to the count; on those points the table says how often OCCT's foot is farther than surfbridge's by more
than 1e-9 relative (a local minimum, or no answer) and by how much at most. BLAS and numba pinned to one
thread. The section "Projection" of ``--out`` is replaced.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path
from typing import Any

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
from reference import reference_surface  # noqa: E402  (bench/ is on the path)

from surfbridge.converters.examples import example  # noqa: E402
from surfbridge.converters.occt.analysis import project_points  # noqa: E402
from surfbridge.converters.ops import project as _project_module  # noqa: E402
from surfbridge.converters.ops.project import hierarchy_of, project  # noqa: E402
from surfbridge.schema import build  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
HEADING = "## Projection"


def surfaces() -> dict[str, Any]:
    """The benchmark's surfaces by name."""
    return {
        "reference 20x20 bicubic rational": reference_surface(),
        "sphere octant": build(example("sphere_octant")),
        "torus": build(example("torus_7")),
        "Coons bicubic": build(example("coons_bicubic_tv72")),
        "interpolation B-spline": build(example("interpolation_wavy_bspline")),
    }


def points(surface: Any, kind: str, n: int, seed: int) -> np.ndarray:
    """``n`` query points of the set ``kind`` ("near" or "box", see the module's docstring)."""
    rng = np.random.default_rng(seed)
    size = surface.size()
    if kind == "near":
        (u0, u1), (v0, v1) = surface.domain()
        base = surface.evaluate(rng.uniform(u0, u1, n), rng.uniform(v0, v1, n), 0)["points"]
        d = rng.normal(size=(n, 3))
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        return base + d * rng.uniform(0.0, 0.01 * size, (n, 1))
    cp = surface.control_points().reshape(-1, 3)
    lo, hi = cp.min(axis=0), cp.max(axis=0)
    return rng.uniform(lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo), (n, 3))


def _median(fn: Any, repeat: int, cold: bool = True) -> tuple[float, Any]:
    """Median wall-clock of ``fn``; ``cold``: the per-process table of prepared surfaces emptied before each call
    (conversion and hierarchy included), else filled by a first untimed call (the search alone)."""
    out = None
    times = []
    if not cold:
        out = fn()
    for _ in range(repeat):
        if cold:
            _project_module._CACHE.clear()
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), out


def _occt(surface: Any, pts: np.ndarray) -> tuple[float, np.ndarray]:
    """OCCT per point on every patch of the exact conversion: (seconds, nearest distance per point)."""
    patches = surface.to_bspline().patches
    best = np.full(pts.shape[0], np.inf)
    t = time.perf_counter()
    for patch in patches:
        d = project_points(patch, pts)["distances"]
        best = np.fmin(best, d)
    return time.perf_counter() - t, best


def run(quick: bool, repeat: int = 3, occt_points: int = 2000) -> list[dict[str, Any]]:
    """The table's rows (see the module's docstring)."""
    counts = [1_000, 10_000] if quick else [1_000, 10_000, 100_000]
    project(surfaces()["sphere octant"], np.zeros((4, 3)))  # compile or load the kernels once
    rows = []
    for name, s in surfaces().items():
        hier_s, _ = _median(lambda s=s: hierarchy_of(s.to_bspline().patches), repeat)
        for kind in ("near", "box"):
            pts_all = points(s, kind, counts[-1], 11)
            m = min(occt_points, counts[-1])
            occt_s, occt_d = _occt(s, pts_all[:m])
            ours = project(s, pts_all[:m]).distances
            worse = ~(occt_d <= ours * (1 + 1e-9) + 1e-12 * s.size())
            excess = (occt_d - ours)[worse & np.isfinite(occt_d)]
            for n in counts:
                sec, r = _median(lambda s=s, n=n, p=pts_all: project(s, p[:n]), repeat)
                warm, _ = _median(lambda s=s, n=n, p=pts_all: project(s, p[:n]), repeat, cold=False)
                rows.append(
                    {
                        "surface": name,
                        "points": kind,
                        "count": n,
                        "surfbridge_s": sec,
                        "cached_s": warm,
                        "hierarchy_s": hier_s,
                        "us_per_point": 1e6 * sec / n,
                        "occt_s": occt_s * n / m,
                        "occt_measured": m,
                        "ratio": occt_s * n / m / sec,
                        "occt_farther": int(worse.sum()),
                        "occt_none": int((~np.isfinite(occt_d)).sum()),
                        "occt_max_excess": float(excess.max()) if excess.size else 0.0,
                        "method": r.method,
                    }
                )
    s = surfaces()["sphere octant"]  # focal points: the centre, where every point of the octant is a foot
    centre = np.zeros((1000, 3))
    sec, r = _median(lambda: project(s, centre), repeat)
    warm, _ = _median(lambda: project(s, centre), repeat, cold=False)
    assert np.abs(r.distances - 1.0).max() < 1e-12  # the radius
    occt_s, occt_d = _occt(s, centre[:100])
    rows.append({
        "surface": "sphere octant", "points": "centre", "count": 1000, "surfbridge_s": sec, "cached_s": warm,
        "hierarchy_s": _median(lambda: hierarchy_of(s.to_bspline().patches), repeat)[0],
        "us_per_point": 1e6 * sec / 1000,
        "occt_s": occt_s * 10, "occt_measured": 100, "ratio": occt_s * 10 / sec,
        "occt_farther": int((~(occt_d <= 1.0 + 1e-9)).sum()), "occt_none": int((~np.isfinite(occt_d)).sum()),
        "occt_max_excess": float(np.nan_to_num(occt_d - 1.0, posinf=0.0).max()), "method": r.method,
    })
    return rows


def section(rows: list[dict[str, Any]], took: float) -> str:
    """The markdown section of ``docs/benchmarks.md``."""
    lines = [
        HEADING,
        "",
        "`project(surface, points)` (global closest points: compiled branch and bound on the exact Bézier pieces,",
        "then Newton; one thread, median wall-clock, conversion and cell hierarchy included; `cached s`: the same",
        "call again in the process, the surface's hierarchy kept by `project.prepared`) against OCCT's",
        "`GeomAPI_ProjectPointOnSurf` one Python call per point (timed on the first points of each set and scaled;",
        "each conversion patch, nearest kept). `OCCT farther` counts, on those points, OCCT's answers farther than",
        "surfbridge's by more than 1e-9 relative (a local minimum, or none found: OCCT answers the orthogonal",
        "projections, so a foot on the boundary of the domain is missed), and the largest excess among the found.",
        "`centre`: 1,000 points at the sphere octant's centre (every point of the octant is a foot; distance 1",
        "checked). Command: `.venv/bin/python bench/project.py`.",
        "",
        "| surface | points | count | surfbridge s | µs / point | of which hierarchy s | cached s | OCCT s (scaled) |"
        " OCCT / surfbridge | OCCT farther | OCCT max excess |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(
            f"| {r['surface']} | {r['points']} | {r['count']:,} | {r['surfbridge_s']:.3f} | {r['us_per_point']:.1f} |"
            f" {r['hierarchy_s']:.3f} | {r['cached_s']:.3f} | {r['occt_s']:.2f} | {r['ratio']:.1f} |"
            f" {r['occt_farther']} / {r['occt_measured']} ({r['occt_none']} none) | {r['occt_max_excess']:.2e} |"
        )
    lines += ["", f"({took:.0f} s for this section)", ""]
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--occt-points", type=int, default=2000)
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks.md")
    a = ap.parse_args()
    t = time.perf_counter()
    rows = run(a.quick, a.repeat, a.occt_points)
    text = section(rows, time.perf_counter() - t)
    sys.path.insert(0, str(ROOT / "bench"))
    from run_all import replace_section

    replace_section(a.out, HEADING, text)
    sys.stdout.write(text)


if __name__ == "__main__":
    main()
