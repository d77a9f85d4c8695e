"""Models: import of real files and export back to STEP, against OCCT's own reader and writer.

    .venv/bin/python bench/models.py [--quick] [--repeat 7] [--files DIR]

For each real file of ``../shared/realworld/`` (or ``--files``): ``read_model`` (surfbridge: OCCT reads
the file, the whole shape is converted by NurbsConvert, every face becomes a B-spline surface with its
loops, bodies with names and colors) against OCCT's plain ``STEPControl_Reader`` / ``IGESControl_Reader``
read and transfer (the floor: OCCT alone, no conversion), then ``model_shape`` + ``write_model`` to STEP
(faces rebuilt from their loops, sewn, checked) against OCCT's ``STEPControl_Writer`` on the shape it read.
Medians with min–max over ``--repeat`` runs, the same process; the ratio is surfbridge over OCCT.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
REALWORLD = Path(os.environ.get("SURFBRIDGE_REALWORLD", ROOT.parent / "shared" / "realworld"))


def _timed(fn: Callable[[], Any], repeat: int) -> tuple[list[float], Any]:
    times, out = [], None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return times, out


def _fmt(ts: list[float]) -> str:
    return f"{1e3 * statistics.median(ts):.1f} ms ({1e3 * min(ts):.1f}–{1e3 * max(ts):.1f})"


def _occt_read(data: bytes, fmt: str) -> Any:
    import tempfile

    from OCP.IGESControl import IGESControl_Reader
    from OCP.STEPControl import STEPControl_Reader

    reader = STEPControl_Reader() if fmt == "step" else IGESControl_Reader()
    with tempfile.NamedTemporaryFile(suffix=f".{fmt}") as f:
        f.write(data)
        f.flush()
        reader.ReadFile(f.name)
    reader.TransferRoots()
    return reader.OneShape()


def _occt_write(shape: Any) -> bytes:
    import io

    from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

    w = STEPControl_Writer()
    w.Transfer(shape, STEPControl_AsIs)
    buf = io.BytesIO()
    w.WriteStream(buf)
    return buf.getvalue()


def run(quick: bool = False, repeat: int = 7, files: Path = REALWORLD) -> list[dict[str, Any]]:
    from surfbridge import occt

    repeat = 2 if quick else repeat
    paths = sorted(p for p in files.glob("*") if p.suffix.lower() in (".stp", ".step", ".igs", ".iges"))
    if quick:
        paths = paths[:3]
    rows = []
    for path in paths:
        data = path.read_bytes()
        fmt = "step" if path.suffix.lower() in (".stp", ".step") else "iges"
        occt.read_model(data, fmt)  # warm: OCCT's first read loads its resources
        t_read, imported = _timed(lambda d=data, f=fmt: occt.read_model(d, f), repeat)
        t_occt_read, shape = _timed(lambda d=data, f=fmt: _occt_read(d, f), repeat)
        model = imported.model
        t_write, _ = _timed(
            lambda m=model, tol=imported.tolerance: occt.write_model(occt.model_shape(m, tol or None), "step"), repeat
        )
        t_occt_write, _ = _timed(lambda s=shape: _occt_write(s), repeat)
        faces = sum(len(b.faces) for b in model.bodies)
        rows.append(
            {
                "file": path.name,
                "faces": faces,
                "failed faces": len(imported.failed_faces),
                "import": _fmt(t_read),
                "OCCT read + transfer": _fmt(t_occt_read),
                "import / OCCT": f"{statistics.median(t_read) / statistics.median(t_occt_read):.2f}",
                "export STEP": _fmt(t_write),
                "OCCT STEP write": _fmt(t_occt_write),
                "export / OCCT": f"{statistics.median(t_write) / statistics.median(t_occt_write):.2f}",
            }
        )
    return rows


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--files", type=Path, default=REALWORLD)
    args = p.parse_args(argv)
    rows = run(args.quick, args.repeat, args.files)
    if not rows:
        print(f"no STEP or IGES files in {args.files}", file=sys.stderr)
        return 1
    keys = list(rows[0])
    print("| " + " | ".join(keys) + " |")
    print("|" + "---|" * len(keys))
    for r in rows:
        print("| " + " | ".join(str(r[k]) for k in keys) + " |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
