"""A supervised pool of worker processes for kernel work: hard deadlines, crash isolation, recycling.

OCCT can abort the process or hang on some inputs (occt-notes.md) and OCP holds the GIL, so the
service runs geometry jobs in separate processes started with ``spawn``. A job that outlives its
deadline is answered 504 and its worker killed; a worker that dies mid-job is answered 500
(``worker_crashed``); both are replaced, and no other request notices. Workers are recycled after
``max_jobs`` jobs or when their resident memory passes ``max_rss_mb``.

The pool knows no jobs of its own: it is given a ``Runner`` (``run(name, kwargs)``) and optionally a
warm-up, both module-level functions (they are pickled by reference into every worker); the service
passes ``service.jobs.run`` and ``service.jobs.warm_up``.
"""

from __future__ import annotations

import contextvars
import ctypes
import logging
import multiprocessing as mp
import os
import queue
import shutil
import signal
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection
from typing import Any, Protocol

from surfbridge.converters.core.errors import SurfbridgeError

__all__ = [
    "WorkerPool",
    "InlinePool",
    "JobTimeout",
    "WorkerCrashed",
    "PoolClosed",
    "PoolConfig",
    "Pool",
    "Runner",
    "WarmUp",
    "JOB_INFO",
    "KERNEL_SIGNALS",
    "KEEP_FREED_BYTES",
    "keep_freed_memory",
]

log = logging.getLogger("surfbridge.pool")

#: a per-request mapping the pool fills with ``worker_pid`` and ``job`` (read by the request log).
JOB_INFO: contextvars.ContextVar[dict[str, Any] | None] = contextvars.ContextVar("surfbridge_job", default=None)
#: signals a kernel fault raises by itself (as opposed to SIGKILL from outside or the OOM killer).
KERNEL_SIGNALS = frozenset({signal.SIGSEGV, signal.SIGABRT, signal.SIGBUS, signal.SIGFPE, signal.SIGILL})

#: runs one named job: ``run(name, kwargs) -> result`` (a module-level function, so that it pickles).
Runner = Callable[[str, dict[str, Any]], Any]
#: prepares a fresh worker before its first job (imports, compiled kernels).
WarmUp = Callable[[], None]


class JobTimeout(SurfbridgeError):
    """A job outlived its deadline; its worker was killed and replaced."""

    code = "job_timeout"


class WorkerCrashed(SurfbridgeError):
    """The worker process died during the job (a kernel crash); it was replaced.

    ``exitcode`` is the worker's exit code (``-N`` for signal N), ``None`` when unknown.
    """

    code = "worker_crashed"
    exitcode: int | None = None

    @property
    def kernel_fault(self) -> bool:
        """True when the worker died of a fault signal of its own (SIGSEGV, SIGABRT, ...)."""
        return self.exitcode is not None and self.exitcode < 0 and -self.exitcode in KERNEL_SIGNALS


class PoolClosed(SurfbridgeError):
    """The pool is shutting down or could not start a worker."""

    code = "service_unavailable"


@dataclass(frozen=True)
class PoolConfig:
    workers: int = 2
    job_timeout: float = 60.0
    max_jobs: int = 500
    max_rss_mb: float = 2048.0
    memory_limit_mb: float = 8192.0
    acquire_timeout: float = 120.0


def _rss_mb() -> float:
    try:
        with open("/proc/self/statm", encoding="ascii") as fh:
            pages = int(fh.read().split()[1])
        return pages * os.sysconf("SC_PAGE_SIZE") / 2**20
    except (OSError, ValueError, IndexError):  # pragma: no cover - non-Linux
        return 0.0


#: glibc in the workers: blocks up to this size come from the heap, and freed memory stays mapped for the
#: next job, so a large answer (1M grid points with derivatives and normals: 96 MB) is written into
#: pages already mapped instead of fresh zeroed ones. Measured (bench/evaluate.py): that workload
#: 27-31 ms instead of 41-61 ms. A worker's resident memory then stays at its high-water mark; it is
#: recycled above ``max_rss_mb`` as before.
KEEP_FREED_BYTES = 1 << 30


def keep_freed_memory(limit: int = KEEP_FREED_BYTES) -> bool:
    """Ask glibc (mallopt) to serve blocks up to ``limit`` bytes from the heap and not to return freed
    memory below that to the system. Returns False where the C library has no ``mallopt`` (not glibc)."""
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        return False
    m_trim_threshold, m_mmap_threshold = -1, -3
    return bool(mallopt(m_mmap_threshold, int(limit))) and bool(mallopt(m_trim_threshold, int(limit)))


