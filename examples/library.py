"""surfbridge as a library: build a construction from its JSON, evaluate it, cross-check it against
OCCT and write STEP and STL, all in memory.

Run: .venv/bin/python examples/library.py [SPEC.json] [OUT_DIR]
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

import surfbridge
from surfbridge import build, crosscheck, occt


def main(argv: list[str]) -> int:
    spec_path = Path(argv[0]) if argv else Path(__file__).with_name("revolution_vase.json")
    out = Path(argv[1]) if len(argv) > 1 else Path(".")
    spec = json.loads(spec_path.read_text(encoding="utf-8"))
    try:
        surface = build(spec)  # validated by the kind's model, exactly as the HTTP API validates it
    except surfbridge.InvalidInput as exc:
        print(f"invalid: [{exc.code}] {'.'.join(map(str, exc.field))}: {exc.message}", file=sys.stderr)
        return 2
    values = surface.evaluate(np.array([0.25, 0.5]), np.array([0.5, 0.75]), nder=1, normals=True)
    print("points", values["points"].round(6).tolist())
    report = crosscheck(surface, occt, step_roundtrip=True)
    print(f"cross-check passed={report.passed} max point deviation={report.max_point_deviation:.3e}")
    patches = surface.to_bspline().patches
    shape = occt.make_shape(patches)
    (out / f"{spec_path.stem}.step").write_bytes(occt.write_step(shape))
    mesh = occt.mesh(shape, 1e-3 * surface.size(), 0.5)
    (out / f"{spec_path.stem}.stl").write_bytes(occt.mesh_bytes(mesh, "stl"))
    print(f"wrote {spec_path.stem}.step and {spec_path.stem}.stl ({len(patches)} patches)")
    return 0 if report.passed else 1


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
