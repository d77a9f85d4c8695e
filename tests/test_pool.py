"""The supervised worker pool: crashes and hangs are answered and survived, errors keep their fields."""

from __future__ import annotations

import pickle
import platform
import subprocess
import sys
from collections.abc import Iterator

import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import InvalidInput, example
from surfbridge.converters.core.errors import OutOfDomain
from surfbridge.service import jobs
from surfbridge.service.app import create_app
from surfbridge.service.pool import JobTimeout, PoolBusy, PoolConfig, WorkerCrashed, WorkerPool
from surfbridge.service.settings import Settings


def _slow_warm_up() -> None:
    """A worker's start made slow, not stuck: CPU-bound for ``SURFBRIDGE_TEST_SLOW_START`` seconds, after
    appending the worker's pid to ``SURFBRIDGE_TEST_STARTS``."""
    import os
    import time

    with open(os.environ["SURFBRIDGE_TEST_STARTS"], "a", encoding="ascii") as fh:
        fh.write(f"{os.getpid()}\n")
    end = time.monotonic() + float(os.environ["SURFBRIDGE_TEST_SLOW_START"])
    while time.monotonic() < end:
        sum(range(10_000))


def _hung_once_warm_up() -> None:
    """The first worker's start hangs (sleeps, using no CPU time); later starts are immediate. Each start
    appends its pid to ``SURFBRIDGE_TEST_STARTS``."""
    import os
    import time

    path = os.environ["SURFBRIDGE_TEST_STARTS"]
    first = not os.path.exists(path)
    with open(path, "a", encoding="ascii") as fh:
        fh.write(f"{os.getpid()}\n")
    if first:
        time.sleep(3600)


@pytest.fixture(scope="module")
def pool() -> Iterator[WorkerPool]:
    # a long deadline: a job also waits that long for a replacement worker that is starting (a loaded machine)
    p = WorkerPool(jobs.run, PoolConfig(workers=1, job_timeout=120.0, max_jobs=4), jobs.warm_up)
    p.wait_ready()
    yield p
    p.close()


def test_domain_errors_cross_the_process_boundary_with_code_and_field() -> None:
    err = pickle.loads(pickle.dumps(OutOfDomain("outside", field=("params", 3))))
    assert isinstance(err, OutOfDomain) and err.code == "out_of_domain" and err.field == ("params", 3)


def test_crash_and_hang_are_survived(pool: WorkerPool) -> None:
    first = pool.run("_selftest", {"mode": "pid"})["pid"]
    with pytest.raises(WorkerCrashed, match="crashed"):
        pool.run("_selftest", {"mode": "crash"})
    second = pool.run("_selftest", {"mode": "pid"})["pid"]
    assert second != first
    with pytest.raises(JobTimeout):
        pool.run("_selftest", {"mode": "hang"}, timeout=1.0)
    third = pool.run("_selftest", {"mode": "pid"})["pid"]
    assert third not in (first, second)
    with pytest.raises(InvalidInput) as err:
        pool.run("_selftest", {"mode": "invalid"})
    assert err.value.code == "selftest" and err.value.field == ("mode",)
    assert pool.run("_selftest", {"value": 41})["echo"] == 41
    assert pool.stats["crashes"] >= 1 and pool.stats["timeouts"] >= 1


def test_workers_are_recycled_after_max_jobs_and_serve_until_replaced(pool: WorkerPool) -> None:
    """max_jobs = 4: the worker is due after 4 jobs; it serves on while its replacement starts, then is stopped."""
    import os
    import time

    first = pool.run("_selftest", {"mode": "pid"})["pid"]
    served = [pool.run("_selftest", {"mode": "pid"})["pid"] for _ in range(4)]
    assert pool.stats["recycled"] >= 1
    end = time.monotonic() + 180
    while (pid := pool.run("_selftest", {"mode": "pid"})["pid"]) == first:
        assert time.monotonic() < end, "the replacement never joined"
        time.sleep(0.1)
    assert served.count(first) >= 3  # no job waited for the replacement's start
    while os.path.exists(f"/proc/{first}"):  # the recycled worker is stopped once the replacement has joined
        assert time.monotonic() < end
        time.sleep(0.1)
    assert pool.worker_pids() == [pid]


def test_service_answers_a_timeout_as_504_and_keeps_serving() -> None:
    app = create_app(Settings(workers=1, job_timeout=0.05))
    with TestClient(app) as c:
        app.state.pool.wait_ready()  # the deadline is the job's: a loaded machine may start workers slowly
        r = c.post("/v1/crosscheck", json={"surface": example("nurbs_wave"), "samples": 150, "step_roundtrip": True})
        assert r.status_code == 504, r.text
        assert r.json()["code"] == "job_timeout"
        app.state.pool.config = PoolConfig(workers=1, job_timeout=60.0)
        ok = c.post("/v1/convert", json={"surface": example("nurbs_wave")})
        assert ok.status_code == 200 and ok.json()["exact"] is True


