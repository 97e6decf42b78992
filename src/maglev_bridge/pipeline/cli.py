"""The command line, ``maglev-bridge`` (README "Command line"): one coupled run in this process,
what the config builds, a result file's contents, the paper-against-ours table, histories and
modal bases out, and the whole DAG.

argparse (the standard library): seven sub-commands with a few options each need nothing a
third-party parser adds, and each command imports only what it uses (``list`` answers in a
few seconds, most of them the config's validation). A command that fails on bad input prints
one line per problem, naming the key or the file, and exits with status 2.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[3]  # the project whose src/ this package is
CONFIG = ROOT / "workflow" / "config" / "config.yaml"
RUN_DIR = Path("results") / "cli"  # where `run` writes (never a file of the DAG)


class UsageError(ValueError):
    """Bad input on the command line: a key, a value, a case or a file."""


def _yaml(path: Path | str) -> dict[str, Any]:
    import yaml

    p = Path(path)
    if not p.is_file():
        raise UsageError(f"config file {str(p)!r} does not exist")
    try:
        loaded = yaml.safe_load(p.read_text()) or {}
    except (UnicodeDecodeError, yaml.YAMLError) as e:
        raise UsageError(f"config file {str(p)!r} is not YAML ({_first_line(e)})") from None
    if not isinstance(loaded, dict):
        raise UsageError(f"config file {str(p)!r} is not a mapping of sections")
    return loaded


def _first_line(error: Exception) -> str:
    return (str(error).strip().splitlines() or [type(error).__name__])[0]


def set_value(config: dict[str, Any], assignment: str) -> dict[str, Any]:
    """``config`` with ``key=value`` set (``value`` read as YAML: ``2e-4``, ``[20, 80]``,
    ``point``); a key whose section does not exist is refused naming it, a new leaf is left to
    the schema (which names it)."""
    import yaml

    from .cases import merge

    key, sep, text = assignment.partition("=")
    if not sep or not key:
        raise UsageError(f"--set {assignment!r}: expected key=value (e.g. train.l_s=0.75)")
    *path, leaf = key.split(".")
    node: Any = config
    for i, part in enumerate(path):
        if not isinstance(node, dict) or part not in node:
            where = ".".join(path[:i]) or "the config"
            known = sorted(node) if isinstance(node, dict) else []
            raise UsageError(f"--set {key}: {where} has no key {part!r} (known: {known})")
        node = node[part]
    if not isinstance(node, dict):
        raise UsageError(f"--set {key}: {'.'.join(path)} is not a section")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise UsageError(f"--set {key}: {text!r} is not a YAML value ({_first_line(e)})") from None
    override: dict[str, Any] = {leaf: value}
    for part in reversed(path):
        override = {part: override}
    return merge(config, override)


def resolved_config(configs: list[str], sets: list[str]) -> dict[str, Any]:
    """The default config, each ``--config`` file merged over it in order (as Snakemake's
    ``--configfile``), then each ``--set``; validated as the DAG validates it."""
    from .cases import merge
    from .validate import validate

    config = _yaml(CONFIG)
    for path in configs:
        config = merge(config, _yaml(path))
    for assignment in sets:
        config = set_value(config, assignment)
    return validate(config)


def run_case_in_process(config: dict[str, Any], name: str):
    """(histories, meta) of case ``name`` of ``config``, made as the DAG's modal and simulate
    jobs make them (``modal.variant_basis``, ``simulate.case_run``)."""
    from .cases import case_sections, expand, modal_sections
    from .modal import variant_basis
    from .simulate import case_run

    variants, cases = expand(config)
    if name not in cases:
        raise UsageError(f"case {name!r} is not a case of this config (known: {sorted(cases)})")
    case = cases[name]
    modal = {k: config["modal"][k] for k in ("f_max", "local_energy_share")}
    basis, basis_meta = variant_basis(modal_sections(config, variants, case["model"]), modal,
                                      case["model"])  # fmt: skip
    return case_run(basis, basis_meta, case, case_sections(config, variants, case), name)


def metrics_table(metrics: dict[str, Any], metrics_cfg: dict[str, Any] | None = None) -> str:
    """The metrics of a run as an aligned table: name, value, unit and meaning (the rows of
    ``maglev_bridge.quantities``, as ``results/README.md``; ``metrics_cfg`` adds the bands'
    ranges); a key without a row shows "?"."""
    from .. import quantities

    def row(k: str, v: Any) -> tuple[str, ...]:
        q = quantities.describe(k, metrics_cfg) if quantities.match(k) else None
        text = f"{v:.6g}" if isinstance(v, float) else str(v)
        return (k, text, q.unit, q.meaning) if q else (k, text, "?", "?")

    rows = [row(k, v) for k, v in metrics.items()]
    width = max(len(k) for k, *_ in rows)
    return "\n".join(f"{k:<{width}}  {v:>12}  {u:<6} {m}" for k, v, u, m in rows)


def cmd_run(args: argparse.Namespace) -> int:
    import logging

    from ..interaction.coupling import SimulationError
    from ..interaction.state import SINGLE
    from . import io
    from .metrics import metrics_stage

    config = resolved_config(args.config, args.set)
    out = Path(args.out or RUN_DIR / f"{args.case}.npz")
    logging.basicConfig(level=logging.INFO, format="%(message)s", stream=sys.stderr)
    try:
        history, meta = run_case_in_process(config, args.case)
    except SimulationError as e:  # a refused run is a result: said, nothing written
        print(f"maglev-bridge run: {e}", file=sys.stderr)
        return 1
    meta["command"] = {"config": args.config, "set": args.set}
    io.save_npz(out, history.arrays(), meta, compress=False, single=SINGLE)
    metrics_stage(out, config["metrics"], out.with_suffix(".json"))  # rule metrics' own stage
    metrics = io.load_json(out.with_suffix(".json"))
    print(metrics_table(metrics, config["metrics"]))
    print(f"wrote {out} and {out.with_suffix('.json')}")
    return 0


def cmd_list(args: argparse.Namespace) -> int:
    from ..catalogue import STUDIES
    from ..report.registry import FIGURES
    from .cases import expand

    config = resolved_config(args.config, args.set)
    variants, cases = expand(config)
    print("structures:", ", ".join(config["structures"]))
    print("models:")
    for name, m in config["models"].items():
        built = f"structure {m['structure']}" if "structure" in m else f"basis {m['basis']}"
        print(f"  {name:<12} {built}, track {m['track']}")
    print("variants:", ", ".join(v for v in variants if v not in config["models"]) or "-")
    print("vehicles:")
    for name, v in config["vehicles"].items():
        default = " (the default)" if name == config["vehicle"] else ""
        print(f"  {name:<12} {v['type']}{default}")
    print("cases:")
    for name, c in cases.items():
        extra = {k: v for k, v in c.items() if k not in ("model", "speed_kmh")}
        more = f" {json.dumps(extra)}" if extra else ""
        print(f"  {name:<22} model {c['model']:<10} {c['speed_kmh']:g} km/h{more}")
    print("studies:")
    for name in config.get("studies", {}):
        print(f"  {name:<22} kind {STUDIES[name].kind:<16} results/studies/{name}.csv")
    for name, spec in config.get("sweeps", {}).items():
        axes = ", ".join(["models", "speeds", *(a for a in ("vehicles", "parameter") if a in spec)])
        print(f"  {name:<22} sweep of {axes:<11} results/studies/{name}.csv")
    print("figures:")
    for name, f in FIGURES.items():
        print(f"  {name:<22} results/figures/{f.stem}.png  ({f.group})")
    return 0


def _describe_npz(path: Path) -> str:
    import numpy as np

    from ..interaction.state import units
    from . import io

    arrays, meta = io.load_npz(path)
    lines = [f"{path}: format {meta.get('format', '?')}"]
    for k, v in meta.items():
        if k in ("format", "config"):
            continue
        text = json.dumps(v, default=str)
        lines.append(f"  {k}: {text if len(text) <= 90 else text[:87] + '...'}")
    lines.append("channels:")
    for k, a in arrays.items():
        unit = units().get(k, "-")
        lo, hi = (float(np.min(a)), float(np.max(a))) if a.size and a.dtype.kind in "fi" else (0, 0)
        lines.append(f"  {k:<14} {str(a.shape):<16} {str(a.dtype):<8} {unit:<14}"
                     f" {lo:.4g} .. {hi:.4g}")  # fmt: skip
    return "\n".join(lines)


def cmd_show(args: argparse.Namespace) -> int:
    path = Path(args.file)
    if not path.is_file():
        raise UsageError(f"file {args.file!r} does not exist")
    if path.suffix == ".npz":
        print(_describe_npz(path))
    elif path.suffix == ".json":
        try:
            data = json.loads(path.read_text())
        except (UnicodeDecodeError, ValueError) as e:
            raise UsageError(f"file {args.file!r} is not JSON ({_first_line(e)})") from None
        if isinstance(data, dict) and "case" in data:
            print(metrics_table(data))
        else:
            print(json.dumps(data, indent=2))
    elif path.suffix == ".csv":
        import pandas as pd

        table = _read_table(path)
        with pd.option_context("display.width", 160, "display.max_rows", 200):
            print(table.to_string(index=False))
    else:
        raise UsageError(f"file {args.file!r}: show reads .npz, .json and .csv files")
    return 0


def _read_table(path: Path):
    """A CSV file, or a refusal naming it."""
    import pandas as pd

    try:
        return pd.read_csv(path)
    except (UnicodeDecodeError, pd.errors.ParserError, pd.errors.EmptyDataError) as e:
        raise UsageError(f"file {str(path)!r} is not a CSV table ({_first_line(e)})") from None


COMPARISON = Path("results") / "paper" / "comparison.csv"
CELL = 28  # characters of a relation's text shown in the terminal (the file has all of it)


def _cell(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    text = str(value)
    return text if len(text) <= CELL else text[: CELL - 3] + "..."


def cmd_compare(args: argparse.Namespace) -> int:

    path = Path(args.file)
    if not path.is_file():
        raise UsageError(
            f"{path} does not exist: make it with `maglev-bridge reproduce {COMPARISON}`"
        )
    table = _read_table(path)
    if not {"id", "paper", "reproduced", "status"} <= set(table):
        raise UsageError(f"{path}: not a comparison table (no id, paper, reproduced, status)")
    wanted = ["id", "unit", "paper", "reproduced", "status", "identified", "status_identified"]
    shown = table[[c for c in wanted if c in table]].fillna("").map(_cell)
    print(shown.to_string(index=False))
    for column, label in (("status", "default set"), ("status_identified", "identified set")):
        if column in table:
            n = int((table[column] == "match").sum())
            print(f"{label}: {n} of {len(table)} rows match")
    return 0


def _result(folders: tuple[Path, ...], name: str) -> Path | None:
    """``name`` in the first of ``folders`` (relative to the working directory, then to the
    checkout) that holds it; an ``.npz`` path as given."""
    if Path(name).suffix == ".npz":
        return Path(name) if Path(name).is_file() else None
    for folder in folders:
        for base in (Path.cwd(), ROOT):
            if (base / folder / f"{name}.npz").is_file():
                return base / folder / f"{name}.npz"
    return None


def _run_file(case: str) -> Path:
    """The npz of ``case``: a path as given, else the DAG's ``results/sim/CASE.npz``, else what
    ``run`` wrote (``results/cli/CASE.npz``)."""
    found = _result((Path("results") / "sim", RUN_DIR), case)
    if found is None:
        raise UsageError(
            f"no run of case {case!r} (results/sim/{case}.npz or {RUN_DIR}/{case}.npz): make it "
            f"with `maglev-bridge reproduce results/sim/{case}.npz` or `maglev-bridge run {case}`"
        )
    return found


def _modules(text: str) -> list[int] | None:
    if text == "all":
        return None
    try:
        return [int(m) for m in text.split(",")]
    except ValueError:
        raise UsageError(f"--modules {text!r}: 'all' or module numbers, e.g. 1,2") from None


def cmd_export(args: argparse.Namespace) -> int:
    from . import io
    from .export import export

    source = _run_file(args.case)
    run, meta = io.load_npz(source)
    suffix = {"uff58": ".uff", "csv": ".csv"}[args.format]
    out = Path(args.out or Path("results") / "export" / f"{meta['case']}{suffix}")
    try:
        chans = export(run, meta, args.format, out, _modules(args.modules))
    except ValueError as e:
        raise UsageError(str(e)) from None
    print(f"wrote {out}: {len(chans)} channels of {len(run['t'])} samples from {source}")
    return 0


def cmd_export_basis(args: argparse.Namespace) -> int:
    from . import io
    from .modal_files import write_csv, write_uff

    source = _result((Path("results") / "modal",), args.model)
    if source is None:
        raise UsageError(
            f"no basis of model {args.model!r} (results/modal/{args.model}.npz): "
            f"make it with `maglev-bridge reproduce results/modal/{args.model}.npz`"
        )
    basis, meta = io.load_npz(source)
    if "nodes_girder" not in basis:
        raise UsageError(f"{source}: a basis of an older version (no line nodes): remake it")
    suffix = ".uff" if args.format == "uff" else ""
    out = Path(args.out or Path("results") / "export" / f"{meta['model']}_basis{suffix}")
    (write_uff if args.format == "uff" else write_csv)(out, basis)
    print(f"wrote {out}: {len(basis['freq'])} modes of model {meta['model']} from {source}")
    return 0


def cmd_reproduce(args: argparse.Namespace) -> int:
    command = [sys.executable, "-m", "snakemake", "--cores", str(args.cores), *args.targets]
    if args.dry_run:
        command.append("--dry-run")
    for path in args.config:
        command += ["--configfile", str(Path(path).resolve())]
    print(" ".join(command), flush=True)
    return subprocess.run(command, cwd=ROOT).returncode


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="maglev-bridge", description=__doc__.split("\n\n")[0].replace("``", "")
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def with_config(s: argparse.ArgumentParser) -> None:
        s.add_argument(
            "--config",
            action="append",
            default=[],
            metavar="FILE",
            help="YAML merged over workflow/config/config.yaml (repeatable)",
        )
        s.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                       help="set a dotted config key, value as YAML (repeatable)")  # fmt: skip

    s = sub.add_parser("run", help="one coupled run in this process; prints its metrics")
    s.add_argument("case", help="a case of the config (see `maglev-bridge list`)")
    with_config(s)
    s.add_argument("--out", help=f"npz to write (default {RUN_DIR}/CASE.npz; metrics beside it)")
    s.set_defaults(func=cmd_run)
    s = sub.add_parser("list", help="structures, models, variants, vehicles, cases, studies, ...")
    with_config(s)
    s.set_defaults(func=cmd_list)
    s = sub.add_parser("show", help="an npz's meta and channels, a metrics file as a table")
    s.add_argument("file")
    s.set_defaults(func=cmd_show)
    s = sub.add_parser("compare", help="the paper's values against ours, in the terminal")
    s.add_argument("--file", default=str(ROOT / COMPARISON), help="comparison table to show")
    s.set_defaults(func=cmd_compare)
    s = sub.add_parser("export", help="a run's histories as UFF dataset 58 or CSV")
    s.add_argument("case", help="a case (its results/sim or results/cli npz) or an npz path")
    s.add_argument("--format", choices=("uff58", "csv"), default="uff58")
    s.add_argument("--modules", default="1", help="modules whose force points to export: "
                   "numbers from the nose (1,2) or all (default 1)")  # fmt: skip
    s.add_argument("--out", help="file to write (default results/export/CASE.uff or .csv)")
    s.set_defaults(func=cmd_export)
    s = sub.add_parser("export-basis", help="a modal basis as a CSV folder or a UFF file")
    s.add_argument("model", help="a model variant (its results/modal npz) or an npz path")
    s.add_argument("--format", choices=("csv", "uff"), default="csv")
    s.add_argument("--out", help="folder or file (default results/export/MODEL_basis[.uff])")
    s.set_defaults(func=cmd_export_basis)
    s = sub.add_parser("reproduce", help="the DAG (snakemake), all targets unless named")
    s.add_argument("targets", nargs="*", help="files to make (default: everything)")
    s.add_argument("--cores", type=int, default=2)
    s.add_argument("-n", "--dry-run", action="store_true", help="list the jobs, run none")
    s.add_argument("--config", action="append", default=[], metavar="FILE",
                   help="a --configfile for snakemake (repeatable)")  # fmt: skip
    s.set_defaults(func=cmd_reproduce)
    return p


def project_of(folder: Path) -> Path | None:
    """The project ``folder`` lies in: its nearest ancestor (itself included) with a
    ``Snakefile`` and ``src/maglev_bridge``; None outside any."""
    for base in (folder, *folder.parents):
        if (base / "Snakefile").is_file() and (base / "src" / "maglev_bridge").is_dir():
            return base.resolve()
    return None


REEXEC = "MAGLEV_BRIDGE_CLI_PROJECT"  # set on the re-executed command: the project it runs


def own_code(argv: list[str]) -> None:
    """Run the code of the project the working directory is in: a copy of the project that
    uses another checkout's venv imports that checkout's package, so the command re-executes
    itself with this project's src/ first on PYTHONPATH; if that still imports another
    package, it is refused naming both paths (``provenance.check_package``)."""
    import os

    project = project_of(Path.cwd())
    if project is None or project == ROOT:
        return
    if os.environ.get(REEXEC) == str(project):
        from .provenance import check_package

        check_package(project)  # raises: PYTHONPATH did not reach the import
    env = dict(os.environ, **{REEXEC: str(project)})
    env["PYTHONPATH"] = os.pathsep.join(
        p for p in (str(project / "src"), os.environ.get("PYTHONPATH")) if p
    )
    os.execve(sys.executable, [sys.executable, "-m", "maglev_bridge", *argv], env)


def _refusals() -> tuple[type[Exception], ...]:
    """What bad input raises (imported when one is raised: a command imports what it uses)."""
    from .config import ConfigError
    from .io import InputFileError
    from .modal_files import BasisFileError
    from .provenance import ProvenanceError

    return UsageError, ConfigError, InputFileError, BasisFileError, ProvenanceError


def main(argv: list[str] | None = None) -> int:
    if argv is None:  # a command, not a call in process
        from .provenance import ProvenanceError

        try:
            own_code(sys.argv[1:])
        except ProvenanceError as e:
            print(f"maglev-bridge: {e}", file=sys.stderr)
            return 2
    args = parser().parse_args(argv)
    try:
        return args.func(args)
    except (ValueError, OSError) as e:  # the refusals of bad input are of these kinds
        if not isinstance(e, _refusals()):
            raise
        print(f"maglev-bridge {args.command}: {e}", file=sys.stderr)  # one line, naming it
        return 2
    except BrokenPipeError:  # the reader (``| head``) has what it wanted
        sys.stderr.close()
        return 0


if __name__ == "__main__":
    sys.exit(main())
