"""The attacks of the reliability issue (F1-F9), each reproduced against a live ``surfbridge serve`` with a wall-clock
bound on the answer and on a concurrent ``/healthz`` (margins generous: the machine is shared, 2 cores)."""

from __future__ import annotations

import asyncio
import http.client
import json
import math
import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from surfbridge.converters import example
from surfbridge.converters.core import limits
from surfbridge.service.app import worker_memory_limit_mb
from surfbridge.service.pool import TEMP_PREFIX, WorkerCrashed, clean_stale_temp_dirs
from surfbridge.service.settings import Settings
from surfbridge.service.uploads import CrashMemory, run_upload

from .conftest import free_port

ROOT = Path(__file__).resolve().parents[1]
#: the bound a concurrent /healthz must keep (the issue's 0.5 s, with room for a noisy shared machine).
HEALTH_BOUND = 1.0


class Answer:
    """A response: status, headers (lower-case names), body, and ``json()``."""

    def __init__(self, status: int, headers: dict[str, str], content: bytes) -> None:
        self.status_code, self.headers, self.content = status, headers, content
        self.text = content.decode("utf-8", "replace")

    def json(self) -> Any:
        return json.loads(self.content)


class Client:
    """One keep-alive HTTP/1.1 connection to the service (the standard library's http.client)."""

    def __init__(self, base: str, timeout: float = 120) -> None:
        host, port = base.removeprefix("http://").split(":")
        self.conn = http.client.HTTPConnection(host, int(port), timeout=timeout)

    def request(self, method: str, path: str, body: bytes | None = None, json_body: Any = None) -> Answer:
        if json_body is not None:
            body = json.dumps(json_body).encode()
        headers = {"content-type": "application/json"} if body is not None else {}
        self.conn.request(method, path, body=body, headers=headers)
        r = self.conn.getresponse()
        return Answer(r.status, {k.lower(): v for k, v in r.getheaders()}, r.read())

    def close(self) -> None:
        self.conn.close()


def _get(base: str, path: str, timeout: float = 60) -> Answer:
    c = Client(base, timeout)
    try:
        return c.request("GET", path)
    finally:
        c.close()


def _post_json(base: str, path: str, body: Any, timeout: float = 120) -> Answer:
    c = Client(base, timeout)
    try:
        return c.request("POST", path, json_body=body)
    finally:
        c.close()


@pytest.fixture(scope="module")
def server() -> Iterator[tuple[str, subprocess.Popen[bytes]]]:
    """A live service: 2 general workers and a cheap one, a short header deadline and a small queue."""
    port = free_port()
    env = {
        **os.environ,
        "SURFBRIDGE_WORKERS": "2",
        "SURFBRIDGE_HEADER_TIMEOUT": "2",
        "SURFBRIDGE_MAX_QUEUE": "6",
    }
    cmd = [sys.executable, "-c", "from surfbridge.service.cli import main; raise SystemExit(main())", "serve"]
    proc = subprocess.Popen(
        [*cmd, "--host", "127.0.0.1", "--port", str(port), "--log-level", "warning"],
        cwd=ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    base = f"http://127.0.0.1:{port}"
    end = time.monotonic() + 180
    while time.monotonic() < end:
        try:
            if _get(base, "/healthz", 1).status_code == 200:
                # every worker ready: a cheap and a general job answered
                _post_json(base, "/v1/convert", {"surface": example("nurbs_wave")})
                _post_json(base, "/v1/export/step", {"surface": example("nurbs_wave")})
                break
        except OSError:
            time.sleep(0.5)
    try:
        yield base, proc
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class HealthProbe:
    """``/healthz`` every 50 ms in a thread while an attack runs; ``worst`` is the slowest answer, seconds."""

    def __init__(self, base: str) -> None:
        self.base = base
        self.worst = 0.0
        self.failures = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        c = Client(self.base, 30)
        while not self._stop.is_set():
            if True:  # one probe
                t0 = time.perf_counter()
                try:
                    ok = c.request("GET", "/healthz").status_code == 200
                except (OSError, http.client.HTTPException):
                    ok = False
                    c.close()
                    c = Client(self.base, 30)
                self.worst = max(self.worst, time.perf_counter() - t0)
                self.failures += not ok
                time.sleep(0.05)
        c.close()

    def __enter__(self) -> HealthProbe:
        self._thread.start()
        time.sleep(0.2)
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=40)


