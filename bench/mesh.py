"""Meshing: the native certified mesher vs OCCT's BRepMesh, same cases, same independent measurement.

    .venv/bin/python bench/mesh.py [--quick] [--repeat 7]

Cases: the reference of the performance issue (bicubic rational NURBS, 20 x 20 poles, deflection
1e-3), the rational hemisphere, the 9-point torus and the 8-patch sphere (deflection 1e-3 x size).
For each mesher: wall time (median / min / max of --repeat runs; both meshers timed alternately in
one loop, so they share the machine's load), triangles, the stated bound (native only) and the max
deviation measured independently: every triangle is sampled on a barycentric lattice and each
sample is projected onto the exact patch by Newton's method on the squared distance, started from
the sample's interpolated (u, v) (OCCT's UV nodes for BRepMesh) and again from the nearest point of
a dense 400 x 400 grid of the patch (scipy's KD-tree); the smaller figure is kept, an upper bound
of the true distance. The native mesher is also run at the deflection whose measured deviation is
no larger than BRepMesh's (rescaled from the first run), which is the triangle comparison of the
issue. Prints a markdown table; ``run(quick)`` returns the rows for a bench runner.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable, Sequence
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
from reference import reference_surface  # noqa: E402  (bench/ is on the path)

from surfbridge.converters.core.bspline import BSplineSurface  # noqa: E402
from surfbridge.converters.examples import example  # noqa: E402
from surfbridge.converters.meshing import mesher  # noqa: E402
from surfbridge.schema import build  # noqa: E402


def cases(quick: bool) -> list[tuple[str, list[BSplineSurface], float]]:
    out: list[tuple[str, list[BSplineSurface], float]] = [
        ("reference 20x20 bicubic rational", [reference_surface()], 1e-3)
    ]
    for name in ("hemisphere", "torus_9", "sphere_octants"):
        s = build(example(name))
        out.append((name, list(s.to_bspline().patches), 1e-3 * s.size()))
    return out[:2] if quick else out


# ------------------------------------------------------------------ independent measurement
def _lattice(n: int) -> np.ndarray:
    """Barycentric points i/n, j/n, k/n of a triangle without its corners: (k, 3)."""
    pts = [(i / n, j / n, (n - i - j) / n) for i in range(n + 1) for j in range(n + 1 - i)]
    return np.array([p for p in pts if max(p) < 1.0])


def project(s: BSplineSurface, x: np.ndarray, u: np.ndarray, v: np.ndarray, iters: int = 8) -> np.ndarray:
    """Distance from points x to patch s by Newton on |S(u, v) - x|², from (u, v); the best found."""
    (u0, u1), (v0, v1) = s.domain()
    best = np.full(x.shape[0], np.inf)
    for _ in range(iters + 1):
        d = s.derivatives(u, v, 2)
        r = d[:, 0, 0] - x
        best = np.minimum(best, np.linalg.norm(r, axis=1))
        su, sv = d[:, 1, 0], d[:, 0, 1]
        g = np.stack([(su * r).sum(1), (sv * r).sum(1)], axis=1)
        a = (su * su).sum(1) + (d[:, 2, 0] * r).sum(1)
        b = (su * sv).sum(1) + (d[:, 1, 1] * r).sum(1)
        c = (sv * sv).sum(1) + (d[:, 0, 2] * r).sum(1)
        det = a * c - b * b
        gn = (a > 0) & (det > 0)
        # Gauss-Newton where the full Hessian is not positive definite
        a = np.where(gn, a, (su * su).sum(1))
        b = np.where(gn, b, (su * sv).sum(1))
        c = np.where(gn, c, (sv * sv).sum(1))
        det = a * c - b * b
        det = np.where(np.abs(det) > 1e-300, det, 1e-300)
        du = -(c * g[:, 0] - b * g[:, 1]) / det
        dv = -(a * g[:, 1] - b * g[:, 0]) / det
        u = u + du
        v = v + dv
        u = u if s.u_periodic else np.clip(u, u0, u1)
        v = v if s.v_periodic else np.clip(v, v0, v1)
    return best


def _seeds(s: BSplineSurface, x: np.ndarray, n: int = 400) -> tuple[np.ndarray, np.ndarray] | None:
    """(u, v) of the nearest point of a dense n x n parameter grid (None without scipy)."""
    try:
        from scipy.spatial import cKDTree
    except ImportError:  # pragma: no cover - scipy comes with trimesh's optional extras
        return None
    (u0, u1), (v0, v1) = s.domain()
    us, vs = np.linspace(u0, u1, n), np.linspace(v0, v1, n)
    grid = s.derivatives_grid(us, vs, 0)[:, :, 0, 0].reshape(-1, 3)
    _, idx = cKDTree(grid).query(x)
    return us[idx // n], vs[idx % n]


def deviation(
    patches: Sequence[BSplineSurface],
    vertices: np.ndarray,
    triangles: np.ndarray,
    tri_patch: np.ndarray,
    corner_uv: np.ndarray,
    n: int = 4,
) -> dict[str, float]:
    """Max distance of lattice points of every triangle to the surface (closest point) and to the
    surface point with the interpolated parameters (what the native bound certifies)."""
    lam = _lattice(n)
    closest = 0.0
    same = 0.0
    for k, s in enumerate(patches):
        sel = np.flatnonzero(tri_patch == k)
        if sel.size == 0:
            continue
        for c in range(0, sel.size, 20000):
            t = sel[c : c + 20000]
            x = np.einsum("pi,tic->tpc", lam, vertices[triangles[t]]).reshape(-1, 3)
            uv = np.einsum("pi,tic->tpc", lam, corner_uv[t]).reshape(-1, 2)
            pts = s.derivatives(uv[:, 0], uv[:, 1], 0)[:, 0, 0]
            same = max(same, float(np.linalg.norm(pts - x, axis=1).max()))
            dist = project(s, x, uv[:, 0].copy(), uv[:, 1].copy())
            seed = _seeds(s, x)
            if seed is not None:
                dist = np.minimum(dist, project(s, x, seed[0], seed[1]))
            closest = max(closest, float(dist.max()))
    return {"closest": closest, "same_parameter": same}


def _face_patches(patches: Sequence[BSplineSurface], m: Any) -> np.ndarray:
    """Patch index of each BRepMesh triangle: the patch that reproduces its face's nodes from their UV."""
    face_index = m.metadata["face_index"]
    uv = np.asarray(m.visual.uv)
    out = np.empty(m.faces.shape[0], dtype=np.int64)
    for f in np.unique(face_index):
        tri = m.faces[face_index == f]
        vid = np.unique(tri)[:50]
        err = []
        for s in patches:
            try:
                uu, vv = s.check_params(uv[vid, 0], uv[vid, 1], clamp=True)
                err.append(float(np.abs(s.derivatives(uu, vv, 0)[:, 0, 0] - m.vertices[vid]).max()))
            except Exception:  # noqa: BLE001 - a patch whose domain does not hold these UVs
                err.append(np.inf)
        out[face_index == f] = int(np.argmin(err))
    return out


