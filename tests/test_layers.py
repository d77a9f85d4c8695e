"""The layer rules: which folder may import what, and an import graph without cycles.

- ``converters`` (outside ``occt/``) imports numpy and the standard library only; numba only in the
  compiled-kernel modules (``core/_kernels.py``, ``core/_project_kernels.py``, ``meshing/kernels.py``),
  trimesh only in the one module of the mesh type (``meshing/mesh.py``).
- Only ``converters/occt/`` imports OCP, build123d or cadquery.
- The folders of ``converters`` are floors: a module imports only its own floor or lower ones, and
  no two modules import each other, directly or round a circle (lazy imports in functions count).
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: the import package's folders (pyproject's package-dir)
PACKAGES = {
    "surfbridge": ROOT / "src" / "surfbridge",
    "surfbridge.converters": ROOT / "converters",
    "surfbridge.service": ROOT / "service",
}
ALLOWED = {"numpy", "surfbridge", "__future__"} | set(sys.stdlib_module_names)
KERNEL_MODULES = {"converters/core/_kernels.py", "converters/core/_project_kernels.py", "converters/meshing/kernels.py"}
#: the mesh type (trimesh.Trimesh) is made and written in this module alone
MESH_TYPE_MODULE = "converters/meshing/mesh.py"
#: converters' floors, lowest first: each may import its own floor and those below it
#: (the cross-check stands with the operations: it compares curvatures (``ops.curvature``) and runs
#: operations round trips, and only the operations' floor and the top import it)
FLOORS = [
    {"core"},
    {"constructions", "meshing", "examples"},
    {"occt", "kinds"},
    {"ops", "crosscheck"},
    {"__init__"},
]


def _module_name(path: Path) -> str:
    for pkg, folder in sorted(PACKAGES.items(), key=lambda kv: -len(kv[0])):
        if folder in path.parents:
            parts = list(path.relative_to(folder).with_suffix("").parts)
            return ".".join([pkg, *(parts[:-1] if parts[-1] == "__init__" else parts)])
    raise AssertionError(path)


def _sources() -> dict[str, Path]:
    return {_module_name(p): p for folder in PACKAGES.values() for p in folder.rglob("*.py") if "static" not in p.parts}


def _top_imports(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module.split(".")[0])
    return out


def _graph() -> dict[str, set[str]]:
    """module -> the surfbridge modules it imports (anywhere, except under ``if TYPE_CHECKING``)."""
    sources = _sources()
    graph: dict[str, set[str]] = {}
    for name, path in sources.items():
        tree = ast.parse(path.read_text(encoding="utf-8"))
        typing_only = {
            id(n)
            for node in ast.walk(tree)
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test)
            for n in ast.walk(node)
        }
        base = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
        deps: set[str] = set()
        for node in ast.walk(tree):
            if id(node) in typing_only:
                continue
            if isinstance(node, ast.Import):
                deps |= {a.name for a in node.names if a.name in sources}
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    mod = ".".join(base[: len(base) - node.level + 1] + ([node.module] if node.module else []))
                else:
                    mod = node.module or ""
                for a in node.names:
                    sub = f"{mod}.{a.name}"
                    if sub in sources:
                        deps.add(sub)
                    elif mod in sources:
                        deps.add(mod)
        graph[name] = deps - {name}
    return graph


def test_converters_import_numpy_and_stdlib_only() -> None:
    files = [p for p in (ROOT / "converters").rglob("*.py") if "occt" not in p.relative_to(ROOT).parts]
    assert len(files) >= 30
    bad = {}
    for p in files:
        rel = p.relative_to(ROOT).as_posix()
        extra = (
            _top_imports(p)
            - ALLOWED
            - ({"numba"} if rel in KERNEL_MODULES else set())
            - ({"trimesh"} if rel == MESH_TYPE_MODULE else set())
        )
        if extra:
            bad[rel] = sorted(extra)
    assert bad == {}


def test_only_the_kernel_modules_import_numba() -> None:
    users = sorted(
        p.relative_to(ROOT).as_posix()
        for d in ("converters", "service", "src/surfbridge")
        for p in (ROOT / d).rglob("*.py")
        if {"numba", "llvmlite"} & _top_imports(p)
    )
    assert users == sorted(KERNEL_MODULES)


def test_only_the_door_imports_the_kernel() -> None:
    kernel = {"OCP", "build123d", "cadquery"}
    offenders = [
        p.relative_to(ROOT).as_posix()
        for d in ("converters", "service", "src/surfbridge")
        for p in (ROOT / d).rglob("*.py")
        if "occt" not in p.relative_to(ROOT).parts and _top_imports(p) & kernel
    ]
    assert offenders == []


def test_the_import_graph_has_no_cycle() -> None:
    graph = _graph()
    assert len(graph) >= 60
    state: dict[str, int] = {}
    cycles: list[list[str]] = []

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for dep in sorted(graph[node]):
            if state.get(dep) == 1:
                cycles.append(path[path.index(dep) :] + [dep] if dep in path else [node, dep])
            elif dep not in state:
                visit(dep, [*path, dep])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert cycles == []


def _floor(module: str) -> int | None:
    parts = module.split(".")
    if parts[:2] != ["surfbridge", "converters"]:
        return None
    room = parts[2] if len(parts) > 2 else "__init__"
    return next(i for i, rooms in enumerate(FLOORS) if room in rooms)


def test_converters_folders_are_floors() -> None:
    """A folder of converters imports only its own floor and those below (core is the ground)."""
    graph = _graph()
    rooms = {m.split(".")[2] for m in graph if m.startswith("surfbridge.converters.")}
    assert rooms <= set().union(*FLOORS), f"a folder without a floor: {rooms - set().union(*FLOORS)}"
    upward = sorted(
        f"{m} -> {d}"
        for m, deps in graph.items()
        for d in deps
        if (fm := _floor(m)) is not None and (fd := _floor(d)) is not None and fd > fm
    )
    assert upward == []


def test_the_geometry_never_imports_the_service() -> None:
    graph = _graph()
    wrong = sorted(
        f"{m} -> {d}"
        for m, deps in graph.items()
        if m.startswith("surfbridge.converters")
        for d in deps
        if not d.startswith("surfbridge.converters")
    )
    assert wrong == []
