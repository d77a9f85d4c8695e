"""Curvature in /v1/evaluate against closed forms (sphere, torus, cylinder) and OCCT's GeomLProp_SLProps, and
derivatives of order 3 against finite differences of order 2."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge.converters.core.errors import InvalidInput
from surfbridge.converters.examples import example, example_names
from surfbridge.converters.occt.analysis import curvatures as occt_curvatures
from surfbridge.converters.ops.curvature import derivatives_order3, surface_curvature
from surfbridge.schema import build
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=0))) as c:
        yield c


def _post(client: TestClient, body: dict[str, Any]) -> dict[str, Any]:
    r = client.post("/v1/evaluate", json=body)
    assert r.status_code == 200, r.text
    assert "NaN" not in r.text
    out: dict[str, Any] = r.json()
    return out


def _arr(values: list[Any]) -> np.ndarray:
    return np.array([np.nan if x is None else x for x in values], dtype=np.float64)


def _random_params(client_surface: dict[str, Any], n: int, seed: int) -> list[list[float]]:
    (u0, u1), (v0, v1) = build(client_surface).domain()
    rng = np.random.default_rng(seed)
    return np.stack([rng.uniform(u0, u1, n), rng.uniform(v0, v1, n)], axis=1).tolist()


@pytest.mark.parametrize("method", ["revolution", "octants", "hemispheres"])
def test_sphere_closed_form(client: TestClient, method: str) -> None:
    radius, center = 2.5, np.array([1.0, -2.0, 0.5])
    spec = {"kind": "sphere", "radius": radius, "center": center.tolist(), "method": method}
    out = _post(client, {"surface": spec, "params": _random_params(spec, 200, 3), "curvature": True, "normals": True})
    cu = out["curvature"]
    status = np.array(cu["status"])
    assert set(status) <= {"umbilic", "degenerate"}, set(status)
    assert (status == "umbilic").mean() > 0.95
    ok = status == "umbilic"
    k, h = _arr(cu["gaussian"])[ok], _arr(cu["mean"])[ok]
    outward = np.sign(np.einsum("ij,ij->i", np.array(out["normals"])[ok], np.array(out["points"])[ok] - center))
    assert np.abs(k - 1 / radius**2).max() < 1e-12, np.abs(k - 1 / radius**2).max()
    assert np.abs(h * outward + 1 / radius).max() < 1e-12  # H = -1/R with the normal outward, +1/R inward
    assert np.array_equal(_arr(cu["k1"])[ok], _arr(cu["k2"])[ok])
    d1, d2 = (
        np.array([cu["dir1"][i] for i in np.flatnonzero(ok)]),
        np.array([cu["dir2"][i] for i in np.flatnonzero(ok)]),
    )
    n = np.array(out["normals"])[ok]
    assert np.abs(np.einsum("ij,ij->i", d1, d2)).max() < 1e-12
    assert np.abs(np.einsum("ij,ij->i", d1, n)).max() < 1e-12
    assert all(r is not None and "k1 = k2" in r for r, s in zip(cu["reason"], status, strict=True) if s == "umbilic")


def test_sphere_poles_are_degenerate_with_a_reason_never_nan(client: TestClient) -> None:
    out = _post(client, {"surface": {"kind": "sphere", "radius": 1.0}, "grid": {"nu": 5, "nv": 5}, "curvature": True})
    cu = out["curvature"]
    bad = [i for i, s in enumerate(cu["status"]) if s == "degenerate"]
    assert bad, "a revolved sphere's grid includes its poles"
    for i in bad:
        assert cu["gaussian"][i] is None and cu["mean"][i] is None and cu["k1"][i] is None and cu["dir1"][i] is None
        assert "normal is undefined" in cu["reason"][i]
    pts = np.array(out["points"])[bad]
    assert np.allclose(np.abs(pts[:, 2]), 1.0, atol=1e-12)  # the poles


@pytest.mark.parametrize("method", ["seven_point", "nine_point"])
def test_torus_closed_form(client: TestClient, method: str) -> None:
    big, small = 3.0, 0.75
    spec = {"kind": "torus", "major_radius": big, "minor_radius": small, "method": method}
    out = _post(client, {"surface": spec, "params": _random_params(spec, 300, 5), "curvature": True, "normals": True})
    cu = out["curvature"]
    assert set(cu["status"]) == {"ok"}
    p = np.array(out["points"])
    cos_v = (np.hypot(p[:, 0], p[:, 1]) - big) / small  # the tube angle, from the point itself
    expect_k = cos_v / (small * (big + small * cos_v))
    expect_h = (big + 2 * small * cos_v) / (2 * small * (big + small * cos_v))
    assert np.abs(_arr(cu["gaussian"]) - expect_k).max() < 1e-11
    assert np.abs(np.abs(_arr(cu["mean"])) - expect_h).max() < 1e-11
    k1, k2 = _arr(cu["k1"]), _arr(cu["k2"])
    assert np.all(k1 >= k2)
    # the principal curvatures are 1/r (around the tube) and cos v / (R + r cos v) (around the axis)
    pair = np.sort(np.abs(np.stack([k1, k2], axis=1)), axis=1)
    want = np.sort(np.stack([np.full_like(cos_v, 1 / small), np.abs(cos_v / (big + small * cos_v))], axis=1), axis=1)
    assert np.abs(pair - want).max() < 1e-11


def test_cylinder_as_revolution_of_a_line(client: TestClient) -> None:
    radius = 1.7
    line = {"kind": "bezier_curve", "poles": [[radius, 0.0, -1.0], [radius, 0.0, 2.0]]}
    spec = {"kind": "revolution", "generatrix": line}
    out = _post(client, {"surface": spec, "params": _random_params(spec, 200, 7), "curvature": True})
    cu = out["curvature"]
    assert set(cu["status"]) == {"ok"}
    assert np.abs(_arr(cu["gaussian"])).max() < 1e-12
    assert np.abs(np.abs(_arr(cu["mean"])) - 1 / (2 * radius)).max() < 1e-12
    k1, k2 = _arr(cu["k1"]), _arr(cu["k2"])
    zero = np.where(np.abs(k1) < np.abs(k2), 0, 1)  # the straight direction: curvature 0, along the axis
    assert np.abs(np.minimum(np.abs(k1), np.abs(k2))).max() < 1e-12
    assert np.abs(np.maximum(np.abs(k1), np.abs(k2)) - 1 / radius).max() < 1e-12
    dirs = np.where(zero[:, None] == 0, np.array(cu["dir1"]), np.array(cu["dir2"]))
    assert np.abs(np.abs(dirs[:, 2]) - 1).max() < 1e-12


def _random_nurbs(rng: np.random.Generator) -> dict[str, Any]:
    nu, nv, p, q = 6, 5, 3, 2
    grid = np.stack(np.meshgrid(np.linspace(0, 3, nu), np.linspace(0, 2, nv), indexing="ij"), axis=-1)
    poles = np.concatenate([grid, rng.uniform(-0.6, 0.6, (nu, nv, 1))], axis=-1)
    poles[..., :2] += rng.uniform(-0.15, 0.15, (nu, nv, 2))
    return {
        "kind": "bspline",
        "u_degree": p,
        "v_degree": q,
        "poles": poles.tolist(),
        "weights": rng.uniform(0.5, 2.0, (nu, nv)).tolist(),
        "u_knots": [0.0, 0.4, 0.7, 1.0],
        "u_mults": [p + 1, 1, 1, p + 1],
        "v_knots": [0.0, 0.3, 0.5, 1.0],
        "v_mults": [q + 1, 1, 1, q + 1],
    }


def _against_occt(surface: Any, u: np.ndarray, v: np.ndarray) -> dict[str, float]:
    """Largest relative differences of surfbridge's curvatures from OCCT's on the converted patches."""
    conv = surface.to_bspline()
    idx, pu, pv = (np.asarray(a) for a in conv.param_map(u, v))
    ours = surface_curvature(surface, u, v)
    figures = {"gaussian": 0.0, "mean": 0.0, "k1": 0.0, "k2": 0.0, "dir": 0.0}
    for k in np.unique(idx):
        sel = np.flatnonzero(idx == k)
        patch = conv.patches[int(k)]
        occ = occt_curvatures(patch, pu[sel], pv[sel])
        mine = surface_curvature(patch, pu[sel], pv[sel])
        ok = occ["defined"] & np.isfinite(mine.gaussian)
        scale = max(float(np.nanmax(np.abs(np.r_[occ["k1"][ok], occ["k2"][ok]]))), 1e-300)
        sign = np.sign(np.einsum("ij,ij->i", mine.normal[ok], occ["normal"][ok]))  # OCCT's normal is D1U x D1V
        figures["gaussian"] = max(
            figures["gaussian"], float(np.abs(mine.gaussian[ok] - occ["gaussian"][ok]).max()) / scale**2
        )
        figures["mean"] = max(figures["mean"], float(np.abs(mine.mean[ok] - sign * occ["mean"][ok]).max()) / scale)
        figures["k1"] = max(figures["k1"], float(np.abs(mine.k1[ok] - occ["k1"][ok]).max()) / scale)
        figures["k2"] = max(figures["k2"], float(np.abs(mine.k2[ok] - occ["k2"][ok]).max()) / scale)
        apart = ok & ~occ["umbilic"] & (mine.k1 - mine.k2 > 1e-3 * scale)
        if apart.any():
            dots = np.abs(np.einsum("ij,ij->i", mine.dir1[apart], occ["dir1"][apart]))
            figures["dir"] = max(figures["dir"], float(np.abs(dots - 1).max()))
        # the construction's own curvature agrees with its patches' (the map changes no curvature)
        assert np.nanmax(np.abs(ours.gaussian[sel] - mine.gaussian)) <= 1e-9 * scale**2
    return figures


@pytest.mark.parametrize("seed", range(6))
def test_random_nurbs_against_geomlprop(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    s = build(_random_nurbs(rng))
    u, v = rng.uniform(0, 1, 300), rng.uniform(0, 1, 300)
    figures = _against_occt(s, u, v)
    print("random nurbs", figures)
    assert all(x < 1e-9 for x in figures.values()), figures


@pytest.mark.parametrize(
    "spec",
    [
        {"kind": "torus", "major_radius": 2.0, "minor_radius": 0.5},
        {"kind": "ellipsoid", "a": 1.0, "b": 2.0, "c": 3.0},
        example("coons_bicubic_tv72"),
        example("revolution_vase_nine_point"),
    ],
    ids=["torus", "ellipsoid", "coons_bicubic", "vase"],
)
def test_kinds_against_geomlprop(spec: dict[str, Any]) -> None:
    s = build(spec)
    rng = np.random.default_rng(11)
    (u0, u1), (v0, v1) = s.domain()
    u, v = rng.uniform(u0, u1, 200), rng.uniform(v0, v1, 200)
    figures = _against_occt(s, u, v)
    print(spec["kind"], figures)
    assert all(x < 1e-8 for x in figures.values()), figures


@pytest.mark.parametrize("name", example_names())
def test_order_three_against_finite_differences(name: str) -> None:
    s = build(example(name))
    (u0, u1), (v0, v1) = s.domain()
    rng = np.random.default_rng(2)
    u = u0 + (u1 - u0) * rng.uniform(0.2, 0.8, 6)
    v = v0 + (v1 - v0) * rng.uniform(0.2, 0.8, 6)
    if not s.tensor_domain:
        u, v = u * 0.4, v * 0.4
    try:
        d = derivatives_order3(s, u, v)
    except InvalidInput as exc:
        assert exc.code == "derivative_order_unavailable"
        assert s.kind in {"curved_knot", "triangular_bezier"}, s.kind
        return
    h = 1e-5 * max(u1 - u0, v1 - v0, 1.0)
    fu = (s.derivatives(u + h, v, 2) - s.derivatives(u - h, v, 2)) / (2 * h)
    fv = (s.derivatives(u, v + h, 2) - s.derivatives(u, v - h, 2)) / (2 * h)
    scale = np.abs(d).max() + 1.0
    for got, want in [
        (d[:, 3, 0], fu[:, 2, 0]),
        (d[:, 2, 1], fu[:, 1, 1]),
        (d[:, 1, 2], fu[:, 0, 2]),
        (d[:, 0, 3], fv[:, 0, 2]),
    ]:
        assert np.abs(got - want).max() < 1e-7 * scale
    assert np.allclose(
        d[:, :2, :2][:, [0, 1, 0], [0, 0, 1]], s.derivatives(u, v, 1)[:, [0, 1, 0], [0, 0, 1]], atol=1e-9 * scale
    )


def test_order_three_over_http(client: TestClient) -> None:
    spec = {"kind": "torus", "major_radius": 2.0, "minor_radius": 0.5}
    out = _post(client, {"surface": spec, "params": [[0.3, 0.6]], "derivatives": 3})
    d = derivatives_order3(build(spec), np.array([0.3]), np.array([0.6]))[0]
    assert np.allclose(out["duuu"][0], d[3, 0], atol=1e-12) and np.allclose(out["dvvv"][0], d[0, 3], atol=1e-12)
    assert np.abs(np.array(out["duuu"][0])).max() > 0.1


def test_order_limits_over_http(client: TestClient) -> None:
    r = client.post("/v1/evaluate", json={"surface": {"kind": "sphere"}, "params": [[0.1, 0.2]], "derivatives": 4})
    assert r.status_code == 422 and r.json()["code"] == "schema_less_than_equal"
    assert "derivatives" in r.json()["field"]
    r = client.post(
        "/v1/evaluate", json={"surface": example("curved_knot_tv_9_1"), "params": [[0.5, 0.5]], "derivatives": 3}
    )
    assert r.status_code == 422 and r.json()["code"] == "derivative_order_unavailable", r.text


# ------------------------------------------------------------------ the cross-check's curvature comparison
def _crosscheck(spec: dict[str, Any], curvatures: Any = occt_curvatures) -> Any:
    from surfbridge.converters import occt
    from surfbridge.converters.crosscheck import crosscheck

    return crosscheck(build(spec), occt, 15, operations_check=False, curvatures=curvatures)


_RATIONAL_BEZIER = {  # a biquadratic rational Bézier with interior weights away from 1 (not a quadric)
    "kind": "bezier",
    "poles": [
        [[0.0, 0.0, 0.0], [0.0, 1.0, 0.4], [0.0, 2.0, 0.0]],
        [[1.0, 0.0, 0.5], [1.2, 1.1, 1.3], [1.0, 2.0, 0.2]],
        [[2.0, 0.0, 0.0], [2.0, 1.0, -0.3], [2.0, 2.0, 0.1]],
    ],
    "weights": [[1.0, 0.8, 1.0], [1.3, 2.5, 0.7], [1.0, 0.6, 1.0]],
}


@pytest.mark.parametrize(
    ("name", "spec"),
    [
        ("sphere", {"kind": "sphere", "radius": 2.5, "center": [1.0, -2.0, 0.5]}),
        ("torus", {"kind": "torus", "major_radius": 3.0, "minor_radius": 1.0}),
        (
            "cylinder",
            {"kind": "revolution", "generatrix": {"kind": "bezier_curve", "poles": [[1.7, 0, -1.0], [1.7, 0, 2.0]]}},
        ),
        ("rational_bezier", _RATIONAL_BEZIER),
    ],
)
def test_crosscheck_compares_curvatures_with_occt(name: str, spec: dict[str, Any]) -> None:
    rep = _crosscheck(spec)
    c = rep.curvature
    assert c is not None and c.passed and rep.passed, c
    assert c.tolerance == 1e-9 and not c.informative
    assert set(c.max_relative) == {"gaussian", "mean", "k1", "k2"}
    assert max(c.max_relative.values()) < 1e-11, c.max_relative  # measured: rounding, about 1e-14
    assert c.compared + c.degenerate == rep.samples
    names = {ch.name for ch in rep.checks}
    assert {"curvature_gaussian", "curvature_mean", "curvature_k1", "curvature_k2"} <= names
    if name == "sphere":  # every point of a sphere is an umbilic; the poles of its parametrization have no normal
        assert c.umbilics == c.compared > 0
        assert c.degenerate > 0 and any("normal is undefined" in r for r in c.reasons)
    else:
        assert c.umbilics == 0 and c.degenerate == 0 and c.compared == rep.samples


def test_crosscheck_curvature_closed_forms_on_occt_side() -> None:
    """What the comparison compares against: OCCT's curvatures of the converted torus are the closed form."""
    s = build({"kind": "torus", "major_radius": 3.0, "minor_radius": 1.0})
    conv = s.to_bspline()
    u, v = s.samples(15)
    idx, pu, pv = conv.param_map(u, v)
    pts = s.evaluate(u, v, 0)["points"]
    cos_v = (np.hypot(pts[:, 0], pts[:, 1]) - 3.0) / 1.0
    for k in np.unique(idx):
        sel = np.flatnonzero(idx == k)
        occ = occt_curvatures(conv.patches[int(k)], pu[sel], pv[sel])
        assert np.abs(occ["gaussian"] - cos_v[sel] / (3.0 + cos_v[sel])).max() < 1e-12


