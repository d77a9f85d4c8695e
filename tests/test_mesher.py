"""The native certified mesher: the stated bound against an independent dense measurement, watertight
closed surfaces, no degenerate triangles, vertices on the surface, input rules and the budget."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters.core.basis import bernstein
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.examples import example, example_names
from surfbridge.converters.meshing import mesher

from .conftest import random_nurbs

if TYPE_CHECKING:
    from trimesh import Trimesh


def _lattice(n: int) -> np.ndarray:
    """Barycentric lattice points of a triangle (corners included): (k, 3)."""
    return np.array([(i / n, j / n, (n - i - j) / n) for i in range(n + 1) for j in range(n + 1 - i)])


def same_parameter_deviation(patches: list[BSplineSurface], m: Trimesh, n: int = 6) -> float:
    """Max over lattice points of every triangle of |T(x) - S(x)|, S evaluated by the patch's own
    Cox-de Boor evaluator at the interpolated parameters (what the bound certifies)."""
    lam = _lattice(n)
    worst = 0.0
    corner_uv, face_index = m.metadata["corner_uv"], m.metadata["face_index"]
    for k, s in enumerate(patches):
        t = np.flatnonzero(face_index == k)
        if t.size == 0:
            continue
        x = np.einsum("pi,tic->tpc", lam, m.vertices[m.faces[t]]).reshape(-1, 3)
        uv = np.einsum("pi,tic->tpc", lam, corner_uv[t]).reshape(-1, 2)
        pts = s.derivatives(uv[:, 0], uv[:, 1], 0)[:, 0, 0]
        worst = max(worst, float(np.linalg.norm(pts - x, axis=1).max()))
    return worst


def vertex_error(patches: list[BSplineSurface], m: Trimesh) -> float:
    """Max distance between each triangle corner and the surface at that corner's parameters."""
    worst = 0.0
    corner_uv, face_index = m.metadata["corner_uv"], m.metadata["face_index"]
    for k, s in enumerate(patches):
        t = np.flatnonzero(face_index == k)
        uv = corner_uv[t].reshape(-1, 2)
        pts = s.derivatives(uv[:, 0], uv[:, 1], 0)[:, 0, 0]
        worst = max(worst, float(np.abs(pts - m.vertices[m.faces[t]].reshape(-1, 3)).max()))
    return worst


def _patches(name: str) -> tuple[list[BSplineSurface], float]:
    s = build(example(name))
    return list(s.to_bspline().patches), s.size()


def _size(patches: list[BSplineSurface]) -> float:
    pts = np.concatenate([p.poles.reshape(-1, 3) for p in patches])
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


# ------------------------------------------------------------------ the certified bound
@pytest.mark.parametrize(
    "p, q, rational, seed",
    [(3, 3, True, 0), (3, 3, False, 1), (2, 3, True, 2), (1, 2, True, 3), (4, 1, False, 4), (5, 2, True, 5)],
)
def test_bound_holds_on_random_nurbs(p: int, q: int, rational: bool, seed: int) -> None:
    rng = np.random.default_rng(1000 + seed)
    s = random_nurbs(rng, p, q, rational=rational, spans=3)
    size = _size([s])
    for rel in (3e-2, 3e-3):
        d = rel * size
        m = mesher.mesh_patches([s], d)
        dev = same_parameter_deviation([s], m)
        assert m.metadata["bound"] <= d
        assert dev <= m.metadata["bound"], (p, q, rational, rel, dev, m.metadata["bound"])
        # the bound is not vacuous: the measured deviation is a sizeable part of it
        assert dev >= 0.1 * m.metadata["bound"], (dev, m.metadata["bound"])
        assert vertex_error([s], m) <= 1e-12 * size


@pytest.mark.parametrize("name", ["hemisphere", "hemisphere_bezier", "torus_9", "sphere_octants", "nurbs_wave"])
def test_bound_holds_on_examples(name: str) -> None:
    patches, size = _patches(name)
    d = 2e-3 * size
    m = mesher.mesh_patches(patches, d)
    dev = same_parameter_deviation(patches, m)
    assert dev <= m.metadata["bound"] <= d
    assert dev >= 0.1 * m.metadata["bound"]
    assert vertex_error(patches, m) <= 1e-12 * size


def _tensor_examples() -> list[str]:
    out = []
    for name in example_names():
        try:
            build(example(name)).to_bspline()
        except InvalidInput:  # kinds without B-spline patches (triangular)
            continue
        out.append(name)
    return out


