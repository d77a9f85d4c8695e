"""Translational surfaces (math-spec §6): TV-6.1, native vs exact tensor form vs OCCT, bad inputs."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.constructions.translational import EXAMPLES, TranslationalSurface, curves_size
from surfbridge.converters.core.curves import BSplineCurve
from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.crosscheck import crosscheck
from surfbridge.schema import build_curve

from .conftest import spec_build

TV61 = {
    "translational_tv61": (0.8685756499954, 0.4412674277526, 1.8),
    "translational_tv61_rational": (0.9645398290999, 0.4412674277526, 1.544776119403),
}


def random_curve(r: np.random.Generator, start: np.ndarray, rational: bool) -> BSplineCurve:
    """A clamped B-spline curve starting at ``start`` (random degree 1..4, knots and weights)."""
    p = int(r.integers(1, 5))
    inner = np.sort(r.uniform(0.1, 0.9, int(r.integers(0, 3))))
    inner = inner[np.concatenate(([True], np.diff(inner) > 0.05))] if inner.size else inner
    knots = np.concatenate(([0.0], inner, [1.0]))
    mults = np.array([p + 1] + [int(r.integers(1, p + 1)) for _ in inner] + [p + 1])
    n = int(mults.sum()) - p - 1
    poles = start + np.cumsum(r.normal(scale=0.5, size=(n, 3)), axis=0)
    poles -= poles[0] - start
    return BSplineCurve(p, knots, mults, poles, r.uniform(0.3, 3.0, n) if rational else None)


@pytest.mark.parametrize("name", sorted(TV61))
def test_tv61_native_conversion_and_occt(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = spec_build(TranslationalSurface, EXAMPLES[name][1]())
    u, v = np.array([0.3]), np.array([0.6])
    expect = np.array(TV61[name])
    assert np.abs(s.derivatives(u, v, 0)[0, 0, 0] - expect).max() <= 1e-12
    conv = s.to_bspline()
    assert conv.exact and conv.max_error == 0.0
    patch = conv.patches[0]
    assert patch.rational and (patch.u_degree, patch.v_degree) == (2, 3)
    assert np.abs(patch.derivatives(u, v, 0)[0, 0, 0] - expect).max() <= 1e-12
    assert np.abs(kernel.evaluate(patch, u, v, 0)[0, 0, 0] - expect).max() <= 1e-12
    # and it is c1 + c2 - a evaluated from the curves themselves
    c1, c2 = s.c1, s.c2
    assert np.abs(c1(0.3)[0] + c2(0.6)[0] - c1(0.0)[0] - expect).max() <= 1e-12
    # weights are the products wA_i wB_j (math-spec §6)
    wa = c1.weights
    wb = np.ones(4) if c2.weights is None else c2.weights
    assert patch.weights is not None and np.array_equal(patch.weights, np.outer(wa, wb))


@pytest.mark.parametrize("name", sorted(EXAMPLES))
def test_crosscheck_with_step(name: str, kernel) -> None:  # type: ignore[no-untyped-def]
    s = spec_build(TranslationalSurface, EXAMPLES[name][1]())
    rep = crosscheck(s, kernel, samples=21, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    assert rep.exact and rep.max_point_deviation <= 1e-12 * rep.size
    assert rep.max_derivative_deviation <= 1e-12
    figures = {c.name: c.max_deviation for c in rep.checks}
    assert figures["closed_form_parallelogram"] <= 1e-14 * rep.size
    assert figures["closed_form_twist"] <= 1e-13 * rep.size
    assert figures["step_roundtrip"] <= 1e-12 * rep.size


def test_twist_vanishes_natively_and_in_occt(kernel, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    s = spec_build(TranslationalSurface, EXAMPLES["translational_tv61_rational"][1]())
    u, v = rng.uniform(size=30), rng.uniform(size=30)
    native = s.derivatives(u, v, 2)
    assert np.all(native[:, 1, 1] == 0.0)
    occt = kernel.evaluate(s.to_bspline().patches[0], u, v, 2)
    ref = np.abs(native[:, 1:, 0]).max()
    assert np.abs(occt[:, 1, 1]).max() <= 1e-12 * ref
    for k, l in ((1, 0), (0, 1), (2, 0), (0, 2)):
        assert np.abs(occt[:, k, l] - native[:, k, l]).max() <= 1e-9 * np.abs(native[:, k, l]).max()


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), r1=st.booleans(), r2=st.booleans())
def test_random_curves_native_equals_conversion_and_affine_invariance(seed: int, r1: bool, r2: bool) -> None:
    r = np.random.default_rng(seed)
    a = r.normal(size=3)
    c1, c2 = random_curve(r, a, r1), random_curve(r, a, r2)
    s = TranslationalSurface(c1, c2)
    u, v = r.uniform(size=40), r.uniform(size=40)
    nat = s.derivatives(u, v, 2)
    conv = s.to_bspline().patches[0].derivatives(u, v, 2)
    size = s.size()
    assert np.abs(nat[:, 0, 0] - conv[:, 0, 0]).max() <= 1e-12 * size
    for k, l in ((1, 0), (0, 1), (2, 0), (0, 2)):
        assert np.abs(nat[:, k, l] - conv[:, k, l]).max() <= 1e-9 * max(np.abs(nat[:, k, l]).max(), size)
    assert np.abs(conv[:, 1, 1]).max() <= 1e-9 * max(np.abs(nat[:, 1:, 0]).max(), size)
    # affine invariance: transforming the curves transforms the surface
    m = r.normal(size=(3, 3)) + 2 * np.eye(3)
    b = r.normal(size=3)

    def moved(c: BSplineCurve) -> BSplineCurve:
        return BSplineCurve(c.degree, c.knots, c.mults, c.poles @ m.T + b, c.weights)

    t = TranslationalSurface(moved(c1), moved(c2))
    assert np.abs(t.derivatives(u, v, 0)[:, 0, 0] - (nat[:, 0, 0] @ m.T + b)).max() <= 1e-12 * t.size()


def test_curves_are_reparametrized_onto_the_unit_interval() -> None:
    spec = EXAMPLES["translational_tv61"][1]()
    spec["c2"] = {**spec["c2"], "knot_vector": [2, 2, 2, 2, 5, 5, 5, 5]}
    s = spec_build(TranslationalSurface, spec)
    assert s.c2.domain() == (0.0, 1.0)
    assert np.abs(s.derivatives([0.3], [0.6], 0)[0, 0, 0] - TV61["translational_tv61"]).max() <= 1e-12
    # round trip through the canonical spec
    t = spec_build(TranslationalSurface, s.to_spec())
    assert t.to_spec() == s.to_spec()


def test_bezier_curves_accepted() -> None:
    s = spec_build(
        TranslationalSurface,
        {
            "kind": "translational",
            "c1": {"kind": "bezier_curve", "poles": [[0, 0, 0], [1, 0, 1], [2, 0, 0]]},
            "c2": {"kind": "bezier_curve", "poles": [[0, 0, 0], [0, 1, 0.5]]},
        },
    )
    # t(u, v) = (2u, v, 2u(1-u) + 0.5 v)
    u, v = np.array([0.25, 0.8]), np.array([0.5, 0.1])
    expect = np.stack([2 * u, v, 2 * u * (1 - u) + 0.5 * v], axis=-1)
    assert np.abs(s.derivatives(u, v, 0)[:, 0, 0] - expect).max() <= 1e-15


@pytest.mark.parametrize(
    ("mutate", "code", "field"),
    [
        (lambda s: s.pop("c1"), "schema_missing", ("c1",)),
        (lambda s: s.update(c2=[1, 2]), "schema_model_attributes_type", ("c2",)),
        (lambda s: s["c2"].update(kind="nurbs"), "schema_union_tag_invalid", ("c2",)),
        (lambda s: s["c1"]["poles"][1].__setitem__(0, float("nan")), "not_finite", ("c1", "poles", 1)),
        (lambda s: s["c1"]["weights"].__setitem__(1, -1.0), "weight_not_positive", ("c1", "weights", 1)),
        (lambda s: s["c2"]["poles"].__setitem__(0, [1, 0, 0.01]), "curves_not_joined", ("c2",)),
    ],
)
def test_bad_inputs(mutate, code: str, field: tuple) -> None:  # type: ignore[no-untyped-def,type-arg]
    spec = EXAMPLES["translational_tv61"][1]()
    mutate(spec)
    with pytest.raises(InvalidInput) as info:
        spec_build(TranslationalSurface, spec)
    assert info.value.code == code and info.value.field == field, info.value


def test_join_tolerance_is_relative_to_size() -> None:
    spec = EXAMPLES["translational_tv61"][1]()
    size = curves_size([build_curve(spec["c1"]), build_curve(spec["c2"])])  # sqrt(1.2² + 1² + 3²)
    assert size == pytest.approx(np.sqrt(1.44 + 1 + 9))
    spec["c2"]["poles"][0] = [1 + 0.2e-9 * size, 0, 0]
    s = spec_build(TranslationalSurface, spec)  # within 1e-9 x size: accepted, a = c1(0)
    assert np.array_equal(s.origin, [1, 0, 0])
    spec["c2"]["poles"][0] = [1 + 2e-9 * size, 0, 0]
    with pytest.raises(InvalidInput, match="c2 must start where c1 starts"):
        spec_build(TranslationalSurface, spec)
