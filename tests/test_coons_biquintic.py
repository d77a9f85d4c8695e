"""The biquintically blended Coons patch (Ch.7 §7.1, quintic Hermite blending): precision, interpolation of
the boundary data to second order (numpy and OCCT), the 6 x 6 corner matrix and its consistency rules."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge import KINDS
from surfbridge.converters.constructions.coons import (
    EXAMPLES,
    CoonsBicubic,
    CoonsBiquintic,
    bezier_boundary_data,
    reversed_curve,
)
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck

from .conftest import spec_build

EXAMPLE = "coons_biquintic_from_surface"
CORNER_FIELDS = {(1, 1): "twists", (2, 1): "duuv_at_corners", (1, 2): "duvv_at_corners", (2, 2): "duuvv_at_corners"}


def _sextic() -> BSplineSurface:
    i, j = np.meshgrid(np.arange(7), np.arange(7), indexing="ij")
    net = np.stack([i / 6, j / 6, 0.05 * i**2 - 0.2 * j + 0.3 * ((i + j) % 2)], axis=-1)
    return BSplineSurface(6, 6, [0, 1], [7, 7], [0, 1], [7, 7], net)


def boundary_data(f: BSplineSurface) -> dict:  # type: ignore[type-arg]
    """coons_biquintic fields of a clamped polynomial B-spline surface f on [0, 1]², exactly.

    ``∂_u^k f(e, v) = Σ_j N_j(v) [∂_u^k Σ_i P_ij N_i(u)]_{u=e}``: a curve in v with f's v-knots whose
    poles are the k-th derivatives at e of the u-curves through the pole columns (and likewise in v).
    """
    p, q = f.u_degree, f.v_degree
    col = lambda j: BSplineCurve(p, f.u_knots, f.u_mults, f.poles[:, j])  # noqa: E731
    row = lambda i: BSplineCurve(q, f.v_knots, f.v_mults, f.poles[i, :])  # noqa: E731
    out: dict = {"kind": "coons_biquintic"}  # type: ignore[type-arg]
    nu, nv = f.shape
    for k in range(3):
        for e in (0, 1):
            du = np.array([col(j).derivatives(np.array([float(e)]), k)[0, k] for j in range(nv)])
            dv = np.array([row(i).derivatives(np.array([float(e)]), k)[0, k] for i in range(nu)])
            pre_u, pre_v = ("d" + "u" * k + "_", "d" + "v" * k + "_") if k else ("", "")
            out[f"{pre_u}at_u{e}"] = BSplineCurve(q, f.v_knots, f.v_mults, du).to_spec()
            out[f"{pre_v}at_v{e}"] = BSplineCurve(p, f.u_knots, f.u_mults, dv).to_spec()
    ends = np.array([0.0, 1.0])
    d = f.derivatives(np.repeat(ends, 2), np.tile(ends, 2), 4).reshape(2, 2, 5, 5, 3)
    for (k, l), name in CORNER_FIELDS.items():
        out[name] = d[:, :, k, l].tolist()
    return out


def _example() -> CoonsBiquintic:
    return spec_build(CoonsBiquintic, EXAMPLES[EXAMPLE][1]())


# ----------------------------------------------------------------- the corner information matrix
def test_corner_matrix_is_the_surface_derivatives_at_the_corners() -> None:
    """K[2k+e, 2l+f] = ∂_u^k ∂_v^l f(e, f) for k, l = 0, 1, 2 (6 x 6), read from the curves alone."""
    f = _sextic()
    spec = boundary_data(f)
    for name in CORNER_FIELDS.values():
        spec.pop(name)
    s = spec_build(CoonsBiquintic, spec)
    k_mat = s.data().corners
    assert k_mat.shape == (6, 6, 3) and s.data().order == 2
    ends = np.array([0.0, 1.0])
    d = f.derivatives(np.repeat(ends, 2), np.tile(ends, 2), 4).reshape(2, 2, 5, 5, 3)
    for k in range(3):
        for l in range(3):
            for e in (0, 1):
                for g in (0, 1):
                    want = d[e, g, k, l]
                    assert np.abs(k_mat[2 * k + e, 2 * l + g] - want).max() <= 1e-11 * max(1, np.abs(want).max())
    # given corner data agreeing with the curves changes nothing
    t = spec_build(CoonsBiquintic, boundary_data(f))
    assert np.abs(t.data().corners - k_mat).max() <= 1e-11 * np.abs(k_mat).max()
    assert t.twists is not None and t.twists.shape == (2, 2, 3) and not t.twists.flags.writeable


# ----------------------------------------------------------------- biquintic precision
def test_reproduces_a_biquintic_bezier_from_its_own_data(rng: np.random.Generator) -> None:
    """A single-span biquintic f: the Boolean sum and its exact conversion are f (points, first and second
    derivatives), and the converted poles are f's poles."""
    net = (
        rng.normal(size=(6, 6, 3))
        + np.stack(np.meshgrid(np.arange(6), np.arange(6), [0], indexing="ij"), -1)[..., 0, :]
    )
    f = BSplineSurface(5, 5, [0, 1], [6, 6], [0, 1], [6, 6], net)
    for spec in (bezier_boundary_data(net, order=2), boundary_data(f)):
        s = spec_build(CoonsBiquintic, spec)
        g = np.linspace(0, 1, 11)
        uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
        ref = f.derivatives(uu, vv, 2)
        scale = np.abs(ref).max()
        assert np.abs(s.derivatives(uu, vv, 2) - ref).max() <= 1e-12 * scale
        conv = s.to_bspline()
        patch = conv.patches[0]
        assert conv.exact and conv.max_error == 0.0 and "H2B" in conv.method
        assert (patch.u_degree, patch.v_degree) == (5, 5) and np.abs(patch.poles - net).max() <= 1e-12
        assert np.abs(patch.derivatives(uu, vv, 2) - ref).max() <= 1e-12 * scale


