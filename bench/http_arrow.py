"""The HTTP edge against the kernel, loopback, on the 20 x 20 bicubic rational reference (one run, ratios).

Starts a real ``surfbridge serve`` (one general worker process, no cheap lane, so the worker measured is the
one that ran the job) on 127.0.0.1 and measures, each a median of ``--repeat`` runs after a warm-up:

- a 1000 x 1000 grid with first derivatives and normals: the library in this process
  (``evaluate_grid``) vs the same over HTTP answered in Arrow (request sent, whole answer read, decoded by
  pyarrow into numpy views);
- JSON per point: a 577 x 577 grid of points (params included, as the old ~12 us a point was measured);
- 10^6 scattered params uploaded in Arrow, evaluated with first derivatives and normals, answered in Arrow,
  vs ``evaluate`` in this process;
- peak resident memory (VmHWM, reset through ``/proc/<pid>/clear_refs`` before the request) of the server
  and of the worker for the 10^6-point grid answer in Arrow, against the answer's size, with the resident
  memory before the request.

Every answer is checked equal to the library's arrays before it is timed.

``--stages`` also breaks the 1000 x 1000 Arrow grid and the 577 x 577 JSON grid down (medians): the worker's
stages run in this process with the worker's code (body validated, job run, answer encoded into its file),
and over HTTP the time to the answer's first byte and the time to read its body, by three clients:
http.client (the bench's), a raw socket reading into a reused buffer, and ``curl -o /dev/null``. The grid's
rows always include its times by the raw socket and by curl (the answer read, not decoded), against the
same library time.

Usage: ``.venv/bin/python bench/http_arrow.py [--repeat 5] [--port 8797] [--stages]``
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import shutil
import socket
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from bench.reference import reference_surface  # noqa: E402

ARROW = "application/vnd.apache.arrow.stream"
OLD_JSON_US_PER_POINT = 12.0


def _times(fn: Callable[[], Any], repeat: int) -> list[float]:
    fn()
    out = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def _post(port: int, body: bytes, headers: dict[str, str]) -> tuple[int, bytes]:
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
    try:
        conn.request("POST", "/v1/evaluate", body=body, headers=headers)
        r = conn.getresponse()
        return r.status, r.read()
    finally:
        conn.close()


def _vectors(table: pa.Table, name: str) -> np.ndarray:
    return np.asarray(table.column(name).combine_chunks().flatten().to_numpy()).reshape(-1, 3)


def _status(pid: int, key: str) -> float:
    """``key`` of /proc/<pid>/status in MiB."""
    with open(f"/proc/{pid}/status", encoding="ascii") as fh:
        for line in fh:
            if line.startswith(key + ":"):
                return int(line.split()[1]) / 1024
    raise KeyError(key)


def _reset_peak(pid: int) -> None:
    with open(f"/proc/{pid}/clear_refs", "w", encoding="ascii") as fh:
        fh.write("5")


def _workers(server: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat", encoding="ascii") as fh:
                ppid = int(fh.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{entry}/cmdline", "rb") as fh:
                cmd = fh.read()
        except (OSError, ValueError, IndexError):
            continue
        if ppid == server and b"spawn_main" in cmd:
            out.append(int(entry))
    return out


def _stream(uv: np.ndarray, request: dict[str, Any]) -> bytes:
    col = pa.FixedSizeListArray.from_arrays(pa.array(uv.reshape(-1)), 2)
    schema = pa.schema([pa.field("params", col.type)], metadata={"surfbridge.request": json.dumps(request)})
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, schema) as w:
        w.write_batch(pa.record_batch([col], schema=schema))
    return bytes(sink.getvalue().to_pybytes())


def _client_times(port: int, body: bytes, headers: dict[str, str], repeat: int) -> dict[str, dict[str, Any]]:
    """Median (total, first byte, body) in ms of one request by http.client, a raw socket and curl."""
    head = "".join(f"{k}: {v}\r\n" for k, v in headers.items())
    request = (
        f"POST /v1/evaluate HTTP/1.1\r\nHost: 127.0.0.1\r\n{head}Content-Length: {len(body)}\r\n"
        "Connection: close\r\n\r\n"
    ).encode() + body
    buf = bytearray(256 << 20)

    def http_client() -> tuple[float, float]:
        t0 = time.perf_counter()
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
        conn.request("POST", "/v1/evaluate", body=body, headers=headers)
        r = conn.getresponse()
        t1 = time.perf_counter()
        r.read()
        conn.close()
        return t1 - t0, time.perf_counter() - t0

    def raw() -> tuple[float, float]:
        t0 = time.perf_counter()
        view, n, first = memoryview(buf), 0, 0.0
        with socket.create_connection(("127.0.0.1", port), timeout=120) as sock:
            sock.sendall(request)
            while k := sock.recv_into(view[n:], 4 << 20):
                first = first or time.perf_counter()
                n += k
        return first - t0, time.perf_counter() - t0

    def curl() -> tuple[float, float]:
        path = Path("/tmp") / f"surfbridge-bench-body-{os.getpid()}"
        path.write_bytes(body)
        try:
            cmd = ["curl", "-s", "-o", "/dev/null", "-w", "%{time_starttransfer} %{time_total}", "--data-binary"]
            cmd += [f"@{path}", *[x for k, v in headers.items() for x in ("-H", f"{k}: {v}")]]
            out = subprocess.run([*cmd, f"http://127.0.0.1:{port}/v1/evaluate"], capture_output=True, text=True)
            first, total = map(float, out.stdout.split())
        finally:
            path.unlink()
        return first, total

    clients: dict[str, Callable[[], tuple[float, float]]] = {"http.client": http_client, "raw socket": raw}
    if shutil.which("curl"):
        clients["curl"] = curl
    out: dict[str, dict[str, Any]] = {}
    for name, fn in clients.items():
        fn()
        runs = [fn() for _ in range(repeat)]
        first = statistics.median(r[0] for r in runs)
        total = statistics.median(r[1] for r in runs)
        out[name] = {
            "total_ms": total * 1e3,
            "first_byte_ms": first * 1e3,
            "body_ms": (total - first) * 1e3,
            "totals_s": [r[1] for r in runs],
        }
    return out


def _worker_stages(body: bytes, arrow: bool, repeat: int) -> dict[str, float]:
    """Median ms of the worker's stages for one evaluate body, in this process with the worker's code."""
    from surfbridge.service import jobs
    from surfbridge.service.arrow import AnswerFile, Edge
    from surfbridge.service.routes.evaluation import EVALUATE_COLUMNS
    from surfbridge.service.schemas import EvaluateRequest
    from surfbridge.service.settings import Settings

    settings = Settings()
    req = EvaluateRequest.model_validate_json(body)
    kw = {
        "surface": req.surface,
        "settings": settings,
        "params": None,
        "grid": req.grid.model_dump() if req.grid else None,
        "derivatives": req.derivatives,
        "normals": req.normals,
        "arrow": arrow,
    }
    out = jobs._evaluate(kw)
    if arrow:
        out.pop("params", None)

    def encode() -> None:
        ref = Edge(arrow=arrow, files=True).answer(out, EVALUATE_COLUMNS).body
        if isinstance(ref, AnswerFile):
            os.unlink(ref.path)

    return {
        "validate_ms": statistics.median(_times(lambda: EvaluateRequest.model_validate_json(body), repeat)) * 1e3,
        "job_ms": statistics.median(_times(lambda: jobs._evaluate(kw), repeat)) * 1e3,
        "encode_into_file_ms": statistics.median(_times(encode, repeat)) * 1e3,
    }


def _serve(port: int) -> subprocess.Popen[bytes]:
    env = {**os.environ, "SURFBRIDGE_WORKERS": "1", "SURFBRIDGE_CHEAP_WORKERS": "0"}
    exe = Path(sys.executable).with_name("surfbridge")
    proc = subprocess.Popen(
        [str(exe), "serve", "--host", "127.0.0.1", "--port", str(port), "--log-level", "warning"], env=env
    )
    for _ in range(600):
        try:
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=1)
            conn.request("GET", "/readyz")
            if conn.getresponse().status == 200:
                return proc
        except OSError:
            pass
        time.sleep(0.2)
    proc.kill()
    raise RuntimeError("the server did not become ready")


def _row(name: str, times: list[float], ref: float | None = None, **extra: Any) -> dict[str, Any]:
    med = statistics.median(times)
    return {
        "workload": name,
        "median_s": med,
        "min_s": min(times),
        "max_s": max(times),
        "ratio": med / ref if ref else None,
        **extra,
    }


def run(repeat: int = 5, port: int = 8797, stages: bool = False) -> dict[str, Any]:
    s = reference_surface()
    spec = s.to_spec()
    (u0, u1), (v0, v1) = s.domain()
    us, vs = np.linspace(u0, u1, 1000), np.linspace(v0, v1, 1000)
    rng = np.random.default_rng(16)
    uv = np.stack([rng.uniform(u0, u1, 10**6), rng.uniform(v0, v1, 10**6)], axis=1)
    proc = _serve(port)
    rows: list[dict[str, Any]] = []
    grid_body = json.dumps({"surface": spec, "grid": {"nu": 1000, "nv": 1000}, "derivatives": 1, "normals": True})
    arrow_headers = {"Content-Type": "application/json", "Accept": ARROW}
    try:
        # 0. peak memory of server and worker for the 10^6-point grid answer, first (fresh processes, after one
        # small request of the same route)
        small = json.dumps({"surface": spec, "grid": {"nu": 10, "nv": 10}, "derivatives": 1, "normals": True})
        assert _post(port, small.encode(), arrow_headers)[0] == 200
        server = proc.pid
        (worker,) = _workers(server)
        before = {"server": _status(server, "VmRSS"), "worker": _status(worker, "VmRSS")}
        _reset_peak(server)
        _reset_peak(worker)
        status, data = _post(port, grid_body.encode(), arrow_headers)
        assert status == 200
        peak = {"server": _status(server, "VmHWM"), "worker": _status(worker, "VmHWM")}
        memory = {
            "answer_mib": len(data) / 2**20,
            "rss_before_mib": before,
            "peak_mib": peak,
            "peak_over_before_mib": {k: peak[k] - before[k] for k in peak},
        }
        del data
        # 1. the 10^6 grid, first derivatives and normals: in process vs HTTP in Arrow
        lib = _times(lambda: s.evaluate_grid(us, vs, 1, True), repeat)
        want = {k: a.reshape(-1, 3) for k, a in s.evaluate_grid(us, vs, 1, True).items()}
        status, data = _post(port, grid_body.encode(), arrow_headers)
        assert status == 200, data[:300]
        table = pa.ipc.open_stream(data).read_all()
        for name in ("points", "du", "dv", "normals"):
            assert np.array_equal(_vectors(table, name), want[name]), name

        def grid_arrow() -> None:
            st, raw = _post(port, grid_body.encode(), arrow_headers)
            assert st == 200
            t = pa.ipc.open_stream(raw).read_all()
            _vectors(t, "normals")

        rows.append(_row("1000x1000 grid, d1 + normals: library in process", lib))
        rows.append(
            _row("1000x1000 grid, d1 + normals: HTTP, Arrow answer", _times(grid_arrow, repeat), statistics.median(lib))
        )
        # the same request by the raw-socket reader and by curl (no decoding): what the client itself costs
        grid_clients = _client_times(port, grid_body.encode(), arrow_headers, repeat)
        for client in ("raw socket", "curl"):
            if client in grid_clients:
                rows.append(
                    _row(
                        f"1000x1000 grid, d1 + normals: HTTP, Arrow answer read by {client}",
                        grid_clients[client]["totals_s"],
                        statistics.median(lib),
                    )
                )
        # 2. JSON per point, 577 x 577 points (params included)
        json_body = json.dumps({"surface": spec, "grid": {"nu": 577, "nv": 577}}).encode()
        status, data = _post(port, json_body, {"Content-Type": "application/json"})
        assert status == 200, data[:300]
        got = json.loads(data)
        ju, jv = np.linspace(u0, u1, 577), np.linspace(v0, v1, 577)
        assert np.array_equal(np.array(got["points"]), s.evaluate_grid(ju, jv, 0, False)["points"].reshape(-1, 3))
        json_mb = len(data) / 1e6
        jt = _times(lambda: _post(port, json_body, {"Content-Type": "application/json"}), repeat)
        per_point = statistics.median(jt) / 577**2 * 1e6
        rows.append(
            _row(
                "577x577 grid, JSON answer (points + params)",
                jt,
                None,
                us_per_point=per_point,
                speedup_vs_old=OLD_JSON_US_PER_POINT / per_point,
                answer_mb=json_mb,
            )
        )
        # 3. 10^6 scattered params uploaded in Arrow, d1 + normals, answered in Arrow
        lib_s = _times(lambda: s.evaluate(uv[:, 0], uv[:, 1], 1, True), repeat)
        swant = s.evaluate(uv[:, 0], uv[:, 1], 1, True)
        upload = _stream(uv, {"surface": spec, "derivatives": 1, "normals": True})
        up_headers = {"Content-Type": ARROW, "Accept": ARROW}
        status, data = _post(port, upload, up_headers)
        assert status == 200, data[:300]
        table = pa.ipc.open_stream(data).read_all()
        for name in ("points", "du", "dv", "normals"):
            assert np.array_equal(_vectors(table, name), swant[name]), name

        def scattered() -> None:
            st, raw = _post(port, upload, up_headers)
            assert st == 200
            _vectors(pa.ipc.open_stream(raw).read_all(), "normals")

        rows.append(_row("10^6 scattered params, d1 + normals: library in process", lib_s))
        rows.append(
            _row(
                "10^6 scattered params, d1 + normals: HTTP, Arrow upload and answer",
                _times(scattered, repeat),
                statistics.median(lib_s),
                upload_mb=len(upload) / 1e6,
            )
        )
        breakdown: dict[str, Any] = {}
        if stages:
            json_headers = {"Content-Type": "application/json"}
            breakdown["grid_arrow"] = {
                "library_ms": statistics.median(lib) * 1e3,
                "worker": _worker_stages(grid_body.encode(), True, repeat),
                "clients": grid_clients,
            }
            breakdown["json_577"] = {
                "worker": _worker_stages(json_body, False, repeat),
                "clients": _client_times(port, json_body, json_headers, repeat),
            }
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    return {"rows": rows, "memory": memory, "stages": breakdown}


def rows(quick: bool = False) -> list[dict[str, Any]]:
    """``run``'s rows and the peak memory as rows, for ``bench/run_all.py`` (``quick``: one repeat)."""
    out = run(1 if quick else 5)
    m = out["memory"]
    mem = [
        {
            "workload": f"peak memory, {who}, 10^6-point grid answer in Arrow ({m['answer_mib']:.1f} MiB)",
            "rss_before_mib": m["rss_before_mib"][who],
            "peak_mib": m["peak_mib"][who],
            "peak_over_before_per_answer": m["peak_over_before_mib"][who] / m["answer_mib"],
        }
        for who in ("server", "worker")
    ]
    return [*out["rows"], *mem]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--port", type=int, default=8797)
    ap.add_argument("--stages", action="store_true", help="also the stage-by-stage breakdown")
    a = ap.parse_args()
    out = run(a.repeat, a.port, a.stages)
    print(f"{'workload':<70}{'median':>11}{'min':>11}{'max':>11}{'ratio':>9}")
    for r in out["rows"]:
        ratio = f"{r['ratio']:.2f}x" if r["ratio"] else ""
        print(
            f"{r['workload']:<70}{r['median_s'] * 1e3:>8.0f} ms{r['min_s'] * 1e3:>8.0f} ms"
            f"{r['max_s'] * 1e3:>8.0f} ms{ratio:>9}"
        )
        if "us_per_point" in r:
            print(
                f"    {r['us_per_point']:.2f} us a point ({r['answer_mb']:.1f} MB), "
                f"{r['speedup_vs_old']:.1f}x faster than the old {OLD_JSON_US_PER_POINT:g} us"
            )
    m = out["memory"]
    print(f"answer of the 10^6-point grid: {m['answer_mib']:.1f} MiB")
    for who in ("server", "worker"):
        print(
            f"  {who}: RSS before {m['rss_before_mib'][who]:.0f} MiB, peak {m['peak_mib'][who]:.0f} MiB "
            f"(+{m['peak_over_before_mib'][who]:.0f} MiB = {m['peak_over_before_mib'][who] / m['answer_mib']:.2f}x "
            f"the answer; peak / answer {m['peak_mib'][who] / m['answer_mib']:.2f}x)"
        )
    for case, parts in out["stages"].items():
        w = parts["worker"]
        print(
            f"{case}: worker validate {w['validate_ms']:.1f} ms, job {w['job_ms']:.0f} ms, "
            f"encode into the answer file {w['encode_into_file_ms']:.0f} ms"
        )
        for client, t in parts["clients"].items():
            print(
                f"    {client:<12} total {t['total_ms']:.0f} ms = first byte {t['first_byte_ms']:.0f} ms "
                f"+ body {t['body_ms']:.0f} ms"
            )
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
