"""``POST /v1/batch``: every item answered as its single route answers it, in input order, bad items in place.

The oracle of every result line is the single route itself, asked the same body in the same app: equal JSON
answers (problems without their request id), the same file bytes and figures headers for file answers. The
limits are refused with 422 before any work, and ``/healthz`` stays quick while a big batch runs on a real
server.
"""

from __future__ import annotations

import base64
import json
import os
import re
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest
from fastapi.testclient import TestClient

from surfbridge import build
from surfbridge.service.app import create_app
from surfbridge.service.routes.batch import BATCH_MEDIA_TYPES, batch_ops
from surfbridge.service.settings import Settings

from .conftest import free_port

NDJSON = {"content-type": "application/x-ndjson"}


@pytest.fixture(scope="module")
def client() -> Iterator[TestClient]:
    with TestClient(create_app(Settings(workers=2, cheap_workers=0))) as c:
        c.app.state.pool.wait_ready()  # type: ignore[attr-defined]
        yield c


def _example(client: TestClient, name: str) -> dict[str, Any]:
    answer = client.get(f"/v1/examples/{name}")
    assert answer.status_code == 200
    out: dict[str, Any] = answer.json()
    return out


def _lines(items: list[Any]) -> str:
    return "\n".join(x if isinstance(x, str) else json.dumps(x) for x in items) + "\n"


def _batch(client: TestClient, items: list[Any]) -> list[dict[str, Any]]:
    answer = client.post("/v1/batch", content=_lines(items), headers=NDJSON)
    assert answer.status_code == 200, answer.text
    assert answer.headers["content-type"].startswith("application/x-ndjson")
    return [json.loads(line) for line in answer.text.splitlines()]


def _single(client: TestClient, op: str, body: dict[str, Any]) -> tuple[int, Any, dict[str, str]]:
    """The single route's answer: status, JSON (problem without its request id) or bytes, headers."""
    answer = client.post(f"/v1/{op}", json=body)
    kind = answer.headers.get("content-type", "")
    if "json" in kind:
        value = answer.json()
        if isinstance(value, dict):
            value.pop("request_id", None)
        return answer.status_code, value, dict(answer.headers)
    return answer.status_code, answer.content, dict(answer.headers)


def _step_body(data: bytes) -> bytes:
    """A STEP file's DATA section, with OCCT's default product name made constant: the HEADER carries the time
    of writing, and the default PRODUCT name OCCT's writer numbers per process ("... translator 8.0 2"), so
    two writes of the same surface differ there and nowhere else."""
    start = data.index(b"\nDATA;")
    return re.sub(rb"STEP translator [0-9.]+ [0-9]+", b"STEP translator", data[start:])


def test_every_item_equals_its_single_route(client: TestClient) -> None:
    wave = _example(client, "nurbs_wave")
    torus = _example(client, "torus_7")
    tri = _example(client, "triangular_cubic")
    items = [
        {"op": "evaluate", "body": {"surface": wave, "grid": {"nu": 5, "nv": 4}, "derivatives": 1, "normals": True}},
        {"op": "convert", "body": {"surface": torus}},
        {"op": "crosscheck", "body": {"surface": wave, "samples": 7}},
        {"op": "export/stl", "body": {"surface": torus}},
        {"op": "export/step", "body": {"surface": wave}},
        {"op": "operations/split", "body": {"surface": wave, "u": 0.3}},
        {"op": "operations/elevate", "body": {"surface": torus, "u_increase": 1, "v_increase": 0}},
        {"op": "evaluate", "body": {"surface": tri, "params": [[0.2, 0.3], [0.1, 0.1]]}},
    ]
    results = _batch(client, items)
    assert [r["index"] for r in results] == list(range(len(items)))
    assert [r["op"] for r in results] == [it["op"] for it in items]
    for item, result in zip(items, results, strict=True):
        status, expected, headers = _single(client, item["op"], item["body"])
        assert result["status"] == status, (item["op"], result["body"])
        if isinstance(expected, bytes):
            body = result["body"]
            data = base64.b64decode(body["content_base64"])
            assert body["media_type"] == headers["content-type"].split(";")[0]
            if item["op"] == "export/step":
                assert _step_body(data) == _step_body(expected) and data.startswith(b"ISO-10303-21")
            else:
                assert data == expected and len(data) > 84
            for name in ("x-surfbridge-exact", "x-surfbridge-max-deviation", "x-surfbridge-triangles"):
                assert body["headers"].get(name) == headers.get(name), name
        else:
            assert result["body"] == expected, item["op"]
    # and the library agrees with the evaluation (a real oracle, not only the route)
    points = np.asarray(results[0]["body"]["points"])
    params = np.asarray(results[0]["body"]["params"])
    native = build(wave).evaluate(params[:, 0], params[:, 1])["points"]
    assert np.allclose(points, native, atol=1e-12) and np.ptp(native[:, 2]) > 0.1