def timed(fn: Callable[[], Any], repeat: int) -> tuple[Any, list[float]]:
    out = []
    res = None
    for _ in range(repeat):
        t = time.perf_counter()
        res = fn()
        out.append(time.perf_counter() - t)
    return res, out


def _row(
    case: str,
    name: str,
    defl: float,
    times: list[float],
    tris: int,
    bound: float | None,
    dev: dict[str, float],
    watertight: str,
) -> dict[str, Any]:
    return {
        "case": case,
        "mesher": name,
        "linear_deflection": defl,
        "ms_median": 1e3 * statistics.median(times),
        "ms_min": 1e3 * min(times),
        "ms_max": 1e3 * max(times),
        "triangles": tris,
        "bound": bound,
        "measured_max_deviation": dev["closest"],
        "same_parameter_deviation": dev["same_parameter"],
        "free_edges": watertight,
    }


def run(quick: bool = False, repeat: int | None = None) -> list[dict[str, Any]]:
    """Rows: one per (case, mesher): times, triangles, bound, measured deviations, free edges."""
    from surfbridge.converters import occt

    repeat = repeat or (3 if quick else 7)
    lattice = 3 if quick else 4
    rows: list[dict[str, Any]] = []
    for case, patches, defl in cases(quick):
        shape = occt.make_shape(patches, sew=True)
        t_b: list[float] = []
        t_n: list[float] = []
        bm = nm = None
        for _ in range(repeat):  # interleaved: both meshers see the same machine load
            res, t = timed(lambda: occt.mesh(shape, defl, 0.5), 1)  # noqa: B023
            bm, t_b = res, t_b + t
            res, t = timed(lambda: mesher.mesh_patches(patches, defl), 1)  # noqa: B023
            nm, t_n = res, t_n + t
        assert bm is not None and nm is not None
        bpatch = _face_patches(patches, bm)
        dev_b = deviation(patches, bm.vertices, bm.faces, bpatch, np.asarray(bm.visual.uv)[bm.faces], lattice)
        fe_b = mesher.free_edges(bm.faces)
        rows.append(_row(case, "brepmesh", defl, t_b, int(bm.faces.shape[0]), None, dev_b, f"{fe_b[0]}"))
        dev_n = deviation(patches, nm.vertices, nm.faces, nm.metadata["face_index"], nm.metadata["corner_uv"], lattice)
        rows.append(
            _row(
                case,
                "native",
                defl,
                t_n,
                int(nm.faces.shape[0]),
                nm.metadata["bound"],
                dev_n,
                f"{mesher.free_edges(nm.faces)[0]}",
            )
        )
        # the native mesher at BRepMesh's measured deviation: rescale the deflection (chord error ~ deflection)
        scaled = defl * dev_b["closest"] / max(dev_n["closest"], 1e-300) * 0.97
        for _ in range(3):
            nm2, t_n2 = timed(lambda: mesher.mesh_patches(patches, scaled), repeat)  # noqa: B023
            dev_n2 = deviation(
                patches, nm2.vertices, nm2.faces, nm2.metadata["face_index"], nm2.metadata["corner_uv"], lattice
            )
            if dev_n2["closest"] <= dev_b["closest"]:
                break
            scaled *= 0.95 * dev_b["closest"] / dev_n2["closest"]
        rows.append(
            _row(
                case,
                "native at brepmesh's measured deviation",
                scaled,
                t_n2,
                int(nm2.faces.shape[0]),
                nm2.metadata["bound"],
                dev_n2,
                f"{mesher.free_edges(nm2.faces)[0]}",
            )
        )
    return rows


def table(rows: list[dict[str, Any]]) -> str:
    head = (
        "| case | mesher | deflection | ms median (min-max) | triangles | stated bound | measured max dev "
        "| same-param dev | free edges |"
    )
    out = [head, "|" + "---|" * 9]
    for r in rows:
        bound = "-" if r["bound"] is None else f"{r['bound']:.3e}"
        out.append(
            f"| {r['case']} | {r['mesher']} | {r['linear_deflection']:.3e} | {r['ms_median']:.1f} "
            f"({r['ms_min']:.1f}-{r['ms_max']:.1f}) | {r['triangles']} | {bound} | {r['measured_max_deviation']:.3e} "
            f"| {r['same_parameter_deviation']:.3e} | {r['free_edges']} |"
        )
    return "\n".join(out)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeat", type=int, default=None)
    a = ap.parse_args()
    from surfbridge.converters import occt

    rows = run(a.quick, a.repeat)
    print(f"OCCT {occt.occt_version()}; numpy {np.__version__}; BRepMesh angular deflection 0.5")
    print(table(rows))


if __name__ == "__main__":
    main()
