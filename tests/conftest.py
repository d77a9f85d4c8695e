"""Shared fixtures: seeded random NURBS surfaces and helpers."""

from __future__ import annotations

import socket
from collections.abc import Mapping
from typing import Any

import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters.core.bspline import BSplineSurface


def pytest_sessionstart(session: pytest.Session) -> None:
    """Compile (or load from the cache) the evaluation kernels once, before any test or spawned worker."""
    from surfbridge import converters

    converters.warm()


def free_port() -> int:
    """A free TCP port on the loopback (for a live ``surfbridge serve`` a test starts)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def spec_build(cls: type[Any], spec: Mapping[str, Any]) -> Any:
    """``cls``'s construction from a surface object (its ``kind`` filled in), through the one path the
    library and the API share (``surfbridge.build``: the kind's model, then its ``build()``)."""
    s = build({**spec, "kind": spec.get("kind", cls.kind)})
    assert isinstance(s, cls), (type(s).__name__, cls.__name__)
    return s


def random_knots(rng: np.random.Generator, degree: int, n_spans: int, repeated: bool) -> tuple[list[float], list[int]]:
    """Clamped knots on [0, 1] with n_spans spans; some interior knots repeated (<= degree)."""
    inner = np.sort(rng.uniform(0.05, 0.95, n_spans - 1))
    inner = inner[np.concatenate(([True], np.diff(inner) > 0.02))] if inner.size else inner
    knots = [0.0, *inner.tolist(), 1.0]
    mults = [degree + 1] + [int(rng.integers(1, degree + 1)) if repeated else 1 for _ in inner] + [degree + 1]
    return knots, mults


def random_nurbs(
    rng: np.random.Generator, p: int, q: int, rational: bool = True, repeated: bool = True, spans: int = 3
) -> BSplineSurface:
    uk, um = random_knots(rng, p, int(rng.integers(1, spans + 1)), repeated)
    vk, vm = random_knots(rng, q, int(rng.integers(1, spans + 1)), repeated)
    nu, nv = sum(um) - p - 1, sum(vm) - q - 1
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    poles = np.stack([i / max(nu - 1, 1), j / max(nv - 1, 1), 0.0 * i], axis=-1) + rng.normal(
        scale=0.3, size=(nu, nv, 3)
    )
    weights = rng.uniform(0.2, 5.0, (nu, nv)) if rational else None
    return BSplineSurface(p, q, uk, um, vk, vm, poles, weights)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(20261213)


@pytest.fixture(scope="session")
def kernel():  # type: ignore[no-untyped-def]
    """The OCCT side of the cross-check (``converters.occt`` plus its oracles)."""
    from surfbridge.converters import occt

    return occt


# deterministic property tests: the same examples on every run (CI must not flake); run with
# HYPOTHESIS_PROFILE=explore for fresh random examples
from hypothesis import settings as _hsettings  # noqa: E402

_hsettings.register_profile("ci", derandomize=True, deadline=None)
_hsettings.register_profile("explore", derandomize=False, deadline=None)
_hsettings.load_profile(__import__("os").environ.get("HYPOTHESIS_PROFILE", "ci"))
