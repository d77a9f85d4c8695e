"""The native certified mesher on trimmed faces: closed-form areas of holed faces, every mesh point (vertices,
centroids, edge midpoints) within the stated bound of the surface at its parameters, no triangle in a hole,
watertight solids, fallbacks reported, and the HTTP export through it."""

from __future__ import annotations

import io
import json
import math
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
import trimesh
from fastapi.testclient import TestClient

from surfbridge.converters.meshing.mesher import free_edges
from surfbridge.converters.meshing.trimmed import ModelMesh, mesh_model
from surfbridge.schema import build_model

from .test_model import SQUARE, circle
from .test_models_service import box
from .test_realworld import REALWORLD, _require_corpus

R = 0.25
#: a curved Bézier patch over [0, 1]² (a saddle with a bump), degree 3 x 2.
BUMP = {
    "kind": "bezier",
    "poles": [
        [[0.0, y, 0.3 * (x - 0.5) * (y - 0.5) + (0.4 if 0 < x < 3 and y == 1 else 0.0)] for y in range(3)]
        for x in range(4)
    ],
}
for _x in range(4):
    for _y in range(3):
        BUMP["poles"][_x][_y][0] = _x / 3.0
        BUMP["poles"][_x][_y][1] = _y / 2.0


def holed(surface: dict[str, Any], holes: list[tuple[float, float, float]]) -> dict[str, Any]:
    face = {
        "surface": json.loads(json.dumps(surface)),
        "holes": [{"curves": [circle(cx, cy, r)]} for cx, cy, r in holes],
    }
    return {"bodies": [{"kind": "faces", "faces": [face]}]}


def area(v: np.ndarray, t: np.ndarray) -> float:
    return 0.5 * float(np.linalg.norm(np.cross(v[t[:, 1]] - v[t[:, 0]], v[t[:, 2]] - v[t[:, 0]]), axis=1).sum())


def deviations(model: Any, mm: ModelMesh) -> float:
    """The largest |mesh point - S(its parameters)| / bound over vertices, triangle centroids and edge midpoints."""
    worst = 0.0
    for fm in mm.faces:
        s = model.bodies[fm.metadata["body"]].faces[fm.metadata["face"]].surface
        uv, v, t = np.asarray(fm.visual.uv), np.asarray(fm.vertices), np.asarray(fm.faces)
        pts = [(uv, v)]
        pts.append((uv[t].mean(axis=1), v[t].mean(axis=1)))
        for a, b in ((0, 1), (1, 2), (2, 0)):
            pts.append((0.5 * (uv[t[:, a]] + uv[t[:, b]]), 0.5 * (v[t[:, a]] + v[t[:, b]])))
        for p, x in pts:
            ref = s.derivatives(p[:, 0].copy(), p[:, 1].copy(), 0)[:, 0, 0]
            worst = max(worst, float(np.linalg.norm(ref - x, axis=1).max()) / mm.bound)
    return worst


@pytest.mark.parametrize("d", [1e-2, 1e-3, 1e-4])
def test_a_plate_with_a_circular_hole_has_the_closed_form_area(d: float) -> None:
    model = build_model(holed(SQUARE, [(0.5, 0.5, R)]))
    mm = mesh_model(model, d)
    assert mm.fallback == () and mm.bound <= d
    (fm,) = mm.faces
    exact = 1.0 - math.pi * R**2
    # the loop polygon is inscribed in the circle: the area is larger, by at most the perimeter x the sagitta
    err = area(fm.vertices, fm.faces) - exact
    assert 0.0 < err <= 2 * math.pi * R * d, (d, err)
    # no triangle in the hole: every centroid outside the circle less its sagitta, and the hole's polygon
    c = fm.vertices[fm.faces].mean(axis=1)
    assert np.linalg.norm(c[:, :2] - 0.5, axis=1).min() >= R - d
    assert deviations(model, mm) <= 1.0