@pytest.mark.parametrize("name", _tensor_examples())
def test_every_example_meshes_within_its_bound(name: str) -> None:
    """Every built-in example with patches (planar, degenerate, periodic, multi-patch, approximate) meshes
    natively: the bound holds against the dense measurement and every vertex is on the surface."""
    patches, size = _patches(name)
    d = 1e-2 * size
    m = mesher.mesh_patches(patches, d)
    assert m.faces.shape[0] > 0
    dev = same_parameter_deviation(patches, m)
    assert dev <= m.metadata["bound"] <= d
    # degree-5 nets subdivided into pieces round to a few 1e-12 x size (inside the bound's weld allowance)
    assert vertex_error(patches, m) <= 1e-11 * size


def test_chord_constants_bound_the_second_derivatives() -> None:
    """The net-based constants bound |S_ss|, |S_st|, |S_tt| sampled densely, and stay within 3x of them."""
    rng = np.random.default_rng(77)
    for rational in (True, False):
        s = random_nurbs(rng, 3, 2, rational=rational, spans=2)
        pc = mesher.bezier_pieces(s)
        a, b = pc.nets.shape[:2]
        c = mesher.chord_constants(pc.nets.reshape(a * b, *pc.nets.shape[2:]), pc.rational)
        g = np.linspace(0.0, 1.0, 61)
        for n in range(a * b):
            i, j = divmod(n, b)
            (u0, u1), (v0, v1) = (pc.u_breaks[i], pc.u_breaks[i + 1]), (pc.v_breaks[j], pc.v_breaks[j + 1])
            d = s.derivatives_grid(u0 + (u1 - u0) * g, v0 + (v1 - v0) * g, 2)
            dense = np.array(
                [
                    np.linalg.norm(d[:, :, 2, 0], axis=-1).max() * (u1 - u0) ** 2,
                    np.linalg.norm(d[:, :, 1, 1], axis=-1).max() * (u1 - u0) * (v1 - v0),
                    np.linalg.norm(d[:, :, 0, 2], axis=-1).max() * (v1 - v0) ** 2,
                ]
            )
            assert np.all(c[n] >= dense * (1 - 1e-12)), (n, c[n], dense)
            assert np.all(c[n] <= 3.0 * dense + 1e-12), (n, c[n], dense)


def test_product_form_bernstein_is_the_basis_bernstein() -> None:
    """The mesher's product-form twin (kept for its rational bound's rounding) stays the same basis."""
    t = np.linspace(-0.1, 1.1, 37)
    for n in (1, 2, 5, 12, 25, 75):
        for r in range(min(n, 2) + 1):
            ref = bernstein(n, t, r)
            scale = max(1.0, float(np.abs(ref).max()))
            assert np.abs(mesher._bernstein(n, t, r) - ref).max() <= 64 * n * np.finfo(float).eps * scale, (n, r)


def test_bezier_pieces_reproduce_the_patch() -> None:
    rng = np.random.default_rng(5)
    s = random_nurbs(rng, 3, 2, rational=True, spans=3)
    pc = mesher.bezier_pieces(s)
    t = np.linspace(0, 1, 7)
    for i in range(pc.nets.shape[0]):
        for j in range(pc.nets.shape[1]):
            u = pc.u_breaks[i] + (pc.u_breaks[i + 1] - pc.u_breaks[i]) * t
            v = pc.v_breaks[j] + (pc.v_breaks[j + 1] - pc.v_breaks[j]) * t
            h = np.einsum("ua,vb,abc->uvc", mesher._bernstein(3, t), mesher._bernstein(2, t), pc.nets[i, j])
            np.testing.assert_allclose(h[..., :3] / h[..., 3:], s.derivatives_grid(u, v, 0)[:, :, 0, 0], atol=1e-13)


@pytest.mark.parametrize(
    "name, poles",
    [("nurbs_wave", False), ("periodic_tube", False), ("sphere_octants", True), ("hemisphere_bezier", True)],
)
def test_parameter_triangles_tile_each_patch(name: str, poles: bool) -> None:
    """Every triangle is counter-clockwise in its patch's parameters and their areas add up to the
    domain's: with shared edges, the triangles tile each parameter domain exactly once."""
    patches, size = _patches(name)
    m = mesher.mesh_patches(patches, 2e-3 * size)
    corner_uv, face_index = m.metadata["corner_uv"], m.metadata["face_index"]
    cu = corner_uv
    area = 0.5 * (
        (cu[:, 1, 0] - cu[:, 0, 0]) * (cu[:, 2, 1] - cu[:, 0, 1])
        - (cu[:, 1, 1] - cu[:, 0, 1]) * (cu[:, 2, 0] - cu[:, 0, 0])
    )
    assert area.min() > 0.0
    for k, s in enumerate(patches):
        (u0, u1), (v0, v1) = s.domain()
        total = float(area[face_index == k].sum())
        full = (u1 - u0) * (v1 - v0)
        assert total <= full * (1 + 1e-12)
        # triangles dropped at collapsed edges (zero 3-D area) are the only missing parameter area
        assert total >= full * (0.9 if poles else 1 - 1e-12), (name, k, total)


