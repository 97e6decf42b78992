"""One folder, one config (pipeline.folders): the default config's results in results/, any
other config's in results/runs/<name>/; an override run never changes a file of the default
folder, and a target in another config's folder is refused, naming the one to ask for."""

from pathlib import Path

import pytest
import yaml

from conftest import ROOT, scratch, snakemake_in
from maglev_bridge.pipeline.folders import FolderError, differences, results_folder

DEFAULT = yaml.safe_load((ROOT / "workflow/config/config.yaml").read_text())


def _with(config, dotted, value):
    out = yaml.safe_load(yaml.safe_dump(config))
    *parents, leaf = dotted.split(".")
    node = out
    for key in parents:
        node = node[key]
    node[leaf] = value
    return out


def test_the_default_config_and_an_identical_override_share_results():
    assert results_folder(DEFAULT, DEFAULT) == "results"
    assert results_folder(DEFAULT, DEFAULT, ["same.yaml"]) == "results"  # changes nothing


def test_another_config_is_named_after_its_files_or_its_run_key():
    zeta = _with(DEFAULT, "bridge.damping.zeta", 0.03)
    assert [k for k, _ in differences(DEFAULT, zeta)] == ["bridge.damping.zeta"]
    assert results_folder(zeta, DEFAULT, ["/x/zeta.yaml"]) == "results/runs/zeta"
    assert (
        results_folder(zeta, DEFAULT, ["a/smoke.yaml", "b/zeta.yml"]) == "results/runs/smoke+zeta"
    )
    assert results_folder({**zeta, "run": "mine"}, DEFAULT, ["zeta.yaml"]) == "results/runs/mine"
    assert results_folder({**DEFAULT, "run": "same"}, DEFAULT) == "results/runs/same"


def test_an_unnamed_or_badly_named_folder_is_refused_naming_the_key():
    zeta = _with(DEFAULT, "bridge.damping.zeta", 0.03)
    with pytest.raises(
        FolderError,
        match=r"differs from the default at bridge\.damping\.zeta .*"
        r"--config run=NAME",
    ):
        results_folder(zeta, DEFAULT)
    for bad in ("a/b", "", "..", "-x", "x" * 65, 3):
        with pytest.raises(FolderError, match="run: .* names a results folder"):
            results_folder({**zeta, "run": bad}, DEFAULT)


def _files(folder: Path) -> dict[str, tuple[bytes, int]]:
    """Every file under ``folder`` but runs/, with its bytes and mtime."""
    return {
        str(p.relative_to(folder)): (p.read_bytes(), p.stat().st_mtime_ns)
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.relative_to(folder).parts[0] != "runs"
    }


def test_an_override_run_never_changes_the_default_folder(tmp_path):
    """Table 1 of the default config, then of a zeta = 0.03 file: the override's Table 1 and
    resolved config are in results/runs/zeta/ and say 0.03; every byte and mtime of results/
    is as before; asking the override for results/tables/table1.csv is refused (it was how an
    override rewrote the default Table 1)."""
    work = scratch(tmp_path / "work")
    (work / "zeta.yaml").write_text("bridge:\n  damping: {zeta: 0.03}\n")
    for _ in range(2):  # the second finds it current (and caches the digests)
        done = snakemake_in(work, "results/tables/table1.csv")
        assert done.returncode == 0, done.stderr[-3000:]
    before = _files(work / "results")
    assert "tables/table1.csv" in before and "provenance/.digests" in before
    done = snakemake_in(work, "results/runs/zeta/tables/table1.csv", "--configfile", "zeta.yaml")
    assert done.returncode == 0, done.stderr[-3000:]
    ours = (work / "results/runs/zeta/tables/table1.csv").read_text()
    assert "bridge.damping.zeta,0.03," in ours and "override" in ours
    resolved = yaml.safe_load((work / "results/runs/zeta/config/resolved.yaml").read_text())
    assert resolved["bridge"]["damping"]["zeta"] == 0.03
    refused = snakemake_in(work, "results/tables/table1.csv", "--configfile", "zeta.yaml")
    assert refused.returncode != 0
    assert (
        "results/tables/table1.csv is in the results folder of another config: this "
        "config's results go to results/runs/zeta/ (ask for "
        "results/runs/zeta/tables/table1.csv)"
    ) in refused.stderr
    again = snakemake_in(work, "results/runs/zeta/tables/table1.csv")  # the default config
    assert again.returncode != 0 and "go to results/ (ask for results/tables" in again.stderr
    assert _files(work / "results") == before
    assert "bridge.damping.zeta,0.02," in (work / "results/tables/table1.csv").read_text()
