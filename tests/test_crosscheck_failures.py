"""The cross-check shown to fail: real constructions handed a deliberately wrong conversion.

Each test takes a built-in example, builds a wrong ``Conversion`` (one pole moved, two interior
multiplicities swapped, one weight set to 1, a rational patch made polynomial) and hands it to
``crosscheck`` through ``_WrongConversion``, which answers that conversion from ``to_bspline`` and
leaves the native evaluator, the model's size, the samples, the closed forms and the OCCT oracles to
the construction itself.

The oracle for every figure of the report is a second computation of what OCCT must see on the wrong
patches: the numpy Cox-de Boor evaluator of the same wrong patches (``_predicted``), and for the
single-pole and single-weight faults a closed form built from the basis functions (a pole moved by d
moves S(u, v) by exactly R_ij(u, v) d, R_ij the rational basis function; a weight changed by dw moves it
by dw N_ij (P_ij - S) / (W + dw N_ij)). Each check must report the predicted figure and pass exactly
when that figure is within its tolerance: the check that sees the fault fails, the ones that cannot
see it (the native closed forms, the OCCT oracles, which compare the *native* points, and the
operation checks, which run numpy and OCCT on the same wrong patch) still pass.

Tolerances (``converters/crosscheck.py``): a rational basis function is at most 1, so a pole moved by
d moves no point by more than d. With a point tolerance of 1e-9 x size (what every conversion had), a
pole moved by 1e-9 x size could never fail the point check or the STEP round trip, and on the
hemisphere (max R_ij = 0.077) the whole report passed. Exact conversions are therefore held to
``EXACT_RELATIVE_TOLERANCE`` = 1e-11 x size (they agree with OCCT to 6e-15 x size at worst over every
built-in example), approximate ones keep 1e-9 x size: ``test_pole_moved_by_1e9_size`` shows the point
check failing on every construction, the hemisphere included, and
``test_smallest_pole_move_the_point_check_sees`` moves the pole by just above and below
tolerance / max R_ij, the smallest move the point check can see.
"""

from __future__ import annotations

import dataclasses
from typing import Any, cast

import numpy as np
import pytest

import surfbridge
from surfbridge.converters.core.bspline import BSplineSurface
from surfbridge.converters.core.evaluation import unit_normals
from surfbridge.converters.core.surface import Conversion, Surface
from surfbridge.converters.crosscheck import (
    DEFAULT_RELATIVE_TOLERANCE,
    DERIVATIVE_RELATIVE_TOLERANCE,
    EXACT_RELATIVE_TOLERANCE,
    NORMAL_ANGLE_TOLERANCE_DEG,
    CrosscheckReport,
    crosscheck,
    sample_params,
)

#: cross-check samples per direction (crosscheck's default).
SAMPLES = 21
#: a direction for pole moves, not aligned with any axis, radius or normal of the examples.
DIRECTION = np.array([1.0, 2.0, 3.0]) / np.sqrt(14.0)
#: margin by which a move is put just above (or below) the smallest move a check can see.
MARGIN = 0.01

#: a revolution (7-point circle, one patch), a revolution in two patches with parameter scales, a Coons
#: patch, the hemisphere (Thm 7.5.3) and a rational B-spline.
POLE_CASES = [
    "revolution_vase_seven_point",
    "revolution_partial_biquadratic",
    "coons_bilinear_mixed",
    "hemisphere",
    "nurbs_wave",
]
#: conversions with two distinct interior knots of different multiplicity in one direction.
SWAP_CASES = ["revolution_vase_seven_point", "coons_bilinear_mixed", "nurbs_wave"]
#: rational conversions.
WEIGHT_CASES = ["revolution_vase_seven_point", "coons_bilinear_rational", "hemisphere", "nurbs_wave"]


class _WrongConversion:
    """A construction whose ``to_bspline`` answers ``conversion``; every other attribute is the construction's.

    The construction's own methods still see its own conversion (``size()`` is the true model size).
    """

    def __init__(self, surface: Surface, conversion: Conversion) -> None:
        self._surface = surface
        self._conversion = conversion

    def to_bspline(self) -> Conversion:
        return self._conversion

    def __getattr__(self, name: str) -> Any:
        return getattr(self._surface, name)


def _wrapped(surface: Surface, conversion: Conversion) -> Surface:
    return cast(Surface, _WrongConversion(surface, conversion))