def test_order_is_kept_with_items_of_very_different_cost(client: TestClient) -> None:
    wave = _example(client, "nurbs_wave")
    slow = {"op": "crosscheck", "body": {"surface": wave, "samples": 60, "step_roundtrip": True}}
    quick = [{"op": "evaluate", "body": {"surface": wave, "params": [[k / 10, 0.5]]}} for k in range(11)]
    items = [slow, *quick[:5], slow, *quick[5:]]
    results = _batch(client, items)
    assert [r["index"] for r in results] == list(range(len(items)))
    assert [r["status"] for r in results] == [200] * len(items)
    assert results[0]["body"]["passed"] is True and results[6]["body"]["passed"] is True
    # each quick item's answer is its own point, in its own place
    evaluated = [r["body"] for r in results if r["op"] == "evaluate"]
    surface = build(wave)
    for k, body in enumerate(evaluated):
        assert body["params"] == [[k / 10, 0.5]]
        native = surface.evaluate(np.array([k / 10]), np.array([0.5]))["points"]
        assert np.allclose(body["points"][0], native[0], atol=1e-12)


def test_bad_lines_and_bad_items_are_answered_in_place(client: TestClient) -> None:
    wave = _example(client, "nurbs_wave")
    good = {"op": "convert", "body": {"surface": wave}}
    out_of_domain = {"surface": wave, "params": [[5.0, 5.0]]}
    bad_poles = {"surface": {"kind": "bezier", "poles": [[[0, 0, 0]]]}}
    items: list[Any] = [
        good,
        "{not json",
        [1, 2, 3],
        {"op": "no/such/op", "body": {}},
        {"op": "import", "body": {}},
        {"op": "convert"},
        {"op": "convert", "body": {"surface": wave}, "extra": 1},
        {"op": "evaluate", "body": out_of_domain},
        {"op": "convert", "body": bad_poles},
        good,
    ]
    results = _batch(client, items)
    assert [r["index"] for r in results] == list(range(len(items)))
    by = {r["index"]: r for r in results}
    single_ok = _single(client, "convert", {"surface": wave})[1]
    assert by[0]["status"] == 200 and by[0]["body"] == single_ok and by[9]["body"] == single_ok

    def refused(i: int, code: str, field: str) -> None:
        r = by[i]
        assert r["status"] == 422 and r["body"]["status"] == 422, r
        assert (r["body"]["code"], r["body"]["field"]) == (code, field), r["body"]

    refused(1, "invalid_item", "items.1")
    refused(2, "invalid_item", "items.2")
    refused(3, "unknown_op", "items.3.op")
    refused(4, "unknown_op", "items.4.op")  # uploads take files: not batch operations
    refused(5, "invalid_item", "items.5.body")
    refused(6, "invalid_item", "items.6")
    for i, op, body in ((7, "evaluate", out_of_domain), (8, "convert", bad_poles)):
        status, expected, _ = _single(client, op, body)
        assert status == 422 and by[i]["status"] == 422
        assert by[i]["body"] == expected  # the single route's own problem: same code, field, errors
    assert by[7]["body"]["code"] == "out_of_domain" and by[7]["body"]["field"] == "params.0"


def test_the_operations_are_the_json_geometry_routes() -> None:
    ops = batch_ops(create_app(Settings(workers=0)).routes)
    assert {"evaluate", "convert", "crosscheck", "operations/split", "operations/project"} <= set(ops)
    assert {f"export/{f}" for f in ("step", "iges", "brep", "stl", "obj", "glb", "ply")} <= set(ops)
    assert not {"import", "ffd/mesh", "batch", "healthz"} & set(ops)


@pytest.mark.parametrize(
    ("content", "headers", "code", "field"),
    [
        (b"", NDJSON, "schema_missing", "body"),
        (b"hello\nworld\n", NDJSON, "invalid_body", "body"),
        (b"\xff\xfe{}\n", NDJSON, "invalid_body", "body"),
        (
            b'{"op": "convert", "body": {}}\n',
            {"content-type": "application/json"},
            "unsupported_media_type",
            "content-type",
        ),
        (b'{"op": "convert", "body": {}}\n', {}, "unsupported_media_type", "content-type"),
    ],
)
def test_a_body_that_is_not_json_lines_is_422(
    client: TestClient, content: bytes, headers: dict[str, str], code: str, field: str
) -> None:
    answer = client.post("/v1/batch", content=content, headers=headers)
    assert answer.status_code == 422, answer.text
    assert answer.headers["content-type"].startswith("application/problem+json")
    assert (answer.json()["code"], answer.json()["field"]) == (code, field)


def test_every_documented_media_type_is_taken(client: TestClient) -> None:
    line = json.dumps({"op": "convert", "body": {"surface": _example(client, "torus_7")}})
    for media in BATCH_MEDIA_TYPES:
        answer = client.post("/v1/batch", content=line, headers={"content-type": f"{media}; charset=utf-8"})
        assert answer.status_code == 200 and json.loads(answer.text)["status"] == 200, media