def _post(base: str, path: str, body: bytes, timeout: float = 120) -> tuple[Answer, float]:
    c = Client(base, timeout)
    t0 = time.perf_counter()
    try:
        r = c.request("POST", path, body=body)
    finally:
        c.close()
    return r, time.perf_counter() - t0


def _workers(pid: int) -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
                cmdline = Path(f"/proc/{entry}/cmdline").read_bytes()
            except OSError:
                continue
            if int(stat[1]) == pid and b"multiprocessing" in cmdline and b"spawn_main" in cmdline:
                out.append(int(entry))
    return out


# ---------------------------------------------------------------- F1: huge validation errors


@pytest.mark.slow
def test_f1_a_million_invalid_params_is_refused_at_once_with_a_capped_error_list(server: tuple[str, Any]) -> None:
    base, _ = server
    body = json.dumps({"surface": example("nurbs_wave"), "params": [[1]] * 1_000_000}).encode()
    assert len(body) > 3_000_000
    with HealthProbe(base) as probe:
        r, took = _post(base, "/v1/evaluate", body)
    assert r.status_code == 422, r.text[:300]
    problem = r.json()
    assert (problem["code"], problem["field"]) == ("schema_too_short", "params.0")
    assert 1 <= len(problem["errors"]) <= 20 and problem["error_count"] >= 1
    assert len(r.content) < 20_000  # was 115 MB
    assert took < 2.0, took  # was 18.4 s (target 0.5 s; measured ~0.4 s)
    assert probe.worst < HEALTH_BOUND and probe.failures == 0, probe.worst  # was 17.3 s


@pytest.mark.slow
def test_f1_a_million_valid_pairs_leave_healthz_unaffected(server: tuple[str, Any]) -> None:
    base, _ = server
    body = json.dumps({"surface": example("nurbs_wave"), "params": [[0.5, 0.5]] * 1_000_000}).encode()
    with HealthProbe(base) as probe:
        r, took = _post(base, "/v1/evaluate", body)
    assert r.status_code == 422 and r.json()["code"] == "too_expensive", r.text[:300]
    assert took < 6.0, took  # was 4.6-7.2 s, all of it on the event loop
    assert probe.worst < HEALTH_BOUND, probe.worst


# ---------------------------------------------------------------- F2: knots near 1e308


@pytest.mark.slow
def test_f2_huge_knots_are_refused_and_the_connection_survives(server: tuple[str, Any]) -> None:
    base, _ = server
    spec = example("nurbs_wave")
    n = len(spec["u_knots"])
    spec["u_knots"] = [-1e308 + i * 1e307 for i in range(n - 1)] + [1e308]
    c = Client(base, 60)
    for body in ({"surface": spec, "grid": {"nu": 5, "nv": 5}}, {"surface": spec, "params": [[0.0, 0.5]]}):
        r = c.request("POST", "/v1/evaluate", json_body=body)
        assert r.status_code == 422, r.text[:300]
        assert (r.json()["code"], r.json()["field"]) == ("knot_too_large", "surface.u_knots.0")
    ok = c.request("POST", "/v1/evaluate", json_body={"surface": example("nurbs_wave"), "grid": {"nu": 2, "nv": 2}})
    assert ok.status_code == 200  # the same keep-alive connection, not reset
    c.close()
    spec["u_knots"] = [limits.MAX_KNOT * (1 + i * 1e-12) for i in range(n)]
    r = _post_json(base, "/v1/evaluate", {"surface": spec, "grid": {"nu": 2, "nv": 2}})
    assert r.status_code == 422 and r.json()["code"] in ("knot_too_large", "knot_range_too_small"), r.text[:300]


# ---------------------------------------------------------------- F3: the STEP pre-check


