"""No leaks: file descriptors of the server and its workers and the temp directory stay flat over mixed requests,
and a crashed worker's private temp root is removed by the supervisor."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from surfbridge.converters import example
from surfbridge.service.app import create_app
from surfbridge.service.settings import Settings

ROUNDS = 20  # x 10 requests


def _fds(pid: int | str = "self") -> int:
    return len(os.listdir(f"/proc/{pid}/fd"))


def _ours() -> set[str]:
    """Everything in the (private) temp directory."""
    return set(os.listdir(tempfile.gettempdir()))


def _worker_roots(pool) -> set[str]:  # type: ignore[no-untyped-def]
    """Temp roots of the pool's idle workers (every worker is idle between requests)."""
    return {os.path.basename(w.temp_root) for w in list(pool._idle)}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    """A live pool whose temp directory (the server's and, through it, the workers' roots) is private to
    this module, so that the counts below are not disturbed by other processes on the machine."""
    saved = tempfile.tempdir
    tempfile.tempdir = str(tmp_path_factory.mktemp("leaks"))
    try:
        with TestClient(create_app(Settings(workers=2, max_jobs_per_worker=100_000))) as c:
            c.app.state.pool.wait_ready()  # type: ignore[attr-defined]
            yield c
    finally:
        tempfile.tempdir = saved


def _mixed_round(c: TestClient, step: bytes, iges: bytes) -> None:
    wave = example("nurbs_wave")
    answers = [
        c.post("/v1/evaluate", json={"surface": wave, "grid": {"nu": 20, "nv": 20}, "derivatives": 1}),
        c.post("/v1/convert", json={"surface": example("sphere_octant")}),
        c.post("/v1/export/step", json={"surface": wave}),
        c.post("/v1/export/iges", json={"surface": wave, "crosscheck": False}),
        c.post("/v1/export/stl", json={"surface": wave, "crosscheck": False}),
        c.post("/v1/import", content=step, headers={"content-type": "model/step"}),
        c.post("/v1/import", files={"file": ("s.igs", iges, "model/iges")}),
        c.post("/v1/evaluate", json={"surface": wave, "params": [[3.0, 0.5]]}),
        c.post("/v1/import", content=step[:-40], headers={"content-type": "model/step"}),
        c.post("/v1/crosscheck", json={"surface": example("twist_net"), "samples": 5, "operations": False}),
    ]
    assert [r.status_code for r in answers] == [200] * 7 + [422, 422, 200], [r.text[:200] for r in answers]


def test_descriptors_and_temp_files_stay_flat(client: TestClient) -> None:
    pool = client.app.state.pool  # type: ignore[attr-defined]
    wave = example("nurbs_wave")
    step = client.post("/v1/export/step", json={"surface": wave, "crosscheck": False}).content
    iges = client.post("/v1/export/iges", json={"surface": wave, "crosscheck": False}).content
    for _ in range(2):  # warm up: lazy imports, thread pools, both workers used
        _mixed_round(client, step, iges)
    pids = pool.worker_pids()
    assert len(pids) == 2
    before = (_fds(), {p: _fds(p) for p in pids}, _ours())
    for _ in range(ROUNDS):
        _mixed_round(client, step, iges)
    assert sorted(pool.worker_pids()) == sorted(pids), "no worker was replaced"
    after = (_fds(), {p: _fds(p) for p in pids}, _ours())
    assert after[0] <= before[0] + 1, (before[0], after[0])
    assert after[1] == before[1]
    assert after[2] == before[2]
    # the temp directory holds the workers' private roots only (two general workers and the cheap lane's),
    # and they are empty (the IGES reader's files were removed)
    roots = _worker_roots(pool)
    assert roots == after[2] and len(roots) == 2 + len(pool.worker_pids("cheap")) == 3
    for name in roots:
        assert list(Path(tempfile.gettempdir(), name).iterdir()) == []


def test_a_crashed_workers_temp_root_is_removed(client: TestClient) -> None:
    pool = client.app.state.pool  # type: ignore[attr-defined]
    before = _worker_roots(pool)
    on_disk = _ours()
    from surfbridge.service.pool import WorkerCrashed

    with pytest.raises(WorkerCrashed):
        pool.run("_selftest", {"mode": "crash"})
    pool.wait_ready()
    roots = _worker_roots(pool)
    assert len(roots) == len(before) == 3 and len(roots - before) == 1
    (gone,) = before - roots
    (new,) = roots - before
    # the crashed worker's root was removed, the replacement's created; nothing else changed
    assert _ours() == (on_disk - {gone}) | {new} == roots
    ok = client.post("/v1/convert", json={"surface": example("nurbs_wave")})
    assert ok.status_code == 200
