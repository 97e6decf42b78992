# Targets that are not configured cases or model variants: refused when the DAG is built, naming
# the target and what is known (input functions of common.smk).


rule unknown_case:
    output:
        res("sim/{name}.npz"),
        res("metrics/{name}.json"),
    wildcard_constraints:
        name=_not_one_of([*CASES, "modal", "local_modes"]),
    input:
        refuse_target("case", CASES, "cases"),


rule unknown_model:
    output:
        res("modal/{name}.npz"),
    wildcard_constraints:
        name=_not_one_of(MODELS),
    input:
        refuse_target("model variant", MODELS, "variants"),


rule shared_basis:
    output:
        res("modal/{name}.npz"),
        res("tables/modes_{name}.csv"),
    wildcard_constraints:
        name="|".join(re.escape(m) for m in MODELS if BASES[m] != m) or "(?!)",
    input:
        refuse_shared_basis,


rule other_results_folder:
    output:
        "{folder}/{path}",
    wildcard_constraints:
        folder=other_folders(),
        path=r"(?!runs/).+",
    input:
        refuse_other_folder,
