# Solver jobs. One inflation job solves one batch of parameter points of one
# (geometry, model/scene) vectorised; one origami job runs one shape-memory cycle of
# one (pattern, K*). Outputs are named by a hash of what they compute and have no
# inputs, so they are recomputed only when missing.


rule inflation_batch:
    output:
        "results/{study}/batch/{job}.h5",
    params:
        spec=job_spec,
    threads: config["threads"]
    log:
        "logs/{study}/batch/{job}.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/inflation_batch.py"


rule origami_cycle:
    output:
        "results/{study}/cycle/{job}.h5",
    params:
        spec=job_spec,
    threads: config["threads"]
    log:
        "logs/{study}/cycle/{job}.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/origami_cycle.py"
