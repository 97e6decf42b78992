# Targets that are not configured cases or model variants: refused when the DAG is built, naming
# the target and what is known (input functions of common.smk).


rule unknown_case:
    output:
        "results/sim/{name}.npz",
        "results/metrics/{name}.json",
    wildcard_constraints:
        name=_not_one_of([*CASES, "modal", "local_modes"]),
    input:
        refuse_target("case", CASES, "cases"),


rule unknown_model:
    output:
        "results/modal/{name}.npz",
    wildcard_constraints:
        name=_not_one_of(MODELS),
    input:
        refuse_target("model variant", MODELS, "variants"),
