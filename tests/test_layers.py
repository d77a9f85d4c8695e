"""The layer rule of design.md: converters (outside occt/) imports numpy and the standard library only.

One exception: ``converters/_kernels.py``, the compiled evaluation kernels, is the only module that
imports numba.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ALLOWED = {"numpy", "converters", "__future__"} | set(sys.stdlib_module_names)
KERNELS = ROOT / "converters" / "_kernels.py"


def _imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module.split(".")[0])
    return out


def test_converters_import_numpy_and_stdlib_only() -> None:
    files = [p for p in (ROOT / "converters").rglob("*.py") if "occt" not in p.relative_to(ROOT).parts]
    assert len(files) >= 8
    bad = {
        str(p.relative_to(ROOT)): sorted(_imports(p) - ALLOWED - ({"numba"} if p == KERNELS else set())) for p in files
    }
    assert {k: v for k, v in bad.items() if v} == {}


def test_only_the_kernels_module_imports_numba() -> None:
    users = [
        str(p.relative_to(ROOT))
        for d in ("converters", "service")
        for p in (ROOT / d).rglob("*.py")
        if "numba" in _imports(p) or "llvmlite" in _imports(p)
    ]
    assert users == ["converters/_kernels.py"]


def test_only_the_door_imports_the_kernel() -> None:
    kernel = {"OCP", "build123d", "cadquery"}
    offenders = [
        str(p.relative_to(ROOT))
        for d in ("converters", "service")
        for p in (ROOT / d).rglob("*.py")
        if "occt" not in p.relative_to(ROOT).parts and _imports(p) & kernel
    ]
    assert offenders == []
