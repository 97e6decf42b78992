"""The floors of the package (README "Layout"): a module imports only its own floor and the
ones below it, read from the source (``provenance.imported_modules``, imports inside functions
included)."""

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from conftest import descendants
from maglev_bridge.pipeline.provenance import imported_modules

SRC = Path(__file__).resolve().parents[2] / "src"
FLOORS = ("structure", "vehicle", "interaction", "analysis", "report", "pipeline")  # lowest first


def upward_imports(src: Path) -> list[str]:
    """'module -> imported' for every import of a higher floor under ``src``/maglev_bridge."""
    out = []
    for path in sorted((src / "maglev_bridge").rglob("*.py")):
        parts = path.relative_to(src / "maglev_bridge").parts
        if len(parts) < 2:
            continue
        own = FLOORS.index(parts[0])
        for module in sorted(imported_modules(path, src)):
            floor = module.split(".")[1] if "." in module else ""
            if floor in FLOORS and FLOORS.index(floor) > own:
                out.append(f"{'/'.join(parts)} -> {module}")
    return out


def test_every_subpackage_is_a_floor():
    found = {p.name for p in (SRC / "maglev_bridge").iterdir() if (p / "__init__.py").exists()}
    assert found == set(FLOORS)


def test_no_module_imports_a_higher_floor():
    assert upward_imports(SRC) == []


def test_an_upward_import_is_found(tmp_path):
    for floor in ("structure", "pipeline"):
        (tmp_path / "maglev_bridge" / floor).mkdir(parents=True)
        (tmp_path / "maglev_bridge" / floor / "__init__.py").write_text("")
    (tmp_path / "maglev_bridge" / "__init__.py").write_text("")
    (tmp_path / "maglev_bridge/pipeline/io.py").write_text("")
    (tmp_path / "maglev_bridge/structure/beam.py").write_text(
        "def f():\n    from ..pipeline import io\n"
    )
    assert upward_imports(tmp_path) == [
        "structure/beam.py -> maglev_bridge.pipeline",
        "structure/beam.py -> maglev_bridge.pipeline.io",
    ]


def test_no_test_signals_a_process_found_by_name():
    """A test signals only processes it started (``conftest.descendants`` of the PID it
    launched): no machine-wide lookup by name, which would kill another clone's jobs."""
    tests = Path(__file__).resolve().parents[1]
    tools = re.compile(r"\b(p" + "grep|p" + "kill|kill" + r"all)\b")  # split: not found here
    found = [
        f"{path.relative_to(tests)}:{n}"
        for path in sorted(tests.rglob("*.py"))
        for n, line in enumerate(path.read_text().splitlines(), 1)
        if tools.search(line)
    ]
    assert found == []


def test_descendants_finds_a_grandchild_and_not_a_stranger():
    sleep = [sys.executable, "-c", "import time; time.sleep(30)  # grandchild"]
    stranger = subprocess.Popen(sleep)
    parent = subprocess.Popen(
        [sys.executable, "-c", f"import subprocess; subprocess.run({sleep!r})"]
    )
    try:
        deadline, found = time.monotonic() + 10, []
        while time.monotonic() < deadline and not any("grandchild" in c for _, c in found):
            found = descendants(parent.pid)
            time.sleep(0.02)
        assert [c for _, c in found if "grandchild" in c]
        assert stranger.pid not in {p for p, _ in found}
    finally:
        for pid, _ in descendants(parent.pid):
            os.kill(pid, signal.SIGKILL)
        for proc in (parent, stranger):
            proc.kill()
            proc.wait()