def test_two_holes_and_an_offset_hole_tile_the_rest() -> None:
    holes = [(0.3, 0.3, 0.1), (0.7, 0.6, 0.2), (0.25, 0.8, 0.05)]
    model = build_model(holed(SQUARE, holes))
    mm = mesh_model(model, 1e-3)
    (fm,) = mm.faces
    exact = 1.0 - math.pi * sum(r * r for _, _, r in holes)
    err = area(fm.vertices, fm.faces) - exact
    assert 0.0 < err <= 2 * math.pi * sum(r for _, _, r in holes) * 1e-3
    c = fm.vertices[fm.faces].mean(axis=1)[:, :2]
    for cx, cy, r in holes:
        assert np.linalg.norm(c - [cx, cy], axis=1).min() >= r - 1e-3


def test_a_curved_patch_with_a_hole_is_within_its_bound_everywhere() -> None:
    model = build_model(holed(BUMP, [(0.45, 0.55, 0.2)]))
    for d in (3e-3, 3e-4):
        mm = mesh_model(model, d)
        assert mm.fallback == () and mm.bound <= d
        assert deviations(model, mm) <= 1.0
        (fm,) = mm.faces
        # no centroid inside the hole, tested in the face's parameters
        uvc = fm.visual.uv[fm.faces].mean(axis=1)
        assert np.linalg.norm(uvc - [0.45, 0.55], axis=1).min() >= 0.2 - 0.05
        # the mesh is oriented along du x dv (the face is not reversed): every triangle with parameter area
        # (the ear clipping may leave a flat one where a chain meets a cell side between collinear nodes)
        q = fm.visual.uv[fm.faces]
        flat = (q[:, 1, 0] - q[:, 0, 0]) * (q[:, 2, 1] - q[:, 0, 1]) == (q[:, 1, 1] - q[:, 0, 1]) * (
            q[:, 2, 0] - q[:, 0, 0]
        )
        assert flat.sum() <= 2
        n = np.cross(*(fm.vertices[fm.faces[:, k]] - fm.vertices[fm.faces[:, 0]] for k in (1, 2)))
        assert np.all(np.einsum("ij,ij->i", n, fm.vertex_normals[fm.faces[:, 0]])[~flat] > 0)


def test_the_box_is_watertight_and_its_area_is_six() -> None:
    model = build_model(box())
    mm = mesh_model(model, 1e-3)
    assert mm.fallback == () and mm.free_edges == (0,)
    merged = mm.merged()
    v, t, owner = np.asarray(merged.vertices), np.asarray(merged.faces), merged.metadata["owner"]
    assert free_edges(t) == (0, 0)
    assert area(v, t) == pytest.approx(6.0, rel=1e-12)
    assert sorted({tuple(x) for x in owner.tolist()}) == [(0, f) for f in range(6)]
    # outward: the signed volume of the closed mesh is +1
    vol = float(np.einsum("ij,ij->i", v[t[:, 0]], np.cross(v[t[:, 1]], v[t[:, 2]])).sum()) / 6.0
    assert vol == pytest.approx(1.0, rel=1e-12)


def test_a_face_that_cannot_be_certified_falls_back_with_its_reason() -> None:
    model = build_model(holed(SQUARE, [(0.5, 0.5, R)]))
    mm = mesh_model(model, 1e-3, tolerance=1e-2)  # the welds' allowance alone is over the deflection
    assert mm.faces == () and len(mm.fallback) == 1
    b, f, why = mm.fallback[0]
    assert (b, f) == (0, 0) and "tolerance" in why


def test_the_triangle_budget_is_refused() -> None:
    from surfbridge import InvalidInput

    with pytest.raises(InvalidInput) as err:
        mesh_model(build_model(holed(SQUARE, [(0.5, 0.5, R)])), 1e-5, max_triangles=100)
    assert err.value.code == "triangle_budget"


def _read(name: str) -> Any:
    from surfbridge import occt

    _require_corpus()  # skipped without the corpus, failed under CI=true
    path = REALWORLD / name
    return occt.read_model(path.read_bytes(), "step" if path.suffix.lower() in (".stp", ".step") else "iges")


