"""A supervised pool of worker processes for kernel work: lanes, bounded queues, hard deadlines, crash isolation.

OCCT can abort the process or hang on some inputs (occt-notes.md) and OCP holds the GIL, so the
service runs geometry jobs in separate processes started with ``spawn``. A job that outlives its
deadline is answered 504 and its worker killed; a worker that dies mid-job is answered 500
(``worker_crashed``); both are replaced, and no other request notices. Workers are recycled after
``max_jobs`` jobs or when their resident memory passes ``max_rss_mb``.

Guarantees of the scheduling:

- *Lanes.* ``workers`` general workers run every job; ``cheap_workers`` more run only the jobs their
  callers mark cheap, so a cheap job never waits behind expensive ones; cheap jobs also go first in the
  general workers' queue.
- *Bounded waits.* At most ``max_queue`` jobs wait for a worker; one more is refused at once with
  ``PoolBusy`` (503 with ``Retry-After``), and so is a job that found no worker within ``queue_timeout``
  seconds while every worker it may use is up (busy). While a worker it may use is starting (a fresh
  pool, a replacement after a crash or a recycle, on a loaded machine), a job waits for it up to its own
  deadline (``job_timeout`` or the caller's ``timeout``) instead, if that is longer: a pool that is coming
  up is not a busy one. ``arun`` waits on the event loop and holds no thread while it waits.
- *Only ready workers.* A new or replacement worker joins the pool once it has started (imports and
  warm-up done). A starting worker is never killed for being slow: every ``startup_timeout`` without
  "ready" its deadline is extended while the process is alive and used CPU time in that window. It is
  killed and started again only when it is dead (exited, broken pipe) or clearly hung (alive, no CPU
  time through a whole ``startup_timeout``). A job's deadline counts the job alone, never a worker's
  start-up. A recycled worker serves on until its replacement has joined, then is stopped.
- *Lanes apart.* The cheap lane's workers never run a job not marked cheap, so uploads that crash the
  reader (never cheap) or recycle workers never take a cheap worker down or make it restart.
- *Deaths outside a job.* A worker is checked alive before it is handed a job, and it acknowledges every
  job it receives. A worker found dead, or dead before its acknowledgement, was not running the job: the
  job runs again on another worker (every dead worker found is replaced) instead of being answered 500.

The pool knows no jobs of its own: it is given a ``Runner`` (``run(name, kwargs)``) and optionally a
warm-up, both module-level functions (they are pickled by reference into every worker); the service
passes ``service.jobs.run`` and ``service.jobs.warm_up``.
"""

from __future__ import annotations

import asyncio
import contextvars
import ctypes
import logging
import multiprocessing as mp
import os
import shutil
import signal
import tempfile
import threading
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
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
    "PoolBusy",
    "PoolConfig",
    "Pool",
    "Runner",
    "WarmUp",
    "JOB_INFO",
    "KERNEL_SIGNALS",
    "KEEP_FREED_BYTES",
    "keep_freed_memory",
    "clean_stale_temp_dirs",
    "TEMP_PREFIX",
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
    #: seconds after which a retry may succeed (the ``Retry-After`` header), ``None`` when unknown.
    retry_after: int | None = None


class PoolBusy(PoolClosed):
    """Every worker is busy and the queue is full (or the wait passed ``queue_timeout``): retry later."""

    code = "service_busy"


@dataclass(frozen=True)
class PoolConfig:
    """The pool's sizes and deadlines (``service.settings.Settings`` documents each)."""

    workers: int = 2
    job_timeout: float = 60.0
    max_jobs: int = 500
    max_rss_mb: float = 2048.0
    memory_limit_mb: float = 6144.0
    #: workers that run cheap jobs only (the cheap lane).
    cheap_workers: int = 1
    #: jobs that may wait for a worker; one more is refused with PoolBusy.
    max_queue: int = 64
    #: longest wait for a worker, seconds (PoolBusy beyond).
    queue_timeout: float = 30.0
    #: the start-up window of a worker (imports and warm-up), seconds: extended while the worker is alive and
    #: uses CPU time; a worker that used none through a whole window is killed and started again.
    startup_timeout: float = 60.0
    #: the Retry-After of a PoolBusy answer, seconds.
    retry_after: int = 2
    #: start one general worker alone and the others once it is ready: on a fresh machine the first one
    #: compiles the kernels into their cache (its warm-up) and the others load them, instead of every worker
    #: compiling the same kernels at once. The pool's constructor never waits either way.
    first_alone: bool = False
    #: seconds a job may wait for a worker while none has ever been ready (a fresh pool compiling the kernels on
    #: a fresh machine), when longer than its deadline: requests sent before readiness are served, not refused.
    first_start_wait: float = 0.0


