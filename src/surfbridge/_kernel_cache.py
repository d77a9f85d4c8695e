"""Where numba keeps the compiled kernels: a writable cache directory chosen before numba is imported.

numba's ``cache=True`` needs a writable directory when a kernel is *decorated* (at import): it tries the
``__pycache__`` beside the source file, then ``~/.cache/numba``, and raises ``RuntimeError: cannot cache
function ...: no locator available`` when neither can be written (a read-only site-packages and an
unwritable HOME, a container's usual layout), even when a cache was built beforehand.

``configure()`` is run by ``surfbridge/__init__.py`` before anything imports numba. The order:

1. ``NUMBA_CACHE_DIR`` when set: numba's own setting, left as it is;
2. ``SURFBRIDGE_CACHE_DIR`` when set: its ``numba`` subfolder;
3. the package's own ``__pycache__`` folders when they are writable (numba's default: nothing is set);
4. the per-user cache dir, ``$XDG_CACHE_HOME/surfbridge/numba`` or ``~/.cache/surfbridge/numba``;
5. a per-user folder in the temporary directory, ``$TMPDIR/surfbridge-<uid>/numba`` (mode 0700, owned by
   the user, never a symlink; a fresh ``mkdtemp`` folder when that one is unsafe);
6. none writable: ``SURFBRIDGE_KERNEL_CACHE=0``, which the kernel modules read to compile without a cache
   (every process compiles again, but nothing fails).

A directory counts as writable when a file can be created in it (numba's own test). Guarantees: the choice is
made once per process, is inherited by the worker processes (through the environment), and never raises.
"""

from __future__ import annotations

import importlib.util
import os
import stat
import sys
import tempfile
from pathlib import Path

__all__ = ["configure", "cache_dir", "KERNEL_CACHE_ENV"]

#: ``"0"``: the kernel modules compile with ``cache=False`` (no writable directory was found).
KERNEL_CACHE_ENV = "SURFBRIDGE_KERNEL_CACHE"

#: the source folders whose kernels numba caches (relative to the ``surfbridge.converters`` package).
_KERNEL_FOLDERS = ("core", "meshing")


def _writable(path: Path) -> bool:
    """True when ``path`` exists or can be made, and a file can be created in it."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError:
        return False
    return True


def _private_temp() -> Path | None:
    """``$TMPDIR/surfbridge-<uid>/numba`` when it is the user's own real folder, else a fresh ``mkdtemp`` one."""
    try:
        base = Path(tempfile.gettempdir())
    except (OSError, FileNotFoundError):  # pragma: no cover - no usable temp dir at all
        return None
    uid = os.getuid() if hasattr(os, "getuid") else 0
    top = base / f"surfbridge-{uid}"
    try:
        top.mkdir(mode=0o700, exist_ok=True)
        st = os.lstat(top)
        if stat.S_ISDIR(st.st_mode) and st.st_uid == uid and not st.st_mode & 0o022:
            path = top / "numba"
            if _writable(path):
                return path
    except OSError:
        pass
    try:
        path = Path(tempfile.mkdtemp(prefix=f"surfbridge-{uid}-numba-"))
    except OSError:
        return None
    return path if _writable(path) else None


def _package_folders() -> list[Path]:
    """The ``__pycache__`` folders numba would use beside the kernels' sources (found without importing them)."""
    try:
        spec = importlib.util.find_spec("surfbridge.converters")
    except (ImportError, ValueError):  # pragma: no cover - a broken install
        spec = None
    origin = getattr(spec, "origin", None)
    converters = Path(origin).resolve().parent if origin else Path(__file__).resolve().parent / "converters"
    return [converters / folder / "__pycache__" for folder in _KERNEL_FOLDERS]


def _user_cache() -> Path:
    xdg = os.environ.get("XDG_CACHE_HOME")
    root = Path(xdg) if xdg else Path(os.path.expanduser("~")) / ".cache"
    return root / "surfbridge" / "numba"


def cache_dir() -> Path | None:
    """The folder numba caches the kernels in after ``configure()``: ``None`` for the package's own
    ``__pycache__`` folders (numba's default) and when kernels compile without a cache."""
    given = os.environ.get("NUMBA_CACHE_DIR")
    return Path(given) if given else None


def configure() -> str:
    """Choose the kernels' cache location (see the module docstring) and return what was chosen:
    ``"NUMBA_CACHE_DIR"``, ``"SURFBRIDGE_CACHE_DIR"``, ``"package"``, ``"user"``, ``"temp"`` or ``"none"``.

    Sets ``NUMBA_CACHE_DIR`` (and numba's ``config.CACHE_DIR`` when numba is already imported) or
    ``SURFBRIDGE_KERNEL_CACHE=0``. Never raises.
    """
    if os.environ.get("NUMBA_CACHE_DIR"):
        return "NUMBA_CACHE_DIR"
    if os.environ.get(KERNEL_CACHE_ENV) == "0":
        return "none"
    chosen: tuple[str, Path] | None = None
    own = os.environ.get("SURFBRIDGE_CACHE_DIR")
    if own and _writable(Path(own) / "numba"):
        chosen = ("SURFBRIDGE_CACHE_DIR", Path(own) / "numba")
    elif all(_writable(p) for p in _package_folders()):
        return "package"
    elif _writable(_user_cache()):
        chosen = ("user", _user_cache())
    else:
        temp = _private_temp()
        if temp is not None:
            chosen = ("temp", temp)
    if chosen is None:
        os.environ[KERNEL_CACHE_ENV] = "0"
        return "none"
    where, path = chosen
    os.environ["NUMBA_CACHE_DIR"] = str(path)
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba was imported first: its config read the environment already
        config.CACHE_DIR = str(path)  # type: ignore[attr-defined]
    return where