def _patch_like(
    p: BSplineSurface,
    *,
    poles: np.ndarray | None = None,
    weights: np.ndarray | None | str = "same",
    u_mults: np.ndarray | None = None,
    v_mults: np.ndarray | None = None,
) -> BSplineSurface:
    """A new patch with ``p``'s knots and degrees and the given replacements (validated by the constructor)."""
    return BSplineSurface(
        p.u_degree,
        p.v_degree,
        p.u_knots,
        p.u_mults if u_mults is None else u_mults,
        p.v_knots,
        p.v_mults if v_mults is None else v_mults,
        p.poles if poles is None else poles,
        p.weights if isinstance(weights, str) else weights,
        p.u_periodic,
        p.v_periodic,
    )


def _replace_patch(conversion: Conversion, k: int, patch: BSplineSurface) -> Conversion:
    patches = list(conversion.patches)
    patches[k] = patch
    return dataclasses.replace(conversion, patches=tuple(patches))


def _on_patch(conversion: Conversion, k: int, u: np.ndarray, v: np.ndarray, fn: Any) -> np.ndarray:
    """``fn(patch_params_u, patch_params_v)`` on the samples that the conversion maps to patch ``k``, 0 elsewhere."""
    idx, pu, pv = conversion.param_map(u, v)
    sel = np.asarray(idx) == k
    first = fn(np.asarray(pu)[sel], np.asarray(pv)[sel])
    out = np.zeros((u.size,) + first.shape[1:])
    out[sel] = first
    return out


