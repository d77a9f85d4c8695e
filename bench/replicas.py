"""3 replicas of ``surfbridge serve`` behind HAProxy, a steady client load, one replica killed (SIGKILL) mid-load.

    .ci/haproxy-deps.sh && .venv/bin/python bench/replicas.py [--requests 600] [--threads 8] [--kill-at 0.33]

(``bench/replicas.sh`` runs the same.) The replicas (``--workers`` geometry workers each, no cheap lane) and
haproxy with ``examples/replicas/haproxy.cfg`` are started on free loopback ports; once HAProxy sees all three
ready (its health checks on ``/readyz``), ``--threads`` clients send ``--requests`` ``/v1/evaluate`` requests in
all (the built-in examples in turn, a 6 x 5 grid each), and when ``--kill-at`` of them are answered one replica
is killed with SIGKILL. Every answer is compared with the library's evaluation of the same surface. Reports:
requests, failed (a status other than 200, or a transport error), wrong (an answer unequal to the library's),
throughput, p50/p99 latency before and after the kill, and the worst latency around it.

``Replicas`` is also the test's harness (``tests/test_replicas.py``).
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "examples" / "replicas" / "haproxy.cfg"
SURFBRIDGE = Path(sys.executable).parent / "surfbridge"
#: examples whose evaluation the load cycles through.
EXAMPLES = ("nurbs_wave", "torus_7", "hemisphere", "coons_bicubic_tv72", "revolution_vase_seven_point", "sphere_octant")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@dataclass
class Replicas:
    """The running replicas and haproxy: ``base`` is HAProxy's address, ``procs`` the replicas by port."""

    base: str
    procs: dict[int, subprocess.Popen[bytes]]
    haproxy: subprocess.Popen[bytes]
    logs: Path
    ports: list[int] = field(default_factory=list)

    def kill(self, index: int) -> int:
        """SIGKILL replica ``index`` (its server process; its workers die with it); returns its pid."""
        proc = self.procs[self.ports[index]]
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        return proc.pid


def _wait(url: str, seconds: float, procs: list[subprocess.Popen[bytes]]) -> None:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        for p in procs:
            if p.poll() is not None:
                raise RuntimeError(f"a process exited early ({p.args!r}: {p.returncode})")
        try:
            if httpx.get(url, timeout=5).status_code == 200:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.2)
    raise TimeoutError(f"{url} never answered 200 within {seconds:g} s")


def _backends_up(stats: str) -> int:
    return sum(1 for line in stats.splitlines() if line.startswith("replicas,r") and ",UP," in line)


@contextmanager
def replicas(logs: Path, workers: int = 1, ready_seconds: float = 600.0) -> Iterator[Replicas]:
    """Start 3 replicas and haproxy; stop them all at the end (never anything else)."""
    haproxy = shutil.which("haproxy")
    if haproxy is None:
        raise FileNotFoundError("haproxy is not installed (.ci/haproxy-deps.sh)")
    logs.mkdir(parents=True, exist_ok=True)
    ports = [free_port() for _ in range(3)]
    front, stats_port = free_port(), free_port()
    env = dict(os.environ, SURFBRIDGE_WORKERS=str(workers), SURFBRIDGE_CHEAP_WORKERS="0")
    procs: dict[int, subprocess.Popen[bytes]] = {}
    lb: subprocess.Popen[bytes] | None = None
    try:
        for port in ports:
            with (logs / f"replica-{port}.log").open("wb") as sink:
                procs[port] = subprocess.Popen(
                    [str(SURFBRIDGE), "serve", "--port", str(port), "--log-level", "warning"],
                    env=env,
                    stdout=sink,
                    stderr=sink,
                )
        for port in ports:
            _wait(f"http://127.0.0.1:{port}/readyz", ready_seconds, list(procs.values()))
        cfg = logs / "haproxy.cfg"
        cfg.write_text(
            CONFIG.read_text()
            + f"\nlisten stats\n    bind 127.0.0.1:{stats_port}\n    stats enable\n    stats uri /stats\n"
        )
        lb_env = dict(os.environ, SB_FRONT_PORT=str(front), **{f"SB_PORT_{i + 1}": str(p) for i, p in enumerate(ports)})
        with (logs / "haproxy.log").open("wb") as sink:
            lb = subprocess.Popen([haproxy, "-db", "-f", str(cfg)], env=lb_env, stdout=sink, stderr=sink)
        end = time.monotonic() + 60
        while True:
            if lb.poll() is not None:
                raise RuntimeError(f"haproxy exited: {(logs / 'haproxy.log').read_text()[-2000:]}")
            try:
                stats = httpx.get(f"http://127.0.0.1:{stats_port}/stats;csv", timeout=5).text
                if _backends_up(stats) == 3:
                    break
            except httpx.TransportError:
                pass
            if time.monotonic() > end:
                raise TimeoutError("haproxy never saw the 3 replicas ready")
            time.sleep(0.2)
        yield Replicas(f"http://127.0.0.1:{front}", procs, lb, logs, ports)
    finally:
        if lb is not None:
            lb.terminate()
            lb.wait(timeout=30)
        for p in procs.values():
            if p.poll() is None:
                p.terminate()
        for p in procs.values():
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:  # pragma: no cover
                p.kill()
                p.wait()


