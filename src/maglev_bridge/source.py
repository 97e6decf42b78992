"""The package's source as the code that runs: which modules a file imports and what executes.

* ``closure``: the package modules a file imports, directly or through other modules of
  ``maglev_bridge`` (parsed, not imported; package ``__init__`` files included, imports under
  ``if TYPE_CHECKING:`` left out). A rule's code input is its adapter's closure
  (``pipeline.provenance``), a compiled function's cache stamp its module's (``compiled``).
* ``code_digest``: a module's tokens without comments and blank lines.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import json
import os
import tokenize
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

PACKAGE = "maglev_bridge"


def _module_path(module: str, src: Path) -> Path | None:
    """File of a dotted module name under ``src`` (a module file or a package's __init__)."""
    base = src.joinpath(*module.split("."))
    for path in (base.with_suffix(".py"), base / "__init__.py"):
        if path.is_file():
            return path
    return None


def _package_of(path: Path, src: Path) -> list[str]:
    """Dotted package parts that ``path`` lives in (``pipeline/io.py`` -> [pkg, "pipeline"])."""
    parts = list(path.relative_to(src).with_suffix("").parts)
    return parts[:-1]


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


BLOCKS = ("body", "orelse", "finalbody", "handlers", "cases")  # where statements nest


def _imports(tree: ast.AST) -> Iterable[ast.Import | ast.ImportFrom]:
    """Import statements of a module, also inside functions, but not under TYPE_CHECKING
    (its ``else`` counts). Imports are statements, so only statement blocks are walked."""
    stack = [tree]
    while stack:
        node = stack.pop()
        for block in BLOCKS:
            for child in getattr(node, block, None) or ():
                if isinstance(child, ast.Import | ast.ImportFrom):
                    yield child
                elif isinstance(child, ast.If) and _is_type_checking(child):
                    stack.append(ast.Module(body=child.orelse, type_ignores=[]))
                else:
                    stack.append(child)


def imported_modules(path: Path, src: Path) -> set[str]:
    """Dotted names of the ``maglev_bridge`` modules that the file ``path`` imports (parsed
    once per version of the file: every rule's closure reads the same modules)."""
    stat = path.stat()
    return set(_imported_modules(path, src, stat.st_mtime_ns, stat.st_size))


@functools.lru_cache(maxsize=4096)
def _imported_modules(path: Path, src: Path, mtime_ns: int, size: int) -> frozenset[str]:
    tree = ast.parse(path.read_text(), str(path))
    inside = path.is_relative_to(src)
    package = _package_of(path, src) if inside else []
    found: set[str] = set()
    for node in _imports(tree):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            if node.level:
                if not inside:
                    continue
                base = package[: len(package) - node.level + 1]
                stem = ".".join([*base, *([node.module] if node.module else [])])
            else:
                stem = node.module or ""
            names = [stem] + [f"{stem}.{a.name}" for a in node.names]  # `from p import module`
        for name in names:
            if name.split(".")[0] == PACKAGE and _module_path(name, src):
                found.add(name)
    return frozenset(found)


def closure(script: Path | str, src: Path | str) -> list[Path]:
    """Every ``maglev_bridge`` source file that running ``script`` may execute: its imports
    inside the package, theirs, and the ``__init__`` of each package on the way; sorted."""
    src = Path(src)
    seen: set[Path] = set()
    todo = [Path(script)]
    while todo:
        path = todo.pop()
        for module in imported_modules(path, src):
            parts = module.split(".")
            for k in range(1, len(parts) + 1):  # the packages on the way are executed too
                file = _module_path(".".join(parts[:k]), src)
                if file is not None and file not in seen:
                    seen.add(file)
                    todo.append(file)
    return sorted(seen)


def canonical(value: Any) -> Any:
    """``value`` with dict keys sorted at every level, tuples as lists, numpy scalars and
    arrays as Python values."""
    if isinstance(value, Mapping):
        return {str(k): canonical(value[k]) for k in sorted(value, key=str)}
    if isinstance(value, list | tuple):
        return [canonical(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return canonical(value.tolist())
    return value


def digest(value: Any) -> str:
    """SHA-256 (hex) of the canonical JSON of ``value``."""
    text = json.dumps(canonical(value), sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


def code_digest(path: Path | str) -> str:
    """SHA-256 (hex) of a Python module's tokens without its comments and blank lines: what
    executes. A comment or a re-wrapped line reruns nothing; a docstring is a value and counts.
    (Not for the paper's source: its comments are the text of its cells.) Tokenized once per
    version of the file."""
    stat = os.stat(path)
    return _code_digest(str(path), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=4096)
def _code_digest(path: str, mtime_ns: int, size: int) -> str:
    skip = {tokenize.COMMENT, tokenize.NL}
    with open(path, "rb") as f:
        tokens = [(t.type, t.string) for t in tokenize.tokenize(f.readline) if t.type not in skip]
    return digest(tokens)
