"""One function per Snakemake rule: paths and config sections in, files out.

Each stage does its I/O through ``io`` and calls pure functions of the lower floors; the
workflow scripts only redirect the log and call one of these.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from . import compare as comparison
from . import io, local_study, metrics, modal, studies
from .config import parameter_table
from .fe.bridge import build_mesh
from .fe.static import uniform_line_load
from .pipeline.log import log
from .train import build_train

Paths = list[str | Path]


def table2(npz_a: str | Path, npz_b: str | Path, wavelengths: list[float], csv: str | Path) -> None:
    """Table 2: typical overall modes of A and B and six local F-rail modes of A."""
    basis_a, _ = io.load_npz(npz_a)
    basis_b, _ = io.load_npz(npz_b)
    rows = modal.table2_rows(basis_a, basis_b, wavelengths)
    io.save_table(
        csv,
        pd.DataFrame(rows)[
            ["model", "mode_type", "mode", "description", "freq_hz", "wavelength_m"]
        ],
    )


def metrics_stage(sim_npz: str | Path, metrics_cfg: dict[str, Any], json: str | Path) -> None:
    """Scalar metrics of one coupled run."""
    run, meta = io.load_npz(sim_npz)
    io.save_json(json, metrics.run_metrics(run, meta, metrics_cfg))


def modal_summary_stage(
    npz_a: str | Path, npz_b: str | Path, wavelengths: list[float], json: str | Path
) -> None:
    """Modal facts of Table 2 and Fig. 6 for the comparison."""
    (a, meta_a), (b, meta_b) = io.load_npz(npz_a), io.load_npz(npz_b)
    counts = {"A": meta_a["element_counts"]["total"], "B": meta_b["element_counts"]["total"]}
    io.save_json(json, modal.summary(a, b, counts, wavelengths))


def local_study_stage(
    modal_npz: str | Path,
    sim_npz: str | Path,
    wavelengths: list[float],
    damping: dict[str, Any],
    metrics_cfg: dict[str, Any],
    npz: str | Path,
    json: str | Path,
) -> None:
    """Figs. 14-15: contributions and generalised loads of single local modes in a full run."""
    basis, _ = io.load_npz(modal_npz)
    run, meta = io.load_npz(sim_npz)
    arrays, summary = local_study.study(
        basis,
        run,
        meta,
        wavelengths,
        damping,
        min(metrics_cfg["lowpass"]),
        metrics_cfg["spectrum_resolution"],
    )
    io.save_npz(npz, arrays, {"case": meta["case"], "wavelengths": wavelengths}, compress=False)
    io.save_json(json, summary)


def compare_stage(
    reported: str | Path,
    modal_json: str | Path,
    local_json: str | Path,
    case_jsons: dict[str, str | Path],
    prominence: float,
    csv: str | Path,
    identified: dict[str, Any] | None = None,
    bands: str | Path | None = None,
) -> None:
    """results/paper/comparison.csv: every reported value against ours on the default set and,
    with ``identified`` ({"local": json, "cases": {key: json}}), on the identified set
    (columns ``identified``, ``rel_error_identified``, ``status_identified``); with ``bands``
    (results/uq/bands.csv) the 5-95 % band over the unknowns (``p05``, ``p95``, ``inside``)."""
    import yaml

    facts = yaml.safe_load(Path(reported).read_text())
    modal_facts = io.load_json(modal_json)

    def results(local: str | Path, cases: dict[str, str | Path]) -> dict[str, Any]:
        return {"modal": modal_facts, "local": io.load_json(local), "prominence": prominence} | {
            k: io.load_json(p) for k, p in cases.items()
        }

    rows = comparison.compare(facts, results(local_json, case_jsons))
    n_match = sum(r["status"] == "match" for r in rows)
    log.info("paper vs reproduced (default set): %d of %d rows match", n_match, len(rows))
    table = pd.DataFrame(rows)
    if identified:
        other = pd.DataFrame(
            comparison.compare(facts, results(identified["local"], identified["cases"]))
        )
        table["identified"] = other["reproduced"]
        table["rel_error_identified"] = other["rel_error"]
        table["status_identified"] = other["status"]
        log.info(
            "paper vs reproduced (identified set): %d of %d rows match",
            int((other["status"] == "match").sum()),
            len(other),
        )
    if bands:
        band = io.load_table(bands).set_index("id")
        for col in ("p05", "p95", "inside"):
            table[col] = table["id"].map(band[col])
    io.save_table(csv, table)


def table1(config_file: str | Path, csv: str | Path) -> None:
    """Table 1: every parameter with value, unit and source tag, from the config's comments."""
    io.save_table(csv, pd.DataFrame(parameter_table(config_file)))


