"""A fork server for the DAG's script jobs: a job's start-up (Python, numpy, numba, scipy,
matplotlib and the package) paid once per checkout, not once per job.

Every adapter in ``workflow/scripts`` starts with ``forward(__file__)``. That call (stdlib
only) hands the job to the checkout's worker over a Unix socket in the abstract namespace and
exits with the job's status. The worker imports the modules the adapter imports at its top
level the first time a rule's adapter arrives, then forks one child per job. The child takes
the job's standard streams (passed as file descriptors), working directory, argv and
environment and runs the Snakemake script exactly as a fresh process would, so each job keeps
its own files, manifest and fingerprint; Snakemake still schedules, reruns and refuses every
job on its own.

The worker's name digests what a child would otherwise import differently: the interpreter,
``sys.path``, the environment and the bytes of every module of the package. A changed line of
code or a changed variable therefore reaches a new worker, never an old one. A client that
dies (Snakemake killed, a job cancelled) closes its socket, and the worker kills that job's
child and its process group before it writes more. The worker exits once it has had no job
for ``IDLE`` seconds. ``MAGLEV_WORKER=0`` runs every job in its own process, as under SLURM
(``SLURM_JOB_ID`` set), where the jobs of one DAG land on other nodes.
"""

from __future__ import annotations

import ast
import hashlib
import importlib
import json
import os
import pickle
import selectors
import signal
import socket
import struct
import subprocess
import sys
import time
import traceback
from pathlib import Path

OFF = "MAGLEV_WORKER"  # "0": every job in its own process
CHILD = "MAGLEV_WORKER_CHILD"  # set in a child: the adapter runs where it is
IDLE = 20.0  # s without a job after which a worker exits (MAGLEV_WORKER_IDLE sets another)
START = 60.0  # s a client waits for a new worker to answer before it runs the job itself
STATUS = struct.Struct("!i")


def package_dir() -> Path:
    import maglev_bridge

    return Path(maglev_bridge.__file__).resolve().parent


