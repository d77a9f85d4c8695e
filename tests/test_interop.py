"""Kernel interop on whichever OCP line is installed (8.0 with build123d; 7.9 with the cadquery extra):
native vs OCCT, STEP round trip, shapes handed to build123d / cadquery."""

from __future__ import annotations

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters import crosscheck, example, occt
from surfbridge.converters.examples import example_names

from .conftest import random_nurbs


@pytest.mark.parametrize("name", example_names())
def test_every_example_passes_the_crosscheck_with_step(name: str) -> None:
    s = build(example(name))
    rep = crosscheck(s, occt, samples=15, step_roundtrip=True)
    assert rep.passed, [c for c in rep.checks if not c.passed]
    # exact conversions agree to rounding; approximations to their own reported error
    bound = 1e-12 * rep.size if rep.exact else 1.1 * rep.max_error + 1e-12 * rep.size
    assert rep.max_point_deviation <= bound
    assert {c.name for c in rep.checks} >= {"points", "du", "dv", "normals", "step_roundtrip", "op_elevate"}


def test_random_nurbs_degrees_1_to_9(rng: np.random.Generator) -> None:
    worst_pt = worst_der = worst_ang = 0.0
    for p in range(1, 10):
        for q in (1, (p % 4) + 2, 9 - p + 1):
            s = random_nurbs(rng, p, q)
            rep = crosscheck(s, occt, samples=9, operations_check=p <= 3)
            worst_pt = max(worst_pt, rep.max_point_deviation / rep.size)
            worst_der = max(worst_der, rep.max_derivative_deviation)
            worst_ang = max(worst_ang, rep.max_normal_angle_deg)
            assert rep.passed, (p, q, [c for c in rep.checks if not c.passed])
    assert worst_pt <= 1e-12 and worst_der <= 1e-9
    assert np.radians(worst_ang) <= 1e-9 * 1e3  # normals parallel (angle in radians, generous for near-degenerate)


def test_second_derivatives_match_occt(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 4, 5)
    u, v = rng.uniform(size=40), rng.uniform(size=40)
    ours = s.derivatives(u, v, 2)
    theirs = occt.evaluate(s, u, v, 2)
    for k, l in ((2, 0), (1, 1), (0, 2)):
        ref = np.abs(ours[:, k, l]).max()
        assert np.abs(ours[:, k, l] - theirs[:, k, l]).max() <= 1e-9 * ref


def test_shapes_for_users() -> None:
    s = build(example("nurbs_wave")).to_bspline().patches[0]
    face = occt.to_build123d(s)
    assert face.area > 0
    try:
        import cadquery  # noqa: F401
    except ImportError:
        with pytest.raises(Exception, match="cadquery"):
            occt.to_cadquery(s)
    else:
        cq_face = occt.to_cadquery(s)
        assert cq_face.Area() == pytest.approx(face.area, rel=1e-9)


@pytest.mark.parametrize("name", ["sphere_revolution", "torus_7", "ellipsoid_quadric", "skinning_tv_5_1"])
def test_closed_forms_hold_through_occt_and_step(name: str) -> None:
    rep = crosscheck(build(example(name)), occt, samples=15, step_roundtrip=True, operations_check=False)
    figures = {c.name: c for c in rep.checks if c.name.startswith("closed_form_")}
    bases = {n for n in figures if not n.endswith(("_occt", "_step"))}
    assert bases, figures
    for b in bases:
        for suffix in ("", "_occt", "_step"):
            c = figures[b + suffix]
            assert c.passed and c.max_deviation <= 1e-12 * rep.size, c
