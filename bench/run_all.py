"""Every comparison of bench/ in one run, written to docs/benchmarks.md.

    .venv/bin/pip install -e ".[bench]" && .venv/bin/python bench/run_all.py [--quick] [--only evaluate,mesh,load]

Runs, in this order and in one process tree so that the ratios come from the same run:
``bench/evaluate.py`` (surfbridge's evaluator vs OCCT from Python, OCCT in C++ where g++ and OCCT's
headers are installed, splipy and geomdl from the ``bench`` extra), ``bench/mesh.py`` (the native certified
mesher vs BRepMesh at the same measured deviation), ``bench/load.py`` (the service on loopback:
throughput and p50/p99 latency at concurrency 1, 8 and 32) and ``bench/http_arrow.py`` (the HTTP edge's
Arrow and JSON answers against the library). Each module's ``run(quick)`` returns its
rows; this script writes one section per module into ``docs/benchmarks.md`` (other sections, such as
the pyramid one written by ``bench/pyramid.py``, are kept) together with the machine and versions.
BLAS and OpenMP are pinned to one thread (parallelism is by process). ``--quick`` runs smaller
counts (a smoke run, not figures to quote).
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import sys
import time
from importlib import metadata
from pathlib import Path
from types import ModuleType
from typing import Any

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("MKL_NUM_THREADS", "1")

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "bench"
sys.path.insert(0, str(BENCH))  # the bench modules share bench/reference.py
#: section heading -> (module file, one-paragraph description)
SECTIONS: dict[str, tuple[str, str]] = {
    "evaluate": (
        "## Evaluation",
        "The reference surface of the performance issue (bicubic rational NURBS, 20 × 20 poles): 1M points on a "
        "1000 × 1000 grid, 1M scattered parameters, and grid points + first derivatives + unit normals. "
        "`surfbridge, service worker memory`: the same calls in a process with the workers' allocator setting "
        "(freed memory stays mapped). `OCCT in C++`: bench/occt_cpp/surface_eval.cpp, built with g++ against "
        "the system's OCCT (Debian's libocct-foundation-dev and libocct-modeling-data-dev), every point "
        "through GeomAdaptor_Surface. `ratio` is the implementation's median over surfbridge's median for "
        "the same workload, same run (above 1: surfbridge is faster).",
    ),
    "mesh": (
        "## Meshing",
        "The native certified mesher against OCCT's BRepMesh. `bound` is the deviation the native mesher "
        "guarantees; `measured` is the deviation measured independently by dense sampling of every triangle "
        "against the exact surface (the same measurement for both meshers).",
    ),
    "load": (
        "## Service load",
        "`surfbridge serve` on 127.0.0.1 with its worker pool, driven from a second process; bounded request "
        "counts; throughput in requests per second and latency percentiles in milliseconds.",
    ),
    "http_arrow": (
        "## HTTP edge, in the run of every bench",
        "bench/http_arrow.py's rows (the analysis and the stage-by-stage breakdown are in the section HTTP edge): "
        "the 1000 × 1000 grid with first derivatives and normals answered in Arrow, the 577 × 577 JSON grid, 10⁶ "
        "scattered params uploaded in Arrow, against the library in this process; the server's and the worker's "
        "peak memory for the 10⁶-point answer.",
    ),
}


def _load(name: str) -> ModuleType:
    path = BENCH / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"bench_{name}", path)
    if spec is None or spec.loader is None:
        raise ImportError(path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def _version(dist: str) -> str:
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        return "not installed"


def machine() -> list[str]:
    """The machine and the versions, as markdown list items."""
    cpu = platform.processor() or "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        from surfbridge.converters import occt

        occt_v = occt.occt_version()
    except Exception as exc:  # pragma: no cover - reported, not fatal
        occt_v = f"unavailable ({exc})"
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    dists = ("numpy", "numba", "build123d", "cadquery-ocp", "splipy", "geomdl", "fastapi", "uvicorn")
    return [
        f"- machine: {cpu}, {os.cpu_count()} logical CPUs, {platform.system()} {platform.machine()}; "
        f"load average {load:.2f} when the run started (the machine is shared)",
        f"- Python {platform.python_version()}, OCCT {occt_v}; " + ", ".join(f"{d} {_version(d)}" for d in dists),
        f"- threads: OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')}, "
        f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}, "
        f"NUMBA_NUM_THREADS={os.environ.get('NUMBA_NUM_THREADS', 'default')}",
        f"- date: {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}",
    ]


def _fmt(value: Any) -> str:
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, float):
        if value != value:  # NaN: not measured
            return "—"
        if value == 0.0:
            return "0"
        if abs(value) >= 1e5 or abs(value) < 1e-3:
            return f"{value:.3g}"
        return f"{value:.4g}"
    return str(value)


def with_ratios(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Add ``ratio`` = median / surfbridge's median of the same workload (rows with workload + median_s)."""
    ours: dict[str, float] = {}
    for r in rows:
        if str(r.get("implementation", "")).startswith("surfbridge") and "median_s" in r:
            ours.setdefault(str(r["workload"]), float(r["median_s"]))
    out = []
    for r in rows:
        r = dict(r)
        base = ours.get(str(r.get("workload")))
        if base and "median_s" in r and r.get("median_s") is not None:
            r["ratio"] = float(r["median_s"]) / base
        out.append(r)
    return out