@settings(max_examples=12, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), p=st.integers(1, 5), q=st.integers(1, 5), v_spans=st.integers(1, 3))
def test_quintic_precision_along_u_with_a_spline_along_v(seed: int, p: int, q: int, v_spans: int) -> None:
    """P1 ⊕ P2 = I - (I - P1)(I - P2): f of degree <= 5 along u (one span), any spline along v, is reproduced."""
    r = np.random.default_rng(seed)
    inner = np.sort(r.uniform(0.1, 0.9, v_spans - 1))
    inner = inner[np.concatenate(([True], np.diff(inner) > 0.05))] if inner.size else inner
    v_knots = np.concatenate(([0.0], inner, [1.0]))
    v_mults = np.array([q + 1] + [int(r.integers(1, q + 1)) for _ in inner] + [q + 1])
    nv = int(v_mults.sum()) - q - 1
    i, j = np.meshgrid(np.arange(p + 1), np.arange(nv), indexing="ij")
    poles = np.stack([i / p, j / max(nv - 1, 1), 0 * i], -1) + r.normal(scale=0.3, size=(p + 1, nv, 3))
    f = BSplineSurface(p, q, [0, 1], [p + 1, p + 1], v_knots, v_mults, poles)
    s = spec_build(CoonsBiquintic, boundary_data(f))
    u, v = r.uniform(size=60), r.uniform(size=60)
    ref = f.derivatives(u, v, 2)
    scale = max(1.0, np.abs(ref).max())
    assert np.abs(s.derivatives(u, v, 2) - ref).max() <= 1e-11 * scale
    patch = s.to_bspline().patches[0]
    assert patch.u_degree == 5 and patch.v_degree == max(5, q)
    assert np.abs(patch.derivatives(u, v, 2) - ref).max() <= 1e-11 * scale


def test_bicubic_patch_of_the_same_data_is_not_the_surface() -> None:
    """The second derivative data matter: on the bisextic example the biquintic interpolates S_uu at the
    boundary, the bicubic of the same first-order data does not."""
    spec = EXAMPLES[EXAMPLE][1]()
    cubic_fields = set(KINDS["coons_bicubic"].model.model_fields)
    first_order = {k: v for k, v in spec.items() if k in cubic_fields} | {"kind": "coons_bicubic"}
    quintic, cubic = spec_build(CoonsBiquintic, spec), spec_build(CoonsBicubic, first_order)
    t = np.linspace(0, 1, 21)
    want = quintic.duu_at_u0(t)
    assert np.abs(quintic.derivatives(0 * t, t, 2)[:, 2, 0] - want).max() <= 1e-12
    assert np.abs(cubic.derivatives(0 * t, t, 2)[:, 2, 0] - want).max() > 0.1
    f = _sextic()
    g = np.linspace(0, 1, 9)
    uu, vv = (a.ravel() for a in np.meshgrid(g, g, indexing="ij"))
    # f is bisextic: not reproduced, but closer to the biquintic than to the bicubic patch
    dq = np.abs(quintic.derivatives(uu, vv, 0) - f.derivatives(uu, vv, 0)).max()
    dc = np.abs(cubic.derivatives(uu, vv, 0) - f.derivatives(uu, vv, 0)).max()
    assert 1e-4 < dq < dc


