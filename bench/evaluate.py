"""Evaluation speed: surfbridge's compiled evaluator against OCCT, splipy and geomdl, in the same run.

    .venv/bin/python bench/evaluate.py [--quick] [--repeat 7] [--occt-points 20000] [--geomdl-points 2000]
                                       [--cold]

The surface is the reference of the performance issue: a bicubic rational NURBS with 20 x 20 poles.
Three workloads: a 1000 x 1000 grid of points, 1M scattered parameters, and the grid with first
derivatives and unit normals (``--quick``: 200 x 200 and 40 000). OCCT has no many-points evaluator
reachable from Python (OCP exposes ``Geom_BSplineSurface::D0/D1`` and ``BSplSLib::D0/D1`` one point per
call), so it is timed one Python call per point on a subset of points and scaled, and geomdl (pure
Python) likewise; such rows say ``measured_points < points``. splipy (if installed) evaluates whole
grids and arrays in one call. Every implementation is checked against surfbridge's values first.
The surfbridge rows are timed again in a fresh process with the service workers' allocator setting
(``surfbridge, service worker memory``: freed memory stays mapped between calls; ``service/pool.py``).
BLAS and numba are pinned to one thread (the service parallelizes by process). Median, min and max
of the repeats; wall-clock time. ``--cold`` also times the first call in a fresh process with the
kernels' cache present and with an empty cache (compilation).

``run(quick)`` returns the rows for a bench runner: workload, implementation, median_s, min_s, max_s,
points, measured_points.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from typing import Any

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402
from reference import reference_surface  # noqa: E402  (bench/ is on the path)

from surfbridge.converters.core.bspline import BSplineSurface  # noqa: E402

GRID, SCATTERED, NORMALS = "grid points", "scattered points", "grid points + D1 + normals"


def _times(fn: Callable[[], Any], repeat: int) -> list[float]:
    """Wall-clock seconds of ``repeat`` calls, after one untimed call (first-call set-up is not counted)."""
    fn()
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def _row(workload: str, impl: str, times: list[float], points: int, measured: int | None = None) -> dict[str, Any]:
    scale = points / (measured or points)
    return {
        "workload": workload,
        "implementation": impl,
        "median_s": statistics.median(times) * scale,
        "min_s": min(times) * scale,
        "max_s": max(times) * scale,
        "points": points,
        "measured_points": measured or points,
    }


def _check(name: str, got: np.ndarray, ref: np.ndarray, size: float) -> None:
    err = float(np.abs(np.asarray(got) - ref).max()) / size
    if not err < 1e-9:
        raise AssertionError(f"{name} disagrees with surfbridge: max error {err:.2e} x size")


def _splipy(s: BSplineSurface) -> Any:
    """The same surface as a splipy Surface (homogeneous control points, u index fastest)."""
    import splipy

    uf, vf = s.flat_knots()
    bu = splipy.BSplineBasis(s.u_degree + 1, uf)
    bv = splipy.BSplineBasis(s.v_degree + 1, vf)
    cp = s.homogeneous().transpose(1, 0, 2).reshape(-1, 4)
    return splipy.Surface(bu, bv, cp, rational=True)


def _geomdl(s: BSplineSurface) -> Any:
    from geomdl import NURBS

    g = NURBS.Surface()
    g.degree_u, g.degree_v = s.u_degree, s.v_degree
    nu, nv = s.shape
    g.ctrlpts_size_u, g.ctrlpts_size_v = nu, nv
    g.ctrlptsw = s.homogeneous().reshape(-1, 4).tolist()  # v index fastest
    uf, vf = s.flat_knots()
    g.knotvector_u, g.knotvector_v = uf.tolist(), vf.tolist()
    return g


def run(
    quick: bool = False, repeat: int | None = None, occt_points: int | None = None, geomdl_points: int | None = None
) -> list[dict[str, Any]]:
    """Time every implementation on the three workloads; rows as described in the module docstring."""
    from surfbridge.converters.core import _kernels

    repeat = repeat or (3 if quick else 7)
    occt_points = occt_points or (2_000 if quick else 20_000)
    geomdl_points = geomdl_points or (200 if quick else 2_000)
    s, g, u, v = _workload(quick)
    size = s.size()
    n_grid, n_sc = g.size, u.size
    n_pts = n_grid * n_grid
    _kernels.warm()
    rows: list[dict[str, Any]] = []

    # surfbridge: the compiled span-wise kernels
    ref_grid = s.evaluate_grid(g, g)["points"]
    ref_sc = s.evaluate(u, v)["points"]
    ref_n = s.evaluate_grid(g, g, 1, normals=True)
    rows.extend(_surfbridge_rows("surfbridge", s, g, u, v, repeat))
    rows.extend(worker_memory(quick, repeat))

    # OCCT in C++, every point (when the system has OCCT's headers)
    rows.extend(occt_cpp(s, g, u, v, max(3, repeat // 2), (ref_grid, ref_sc, ref_n["normals"])))

    # OCCT, one Python call per point, on a subset
    try:
        from surfbridge.converters import occt
    except ImportError:  # pragma: no cover - OCP is a dependency
        occt = None  # type: ignore[assignment]
    if occt is not None:
        geom = occt.to_geom(s)
        k = min(occt_points, n_sc)
        gu, gv = (a.ravel()[:k] for a in np.meshgrid(g, g, indexing="ij"))
        _check("OCCT", occt.evaluate(geom, gu, gv, 0)[:, 0, 0], ref_grid.reshape(-1, 3)[:k], size)
        _check("OCCT normals", occt.normals(geom, gu, gv), ref_n["normals"].reshape(-1, 3)[:k], 1.0)
        reps = max(3, repeat // 2)
        rows.append(
            _row(GRID, "OCCT per point from Python", _times(lambda: occt.evaluate(geom, gu, gv, 0), reps), n_pts, k)
        )
        rows.append(
            _row(
                SCATTERED,
                "OCCT per point from Python",
                _times(lambda: occt.evaluate(geom, u[:k], v[:k], 0), reps),
                n_sc,
                k,
            )
        )

        def d1_normals() -> None:
            occt.evaluate(geom, gu, gv, 1)
            occt.normals(geom, gu, gv)

        rows.append(_row(NORMALS, "OCCT per point from Python", _times(d1_normals, reps), n_pts, k))

    # splipy: whole grids / arrays in one call
    try:
        sp = _splipy(s)
    except ImportError:
        sp = None
    if sp is not None:
        _check("splipy", sp(g, g), ref_grid, size)
        _check("splipy scattered", sp(u[:1000], v[:1000], tensor=False), ref_sc[:1000], size)
        _check("splipy normals", sp.normal(g, g), ref_n["normals"], 1.0)
        rows.append(_row(GRID, "splipy", _times(lambda: sp(g, g), repeat), n_pts))
        rows.append(_row(SCATTERED, "splipy", _times(lambda: sp(u, v, tensor=False), max(1, repeat // 2)), n_sc))

        def sp_normals() -> None:
            sp(g, g)
            sp.derivative(g, g, d=(1, 0))
            sp.derivative(g, g, d=(0, 1))
            sp.normal(g, g)

        rows.append(_row(NORMALS, "splipy", _times(sp_normals, max(1, repeat // 2)), n_pts))

    # geomdl: pure Python, a subset of points, extrapolated
    try:
        gd = _geomdl(s)
    except ImportError:
        gd = None
    if gd is not None:
        k = min(geomdl_points, n_sc)
        pairs = list(zip(u[:k].tolist(), v[:k].tolist(), strict=True))
        _check("geomdl", np.array(gd.evaluate_list(pairs)), ref_sc[:k], size)
        gpairs = [(a, b) for a in g for b in g][:k]
        rows.append(_row(GRID, "geomdl (subset, extrapolated)", _times(lambda: gd.evaluate_list(gpairs), 1), n_pts, k))
        rows.append(
            _row(SCATTERED, "geomdl (subset, extrapolated)", _times(lambda: gd.evaluate_list(pairs), 1), n_sc, k)
        )
        from geomdl import operations

        def gd_normals() -> None:
            for a, b in gpairs:
                gd.derivatives(a, b, 1)
                operations.normal(gd, (a, b))

        rows.append(_row(NORMALS, "geomdl (subset, extrapolated)", _times(gd_normals, 1), n_pts, k))
    return rows


WORKER = "surfbridge, service worker memory"
CPP = "OCCT in C++ (GeomAdaptor_Surface, no Python)"
_CPP_SOURCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "occt_cpp", "surface_eval.cpp")


def _occt_cpp_version() -> str | None:
    """OCCT's version from its installed headers (None without them)."""
    try:
        with open("/usr/include/opencascade/Standard_Version.hxx", encoding="utf-8") as f:
            text = f.read()
    except OSError:
        return None
    import re

    m = re.search(r'#define\s+OCC_VERSION_COMPLETE\s+"([^"]+)"', text)
    return m.group(1) if m else "unknown"


