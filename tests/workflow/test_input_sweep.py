"""Every leaf of the smoke config mutated (negative, zero, a million times larger, 1e30, NaN,
+-inf, null, an integer as a float, a word, a list emptied or reversed), one at a time, and
validated as the DAG validates it
(``validate.validate``): no mutation may crash, and a refusal's first message names the mutated
key or a parent of it. Every accepted mutation is then dry-run by Snakemake (``snakemake -n``
of rule all), batched: the mutations of distinct leaves in one config, a failing batch split
in halves down to the mutation that fails. About a minute for ~1100 mutations, and the dry
runs."""

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml

from conftest import scratch, snakemake_in
from maglev_bridge.pipeline import config as cfg
from maglev_bridge.pipeline import validate as validation
from maglev_bridge.pipeline.cases import merge

ROOT = Path(__file__).resolve().parents[2]


def smoke() -> dict[str, Any]:
    read = [
        yaml.safe_load((ROOT / f"workflow/config/{n}.yaml").read_text())
        for n in ("config", "smoke")
    ]
    return merge(*read)


def default() -> dict[str, Any]:
    return yaml.safe_load((ROOT / "workflow/config/config.yaml").read_text())


def leaves(node: Any, path: tuple = ()):
    """(path, value) of every leaf; a list of numbers is a leaf and so is each number in it."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, (*path, k))
        return
    yield path, node
    if isinstance(node, list) and all(isinstance(x, int | float) for x in node):
        for i, x in enumerate(node):
            yield (*path, i), x


NON_FINITE = [float("nan"), float("inf"), -float("inf")]


def mutations(value: Any) -> list[Any]:
    if isinstance(value, bool):
        return [not value, "bogus", None]
    if isinstance(value, int):  # an integer-valued float too: 2.0 is no count or index
        return [-abs(value) if value else -1, 0, value * 10**6 if value else 10**6, "bogus",
                float(value), *NON_FINITE, None, 1e30]  # fmt: skip
    if isinstance(value, float):
        return [-abs(value) if value else -1, 0, value * 1e6 if value else 1e6, "bogus",
                *NON_FINITE, None, 1e30]  # fmt: skip
    if isinstance(value, str):
        return ["bogus", 7, None]
    if isinstance(value, list):
        changed = [[], "bogus", None]
        return [*changed, list(reversed(value))] if len(value) > 1 else changed
    return ["bogus", None]


def mutated(config: dict[str, Any], path: tuple, value: Any) -> dict[str, Any]:
    out = copy.deepcopy(config)
    node = out
    for part in path[:-1]:
        node = node[part]
    node[path[-1]] = value
    return out


def sweep(config: dict[str, Any]):
    """(path, value, outcome) per mutation: None when accepted, else the first message."""
    for path, value in list(leaves(config)):
        for m in mutations(value):
            try:
                validation.validate(mutated(config, path, m))
                yield path, m, None
            except cfg.ConfigError as e:
                yield path, m, str(e).splitlines()[1].strip()


def names_key_or_parent(message: str, path: tuple) -> bool:
    keys = [".".join(map(str, path[:i])) for i in range(len(path), 0, -1)]
    return any(f"config key '{k}" in message for k in keys)


@pytest.fixture(scope="module")
def outcomes():
    return list(sweep(smoke()))


@pytest.mark.parametrize("which", ["smoke", "default"])
def test_every_mutated_leaf_is_refused_naming_its_key_or_accepted(which, request):
    """On both configs (validation only: the dry runs of the smoke config's accepted
    mutations follow)."""
    outcomes = request.getfixturevalue("outcomes") if which == "smoke" else list(sweep(default()))
    assert len(outcomes) > 2000
    unnamed = [(".".join(map(str, p)), m, msg) for p, m, msg in outcomes
               if msg is not None and not names_key_or_parent(msg, p)]  # fmt: skip
    assert unnamed == []


def batches(base: dict[str, Any], accepted: list[tuple[tuple, Any]]) -> list[list]:
    """Accepted mutations in few groups: a mutation joins the first group with no leaf twice,
    no leaf inside another mutated leaf (a list and one of its numbers) and that still
    validates with it (two zero gains together may not)."""
    groups: list[list[tuple[tuple, Any]]] = []
    for path, value in accepted:
        for g in groups:
            if any(p[: len(path)] == path or path[: len(p)] == p for p, _ in g):
                continue
            try:
                validation.validate(combined(base, [*g, (path, value)]))
            except cfg.ConfigError:
                continue
            g.append((path, value))
            break
        else:
            groups.append([(path, value)])
    return groups


def combined(config: dict[str, Any], group: list[tuple[tuple, Any]]) -> dict[str, Any]:
    for path, value in group:
        config = mutated(config, path, value)
    return config


def test_every_accepted_mutation_dry_runs(outcomes, tmp_path):
    """``snakemake -n`` (every rule of rule all) on each batch of accepted mutations; a batch
    whose dry run fails is split until the single mutations are checked alone. A single
    accepted mutation whose dry run fails is the failure."""
    work = scratch(tmp_path / "work")
    base = smoke()
    failed: list[str] = []

    def check(group: list[tuple[tuple, Any]]) -> None:
        config = combined(base, group)
        (work / "mutated.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
        run = snakemake_in(work, "-n", "--quiet", "rules", "--configfile", "mutated.yaml")
        if run.returncode == 0:
            return
        if len(group) == 1:
            path, value = group[0]
            tail = (run.stderr.strip().splitlines() or ["?"])[-1]
            failed.append(f"{'.'.join(map(str, path))} = {value!r}: {tail}")
            return
        half = len(group) // 2
        check(group[:half]), check(group[half:])

    for group in batches(base, [(p, m) for p, m, msg in outcomes if msg is None]):
        check(group)
    assert failed == []