def _worker_main(
    conn: Connection, memory_limit_mb: float, temp_root: str | None, run: Runner, warm_up: WarmUp | None
) -> None:
    """Worker loop: receive (name, kwargs), ``run`` the job, send ("ok", result, rss) or ("err", exc, rss).

    ``temp_root`` (created and removed by the supervisor) becomes the worker's temporary directory, so
    files a reader needs are removed even when the worker dies mid-job.
    """
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    if temp_root is not None:
        os.environ["TMPDIR"] = temp_root
        tempfile.tempdir = temp_root
    try:
        import resource

        limit = int(memory_limit_mb * 2**20)
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    except (ImportError, ValueError, OSError):  # pragma: no cover - platform dependent
        pass
    keep_freed_memory()
    if warm_up is not None:
        warm_up()
    conn.send(("ready", None, _rss_mb()))
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        name, kwargs = msg
        try:
            result = run(name, kwargs)
            conn.send(("ok", result, _rss_mb()))
        except SurfbridgeError as exc:
            conn.send(("err", exc, _rss_mb()))
        except MemoryError:
            from surfbridge.converters.core.errors import InvalidInput

            oom = InvalidInput(
                "the request needs more memory than a worker may use; make it smaller", code="out_of_memory"
            )
            conn.send(("err", oom, _rss_mb()))
        except Exception as exc:  # noqa: BLE001 - every failure must reach the caller as a problem
            log.exception("job %s failed", name)
            err = SurfbridgeError(f"unexpected {type(exc).__name__}: {exc}", code="internal_error")
            conn.send(("err", err, _rss_mb()))


class _Worker:
    def __init__(self, ctx: Any, memory_limit_mb: float, run: Runner, warm_up: WarmUp | None) -> None:
        self.temp_root = tempfile.mkdtemp(prefix="surfbridge-worker-")
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(
            target=_worker_main, args=(child, memory_limit_mb, self.temp_root, run, warm_up), daemon=True
        )
        self.proc.start()
        child.close()
        self.jobs = 0
        self.rss_mb = 0.0
        self.ready = False

    def wait_ready(self, timeout: float) -> bool:
        if self.ready:
            return True
        if self.conn.poll(timeout):
            try:
                tag, _, rss = self.conn.recv()
            except (EOFError, OSError):
                return False
            self.ready = tag == "ready"
            self.rss_mb = rss
        return self.ready

    def _cleanup(self) -> None:
        self.conn.close()
        try:
            self.proc.close()  # releases the process's sentinel descriptor
        except ValueError:  # pragma: no cover - still running after kill + join
            pass
        shutil.rmtree(self.temp_root, ignore_errors=True)

    def kill(self) -> None:
        try:
            self.proc.kill()
        except (OSError, AttributeError, ValueError):  # pragma: no cover
            pass
        self.proc.join(timeout=5)
        self._cleanup()

    def stop(self) -> None:
        try:
            self.conn.send(None)
        except (OSError, BrokenPipeError):
            pass
        self.proc.join(timeout=5)
        if self.proc.is_alive():
            self.kill()
        else:
            self._cleanup()


class Pool(Protocol):
    """What the routes need of a pool: ``WorkerPool`` or ``InlinePool``."""

    stats: dict[str, int]

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None) -> Any: ...

    def wait_ready(self, timeout: float = ...) -> None: ...

    def close(self) -> None: ...