def test_random_nurbs_tiling_is_exact() -> None:
    rng = np.random.default_rng(31)
    for rational in (True, False):
        s = random_nurbs(rng, 3, 2, rational=rational, spans=3)
        m = mesher.mesh_patches([s], 3e-3 * _size([s]))
        cu = m.metadata["corner_uv"]
        area = 0.5 * (
            (cu[:, 1, 0] - cu[:, 0, 0]) * (cu[:, 2, 1] - cu[:, 0, 1])
            - (cu[:, 1, 1] - cu[:, 0, 1]) * (cu[:, 2, 0] - cu[:, 0, 0])
        )
        (u0, u1), (v0, v1) = s.domain()
        assert area.min() > 0.0
        assert abs(area.sum() - (u1 - u0) * (v1 - v0)) <= 1e-12
        assert mesher.free_edges(m.faces)[1] == 0


# ------------------------------------------------------------------ watertight, degenerate edges, normals
@pytest.mark.parametrize(
    "name, euler", [("sphere_octants", 2), ("sphere_hemispheres", 2), ("sphere_revolution", 2), ("torus_9", 0)]
)
def test_closed_surfaces_are_watertight(name: str, euler: int) -> None:
    import trimesh

    patches, size = _patches(name)
    m = mesher.mesh_patches(patches, 1e-3 * size)
    assert mesher.free_edges(m.faces) == (0, 0)
    t = m.faces
    edges = np.unique(np.sort(np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]]), 1), axis=0)
    assert m.vertices.shape[0] - edges.shape[0] + m.faces.shape[0] == euler
    tm = trimesh.Trimesh(np.array(m.vertices), np.array(m.faces), process=False)
    assert tm.is_watertight and tm.is_winding_consistent


def test_sphere_vertices_normals_and_no_degenerate_triangles() -> None:
    spec = example("sphere_octants")
    center, radius = np.array(spec["center"]), float(spec["radius"])
    patches, size = _patches("sphere_octants")
    m = mesher.mesh_patches(patches, 1e-3 * size)
    r = np.linalg.norm(m.vertices - center, axis=1)
    assert np.abs(r - radius).max() <= 1e-12 * size
    normals = m.vertex_normals
    radial = (m.vertices - center) / r[:, None]
    dots = (normals * radial).sum(axis=1)
    # every normal is the sphere's (one orientation for all, the poles included)
    assert np.abs(np.abs(dots) - 1.0).max() < 1e-6 or np.abs(dots).min() > 0.999
    assert np.all(np.sign(dots) == np.sign(dots[0]))
    e1 = m.vertices[m.faces[:, 1]] - m.vertices[m.faces[:, 0]]
    e2 = m.vertices[m.faces[:, 2]] - m.vertices[m.faces[:, 0]]
    fn = np.cross(e1, e2)
    area = 0.5 * np.linalg.norm(fn, axis=1)
    assert area.min() > 1e-10 * size**2
    # triangles wind the same way as the vertex normals
    centroid_n = m.vertex_normals[m.faces].sum(axis=1)
    assert np.all((fn * centroid_n).sum(axis=1) > 0)
    # the mesh encloses nearly the sphere's volume (a chordal mesh is inside, within the bound)
    vol = abs(np.einsum("ij,ij->i", m.vertices[m.faces[:, 0]] - center, fn).sum()) / 6.0
    full = 4.0 / 3.0 * np.pi * radius**3
    assert full * (1.0 - 3.0 * m.metadata["bound"] / radius) <= vol <= full


