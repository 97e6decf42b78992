# maglev-bridge: reproduction of Wang, Li et al., Adv. Struct. Eng. 2019 (doi:10.1177/1369433219854550).
# Table of contents only: configuration, rule files, final targets.
from snakemake.utils import min_version

min_version("9.0")


configfile: "workflow/config/config.yaml"


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/provenance.smk"  # code inputs, fingerprints, the check of results
include: "workflow/rules/targets.smk"
include: "workflow/rules/modal.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/metrics.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/studies.smk"
include: "workflow/rules/identification.smk"
include: "workflow/rules/uq.smk"
include: "workflow/rules/paper.smk"


rule all:
    default_target: True
    input:
        final_targets(),