# ----------------------------------------------------------------- boundary data interpolated, through OCCT
def test_example_crosscheck_with_step(kernel) -> None:  # type: ignore[no-untyped-def]
    s = _example()
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_error == 0.0 and rep.patches == 1
    assert rep.max_point_deviation <= 1e-13 * rep.size and rep.max_derivative_deviation <= 1e-13
    figures = {c.name: c.max_deviation for c in rep.checks}
    assert figures["closed_form_boundary"] <= 1e-15 * rep.size
    assert figures["closed_form_cross_boundary"] <= 1e-13 * rep.size
    assert figures["step_roundtrip"] <= 1e-13 * rep.size
    patch = s.to_bspline().patches[0]
    assert (patch.u_degree, patch.v_degree) == (6, 6) and patch.shape == (7, 7)


def test_boundary_first_and_second_cross_derivatives_interpolated(kernel) -> None:  # type: ignore[no-untyped-def]
    """S, S_u, S_uu on u = 0, 1 and S, S_v, S_vv on v = 0, 1 equal the given curves: natively, on the
    converted patch in numpy, and on the converted patch evaluated by OCCT (D2)."""
    s = _example()
    patch = s.to_bspline().patches[0]
    t = np.linspace(0, 1, 31)
    zero, one = np.zeros_like(t), np.ones_like(t)
    cases = []
    for k in range(3):
        pre_u, pre_v = ("d" + "u" * k + "_", "d" + "v" * k + "_") if k else ("", "")
        cases += [
            (getattr(s, f"{pre_u}at_u0"), zero, t, (k, 0)),
            (getattr(s, f"{pre_u}at_u1"), one, t, (k, 0)),
            (getattr(s, f"{pre_v}at_v0"), t, zero, (0, k)),
            (getattr(s, f"{pre_v}at_v1"), t, one, (0, k)),
        ]
    worst = {"native": 0.0, "numpy": 0.0, "occt": 0.0}
    for curve, u, v, (k, l) in cases:
        want = curve(t)
        scale = max(1.0, float(np.abs(want).max()))
        for name, got in (
            ("native", s.derivatives(u, v, 2)),
            ("numpy", patch.derivatives(u, v, 2)),
            ("occt", kernel.evaluate(patch, u, v, 2)),
        ):
            worst[name] = max(worst[name], float(np.abs(got[:, k, l] - want).max() / scale))
    assert worst["native"] <= 1e-13 and worst["numpy"] <= 1e-12 and worst["occt"] <= 1e-11, worst


def test_rational_boundary_common_denominator(kernel) -> None:  # type: ignore[no-untyped-def]
    """at_v0 made rational (a middle weight only: its value and first two derivatives at both ends stay), exact
    common-denominator conversion of bidegree (12, 6), cross-checked."""
    spec = EXAMPLES[EXAMPLE][1]()
    w = [1.0, 1.0, 1.0, 2.5, 1.0, 1.0, 1.0]
    spec["at_v0"] = {**spec["at_v0"], "weights": w}
    s = spec_build(CoonsBiquintic, spec)
    conv = s.to_bspline()
    assert conv.exact and "common-denominator" in conv.method
    assert conv.patches[0].rational and (conv.patches[0].u_degree, conv.patches[0].v_degree) == (12, 6)
    rep = crosscheck(s, kernel, samples=13, operations_check=False)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    figures = {c.name: c.max_deviation for c in rep.checks}
    assert figures["closed_form_boundary"] <= 1e-14 * rep.size
    assert figures["closed_form_cross_boundary"] <= 1e-11 * rep.size
    t = np.linspace(0, 1, 11)
    d = conv.patches[0].derivatives(t, np.zeros_like(t), 2)
    assert np.abs(d[:, 0, 0] - s.at_v0(t)).max() <= 1e-13
    assert np.abs(d[:, 0, 2] - s.dvv_at_v0(t)).max() <= 1e-9


