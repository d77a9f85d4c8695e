"""The OCCT door against independent oracles: the numpy evaluator, closed forms, round trips, invariants."""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import io
import pkgutil
import re

import numpy as np
import pytest

from surfbridge.converters.core import limits
from surfbridge.converters.core.basis import expand_knots
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.errors import InvalidInput, KernelError, Unsupported
from surfbridge.converters.core.evaluation import unit_normals

occt = pytest.importorskip("surfbridge.converters.occt")

from surfbridge.converters.occt import _errors, exchange  # noqa: E402

# ----------------------------------------------------------------- helpers


def size_of(s: BSplineSurface) -> float:
    """Pole bounding-box diagonal."""
    pts = s.poles.reshape(-1, 3)
    return float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))


def random_knots(rng: np.random.Generator, degree: int, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """Clamped distinct knots on [lo, hi] with 0..3 interior knots, some repeated up to the degree."""
    n_int = int(rng.integers(0, 4))
    interior = np.sort(rng.uniform(lo, hi, n_int))
    # keep interior knots well apart (the numpy type refuses knots closer than 1e-9 x range anyway)
    interior = interior[np.concatenate(([True], np.diff(interior) > 0.05 * (hi - lo)))] if n_int else interior
    interior = interior[(interior - lo > 0.05 * (hi - lo)) & (hi - interior > 0.05 * (hi - lo))]
    knots = np.concatenate(([lo], interior, [hi]))
    mults = np.concatenate(([degree + 1], rng.integers(1, degree + 1, interior.size), [degree + 1]))
    return knots, mults.astype(np.int64)


def random_nurbs(rng: np.random.Generator, p: int, q: int, rational: bool = True) -> BSplineSurface:
    """A random (rational) B-spline surface: degrees p x q, repeated interior knots, weights 0.2..5."""
    uk, um = random_knots(rng, p, *sorted(rng.uniform(-2.0, 2.0, 2) + np.array([0.0, 0.5])))
    vk, vm = random_knots(rng, q, *sorted(rng.uniform(-2.0, 2.0, 2) + np.array([0.0, 0.5])))
    nu, nv = int(um.sum()) - p - 1, int(vm.sum()) - q - 1
    scale = 10.0 ** rng.uniform(-2, 3)
    offset = rng.uniform(-5, 5, 3) * scale
    poles = offset + scale * rng.uniform(-1.0, 1.0, (nu, nv, 3))
    weights = rng.uniform(0.2, 5.0, (nu, nv)) if rational else None
    return BSplineSurface(p, q, uk, um, vk, vm, poles, weights)


def grid(s: BSplineSurface, n: int = 9) -> tuple[np.ndarray, np.ndarray]:
    """An n x n parameter grid over the domain, boundary included (flattened)."""
    (u0, u1), (v0, v1) = s.domain()
    uu, vv = np.meshgrid(np.linspace(u0, u1, n), np.linspace(v0, v1, n), indexing="ij")
    return uu.ravel(), vv.ravel()


def random_params(rng: np.random.Generator, s: BSplineSurface, k: int) -> tuple[np.ndarray, np.ndarray]:
    """k random parameters inside the domain plus the four corners."""
    (u0, u1), (v0, v1) = s.domain()
    u = np.concatenate((rng.uniform(u0, u1, k), [u0, u0, u1, u1]))
    v = np.concatenate((rng.uniform(v0, v1, k), [v0, v1, v0, v1]))
    return u, v


def points(s: BSplineSurface, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return s.derivatives(u, v, 0)[:, 0, 0]


def max_point_deviation(a: BSplineSurface, b: BSplineSurface, n: int = 9) -> float:
    """Max |a(u, v) - b(u, v)| on a's grid, evaluated by numpy."""
    u, v = grid(a, n)
    return float(np.abs(points(a, u, v) - points(b, u, v)).max())


def octant() -> BSplineSurface:
    """The rational biquadratic unit-sphere octant; its last u row of poles collapses to (0, 0, 1)."""
    s = 1.0 / np.sqrt(2.0)
    poles = np.array(
        [[(1, 0, 0), (1, 1, 0), (0, 1, 0)], [(1, 0, 1), (1, 1, 1), (0, 1, 1)], [(0, 0, 1)] * 3], dtype=float
    )
    w = np.array([[1, s, 1], [s, 0.5, s], [1, s, 1]])
    one = np.array([0.0, 1.0])
    return BSplineSurface(2, 2, one, np.array([3, 3]), one, np.array([3, 3]), poles, w)


@pytest.fixture(scope="module")
def bicubic() -> BSplineSurface:
    """A gently curved rational bicubic over the unit square with one interior knot per direction."""
    rng = np.random.default_rng(3)
    n = 6
    xy = np.stack(np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij"), -1)
    poles = np.concatenate([xy, 0.3 * rng.random((n, n, 1))], -1)
    k = np.array([0.0, 0.45, 1.0])
    m = np.array([4, 2, 4])
    return BSplineSurface(3, 3, k, m, k, m, poles, rng.uniform(0.5, 2.0, (n, n)))


# ----------------------------------------------------------------- version and the error table


def test_occt_version_names_the_installed_kernel() -> None:
    import OCP

    version = occt.occt_version()
    assert re.fullmatch(r"\d+\.\d+\.\d+", version), version
    assert str(OCP.__version__).startswith(version)
    assert version.split(".")[0] in ("7", "8")


def _ocp_exception_classes() -> list[type[BaseException]]:
    import OCP

    found: dict[str, type[BaseException]] = {}
    for info in pkgutil.iter_modules(OCP.__path__):
        try:
            mod = importlib.import_module(f"OCP.{info.name}")
        except ImportError:  # pragma: no cover - optional OCP modules (e.g. VTK bindings)
            continue
        for obj in vars(mod).values():
            if inspect.isclass(obj) and issubclass(obj, BaseException) and obj.__module__.startswith("OCP"):
                found[obj.__name__] = obj
    return list(found.values())


def test_every_ocp_exception_gets_a_kernel_error_code() -> None:
    classes = _ocp_exception_classes()
    assert len(classes) > 50, "OCP binds ~100 exception classes"
    names = {c.__name__ for c in classes}
    stale = sorted(set(_errors.OCCT_CODES) - names)
    assert not stale, f"table entries with no OCP class: {stale}"
    for cls in classes:
        code = _errors.code_for(cls)
        assert code is not None and re.fullmatch(r"occt_[a-z0-9_]+", code), (cls.__name__, code)
    assert _errors.code_for(ValueError) is None
    assert _errors.code_for(InvalidInput) is None


def test_door_translates_a_real_occt_exception() -> None:
    from OCP.Geom import Geom_BSplineSurface

    from surfbridge.converters.occt import _compat

    @_errors.occt_door
    def build_bad() -> object:
        poles = _compat.points_2d(np.zeros((3, 3, 3)))
        k = _compat.reals_1d(np.array([0.0, 1.0]))
        m = _compat.ints_1d(np.array([2, 2]))  # 2 + 2 - 2 - 1 = 1 pole expected, 3 given
        return Geom_BSplineSurface(poles, k, k, m, m, 2, 2)

    with pytest.raises(KernelError, match="Standard_ConstructionError") as info:
        build_bad()
    assert info.value.code == "occt_construction_error"
    assert type(info.value.__cause__).__name__ == "Standard_ConstructionError"


def test_door_lets_python_errors_through() -> None:
    @_errors.occt_door
    def boom() -> None:
        raise ZeroDivisionError("not OCCT")

    with pytest.raises(ZeroDivisionError):
        boom()


# ----------------------------------------------------------------- evaluation: numpy vs OCCT


@pytest.mark.parametrize("seed", range(16))
def test_evaluate_matches_numpy_on_random_nurbs(seed: int) -> None:
    rng = np.random.default_rng(1000 + seed)
    p, q = int(rng.integers(1, 10)), int(rng.integers(1, 10))
    s = random_nurbs(rng, p, q, rational=seed % 4 != 3)
    u, v = random_params(rng, s, 60)
    ours = s.derivatives(u, v, 2)
    theirs = occt.evaluate(s, u, v, 2)
    assert theirs.shape == ours.shape == (u.size, 3, 3, 3)
    size = size_of(s)
    dev = np.abs(theirs[:, 0, 0] - ours[:, 0, 0]).max()
    assert dev <= 1e-12 * size, f"seed {seed}, degrees {p}x{q}: point deviation {dev:.3g} (size {size:.3g})"
    for a, b in ((1, 0), (0, 1), (2, 0), (1, 1), (0, 2)):
        scale = np.abs(ours[:, a, b]).max()
        dev = np.abs(theirs[:, a, b] - ours[:, a, b]).max()
        assert dev <= 1e-9 * max(scale, 1e-300), f"seed {seed}, d{a}{b}: {dev:.3g} vs max {scale:.3g}"
    assert np.all(theirs[:, 1, 2] == 0.0) and np.all(theirs[:, 2, 2] == 0.0)

    # normals: OCCT's GeomLProp against du x dv of the numpy derivatives, where du, dv are far from parallel
    du, dv = ours[:, 1, 0], ours[:, 0, 1]
    sine = np.linalg.norm(np.cross(du, dv), axis=1) / (np.linalg.norm(du, axis=1) * np.linalg.norm(dv, axis=1))
    ok = sine > 1e-3
    assert ok.sum() >= 40
    n_occt = occt.normals(s, u[ok], v[ok])
    n_np = unit_normals(du[ok], dv[ok])
    assert np.allclose(np.linalg.norm(n_occt, axis=1), 1.0, atol=1e-14)
    assert np.abs(np.cross(n_occt, n_np)).max() <= 1e-9
    assert np.all(np.einsum("ij,ij->i", n_occt, n_np) > 0.0)


def test_evaluate_lower_orders_and_refusals() -> None:
    rng = np.random.default_rng(5)
    s = random_nurbs(rng, 3, 2)
    u, v = random_params(rng, s, 10)
    full = occt.evaluate(s, u, v, 2)
    d0 = occt.evaluate(s, u, v, 0)
    d1 = occt.evaluate(occt.to_geom(s), u, v, 1)
    assert d0.shape == (u.size, 1, 1, 3) and d1.shape == (u.size, 2, 2, 3)
    tol = 1e-13 * np.abs(full).max()
    assert np.array_equal(d0[:, 0, 0], full[:, 0, 0])  # points always from D0
    for a, b in ((0, 0), (1, 0), (0, 1)):
        assert np.abs(d1[:, a, b] - full[:, a, b]).max() <= tol and np.any(d1[:, a, b] != 0.0)
    assert np.all(d1[:, 1, 1] == 0.0)
    with pytest.raises(InvalidInput, match="nder"):
        occt.evaluate(s, u, v, 3)
    with pytest.raises(InvalidInput) as info:
        occt.evaluate(s, np.array([np.nan]), np.array([0.0]), 0)
    assert info.value.code == "not_finite"
    with pytest.raises(InvalidInput) as info:
        occt.evaluate(s, u, v[:-1], 0)
    assert info.value.code == "length_mismatch"


def test_normals_zero_at_the_collapsed_pole_of_the_octant() -> None:
    s = octant()
    n = occt.normals(s, np.array([1.0, 0.5]), np.array([0.5, 0.5]))
    assert np.all(n[0] == 0.0)
    assert abs(np.linalg.norm(n[1]) - 1.0) < 1e-14
    # on the unit sphere the normal is +-position: this parametrisation's du x dv points inward
    p = occt.evaluate(s, np.array([0.5]), np.array([0.5]), 0)[0, 0, 0]
    assert np.allclose(n[1], -p, atol=1e-14)


# ----------------------------------------------------------------- periodic convention


PERIODIC_CASES = [
    # (u degree, distinct knots, multiplicities): OCCT convention, first mult == last mult
    (3, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0], [1, 1, 1, 1, 1, 1]),
    (2, [0.0, 0.3, 1.0, 1.5, 2.0], [2, 1, 2, 1, 2]),
    (3, [0.0, 1.0, 2.0, 4.0], [3, 1, 2, 3]),
    (2, [0.0, 1.0, 2.5, 3.0], [1, 2, 1, 1]),
    (4, [0.0, 1.0, 2.0, 3.0], [2, 3, 1, 2]),
    (1, [0.0, 1.0, 2.0, 3.0], [1, 1, 1, 1]),
]


def periodic_surface(rng: np.random.Generator, p: int, knots: list[float], mults: list[int]) -> BSplineSurface:
    n = sum(mults) - mults[-1]
    poles = rng.uniform(-1, 1, (n, 3, 3))
    w = rng.uniform(0.5, 2.0, (n, 3))
    vk, vm = np.array([0.0, 1.0]), np.array([3, 3])
    return BSplineSurface(p, 2, np.array(knots), np.array(mults), vk, vm, poles, w, u_periodic=True)


def unrolled_by_occt_rule(s: BSplineSurface) -> BSplineSurface:
    """The non-periodic equivalent per OCCT's rule, written out independently of converters.bspline.

    Flat knots: one period t_0..t_{N-1} (the distinct knots without the last, expanded) extended by
    t_{i+N} = t_i + T. The basis function starting at t_i carries pole (i + p + 1 - m_0) mod N
    (OCCT: the first pole of the span at knot index k is sum(mults[:k+1]) - mults[0], BSplCLib::PoleIndex).
    """
    p, n = s.u_degree, s.shape[0]
    period = float(s.u_knots[-1] - s.u_knots[0])
    base = expand_knots(s.u_knots[:-1], s.u_mults[:-1])
    idx = np.arange(-p, n + p + 1)
    flat = base[idx % n] + period * np.floor_divide(idx, n)
    pole_idx = (np.arange(-p, n) + p + 1 - int(s.u_mults[0])) % n
    h = s.homogeneous()[pole_idx]
    return BSplineSurface.from_homogeneous(p, s.v_degree, flat, expand_knots(s.v_knots, s.v_mults), h, True)


@pytest.mark.parametrize("case", PERIODIC_CASES, ids=lambda c: f"p{c[0]}-m{''.join(map(str, c[2]))}")
def test_occt_periodic_convention_pole_offset(case: tuple[int, list[float], list[int]]) -> None:
    rng = np.random.default_rng(7)
    s = periodic_surface(rng, *case)
    g = occt.to_geom(s)
    assert g.IsUPeriodic()
    ref = unrolled_by_occt_rule(s)
    assert ref.domain() == s.domain()
    (u0, u1), (v0, v1) = s.domain()
    u = np.concatenate((rng.uniform(u0, u1, 50), rng.uniform(u0 - 2 * (u1 - u0), u0, 10)))
    v = rng.uniform(v0, v1, 60)
    ours = ref.derivatives(s.wrap(u, v)[0], v, 1)
    theirs = occt.evaluate(g, u, v, 1)
    assert np.abs(theirs - ours).max() <= 1e-12 * max(np.abs(ours).max(), 1.0)


@pytest.mark.parametrize("case", PERIODIC_CASES, ids=lambda c: f"p{c[0]}-m{''.join(map(str, c[2]))}")
def test_numpy_periodic_surface_matches_occt(case: tuple[int, list[float], list[int]]) -> None:
    rng = np.random.default_rng(11)
    s = periodic_surface(rng, *case)
    (u0, u1), (v0, v1) = s.domain()
    u = np.concatenate((rng.uniform(u0, u1, 60), [u0, u0, u1, u1], rng.uniform(u1, u1 + 3 * (u1 - u0), 10)))
    v = np.concatenate((rng.uniform(v0, v1, 60), [v0, v1, v0, v1], rng.uniform(v0, v1, 10)))
    ours = s.derivatives(u, v, 2)
    theirs = occt.evaluate(s, u, v, 2)
    scale = max(np.abs(ours).max(), 1.0)
    assert np.abs(theirs[:, 0, 0] - ours[:, 0, 0]).max() <= 1e-12 * scale, "points"
    assert np.abs(theirs - ours).max() <= 1e-11 * scale, "derivatives"


def test_numpy_periodic_derivative_at_the_seam_matches_occt() -> None:
    s = periodic_surface(np.random.default_rng(11), *PERIODIC_CASES[1])  # degree 2, seam multiplicity 2: C0
    (u0, u1), (v0, v1) = s.domain()
    u, v = np.array([u1]), np.array([0.5 * (v0 + v1)])
    assert np.abs(occt.evaluate(s, u, v, 1) - s.derivatives(u, v, 1)).max() <= 1e-11


# ----------------------------------------------------------------- to_geom / from_geom


@pytest.mark.parametrize("rational", [True, False])
def test_geom_round_trip_is_the_identity(rational: bool) -> None:
    rng = np.random.default_rng(21)
    for p, q in ((1, 1), (2, 5), (7, 3)):
        s = random_nurbs(rng, p, q, rational)
        g = occt.to_geom(s)
        assert (g.UDegree(), g.VDegree(), g.NbUPoles(), g.NbVPoles()) == (p, q, *s.shape)
        assert bool(g.IsURational() or g.IsVRational()) == rational
        back = occt.from_geom(g)
        assert (back.u_degree, back.v_degree, back.u_periodic, back.v_periodic) == (p, q, False, False)
        assert np.array_equal(back.poles, s.poles)
        assert np.array_equal(back.u_knots, s.u_knots) and np.array_equal(back.v_knots, s.v_knots)
        assert np.array_equal(back.u_mults, s.u_mults) and np.array_equal(back.v_mults, s.v_mults)
        if rational:
            assert back.weights is not None and np.array_equal(back.weights, s.weights)
        else:
            assert back.weights is None


def test_geom_round_trip_keeps_periodic_flags() -> None:
    s = periodic_surface(np.random.default_rng(2), *PERIODIC_CASES[1])
    back = occt.from_geom(occt.to_geom(s))
    assert back.u_periodic and not back.v_periodic
    assert np.array_equal(back.poles, s.poles) and np.array_equal(back.weights, s.weights)
    assert np.array_equal(back.u_mults, s.u_mults) and np.array_equal(back.u_knots, s.u_knots)


def test_to_geom_refuses_other_types() -> None:
    with pytest.raises(InvalidInput, match="BSplineSurface"):
        occt.to_geom("not a surface")  # type: ignore[arg-type]
    with pytest.raises(InvalidInput, match="Geom_BSplineSurface"):
        occt.from_geom(42)  # type: ignore[arg-type]


# ----------------------------------------------------------------- exchange round trips


def _assert_same_surface(read: BSplineSurface, s: BSplineSurface, tol_rel: float = 1e-12) -> None:
    size = size_of(s)
    assert read.shape == s.shape
    assert np.abs(read.poles - s.poles).max() <= tol_rel * size
    assert max_point_deviation(s, read) <= tol_rel * size
    if s.weights is None:
        assert read.weights is None
    else:
        assert read.weights is not None and np.allclose(read.weights, s.weights, rtol=1e-12, atol=0)


@pytest.mark.parametrize("schema, marker", [("AP214", b"AUTOMOTIVE_DESIGN"), ("AP242", b"AP242_MANAGED_MODEL_BASED")])
def test_step_round_trip(schema: str, marker: bytes) -> None:
    rng = np.random.default_rng(31)
    for p, q in ((3, 3), (5, 2), (1, 4)):
        s = random_nurbs(rng, p, q)
        data = occt.write_step(occt.make_face(s), schema=schema)
        header = data[: data.index(b"ENDSEC;")]
        assert marker in header
        faces = occt.read_step(data)
        assert len(faces) == 1
        f = faces[0]
        assert (f.converted, f.source_type) == (False, "Geom_BSplineSurface")
        _assert_same_surface(f.surface, s)


def test_iges_and_brep_round_trips() -> None:
    rng = np.random.default_rng(41)
    for p, q in ((3, 3), (2, 6)):
        s = random_nurbs(rng, p, q)
        face = occt.make_face(s)
        for write, read in ((occt.write_iges, occt.read_iges), (occt.write_brep, occt.read_brep)):
            faces = read(write(face))
            assert len(faces) == 1 and faces[0].source_type == "Geom_BSplineSurface"
            assert not faces[0].converted
            _assert_same_surface(faces[0].surface, s)


def test_exchange_accepts_patches_and_build123d_shapes(bicubic: BSplineSurface) -> None:
    assert occt.read_brep(occt.write_brep(bicubic))[0].surface.shape == bicubic.shape
    b3d = occt.to_build123d(bicubic)
    assert occt.read_step(occt.write_step(b3d))[0].surface.shape == bicubic.shape


def test_multi_patch_shape_sews_and_exports(bicubic: BSplineSurface) -> None:
    left = occt.segment(bicubic, 0.0, 0.45, 0.0, 1.0)
    right = occt.segment(bicubic, 0.45, 1.0, 0.0, 1.0)
    shape = occt.make_shape([left, right])
    from OCP.TopAbs import TopAbs_SHELL

    assert shape.ShapeType() == TopAbs_SHELL
    faces = occt.read_step(occt.write_step(shape))
    assert len(faces) == 2
    read = sorted((f.surface for f in faces), key=lambda x: x.domain()[0][0])
    _assert_same_surface(read[0], left)
    _assert_same_surface(read[1], right)


def test_read_step_converts_analytic_faces() -> None:
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeSphere

    sphere = occt.read_step(occt.write_step(BRepPrimAPI_MakeSphere(2.0).Shape()))
    assert [(f.source_type, f.converted) for f in sphere] == [("Geom_SphericalSurface", True)]
    s = sphere[0].surface
    u, v = grid(s, 13)
    r = np.linalg.norm(occt.evaluate(s, u, v, 0)[:, 0, 0], axis=1)
    assert np.abs(r - 2.0).max() <= 1e-12 * 2.0, "converted sphere leaves the sphere"

    box = occt.read_step(occt.write_step(BRepPrimAPI_MakeBox(1.0, 2.0, 3.0).Shape()))
    assert len(box) == 6 and all(f.source_type == "Geom_Plane" and f.converted for f in box)
    corners = np.concatenate([f.surface.poles.reshape(-1, 3) for f in box])
    assert np.allclose(corners.min(axis=0), 0.0, atol=1e-12) and np.allclose(corners.max(axis=0), [1, 2, 3])


def test_non_finite_tokens_are_detected() -> None:
    bad = b"#7 = CARTESIAN_POINT('',(1.E+00,NAN,0.E+00));"
    with pytest.raises(KernelError) as info:
        exchange._check_finite(exchange._STEP_STRING.sub(b"''", bad), "STEP")
    assert info.value.code == "non_finite_output"
    with pytest.raises(KernelError):
        exchange._check_finite(b"(-inf,0.)", "STEP")
    fine = b"#7 = PRODUCT('NAN INF',' INFINITE'); #8 = B_SPLINE_SURFACE_WITH_KNOTS(.F.);"
    exchange._check_finite(exchange._STEP_STRING.sub(b"''", fine), "STEP")


def test_write_refuses_bad_arguments(bicubic: BSplineSurface) -> None:
    from OCP.TopoDS import TopoDS_Shape

    with pytest.raises(InvalidInput) as info:
        occt.write_step(TopoDS_Shape())
    assert info.value.code == "null_shape"
    with pytest.raises(InvalidInput) as info:
        occt.write_step(bicubic, schema="AP203")
    assert info.value.code == "bad_schema"
    with pytest.raises(InvalidInput):
        occt.write_iges(object())


# ----------------------------------------------------------------- the degenerate octant


def test_octant_is_the_sphere_and_makes_a_valid_face() -> None:
    from OCP.BRep import BRep_Tool
    from OCP.BRepCheck import BRepCheck_Analyzer
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    from surfbridge.converters.occt import _compat

    s = octant()
    u, v = grid(s, 11)
    assert np.abs(np.linalg.norm(points(s, u, v), axis=1) - 1.0).max() <= 1e-15 * 4
    assert np.abs(np.linalg.norm(occt.evaluate(s, u, v, 0)[:, 0, 0], axis=1) - 1.0).max() <= 1e-15 * 4

    face = occt.make_face(s)
    assert BRepCheck_Analyzer(face).IsValid()
    degenerated = 0
    exp = TopExp_Explorer(face, TopAbs_EDGE)
    while exp.More():
        edge = _compat.static(TopoDS, "Edge")(exp.Current())
        degenerated += bool(_compat.static(BRep_Tool, "Degenerated")(edge))
        exp.Next()
    assert degenerated == 1, "the collapsed row of poles must become one degenerated edge"

    data = occt.write_step(face)
    assert b"RATIONAL_B_SPLINE_SURFACE" in data
    _assert_same_surface(occt.read_step(data)[0].surface, s)


# ----------------------------------------------------------------- mesh


def closest_distances(s: BSplineSurface, pts: np.ndarray, uv: np.ndarray, iterations: int = 12) -> np.ndarray:
    """Distance to the surface by Gauss-Newton from a starting uv (numpy only), clamped to the domain."""
    (u0, u1), (v0, v1) = s.domain()
    uv = uv.copy()
    for _ in range(iterations):
        d = s.derivatives(uv[:, 0], uv[:, 1], 1)
        r = pts - d[:, 0, 0]
        jac = np.stack([d[:, 1, 0], d[:, 0, 1]], -1)
        jtj = np.einsum("kia,kib->kab", jac, jac)
        jtr = np.einsum("kia,ki->ka", jac, r)
        uv += np.linalg.solve(jtj, jtr[..., None])[..., 0]
        uv[:, 0] = np.clip(uv[:, 0], u0, u1)
        uv[:, 1] = np.clip(uv[:, 1], v0, v1)
    return np.linalg.norm(pts - points(s, uv[:, 0], uv[:, 1]), axis=1)


def test_mesh_lies_on_the_surface_within_the_deflection(bicubic: BSplineSurface) -> None:
    size = size_of(bicubic)
    deflection = 1e-3 * size
    m = occt.mesh(occt.make_face(bicubic), deflection, 0.5)
    assert m.faces.shape[0] > 100 and m.visual.uv is not None and m.metadata["face_index"] is not None
    assert m.faces.dtype == np.int64 and m.vertices.dtype == np.float64
    assert m.faces.min() == 0 and m.faces.max() == m.vertices.shape[0] - 1
    assert np.all(m.metadata["face_index"] == 0)
    on = np.abs(points(bicubic, m.visual.uv[:, 0], m.visual.uv[:, 1]) - m.vertices).max()
    assert on <= 1e-12 * size, f"vertices leave the surface by {on:.3g}"
    tri = m.vertices[m.faces]
    centroids = tri.mean(axis=1)
    dist = closest_distances(bicubic, centroids, m.visual.uv[m.faces].mean(axis=1))
    assert dist.max() <= deflection, f"centroid {dist.max():.3g} from the surface, deflection {deflection:.3g}"
    assert dist.max() > 0.05 * deflection, "a flat mesh of a curved surface cannot be this close"


def test_mesh_orientation_follows_the_face(bicubic: BSplineSurface) -> None:
    face = occt.make_face(bicubic)
    for shape, sign in ((face, 1.0), (face.Reversed(), -1.0)):
        m = occt.mesh(shape, 2e-3, 0.5)
        assert m.visual.uv is not None
        tri = m.vertices[m.faces]
        tn = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
        uv = m.visual.uv[m.faces].mean(axis=1)
        d = bicubic.derivatives(uv[:, 0], uv[:, 1], 1)
        sn = unit_normals(d[:, 1, 0], d[:, 0, 1])
        assert np.all(sign * np.einsum("ij,ij->i", tn, sn) > 0.0)


def test_mesh_of_a_shell_tags_faces_and_leaves_the_shape_alone(bicubic: BSplineSurface) -> None:
    from OCP.BRep import BRep_Tool
    from OCP.TopLoc import TopLoc_Location

    from surfbridge.converters.occt import _compat

    shape = occt.make_shape([occt.segment(bicubic, 0.0, 0.45, 0.0, 1.0), occt.segment(bicubic, 0.45, 1.0, 0.0, 1.0)])
    m = occt.mesh(shape, 2e-3, 0.5)
    assert set(m.metadata["face_index"].tolist()) == {0, 1}
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer

    exp = TopExp_Explorer(shape, TopAbs_FACE)
    assert _compat.static(BRep_Tool, "Triangulation")(_compat.as_face(exp.Current()), TopLoc_Location()) is None


def bilinear(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> BSplineSurface:
    """The bilinear patch with corners S(0,0)=a, S(1,0)=b, S(0,1)=c, S(1,1)=d."""
    one, two = np.array([0.0, 1.0]), np.array([2, 2])
    return BSplineSurface(1, 1, one, two, one, two, np.array([[a, c], [b, d]], dtype=float))


def test_closed_shell_makes_an_outward_solid_and_mesh() -> None:
    import trimesh

    corner = [np.array([(i >> 0) & 1, (i >> 1) & 1, (i >> 2) & 1], dtype=float) for i in range(8)]
    quads = [(0, 1, 2, 3), (4, 5, 6, 7), (0, 1, 4, 5), (2, 3, 6, 7), (0, 2, 4, 6), (1, 3, 5, 7)]
    cube = [bilinear(*(corner[i] for i in q)) for q in quads]  # normals point every which way
    solid = occt.make_solid(occt.make_shape(cube))
    m = occt.mesh(solid, 1e-3, 0.5)
    tm = trimesh.Trimesh(np.array(m.vertices), np.array(m.faces), process=False)
    tm.merge_vertices()
    assert tm.is_watertight
    assert abs(tm.volume - 1.0) <= 1e-12, "reversed faces must be flipped: the unit cube's signed volume is +1"
    assert len(occt.read_step(occt.write_step(solid))) == 6
    with pytest.raises(InvalidInput) as info:
        occt.make_solid(cube[0])
    assert info.value.code == "not_closed"


@pytest.mark.parametrize(
    "lin, ang", [(np.nan, 0.5), (np.inf, 0.5), (0.0, 0.5), (-1.0, 0.5), (1e-3, 1e-4), (1e-3, np.nan)]
)
def test_mesh_refuses_deflections_occt_cannot_survive(bicubic: BSplineSurface, lin: float, ang: float) -> None:
    with pytest.raises(InvalidInput) as info:
        occt.mesh(bicubic, lin, ang)
    assert info.value.code == "bad_deflection"


@pytest.mark.parametrize("fmt", ["stl", "obj", "glb", "ply"])
def test_mesh_bytes_parse_back(bicubic: BSplineSurface, fmt: str) -> None:
    import trimesh

    m = occt.mesh(bicubic, 2e-3, 0.5)
    data = occt.mesh_bytes(m, fmt)
    back = trimesh.load(io.BytesIO(data), file_type=fmt, process=False, force="mesh")
    assert back.faces.shape == m.faces.shape
    if fmt == "stl":  # STL stores each triangle's three corners
        assert np.allclose(back.vertices.reshape(-1, 3, 3), m.vertices[m.faces], atol=1e-6)
        assert data[80:84] == np.uint32(m.faces.shape[0]).tobytes()  # binary STL header count
    else:
        assert back.vertices.shape == m.vertices.shape
        assert np.allclose(back.vertices, m.vertices, atol=1e-6)
        assert np.array_equal(back.faces, m.faces)
    with pytest.raises(InvalidInput):
        occt.mesh_bytes(m, "3mf")


# ----------------------------------------------------------------- OCCT's algorithms as oracles


def test_increase_degree_keeps_the_surface() -> None:
    rng = np.random.default_rng(51)
    for p, q in ((1, 2), (3, 3), (4, 1)):
        s = random_nurbs(rng, p, q)
        e = occt.increase_degree(s, p + 2, q + 1)
        assert (e.u_degree, e.v_degree) == (p + 2, q + 1)
        assert np.array_equal(e.u_knots, s.u_knots)
        assert np.array_equal(e.u_mults, s.u_mults + 2) and np.array_equal(e.v_mults, s.v_mults + 1)
        assert max_point_deviation(s, e, 11) <= 1e-12 * size_of(s)
    with pytest.raises(InvalidInput, match="degree"):
        occt.increase_degree(s, s.u_degree - 1, s.v_degree)
    with pytest.raises(InvalidInput, match="degree"):
        occt.increase_degree(s, limits.MAX_DEGREE + 1, s.v_degree)


def test_insert_knots_adds_multiplicity_and_keeps_the_surface() -> None:
    rng = np.random.default_rng(61)
    s = random_nurbs(rng, 3, 4)
    (u0, u1), (v0, v1) = s.domain()
    new_u = u0 + 0.37 * (u1 - u0)
    r = occt.insert_knots(s, "u", [new_u, u0 + 0.81 * (u1 - u0)], [2, 1])
    assert r.shape[0] == s.shape[0] + 3
    i = int(np.flatnonzero(np.isclose(r.u_knots, new_u, rtol=0, atol=1e-15))[0])
    assert r.u_mults[i] == 2
    assert max_point_deviation(s, r, 11) <= 1e-12 * size_of(s)
    r2 = occt.insert_knots(r, "u", [new_u], [1])  # an existing knot: its multiplicity grows by 1
    assert r2.u_mults[i] == 3 and r2.u_knots.size == r.u_knots.size
    rv = occt.insert_knots(s, "v", [v0 + 0.5 * (v1 - v0)], [4])
    assert rv.shape[1] >= s.shape[1] + 1
    assert max_point_deviation(s, rv, 11) <= 1e-12 * size_of(s)
    with pytest.raises(InvalidInput) as info:
        occt.insert_knots(s, "u", [u1 + 1.0], [1])
    assert info.value.code == "knot_out_of_domain"
    with pytest.raises(InvalidInput):
        occt.insert_knots(s, "w", [u0], [1])
    with pytest.raises(InvalidInput):
        occt.insert_knots(s, "u", [new_u], [0])


def test_segment_keeps_the_surface() -> None:
    rng = np.random.default_rng(71)
    s = random_nurbs(rng, 3, 2)
    (u0, u1), (v0, v1) = s.domain()
    a, b = u0 + 0.2 * (u1 - u0), u0 + 0.7 * (u1 - u0)
    c, d = v0 + 0.1 * (v1 - v0), v0 + 0.9 * (v1 - v0)
    seg = occt.segment(s, a, b, c, d)
    assert seg.domain() == ((a, b), (c, d))
    u, v = grid(seg, 11)
    assert np.abs(points(seg, u, v) - points(s, u, v)).max() <= 1e-12 * size_of(s)
    with pytest.raises(InvalidInput) as info:
        occt.segment(s, b, a, c, d)
    assert info.value.code == "bad_segment"


# ----------------------------------------------------------------- bad files


def test_readers_refuse_bad_files(bicubic: BSplineSurface) -> None:
    rng = np.random.default_rng(81)
    step = occt.write_step(bicubic)
    iges = occt.write_iges(bicubic)
    brep = occt.write_brep(bicubic)
    cases = {
        occt.read_step: [b"", b"   \n", rng.bytes(4000), step[: len(step) // 2], b"ISO-10303-21;\nHEADER;\nENDSEC;\n"],
        occt.read_iges: [b"", rng.bytes(4000), iges[: len(iges) // 3], step],
        occt.read_brep: [b"", rng.bytes(4000), step],
    }
    for read, inputs in cases.items():
        for data in inputs:
            with pytest.raises(InvalidInput) as info:
                read(data)
            assert info.value.code == "bad_file", (read.__name__, data[:40])
    assert len(occt.read_brep(brep)) == 1
    with pytest.raises(InvalidInput):
        occt.read_step("not bytes")  # type: ignore[arg-type]


# ----------------------------------------------------------------- shapes for users


def _surface_of(topods_face: object) -> BSplineSurface:
    from OCP.BRep import BRep_Tool

    from surfbridge.converters.occt import _compat

    return occt.from_geom(_compat.static(BRep_Tool, "Surface")(topods_face))


def test_to_build123d(bicubic: BSplineSurface) -> None:
    pytest.importorskip("build123d")
    from OCP.TopoDS import TopoDS_Face, TopoDS_Shell

    face = occt.to_build123d(bicubic)
    assert type(face).__name__ == "Face" and isinstance(face.wrapped, TopoDS_Face) and face.is_valid
    assert np.array_equal(_surface_of(face.wrapped).poles, bicubic.poles)
    halves = [occt.segment(bicubic, 0.0, 0.45, 0.0, 1.0), occt.segment(bicubic, 0.45, 1.0, 0.0, 1.0)]
    shell = occt.to_build123d(halves)
    assert type(shell).__name__ == "Shell" and isinstance(shell.wrapped, TopoDS_Shell)
    assert len(shell.faces()) == 2
    # OCCT's default-precision area integration (what build123d reports) is good to ~1%
    assert abs(shell.area - face.area) <= 1e-2 * face.area


def test_to_cadquery(bicubic: BSplineSurface) -> None:
    pytest.importorskip("cadquery")
    face = occt.to_cadquery(bicubic)
    assert type(face).__name__ == "Face" and face.isValid()
    assert np.array_equal(_surface_of(face.wrapped).poles, bicubic.poles)
    halves = [occt.segment(bicubic, 0.0, 0.45, 0.0, 1.0), occt.segment(bicubic, 0.45, 1.0, 0.0, 1.0)]
    shell = occt.to_cadquery(halves)
    assert type(shell).__name__ == "Shell" and len(shell.Faces()) == 2


@pytest.mark.skipif(importlib.util.find_spec("cadquery") is not None, reason="cadquery is installed")
def test_to_cadquery_without_cadquery_is_unsupported(bicubic: BSplineSurface) -> None:
    with pytest.raises(Unsupported, match="cadquery"):
        occt.to_cadquery(bicubic)