def test_limits_are_refused_before_any_work() -> None:
    settings = Settings(workers=0, max_batch_items=3, max_batch_bytes=2000)
    with TestClient(create_app(settings)) as c:
        item = json.dumps({"op": "convert", "body": {"surface": c.get("/v1/examples/torus_7").json()}})
        assert len(item) < 1000
        jobs = c.app.state.pool.stats["jobs"]  # type: ignore[attr-defined]
        many = c.post("/v1/batch", content="\n".join([item[:10]] * 4), headers=NDJSON)
        assert many.status_code == 422 and many.json()["code"] == "too_many_items" and many.json()["field"] == "body"
        assert "max_batch_items" in many.json()["detail"]
        big = c.post("/v1/batch", content=item + "\n" + " " * 2000 + "\n" + item, headers=NDJSON)
        assert big.status_code == 422 and big.json()["code"] == "batch_too_large" and big.json()["field"] == "body"
        assert c.app.state.pool.stats["jobs"] == jobs  # type: ignore[attr-defined]  # nothing ran
        fits = c.post("/v1/batch", content="\n\n".join([item] * 3), headers=NDJSON)  # blank lines are no items
        assert fits.status_code == 200 and [json.loads(x)["status"] for x in fits.text.splitlines()] == [200] * 3


def test_items_not_started_within_the_batch_time_are_504_in_place() -> None:
    with TestClient(create_app(Settings(workers=0, max_batch_seconds=0.0))) as c:
        item = {"op": "convert", "body": {"surface": c.get("/v1/examples/torus_7").json()}}
        results = _batch(c, [item, "nope", item])
        assert [r["status"] for r in results] == [504, 422, 504]
        assert results[0]["body"]["code"] == "batch_deadline" and results[0]["body"]["field"] == "items.0"
        assert results[2]["body"]["field"] == "items.2"


@contextmanager
def _serve(env: dict[str, str], log: Path) -> Iterator[tuple[str, subprocess.Popen[bytes]]]:
    """``surfbridge serve`` in its own process on a free port (so that no client shares its GIL)."""
    port = free_port()
    with log.open("wb") as sink:
        proc = subprocess.Popen(
            [str(Path(sys.executable).parent / "surfbridge"), "serve", "--port", str(port), "--log-level", "warning"],
            env={**os.environ, **env},
            stdout=sink,
            stderr=sink,
        )
    try:
        yield f"http://127.0.0.1:{port}", proc
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:  # pragma: no cover
            proc.kill()
            proc.wait()


def _wait_ready(base: str, proc: subprocess.Popen[bytes], seconds: float = 300.0) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        assert proc.poll() is None, "surfbridge serve exited"
        try:
            if httpx.get(f"{base}/readyz").status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.1)
    raise AssertionError("the service never became ready")


def test_healthz_answers_at_once_during_a_big_batch(tmp_path: Path) -> None:
    with _serve({"SURFBRIDGE_WORKERS": "2", "SURFBRIDGE_CHEAP_WORKERS": "0"}, tmp_path / "serve.log") as (base, proc):
        _wait_ready(base, proc)
        wave = httpx.get(f"{base}/v1/examples/nurbs_wave").json()
        big_points = [[u / 299, v / 299] for u in range(300) for v in range(0, 300, 3)]  # 30,000 points
        items = [
            {"op": "crosscheck", "body": {"surface": wave, "samples": 40}},
            {"op": "export/stl", "body": {"surface": wave}},
            {"op": "evaluate", "body": {"surface": wave, "params": big_points, "derivatives": 2}},
        ] * 8
        lines: list[dict[str, Any]] = []
        line_at: list[float] = []

        def send() -> None:
            with httpx.Client(timeout=600) as c:
                with c.stream("POST", f"{base}/v1/batch", content=_lines(items), headers=NDJSON) as answer:
                    for line in answer.iter_lines():
                        if line:
                            line_at.append(time.monotonic())
                            lines.append(json.loads(line))

        sender = threading.Thread(target=send)
        started = time.monotonic()
        sender.start()
        waits: list[float] = []
        with httpx.Client(timeout=10) as probe:
            while sender.is_alive():
                t0 = time.monotonic()
                assert probe.get(f"{base}/healthz").status_code == 200
                waits.append(time.monotonic() - t0)
                time.sleep(0.05)
        sender.join()
        done = time.monotonic()
        log = (tmp_path / "serve.log").read_text(errors="replace")
        assert [r["index"] for r in lines] == list(range(len(items))), log[-3000:]
        assert all(r["status"] == 200 for r in lines), [r["body"] for r in lines if r["status"] != 200][:1]
        assert len(waits) >= 20, "the batch ended before /healthz was probed under load"
        # every probe but the slowest 5 % within 0.5 s; none over 2 s (the machine may be shared: one process
        # stall of the OS scheduler is not the event loop waiting for the batch)
        slow = float(np.percentile(waits, 95))
        assert slow < 0.5 and max(waits) < 2.0, f"/healthz p95 {slow:.3f} s, max {max(waits):.3f} s during the batch"
        # streamed: the first result left long before the last item was done
        assert line_at[0] - started < 0.8 * (done - started)