# ----------------------------------------------------------------- consistency rules and bad inputs
@pytest.mark.parametrize(
    ("mutate", "code", "field"),
    [
        (lambda s: s["at_u1"]["poles"][0].__setitem__(0, 3.0), "corner_mismatch", ("at_u1",)),
        # S_u(0, 0) from du_at_u0 must be at_v0'(0)
        (lambda s: s["du_at_u0"]["poles"][0].__setitem__(2, 9.0), "inconsistent_cross_derivative", ("du_at_u0",)),
        # S_uu(1, 1) from duu_at_u1 must be at_v1''(1)
        (lambda s: s["duu_at_u1"]["poles"][-1].__setitem__(1, 9.0), "inconsistent_cross_derivative", ("duu_at_u1",)),
        # S_vv(0, 0) from dvv_at_v0 must be at_u0''(0)
        (lambda s: s["dvv_at_v0"]["poles"][0].__setitem__(2, 9.0), "inconsistent_cross_derivative", ("dvv_at_v0",)),
        # given corner data that differ from what the curves imply
        (lambda s: s["twists"][1][0].__setitem__(2, 5.0), "inconsistent_twist", ("twists", 1, 0)),
        (lambda s: s["duuv_at_corners"][0][1].__setitem__(0, 5.0), "inconsistent_twist", ("duuv_at_corners", 0, 1)),
        (lambda s: s["duvv_at_corners"][1][1].__setitem__(1, 5.0), "inconsistent_twist", ("duvv_at_corners", 1, 1)),
        (lambda s: s["duuvv_at_corners"][0][0].__setitem__(2, 9.0), "inconsistent_twist", ("duuvv_at_corners", 0, 0)),
        # the curves disagree among themselves on S_uuv(0, 0): d/dv duu_at_u0 vs d²/du² dv_at_v0
        (lambda s: s["duu_at_u0"]["poles"][1].__setitem__(2, 40.0), "inconsistent_twist", ("duuv_at_corners", 0, 0)),
        # ... on S_uuvv(1, 0), with no corner data given (the field named is the one that would hold it)
        (
            lambda s: [s.pop(n) for n in CORNER_FIELDS.values()] and s["dvv_at_v0"]["poles"][-3].__setitem__(2, 40.0),
            "inconsistent_twist",
            ("duuvv_at_corners", 1, 0),
        ),
        (lambda s: s.pop("duu_at_u1"), "schema_missing", ("duu_at_u1",)),
        (lambda s: s.pop("dvv_at_v0"), "schema_missing", ("dvv_at_v0",)),
        (lambda s: s.update(duvv_at_corners=[[1, 2, 3]]), "schema_list_type", ("duvv_at_corners", 0, 0)),
        (lambda s: s.update(duuvv_at_corners=[[[1, 2]] * 2] * 2), "bad_shape", ("duuvv_at_corners",)),
        (
            lambda s: s.update(
                dvv_at_v1={"kind": "bspline_curve", "degree": 0, "knot_vector": [0, 1], "poles": [[0] * 3]}
            ),
            "degree_out_of_range",
            ("dvv_at_v1", "degree"),
        ),
        (lambda s: s["duu_at_u0"]["poles"][2].__setitem__(0, float("nan")), "not_finite", ("duu_at_u0", "poles", 2)),
    ],
)
def test_consistency_rules_and_bad_inputs(mutate, code: str, field: tuple) -> None:  # type: ignore[no-untyped-def,type-arg]
    spec = EXAMPLES[EXAMPLE][1]()
    mutate(spec)
    with pytest.raises(InvalidInput) as info:
        spec_build(CoonsBiquintic, spec)
    assert info.value.code == code and info.value.field == field, info.value


def test_reversed_boundary_is_reoriented_with_its_derivative_curves() -> None:
    spec = EXAMPLES[EXAMPLE][1]()
    ref = spec_build(CoonsBiquintic, spec)
    assert ref.reversed_on_input == ()
    for boundary, companions in (("at_v1", ("dv_at_v1", "dvv_at_v1")), ("at_u0", ("du_at_u0", "duu_at_u0"))):
        flipped = dict(spec)
        for name in (boundary, *companions):
            flipped[name] = reversed_curve(getattr(ref, name)).to_spec()
        s = spec_build(CoonsBiquintic, flipped)
        assert s.reversed_on_input == (boundary,)
        assert f"boundaries reversed on input: {boundary}" in s.to_bspline().method
        g = np.linspace(0, 1, 7)
        assert np.abs(s.derivatives(g, g[::-1], 2) - ref.derivatives(g, g[::-1], 2)).max() <= 1e-12


def test_spec_round_trips_and_corner_fields_are_optional() -> None:
    s = _example()
    spec = s.to_spec()
    assert spec["kind"] == "coons_biquintic" and set(CORNER_FIELDS.values()) <= set(spec)
    t = spec_build(CoonsBiquintic, spec)
    assert t.to_spec() == spec
    g = np.linspace(0, 1, 5)
    assert np.abs(t.derivatives(g, g[::-1], 2) - s.derivatives(g, g[::-1], 2)).max() == 0.0
    bare = {k: v for k, v in spec.items() if k not in CORNER_FIELDS.values()}
    b = spec_build(CoonsBiquintic, bare)
    assert all(getattr(b, n) is None for n in CORNER_FIELDS.values())
    assert set(b.to_spec()) == set(bare)
    assert np.abs(b.data().corners - s.data().corners).max() <= 1e-12 * np.abs(s.data().corners).max()


def test_grid_evaluation_equals_scattered(rng: np.random.Generator) -> None:
    s = _example()
    us, vs = rng.uniform(size=6), rng.uniform(size=5)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    grid = s.derivatives_grid(us, vs, 2)
    assert np.abs(grid.reshape(30, 3, 3, 3) - s.derivatives(uu.ravel(), vv.ravel(), 2)).max() <= 1e-13
    assert np.all(grid[..., 2, 1, :] == 0.0) and np.all(grid[..., 1, 2, :] == 0.0)
