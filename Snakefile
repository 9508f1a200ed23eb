# exitflow: one command regenerates every figure, table and the paper.
#
#   snakemake -c2                                 # quick profile (config/quick.yaml)
#   snakemake -c2 --configfile config/full.yaml   # paper-quality statistics
#   snakemake -c2 --configfile config/ci.yaml     # tiny, for CI
#   snakemake --profile workflow/profiles/slurm ...   # on a SLURM cluster
#
# See docs/pipeline.md. The workflow lives in workflow/ (Snakemake catalog layout): rules in
# workflow/rules/*.smk, scripts in workflow/scripts/ (the sweeps are expanded from the config by
# workflow/pipeline/sweeps.py), the library workflow/pipeline/, the conda environment in workflow/envs/, the SLURM profile in
# workflow/profiles/slurm/; the configs (config/base.yaml and its overlays) and the published values in
# config/ (config/published.yaml). This file only includes the rule files and holds `rule all`.
import os
import sys

from snakemake.utils import min_version, validate

min_version("7.21")

# workflow/pipeline/ (the workflow's library) is imported by the rules and the scripts.
sys.path.insert(0, os.path.join(workflow.basedir, "workflow"))
import pipeline.config  # noqa: E402


# The quick profile unless --configfile names another. Each profile is an overlay of config/base.yaml,
# put under it here (workflow/pipeline/config.py).
if not workflow.overwrite_configfiles:

    configfile: "config/quick.yaml"


pipeline.config.apply_base(config, os.path.join(workflow.basedir, "config/base.yaml"))
validate(config, "config/schema.yaml")


include: "workflow/rules/common.smk"
include: "workflow/rules/build.smk"
include: "workflow/rules/studies.smk"  # every study of workflow/studies/
include: "workflow/rules/analyse.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/numerics.smk"
include: "workflow/rules/simulate.smk"  # after the studies: they fill its run table
include: "workflow/rules/paper.smk"


rule all:
    input:
        ALL_DATA,
        ALL_FIGURES,
        NUMERICS_OUTPUTS,
        STUDY_OUTPUTS,
        "paper/paper.pdf",
    default_target: True
