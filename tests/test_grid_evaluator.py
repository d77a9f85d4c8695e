"""Grid evaluation through the exact patches (``evaluator="auto"``) against each construction's own evaluator."""

from __future__ import annotations

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters import example
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.core.surface import Surface
from surfbridge.converters.examples import EXAMPLES

TENSOR = [n for n in sorted(EXAMPLES) if build(example(n)).tensor_domain]
#: kinds whose conversion is exact and keeps a grid a grid: "auto" must take the patches
THROUGH_PATCHES = {
    "coons_bicubic_tv72",
    "coons_biquintic_from_surface",
    "torus_7",
    "sphere_octants",
    "revolution_vase_seven_point",
    "translational_tv61",
    "tspline_several_junctions",
    "hemisphere_bezier",
    "function_bicubic",
}


def _grid(s, nu: int = 23, nv: int = 19) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    (u0, u1), (v0, v1) = s.domain()
    return np.linspace(u0, u1, nu), np.linspace(v0, v1, nv)


@pytest.mark.parametrize("name", TENSOR)
def test_auto_grid_equals_the_native_evaluator(name: str) -> None:
    s = build(example(name))
    us, vs = _grid(s)
    native = s.evaluate_grid(us, vs, 2, True, "native")
    auto = s.evaluate_grid(us, vs, 2, True, "auto")
    assert set(native) == set(auto)
    size = s.size()
    assert auto["points"].shape == (us.size, vs.size, 3)
    assert np.abs(auto["points"] - native["points"]).max() <= 1e-13 * size, name
    for keys in (("du", "dv"), ("duu", "duv", "dvv")):  # relative to the largest derivative of that order
        ref = max(float(np.abs(native[k]).max()) for k in keys)
        for key in keys:
            assert np.abs(auto[key] - native[key]).max() <= 1e-11 * ref, (name, key)
    defined = np.linalg.norm(native["normals"], axis=-1) > 0.5
    assert defined.mean() > 0.5
    assert np.abs(auto["normals"][defined] - native["normals"][defined]).max() <= 1e-10, name


@pytest.mark.parametrize("name", sorted(THROUGH_PATCHES))
def test_auto_takes_the_patches_for_exact_grid_preserving_conversions(name: str) -> None:
    s = build(example(name))
    us, vs = _grid(s, 11, 7)
    via = s._grid_through_patches(us, vs, 1, False)
    assert via is not None
    patches = s.evaluate_grid(us, vs, 1, False, "patches")
    assert np.array_equal(via["points"], patches["points"])
    # the patches are the conversion's: every grid point evaluated on its own patch, one by one
    conv = s.to_bspline()
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    ks, pu, pv = conv.param_map(uu.ravel(), vv.ravel())
    direct = np.array(
        [conv.patches[int(k)].derivatives(pu[i : i + 1], pv[i : i + 1], 0)[0, 0, 0] for i, k in enumerate(ks)]
    )
    assert np.abs(direct - patches["points"].reshape(-1, 3)).max() <= 1e-14 * s.size()
    assert np.ptp(direct, axis=0).max() > 0.1 * s.size()  # a real surface, not a point


def test_evaluator_names_and_refusals() -> None:
    tri = build(example(next(n for n in sorted(EXAMPLES) if not build(example(n)).tensor_domain)))
    with pytest.raises(InvalidInput, match="no exact B-spline conversion with constant parameter scales") as exc:
        tri.evaluate_grid(np.linspace(0, 1, 3), np.linspace(0, 1, 3), 0, False, "patches")
    assert exc.value.code == "no_exact_patches"
    s = build(example("torus_7"))
    with pytest.raises(InvalidInput) as bad:
        s.evaluate_grid(np.linspace(0, 1, 3), np.linspace(0, 1, 3), 0, False, "fast")
    assert bad.value.code == "bad_value" and bad.value.field == ("evaluator",)


@pytest.mark.parametrize("name", TENSOR)
def test_each_grid_evaluator_equals_its_scattered_evaluator(name: str) -> None:
    """Kinds with their own grid path (Bézier, B-spline, Coons, interpolation, T-spline blocks ...) agree with
    the same construction evaluated point by point (the meshgrid default of ``Surface``)."""
    s = build(example(name))
    us, vs = _grid(s, 17, 13)
    grid = s.derivatives_grid(us, vs, 2)
    scattered = Surface.derivatives_grid(s, us, vs, 2)
    assert grid.shape == scattered.shape == (17, 13, 3, 3, 3)
    for order in (0, 1, 2):
        idx = [(a, order - a) for a in range(order + 1)]
        ref = max(float(np.abs(scattered[:, :, a, b]).max()) for a, b in idx)
        assert ref > 0 or order == 2
        for a, b in idx:
            assert np.abs(grid[:, :, a, b] - scattered[:, :, a, b]).max() <= 1e-12 * max(ref, 1e-300), (name, a, b)


@pytest.mark.parametrize("name", TENSOR)
def test_auto_scattered_equals_the_native_evaluator(name: str) -> None:
    s = build(example(name))
    (u0, u1), (v0, v1) = s.domain()
    rng = np.random.default_rng(len(name))
    u = np.concatenate(([u0, u1, u0], rng.uniform(u0, u1, 300)))
    v = np.concatenate(([v0, v1, v1], rng.uniform(v0, v1, 300)))
    native = s.evaluate(u, v, 2, True, "native")
    auto = s.evaluate(u, v, 2, True, "auto")
    assert set(native) == set(auto)
    assert np.abs(auto["points"] - native["points"]).max() <= 1e-13 * s.size(), name
    for keys in (("du", "dv"), ("duu", "duv", "dvv")):
        ref = max(float(np.abs(native[k]).max()) for k in keys)
        for key in keys:
            assert np.abs(auto[key] - native[key]).max() <= 1e-11 * ref, (name, key)
    defined = np.linalg.norm(native["normals"], axis=-1) > 0.5
    assert np.abs(auto["normals"][defined] - native["normals"][defined]).max() <= 1e-10, name


def test_patches_on_a_grid_fall_back_to_point_by_point(monkeypatch: pytest.MonkeyPatch) -> None:
    """Where the grid shortcut does not apply (here: more patches than it takes), "patches" still answers
    through the patches, point by point, and agrees with the native evaluator."""
    import surfbridge.converters.core.surface as surface_module

    monkeypatch.setattr(surface_module, "MAX_GRID_PIECES", 4)
    s = build(example("sphere_octants"))
    assert len(s.to_bspline().patches) == 8
    us, vs = _grid(s, 9, 7)
    assert s._grid_through_patches(us, vs, 1, False) is None
    via = s.evaluate_grid(us, vs, 1, True, "patches")
    native = s.evaluate_grid(us, vs, 1, True, "native")
    assert via["points"].shape == (9, 7, 3)
    assert np.abs(via["points"] - native["points"]).max() <= 1e-13 * s.size()
    ref = max(float(np.abs(native[k]).max()) for k in ("du", "dv"))
    assert max(float(np.abs(via[k] - native[k]).max()) for k in ("du", "dv")) <= 1e-11 * ref
