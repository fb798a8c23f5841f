# The work-precision study (issue 5 item 5): `snakemake --cores 2 accuracy`.
# One job per problem of lasmp.accuracy.PROBLEMS (the reference and the timed runs
# of all its methods and tolerances), one combined store results/accuracy.h5 (dims
# problem, method, tolerance; error, time in s) and log-log figures of error against
# time in results/figures/accuracy/. Not part of `all`: it times things (a few minutes).

# results/accuracy.h5 also matches the study combiner's results/{study}.h5.
ruleorder: accuracy_combine > combine


rule accuracy:
    input:
        "results/accuracy.h5",
        expand("results/figures/accuracy/{figure}.{ext}", figure=ACCURACY_FIGURES, ext=("png", "svg")),


rule accuracy_problem:
    output:
        "results/accuracy/problem/{problem}.h5",
    wildcard_constraints:
        problem="|".join(ACCURACY_PROBLEMS),
    params:
        spec=accuracy_spec,
    threads: 1  # timings: one core per job
    log:
        "logs/accuracy/{problem}.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/accuracy_problem.py"


rule accuracy_combine:
    input:
        expand("results/accuracy/problem/{problem}.h5", problem=ACCURACY_PROBLEMS),
    output:
        "results/accuracy.h5",
    log:
        "logs/accuracy/combine.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/accuracy_combine.py"


rule accuracy_figures:
    input:
        "results/accuracy.h5",
    output:
        png=expand("results/figures/accuracy/{figure}.png", figure=ACCURACY_FIGURES),
        svg=expand("results/figures/accuracy/{figure}.svg", figure=ACCURACY_FIGURES),
    params:
        figures=list(ACCURACY_FIGURES.values()),
    log:
        "logs/accuracy/figures.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/accuracy_figures.py"