def render_paper(source: str | Path, root: str | Path, ipynb: str | Path, html: str | Path) -> None:
    """Execute the paper's notebook (jupytext text form) in ``root`` and export one
    self-contained HTML page: figures are embedded as data, code cells are hidden."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient
    from nbconvert import HTMLExporter

    nb = jupytext.read(source)
    t0 = time.perf_counter()
    NotebookClient(
        nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(root)}}
    ).execute()
    log.info("paper executed in %.1f s", time.perf_counter() - t0)
    Path(ipynb).parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(ipynb))
    body, _ = HTMLExporter(
        exclude_input=True,
        exclude_input_prompt=True,
        exclude_output_prompt=True,
        extra_template_basedirs=[str(Path(source).parent / "template")],
        template_name="offline",  # paper/template/offline: no scripts from CDNs
    ).from_notebook_node(nb)
    Path(html).write_text(body)


def speed_sweep_stage(
    metric_jsons: list[str | Path],
    modal_json: str | Path,
    bridge: dict[str, Any],
    track: dict[str, Any],
    train_cfg: dict[str, Any],
    csv: str | Path,
) -> dict[str, Any]:
    """Speed sweep: responses against speed, with the dynamic amplification factor
    DAF = max dynamic / static mid-span deflection under the uniform train load."""
    train = build_train(train_cfg)
    q = 4 * train.static_force / train.module_pitch
    static = {}
    for model in ("A", "B"):
        mesh = build_mesh(bridge, track, model)
        line = "rail_0" if model == "A" else "girder_0"
        static[model] = uniform_line_load(mesh, line, q, bridge["span"] / 2)["girder_0"]
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    table = pd.DataFrame(rows).sort_values(["model", "speed_kmh"])
    table.insert(4, "static_defl", table["model"].map(static))
    table.insert(5, "daf", table["bridge_defl_max"] / table["static_defl"])
    io.save_table(csv, table)
    m = io.load_json(modal_json)
    local = float(np.median([v["freq"] for v in m["local"].values()]))
    marks = studies.resonance_speeds(
        m["f1_A"],
        train.module_pitch,
        local,
        track["support_spacing"],
        (table["speed_kmh"].min(), table["speed_kmh"].max()),
    )
    log.info(
        "speed sweep: %d runs; predicted resonance speeds %s km/h",
        len(table),
        ", ".join(f"{v:.0f} ({w})" for v, w in marks),
    )
    return {"static": static, "resonance": marks, "f_local": local}


def irregularity_stage(metric_jsons: list[str | Path], csv: str | Path) -> None:
    """Random-irregularity study: each response smooth (seed empty) and per seed."""
    metrics_list = [io.load_json(p) for p in metric_jsons]
    rows = studies.metric_rows(metrics_list)
    for row, m in zip(rows, metrics_list, strict=True):
        row["seed"] = int(m["case"].split("_r")[1]) if "_r" in m["case"] else None
    io.save_table(csv, pd.DataFrame(rows))


def track_parameter_stage(
    variants: list[dict[str, Any]],
    modal_npzs: list[str | Path],
    metric_jsons: list[str | Path],
    csv: str | Path,
) -> None:
    """Track-parameter study: local band, local deflection share, bridge 55-75 Hz response and
    suspension-force high band per fastener stiffness and rail-bed spacing."""
    rows = []
    for spec, npz, js in zip(variants, modal_npzs, metric_jsons, strict=True):
        basis, _ = io.load_npz(npz)
        f = basis["freq"][(basis["kind"] == "local") & (basis["freq"] < 100.0)]
        m = io.load_json(js)
        rows.append(
            {
                **spec,
                "local_min_hz": f.min(),
                "local_median_hz": float(np.median(f)),
                "n_local_below_100": len(f),
                "rail_local_share": m["rail_local_share"],
                "rail_local_defl_max": m["rail_local_defl_max"],
                "bridge_acc80_max": m["bridge_acc80_max"],
                "bridge_acc_local_amp": m["bridge_acc_local_amp"],
                "rail_acc80_max": m["rail_acc80_max"],
                "force_local_amp": m["force_local_amp"],
            }
        )
    io.save_table(csv, pd.DataFrame(rows))


def collect_metrics(metric_jsons: list[str | Path], csv: str | Path) -> None:
    """A study table from any set of runs: one row of the common metrics per case."""
    rows = studies.metric_rows([io.load_json(p) for p in metric_jsons])
    io.save_table(csv, pd.DataFrame(rows))
