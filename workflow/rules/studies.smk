# The jobs of every study kind: one rule solves one job (a batch of inflation points, one
# origami cycle, one work-precision problem; lasmp.studies says which); one rule per study
# combines its job files into results/<study>.h5, another draws its figures from that store. Job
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


# Per study, two jobs after its solves. `combine_<study>`: the job files combined into
# results/<study>.h5. `draw_<study>` (a study that has figures or exports): its figures drawn from
# that store, each as PNG and SVG in results/figures/ (an origami cycle's also as an animated GIF
# beside them), and its exports written (each origami cycle as a FOLD file in
# results/<study>/fold/). Two jobs, not one: Snakemake removes every output of a failed job, so a
# figure that fails in the job that wrote the store took the store with it; apart, a failed figure
# fails only its draw job and the store stays (docs/architecture.md, "Jobs"). `update`: Snakemake
# does not delete the previous store before the combine runs (the script writes the new one beside
# it and renames it; if the job fails, Snakemake puts the old one back: kept by a hard link, not the
# whole copy Snakemake makes of an `update` output, common.smk). `group`: on a cluster the profile
# sizes the groups (profiles/slurm: one combine or one draw to a SLURM job, since a failed group job
# fails all of its members' outputs).
for _study in RUN.studies:
    _draw = figure_params(_study)

    rule:
        name:
            combine_rule(_study)
        input:
            [job.path for job in RUN.studies[_study].jobs],
        output:
            update(RUN.studies[_study].path),
        params:
            plan=RUN.studies[_study].plan(),
            draws=bool(_draw["figures"] or _draw["exports"]),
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

    if _draw["figures"] or _draw["exports"]:

        rule:
            name:
                draw_rule(_study)
            input:
                RUN.studies[_study].path,
            output:
                figure_outputs(_study),
            params:
                study=_study,
                figures=_draw["figures"],
                exports=_draw["exports"],
            threads: 1
            priority: study_priority(_study)
            group:
                "draw"
            log:
                f"logs/{_study}/draw.log",
            benchmark:
                f"logs/{_study}/draw.benchmark.tsv"
            conda:
                "../envs/lasmp.yaml"
            script:
                "../scripts/draw.py"


# `snakemake --cores 2 <study>`: one study's store and figures (e.g. `accuracy`, which the
# default target leaves out because it times things).
for _name in RUN.studies:
    if _name.isidentifier() and _name not in ("all", "solve", "summary") and not _name.startswith(("combine_", "draw_")):

        rule:
            name:
                _name
            localrule: True
            input:
                RUN.studies[_name].path,
                figure_files(_name),