def occt_cpp(
    s: BSplineSurface, g: np.ndarray, u: np.ndarray, v: np.ndarray, repeat: int, refs: tuple[np.ndarray, ...]
) -> list[dict[str, Any]]:
    """OCCT's evaluator timed in C++ (bench/occt_cpp/surface_eval.cpp, built here with g++ against the
    system's OCCT headers and libraries, e.g. Debian's libocct-*-dev), on the same surface and
    parameters; its points and normals are checked against surfbridge's first. No rows when g++ or
    the headers are missing."""
    version = _occt_cpp_version()
    if version is None or shutil.which("g++") is None:
        return []
    ref_grid, ref_sc, ref_normals = refs
    size = s.size()
    with tempfile.TemporaryDirectory(prefix="surfbridge-occt-cpp-") as tmp:
        exe = os.path.join(tmp, "surface_eval")
        subprocess.run(
            ["g++", "-O2", "-std=c++17", "-I/usr/include/opencascade", _CPP_SOURCE, "-o", exe]
            + ["-lTKG3d", "-lTKMath", "-lTKernel"],
            check=True,
            capture_output=True,
        )
        uk, vk = np.asarray(s.u_knots, float), np.asarray(s.v_knots, float)
        um, vm = np.asarray(s.u_mults, float), np.asarray(s.v_mults, float)
        w = np.ones(s.poles.shape[:2]) if s.weights is None else np.asarray(s.weights, float)
        head = [s.u_degree, s.v_degree, *s.poles.shape[:2], uk.size, vk.size]
        data = np.concatenate(
            [np.array(head, float), uk, um, vk, vm, np.asarray(s.poles, float).ravel(), w.ravel()]
            + [np.array([g.size], float), g, np.array([u.size], float), u, v]
        )
        src, dst = os.path.join(tmp, "in.bin"), os.path.join(tmp, "out.bin")
        data.astype("<f8").tofile(src)
        out = subprocess.run([exe, src, dst, str(repeat)], check=True, capture_output=True, text=True)
        got = np.fromfile(dst, dtype="<f8")
    n_grid, n_sc = g.size * g.size, u.size
    _check("OCCT C++", got[: 3 * n_grid].reshape(g.size, g.size, 3), ref_grid, size)
    _check("OCCT C++ scattered", got[3 * n_grid : 3 * (n_grid + n_sc)].reshape(-1, 3), ref_sc, size)
    _check("OCCT C++ normals", got[3 * (n_grid + n_sc) :].reshape(g.size, g.size, 3), ref_normals, 1.0)
    label = f"{CPP}, OCCT {version}"
    rows = []
    for line in out.stdout.splitlines():
        name, med, lo, hi = line.split()
        workload, points = {"grid": (GRID, n_grid), "scattered": (SCATTERED, n_sc), "normals": (NORMALS, n_grid)}[name]
        rows.append(
            {
                "workload": workload,
                "implementation": label,
                "median_s": float(med),
                "min_s": float(lo),
                "max_s": float(hi),
                "points": points,
                "measured_points": points,
            }
        )
    return rows