def test_a_real_solid_meshes_natively_without_free_edges() -> None:
    imported = _read("io1-ug-214.stp")
    model = imported.model
    d = 1e-3 * model.size()
    mm = mesh_model(model, d, tolerance=imported.tolerance)
    assert mm.fallback == () and mm.bound <= d
    assert sum(mm.free_edges) == 0  # a closed solid: the file has no open shell
    assert deviations(model, mm) <= 1.0


@pytest.mark.slow
def test_a_249_face_rhino_solid_meshes_natively() -> None:
    imported = _read("917_fusee.stp")
    d = 1e-3 * imported.model.size()
    mm = mesh_model(imported.model, d, tolerance=imported.tolerance)
    assert mm.fallback == () and mm.bound <= d and len(mm.faces) == 249
    t = np.asarray(mm.merged().faces)
    # a closed solid (BRepMesh's mesh of it, welded by position, has no open edge either): edges shorter
    # than the file's tolerance are matched, the poles' degenerate edges are one vertex, the samples
    # within rounding of a grid line are put on it
    assert sum(mm.free_edges) == 0 and free_edges(t)[0] == 0
    assert deviations(imported.model, mm) <= 1.0


# ------------------------------------------------------------------ over HTTP
@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    from surfbridge.service.app import create_app
    from surfbridge.service.settings import Settings

    with TestClient(create_app(Settings(workers=0))) as c:
        yield c


def test_export_glb_has_a_node_per_body_and_a_mesh_per_face(client: TestClient) -> None:
    r = client.post("/v1/export/glb", json={"model": box(), "mesh": {"linear_deflection": 1e-3}})
    assert r.status_code == 200, r.text
    assert r.headers["X-Surfbridge-Mesher"] == "native" and "X-Surfbridge-Mesh-Fallback" not in r.headers
    assert float(r.headers["X-Surfbridge-Mesh-Bound"]) <= 1e-3
    scene = trimesh.load(io.BytesIO(r.content), file_type="glb")
    names = {f"model.bodies.0.faces.{f}" for f in range(6)}
    assert names <= set(scene.graph.nodes) and "cube" in scene.graph.nodes
    for name in names:
        parent, child = next(e for e in scene.graph.to_edgelist() if e[1] == name)[:2]
        assert parent == "cube"
        meta = scene.graph.transforms.edge_data[(parent, child)]["metadata"]
        assert meta["body"] == 0 and meta["face"] == int(name.rsplit(".", 1)[1])
    total = sum(g.faces.shape[0] for g in scene.geometry.values())
    assert total == int(r.headers["X-Surfbridge-Triangles"])


def test_export_stl_of_a_holed_plate_natively(client: TestClient) -> None:
    model = holed(SQUARE, [(0.5, 0.5, R)])
    r = client.post("/v1/export/stl", json={"model": model, "mesh": {"linear_deflection": 1e-3, "mesher": "native"}})
    assert r.status_code == 200, r.text
    assert r.headers["X-Surfbridge-Mesher"] == "native"
    mesh = trimesh.load(io.BytesIO(r.content), file_type="stl")
    assert mesh.area == pytest.approx(1 - math.pi * R**2, abs=2 * math.pi * R * 1e-3)
    assert np.linalg.norm(mesh.triangles_center[:, :2] - 0.5, axis=1).min() >= R - 1e-3
    b = client.post("/v1/export/glb", json={"model": model, "mesh": {"linear_deflection": 1e-3, "mesher": "brepmesh"}})
    assert b.status_code == 200 and b.headers["X-Surfbridge-Mesher"] == "brepmesh"
    scene = trimesh.load(io.BytesIO(b.content), file_type="glb")
    assert "model.bodies.0.faces.0" in scene.graph.nodes


# ------------------------------------------------------------------ compiled kernels against their references
def _star(rng: np.random.Generator, n: int, r0: float, r1: float, ccw: bool) -> np.ndarray:
    """A random star-shaped polygon around (0.5, 0.5) with radii in [r0, r1]."""
    a = np.sort(rng.uniform(0.0, 2.0 * np.pi, n))
    r = rng.uniform(r0, r1, n)
    p = np.stack([0.5 + r * np.cos(a), 0.5 + r * np.sin(a)], axis=1)
    return p if ccw else p[::-1].copy()