def _patch_derivatives(conversion: Conversion, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Points and first derivatives of the conversion's patches (numpy), in the construction's parameters."""
    assert conversion.jacobian is None and conversion.inverse_jacobian is None, "examples with affine maps only"
    idx, pu, pv = (np.asarray(a) for a in conversion.param_map(u, v))
    out = np.zeros((u.size, 2, 2, 3))
    for k in np.unique(idx):
        sel = idx == k
        out[sel] = conversion.patches[int(k)].derivatives(pu[sel], pv[sel], 1)
    if conversion.scales is not None:
        su, sv = (np.asarray(a, dtype=np.float64) for a in conversion.scales(u, v))
        out[:, 1, 0] *= su[:, None]
        out[:, 0, 1] *= sv[:, None]
    return out


def _angle_deg(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1)))


def _predicted(surface: Surface, conversion: Conversion) -> dict[str, Any]:
    """What the cross-check must report when OCCT evaluates ``conversion``, computed with numpy instead.

    Returns ``points`` (per-sample |native - patches|), ``du`` / ``dv`` (max difference relative to the native
    max |dS|), ``normals`` (max angle in degrees where both normals are defined) and ``closed_form`` (name ->
    max residual of the construction's closed forms on the patches' points).
    """
    u, v = sample_params(surface, SAMPLES)
    native = surface.derivatives(u, v, 1)
    theirs = _patch_derivatives(conversion, u, v)
    out: dict[str, Any] = {"points": np.linalg.norm(native[:, 0, 0] - theirs[:, 0, 0], axis=-1)}
    for name, d in (("du", (1, 0)), ("dv", (0, 1))):
        ref = float(np.linalg.norm(native[:, d[0], d[1]], axis=-1).max())
        out[name] = float(np.linalg.norm(native[:, d[0], d[1]] - theirs[:, d[0], d[1]], axis=-1).max()) / ref
    n_native = unit_normals(native[:, 1, 0], native[:, 0, 1])
    n_theirs = unit_normals(theirs[:, 1, 0], theirs[:, 0, 1])
    defined = (np.linalg.norm(n_native, axis=-1) > 0.5) & (np.linalg.norm(n_theirs, axis=-1) > 0.5)
    out["normals"] = float(_angle_deg(n_native[defined], n_theirs[defined]).max())
    out["closed_form"] = {name: float(np.abs(r).max()) for name, r in surface.closed_form(theirs[:, 0, 0], u, v)}
    return out


def _checks(report: CrosscheckReport) -> dict[str, Any]:
    return {c.name: c for c in report.checks}


def _assert_report(report: CrosscheckReport, control: CrosscheckReport, predicted: dict[str, Any], what: str) -> None:
    """Every check reports its predicted figure and passes exactly when that figure is within its tolerance.

    The figures compared are numpy's and OCCT's evaluation of the same patches, which agree to rounding:
    the allowance is 1e-6 of the figure plus 8x the control run's figure of the same check (native vs OCCT on
    the right patches, i.e. the rounding of both evaluators) plus 64 ulps of its scale.
    """
    eps = np.finfo(float).eps
    size = report.size
    checks, before = _checks(report), _checks(control)
    assert set(checks) == set(before), what
    pts = float(predicted["points"].max())
    for name, c in checks.items():
        c0 = before[name]
        if name.startswith("op_"):  # numpy and OCCT operate on the same (wrong) patch: they still agree
            assert c.passed and c.max_deviation <= c.tolerance, (what, c)
            continue
        if name.startswith("occt_") or (name.startswith("closed_form_") and not name.endswith(("_occt", "_step"))):
            # the OCCT oracles and the native closed forms see the native points only: unchanged
            assert c.max_deviation == pytest.approx(c0.max_deviation, rel=1e-12, abs=64 * eps * size), (what, c, c0)
            assert c.passed == c0.passed, (what, c, c0)
            continue
        if name in ("points", "step_roundtrip"):
            pred, scale = pts, size
        elif name in ("du", "dv"):
            pred, scale = predicted[name], 1.0
        elif name == "normals":
            pred, scale = predicted["normals"], 1.0
        elif name.startswith("closed_form_"):
            pred, scale = predicted["closed_form"][name[len("closed_form_") :].rsplit("_", 1)[0]], size
        else:  # pragma: no cover - a check this test does not know: make it known
            raise AssertionError(f"unexpected check {name}")
        allowance = 1e-6 * pred + 8.0 * c0.max_deviation + 64 * eps * scale
        assert abs(c.max_deviation - pred) <= allowance, (what, name, c.max_deviation, pred, allowance)
        assert abs(pred - c.tolerance) > allowance, (what, name, "prediction too close to the tolerance to decide")
        assert c.passed == (pred <= c.tolerance), (what, name, c.max_deviation, pred, c.tolerance)
    assert report.passed == all(c.passed for c in report.checks), what


def _run(surface: Surface, kernel: Any, conversion: Conversion) -> CrosscheckReport:
    return crosscheck(_wrapped(surface, conversion), kernel, samples=SAMPLES, step_roundtrip=True, deviation_map=True)


def _control(surface: Surface, kernel: Any) -> CrosscheckReport:
    return crosscheck(surface, kernel, samples=SAMPLES, step_roundtrip=True, deviation_map=True)


def _basis_function(patch: BSplineSurface, i: int, j: int, rational: bool = True) -> BSplineSurface:
    """The patch whose z coordinate is the basis function of pole (i, j): R_ij (rational) or N_ij (polynomial)."""
    indicator = np.zeros_like(patch.poles)
    indicator[i, j, 2] = 1.0
    return _patch_like(patch, poles=indicator, weights=patch.weights if rational else None)


@pytest.fixture(scope="module")
def surfaces() -> dict[str, Surface]:
    names = sorted(set(POLE_CASES + SWAP_CASES + WEIGHT_CASES))
    return {name: surfbridge.build(surfbridge.example(name)) for name in names}


@pytest.mark.parametrize("name", sorted(set(POLE_CASES + SWAP_CASES + WEIGHT_CASES)))
def test_control_unmodified_conversion_passes(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """The right conversion passes every check, through the wrapper as without it (the wrapper is transparent)."""
    s = surfaces[name]
    plain = _control(s, kernel)
    wrapped = _run(s, kernel, s.to_bspline())
    assert plain.passed and all(c.passed for c in plain.checks), [c for c in plain.checks if not c.passed]
    assert plain.max_point_deviation <= DEFAULT_RELATIVE_TOLERANCE * s.size()
    assert [(c.name, c.max_deviation, c.passed) for c in wrapped.checks] == [
        (c.name, c.max_deviation, c.passed) for c in plain.checks
    ]
    assert wrapped.size == plain.size and wrapped.tolerance == plain.tolerance


def _moved_pole(surface: Surface, delta: float) -> tuple[Conversion, np.ndarray]:
    """The conversion with pole (1, 1) of its last patch moved by ``delta`` along DIRECTION, and R_11 per sample."""
    conv = surface.to_bspline()
    k = len(conv.patches) - 1
    p = conv.patches[k]
    poles = p.poles.copy()
    poles[1, 1] += delta * DIRECTION
    u, v = sample_params(surface, SAMPLES)
    basis = _basis_function(p, 1, 1)
    r = _on_patch(conv, k, u, v, lambda a, b: basis.derivatives(a, b, 0)[:, 0, 0, 2])
    return _replace_patch(conv, k, _patch_like(p, poles=poles)), r


def _assert_pole_move(report: CrosscheckReport, delta: float, r: np.ndarray) -> None:
    """The point deviation is delta x R_11 at every sample: > 0, <= delta, largest where R_11 is largest."""
    assert report.deviation_map is not None
    dev = np.asarray(report.deviation_map["deviation"])
    noise = 64 * np.finfo(float).eps * report.size
    np.testing.assert_allclose(dev, delta * r, rtol=1e-6, atol=noise)
    worst = int(np.argmax(r))
    assert 0.0 < report.max_point_deviation <= delta
    assert report.max_point_deviation == pytest.approx(delta * r[worst], rel=1e-6, abs=noise)
    assert dev[worst] == pytest.approx(report.max_point_deviation, rel=1e-6, abs=noise)


@pytest.mark.parametrize("name", POLE_CASES)
def test_pole_moved_by_1e9_size(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """A pole moved by 1e-9 x size: the points move by exactly delta R_ij, which is above the exact conversions'
    tolerance (1e-11 x size) wherever max R_ij > 1e-2, so ``points`` fails and the report fails, on every
    construction; whether a derivative check also sees it depends on max |dR_ij| / max |dS| and is predicted,
    not assumed."""
    s = surfaces[name]
    control = _control(s, kernel)
    delta = 1e-9 * s.size()
    wrong, r = _moved_pole(s, delta)
    report = _run(s, kernel, wrong)
    _assert_pole_move(report, delta, r)
    assert report.tolerance == pytest.approx(EXACT_RELATIVE_TOLERANCE * s.size(), rel=1e-15)
    assert float(r.max()) * delta > report.tolerance  # the closed form says the points must see it
    assert not _checks(report)["points"].passed and not report.passed
    assert report.max_point_deviation > report.tolerance
    _assert_report(report, control, _predicted(s, wrong), name)


@pytest.mark.parametrize("name", POLE_CASES)
def test_smallest_pole_move_the_point_check_sees(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """The point check sees a pole move exactly from tolerance / max R_ij on: moved by (1 + MARGIN) times that,
    ``points`` fails and the report fails; moved by (1 - MARGIN) times that, ``points`` passes."""
    s = surfaces[name]
    control = _control(s, kernel)
    _, r = _moved_pole(s, 1.0)
    threshold = control.tolerance / float(r.max())
    for factor, seen in ((1.0 + MARGIN, True), (1.0 - MARGIN, False)):
        delta = factor * threshold
        wrong, _ = _moved_pole(s, delta)
        report = _run(s, kernel, wrong)
        _assert_pole_move(report, delta, r)
        assert _checks(report)["points"].passed is not seen, (factor, _checks(report)["points"])
        assert report.max_point_deviation == pytest.approx(factor * report.tolerance, rel=1e-6)
        if seen:
            assert not report.passed
        _assert_report(report, control, _predicted(s, wrong), f"{name} x{factor}")


def _swapped_mults(p: BSplineSurface) -> BSplineSurface:
    """``p`` with the multiplicities of its first two interior knots of different multiplicity swapped (same sum:
    the same number of poles, still a valid B-spline)."""
    for direction in ("u", "v"):
        mults = np.array(getattr(p, f"{direction}_mults"))
        inner = np.arange(1, mults.size - 1)
        for a in inner:
            for b in inner[inner > a]:
                if mults[a] != mults[b]:
                    swapped = mults.copy()
                    swapped[[a, b]] = mults[[b, a]]
                    return _patch_like(p, **{f"{direction}_mults": swapped})
    raise AssertionError("no two interior knots of different multiplicity")


@pytest.mark.parametrize("name", SWAP_CASES)
def test_swapped_interior_multiplicities(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """Two interior multiplicities swapped: another basis under the same poles; the points, derivatives and normals
    fail with the deviation numpy measures between the right and the wrong patch."""
    s = surfaces[name]
    control = _control(s, kernel)
    conv = s.to_bspline()
    k = len(conv.patches) - 1
    bad = _swapped_mults(conv.patches[k])
    assert not (
        np.array_equal(bad.u_mults, conv.patches[k].u_mults) and np.array_equal(bad.v_mults, conv.patches[k].v_mults)
    )
    wrong = _replace_patch(conv, k, bad)
    report = _run(s, kernel, wrong)
    predicted = _predicted(s, wrong)
    assert report.deviation_map is not None
    np.testing.assert_allclose(
        report.deviation_map["deviation"], predicted["points"], rtol=1e-9, atol=64 * np.finfo(float).eps * s.size()
    )
    assert not report.passed
    checks = _checks(report)
    assert not checks["points"].passed and not checks["step_roundtrip"].passed
    assert not checks["du"].passed or not checks["dv"].passed
    _assert_report(report, control, predicted, name)


def _farthest_weight(p: BSplineSurface) -> tuple[int, int]:
    """The pole whose weight is farthest from 1 (setting it to 1 changes the surface most)."""
    assert p.weights is not None
    i, j = np.unravel_index(int(np.argmax(np.abs(p.weights - 1.0))), p.weights.shape)
    assert p.weights[i, j] != 1.0
    return int(i), int(j)


@pytest.mark.parametrize("name", WEIGHT_CASES)
def test_one_weight_set_to_one(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """One weight w_ij set to 1: S moves by dw N_ij (P_ij - S) / (W + dw N_ij) (dw = 1 - w_ij, N_ij the polynomial
    basis function, W the denominator), the figure every sample of the deviation map must show."""
    s = surfaces[name]
    control = _control(s, kernel)
    conv = s.to_bspline()
    k = len(conv.patches) - 1
    p = conv.patches[k]
    i, j = _farthest_weight(p)
    assert p.weights is not None
    weights = p.weights.copy()
    dw = 1.0 - float(weights[i, j])
    weights[i, j] = 1.0
    wrong = _replace_patch(conv, k, _patch_like(p, weights=weights))
    u, v = sample_params(s, SAMPLES)
    n_ij = _on_patch(conv, k, u, v, lambda a, b: _basis_function(p, i, j, rational=False).derivatives(a, b, 0))
    denominator = _patch_like(p, poles=np.stack([p.weights, 0 * p.weights, 0 * p.weights], axis=-1), weights=None)
    w = _on_patch(conv, k, u, v, lambda a, b: denominator.derivatives(a, b, 0)[:, 0, 0, 0])
    n = n_ij[:, 0, 0, 2]
    points = s.derivatives(u, v, 0)[:, 0, 0]
    expected = np.linalg.norm(dw * n[:, None] * (p.poles[i, j] - points), axis=-1) / np.abs(w + dw * n)
    report = _run(s, kernel, wrong)
    assert report.deviation_map is not None
    np.testing.assert_allclose(
        report.deviation_map["deviation"], expected, rtol=1e-6, atol=64 * np.finfo(float).eps * s.size()
    )
    assert report.max_point_deviation > report.tolerance and not report.passed
    assert not _checks(report)["points"].passed
    _assert_report(report, control, _predicted(s, wrong), name)


@pytest.mark.parametrize("name", ["hemisphere", "revolution_vase_seven_point"])
def test_rational_patch_made_non_rational(name: str, surfaces: dict[str, Surface], kernel: Any) -> None:
    """The weights dropped: a polynomial patch under the same poles; on the sphere and the revolution the closed
    forms on OCCT's points (radius, axial position) fail while the native ones and OCCT's analytic oracle pass."""
    s = surfaces[name]
    control = _control(s, kernel)
    conv = s.to_bspline()
    k = len(conv.patches) - 1
    wrong = _replace_patch(conv, k, _patch_like(conv.patches[k], weights=None))
    report = _run(s, kernel, wrong)
    predicted = _predicted(s, wrong)
    assert report.deviation_map is not None
    np.testing.assert_allclose(
        report.deviation_map["deviation"], predicted["points"], rtol=1e-9, atol=64 * np.finfo(float).eps * s.size()
    )
    checks = _checks(report)
    assert not report.passed and not checks["points"].passed
    assert not checks["closed_form_radius_occt"].passed and checks["closed_form_radius"].passed
    oracle = next(c for c in checks.values() if c.name.startswith("occt_"))
    assert oracle.passed
    _assert_report(report, control, predicted, name)


def test_tolerances_are_the_documented_ones(surfaces: dict[str, Surface], kernel: Any) -> None:
    """The tolerances this file reasons with are the ones the report carries (1e-11 x size for an exact
    conversion, 1e-9 x for an approximate one, 1e-9 relative for derivatives, 1e-6° for normals)."""
    s = surfaces["hemisphere"]
    report = _control(s, kernel)
    checks = _checks(report)
    assert s.to_bspline().exact
    assert report.tolerance == pytest.approx(EXACT_RELATIVE_TOLERANCE * s.size(), rel=1e-15)
    approx = surfbridge.build(surfbridge.example("curved_knot_tv_9_2"))
    assert not approx.to_bspline().exact
    approx_report = surfbridge.crosscheck(approx, kernel, samples=9)
    assert approx_report.tolerance == pytest.approx(DEFAULT_RELATIVE_TOLERANCE * approx.size(), rel=1e-15)
    assert approx_report.passed
    assert checks["points"].tolerance == report.tolerance
    assert checks["du"].tolerance == checks["dv"].tolerance == DERIVATIVE_RELATIVE_TOLERANCE
    assert checks["normals"].tolerance == NORMAL_ANGLE_TOLERANCE_DEG
