"""A read-only install with an unwritable HOME: ``import surfbridge`` and the CLI work, the kernels cache elsewhere.

The layout is made for real: in a private mount namespace (``unshare``), the folder holding the installed
package, the interpreter's prefix and HOME are bind-mounted read-only, so that even root gets EROFS (the
container's layout). Each check runs the CLI or the interpreter in that namespace as a subprocess.
"""

from __future__ import annotations

import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import surfbridge

#: the folder that holds the ``surfbridge`` import package's sources (site-packages, or the checkout when
#: installed in editable mode: converters/ lives beside src/ there).
PACKAGE_ROOT = Path(surfbridge.__file__).resolve().parents[1]
if (PACKAGE_ROOT.parent / "converters").is_dir() and PACKAGE_ROOT.name == "src":
    PACKAGE_ROOT = PACKAGE_ROOT.parent
PREFIX = Path(sys.prefix).resolve()
CLI = Path(sys.executable).with_name("surfbridge")


def _unshare_args() -> list[str] | None:
    """The ``unshare`` call that gives a mount namespace here (root: -m; others: a user namespace too)."""
    exe = shutil.which("unshare")
    if exe is None:
        return None
    args = [exe, "-m"] if os.geteuid() == 0 else [exe, "-r", "-m"]
    probe = subprocess.run([*args, "true"], capture_output=True, timeout=30)
    return args if probe.returncode == 0 else None


UNSHARE = _unshare_args()
pytestmark = pytest.mark.skipif(
    UNSHARE is None and os.environ.get("CI") != "true", reason="needs unshare (a mount namespace)"
)


def _run_readonly(
    command: list[str], tmp: Path, extra_ro: tuple[Path, ...] = (), env: dict[str, str] | None = None
) -> subprocess.CompletedProcess[str]:
    """``command`` with the package, the prefix, HOME (``tmp/home``) and ``extra_ro`` read-only."""
    assert UNSHARE is not None, "unshare is required under CI=true"
    home = tmp / "home"
    home.mkdir(exist_ok=True)
    ro = [PACKAGE_ROOT, PREFIX, home, *extra_ro]
    mounts = " && ".join(f"mount --bind -o ro {shlex.quote(str(p))} {shlex.quote(str(p))}" for p in ro)
    script = f"{mounts} && exec {shlex.join(command)}"
    full_env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "SURFBRIDGE_", "XDG_"))}
    full_env.update({"HOME": str(home), "TMPDIR": str(tmp / "tmpdir")}, **(env or {}))
    (tmp / "tmpdir").mkdir(exist_ok=True)
    return subprocess.run(
        [*UNSHARE, "sh", "-c", script], capture_output=True, text=True, env=full_env, cwd=tmp, timeout=300
    )


PROBE = """
import os, sys, tempfile
from pathlib import Path
import surfbridge
from surfbridge.converters.core import _kernels
from surfbridge.converters.meshing import kernels
pkg = Path(_kernels.__file__).parent
for where in (pkg, Path.home()):
    try:
        tempfile.TemporaryFile(dir=where).close()
        print("WRITABLE", where)
    except OSError as exc:
        print("readonly", where, exc.errno)
print("NUMBA_CACHE_DIR", os.environ.get("NUMBA_CACHE_DIR"))
print("KERNEL_CACHE", os.environ.get("SURFBRIDGE_KERNEL_CACHE"))
print("CACHE_PATH", _kernels.find_spans._cache._cache_path if _kernels._CACHE else None)
"""


def _probe(out: str) -> dict[str, str]:
    lines = [line.split(" ", 1) for line in out.splitlines() if " " in line]
    return {k: v for k, v in lines}


def test_cli_help_and_import_on_a_readonly_install(tmp_path: Path) -> None:
    help_run = _run_readonly([str(CLI), "--help"], tmp_path)
    assert help_run.returncode == 0, help_run.stderr
    assert "usage: surfbridge" in help_run.stdout
    assert "no locator available" not in help_run.stderr
    probe = _run_readonly([sys.executable, "-c", PROBE], tmp_path)
    assert probe.returncode == 0, probe.stderr
    assert "WRITABLE" not in probe.stdout, probe.stdout  # the layout really is read-only (EROFS)
    found = _probe(probe.stdout)
    private = tmp_path / "tmpdir" / f"surfbridge-{os.getuid()}" / "numba"
    assert found["NUMBA_CACHE_DIR"] == str(private), probe.stdout
    # numba's locator for a kernel resolves inside the chosen folder
    assert found["CACHE_PATH"].startswith(str(private)), probe.stdout


def test_numba_cache_dir_is_honoured(tmp_path: Path) -> None:
    given = tmp_path / "given-cache"
    probe = _run_readonly([sys.executable, "-c", PROBE], tmp_path, env={"NUMBA_CACHE_DIR": str(given)})
    assert probe.returncode == 0, probe.stderr
    found = _probe(probe.stdout)
    assert found["NUMBA_CACHE_DIR"] == str(given)
    assert found["CACHE_PATH"].startswith(str(given)), probe.stdout


def test_no_writable_folder_compiles_uncached(tmp_path: Path) -> None:
    """Every temporary folder read-only too (TMPDIR and Python's fallbacks /tmp, /var/tmp, the working
    folder): the kernels are decorated without a cache; import and the CLI still work."""
    tmpdir = tmp_path / "tmpdir"
    tmpdir.mkdir()
    every = (tmpdir, *(p for p in (Path("/tmp"), Path("/var/tmp"), Path("/usr/tmp")) if p.is_dir()))
    help_run = _run_readonly([str(CLI), "--help"], tmp_path, extra_ro=every)
    assert help_run.returncode == 0, help_run.stderr
    probe = _run_readonly([sys.executable, "-c", PROBE], tmp_path, extra_ro=every)
    assert probe.returncode == 0, probe.stderr
    found = _probe(probe.stdout)
    assert found["KERNEL_CACHE"] == "0" and found["CACHE_PATH"] == "None", probe.stdout


@pytest.mark.slow
def test_kernels_compile_once_into_the_chosen_folder(tmp_path: Path) -> None:
    """A real evaluation on the read-only install: the first run fills the private temp cache, the second
    loads from it (the index files are there and nothing more is written)."""
    script = (
        "import numpy as np, surfbridge\n"
        "s = surfbridge.build(surfbridge.example('nurbs_wave')).to_bspline().patches[0]\n"
        "print('POINT', s.evaluate(np.array([0.5]), np.array([0.5]))['points'].tolist())\n"
    )
    first = _run_readonly([sys.executable, "-c", script], tmp_path)
    assert first.returncode == 0, first.stderr
    cache = tmp_path / "tmpdir" / f"surfbridge-{os.getuid()}" / "numba"
    index = sorted(cache.rglob("*.nbi"))
    assert index, "no numba index file was written in the chosen folder"
    stamp = {p: p.stat().st_mtime_ns for p in cache.rglob("*")}
    second = _run_readonly([sys.executable, "-c", script], tmp_path)
    assert second.returncode == 0, second.stderr
    assert second.stdout == first.stdout
    assert {p: p.stat().st_mtime_ns for p in cache.rglob("*")} == stamp  # loaded, not compiled again