def _with_crossings(poly: np.ndarray, U: np.ndarray, V: np.ndarray) -> np.ndarray:
    """The polygon with its crossings of the grid lines inserted (each coordinate put on its line)."""
    out = []
    for p, q in zip(poly, np.roll(poly, -1, axis=0), strict=True):
        out.append(p)
        cuts = []
        for k, lines in ((0, U), (1, V)):
            lo, hi = min(p[k], q[k]), max(p[k], q[k])
            for x in lines[(lines > lo) & (lines < hi)]:
                t = (x - p[k]) / (q[k] - p[k])
                pt = p + t * (q - p)
                pt[k] = x
                cuts.append((t, pt))
        out.extend(pt for _, pt in sorted(cuts, key=lambda c: c[0]))
    return np.array(out)


@pytest.mark.parametrize("seed", range(24))
def test_the_compiled_cell_clipping_is_its_python_reference(seed: int) -> None:
    from surfbridge.converters.meshing import kernels
    from surfbridge.converters.meshing.trimmed import _clip_cells, _clip_cells_compiled, _loop_segments

    rng = np.random.default_rng(seed)
    U = np.unique(np.concatenate([[0.0, 0.5, 1.0], rng.uniform(0, 1, rng.integers(1, 12))]))
    V = np.unique(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, rng.integers(1, 12))]))
    loops = [_star(rng, int(rng.integers(3, 40)), 0.25, 0.45, True)]
    if seed % 2:
        loops.append(_star(rng, int(rng.integers(3, 20)), 0.05, 0.15, False))
    loop_uv = [_with_crossings(p, U, V) for p in loops]
    gu, gv = np.meshgrid(U, V, indexing="ij")
    grid = np.stack([gu.ravel(), gv.ravel()], axis=1)
    all_uv = np.concatenate([grid, *loop_uv])
    _, sa, sb, cell, nxt, prv, _ = _loop_segments(loop_uv, all_uv, grid.shape[0], U, V)
    order = np.argsort(cell, kind="stable")
    bounds = np.flatnonzero(np.diff(cell[order])) + 1
    nv = V.size - 1
    ref_t, ref_c = _clip_cells(np.split(order, bounds), cell, sa, sb, nxt, prv, all_uv, U, V, nv)
    got_t, got_c = _clip_cells_compiled(order, bounds, cell, sa, sb, nxt, prv, all_uv, U, V)
    assert np.array_equal(got_t, ref_t) and np.array_equal(got_c, ref_c), f"seed {seed}"
    # the oracle beyond the reference: the clipped parts and the free cells inside tile the polygons
    a, b, c = (all_uv[got_t[:, k]] for k in range(3))
    clipped = 0.5 * np.sum((b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]))
    free = np.setdiff1d(np.arange((U.size - 1) * nv), cell)
    centres = np.stack([0.5 * (U[free // nv] + U[free // nv + 1]), 0.5 * (V[free % nv] + V[free % nv + 1])], 1)
    inside = np.empty(free.size, dtype=np.bool_)
    kernels.even_odd(np.ascontiguousarray(centres), all_uv[sa], all_uv[sb], inside)
    full = float(np.sum(np.diff(U)[free // nv] * np.diff(V)[free % nv] * inside))
    shoelace = sum(
        0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])) for p in loop_uv
    )
    assert abs(clipped + full - shoelace) <= 1e-12, f"seed {seed}: {clipped + full} != {shoelace}"
    # every clipped triangle lies in its cell
    i, j = got_c // nv, got_c % nv
    for k in range(3):
        p = all_uv[got_t[:, k]]
        assert np.all((p[:, 0] >= U[i]) & (p[:, 0] <= U[i + 1]) & (p[:, 1] >= V[j]) & (p[:, 1] <= V[j + 1]))


@pytest.mark.parametrize("seed", range(12))
def test_the_compiled_crossings_are_their_python_reference(seed: int) -> None:
    from surfbridge.converters.core.curves import BSplineCurve
    from surfbridge.converters.meshing.trimmed import (
        _FRACTION_GAP,
        _all_crossings,
        _crossings,
        _Curve,
        _curve_uv,
        _Region,
        _region_lines,
        _segments,
    )

    rng = np.random.default_rng(100 + seed)
    regions, curves, sets = [], [], []
    for ri in range(3):
        r = _Region(0, ri, None, False, [])  # type: ignore[arg-type]
        r.domain = (0.0, 1.0, 0.0, 1.0)
        r.U = np.unique(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, rng.integers(1, 30))]))
        r.V = np.unique(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, rng.integers(1, 30))]))
        regions.append(r)
    for k in range(9):
        p = int(rng.integers(1, 5))
        n = p + 1 + int(rng.integers(0, 4))
        inner = np.sort(rng.uniform(0, 1, n - p - 1))
        knots = np.concatenate([[0.0], inner, [1.0]])
        mults = np.concatenate([[p + 1], np.ones(inner.size, dtype=int), [p + 1]])
        poles = np.concatenate([rng.uniform(-0.1, 1.1, (n, 2)), np.zeros((n, 1))], axis=1)
        weights = rng.uniform(0.5, 2.0, n) if k % 2 else None
        seg, breaks = _segments(BSplineCurve(p, knots, mults, poles, weights))
        curves.append(_Curve(k % 3, 0, seg, breaks, np.zeros(0)))
        sets.append(np.unique(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, rng.integers(2, 40))])))
    ids = list(range(len(curves)))
    got = _all_crossings(curves, regions, _region_lines(regions), ids, sets)
    total = 0
    for i in ids:
        ref = _crossings(curves[i], regions[curves[i].region], sets[i])
        assert np.array_equal(got[i], ref), f"seed {seed}, curve {i}: {got[i]} != {ref}"
        total += ref.size
        # the oracle beyond the reference: each crossing is on a grid line and off the samples
        if ref.size:
            at = np.clip(np.searchsorted(sets[i], ref), 1, sets[i].size - 1)
            assert np.all(np.minimum(ref - sets[i][at - 1], sets[i][at] - ref) > _FRACTION_GAP)
            uv = _curve_uv(curves[i], ref)
            r = regions[curves[i].region]
            du = np.abs(uv[:, :1] - r.U[None, :]).min(axis=1)
            dv = np.abs(uv[:, 1:] - r.V[None, :]).min(axis=1)
            assert np.all(np.minimum(du, dv) <= 1e-9), f"seed {seed}, curve {i}"
    assert total > 0