class WorkerPool:
    """Run named jobs (``run(name, kwargs)``, e.g. ``service.jobs.run``) in supervised worker processes.

    ``run`` and ``warm_up`` must be module-level functions: they are pickled by reference into each worker.
    """

    def __init__(self, run: Runner, config: PoolConfig | None = None, warm_up: WarmUp | None = None) -> None:
        self.config = config or PoolConfig()
        self._run = run
        self._warm_up = warm_up
        self._ctx = mp.get_context("spawn")
        self._idle: queue.Queue[_Worker] = queue.Queue()
        self._lock = threading.Lock()
        self._closed = False
        self.stats = {"jobs": 0, "timeouts": 0, "crashes": 0, "recycled": 0}
        for _ in range(max(1, self.config.workers)):
            self._idle.put(self._new_worker())

    def _new_worker(self) -> _Worker:
        return _Worker(self._ctx, self.config.memory_limit_mb, self._run, self._warm_up)

    def _replace(self, old: _Worker | None, *, kill: bool) -> None:
        if old is not None:
            (old.kill if kill else old.stop)()
        if self._closed:
            return

        def spawn() -> None:
            if not self._closed:
                self._idle.put(self._new_worker())

        threading.Thread(target=spawn, daemon=True).start()

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None) -> Any:
        """Run job ``name`` with ``kwargs`` in a worker; re-raise its domain errors here.

        Raises:
            JobTimeout: the deadline passed (the worker was killed).
            WorkerCrashed: the worker died during the job.
            PoolClosed: no worker became available.
            SurfbridgeError: whatever the job raised on purpose (e.g. InvalidInput).
        """
        if self._closed:
            raise PoolClosed("the worker pool is closed")
        deadline = self.config.job_timeout if timeout is None else timeout
        try:
            worker = self._idle.get(timeout=self.config.acquire_timeout)
        except queue.Empty as exc:
            raise PoolClosed("no worker became available in time; try again") from exc
        if not worker.wait_ready(60.0):
            self.stats["crashes"] += 1
            self._replace(worker, kill=True)
            raise PoolClosed("a worker failed to start; it is being replaced, try again")
        start = time.monotonic()
        info = JOB_INFO.get()
        if info is not None:
            info["worker_pid"] = worker.proc.pid
            info["job"] = name
        try:
            worker.conn.send((name, kwargs))
        except (OSError, BrokenPipeError) as exc:
            self.stats["crashes"] += 1
            self._replace(worker, kill=True)
            raise WorkerCrashed("the worker was gone before the job started; it was replaced") from exc
        if not worker.conn.poll(deadline):
            self.stats["timeouts"] += 1
            self._replace(worker, kill=True)
            raise JobTimeout(f"the job did not finish within {deadline:g} s; it was stopped")
        try:
            tag, payload, rss = worker.conn.recv()
        except (EOFError, OSError) as exc:
            self.stats["crashes"] += 1
            worker.proc.join(timeout=2)
            code = worker.proc.exitcode
            self._replace(worker, kill=True)
            log.error("worker crashed during %s (exit code %s)", name, code)
            crashed = WorkerCrashed(
                f"the geometry kernel crashed while running {name} (exit code {code}); the worker was replaced"
            )
            crashed.exitcode = code
            raise crashed from exc
        self.stats["jobs"] += 1
        worker.jobs += 1
        worker.rss_mb = rss
        log.debug("job %s took %.1f ms", name, 1e3 * (time.monotonic() - start))
        if worker.jobs >= self.config.max_jobs or rss > self.config.max_rss_mb:
            self.stats["recycled"] += 1
            self._replace(worker, kill=False)
        else:
            self._idle.put(worker)
        if tag == "err":
            raise payload
        return payload

    def wait_ready(self, timeout: float = 120.0) -> None:
        """Block until every worker has started (used at start-up and in tests)."""
        got: list[_Worker] = []
        end = time.monotonic() + timeout
        for _ in range(max(1, self.config.workers)):
            w = self._idle.get(timeout=max(0.1, end - time.monotonic()))
            w.wait_ready(max(0.1, end - time.monotonic()))
            got.append(w)
        for w in got:
            self._idle.put(w)

    def close(self) -> None:
        self._closed = True
        while True:
            try:
                w = self._idle.get_nowait()
            except queue.Empty:
                break
            w.stop()

    def worker_pids(self) -> list[int]:
        """PIDs of idle workers (diagnostics and tests)."""
        items: list[_Worker] = []
        while True:
            try:
                items.append(self._idle.get_nowait())
            except queue.Empty:
                break
        for w in items:
            self._idle.put(w)
        return [int(w.proc.pid or 0) for w in items]


class InlinePool:
    """The same interface without isolation: jobs run in the calling process (``workers = 0``)."""

    def __init__(self, run: Runner) -> None:
        self._run = run
        self.stats = {"jobs": 0, "timeouts": 0, "crashes": 0, "recycled": 0}

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None) -> Any:
        self.stats["jobs"] += 1
        return self._run(name, kwargs)

    def wait_ready(self, timeout: float = 0.0) -> None:
        return None

    def close(self) -> None:
        return None