def worker_key(environ: dict[str, str] | None = None) -> str:
    """The digest that names a worker: interpreter, import path, environment (less this
    module's own switches) and the bytes of every module of the package."""
    env = dict(os.environ if environ is None else environ)
    for own in (OFF, CHILD):
        env.pop(own, None)
    h = hashlib.sha256()
    h.update(json.dumps([sys.executable, sys.version, sys.path, sorted(env.items())]).encode())
    root = package_dir()
    for path in sorted(root.rglob("*.py")):
        h.update(str(path.relative_to(root)).encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()[:40]


def address(key: str) -> str:
    return f"\0maglev-bridge-worker-{key}"


def _connect(key: str) -> socket.socket | None:
    conn = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        conn.connect(address(key))
    except OSError:
        conn.close()
        return None
    return conn


def _spawn(key: str) -> subprocess.Popen:
    """Start a worker for ``key`` in its own session (it outlives this client)."""
    boot = (
        "import sys; sys.path[:] = __import__('json').loads(sys.argv[1]); "
        "from maglev_bridge.pipeline.worker import serve; serve(sys.argv[2])"
    )
    return subprocess.Popen(
        [sys.executable, "-c", boot, json.dumps(sys.path), key],
        stdin=subprocess.DEVNULL,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
        env={k: v for k, v in os.environ.items() if k != OFF},
    )


def enabled() -> bool:
    env = os.environ
    return env.get(OFF, "1") != "0" and CHILD not in env and "SLURM_JOB_ID" not in env


def forward(adapter: str) -> None:
    """Run this Snakemake script job (the script Python was started with, Snakemake's copy of
    ``adapter`` behind its preamble) in the checkout's worker and exit with its status. Returns,
    so that the job runs in this process, when the worker is off, inside a worker's child, or
    when no worker answers within ``START`` s."""
    if not enabled():
        return
    key = worker_key()
    conn = _connect(key)
    if conn is None:
        spawned = _spawn(key)
        deadline = time.monotonic() + START
        while conn is None and time.monotonic() < deadline:
            if spawned.poll() not in (None, 0):  # it failed to start: run here
                return
            time.sleep(0.02)
            conn = _connect(key)
        if conn is None:
            return
    request = pickle.dumps(
        {"script": os.path.abspath(sys.argv[0]), "cwd": os.getcwd(), "argv": sys.argv,
         "env": dict(os.environ)}
    )  # fmt: skip
    sys.stdout.flush()
    sys.stderr.flush()
    with conn:
        socket.send_fds(conn, [STATUS.pack(len(request)) + request], [0, 1, 2])
        answer = _read(conn, STATUS.size)
    if answer is None:
        print(f"maglev-bridge: the worker ended {adapter} without a status", file=sys.stderr)
        os._exit(1)
    os._exit(STATUS.unpack(answer)[0])


def _read(conn: socket.socket, n: int) -> bytes | None:
    data = b""
    while len(data) < n:
        chunk = conn.recv(n - len(data))
        if not chunk:
            return None
        data += chunk
    return data


def _top_level_imports(script: str) -> list[str]:
    """Modules the adapter imports at its top level (what every job of its rule needs)."""
    try:
        tree = ast.parse(Path(script).read_text())
    except (OSError, SyntaxError):
        return []
    names = []
    for node in tree.body:
        if isinstance(node, ast.Import):
            names += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names.append(node.module)
    return names


def _preload(script: str, done: set[str]) -> None:
    for name in _top_level_imports(script):
        if name not in done:
            done.add(name)
            try:
                importlib.import_module(name)
            except Exception:  # noqa: BLE001 - the child raises it where the job can show it
                pass


def _load_compiled(seen: dict[str, int]) -> None:
    """Load into the worker every compiled overload in numba's cache of the package's loaded
    functions whose index changed since ``seen`` (path -> mtime), so that a child starts
    with the coupled loop in memory instead of loading it itself. Only entries compiled
    for this CPU (numba's magic tuple) are loaded: nothing is compiled here."""
    from numba.core.caching import FunctionCache
    from numba.core.registry import CPUDispatcher

    for name, module in list(sys.modules.items()):
        if not name.startswith("maglev_bridge.") or module is None:
            continue
        for f in list(vars(module).values()):
            if not (isinstance(f, CPUDispatcher) and isinstance(f._cache, FunctionCache)):
                continue
            index = f._cache._cache_file
            try:
                mtime = os.stat(index._index_path).st_mtime_ns
            except OSError:
                continue
            if seen.get(index._index_path) == mtime:
                continue
            seen[index._index_path] = mtime
            magic = f.targetctx.codegen().magic_tuple()
            for key in index._load_index():
                if key[1] == magic and key[0] not in f.overloads:
                    f.compile(key[0])


def _child(request: dict, fds: list[int]) -> None:
    """The forked child: become the job's process and run its script (never returns)."""
    status = 1
    try:
        os.setpgid(0, 0)
        for target, fd in enumerate(fds[:3]):
            os.dup2(fd, target)
        for fd in fds:
            os.close(fd)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        os.environ[CHILD] = "1"
        sys.argv = list(request["argv"])
        import runpy

        runpy.run_path(request["script"], run_name="__main__")
        status = 0
    except SystemExit as done:
        code = done.code
        status = code if isinstance(code, int) else (0 if code is None else 1)
        if code is not None and not isinstance(code, int):
            print(code, file=sys.stderr)
    except BaseException:  # noqa: BLE001 - a job's error is its status and traceback
        traceback.print_exc()
    finally:
        try:
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(status)


def serve(key: str) -> None:
    """The worker's loop: accept jobs, fork a child for each, report each child's status to
    its client, kill a child whose client has gone, exit after ``IDLE`` s without a job."""
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        listener.bind(address(key))
    except OSError:  # another client's worker took the name first: it serves
        return
    listener.listen(64)
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    sel = selectors.DefaultSelector()
    sel.register(listener, selectors.EVENT_READ, "accept")
    jobs: dict[int, tuple[socket.socket, int]] = {}  # pidfd -> (client, pid)
    preloaded: set[str] = set()
    compiled: dict[str, int] = {}  # numba cache index -> mtime loaded
    idle, idle_since = float(os.environ.get("MAGLEV_WORKER_IDLE", IDLE)), time.monotonic()
    while True:
        if not jobs and time.monotonic() - idle_since > idle:
            return
        for selected, _ in sel.select(timeout=min(1.0, idle)):
            what = selected.data
            if what == "accept":
                conn, _ = listener.accept()
                started = _start(conn, preloaded, compiled, listener, jobs, sel)
                if not started:
                    conn.close()
            elif what[0] == "done":
                pidfd = what[1]
                conn, pid = jobs.pop(pidfd)
                _, wait_status = os.waitpid(pid, 0)
                sel.unregister(pidfd)
                if _registered(sel, conn):
                    sel.unregister(conn)
                os.close(pidfd)
                try:
                    conn.sendall(STATUS.pack(os.waitstatus_to_exitcode(wait_status)))
                except OSError:
                    pass
                conn.close()
                idle_since = time.monotonic()
            else:  # the client's socket: readable only when it has gone
                conn, pid = jobs[what[1]]
                sel.unregister(conn)
                _kill(pid)


def _registered(sel: selectors.BaseSelector, conn: socket.socket) -> bool:
    try:
        sel.get_key(conn)
    except KeyError:
        return False
    return True


def _kill(pid: int) -> None:
    """SIGKILL a child's process group (it and what it started), or the child alone."""
    for kill in (os.killpg, os.kill):
        try:
            kill(pid, signal.SIGKILL)
            return
        except ProcessLookupError:
            continue


def _start(conn, preloaded, compiled, listener, jobs, sel) -> bool:
    conn.settimeout(10.0)
    fds: list[int] = []
    try:
        head, fds, _, _ = socket.recv_fds(conn, STATUS.size, 3)
        body = _read(conn, STATUS.unpack(head)[0]) if len(head) == STATUS.size else None
    except OSError:
        body = None
    if body is None or len(fds) != 3:  # a broken request: its descriptors are not kept
        for fd in fds:
            os.close(fd)
        return False
    request = pickle.loads(body)
    _preload(request["script"], preloaded)
    if "numba" in sys.modules:
        try:
            _load_compiled(compiled)
        except Exception:  # noqa: BLE001 - a child loads what it needs itself
            pass
    sys.stdout.flush()
    sys.stderr.flush()
    pid = os.fork()
    if pid == 0:
        listener.close()
        conn.close()
        for client, _ in jobs.values():
            client.close()
        _child(request, fds)
    try:
        os.setpgid(pid, pid)  # also in the child: whichever runs first
    except OSError:
        pass
    for fd in fds:
        os.close(fd)
    conn.settimeout(None)
    pidfd = os.pidfd_open(pid)
    jobs[pidfd] = (conn, pid)
    sel.register(pidfd, selectors.EVENT_READ, ("done", pidfd))
    sel.register(conn, selectors.EVENT_READ, ("gone", pidfd))
    return True
