"""A fresh start: ``surfbridge serve`` with an empty kernel cache binds its socket at once and compiles in a worker.

The behaviour, not the timing: ``/healthz`` answers 200 while ``/readyz`` still answers 503 (the first worker is
compiling the kernels into the fresh cache), and a request sent before readiness waits and is answered 200 with
the library's answer once the pool is up. The timings are measured by ``bench/coldstart.py``.
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest

from surfbridge import build
from surfbridge.converters.examples import example

from .conftest import free_port

pytestmark = pytest.mark.slow


def test_fresh_cache_healthz_at_once_readyz_later_early_request_served(tmp_path: Path) -> None:
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env.update(SURFBRIDGE_CACHE_DIR=str(tmp_path / "cache"), SURFBRIDGE_WORKERS="1", SURFBRIDGE_CHEAP_WORKERS="0")
    log = (tmp_path / "serve.log").open("wb")
    proc = subprocess.Popen(
        [str(Path(sys.executable).parent / "surfbridge"), "serve", "--port", str(port), "--log-level", "warning"],
        env=env,
        stdout=log,
        stderr=log,
    )
    surface = example("nurbs_wave")
    early: dict[str, Any] = {}
    try:
        end = time.monotonic() + 120
        while True:
            assert proc.poll() is None, (tmp_path / "serve.log").read_text()[-2000:]
            assert time.monotonic() < end, "/healthz never answered"
            try:
                if httpx.get(f"{base}/healthz", timeout=5).status_code == 200:
                    break
            except httpx.TransportError:
                time.sleep(0.05)
        # the pool is compiling the kernels into the empty cache: alive, not ready
        readyz = httpx.get(f"{base}/readyz", timeout=5)
        assert readyz.status_code == 503 and readyz.json() == {"status": "starting"}

        def send() -> None:
            early["answer"] = httpx.post(
                f"{base}/v1/evaluate", json={"surface": surface, "grid": {"nu": 4, "nv": 3}}, timeout=1200
            )
            early["at"] = time.monotonic()

        sender = threading.Thread(target=send)
        sender.start()
        ready_at = None
        end = time.monotonic() + 1200
        while ready_at is None:
            assert time.monotonic() < end, "/readyz never turned 200"
            assert httpx.get(f"{base}/healthz", timeout=5).status_code == 200  # alive all along
            if httpx.get(f"{base}/readyz", timeout=5).status_code == 200:
                ready_at = time.monotonic()
            else:
                time.sleep(0.2)
        sender.join(timeout=1200)
        answer = early["answer"]
        assert answer.status_code == 200, answer.text
        body = answer.json()
        params = np.asarray(body["params"])
        expected = build(surface).evaluate(params[:, 0], params[:, 1])["points"]
        assert params.shape == (12, 2) and np.allclose(body["points"], expected, atol=1e-12)
        # the kernels went into the fresh cache (compiled there, by the worker)
        assert list((tmp_path / "cache").rglob("*.nbi")), "no kernel was cached in the fresh cache dir"
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:  # pragma: no cover
            proc.kill()
            proc.wait()
        log.close()
