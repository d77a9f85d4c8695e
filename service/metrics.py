"""Prometheus metrics of one app (``/metrics``) and its readiness (``/readyz``).

Each app has its own registry (``Metrics``, on ``app.state.metrics``), so that several apps in one process
(the tests) never share counters. What is measured:

- ``surfbridge_requests_total{method, route, status}`` and ``surfbridge_request_seconds{method, route}``: every
  HTTP request, by its route template (``/v1/export/{format}``, never the raw path: bounded labels;
  ``unmatched`` for paths no route serves);
- ``surfbridge_problems_total{code}``: problem+json answers by their ``code`` (refusals, timeouts, crashes);
- read from the pool at each scrape: ``surfbridge_queue_depth`` (jobs waiting for a worker),
  ``surfbridge_workers_idle``, ``surfbridge_workers{lane}`` (the configured workers),
  ``surfbridge_workers_ready`` (1 once the pool is ready), ``surfbridge_jobs_total{outcome}`` (``done``,
  ``timeout``, ``crash``, ``recycled``, ``retried``, ``refused_busy``).

Readiness (``ready``): the pool exists (the lifespan made it, with the kernels compiled or loaded) and every
configured worker has started once, or a job has already been served. It never blocks.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

from prometheus_client import CollectorRegistry, Counter, Histogram, generate_latest
from prometheus_client.core import CounterMetricFamily, GaugeMetricFamily
from prometheus_client.registry import Collector

__all__ = ["Metrics", "record_request", "CONTENT_TYPE", "ready"]

#: the text exposition format's media type.
CONTENT_TYPE = "text/plain; version=0.0.4; charset=utf-8"

#: latency buckets, seconds: from a cached example (~1 ms) to a long mesh or import (a minute).
BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0, 30.0, 60.0, 120.0)

#: pool.stats key -> the ``outcome`` label of ``surfbridge_jobs_total``.
_OUTCOMES = {
    "jobs": "done",
    "timeouts": "timeout",
    "crashes": "crash",
    "recycled": "recycled",
    "retries": "retried",
    "busy": "refused_busy",
}


def ready(app: Any) -> bool:
    """True when the app's pool is up: made by the lifespan, and every worker started once (or a job done)."""
    pool = getattr(app.state, "pool", None)
    if pool is None:
        return False
    snapshot = getattr(pool, "snapshot", None)
    if snapshot is None:
        return True
    state: dict[str, int] = snapshot()
    if state["closed"]:
        return False
    if state["idle"] >= state["workers"] or state["jobs"] > 0:
        app.state.workers_ready = True
    return bool(getattr(app.state, "workers_ready", False))


class _PoolCollector(Collector):
    """The pool's figures, read at each scrape (the pool's own counters, never copied)."""

    def __init__(self, app: Any) -> None:
        self._app = app

    def collect(self) -> Iterator[Any]:
        pool = getattr(self._app.state, "pool", None)
        stats: dict[str, int] = dict(getattr(pool, "stats", {}) or {})
        snapshot = pool.snapshot() if pool is not None and hasattr(pool, "snapshot") else {}
        queue = GaugeMetricFamily("surfbridge_queue_depth", "jobs waiting for a worker")
        queue.add_metric([], float(snapshot.get("waiting", 0)))
        yield queue
        idle = GaugeMetricFamily("surfbridge_workers_idle", "started workers waiting for a job")
        idle.add_metric([], float(snapshot.get("idle", 0)))
        yield idle
        lanes = GaugeMetricFamily("surfbridge_workers", "configured worker processes by lane", labels=["lane"])
        for lane, count in dict(snapshot.get("lanes", {})).items():
            lanes.add_metric([str(lane)], float(count))
        yield lanes
        busy = GaugeMetricFamily("surfbridge_workers_busy", "workers running a job now (configured - idle)")
        busy.add_metric([], float(max(0, int(snapshot.get("workers", 0)) - int(snapshot.get("idle", 0)))))
        yield busy
        is_ready = GaugeMetricFamily("surfbridge_workers_ready", "1 once the worker pool is ready (/readyz)")
        is_ready.add_metric([], 1.0 if ready(self._app) else 0.0)
        yield is_ready
        jobs = CounterMetricFamily("surfbridge_jobs", "pool jobs by outcome", labels=["outcome"])
        for key, outcome in _OUTCOMES.items():
            jobs.add_metric([outcome], float(stats.get(key, 0)))
        yield jobs


class Metrics:
    """One app's registry: request counters and latencies (``observe``) and the pool's figures."""

    def __init__(self, app: Any) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        self.requests = Counter(
            "surfbridge_requests",
            "HTTP requests by route template and status",
            ["method", "route", "status"],
            registry=self.registry,
        )
        self.latency = Histogram(
            "surfbridge_request_seconds",
            "HTTP request latency by route template, seconds",
            ["method", "route"],
            buckets=BUCKETS,
            registry=self.registry,
        )
        self.problems = Counter(
            "surfbridge_problems", "problem+json answers by code", ["code"], registry=self.registry
        )
        self.registry.register(_PoolCollector(app))

    def observe(self, method: str, route: str, status: int, seconds: float, problem_code: str | None) -> None:
        """Count one finished request."""
        self.requests.labels(method, route, str(status)).inc()
        self.latency.labels(method, route).observe(seconds)
        if problem_code:
            self.problems.labels(problem_code).inc()

    def exposition(self) -> bytes:
        """The registry in Prometheus' text format."""
        return generate_latest(self.registry)


def record_request(scope: Any, status: int, started: float, problem_code: str | None) -> None:
    """Count the request of ``scope`` (an ASGI HTTP scope after routing) in its app's ``Metrics``, if any.

    The route label is the matched route's template, ``unmatched`` when no route matched. Never raises.
    """
    app = scope.get("app")
    metrics = getattr(getattr(app, "state", None), "metrics", None)
    if not isinstance(metrics, Metrics):
        return
    route = scope.get("route")
    template = getattr(route, "path_format", None) or getattr(route, "path", None) or "unmatched"
    try:
        metrics.observe(str(scope.get("method", "")), str(template), status, time.monotonic() - started, problem_code)
    except (ValueError, TypeError):  # pragma: no cover - a label the client cannot influence
        pass
