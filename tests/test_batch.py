"""``surfbridge batch``: one report line per input in input order, exact outputs, exit codes, resumption, and the
same batch on a real Dask cluster (LocalCluster with worker processes) with a worker killed mid-batch."""

from __future__ import annotations

import json
import os
import shutil
import threading
import time
from pathlib import Path

import pytest

from surfbridge import example
from surfbridge.service import cli
from surfbridge.service.batch import REPORT, Options, collect, run_batch

GOOD = ("torus_7", "nurbs_wave", "bilinear_saddle")


def _folder(root: Path, names: tuple[str, ...] = GOOD) -> Path:
    folder = root / "in"
    folder.mkdir()
    for n in names:
        (folder / f"{n}.json").write_text(json.dumps(example(n)))
    (folder / "degree0.json").write_text(json.dumps({"kind": "bezier", "poles": [[[0, 0, 0]]]}))
    (folder / "garbled.json").write_text("{not json")
    return folder


def _report(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / REPORT).read_text().splitlines()]


def test_local_batch_report_outputs_exit_code_and_resume(tmp_path: Path) -> None:
    folder = _folder(tmp_path)
    out = tmp_path / "out"
    items = collect(str(folder))
    assert [i.id for i in items] == sorted([*GOOD, "degree0", "garbled"])
    code, records = run_batch(items, out, Options(formats=("step", "stl"), check=True), jobs=2, progress=False)
    assert code == cli.EXIT_INVALID
    lines = _report(out)
    assert [r["id"] for r in lines] == [i.id for i in items]  # one line per input, in input order
    by_id = {r["id"]: r for r in lines}
    assert by_id["degree0"]["status"] == "invalid" and by_id["degree0"]["code"] == "degree_out_of_range"
    assert by_id["degree0"]["field"] == "surface.poles" and by_id["degree0"]["outputs"] == []
    assert by_id["garbled"]["code"] == "invalid_json" and by_id["garbled"]["field"] == "spec"
    for n in GOOD:
        r = by_id[n]
        assert r["status"] == "ok" and r["check"]["passed"] is True, r
        assert r["check"]["max_point_deviation"] < 1e-9 and r["seconds"] > 0
        assert r["outputs"] == [f"{n}.step", f"{n}.stl"]
        assert (out / f"{n}.step").read_bytes().startswith(b"ISO-10303-21")
        assert (out / f"{n}.stl").stat().st_size > 84  # a binary STL with triangles
    # resumed: the done items are skipped (their files untouched), the failed ones run again
    stamps = {p.name: p.stat().st_mtime_ns for p in out.iterdir() if p.name != REPORT}
    code2, again = run_batch(items, out, Options(formats=("step", "stl"), check=True), jobs=1, progress=False)
    assert code2 == cli.EXIT_INVALID
    assert [r.get("skipped", False) for r in again] == [i.id in GOOD for i in items]
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir() if p.name != REPORT} == stamps
    assert [r["id"] for r in _report(out)] == [i.id for i in items]


def test_cli_batch_jsonl_exit_codes(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    jsonl = tmp_path / "items.jsonl"
    jsonl.write_text(
        json.dumps({"id": "wave", "surface": example("nurbs_wave")}) + "\n" + json.dumps(example("torus_7")) + "\n"
    )
    out = tmp_path / "out"
    assert cli.main(["batch", str(jsonl), "-o", str(out), "--formats", "stl", "-j", "1", "--no-progress"]) == 0
    assert [r["id"] for r in _report(out)] == ["wave", "items-00002"]
    assert "2 ok" in capsys.readouterr().out
    assert cli.main(["batch", str(jsonl), "-o", str(out), "--formats", "nope"]) == cli.EXIT_INVALID
    assert "[unknown_format]" in capsys.readouterr().err


@pytest.mark.slow
def test_dask_cluster_with_a_worker_killed_mid_batch_matches_local(tmp_path: Path) -> None:
    """A real LocalCluster (2 worker processes): one worker is killed once the first item is reported; every item
    is reported exactly once, with the statuses and the STL bytes of the local run."""
    distributed = pytest.importorskip("distributed")
    names = ("torus_7", "nurbs_wave", "bilinear_saddle", "sphere_octant", "hemisphere", "twist_net", "torus_9")
    folder = _folder(tmp_path, names)
    items = collect(str(folder))
    options = Options(formats=("stl",), check=True)
    local_out = tmp_path / "local"
    local_code, local = run_batch(items, local_out, options, jobs=2, progress=False)

    dask_out = tmp_path / "dask"
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    killed: list[int] = []
    try:
        with distributed.Client(cluster) as client:
            pids = sorted(client.run(os.getpid).values())

            def kill_one() -> None:
                end = time.monotonic() + 600
                while time.monotonic() < end:
                    report = dask_out / REPORT
                    if report.is_file() and report.read_text().strip():
                        os.kill(pids[0], 9)
                        killed.append(pids[0])
                        return
                    time.sleep(0.05)

            killer = threading.Thread(target=kill_one, daemon=True)
            killer.start()
            code, records = run_batch(items, dask_out, options, scheduler=cluster.scheduler_address, progress=False)
            killer.join(5)
    finally:
        cluster.close()
    assert killed, "no worker was killed"
    assert code == local_code == cli.EXIT_INVALID
    lines = _report(dask_out)
    assert [r["id"] for r in lines] == [i.id for i in items]  # each item exactly once, in input order
    assert [r["status"] for r in lines] == [r["status"] for r in local]
    assert [r.get("code") for r in lines] == [r.get("code") for r in local]
    for r in lines:
        for name in r["outputs"]:
            assert (dask_out / name).read_bytes() == (local_out / name).read_bytes(), name
        if "check" in r:
            assert r["check"]["passed"] is True
    assert not [p for p in dask_out.iterdir() if p.name.endswith(".part")]
    shutil.rmtree(tmp_path, ignore_errors=True)
