"""Exact operations leave the surface unchanged (invariants; OCCT comparisons live in test_occt_ops)."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters import InvalidInput
from surfbridge.converters.core import operations as ops

from .conftest import random_nurbs


def _same(a, b, rng, nder=1, tol=1e-11):  # type: ignore[no-untyped-def]
    (u0, u1), (v0, v1) = b.domain()
    u, v = rng.uniform(u0, u1, 60), rng.uniform(v0, v1, 60)
    da, db = a.derivatives(u, v, nder), b.derivatives(u, v, nder)
    return float(np.abs(da - db).max() / max(1.0, np.abs(da).max())) <= tol


@settings(max_examples=40, deadline=None)
@given(p=st.integers(1, 7), q=st.integers(1, 7), seed=st.integers(0, 2**31 - 1))
def test_insert_elevate_segment_extract_are_exact(p: int, q: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    s = random_nurbs(rng, p, q)
    x = float(rng.uniform(0.05, 0.95))
    have = int(np.sum(np.isclose(s.u_knots, x, atol=0)))
    t = ops.insert_knots(s, "u", [x], [min(p, 1)]) if have == 0 else s
    assert _same(s, t, rng)
    e = ops.elevate(s, 1, 2)
    assert e.u_degree == p + 1 and e.v_degree == q + 2
    assert list(e.u_mults[1:-1]) == [m + 1 for m in s.u_mults[1:-1]]
    assert _same(s, e, rng, tol=1e-9)
    seg = ops.segment(s, 0.1, 0.8, 0.25, 0.9)
    assert seg.domain() == ((0.1, 0.8), (0.25, 0.9))
    assert _same(s, seg, rng)
    patches = ops.extract_bezier(s)
    assert len(patches) == s.u_knots.size - 1 and len(patches[0]) == s.v_knots.size - 1
    for row in patches:
        for b in row:
            assert b.u_mults.tolist() == [p + 1, p + 1] and b.v_mults.tolist() == [q + 1, q + 1]
            assert _same(s, b, rng)


def test_split_pieces_cover_the_surface(rng: np.random.Generator) -> None:
    s = random_nurbs(rng, 3, 2)
    a, b = ops.split(s, "v", 0.42)
    assert a.domain()[1] == (0.0, 0.42) and b.domain()[1] == (0.42, 1.0)
    assert _same(s, a, rng) and _same(s, b, rng)


@pytest.mark.parametrize(
    ("call", "code"),
    [
        (lambda s: ops.insert_knots(s, "u", [1.5]), "knot_outside_domain"),
        (lambda s: ops.insert_knots(s, "w", [0.5]), "bad_direction"),
        (lambda s: ops.insert_knots(s, "u", [0.5], [4]), "mult_out_of_range"),
        (lambda s: ops.elevate(s, 30, 0), "degree_out_of_range"),
        (lambda s: ops.elevate(s, -1, 0), "bad_increment"),
        (lambda s: ops.segment(s, 0.2, 0.2, 0, 1), "empty_segment"),
        (lambda s: ops.segment(s, -1, 0.5, 0, 1), "segment_outside_domain"),
        (lambda s: ops.split(s, "u", 1.0), "split_outside_domain"),
    ],
)
def test_bad_operation_inputs(call, code: str, rng: np.random.Generator) -> None:  # type: ignore[no-untyped-def]
    s = random_nurbs(rng, 3, 3, repeated=False)
    with pytest.raises(InvalidInput) as err:
        call(s)
    assert err.value.code == code
