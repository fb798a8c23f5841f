# The work-precision study (issue 5 item 5): `snakemake --cores 2 accuracy`.
# One job per problem of lasmp.accuracy.PROBLEMS (the mpmath reference and the
# timed runs of all its methods and tolerances), one combined store
# results/accuracy.h5 (dims problem, method, tolerance; error, time in s) and one
# log-log figure per problem. Not part of `all` (it times things: a few minutes).
from lasmp.accuracy import PROBLEMS as ACCURACY_PROBLEMS


# results/accuracy.h5 and results/figures/accuracy_*.png also match the study
# combiner's and the figure rule's patterns; these rules make them.
ruleorder: accuracy_combine > combine
ruleorder: accuracy_figure > figure


def accuracy_spec(problem):
    """What a problem's job measures (plain data: a change reruns the job)."""
    from dataclasses import asdict

    p = ACCURACY_PROBLEMS[problem]
    return {**asdict(p), "tolerances": list(p.tolerances), "methods": list(p.methods)}


rule accuracy:
    input:
        "results/accuracy.h5",
        expand("results/figures/accuracy_{problem}.{ext}", problem=ACCURACY_PROBLEMS, ext=("png", "svg")),


rule accuracy_problem:
    output:
        "results/accuracy/problem/{problem}.h5",
    wildcard_constraints:
        problem="|".join(ACCURACY_PROBLEMS),
    params:
        spec=lambda wildcards: accuracy_spec(wildcards.problem),
    threads: 1  # timings: one core per job, never shared by the job's own threads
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


rule accuracy_figure:
    input:
        "results/accuracy.h5",
    output:
        png="results/figures/accuracy_{problem}.png",
        svg="results/figures/accuracy_{problem}.svg",
    wildcard_constraints:
        problem="|".join(ACCURACY_PROBLEMS),
    log:
        "logs/accuracy/figure_{problem}.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/accuracy_figure.py"
