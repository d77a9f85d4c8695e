"""Compare on real files: ``/v1/compare``'s job on parts of ``../shared/realworld/``, against their own import
and against an offset copy written by OCCT, in the same run.

    .venv/bin/python bench/compare.py [--files as1-tu-203.stp,io1-ug-214.stp,dm1-id-214.stp] [--samples 9]
        [--offset 1e-3] [--repeat 1] [--out docs/benchmarks.md]

Per file: the file imported as a model (``engine.import_file``) is the definition; the artifact is the file
itself ("own") and, when OCCT's ``BRepOffsetAPI_MakeOffsetShape.PerformBySimple`` offsets the file's shape by
``--offset`` x its size, that copy written to STEP by OCCT ("offset"). ``compare_job`` (what the worker runs:
limits, the artifact's read, both directions) is timed whole, one thread, median of ``--repeat``; the table
gives the points measured each way, points per second (both directions' points over the time), the faces
visited per point on average (artifact -> definition) and the max deviation found (0 for "own"; the offset
for "offset", within the offset's own tolerance). The section "Compare" of ``--out`` is replaced.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMBA_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from surfbridge.converters.ops import compare as cmp  # noqa: E402
from surfbridge.service import engine  # noqa: E402
from surfbridge.service.routes.compare import compare_job  # noqa: E402
from surfbridge.service.settings import Settings  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT.parent / "shared" / "realworld"
HEADING = "## Compare"
FILES = ("as1-tu-203.stp", "io1-ug-214.stp", "dm1-id-214.stp")


def offset_step(data: bytes, distance: float) -> bytes | None:
    """The file's shape offset by ``distance`` (OCCT, ``PerformBySimple``) written to STEP, or None."""
    from OCP.BRepOffsetAPI import BRepOffsetAPI_MakeOffsetShape
    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Reader, STEPControl_Writer

    with tempfile.TemporaryDirectory() as tmp:
        src, dst = Path(tmp) / "in.stp", Path(tmp) / "out.stp"
        src.write_bytes(data)
        rd = STEPControl_Reader()
        rd.ReadFile(str(src))
        rd.TransferRoots()
        shape = rd.OneShape()
        mk = BRepOffsetAPI_MakeOffsetShape()
        try:
            mk.PerformBySimple(shape, distance)
        except Exception:  # noqa: BLE001 - OCCT refuses some shapes: that row is left out
            return None
        if not mk.IsDone():
            return None
        wr = STEPControl_Writer()
        wr.Transfer(mk.Shape(), STEPControl_AsIs)
        wr.Write(str(dst))
        return dst.read_bytes()


def _timed(args: dict[str, Any], repeat: int) -> tuple[float, dict[str, Any]]:
    times, out = [], {}
    for _ in range(repeat):
        t0 = time.process_time()
        out = compare_job(dict(args))
        times.append(time.process_time() - t0)
    return statistics.median(times), out


def run(files: list[str], samples: int, offset: float, repeat: int) -> list[dict[str, Any]]:
    """One row per (file, artifact)."""
    settings = Settings(max_compare_points=10**7)
    rows = []
    for name in files:
        path = CORPUS / name
        data = path.read_bytes()
        model = engine.import_file(data, "step")["model"]
        base = {"surface": None, "model": model, "samples": samples, "format": "step", "settings": settings}
        definition = cmp.faces_of_model(engine.build_model(model))
        lo = np.min([f.lo for f in definition.faces], axis=0)
        hi = np.max([f.hi for f in definition.faces], axis=0)
        size = float(np.linalg.norm(hi - lo))
        arts = [("own", data)]
        off = offset_step(data, offset * size)
        arts.append(("offset", off))
        for label, art in arts:
            if art is None:
                rows.append({"file": name, "artifact": label, "faces": len(definition.faces), "failed": True,
                             "why": "OCCT's offset failed"})
                continue
            try:
                seconds, out = _timed({**base, "data": art}, repeat)
            except Exception as exc:  # noqa: BLE001 - a copy the importer refuses: its row says why
                rows.append({"file": name, "artifact": label, "faces": len(definition.faces), "failed": True,
                             "why": f"{type(exc).__name__}: {str(exc)[:120]}"})
                continue
            n_ad = out["artifact_to_definition"]["count"]
            n_da = out["definition_to_artifact"]["count"]
            rows.append({
                "file": name, "artifact": label, "faces": len(definition.faces),
                "artifact_faces": out["artifact"]["faces"],
                "seconds": seconds, "points_ad": n_ad, "points_da": n_da, "pps": (n_ad + n_da) / seconds,
                "max": out["max"], "offset": offset * size if label == "offset" else 0.0,
                "rms_ad": out["artifact_to_definition"]["rms"], "max_ad": out["artifact_to_definition"]["max"],
            })
            print(rows[-1], file=sys.stderr, flush=True)
    return rows


def markdown(rows: list[dict[str, Any]], samples: int, repeat: int) -> str:
    lines = [
        HEADING, "",
        f"`{' '.join(['.venv/bin/python', 'bench/compare.py', '--samples', str(samples), '--repeat', str(repeat)])}`"
        f" — `compare_job` whole (limits, the artifact's read by OCCT, both directions), CPU seconds, one thread, "
        f"median of {repeat}; {samples} x {samples} samples per face both ways; the definition is the file's own "
        "import; \"offset\" is the file's shape offset by OCCT (`PerformBySimple`, 1e-3 x size) and written to "
        "STEP. OCCT's simple offset leaves out the faces it cannot offset (fewer artifact faces): the definition's "
        "samples on those faces measure to the nearest offset face, so `max deviation` exceeds the offset there, "
        "while the artifact's points (on the offset faces) measure the offset itself (art→def).",
        "",
        "| file | artifact | faces (def / art) | points art→def | points def→art | CPU s | points/s | max deviation"
        " | art→def max / rms | offset |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if r.get("failed"):
            lines.append(f"| {r['file']} | {r['artifact']} | {r['faces']} | {r['why']} | | | | | | |")
            continue
        lines.append(
            f"| {r['file']} | {r['artifact']} | {r['faces']} / {r['artifact_faces']} | {r['points_ad']:,} | "
            f"{r['points_da']:,} | {r['seconds']:.2f} | {r['pps']:,.0f} | {r['max']:.3g} | "
            f"{r['max_ad']:.3g} / {r['rms_ad']:.3g} | {r['offset']:.3g} |"
        )
    return "\n".join(lines) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--files", default=",".join(FILES))
    ap.add_argument("--samples", type=int, default=9)
    ap.add_argument("--offset", type=float, default=1e-3)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--out", type=Path, default=None)
    a = ap.parse_args()
    rows = run(a.files.split(","), a.samples, a.offset, a.repeat)
    text = markdown(rows, a.samples, a.repeat)
    print(text)
    if a.out is not None:
        sys.path.insert(0, str(ROOT / "bench"))
        from run_all import replace_section

        replace_section(a.out, HEADING, text)


if __name__ == "__main__":
    main()