def test_collapsed_pole_rows_leave_a_fan() -> None:
    """hemisphere_bezier has two pole rows: the pole is one vertex, no triangle has zero area."""
    patches, size = _patches("hemisphere_bezier")
    m = mesher.mesh_patches(patches, 1e-3 * size)
    for pole in ([0.0, 0.0, -1.0], [0.0, 0.0, 1.0]):
        hits = np.flatnonzero(np.linalg.norm(m.vertices - np.array(pole), axis=1) < 1e-12)
        assert hits.size == 1
    e1 = m.vertices[m.faces[:, 1]] - m.vertices[m.faces[:, 0]]
    e2 = m.vertices[m.faces[:, 2]] - m.vertices[m.faces[:, 0]]
    assert (0.5 * np.linalg.norm(np.cross(e1, e2), axis=1)).min() > 1e-10 * size**2
    assert np.all(np.isfinite(m.vertex_normals))
    np.testing.assert_allclose(np.linalg.norm(m.vertex_normals, axis=1), 1.0, atol=1e-12)
    # the free edges are the half great circle y = 0 only
    tri = m.faces
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    uniq, counts = np.unique(e, axis=0, return_counts=True)
    free = uniq[counts == 1]
    assert free.size > 0
    assert np.abs(m.vertices[free.ravel(), 1]).max() < 1e-12


def test_periodic_patch_is_closed_across_its_seam() -> None:
    patches, size = _patches("periodic_tube")
    m = mesher.mesh_patches(patches, 1e-3 * size)
    uv = m.visual.uv
    tri = m.faces
    e = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    uniq, counts = np.unique(e, axis=0, return_counts=True)
    assert counts.max() == 2
    (v0, v1) = patches[0].domain()[1]
    ends = uv[uniq[counts == 1].ravel(), 1]
    assert np.all((np.abs(ends - v0) < 1e-12) | (np.abs(ends - v1) < 1e-12))


def test_multi_patch_triangles_name_their_patch() -> None:
    patches, size = _patches("sphere_octants")
    m = mesher.mesh_patches(patches, 3e-3 * size)
    face_index = m.metadata["face_index"]
    assert sorted(np.unique(face_index).tolist()) == list(range(len(patches)))
    assert vertex_error(patches, m) <= 1e-12 * size


# ------------------------------------------------------------------ counts and the budget
def test_smaller_deflection_more_triangles_and_estimate_is_a_lower_bound() -> None:
    rng = np.random.default_rng(9)
    s = random_nurbs(rng, 3, 3, rational=True, spans=3)
    size = _size([s])
    counts = []
    for rel in (1e-2, 3e-3, 1e-3):
        m = mesher.mesh_patches([s], rel * size)
        est = mesher.estimate_triangles([s], rel * size)
        assert est <= m.faces.shape[0] <= 2 * est
        counts.append(m.faces.shape[0])
    assert counts[0] < counts[1] < counts[2]


def test_budget_refused_before_building() -> None:
    patches, size = _patches("torus_9")
    with pytest.raises(InvalidInput) as exc:
        mesher.mesh_patches(patches, 1e-7 * size, max_triangles=2_000_000)
    assert exc.value.code == "triangle_budget" and exc.value.field == ("mesh", "linear_deflection")
    # below the rounding allowances nothing can be certified
    with pytest.raises(InvalidInput) as exc:
        mesher.mesh_patches(patches, 1e-10 * size, max_triangles=None)
    assert exc.value.code == "bad_deflection" and exc.value.field == ("mesh", "linear_deflection")
    m = mesher.mesh_patches(patches, 1e-2 * size, max_triangles=2_000_000)
    assert 0 < m.faces.shape[0] <= 2_000_000
    with pytest.raises(InvalidInput, match="budget") as exc:
        mesher.mesh_patches(patches, 1e-2 * size, max_triangles=m.faces.shape[0] - 1)
    assert exc.value.code == "triangle_budget"


@pytest.mark.parametrize(
    "bad, code",
    [
        (0.0, "bad_deflection"),
        (-1e-3, "bad_deflection"),
        (float("nan"), "bad_deflection"),
        (float("inf"), "bad_deflection"),
        ("x", "bad_type"),
        (None, "bad_type"),
    ],
)
def test_bad_deflection(bad: object, code: str) -> None:
    patches, _ = _patches("hemisphere")
    with pytest.raises(InvalidInput) as exc:
        mesher.mesh_patches(patches, bad)  # type: ignore[arg-type]
    assert exc.value.code == code and exc.value.field == ("mesh", "linear_deflection")