def expected_points() -> dict[str, tuple[dict[str, Any], np.ndarray]]:
    """Each load example's surface JSON and its library evaluation on the 6 x 5 grid the load asks for."""
    from surfbridge import build
    from surfbridge.converters.examples import example

    out = {}
    for name in EXAMPLES:
        spec = example(name)
        u, v = np.meshgrid(np.linspace(0, 1, 6), np.linspace(0, 1, 5), indexing="ij")
        out[name] = (spec, np.asarray(build(spec).evaluate(u.ravel(), v.ravel())["points"]))
    return out


@dataclass
class LoadResult:
    requests: int = 0
    failed: list[str] = field(default_factory=list)
    wrong: list[str] = field(default_factory=list)
    latencies: list[tuple[float, float]] = field(default_factory=list)  # (sent at, seconds)
    killed_at: float | None = None
    seconds: float = 0.0


def load(base: str, requests: int, threads: int, on_progress: Any = None) -> LoadResult:
    """``requests`` evaluations through ``base`` from ``threads`` clients; ``on_progress(done)`` after each."""
    want = expected_points()
    names = list(want)
    out = LoadResult()
    lock = threading.Lock()
    counter = iter(range(requests))
    t0 = time.monotonic()

    def client() -> None:
        with httpx.Client(timeout=120) as c:
            while True:
                with lock:
                    k = next(counter, None)
                if k is None:
                    return
                name = names[k % len(names)]
                spec, points = want[name]
                sent = time.monotonic()
                try:
                    answer = c.post(f"{base}/v1/evaluate", json={"surface": spec, "grid": {"nu": 6, "nv": 5}})
                except httpx.HTTPError as exc:
                    with lock:
                        out.failed.append(f"{k} {name}: {type(exc).__name__}: {exc}")
                    continue
                took = time.monotonic() - sent
                with lock:
                    out.requests += 1
                    out.latencies.append((sent - t0, took))
                    if answer.status_code != 200:
                        out.failed.append(f"{k} {name}: {answer.status_code} {answer.text[:200]}")
                    elif not np.allclose(np.asarray(answer.json()["points"]), points, rtol=0, atol=1e-12):
                        out.wrong.append(f"{k} {name}")
                    done = out.requests
                if on_progress is not None:
                    on_progress(done)

    pool = [threading.Thread(target=client) for _ in range(threads)]
    for t in pool:
        t.start()
    for t in pool:
        t.join()
    out.seconds = time.monotonic() - t0
    return out


def run_once(requests: int, threads: int, kill_at: float, workers: int, logs: Path) -> dict[str, Any]:
    with replicas(logs, workers) as r:
        state: dict[str, Any] = {}
        t0 = time.monotonic()

        def progress(done: int) -> None:
            if done >= kill_at * requests and "killed" not in state:
                state["killed"] = time.monotonic() - t0
                state["pid"] = r.kill(0)

        res = load(r.base, requests, threads, progress)
    killed = float(state.get("killed", 0.0))
    before = [s for at, s in res.latencies if at < killed]
    after = [s for at, s in res.latencies if at >= killed]
    around = [s for at, s in res.latencies if killed - 1 <= at <= killed + 5]
    pct = lambda xs, q: round(1e3 * float(np.percentile(xs, q)), 1) if xs else None  # noqa: E731
    return {
        "requests": requests,
        "answered": res.requests,
        "failed": len(res.failed),
        "wrong": len(res.wrong),
        "killed_at_s": round(killed, 2),
        "seconds": round(res.seconds, 2),
        "throughput_rps": round(res.requests / res.seconds, 1),
        "p50_ms_before": pct(before, 50),
        "p99_ms_before": pct(before, 99),
        "p50_ms_after": pct(after, 50),
        "p99_ms_after": pct(after, 99),
        "worst_ms_around_kill": round(1e3 * max(around), 1) if around else None,
        "failures": res.failed[:5],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--requests", type=int, default=600)
    parser.add_argument("--threads", type=int, default=8)
    parser.add_argument("--kill-at", type=float, default=0.33)
    parser.add_argument("--workers", type=int, default=1)
    parser.add_argument("--logs", type=Path, default=None)
    args = parser.parse_args()
    logs = args.logs or Path(os.environ.get("TMPDIR", "/tmp")) / f"surfbridge-replicas-{os.getpid()}"
    print(json.dumps(run_once(args.requests, args.threads, args.kill_at, args.workers, logs)))


if __name__ == "__main__":
    main()