#: the prefix of every worker's temporary directory: ``surfbridge-worker-<server pid>-<random>``.
TEMP_PREFIX = "surfbridge-worker-"


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # pragma: no cover - another user's process
        return True
    return True


def clean_stale_temp_dirs(root: str | None = None, max_age_s: float = 3600.0) -> list[str]:
    """Remove the temporary directories of workers whose server is gone (killed with -9, say).

    A directory ``surfbridge-worker-<pid>-*`` is removed when process ``pid`` no longer exists; one without a
    server pid in its name (an older layout) when untouched for ``max_age_s``. Returns the removed paths.
    """
    base = root or tempfile.gettempdir()
    removed: list[str] = []
    try:
        names = os.listdir(base)
    except OSError:  # pragma: no cover - no temp dir
        return removed
    now = time.time()
    for name in names:
        if not name.startswith(TEMP_PREFIX):
            continue
        path = os.path.join(base, name)
        owner = name[len(TEMP_PREFIX) :].split("-", 1)[0]
        try:
            stale = not _pid_alive(int(owner)) if owner.isdigit() else now - os.stat(path).st_mtime > max_age_s
        except OSError:
            continue
        if stale and os.path.isdir(path):
            shutil.rmtree(path, ignore_errors=True)
            removed.append(path)
    if removed:
        log.info("removed %d stale worker temp dir(s)", len(removed))
    return removed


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
            conn.send(("started", None, 0.0))  # the job is received: a death from now on is the job's
        except (OSError, BrokenPipeError):
            return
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


class _Waiter:
    """A request waiting for a worker: woken with the worker (or an error) from any thread."""

    __slots__ = ("cheap", "seq", "_event", "_loop", "_future", "worker", "error")

    def __init__(self, cheap: bool, seq: int, loop: asyncio.AbstractEventLoop | None) -> None:
        self.cheap = cheap
        self.seq = seq
        self.worker: _Worker | None = None
        self.error: SurfbridgeError | None = None
        self._loop = loop
        self._future: asyncio.Future[None] | None = loop.create_future() if loop is not None else None
        self._event = threading.Event() if loop is None else None

    def wake(self) -> None:
        if self._event is not None:
            self._event.set()
        elif self._loop is not None and self._future is not None:
            fut = self._future

            def done() -> None:
                if not fut.done():
                    fut.set_result(None)

            try:
                self._loop.call_soon_threadsafe(done)
            except RuntimeError:  # pragma: no cover - the loop is closed
                pass

    def wait_sync(self, timeout: float) -> bool:
        assert self._event is not None
        return self._event.wait(timeout)

    async def wait_async(self, timeout: float) -> bool:
        assert self._future is not None
        try:
            await asyncio.wait_for(asyncio.shield(self._future), timeout)
        except TimeoutError:
            return False
        return True


class _Worker:
    def __init__(self, ctx: Any, memory_limit_mb: float, run: Runner, warm_up: WarmUp | None, lane: str) -> None:
        self.lane = lane
        self.temp_root = tempfile.mkdtemp(prefix=f"{TEMP_PREFIX}{os.getpid()}-")
        self.conn, child = ctx.Pipe(duplex=True)
        self.proc = ctx.Process(
            target=_worker_main, args=(child, memory_limit_mb, self.temp_root, run, warm_up), daemon=True
        )
        self.proc.start()
        child.close()
        self.jobs = 0
        self.rss_mb = 0.0
        self.ready = False
        #: the start failed for good: the process ended, or its pipe broke or sent something else than "ready".
        self.failed = False
        #: a replacement is starting: this worker keeps serving until it is ready, then is stopped (``retired``).
        self.replacing = False
        self.retired = False

    def wait_ready(self, timeout: float) -> bool:
        if self.ready:
            return True
        try:
            if self.conn.poll(timeout):
                tag, _, rss = self.conn.recv()
                self.ready = tag == "ready"
                self.failed = not self.ready
                self.rss_mb = rss
        except (EOFError, OSError):
            self.failed = True
            return False
        if not self.ready and not self.proc.is_alive():
            self.failed = True
        return self.ready

    def cpu_seconds(self) -> float | None:
        """CPU time the process has used so far (user + system, from ``/proc``); ``None`` where unknown."""
        try:
            with open(f"/proc/{self.proc.pid}/stat", encoding="ascii") as fh:
                fields = fh.read().rsplit(")", 1)[1].split()
            return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
        except (OSError, ValueError, IndexError):  # pragma: no cover - non-Linux, or the process is gone
            return None

    def alive(self) -> bool:
        """The process runs and has sent nothing unasked (an idle worker's pipe is silent)."""
        try:
            return bool(self.proc.is_alive()) and not self.conn.closed and not self.conn.poll(0)
        except (OSError, ValueError, EOFError):
            return False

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
        except (OSError, BrokenPipeError, ValueError):
            pass
        self.proc.join(timeout=5)
        if self.proc.is_alive():
            self.kill()
        else:
            self._cleanup()


