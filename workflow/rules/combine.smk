# One store per study: the per-job files combined into results/<study>.h5.


rule combine:
    input:
        study_jobs,
    output:
        "results/{study}.h5",
    params:
        plan=study_plan,
    threads: 1
    log:
        "logs/{study}/combine.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/combine.py"
