"""The array routes' binary edge: Arrow IPC answers and params requests, orjson JSON, include_params, 406.

Every answer is compared with the library's own arrays (``surfbridge.build`` and the surface's evaluate
methods) bit for bit, read back by pyarrow; binary requests are compared with the JSON request's answer.
"""

from __future__ import annotations

import glob
import json
import os
from collections.abc import Iterator
from typing import Any

import numpy as np
import orjson
import pyarrow as pa
import pytest
from fastapi.testclient import TestClient

from surfbridge import build
from surfbridge.converters import example
from surfbridge.service.app import create_app
from surfbridge.service.arrow import ANSWER_KEY, ARROW_STREAM, REQUEST_KEY, negotiate
from surfbridge.service.settings import Settings

from .conftest import random_nurbs

ARROW = {"Accept": ARROW_STREAM}
MAX_POINTS = 200_000


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=1, max_eval_points=MAX_POINTS))) as c:
        yield c


@pytest.fixture(scope="module")
def spec() -> dict[str, Any]:
    return random_nurbs(np.random.default_rng(16), 3, 5).to_spec()


def _bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).view(np.uint64)


def _same(got: Any, want: np.ndarray) -> None:
    """Equal bit for bit (not merely close), and not trivially so."""
    g = np.asarray(got, dtype=np.float64).reshape(want.shape)
    assert np.array_equal(_bits(g), _bits(want))
    assert np.ptp(want) > 0


def _table(r: Any) -> pa.Table:
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == ARROW_STREAM
    reader = pa.ipc.open_stream(r.content)
    table = reader.read_all()
    assert len(table.to_batches()) == 1
    return table


def _vectors(table: pa.Table, name: str) -> np.ndarray:
    col = table.column(name).combine_chunks()
    assert col.type == pa.list_(pa.field("item", pa.float64(), nullable=False), 3)
    return np.asarray(col.flatten().to_numpy()).reshape(-1, 3)


def _meta(table: pa.Table) -> dict[str, Any]:
    out: dict[str, Any] = json.loads(table.schema.metadata[ANSWER_KEY.encode()])
    return out


def _stream(columns: dict[str, pa.Array], request: dict[str, Any] | None, key: str = REQUEST_KEY) -> bytes:
    meta = {key: orjson.dumps(request)} if request is not None else None
    schema = pa.schema([pa.field(k, a.type) for k, a in columns.items()], metadata=meta)
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, schema) as w:
        w.write_batch(pa.record_batch(list(columns.values()), schema=schema))
    return bytes(sink.getvalue().to_pybytes())


def _params_column(uv: np.ndarray) -> pa.Array:
    return pa.FixedSizeListArray.from_arrays(pa.array(uv.reshape(-1)), uv.shape[1])


def _problem(r: Any, code: str, field: str) -> None:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    body = r.json()
    assert (body["code"], body["field"]) == (code, field), body


def _library_grid(spec: dict[str, Any], nu: int, nv: int, nder: int, normals: bool) -> dict[str, np.ndarray]:
    s = build(spec)
    (u0, u1), (v0, v1) = s.domain()
    us, vs = np.linspace(u0, u1, nu), np.linspace(v0, v1, nv)
    res = {k: a.reshape(-1, 3) for k, a in s.evaluate_grid(us, vs, nder, normals, "auto").items()}
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    return {"us": us, "vs": vs, "params": np.stack([uu.ravel(), vv.ravel()], axis=1), **res}


def test_grid_json_and_arrow_equal_the_library_bit_for_bit(client: TestClient, spec: dict[str, Any]) -> None:
    want = _library_grid(spec, 23, 17, 2, True)
    body = {"surface": spec, "grid": {"nu": 23, "nv": 17}, "derivatives": 2, "normals": True}
    js = client.post("/v1/evaluate", json=body)
    assert js.status_code == 200 and js.headers["content-type"] == "application/json"
    got = js.json()
    for name in ("points", "du", "dv", "duu", "duv", "dvv", "normals", "params", "us", "vs"):
        _same(got[name], want[name])
    assert got["grid"] == {"nu": 23, "nv": 17}
    table = _table(client.post("/v1/evaluate", json=body, headers=ARROW))
    assert table.column_names == ["points", "du", "dv", "duu", "duv", "dvv", "normals"]  # no params by default
    assert table.num_rows == 23 * 17
    for name in table.column_names:
        _same(_vectors(table, name), want[name])
    meta = _meta(table)
    assert set(meta) == {"grid", "us", "vs"} and meta["grid"] == {"nu": 23, "nv": 17}
    _same(meta["us"], want["us"])
    _same(meta["vs"], want["vs"])
    # the unit normals are unit vectors and orthogonal to both tangents (not merely the library's zeros)
    n = _vectors(table, "normals")
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0)
    assert np.abs(np.einsum("ij,ij->i", n, _vectors(table, "du"))).max() < 1e-9 * np.abs(want["du"]).max()