def test_a_worker_killed_mid_request_answers_500_and_the_next_request_is_served() -> None:
    import os
    import signal
    import threading
    import time

    app = create_app(Settings(workers=1, job_timeout=30.0))
    with TestClient(app) as c:
        pool = app.state.pool
        pool.wait_ready()
        (pid,) = pool.worker_pids()
        answers: list[object] = []

        def slow() -> None:
            try:
                answers.append(pool.run("_selftest", {"mode": "hang"}))
            except WorkerCrashed as exc:
                answers.append(exc)

        t = threading.Thread(target=slow)
        t.start()
        time.sleep(0.5)  # the job is running in the worker
        os.kill(pid, signal.SIGKILL)
        t.join(timeout=20)
        (crash,) = answers
        assert isinstance(crash, WorkerCrashed) and crash.exitcode == -signal.SIGKILL
        assert not crash.kernel_fault  # killed from outside: not the input's fault
        ok = c.post("/v1/convert", json={"surface": example("nurbs_wave")})
        assert ok.status_code == 200 and ok.json()["exact"] is True
        assert pool.worker_pids() != [pid]


def test_kernel_faults_are_told_from_outside_kills() -> None:
    import signal

    for code, fault in ((-signal.SIGSEGV, True), (-signal.SIGABRT, True), (-signal.SIGKILL, False), (1, False)):
        err = WorkerCrashed("x")
        err.exitcode = code
        assert err.kernel_fault is fault, code


_FAULTS = """
import resource, sys
import numpy as np
if sys.argv[1] == "keep":
    from surfbridge.service.pool import keep_freed_memory
    assert keep_freed_memory()
a = np.empty(64 << 17); a.fill(1.0); del a  # 64 MiB, freed
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
b = np.empty(64 << 17); b.fill(2.0)
print(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


@pytest.mark.skipif(platform.libc_ver()[0] != "glibc", reason="mallopt is glibc's")
def test_workers_keep_freed_memory_mapped() -> None:
    """With the workers' allocator setting a second 64 MiB answer is written into pages already mapped
    (page faults counted by the kernel), where a default process maps fresh ones."""
    faults = {
        mode: int(
            subprocess.run([sys.executable, "-c", _FAULTS, mode], capture_output=True, text=True, check=True).stdout
        )
        for mode in ("default", "keep")
    }
    assert faults["default"] >= 16  # 64 MiB of fresh pages: at least 32 huge pages, or 16k small ones
    assert faults["keep"] * 8 <= faults["default"]


def _starts(path: object) -> list[int]:
    with open(str(path), encoding="ascii") as fh:
        return [int(x) for x in fh.read().split()]


def test_a_slow_start_is_waited_for_and_a_request_waits_for_it_beyond_queue_timeout(
    tmp_path: object, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A worker whose start takes 4 s of CPU, with a 1 s start-up window and a 0.3 s queue timeout: it is not
    killed (one start only), and a request sent at once waits for it under its own deadline instead of 503.
    Once the worker is up and busy, the queue timeout applies again."""
    import threading
    import time

    starts = f"{tmp_path}/starts"
    monkeypatch.setenv("SURFBRIDGE_TEST_STARTS", starts)
    monkeypatch.setenv("SURFBRIDGE_TEST_SLOW_START", "4")
    config = PoolConfig(workers=1, cheap_workers=0, startup_timeout=1.0, queue_timeout=0.3, job_timeout=60.0)
    p = WorkerPool(jobs.run, config, _slow_warm_up)
    try:
        t0 = time.monotonic()
        pid = p.run("_selftest", {"mode": "pid"})["pid"]
        assert time.monotonic() - t0 >= 4.0  # it did wait for the start, past queue_timeout
        assert _starts(starts) == [pid]  # the slow worker was never killed and started again
        busy = threading.Thread(target=p.run, args=("_selftest", {"mode": "sleep", "seconds": 3.0}))
        busy.start()
        time.sleep(0.5)
        t0 = time.monotonic()
        with pytest.raises(PoolBusy, match="no worker became free"):
            p.run("_selftest", {"mode": "pid"})
        assert time.monotonic() - t0 < 2.5  # the worker is up and busy: queue_timeout, not the deadline
        busy.join(timeout=30)
    finally:
        p.close()


def test_a_start_without_cpu_time_is_killed_as_hung_and_started_again(
    tmp_path: object, monkeypatch: pytest.MonkeyPatch
) -> None:
    """A start that sleeps (alive, no CPU time through a whole 1 s window) is the one kind of slow start that is
    given up: that worker is killed, another started, and the waiting request is answered by the second."""
    starts = f"{tmp_path}/starts"
    monkeypatch.setenv("SURFBRIDGE_TEST_STARTS", starts)
    config = PoolConfig(workers=1, cheap_workers=0, startup_timeout=1.0, queue_timeout=0.3, job_timeout=120.0)
    p = WorkerPool(jobs.run, config, _hung_once_warm_up)
    try:
        pid = p.run("_selftest", {"mode": "pid"})["pid"]
        first, *rest = _starts(starts)
        assert rest and pid == rest[-1] and pid != first
        import os

        assert not os.path.exists(f"/proc/{first}")  # the hung worker was killed (and reaped)
    finally:
        p.close()


def test_crashing_jobs_never_restart_the_cheap_lane_worker(pool: WorkerPool) -> None:
    cheap = pool.run("_selftest", {"mode": "pid"}, cheap=True)["pid"]
    assert cheap in pool.worker_pids("cheap")  # it ran on the cheap lane
    for _ in range(2):
        with pytest.raises(WorkerCrashed):
            pool.run("_selftest", {"mode": "crash"})
    assert pool.run("_selftest", {"mode": "pid"}, cheap=True)["pid"] == cheap
