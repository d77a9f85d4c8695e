"""HTTP load on the live service (loopback only): throughput and p50/p99 latency per workload and concurrency,
and a soak mode for the memory check.

    .venv/bin/python bench/load.py [--url http://127.0.0.1:PORT] [--requests 200] [--seconds 30]
                                   [--concurrency 1,8,32] [--workloads evaluate,convert,export-step]
                                   [--workers 2] [--soak [--soak-requests 10000]] [--quick]

Without ``--url`` the script starts ``surfbridge serve`` itself on a free loopback port with the real
worker pool (``--workers``) and stops it at the end. Workloads (the performance issue's reference
surface, a bicubic rational NURBS with 20 x 20 poles): ``evaluate`` (1,000 scattered parameters),
``convert``, ``export-step`` (the default export, with its cross-check). Each (workload, concurrency)
sends ``--requests`` requests or runs ``--seconds``, whichever ends first, from asyncio + httpx clients
(one connection per concurrent client, connected before the clock starts). Every answer must be 200: errors
are counted and reported.

``--soak`` sends ``--soak-requests`` mixed requests (the three workloads, STL export, cross-check, STEP
import, and requests answered 422) at concurrency 8, samples the resident memory of the server process
and its workers (from /proc) after the first 1,000 and at the end, and reports the ratio (target <= 1.2).

``run(quick)`` returns the rows for a bench runner: workload, concurrency, requests, errors, seconds,
throughput_rps, p50_ms, p99_ms.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import httpx
import numpy as np
from reference import reference_surface  # bench/ is on the path

ROOT = Path(__file__).resolve().parents[1]
LOOPBACK = ("127.0.0.1", "localhost", "::1")


@dataclass(frozen=True)
class Request:
    """One request of a workload: method, path, JSON body or raw content, expected status."""

    path: str
    json: Any = None
    content: bytes | None = None
    expect: int = 200


def workloads(step_bytes: bytes | None = None) -> dict[str, list[Request]]:
    """The named workloads (each a cycle of requests); ``mixed`` is the soak's."""
    surface = reference_surface().to_spec()
    uv = np.random.default_rng(1).uniform(size=(1000, 2)).tolist()
    evaluate = Request("/v1/evaluate", {"surface": surface, "params": uv})
    convert = Request("/v1/convert", {"surface": surface})
    export = Request("/v1/export/step", {"surface": surface})
    mixed = [
        evaluate,
        convert,
        export,
        Request("/v1/export/stl", {"surface": surface, "crosscheck": False}),
        Request("/v1/crosscheck", {"surface": surface, "samples": 11, "operations": False}),
        Request("/v1/evaluate", {"surface": surface, "params": [[2.0, 0.5]]}, expect=422),
        Request("/v1/export/step", {"surface": {**surface, "u_degree": 26}}, expect=422),
        Request("/v1/evaluate", {"surface": surface, "grid": {"nu": 50, "nv": 50}, "derivatives": 2}),
    ]
    if step_bytes is not None:
        mixed.append(Request("/v1/import", content=step_bytes))
        mixed.append(Request("/v1/import", content=step_bytes[: len(step_bytes) // 2], expect=422))
    return {"evaluate": [evaluate], "convert": [convert], "export-step": [export], "mixed": mixed}


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def _wait_healthy(url: str, proc: subprocess.Popen[bytes] | None, timeout: float = 120.0) -> None:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"the server exited with code {proc.returncode}")
        try:
            if httpx.get(f"{url}/healthz", timeout=1.0).status_code == 200:
                return
        except httpx.HTTPError:
            pass
        time.sleep(0.25)
    raise RuntimeError(f"{url} did not become healthy within {timeout:g} s")


@contextmanager
def served(url: str | None, workers: int = 2, env: dict[str, str] | None = None) -> Iterator[tuple[str, int | None]]:
    """(url, server pid): the given loopback URL, or a ``surfbridge serve`` started for the run."""
    if url is not None:
        host = urlparse(url).hostname or ""
        if host not in LOOPBACK:
            raise SystemExit(f"bench/load.py targets loopback only, not {host!r}")
        _wait_healthy(url, None, 10.0)
        yield url.rstrip("/"), None
        return
    port = _free_port()
    cmd = [
        sys.executable,
        "-c",
        "from surfbridge.service.cli import main; raise SystemExit(main())",
        "serve",
        "--host",
        "127.0.0.1",
        "--port",
        str(port),
        "--log-level",
        "warning",
    ]
    full_env = {**os.environ, "SURFBRIDGE_WORKERS": str(workers), **(env or {})}
    proc = subprocess.Popen(cmd, cwd=ROOT, env=full_env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        base = f"http://127.0.0.1:{port}"
        _wait_healthy(base, proc)
        yield base, proc.pid
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def _children(pid: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[1]) == pid:
            out.append(int(entry))
    return out


def rss_mb(pid: int) -> float:
    """Resident memory of a process and its descendants (the server and its workers), MiB."""
    total = 0.0
    todo = [pid]
    while todo:
        p = todo.pop()
        try:
            with open(f"/proc/{p}/statm", encoding="ascii") as fh:
                total += int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
        except OSError:
            continue
        todo.extend(_children(p))
    return total


async def _drive(
    base: str, cycle: list[Request], concurrency: int, count: int, seconds: float, on_progress: Any = None
) -> dict[str, Any]:
    """Send ``count`` requests (cycling through ``cycle``) from ``concurrency`` clients, at most ``seconds``."""
    bodies = [(r.path, json.dumps(r.json).encode() if r.json is not None else r.content, r.expect) for r in cycle]
    latencies: list[float] = []
    errors: list[str] = []
    next_index = 0

    limits = httpx.Limits(max_connections=1, max_keepalive_connections=1)
    # every client and its connection exist before the clock starts: an httpx client costs 30-150 ms of CPU
    # to create (its SSL context), which at concurrency 32 would be seconds of the benchmark's own work
    clients = [httpx.AsyncClient(base_url=base, timeout=120.0, limits=limits) for _ in range(concurrency)]
    await asyncio.gather(*(c.get("/healthz") for c in clients))
    end = time.monotonic() + seconds

    async def client(c: httpx.AsyncClient) -> None:
        nonlocal next_index
        try:
            while next_index < count and time.monotonic() < end:
                i = next_index
                next_index += 1
                path, body, expect = bodies[i % len(bodies)]
                ctype = "application/json" if cycle[i % len(cycle)].json is not None else "application/octet-stream"
                t0 = time.perf_counter()
                try:
                    r = await c.post(path, content=body, headers={"content-type": ctype})
                    status = r.status_code
                except httpx.HTTPError as exc:
                    status = -1
                    errors.append(f"{path}: {type(exc).__name__}")
                latencies.append(time.perf_counter() - t0)
                if status != expect and status != -1:
                    errors.append(f"{path}: {status} (expected {expect})")
                if on_progress is not None:
                    await on_progress(len(latencies))
        finally:
            await c.aclose()

    t0 = time.perf_counter()
    await asyncio.gather(*(client(c) for c in clients))
    wall = time.perf_counter() - t0
    lat = np.array(latencies) * 1e3
    return {
        "requests": len(latencies),
        "errors": len(errors),
        "error_samples": sorted(set(errors))[:5],
        "seconds": round(wall, 3),
        "throughput_rps": round(len(latencies) / wall, 2) if wall > 0 else 0.0,
        "p50_ms": round(float(np.percentile(lat, 50)), 2) if lat.size else None,
        "p99_ms": round(float(np.percentile(lat, 99)), 2) if lat.size else None,
    }


def load(base: str, names: list[str], concurrencies: list[int], count: int, seconds: float) -> list[dict[str, Any]]:
    """One row per (workload, concurrency); a short warm-up of each workload first (not counted)."""
    table = workloads()
    rows = []
    for name in names:
        asyncio.run(_drive(base, table[name], 2, 10, 30.0))  # warm-up: both workers, lazy imports
        for conc in concurrencies:
            row = asyncio.run(_drive(base, table[name], conc, count, seconds))
            rows.append({"workload": name, "concurrency": conc, **row})
    return rows


def soak(
    base: str, pid: int | None, count: int = 10_000, concurrency: int = 8, seconds: float = 3600.0
) -> dict[str, Any]:
    """Mixed requests; the service's RSS (server + workers) after the first 1,000 and at the end."""
    step = httpx.post(
        f"{base}/v1/export/step", json={"surface": reference_surface().to_spec(), "crosscheck": False}
    ).content
    cycle = workloads(step)["mixed"]
    samples: dict[str, float] = {}
    first = min(1000, count)

    async def progress(done: int) -> None:
        if pid is not None and done == first and "after_first" not in samples:
            samples["after_first"] = rss_mb(pid)

    row = asyncio.run(_drive(base, cycle, concurrency, count, seconds, progress))
    if pid is not None:
        samples["end"] = rss_mb(pid)
    ratio = samples["end"] / samples["after_first"] if "end" in samples and "after_first" in samples else None
    return {
        "workload": "soak (mixed)",
        "concurrency": concurrency,
        **row,
        "rss_after_first_mb": round(samples.get("after_first", float("nan")), 1),
        "rss_end_mb": round(samples.get("end", float("nan")), 1),
        "rss_ratio": round(ratio, 3) if ratio is not None else None,
        "first": first,
    }


def markdown(rows: list[dict[str, Any]]) -> str:
    """The rows as a markdown table."""
    head = "| workload | concurrency | requests | errors | seconds | req/s | p50 ms | p99 ms |"
    lines = [head, "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(
            f"| {r['workload']} | {r['concurrency']} | {r['requests']} | {r['errors']} | {r['seconds']} | "
            f"{r['throughput_rps']} | {r['p50_ms']} | {r['p99_ms']} |"
        )
    for r in rows:
        if r.get("rss_ratio") is not None:
            lines.append(
                f"\nsoak: RSS (server + workers) {r['rss_after_first_mb']} MiB after {r['first']} requests, "
                f"{r['rss_end_mb']} MiB after {r['requests']}: ratio {r['rss_ratio']} (target <= 1.2)"
            )
        if r.get("error_samples"):
            lines.append(f"\n{r['workload']} @ {r['concurrency']}: errors {r['error_samples']}")
    return "\n".join(lines)


def run(quick: bool = False) -> list[dict[str, Any]]:
    """Rows for a bench runner: the three workloads at concurrency 1, 8 and 32 on a service started here."""
    count, seconds = (40, 15.0) if quick else (300, 60.0)
    with served(None) as (base, _):
        return load(base, ["evaluate", "convert", "export-step"], [1, 8, 32], count, seconds)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--url", help="a running service on loopback (default: start one)")
    ap.add_argument("--requests", type=int, default=300, help="requests per (workload, concurrency)")
    ap.add_argument("--seconds", type=float, default=60.0, help="time limit per (workload, concurrency)")
    ap.add_argument("--concurrency", default="1,8,32")
    ap.add_argument("--workloads", default="evaluate,convert,export-step")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--soak", action="store_true", help="the mixed soak with the memory figures")
    ap.add_argument("--soak-requests", type=int, default=10_000)
    ap.add_argument("--quick", action="store_true", help="40 requests per cell, 15 s limit")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = ap.parse_args(argv)
    if args.quick:
        args.requests, args.seconds = 40, 15.0
    with served(args.url, args.workers) as (base, pid):
        if args.soak:
            rows = [soak(base, pid, args.soak_requests)]
        else:
            conc = [int(c) for c in args.concurrency.split(",")]
            rows = load(base, args.workloads.split(","), conc, args.requests, args.seconds)
    print(json.dumps(rows, indent=1) if args.json else markdown(rows))
    return 0 if all(r["errors"] == 0 for r in rows) else 1


if __name__ == "__main__":
    raise SystemExit(main())