def test_include_params(client: TestClient, spec: dict[str, Any]) -> None:
    want = _library_grid(spec, 9, 7, 0, False)
    body: dict[str, Any] = {"surface": spec, "grid": {"nu": 9, "nv": 7}}
    got = client.post("/v1/evaluate", json={**body, "include_params": False}).json()
    assert "params" not in got and len(got["us"]) == 9 and len(got["vs"]) == 7
    # point i * nv + j is at (us[i], vs[j]): the contract that replaces the params list (the scattered
    # evaluator agrees with the grid evaluator to rounding)
    s = build(spec)
    uu, vv = np.meshgrid(got["us"], got["vs"], indexing="ij")
    scattered = s.evaluate(uu.ravel(), vv.ravel(), 0, False, "auto")["points"]
    assert np.allclose(got["points"], scattered, rtol=0, atol=1e-13 * np.abs(scattered).max())
    _same(got["points"], want["points"])
    table = _table(client.post("/v1/evaluate", json={**body, "include_params": True}, headers=ARROW))
    assert table.column_names == ["params", "points"]
    col = table.column("params").combine_chunks()
    assert col.type.list_size == 2
    _same(col.flatten().to_numpy().reshape(-1, 2), want["params"])
    # scattered params are always answered
    uv = np.random.default_rng(3).uniform(size=(11, 2))
    table = _table(client.post("/v1/evaluate", json={"surface": spec, "params": uv.tolist()}, headers=ARROW))
    assert table.column_names == ["params", "points"]
    assert "grid" not in _meta(table) and "us" not in _meta(table)


def test_curvature_columns(client: TestClient) -> None:
    spec = example("hemisphere_bezier")
    body = {"surface": spec, "grid": {"nu": 6, "nv": 5}, "curvature": True, "include_params": True}
    js = client.post("/v1/evaluate", json=body).json()
    table = _table(client.post("/v1/evaluate", json=body, headers=ARROW))
    for k in ("gaussian", "mean", "k1", "k2"):
        col = table.column(f"curvature.{k}").combine_chunks()
        assert col.type == pa.float64()
        assert col.to_pylist() == js["curvature"][k]
    assert table.column("curvature.dir1").to_pylist() == js["curvature"]["dir1"]
    assert table.column("curvature.status").to_pylist() == js["curvature"]["status"]
    # a hemisphere of radius r about the origin: K = 1/r^2 away from the degenerate poles of its parametrization
    gauss = np.array([np.nan if x is None else x for x in js["curvature"]["gaussian"]])
    radius = np.linalg.norm(np.array(js["points"]), axis=1)
    ok = np.isfinite(gauss)
    assert ok.sum() >= 10 and np.allclose(radius, radius[0], rtol=1e-12)
    assert np.allclose(gauss[ok], 1.0 / radius[ok] ** 2, rtol=1e-9)


def test_arrow_and_multipart_requests_equal_the_json_request(client: TestClient, spec: dict[str, Any]) -> None:
    uv = np.random.default_rng(5).uniform(size=(3001, 2))
    request = {"surface": spec, "derivatives": 1, "normals": True}
    js = client.post("/v1/evaluate", json={**request, "params": uv.tolist()})
    assert js.status_code == 200
    s = build(spec)
    want = s.evaluate(uv[:, 0], uv[:, 1], 1, True, "auto")
    for name in ("points", "du", "dv", "normals"):
        _same(js.json()[name], want[name])
    _same(js.json()["params"], uv)
    stream = _stream({"params": _params_column(uv)}, request)
    binary = {"Content-Type": ARROW_STREAM}
    assert client.post("/v1/evaluate", content=stream, headers=binary).content == js.content
    uv_columns = _stream({"u": pa.array(uv[:, 0]), "v": pa.array(uv[:, 1])}, request)
    assert client.post("/v1/evaluate", content=uv_columns, headers=binary).content == js.content
    files = {
        "request": (None, orjson.dumps(request), "application/json"),
        "params": ("params.arrows", _stream({"params": _params_column(uv)}, None), ARROW_STREAM),
    }
    assert client.post("/v1/evaluate", files=files).content == js.content
    # both ways binary
    table = _table(client.post("/v1/evaluate", content=stream, headers={**binary, **ARROW}))
    _same(table.column("params").combine_chunks().flatten().to_numpy().reshape(-1, 2), uv)
    for name in ("points", "du", "dv", "normals"):
        _same(_vectors(table, name), want[name])