@pytest.mark.slow
@pytest.mark.parametrize(
    "data",
    [
        b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" + b"/* " * (16 * 2**20 // 3 - 20),
        b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n" + b"#1=A();" * (16 * 2**20 // 7 - 10),
        b"ISO-10303-21;\nHEADER;\nENDSEC;\nDATA;\n/*" + b"*" * (16 * 2**20 - 100),
    ],
    ids=["comment-starts", "entities", "unterminated-comment"],
)
def test_f3_adversarial_step_of_16_mib_is_refused_within_a_second(server: tuple[str, Any], data: bytes) -> None:
    base, _ = server
    assert len(data) <= 16 * 2**20
    with HealthProbe(base) as probe:
        r, took = _post(base, "/v1/import", data)
    assert r.status_code == 422 and r.json()["field"] == "file", r.text[:300]
    assert r.json()["code"] in ("step_too_complex", "malformed_step")
    assert took < 3.0, took  # 60 KB took 9 s before (target 1 s; measured 0.3-0.6 s)
    assert probe.worst < HEALTH_BOUND, probe.worst


# ---------------------------------------------------------------- F4: cheap requests behind queued jobs


def _flood(base: str, n: int, body: dict[str, Any]) -> list[Answer]:
    out: list[Answer] = []
    threads = [threading.Thread(target=lambda: out.append(_post_json(base, "/v1/crosscheck", body))) for _ in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=300)
    return out


@pytest.mark.slow
def test_f4_cheap_requests_and_liveness_do_not_wait_behind_expensive_jobs(server: tuple[str, Any]) -> None:
    base, _ = server
    heavy = {"surface": example("nurbs_wave"), "samples": 120, "step_roundtrip": True}
    answers: list[Answer] = []
    flood = threading.Thread(target=lambda: answers.extend(_flood(base, 16, heavy)))
    small = json.dumps({"surface": example("nurbs_wave"), "grid": {"nu": 2, "nv": 2}}).encode()
    with HealthProbe(base) as probe:
        flood.start()
        time.sleep(1.0)
        cheap = [_post(base, "/v1/evaluate", small) for _ in range(5)]
        flood.join(timeout=300)
    assert all(r.status_code == 200 for r, _ in cheap)
    assert max(t for _, t in cheap) < 2.0, [t for _, t in cheap]  # was 39 s behind 48 crosschecks
    assert probe.worst < HEALTH_BOUND, probe.worst  # was 6.5 s
    codes = sorted({r.status_code for r in answers})
    assert set(codes) <= {200, 503}, codes
    busy = [r for r in answers if r.status_code == 503]
    assert busy, "16 expensive jobs on 2 workers with a queue of 6: some must be refused"
    assert all(r.json()["code"] == "service_busy" and int(r.headers["retry-after"]) >= 1 for r in busy)


# ---------------------------------------------------------------- F6: worker deaths outside a job


@pytest.mark.slow
def test_f6_an_idle_worker_killed_costs_no_request(server: tuple[str, Any]) -> None:
    base, proc = server
    workers = _workers(proc.pid)
    assert len(workers) == 3, workers
    for pid in workers[:2]:
        os.kill(pid, signal.SIGKILL)
    time.sleep(0.3)
    small = json.dumps({"surface": example("nurbs_wave"), "grid": {"nu": 2, "nv": 2}}).encode()
    for path in ("/v1/evaluate", "/v1/convert", "/v1/export/step"):
        body = small if path == "/v1/evaluate" else json.dumps({"surface": example("nurbs_wave")}).encode()
        r, _ = _post(base, path, body)
        assert r.status_code == 200, (path, r.text[:300])  # was 500 worker_crashed


# ---------------------------------------------------------------- F7: crashing uploads remembered


class _CrashingPool:
    def __init__(self) -> None:
        self.calls = 0

    async def arun(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any:
        self.calls += 1
        err = WorkerCrashed("boom")
        err.exitcode = -signal.SIGSEGV
        raise err


def test_f7_a_file_that_crashed_the_reader_is_refused_at_once_the_next_time() -> None:
    from surfbridge.converters import InvalidInput

    pool, memory = _CrashingPool(), CrashMemory(capacity=2)
    data = b"IGES bytes that crash the reader"
    for _ in range(3):
        with pytest.raises(InvalidInput) as err:
            asyncio.run(run_upload(pool, memory, "import", {"data": data}))
        assert (err.value.code, err.value.field) == ("unreadable_file", ("file",))
    assert pool.calls == 1  # the second and third time cost no worker
    for other in (b"a", b"b", b"c"):  # the memory is bounded
        with pytest.raises(InvalidInput):
            asyncio.run(run_upload(pool, memory, "import", {"data": other}))
    assert len(memory) == 2


# ---------------------------------------------------------------- F8: smaller findings


@pytest.mark.slow
def test_f8_slow_headers_are_cut_off(server: tuple[str, Any]) -> None:
    base, _ = server
    port = int(base.rsplit(":", 1)[1])
    with socket.create_connection(("127.0.0.1", port), timeout=10) as s:
        s.sendall(b"POST /v1/evaluate HTTP/1.1\r\nHost: x\r\n")
        t0 = time.monotonic()
        closed = False
        while time.monotonic() - t0 < 10:
            try:
                s.sendall(b"X")
                s.settimeout(0.5)
                if s.recv(1) == b"":
                    closed = True
                    break
            except TimeoutError:
                continue
            except OSError:
                closed = True
                break
        took = time.monotonic() - t0
    assert closed and took < 6.0, took  # header_timeout = 2 s here (was open for 60 s)


@pytest.mark.slow
def test_f8_strict_numbers_trailing_garbage_and_version(server: tuple[str, Any]) -> None:
    base, proc = server
    spec = example("nurbs_wave")
    spec["poles"][0][0] = [True, 0, 0]
    r = _post_json(base, "/v1/evaluate", {"surface": spec, "grid": {"nu": 2, "nv": 2}})
    assert r.status_code == 422 and r.json()["field"] == "surface.poles.0.0.0", r.text[:300]
    r = _post_json(base, "/v1/evaluate", {"surface": example("nurbs_wave"), "params": [[True, 0.5]]})
    assert r.status_code == 422 and r.json()["field"] == "params.0.0", r.text[:300]
    body = json.dumps({"surface": example("nurbs_wave"), "grid": {"nu": 2, "nv": 2}}).encode()
    r, _ = _post(base, "/v1/evaluate", body + b" trailing")
    assert r.status_code == 422 and (r.json()["code"], r.json()["field"]) == ("invalid_body", "body"), r.text
    assert f"byte offset {len(body) + 1}" in r.json()["detail"]
    v = _get(base, "/v1/version")
    assert v.status_code == 200 and v.json()["occt"]
    maps = Path(f"/proc/{proc.pid}/maps").read_text()
    assert "/OCP/" not in maps and "libTKernel" not in maps  # the server never loaded OCP (+220 MB)


def test_f8_stale_worker_temp_dirs_are_removed() -> None:
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()
    root = tempfile.mkdtemp()
    stale = Path(root) / f"{TEMP_PREFIX}{dead.pid}-abc"
    live = Path(root) / f"{TEMP_PREFIX}{os.getpid()}-def"
    stale.mkdir()
    live.mkdir()
    (stale / "reader.tmp").write_bytes(b"x")
    assert clean_stale_temp_dirs(root) == [str(stale)]
    assert not stale.exists() and live.exists()


# ---------------------------------------------------------------- F5: heavy requests refused up front


def _bspline(n: int, degree: int) -> dict[str, Any]:
    """A smooth n x n B-spline of ``degree`` (uniform clamped knots) as a surface object."""
    t = [i / (n - 1) for i in range(n)]
    poles = [[[x, y, 0.1 * math.sin(6 * x) * math.cos(5 * y)] for y in t] for x in t]
    inner = n - degree - 1
    knots = [0.0] + [(i + 1) / (inner + 1) for i in range(inner)] + [1.0]
    mults = [degree + 1] + [1] * inner + [degree + 1]
    return {"kind": "bspline", "u_degree": degree, "v_degree": degree, "poles": poles,
            "u_knots": knots, "u_mults": mults, "v_knots": knots, "v_mults": mults}  # fmt: skip


def _bezier(n: int) -> dict[str, Any]:
    t = [i / (n - 1) for i in range(n)]
    return {"kind": "bezier", "poles": [[[x, y, 0.1 * math.sin(6 * x) * math.cos(5 * y)] for y in t] for x in t]}


def _skinning(sections: int, poles: int) -> dict[str, Any]:
    """``sections`` cubic sections of ``poles`` poles each (``poles - 4`` distinct interior knots)."""
    inner = poles - 4
    knots = [0.0] + [(i + 1) / (inner + 1) for i in range(inner)] + [1.0]
    curves = [
        {
            "kind": "bspline_curve",
            "degree": 3,
            "knots": knots,
            "mults": [4] + [1] * inner + [4],
            "poles": [[i / (poles - 1), k / (sections - 1), 0.05 * math.sin(8 * i / poles + k)] for i in range(poles)],
        }
        for k in range(sections)
    ]
    return {"kind": "tspline_skinning", "sections": curves}


F5_ATTACKS = {
    # was 422 out_of_memory after 35 s at the 8 GiB worker limit
    "stl-degree-25-250x250": ("/v1/export/stl", {"surface": _bspline(250, 25)}, "surface", "sub-cell coefficients"),
    # was 200 after 26 s (numpy de Casteljau on 40,000 points)
    "crosscheck-bezier-26x26-200-step": (
        "/v1/crosscheck",
        {"surface": _bezier(26), "samples": 200, "step_roundtrip": True},
        "samples",
        "basis products",
    ),
    # was 422 too_many_knots after 44 s
    "tspline-skinning-26x1000": ("/v1/convert", {"surface": _skinning(26, 1000)}, "surface.sections", "52104 vertices"),
}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(F5_ATTACKS))
def test_f5_heavy_requests_are_refused_before_the_work(server: tuple[str, Any], name: str) -> None:
    base, _ = server
    path, body, field, estimate = F5_ATTACKS[name]
    data = json.dumps(body).encode()
    with HealthProbe(base) as probe:
        r, took = _post(base, path, data)
    assert r.status_code == 422, r.text[:300]
    problem = r.json()
    assert (problem["code"], problem["field"]) == ("too_expensive", field), problem
    assert estimate in problem["detail"] and ("limit" in problem["detail"] or "budget" in problem["detail"])
    assert took < 3.0, took  # target 1 s (measured 0.2-0.5 s in the worker; the body is up to 4 MB)
    assert probe.worst < HEALTH_BOUND, probe.worst


@pytest.mark.slow
def test_f5_the_degree_25_crosscheck_within_its_budget_runs_in_seconds(server: tuple[str, Any]) -> None:
    base, _ = server
    body = json.dumps({"surface": _bspline(26, 25), "samples": 120, "step_roundtrip": True}).encode()
    with HealthProbe(base) as probe:
        r, took = _post(base, "/v1/crosscheck", body)
    assert r.status_code == 200 and r.json()["passed"], r.text[:300]
    assert took < 20.0, took  # about 1.5 s unloaded (budget estimate); the machine is shared
    assert probe.worst < HEALTH_BOUND, probe.worst


def test_f5_the_skinning_vertex_estimate_is_the_constructions_count() -> None:
    from surfbridge.schema import TSplineSkinningModel
    from surfbridge.service.budget import tspline_skinning_vertices

    for layout in ("split", "full"):
        spec = {**_skinning(3, 9), "layout": layout}
        built = TSplineSkinningModel.model_validate(spec).build()
        assert tspline_skinning_vertices(spec) == built._built["tspline"].st.shape[0], layout


def test_f5_budgets_refuse_without_building() -> None:
    from surfbridge.converters import InvalidInput
    from surfbridge.service import budget, engine

    settings = Settings()
    with pytest.raises(InvalidInput, match="52104 vertices") as err:
        budget.check_spec(_skinning(26, 1000), settings)
    assert (err.value.code, err.value.field) == ("too_expensive", ("surface", "sections"))
    big = engine.build_surface(_bspline(250, 25)).to_bspline().patches
    assert budget.native_mesh_volume(big) == 225 * 225 * 4 * 26 * 26
    with pytest.raises(InvalidInput, match="MiB") as err:
        budget.check_native_mesh(big, settings)
    assert err.value.field == ("surface",)
    small = engine.build_surface(_bspline(40, 25)).to_bspline().patches
    assert budget.check_native_mesh(small, settings) <= settings.max_mesh_subcell_poles
    with pytest.raises(InvalidInput, match="basis products") as err:
        budget.check_samples(engine.build_surface(_bezier(26)), 200, settings)
    assert err.value.field == ("samples",)
    assert budget.check_samples(engine.build_surface(_bezier(26)), 21, settings) == 441


# ---------------------------------------------------------------- F5: memory limits fit the machine


def test_f5_worker_memory_limits_fit_the_machine_together() -> None:
    machine = 24 * 1024.0
    for workers in (1, 2, 4, 8):
        s = Settings(workers=workers)
        total = (workers + s.cheap_workers) * worker_memory_limit_mb(s, machine)
        assert total <= 0.75 * machine + 1e-6, (workers, total)
    assert worker_memory_limit_mb(Settings(), machine) == Settings().worker_memory_limit_mb  # 3 x 6 GiB fit


# ---------------------------------------------------------------- F9: a flood of uploads that crash the reader


def _crashing_iges(base: str, count: int) -> list[bytes]:
    """``count`` distinct IGES files that crash OCCT's reader (SIGSEGV): the service's own IGES export of the wave
    with 40 bits flipped (seed 6), each then tagged in its free-text start section so that every file is new to
    the crash memory (a file that crashed once is refused without a worker)."""
    import random

    r = _post_json(base, "/v1/export/iges", {"surface": example("nurbs_wave")})
    assert r.status_code == 200, r.text[:300]
    rng, data = random.Random(6), bytearray(r.content)
    for _ in range(40):
        data[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
    out = []
    for k in range(count):
        one = bytearray(data)
        one[20:26] = b"%06d" % k
        out.append(bytes(one))
    return out


#: crashing uploads of the flood (the finding: 24, 4 at a time; each crash costs a worker start)
FLOOD_FILES = 24


@pytest.mark.slow
def test_f9_a_flood_of_crashing_uploads_leaves_the_cheap_lane_and_liveness_answering(server: tuple[str, Any]) -> None:
    """24 uploads that crash the reader (the finding's count), 4 at a time, while a small evaluation runs
    again and again: every evaluation answers 200 within bounds and /healthz stays fast. Before:
    replacements slow to start on the loaded machine were killed at the start-up deadline and started
    again (a small evaluation got 503 after 30 s), and a recycled cheap worker (500 jobs) left the cheap
    lane empty while its replacement started (measured here: p50 0.040 s, max 23.9 s, /healthz max
    0.42 s; 503 answers among the uploads)."""
    base, _ = server
    files = _crashing_iges(base, FLOOD_FILES)
    small = json.dumps({"surface": example("nurbs_wave"), "grid": {"nu": 2, "nv": 2}}).encode()
    uploads: list[Answer] = []
    evaluations: list[tuple[int, float]] = []
    done = threading.Event()

    def upload(part: list[bytes]) -> None:
        for data in part:
            uploads.append(_post(base, "/v1/import", data, timeout=300)[0])

    def evaluate() -> None:
        while not done.is_set():
            r, took = _post(base, "/v1/evaluate", small, timeout=300)
            evaluations.append((r.status_code, took))
            time.sleep(0.2)

    flood = [threading.Thread(target=upload, args=(files[i::4],)) for i in range(4)]
    watcher = threading.Thread(target=evaluate)
    t0 = time.monotonic()
    with HealthProbe(base) as probe:
        watcher.start()
        for t in flood:
            t.start()
        for t in flood:
            t.join(timeout=900)
        done.set()
        watcher.join(timeout=300)
    flood_s = time.monotonic() - t0
    times = sorted(took for _, took in evaluations)
    p50, worst = times[len(times) // 2], times[-1]
    busy = sum(u.status_code == 503 for u in uploads)
    print(f"\nF9: flood {flood_s:.1f} s, {len(times)} evaluations p50 {p50:.3f} s max {worst:.3f} s, "
          f"healthz max {probe.worst:.3f} s, uploads answered 503: {busy}")  # fmt: skip
    assert len(uploads) == FLOOD_FILES
    crashed = [u for u in uploads if u.status_code == 422 and u.json()["code"] == "unreadable_file"]
    # the files do crash the reader
    assert len(crashed) >= FLOOD_FILES // 2, [(u.status_code, u.text[:120]) for u in uploads[:5]]
    assert {u.status_code for u in uploads} <= {422, 503}, sorted({u.status_code for u in uploads})
    assert evaluations and all(code == 200 for code, _ in evaluations), evaluations
    assert p50 < 2.0 and worst < 10.0, (p50, worst)  # was a 503 after 30 s, then a 23.9 s wait
    assert probe.worst < HEALTH_BOUND and probe.failures == 0, probe.worst
    end = time.monotonic() + 300  # the general workers are back before the next test
    while _post(base, "/v1/export/step", json.dumps({"surface": example("nurbs_wave")}).encode())[0].status_code != 200:
        assert time.monotonic() < end