def test_crosscheck_curvature_check_fails_on_a_wrong_curvature() -> None:
    """An OCCT side whose k1 is off by 1e-7 relative (its ordering kept) fails the check, by that figure."""

    def off(patch: Any, u: np.ndarray, v: np.ndarray) -> dict[str, Any]:
        got = occt_curvatures(patch, u, v)
        k1 = got["k1"] + 1e-7 * np.maximum(np.abs(got["k1"]), np.abs(got["k2"]))
        return {**got, "k1": k1}

    rep = _crosscheck(_RATIONAL_BEZIER, off)
    c = rep.curvature
    assert c is not None and not c.passed and not rep.passed
    assert 0.9e-7 < c.max_relative["k1"] < 1.1e-7, c.max_relative
    assert c.max_relative["k2"] < 1e-11
    failed = {ch.name for ch in rep.checks if not ch.passed}
    assert failed == {"curvature_k1"}, failed


def test_crosscheck_curvature_check_fails_when_nothing_is_compared() -> None:
    """An OCCT side that reports every curvature undefined leaves nothing to compare: never a pass."""

    def undefined(patch: Any, u: np.ndarray, v: np.ndarray) -> dict[str, Any]:
        got = occt_curvatures(patch, u, v)
        return {**got, "defined": np.zeros(u.size, dtype=bool)}

    rep = _crosscheck(_RATIONAL_BEZIER, undefined)
    c = rep.curvature
    assert c is not None and c.compared == 0 and c.degenerate == rep.samples
    assert not c.passed and not rep.passed
    failed = {ch.name for ch in rep.checks if not ch.passed}
    assert failed == {"curvature_gaussian", "curvature_mean"}, failed
    assert c.reasons == {"OCCT reports the curvature or the normal undefined": rep.samples}


