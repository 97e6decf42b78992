"""numba's cache of the package's compiled functions (``maglev_bridge.compiled``): a caller's
cached machine code is not reused once a compiled function it calls from another module
changed (numba alone reuses it), and a clone with the same code at another path loads what
another clone compiled. Each run is a fresh interpreter on a copy of the package with a
probe pair of modules, and a cache of the test's own (``MAGLEV_NUMBA_CACHE``)."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

from maglev_bridge import compiled

ROOT = Path(__file__).resolve().parents[2]
CALLEE = "from ..compiled import njit\n\n\n@njit(cache=True)\ndef f(x):\n    return x + {step}\n"
CALLER = (
    "from ..compiled import njit\nfrom .probe_callee import f\n\n\n"
    "@njit(cache=True)\ndef g(x):\n    return 10 * f(x)\n"
)
RUN = (
    "import json\nfrom maglev_bridge.structure.probe_caller import g\n"
    "value = g(1)\nprint(json.dumps({'value': value, 'hits': sum(g.stats.cache_hits.values()),"
    " 'misses': sum(g.stats.cache_misses.values())}))\n"
)


def clone(where: Path, step: int = 1) -> Path:
    """The package copied to ``where`` (no caches), with the probe modules."""
    package = where / "maglev_bridge"
    shutil.copytree(
        ROOT / "src/maglev_bridge", package, ignore=shutil.ignore_patterns("__pycache__")
    )
    (package / "structure/probe_callee.py").write_text(CALLEE.format(step=step))
    (package / "structure/probe_caller.py").write_text(CALLER)
    return where


def run(src: Path, cache: Path) -> dict:
    env = os.environ | {"PYTHONPATH": str(src), "MAGLEV_NUMBA_CACHE": str(cache)}
    done = subprocess.run(
        [sys.executable, "-c", RUN], cwd=src, env=env, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.splitlines()[-1])


def test_a_clone_loads_anothers_compiled_code_and_never_code_its_callees_outgrew(tmp_path):
    cache = tmp_path / "cache"
    first = run(clone(tmp_path / "a"), cache)
    assert (first["value"], first["misses"]) == (20, 1)  # compiled
    second = run(clone(tmp_path / "b"), cache)
    assert (second["value"], second["hits"], second["misses"]) == (20, 1, 0)  # loaded
    edited = tmp_path / "b/maglev_bridge/structure/probe_callee.py"
    edited.write_text(CALLEE.format(step=2))  # only the callee's module changes
    third = run(tmp_path / "b", cache)
    assert (third["value"], third["misses"]) == (30, 1)  # numba alone gives 20 from its cache


def test_the_stamp_covers_the_modules_a_module_imports_and_nothing_else(tmp_path):
    """The kernel's stamp moves with the magnet's force law (which it calls), not with a
    plotting module; it is the same for the same bytes at two paths."""
    a, b = clone(tmp_path / "a"), clone(tmp_path / "b")
    kernel = "maglev_bridge/interaction/kernel.py"
    assert compiled.stamp(a / kernel) == compiled.stamp(b / kernel)
    assert compiled.cache_dir(a / kernel).name == compiled.cache_dir(b / kernel).name
    with open(b / "maglev_bridge/report/plotting.py", "a") as f:
        f.write("PLOTTING_CHANGED = True\n")
    assert compiled.stamp(a / kernel) == compiled.stamp(b / kernel)
    with open(b / "maglev_bridge/vehicle/magnet.py", "a") as f:
        f.write("MAGNET_CHANGED = True\n")
    assert compiled.stamp(a / kernel) != compiled.stamp(b / kernel)


def test_a_file_outside_the_package_is_left_to_numba(tmp_path):
    (tmp_path / "loose.py").write_text("x = 1\n")
    assert compiled.package_src(tmp_path / "loose.py") is None
    assert compiled.package_src(ROOT / "src/maglev_bridge/interaction/kernel.py") == ROOT / "src"
