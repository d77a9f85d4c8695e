"""Exercise 1 of Ch.9 §2: the pyramid de Casteljau algorithm against the control-curve one, and the exact
operation counts of both checked against counted runs of the code itself."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from surfbridge.converters.core.bezier import BezierSurface, bicubic_matrix_form
from surfbridge.converters.examples import example
from surfbridge.converters.ops.pyramid import (
    bilinear_step_count,
    control_curve_counts,
    control_curve_de_casteljau,
    control_curve_steps,
    pyramid_counts,
    pyramid_de_casteljau,
    pyramid_steps,
)

ROOT = Path(__file__).resolve().parents[1]


class Tally:
    def __init__(self) -> None:
        self.mul = self.add = self.sub = 0


class Counted:
    """A float that counts the arithmetic done on it; numpy object arrays call these per element."""

    __slots__ = ("x", "tally")

    def __init__(self, x: float, tally: Tally) -> None:
        self.x, self.tally = float(x), tally

    @staticmethod
    def _v(o: object) -> float:
        return o.x if isinstance(o, Counted) else float(o)  # type: ignore[arg-type]

    def __mul__(self, o: object) -> Counted:
        self.tally.mul += 1
        return Counted(self.x * self._v(o), self.tally)

    __rmul__ = __mul__

    def __add__(self, o: object) -> Counted:
        self.tally.add += 1
        return Counted(self.x + self._v(o), self.tally)

    __radd__ = __add__

    def __sub__(self, o: object) -> Counted:
        self.tally.sub += 1
        return Counted(self.x - self._v(o), self.tally)

    def __rsub__(self, o: object) -> Counted:
        self.tally.sub += 1
        return Counted(self._v(o) - self.x, self.tally)


def _counted_run(steps, net: np.ndarray, u: np.ndarray, v: np.ndarray) -> tuple[Tally, np.ndarray]:  # type: ignore[no-untyped-def]
    """Run ``steps`` (the module's own code) on object arrays of Counted numbers; per-run tally and values."""
    tally = Tally()
    k = u.size
    obj = np.empty((k, *net.shape), dtype=object)
    for idx in np.ndindex(obj.shape):
        obj[idx] = Counted(net[idx[1:]], tally)
    uo = np.array([Counted(x, tally) for x in u], dtype=object)
    vo = np.array([Counted(x, tally) for x in v], dtype=object)
    out = steps(obj, uo, vo)
    return tally, np.array([[e.x for e in row] for row in out])


# ----------------------------------------------------------------- the two algorithms agree
@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), m=st.integers(1, 14), n=st.integers(1, 14), rational=st.booleans())
def test_pyramid_equals_control_curves(seed: int, m: int, n: int, rational: bool) -> None:
    """Random nets of every shape (m != n included), rational ones on homogeneous points: to 1e-14 relative."""
    r = np.random.default_rng(seed)
    poles = r.normal(size=(m + 1, n + 1, 3))
    weights = r.uniform(0.2, 5.0, (m + 1, n + 1)) if rational else None
    s = BezierSurface(poles, weights)
    h = s.homogeneous()
    u, v = r.uniform(size=200), r.uniform(size=200)
    u[:2], v[:2] = (0.0, 1.0), (1.0, 0.0)  # corners
    a, b = pyramid_de_casteljau(h, u, v), control_curve_de_casteljau(h, u, v)
    assert np.abs(a - b).max() <= 1e-14 * np.abs(b).max()
    pts = a[:, :3] / a[:, 3:]
    ref = s.derivatives(u, v, 0)[:, 0, 0]  # BezierSurface's own evaluator (the control curves)
    assert np.abs(pts - ref).max() <= 1e-14 * max(1.0, np.abs(ref).max())


def test_text_vectors_by_the_pyramid() -> None:
    """TV-1.1 (24.924 at (0.3, 0.7), = U·M·P·Mᵀ·Vᵀ) and the bilinear saddle (X+Z)(Y+Z) = Z."""
    i, j = np.meshgrid(np.arange(4), np.arange(4), indexing="ij")
    scalar = (i + 10 * j + i**2 * j).astype(float)[..., None]
    x = pyramid_de_casteljau(scalar, np.array([0.3]), np.array([0.7]))[0, 0]
    assert x == pytest.approx(24.924, abs=1e-12)
    assert x == pytest.approx(bicubic_matrix_form(scalar[..., 0], 0.3, 0.7), abs=1e-12)
    saddle = np.asarray(example("bilinear_saddle")["poles"], dtype=float)
    u, v = np.random.default_rng(3).uniform(size=(2, 50))
    p = pyramid_de_casteljau(saddle, u, v)
    assert np.abs((p[:, 0] + p[:, 2]) * (p[:, 1] + p[:, 2]) - p[:, 2]).max() <= 1e-15


