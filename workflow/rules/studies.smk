# The jobs of every study kind: one rule solves one job (a batch of inflation points, one
# origami cycle, one work-precision problem; lasmp.studies says which), one rule combines a
# study's job files into results/<study>.h5. Job files are named by a hash of what they
# compute and have no inputs, so they are recomputed only when missing.


rule solve:
    output:
        "results/{study}/jobs/{job}.h5",
    params:
        spec=job_spec,
    threads: config["threads"]
    log:
        "logs/{study}/jobs/{job}.log",
    benchmark:
        "logs/{study}/jobs/{job}.benchmark.tsv"  # wall time and peak memory (max_rss) of the job
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/job.py"


# `update`: Snakemake does not delete the previous store before the job runs (the script writes
# the new one beside it and renames it; a failed combine leaves the old one as it was).
rule combine:
    input:
        study_jobs,
    output:
        update("results/{study}.h5"),
    params:
        plan=study_plan,
    threads: 1
    log:
        "logs/{study}/combine.log",
    benchmark:
        "logs/{study}/combine.benchmark.tsv"
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/combine.py"


# `snakemake --cores 2 <study>`: one study's store and figures (e.g. `accuracy`, which the
# default target leaves out because it times things).
for _name in RUN.studies:
    if _name.isidentifier() and _name not in ("all", "solve", "combine"):

        rule:
            name:
                _name
            localrule: True
            input:
                RUN.studies[_name].path,
                figure_files(_name),