@pytest.mark.parametrize("seed", range(6))
def test_the_compiled_curve_points_are_the_per_curve_evaluation(seed: int) -> None:
    from surfbridge.converters.core.curves import BSplineCurve
    from surfbridge.converters.meshing.trimmed import _Curve, _curve_uv, _curves_uv, _segments

    rng = np.random.default_rng(200 + seed)
    curves, fr = [], []
    for k in range(8):
        p = 1 + k % 4
        n = p + 1 + int(rng.integers(0, 4))
        inner = np.sort(rng.uniform(0, 1, n - p - 1))
        mults = np.concatenate([[p + 1], np.ones(inner.size, dtype=int), [p + 1]])
        poles = np.concatenate([rng.uniform(-1, 1, (n, 2)), np.zeros((n, 1))], axis=1)
        c = BSplineCurve(p, np.concatenate([[0.0], inner, [1.0]]), mults, poles, rng.uniform(0.5, 2.0, n))
        seg, breaks = _segments(c)
        curves.append(_Curve(0, 0, seg, breaks, np.zeros(0)))
        fr.append(np.concatenate([[0.0, 1.0], rng.uniform(0, 1, 20)]))
        # the oracle: the curve's own evaluator at the same fractions
        assert np.allclose(_curve_uv(curves[-1], fr[-1]), c(fr[-1])[:, :2], atol=1e-12), f"seed {seed}, curve {k}"
    got = _curves_uv(curves, list(range(8)), fr)
    for k in range(8):
        assert np.array_equal(got[k], _curve_uv(curves[k], fr[k])), f"seed {seed}, curve {k}"