def test_chunks_and_shapes(rng: np.random.Generator) -> None:
    net = rng.normal(size=(3, 5, 2))
    u, v = rng.uniform(size=40000), rng.uniform(size=40000)  # more than one chunk
    a = pyramid_de_casteljau(net, u, v)
    assert a.shape == (40000, 2) and np.abs(a - control_curve_de_casteljau(net, u, v)).max() <= 1e-14
    for bad in (rng.normal(size=(1, 3, 3)), rng.normal(size=(3, 3))):
        with pytest.raises(ValueError):
            pyramid_de_casteljau(bad, u[:3], v[:3])
    with pytest.raises(ValueError):
        pyramid_de_casteljau(net, u[:3], v[:4])


# ----------------------------------------------------------------- exact operation counts
@settings(max_examples=30, deadline=None)
@given(m=st.integers(1, 7), n=st.integers(1, 7), dim=st.integers(1, 4))
def test_counts_match_counted_runs(m: int, n: int, dim: int) -> None:
    """The closed forms equal the multiplications, additions and subtractions the code performs (counted on
    object arrays: numpy applies the Python operators element by element), per point; the values agree."""
    r = np.random.default_rng(m * 100 + n * 10 + dim)
    k = 2
    net = r.normal(size=(m + 1, n + 1, dim))
    u, v = r.uniform(size=k), r.uniform(size=k)
    ref = control_curve_de_casteljau(net, u, v)
    for steps, counts in ((pyramid_steps, pyramid_counts), (control_curve_steps, control_curve_counts)):
        tally, values = _counted_run(steps, net, u, v)
        c = counts(m, n, dim)
        assert (tally.mul, tally.add, tally.sub) == (k * c.multiplications, k * c.additions, k * c.subtractions)
        assert np.abs(values - ref).max() <= 1e-13 * max(1.0, np.abs(ref).max())


def test_closed_forms() -> None:
    for m in range(1, 31):
        for n in range(1, 31):
            k = min(m, n)
            assert bilinear_step_count(m, n) == sum((m - s) * (n - s) for s in range(k))
            p, c = pyramid_counts(m, n), control_curve_counts(m, n)
            d = abs(m - n)
            assert p.lerps == d * (d + 1) // 2 and p.bilinear == bilinear_step_count(n, m)
            assert c.lerps == (n + 1) * m * (m + 1) // 2 + n * (n + 1) // 2 and c.bilinear == 0
            assert p.flops == p.multiplications + p.additions + p.subtractions
    for n in range(1, 31):  # bi-n: B = n(n+1)(2n+1)/6; per coordinate 4B vs 2L products
        assert bilinear_step_count(n, n) == n * (n + 1) * (2 * n + 1) // 6
        p, c = pyramid_counts(n, n, 1), control_curve_counts(n, n, 1)
        assert p.multiplications - 4 == 2 * n * (n + 1) * (2 * n + 1) // 3 and c.multiplications == n * (n + 1) * (
            n + 2
        )
    # products per coordinate: the pyramid wins for n <= 3, ties at n = 4, loses beyond; flops: wins for n <= 2
    cmp = [
        np.sign((pyramid_counts(n, n, 1).multiplications - 4) - control_curve_counts(n, n, 1).multiplications)
        for n in range(1, 9)
    ]
    assert cmp == [-1, -1, -1, 0, 1, 1, 1, 1]
    assert [pyramid_counts(n, n).flops < control_curve_counts(n, n).flops for n in range(1, 6)] == [
        True,
        True,
        False,
        False,
        False,
    ]
    with pytest.raises(ValueError):
        pyramid_counts(0, 3)


# ----------------------------------------------------------------- the benchmark's section writer
def test_bench_replaces_only_its_own_section(tmp_path: Path) -> None:
    spec = importlib.util.spec_from_file_location("bench_pyramid", ROOT / "bench" / "pyramid.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    out = tmp_path / "benchmarks.md"
    mod.replace_section(out, mod.HEADING + "\n\nfirst\n")
    assert out.read_text() == "# Benchmarks\n\n" + mod.HEADING + "\n\nfirst\n"
    out.write_text("# Benchmarks\n\n## Other\n\nkeep me\n\n" + mod.HEADING + "\n\nfirst\n\n## Later\n\nkeep too\n")
    mod.replace_section(out, mod.HEADING + "\n\nsecond\n")
    text = out.read_text()
    assert "first" not in text and "second" in text and "keep me" in text and "keep too" in text
    assert text.index("## Other") < text.index(mod.HEADING) < text.index("## Later")