def _worker_rows(quick: bool, repeat: int) -> list[dict[str, Any]]:
    """The three surfbridge workloads after ``service.pool.keep_freed_memory()`` (this process only)."""
    from surfbridge.converters.core import _kernels
    from surfbridge.service.pool import keep_freed_memory

    if not keep_freed_memory():  # pragma: no cover - not glibc
        return []
    _kernels.warm()
    return _surfbridge_rows(WORKER, *_workload(quick), repeat)


def _workload(quick: bool) -> tuple[BSplineSurface, np.ndarray, np.ndarray, np.ndarray]:
    """The reference surface, the grid's parameters (one axis) and the scattered (u, v)."""
    n_grid = 200 if quick else 1000
    n_sc = 40_000 if quick else 1_000_000
    rng = np.random.default_rng(1)
    u, v = rng.uniform(size=n_sc), rng.uniform(size=n_sc)
    return reference_surface(), np.linspace(0.0, 1.0, n_grid), u, v


def _surfbridge_rows(
    impl: str, s: BSplineSurface, g: np.ndarray, u: np.ndarray, v: np.ndarray, repeat: int
) -> list[dict[str, Any]]:
    """surfbridge on the three workloads."""
    n_pts = g.size * g.size
    return [
        _row(GRID, impl, _times(lambda: s.evaluate_grid(g, g), repeat), n_pts),
        _row(SCATTERED, impl, _times(lambda: s.evaluate(u, v), repeat), u.size),
        _row(NORMALS, impl, _times(lambda: s.evaluate_grid(g, g, 1, normals=True), repeat), n_pts),
    ]


