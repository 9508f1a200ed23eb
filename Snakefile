# exitflow: one command regenerates every figure, table and the paper.
#
#   snakemake -c2                                 # quick profile (config/quick.yaml)
#   snakemake -c2 --configfile config/full.yaml   # paper-quality statistics
#   snakemake -c2 --configfile config/ci.yaml     # tiny, for CI
#   snakemake --profile profiles/slurm ...        # on a SLURM cluster
#
# See docs/pipeline.md. The rules live in rules/*.smk; the sweeps are expanded from the config by
# workflow/scripts/sweeps.py.
from snakemake.utils import min_version, validate

min_version("7.21")


# The quick profile unless --configfile names another (configs are complete, not merged).
if not workflow.overwrite_configfiles:

    configfile: "config/quick.yaml"



validate(config, "config/schema.yaml")


include: "rules/common.smk"
include: "rules/build.smk"
include: "rules/simulate.smk"
include: "rules/analyse.smk"
include: "rules/figures.smk"
include: "rules/crosscheck.smk"
include: "rules/numerics.smk"
include: "rules/paper.smk"


rule all:
    input:
        ALL_DATA,
        ALL_FIGURES,
        CROSSCHECK_OUTPUTS,
        NUMERICS_OUTPUTS,
        "paper/paper.pdf",
    default_target: True
