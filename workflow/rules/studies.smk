# The jobs of every study kind: one rule solves one job (a batch of inflation points, one
# origami cycle, one work-precision problem; lasmp.studies says which); one rule per study
# combines its job files into results/<study>.h5 and draws its figures from that store. Job
# files are named by a hash of what they compute and have no inputs, so they are recomputed
# only when missing.


rule solve:
    output:
        "results/{study}/jobs/{job}.h5",
    params:
        spec=job_spec,
    threads: config["threads"]
    priority: lambda wildcards: study_priority(wildcards.study)
    log:
        "logs/{study}/jobs/{job}.log",
    benchmark:
        "logs/{study}/jobs/{job}.benchmark.tsv"  # wall time and peak memory (max_rss) of the job
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/job.py"


# One job per study after its solves: the job files combined into results/<study>.h5, then the
# study's figures drawn from that store, each as PNG and SVG in results/figures/ (an origami
# cycle's also as an animated GIF beside them), and its exports written (each origami cycle as a
# FOLD file in results/<study>/fold/). One process rather than two: a job's start-up (Python,
# xarray, dask, lasmp) costs about a second, as much as a small study's combine and draw
# (docs/architecture.md, "Jobs"). `update`: Snakemake does not delete the previous store before
# the job runs (the script writes the new one beside it and renames it; if the job fails,
# Snakemake puts the old one back). `group`: on a cluster, small jobs ride together
# (profiles/slurm).
for _study in RUN.studies:
    _draw = figure_params(_study)

    rule:
        name:
            combine_rule(_study)
        input:
            [job.path for job in RUN.studies[_study].jobs],
        output:
            update(RUN.studies[_study].path),
            figure_outputs(_study),
        params:
            plan=RUN.studies[_study].plan(),
            figures=_draw["figures"],
            exports=_draw["exports"],
        threads: 1
        priority: study_priority(_study)
        group:
            "combine"
        log:
            f"logs/{_study}/combine.log",
        benchmark:
            f"logs/{_study}/combine.benchmark.tsv"
        conda:
            "../envs/lasmp.yaml"
        script:
            "../scripts/combine.py"


# `snakemake --cores 2 <study>`: one study's store and figures (e.g. `accuracy`, which the
# default target leaves out because it times things).
for _name in RUN.studies:
    if _name.isidentifier() and _name not in ("all", "solve", "summary") and not _name.startswith("combine_"):

        rule:
            name:
                _name
            localrule: True
            input:
                RUN.studies[_name].path,
                figure_files(_name),