def worker_memory(quick: bool, repeat: int) -> list[dict[str, Any]]:
    """The surfbridge rows again in a fresh process with the service workers' allocator setting (freed
    memory stays mapped, so answers are written into pages already mapped; ``service/pool.py``). A
    separate process, so that no other row of the run sees the setting."""
    code = (
        "import json, sys; sys.path.insert(0, 'bench'); import evaluate; "
        f"print(json.dumps(evaluate._worker_rows({quick!r}, {repeat!r})))"
    )
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=root)
    import json

    rows: list[dict[str, Any]] = json.loads(out.stdout.strip().splitlines()[-1])
    return rows


def cold_start() -> list[dict[str, Any]]:
    """First evaluation in a fresh process: the kernels' cache present, and an empty cache (compiling).

    The empty cache is a fresh NUMBA_CACHE_DIR (numba looks there before the cache beside the module).
    """
    code = (
        "import time; t = time.perf_counter(); from surfbridge.converters.core import _kernels; _kernels.warm(); "
        "print(time.perf_counter() - t)"
    )
    rows = []
    with tempfile.TemporaryDirectory(prefix="surfbridge-numba-") as empty:
        for label, env in (
            ("kernel load, cache present", {}),
            ("kernel compile, empty cache", {"NUMBA_CACHE_DIR": empty}),
        ):
            t0 = time.perf_counter()
            out = subprocess.run(
                [sys.executable, "-c", code], capture_output=True, text=True, check=True, env={**os.environ, **env}
            )
            wall = time.perf_counter() - t0
            inner = float(out.stdout.strip().splitlines()[-1])
            rows.append(
                {
                    "workload": "cold start (import + warm)",
                    "implementation": label,
                    "median_s": inner,
                    "min_s": inner,
                    "max_s": wall,
                    "points": 0,
                    "measured_points": 0,
                }
            )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=None)
    ap.add_argument("--occt-points", type=int, default=None)
    ap.add_argument("--geomdl-points", type=int, default=None)
    ap.add_argument("--cold", action="store_true", help="also time the first call in a fresh process")
    a = ap.parse_args()
    rows = run(a.quick, a.repeat, a.occt_points, a.geomdl_points)
    from surfbridge.converters import occt

    print(f"surface: bicubic rational NURBS 20x20 poles; OCCT {occt.occt_version()}; numpy {np.__version__}")
    print("OCCT many-points evaluator from Python: none exposed by OCP (D0/D1 one point per call)")
    ours = {r["workload"]: r["median_s"] for r in rows if r["implementation"] == "surfbridge"}
    print(f"{'workload':<28}{'implementation':<31}{'points':>9}{'median':>13}{'min':>13}{'max':>13}{'ratio':>10}")
    for r in rows:
        sub = "" if r["measured_points"] == r["points"] else f"  (measured on {r['measured_points']})"
        print(
            f"{r['workload']:<28}{r['implementation']:<31}{r['points']:>9}{r['median_s'] * 1e3:>10.1f} ms"
            f"{r['min_s'] * 1e3:>10.1f} ms{r['max_s'] * 1e3:>10.1f} ms{r['median_s'] / ours[r['workload']]:>9.1f}x{sub}"
        )
    print("ratio: median time / surfbridge's median on the same workload")
    if a.cold:
        for r in cold_start():
            print(f"{r['implementation']:<40} {r['median_s']:.2f} s in the process ({r['max_s']:.2f} s with start-up)")


if __name__ == "__main__":
    main()
