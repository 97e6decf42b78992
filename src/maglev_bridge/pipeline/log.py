"""Logging of one stage: the package's records and warnings to the rule's log file and stderr."""

from __future__ import annotations

import logging
from contextlib import contextmanager
from pathlib import Path

log = logging.getLogger("maglev_bridge")


@contextmanager
def log_to(path: str | Path | None):
    """Send the package's log records (and warnings) to ``path`` and to stderr for one stage."""
    handlers: list[logging.Handler] = [logging.StreamHandler()]
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        handlers.append(logging.FileHandler(path, mode="w"))
    fmt = logging.Formatter("%(asctime)s %(levelname)s %(name)s: %(message)s")
    warnings_log = logging.getLogger("py.warnings")  # where captured warnings go
    for h in handlers:
        h.setFormatter(fmt)
        log.addHandler(h)
        warnings_log.addHandler(h)
    log.setLevel(logging.INFO)
    logging.captureWarnings(True)
    try:
        yield
    except Exception:
        log.exception("stage failed")
        raise
    finally:
        logging.captureWarnings(False)
        for h in handlers:
            log.removeHandler(h)
            warnings_log.removeHandler(h)
            h.close()
