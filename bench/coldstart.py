"""Cold start of ``surfbridge serve`` on a fresh machine: seconds to the first ``/healthz`` 200, to ``/readyz``
200, and the latency of a request sent at once (before readiness), with an empty kernel cache.

    .venv/bin/python bench/coldstart.py [--runs 1] [--warm] [--workers 2]

Each run makes a fresh cache directory (``SURFBRIDGE_CACHE_DIR=$(mktemp -d)``, so that every kernel is
compiled again, as on a fresh machine or a fresh container), starts ``surfbridge serve`` on a free loopback
port and polls ``/healthz`` every 20 ms from the moment the process is started. As soon as ``/healthz`` answers,
one ``/v1/convert`` of the reference surface is sent (it waits for a worker up to its deadline) while
``/readyz`` is polled. ``--warm`` runs once more with the cache the fresh run filled (a restart).

``run(quick)`` returns the rows for a bench runner: cache, healthz_s, readyz_s, first_request_s,
first_request_status.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import httpx
from reference import reference_surface  # bench/ is on the path

ROOT = Path(__file__).resolve().parents[1]
SURFBRIDGE = Path(sys.executable).parent / "surfbridge"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _convert_body() -> dict[str, Any]:
    return {"surface": reference_surface().to_spec()}


def one_start(cache: Path, workers: int, label: str) -> dict[str, Any]:
    """Start the service once with ``cache`` as its cache dir; the seconds to each milestone."""
    port = _free_port()
    env = dict(os.environ, SURFBRIDGE_CACHE_DIR=str(cache), SURFBRIDGE_WORKERS=str(workers))
    env.pop("NUMBA_CACHE_DIR", None)
    base = f"http://127.0.0.1:{port}"
    t0 = time.monotonic()
    proc = subprocess.Popen(
        [str(SURFBRIDGE), "serve", "--port", str(port), "--log-level", "warning"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        cwd=ROOT,
    )
    first: dict[str, Any] = {}
    try:
        with httpx.Client(timeout=5.0) as client:
            healthz = None
            while healthz is None:
                if proc.poll() is not None:
                    raise RuntimeError(f"surfbridge serve exited with {proc.returncode}")
                try:
                    if client.get(f"{base}/healthz").status_code == 200:
                        healthz = time.monotonic() - t0
                except httpx.TransportError:
                    time.sleep(0.02)

            def early() -> None:
                sent = time.monotonic()
                with httpx.Client(timeout=600.0) as c:
                    answer = c.post(f"{base}/v1/convert", json=_convert_body())
                first["status"] = answer.status_code
                first["seconds"] = time.monotonic() - sent
                first["done_at"] = time.monotonic() - t0

            thread = threading.Thread(target=early)
            thread.start()
            readyz = None
            while readyz is None:
                if client.get(f"{base}/readyz").status_code == 200:
                    readyz = time.monotonic() - t0
                else:
                    time.sleep(0.05)
            thread.join()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:  # pragma: no cover
            proc.kill()
    return {
        "cache": label,
        "workers": workers,
        "healthz_s": round(healthz, 2),
        "readyz_s": round(readyz, 2),
        "first_request_s": round(float(first["seconds"]), 2),
        "first_request_done_s": round(float(first["done_at"]), 2),
        "first_request_status": int(first["status"]),
    }


def run(quick: bool = False, runs: int = 1, warm: bool = True, workers: int = 2) -> list[dict[str, Any]]:
    """``runs`` fresh starts (each with an empty cache), and one warm restart after the last when ``warm``."""
    rows = []
    for _ in range(runs):
        cache = Path(tempfile.mkdtemp(prefix="surfbridge-coldstart-"))
        try:
            rows.append(one_start(cache, workers, "fresh"))
            if warm:
                rows.append(one_start(cache, workers, "filled"))
        finally:
            shutil.rmtree(cache, ignore_errors=True)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=1)
    parser.add_argument("--warm", action="store_true", help="also restart once with the filled cache")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    for row in run(runs=args.runs, warm=args.warm, workers=args.workers):
        print(json.dumps(row), flush=True)


if __name__ == "__main__":
    main()
