"""Models: import of real files and export back to STEP, against OCCT's own reader and writer.

    .venv/bin/python bench/models.py [--quick] [--repeat 7] [--files DIR]

For each real file of ``../shared/realworld/`` (or ``--files``): ``read_model`` (surfbridge: OCCT reads
the file, the whole shape is converted by NurbsConvert, every face becomes a B-spline surface with its
loops, bodies with names and colors) against OCCT's plain ``STEPControl_Reader`` / ``IGESControl_Reader``
read and transfer (the floor: OCCT alone, no conversion), then ``model_shape`` + ``write_model`` to STEP
(faces rebuilt from their loops, sewn, checked) against OCCT's ``STEPControl_Writer`` on the shape it read.
Medians with min–max over ``--repeat`` runs, the same process; the ratio is surfbridge over OCCT.

    .venv/bin/python bench/models.py --mesh [--deflection 1e-3] [--repeat 3] [--files DIR]

Meshes instead: the native certified trimmed mesher (``meshing.trimmed.mesh_model``) against BRepMesh on
the built shape (``model_shape``, angular deflection 0.5), at the same linear deflection (x the model's
size), each with its measured deviation: the largest |mesh point - S(its parameters)| over the triangles'
centroids and edge midpoints (the native surface at the mesh's parameters; BRepMesh's (u, v) nodes).
Then the native mesher again at the deflection whose measured deviation is within 3 % of BRepMesh's
from below (geometric bisection on the deflection, ``_matched_deflection``), and the time ratio
BRepMesh / native there.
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


def _deviation(model: Any, parts: list[tuple[int, int, Any, Any, Any]]) -> float:
    """max |T(x) - S(x)| over the centroids and edge midpoints of (body, face, uv, vertices, triangles)."""
    import numpy as np

    worst = 0.0
    for b, f, uv, v, t in parts:
        body = model.bodies[b]
        s = body.faces[f].surface
        m = body.placement
        for ks in ((0, 1, 2), (0, 1), (1, 2), (2, 0)):
            p = uv[t[:, list(ks)]].mean(axis=1)
            x = v[t[:, list(ks)]].mean(axis=1)
            (u0, u1), (v0, v1) = s.domain()
            ref = s.derivatives(np.clip(p[:, 0], u0, u1), np.clip(p[:, 1], v0, v1), 0)[:, 0, 0]
            if m is not None:
                ref = ref @ m[:3, :3].T + m[:3, 3]
            worst = max(worst, float(np.linalg.norm(ref - x, axis=1).max()))
    return worst


def _brepmesh(built: Any, d: float) -> tuple[Any, list[tuple[int, int, Any, Any, Any]]]:
    """BRepMesh on the whole built shape, its triangles per model face with their (u, v) nodes."""
    import numpy as np

    from surfbridge import occt
    from surfbridge.converters.occt.meshing import _explore_faces

    m = occt.mesh(built.shape, d, 0.5)
    owner = []
    for b, bb in enumerate(built.bodies):
        for e in _explore_faces(bb.shape):
            k = next((i for i, topo in enumerate(bb.faces) if e.IsPartner(topo)), None)
            owner.append((b, bb.face_of[k] if k is not None else -1))
    parts = []
    uv = getattr(m.visual, "uv", None)
    for k, (b, f) in enumerate(owner):
        sel = np.flatnonzero(m.metadata["face_index"] == k)
        if f >= 0 and sel.size and uv is not None:
            parts.append((b, f, np.asarray(uv), np.asarray(m.vertices), np.asarray(m.faces[sel])))
    return m, parts


def _native_parts(nm: Any) -> list[tuple[int, int, Any, Any, Any]]:
    """(body, face, uv, vertices, triangles) of every face of a ``ModelMesh``."""
    return [(int(f.metadata["body"]), int(f.metadata["face"]), f.visual.uv, f.vertices, f.faces) for f in nm.faces]


def _matched_deflection(model: Any, tol: float | None, d: float, dev_d: float, dev_b: float) -> tuple[float, int]:
    """The deflection at which the native mesh's measured deviation is within ``MATCH_BAND`` below
    ``dev_b`` (geometric bisection; the measured deviation is a step function of the deflection, so the
    band may hold no deflection: then the largest one found at or below ``dev_b``), and the steps taken."""
    from surfbridge.converters.meshing.trimmed import mesh_model

    def dev(x: float) -> float:
        nm = mesh_model(model, x, tolerance=tol)
        return _deviation(model, _native_parts(nm))

    lo: tuple[float, float] | None = (d, dev_d) if dev_d <= dev_b else None  # (deflection, deviation) below
    hi: tuple[float, float] | None = None if dev_d <= dev_b else (d, dev_d)  # above
    steps = 0
    while steps < MATCH_STEPS and not (lo is not None and lo[1] >= (1.0 - MATCH_BAND) * dev_b):
        if lo is not None and hi is not None:
            x = (lo[0] * hi[0]) ** 0.5
        elif lo is not None:  # the deviation grows about linearly with the deflection: aim past the target
            x = lo[0] * min(max(dev_b / max(lo[1], 1e-300), 1.05), 4.0)
        else:
            assert hi is not None
            x = hi[0] * max(min(dev_b / hi[1], 0.95), 0.25)
        got = dev(x)
        steps += 1
        if got <= dev_b:
            lo = (x, got)
        else:
            hi = (x, got)
    return (lo[0] if lo is not None else (hi[0] if hi is not None else d)), steps


#: the native deviation is matched to BRepMesh's within this fraction, from below (``--mesh``).
MATCH_BAND = 0.03
#: at most this many native meshes are tried to match it.
MATCH_STEPS = 14


def run_mesh(deflection: float = 1e-3, repeat: int = 3, files: Path = REALWORLD) -> list[dict[str, Any]]:
    from surfbridge import occt
    from surfbridge.converters.meshing.trimmed import mesh_model

    paths = sorted(p for p in files.glob("*") if p.suffix.lower() in (".stp", ".step", ".igs", ".iges"))
    rows = []
    for path in paths:
        fmt = "step" if path.suffix.lower() in (".stp", ".step") else "iges"
        imported = occt.read_model(path.read_bytes(), fmt)
        model, tol = imported.model, imported.tolerance or None
        d = deflection * model.size()
        mesh_model(model, d, tolerance=tol)  # warm: the compiled kernels load
        t_nat, nm = _timed(lambda m=model, dd=d, tt=tol: mesh_model(m, dd, tolerance=tt), repeat)
        dev_n = _deviation(model, _native_parts(nm))
        built = occt.model_shape(model, tol)
        t_brep, (bm, bparts) = _timed(lambda bb=built, dd=d: _brepmesh(bb, dd), repeat)
        dev_b = _deviation(model, bparts)
        # the native mesher at the deflection whose measured deviation is BRepMesh's (from below)
        d2, steps = _matched_deflection(model, tol, d, dev_n, dev_b)
        t_nat2, nm2 = _timed(lambda m=model, dd=d2, tt=tol: mesh_model(m, dd, tolerance=tt), repeat)
        dev_n2 = _deviation(model, _native_parts(nm2))
        rows.append(
            {
                "file": path.name,
                "faces": len(model.faces()),
                "native": _fmt(t_nat),
                "native triangles": nm.triangles,
                "native bound / d": f"{nm.bound / d:.3f}",
                "native measured / d": f"{dev_n / d:.3f}",
                "fallback faces": len(nm.fallback),
                "free edges": sum(nm.free_edges),
                "BRepMesh": _fmt(t_brep),
                "BRepMesh triangles": int(bm.triangles.shape[0]),
                "BRepMesh measured / d": f"{dev_b / d:.3f}",
                "native at BRepMesh's deviation": _fmt(t_nat2),
                "its deflection / d": f"{d2 / d:.3f} ({steps} steps)",
                "its measured / d": f"{dev_n2 / d:.3f}",
                "its triangles": nm2.triangles,
                "BRepMesh / native (same deviation)": f"{statistics.median(t_brep) / statistics.median(t_nat2):.2f}",
            }
        )
        print(rows[-1], file=sys.stderr, flush=True)
    return rows


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--quick", action="store_true")
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--files", type=Path, default=REALWORLD)
    p.add_argument("--mesh", action="store_true", help="native trimmed mesher vs BRepMesh")
    p.add_argument("--deflection", type=float, default=1e-3, help="x the model's size (--mesh)")
    args = p.parse_args(argv)
    if args.mesh:
        rows = run_mesh(args.deflection, min(args.repeat, 3), args.files)
    else:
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
