"""``surfbridge batch`` scaling: the local process pool at -j 1 and -j 2, a Dask LocalCluster with 1 and 2
worker processes, the memory over the items, and the per-item overhead of Dask against the local pool.

    .venv/bin/python bench/batch_scaling.py [--items 1000] [--jobs 1,2] [--dask 1,2] [--formats step,stl]

The input is a JSONL file of ``--items`` built-in example surfaces (every example in turn, the same list for
every run), converted to ``--formats`` with ``--check``, into a fresh output folder per run. Each run is the
real command (``surfbridge batch IN -o OUT --check -j N --no-progress``, or ``--scheduler`` with the address of
a ``dask.distributed.LocalCluster(n_workers=N, threads_per_worker=1, processes=True)`` started here). The
resident memory of the command's whole process tree (and of the cluster's workers) is sampled from /proc
every 0.25 s, so that the memory can be read at 10 %, 50 % and the end of the run's time (the items run at an even
pace: the examples in turn). Every run's report must list every item done (else the run is marked failed).

``run(quick)`` returns the rows: mode, workers, items, seconds, items_per_s, speedup (against the same mode
with 1 worker), rss_mb_at_10/50/100 (%), failed.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
SURFBRIDGE = Path(sys.executable).parent / "surfbridge"


def write_input(path: Path, items: int) -> None:
    """``items`` example surfaces as JSONL (``{"id", "surface"}``)."""
    from surfbridge.converters.examples import EXAMPLES, example

    names = sorted(EXAMPLES)
    with path.open("w") as fh:
        for i in range(items):
            name = names[i % len(names)]
            fh.write(json.dumps({"id": f"{i:05d}-{name}", "surface": example(name)}) + "\n")


def _tree(pid: int) -> list[int]:
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        out.append(p)
        try:
            kids = Path(f"/proc/{p}/task/{p}/children").read_text().split()
        except OSError:
            continue
        todo += [int(k) for k in kids]
    return out


def _rss_mb(pids: list[int]) -> float:
    total = 0
    for p in pids:
        try:
            for line in Path(f"/proc/{p}/status").read_text().splitlines():
                if line.startswith("VmRSS:"):
                    total += int(line.split()[1])
        except OSError:
            pass
    return total / 1024


def one_run(
    src: Path, items: int, formats: str, jobs: int, scheduler: str | None, extra_pids: list[int]
) -> dict[str, Any]:
    out = Path(tempfile.mkdtemp(prefix="surfbridge-batch-bench-"))
    cmd = [str(SURFBRIDGE), "batch", str(src), "-o", str(out), "--formats", formats, "--check", "--no-progress"]
    cmd += ["--scheduler", scheduler] if scheduler else ["-j", str(jobs)]
    samples: list[tuple[int, float]] = []
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    stop = threading.Event()

    def sample() -> None:
        while not stop.wait(0.25):
            pids = _tree(proc.pid) + [q for p in extra_pids for q in _tree(p)]
            samples.append((time.monotonic() - t0, _rss_mb(pids)))

    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    code = proc.wait()
    seconds = time.monotonic() - t0
    stop.set()
    sampler.join()
    lines = [json.loads(x) for x in (out / "report.jsonl").read_text().splitlines() if x.strip()]
    ok = sum(1 for x in lines if x.get("status") == "ok")
    shutil.rmtree(out, ignore_errors=True)

    def at(share: float) -> float | None:  # the report is written at the end: by the share of the run's time
        got = [rss for when, rss in samples if when >= share * seconds - 0.5]
        return round(got[0], 1) if got else (round(samples[-1][1], 1) if samples else None)

    return {
        "mode": "dask" if scheduler else "local",
        "workers": jobs,
        "items": items,
        "seconds": round(seconds, 2),
        "items_per_s": round(items / seconds, 3),
        "rss_mb_at_10": at(0.1),
        "rss_mb_at_50": at(0.5),
        "rss_mb_at_100": at(1.0),
        "exit_code": code,
        "done": ok,
        "failed": ok != items,
    }


def run(
    quick: bool = False,
    items: int = 1000,
    jobs: tuple[int, ...] = (1, 2),
    dask: tuple[int, ...] = (1, 2),
    formats: str = "step,stl",
) -> list[dict[str, Any]]:
    items = 40 if quick else items
    rows: list[dict[str, Any]] = []
    work = Path(tempfile.mkdtemp(prefix="surfbridge-batch-in-"))
    try:
        src = work / "items.jsonl"
        write_input(src, items)
        for j in jobs:
            rows.append(one_run(src, items, formats, j, None, []))
            print(json.dumps(rows[-1]), flush=True)
        if dask:
            from dask.distributed import LocalCluster

            for n in dask:
                with LocalCluster(n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
                    pids = [int(w.process.pid) for w in cluster.workers.values() if w.process is not None]
                    rows.append(one_run(src, items, formats, n, cluster.scheduler_address, pids))
                    rows[-1]["workers"] = n
                    print(json.dumps(rows[-1]), flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    base = {r["mode"]: r["seconds"] for r in rows if r["workers"] == 1}
    for r in rows:
        if r["mode"] in base:
            r["speedup"] = round(base[r["mode"]] / r["seconds"], 2)
    local1 = next((r for r in rows if r["mode"] == "local" and r["workers"] == 1), None)
    dask1 = next((r for r in rows if r["mode"] == "dask" and r["workers"] == 1), None)
    if local1 and dask1:
        dask1["overhead_ms_per_item"] = round(1e3 * (dask1["seconds"] - local1["seconds"]) / items, 1)
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--items", type=int, default=1000)
    parser.add_argument("--jobs", default="1,2")
    parser.add_argument("--dask", default="1,2", help="LocalCluster worker counts ('' for none)")
    parser.add_argument("--formats", default="step,stl")
    args = parser.parse_args()
    ints = lambda s: tuple(int(x) for x in s.split(",") if x.strip())  # noqa: E731
    rows = run(items=args.items, jobs=ints(args.jobs), dask=ints(args.dask), formats=args.formats)
    print("summary")
    for r in rows:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
