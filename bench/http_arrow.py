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

Usage: ``.venv/bin/python bench/http_arrow.py [--repeat 5] [--port 8797]``
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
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


def run(repeat: int = 5, port: int = 8797) -> dict[str, Any]:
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
    finally:
        proc.terminate()
        proc.wait(timeout=30)
    return {"rows": rows, "memory": memory}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--port", type=int, default=8797)
    a = ap.parse_args()
    out = run(a.repeat, a.port)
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
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main()