def test_no_patches_or_not_patches() -> None:
    with pytest.raises(InvalidInput) as exc:
        mesher.mesh_patches([], 1e-3)
    assert exc.value.code == "no_patches"
    with pytest.raises(InvalidInput) as exc:
        mesher.mesh_patches([build(example("hemisphere"))], 1e-3)  # type: ignore[list-item]
    assert exc.value.code == "bad_type" and exc.value.field == ("patches", 0)


# ------------------------------------------------------------------ export and BRepMesh
def test_mesh_bytes_accepts_the_native_mesh() -> None:
    import trimesh

    from surfbridge.converters import occt

    patches, size = _patches("sphere_octants")
    m = mesher.mesh_patches(patches, 5e-3 * size)
    for fmt in ("stl", "ply", "obj", "glb"):
        data = occt.mesh_bytes(m, fmt)
        back = trimesh.load(io.BytesIO(data), file_type=fmt, process=False, force="mesh")
        assert len(back.faces) == m.faces.shape[0]


def _closest_deviation(s: BSplineSurface, vertices: np.ndarray, triangles: np.ndarray, corner_uv: np.ndarray) -> float:
    """Max distance from lattice points of every triangle to the surface: Newton projections on
    |S - x|² started from the interpolated parameters and from the nearest point of a dense grid."""
    from scipy.spatial import cKDTree

    lam = _lattice(4)
    lam = lam[lam.max(axis=1) < 1.0]
    x = np.einsum("pi,tic->tpc", lam, vertices[triangles]).reshape(-1, 3)
    uv0 = np.einsum("pi,tic->tpc", lam, corner_uv).reshape(-1, 2)
    (u0, u1), (v0, v1) = s.domain()
    g = 300
    us, vs = np.linspace(u0, u1, g), np.linspace(v0, v1, g)
    _, idx = cKDTree(s.derivatives_grid(us, vs, 0)[:, :, 0, 0].reshape(-1, 3)).query(x)
    best = np.full(x.shape[0], np.inf)
    for u, v in ((uv0[:, 0].copy(), uv0[:, 1].copy()), (us[idx // g], vs[idx % g])):
        for _ in range(8):
            d = s.derivatives(u, v, 1)
            r = d[:, 0, 0] - x
            best = np.minimum(best, np.linalg.norm(r, axis=1))
            su, sv = d[:, 1, 0], d[:, 0, 1]
            a, b, c = (su * su).sum(1), (su * sv).sum(1), (sv * sv).sum(1)
            g1, g2 = (su * r).sum(1), (sv * r).sum(1)
            det = np.maximum(a * c - b * b, 1e-300)
            u = np.clip(u - (c * g1 - b * g2) / det, u0, u1)
            v = np.clip(v - (a * g2 - b * g1) / det, v0, v1)
        best = np.minimum(best, np.linalg.norm(s.derivatives(u, v, 0)[:, 0, 0] - x, axis=1))
    return float(best.max())


def _bench_reference() -> BSplineSurface:
    """The benchmarks' reference surface (bench/reference.py), loaded from its file."""
    import importlib.util
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "bench" / "reference.py"
    spec = importlib.util.spec_from_file_location("bench_reference", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    surface = module.reference_surface()
    assert isinstance(surface, BSplineSurface) and surface.shape == (20, 20)
    return surface


def test_fewer_triangles_than_brepmesh_at_its_measured_deviation() -> None:
    """The issue's reference (bicubic rational, 20 x 20 poles): BRepMesh at 1e-3, its max deviation
    measured by closest-point projection; the native mesh at a deflection whose measured deviation is no
    larger has no more triangles (its certified bound is stated on top)."""
    pytest.importorskip("scipy")
    from surfbridge.converters import occt

    s = _bench_reference()
    bm = occt.mesh(occt.make_shape([s]), 1e-3, 0.5)
    dev_b = _closest_deviation(s, bm.vertices, bm.faces, bm.visual.uv[bm.faces])
    native = mesher.mesh_patches([s], 1e-3)
    dev_n = _closest_deviation(s, native.vertices, native.faces, native.metadata["corner_uv"])
    assert dev_n <= native.metadata["bound"] <= 1e-3
    # one rescale towards BRepMesh's measured deviation (the chord error scales with the deflection)
    scaled = mesher.mesh_patches([s], 1e-3 * dev_b / dev_n * 0.97)
    dev_s = _closest_deviation(s, scaled.vertices, scaled.faces, scaled.metadata["corner_uv"])
    assert dev_s <= dev_b, (dev_s, dev_b)
    assert scaled.faces.shape[0] <= bm.faces.shape[0], (scaled.faces.shape[0], bm.faces.shape[0])