def test_crosscheck_curvature_over_http(client: TestClient) -> None:
    r = client.post("/v1/crosscheck", json={"surface": _RATIONAL_BEZIER, "samples": 9, "operations": False})
    assert r.status_code == 200, r.text
    c = r.json()["curvature"]
    assert c["passed"] and c["compared"] == r.json()["samples"] and max(c["max_relative"].values()) < 1e-11


def _numbers(value: Any) -> int:
    """The numbers (and strings: the curvature's status and reason) an answer's field holds, null included."""
    if isinstance(value, list):
        return sum(_numbers(x) for x in value)
    return 1


@pytest.mark.parametrize(("derivatives", "normals", "curvature"), [(3, True, True), (3, False, False), (1, True, True)])
def test_the_answer_budget_counts_what_the_answer_carries(derivatives: int, normals: bool, curvature: bool) -> None:
    """The budget's count of an evaluation answer's numbers is the answer's own count (third derivatives and the
    curvature object included); a grid that fills the limit exactly is answered, one more row is refused."""
    from surfbridge.service import budget

    body = {"surface": example("nurbs_wave"), "grid": {"nu": 7, "nv": 5}, "derivatives": derivatives}
    body.update(normals=normals, curvature=curvature)
    with TestClient(create_app(Settings(workers=0))) as c:
        out = c.post("/v1/evaluate", json=body).json()
    counted = sum(_numbers(v) for k, v in out.items() if k not in {"us", "vs"} and isinstance(v, list))
    counted += sum(_numbers(v) for v in out.get("curvature", {}).values())
    assert counted == budget.answer_values(35, derivatives, normals, curvature, True)
    limit = budget.answer_values(35, derivatives, normals, curvature, True)
    with TestClient(create_app(Settings(workers=0, max_response_values=limit))) as c:
        assert c.post("/v1/evaluate", json=body).status_code == 200
        r = c.post("/v1/evaluate", json={**body, "grid": {"nu": 8, "nv": 5}})
    assert r.status_code == 422 and (r.json()["code"], r.json()["field"]) == ("too_expensive", "grid"), r.text[:300]
