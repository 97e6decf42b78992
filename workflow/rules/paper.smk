# The regenerated paper: paper/paper.py (jupytext) executed against results/, exported to HTML.


rule paper:
    input:
        source="paper/paper.py",
        differences="paper/differences.yaml",
        template="paper/template/offline/index.html.j2",
        comparison=rules.compare.output.csv,
        figures=[f"results/figures/{stem}.png" for stem in figure_stems("paper")],
        tables=["results/tables/table1.csv", "results/tables/table2.csv"],
        metrics=rules.modal_summary.output.json,
        local=rules.local_study.output.json,
        studies=study_targets(),
        identification=identification_targets(),
        resolved=rules.resolved_config.output.yaml,
        code=code("paper", "paper/paper.py"),
    output:
        html=report("results/paper/paper.html", category="Paper",
                    caption="../report/paper.rst"),
        ipynb="results/paper/paper.ipynb",
        manifest=manifest("paper"),
    params:
        **job_params("paper"),
    log:
        "results/logs/paper.log",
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
        md="results/README.md",
        manifest=manifest("outputs"),
    params:
        **job_params("outputs"),
    log:
        "results/logs/outputs.log",
    conda:
        ENV
    script:
        "../scripts/outputs.py"