def table(rows: list[dict[str, Any]]) -> list[str]:
    """Rows of dicts as a markdown table; ``*_s`` columns are shown in milliseconds as ``*_ms``."""
    if not rows:
        return ["(no rows)"]
    keys: list[str] = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    head = [k[:-2] + "_ms" if k.endswith("_s") else k for k in keys]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        cells = []
        for k in keys:
            v = r.get(k, "")
            if k.endswith("_s") and isinstance(v, int | float):
                v = float(v) * 1e3
            cells.append(_fmt(v) if v != "" else "")
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def replace_section(path: Path, heading: str, text: str, first: bool = False) -> None:
    """Put ``text`` (starting with ``heading``) in place of that section of ``path``, or add it: at the end,
    or right after the title when ``first``."""
    old = path.read_text(encoding="utf-8") if path.exists() else "# Benchmarks\n\n"
    lines = old.splitlines(keepends=True)
    start = next((i for i, line in enumerate(lines) if line.rstrip("\n") == heading), None)
    if start is None and first:
        at = next((i for i, line in enumerate(lines) if line.startswith("## ")), len(lines))
        path.write_text("".join(lines[:at]) + text + "\n" + "".join(lines[at:]), encoding="utf-8")
        return
    if start is None:
        body = old if old.endswith("\n\n") else old.rstrip("\n") + "\n\n"
        path.write_text(body + text, encoding="utf-8")
        return
    end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
    tail = "".join(lines[end:])
    path.write_text("".join(lines[:start]) + text + ("\n" + tail if tail else ""), encoding="utf-8")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="small counts: a smoke run, not figures to quote")
    ap.add_argument("--only", default=",".join(SECTIONS), help="comma-separated: " + ", ".join(SECTIONS))
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "benchmarks.md")
    a = ap.parse_args()
    wanted = [w.strip() for w in a.only.split(",") if w.strip()]
    unknown = [w for w in wanted if w not in SECTIONS]
    if unknown:
        ap.error(f"unknown section(s): {', '.join(unknown)}")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    only = "" if wanted == list(SECTIONS) else f" --only {','.join(wanted)}"
    command = ".venv/bin/python bench/run_all.py" + (" --quick" if a.quick else "") + only
    replace_section(
        a.out,
        "## Machine",
        "\n".join(["## Machine", "", *machine(), f"- command: `{command}`", ""]) + "\n",
        first=True,
    )
    for name in wanted:
        heading, about = SECTIONS[name]
        t0 = time.perf_counter()
        print(f"[bench] {name} ...", flush=True)
        module = _load(name)
        rows = module.rows(a.quick) if hasattr(module, "rows") else module.run(a.quick)
        if name == "evaluate":
            rows = with_ratios(rows)
        took = time.perf_counter() - t0
        text = "\n".join([heading, "", about, "", *table(rows), "", f"({took:.0f} s for this section)", ""]) + "\n"
        replace_section(a.out, heading, text)
        sys.stdout.write(text)
        sys.stdout.flush()
    print(f"[bench] wrote {a.out}")


if __name__ == "__main__":
    main()