def test_malformed_binary_requests_are_422_naming_the_field(client: TestClient, spec: dict[str, Any]) -> None:
    binary = {"Content-Type": ARROW_STREAM}
    request = {"surface": spec}
    uv = np.random.default_rng(9).uniform(size=(5, 2))

    def post(content: bytes, headers: dict[str, str] = binary) -> Any:
        return client.post("/v1/evaluate", content=content, headers=headers)

    _problem(post(b""), "invalid_arrow", "body")
    _problem(post(b"\xff\x00garbage" * 50), "invalid_arrow", "body")
    good = _stream({"params": _params_column(uv)}, request)
    _problem(post(good[: len(good) // 2]), "invalid_arrow", "body")
    _problem(post(_stream({"params": _params_column(uv)}, None)), "missing_metadata", "request")
    _problem(post(_stream({"params": _params_column(uv)}, request, key="other")), "missing_metadata", "request")
    _problem(post(_stream({"x": pa.array(uv[:, 0])}, request)), "missing_column", "params")
    f32 = pa.FixedSizeListArray.from_arrays(pa.array(uv.reshape(-1), pa.float32()), 2)
    _problem(post(_stream({"params": f32}, request)), "bad_type", "params")
    _problem(post(_stream({"params": pa.array(uv[:, 0])}, request)), "bad_type", "params")
    _problem(
        post(_stream({"u": pa.array(uv[:, 0]), "v": pa.array(uv[:, 1].astype(np.int64))}, request)),
        "bad_type",
        "params",
    )
    four = pa.FixedSizeListArray.from_arrays(pa.array(np.zeros(8)), 4)
    _problem(post(_stream({"params": four}, request)), "bad_type", "params")
    nulls = pa.array([[0.1, 0.2], None], pa.list_(pa.float64(), 2))
    _problem(post(_stream({"params": nulls}, request)), "null_value", "params")
    _problem(post(_stream({"u": pa.array([0.1, None]), "v": pa.array([0.1, 0.2])}, request)), "null_value", "params")
    bad = uv.copy()
    bad[3, 1] = np.nan
    _problem(post(_stream({"params": _params_column(bad)}, request)), "not_finite", "params")
    bad[3, 1] = np.inf
    _problem(post(_stream({"params": _params_column(bad)}, request)), "not_finite", "params")
    _problem(post(_stream({"params": _params_column(np.zeros((0, 2)))}, request)), "empty_array", "params")
    many = np.full((MAX_POINTS + 1, 2), 0.5)
    _problem(post(_stream({"params": _params_column(many)}, request)), "too_many_points", "params")
    _problem(
        post(_stream({"params": _params_column(uv)}, {**request, "params": uv.tolist()})), "params_twice", "params"
    )
    out = post(_stream({"params": _params_column(uv + 5.0)}, request))
    assert out.status_code == 422 and out.json()["field"] == "params.0"  # outside the domain, as in JSON
    # the request JSON is validated by the request model: the first error names its field
    bad_request = post(_stream({"params": _params_column(uv)}, {"surface": {**spec, "u_degree": -1}}))
    assert bad_request.status_code == 422 and bad_request.json()["field"].startswith("surface")
    unknown = post(_stream({"params": _params_column(uv)}, {**request, "colour": 1}))
    assert unknown.status_code == 422 and unknown.json()["field"] == "colour"
    schema = pa.schema([pa.field("params", pa.list_(pa.float64(), 2))], metadata={REQUEST_KEY: b"{not json"})
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, schema) as w:
        w.write_batch(pa.record_batch([_params_column(uv)], schema=schema))
    _problem(post(sink.getvalue().to_pybytes()), "invalid_body", "request")
    # multipart
    part = _stream({"params": _params_column(uv)}, None)
    _problem(client.post("/v1/evaluate", files={"params": ("p", part, ARROW_STREAM)}), "missing_part", "request")
    _problem(
        client.post("/v1/evaluate", files={"request": (None, orjson.dumps(request), "application/json")}),
        "missing_part",
        "params",
    )
    garbage = {"request": (None, orjson.dumps(request), "application/json"), "params": ("p", b"nope", ARROW_STREAM)}
    _problem(client.post("/v1/evaluate", files=garbage), "invalid_arrow", "params")
    _problem(post(b"--x\r\n", {"Content-Type": "multipart/form-data"}), "invalid_multipart", "body")
    _problem(
        post(b"--x\r\nContent-Disposition: form-data", {"Content-Type": "multipart/form-data; boundary=x"}),
        "invalid_multipart",
        "body",
    )
    _problem(post(b"no delimiter", {"Content-Type": "multipart/form-data; boundary=x"}), "invalid_multipart", "body")


def test_negotiation_and_406(client: TestClient, spec: dict[str, Any]) -> None:
    assert negotiate(None) == negotiate("*/*") == negotiate("application/json") == negotiate("text/html") == "json"
    assert negotiate(ARROW_STREAM) == "arrow_only"
    assert negotiate(f"{ARROW_STREAM}, application/json;q=0.5") == "arrow"
    assert negotiate(f"{ARROW_STREAM};q=0.4, application/json") == "json"
    assert negotiate(f"{ARROW_STREAM};q=0, */*") == "json"
    body = {"surface": spec, "grid": {"nu": 3, "nv": 3}}
    for accept in ("*/*", f"{ARROW_STREAM};q=0.1, application/json"):
        assert client.post("/v1/evaluate", json=body, headers={"Accept": accept}).headers["content-type"] == (
            "application/json"
        )
    both = client.post("/v1/evaluate", json=body, headers={"Accept": f"{ARROW_STREAM}, application/json;q=0.9"})
    assert both.headers["content-type"] == ARROW_STREAM
    refused = client.post("/v1/convert", json={"surface": spec}, headers=ARROW)
    assert refused.status_code == 406 and refused.headers["content-type"].startswith("application/problem+json")
    assert (refused.json()["code"], refused.json()["field"]) == ("not_acceptable", "accept")
    assert client.post("/v1/convert", json={"surface": spec}, headers={"Accept": f"{ARROW_STREAM}, */*"}).is_success


def test_large_answer_through_a_file_and_limits_per_format(client: TestClient, spec: dict[str, Any]) -> None:
    """A 15 MB Arrow answer goes through a file in memory (``AnswerFile``): equal to the library, nothing left
    behind; JSON keeps its lower number limit."""
    before = set(glob.glob("/dev/shm/surfbridge-worker-*-answer-*"))
    nu, nv = 400, 300
    want = _library_grid(spec, nu, nv, 1, True)
    body = {"surface": spec, "grid": {"nu": nu, "nv": nv}, "derivatives": 1, "normals": True}
    r = client.post("/v1/evaluate", json=body, headers=ARROW)
    assert int(r.headers["content-length"]) == len(r.content) > 1 << 20
    table = _table(r)
    for name in ("points", "du", "dv", "normals"):
        _same(_vectors(table, name), want[name])
    assert set(glob.glob("/dev/shm/surfbridge-worker-*-answer-*")) == before
    js = client.post("/v1/evaluate", json=body)
    _same(js.json()["normals"], want["normals"])
    many = {"surface": spec, "grid": {"nu": 450, "nv": 440}, "derivatives": 2, "normals": True}
    _problem(client.post("/v1/evaluate", json=many), "too_expensive", "grid")


def test_orjson_writes_shortest_round_trip_floats() -> None:
    """The JSON of awkward doubles reads back to the same bits (orjson's shortest round-trip formatting)."""
    from surfbridge.service.arrow import json_body

    rng = np.random.default_rng(11)
    a = np.concatenate(
        [
            rng.standard_normal(5000) * 10.0 ** rng.integers(-300, 300, 5000),
            [5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, -0.0, 0.1, 1 / 3],
        ]
    ).reshape(-1, 2)
    back = np.array(orjson.loads(json_body({"points": a}))["points"])
    assert np.array_equal(_bits(back), _bits(a))
    assert np.array_equal(_bits(np.array(json.loads(json_body({"points": a}))["points"])), _bits(a))


@pytest.mark.parametrize(
    ("path", "extra", "columns"),
    [
        ("/v1/operations/split", {"u": 0.5}, ("poles", "weights")),
        ("/v1/operations/isocurve", {"direction": "u", "at": 0.3}, ("poles", "weights")),
        ("/v1/operations/project", {"points": [[0, 0, 2], [0.3, 0.1, 0.5], [-2, 1, 0]]}, ("params", "points")),
        ("/v1/crosscheck", {"samples": 5, "deviation_map": True}, ("deviation_map.points",)),
    ],
)
def test_other_array_routes_answer_arrow_equal_to_json(
    client: TestClient, path: str, extra: dict[str, Any], columns: tuple[str, ...]
) -> None:
    spec = example("hemisphere_bezier")
    body = {"surface": spec, **extra}
    js = client.post(path, json=body)
    assert js.status_code == 200, js.text
    want = js.json()
    table = _table(client.post(path, json=body, headers=ARROW))
    meta = _meta(table)
    if path == "/v1/crosscheck":
        dmap = want["deviation_map"]
        _same(_vectors(table, "deviation_map.points"), np.array(dmap["points"]))
        for k in ("u", "v", "deviation"):
            assert np.array_equal(_bits(table.column(f"deviation_map.{k}").to_numpy()), _bits(np.array(dmap[k])))
        assert meta["passed"] == want["passed"] and "deviation_map" not in meta  # all of it in the columns
        return
    if path == "/v1/operations/project":
        _same(table.column("params").combine_chunks().flatten().to_numpy().reshape(-1, 2), np.array(want["params"]))
        _same(_vectors(table, "points"), np.array(want["points"]))
        assert table.column("distances").to_pylist() == want["distances"]
        assert meta == {k: v for k, v in want.items() if k not in ("params", "points", "distances")}
        assert meta["method"] == want["method"]
        return
    key = "curves" if path.endswith("isocurve") else "patches"
    poles, weights = _vectors(table, "poles"), table.column("weights").to_numpy()
    assert len(meta[key]) == len(want[key]) >= 1
    for net, full in zip(meta[key], want[key], strict=True):
        lo, shape = net["poles_offset"], net["poles_shape"]
        n = int(np.prod(shape))
        _same(poles[lo : lo + n].reshape(*shape, 3), np.array(full["poles"]))
        if full.get("weights") is not None:
            assert net["rational"] and np.array_equal(weights[lo : lo + n].reshape(shape), np.array(full["weights"]))
        rest = {k: v for k, v in net.items() if k not in ("poles_offset", "poles_shape", "rational")}
        assert rest == {k: v for k, v in full.items() if k not in ("poles", "weights")}


def test_stale_answer_files_are_removed(tmp_path: Any) -> None:
    """Answer files of a server that is gone are removed; a live server's are kept."""
    import os
    import subprocess
    import sys

    from surfbridge.service.arrow import clean_stale_answers

    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    dead, live = int(gone.stdout), os.getpid()
    for pid in (dead, live):
        (tmp_path / f"surfbridge-worker-{pid}-answer-0123").write_bytes(b"x")
    (tmp_path / "other-file").write_bytes(b"y")
    assert clean_stale_answers(str(tmp_path)) == [str(tmp_path / f"surfbridge-worker-{dead}-answer-0123")]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["other-file", f"surfbridge-worker-{live}-answer-0123"]


def test_triangular_grid_always_answers_its_params(client: TestClient) -> None:
    """A triangular kind's grid is no tensor grid (no us, vs): its params stay in the Arrow answer, equal to the
    library's grid, and its points to the library's evaluation there."""
    from surfbridge.converters.constructions.triangular import EXAMPLES

    spec = EXAMPLES["triangular_cubic"][1]()
    s = build(spec)
    gu, gv = s.grid(7, 6)
    table = _table(client.post("/v1/evaluate", json={"surface": spec, "grid": {"nu": 7, "nv": 6}}, headers=ARROW))
    assert table.column_names == ["params", "points"] and "us" not in _meta(table)
    _same(table.column("params").combine_chunks().flatten().to_numpy().reshape(-1, 2), np.stack([gu, gv], axis=1))
    _same(_vectors(table, "points"), s.evaluate(gu, gv, 0, False, "auto")["points"])


def test_answer_file_written_directly_equals_the_in_memory_stream(spec: dict[str, Any]) -> None:
    """The answer file (``_write_direct``: the kernel's strided views copied block by block into the file,
    the framing laid out by the IPC writer) holds the same bytes as pyarrow's own stream of the same answer,
    with 1-D, (n, 2), strided (n, 3) and string columns, and columns longer than one copy block."""
    import os

    from surfbridge.service.arrow import AnswerFile, arrow_body
    from surfbridge.service.routes.evaluation import EVALUATE_COLUMNS

    s = build(spec)
    (u0, u1), (v0, v1) = s.domain()
    us, vs = np.linspace(u0, u1, 300), np.linspace(v0, v1, 250)
    res = s.evaluate_grid(us, vs, 1, True)
    assert not res["points"].reshape(-1, 3).flags.c_contiguous  # views of the kernel's interleaved block
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    n = uu.size
    payload = {
        "params": np.stack([uu.ravel(), vv.ravel()], axis=1),
        "grid": {"nu": 300, "nv": 250},
        "us": us,
        "vs": vs,
        **{k: a.reshape(-1, 3) for k, a in res.items()},
        "curvature": {"gaussian": uu.ravel() * 0.5 - vv.ravel(), "status": ["ok"] * n},
    }
    in_memory = arrow_body(payload, EVALUATE_COLUMNS, files=False)
    ref = arrow_body(payload, EVALUATE_COLUMNS, files=True)
    assert isinstance(in_memory, bytes) and isinstance(ref, AnswerFile)
    try:
        with open(ref.path, "rb") as fh:
            data = fh.read()
    finally:
        os.unlink(ref.path)
    assert ref.size == len(data) == len(in_memory) > 1 << 20
    assert data == in_memory
    table = pa.ipc.open_stream(data).read_all()
    for name in ("points", "du", "dv", "normals"):
        _same(_vectors(table, name), res[name].reshape(-1, 3))
    _same(table.column("curvature.gaussian").to_numpy(), payload["curvature"]["gaussian"])
    assert table.column("curvature.status").to_pylist() == ["ok"] * n
    assert _meta(table)["grid"] == {"nu": 300, "nv": 250}


def test_answer_file_refuses_non_finite_numbers_and_leaves_no_file(spec: dict[str, Any]) -> None:
    from surfbridge.converters.core.errors import KernelError
    from surfbridge.service.arrow import arrow_body

    before = set(glob.glob("/dev/shm/surfbridge-worker-*-answer-*"))
    points = np.random.default_rng(3).normal(size=(200_000, 3))
    points[123_456, 1] = np.inf
    with pytest.raises(KernelError) as err:
        arrow_body({"points": points}, ("points",), files=True)
    assert err.value.code == "non_finite_result"
    assert set(glob.glob("/dev/shm/surfbridge-worker-*-answer-*")) == before


def test_answer_file_is_streamed_from_its_mapping_and_removed(tmp_path: Any) -> None:
    """The server's relay: the file is unlinked at once and sent as views of one mapping, every byte in
    order, in chunks of at most 4 MiB."""
    import asyncio
    import os

    from surfbridge.service.arrow import AnswerFile
    from surfbridge.service.offload import _file_answer

    data = np.random.default_rng(5).integers(0, 256, size=9 * 2**20 + 17, dtype=np.uint8).tobytes()
    path = tmp_path / "surfbridge-worker-1-answer-test"
    path.write_bytes(data)
    out = _file_answer(AnswerFile(str(path), len(data)), 200, ARROW_STREAM, [])
    assert not path.exists() and out.headers["content-length"] == str(len(data))

    async def collect() -> list[bytes]:
        return [bytes(chunk) async for chunk in out.body_iterator]  # type: ignore[misc]

    chunks = asyncio.run(collect())
    assert [len(c) for c in chunks] == [4 << 20, 4 << 20, 2**20 + 17]
    assert b"".join(chunks) == data
    empty = tmp_path / "surfbridge-worker-1-answer-empty"
    empty.write_bytes(b"")
    assert asyncio.run(_drain(_file_answer(AnswerFile(str(empty), 0), 200, None, []))) == b""
    assert not os.path.exists(empty)


async def _drain(response: Any) -> bytes:
    return b"".join([bytes(c) async for c in response.body_iterator])


def test_the_server_protocol_is_httptools_with_the_header_deadline() -> None:
    from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol

    from surfbridge.service.server import protocol_with_header_timeout

    cls = protocol_with_header_timeout(2.0)
    assert issubclass(cls, HttpToolsProtocol)
    assert {"on_headers_complete", "data_received", "connection_made"} <= set(vars(cls))


def test_406_is_in_the_openapi_document_of_the_json_only_routes(client: TestClient) -> None:
    """The JSON geometry routes without Arrow list 406; the Arrow routes do not (they never answer it)."""
    from surfbridge.service.arrow import ARROW_ROUTES

    doc = client.get("/openapi.json").json()
    with406 = {p for p, ops in doc["paths"].items() for op in ops.values() if "406" in op.get("responses", {})}
    assert {"/v1/convert", "/v1/operations/analyze"} <= with406
    assert not with406 & ARROW_ROUTES
    r = client.post("/v1/convert", json={"surface": example("nurbs_wave")}, headers=ARROW)
    assert r.status_code == 406 and r.json()["code"] == "not_acceptable"


def test_json_of_strided_arrays_equals_the_text_of_their_floats() -> None:
    """Strided views (the kernel's interleaved block) are written as contiguous arrays: the same text as
    their Python floats, parsed back bit for bit."""
    from surfbridge.service.arrow import json_body

    rng = np.random.default_rng(7)
    block = rng.normal(size=(5000, 4, 3)) * 10.0 ** rng.integers(-300, 300, size=(5000, 4, 3))
    payload: dict[str, Any] = {"points": block[:, 0], "du": block[:, 1], "nested": {"normals": block[:, 3]}, "n": 3}
    assert not payload["points"].flags.c_contiguous
    text = json_body(payload)
    assert text == orjson.dumps(
        {
            "points": block[:, 0].tolist(),
            "du": block[:, 1].tolist(),
            "nested": {"normals": block[:, 3].tolist()},
            "n": 3,
        }
    )
    back = orjson.loads(text)
    _same(back["du"], block[:, 1])
    _same(back["nested"]["normals"], block[:, 3])


def test_answer_file_falls_back_when_the_writer_hands_copies(monkeypatch: pytest.MonkeyPatch) -> None:
    """Were pyarrow's Python sink to receive copies instead of the placeholder buffers, the answer is written
    the ordinary way: never a placeholder's bytes (zeros) in place of the numbers."""
    import os

    from surfbridge.service import arrow

    block = np.random.default_rng(11).normal(size=(100_000, 4, 3))
    payload = {"points": block[:, 0], "normals": block[:, 3], "n": 1}
    direct = arrow.arrow_body(payload, ("points", "normals"), files=True)
    original = arrow._Layout.write
    monkeypatch.setattr(arrow._Layout, "write", lambda self, data: original(self, bytes(memoryview(data))))
    ref = arrow.arrow_body(payload, ("points", "normals"), files=True)
    want = arrow.arrow_body(payload, ("points", "normals"), files=False)
    assert isinstance(direct, arrow.AnswerFile) and isinstance(ref, arrow.AnswerFile)
    try:
        for answer in (direct, ref):
            with open(answer.path, "rb") as fh:
                assert fh.read() == want
    finally:
        os.unlink(direct.path)
        os.unlink(ref.path)
    table = pa.ipc.open_stream(want).read_all()
    _same(_vectors(table, "normals"), block[:, 3])


def _batches_stream(
    columns: dict[str, pa.Array], request: dict[str, Any] | None, batches: int, compression: str | None = None
) -> bytes:
    """``columns`` written ``batches`` times, as record batches of one stream (compressed when asked)."""
    meta = {REQUEST_KEY: orjson.dumps(request)} if request is not None else None
    schema = pa.schema([pa.field(k, a.type) for k, a in columns.items()], metadata=meta)
    sink = pa.BufferOutputStream()
    options = pa.ipc.IpcWriteOptions(compression=compression)
    with pa.ipc.new_stream(sink, schema, options=options) as w:
        for _ in range(batches):
            w.write_batch(pa.record_batch(list(columns.values()), schema=schema))
    return bytes(sink.getvalue().to_pybytes())


@pytest.mark.parametrize("compression", [None, "zstd", "lz4"])
def test_batch_header_reads_rows_and_compression_as_pyarrow_does(compression: str | None) -> None:
    """The flatbuffer reader's (rows, compressed) of each record-batch message equal pyarrow's own batch."""
    from surfbridge.service.arrow import _batch_header

    rows = [7, 0, 123_457]
    schema = pa.schema([pa.field("u", pa.float64()), pa.field("v", pa.float64())])
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, schema, options=pa.ipc.IpcWriteOptions(compression=compression)) as w:
        for n in rows:
            w.write_batch(pa.record_batch([pa.array(np.arange(n, dtype=float))] * 2, schema=schema))
    reader = pa.ipc.MessageReader.open_stream(sink.getvalue())
    assert reader.read_next_message().type == "schema"
    got = [_batch_header(m.metadata.to_pybytes()) for m in reader]
    assert got == [(n, compression is not None) for n in rows]
    assert [b.num_rows for b in pa.ipc.open_stream(sink.getvalue())] == rows


def test_compressed_and_oversized_streams_are_refused_before_their_bodies(
    client: TestClient, spec: dict[str, Any]
) -> None:
    """A 10⁶-row zstd or lz4 batch (a body of a few KB standing for 16 MB per batch) answers 422
    compressed_body naming params, in a body or a multipart part; uncompressed batches summing past
    max_eval_points answer too_many_points; a dictionary-encoded column bad_type."""
    request = {"surface": spec}
    binary = {"Content-Type": ARROW_STREAM}
    col = _params_column(np.full((1_000_000, 2), 0.5))
    for compression in ("zstd", "lz4"):
        bomb = _batches_stream({"params": col}, request, 3, compression)
        assert len(bomb) < 300_000
        _problem(client.post("/v1/evaluate", content=bomb, headers=binary), "compressed_body", "params")
        files = {
            "request": (None, orjson.dumps(request), "application/json"),
            "params": ("p.arrows", _batches_stream({"params": col}, None, 1, compression), ARROW_STREAM),
        }
        _problem(client.post("/v1/evaluate", files=files), "compressed_body", "params")
    third = _params_column(np.full((MAX_POINTS // 3 + 1, 2), 0.5))
    many = _batches_stream({"params": third}, request, 3)
    _problem(client.post("/v1/evaluate", content=many, headers=binary), "too_many_points", "params")
    codes = pa.DictionaryArray.from_arrays(pa.array([0, 1, 0], pa.int32()), pa.array([0.25, 0.5]))
    dictionary = _stream({"u": codes, "v": pa.array([0.1, 0.2, 0.3])}, request)
    _problem(client.post("/v1/evaluate", content=dictionary, headers=binary), "bad_type", "params")


def test_several_batches_and_empty_streams_are_read_as_before(client: TestClient, spec: dict[str, Any]) -> None:
    """Three record batches of params (and of u, v columns) answer as the JSON request of their rows in order;
    a stream of no batch answers empty_array."""
    rng = np.random.default_rng(21)
    uv = rng.uniform(size=(3 * 777, 2))
    request = {"surface": spec, "derivatives": 1}
    js = client.post("/v1/evaluate", json={**request, "params": uv.tolist()})
    assert js.status_code == 200
    _same(js.json()["du"], build(spec).evaluate(uv[:, 0], uv[:, 1], 1, False, "auto")["du"])
    meta = {REQUEST_KEY: orjson.dumps(request)}
    for columns in (["params"], ["u", "v"]):
        fields = (
            [pa.field("params", _params_column(uv).type)]
            if columns == ["params"]
            else [pa.field(c, pa.float64()) for c in columns]
        )
        schema = pa.schema(fields, metadata=meta)
        sink = pa.BufferOutputStream()
        with pa.ipc.new_stream(sink, schema) as w:
            for part in np.split(uv, 3):
                arrays = (
                    [_params_column(part)] if columns == ["params"] else [pa.array(part[:, 0]), pa.array(part[:, 1])]
                )
                w.write_batch(pa.record_batch(arrays, schema=schema))
        r = client.post("/v1/evaluate", content=sink.getvalue().to_pybytes(), headers={"Content-Type": ARROW_STREAM})
        assert r.content == js.content
    empty = _batches_stream({"params": _params_column(uv)}, request, 0)
    _problem(
        client.post("/v1/evaluate", content=empty, headers={"Content-Type": ARROW_STREAM}), "empty_array", "params"
    )


def test_damaged_streams_are_invalid_input_never_anything_else(spec: dict[str, Any]) -> None:
    """Every truncation and 400 single-byte corruptions of a three-batch stream are refused as InvalidInput
    (invalid_arrow and kin) or read to the original params: never another exception."""
    from surfbridge.converters.core.errors import InvalidInput
    from surfbridge.service.arrow import read_request

    uv = np.random.default_rng(2).uniform(size=(40, 2))
    good = _batches_stream({"params": _params_column(uv)}, {"surface": spec}, 3)
    rng = np.random.default_rng(3)
    damaged = [good[:i] for i in range(0, len(good), 7)]
    for _ in range(400):
        b = bytearray(good)
        b[int(rng.integers(len(b)))] = int(rng.integers(256))
        damaged.append(bytes(b))
    read = refused = 0
    for body in damaged:
        try:
            _, params = read_request(body, ARROW_STREAM, MAX_POINTS)
        except InvalidInput:
            refused += 1
        else:
            read += 1
            assert params.shape[1] == 2
    assert refused > len(damaged) // 4 and read + refused == len(damaged)


def test_fixed_shape_tensor_params(client: TestClient, spec: dict[str, Any]) -> None:
    """A fixed_shape_tensor params column (``FixedShapeTensorArray.from_numpy_ndarray``) answers as the JSON
    request; a [3] tensor is read as its barycentric rows."""
    from surfbridge.service.arrow import params_of

    uv = np.random.default_rng(8).uniform(size=(501, 2))
    request = {"surface": spec}
    js = client.post("/v1/evaluate", json={**request, "params": uv.tolist()})
    tensor = pa.FixedShapeTensorArray.from_numpy_ndarray(uv)
    r = client.post(
        "/v1/evaluate", content=_stream({"params": tensor}, request), headers={"Content-Type": ARROW_STREAM}
    )
    assert js.status_code == 200 and r.content == js.content
    bary = np.random.default_rng(9).dirichlet([1, 1, 1], size=50)
    table = pa.table({"params": pa.FixedShapeTensorArray.from_numpy_ndarray(bary)})
    _same(params_of(table, MAX_POINTS), bary)
    flat = pa.table({"params": pa.FixedShapeTensorArray.from_numpy_ndarray(np.zeros((4, 2, 2)))})
    with pytest.raises(Exception) as err:
        params_of(flat, MAX_POINTS)
    assert getattr(err.value, "code", None) == "bad_type"


def test_multipart_part_names_are_read_from_name_not_filename(client: TestClient, spec: dict[str, Any]) -> None:
    """``filename="request"; name="params"`` is the params part (the name inside filename= is not the name)."""
    uv = np.random.default_rng(4).uniform(size=(60, 2))
    request = {"surface": spec}
    js = client.post("/v1/evaluate", json={**request, "params": uv.tolist()})
    stream = _stream({"params": _params_column(uv)}, None)
    body = (
        b'--xx\r\nContent-Disposition: form-data; filename="params"; name="request"\r\n\r\n'
        + orjson.dumps(request)
        + b'\r\n--xx\r\nContent-Disposition: form-data; filename="request"; name="params"\r\n'
        b"Content-Type: application/vnd.apache.arrow.stream\r\n\r\n" + stream + b"\r\n--xx--\r\n"
    )
    r = client.post("/v1/evaluate", content=body, headers={"Content-Type": "multipart/form-data; boundary=xx"})
    assert js.status_code == 200 and r.content == js.content


def test_accept_ties_order_problem_json_and_spaced_q() -> None:
    assert negotiate(f"{ARROW_STREAM}, application/json") == "arrow"
    assert negotiate(f"application/json, {ARROW_STREAM}") == "json"
    assert negotiate(f"{ARROW_STREAM}, application/problem+json") == "arrow_only"
    assert negotiate(f"{ARROW_STREAM}; q = 0.5, application/json; q = 0.4") == "arrow"
    assert negotiate(f"{ARROW_STREAM}; q = 0.4, application/json; q = 0.5") == "json"
    assert negotiate(f"{ARROW_STREAM}, */*") == "arrow"
    assert negotiate(f"*/*, {ARROW_STREAM}") == "json"
    assert negotiate(f"application/json;q=0, {ARROW_STREAM}") == "arrow_only"


def test_406_on_the_json_upload_routes(client: TestClient) -> None:
    """/v1/compare and /v1/import (served in the server process) answer 406 to an Arrow-only Accept and list
    it in the OpenAPI document; with JSON acceptable they read the body as ever; the mesh upload (a file) does not."""
    doc = client.get("/openapi.json").json()
    for path in ("/v1/compare", "/v1/import"):
        r = client.post(path, content=b"x", headers=ARROW)
        assert r.status_code == 406 and r.headers["content-type"].startswith("application/problem+json")
        assert (r.json()["code"], r.json()["field"]) == ("not_acceptable", "accept")
        assert (
            client.post(path, content=b"x", headers={"Accept": f"{ARROW_STREAM}, application/json"}).status_code == 422
        )
        assert "406" in doc["paths"][path]["post"]["responses"]
    assert "406" not in doc["paths"]["/v1/ffd/mesh"]["post"]["responses"]


def _answer_files() -> set[str]:
    import tempfile

    return {p for d in ("/dev/shm", tempfile.gettempdir()) for p in glob.glob(f"{d}/surfbridge-worker-*-answer-*")}


def test_answer_without_room_for_a_file_goes_through_the_pipe(monkeypatch: pytest.MonkeyPatch) -> None:
    """No directory with room (statvfs), or a write failing with ENOSPC (direct, ordinary and encoded
    answers): the answer comes back as the same bytes, no partial file left; another write error propagates
    and removes its file too."""
    import errno

    from surfbridge.service import arrow

    block = np.random.default_rng(12).normal(size=(100_000, 4, 3))
    payload = {"points": block[:, 0], "normals": block[:, 3], "n": 1}
    want = arrow.arrow_body(payload, ("points", "normals"), files=False)
    data = b"[" + b"1.5," * 400_000 + b"2]"
    before = _answer_files()
    with monkeypatch.context() as m:
        m.setattr(arrow, "_free_bytes", lambda directory: 0)
        assert arrow.arrow_body(payload, ("points", "normals"), files=True) == want
        assert arrow.file_body(data) == data
    original = arrow._write_all
    written: list[int] = []

    def full(fd: int, chunk: Any) -> None:
        if written:
            raise OSError(errno.ENOSPC, "No space left on device")
        written.append(1)
        original(fd, chunk)

    with monkeypatch.context() as m:
        m.setattr(arrow, "_write_all", full)
        assert arrow.arrow_body(payload, ("points", "normals"), files=True) == want
        written[:] = [1]  # the encoded answer is one write: refuse it
        assert arrow.file_body(data) == data

    def stream_full(fd: int, batch: pa.RecordBatch) -> None:
        os.write(fd, b"x" * 10)
        raise OSError(errno.ENOSPC, "No space left on device")

    with monkeypatch.context() as m:  # the ordinary IPC writer's path (the direct one not taken)
        m.setattr(arrow, "_layout", lambda batch, sources: None)
        m.setattr(arrow, "_write_stream", stream_full)
        assert arrow.arrow_body(payload, ("points", "normals"), files=True) == want

    def denied(fd: int, chunk: Any) -> None:
        raise OSError(errno.EIO, "I/O error")

    with monkeypatch.context() as m:
        m.setattr(arrow, "_write_all", denied)
        with pytest.raises(OSError):
            arrow.file_body(data)
    assert _answer_files() == before
    table = pa.ipc.open_stream(want).read_all()
    _same(_vectors(table, "normals"), block[:, 3])


def test_answer_past_a_file_size_limit_goes_through_the_pipe(tmp_path: Any) -> None:
    """Under RLIMIT_FSIZE of 4 MiB (as a small /dev/shm refuses), a 9.6 MB answer comes back as bytes equal to
    the in-memory stream, and no file is left (a real EFBIG, in a child process)."""
    import subprocess
    import sys

    code = (
        "import resource, signal, glob, tempfile, numpy as np, pyarrow as pa\n"
        "from surfbridge.service import arrow\n"
        "signal.signal(signal.SIGXFSZ, signal.SIG_IGN)\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (4 << 20, resource.RLIM_INFINITY))\n"
        "b = np.random.default_rng(1).normal(size=(200_000, 2, 3))\n"
        "p = {'points': b[:, 0], 'normals': b[:, 1]}\n"
        "got = arrow.arrow_body(p, ('points', 'normals'), files=True)\n"
        "assert isinstance(got, bytes) and got == arrow.arrow_body(p, ('points', 'normals')), type(got)\n"
        "assert len(got) > 9_000_000\n"
        "print(len(got))\n"
    )
    before = _answer_files()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert int(out.stdout) > 9_000_000
    assert _answer_files() == before
