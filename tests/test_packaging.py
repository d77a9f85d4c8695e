"""The wheel: one import package ``surfbridge`` holding the checkout's converters/ and service/, typed, with the
viewer's static files, its metadata and the ``surfbridge`` command.

The wheel is built offline (``pip wheel --no-deps --no-build-isolation --no-index``) from a copy of the checkout:
pip builds a local directory in place, and its ``build/`` and ``*.egg-info`` must not land in the checkout. The
build backend is the environment's setuptools (the ``test`` extra asks for one with ``bdist_wheel`` built in).
"""

from __future__ import annotations

import ast
import configparser
import shutil
import subprocess
import sys
import tomllib
import zipfile
from collections.abc import Iterator
from email.parser import Parser
from pathlib import Path
from typing import Any

import pytest

CHECKOUT = Path(__file__).resolve().parents[1]
#: checkout folder -> where its files land in the wheel (pyproject.toml [tool.setuptools] package-dir).
FOLDERS = {"src/surfbridge": "surfbridge", "converters": "surfbridge/converters", "service": "surfbridge/service"}
#: what the copy leaves out: version control, environments, caches, build output, the viewer's npm tree.
IGNORED = shutil.ignore_patterns(
    ".git",
    ".venv*",
    "node_modules",
    "__pycache__",
    "*.egg-info",
    "build",
    "dist",
    ".hypothesis",
    ".pytest_cache",
    ".mypy_cache",
    ".ruff_cache",
)


@pytest.fixture(scope="module")
def project() -> dict[str, Any]:
    """The [project] table of the checkout's pyproject.toml."""
    with (CHECKOUT / "pyproject.toml").open("rb") as f:
        return dict(tomllib.load(f)["project"])


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Iterator[zipfile.ZipFile]:
    """The wheel built from a copy of the checkout, opened."""
    tmp = tmp_path_factory.mktemp("wheel")
    src, out = tmp / "src", tmp / "dist"
    shutil.copytree(CHECKOUT, src, ignore=IGNORED)
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index", "-q"]
    done = subprocess.run([*cmd, "-w", str(out), str(src)], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"pip wheel failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}"
    (path,) = out.glob("surfbridge-*.whl")
    zf = zipfile.ZipFile(path)
    yield zf
    zf.close()


def _dist_info(project: dict[str, Any]) -> str:
    return f"{project['name']}-{project['version']}.dist-info"


def _checkout_files(pattern: str) -> dict[str, Path]:
    """Wheel path -> checkout path of the files matching ``pattern`` in the packaged folders."""
    out = {}
    for folder, prefix in FOLDERS.items():
        for path in (CHECKOUT / folder).rglob(pattern):
            if path.is_file() and "__pycache__" not in path.parts:
                out[f"{prefix}/{path.relative_to(CHECKOUT / folder).as_posix()}"] = path
    return out


def test_one_import_package(wheel: zipfile.ZipFile, project: dict[str, Any]) -> None:
    """The top level holds ``surfbridge`` and the dist-info only: converters/ and service/ are not packages of
    their own."""
    tops = {name.split("/", 1)[0] for name in wheel.namelist()}
    assert tops == {"surfbridge", _dist_info(project)}
    assert "converters" not in tops and "service" not in tops
    assert wheel.read(f"{_dist_info(project)}/top_level.txt").decode().split() == ["surfbridge"]


def test_typed(wheel: zipfile.ZipFile) -> None:
    """PEP 561: the package says it carries type hints."""
    assert "surfbridge/py.typed" in wheel.namelist()


def test_every_module_of_the_checkout_is_in_the_wheel(wheel: zipfile.ZipFile) -> None:
    """The wheel's modules are exactly the checkout's .py files of src/surfbridge/, converters/ and service/, at
    surfbridge/, surfbridge/converters/ and surfbridge/service/ (a subpackage missing from pyproject.toml's
    ``packages`` list shows here), byte for byte."""
    ours = _checkout_files("*.py")
    theirs = {name for name in wheel.namelist() if name.endswith(".py")}
    assert ours, "no modules found in the checkout"
    assert sorted(set(ours) - theirs) == [], "modules of the checkout missing from the wheel"
    assert sorted(theirs - set(ours)) == [], "modules in the wheel that the checkout does not have"
    for name, path in sorted(ours.items()):
        assert wheel.read(name) == path.read_bytes(), name


def test_viewer_static_files_are_in(wheel: zipfile.ZipFile) -> None:
    """Every file of service/static/ (the built viewer) is in the wheel, byte for byte."""
    static = CHECKOUT / "service" / "static"
    files = [p for p in static.rglob("*") if p.is_file()]
    assert (static / "index.html") in files
    names = set(wheel.namelist())
    for path in files:
        name = f"surfbridge/service/static/{path.relative_to(static).as_posix()}"
        assert name in names, name
        assert wheel.read(name) == path.read_bytes(), name


def test_metadata_has_classifiers_and_urls(wheel: zipfile.ZipFile, project: dict[str, Any]) -> None:
    """METADATA carries pyproject's classifiers and project URLs, one line each."""
    meta = Parser().parsestr(wheel.read(f"{_dist_info(project)}/METADATA").decode("utf-8"))
    assert meta["Name"] == project["name"] and meta["Version"] == project["version"]
    assert project["classifiers"] and meta.get_all("Classifier") == project["classifiers"]
    urls = [f"{label}, {url}" for label, url in project["urls"].items()]
    assert urls and meta.get_all("Project-URL") == urls


def test_entry_point_is_the_cli(wheel: zipfile.ZipFile, project: dict[str, Any]) -> None:
    """``surfbridge = surfbridge.service.cli:main``, and that module in the wheel defines ``main``."""
    entry = configparser.ConfigParser()
    entry.read_string(wheel.read(f"{_dist_info(project)}/entry_points.txt").decode("utf-8"))
    assert dict(entry["console_scripts"]) == {"surfbridge": "surfbridge.service.cli:main"}
    tree = ast.parse(wheel.read("surfbridge/service/cli.py"))
    assert any(isinstance(node, ast.FunctionDef) and node.name == "main" for node in tree.body)
