# The regenerated paper: paper/paper.py (jupytext) executed against this config's results
# folder (RESULTS), exported to HTML.


# The derived numbers the paper's prose quotes (results/paper/values.json).
rule paper_values:
    input:
        unpack(paper_value_inputs),
        code=code("paper_values"),
    output:
        json=res("paper/values.json"),
        manifest=manifest("paper_values"),
    params:
        **job_params("paper_values", metrics={k: config["metrics"][k] for k in (
            "spectrum_resolution", "acc_bands")},
            module_pitch=config["train"]["module_pitch"],
            support_spacing=config["track"]["support_spacing"], sweep_step_kmh=sweep_step_kmh(),
            design_choice=design_choice(), physical_range=config.get("studies", {}).get(
                "composite_action", {}).get("physical_range")),
    log:
        res("logs/paper_values.log"),
    conda:
        ENV
    script:
        "../scripts/paper_values.py"



# The paper (paper/paper.html and its print, paper.pdf) and the quick paper without the UQ
# (paper/quick/paper.html): the same notebook on the results each declares.
for _name, _with_uq, _dir in (("paper", True, res("paper")),
                              ("paper_quick", False, res("paper/quick"))):

    rule:
        name:
            _name
        input:
            unpack(paper_inputs(_with_uq)),
        output:
            html=report(f"{_dir}/paper.html", category="Paper", caption="../report/paper.rst")
            if _with_uq else f"{_dir}/paper.html",
            ipynb=f"{_dir}/paper.ipynb",
            manifest=manifest(_name),
            **({"pdf": f"{_dir}/paper.pdf"} if _with_uq else {}),
        params:
            **job_params(_name, results=RESULTS, **identified_check()),
        log:
            res(f"logs/{_name}.log"),
        conda:
            ENV
        script:
            "../scripts/paper.py"


# results/README.md: every key and column of the result files with its unit.
rule outputs:
    input:
        schema="workflow/schemas/outputs.yaml",
        code=code("outputs"),
    output:
        md=res("README.md"),
        manifest=manifest("outputs"),
    params:
        **job_params("outputs", metrics=config["metrics"]),
    log:
        res("logs/outputs.log"),
    conda:
        ENV
    script:
        "../scripts/outputs.py"
