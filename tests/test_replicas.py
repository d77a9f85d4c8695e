"""Running replicas: the liveness, readiness and metrics a load balancer and a scraper read of each replica.

- ``/healthz`` answers while the pool's only worker is still starting; ``/readyz`` is 503 until it has
  started and 200 after (a worker held in its warm-up by a flag file: no timing involved);
- ``/metrics`` counts requests by route template and status and problems by code, and reads the pool;
- 3 replicas behind HAProxy (``examples/replicas/haproxy.cfg``) lose no request when one is killed under load
  (``bench/replicas.py`` is the harness; it measures the same).
"""

from __future__ import annotations

import os
import re
import sys
import time
from pathlib import Path
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient

from surfbridge.service.app import create_app
from surfbridge.service.pool import PoolConfig, WorkerPool
from surfbridge.service.settings import Settings

FLAG_ENV = "SURFBRIDGE_TEST_READY_FLAG"


def gated_warm_up() -> None:
    """A worker's warm-up that waits until the file named by ``SURFBRIDGE_TEST_READY_FLAG`` exists."""
    flag = Path(os.environ[FLAG_ENV])
    end = time.monotonic() + 300
    while not flag.exists() and time.monotonic() < end:
        time.sleep(0.05)


def echo(name: str, kwargs: dict[str, Any]) -> Any:
    """A runner answering every job with its arguments."""
    return {"name": name, "kwargs": kwargs}


def _sample(text: str, name: str, **labels: str) -> float | None:
    """The value of one sample of the exposition ``text`` (labels in any order), None when absent."""
    for line in text.splitlines():
        m = re.fullmatch(rf"{re.escape(name)}(?:\{{(.*)\}})? (\S+)", line)
        if m is None:
            continue
        got = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1) or ""))
        if got == labels:
            return float(m.group(2))
    return None


def test_readyz_waits_for_the_workers_healthz_never(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    flag = tmp_path / "go"
    monkeypatch.setenv(FLAG_ENV, str(flag))
    with TestClient(create_app(Settings(workers=0))) as client:
        inline = client.app.state.pool  # type: ignore[attr-defined]
        pool = WorkerPool(echo, PoolConfig(workers=1, cheap_workers=0, startup_timeout=300), gated_warm_up)
        client.app.state.pool = pool  # type: ignore[attr-defined]
        try:
            assert client.get("/healthz").json() == {"status": "ok"}
            starting = client.get("/readyz")
            assert starting.status_code == 503 and starting.headers["retry-after"] == "1"
            text = client.get("/metrics").text
            assert _sample(text, "surfbridge_workers_ready") == 0.0
            assert _sample(text, "surfbridge_workers", lane="any") == 1.0
            flag.write_text("go")
            end = time.monotonic() + 300
            while client.get("/readyz").status_code != 200:
                assert time.monotonic() < end, "the worker never became ready"
                time.sleep(0.1)
            assert client.get("/readyz").json() == {"status": "ready"}
            assert pool.run("x", {"a": 1}) == {"name": "x", "kwargs": {"a": 1}}
            text = client.get("/metrics").text
            assert _sample(text, "surfbridge_workers_ready") == 1.0
            assert _sample(text, "surfbridge_jobs_total", outcome="done") == 1.0
            assert _sample(text, "surfbridge_queue_depth") == 0.0
            assert (_sample(text, "surfbridge_requests_total", method="GET", route="/readyz", status="503") or 0) >= 1
        finally:
            pool.close()
            client.app.state.pool = inline  # type: ignore[attr-defined]


def test_metrics_count_requests_by_route_template_and_problems_by_code() -> None:
    with TestClient(create_app(Settings(workers=0))) as client:
        assert client.get("/v1/examples/torus_7").status_code == 200
        assert client.get("/v1/examples/torus_9").status_code == 200
        assert client.get("/v1/examples/no-such-example").status_code == 404
        assert client.get("/no/such/path").status_code == 404
        bad = client.post("/v1/convert", json={"surface": {"kind": "bezier", "poles": [[[0, 0, 0]]]}})
        assert bad.status_code == 422
        answer = client.get("/metrics")
        assert answer.status_code == 200 and answer.headers["content-type"].startswith("text/plain")
        text = answer.text
        route = "/v1/examples/{name}"
        assert _sample(text, "surfbridge_requests_total", method="GET", route=route, status="200") == 2.0
        assert _sample(text, "surfbridge_requests_total", method="GET", route=route, status="404") == 1.0
        assert _sample(text, "surfbridge_requests_total", method="GET", route="unmatched", status="404") == 1.0
        assert _sample(text, "surfbridge_requests_total", method="POST", route="/v1/convert", status="422") == 1.0
        assert _sample(text, "surfbridge_problems_total", code="not_found") == 2.0  # the example and the path
        assert _sample(text, "surfbridge_request_seconds_count", method="GET", route=route) == 3.0
        assert _sample(text, "surfbridge_request_seconds_bucket", method="GET", route=route, le="+Inf") == 3.0
        refused = bad.json()["code"]  # the 422's own code, counted once
        assert _sample(text, "surfbridge_problems_total", code=refused) == 1.0, text
        # the raw paths never become labels
        assert "torus_7" not in text and "/no/such/path" not in text


def _replicas_harness() -> Any:
    """``bench/replicas.py`` (the replicas, haproxy and the load client), loaded by path: one harness for the
    measurement and the test."""
    import importlib.util

    path = Path(__file__).resolve().parents[1] / "bench" / "replicas.py"
    spec = importlib.util.spec_from_file_location("surfbridge_bench_replicas", path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_three_replicas_behind_haproxy_lose_no_request_when_one_is_killed(tmp_path: Path) -> None:
    """3 replicas behind Debian's haproxy (examples/replicas/haproxy.cfg), 8 client threads sending 360
    evaluations, one replica SIGKILLed after a third of them: every request answered 200 with the library's
    points, and the killed replica is really gone."""
    import shutil

    if shutil.which("haproxy") is None:
        if os.environ.get("CI") == "true":
            pytest.fail("haproxy is missing under CI=true (.ci/haproxy-deps.sh installs it)")
        pytest.skip("haproxy is not installed (.ci/haproxy-deps.sh installs Debian's package)")
    bench = _replicas_harness()
    requests = 360
    with bench.replicas(tmp_path / "logs", workers=1) as r:
        killed: dict[str, int] = {}

        def progress(done: int) -> None:
            if done >= requests // 3 and not killed:
                killed["pid"] = r.kill(0)
                killed["at"] = done

        result = bench.load(r.base, requests, 8, progress)
        assert killed, "the replica was never killed"
        assert r.procs[r.ports[0]].returncode == -9  # SIGKILL, not a clean stop
        survivors = [httpx.get(f"http://127.0.0.1:{p}/readyz", timeout=5).status_code for p in r.ports[1:]]
    assert result.failed == [], result.failed[:5]
    assert result.wrong == [], result.wrong[:5]
    assert result.requests == requests and killed["at"] < requests  # requests kept coming after the kill
    assert survivors == [200, 200]
