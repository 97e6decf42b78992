"""numba's cache of the package's compiled functions, keyed by the code they execute.

numba checks a cached function against its own file only, so an edit of a compiled function
it calls from another module (``vehicle.magnet.magnet_force`` inside ``interaction.kernel
.advance``) left the caller's old machine code in use; and its cache sat in each checkout's
``__pycache__``. Here a function's cache stamp is the digest of the bytes of its module and
of every package module that module imports (``source.closure``), and its cache is one
directory per module and stamp under ``MAGLEV_NUMBA_CACHE`` (default
``$XDG_CACHE_HOME/maglev-bridge/numba``, else ``~/.cache/...``): a clone with the same code, at
any path, loads what another compiled, and changed code never loads old code.

``njit`` is numba's, imported from here by every module that compiles, so that the locator
is installed before its first ``@njit(cache=True)``.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba
from numba import njit  # noqa: F401 (the package's compiled functions import it from here)
from numba.core import caching

from .source import PACKAGE, closure, digest

STAMP_CHARS = 16  # of the stamp's hex digest in the directory name


def cache_root() -> Path:
    """Where the package's compiled functions are cached (module docstring)."""
    if os.environ.get("MAGLEV_NUMBA_CACHE"):
        return Path(os.environ["MAGLEV_NUMBA_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "maglev-bridge" / "numba"


def package_src(py_file: str | Path) -> Path | None:
    """The directory that holds the ``maglev_bridge`` package of ``py_file``, None for a file
    outside it."""
    path = Path(py_file).resolve()
    for parent in path.parents:
        if not (parent / "__init__.py").is_file():
            return None
        if parent.name == PACKAGE and not (parent.parent / "__init__.py").is_file():
            return parent.parent
    return None


def _bytes_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def stamp(py_file: str | Path) -> str:
    """The digest of the code a compiled function of ``py_file`` may execute: the module and
    every package module it imports (paths relative to the package's directory: any clone)."""
    path = Path(py_file).resolve()
    src = package_src(path)
    if src is None:
        raise ValueError(f"{py_file} is not a module of {PACKAGE}")
    files = sorted({path, *closure(path, src)})  # each file parsed once per version of it
    return digest({str(f.relative_to(src)): _bytes_digest(f) for f in files})


def cache_dir(py_file: str | Path) -> Path:
    """The cache directory of the compiled functions of ``py_file`` (module and stamp)."""
    path = Path(py_file).resolve()
    module = ".".join(path.relative_to(package_src(path)).with_suffix("").parts)
    return cache_root() / f"{module}-{stamp(path)[:STAMP_CHARS]}"


class ClosureCacheLocator(caching._CacheLocator):
    """numba cache locator of the package's functions (module docstring); other files are
    left to numba's own locators."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._stamp = stamp(py_file)
        self._cache_path = str(cache_dir(py_file))

    def get_cache_path(self):
        return self._cache_path

    def get_source_stamp(self):
        return self._stamp

    def get_disambiguator(self):
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file):
        if package_src(py_file) is None:
            return None
        locator = cls(py_func, py_file)
        try:
            locator.ensure_cache_path()
        except OSError:  # no writable cache: numba's own locators, as before
            return None
        return locator


def install() -> None:
    """Put ``ClosureCacheLocator`` first among numba's locators (numba's private list, checked
    here so that a numba without it fails at import, not with stale code)."""
    impl = getattr(caching, "CacheImpl", None) or getattr(caching, "_CacheImpl", None)
    classes = getattr(impl, "_locator_classes", None)
    if not isinstance(classes, list):
        raise ImportError(
            f"maglev_bridge.compiled: numba {numba.__version__} has no "
            f"numba.core.caching.CacheImpl._locator_classes; install the numba of pyproject.toml"
        )
    if ClosureCacheLocator not in classes:
        classes.insert(0, ClosureCacheLocator)


install()