class Pool(Protocol):
    """What the routes need of a pool: ``WorkerPool`` or ``InlinePool``."""

    stats: dict[str, int]

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any: ...

    async def arun(
        self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False
    ) -> Any: ...

    def wait_ready(self, timeout: float = ...) -> None: ...

    def close(self) -> None: ...


#: what ``_execute`` answers when the worker was dead before it received the job (run it elsewhere).
_RETRY = object()


class WorkerPool:
    """Run named jobs (``run(name, kwargs)``, e.g. ``service.jobs.run``) in supervised worker processes.

    ``run`` and ``warm_up`` must be module-level functions: they are pickled by reference into each worker.
    """

    def __init__(self, run: Runner, config: PoolConfig | None = None, warm_up: WarmUp | None = None) -> None:
        self.config = config or PoolConfig()
        self._run = run
        self._warm_up = warm_up
        self._ctx = mp.get_context("spawn")
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)
        self._idle: list[_Worker] = []
        self._waiters: list[_Waiter] = []
        self._seq = 0
        self._closed = False
        self._lanes = {"any": max(1, self.config.workers), "cheap": max(0, self.config.cheap_workers)}
        #: workers of each lane started and not yet ready (or given up)
        self._starting = dict.fromkeys(self._lanes, 0)
        #: a worker of each lane has been ready once (until then jobs may wait ``first_start_wait``)
        self._ever_ready = dict.fromkeys(self._lanes, False)
        # the threads that carry jobs to workers (one per worker at most is busy) and start workers
        self._executor = ThreadPoolExecutor(max_workers=sum(self._lanes.values()) + 2, thread_name_prefix="pool")
        self.stats = {"jobs": 0, "timeouts": 0, "crashes": 0, "recycled": 0, "retries": 0, "busy": 0}
        clean_stale_temp_dirs()
        if self.config.first_alone:
            # the others are counted as starting from now, so that early jobs wait for them (*Bounded waits*)
            rest = [lane for lane, count in self._lanes.items() for _ in range(count)][1:]
            for lane in rest:
                self._starting[lane] += 1
            self._spawn("any", then=rest)
        else:
            for lane, count in self._lanes.items():
                for _ in range(count):
                    self._spawn(lane)

    # ------------------------------------------------------------------ workers joining and leaving

    def _spawn(
        self, lane: str, delay: float = 0.0, retire: _Worker | None = None, then: list[str] | None = None
    ) -> None:
        """Start a worker in the background; it joins the pool once ready (retried until it is). ``retire``
        (a worker being recycled) serves on until then and is stopped once the new worker has joined. ``then``:
        the lanes of workers to start once this one is ready (``first_alone``; already counted as starting)."""

        def start_rest() -> None:
            for other in then or ():
                if not self._closed:
                    self._spawn(other)  # counts it as starting again before the count below drops
                with self._lock:
                    self._starting[other] -= 1

        def start() -> None:
            wait = delay
            while not self._closed:
                if wait:
                    time.sleep(wait)
                try:
                    w = _Worker(self._ctx, self.config.memory_limit_mb, self._run, self._warm_up, lane)
                except Exception:  # noqa: BLE001 - no process could be started: try again later
                    log.exception("could not start a %s worker", lane)
                    wait = min(30.0, max(1.0, 2 * wait))
                    continue
                if self._await_start(w):
                    with self._lock:
                        self._starting[lane] -= 1
                        self._ever_ready[lane] = True
                        idle_old = retire if retire is not None and retire in self._idle else None
                        if idle_old is not None:
                            self._idle.remove(idle_old)
                        if retire is not None:
                            retire.retired = True  # a busy one is stopped when its job ends (``_release``)
                    start_rest()
                    self._release(w)
                    if idle_old is not None:
                        idle_old.stop()
                    return
                w.kill()
                wait = min(30.0, max(1.0, 2 * wait))
            with self._lock:
                self._starting[lane] -= 1
            with self._lock:
                for other in then or ():
                    self._starting[other] -= 1  # closed before the first was ready: never started

        with self._lock:
            self._starting[lane] += 1
        threading.Thread(target=start, daemon=True, name=f"pool-start-{lane}").start()

    def _await_start(self, w: _Worker) -> bool:
        """Wait for a starting worker; True once it is ready, False when it failed or hung (then it is killed).

        The rule: a starting worker is never killed for being slow. Each ``startup_timeout`` without its
        "ready" its deadline is extended, as long as the process is alive and used CPU time during that
        window (imports and warm-up on a loaded machine are slow, not stuck). It is given up only when it is
        dead (the process ended, its pipe broke) or has clearly hung: alive but without a tick of CPU time
        through a whole ``startup_timeout`` (where CPU time cannot be read, only a dead start is given up).
        """
        step = self.config.startup_timeout
        cpu = w.cpu_seconds()
        waited = 0.0
        while not self._closed:
            if w.wait_ready(step):
                return not self._closed
            if w.failed:
                if not self._closed:  # a pool closing stops its starting workers: no death to report
                    log.error(
                        "a %s worker died while starting (exit code %s); starting another", w.lane, w.proc.exitcode
                    )
                return False
            waited += step
            now = w.cpu_seconds()
            if cpu is not None and now is not None and now <= cpu:
                log.error("a %s worker used no CPU time in %g s of its start (hung); starting another", w.lane, step)
                return False
            log.warning("a %s worker is still starting after %g s (%s s of CPU); waiting", w.lane, waited, now)
            cpu = now
        return False

    def _replace(self, old: _Worker, *, kill: bool) -> None:
        """Retire ``old`` and start its replacement (started first when ``old`` is stopped gracefully; none when
        one is already starting for it, a recycle)."""
        if kill:
            old.kill()
        if not self._closed and not old.replacing:
            self._spawn(old.lane)
        if not kill:
            old.stop()

    def _release(self, w: _Worker) -> None:
        """Give a ready worker to the first waiter that may use it (cheap jobs first), else keep it idle; a
        retired one (its replacement has joined) is stopped instead."""
        with self._lock:
            if not self._closed and not w.retired:
                for waiter in sorted(self._waiters, key=lambda x: (not x.cheap, x.seq)):
                    if w.lane == "cheap" and not waiter.cheap:
                        continue
                    self._waiters.remove(waiter)
                    waiter.worker = w
                    waiter.wake()
                    return
                self._idle.append(w)
                self._changed.notify_all()
                return
        w.stop()

    def _take(self, cheap: bool) -> _Worker | None:
        """An idle worker for a job (under the lock): the cheap lane first for cheap jobs, never for others."""
        order = ("cheap", "any") if cheap else ("any",)
        for lane in order:
            for w in self._idle:
                if w.lane == lane:
                    self._idle.remove(w)
                    return w
        return None

    def _enqueue(self, cheap: bool, loop: asyncio.AbstractEventLoop | None) -> _Worker | _Waiter:
        if self._closed:
            raise PoolClosed("the worker pool is closed")
        with self._lock:
            got = self._take(cheap)
            if got is not None:
                return got
            if len(self._waiters) >= self.config.max_queue:
                self.stats["busy"] += 1
                busy = PoolBusy(
                    f"every worker is busy and {len(self._waiters)} jobs are waiting (the limit); retry in "
                    f"{self.config.retry_after} s"
                )
                busy.retry_after = self.config.retry_after
                raise busy
            self._seq += 1
            waiter = _Waiter(cheap, self._seq, loop)
            self._waiters.append(waiter)
            return waiter

    def _give_up(self, waiter: _Waiter) -> _Worker | None:
        """Withdraw a waiter; returns the worker it was handed meanwhile, if any."""
        with self._lock:
            if waiter in self._waiters:
                self._waiters.remove(waiter)
                return None
        return waiter.worker

    def _timed_out(self, waited: float) -> PoolBusy:
        self.stats["busy"] += 1
        busy = PoolBusy(f"no worker became free within {waited:.3g} s; retry later")
        busy.retry_after = self.config.retry_after
        return busy

    def _wait_left(self, cheap: bool, waited: float, deadline: float) -> float:
        """Seconds more a job may wait for a worker after ``waited``: up to ``queue_timeout``, or up to the job's
        own ``deadline`` while a worker it may use is starting (see the module's *Bounded waits*)."""
        limit = self.config.queue_timeout
        with self._lock:
            starting = self._starting["any"] + (self._starting["cheap"] if cheap else 0)
            never = not self._ever_ready["any"] and not (cheap and self._ever_ready["cheap"])
        if starting:
            limit = max(limit, deadline)
            if never:  # a fresh pool: no worker has been ready yet (the kernels compiling on a fresh machine)
                limit = max(limit, self.config.first_start_wait)
        return limit - waited

    def _acquire(self, cheap: bool, deadline: float) -> _Worker:
        got = self._enqueue(cheap, None)
        if isinstance(got, _Worker):
            return got
        t0 = time.monotonic()
        while (left := self._wait_left(cheap, time.monotonic() - t0, deadline)) > 0 and not got.wait_sync(left):
            pass
        w = self._give_up(got)
        if w is None:
            raise self._timed_out(time.monotonic() - t0)
        return w

    async def _aacquire(self, cheap: bool, deadline: float) -> _Worker:
        got = self._enqueue(cheap, asyncio.get_running_loop())
        if isinstance(got, _Worker):
            return got
        t0 = time.monotonic()
        try:
            while (left := self._wait_left(cheap, time.monotonic() - t0, deadline)) > 0:
                if await got.wait_async(left):
                    break
        except BaseException:  # cancelled (the client went away): hand a worker given meanwhile back
            w = self._give_up(got)
            if w is not None:
                self._release(w)
            raise
        w = self._give_up(got)
        if w is None:
            raise self._timed_out(time.monotonic() - t0)
        return w

    # ------------------------------------------------------------------ one job on one worker

    def _execute(self, w: _Worker, name: str, kwargs: dict[str, Any], deadline: float) -> Any:
        """Hand the job to ``w`` and wait for its answer; ``_RETRY`` when ``w`` was dead before the job."""
        if not w.alive():
            log.warning("worker %s was found dead before %s; replaced", w.proc.pid, name)
            self.stats["crashes"] += 1
            self._replace(w, kill=True)
            return _RETRY
        info = JOB_INFO.get()
        if info is not None:
            info["worker_pid"] = w.proc.pid
            info["job"] = name
        start = time.monotonic()
        try:
            w.conn.send((name, kwargs))
        except (OSError, BrokenPipeError):
            self.stats["crashes"] += 1
            self._replace(w, kill=True)
            return _RETRY
        except BaseException:  # the arguments do not pickle: the worker is untouched
            self._release(w)
            raise
        started = False
        while True:
            left = deadline - (time.monotonic() - start)
            if left <= 0 or not w.conn.poll(left):
                self.stats["timeouts"] += 1
                self._replace(w, kill=True)
                raise JobTimeout(f"the job did not finish within {deadline:g} s; it was stopped")
            try:
                tag, payload, rss = w.conn.recv()
            except (EOFError, OSError) as exc:
                self.stats["crashes"] += 1
                w.proc.join(timeout=2)
                code = w.proc.exitcode
                self._replace(w, kill=True)
                if not started:
                    log.warning("worker died before it received %s (exit code %s); run again", name, code)
                    return _RETRY
                log.error("worker crashed during %s (exit code %s)", name, code)
                crashed = WorkerCrashed(
                    f"the geometry kernel crashed while running {name} (exit code {code}); the worker was replaced"
                )
                crashed.exitcode = code
                raise crashed from exc
            if tag == "started":
                started = True
                continue
            break
        self.stats["jobs"] += 1
        w.jobs += 1
        w.rss_mb = rss
        log.debug("job %s took %.1f ms", name, 1e3 * (time.monotonic() - start))
        if not w.replacing and (w.jobs >= self.config.max_jobs or rss > self.config.max_rss_mb):
            # recycled: the replacement starts now and ``w`` serves on until it has joined
            self.stats["recycled"] += 1
            w.replacing = True
            if not self._closed:
                self._spawn(w.lane, retire=w)
        self._release(w)
        if tag == "err":
            raise payload
        return payload

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any:
        """Run job ``name`` with ``kwargs`` in a worker (blocking); re-raise its domain errors here.

        Raises:
            JobTimeout: the deadline passed (the worker was killed).
            WorkerCrashed: the worker died during the job.
            PoolBusy: the queue is full, or no worker became free within ``queue_timeout`` (within the
                deadline while a worker the job may use was starting).
            PoolClosed: the pool is closed.
            SurfbridgeError: whatever the job raised on purpose (e.g. InvalidInput).
        """
        deadline = self.config.job_timeout if timeout is None else timeout
        for attempt in range(sum(self._lanes.values()) + 1):  # each dead worker found is replaced
            out = self._execute(self._acquire(cheap, deadline), name, kwargs, deadline)
            if out is not _RETRY:
                return out
            self.stats["retries"] += attempt == 0
        raise PoolClosed("every worker tried was gone before the job started; try again")

    async def arun(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any:
        """``run`` for the event loop: the wait for a worker holds no thread; the job's pipe is watched by one
        of the pool's own threads (one per busy worker).

        Raises:
            The errors of ``run``.
        """
        deadline = self.config.job_timeout if timeout is None else timeout
        loop = asyncio.get_running_loop()
        for attempt in range(sum(self._lanes.values()) + 1):  # each dead worker found is replaced
            w = await self._aacquire(cheap, deadline)
            ctx = contextvars.copy_context()
            out = await loop.run_in_executor(self._executor, ctx.run, self._execute, w, name, kwargs, deadline)
            if out is not _RETRY:
                return out
            self.stats["retries"] += attempt == 0
        raise PoolClosed("every worker tried was gone before the job started; try again")

    def wait_ready(self, timeout: float = 120.0) -> None:
        """Block until every worker has started and is idle (used at start-up and in tests)."""
        end = time.monotonic() + timeout
        total = sum(self._lanes.values())
        with self._lock:
            while len(self._idle) < total and not self._closed:
                left = end - time.monotonic()
                if left <= 0:
                    break
                self._changed.wait(left)

    def close(self) -> None:
        with self._lock:
            self._closed = True
            idle, self._idle = self._idle, []
            waiters, self._waiters = self._waiters, []
        for waiter in waiters:
            waiter.wake()
        for w in idle:
            w.stop()
        self._executor.shutdown(wait=False)

    def worker_pids(self, lane: str = "any") -> list[int]:
        """PIDs of the idle workers of ``lane`` (diagnostics and tests)."""
        with self._lock:
            return [int(w.proc.pid or 0) for w in self._idle if w.lane == lane]

    def snapshot(self) -> dict[str, Any]:
        """The pool's state now, read under the lock and changing nothing (metrics, readiness): ``closed``
        (0/1), ``idle`` workers, ``waiting`` jobs, ``workers`` configured in all, ``lanes`` (lane -> count),
        ``jobs`` done so far."""
        with self._lock:
            return {
                "closed": int(self._closed),
                "idle": len(self._idle),
                "waiting": len(self._waiters),
                "workers": sum(self._lanes.values()),
                "lanes": dict(self._lanes),
                "jobs": self.stats["jobs"],
            }


class InlinePool:
    """The same interface without isolation: jobs run in the calling process (``workers = 0``)."""

    def __init__(self, run: Runner) -> None:
        self._run = run
        self.stats = {"jobs": 0, "timeouts": 0, "crashes": 0, "recycled": 0}

    def run(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any:
        self.stats["jobs"] += 1
        return self._run(name, kwargs)

    async def arun(self, name: str, kwargs: dict[str, Any], timeout: float | None = None, cheap: bool = False) -> Any:
        """``run`` in a thread of the event loop's executor (the event loop never runs the job)."""
        loop = asyncio.get_running_loop()
        ctx = contextvars.copy_context()
        return await loop.run_in_executor(None, ctx.run, self.run, name, kwargs, timeout, cheap)

    def wait_ready(self, timeout: float = 0.0) -> None:
        return None

    def snapshot(self) -> dict[str, Any]:
        """``WorkerPool.snapshot``'s figures: no workers, never waiting, always ready."""
        return {"closed": 0, "idle": 0, "waiting": 0, "workers": 0, "lanes": {}, "jobs": self.stats["jobs"]}

    def close(self) -> None:
        return None
